"""Sizing a motor file for targets: the result object, JSON and table of `inertia size`.

:func:`size` asks :mod:`calc.sizing` where each mode meets the targets as one parameter
varies (kappa, the stroke, the contact force or the slider mass), then evaluates the motor
at each answer with :func:`calc.evaluation.evaluate`: the indicators reported are the
core's own, so every answer is checked by construction. Each closed end of a range is
moved inward by the few units in the last place that the root finding may leave it
outside, to where the core's evaluation meets every target; in words and tables the ends
are rounded inward too (a least kappa of 0.28454429 is said as 0.2846), so that a value
copied from the output meets the targets. With an ``actuator`` section it
also gives, per mode, the fastest operating point over kappa within the limits and
whether the targets fit under them.

Where a mode cannot meet the targets the answer says why in one plain sentence: the
target no admissible value reaches on its own (with the best value there is, where, and
the equation that limits it), or, where each is reachable alone, where each holds.
"""

from __future__ import annotations

import functools
import io
import math
import re
import textwrap
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Any

from calc.accelerations import incline
from calc.errors import InputError, one_of, shortened
from calc.evaluation import (
    DEFAULT_Q,
    LimitCheck,
    ModeResult,
    check_criterion,
    check_direction,
    check_kappa,
    check_modes,
    check_q,
    evaluate,
    motor_summary,
)
from calc.modes import (
    MAX_KAPPA,
    MIN_KAPPA,
    Mode,
    Toward,
    exact_number,
    input_kappa_range,
    kappa_text,
    of_mode,
    outside,
    plain_exponent,
    real_number,
    rounded_toward,
    short_number,
)
from calc.motor import (
    MAX_FORCE,
    MAX_LENGTH,
    MAX_MASS,
    MAX_SPECIFIC_FRICTION,
    MIN_LENGTH,
    MIN_SPECIFIC_FRICTION,
    Direction,
    Motor,
    check_motor,
)
from calc.sizing import (
    NUDGE,
    VARIES,
    Bound,
    Extreme,
    Indicator,
    ModeSizing,
    MotorParameters,
    Sense,
    Solution,
    Span,
    Vary,
    actuator_force,
    fastest_within,
    intersect_spans,
    peak_rod_velocity,
    size_mode,
)
from calc.startup import Criterion
from calc.tables import CRITERION_TEXT, other_direction
from calc.templating import significant
from calc.units import Measured, of_another_kind, pretty_unit, readable_unit

MODES: tuple[Mode, ...] = tuple(Mode)
CONFIRM_STEPS = 64
"""Units in the last place an end of a range may be moved to where the targets hold."""
NUDGE_REACH = 1e-9
"""How far (relative) beyond them an end is looked for where a root is less precise."""
FEW_FLOATS = 2 * CONFIRM_STEPS + 1
"""The most floats of a range that the core's evaluation may meet at none of, the range
then dropped (see ``_Context.confirm``)."""
STARTUP_TARGETS = (1e-12, 1e6)  # s; far outside, the start-up search over- or underflows
AT_LEVEL = 1e-12
"""Relative distance within which a value found at a target or limit (by root finding,
some units in the last place off) is said to be at it."""

# target -> (indicator, sense)
TARGETS: dict[str, tuple[Indicator, Sense]] = {
    "velocity": ("velocity", "min"),
    "startup_time": ("startup_time", "max"),
    "smoothness": ("smoothness", "min"),
}
UNITS: dict[Vary, str] = {"kappa": "", "stroke": "m", "contact_force": "N", "slider_mass": "kg"}
_NAMES: dict[Vary, str] = {
    "kappa": "kappa", "stroke": "stroke", "contact_force": "contact force",
    "slider_mass": "slider mass",
}  # fmt: skip
_LEAST: dict[Vary, str] = {
    "kappa": "least kappa", "stroke": "least stroke", "contact_force": "least contact force",
    "slider_mass": "heaviest slider",
}  # fmt: skip


@dataclass(frozen=True)
class Targets:
    """What a mode must achieve (SI units; a :class:`Measured` of the target's kind keeps
    the unit written)."""

    velocity: float
    """v̄∞ at least [m/s]."""
    startup_time: float | None = None
    """T p_q at most [s]."""
    smoothness: float | None = None
    """ς∞ at least [-]."""

    def bounds(self) -> list[Bound]:
        found = []
        for name, (indicator, sense) in TARGETS.items():
            level = getattr(self, name)
            if level is not None:
                found.append(Bound(indicator, sense, float(level)))
        return found

    def to_dict(self) -> dict[str, float | None]:
        return {n: None if getattr(self, n) is None else float(getattr(self, n)) for n in TARGETS}


def check_targets(targets: Targets, fields: dict[str, str] | None = None) -> Targets:
    """Raise InputError unless every target is a positive finite number (a
    :class:`Measured` one of the target's kind), and a start-up time one that can be
    sized; ``fields`` names the targets in messages (default: as :class:`Targets` does)."""
    named = fields or {}
    for name in TARGETS:
        level = getattr(targets, name)
        if level is None and name == "velocity":  # the one target every sizing needs
            raise InputError.single(
                "is required; a target is in SI units (m/s, s), or a calc.units.Measured, "
                "such as Targets(velocity=0.05)",
                field=named.get(name, name),
            )
        if level is None:
            continue
        number = real_number(level)
        if number is None:
            raise InputError.single(
                f"{shortened(repr(level))} is not a number; a target is in SI units "
                "(m/s, s), or a calc.units.Measured",
                field=named.get(name, name),
            )
        wrong = of_another_kind(level, _TARGET_KINDS[name], SMOOTHNESS_TARGET)
        if wrong is not None:
            raise InputError.single(wrong, field=named.get(name, name))
        rule = target_broken(number)  # an int past float, 10**400, reads as inf
        if rule is not None:
            raise InputError.single(
                f"{short_number(number)} is out of range: {rule}", field=named.get(name, name)
            )
    low, high = STARTUP_TARGETS
    if targets.startup_time is not None and not low <= targets.startup_time <= high:
        raise InputError.single(
            f"{outside(targets.startup_time, low, high)} s is out of range: a start-up time is "
            f"sized from {short_number(low)} s to {short_number(high)} s",
            field=named.get("startup_time", "startup_time"),
        )
    return targets


_TARGET_KINDS: dict[str, str | None] = {
    "velocity": "velocity",
    "startup_time": "time",
    "smoothness": None,
}
"""The kind of quantity (a key of :data:`calc.units.KINDS`) of each target; None for a
plain number."""
SMOOTHNESS_TARGET = "a smoothness target is a plain number, such as 1.6"


def target_broken(target: float) -> str | None:
    """The rule that a target breaks, for a message; None where it is positive and finite."""
    if math.isfinite(target) and target > 0:
        return None
    return "a target must be positive and finite"


def check_vary(motor: Motor, vary: str, field: str = "vary") -> Vary:
    """Raise InputError unless ``vary`` names a parameter that can be sized for ``motor``."""
    known = one_of(vary, VARIES, field)
    if known == "slider_mass" and motor.contact_force == 0.0:
        raise InputError.single(
            "with contact_force 0 N the slider mass cancels out of every acceleration "
            "(F_c / m_S = -g cos(gamma)); vary kappa, stroke or contact_force",
            field=field,
        )
    return known


@dataclass(frozen=True)
class Figures:
    """What the drive must deliver at an answer (SI units)."""

    frequency: float
    """Drive frequency 1/T [Hz]."""
    peak_rod_velocity: float
    """sqrt(2 x_R,max a_R) at the end of the acceleration phase [m/s]."""
    actuator_force: float
    """Largest force on the rod over a period, but for the pull-back [N]
    (:func:`calc.sizing.actuator_force`)."""
    actuator_force_min: float
    """Smallest force there, steady state [N]; negative: the actuator must pull."""

    def to_dict(self) -> dict[str, float]:
        return {
            "frequency": self.frequency,
            "peak_rod_velocity": self.peak_rod_velocity,
            "actuator_force": self.actuator_force,
            "actuator_force_min": self.actuator_force_min,
        }


def _ranges(spans: Sequence[Span]) -> list[dict[str, Any]]:
    """The ranges of the JSON answer: where the targets hold."""
    return [
        {"low": _finite(s.low), "high": _finite(s.high), "low_included": s.low_closed,
         "high_included": s.high_closed}
        for s in spans
    ]  # fmt: skip


