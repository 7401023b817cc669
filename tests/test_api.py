"""The package's top level: the names of its Python API, imported on first use."""

from __future__ import annotations

import subprocess
import sys

import pytest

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
