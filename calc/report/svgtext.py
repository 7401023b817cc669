"""Plain SVG texts drawn by WeasyPrint in one piece instead of letter by letter.

WeasyPrint lays out and draws each letter of an SVG ``<text>`` on its own
(``weasyprint.svg.text.text``), so that any letter may have its own position or
rotation. The figures of a datasheet have none: each text is one string at one point.
Laying out their letters one by one was a fifth of the work of drawing a figure into the
PDF, some 6 % of a datasheet.

:func:`install` puts :func:`draw_text` in the place of WeasyPrint's function. A plain
text (see :func:`is_plain`) is laid out once, whole, with the font, size, weight, fill
and stroke WeasyPrint's function gives it, at the same point, with the same box for
its anchoring; every other text goes to WeasyPrint's function. Kerning and ligatures
are off in the whole string, as they are between letters laid out one by one, so each
glyph lands where WeasyPrint would have put it, within a fraction of a pixel (tested).
A string whose letters a whole layout would shape, join or reorder (marks, right-to-left
scripts, emoji sequences, line separators; see :func:`simple_letters`) is not plain.

The function it stands in for is not a public part of WeasyPrint, so :func:`install`
changes nothing unless the installed WeasyPrint is the release it was written against
(:data:`WRITTEN_FOR`); with any other, texts are drawn letter by letter as before.
"""

from __future__ import annotations

import sys
import unicodedata
from math import inf
from typing import Any

# the release of WeasyPrint whose SVG text drawing draw_text follows
WRITTEN_FOR = "70.0"
# attributes that place or space the letters of a text one by one
PER_LETTER = frozenset(
    {"dx", "dy", "rotate", "textLength", "lengthAdjust", "letter-spacing", "display-anchor",
     "dominant-baseline", "alignment-baseline", "direction", "writing-mode"}
)  # fmt: skip

_original: Any = None


def install() -> bool:
    """Draw plain SVG texts with :func:`draw_text` from now on, in this process; whether
    it is in place (False where WeasyPrint is not the release it was written against)."""
    global _original
    import weasyprint  # type: ignore[import-untyped]
    import weasyprint.svg as svg  # type: ignore[import-untyped]

    if _original is not None:
        return True
    if weasyprint.__version__ != WRITTEN_FOR:
        return False
    _original = svg.text
    _replace(_original, draw_text)
    return True


def uninstall() -> None:
    """Give WeasyPrint its own function back (for comparisons)."""
    global _original
    if _original is not None:
        _replace(draw_text, _original)
        _original = None


def _replace(old: Any, new: Any) -> None:
    """Draw texts with ``new`` instead of ``old``: draw_node tells texts from other
    elements by this function, under either name (the tags' table, the module's)."""
    import weasyprint.svg as svg

    for tag, function in list(svg.TAGS.items()):
        if function is old:
            svg.TAGS[tag] = new
    svg.text = new


def is_plain(node: Any) -> bool:
    """Whether a node is a ``<text>`` of nothing but its string, at one x and one y
    (each given or not), with nothing that moves, turns or spaces single letters."""
    from weasyprint.svg.utils import normalize  # type: ignore[import-untyped]

    attrib = node.attrib
    return (
        node.tag == "text"
        and bool(node.text)
        and simple_letters(node.text)
        and not attrib.keys() & PER_LETTER
        and all(len(normalize(attrib.get(axis, "0")).split(" ")) == 1 for axis in ("x", "y"))
        and not list(node)
    )


# Letters, digits, punctuation, symbols and spaces: what a layout of the whole string
# places one after the other, each as on its own. Not marks (a layout composes them with
# the letter before), format characters (joiners, bidi controls), line and paragraph
# separators (a layout ends its first line there), controls, surrogates, private use.
_SIMPLE_CATEGORIES = frozenset(
    {"Lu", "Ll", "Lt", "Lm", "Lo", "Nd", "Nl", "No", "Pc", "Pd", "Ps", "Pe", "Pi", "Pf", "Po",
     "Sm", "Sc", "Sk", "So", "Zs"}
)  # fmt: skip
# Right-to-left letters and Arabic digits: a whole layout orders (and joins) them.
_REORDERED = frozenset({"R", "AL", "AN"})
# From here on, regional indicators, emoji modifiers and other emoji that combine in
# sequences.
_EMOJI_PLANE = 0x1F000


