"""Reading a motor file: bytes to plain Python data, with the line and column of every key.

YAML 1.2 through ruamel.yaml (its C parser where installed), read event by event so that
each key and value keeps its position, and plain scalars read by the core schema of YAML
1.2 (:data:`CORE_SCHEMA`): 1_0, 0b1 and 2024-01-01 are text.  A motor file is one
mapping; aliases, anchors and explicit tags are refused (a datasheet must show what the
file says, not a reference to it), as are a %YAML directive for another version,
duplicate keys, keys that are not names, files over 1 MiB and text that is not UTF-8.
"""

from __future__ import annotations

import codecs
import errno
import functools
import os
import re
import stat
import string
import threading
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from calc.errors import (
    InputError,
    Problem,
    character_name,
    describe,
    escaped_byte,
    listed,
    one_line,
)

MAX_BYTES = 1 << 20
MAX_DEPTH = 32

Path_ = tuple[str | int, ...]


@dataclass(frozen=True)
class Location:
    """A position in the file, 1-based."""

    line: int
    column: int


@dataclass
class YamlDocument:
    """The data of a motor file and where each part of it was written."""

    data: dict[str, Any]
    file: str
    keys: dict[Path_, Location] = field(default_factory=dict)
    values: dict[Path_, Location] = field(default_factory=dict)
    problems: list[Problem] = field(default_factory=list)
    """What the file writes that a motor file may not (duplicate keys, keys that are not
    names, anchors, aliases, tags) where the rest could still be read: each is reported
    with the problems of validating the rest, all at once."""
    unread: set[str] = field(default_factory=set)
    """The dotted fields read as no value because of one of ``problems`` (an alias, a
    number too large): their problem is said, not also that they are empty."""
    merged: set[str] = field(default_factory=set)
    """The dotted fields a '<<' merge key (refused, in ``problems``) would have supplied
    from the mapping it names: that they are missing follows from it, and is not said."""
    numbers: dict[Path_, str] = field(default_factory=dict)
    """The text of each number as the file writes it: 25e-6 where the value is 2.5e-05."""
    commentable: set[Path_] = field(default_factory=set)
    """The values in which a '#' may be a comment written without a space before it
    ('stroke: 25 um#x'): plain scalars on one line, outside flow collections. Not quoted
    ones or block scalars, which hold their '#', nor those in a flow collection
    ('{harmonics: 5#x}', where a comment would swallow the '}'), nor a value run on over
    lines, whose next line the comment would leave without a key."""

    def locate(self, path: Path_, *, key: bool = False) -> Location:
        """Where to point for ``path``: its value (or its key), else the nearest parent."""
        for depth in range(len(path), 0, -1):
            part = path[:depth]
            first, second = (self.keys, self.values) if key else (self.values, self.keys)
            found = first.get(part) or second.get(part)
            if found:
                return found
        return Location(1, 1)

    def problem(self, path: Path_, message: str, *, key: bool = False) -> Problem:
        """A problem at ``path``, with its location and its dotted field name."""
        where = self.locate(path, key=key)
        return Problem(message, self.file, where.line, where.column, dotted(path))


def dotted(path: Path_) -> str:
    """('friction', 'static') -> 'friction.static'; list items as 'points[2]'; a key that
    is empty or has spaces at its ends in quotes, where they would not be seen (other
    characters YAML does not read as spaces, a no-break space, are named in the message).

    >>> dotted(("friction", "static ")), dotted(("",))
    ("friction.'static '", "''")
    """
    text = ""
    for part in path:
        if isinstance(part, int):
            text += f"[{part}]"
            continue
        key = f"'{part}'" if part == "" or part != part.strip(" ") else part
        text += f".{key}" if text else key
    return one_line(text)


def read_bytes(path: Path, shown: str) -> bytes:
    """The file's bytes, or an :class:`InputError` that says why it cannot be read."""
    try:
        info = path.stat()
    except FileNotFoundError:
        if path.is_symlink():
            raise InputError.single(
                f"broken symbolic link to '{one_line(os.readlink(path))}'; point it at the "
                "motor file, or give the file's own path",
                file=shown,
            ) from None
        if str(path) == "-":  # as many tools take it; a file of that name is read
            raise InputError.single(
                "standard input is not read; give the motor file's path", file=shown
            ) from None
        raise InputError.single("no such file; check the path", file=shown) from None
    except ValueError:  # from Python: os.fsencode cannot give such a name to the system
        raise InputError.single(
            "is no file name this system can have (it holds a NUL character or a lone "
            "surrogate); check the path",
            file=shown,
        ) from None
    except OSError as exc:
        if exc.errno == errno.ELOOP:  # 'Too many levels of symbolic links'
            raise InputError.single(
                "symbolic links that lead back to themselves (or a chain of more than 40); "
                "give the motor file's own path",
                file=shown,
            ) from None
        raise InputError.single(f"cannot read: {exc.strerror}", file=shown) from None
    if stat.S_ISDIR(info.st_mode):
        raise InputError.single("is a directory, not a motor file", file=shown)
    if not stat.S_ISREG(info.st_mode):
        raise InputError.single(  # a pipe of `inertia modes <(...)`, /dev/stdin, a device
            "is not a regular file (a device, a pipe, a socket); save the motor file and "
            "give its path",
            file=shown,
        )
    if info.st_size > MAX_BYTES:
        raise InputError.single(_too_large(f"{info.st_size} bytes"), file=shown)
    try:
        with path.open("rb") as stream:
            data = stream.read(MAX_BYTES + 1)
    except OSError as exc:
        raise InputError.single(f"cannot read: {exc.strerror}", file=shown) from None
    if len(data) > MAX_BYTES:
        raise InputError.single(f"is larger than {MAX_BYTES} bytes (1 MiB)", file=shown)
    _refuse_other_kinds(data, shown)
    return data


# What a file that is no text of YAML starts with, and what it is: the datasheets,
# index and figures of inertia-calc, given back as motor files ('inertia datasheet out/*')
_OTHER_KINDS = (
    (re.compile(rb"%PDF-"), "a PDF"),
    (re.compile(rb"(\xef\xbb\xbf)?\s*<(!doctype html|html)\b", re.IGNORECASE), "an HTML page"),
    (re.compile(rb"(\xef\xbb\xbf)?\s*<(\?xml[^>]*>\s*)?<svg\b"), "an SVG image"),
    (re.compile(rb"\x89PNG\r\n"), "a PNG image"),
)


def _refuse_other_kinds(data: bytes, shown: str) -> None:
    """An :class:`InputError` for a PDF, an HTML page or an image: a datasheet of
    `inertia datasheet` given back for its motor file was told to save the file as UTF-8
    (a PDF: "byte 0xe2 is not UTF-8 ...") or to quote a value of its stylesheet (a
    page: "invalid YAML: a ': ' within a value; quote the value"). None of them is a
    motor file, whose text starts with neither."""
    for start, kind in _OTHER_KINDS:
        if start.match(data):
            raise InputError.single(
                f"is {kind}, not a motor file (YAML text such as 'name: My motor'); give "
                "the motor file, not a datasheet made from it",
                file=shown,
            )


