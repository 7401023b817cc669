"""The package's top level: the names of its Python API, imported on first use."""

from __future__ import annotations

import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import pytest
from conftest import ROOT

import calc


@pytest.mark.parametrize("name", calc.__all__)
def test_every_name_of_the_api_is_there(name: str) -> None:
    assert getattr(calc, name) is not None


def test_dir_lists_the_api_and_not_what_its_imports_leave_behind() -> None:
    """dir(calc) listed Any, TYPE_CHECKING and importlib, and none of the API, whose names
    are imported on first use: completion offered the wrong names."""
    listed = dir(calc)
    assert set(calc.__all__) <= set(listed)
    assert not {"Any", "TYPE_CHECKING", "importlib", "annotations"} & set(listed)
    assert "__doc__" in listed
    assert "__version__" in listed


def test_an_unknown_name_is_an_attribute_error() -> None:
    with pytest.raises(AttributeError, match=r"^module 'calc' has no attribute 'evaluat'$"):
        calc.evaluat  # noqa: B018


def test_importing_the_formulas_leaves_pydantic_unimported() -> None:
    """The promise of calc/__init__.py: ``import calc.modes`` is numpy only."""
    code = "import sys, calc.modes; print(sorted({'pydantic', 'pint', 'ruamel'} & {*sys.modules}))"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "[]"


def _entry_points() -> list[tuple[str, Callable[[object], object]]]:
    from calc.study import study

    return [
        ("evaluate", lambda motor: calc.evaluate(motor)),
        ("sweep", lambda motor: calc.sweep(motor, [2.0])),
        ("size", lambda motor: calc.size(motor, calc.Targets(0.05))),
        ("simulate_drive", lambda motor: calc.simulate_drive(motor, "discrete-stick-slip")),
        ("study", lambda motor: study(motor, 5000.0)),
        ("check_requirements", lambda motor: calc.check_requirements(motor)),
        ("build_datasheet", lambda motor: calc.build_datasheet(motor)),
    ]


LOAD = r"read the file with calc\.load_motor"
PARSE = r"read a motor file's YAML text with calc\.parse_motor"


@pytest.mark.parametrize(
    ("given", "told"),
    [
        ("motors/x.yaml", r"not the str 'motors/x\.yaml'; " + LOAD + r"\('motors/x\.yaml'\)$"),
        (Path("motors/x.yaml"), r"not the path 'motors/x\.yaml'; " + LOAD),
        ("name: x\nstroke: 25 um\n", r"not the str 'name: x\\nstroke: 25 um\\n'; " + PARSE),
        ({"name": "x"}, r"not a dict; " + PARSE),
        (None, r"not None; such as calc\.load_motor\('motors/x\.yaml'\) gives$"),
    ],
)
@pytest.mark.parametrize(("name", "call"), _entry_points(), ids=[n for n, _ in _entry_points()])
def test_an_entry_point_given_no_motor_says_how_to_get_one(
    name: str, call: Callable[[object], object], given: object, told: str
) -> None:
    """A path or a file's text where a Motor belongs was an AttributeError from deep
    inside ("'str' object has no attribute 'drive'"), which named neither."""
    with pytest.raises(TypeError, match=r"^motor: expected a calc\.Motor, " + told):
        call(given)


def test_size_given_no_targets_says_what_they_are(paper_motor: calc.Motor) -> None:
    """size(motor, {"velocity": 0.05}) was "'dict' object has no attribute 'velocity'"."""
    with pytest.raises(TypeError, match=r"^targets: expected a calc\.Targets, not a dict; such as"):
        calc.size(paper_motor, {"velocity": 0.05})  # type: ignore[arg-type]


@pytest.mark.slow
def test_a_users_script_of_the_documented_calls_passes_mypy_strict(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """sweep takes "any array or iterator" of kappas (README), and reads a generator to its
    end, but its hint was numpy's ArrayLike alone, which a user's mypy --strict refused a
    generator. Errors inside calc are left to `make lint` (a user's mypy is silent on an
    installed package's): only the script's own are looked at."""
    from mypy import api

    monkeypatch.chdir(ROOT)  # where mypy finds calc: not through the editable install's hook
    script = tmp_path / "user.py"
    script.write_text(
        "from calc import load_motor, sweep\n"
        "motor = load_motor('motors/hunstig2013.yaml')\n"
        "sweep(motor, (0.5 * k for k in range(1, 9)))\n"
        "sweep(motor, iter([0.5, 2.0]))\n"
        "sweep(motor, [0.5, 1.0, 2.0, 4.0])\n",
        encoding="utf-8",
    )
    out, err, _ = api.run(
        ["--strict", "--follow-imports=silent", "--cache-dir", str(tmp_path / "cache"),
         str(script)]
    )  # fmt: skip
    assert [line for line in out.splitlines() if line.startswith(str(script))] == [], err
