"""`inertia check`: every motor file below some paths, validated and held to its requirements.

A file is

- **OK** when it is valid and a mode meets its requirements and actuator limits (the mode
  of ``requirements.mode`` where one is named), or when it states none;
- **FAIL** when it is valid but no mode (or not the required one) meets them;
- **INVALID** when it cannot be read, parsed or validated (schema, units, physics).

The whole check exits with 0 when every file is OK, 1 when any fails and none is invalid,
2 when any is invalid. The requirements themselves are checked by
:func:`calc.requirements.check_requirements`; this module finds the files, runs it on
each, and renders the results as text, JSON, JUnit XML or GitHub workflow annotations.
"""

from __future__ import annotations

import functools
import itertools
import os
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path
from typing import Any

from calc import heap
from calc.errors import InputError, Problem, one_line, shortened
from calc.files import MOTOR_SUFFIXES, first_time, identity, joined
from calc.modes import Mode
from calc.motor import Direction, Motor, given_instead
from calc.motorfile import load_motor
from calc.requirements import Check, Verdict, check_requirements
from calc.yamlfile import Location

DEFAULT_PATHS = ("motors",)


class Status(StrEnum):
    """The outcome of one file, from best to worst."""

    OK = "ok"
    FAIL = "fail"
    INVALID = "invalid"

    @property
    def exit_code(self) -> int:
        return {"ok": 0, "fail": 1, "invalid": 2}[self.value]


@dataclass(frozen=True)
class Finding:
    """One check of the reported mode, with where its limit is written."""

    direction: Direction
    check: Check
    location: Location | None


@dataclass(frozen=True)
class FileResult:
    """One motor file, checked."""

    file: str
    """The file as shown in messages (as found below the path given)."""
    status: Status
    seconds: float
    verdict: Verdict | None = None
    problems: tuple[Problem, ...] = ()

    @property
    def motor(self) -> Motor | None:
        return self.verdict.motor if self.verdict else None

    @functools.cached_property
    def meeting(self) -> tuple[Mode, ...]:
        """The modes that meet every check, fastest first, each counted with its slower
        direction where both are checked (as the datasheet recommends a mode), modes
        that tie in the ranking's order."""
        verdict = self.verdict
        if verdict is None:
            return ()
        return verdict.fastest_first(verdict.meeting)

    @functools.cached_property
    def mode(self) -> Mode | None:
        """The mode reported: the fastest that meets the checks, else the closest."""
        if self.verdict is None or not self.verdict.has_requirements:
            return None
        return self.meeting[0] if self.meeting else self.verdict.closest

    @functools.cached_property
    def findings(self) -> tuple[Finding, ...]:
        """Every check of the reported mode, in each direction checked."""
        if self.verdict is None or self.mode is None:
            return ()
        motor = self.verdict.motor
        keys = motor.source.document.keys if motor.source else {}
        return tuple(
            # a limit changed in Python (Motor.replace) is not where the file writes its own
            Finding(
                v.direction,
                c,
                None if motor.varies(c.field) else keys.get(tuple(c.field.split("."))),
            )
            for v in self.verdict.of(self.mode)
            for c in v.checks
        )

    @property
    def failures(self) -> tuple[Finding, ...]:
        return tuple(f for f in self.findings if not f.check.passed)


def discover(path: str, unreadable: list[OSError] | None = None) -> list[str]:
    """The motor files a path names: itself, or those below it when it is a directory.

    A path that is not a directory is taken as a file, whatever its name (a missing one
    gives its INVALID line when checked). Below a directory every entry named *.yaml or
    *.yml is taken, in sorted order -- a directory or a broken link so named too, so that
    it is reported rather than skipped. Names starting with a dot (editor lock files,
    .git) are skipped; symbolic links to directories are not followed. A directory that
    cannot be read (``path`` or one below it) is added to ``unreadable``.
    """
    if not os.path.isdir(path):
        return [path]
    found = []
    onerror = None if unreadable is None else unreadable.append
    below = [path]
    while below:
        # os.walk one folder at a time, those below it on a stack: Python 3.11's os.walk
        # recurses a level deeper for each folder, a RecursionError below some 990 of them
        for folder, folders, files in itertools.islice(os.walk(below.pop(), onerror=onerror), 1):
            for name in sorted([*files, *folders]):
                if not name.startswith(".") and name.lower().endswith(MOTOR_SUFFIXES):
                    found.append(joined(folder, name))
            inner = (joined(folder, f) for f in folders if not f.startswith("."))
            below.extend(sorted((f for f in inner if not os.path.islink(f)), reverse=True))
    return found


