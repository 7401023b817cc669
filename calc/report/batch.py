"""Datasheets of many motors at once: `inertia datasheet MOTOR.yaml|DIR ...`.

- Inputs are motor files and directories in any mix; a directory stands for the
  ``*.yaml`` and ``*.yml`` files directly in it, in name order. A file named twice is
  made once.
- Every motor file is read first; a bad one is reported (``FILE:LINE:COL: field:
  message``, on stderr) and skipped, the others are still made, and the exit code is 2
  at the end. A motor that a bug of inertia-calc stops, in reading it or in making its
  datasheet, is reported with the traceback and skipped too; the exit code is then 1.
- The datasheets are made by worker processes (default: one per core); a progress bar
  is shown on a terminal only.
- Output names are slugs of the motor names (``Hunstig 2013 test motor`` ->
  ``hunstig-2013-test-motor.html``): letters, digits and hyphens only, so nothing taken
  from a motor file can name a path outside OUTDIR. Names that collide get ``-2``,
  ``-3`` in input order; ``index`` is kept for the index, and the names Windows takes
  for devices (``con``, ``nul``, ``com1``, ...) get ``-2`` too.
- Every file is written atomically: to a temporary file in OUTDIR, then renamed, so an
  interrupted run leaves no partial file. A motor's formats are all made before any is
  written.
- Ctrl-C lets the workers finish the datasheets in hand and starts no other; a second
  one stops them at once (see :func:`_stoppable`). Stopped, the batch says how many
  motors' datasheets it wrote (see :func:`_stopped`).
- A file in OUTDIR is replaced only if inertia-calc made it (an HTML page that says so
  in its generator meta tag, a PDF whose Creator says so), or with ``force``; otherwise
  its motor is reported and skipped; so is one put there while the datasheets are made,
  looked for again just before they are written. OUTDIR is created only when there is
  something to write in it.
- ``index.html`` compares the motors and links their datasheets; it is written when the
  inputs name more than one motor file or a directory.
"""

from __future__ import annotations

import ctypes
import dataclasses
import datetime as dt
import gc
import multiprocessing
import multiprocessing.connection
import multiprocessing.context
import os
import re
import signal
import sys
import threading
import time
import traceback
import unicodedata
from collections.abc import Callable, Iterable, Iterator, Sequence, Set
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import AbstractContextManager, ExitStack, contextmanager, nullcontext, suppress
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn, TextIO

from calc import heap, interrupts
from calc.errors import INSTALL_A_FONT, InputError, Problem, characters, nearest
from calc.files import (
    MOTOR_SUFFIXES,
    current_folder_deleted,
    first_time,
    identity,
    is_folder,
    joined,
    made_here,
    matplotlib_folder,
    missing_folders,
    nearest_existing,
    no_folder,
    remove_staged,
    write_all_atomic,
    write_atomic,
)
from calc.interrupts import STOPPING, TERMINATING
from calc.templating import cut_at_word

if TYPE_CHECKING:
    from calc.report.context import IndexEntry

FORMATS = ("html", "pdf")
WINDOWS_DEVICES = frozenset(
    {"con", "prn", "aux", "nul", *(f"{port}{n}" for port in ("com", "lpt") for n in range(10))}
)
"""Names that Windows takes for a device with any extension (``nul.html`` is the null
device, not a file in OUTDIR): not the name of a datasheet there, nor on a share or a
copy that Windows reads."""
RESERVED = frozenset({"index"}) | WINDOWS_DEVICES
SLUG_LENGTH = 80


def default_jobs() -> int:
    """The number of cores this process may use: those it may run on, and no more than
    the CPU quota of its control group allows (:func:`cpu_quota`). A container limited
    to 2 CPUs on a machine of 64 (``docker run --cpus 2``, a Kubernetes CI runner's
    limit) saw 64, and a batch of 50 motors started 50 workers of about 130 MB each,
    which took turns on 2 cores where memory lasted and were killed where it did not."""
    if hasattr(os, "process_cpu_count"):  # Python >= 3.13
        cores = os.process_cpu_count() or 1
    elif hasattr(os, "sched_getaffinity"):
        cores = len(os.sched_getaffinity(0)) or 1
    else:
        cores = os.cpu_count() or 1
    quota = cpu_quota()
    return cores if quota is None else max(1, min(cores, quota))


def cpu_quota(
    root: Path = Path("/sys/fs/cgroup"), membership: Path = Path("/proc/self/cgroup")
) -> int | None:
    """The CPUs that the CPU quota of this process's control group allows, rounded up
    (quota / period); None where none is set, or none can be read (no Linux).

    The least of the quotas of the process's group (as ``membership`` names it) and of
    each group above it, whose limits all hold: cgroup v2's ``cpu.max``, v1's
    ``cpu.cfs_quota_us`` over ``cpu.cfs_period_us`` in the ``cpu`` hierarchy. In a
    container the group's path is the host's, and the file system's top is the
    container's own group, which is read where the path is not there.
    """
    try:
        groups = membership.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError):
        return None
    limits = []
    for line in groups:
        controllers, _, path = line.partition(":")[2].partition(":")
        if controllers and "cpu" not in controllers.split(","):
            continue
        top = root if not controllers else root / "cpu"
        group = top / path.strip().lstrip("/")
        for folder in (group, *group.parents):
            if controllers:  # v1
                quota = folder / "cpu.cfs_quota_us", folder / "cpu.cfs_period_us"
                limits.append(_quota_over_period(*quota))
            else:
                limits.append(_quota_over_period(folder / "cpu.max"))
            if folder == top:
                break
    found = [limit for limit in limits if limit is not None]
    return min(found) if found else None


