"""Loading motor files: YAML in, a validated :class:`~calc.motor.Motor` out, or every
problem at once as ``FILE:LINE:COL: field.path: message``.
"""

from __future__ import annotations

import difflib
import functools
import hashlib
import os
import re
import types
import typing
import unicodedata
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ValidationError
from pydantic_core import ErrorDetails

from calc.errors import (
    BIDI_CONTROLS,
    InputError,
    Problem,
    character_name,
    describe,
    one_line,
    shortened,
)
from calc.modes import rounded_out
from calc.motor import Friction, Motor, Number, Quantity, Requirements, Source, given_instead
from calc.units import no_unit
from calc.yamlfile import (
    CORE_NUMBER,
    ZERO_WIDTH,
    Path_,
    YamlDocument,
    decode,
    dotted,
    encode,
    leading_lookalikes,
    lone_surrogate,
    lookalike,
    lookalike_names,
    lookalikes_read_as,
    parse_document,
    read_bytes,
    without_lookalikes,
)

# Names a user may reach for, from the paper's symbols, and where the value goes instead.
HINTS = {
    "mu_d": "friction.dynamic", "mu_0": "friction.static", "mu_s": "friction.static",
    "x_r_max": "stroke", "x_rmax": "stroke", "gamma": "orientation", "angle": "orientation",
    "f_m": "contact_force", "m_s": "slider_mass", "m_r": "rod_mass", "g": "gravity",
    "kappa": "drive.stick_slip_kappa or drive.slip_slip_kappa", "mass": "slider_mass",
}  # fmt: skip


# A key that holds a known key and a value, with other than ': ' between them: in a flow
# mapping ('{dynamic 0.16}', '{dynamic=0.16}') what YAML reads as one key.
_KEY_RUN_ON = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)(\s*(?:=+|;)\s*|\s+)(\S.*)")

# Words of a key that another word in the file's keys names: requirements.min_speed
_SYNONYMS = (("speed", "velocity"),)


def load_motor(
    path: str | os.PathLike[str], *, shown: str | os.PathLike[str] | None = None
) -> Motor:
    """Read, parse and validate a motor file.

    Parameters
    ----------
    path : str or os.PathLike
        The YAML file.
    shown : str or os.PathLike, optional
        The name messages use for the file; default: ``path`` as given.

    Returns
    -------
    Motor
        Its ``source`` tells the file, its SHA-256 and the position of each key.

    Raises
    ------
    InputError
        With one :class:`~calc.errors.Problem` per thing wrong in the file; for an empty
        ``path``, one that says so.
    """
    if not isinstance(path, (str, os.PathLike)) or isinstance(os.fspath(path), bytes):
        raise TypeError(f"path: expected a motor file's path, not {_what_to_give(path)}")
    if not os.fspath(path):  # Path('') is '.', which was told ": is a directory"
        raise InputError.single("is empty; give a motor file's path", field="path")
    name = _shown_name(str(path) if shown is None else shown)
    data = read_bytes(Path(path), name)
    return _validated(parse_document(decode(data, name), name), data)


def _what_to_give(path: object) -> str:
    """What ``path``, given to :func:`load_motor` as no path, is, and what to give."""
    given = type(path).__name__
    if isinstance(path, (bytes, os.PathLike)):  # a path of bytes
        return f"{given}; give os.fsdecode(path)"
    if hasattr(path, "read"):
        return f"an open file ({given}); give its path, or its text to calc.parse_motor(f.read())"
    return f"{given}; give a str or a pathlib.Path"


