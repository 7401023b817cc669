r"""Drive signals: the rod displacement x_R(t), with its velocity and acceleration in closed
form, for the simulator of :mod:`calc.simulation`.

Every signal is periodic with period T, starts at rest at x_R = 0 (t = 0 is the start of
the acceleration phase, or the minimum of a trigonometric signal) and stays within the
stroke, 0 <= x_R <= x_R,max (eq. (1) of [1]). There are two kinds:

:class:`PiecewiseSignal`
    Pieces of constant rod acceleration (parabolas), with jumps of position or velocity
    allowed where a piece starts. The four ideal signals of section 4 of [1]
    (:func:`ideal_signal`: the acceleration phase x_R = a_R t^2/2 over
    Delta t_1 = sqrt(2 x_R,max/a_R), eq. (13), the instantaneous pull-back, and in the
    discrete modes the dwell at rest, Delta t_2 of eqs. (17) and (40)); and the same with a
    finite pull-back (:func:`pullback_signal`).
:class:`TrigSignal`
    A trigonometric polynomial x_R = c_0 + Re sum_k C_k exp(i k omega t): the truncated
    Fourier series of an ideal signal (:func:`fourier_signal`) and the two-sine signal
    A_1 sin(omega t) + A_2 sin(2 omega t + phi) (:func:`two_sine_signal`), both shifted and
    scaled into the stroke.

The numbers are SI throughout (s, m, m/s, m/s^2); this module uses numpy only.

References
----------
.. [1] M. Hunstig, T. Hemsel, W. Sextro, "Stick-slip and slip-slip operation of
   piezoelectric inertia drives - Part I: Ideal excitation", Sensors and Actuators A.
"""

from __future__ import annotations

import cmath
import dataclasses
import functools
import math
from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from calc.modes import Mode, rounded_toward, short_number
from calc.ranking import ReadOnlyMapping

FloatArray = NDArray[np.float64]
ComplexArray = NDArray[np.complex128]
State = tuple[FloatArray, FloatArray, FloatArray]

# Grid points per period of the highest harmonic where a trigonometric signal is searched
# for the crossings of its derivatives; it is refined where a crossing may hide
# (:func:`find_crossings`), which this spacing keeps rare.
ROOT_POINTS_PER_HARMONIC = 64
# Uniform grid points per period of the highest harmonic in the simulator's search grid
# (which also holds every crossing, so that no phase can be missed): a cubic through the
# ends of such an interval starts the root refinement within about 1e-5 of the root.
SEARCH_POINTS_PER_HARMONIC = 16
# Up to this many intervals or brackets, a crossing search works on Python floats rather
# than numpy arrays (:func:`find_crossings`): the same arithmetic, but an operation of
# numpy costs about a microsecond however few the numbers, and a search has some 25 a
# step; a float's costs some 50 ns.
FEW_CROSSINGS = 16
# From this many harmonics on, a trigonometric signal's value at one time is summed by
# numpy (N complex exponentials, one product); below it Horner's scheme in Python costs
# less: about 0.12 us a harmonic, against 2.3 us + 0.02 us a harmonic (3x less at 100).
NUMPY_HARMONICS = 16
# A step in x_R or x_R' smaller than this fraction of the signal's range is rounding (the
# pieces of a short pull-back meet to 1e-12 only), not a jump.
JUMP_TOLERANCE = 1e-9


class DriveSignal(ABC):
    """A periodic rod displacement with its first two derivatives in closed form.

    Time inside a period is ``tau`` in [0, T]. The signal is made of pieces starting at
    :attr:`breakpoints`; values at a breakpoint are those of the piece that starts there
    (right limits), :meth:`left_state` gives the limits from before.
    """

    period: float
    """T [s]."""
    kind: str
    """'ideal', 'pullback', 'fourier' or 'two-sine'."""
    mode: Mode | None
    """The ideal mode the signal is derived from (None for the two-sine signal)."""
    parameters: Mapping[str, Any]
    """What defines the signal, for reports (SI); read-only."""
    parabolic: ClassVar[bool] = False
    """Whether x_R'' is constant in every piece."""

    @property
    @abstractmethod
    def breakpoints(self) -> FloatArray:
        """Start times of the pieces within a period, from 0 [s]."""

    @abstractmethod
    def evaluate(self, tau: ArrayLike) -> State:
        """x_R, x_R', x_R'' at times ``tau`` within a period (right limits) [m, m/s, m/s^2]."""

    @abstractmethod
    def left_state(self) -> State:
        """x_R, x_R', x_R'' just before each breakpoint (the first: at the period's end)."""

    @abstractmethod
    def state_in(self, tau: float, piece: int) -> tuple[float, float, float]:
        """x_R, x_R', x_R'' at ``tau`` in ``piece`` (scalar, fast): the simulator's call.

        At the end of a piece (the next breakpoint, or T) these are the left limits there.
        """

    @abstractmethod
    def motion_in(self, tau: float, piece: int) -> tuple[float, float]:
        """x_R', x_R'' at ``tau`` in ``piece`` (scalar, fastest): for root refinement."""

    @abstractmethod
    def acceleration_crossings(self, level: float) -> FloatArray:
        """Times inside the pieces where x_R'' crosses ``level`` (not the breakpoints)."""

    @property
    @abstractmethod
    def grid_points(self) -> int:
        """Uniform points per period of the simulator's search grid, which resolve the
        shortest feature (0: the breakpoints suffice)."""

    @property
    @abstractmethod
    def highest_frequency(self) -> float:
        """Frequency of the highest harmonic [Hz]; inf for a signal with kinks or jumps."""

    @abstractmethod
    def jerk(self, tau: ArrayLike) -> FloatArray:
        """x_R''' at times ``tau`` within a period (right limits) [m/s^3]."""

    def jumps(self) -> FloatArray:
        """Breakpoints where x_R jumps: the pull-backs, with infinite rod velocity."""
        x_after = self.evaluate(self.breakpoints)[0]
        x_before = self.left_state()[0]
        sampled = self.evaluate(np.linspace(0.0, self.period, 65))[0]
        size = float(np.max(np.abs(np.concatenate([x_after, x_before, sampled]))))
        jumped: FloatArray = self.breakpoints[np.abs(x_after - x_before) > JUMP_TOLERANCE * size]
        return jumped

    def peak_acceleration(self) -> float:
        """The largest |x_R''| [m/s^2] (of the pieces; a jump's is infinite)."""
        inside = self.evaluate(np.concatenate([self.breakpoints, self._peaks()]))[2]
        return float(np.max(np.abs(np.concatenate([inside, self.left_state()[2]]))))

    def _peaks(self) -> FloatArray:
        """Times inside the pieces where |x_R''| may peak (none for parabolas)."""
        return np.empty(0)

    def __eq__(self, other: object) -> bool:
        """Signals of one class and one definition (the fields given to it, arrays equal
        element by element) are equal: one unpickled, or made again from the same spec,
        equals the one it copies, where each was equal to itself alone."""
        if type(other) is not type(self):
            return NotImplemented
        return all(_same(getattr(self, name), getattr(other, name)) for name in _definition(self))

    def __hash__(self) -> int:
        """Of what equal signals share; a signal is immutable, its definition frozen."""
        return hash((type(self).__name__, self.kind, self.period))

    def _freeze(self, arrays: Mapping[str, type]) -> None:
        """Take the definition as read-only copies: the ``arrays`` named (of their dtype)
        and :attr:`parameters`, so that no edit of what was given, nor of what the signal
        holds, makes it say one thing (==, describe()) and simulate another (the pieces
        and coefficients precomputed from them)."""
        for name, dtype in arrays.items():
            array: NDArray[Any] = np.array(getattr(self, name), dtype=dtype)
            array.setflags(write=False)
            object.__setattr__(self, name, array)
        object.__setattr__(self, "parameters", ReadOnlyMapping(self.parameters))

    def __setstate__(self, state: dict[str, Any]) -> None:
        """A signal unpickled (from a process pool, by copy.deepcopy) is read-only as the
        one pickled: pickle makes its arrays anew, writable, and calls no __post_init__."""
        self.__dict__.update(state)
        for name in _definition(self):
            value = getattr(self, name)
            if isinstance(value, np.ndarray):
                value.setflags(write=False)

    def describe(self) -> dict[str, Any]:
        """The signal for reports and JSON: kind, period, frequencies, parameters (SI)."""
        highest = self.highest_frequency
        return {
            "type": self.kind,
            "period": self.period,
            "frequency": 1.0 / self.period,
            "highest_frequency": highest if math.isfinite(highest) else None,
            "peak_acceleration": self.peak_acceleration(),
            **self.parameters,
        }


