"""calc.report.render: self-contained HTML, A4 PDF, user text inert in both."""

from __future__ import annotations

import datetime as dt
import io
import logging
import os
import re
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path
from typing import Any

import pytest
from conftest import MOTORS
from hypothesis import given, settings
from hypothesis import strategies as st
from pypdf import PdfReader
from test_datasheet_motors import HOSTILE, HOSTILE_NAME, INCLINED, LONG_LIMITS, WIDEST

from calc.motorfile import parse_motor
from calc.report import render
from calc.report.context import build_datasheet
from calc.report.render import data_only_fetcher, render_html, render_pdf
from calc.templating import css_string

DATE = dt.date(2023, 11, 14)
A4 = (210 / 25.4 * 72, 297 / 25.4 * 72)  # 210 mm x 297 mm in pt


class Elements(HTMLParser):
    """Every start tag with its attributes, and the text of each element kind."""

    def __init__(self) -> None:
        super().__init__()
        self.tags: list[tuple[str, dict[str, str | None]]] = []
        self.text: dict[str, str] = {}
        self._open: list[str] = []

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        self.tags.append((tag, dict(attrs)))
        self._open.append(tag)

    def handle_endtag(self, tag: str) -> None:
        if tag in self._open:
            while self._open.pop() != tag:
                pass

    def handle_data(self, data: str) -> None:
        if self._open:
            self.text[self._open[-1]] = self.text.get(self._open[-1], "") + data


def elements(html: str) -> Elements:
    parser = Elements()
    parser.feed(html)
    return parser


@pytest.fixture(scope="module")
def hostile() -> tuple[str, bytes]:
    html = render_html(build_datasheet(parse_motor(HOSTILE, "hostile.yaml"), date=DATE))
    return html, render_pdf(html)


@pytest.fixture(scope="module")
def paper_html(paper_motor) -> str:  # type: ignore[no-untyped-def]
    return render_html(build_datasheet(paper_motor, date=DATE))


def pdf_text(pdf: bytes) -> list[str]:
    return [page.extract_text() for page in PdfReader(io.BytesIO(pdf)).pages]


def page_of(pages: list[str], text: str) -> int:
    """The number of the one page that holds ``text`` (an error where none or several do)."""
    (page,) = [n for n, page in enumerate(pages) if text in page]
    return page


def test_the_html_is_self_contained(paper_html: str) -> None:
    parsed = elements(paper_html)
    tags = {tag for tag, _ in parsed.tags}
    assert "script" not in tags
    assert "link" not in tags  # the stylesheet is inline
    assert "style" in tags
    for tag, attrs in parsed.tags:
        for name in ("src", "href", "srcset", "action", "data", "poster"):
            value = attrs.get(name)
            assert value is None or value.startswith("data:"), (tag, name, value)
    images = [attrs for tag, attrs in parsed.tags if tag == "img"]
    assert len(images) == 2  # figures 10-12 and figures 6-9
    assert all(a["src"].startswith("data:image/svg+xml;base64,") for a in images)  # type: ignore[union-attr]
    assert all(a.get("alt") for a in images)
    policy = [a for tag, a in parsed.tags if tag == "meta" and a.get("http-equiv")]
    assert policy[0]["content"].startswith("default-src 'none'")  # type: ignore[union-attr]
    assert not re.search(r"url\(|@import", paper_html)  # no fetch from the CSS either


def test_user_text_stays_text_in_the_html(hostile: tuple[str, bytes]) -> None:
    html, _ = hostile
    parsed = elements(html)
    tags = [tag for tag, _ in parsed.tags]
    assert "script" not in tags
    assert "a" not in tags
    assert [a["src"][:5] for tag, a in parsed.tags if tag == "img"] == ["data:"] * 2  # type: ignore[index]
    assert parsed.text["bdi"] == HOSTILE_NAME  # the heading's, isolated in its direction
    assert parsed.text["title"].startswith(HOSTILE_NAME)
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in html
    assert "</style><script>" not in html


def test_user_text_stays_text_in_the_pdf(hostile: tuple[str, bytes]) -> None:
    _, pdf = hostile
    text = pdf_text(pdf)
    assert HOSTILE_NAME in text[0].replace("\n", "")
    reader = PdfReader(io.BytesIO(pdf))
    assert "/JavaScript" not in pdf.decode("latin-1")
    assert "/JS" not in reader.trailer["/Root"]
    for page in reader.pages:  # the figures are vector drawings, no image was loaded
        xobjects = page["/Resources"].get("/XObject", {})
        assert all(x.get_object().get("/Subtype") != "/Image" for x in xobjects.values())


