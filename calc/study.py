"""Simulations of a motor: one drive signal in detail (`inertia simulate`), and the signal
families compared under a drive-frequency limit (`inertia study`, the question of Part II
of the paper).

The drive signal comes from the motor file's ``drive.signal`` section, overridden by
options (:func:`signal_spec`); :func:`simulate_drive` builds it for a mode and kappa,
simulates it (:mod:`calc.simulation`) and puts it next to the closed form of table 2
when the signal is the ideal one. :func:`study` answers, for one motor and a limit F on
the highest harmonic, which Fourier signal derived from which ideal one (and which
two-sine signal) is fastest, starts quickest and runs smoothest. Results are frozen;
``to_dict`` gives the JSON (SI base units).
"""

from __future__ import annotations

import csv
import dataclasses
import difflib
import io
import math
import numbers
import unicodedata
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from calc.errors import InputError, Problem, describe, did_you_mean, one_of, shortened
from calc.evaluation import (
    DEFAULT_Q,
    ModeResult,
    accelerations_dict,
    check_criterion,
    check_direction,
    check_kappa,
    check_q,
    evaluate,
    motor_summary,
)
from calc.modes import (
    MAX_KAPPA,
    MIN_KAPPA,
    Mode,
    exact_number,
    indicators,
    kappa_text,
    on_its_side,
    outside,
    real_number,
    rounded_toward,
    short_number,
    si_quantity,
)
from calc.motor import (
    CHANGED_IN_PYTHON,
    HARMONICS_RULE,
    LENGTH_RULE,
    MAX_HARMONICS,
    MAX_RATIO,
    MAX_SIGNAL_FREQUENCY,
    MIN_LENGTH,
    MIN_SIGNAL_FREQUENCY,
    SIGNAL_FREQUENCY_RULE,
    SIGNAL_KEYS,
    SIGNAL_TYPES,
    Direction,
    Motor,
    SignalType,
    check_motor,
    given_instead,
    ratio_broken,
)
from calc.signals import (
    MAX_PULLBACK_RATIO,
    DriveSignal,
    fourier_signal,
    ideal_rod_acceleration,
    ideal_signal,
    largest_amplitude_text,
    leaves_the_stroke,
    pullback_signal,
    shortest_pullback,
    two_sine_fit,
    two_sine_shape,
    two_sine_signal,
)
from calc.simulation import (
    MAX_PERIODS,
    Simulation,
    discrete_dwell,
    periodic_motion,
    simulate,
    simulate_startup,
)
from calc.startup import Criterion
from calc.tables import CRITERION_TEXT, other_direction
from calc.units import of_another_kind

MODES: tuple[Mode, ...] = tuple(Mode)
# What the simulator resolves: a two-sine fundamental from 1 uHz to 1 GHz (the motor
# file's bound, calc.motor.MIN/MAX_SIGNAL_FREQUENCY, for options too), a pull-back of at
# most 1000 ideal periods, and at least calc.signals.shortest_pullback (at 1e-15 T the
# slider came out at 5 m/s instead of 0.07)
MAX_PULLBACK_PERIODS = 1e3
# Above this kappa the rod's swing dwarfs the slider's change within a period and double
# precision rounding shows. The largest relative difference of v̄∞, ς∞ and x̄∞ from table 2
# over the motors in motors/, both slip-slip modes and both directions: 1.2e-10 at
# kappa = 1e6, 1e-9 at 1e7, 2.3e-8 at 1e8, 1.3e-7 at 1e9, 7.7e-7 at 1e10, 2.4e-4 at 1e12.
PRECISE_KAPPA = 1e6
# Relative to the values beside it, what is rounding: shown as 0 in tables.
ROUNDING = 1e-12
ROUNDING_NOTE = (  # two lines, within 80 columns as the study's table
    "κ above 1e6: rounding grows with κ; for the bundled motors the simulation",
    "differs from table 2 by up to 1e-9 at κ = 1e7, 1.3e-7 at 1e9 and 2.4e-4 at 1e12",
)
# Option names of the signal parameters, for messages.
OPTIONS = {
    "harmonics": "--harmonics",
    "pullback_time": "--pullback-time",
    "ratio": "--ratio",
    "phase": "--phase",
    "frequency": "--frequency",
    "amplitude": "--amplitude",
}
# What a number given to signal_spec is in, for messages.
OPTION_UNITS = {
    "pullback_time": "seconds, such as 2e-05",
    "ratio": "A_2/A_1, such as 0.5",
    "phase": "radians, such as 3.14159",
    "frequency": "hertz, such as 2000.0",
    "amplitude": "metres, such as 1e-05",
}
# The kind of quantity of each option given as a float (calc.units.KINDS; None: a plain
# number), which a calc.units.Measured given for it must be.
OPTION_KINDS: dict[str, str | None] = {
    "pullback_time": "time",
    "ratio": None,
    "phase": "angle",
    "frequency": "frequency",
    "amplitude": "length",
}


@dataclass(frozen=True)
class SignalSpec:
    """Which drive signal to simulate, and its parameters (SI; None: the default)."""

    kind: SignalType = "ideal"
    harmonics: int | None = None
    pullback_time: float | None = None
    ratio: float | None = None
    phase: float | None = None
    frequency: float | None = None
    amplitude: float | None = None
    origins: dict[str, Problem] = field(default_factory=dict, compare=False)
    """Where each parameter was given: a problem at that place, for messages."""

    def fail(self, key: str, message: str) -> InputError:
        """An error about parameter ``key``, pointing where it was given (an origin's
        message, if any, is added: "its value was changed in Python (Motor.replace)")."""
        where = self.origins.get(key, Problem("", field=OPTIONS.get(key, key)))
        said = f"{message}; {where.message}" if where.message else message
        return InputError([Problem(said, where.file, where.line, where.column, where.field)])


def signal_spec(motor: Motor, kind: str | None = None, **options: float | int | None) -> SignalSpec:
    """The drive signal of the motor file's ``drive.signal``, with options on top.

    An option given for another kind of signal than the one chosen is an error, as is a
    missing number of harmonics or pull-back time.

    Parameters
    ----------
    motor : Motor
    kind : {"ideal", "pullback", "fourier", "two-sine"}, optional
        Overrides the file's type; the file's parameters apply only if it is the same.
    **options
        harmonics, pullback_time [s], ratio, phase [rad], frequency [Hz], amplitude [m].

    Raises
    ------
    InputError
        With the option as the field (``--harmonics``) or the place in the file; also for
        an option that is no number or not a finite one (nan, inf).
    """
    written = motor.drive.signal
    chosen = _checked_kind(kind if kind is not None else (written.type if written else "ideal"))
    values: dict[str, Any] = {}
    origins: dict[str, Problem] = {}
    if written is not None and written.type == chosen:
        document = motor.source.document if motor.source else None
        for key in SIGNAL_KEYS[chosen]:
            value = getattr(written, key)
            if value is not None:
                values[key] = float(value) if key != "harmonics" else int(value)
                path = ("drive", "signal", key)
                name = "drive.signal." + key
                if motor.varies(name):  # the file's place holds another value, or none
                    origins[key] = Problem(CHANGED_IN_PYTHON, field=name)
                elif document:
                    origins[key] = document.problem(path, "")
                else:
                    origins[key] = Problem("", field=name)
    for key, value in options.items():
        if key not in OPTIONS:  # a typo: next() below found no signal with it
            near = difflib.get_close_matches(key, OPTIONS, n=1)
            hint = f"did you mean {near[0]!r}? " if near else ""
            raise TypeError(
                f"signal_spec() got an unexpected keyword argument {key!r}; {hint}"
                f"the options are {', '.join(OPTIONS)}"
            )
        if value is None:
            continue
        values[key] = _option_value(key, value, chosen)
        origins[key] = Problem("", field=OPTIONS[key])
    return _checked(motor, SignalSpec(chosen, origins=origins, **values))


