"""inertia-calc: performance of piezoelectric inertia motors in their four ideal modes.

The Python API::

    from calc import load_motor, evaluate
    motor = load_motor("motors/hunstig2013.yaml")
    result = evaluate(motor, q=0.99)
    result.mode("continuous-slip-slip").velocity   # m/s

The names below are imported on first use, so that ``import calc.modes`` (pure numpy)
does not pull in pydantic, pint or ruamel.yaml.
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
}

if TYPE_CHECKING:
    from calc.errors import InputError
    from calc.evaluation import Evaluation, ModeResult, Sweep, evaluate, sweep
    from calc.modes import Mode
    from calc.motor import Motor
    from calc.motorfile import load_motor, parse_motor

__all__ = [
    "Evaluation",
    "InputError",
    "Mode",
    "ModeResult",
    "Motor",
    "Sweep",
    "__version__",
    "evaluate",
    "load_motor",
    "parse_motor",
    "sweep",
]


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module 'calc' has no attribute {name!r}")
