"""`inertia datasheet`: one HTML and one PDF datasheet per motor, alone or in batch."""

from __future__ import annotations

from pathlib import Path

import typer

from calc.cli.app import app
from calc.cli.query import whole_number

DATASHEET_EPILOG = """Examples:

  inertia datasheet motors/hunstig2013.yaml -o out

  inertia datasheet motors/ extra/prototype.yaml -o datasheets --format pdf

  SOURCE_DATE_EPOCH=1700000000 inertia datasheet motors/ -o out --jobs 2

Each motor gives OUTDIR/<slug of its name>.html (self-contained: styles and plots \
inline, nothing fetched) and .pdf (A4). A directory stands for the *.yaml and *.yml \
files directly in it (not those whose names start with a dot). With more than one \
motor file, or a directory (even of one), OUTDIR/index.html compares them \
and links their datasheets. A bad file is reported and skipped; the exit code is then \
2 (1 if a bug of inertia-calc stopped a datasheet: reported with its traceback). A \
PDF with characters no installed font has is made with boxes for them, and said so. \
Files are written atomically (temporary file, then rename). A file in OUTDIR \
is replaced only if inertia-calc made it (or with --force); OUTDIR is created only \
when there is a datasheet to write. The date printed is \
today's (UTC), or that of SOURCE_DATE_EPOCH: the same input then gives byte-identical \
files. The recommended mode is the fastest one that meets the file's requirements and \
actuator limits."""

Inputs = typer.Argument(
    ...,
    help="Motor files (YAML) and directories of them.",
    show_default=False,
    metavar="MOTOR.yaml|DIR ...",
    readable=False,  # an unreadable file is reported and skipped, as any bad file
)
OutDir = typer.Option(
    Path("."),
    "-o",
    "--output",
    help="Directory for the datasheets (created if missing).",
    metavar="OUTDIR",
)
Formats = typer.Option(
    "html,pdf", "--format", help="What to write: html, pdf or html,pdf.", metavar="LIST"
)
Jobs = typer.Option(
    None,
    "--jobs",
    "-j",
    help="Worker processes (default: one per core it may use, within a container's CPU quota).",
    show_default=False,
    parser=lambda text: whole_number(text, example="2"),
    metavar="N",
)


Force = typer.Option(
    False,
    "--force",
    help="Replace files in OUTDIR that inertia-calc did not make (by default such a "
    "file is kept and its motor skipped).",
)


@app.command(
    help="Datasheets of motors: parameters, table-2 values, ranking, recommendation, plots.",
    epilog=DATASHEET_EPILOG,
)
def datasheet(
    inputs: list[Path] = Inputs,
    outdir: Path = OutDir,
    formats: str = Formats,
    jobs: int | None = Jobs,
    force: bool = Force,
) -> None:
    from calc.report.batch import check_jobs, make_datasheets, parse_formats

    wanted = parse_formats(formats)
    if jobs is not None:
        check_jobs(jobs)
    code = make_datasheets([str(p) for p in inputs], outdir, formats=wanted, jobs=jobs, force=force)
    if code:
        raise typer.Exit(code)