def parse_motor(text: str, shown: str | os.PathLike[str] = "<motor>") -> Motor:
    """Validate a motor definition given as YAML text; see :func:`load_motor`. A TypeError
    for ``text`` that is no str (bytes, a dict, a path object), which says what to give.
    ``shown`` names the text in messages: a str, or a path (the file it was read from)."""
    if not isinstance(text, str):
        given = type(text).__name__
        hint = (
            "decode it first (data.decode('utf-8')), or read a file with calc.load_motor"
            if isinstance(text, (bytes, bytearray))
            else "read a file with calc.load_motor"
        )
        raise TypeError(f"text: expected a motor file's YAML as a str, not {given}; {hint}")
    name = _shown_name(shown)
    data = encode(text, name)
    return _validated(parse_document(text, name), data)


def _shown_name(shown: object) -> str:
    """``shown``, the name messages give a motor's text or file, as one line: a str, or a
    path (the file it was read from); a TypeError that says what to give for anything
    else (one_line's was "'int' object has no attribute 'encode'")."""
    if isinstance(shown, os.PathLike):
        shown = os.fsdecode(shown)
    if not isinstance(shown, str):
        raise TypeError(
            "shown: expected the name of the text in messages, a str, not "
            f"{given_instead(shown)}; such as 'lab.yaml'"
        )
    return one_line(shown)


def _validated(document: YamlDocument, data: bytes) -> Motor:
    read = document.problems  # of the YAML itself, where the rest could be read
    try:
        motor = Motor.model_validate(document.data)
    except ValidationError as exc:
        errors = _with_section_checks(exc, document.data)
        found = [_problem(error, document) for error in errors if not _merged(error, document)]
        # an alias or a number too large was read as no value: said once, not twice
        problems = [*read, *(p for p in found if not _under(p.field, document.unread))]
    else:
        if read:
            problems = list(read)
        else:
            motor._source = Source(document.file, hashlib.sha256(data).hexdigest(), document)
            return motor
    raise InputError(sorted(problems, key=lambda p: (p.line or 0, p.column or 0))) from None


# The sections whose values are checked against each other once each is valid (mu_0 >=
# mu_d, min_step <= max_step), which pydantic checks only where every value of the
# section is valid.
_CHECKED_SECTIONS: dict[tuple[str, ...], type[BaseModel]] = {
    ("friction",): Friction,
    ("requirements",): Requirements,
}


def _with_section_checks(exc: ValidationError, data: object) -> list[ErrorDetails]:
    """The errors of ``exc``, and after them the checks of a section between its values,
    of the values that are valid, where another value of the section (or an unknown key in
    it) is not, so that they are said with it rather than only once it is mended:
    'friction.colour: unknown key' and 'mu_0 = 0.1 is below mu_d = 0.16' at once."""
    errors = exc.errors()
    found: list[ErrorDetails] = list(errors)
    for loc, model in _CHECKED_SECTIONS.items():
        section = data
        for key in loc:
            section = section.get(key) if isinstance(section, dict) else None
        if not isinstance(section, dict):
            continue
        failed = {
            e["loc"][len(loc)]
            for e in errors
            if e["loc"][: len(loc)] == loc and len(e["loc"]) > len(loc)
        }
        if not failed:
            continue  # every value valid: pydantic checked them, or a check failed at loc
        valid = {key: value for key, value in section.items() if key not in failed}
        try:
            model.model_validate(valid)
        except ValidationError as checked:
            found += [
                {**e, "loc": (*loc, *e["loc"])} for e in checked.errors() if e["type"] == "motor"
            ]
    return found


def _merged(error: ErrorDetails, document: YamlDocument) -> bool:
    """Whether ``error`` is a key missing that a refused '<<' merge key would supply: a
    consequence of the merge, which is said."""
    return error["type"] == "missing" and dotted(tuple(error["loc"])) in document.merged


def _under(field: str | None, fields: set[str]) -> bool:
    """Whether ``field`` is one of ``fields`` or lies inside one ('drive.signal.type' in
    'drive', 'points[2]' in 'points')."""
    return field is not None and any(
        field == f or field.startswith((f + ".", f + "[")) for f in fields
    )


