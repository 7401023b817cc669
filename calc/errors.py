"""The one exception type for user errors, and the line each problem prints as."""

from __future__ import annotations

import difflib
import re
import unicodedata
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import TypeVar

BIDI_CONTROLS = r"\u202a-\u202e\u2066-\u2069"
"""The bidirectional embeddings, overrides and isolates, as ranges of a regular
expression's character class: each reorders the text shown after it."""
# the lone surrogates that no surrogateescape decoding makes (it keeps bytes 0x80-0xff)
_UNESCAPED_SURROGATE = re.compile("[\ud800-\udc7f\udd00-\udfff]")
# line breaks, control characters, and the bidirectional controls that would reorder the
# rest of the line on a terminal
_ESCAPED = re.compile(rf"[\x00-\x08\x0a-\x1f\x7f-\x9f\u2028\u2029{BIDI_CONTROLS}]")
Choice = TypeVar("Choice", bound=str)
ABRIDGE_AT = 240
"""Quoted values longer than this are shortened in messages (see :func:`abridged`):
longer than any path a message names whole, far shorter than a value pasted by mistake."""


FIELD_ABRIDGE_AT = 80
"""A field longer than this is shortened where a problem is printed: longer than any
field a motor file has, or a did-you-mean names; the field itself is kept whole."""


def one_line(text: str) -> str:
    """``text`` with line breaks, control characters and bidirectional controls escaped,
    so that a message stays one line, shown in the order it is written.

    Examples
    --------
    >>> print(one_line("25\\n um"))
    25\\n um

    Bytes of a file name that are not UTF-8 (``surrogateescape``, as Python reads them
    from the command line) become U+FFFD, so that the text can be written as UTF-8; so
    does any other lone surrogate (half of a UTF-16 pair, given from Python).
    """
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        text = _UNESCAPED_SURROGATE.sub("\ufffd", text)
        text = text.encode("utf-8", "surrogateescape").decode("utf-8", "replace")
    return _ESCAPED.sub(lambda found: repr(found.group())[1:-1], text)


@dataclass(frozen=True)
class Problem:
    """One thing wrong with the user's input, and where.

    Printed as ``FILE:LINE:COL: field.path: message``; parts that are unknown are left
    out (``FILE: message`` for an unreadable file, ``--q: message`` for an option).
    """

    message: str
    file: str | None = None
    line: int | None = None
    column: int | None = None
    field: str | None = None

    def __post_init__(self) -> None:
        # whatever the user wrote (a key, a value, a file name) may hold a line break;
        # a problem is one line wherever it is printed
        for name in ("message", "file", "field"):
            text = getattr(self, name)
            if text is not None:
                text = one_line(text)
                object.__setattr__(self, name, abridged(text) if name == "message" else text)

    def __str__(self) -> str:
        parts = []
        if self.file is not None:
            where = self.file
            if self.line is not None:
                where += f":{self.line}"
                if self.column is not None:
                    where += f":{self.column}"
            parts.append(where)
        if self.field:
            parts.append(self.field_shown)
        parts.append(self.message)
        return ": ".join(parts)

    @property
    def field_shown(self) -> str:
        """The field as a problem is printed with it: one longer than
        :data:`FIELD_ABRIDGE_AT` (a key pasted by mistake) as its start and end and its
        length, that the line stays readable; '' where there is none."""
        if not self.field:
            return ""
        if len(self.field) > FIELD_ABRIDGE_AT:
            return f"{_ends(self.field)} ({len(self.field)} characters)"
        return self.field


# a quoted value: quotes with no letter or digit outside them (not the apostrophe of
# "the rod's", nor the closing quote of one value and the opening one of the next)
QUOTED = re.compile(rf"(?<!\w)'([^'\n]{{{ABRIDGE_AT + 1},}})'(?!\w)")


def _ends(text: str) -> str:
    """The start and the end of ``text``, its middle left out."""
    return f"{text[:41]}…{text[-10:]}"


def _short(text: str) -> str:
    """``text`` quoted, its middle left out where it is longer than :data:`ABRIDGE_AT`,
    its control characters escaped (:func:`one_line`): a message that does not become a
    :class:`Problem` (click's, of an option's parser) shows them as a Problem does.

    >>> print(_short("\\x1b[31m1"))
    '\\x1b[31m1'
    """
    text = one_line(text)
    if len(text) <= ABRIDGE_AT:
        return f"'{text}'"
    return f"'{_ends(text)}' ({len(text)} characters)"


