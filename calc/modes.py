"""The four ideal modes of operation of an inertia motor: the formulas of table 2 of [1].

Each mode function takes the rod stroke, the rod acceleration a_R = kappa a_0^+ of the
acceleration phase and the sliding accelerations a_d^+ and a_d^- (SI units, array_like,
broadcast against each other) and returns the table-2 indicators as :class:`Indicators`.
The four functions share one signature, so that a mode can be chosen by name; the
stick-slip modes do not use ``ad_plus`` (the slider sticks while it is accelerated).

References
----------
.. [1] M. Hunstig, T. Hemsel, W. Sextro, "Stick-slip and slip-slip operation of
   piezoelectric inertia drives - Part I: Ideal excitation", Sensors and Actuators A.
"""

from __future__ import annotations

import difflib
import math
import numbers
import sys
from collections.abc import Callable, Iterable, Mapping
from decimal import ROUND_CEILING, ROUND_FLOOR, Decimal, InvalidOperation
from enum import StrEnum
from types import MappingProxyType
from typing import Literal, NamedTuple, Protocol, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from calc.startup import Criterion, continuous_cycle, periods_to_reach, startup_periods

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
_Array = TypeVar("_Array", FloatArray, IntArray)
_SCALARS = (float, int, np.floating, np.integer)


class Mode(StrEnum):
    """Mode of operation, named by motion (discrete, continuous) and propulsion."""

    DISCRETE_STICK_SLIP = "discrete-stick-slip"
    CONTINUOUS_STICK_SLIP = "continuous-stick-slip"
    DISCRETE_SLIP_SLIP = "discrete-slip-slip"
    CONTINUOUS_SLIP_SLIP = "continuous-slip-slip"

    @property
    def label(self) -> str:
        """Name as the paper writes it, e.g. 'continuous slip-slip'."""
        motion, _, propulsion = self.value.partition("-")
        return f"{motion} {propulsion}"

    @property
    def continuous(self) -> bool:
        """True where the slider never comes to rest."""
        return self.value.startswith("continuous")

    @property
    def slip_slip(self) -> bool:
        """True where the slider is driven by sliding friction (kappa > 1)."""
        return self.value.endswith("slip-slip")

    @property
    def section(self) -> str:
        """Section of [1] that derives the mode."""
        return SECTIONS[self]

    @property
    def equations(self) -> Mapping[str, str]:
        """Equation numbers of [1] behind each indicator, as in table 2 (read-only: the
        datasheets and `inertia size` read them)."""
        return EQUATIONS[self]

    @classmethod
    def _missing_(cls, value: object) -> Mode:
        """A ValueError for ``value``, no mode's id, that lists the ids, and names the one
        meant where it is near ('Continuous_Slip_Slip'): Enum's own named none."""
        ids = [mode.value for mode in cls]
        near = ""
        if isinstance(value, str):
            guess = difflib.get_close_matches(value.lower().replace("_", "-"), ids, 1, 0.8)
            near = f"; did you mean '{guess[0]}'?" if guess else ""
        raise ValueError(
            f"{value!r} is not a valid Mode; the modes are {', '.join(ids[:-1])} and "
            f"{ids[-1]}{near}"
        )

    def equation(self, field: str, startup_periods: int | None = None) -> str:
        """The equation of [1] behind ``field`` ('' where none is); for a start-up time in
        closed form, only where p_q is the paper's (``startup_periods``, where known): at
        q = 0.5, or at a stick-slip kappa of 0.001, continuous stick-slip starts up in one
        period, T·p = T, which eq. (31), 2T, is not."""
        paper = PAPER_STARTUP_PERIODS.get(self)
        if field == "startup_time" and paper is not None and startup_periods not in (None, paper):
            return ""
        return EQUATIONS[self].get(field, "")


class _OfMode(Protocol):
    @property
    def mode(self) -> Mode: ...


_Result = TypeVar("_Result", bound=_OfMode)


def of_mode(results: Iterable[_Result], mode: Mode | str) -> _Result:
    """The one of ``results`` for ``mode``; KeyError where there is none (a mode left
    out of ``modes=``), ValueError for a name that is no mode."""
    wanted = Mode(mode)
    given = tuple(results)
    for result in given:
        if result.mode is wanted:
            return result
    there = ", ".join(str(result.mode) for result in given)
    raise KeyError(f"there is no result for {wanted}; there are: {there}")


SECTIONS = {
    Mode.DISCRETE_STICK_SLIP: "4.1",
    Mode.CONTINUOUS_STICK_SLIP: "4.2",
    Mode.DISCRETE_SLIP_SLIP: "4.4",
    Mode.CONTINUOUS_SLIP_SLIP: "4.5",
}