def validated_variant(data: dict[str, Any]) -> Motor:
    """A motor from fields given in Python (:meth:`Motor.replace`); an InputError that
    names the fields, with the messages of a motor file but no place in one."""
    try:
        return Motor.model_validate(data)
    except ValidationError as exc:
        document = YamlDocument(data, "")
        problems = [_problem(error, document) for error in _with_section_checks(exc, data)]
        raise InputError([Problem(p.message, field=p.field) for p in problems]) from None


def _rounded(written: str, value: float, nearest: str) -> bool:
    """Whether the number ``written`` is taken as written but refused as the float
    ``value`` it was read as: beyond it toward ``nearest``, the float beside it that is
    taken ('1.00000000000000001' is 1, no kappa > 1; '0.1e-11' is the 1e-12 of a rule,
    and '0.99999999999999999' is out of range as written too)."""
    try:
        return rounded_out(written, float(value), float(nearest))
    except (TypeError, ValueError):  # not a number as written
        return False


def _problem(error: ErrorDetails, document: YamlDocument) -> Problem:
    path: Path_ = tuple(error["loc"])
    context = error.get("ctx") or {}
    kind = error["type"]
    if kind == "motor":
        if "field" in context:
            path = (*path, *context["field"].split("."))
        if "no_unit" in context and path in document.numbers:
            written = document.numbers[path]
            units = context.get("units", "").split()
            told = no_unit(
                error["input"], context["no_unit"], written, context.get("beyond", ""), units
            )
            return document.problem(path, told)
        if "number" in context and path in document.numbers:
            written = document.numbers[path]
            template = context["number"]
            if "rounded" in context and _rounded(written, error["input"], context["nearest"]):
                template = context["rounded"]
            return document.problem(path, template.replace("{number}", shortened(written)))
        if context.get("comment") and path in document.commentable:
            return document.problem(path, context["comment"])
        unseen = _unseen_in_value(error["input"])
        return document.problem(path, unseen or context["reason"])
    if kind == "missing":
        example = _example(path)
        return document.problem(
            path, f"required; add it, e.g. '{path[-1]}: {example}'" if example else "required",
            key=True,
        )  # fmt: skip
    if kind == "extra_forbidden":
        return document.problem(path, _unknown_key(path), key=True)
    value = error.get("input")
    number = document.numbers.get(path)
    described = f"the number {shortened(number)}" if number else describe(value)  # 1e3
    if kind in ("model_type", "model_attributes_type", "dict_type"):
        fields = ", ".join(_fields_at(path))
        return document.problem(path, f"must be a mapping with keys {fields}, not {described}")
    if kind == "string_type":
        fix = "; quote it" if isinstance(value, (int, float)) else _for_example(path, value)
        return document.problem(path, f"must be text, not {described}{fix}")
    if kind == "string_unicode":  # Motor.replace(name=...): a file's text holds none
        found = next(char for char in value if "\ud800" <= char <= "\udfff")
        return document.problem(path, lone_surrogate(found))
    if kind in ("string_too_short", "string_pattern_mismatch"):
        return document.problem(path, _not_one_line(value) + _for_example(path, value))
    if kind == "string_too_long":
        limit = context.get("max_length")
        return document.problem(path, f"is longer than {limit} characters; shorten it to {limit}")
    if kind in ("enum", "literal_error"):
        expected = str(context.get("expected", "")).replace("'", "")
        choices = expected.replace(" or ", ", ").split(", ")
        hint = _choice_hint(value, choices)
        return document.problem(path, f"{described} is not one of {expected}{hint}")
    return document.problem(path, error["msg"])


