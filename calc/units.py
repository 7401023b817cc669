"""Quantities with units, as motor files write them: '25 um', '9.81 m/s^2', '5 kHz'.

pint does the units; this module checks the dimension, converts to SI once, and keeps
the unit the user wrote so that results can be shown back in it.  What pint says of a
unit expression is remembered between runs (:class:`_UnitMemo`), because building pint's
registry costs more than the rest of a query.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import importlib.util
import json
import math
import os
import re
import stat
import threading
import unicodedata
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from decimal import Decimal, localcontext
from numbers import Integral, Rational, Real
from pathlib import Path
from typing import TYPE_CHECKING, Any

from calc.errors import character_name, describe, shortened

if TYPE_CHECKING:
    import pint


@dataclass(frozen=True)
class Kind:
    """A physical kind of quantity a motor file asks for."""

    dimension: str
    """pint dimensionality, e.g. '[length]'; 'angle' for angles (pint: dimensionless)."""
    noun: str
    """How a message names it: 'a length'."""
    example: str
    """A value a user could write: '25 um'."""
    si_unit: str
    """The SI unit values are converted to."""


KINDS: dict[str, Kind] = {
    "length": Kind("[length]", "a length", "25 um", "m"),
    "mass": Kind("[mass]", "a mass", "1.4 g", "kg"),
    "force": Kind("[force]", "a force", "1 N", "N"),
    "acceleration": Kind("[acceleration]", "an acceleration", "9.81 m/s^2", "m/s^2"),
    "angle": Kind("angle", "an angle", "0 deg", "rad"),
    "frequency": Kind("[frequency]", "a frequency", "5 kHz", "Hz"),
    "time": Kind("[time]", "a time", "2 ms", "s"),
    "velocity": Kind("[velocity]", "a velocity", "30 mm/s", "m/s"),
}

MAX_LENGTH = 100
# The SI value of one unit a quantity may be written in. Results are shown back in the
# file's unit, value / scale: a unit of 1e-312 Hz (`(ym/Ym)^6 yHz`) made 1 kHz inf in
# it, which the JSON of `inertia check` cannot hold, and one that underflows to 0
# (`(ym/Ym)^7 m/s`) made every number written in it 0, refused as not positive. Units
# of motor files, prefixes and powers included, are far inside it: the Planck length
# is 1.6e-35 m, a quectometre 1e-30 m.
UNIT_SCALES = (1e-100, 1e100)
_DECIMAL = re.compile(r"[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?")
_NUMBER = re.compile(rf"\s*({_DECIMAL.pattern})\s*(.*?)\s*\Z", re.S)  # and the unit after it
_GROUPED_DIGITS = re.compile(r"_[0-9_]*(?:\.[0-9_]*)?(?:[eE][-+]?[0-9]+)?\s*")
# the rest of a whole number written with spaces between thousands, as SI does (25 000 nm)
_SPACED_THOUSANDS = re.compile(r"[0-9]{3}(?:[ \u00a0\u2009\u202f][0-9]{3})*(?![0-9.,eE])\s*")
# a number with a decimal comma (0,16) or commas between thousands (1,000,000)
_COMMA_NUMBER = re.compile(r"([-+]?[0-9]+)((?:,[0-9]+)+)([eE][-+]?[0-9]+)?")
_COMMA_QUANTITY = re.compile(
    rf"\s*(?P<number>{_COMMA_NUMBER.pattern})(?![0-9.,])\s*(?P<unit>.*?)\s*\Z", re.S
)
# a number in another base than ten, as YAML writes integers (0x1F, 0o17) or 1.1 did (0b1)
# (a hexadecimal one needs a space before its unit: in 0x10cm the c could be either)
_PREFIXED = re.compile(
    r"\s*([-+]?0(?:[xX][0-9a-fA-F_]+(?=\s|$)|[oO][0-7_]+(?![0-9_.])|[bB][01_]+(?![0-9_.])))"
)
# A unit expression: names, products, quotients, parentheses and small whole powers.
# Anything else (a second number, a chain of powers such as 9**9**9, a power of 1e400) is
# refused before pint sees it, with a message of ours: pint's own are of its parser.
MAX_POWER = 99  # of a unit: m^99 is far beyond any quantity, m^100 a slip of the finger
_UNIT_TOKEN = re.compile(
    r"\s*(?:(?P<power>(?:\*\*|\^)\s*(?:\(\s*[-+]?\d+\s*\)|[-+]?\d+)(?![\d.]|[eE][-+]?\d))"
    r"|(?P<raise>\*\*|\^)|(?P<superscript>[²³¹⁰⁴-⁹⁻]+)|(?P<name>[^\W\d](?:(?![²³¹⁰⁴-⁹])\w)*|°|%)"
    r"|(?P<operator>[*/·⋅])|(?P<open>\()|(?P<close>\)))"
)
_SUPERSCRIPT_DIGITS = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "0123456789-")
# Units a motor file may well mean as another, with the kind where it is asked for:
# what pint reads them as, and what to write.
_MEANT_OTHERWISE = {
    ("mil", "length"): "an angle, the angular mil; a thousandth of an inch is '{number} thou'",
    ("mils", "length"): "an angle, in angular mils; a thousandth of an inch is '{number} thou'",
    ("G", "mass"): "the gauss, a magnetic flux density; a gram is '{number} g'",
    ("ms", "velocity"): "a time, in milliseconds; metres per second are '{number} m/s'",
    ("g", "acceleration"): "a mass, in grams; the standard gravity is '{number} g0'",
    ("G", "acceleration"): "the gauss, a magnetic flux density; the standard gravity is "
    "'{number} g0'",
}
# The number such a fix writes where the one given is not taken, for a unit unlike that
# of the kind's example: '-1 g' is told '1 g0', the standard gravity, not '9.81 g0'.
_MIL = re.compile(r"(?<!\w)mil(?!\w)")  # the angular mil, within a unit: 'mil/s'
_MEANT_EXAMPLE = {("g", "acceleration"): "1", ("G", "acceleration"): "1"}
# Units of the kind asked for that pint reads otherwise than a motor file may well mean:
# 'gr', a gram in much of Europe, is the grain (64.8 mg), so that '1.4 gr' would be a
# slider 15 times lighter than meant; 'kgr' and 'mgr' are kilo- and milligrains.
_SAME_KIND_MEANT_OTHERWISE = {
    (f"{prefix}gr", "mass"): (
        f"{name}grains (a grain is 64.8 mg), not {name}grams; write '{{number}} {prefix}g'"
        + (", or '{number} grain' for grains" if not prefix else "")
    )
    for prefix, name in (("", ""), ("k", "kilo"), ("m", "milli"), ("u", "micro"), ("µ", "micro"))
}
_RECIPROCAL = re.compile(r"1\s*/\s*([^\W\d]+)")  # '1/s', which reads as 1 and '/s'
# A power of ten as documents write one, after the number: '2.5×10⁻⁵ m', '25 x 10^-6 m';
# its exponent is the group 'power' ('^-6') or 'superscript' ('⁻⁵').
_TIMES_TEN = re.compile(
    r"[x×·*]\s*10\s*(?:(?:\^|\*\*)\s*\(?\s*(?P<power>[-+]?[0-9]+)\s*\)?"
    r"|(?P<superscript>[⁻⁺]?[⁰¹²³⁴⁵⁶⁷⁸⁹]+))\s*"
)
_NUMBER_TIMES_TEN = re.compile(rf"(?P<number>[-+]?(?:\d+(?:\.\d*)?|\.\d+))\s*{_TIMES_TEN.pattern}")
"""A plain number with a power of ten as documents write one: '1.6×10^-1', '1 x 10⁻³'
(not after an exponent: '1e-1×10^0')."""
_WITH_AN_E = "a power of ten is written with an 'e'"
# Metres per second run together, 'ms^-1' and 'ms-2' as documents write them, are per
# millisecond to pint (and to SI), where a velocity or an acceleration is asked for.
_RUN_TOGETHER = {
    (f"ms{power}", kind): f"metres per second{squared} are '{{number}} m s^-{n}'"
    for kind, n, squared in (("velocity", 1, ""), ("acceleration", 2, " squared"))
    for power in (f"^-{n}", f"-{n}", "\u207b" + "\u00b9\u00b2"[n - 1])
}
# The units of each kind a motor file commonly writes, by which one written in another
# case is told the unit to write ('5 KHz', '5000 hz', '2 mS', a millisiemens for a time):
# in order of preference where two differ only in case (ms, not Ms; MHz, as no mHz).
_COMMON_UNITS: dict[str, tuple[str, ...]] = {
    "length": ("m", "mm", "um", "µm", "nm", "cm", "km"),
    "mass": ("kg", "g", "mg", "ug", "µg"),
    "force": ("N", "mN", "uN", "µN", "kN"),
    "acceleration": ("m/s^2", "mm/s^2"),
    "angle": ("deg", "rad", "mrad"),
    "frequency": ("Hz", "kHz", "MHz", "GHz"),
    "time": ("s", "ms", "us", "µs", "ns"),
    "velocity": ("m/s", "mm/s", "um/s", "µm/s"),
}


class Measured(float):
    """A value in SI units that remembers the unit the user wrote it in.

    It is a float, so physics code uses it as one; ``unit`` and ``scale`` (the SI value
    of one ``unit``) let reports show a result back in the user's unit. It is as
    immutable as a float: a motor's value, and a default that every motor not stating
    it shares, cannot be made to print one thing while it computes with another.
    """

    __slots__ = ("number", "scale", "unit")
    unit: str
    scale: float
    number: str

    def __new__(
        cls, si_value: float, unit: str, scale: float, number: str | None = None
    ) -> Measured:
        obj = super().__new__(cls, si_value)
        written = repr(si_value / scale) if number is None else number
        for name, value in (("unit", unit), ("scale", scale), ("number", written)):
            object.__setattr__(obj, name, value)
        return obj

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError(
            f"a Measured is read-only, as a float is: {name!r} cannot be set; make another "
            "Measured, or change a motor's value with Motor.replace"
        )

    def __delattr__(self, name: str) -> None:
        self.__setattr__(name, None)

    def __reduce__(self) -> tuple[Any, ...]:
        return (Measured, (float(self), self.unit, self.scale, self.number))

    def __repr__(self) -> str:
        return f"Measured({float(self)!r}, {self.unit!r}, {self.scale!r}, {self.number!r})"

    def __str__(self) -> str:
        """As written in the file: '25 um'; '90°' with no space, as the sign is written
        (also where the file had one)."""
        return f"{self.number}{'' if self.unit == '°' else ' '}{self.unit}"


@functools.cache
def registry(magnitudes: type = float) -> pint.UnitRegistry[Any]:
    """The unit registry, with pint's definition cache where the user's cache is writable;
    its definitions' numbers are of type ``magnitudes`` (float or Decimal).

    pint writes a file of that cache in place, and one cut short (a run stopped while it
    wrote, a full disk) made pint fail on every later run, which then did without the
    cache (0.9 s instead of 0.45 here, with no word said). Such files are removed now,
    for pint to write them anew; an unwritable or otherwise unusable cache only costs
    time, as before.
    """
    import pint
    import platformdirs

    folder = platformdirs.user_cache_path(appname="pint", appauthor=False)  # its ":auto:"
    try:
        return pint.UnitRegistry(cache_folder=folder, non_int_type=magnitudes)
    except Exception:
        if _remove_cut_short(folder):
            with contextlib.suppress(Exception):
                return pint.UnitRegistry(cache_folder=folder, non_int_type=magnitudes)
        return pint.UnitRegistry(non_int_type=magnitudes)


def _remove_cut_short(folder: Path) -> bool:
    """Remove the files of pint's cache ``folder`` whose pickled data ends early or is not
    pickled data at all, which no pint can use (one of another pint, that this one cannot
    load, is left to it); whether there were any."""
    import pickle

    removed = False
    for path in folder.glob("*.pickle"):
        try:
            with path.open("rb") as file:
                pickle.load(file)
        except (EOFError, pickle.UnpicklingError):
            with contextlib.suppress(OSError):
                path.unlink()
                removed = True
        except Exception:  # unreadable, or of another pint: not for us to judge
            continue
    return removed


@dataclass(frozen=True)
class UnitFacts:
    """What pint says of a unit expression."""

    kind: str | None
    """The key of :data:`KINDS` it is a unit of, or None."""
    dimension: str
    """pint's dimensionality, for messages: '[mass]', 'dimensionless'."""
    scale: float
    """SI value of one unit of it; nan without a kind."""


