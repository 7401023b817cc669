"""The Jinja2 environment of every report: templates from ``templates/`` (installed as
``calc.templates``), autoescaping for HTML, undefined names as errors, and the one
number-formatting filter.
"""

from __future__ import annotations

import functools
import math
import operator
import re
import unicodedata
from importlib import resources
from typing import TYPE_CHECKING, Any

from calc.modes import kappa_text, whole_digits

if TYPE_CHECKING:
    import jinja2
    from markupsafe import Markup


def significant(
    value: float,
    digits: int = 6,
    trim: bool = False,
    limit: float | None = None,
    bound: str = "max",
) -> str:
    """A number to ``digits`` significant digits, trailing zeros kept: 52.5000, 1333.57;
    with ``trim``, trailing zeros dropped as by ``:g`` (0.5, 4.9). A number with more
    whole digits than that is written in full, as the sentences write it
    (:func:`calc.modes.in_full`): 1244928, not 1.24493e+06. Given the ``limit`` it is
    held to (in the same unit; an upper one, or a lower one with ``bound="min"``), a value
    is written with as many more digits as it takes to read beyond the limit where it is
    beyond it, and not where it is not: a drive frequency of 1574.7236 Hz beyond a limit of
    1574.72 Hz is 1574.724, not the limit.

    Examples
    --------
    >>> significant(52.5), significant(1333.5673), significant(0.5, 3), significant(4.9, trim=True)
    ('52.5000', '1333.57', '0.500', '4.9')
    >>> significant(1244928.3), significant(-2.5e7, trim=True), significant(4e-5)
    ('1244928', '-25000000', '4.00000e-05')
    >>> significant(1.2345678e22)
    '12345678000000000000000'
    >>> significant(1574.7236, limit=1574.72), significant(1574.7251, limit=1574.7252)
    ('1574.724', '1574.725')
    >>> significant(1574.7236, limit=1574.725), significant(2227.0, limit=1574.72)
    ('1574.72', '2227.00')
    >>> significant(59.989472, limit=59.9895, bound="min")
    '59.98947'
    >>> significant(1.5999999999999999, 6, True, 1.6, "min")
    '1.5999999999999999'
    """

    def written(digits: int) -> str:
        text = f"{value:.{digits}g}" if trim else f"{value:#.{digits}g}".rstrip(".")
        return whole_digits(value) if "e+" in text else text

    text = written(digits)
    if limit is not None and math.isfinite(value):
        beyond = operator.gt if bound == "max" else operator.lt
        while digits < 17 and beyond(float(text), limit) != beyond(value, limit):
            digits += 1
            text = written(digits)
    return text


# Advance widths in em of DejaVu Sans, the datasheet's font, regular and bold, for the
# characters of numbers, limits and units; any other counts as 1 em, as wide as its
# widest letters (m: 0.974 em).
_DIGITS = "0123456789"
_ADVANCE = {
    **dict.fromkeys(_DIGITS, 0.636), ".": 0.318, ",": 0.318, " ": 0.318, "\u00a0": 0.318,
    "-": 0.361, "−": 0.838, "+": 0.838, "e": 0.615, "≤": 0.838, "≥": 0.838, "/": 0.337,
    "²": 0.401, "³": 0.401, "µ": 0.636, "°": 0.5, "·": 0.318, "(": 0.39, ")": 0.39,
    "k": 0.579, "m": 0.974, "M": 0.863, "G": 0.775, "H": 0.752, "z": 0.525, "s": 0.521,
    "N": 0.748, "g": 0.635, "n": 0.634, "p": 0.635, "i": 0.278, "l": 0.278, "f": 0.352,
    "r": 0.411, "t": 0.392, "u": 0.634, "h": 0.634, "o": 0.612, "a": 0.613, "c": 0.55,
}  # fmt: skip
_BOLD_ADVANCE = {
    **_ADVANCE, **dict.fromkeys(_DIGITS, 0.696), ".": 0.38, ",": 0.38, " ": 0.348,
    "\u00a0": 0.348, "-": 0.415, "e": 0.678, "/": 0.365, "²": 0.438, "³": 0.438, "µ": 0.736,
    "·": 0.38, "(": 0.457, ")": 0.457, "k": 0.665, "m": 1.042, "M": 0.995, "G": 0.821,
    "H": 0.837, "z": 0.582, "s": 0.595, "N": 0.837, "g": 0.716, "n": 0.712, "p": 0.716,
    "i": 0.343, "l": 0.343, "f": 0.435, "r": 0.493, "t": 0.478, "u": 0.712, "h": 0.712,
    "o": 0.687, "a": 0.675, "c": 0.593,
}  # fmt: skip