def test_the_mode_table_writes_a_value_beyond_its_actuator_limit_beyond_it() -> None:
    """The table-2 values are those of `inertia modes`, in its digits: a drive frequency
    of 1574.7236 Hz beyond a max_frequency of 1574.72 Hz was 1574.72, the limit, there as
    in `inertia modes`; it reads beyond it in both now."""
    text = (MOTORS / "hunstig2013.yaml").read_text(encoding="utf-8")
    motor = parse_motor(text + "actuator:\n  max_frequency: 1574.72 Hz\n", "lim.yaml")
    html = render_html(build_datasheet(motor, date=DATE))
    row = re.search(r"drive frequency.*?</tr>", html[html.index("table 2 of the paper") :], re.S)
    assert row is not None
    values = re.findall(r'<span class="value">([^<]*)</span>', row.group(0))
    assert values == ["749.868", "1574.724", "1113.50", "2227.00"], values


def test_the_recommended_figures_read_beyond_the_limits_they_fail() -> None:
    """A required mode that fails min_velocity 0.0599895 m/s (v̄∞ = 0.0599894716 m/s) and
    min_smoothness 1.6 (ς∞ = 1.5999999999999999) was shown in the box and the index's row
    as 59.9895 mm/s and 1.6, its limits, under the sentence that said it fails them; they
    read beyond them now, as the checks table and `inertia check` write them. Figures it
    does not fail keep their 6 digits."""
    from calc.report.context import Stamp, index_entry
    from calc.report.render import render_index

    text = (MOTORS / "hunstig2013.yaml").read_text(encoding="utf-8")
    limits = (
        "requirements:\n  mode: continuous-stick-slip\n  min_velocity: 0.0599895 m/s\n"
        "  min_smoothness: 1.6\n"
    )
    sheet = build_datasheet(parse_motor(text + limits, "s16.yaml"), date=DATE)
    shown = re.findall(r"<dd>([^< ]*)", render_html(sheet).split('class="highlights"')[1])
    assert shown[:4] == ["59.98947", "1270.06", "1.5999999999999999", "1574.72"], shown
    row = render_index([index_entry(sheet, "s16.html", None)], [], Stamp("0.1.0", "2023-11-14"))
    cells = re.findall(r'<td class="num">([^<]*)</td>', row)
    assert cells == ["59.98947", "1270.06", "1.5999999999999999", "1574.72"], cells
    # a mode that meets them, as the file's own motor does, is shown in its 6 digits
    plain = build_datasheet(parse_motor(text, "paper.yaml"), date=DATE)
    shown = re.findall(r"<dd>([^< ]*)", render_html(plain).split('class="highlights"')[1])
    assert shown[:4] == ["68.3283", "2694.21", "2.7", "2227.00"], shown


def test_the_index_names_the_q_of_its_start_up_time() -> None:
    """The index's column of start-up times is T·p_0.99, as the datasheets' box and
    table 2, `inertia modes` and `inertia size` write it; it was 'T·p [µs]', which says
    not to what fraction of v̄∞."""
    from calc.report.context import Stamp, index_entry
    from calc.report.render import render_index

    sheet = build_datasheet(
        parse_motor((MOTORS / "hunstig2013.yaml").read_text("utf-8")), date=DATE
    )
    page = render_index([index_entry(sheet, "a.html", None)], [], Stamp("0.1.0", "2023-11-14"))
    header = re.findall(r'<th scope="col"[^>]*>(.*?)</th>', page)
    assert "<var>T·p</var><sub>0.99</sub> [µs]" in header, header


@settings(max_examples=300)
@given(st.text(st.characters(exclude_characters="\x00", exclude_categories=["Cs"])))
def test_a_css_string_reads_back_as_its_text(text: str) -> None:
    """The running texts given to a browser's print (templates/base.html.j2) are CSS
    strings in a <style>: read by a CSS parser, each is its text, whatever the text, and
    holds nothing that could end the string or the element. (U+0000 reads back as U+FFFD
    in CSS; a motor file cannot hold it.)"""
    import tinycss2
    from markupsafe import escape

    quoted = css_string(text)
    assert quoted.isascii()
    assert not set("<>&\n") & set(quoted)
    for written in quoted, css_string(escape(text)):  # a template's block is Markup
        token = tinycss2.parse_one_component_value(str(written))
        assert token.type == "string"
        assert token.value == text