def _option_value(key: str, value: object, kind: str) -> Any:
    """The option ``key`` of a signal of ``kind``, given as ``value``: a whole number of
    harmonics, or a finite float; InputError naming the option if it is none, or if it
    belongs to another kind of signal."""
    if key == "harmonics":
        value = check_count(value, OPTIONS[key], 1, MAX_HARMONICS, HARMONICS_RULE)
    elif (number := real_number(value)) is None:
        raise InputError.single(f"{shortened(repr(value))} is not a number", field=OPTIONS[key])
    elif wrong := of_another_kind(value, OPTION_KINDS[key], f"give {OPTION_UNITS[key]}"):
        raise InputError.single(wrong, field=OPTIONS[key])
    elif not math.isfinite(number):  # a nan pull-back or phase failed deep in the simulation
        raise InputError.single(
            f"{number} is not a finite number; give one in {OPTION_UNITS[key]}",
            field=OPTIONS[key],
        )
    else:
        value = number
    if key not in SIGNAL_KEYS[kind]:
        owner = next(t for t, keys in SIGNAL_KEYS.items() if key in keys)
        raise InputError.single(
            f"applies to the {owner} signal, not to {kind}; add --signal {owner}",
            field=OPTIONS[key],
        )
    return value


def _checked_kind(kind: str) -> SignalType:
    """``kind`` if it is a type of signal; else InputError."""
    return one_of(kind, SIGNAL_TYPES, "--signal")


def check_signal(motor: Motor, spec: SignalSpec) -> SignalSpec:
    """``spec`` checked as :func:`signal_spec` checks its options, for one built by hand
    (``SignalSpec("fourier", harmonics=5)``): InputError, naming the option, for a type
    that is none, a parameter of another type or out of range, or one the type needs
    and lacks. A spec of :func:`signal_spec` comes back as it is. A TypeError for
    ``spec`` that is no SignalSpec, which says how to make one (a type's name or a dict
    of options failed at its first attribute read, an AttributeError that named neither)."""
    if not isinstance(spec, SignalSpec):
        kind = shortened(repr(spec)) if isinstance(spec, str) else "'fourier'"
        raise TypeError(
            f"signal: expected a calc.study.SignalSpec, not {given_instead(spec)}; make one "
            f"with calc.study.signal_spec(motor, {kind}), its options as keywords "
            "(harmonics=5)"
        )
    kind = _checked_kind(spec.kind)
    values = {key: getattr(spec, key) for key in OPTIONS if getattr(spec, key) is not None}
    checked = {key: _option_value(key, value, kind) for key, value in values.items()}
    return _checked(motor, dataclasses.replace(spec, **checked))


def _checked(motor: Motor, spec: SignalSpec) -> SignalSpec:
    """``spec`` if the type has what it needs and its parameters are within range (the
    amplitude within the stroke); else InputError, at the place a parameter was given."""
    if spec.kind == "fourier" and spec.harmonics is None:
        raise InputError.single(
            "the fourier signal needs the number of harmonics, e.g. --harmonics 5",
            field="--harmonics",
        )
    if spec.kind == "pullback" and spec.pullback_time is None:
        raise InputError.single(
            "the pullback signal needs the pull-back time, e.g. --pullback-time 20us",
            field="--pullback-time",
        )
    if spec.ratio is not None and (rule := ratio_broken(spec.ratio)) is not None:
        raise spec.fail("ratio", f"{on_its_side(spec.ratio, MAX_RATIO)} is out of range: {rule}")
    if spec.frequency is not None and not (
        MIN_SIGNAL_FREQUENCY <= spec.frequency <= MAX_SIGNAL_FREQUENCY
    ):
        raise spec.fail(
            "frequency",
            f"{outside(spec.frequency, MIN_SIGNAL_FREQUENCY, MAX_SIGNAL_FREQUENCY)} Hz is out "
            f"of range: {SIGNAL_FREQUENCY_RULE}",
        )
    if spec.amplitude is not None and spec.amplitude < MIN_LENGTH:
        raise spec.fail(
            "amplitude",
            f"{on_its_side(spec.amplitude, MIN_LENGTH)} m is out of range: {LENGTH_RULE}",
        )
    # A signal within 0..x_R,max has a fundamental of amplitude at most 2/pi x_R,max; far
    # above the stroke, sampling the signal overflowed (1e300 m took all the memory).
    if spec.amplitude is not None and spec.amplitude > float(motor.stroke):
        fits = two_sine_fit(float(motor.stroke), spec.ratio, spec.phase)
        raise spec.fail(
            "amplitude",
            f"the two-sine signal leaves the stroke: A_1 = {short_number(spec.amplitude * 1e6)} "
            f"µm is more than the stroke of {short_number(float(motor.stroke) * 1e6)} µm; the "
            f"largest A_1 that fits is {largest_amplitude_text(fits)} µm",
        )
    return spec


def drive_signal(
    motor: Motor, mode: Mode, kappa: float, spec: SignalSpec, direction: Direction = "positive"
) -> DriveSignal:
    """The drive signal of ``spec`` for ``mode`` at ``kappa`` (a_R = kappa a_0^+).

    The ideal, pull-back and Fourier signals derive from the mode's ideal signal; the
    two-sine signal takes the mode's period unless it has a frequency of its own.

    Raises
    ------
    InputError
        If a two-sine signal with its amplitude leaves the stroke.
    """
    acc = motor.accelerations(direction)
    stroke, a_r = float(motor.stroke), kappa * float(acc.a0_plus)
    ad_plus, ad_minus = float(acc.ad_plus), float(acc.ad_minus)
    ideal = ideal_signal(mode, stroke, a_r, ad_plus, ad_minus)
    if spec.kind == "ideal":
        return ideal
    if spec.kind == "fourier":
        assert spec.harmonics is not None
        return fourier_signal(ideal, spec.harmonics, stroke)
    if spec.kind == "pullback":
        assert spec.pullback_time is not None
        if spec.pullback_time > MAX_PULLBACK_PERIODS * ideal.period:
            raise spec.fail(
                "pullback_time",
                f"{short_number(spec.pullback_time)} s is out of range for {mode.label} at "
                f"kappa = {kappa_text(kappa)}: the pull-back is simulated up to "
                f"{short_number(MAX_PULLBACK_PERIODS)} times the ideal period "
                f"T = {short_number(ideal.period, 4)} s",
            )
        shortest = shortest_pullback(stroke, a_r)
        if spec.pullback_time < shortest:
            least = short_number(rounded_toward(shortest, 3, "up"))  # long enough itself
            raise spec.fail(
                "pullback_time",
                f"{short_number(spec.pullback_time)} s is too short for {mode.label} at kappa = "
                f"{kappa_text(kappa)}: the rod would brake at more than "
                f"{short_number(MAX_PULLBACK_RATIO)} times a_R, beyond what the simulation "
                f"resolves; give at least {least} s, or the ideal signal for an "
                "instantaneous pull-back",
            )
        try:
            dwell = (
                0.0
                if mode.continuous
                else discrete_dwell(mode, stroke, a_r, spec.pullback_time, acc)
            )
        except RuntimeError:  # seen only far beyond PRECISE_KAPPA, where rounding rules
            raise spec.fail(
                "pullback_time",
                f"after a pull-back of {short_number(spec.pullback_time)} s the simulated "
                f"slider of {mode.label} does not come to rest at kappa = {kappa_text(kappa)}, "
                "where double precision no longer resolves the motion; give a smaller kappa "
                "or a longer pull-back",
            ) from None
        return pullback_signal(mode, stroke, a_r, spec.pullback_time, dwell)
    try:
        return two_sine_signal(
            stroke,
            spec.frequency if spec.frequency is not None else 1.0 / ideal.period,
            *two_sine_shape(spec.ratio, spec.phase),
            spec.amplitude,
            mode,
        )
    except ValueError as exc:  # only with an amplitude of its own
        raise spec.fail("amplitude", leaves_the_stroke(exc)) from None


