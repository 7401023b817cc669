"""A motor evaluated in the four modes: the result object every output reads.

:func:`evaluate` gives the table-2 indicators at the motor's operating points with the
ranking; :func:`sweep` gives them over many kappas (figures 10-12 of the paper).
Results are frozen; ``to_dict`` gives the JSON contract (SI base units).

Movement in the negative direction is the mirror image (gamma -> -gamma): results are
reported in the frame of travel, so velocities and steps are positive both ways and the
accelerations are those of the mirrored motor.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Iterable, Iterator, Mapping, Sequence
from collections.abc import Set as AbstractSet
from dataclasses import dataclass
from decimal import Decimal
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from calc.accelerations import Accelerations
from calc.errors import InputError, one_of, shortened
from calc.modes import (
    BELOW_MIN_KAPPA,
    BEYOND_MAX_KAPPA,
    MAX_KAPPA,
    MIN_KAPPA,
    Indicators,
    Mode,
    exact_number,
    indicators,
    input_kappa_range,
    kappa_range,
    of_mode,
    real_number,
)
from calc.motor import DIRECTIONS, Direction, Motor, check_motor
from calc.ranking import Ranking, rank
from calc.startup import CRITERIA, Criterion
from calc.units import Measured, of_another_kind

MODES: tuple[Mode, ...] = tuple(Mode)
DEFAULT_Q = 0.99
KAPPA_PLAIN = "kappa is a plain number, such as 2.0"
Q_PLAIN = "the start-up threshold q is a plain number, such as 0.99"


@dataclass(frozen=True)
class LimitCheck:
    """An operating point against the actuator's limits; None where no limit is set.

    The ideal pull-back is infinitely fast, so the acceleration compared is a_R of the
    acceleration phase; a real drive signal needs more (see `inertia simulate`).
    """

    frequency_ok: bool | None
    acceleration_ok: bool | None

    @property
    def ok(self) -> bool:
        """True unless a limit is exceeded."""
        return self.frequency_ok is not False and self.acceleration_ok is not False


@dataclass(frozen=True)
class ModeResult:
    """The table-2 indicators of one mode at one operating point (SI units)."""

    mode: Mode
    kappa: float
    rod_acceleration: float
    period: float
    step: float
    velocity: float
    startup_periods: int
    startup_time: float
    smoothness: float
    limits: LimitCheck | None = None

    @property
    def frequency(self) -> float:
        """Drive frequency 1/T [Hz]."""
        return 1.0 / self.period

    def to_dict(self) -> dict[str, Any]:
        """The mode's entry of the JSON contract."""
        return {
            "mode": str(self.mode),
            "kappa": self.kappa,
            "rod_acceleration": self.rod_acceleration,
            "period": self.period,
            "frequency": self.frequency,
            "step": self.step,
            "velocity": self.velocity,
            "startup_periods": self.startup_periods,
            "startup_time": self.startup_time,
            "smoothness": self.smoothness,
        }


@dataclass(frozen=True)
class Evaluation:
    """A motor in every mode at its operating points, ranked."""

    motor: Motor
    direction: Direction
    q: float
    startup_criterion: Criterion
    contact_force: float
    accelerations: Accelerations
    modes: tuple[ModeResult, ...]
    ranking: Ranking

    def mode(self, mode: Mode | str) -> ModeResult:
        """The result of one mode (:func:`calc.modes.of_mode`)."""
        return of_mode(self.modes, mode)

    def to_dict(self) -> dict[str, Any]:
        """The JSON contract of `inertia modes --format json`."""
        modes = []
        for result in self.modes:
            entry = result.to_dict()
            entry["ranks"] = {c: self.ranking.ranks[c][result.mode] for c in self.ranking.ranks}
            if result.limits is not None:
                entry["within_limits"] = {
                    "frequency": result.limits.frequency_ok,
                    "acceleration": result.limits.acceleration_ok,
                }
            modes.append(entry)
        return {
            "motor": motor_summary(self.motor),
            "direction": self.direction,
            "q": self.q,
            "startup_criterion": self.startup_criterion,
            "contact_force": self.contact_force,
            "accelerations": accelerations_dict(self.accelerations),
            "modes": modes,
            "ranking": self.ranking.to_dict(),
        }


