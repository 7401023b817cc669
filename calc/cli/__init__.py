"""The `inertia` command: one module per group of commands, registered on one app."""

from __future__ import annotations

import os

import typer

from calc.cli import check as check
from calc.cli import datasheet as datasheet
from calc.cli import query as query
from calc.cli import simulate as simulate
from calc.cli import size as size
from calc.cli.app import PROGRAM, app

__all__ = ["app", "main"]


def main() -> None:
    """The command, run: what `calc.__main__.main`, its entry point, calls."""
    _unknown_width_unset()
    typer.main.get_command(app).main(prog_name=PROGRAM)


def _unknown_width_unset() -> None:
    """COLUMNS=0 says 'width unknown' to `shutil.get_terminal_size`, which then asks the
    terminal; rich took it for a width of 0 and printed help with nothing in it. Unset,
    rich asks the terminal too, or takes 80 columns."""
    columns = os.environ.get("COLUMNS")
    if columns is not None and columns.strip("0") == "":
        del os.environ["COLUMNS"]
