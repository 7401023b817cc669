"""Ctrl-C held back over a block: it takes effect at the end, through the handler there was.
Ctrl-C not swallowed by a block: raised again at its end. Ctrl-C only once: ignored after
the first."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
from pathlib import Path

import pytest
from conftest import PAPER_MOTOR

from calc import interrupts


def interrupted_block(reached: list[str]) -> None:
    with interrupts.held_back():
        os.kill(os.getpid(), signal.SIGINT)  # Python runs the handler before the next line
        reached.append("end of the block")


def test_an_interrupt_is_raised_after_the_block() -> None:
    reached: list[str] = []
    with pytest.raises(KeyboardInterrupt):
        interrupted_block(reached)
    assert reached == ["end of the block"]
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_where_ctrl_c_is_ignored_it_stays_ignored() -> None:
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        reached: list[str] = []
        interrupted_block(reached)
        assert reached == ["end of the block"]
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGINT, previous)


def test_outside_the_main_thread_the_block_just_runs() -> None:
    outcome: list[object] = []

    def block() -> None:
        with interrupts.held_back():
            outcome.append(signal.getsignal(signal.SIGINT))

    thread = threading.Thread(target=block)
    thread.start()
    thread.join()
    assert outcome == [signal.default_int_handler]


def test_a_signal_held_back_is_taken_where_the_block_raises() -> None:
    """A Ctrl-C during a write that then fails (a full disk) was lost with the block's
    exception; it is taken, and replaces it."""

    def full_disk_while_interrupted() -> None:
        with interrupts.held_back():
            os.kill(os.getpid(), signal.SIGINT)
            raise OSError(28, "No space left on device")

    with pytest.raises(KeyboardInterrupt) as caught:
        full_disk_while_interrupted()
    assert isinstance(caught.value.__context__, OSError)
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_several_signals_are_held_back_and_each_taken_once() -> None:
    seen: list[int] = []
    previous = signal.signal(signal.SIGTERM, lambda signum, frame: seen.append(signum))
    try:
        with interrupts.held_back(signal.SIGINT, signal.SIGTERM):
            os.kill(os.getpid(), signal.SIGTERM)
            os.kill(os.getpid(), signal.SIGTERM)
            assert seen == []
        assert seen == [signal.SIGTERM]
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    finally:
        signal.signal(signal.SIGTERM, previous)


def test_only_the_first_ctrl_c_interrupts() -> None:
    """(The handler is set back after each test, see conftest.)"""
    interrupts.only_once()
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)  # Python runs the handler before the next line
    os.kill(os.getpid(), signal.SIGINT)  # ignored, and so to the end of the process
    assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN


def test_only_once_leaves_an_ignored_ctrl_c_ignored() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    interrupts.only_once()
    assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN


def swallowing_block(reached: list[str], *signums: int) -> None:
    """A block that catches what Ctrl-C raises and goes on, as WeasyPrint drawing an SVG."""
    with interrupts.not_swallowed(*signums):
        try:
            os.kill(os.getpid(), signums[0] if signums else signal.SIGINT)
        except BaseException:
            reached.append("caught")
        reached.append("end of the block")


def test_an_interrupt_a_block_swallows_is_raised_at_its_end() -> None:
    reached: list[str] = []
    with pytest.raises(KeyboardInterrupt):
        swallowing_block(reached)
    assert reached == ["caught", "end of the block"]
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def interrupted_unswallowed(reached: list[str]) -> None:
    with interrupts.not_swallowed():
        os.kill(os.getpid(), signal.SIGINT)
        reached.append("end of the block")


def test_an_interrupt_a_block_does_not_swallow_is_raised_once() -> None:
    reached: list[str] = []
    with pytest.raises(KeyboardInterrupt):
        interrupted_unswallowed(reached)
    assert reached == []
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    with interrupts.not_swallowed():  # and nothing is left over for the next block
        reached.append("quiet")
    assert reached == ["quiet"]


def test_an_interrupt_a_block_turns_into_its_own_error_is_raised_in_its_place() -> None:
    """matplotlib's C code, where a Python call it makes raises (an interrupt among
    them), raises its own ValueError and drops the interrupt: that error, coming from
    the interrupt, is not a bug but the interrupt, raised with the error as its cause."""
    reached: list[str] = []

    def block() -> None:
        with interrupts.not_swallowed():
            try:
                os.kill(os.getpid(), signal.SIGINT)  # Python runs the handler before the next line
            except BaseException:
                raise ValueError("Invalid affine transformation matrix") from None
            reached.append("end of the block")

    with pytest.raises(KeyboardInterrupt) as raised:
        block()
    assert reached == []
    assert isinstance(raised.value.__cause__, ValueError)
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_an_error_in_a_block_not_interrupted_is_raised_as_it_is() -> None:
    with pytest.raises(ValueError, match="its own"), interrupts.not_swallowed():
        raise ValueError("its own")


def test_a_signal_not_swallowed_keeps_what_its_handler_does() -> None:
    seen: list[int] = []
    previous = signal.signal(signal.SIGTERM, lambda signum, frame: seen.append(signum))
    try:
        reached: list[str] = []
        swallowing_block(reached, signal.SIGTERM)  # a handler that raises nothing
        assert (seen, reached) == ([signal.SIGTERM], ["end of the block"])
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        swallowing_block(reached, signal.SIGTERM)  # ignored, and left so
        assert signal.getsignal(signal.SIGTERM) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGTERM, previous)


def test_a_handler_set_by_the_handler_is_left_in_place() -> None:
    """calc.interrupts.only_once: the first Ctrl-C is raised again, and Ctrl-C stays
    ignored after it."""
    previous = signal.signal(signal.SIGINT, interrupts._interrupt_once)
    try:
        reached: list[str] = []
        with pytest.raises(KeyboardInterrupt):
            swallowing_block(reached)
        assert reached == ["caught", "end of the block"]
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGINT, previous)


def test_an_interrupt_lost_in_a_finalizer_is_raised_at_the_end_of_the_block(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Python prints an exception raised in a finalizer (sys.unraisablehook) and goes on;
    here it is raised again instead, and not printed."""
    printed: list[object] = []
    monkeypatch.setattr(sys, "unraisablehook", printed.append)

    class Finalized:
        def __del__(self) -> None:
            os.kill(os.getpid(), signal.SIGINT)

    reached: list[str] = []

    def block() -> None:
        with interrupts.not_swallowed():
            Finalized()  # its finalizer runs at once, and the interrupt with it
            reached.append("end of the block")

    with pytest.raises(KeyboardInterrupt):
        block()
    assert reached == ["end of the block"]
    assert printed == []
    assert sys.unraisablehook == printed.append