@dataclass(frozen=True)
class SimulationReport:
    """A motor driven with one signal in one mode: the simulation and the closed form."""

    motor: Motor
    mode: Mode
    kappa: float
    direction: Direction
    q: float
    startup_criterion: Criterion
    spec: SignalSpec
    simulation: Simulation
    closed_form: ModeResult | None
    """Table 2 for the ideal signal; None for the others."""

    @property
    def signal(self) -> DriveSignal:
        return self.simulation.signal

    @property
    def kappa_applies(self) -> bool:
        """Whether kappa shapes the signal: its a_R, or a two-sine's period; not for a
        two-sine of a frequency of its own."""
        return not (self.spec.kind == "two-sine" and self.spec.frequency is not None)

    def operating_point(self) -> str:
        """'continuous slip-slip, κ = 4, positive direction', κ where it applies."""
        kappa = f", κ = {kappa_text(self.kappa)}" if self.kappa_applies else ""
        return f"{self.mode.label}{kappa}, {self.direction} direction"

    def periods(self) -> list[dict[str, Any]]:
        """The shown periods: index, mean velocity (displacement/T), extremes, sticking."""
        sim, count = self.simulation, self.simulation.shown_periods
        columns = (sim.mean_velocity, sim.stats.v_min, sim.stats.v_max, sim.stick_fraction)
        return [
            {"index": i + 1, "mean_velocity": m, "v_min": lo, "v_max": hi, "stick_fraction": s}
            for i, (m, lo, hi, s) in enumerate(
                zip(*(c[:count].tolist() for c in columns), strict=True)
            )
        ]

    def to_dict(self) -> dict[str, Any]:
        """The JSON of `inertia simulate --format json`."""
        sim = self.simulation
        steady = sim.steady
        return {
            "motor": motor_summary(self.motor),
            "mode": str(self.mode),
            "kappa": self.kappa if self.kappa_applies else None,
            "direction": self.direction,
            "q": self.q,
            "startup_criterion": self.startup_criterion,
            "accelerations": accelerations_dict(self.motor.accelerations(self.direction)),
            "signal": self.signal.describe(),
            "periods": self.periods(),
            "velocity": sim.velocity,
            "startup_periods": sim.startup_periods(self.startup_criterion),
            "startup_time": sim.startup_time(self.startup_criterion),
            "smoothness": sim.smoothness,
            "closed_form": self.closed_form.to_dict() if self.closed_form else None,
            "period": sim.period,
            "step": sim.step,
            "steady": {
                "v_min": steady.v_min,
                "v_max": steady.v_max,
                "stick_fraction": steady.stick_fraction,
            },
            "startup": {
                c: {"periods": sim.startup_periods(c), "time": sim.startup_time(c)}
                for c in ("paper", "exact")
            },
            "converged_period": sim.converged_period,
            "simulated_periods": sim.simulated_periods,
            "observed_mode": _mode_name(sim.observed_mode),
        }


def check_max_frequency(value: float, field: str = "max_frequency") -> float:
    """Raise InputError unless ``value`` [Hz] is a frequency limit the study simulates:
    its two-sine fundamental, half of it, within MIN_SIGNAL_FREQUENCY ..
    MAX_SIGNAL_FREQUENCY; the limit as a float."""
    number = real_number(value)  # a float: a float32 would carry its 7 digits into every period
    if number is None:
        raise InputError.single(
            f"{shortened(repr(value))} is not a number; give the limit in Hz, e.g. 5000.0",
            field=field,
        )
    wrong = of_another_kind(value, "frequency", "")
    if wrong is not None:  # study(motor, motor.actuator.max_acceleration)
        raise InputError.single(wrong, field=field)
    value = number
    if math.isnan(value) or value <= 0.0:
        raise InputError.single(f"{short_number(value)} Hz: must be positive", field=field)
    if math.isinf(value):
        raise InputError.single("inf Hz: must be finite", field=field)
    if not 2 * MIN_SIGNAL_FREQUENCY <= value <= MAX_SIGNAL_FREQUENCY:
        raise InputError.single(
            f"{outside(value, 2 * MIN_SIGNAL_FREQUENCY, MAX_SIGNAL_FREQUENCY)} Hz is out of range: "
            "the signals are simulated for limits "
            f"from {short_number(2 * MIN_SIGNAL_FREQUENCY)} Hz to "
            f"{short_number(MAX_SIGNAL_FREQUENCY)} Hz",
            field=field,
        )
    return value