def check_file(path: str) -> FileResult:
    """Load one motor file and check its requirements; never raises for a bad file."""
    start = time.perf_counter()
    shown = one_line(path)  # a file name with a line break must not break the report
    try:
        motor = load_motor(Path(path), shown=shown)
    except InputError as exc:
        return FileResult(shown, Status.INVALID, time.perf_counter() - start, None, exc.problems)
    verdict = check_requirements(motor)
    status = Status.OK if verdict.passed else Status.FAIL
    return FileResult(shown, status, time.perf_counter() - start, verdict)


_UNEXPANDED = (
    "no such file; a pattern such as *.yaml is not expanded here: name the folder, and "
    "every motor file below it is checked"
)


_NO_DEFAULT_FOLDER = (
    "no such folder here; it is what is checked when no path is given: name the motor "
    "files or folders to check, such as 'inertia check my-motor.yaml'"
)


def _invalid(path: str, message: str) -> FileResult:
    """A path given or found that is INVALID as a whole, not as a motor file."""
    shown = one_line(path)
    return FileResult(shown, Status.INVALID, 0.0, None, (Problem(message, shown),))


def check(paths: Sequence[str | os.PathLike[str]] = DEFAULT_PATHS) -> list[FileResult]:
    """Check every motor file below ``paths``, each once, and each directory once. A
    directory without one is INVALID, as are a directory that cannot be read and a path
    that does not exist (a pattern such as ``*.yaml`` among them: none is expanded)."""
    if isinstance(paths, (str, os.PathLike)):  # a str is a sequence of its letters
        raise TypeError(
            f"paths: expected a sequence of paths, not {given_instead(paths)}; "
            f"give a list of them, [{shortened(repr(os.fspath(paths)))}]"
        )
    # The libraries' objects from start-up (pydantic's schemas, numpy, ruamel) never
    # become garbage; frozen, the cyclic collector stops walking them again and again,
    # which cost a fifth of the time of a large check.
    with heap.frozen():
        seen: set[tuple[int, int] | str] = set()  # files checked, folders searched
        found = _found([os.fspath(p) for p in paths], paths is DEFAULT_PATHS, seen)
        # a file and a symbolic link to it, both found below the paths (in one folder or
        # two): the file under its own name, which a change to it shows, as do the
        # annotations at its lines; a link named as a path is taken as named
        own = {identity(f) for _, files in found for f in files if not os.path.islink(f)}
        results = []
        for entry, files in found:
            if isinstance(entry, FileResult):
                results.append(entry)
            for file in files:
                if file != entry and os.path.islink(file) and identity(file) in own:
                    continue
                if first_time(seen, file):  # a file below two of the paths, or linked to, once
                    results.append(check_file(file))
        return results


def _found(
    paths: list[str], defaulted: bool, seen: set[tuple[int, int] | str]
) -> list[tuple[FileResult | str, list[str]]]:
    """Each path with the motor files found below it, or a path INVALID as a whole (a
    pattern, a folder without motor files or that cannot be read) with none: each folder
    searched once and each such path said once, the folders and patterns met added to
    ``seen``. ``defaulted``: the paths are the tool's guess, no path having been given."""
    found: list[tuple[FileResult | str, list[str]]] = []
    unread: set[tuple[int, int] | str] = set()  # folders reported as unreadable
    for given in paths:
        if defaulted and not os.path.lexists(given):
            found.append((_invalid(given, _NO_DEFAULT_FOLDER), []))
            continue
        if os.path.isdir(given):
            if not first_time(seen, given):  # a folder given twice ('motors motors/') is one
                continue
        elif not os.path.lexists(given) and any(c in given for c in "*?["):
            # a pattern no shell expanded: cmd.exe's, one in quotes or in a CI job's list
            if first_time(seen, given):  # said once, as a missing file named twice is
                found.append((_invalid(given, _UNEXPANDED), []))
            continue
        unreadable: list[OSError] = []
        files = discover(given, unreadable)
        for exc in unreadable:
            if not first_time(unread, str(exc.filename)):  # below one path, named as another
                continue
            message = f"cannot read the directory: {exc.strerror}"
            found.append((_invalid(str(exc.filename), message), []))
        if not files and not unreadable:
            suffixes = ", ".join("*" + s for s in MOTOR_SUFFIXES)
            found.append((_invalid(given, f"no motor files ({suffixes}) below this folder"), []))
        found.append((given, files))
    return found