def _quota_over_period(quota: Path, period: Path | None = None) -> int | None:
    """The CPUs of a quota and its period, rounded up: both in ``quota`` (cgroup v2's
    'QUOTA PERIOD', or 'max PERIOD' for none) or each in its own file (v1: a quota of -1
    for none); None where there is none, or no file."""
    try:
        words = quota.read_text(encoding="ascii").split()
        if period is not None:
            words += period.read_text(encoding="ascii").split()
        allowed, per = (int(word) for word in words)
    except (OSError, UnicodeDecodeError, ValueError):  # none there, 'max', not two numbers
        return None
    return -(-allowed // per) if allowed > 0 and per > 0 else None


def parse_formats(text: str, field: str = "--format") -> tuple[str, ...]:
    """'html,pdf' -> ('html', 'pdf'), in any case and order; InputError for anything else,
    which names the formats it does not know as they were written ('XML', not 'xml')."""
    written = [part.strip() for part in text.split(",") if part.strip()]
    wanted = [part.lower() for part in written]
    unknown = [part for part in written if part.lower() not in FORMATS]
    if not wanted:
        raise InputError.single(
            f"'{text}' names no format; give html, pdf or html,pdf", field=field
        )
    if unknown:
        shown = ", ".join(f"'{u}'" for u in unknown)
        what = "is not a datasheet format" if len(unknown) == 1 else "are not datasheet formats"
        raise InputError.single(
            f"{shown} {what}; give html, pdf or html,pdf{_formats_offered(wanted)}",
            field=field,
        )
    return tuple(f for f in FORMATS if f in wanted)


def _formats_offered(wanted: list[str]) -> str:
    """The offer "; did you mean 'html,pdf'?" for formats of which some are misspelt ('htm,pdf'):
    the list with each misspelt one as the format nearest it (:func:`nearest`), as a
    misspelt choice of another option is offered; '' where one is near no format."""
    choices = [[format_] for format_ in FORMATS]
    offers = [[part] if part in FORMATS else nearest(part, choices) for part in wanted]
    if not all(offers):
        return ""
    return f"; did you mean '{','.join(offer[0] for offer in offers)}'?"


def check_jobs(jobs: int, field: str = "--jobs") -> int:
    """Raise InputError unless jobs >= 1."""
    if jobs < 1:
        raise InputError.single(
            f"{jobs} is not a number of worker processes; give 1 or more "
            f"(default: all {default_jobs()} cores)",
            field=field,
        )
    return jobs


# Latin letters without a decomposition (NFKD leaves them whole, so they would be lost)
_SPELT_OUT = str.maketrans(
    {
        "ß": "ss", "ẞ": "SS", "æ": "ae", "Æ": "AE", "œ": "oe", "Œ": "OE", "ø": "o", "Ø": "O",
        "ł": "l", "Ł": "L", "đ": "d", "Đ": "D", "ð": "d", "Ð": "D", "þ": "th", "Þ": "Th",
        "ħ": "h", "Ħ": "H", "ı": "i", "ŀ": "l", "Ŀ": "L", "ŧ": "t", "Ŧ": "T",
        "µ": "u", "μ": "u",  # micro sign, Greek mu: micro as in '25 um' (dropped, 25 m)
    }
)  # fmt: skip
_GREEK = "[\u0370-\u03bb\u03bd-\u03ff\u1f00-\u1fff]"  # Greek letters, accented too, but mu
_GREEK_WORD_MU = re.compile(f"(?<={_GREEK})[µμ]|[µμ](?={_GREEK})")
"""A mu beside another Greek letter: a letter of a Greek word, dropped with the others,
not micro ('Γωνιακή βαθμίδα' gave the slug 'u')."""


def slugify(text: str) -> str:
    """A file name from a motor name: ASCII letters, digits and hyphens.

    Examples
    --------
    >>> slugify("Hunstig 2013 test motor"), slugify("../../etc/passwd"), slugify("Ångström 5")
    ('hunstig-2013-test-motor', 'etc-passwd', 'angstrom-5')

    Latin letters that do not decompose into a letter and marks are spelt out, and micro
    as in units:

    >>> slugify("Straße Øresund Æther Łódź Þór"), slugify("Stage 25 µm")
    ('strasse-oresund-aether-lodz-thor', 'stage-25-um')

    but not the mu of a Greek word, which is dropped as its other letters are:

    >>> slugify("Γωνιακή βαθμίδα"), slugify("βαθμίδα 5 μm")
    ('', '5-um')

    A slug longer than ``SLUG_LENGTH`` is cut at the last word end within it where that
    keeps at least half of it, else at the limit (a name 'X ' and 100 letters gave 'x'):

    >>> slugify("X " + "a" * 100) == "x-" + "a" * 78
    True
    """
    spelt = _GREEK_WORD_MU.sub("", text).translate(_SPELT_OUT)
    ascii_text = unicodedata.normalize("NFKD", spelt).encode("ascii", "ignore").decode()
    slug = re.sub(r"[^a-z0-9]+", "-", ascii_text.lower()).strip("-")
    return cut_at_word(slug, SLUG_LENGTH, sep="-")


NOT_REPLACED = "not replaced (move it away, choose another -o, or give --force to replace it)"


def _kept(path: str, reason: str, owner: str | None) -> Problem:
    """The problem of a file in the way at ``path``: reported for ``owner``, the motor
    file, if given ('motor.yaml: 'out/m.html' exists ...'), else for the path itself."""
    return Problem(f"'{path}' {reason}", owner) if owner else Problem(reason, path)


Seen = tuple[int, int, int, int] | None
"""A file as :func:`_seen` tells it from another, or from the same file changed."""


def _seen(path: str | Path) -> Seen:
    """What stands at ``path`` (not through a link): its device, inode, size and time of
    change; None where nothing does."""
    try:
        found = os.lstat(path)
    except OSError:
        return None
    return found.st_dev, found.st_ino, found.st_size, found.st_mtime_ns


def _appeared(
    paths: Iterable[str], seen: Sequence[Seen] | None, owner: str | None = None
) -> list[Problem]:
    """A problem for each of ``paths`` where a file that inertia-calc did not make has
    come since the run looked (``seen``, see :func:`_seen`): put there while the
    datasheets were made, it is not replaced either."""
    if seen is None:
        return []
    problems = []
    for path, before in zip(paths, seen, strict=True):
        now = _seen(path)
        if now is None or now == before or made_here(path):
            continue
        reason = (
            f"was put there while the datasheets were made, not by inertia-calc; {NOT_REPLACED}"
        )
        problems.append(_kept(path, reason, owner))
    return problems


@dataclass(frozen=True)
class Job:
    """One motor file to make datasheets of, and where they go."""

    file: str
    """The path as shown in messages and in the datasheet."""
    stem: str
    outputs: tuple[tuple[str, str], ...]
    """(format, path) of each file to write."""
    seen: tuple[Seen, ...] | None = None
    """What stood at each path when the run looked (see :func:`_seen`), each checked
    again just before the files are written; None: anything may be replaced (--force)."""
    tag: str = ""
    """The run's mark in the names of its temporary files (see :func:`_run_tag`)."""


@dataclass(frozen=True)
class Outcome:
    """What a job gave: its index row, or the problems that stopped it."""

    entry: IndexEntry | None = None
    problems: tuple[Problem, ...] = ()
    bug: str | None = None
    """The traceback of an error of inertia-calc's own that stopped the job (see BUG)."""
    notes: tuple[str, ...] = ()
    """What the user should know of datasheets made all the same (see :func:`_boxes`)."""


BUG = (
    "a bug in inertia-calc stopped this datasheet ({error}); the other motors' are made; "
    "please report it with this motor file and the traceback printed with this line"
)
"""The problem of a motor whose datasheet an exception other than a user error stopped:
one such motor no longer ends a batch of fifty, and the traceback is still shown."""


def motor_files(inputs: Sequence[str]) -> list[str | Problem]:
    """The motor files the inputs name, each once, and the problems of directories, each
    once too, in the order of the inputs (a directory's problem where its files would be).

    A path that does not exist or is not a regular file is passed on, so that reading
    it reports why; in a directory, so is every entry named *.yaml or *.yml (a directory,
    a broken link), as `inertia check` reports them. Names starting with a dot (editor
    lock files) are skipped.
    """
    found: list[str | Problem] = []
    seen: set[tuple[int, int] | str] = set()
    folders: set[tuple[int, int] | str] = set()

    def add(shown: str) -> None:
        if first_time(seen, shown):
            found.append(shown)

    for given in inputs:
        if os.path.isdir(given):
            if not first_time(folders, given):  # named twice ('motors motors/'): said once
                continue
            try:
                names = sorted(  # a directory or broken link so named too, to be reported
                    entry.name
                    for entry in os.scandir(given)
                    if entry.name.lower().endswith(MOTOR_SUFFIXES) and entry.name[0] != "."
                )
            except OSError as exc:
                found.append(Problem(f"cannot read the directory: {exc.strerror}", given))
                continue
            if not names:
                found.append(Problem("no motor files (*.yaml, *.yml) in this directory", given))
            for name in names:
                add(joined(given, name))
        else:
            add(given)
    return found


def _read_and_plan(
    found: Sequence[str | Problem],
    out: Path,
    formats: Sequence[str],
    force: bool,
    read: Set[tuple[int, int] | str],
) -> tuple[list[Job], list[Outcome]]:
    """The jobs of the motor files ``found`` (see :func:`motor_files`) that can be made,
    and what stops the others -- a directory's problem, a bad file, a file in the way
    (see :func:`_in_the_way`, of ``force`` and ``read``) -- in the order of the inputs,
    as `inertia check` reports them, where every directory's problem came first, then
    every bad file, then every file in the way."""
    from calc.motorfile import load_motor

    stopped: dict[str, Outcome] = {}
    named: list[tuple[str, str]] = []
    for file in (item for item in found if isinstance(item, str)):
        try:
            named.append((file, load_motor(file).name))
        except InputError as exc:
            stopped[file] = Outcome(problems=exc.problems)
        except Exception as exc:  # a bug in reading it: this file alone is skipped
            stopped[file] = _bug(exc, file)
    todo = []
    for job in plan(named, out, formats):
        in_the_way = _in_the_way((path for _, path in job.outputs), force, read, job.file)
        if in_the_way:
            stopped[job.file] = Outcome(problems=tuple(in_the_way))
            continue
        seen = None if force else _outputs_seen(job)
        todo.append(dataclasses.replace(job, tag=_run_tag(), seen=seen))
    early = [
        Outcome(problems=(item,)) if isinstance(item, Problem) else stopped[item]
        for item in found
        if isinstance(item, Problem) or item in stopped
    ]
    return todo, early


def plan(named: Sequence[tuple[str, str]], outdir: Path, formats: Sequence[str]) -> list[Job]:
    """Jobs for (file, motor name) pairs: unique slug names inside ``outdir``.

    A name that gives no slug (no Latin letters or digits) falls back to the file's
    stem, then to 'motor'.
    """
    taken: set[str] = set(RESERVED)
    jobs = []
    for file, name in named:
        base = slugify(name) or slugify(Path(file).stem) or "motor"
        stem, count = base, 1
        while stem in taken:
            count += 1
            suffix = f"-{count}"  # within SLUG_LENGTH with it
            stem = base[: SLUG_LENGTH - len(suffix)].rstrip("-") + suffix
        taken.add(stem)
        outputs = tuple((f, str(_inside(outdir, f"{stem}.{f}"))) for f in formats)
        jobs.append(Job(file, stem, outputs))
    return jobs


def _inside(outdir: Path, name: str) -> Path:
    """``outdir / name``, checked to be a file directly in ``outdir``."""
    path = outdir / name
    if (os.path.dirname(os.path.normpath(path)) or ".") != os.path.normpath(outdir):
        raise AssertionError(f"output name {name!r} leaves the output directory")  # a bug
    return path


def _unwritable(path: str | Path, exc: OSError, owner: str | None = None) -> Problem:
    reason = f"cannot write '{path}': {exc.strerror or exc}; not written"
    return Problem(reason, owner) if owner else Problem(reason, field="-o")


def make_job(job: Job, date: dt.date) -> Outcome:
    """Make the datasheets of one motor file (in a worker process or not)."""
    from calc.motorfile import load_motor
    from calc.report.context import build_datasheet, index_entry
    from calc.report.render import drawn_as_boxes, render_html, render_pdf

    try:
        motor = load_motor(job.file)
    except InputError as exc:  # changed since it was read first
        return Outcome(problems=exc.problems)
    # An interrupt that WeasyPrint catches while it draws a figure (it goes on without
    # the rest of it), or that is lost in a finalizer, is raised again before anything
    # is written: not a PDF with a figure missing, and a batch that ends as it was told;
    # one that matplotlib's C code turns into a ValueError of its own is not a bug.
    try:
        with interrupts.not_swallowed(*STOPPING), drawn_as_boxes() as boxes:
            sheet = build_datasheet(motor, date=date)
            html = render_html(sheet)
            # Every format is made before any is written: an interrupt while the PDF is
            # made leaves neither new file, not a new HTML beside an old PDF.
            made = [
                (fmt, path, html.encode("utf-8") if fmt == "html" else render_pdf(html))
                for fmt, path in job.outputs
            ]
        written = {fmt: os.path.basename(path) for fmt, path, _ in made}
        entry = index_entry(sheet, written.get("html"), written.get("pdf"))
    except InputError as exc:
        return Outcome(problems=exc.problems)
    except Exception as exc:  # not an interrupt, nor a worker told to stop: those end the batch
        return _bug(exc, job.file)
    appeared = _appeared((path for _, path, _ in made), job.seen, job.file)
    if appeared:
        return Outcome(problems=tuple(appeared))
    try:  # all or none: a full disk at the PDF leaves no new HTML either
        write_all_atomic([(path, data) for _, path, data in made], job.tag)
    except OSError as exc:  # a full disk, a quota, a file system that refuses
        return Outcome(problems=(_unwritable(exc.filename, exc, job.file),))
    pdf = next((str(path) for fmt, path, _ in made if fmt == "pdf"), None)
    outcome = Outcome(entry=entry, notes=(_boxes(job.file, pdf, boxes),) if boxes and pdf else ())
    with interrupts.not_swallowed(*STOPPING):  # their finalizers run here
        gc.collect()  # the datasheet's reference cycles, now: memory stays that of one datasheet
    if _Worker.active and not _Worker.settled:
        # What the first datasheet leaves alive (the figures kept for the next, the
        # libraries' caches: some 30 000 objects) would be walked again by every later
        # collection, a third of its cost. A frozen object is still freed when nothing
        # refers to it any more; only frozen reference cycles stay, those of one datasheet.
        gc.freeze()
        _Worker.settled = True
    return outcome


def _boxes(file: str, pdf: str, chars: Sequence[str]) -> str:
    """The note of a PDF with characters drawn as boxes, for no installed font has them
    (a motor named in Chinese where only DejaVu is installed): the PDF is made, but the
    user would not know that it shows boxes until they look."""
    return (
        f"{file}: '{pdf}': no installed font has {characters(chars)}, drawn as boxes in the "
        f"PDF (the HTML shows them in the reader's fonts); {INSTALL_A_FONT} and make it again"
    )


def _bug(exc: Exception, file: str) -> Outcome:
    """The outcome of a motor file whose datasheet ``exc``, being handled, stopped: a
    bug, reported with its traceback (see BUG)."""
    error = f"{type(exc).__name__}: {exc}" if str(exc) else type(exc).__name__
    return Outcome(problems=(Problem(BUG.format(error=error), file),), bug=traceback.format_exc())


class _Worker:
    """What a worker process knows of itself (set by :func:`_worker_setup`): its heap is
    its own, to freeze for as long as it lives; the threads it holds for Pango until its
    first datasheet; whether it is making a datasheet, and whether it has been told to
    stop."""

    active = False
    settled = False  # what its first datasheet left alive is frozen
    held: threading.Event | None = None  # set: the threads held (_hold_threads) end
    busy = False
    stopped = False


def _worker_setup(
    formats: frozenset[str],
    parent: int,
    ignored: frozenset[int] = frozenset(),
    broken: ctypes.c_bool | None = None,
    ready: multiprocessing.connection.Connection | None = None,
) -> None:
    """Workers leave Ctrl-C to the parent, which lets them finish the datasheet in hand
    or, at a second Ctrl-C, terminates them (see :func:`_stop_worker`); a hang-up is a
    termination too, unless the command ignores it (``ignored``: ``nohup``; a worker
    cannot tell, as it is forked while the parent holds such signals back). They end
    when the parent is gone or sets ``broken``, shared with it, once another worker has
    died (see :func:`_watch_parent`). They collect garbage less often (see
    :func:`_collect_less`) for as long as they live. Each says on ``ready`` that it is
    set up, or why it cannot be, before it takes a job (see :func:`_settle`).

    Where PDFs are made a worker then holds as many threads as Pango starts at once as
    it lays out the first one (:data:`PANGO_THREADS`, see :func:`_hold_threads`), until
    it is given its first datasheet: at a limit on processes or threads that leaves room
    for the workers but not for those, the worker is refused one here, and says so,
    where GLib ended it in its first datasheet, and the pool, broken, reported every
    motor lost. A termination while a compiled module is loaded waits until it is
    loaded (:func:`calc.interrupts.whole_extension_imports`: set here too, for a spawned
    worker does not inherit it from the command)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    interrupts.whole_extension_imports()
    for signum in TERMINATING:
        signal.signal(signum, signal.SIG_IGN if signum in ignored else _stop_worker)
    sys.unraisablehook = _unraisable_unless_stopped
    try:
        threading.Thread(target=_watch_parent, args=(parent, broken), daemon=True).start()
    except RuntimeError as exc:  # "can't start new thread": at a limit on processes or threads
        _refused(ready, exc)  # unwatched, it could outlive the batch
    _collect_less(formats)  # where PDFs are made, Pango's first thread ('[pango] FcInit')
    gc.freeze()  # the libraries' objects, for as long as the worker lives
    try:
        _Worker.held = _hold_threads(_pango_threads(formats))
    except RuntimeError as exc:
        _refused(ready, exc)
    _Worker.active = True
    _say(ready, "")


# The threads Pango 1.50 (Debian 12's) runs at once, at most, as a worker lays out its
# first PDF: two for each font it looks up for the first time ('[pango] FcFontSetMatch',
# '[pango] FcFontSetSort'), each ending once it has its answer; some 70 look-ups in a
# first datasheet, none to three in a later one, with 4 threads at once at most (each
# worker's counted as GLib started and ended them, in batches of motors/ on 2 workers).
PANGO_THREADS = 4


def _pango_threads(formats: frozenset[str]) -> int:
    """The threads Pango starts at once in a process's first PDF, of ``formats``: none
    where it makes no PDF."""
    return PANGO_THREADS if "pdf" in formats else 0


def _hold_threads(count: int) -> threading.Event:
    """Start ``count`` threads that wait until the event returned is set, then end; a
    worker holds them while it says it is set up (:func:`_worker_setup`), and lets them
    go at its first datasheet (:func:`_make_in_worker`). No datasheet is given out
    before every worker is set up (:func:`_settle`): the threads the workers' first PDFs
    need at once are all there at once by then. RuntimeError where the system refuses
    one (those started are let go).

    A warm-up in the setup that had Pango look fonts up itself would check less, for
    more: a page of one paragraph cost a worker 30 to 55 ms, and the first datasheet
    still started 130 of its 145 threads; a whole datasheet (0.8 s) left it 10. Nor do
    the workers' warm-ups meet in time, as their first datasheets, given out at once, do."""
    release = threading.Event()
    try:
        for _ in range(count):
            threading.Thread(target=release.wait, name="held for Pango", daemon=True).start()
    except RuntimeError:
        release.set()
        raise
    return release


def _refused(ready: multiprocessing.connection.Connection | None, exc: RuntimeError) -> NoReturn:
    """End a worker refused a thread in its setup, having said why on ``ready``: the
    parent makes the datasheets alone (see :func:`_settle`)."""
    _say(ready, str(exc) or "can't start new thread")
    os._exit(1)


def _say(ready: multiprocessing.connection.Connection | None, word: str) -> None:
    """Tell the parent on ``ready`` that this worker is set up (``word`` empty) or why it
    cannot be: one write, which a pipe keeps whole beside the other workers' words."""
    if ready is not None:
        with suppress(OSError):  # the parent no longer listens
            ready.send_bytes(word.encode("utf-8", "replace"))


# How often a worker looks whether its parent is still there, and its pool whole [s].
PARENT_POLL = 0.5


def _watch_parent(parent: int, broken: ctypes.c_bool | None = None) -> None:
    """A worker's thread: once the parent process is gone (kill -9: no job will come,
    and no result be taken), or has set ``broken`` (another worker died, and the pool
    takes nothing more from this one), the worker stops the datasheet in hand as at a
    termination, which leaves no temporary file, and ends. Before, it waited for jobs
    for ever; in a broken pool so did the parent, from Python 3.12 on, as it waits for
    every worker to end and no longer tells those waiting for a job that none will
    come (the termination it sends them only stops a datasheet, see :func:`_stop_worker`)."""
    while os.getppid() == parent and not (broken is not None and broken.value):
        time.sleep(PARENT_POLL)
    os.kill(os.getpid(), signal.SIGTERM)  # _stop_worker, in the main thread
    while _Worker.busy:
        time.sleep(PARENT_POLL / 10)
    os._exit(128 + signal.SIGTERM)


class _Stopped(SystemExit):
    """A worker's datasheet, stopped by a termination."""


def _stop_worker(signum: int, frame: Any) -> None:
    """A worker's SIGTERM: it stops the datasheet in hand and makes no other; the pool
    then ends the worker as at any shutdown. Its files are written with SIGTERM held
    back (see :func:`make_job`), so it leaves no temporary file.

    Outside a datasheet, in the pool's own code (waiting for a job, sending a result
    back, holding a lock the other workers share), an exception or an exit would leave
    the pool's queues in a state in which the parent waits for ever: there it is only
    noted, and :func:`_make_in_worker` refuses the next job. Within one, an exception
    raised where a weak reference's callback or a finalizer runs is lost, and the
    datasheet goes on (until it would be written, see :func:`make_job`); so the parent
    terminates its workers again and again until they are gone (see :func:`_stoppable`),
    and the lost ones go unreported (:func:`_unraisable_unless_stopped`).
    """
    _Worker.stopped = True
    if _Worker.busy:
        raise _Stopped(128 + signum)


def _unraisable_unless_stopped(unraisable: Any) -> None:
    """A worker's ``sys.unraisablehook``: Python's, but silent on a lost :class:`_Stopped`."""
    if not isinstance(unraisable.exc_value, _Stopped):
        sys.__unraisablehook__(unraisable)


def _make_in_worker(job: Job, date: dt.date) -> Outcome:
    """:func:`make_job` in a worker process, unless it has been told to stop; the
    threads held for Pango (see :func:`_hold_threads`) let go at the first."""
    if _Worker.held is not None:
        _Worker.held.set()
    _Worker.busy = True
    try:
        if _Worker.stopped:
            raise _Stopped(128 + signal.SIGTERM)
        return make_job(job, date)
    finally:
        _Worker.busy = False


# The youngest generation is collected every 20 000 allocations instead of 700.
COLLECTION_THRESHOLDS = (20_000, 20, 100)


def _collect_less(formats: frozenset[str]) -> tuple[int, int, int]:
    """Import what makes the datasheets, then make Python's cyclic garbage collector run
    less often; the thresholds it had.

    matplotlib and WeasyPrint allocate millions of short-lived objects for each
    datasheet. With the default thresholds the collector runs about 700 times a
    datasheet and walks all the objects of both libraries in each full collection: a
    tenth of the time. Here the thresholds are raised (:data:`COLLECTION_THRESHOLDS`);
    the callers freeze the libraries' objects out of its view. :func:`make_job` ends
    with a full collection, which frees the reference cycles a datasheet leaves (about
    50 ms).
    """
    from calc.report import plots, render

    plots.import_matplotlib()
    if "pdf" in formats:
        render.import_weasyprint()
    thresholds = gc.get_threshold()
    gc.set_threshold(*COLLECTION_THRESHOLDS)
    return thresholds


@contextmanager
def _fewer_collections(formats: frozenset[str]) -> Iterator[None]:
    """:func:`_collect_less`, with the libraries frozen, for the duration of the block."""
    thresholds = _collect_less(formats)
    try:
        with heap.frozen():
            yield
    finally:
        gc.set_threshold(*thresholds)


def _ignored() -> frozenset[int]:
    """The signals of :data:`TERMINATING` this process ignores (``nohup``: SIGHUP)."""
    return frozenset(s for s in TERMINATING if signal.getsignal(s) is signal.SIG_IGN)


def _exit_on_signal(signum: int, frame: Any) -> None:
    raise interrupts.Terminated(signum)


@contextmanager
def _terminate_as_exit() -> Iterator[None]:
    """SIGTERM and SIGHUP raise :class:`~calc.interrupts.Terminated` (exit code 143,
    129) during the block, unless ignored. Signal handlers can be set in the main thread
    only: in another (a web server's, Streamlit's, a script's thread pool), where every
    batch failed with a ValueError, the signals are left to the program's main thread."""
    if not interrupts.handlers_settable():
        yield
        return
    previous = {signum: signal.getsignal(signum) for signum in TERMINATING}
    for signum, handler in previous.items():
        if handler is not signal.SIG_IGN:
            signal.signal(signum, _exit_on_signal)
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, signal.SIG_DFL if handler is None else handler)