def facts_from_pint(unit_text: str) -> UnitFacts:
    """Ask pint what ``unit_text`` is; raises whatever pint raises for bad text.

    pint's definitions are worked out in decimal, and the scale is the float nearest
    the exact result: in floats 1 thou was 2.5399999999999997e-05 m, not 2.54e-05, and
    1 lbf 4.4482216152605005 N, not 4.4482216152605 (47 of pint's units of length, mass,
    force, time and velocity were a bit or two off)."""
    try:
        return _facts(registry(Decimal), unit_text)
    except TypeError:  # its logarithmic units (dB, octave, neper) work in floats alone
        return _facts(registry(), unit_text)


def _facts(reg: pint.UnitRegistry[Any], unit_text: str) -> UnitFacts:
    quantity = reg.Quantity(reg.non_int_type(1), reg.parse_units(unit_text))
    dimension = quantity.dimensionality
    root = quantity.to_root_units()
    pure = _pure_numbers(reg, quantity)
    if pure and (dimension or root.units != reg.dimensionless):
        return UnitFacts(None, PURE_NUMBER + pure, math.nan)  # '25 um %', not '25 %'
    if not dimension:
        if root.units == reg.radian:
            return UnitFacts("angle", "angle", float(root.magnitude))
        return UnitFacts(None, "dimensionless", math.nan)
    # pint counts radians as dimensionless, so 'rpm' would be 2*pi/60 Hz and 'rad/s' 1 Hz.
    # A rotational rate is a frequency of whole turns: 60 rpm = 1 rps = 1 Hz, and an
    # angular frequency omega in rad/s is 2*pi*f. An angle in any other unit is refused.
    radians = dict(root.unit_items()).get("radian", 0)
    if radians:
        if radians == 1 and dimension == reg.get_dimensionality("[frequency]"):
            # in turns at once: by way of rad/s, 1 kcycle/s was 999.9999999999999 Hz
            turns = float(quantity.to("turn/second").magnitude)
            return UnitFacts("frequency", _dimension_text(dimension), turns)
        return UnitFacts(None, f"{_dimension_text(dimension)} times an angle", math.nan)
    for name, kind in KINDS.items():
        if kind.dimension != "angle" and dimension == reg.get_dimensionality(kind.dimension):
            text = _dimension_text(dimension)
            return UnitFacts(name, text, float(quantity.to(kind.si_unit).magnitude))
    return UnitFacts(None, _dimension_text(dimension), math.nan)


# UnitFacts.dimension of a unit with pint's pure numbers in it ('um %', 'deg %'), followed
# by what they are ('percent (0.01)'): :func:`parse_quantity` says so
PURE_NUMBER = "pure number: "


def _pure_numbers(reg: pint.UnitRegistry[Any], quantity: Any) -> str:
    """The pure numbers among the units of ``quantity`` (pint's 'percent', 'ppm', 'pi',
    'count', 'bit': dimensionless, and no angle), each with its value, as a message
    writes them: 'percent (0.01) and ppm (1e-06)'; '' where there is none. pint
    multiplies them in: '25 um %' would be 0.25 um."""
    found = []
    for name, _ in quantity.unit_items():
        if not reg.get_dimensionality(name):
            factor, root = reg.get_root_units(name)
            if root != reg.radian:
                found.append(f"{name} ({float(str(factor)):g})")  # a Decimal, or a float
    return " and ".join(found)


