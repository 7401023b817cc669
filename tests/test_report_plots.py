"""calc.report.plots: figures 6-12 for a motor, reproducible SVG, drawn from Trajectory."""

from __future__ import annotations

import base64
import io
import re
from pathlib import Path

import numpy as np
import pytest

from calc.evaluation import evaluate, sweep
from calc.modes import Mode
from calc.report import plots
from calc.report.context import MOTION_PERIODS_MAX, _kappas, _motion
from calc.trajectory import Trajectory, ideal_trajectory


def svg_of(plot: plots.Plot) -> str:
    prefix = "data:image/svg+xml;base64,"
    assert plot.src.startswith(prefix)
    return base64.b64decode(plot.src[len(prefix) :]).decode("utf-8")


@pytest.fixture(scope="module")
def motion(paper_motor):  # type: ignore[no-untyped-def]
    trajectories, titles, apart, figures_apart = _motion(evaluate(paper_motor), paper_motor)
    assert not apart
    assert not figures_apart
    return trajectories, titles


def test_svg_is_reproducible_and_undated(paper_motor, motion) -> None:  # type: ignore[no-untyped-def]
    trajectories, titles = motion
    first = plots.motion_plot(trajectories, titles, "alt")
    again = plots.motion_plot(trajectories, titles, "alt")
    assert first.src == again.src
    svg = svg_of(first)
    assert "<dc:date>" not in svg
    assert not re.search(r"\b20\d\d-\d\d-\d\d", svg)  # no date anywhere
    # the ids come from the fixed salt, not from chance: another salt, other ids
    other = svg_of(plots.motion_plot(trajectories, titles, "alt", salt="other"))
    assert re.findall(r'id="(p[0-9a-f]+)"', svg) != re.findall(r'id="(p[0-9a-f]+)"', other)
    assert (first.width_mm, first.height_mm) == plots.MOTION_SIZE
    evaluation = evaluate(paper_motor)
    kappa = plots.kappa_plot([sweep(paper_motor, _kappas(paper_motor))], [evaluation], "k")
    assert (
        kappa.src
        == plots.kappa_plot([sweep(paper_motor, _kappas(paper_motor))], [evaluation], "k").src
    )


# What a user's matplotlibrc may say, each changing the datasheet's figures before:
# usetex made them fail where LaTeX is not installed (RuntimeError, a "bug" of the
# datasheet), a dark face hid the black lines, and the others changed lines and text.
USERS_SETTINGS = {
    "text.usetex": True,
    "axes.facecolor": "black",
    "lines.linewidth": 5.0,
    "font.family": ["serif"],
    "svg.fonttype": "path",
    "svg.hashsalt": "mine",
}


def test_the_figures_are_the_same_whatever_matplotlib_is_set_to(paper_motor, motion) -> None:  # type: ignore[no-untyped-def]
    """A datasheet's figures are drawn over matplotlib's own defaults, not over the
    settings of the process (a matplotlibrc, or a script's): the same SVG either way, and
    the settings are left as they were."""
    import matplotlib

    trajectories, titles = motion
    evaluation = evaluate(paper_motor)
    sweeps = [sweep(paper_motor, _kappas(paper_motor))]
    plain = (
        plots.motion_plot(trajectories, titles, "alt"),
        plots.kappa_plot(sweeps, [evaluation], "k"),
    )
    with matplotlib.rc_context(USERS_SETTINGS):
        theirs = (
            plots.motion_plot(trajectories, titles, "alt"),
            plots.kappa_plot(sweeps, [evaluation], "k"),
        )
        assert {k: matplotlib.rcParams[k] for k in USERS_SETTINGS} == USERS_SETTINGS
    assert [p.src for p in theirs] == [p.src for p in plain]


def test_no_figure_is_left_open(paper_motor) -> None:  # type: ignore[no-untyped-def]
    import matplotlib.pyplot as plt

    from calc.report.context import build_datasheet

    build_datasheet(paper_motor)
    assert plt.get_fignums() == []


def _figure():  # type: ignore[no-untyped-def]
    from matplotlib.figure import Figure

    return Figure(figsize=(plots.MOTION_SIZE[0] * plots.MM, plots.MOTION_SIZE[1] * plots.MM))


def test_pullbacks_and_stick_phases_are_marked(paper_motor) -> None:  # type: ignore[no-untyped-def]
    acc = paper_motor.accelerations()
    a_r = float(acc.a0_plus)
    path = ideal_trajectory(Mode.CONTINUOUS_STICK_SLIP, 25e-6, a_r, acc.ad_plus, acc.ad_minus, 4)
    figure = _figure()
    plots.draw_motion_blocks(figure, [path], ["Figure 7"])
    x_axes, v_axes, a_axes = figure.axes
    ms = 1e-3  # the time axis is in ms for a span of 2.5 ms
    from matplotlib.patches import PathPatch

    def dotted(ax):  # type: ignore[no-untyped-def]
        (line,) = [line for line in ax.lines if line.get_color() == plots.PULLBACK]
        return line

    expected = path.pullbacks[path.pullbacks <= path.time[-1]] / ms
    for ax in figure.axes:
        x = np.asarray(dotted(ax).get_xdata(), dtype=float)
        np.testing.assert_allclose(np.unique(x[~np.isnan(x)]), expected)
    # one shaded interval per stick phase: the first acceleration phase and one per period
    (shading,) = [p for p in x_axes.patches if isinstance(p, PathPatch)]
    runs = np.flatnonzero(np.diff(np.concatenate([[0], path.stuck.astype(int), [0]])))
    closed = shading.get_path().codes.tolist().count(shading.get_path().CLOSEPOLY)
    assert closed == len(runs) // 2 == 4
    # arrows: rod velocity -inf at each pull-back, rod acceleration -inf and +inf
    markers = [line.get_marker() for line in v_axes.lines + a_axes.lines if line.get_marker()]
    assert sorted(str(m) for m in markers if m != "None") == ["^", "v", "v"]