# the p_0.99 of the paper's closed start-up times: T·p = T, eqs. (21) and (44), and 2T,
# eq. (31); continuous slip-slip's comes from its sequences, eqs. (55)-(56), for any p
PAPER_STARTUP_PERIODS: Mapping[Mode, int] = MappingProxyType({
    Mode.DISCRETE_STICK_SLIP: 1,
    Mode.CONTINUOUS_STICK_SLIP: 2,
    Mode.DISCRETE_SLIP_SLIP: 1,
})  # fmt: skip

EQUATIONS: Mapping[Mode, Mapping[str, str]] = {
    Mode.DISCRETE_STICK_SLIP: MappingProxyType({
        "period": "19", "step": "18", "startup_time": "21", "velocity": "20", "smoothness": "22",
    }),
    Mode.CONTINUOUS_STICK_SLIP: MappingProxyType({
        "period": "28", "step": "30", "startup_time": "31", "velocity": "29", "smoothness": "32",
    }),
    Mode.DISCRETE_SLIP_SLIP: MappingProxyType({
        "period": "42", "step": "41", "startup_time": "44", "velocity": "43", "smoothness": "45",
    }),
    Mode.CONTINUOUS_SLIP_SLIP: MappingProxyType({
        "period": "46", "step": "58", "startup_time": "55-56, 60", "velocity": "57",
        "smoothness": "59",
    }),
}  # fmt: skip


def real_number(value: object) -> float | None:
    """``value`` as a float where it is one real number (int, float, a numpy scalar or
    0-d array, Fraction, Decimal), else None (text, a sequence, a complex number, and a
    truth value: True is no kappa of 1, as it is no count for :func:`calc.study.study`)."""
    if isinstance(value, (bool, np.bool_)):
        return None
    if isinstance(value, numbers.Integral):
        whole = int(value)
        try:
            return float(whole)
        except OverflowError:  # beyond double precision: 10**400
            return math.inf if whole > 0 else -math.inf
    if isinstance(value, Decimal) and value.is_snan():  # which float() refuses
        return math.nan
    if isinstance(value, (numbers.Real, Decimal)):
        try:
            return float(value)
        except OverflowError:  # a Fraction beyond double precision: Fraction(10**400)
            below = isinstance(value, numbers.Rational) and int(value.numerator) < 0
            return -math.inf if below else math.inf
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        return float(value)
    return None


def short_number(value: float, digits: int = 6) -> str:
    """A number as in a message: '%g' to ``digits`` digits, with 1e12 rather than 1e+12
    and 1e-6 rather than 1e-06."""
    return plain_exponent(f"{value:.{digits}g}")


def plain_exponent(text: str) -> str:
    """A formatted number with its exponent as written by hand: 3.94e+04 -> 3.94e4."""
    mantissa, e, exponent = text.partition("e")
    return f"{mantissa}e{int(exponent)}" if e else text


SI_PREFIXES = {-15: "f", -12: "p", -9: "n", -6: "µ", -3: "m", 0: ""}
_SUPERSCRIPTS = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def si_scale(largest: float, unit: str) -> tuple[float, str]:
    """The factor and name of the unit in which ``largest`` (SI, in ``unit``) reads
    1-999: ``unit`` with an SI prefix (µm, mm/s, ns), beyond them 10ⁿ times it (10³ m/s²,
    10⁶ s). The simulation's axes are labelled in it, so that matplotlib never puts a
    multiplier such as 1e6 at the top of an axis, away from its label, where a reader
    misses it."""
    if not math.isfinite(largest) or largest == 0.0:
        return 1.0, unit
    exponent = 3 * math.floor(math.log10(abs(largest)) / 3)
    if exponent in SI_PREFIXES:
        return 10.0**exponent, SI_PREFIXES[exponent] + unit
    return 10.0**exponent, f"{power_of_ten(exponent)} {unit}"


def power_of_ten(exponent: int) -> str:
    """10 to ``exponent`` as text, the exponent raised: 10⁶, 10⁻⁹."""
    return "10" + str(exponent).translate(_SUPERSCRIPTS)


def si_quantity(value: float, unit: str, factor: float | None = None) -> str:
    """``value`` (SI, in ``unit``) to four digits in the unit of ``factor`` (as
    :func:`si_scale` gives it; by default the one in which ``value`` reads 1-999), in SI
    with an exponent where that unit is no prefixed one, written as in a figure's title or
    a signal's description: 449 µs, -2447 mm/s on an axis in mm/s, -2.61e5 m/s²."""
    if factor is None:  # of the value as written: 999.96 µs is 1 ms, not 1000 µs
        factor = abs(float(f"{value:.4g}"))
    factor, name = si_scale(factor, unit)
    if name.startswith("10"):
        return f"{short_number(value, 4)} {unit}"
    return f"{short_number(value / factor, 4)} {name}"