def _dimension_text(dimension: Any) -> str:
    """``dimension``, a pint dimensionality, as a message writes it: '[time] ** 3'. pint
    writes a whole power that is a float as a whole number, not one that is a Decimal: a
    power reached by way of a square root, as the vacuum permittivity's are (by the
    fine-structure constant), is Decimal('3.0') in decimal, written '** 3.0'."""
    from pint.util import UnitsContainer

    return str(UnitsContainer({name: float(power) for name, power in dimension.items()}))


class _UnitMemo:
    """pint's answers for the unit expressions seen before, kept between runs.

    Stored in ``$XDG_CACHE_HOME/inertia-calc/units-HASH.json`` (default ``~/.cache``),
    HASH of the installed pint (its path, size and time) and of :data:`MEMO_VERSION`, so
    that another pint asks again and installs sharing a cache keep theirs. A missing,
    unreadable or stale memo only means asking pint; an unwritable one is not written.

    One thread at a time loads, adds to and writes it (any thread may read a motor): a
    unit added while another thread wrote the entries out failed that write with
    'dictionary changed size during iteration', and two threads wrote the one temporary
    file of the process at once.
    """

    def __init__(self) -> None:
        self.entries: dict[str, UnitFacts] = {}
        self.path: Path | None = None
        self.stamp = ""
        self.loaded = False
        self._lock = threading.Lock()

    def facts(self, unit_text: str) -> UnitFacts:
        found = self.entries.get(unit_text) if self.loaded else None
        if found is not None:  # a unit seen before: a look-up, without waiting
            return found
        with self._lock:
            if not self.loaded:
                self._load()
            found = self.entries.get(unit_text)
            if found is None:
                found = facts_from_pint(unit_text)
                self.entries[unit_text] = found
                self._save()
        return found

    def locate(self) -> bool:
        """Find the installed pint, to stamp the memo with, and the memo's file; False
        where either cannot be found."""
        spec = importlib.util.find_spec("pint")
        if spec is None or spec.origin is None:
            return False
        try:
            info = os.stat(spec.origin)
            given = os.environ.get("XDG_CACHE_HOME", "")
            # a relative one is invalid (the XDG spec): it would put the memo in any cwd
            base = Path(given) if os.path.isabs(given) else Path.home() / ".cache"
        except (OSError, RuntimeError):
            return False
        self.stamp = f"{MEMO_VERSION}:{spec.origin}:{info.st_mtime_ns}:{info.st_size}"
        self.path = base / "inertia-calc" / _memo_name(self.stamp)  # one for each pint
        return True

    def _load(self) -> None:
        self.loaded = True
        if not self.locate() or self.path is None:
            return
        try:
            stored = _read_memo(self.path)
            if stored is not None and stored["stamp"] == self.stamp:
                entries = {k: UnitFacts(*v) for k, v in stored["units"].items()}
                if all(map(_plausible, entries.values())):  # else edited or damaged: unused
                    self.entries = entries
        except _MEMO_ERRORS:
            self.entries = {}

    def _save(self) -> None:
        if self.path is None or len(self.entries) > MEMO_SIZE:
            return
        units = {k: [v.kind, v.dimension, v.scale] for k, v in self.entries.items()}
        text = json.dumps({"stamp": self.stamp, "units": units})
        temporary = self.path.with_name(f".units.{os.getpid()}.json")
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            first = not os.path.lexists(self.path)
            temporary.write_text(text, encoding="utf-8")
            os.replace(temporary, self.path)
        except OSError:  # a full disk, a quota: what was written of it is no memo
            with contextlib.suppress(OSError):
                temporary.unlink()
            return
        if first:  # a new pint, perhaps an upgrade: its predecessor's memo is dead
            self._prune()

    def _prune(self) -> None:
        """Delete the memos beside this one that no install can use again: those whose
        stamp names a pint that is gone or was replaced (upgraded: another size or time)
        and is older than this one. A memo of a pint that is still there is kept, whatever
        its version, and so is anything that is not a memo as this class writes them (its
        name the hash of its stamp). Only an older one goes, as another machine or
        container that shares the cache folder may see a pint this one cannot, or another
        at the same path: of two such memos, each would delete the other's in turn, and
        every run after one on the other machine would ask pint again."""
        assert self.path is not None
        ours = _stamped(self.stamp)[1]
        try:  # the folder read: gone meanwhile, or on a file system that fails
            others = [p for p in self.path.parent.glob("units-*.json") if p != self.path]
        except OSError:
            return
        for other in others:
            if _stale(other, ours):
                with contextlib.suppress(OSError):  # gone meanwhile, or not ours to delete
                    other.unlink()


# what reading a memo that is damaged or no memo raises; RecursionError: json's on nesting
# too deep, which is no ValueError
_MEMO_ERRORS = (
    OSError,
    ValueError,
    TypeError,
    KeyError,
    AttributeError,
    IndexError,
    RecursionError,
)


def _read_memo(path: Path) -> Any:
    """The JSON in the memo file ``path``; None where it is no regular file of a memo's
    size (a FIFO would wait for a writer for ever). Raises as reading and parsing do."""
    info = os.stat(path)
    if not stat.S_ISREG(info.st_mode) or info.st_size > MEMO_BYTES:
        return None
    return json.loads(path.read_text(encoding="utf-8"))


def _memo_name(stamp: str) -> str:
    """The file name of the memo stamped ``stamp``: installs that share a home (two
    virtual environments, pipx) keep their memos, rather than each finding the other's
    stale."""
    return f"units-{hashlib.sha256(stamp.encode()).hexdigest()[:16]}.json"


def _stamped(stamp: str) -> tuple[str, int, int]:
    """The origin, time [ns] and size of the pint that a memo's ``stamp`` names; raises
    ValueError or IndexError for no such stamp."""
    head, mtime, size = stamp.rsplit(":", 2)
    origin = head.split(":", 1)[1]  # "VERSION:ORIGIN", the origin a path with ':'s
    return origin, int(mtime), int(size)


def _stale(memo: Path, before: int) -> bool:
    """Whether the memo file ``memo`` is one of :class:`_UnitMemo`'s whose pint is gone
    or replaced, and had a time before ``before`` [ns]; False where that cannot be told
    (unreadable, not such a memo)."""
    try:
        stored = _read_memo(memo)
        if stored is None or memo.name != _memo_name(stored["stamp"]):
            return False
        origin, mtime, size = _stamped(stored["stamp"])
    except _MEMO_ERRORS:
        return False
    if mtime >= before:  # perhaps a pint that another machine sees and this one does not
        return False
    try:
        found = os.stat(origin)
    except (FileNotFoundError, NotADirectoryError):
        return True
    except (OSError, ValueError):  # cannot be told: a folder on the way one may not enter
        return False
    return (found.st_mtime_ns, found.st_size) != (mtime, size)


def _plausible(facts: UnitFacts) -> bool:
    """Whether remembered facts are such as pint gives: a known kind and a positive finite
    scale, or no kind (and a nan scale)."""
    if not isinstance(facts.dimension, str) or not isinstance(facts.scale, (int, float)):
        return False
    if facts.kind is None:
        return True
    return facts.kind in KINDS and math.isfinite(facts.scale) and facts.scale > 0


MEMO_VERSION = 6  # 2: rotational rates are frequencies of turns; 3: converted to turns exactly;
# 4: scales worked out in decimal; 5: a dimension's whole powers written whole ('** 3');
# 6: pure numbers in a unit ('um %') told apart
MEMO_SIZE = 2000
MEMO_BYTES = 1 << 20
"""A memo file larger than this is damaged (MEMO_SIZE entries take some 200 kB): unread."""
_memo = _UnitMemo()