def _too_large(size: str) -> str:
    """What a motor file or text of ``size`` ('2000000 bytes') over :data:`MAX_BYTES` is told."""
    return f"is {size}; motor files are limited to {MAX_BYTES} bytes (1 MiB)"


def _encoding_marked(data: bytes) -> str | None:
    """'UTF-16' or 'UTF-32' where ``data`` starts with the byte-order mark of either."""
    if data.startswith((codecs.BOM_UTF32_LE, codecs.BOM_UTF32_BE)):
        return "UTF-32"
    if data.startswith((codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE)):
        return "UTF-16"
    return None


def _encoding_unmarked(data: bytes) -> str | None:
    """'UTF-16 (little-endian, ...)' and the like for ``data`` without a byte-order mark
    that starts as text of those encodings does: its first character ASCII, and so its
    other bytes NUL (section 5.2 of the YAML 1.2.2 specification); None otherwise."""
    head = data[:4]
    if len(head) == 4 and head[:3] == b"\0\0\0" and head[3]:
        order = "big"
    elif len(head) == 4 and head[0] and head[1:] == b"\0\0\0":
        order = "little"
    else:
        order = ""
    if order:
        return f"UTF-32 ({order}-endian, without a byte-order mark)"
    if len(head) >= 2 and not head[0] and head[1]:
        order = "big"
    elif len(head) >= 2 and head[0] and not head[1]:
        order = "little"
    return f"UTF-16 ({order}-endian, without a byte-order mark)" if order else None


def _other_encodings(byte: int) -> str:
    """' (it is 'µ' in Latin-1 and Windows-1252, ...)' for a byte that is not UTF-8: the
    character it is in the encodings older editors save in; '' where it is none."""
    try:
        char = bytes([byte]).decode("cp1252")
    except UnicodeDecodeError:  # 0x81, 0x8d, 0x8f, 0x90, 0x9d
        return ""
    named = f"'{char}'" if char.isprintable() and not char.isspace() else character_name(char)
    encodings = "Latin-1 and Windows-1252" if byte >= 0xA0 else "Windows-1252"
    return f" (it is {named} in {encodings}, which the file may be saved in)"


def decode(data: bytes, shown: str) -> str:
    """UTF-8 text (a byte-order mark is allowed), or an error at the first bad byte."""
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        encoding = _encoding_marked(data)
        if encoding is not None:  # what Windows' editors save as 'Unicode'
            raise InputError.single(
                f"the file is {encoding} (its byte-order mark says so); save it as UTF-8",
                file=shown,
                line=1,
                column=1,
            ) from None
        _refuse_unmarked(data, shown)
        # counted in characters and line breaks as an editor counts them (its column,
        # after a 'ü' or a byte-order mark; lines ended by CR alone)
        before = data[: exc.start].decode("utf-8").removeprefix("\ufeff")
        line, column = _editor_position(before, len(before))
        bad = data[exc.start]
        raise InputError.single(
            f"byte 0x{bad:02x} is not UTF-8{_other_encodings(bad)}; save the file as UTF-8",
            file=shown,
            line=line,
            column=column,
        ) from None
    if "\0" in text:  # no motor file holds a NUL: ASCII text in UTF-16 is half NULs
        _refuse_unmarked(data, shown)
    return text.removeprefix("\ufeff")


def encode(text: str, shown: str) -> bytes:
    """``text`` as a motor file holds it, in UTF-8, or the error its file would be: larger
    than :data:`MAX_BYTES`, or a lone surrogate (which no UTF-8 holds) at its line and
    column, where ``errors='surrogateescape'`` kept a byte that is not UTF-8, say."""
    try:
        data = text.encode("utf-8")
    except UnicodeEncodeError as exc:
        before = text[: exc.start].removeprefix("\ufeff")  # counted as :func:`decode` does
        line, column = _editor_position(before, len(before))
        raise InputError.single(
            lone_surrogate(text[exc.start]),
            file=shown,
            line=line,
            column=column,
        ) from None
    if len(data) > MAX_BYTES:
        raise InputError.single(_too_large(f"{len(data)} bytes as UTF-8"), file=shown)
    return data


def lone_surrogate(char: str) -> str:
    """What is wrong with the lone surrogate ``char`` in a text (UTF-8 holds none), and the
    fix: a byte that is not UTF-8, where ``errors='surrogateescape'`` kept one (U+DC80 to
    U+DCFF); else half of a UTF-16 pair."""
    point, byte = ord(char), escaped_byte(char)
    if byte is not None:
        return (
            f"byte 0x{byte:02x} is not UTF-8{_other_encodings(byte)}, kept as U+{point:04X} "
            "by errors='surrogateescape'; save the file as UTF-8"
        )
    return f"U+{point:04X} is a lone surrogate, half of a UTF-16 pair and no character; remove it"


def _refuse_unmarked(data: bytes, shown: str) -> None:
    """An error for a file in UTF-16 or UTF-32 without a byte-order mark, else nothing."""
    encoding = _encoding_unmarked(data)
    if encoding is not None:
        raise InputError.single(
            f"the file is {encoding}; save it as UTF-8", file=shown, line=1, column=1
        )


# The line breaks of YAML 1.1, which ruamel keeps, that YAML 1.2 and editors read as text:
# a line of the parser that one of them begins is no line an editor shows.
_UNSHOWN_BREAK = re.compile("[\x85\u2028\u2029]")
_EDITOR_BREAK = re.compile("\r\n|[\r\n]")


def _editor_position(text: str, index: int) -> tuple[int, int]:
    """The line and column (1-based) of ``text[index]`` as an editor shows them."""
    before = _EDITOR_BREAK.split(text[:index])
    return len(before), len(before[-1]) + 1


def _refuse_unshown_breaks(text: str, shown: str) -> None:
    """An error at the first U+2028, U+2029 or U+0085 of ``text``: the parser would end a
    line there that an editor shows going on (a key after it in a comment would be read,
    and the lines below numbered one more than an editor numbers them)."""
    found = _UNSHOWN_BREAK.search(text)
    if found is None:
        return
    char = found[0]
    name = "U+0085 NEXT LINE" if char == "\x85" else character_name(char)
    line, column = _editor_position(text, found.start())
    raise InputError.single(
        f"{name} here is a line break to the YAML reader, though not to editors (nor to "
        "YAML 1.2); remove it, or break the line with a plain line break",
        file=shown,
        line=line,
        column=column,
    )


_readers = threading.local()

# The YAML 1.2 core schema (section 10.3.2 of the YAML 1.2.2 specification): what a plain
# scalar reads as, tried in this order; all else is text. ruamel's own 1.2 rules keep
# some of YAML 1.1 -- underscores in numbers (1_0 is 10), binary 0b1, timestamps (a name
# 2024-01-01 read as a date) -- and miss some floats of the core schema (.5e1).
CORE_SCHEMA = (
    ("tag:yaml.org,2002:null", r"~|null|Null|NULL|", ["~", "n", "N", ""]),
    ("tag:yaml.org,2002:bool", r"true|True|TRUE|false|False|FALSE", list("tTfF")),
    ("tag:yaml.org,2002:int", r"[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+", list("-+0123456789")),
    ("tag:yaml.org,2002:float",
     r"[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
     r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN)", list("-+0123456789.")),
)  # fmt: skip


