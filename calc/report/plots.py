"""The datasheet's figures: matplotlib figures written as SVG, embedded as data: URLs.

- :func:`kappa_plot`: v̄∞, T·p_q and ς∞ against kappa, the paper's figures 10-12, for
  one motor, with the stick-slip (kappa <= 1) and slip-slip (kappa > 1) regions marked
  and the operating points highlighted; both directions where they differ. The kappa
  axis is linear from 0 as in the paper, or logarithmic where kappas span decades.
- :func:`motion_plot`: displacement, velocity and acceleration of rod and slider over
  time, one block of three plots per :class:`~calc.trajectory.Trajectory` (figures 6-9),
  with the pull-backs marked (arrows where velocity and acceleration are infinite, as in
  the paper) and the stick phases shaded. All blocks share their scales, as in the paper,
  unless periods are too far apart for one time axis: then each row has its own.

Figures are :class:`matplotlib.figure.Figure` objects, never registered with pyplot
(so no figure is ever left open). Each layout's figure is kept and drawn again for the
next datasheet, with the axes it has (see :func:`_figure`). The layout is fixed in
millimetres for the A4 page rather than computed per figure (which would cost more than
the drawing).
The SVG is reproducible: a fixed ``svg.hashsalt`` per figure and no date in its
metadata. Text stays text (``svg.fonttype: none``, no mathtext) in the page's font
family, so that it is searchable in the PDF and cheap for WeasyPrint to draw.
"""

from __future__ import annotations

import base64
import io
import math
import re
import threading
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from calc.evaluation import Evaluation, Sweep
from calc.modes import exact_number, power_of_ten, si_scale
from calc.trajectory import Trajectory

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from matplotlib.lines import Line2D

FloatArray = NDArray[np.float64]
MM = 1 / 25.4  # inch
ROD = "#555555"
SLIDER = "#1565c0"
STICK = "#a5d6a7"
PULLBACK = "#9e9e9e"
FAMILY_COLOURS = {False: "#1565c0", True: "#d84315"}  # discrete, continuous
STICK_REGION = "#eef2f7"
DIRECTION_STYLE: dict[str, Any] = {"positive": "-", "negative": (0, (4, 2))}
REGION_LABELS = ("stick-slip (κ ≤ 1)", "slip-slip (κ > 1)")
REGION_LABEL_WIDTH = 0.14  # of the plot width of figures 10-12; the labels take 0.135 and 0.146
STYLE: dict[str, Any] = {
    "font.family": "sans-serif",
    "font.sans-serif": ["DejaVu Sans"],
    "font.size": 7.5,
    "axes.linewidth": 0.6,
    "axes.edgecolor": "#444444",
    "axes.labelcolor": "#222222",
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.grid": True,
    "grid.color": "#e3e3e3",
    "grid.linewidth": 0.5,
    "xtick.major.width": 0.6,
    "ytick.major.width": 0.6,
    "xtick.major.size": 2.5,
    "ytick.major.size": 2.5,
    "xtick.color": "#444444",
    "ytick.color": "#444444",
    "legend.frameon": False,
    "legend.fontsize": 7,
    "lines.linewidth": 1.1,
    "svg.fonttype": "none",
    "figure.dpi": 72,
}


@dataclass(frozen=True)
class Plot:
    """A figure ready for a template: an SVG data: URL and its text alternative."""

    src: str
    alt: str
    width_mm: float
    height_mm: float

    @property
    def width_px(self) -> int:
        """Width in CSS pixels (96 per inch), for the img element."""
        return round(self.width_mm * MM * 96)

    @property
    def height_px(self) -> int:
        """Height in CSS pixels."""
        return round(self.height_mm * MM * 96)


def import_matplotlib() -> None:
    """Import the parts of matplotlib the figures use (ahead of the first figure), with
    a folder it can write (:func:`calc.files.matplotlib_folder`)."""
    from calc.files import matplotlib_folder

    matplotlib_folder()
    import matplotlib.backends.backend_svg
    import matplotlib.figure  # noqa: F401


# Figures drawn before, by layout, ready to be drawn again (see _figure); one process
# draws one figure at a time (_DRAWING).
_DRAWN: dict[tuple[Any, ...], Figure] = {}
# Held while a figure is drawn: the figures kept in _DRAWN, and the settings that
# rc_context sets, are the process's, so that datasheets built at once in threads (a web
# server's, a script's thread pool) drew into each other's figures.
_DRAWING = threading.Lock()


@contextmanager
def _figure(
    width_mm: float, height_mm: float, salt: str, layout: tuple[Any, ...] = (), **extra: Any
) -> Iterator[Figure]:
    """A figure in the datasheet's style (and the rc settings ``extra``), over
    matplotlib's own defaults whatever a ``matplotlibrc`` says
    (:func:`calc.files.figure_settings`), for the duration of the block.

    One figure is drawn at a time in a process, whatever the thread (:data:`_DRAWING`).
    It is not registered with pyplot, so there is nothing global to close. A figure with
    a ``layout`` (a key naming its axes) is kept when the block ends and given out again
    for the same layout, its axes emptied by :func:`_emptied`: making the axes and their
    ticks is half the cost of a figure, and the drawing functions set everything else
    afresh, so the SVG is the same as from a new figure (which a test checks).
    """
    import matplotlib
    from cycler import cycler
    from matplotlib.figure import Figure

    from calc.files import figure_settings

    style: Any = figure_settings(salt, {
        **STYLE,
        **extra,
        # every line has its colour set: a cycle of one costs each new axes less
        "axes.prop_cycle": cycler(color=[SLIDER]),
    })  # fmt: skip
    key = (width_mm, height_mm, *layout, *sorted(extra.items()))
    with _DRAWING, matplotlib.rc_context(style):
        figure = _DRAWN.pop(key, None) if layout else None
        if figure is None:
            figure = Figure(figsize=(width_mm * MM, height_mm * MM))
        yield figure
        if layout:
            _DRAWN[key] = figure