def _unlocked_in_child() -> None:
    """A forked process (a datasheet batch's worker) has the memo's lock anew: one held by
    another thread at the fork would be held for ever in the child, which has no such
    thread, and its first new unit would wait for it."""
    _memo._lock = threading.Lock()


os.register_at_fork(after_in_child=_unlocked_in_child)


def parse_quantity(value: object, kind_name: str) -> Measured:
    """Parse '25 um' into SI metres, checking that it is the kind of quantity asked for.

    Parameters
    ----------
    value : object
        What the motor file holds: a string of a number and a unit.
    kind_name : str
        A key of :data:`KINDS`.

    Returns
    -------
    Measured
        The value in SI units, with the user's unit.

    Raises
    ------
    ValueError
        With a message that says what is wrong and what would be right.

    Examples
    --------
    >>> q = parse_quantity("2.6 g", "mass")
    >>> float(q), q.unit
    (0.0026, 'g')
    """
    kind = KINDS[kind_name]
    hint = f"expected {kind.noun} such as '{kind.example}'"
    value = _pint_text(value)
    if not isinstance(value, (bool, str)) and isinstance(value, (Real, Decimal)):
        bare, digits = _plain_number(value)
        raise ValueError(no_unit(bare, kind_name, digits))
    if not isinstance(value, str):
        raise ValueError(f"{hint}, got {describe(value)}")
    if len(value) > MAX_LENGTH:
        raise ValueError(f"{len(value)} characters is too long for a quantity; {hint}")
    dash = _DASHES.search(value)
    if dash:  # '−30 deg' pasted from a document
        _refuse_dashes(value, dash[0], kind_name)
    degree = _DEGREE_LOOKALIKES.search(value)
    if degree:  # '30 º', as a Spanish or Portuguese keyboard types it
        _refuse_degree_lookalike(value, degree[0], kind_name)
    prefixed = _PREFIXED.match(value)
    decimal = _decimal(prefixed[1]) if prefixed else None
    if prefixed and decimal is not None:  # 0x1F um, 0b1, 0o17um
        unit_text = value[prefixed.end() :].strip()
        raise _miswritten(value, "the number of a quantity is decimal", [decimal], unit_text, kind)
    comma = _COMMA_QUANTITY.match(value)
    readings = comma_readings(comma["number"]) if comma else None
    if comma and readings:  # 1,5 N: not the number 1 and a unit ',5 N'
        numbers, why = readings
        raise _miswritten(value, f"a number has {why}", numbers, comma["unit"], kind)
    match = _NUMBER.match(value)
    if match is None:
        raise ValueError(f"'{value}' does not start with a number; {hint}")
    number, unit_text = match.groups()
    in_ascii = ascii_digits(number)
    # '２５ um', '٢٥ um': digits that Decimal reads, a file does not; where the number in
    # 0-9 would be refused too ('２５ g' for a length), what else is wrong is said first
    if in_ascii is not None and (not unit_text or _reads(f"{in_ascii} {unit_text}", kind_name)):
        raise _miswritten(value, ASCII_DIGITS, [in_ascii], unit_text, kind)
    times_ten = _TIMES_TEN.match(unit_text) if "e" not in number.lower() else None
    if times_ten:  # 2.5×10⁻⁵ m: not 2.5 and a unit '×10⁻⁵ m'
        unit = unit_text[times_ten.end() :]
        raise _miswritten(value, _WITH_AN_E, [_with_e(number, times_ten)], unit, kind)
    grouped = _GROUPED_DIGITS.match(unit_text)
    if grouped:  # 25_000 nm
        fixed = f"{number}{grouped[0]}".replace("_", "").rstrip()
        unit = unit_text[grouped.end() :]
        raise _miswritten(value, "a number has no underscores", [fixed], unit, kind)
    spaced = _SPACED_THOUSANDS.match(unit_text) if re.fullmatch(r"[0-9]{1,3}", number) else None
    if spaced:  # 25 000 nm: not 25 and a unit '000 nm'
        fixed = number + re.sub(r"\D", "", spaced[0])
        unit = unit_text[spaced.end() :]
        raise _miswritten(value, "a number has no spaces between thousands", [fixed], unit, kind)
    if not unit_text:
        raise ValueError(f"'{value}' has no unit; {_with_a_unit(number, kind_name)}")
    per = _as_power("1" + unit_text.lstrip(), kind_name) if unit_text.startswith("/") else None
    if per is not None:  # '1/s', '1000 /s': a number over a unit, told as '1000 1/s' is
        raise _nothing_before(value, unit_text, "/", f"{number} {per}", hint)
    times = re.match(r"[*·⋅]\s*", unit_text)
    after = unit_text[times.end() :] if times else ""
    if times and _reads(f"{number} {after}", kind_name):  # '5 · mN'
        raise _nothing_before(value, unit_text, times[0].strip(), f"{number} {after}", hint)
    together = _RUN_TOGETHER.get((unit_text, kind_name))
    if together is not None:  # '9.81 ms^-2': not 9.81 per square millisecond
        shown = _taken_number(in_ascii or number, kind_name)
        raise ValueError(f"'{value}': 'ms' is the millisecond; {together.format(number=shown)}")
    try:
        facts = _unit_facts(unit_text, value, hint, kind_name)
    except ValueError:
        _refuse_case_slip(value, in_ascii or number, unit_text, kind_name)
        raise
    if facts.dimension.startswith(PURE_NUMBER):
        named = facts.dimension.removeprefix(PURE_NUMBER)
        some = "pure numbers" if " and " in named else "a pure number"
        raise ValueError(f"'{value}' has {some} in its unit, {named}; {hint}")
    if facts.kind != kind_name:
        _refuse_angular_mil(value, in_ascii or number, unit_text, kind_name)
        if (unit_text, kind_name) not in _MEANT_OTHERWISE:  # 'G' for a mass: the gauss
            _refuse_case_slip(value, in_ascii or number, unit_text, kind_name)
        if kind_name == "angle":
            raise ValueError(f"'{value}' is not an angle; {hint}")
        meant = _MEANT_OTHERWISE.get((unit_text, kind_name))
        if meant is not None:
            example = _MEANT_EXAMPLE.get((unit_text, kind_name))
            shown = _taken_number(in_ascii or number, kind_name, example)
            raise ValueError(f"'{value}' is {meant.format(number=shown)}")
        found = KINDS[facts.kind].noun if facts.kind else _dimension_noun(facts.dimension)
        weight = f"{_taken_number(in_ascii or number, kind_name)} {unit_text}f"
        if (facts.kind, kind_name) == ("mass", "force") and _reads(weight, "force"):
            hint += f", or '{weight}' for a weight in {unit_text}f"  # '1 kg' meant as kgf
        raise ValueError(f"'{value}' is {found}; {hint}")
    meant = _SAME_KIND_MEANT_OTHERWISE.get((unit_text, kind_name))
    if meant is not None:  # '1.4 gr': the grain, where a gram is as likely meant
        shown = _taken_number(in_ascii or number, kind_name)
        raise ValueError(f"'{value}' reads as {meant.format(number=shown)}")
    scale = facts.scale
    if not UNIT_SCALES[0] <= scale <= UNIT_SCALES[1]:
        bound, side = (UNIT_SCALES[0], "less") if scale < 1 else (UNIT_SCALES[1], "more")
        shown = f"{bound:.0e}".replace("e+", "e")  # 1e100, as the README writes it
        raise ValueError(
            f"'{value}': the unit '{unit_text}' is {side} than {shown} {kind.si_unit}, beyond "
            f"the units this tool computes in; {hint}"
        )
    # Decimal arithmetic keeps '2.6 g' at 0.0026 kg rather than 0.0026000000000000003.
    try:
        si_value = float(Decimal(number) * Decimal(repr(scale)))
    except ArithmeticError:  # an exponent past Decimal's (1e999999 km): inf or 0
        si_value = float(number) * scale
    if not math.isfinite(si_value):  # a decimal number, and so finite, as written
        raise OverflowingError(
            f"'{value}' is beyond the numbers this tool computes with (about 1e308 in SI "
            f"units); {hint}",
            si_value,
        )
    return Measured(si_value, unit_text, scale, number)