def exact_number(value: float) -> str:
    """A number as in a message or a label, as short as '%g' makes it where that reads back
    as the same number, else with the digits that do, as '%g' writes them (an exponent
    where the number is large: 1.0000000001e12, not 1000000000100.0).

    Examples
    --------
    >>> exact_number(0.99), exact_number(0.9999999), exact_number(1.0000000001), exact_number(1e12)
    ('0.99', '0.9999999', '1.0000000001', '1e12')
    >>> exact_number(1.0000000001e12), exact_number(123456789.0), exact_number(1 + 2**-52)
    ('1.0000000001e12', '123456789', '1.0000000000000002')
    >>> exact_number(1e-320)  # subnormal: fewer digits than %g's 9.99989e-321
    '1e-320'
    """
    value = float(value)
    if 0.0 < abs(value) < sys.float_info.min:  # subnormal: %g's 9.99989e-321 for 1e-320
        return plain_exponent(repr(value))
    digits, text = 6, f"{value:g}"
    while digits < 17 and math.isfinite(value) and float(text) != value:
        digits += 1
        text = f"{value:.{digits}g}"
    return plain_exponent(text)


Toward = Literal["up", "down"]


def rounded_toward(value: float, digits: int, toward: Toward) -> float:
    """``value`` to ``digits`` significant digits, rounded up or down rather than to the
    nearest: a bound shown so that the number shown is still within it.

    Examples
    --------
    >>> rounded_toward(0.28454429498366934, 4, "up"), rounded_toward(2.90445563506788, 4, "down")
    (0.2846, 2.904)
    >>> rounded_toward(0.3, 4, "down"), rounded_toward(1.0, 4, "up")
    (0.3, 1.0)
    """
    if value == 0.0 or not math.isfinite(value):
        return value
    exact = Decimal(repr(value))  # the shortest text that reads back as value
    unit = Decimal(1).scaleb(exact.adjusted() - digits + 1)
    return float(exact.quantize(unit, rounding=ROUND_CEILING if toward == "up" else ROUND_FLOOR))


def kappa_text(kappa: float, digits: int = 6) -> str:
    """A rod acceleration factor as text: to ``digits`` significant digits (as ``%g``, with
    1e9 rather than 1e+09), or to as many more as keep it on its side of 1, the border
    between stick-slip (kappa <= 1) and slip-slip (kappa > 1): 1.000001 is not shown as
    1, nor 0.9999999.

    Examples
    --------
    >>> kappa_text(0.61), kappa_text(1.0), kappa_text(1.000001), kappa_text(0.99999999)
    ('0.61', '1', '1.000001', '0.99999999')
    >>> kappa_text(1.23456789), kappa_text(2e-7), kappa_text(1e9), kappa_text(1 + 2**-52)
    ('1.23457', '2e-7', '1e9', '1.0000000000000002')

    So too on its side of the least kappa taken, MIN_KAPPA (exclusive): a kappa just
    above it is not shown as one that would be refused.

    >>> kappa_text(1.0000001e-12)
    '1.0000001e-12'
    """
    return on_its_side(kappa, (1.0, MIN_KAPPA), digits)


def nearest_taken(value: float, admits: Callable[[float], bool]) -> float | None:
    """The float beside ``value`` that ``admits`` takes, where ``value``, which it refuses,
    lies on the border of what it takes: for a number written beyond the border that
    double precision rounds onto it (1.00000000000000001 is 1, no kappa > 1); else None.

    >>> nearest_taken(1.0, lambda k: k > 1), nearest_taken(0.5, lambda k: k > 1)
    (1.0000000000000002, None)
    """
    for toward in (math.inf, -math.inf):
        beside = math.nextafter(value, toward)
        if admits(beside):
            return beside
    return None


def rounded_out(written: str, value: float, nearest: float) -> bool:
    """Whether the number ``written``, which double precision reads as the refused
    ``value``, lies beyond ``value`` toward ``nearest``, the float beside it that is taken
    (see :func:`nearest_taken`): taken as written, refused only as rounded. Not so where
    ``written`` is ``value`` in the digits a message writes it with, nor where it lies
    beyond it the other way (0.99999999999999999 for kappa > 1: refused as written too).

    >>> rounded_out("1.00000000000000001", 1.0, 1.0000000000000002)
    True
    >>> rounded_out("0.99999999999999999", 1.0, 1.0000000000000002), rounded_out("1.0", 1.0, 1.1)
    (False, False)
    """
    try:
        given, read = Decimal(written), Decimal(exact_number(value))
        return (given - read) * (Decimal(exact_number(nearest)) - read) > 0
    except (ArithmeticError, ValueError):  # not a number as written, or not finite
        return False