@functools.cache
def _core_schema_resolver() -> type:
    """A ruamel resolver class that reads plain scalars by :data:`CORE_SCHEMA` (an
    integer before a float: 1 is both)."""
    from ruamel.yaml.resolver import BaseResolver

    class CoreSchemaResolver(BaseResolver):
        def __init__(self, version: Any = None, loader: Any = None, loadumper: Any = None):
            super().__init__(loadumper if loader is None else loader)  # as ruamel's own
            self._loader_version = version  # ruamel builds a new one when this differs

        @property
        def processing_version(self) -> tuple[int, int]:
            return (1, 2)  # for the constructor: 010 is ten, not YAML 1.1's eight

    for tag, pattern, first in CORE_SCHEMA:
        CoreSchemaResolver.add_implicit_resolver_base(tag, re.compile(f"^(?:{pattern})$"), first)
    return CoreSchemaResolver


CORE_NUMBER = re.compile("|".join(pattern for _, pattern, _ in CORE_SCHEMA[2:]))
"""A plain scalar the core schema reads as a number (an int or a float, .inf and .nan)."""
_PREFIXED = re.compile(r"([-+]?)0([box])([0-9a-fA-F]+)")
_BASES = {"b": 2, "o": 8, "x": 16}


def yaml11_number(text: str) -> tuple[str, str] | None:
    """For text that YAML 1.1 read as a number and the core schema of YAML 1.2 reads as
    text: the number as YAML 1.2 writes it, and why; else None.

    Examples
    --------
    >>> yaml11_number("1_000"), yaml11_number("1000")
    (('1000', 'a YAML 1.2 number has no underscores'), None)
    >>> yaml11_number("0b11"), yaml11_number("-0x1F")
    (('3', 'YAML 1.2 has no binary numbers'), ('-31', 'YAML 1.2 writes 0x and 0o without a sign'))
    """
    digits = text.replace("_", "")
    if "_" in text and CORE_NUMBER.fullmatch(digits) and text.lstrip("+-.")[:1].isdigit():
        return digits, "a YAML 1.2 number has no underscores"
    prefixed = _PREFIXED.fullmatch(digits)
    if prefixed is None or not (prefixed[1] or prefixed[2] == "b"):
        return None
    try:
        number = str(int(prefixed[1] + prefixed[3], _BASES[prefixed[2]]))
    except ValueError:  # not digits of its base (0b12), or beyond Python's digit limit
        return None
    if prefixed[2] == "b":
        return number, "YAML 1.2 has no binary numbers"
    return number, "YAML 1.2 writes 0x and 0o without a sign"


def _yaml() -> Any:
    """This thread's YAML 1.2 reader: ruamel looks for plug-ins and builds a loader class
    for every instance, which costs more than reading a motor file."""
    yaml = getattr(_readers, "yaml", None)
    if yaml is None:
        from ruamel.yaml import YAML

        yaml = _readers.yaml = YAML(typ="safe")
        yaml.version = (1, 2)
        yaml.Resolver = _core_schema_resolver()
    return yaml


class _Frame:
    __slots__ = ("container", "discard", "flow", "path", "pending")

    def __init__(self, container: dict[str, Any] | list[Any], path: Path_, discard: bool) -> None:
        self.container = container
        self.path = path
        self.pending: str | None = None
        self.discard = discard
        self.flow = False  # a flow collection ({...}, [...]) or inside one


@dataclass(frozen=True)
class _Anchor:
    """Where an anchor was written, and the keys of its mapping (None where it anchors
    no mapping, or one whose keys were not read)."""

    where: Location
    mapping: bool
    keys: frozenset[str] | None


@dataclass
class _Merge:
    """A '<<' merge key of YAML 1.1 (not read) whose value is an alias, a mapping or a
    list of them: what it names, and the keys that would have been merged (None where
    some are unknown)."""

    mark: Any
    named: list[str] = field(default_factory=list)
    keys: set[str] | None = field(default_factory=set)

    def add(self, named: str, keys: frozenset[str] | None) -> None:
        self.named.append(named)
        if self.keys is not None and keys is not None:
            self.keys.update(keys)
        else:
            self.keys = None


def _anchor_position(anchor: _Anchor, mark: Any) -> str:
    """'line 2', or 'column 5 of this line' where the anchor is on the line of ``mark``."""
    if anchor.where.line == mark.line + 1:
        return f"column {anchor.where.column} of this line"
    return f"line {anchor.where.line}"