@dataclass(frozen=True)
class LimitSizing:
    """A mode against the actuator's limits."""

    max_frequency: float | None
    max_acceleration: float | None
    fastest: ModeResult | None
    """The highest-velocity operating point over kappa within the limits, for the motor
    as written; None where no kappa keeps within them."""
    fastest_attained: bool
    """False where that point is an open end (kappa -> 1+): ``fastest`` is just inside."""
    fit: ModeSizing
    """The sizing with the limits as further bounds: where the targets fit under them."""
    reason: str | None
    """Why the targets do not fit under the limits, or None."""
    statement: str
    """Both in one sentence."""

    @property
    def fits(self) -> bool:
        """Whether the targets fit under the limits at values the tool takes."""
        return self.fit.feasible and self.reason is None

    def to_dict(self, within: LimitCheck | None) -> dict[str, Any]:
        fastest = self.fastest
        return {
            "max_frequency": self.max_frequency,
            "max_acceleration": self.max_acceleration,
            "within_limits": None if within is None else {
                "frequency": within.frequency_ok, "acceleration": within.acceleration_ok,
            },
            "fastest": None if fastest is None else {
                "kappa": fastest.kappa, "attained": self.fastest_attained,
                "frequency": fastest.frequency, "velocity": fastest.velocity,
                "rod_acceleration": fastest.rod_acceleration,
            },
            "targets_fit": self.fits,
            "value": _finite(self.fit.value),
            "attained": self.fit.attained if self.fits else None,
            "ranges": _ranges(self.fit.spans) if self.fits else [],
            "reason": self.reason,
        }  # fmt: skip


@dataclass(frozen=True)
class ModeAnswer:
    """One mode sized for the targets."""

    mode: Mode
    sizing: ModeSizing
    result: ModeResult | None
    """The core's indicators at the answer (at ``sizing.evaluation_point``), or None."""
    figures: Figures | None
    limits: LimitSizing | None
    reason: str | None
    """Why no value of the parameter meets the targets, or None."""
    statement: str
    """The answer in one sentence: the least demanding value and where the targets hold,
    or the reason."""

    @property
    def feasible(self) -> bool:
        """Whether a value meets the targets and is one the tool takes: one the targets
        need beyond a motor file's bounds or the largest kappa has a reason instead."""
        return self.sizing.feasible and self.reason is None

    def to_dict(self, vary: Vary) -> dict[str, Any]:
        sizing, top = self.sizing, self.sizing.max_velocity
        return {
            "mode": str(self.mode),
            "feasible": self.feasible,
            "value": _finite(sizing.value),
            "unit": UNITS[vary],
            "indicators": None if self.result is None else self.result.to_dict(),
            "reason": self.reason,
            "attained": sizing.attained if self.feasible else None,
            "evaluated_at": _finite(sizing.evaluation_point),
            "ranges": _ranges(sizing.spans),
            "figures": None if self.figures is None else self.figures.to_dict(),
            "max_velocity": {
                "value": _finite(top.value), "at": _finite(top.at), "attained": top.attained,
            },
            "unreachable": [b.indicator for b in sizing.unreachable],
            "statement": self.statement,
            "limits": None if self.limits is None else self.limits.to_dict(
                None if self.result is None else self.result.limits
            ),
        }  # fmt: skip


@dataclass(frozen=True)
class Sizing:
    """Every mode asked for, sized for the targets."""

    motor: Motor
    targets: Targets
    vary: Vary
    direction: Direction
    q: float
    startup_criterion: Criterion
    stick_slip_kappa: float
    slip_slip_kappa: float
    """The operating points where kappa is not varied."""
    answers: tuple[ModeAnswer, ...]
    conclusion: str | None
    """What the velocity limits over kappa say (the paper's central result), or None."""
    shown_unit: tuple[str, float] | None = None
    """The unit (and its SI value) the table shows the varied parameter in where the
    file's would read badly (0.0003531 mm: 0.3531 um; :func:`calc.units.readable_unit`),
    or None; the JSON keeps SI units and its sentences the file's unit."""
    shown_answers: tuple[ModeAnswer, ...] = ()
    """``answers`` with their sentences in ``shown_unit``, where it is given."""

    def answer(self, mode: Mode | str) -> ModeAnswer:
        """The answer of one mode (:func:`calc.modes.of_mode`)."""
        return of_mode(self.answers, mode)

    def to_dict(self) -> dict[str, Any]:
        """The JSON of `inertia size --format json` (SI units; null where unbounded)."""
        return {
            "motor": motor_summary(self.motor),
            "targets": self.targets.to_dict(),
            "vary": self.vary,
            "direction": self.direction,
            "q": self.q,
            "startup_criterion": self.startup_criterion,
            "modes": [answer.to_dict(self.vary) for answer in self.answers],
            "conclusion": self.conclusion,
        }


def _finite(value: float | None) -> float | None:
    return None if value is None or not math.isfinite(value) else float(value)


# -- sizing ------------------------------------------------------------------------------


def _parameters(motor: Motor, direction: Direction, stick: float, slip: float) -> MotorParameters:
    gamma = float(motor.orientation) if direction == "positive" else -float(motor.orientation)
    return MotorParameters(
        stroke=float(motor.stroke), rod_mass=float(motor.rod_mass),
        slider_mass=float(motor.slider_mass), contact_force=float(motor.contact_force),
        static_friction=motor.friction.static, dynamic_friction=motor.friction.dynamic,
        gravity=float(motor.gravity), orientation=gamma, stick_slip_kappa=stick,
        slip_slip_kappa=slip,
    )  # fmt: skip


def _limit_bounds(motor: Motor) -> list[Bound]:
    """The actuator's limits as bounds: f <= f_max as T >= 1/f_max, and a_R <= a_max."""
    actuator = motor.actuator
    bounds = []
    if actuator is not None and actuator.max_frequency is not None:
        bounds.append(Bound("period", "min", 1.0 / float(actuator.max_frequency)))
    if actuator is not None and actuator.max_acceleration is not None:
        bounds.append(Bound("rod_acceleration", "max", float(actuator.max_acceleration)))
    return bounds


def size(
    motor: Motor,
    targets: Targets,
    *,
    vary: str = "kappa",
    modes: Sequence[Mode | str] = MODES,
    direction: str = "positive",
    q: float = DEFAULT_Q,
    startup_criterion: str = "paper",
    stick_slip_kappa: float | None = None,
    slip_slip_kappa: float | None = None,
) -> Sizing:
    """Size each mode of ``motor`` for ``targets`` by varying one parameter.

    Parameters
    ----------
    motor : Motor
    targets : Targets
        v̄∞ at least, and optionally T p_q at most and ς∞ at least.
    vary : {"kappa", "stroke", "contact_force", "slider_mass"}
        The parameter sized; least demanding is the smallest kappa (drive acceleration),
        stroke or contact force, or the heaviest slider.
    modes : sequence of Mode or str
        The modes sized, as Mode or by id; default all four.
    direction : {"positive", "negative"}
    q, startup_criterion
        Start-up threshold and criterion of T p_q, as for :func:`calc.evaluate`.
    stick_slip_kappa, slip_slip_kappa : float, optional
        Operating points where kappa is not varied; default: the motor's ``drive``.
        Given with ``vary="kappa"``, which sizes kappa itself, an InputError.

    Returns
    -------
    Sizing

    Raises
    ------
    InputError
        For an option out of range, or an operating point given with ``vary="kappa"``.
    ValueError
        For a name in ``modes`` that is no mode, or a mode given twice.
    TypeError
        For a ``motor`` that is no Motor, or ``targets`` that are no Targets.
    """
    motor = check_motor(motor)
    if not isinstance(targets, Targets):
        raise TypeError(
            f"targets: expected a calc.Targets, not a {type(targets).__name__}; "
            "such as Targets(velocity=0.05), in SI units"
        )
    direction_ = check_direction(direction)
    q = check_q(q)
    criterion = check_criterion(startup_criterion)
    vary_ = check_vary(motor, vary)
    for given, name in (
        (stick_slip_kappa, "stick_slip_kappa"),
        (slip_slip_kappa, "slip_slip_kappa"),
    ):
        if given is not None and vary_ == "kappa":  # as the CLI refuses --stick-kappa
            raise InputError.single(
                "has no effect with vary='kappa', which sizes kappa itself; use it with "
                "vary='stroke', 'contact_force' or 'slider_mass'",
                field=name,
            )
    check_targets(targets)
    chosen = check_modes(modes)
    stick = check_kappa(
        Mode.DISCRETE_STICK_SLIP,
        motor.drive.stick_slip_kappa if stick_slip_kappa is None else stick_slip_kappa,
        "stick_slip_kappa",
    )
    slip = check_kappa(
        Mode.DISCRETE_SLIP_SLIP,
        motor.drive.slip_slip_kappa if slip_slip_kappa is None else slip_slip_kappa,
        "slip_slip_kappa",
    )
    context = _Context(
        motor, targets, vary_, direction_, q, criterion, stick, slip,
        _parameters(motor, direction_, stick, slip),
    )  # fmt: skip
    answers = tuple(context.answer(mode) for mode in chosen)
    conclusion = _conclusion(answers, targets) if vary_ == "kappa" else None
    shown_unit: tuple[str, float] | None = None
    shown_answers: tuple[ModeAnswer, ...] = ()
    if vary_ != "kappa":
        written = getattr(motor, vary_)
        # the answers a motor file takes: one beyond them (1.737e7 um) is said with an
        # exponent, beside the largest value taken (1e6 um), whatever the unit
        values = [
            v for a in answers
            for v in (a.sizing.value if a.feasible else None,
                      a.limits.fit.value if a.limits is not None and a.limits.fits else None)
            if v is not None
        ]  # fmt: skip
        unit = readable_unit(written.unit, written.scale, values)
        if unit[0] != written.unit:  # the sentences again, in that unit
            shown_unit = unit
            shown_answers = tuple(replace(context, shown=unit).answer(m) for m in chosen)
    return Sizing(
        motor, targets, vary_, direction_, q, criterion, stick, slip, answers, conclusion,
        shown_unit, shown_answers,
    )  # fmt: skip