def rounded_onto(value: float, rule: str, nearest: float) -> str:
    """What to say of a number written beyond a border of its range that double
    precision rounds onto it, ``value`` (see :func:`rounded_out`), after the number as
    written; ``nearest`` is not offered beside 0, where it is a subnormal, no number to
    write.

    >>> said = rounded_onto(1.0, "kappa > 1", 1.0000000000000002)
    >>> said.startswith("is 1 in double precision, which is out of range: kappa > 1; the")
    True
    >>> said.endswith("nearest number taken is 1.0000000000000002")
    True
    """
    said = f"is {exact_number(value)} in double precision, which is out of range: {rule}"
    return said if value == 0.0 else f"{said}; the nearest number taken is {exact_number(nearest)}"


def on_its_side(value: float, border: float | tuple[float, ...], digits: int = 6) -> str:
    """``value`` as :func:`short_number` writes it, or with as many more digits as keep it
    on its side of ``border`` (of each, where several are given): for a kappa beside 1
    (:func:`kappa_text`), or a value in a message that says it lies beyond a limit.

    Examples
    --------
    >>> short_number(1.0000001e9), on_its_side(1.0000001e9, 1e9), on_its_side(2e9, 1e9)
    ('1e9', '1.0000001e9', '2e9')
    """

    borders = border if isinstance(border, tuple) else (border,)

    def side(number: float) -> list[int]:
        return [(number > b) - (number < b) for b in borders]

    text = f"{value:.{digits}g}"
    while digits < 17 and side(float(text)) != side(value):
        digits += 1
        text = f"{value:.{digits}g}"
    return plain_exponent(text)


def outside(value: float, low: float, high: float) -> str:
    """``value``, which lies outside ``low`` .. ``high``, as a message says so: on its side
    of the limit it crosses (:func:`on_its_side`)."""
    return on_its_side(value, high if value > high else low)


def in_full(value: float, digits: int = 4) -> str:
    """``value`` to ``digits`` significant digits as '%g' writes it, except that a number
    with more whole digits than that is written in full rather than with an exponent:
    a reader of a table or a sentence counts on 13958 µs, not 1.396e+04 µs.

    >>> in_full(13957.93), in_full(2694.214), in_full(352119.4), in_full(4e-5)
    ('13958', '2694', '352119', '4e-5')
    >>> in_full(1.2345678e22)  # not the float's 12345678000000000327680
    '12345678000000000000000'
    """
    text = f"{value:.{digits}g}"
    return whole_digits(value) if "e+" in text else plain_exponent(text)


def whole_digits(value: float) -> str:
    """``value`` rounded to a whole number and written in full, with the digits its
    shortest text has and zeros after them: 1.2345678e22 as 12345678000000000000000,
    not as the float's binary value, 12345678000000000327680."""
    return format(Decimal(repr(float(value))), ".0f")


def numbers_apart(
    first: float, second: float, whole: bool = False, written: bool = False
) -> tuple[str, str]:
    """Two numbers to 4 significant digits, or to as many more as tell them apart, as
    :func:`short_number` writes them; with ``whole``, as :func:`in_full` does. With
    ``written``, ``second`` is a number as a person wrote it (a limit in a motor file),
    shown with every digit of its own, and ``first`` with as many as put it on its side.

    >>> numbers_apart(9.6, 9.81), numbers_apart(8.96241, 8.96212), numbers_apart(2.0, 2.0)
    (('9.6', '9.81'), ('8.9624', '8.9621'), ('2', '2'))
    >>> numbers_apart(91079.6, 1e5), numbers_apart(91079.6, 1e5, whole=True)
    (('9.108e4', '1e5'), ('91080', '100000'))

    Neither gets more digits than its own shortest form: 1.6 next to the float just
    below it stays 1.6, not the 1.6000000000000001 of its binary value at 17 digits.

    >>> numbers_apart(1.5999999999999999, 1.6)
    ('1.5999999999999999', '1.6')

    A number with fewer digits of its own is written as the other's digits write it:
    20000 beside 20000.5, not 2e4, which '%g' gives at 4 digits.

    >>> numbers_apart(20000.0, 20000.5)
    ('20000', '20000.5')

    A limit written 2226.995 is not shown rounded to 2226.99, nor a value below it as
    2227, above it.

    >>> numbers_apart(2226.9983, 2226.995, written=True)
    ('2227', '2226.995')
    >>> numbers_apart(2226.9949, 2226.995, written=True)
    ('2226.99', '2226.995')
    """

    def shown(value: float, own: int, digits: int) -> str:
        fewest = min(digits, own)  # own: the digits of the shortest text that reads back as it
        if whole:
            return in_full(value, fewest)
        text = short_number(value, fewest)
        if "e" in text and "e" not in f"{value:.{digits}g}":  # '2e4' where 5 digits write 20000
            text = format(Decimal(text), "f")
        return text

    one, other = (first, _own_digits(first)), (second, _own_digits(second))

    def texts(digits: int) -> tuple[str, str]:
        return shown(*one, digits), shown(*other, 17 if written else digits)

    digits = 4
    while first != second and digits < 17 and not _in_order(*texts(digits), first < second):
        digits += 1
    return texts(digits)


