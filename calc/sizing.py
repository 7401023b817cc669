r"""Inverse design: where one varied parameter meets targets on the table-2 indicators.

A *bound* is a target on an indicator of one mode (v̄∞ >= V, T p_q <= t_max, ς∞ >= S) or
an actuator limit (1/T <= f_max as T >= 1/f_max, a_R <= a_max). Sizing finds, for one
mode, every value of one varied parameter at which all bounds hold -- a union of spans --
and the least demanding of them:

``kappa``
    kappa = a_R / a_0^+ within the mode's range; least demanding: the smallest, the lowest
    drive acceleration.
``stroke``
    x_R,max at the motor's kappa; least demanding: the smallest actuator stroke.
``contact_force``, ``slider_mass``
    F_M or m_S at the motor's kappa. Both act only through the specific contact force
    w = F_c / m_S = F_M / m_S - g cos(gamma), which sets a_0^+ = mu_0 w - g sin(gamma) and
    a_d^+- = +-mu_d w - g sin(gamma) (eqs. 6-9). Least demanding: the smallest w, that is
    the smallest contact force, or the heaviest slider (the largest payload).

Internally every parameter is a coordinate z > 0 whose least demanding value is its
smallest: z = kappa, x_R,max or w (slider mass falls as w rises).

How a bound is solved
---------------------
The domain of z is cut at the turning points of the indicator into pieces on which it is
monotonic; on each piece the bound holds on one side of a single crossing, found by the
closed-form inversion where there is one and by bracketed root finding (Brent's method, in
log z) elsewhere. Shapes over kappa, with c = -a_d^-:

======================  ===========================  ===================  ==========  =============
mode                    v̄∞                           T                    ς∞          p_q
======================  ===========================  ===================  ==========  =============
discrete stick-slip     rises; eq. (20) inverted:    least at a_R = c;    1/2         1
                        a_R = 2 v̄∞² / x_R,max        quadratic in √a_R
continuous stick-slip   rises; root finding          falls                rises       1 or 2
discrete slip-slip      falls; eq. (43) inverted:    falls                1/2         1
                        a_R = x_R,max a_d^+² / 2v̄∞²
continuous slip-slip    falls for a_R < c/2, then    falls                rises       rises, no
                        rises; eq. (57) is quadratic                                  bound
                        in √a_R
======================  ===========================  ===================  ==========  =============

The continuous slip-slip velocity of eq. (57) goes as (2 a_R - a_d^-)/√a_R, so it falls
just above kappa = 1 wherever 2 a_0^+ < |a_d^-|: on a steep rod driven uphill. Over the
stroke every velocity and period goes as √x_R,max (closed form) and p_q, ς∞ stay fixed.
Over w the turning points are found by sampling and bounded minimisation (continuous
modes have one minimum of v̄∞ on a rod driven downhill, where a_d^- -> 0 near the least w
that still drives the slider both ways).

The jump at kappa = 1: stick-slip modes end at kappa = 1 with the slider stuck at
a_R = a_0^+; slip-slip modes start just above, with the slider at a_d^+ < a_0^+, so their
values at kappa -> 1+ are limits that no kappa attains. A least demanding value at such an
open end is reported as not attained (:attr:`ModeSizing.attained`).

The start-up time T p_q is a step function times a smooth one: p_q is a non-decreasing
integer in kappa (and monotonic in w), T falls. On each step t = n T is solved as the
bound T <= t_max / n; steps are found by bisection on p_q, and runs of steps that are
wholly met (max p · max T <= t_max) or wholly missed (min p · min T > t_max) are settled
without visiting each step. A cut falls between neighbouring floats, both sides closed,
so that every piece is probed at its own ends. Past kappa ~ 1e15 in continuous slip-slip
p_q (~ 2.5 kappa there) steps by more than one from one float to the next: a piece of two
neighbouring floats is then two steps of one value each. Continuous slip-slip has no last
step: there the search ends where even the slider's fastest possible start, q v̄∞ / a_d^+
(it never accelerates faster than a_d^+), exceeds t_max.

References
----------
.. [1] M. Hunstig, T. Hemsel, W. Sextro, "Stick-slip and slip-slip operation of
   piezoelectric inertia drives - Part I: Ideal excitation", Sensors and Actuators A.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, replace
from typing import Literal, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from calc.accelerations import Accelerations, characteristic_accelerations, incline
from calc.accelerations import contact_force as normal_force
from calc.modes import Indicators, Interval, Mode, indicators, kappa_range
from calc.startup import Criterion

FloatArray = NDArray[np.float64]
Vary = Literal["kappa", "stroke", "contact_force", "slider_mass"]
VARIES: tuple[Vary, ...] = ("kappa", "stroke", "contact_force", "slider_mass")
Indicator = Literal["velocity", "smoothness", "period", "startup_time", "rod_acceleration"]
Sense = Literal["min", "max"]

_WALK = 8.0  # factor per step when looking for a bracket towards 0 or infinity
_WALK_STEPS = 40  # 8^40 ~ 1e36: beyond that a crossing is taken not to exist
NUDGE = 1e-9  # relative step inside an open end, where its limit is not attained
_MAX_NODES = 20000  # start-up search: spans visited at most
_MAX_ROD_ACCELERATION = 1e300  # m/s^2: the start-up search ends below where a_R overflows


# -- spans --------------------------------------------------------------------------


@dataclass(frozen=True)
class Span:
    """An interval of the varied parameter; ``high`` may be infinite."""

    low: float
    high: float
    low_closed: bool = True
    high_closed: bool = True

    @property
    def empty(self) -> bool:
        return self.low > self.high or (
            self.low == self.high and not (self.low_closed and self.high_closed)
        )

    @classmethod
    def of_kappas(cls, interval: Interval) -> Span:
        """The kappas of a mode's :class:`~calc.modes.Interval`, low < kappa (<=) high."""
        return cls(interval.low, interval.high, False, interval.high_inclusive)

    def contains(self, z: float) -> bool:
        above = z > self.low or (z == self.low and self.low_closed)
        below = z < self.high or (z == self.high and self.high_closed)
        return above and below

    def intersect(self, other: Span) -> Span:
        if self.low == other.low:
            low, low_closed = self.low, self.low_closed and other.low_closed
        else:
            low, low_closed = max((self.low, self.low_closed), (other.low, other.low_closed))
        if self.high == other.high:
            high, high_closed = self.high, self.high_closed and other.high_closed
        else:
            high, high_closed = min((self.high, self.high_closed), (other.high, other.high_closed))
        return Span(low, high, low_closed, high_closed)

    def ends(self) -> tuple[float, float]:
        """Finite points standing for the ends: an open end is taken 1e-12 (relative)
        inside, where the formulas are not singular (at the least w that drives the
        slider downhill, a_d^- = 0 up to rounding)."""
        low, high = self.low, self.high
        if not self.low_closed and low > 0.0 and low * (1 + 1e-12) < high:
            low *= 1 + 1e-12
        if not self.high_closed and math.isfinite(high) and low < high * (1 - 1e-12):
            high *= 1 - 1e-12
        return low, high

    def inner_point(self) -> float:
        """The least value of the span, or one just inside where it is not attained."""
        if self.low_closed:
            return self.low
        if self.low == 0.0:
            return self.high * NUDGE if math.isfinite(self.high) else 1.0
        nudged = self.low * (1.0 + NUDGE)
        return nudged if nudged < self.high else math.sqrt(self.low * self.high)


