"""The datasheet of a motor as one frozen object: everything its templates show.

:func:`build_datasheet` evaluates the motor (:func:`calc.evaluation.evaluate`, in both
directions where they differ), sweeps kappa for figures 10-12
(:func:`calc.evaluation.sweep`), checks its requirements and actuator limits
(:func:`calc.requirements.check_requirements`), samples the motion of each mode at its
operating point for figures 6-9 (:func:`calc.trajectory.ideal_trajectory`) and picks
the recommended mode. Numbers are kept as floats in the units the datasheet shows them
in (µs, µm, mm/s, as `inertia modes` prints them); the templates only format them.

The recommendation: among the modes that meet every requirement and actuator limit of
the file (all four when it states none), the fastest -- the steady-state velocity
v̄∞ is the paper's primary design goal -- counting, where both directions are
required, the slower of the two; a mode the file requires is recommended whatever it
meets; when no mode meets everything, the one failing the fewest checks.
"""

from __future__ import annotations

import datetime as dt
import math
import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np

from calc import __version__
from calc.errors import InputError, listed, shortened
from calc.evaluation import Evaluation, ModeResult, Sweep, evaluate, sweep
from calc.modes import (
    MAX_KAPPA,
    MIN_KAPPA,
    Mode,
    exact_number,
    in_full,
    indicators,
    kappa_text,
)
from calc.motor import Direction, Motor, given_instead
from calc.ranking import TIE_TOLERANCE, RankBy, best_first
from calc.report.plots import Plot, kappa_plot, log_kappa, motion_plot, motion_spans
from calc.requirements import Check, Verdict, check_requirements
from calc.trajectory import Trajectory, ideal_trajectory
from calc.units import Measured, pretty_unit

Format = Literal["sig", "trim", "count", "kappa"]
"""How a row's values are printed: 6 significant digits, the same with trailing zeros
dropped, an integer, or a kappa (:func:`calc.modes.kappa_text`)."""
MOTION_PERIODS_MAX = 40  # periods of the fastest mode in figures 6-9
SAMPLES_PER_PERIOD = 36  # phase boundaries are added, so kinks stay sharp
KAPPA_POINTS = 241
FIGURE_OF_MODE = {
    Mode.DISCRETE_STICK_SLIP: "Figure 6",
    Mode.CONTINUOUS_STICK_SLIP: "Figure 7",
    Mode.DISCRETE_SLIP_SLIP: "Figure 8",
    Mode.CONTINUOUS_SLIP_SLIP: "Figure 9",
}


@dataclass(frozen=True)
class Symbol:
    """A symbol as the paper writes it: base, subscript, superscript (x_R,max; a_0^+)."""

    base: str
    sub: str = ""
    sup: str = ""


@dataclass(frozen=True)
class Parameter:
    """A row of the parameter table (table 1 of the paper): the value as written."""

    name: str
    symbol: Symbol
    value: str
    note: str = ""


@dataclass(frozen=True)
class Derived:
    """A derived quantity, one value per direction shown."""

    name: str
    symbol: Symbol
    equation: str
    values: tuple[float, ...]
    unit: str


@dataclass(frozen=True)
class Limit:
    """A limit a shown value is held to, in the unit it is shown in: a value beyond it is
    written with the digits that show it is beyond, not as the limit rounded."""

    value: float
    bound: str
    """'min' or 'max'."""


@dataclass(frozen=True)
class Cell:
    """One mode's value in a row; ``best`` where it ranks first."""

    value: float
    equation: str = ""
    best: bool = False
    limit: Limit | None = None
    """The actuator's upper limit of the value, where it has one: a value beyond it is
    written with the digits that show it is beyond (as `inertia modes` writes it)."""


@dataclass(frozen=True)
class Row:
    """A row of the mode table: a quantity in every mode."""

    name: str
    symbol: Symbol
    unit: str
    format: Format
    cells: tuple[Cell, ...]


@dataclass(frozen=True)
class Column:
    """A mode, as a column of the mode table."""

    mode: str
    motion: str
    propulsion: str
    section: str
    recommended: bool


@dataclass(frozen=True)
class CheckCell:
    """A mode's value against a limit, in the limit's unit."""

    value: float
    passed: bool
    text: str
    """The value as shown: to as many digits as tell it from the limit, so that a value
    that fails never reads as the limit (:meth:`calc.requirements.Check.compared`)."""


@dataclass(frozen=True)
class CheckRow:
    """A requirement or actuator limit of the file, against every mode."""

    field: str
    name: str
    relation: str
    limit: float
    limit_text: str
    """The limit as the file writes it."""
    unit: str
    cells: tuple[CheckCell, ...]


@dataclass(frozen=True)
class DirectionSheet:
    """Everything of one direction of travel."""

    direction: Direction
    heading: str
    columns: tuple[Column, ...]
    rows: tuple[Row, ...]
    ranks: tuple[Row, ...]
    checks: tuple[CheckRow, ...]
    checked: bool
    """True where the file's requirements and limits were checked in this direction."""
    meeting: tuple[str, ...]
    """Labels of the modes that pass every check in this direction, fastest first there."""
    motion: Plot
    motion_rows_apart: bool
    """True where each row of figures 6-9 has scales of its own (see ``_motion``)."""
    motion_figures_apart: bool = False
    """True where, moreover, each of figures 6-9 has a time axis of its own."""
    motion_cut: str = ""
    """Which of figures 6-9 end before the start-up of their mode does, and where
    ('Figure 9 shows 40 of the 128 periods …'); '' where each shows it whole."""
    unchecked: str = ""
    """Why this direction was not checked ('Negative direction: not checked; …'); '' where
    it was."""


