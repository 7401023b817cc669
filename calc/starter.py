"""Starter motor files, as `inertia new` writes them: commented, and passing `inertia check`.

The file is ``templates/motor.yaml.j2`` with the motor's name filled in. Its first line
points editors at the schema (``# yaml-language-server: $schema=...``): at the nearest
``schema/motor.schema.json`` in the file's folder or above it, or at a reference given.
"""

from __future__ import annotations

import json
import os
import re
import shlex
from pathlib import Path

from calc.errors import InputError, Problem, describe, escaped_byte, one_line
from calc.files import MOTOR_SUFFIXES, file_in_the_way, is_folder
from calc.motorfile import parse_motor
from calc.schema import STORED

MAX_SLUG = 64
# in UTF-8, as many bytes as 64 Chinese characters: '<stem>.yaml' and the file it is
# written through, '.<stem>.yaml.<8 random>.tmp', within the 255 bytes of a file name
# (ext4, XFS, Btrfs); 64 letters of four bytes each ('𝐀', CJK Extension B) went beyond
MAX_SLUG_BYTES = 3 * MAX_SLUG
# A name that YAML reads back as the same text without quotes: starts with a letter,
# holds no ':', '#', quotes or brackets that YAML gives a meaning; not true/false/null.
_PLAIN = re.compile(r"[^\W\d_][\w .,()/+-]*", re.UNICODE)
_RESERVED = {"true", "false", "null"}
_UNPRINTABLE = re.compile(r"[\x80-\x9f\u2028\u2029\ufffe\uffff]")


def yaml_text(text: str) -> str:
    """``text`` as a YAML scalar: plain where that reads back the same, else quoted.

    Examples
    --------
    >>> yaml_text("Lab stage"), yaml_text("2013"), yaml_text("a: b"), yaml_text("null")
    ('Lab stage', '"2013"', '"a: b"', '"null"')
    """
    plain = _PLAIN.fullmatch(text) and text == text.strip() and text.lower() not in _RESERVED
    if plain:
        return text
    # JSON's escapes are YAML's; YAML also breaks lines at NEL, LS, PS and refuses C1 controls
    quoted = json.dumps(text, ensure_ascii=False)
    return _UNPRINTABLE.sub(lambda found: f"\\u{ord(found.group()):04x}", quoted)


def file_stem(name: str) -> str:
    """The file name a motor name gives, without '.yaml': 'Lab stage #2' -> 'lab-stage-2'.

    Empty where the name has no letter or digit to make one of. At most MAX_SLUG
    characters and MAX_SLUG_BYTES bytes of UTF-8, cut between characters.
    """
    stem = re.sub(r"\W+", "-", name.casefold()).strip("-_")[:MAX_SLUG]
    return stem.encode()[:MAX_SLUG_BYTES].decode(errors="ignore").rstrip("-_")


def _checkable(path: Path, name: str) -> str:
    """``path`` named as `inertia check` of its folder would read it: without the spaces
    and dots after its .yaml (`-o 'lab.yaml '`, `-o lab.yaml.`), with .yaml added where
    it has none (`-o motors/lab`), without the dots it starts with (`-o .lab.yaml`), and
    after the motor ``name`` where nothing else is left (`-o .yaml`, `-o ...`). The
    first two were told to give 'lab.yaml .yaml' and lab.yaml..yaml, and `-o .lab` and
    `-o ...` to give .lab.yaml and ....yaml, which start with a dot and were refused."""
    trimmed = path.name.rstrip(TRAILING)
    if not trimmed.lower().endswith(MOTOR_SUFFIXES):
        trimmed += ".yaml"
    stem, _, suffix = trimmed.rpartition(".")
    return str(path.with_name(f"{stem.lstrip('.') or file_stem(name) or 'motor'}.{suffix}"))


TRAILING = ". \t"
"""What may follow a name's .yaml unseen: dots, spaces and tabs."""


def _unchecked(path: Path) -> str | None:
    """Why `inertia check` of its folder would pass over the file ``path``: its name does
    not end in .yaml or .yml (-o motors/lab), or starts with a dot (-o motors/.lab.yaml,
    hidden); None where the check would read it."""
    if not path.name.lower().endswith(MOTOR_SUFFIXES):
        return "does not end in .yaml or .yml"
    if path.name.startswith("."):
        return "starts with a dot"
    return None


