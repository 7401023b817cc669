"""The wheel: built from the tree, installed into a fresh venv, templates included."""

from __future__ import annotations

import subprocess
import sys
import sysconfig
import venv
import zipfile
from pathlib import Path

import pytest
from conftest import PAPER_MOTOR, ROOT


@pytest.mark.slow
def test_wheel_in_a_fresh_venv_finds_its_templates(tmp_path: Path) -> None:
    dist = tmp_path / "dist"
    subprocess.run(
        [sys.executable, "-m", "build", "--wheel", "--outdir", str(dist), str(ROOT)],
        check=True,
        capture_output=True,
    )
    wheel = next(dist.glob("inertia_calc-*.whl"))
    fresh = tmp_path / "fresh"
    venv.create(fresh, with_pip=True)
    python = fresh / "bin" / "python"
    # the dependencies come from this environment; calc itself only from the wheel
    site = subprocess.run(
        [str(python), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout.strip()
    (Path(site) / "outer.pth").write_text(sysconfig.get_path("purelib") + "\n")
    subprocess.run(
        [str(python), "-m", "pip", "install", "--no-deps", "--no-index", "--quiet", str(wheel)],
        check=True,
        capture_output=True,
    )
    where = subprocess.run(
        [str(python), "-c", "import calc.templates; print(calc.templates.__file__)"],
        check=True,
        capture_output=True,
        text=True,
        cwd=tmp_path,
    ).stdout
    assert where.startswith(site), where
    done = subprocess.run(
        [str(fresh / "bin" / "inertia"), "modes", str(PAPER_MOTOR), "--format", "markdown"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert "| continuous-slip-slip | 2 | 247.975 | 449.035 |" in done.stdout  # from modes.md.j2


@pytest.mark.slow
def test_wheel_marks_the_package_as_typed(tmp_path: Path) -> None:
    """PEP 561: without calc/py.typed a user's mypy skipped the package ('module is
    installed, but missing library stubs or py.typed marker'), and every result of the
    API was Any to it."""
    subprocess.run(
        [sys.executable, "-m", "build", "--wheel", "--outdir", str(tmp_path), str(ROOT)],
        check=True,
        capture_output=True,
    )
    wheel = next(tmp_path.glob("inertia_calc-*.whl"))
    with zipfile.ZipFile(wheel) as archive:
        assert "calc/py.typed" in archive.namelist()