def parse_document(text: str, shown: str) -> YamlDocument:
    """Parse YAML text into a :class:`YamlDocument`. Problems that leave the rest unread
    raise one InputError; the others are in ``problems``, for the caller to report with
    its own."""
    from ruamel.yaml import events
    from ruamel.yaml.error import YAMLError

    _refuse_unshown_breaks(text, shown)
    yaml = _yaml()
    document = YamlDocument({}, shown)
    problems: list[Problem] = []
    stack: list[_Frame] = []
    root: Any = None
    fatal = False  # the rest of the file cannot be read (syntax, depth, YAML version)
    documents = 0
    version = None
    anchors: dict[str, _Anchor] = {}  # the last of each name, as an alias refers to it
    merges: dict[Path_, _Merge] = {}  # by the path of a '<<' key's value, being read
    merged_keys: dict[Path_, set[str]] = {}  # by a mapping's path: what merges would add
    anchored: list[tuple[_Frame, str, Location]] = []  # the anchored mappings being read
    merge_key: Any = None  # the mark of a '<<' key just read, whose value comes next
    mergeable = "<<" in text  # else no key is looked at for one: most files have none

    def at(mark: Any) -> tuple[int, int]:
        return mark.line + 1, mark.column + 1

    def complain(mark: Any, message: str, path: Path_ = ()) -> None:
        line, column = at(mark)
        problems.append(Problem(message, shown, line, column, dotted(_named(path)) or None))

    def merge_refused(merge: _Merge, path: Path_) -> None:
        """A '<<' key at ``path`` and what it names: one problem, at the key."""
        if not merge.named:  # '<<: []' merges nothing: an unknown key, as '<<: 3' is
            return
        # each once: two mappings of one line are 'the mappings of line 7', not the same
        # words twice ('<<: [{dynamic: 0.16}, {static: 0.176}]')
        counted = Counter(merge.named)
        named = [
            name.replace("the mapping ", "the mappings ", 1) if counted[name] > 1 else name
            for name in counted
        ]
        complain(merge.mark, "merge keys are not read (YAML 1.2 has none); write the "
                 f"keys of {listed(named)} out here", path)  # fmt: skip
        document.unread.add(dotted(path))
        if merge.keys:
            merged_keys.setdefault(path[:-1], set()).update(merge.keys)
            document.merged.update(dotted((*path[:-1], key)) for key in merge.keys)

    def alias_named(name: str, mark: Any) -> tuple[str, frozenset[str] | None]:
        """'&base (line 2)' for an alias of a mapping, '&base' for another; its keys."""
        anchor = anchors.get(name)
        if anchor is None or not anchor.mapping:
            return f"&{name}", None
        return f"&{name} ({_anchor_position(anchor, mark)})", anchor.keys

    def unread(stack: list[_Frame]) -> None:
        """The value about to be placed was not read as written: its problem is said."""
        if not stack:
            return
        top = stack[-1]
        if isinstance(top.container, list):
            document.unread.add(dotted((*top.path, len(top.container))))
        elif top.pending is not None and not top.pending.startswith("\0"):  # not a key
            document.unread.add(dotted((*top.path, top.pending)))

    def place(
        value: Any, mark: Any, *, container: bool, written: str = "", commentable: bool = False
    ) -> _Frame | None:
        """Put a value (scalar or new container) where the parser is; None if discarded.
        ``written``: the text of a number, as the file writes it; ``commentable``: see
        :attr:`YamlDocument.commentable`."""
        nonlocal root
        if stack and stack[-1].discard:  # inside a refused key: keep only the nesting
            return _Frame(_empty_like(value), stack[-1].path, True) if container else None
        if not stack:
            root = value
            document.values[()] = Location(*at(mark))
            return _Frame(value, (), False) if container else None
        top = stack[-1]
        if isinstance(top.container, dict):
            if top.pending is None:  # this is a key
                if not (isinstance(value, str) and not container):
                    complain(mark, f"keys must be names, not {describe(value)}", top.path)
                    top.pending = "\0discard"
                    return _Frame(_empty_like(value), top.path, True) if container else None
                path = (*top.path, value)
                if value in top.container:
                    first = document.keys[path]
                    where = f"line {first.line}"
                    if first.line == at(mark)[0]:  # {a: 1, a: 2}: the same line
                        where = f"column {first.column} of this line"
                    complain(mark, f"duplicate key (first written at {where})", path)
                    top.pending = f"\0{value}"  # dropped, but its name kept for messages
                else:
                    top.pending = value
                    document.keys[path] = Location(*at(mark))
                return None
            key, top.pending = top.pending, None
            discard = key.startswith("\0")
            path = (*top.path, key)
            if not discard:
                top.container[key] = value
                document.values[path] = Location(*at(mark))
        else:
            discard = False
            path = (*top.path, len(top.container))
            top.container.append(value)
            document.values[path] = Location(*at(mark))
        if written and not discard:
            document.numbers[path] = written
        if commentable and not discard:
            document.commentable.add(path)
        return _Frame(value, path, discard) if container else None

    try:
        for event in yaml.parse(text):
            if isinstance(event, events.DocumentStartEvent):
                documents += 1
                version = event.version  # of a %YAML directive, or None
                if documents > 1:
                    complain(event.start_mark, "a motor file holds one YAML document; "
                             "a second one starts here")  # fmt: skip
                    fatal = True  # what it holds may be what the first one misses
                    break
                if version not in (None, (1, 2)):
                    complain(event.start_mark, _other_version(".".join(map(str, version))))
                    fatal = True
                    break
                continue
            if isinstance(event, events.AliasEvent):
                top = stack[-1] if stack else None
                key = top is not None and isinstance(top.container, dict) and top.pending is None
                anchor = anchors.get(event.anchor)
                merging = anchor is None or anchor.mapping  # not '<<: *mass' of '&mass 2.6 g'
                merge_mark, merge_key = merge_key, None
                if top is not None and merge_mark is not None and merging:  # '<<: *base'
                    merge = _Merge(merge_mark)
                    merge.add(*alias_named(event.anchor, event.start_mark))
                    merge_refused(merge, (*top.path, "<<"))
                    place(None, event.start_mark, container=False)
                    continue
                if (  # an item of '<<: [*a, *b]'
                    merging
                    and top is not None
                    and isinstance(top.container, list)
                    and top.path in merges
                ):
                    merges[top.path].add(*alias_named(event.anchor, event.start_mark))
                    place(None, event.start_mark, container=False)
                    continue
                fix = "write the value out"
                if anchor is not None and anchor.mapping and not key:
                    position = _anchor_position(anchor, event.start_mark)
                    fix = f"write the value of &{event.anchor} ({position}) out here"
                complain(event.start_mark, f"aliases (*{event.anchor}) are not allowed; {fix}",
                         _current_path(stack))  # fmt: skip
                unread(stack)
                if top is not None and key:
                    top.pending = "\0discard"  # an alias as a key: said, and its value dropped
                else:
                    place(None, event.start_mark, container=False)
                continue
            if isinstance(event, (events.ScalarEvent, events.CollectionStartEvent)):
                if event.anchor is not None:
                    complain(event.start_mark, f"anchors (&{event.anchor}) are not allowed; "
                             "write the value out", _current_path(stack))  # fmt: skip
                    # a mapping's is registered at its end, as an alias within it is no
                    # alias of what it holds whole
                    anchors.pop(event.anchor, None)
                    if not isinstance(event, events.MappingStartEvent):
                        written_at = Location(*at(event.start_mark))
                        anchors[event.anchor] = _Anchor(written_at, False, None)
                if event.tag is not None:
                    complain(event.start_mark, f"tags ({event.tag}) are not allowed; "
                             "write the plain value", _current_path(stack))  # fmt: skip
                    if isinstance(event, events.ScalarEvent):  # read otherwise than it asks
                        unread(stack)
            if isinstance(event, events.ScalarEvent):
                value = _scalar(yaml, event.value, (event.implicit, version))
                if value is _TOO_BIG:
                    body = re.sub(r"^[-+]?0[xXoO]", "", event.value)  # 0x: its hex digits
                    digits = sum(c.isalnum() for c in body)
                    complain(event.start_mark, f"a number of {digits} digits is too long to "
                             "read; write it with an exponent, such as 1e300",
                             _current_path(stack))  # fmt: skip
                    unread(stack)
                    value = None
                number = isinstance(value, (int, float)) and not isinstance(value, bool)
                written = event.value if number else ""
                commentable = (  # the C parser's plain style is '', the Python one's None
                    "#" in event.value
                    and not event.style
                    and not (stack and stack[-1].flow)
                    and event.start_mark.line == event.end_mark.line  # not run on over lines
                )
                place(value, event.start_mark, container=False, written=written,
                      commentable=commentable)  # fmt: skip
                if mergeable:
                    merge_key = None  # a '<<' before it ('<<: 3') is no merge
                    if (
                        event.value == "<<"
                        and not event.style  # plain: a quoted '<<' is a key of that name
                        and event.tag is None
                        and stack
                        and stack[-1].pending == "<<"  # a key, not a duplicate nor discarded
                    ):
                        merge_key = event.start_mark
            elif isinstance(event, events.CollectionStartEvent):
                mapping = isinstance(event, events.MappingStartEvent)
                frame = place({} if mapping else [], event.start_mark, container=True)
                if frame is not None:
                    frame.flow = bool(event.flow_style) or bool(stack and stack[-1].flow)
                    if mapping and event.anchor is not None:  # registered at its end
                        anchored.append((frame, event.anchor, Location(*at(event.start_mark))))
                    if merge_key is not None:  # '<<: [*a, *b]', '<<: {...}'
                        merges[frame.path] = _Merge(merge_key)
                    stack.append(frame)
                merge_key = None
            elif isinstance(event, events.CollectionEndEvent):
                frame = stack.pop()
                if anchored and anchored[-1][0] is frame:
                    _, name, written_at = anchored.pop()
                    keys = None
                    if not frame.discard:
                        keys = frozenset(frame.container) | merged_keys.get(frame.path, set())
                    anchors[name] = _Anchor(written_at, True, keys)
                if merges and isinstance(frame.container, dict):
                    # a mapping written in place, as the value of a '<<' key or an item of
                    # its list ('<<: [*a, {...}]'), merges its keys
                    into = merges.get(frame.path)
                    if into is None and frame.path and isinstance(frame.path[-1], int):
                        into = merges.get(frame.path[:-1])
                    if into is not None:
                        named = f"the mapping of line {document.values[frame.path].line}"
                        keys = frozenset(frame.container) | merged_keys.get(frame.path, set())
                        into.add(named, None if frame.discard else keys)
                if merges and frame.path in merges:  # the value of a '<<' key, read
                    merge_refused(merges.pop(frame.path), frame.path)
            if len(stack) > MAX_DEPTH:
                complain(event.start_mark, f"nested deeper than {MAX_DEPTH} levels")
                fatal = True
                break
    except YAMLError as exc:
        problems.append(_yaml_problem(exc, text, shown))
        fatal = True
    finally:
        del yaml.doc_infos[:]  # ruamel adds one per stream read; the reader is kept
    if problems and (fatal or not isinstance(root, dict)):
        raise InputError(problems)
    document.problems = problems
    if root is None:
        raise InputError.single(
            f"{_nothing_written(text)}; a motor file is a mapping such as 'name: My motor'",
            file=shown, line=1, column=1,
        )  # fmt: skip
    if not isinstance(root, dict):
        where = document.values[()]
        raise InputError.single(
            f"a motor file is a mapping of keys such as 'name: My motor', not {describe(root)}",
            file=shown, line=where.line, column=where.column,
        )  # fmt: skip
    document.data = root
    return document