def simple_letters(text: str) -> bool:
    """Whether a layout of the whole string draws each character as a layout of it
    alone does, side by side: no character in it is shaped, joined, reordered or ends
    the line in a layout of the whole."""
    if text.isascii():
        return text.isprintable()
    return all(
        unicodedata.category(c) in _SIMPLE_CATEGORIES
        and unicodedata.bidirectional(c) not in _REORDERED
        and ord(c) < _EMOJI_PLANE
        for c in text
    )


def draw_text(svg: Any, node: Any, font_size: float) -> None:
    """Draw an SVG text node as WeasyPrint's ``weasyprint.svg.text.text`` does, in one
    piece where it is plain (:func:`is_plain`)."""
    if not is_plain(node):
        _original(svg, node, font_size)
        return
    from weasyprint.css.properties import INITIAL_VALUES  # type: ignore[import-untyped]
    from weasyprint.draw.text import draw_emojis, draw_first_line  # type: ignore[import-untyped]
    from weasyprint.matrix import Matrix  # type: ignore[import-untyped]
    from weasyprint.svg.bounding_box import extend_bounding_box  # type: ignore[import-untyped]
    from weasyprint.svg.utils import normalize, size
    from weasyprint.text.line_break import split_first_line  # type: ignore[import-untyped]

    text = sys.modules["weasyprint.svg.text"]  # the module, which its function shadows
    style = text.Style()
    style.update(INITIAL_VALUES)
    style.font_config = svg.font_config
    style["font_family"] = [
        font.strip("\"'") for font in node.get("font-family", "sans-serif").split(",")
    ]
    style["font_style"] = node.get("font-style", "normal")
    style["font_size"] = font_size
    weight = node.get("font-weight", 400)
    try:
        style["font_weight"] = {"normal": 400, "bold": 700}.get(weight) or int(weight)
    except ValueError:
        style["font_weight"] = 400
    # as between letters laid out one by one
    style["font_kerning"] = "none"
    style["font_variant_ligatures"] = "none"
    layout, _, _, width, height, baseline = split_first_line(node.text, style, svg.context, inf, 0)

    attrib = node.attrib
    x = size(normalize(attrib["x"]).strip(), font_size, svg.inner_width) if "x" in attrib else None
    y = size(normalize(attrib["y"]).strip(), font_size, svg.inner_height) if "y" in attrib else None
    if x:
        svg.cursor_d_position[0] = 0
    if y:
        svg.cursor_d_position[1] = 0
    x = svg.cursor_position[0] if x is None else x
    y = svg.cursor_position[1] if y is None else y
    svg.cursor_position = x + width, y
    x_position = x + svg.cursor_d_position[0]
    y_position = y + svg.cursor_d_position[1]
    node.text_bounding_box = extend_bounding_box(
        node.text_bounding_box,
        ((x_position, y_position - baseline), (x_position + width, y_position - baseline + height)),
    )

    svg.stream.push_state()
    fill, stroke = svg.set_graphical_state(node, font_size)
    svg.stream.begin_text()
    layout.reactivate(style)
    svg.fill_stroke(fill, stroke, text=True)
    box = text.TextBox(layout, style)
    box.baseline = baseline
    matrix = Matrix(a=1, d=-1, e=x_position, f=y_position)
    emojis = draw_first_line(svg.stream, box, "none", "none", matrix)
    svg.stream.end_text()
    svg.stream.pop_state()
    draw_emojis(svg.stream, style, x, y, emojis)
