"""Shared fixtures: the bundled motor, random motors, the installed command, tools."""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

import pytest
from hypothesis import settings

# CI runs the same examples every time (a failure there is reproducible, never chance);
# elsewhere every run explores new ones.
settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")

ROOT = Path(__file__).resolve().parent.parent
MOTORS = ROOT / "motors"
PAPER_MOTOR = MOTORS / "hunstig2013.yaml"
DATA = Path(__file__).resolve().parent / "data"
sys.path.insert(0, str(Path(__file__).resolve().parent))


def require_tool(name: str) -> str:
    """Path of an external program; skip without it, but fail under CI=1."""
    found = shutil.which(name)
    if found is None:
        message = f"{name} is not installed (make test installs it with apt-get)"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    return found


@pytest.fixture(scope="session")
def paper_motor():  # type: ignore[no-untyped-def]
    from calc.motorfile import load_motor

    return load_motor(PAPER_MOTOR)


@pytest.fixture(scope="session")
def inertia_command() -> str:
    """The installed `inertia` console script of this environment."""
    candidate = Path(sys.executable).parent / "inertia"
    if candidate.exists():
        return str(candidate)
    found = shutil.which("inertia")
    if found is None:
        pytest.fail("the `inertia` command is not installed; run `pip install -e .`")
    return found