def _nothing_written(text: str) -> str:
    """What a file that gives no value holds: 'the file is empty', or, where each of its
    lines that is not blank is a comment, that it holds only comments (a file of comments
    was told it is empty)."""
    lines = [line.strip(" \t") for line in _lines(text.removeprefix("\ufeff"))]
    if any(lines) and all(line.startswith("#") for line in lines if line):
        return "the file holds only comments (lines that start with '#')"
    values = [line.split(" #", 1)[0].removeprefix("---").strip() for line in lines]
    values = [value for value in values if value and value[0] != "#" and value != "..."]
    if values:  # '~' or 'null': a value, no mapping
        return f"the file holds only a null ('{one_line(values[0])}'), no keys"
    return "the file is empty"


def _named(path: Path_) -> Path_:
    """``path`` as a message names it: a dropped duplicate key by its name, and nothing
    from a key that is no name on."""
    named: list[str | int] = []
    for part in path:
        if isinstance(part, str) and part.startswith("\0"):
            if part == "\0discard":
                break
            part = part[1:]
        named.append(part)
    return tuple(named)


def _current_path(stack: list[_Frame]) -> Path_:
    if not stack:
        return ()
    top = stack[-1]
    if isinstance(top.container, dict) and top.pending and top.pending != "\0discard":
        return (*top.path, top.pending)  # a dropped duplicate key too, named by _named
    return top.path


_TOO_BIG = object()


# What a scalar's text reads as, by its text, plainness and the document's YAML version:
# keys and many values recur from file to file, and resolving them took most of the time
# of a file. All are immutable.
_SCALARS: dict[tuple[str, Any], Any] = {}
MAX_SCALARS = 4096


def _scalar(yaml: Any, text: str, context: tuple[Any, Any]) -> Any:
    key = (text, context)
    if key in _SCALARS:
        return _SCALARS[key]
    from ruamel.yaml.nodes import ScalarNode

    tag = yaml.resolver.resolve(ScalarNode, text, context[0])
    try:
        value = yaml.constructor.construct_object(ScalarNode(tag, text), deep=True)
        if isinstance(value, int) and value.bit_length() > 1000:
            str(value)  # a hexadecimal one is read, but beyond the limit not written
    except ValueError:  # an integer beyond Python's digit limit
        value = _TOO_BIG
    if len(_SCALARS) < MAX_SCALARS and len(text) <= 200:
        _SCALARS[key] = value
    return value


def _empty_like(value: Any) -> Any:
    return {} if isinstance(value, dict) else []


# The line breaks the parser counts in its marks (YAML 1.1's, which ruamel keeps).
_LINE_BREAK = re.compile("\r\n|[\r\n\x85\u2028\u2029]")


def _lines(text: str) -> list[str]:
    """The lines of ``text`` as the parser numbers them."""
    return _LINE_BREAK.split(text)


def _other_version(version: str) -> str:
    return (
        f"%YAML {version}: motor files are read as YAML 1.2 (where yes and no are text and "
        "010 is ten); remove the directive or write '%YAML 1.2'"
    )


def _yaml_problem(exc: Exception, text: str, shown: str) -> Problem:
    mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
    problem = getattr(exc, "problem", None)
    context = getattr(exc, "context", None)
    if problem:
        message = str(problem)
        if context:
            message += f" ({context})"
    else:
        message = str(exc).splitlines()[0]
    message = one_line(message)
    if mark is not None:
        lines = _lines(text)
        line = lines[mark.line] if mark.line < len(lines) else ""
        words = line.split()  # the parser refuses 2.0, 1.3, ... at their directive
        incompatible = message.startswith("found incompatible YAML document")
        if incompatible and len(words) > 1 and words[0] == "%YAML":
            return Problem(_other_version(one_line(words[1])), shown, mark.line + 1, 1)
        if line[mark.column : mark.column + 1] == "\t" and not line[: mark.column].strip():
            message = "a tab indents this line; YAML indents with spaces only"
        else:
            start = getattr(exc, "context_mark", None)
            explained = _lookalike(lines, mark) or _explained(
                str(problem or ""), context, mark, start, lines
            )
            if explained is not None:
                message, (line_number, column) = explained[0], explained[1]
                return Problem(f"invalid YAML: {message}", shown, line_number, column)
        return Problem(f"invalid YAML: {message}", shown, mark.line + 1, mark.column + 1)
    position = getattr(exc, "position", None)
    if isinstance(position, int):
        line = text.count("\n", 0, position) + 1
        column = position - (text.rfind("\n", 0, position) + 1) + 1
        reason = getattr(exc, "reason", None) or message
        return Problem(f"invalid YAML: {reason}", shown, line, column)
    return Problem(f"invalid YAML: {message}", shown)


# What text pasted from a web page, a word processor or an input method holds in place of
# a space or a ':', and YAML reads as neither: the spaces of Unicode but the ASCII one
# (U+00A0 NO-BREAK SPACE above all), the zero-width ones, and the full-width colon.
_SPACE_LIKE = "\u00a0\u1680\u2000-\u200a\u202f\u205f\u3000"
ZERO_WIDTH = "\u200b\u2060\ufeff"  # those of them that cannot be seen at all
# Where one of them breaks the syntax: in the indentation, or just after a key or its ':'
# ('stroke:\u00a025 um', 'stroke\uff1a 25 um'); within a value it is text, and no error.
_LOOKALIKE = re.compile(f"[{_SPACE_LIKE}{ZERO_WIDTH}\uff1a]")
_LOOKALIKE_AT = re.compile(rf" *(?:- +)*(?:[A-Za-z_][A-Za-z0-9_-]*:?)?({_LOOKALIKE.pattern})")
# A run of look-alikes and the spaces between them: what a line to write leaves out.
_LOOKALIKE_RUN = re.compile(f"(?:{_LOOKALIKE.pattern}| )+")