@dataclass(frozen=True)
class Highlight:
    """A key number of the recommended mode."""

    name: str
    symbol: Symbol
    value: float
    unit: str
    format: Format
    limit: Limit | None = None
    """The requirement or actuator limit the mode fails in it, where it fails one."""


@dataclass(frozen=True)
class Recommendation:
    """The recommended mode, why, and its key numbers."""

    mode: str
    label: str
    reason: str
    highlights: tuple[Highlight, ...]
    direction: Direction
    """The direction of the highlights (and of the index row): the slower of those the
    file requires."""
    where: str
    """That direction in words ('negative direction, the slower of the two the file
    requires'); empty where the motor is mirror-symmetric."""


@dataclass(frozen=True)
class Requirements:
    """The file's requirements and limits, in summary."""

    stated: bool
    passed: bool
    summary: str


@dataclass(frozen=True)
class Stamp:
    """Tool version and date: the footer of every page (templates/base.html.j2)."""

    version: str
    date: str

    @classmethod
    def of(cls, date: dt.date) -> Stamp:
        """This version of inertia-calc on ``date``."""
        return cls(__version__, date.isoformat())


@dataclass(frozen=True)
class Provenance:
    """Where the datasheet came from."""

    version: str
    file: str
    sha256: str
    date: str
    varied: str
    """', with gravity and stroke changed in Python (Motor.replace)' for a variant of the
    file; '' for the file as read."""
    q: float
    criterion: str
    """The start-up criterion of p_q: 'paper' (criterion (60)) or 'exact'."""


@dataclass(frozen=True)
class Datasheet:
    """The datasheet of one motor; what templates/datasheet.html.j2 reads."""

    name: str
    description: str | None
    parameters: tuple[Parameter, ...]
    operating_points: tuple[Parameter, ...]
    signal: str
    """The drive signal of the file, for `inertia simulate` ('fourier (N = 5)'); '' if none."""
    derived_directions: tuple[str, ...]
    derived: tuple[Derived, ...]
    symmetric: bool
    """True where the negative direction mirrors the positive one exactly (g sin gamma = 0)."""
    sheets: tuple[DirectionSheet, ...]
    kappa: Plot
    recommendation: Recommendation
    requirements: Requirements
    provenance: Provenance

    @property
    def checks_acceleration(self) -> bool:
        """Whether the rod acceleration is checked against the actuator's limit."""
        return any(c.field == "actuator.max_acceleration" for d in self.sheets for c in d.checks)


@dataclass(frozen=True)
class IndexEntry:
    """A motor's row of the batch index (templates/index.html.j2)."""

    name: str
    file: str
    html: str | None
    pdf: str | None
    mode: str
    direction: str
    """The direction of the values; empty where the motor is mirror-symmetric."""
    frequency: float
    velocity: float
    startup_time: float
    smoothness: float
    requirements: str
    frequency_limit: Limit | None = None
    """Those the recommended mode fails, as its highlights have them."""
    velocity_limit: Limit | None = None
    startup_time_limit: Limit | None = None
    smoothness_limit: Limit | None = None
    q: str = ""
    """The q of the start-up time T·p_q, as its highlight writes it ('0.99')."""


# --- dates ----------------------------------------------------------------------------


def build_date(environ: dict[str, str] | None = None) -> dt.date:
    """Today (UTC), or the date of SOURCE_DATE_EPOCH where it is set (reproducible builds).

    Raises
    ------
    InputError
        If SOURCE_DATE_EPOCH is not a whole number of seconds.
    """
    value = (os.environ if environ is None else environ).get("SOURCE_DATE_EPOCH")
    if value is None or value == "":
        return dt.datetime.now(dt.UTC).date()
    text = value.strip()
    digits = text.removeprefix("-")  # as `date +%s` writes it; int() takes '1_7', '１７'
    if not (digits.isascii() and digits.isdigit()):
        raise InputError.single(
            f"'{value}' is not a date; SOURCE_DATE_EPOCH is a whole number of seconds since "
            "1970-01-01 00:00 UTC, e.g. 1700000000",
            field="SOURCE_DATE_EPOCH",
        )
    # int() reads 4300 digits at most: more than 20 are beyond the calendar anyway
    seconds = int(text) if len(digits) <= 20 else None
    if seconds is None or not _FIRST_SECOND <= seconds <= _LAST_SECOND:
        raise InputError.single(
            f"'{shortened(text)}' is out of range: a date of years 1 to 9999, from "
            f"{_FIRST_SECOND} to {_LAST_SECOND} seconds since 1970-01-01 00:00 UTC",
            field="SOURCE_DATE_EPOCH",
        )
    return (_EPOCH + dt.timedelta(seconds=seconds)).date()


_EPOCH = dt.datetime(1970, 1, 1, tzinfo=dt.UTC)
# the first and the last second of Python's calendar, 0001-01-01 00:00:00 and 9999-12-31
# 23:59:59 UTC, in seconds since the epoch
_FIRST_SECOND, _LAST_SECOND = -62135596800, 253402300799


# --- units as the datasheet shows them ------------------------------------------------


def _written(value: Measured) -> str:
    unit = pretty_unit(value.unit)
    return f"{value.number}{unit}" if unit == "°" else f"{value.number} {unit}"


# --- the pieces -----------------------------------------------------------------------