def test_the_fetcher_fetches_data_urls_only(tmp_path: Path) -> None:
    fetcher = data_only_fetcher()
    assert fetcher.fetch("data:text/plain,inert").read() == b"inert"
    secret = tmp_path / "secret.txt"
    secret.write_text("secret")
    for url in (secret.as_uri(), "http://127.0.0.1:9/x.png", "ftp://127.0.0.1/x"):
        with pytest.raises(ValueError, match="data: URLs only"):
            fetcher.fetch(url)
    # and WeasyPrint really goes through it: a local image is not embedded
    from PIL import Image

    picture = tmp_path / "picture.png"
    Image.new("RGB", (8, 8), "red").save(picture)
    html = f'<html><body><img src="{picture.as_uri()}"><p>x</p></body></html>'

    def images(pdf: bytes) -> int:
        resources = PdfReader(io.BytesIO(pdf)).pages[0]["/Resources"]
        return len(resources.get("/XObject", {}))

    from weasyprint import HTML

    assert images(HTML(string=html).write_pdf()) == 1  # WeasyPrint alone would embed it
    assert images(render_pdf(html)) == 0


def test_the_upper_bound_cites_the_section_that_states_it(paper_html: str) -> None:
    """The paper says the ideal modes bound real motors in section 4.6 (and its abstract);
    the note cited section 4.7, its limitations, which does not say so."""
    note = "upper bounds for a real motor in the same mode (section 4.6)."
    assert note in paper_html
    assert "(section 4.7)" not in paper_html


def test_the_same_input_gives_the_same_html(paper_motor, paper_html: str) -> None:  # type: ignore[no-untyped-def]
    again = render_html(build_datasheet(paper_motor, date=DATE))
    assert again == paper_html


def test_pdf_pages(paper_html: str, caplog: pytest.LogCaptureFixture) -> None:
    render._print_setup.cache_clear()  # the stylesheet is parsed again, under caplog
    with caplog.at_level(logging.WARNING, logger="weasyprint"):
        pdf = render_pdf(paper_html)
    assert not caplog.records, [r.getMessage() for r in caplog.records]  # all CSS understood
    reader = PdfReader(io.BytesIO(pdf))
    pages = len(reader.pages)
    assert 2 <= pages <= 4
    for number, page in enumerate(reader.pages, start=1):
        assert (float(page.mediabox.width), float(page.mediabox.height)) == pytest.approx(A4)
        text = page.extract_text()
        assert f"page {number} of {pages}" in text
        assert "Hunstig 2013 test motor" in text  # the running header
        assert "inertia-calc" in text  # the footer
    assert reader.metadata["/CreationDate"] == "D:20231114"
    assert reader.metadata["/Title"].startswith("Hunstig 2013 test motor")


def test_the_pdf_subject_is_the_motor_description() -> None:
    """The PDF had a Title and a Creator, but no Subject: the file's description, which
    the page shows under the name, is that (on one line), in the HTML's description too."""
    text = INCLINED.replace(
        "description: Rod at 30 deg, slider climbing in the positive direction.",
        'description: "Rod at 30 deg,\\nslider climbing \\"up\\" <fast>"',
    )
    html = render_html(build_datasheet(parse_motor(text, "inclined.yaml"), date=DATE))
    assert '<meta name="description" content="Rod at 30 deg, slider climbing' in html
    metadata = PdfReader(io.BytesIO(render_pdf(html))).metadata
    assert metadata["/Subject"] == 'Rod at 30 deg, slider climbing "up" <fast>'
    # without a description, no Subject
    bare = INCLINED.replace(
        "description: Rod at 30 deg, slider climbing in the positive direction.\n", ""
    )
    html = render_html(build_datasheet(parse_motor(bare, "bare.yaml"), date=DATE))
    assert 'name="description"' not in html
    assert "/Subject" not in PdfReader(io.BytesIO(render_pdf(html))).metadata