def shortened(text: str) -> str:
    """``text`` as a message shows it unquoted (a number): its middle left out where it
    is longer than :data:`ABRIDGE_AT` characters, as :func:`abridged` does quoted values.

    >>> shortened("1" * 300)
    '11111111111111111111111111111111111111111…1111111111 (300 digits)'
    """
    if len(text) <= ABRIDGE_AT:
        return text
    return f"{_ends(text)} ({len(text)} {'digits' if text.isdigit() else 'characters'})"


def escaped_byte(char: str) -> int | None:
    """The byte that is not UTF-8 which ``errors='surrogateescape'`` kept as ``char``
    (U+DC80 to U+DCFF), or None for any other character."""
    point = ord(char)
    return point - 0xDC00 if 0xDC80 <= point <= 0xDCFF else None


def character_name(char: str) -> str:
    """How messages name a character that cannot be seen or told from another: its code
    point and Unicode name (a control character, which has none, by its code point).

    >>> character_name("\u00a0"), character_name("\u2212"), character_name("\x85")
    ('U+00A0 NO-BREAK SPACE', 'U+2212 MINUS SIGN', 'U+0085')
    """
    return f"U+{ord(char):04X} {unicodedata.name(char, '')}".rstrip()


INSTALL_A_FONT = "install a font that has them (Chinese, Japanese, Korean: Debian's fonts-noto-cjk)"
"""What to do for characters that were drawn as boxes, for no installed font has them."""


def characters(chars: Sequence[str], at_most: int = 12) -> str:
    """Characters as a message names them: quoted, then their code points, which tell
    apart those that cannot be seen; the first ``at_most`` of them.

    >>> print(characters(["焦", "\U000f0041"]))
    '焦󰁁' (U+7126, U+F0041)
    >>> print(characters(list("abcde"), at_most=2))
    'ab' (U+0061, U+0062) and 3 more
    """
    shown = chars[:at_most]
    more = f" and {len(chars) - at_most} more" if len(chars) > at_most else ""
    codes = ", ".join(f"U+{ord(char):04X}" for char in shown)
    return f"{describe(''.join(shown))} ({codes}){more}"


def listed(words: Sequence[str]) -> str:
    """``words`` as a sentence lists them: 'a', 'a and b', 'a, b and c'.

    >>> listed(["stroke"]), listed(["gravity", "stroke", "slider mass"])
    ('stroke', 'gravity, stroke and slider mass')
    """
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


def beyond_range(numbers: list[str], admits: Callable[[float], bool], rule: str) -> str:
    """', though 10 is out of range: RULE' for those of the ``numbers`` a hint would write
    that ``admits`` refuses, so that the hint is not followed only to be refused next --
    where it writes two readings, the one refused (1,000 for kappa > 1: 1.000); else ''.

    >>> beyond_range(["1.5"], lambda x: x <= 1, "kappa <= 1")
    ', though 1.5 is out of range: kappa <= 1'
    >>> beyond_range(["1.500", "1500"], lambda x: x > 1, "kappa > 1")
    ''
    >>> beyond_range(["1.000", "1000"], lambda x: x > 1, "kappa > 1")
    ', though 1.000 is out of range: kappa > 1'
    """
    refused = [number for number in numbers if not admits(float(number))]
    if not refused:
        return ""
    shown = " and ".join(map(shortened, refused))
    return f", though {shown} {'is' if len(refused) == 1 else 'are'} out of range: {rule}"


def abridged(message: str) -> str:
    """``message`` with every quoted value longer than :data:`ABRIDGE_AT` characters
    shortened to its start and end: a message stays one readable line, whatever was
    given ('0.1:111…111' (5006 characters)). For messages of other code (click's); the
    tool's own quote values through :func:`describe`, which does the same.

    >>> abridged("'" + "1" * 500 + "' is not a format")
    "'11111111111111111111111111111111111111111…1111111111' (500 characters) is not a format"
    """
    return QUOTED.sub(lambda match: _short(match.group(1)), message)


def describe(value: object) -> str:
    """How a message names a value the user wrote: 'the number 5', 'a list', "'text'"."""
    if value is None:
        return "an empty value"
    if isinstance(value, bool):
        return f"the boolean {str(value).lower()}"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, (int, float)):
        try:
            return f"the number {shortened(repr(value))}"
        except ValueError:  # beyond Python's digit limit (4300)
            return "a number of thousands of digits"
    return _short(str(value))