def _parameters(motor: Motor) -> tuple[Parameter, ...]:
    # given: written in the file, or given to Motor.replace (a variant's source is the
    # file it varies, which need not write what the variant was given)
    given = motor.model_fields_set

    def note(key: str, text: str = "") -> str:
        default = "default" if key not in given else ""
        return "; ".join(part for part in (default, text) if part)

    return (
        Parameter(
            "rod mass",
            Symbol("m", "R"),
            _written(motor.rod_mass),
            note("rod_mass", "not in the ideal modes"),
        ),
        Parameter("slider mass", Symbol("m", "S"), _written(motor.slider_mass)),
        Parameter("maximum rod displacement", Symbol("x", "R,max"), _written(motor.stroke)),
        Parameter("additional contact force", Symbol("F", "M"), _written(motor.contact_force)),
        Parameter(
            "coefficient of sliding friction",
            Symbol("μ", "d"),
            exact_number(motor.friction.dynamic),
        ),
        Parameter(
            "coefficient of static friction", Symbol("μ", "0"), exact_number(motor.friction.static)
        ),
        Parameter(
            "angle of rod orientation",
            Symbol("γ"),
            _written(motor.orientation),
            note("orientation", "0°: horizontal"),
        ),
        Parameter(
            "gravitational acceleration", Symbol("g"), _written(motor.gravity), note("gravity")
        ),
    )


def _operating_points(motor: Motor) -> tuple[Parameter, ...]:
    given = motor.drive.model_fields_set  # as in _parameters

    def note(key: str, rule: str) -> str:
        default = key not in given
        return f"default; {rule}" if default else rule

    return (
        Parameter(
            "stick-slip modes",
            Symbol("κ"),
            exact_number(motor.drive.stick_slip_kappa),
            note("stick_slip_kappa", "0 < κ ≤ 1"),
        ),
        Parameter(
            "slip-slip modes",
            Symbol("κ"),
            exact_number(motor.drive.slip_slip_kappa),
            note("slip_slip_kappa", "κ > 1"),
        ),
    )


# the keys of drive.signal as the datasheet names them, in the order shown
SIGNAL_LABELS = {
    "harmonics": "N",
    "pullback_time": "pull-back in",
    "amplitude": "A₁",
    "ratio": "A₂\u2060/\u2060A₁",  # word joiners: the PDF broke it after the slash
    "phase": "φ",
    "frequency": "f",
}


def _signal(motor: Motor) -> str:
    """The file's drive signal as written ('fourier (N = 5)'); '' where it has none. It is
    that of `inertia simulate`: the datasheet's modes have their ideal signals. As in the
    reason, a number keeps its unit, and a symbol its '=' and value, on one line (NBSP):
    the PDF's note broke 'pull-back in 20' from its 'µs'."""
    signal = motor.drive.signal
    if signal is None:
        return ""
    parts: list[str] = []
    for key, label in SIGNAL_LABELS.items():
        value = getattr(signal, key)
        if value is not None:
            shown = _written(value) if isinstance(value, Measured) else exact_number(value)
            shown = shown.replace(" ", NBSP)
            parts.append(
                f"{label} {shown}" if key == "pullback_time" else f"{label}{NBSP}={NBSP}{shown}"
            )
    return f"{signal.type} ({', '.join(parts)})" if parts else signal.type


def _derived(evaluations: Sequence[Evaluation]) -> tuple[Derived, ...]:
    def of(name: str, symbol: Symbol, equation: str, field: str) -> Derived:
        values = tuple(float(getattr(e.accelerations, field)) for e in evaluations)
        return Derived(name, symbol, equation, values, "m/s²")

    contact = evaluations[0].contact_force
    return (
        Derived(
            "contact force", Symbol("F", "c"), "sec. 2.2", tuple(contact for _ in evaluations), "N"
        ),
        of("break-away acceleration", Symbol("a", "0", "+"), "(6)", "a0_plus"),
        of("break-away acceleration", Symbol("a", "0", "−"), "(7)", "a0_minus"),
        of("sliding acceleration", Symbol("a", "d", "+"), "(8)", "ad_plus"),
        of("sliding acceleration", Symbol("a", "d", "−"), "(9)", "ad_minus"),
    )


def _rows(evaluation: Evaluation) -> tuple[Row, ...]:
    results = evaluation.modes
    ranks = evaluation.ranking.ranks
    q = exact_number(evaluation.q)

    def row(
        name: str,
        symbol: Symbol,
        unit: str,
        field: str,
        factor: float = 1.0,
        fmt: Format = "sig",
        rank: RankBy | None = None,
        limit: float | None = None,
    ) -> Row:
        # SI times the display unit's exact power of ten, as `inertia modes` and the box
        # write it: dividing by the inexact 1e-6 rounded 0.007152845 m, 7152.8449999... µm,
        # to the 7152.845 that the table showed as 7152.85 where they show 7152.84
        cells = tuple(
            Cell(
                getattr(r, field) * factor if factor != 1.0 else getattr(r, field),
                r.mode.equation(field, r.startup_periods).replace("-", "\u2013"),  # 55–56, as 6–9
                rank is not None and ranks[rank][r.mode] == 1,
                None if limit is None else Limit(limit, "max"),
            )
            for r in results
        )
        return Row(name, symbol, unit, fmt, cells)

    max_f, max_a = evaluation.motor.actuator_limits
    return (
        row("rod acceleration factor", Symbol("κ"), "", "kappa", fmt="kappa"),
        row("rod acceleration", Symbol("a", "R"), "m/s²", "rod_acceleration", limit=max_a),
        row("period", Symbol("T"), "µs", "period", 1e6),
        row("drive frequency", Symbol("f"), "Hz", "frequency", limit=max_f),
        row("steady-state step", Symbol("x̄", "∞"), "µm", "step", 1e6),
        row("steady-state velocity", Symbol("v̄", "∞"), "mm/s", "velocity", 1e3, rank="velocity"),
        row("start-up periods", Symbol("p", q), "", "startup_periods", fmt="count"),
        row("start-up time", Symbol("T·p", q), "µs", "startup_time", 1e6, rank="startup"),
        row("smoothness", Symbol("ς", "∞"), "", "smoothness", fmt="trim", rank="smoothness"),
    )