def motor_summary(motor: Motor) -> dict[str, Any]:
    """{"name": ..., "file": ...}, the motor's entry in every JSON output; for a variant
    (:meth:`Motor.replace`), also "varied": the fields changed, which the file does not
    hold."""
    summary: dict[str, Any] = {
        "name": motor.name,
        "file": motor.source.file if motor.source else None,
    }
    if motor.varied:
        summary["varied"] = list(motor.varied)
    return summary


def accelerations_dict(acc: Accelerations) -> dict[str, float]:
    """The characteristic accelerations as JSON floats."""
    return {name: float(value) for name, value in acc._asdict().items()}


def _flaw(given: object, number: float | None) -> str:
    """What is wrong with ``given``, read by :func:`real_number` as ``number``: "'abc' is
    not a number", or "1.5 is out of range"; a number no float holds (10**400) as given,
    not as the inf it became."""
    if number is None:
        return f"{shortened(repr(given))} is not a number"
    if math.isinf(number) and _finite_as_given(given):
        return f"{shortened(str(given))} is out of range"
    return f"{exact_number(number)} is out of range"


def check_q(q: float, field: str = "q") -> float:
    """Raise InputError unless 0 < q < 1, and for a :class:`~calc.units.Measured` with a
    unit, a float that would be taken at its SI value (a motor's '25 um' as 2.5e-05)."""
    if wrong := of_another_kind(q, None, Q_PLAIN):
        raise InputError.single(wrong, field=field)
    number = real_number(q)
    rule = q_broken(math.nan if number is None else number)
    if number is None or rule is not None:
        raise InputError.single(f"{_flaw(q, number)}; {rule}", field=field)
    return number


def q_broken(q: float) -> str | None:
    """The rule that q breaks, for a message; None where 0 < q < 1."""
    if 0.0 < q < 1.0:
        return None
    return (
        "the start-up threshold needs 0 < q < 1 (e.g. 0.99), since continuous slip-slip "
        "only approaches its steady velocity"
    )


def check_direction(direction: str, field: str = "direction") -> Direction:
    """Raise InputError unless direction is 'positive' or 'negative'."""
    return one_of(direction, DIRECTIONS, field)


def check_criterion(criterion: str, field: str = "startup_criterion") -> Criterion:
    """Raise InputError unless criterion is 'paper' or 'exact'."""
    return one_of(criterion, CRITERIA, field)


def check_kappa(mode: Mode, kappa: float, field: str) -> float:
    """Raise InputError unless kappa is admissible for ``mode`` (and for a
    :class:`~calc.units.Measured` with a unit, as :func:`check_q`)."""
    if wrong := of_another_kind(kappa, None, KAPPA_PLAIN):
        raise InputError.single(wrong, field=field)
    number = real_number(kappa)
    rule = kappa_broken(mode, math.nan if number is None else number)
    if number is None or rule is not None:
        raise InputError.single(f"{_flaw(kappa, number)}; {rule}", field=field)
    return number


def kappa_broken(mode: Mode, kappa: float) -> str | None:
    """The rule that ``kappa`` breaks for ``mode``, for a message ('stick-slip modes need
    1e-12 < kappa <= 1'); None where it is admissible."""
    admissible = input_kappa_range(mode)
    if bool(admissible.contains(kappa)):
        return None
    family = "slip-slip" if mode.slip_slip else "stick-slip"
    return f"{family} modes need {admissible.describe()}"


def check_modes(modes: Iterable[Mode | str]) -> tuple[Mode, ...]:
    """The modes as :class:`Mode`, given as such or by their ids ('continuous-slip-slip');
    ValueError for a name that is no mode, as :func:`calc.modes.of_mode`, and for one mode
    given alone (a str, as a Mode is, would be read letter by letter), and for a mode
    given twice (it would be ranked against itself, and the others a rank lower)."""
    if isinstance(modes, str):
        raise ValueError(f"modes is a sequence of modes; for one, give [{str(modes)!r}]")
    chosen = tuple(Mode(mode) for mode in modes)
    for index, mode in enumerate(chosen):
        if mode in chosen[:index]:
            raise ValueError(f"modes names {mode} twice; give each mode once")
    return chosen


def _limits(motor: Motor, rod_acceleration: float, period: float) -> LimitCheck | None:
    """The operating point against the actuator's limits; None where the file sets none:
    no section, ``actuator:`` with nothing under it, or ``actuator: {}`` alike."""
    actuator = motor.actuator
    if actuator is None or (actuator.max_frequency is None and actuator.max_acceleration is None):
        return None
    return LimitCheck(
        frequency_ok=None
        if actuator.max_frequency is None
        else 1.0 / period <= actuator.max_frequency,
        acceleration_ok=None
        if actuator.max_acceleration is None
        else rod_acceleration <= actuator.max_acceleration,
    )