def _unseen_in_value(value: object) -> str | None:
    """For a refused value that holds a character one cannot see ('\u200b25 um'), or that
    would be a number but for the no-break spaces before it: what they are, and the fix;
    else None. (A no-break space before a quantity, or within one, is read as a space.)"""
    if not isinstance(value, str):
        return None
    zero_width = [c for c in value if c in ZERO_WIDTH]
    if zero_width:
        names = lookalike_names(zero_width)
        them = "them" if len(zero_width) > 1 else "it"
        return f"{describe(value)} holds {names}, which cannot be seen; remove {them}"
    leading = leading_lookalikes(value)  # those it starts with, not one after the number
    if not leading:
        return None
    clean = without_lookalikes(value)
    starts = f"{describe(value)} starts with {lookalike_names(leading)}, which YAML does not "
    if CORE_NUMBER.fullmatch(clean):
        return f"{starts}read as {lookalikes_read_as(leading)}, and so is text; write {clean}"
    if "\uff1a" in leading:  # '\uff1a25 um': a quantity reads the spaces, not the colon
        them = "them" if len(leading) > 1 else "it"
        return f"{starts}read as {lookalikes_read_as(leading)}; remove {them}"
    return None


def _choice_hint(value: object, choices: list[str]) -> str:
    """'; did you mean ...?' for a value not one of ``choices``, where one is near. A value
    naming two choices at once ('positive, negative', a list of both) means 'both' where
    that is one; a list of one choice means the choice itself."""
    texts = value if isinstance(value, list) else [value]
    words = {
        w for text in texts if isinstance(text, str) for w in re.findall(r"[\w-]+", text.lower())
    }
    named = [choice for choice in choices if choice in words]
    if len(named) > 1 and "both" in choices:
        return "; for both directions write 'both'"
    if isinstance(value, list):
        return f"; write one value, '{named[0]}', not a list" if len(named) == 1 else ""
    # the choices are lower case: 'BOTH', as unlike 'both' to difflib as 'up', means it
    lowered = value.lower() if isinstance(value, str) else None
    guess = difflib.get_close_matches(lowered, choices, 1) if lowered is not None else []
    return f"; did you mean '{guess[0]}'?" if guess else ""


def _model_at(path: Path_) -> type[BaseModel] | None:
    model: type[BaseModel] | None = Motor
    for part in path:
        if model is None or not isinstance(part, str) or part not in model.model_fields:
            return None
        model = _submodel(model.model_fields[part].annotation)
    return model


def _submodel(annotation: Any) -> type[BaseModel] | None:
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    if typing.get_origin(annotation) in (typing.Union, types.UnionType):
        for member in typing.get_args(annotation):
            found = _submodel(member)
            if found is not None:
                return found
    return None


def _fields_at(path: Path_) -> list[str]:
    model = _model_at(path)
    return list(model.model_fields) if model else []


_REORDERING = re.compile(f"[{BIDI_CONTROLS}]")


def _not_one_line(value: object) -> str:
    """Why a text that must be one line of printable text is not."""
    text = value if isinstance(value, str) else ""
    if any(c in text for c in "\n\r\x85\u2028\u2029"):
        return "must be one line of text; it holds a line break (join the lines)"
    if any(unicodedata.category(c) == "Cc" for c in text):
        return "must be one line of printable text; it holds a tab or control character"
    bidi = _REORDERING.search(text)
    if bidi is not None:
        return (
            f"must be one line of printable text; it holds {character_name(bidi.group())}, "
            "which would reorder the text shown after it (leave it out)"
        )
    if not text:
        return "must be one line of text, not empty"
    unseen = [char for char in text if not char.isspace()]  # none of them to be seen
    if unseen:  # a name of U+200B alone printed blank
        names = lookalike_names(unseen)
        return f"must not be blank; it holds only {names}, which cannot be seen; write a name"
    return "must not be blank"


def _for_example(path: Path_, value: object) -> str:
    """ "; e.g. 'name: My motor'" after what is wrong with a text that is empty or blank
    (or no value at all), where the field has an example; '' otherwise."""
    example = _example(path)
    if example is None or (isinstance(value, str) and value.strip()):
        return ""
    return f"; e.g. '{path[-1]}: {example}'"