def _report(
    problems: Sequence[Problem],
    say: Callable[[str], None],
    bug: str | None = None,
    notes: Sequence[str] = (),
) -> None:
    for problem in problems:
        say(str(problem))
    if bug is not None:
        say(bug.rstrip("\n"))
    for note in notes:
        say(note)


def make_datasheets(
    inputs: Sequence[str],
    outdir: str | Path,
    *,
    formats: Sequence[str] = FORMATS,
    jobs: int | None = None,
    progress: bool | None = None,
    stderr: TextIO | None = None,
    force: bool = False,
) -> int:
    """Make the datasheets of every motor the inputs name; the exit code.

    Parameters
    ----------
    inputs : sequence of str
        Motor files and directories.
    outdir : path
        Where the files go; created if missing.
    formats : sequence of {"html", "pdf"}
    jobs : int, optional
        Worker processes; default one per core.
    progress : bool, optional
        Show a progress bar; default: when stderr is a terminal.
    stderr : text stream, optional
        Where problems and progress go; default sys.stderr.
    force : bool, optional
        Replace files in ``outdir`` that inertia-calc did not make.

    Returns
    -------
    int
        0; 2 when a file was bad (reported and skipped); 1 when a bug of inertia-calc
        stopped a datasheet (reported with its traceback; the others are made).

    Raises
    ------
    InputError
        If OUTDIR cannot be used or SOURCE_DATE_EPOCH is malformed.
    calc.interrupts.Terminated
        At SIGTERM or SIGHUP (a SystemExit with code 143 or 129), the files written whole.
    KeyboardInterrupt
        At Ctrl-C; no partial file is left.
    """
    from calc.report.context import build_date

    err = sys.stderr if stderr is None else stderr
    show_progress = err.isatty() if progress is None else progress
    date = build_date()
    workers = default_jobs() if jobs is None else check_jobs(jobs)
    out = _usable_directory(Path(outdir))
    problems: list[Problem] = []
    bugs = False

    def refuse(found: Sequence[Problem], bug: str | None = None) -> bool:
        """Report and keep ``found`` (and the traceback of a bug); whether there was
        anything."""
        nonlocal bugs
        _report(found, lambda line: print(line, file=err), bug)
        problems.extend(found)
        bugs = bugs or bug is not None
        return bool(found)

    found = motor_files(inputs)
    files = [item for item in found if isinstance(item, str)]
    read = {identity(file) for file in files}  # never replaced, not even with force
    todo, early = _read_and_plan(found, out, formats, force, read)
    for outcome in early:
        refuse(outcome.problems, outcome.bug)
    index = str(_inside(out, "index.html"))
    indexed = len(files) > 1 or any(os.path.isdir(given) for given in inputs)
    if indexed and refuse(_in_the_way([index], force, read)):
        indexed = False
    index_seen = None if force else (_seen(index),)
    made = _create(out) if todo else []
    before = [_outputs_seen(job) for job in todo]
    try:
        with _terminate_as_exit():
            outcomes = _run(todo, date, workers, show_progress, err)
    except BaseException as exc:  # interrupted before any datasheet: no empty OUTDIR is left
        _remove_empty(made)
        if todo and isinstance(exc, (KeyboardInterrupt, interrupts.Terminated)):
            print(_stopped(_written(todo, before), len(files), out, indexed), file=err)
        raise
    entries = []
    for outcome in outcomes:
        problems.extend(outcome.problems)
        bugs = bugs or outcome.bug is not None
        if outcome.entry is not None:
            entries.append(outcome.entry)
    if indexed and todo and not refuse(_appeared([index], index_seen)):
        try:
            _write_index(out, entries, problems, date)
        except OSError as exc:
            refuse([_unwritable(_inside(out, "index.html"), exc)])
    if show_progress:
        print(_summary(len(entries), len(files), out), file=err)
    return 1 if bugs else 2 if problems else 0


