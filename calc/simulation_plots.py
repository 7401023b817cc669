"""Figures of `inertia simulate` and `inertia study` (matplotlib, no pyplot state).

:func:`simulation_figure` draws displacement, velocity and acceleration of rod and slider
over time as figures 6-9 of the paper do, with the stick phases shaded and the infinite
velocity and acceleration of an ideal pull-back as arrows, and the mean velocity of each
period over the period number as figure 5 does. :func:`study_figure` draws the velocity
of each mode's Fourier signals against their number of harmonics. Both return a
:class:`matplotlib.figure.Figure` that is not registered with pyplot, so nothing stays
open once it is written.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from calc.modes import Mode, exact_number, kappa_text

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


def _clip_spikes(
    axes: Axes,
    time: NDArray[np.float64],
    rod: NDArray[np.float64],
    slider: NDArray[np.float64],
    unit: str,
    ordinary: NDArray[np.bool_],
) -> None:
    """Keep the scale to the bulk of the curves where brief rod excursions (a finite
    pull-back, the ``ordinary`` samples being those outside it) would flatten everything
    else; mark each clipped excursion with an arrow and the first with its peak value."""
    finite = rod[np.isfinite(rod)]
    bulk = rod[ordinary & np.isfinite(rod)]
    low, high = np.percentile(bulk if len(bulk) else finite, [2.0, 98.0])
    low, high = min(low, float(np.nanmin(slider))), max(high, float(np.nanmax(slider)))
    span = max(high - low, 1e-300)
    if float(np.max(finite) - np.min(finite)) <= 4.0 * span:
        return
    low, high = low - 0.15 * span, high + 0.15 * span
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
                f" rod to {rod[peak]:.4g} {unit}",
                xy=(time[peak], tail),
                xycoords=where,
                fontsize=7,
                color=ROD,
                va="center",
            )


def simulation_figure(report: SimulationReport, periods: int | None = None) -> Figure:
    """Rod and slider over the first periods (at most five), and v̄_p over p.

    Parameters
    ----------
    report : SimulationReport
    periods : int, optional
        Periods drawn over time; default: those shown, at most five.
    """
    from matplotlib.figure import Figure

    sim = report.simulation
    count = periods or min(sim.shown_periods, TIME_PERIODS)
    path = sim.trajectory(count, samples_per_period=400)
    span = count * path.period
    scale, unit = (1e3, "ms") if span > 2e-3 else (1e6, "µs")
    figure = Figure(figsize=(8.0, 10.0), layout="constrained")
    grid = figure.add_gridspec(4, 1, height_ratios=(1.0, 1.0, 1.0, 0.9))
    top = figure.add_subplot(grid[0])
    panels = [top, figure.add_subplot(grid[1], sharex=top), figure.add_subplot(grid[2], sharex=top)]
    t = path.time * scale
    pull = path.pullbacks * scale
    ordinary = _ordinary(path, report.signal)
    quantities = (
        ("x [µm]", "µm", path.rod_position * 1e6, path.slider_position * 1e6, ()),
        ("ẋ [mm/s]", "mm/s", path.rod_velocity * 1e3, path.slider_velocity * 1e3, (-1,)),
        ("ẍ [m/s²]", "m/s²", path.rod_acceleration, path.slider_acceleration, (-1, 1)),
    )
    for axes, (label, units, rod, slider, arrows) in zip(panels, quantities, strict=True):
        for start, end in _stick_spans(t, path.stuck):
            axes.axvspan(start, end, color=STUCK, lw=0, zorder=0)
        if arrows and len(pull):
            rod_t, rod_v = _broken(path, rod)
            axes.plot(rod_t * scale, rod_v, color=ROD, lw=1.6, label="rod")
            _arrows(axes, pull, arrows, 0.008 * span * scale)
        else:
            axes.plot(t, rod, color=ROD, lw=1.6, label="rod")
        axes.plot(t, slider, color=SLIDER, lw=1.6, ls="--", label="slider")
        if arrows:
            _clip_spikes(axes, t, rod, slider, units, ordinary)
        axes.set_ylabel(label)
        axes.grid(True, color="#eeeeee", lw=0.6)
        axes.margins(x=0)
        for k in range(1, count):
            axes.axvline(k * path.period * scale, color="#999999", lw=0.6, ls=":")
    from matplotlib.patches import Patch

    handles, _ = panels[0].get_legend_handles_labels()
    handles.append(Patch(color=STUCK, label="slider stuck"))
    panels[0].legend(handles=handles, loc="upper left", fontsize=8, ncols=3, framealpha=0.9)
    panels[-1].set_xlabel(f"t [{unit}]")
    for axes in panels[:-1]:
        axes.tick_params(labelbottom=False)
    _period_panel(figure.add_subplot(grid[3]), report)
    figure.suptitle(_title(report), fontsize=10)
    return figure


def _title(report: SimulationReport) -> str:
    from calc.study import describe_signal

    return (
        f"{report.motor.name}: {report.mode.label}, κ = {kappa_text(report.kappa)}, "
        f"{report.direction} direction\n{describe_signal(report.signal)}, "
        f"T = {report.simulation.period * 1e6:.4g} µs"
    )


def _period_panel(axes: Axes, report: SimulationReport) -> None:
    """Mean velocity of each period over the period number (figure 5 of the paper)."""
    sim = report.simulation
    shown = sim.shown_periods
    p = np.arange(1, shown + 1)
    exact = sim.mean_velocity[:shown] * 1e3
    paper = sim.paper_mean_velocity[:shown] * 1e3
    size = 4 if shown <= 60 else 2
    axes.plot(p, exact, "o-", color=SLIDER, ms=size, lw=0.8, label="v̄_p = displacement / T")
    axes.plot(
        p, paper, "s:", color="#777777", ms=size, lw=0.8, mfc="none", label="(v_max + v_min)/2"
    )
    axes.axhline(sim.velocity * 1e3, color="black", lw=0.9, label="v̄∞")
    axes.axhline(
        report.q * sim.velocity * 1e3,
        color="black",
        lw=0.7,
        ls="--",
        label=f"{exact_number(report.q)}·v̄∞",
    )
    start = sim.startup_periods(report.startup_criterion)
    if start is not None and start <= shown:
        axes.axvline(start, color="#555555", lw=0.8, ls="-.")
        where = ("data", "axes fraction")
        axes.annotate(
            f" p_{exact_number(report.q)} = {start}", (start, 0.05), xycoords=where, fontsize=8
        )
    axes.set_xlabel("period p")
    axes.set_ylabel("mean velocity [mm/s]")
    axes.set_xlim(0.5, shown + 0.5)
    axes.grid(True, color="#eeeeee", lw=0.6)
    axes.legend(loc="lower right", fontsize=8, ncols=2, framealpha=0.9)
    if shown <= 20:
        axes.set_xticks(p)
    else:  # whole periods only: not 2.5, 7.5, ... between them
        from matplotlib.ticker import MaxNLocator

        axes.xaxis.set_major_locator(MaxNLocator(integer=True))


def study_figure(result: Study) -> Figure:
    """v̄∞ against the number of harmonics, one line per mode, with the ideal signals of
    the same periods (dashed) and the fastest two-sine signal."""
    from matplotlib.figure import Figure

    figure = Figure(figsize=(8.0, 5.0), layout="constrained")
    axes = figure.add_subplot()
    for mode in Mode:
        points = result.of(mode)
        if not points:
            continue
        n = [c.harmonics for c in points]
        colour = MODE_COLOURS[mode]
        axes.plot(
            n,
            [c.velocity * 1e3 for c in points],
            "o-",
            color=colour,
            lw=1.6,
            label=f"Fourier series of {mode.label}",
        )
        axes.plot(
            n,
            [(c.ideal_velocity or math.nan) * 1e3 for c in points],
            "--",
            color=colour,
            lw=0.9,
            alpha=0.7,
        )
    axes.plot([], [], "--", color="#777777", lw=0.9, label="ideal signal of the same period")
    pair = result.two_sine
    if pair is not None:
        label = f"two-sine, A₂/A₁ = {pair.ratio:.3g}, φ = {math.degrees(pair.phase or 0):.0f}°"
        axes.plot([pair.harmonics], [pair.velocity * 1e3], "*", color="black", ms=13, label=label)
    winner = result.best("velocity")
    if winner is not None:
        axes.plot(
            [winner.harmonics],
            [winner.velocity * 1e3],
            "o",
            ms=16,
            mfc="none",
            mec="black",
            lw=1.2,
            label="fastest",
        )
    axes.set_xlabel(f"number of harmonics N (fundamental F/N, F = {result.max_frequency:g} Hz)")
    axes.set_ylabel("v̄∞ [mm/s]")
    axes.set_xticks(range(1, max((c.harmonics for c in result.candidates), default=1) + 1))
    axes.set_ylim(bottom=0.0)
    axes.grid(True, color="#eeeeee", lw=0.6)
    axes.legend(fontsize=8, loc="upper right", framealpha=0.9)
    figure.suptitle(
        f"{result.motor.name}: drive signals with no harmonic above {result.max_frequency:g} Hz",
        fontsize=10,
    )
    return figure