def _emptied(figure: Figure) -> list[Axes]:
    """The axes of a figure drawn before, emptied for the next drawing.

    What the drawing functions add goes (lines, patches, texts, legends, axis labels),
    and the limits follow the data again; what was set when the axes were made stays:
    their place, their tick settings and the scales they share.
    """
    axes = list(figure.axes)
    for ax in axes:
        for artist in (*ax.lines, *ax.patches, *ax.texts):
            artist.remove()
        if ax.legend_ is not None:
            ax.legend_.remove()
        ax.set_xlabel("")
        ax.set_ylabel("")
        ax.relim()
        ax.set_autoscale_on(True)
    return axes


def to_plot(figure: Figure, alt: str) -> Plot:
    """Write ``figure`` as SVG and return it as a :class:`Plot`."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="svg", metadata={"Date": None})
    width, height = figure.get_size_inches()
    src = svg_data_url(lean_svg(buffer.getvalue()))
    return Plot(src, alt, round(width / MM, 1), round(height / MM, 1))


def svg_data_url(svg: bytes) -> str:
    """An SVG as a data: URL, the form in which the datasheet holds its figures."""
    return "data:image/svg+xml;base64," + base64.b64encode(svg).decode("ascii")


SVG_NAMESPACES = {
    "": "http://www.w3.org/2000/svg",
    "xlink": "http://www.w3.org/1999/xlink",
    "rdf": "http://www.w3.org/1999/02/22-rdf-syntax-ns#",
    "cc": "http://creativecommons.org/ns#",
    "dc": "http://purl.org/dc/elements/1.1/",
}


def lean_svg(svg: bytes) -> bytes:
    """matplotlib's SVG, drawn the same with fewer elements and no CSS to parse.

    - Every ``<g>`` that has no attribute but its id is replaced by its children.
      matplotlib wraps each artist, tick and label in such a group, over half of the
      elements of a figure; they change nothing in the drawing.
    - The ``style`` attributes become presentation attributes, and the one stylesheet
      matplotlib writes (``*{stroke-linejoin: round; stroke-linecap: butt}``) becomes
      attributes of every element that does not set those itself: the values each
      element ends up with are the same.
    - Each run of ``<use>`` of one marker with the same attributes (a tick of each tick
      of an axis, an arrow at each pull-back) becomes one ``<path>`` holding the marker's
      outline once at each place (see :func:`_markers_as_paths`).
    - A text loses its turn by 0 degrees (``rotate(-0 x y)``, on every text that is not
      turned), and the ``<defs>`` come first, before what is drawn.

    WeasyPrint spends as long on each element as on a long path and parses every style
    attribute with its CSS parser: together about a third of drawing a figure; each
    ``<use>`` costs it as much as a path again. It looks for an element referred to by
    id (each clip path) through the elements in order, so matplotlib's clip paths, at
    the end, cost it a search through the whole figure each. An SVG of another form
    (several stylesheets, other rules, declarations it cannot split) keeps its styles.
    """
    from xml.etree import ElementTree

    for prefix, uri in SVG_NAMESPACES.items():
        ElementTree.register_namespace(prefix, uri)
    svg_ns = f"{{{SVG_NAMESPACES['']}}}"
    root = ElementTree.fromstring(svg)

    def flatten(element: ElementTree.Element) -> list[ElementTree.Element]:
        """The element's children, flattened (bare groups replaced by what they hold)."""
        children: list[ElementTree.Element] = []
        for child in element:
            inner = flatten(child)
            if child.tag == f"{svg_ns}g" and child.attrib.keys() <= {"id"}:
                children.extend(inner)
            else:
                child[:] = inner
                children.append(child)
        return children

    children = flatten(root)
    root[:] = [e for e in children if e.tag == f"{svg_ns}defs"] + [
        e for e in children if e.tag != f"{svg_ns}defs"
    ]
    _styles_as_attributes(root, svg_ns)
    _markers_as_paths(root, svg_ns)
    for text in root.iter(f"{svg_ns}text"):
        if _NO_ROTATION.fullmatch(text.get("transform", "-")):
            del text.attrib["transform"]
    lean: bytes = ElementTree.tostring(root, encoding="utf-8", xml_declaration=True)
    return lean


def _declarations(text: str) -> dict[str, str] | None:
    """``name: value; ...`` as a dict; None if a declaration is not that simple."""
    declarations = {}
    for part in filter(str.strip, text.split(";")):
        name, colon, value = part.partition(":")
        if not colon or not name.strip() or not value.strip() or "!" in value:
            return None
        declarations[name.strip()] = value.strip()
    return declarations


def _styles_as_attributes(root: Any, svg_ns: str) -> None:
    """Replace the stylesheet and style attributes of ``root`` (see :func:`lean_svg`)."""
    sheets = [(parent, e) for parent in root.iter() for e in parent if e.tag == f"{svg_ns}style"]
    if len(sheets) != 1:
        return
    rule = re.fullmatch(r"\s*\*\s*\{([^{}]*)\}\s*", sheets[0][1].text or "")
    universal = _declarations(rule.group(1)) if rule else None
    elements = [e for e in root.iter() if e.tag.startswith(svg_ns) and e.tag != f"{svg_ns}style"]
    styles = [_declarations(e.get("style", "")) for e in elements]
    if universal is None or any(style is None for style in styles):
        return
    parent, sheet = sheets[0]
    parent.remove(sheet)
    for element, style in zip(elements, styles, strict=True):
        element.attrib.pop("style", None)
        element.attrib.update({**universal, **(style or {})})


# What a <use> of a marker may carry to be merged with others: x, y and attributes that
# are inherited by the marker and paint it opaquely (no transform, clip, opacity, dash,
# fill rule), or, as an unfilled marker's fill-opacity of 0, not at all.
_MERGEABLE = frozenset(
    {"x", "y", "fill", "stroke", "stroke-width", "stroke-linejoin", "stroke-linecap",
     "stroke-miterlimit"}
)  # fmt: skip
# Inherited from a parent, these make overlapping outlines in one path draw otherwise.
_INHERITED_PAINT = ("fill-rule", "fill-opacity", "stroke-opacity", "style")
_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
_PATH_TOKEN = re.compile(rf"[MLCQZz]|{_NUMBER.pattern}|(\S)")
_NO_ROTATION = re.compile(rf"\s*rotate\(\s*[-+]?0*\.?0*(?:[\s,]+{_NUMBER.pattern}){{0,2}}\s*\)\s*")

