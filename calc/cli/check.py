"""`inertia check`, `inertia schema` and `inertia new`: motor files kept in a repository."""

from __future__ import annotations

import sys
from enum import StrEnum
from pathlib import Path

import typer

from calc.cli.app import app, choice, emit, print_json
from calc.errors import InputError, one_line

PANEL = "Motor files kept in a repository"


class CheckFormat(StrEnum):
    text = "text"
    json = "json"
    junit = "junit"
    github = "github"


CHECK_EPILOG = """Examples:

  inertia check

  inertia check motors/ lab/stage.yaml --format junit > inertia-check.xml

  inertia check --format github

A line per file: OK (and the fastest mode that meets the requirements and actuator \
limits), FAIL (each failing requirement, value and limit in the file's units, of the \
required mode or else of the mode closest to meeting them) or INVALID (FILE:LINE:COL: \
message; further problems of the file on indented lines). Below a directory every \
*.yaml and *.yml is checked; names starting with a dot are skipped and links to \
directories are not followed. The report goes to stdout, for invalid files too.

Without PATHS, motors/ is checked. Exit status: 0 when every file is OK, 1 when a \
requirement fails, 2 when a file is invalid (or no motor file is found), 74 when the \
report cannot be written, 141 when its reader has gone (`inertia check | head`)."""


PathsArgument = typer.Argument(
    None,
    help="Motor files, or directories to search (default: motors/).",
    show_default=False,
    metavar="PATHS",
    readable=False,  # an unreadable file is INVALID, and the others are still checked
)
CheckFormatOption = choice(
    CheckFormat.text, "--format", help="text, json (SI units), junit (XML) or github."
)


@app.command(
    help="Validate motor files and check the requirements written in them (a CI gate).",
    epilog=CHECK_EPILOG,
    rich_help_panel=PANEL,
)
def check(
    paths: list[Path] | None = PathsArgument, output_format: CheckFormat = CheckFormatOption
) -> None:
    from calc import check as checking

    results = checking.check([str(p) for p in paths] if paths else checking.DEFAULT_PATHS)
    if output_format is CheckFormat.json:
        print_json(checking.to_dict(results))
    else:
        render = {
            CheckFormat.text: checking.render_text,
            CheckFormat.junit: checking.render_junit,
            CheckFormat.github: checking.render_github,
        }[output_format]
        emit(render(results))
    raise typer.Exit(checking.exit_code(results))


SCHEMA_EPILOG = """Examples:

  inertia schema > schema/motor.schema.json

This regenerates the stored copy in schema/, as is done after any change of the file \
format. Editors \
that use the YAML language server (VS Code's YAML extension, Neovim, Helix, \
...) read it when a motor file starts with the line \
'# yaml-language-server: $schema=PATH-OR-URL'. The schema checks keys, types and that \
quantities carry a unit; units and physics are checked by `inertia check`."""


@app.command(
    help="Print the JSON Schema (draft-07) of the motor file.",
    epilog=SCHEMA_EPILOG,
    rich_help_panel=PANEL,
)
def schema() -> None:
    from calc.schema import schema_text

    emit(schema_text())


NEW_EPILOG = """Examples:

  inertia new "Lab stage"

  inertia new "Lab stage" -o motors/

  inertia new "Lab stage" -o - | less

The first writes lab-stage.yaml, the second motors/lab-stage.yaml. The file holds the \
paper's test motor with a comment on every key, and requirements it \
meets: it passes `inertia check` as written. Its first line points editors at the \
nearest schema/motor.schema.json in its folder or above (or at --schema); without \
one, its first lines say how to write it. With -o -, its folder is that of the file \
stdout is redirected to, where the system can tell (Linux), else the current one."""


@app.command(
    help="Write a commented starter motor file that passes `inertia check`.",
    epilog=NEW_EPILOG,
    rich_help_panel=PANEL,
)
def new(
    name: str = typer.Argument(..., help="The motor's name.", show_default=False, metavar="NAME"),
    output: str | None = typer.Option(
        None, "-o", "--output", metavar="FILE", show_default=False,
        help="File to write, a directory to write NAME.yaml into, or - for stdout "
        "(default: NAME.yaml here, the name in lower case with dashes).",
    ),
    force: bool = typer.Option(
        False, "--force", help="Overwrite an existing file (not with -o -, which writes none)."
    ),
    schema_ref: str | None = typer.Option(
        None, "--schema", metavar="PATH-OR-URL", show_default=False,
        help="Path or URL of the schema for the first line (default: the nearest "
        "schema/motor.schema.json).",
    ),
) -> None:  # fmt: skip
    from calc.starter import check_command, schema_reference, starter_text, write_starter

    if output == "-":  # `-o - > motors/x.yaml`: the schema as seen from motors/
        if force:  # as simulate's --force without --plot: an option that would do nothing
            raise InputError.single(
                "applies to a file written, and -o - writes to stdout; leave --force out",
                field="--force",
            )
        from calc.files import redirected_folder

        schema_ref = schema_ref or schema_reference(redirected_folder(sys.stdout) or Path())
        emit(starter_text(name, schema=schema_ref, file="FILE"))
        return
    path = write_starter(name, output, force=force, schema=schema_ref)
    typer.echo(f"wrote {one_line(str(path))}; check it with: {check_command(str(path))}", err=True)
