"""Installed fonts for the characters of a figure that its font lacks (a motor named in
Chinese), found through fontconfig, as WeasyPrint finds them for the datasheet's PDF.

matplotlib (>= 3.6) draws each character of a text in the first of the text's font
families that has it, but it looks only at the families it is given, and only among the
fonts of its own font list, which it builds once and keeps (a font installed since is
not in it): the figures of ``--plot``, in DejaVu Sans, drew the name of a motor in
Chinese as boxes whatever was installed. :func:`add_fallback_fonts` gives each text of
a figure that has characters its font lacks the installed fonts that have them, after
its own, in fontconfig's order of preference for sans-serif.

It costs nothing where the figure's font has every character (a Latin name): a text of
ASCII alone is not looked at, the few others are looked up in the font's character map,
and fontconfig is not asked. Where it is asked, it answers from its cache of every
installed font's characters (about 20 ms, most of it reading that cache); no font file
is opened but those chosen.
"""

from __future__ import annotations

import ctypes
import os
from collections.abc import Iterator
from contextlib import contextmanager
from functools import cache
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from matplotlib.figure import Figure
    from matplotlib.text import Text

# The names of the fontconfig library on Linux and the BSDs, macOS (Homebrew) and Windows
# (MSYS2), as WeasyPrint looks for it.
FONTCONFIG_LIBRARIES = ("libfontconfig.so.1", "libfontconfig.1.dylib", "libfontconfig-1.dll")
# Font files matplotlib reads (matplotlib.font_manager.get_fontext_synonyms("ttf")).
OUTLINE_SUFFIXES = (".ttf", ".otf", ".ttc")
FC_RESULT_MATCH = 0


class _FontSet(ctypes.Structure):
    _fields_ = [
        ("nfont", ctypes.c_int),
        ("sfont", ctypes.c_int),
        ("fonts", ctypes.POINTER(ctypes.c_void_p)),
    ]


@cache
def fontconfig() -> Any | None:
    """The fontconfig library, its functions declared; None where it cannot be loaded."""
    for name in FONTCONFIG_LIBRARIES:
        try:
            library = ctypes.CDLL(name)
        except OSError:
            continue
        pointer, text, number = ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int
        signatures: dict[str, tuple[Any, list[Any]]] = {
            "FcInitLoadConfigAndFonts": (pointer, []),
            "FcConfigDestroy": (None, [pointer]),
            "FcConfigGetFonts": (ctypes.POINTER(_FontSet), [pointer, number]),
            "FcNameParse": (pointer, [text]),
            "FcPatternDestroy": (None, [pointer]),
            "FcConfigSubstitute": (number, [pointer, pointer, number]),
            "FcDefaultSubstitute": (None, [pointer]),
            "FcFontSort": (
                ctypes.POINTER(_FontSet),
                [pointer, pointer, number, pointer, ctypes.POINTER(number)],
            ),
            "FcFontSetDestroy": (None, [ctypes.POINTER(_FontSet)]),
            "FcPatternGetString": (number, [pointer, text, number, ctypes.POINTER(text)]),
            "FcPatternGetInteger": (number, [pointer, text, number, ctypes.POINTER(number)]),
            "FcPatternGetBool": (number, [pointer, text, number, ctypes.POINTER(number)]),
            "FcPatternGetCharSet": (number, [pointer, text, number, ctypes.POINTER(pointer)]),
            "FcCharSetHasChar": (number, [pointer, ctypes.c_uint32]),
        }
        try:
            for function, (returned, arguments) in signatures.items():
                getattr(library, function).restype = returned
                getattr(library, function).argtypes = arguments
        except AttributeError:  # a fontconfig too old to have them all
            continue
        return library
    return None


FC_SET_SYSTEM = 0


@contextmanager
def _configuration() -> Iterator[tuple[Any, Any] | None]:
    """The fontconfig library and its configuration, with the installed fonts (read from
    its cache), for the block, destroyed after it; None where either cannot be loaded."""
    library = fontconfig()
    config = library.FcInitLoadConfigAndFonts() if library is not None else None
    if library is None or not config:
        yield None
        return
    try:
        yield library, config
    finally:
        library.FcConfigDestroy(config)


def installed_font_count() -> int | None:
    """How many fonts fontconfig finds, as WeasyPrint asks it (its system set, about
    8 ms); None where fontconfig cannot be loaded."""
    with _configuration() as loaded:
        if loaded is None:
            return None
        library, config = loaded
        fonts = library.FcConfigGetFonts(config, FC_SET_SYSTEM)
        return fonts.contents.nfont if fonts else 0


def installed_fonts_having(characters: str) -> list[tuple[str, int, str]]:
    """The installed fonts that have some of ``characters``, as (file, face index, the
    characters of those asked that it has), in fontconfig's order of preference for
    sans-serif, each only for characters the fonts before it lack; empty where none has
    any, or fontconfig cannot be loaded.

    Only fonts that matplotlib draws are given: outlines in a TrueType or OpenType file,
    no colour fonts (a bitmap emoji font fails matplotlib's drawing).
    """
    if not characters:
        return []
    with _configuration() as loaded:
        return [] if loaded is None else _having(*loaded, characters)