def test_a_long_name_is_cut_in_the_running_header_only() -> None:
    name = " ".join(["Piezoelectric inertia drive prototype"] * 5)  # 194 letters
    motor = parse_motor(INCLINED.replace("Inclined prototype P-2", name), "long.yaml")
    html = render_html(build_datasheet(motor, date=DATE))
    running = "Piezoelectric inertia drive prototype " * 2 + "Piezoelectric…"  # cut at a word
    assert f'data-running="{running}"' in html
    assert f'<h1 data-running="{running}"><bdi dir="ltr">{name}</bdi></h1>' in html  # whole
    pages = pdf_text(render_pdf(html))
    for text in pages:
        assert running in text
        # the header's other half is not squeezed onto two lines any more
        assert "Inertia motor datasheet" in text


def test_a_long_word_after_a_short_one_is_cut_at_the_limit_in_the_running_header() -> None:
    """Cut at the last space whatever that kept, a name 'X ' and 120 letters ran 'X…'."""
    name = "X " + "a" * 120
    motor = parse_motor(INCLINED.replace("Inclined prototype P-2", name), "long.yaml")
    html = render_html(build_datasheet(motor, date=DATE))
    running = "X " + "a" * 93 + "…"  # 96 characters, the limit
    assert f'<h1 data-running="{running}"><bdi dir="ltr">{name}</bdi></h1>' in html


def test_a_name_written_right_to_left_keeps_its_order() -> None:
    """Set in the left-to-right page as it was, 'מנוע בדיקה!' had its '!' at its start,
    in the page, the running header of the PDF and the index, and so did the description
    its brackets turned about: each is in its own direction now, isolated."""
    from calc.report.context import Stamp, index_entry
    from calc.report.render import render_index

    name, description = "מנוע בדיקה!", "תיאור המנוע (גרסה 2)!"
    text = INCLINED.replace("Inclined prototype P-2", name).replace(
        "Rod at 30 deg, slider climbing in the positive direction.", description
    )
    sheet = build_datasheet(parse_motor(text, "rtl.yaml"), date=DATE)
    html = render_html(sheet)
    assert f'<h1 data-running="\u2067{name}\u2069"><bdi dir="rtl">{name}</bdi></h1>' in html
    assert f'<p class="description" dir="rtl">{description}</p>' in html
    page = render_index([index_entry(sheet, "a.html", None)], [], Stamp("0.1.0", "2023-11-14"))
    assert f'<a href="a.html"><bdi dir="rtl">{name}</bdi></a>' in page


def test_an_inclined_motor_shows_both_directions() -> None:
    html = render_html(build_datasheet(parse_motor(INCLINED, "inclined.yaml"), date=DATE))
    assert "The four ideal modes, positive direction" in html
    assert "The four ideal modes, negative direction" in html
    assert html.count("<img ") == 3  # figures 10-12, figures 6-9 in each direction
    # the negative direction's displacements are plotted along its travel, as its values
    assert "negative direction in its own frame of travel (<var>x</var> counted along" in html
    assert "positive direction in its own frame" not in html
    assert "Not met" not in html  # continuous stick-slip meets them both ways
    assert html.count(">fail<") > 0
    assert html.count(">pass<") > 0


def test_the_figures_are_a_section_of_their_own() -> None:
    """The figures followed the provenance with no heading of their own: a reader going
    by the headings found figures 6-9's 'Positive direction' and 'Negative direction'
    (h3) under 'Provenance' (h2). They are a section, headed 'Figures', now."""
    html = render_html(build_datasheet(parse_motor(INCLINED, "inclined.yaml"), date=DATE))
    section = re.search(r'<section class="plots"[^>]*>(.*?)</section>', html, re.S)
    assert section is not None
    assert section.group(1).lstrip().startswith('<h2 id="figures" data-bookmark="Figures">Figures ')
    assert html.count("<figure ") == section.group(1).count("<figure ") == 3
    for h3 in re.finditer(r'<h3 class="figures">', html):
        assert re.findall(r'<h2 id="([^"]*)"', html[: h3.start()])[-1] == "figures"


def test_each_heading_heads_a_section_of_its_own(paper_html: str) -> None:
    """The operating points (h2) stood inside the section labelled 'Derived quantities',
    so a screen reader's list of landmarks had no section of theirs and read them as
    part of the derived quantities. Every h2 now heads a section labelled by it."""
    section = re.compile(r'<section[^>]*aria-labelledby="([^"]*)"[^>]*>(.*?)</section>', re.S)
    heading = re.compile(r'<h2 id="([^"]*)"')
    inclined = render_html(build_datasheet(parse_motor(INCLINED, "inclined.yaml"), date=DATE))
    for html in paper_html, inclined:
        sections = dict(section.findall(html))
        for label, body in sections.items():
            assert heading.findall(body) == [label]
        assert sorted(sections) == sorted(heading.findall(html))
        assert "operating-points" in sections


