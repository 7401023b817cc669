"""Figures of `inertia simulate` and `inertia study` (matplotlib, no pyplot state).

:func:`simulation_figure` draws displacement, velocity and acceleration of rod and slider
over time as figures 6-9 of the paper do, with the stick phases shaded and the infinite
velocity and acceleration of an ideal pull-back as arrows, and the mean velocity of each
period over the period number as figure 5 does. :func:`study_figure` draws the velocity
of each mode's Fourier signals against their number of harmonics. Both return a
:class:`matplotlib.figure.Figure` that is not registered with pyplot, so nothing stays
open once it is written. Their text is in matplotlib's font (DejaVu Sans), and a
character it lacks (a motor named in Chinese) in an installed font that has it
(:func:`calc.fallback_fonts.add_fallback_fonts`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from calc.fallback_fonts import add_fallback_fonts
from calc.files import matplotlib_folder
from calc.modes import Mode, exact_number, short_number, si_quantity, si_scale

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from calc.signals import DriveSignal
    from calc.study import SimulationReport, Study
    from calc.trajectory import Trajectory

ROD, SLIDER, STUCK = "#1f5fa8", "#d2641e", "#d9d9d9"
MODE_COLOURS = {
    Mode.DISCRETE_STICK_SLIP: "#7a4ca0",
    Mode.CONTINUOUS_STICK_SLIP: "#2c8c5a",
    Mode.DISCRETE_SLIP_SLIP: "#c44e52",
    Mode.CONTINUOUS_SLIP_SLIP: "#1f5fa8",
}
# Periods drawn over time at most; the period panel shows all of them.
TIME_PERIODS = 5
# Periods shown from which the period panel's axis is logarithmic.
LOG_PERIODS = 200


def _stick_spans(time: NDArray[np.float64], stuck: NDArray[np.bool_]) -> list[tuple[float, float]]:
    """(start, end) of each run of samples where the slider sticks."""
    edges = np.diff(np.concatenate([[0], stuck.astype(int), [0]]))
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1
    return [(float(time[a]), float(time[b])) for a, b in zip(starts, ends, strict=True)]


def _broken(path: Trajectory, values: NDArray[np.float64]) -> tuple[NDArray[np.float64], ...]:
    """Time and values with a gap at each pull-back, where the true value is infinite."""
    cut = np.searchsorted(path.time, path.pullbacks)
    cut = cut[(cut > 0) & (cut < len(path.time))]
    return (np.insert(path.time, cut, np.nan), np.insert(values, cut, np.nan))


def _arrows(
    axes: Axes, instants: NDArray[np.float64], directions: tuple[int, ...], gap: float
) -> None:
    """Arrows at the top (+1) or bottom (-1) edge where a value is infinite, as the
    paper's figures draw them; several at one instant are ``gap`` apart, in order."""
    for instant in instants:
        for k, direction in enumerate(directions):
            at = instant + (k - 0.5 * (len(directions) - 1)) * gap
            tip, tail = (0.98, 0.8) if direction > 0 else (0.02, 0.2)
            axes.annotate(
                "",
                xy=(at, tip),
                xytext=(at, tail),
                xycoords=("data", "axes fraction"),
                arrowprops={"arrowstyle": "-|>", "color": ROD, "lw": 1.2},
            )


def _ordinary(path: Trajectory, signal: DriveSignal) -> NDArray[np.bool_]:
    """The samples outside a finite pull-back, where the rod brakes and returns at ±A
    (all of them for the other signals): the pull-back's velocity and acceleration are
    brief excursions however much of the period it takes."""
    if signal.kind != "pullback":
        return np.ones(len(path.time), dtype=bool)
    braking = float(signal.parameters["pullback_acceleration"])
    return ~np.isclose(np.abs(path.rod_acceleration), braking, rtol=1e-9, atol=0.0)


def _largest(*values: NDArray[np.float64]) -> float:
    """The largest magnitude among the finite ``values``; 0 where there are none."""
    finite = np.concatenate([np.abs(v[np.isfinite(v)]) for v in values])
    return float(finite.max()) if len(finite) else 0.0


