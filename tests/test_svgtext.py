"""calc.report.svgtext: the figures' texts drawn whole, where WeasyPrint puts their letters."""

from __future__ import annotations

import datetime as dt
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image, ImageFilter

from calc.report import svgtext
from calc.report.context import build_datasheet
from calc.report.plots import svg_data_url
from calc.report.render import render_html, render_pdf

DPI = 200  # a pixel is 0.36 pt
# How far a glyph may move: placed by the whole string's advances instead of those of
# one-letter layouts, each glyph lands within a fraction of a pixel of its place.
# Measured on the paper's datasheet: 0.014-0.017 % of the pixels of a page with figures
# differ at all, and after allowing each pixel a move of one pixel at most 11 of 255
# levels are left (on glyph edges that moved by a fraction of a pixel). With kerning
# between the letters, which moves glyphs further, it is 0.05 % and 23 levels: the
# bounds below lie between.
NEIGHBOURHOOD_LEVELS = 16
DIFFERING_AT_MOST = 0.0003  # of the pixels of a page


@contextmanager
def letter_by_letter() -> Iterator[None]:
    """WeasyPrint's own drawing of SVG texts, for the duration of the block."""
    svgtext.uninstall()
    try:
        yield
    finally:
        assert svgtext.install()


@contextmanager
def handed_on() -> Iterator[list[str]]:
    """The texts :func:`svgtext.draw_text` hands to WeasyPrint's own function."""
    original = svgtext._original
    texts: list[str] = []

    def spy(svg: Any, node: Any, font_size: float) -> None:
        texts.append(node.text or "")
        original(svg, node, font_size)

    svgtext._original = spy
    try:
        yield texts
    finally:
        svgtext._original = original


def pages(pdf: bytes, folder: Path, name: str) -> list[np.ndarray[Any, Any]]:
    """The PDF's pages rasterised by pdftoppm, grey, as arrays."""
    from conftest import rasterised

    return [np.asarray(p.convert("L"), dtype=int) for p in rasterised(pdf, folder, name, DPI)]


def picture(svg: str, width: str) -> str:
    """An HTML page of nothing but the SVG, ``width`` wide."""
    return f'<img src="{svg_data_url(svg.encode())}" style="width: {width}">'


def beyond_a_pixel(a: np.ndarray[Any, Any], b: np.ndarray[Any, Any]) -> int:
    """How many levels a pixel of ``a`` lies outside the range of the 3x3 neighbourhood of
    its place in ``b``, at most."""
    image = Image.fromarray(b.astype(np.uint8))
    high = np.asarray(image.filter(ImageFilter.MaxFilter(3)), dtype=int)
    low = np.asarray(image.filter(ImageFilter.MinFilter(3)), dtype=int)
    return int(max((a - high).max(), (low - a).max()))


@pytest.fixture(scope="module")
def installed() -> None:
    import weasyprint

    if weasyprint.__version__ != svgtext.WRITTEN_FOR:  # then draw_text is never put in
        pytest.skip(f"WeasyPrint {weasyprint.__version__}: texts are drawn letter by letter")
    render_pdf("<p>x</p>")  # the first PDF of the process installs it
    assert svgtext._original is not None


@pytest.mark.usefixtures("installed")
def test_the_datasheet_pages_are_those_of_letters_laid_out_one_by_one(
    paper_motor: Any, tmp_path: Path
) -> None:
    html = render_html(build_datasheet(paper_motor, date=dt.date(2023, 11, 14)))
    with handed_on() as others:
        whole = render_pdf(html)
    assert others == []  # every text of the figures is drawn whole
    with letter_by_letter():
        by_letter = render_pdf(html)
    assert whole != by_letter  # so the comparison below compares two drawings
    new, old = pages(whole, tmp_path, "whole"), pages(by_letter, tmp_path, "letters")
    assert len(new) == len(old) >= 2
    for a, b in zip(new, old, strict=True):
        assert (a < 128).any()  # something is drawn
        assert_alike(a, b)


def assert_alike(a: np.ndarray[Any, Any], b: np.ndarray[Any, Any]) -> None:
    """Two rasterised pages differ by glyphs moved a fraction of a pixel at most."""
    assert a.shape == b.shape
    assert np.count_nonzero(a != b) <= DIFFERING_AT_MOST * a.size
    assert beyond_a_pixel(a, b) <= NEIGHBOURHOOD_LEVELS
    assert beyond_a_pixel(b, a) <= NEIGHBOURHOOD_LEVELS