def _in_order(first: str, second: str, less: bool) -> bool:
    """Whether two texts of numbers differ, the first less than the second if ``less``,
    else greater: so two numbers apart read, rounded."""
    if first == second:
        return False
    try:
        return (Decimal(first) < Decimal(second)) == less
    except InvalidOperation:  # 'inf', 'nan' where the two differ anyway
        return True


def _own_digits(value: float) -> int:
    """The fewest significant digits, at least 4, at which '%g' reads back as ``value``:
    4 for 1.6 and for 1e5, 17 for 0.1 + 0.2. They are repr's, but for a value halfway
    between two of repr's length (2**-24), which '%g' rounds to the even one, which reads
    back as another value, and repr to the other."""
    if not math.isfinite(value):
        return 4
    digits = max(4, len(Decimal(repr(value)).normalize().as_tuple().digits))
    while digits < 17 and float(f"{value:.{digits}g}") != value:
        digits += 1
    return digits


class Interval(NamedTuple):
    """An interval low < x (<=) high: the admissible kappa = a_R / a_0^+ of a mode."""

    low: float
    high: float
    high_inclusive: bool

    def contains(self, kappa: ArrayLike) -> NDArray[np.bool_]:
        """Element-wise test low < kappa (<=) high, finite."""
        k = np.asarray(kappa, dtype=float)
        below_high = k <= self.high if self.high_inclusive else k < self.high
        inside: NDArray[np.bool_] = np.isfinite(k) & (k > self.low) & below_high
        return inside

    def describe(self, symbol: str = "kappa") -> str:
        """The range as a user reads it: '0 < kappa <= 1'."""
        low, high = short_number(self.low), short_number(self.high)
        if np.isinf(self.high):
            return f"{symbol} > {low}"
        return f"{low} < {symbol} {'<=' if self.high_inclusive else '<'} {high}"


STICK_SLIP_KAPPA = Interval(0.0, 1.0, high_inclusive=True)
SLIP_SLIP_KAPPA = Interval(1.0, float("inf"), high_inclusive=False)
# The smallest kappa taken from a motor file or an option: far below it the period
# sqrt(2 x / a_R) and the start-up time overflow to inf (kappa = 1e-320).
MIN_KAPPA = 1e-12
STICK_SLIP_KAPPA_INPUT = Interval(MIN_KAPPA, 1.0, high_inclusive=True)
# The largest kappa taken from a motor file or an option. The formulas hold for any
# kappa > 1, but in double precision p_q is exact to the period only up to kappa ~ 1e14
# (it is then ~2.5e14 periods for the paper's motor), and from ~3e18 on it no longer
# fits an int64; a real drive stays far below either.
MAX_KAPPA = 1e12
# Why a kappa past either limit is refused, for the messages that refuse it
BELOW_MIN_KAPPA = "far below, the period and the start-up time overflow"
BEYOND_MAX_KAPPA = (
    "far beyond, p_q is no longer exact in double precision, and from about 3e18 on it no "
    "longer fits a 64-bit integer"
)
SLIP_SLIP_KAPPA_INPUT = Interval(1.0, MAX_KAPPA, high_inclusive=True)


def kappa_range(mode: Mode) -> Interval:
    """Sections 4.1 and 4.4 of [1]: stiction holds for kappa <= 1, sliding beyond."""
    return SLIP_SLIP_KAPPA if mode.slip_slip else STICK_SLIP_KAPPA


def input_kappa_range(mode: Mode) -> Interval:
    """The kappa a user may give for ``mode``: :func:`kappa_range`, from MIN_KAPPA up to
    MAX_KAPPA."""
    return SLIP_SLIP_KAPPA_INPUT if mode.slip_slip else STICK_SLIP_KAPPA_INPUT


class Indicators(NamedTuple):
    """The table-2 performance indicators of a mode (arrays of one broadcast shape)."""

    period: FloatArray
    """Period T of the drive signal [s]."""
    step: FloatArray
    """Steady-state step x̄∞, the slider's travel per period [m]."""
    velocity: FloatArray
    """Steady-state velocity v̄∞ [m/s]."""
    smoothness: FloatArray
    """Steady-state smoothness indicator ς∞ of eq. (11) [-]."""
    startup_periods: IntArray
    """p_q, the first period whose mean velocity reaches q v̄∞ [-]."""
    startup_time: FloatArray
    """Start-up time T p_q [s]."""