def _dimension_noun(dimension: str) -> str:
    """How a message says what a quantity of no kind of :data:`KINDS` is: 'dimensionless'
    ('25 %', '2 m/m'), not 'of dimension dimensionless'; else 'of dimension [length] *
    [time]'."""
    return "dimensionless" if dimension == "dimensionless" else f"of dimension {dimension}"


class OverflowingError(ValueError):
    """A quantity whose SI value overflows a float ('1e400 km'): finite as written, but
    beyond any bound. ``sign`` is that of the number written."""

    def __init__(self, message: str, overflowed: float) -> None:
        super().__init__(message)
        self.sign = math.copysign(1.0, overflowed)


# what documents write for a minus: the minus sign, dashes, non-ASCII hyphens
_DASHES = re.compile("[\u2212\u2010\u2011\u2012\u2013\u2014\ufe63\uff0d]")


def _refuse_case_slip(value: str, number: str, unit_text: str, kind_name: str) -> None:
    """Raise where ``unit_text``, not a unit of ``kind_name`` as written, is a common one
    of it in another case: '5 KHz' is told to write '5 kHz', '2 mS' '2 ms'."""
    folded = unit_text.casefold()
    cased = next((u for u in _COMMON_UNITS[kind_name] if u.casefold() == folded), None)
    if cased is None:
        return
    shown = _taken_number(number, kind_name)
    raise ValueError(
        f"'{value}' is not {KINDS[kind_name].noun} as its unit is written; write "
        f"'{shown} {cased}' (a unit's case matters)"
    )


def _refuse_dashes(value: str, dash: str, kind_name: str) -> None:
    """The ValueError for ``value`` where its dashes are what keeps it from reading:
    "'−30 deg': a minus is the ASCII '-', not '−' (U+2212 MINUS SIGN); write '-30 deg'"."""
    why = f"a minus is the ASCII '-', not '{dash}' ({character_name(dash)})"
    _refuse_fixable(value, _DASHES.sub("-", value), kind_name, why)


_DEGREE_LOOKALIKES = re.compile("[\u00ba\u02da]")
"""º and ˚, which look like the degree sign and are none to pint."""


def _refuse_degree_lookalike(value: str, lookalike: str, kind_name: str) -> None:
    """The ValueError for ``value`` where a character that looks like the degree sign is
    what keeps it from reading: "'30 º': the degree sign is '°', not 'º' (U+00BA
    MASCULINE ORDINAL INDICATOR); write '30°'"."""
    fixed = re.sub(rf"\s*{_DEGREE_LOOKALIKES.pattern}", "°", value)
    why = f"the degree sign is '°', not '{lookalike}' ({character_name(lookalike)})"
    _refuse_fixable(value, fixed, kind_name, why)


def _refuse_fixable(value: str, fixed: str, kind_name: str, why: str) -> None:
    """The ValueError "'VALUE': WHY; write 'FIXED'" where ``fixed``, ``value`` with what
    ``why`` names put right, reads as a quantity of ``kind_name``; else none, and what else
    is wrong is said as it is."""
    try:
        parse_quantity(fixed, kind_name)
    except ValueError:
        return
    raise ValueError(f"'{value}': {why}; write '{fixed}'")


def _miswritten(value: str, why: str, numbers: list[str], unit: str, kind: Kind) -> ValueError:
    """ "'1,5 N': WHY; write '1.5 N'": the quantity as ``numbers`` (the readings it may
    have been meant as) with its unit, or with a unit to give where it has none."""
    if unit:
        fix = " or ".join(f"'{number} {unit}'" for number in numbers)
    else:
        fix = f"{' or '.join(numbers)} with a unit, such as {_readings(numbers[0], kind)}"
    return ValueError(f"'{value}': {why}; write {fix}")


ASCII_DIGITS = "a number is written in the digits 0-9"


def comment_unspaced(text: str) -> tuple[str, str] | None:
    """For a value with a comment after it but no space before its '#', which YAML reads
    as part of the value ('0.16#mu_d'): the value and the comment; else None.

    >>> comment_unspaced("0.16#mu_d"), comment_unspaced("a #b"), comment_unspaced("#b")
    (('0.16', '#mu_d'), None, None)
    """
    hash_ = text.find("#")
    if hash_ < 1 or text[hash_ - 1] in " \t":  # YAML's spaces; not U+00A0 NO-BREAK SPACE
        return None
    return text[:hash_].strip(), text[hash_:]


def comment_needs_space(value: str) -> str:
    """What a value with a '#' after no space (:func:`comment_unspaced`) is told: the
    character before its '#' where that looks like a space and is none to YAML (a
    no-break space, which text pasted from a web page holds).

    >>> comment_needs_space("25 um#x")
    "a comment needs a space before its '#'"
    >>> comment_needs_space("25 um\u00a0#x")
    "a comment needs a space before its '#', and U+00A0 NO-BREAK SPACE is none to YAML"
    """
    said = "a comment needs a space before its '#'"
    before = value[value.find("#") - 1]
    if not before.isspace():
        return said
    return said + f", and {character_name(before)} is none to YAML"


def comment_slip(value: str, kind_name: str) -> str | None:
    """For a quantity with a comment after it but no space before its '#' ('25 um#x_R',
    which a plain YAML scalar reads as one piece of text), where what comes before the
    '#' is a quantity of the kind asked for: what to say instead of
    :func:`parse_quantity`'s message; else None. Only a motor file's loader knows whether
    the value was such a scalar: a quoted one, or an option's, holds its '#'.

    >>> comment_slip("25 um#x_R", "length"), comment_slip("25 g#x_R", "length")
    ("'25 um#x_R': a comment needs a space before its '#'; write '25 um #x_R'", None)
    """
    unspaced = comment_unspaced(value)
    if unspaced is None or not _reads(unspaced[0], kind_name):
        return None
    fix = f"{unspaced[0]} {unspaced[1]}"
    return f"'{value}': {comment_needs_space(value)}; write '{fix}'"


def ascii_digits(text: str) -> str | None:
    """``text`` with its digits as 0-9 where it has others (full-width, Arabic-Indic:
    digits that float() and Decimal read, and a motor file does not); else None.

    >>> ascii_digits("２５"), ascii_digits("\u0662.\u0665"), ascii_digits("25")
    ('25', '2.5', None)
    """
    if text.isascii():
        return None
    return "".join(str(unicodedata.decimal(c)) if c.isdecimal() else c for c in text)


def _nothing_before(value: object, unit_text: str, sign: str, fixed: str, hint: str) -> ValueError:
    """The error for ``value`` whose unit starts with the sign ``sign`` ('/', '·') with no
    unit before it, and the quantity ``fixed`` to write instead."""
    return ValueError(
        f"'{value}': the unit '{unit_text}' has '{sign}' without a unit before it; write "
        f"'{fixed}'; {hint}"
    )


def _with_e(number: str, times_ten: re.Match[str]) -> str:
    """``number`` with the power of ten of ``times_ten`` (a match of :data:`_TIMES_TEN`)
    written with an 'e', as a motor file writes it: '2.5' and '×10⁻⁵' -> '2.5e-5'."""
    power = times_ten["power"] or times_ten["superscript"].translate(_SUPERSCRIPT_DIGITS)
    return f"{number}e{power.lstrip('+⁺')}"


WHOLE_NUMBER = re.compile(r"[-+]?[0-9]+")
"""A whole number in decimal, as motor files and whole-number options write one."""