@dataclass(frozen=True)
class _Context:
    """What every mode's answer is computed from."""

    motor: Motor
    targets: Targets
    vary: Vary
    direction: Direction
    q: float
    criterion: Criterion
    stick: float
    slip: float
    parameters: MotorParameters
    shown: tuple[str, float] | None = None
    """The unit (and SI scale) sentences write the varied parameter in; None: the file's."""

    def unit(self) -> tuple[str, float] | None:
        """The unit and SI scale the varied parameter is written in; None for kappa."""
        return _unit_of(self.motor, self.vary, self.shown)

    def answer(self, mode: Mode) -> ModeAnswer:
        sizing = size_mode(
            mode, self.vary, self.parameters, self.targets.bounds(), q=self.q,
            criterion=self.criterion,
        )  # fmt: skip
        sizing = replace(sizing, max_velocity=self.core_extreme(mode, sizing.max_velocity))
        sizing, clipped = self.accepted(mode, sizing)
        sizing, far = self.short_of_far_end(mode, sizing)
        if sizing.feasible:
            sizing = self.confirm(mode, sizing)
        words = _Words(self, mode, sizing.domain, clipped, far)
        result = figures = None
        point = sizing.evaluation_point
        finite = point if point is not None and math.isfinite(point) else None
        # a kappa above those the tool takes is said, not evaluated
        beyond = (
            finite if finite is not None and self.vary == "kappa" and finite > MAX_KAPPA else None
        )
        refused = None
        if finite is not None and beyond is None:
            try:
                motor, result = self.evaluate(mode, finite, self.vary)
            except InputError as exc:  # beyond what a motor file takes (1000 kg, 1 MN, 1 m)
                refused = exc.problems[0].message
                if (heaviest := self.heaviest_for_any(mode, sizing)) is not None:
                    sizing = replace(sizing, evaluation_point=heaviest)
                    motor, result = self.evaluate(mode, heaviest, self.vary)
                    refused = None
            if result is not None:
                figures = _figures(mode, motor, result, self.direction)
        reason = None if sizing.feasible else words.reason(sizing)
        if beyond is not None and reason is None:
            reason = (
                f"the targets need kappa >= {words.least(beyond)}, beyond the largest kappa "
                f"this tool takes ({short_number(MAX_KAPPA)})"
            )
        if refused is not None and reason is None and sizing.value is not None:
            reason = words.not_taken(sizing.value, refused)
        statement = reason if reason is not None else words.statement(sizing, result)
        limits = self.limits(mode, words, sizing, free_met=reason is None)
        return ModeAnswer(mode, sizing, result, figures, limits, reason, statement)

    def evaluate(self, mode: Mode, value: float | str, vary: Vary) -> tuple[Motor, ModeResult]:
        """The motor with the parameter at ``value`` (SI units, or text as in a motor
        file), and the core's indicators there."""
        motor, stick, slip = self.motor, self.stick, self.slip
        if vary == "kappa":
            kappa = float(value)
            stick, slip = (stick, kappa) if mode.slip_slip else (kappa, slip)
        else:
            written = getattr(motor, vary)
            changes: dict[str, Any] = {
                vary: value if isinstance(value, str) else Measured(
                    value, written.unit, written.scale
                )
            }  # fmt: skip
            if motor.drive.signal is not None:  # sized for the ideal signals; a two-sine
                # amplitude that fits the file's stroke need not fit another
                changes["drive"] = motor.drive.model_copy(update={"signal": None})
            motor = motor.replace(**changes)
        evaluation = evaluate(
            motor, direction=self.direction, q=self.q, startup_criterion=self.criterion,
            stick_slip_kappa=stick, slip_slip_kappa=slip, modes=[mode],
        )  # fmt: skip
        return motor, evaluation.modes[0]

    def takes(self, mode: Mode, value: float | str) -> bool:
        """Whether a motor file (or an option) takes the varied parameter at ``value``: a
        number in SI units, or as text in the file's unit."""
        try:
            self.evaluate(mode, value, self.vary)
        except InputError:
            return False
        return True

    def accepted_limit(self, mode: Mode, *, high: bool) -> tuple[float, bool] | None:
        """The largest (``high``) or smallest value of the varied parameter that a motor
        file takes for ``mode``, where it is short of the mode's own range, and whether
        it is taken itself; None where the mode's range ends first (or at 0).

        The bounds are those of :mod:`calc.motor`: 1e-12 < kappa <= 1e12, strokes from
        1 pm to 1 m, F_M from 0 to 1 MN, masses up to 1000 kg, and mu_d F_c / m_S >= 1e-6 m/s^2,
        mu_0 F_c / m_S <= 1e12 m/s^2, where F_c / m_S = F_M / m_S - g cos(gamma). An end
        computed so is moved inward by the units in the last place the loader's own
        arithmetic may put it outside."""
        motor = self.parameters
        if self.vary == "kappa":
            if mode.slip_slip:
                return (MAX_KAPPA, True) if high else None
            return None if high else (MIN_KAPPA, False)
        if self.vary == "stroke":
            return (MAX_LENGTH, True) if high else (MIN_LENGTH, True)
        across = motor.gravity * float(incline(motor.orientation)[1])
        least_w = MIN_SPECIFIC_FRICTION / motor.dynamic_friction  # F_c / m_S at least
        most_w = MAX_SPECIFIC_FRICTION / motor.static_friction  # and at most
        if self.vary == "contact_force":  # F_M = m_S (w + g cos(gamma))
            end = (
                min(MAX_FORCE, motor.slider_mass * (most_w + across)) if high
                else max(0.0, motor.slider_mass * (least_w + across))
            )  # fmt: skip
        elif high:  # the heaviest slider: m_S = F_M / (w + g cos(gamma)) at the least w
            end = MAX_MASS if least_w + across <= 0.0 else min(
                MAX_MASS, motor.contact_force / (least_w + across)
            )  # fmt: skip
        else:  # the lightest
            end = motor.contact_force / (most_w + across)
        inward = 0.0 if high else math.inf
        return _nudged(end, functools.partial(self.takes, mode), [inward]), True

    def heaviest_for_any(self, mode: Mode, sizing: ModeSizing) -> float | None:
        """The heaviest slider a motor file takes, where any slider mass meets the targets
        of ``sizing`` (value inf) and that one lies in its last range: the value that
        stands for them; else None."""
        heaviest = self.accepted_limit(mode, high=True)
        every = sizing.value is not None and math.isinf(sizing.value)
        if every and heaviest is not None and sizing.spans[-1].contains(heaviest[0]):
            return heaviest[0]
        return None

    def accepted(self, mode: Mode, sizing: ModeSizing) -> tuple[ModeSizing, bool]:
        """``sizing`` with its ranges cut where the least demanding values are ones a
        motor file does not take (kappa <= 1e-12, a stroke below 1 pm, mu_d F_c / m_S
        below 1e-6 m/s^2, a slider above 1000 kg): the least demanding value is then the
        end of what it takes, which meets the targets too. True with it where so cut.

        Where the targets hold for every value, and the least demanding one is an open
        end at 0 (a stroke: any stroke > 0 meets a target the root of which underflows),
        the motor is evaluated at the file's value.
        A slider mass that any mass meets (value inf) is left as it is."""
        value = sizing.value
        if value is None or math.isinf(value):
            return sizing, False
        largest = _least_is_largest(self.vary)
        whole = sizing.spans[0] == sizing.domain
        if self.vary == "stroke" and value == 0.0 and not sizing.attained and whole:
            written = float(self.motor.stroke)
            return replace(sizing, evaluation_point=written), False
        limit = self.accepted_limit(mode, high=largest)
        if limit is None:
            return sizing, False
        taken = _taken(*limit, below=largest)
        spans = intersect_spans(sizing.spans, [taken])
        if not spans or spans == list(sizing.spans):
            return sizing, False  # nothing taken meets them, or nothing cut: said as is
        value, attained, point = _least_of(spans, largest)
        cut = replace(
            sizing, domain=sizing.domain.intersect(taken), spans=tuple(spans), value=value,
            attained=attained, evaluation_point=point,
        )  # fmt: skip
        return cut, True

    def short_of_far_end(self, mode: Mode, sizing: ModeSizing) -> tuple[ModeSizing, float | None]:
        """``sizing`` with each range that ends beyond the values a motor file takes, on
        the side away from the least demanding value (kappa above 1e12, a stroke above 1 m),
        ended where the file's values end, and a range wholly beyond them dropped; with it
        that end where so cut, else None. A range without end on that side (kappa > 1, a
        slider mass down to 0) is left so: every value the file takes there meets them.

        Where the least demanding value itself lies beyond, nothing is cut: that is said
        (:meth:`answer`)."""
        largest = _least_is_largest(self.vary)
        limit = self.accepted_limit(mode, high=not largest)
        point = sizing.evaluation_point
        if limit is None or point is None:
            return sizing, None
        taken = _taken(*limit, below=not largest)
        if not taken.contains(point):
            return sizing, None
        spans = []
        for span in sizing.spans:
            edge = span.low if largest else span.high
            if edge in (0.0, math.inf) or taken.contains(edge):
                spans.append(span)
            elif not (cut := span.intersect(taken)).empty:
                spans.append(cut)
        if spans == list(sizing.spans):
            return sizing, None
        return replace(sizing, spans=tuple(spans)), limit[0]

    def meets(
        self, mode: Mode, value: float, vary: Vary, bounds: Sequence[Bound], limits: bool
    ) -> bool:
        """Whether the core's evaluation with the parameter at ``value`` meets every bound
        and, with ``limits``, keeps within the actuator's limits as the core checks them."""
        try:
            result = self.evaluate(mode, value, vary)[1]
        except InputError:  # not a value the motor file takes: nothing to confirm
            return True
        if limits and result.limits is not None and not result.limits.ok:
            return False
        return all(b.holds(getattr(result, b.indicator)) for b in bounds)

    def confirm(self, mode: Mode, sizing: ModeSizing, limits: bool = False) -> ModeSizing:
        """``sizing`` with every closed end of its ranges (other than an end of the
        admissible domain) where the core's evaluation meets the targets (and, with
        ``limits``, the actuator's limits): moved inward where the root finding left it a
        few units in the last place outside. A range of one value that the core's
        evaluation does not meet (two bounds that hold on either side of the same value,
        e.g. T p_q <= 4 ms at p_q = 8 and f <= 2 kHz), or of a few values none of which the
        core's evaluation meets, is dropped; a bound that held only there is then one that
        no value meets, with the core's best there."""
        bounds = self.targets.bounds()

        def inward(end: float, closed: bool, towards: float) -> float:
            domain = sizing.domain
            if not closed or end in (domain.low, domain.high) or not 0.0 < end < math.inf:
                return end
            if self.vary == "kappa" and end > MAX_KAPPA:
                return end  # said, not evaluated
            meets = functools.partial(
                self.meets, mode, vary=self.vary, bounds=bounds, limits=limits
            )
            return _nudged(end, meets, [towards])

        moved: dict[float, float] = {}
        spans = []
        dropped: list[Span] = []
        for span in sizing.spans:
            low = inward(span.low, span.low_closed, span.high)
            high = inward(span.high, span.high_closed, span.low)
            if self.missed_throughout(mode, span, low, bounds, limits):
                dropped.append(span)  # a few values, where bounds that meet there leave
                continue  # the core outside at every one
            moved |= {span.low: low, span.high: high}
            spans.append(Span(low, high, span.low_closed, span.high_closed))
        if len(spans) < len(sizing.spans):
            value, attained, point = _least_of(spans, _least_is_largest(self.vary))
            return replace(
                sizing, spans=tuple(spans), value=value, attained=attained,
                evaluation_point=point, solutions=self.missed_at(mode, sizing, dropped),
            )  # fmt: skip
        value, point = sizing.value, sizing.evaluation_point
        return replace(
            sizing,
            spans=tuple(spans),
            value=None if value is None else moved.get(value, value),
            evaluation_point=None if point is None else moved.get(point, point),
        )

    def missed_throughout(
        self, mode: Mode, span: Span, low: float, bounds: Sequence[Bound], limits: bool
    ) -> bool:
        """Whether ``span`` (its low end moved inward to ``low``) holds no more than
        :data:`FEW_FLOATS` floats and the core's evaluation meets the bounds at none
        of them: a range of one value (two bounds that hold on either side of it), or a
        velocity target equal to the limit at kappa = 1, which the core's arithmetic
        misses by a unit in the last place."""
        if self.meets(mode, low, self.vary, bounds, limits):
            return False
        values = _floats_of(span, FEW_FLOATS)
        if values is None:
            return False
        return not any(self.meets(mode, z, self.vary, bounds, limits) for z in values)

    def missed_at(
        self, mode: Mode, sizing: ModeSizing, dropped: Sequence[Span]
    ) -> tuple[Solution, ...]:
        """``sizing.solutions`` with each bound that holds only within ``dropped`` spans,
        and that the core's evaluation misses throughout them, as one that no value meets,
        its best the core's best there."""
        solutions = []
        for solution in sizing.solutions:
            bound = solution.bound
            inside = solution.spans and all(
                any(d.contains(s.low) and d.contains(s.high) for d in dropped)
                for s in solution.spans
            )
            reached: list[tuple[float, float]] = []
            for span in solution.spans if inside else ():
                for z in _floats_of(span, FEW_FLOATS) or ():
                    try:
                        result = self.evaluate(mode, z, self.vary)[1]
                    except InputError:  # pragma: no cover - values a file takes
                        continue
                    reached.append((float(getattr(result, bound.indicator)), z))
            if not reached or any(bound.holds(value) for value, _ in reached):
                solutions.append(solution)
                continue
            value, at = (max if bound.sense == "min" else min)(reached)
            solutions.append(replace(solution, spans=(), best=Extreme(value, at, True, None)))
        return tuple(solutions)

    def core_extreme(self, mode: Mode, extreme: Extreme) -> Extreme:
        """``extreme`` of the velocity with the core's value where it is attained at a
        value a motor file takes: the sizing's own arithmetic can differ from it by a
        few units in the last place, and a target copied from it would then be missed."""
        if not (extreme.attained and 0.0 < extreme.at < math.inf):
            return extreme
        if self.vary == "kappa" and extreme.at > MAX_KAPPA:
            return extreme
        try:
            result = self.evaluate(mode, extreme.at, self.vary)[1]
        except InputError:
            return extreme
        return replace(extreme, value=float(result.velocity))

    def limits(
        self, mode: Mode, words: _Words, free: ModeSizing, free_met: bool = True
    ) -> LimitSizing | None:
        """The mode against the actuator's limits; ``free`` is its sizing without them,
        and ``free_met`` whether its answer is one the tool takes (no reason given)."""
        bounds = _limit_bounds(self.motor)
        actuator = self.motor.actuator
        if actuator is None or not bounds:
            return None
        # over the kappas a motor file takes: a limit met only below 1e-12, or a fastest
        # point above 1e12, was evaluated there and refused ('stick_slip_kappa:
        # 9.99998e-13 is out of range'), a value the user never wrote, with exit code 2
        taken = Span.of_kappas(input_kappa_range(mode))
        best = fastest_within(
            mode, self.parameters, bounds, q=self.q, criterion=self.criterion, within=taken
        )
        fastest = None
        if best is not None and math.isfinite(best.at):
            point = best.at if best.attained else best.at * (1.0 + 1e-9)
            if best.attained:  # at a limit: where the core's evaluation keeps within it
                within = functools.partial(self.meets, mode, vary="kappa", bounds=(), limits=True)
                point = _nudged(point, within, [0.0, math.inf])
            fastest = self.evaluate(mode, point, "kappa")[1]
        both = [*self.targets.bounds(), *bounds]
        fit = size_mode(mode, self.vary, self.parameters, both, q=self.q, criterion=self.criterion)
        fit = self.accepted(mode, fit)[0]
        fit = self.short_of_far_end(mode, fit)[0]
        if fit.feasible:
            fit = self.confirm(mode, fit, limits=True)
        reason = None if fit.feasible else words.reason(fit)
        at = fit.evaluation_point
        beyond = at is not None and math.isfinite(at) and not self.takes(mode, at)
        if beyond and (heaviest := self.heaviest_for_any(mode, fit)) is not None:
            fit, beyond = replace(fit, evaluation_point=heaviest), False  # as the answer
        if reason is None and beyond:  # said as the answer without the limits says it
            assert fit.value is not None
            reason = words.not_taken(fit.value)
        attained = best is not None and best.attained
        text = words.limits(fastest, attained, fit, free, reason, free_met)
        return LimitSizing(
            None if actuator.max_frequency is None else float(actuator.max_frequency),
            None if actuator.max_acceleration is None else float(actuator.max_acceleration),
            fastest, attained, fit, reason, text,
        )  # fmt: skip