Box = tuple[float, float, float, float]
"""x0, y0, x1, y1."""


def _number(text: str) -> float:
    """An SVG number (finite); ValueError for anything else ('1mm', 'nan', '1_0')."""
    if not _NUMBER.fullmatch(text.strip()):
        raise ValueError(text)
    return float(text)


def _outline(d: str) -> list[str | float] | None:
    """The commands and numbers of a marker's path data; None unless it uses only
    absolute M, L, C, Q and z (where every number is a coordinate of a point)."""
    tokens: list[str | float] = []
    for match in _PATH_TOKEN.finditer(d):
        if match.group(1) is not None:
            return None
        text = match.group(0)
        tokens.append(text if text.isalpha() else float(text))
    numbers = [t for t in tokens if isinstance(t, float)]
    return tokens if tokens and len(numbers) % 2 == 0 else None


def _placed(outline: list[str | float], x: float, y: float) -> tuple[str, Box]:
    """The outline moved by (x, y), with matplotlib's precision (6 decimals), and the box
    of its points (which holds the curves too: they stay within their control points)."""
    parts: list[str] = []
    xs: list[float] = []
    ys: list[float] = []
    for token in outline:
        if isinstance(token, str):
            parts.append(token)
            continue
        along_x = len(xs) == len(ys)
        value = token + (x if along_x else y)
        (xs if along_x else ys).append(value)
        text = f"{value:.6f}".rstrip("0").rstrip(".")
        parts.append("0" if text == "-0" else text)
    return " ".join(parts), (min(xs), min(ys), max(xs), max(ys))


def _overlap(a: Box, b: Box) -> bool:
    return a[0] <= b[2] and b[0] <= a[2] and a[1] <= b[3] and b[1] <= a[3]


def _text_box(text: Any) -> Box | None:
    """A box a ``<text>`` surely stays within (an em a letter on either side of x, an em
    above and below y), or None where that is not known (no font size in px or plain,
    a rotation, per-letter positions, child elements)."""
    if len(text) or text.attrib.keys() & {"dx", "dy", "rotate", "textLength", "style"}:
        return None
    transform = text.get("transform")
    if transform is not None and not _NO_ROTATION.fullmatch(transform):
        return None
    try:
        x, y = _number(text.get("x", "0")), _number(text.get("y", "0"))
        size = _number(text.get("font-size", "").removesuffix("px"))
    except ValueError:
        return None
    width = size * len(text.text or "")
    return x - width, y - size, x + width, y + size


@dataclass
class _Run:
    """Marks being merged into one path, and the texts they now come before."""

    shares: tuple[Any, ...]
    path: Any
    marks: list[Box]
    texts: list[Box]


def _markers_as_paths(root: Any, svg_ns: str) -> None:
    """Merge runs of ``<use>`` of a marker into one ``<path>`` (see :func:`lean_svg`).

    A run is the ``<use>`` elements of one parent that refer to the same marker (a path
    with absolute coordinates and no transform) with the same attributes, where only
    ``<text>`` may come in between; the path takes the place of the first. Its
    attributes are those of the ``<use>`` with those of the marker over them, as the
    marker inherits them. The drawing is the same because the run is ended where it
    might not be: at a mark that comes near another mark of the run, or near a text it
    now comes before (boxes padded by twice the stroke width, which holds miter joins
    and square caps), and nothing is merged under a parent that sets a fill rule or an
    opacity of fill or stroke, or in an SVG that keeps a stylesheet.
    """
    from xml.etree import ElementTree

    if any(e.tag == f"{svg_ns}style" for e in root.iter()):
        return
    href = "{http://www.w3.org/1999/xlink}href"
    markers: dict[str, tuple[list[str | float], dict[str, str]]] = {}
    for path in root.iter(f"{svg_ns}path"):
        if not path.get("id"):  # only a marker is referred to (and lines are long to parse)
            continue
        attrib = {k: v for k, v in path.attrib.items() if k not in ("id", "d")}
        outline = _outline(path.get("d", ""))
        if outline is not None and attrib.keys() <= _MERGEABLE - {"x", "y"}:
            markers["#" + path.get("id")] = outline, attrib

    def mark(use: Any) -> tuple[tuple[Any, ...], str, Box, dict[str, str]] | None:
        """(what a run shares, the marker placed, its box, the path's attributes)."""
        attrib = {k: v for k, v in use.attrib.items() if k != href}
        others = attrib.keys() - _MERGEABLE
        if attrib.get("fill-opacity") == "0":  # unfilled (matplotlib's face "none")
            others -= {"fill-opacity"}  # paints nothing inside, wherever the marks lie
        if use.tag != f"{svg_ns}use" or use.get(href) not in markers or others:
            return None
        outline, own = markers[use.get(href)]
        merged = attrib | own
        try:
            x, y = _number(merged.pop("x", "0")), _number(merged.pop("y", "0"))
            pad = 2.0 * _number(merged.get("stroke-width", "1"))
        except ValueError:
            return None
        d, (x0, y0, x1, y1) = _placed(outline, x, y)
        shares = (use.get(href), *sorted((k, v) for k, v in attrib.items() if k not in ("x", "y")))
        return shares, d, (x0 - pad, y0 - pad, x1 + pad, y1 + pad), merged

    def merge(parent: Any, plain: bool) -> None:
        children: list[Any] = []
        run: _Run | None = None
        for child in parent:
            merge(child, plain and not any(a in child.attrib for a in _INHERITED_PAINT))
            placed = mark(child) if plain else None
            if placed is None:
                box = _text_box(child) if child.tag == f"{svg_ns}text" else None
                if run is not None and box is not None:
                    run.texts.append(box)
                else:
                    run = None
                children.append(child)
                continue
            shares, d, box, attrib = placed
            if (
                run is not None
                and run.shares == shares
                and not any(_overlap(box, other) for other in run.marks + run.texts)
            ):
                run.path.set("d", run.path.get("d") + " " + d)
                run.marks.append(box)
            else:
                path = ElementTree.Element(f"{svg_ns}path", {"d": d, **attrib})
                run = _Run(shares, path, [box], [])
                children.append(path)
        parent[:] = children

    merge(root, not any(a in root.attrib for a in _INHERITED_PAINT))