def test_the_two_directions_figures_6_to_9_are_headed_by_their_direction(paper_html: str) -> None:
    """Each direction's figures 6-9 have the same titles ('Figure 6 · discrete stick-slip,
    κ = 1'), and stood on pages of their own told apart only by the caption under them:
    each is headed by its direction, as its checks are, on the page of the figure."""
    html = render_html(build_datasheet(parse_motor(INCLINED, "inclined.yaml"), date=DATE))
    headed = re.findall(r'<h3 class="figures">([^<]*)</h3>\s*<figure class="plot"[ >]', html)
    assert headed == ["Positive direction", "Negative direction"]
    pages = pdf_text(render_pdf(html))
    for direction in ("positive", "negative"):
        caption = f"at its operating point, {direction} direction"
        page = pages[page_of(pages, caption)]
        assert page.startswith(f"{direction.capitalize()} direction\nMotion of rod"), page[:80]
    # one direction, no heading: the figures are the motor's
    assert 'class="figures"' not in paper_html


def _laid_out_cells(html: str) -> list[tuple[str, str, list[tuple[float, float, float, str]]]]:
    """Every number cell of the mode and checks tables as WeasyPrint lays out the PDF: the
    table's class, the cell's, and the text boxes of its number (those of its '.value' where
    it has one, else all but the equation and the pass/fail mark) as (left, right, top,
    text), with the cell's content box as the first."""
    from weasyprint import HTML
    from weasyprint.formatting_structure import boxes

    inlined, stylesheet, fonts = render._print_setup()
    document = HTML(string=html.replace(inlined, "", 1), url_fetcher=data_only_fetcher()).render(
        stylesheets=[stylesheet], font_config=fonts
    )

    def walk(box, inside=()):  # type: ignore[no-untyped-def]
        yield box, inside
        for child in getattr(box, "children", ()):
            yield from walk(child, (*inside, box))

    def classes(box) -> str:  # type: ignore[no-untyped-def]
        element = getattr(box, "element", None)
        return (element.get("class") or "") if element is not None else ""

    cells = []
    for page in document.pages:
        for cell, inside in walk(page._page_box):
            if not isinstance(cell, boxes.TableCellBox) or "num" not in classes(cell).split():
                continue
            table = classes(next(b for b in reversed(inside) if isinstance(b, boxes.TableBox)))
            if table not in ("modes", "checks"):
                continue
            texts = [
                (b, {classes(a) for a in above})
                for b, above in walk(cell)
                if isinstance(b, boxes.TextBox)
            ]
            valued = any("value" in above for _, above in texts)

            def of_number(above: set[str], valued: bool = valued) -> bool:
                return "value" in above if valued else not {"eq", "mark"} & above

            number = [
                (b.position_x, b.position_x + b.width, b.position_y, b.text)
                for b, above in texts
                if of_number(above)
            ]
            left = cell.content_box_x()
            cells.append((table, classes(cell), [(left, left + cell.width, 0.0, ""), *number]))
    return cells


@pytest.mark.parametrize("text", [WIDEST, LONG_LIMITS], ids=["widest", "long-limits"])
def test_every_number_is_whole_within_its_cell_of_the_pdf(text: str) -> None:
    """The tables have fixed columns. A rod acceleration of 24 whole digits broke into
    '99998999999018' over '9900000000', and limits written to 8 digits ('≤ 0.13297781
    kHz', '≤ 9.4231027 g0') ran 15-26 pt into the next cell; a number too wide is now set
    smaller, and a limit's unit may go below it."""
    html = render_html(build_datasheet(parse_motor(text, "wide.yaml"), date=DATE))
    cells = _laid_out_cells(html)
    assert {t for t, _, _ in cells} == {"modes", "checks"}
    for table, kind, ((left, right, _, _), *number) in cells:
        assert number, (table, kind)
        # 0.01 px: the rounding of WeasyPrint's positions; a spill was 20 px and more
        for start, end, _, piece in number:
            assert start >= left - 0.01, (table, kind, piece)
            assert end <= right + 0.01, (table, kind, piece)
        assert len({round(top, 2) for _, _, top, _ in number}) == 1, (table, kind, number)