def _figures(mode: Mode, motor: Motor, result: ModeResult, direction: Direction) -> Figures:
    acc = motor.accelerations(direction)
    force = actuator_force(
        mode, motor.rod_mass, motor.slider_mass, result.rod_acceleration, acc.ad_plus,
        acc.ad_minus,
    )  # fmt: skip
    return Figures(
        frequency=result.frequency,
        peak_rod_velocity=float(peak_rod_velocity(motor.stroke, result.rod_acceleration)),
        actuator_force=float(force.peak),
        actuator_force_min=float(force.least),
    )


# -- words ---------------------------------------------------------------------------------

_WHAT = {
    "velocity": "velocity",
    "smoothness": "smoothness",
    "startup_time": "start-up time",
    "period": "drive frequency",
    "rod_acceleration": "rod acceleration",
}


def _sig(value: float, digits: int = 4) -> str:
    return short_number(value, digits)


def _nudged(value: float, meets: Callable[[float], bool], towards: Sequence[float]) -> float:
    """``value``, or where it does not ``meets``, the nearest float that does towards the
    first of ``towards`` that has one within :data:`CONFIRM_STEPS` units in the last
    place; failing that, towards the first that has one within :data:`NUDGE_REACH` of
    ``value`` (:func:`_farther`); ``value`` itself where none has."""
    for target in towards:
        moved = value
        for _ in range(CONFIRM_STEPS + 1):
            if meets(moved):
                return moved
            moved = math.nextafter(moved, target)
    for target in towards:
        found = _farther(value, meets, target)
        if found is not None:
            return found
    return value