def _having(library: Any, config: Any, characters: str) -> list[tuple[str, int, str]]:
    """:func:`installed_fonts_having`, in fontconfig's loaded configuration ``config``."""
    pattern = library.FcNameParse(b"sans-serif")
    library.FcConfigSubstitute(config, pattern, 0)  # FcMatchPattern
    library.FcDefaultSubstitute(pattern)
    result = ctypes.c_int()
    fonts = library.FcFontSort(config, pattern, 0, None, ctypes.byref(result))
    found: list[tuple[str, int, str]] = []
    try:
        wanted = dict.fromkeys(characters)
        for k in range(fonts.contents.nfont if fonts else 0):
            if not wanted:
                break
            font = fonts.contents.fonts[k]
            file, has = _file(library, font), _has(library, font, wanted)
            if file is not None and has:
                found.append((file, _integer(library, font, b"index"), has))
                for char in has:
                    del wanted[char]
    finally:
        if fonts:
            library.FcFontSetDestroy(fonts)
        library.FcPatternDestroy(pattern)
    return found


def _file(library: Any, font: Any) -> str | None:
    """The file of a font of fontconfig's, None unless matplotlib draws it."""
    path = ctypes.c_char_p()
    if library.FcPatternGetString(font, b"file", 0, ctypes.byref(path)) != FC_RESULT_MATCH:
        return None
    file = os.fsdecode(path.value or b"")
    drawn = _integer(library, font, b"outline", boolean=True) and not _integer(
        library, font, b"color", boolean=True
    )
    return file if drawn and file.lower().endswith(OUTLINE_SUFFIXES) else None


def _integer(library: Any, font: Any, field: bytes, boolean: bool = False) -> int:
    """An integer or boolean field of a font of fontconfig's; 0 where it has none."""
    value = ctypes.c_int()
    get = library.FcPatternGetBool if boolean else library.FcPatternGetInteger
    return value.value if get(font, field, 0, ctypes.byref(value)) == FC_RESULT_MATCH else 0


def _has(library: Any, font: Any, wanted: dict[str, None]) -> str:
    """Those of ``wanted`` that a font of fontconfig's has."""
    charset = ctypes.c_void_p()
    if library.FcPatternGetCharSet(font, b"charset", 0, ctypes.byref(charset)) != FC_RESULT_MATCH:
        return ""
    return "".join(c for c in wanted if library.FcCharSetHasChar(charset, ord(c)))


def add_fallback_fonts(figure: Figure) -> None:
    """Give each text of ``figure`` with characters its font lacks the installed fonts
    that have them, after its own families (see the module's description); the others
    are left as they are.

    The texts are those a figure is given (the figure's, the axes', their titles, axis
    labels and legends), not tick labels, which are numbers.
    """
    lacking = [(text, chars) for text in _texts(figure) if (chars := _lacking(text))]
    if not lacking:
        return
    wanted = "".join(dict.fromkeys("".join(chars for _, chars in lacking)))
    fonts = [
        (family, has)
        for file, index, has in installed_fonts_having(wanted)
        if (family := _matplotlib_family(file, index)) is not None
    ]
    for text, chars in lacking:
        extra = [family for family, has in fonts if any(c in has for c in chars)]
        if extra:
            text.set_fontfamily(list(dict.fromkeys([*text.get_fontfamily(), *extra])))


def _texts(figure: Figure) -> Iterator[Text]:
    """The texts given to ``figure``, without its tick labels."""
    yield from figure.texts
    legends = list(figure.legends)
    for axes in figure.axes:
        yield from axes.texts
        yield axes.title
        yield axes.xaxis.label
        yield axes.yaxis.label
        if axes.legend_ is not None:
            legends.append(axes.legend_)
    for legend in legends:
        yield legend.get_title()
        yield from legend.get_texts()


def _lacking(text: Text) -> str:
    """The characters of ``text`` that its font lacks, each once; none of ASCII, which
    every font of matplotlib's has, nor spaces and control characters, which are not
    drawn."""
    from matplotlib import font_manager

    written = text.get_text()
    if written.isascii():
        return ""
    font = font_manager.get_font(font_manager.findfont(text.get_fontproperties()))
    return "".join(
        c
        for c in dict.fromkeys(written)
        if c.isprintable() and not c.isspace() and font.get_char_index(ord(c)) == 0
    )


def _matplotlib_family(file: str, index: int) -> str | None:
    """The family name by which matplotlib finds the font in face ``index`` of ``file``,
    added to its font list where it is not there (installed since the list was built);
    None where matplotlib cannot read it."""
    from matplotlib import font_manager

    manager = font_manager.fontManager
    real = os.path.realpath(file)

    def listed() -> str | None:
        return next(
            (str(entry.name) for entry in manager.ttflist
             if getattr(entry, "index", 0) == index and os.path.realpath(entry.fname) == real),
            None,
        )  # fmt: skip

    if (name := listed()) is not None:
        return name
    try:
        manager.addfont(file)
    except (OSError, RuntimeError, ValueError):
        return None
    return listed()


def figure_font() -> str:
    """The family name of the font matplotlib draws a figure's text in (DejaVu Sans)."""
    from matplotlib import font_manager

    path = font_manager.findfont(font_manager.FontProperties())
    return str(font_manager.get_font(path).family_name)
