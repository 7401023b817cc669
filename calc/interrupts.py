"""Ctrl-C once: held back while a block runs that must not be cut in the middle, and
ignored after the first while the command ends."""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from types import FrameType


def only_once() -> None:
    """From now on Ctrl-C raises KeyboardInterrupt the first time only; from then on
    SIGINT is ignored, for the rest of the process.

    Once interrupted, the command is ending, and what it still does must not be cut
    short by the next Ctrl-C: removing a temporary file, stopping its workers, saying
    that it was interrupted (once), Python's own shutdown (where a KeyboardInterrupt
    prints a traceback, and where at the very end a handler set from Python is no more
    and Ctrl-C would kill the process; an ignored signal stays ignored). Where SIGINT is
    ignored (nohup, a background job) or handled otherwise it is left so, and outside
    the main thread nothing is changed.
    """
    if threading.current_thread() is not threading.main_thread():
        return
    if signal.getsignal(signal.SIGINT) is not signal.default_int_handler:
        return
    signal.signal(signal.SIGINT, _interrupt_once)


def _interrupt_once(signum: int, frame: FrameType | None) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    raise KeyboardInterrupt


@contextmanager
def held_back(*signums: int) -> Iterator[None]:
    """Ctrl-C (or each of ``signums``, by default SIGINT alone) during the block takes
    effect when it ends, through the handler there was (KeyboardInterrupt as usual;
    nothing where SIGINT is ignored).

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
    previous = {
        signum: signal.signal(signum, lambda number, frame: held.append(number))
        for signum in signums or (signal.SIGINT,)
    }
    try:
        yield
    finally:  # None: a handler not set from Python, which cannot be set back
        for signum, handler in previous.items():
            signal.signal(signum, signal.SIG_DFL if handler is None else handler)
    for signum in dict.fromkeys(held):
        signal.raise_signal(signum)
