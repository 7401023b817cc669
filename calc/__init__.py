"""inertia-calc: performance of piezoelectric inertia motors in their four ideal modes.

The Python API::

    from calc import load_motor, evaluate
    motor = load_motor("motors/hunstig2013.yaml")
    result = evaluate(motor, q=0.99)
    result.mode("continuous-slip-slip").velocity   # m/s

The names below are imported on first use, so that ``import calc.modes`` (pure numpy)
does not pull in pydantic, pint or ruamel.yaml. (The study of band-limited signals is
``calc.study.study``: a function of the package's own name would be hidden by its module.)
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

_EXPORTS = {
    "load_motor": "calc.motorfile",
    "parse_motor": "calc.motorfile",
    "Motor": "calc.motor",
    "evaluate": "calc.evaluation",
    "sweep": "calc.evaluation",
    "Evaluation": "calc.evaluation",
    "ModeResult": "calc.evaluation",
    "Sweep": "calc.evaluation",
    "Mode": "calc.modes",
    "InputError": "calc.errors",
    "check_requirements": "calc.requirements",
    "simulate_drive": "calc.study",
    "size": "calc.design",
    "Targets": "calc.design",
    "build_datasheet": "calc.report.context",
}

if TYPE_CHECKING:
    from calc.design import Targets, size
    from calc.errors import InputError
    from calc.evaluation import Evaluation, ModeResult, Sweep, evaluate, sweep
    from calc.modes import Mode
    from calc.motor import Motor
    from calc.motorfile import load_motor, parse_motor
    from calc.report.context import build_datasheet
    from calc.requirements import check_requirements
    from calc.study import simulate_drive

__all__ = [
    "Evaluation",
    "InputError",
    "Mode",
    "ModeResult",
    "Motor",
    "Sweep",
    "Targets",
    "__version__",
    "build_datasheet",
    "check_requirements",
    "evaluate",
    "load_motor",
    "parse_motor",
    "simulate_drive",
    "size",
    "sweep",
]


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'calc' has no attribute {name!r}")


def __dir__() -> list[str]:
    """The API above and the module's own dunders, for dir() and completion: the names
    the imports leave behind (Any, importlib) are none of it, and the exports are not yet
    imported."""
    return sorted({*__all__, *(name for name in globals() if name.startswith("__"))})