def schema_reference(folder: Path) -> str | None:
    """The relative path from ``folder`` to the nearest schema/motor.schema.json, or None.

    ``folder`` is taken as it is named, its links not followed: an editor resolves the
    first line's '..' from the folder it opened the file in (``motors/``, a link to a
    shared folder, is still in the project, beside its ``schema/``)."""
    start = _as_named(folder)
    for candidate in (start, *start.parents):
        if os.path.isfile(candidate / STORED):  # False where it cannot be read, too
            return Path(os.path.relpath(candidate / STORED, start)).as_posix()
    return None


def _as_named(folder: Path) -> Path:
    """``folder`` absolute, without following links: a relative one from the shell's
    current folder ($PWD, which keeps the links it was reached through) where that is the
    current folder, else from the system's."""
    base = os.getcwd()
    shell = os.environ.get("PWD", "")
    try:
        if os.path.isabs(shell) and os.path.samefile(shell, base):
            base = shell
    except OSError:  # $PWD is gone
        pass
    return Path(os.path.normpath(os.path.join(base, folder)))


def check_command(file: str) -> str:
    """The command that checks ``file``, as it can be pasted into a shell whatever the
    name: quoted where it holds a space or a quote, and with './' where it starts with a
    '-', which the check would take for an option. A name that holds what no message
    line can (a line break, a control character, a byte that is no UTF-8: see
    :func:`calc.errors.one_line`) is written with escapes, as ``$'...'`` of bash and
    zsh, so that the command stays one line and still names the file.

    Examples
    --------
    >>> check_command("my motors/lab-stage.yaml"), check_command("-x.yaml")
    ("inertia check 'my motors/lab-stage.yaml'", 'inertia check ./-x.yaml')
    >>> print(check_command("a\\nb's.yaml"))
    inertia check $'a\\nb\\'s.yaml'
    """
    return f"inertia check {shell_word(f'./{file}' if file.startswith('-') else file)}"


def shell_word(text: str) -> str:
    """``text`` as a shell takes it for one word, in one line: quoted where it holds a
    space or a quote, written with escapes as ``$'...'`` where it holds what no message
    line can (see :func:`check_command`)."""
    if one_line(text) == text:
        return shlex.quote(text)
    return f"$'{''.join(map(_ansi_c, text))}'"


def _ansi_c(char: str) -> str:
    """``char`` within ``$'...'``: as it is where a message line can hold it, else its
    escape (a byte that is no UTF-8, read by Python as a lone surrogate, as that byte)."""
    if char in "'\\":
        return "\\" + char
    if one_line(char) == char:
        return char
    byte = escaped_byte(char)
    if byte is not None:  # surrogateescape: the byte itself
        return f"\\x{byte:02x}"
    code = ord(char)
    # '\\n', '\\x1b' as in messages; '\\u0085', as '\\x85' would be a byte to bash
    return repr(char)[1:-1] if code < 0x80 else f"\\u{code:04x}"


def starter_text(name: str, *, schema: str | None, file: str) -> str:
    """The starter file of a motor called ``name``; an InputError (field NAME) when the
    name is not one a motor file can have."""
    from calc.templating import render

    if schema is not None and (not schema.strip() or one_line(schema) != schema):
        raise InputError.single("must be one line: a path or URL of the schema", field="--schema")
    if schema is not None and any(char.isspace() for char in schema):  # the editor stops there
        raise InputError.single(
            f"{describe(schema)} holds a space, where an editor ends the path of the first "
            "line; give a path without spaces, or a file: URL with %20 for each",
            field="--schema",
        )
    try:
        name.encode("utf-8")
    except UnicodeEncodeError:  # bytes of the command line that are not UTF-8
        raise InputError.single(
            "holds bytes that are not UTF-8 (shown as \ufffd); write the name in UTF-8",
            field="NAME",
        ) from None
    if name.strip().lower().endswith((".yaml", ".yml")):  # `inertia new lab.yaml`
        given = name.strip()
        stem = Path(given).stem
        example = shlex.quote(stem if not stem.startswith(".") else "Lab stage")
        raise InputError.single(
            f"{describe(given)} is a file name, but NAME is the motor's name; name the file with "
            f"-o, e.g. inertia new {example} -o {shlex.quote(given)}",
            field="NAME",
        )
    if not name.strip():  # the file's message would give the example of a file's line
        raise InputError.single(
            "must not be blank; give the motor's name, e.g. inertia new 'Lab stage'",
            field="NAME",
        )
    command = check_command(file)  # the file's comment says it, to be pasted, as the message
    text = render("motor.yaml.j2", name=yaml_text(name), schema=schema, check=command)
    try:
        parse_motor(text, "<new>")
    except InputError as exc:
        if all(p.field == "name" for p in exc.problems):
            raise InputError(Problem(p.message, field="NAME") for p in exc.problems) from None
        raise  # anything else is a bug of the template
    return text