# A script's start: Ctrl-C the first time the function CALLER calls OWNER.METHOD (of
# MODULE), once the script goes on to run the command.
CTRL_C_ONCE = """
import importlib, os, signal, sys
owner = getattr(importlib.import_module({module!r}), {owner!r})
method = getattr(owner, {method!r})
def interrupted(*args, **kwargs):
    if sys._getframe(1).f_code.co_name == {caller!r}:
        setattr(owner, {method!r}, method)
        os.kill(os.getpid(), signal.SIGINT)
    return method(*args, **kwargs)
setattr(owner, {method!r}, interrupted)
"""
# Ctrl-C while a compiled module is set up: matplotlib's ft2font (pybind11) makes its
# enums by calling Python's enum module from its C++ code, which the import system runs
# through _call_with_frames_removed ...
IN_ITS_SET_UP = CTRL_C_ONCE.format(
    module="enum", owner="EnumType", method="__call__", caller="_call_with_frames_removed"
)
# ... or once ft2font is made, before it is set up (the import system names it there) ...
BEFORE_ITS_SET_UP = """
import os, signal
import _frozen_importlib as bootstrap
named = bootstrap._init_module_attrs
def interrupted(spec, module, *args, **kwargs):
    module = named(spec, module, *args, **kwargs)
    if spec.name == "matplotlib.ft2font":
        os.kill(os.getpid(), signal.SIGINT)
    return module
bootstrap._init_module_attrs = interrupted
"""
# ... or once matplotlib's C code asks a transform for its matrix as it draws
# (Path.cleaned calls it, which calls this): the C code made a ValueError of it.
WHILE_IT_DRAWS = CTRL_C_ONCE.format(
    module="matplotlib.transforms", owner="Affine2DBase", method="__array__", caller="cleaned"
)
THE_COMMAND = """
import sys
from calc.__main__ import main
sys.argv = ["inertia", *sys.argv[1:]]
main()
"""