def _broadcast(
    inputs: tuple[ArrayLike, ...],
    period: FloatArray,
    step: FloatArray,
    velocity: FloatArray,
    smoothness: FloatArray,
    startup_periods: IntArray,
    startup_time: FloatArray,
) -> Indicators:
    """Indicators of the broadcast shape of the ``inputs``: each formula depends on some
    of them only (p_q not on the stroke, ς∞ only on the accelerations), so an array of
    strokes would otherwise give one p_q and one ς∞ for all of them."""
    if all(isinstance(value, _SCALARS) for value in inputs):  # as each is: the common call
        return Indicators(period, step, velocity, smoothness, startup_periods, startup_time)
    shape = np.broadcast_shapes(*(np.shape(value) for value in inputs))

    def spread(field: _Array) -> _Array:
        return field if np.shape(field) == shape else np.broadcast_to(field, shape).copy()

    return Indicators(
        spread(period), spread(step), spread(velocity), spread(smoothness),
        spread(startup_periods), spread(startup_time),
    )  # fmt: skip


def _discrete_startup(period: FloatArray, q: ArrayLike) -> IntArray:
    """p_q of a discrete mode from its definition: 1.

    Every period starts and ends at rest and repeats the first, so the mean velocity of
    every period is x̄∞/T = v̄∞ and the first reaches q v̄∞ for any q < 1. (Taken from
    the rounded x̄∞/T and v̄∞, the first period fell short of q v̄∞ by a rounding error
    where q was within a few units in the last place of 1, and p_q came out as 2.)
    """
    return periods_to_reach(q, np.zeros_like(period), 0.0)


def discrete_stick_slip(
    stroke: ArrayLike,
    rod_acceleration: ArrayLike,
    ad_plus: ArrayLike,
    ad_minus: ArrayLike,
    q: ArrayLike = 0.99,
    criterion: Criterion = "paper",
) -> Indicators:
    r"""Discrete ("stepping") stick-slip operation, section 4.1 of [1].

    The rod accelerates with a_R <= a_0^+ over the stroke with the slider stuck to it,
    jumps back, and rests while the slider slides to a stop.

    .. math::
        T = \sqrt{2 x_{R,max}} (1/\sqrt{a_R} - \sqrt{a_R}/a_d^-), \quad
        \bar x_\infty = x_{R,max} (1 - a_R/a_d^-), \quad
        \bar v_\infty = \sqrt{x_{R,max} a_R / 2}, \quad \varsigma_\infty = 1/2

    Parameters
    ----------
    stroke : array_like
        Rod stroke x_R,max [m].
    rod_acceleration : array_like
        Rod acceleration a_R = kappa a_0^+ [m/s^2], valid for 0 < kappa <= 1.
    ad_plus : array_like
        Sliding acceleration a_d^+ [m/s^2]; not used in this mode.
    ad_minus : array_like
        Sliding acceleration a_d^- [m/s^2], negative.
    q : array_like, optional
        Start-up threshold, 0 < q < 1.
    criterion : {"paper", "exact"}, optional
        Mean velocity of a period used for p_q; both agree in this mode.

    Returns
    -------
    Indicators

    Notes
    -----
    Eqs. (18)-(22) in [1].

    Examples
    --------
    >>> from calc.accelerations import characteristic_accelerations
    >>> acc = characteristic_accelerations(1.4e-3, 0.986266, 0.176, 0.16, 9.81, 0.0)  # table 1
    >>> ind = discrete_stick_slip(25e-6, acc.a0_plus, acc.ad_plus, acc.ad_minus)
    >>> round(float(ind.velocity) * 1e3, 4), int(ind.startup_periods)
    (39.3681, 1)
    """
    x = np.asarray(stroke, dtype=float)
    a_r = np.asarray(rod_acceleration, dtype=float)
    ad_m = np.asarray(ad_minus, dtype=float)
    period = np.sqrt(2.0 * x) * (1.0 / np.sqrt(a_r) - np.sqrt(a_r) / ad_m)  # eq. (19)
    step = x * (1.0 - a_r / ad_m)  # eq. (18)
    velocity = np.sqrt(x * a_r / 2.0)  # eq. (20)
    smoothness = np.full_like(velocity, 0.5)  # eq. (22)
    p = _discrete_startup(period, q)
    inputs = (stroke, rod_acceleration, ad_plus, ad_minus, q)
    return _broadcast(inputs, period, step, velocity, smoothness, p, period * p)  # eq. (21)