def exit_code(results: Iterable[FileResult]) -> int:
    """0 when every file is OK, 1 when one fails, 2 when one is invalid."""
    return max((r.status.exit_code for r in results), default=0)


# --- renderings ---------------------------------------------------------------------------


def _failures_shown(
    result: FileResult, findings: Iterable[Finding]
) -> list[tuple[Finding, str, str]]:
    """The failing ``findings`` as (finding, direction tag, what failed): where the file
    asks for both directions, a failure tagged with its direction, or once as ' (both
    directions)' where it is the same in both (a level rod, g·sin γ = 0)."""
    groups: dict[tuple[str, str], list[Finding]] = {}
    for finding in findings:
        groups.setdefault((finding.check.field, finding.check.describe()), []).append(finding)
    asked = len(result.verdict.directions) if result.verdict is not None else 1
    shown = []
    for (_, described), group in groups.items():
        if asked == 1:
            tag = ""
        elif len(group) == asked:
            tag = " (both directions)"
        else:
            tag = f" ({group[0].direction})"
        shown.append((group[0], tag, described))
    return shown


def _failure_texts(result: FileResult) -> list[tuple[Finding, str]]:
    """Each failure of ``result`` as 'field (direction): what failed', with its finding."""
    return [
        (finding, f"{finding.check.field}{tag}: {described}")
        for finding, tag, described in _failures_shown(result, result.failures)
    ]


def summary(results: Sequence[FileResult]) -> str:
    """'3 files: 1 OK, 1 FAIL, 1 INVALID'."""
    counts = ", ".join(f"{sum(r.status is s for r in results)} {s.name}" for s in Status)
    return f"{len(results)} file{'' if len(results) == 1 else 's'}: {counts}"


def render_text(results: Sequence[FileResult]) -> str:
    """A line per file, then a summary line.

    ``OK      FILE: MODE meets the requirements``, ``FAIL    FILE: ...`` with every failing
    check and its value and limit in the file's units, ``INVALID FILE:LINE:COL: message``
    (further problems of the same file follow on indented lines).
    """
    lines = []
    for result in results:
        tag = f"{result.status.name:<7} "
        if result.status is Status.INVALID:
            first, *rest = result.problems
            lines.append(f"{tag}{first}")
            lines.extend(f"{' ' * len(tag)}{problem}" for problem in rest)
            continue
        mode = result.mode
        if mode is None:
            named = result.verdict.required_mode if result.verdict else None
            text = "valid; it states no requirements or actuator limits" + (
                f" to hold {named} (requirements.mode) to" if named else ""
            )
        elif result.status is Status.OK:
            others = [str(m) for m in result.meeting[1:]]
            also = f" (also met by {', '.join(others)})" if others else ""
            text = f"{mode} meets the requirements{also}"
        else:
            required = result.verdict is not None and result.verdict.required_mode is not None
            who = f"{mode} (required)" if required else f"no mode meets them; closest {mode}"
            if not required and result.verdict is not None:
                tied = [str(m) for m in result.verdict.closest_modes[1:]]
                who += f" (as close: {', '.join(tied)})" if tied else ""
            text = f"{who}: " + "; ".join(text for _, text in _failure_texts(result))
        lines.append(f"{tag}{result.file}: {text}")
    lines.append(summary(results))
    return "\n".join(lines) + "\n"


def _problem_dict(problem: Problem) -> dict[str, Any]:
    return {
        "file": problem.file,
        "line": problem.line,
        "column": problem.column,
        "field": problem.field,
        "message": problem.message,
        "text": str(problem),
    }


def _file_dict(result: FileResult) -> dict[str, Any]:
    motor = result.motor
    return {
        "file": result.file,
        "status": str(result.status),
        "name": motor.name if motor else None,
        "mode": str(result.mode) if result.mode else None,
        "required_mode": str(result.verdict.required_mode)
        if result.verdict and result.verdict.required_mode
        else None,
        "meeting": [str(m) for m in result.meeting],
        "directions": list(result.verdict.directions) if result.verdict else [],
        "checks": [
            {
                "field": f.check.field,
                "line": f.location.line if f.location else None,
                "column": f.location.column if f.location else None,
                "direction": f.direction,
                "quantity": f.check.quantity,
                "bound": f.check.bound,
                "value": f.check.value,
                "limit": f.check.limit,
                "unit": f.check.unit,
                "value_in_unit": f.check.value / f.check.scale,
                "limit_in_unit": f.check.limit_in_unit,
                "passed": f.check.passed,
                "message": f.check.describe(as_written=True),  # JSON: the file's unit
            }
            for f in result.findings
        ],
        "problems": [_problem_dict(p) for p in result.problems],
    }


