"""Writing files whole: through a temporary file and an atomic rename."""

from __future__ import annotations

import functools
import os
import stat
import tempfile
from collections.abc import Sequence
from contextlib import suppress
from pathlib import Path


@functools.cache
def _file_mode() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


def write_atomic(path: str | Path, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same directory and an
    atomic rename: readers see the old file or the new one, never a part. A file that is
    replaced keeps its permissions; a new one gets those the umask leaves."""
    write_all_atomic([(path, data)])


def write_all_atomic(files: Sequence[tuple[str | Path, bytes]]) -> None:
    """Write several files as :func:`write_atomic` does, all or none: every temporary
    file is written before any is renamed, so a write that fails (a full disk) leaves
    none of them new."""
    staged: list[tuple[str, Path]] = []
    target = Path()
    try:
        for path, data in files:
            target = Path(path)
            staged.append((_staged(target, data), target))
        for temporary, target in staged:
            os.replace(temporary, target)
    except OSError as exc:  # named by the file it was to write, not by a temporary one
        _unstage(staged)
        raise OSError(exc.errno, exc.strerror, str(target)) from exc
    except BaseException:
        _unstage(staged)
        raise


def _unstage(staged: Sequence[tuple[str, Path]]) -> None:
    for temporary, _ in staged:
        with suppress(FileNotFoundError):
            os.unlink(temporary)


def _staged(target: Path, data: bytes) -> str:
    """A temporary file beside ``target`` holding ``data``, with the mode ``target`` is to
    have (that of the file it replaces, or the umask's)."""
    try:
        found = os.lstat(target).st_mode
        mode = stat.S_IMODE(found) if stat.S_ISREG(found) else _file_mode()
    except OSError:  # nothing there yet
        mode = _file_mode()
    handle, temporary = tempfile.mkstemp(
        dir=target.parent, prefix=f".{target.name}.", suffix=".tmp"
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