def continuous_stick_slip(
    stroke: ArrayLike,
    rod_acceleration: ArrayLike,
    ad_plus: ArrayLike,
    ad_minus: ArrayLike,
    q: ArrayLike = 0.99,
    criterion: Criterion = "paper",
) -> Indicators:
    r"""Continuous stick-slip operation, section 4.2 of [1].

    The rod restarts with a_R right after the pull-back; the slider slides back until
    the rod has caught up and then sticks to it for the rest of the period.

    .. math::
        T = \sqrt{2 x_{R,max}/a_R}, \quad
        \bar v_\infty = \sqrt{x_{R,max} a_R/2}\,(1 + a_R/(a_R - a_d^-)), \quad
        \varsigma_\infty = 1/2 - a_R/a_d^-

    Parameters
    ----------
    stroke : array_like
        Rod stroke x_R,max [m].
    rod_acceleration : array_like
        Rod acceleration a_R = kappa a_0^+ [m/s^2], valid for 0 < kappa <= 1.
    ad_plus : array_like
        Sliding acceleration a_d^+ [m/s^2]; not used in this mode.
    ad_minus : array_like
        Sliding acceleration a_d^- [m/s^2], negative.
    q : array_like, optional
        Start-up threshold, 0 < q < 1.
    criterion : {"paper", "exact"}, optional
        Mean velocity of a period used for p_q; both agree in this mode.

    Returns
    -------
    Indicators

    Notes
    -----
    Eqs. (28)-(32) in [1]. The paper states p_0.99 = 2 "for all relevant systems";
    here p_q follows from its definition, and is 1 for very small kappa.

    Examples
    --------
    >>> from calc.accelerations import characteristic_accelerations
    >>> acc = characteristic_accelerations(1.4e-3, 0.986266, 0.176, 0.16, 9.81, 0.0)  # table 1
    >>> ind = continuous_stick_slip(25e-6, acc.a0_plus, acc.ad_plus, acc.ad_minus)
    >>> round(float(ind.velocity) * 1e3, 4), int(ind.startup_periods)
    (59.9895, 2)
    >>> round(float(ind.smoothness), 12)
    1.6
    """
    x = np.asarray(stroke, dtype=float)
    a_r = np.asarray(rod_acceleration, dtype=float)
    ad_m = np.asarray(ad_minus, dtype=float)
    gain = 1.0 + a_r / (a_r - ad_m)
    period = np.sqrt(2.0 * x / a_r)  # eq. (28)
    step = x * gain  # eq. (30)
    velocity = np.sqrt(x * a_r / 2.0) * gain  # eq. (29)
    smoothness = 0.5 - a_r / ad_m  # eq. (32)
    p = startup_periods(q, continuous_cycle(x, a_r, a_r, ad_m), criterion)
    inputs = (stroke, rod_acceleration, ad_plus, ad_minus, q)
    return _broadcast(inputs, period, step, velocity, smoothness, p, period * p)  # eq. (31)


def discrete_slip_slip(
    stroke: ArrayLike,
    rod_acceleration: ArrayLike,
    ad_plus: ArrayLike,
    ad_minus: ArrayLike,
    q: ArrayLike = 0.99,
    criterion: Criterion = "paper",
) -> Indicators:
    r"""Discrete slip-slip operation, section 4.4 of [1].

    As discrete stick-slip, but with a_R > a_0^+: the slider slides with a_d^+ while
    the rod accelerates.

    .. math::
        T = (1 - a_d^+/a_d^-) \sqrt{2 x_{R,max}/a_R}, \quad
        \bar v_\infty = a_d^+ \sqrt{x_{R,max}/(2 a_R)}, \quad \varsigma_\infty = 1/2

    Parameters
    ----------
    stroke : array_like
        Rod stroke x_R,max [m].
    rod_acceleration : array_like
        Rod acceleration a_R = kappa a_0^+ [m/s^2], valid for kappa > 1.
    ad_plus : array_like
        Sliding acceleration a_d^+ [m/s^2], positive.
    ad_minus : array_like
        Sliding acceleration a_d^- [m/s^2], negative.
    q : array_like, optional
        Start-up threshold, 0 < q < 1.
    criterion : {"paper", "exact"}, optional
        Mean velocity of a period used for p_q; both agree in this mode.

    Returns
    -------
    Indicators

    Notes
    -----
    Eqs. (41)-(45) in [1]. The velocity falls as kappa rises.

    Examples
    --------
    >>> from calc.accelerations import characteristic_accelerations
    >>> acc = characteristic_accelerations(1.4e-3, 0.986266, 0.176, 0.16, 9.81, 0.0)  # table 1
    >>> ind = discrete_slip_slip(25e-6, 2 * acc.a0_plus, acc.ad_plus, acc.ad_minus)
    >>> round(float(ind.velocity) * 1e3, 4), round(float(ind.step) * 1e6, 4)
    (25.3068, 22.7273)
    """
    x = np.asarray(stroke, dtype=float)
    a_r = np.asarray(rod_acceleration, dtype=float)
    ad_p = np.asarray(ad_plus, dtype=float)
    ad_m = np.asarray(ad_minus, dtype=float)
    dwell = 1.0 - ad_p / ad_m
    period = dwell * np.sqrt(2.0 * x / a_r)  # eq. (42)
    step = x * ad_p / a_r * dwell  # eq. (41)
    velocity = ad_p * np.sqrt(x / (2.0 * a_r))  # eq. (43)
    smoothness = np.full_like(velocity, 0.5)  # eq. (45)
    p = _discrete_startup(period, q)
    inputs = (stroke, rod_acceleration, ad_plus, ad_minus, q)
    return _broadcast(inputs, period, step, velocity, smoothness, p, period * p)  # eq. (44)