def _ranks(evaluation: Evaluation) -> tuple[Row, ...]:
    ranks = evaluation.ranking.ranks
    names: dict[RankBy, str] = {
        "velocity": "by velocity",
        "startup": "by start-up time",
        "smoothness": "by smoothness",
    }
    return tuple(
        Row(
            f"rank {title}",
            Symbol(""),
            "",
            "count",
            tuple(Cell(ranks[c][r.mode], best=ranks[c][r.mode] == 1) for r in evaluation.modes),
        )
        for c, title in names.items()
    )


CHECK_NAMES = {
    "requirements.min_velocity": "minimum velocity",
    "requirements.max_startup_time": "maximum start-up time",
    "requirements.min_smoothness": "minimum smoothness",
    "requirements.max_frequency": "maximum drive frequency",
    "requirements.min_step": "minimum step",
    "requirements.max_step": "maximum step",
    "actuator.max_frequency": "actuator: maximum frequency",
    "actuator.max_acceleration": "actuator: maximum rod acceleration",
}


def _checked(check: Check) -> str:
    """A value of the checks table: to the digits that tell it from its limit
    (:meth:`calc.requirements.Check.compared`), at least 4 significant ones, trailing
    zeros kept as in the other tables (77.10, not 77.1), as `inertia check` writes it."""
    return check.value_text()


def _checks(verdict: Verdict, direction: Direction) -> tuple[CheckRow, ...]:
    per_mode = [v.checks for v in verdict.verdicts if v.direction == direction]
    if not per_mode or not per_mode[0]:
        return ()
    rows = []
    for index, first in enumerate(per_mode[0]):
        checks: list[Check] = [checks[index] for checks in per_mode]
        # the unit the file wrote, or the one check_requirements gave the field where that
        # would read badly (0.0003531 mm: 0.3531 um), the limit's digits as written
        unit, scale, limit = first.in_shown_unit()
        rows.append(
            CheckRow(
                field=first.field,
                name=CHECK_NAMES.get(first.field, first.field),
                relation="≥" if first.bound == "min" else "≤",
                limit=first.limit / scale,
                limit_text=_limit_text(limit),
                unit=pretty_unit(unit),
                cells=tuple(CheckCell(c.value / scale, c.passed, _checked(c)) for c in checks),
            )
        )
    return tuple(rows)


def _motion(evaluation: Evaluation, motor: Motor) -> tuple[list[Trajectory], list[str], bool, bool]:
    """The trajectories of figures 6-9: every mode from rest over one common time span,
    their titles, whether the rows (stick-slip, slip-slip) have spans of their own, and
    whether each figure has.

    The span shows three periods of a discrete mode and a continuous one through its
    start-up (p_q periods and one more), at most MOTION_PERIODS_MAX of the fastest mode.
    Where that would show less than one period of some mode (the families' operating
    points far apart, such as kappa = 0.001 and 1000), each family gets a span of its
    own, by the same rule; where even that would (a discrete mode whose slider slides
    for more than MOTION_PERIODS_MAX periods of the continuous one: mu_0 >> mu_d, or a
    slider that friction barely holds on a steep rod), each mode does.
    """
    results = evaluation.modes

    def span_of(modes: Sequence[ModeResult]) -> float:
        wanted = max(
            (max(3, r.startup_periods + 1) if r.mode.continuous else 3) * r.period for r in modes
        )
        return min(wanted, MOTION_PERIODS_MAX * min(r.period for r in modes))

    def short(span: float, modes: Sequence[ModeResult]) -> bool:
        """True where ``span`` shows less than a period of one of ``modes``."""
        return span < max(r.period for r in modes)

    common = span_of(results)
    family = {r.mode: [o for o in results if o.mode.slip_slip == r.mode.slip_slip] for r in results}
    rows_apart = short(common, results)
    figures_apart = rows_apart and any(short(span_of(f), f) for f in family.values())
    if figures_apart:
        spans = {r.mode: span_of([r]) for r in results}
    elif rows_apart:
        spans = {r.mode: span_of(family[r.mode]) for r in results}
    else:
        spans = {r.mode: common for r in results}
    acc = evaluation.accelerations
    trajectories = [
        ideal_trajectory(
            r.mode,
            motor.stroke,
            r.rod_acceleration,
            float(acc.ad_plus),
            float(acc.ad_minus),
            max(1, math.ceil(spans[r.mode] / r.period - 1e-9)),
            SAMPLES_PER_PERIOD,
        )
        for r in results
    ]
    titles = [
        f"{FIGURE_OF_MODE[r.mode]} · {r.mode.label}, κ = {kappa_text(r.kappa)}" for r in results
    ]
    return trajectories, titles, rows_apart, figures_apart