def write_starter(
    name: str, output: str | None = None, *, force: bool = False, schema: str | None = None
) -> Path:
    """Write the starter file of ``name``; return its path.

    ``output`` is the file to write or a directory to write ``<name>.yaml`` into; by
    default ``<name>.yaml`` in the current directory. An existing file is overwritten
    only with ``force``.
    """
    starter_text(name, schema=None, file="")  # refuses a name no motor file can have
    try:
        return _write_starter(name, output, force=force, schema=schema)
    except OSError as exc:  # a folder on the way one may not enter, a name too long
        where = exc.filename if exc.filename is not None else output
        raise InputError.single(
            f"cannot write {describe(str(where))}: {exc.strerror}", field="-o"
        ) from None


def _write_starter(name: str, output: str | None, *, force: bool, schema: str | None) -> Path:
    path = Path(output) if output is not None else None
    if output is not None and output.endswith(("/", os.sep)) and not is_folder(output):
        blocking = file_in_the_way(output.rstrip("/" + os.sep))
        if blocking is not None:
            raise InputError.single(
                f"{blocking}; give -o a folder or a file name",
                field="-o",
            )
        raise InputError.single(
            f"there is no folder '{output}'; create it first, or give -o a file name",
            field="-o",
        )
    if path is None or is_folder(path):
        stem = file_stem(name)
        if not stem:
            raise InputError.single(
                f"{describe(name)} makes no file name; name the file with -o FILE", field="NAME"
            )
        path = (path or Path()) / f"{stem}.yaml"
    shown = str(path)
    # said as for 'newdir/' above, not as the OS's 'No such file or directory'
    if not is_folder(path.parent):
        blocking = file_in_the_way(path.parent)
        if blocking is not None:
            raise InputError.single(
                f"{blocking}; give -o a file in a folder",
                field="-o",
            )
        raise InputError.single(
            f"there is no folder '{path.parent}'; create it first, or give -o a file in a "
            "folder that exists",
            field="-o",
        )
    if schema is None:
        schema = schema_reference(path.parent)
    text = starter_text(name, schema=schema, file=shown)
    if is_folder(path):
        raise InputError.single("is a directory; choose -o FILE", file=shown)
    if path.exists() and not path.is_file():  # --force would put a file in its place
        raise InputError.single(
            "is not a regular file (a device, a pipe, a socket); choose -o FILE, "
            "or -o - for stdout",
            file=shown,
        )
    unchecked = _unchecked(path)
    if unchecked is not None:
        raise InputError.single(
            f"'{shown}' {unchecked}, so that `inertia check` of its folder would pass it "
            f"over; give -o {shell_word(_checkable(path, name))}",
            field="-o",
        )
    exists = InputError.single("exists; overwrite it with --force, or choose -o FILE", file=shown)
    if os.path.lexists(path) and not force:
        raise exists
    from calc.files import write_atomic, write_new

    target = os.path.realpath(path)  # a link is kept, and the file it leads to written
    try:  # a file replaced is the old one or the new one, never a part (a full disk)
        if force:
            write_atomic(target, text.encode("utf-8"))
        else:  # nor one made since the look above, by another writer
            write_new(target, text.encode("utf-8"))
    except FileExistsError:
        raise exists from None
    except OSError as exc:
        what = f" {describe(target)}, the file it links to" if os.path.islink(path) else ""
        raise InputError.single(
            f"cannot write{what}: {exc.strerror}; not written", file=shown
        ) from None
    return path