def test_the_shared_stylesheet_and_fonts_change_nothing(
    paper_html: str, hostile: tuple[str, bytes]
) -> None:
    """The PDF is byte for byte what WeasyPrint makes of the HTML on its own, with the
    stylesheet inlined and fonts set up afresh, also after other datasheets."""
    from weasyprint import HTML

    render_pdf(hostile[0])  # the shared parts have served another datasheet
    inlined = render._print_setup()[0]
    assert paper_html.count(inlined) == 1  # what render_pdf takes out
    alone = HTML(string=paper_html, url_fetcher=data_only_fetcher()).write_pdf()
    assert render_pdf(paper_html) == alone


def outline(pdf: bytes) -> list[tuple[int, str, int]]:
    """The PDF's bookmarks: (depth, title, page number from 1), in order."""
    reader = PdfReader(io.BytesIO(pdf))
    found: list[tuple[int, str, int]] = []

    def walk(items: list[Any], depth: int) -> None:
        for item in items:
            if isinstance(item, list):
                walk(item, depth + 1)
            else:
                found.append((depth, item.title, reader.get_destination_page_number(item) + 1))

    walk(reader.outline, 0)
    return found


def test_the_pdf_outline_names_the_sections_and_the_figures() -> None:
    """The bookmarks were the headings' whole text, subtitles run in ('The four ideal
    modes table 2 of the paper at the operating points', 'Operating points κ = aR/a0+'),
    and the figures had none: figures 10-12 not in the outline, the directions'
    figures 6-9 as 'Positive direction' under 'Provenance'. Each figure is now under
    the figures' section."""
    html = render_html(build_datasheet(parse_motor(INCLINED, "inclined.yaml"), date=DATE))
    pdf = render_pdf(html)
    marks = outline(pdf)
    assert [(depth, title) for depth, title, _ in marks] == [
        (0, "Inclined prototype P-2"),
        (1, "Recommended mode: continuous stick-slip"),
        (1, "Motor parameters"),
        (1, "Derived quantities"),
        (1, "Operating points"),
        (1, "The four ideal modes, positive direction"),
        (1, "The four ideal modes, negative direction"),
        (1, "Actuator limits and requirements"),
        (2, "Positive direction"),
        (2, "Negative direction"),
        (1, "Provenance"),
        (1, "Figures"),
        (2, "Figures 10–12 · v̄∞, T·p and ς∞ against κ"),
        (2, "Figures 6–9 · motion from rest, positive direction"),
        (2, "Figures 6–9 · motion from rest, negative direction"),
    ]
    pages = pdf_text(pdf)
    for _, title, page in marks:
        if title.startswith("Figures 6–9"):  # each leads to its own direction's figures
            direction = title.rpartition(", ")[2]
            assert f"at its operating point, {direction}" in pages[page - 1]


def test_the_checks_heading_is_not_left_at_the_foot_of_a_page() -> None:
    """Only the negative direction required of an inclined motor: the heading, the verdict
    and "Positive direction: not checked" go to the page of the negative direction's
    table, where they would otherwise be left alone at the foot of the page before it."""
    text = (
        INCLINED.replace("direction: both", "direction: negative")
        .replace("rod_mass: 3 g", "rod_mass: 0.4 g")
        .replace("slider_mass: 2 g", "slider_mass: 0.9 g")
        .replace("stroke: 20 um", "stroke: 10 um")
        .replace("contact_force: 1.5 N", "contact_force: 0.35 N")
        .replace("stick_slip_kappa: 0.8", "stick_slip_kappa: 1")
        .replace("slip_slip_kappa: 3", "slip_slip_kappa: 1.5")
    )
    html = render_html(build_datasheet(parse_motor(text, "climber.yaml"), date=DATE))
    assert "Positive direction: not checked" in html
    pages = pdf_text(render_pdf(html))
    assert page_of(pages, "Actuator limits and requirements") == page_of(
        pages, "requirements.min_velocity"
    )


