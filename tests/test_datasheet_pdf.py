"""`inertia datasheet` as installed: the PDF's numbers are those of `inertia modes`, and the
same input gives the same bytes."""

from __future__ import annotations

import io
import json
import os
import re
import subprocess
from decimal import Decimal
from pathlib import Path

import pytest
from conftest import PAPER_MOTOR
from pypdf import PdfReader
from test_datasheet_motors import INCLINED, write

EPOCH = "1700000000"  # 2023-11-14
# row of the mode table -> (key of the `inertia modes` JSON, SI value per unit shown)
ROWS = {
    "rod acceleration factor": ("kappa", 1),
    "rod acceleration": ("rod_acceleration", 1),
    "period": ("period", Decimal("1e-6")),
    "drive frequency": ("frequency", 1),
    "steady-state step": ("step", Decimal("1e-6")),
    "steady-state velocity": ("velocity", Decimal("1e-3")),
    "start-up periods": ("startup_periods", 1),
    "start-up time": ("startup_time", Decimal("1e-6")),
    "smoothness": ("smoothness", 1),
}


def run(command: list[str], **env: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        command, capture_output=True, text=True, check=False, env={**os.environ, **env}
    )


def datasheet(inertia: str, motor: Path, out: Path, *options: str, epoch: str = EPOCH) -> Path:
    done = run([inertia, "datasheet", str(motor), "-o", str(out), *options],
               SOURCE_DATE_EPOCH=epoch)  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert done.stdout == ""
    (pdf,) = out.glob("*.pdf")
    return pdf


@pytest.fixture(scope="module")
def paper_pdf(inertia_command: str, tmp_path_factory: pytest.TempPathFactory) -> Path:
    return datasheet(inertia_command, PAPER_MOTOR, tmp_path_factory.mktemp("paper"))


def mode_tables(pdf: Path) -> dict[str, dict[str, list[str]]]:
    """The numbers printed in each mode table of the PDF, by direction and row."""
    text = "\n".join(page.extract_text() for page in PdfReader(pdf).pages)
    tables: dict[str, dict[str, list[str]]] = {}
    for match in re.finditer(r"The four ideal modes(?:, (\w+) direction)?", text):
        rows: dict[str, list[str]] = {}
        for line in text[match.end() :].splitlines():
            label = next((r for r in ROWS if line.startswith(r + " ")), None)
            if label is None or label in rows:
                if len(rows) == len(ROWS):
                    break
                continue
            numbers = re.sub(r"\([^)]*\)", " ", line[len(label) :]).split()[-4:]
            rows[label] = numbers
        tables[match.group(1) or "positive"] = rows
    return tables


def assert_printed(printed: str, exact: float, per_unit: Decimal | int) -> None:
    """``printed`` is ``exact`` shown in its unit, correct to its last printed digit."""
    shown = Decimal(printed)
    value = Decimal(repr(exact)) / Decimal(per_unit)
    half_unit = Decimal(1).scaleb(shown.as_tuple().exponent) / 2  # type: ignore[arg-type]
    assert abs(shown - value) <= half_unit, (printed, exact)
    digits = len(shown.as_tuple().digits)
    assert digits >= 6 or printed == f"{float(value):.6g}", (printed, exact)  # 6 significant


@pytest.mark.parametrize("which", ["paper", "inclined"])
def test_pdf_numbers_are_those_of_inertia_modes(
    inertia_command: str, tmp_path: Path, paper_pdf: Path, which: str
) -> None:
    if which == "paper":
        motor, pdf = PAPER_MOTOR, paper_pdf
    else:
        motor = write(tmp_path, "inclined.yaml", INCLINED)
        pdf = datasheet(inertia_command, motor, tmp_path / "out", "--format", "pdf")
    tables = mode_tables(pdf)
    directions = ["positive"] if which == "paper" else ["positive", "negative"]
    assert sorted(tables) == sorted(directions)
    for direction in directions:
        done = run(
            [inertia_command, "modes", str(motor), "--format", "json", "--direction", direction]
        )
        modes = json.loads(done.stdout)["modes"]
        assert len(tables[direction]) == len(ROWS)
        for label, (key, per_unit) in ROWS.items():
            printed = tables[direction][label]
            assert len(printed) == 4, (label, printed)
            for text, mode in zip(printed, modes, strict=True):  # both in the paper's order
                if key == "startup_periods":
                    assert int(text) == mode[key]
                else:
                    assert_printed(text, mode[key], per_unit)


def test_same_input_same_bytes(inertia_command: str, tmp_path: Path, paper_pdf: Path) -> None:
    first = paper_pdf
    second = datasheet(inertia_command, PAPER_MOTOR, tmp_path / "b")
    assert first.read_bytes() == second.read_bytes()
    html = first.with_suffix(".html")
    assert html.read_bytes() == second.with_suffix(".html").read_bytes()
    reader = PdfReader(io.BytesIO(first.read_bytes()))
    assert reader.metadata["/CreationDate"] == "D:20231114"
    assert "2023-11-14" in html.read_text(encoding="utf-8")
    # another date, another PDF: the date is what varies
    other = datasheet(inertia_command, PAPER_MOTOR, tmp_path / "c", "--format", "pdf",
                      epoch="1800000000")  # fmt: skip
    assert other.read_bytes() != first.read_bytes()
    assert PdfReader(other).metadata["/CreationDate"] == "D:20270115"