def _above(z: float) -> float:
    """The next float above ``z``. The start-up search cuts a piece into [low, z] and
    [_above(z), high], both closed, so that each is probed at its ends: an open end would
    be probed 1e-12 (relative) inside (:meth:`Span.ends`), and a step of p_q there missed
    (at kappa ~ 1e11 in continuous slip-slip the steps are about that narrow)."""
    return math.nextafter(z, math.inf)


def _merge(spans: Sequence[Span]) -> list[Span]:
    """Sorted, non-empty, with touching spans joined: overlapping, meeting at an end one
    of them holds, or closed at neighbouring floats (no float lies between)."""
    out: list[Span] = []
    for span in sorted((s for s in spans if not s.empty), key=lambda s: (s.low, not s.low_closed)):
        if out:
            last = out[-1]
            touching = (
                last.high > span.low
                or (last.high == span.low and (last.high_closed or span.low_closed))
                or (last.high_closed and span.low_closed and _above(last.high) == span.low)
            )
            if touching:
                if (span.high, span.high_closed) > (last.high, last.high_closed):
                    out[-1] = Span(last.low, span.high, last.low_closed, span.high_closed)
                continue
        out.append(span)
    return out


def intersect_spans(first: Sequence[Span], second: Sequence[Span]) -> list[Span]:
    """The intersection of two unions of spans."""
    return _merge([a.intersect(b) for a in first for b in second])


# -- the motor and the bounds ---------------------------------------------------------


@dataclass(frozen=True)
class MotorParameters:
    """A motor in SI units, in the frame of travel (negative travel: gamma -> -gamma)."""

    stroke: float
    """x_R,max [m]."""
    rod_mass: float
    """m_R [kg]."""
    slider_mass: float
    """m_S [kg]."""
    contact_force: float
    """Additional normal force F_M [N]."""
    static_friction: float
    """mu_0 [-]."""
    dynamic_friction: float
    """mu_d [-]."""
    gravity: float
    """g [m/s^2]."""
    orientation: float
    """gamma [rad], in the frame of travel."""
    stick_slip_kappa: float
    """kappa of the stick-slip modes where kappa is not varied."""
    slip_slip_kappa: float
    """kappa of the slip-slip modes where kappa is not varied."""

    @property
    def specific_force(self) -> float:
        """w = F_c / m_S = F_M / m_S - g cos(gamma) [m/s^2]."""
        cos = float(incline(self.orientation)[1])
        return self.contact_force / self.slider_mass - self.gravity * cos

    def accelerations(self) -> Accelerations:
        """a0+-, ad+- of eqs. (6)-(9), in the core's arithmetic (:meth:`Motor.accelerations`,
        from F_c and m_S, not through w), so that a kappa or a stroke sized here is where
        the core's evaluation puts it: where g sin(gamma) nearly cancels mu_d w, w = F_M /
        m_S - g cos(gamma) made a_d+ ~ 5e-9 m/s^2 differ by 1e-7 (relative), more than
        an answer is moved to meet its target or limit."""
        f_c = normal_force(self.contact_force, self.slider_mass, self.gravity, self.orientation)
        return characteristic_accelerations(
            self.slider_mass, f_c, self.static_friction, self.dynamic_friction,
            self.gravity, self.orientation,
        )  # fmt: skip

    def kappa(self, mode: Mode) -> float:
        return self.slip_slip_kappa if mode.slip_slip else self.stick_slip_kappa


class Bound(NamedTuple):
    """A target or limit on one indicator: ``indicator >= level`` (min) or ``<=`` (max)."""

    indicator: Indicator
    sense: Sense
    level: float

    def holds(self, value: float) -> bool:
        return value >= self.level if self.sense == "min" else value <= self.level


@dataclass(frozen=True)
class Extreme:
    """The best value of an indicator over a range of the varied parameter."""

    value: float
    """The best value; inf where it grows without bound."""
    at: float
    """Where it is reached, as a value of the varied parameter (inf or 0 for a limit)."""
    attained: bool
    """False where it is only approached: at an open end of the range, or at infinity."""
    trend: Literal["rises", "falls", "constant"] | None
    """How the indicator goes as the parameter rises, where it is monotonic or constant
    over the whole range."""


# -- one mode with one parameter varied ------------------------------------------------


