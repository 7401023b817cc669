"""Ctrl-C held back while a block runs that must not be cut in the middle."""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def held_back() -> Iterator[None]:
    """Ctrl-C during the block takes effect when it ends, through the handler there was
    (KeyboardInterrupt as usual; nothing where SIGINT is ignored).

    Python raises KeyboardInterrupt wherever the main thread happens to be, and some
    places cannot take it: in a weak reference's callback, as the import system has, it
    is printed and lost, and the command runs on; in the first ``submit`` of a process
    pool, between making the thread that feeds the workers and starting it, it leaves
    a pool that cannot be shut down. Signal handlers can be set in the main thread only;
    elsewhere the block runs as it is.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    held: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: held.append(signum))
    try:
        yield
    finally:  # None: a handler not set from Python, which cannot be set back
        signal.signal(signal.SIGINT, signal.SIG_DFL if previous is None else previous)
    if held:
        signal.raise_signal(signal.SIGINT)