def _summary(made: int, total: int, out: Path) -> str:
    """The line that sums a batch up on a terminal: '4 of 4 motor files made into
    datasheets in out', '1 of 1 motor file ...' (as `inertia check` counts '1 file'), and
    where none was made, which leaves OUTDIR as it was (not created), not where they are."""
    skipped = f"; {total - made} skipped" if total > made else ""
    return f"{_made(made, total, out)}{skipped}"


def _stopped(made: int, total: int, out: Path, indexed: bool) -> str:
    """The line a batch stopped by Ctrl-C, SIGTERM or SIGHUP says, on a terminal or not,
    before the command's own ('inertia: interrupted'): '2 of 6 motor files made into
    datasheets in out before the stop; index.html not written'. It said nothing of what
    it had written."""
    index = "; index.html not written" if indexed else ""
    return f"{_made(made, total, out)} before the stop{index}"


def _outputs_seen(job: Job) -> tuple[Seen, ...]:
    """What stands at each of the files ``job`` writes (see :func:`_seen`)."""
    return tuple(_seen(path) for _, path in job.outputs)


def _written(todo: Sequence[Job], before: Sequence[tuple[Seen, ...]]) -> int:
    """How many of the jobs ``todo`` have had each of their files written since
    ``before`` (what stood at each, see :func:`_seen`), as the files tell: a worker
    stopped at once (SIGTERM to the process group) may have written its datasheet and
    not sent back its outcome."""
    return sum(
        all(now not in (None, was) for now, was in zip(_outputs_seen(job), seen, strict=True))
        for job, seen in zip(todo, before, strict=True)
    )


