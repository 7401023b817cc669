"""The README's Python examples run as written (from the project folder)."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest
from conftest import ROOT

BLOCKS = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(encoding="utf-8"), re.S)


def test_there_are_examples() -> None:
    assert len(BLOCKS) >= 3


@pytest.mark.parametrize("code", BLOCKS, ids=[f"block{i}" for i in range(len(BLOCKS))])
def test_python_example_runs(code: str, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    exec(compile(code, "README.md", "exec"), {"__name__": "readme"})


def _named_after(text: str, lead: str, end: str) -> list[str]:
    """The `names` in backticks between ``lead`` and the next ``end``."""
    start = text.index(lead) + len(lead)
    return re.findall(r"`([a-z_0-9]+)`", text[start : text.index(end, start)])


def test_the_modes_csv_columns_are_those_the_readme_lists() -> None:
    """With the actuator section of motors/focus-drive.yaml too: the README said both that
    CSV ends with the limit columns and that it has none."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    columns = _named_after(
        readme, "(CSV: a row per mode in the order of `--rank-by`, the columns", ", the last two"
    )
    for motor in ("hunstig2013.yaml", "focus-drive.yaml"):
        csv = subprocess.run(
            [sys.executable, "-m", "calc", "modes", f"motors/{motor}", "--format", "csv"],
            cwd=ROOT, capture_output=True, text=True, check=True,
        ).stdout  # fmt: skip
        assert csv.splitlines()[0].split(",") == columns
    assert "no limit columns" not in readme