class _Family:
    """The indicators of one mode as functions of the coordinate z of the module docstring."""

    domain: Span
    reference: float
    constant_periods: bool = False
    reversed: bool = False
    """True where the parameter falls as z rises (the slider mass)."""

    def __init__(self, mode: Mode, motor: MotorParameters, q: float, criterion: Criterion):
        self.mode, self.motor, self.q, self.criterion = mode, motor, q, criterion
        self.kappa = motor.kappa(mode)
        self._cache: dict[tuple[str, float], float] = {}

    def drive(self, z: FloatArray) -> tuple[ArrayLike, ArrayLike, ArrayLike, ArrayLike]:
        """(x_R,max, a_R, a_d^+, a_d^-) at z."""
        raise NotImplementedError

    def indicators(self, z: ArrayLike) -> Indicators:
        x, a_r, ad_p, ad_m = self.drive(np.asarray(z, dtype=float))
        with np.errstate(all="ignore"):
            return indicators(self.mode, x, a_r, ad_p, ad_m, self.q, self.criterion)

    def values(self, name: str, z: ArrayLike) -> FloatArray:
        """One indicator (or 'rod_acceleration', 'startup_periods') at z."""
        zs = np.asarray(z, dtype=float)
        if name == "rod_acceleration":
            return np.broadcast_to(np.asarray(self.drive(zs)[1], dtype=float), zs.shape)
        return np.asarray(getattr(self.indicators(zs), name), dtype=float)

    def value(self, name: str, z: float) -> float:
        """One indicator at one z (remembered)."""
        key = (name, z)
        if key not in self._cache:
            self._cache[key] = float(self.values(name, z))
        return self._cache[key]

    def periods(self, z: float) -> int:
        return round(self.value("startup_periods", z))

    def turning_points(self, name: str) -> list[float]:
        """Where ``name`` changes between rising and falling, inside the domain."""
        return []

    def inverse(self, name: str, level: float, piece: Span) -> float | None:
        """z at which ``name`` equals ``level`` on a monotonic piece, in closed form;
        None where there is none (root finding then)."""
        raise NotImplementedError

    def periods_at_high(self) -> int:
        """p_q as z -> infinity, for start-up windows without an upper end (only where
        p_q varies over such a window: over w)."""
        raise NotImplementedError

    def startup_window(self, limit: float, within: Span) -> Span:
        """The part of ``within`` outside which T p_q > ``limit`` for sure."""
        return within

    def to_parameter(self, z: float) -> float:
        """The varied parameter (kappa, or SI) at z."""
        return z

    def parameter_span(self, span: Span) -> Span:
        """A span of z as a span of the varied parameter."""
        return Span(
            self.to_parameter(span.low), self.to_parameter(span.high), span.low_closed,
            span.high_closed,
        )  # fmt: skip


class _KappaFamily(_Family):
    """z = kappa; a_R = kappa a_0^+ at the motor's accelerations."""

    def __init__(self, mode: Mode, motor: MotorParameters, q: float, criterion: Criterion):
        super().__init__(mode, motor, q, criterion)
        acc = motor.accelerations()
        self.a0, self.ad_p, self.ad_m = float(acc.a0_plus), float(acc.ad_plus), float(acc.ad_minus)
        self.c = -self.ad_m
        self.domain = Span.of_kappas(kappa_range(mode))
        self.reference = self.kappa
        self.constant_periods = not mode.continuous
        self.x = motor.stroke

    def drive(self, z: FloatArray) -> tuple[ArrayLike, ArrayLike, ArrayLike, ArrayLike]:
        return self.x, z * self.a0, self.ad_p, self.ad_m

    def turning_points(self, name: str) -> list[float]:
        if name == "velocity" and self.mode is Mode.CONTINUOUS_SLIP_SLIP:
            points = [self.c / (2.0 * self.a0)]  # eq. (57): least at 2 a_R = |a_d^-|
        elif name == "period" and self.mode is Mode.DISCRETE_STICK_SLIP:
            points = [self.c / self.a0]  # eq. (19): least at a_R = |a_d^-|
        else:
            points = []
        return [k for k in points if self.domain.low < k < self.domain.high]

    def inverse(self, name: str, level: float, piece: Span) -> float | None:
        x, c, ad_p, mode = self.x, self.c, self.ad_p, self.mode
        a_r: float | None = None
        if name == "rod_acceleration":
            a_r = level
        elif name == "velocity" and mode is Mode.DISCRETE_STICK_SLIP:
            a_r = 2.0 * level**2 / x  # eq. (20)
        elif name == "velocity" and mode is Mode.DISCRETE_SLIP_SLIP:
            a_r = x * ad_p**2 / (2.0 * level**2)  # eq. (43)
        elif name == "velocity" and mode is Mode.CONTINUOUS_SLIP_SLIP:
            # eq. (57): v = K (2 s + c/s), s = sqrt(a_R), K = a_d^+ sqrt(x/2) / (a_d^+ + c)
            gain = ad_p * math.sqrt(x / 2.0) / (ad_p + c)
            a_r = self._quadratic_root(2.0 * gain, level, gain * c, piece, c / 2.0)
        elif name == "smoothness" and mode.continuous:
            a_r = (level - 0.5) * c  # eqs. (32), (59)
        elif name == "period" and mode.continuous:
            a_r = 2.0 * x / level**2  # eqs. (28), (46)
        elif name == "period" and mode is Mode.DISCRETE_SLIP_SLIP:
            a_r = 2.0 * x * (1.0 + ad_p / c) ** 2 / level**2  # eq. (42)
        elif name == "period" and mode is Mode.DISCRETE_STICK_SLIP:
            # eq. (19): T / sqrt(2 x) = 1/s + s/c, s = sqrt(a_R)
            a_r = self._quadratic_root(1.0 / c, level / math.sqrt(2.0 * x), 1.0, piece, c)
        return None if a_r is None else a_r / self.a0

    def _quadratic_root(
        self, a: float, b: float, c: float, piece: Span, turning_a_r: float
    ) -> float | None:
        """a_R = s^2 for the root s of a s^2 - b s + c = 0 on the piece's side of the turn."""
        discriminant = b * b - 4.0 * a * c
        if discriminant < 0.0:
            return None
        root = math.sqrt(discriminant)
        rising = piece.low * self.a0 >= turning_a_r * (1.0 - 1e-12)
        s = (b + root) / (2.0 * a) if rising else 2.0 * c / (b + root)  # no cancellation
        return s * s

    def startup_window(self, limit: float, within: Span) -> Span:
        x, a0 = self.x, self.a0
        if not self.mode.slip_slip:
            # every stick-slip period is at least sqrt(2 x / a_R) (eqs. 19, 28)
            return within.intersect(Span(2.0 * x / (limit**2 * a0), math.inf))
        if self.mode is Mode.DISCRETE_SLIP_SLIP:
            return within
        # Continuous slip-slip: the slider never accelerates faster than a_d^+, so reaching
        # q v̄∞ takes at least q v̄∞ / a_d^+; beyond the kappa where that exceeds the limit
        # (on the rising branch of eq. 57) the start-up time does too.
        rising = Span(max([self.domain.low, *self.turning_points("velocity")]), math.inf)
        cap = self.inverse("velocity", limit * self.ad_p / self.q, rising)
        if cap is not None and not math.isfinite(cap):
            # a tiny q puts that kappa beyond the floats: end where the arithmetic does
            cap = _MAX_ROD_ACCELERATION / a0
        return within.intersect(Span(0.0, rising.low if cap is None else max(cap, rising.low)))


