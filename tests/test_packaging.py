"""The wheel: built from the tree, installed into a fresh venv, templates included; and
what `make` sets up before it (.ci/system-packages, the venv)."""

from __future__ import annotations

import ast
import importlib.metadata
import os
import shutil
import subprocess
import sys
import sysconfig
import tomllib
import venv
import zipfile
from pathlib import Path

import pytest
from conftest import PAPER_MOTOR, ROOT, require_tool
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name

# what a checkout holds besides its files: setuptools takes a build/ it finds as it is, so
# that a module deleted from calc/ but still in build/lib would be in the wheel; and the
# coverage data that the test run's workers (pytest-xdist) write into it as they end
NOT_THE_TREE = shutil.ignore_patterns(
    ".git", ".venv", "build", "dist", "*.egg-info", "__pycache__", ".*cache", ".hypothesis", "out",
    ".coverage", ".coverage.*", "htmlcov",
)  # fmt: skip


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The wheel built from a copy of the tree's own files, as from a clean clone."""
    tree = tmp_path_factory.mktemp("tree") / "inertia-calc"
    shutil.copytree(ROOT, tree, ignore=NOT_THE_TREE)
    dist = tree / "dist"
    subprocess.run(
        [sys.executable, "-m", "build", "--wheel", "--outdir", str(dist), str(tree)],
        check=True,
        capture_output=True,
    )
    return next(dist.glob("inertia_calc-*.whl"))


@pytest.mark.slow
def test_wheel_in_a_fresh_venv_finds_its_templates(wheel: Path, tmp_path: Path) -> None:
    fresh = tmp_path / "fresh"
    venv.create(fresh)  # without pip: this one installs into it (--python), 6 s less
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
        [sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps",
         "--no-index", "--quiet", str(wheel)],
        check=True, capture_output=True,
    )  # fmt: skip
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
def test_wheel_marks_the_package_as_typed(wheel: Path) -> None:
    """PEP 561: without calc/py.typed a user's mypy skipped the package ('module is
    installed, but missing library stubs or py.typed marker'), and every result of the
    API was Any to it."""
    with zipfile.ZipFile(wheel) as archive:
        assert "calc/py.typed" in archive.namelist()


@pytest.mark.slow
def test_the_wheel_holds_no_module_of_an_old_build(wheel: Path) -> None:
    """The wheel was built in the checkout, whose build/lib keeps every module it ever
    copied: one deleted from calc/ was still shipped, and imports of it still passed."""
    with zipfile.ZipFile(wheel) as archive:
        shipped = {name for name in archive.namelist() if name.startswith("calc/")}
    tree = {path.relative_to(ROOT).as_posix() for path in (ROOT / "calc").rglob("*.py")}
    tree.add("calc/templates/__init__.py")  # templates/ is shipped as calc.templates
    assert {name for name in shipped if name.endswith(".py")} == tree


def _stub_commands(folder: Path, stubs: dict[str, str]) -> dict[str, str]:
    """An environment whose PATH finds the shell scripts ``stubs`` first."""
    folder.mkdir()
    for name, body in stubs.items():
        (folder / name).write_text(f"#!/bin/sh\n{body}\n", encoding="utf-8")
        (folder / name).chmod(0o755)
    return {"PATH": f"{folder}:/usr/bin:/bin", "HOME": str(folder)}