def lookalike(text: str) -> tuple[int, list[str]] | None:
    """The index of the first character of ``text`` that looks like a space or a ':' and
    is neither to YAML (U+00A0 NO-BREAK SPACE, ...), and every such character in ``text``,
    in order; None where it has none.

    >>> lookalike("\u00a0 static"), lookalike("stroke")
    ((0, ['\xa0']), None)
    """
    found = _LOOKALIKE.search(text)
    if found is None:
        return None
    return found.start(), _LOOKALIKE.findall(text, found.start())


_HOW_MANY = ("two", "three", "four", "five", "six", "seven", "eight", "nine")


def lookalike_names(characters: list[str], *, unseen: bool = False) -> str:
    """Each of ``characters`` named once, with how often it is there; ``unseen``: each
    zero-width one followed by ', which cannot be seen,'.

    >>> lookalike_names(["\u200b", "\u00a0", "\u00a0"])
    'U+200B ZERO WIDTH SPACE and two U+00A0 NO-BREAK SPACE characters'
    """
    told = ", which cannot be seen," if unseen else ""

    def named(character: str, count: int) -> str:
        name = character_name(character)
        if count > 1:
            many = _HOW_MANY[count - 2] if count - 2 < len(_HOW_MANY) else str(count)
            name = f"{many} {name} characters"
        return name + (told if character in ZERO_WIDTH else "")

    return " and ".join(named(c, n) for c, n in Counter(characters).items())


def leading_lookalikes(text: str) -> list[str]:
    """The look-alikes of :func:`lookalike` that ``text`` starts with, spaces between them
    left out: ['\uff1a'] of '\uff1a 25 um'."""
    run = _LOOKALIKE_RUN.match(text)
    return _LOOKALIKE.findall(run[0]) if run else []


def lookalikes_read_as(characters: list[str]) -> str:
    """What YAML does not read ``characters`` (look-alikes) as: 'a space', 'spaces',
    "a ':'", "':'", "':' or spaces"."""
    colons = characters.count("\uff1a")
    if colons == len(characters):
        return "a ':'" if colons == 1 else "':'"
    if colons:
        return "':' or spaces"
    return "a space" if len(characters) == 1 else "spaces"


def without_lookalikes(text: str) -> str:
    """``text`` with its zero-width characters left out and the other look-alikes of
    :func:`lookalike` read as spaces, its spaces then collapsed: what it looks like."""
    visible = "".join("" if c in ZERO_WIDTH else " " if _LOOKALIKE.match(c) else c for c in text)
    return " ".join(visible.split())


def _lookalike(lines: list[str], mark: Any) -> tuple[str, tuple[int, int]] | None:
    """A character that looks like a space or a ':' but is neither to YAML, where it
    breaks the syntax on the line the parser stopped at or the one above it: what it is,
    and the line to write. The parser's own words point at the line below, or at a line
    it made the key of no mapping, and do not name the character, which cannot be seen.
    Those beside it are named with it (two no-break spaces, a zero-width space and a
    no-break space), and left out of the line to write, which holds no other."""
    above = _content_above(lines, mark.line)
    for number in range(mark.line if above is None else above, mark.line + 1):
        line = _line(lines, number)
        found = _LOOKALIKE_AT.match(line)
        if found is None:
            continue
        column = found.start(1)
        run = _LOOKALIKE_RUN.match(line, column)
        assert run is not None  # found[1] starts it
        characters = _LOOKALIKE.findall(run[0])
        distinct = set(characters)
        several = len(characters) > 1
        where = (number + 1, column + 1)
        zero_width = distinct <= set(ZERO_WIDTH)
        if not line[:column].strip():  # in the indentation
            if zero_width:
                verb, them = ("are no spaces", "them") if several else ("is no space", "it")
                names = lookalike_names(characters)
                return f"{names} here, which cannot be seen, {verb} to YAML; remove {them}", where
            verb = "indent" if several else "indents"
            names = lookalike_names(characters, unseen=True).rstrip(",")
            return f"{names} {verb} this line; YAML indents with spaces only", where
        colons = "\uff1a" in distinct
        what = "no ':'" if distinct == {"\uff1a"} else "no ':' or space" if colons else "no space"
        rest = line[run.end() :]  # the run left out whole
        fixed = line[:column].rstrip(":") + ": " + rest
        fix = f"write '{_uncommented(fixed.strip())}'"
        if several:
            named = lookalike_names(characters, unseen=True)
            plural = what.replace("space", "spaces")  # no ':' or spaces
            return f"{named} here are {plural} to YAML; {fix}", where
        unseen = ", which cannot be seen," if characters[0] in ZERO_WIDTH else ""
        return f"{lookalike_names(characters)} here{unseen} is {what} to YAML; {fix}", where
    return None


# A line that starts with a key: 'stroke:' followed by a space, or ending the line.
_KEY_LINE = re.compile(r"\s*(?:- +)?[^\s#:'\"\[{][^#:]*:(?:\s|$)")
# A key as motor files write them ('stroke', 'max_frequency'); what was written for its
# ': ' -- a space ('stroke 25 um'), a ':' misplaced or doubled ('stroke :25 um',
# 'stroke::25 um'), the '=', ':=' or ';' of other formats ('stroke = 25 um'); and its value.
_KEY_SEPARATED = re.compile(r"([A-Za-z_][A-Za-z0-9_-]*)(?:(\s*(?::*=+|::+|:|;)\s*|\s+)(\S.*)?)?")
# A line whose first ':' has no space after it: 'stroke:25 um' (not 'stroke::25 um' nor
# 'stroke:=25 um', a separator miswritten, which _KEY_SEPARATED reads).
_KEY_UNSPACED = re.compile(r"(\s*)([^\s#:'\"\[{][^#:\s]*):([^\s:=].*)")