def _room(share: float) -> float:
    """The room, in em of the tables' 8.5 pt, of a fixed column taking ``share`` of the
    182 mm between the A4 page's margins (and of the sheet on screen), less its cells'
    2.8 mm of padding (templates/datasheet.css)."""
    return (share * 182.0 - 2.8) / 25.4 * 72.0 / 8.5


FIT_ROOM = {"mode": _room(0.1625), "check": _room(0.15), "limit": _room(0.12)}
"""The columns of the datasheet's fixed tables that hold numbers: a mode's in table 2, a
mode's and the limit's in the checks."""
FIT_SIZES = (8.5, 7.0, 6.0, 5.0, 4.5)
"""The sizes, in pt, a number is set at to stay within its column: the tables' own, then
those of the classes fit-1 to fit-4 (templates/datasheet.css)."""


def text_width(text: str, bold: bool = False) -> float:
    """The width of ``text`` in DejaVu Sans, in em.

    >>> round(text_width("1333.57"), 3), round(text_width("≤ 1000 m/s²"), 3)
    (4.134, 6.251)
    """
    advance = _BOLD_ADVANCE if bold else _ADVANCE
    return sum(advance.get(c, 1.0) for c in text)


def fitted(parts: str | tuple[str, ...], column: str, bold: bool = False) -> str:
    """The classes that keep a number whole within its ``column`` of :data:`FIT_ROOM`.
    ``parts`` are pieces that may stand one under the other where the whole is too wide
    for one line (a limit and its unit). In order: on one line at the tables' size (''),
    on one line at 7 pt (' fit-1'), then the pieces on lines of their own (' wrap'), at
    the first of :data:`FIT_SIZES` at which the widest fits (' wrap fit-N'; the last
    where none does).

    A datasheet's tables have fixed columns, so that their layout does not depend on the
    numbers; a number wider than its column broke across lines ('99019118925201' over
    '4') or ran into the next cell ('≥ 68.33 mm/s' by 7 pt).

    >>> fitted("1333.57", "mode"), fitted("998999999990190000", "mode")
    ('', ' fit-2')
    >>> fitted(("≤ 1000", "m/s²"), "limit"), fitted(("≥ 68.33", "mm/s"), "limit")
    ('', ' fit-1')
    >>> fitted(("≤ 3000000", "rpm"), "limit"), fitted(("≤ 0.13297781", "kHz"), "limit")
    (' wrap', ' wrap fit-1')
    >>> fitted(("", ""), "limit")
    ''
    """
    pieces = (parts,) if isinstance(parts, str) else tuple(p for p in parts if p)
    room = 0.99 * FIT_ROOM[column] * FIT_SIZES[0]  # in pt; 1 % for the rounding of advances
    whole = text_width(" ".join(pieces), bold)
    widest = max((text_width(piece, bold) for piece in pieces), default=0.0)  # none: ''
    ways: list[tuple[str, float, tuple[float, ...]]]
    if len(pieces) == 1:
        ways = [("", whole, FIT_SIZES)]
    else:  # on one line at the tables' size or at 7 pt, else a piece a line
        ways = [("", whole, FIT_SIZES[:2]), (" wrap", widest, FIT_SIZES)]
    for wrap, width, sizes in ways:
        for size in sizes:
            if width * size <= room:
                step = FIT_SIZES.index(size)
                return f"{wrap}{f' fit-{step}' if step else ''}"
    wrap = ways[-1][0]
    return f"{wrap} fit-{len(FIT_SIZES) - 1}"


