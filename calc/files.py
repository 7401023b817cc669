"""Writing files whole: through a temporary file and an atomic rename; and telling the
files inertia-calc made from those it did not, which it replaces only when asked."""

from __future__ import annotations

import errno
import functools
import hashlib
import itertools
import os
import re
import stat
import sys
import tempfile
import threading
from collections.abc import Iterable, Sequence
from contextlib import suppress
from pathlib import Path
from typing import TYPE_CHECKING, Any

from calc import interrupts
from calc.errors import describe

if TYPE_CHECKING:
    import logging

MOTOR_SUFFIXES = (".yaml", ".yml")
"""The names of motor files that a directory given to a command stands for."""

CREATOR = "inertia-calc"
"""How the files of inertia-calc name their maker: an HTML page in its generator meta
tag, a PDF in its Creator, an SVG figure in its dc:creator, a PNG in its Software text;
followed by a space and the version."""
# where each kind of file says so, near its start
_MAKER = {
    ".html": re.compile(rb'<meta name="generator" content="inertia-calc '),
    ".svg": re.compile(rb"<dc:creator>\s*<cc:Agent>\s*<dc:title>inertia-calc "),
    ".png": re.compile(rb"tEXtSoftware\x00inertia-calc "),
}


def identity(path: str) -> tuple[int, int] | str:
    """What tells the file ``path`` names from others: its device and inode where it
    exists, so that two names of one file (a hard link, a symbolic link, another case of
    the name on a file system that ignores case) are one; else its resolved path."""
    try:
        found = os.stat(path)
    except (OSError, ValueError):  # missing, unreadable, a name the system refuses
        found = None
    if found is None or found.st_ino == 0:  # 0 identifies nothing (some Windows shares)
        return os.path.normcase(os.path.realpath(path))
    return found.st_dev, found.st_ino


def joined(folder: str, name: str) -> str:
    """``name`` in ``folder``, as a path given on the command line is named (a shell's,
    and pathlib's, './a.yaml' is 'a.yaml'): without './' where ``folder`` is '.'.

    >>> joined(".", "a.yaml"), joined("motors", "a.yaml")
    ('a.yaml', 'motors/a.yaml')
    """
    return name if folder == os.curdir else os.path.join(folder, name)


def first_time(seen: set[tuple[int, int] | str], path: str) -> bool:
    """Whether the file or folder ``path`` names (its :func:`identity`) is met for the
    first time: not in ``seen``, to which it is added. A pattern no shell expanded, which
    names nothing, is met by its resolved path."""
    key = identity(path)
    met = key in seen
    seen.add(key)
    return not met


def is_folder(path: str | Path) -> bool:
    """Whether ``path`` is a directory (through links), as Path.is_dir() says: False where
    nothing is there, a file stands on the way to it, or links go round in a loop. Raises
    the OSError where the system cannot say -- a folder on the way one may not enter
    (EACCES), a name longer than it takes (ENAMETOOLONG) -- as Path.is_dir() does too,
    for the caller to put in a message."""
    try:
        return stat.S_ISDIR(os.stat(path).st_mode)
    except OSError as exc:
        if exc.errno in (errno.ENOENT, errno.ENOTDIR, errno.ELOOP):
            return False
        raise


def redirected_folder(stream: Any) -> Path | None:
    """The folder of the file ``stream`` writes to, where it is a file the shell opened
    (`> motors/x.yaml`) and the system can say its name (Linux's /proc); None for a
    terminal, a pipe, or where the name cannot be told."""
    try:
        descriptor = stream.fileno()
        opened = os.fstat(descriptor)
        if not stat.S_ISREG(opened.st_mode):
            return None
        name = os.readlink(f"/proc/self/fd/{descriptor}")
        if not os.path.isabs(name) or not os.path.samestat(os.stat(name), opened):
            return None  # "/x (deleted)", or a file since renamed: not where it is now
    except (OSError, ValueError, AttributeError):  # no descriptor behind it (a buffer)
        return None
    return Path(name).parent