OTHER_TEXTS = {
    "one x a letter": '<text x="10 20 30" y="40">abc</text>',
    "a shift": '<text x="10" y="40" dx="3">abc</text>',
    "turned letters": '<text x="10" y="40" rotate="30">abc</text>',
    "letter spacing": '<text x="10" y="40" letter-spacing="4">abc</text>',
    "a length to fill": '<text x="10" y="40" textLength="80">abc</text>',
    "a baseline": '<text x="10" y="40" dominant-baseline="middle">abc</text>',
    "a right-to-left run": '<text x="10" y="40" direction="rtl">abc</text>',
    "a tspan": '<text x="10" y="40">ab<tspan fill="red">c</tspan></text>',
    # strings a whole layout would shape, join, reorder or cut
    "a line separator": '<text x="10" y="40">ab\u2028cd</text>',
    "Hebrew": '<text x="10" y="40">ab שלום</text>',
    "Arabic": '<text x="10" y="40">ab مرحبا</text>',
    "a combining accent": '<text x="10" y="40">abe\u0301</text>',
    "an emoji sequence": '<text x="10" y="40">ab\u2764\ufe0f</text>',
    "a joiner": '<text x="10" y="40">ab\u200dc</text>',
    "flags": '<text x="10" y="40">ab\U0001f1e9\U0001f1ea</text>',
}


@pytest.mark.usefixtures("installed")
@pytest.mark.parametrize("element", OTHER_TEXTS.values(), ids=OTHER_TEXTS.keys())
def test_other_texts_are_drawn_by_weasyprint(element: str) -> None:
    """Texts that place, turn or space their letters one by one go to WeasyPrint's own
    function, and the PDF is byte for byte what WeasyPrint makes of them alone."""
    svg = f'<svg xmlns="http://www.w3.org/2000/svg" width="200" height="60">{element}</svg>'
    html = picture(svg, "100mm")
    with handed_on() as others:
        pdf = render_pdf(html)
    assert "".join(others).startswith("ab")
    with letter_by_letter():
        assert render_pdf(html) == pdf


PLAIN_TEXTS = (
    '<text x="4" y="12">AVATAR office To Wa ffi fl Ty</text>',  # kerning and ligatures
    '<text x="196" y="24" text-anchor="end" font-weight="bold">AVATAR office</text>',
    '<text x="100" y="36" text-anchor="middle" font-size="9px">Figure 6 · κ = 0.61</text>',
    '<text x="50%" y="4em" font-family="DejaVu Serif" font-style="italic">x [µm/s²]</text>',
    '<text y="58" fill="#1565c0" stroke="#d84315" stroke-width="0.3">no x −1000 ς∞</text>',
)


@pytest.mark.usefixtures("installed")
def test_plain_texts_are_where_weasyprint_puts_them(tmp_path: Path) -> None:
    """Strings that kerning or ligatures would change, anchored at their start, middle
    and end, in other fonts, sizes, units and paints, at the figures' scale (a user unit
    a point): as letter by letter (measured: 0.008 % of the pixels differ, none beyond a
    pixel's move; with kerning 0.15 % and 255 levels, with ligatures 0.07 % and 255)."""
    svg = (
        '<svg xmlns="http://www.w3.org/2000/svg" width="200" height="64" font-size="8px">'
        + "".join(PLAIN_TEXTS)
        + "</svg>"
    )
    html = picture(svg, "200pt")
    with handed_on() as others:
        whole = render_pdf(html)
    assert others == []
    with letter_by_letter():
        by_letter = render_pdf(html)
    (new,), (old,) = pages(whole, tmp_path, "whole"), pages(by_letter, tmp_path, "letters")
    assert np.count_nonzero(new < 128) > 2000  # the texts are drawn
    assert_alike(new, old)


@pytest.mark.usefixtures("installed")
def test_a_plain_text_is_drawn_whole() -> None:
    svg = (
        '<svg xmlns="http://www.w3.org/2000/svg" width="200" height="60">'
        '<text x="10" y="40" transform="rotate(-90 10 40)" font-weight="bold"'
        ' text-anchor="end" fill="#444444">κ = 0.61</text></svg>'
    )
    with handed_on() as others:
        render_pdf(picture(svg, "100mm"))
    assert others == []


def test_it_stays_out_of_another_release(monkeypatch: pytest.MonkeyPatch) -> None:
    """draw_text follows a function WeasyPrint does not publish: with another release of
    WeasyPrint it is not put in, and texts are drawn letter by letter."""
    import weasyprint
    import weasyprint.svg

    if weasyprint.__version__ != svgtext.WRITTEN_FOR:
        pytest.skip(f"WeasyPrint {weasyprint.__version__} is another release already")
    render_pdf("<p>x</p>")
    with letter_by_letter():
        own = weasyprint.svg.text
        for other in ("71.0", "70.1"):
            monkeypatch.setattr(weasyprint, "__version__", other)
            assert not svgtext.install()
            assert weasyprint.svg.text is own
            assert svgtext.draw_text not in weasyprint.svg.TAGS.values()
        monkeypatch.undo()
    assert weasyprint.svg.TAGS["text"] is svgtext.draw_text