def _bulk(
    rod: NDArray[np.float64], slider: NDArray[np.float64], ordinary: NDArray[np.bool_]
) -> tuple[float, float] | None:
    """The limits that keep the scale to the bulk of the curves where brief rod
    excursions (a finite pull-back, the ``ordinary`` samples being those outside it)
    would flatten everything else; None where all of the rod fits."""
    finite = rod[np.isfinite(rod)]
    bulk = rod[ordinary & np.isfinite(rod)]
    low, high = np.percentile(bulk if len(bulk) else finite, [2.0, 98.0])
    low, high = min(low, float(np.nanmin(slider))), max(high, float(np.nanmax(slider)))
    span = max(high - low, 1e-300)
    if float(np.max(finite) - np.min(finite)) <= 4.0 * span:
        return None
    return float(low - 0.15 * span), float(high + 0.15 * span)


def _mark_spikes(
    axes: Axes,
    time: NDArray[np.float64],
    rod: NDArray[np.float64],
    limits: tuple[float, float],
    factor: float,
    unit: str,
) -> None:
    """Show ``limits`` only; mark each excursion of the rod beyond them with an arrow and
    the first with its peak value (``rod`` and ``limits`` in the axis' unit of
    :func:`_unit`: SI values divided by ``factor``; ``unit`` the SI unit)."""
    low, high = limits
    axes.set_ylim(low, high)
    beyond = np.where(rod > high, 1, np.where(rod < low, -1, 0))
    edges = np.flatnonzero(np.diff(np.concatenate([[0], beyond != 0, [0]]).astype(int)))
    for k, (start, end) in enumerate(zip(edges[::2], edges[1::2], strict=True)):
        run = slice(start, end)
        peak = start + int(np.nanargmax(np.abs(rod[run])))
        direction = int(beyond[peak])
        tip, tail = (0.98, 0.8) if direction > 0 else (0.02, 0.2)
        where = ("data", "axes fraction")
        axes.annotate(
            "",
            xy=(time[peak], tip),
            xytext=(time[peak], tail),
            xycoords=where,
            arrowprops={"arrowstyle": "-|>", "color": ROD, "lw": 1.2},
        )
        if k == 0:
            axes.annotate(
                f"rod to {si_quantity(float(rod[peak]) * factor, unit, factor)}",
                xy=(time[peak], tail),
                xycoords=where,
                xytext=(4, 0),  # clear of the arrow, on a ground that hides the lines
                textcoords="offset points",
                fontsize=7,
                color=ROD,
                va="center",
                bbox={"boxstyle": "square,pad=0.15", "facecolor": "white", "edgecolor": "none",
                      "alpha": 0.85},
            )  # fmt: skip


def simulation_figure(report: SimulationReport, periods: int | None = None) -> Figure:
    """Rod and slider over the first periods (at most five), and v̄_p over p.

    Parameters
    ----------
    report : SimulationReport
    periods : int, optional
        Periods drawn over time; default: those shown, at most five.
    """
    matplotlib_folder()
    from matplotlib.figure import Figure

    sim = report.simulation
    count = periods or min(sim.shown_periods, TIME_PERIODS)
    path = sim.trajectory(count, samples_per_period=400)
    span = count * path.period
    scale, unit = si_scale(0.999 * span, "s")
    figure = Figure(figsize=(8.0, 10.0), layout="constrained")
    grid = figure.add_gridspec(4, 1, height_ratios=(1.0, 1.0, 1.0, 0.9))
    top = figure.add_subplot(grid[0])
    panels = [top, figure.add_subplot(grid[1], sharex=top), figure.add_subplot(grid[2], sharex=top)]
    t = path.time / scale
    pull = path.pullbacks / scale
    ordinary = _ordinary(path, report.signal)
    quantities = (
        ("x", "m", path.rod_position, path.slider_position, ()),
        ("ẋ", "m/s", path.rod_velocity, path.slider_velocity, (-1,)),
        ("ẍ", "m/s²", path.rod_acceleration, path.slider_acceleration, (-1, 1)),
    )
    for axes, (symbol, si, rod, slider, arrows) in zip(panels, quantities, strict=True):
        limits = _bulk(rod, slider, ordinary) if arrows else None
        largest = _largest(np.array(limits)) if limits else _largest(rod, slider)
        factor, units = si_scale(largest, si)
        for start, end in _stick_spans(t, path.stuck):
            axes.axvspan(start, end, color=STUCK, lw=0, zorder=0)
        if arrows and len(pull):
            rod_t, rod_v = _broken(path, rod)
            axes.plot(rod_t / scale, rod_v / factor, color=ROD, lw=1.6, label="rod")
            _arrows(axes, pull, arrows, 0.008 * span / scale)
        else:
            axes.plot(t, rod / factor, color=ROD, lw=1.6, label="rod")
        axes.plot(t, slider / factor, color=SLIDER, lw=1.6, ls="--", label="slider")
        if limits is not None:
            bounds = (limits[0] / factor, limits[1] / factor)
            _mark_spikes(axes, t, rod / factor, bounds, factor, si)
        axes.set_ylabel(f"{symbol} [{units}]")
        _plain_ticks(axes)
        axes.grid(True, color="#eeeeee", lw=0.6)
        axes.margins(x=0)
        for k in range(1, count):
            axes.axvline(k * path.period / scale, color="#999999", lw=0.6, ls=":")
    if len(pull) and pull.max() > 0.98 * span / scale:  # the arrows of a pull-back that
        top.set_xlim(0.0, 1.02 * span / scale)  # ends the last period, drawn whole
    from matplotlib.patches import Patch

    handles, _ = panels[0].get_legend_handles_labels()
    handles.append(Patch(color=STUCK, label="slider stuck"))
    _legend_above(panels[0], handles)
    panels[-1].set_xlabel(f"t [{unit}]")
    for axes in panels[:-1]:
        axes.tick_params(labelbottom=False)
    _period_panel(figure.add_subplot(grid[3]), report)
    figure.suptitle(_title(report), fontsize=10)
    add_fallback_fonts(figure)
    return figure


