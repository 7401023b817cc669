"""Requirements of a motor file, checked against its evaluation.

Every requirement of the file's ``requirements`` section is checked for every mode at its
operating point, in each direction asked for (``direction: positive`` by default,
``negative`` or ``both``); so are the actuator's limits (``actuator.max_frequency``,
``actuator.max_acceleration``), since an operating point beyond them is not one the
motor can run at. A mode *meets* the requirements when every check passes in every
direction asked for. The motor passes when the mode named by ``requirements.mode`` meets
them, or, without one, when at least one mode does.
"""

from __future__ import annotations

import operator
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from decimal import Decimal

from calc.evaluation import Evaluation, ModeResult, evaluate
from calc.modes import Mode, numbers_apart, plain_exponent
from calc.motor import Direction, Motor, check_motor
from calc.ranking import best_first
from calc.units import Measured, readable_unit


@dataclass(frozen=True)
class Check:
    """One requirement (or actuator limit) against one mode in one direction."""

    field: str
    """Where it is written: 'requirements.min_velocity', 'actuator.max_frequency'."""
    quantity: str
    """What is compared: 'velocity', 'startup_time', ... (keys of the JSON mode entry)."""
    value: float
    """The mode's value, SI."""
    limit: float
    """The limit, SI."""
    bound: str
    """'min' or 'max'."""
    passed: bool
    unit: str
    """The unit the limit is written in ('' for plain numbers)."""
    scale: float
    """SI value of one ``unit``."""
    written: float | None = None
    """The limit as the file writes it, in ``unit`` ('10 g0': 10, where limit / scale
    gives 10.000000000000002); None for plain numbers."""
    shown_unit: str | None = None
    """The unit a person is shown value and limit in, where ``unit`` would read badly
    (0.0003531 mm shown as 0.3531 um: :func:`calc.units.readable_unit`); None: ``unit``."""
    shown_scale: float | None = None
    """SI value of one ``shown_unit``."""

    @property
    def limit_in_unit(self) -> float:
        return self.written if self.written is not None else self.limit / self.scale

    def in_shown_unit(self, as_written: bool = False) -> tuple[str, float, float]:
        """The unit value and limit are shown in, its scale, and the limit in it."""
        if as_written or self.shown_unit is None or self.shown_scale is None:
            return self.unit, self.scale, self.limit_in_unit
        if self.written is None:
            return self.shown_unit, self.shown_scale, self.limit / self.shown_scale
        # the limit's digits as written, the decimal point moved (0.0001 mm: 0.1 um)
        ratio = Decimal(repr(self.scale)) / Decimal(repr(self.shown_scale))
        return self.shown_unit, self.shown_scale, float(Decimal(repr(self.written)) * ratio)

    def compared(self, whole: bool = False, as_written: bool = False) -> tuple[str, str, str]:
        """('39.37', '<', '50'): the value, how it compares and the limit, in the file's
        unit (or, unless ``as_written``, in ``shown_unit`` where it has one); a failing
        value never reads as its limit, nor on its other side, and a limit the file writes
        is shown with all its digits ('2226.995', not '2226.99'). With ``whole``, large
        numbers are written in full, without an exponent (:func:`calc.modes.in_full`)."""
        relation = (
            ("≥" if self.bound == "min" else "≤")
            if self.passed
            else ("<" if self.bound == "min" else ">")
        )
        _, scale, limit = self.in_shown_unit(as_written)
        value = self.value / scale
        written = self.written is not None  # the limit's digits as the file writes them
        if value == limit and self.value != self.limit:  # apart in SI, equal in the unit
            limit = self.limit / scale  # divided alike, so that digits can tell them
            written = False
        shown, bound = numbers_apart(value, limit, whole, written)
        return shown, relation, bound

    def value_text(self, as_written: bool = False) -> str:
        """The value as :meth:`compared` writes it (large numbers in full), with at least
        4 significant digits, trailing zeros kept as in the tables: 96.20, not 96.2."""
        text = self.compared(whole=True, as_written=as_written)[0]
        padded = f"{float(text):#.4g}"
        if "e+" in padded or float(padded) != float(text):  # a whole number; more digits
            return text
        return plain_exponent(padded.replace(".e", "e").rstrip("."))

    def unit_shown(self, as_written: bool = False) -> str:
        """The unit :meth:`compared` writes value and limit in."""
        return self.in_shown_unit(as_written)[0]

    def describe(self, as_written: bool = False) -> str:
        """'velocity 39.37 mm/s < min 50 mm/s', in the file's units (or in ``shown_unit``,
        unless ``as_written``); the value with the digits of the datasheet's checks table
        (:meth:`value_text`: 'rod_acceleration 96.20 m/s^2', not 96.2), a large number
        in full, as the datasheet writes it ('frequency 133617 rpm > max 120000 rpm')."""
        _, relation, bound = self.compared(whole=True, as_written=as_written)
        shown = self.value_text(as_written)
        unit = self.unit_shown(as_written)
        unit = f" {unit}" if unit else ""
        return f"{self.quantity} {shown}{unit} {relation} {self.bound} {bound}{unit}"


@dataclass(frozen=True)
class ModeVerdict:
    """The checks of one mode in one direction."""

    mode: Mode
    direction: Direction
    checks: tuple[Check, ...]

    @property
    def passed(self) -> bool:
        return all(check.passed for check in self.checks)

    @property
    def failures(self) -> tuple[Check, ...]:
        return tuple(check for check in self.checks if not check.passed)