def missing_folders(path: Path) -> list[Path]:
    """``path`` and the folders above it that do not exist, the deepest first, up to the
    first that does (a link counts, even one to nothing)."""
    return list(itertools.takewhile(lambda p: not os.path.lexists(p), (path, *path.parents)))


def nearest_existing(path: Path) -> Path:
    """``path`` where it exists (a link counts, even one to nothing), else the nearest
    folder above it that does."""
    missing = missing_folders(path)
    return missing[-1].parent if missing else path


def file_in_the_way(folder: str | Path) -> str | None:
    """What stands where ``folder`` or a folder above it should be, if anything does, as a
    message says it: "'afile' is a file, not a folder" (for 'afile/sub' too), "'dl' is a
    link to nothing, not a folder"; None where the nearest that exists is a folder."""
    nearest = nearest_existing(Path(folder))
    with suppress(OSError):  # where the system cannot say (a link into a closed folder): None
        if not is_folder(nearest):
            return f"{describe(str(nearest))} is {no_folder(nearest)}, not a folder"
    return None


def current_folder_deleted() -> bool:
    """Whether the current directory has been deleted (by another shell, a `git
    checkout`): ``.`` still looks like a folder, but every relative path fails, and
    ``os.getcwd`` with them."""
    try:
        os.getcwd()
    except FileNotFoundError:
        return True
    return False


def no_folder(path: Path) -> str:
    """What ``path``, which is there and no folder, is, as a message says it: 'a file',
    'a device' (``-o /dev/null``, which was said to be a file), 'a pipe', 'a socket', or
    'a link to nothing'."""
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return "a link to nothing"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISFIFO(mode):
        return "a pipe"
    return "a socket" if stat.S_ISSOCK(mode) else "a file"


@functools.cache
def _file_mode() -> int:
    """The mode of a new file: 0o666 less the process's umask."""
    return 0o666 & ~_umask()


_UMASK_SET = threading.Lock()


def _umask() -> int:
    """The process's umask, as Linux states it (/proc/self/status, since 4.7); elsewhere
    set to 0 and back, one thread at a time. A thread that read it between the two (two
    batches at their first file) read 0, or put 0 back after it was restored, for every
    file of the process after; and a file another thread makes meanwhile has no umask,
    which reading it spares where it can be read."""
    with suppress(OSError, ValueError), open("/proc/self/status", encoding="ascii") as status:
        for line in status:
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    with _UMASK_SET:
        mask = os.umask(0)
        os.umask(mask)
        return mask