def _axes(
    figure: Figure,
    left: float,
    top: float,
    width: float,
    height: float,
    *,
    bottom: bool = True,
    labelbottom: bool = True,
    labelleft: bool = True,
    **shared: Any,
) -> Axes:
    """Axes at a place given in mm from the figure's top-left corner, with or without
    the bottom ticks and their labels and the left tick labels.

    The ticks are set through the rc settings the axes start from: changing them
    afterwards with ``tick_params`` would cost as much again as making the ticks.
    """
    import matplotlib

    fig_w, fig_h = (v / MM for v in figure.get_size_inches())
    rect = (left / fig_w, 1 - (top + height) / fig_h, width / fig_w, height / fig_h)
    ticks: Any = {
        "xtick.bottom": bottom,
        "xtick.labelbottom": labelbottom,
        "ytick.labelleft": labelleft,
    }
    with matplotlib.rc_context(ticks):
        return figure.add_axes(rect, **shared)


def _title(axes: Axes, text: str) -> None:
    axes.text(
        0,
        1.04,
        text,
        transform=axes.transAxes,
        fontsize=8,
        fontweight="bold",
        va="bottom",
        ha="left",
    )


@dataclass(frozen=True)
class _Scale:
    """A display unit: SI value / factor, shown as ``unit``."""

    factor: float
    unit: str


def _scale(largest: float, units: Sequence[_Scale]) -> _Scale:
    """The first of ``units`` (smallest first) in which ``largest`` is below 1000; beyond
    them, as :func:`calc.modes.si_scale` names it (fs, 10⁶ s), so that ticks need no
    multiplier (a 1 pm stroke at kappa = 1e12 moves in attoseconds: 1e-5 beside 'ns')."""
    if units[0].factor <= abs(largest) < 1000 * units[-1].factor:
        return next(unit for unit in units if abs(largest) / unit.factor < 1000)
    si = next(unit.unit for unit in units if unit.factor == 1.0)
    return _Scale(*si_scale(largest, si))


TIME_UNITS = (_Scale(1e-9, "ns"), _Scale(1e-6, "µs"), _Scale(1e-3, "ms"), _Scale(1.0, "s"))
LENGTH_UNITS = (
    _Scale(1e-12, "pm"),  # strokes go down to 1 pm
    _Scale(1e-9, "nm"),
    _Scale(1e-6, "µm"),
    _Scale(1e-3, "mm"),
    _Scale(1.0, "m"),
)
VELOCITY_UNITS = (
    _Scale(1e-9, "nm/s"),
    _Scale(1e-6, "µm/s"),
    _Scale(1e-3, "mm/s"),
    _Scale(1.0, "m/s"),
    _Scale(1e3, "km/s"),
)


def _acceleration_scale(largest: float) -> _Scale:
    """m/s² below 10 000 (ticks of at most four digits), beyond in 10³ m/s², 10⁶ m/s²
    ... so that ticks read 0-999: six-digit ticks push the axis label out of the figure,
    and from 10⁶ matplotlib would put a multiplier at the top of the axis, away from the
    unit."""
    if abs(largest) < 1e-3:  # a slider that friction barely moves: µm/s², 10⁻¹⁸ m/s²
        return _Scale(*si_scale(largest, "m/s²"))
    if abs(largest) < 1e4:
        return _Scale(1.0, "m/s²")
    exponent = 3 * math.floor(math.log10(abs(largest)) / 3)
    return _Scale(10.0**exponent, f"{power_of_ten(exponent)} m/s²")


def _time_scale(span: float) -> _Scale:
    """ms for spans from 1 ms, µs below (ticks read 0-999)."""
    return _scale(span * 0.999, TIME_UNITS)


def _few_ticks(axes: Axes, x: int | None, y: int) -> None:
    """At most ``x`` and ``y`` intervals, in round steps (1, 2, 5; 2.5 for values); the
    x ticks as they are where ``x`` is None."""
    from matplotlib.ticker import MaxNLocator

    if x is not None:
        axes.xaxis.set_major_locator(MaxNLocator(x, steps=[1, 2, 5, 10]))
    axes.yaxis.set_major_locator(MaxNLocator(y, steps=[1, 2, 2.5, 5, 10]))


# --- figures 10-12 --------------------------------------------------------------------

KAPPA_SIZE = (178.0, 143.0)  # mm
LOG_KAPPA_RATIO = 400.0
"""Figures 10-12 have a log kappa axis where the kappas drawn span more than this ratio
(a slip-slip operating point above about 16, or a stick-slip one below 0.02): on a
linear axis the stick-slip region, kappa <= 1, would be too narrow to read."""


def log_kappa(low: float, high: float) -> bool:
    """True where kappas from ``low`` to ``high`` are drawn on a log axis."""
    return high > LOG_KAPPA_RATIO * low


def _decades(low: float, high: float, most: int = 9) -> list[float]:
    """At most ``most`` decades from ``low`` to ``high``, evenly spaced and with 1 (the
    border of stick-slip and slip-slip) among them."""
    first, last = math.ceil(math.log10(low) - 1e-9), math.floor(math.log10(high) + 1e-9)
    step = max(1, math.ceil((last - first + 1) / most))
    return [10.0**e for e in range(first, last + 1) if e % step == 0]


def _decade(value: float, position: Any = None) -> str:
    """A label of a log axis's tick, as text (no mathtext): 0.01, 1, 1000, 10⁻⁹, 10⁶."""
    exponent = round(math.log10(value))
    if -2 <= exponent <= 3:
        return f"{10.0**exponent:g}"
    return power_of_ten(exponent)


