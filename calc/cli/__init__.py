"""The `inertia` command: one module per group of commands, registered on one app."""

from __future__ import annotations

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
    typer.main.get_command(app).main(prog_name=PROGRAM)