class _StrokeFamily(_Family):
    """z = x_R,max at the motor's kappa: every v̄∞ and T goes as sqrt(x_R,max)."""

    def __init__(self, mode: Mode, motor: MotorParameters, q: float, criterion: Criterion):
        super().__init__(mode, motor, q, criterion)
        acc = motor.accelerations()
        self.a_r = self.kappa * float(acc.a0_plus)
        self.ad_p, self.ad_m = float(acc.ad_plus), float(acc.ad_minus)
        self.domain = Span(0.0, math.inf, False, False)
        self.reference = motor.stroke
        self.constant_periods = True  # p_q depends on the accelerations only

    def drive(self, z: FloatArray) -> tuple[ArrayLike, ArrayLike, ArrayLike, ArrayLike]:
        return z, self.a_r, self.ad_p, self.ad_m

    def inverse(self, name: str, level: float, piece: Span) -> float | None:
        if name not in ("velocity", "period"):
            return None  # smoothness, rod acceleration: independent of the stroke
        at_reference = self.value(name, self.reference)
        return self.reference * (level / at_reference) ** 2  # both go as sqrt(x_R,max)


class _LoadFamily(_Family):
    """z = w = F_c / m_S at the motor's kappa; F_M or m_S is the varied parameter."""

    def __init__(
        self, mode: Mode, motor: MotorParameters, q: float, criterion: Criterion, vary: Vary
    ):
        super().__init__(mode, motor, q, criterion)
        self.vary = vary
        self.mu0, self.mud = motor.static_friction, motor.dynamic_friction
        sin, cos = (float(x) for x in incline(motor.orientation))
        self.along, self.across = motor.gravity * sin, motor.gravity * cos
        # the motor must drive the slider both ways, mu_d w > |g sin(gamma)| (section 2.3);
        # F_M >= 0 (contact force) or m_S finite (slider mass) needs w >= -g cos(gamma)
        drives = abs(self.along) / self.mud
        floor, floor_closed = -self.across, vary == "contact_force"
        if floor > drives:
            self.domain = Span(floor, math.inf, floor_closed, False)
        else:
            self.domain = Span(drives, math.inf, False, False)
        if vary == "slider_mass" and motor.contact_force == 0.0:
            raise ValueError("with F_M = 0 the slider mass cancels out of every acceleration")
        self.reversed = vary == "slider_mass"
        self.constant_periods = self.along == 0.0  # p_q depends on g sin(gamma) / w only
        self.reference = motor.specific_force
        self.x = motor.stroke
        self._turning: dict[str, list[float]] = {}

    def drive(self, z: FloatArray) -> tuple[ArrayLike, ArrayLike, ArrayLike, ArrayLike]:
        a0 = self.mu0 * z - self.along  # eq. (6)
        return self.x, self.kappa * a0, self.mud * z - self.along, -self.mud * z - self.along

    def _w_of_rod_acceleration(self, a_r: float) -> float:
        return (a_r / self.kappa + self.along) / self.mu0  # eq. (6) solved for w

    def turning_points(self, name: str) -> list[float]:
        if name not in self._turning:
            self._turning[name] = self._find_turning_points(name)
        return self._turning[name]

    def _find_turning_points(self, name: str) -> list[float]:
        """Sampled over w - w_low from 1e-9 to 1e9 w_low, refined by bounded minimisation."""
        if name not in ("velocity", "period") or self.along == 0.0:
            return []  # without gravity along the rod every indicator is a power of w
        from scipy.optimize import minimize_scalar  # type: ignore[import-untyped]

        low = self.domain.low
        grid = low * (1.0 + np.geomspace(1e-9, 1e9, 721))
        f = self.values(name, grid)
        with np.errstate(invalid="ignore"):  # inf - inf at a singular end: no slope
            step = np.diff(f)
        slope = np.sign(np.where(np.abs(step) > 1e-13 * np.abs(f[1:]), step, 0.0))
        points = []
        for i in np.flatnonzero(slope[:-1] * slope[1:] < 0) + 1:
            sign = 1.0 if slope[i - 1] < 0 else -1.0  # a minimum, or a maximum
            found = minimize_scalar(
                lambda t, sign=sign: sign * float(self.values(name, math.exp(t))),
                bounds=(math.log(grid[i - 1]), math.log(grid[i + 1])),
                method="bounded",
                options={"xatol": 1e-12},
            )
            points.append(math.exp(float(found.x)))
        return points

    def inverse(self, name: str, level: float, piece: Span) -> float | None:
        mode, x = self.mode, self.x
        if name == "rod_acceleration":
            return self._w_of_rod_acceleration(level)
        if name == "period" and mode.continuous:
            return self._w_of_rod_acceleration(2.0 * x / level**2)  # eqs. (28), (46)
        if name == "velocity" and mode is Mode.DISCRETE_STICK_SLIP:
            return self._w_of_rod_acceleration(2.0 * level**2 / x)  # eq. (20)
        if name == "smoothness" and mode.continuous:
            # eqs. (32), (59): 1/2 + kappa (mu_0 w - g sin) / (mu_d w + g sin) = level
            excess = level - 0.5
            slope = self.kappa * self.mu0 - excess * self.mud
            if slope == 0.0 or self.along == 0.0:
                return None  # on a level rod ς∞ does not depend on w
            return self.along * (self.kappa + excess) / slope
        return None

    def periods_at_high(self) -> int:
        # p_q depends on ratios of the accelerations only, which tend to those of a
        # level rod (g sin(gamma) / w -> 0): evaluate them at w = 1, gamma = 0
        ind = indicators(
            self.mode, self.x, self.kappa * self.mu0, self.mud, -self.mud, self.q, self.criterion
        )
        return int(ind.startup_periods)

    def to_parameter(self, z: float) -> float:
        if self.vary == "contact_force":
            return self.motor.slider_mass * (z + self.across)
        total = z + self.across  # slider mass: m_S = F_M / (w + g cos(gamma))
        return math.inf if total <= 0.0 else self.motor.contact_force / total

    def parameter_span(self, span: Span) -> Span:
        if self.vary == "contact_force":
            return super().parameter_span(span)
        low, high = self.to_parameter(span.high), self.to_parameter(span.low)
        return Span(low, high, span.high_closed, span.low_closed)