def _farther(value: float, meets: Callable[[float], bool], target: float) -> float | None:
    """The float nearest ``value`` towards ``target`` that ``meets``, looked for beyond
    :data:`CONFIRM_STEPS` units in the last place, where the root that gave ``value`` is
    less precise than that (a_d+ near 0): the step is doubled until one meets, within
    :data:`NUDGE_REACH` of ``value`` and short of ``target``, then halved back to the
    nearest; None where none meets so near. ``meets`` is taken to change once there."""
    if not 0.0 < abs(value) < math.inf:
        return None
    reach = min(abs(value) * NUDGE_REACH, abs(target - value))
    sign = 1.0 if target > value else -1.0
    missed, step = 0.0, math.ulp(value) * CONFIRM_STEPS
    while not (step <= reach and meets(value + sign * step)):
        if step > reach:
            return None
        missed, step = step, 2.0 * step
    while True:  # missed < the distance to the nearest that meets <= step
        middle = 0.5 * (missed + step)
        if value + sign * middle in (value + sign * missed, value + sign * step):
            return value + sign * step
        if meets(value + sign * middle):
            step = middle
        else:
            missed = middle


def _digits_within(
    value: float, within: Span | None, scale: float, digits: int, toward: Toward
) -> int:
    """The fewest digits, from ``digits``, with which ``value`` rounded ``toward`` in units
    of ``scale`` stays ``within`` a range (of which it is an end), so that a value copied
    from the output meets what the range does; ``digits`` without a range."""
    if within is None or not math.isfinite(value):
        return digits
    while digits < 17 and not within.contains(
        rounded_toward(value / scale, digits, toward) * scale
    ):
        digits += 1
    return digits


def _floats_of(span: Span, most: int) -> list[float] | None:
    """The floats in ``span`` (finite, positive ends), or None where there are more than
    ``most``."""
    if not 0.0 < span.low <= span.high < math.inf:
        return None
    values: list[float] = []
    z = span.low
    while z <= span.high:
        if len(values) == most:
            return None
        if span.contains(z):
            values.append(z)
        z = math.nextafter(z, math.inf)
    return values


def _taken(end: float, closed: bool, *, below: bool) -> Span:
    """The values on one side of a limit of what a motor file takes: up to ``end``
    (``below``), or from it; ``end`` itself where ``closed``."""
    return Span(0.0, end, False, closed) if below else Span(end, math.inf, closed, False)


def _least_of(spans: Sequence[Span], largest: bool) -> tuple[float | None, bool, float | None]:
    """The least demanding value of ``spans`` (the upper end of the last where it is the
    ``largest``, else the lower end of the first), whether it is attained, and where to
    evaluate the motor for it; (None, False, None) without spans."""
    if not spans:
        return None, False, None
    if largest:
        last = spans[-1]
        value, attained = last.high, last.high_closed
        point = value if attained else value * (1.0 - NUDGE)
        if not point > last.low:
            point = math.sqrt(last.low * last.high)
        return value, attained, point
    return spans[0].low, spans[0].low_closed, spans[0].inner_point()


def _least_is_largest(vary: Vary) -> bool:
    """Whether the least demanding value of ``vary`` is the upper end of the values that
    meet the targets: for the slider mass (the heaviest slider), not for the others."""
    return vary == "slider_mass"


def _least_toward(vary: Vary) -> Toward:
    """Which way the least demanding value of ``vary`` is rounded to stay in its range:
    down for the heaviest slider mass, up for every other parameter."""
    return "down" if _least_is_largest(vary) else "up"


def _in_unit(value: float, like: Any, unit: str, scale: float, digits: int = 3) -> str:
    """'39.4 mm/s': three digits (or ``digits``) in the unit of ``like`` where it is a
    :class:`Measured` (``like`` itself as written; a plain number, as from Python, with
    the digits that say it: 70 mm/s for 0.07, not 70.0 mm/s)."""
    if isinstance(like, Measured):
        if value == float(like):
            return str(like)
        unit, scale = like.unit, like.scale
    elif like is not None and value == float(like):
        return f"{short_number(value / scale, 12)} {unit}"
    return f"{plain_exponent(significant(value / scale, digits))} {unit}"