def test_the_notes_of_the_checks_stay_with_their_table() -> None:
    """A steep rod, the positive direction required: its checks table ends near the foot
    of a page, and the notes under it ("Negative direction: not checked", "Values in the
    unit of the limit.") go with it rather than open the next page alone."""
    text = (
        INCLINED.replace("direction: both", "direction: positive")
        .replace("orientation: 30 deg", "orientation: 89 deg")
        .replace("rod_mass: 3 g", "rod_mass: 2.6 g")
        .replace("slider_mass: 2 g", "slider_mass: 1.4 g")
        .replace("stroke: 20 um", "stroke: 25 um")
        .replace("contact_force: 1.5 N", "contact_force: 0.09 N")
        .replace("dynamic: 0.2", "dynamic: 0.16")
        .replace("static: 0.24", "static: 0.176")
        .replace("stick_slip_kappa: 0.8", "stick_slip_kappa: 0.5")
        .replace("actuator:\n  max_frequency: 3 kHz\n  max_acceleration: 500 m/s^2\n", "")
        .replace("  max_startup_time: 3 ms\n", "")
        .replace("min_velocity: 40 mm/s", "min_velocity: 5 mm/s")
    )
    html = render_html(build_datasheet(parse_motor(text, "steep.yaml"), date=DATE))
    assert "Negative direction: not checked" in html
    pages = pdf_text(render_pdf(html))

    table = page_of(pages, "requirements.min_velocity")
    assert page_of(pages, "Negative direction: not checked") == table
    assert page_of(pages, "Values in the unit of the limit.") == table


@pytest.mark.parametrize("lines", [29, 32])
def test_the_parameter_tables_are_not_split_from_their_headings(paper_motor, lines: int) -> None:  # type: ignore[no-untyped-def]
    """A description of a list of lines pushes the two tables side by side to the foot
    of the first page: they go to the next page together, with their headings, rather
    than leave "Motor parameters" above an empty column or the operating points
    apart from the derived quantities."""
    listed = "".join(f"  - item {i}\n" for i in range(lines))
    text = (
        Path(paper_motor.source.file)
        .read_text(encoding="utf-8")
        .replace(
            "description: Fixed-actuator inertia motor, table 1 of the paper\n",
            f"description: |\n{listed}",
        )
    )
    html = render_html(build_datasheet(parse_motor(text, "listed.yaml"), date=DATE))
    pages = pdf_text(render_pdf(html))

    heading = page_of(pages, "Motor parameters")
    assert page_of(pages, "coefficient of static friction") == heading
    assert page_of(pages, "Derived quantities") == heading
    assert page_of(pages, "Operating points") == heading
    assert page_of(pages, "slip-slip modes (") == heading


@pytest.mark.parametrize(
    ("font", "bold"), [("DejaVuSans.ttf", False), ("DejaVuSans-Bold.ttf", True)]
)
def test_the_widths_fitted_are_the_fonts(font: str, bold: bool) -> None:
    """calc.templating.fitted sizes a number by the advances of DejaVu Sans: each is the
    font file's, to the 0.001 em they are written to; the bold ones of table 2's best
    cells too, whose spaces, units and brackets were the regular's (0.1 em short on µ)."""
    from fontTools.ttLib import TTFont

    from calc.templating import _ADVANCE, text_width

    path = Path("/usr/share/fonts/truetype/dejavu") / font
    if not path.exists():
        pytest.skip(f"{font} is not installed")
    ttf = TTFont(path)
    cmap, metrics, per_em = ttf.getBestCmap(), ttf["hmtx"], ttf["head"].unitsPerEm
    for character in _ADVANCE:
        advance = metrics[cmap[ord(character)]][0] / per_em
        assert text_width(character, bold) == pytest.approx(advance, abs=5e-4), character


# Datasheets built by threads at once (a web server's, a script's thread pool), a thread
# for each motor given; then their PDFs made by three threads at once, each making all;
# beside those made one by one: how many of each differ, of how many
THREADED = """
import sys, threading
from calc.motorfile import load_motor
from calc.report.context import build_datasheet
from calc.report.render import render_html, render_pdf

def at_once(count, make):
    made = {}
    threads = [threading.Thread(target=lambda k=k: made.update({k: make(k)})) for k in range(count)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    return made

files = sys.argv[1:]
pages = [render_html(build_datasheet(load_motor(f))) for f in files]
pdfs = [render_pdf(page) for page in pages]
built = at_once(len(files), lambda i: render_html(build_datasheet(load_motor(files[i]))))
printed = at_once(3, lambda k: [render_pdf(page) for page in pages])
print(sum(built[i] != pages[i] for i in built), len(built),
      sum(made != pdfs for made in printed.values()), len(printed))
"""


