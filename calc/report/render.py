"""Datasheets as HTML (Jinja2, templates/) and as PDF (WeasyPrint).

The HTML is self-contained: the stylesheet is inlined, the figures are SVG data: URLs,
and a Content-Security-Policy forbids every other resource. WeasyPrint renders the PDF
from that same HTML with :class:`DataOnlyFetcher`, which fetches data: URLs and nothing
else, so no text of a motor file can make it read a local file or the network.
"""

from __future__ import annotations

import functools
import logging
import os
import sys
import threading
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from importlib import resources
from typing import Any

from calc.errors import Problem
from calc.report.context import Datasheet, IndexEntry, Stamp
from calc.templating import render


def render_html(sheet: Datasheet) -> str:
    """The datasheet as one HTML document (templates/datasheet.html.j2)."""
    return render("datasheet.html.j2", sheet=sheet)


def render_index(entries: Sequence[IndexEntry], problems: Sequence[Problem], stamp: Stamp) -> str:
    """The batch index: a table comparing the motors, linking their datasheets, and the
    files that were skipped, with why."""
    return render("index.html.j2", entries=entries, problems=problems, stamp=stamp)


@functools.cache
def _weasyprint() -> Any:
    """WeasyPrint, imported once, without a search for its libraries by name.

    WeasyPrint loads Pango, HarfBuzz and fontconfig through cffi by a list of names for
    each, Windows' and macOS' first; cffi gives each name dlopen does not know to
    ``ctypes.util.find_library``, which on Linux runs ``ldconfig -p`` and, where a
    compiler is installed, gcc and ld for it: 86 processes at each import, which took
    0.3 s of the 1.7 s a datasheet command took to import it, in each worker of a batch
    again; and under a limit on processes (``ulimit -u``, a container's pids limit) a
    gcc that could not start its own left the import waiting for ever. On Linux what
    find_library finds is a library's soname, which dlopen finds by itself: each list
    also names the soname, and the libraries loaded are the same. So there, while this
    thread imports WeasyPrint, the search finds nothing; should a WeasyPrint to come
    name no soname, it is imported again with the search, afresh: the modules of the
    first try that did import are forgotten, which the package would otherwise lack as
    attributes (``weasyprint.urls``), and its error is not chained to the second's.
    """
    if sys.platform.startswith("linux"):  # macOS' find_library runs no process
        try:
            with _no_library_search():
                import weasyprint  # type: ignore[import-untyped]

            return weasyprint
        except OSError:
            for name in [m for m in sys.modules if m.partition(".")[0] == "weasyprint"]:
                del sys.modules[name]
    import weasyprint

    return weasyprint


# Held within _no_library_search: two threads in it at once (two first imports, as a
# web server's threads may make) would each put back what they found, one of them the
# other's stand-in, which would then answer None for good to a thread of its ident.
_SEARCH_REPLACED = threading.Lock()


@contextmanager
def _no_library_search() -> Iterator[None]:
    """``ctypes.util.find_library`` finds nothing, for this thread, within the block."""
    import ctypes.util

    with _SEARCH_REPLACED:
        search = ctypes.util.find_library
        importing = threading.get_ident()

        def find_library(name: str) -> str | None:
            return None if threading.get_ident() == importing else search(name)

        ctypes.util.find_library = find_library
        try:
            yield
        finally:
            ctypes.util.find_library = search


@functools.cache
def _fetcher_class() -> type[Any]:
    _weasyprint()
    from weasyprint.urls import URLFetcher  # type: ignore[import-untyped]

    class DataOnlyFetcher(URLFetcher):  # type: ignore[misc]
        """A WeasyPrint URL fetcher that fetches data: URLs and refuses everything else."""

        def __init__(self) -> None:
            super().__init__(allowed_protocols=("data",), allow_redirects=False)

        def fetch(self, url: str, headers: Any = None) -> Any:
            if not url.lower().startswith("data:"):
                raise ValueError(f"refused to fetch {url[:80]!r}: datasheets load data: URLs only")
            return super().fetch(url, headers)

    return DataOnlyFetcher


def data_only_fetcher() -> Any:
    """A new :class:`DataOnlyFetcher` (a ``weasyprint.urls.URLFetcher``)."""
    return _fetcher_class()()


# WeasyPrint's warning for each character it finds in no font (weasyprint/draw/text.py)
NO_FONT_WARNING = ".notdef glyph rendered for Unicode string unsupported by fonts"