def write_atomic(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same directory and an
    atomic rename: readers see the old file or the new one, never a part. A file that is
    replaced keeps its permissions; a new one gets those the umask leaves."""
    write_all_atomic([(path, data)])


def write_new(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path``, where there is no file, as :func:`write_atomic` does;
    but the temporary file is linked to ``path``, which link(2) refuses where a file is
    there, rather than renamed over it: a file another writer made meanwhile is not
    replaced. Raises FileExistsError where one is. Where link(2) fails otherwise, as on a
    file system without hard links (EPERM on FAT, ENOSYS on FUSE ones such as rclone's,
    EOPNOTSUPP on some network ones), the rename follows one more look; an error that
    is not of the links (a full disk) is then the rename's."""
    target = Path(path)
    with interrupts.held_back(*interrupts.STOPPING):
        temporary = _staged(target, data)
        try:
            try:
                os.link(temporary, target)
            except FileExistsError:
                raise
            except OSError:
                if os.path.lexists(target):
                    raise FileExistsError(errno.EEXIST, os.strerror(errno.EEXIST)) from None
                os.replace(temporary, target)
        except OSError as exc:  # named by the file it was to write, not the temporary one
            raise OSError(exc.errno, exc.strerror, str(target)) from exc
        finally:
            with suppress(FileNotFoundError):
                os.unlink(temporary)


def write_all_atomic(files: Sequence[tuple[str | Path, bytes]], tag: str = "") -> None:
    """Write several files as :func:`write_atomic` does, all or none: every temporary
    file is written before any is renamed, so a write that fails (a full disk) leaves
    none of them new. Ctrl-C, SIGTERM and SIGHUP take effect when the files are written:
    where a termination is not handled it kills the process at once, which left the
    temporary file behind, and an interrupt between two renames left one file new.
    ``tag`` goes into the names of the temporary files, for :func:`remove_staged`."""
    staged: list[tuple[str, Path]] = []
    target = Path()
    with interrupts.held_back(*interrupts.STOPPING):  # the temporary files removed, too
        try:
            for path, data in files:
                target = Path(path)
                staged.append((_staged(target, data, tag), target))
            for temporary, target in staged:
                os.replace(temporary, target)
        except OSError as exc:  # named by the file it was to write, not by a temporary one
            _unstage(staged)
            raise OSError(exc.errno, exc.strerror, str(target)) from exc
        except BaseException:
            _unstage(staged)
            raise


def check_writable(folder: str | Path) -> None:
    """Raise the OSError that writing a new file into ``folder`` would raise, by making
    and removing an empty temporary file there: permissions alone do not tell (root may
    write anywhere they say, and /proc or a read-only mount refuse all the same)."""
    handle, temporary = tempfile.mkstemp(dir=folder, prefix=".inertia-calc-", suffix=".tmp")
    os.close(handle)
    os.unlink(temporary)


def remove_staged(targets: Iterable[str | Path], tag: str) -> None:
    """Remove the temporary files that :func:`write_all_atomic` left beside ``targets``
    where the process writing them was killed (kill -9, the kernel short of memory)
    between making them and renaming them; call it once that process has ended. Only
    those named with ``tag`` (not empty): a file of the user's named like one
    (``.x.html.bak.tmp``), or one another run is writing at the time, is left alone."""
    if not tag:
        raise ValueError("remove_staged needs the tag the files were written with")
    wanted: dict[Path, set[str]] = {}
    for target in map(Path, targets):
        wanted.setdefault(target.parent, set()).add(_staged_prefix(target, tag))
    for folder, prefixes in wanted.items():
        staging = re.compile(rf"({'|'.join(map(re.escape, prefixes))})[a-z0-9_]+\.tmp")
        with suppress(OSError):  # a folder gone or unreadable: nothing of ours to remove
            for entry in os.scandir(folder):
                if staging.fullmatch(entry.name) and entry.is_file(follow_symlinks=False):
                    with suppress(FileNotFoundError):
                        os.unlink(entry.path)


def _unstage(staged: Sequence[tuple[str, Path]]) -> None:
    for temporary, _ in staged:
        with suppress(FileNotFoundError):
            os.unlink(temporary)


def _staged(target: Path, data: bytes, tag: str = "") -> str:
    """A temporary file beside ``target`` holding ``data``, with the mode ``target`` is to
    have (that of the file it replaces, or the umask's): ``.<name>.[<tag>.]<random>.tmp``,
    the name cut where that would be too long (:func:`_staged_prefix`)."""
    try:
        found = os.lstat(target).st_mode
        mode = stat.S_IMODE(found) if stat.S_ISREG(found) else _file_mode()
    except OSError:  # nothing there yet
        mode = _file_mode()
    handle, temporary = tempfile.mkstemp(
        dir=target.parent, prefix=_staged_prefix(target, tag), suffix=".tmp"
    )
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
        os.chmod(temporary, mode)
    except BaseException:
        with suppress(FileNotFoundError):
            os.unlink(temporary)
        raise
    return temporary


NAME_MAX = 255
"""The most bytes a file name may have on the file systems of Linux, macOS and Windows."""
_RANDOM = 8  # the characters tempfile.mkstemp puts between the prefix and the suffix
_HASH = 12  # the hexadecimal digits of the hash that stands for the rest of a long name


def _staged_prefix(target: Path, tag: str) -> str:
    """How the name of a temporary file for ``target`` begins: ``.<name>.[<tag>.]``, the
    random part and ``.tmp`` to follow. Where that would make it longer than the folder
    takes (NAME_MAX bytes, or fewer where the file system says so), which refused a
    target's name of 242 bytes or more, the name is cut at a character and followed by
    ``~`` and a hash of it whole: ``.<cut name>~<hash>.[<tag>.]``."""
    tagged = f".{tag}." if tag else "."
    room = _name_max(target.parent) - len(os.fsencode(f".{tagged}.tmp")) - _RANDOM
    name = os.fsencode(target.name)
    if len(name) <= room:
        return f".{target.name}{tagged}"
    digest = hashlib.sha256(name).hexdigest()[:_HASH]
    sizes = itertools.accumulate(len(os.fsencode(c)) for c in target.name)
    kept = sum(1 for size in sizes if size <= room - 1 - _HASH)
    return f".{target.name[:kept]}~{digest}{tagged}"


def _name_max(folder: Path) -> int:
    """The most bytes a file name in ``folder`` may have: NAME_MAX, or fewer where its
    file system says so (eCryptfs takes 143)."""
    try:
        said = os.pathconf(folder, "PC_NAME_MAX")
    except (OSError, ValueError, AttributeError):  # no such folder; no pathconf (Windows)
        return NAME_MAX
    return min(said, NAME_MAX) if said > 0 else NAME_MAX


def made_here(path: str | Path) -> bool:
    """Whether the regular file at ``path`` (not a link) was made by inertia-calc, as it
    says (see :data:`CREATOR`): what inertia-calc may replace without being told to."""
    path = os.fspath(path)
    if os.path.islink(path) or not os.path.isfile(path):
        return False
    suffix = os.path.splitext(path)[1].lower()
    try:
        if suffix == ".pdf":
            metadata = _pdf_metadata(path)
            creator = metadata.get("/Creator") if metadata else None
            return isinstance(creator, str) and creator.startswith(f"{CREATOR} ")
        marker = _MAKER.get(suffix)
        with open(path, "rb") as stream:
            return marker is not None and marker.search(stream.read(4096)) is not None
    except Exception:  # unreadable, or not a PDF pypdf can read: not ours to replace
        return False


def _pdf_metadata(path: str) -> Any:
    """The document information of a PDF, read by pypdf without a word on stderr (it
    logs what it finds wrong with a file that is not a good PDF)."""
    import logging
    import warnings

    from pypdf import PdfReader

    pypdf_log = logging.getLogger("pypdf")
    level = pypdf_log.level
    pypdf_log.setLevel(logging.CRITICAL)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return PdfReader(path).metadata
    finally:
        pypdf_log.setLevel(level)


def matplotlib_folder() -> None:
    """Give matplotlib a folder it can write, quietly, before it is first imported.

    matplotlib keeps its settings and its list of fonts in ``~/.config/matplotlib`` and
    ``~/.cache/matplotlib`` (``$XDG_CONFIG_HOME``, ``$XDG_CACHE_HOME``), or in
    ``$MPLCONFIGDIR``. Where the home cannot be written (a read-only home, a container's
    ``/``, no home at all) it made a temporary folder in each process, said so in two
    lines of warnings from each, left the workers' folders behind (a worker does not run
    the handlers that remove them at exit), and where no temporary folder could be made
    either, failed on import with a traceback. Here one temporary folder is made for the
    process and the workers it starts (``MPLCONFIGDIR``, which they inherit), and removed
    at exit; where none can be made, the user is told to set ``MPLCONFIGDIR`` (an
    :class:`~calc.errors.InputError`), before anything is drawn. A ``MPLCONFIGDIR`` that
    is set is left as it is, and so is a home matplotlib can write; one set to a folder
    that cannot be written (a file, a read-only folder), which matplotlib passed over for
    a temporary folder in each process, with two lines of warning from each and the
    workers' folders left behind, is an InputError too.

    So is a ``matplotlibrc`` that matplotlib would fail to read as it is imported
    (:func:`_readable_matplotlibrc`); and for the command (:func:`unsaid_matplotlibrc`),
    matplotlib's warnings about the lines of one go unsaid.
    """
    if "matplotlib" in sys.modules:
        return
    _writable_folder()
    _readable_matplotlibrc()
    if _MATPLOTLIBRC_UNSAID:
        import logging

        logging.getLogger("matplotlib").addFilter(_not_of_a_matplotlibrc)


def _writable_folder() -> None:
    """The folder part of :func:`matplotlib_folder`."""
    if given := os.environ.get("MPLCONFIGDIR"):
        if (why := _why_unwritable(Path(given))) is not None:
            from calc.errors import InputError

            raise InputError.single(
                f"{describe(given)} cannot be written: {why}; matplotlib, which draws the "
                "figures, keeps its settings and font list there; set MPLCONFIGDIR to a "
                "folder that can be written, or unset it",
                field="MPLCONFIGDIR",
            )
        return
    if not sys.platform.startswith(("linux", "freebsd")):  # its folders are found otherwise
        return
    home = _matplotlib_home()
    unwritable = next((f for f in home if _why_unwritable(f)), None) if home else None
    if home is not None and unwritable is None:
        return
    try:
        folder = tempfile.mkdtemp(prefix="matplotlib-")
    except OSError:
        from calc.errors import InputError

        where = f"'{unwritable}'" if unwritable else "a home folder"
        raise InputError.single(
            f"is not set, and matplotlib, which draws the figures, can write neither {where} "
            "nor a temporary folder; set MPLCONFIGDIR to a folder that can be written",
            field="MPLCONFIGDIR",
        ) from None
    import atexit
    import logging
    import shutil

    os.environ["MPLCONFIGDIR"] = folder
    atexit.register(shutil.rmtree, folder, ignore_errors=True)
    # the logger that matplotlib takes on import, in this process and the workers it forks
    logging.getLogger("matplotlib.font_manager").addFilter(_not_the_font_list_notice)


def _matplotlibrc() -> str | None:
    """The ``matplotlibrc`` file of the user's that matplotlib reads as it is imported,
    the first of those its ``matplotlib_fname`` looks for that is there and no folder:
    in the working folder, at ``$MATPLOTLIBRC`` or in it, in matplotlib's folder of
    settings (as :func:`_writable_folder` leaves it: ``$MPLCONFIGDIR``, else
    ``~/.config/matplotlib`` on Linux, ``~/.matplotlib`` elsewhere); None where there is
    none, and matplotlib reads only its own."""
    candidates = ["matplotlibrc"]
    if (given := os.environ.get("MATPLOTLIBRC")) is not None:
        candidates += [given, os.path.join(given, "matplotlibrc")]
    if folder := os.environ.get("MPLCONFIGDIR"):
        candidates.append(os.path.join(folder, "matplotlibrc"))
    elif sys.platform.startswith(("linux", "freebsd")):
        if (home := _matplotlib_home()) is not None:
            candidates.append(str(home[0] / "matplotlibrc"))
    else:
        with suppress(RuntimeError):  # no home to be found
            candidates.append(str(Path.home() / ".matplotlib" / "matplotlibrc"))
    return next((c for c in candidates if os.path.exists(c) and not os.path.isdir(c)), None)


def _readable_matplotlibrc() -> None:
    """An :class:`~calc.errors.InputError` where matplotlib would fail to read the user's
    ``matplotlibrc`` (:func:`_matplotlibrc`) as it is imported: text that is not UTF-8
    (a comment with an 'é' saved in Latin-1), or a file it may not open. matplotlib
    then stopped with a traceback, so that every figure of a command failed, though
    they are drawn over its own defaults, not the file's. A pipe, which matplotlib
    waited on for ever, is refused too."""
    from calc.errors import InputError

    if (path := _matplotlibrc()) is None:
        return
    cannot = "matplotlib, which draws the figures, cannot read its settings here"
    try:
        if stat.S_ISFIFO(os.stat(path).st_mode):
            raise InputError.single(
                f"{cannot}: it is a pipe, read as it starts; move it away", file=path
            )
        with open(path, "rb") as stream:
            data = stream.read()
    except OSError as exc:
        raise InputError.single(
            f"{cannot}: {exc.strerror}; move it away or make it readable", file=path
        ) from None
    from calc.yamlfile import decode

    try:
        decode(data, path)
    except InputError as exc:
        (problem,) = exc.problems
        raise InputError.single(
            f"{cannot}: {problem.message}", file=path, line=problem.line, column=problem.column
        ) from None


# Whether matplotlib's warnings about the lines of a ``matplotlibrc`` go unsaid
# (:func:`unsaid_matplotlibrc`).
_MATPLOTLIBRC_UNSAID = False


def unsaid_matplotlibrc() -> None:
    """Leave unsaid, in this process and the workers it forks, what matplotlib warns of
    the lines of a ``matplotlibrc`` as it is imported (a bad value, a key it does not
    know or that is written twice): the command's figures are drawn over matplotlib's
    own defaults (:func:`figure_settings`), not the file's, and its few lines of warning
    for each line came from each process of a batch, 15 lines for two bad lines in a
    batch on two workers. A script's own figures use the file: there matplotlib's
    warnings stand, as the command alone calls this."""
    global _MATPLOTLIBRC_UNSAID
    _MATPLOTLIBRC_UNSAID = True


def _not_of_a_matplotlibrc(record: logging.LogRecord) -> bool:
    """False for matplotlib's warnings about the lines of a ``matplotlibrc``: those of
    the function that reads one."""
    return record.funcName != "_rc_params_in_file"


# The settings of matplotlib's that are no part of a figure's looks, which
# matplotlib.style.use leaves as they are (its docstring lists them), and so does
# matplotlib_defaults.
NOT_STYLE = frozenset({
    "backend", "backend_fallback", "date.epoch", "docstring.hardcopy",
    "figure.max_open_warning", "figure.raise_window", "interactive", "savefig.directory",
    "timezone", "tk.window_focus", "toolbar", "webagg.address", "webagg.open_in_browser",
    "webagg.port", "webagg.port_retries",
})  # fmt: skip


def matplotlib_defaults() -> dict[str, Any]:
    """matplotlib's own defaults for the settings in which this process differs from
    them, for ``matplotlib.rc_context``: a figure of inertia-calc's is drawn the same
    whatever the user's ``matplotlibrc`` says (in the working folder, in
    ``$MATPLOTLIBRC`` or ``$MPLCONFIGDIR``, in ``~/.config/matplotlib``) or a script has
    set. With ``text.usetex: True`` in it, every figure failed where LaTeX is not
    installed, and a dark ``axes.facecolor`` hid the black lines. Empty where nothing
    differs, as without a ``matplotlibrc``: then it costs only the look (0.2 ms)."""
    import matplotlib

    current = matplotlib.rcParams
    return {
        key: value
        for key, value in dict.items(matplotlib.rcParamsDefault)
        if key not in NOT_STYLE and dict.__getitem__(current, key) != value
    }


def figure_settings(salt: str, style: dict[str, Any] | None = None) -> dict[str, Any]:
    """The settings, for ``matplotlib.rc_context``, that a figure of inertia-calc's is
    drawn and written in: ``style`` over matplotlib's own defaults
    (:func:`matplotlib_defaults`), and the ids of an SVG drawn from ``salt`` (the same in
    every run)."""
    return {**matplotlib_defaults(), **(style or {}), "svg.hashsalt": f"{CREATOR}:{salt}"}


def _not_the_font_list_notice(record: logging.LogRecord) -> bool:
    """False for matplotlib's notice that it is building its font list (where that takes
    over 5 s: thousands of fonts, a loaded machine), which a new temporary folder makes it
    do in every run: a line in each worker that the user could act on only by setting
    MPLCONFIGDIR, which the README says. matplotlib's other messages pass."""
    return not str(record.msg).startswith("Matplotlib is building the font cache")


def _matplotlib_home() -> tuple[Path, Path] | None:
    """The folders matplotlib keeps its settings and its cache in on Linux without
    MPLCONFIGDIR, as it finds them; None where there is no home."""
    try:
        config = os.environ.get("XDG_CONFIG_HOME") or str(Path.home() / ".config")
        cache = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    except RuntimeError:  # no home to be found
        return None
    return Path(config, "matplotlib"), Path(cache, "matplotlib")


def _why_unwritable(folder: Path) -> str | None:
    """Why ``folder`` is not, and cannot be made, a folder this process can write; None
    where it is or can be."""
    try:
        folder = folder.resolve()
        if folder.exists() and not folder.is_dir():
            return "it is not a folder"
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        return str(exc.strerror)
    return None if os.access(folder, os.W_OK) else "Permission denied"