def _made(made: int, total: int, out: Path) -> str:
    """'2 of 6 motor files made into datasheets in out'; OUTDIR named only where one was."""
    files = "motor file" if total == 1 else "motor files"
    where = f" in {out}" if made else ""
    return f"{made} of {total} {files} made into datasheets{where}"


def _usable_directory(path: Path) -> Path:
    """``path``, checked to be a directory this process can write in, or to be one it
    can create (the nearest existing parent is a writable directory)."""
    if not path.is_absolute() and current_folder_deleted():  # '.' passes the rest
        raise InputError.single(
            f"cannot use '{path}': the current directory has been deleted; change to one "
            "that exists, or give -o a full path",
            field="-o",
        )
    existing = nearest_existing(path)
    try:
        folder = is_folder(existing)
    except OSError as exc:  # a link into a folder one may not enter, a target's name too long
        raise InputError.single(
            f"cannot use '{existing}': {exc.strerror}; give another directory", field="-o"
        ) from None
    if not folder:
        raise InputError.single(
            f"'{existing}' is {no_folder(existing)}, not a directory; give a directory for the "
            "datasheets (a new one is made)",
            field="-o",
        )
    if not os.access(existing, os.W_OK | os.X_OK):
        verb = "write to" if existing == path else f"create '{path}' in"
        read_only = hasattr(os, "statvfs") and os.statvfs(existing).f_flag & os.ST_RDONLY
        why = "it is on a read-only file system" if read_only else "no permission to write in it"
        raise InputError.single(
            f"cannot {verb} '{existing}': {why}; give another directory", field="-o"
        )
    return path