def _legend_above(axes: Axes, handles: list[Any], ncols: int | None = None) -> None:
    """The legend in one row (two past four entries; or in ``ncols`` columns) above
    ``axes``, outside it: inside, wherever it went, it covered curves (the converged
    periods of a start-up from above, a rod's peak)."""
    if ncols is None:
        ncols = len(handles) if len(handles) <= 4 else math.ceil(len(handles) / 2)
    axes.legend(
        handles=handles,
        loc="lower left",
        bbox_to_anchor=(0.0, 1.0),
        ncols=ncols,
        fontsize=8,
        frameon=False,
        borderaxespad=0.2,
    )


def _plain_ticks(axes: Axes) -> None:
    """Tick labels as the numbers they are, with no offset added at the axis' end (the
    values drawn read 1-999, in the unit of :func:`_unit`)."""
    from matplotlib.ticker import ScalarFormatter

    for axis in (axes.xaxis, axes.yaxis):
        if isinstance(axis.get_major_formatter(), ScalarFormatter):
            formatter = ScalarFormatter(useOffset=False)
            formatter.set_scientific(False)
            axis.set_major_formatter(formatter)


def _title(report: SimulationReport) -> str:
    from calc.study import describe_signal

    return (
        f"{report.motor.name}: {report.operating_point()}\n{describe_signal(report.signal)}, "
        f"T = {si_quantity(report.simulation.period, 's')}"
    )


def _period_panel(axes: Axes, report: SimulationReport) -> None:
    """Mean velocity of each period over the period number (figure 5 of the paper)."""
    sim = report.simulation
    shown = sim.shown_periods
    p = np.arange(1, shown + 1)
    exact, paper = sim.mean_velocity[:shown], sim.paper_mean_velocity[:shown]
    factor, unit = si_scale(_largest(exact, paper, np.array([sim.velocity])), "m/s")
    exact, paper = exact / factor, paper / factor
    size = 4 if shown <= 60 else 2
    axes.plot(p, exact, "o-", color=SLIDER, ms=size, lw=0.8, label="v̄_p = displacement / T")
    axes.plot(
        p, paper, "s:", color="#777777", ms=size, lw=0.8, mfc="none", label="(v_max + v_min)/2"
    )
    steady = sim.velocity / factor
    levels = [steady]
    axes.axhline(steady, color="black", lw=0.9, label="v̄∞")
    if sim.moves:  # the thresholds of p_q, which a slider that makes no headway has not
        levels.append(report.q * steady)
        axes.axhline(
            levels[1],
            color="black",
            lw=0.7,
            ls="--",
            label=f"{exact_number(report.q)}·v̄∞",
        )
        paper_mean = sim.steady.paper_mean
        if report.startup_criterion == "paper" and abs(paper_mean - sim.velocity) > 1e-9 * abs(
            sim.velocity
        ):  # criterion (60) compares with q times its own steady value, not q·v̄∞
            levels.append(report.q * paper_mean / factor)
            axes.axhline(
                levels[-1],
                color="#777777",
                lw=0.9,
                ls=":",
                label=f"{exact_number(report.q)}·(v_max + v_min)/2 steady",
            )
    axes.set_xlabel("period p")
    axes.set_ylabel(f"mean velocity [{unit}]")
    _plain_ticks(axes)
    axes.grid(True, color="#eeeeee", lw=0.6)
    _legend_above(axes, axes.get_legend_handles_labels()[0])
    _period_axis(axes, shown)
    start = sim.startup_periods(report.startup_criterion)
    if start is not None and start <= shown:
        axes.axvline(start, color="#555555", lw=0.8, ls="-.")
        label = f"p_{exact_number(report.q)} = {start}"
        _startup_label(axes, start, label, (exact, paper), levels)