def _family(
    vary: Vary, mode: Mode, motor: MotorParameters, q: float, criterion: Criterion
) -> _Family:
    if vary == "kappa":
        return _KappaFamily(mode, motor, q, criterion)
    if vary == "stroke":
        return _StrokeFamily(mode, motor, q, criterion)
    return _LoadFamily(mode, motor, q, criterion, vary)


# -- solving a bound --------------------------------------------------------------------


def _pieces(family: _Family, name: str, within: Span) -> list[Span]:
    """``within`` cut at the turning points of ``name``: pieces where it is monotonic."""
    cuts = [t for t in family.turning_points(name) if within.low < t < within.high]
    edges = [within.low, *cuts, within.high]
    last = len(edges) - 2
    return [
        Span(lo, hi, i > 0 or within.low_closed, i < last or within.high_closed)
        for i, (lo, hi) in enumerate(itertools.pairwise(edges))
    ]


def _walk(f: Callable[[float], bool], start: float, factor: float) -> float:
    """From ``start`` by ``factor`` per step until ``f`` changes, for at most 40 steps."""
    first, z = f(start), start
    for _ in range(_WALK_STEPS):
        z *= factor
        if f(z) != first:
            break
    return z


def _probes(family: _Family, piece: Span, test: Callable[[float], bool]) -> tuple[float, float]:
    """Finite points standing for the ends of a monotonic piece: the ends (or just inside
    open ones), or, towards 0 or infinity, the first point where ``test`` changes (or
    8^40 away)."""
    low, high = piece.ends()
    if low > 0.0 and math.isfinite(high):
        return low, high
    if low > 0.0:
        return low, _walk(test, low, _WALK)
    if math.isfinite(high):
        return _walk(test, high, 1.0 / _WALK), high
    start = family.reference
    return _walk(test, start, 1.0 / _WALK), _walk(test, start, _WALK)


def _gap(value: float, level: float) -> float:
    """Relative signed distance of ``value`` from ``level``, finite for infinite values."""
    if math.isinf(value):
        return math.copysign(1.0, value)
    return (value - level) / (abs(value) + abs(level))


def _crossing(f: Callable[[float], float], level: float, low: float, high: float) -> float:
    """The z in [low, high] where the monotonic f equals level (Brent's method in log z)."""
    from scipy.optimize import brentq

    root = brentq(
        lambda t: _gap(f(math.exp(t)), level),
        math.log(low),
        math.log(high),
        xtol=1e-15,
        rtol=4 * np.finfo(float).eps,
        maxiter=500,
    )
    return min(max(math.exp(float(root)), low), high)


def _monotone_spans(family: _Family, bound: Bound, piece: Span) -> list[Span]:
    """Where ``bound`` holds on a piece where its indicator is monotonic."""

    def f(z: float) -> float:
        return family.value(bound.indicator, z)

    low, high = _probes(family, piece, lambda z: bound.holds(f(z)))
    at_low, at_high = bound.holds(f(low)), bound.holds(f(high))
    if at_low and at_high:
        return [piece]
    if not (at_low or at_high):
        return []
    root = family.inverse(bound.indicator, bound.level, piece)
    if root is None or not (low * (1 - 1e-12) <= root <= high * (1 + 1e-12)):
        root = _crossing(f, bound.level, low, high)
    root = min(max(root, piece.low), piece.high)
    if at_low:
        return [Span(piece.low, root, piece.low_closed, True)]
    return [Span(root, piece.high, True, piece.high_closed)]


def _bound_spans(family: _Family, bound: Bound, within: Span) -> list[Span]:
    """Where a bound on a smooth indicator holds within ``within``."""
    spans: list[Span] = []
    for piece in _pieces(family, bound.indicator, within):
        spans += _monotone_spans(family, bound, piece)
    return _merge(spans)


def _step_edge(family: _Family, low: float, high: float) -> float:
    """The last z in [low, high] with p_q(z) = p_q(low), where p_q(high) differs by one."""
    before = family.periods(low)
    for _ in range(200):
        middle = math.sqrt(low * high)
        if not low < middle < high:
            break
        if family.periods(middle) == before:
            low = middle
        else:
            high = middle
    return low


class _Step(NamedTuple):
    """A span of the start-up search: one step of p_q, or a run settled as a whole."""

    span: Span
    periods: int | None
    """p_q on a single step; None for a settled run."""
    met: bool | None
    """For a settled run: whether the start-up bound holds throughout (or nowhere)."""


# settles a run from (p_q low, p_q high, T low, T high) over it, or leaves it to be split
_Settle = Callable[[int, int, float, float], bool | None]