def evaluate(
    motor: Motor,
    *,
    direction: Direction = "positive",
    q: float = DEFAULT_Q,
    startup_criterion: Criterion = "paper",
    stick_slip_kappa: float | None = None,
    slip_slip_kappa: float | None = None,
    modes: Iterable[Mode | str] = MODES,
) -> Evaluation:
    """Evaluate a motor in each mode at its operating point and rank the modes.

    Parameters
    ----------
    motor : Motor
        From :func:`calc.load_motor` or built in Python.
    direction : {"positive", "negative"}
        Direction of travel; negative is the mirror image, gamma -> -gamma.
    q : float
        Start-up threshold of p_q, 0 < q < 1.
    startup_criterion : {"paper", "exact"}
        Mean velocity of a period for p_q: (v_max + v_min)/2 as the paper's criterion
        (60), or displacement/T.
    stick_slip_kappa, slip_slip_kappa : float, optional
        Operating points; default: the motor's ``drive`` section.
    modes : iterable of Mode or str
        Which modes to evaluate and rank, as Mode or by id; default all four.

    Returns
    -------
    Evaluation

    Raises
    ------
    InputError
        For q, kappa, direction or criterion out of range, or a q or kappa with a unit (a
        motor's value, :class:`~calc.units.Measured`).
    ValueError
        For a name in ``modes`` that is no mode, or a mode given twice.
    TypeError
        For a ``motor`` that is no Motor (a path: read it with :func:`calc.load_motor`).
    """
    motor = check_motor(motor)
    direction = check_direction(direction)
    q = check_q(q)
    startup_criterion = check_criterion(startup_criterion)
    chosen = check_modes(modes)
    kappas = {
        False: check_kappa(Mode.DISCRETE_STICK_SLIP, motor.drive.stick_slip_kappa
                           if stick_slip_kappa is None else stick_slip_kappa, "stick_slip_kappa"),
        True: check_kappa(Mode.DISCRETE_SLIP_SLIP, motor.drive.slip_slip_kappa
                          if slip_slip_kappa is None else slip_slip_kappa, "slip_slip_kappa"),
    }  # fmt: skip
    acc = motor.accelerations(direction)
    results = []
    for mode in chosen:
        kappa = kappas[mode.slip_slip]
        a_r = kappa * float(acc.a0_plus)
        ind = indicators(mode, motor.stroke, a_r, acc.ad_plus, acc.ad_minus, q, startup_criterion)
        results.append(
            ModeResult(
                mode=mode,
                kappa=kappa,
                rod_acceleration=a_r,
                period=float(ind.period),
                step=float(ind.step),
                velocity=float(ind.velocity),
                startup_periods=int(ind.startup_periods),
                startup_time=float(ind.startup_time),
                smoothness=float(ind.smoothness),
                limits=_limits(motor, a_r, float(ind.period)),
            )
        )
    ranking = rank(
        {
            "velocity": {r.mode: r.velocity for r in results},
            "startup": {r.mode: r.startup_time for r in results},
            "smoothness": {r.mode: r.smoothness for r in results},
        },
        [r.mode for r in results],
    )
    return Evaluation(
        motor=motor,
        direction=direction,
        q=q,
        startup_criterion=startup_criterion,
        contact_force=motor.normal_force,
        accelerations=acc,
        modes=tuple(results),
        ranking=ranking,
    )


@dataclass(frozen=True)
class Curve:
    """One mode over the kappas where it is valid."""

    mode: Mode
    kappa: NDArray[np.float64]
    rod_acceleration: NDArray[np.float64]
    indicators: Indicators

    def __post_init__(self) -> None:
        """The arrays are made read-only, as frozen as the curve that holds them."""
        for array in self.arrays():
            array.setflags(write=False)

    def arrays(self) -> tuple[NDArray[Any], ...]:
        """kappa, rod_acceleration and the indicators, in that order."""
        return (self.kappa, self.rod_acceleration, *self.indicators)

    def __eq__(self, other: object) -> bool:
        """Same mode and equal arrays, NaN equal to NaN (``==`` of the arrays themselves
        gives an array, which no ``if`` can read)."""
        if not isinstance(other, Curve):
            return NotImplemented
        return self.mode == other.mode and all(
            np.array_equal(a, b, equal_nan=True)
            for a, b in zip(self.arrays(), other.arrays(), strict=True)
        )

    def __setstate__(self, state: dict[str, Any]) -> None:
        """A curve unpickled (from a process pool, by copy.deepcopy) is read-only as the
        one pickled: pickle's default protocol makes its arrays anew, writable, and calls
        no __post_init__."""
        self.__dict__.update(state)
        self.__post_init__()