# The period panel as drawn, in points (8 × 10 in figure): what puts the label of p_q
# where it covers no marker; test_the_start_up_label_covers_no_marker draws it to check.
PANEL_WIDTH, PANEL_HEIGHT, MARKER_RADIUS = 520.0, 127.0, 2.0
LABEL_FONT, LABEL_OFFSET = 8.0, 4.0


def _startup_label(
    axes: Axes,
    start: int,
    text: str,
    velocities: Sequence[NDArray[np.float64]],
    levels: Sequence[float],
) -> None:
    """``text`` right of p_q's line (left of it where the panel ends before the text
    would, as when p_q is the last period shown), at the height where it covers none of
    the ``velocities``' markers (one per period) and crosses neither the lines joining
    them nor the horizontal lines at ``levels``, v̄∞ the first: at the edge of the panel
    away from v̄∞ if free there, else at the other edge, else at the free height nearest
    the first edge; where none is free, the one furthest from the markers. Put on the
    side away from v̄∞ alone, it covered the first period of a start-up from above that
    p_q reaches at once, and the line to the next."""
    axes.get_xlim(), axes.get_ylim()  # the limits autoscaling gives, before they are read
    to_axes = axes.transScale + axes.transLimits  # data -> 0..1 of the panel
    at = float(to_axes.transform((start, 0.0))[0])
    width = (LABEL_OFFSET + 0.56 * LABEL_FONT * len(text)) / PANEL_WIDTH
    leftward = at + width > 1.0 and at > 0.5  # past the right edge, more room on the left
    left, right = (at - width, at) if leftward else (at, at + width)
    reach = MARKER_RADIUS / PANEL_WIDTH
    marks, lines = [], [float(to_axes.transform((start, level))[1]) for level in levels]
    under = np.linspace(left, right, 25)
    for values in velocities:
        p = np.arange(1, len(values) + 1, dtype=float)
        points = to_axes.transform(np.column_stack([p, values]))
        points = points[np.isfinite(points).all(axis=1)]
        x, y = points[:, 0], points[:, 1]
        if not len(x):  # nothing finite: no marker, no line
            continue
        marks.extend(y[(x >= left - reach) & (x <= right + reach)].tolist())
        drawn = (under >= x[0]) & (under <= x[-1])
        lines.extend(np.interp(under[drawn], x, y).tolist())  # the line joining them
    height = 1.1 * LABEL_FONT / PANEL_HEIGHT
    low, high = 0.05, 0.95 - height  # the band's lower edge, at the bottom or the top
    steps = list(np.linspace(low, high, 17))
    away = steps if lines[0] > 0.5 else steps[::-1]  # from the edge away from v̄∞
    order = [away[0], away[-1], *away[1:-1]]  # the edges first, then the heights between

    def clearance(base: float, ys: Sequence[float]) -> float:
        return min((max(base - y, y - base - height, 0.0) for y in ys), default=1.0)

    free = [b for b in order if clearance(b, marks) > 1.5 * MARKER_RADIUS / PANEL_HEIGHT]
    clear = [b for b in free if clearance(b, lines) > 0.0]
    base = float((clear or free or [max(order, key=lambda b: clearance(b, marks))])[0])
    axes.annotate(
        text,
        (start, base),
        xycoords=("data", "axes fraction"),
        xytext=(-LABEL_OFFSET if leftward else LABEL_OFFSET, 0),
        textcoords="offset points",
        fontsize=LABEL_FONT,
        ha="right" if leftward else "left",
        va="bottom",
    )