def _steps(family: _Family, window: Span, settle: _Settle) -> Iterator[_Step]:
    """The steps of p_q in ``window``, cut where T is monotonic, with runs of steps that
    ``settle`` decides from their extreme p_q and T left whole."""
    stack = list(reversed(_pieces(family, "period", window)))
    for _ in range(_MAX_NODES):
        if not stack:
            return
        piece = stack.pop()
        low, high = piece.low, piece.high
        assert low > 0.0, "start-up windows start above z = 0"
        at_low, at_high = piece.ends()
        p_low, t_low = family.periods(at_low), family.value("period", at_low)
        if math.isinf(high):
            p_high, t_high = family.periods_at_high(), 0.0  # T -> 0 as z -> infinity
        else:
            p_high, t_high = family.periods(at_high), family.value("period", at_high)
        met = settle(min(p_low, p_high), max(p_low, p_high), *sorted((t_low, t_high)))
        if met is not None:
            yield _Step(piece, None, met)
        elif p_low == p_high:
            yield _Step(piece, p_low, None)
        elif math.isfinite(high) and abs(p_high - p_low) == 1:
            edge = _step_edge(family, low, high)
            yield _Step(Span(low, edge, piece.low_closed, True), p_low, None)
            yield _Step(Span(_above(edge), high, True, piece.high_closed), p_high, None)
        elif _above(low) >= high:
            # No float lies between the ends: p_q steps by more than one from one float to
            # the next (continuous slip-slip past kappa ~ 1e15, where p_q ~ 2.5 kappa), so
            # the piece cannot be split and each end is a step of its own.
            if piece.low_closed:
                yield _Step(Span(low, low), p_low, None)
            if piece.high_closed:
                yield _Step(Span(high, high), p_high, None)
        else:
            if math.isfinite(high):  # low <= middle < high: each half is smaller
                middle = min(math.sqrt(low * high), math.nextafter(high, 0.0))
            else:
                middle = low * _WALK
            stack.append(Span(_above(middle), high, True, piece.high_closed))
            stack.append(Span(low, middle, piece.low_closed, True))
    raise RuntimeError("start-up search did not settle")  # pragma: no cover


def _startup_spans(family: _Family, limit: float, within: Span) -> list[Span]:
    """Where T p_q <= ``limit`` within ``within``."""
    window = family.startup_window(limit, within)
    if window.empty:
        return []
    if family.constant_periods:
        inside = window.contains(family.reference)
        n = family.periods(family.reference if inside else window.inner_point())
        return _bound_spans(family, Bound("period", "max", limit / n), window)

    def settle(p_low: int, p_high: int, t_low: float, t_high: float) -> bool | None:
        if p_high * t_high <= limit:
            return True
        if p_low * t_low > limit:
            return False
        return None

    spans: list[Span] = []
    for step in _steps(family, window, settle):
        if step.periods is not None:
            spans += _bound_spans(family, Bound("period", "max", limit / step.periods), step.span)
        elif step.met:
            spans.append(step.span)
    return _merge(spans)


def _least_startup(family: _Family, within: Span) -> Extreme:
    """The shortest start-up time T p_q within ``within``, by branch and bound."""
    start = family.reference if within.contains(family.reference) else within.inner_point()
    best = Extreme(family.value("startup_time", start), start, True, None)
    window = family.startup_window(best.value, within)  # beyond it: longer than at start
    if window.empty:
        return best

    def settle(p_low: int, p_high: int, t_low: float, t_high: float) -> bool | None:
        return False if p_low * t_low >= best.value else None

    for step in _steps(family, window, settle):
        if step.periods is None:
            continue
        span = step.span
        probes = span.ends()
        for end, probe, closed in (
            (span.low, probes[0], span.low_closed), (span.high, probes[1], span.high_closed)
        ):  # fmt: skip
            if 0.0 < end < math.inf:
                time = step.periods * family.value("period", probe)
                if time < best.value:
                    best = Extreme(time, end, closed, None)
    return best


def _extreme(family: _Family, name: str, sense: Sense, spans: Sequence[Span]) -> Extreme:
    """The largest (sense 'min': what a lower bound could reach) or smallest value of a
    smooth indicator over ``spans``: at an end of a monotonic piece."""

    def better(a: float, b: float) -> bool:
        return a > b if sense == "min" else a < b

    best: Extreme | None = None
    values = []
    for span in spans:
        for piece in _pieces(family, name, span):
            probes = piece.ends()
            for end, probe, closed, inward in (
                (piece.low, probes[0], piece.low_closed, _WALK),
                (piece.high, probes[1], piece.high_closed, 1 / _WALK),
            ):
                if end > 0 and math.isfinite(end):
                    value, at, attained = family.value(name, probe), end, closed
                else:  # a limit towards 0 or infinity
                    other = piece.high if end == 0 else piece.low
                    start = other if 0 < other < math.inf else family.reference
                    far = _walk(lambda _: True, start, 1 / inward)
                    value, at, attained = family.value(name, far), end, False
                    beyond = family.value(name, far / inward)
                    if sense == "min" and beyond > value * (1 + 1e-6) and value > 0:
                        value = math.inf  # still growing 8^40 away: without bound
                values.append(value)
                if best is None or better(value, best.value):
                    best = Extreme(value, at, attained, None)
    assert best is not None
    trend: Literal["rises", "falls", "constant"] | None = None
    if all(math.isclose(v, values[0], rel_tol=1e-12) for v in values):
        trend = "constant"
    elif len(spans) == 1 and len(values) == 2:
        trend = "rises" if values[1] > values[0] else "falls"
    return replace(best, trend=trend)


# -- the result ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Solution:
    """Where one bound holds, as spans of the varied parameter."""

    bound: Bound
    spans: tuple[Span, ...]
    best: Extreme | None
    """Where the bound holds nowhere: the best its indicator reaches, else None."""