@contextmanager
def drawn_as_boxes() -> Iterator[list[str]]:
    """The characters that no installed font has, each once, in the order met, of the PDFs
    made in the block: WeasyPrint draws each as a box (.notdef) and says so in a logged
    warning, which no handler of the tool's would show.

    >>> with drawn_as_boxes() as boxes:
    ...     logging.getLogger("weasyprint").warning(NO_FONT_WARNING + ': "%s"', "焦")
    >>> boxes
    ['焦']
    """
    found: list[str] = []

    class Collect(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            if str(record.msg).startswith(NO_FONT_WARNING) and record.args:
                char = str(record.args[0])  # type: ignore[index]
                if char not in found:
                    found.append(char)

    logger = logging.getLogger("weasyprint")
    handler = Collect(logging.WARNING)
    level = logger.level
    if logger.getEffectiveLevel() > logging.WARNING:  # else no such record is made
        logger.setLevel(logging.WARNING)
    logger.addHandler(handler)
    try:
        yield found
    finally:
        logger.removeHandler(handler)
        logger.setLevel(level)


def import_weasyprint() -> None:
    """Import WeasyPrint and set up what every PDF shares (ahead of the first PDF)."""
    _print_setup()


@functools.cache
def fonts_found() -> int | None:
    """How many fonts fontconfig finds for WeasyPrint (None where it cannot be loaded,
    and WeasyPrint cannot start either); an :class:`~calc.errors.InputError` where it
    finds none: no font installed (a container without fonts-dejavu-core), or a
    ``FONTCONFIG_FILE`` that names none. Pango then crashed the process on the first
    text of a PDF (a segmentation fault, exit code 139; a batch's worker killed) after
    WeasyPrint's warning to 'expect ugly output'. Asked once a process: a batch asks
    before it makes anything, and its workers inherit the answer."""
    from calc.fallback_fonts import installed_font_count

    count = installed_font_count()
    if count == 0:
        from calc.errors import InputError, describe

        given = os.environ.get("FONTCONFIG_FILE")
        where = f" (with FONTCONFIG_FILE={describe(given)})" if given else ""
        raise InputError.single(
            "no font for the PDF: fontconfig, through which WeasyPrint finds its fonts, "
            f"finds none{where}; install one (Debian: fonts-dejavu-core), or make the HTML "
            "alone (--format html)"
        )
    return count


@functools.cache
def _print_setup() -> tuple[str, Any, Any]:
    """What every PDF of this process shares: the inlined stylesheet as it appears in the
    HTML, that stylesheet parsed, and the font configuration (fonts found and loaded),
    once there are fonts to find (:func:`fonts_found`).

    Parsing the stylesheet and setting up the fonts cost WeasyPrint about a fifth of a
    datasheet's PDF when done afresh for each. The figures' texts are drawn whole from
    here on (:mod:`calc.report.svgtext`).
    """
    fonts_found()
    _weasyprint()
    from weasyprint import CSS
    from weasyprint.text.fonts import FontConfiguration  # type: ignore[import-untyped]

    from calc.report import svgtext

    svgtext.install()

    text = resources.files("calc.templates").joinpath("datasheet.css").read_text("utf-8")
    fonts = FontConfiguration()
    return f"<style>\n{text}</style>", CSS(string=text, font_config=fonts), fonts


# Held while a PDF is made: every PDF of a process shares one font configuration
# (_print_setup), whose Pango font map is not safe to use from two threads at once; PDFs
# made at once in threads (a web server's) corrupted the memory of the process, which
# GLib noticed ('corrupted double-linked list detected').
_PRINTING = threading.Lock()


def render_pdf(html: str) -> bytes:
    """The PDF of an HTML datasheet (A4, as laid out by the print rules of its CSS).

    The datasheet stylesheet inlined in ``html`` (templates/base.html.j2) is taken out and
    given to WeasyPrint parsed once per process instead; the result is the same.

    Reproducible: WeasyPrint adds no timestamp of its own; the creation date is the
    document's ``dcterms.created``, the datasheet's date (SOURCE_DATE_EPOCH where set).

    One PDF is made at a time in a process, whatever the thread (:data:`_PRINTING`).
    """
    with _PRINTING:
        inlined, stylesheet, fonts = _print_setup()
        from weasyprint import HTML

        stylesheets = []
        if inlined in html:
            html = html.replace(inlined, "", 1)
            stylesheets.append(stylesheet)
        document = HTML(string=html, url_fetcher=data_only_fetcher())
        pdf: bytes = document.write_pdf(stylesheets=stylesheets, font_config=fonts)
        return pdf