def test_the_rod_lines_break_at_the_pullbacks_only(paper_motor) -> None:  # type: ignore[no-untyped-def]
    acc = paper_motor.accelerations()
    path = ideal_trajectory(
        Mode.DISCRETE_STICK_SLIP, 25e-6, float(acc.a0_plus), acc.ad_plus, acc.ad_minus, 3
    )
    figure = _figure()
    plots.draw_motion_blocks(figure, [path], ["Figure 6"])
    _, v_axes, _ = figure.axes
    rod_velocity = v_axes.lines[0].get_ydata()
    assert np.count_nonzero(np.isnan(rod_velocity)) == 3
    # the drawn line, corners only, still passes through every sample of the trajectory
    t = np.asarray(v_axes.lines[1].get_xdata(), dtype=float)
    v = np.asarray(v_axes.lines[1].get_ydata(), dtype=float)
    np.testing.assert_allclose(
        np.interp(path.time / 1e-3, t, v), path.slider_velocity / 1e-3, atol=1e-9
    )
    assert len(t) < len(path.time) / 5


def test_a_finite_pullback_is_drawn_as_sampled() -> None:
    """A simulated actuator pulls back in finite time: no jump, no gap, no stick shading."""
    time = np.linspace(0.0, 2e-3, 401)
    phase = (time % 1e-3) / 1e-3
    rod = np.where(phase < 0.8, 25e-6 * (phase / 0.8) ** 2, 25e-6 * (1 - (phase - 0.8) / 0.2))
    slider = 20e-6 * time / 1e-3
    zeros = np.zeros_like(time)
    path = Trajectory(
        mode=Mode.DISCRETE_SLIP_SLIP, time=time, rod_position=rod,
        rod_velocity=np.gradient(rod, time), rod_acceleration=zeros, slider_position=slider,
        slider_velocity=np.gradient(slider, time), slider_acceleration=zeros,
        stuck=np.zeros_like(time, dtype=bool), period=1e-3, pullbacks=np.array([0.9e-3, 1.9e-3]),
    )  # fmt: skip
    figure = _figure()
    plots.draw_motion_blocks(figure, [path], ["simulated"])
    x_axes, v_axes, a_axes = figure.axes
    assert not np.isnan(v_axes.lines[0].get_ydata()).any()
    arrows = [line for line in v_axes.lines + a_axes.lines if line.get_marker() in ("v", "^")]
    assert arrows == []  # nothing is infinite
    assert not x_axes.patches  # no stick phase


def test_kappa_figure_regions_and_operating_points(paper_motor) -> None:  # type: ignore[no-untyped-def]
    from matplotlib.figure import Figure

    positive = evaluate(paper_motor, slip_slip_kappa=3.0)
    negative = evaluate(paper_motor, direction="negative", slip_slip_kappa=3.0)
    kappas = np.linspace(0.05, 4, 50)
    sweeps = [sweep(paper_motor, kappas), sweep(paper_motor, kappas, direction="negative")]
    figure = Figure(figsize=(7, 6))
    plots.draw_kappa(figure, sweeps, [positive, negative])
    velocity_axes = figure.axes[0]
    (region,) = list(velocity_axes.patches)
    assert region.get_x() == 0
    assert region.get_width() == 1
    points = [line for line in velocity_axes.lines if line.get_marker() == "o"]
    rings = [p for p in points if p.get_markerfacecolor() == "none"]
    shown = sorted((float(p.get_xdata()[0]), float(p.get_ydata()[0])) for p in rings)
    expected = sorted((r.kappa, r.velocity / 1e-3) for e in (positive, negative) for r in e.modes)
    np.testing.assert_allclose(shown, expected)
    dashed = [line for line in velocity_axes.lines if line.get_linestyle() == "--"]
    assert len(dashed) == 4  # the four modes in the negative direction
    texts = [t.get_text() for ax in figure.axes for t in ax.texts]
    assert "stick-slip (κ ≤ 1)" in texts
    assert "slip-slip (κ > 1)" in texts


def test_close_operating_points_show_each() -> None:
    """The vertical lift's four stick-slip points of figure 11 lie within 0.7 ms, their
    circles overlapping: every ring is drawn over every circle's white, none hidden."""
    from matplotlib.figure import Figure

    from calc import load_motor

    lift = load_motor(Path(__file__).parent.parent / "motors" / "vertical-lift.yaml")
    evaluations = [evaluate(lift), evaluate(lift, direction="negative")]
    kappas = np.linspace(0.05, 4, 50)
    sweeps = [sweep(lift, kappas), sweep(lift, kappas, direction="negative")]
    figure = Figure(figsize=(7, 6))
    plots.draw_kappa(figure, sweeps, evaluations)
    startup_axes = figure.axes[1]
    points = [line for line in startup_axes.lines if line.get_marker() == "o"]
    drawn = [p for _, p in sorted(enumerate(points), key=lambda ip: (ip[1].get_zorder(), ip[0]))]
    rings = [i for i, p in enumerate(drawn) if p.get_markerfacecolor() == "none"]
    whites = [i for i, p in enumerate(drawn) if p.get_markerfacecolor() != "none"]
    assert len(rings) == 8  # four modes, two directions
    assert max(whites) < min(rings)