def _explained(
    problem: str, context: str | None, mark: Any, start: Any, lines: list[str]
) -> tuple[str, tuple[int, int]] | None:
    """The syntax errors a hand-written motor file is most often refused for, said in its
    terms with the fix, and the line and column (1-based) to point at: the ':' of a value
    read on from the line above, a list or quote not closed, a line indented to no level
    above it. None for the others, which are said in the parser's words (as are all of
    them, should ruamel reword its messages)."""
    line = _line(lines, mark.line)
    here = (mark.line + 1, mark.column + 1)
    if problem.startswith("did not find expected ',' or ") and start is not None:
        return _flow_not_ended(problem[-2], line, mark, start, lines)
    if context == "while scanning a quoted scalar" and start is not None:
        quote = _line(lines, start.line)[start.column : start.column + 1] or '"'
        return (
            f"the value quoted with {quote} here is not closed; end it with {quote}",
            (start.line + 1, start.column + 1),
        )
    if problem.startswith("mapping values are not allowed"):
        return _colon_in_value(line, mark, lines)
    if problem == "did not find expected key" and context == "while parsing a block mapping":
        return _no_key_here(line, mark, lines)
    if problem == "block sequence entries are not allowed in this context":
        return _item_on_key_line(line, mark)
    if problem == "could not find expected ':'" and start is not None:
        return _key_without_colon(_line(lines, start.line), start.line, start.column)
    if problem == "did not find expected <document start>":
        # the file began as one text ('name x # comment'), which a key cannot follow
        above = _content_above(lines, mark.line)
        if above is None:
            return None
        return _key_without_colon(lines[above], above, _key_column(lines[above]))
    if problem == "found unexpected ':'" and context == "while scanning a plain scalar":
        return _flow_key_unspaced(line, mark)
    if problem == "found character that cannot start any token":
        return _reserved_first(line, mark)
    if problem == "did not find expected '-' indicator" and start is not None:
        return (
            f"this line, within the list begun at line {start.line + 1}, is no item of it; "
            "start it with '- ' as the items are, or indent it as the keys of the item above",
            here,
        )
    return None


def _flow_not_ended(
    closing: str, line: str, mark: Any, start: Any, lines: list[str]
) -> tuple[str, tuple[int, int]]:
    """A flow list or mapping ('[', '{') not closed, or lacking a ',' between items."""
    opening, kind = ("[", "list") if closing == "]" else ("{", "mapping")
    opener = _line(lines, start.line)
    if start.line != mark.line and (  # read on to a key of the file, or to its end
        not line.strip() or (_KEY_LINE.match(line) and _indent(line) <= _indent(opener))
    ):
        return (
            f"the {kind} begun with '{opening}' here is not closed; end it with "
            f"'{closing}', or quote the value if the '{opening}' is part of its text",
            (start.line + 1, start.column + 1),
        )
    begun = f"line {start.line + 1}, " if start.line != mark.line else ""
    return (
        f"a ',' or '{closing}' is missing here, in the {kind} begun with '{opening}' at "
        f"{begun}column {start.column + 1}; separate its items with ', '",
        (mark.line + 1, mark.column + 1),
    )


def _flow_key_unspaced(line: str, mark: Any) -> tuple[str, tuple[int, int]] | None:
    """A key of a flow mapping with no space after its ':' ('{dynamic:0.16}', as JSON
    writes it), where the ':' ends no plain text."""
    before = line[: mark.column]
    # the name just before the ':', taken from its end: a regex search anchored at the end
    # tries each start in a run of letters, in time the square of the run's length
    key = before[len(before.rstrip(_NAME_CHARACTERS)) :].lstrip("0123456789-")
    value = re.match(r"[^,\]}#]*", line[mark.column + 1 :])
    if not key or value is None or not value[0].strip():
        return None
    return (
        f"a key needs a space after its ':'; write '{key}: {value[0].strip()}'",
        (mark.line + 1, len(before) - len(key) + 1),
    )


# The characters of a key as motor files write them; a digit or '-' cannot start one.
_NAME_CHARACTERS = string.ascii_letters + "_0123456789-"


def _no_key_here(line: str, mark: Any, lines: list[str]) -> tuple[str, tuple[int, int]] | None:
    """Where a block mapping expects a key: a list item, more text after a quoted or
    bracketed value, or a line indented deeper than a key with a value, or to no level."""
    here = (mark.line + 1, mark.column + 1)
    indent = _indent(line)
    text = line[mark.column :]
    if mark.column == indent and (text.startswith("- ") or text.rstrip() == "-"):
        return (
            "a list item where a key is expected; a motor file holds no lists: remove the '-'",
            here,
        )
    if mark.column > indent:  # more on the line after a quoted or bracketed value
        return _after_value(line, mark)
    above = _content_above(lines, mark.line)
    if above is not None and indent > _key_column(lines[above]) and _KEY_LINE.match(lines[above]):
        return (  # a comment ended the value above: 'contact_force: 2 N  # F_Mfriction:'
            f"this line is indented deeper than the key of line {above + 1}, which has a "
            f"value, not keys under it; indent it as that key",
            (mark.line + 1, indent + 1),
        )
    if above is not None and _indent(lines[above]) == indent and not _KEY_LINE.match(lines[above]):
        # 'friction:' / '  dynamic=0.16  # mu_d' / '  static: 0.176': the line above, a
        # key without its ': ', was read as the value of the section, which this line
        # cannot follow; its indentation is not what is wrong
        explained = _key_without_colon(lines[above], above, indent)
        if explained is not None:
            return explained
    levels = _key_indents(lines[: mark.line])
    if levels and indent not in levels:
        shown = " or ".join(map(str, levels))
        spaces = "1 space" if indent == 1 else f"{indent} spaces"
        return (
            f"this line is indented by {spaces}, as no key above it is (they are "
            f"indented by {shown}); indent it as the other keys of its mapping",
            here,
        )
    return None


def _after_value(line: str, mark: Any) -> tuple[str, tuple[int, int]] | None:
    """More text on the line after a value's closing quote or bracket."""
    here = (mark.line + 1, mark.column + 1)
    end = line[: mark.column].rstrip()[-1:]
    key, _, value = line.strip().partition(": ")
    value = _uncommented(value)
    if end in ("'", '"'):
        if len(value) > 2 and value[0] == end == value[-1]:  # 'it's': its ' ends it
            inner = value[1:-1]
            if end == "'":
                fixed, how = inner.replace("'", "''"), "twice"
            else:
                fixed, how = re.sub(r'(?<!\\)"', r'\\"', inner), '\\"'
            return (
                f"a {end} within a value quoted with {end} ends it; write it {how}: "
                f"write '{key}: {end}{fixed}{end}'",
                here,
            )
        return f"more text after the value's closing {end}; write it within the quotes", here
    if end not in ("]", "}"):
        return None
    quoted = _double_quoted(value)
    example = f": write '{key}: {quoted}'" if quoted else ""
    return f"more text after the closing {end}; quote the whole value{example}", here


def _item_on_key_line(line: str, mark: Any) -> tuple[str, tuple[int, int]]:
    """A list item begun on the line of its key ('slip_slip_kappa: - 2.0')."""
    here = (mark.line + 1, mark.column + 1)
    key = line[: mark.column].strip().rstrip(":")
    item = _uncommented(line[mark.column + 1 :]).strip()
    said = "a list item ('- ') cannot start on the line of its key, and a motor file holds no lists"
    if not key or not item:
        return f"{said}; remove the '-'", here
    if ": " in item or item.endswith(":"):  # 'friction: - dynamic: 0.16'
        return f"{said}; write '{item}' on a line of its own below '{key}:', indented", here
    if item[:1].isdigit() or item[:1] == ".":  # 'orientation: - 30 deg'
        return (
            f"{said}; write '{key}: {item}', or '{key}: -{item}' for a negative number "
            "(no space after its '-')",
            here,
        )
    return f"{said}; write '{key}: {item}'", here


