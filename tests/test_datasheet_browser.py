"""The HTML datasheets in a real browser: Debian's headless Chromium, driven by Playwright
(never a browser of its own)."""

from __future__ import annotations

import datetime as dt
import io
import re
import unicodedata
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from conftest import MOTORS, PAPER_MOTOR, rasterised, require_tool
from test_datasheet_motors import HOSTILE, HOSTILE_NAME, INCLINED, LONG_LIMITS, WIDEST, write

from calc.motorfile import load_motor
from calc.report.batch import make_datasheets
from calc.report.context import build_datasheet
from calc.report.render import render_html

pytestmark = pytest.mark.slow
A4_WIDTH = 794  # CSS px: 210 mm at 96 px per inch
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


@pytest.fixture(scope="module")
def browser() -> Iterator[Any]:
    chromium = require_tool("chromium")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as playwright:
        launched = playwright.chromium.launch(executable_path=chromium, args=FLAGS)
        yield launched
        launched.close()


@pytest.fixture(scope="module")
def pages(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("html")
    date = dt.date(2023, 11, 14)
    out = {}
    for key, text in (
        ("inclined", INCLINED),
        ("hostile", HOSTILE),
        ("long-limits", LONG_LIMITS),
        ("widest", WIDEST),
    ):
        motor = load_motor(write(folder, f"{key}.yaml", text))
        out[key] = write(folder, f"{key}.html", render_html(build_datasheet(motor, date=date)))
    batch = folder / "batch"
    assert make_datasheets([str(PAPER_MOTOR), str(out["inclined"].with_suffix(".yaml"))],
                           batch, formats=("html",), progress=False) == 0  # fmt: skip
    out["paper"] = batch / "hunstig-2013-test-motor.html"
    out["index"] = batch / "index.html"
    return out


class Visit:
    """A page opened at A4 width, with everything the browser said and asked for."""

    def __init__(self, browser: Any, path: Path, width: int = A4_WIDTH) -> None:
        self.messages: list[str] = []
        self.requests: list[str] = []
        self.dialogs: list[str] = []
        self.page = browser.new_page(viewport={"width": width, "height": 1123})
        self.page.on("console", lambda m: self.messages.append(f"{m.type}: {m.text}"))
        self.page.on("pageerror", lambda e: self.messages.append(f"error: {e}"))
        self.page.on("request", lambda r: self.requests.append(r.url))
        self.page.on("dialog", lambda d: (self.dialogs.append(d.message), d.dismiss()))
        self.url = path.as_uri()
        self.page.goto(self.url, wait_until="load")

    def overflow(self) -> list[str]:
        """Elements whose right edge is beyond the window's, but for those within a box that
        scrolls sideways (as the wide tables' sections in a phone's window)."""
        return list(
            self.page.evaluate(
                """() => { const width = document.documentElement.clientWidth;
                   const scrolled = e => { for (let a = e.parentElement; a; a = a.parentElement)
                       if (getComputedStyle(a).overflowX === 'auto') return true;
                     return false; };
                   return [...document.querySelectorAll('body *')]
                     .filter(e => e.getBoundingClientRect().right > width + 0.5)
                     .filter(e => !scrolled(e))
                     .map(e => e.tagName + '.' + e.className); }"""
            )
        )


def not_blank(png: bytes) -> tuple[float, int]:
    """The share of pixels that are not white, and how many colours there are."""
    from PIL import Image

    image = Image.open(io.BytesIO(png)).convert("RGB")
    colours = image.getcolors(maxcolors=image.width * image.height) or []
    inked = sum(count for count, pixel in colours if min(pixel) < 230)
    return inked / (image.width * image.height), len(colours)


@pytest.mark.parametrize("key", ["paper", "inclined", "hostile", "index", "long-limits", "widest"])
def test_opens_cleanly_at_a4_width(browser: Any, pages: dict[str, Path], key: str) -> None:
    visit = Visit(browser, pages[key])
    assert visit.messages == []  # no console errors, no policy violations, no page errors
    assert visit.dialogs == []
    assert set(visit.requests) <= {visit.url}, visit.requests  # data: URLs are not fetched
    width = visit.page.evaluate("document.documentElement.scrollWidth")
    assert width <= A4_WIDTH
    assert visit.overflow() == []
    # and nothing is left to scroll sideways within the sheet, as in a phone's window
    assert visit.page.evaluate(
        "[...document.querySelectorAll('body *')].every(e => e.scrollWidth <= e.clientWidth)"
    )
    visit.page.close()


@pytest.mark.parametrize("key", ["paper", "inclined"])
def test_a_narrow_window_stacks_the_two_tables(
    browser: Any, pages: dict[str, Path], key: str
) -> None:
    """In a window narrower than the sheet (a phone's, 500 px) the parameters and the
    derived quantities stand one above the other, each as wide as the window, rather
    than side by side with the derived ones cut off at its edge."""
    visit = Visit(browser, pages[key], width=500)
    assert visit.overflow() == []
    assert visit.page.evaluate("document.documentElement.scrollWidth") <= 500
    floats = visit.page.evaluate(
        "[...document.querySelectorAll('.columns > *')].map(s => getComputedStyle(s).float)"
    )
    assert floats == ["none", "none"]
    visit.page.close()


# The lines a cell's text takes, counted from the tops of its letters' boxes.
LINES = """cell => { const tops = new Set();
  const walker = document.createTreeWalker(cell, NodeFilter.SHOW_TEXT);
  for (let n = walker.nextNode(); n; n = walker.nextNode())
    for (let i = 0; i < n.length; i++) {
      const range = document.createRange(); range.setStart(n, i); range.setEnd(n, i + 1);
      for (const box of range.getClientRects()) tops.add(Math.round(box.top)); }
  return tops.size; }"""


@pytest.mark.parametrize("key", ["paper", "inclined", "index"])
def test_a_phone_scrolls_the_wide_tables_and_breaks_no_word(
    browser: Any, pages: dict[str, Path], key: str
) -> None:
    """In a phone's window (390 px) the tables of the modes, the checks and the motors keep
    their words whole ('continuous' used to go over three lines, a motor's name over six,
    letter by letter) and scroll sideways within their section; the page itself does not
    (the index's was 557 px wide)."""
    visit = Visit(browser, pages[key], width=390)
    assert visit.page.evaluate("document.documentElement.scrollWidth") <= 390
    assert visit.overflow() == []
    tables = visit.page.evaluate(
        """() => [...document.querySelectorAll('table.modes, table.checks, table.index')].map(t =>
             [t.className, getComputedStyle(t.parentElement).overflowX,
              t.parentElement.scrollWidth > t.parentElement.clientWidth])"""
    )
    expected = {"paper": {"modes"}, "inclined": {"modes", "checks"}, "index": {"index"}}[key]
    assert {name for name, _, _ in tables} == expected
    assert all(scroll == "auto" and wider for _, scroll, wider in tables), tables
    # a mode's heading is its two words on two lines; a motor's name breaks between words
    headings = visit.page.evaluate(f"[...document.querySelectorAll('th.mode')].map({LINES})")
    assert headings == [2] * len(headings)
    for name in visit.page.evaluate(
        f"[...document.querySelectorAll('th.name a')].map(a => [a.textContent, ({LINES})(a)])"
    ):
        assert name[1] <= len(name[0].split()), name
    visit.page.close()


@pytest.mark.parametrize("file", sorted(p.name for p in MOTORS.glob("*.yaml")))
def test_the_smallest_phone_scrolls_no_page_sideways(
    browser: Any, tmp_path: Path, file: str
) -> None:
    """In a 320 px window (a small phone's; 1280 px at 400 % zoom) the page of every stored
    motor is as wide as the window: a table wider than it scrolls within its section. The
    focus drive's derived quantities (two directions' values) pushed the page 6 px out
    and cut the column of their units at its edge."""
    motor = load_motor(MOTORS / file)
    page = write(
        tmp_path, "sheet.html", render_html(build_datasheet(motor, date=dt.date(2023, 11, 14)))
    )
    visit = Visit(browser, page, width=320)
    assert visit.page.evaluate("document.documentElement.scrollWidth") <= 320
    assert visit.overflow() == []
    visit.page.close()


@pytest.mark.parametrize("key", ["paper", "inclined", "long-limits", "widest"])
def test_every_cell_holds_its_text_at_any_width(
    browser: Any, pages: dict[str, Path], key: str
) -> None:
    """From a phone's window to an A4-wide one, no symbol, unit, limit or number runs out
    of its cell into the next: T·p₀.₉₉ ran 2 px into its unit in a 600 px window, a
    limit of '≤ 1000 m/s²' 5 px out of its column at 700 px, and one of '≤ 0.13297781
    kHz' 21-30 px at every width. Nor is a number broken across lines, as a rod
    acceleration of 24 digits was, and '1.85982e-10' after its '-' in a phone's window.
    One page, its window resized as a user drags it: laid out anew at each width."""
    visit = Visit(browser, pages[key], width=360)
    for width in (360, 390, 500, 600, 700, 756, A4_WIDTH):
        visit.page.set_viewport_size({"width": width, "height": 1123})
        assert visit.page.evaluate("window.innerWidth") == width
        spilling = visit.page.evaluate(
            """() => [...document.querySelectorAll('table td, table th')]
                 .filter(c => c.scrollWidth > c.clientWidth + 1)
                 .map(c => c.textContent.trim())"""
        )
        assert spilling == [], (width, spilling)
        # a number of table 2 (before its equation) or a limit (before its unit)
        broken = visit.page.evaluate(
            f"""() => [...document.querySelectorAll('table.modes .value, table.checks .value')]
                 .filter(v => ({LINES})(v) > 1).map(v => v.textContent)"""
        )
        assert broken == [], (width, broken)
        assert visit.page.evaluate("document.documentElement.scrollWidth") <= width
    visit.page.close()


@pytest.mark.parametrize("key", ["paper", "inclined"])
def test_every_plot_is_drawn(browser: Any, pages: dict[str, Path], key: str) -> None:
    visit = Visit(browser, pages[key])
    plots = visit.page.locator("img.plot")
    count = plots.count()
    assert count == (2 if key == "paper" else 3)
    for index in range(count):
        plot = plots.nth(index)
        plot.scroll_into_view_if_needed()
        size = plot.evaluate("i => [i.complete, i.naturalWidth, i.getBoundingClientRect().width]")
        assert size[0]
        assert size[1] > 0
        assert size[2] > 600  # the width of the sheet
        inked, colours = not_blank(plot.screenshot())
        # lines, labels and shading: a fair share of ink and many colours (a broken or
        # empty image is white, or one flat colour)
        assert inked > 0.03, inked
        assert colours > 50, colours
    visit.page.close()


def test_hostile_name_is_inert_text(browser: Any, pages: dict[str, Path]) -> None:
    visit = Visit(browser, pages["hostile"])
    assert visit.dialogs == []
    assert visit.page.evaluate("document.scripts.length") == 0
    assert visit.page.locator("h1").text_content() == HOSTILE_NAME
    sources = visit.page.evaluate("[...document.images].map(i => i.src.slice(0, 5))")
    assert sources == ["data:", "data:"]
    assert visit.page.evaluate("document.querySelectorAll('a').length") == 0
    visit.page.close()


def test_index_links_the_datasheets(browser: Any, pages: dict[str, Path]) -> None:
    visit = Visit(browser, pages["index"])
    links = visit.page.evaluate("[...document.links].map(a => a.href)")
    assert links
    for link in links:
        assert link.startswith(pages["index"].parent.as_uri())
        assert Path(link.removeprefix("file://")).is_file()
    visit.page.close()


def test_each_link_of_the_index_is_named_for_its_motor(browser: Any, tmp_path: Path) -> None:
    """A screen reader's list of the links reads 'HTML datasheet of Focus drive', not
    'HTML', 'PDF', 'HTML', 'PDF', ..., one alike the other (their visible text is still
    'HTML' and 'PDF', which the names begin with)."""
    from calc.report.context import IndexEntry, Stamp
    from calc.report.render import render_index

    def entry(name: str, slug: str) -> IndexEntry:
        return IndexEntry(name, f"{slug}.yaml", f"{slug}.html", f"{slug}.pdf",
                          "continuous slip-slip", "", 1000.0, 0.07, 0.002, 2.5, "met")  # fmt: skip

    entries = [entry("Focus drive", "focus"), entry("Lift", "lift")]
    page = write(tmp_path, "index.html", render_index(entries, [], Stamp("0.1.0", "2023-11-14")))
    visit = Visit(browser, page)
    names = re.findall(r'- link "([^"]*)"', visit.page.locator("table.index").aria_snapshot())
    assert names == [
        "Focus drive", "HTML datasheet of Focus drive", "PDF datasheet of Focus drive",
        "Lift", "HTML datasheet of Lift", "PDF datasheet of Lift",
    ]  # fmt: skip
    visit.page.close()


def test_each_row_of_the_index_is_headed_by_its_motor(browser: Any, pages: dict[str, Path]) -> None:
    """A reader of the index's numbers, as a screen reader goes down a column, is told
    the motor of each, as the datasheets' tables head their rows; the index's name was a
    cell like the numbers, no header."""
    visit = Visit(browser, pages["index"])
    headers = visit.page.get_by_role("rowheader").evaluate_all(
        "hs => hs.map(h => h.querySelector('a').textContent)"
    )
    assert headers == [
        "Hunstig 2013 test motor", "Inclined prototype P-2"
    ]  # fmt: skip
    assert visit.page.evaluate(
        "[...document.querySelectorAll('table.index tbody tr')].every(r =>"
        " r.cells[0].tagName === 'TH' && r.cells[0].scope === 'row')"
    )
    visit.page.close()


def test_a_printed_index_is_headed_as_the_index(browser: Any, pages: dict[str, Path]) -> None:
    """Printed from the browser, each page of the index was headed 'Inertia motor
    datasheet', as a motor's datasheet is; it is headed as its title now."""
    from pypdf import PdfReader

    for key, header in (
        ("index", "Inertia motor datasheets"),
        ("paper", "Hunstig 2013 test motor Inertia motor datasheet"),
    ):
        visit = Visit(browser, pages[key])
        pdf = PdfReader(io.BytesIO(visit.page.pdf(prefer_css_page_size=True)))
        assert pdf.pages[0].extract_text().splitlines()[0] == header, key
        visit.page.close()


def test_a_printed_index_of_many_motors_breaks_between_its_rows(
    browser: Any, tmp_path: Path
) -> None:
    """Printed from the browser, an index of more motors than a page holds, kept whole as
    a datasheet's tables are, went to the second page: the first held only the heading,
    broken in two before 'requires both)'. The table begins below the heading now, and
    each motor's row (its name, its file and its values) is on one page."""
    from pypdf import PdfReader

    from calc.report.context import IndexEntry, Stamp
    from calc.report.render import render_index

    def entry(i: int) -> IndexEntry:
        return IndexEntry(f"Motor {i:02d}", f"motor-{i:02d}.yaml", f"motor-{i:02d}.html", None,
                          "continuous slip-slip", "", 1000.0, 0.07, 0.002, 2.5, "met")  # fmt: skip

    entries = [entry(i) for i in range(60)]
    page = write(tmp_path, "index.html", render_index(entries, [], Stamp("0.1.0", "2023-11-14")))
    visit = Visit(browser, page)
    pdf = PdfReader(io.BytesIO(visit.page.pdf(format="A4")))
    texts = [p.extract_text() for p in pdf.pages]
    assert len(texts) > 1
    assert "requires both)" in texts[0]
    assert "Motor 00" in texts[0]
    for i in range(60):
        (where,) = [n for n, text in enumerate(texts) if f"Motor {i:02d}" in text]
        assert f"motor-{i:02d}.yaml" in texts[where], i
    visit.page.close()


def test_a_printed_datasheet_keeps_its_shading(
    browser: Any, pages: dict[str, Path], tmp_path: Path
) -> None:
    """Printed from the browser as its print dialog has it by default (no backgrounds), the
    recommendation's box and the recommended mode's column of table 2, 'shaded' in the
    note below it, were white; they are shaded (--accent-soft) as on screen and in the
    PDF."""
    visit = Visit(browser, pages["paper"])
    first = rasterised(visit.page.pdf(format="A4"), tmp_path, "printed", 50)[0]
    colours = np.asarray(first).reshape(-1, 3).astype(int)
    shaded = np.all(np.abs(colours - (0xE8, 0xF0, 0xF8)) <= 2, axis=1)
    assert shaded.mean() > 0.03, shaded.mean()
    visit.page.close()


def test_a_printed_datasheet_is_headed_by_its_motor(browser: Any, pages: dict[str, Path]) -> None:
    """Printed from the browser, a datasheet's pages had no motor name atop them and no
    version and date at their foot: the PDF's running texts are CSS string()s, which
    Chromium does not know. They are also given as texts now, the name as its user wrote
    it (a hostile one too: as text, not as markup or CSS)."""
    from pypdf import PdfReader

    from calc import __version__

    for key, name in (("paper", "Hunstig 2013 test motor"), ("hostile", HOSTILE_NAME)):
        visit = Visit(browser, pages[key])
        pdf = PdfReader(io.BytesIO(visit.page.pdf(prefer_css_page_size=True)))
        assert len(pdf.pages) >= 3, key
        for page in pdf.pages:
            # NFKC: Chromium sets the 'fi' of 'file:' as a ligature
            lines = unicodedata.normalize("NFKC", page.extract_text()).splitlines()
            assert lines[0] == f"{name} Inertia motor datasheet", key
            assert re.search(rf"inertia-calc {__version__} · \d{{4}}-\d\d-\d\d", lines[1]), key
        visit.page.close()


def test_chromium_draws_the_lean_svg_alike(browser: Any) -> None:
    """Figures 6-9 as matplotlib wrote them and as the datasheet has them
    (calc.report.plots.lean_svg), in Chromium at twice the resolution: the same but
    for the shading of some edge pixels of the marks."""
    from PIL import Image, ImageChops
    from test_report_plots import matplotlib_svg

    from calc.evaluation import evaluate
    from calc.report.context import _motion
    from calc.report.plots import lean_svg, svg_data_url

    motor = load_motor(PAPER_MOTOR)
    written = matplotlib_svg(*_motion(evaluate(motor), motor)[:2])
    page = browser.new_page(viewport={"width": 700, "height": 760}, device_scale_factor=2)
    shots = []
    for svg in (written, lean_svg(written)):
        src = svg_data_url(svg)
        page.set_content(f'<body style="margin: 0"><img src="{src}" style="width: 672px">')
        page.wait_for_function("document.images[0].complete")
        shots.append(Image.open(io.BytesIO(page.screenshot())).convert("RGB"))
    page.close()
    inked = ImageChops.difference(shots[0], Image.new("RGB", shots[0].size, "white"))
    assert inked.getbbox()
    # Skia rounds an outline drawn by a translated <use> and the same outline at its
    # place in a merged path differently by a fraction of a pixel, so the edges of the
    # ticks and arrows may shade differently, by a few levels (23 of 255 seen); anything
    # missing, added or moved would differ by far more, over more pixels.
    changed = np.asarray(ImageChops.difference(*shots).convert("L"))
    assert changed.max() <= 40
    assert np.count_nonzero(changed) < np.count_nonzero(np.asarray(inked.convert("L"))) / 100


def test_an_index_of_extreme_motors_fits_the_sheet(browser: Any, tmp_path: Path) -> None:
    """Numbers in powers of ten take every column its widest; a name's long word (here
    18 letters) is broken rather than push the table out of the A4 sheet."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    extreme = text.replace("slip_slip_kappa: 2.0", "slip_slip_kappa: 1e12")
    files = [
        write(tmp_path, "a.yaml", extreme.replace("Hunstig 2013", "Пьезоэлектрический")),
        write(tmp_path, "b.yaml", text.replace("slider_mass: 1.4 g", "slider_mass: 1 ug")),
    ]
    batch = tmp_path / "batch"
    assert make_datasheets([str(f) for f in files], batch, formats=("html",), progress=False) == 0
    visit = Visit(browser, batch / "index.html")
    assert visit.overflow() == []
    sheet, table = (
        visit.page.evaluate(f"document.querySelector('{s}').getBoundingClientRect().right")
        for s in ("header.masthead", "table.index")
    )
    assert table <= sheet + 0.5  # within the sheet's margins, as the masthead's rule
    visit.page.close()


def test_the_index_marks_a_motor_whose_requirements_are_not_met(
    browser: Any, tmp_path: Path
) -> None:
    """'not met' in the requirements column stands out in the colour of a failing check,
    as on the datasheets; 'met' and 'none stated' are in ink."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    files = [
        PAPER_MOTOR,
        write(tmp_path, "fast.yaml", text.replace("Hunstig 2013", "Fast")
              + "requirements:\n  min_velocity: 1 m/s\n"),
        write(tmp_path, "slow.yaml", text.replace("Hunstig 2013", "Slow")
              + "requirements:\n  min_velocity: 1 mm/s\n"),
    ]  # fmt: skip
    batch = tmp_path / "batch"
    assert make_datasheets([str(f) for f in files], batch, formats=("html",), progress=False) == 0
    visit = Visit(browser, batch / "index.html")
    colours = visit.page.evaluate(
        """() => Object.fromEntries([...document.querySelectorAll('table.index tbody tr')]
             .map(r => r.cells[6]).map(c => [c.textContent, getComputedStyle(c).color]))"""
    )
    ink = visit.page.evaluate("getComputedStyle(document.querySelector('th.name')).color")
    assert set(colours) == {"none stated", "not met", "met"}
    assert colours["none stated"] == colours["met"] == ink
    assert colours["not met"] == "rgb(179, 38, 30)"  # --fail
    visit.page.close()