def test_decades_hold_the_border_of_the_families() -> None:
    assert plots._decades(0.025, 1.25e9) == [1, 100, 1e4, 1e6, 1e8]
    assert plots._decades(5e-10, 4) == [1e-8, 1e-6, 1e-4, 0.01, 1]
    assert plots._decades(0.05, 63) == [0.1, 1, 10]
    for low, high in ((1e-12, 1e12), (0.01, 1e5), (3e-7, 2.0)):
        decades = plots._decades(low, high)
        assert 1.0 in decades
        assert len(decades) <= 9
        assert low <= decades[0]
        assert decades[-1] <= high


def test_decade_labels_are_text() -> None:
    labels = [plots._decade(10.0**e) for e in (-9, -3, -2, 0, 3, 4, 9)]
    assert labels == ["10⁻⁹", "10⁻³", "0.01", "1", "1000", "10⁴", "10⁹"]
    assert plots._decade(10.0**-5 * (1 + 1e-12)) == "10⁻⁵"  # a decade off by rounding


@pytest.mark.parametrize(
    ("drive", "log", "log_values"),
    [
        ("", False, (False, False, False)),  # the paper's motor: as in the paper
        ("drive:\n  slip_slip_kappa: 16\n", False, (False, False, False)),  # 0.05 to 20
        ("drive:\n  slip_slip_kappa: 50\n", True, (False, False, False)),
        ("drive:\n  slip_slip_kappa: 1e9\n", True, (True, True, True)),
        ("drive:\n  stick_slip_kappa: 1e-9\n", True, (True, True, False)),
    ],
)
def test_a_log_kappa_axis_where_kappas_span_decades(
    drive: str, log: bool, log_values: tuple[bool, bool, bool]
) -> None:
    from conftest import PAPER_MOTOR
    from matplotlib.figure import Figure

    from calc.motorfile import parse_motor

    text = PAPER_MOTOR.read_text(encoding="utf-8")
    motor = parse_motor(re.sub(r"(?ms)^drive:.*?(?=^\S|\Z)", "", text) + drive, "m.yaml")
    kappas = _kappas(motor)
    assert kappas.min() <= min(motor.drive.stick_slip_kappa, 0.05)
    assert kappas.max() >= motor.drive.slip_slip_kappa
    border = np.nextafter(1.0, 2.0)  # where the slip-slip curves begin
    assert border in kappas
    grid = kappas[kappas != border]
    steps = np.diff(np.log(grid) if log else grid)
    stick = grid[1:] <= 1.0  # evenly spaced on the axis drawn, in each region
    np.testing.assert_allclose(steps[stick], steps[stick][0], rtol=1e-9)
    np.testing.assert_allclose(steps[~stick], steps[~stick][-1], rtol=1e-9)
    figure = Figure(figsize=(7, 6))
    evaluation = evaluate(motor)
    plots.draw_kappa(figure, [sweep(motor, kappas)], [evaluation])
    assert [ax.get_xscale() for ax in figure.axes] == ["log" if log else "linear"] * 3
    assert [ax.get_yscale() == "log" for ax in figure.axes] == list(log_values)
    units = [ax.get_ylabel() for ax in figure.axes[:2]]
    if log_values[0]:  # a log value axis is in SI units, whatever the largest value
        assert units[0] == "velocity [m/s]"
    if log_values[1]:
        assert units[1] == "start-up time [s]"
    (region,) = figure.axes[0].patches  # the stick-slip region, from the left edge to 1
    corners = region.get_path().transformed(region.get_patch_transform()).vertices
    left, right = float(corners[:, 0].min()), float(corners[:, 0].max())
    assert (left, right) == pytest.approx((kappas.min() if log else 0.0, 1.0))
    assert figure.axes[0].get_xlim() == pytest.approx((kappas.min() if log else 0.0, kappas.max()))
    figure.canvas.draw()  # the tick labels are made in drawing
    labels = [
        t.get_text() for ax in figure.axes for t in ax.get_xticklabels() + ax.get_yticklabels()
    ]
    assert not any("$" in label for label in labels)  # text, never mathtext
    if log:
        assert "1" in [t.get_text() for t in figure.axes[-1].get_xticklabels()]
    # each region's label lies within the region (to 1 mm), or is left out where the
    # region is narrower than the label
    ax = figure.axes[-1]
    left, right = ax.get_window_extent().x0, ax.get_window_extent().x1
    border = ax.transData.transform((1.0, 0.0))[0]
    mm = figure.dpi / 25.4
    labels = {t.get_text(): t.get_window_extent() for t in ax.texts if "κ" in t.get_text()}
    for text, (a, b) in zip(plots.REGION_LABELS, ((left, border), (border, right)), strict=True):
        if text in labels:
            assert a - mm <= labels[text].x0 < labels[text].x1 <= b + mm, text
        else:
            assert b - a < 1.2 * plots.REGION_LABEL_WIDTH * (right - left), text
    expected = {"": 2, "16": 1, "50": 2, "1e9": 1, "1e-9": 1}[drive.rpartition(" ")[2].strip()]
    assert len(labels) == expected