def _create(path: Path) -> list[Path]:
    """Create the directory ``path`` and those above it that are missing; those it made,
    the deepest first."""
    missing = missing_folders(path)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:  # a name too long, no inode left: none of those it made is left
        _remove_empty([folder for folder in missing if os.path.lexists(folder)])
        raise InputError.single(
            f"cannot create '{path}': {exc.strerror}; give another directory", field="-o"
        ) from None
    return missing


def _remove_empty(made: Sequence[Path]) -> None:
    """Remove the directories ``made`` (the deepest first) while they are empty."""
    for folder in made:
        try:
            folder.rmdir()
        except OSError:  # something was written there, or went
            return


def _in_the_way(
    paths: Iterable[str], force: bool, read: Set[tuple[int, int] | str], owner: str | None = None
) -> list[Problem]:
    """A problem for each path where a file cannot go: a directory, a motor file of the
    run (``read``, as :func:`calc.files.identity` tells them), or (unless ``force``)
    anything inertia-calc did not make; reported for ``owner``, the motor file, if given."""
    problems = []
    for path in paths:
        if os.path.isdir(path) and not os.path.islink(path):
            reason = "is a directory; move it away or choose another -o"
        elif os.path.lexists(path) and identity(path) in read:
            reason = (
                "is a motor file this run reads; not replaced, even with --force (choose "
                "another -o)"
            )
        elif force or not os.path.lexists(path) or made_here(path):
            continue
        else:
            reason = f"exists and was not made by inertia-calc; {NOT_REPLACED}"
        problems.append(_kept(path, reason, owner))
    return problems


def _run_tag() -> str:
    """What the temporary files of this run's datasheets are named with, so that those a
    killed worker left are told from a file of the user's named like them, or from those
    of another run into the same OUTDIR: the process that runs the batch."""
    return f"inertia-{os.getpid()}"


def _run(
    todo: Sequence[Job], date: dt.date, workers: int, show: bool, err: TextIO
) -> list[Outcome]:
    """Make every job, in parallel where there is more than one; outcomes in job order."""
    outcomes: list[Outcome | None] = [None] * len(todo)
    formats = frozenset(f for job in todo for f, _ in job.outputs)
    if "pdf" in formats:
        from calc.report.render import fonts_found

        fonts_found()  # before anything is made, and once for the workers
    size, started = min(workers, len(todo)), None
    if size > 1:
        matplotlib_folder()  # one for every worker, which would each leave their own
        started = _pool(size, formats, err)
    if started is None:
        with (
            _progress(len(todo), show, err, _pango_threads(formats)) as advance,
            _fewer_collections(formats) if todo else nullcontext(),  # nothing to import
        ):
            for index, job in enumerate(todo):
                outcomes[index] = outcome = make_job(job, date)
                advance(outcome)
    else:
        _in_pool(*started, size, todo, date, outcomes, lambda: _progress(len(todo), show, err))
    return [o for o in outcomes if o is not None]


def _in_pool(
    pool: ProcessPoolExecutor,
    broken: ctypes.c_bool,
    size: int,
    todo: Sequence[Job],
    date: dt.date,
    outcomes: list[Outcome | None],
    progress: Callable[[], AbstractContextManager[Callable[[Outcome], None]]],
) -> None:
    """Make the jobs in ``pool``'s ``size`` workers, each outcome put in ``outcomes`` at
    its job's place and reported through the bar ``progress`` makes (see
    :func:`_progress`).

    The bar, and the thread that redraws it, are made once the workers are started
    (forked by :func:`_pool`): a process forked from one with threads can deadlock on a
    lock one of them held, and Python 3.12 on warns of it (a DeprecationWarning at every
    batch on a terminal).
    """
    # one job in flight per worker: the pool queues what it is given ahead of the
    # workers, and an interrupt would still make every queued datasheet
    waiting = iter(enumerate(todo))
    running: dict[Future[Outcome], int] = {}

    def submit_next() -> None:
        following = next(waiting, None)
        if following is not None:
            index, job = following
            with interrupts.held_back(*STOPPING):
                running[pool.submit(_make_in_worker, job, date)] = index

    with _stoppable(pool) as winding_down, ExitStack() as shown:
        bar: list[Callable[[Outcome], None]] = []

        def advance(outcome: Outcome) -> None:
            if not bar:  # a worker lost before the first datasheet came
                bar.append(shown.enter_context(progress()))
            bar[0](outcome)

        try:
            for _ in range(size):
                submit_next()
            bar.append(shown.enter_context(progress()))
            while running:
                done, _ = wait(running, return_when=FIRST_COMPLETED)
                for future in done:
                    with interrupts.held_back(*STOPPING):  # kept and said whole
                        outcomes[running.pop(future)] = outcome = future.result()
                        advance(outcome)
                    submit_next()
        except BrokenProcessPool:  # a worker killed: by the kernel short of memory, kill -9
            broken.value = True  # the other workers end too (see _watch_parent)
            with interrupts.held_back(*STOPPING):
                pool.shutdown(wait=True, cancel_futures=True)
            for future, index in running.items():  # those that ended with it
                if not future.cancelled() and future.exception() is None:
                    outcomes[index] = outcome = future.result()
                    advance(outcome)
            lost = [job for index, job in enumerate(todo) if outcomes[index] is None]
            # a worker killed between writing its temporary files and renaming them
            remove_staged((path for job in lost for _, path in job.outputs), _run_tag())
            for index, job in enumerate(todo):  # the pool takes no more
                if outcomes[index] is None:
                    outcomes[index] = outcome = Outcome(problems=(Problem(WORKER_LOST, job.file),))
                    advance(outcome)
        except BaseException:
            winding_down()
            pool.shutdown(wait=True, cancel_futures=True)  # the running ones finish
            for future, index in running.items():  # and are written: kept, their notes said
                if not future.cancelled() and future.exception() is None:
                    outcomes[index] = outcome = future.result()
                    advance(outcome)
            raise
        with interrupts.held_back(*STOPPING):
            pool.shutdown()


