"""The README's Python examples run as written (from the project folder)."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest
from conftest import ROOT

README = (ROOT / "README.md").read_text(encoding="utf-8")
BLOCKS = re.findall(r"```python\n(.*?)```", README, re.S)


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
    columns = _named_after(
        README, "(CSV: a row per mode in the order of `--rank-by`, the columns", ", the last two"
    )
    for motor in ("hunstig2013.yaml", "focus-drive.yaml"):
        csv = subprocess.run(
            [sys.executable, "-m", "calc", "modes", f"motors/{motor}", "--format", "csv"],
            cwd=ROOT, capture_output=True, text=True, check=True,
        ).stdout  # fmt: skip
        assert csv.splitlines()[0].split(",") == columns
    assert "no limit columns" not in README


def _bundled_motors() -> list[Path]:
    """The motor files of the project: those git tracks in motors/, or all of them
    outside a git checkout."""
    listed = subprocess.run(
        ["git", "ls-files", "-z", "motors"], cwd=ROOT, capture_output=True, check=False
    )
    names = [name for name in listed.stdout.decode().split("\0") if name]
    if listed.returncode != 0 or not names:
        return sorted((ROOT / "motors").iterdir())
    return [ROOT / name for name in names]


CONSOLE = re.findall(r"```console\n(.*?)```", README, re.S)


def test_there_are_console_examples() -> None:
    assert len(CONSOLE) >= 7


@pytest.mark.parametrize("block", CONSOLE, ids=[f"console{i}" for i in range(len(CONSOLE))])
def test_console_example_shows_what_the_command_prints(
    block: str, inertia_command: str, tmp_path: Path
) -> None:
    """Each `$` line of a console block is run (by the installed command, from a folder
    that sees the project's motors/ and tests/), and each line shown under it must be a
    line it prints, in that order; `...` stands for lines left out. An example once kept
    a result of the two-sine search that the search no longer gave."""
    (tmp_path / "tests").symlink_to(ROOT / "tests")
    (tmp_path / "motors").mkdir()
    for motor in _bundled_motors():  # not a developer's own files there (`check motors/`)
        (tmp_path / "motors" / motor.name).symlink_to(motor)
    for command in re.split(r"^(?=\$ )", block, flags=re.M):
        if not command.strip():
            continue
        line, *shown = command.splitlines()
        words = line.removeprefix("$ ").split()
        if words[0] == "inertia":
            words[0] = inertia_command
        elif words[0] == "ls":
            words.insert(1, "-C")  # in columns, as on a terminal, not one name a line
        run = subprocess.run(words, cwd=tmp_path, capture_output=True, text=True, check=False)
        printed = [text.rstrip() for text in (run.stdout + run.stderr).splitlines()]
        at = 0
        for expected in (text.rstrip() for text in shown if text.strip() not in ("", "...")):
            assert expected in printed[at:], f"{line}: the README shows {expected!r}"
            at = printed.index(expected, at) + 1
