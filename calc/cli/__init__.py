"""The `inertia` command: one module per group of commands, registered on one app."""

from __future__ import annotations

import os
import sys

import typer

from calc.cli import check as check
from calc.cli import datasheet as datasheet
from calc.cli import query as query
from calc.cli import simulate as simulate
from calc.cli import size as size
from calc.cli.app import PROGRAM, app
from calc.files import current_folder_deleted, unsaid_matplotlibrc

__all__ = ["app", "main"]


def main() -> None:
    """The command, run: what `calc.__main__.main`, its entry point, calls."""
    _current_directory_there()
    _unknown_width_unset()
    _terminal_size_bounded()
    unsaid_matplotlibrc()
    typer.main.get_command(app).main(prog_name=PROGRAM)


def _current_directory_there() -> None:
    """Where the current directory has been deleted (by another shell, a `git checkout`,
    a build folder made afresh), every relative path fails, and some in Python's own
    path functions: `inertia check` failed with a traceback (a FileNotFoundError from
    `os.getcwd`), and `inertia datasheet` made each datasheet, then found it could not
    write it. The command now says so in one line, exit code 2, before anything."""
    if current_folder_deleted():
        print(
            f"{PROGRAM}: the current directory has been deleted; change to one that exists",
            file=sys.stderr,
        )
        raise SystemExit(2)


def _unknown_width_unset() -> None:
    """COLUMNS=0 says 'width unknown' to `shutil.get_terminal_size`, which then asks the
    terminal; rich took it for a width of 0 and printed help with nothing in it. Unset,
    rich asks the terminal too, or takes 80 columns."""
    columns = os.environ.get("COLUMNS")
    if columns is not None and columns.strip("0") == "":
        del os.environ["COLUMNS"]


# The widest help rich is asked for: it pads each line of the help to the width, so that
# COLUMNS=10000000 (a script's "never wrap") took 20 s and 0.5 GB to write 370 MB of
# spaces, 10**8 ran out of memory after minutes, and 10**20, past a C index, failed with
# an OverflowError. No terminal is this wide.
MAX_COLUMNS = 10_000


def _terminal_size_bounded() -> None:
    """COLUMNS and LINES as rich can use them: a width above :data:`MAX_COLUMNS` is that
    width, and a value that is digits to ``str.isdigit`` but no number to ``int`` ('²'),
    which rich took for one and failed on with a ValueError, is unset, as `shutil`
    ignores it; rich then asks the terminal, or takes 80 columns. So is typer's own
    TERMINAL_WIDTH, the most columns of its help, which it reads with ``int`` whatever
    it holds: 'abc' failed with a ValueError, and 0 or '-1', which rich took for the
    width, gave a help with nothing in it; it is now as if unset."""
    for name in ("COLUMNS", "LINES", "TERMINAL_WIDTH"):
        value = os.environ.get(name)
        if not value or (name != "TERMINAL_WIDTH" and not value.isdigit()):
            continue  # rich, like shutil, ignores it
        try:
            number = int(value)
        except ValueError:
            del os.environ[name]
            continue
        if name == "TERMINAL_WIDTH" and number < 1:
            del os.environ[name]
            continue
        if name != "LINES" and number > MAX_COLUMNS:
            os.environ[name] = str(MAX_COLUMNS)