def _key_without_colon(opener: str, number: int, column: int) -> tuple[str, tuple[int, int]] | None:
    """A key without its ': ' ('stroke 25 um'), or with no space after it ('stroke:25 um'),
    on line ``number`` from ``column`` (both 0-based)."""
    at = (number + 1, column + 1)
    unspaced = _KEY_UNSPACED.fullmatch(_uncommented(opener))
    if unspaced is not None:  # 'stroke:25 um', read as one piece of text
        return f"a key needs a space after its ':'; write '{unspaced[2]}: {unspaced[3]}'", at
    found = _KEY_SEPARATED.fullmatch(opener[column:])
    if found is None:  # no key before ('!stroke: 25', '|#')
        return None
    fix = _key_fix(found)
    if found[2] is not None and found[2].strip():  # 'stroke :25 um', 'stroke = 25 um'
        return f"a key is followed by ': ', not '{found[2].rstrip()}'{fix}", at
    return f"this line has no ': ' after its key{fix}", at


def _key_fix(found: re.Match[str]) -> str:
    """The fix a message names for a :data:`_KEY_SEPARATED` match: "; write 'stroke: 25 um'",
    or '' where the key has no value. Look-alikes of spaces and ':' that start the value
    ('stroke \uff1a25 um') are left out of it, as of the line a look-alike breaks."""
    if found[3] is None:
        return ""
    lookalikes = _LOOKALIKE_RUN.match(found[3])  # 'stroke \u200b25 um': left out
    value = found[3][lookalikes.end() if lookalikes else 0 :]
    return f"; write '{found[1]}: {value.rstrip()}'"


def _reserved_first(line: str, mark: Any) -> tuple[str, tuple[int, int]] | None:
    """A key or value that starts with a character YAML reserves ('@', '`', '%')."""
    here = (mark.line + 1, mark.column + 1)
    character = line[mark.column : mark.column + 1]
    if character not in ("@", "`", "%"):
        return None
    before = line[: mark.column].strip()
    if not before:  # where a key starts
        return f"'{character}' cannot start a key, as YAML reserves it; remove it", here
    text = _uncommented(line[mark.column :])
    flow = "[" in before or "{" in before  # the item only, up to its ',' or end
    if flow:
        text = re.split(r",|\]|\}|: ", text, maxsplit=1)[0].rstrip()
    quoted = _double_quoted(text)
    if before.endswith(":"):
        example = ""
        if quoted is not None:
            example = f": write '{quoted}'" if flow else f": write '{before} {quoted}'"
        return (
            f"a value cannot start with '{character}', which YAML reserves; quote it{example}",
            here,
        )
    if flow and before.endswith(("[", "{", ",")):
        example = f": write '{quoted}'" if quoted else ""
        return (
            f"'{character}' cannot start a key or value, as YAML reserves it; quote it{example}",
            here,
        )
    return None


def _colon_in_value(line: str, mark: Any, lines: list[str]) -> tuple[str, tuple[int, int]] | None:
    """For a ':' and a space that YAML finds within a value: a second one on a line
    ('name: a: b'), or the key of a line read as part of the value above it (a key of that
    line without its ': ', or this line indented deeper than that one)."""
    here = (mark.line + 1, mark.column + 1)
    key, colon, value = line.strip().partition(": ")
    value = _uncommented(value)
    if colon and (": " in value or value.endswith(":")):
        quoted = _double_quoted(value)
        example = f": write '{key}: {quoted}'" if quoted else ""
        return f"a ': ' within a value; quote the value{example}", here
    above = _content_above(lines, mark.line)
    if above is None:
        return None
    previous = lines[above]
    if previous.lstrip()[:1] in ("'", '"', "[", "{"):  # a quoted key, a flow collection
        return None
    where = (above + 1, _key_column(previous) + 1)
    unspaced = _KEY_UNSPACED.fullmatch(previous.rstrip())
    if unspaced is not None:
        fix = f"{unspaced[2]}: {unspaced[3]}"
        return (
            f"a key needs a space after its ':', or this line and the next are read as one "
            f"value; write '{fix}'",
            where,
        )
    if not _KEY_LINE.match(previous):
        owner = _continued(lines, above)
        if owner is not None:  # 'description: a long' / '  text that' / '  goes on: x'
            return (
                f"a ': ' within the value of line {owner + 1}, which runs on to this line; "
                "quote the value",
                here,
            )
        found = _KEY_SEPARATED.fullmatch(previous[where[1] - 1 :])  # not 'name?' of 'name? x'
        fix = _key_fix(found) if found is not None else ""
        if found is not None and found[2] is not None and found[2].strip():  # 'stroke = 25 um'
            return (
                f"a key is followed by ': ', not '{found[2].rstrip()}', or the next line is "
                f"read as part of this one{fix}",
                where,
            )
        return (
            f"this line has no ': ' after its key, and the next is read as part of it{fix}",
            where,
        )
    indent = _indent(line)
    if indent > where[1] - 1:
        return (
            f"this line is indented deeper than the key of line {above + 1}, which has a "
            "value, and is read as part of that value; indent it as that key, or quote the "
            "value if this line continues it",
            (mark.line + 1, indent + 1),
        )
    return None


def _continued(lines: list[str], number: int) -> int | None:
    """The line (0-based) of the key whose value line ``number`` continues: the nearest
    key above it, past other lines that continue the value, where that key is less
    indented and has a value on its own line; None where there is none."""
    indent = _indent(lines[number])
    above = _content_above(lines, number)
    while above is not None:
        found = _KEY_LINE.match(lines[above])
        if found is not None:
            value = lines[above][found.end() :].strip()
            has_value = value[:1] not in ("", "#")
            return above if has_value and _key_column(lines[above]) < indent else None
        above = _content_above(lines, above)
    return None


def _uncommented(text: str) -> str:
    """``text`` without the comment after it ('25 um  # x_R' -> '25 um')."""
    return text.split(" #", 1)[0].rstrip()


def _double_quoted(value: str) -> str | None:
    """``value`` in double quotes, as a fix writes it: its '\\' doubled, as in double
    quotes a backslash starts an escape ('"C:\\motors"' is refused, '"a\\tb"' holds a
    tab); None where it holds a '"'."""
    return None if '"' in value else '"' + value.replace("\\", "\\\\") + '"'


def _line(lines: list[str], number: int) -> str:
    """Line ``number`` (0-based) of ``lines``; '' past the last (the end of the file)."""
    return lines[number] if 0 <= number < len(lines) else ""


def _content_above(lines: list[str], number: int) -> int | None:
    """The line (0-based) nearest above line ``number`` that is neither blank nor a
    comment; None where there is none."""
    for above in range(min(number, len(lines)) - 1, -1, -1):
        if lines[above].strip()[:1] not in ("", "#"):
            return above
    return None


def _indent(line: str) -> int:
    return len(line) - len(line.lstrip(" "))


def _key_column(line: str) -> int:
    """The column (0-based) where the key of ``line`` starts: after its indentation and
    the '- ' of a list item."""
    found = re.match(r"(?: *- +)* *", line)
    return found.end() if found else 0


def _key_indents(lines: list[str]) -> list[int]:
    """The indentations of the keys in ``lines``, smallest first: of a list item's key,
    that of its '- ' too."""
    keys = [text for text in lines if _KEY_LINE.match(text)]
    return sorted({_indent(text) for text in keys} | {_key_column(text) for text in keys})