@dataclass(frozen=True)
class ModeSizing:
    """One mode sized: where every bound holds, and the least demanding value there.

    Spans and values are in the varied parameter (kappa, or SI units), ascending.
    """

    mode: Mode
    vary: Vary
    domain: Span
    """The admissible values of the parameter."""
    solutions: tuple[Solution, ...]
    spans: tuple[Span, ...]
    """Where every bound holds."""
    value: float | None
    """The least demanding value where every bound holds (an end of one span)."""
    attained: bool
    """False where ``value`` is an open end (e.g. kappa -> 1+): any value just inside works."""
    evaluation_point: float | None
    """``value``, or a value 1e-9 (relative) inside the span where it is not attained."""
    max_velocity: Extreme
    """The highest v̄∞ over the domain (inf: without bound)."""

    @property
    def feasible(self) -> bool:
        return self.value is not None

    @property
    def unreachable(self) -> tuple[Bound, ...]:
        """The bounds that no admissible value meets on its own."""
        return tuple(s.bound for s in self.solutions if not s.spans)


def size_mode(
    mode: Mode,
    vary: Vary,
    motor: MotorParameters,
    bounds: Sequence[Bound],
    *,
    q: float = 0.99,
    criterion: Criterion = "paper",
) -> ModeSizing:
    """Size one mode: where every bound holds as the parameter ``vary`` changes.

    Parameters
    ----------
    mode : Mode
    vary : {"kappa", "stroke", "contact_force", "slider_mass"}
        The parameter to size; the others stay as in ``motor``.
    motor : MotorParameters
        The motor, in the frame of travel.
    bounds : sequence of Bound
        Targets and limits, e.g. ``Bound("velocity", "min", 0.05)``; 'startup_time' is
        T p_q with ``q`` and ``criterion``.
    q : float
        Start-up threshold of p_q.
    criterion : {"paper", "exact"}
        Mean velocity of a period for p_q.

    Returns
    -------
    ModeSizing

    Examples
    --------
    The paper's motor (table 1): eq. (20) limits discrete stick-slip to 39.4 mm/s at
    kappa = 1, while continuous slip-slip meets 50 mm/s at every kappa > 1.

    >>> motor = MotorParameters(25e-6, 2.6e-3, 1.4e-3, 1.0, 0.176, 0.16, 9.81, 0.0, 1.0, 2.0)
    >>> fifty = [Bound("velocity", "min", 0.05)]
    >>> stepping = size_mode(Mode.DISCRETE_STICK_SLIP, "kappa", motor, fifty)
    >>> stepping.value, round(stepping.max_velocity.value * 1e3, 1)
    (None, 39.4)
    >>> sliding = size_mode(Mode.CONTINUOUS_SLIP_SLIP, "kappa", motor, fifty)
    >>> sliding.value, sliding.attained, sliding.spans[0].high
    (1.0, False, inf)
    """
    family = _family(vary, mode, motor, q, criterion)
    spans = [family.domain]
    solutions = []
    for bound in bounds:
        best: Extreme | None = None
        if bound.indicator == "startup_time":
            alone = _startup_spans(family, bound.level, family.domain)
            if not alone:
                best = _least_startup(family, family.domain)
        else:
            alone = _bound_spans(family, bound, family.domain)
            if not alone:
                best = _extreme(family, bound.indicator, bound.sense, [family.domain])
        spans = intersect_spans(spans, alone)
        solutions.append(
            Solution(bound, _to_parameter(family, alone), _best_to_parameter(family, best))
        )
    first = spans[0] if spans else None
    top = _best_to_parameter(family, _extreme(family, "velocity", "min", [family.domain]))
    assert top is not None
    return ModeSizing(
        mode=mode,
        vary=vary,
        domain=family.parameter_span(family.domain),
        solutions=tuple(solutions),
        spans=_to_parameter(family, spans),
        value=None if first is None else family.to_parameter(first.low),
        attained=first is not None and first.low_closed,
        evaluation_point=None if first is None else family.to_parameter(first.inner_point()),
        max_velocity=top,
    )


def _to_parameter(family: _Family, spans: Sequence[Span]) -> tuple[Span, ...]:
    return tuple(sorted((family.parameter_span(s) for s in spans), key=lambda s: s.low))


def _best_to_parameter(family: _Family, best: Extreme | None) -> Extreme | None:
    if best is None:
        return None
    trend = best.trend
    if family.reversed and trend in ("rises", "falls"):
        trend = "falls" if trend == "rises" else "rises"
    return replace(best, at=family.to_parameter(best.at), trend=trend)


def fastest_within(
    mode: Mode,
    motor: MotorParameters,
    limits: Sequence[Bound],
    *,
    q: float = 0.99,
    criterion: Criterion = "paper",
    within: Span | None = None,
) -> Extreme | None:
    """The highest-velocity operating point over kappa that keeps within ``limits``.

    Parameters
    ----------
    mode : Mode
    motor : MotorParameters
    limits : sequence of Bound
        E.g. ``Bound("period", "min", 1 / f_max)``, ``Bound("rod_acceleration", "max", a)``.
    q, criterion
        As for :func:`size_mode`.
    within : Span, optional
        The kappas searched, where fewer than the mode's range (stick-slip 0 < kappa
        <= 1, slip-slip kappa > 1): a motor file's, 1e-12 < kappa <= 1e12.

    Returns
    -------
    Extreme or None
        v̄∞ at its best, ``at`` the kappa; None where no kappa keeps within the limits.

    Examples
    --------
    >>> motor = MotorParameters(25e-6, 2.6e-3, 1.4e-3, 1.0, 0.176, 0.16, 9.81, 0.0, 1.0, 2.0)
    >>> best = fastest_within(Mode.CONTINUOUS_SLIP_SLIP, motor, [Bound("period", "min", 2e-4)])
    >>> round(best.at, 4), round(best.value * 1e3, 2)
    (10.0816, 130.64)
    """
    family = _KappaFamily(mode, motor, q, criterion)
    spans = [family.domain if within is None else family.domain.intersect(within)]
    for bound in limits:
        spans = intersect_spans(spans, _bound_spans(family, bound, family.domain))
    if not spans:
        return None
    return _extreme(family, "velocity", "min", spans)


# -- the drive at an answer ---------------------------------------------------------------