def kappa_plot(sweeps: Sequence[Sweep], evaluations: Sequence[Evaluation], alt: str) -> Plot:
    """Figures 10-12 of the paper for one motor: v̄∞, T·p_q and ς∞ against kappa.

    Parameters
    ----------
    sweeps : sequence of Sweep
        One per direction, over the kappas to draw.
    evaluations : sequence of Evaluation
        The operating points, one per direction (same order as ``sweeps``).
    alt : str
        The figure's text alternative.

    Returns
    -------
    Plot
        Three plots stacked, sharing the kappa axis.
    """
    log = log_kappa(*_kappa_span(sweeps))
    with _figure(*KAPPA_SIZE, "kappa", layout=("kappa", log)) as figure:
        draw_kappa(figure, sweeps, evaluations)
        return to_plot(figure, alt)


def _kappa_span(sweeps: Sequence[Sweep]) -> tuple[float, float]:
    """The least and the largest kappa of the sweeps' curves."""
    kappas = [c.kappa for s in sweeps for c in s.curves if c.kappa.size]
    return min(float(k.min()) for k in kappas), max(float(k.max()) for k in kappas)


def draw_kappa(figure: Figure, sweeps: Sequence[Sweep], evaluations: Sequence[Evaluation]) -> None:
    """Draw figures 10-12 into ``figure`` (of :data:`KAPPA_SIZE`); see :func:`kappa_plot`.

    The kappa axis is linear from 0, or logarithmic from the least kappa drawn where
    :func:`log_kappa` says so.
    """
    from matplotlib.ticker import FixedLocator

    curves = [c for s in sweeps for c in s.curves if c.kappa.size]
    least_kappa, largest_kappa = _kappa_span(sweeps)
    log = log_kappa(least_kappa, largest_kappa)
    left = least_kappa if log else 0.0
    # on a log kappa axis, values that span decades get a log axis too, in SI units
    spread = {
        field: log and _spans_decades([getattr(c.indicators, field) for c in curves])
        for field in ("velocity", "startup_time", "smoothness")
    }
    v_unit = (
        _Scale(1.0, "m/s")
        if spread["velocity"]
        else _scale(max(float(c.indicators.velocity.max()) for c in curves), VELOCITY_UNITS)
    )
    t_unit = (
        _Scale(1.0, "s")
        if spread["startup_time"]
        else _time_scale(max(float(c.indicators.startup_time.max()) for c in curves))
    )
    q = exact_number(sweeps[0].q)
    rows = (
        (
            "velocity",
            v_unit.factor,
            f"velocity [{v_unit.unit}]",
            "Figure 10 · steady-state velocity",
        ),
        (
            "startup_time",
            t_unit.factor,
            f"start-up time [{t_unit.unit}]",
            f"Figure 11 · start-up time T·p (q = {q})",
        ),
        ("smoothness", 1.0, "smoothness", "Figure 12 · smoothness ς∞"),
    )
    plots = _kappa_axes(figure, len(rows), log)
    for index, (ax, (field, factor, label, title)) in enumerate(zip(plots, rows, strict=True)):
        ax.axvspan(left, 1.0, color=STICK_REGION, zorder=0, lw=0)
        ax.axvline(1.0, color="#9aa5b1", lw=0.6, zorder=1)
        for sweep, evaluation in zip(sweeps, evaluations, strict=True):
            style = DIRECTION_STYLE[sweep.direction]
            for curve in sweep.curves:
                values = getattr(curve.indicators, field)
                ax.plot(
                    curve.kappa,
                    values / factor,
                    color=FAMILY_COLOURS[curve.mode.continuous],
                    ls=style,
                    lw=1.2,
                    zorder=3,
                )
            for result in evaluation.modes:
                colour = FAMILY_COLOURS[result.mode.continuous]
                _operating_point(ax, result.kappa, getattr(result, field) / factor, colour)
        ax.set_ylabel(label)
        _title(ax, title)
        if log:
            _value_scale(ax, spread[field])
        if ax.get_yscale() == "linear":
            ax.set_ylim(bottom=0)
            _few_ticks(ax, None if log else 6, 5)
        if index == len(rows) - 1:  # where the curves leave the top free, whatever the motor
            # each in the middle of its region, where the region is wide enough for it
            # (the shading and the caption tell the regions apart all the same)
            if log:
                border = math.log10(1.0 / least_kappa) / math.log10(largest_kappa / least_kappa)
                place = ax.transAxes
                regions = ((0.0, border), (border, 1.0))
            else:
                border, place = 1.0 / largest_kappa, ax.get_xaxis_transform()
                regions = ((0.0, 1.0), (1.0, largest_kappa))
            widths = (border, 1.0 - border)  # in parts of the plot's width
            for (a, b), width, text in zip(regions, widths, REGION_LABELS, strict=True):
                if width >= REGION_LABEL_WIDTH:
                    ax.text((a + b) / 2, 0.9, text, transform=place, ha="center", va="top",
                            color="#52606d")  # fmt: skip
    plots[0].set_xlim(left, largest_kappa)
    if log:
        plots[0].xaxis.set_major_locator(FixedLocator(_decades(left, largest_kappa)))
    last = plots[-1]
    last.set_xlabel("rod acceleration factor κ")
    last.legend(
        handles=_kappa_legend(len(sweeps) > 1),
        loc="upper center",
        bbox_to_anchor=(0.5, -0.3),
        ncols=5,
        handlelength=2.2,
        columnspacing=1.6,
        borderaxespad=0,
    )


def _operating_point(axes: Axes, kappa: float, value: float, colour: str) -> None:
    """A circle at an operating point: white inside, over the curves, and its ring over
    every circle's white, so that circles of close points (both directions' at kappa 1
    in figure 11) show each, where the white of the one drawn later hid the other."""
    for face, edge, zorder in (("white", "white", 4), ("none", colour, 5)):
        axes.plot(kappa, value, ls="none", marker="o", ms=4.5, mfc=face, mec=edge, mew=1.2,
                  zorder=zorder)  # fmt: skip


def _spans_decades(series: Sequence[FloatArray]) -> bool:
    """True where the values are all positive and span more than LOG_KAPPA_RATIO."""
    values = np.concatenate(series)
    low, high = float(values.min()), float(values.max())
    return low > 0 and high > LOG_KAPPA_RATIO * low


