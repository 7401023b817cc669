"""The benchmarks of benchmarks/, run with the smallest counts: what they print."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest
from conftest import ROOT

BENCHMARKS = ROOT / "benchmarks"


def benchmark(name: str, *args: str) -> str:
    done = subprocess.run(
        [sys.executable, str(BENCHMARKS / name), *args],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    return done.stdout


@pytest.mark.slow
def test_check_speed_judges_the_goal_it_prints() -> None:
    """The goal printed was scaled to the files checked (3 s for 1000), the verdict
    still against 3 s: three files taking a second were 'goal <= 0.0 s: met'."""
    shown = benchmark("check_speed.py", "--files", "3", "--runs", "1")
    found = re.search(r"median ([\d.]+) s .*goal <= ([\d.]+) s: (met|MISSED)", shown)
    assert found is not None, shown
    assert found[2] == "0.009"
    assert found[3] == "MISSED"  # no process starts within 9 ms


@pytest.mark.parametrize(
    ("name", "args", "error"),
    [
        ("query_speed.py", ["--runs", "0"], "--runs must be 1 or more"),
        ("check_speed.py", ["--files", "0"], "--files must be 1 or more"),
        ("sweep_speed.py", ["--loop-kappas", "0"], "--loop-kappas must be 1 or more"),
        ("simulation_speed.py", ["--repeat", "0"], "--repeat must be 1 or more"),
        ("study_speed.py", ["--runs", "0"], "--runs must be 1 or more"),
        ("study_speed.py", ["--cases", "usual,fast"], "--cases: no case 'fast'; the cases are "
         "usual, harmonics, megahertz"),
        ("datasheet_speed.py", ["--motors", "0"], "--motors must be 1 or more"),
        ("two_sine_search.py", ["--limits", "0"], "--limits must be 1 or more"),
    ],
)  # fmt: skip
def test_a_benchmark_refuses_what_it_cannot_measure_in_one_line(
    name: str, args: list[str], error: str
) -> None:
    """No runs, files or motors ended in a traceback (no median of no data, a division
    by zero files, the first of no motors), after the benchmark's set-up; an unknown
    case of study_speed in a KeyError after the runs of those before it."""
    done = subprocess.run(
        [sys.executable, str(BENCHMARKS / name), *args],
        capture_output=True, text=True, timeout=60, check=False,
    )  # fmt: skip
    assert done.returncode == 2, done.stderr
    assert done.stderr.splitlines()[-1] == f"{name}: error: {error}"
    assert "Traceback" not in done.stderr
