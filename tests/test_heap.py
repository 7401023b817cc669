"""The heap frozen for a block, and thawed after it unless the caller had frozen it."""

from __future__ import annotations

import gc

from calc import heap


def test_frozen_for_the_block_only() -> None:
    gc.unfreeze()
    with heap.frozen():
        assert gc.get_freeze_count() > 0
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