def number_meant(text: str, *, whole: bool = False) -> tuple[list[str], str] | None:
    """For ``text``, not a number as a motor file writes one: the numbers it may have been
    meant as and what it lacks, those of :func:`comma_readings` (0,16), ``text`` with its
    power of ten written with an 'e' (1.6×10^-1, where a whole number is not asked for),
    or in the digits 0-9 (２), or with a minus that is no ASCII '-' (−0.5); else None.
    With ``whole``, where a whole number is asked for.

    >>> number_meant("0,16")
    (['0.16'], 'a decimal point, not a comma')
    >>> number_meant("\uff12"), number_meant("\uff12.5", whole=True)
    ((['2'], 'a number is written in the digits 0-9'), None)
    >>> number_meant("\u22120.5")
    (['-0.5'], "a minus is the ASCII '-', not U+2212 MINUS SIGN")
    >>> number_meant("1.6×10^-1"), number_meant("1 x 10⁻³")[0]
    ((['1.6e-1'], "a power of ten is written with an 'e'"), ['1e-3'])
    """
    comma = comma_readings(text, whole=whole)
    if comma is not None:
        return comma
    times_ten = None if whole else _NUMBER_TIMES_TEN.fullmatch(text.strip())
    if times_ten is not None:  # 1.6×10^-1, as a quantity's 2.5×10⁻⁵ m is told
        return [_with_e(times_ten["number"], times_ten)], _WITH_AN_E
    number = WHOLE_NUMBER if whole else _DECIMAL
    dash = _DASHES.search(text)
    if dash is not None:  # as a quantity is told (_refuse_dashes)
        fixed = _DASHES.sub("-", text.strip())
        if fixed.isascii() and number.fullmatch(fixed):
            return [fixed], f"a minus is the ASCII '-', not {character_name(dash[0])}"
    in_ascii = ascii_digits(text.strip())  # '٢٫٥' stays unread: its point is no '.'
    if in_ascii is not None and number.fullmatch(in_ascii):
        return [in_ascii], ASCII_DIGITS
    return None


def whole_written(number: str) -> str | None:
    """The whole number that ``number`` (in decimal, as a motor file writes one) is, in the
    digits 0-9 alone: '5' for '5.0' and '1e1'; None for '5.5', or one of 20 digits or more.

    >>> whole_written("5.0"), whole_written("1e1"), whole_written("5.5")
    ('5', '10', None)
    """
    value = Decimal(number)
    if value != value.to_integral_value() or value.adjusted() >= 20:
        return None
    return str(int(value))


def comma_readings(text: str, *, whole: bool = False) -> tuple[list[str], str] | None:
    """For a number written with a comma, a decimal one (0,16) or one between thousands
    (1,000): the numbers it may have been meant as, written as a motor file writes them,
    and what it lacks; else None. Where it may be either (1,500), both, not one guessed;
    with ``whole``, where a whole number is asked for, only the thousands.

    Examples
    --------
    >>> comma_readings("0,16"), comma_readings("1,000,000"), comma_readings("0.16")
    ((['0.16'], 'a decimal point, not a comma'), (['1000000'], 'no commas between thousands'), None)
    >>> comma_readings("1,500")
    (['1.500', '1500'], 'a decimal point, not a comma, and none between thousands')
    """
    found = _COMMA_NUMBER.fullmatch(text)
    if found is None:
        return None
    integer, groups, exponent = found[1], found[2].split(",")[1:], found[3] or ""
    decimal = f"{integer}.{groups[0]}{exponent}" if len(groups) == 1 and not whole else None
    digits = integer.lstrip("+-")
    thousands = (
        integer + "".join(groups)
        if not exponent
        and len(digits) <= 3
        and not digits.startswith("0")
        and all(len(group) == 3 for group in groups)
        else None
    )
    if decimal and thousands:
        return [decimal, thousands], "a decimal point, not a comma, and none between thousands"
    if decimal:
        return [decimal], "a decimal point, not a comma"
    if thousands:
        return [thousands], "no commas between thousands"
    return None


def within_a_turn(angle: Measured) -> Measured:
    """``angle`` less whole turns, within half a turn of 0, worked out exactly in the unit
    it is written in where a turn is a whole number of that unit (360 deg, 400 grad):
    '1e20 deg' is -80 deg, where 1e20·pi/180 rad has lost every digit of its phase to
    rounding. An angle in radians is left as it is: its float is what was written, and
    sin and cos reduce it exactly. The number and unit stay as written."""
    turn = 2.0 * math.pi / angle.scale
    whole = round(turn)
    if whole < 1 or abs(turn - whole) > 1e-9 * whole:
        return angle
    number = Decimal(angle.number)
    with localcontext() as context:
        context.prec = max(context.prec, number.adjusted() + 30)
        reduced = number.remainder_near(Decimal(whole))
    if reduced == number:
        return angle
    si_value = float(reduced * Decimal(repr(angle.scale)))
    return Measured(si_value, angle.unit, angle.scale, angle.number)


def _decimal(prefixed: str) -> str | None:
    """'0x1F_FF' -> '8191'; None where it is no number Python reads (0x__1)."""
    try:
        return str(int(prefixed, 0))
    except ValueError:
        return None


def _pint_text(value: object) -> object:
    """A pint quantity given in Python as the text of its number and unit, in pint's
    names ('50 micrometer'), to be read as a motor file's quantity is; anything else as
    it is. A magnitude that is a fraction is written as the float it is (1/40 as 0.025):
    '1/40 millimeter' is the number 1 and a unit '/40 millimeter'."""
    if isinstance(value, str):  # as a file gives it: at once
        return value
    magnitude, units = getattr(value, "magnitude", None), getattr(value, "units", None)
    if isinstance(magnitude, Rational) and not isinstance(magnitude, Integral):
        magnitude = repr(float(magnitude))
    return value if magnitude is None or units is None else f"{magnitude} {units:D}"


def _plain_number(value: Real | Decimal) -> tuple[float, str]:
    """A number given without a unit, as a float and as its digits (for a message that
    writes it): np.float64(5e-05) as 5e-05, not its repr; Decimal('0.00005') as written."""
    from calc.modes import real_number  # numbers given in Python only: not on a file's path

    number = real_number(value)
    assert number is not None  # a Real or a Decimal, no truth value
    return number, str(value) if isinstance(value, (Decimal, Integral)) else repr(number)


def no_unit(
    value: float, kind_name: str, written: str = "", beyond: str = "", units: Sequence[str] = ()
) -> str:
    """What to say of a plain number where a quantity of ``kind_name`` belongs: the number
    as written (``written``, else its repr) with the SI unit and with the kind's usual
    unit, the readings it most likely had -- not one unit guessed, which is as likely
    wrong by orders of magnitude as right: 25e-6 meant in metres, 25 in micrometres.
    ``beyond`` is the rule of a field that none of these readings is within (an
    orientation of 200: 200 rad and 200 deg), said after them, so that the fix is not
    followed only to be refused next. ``units``, where given, are those of these readings
    the field takes (30 deg, not 30 rad, for an orientation of 30): only they are offered.

    Examples
    --------
    >>> no_unit(2.5e-05, "length", "25e-6")
    "25e-6 has no unit; write it with one, such as '25e-6 m' or '25e-6 um'"
    >>> no_unit(90, "angle")
    "90 has no unit; write it with one, such as '90 rad' or '90 deg'"
    >>> no_unit(1, "force")
    "1 has no unit; write it with one, such as '1 N'"
    >>> no_unit(-1, "length")
    "-1 has no unit; write a length above 0 with one, such as '25 um'"
    >>> no_unit(200, "angle", beyond="RULE").split("; ", 1)[1]
    "write it with one, such as '200 rad' or '200 deg', though both are out of range: RULE"
    >>> no_unit(30, "angle", units=["deg"])
    "30 has no unit; write it with one, such as '30 deg'"
    """
    kind = KINDS[kind_name]
    number = written if _DECIMAL.fullmatch(written) else repr(value)
    amount = Decimal(number) if _DECIMAL.fullmatch(number) else Decimal(value)  # inf, nan
    shown = shortened(number)
    if not amount.is_finite():
        return f"{shown} has no unit; write a finite number with one, such as '{kind.example}'"
    if shown != number:  # thousands of digits: no number to write it with
        return f"{shown} has no unit; write a number with one, such as '{kind.example}'"
    said = _with_a_unit(number, kind_name, units)
    if beyond and _taken_number(number, kind_name) == number:  # readings, not the example
        offered = offered_units(kind)
        said += f", though {'both are' if len(offered) == 2 else 'it is'} out of range: {beyond}"
    return f"{shown} has no unit; {said}"


