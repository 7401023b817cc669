"""The cyclic garbage collector kept off the objects that live for the whole run."""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def frozen() -> Iterator[None]:
    """The objects alive now frozen out of the collector's view (``gc.freeze``) for the
    block, so that its full collections stop walking them again and again; thawed after
    it, unless some were frozen before it: ``gc.unfreeze`` thaws everything, and would
    undo what the caller froze."""
    before = gc.get_freeze_count()
    gc.freeze()
    try:
        yield
    finally:
        if before == 0:
            gc.unfreeze()
