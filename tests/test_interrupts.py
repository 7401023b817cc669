"""Ctrl-C held back over a block: it takes effect at the end, through the handler there was.
Ctrl-C only once: ignored after the first."""

from __future__ import annotations

import os
import signal
import threading

import pytest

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