def check_count(value: object, field: str, least: int, most: int, rule: str) -> int:
    """Raise InputError unless ``value`` is a whole number from ``least`` to ``most``;
    ``rule`` says so in the message ('at least 1 and at most 100 harmonics')."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        flaw = "is not a whole number"
    elif least <= int(value) <= most:
        return int(value)
    else:
        flaw = "is out of range"
    raise InputError.single(f"{shortened(repr(value))} {flaw}; {rule}", field=field)


def check_kappa_applies(spec: SignalSpec, field: str) -> None:
    """Raise InputError (at ``field``) for a kappa given with a two-sine signal of a
    frequency of its own, on which it has no effect: the mode's kappa sets the period of
    the others, or their a_R."""
    if spec.kind != "two-sine" or spec.frequency is None:
        return
    origin = spec.origins.get("frequency", Problem("", field=OPTIONS["frequency"]))
    if origin.line is not None:
        where = f"{origin.field} at line {origin.line}"
    else:
        where = origin.field or OPTIONS["frequency"]
    raise InputError.single(
        f"has no effect on a two-sine signal with a frequency of its own ({where}); "
        "leave it out, or leave out the frequency to have kappa set the period",
        field=field,
    )


def simulate_drive(
    motor: Motor,
    mode: Mode | str,
    *,
    kappa: float | None = None,
    signal: SignalSpec | None = None,
    direction: Direction = "positive",
    q: float = DEFAULT_Q,
    startup_criterion: Criterion = "paper",
    periods: int | None = None,
    progress: Callable[[int, float], None] | None = None,
) -> SimulationReport:
    """Simulate ``motor`` in ``mode`` driven with ``signal`` (default: the file's).

    Parameters
    ----------
    motor : Motor
    mode : Mode or str
    kappa : float, optional
        a_R / a_0^+ of the mode's ideal signal; default: the file's operating point. An
        InputError with a two-sine signal of a frequency of its own, which it would not
        change (the report's ``kappa`` is then the file's, unused).
    signal : SignalSpec, optional
        From :func:`signal_spec` (one built by hand is checked as it checks its options:
        :func:`check_signal`); default: the motor file's ``drive.signal``.
    direction, q, startup_criterion
        As for :func:`calc.evaluation.evaluate`.
    periods : int, optional
        Periods shown, 1 to :data:`calc.simulation.MAX_PERIODS` (simulation goes on until
        converged in any case).
    progress : callable, optional
        As for :func:`calc.simulation.simulate`.

    Returns
    -------
    SimulationReport

    Raises
    ------
    InputError
        For kappa, q, direction, criterion or periods out of range, or a signal that is
        not valid.
    ValueError
        For a mode name that is no mode.
    TypeError
        For a ``motor`` that is no Motor (a path: read it with :func:`calc.load_motor`),
        or a ``signal`` that is no SignalSpec (a type's name: :func:`signal_spec`).

    Examples
    --------
    >>> from calc.motorfile import load_motor
    >>> report = simulate_drive(load_motor("motors/hunstig2013.yaml"), "discrete-stick-slip")
    >>> round(report.simulation.velocity * 1e3, 4), round(report.closed_form.velocity * 1e3, 4)
    (39.3681, 39.3681)
    """
    motor = check_motor(motor)
    mode = Mode(mode)
    direction = check_direction(direction)
    q = check_q(q)
    startup_criterion = check_criterion(startup_criterion)
    given = kappa is not None
    kappa = check_kappa(mode, motor.drive.kappa(mode) if kappa is None else kappa, "kappa")
    if periods is not None:
        periods = check_count(
            periods, "periods", 1, MAX_PERIODS, f"at least 1 and at most {MAX_PERIODS:,} periods"
        )
    spec = check_signal(motor, signal) if signal is not None else signal_spec(motor)
    if given:
        check_kappa_applies(spec, "kappa")
    result = simulate(
        drive_signal(motor, mode, kappa, spec, direction),
        motor.accelerations(direction),
        q=q,
        periods=periods,
        progress=progress,
    )
    closed = None
    if spec.kind == "ideal":
        closed = evaluate(
            motor,
            direction=direction,
            q=q,
            startup_criterion=startup_criterion,
            modes=[mode],
            **{"slip_slip_kappa" if mode.slip_slip else "stick_slip_kappa": kappa},
        ).mode(mode)
    return SimulationReport(
        motor, mode, kappa, direction, q, startup_criterion, spec, result, closed
    )


# -- the study ------------------------------------------------------------------------


@dataclass(frozen=True)
class Candidate:
    """One band-limited drive signal of the study and what it achieves (SI)."""

    signal: str
    """'fourier' or 'two-sine'."""
    mode: Mode | None
    """The ideal signal a Fourier series derives from; None for the two-sine signal."""
    harmonics: int
    frequency: float
    """Fundamental frequency 1/T [Hz]; the highest harmonic is at harmonics/T."""
    kappa: float | None
    """a_R/a_0^+ of the ideal signal of the same period."""
    velocity: float
    startup_periods: int | None
    startup_time: float | None
    smoothness: float
    stick_fraction: float
    observed_mode: Mode | None
    """None where the slider gets nowhere (:attr:`Simulation.observed_mode`)."""
    ideal_velocity: float | None
    """v̄∞ of that ideal signal (table 2), the bound a band limit costs against."""
    ratio: float | None = None
    phase: float | None = None
    highest_frequency: float | None = None
    """The highest harmonic [Hz], the limit it was designed to; None: harmonics/T."""
    simulated_periods: int | None = None
    """The periods simulated from rest, up to the start-up
    (:func:`calc.simulation.simulate_startup`): a start-up they do not reach is longer."""

    @property
    def label(self) -> str:
        """'Fourier series of continuous slip-slip, N = 2' or 'two-sine'."""
        if self.mode is None:
            return f"two-sine at {short_number(self.frequency)} Hz"
        return f"Fourier series of {self.mode.label}, N = {self.harmonics}"

    def to_dict(self) -> dict[str, Any]:
        entry: dict[str, Any] = {
            "signal": self.signal,
            "mode": str(self.mode) if self.mode else None,
            "harmonics": self.harmonics,
            "frequency": self.frequency,
            "highest_frequency": self.harmonics * self.frequency
            if self.highest_frequency is None
            else self.highest_frequency,
            "kappa": self.kappa,
            "velocity": self.velocity,
            "startup_periods": self.startup_periods,
            "startup_time": self.startup_time,
            "smoothness": self.smoothness,
            "stick_fraction": self.stick_fraction,
            "observed_mode": _mode_name(self.observed_mode),
            "ideal_velocity": self.ideal_velocity,
        }
        if self.signal == "two-sine":
            entry.update(ratio=self.ratio, phase=self.phase)
        return entry


# Candidates closer than this (relative) tie; the next criterion decides.
TIE = 1e-9
CRITERIA = ("velocity", "startup", "smoothness")


def _key(candidate: Candidate, criterion: str) -> float:
    if criterion == "velocity":
        return candidate.velocity
    if criterion == "smoothness":
        return candidate.smoothness
    return -(candidate.startup_time if candidate.startup_time is not None else math.inf)


def best(candidates: Sequence[Candidate], criterion: str) -> Candidate | None:
    """The best candidate by ``criterion`` (velocity, startup, smoothness) among those that
    drive the slider forward; ties (1e-9 relative) go to the next criteria in turn.

    Raises
    ------
    InputError
        For a criterion that is none of these (a misspelt one ranked by start-up time).
    """
    if criterion not in CRITERIA:
        raise InputError.single(
            f"{describe(criterion)} is not one of {', '.join(CRITERIA)}"
            f"{did_you_mean(criterion, CRITERIA)}",
            field="criterion",
        )
    moving = [c for c in candidates if c.velocity > 0.0]
    order = [criterion] + [c for c in CRITERIA if c != criterion]
    for name in order:
        if len(moving) <= 1:
            break
        top = max(_key(c, name) for c in moving)
        margin = TIE * abs(top) if math.isfinite(top) else 0.0
        moving = [c for c in moving if _key(c, name) >= top - margin]
    return moving[0] if moving else None


@dataclass(frozen=True)
class Study:
    """The signal families of one motor under a limit F on the highest harmonic."""

    motor: Motor
    max_frequency: float
    direction: Direction
    q: float
    startup_criterion: Criterion
    fourier: tuple[Candidate, ...]
    """Every mode's Fourier signal for N = 1, 2, ... harmonics at fundamental F/N."""
    two_sine: Candidate | None
    """The two-sine signal at F/2 with the ratio and phase that give the most velocity."""

    @property
    def candidates(self) -> tuple[Candidate, ...]:
        return self.fourier + ((self.two_sine,) if self.two_sine else ())

    def best(self, criterion: str = "velocity") -> Candidate | None:
        return best(self.candidates, criterion)

    def of(self, mode: Mode | str) -> tuple[Candidate, ...]:
        """The Fourier candidates of ``mode`` (a Mode or its name, as the JSON writes it)."""
        mode = Mode(mode)  # a name, which 'is' below finds in no candidate
        return tuple(c for c in self.fourier if c.mode is mode)

    def to_dict(self) -> dict[str, Any]:
        """The JSON of `inertia study --format json`."""
        index = {id(c): i for i, c in enumerate(self.candidates)}
        winners = {}
        for criterion in CRITERIA:
            found = self.best(criterion)
            winners[criterion] = None if found is None else index[id(found)]
        return {
            "motor": motor_summary(self.motor),
            "max_frequency": self.max_frequency,
            "direction": self.direction,
            "q": self.q,
            "startup_criterion": self.startup_criterion,
            "candidates": [c.to_dict() for c in self.candidates],
            "best": winners,
        }


def _candidate(
    drive: DriveSignal,
    acc: Any,
    q: float,
    criterion: Criterion,
    max_frequency: float,
    **known: Any,
) -> Candidate:
    # figures only, to the start-up: no trajectory, nor the periods after p_q
    result = simulate_startup(drive, acc, q=q, criterion=criterion)
    harmonics = round(drive.highest_frequency * drive.period)
    # F/N and F as designed: 1/T of a period N/F is F/N only to rounding, and N times
    # it came out above F (2 kHz, N = 5: 2000.0000000000002 Hz)
    return Candidate(
        harmonics=harmonics,
        frequency=max_frequency / harmonics,
        highest_frequency=max_frequency,
        simulated_periods=result.simulated_periods,
        velocity=result.velocity,
        startup_periods=result.startup_periods(criterion),
        startup_time=result.startup_time(criterion),
        smoothness=result.smoothness,
        stick_fraction=result.steady.stick_fraction,
        observed_mode=result.observed_mode,
        **known,
    )


# The two-sine search: the grid that locates the best region, and the ratios the search
# keeps to. At A_2/A_1 = 100 the signal is within 1 % of the sine at F, which is the
# Fourier candidate N = 1; at 1e-3, of the sine at F/2, which is slower (a quarter of
# the acceleration for the same stroke).
TWO_SINE_RATIOS = (0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 1.0, 1.5, 3.0, 10.0)
TWO_SINE_PHASES = 16
TWO_SINE_RATIO_RANGE = (1e-3, 100.0)
# Nelder-Mead stops where the simplex is this small in (atan(ratio), phase) [rad] and
# v̄∞ differs over it by this much relative. Against a denser search over the bundled
# motors, both directions and 300 Hz to 50 kHz (benchmarks/two_sine_search.py): short
# by at most 6.3e-10 of v̄∞ (the table shows 6 digits) but where it found the other of
# two maxima; a compass search along the axes fell short by up to 2 %.
TWO_SINE_XATOL = 1e-6
TWO_SINE_FATOL = 1e-12


def best_two_sine(
    stroke: float,
    frequency: float,
    accelerations: Any,
    ratios: Iterable[float] = TWO_SINE_RATIOS,
    phases: int = TWO_SINE_PHASES,
) -> tuple[float, float, float]:
    """The amplitude ratio and phase of the fastest two-sine signal at ``frequency``.

    A grid of ``ratios`` x ``phases`` (over 0..360 deg) locates the best region, and
    Nelder-Mead (:func:`scipy.optimize.minimize`) refines it, then once more from where it
    stopped with a fresh simplex (Nelder-Mead can stop short on a narrow ridge, and v̄∞
    has diagonal ridges in ratio and phase). It searches in atan(ratio), so that ratios
    are kept within :data:`TWO_SINE_RATIO_RANGE` without a penalty. v̄∞ of each signal
    is its exact steady state (:func:`calc.simulation.periodic_motion`). The search is
    local: where v̄∞ has several maxima, it finds the one the grid points to.

    Returns
    -------
    (ratio, phase [rad], v̄∞ [m/s])
    """
    from scipy.optimize import minimize  # type: ignore[import-untyped]

    known: dict[tuple[float, float], float] = {}

    def ratio_at(angle: float) -> float:
        """tan(angle), within the range: tan(atan(100)) is 100.00000000000101."""
        return min(max(math.tan(angle), TWO_SINE_RATIO_RANGE[0]), TWO_SINE_RATIO_RANGE[1])

    def loss(point: Sequence[float]) -> float:
        """-v̄∞ of the signal at (atan(ratio), phase)."""
        key = float(point[0]), float(point[1])
        if key not in known:
            signal = two_sine_signal(stroke, frequency, ratio_at(key[0]), key[1])
            known[key] = -periodic_motion(signal, accelerations).velocity
        return known[key]

    low, high = (math.atan(r) for r in TWO_SINE_RATIO_RANGE)
    grid = [(math.atan(r), 2.0 * math.pi * k / phases) for r in ratios for k in range(phases)]
    point = min(grid, key=loss)
    for step in ((0.04, math.pi / phases), (0.01, 0.02)):
        angle, phase = point
        side = step[0] if angle + step[0] <= high else -step[0]  # the simplex within the range
        result = minimize(
            loss,
            point,
            method="Nelder-Mead",
            bounds=[(low, high), (None, None)],
            options={
                "initial_simplex": [point, (angle + side, phase), (angle, phase + step[1])],
                "xatol": TWO_SINE_XATOL,
                "fatol": TWO_SINE_FATOL * abs(loss(point)),
                "maxfev": 2000,
            },
        )
        point = float(result.x[0]), float(result.x[1])
    angle, phase = point
    return ratio_at(angle), math.remainder(phase, 2.0 * math.pi), -loss(point)


def study(
    motor: Motor,
    max_frequency: float,
    *,
    direction: Direction = "positive",
    q: float = DEFAULT_Q,
    startup_criterion: Criterion = "paper",
    max_harmonics: int = 10,
    two_sine: bool = True,
    progress: Callable[[str], None] | None = None,
) -> Study:
    """Compare band-limited drive signals of a motor whose drive frequency is limited.

    For N = 1..``max_harmonics`` harmonics the highest one may reach F, so the
    fundamental is F/N and the period N/F. For each mode, the Fourier series (N terms)
    of the mode's ideal signal of that period is simulated; the mode has such a signal
    where the kappa that gives that period lies in its range (table 2, inverted by
    :func:`calc.signals.ideal_rod_acceleration`), so each mode covers a range of N. The
    two-sine signal at F/2 is searched for the ratio and phase of highest velocity.

    Parameters
    ----------
    motor : Motor
    max_frequency : float
        F [Hz]: no harmonic above it; from 2e-6 Hz to 1e9 Hz.
    direction, q, startup_criterion
        As for :func:`calc.evaluation.evaluate`.
    max_harmonics : int
        The most harmonics tried, 1 to 100.
    two_sine : bool
        Include the two-sine search.
    progress : callable, optional
        Called with what is simulated next: 'discrete stick-slip, 3 of 10 harmonics',
        'the two-sine search'.

    Returns
    -------
    Study

    Raises
    ------
    InputError
        For max_frequency, max_harmonics, q, direction or criterion out of range, or a
        two_sine that is no truth value.
    TypeError
        For a ``motor`` that is no Motor (a path: read it with :func:`calc.load_motor`).
    """
    motor = check_motor(motor)
    direction = check_direction(direction)
    q = check_q(q)
    startup_criterion = check_criterion(startup_criterion)
    max_frequency = check_max_frequency(max_frequency)
    if not isinstance(two_sine, (bool, np.bool_)):  # "no" and "false" are true
        raise InputError.single(
            f"{shortened(repr(two_sine))} is not a truth value; give True or False",
            field="two_sine",
        )
    max_harmonics = check_count(
        max_harmonics, "max_harmonics", 1, MAX_HARMONICS,
        f"at least 1 and at most {MAX_HARMONICS} harmonics",
    )  # fmt: skip
    acc = motor.accelerations(direction)
    a0p, adp, adm = float(acc.a0_plus), float(acc.ad_plus), float(acc.ad_minus)
    stroke = float(motor.stroke)
    found = []
    for mode in MODES:
        for n in range(1, max_harmonics + 1):
            period = n / max_frequency
            a_r = ideal_rod_acceleration(mode, period, stroke, a0p, adp, adm)
            if math.isnan(a_r) or not MIN_KAPPA < a_r / a0p <= MAX_KAPPA:
                continue  # not this mode at this period, or beyond the kappa the tool takes
            if progress is not None:
                progress(f"{mode.label}, {n} of {max_harmonics} harmonics")
            ideal = ideal_signal(mode, stroke, a_r, adp, adm)
            bound = float(indicators(mode, stroke, a_r, adp, adm).velocity)
            signal = fourier_signal(ideal, n, stroke)
            found.append(
                _candidate(
                    signal,
                    acc,
                    q,
                    startup_criterion,
                    signal="fourier",
                    mode=mode,
                    kappa=a_r / a0p,
                    ideal_velocity=bound,
                    max_frequency=max_frequency,
                )
            )
    pair = None
    if two_sine:
        if progress is not None:
            progress("the two-sine search")
        f1 = 0.5 * max_frequency
        ratio, phase, _ = best_two_sine(stroke, f1, acc)
        pair = _candidate(
            two_sine_signal(stroke, f1, ratio, phase),
            acc,
            q,
            startup_criterion,
            signal="two-sine",
            mode=None,
            kappa=None,
            ideal_velocity=None,
            ratio=ratio,
            phase=phase,
            max_frequency=max_frequency,
        )
    return Study(motor, max_frequency, direction, q, startup_criterion, tuple(found), pair)


# -- text renderings ------------------------------------------------------------------

TIMESERIES_COLUMNS = (
    "time",
    "period",
    "rod_position",
    "rod_velocity",
    "rod_acceleration",
    "slider_position",
    "slider_velocity",
    "slider_acceleration",
    "stuck",
)
STUDY_COLUMNS = (
    "signal",
    "mode",
    "harmonics",
    "frequency",
    "highest_frequency",
    "kappa",
    "velocity",
    "startup_periods",
    "startup_time",
    "smoothness",
    "stick_fraction",
    "observed_mode",
    "ideal_velocity",
    "ratio",
    "phase",
)


def _mode_name(mode: Mode | None) -> str | None:
    return None if mode is None else str(mode)


def _mode_label(mode: Mode | None) -> str:
    return "none: it gets nowhere" if mode is None else mode.label


def _number(value: float | None, scale: float = 1.0) -> str:
    from calc.templating import significant

    return "-" if value is None else significant(value * scale)


def _smoothness(value: float) -> str:
    """ς∞ as the modes table and the datasheet write it: 1.6, 4.9, a large one in full."""
    from calc.templating import significant

    return significant(value, trim=True)


def _extremes(low: float, high: float, scale: float) -> str:
    """'v_min … v_max' as shown: an extreme within rounding of 0 beside the other (a
    slider at rest to rounding, 1.4e-17 m/s beside 0.055 m/s) is shown as 0; JSON keeps
    it."""
    tiny = ROUNDING * max(abs(low), abs(high))
    low, high = (0.0 if abs(v) < tiny else v for v in (low, high))
    return f"{_number(low, scale)} … {_number(high, scale)}"


def _percent(fraction: float) -> str:
    """A fraction of a period in per cent as shown: within rounding of 0 (a stop an ulp
    of T before the period ends, 2e-16 of T) it is 0; short of 1 by more than rounding,
    with the digits that tell it from 100 (a slip of 7e-6 of T is 99.999, not '100');
    JSON keeps it."""
    fraction = 0.0 if fraction < ROUNDING else fraction
    digits = 4
    text = f"{100 * fraction:.{digits}g}"
    while text == "100" and 1.0 - fraction >= ROUNDING:
        digits += 1
        text = f"{100 * fraction:.{digits}g}"
    return text


def _rich_table(titles: Sequence[str], rows: Iterable[Sequence[str]]) -> str:
    from rich import box
    from rich.console import Console
    from rich.table import Table
    from rich.text import Text

    table = Table(box=box.SIMPLE_HEAD, pad_edge=False)
    for i, title in enumerate(titles):
        table.add_column(Text(title), justify="left" if i == 0 else "right", no_wrap=True)
    for row in rows:
        table.add_row(*(Text(cell) for cell in row))
    buffer = io.StringIO()
    Console(file=buffer, width=200, color_system=None, legacy_windows=False).print(table)
    return "\n".join(line.rstrip() for line in buffer.getvalue().splitlines()).strip("\n")


def describe_signal(signal: DriveSignal) -> str:
    """'fourier signal, 5 harmonics': a signal in words."""
    p = signal.parameters
    text = f"{signal.kind} signal"
    if signal.kind == "fourier":
        text += f", {p['harmonics']} harmonic{'s' if p['harmonics'] > 1 else ''}"
    elif signal.kind == "pullback":
        text += (
            f", pull-back in {si_quantity(p['pullback_time'], 's')} at "
            f"±{short_number(p['pullback_acceleration'], 4)} m/s²"
        )  # in the unit that reads 1-999, as T in the plot's title: 49.45 ms, not 4.945e4 µs
        if p["dwell"]:
            text += f", rest {si_quantity(p['dwell'], 's')}"
    elif signal.kind == "two-sine":
        text += (
            f", A_1 = {si_quantity(p['amplitude'], 'm')}, A_2/A_1 = "
            f"{short_number(p['ratio'], 4)}, φ = {short_number(math.degrees(p['phase']), 4)}°"
        )
    return text


def _indicator_rows(report: SimulationReport) -> list[list[str]]:
    """(title, simulated[, table 2]) rows of the simulate table."""
    sim, steady = report.simulation, report.simulation.steady
    q, criterion = exact_number(report.q), report.startup_criterion
    rows = [
        ["v̄∞ [mm/s]", _number(sim.velocity, 1e3)],
        ["x̄∞ [µm]", _number(sim.step, 1e6)],
        ["v_min … v_max [mm/s]", _extremes(steady.v_min, steady.v_max, 1e3)],
        [f"p_{q} (paper)", _startup(sim, "paper")],
        [f"p_{q} (exact)", _startup(sim, "exact")],
        [f"T·p_{q} [µs] ({criterion})", _startup(sim, criterion, 1e6)],
        ["ς∞", _smoothness(sim.smoothness)],
        ["stuck [% of T]", _percent(steady.stick_fraction)],
        ["mode observed", _mode_label(sim.observed_mode)],
    ]
    closed = report.closed_form
    if closed is not None:
        table = [
            _number(closed.velocity, 1e3),
            _number(closed.step, 1e6),
            "-",
            str(closed.startup_periods) if criterion == "paper" else "-",
            str(closed.startup_periods) if criterion == "exact" else "-",
            _number(closed.startup_time, 1e6),
            _smoothness(closed.smoothness),
            "-",
            closed.mode.label,
        ]
        for row, value in zip(rows, table, strict=True):
            row.append(value)
    return rows


def _startup_cells(candidate: Candidate) -> tuple[str, str]:
    """p_q and T·p_q [µs] as the study's table shows them: '> 100000' where the periods
    simulated do not reach q·v̄∞, '-' where the slider does not move."""
    p, simulated = candidate.startup_periods, candidate.simulated_periods
    if p is not None and candidate.startup_time is not None:
        return str(p), _number(candidate.startup_time, 1e6)
    if candidate.velocity == 0.0 or simulated is None:
        return "-", "-"
    return f"> {simulated}", f"> {_number(simulated / candidate.frequency, 1e6)}"


def _startup(sim: Simulation, criterion: Criterion, time_scale: float | None = None) -> str:
    """p_q (or with ``time_scale``, T·p_q in that unit) as the table shows it: '> 100000'
    where the periods simulated do not reach q·v̄∞, '-' where the slider does not move."""
    p = sim.startup_periods(criterion)
    if p is None and not sim.moves:
        return "-"
    periods = p if p is not None else sim.simulated_periods
    shown = str(periods) if time_scale is None else _number(periods * sim.period, time_scale)
    return shown if p is not None else f"> {shown}"


_STANDSTILL = 1e-12
"""A mean velocity within this fraction of the slider's peak speed is none: rounding."""


def _peak_speed(sim: Simulation) -> float:
    """The slider's largest speed over the periods simulated [m/s]."""
    return float(max(np.max(np.abs(sim.stats.v_min)), np.max(np.abs(sim.stats.v_max))))


def _backwards(report: SimulationReport) -> list[str]:
    """The line that says a signal drives the slider nowhere, or the wrong way (none
    where it drives it forward): the mode observed describes how it moves, not that it
    moves the wrong way."""
    sim = report.simulation
    standstill = _STANDSTILL * _peak_speed(sim)
    if abs(sim.velocity) <= standstill:
        return ["v̄∞ = 0: this signal does not move the slider on average"]
    if sim.velocity < 0.0:
        return [
            f"v̄∞ < 0: this signal drives the slider backwards, against the "
            f"{report.direction} direction of travel"
        ]
    return []


def _accelerated_past_precise(signal: DriveSignal, motor: Motor, direction: Direction) -> bool:
    """Whether ``signal``'s peak rod acceleration is past :data:`PRECISE_KAPPA` times a0+
    (the kappa of an ideal signal with that acceleration): how a two-sine is counted."""
    a0_plus = float(motor.accelerations(direction).a0_plus)
    return signal.peak_acceleration() > PRECISE_KAPPA * a0_plus


def _simulation_past_precise(report: SimulationReport) -> bool:
    """Whether the rod is driven past :data:`PRECISE_KAPPA`: by kappa where it shapes the
    signal, and a two-sine (of its own frequency too, which has no kappa) by its peak
    rod acceleration, as the study counts it (:func:`_past_precise`)."""
    if report.kappa_applies and report.kappa > PRECISE_KAPPA:
        return True
    return report.signal.kind == "two-sine" and _accelerated_past_precise(
        report.signal, report.motor, report.direction
    )


def _off_percent(off: float) -> str:
    """A fraction off, in per cent: to 2 digits, and whole from 10 % up ('370', not
    '3.7e+02'; '99.99' is '100', not '1e+02').

    >>> _off_percent(0.000593), _off_percent(0.5), _off_percent(3.7), _off_percent(0.9999)
    ('0.059', '50', '370', '100')
    """
    percent = 100 * off
    return f"{percent:.2g}" if percent < 9.95 else f"{percent:.0f}"


def _off_table_2(report: SimulationReport) -> list[str]:
    """A line where the simulated v̄∞ of an ideal signal is off table 2's by more than
    rounding: by more than 1e-6 of it, or 1e-14 times kappa (some 40 times what the
    bundled motors show, 2.4e-4 at kappa = 1e12). Seen where the slider's speeds come
    near the CONTACT fraction of the rod's (mu0 = 10 mu_d at kappa = 1e12: half of
    table 2's), or a_d+ is all but zero."""
    closed = report.closed_form
    if closed is None or closed.velocity == 0.0:
        return []
    off = abs(report.simulation.velocity - closed.velocity) / abs(closed.velocity)
    if off <= max(1e-6, 1e-14 * report.kappa):
        return []
    return [
        f"the simulated v̄∞ is {_off_percent(off)} % off table 2's, past rounding: the slider's",
        "speeds are too near those the simulation takes for contact; table 2 holds here",
    ]


def render_simulation_table(report: SimulationReport) -> str:
    """The terminal output of `inertia simulate`: the indicators, simulated and (for the
    ideal signal) from table 2, and the periods from rest."""
    sim, signal, source = report.simulation, report.signal, report.motor.source
    highest = signal.highest_frequency
    titles = ["", "simulated"] + (["table 2"] if report.closed_form else [])
    lines = [
        f"{report.motor.name}" + (f" ({source.file})" if source else ""),
        f"{report.operating_point()}; {describe_signal(signal)}",
        *other_direction(report.motor, report.direction),
        f"T = {_number(sim.period, 1e6)} µs ({_number(1.0 / sim.period)} Hz), highest "
        f"harmonic {'unbounded' if math.isinf(highest) else _number(highest) + ' Hz'}, "
        f"peak rod acceleration {_number(signal.peak_acceleration())} m/s²"
        + (" (pull-back: infinite)" if len(signal.jumps()) else ""),
        "v̄∞ is the mean velocity of the periodic motion; the periods from rest are "
        + (
            f"within 1e-9 of it from period {sim.converged_period}"
            if sim.converged_period
            else f"not yet within 1e-9 of it after {sim.simulated_periods} periods"
        ),
        *_backwards(report),
        *(ROUNDING_NOTE if _simulation_past_precise(report) else ()),
        *_off_table_2(report),
        "",
        _rich_table(titles, _indicator_rows(report)),
        "",
    ]
    periods = report.periods()
    rows = []
    for i, entry in enumerate(periods):
        if len(periods) > 20 and 10 <= i < len(periods) - 5:
            if i == 10:
                rows.append(["…"] * 5)
            continue
        rows.append(
            [
                str(entry["index"]),
                _number(entry["mean_velocity"], 1e3),
                _number(0.5 * (entry["v_min"] + entry["v_max"]), 1e3),
                _extremes(entry["v_min"], entry["v_max"], 1e3),
                _percent(entry["stick_fraction"]),
            ]
        )
    lines.append(
        _rich_table(["period", "v̄_p [mm/s]", "(v_max+v_min)/2", "v_S [mm/s]", "stuck [%]"], rows)
    )
    if len(periods) > 20:
        lines.append(f"({len(periods)} periods; all of them with --format json)")
    return "\n".join(lines) + "\n"


def render_timeseries_csv(report: SimulationReport, samples_per_period: int = 200) -> str:
    """The time series of `inertia simulate --format csv`: rod and slider, SI units."""
    path = report.simulation.trajectory(samples_per_period=samples_per_period)
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(TIMESERIES_COLUMNS)
    # the period each sample was taken in, as Simulation.sample chose its phase: the
    # number of period starts k T at or before it (time // T put a sample at a start that
    # k T rounds below its exact value in period k, with the values of period k + 1)
    count = int(path.time[-1] // path.period) + 2 if len(path.time) else 1
    index = np.searchsorted(np.arange(count) * path.period, path.time, side="right")
    columns = (
        path.time,
        index,
        path.rod_position,
        path.rod_velocity,
        path.rod_acceleration,
        path.slider_position,
        path.slider_velocity,
        path.slider_acceleration,
        path.stuck.astype(int),
    )
    for values in zip(*(c.tolist() for c in columns), strict=True):
        writer.writerow([repr(v) if isinstance(v, float) else v for v in values])
    return buffer.getvalue()


def _width(text: str) -> int:
    """Columns ``text`` takes on a terminal (combining marks, as in v̄, take none)."""
    return sum(not unicodedata.combining(character) for character in text)


def _columns(rows: Sequence[Sequence[str]]) -> list[str]:
    """Rows as lines of right-aligned columns, two spaces apart."""
    widths = [max(_width(row[i]) for row in rows) for i in range(len(rows[0]))]
    return [
        "  ".join(" " * (w - _width(cell)) + cell for cell, w in zip(row, widths, strict=True))
        for row in rows
    ]


def _past_precise(result: Study) -> bool:
    """Whether a candidate drives the rod past :data:`PRECISE_KAPPA`: a Fourier candidate
    by its kappa, the two-sine by its peak rod acceleration over a0+ (the kappa of an
    ideal signal with that acceleration). The two-sine alone may be past it, where every
    Fourier candidate's kappa is beyond what the tool takes (1e12)."""
    if any(c.kappa is not None and c.kappa > PRECISE_KAPPA for c in result.candidates):
        return True
    pair = result.two_sine
    if pair is None or pair.ratio is None or pair.phase is None:
        return False
    signal = two_sine_signal(float(result.motor.stroke), pair.frequency, pair.ratio, pair.phase)
    return _accelerated_past_precise(signal, result.motor, result.direction)


def phase_degrees(phase: float) -> str:
    """φ [rad] in degrees as the table and the figure show it, to 4 digits: a half turn as
    180 (-180° is the same phase, and rounding picks either as it falls), and a phase that
    rounds to 0 from below as 0, not -0."""
    text = f"{math.degrees(phase):.4g}"
    return {"-180": "180", "-0": "0"}.get(text, text)


def render_study_table(result: Study) -> str:
    """The terminal output of `inertia study`: the candidates by the ideal signal they
    derive from, then the best of them."""
    source = result.motor.source
    q = exact_number(result.q)
    lines = [
        f"{result.motor.name}" + (f" ({source.file})" if source else ""),
        f"highest harmonic at most F = {_number(result.max_frequency)} Hz, so N harmonics at F/N;",
        *_startup_lines(result, q),
        *(f"{line};" for line in other_direction(result.motor, result.direction)),
        "ideal: v̄∞ [mm/s] of the ideal signal of the same period (table 2), to compare;",
        "it bounds v̄∞ only while the motion keeps the ideal signal's mode",
    ]
    if _past_precise(result):
        lines.extend(ROUNDING_NOTE)
    header = ["N", "κ", "v̄∞ [mm/s]", "ideal", f"p_{q}", "T·p [µs]", "ς∞", "motion observed"]
    rows: list[list[str]] = [header]
    groups: dict[int, str] = {}
    for mode in MODES:
        points = result.of(mode)
        if points:
            groups[len(rows)] = f"Fourier series of the {mode.label} signal:"
        for c in points:
            rows.append(
                [
                    str(c.harmonics),
                    "-" if c.kappa is None else kappa_text(c.kappa, 4),
                    _number(c.velocity, 1e3),
                    _number(c.ideal_velocity, 1e3),
                    *_startup_cells(c),
                    short_number(c.smoothness, 4),
                    _mode_label(c.observed_mode),
                ]
            )
    pair = result.two_sine
    if pair is not None and pair.ratio is not None and pair.phase is not None:
        heading = (
            ", the fastest found:"
            if pair.velocity > 0.0
            else "; none found drives the slider forward:"
        )
        groups[len(rows)] = (
            f"two-sine signal at F/2, A_2/A_1 = {pair.ratio:.4g}, "
            f"φ = {phase_degrees(pair.phase)}°{heading}"
        )
        rows.append(
            [
                "2",
                "-",
                _number(pair.velocity, 1e3),
                "-",
                *_startup_cells(pair),
                short_number(pair.smoothness, 4),
                _mode_label(pair.observed_mode),
            ]
        )
    body = _columns(rows)
    lines += ["", body[0], "─" * max(_width(line) for line in body)]
    for at, line in enumerate(body[1:], start=1):
        if at in groups:
            lines.append(groups[at])
        lines.append(line)
    lines.append("")
    lines += _backwards_note(result)
    for criterion, title in (
        ("velocity", "fastest:"),
        ("startup", "quickest start-up:"),
        ("smoothness", "smoothest:"),
    ):
        found = result.best(criterion)  # of the signals that drive the slider forward
        lines.append(f"{title:<19}{found.label if found else 'none drives the slider forward'}")
    return "\n".join(lines) + "\n"


def _startup_lines(result: Study, q: str) -> list[str]:
    """The header's lines on the start-up to ``q``: by the exact criterion to q·v̄∞; by
    the paper's to q times the signal's own steady (v_max + v_min)/2, as simulate's plot
    draws it, which for a band-limited signal is not v̄∞."""
    if result.startup_criterion == "paper":
        return [
            f"{result.direction} direction; start-up to {q} times the steady (v_max + v_min)/2 by",
            f"a period's {CRITERION_TEXT['paper']}; that steady value is not v̄∞ here;",
        ]
    return [f"{result.direction} direction; start-up to {q}·v̄∞ by {CRITERION_TEXT['exact']};"]


def _backwards_note(result: Study) -> list[str]:
    """The lines that say how many signals do not drive the slider forward (v̄∞ <= 0),
    which the best below leave out, as simulate says of one; none where all do. Where
    none does, that, without 'the best below are of those that do'."""
    still = sum(c.velocity <= 0.0 for c in result.candidates)
    if not still:
        return []
    if still == len(result.candidates):
        return [
            f"v̄∞ ≤ 0: none of the signals above drives the slider in the {result.direction}",
            "direction",
            "",
        ]
    which = "1 of the signals above does" if still == 1 else f"{still} of the signals above do"
    return [
        f"v̄∞ ≤ 0: {which} not drive the slider in the {result.direction}",
        "direction; the best below are of those that do",
        "",
    ]


def render_study_csv(result: Study) -> str:
    """CSV of `inertia study`: one row per candidate, SI units."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=STUDY_COLUMNS, lineterminator="\n", restval="")
    writer.writeheader()
    for c in result.candidates:
        writer.writerow(
            {
                k: ("" if v is None else repr(v) if isinstance(v, float) else v)
                for k, v in c.to_dict().items()
            }
        )
    return buffer.getvalue()