def _with_a_unit(number: str, kind_name: str, units: Sequence[str] = ()) -> str:
    """What to write for ``number`` given without a unit: "write it with one, such as
    '25 m' or '25 um'", in the SI unit of the kind and in its usual unit; for a number
    that no unit would make a valid value of the kind (-1 for a length, as
    :func:`_taken_number` tells), the kind's example instead."""
    kind = KINDS[kind_name]
    if _taken_number(number, kind_name) != number:  # the kind's example instead
        taken = "of 0 or more" if kind_name == "acceleration" else "above 0"
        return f"write {kind.noun} {taken} with one, such as '{kind.example}'"
    return f"write it with one, such as {_readings(number, kind, units)}"


def _readings(number: str, kind: Kind, units: Sequence[str] = ()) -> str:
    """'25 m' or '25 um': ``number`` in the SI unit of ``kind`` and in its usual unit (or
    in ``units``, where given)."""
    return " or ".join(f"'{number} {unit}'" for unit in units or offered_units(kind))


def offered_units(kind: Kind) -> list[str]:
    """The units in which a number given without one is offered (:func:`no_unit`): the
    SI unit of ``kind`` and its usual unit, once each (['rad', 'deg'] for an angle; ['N']
    for a force)."""
    return list(dict.fromkeys([kind.si_unit, kind.example.split(" ", 1)[1]]))


def _refuse_angular_mil(value: str, number: str, unit_text: str, kind_name: str) -> None:
    """Refuse a unit with the angular mil in it that would be of ``kind_name`` with the
    thousandth of an inch instead: '1 mil/s' for a velocity (a frequency to pint). A lone
    'mil' for a length is told so by :data:`_MEANT_OTHERWISE`."""
    thou = _MIL.sub("thou", unit_text)
    shown = _taken_number(number, kind_name)
    if thou != unit_text and unit_text != "mil" and _reads(f"{shown} {thou}", kind_name):
        raise ValueError(
            f"'{value}': 'mil' is the angular mil; a thousandth of an inch is 'thou': "
            f"write '{shown} {thou}'"
        )


def _reads(text: str, kind_name: str) -> bool:
    """Whether ``text`` is a quantity of ``kind_name``: a fix to suggest."""
    try:
        parse_quantity(text, kind_name)
    except ValueError:
        return False
    return True


def _taken_number(number: str, kind_name: str, example: str | None = None) -> str:
    """``number`` for a fix to write where a field of ``kind_name`` takes it (every
    quantity but an angle is positive: not '-5 m/s'; an acceleration may be 0, as the
    gravity of a weightless motor is), else ``example``, by default the number of the
    kind's example (in a unit of its own, as the standard gravity g0: 1, not 9.81)."""
    if _positive(number) or kind_name == "angle":
        return number
    if kind_name == "acceleration" and _zero(number):  # gravity: 0 g
        return number
    return example or KINDS[kind_name].example.split(" ", 1)[0]


def _zero(number: str) -> bool:
    """Whether ``number``, in decimal as :data:`_DECIMAL` reads it, is 0."""
    return re.split("[eE]", number, maxsplit=1)[0].strip("+-0.") == ""


def _positive(number: str) -> bool:
    """Whether ``number``, in decimal as :data:`_DECIMAL` reads it, is more than 0."""
    mantissa = re.split("[eE]", number, maxsplit=1)[0]
    return not mantissa.startswith("-") and mantissa.strip("+0.") != ""


def _as_power(unit_text: str, kind_name: str) -> str | None:
    """'s^-1' for '1/s' (which reads as 1 and '/s') where that is a unit of ``kind_name``."""
    reciprocal = _RECIPROCAL.fullmatch(unit_text)
    if reciprocal is None:
        return None
    power = f"{reciprocal[1]}^-1"
    return power if _of_kind(power, kind_name) else None


def measured_of_kind(measured: Measured, kind_name: str) -> bool:
    """Whether ``measured``, given as one (:meth:`calc.motor.Motor.replace` passes the
    motor's own), is what :func:`parse_quantity` makes of a quantity of ``kind_name``: a
    finite value in a unit of that kind, at the unit's own scale, within
    :data:`UNIT_SCALES`."""
    if not math.isfinite(measured):
        return False
    try:
        facts = _memo.facts(measured.unit)  # a dictionary's look-up for a unit parsed
    except Exception:  # pint raises many types for text it cannot read
        return False
    scale = measured.scale
    return (
        facts.kind == kind_name
        and facts.scale == scale
        and UNIT_SCALES[0] <= scale <= UNIT_SCALES[1]
    )


def of_another_kind(value: object, kind_name: str | None, plain: str) -> str | None:
    """What is wrong with ``value``, given in Python where a quantity of ``kind_name`` (a
    key of :data:`KINDS`) is taken in SI units, if it is a :class:`Measured` of another
    kind ('50 um' for a velocity) -- a float, so taken at its SI value, whatever it
    measured -- or one with a unit where a plain number belongs (``kind_name`` None;
    ``plain`` says what that is: 'a smoothness target is a plain number, such as 1.6');
    else None."""
    if not isinstance(value, Measured) or not value.unit:
        return None
    if kind_name is None:
        return f"'{value}' has a unit; {plain}"
    if measured_of_kind(value, kind_name):  # as Motor.replace takes one: no text read
        return None
    try:
        parse_quantity(str(value), kind_name)
    except ValueError as error:
        return str(error)
    return None


def _of_kind(unit_text: str, kind_name: str) -> bool:
    """Whether ``unit_text``, a fix to suggest, is a unit of ``kind_name``."""
    try:
        return _memo.facts(unit_text).kind == kind_name
    except Exception:  # pint raises many types for text it cannot read
        return False


_BARE_POWER = re.compile(r"(?<![\w^*])([^\W\d_]+)(-?[0-9]+)(?![\w.])")
"""A name with a power after it but no '^': 's-1' and 's2' of 'm s-1', 'm/s2'."""


def _with_caret(unit_text: str, kind_name: str) -> str | None:
    """'m s^-2' for 'm s-2' (powers as SI documents write them, raised), 'm/s^2' for
    'm/s2', where that is a unit of ``kind_name``; else None."""
    raised = _BARE_POWER.sub(r"\1^\2", unit_text)
    if raised == unit_text or _flaw(raised) is not None:
        return None
    return raised if _of_kind(raised, kind_name) else None


def _unit_facts(unit_text: str, value: str, hint: str, kind_name: str) -> UnitFacts:
    flaw = _flaw(unit_text)
    power = _as_power(unit_text, kind_name) if flaw == "" else None
    if power is not None:
        raise ValueError(
            f"'{value}': cannot read the unit '{unit_text}'; write it as a power, '{power}'; {hint}"
        )
    if flaw == "":
        raised = _with_caret(unit_text, kind_name)
        if raised is not None:  # 'm s-2'
            hint = f"write a power with '^', '{raised}'; {hint}"
        raise ValueError(f"'{value}': cannot read the unit '{unit_text}'; {hint}")
    if flaw is not None:
        raise ValueError(f"'{value}': the unit '{unit_text}' has {flaw}; {hint}")
    try:
        return _memo.facts(unit_text)
    except Exception as exc:  # pint raises many types for text it cannot read
        names = getattr(exc, "unit_names", None)  # of pint's UndefinedUnitError
        name = names[0] if isinstance(names, (tuple, list)) and names else names
        # a name not in the text is pint's spelling of it ('°m' as 'degreem'): not said
        if not isinstance(name, str) or name not in unit_text:
            raise ValueError(f"'{value}': cannot read the unit '{unit_text}'; {hint}") from None
        inside = "" if name == unit_text else f" in '{unit_text}'"
        raised = _with_caret(unit_text, kind_name)
        if raised is not None:  # 'm/s2'
            hint = f"write a power with '^', '{raised}'; {hint}"
        raise ValueError(f"'{value}': unknown unit '{name}'{inside}; {hint}") from None