@pytest.mark.parametrize("width", [390, 420, 600])
def test_a_phone_breaks_no_word_of_an_index_that_links_html_and_pdf(
    browser: Any, tmp_path: Path, width: int
) -> None:
    """The index of a default run (HTML and PDF, both linked) of a heavy lift, in a
    phone's window: the links' column took the few letters of the table's 150 mm that
    the motors' names had, and 'Heavy vertical lift' went over five lines ('Heav', 'y',
    'vertic', 'al lift'), 'lift.yaml' over two ('lift.y', 'aml'). Each word whole now,
    as the table scrolls sideways within its section; the page itself does not."""
    from calc.report.context import IndexEntry, Stamp
    from calc.report.render import render_index

    def entry(name: str, file: str, mode: str, requirements: str) -> IndexEntry:
        slug = file.removesuffix(".yaml")
        return IndexEntry(name, file, f"{slug}.html", f"{slug}.pdf", mode, "positive",
                          455.7137259288993, 0.07603696252371885, 0.017554880498043556,
                          2.5866616428033153, requirements)  # fmt: skip

    entries = [
        entry("Heavy vertical lift", "lift.yaml", "continuous slip-slip", "met"),
        entry("Heavy vertical lift", "lift-fail.yaml", "continuous stick-slip", "not met"),
    ]
    page = write(tmp_path, "index.html", render_index(entries, [], Stamp("0.1.0", "2023-11-14")))
    visit = Visit(browser, page, width=width)
    assert visit.page.evaluate("document.documentElement.scrollWidth") <= width
    assert visit.overflow() == []
    cells = "[...document.querySelectorAll('th.name a, th.name .file')]"
    for text, lines in visit.page.evaluate(f"{cells}.map(e => [e.textContent, ({LINES})(e)])"):
        # a name breaks between words only; a file's name at its hyphen at most
        assert lines <= len(text.replace("-", "- ").split()), (width, text, lines)
    visit.page.close()


