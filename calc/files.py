"""Writing files whole: through a temporary file and an atomic rename."""

from __future__ import annotations

import functools
import os
import stat
import tempfile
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
    target = Path(path)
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
        os.replace(temporary, target)
    except BaseException:
        with suppress(FileNotFoundError):
            os.unlink(temporary)
        raise
