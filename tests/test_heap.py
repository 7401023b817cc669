"""The heap frozen for a block, and thawed after it unless the caller had frozen it."""

from __future__ import annotations

import gc

from calc import heap


def test_frozen_for_the_block_only() -> None:
    """Frozen in the block, where a caller's freezing can be told (not on Python 3.12)."""
    gc.unfreeze()
    with heap.frozen():
        assert (gc.get_freeze_count() > 0) == heap.FREEZE_COUNT_TELLS
    assert gc.get_freeze_count() == 0


def test_what_the_caller_froze_stays_frozen() -> None:
    gc.unfreeze()
    gc.freeze()
    try:
        with heap.frozen():
            pass
        assert gc.get_freeze_count() > 0
    finally:
        gc.unfreeze()


def test_thawed_after_a_collection_too() -> None:
    """After a full collection, which on Python 3.12 puts its immortal objects among the
    frozen ones, the block left the whole heap frozen there: what a long-running program
    held at a call of check() was never collected again. The count after the block is
    the one the collection left (0, but on 3.12)."""
    gc.unfreeze()
    gc.collect()
    left = gc.get_freeze_count()
    with heap.frozen():
        pass
    assert gc.get_freeze_count() == left