def test_a_name_written_right_to_left_reads_so(browser: Any, tmp_path: Path) -> None:
    """'מנוע בדיקה!', set in the left-to-right page as it was, had its '!' at its start,
    right of its first letter, in the heading and the index (and the description its
    brackets turned about); each reads right to left now, its '!' at its left end."""
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace("Hunstig 2013 test motor", "מנוע בדיקה!")
    text = text.replace("Fixed-actuator inertia motor, table 1 of the paper", "תיאור (גרסה 2)!")
    files = [write(tmp_path, "rtl.yaml", text), PAPER_MOTOR]
    batch = tmp_path / "batch"
    assert make_datasheets([str(f) for f in files], batch, formats=("html",), progress=False) == 0
    ends = """e => { const node = document.createTreeWalker(e, NodeFilter.SHOW_TEXT).nextNode();
                 const x = i => { const r = document.createRange();
                   r.setStart(node, i); r.setEnd(node, i + 1);
                   return r.getBoundingClientRect().left; };
                 return [x(0), x(node.length - 1)]; }"""
    for page, selector in ((batch / "index.html", "th.name a"), (batch / "rtl.html", "h1"),
                           (batch / "rtl.html", "p.description")):  # fmt: skip
        visit = Visit(browser, page)
        first, last = visit.page.locator(selector).first.evaluate(ends)
        assert last < first, selector  # the last letter, '!', left of the first
        visit.page.close()