class InputError(Exception):
    """A user error: bad input file, bad option. Carries every problem found at once.

    ``problems`` holds them in order, each a :class:`Problem` (``file``, ``line``,
    ``column``, ``field``, ``message``; None where unknown); ``str()`` of the error is
    their lines, one a problem, as the commands print them::

        try:
            motor = calc.load_motor("lab.yaml")
        except calc.InputError as error:
            for problem in error.problems:
                print(problem.line, problem.field, problem.message)
    """

    def __init__(self, problems: Iterable[Problem]) -> None:
        self.problems: tuple[Problem, ...] = tuple(problems)
        super().__init__("\n".join(str(p) for p in self.problems))

    def __reduce__(self) -> tuple[type[InputError], tuple[tuple[Problem, ...]]]:
        """Made again of its problems, as pickle (a process pool's worker) and copy make
        it: Exception's own reduction gives the message, which ``__init__`` read as the
        problems, a letter each."""
        return type(self), (self.problems,)

    @classmethod
    def single(
        cls,
        message: str,
        *,
        file: str | None = None,
        line: int | None = None,
        column: int | None = None,
        field: str | None = None,
    ) -> InputError:
        """An error of one problem."""
        return cls([Problem(message, file, line, column, field)])


def _bare(name: str) -> str:
    """A name as :func:`nearest` compares it: without its dashes, in lower case, and up
    to a space ('--format json', quoted as one word, names --format)."""
    words = name.lstrip("-").lower().split()
    return words[0] if words else ""


def nearest(name: str, options: Sequence[Sequence[str]]) -> list[str]:
    """The options, each given by its names, that ``name``, which is none of them, most
    likely means, nearest first, three at most (as click offers), each by the name that
    is near: those it abbreviates ('--dir' for --direction, '--st' for --stick-kappa and
    --startup-criterion), then those near it by difflib's ratio and default cutoff, as
    click finds its own, then those of three or more letters it begins with ('log' for
    'logarithmic', which difflib finds too far). Names are compared without their dashes
    and case: with them, '--x' was near '--q' and '--bogus' near '--jobs' by their dashes
    alone, and '--FORMAT' near no option; a short name is compared too, so that '-q' is
    offered '--q'. The same finds the commands and the choices of an option near a
    misspelt one (:func:`did_you_mean`)."""
    key = _bare(name)
    owner: dict[str, tuple[int, str]] = {}  # each name as compared, whose it is first
    for index, names in enumerate(options):
        for option in names:
            owner.setdefault(_bare(option), (index, option))
    abbreviated = [bare for bare in owner if len(key) > 1 and bare.startswith(key)]
    close = difflib.get_close_matches(key, list(owner), n=len(owner)) if key else []
    spelt_out = [bare for bare in owner if len(bare) > 2 and key.startswith(bare)]
    chosen: dict[int, str] = {}  # one name of each option, '--help' and not '-h' too
    for bare in (*abbreviated, *close, *spelt_out):
        index, option = owner[bare]
        if index not in chosen and option not in chosen.values():
            chosen[index] = option
    return list(chosen.values())[:3]


def did_you_mean(value: object, choices: Iterable[str]) -> str:
    """The offer "; did you mean 'json'?" for ``value``, which is none of ``choices``, offering
    those near it as :func:`nearest` finds them (in any case, what it abbreviates); ''
    where none is, or for a value that is no text.

    >>> did_you_mean("JSN", ["table", "json"]), did_you_mean("cont", ["cont-a", "cont-b"])
    ("; did you mean 'json'?", "; did you mean 'cont-a', 'cont-b'?")
    >>> did_you_mean("xml", ["table", "json"]), did_you_mean(None, ["table"])
    ('', '')
    """
    if not isinstance(value, str):
        return ""
    offered = nearest(value, [[choice] for choice in choices])
    return f"; did you mean {', '.join(map(_short, offered))}?" if offered else ""


def one_of(value: object, choices: Sequence[Choice], field: str) -> Choice:
    """``value`` as the one of ``choices`` it equals, typed as they are (a Literal); else
    the error of :func:`not_one_of` is raised."""
    for known in choices:
        if value == known:
            return known
    raise not_one_of(value, choices, field)


def not_one_of(value: object, choices: Iterable[str], field: str) -> InputError:
    """The error for ``value``, given in Python, that is none of ``choices``: named as
    given, a text quoted and None as None (not as the text 'None', which the caller did
    not write); the choices near it offered (:func:`did_you_mean`)."""
    choices = tuple(choices)
    return InputError.single(
        f"{shortened(repr(value))} is not one of {', '.join(choices)}"
        f"{did_you_mean(value, choices)}",
        field=field,
    )
