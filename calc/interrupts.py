"""Ctrl-C once: held back while a block runs that must not be cut in the middle, raised
again where a block caught it and went on, and ignored after the first while the command
ends."""

from __future__ import annotations

import functools
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from contextlib import ExitStack, contextmanager
from importlib.machinery import ExtensionFileLoader
from types import FrameType
from typing import Any

# (SIGHUP: where there is one; not on Windows)
STOPPING: tuple[int, ...] = (
    signal.SIGINT,
    signal.SIGTERM,
    *([signal.SIGHUP] if hasattr(signal, "SIGHUP") else []),
)
"""The signals that stop a command: Ctrl-C, and a termination or a hang-up (the terminal
closed, the ssh session lost). A signal ignored when the command starts (``nohup``)
stays ignored."""
TERMINATING = STOPPING[1:]
"""The signals of :data:`STOPPING` that end a command as SIGTERM does."""


class Terminated(SystemExit):
    """The end of a command by a termination or a hang-up (SIGTERM, SIGHUP), which it
    catches where it has files to leave whole: exit code 128 + the signal's number."""

    def __init__(self, signum: int) -> None:
        super().__init__(128 + signum)
        self.signal = signal.Signals(signum)

    def __str__(self) -> str:
        """'terminated (SIGTERM)', 'hung up (SIGHUP)': what the command says as it ends."""
        hangup = getattr(signal, "SIGHUP", None)  # not on Windows
        return f"{'hung up' if self.signal == hangup else 'terminated'} ({self.signal.name})"


def handlers_settable() -> bool:
    """Whether this thread may set signal handlers: Python lets the main thread alone
    set them (elsewhere ``signal.signal`` raises a ValueError), and delivers every
    signal there."""
    return threading.current_thread() is threading.main_thread()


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
    if not handlers_settable():
        return
    if signal.getsignal(signal.SIGINT) is not signal.default_int_handler:
        return
    signal.signal(signal.SIGINT, _interrupt_once)


def ignored_from_now_on() -> None:
    """Ctrl-C is ignored for the rest of the process: the command has done its work, and
    what is left is Python's shutdown (a third of a second, once matplotlib and pint are
    loaded), which a KeyboardInterrupt would litter with a traceback and, at its very
    end, where a handler set from Python is no more, Ctrl-C would kill (a status of 130
    after a run that had succeeded). Outside the main thread nothing is changed."""
    if handlers_settable():
        signal.signal(signal.SIGINT, signal.SIG_IGN)


def _interrupt_once(signum: int, frame: FrameType | None) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    raise KeyboardInterrupt


@contextmanager
def held_back(*signums: int) -> Iterator[None]:
    """Ctrl-C (or each of ``signums``, by default SIGINT alone) during the block takes
    effect when it ends, through the handler there was (KeyboardInterrupt as usual;
    nothing where SIGINT is ignored), also where the block ends by an exception, which
    what the handler raises then replaces.

    Python raises KeyboardInterrupt wherever the main thread happens to be, and some
    places cannot take it: in a weak reference's callback, as the import system has, it
    is printed and lost, and the command runs on; in the first ``submit`` of a process
    pool, between making the thread that feeds the workers and starting it, it leaves
    a pool that cannot be shut down. Signal handlers can be set in the main thread only;
    elsewhere the block runs as it is.
    """
    if not handlers_settable():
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
        # taken where the block raised too: a termination is not lost to a full disk
        for signum in dict.fromkeys(held):
            signal.raise_signal(signum)


def whole_extension_imports() -> None:
    """From now on a signal that stops the command (:data:`STOPPING`) while a compiled
    module is loaded takes effect once it is loaded (see :func:`held_back`): from its
    making (the loader's ``create_module``) to the end of its set-up (``exec_module``),
    which the import system runs next.

    pybind11's modules (matplotlib's ft2font, _path, _image) call Python code as they
    are set up, to make their enums: a KeyboardInterrupt raised there, or between the
    module's making and its set-up, left it half made, and Python's shutdown then
    aborted ("Fatal Python error: PyThreadState_Get", exit code 134), one Ctrl-C in 70
    pressed as `inertia simulate --plot` imported matplotlib. Loading a module takes
    milliseconds at most.
    """
    if getattr(ExtensionFileLoader.create_module, "held_back", False):
        return
    make, set_up = ExtensionFileLoader.create_module, ExtensionFileLoader.exec_module

    @functools.wraps(make)
    def create_module(loader: Any, spec: Any) -> Any:
        holding = ExitStack()
        holding.enter_context(held_back(*STOPPING))
        try:
            module = make(loader, spec)
        except BaseException:
            holding.close()
            raise
        _LOADING[id(module)] = holding
        return module

    @functools.wraps(set_up)
    def exec_module(loader: Any, module: Any) -> None:
        holding = _LOADING.pop(id(module), None)
        try:
            set_up(loader, module)
        finally:
            if holding is not None:
                holding.close()

    create_module.held_back = True  # type: ignore[attr-defined]
    ExtensionFileLoader.create_module = create_module  # type: ignore[method-assign,assignment]
    ExtensionFileLoader.exec_module = exec_module  # type: ignore[method-assign,assignment]


# The compiled modules made and not yet set up (by id), each with the block holding the
# signals back until it is (see whole_extension_imports).
_LOADING: dict[int, ExitStack] = {}


@contextmanager
def not_swallowed(*signums: int) -> Iterator[None]:
    """What the handler of Ctrl-C (or of each of ``signums``, by default SIGINT alone)
    raises during the block is raised again when the block ends, should the block have
    caught it and gone on, or raised an error of its own in its place.

    WeasyPrint catches every exception while it draws an SVG image, KeyboardInterrupt
    and SystemExit too, logs an error and goes on without the rest of the figure; where a
    weak reference's callback or a finalizer runs, Python prints the exception and goes
    on. Either way the interrupt is lost, and what the block made is not whole; one that
    is to be raised again is not printed as lost. matplotlib's C code, where a Python call
    it makes raises (an interrupt among them), raises a ValueError of its own in its place
    ("Invalid affine transformation matrix"): that error is the interrupt's doing, not a
    bug, and is raised as the interrupt's cause. A signal that is ignored or not handled
    from Python is left as it is, and so is a handler that the handler sets in its place
    (:func:`only_once`: ignored); signal handlers can be set in the main thread only,
    elsewhere the block runs as it is.
    """
    if not handlers_settable():
        yield
        return
    raised: list[BaseException] = []
    previous: dict[int, Callable[[int, FrameType | None], Any]] = {}

    def noting(signum: int, frame: FrameType | None) -> None:
        try:
            previous[signum](signum, frame)
        except BaseException as exc:
            raised.append(exc)
            raise

    def unless_raised_again(unraisable: Any) -> None:
        if not any(unraisable.exc_value is exc for exc in raised):
            printing(unraisable)

    for signum in signums or (signal.SIGINT,):
        handler = signal.getsignal(signum)
        if callable(handler):
            previous[signum] = handler
            signal.signal(signum, noting)
    printing, sys.unraisablehook = sys.unraisablehook, unless_raised_again
    try:
        yield
    except BaseException as exc:
        if raised and not any(exc is interrupt for interrupt in raised):
            raise raised[0] from exc
        raise
    finally:
        sys.unraisablehook = printing
        for signum, handler in previous.items():
            if signal.getsignal(signum) is noting:
                signal.signal(signum, handler)
    if raised:
        raise raised[0]