def _pool(
    size: int, formats: frozenset[str], err: TextIO
) -> tuple[ProcessPoolExecutor, ctypes.c_bool] | None:
    """A pool of ``size`` worker processes, and the flag in memory shared with them that
    says it is broken (see :func:`_watch_parent`); None, said in one line on ``err``, where this
    machine gives none: multiprocessing makes the pool's locks as POSIX semaphores, in
    ``/dev/shm`` on Linux, which is missing or read-only in some sandboxes and containers
    (AWS Lambda, ``docker run --ipc=none``). The batch then failed with a traceback;
    the datasheets are now made one at a time in this process, as with one job.

    The workers are forked (:func:`_start_method`), here, with the pool's thread that
    hands them their jobs: where the system refuses a process or a thread (at a limit on
    them, as ``ulimit -u`` or a container's pids limit sets), the batch printed a
    traceback and then waited for ever for the workers already forked. Those are killed,
    and the datasheets made one at a time likewise. So too where a worker cannot be set
    up (:func:`_settle`): refused its own thread or those it holds for the threads
    Pango starts in its first PDF (:func:`_hold_threads`), or ended by GLib as Pango is
    refused one as it loads the fonts; the pool, broken, reported every motor lost."""
    try:
        broken = multiprocessing.RawValue(ctypes.c_bool, False)  # a worker has died
        heard, ready = multiprocessing.Pipe(duplex=False)  # each worker's word: set up
        setup = (formats, os.getpid(), _ignored(), broken, ready)  # before held_back() does
        with interrupts.held_back(*STOPPING):
            pool = ProcessPoolExecutor(
                size, mp_context=_start_method(), initializer=_worker_setup, initargs=setup
            )
    except OSError as exc:
        _one_at_a_time(
            f"multiprocessing cannot make their locks ({exc.strerror or exc}; on Linux they "
            "are kept in /dev/shm)",
            err,
        )
        return None
    try:
        with interrupts.held_back(*STOPPING):
            _start(pool)
        unsettled = _settle(pool, heard)
    except (OSError, RuntimeError) as exc:  # RuntimeError: "can't start new thread"
        refused = exc.strerror if isinstance(exc, OSError) and exc.strerror else exc
        unsettled = (
            f"the system refuses a new process or thread ({refused}; at a limit on them, as "
            "ulimit -u or a container's pids limit sets)"
        )
    except BaseException:  # Ctrl-C, a termination: held back while the workers were forked
        with interrupts.held_back(*STOPPING):  # and while they are ended: none is left
            _discard(pool)
        raise
    finally:  # the pool keeps ``ready`` for the workers it starts later (spawn)
        heard.close()
    if unsettled is not None:
        _discard(pool)
        _one_at_a_time(unsettled, err)
        return None
    return pool, broken


# How long the parent waits for the next of its workers to be set up (:func:`_settle`)
# [s]: each takes 0.7 s of CPU (matplotlib and WeasyPrint imported, the fonts loaded),
# so a worker set up every second or so, two cores setting up many more workers than
# they are; one that takes a minute with none set up meanwhile is stuck.
SETUP_TIMEOUT = 60.0


def _settle(pool: ProcessPoolExecutor, heard: multiprocessing.connection.Connection) -> str | None:
    """Wait until each worker :func:`_start` started (every worker of a fork pool) has
    said on ``heard`` that it is set up (see :func:`_worker_setup`), before any datasheet
    is given out, at most :data:`SETUP_TIMEOUT` from the last one set up; None then,
    else why one is not, to say before the datasheets are made one at a time.

    At a limit on processes or threads a worker was refused the thread that watches its
    parent, or GLib ended it (``GLib-ERROR **: creating thread '[pango] FcInit'``) as it
    loaded the fonts, or in its first PDF (the threads it now holds while it is set up,
    :func:`_hold_threads`, stand for those): the pool, broken, took every motor with it,
    reported lost, where one process alone would have made them. A worker refused a
    thread says so, which raises the RuntimeError the parent's own refusal does; a
    worker that ends without a word (GLib's abort, a kill) is seen as it ends, not
    waited for."""
    workers = [process.sentinel for process in (getattr(pool, "_processes", None) or {}).values()]
    deadline = time.monotonic() + SETUP_TIMEOUT
    settled = 0
    while settled < len(workers):
        left = deadline - time.monotonic()
        found = multiprocessing.connection.wait([heard, *workers], max(left, 0))
        ended = any(sentinel in found for sentinel in workers)
        while heard.poll():  # every word said, those of a worker that has just ended too
            word = heard.recv_bytes().decode("utf-8", "replace")
            if word:
                raise RuntimeError(word)
            settled += 1
            deadline = time.monotonic() + SETUP_TIMEOUT  # a thousand workers on 2 cores
        if ended and settled < len(workers):
            return (
                "a worker process ended as it was set up (short of processes or threads, at "
                "a limit on them as ulimit -u or a container's pids limit sets, or of memory)"
            )
        if not found and settled < len(workers):
            return f"a worker process was not set up within {SETUP_TIMEOUT:g} s"
    return None


def _one_at_a_time(why: str, err: TextIO) -> None:
    """Say on ``err`` that no worker can be started here, and ``why``: the datasheets
    are made one at a time (:func:`_pool` gives None)."""
    print(
        f"worker processes cannot be started here: {why}; the datasheets are made one at a time",
        file=err,
    )


def _start(pool: ProcessPoolExecutor) -> None:
    """Fork ``pool``'s workers and start its two threads here, where a refusal can be
    caught: the thread that feeds the workers their jobs is otherwise started by the
    pool's own thread that hands them out, at the first job, and where the system
    refused it there (at a limit of 5 processes and threads, with two workers) that
    thread printed a traceback and died, and the batch waited for ever. The feeder is
    started once the workers are forked: a process forked from one with threads can
    deadlock on a lock one of them held. These are the pool's private parts (as in
    Python 3.9 to 3.13); a Python without them has its first job do it all."""
    launch = getattr(pool, "_launch_processes", None)
    calls: Any = getattr(pool, "_call_queue", None)
    if launch is not None and all(
        hasattr(calls, name) for name in ("_notempty", "_thread", "_start_thread")
    ):
        launch()  # every worker of a fork pool
        with calls._notempty:  # as its put() starts it
            if calls._thread is None:
                calls._start_thread()
    pool.submit(int)  # the pool's thread (and, without the above, the rest)