def _period_axis(axes: Axes, shown: int) -> None:
    """Whole periods 1 to ``shown``; logarithmic beyond :data:`LOG_PERIODS`, where on a
    linear axis a start-up of a few periods is squeezed against the left edge."""
    from matplotlib.ticker import FuncFormatter, MaxNLocator

    if shown > LOG_PERIODS:
        axes.set_xscale("log")
        axes.set_xlim(0.8, 1.25 * shown)
        axes.xaxis.set_major_formatter(FuncFormatter(lambda p, _: f"{p:,.0f}"))
        axes.set_xlabel("period p (logarithmic)")
        return
    axes.set_xlim(0.5, shown + 0.5)
    if shown <= 20:
        axes.set_xticks(np.arange(1, shown + 1))
    else:  # whole periods only: not 2.5, 7.5, ... between them
        axes.xaxis.set_major_locator(MaxNLocator(integer=True))


MAX_TICKS = 20
"""The most numbers of harmonics the study figure's axis labels one by one."""


def study_figure(result: Study) -> Figure:
    """v̄∞ against the number of harmonics, one line per mode, with the ideal signals of
    the same periods (dashed) and the fastest two-sine signal."""
    matplotlib_folder()
    from matplotlib.figure import Figure

    figure = Figure(figsize=(8.0, 5.0), layout="constrained")
    axes = figure.add_subplot()
    speeds = [s for c in result.candidates for s in (c.velocity, c.ideal_velocity) if s]
    factor, unit = si_scale(_largest(np.array(speeds, dtype=float)), "m/s")
    for mode in Mode:
        points = result.of(mode)
        if not points:
            continue
        n = [c.harmonics for c in points]
        colour = MODE_COLOURS[mode]
        axes.plot(
            n,
            [c.velocity / factor for c in points],
            "o-",
            color=colour,
            lw=1.6,
            label=f"Fourier series of {mode.label}",
        )
        axes.plot(  # marked, so that a mode of one N (a dashed line of one point) shows it
            n,
            [(c.ideal_velocity or math.nan) / factor for c in points],
            "_--",
            color=colour,
            lw=0.9,
            ms=8,
            alpha=0.7,
        )
    axes.plot([], [], "_--", color="#777777", lw=0.9, ms=8, label="ideal signal of the same period")
    pair = result.two_sine
    if pair is not None:
        from calc.study import phase_degrees

        # as the table gives them: a half turn as 180°, not -180°
        label = f"two-sine, A₂/A₁ = {pair.ratio:.4g}, φ = {phase_degrees(pair.phase or 0.0)}°"
        axes.plot(
            [pair.harmonics], [pair.velocity / factor], "*", color="black", ms=13, label=label
        )
    winner = result.best("velocity")
    if winner is not None:
        axes.plot(
            [winner.harmonics],
            [winner.velocity / factor],
            "o",
            ms=16,
            mfc="none",
            mec="black",
            lw=1.2,
            label="fastest",
        )
    axes.set_xlabel(
        f"number of harmonics N (fundamental F/N, F = {short_number(result.max_frequency)} Hz)"
    )
    axes.set_ylabel(f"v̄∞ [{unit}]")
    _plain_ticks(axes)
    most = max((c.harmonics for c in result.candidates), default=1)
    if most <= MAX_TICKS:
        axes.set_xticks(range(1, most + 1))
    else:  # a tick at every N ran the labels together at 40 already ("10111213…")
        from matplotlib.ticker import MaxNLocator

        axes.xaxis.set_major_locator(MaxNLocator(MAX_TICKS, integer=True))
        axes.set_xlim(0.5, most + 0.5)  # from N = 1: the margins showed a tick at N = 0
    if all(c.velocity >= 0.0 for c in result.candidates):
        axes.set_ylim(bottom=0.0)
    else:  # a signal that drives the slider backwards (a sine on an inclined rod): shown
        axes.axhline(0.0, color="#444444", lw=0.8)
    axes.grid(True, color="#eeeeee", lw=0.6)
    # in the upper right the legend hid curves (the ideal values of N = 7 to 9 on a
    # vertical lift); above, in two columns, as its labels are long
    _legend_above(axes, axes.get_legend_handles_labels()[0], ncols=2)
    figure.suptitle(
        f"{result.motor.name}: drive signals with no harmonic above "
        f"{short_number(result.max_frequency)} Hz, {result.direction} direction",
        fontsize=10,
    )
    add_fallback_fonts(figure)
    return figure