@dataclass(frozen=True)
class Sweep:
    """The indicators of every mode over a range of kappa (figures 10-12 of the paper)."""

    motor: Motor
    direction: Direction
    q: float
    startup_criterion: Criterion
    curves: tuple[Curve, ...]

    def curve(self, mode: Mode | str) -> Curve:
        """The curve of one mode (:func:`calc.modes.of_mode`)."""
        return of_mode(self.curves, mode)

    def points(self) -> Iterable[dict[str, Any]]:
        """Rows of (kappa, mode, indicators), by kappa then mode, as in the JSON."""
        columns = []
        for curve in self.curves:
            ind = curve.indicators
            columns.append(
                (curve, curve.kappa.tolist(), curve.rod_acceleration.tolist(),
                 ind.period.tolist(), ind.step.tolist(), ind.velocity.tolist(),
                 ind.startup_periods.tolist(), ind.startup_time.tolist(),
                 ind.smoothness.tolist())
            )  # fmt: skip
        rows = []
        for curve, kappa, a_r, period, step, velocity, p, t_up, smooth in columns:
            mode = str(curve.mode)
            for i, k in enumerate(kappa):
                rows.append((k, MODES.index(curve.mode), {
                    "kappa": k, "mode": mode, "rod_acceleration": a_r[i], "period": period[i],
                    "frequency": 1.0 / period[i], "step": step[i], "velocity": velocity[i],
                    "startup_periods": p[i], "startup_time": t_up[i], "smoothness": smooth[i],
                }))  # fmt: skip
        rows.sort(key=lambda row: (row[0], row[1]))
        return (row[2] for row in rows)

    def to_dict(self) -> dict[str, Any]:
        """The JSON contract of `inertia sweep --format json`."""
        return {
            "motor": motor_summary(self.motor),
            "direction": self.direction,
            "q": self.q,
            "startup_criterion": self.startup_criterion,
            "points": list(self.points()),
        }


def _kappa_array(kappas: ArrayLike | Iterator[float]) -> NDArray[np.float64]:
    """The kappas of :func:`sweep` as a flat array of floats; InputError for one that is no
    real number, as :func:`evaluate` says of its kappa (numpy would read the text '2' as
    2.0 and None as nan, left out in silence, and fail on 'abc' and 1+1j with its own
    ValueError and TypeError). A generator or another iterator is read to its end, where
    numpy took it for one object, no number; a set (in no order) or a dict (keys or
    values?), which numpy takes the same way, is refused with what to give, and so is a
    masked array with a kappa masked."""
    if isinstance(kappas, Iterator):
        kappas = list(kappas)
    elif isinstance(kappas, np.ma.MaskedArray) and np.ma.is_masked(kappas):
        raise InputError.single(  # np.asarray drops the mask: the masked would be swept
            "some are masked; give those that are not, kappas.compressed()", field="kappas"
        )
    elif isinstance(kappas, (AbstractSet, Mapping)):
        name = type(kappas).__name__
        such = "sorted(...)" if isinstance(kappas, AbstractSet) else "list(....values())"
        raise InputError.single(
            f"a {name} is not read as kappas; give a list or an array of them, such as {such}",
            field="kappas",
        )
    try:
        given = np.asarray(kappas)
    except ValueError:  # ragged, [0.5, [2.0]]: no array of numbers
        given = np.asarray(kappas, dtype=object)
    measured = _with_a_unit(kappas)  # a Measured, a float, is lost in an array of them
    if measured is not None and (wrong := of_another_kind(measured, None, KAPPA_PLAIN)):
        raise InputError.single(wrong, field="kappas")
    if given.dtype.kind in "iuf":
        return given.astype(float).ravel()
    if not isinstance(kappas, np.ndarray):  # [0.5, 'x'] is read as the texts '0.5' and 'x'
        given = np.asarray(kappas, dtype=object)
    flat = given.ravel().tolist()  # numpy's scalars as Python's, as the caller wrote them
    numbers_read = [real_number(value) for value in flat]
    for value, number in zip(flat, numbers_read, strict=True):
        if number is None:
            raise InputError.single(
                f"{_flaw(value, number)}; a kappa is a real number, such as 2.0",
                field="kappas",
            )
        if number == math.inf and _finite_as_given(value):  # 10**400: not an inf left out
            raise InputError.single(
                f"{_flaw(value, number)}; kappa is at most {exact_number(MAX_KAPPA)}",
                field="kappas",
            )
    return np.array(numbers_read, dtype=float)