@dataclass(frozen=True)
class _Words:
    """The sentences of one mode's answer, in the units of the file and the options."""

    context: _Context
    mode: Mode
    domain: Span
    """The admissible values of the parameter."""
    cut: bool = False
    """Whether ``domain`` ends where a motor file stops taking values, short of the
    mode's own range (:meth:`_Context.accepted`)."""
    far: float | None = None
    """Where a range was ended because a motor file stops taking values there, on the far
    side from the least demanding value (:meth:`_Context.short_of_far_end`)."""

    @property
    def name(self) -> str:
        return _NAMES[self.context.vary]

    def value(self, value: float, toward: Toward | None = None, digits: int = 4) -> str:
        """A value of the varied parameter in the file's unit: '40.33 um', '0.7612';
        rounded ``toward`` up or down where it is an end of a range."""
        unit = None if self.context.vary == "kappa" else self.context.unit()
        shown = value if unit is None else value / unit[1]
        if toward is not None:
            shown = rounded_toward(shown, digits, toward)
        return _sig(shown, digits) if unit is None else f"{_sig(shown, digits)} {unit[0]}"

    def least(self, value: float, within: Span | None = None) -> str:
        """The least demanding value, rounded towards the range it ends (the heaviest
        slider mass down, every other parameter up), with as many digits as keep it
        ``within`` that range."""
        return self.value(value, _least_toward(self.context.vary), _digits_within(
            value, within, self.scale, 4, _least_toward(self.context.vary)
        ))  # fmt: skip

    @property
    def scale(self) -> float:
        """The SI value of one unit of the parameter as the file writes it."""
        unit = None if self.context.vary == "kappa" else self.context.unit()
        return 1.0 if unit is None else unit[1]

    def fastest_kappa(self, kappa: float) -> str:
        """The kappa of the fastest point within the actuator limits, rounded to the
        nearest where that keeps within them as `inertia check` checks them, else the
        other way, with more digits where neither does."""
        context = self.context

        def within(text: str) -> bool:
            try:
                result = context.evaluate(self.mode, text, "kappa")[1]
            except InputError:
                return False
            return result.limits is None or result.limits.ok

        for digits in range(4, 18):
            nearest = _sig(kappa, digits)
            other = rounded_toward(kappa, digits, "down" if float(nearest) > kappa else "up")
            for text in (nearest, _sig(other, digits)):
                if within(text):
                    return text
        return repr(kappa)

    def quantity(self, indicator: str, value: float, digits: int = 3) -> str:
        """A value of an indicator, in the unit its target or limit is written in, to
        three digits (or ``digits``)."""
        targets = self.context.targets
        max_f, max_a = self.context.motor.actuator_limits
        if indicator == "smoothness":
            return _sig(value, digits)
        if indicator == "period":  # a bound on T is a limit on the frequency 1/T
            return _in_unit(1.0 / value, max_f, "kHz", 1e3, digits)
        if indicator == "rod_acceleration":
            return _in_unit(value, max_a, "m/s^2", 1.0, digits)
        if indicator == "velocity":
            return _in_unit(value, targets.velocity, "mm/s", 1e-3, digits)
        return _in_unit(value, targets.startup_time, "ms", 1e-3, digits)

    def target_level(self, indicator: str, level: float) -> str:
        """A target or limit as given: a quantity as written, a smoothness with the
        digits that say it (1.6001, not 1.6)."""
        if indicator == "smoothness":
            return exact_number(level)
        return self.quantity(indicator, level)

    def apart(self, indicator: str, best: float, level: float) -> tuple[str, str]:
        """``best`` as a quantity, with as many more digits than three as show it apart
        from the target or limit ``level`` (as given) and on its side: not 'limited to
        60.0 mm/s; no kappa reaches 59.98949 mm/s' where the limit is 59.98947 mm/s."""

        wanted = self.target_level(indicator, level)
        below = _number(self.quantity(indicator, best, 17)) < _number(wanted)
        return _apart(lambda digits: self.quantity(indicator, best, digits), wanted, below), wanted

    def beside_level(self, indicator: str, value: float) -> str:
        """``value`` as a quantity, with the digits that show it on its side of the
        target or limit on ``indicator``, where there is one: '749.87 Hz' within a limit of
        749.9 Hz, not '750 Hz'; at the limit (within rounding), as the limit is written."""
        bounds = [*self.context.targets.bounds(), *_limit_bounds(self.context.motor)]
        levels = [b.level for b in bounds if b.indicator == indicator]
        shown = [self.quantity(indicator, value)]
        for level in levels:
            if math.isclose(value, level, rel_tol=AT_LEVEL):
                return self.target_level(indicator, level)
            shown.append(self.apart(indicator, value, level)[0])
        return max(shown, key=len)

    def admissible(self) -> str:
        """'kappa <= 1', 'kappa > 1', 'stroke', 'slider mass'."""
        if self.context.vary == "kappa":
            return "kappa > 1" if self.mode.slip_slip else "kappa <= 1"
        return self.name

    def where(self, best: Extreme) -> str:
        """'at kappa = 1', 'just above kappa = 1', 'as the stroke grows'."""
        the = "" if self.context.vary == "kappa" else "the "
        if math.isinf(best.at):
            return f"as {the}{self.name} grows"
        if best.at == 0.0:
            return f"as {the}{self.name} tends to 0"
        if best.attained:
            return f"at {self.name} = {self.value(best.at)}"
        side = "above" if best.at <= self.domain.low else "below"
        return f"just {side} {self.name} = {self.value(best.at)}"

    def span(self, span: Span) -> str:
        """'0.7612 <= kappa <= 1', 'kappa > 1', 'stroke >= 40.33 um': the ends rounded
        inward, with as many digits as keep them apart; a range of one value as that value,
        'kappa = 0.3', with as many digits as say it."""
        if span.low == span.high:
            shown = span.low / self.scale
            digits = next(d for d in range(1, 18) if float(_sig(shown, d)) == shown)
            return f"{self.name} = {self.value(span.low, None, digits)}"
        digits = 4
        while digits < 17 and math.isfinite(span.high):
            if rounded_toward(span.low, digits, "up") < rounded_toward(span.high, digits, "down"):
                break
            digits += 1
        low_text, high_text = (
            self.value(span.low, "up", digits),
            self.value(span.high, "down", digits),
        )
        if not math.isfinite(span.high):
            return f"{self.name} {'>=' if span.low_closed else '>'} {low_text}"
        low = f"{low_text} {'<=' if span.low_closed else '<'} " if span.low > 0 else ""
        text = f"{low}{self.name} {'<=' if span.high_closed else '<'} {high_text}"
        return text + self.far_end(span)

    def far_end(self, span: Span) -> str:
        """' (the largest this tool takes)' where ``span`` was ended there
        (:meth:`_Context.short_of_far_end`)."""
        lightest = _least_is_largest(self.context.vary)
        if self.far is None or (span.low if lightest else span.high) != self.far:
            return ""
        return f" (the {'least' if lightest else 'largest'} this tool takes)"

    def spans(self, spans: Sequence[Span]) -> str:
        shown = " or ".join(self.span(s) for s in spans[:3])
        more = len(spans) - 3
        return shown + (f" or {more} more range{'s' if more > 1 else ''}" if more > 0 else "")

    def target(self, bound: Bound) -> str:
        """'v̄∞ >= 50 mm/s', 'start-up within 2 ms', 'f <= 5 kHz'."""
        level = self.target_level(bound.indicator, bound.level)
        return {
            "velocity": f"v̄∞ >= {level}",
            "startup_time": f"start-up within {level}",
            "smoothness": f"smoothness >= {level}",
            "period": f"f <= {level}",
            "rod_acceleration": f"a_R <= {level}",
        }[bound.indicator]

    def reason(self, sizing: ModeSizing) -> str:
        """Why no value meets the bounds: the bounds no value meets alone, with the best
        their indicator does; else where each bound holds."""
        missed = [s for s in sizing.solutions if not s.spans]
        if not missed:
            needs = "; ".join(
                f"{self.target(s.bound)} needs {self.spans(s.spans)}" for s in sizing.solutions
            )
            return f"no {self.admissible()} meets all targets at once: {needs}"
        parts = [self.missed(s.bound, s.best) for s in missed if s.best is not None]
        return f"{self.mode.label} " + "; ".join(parts)

    def missed(self, bound: Bound, best: Extreme) -> str:
        """'velocity is limited to 39.4 mm/s at kappa = 1 (eq. 20); no kappa <= 1 reaches
        50 mm/s'."""
        indicator = bound.indicator
        periods = self.periods_at(best) if indicator == "startup_time" else None
        equation = self.mode.equation(indicator, periods)
        cite = ""
        if equation:
            cite = f" (eq{'s' if any(c in equation for c in ',-') else ''}. {equation})"
        if math.isinf(best.value):
            return self.unbounded(bound, best, cite)
        what = _WHAT[indicator]
        shown, level = self.apart(indicator, best.value, bound.level)
        if indicator in ("velocity", "smoothness"):
            tail = f"no {self.admissible()} reaches {level}"
        elif indicator == "startup_time":
            tail = f"no {self.admissible()} starts up within {level}"
        else:
            tail = f"no {self.admissible()} keeps within {level}"
        if best.trend == "constant":
            return f"{what} is {shown} at every {self.name}{cite}; {tail}"
        # what a lower bound on T limits is the frequency, from below
        upward = bound.sense == "min" and indicator != "period"
        limited = "is limited to" if upward else "is at least"
        trend = ""
        if best.trend is not None and upward == (best.trend == "falls"):
            trend = f"{best.trend} as {self.name} rises: it "
        return f"{what} {trend}{limited} {shown} {self.where(best)}{cite}; {tail}"

    def periods_at(self, best: Extreme) -> int | None:
        """p_q where ``best`` is reached, where that is a value a motor takes; None at a
        limit only approached."""
        if not best.attained or not math.isfinite(best.at) or best.at <= 0.0:
            return None
        try:
            return self.context.evaluate(self.mode, best.at, self.context.vary)[1].startup_periods
        except InputError:  # pragma: no cover - a value the sizing reached
            return None

    def unbounded(self, bound: Bound, best: Extreme, cite: str) -> str:
        """'velocity grows without bound as kappa rises (eq. 57), but is 4.4e4 m/s at the
        largest kappa this tool takes (1e12); 1e17 m/s needs a kappa beyond it': a target
        beyond the reach of any value the tool takes, where the indicator is unbounded."""
        indicator, vary = bound.indicator, self.context.vary
        rises = best.at > 0.0  # towards infinity, or else towards 0 (the lightest slider)
        the = "" if vary == "kappa" else "the "
        level = self.target_level(indicator, bound.level)
        grows = f"{_WHAT[indicator]} grows without bound as {the}{self.name} " + (
            f"{'grows' if rises else 'falls'}{cite}"
        )
        reached = self.at_limit(indicator, rises)
        reached = f", but is {reached}" if reached else ""
        beyond = "a lighter slider" if vary == "slider_mass" else f"a {self.name} beyond it"
        return f"{grows}{reached}; {level} needs {beyond}"

    def at_accepted(self, high: bool) -> tuple[float, ModeResult] | None:
        """The largest (``high``) or smallest value a motor file takes, and the indicators
        there; None where the mode's own range ends first."""
        limit = self.context.accepted_limit(self.mode, high=high)
        if limit is None:
            return None
        try:
            return limit[0], self.context.evaluate(self.mode, limit[0], self.context.vary)[1]
        except InputError:  # pragma: no cover - the limit is one the loader takes
            return None

    def at_limit(
        self, indicator: str, high: bool, there: tuple[float, ModeResult] | None = None
    ) -> str:
        """'3.94e4 m/s at the largest kappa this tool takes (1e12)': ``indicator`` at the
        largest (``high``) or smallest value a motor file takes (``there``, where already
        known: :meth:`at_accepted`), '' where the mode's own range ends first."""
        there = there or self.at_accepted(high)
        if there is None:
            return ""
        end, result = there
        vary = self.context.vary
        extreme = "largest" if high else "smallest"
        if vary == "slider_mass":
            extreme = "heaviest" if high else "lightest"
        unit = None if self.context.vary == "kappa" else self.context.unit()
        value = short_number(end / self.scale, 4)
        value += "" if unit is None else f" {unit[0]}"
        shown = self.quantity(indicator, getattr(result, indicator))
        return f"{shown} at the {extreme} {self.name} this tool takes ({value})"

    def beyond_taken(self, value: float) -> str | None:
        """'the targets need stroke = 1.614e14 um, beyond what a motor file takes: the
        velocity is 0.0123 m/s at the largest stroke this tool takes (1e6 um)', with the
        first target that fails there; None where ``value`` is not beyond an end of what
        a motor file takes."""
        for high in (True, False):
            there = self.at_accepted(high)
            if there is None or not (value > there[0] if high else value < there[0]):
                continue
            failing = [
                bound.indicator
                for bound in self.context.targets.bounds()
                if not bound.holds(getattr(there[1], bound.indicator))
            ]
            indicator = failing[0] if failing else "velocity"
            return (
                f"the targets need {self.name} = {self.least(value)}, beyond what a motor "
                f"file takes: the {_WHAT[indicator]} is {self.at_limit(indicator, high, there)}"
            )
        return None

    def not_taken(self, value: float, refused: str | None = None) -> str:
        """Why ``value``, which the targets need, is no answer: beyond what a motor file
        takes (:meth:`beyond_taken`), or else refused by the file's checks (``refused``,
        their message, where known)."""
        said = f": {refused}" if refused is not None else ""
        return self.beyond_taken(value) or (
            f"the targets need {self.name} = {self.least(value)}, which a motor file does "
            f"not take{said}"
        )

    def statement(self, sizing: ModeSizing, result: ModeResult | None) -> str:
        """The least demanding value and where the targets hold, least demanding first."""
        assert sizing.value is not None
        spans = sizing.spans[::-1] if _least_is_largest(self.context.vary) else sizing.spans
        whole = spans[0] == sizing.domain
        held = f"every {self.admissible()}" if whole else self.spans(spans)
        point = sizing.evaluation_point
        if math.isinf(sizing.value) or (sizing.value == 0.0 and not sizing.attained):
            # no least demanding value (the slider any mass, a stroke down to 0): the
            # indicators are those of a value that stands for them, said
            there = ""
            if result is not None and point is not None:
                there = (
                    f" (at {self.name} = {self.value(point)}: "
                    f"{self.quantity('velocity', result.velocity)})"
                )
            return f"the targets hold for {held}: any {self.name} meets them{there}"
        heaviest = _least_is_largest(self.context.vary)
        first = spans[0]
        if sizing.attained:
            least = f"{_LEAST[self.context.vary]}: {self.least(sizing.value, first)}"
            if self.cut:
                least += f", the {'heaviest' if heaviest else 'least'} this tool takes"
            return f"{least}; the targets hold for {held}"
        side = "below" if heaviest else "above"
        there = "" if result is None else f" ({self.quantity('velocity', result.velocity)})"
        taken = f", the {'heaviest' if heaviest else 'least'} this tool takes" if self.cut else ""
        return (
            f"the targets hold for {held}, so already just {side} "
            f"{self.name} = {self.least(sizing.value)}{taken}{there}"
        )

    def limits(
        self,
        fastest: ModeResult | None,
        attained: bool,
        fit: ModeSizing,
        free: ModeSizing,
        reason: str | None = None,
        free_met: bool = True,
    ) -> str:
        """'fastest within the limits: kappa = 10.08, 5 kHz, 131 mm/s; the targets fit
        from kappa = 1.2', with ``free`` the sizing without the limits (``free_met``:
        its answer one the tool takes), ``reason`` why the targets do not fit under the
        limits where their sizing does not say it (a value beyond what a file takes)."""
        if fastest is None:
            text = "no kappa keeps within the actuator limits"
        else:
            near = "" if attained else "just above "
            shown = _sig(fastest.kappa) if not attained else self.fastest_kappa(fastest.kappa)
            text = (
                f"fastest within the limits: {near}kappa = {shown}, "
                f"{self.beside_level('period', fastest.period)}, "
                f"{self.beside_level('velocity', fastest.velocity)}"
            )
        if not (free.feasible and free_met):
            return f"{text}; the targets cannot be met even without the limits"
        if fit.value is None or reason is not None:
            return f"{text}; the targets do not fit under them: {reason or self.reason(fit)}"
        heaviest = _least_is_largest(self.context.vary)
        near = "" if fit.attained else f"just {'below' if heaviest else 'above'} "
        reach = "up to" if heaviest else "from"
        first = fit.spans[-1] if heaviest else fit.spans[0]
        if first.low == first.high:  # one value: not a range from or up to it
            return f"{text}; the targets fit only at {self.span(first)}"
        if math.isinf(fit.value):  # no heaviest slider: any mass meets them
            text = f"{text}; the targets fit, up to any {self.name}"
        else:
            shown = self.least(fit.value, first if fit.attained else None)
            text = f"{text}; the targets fit, {reach} {near}{self.name} = {shown}"
        if fit.spans == free.spans:
            return text
        # the limits cut the ranges where the targets hold: where they still do
        spans = fit.spans[::-1] if heaviest else fit.spans
        return f"{text} (within the limits they hold for {self.spans(spans)})"