@functools.cache
def environment() -> jinja2.Environment:
    """The shared template environment."""
    import jinja2

    folder = resources.files("calc.templates")
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(folder)),
        autoescape=jinja2.select_autoescape(["html", "html.j2", "svg", "xml"]),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters["sig"] = significant
    env.filters["kappa"] = kappa_text
    env.filters["fit"] = fitted
    env.filters["md"] = markdown_text
    env.filters["cut_at_word"] = cut_at_word
    env.filters["direction"] = text_direction
    env.filters["isolated"] = isolated
    env.filters["css_string"] = css_string
    return env


def text_direction(text: str) -> str:
    """``"rtl"`` for a text whose first letter with a direction of its own is of a
    right-to-left script (Hebrew, Arabic, ...), else ``"ltr"``: the direction that
    ``dir="auto"`` finds (rule P2 of the Unicode bidirectional algorithm), written out
    for WeasyPrint, which reads no ``dir="auto"``. A name written right to left and set in
    the left-to-right page had its neutral characters in the wrong place ("!" of
    'מנוע בדיקה!' at its start, the brackets of '(v2)' turned about).

    >>> text_direction("מנוע בדיקה!"), text_direction("3 محرك"), text_direction("Motor מנוע")
    ('rtl', 'rtl', 'ltr')
    >>> text_direction("42 (2)")
    'ltr'
    """
    for char in text:
        kind = unicodedata.bidirectional(char)
        if kind in ("R", "AL"):
            return "rtl"
        if kind == "L":
            return "ltr"
    return "ltr"


def isolated(text: str) -> str:
    """``text`` for a place that takes no markup (the PDF's running header): a
    right-to-left one between the Unicode marks that isolate it as such (RLI ... PDI), as
    ``<bdi dir="rtl">`` does in the page; any other as it is.

    >>> isolated("מנוע!") == "\u2067מנוע!\u2069", isolated("Motor")
    (True, 'Motor')
    """
    return f"\u2067{text}\u2069" if text_direction(text) == "rtl" else text


def css_string(text: str) -> Markup:
    r"""``text`` as a quoted CSS string, for a ``<style>`` element: each character but an
    ASCII letter or digit as a six-digit escape, so that nothing in it can end the
    string, the rule or the element (``</style>``), and no escape takes the character
    after it. Markup (a block of the template) is read as the text it shows.

    >>> print(css_string("A&B </style>"))
    "A\000026B\000020\00003c\00002fstyle\00003e"
    """
    from markupsafe import Markup

    if isinstance(text, Markup):
        text = text.unescape()
    plain = (c if c.isascii() and c.isalnum() else f"\\{ord(c):06x}" for c in text)
    return Markup(f'"{"".join(plain)}"')  # safe: only letters, digits and escapes


def cut_at_word(text: str, width: int, *, end: str = "", sep: str = " ") -> str:
    """``text`` in at most ``width`` characters, ``end`` added where it is cut: cut at the
    last ``sep`` within them where that keeps at least half of them, else at the limit.

    jinja's ``truncate`` cut at the last space whatever it kept: a name 'X ' and 100
    letters became 'X…'.

    >>> cut_at_word("Piezo stage with a long name", 16, end="…")
    'Piezo stage…'
    >>> cut_at_word("X " + "a" * 100, 12, end="…")
    'X aaaaaaaaa…'
    >>> cut_at_word("short", 12, end="…")
    'short'
    """
    if len(text) <= width:
        return text
    room = width - len(end)
    word_end = text.rfind(sep, 0, room + 1)
    kept = text[:word_end] if word_end >= room // 2 else text[:room]
    return kept.rstrip(sep) + end


_MARKDOWN_SPECIAL = re.compile(r"([\\`*_{}\[\]<>()#+!|~&$])")  # $: GitHub's math


def markdown_text(text: str) -> str:
    r"""``text`` as literal Markdown: its punctuation that Markdown reads (emphasis, code,
    links, HTML, table cells, GitHub's $math$) backslash-escaped, as CommonMark allows
    for any.

    >>> print(markdown_text("**Bold** <b>x</b> | y"))
    \*\*Bold\*\* \<b\>x\</b\> \| y
    """
    return _MARKDOWN_SPECIAL.sub(r"\\\1", text)


def render(template: str, **context: Any) -> str:
    """Render ``templates/<template>`` with ``context``."""
    return environment().get_template(template).render(**context)