def _with_a_unit(values: object) -> Measured | None:
    """The first :class:`~calc.units.Measured` with a unit in ``values``, within its lists
    and tuples (an array holds floats, no Measured), else None. The types are looked at
    first, at C speed: a list of a million floats costs 20 ms, not 150."""
    if isinstance(values, Measured):
        return values if values.unit else None
    if isinstance(values, (list, tuple)):
        kinds = set(map(type, values))
        if not any(issubclass(kind, (Measured, list, tuple)) for kind in kinds):
            return None
        for value in values:
            if isinstance(value, (Measured, list, tuple)):
                found = _with_a_unit(value)
                if found is not None:
                    return found
    return None


def _finite_as_given(value: object) -> bool:
    """Whether ``value`` is a finite number as given, though its float may be inf: an int,
    a Fraction, or a finite Decimal (10**400, Decimal('1e400'))."""
    if isinstance(value, Decimal):
        return value.is_finite()
    return isinstance(value, numbers.Rational)


def sweep(
    motor: Motor,
    kappas: ArrayLike | Iterator[float],
    *,
    direction: Direction = "positive",
    q: float = DEFAULT_Q,
    startup_criterion: Criterion = "paper",
    modes: Sequence[Mode | str] = MODES,
) -> Sweep:
    """The indicators of each mode at every kappa where the mode is valid.

    Stick-slip modes are valid for 0 < kappa <= 1, slip-slip modes for kappa > 1; a kappa
    is left out of the modes it is not valid for. Vectorized: one numpy pass per mode.

    Parameters
    ----------
    motor : Motor
    kappas : array_like
        Rod acceleration factors a_R/a_0^+ [-], from 1e-12 (exclusive) to 1e12; any shape,
        read flat, or an iterator (a generator), read to its end.
    direction, q, startup_criterion
        As for :func:`evaluate`.
    modes : sequence of Mode or str
        Which modes to sweep, as Mode or by id; default all four.

    Returns
    -------
    Sweep

    Raises
    ------
    InputError
        For q, direction or criterion out of range, a kappa that is no real number (text,
        None, a truth value, a complex number, one with a unit), or a finite kappa above
        1e12 or a positive one at most 1e-12.
    ValueError
        For a name in ``modes`` that is no mode, or a mode given twice.
    TypeError
        For a ``motor`` that is no Motor (a path: read it with :func:`calc.load_motor`).
    """
    motor = check_motor(motor)
    direction = check_direction(direction)
    q = check_q(q)
    startup_criterion = check_criterion(startup_criterion)
    chosen = check_modes(modes)
    k = _kappa_array(kappas)
    beyond = k[np.isfinite(k) & (k > MAX_KAPPA)]
    if beyond.size:
        raise InputError.single(
            f"{exact_number(float(beyond.max()))} is out of range; kappa is at most "
            f"{exact_number(MAX_KAPPA)} ({BEYOND_MAX_KAPPA})",
            field="kappas",
        )
    below = k[(k > 0.0) & (k <= MIN_KAPPA)]
    if below.size:
        raise InputError.single(
            f"{exact_number(float(below.min()))} is out of range; a positive kappa is more "
            f"than {exact_number(MIN_KAPPA)} ({BELOW_MIN_KAPPA})",
            field="kappas",
        )
    acc = motor.accelerations(direction)
    curves = []
    for mode in chosen:
        valid = k[kappa_range(mode).contains(k)]
        a_r = valid * float(acc.a0_plus)
        ind = indicators(mode, motor.stroke, a_r, acc.ad_plus, acc.ad_minus, q, startup_criterion)
        curves.append(Curve(mode, valid, a_r, ind))
    return Sweep(motor, direction, q, startup_criterion, tuple(curves))