@functools.cache  # asked once for every unknown key of a file
def _sections(model: type[BaseModel] = Motor, path: Path_ = ()) -> dict[Path_, tuple[str, ...]]:
    """The keys of each section of a motor file: () for the top level, ('drive', 'signal')."""
    found = {path: tuple(model.model_fields)}
    for name, field in model.model_fields.items():
        sub = _submodel(field.annotation)
        if sub is not None:
            found.update(_sections(sub, (*path, name)))
    return found


def _unknown_key(path: Path_) -> str:
    key = str(path[-1])
    section = path[:-1]
    known = _fields_at(section)
    odd = lookalike(key)
    if odd is not None:  # pasted from a web page: '\u00a0\u00a0static', 'stroke\u00a0'
        clean = without_lookalikes(key)  # a zero-width space left out, not read as one
        inside = bool(key[: odd[0]].strip(" "))
        told = odd[1] if inside else leading_lookalikes(key)  # not one after the name
        named, read_as = lookalike_names(told), lookalikes_read_as(told)
        said = f"unknown key; it {{}} {named}, which YAML does not read as {read_as}"
        if inside:
            fix = f"; write '{clean}'" if clean in known else ""
            return said.format("holds") + fix
        if not section and clean in known:
            return said.format("starts with") + f"; write '{clean}' at the start of the line"
        fix = "; indent with plain spaces only"
        if len(told) < len(odd[1]):  # '\u00a0static\u00a0': another one after the name
            fix += f", and write the key as '{clean}'"
        return said.format("is indented with") + fix
    run_on = _KEY_RUN_ON.fullmatch(key)
    if run_on is not None and run_on[1] in known:  # '{dynamic 0.16}', '{dynamic=0.16}'
        fix = f"write '{run_on[1]}: {run_on[3]}'"
        if not run_on[2].strip():
            return f"unknown key; '{run_on[1]}' has no ': ' after it; {fix}"
        return f"unknown key; a key is followed by ': ', not '{run_on[2].strip()}'; {fix}"
    same = [name for name in known if name.lower() == key.lower()]
    if same:  # ROD_MASS
        return f"unknown key; did you mean '{same[0]}'?"
    for word, meant in _SYNONYMS:  # min_speed, which difflib takes for min_step
        named = key.lower().replace(word, meant)
        if named != key.lower() and named in known:
            return f"unknown key; did you mean '{named}'?"
    homes = {
        where: name
        for where, names in _sections().items()
        for name in names
        if where != section and name.lower() == key.lower()
    }
    if homes:  # a key of another section: min_velocity at the top level
        here = f"under '{dotted(section)}'" if section else "at the top level"
        there = []
        if () in homes:
            there.append("at the top level")
        if any(homes):
            there.append("under " + " or ".join(f"'{dotted(where)}'" for where in homes if where))
        named = next(iter(homes.values()))
        return f"unknown key {here}; '{named}' goes {' or '.join(there)}"
    guess = difflib.get_close_matches(key, known, n=1, cutoff=0.6)
    if guess:
        return f"unknown key; did you mean '{guess[0]}'?"
    hint = HINTS.get(key.lower())
    if hint:
        return f"unknown key; this value goes under '{hint}'"
    return f"unknown key; expected one of: {', '.join(known)}"


def _example(path: Path_) -> str | None:
    model = _model_at(path[:-1])
    if model is None or path[-1] not in model.model_fields:
        return None
    field = model.model_fields[str(path[-1])]
    if field.examples:
        return str(field.examples[0])
    for item in field.metadata:
        if isinstance(item, Quantity):
            return item.kind.example
        if isinstance(item, Number):
            return item.example
    sub = _submodel(field.annotation)
    if sub is not None:
        parts = (f"{name}: {_example((*path, name))}" for name in sub.model_fields)
        return "{" + ", ".join(parts) + "}"
    return None


__all__ = ["Source", "dotted", "load_motor", "parse_motor"]