def to_dict(results: Sequence[FileResult]) -> dict[str, Any]:
    """The JSON of `inertia check --format json`: values and limits in SI base units, and
    again in the unit the file wrote the limit in (``unit``, ``*_in_unit``)."""
    return {
        "files": [_file_dict(r) for r in results],
        "summary": {
            "files": len(results),
            **{str(s): sum(r.status is s for r in results) for s in Status},
        },
        "exit_code": exit_code(results),
    }


# U+FFFE and U+FFFF, which a file name may hold, are no characters of XML: ElementTree
# writes them as they are, and a reader then refuses the whole report
_NOT_XML = {code: f"\\u{code:04x}" for code in (0xFFFE, 0xFFFF)}


def render_junit(results: Sequence[FileResult]) -> str:
    """JUnit XML: a test suite per file; in it a test case 'valid' (an <error> when the
    file is invalid) and one per requirement or actuator limit (a <failure> when the
    reported mode does not meet it)."""
    import xml.etree.ElementTree as ET

    root = ET.Element("testsuites", name="inertia check")
    totals = {"tests": 0, "failures": 0, "errors": 0}
    for result in results:
        suite = ET.SubElement(root, "testsuite", name=result.file, file=result.file)
        counts = {"tests": 1, "failures": 0, "errors": 0}
        valid = ET.SubElement(
            suite, "testcase", name="valid", classname=result.file, file=result.file,
            time=f"{result.seconds:.6f}",
        )  # fmt: skip
        if result.status is Status.INVALID:
            counts["errors"] += 1
            first = result.problems[0]
            error = ET.SubElement(valid, "error", message=str(first), type="invalid")
            error.text = "\n".join(str(p) for p in result.problems)
            if first.line is not None:
                valid.set("line", str(first.line))
        by_field: dict[str, list[Finding]] = {}
        for finding in result.findings:
            by_field.setdefault(finding.check.field, []).append(finding)
        for field, findings in by_field.items():
            counts["tests"] += 1
            case = ET.SubElement(
                suite, "testcase", name=field, classname=result.file, file=result.file,
                time="0",
            )  # fmt: skip
            if findings[0].location is not None:
                case.set("line", str(findings[0].location.line))
            failed = [f for f in findings if not f.check.passed]
            if failed:
                counts["failures"] += 1
                texts = [f"{result.mode}{tag}: {described}"
                         for _, tag, described in _failures_shown(result, failed)]  # fmt: skip
                failure = ET.SubElement(case, "failure", message=texts[0], type="requirement")
                failure.text = "\n".join(texts)
        for key, value in counts.items():
            suite.set(key, str(value))
            totals[key] += value
        suite.set("skipped", "0")
        suite.set("time", f"{result.seconds:.6f}")
    for key, value in totals.items():
        root.set(key, str(value))
    root.set("time", f"{sum(r.seconds for r in results):.6f}")
    ET.indent(root)
    text = ET.tostring(root, "unicode").translate(_NOT_XML)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + text + "\n"


def _escape_data(text: str) -> str:
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def _escape_property(text: str) -> str:
    return _escape_data(text).replace(":", "%3A").replace(",", "%2C")


def _annotation(title: str, message: str, file: str, line: int | None, col: int | None) -> str:
    properties = [f"file={_escape_property(file)}"]
    if line is not None:
        properties.append(f"line={line}")
        if col is not None:
            properties.append(f"col={col}")
    properties.append(f"title={_escape_property(title)}")
    return f"::error {','.join(properties)}::{_escape_data(message)}"


def render_github(results: Sequence[FileResult]) -> str:
    """GitHub workflow commands: an ``::error`` per failing requirement, at its line, and
    per problem of an invalid file; then the summary as a plain log line."""
    lines = []
    for result in results:
        if result.status is Status.INVALID:
            for p in result.problems:
                message = f"{p.field_shown}: {p.message}" if p.field else p.message
                lines.append(
                    _annotation("invalid motor file", message, p.file or result.file,
                                p.line, p.column)
                )  # fmt: skip
        for finding, text in _failure_texts(result):
            where = finding.location
            message = f"{result.mode}: {text}"
            lines.append(
                _annotation("requirement not met", message, result.file,
                            where.line if where else None, where.column if where else None)
            )  # fmt: skip
    lines.append(f"inertia check: {summary(results)}")
    return "\n".join(lines) + "\n"