@pytest.mark.parametrize("pullback_time", [0.0, 50e-6])
def test_a_simulated_trajectory_is_drawn(paper_motor, pullback_time: float) -> None:  # type: ignore[no-untyped-def]
    """The simulator's Trajectory: an ideal pull-back breaks the rod's lines and gets its
    arrows; a pull-back of 50 us is a steep but finite slope, drawn as simulated."""
    from calc.signals import ideal_signal, pullback_signal
    from calc.simulation import simulate

    acc = paper_motor.accelerations()
    a_r = 2 * float(acc.a0_plus)
    mode = Mode.CONTINUOUS_SLIP_SLIP
    signal = (
        pullback_signal(mode, 25e-6, a_r, pullback_time)
        if pullback_time
        else ideal_signal(mode, 25e-6, a_r, float(acc.ad_plus), float(acc.ad_minus))
    )
    path = simulate(signal, acc).trajectory(periods=4, samples_per_period=40)
    figure = _figure()
    plots.draw_motion_blocks(figure, [path], ["simulated"])
    _, v_axes, a_axes = figure.axes
    gaps = int(np.count_nonzero(np.isnan(v_axes.lines[0].get_ydata())))
    arrows = [line for line in v_axes.lines + a_axes.lines if line.get_marker() in ("v", "^")]
    if pullback_time:
        assert (gaps, arrows) == (0, [])
    else:
        inside = int(np.count_nonzero(path.pullbacks < path.time[-1]))
        assert gaps == inside == 3
        assert len(arrows) == 3


def matplotlib_svg(trajectories, titles, *, grid: bool = False) -> bytes:  # type: ignore[no-untyped-def]
    """Figures 6-9 as matplotlib writes them for the datasheet (or with grid lines,
    which come between the ticks), before :func:`plots.lean_svg`."""
    with plots._figure(*plots.MOTION_SIZE, "test", **{"axes.grid": grid}) as figure:
        plots.draw_motion_blocks(figure, trajectories, titles)
        buffer = io.BytesIO()
        figure.savefig(buffer, format="svg", metadata={"Date": None})
    return buffer.getvalue()


@pytest.fixture(scope="module", params=["figures 6-9", "figures 6-9 on a grid", "figures 10-12"])
def written(request, paper_motor, motion) -> bytes:  # type: ignore[no-untyped-def]
    """A datasheet figure as matplotlib writes it, before :func:`plots.lean_svg`."""
    if request.param == "figures 10-12":
        with pytest.MonkeyPatch.context() as patch:
            patch.setattr(plots, "lean_svg", lambda svg: svg)
            plot = plots.kappa_plot(
                [sweep(paper_motor, _kappas(paper_motor))], [evaluate(paper_motor)], "k"
            )
        return base64.b64decode(plot.src.split(",", 1)[1])
    return matplotlib_svg(*motion, grid=request.param.endswith("grid"))


def resolved(svg: bytes, part: str = "all") -> list[tuple[str, dict[str, str], str]]:
    """Each SVG element but the bare groups and the stylesheet, with the attributes it
    ends up with: its own, those of a ``*`` rule over them, its style attribute over
    both (split here by hand, independently of calc.report.plots). ``part``: "all",
    "defs" (the elements within a <defs>) or "drawn" (the others)."""
    from xml.etree import ElementTree

    def split(text: str) -> dict[str, str]:
        pairs = (d.split(":", 1) for d in text.split(";") if d.strip())
        return {name.strip(): value.strip() for name, value in pairs}

    root = ElementTree.fromstring(svg)
    sheets = [e.text or "" for e in root.iter() if e.tag.endswith("}style")]
    universal = {k: v for t in sheets for k, v in split(t.strip()[2:-1]).items()}
    defined = {id(e) for d in root.iter() if d.tag.endswith("}defs") for e in d.iter()}
    return [
        (e.tag, {**{k: v for k, v in e.attrib.items() if k != "style"}, **universal,
                 **split(e.get("style", ""))}, (e.text or "").strip())
        for e in root.iter()
        if e.tag.startswith("{http://www.w3.org/2000/svg}")
        and not e.tag.endswith("}style")
        and not (e.tag.endswith("}g") and e.attrib.keys() <= {"id"})
        and (part == "all" or (id(e) in defined) == (part == "defs"))
    ]  # fmt: skip


def unturned(element: tuple[str, dict[str, str], str]) -> tuple[str, dict[str, str], str]:
    """The element without a turn by 0 degrees, matplotlib's transform of a level text."""
    tag, attrib, text = element
    if re.fullmatch(r"rotate\(-?0 [-\d.]+ [-\d.]+\)", attrib.get("transform", "")):
        attrib = {k: v for k, v in attrib.items() if k != "transform"}
    return tag, attrib, text


USE = "{http://www.w3.org/2000/svg}use"
HREF = "{http://www.w3.org/1999/xlink}href"
NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def test_the_lean_svg_has_the_same_drawing(written: bytes) -> None:
    """The drawing elements, the values they end up with and their order are those
    matplotlib wrote, and so are the definitions, now ahead of them; only the groups
    that carry nothing but an id, the stylesheet, the style attributes and the turns of
    texts by 0 degrees are gone, and the <use> of markers are paths (next test)."""
    from xml.etree import ElementTree

    lean = plots.lean_svg(written)
    before, after = ElementTree.fromstring(written), ElementTree.fromstring(lean)
    assert b"*{stroke-linejoin: round; stroke-linecap: butt}" in written  # what is replaced
    assert sum(e.tag.endswith("}g") for e in before.iter()) > 100  # matplotlib's wrappers
    assert b'transform="rotate(-0 ' in written  # what goes from the texts
    assert b"rotate(-0 " not in lean
    assert b"rotate(-90 " in lean  # the turned ones keep their turn
    for part in ("defs", "drawn"):
        kept = [unturned(e) for e in resolved(written, part) if e[0] != USE]
        inserted = list(resolved(lean, part))
        assert len(kept) > 10
        for element in kept:  # kept is inserted, in order, with the marks' paths in between
            while inserted and inserted[0] != element:
                assert inserted.pop(0)[0].endswith("}path")
            assert inserted.pop(0) == element
    tags = [e.tag.rpartition("}")[2] for e in after]
    assert tags.index("path") > max(i for i, tag in enumerate(tags) if tag == "defs")
    groups = [e for e in after.iter() if e.tag.endswith("}g")]
    assert groups
    assert all(e.attrib.keys() - {"id"} for e in groups)  # the groups that do something
    assert not [e for e in after.iter() if e.tag.endswith("}style") or "style" in e.attrib]