def test_datasheets_made_in_threads_at_once_are_those_made_one_by_one() -> None:
    """Datasheets built by two threads at once drew into each other's figures (the
    figures kept for the next, and matplotlib's settings, are the process's): both
    differed from those made one by one, in every trial. PDFs made by three threads at
    once corrupted the process's memory, which GLib said on stderr ('corrupted
    double-linked list detected'). Now each is the same, and nothing is said."""
    motors = sorted(str(p) for p in MOTORS.glob("*.yaml"))[:2]
    done = subprocess.run(
        [sys.executable, "-c", THREADED, *motors],
        capture_output=True, text=True, check=False,
        env={**os.environ, "SOURCE_DATE_EPOCH": "1700000000"},
    )  # fmt: skip
    assert (done.returncode, done.stdout, done.stderr) == (0, "0 2 0 3\n", "")


# WeasyPrint imported as a datasheet imports it, in a fresh process: the processes it
# started on the way (subprocess.Popen, as Python's audit events tell them)
STARTED_BY_IMPORT = """
import sys
started = []
def note(event, args):
    if event == "subprocess.Popen":
        started.append(args[0])
sys.addaudithook(note)
from calc.report import render
render.import_weasyprint()
print(started)
"""


def test_weasyprint_is_imported_without_starting_a_process() -> None:
    """cffi gave each library name that dlopen did not know, of those WeasyPrint tries for
    Pango, HarfBuzz and fontconfig, to ctypes.util.find_library, which on Linux runs
    ldconfig and gcc (which starts ld) for it: 86 processes at each import, taking
    0.2-0.4 s of a datasheet command and of each worker of a batch; an import that
    waited for ever where gcc could not start its own (a limit on processes). Now none."""
    done = subprocess.run(
        [sys.executable, "-c", STARTED_BY_IMPORT], capture_output=True, text=True, check=False
    )
    assert (done.returncode, done.stdout, done.stderr) == (0, "[]\n", "")


def test_the_search_for_libraries_finds_nothing_in_the_importing_thread_only() -> None:
    """While WeasyPrint is imported, find_library answers None in that thread; another
    thread of the program (a web server's) still gets its answer, and so does this one
    after the block."""
    import ctypes.util
    import threading

    elsewhere: list[str | None] = []
    with render._no_library_search():
        here = ctypes.util.find_library("c")
        other = threading.Thread(target=lambda: elsewhere.append(ctypes.util.find_library("c")))
        other.start()
        other.join()
    assert (here, elsewhere, ctypes.util.find_library("c")) == (None, ["libc.so.6"], "libc.so.6")


def test_two_threads_searching_nothing_at_once_leave_the_search_as_it_was() -> None:
    """Two threads in the block at once (two first imports) each put back what they
    found: the second, the first's stand-in, which then answered None for good to any
    thread of the first's ident. The second now waits for the first to leave."""
    import ctypes.util
    import threading
    import time

    search = ctypes.util.find_library
    inside = threading.Event()

    def first() -> None:
        with render._no_library_search():
            inside.set()
            time.sleep(0.2)  # the second thread's turn to enter, were it let in

    def second() -> None:
        inside.wait()
        with render._no_library_search():
            time.sleep(0.4)  # to leave after the first, were it let in at once

    threads = [threading.Thread(target=first), threading.Thread(target=second)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert ctypes.util.find_library is search


def test_a_weasyprint_that_needs_the_search_is_imported_with_it(tmp_path: Path) -> None:
    """Should a WeasyPrint to come name no library by its soname, its import fails where
    the search finds nothing: it is then imported again, with the search, and whole: its
    submodules imported before the failure are its attributes again (they were left
    out, the first try's modules still there). Here a stand-in WeasyPrint imports one
    submodule, then loads the C library only through find_library."""
    stand_in = tmp_path / "weasyprint"
    stand_in.mkdir()
    (stand_in / "urls.py").write_text("fetch = None\n", encoding="utf-8")
    (stand_in / "__init__.py").write_text(
        "from .urls import fetch\n"
        "import ctypes.util\n"
        "found = ctypes.util.find_library('c')\n"
        "if found is None:\n"
        "    raise OSError('cannot load library: c')\n",
        encoding="utf-8",
    )
    done = subprocess.run(
        [sys.executable, "-c",
         "from calc.report import render; weasyprint = render._weasyprint(); "
         "print(weasyprint.found, weasyprint.urls.__name__)"],
        capture_output=True, text=True, check=False,
        env={**os.environ, "PYTHONPATH": os.pathsep.join([str(tmp_path), *sys.path])},
    )  # fmt: skip
    assert (done.returncode, done.stdout, done.stderr) == (0, "libc.so.6 weasyprint.urls\n", "")