def _flaw(unit_text: str) -> str | None:
    """What makes ``unit_text`` no unit expression (names, ``*``, ``/``, parentheses, one
    whole power after a name or a parenthesis): '' for a character that starts no token
    of :data:`_UNIT_TOKEN`, None if it is one."""
    position, depth = 0, 0
    last, before = "", "start"  # the last token, and what it was: start, unit, power, ...
    while position < len(unit_text):
        token = _UNIT_TOKEN.match(unit_text, position)
        if token is None or token.end() == position:
            return "" if unit_text[position:].strip() else None
        position, kind, text = token.end(), token.lastgroup, token[0].strip()
        if kind == "raise":
            return f"'{text}' without a whole power from -99 to 99 after it, such as 2"
        if kind in ("power", "superscript"):
            exponent = re.sub(r"[^-+\d]", "", text.translate(_SUPERSCRIPT_DIGITS))
            if not re.fullmatch(r"[-+]?\d+", exponent):
                return f"'{text}', which is not a whole power such as ² or ⁻¹"
            magnitude = exponent.lstrip("+-").lstrip("0")  # int() reads 4300 digits at most
            if len(magnitude) > len(str(MAX_POWER)) or int(magnitude or 0) > MAX_POWER:
                return f"the power '{text}', out of range; a power is from -99 to 99"
            if before == "power":
                return "a power of a power"
            if before != "unit":
                return f"the power '{text}' without a unit before it"
            if int(exponent) == 0:
                return f"the power '{text}', which leaves no unit"
            if re.fullmatch(r"[-+]?0\d+", exponent):  # pint cannot read 01
                return f"the power '{text}' with a leading zero; write the power as {int(exponent)}"
            kind = "power"
        elif kind == "operator":
            if before in ("start", "operator", "open"):
                return f"'{text}' without a unit before it"
        elif kind == "open":
            depth += 1
        elif kind == "close":
            if depth == 0:
                return "a ')' without a '(' before it"
            if before == "open":
                return "'()' with no unit inside"
            if before == "operator":
                return f"'{last}' without a unit after it"
            depth, kind = depth - 1, "unit"
        else:
            kind = "unit"
        last, before = text, str(kind)
    if depth:
        return "a '(' without a ')' after it"
    if before == "operator":
        return f"'{last}' without a unit after it"
    return None


_SUPERSCRIPTS = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def pretty_unit(unit: str) -> str:
    """A unit as typeset: 'um' -> 'µm', 'm/s^2' -> 'm/s²', 'deg' -> '°', 'g*cm' -> 'g·cm';
    micro as the micro sign µ (U+00B5) that the tool's own units are written with, also
    where the file wrote the Greek letter μ (U+03BC).

    Examples
    --------
    >>> pretty_unit("um"), pretty_unit("m/s^2"), pretty_unit("m/s**2"), pretty_unit("deg")
    ('µm', 'm/s²', 'm/s²', '°')
    >>> pretty_unit("\u03bcs") == "\u00b5s"
    True
    >>> pretty_unit("meter / second ** 2")  # as pint writes a quantity given from Python
    'meter / second²'
    """
    power = r"\s*(?:\*\*|\^)\s*\(?\s*(-?\d+)\s*\)?"  # spaced too: 's ** 2', 's ^ -2'
    text = re.sub(power, lambda m: m.group(1).translate(_SUPERSCRIPTS), unit)
    text = re.sub(r"\bu(?=[a-zA-Z]+\b)", "µ", text).replace("\u03bc", "\u00b5")
    text = re.sub(r"\s*\*\s*", "·", text)
    return "°" if text.strip() in ("deg", "degree", "degrees") else text


# The units a result is shown in where the file's unit reads badly (readable_unit): a
# base unit, the SI value of one of it, and the powers of ten of the prefixes it takes
# in a datasheet or a calculator (no ks, no Mg: a time beyond seconds, a mass beyond
# kilograms, stay as written).
_PREFIX_FAMILIES: dict[str, tuple[float, tuple[int, ...]]] = {
    "m": (1.0, (-12, -9, -6, -3, 0, 3)),
    "m/s": (1.0, (-9, -6, -3, 0, 3)),
    "g": (1e-3, (-9, -6, -3, 0, 3)),
    "N": (1.0, (-9, -6, -3, 0, 3, 6)),
    "s": (1.0, (-12, -9, -6, -3, 0)),
    "Hz": (1.0, (-3, 0, 3, 6, 9)),
}
_PREFIX_POWERS = {
    "p": -12, "n": -9, "u": -6, "µ": -6, "μ": -6, "m": -3, "c": -2, "d": -1, "": 0,
    "k": 3, "M": 6, "G": 9,
}  # fmt: skip
_PREFIX_OF_POWER = {-12: "p", -9: "n", -6: "u", -3: "m", 0: "", 3: "k", 6: "M", 9: "G"}
# a number reads well with at most two zeros after the decimal point (0.00353, not
# 0.0003531) and at most six whole digits (352119, not 3521190): as 'in full' writes it
READABLE = (1e-3, 1e6)


def reads_well(number: float) -> bool:
    """Whether ``number`` (in the unit it is shown in) reads at a glance: 0 or 1e-3 <=
    |number| < 1e6; an infinity or a NaN, which no unit mends, counts as read."""
    return not math.isfinite(number) or number == 0 or READABLE[0] <= abs(number) < READABLE[1]


def readable_unit(unit: str, scale: float, values: Iterable[float]) -> tuple[str, float]:
    """The unit and its SI scale to show ``values`` (SI) in together: ``unit`` (of SI
    value ``scale``, as a file wrote it) where each reads well in it (:func:`reads_well`),
    else the same unit with the prefix nearest to the written one in which the fewest
    read badly ('mm' -> 'um' for 0.0003531 mm; 'Hz' -> 'MHz' for 35211900 Hz). A unit
    without such prefixes ('rpm', 'm/s^2', 'deg', 'min') is kept whatever the values.

    Examples
    --------
    >>> readable_unit("mm", 1e-3, [3.531e-7])
    ('um', 1e-06)
    >>> readable_unit("mm", 1e-3, [3.531e-6, 1e-3]), readable_unit("Hz", 1.0, [3.52e9])
    (('mm', 0.001), ('MHz', 1000000.0))
    >>> readable_unit("m/s^2", 1.0, [1e18]), readable_unit("um", 1e-6, [1.5e-15])
    (('m/s^2', 1.0), ('pm', 1e-12))
    """
    numbers = [float(v) for v in values]

    def badly(one: float) -> int:
        return sum(not reads_well(n / one) for n in numbers)

    if not badly(scale):
        return unit, scale
    for base, (base_scale, powers) in _PREFIX_FAMILIES.items():
        prefix = unit[: len(unit) - len(base)] if unit.endswith(base) else None
        if prefix is None or prefix not in _PREFIX_POWERS:
            continue
        written = _PREFIX_POWERS[prefix]
        if not math.isclose(scale, base_scale * 10.0**written, rel_tol=1e-12):
            continue  # another unit spelt alike
        scales = {p: float(Decimal(repr(base_scale)).scaleb(p)) for p in powers}
        best = min(powers, key=lambda p: (badly(scales[p]), abs(p - written)))
        if badly(scales[best]) < badly(scale):
            return _PREFIX_OF_POWER[best] + base, scales[best]
        return unit, scale
    return unit, scale