def _discard(pool: ProcessPoolExecutor) -> None:
    """End a pool :func:`_start` started (wholly or in part) that has made nothing: its
    workers killed and waited for, its threads ended."""
    for process in list((pool._processes or {}).values()):
        process.kill()
        process.join()
    manager: threading.Thread | None = getattr(pool, "_executor_manager_thread", None)
    if manager is not None and manager.is_alive():
        pool.shutdown(wait=True, cancel_futures=True)  # it finds the workers gone
    elif (calls := getattr(pool, "_call_queue", None)) is not None:
        calls.close()  # the feeder, if it was started, is told to end, and waited for
        calls.join_thread()


def _start_method() -> multiprocessing.context.BaseContext | None:
    """How the workers are started: forked, on Linux and the BSDs, whatever Python's
    default. They are made for it: they take this process's state as it is (the
    libraries it has imported, its matplotlib folder and settings, the signals it
    ignores), and a worker ends when its parent, the process that runs the batch, is
    gone (:func:`_watch_parent`). Python 3.14 starts them from a fork server by default,
    whose child every worker then is: each ended at once, and every datasheet of a batch
    was lost. Elsewhere (macOS) Python's default, spawn, whose workers are this process's
    children too."""
    if sys.platform.startswith(("linux", "freebsd")):
        return multiprocessing.get_context("fork")
    return None


WORKER_LOST = (
    "a worker process ended abruptly (out of memory, killed, or short of processes or "
    "threads), so this datasheet may not have been made; make it again, with fewer --jobs "
    "if memory is short"
)
"""The problem of each motor a broken pool took with it (those that were still to come
too: a pool takes no job once a worker has died)."""


@contextmanager
def _stoppable(pool: ProcessPoolExecutor) -> Iterator[Callable[[], None]]:
    """Ctrl-C and SIGTERM while ``pool`` works: the first goes to the handler there was
    (KeyboardInterrupt, SystemExit); from then on, and once the function given has been
    called (the pool winds down after another error), each terminates the workers, which
    stop the datasheet in hand (see :func:`_stop_worker`), again every
    :data:`TERMINATION_INTERVAL` until the pool is shut down (once at each signal where
    the system refuses the thread that does it). Nothing is raised any more:
    an exception in the middle of the pool's shutdown leaves its threads and workers
    waiting for each other for ever. An ignored signal stays ignored; the handlers there
    were (or those they set in their place) are set back at the end. Outside the main
    thread, which alone can set them, the handlers are left as they are."""
    if not interrupts.handlers_settable():
        yield lambda: None
        return
    ended = threading.Event()
    terminating = threading.Thread(target=_terminate_until, args=(pool, ended), daemon=True)

    def stop(signum: int, frame: Any) -> None:
        if terminating.ident is None:  # not started yet
            try:
                terminating.start()
            except RuntimeError:  # "can't start new thread": here, once at each press
                _terminate(pool)

    previous = {signum: signal.getsignal(signum) for signum in STOPPING}
    handled = [signum for signum, handler in previous.items() if callable(handler)]

    def winding_down() -> None:
        for signum in handled:
            signal.signal(signum, stop)

    def first(signum: int, frame: Any) -> None:
        handler = previous[signum]
        try:
            if callable(handler):
                handler(signum, frame)
        finally:
            left = signal.getsignal(signum)
            if left is not first:  # what the handler set in its place is set back at the end
                previous[signum] = left  # (calc.interrupts.only_once: ignored)
            winding_down()

    for signum in handled:
        signal.signal(signum, first)
    try:
        yield winding_down
    finally:
        for signum in handled:
            restored = previous[signum]
            signal.signal(signum, signal.SIG_DFL if restored is None else restored)
        ended.set()
        if terminating.ident is not None:
            terminating.join()


# How often the workers are terminated once Ctrl-C has been pressed a second time (a
# termination can be lost, see _stop_worker) [s]: little beside the time a worker takes
# to end, and ten signals a second to each while they end.
TERMINATION_INTERVAL = 0.1


def _terminate_until(pool: ProcessPoolExecutor, ended: threading.Event) -> None:
    """Terminate the workers of ``pool``, every :data:`TERMINATION_INTERVAL`, until
    ``ended`` is set."""
    while True:
        _terminate(pool)
        if ended.wait(TERMINATION_INTERVAL):
            return


def _terminate(pool: ProcessPoolExecutor) -> None:
    """Terminate the workers of ``pool`` that have not ended."""
    for process in list((pool._processes or {}).values()):  # the pool's own workers
        process.terminate()  # nothing once it has ended


@contextmanager
def _progress(
    total: int, show: bool, err: TextIO, spared: int = 0
) -> Iterator[Callable[[Outcome], None]]:
    """A function to call as each job ends: it reports the job's problems and, when
    ``show``, advances a progress bar on ``err`` (rich), above which they print.

    The bar's thread redraws it as its clock ticks. Where the system refuses that thread
    (at a limit on processes or threads, as a container's pids limit sets) the batch
    ended in a traceback with nothing made; the bar is then drawn as each job ends. So
    too where it would leave no room for ``spared`` threads more, those Pango starts at
    once in this process's first PDF (:data:`PANGO_THREADS`, where it makes them): held
    while the bar's thread starts (:func:`_hold_threads`). At a pids limit of 5 the
    bar took the thread GLib then could not give Pango, and GLib ended the process.
    A dumb terminal (TERM=dumb, an editor's shell) cannot redraw a line: rich draws no
    bar there, and left an empty line above the summary; its lines are printed plainly."""

    def plain(outcome: Outcome) -> None:
        _report(outcome.problems, lambda line: print(line, file=err), outcome.bug, outcome.notes)

    if not show or total == 0:
        yield plain
        return
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeElapsedColumn

    console = Console(file=err, highlight=False)
    if console.is_dumb_terminal:
        yield plain
        return
    columns = ("datasheets", BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    bar = Progress(*columns, console=console, transient=True)
    try:
        held = _hold_threads(spared)
        try:
            bar.start()
        finally:
            held.set()
    except RuntimeError:  # "can't start new thread"
        bar.stop()  # the console as it was
        bar = Progress(*columns, console=console, transient=True, auto_refresh=False)
        bar.start()
    with bar:
        task = bar.add_task("datasheets", total=total)

        def say(line: str) -> None:
            # as written: no markup, no :emoji: codes, not wrapped at the terminal's width
            console.print(line, markup=False, emoji=False, soft_wrap=True)

        def advance(outcome: Outcome) -> None:
            _report(outcome.problems, say, outcome.bug, outcome.notes)
            bar.update(task, advance=1, refresh=not bar.live.auto_refresh)

        yield advance


def _write_index(
    out: Path, entries: Sequence[IndexEntry], problems: Sequence[Problem], date: dt.date
) -> None:
    from calc.report.context import Stamp
    from calc.report.render import render_index

    html = render_index(entries, problems, Stamp.of(date))
    write_atomic(_inside(out, "index.html"), html.encode("utf-8"))