def peak_rod_velocity(stroke: ArrayLike, rod_acceleration: ArrayLike) -> FloatArray:
    r"""Rod velocity at the end of the acceleration phase.

    .. math:: v_{R,max} = a_R \Delta t_1 = \sqrt{2 x_{R,max} a_R}

    Parameters
    ----------
    stroke : array_like
        Rod stroke x_R,max [m].
    rod_acceleration : array_like
        a_R [m/s^2].

    Returns
    -------
    numpy.ndarray
        v_R,max [m/s]; the ideal pull-back that follows is infinitely fast.

    Notes
    -----
    Eqs. (13)-(14) in [1].

    Examples
    --------
    >>> round(float(peak_rod_velocity(25e-6, 123.98773)) * 1e3, 3)  # table 1, kappa = 1
    78.736
    """
    velocity: FloatArray = np.sqrt(
        2.0 * np.asarray(stroke, dtype=float) * np.asarray(rod_acceleration, dtype=float)
    )  # eq. (14)
    return velocity


class ActuatorForce(NamedTuple):
    """The force the actuator exerts on the rod over a period, but for the pull-back [N]."""

    peak: FloatArray
    """The largest, which the actuator must be able to deliver."""
    least: FloatArray
    """The smallest (negative: the actuator must pull), in steady state: in the phase
    after the pull-back, where the slider drags the rod forward."""


def actuator_force(
    mode: Mode,
    rod_mass: ArrayLike,
    slider_mass: ArrayLike,
    rod_acceleration: ArrayLike,
    ad_plus: ArrayLike,
    ad_minus: ArrayLike,
) -> ActuatorForce:
    r"""Force of the actuator on the rod over a period, from Newton's law.

    The paper prescribes the rod's motion and does not need this force; it follows from
    the forces on the rod along its axis (x, the direction of travel). The actuator pushes
    with F_A; gravity pulls with -m_R g sin(gamma); the slider acts on the rod with the
    reaction -F_f of the friction force F_f it receives (eq. 2: m_S ẍ_S = -F_g sin(gamma)
    + F_f). The normal forces are across the rod. With ẍ_R = a_R:

    .. math::
        m_R a_R = F_A - m_R g \sin\gamma - F_f
        \quad\Longrightarrow\quad
        F_A = m_R (a_R + g \sin\gamma) + F_f,

    and by eq. (2), F_f = m_S (ẍ_S + g sin(gamma)) in every phase:

    - slider stuck (stick-slip, ẍ_S = a_R): F_f = m_S (a_R + g sin(gamma)), the static
      friction of eq. (3), and F_A = (m_R + m_S)(a_R + g sin(gamma)): the whole assembly
      is accelerated up the incline;
    - rod ahead of the slider (slip-slip, ẍ_S = a_d^+): F_f = +mu_d F_c, the slider drags
      on the rod, F_A = m_R (a_R + g sin(gamma)) + mu_d F_c;
    - slider ahead of the rod (continuous modes, the catch-up of Delta t_2 after each
      pull-back, ẍ_S = a_d^-): F_f = -mu_d F_c, the slider pushes the rod forward,
      F_A = m_R (a_R + g sin(gamma)) - mu_d F_c;
    - rod at rest, slider sliding on (discrete modes, the deceleration phase of eq. 15,
      a_R = 0, ẍ_S = a_d^-): F_f = -mu_d F_c, the actuator holds the rod against the
      slider's drag, F_A = m_R g sin(gamma) - mu_d F_c.

    In the characteristic accelerations (eqs. 8-9), g sin(gamma) = -(a_d^+ + a_d^-)/2 and
    mu_d F_c = m_S (a_d^+ - a_d^-)/2, so the frame of travel needs nothing else. The stuck
    force is the larger of the two in stick-slip (their difference is m_S (a_R - a_d^-)
    > 0). The least is that of the phase after the pull-back: the catch-up of a
    continuous mode, the rest of a discrete one (m_R a_R below the catch-up's). The ideal
    pull-back needs an infinite force and is not included.

    Parameters
    ----------
    mode : Mode
    rod_mass : array_like
        m_R [kg].
    slider_mass : array_like
        m_S [kg].
    rod_acceleration : array_like
        a_R [m/s^2].
    ad_plus, ad_minus : array_like
        a_d^+ > 0 > a_d^- [m/s^2], in the frame of travel.

    Returns
    -------
    ActuatorForce
        peak and least F_A [N] over a steady-state period, but for the pull-back.

    Examples
    --------
    Table 1 at kappa = 1 (stick-slip) and kappa = 2 (slip-slip), level rod:

    >>> ad = (112.71611, -112.71611)
    >>> stuck = actuator_force(Mode.DISCRETE_STICK_SLIP, 2.6e-3, 1.4e-3, 123.98773, *ad)
    >>> round(float(stuck.peak), 4), round(float(stuck.least), 4)
    (0.496, -0.1578)
    >>> sliding = actuator_force(Mode.CONTINUOUS_SLIP_SLIP, 2.6e-3, 1.4e-3, 247.97546, *ad)
    >>> round(float(sliding.peak), 4), round(float(sliding.least), 4)
    (0.8025, 0.4869)
    """
    m_r = np.asarray(rod_mass, dtype=float)
    m_s = np.asarray(slider_mass, dtype=float)
    a_r = np.asarray(rod_acceleration, dtype=float)
    ad_p = np.asarray(ad_plus, dtype=float)
    ad_m = np.asarray(ad_minus, dtype=float)
    incline = -0.5 * (ad_p + ad_m)  # g sin(gamma), eqs. (8)-(9)
    sliding = 0.5 * m_s * (ad_p - ad_m)  # mu_d F_c
    rod = m_r * (a_r + incline)
    # stuck (stick-slip) or with the rod ahead (slip-slip): the larger force
    peak = rod + (sliding if mode.slip_slip else m_s * (a_r + incline))
    # after each pull-back the slider is ahead: the rod catches up (continuous) or rests
    least = (rod if mode.continuous else m_r * incline) - sliding
    return ActuatorForce(np.asarray(peak, dtype=float), np.asarray(least, dtype=float))