def _conclusion(answers: Sequence[ModeAnswer], targets: Targets) -> str | None:
    """The paper's central result where the answers show it: stick-slip velocity is
    limited over kappa, continuous slip-slip velocity is not."""
    tops = {a.mode: a.sizing.max_velocity for a in answers}
    sliding = tops.get(Mode.CONTINUOUS_SLIP_SLIP)
    stick = [m for m in tops if not m.slip_slip]
    if sliding is None or math.isfinite(sliding.value) or not stick:
        return None
    if not all(math.isfinite(tops[m].value) for m in stick):
        return None  # pragma: no cover - stick-slip kappa is at most 1
    fastest = max(stick, key=lambda m: tops[m].value)
    shown = _velocity_beside(tops[fastest].value, targets.velocity)
    text = (
        f"Stick-slip velocity is limited in principle, here to {shown} ({fastest.label} at "
        f"kappa = {_sig(tops[fastest].at)}); continuous slip-slip velocity is not: it grows "
        "without bound with kappa (eq. 57)."
    )
    discrete = tops.get(Mode.DISCRETE_SLIP_SLIP)
    if discrete is not None:
        text += (
            " Discrete slip-slip velocity is limited too, to "
            f"{_velocity_beside(discrete.value, targets.velocity)} just above kappa = 1."
        )
    return text


