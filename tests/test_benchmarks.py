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