def _value_scale(axes: Axes, log: bool) -> None:
    """A log or a linear value axis (set afresh: a kept figure may have had the other)."""
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    axes.set_yscale("log" if log else "linear")
    if log:
        axes.yaxis.set_major_locator(LogLocator(numticks=6))
        axes.yaxis.set_major_formatter(FuncFormatter(_decade))
        axes.yaxis.set_minor_formatter(NullFormatter())


def _kappa_axes(figure: Figure, count: int, log: bool = False) -> list[Axes]:
    """The plots of :func:`draw_kappa`, stacked and sharing the kappa axis (logarithmic
    with ``log``, labelled at its decades); those of the figure, emptied, where it has
    them already (a figure is kept for one kind of axis: see :func:`kappa_plot`)."""
    from matplotlib.ticker import FuncFormatter, NullFormatter

    if figure.axes:
        return _emptied(figure)
    plots: list[Axes] = []
    for index in range(count):
        shared: dict[str, Any] = {"sharex": plots[0]} if plots else {}
        plots.append(
            _axes(figure, 15, 9 + index * 42, 160, 33, labelbottom=index == count - 1, **shared)
        )
    if log:
        axis = plots[0].xaxis  # the others share its scale and ticks
        plots[0].set_xscale("log")
        axis.set_major_formatter(FuncFormatter(_decade))
        axis.set_minor_formatter(NullFormatter())
    return plots


def _kappa_legend(both: bool) -> list[Line2D]:
    from matplotlib.lines import Line2D

    handles = [
        Line2D([], [], color=FAMILY_COLOURS[False], label="discrete"),
        Line2D([], [], color=FAMILY_COLOURS[True], label="continuous"),
    ]
    if both:
        handles += [
            Line2D([], [], color="#333333", label="positive direction"),
            Line2D(
                [], [], color="#333333", ls=DIRECTION_STYLE["negative"], label="negative direction"
            ),
        ]
    handles.append(
        Line2D([], [], ls="none", marker="o", mfc="white", mec="#333333", label="operating point")
    )
    return handles


# --- figures 6-9 ----------------------------------------------------------------------

MOTION_SIZE = (181.0, 190.0)  # mm: 4 mm right of the plots, for half the last time label
ROW_GAP = 9.0  # mm between the rows where each has a time axis of its own
MOTION_APART_SIZE = (MOTION_SIZE[0], MOTION_SIZE[1] + ROW_GAP)


@dataclass(frozen=True)
class _MotionScales:
    time: _Scale
    length: _Scale
    velocity: _Scale
    acceleration: _Scale
    span: float
    limits: tuple[tuple[float, float], tuple[float, float], tuple[float, float]]
    data: tuple[tuple[float, float], tuple[float, float], tuple[float, float]]


def _inner_ticks(data: tuple[float, float]) -> list[float]:
    """About three round ticks inside the data range (none in the padding, where a
    label would run into the plot above)."""
    from matplotlib.ticker import MaxNLocator

    ticks = MaxNLocator(3, steps=[1, 2, 5, 10]).tick_values(*data)
    low, high = data
    margin = 1e-9 * (high - low)
    return [float(t) for t in ticks if low - margin <= t <= high + margin]


def _padded(low: float, high: float, pad: float = 0.16) -> tuple[float, float]:
    """Room for the arrows and the legend; none below a quantity that starts at zero."""
    span = (high - low) or 1.0
    return (low - pad * span if low < 0 else low, high + pad * span)


def _motion_scales(
    trajectories: Sequence[Trajectory], *, own_time: bool = False
) -> list[_MotionScales]:
    """One scale per kind of quantity for all blocks, as in the paper's figures 6-9; the
    scales of each block, in order.

    The time axis ends where the shortest trajectory ends, so that every block is filled;
    with ``own_time``, that of each block where its trajectory ends, the other scales
    holding all of every trajectory.
    """
    spans = _time_spans(trajectories, own_time=own_time)
    span = min(spans)
    shown = [t.time <= end for t, end in zip(trajectories, spans, strict=True)]

    def extreme(pick: Any, *fields: str) -> float:
        """np.max or np.min of the shown samples of ``fields`` in every trajectory."""
        each = [pick(getattr(t, f)[m]) for t, m in zip(trajectories, shown, strict=True)
                for f in fields]  # fmt: skip
        return float(pick(each))

    x_top = extreme(np.max, "rod_position", "slider_position")
    v_max = extreme(np.max, "rod_velocity", "slider_velocity")
    v_min = extreme(np.min, "rod_velocity", "slider_velocity")
    a_max = extreme(np.max, "rod_acceleration", "slider_acceleration")
    a_min = extreme(np.min, "rod_acceleration", "slider_acceleration")
    length = _scale(x_top, LENGTH_UNITS)
    velocity = _scale(max(abs(v_max), abs(v_min)), VELOCITY_UNITS)
    acceleration = _acceleration_scale(max(abs(a_max), abs(a_min)))
    data = (
        (0.0, x_top / length.factor),
        (min(v_min, 0.0) / velocity.factor, v_max / velocity.factor),
        (min(a_min, 0.0) / acceleration.factor, max(a_max, 0.0) / acceleration.factor),
    )
    shared = _MotionScales(
        time=_time_scale(span),
        length=length,
        velocity=velocity,
        acceleration=acceleration,
        span=span,
        limits=(_padded(*data[0]), _padded(*data[1]), _padded(*data[2])),
        data=data,
    )
    return [replace(shared, span=end, time=_time_scale(end)) for end in spans]


def _time_spans(trajectories: Sequence[Trajectory], *, own_time: bool = False) -> list[float]:
    """Where the time axis of each block ends (see :func:`_motion_scales`): where the
    shortest trajectory ends, or with ``own_time`` where its own does."""
    ends = [float(t.time[-1]) for t in trajectories]
    return ends if own_time else [min(ends)] * len(ends)


def _jumps(trajectory: Trajectory) -> NDArray[np.intp]:
    """Indices of the samples just after an instantaneous pull-back.

    It shows as the rod position falling by more than half the stroke from one sample
    to the next: there velocity and acceleration are infinite, drawn as arrows, and the
    lines must not join the samples either side. A pull-back of finite speed (a
    simulated actuator) has no such jump and is drawn as sampled, without arrows.
    """
    position = trajectory.rod_position
    return np.flatnonzero(np.diff(position) < -0.5 * float(np.max(position))) + 1