@pytest.mark.parametrize(
    ("where", "suffix"),
    [(IN_ITS_SET_UP, "png"), (BEFORE_ITS_SET_UP, "png"), (WHILE_IT_DRAWS, "svg"),
     (WHILE_IT_DRAWS, "pdf")],
    ids=["in a module's set-up", "before it", "drawing svg", "drawing pdf"],
)  # fmt: skip
def test_ctrl_c_in_the_c_code_of_a_library_is_an_interrupt(
    tmp_path: Path, where: str, suffix: str
) -> None:
    """Ctrl-C as `inertia simulate --plot` imports matplotlib or draws. A KeyboardInterrupt
    raised in the Python code that a pybind11 module's set-up calls, or before the
    set-up, left the module half made, and Python's shutdown then aborted ("Fatal Python
    error: PyThreadState_Get", exit code 134), one Ctrl-C in 70; one raised where
    matplotlib's C code calls Python as it draws came out as its ValueError, and the
    command ended in a traceback. Each is an interrupt like any other, the plot unwritten."""
    plot = tmp_path / f"motion.{suffix}"
    done = subprocess.run(
        [sys.executable, "-c", where + THE_COMMAND, "simulate", str(PAPER_MOTOR),
         "--mode", "continuous-stick-slip", "--plot", str(plot)],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    assert (done.returncode, done.stderr) == (130, "inertia: interrupted\n")
    assert list(tmp_path.iterdir()) == []


# The command, with Ctrl-C as Python shuts down once it is done (atexit runs then).
CTRL_C_AT_ITS_END = """
import atexit, os, signal, sys
atexit.register(lambda: os.kill(os.getpid(), signal.SIGINT))
from calc.__main__ import main
sys.argv = ["inertia", "--version"]
main()
"""


def test_ctrl_c_once_the_command_is_done_is_ignored() -> None:
    """Its output written, the command takes a third of a second more to shut Python
    down: a Ctrl-C there printed a KeyboardInterrupt's traceback, or later in the
    shutdown killed the command (a status of 130 after a run that had succeeded, and
    nothing said). It is ignored: the command has done what it was asked."""
    done = subprocess.run(
        [sys.executable, "-c", CTRL_C_AT_ITS_END], capture_output=True, text=True, check=False
    )
    assert (done.returncode, done.stderr) == (0, "")
    assert done.stdout.startswith("inertia-calc ")


def test_compiled_modules_are_held_back_once(monkeypatch: pytest.MonkeyPatch) -> None:
    """Set up again (a second `main` in one process, as the tests run it), the loader's
    methods are not wrapped twice."""
    from importlib.machinery import ExtensionFileLoader

    for name in ("create_module", "exec_module"):  # as they were, after the test
        monkeypatch.setattr(ExtensionFileLoader, name, getattr(ExtensionFileLoader, name))
    interrupts.whole_extension_imports()
    wrapped = (ExtensionFileLoader.create_module, ExtensionFileLoader.exec_module)
    interrupts.whole_extension_imports()
    assert (ExtensionFileLoader.create_module, ExtensionFileLoader.exec_module) == wrapped