@pytest.mark.parametrize("user", ["0", "1000"])
def test_system_packages_installs_without_questions_as_root_and_through_sudo(
    tmp_path: Path, user: str
) -> None:
    """DEBIAN_FRONTEND=noninteractive was set in front of sudo, which resets the
    environment (env_reset, its default): apt-get never saw it, and debconf could stop
    `make test` with a question at the terminal."""
    log = tmp_path / "apt-get.log"
    env = _stub_commands(tmp_path / "bin", {
        "id": f"echo {user}",
        "sudo": 'exec env -i PATH="$PATH" "$@"',  # what env_reset keeps of the caller's
        "dpkg-query": "exit 1",  # nothing installed
        "apt-get": f'echo "$* DEBIAN_FRONTEND=${{DEBIAN_FRONTEND:-}}" >> {log}',
    })  # fmt: skip
    done = subprocess.run(
        ["sh", str(ROOT / ".ci" / "system-packages"), "fonts-dejavu-core"],
        capture_output=True, text=True, env=env, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    calls = log.read_text(encoding="utf-8").splitlines()
    assert calls[0].startswith("update -qq")
    assert calls[1].startswith("install -y -qq --no-install-recommends fonts-dejavu-core")
    assert calls[1].endswith("DEBIAN_FRONTEND=noninteractive")


def test_system_packages_installs_the_others_when_apt_get_cannot_install_one(
    tmp_path: Path,
) -> None:
    """One package apt-get could not install (a release without it; Ubuntu's chromium, a
    snap) failed the install of the whole list, and `make test` stopped: without the
    fonts and WeasyPrint's libraries, where only the browser's tests needed the one."""
    log = tmp_path / "apt-get.log"
    env = _stub_commands(tmp_path / "bin", {
        "id": "echo 0",
        "dpkg-query": "exit 1",  # nothing installed
        "apt-get": f'echo "$*" >> {log}; case " $* " in *" chromium "*) exit 100;; esac',
    })  # fmt: skip
    done = subprocess.run(
        ["sh", str(ROOT / ".ci" / "system-packages"), "fonts-dejavu-core", "chromium", "git"],
        capture_output=True, text=True, env=env, check=False,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    installs = [call.split()[4:] for call in log.read_text(encoding="utf-8").splitlines()[1:]]
    assert installs == [["fonts-dejavu-core", "chromium", "git"], ["fonts-dejavu-core"],
                        ["chromium"], ["git"]]  # fmt: skip
    assert done.stderr.splitlines()[-1] == (
        "note: could not install: chromium (the README's System packages says what works"
        " without them)"
    )


def test_the_venv_make_sets_up_holds_the_constrained_versions() -> None:
    """`make constraints` upgrades pip and setuptools before it freezes them, the venv of
    `make demo` and `make test` only pip: it kept the setuptools of the Python's own
    release (65.5.0 with 3.11), not the one constrained. Looked at in the venv these
    tests run in, which `make test` made (``bin/.installed``, as on a fresh clone and in
    CI) with the recipe `make demo` runs, and the test tools besides: making another
    took a minute of the suite."""
    made = Path(sys.prefix) / "bin" / ".installed"
    if not made.exists():
        message = f"{sys.prefix} was not made by make (no {made.name})"
        if os.environ.get("CI"):
            pytest.fail(message)
        pytest.skip(message)
    frozen = subprocess.run(
        [sys.executable, "-m", "pip", "freeze", "--all", "--exclude-editable"],
        check=True, capture_output=True, text=True,
    ).stdout.split()  # fmt: skip
    constraints = (ROOT / ".ci" / "constraints.txt").read_text(encoding="utf-8").splitlines()
    assert {"pip", "setuptools"} <= {line.split("==")[0] for line in frozen}
    assert set(frozen) - set(constraints) == set()


def test_make_installs_venvs_ensurepip_where_debian_left_it_out(tmp_path: Path) -> None:
    """Debian's python3 comes without ensurepip (python3.11-venv has it): on a fresh
    machine `python3 -m venv` failed, and `make demo` and `make test` with it, though
    the README has `make` install the Debian packages it needs."""
    make = require_tool("make")
    log = tmp_path / "apt-get.log"
    env = _stub_commands(tmp_path / "bin", {
        "python3": f"""case "$*" in
            *ensurepip*) exit 1 ;;  # as without python3.X-venv
            "-m venv"*) echo venv >> {log}; exit 3 ;;  # stop there
            *) exec {sys.executable} "$@" ;;
        esac""",
        "id": "echo 0",
        "dpkg-query": "exit 1",
        "apt-get": f'echo "$*" >> {log}',
    })  # fmt: skip
    venv_folder = tmp_path / "venv"
    done = subprocess.run(
        [make, f"VENV={venv_folder}", "PYTHON=python3", f"{venv_folder}/bin/.installed"],
        cwd=ROOT, capture_output=True, text=True, env=env, check=False,
    )  # fmt: skip
    assert done.returncode != 0  # the venv stub stops it
    calls = log.read_text(encoding="utf-8").splitlines()
    package = f"python{sysconfig.get_python_version()}-venv"
    assert calls[1].startswith("install -y"), calls
    assert calls[1].endswith(f" {package}"), calls
    assert calls[2].startswith("venv"), calls


def test_make_constraints_that_fails_leaves_no_venv_behind(tmp_path: Path) -> None:
    """The venv of `make constraints` (some 700 MB) was removed only after it had
    succeeded: each failed install left one in the temporary folder."""
    make = require_tool("make")
    tree = tmp_path / "inertia-calc"
    shutil.copytree(ROOT, tree, ignore=NOT_THE_TREE)
    temporary = tmp_path / "tmp"
    temporary.mkdir()
    failing = tmp_path / "python"  # makes the venv without pip, whose install then fails
    failing.write_text(f'#!/bin/sh\nexec {sys.executable} "$@" --without-pip\n')
    failing.chmod(0o755)
    done = subprocess.run(
        [make, "constraints", f"PYTHON={failing}"],
        cwd=tree, capture_output=True, text=True, check=False,
        env={**os.environ, "TMPDIR": str(temporary)},
    )  # fmt: skip
    assert done.returncode != 0
    assert list(temporary.iterdir()) == []
    assert (tree / ".ci" / "constraints.txt").read_bytes() == (
        ROOT / ".ci" / "constraints.txt"
    ).read_bytes()


def _imported_names(folder: Path) -> set[str]:
    """The top-level names that the modules under ``folder`` import, leaving out an import
    made only where another failed (``except ImportError``: a fallback for older versions)
    and the relative ones."""
    names: set[str] = set()
    for path in folder.rglob("*.py"):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        fallbacks = {
            id(node)
            for handler in ast.walk(tree)
            if isinstance(handler, ast.ExceptHandler)
            for node in ast.walk(handler)
        }
        for node in ast.walk(tree):
            if id(node) in fallbacks:
                continue
            if isinstance(node, ast.Import):
                names.update(alias.name.partition(".")[0] for alias in node.names)
            elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
                names.add(node.module.partition(".")[0])
    return names


def _distributions_of(names: set[str], local: set[str]) -> set[str]:
    """The installed distributions (normalised names) that provide ``names``, leaving out
    the standard library's and the ``local`` modules."""
    providers = importlib.metadata.packages_distributions()
    foreign = names - set(sys.stdlib_module_names) - local - {"__future__"}
    unknown = sorted(name for name in foreign if name not in providers)
    assert not unknown, f"imported but installed by no distribution: {unknown}"
    return {canonicalize_name(dist) for name in foreign for dist in providers[name]}


def _declared(*groups: str) -> set[str]:
    project = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]
    lines = [*project["dependencies"]]
    for group in groups:
        lines += project["optional-dependencies"][group]
    return {canonicalize_name(Requirement(line).name) for line in lines}


def test_every_distribution_the_package_imports_is_a_declared_dependency() -> None:
    # one that is only a dependency's dependency (markupsafe of jinja2, cycler of
    # matplotlib) may be dropped by it in any release, and the import then fails
    imported = _distributions_of(_imported_names(ROOT / "calc"), local={"calc"})
    assert imported - _declared() == set()


def test_every_distribution_the_tests_import_is_declared_for_them() -> None:
    local = {path.stem for path in (ROOT / "tests").glob("*.py")} | {"calc"}
    imported = _distributions_of(_imported_names(ROOT / "tests"), local=local)
    assert imported - _declared("test") == set()