def marks(svg: bytes) -> list[tuple[tuple[tuple[str, str], ...], str, tuple[float, ...]]]:
    """Every mark drawn by a <use> of a marker, or by a path that is not in the other
    SVG: (attributes but d, the commands of its path, its coordinates) in a sorted list,
    with the marker moved by the use's x, y (computed here from the numbers alone)."""
    elements = resolved(svg)
    defs = {a["id"]: a for tag, a, _ in elements if tag.endswith("}path") and "id" in a}
    found = []
    for tag, attrib, _ in elements:
        if tag == USE:
            marker = defs[attrib[HREF].removeprefix("#")]
            offset = float(attrib.get("x", 0)), float(attrib.get("y", 0))
            numbers = [float(n) for n in NUMBER.findall(marker["d"])]
            moved = tuple(round(v + offset[i % 2], 6) + 0.0 for i, v in enumerate(numbers))
            shared = {k: v for k, v in attrib.items() if k not in (HREF, "x", "y")}
            shared |= {k: v for k, v in marker.items() if k not in ("id", "d")}
            commands = "".join(re.findall(r"[A-Za-z]", marker["d"]))
            found.append((tuple(sorted(shared.items())), commands, moved))
    return sorted(found)


def test_markers_are_drawn_as_one_path_per_run(written: bytes) -> None:
    """Ticks and arrows: every <use> matplotlib wrote is a copy of its marker, moved to
    its place, in a path of the lean SVG with the same attributes."""
    lean = plots.lean_svg(written)
    expected = marks(written)
    assert len(expected) > 30  # ticks of every axes, arrows at the pull-backs, circles
    assert b"<use" not in lean
    before = resolved(written)
    paths = [(a, t) for tag, a, t in resolved(lean) if tag.endswith("}path") and "id" not in a
             and (tag, a, t) not in before]  # fmt: skip
    assert 0 < len(paths) <= len(expected)
    if b"stroke: #e3e3e3" not in written:  # no grid lines between the ticks
        assert len(paths) < len(expected) / 4  # runs, not one path per mark
    drawn = []
    for attrib, _ in paths:  # split each merged path into marks of its marker's length
        shared = tuple(sorted((k, v) for k, v in attrib.items() if k != "d"))
        marker = next(e for e in expected if e[0] == shared)
        numbers = [float(n) + 0.0 for n in NUMBER.findall(attrib["d"])]
        commands = "".join(re.findall(r"[A-Za-z]", attrib["d"]))
        size, letters = len(marker[2]), len(marker[1])
        assert commands == marker[1] * (len(numbers) // size)
        drawn += [(shared, commands[:letters], tuple(numbers[i : i + size]))
                  for i in range(0, len(numbers), size)]  # fmt: skip
    assert sorted(drawn) == expected


def two_marks(
    between: str = "",
    *,
    second: str = 'x="20"',
    use: str = 'fill="#000"',
    marker: str = 'stroke="#000"',
    wrap: str = "",
) -> str:
    """An SVG of two <use> of one marker (a 2.5 long stroke), ``between`` them."""
    marks = (f'<use xlink:href="#m" x="1" y="2" {use}/>{between}'
             f'<use xlink:href="#m" {second} y="2" {use}/>')  # fmt: skip
    return plots.lean_svg((
        '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink">'
        f'<defs><path id="m" d="M 0 0 L -2.5 0.5" {marker}/></defs>'
        + (f"<g {wrap}>{marks}</g>" if wrap else marks) + "</svg>"
    ).encode()).decode()  # fmt: skip


MERGED = '<path d="M 1 2 L -1.5 2.5 M 20 2 L 17.5 2.5" fill="#000" stroke="#000"'
FIRST, SECOND = (
    '<path d="M 1 2 L -1.5 2.5" fill="#000" stroke="#000"',
    '<path d="M 20 2 L 17.5 2.5"',
)


@pytest.mark.parametrize(
    ("between", "merged"),
    [
        ("", True),
        ('<text x="9" y="30" font-size="5px">1</text>', True),  # a tick label, set off
        ('<text x="9" y="30" font-size="5px" transform="rotate(-0 9 30)">1</text>', True),
        ('<text x="12" y="6" font-size="5px">10</text>', False),  # over the second mark
        ('<text x="9" y="30">1</text>', False),  # no font size: no telling where it is
        ('<text x="9" y="30" font-size="5px" transform="rotate(90 9 30)">1</text>', False),
        ('<path d="M 0 0 L 9 9"/>', False),  # a line drawn over the first mark
        ('<g clip-path="url(#c)"/>', False),
    ],
)
def test_a_run_of_marks_ends_where_the_drawing_could_change(between: str, merged: bool) -> None:
    lean = two_marks(between)
    assert "<use" not in lean
    if merged:
        assert MERGED in lean
    else:
        assert FIRST in lean
        assert SECOND in lean


@pytest.mark.parametrize(
    "case",
    [
        {"second": 'x="3"'},  # the two marks overlap: paint order and fill rule would tell
        {"wrap": 'fill-rule="evenodd"'},  # inherited: an overlap would be a hole
        {"wrap": 'fill-opacity="0.5"'},
        {"between": "<style>use {fill: red}</style>"},  # a stylesheet that stays
    ],
)
def test_marks_are_not_merged_where_they_could_draw_otherwise(case: dict[str, str]) -> None:
    lean = two_marks(**case)
    assert MERGED.split(" fill=")[0] not in lean


def test_unfilled_marks_are_merged_too() -> None:
    """The rings of the operating points (a face of "none", fill-opacity 0) paint
    nothing inside: they are merged as the opaque marks are."""
    lean = two_marks(use='fill="#000" fill-opacity="0"')
    assert "<use" not in lean
    assert '<path d="M 1 2 L -1.5 2.5 M 20 2 L 17.5 2.5" fill="#000" fill-opacity="0"' in lean


def test_the_markers_attributes_win_over_the_uses() -> None:
    """A marker's own attributes override those it inherits from the <use>."""
    lean = two_marks(use='fill="#000" stroke="#f00" stroke-width="0.5"')
    assert '<path d="M 1 2 L -1.5 2.5 M 20 2 L 17.5 2.5" fill="#000" stroke="#000" ' \
        'stroke-width="0.5"' in lean  # fmt: skip


@pytest.mark.parametrize(
    ("marker", "use"),
    [
        ('d="M 0 0 l 1 1"', 'x="1"'),  # relative coordinates
        ('d="M 0 0 H 3"', 'x="1"'),  # a command with one number
        ('d="M 0 0 L 1 1" transform="scale(2)"', 'x="1"'),
        ('d="M 0 0 L 1 1"', 'x="1" opacity="0.5"'),  # would change where marks overlap
        ('d="M 0 0 L 1 1"', 'x="1" stroke-dasharray="1,1"'),
        ('d="M 0 0 L 1 1"', 'x="1" transform="rotate(9)"'),
        ('d="M 0 0 L 1 1"', 'x="1mm"'),
        ('d="M 0 0 L 1 1"', 'x="nan"'),
        ('d="M 0 0 L 1 1"', 'x="1_0"'),
    ],
)
def test_a_marker_of_another_form_stays_a_use(marker: str, use: str) -> None:
    svg = (
        '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink">'
        f'<defs><path id="m" {marker}/></defs><use xlink:href="#m" {use}/>'
        f'<use xlink:href="#m" {use}/></svg>'
    ).encode()
    assert plots.lean_svg(svg).count(b"<use") == 2


def test_an_svg_of_another_form_keeps_its_styles() -> None:
    svg = (
        b'<svg xmlns="http://www.w3.org/2000/svg"><defs><style>path{fill: red}</style></defs>'
        b'<g id="a"><path d="M 0 0 L 1 1" style="stroke: blue"/></g></svg>'
    )
    lean = plots.lean_svg(svg)
    assert b"<style>path{fill: red}</style>" in lean
    assert b'style="stroke: blue"' in lean
    assert b'<g id="a">' not in lean  # still flattened


def test_weasyprint_draws_the_lean_svg_pixel_for_pixel(written: bytes, tmp_path) -> None:  # type: ignore[no-untyped-def]
    """Both SVGs made into PDF pages by WeasyPrint and rasterised by pdftoppm."""
    from conftest import rasterised
    from PIL import ImageChops
    from weasyprint import HTML

    pictures = []
    for name, svg in (("written", written), ("lean", plots.lean_svg(written))):
        html = f'<img src="{plots.svg_data_url(svg)}" style="width: 178mm">'
        (page,) = rasterised(HTML(string=html).write_pdf(), tmp_path, name, 110)
        pictures.append(page)
    assert pictures[0].getbbox() is not None  # something is drawn
    assert ImageChops.difference(*pictures).getbbox() is None


def test_a_figure_drawn_again_is_as_new(paper_motor) -> None:  # type: ignore[no-untyped-def]
    """Kept figures drawn for one motor, then another (other scales and units, one or
    both directions, three or four blocks), give the SVG of new figures."""
    from test_datasheet_motors import INCLINED

    from calc.motorfile import parse_motor

    other = parse_motor(INCLINED.replace("stroke: 20 um", "stroke: 3 mm"), "inclined.yaml")

    def figures(motor, directions) -> list[str]:  # type: ignore[no-untyped-def]
        evaluations = [evaluate(motor, direction=d) for d in directions]
        sweeps = [sweep(motor, _kappas(motor), direction=d) for d in directions]
        srcs = [plots.kappa_plot(sweeps, evaluations, "k").src]
        for evaluation in evaluations:
            trajectories, titles, _, _ = _motion(evaluation, motor)
            srcs.append(plots.motion_plot(trajectories, titles, "m").src)
            srcs.append(plots.motion_plot(trajectories[:3], titles[:3], "m").src)
        return srcs

    plots._DRAWN.clear()
    new_other = figures(other, ("positive", "negative"))
    plots._DRAWN.clear()
    new_paper = figures(paper_motor, ("positive",))
    kept = dict(plots._DRAWN)
    assert len(kept) == 3  # figures 10-12, figures 6-9 in four blocks and in three
    assert figures(other, ("positive", "negative")) == new_other
    assert figures(paper_motor, ("positive",)) == new_paper
    assert all(plots._DRAWN[key] is figure for key, figure in kept.items())  # drawn again


def test_a_log_kappa_figure_drawn_again_is_as_new() -> None:
    """The figure kept for a log kappa axis, drawn for a motor with log value axes and
    then for one with linear ones (and back), gives the SVG of a new figure each time."""
    from test_datasheet_motors import INCLINED

    from calc.motorfile import parse_motor

    wide, wider = (
        parse_motor(INCLINED.replace("slip_slip_kappa: 3", f"slip_slip_kappa: {k}"), "m.yaml")
        for k in (50, "1e9")
    )

    def figure(motor):  # type: ignore[no-untyped-def]
        return plots.kappa_plot([sweep(motor, _kappas(motor))], [evaluate(motor)], "k").src

    plots._DRAWN.clear()
    new_wide = figure(wide)
    plots._DRAWN.clear()
    new_wider = figure(wider)
    assert list(plots._DRAWN) == [(*plots.KAPPA_SIZE, "kappa", True)]
    assert figure(wide) == new_wide
    assert figure(wider) == new_wider
    assert figure(wide) == new_wide


@pytest.fixture(scope="module")
def far_apart():  # type: ignore[no-untyped-def]
    """A motor whose slip-slip periods are some 10⁴ times shorter than its stick-slip
    ones (kappa = 1 and 1e9), its evaluation and figures 6-9's trajectories."""
    from test_datasheet_motors import INCLINED

    from calc.motorfile import parse_motor

    text = INCLINED.replace("stick_slip_kappa: 0.8", "stick_slip_kappa: 1")
    motor = parse_motor(text.replace("slip_slip_kappa: 3", "slip_slip_kappa: 1e9"), "far.yaml")
    evaluation = evaluate(motor)
    return motor, evaluation, _motion(evaluation, motor)


def test_rows_get_spans_of_their_own_where_periods_are_far_apart(far_apart) -> None:  # type: ignore[no-untyped-def]
    _, evaluation, (trajectories, titles, apart, figures_apart) = far_apart
    assert apart
    assert not figures_apart
    assert titles[3] == "Figure 9 · continuous slip-slip, κ = 1e9"
    for result, path in zip(evaluation.modes, trajectories, strict=True):
        assert path.time[-1] >= result.period * (1 - 1e-9)  # a whole period at least
    # within a family, one span: the shorter trajectory of each row sets it
    stick, slip = (min(p.time[-1] for p in row) for row in (trajectories[:2], trajectories[2:]))
    assert stick > 1000 * slip


def test_rows_apart_have_scales_and_time_axes_of_their_own(far_apart) -> None:  # type: ignore[no-untyped-def]
    _, _, (trajectories, titles, _, _) = far_apart
    with plots._figure(*plots.MOTION_APART_SIZE, "test") as figure:
        plots.draw_motion_blocks(figure, trajectories, titles, rows_apart=True)
        figure.canvas.draw()
    blocks = [figure.axes[i : i + 3] for i in range(0, 12, 3)]
    time_labels = [block[-1].get_xlabel() for block in blocks]
    assert time_labels == ["time t [ms]", "time t [ms]", "time t [ns]", "time t [ns]"]
    for block in blocks:  # every block has time ticks under its lowest plot
        assert any(t.get_text() for t in block[-1].get_xticklabels())
    units = [blocks[i][2].get_ylabel() for i in (0, 2)]
    assert units == ["acceleration [m/s²]", "acceleration [10⁹ m/s²]"]
    for row in range(3):  # each row of blocks shares its y scales, and only within itself
        assert blocks[0][row].get_ylim() == blocks[1][row].get_ylim()
        assert blocks[2][row].get_ylim() == blocks[3][row].get_ylim()
        assert blocks[0][row].get_ylim() != blocks[2][row].get_ylim()
    # the upper row's time axis stays clear of the lower row's titles
    upper = blocks[0][-1].get_tightbbox().transformed(figure.transFigure.inverted())
    title = next(t for t in blocks[2][0].texts if t.get_text().startswith("Figure 8"))
    lower = title.get_window_extent().transformed(figure.transFigure.inverted())
    assert upper.y0 > lower.y1


def test_a_figure_with_rows_apart_drawn_again_is_as_new(far_apart, motion) -> None:  # type: ignore[no-untyped-def]
    _, _, (trajectories, titles, _, _) = far_apart
    plots._DRAWN.clear()
    new = plots.motion_plot(trajectories, titles, "m", rows_apart=True).src
    again = plots.motion_plot(trajectories, titles, "m", rows_apart=True).src
    assert again == new
    plots.motion_plot(*motion, "m")  # a figure of the other layout, kept beside it
    assert len(plots._DRAWN) == 2
    assert plots.motion_plot(trajectories, titles, "m", rows_apart=True).src == new


def test_units_of_extreme_values() -> None:
    assert plots._acceleration_scale(9999.0) == plots._Scale(1.0, "m/s²")  # 4 digits
    assert plots._acceleration_scale(1e4) == plots._Scale(1e3, "10³ m/s²")
    assert plots._acceleration_scale(999_999.0) == plots._Scale(1e3, "10³ m/s²")
    assert plots._acceleration_scale(-2.5e11) == plots._Scale(1e9, "10⁹ m/s²")
    assert plots._acceleration_scale(1e6) == plots._Scale(1e6, "10⁶ m/s²")
    assert plots._scale(2e-6, plots.VELOCITY_UNITS).unit == "µm/s"
    assert plots._scale(8e-8, plots.VELOCITY_UNITS).unit == "nm/s"  # kappa = 1e-12
    assert plots._scale(0.05, plots.VELOCITY_UNITS).unit == "mm/s"  # the paper's
    assert plots._scale(2450.0, plots.VELOCITY_UNITS).unit == "km/s"
    assert plots._time_scale(8e-7).unit == "ns"
    assert plots._time_scale(3e-6).unit == "µs"


@pytest.mark.parametrize(("stroke", "unit"), [("1 pm", "pm"), ("1 nm", "nm"), ("25 um", "µm")])
def test_displacement_is_shown_in_a_unit_of_its_size(stroke: str, unit: str) -> None:
    """Strokes go down to 1 pm: in µm their ticks needed a multiplier (1e-6, drawn over
    the figure's title) that the unit in the label does not show."""
    from conftest import PAPER_MOTOR

    from calc.motorfile import parse_motor

    text = PAPER_MOTOR.read_text(encoding="utf-8").replace("stroke: 25 um", f"stroke: {stroke}")
    motor = parse_motor(text, "m.yaml")
    trajectories, titles, _, _ = _motion(evaluate(motor), motor)
    with plots._figure(*plots.MOTION_SIZE, "test") as figure:
        plots.draw_motion_blocks(figure, trajectories, titles)
        figure.canvas.draw()
    assert figure.axes[0].get_ylabel() == f"displacement [{unit}]"
    for ax in figure.axes:  # no multiplier beside the unit
        assert ax.yaxis.get_offset_text().get_text() == ""


FEMTO_MOTOR = """name: Femto drive
rod_mass: 1 mg
slider_mass: 1 mg
stroke: 1 pm
contact_force: 10 N
friction: {dynamic: 0.5, static: 0.5}
drive: {stick_slip_kappa: 0.999999, slip_slip_kappa: 1e12}
"""
GLACIAL_MOTOR = """name: Glacial drive
rod_mass: 100 g
slider_mass: 1000 kg
stroke: 1 m
contact_force: 0.01 N
friction: {dynamic: 0.1, static: 0.1}
gravity: 0 m/s^2
drive: {stick_slip_kappa: 1.1e-12, slip_slip_kappa: 1.0001}
"""


@pytest.mark.parametrize("text", [FEMTO_MOTOR, GLACIAL_MOTOR], ids=["femto", "glacial"])
def test_motion_axes_need_no_multiplier_beyond_ns_and_s(text: str) -> None:
    """A period of attoseconds (a 1 pm stroke at kappa = 1e12) or of months (a 1 m stroke
    at kappa = 1.1e-12): in ns or s the time axis had a multiplier (1e-5, 1e7) beside
    it, and the slowest slider's velocity and acceleration axes too, that the unit in
    the label does not show."""
    from calc.motorfile import parse_motor

    motor = parse_motor(text, "m.yaml")
    trajectories, titles, apart, figures_apart = _motion(evaluate(motor), motor)
    with plots._figure(*plots.MOTION_SIZE, "test") as figure:
        plots.draw_motion_blocks(
            figure, trajectories, titles, rows_apart=apart, figures_apart=figures_apart
        )
        figure.canvas.draw()
    for ax in figure.axes:
        for axis in (ax.xaxis, ax.yaxis):
            axis.get_ticklabels()  # formats the ticks, and so sets the multiplier
            assert axis.get_major_formatter().get_offset() == "", axis.get_label_text()


@pytest.fixture(scope="module")
def sliding_long():  # type: ignore[no-untyped-def]
    """The paper's motor with mu_0 = 100 mu_d: discrete stick-slip's slider slides for
    some 100 periods of continuous stick-slip, in the same row of figures 6-9."""
    from conftest import PAPER_MOTOR

    from calc.motorfile import parse_motor

    text = PAPER_MOTOR.read_text(encoding="utf-8").replace("static: 0.176", "static: 16")
    motor = parse_motor(text, "sticky.yaml")
    evaluation = evaluate(motor)
    return evaluation, _motion(evaluation, motor)


def test_each_figure_gets_a_span_of_its_own_where_a_row_cannot_share_one(sliding_long) -> None:  # type: ignore[no-untyped-def]
    evaluation, (trajectories, titles, apart, figures_apart) = sliding_long
    periods = [r.period for r in evaluation.modes]
    assert periods[0] > MOTION_PERIODS_MAX * periods[1]  # the discrete one is that long
    assert apart
    assert figures_apart
    with plots._figure(*plots.MOTION_APART_SIZE, "test") as figure:
        plots.draw_motion_blocks(figure, trajectories, titles, figures_apart=True)
        figure.canvas.draw()
    blocks = [figure.axes[i : i + 3] for i in range(0, 12, 3)]
    unit = {"ns": 1e-9, "µs": 1e-6, "ms": 1e-3, "s": 1.0}
    for block, path, period in zip(blocks, trajectories, periods, strict=True):
        shown = block[-1].get_xlim()[1] * unit[block[-1].get_xlabel()[8:-1]]
        assert shown >= period * (1 - 1e-9)  # a whole period of every mode, from rest
        assert shown == pytest.approx(float(path.time[-1]))
        assert any(t.get_text() for t in block[-1].get_xticklabels())
    for row in (1, 2):  # each row of blocks still shares its velocity and acceleration
        assert blocks[0][row].get_ylim() == blocks[1][row].get_ylim()
        assert blocks[2][row].get_ylim() == blocks[3][row].get_ylim()
    # not its displacement, which grows with the time shown
    assert blocks[0][0].get_ylim() != blocks[1][0].get_ylim()
    assert [b[0].get_ylabel() for b in blocks] == [
        "displacement [mm]", "displacement [µm]", "displacement [µm]", "displacement [µm]"
    ]  # fmt: skip


def test_a_figure_with_figures_apart_drawn_again_is_as_new(sliding_long, far_apart) -> None:  # type: ignore[no-untyped-def]
    _, (trajectories, titles, _, _) = sliding_long
    plots._DRAWN.clear()
    new = plots.motion_plot(trajectories, titles, "m", figures_apart=True).src
    assert plots.motion_plot(trajectories, titles, "m", figures_apart=True).src == new
    _, _, (far, far_titles, _, _) = far_apart
    plots.motion_plot(far, far_titles, "m", rows_apart=True)  # the other layout, kept beside it
    assert len(plots._DRAWN) == 2
    assert plots.motion_plot(trajectories, titles, "m", figures_apart=True).src == new