def _definition(signal: DriveSignal) -> list[str]:
    """The names of the fields that define a signal: those given to it."""
    return [f.name for f in dataclasses.fields(signal) if f.init]  # type: ignore[arg-type]


def _same(a: object, b: object) -> bool:
    """Whether two values of a signal's definition are equal: arrays element by element,
    NaN equal to NaN (``==`` of arrays gives an array, which no ``if`` can read)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return bool(np.array_equal(a, b, equal_nan=True))  # type: ignore[arg-type]
    return bool(a == b)


@dataclass(frozen=True, eq=False)
class PiecewiseSignal(DriveSignal):
    """Pieces of constant acceleration: x_R = x_i + v_i s + a_i s^2/2, s = tau - t_i."""

    period: float
    starts: FloatArray
    """t_i: start of each piece, increasing from 0 and below T [s]."""
    position: FloatArray
    """x_i [m]."""
    velocity: FloatArray
    """v_i [m/s]."""
    acceleration: FloatArray
    """a_i [m/s^2]."""
    kind: str = "ideal"
    mode: Mode | None = None
    parameters: Mapping[str, Any] = field(default_factory=dict)
    parabolic: ClassVar[bool] = True
    _pieces: list[tuple[float, float, float, float]] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self._freeze(dict.fromkeys(("starts", "position", "velocity", "acceleration"), float))
        pieces = list(
            zip(
                *(
                    a.tolist()
                    for a in (self.starts, self.position, self.velocity, self.acceleration)
                ),
                strict=True,
            )
        )
        object.__setattr__(self, "_pieces", pieces)

    @property
    def breakpoints(self) -> FloatArray:
        return self.starts

    def _piece(self, tau: FloatArray) -> NDArray[np.intp]:
        return np.clip(np.searchsorted(self.starts, tau, side="right") - 1, 0, len(self.starts) - 1)

    def evaluate(self, tau: ArrayLike) -> State:
        t = np.asarray(tau, dtype=float)
        i = self._piece(t)
        s = t - self.starts[i]
        a = self.acceleration[i]
        v = self.velocity[i] + a * s
        x = self.position[i] + self.velocity[i] * s + 0.5 * a * s * s
        return x, v, a + 0.0 * s

    def left_state(self) -> State:
        ends = np.append(self.starts[1:], self.period)
        s = ends - self.starts
        a = self.acceleration
        x = self.position + self.velocity * s + 0.5 * a * s * s
        v = self.velocity + a * s
        # the piece before breakpoint i is piece i - 1; before 0, the last one
        return np.roll(x, 1), np.roll(v, 1), np.roll(a, 1)

    def state_in(self, tau: float, piece: int) -> tuple[float, float, float]:
        t0, x0, v0, a = self._pieces[piece]
        s = tau - t0
        return x0 + v0 * s + 0.5 * a * s * s, v0 + a * s, a

    def motion_in(self, tau: float, piece: int) -> tuple[float, float]:
        t0, _, v0, a = self._pieces[piece]
        return v0 + a * (tau - t0), a

    def jerk(self, tau: ArrayLike) -> FloatArray:
        return np.zeros(np.shape(tau))

    def acceleration_crossings(self, level: float) -> FloatArray:
        return np.empty(0)

    @property
    def grid_points(self) -> int:
        return 0

    @property
    def highest_frequency(self) -> float:
        return math.inf

    def fourier_coefficients(self, harmonics: int) -> tuple[float, ComplexArray]:
        r"""The mean c_0 and the coefficients c_k, k = 1..N, of the complex Fourier series.

        .. math:: c_k = \frac1T \int_0^T x_R(t)\, e^{-i k \omega t} dt, \qquad
                  \int_0^L p(s) e^{b s} ds = \Big[e^{b s} (p/b - p'/b^2 + p''/b^3)\Big]_0^L

        exactly for each parabolic piece p(s), with b = -i k omega (integration by parts).
        """
        k = np.arange(1, harmonics + 1)
        b = -1j * k * (2.0 * math.pi / self.period)
        lengths = np.append(self.starts[1:], self.period) - self.starts
        total: ComplexArray = np.zeros(harmonics, dtype=complex)
        mean = 0.0
        for t0, length, x0, v0, a in zip(
            self.starts, lengths, self.position, self.velocity, self.acceleration, strict=True
        ):
            x1, v1 = x0 + v0 * length + 0.5 * a * length**2, v0 + a * length
            at_end = np.exp(b * length) * (x1 / b - v1 / b**2 + a / b**3)
            at_start = x0 / b - v0 / b**2 + a / b**3
            total += np.exp(b * t0) * (at_end - at_start)
            mean += x0 * length + v0 * length**2 / 2.0 + a * length**3 / 6.0
        return mean / self.period, total / self.period


@dataclass(frozen=True, eq=False)
class TrigSignal(DriveSignal):
    """x_R = c_0 + Re sum_{k=1}^N C_k exp(i k omega tau), omega = 2 pi / T."""

    period: float
    offset: float
    """c_0 [m]."""
    coefficients: ComplexArray
    """C_k, k = 1..N [m]."""
    kind: str = "fourier"
    mode: Mode | None = None
    parameters: Mapping[str, Any] = field(default_factory=dict)
    _derived: list[ComplexArray] = field(init=False, repr=False)
    _horner: list[tuple[complex, complex, complex]] = field(init=False, repr=False)
    _phases: ComplexArray | None = field(init=False, repr=False)
    _columns: ComplexArray = field(init=False, repr=False)
    _motion_columns: ComplexArray = field(init=False, repr=False)
    _root_grid: FloatArray = field(init=False, repr=False)
    _on_grid: dict[int, FloatArray] = field(init=False, repr=False)
    _curvature: dict[int, float] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        self._freeze({"coefficients": complex})
        omega = 2.0 * math.pi / self.period
        k = _harmonic_numbers(len(self.coefficients))
        # C_k (i k omega)^n: the coefficients of the n-th derivative; as Python complexes,
        # highest harmonic first, for Horner's scheme in the simulator's inner loop
        derived = [self.coefficients * f for f in _derivative_factors(self.period, self.harmonics)]
        object.__setattr__(self, "_derived", derived)
        horner = list(zip(*(d.tolist()[::-1] for d in derived[:3]), strict=True))
        object.__setattr__(self, "_horner", horner)
        # for numpy: i k omega, and x, v, a as the columns of one matrix
        many = len(self.coefficients) >= NUMPY_HARMONICS
        object.__setattr__(self, "_phases", 1j * omega * k if many else None)
        object.__setattr__(self, "_columns", np.stack(derived[:3], axis=1))
        object.__setattr__(self, "_motion_columns", np.stack(derived[1:3], axis=1))
        object.__setattr__(self, "_root_grid", root_grid(self.period, len(self.coefficients)))
        object.__setattr__(self, "_on_grid", {})  # derivatives there, as they are asked for
        object.__setattr__(self, "_curvature", {})  # of the root searches, by order

    @property
    def harmonics(self) -> int:
        """N."""
        return len(self.coefficients)

    @property
    def breakpoints(self) -> FloatArray:
        return np.zeros(1)

    def derivative(self, tau: ArrayLike, order: int) -> FloatArray:
        """The ``order``-th derivative (0..4) at ``tau``.

        At times on the root grid whose derivative a root search has computed already
        (the simulator's search grid is on it: its point i is the root grid's 4i, to the
        bit), that is taken: it is the same sum of the same exponentials, and every time
        is summed on its own, so the values are those computed afresh, to the bit.
        """
        t = np.asarray(tau, dtype=float)
        known = self._on_grid.get(order)
        if known is None or t.ndim != 1:
            return self._from_phases(_phases(self.period, self.harmonics, t), order)
        grid = self._root_grid
        nearest = np.rint(t * ((len(grid) - 1) / self.period))
        on = (nearest >= 0) & (nearest < len(grid))  # not nan, nor past the grid
        index = np.where(on, nearest, 0).astype(np.intp)
        on &= grid[index] == t
        value: FloatArray = known[index]
        off = ~on
        if np.any(off):
            value[off] = self._from_phases(_phases(self.period, self.harmonics, t[off]), order)
        return value

    def _from_phases(self, phases: ComplexArray, order: int) -> FloatArray:
        """The ``order``-th derivative from exp(i k omega tau) (:func:`_phases`)."""
        value: FloatArray = (phases @ self._derived[order]).real
        return value + self.offset if order == 0 else value

    def evaluate(self, tau: ArrayLike) -> State:
        phases = _phases(self.period, self.harmonics, tau)  # once for all three
        at = self._from_phases
        return at(phases, 0), at(phases, 1), at(phases, 2)

    def jerk(self, tau: ArrayLike) -> FloatArray:
        return self.derivative(tau, 3)

    def left_state(self) -> State:
        return self.evaluate(np.full(1, self.period))

    def state_in(self, tau: float, piece: int) -> tuple[float, float, float]:
        if self._phases is not None:
            x, v, a = (np.exp(self._phases * tau) @ self._columns).tolist()
            return self.offset + x.real, v.real, a.real
        z = cmath.exp(2j * math.pi / self.period * tau)
        x = v = a = 0j
        for c0, c1, c2 in self._horner:  # sum_k c_k z^k = z (c_1 + z (c_2 + ...))
            x = (x + c0) * z
            v = (v + c1) * z
            a = (a + c2) * z
        return self.offset + x.real, v.real, a.real

    def motion_in(self, tau: float, piece: int) -> tuple[float, float]:
        if self._phases is not None:
            v, a = (np.exp(self._phases * tau) @ self._motion_columns).tolist()
            return v.real, a.real
        z = cmath.exp(2j * math.pi / self.period * tau)
        v = a = 0j
        for _, c1, c2 in self._horner:
            v = (v + c1) * z
            a = (a + c2) * z
        return v.real, a.real

    def acceleration_crossings(self, level: float) -> FloatArray:
        return self._roots(2, level)

    def _peaks(self) -> FloatArray:
        return self._roots(3, 0.0)

    def _roots(self, order: int, level: float) -> FloatArray:
        """Times in (0, T) where the ``order``-th derivative crosses ``level``."""
        for n in (order, order + 1):  # on the root grid, shared by every level
            if n not in self._on_grid:
                grid = _root_grid_phases(self.period, self.harmonics)
                self._on_grid[n] = self._from_phases(grid, n)
        curvature = self._curvature.get(order)
        if curvature is None:  # the same for every level
            k = _harmonic_numbers(self.harmonics) * (2.0 * math.pi / self.period)
            curvature = float(np.sum(np.abs(self.coefficients) * k ** (order + 2)))
            self._curvature[order] = curvature
        # the search asks for the derivative and its slope at the same times: the
        # exponentials (most of the cost) are computed once for both
        last: list[Any] = [None, None]

        def phases(t: FloatArray) -> ComplexArray:
            key = (t.shape, t.tobytes())
            if last[0] != key:
                last[:] = key, _phases(self.period, self.harmonics, t)
            result: ComplexArray = last[1]
            return result

        return find_crossings(
            lambda t: self._from_phases(phases(t), order) - level,
            lambda t: self._from_phases(phases(t), order + 1),
            self._root_grid,
            curvature * (1.0 + 1e-12),
            (self._on_grid[order] - level, self._on_grid[order + 1]),
        )

    @property
    def grid_points(self) -> int:
        return SEARCH_POINTS_PER_HARMONIC * self.harmonics

    @property
    def highest_frequency(self) -> float:
        return self.harmonics / self.period


def _phases(period: float, harmonics: int, tau: ArrayLike) -> ComplexArray:
    """exp(i k omega tau), k = 1..N, omega = 2 pi / T: one row for each time in ``tau``."""
    t = np.asarray(tau, dtype=float)
    k = _harmonic_numbers(harmonics)
    # exp(i theta) as cos theta + i sin theta, each written in place: np.exp of the
    # imaginary array is exp(0) (cos theta + i sin theta), the same numbers (to the bit
    # here), in 75-88 % of the time, without the complex array of i theta
    theta = (2.0 * math.pi / period) * np.multiply.outer(t, k)
    result: ComplexArray = np.empty(theta.shape, dtype=complex)
    np.cos(theta, out=result.real)
    np.sin(theta, out=result.imag)
    return result


@functools.lru_cache(maxsize=16)
def _harmonic_numbers(harmonics: int) -> FloatArray:
    """k = 1..N as floats (what numpy makes of the integers in a product with floats, to
    the bit), made once for each N: read-only."""
    result = np.arange(1, harmonics + 1, dtype=float)
    result.flags.writeable = False
    return result


@functools.lru_cache(maxsize=16)
def _derivative_factors(period: float, harmonics: int) -> tuple[ComplexArray, ...]:
    """(i k omega)^n for n = 0..4, k = 1..N, omega = 2 pi / T: C_k times these are the
    coefficients of the n-th derivative. The same for the many signals of one period and
    N (the two-sine search's, a Fourier series and its draft): made once. Read-only."""
    factor = 1j * _harmonic_numbers(harmonics) * (2.0 * math.pi / period)
    powers = tuple(np.asarray(factor**n, dtype=complex) for n in range(5))
    for power in powers:
        power.flags.writeable = False
    return powers


@functools.lru_cache(maxsize=16)
def root_grid(period: float, harmonics: int) -> FloatArray:
    """The times at which a trigonometric signal's root searches start: 0 to T in
    :data:`ROOT_POINTS_PER_HARMONIC` intervals a harmonic. One definition for the grid
    and for its exponentials (:func:`_root_grid_phases`), which must be the same times.
    Made once for each T and N (the signals of the two-sine search share one): read-only."""
    result = np.linspace(0.0, period, ROOT_POINTS_PER_HARMONIC * harmonics + 1)
    result.flags.writeable = False
    return result


@functools.lru_cache(maxsize=2)
def _root_grid_phases(period: float, harmonics: int) -> ComplexArray:
    """:func:`_phases` on the root grid of a trigonometric signal of N harmonics and period
    T (:data:`ROOT_POINTS_PER_HARMONIC` intervals a harmonic), which depends on T and N
    alone: a Fourier series and the draft it is fitted from (:func:`_fit_to_stroke`) share
    it, and with it the most costly part of their root searches. Read-only."""
    result = _phases(period, harmonics, root_grid(period, harmonics))
    result.flags.writeable = False
    return result


def _settled(
    lo: Any, hi: Any, f_lo: Any, f_hi: Any, d_lo: Any, d_hi: Any, curvature: float, shortest: float
) -> tuple[Any, Any]:
    """Whether intervals hold no crossing, and whether at most one (:func:`find_crossings`);
    of floats or of arrays alike, the same numbers to the bit. ``d_lo`` and ``d_hi`` are
    |f'| at the ends."""
    h = hi - lo
    bend = curvature * h
    reach = bend * h / 2.0
    empty = (abs(f_lo) > d_lo * h + reach) | (abs(f_hi) > d_hi * h + reach)
    single = (d_lo > bend) | (d_hi > bend) | (h < shortest)
    return empty, single


def find_crossings(
    f: Callable[[FloatArray], FloatArray],
    df: Callable[[FloatArray], FloatArray],
    grid: FloatArray,
    curvature: float,
    on_grid: tuple[FloatArray, FloatArray] | None = None,
) -> FloatArray:
    """Every sign change of ``f`` on ``grid[0] .. grid[-1]``, none missed, refined to rounding.

    ``curvature`` bounds |f''| everywhere. On an interval of width h starting where f and
    f' are f_0 and d_0, |f - f_0 - d_0 s| <= curvature s^2/2; so the interval holds no
    zero if |f_0| > |d_0| h + curvature h^2/2 (checked from both ends), and at most one if
    |d_0| > curvature h (f is monotone there). Intervals neither test settles are halved,
    so the grid is refined where f comes close to zero, down to 1e-13 of the span: a
    crossing that close to a touch is found if f changes sign across it. The single
    zeros are then refined by Newton steps kept inside their bracket by bisection.
    ``on_grid`` are f and f' on the grid, if known. f and f' are asked at the times of a
    step at once (f' at those of f), never at no time.

    Up to :data:`FEW_CROSSINGS` intervals or brackets are worked on as Python floats, more
    as numpy arrays: the same operations on the same numbers, the results the same to the
    bit, but numpy's overhead of about a microsecond an operation is most of the cost of
    a few.
    """
    values, slopes = (f(grid), df(grid)) if on_grid is None else on_grid
    span = float(grid[-1] - grid[0])
    shortest = 1e-13 * span
    magnitude = np.abs(slopes)  # f' enters as |f'| alone
    # the intervals not yet settled: lo, hi, f_lo, f_hi, |f'_lo|, |f'_hi|
    rows: list[Any] = [grid[:-1], grid[1:], values[:-1], values[1:], magnitude[:-1], magnitude[1:]]
    # lo, hi, f_lo, f_hi of the intervals holding one crossing
    brackets: list[Any] = [[grid[:0]] * 4]
    exact: list[Any] = [grid[:-1][values[:-1] == 0.0]]
    for _ in range(64):
        if len(rows[0]) > FEW_CROSSINGS:
            lo, hi, f_lo, f_hi, d_lo, d_hi = (np.asarray(v) for v in rows)
            empty, single = _settled(lo, hi, f_lo, f_hi, d_lo, d_hi, curvature, shortest)
            take = single & ~empty & (f_lo * f_hi < 0.0)
            brackets.append([v[take] for v in (lo, hi, f_lo, f_hi)])
            open_ = ~(empty | single)
            if not open_.any():
                break
            lo, hi, f_lo, f_hi, d_lo, d_hi = (v[open_] for v in (lo, hi, f_lo, f_hi, d_lo, d_hi))
            middle = 0.5 * (lo + hi)
            f_mid, d_mid = f(middle), np.abs(df(middle))
            exact.append(middle[f_mid == 0.0])
            # the left halves, then the right ones
            rows = [
                np.concatenate(pair)
                for pair in (
                    (lo, middle),
                    (middle, hi),
                    (f_lo, f_mid),
                    (f_mid, f_hi),
                    (d_lo, d_mid),
                    (d_mid, d_hi),
                )
            ]
        else:  # the same, on floats
            still, taken = [], []
            for a, b, f_a, f_b, d_a, d_b in zip(*map(_floats, rows), strict=True):
                empty, single = _settled(a, b, f_a, f_b, d_a, d_b, curvature, shortest)
                if single and not empty and f_a * f_b < 0.0:
                    taken.append((a, b, f_a, f_b))
                elif not (empty or single):
                    still.append((a, b, f_a, f_b, d_a, d_b))
            if taken:
                brackets.append([list(v) for v in zip(*taken, strict=True)])
            if not still:
                break
            a, b, f_a, f_b, d_a, d_b = (list(v) for v in zip(*still, strict=True))
            times = [0.5 * (start + end) for start, end in zip(a, b, strict=True)]
            middle = np.array(times)
            f_m, d_m = f(middle).tolist(), np.abs(df(middle)).tolist()
            exact.append([t for t, value in zip(times, f_m, strict=True) if value == 0.0])
            rows = [a + times, times + b, f_a + f_m, f_m + f_b, d_a + d_m, d_m + d_b]
    # f at both ends is known: on the grid, or where an interval was halved
    resolution = 4e-16 * span
    refined: list[Any] = []
    steps = 0
    if sum(len(parts[0]) for parts in brackets) > FEW_CROSSINGS:
        lo, hi, f_lo, f_hi = (np.concatenate(parts) for parts in zip(*brackets, strict=True))
        t = lo - f_lo * (hi - lo) / (f_hi - f_lo)
        side = np.sign(f_lo)
        while len(t) > FEW_CROSSINGS and steps < 100:
            steps += 1
            value = f(t)
            same = np.sign(value) == side
            lo, hi = np.where(same, t, lo), np.where(same, hi, t)
            with np.errstate(divide="ignore", invalid="ignore"):
                newton = t - value / df(t)
            # converged before the bracket is asked: near the root, rounding puts the step
            # on either side
            settled = np.abs(newton - t) <= resolution
            step = np.where((newton > lo) & (newton < hi) | settled, newton, 0.5 * (lo + hi))
            zero = value == 0.0
            finished = zero | settled
            t = np.where(zero, t, step)
            refined.append(t[finished])
            going = ~finished
            t, lo, hi, side = t[going], lo[going], hi[going], side[going]
        now = list(zip(t.tolist(), lo.tolist(), hi.tolist(), (side > 0.0).tolist(), strict=True))
    else:  # the same start, on floats: (t, lo, hi, whether f rises from lo)
        now = [
            (a - f_a * (b - a) / (f_b - f_a), a, b, f_a > 0.0)
            for parts in brackets
            for a, b, f_a, f_b in zip(*map(_floats, parts), strict=True)
        ]
    while now and steps < 100:  # the same steps, on floats
        steps += 1
        times_now = np.array([n[0] for n in now])
        unfinished = []
        for (t_0, low, high, rising), value, slope in zip(
            now, f(times_now).tolist(), df(times_now).tolist(), strict=True
        ):
            if value > 0.0 if rising else value < 0.0:
                low = t_0
            else:
                high = t_0
            newton = _newton(t_0, value, slope)
            settled = abs(newton - t_0) <= resolution
            step = newton if (low < newton < high) or settled else 0.5 * (low + high)
            if value == 0.0:
                refined.append([t_0])
            elif settled:
                refined.append([step])
            else:
                unfinished.append((step, low, high, rising))
        now = unfinished
    refined.append([n[0] for n in now])  # those unfinished after 100 steps, where they are
    # each once, in order, as np.unique gives them (whose call costs some 18 us)
    first, last = float(grid[0]), float(grid[-1])
    inside = sorted(t for part in (*refined, *exact) for t in _floats(part) if first < t < last)
    distinct = [t for i, t in enumerate(inside) if not i or t != inside[i - 1]]
    return np.array(distinct, dtype=float)


def _floats(values: Any) -> list[float]:
    """An array's numbers as Python floats; a list of them as it is."""
    floats: list[float] = values.tolist() if isinstance(values, np.ndarray) else values
    return floats


def _newton(t: float, value: float, slope: float) -> float:
    """The Newton step t - value/slope, of floats as numpy takes it: inf or nan where the
    slope is 0, where Python raises."""
    if slope != 0.0:
        return t - value / slope
    with np.errstate(divide="ignore", invalid="ignore"):
        return float(t - np.float64(value) / slope)


def ideal_signal(
    mode: Mode, stroke: float, rod_acceleration: float, ad_plus: float, ad_minus: float
) -> PiecewiseSignal:
    """The ideal drive signal of ``mode`` (section 4 of [1]).

    The acceleration phase x_R = a_R t^2/2 up to x_R,max, then the instantaneous
    pull-back to 0; in the discrete modes the rod then rests for Delta t_2 = -v_1/a_d^-,
    the time the slider needs to stop (eqs. (17), (40)), so that T is that of eq. (19) or
    (42).

    Parameters
    ----------
    mode : Mode
    stroke : float
        x_R,max [m].
    rod_acceleration : float
        a_R = kappa a_0^+ [m/s^2].
    ad_plus, ad_minus : float
        a_d^+ > 0 > a_d^- [m/s^2]; they set the dwell of the discrete modes.

    Returns
    -------
    PiecewiseSignal

    Examples
    --------
    >>> s = ideal_signal(Mode.DISCRETE_STICK_SLIP, 25e-6, 123.98773, 112.71611, -112.71611)
    >>> round(s.period * 1e6, 2), [round(float(t) * 1e6, 2) for t in s.breakpoints]
    (1333.57, [0.0, 635.03])
    """
    dt1 = math.sqrt(2.0 * stroke / rod_acceleration)  # eq. (13)
    parameters = {"rod_acceleration": rod_acceleration}
    if mode.continuous:
        return PiecewiseSignal(
            dt1,
            np.zeros(1),
            np.zeros(1),
            np.zeros(1),
            np.full(1, float(rod_acceleration)),
            kind="ideal",
            mode=mode,
            parameters=parameters,
        )
    slider_peak = (ad_plus if mode.slip_slip else rod_acceleration) * dt1  # eqs. (14), (36)
    dwell = -slider_peak / ad_minus  # eqs. (17), (40)
    return PiecewiseSignal(
        dt1 + dwell,
        np.array([0.0, dt1]),
        np.zeros(2),
        np.zeros(2),
        np.array([float(rod_acceleration), 0.0]),
        kind="ideal",
        mode=mode,
        parameters=parameters,
    )


def pullback_acceleration(stroke: float, rod_acceleration: float, pullback_time: float) -> float:
    r"""The rod acceleration A of a pull-back that takes ``pullback_time``.

    The pull-back brakes the rod with -A from the end of the acceleration phase (x_a, v_a)
    to rest at x_R,max, and brings it back to rest at 0 with -A then +A for
    u = sqrt(x_R,max/A) each. Reaching x_R,max at rest needs x_a = x_R,max A/(A + a_R), so

    .. math:: \tau_b = \sqrt{x_{R,max}/A}\,\big(2 + \sqrt{2 a_R/(A + a_R)}\big),

    which falls monotonically from infinity to 0 as A grows: solved for A by bisection on
    u, to rounding.

    Examples
    --------
    >>> a = pullback_acceleration(25e-6, 123.98773, 20e-6)
    >>> round(a)
    257812
    """
    if pullback_time <= 0.0:
        raise ValueError("the pull-back time must be positive")

    low, high = 0.0, 0.5 * pullback_time  # its duration is more than pullback_time
    for _ in range(200):
        middle = 0.5 * (low + high)
        if middle in (low, high):
            break
        shorter = _pullback_duration(stroke, rod_acceleration, middle) < pullback_time
        low, high = (middle, high) if shorter else (low, middle)
    u = 0.5 * (low + high)
    return stroke / (u * u)


def _pullback_duration(stroke: float, rod_acceleration: float, u: float) -> float:
    """tau_b of :func:`pullback_acceleration` for u = sqrt(x_R,max/A)."""
    return u * (2.0 + u * math.sqrt(2.0 * rod_acceleration / (stroke + rod_acceleration * u * u)))


MAX_PULLBACK_RATIO = 1e9
"""The most a pull-back's acceleration A may exceed a_R: the breakpoints of the pull-back
are rounded to the time of the acceleration phase, t_a, so the rod's velocity is off by
about A·eps·t_a, eps·A/a_R of the velocities of the acceleration phase. At 1e9 that is
2e-7; at 5e13 (a pull-back of 4 ps at kappa 1000 for the paper's motor) the slider of a
discrete mode did not come to rest."""


def shortest_pullback(stroke: float, rod_acceleration: float) -> float:
    """The shortest pull-back simulated: the one whose acceleration A is
    :data:`MAX_PULLBACK_RATIO` times a_R (the duration of :func:`pullback_acceleration`
    in closed form)."""
    return _pullback_duration(
        stroke, rod_acceleration, math.sqrt(stroke / (MAX_PULLBACK_RATIO * rod_acceleration))
    )


def pullback_signal(
    mode: Mode, stroke: float, rod_acceleration: float, pullback_time: float, dwell: float = 0.0
) -> PiecewiseSignal:
    """An ideal signal whose pull-back takes ``pullback_time`` with a bounded acceleration.

    The acceleration phase (a_R from rest) ends at x_a = x_R,max A/(A + a_R) < x_R,max so
    that the rod, braked with -A, turns at x_R,max; it returns with -A and comes to rest at
    0 with +A (:func:`pullback_acceleration`). Position and velocity are continuous; the
    ideal signal is the limit of a vanishing pull-back time. The discrete modes rest for
    ``dwell`` afterwards (:func:`calc.simulation.discrete_dwell` finds the time the
    slider needs to stop).

    Parameters
    ----------
    mode : Mode
    stroke : float
        x_R,max [m].
    rod_acceleration : float
        a_R of the acceleration phase [m/s^2].
    pullback_time : float
        Duration of the pull-back [s], > 0.
    dwell : float
        Rest at x_R = 0 after the pull-back [s]; ignored in the continuous modes.

    Returns
    -------
    PiecewiseSignal

    Examples
    --------
    >>> s = pullback_signal(Mode.CONTINUOUS_STICK_SLIP, 25e-6, 123.98773, 20e-6)
    >>> round(s.period * 1e6, 3), round(float(s.evaluate(s.period)[0]), 15)
    (654.879, 0.0)
    """
    big = pullback_acceleration(stroke, rod_acceleration, pullback_time)
    x_a = stroke * big / (big + rod_acceleration)
    v_a = math.sqrt(2.0 * rod_acceleration * x_a)
    t_a = v_a / rod_acceleration
    u = math.sqrt(stroke / big)
    braking = v_a / big + u  # to the turn at x_R,max, then back for u
    starts = [0.0, t_a, t_a + braking]
    position = [0.0, x_a, 0.5 * stroke]
    velocity = [0.0, v_a, -big * u]
    acceleration = [rod_acceleration, -big, big]
    end = t_a + braking + u
    if not mode.continuous and dwell > 0.0:
        starts.append(end)
        position.append(0.0)
        velocity.append(0.0)
        acceleration.append(0.0)
        end += dwell
    return PiecewiseSignal(
        end,
        np.array(starts),
        np.array(position),
        np.array(velocity),
        np.array(acceleration),
        kind="pullback",
        mode=mode,
        parameters={
            "rod_acceleration": rod_acceleration,
            "pullback_time": pullback_time,
            "pullback_acceleration": big,
            "dwell": dwell if not mode.continuous else 0.0,
        },
    )


def _fit_to_stroke(
    period: float, offset: float, coefficients: ComplexArray, stroke: float, scale: bool
) -> tuple[float, ComplexArray, float]:
    """Shift a trigonometric polynomial to start at its minimum, and lift it to 0 there.

    With ``scale`` it is stretched to span exactly the stroke. Returns the new offset and
    coefficients, and the span before stretching.
    """
    draft = TrigSignal(period, offset, coefficients)
    # the extremes are where the velocity crosses 0, and, where it only touches 0 there,
    # where the jerk does: a minimum as flat as (t - t0)^4 (A_2/A_1 = 1/4, phi = 3 pi/2)
    # is a root of the velocity that rounding may hide, but a crossing of the jerk
    extremes = np.concatenate([[0.0], draft._roots(1, 0.0), draft._peaks()])
    values = draft.derivative(extremes, 0)
    t_min = float(extremes[np.argmin(values)])
    low, high = float(np.min(values)), float(np.max(values))
    span = high - low
    factor = stroke / span if scale else 1.0
    k = np.arange(1, len(coefficients) + 1)
    shifted = coefficients * np.exp(1j * k * (2.0 * math.pi / period) * t_min) * factor
    return (offset - low) * factor, shifted, span


def fourier_signal(ideal: PiecewiseSignal, harmonics: int, stroke: float) -> TrigSignal:
    """The Fourier series of an ideal signal truncated after ``harmonics`` harmonics.

    The truncated series overshoots near the pull-back (Gibbs), so it is scaled and
    lifted to span 0..x_R,max, and shifted in time to start at its minimum (at rest, as
    the ideal signal does). Its period is the ideal signal's; the highest harmonic is at
    N/T.

    Parameters
    ----------
    ideal : PiecewiseSignal
        From :func:`ideal_signal` (any piecewise signal works).
    harmonics : int
        N >= 1.
    stroke : float
        x_R,max [m].

    Returns
    -------
    TrigSignal

    Examples
    --------
    >>> ideal = ideal_signal(Mode.CONTINUOUS_SLIP_SLIP, 25e-6, 247.9755, 112.71611, -112.71611)
    >>> s = fourier_signal(ideal, 5, 25e-6)
    >>> x, v, a = s.evaluate(0.0)
    >>> round(s.highest_frequency), abs(float(x)) < 1e-18, abs(float(v)) < 1e-12
    (11135, True, True)
    """
    if harmonics < 1:
        raise ValueError("the Fourier series needs at least 1 harmonic")
    c0, c = ideal.fourier_coefficients(harmonics)
    offset, coefficients, _ = _fit_to_stroke(ideal.period, c0, 2.0 * c, stroke, scale=True)
    return TrigSignal(
        ideal.period,
        offset,
        coefficients,
        kind="fourier",
        mode=ideal.mode,
        parameters={**ideal.parameters, "harmonics": harmonics},
    )


# The two-sine signal without ratio and phase: the first two terms of a sawtooth's
# Fourier series (a slow rise and a quick fall, as the ideal signals).
DEFAULT_RATIO = 0.5
DEFAULT_PHASE = math.pi


def two_sine_shape(ratio: float | None, phase: float | None) -> tuple[float, float]:
    """(A_2/A_1, phi): those given, else :data:`DEFAULT_RATIO` and :data:`DEFAULT_PHASE`."""
    return (DEFAULT_RATIO if ratio is None else ratio, DEFAULT_PHASE if phase is None else phase)


def two_sine_misfit(
    stroke: float, amplitude: float, ratio: float | None, phase: float | None
) -> str | None:
    """Why a two-sine signal with A_1 = ``amplitude`` leaves the stroke, or None where it
    fits; its span does not depend on its frequency, so neither does the answer.
    ``ratio`` and ``phase`` default as in :func:`two_sine_shape`."""
    try:
        two_sine_signal(stroke, 1.0, *two_sine_shape(ratio, phase), amplitude)
    except ValueError as exc:
        return leaves_the_stroke(exc)
    return None


def two_sine_fit(stroke: float, ratio: float | None, phase: float | None) -> float:
    """The largest A_1 [m] with which a two-sine signal stays within the stroke (it then
    spans it); ``ratio`` and ``phase`` default as in :func:`two_sine_shape`."""
    return float(
        two_sine_signal(stroke, 1.0, *two_sine_shape(ratio, phase)).parameters["amplitude"]
    )


def leaves_the_stroke(error: ValueError) -> str:
    """What :func:`two_sine_signal` raised, as the problem of the signal."""
    return f"the two-sine signal leaves the stroke: it {error}"


def largest_amplitude_text(amplitude: float) -> str:
    """The largest A_1 [m] that fits the stroke as a message gives it, in µm: rounded
    down, so that the number given fits itself (to the nearest, 12.27869 µm was 12.2787
    µm, which left the stroke again)."""
    return short_number(rounded_toward(amplitude * 1e6, 6, "down"))


def two_sine_signal(
    stroke: float,
    frequency: float,
    ratio: float,
    phase: float,
    amplitude: float | None = None,
    mode: Mode | None = None,
) -> TrigSignal:
    """x_R = A_1 sin(omega t) + A_2 sin(2 omega t + phi) + offset, within the stroke.

    The offset lifts the minimum to 0, and t = 0 is moved to the minimum (at rest).
    Without ``amplitude`` A_1 is chosen so that the signal spans the whole stroke.

    Parameters
    ----------
    stroke : float
        x_R,max [m].
    frequency : float
        omega / 2 pi [Hz]; the second harmonic is at twice this.
    ratio : float
        A_2 / A_1 >= 0.
    phase : float
        phi [rad].
    amplitude : float, optional
        A_1 [m]; the signal must then fit the stroke.
    mode : Mode, optional
        Recorded on the signal only.

    Returns
    -------
    TrigSignal

    Raises
    ------
    ValueError
        If the signal with ``amplitude`` spans more than the stroke.

    Examples
    --------
    The first two terms of a sawtooth's series, slow rise and quick fall:

    >>> s = two_sine_signal(25e-6, 2000.0, 0.5, math.pi)
    >>> round(float(s.parameters["amplitude"]) * 1e6, 4), round(s.highest_frequency)
    (9.6225, 4000)
    """
    a1 = 1.0 if amplitude is None else float(amplitude)
    coefficients = np.array([-1j * a1, -1j * ratio * a1 * cmath.exp(1j * phase)])
    offset, shifted, span = _fit_to_stroke(
        1.0 / frequency, 0.0, coefficients, stroke, scale=amplitude is None
    )
    if amplitude is not None and span > stroke * (1.0 + 1e-12):
        wider = short_number(span * 1e6)
        if float(wider) <= stroke * 1e6:  # rounded onto the stroke: up, to say it is more
            wider = short_number(rounded_toward(span * 1e6, 6, "up"))
        raise ValueError(
            f"spans {wider} µm peak to peak with A_1 = {short_number(a1 * 1e6)} µm, more than "
            f"the stroke of {short_number(stroke * 1e6)} µm; the largest A_1 that fits is "
            f"{largest_amplitude_text(a1 * stroke / span)} µm"
        )
    scaled = a1 * (stroke / span if amplitude is None else 1.0)
    return TrigSignal(
        1.0 / frequency,
        offset,
        shifted,
        kind="two-sine",
        mode=mode,
        parameters={
            "ratio": ratio,
            "phase": phase,
            "amplitude": scaled,
            "second_amplitude": ratio * scaled,
        },
    )


# A period computed from kappa = 1 may give back a_R a rounding above a_0^+.
EDGE = 1e-12
EPSILON = float(np.finfo(float).eps)


def ideal_rod_acceleration(
    mode: Mode, period: float, stroke: float, a0_plus: float, ad_plus: float, ad_minus: float
) -> float:
    """a_R of the ideal signal of ``mode`` with period ``period``; nan if the mode has none.

    The inverse of T in table 2 of [1], within the mode's kappa range (stick-slip
    a_R <= a_0^+, slip-slip a_R > a_0^+): eqs. (28), (46) give a_R = 2 x_R,max/T^2; eq.
    (42) gives a_R = 2 x_R,max (1 - a_d^+/a_d^-)^2/T^2. Eq. (19),
    T = sqrt(2 x_R,max)(1/sqrt(a_R) - sqrt(a_R)/a_d^-), is a quadratic in sqrt(a_R)
    with two roots above its minimum T = 2 sqrt(-2 x_R,max/a_d^-): the larger admissible
    one is taken, as it is the faster signal (eq. (20)).

    Examples
    --------
    >>> a = ideal_rod_acceleration(
    ...     Mode.DISCRETE_STICK_SLIP, 1333.5673e-6, 25e-6, 123.98773, 112.71611, -112.71611)
    >>> round(a, 2)
    123.99
    """
    if mode is Mode.DISCRETE_STICK_SLIP:
        beta = period / math.sqrt(2.0 * stroke)
        discriminant = beta * beta + 4.0 / ad_minus
        if discriminant < -EDGE * beta * beta:  # below the shortest period of eq. (19)
            return math.nan
        discriminant = max(discriminant, 0.0)
        # 1/s + s/|a_d^-| = beta for s = sqrt(a_R): the roots multiply to |a_d^-|
        small = 2.0 / (beta + math.sqrt(discriminant))
        roots = [(-ad_minus / small) ** 2, small * small]
        # Near the double root (a_0^+ close to the shortest period's a_R, as where
        # mu_0 = mu_d) a rounding of T moves the roots by about eps/sqrt(discriminant),
        # relative: from kappa = 1, a_R can come back that far above a_0^+. The slack is
        # at most 8 sqrt(eps), 1.2e-7, so that a period at the double root has no a_R
        # unless a_0^+ is that close to it.
        relative = discriminant / (beta * beta)
        slack = EDGE + 8.0 * EPSILON / math.sqrt(max(relative, EPSILON))
        admissible = [min(a, a0_plus) for a in roots if a <= a0_plus * (1.0 + slack)]
        return admissible[0] if admissible else math.nan
    dwell = (1.0 - ad_plus / ad_minus) if mode is Mode.DISCRETE_SLIP_SLIP else 1.0
    a_r = 2.0 * stroke * dwell * dwell / (period * period)
    if mode.slip_slip:
        return a_r if a_r > a0_plus else math.nan
    return min(a_r, a0_plus) if a_r <= a0_plus * (1.0 + EDGE) else math.nan