def continuous_slip_slip(
    stroke: ArrayLike,
    rod_acceleration: ArrayLike,
    ad_plus: ArrayLike,
    ad_minus: ArrayLike,
    q: ArrayLike = 0.99,
    criterion: Criterion = "paper",
) -> Indicators:
    r"""Continuous slip-slip operation, section 4.5 of [1].

    As continuous stick-slip, but with a_R > a_0^+: the slider never sticks and its
    mean velocity rises geometrically towards v̄∞ (:mod:`calc.startup`).

    .. math::
        T = \sqrt{2 x_{R,max}/a_R}, \quad
        \bar v_\infty = \frac{a_d^+ (a_d^- - 2 a_R)}{a_d^- - a_d^+}
                        \sqrt{\frac{x_{R,max}}{2 a_R}}, \quad
        \varsigma_\infty = 1/2 - a_R/a_d^-

    Parameters
    ----------
    stroke : array_like
        Rod stroke x_R,max [m].
    rod_acceleration : array_like
        Rod acceleration a_R = kappa a_0^+ [m/s^2], valid for kappa > 1.
    ad_plus : array_like
        Sliding acceleration a_d^+ [m/s^2], positive.
    ad_minus : array_like
        Sliding acceleration a_d^- [m/s^2], negative.
    q : array_like, optional
        Start-up threshold, 0 < q < 1.
    criterion : {"paper", "exact"}, optional
        ``"paper"``: the mean (v_max,p + v_min,p)/2 of criterion (60); ``"exact"``: the
        displacement of the period over T, which may need one period more.

    Returns
    -------
    Indicators

    Notes
    -----
    Eqs. (46), (57)-(60) in [1]. The paper gives no closed form for the start-up; the
    one used here is derived in :mod:`calc.startup`.

    Examples
    --------
    >>> from calc.accelerations import characteristic_accelerations
    >>> acc = characteristic_accelerations(1.4e-3, 0.986266, 0.176, 0.16, 9.81, 0.0)  # table 1
    >>> ind = continuous_slip_slip(25e-6, 4 * acc.a0_plus, acc.ad_plus, acc.ad_minus)
    >>> round(float(ind.velocity) * 1e3, 4), int(ind.startup_periods)
    (87.6835, 11)
    """
    x = np.asarray(stroke, dtype=float)
    a_r = np.asarray(rod_acceleration, dtype=float)
    ad_p = np.asarray(ad_plus, dtype=float)
    ad_m = np.asarray(ad_minus, dtype=float)
    period = np.sqrt(2.0 * x / a_r)  # eq. (46)
    step = x * ad_p * (ad_m - 2.0 * a_r) / ((ad_m - ad_p) * a_r)  # eq. (58)
    velocity = ad_p * (ad_m - 2.0 * a_r) / (ad_m - ad_p) * np.sqrt(x / (2.0 * a_r))  # eq. (57)
    smoothness = 0.5 - a_r / ad_m  # eq. (59)
    p = startup_periods(q, continuous_cycle(x, a_r, ad_p, ad_m), criterion)
    inputs = (stroke, rod_acceleration, ad_plus, ad_minus, q)
    return _broadcast(inputs, period, step, velocity, smoothness, p, period * p)


ModeFunction = Callable[
    [ArrayLike, ArrayLike, ArrayLike, ArrayLike, ArrayLike, Criterion], Indicators
]

MODE_FUNCTIONS: dict[Mode, ModeFunction] = {
    Mode.DISCRETE_STICK_SLIP: discrete_stick_slip,
    Mode.CONTINUOUS_STICK_SLIP: continuous_stick_slip,
    Mode.DISCRETE_SLIP_SLIP: discrete_slip_slip,
    Mode.CONTINUOUS_SLIP_SLIP: continuous_slip_slip,
}


def indicators(
    mode: Mode,
    stroke: ArrayLike,
    rod_acceleration: ArrayLike,
    ad_plus: ArrayLike,
    ad_minus: ArrayLike,
    q: ArrayLike = 0.99,
    criterion: Criterion = "paper",
) -> Indicators:
    """Table-2 indicators of ``mode``; see the mode functions for the parameters."""
    return MODE_FUNCTIONS[mode](stroke, rod_acceleration, ad_plus, ad_minus, q, criterion)