def _velocity_beside(value: float, target: Any) -> str:
    """A velocity limit in the unit of the velocity target, with as many more digits
    than three as tell it from the target and keep it on its side, as a mode's sentence
    gives it (:meth:`_Words.apart`): 59.99 mm/s beside a target of 60 mm/s, not 60.0."""
    if value == float(target):
        return _in_unit(value, target, "mm/s", 1e-3)
    wanted = _in_unit(float(target), target, "mm/s", 1e-3)
    shown = functools.partial(_in_unit, value, target, "mm/s", 1e-3)
    return _apart(shown, wanted, value < float(target))


def _apart(shown: Callable[[int], str], wanted: str, below: bool) -> str:
    """The first of ``shown(3)``, ``shown(4)``, ... (a quantity with that many digits)
    that differs from the quantity ``wanted`` as a number and lies below it where
    ``below``, above it where not; ``shown(17)`` where none before does."""
    for digits in range(3, 18):
        text = shown(digits)
        if _number(text) != _number(wanted) and (_number(text) < _number(wanted)) == below:
            break
    return text


def _number(quantity: str) -> float:
    """The number of a quantity as a message writes it: 59.99 of '59.99 mm/s'."""
    return float(quantity.split()[0])


# -- the table -------------------------------------------------------------------------------


def render_table(sizing: Sizing) -> str:
    """The terminal table of `inertia size`: the answer and the core's indicators there,
    modes as columns (— where a mode cannot), then the answer of each mode in a sentence."""
    from rich import box
    from rich.console import Console
    from rich.table import Table
    from rich.text import Text

    table = Table(box=box.SIMPLE_HEAD, pad_edge=False)
    table.add_column(Text(""), no_wrap=True)
    for answer in sizing.answers:
        motion, propulsion = answer.mode.label.split(" ")
        table.add_column(Text(f"{motion}\n{propulsion}"), justify="right", no_wrap=True)
    q = exact_number(sizing.q)
    # beyond an actuator limit, f and a_R read beyond it, as `inertia modes` writes them
    max_f, max_a = sizing.motor.actuator_limits
    rows: list[tuple[str, Any]] = [
        (_value_title(sizing), lambda a: _value_cell(sizing, a)),
        ("a_R [m/s²]", lambda a: significant(a.result.rod_acceleration, limit=max_a)),
        ("f [Hz]", lambda a: significant(a.result.frequency, limit=max_f)),
        ("v̄∞ [mm/s]", lambda a: significant(a.result.velocity * 1e3)),
        ("x̄∞ [µm]", lambda a: significant(a.result.step * 1e6)),
        (f"p_{q}", lambda a: str(a.result.startup_periods)),
        (f"T·p_{q} [µs]", lambda a: significant(a.result.startup_time * 1e6)),
        ("ς∞", lambda a: significant(a.result.smoothness, trim=True)),
        ("v_R,max [mm/s]", lambda a: significant(a.figures.peak_rod_velocity * 1e3)),
        ("F_A,max [N]", lambda a: significant(a.figures.actuator_force)),
        ("F_A,min [N]", lambda a: significant(a.figures.actuator_force_min)),
    ]
    if _limit_bounds(sizing.motor):  # not for `actuator: {}`, which sets no limit
        rows.append(("within limits", lambda a: _within_cell(a.result.limits)))
    for title, cell in rows:
        cells = [Text("—" if a.result is None else cell(a)) for a in sizing.answers]
        table.add_row(Text(title), *cells)
    buffer = io.StringIO()
    Console(file=buffer, width=200, color_system=None, legacy_windows=False).print(table)
    lines = [*_header(sizing), *(line.rstrip() for line in buffer.getvalue().splitlines())]
    said = sizing.shown_answers or sizing.answers  # the sentences in the table's unit
    for answer in said:
        lines += _wrap(_labelled(answer.mode, answer.statement))
    limited = [a for a in said if a.limits is not None]
    if limited:
        lines += ["", *_wrap(_limits_title(sizing.motor), indent="")]
        for answer in limited:
            assert answer.limits is not None
            lines += _wrap(_labelled(answer.mode, answer.limits.statement))
    if sizing.conclusion:
        lines += ["", *_wrap(sizing.conclusion, indent="")]
    return "\n".join(lines) + "\n"


def _labelled(mode: Mode, text: str) -> str:
    return (text if text.startswith(mode.label) else f"{mode.label}: {text}") + "."


# a number and its unit, and comparisons, stay on one line
_UNBROKEN = re.compile(r"(?<=\d) (?=[^\W\d])|(?<=[<>=]) | (?=[<>=])")


def _wrap(text: str, indent: str = "  ") -> list[str]:
    kept = _UNBROKEN.sub("\u00a0", text)
    lines = textwrap.wrap(kept, width=80, subsequent_indent=indent, break_on_hyphens=False)
    return [line.replace("\u00a0", " ") for line in lines]


def _header(sizing: Sizing) -> list[str]:
    motor, targets, q = sizing.motor, sizing.targets, exact_number(sizing.q)
    wanted = [f"v̄∞ ≥ {_in_unit(targets.velocity, targets.velocity, 'mm/s', 1e-3)}"]
    if targets.startup_time is not None:
        wanted.append(
            f"T·p_{q} ≤ {_in_unit(targets.startup_time, targets.startup_time, 'ms', 1e-3)}"
        )
    if targets.smoothness is not None:  # with the digits the sentences give it (1.6000001)
        wanted.append(f"ς∞ ≥ {exact_number(targets.smoothness)}")
    at = ""
    if sizing.vary != "kappa":  # the kappas of the families sized (--mode): not of the other
        families = {answer.mode.slip_slip for answer in sizing.answers}
        kappas = [
            f"{kappa_text(kappa)} ({name})"
            for slip_slip, kappa, name in (
                (False, sizing.stick_slip_kappa, "stick-slip"),
                (True, sizing.slip_slip_kappa, "slip-slip"),
            )
            if slip_slip in families
        ]
        at = f" at κ = {', '.join(kappas)}"
    return [
        motor.name + (f" ({motor.source.file})" if motor.source else ""),
        f"sizing {_NAMES[sizing.vary]} for {', '.join(wanted)}{at}",
        f"{sizing.direction} direction; start-up to {q}·v̄∞ by "
        f"{CRITERION_TEXT[sizing.startup_criterion]}",
        *other_direction(motor, sizing.direction),
    ]


def _limits_title(motor: Motor) -> str:
    actuator = motor.actuator
    assert actuator is not None
    named = [
        f"{name} {getattr(actuator, name)}"
        for name in ("max_frequency", "max_acceleration")
        if getattr(actuator, name) is not None
    ]
    return f"actuator limits ({', '.join(named)}), over kappa for the motor as written:"


def _unit_of(motor: Motor, vary: Vary, shown: tuple[str, float] | None) -> tuple[str, float] | None:
    """The unit and SI scale the varied parameter is shown in: ``shown`` where given (see
    :attr:`Sizing.shown_unit`), else the file's; None for kappa."""
    if vary == "kappa":
        return None
    if shown is not None:
        return shown
    written = getattr(motor, vary)
    return written.unit, float(written.scale)


def _value_title(sizing: Sizing) -> str:
    unit = _unit_of(sizing.motor, sizing.vary, sizing.shown_unit)
    if unit is None:
        return "κ"
    symbol = {"stroke": "x_R,max", "contact_force": "F_M", "slider_mass": "m_S"}[sizing.vary]
    return f"{symbol} [{pretty_unit(unit[0])}]"


def _value_cell(sizing: Sizing, answer: ModeAnswer) -> str:
    value = answer.sizing.value
    assert value is not None
    if math.isinf(value):
        return "any"
    unit = _unit_of(sizing.motor, sizing.vary, sizing.shown_unit)
    scale = 1.0 if unit is None else unit[1]
    spans = answer.sizing.spans
    toward = _least_toward(sizing.vary)
    if value == 0.0 and not answer.sizing.attained:
        return "any"  # down to 0: no least value (calc.design._Context.accepted)
    first = (spans[-1] if _least_is_largest(sizing.vary) else spans[0]) if spans else None
    within = first if answer.sizing.attained else None
    digits = _digits_within(value, within, scale, 6, toward)
    rounded = rounded_toward(value / scale, digits, toward)
    if digits > 6:  # a narrow range: the digits that keep the value inside it
        shown = _sig(rounded, digits)
    else:
        shown = short_number(rounded) if sizing.vary == "kappa" else significant(rounded)
    if answer.sizing.attained:
        return shown
    return ("< " if _least_is_largest(sizing.vary) else "> ") + shown


def _within_cell(check: LimitCheck | None) -> str:
    if check is None or check.ok:
        return "yes"
    over = [
        n for n, ok in (("f", check.frequency_ok), ("a_R", check.acceleration_ok)) if ok is False
    ]
    return "no: " + ", ".join(over)