@dataclass(frozen=True)
class Verdict:
    """The requirements of a motor, checked."""

    motor: Motor
    directions: tuple[Direction, ...]
    required_mode: Mode | None
    verdicts: tuple[ModeVerdict, ...]
    evaluations: tuple[Evaluation, ...]

    @property
    def has_requirements(self) -> bool:
        """False where the file states neither requirements nor actuator limits."""
        return any(v.checks for v in self.verdicts)

    def of(self, mode: Mode) -> tuple[ModeVerdict, ...]:
        """The verdicts of one mode, one per direction."""
        return tuple(v for v in self.verdicts if v.mode is mode)

    @property
    def meeting(self) -> tuple[Mode, ...]:
        """The modes that meet every check in every direction, in the paper's order."""
        candidates = [self.required_mode] if self.required_mode else list(Mode)
        return tuple(m for m in candidates if all(v.passed for v in self.of(m)))

    @property
    def passed(self) -> bool:
        return bool(self.meeting)

    @property
    def closest(self) -> Mode:
        """The mode to report failures of: the required one, else the one failing the
        fewest checks (on a tie the faster one, each counted with its slower direction, as
        the recommendation counts a mode)."""
        if self.required_mode is not None:
            return self.required_mode
        return self.closest_modes[0]

    @property
    def closest_modes(self) -> tuple[Mode, ...]:
        """The modes failing the fewest checks, fastest first (:attr:`closest` first)."""
        fewest = min(self.failure_count(m) for m in Mode)
        return self.fastest_first(m for m in Mode if self.failure_count(m) == fewest)

    def failure_count(self, mode: Mode) -> int:
        """The checks ``mode`` fails, in every direction checked."""
        return sum(len(v.failures) for v in self.of(mode))

    def fastest_first(self, modes: Iterable[Mode]) -> tuple[Mode, ...]:
        """``modes`` fastest first, each counted with its slower direction; modes whose
        velocities tie, as the ranking ties them, in the paper's order, as the ranking
        lists them (not by a unit in the last place)."""
        modes = list(modes)
        return best_first({m: self.slower_velocity(m) for m in modes}, modes)

    def slower_velocity(self, mode: Mode) -> float:
        """The velocity of ``mode`` in the slower of the directions checked, with which a
        mode is counted where both are."""
        return min(e.mode(mode).velocity for e in self.evaluations)


# requirement field -> (quantity of the mode result, bound)
REQUIREMENTS: dict[str, tuple[str, str]] = {
    "min_velocity": ("velocity", "min"),
    "max_startup_time": ("startup_time", "max"),
    "min_smoothness": ("smoothness", "min"),
    "max_frequency": ("frequency", "max"),
    "min_step": ("step", "min"),
    "max_step": ("step", "max"),
}
LIMITS: dict[str, tuple[str, str]] = {
    "max_frequency": ("frequency", "max"),
    "max_acceleration": ("rod_acceleration", "max"),
}
_COMPARE: dict[str, Callable[[float, float], bool]] = {"min": operator.ge, "max": operator.le}


def _checks(motor: Motor, result: ModeResult) -> tuple[Check, ...]:
    checks = []
    sections = (("requirements", motor.requirements, REQUIREMENTS),
                ("actuator", motor.actuator, LIMITS))  # fmt: skip
    for section, model, fields in sections:
        if model is None:
            continue
        for name, (quantity, bound) in fields.items():
            limit = getattr(model, name)
            if limit is None:
                continue
            value = getattr(result, quantity)
            measured = isinstance(limit, Measured)
            unit, scale = (limit.unit, limit.scale) if measured else ("", 1.0)
            written = float(limit.number) if measured else None
            checks.append(
                Check(f"{section}.{name}", quantity, value, float(limit), bound,
                      _COMPARE[bound](value, float(limit)), unit, scale, written)
            )  # fmt: skip
    return tuple(checks)


def check_requirements(motor: Motor, *, q: float = 0.99) -> Verdict:
    """Check the motor's requirements and actuator limits in every mode.

    Parameters
    ----------
    motor : Motor
    q : float
        Start-up threshold for ``max_startup_time`` (the paper's T p_0.99 by default).

    Returns
    -------
    Verdict

    Raises
    ------
    InputError
        For a ``q`` out of range, as :func:`calc.evaluation.evaluate` says of it.
    TypeError
        For a ``motor`` that is no Motor (a path: read it with :func:`calc.load_motor`).
    """
    motor = check_motor(motor)
    wanted = motor.requirements.direction if motor.requirements else "positive"
    directions: tuple[Direction, ...] = ("positive", "negative") if wanted == "both" else (wanted,)
    evaluations = tuple(evaluate(motor, direction=d, q=q) for d in directions)
    verdicts = tuple(
        ModeVerdict(result.mode, evaluation.direction, _checks(motor, result))
        for evaluation in evaluations
        for result in evaluation.modes
    )
    required = motor.requirements.mode if motor.requirements else None
    return Verdict(motor, directions, required, _readable(verdicts), evaluations)


def _readable(verdicts: tuple[ModeVerdict, ...]) -> tuple[ModeVerdict, ...]:
    """The verdicts with each check's ``shown_unit``: one per field, for its limit and
    every mode's value in every direction, so that a check reads in one unit in the
    FAIL line and in the datasheet's row, limit and values alike."""
    by_field: dict[str, list[Check]] = {}
    for verdict in verdicts:
        for check in verdict.checks:
            by_field.setdefault(check.field, []).append(check)
    shown = {}
    for field, checks in by_field.items():
        first = checks[0]
        if first.unit:
            values = [first.limit, *(c.value for c in checks)]
            unit, scale = readable_unit(first.unit, first.scale, values)
            if unit != first.unit:
                shown[field] = (unit, scale)
    if not shown:
        return verdicts
    return tuple(
        replace(v, checks=tuple(
            replace(c, shown_unit=shown[c.field][0], shown_scale=shown[c.field][1])
            if c.field in shown else c
            for c in v.checks
        ))
        for v in verdicts
    )  # fmt: skip