def _corners(time: FloatArray, *series: FloatArray) -> list[FloatArray]:
    """The samples where some series changes slope, with the first and the last.

    Velocity and acceleration of the ideal modes are piecewise linear and constant; the
    samples inside a straight piece add nothing to the drawing but its size (WeasyPrint
    draws every point of an SVG path). Gaps (NaN) are kept.
    """
    keep = np.zeros(time.size, dtype=bool)
    keep[[0, -1]] = True
    with np.errstate(invalid="ignore", divide="ignore"):
        for values in series:
            slope = np.diff(values) / np.diff(time)
            scale = np.nanmax(np.abs(values)) / max(
                float(np.nanmax(time) - np.nanmin(time)), 1e-300
            )
            bend = ~(np.abs(np.diff(slope)) <= 1e-6 * scale)  # NaN counts as a bend
            keep[1:-1] |= bend
    keep |= np.isnan(time)
    return [s[keep] for s in (time, *series)]


def _runs(flags: NDArray[np.bool_], time: FloatArray) -> list[tuple[float, float]]:
    """(start, end) of each run of True in ``flags``, in the units of ``time``."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], flags.astype(np.int8), [0]])))
    starts, ends = edges[::2], edges[1::2] - 1
    return [(float(time[a]), float(time[b])) for a, b in zip(starts, ends, strict=True)]


def _bands(runs: Sequence[tuple[float, float]]) -> Any:
    """One path of full-height rectangles over ``runs`` (x in data, y in axes units).

    One path rather than a rectangle each: every element of an SVG costs WeasyPrint as
    much to draw as a long path does.
    """
    from matplotlib.path import Path

    vertices = [v for a, b in runs for v in ((a, 0), (b, 0), (b, 1), (a, 1), (a, 0))]
    codes = [Path.MOVETO, Path.LINETO, Path.LINETO, Path.LINETO, Path.CLOSEPOLY] * len(runs)
    return Path(vertices, codes)


def _verticals(xs: FloatArray) -> tuple[FloatArray, FloatArray]:
    """x and y of one line of full-height verticals at ``xs``, split by NaN."""
    x = np.repeat(xs, 3)
    y = np.tile([0.0, 1.0, np.nan], xs.size)
    x[2::3] = np.nan
    return x, y


def draw_motion(axes: Sequence[Axes], trajectory: Trajectory, scales: _MotionScales) -> None:
    """Draw one trajectory into three plots: displacement, velocity, acceleration.

    Rod and slider share each plot. The rod's pull-back is instantaneous: its position
    jumps back to zero, its velocity is -inf and its acceleration -inf then +inf there,
    drawn as arrows at the edges of the plots as in the paper; the stick phases (the
    slider moving with the rod) are shaded.
    """
    from matplotlib.patches import PathPatch
    from matplotlib.ticker import FixedLocator

    t = trajectory.time / scales.time.factor
    end = scales.span / scales.time.factor
    pullbacks = trajectory.pullbacks / scales.time.factor
    pullbacks = pullbacks[pullbacks <= end]
    jumps = _jumps(trajectory)
    infinite = t[jumps - 1][t[jumps - 1] <= end]  # where the arrows go
    x_axes, v_axes, a_axes = axes
    x_unit, v_unit, a_unit = (
        scales.length.factor,
        scales.velocity.factor,
        scales.acceleration.factor,
    )
    x_axes.plot(t, trajectory.rod_position / x_unit, color=ROD, label="rod (R)")
    x_axes.plot(t, trajectory.slider_position / x_unit, color=SLIDER, label="slider (S)")
    tb, rod_v, rod_a = (
        np.insert(s, jumps, np.nan)
        for s in (t, trajectory.rod_velocity / v_unit, trajectory.rod_acceleration / a_unit)
    )
    v_axes.plot(*_corners(tb, rod_v), color=ROD)
    v_axes.plot(*_corners(t, trajectory.slider_velocity / v_unit), color=SLIDER)
    a_axes.plot(*_corners(tb, rod_a), color=ROD)
    a_axes.plot(*_corners(t, trajectory.slider_acceleration / a_unit), color=SLIDER)
    stuck = _runs(trajectory.stuck, t)
    for ax, limits, data in zip(axes, scales.limits, scales.data, strict=True):
        ax.set_ylim(*limits)
        edge = ax.get_xaxis_transform()
        ax.plot(*_verticals(pullbacks), transform=edge, color=PULLBACK, lw=0.5, ls=(0, (2, 2)),
                zorder=1)  # fmt: skip
        if stuck:
            ax.add_patch(PathPatch(_bands(stuck), transform=edge, color=STICK, alpha=0.45, lw=0,
                                   zorder=0))  # fmt: skip
        ax.patch.set_visible(False)  # the figure is white already
        ax.yaxis.set_major_locator(FixedLocator(_inner_ticks(data)))
    arrows: dict[str, Any] = {"ls": "none", "color": ROD, "ms": 4, "zorder": 5}
    for ax, markers in ((v_axes, (("v", 0.05),)), (a_axes, (("v", 0.05), ("^", 0.95)))):
        for marker, y in markers if infinite.size else ():
            ax.plot(
                infinite,
                np.full_like(infinite, y),
                marker=marker,
                transform=ax.get_xaxis_transform(),
                **arrows,
            )
    for ax in axes:
        ax.set_xlim(0, end)


def motion_plot(
    trajectories: Sequence[Trajectory],
    titles: Sequence[str],
    alt: str,
    salt: str = "motion",
    *,
    rows_apart: bool = False,
    figures_apart: bool = False,
) -> Plot:
    """Figures 6-9: each trajectory as a block of three plots, two blocks a row.

    Parameters
    ----------
    trajectories : sequence of Trajectory
        From :func:`calc.trajectory.ideal_trajectory` or a simulation; one to four.
    titles : sequence of str
        The title of each block.
    alt : str
        The figure's text alternative.
    salt : str
        Names the figure in its SVG ids.
    rows_apart : bool
        Each row of two blocks with scales of its own (for trajectories whose periods
        are too far apart to share a time axis), rather than one scale for all.
    figures_apart : bool
        Moreover each block with a time axis of its own, ending where its trajectory
        ends (for periods too far apart even within a row); implies ``rows_apart``.

    Returns
    -------
    Plot
    """
    rows_apart = rows_apart or figures_apart
    layout = ("motion", len(trajectories), rows_apart, figures_apart)
    size = MOTION_APART_SIZE if rows_apart else MOTION_SIZE
    with _figure(*size, salt, layout, **{"axes.grid": False}) as figure:
        draw_motion_blocks(
            figure, trajectories, titles, rows_apart=rows_apart, figures_apart=figures_apart
        )
        return to_plot(figure, alt)


def draw_motion_blocks(
    figure: Figure,
    trajectories: Sequence[Trajectory],
    titles: Sequence[str],
    *,
    rows_apart: bool = False,
    figures_apart: bool = False,
) -> None:
    """Draw up to four trajectories, 2 x 2 blocks of three plots, into ``figure`` (of
    :data:`MOTION_SIZE`, or :data:`MOTION_APART_SIZE` with ``rows_apart`` or
    ``figures_apart``); see :func:`motion_plot`.

    All plots of a quantity share their scales, so only the left blocks carry the
    y labels and only the lowest block of each column the time axis. The time axes are
    not shared but set alike: the plots above the lowest have no time ticks at all,
    which matplotlib would otherwise make (and hide) for every one of them. With
    ``rows_apart``, each row of two blocks has scales of its own, and its time axis;
    with ``figures_apart``, each block has a time axis of its own as well.
    """
    rows_apart = rows_apart or figures_apart
    rows = _motion_rows(trajectories, rows_apart)
    each = [s for row in rows for s in _motion_scales(row, own_time=figures_apart)]
    if figures_apart:  # the displacement of each block on a scale of its own
        each = [
            _own_displacement(shared, _motion_scales([trajectory])[0])
            for shared, trajectory in zip(each, trajectories, strict=True)
        ]
    blocks = _motion_axes(figure, len(trajectories), rows_apart, figures_apart)
    for index, (axes, trajectory, title) in enumerate(
        zip(blocks, trajectories, titles, strict=True)
    ):
        scales = each[index]
        lowest = rows_apart or index + 2 >= len(trajectories)
        if index % 2 == 0:
            labels = (
                f"displacement [{scales.length.unit}]",
                f"velocity [{scales.velocity.unit}]",
                f"acceleration [{scales.acceleration.unit}]",
            )
            for ax, label in zip(axes, labels, strict=True):
                ax.set_ylabel(label, fontsize=6.5)
        elif figures_apart:
            axes[0].set_ylabel(f"displacement [{scales.length.unit}]", fontsize=6.5)
        draw_motion(axes, trajectory, scales)
        _title(axes[0], title)
        if lowest:
            axes[-1].set_xlabel(f"time t [{scales.time.unit}]")
        if index == 0:
            axes[0].legend(loc="upper left", ncols=2, handlelength=1.6, borderaxespad=0.2)


def _motion_rows(
    trajectories: Sequence[Trajectory], rows_apart: bool
) -> list[Sequence[Trajectory]]:
    """The trajectories that share scales: each row of two blocks, or all of them."""
    if not rows_apart:
        return [trajectories]
    return [trajectories[i : i + 2] for i in range(0, len(trajectories), 2)]


def motion_spans(
    trajectories: Sequence[Trajectory], *, rows_apart: bool = False, figures_apart: bool = False
) -> list[float]:
    """The time [s] each block of :func:`motion_plot` shows, from 0: where its time axis
    ends (see :func:`_time_spans`), for the same ``rows_apart`` and ``figures_apart``."""
    rows = _motion_rows(trajectories, rows_apart or figures_apart)
    return [end for row in rows for end in _time_spans(row, own_time=figures_apart)]


def _own_displacement(shared: _MotionScales, alone: _MotionScales) -> _MotionScales:
    """``shared`` with the displacement scale of ``alone`` (a block's own scales)."""
    return replace(
        shared,
        length=alone.length,
        limits=(alone.limits[0], *shared.limits[1:]),
        data=(alone.data[0], *shared.data[1:]),
    )


def _motion_axes(
    figure: Figure, count: int, rows_apart: bool = False, figures_apart: bool = False
) -> list[list[Axes]]:
    """The blocks of three plots of :func:`draw_motion_blocks`, two blocks a row; those
    of the figure, emptied, where it has them already.

    Only the left blocks carry tick labels on y, only the lowest plot of each column has
    time ticks; the plots of a quantity share their y scale. With ``rows_apart``, those
    of each row: every block has time ticks, and the rows are :data:`ROW_GAP` apart.
    With ``figures_apart`` as well, the displacement plots share nothing (a displacement
    grows with the time shown) and each has its tick labels.
    """
    from matplotlib.ticker import MaxNLocator, NullLocator

    if figure.axes:
        emptied = _emptied(figure)
        return [emptied[i : i + 3] for i in range(0, len(emptied), 3)]
    blocks: list[list[Axes]] = []
    for index in range(count):
        left = 15 + (index % 2) * 85
        top = 7 + (index // 2) * (91.5 + (ROW_GAP if rows_apart else 0.0))
        lowest = rows_apart or index + 2 >= count
        first = index - index % 2 if rows_apart else 0  # the block the others share y with
        axes: list[Axes] = []
        for row in range(3):
            bottom = row == 2 and lowest
            alone = figures_apart and row == 0
            shared: dict[str, Any] = (
                {"sharey": blocks[first][row]} if index > first and not alone else {}
            )
            ax = _axes(
                figure,
                left,
                top + row * 27.5,
                77,
                26,
                bottom=bottom,
                labelbottom=bottom,
                labelleft=index % 2 == 0 or alone,
                **shared,
            )
            ax.xaxis.set_major_locator(
                MaxNLocator(5, steps=[1, 2, 5, 10]) if bottom else NullLocator()
            )
            axes.append(ax)
        blocks.append(axes)
    return blocks