def _startup_cut(results: Sequence[ModeResult], spans: Sequence[float], q: float) -> str:
    """Sentences for the continuous modes whose figure (6-9) ends before their start-up
    to q·v̄∞ does: a span of at most MOTION_PERIODS_MAX periods of the fastest mode shows
    only the beginning of a start-up of more periods (slip-slip at a kappa above some 15
    on the paper's motor)."""
    sentences = []
    for result, span in zip(results, spans, strict=True):
        periods = result.startup_periods
        if result.mode.continuous and span < periods * result.period * (1 - 1e-9):
            shown = math.floor(span / result.period + 1e-9)
            sentences.append(
                f"{FIGURE_OF_MODE[result.mode]} shows {shown} of the {periods} periods its "
                f"start-up to {exact_number(q)}·v̄∞ takes (T·p{NBSP}={NBSP}"
                f"{_sig(result.startup_time * 1e6)}{NBSP}µs, figure 11)."
            )
    return " ".join(sentences)


def _kappas(motor: Motor) -> np.ndarray:
    """The kappas of figures 10-12: from near 0 to beyond the slip-slip operating point,
    evenly spaced on the axis they are drawn on (linear or log, see
    :func:`calc.report.plots.log_kappa`), and the double next above 1, where the
    slip-slip curves begin: the values jump at 1 (the slider, which sticks to the rod up
    to it, slips just above it, under the smaller dynamic friction), and those curves
    began a kappa step beyond it."""
    # within what calc.sweep takes: operating points of 1e-12 and 1e12 are the end kappas
    low = max(min(0.05, motor.drive.stick_slip_kappa / 2), MIN_KAPPA * (1 + 1e-9))
    high = min(max(4.0, math.ceil(1.25 * motor.drive.slip_slip_kappa)), MAX_KAPPA)
    space = np.geomspace if log_kappa(low, high) else np.linspace
    stick = space(low, 1.0, KAPPA_POINTS // 3)
    slip = space(1.0, high, KAPPA_POINTS - KAPPA_POINTS // 3)[1:]
    return np.concatenate([stick, [np.nextafter(1.0, 2.0)], slip])


JUMP_RESOLUTION = 1e-6
"""Figure 11's jumps, where p_q steps by one, are drawn at their kappa to this part of
it: a thousandth of a pixel of the figure at 200 dpi, on a linear or a log kappa axis."""
JUMP_STEPS_MAX = 8
"""Between two neighbouring kappas of :func:`_kappas` over which p_q steps more often than
this (on a log kappa axis only, from a kappa of some 35 on, where p_q is above 90), each
tooth of figure 11 is narrower than an eighth of their distance and its jump about a
percent of T·p or less: those teeth are drawn as sampled."""


def _figure_sweep(motor: Motor, kappas: np.ndarray, direction: Direction) -> Sweep:
    """The sweep of figures 10-12 over ``kappas``, with two kappas added either side of
    each jump of T·p (:func:`_jumps`): its line then jumps at the jump's kappa, where it
    ran a slant over the kappa step holding it (as in the paper's figure 11), which
    showed start-up times no kappa has."""
    drawn = sweep(motor, kappas, direction=direction)
    jumps = _jumps(drawn)
    return sweep(motor, np.union1d(kappas, jumps), direction=direction) if jumps.size else drawn


def _jumps(drawn: Sweep) -> np.ndarray:
    """For each step of p_q between two neighbouring kappas of a curve of ``drawn`` (up to
    :data:`JUMP_STEPS_MAX` of them), two kappas at most :data:`JUMP_RESOLUTION` apart
    (relative) with p_q below the step at one and at or above it at the other: found by
    bisection, one for each step at once (p_q >= n either side of where it changes)."""
    motor, acc = drawn.motor, drawn.motor.accelerations(drawn.direction)
    found = []
    for curve in drawn.curves:
        p = curve.indicators.startup_periods
        steps = np.abs(np.diff(p))
        at = np.flatnonzero((steps > 0) & (steps <= JUMP_STEPS_MAX))
        if not at.size:
            continue
        count = steps[at]
        first = np.repeat(np.minimum(p[at], p[at + 1]), count)
        at = np.repeat(at, count)
        level = first + 1 + np.arange(at.size) - np.repeat(np.cumsum(count) - count, count)
        low, high = curve.kappa[at], curve.kappa[at + 1]
        low_reaches = p[at] >= level  # and high's does not, or the other way round
        while (wide := high - low > JUMP_RESOLUTION * high).any():
            middle = 0.5 * (low + high)
            reaches = (
                indicators(
                    curve.mode,
                    motor.stroke,
                    middle * float(acc.a0_plus),
                    acc.ad_plus,
                    acc.ad_minus,
                    drawn.q,
                    drawn.startup_criterion,
                ).startup_periods
                >= level
            )
            low = np.where(wide & (reaches == low_reaches), middle, low)
            high = np.where(wide & (reaches != low_reaches), middle, high)
        found += [low, high]
    return np.concatenate(found) if found else np.empty(0)


def _sheet(
    evaluation: Evaluation, verdict: Verdict, motor: Motor, recommended: Mode
) -> DirectionSheet:
    direction = evaluation.direction
    columns = tuple(
        Column(
            str(r.mode),
            "continuous" if r.mode.continuous else "discrete",
            "slip-slip" if r.mode.slip_slip else "stick-slip",
            r.mode.section,
            r.mode is recommended,
        )
        for r in evaluation.modes
    )
    trajectories, titles, apart, figures_apart = _motion(evaluation, motor)
    alt = (
        f"Displacement, velocity and acceleration of rod and slider over time in the four "
        f"modes at their operating points, {direction} direction, from rest."
    )
    checked = direction in verdict.directions
    return DirectionSheet(
        direction=direction,
        heading=f"{direction.capitalize()} direction",
        columns=columns,
        rows=_rows(evaluation),
        ranks=_ranks(evaluation),
        checks=_checks(verdict, direction),
        checked=checked,
        unchecked="" if checked else _unchecked(motor, direction),
        meeting=tuple(  # fastest first here; the summary counts each mode's slower way
            m.label
            for m in best_first(
                {e.mode: e.velocity for e in evaluation.modes},
                [v.mode for v in verdict.verdicts if v.direction == direction and v.passed],
            )
        ),
        motion=motion_plot(
            trajectories,
            titles,
            alt,
            salt=f"motion-{direction}",
            rows_apart=apart,
            figures_apart=figures_apart,
        ),
        motion_rows_apart=apart,
        motion_figures_apart=figures_apart,
        motion_cut=_startup_cut(
            evaluation.modes,
            motion_spans(trajectories, rows_apart=apart, figures_apart=figures_apart),
            evaluation.q,
        ),
    )


def _varied(motor: Motor) -> str:
    """What the provenance adds to the input file of a variant (:meth:`Motor.replace`),
    whose values are not all the file's: ', with gravity and stroke changed ...'."""
    names = [name.replace("_", " ") for name in motor.varied]
    if not names:
        return ""
    return f"{', with ' if motor.source else ''}{listed(names)} changed in Python (Motor.replace)"


def _unchecked(motor: Motor, direction: Direction) -> str:
    """Why ``direction`` was not checked: the file names the other one, or it names none
    and requirements.direction is positive by default. What the motor was given, as for
    the parameters' default marks: a variant's requirements (:meth:`Motor.replace`) are
    not its file's, and a motor built in Python has no file."""
    requirements = motor.requirements
    defaulted = requirements is None or "direction" not in requirements.model_fields_set
    why = (
        "the file sets no requirements.direction, which is positive by default "
        "(direction: both checks both)"
        if defaulted
        else "the requirements name the other direction only"
    )
    return f"{direction.capitalize()} direction: not checked; {why}."


NBSP = "\u00a0"
"""Between a number and its unit, and around the '=' of a quantity, in the sentences of
the datasheet: no line breaks there ('962.3' at the end of a line and 'µs' on the next)."""


def _sig(value: float, digits: int = 4) -> str:
    """Numbers in sentences: 4 significant digits, a larger number in full (T·p = 13958
    µs, f = 352119 Hz: as in the box below the sentence, not 1.396e+04 µs)."""
    return in_full(value, digits)


def _limit_text(value: float) -> str:
    """A limit as written: every digit, a large whole number without exponent."""
    text = exact_number(value)
    return f"{value:.0f}" if "e" in text and value.is_integer() else text


def slowest(verdict: Verdict, mode: Mode) -> tuple[ModeResult, Direction]:
    """``mode`` in the direction it is slowest in, of those the file requires (the first
    of them where it is as fast in both)."""
    evaluation = min(verdict.evaluations, key=lambda e: e.mode(mode).velocity)
    return evaluation.mode(mode), evaluation.direction


def _failure(check: Check) -> str:
    """'minimum velocity: 68.33 mm/s < 100 mm/s', in the file's unit, as the checks table
    names the check and writes the unit, and the value as the table does (96.20, not 96.2)."""
    _, relation, bound = check.compared(whole=True)
    shown = _checked(check)
    unit = f"{NBSP}{pretty_unit(check.unit_shown())}" if check.unit else ""
    return f"{CHECK_NAMES.get(check.field, check.field)}: {shown}{unit} {relation} {bound}{unit}"


def _margin(fastest: float, runner: float) -> str:
    """How much faster ``fastest`` is than ``runner``, the next: '2.5 times as fast as'
    from twice as fast on (not '95336087% above' at kappa = 1e6), '14% above', '0.8%
    above' (a whole percent only from 1 % on, so that no margin reads as 0 %), 'less
    than 0.1% above', or 'as fast as' where the two tie (share a velocity rank)."""
    if fastest - runner <= TIE_TOLERANCE * max(abs(fastest), abs(runner)):
        return "as fast as"
    if fastest >= 2.0 * runner:
        return f"{_sig(fastest / runner, 2)} times as fast as"
    excess = fastest / runner - 1.0
    if excess >= 0.0095:  # 1% and more
        return f"{excess:.0%} above"
    if excess >= 0.00095:  # 0.1% to 0.9%
        return f"{excess:.1%} above"
    return "less than 0.1% above"


def _recommend(verdict: Verdict, symmetric: bool = False) -> tuple[Mode, str]:
    """The recommended mode and why (see the module docstring). A ``symmetric`` motor
    (see :attr:`Motor.symmetric`) is the same in both directions, so its sentence names
    neither and its failures are those of one."""
    required = len(verdict.directions) > 1
    both = required and not symmetric
    where = " in both directions" if required else ""
    meeting = f"{_checked_against(verdict)}{where}"

    def failures(mode: Mode) -> str:
        failed = [
            (v.direction, c)
            for v in verdict.of(mode)
            if both or v.direction == verdict.directions[0]
            for c in v.failures
        ]
        said = "; ".join(f"{d}: {_failure(c)}" if both else _failure(c) for d, c in failed)
        return f"{len(failed)} check{'s' if len(failed) != 1 else ''} ({said})"

    if verdict.required_mode is not None:
        mode = verdict.required_mode
        if not verdict.has_requirements:  # nothing it could meet or fail
            return mode, (
                f"The motor file requires {mode.label} (requirements.mode), and states no "
                "requirements or actuator limits to hold it to."
            )
        if mode in verdict.meeting:
            return mode, (
                f"The motor file requires {mode.label} (requirements.mode); it meets {meeting}."
            )
        return mode, (
            f"The motor file requires {mode.label} (requirements.mode), but it "
            f"fails {failures(mode)}."
        )
    candidates = verdict.meeting
    if not candidates:
        mode = verdict.closest
        return mode, f"No mode meets {meeting}; {_closest(verdict, mode, both)}{failures(mode)}."
    ordered = verdict.fastest_first(candidates)  # ties in the paper's order
    mode = ordered[0]
    best, direction = slowest(verdict, mode)
    speed = f"v̄∞{NBSP}={NBSP}{_sig(best.velocity * 1e3)}{NBSP}mm/s" + (
        f" (in the slower, {direction} direction)" if both else ""
    )
    if not verdict.has_requirements:
        reason = f"The fastest of the four modes: {speed}"
    elif len(candidates) == 1:
        reason = f"The only mode that meets {meeting}: {speed}"
    elif len(candidates) < len(Mode):
        count = {2: "two", 3: "three"}[len(candidates)]  # as "the four modes"
        reason = f"The fastest of the {count} modes that meet {meeting}: {speed}"
    else:
        reason = f"All four modes meet {meeting}; this is the fastest: {speed}"
    if len(ordered) > 1:
        runner = slowest(verdict, ordered[1])[0]
        reason += f", {_margin(best.velocity, runner.velocity)} {ordered[1].label}"
    plural = "s" if best.startup_periods != 1 else ""
    return mode, reason + (
        f". It reaches {exact_number(verdict.evaluations[0].q)}·v̄∞ after {best.startup_periods} "
        f"period{plural} (T·p{NBSP}={NBSP}{_sig(best.startup_time * 1e6)}{NBSP}µs) at "
        f"f{NBSP}={NBSP}{_sig(best.frequency)}{NBSP}Hz."
    )


def _closest(verdict: Verdict, mode: Mode, both: bool) -> str:
    """How ``mode``, the closest of modes that all fail, was chosen, up to its failures:
    'X comes closest, failing ' where it fails the fewest checks alone; where others fail
    as many, that it is the fastest of them ('X and Y fail the fewest checks, and X, the
    faster, fails '), where 'comes closest' read as if the others had failed more."""
    fewest = verdict.failure_count(mode)
    tied = [m for m in Mode if verdict.failure_count(m) == fewest]
    if len(tied) == 1:
        return f"{mode.label} comes closest, failing "
    faster = "faster" if len(tied) == 2 else "fastest"
    slower = " in its slower direction" if both else ""
    if len(tied) == len(Mode):
        return f"all four fail as many checks, and {mode.label}, the {faster}{slower}, fails "
    names = listed([mode.label] + [m.label for m in tied if m is not mode])
    return f"{names} fail the fewest checks, and {mode.label}, the {faster}{slower}, fails "


def _checked_against(verdict: Verdict) -> str:
    """What a mode is checked against, as the recommendation names it: 'every requirement
    and actuator limit', or of the two only what the file states."""
    sections = {c.field.partition(".")[0] for v in verdict.verdicts for c in v.checks}
    if sections == {"actuator"}:
        return "every actuator limit"
    if "actuator" in sections:
        return "every requirement and actuator limit"
    return "every requirement"


def _requirements(verdict: Verdict) -> Requirements:
    if not verdict.has_requirements:
        named = verdict.required_mode
        return Requirements(
            False,
            True,
            "The motor file states no requirements and no actuator limits"
            + (f" to hold {named.label} (requirements.mode) to." if named else "."),
        )
    directions = _in_directions(verdict.directions)
    meeting = ", ".join(m.label for m in verdict.fastest_first(verdict.meeting))  # as check
    if verdict.required_mode is not None:
        subject = f"the required mode, {verdict.required_mode.label},"
        # where it fails: of two directions required, perhaps one only
        failing = _in_directions(
            [v.direction for v in verdict.of(verdict.required_mode) if not v.passed]
        )
        summary = (
            f"Met: {subject} passes every check ({directions})."
            if verdict.passed
            else f"Not met: {subject} fails at least one check ({failing})."
        )
    elif verdict.passed:
        summary = f"Met by {meeting} ({directions})."
    else:
        summary = f"Not met: no mode passes every check ({directions})."
    return Requirements(True, verdict.passed, summary)


def _in_directions(directions: Sequence[str]) -> str:
    """'positive direction', or 'positive and negative directions'."""
    return " and ".join(directions) + (" directions" if len(directions) > 1 else " direction")


def _where(direction: Direction, symmetric: bool, both_required: bool) -> str:
    """The direction of the recommendation's figures in words; empty for a mirror-symmetric
    motor, the same in both."""
    if symmetric:
        return ""
    if both_required:
        return f"{direction} direction, the slower of the two the file requires"
    return f"{direction} direction"


def _highlights(
    result: ModeResult, q: float, checks: Sequence[Check] = ()
) -> tuple[Highlight, ...]:
    """The key numbers of the recommended mode, each with the limit it fails (of
    ``checks``, those of the mode in the direction shown) where it fails one, so that a
    failing value does not read as its limit (v̄∞ = 59.98947 mm/s against a min_velocity
    of 0.0599895 m/s, not 59.9895)."""

    def failed(quantity: str, factor: float) -> Limit | None:
        beyond = [c for c in checks if c.quantity == quantity and not c.passed]
        if not beyond:
            return None
        bound = beyond[0].bound  # a quantity is held to no lower and upper limit at once
        limits = [c.limit * factor for c in beyond if c.bound == bound]
        return Limit(min(limits) if bound == "min" else max(limits), bound)

    return (
        Highlight(
            "steady-state velocity", Symbol("v̄", "∞"), result.velocity * 1e3, "mm/s", "sig",
            failed("velocity", 1e3),
        ),
        Highlight(
            "start-up time", Symbol("T·p", exact_number(q)), result.startup_time * 1e6, "µs",
            "sig", failed("startup_time", 1e6),
        ),
        Highlight(
            "smoothness", Symbol("ς", "∞"), result.smoothness, "", "trim",
            failed("smoothness", 1.0),
        ),
        Highlight(
            "drive frequency", Symbol("f"), result.frequency, "Hz", "sig",
            failed("frequency", 1.0),
        ),
    )  # fmt: skip


def build_datasheet(motor: Motor, *, date: dt.date | None = None) -> Datasheet:
    """Everything the datasheet of ``motor`` shows.

    Parameters
    ----------
    motor : Motor
        From :func:`calc.load_motor` (the provenance needs its source).
    date : datetime.date, optional
        The date printed; default :func:`build_date` (SOURCE_DATE_EPOCH or today). A
        datetime is printed as its date.

    Returns
    -------
    Datasheet

    Raises
    ------
    TypeError
        For a ``motor`` that is no Motor, or a ``date`` that is no datetime.date (the text
        '2024-05-01': ``datetime.date.fromisoformat``).
    """
    date = build_date() if date is None else _date_of(date)
    verdict = check_requirements(motor)
    symmetric = motor.symmetric
    # a mirror-symmetric motor has one set of values: that of the direction checked first
    directions: tuple[Direction, ...] = (
        (verdict.directions[0],) if symmetric else ("positive", "negative")
    )
    checked = {e.direction: e for e in verdict.evaluations}
    evaluations = tuple(checked.get(d) or evaluate(motor, direction=d) for d in directions)
    mode, reason = _recommend(verdict, symmetric)
    primary = checked[verdict.directions[0]]
    shown, shown_direction = slowest(verdict, mode)
    kappas = _kappas(motor)
    sweeps = [_figure_sweep(motor, kappas, d) for d in directions]
    source = motor.source
    return Datasheet(
        name=motor.name,
        description=motor.description,
        parameters=_parameters(motor),
        operating_points=_operating_points(motor),
        signal=_signal(motor),
        derived_directions=directions,
        derived=_derived(evaluations),
        symmetric=symmetric,
        sheets=tuple(_sheet(e, verdict, motor, mode) for e in evaluations),
        kappa=kappa_plot(
            sweeps,
            evaluations,
            "Steady-state velocity, start-up time and smoothness of the discrete and "
            "continuous modes against the rod acceleration factor kappa, with the operating "
            "points marked.",
        ),
        recommendation=Recommendation(
            str(mode),
            mode.label,
            reason,
            _highlights(
                shown,
                primary.q,
                [c for v in verdict.of(mode) if v.direction == shown_direction for c in v.checks],
            ),
            shown_direction,
            _where(shown_direction, symmetric, len(verdict.directions) > 1),
        ),
        requirements=_requirements(verdict),
        provenance=Provenance(
            version=__version__,
            file=source.file if source else "",
            sha256=source.sha256 if source else "",
            date=date.isoformat(),
            varied=_varied(motor),
            q=primary.q,
            criterion=primary.startup_criterion,
        ),
    )


def _date_of(date: object) -> dt.date:
    """``date`` as a date: a datetime's own (not its time of day, which isoformat printed
    beside it); a TypeError that says what to give for anything else, where a date
    given as text failed at its isoformat, an AttributeError that named neither."""
    if isinstance(date, dt.datetime):
        return date.date()
    if isinstance(date, dt.date):
        return date
    hint = "such as datetime.date(2024, 5, 1)"
    if isinstance(date, str):
        hint = f"such as datetime.date.fromisoformat({shortened(repr(date))})"
    raise TypeError(f"date: expected a datetime.date, not {given_instead(date)}; {hint}")


def index_entry(sheet: Datasheet, html: str | None, pdf: str | None) -> IndexEntry:
    """The datasheet's row of the batch index, linking its files."""
    mode = sheet.recommendation
    values = {h.name: h.value for h in mode.highlights}
    limits = {h.name: h.limit for h in mode.highlights}
    startup = next(h for h in mode.highlights if h.name == "start-up time")
    if not sheet.requirements.stated:
        status = "none stated"
    else:
        status = "met" if sheet.requirements.passed else "not met"
    return IndexEntry(
        name=sheet.name,
        file=sheet.provenance.file,
        html=html,
        pdf=pdf,
        mode=mode.label,
        direction="" if sheet.symmetric else mode.direction,
        frequency=values["drive frequency"],
        velocity=values["steady-state velocity"],
        startup_time=values["start-up time"],
        smoothness=values["smoothness"],
        requirements=status,
        frequency_limit=limits["drive frequency"],
        velocity_limit=limits["steady-state velocity"],
        startup_time_limit=limits["start-up time"],
        smoothness_limit=limits["smoothness"],
        q=startup.symbol.sub,
    )
