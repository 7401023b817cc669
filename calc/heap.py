"""The cyclic garbage collector kept off the objects that live for the whole run."""

from __future__ import annotations

import gc
import sys
from collections.abc import Iterator
from contextlib import contextmanager

# Whether the count of frozen objects tells what a caller froze: Python 3.12's collector
# moves immortal objects among the frozen ones (375 after a gc.collect() of a bare
# interpreter, with nothing frozen), so that there every block after the first full
# collection took the heap for the caller's, and left it frozen for good: what was alive
# at a call of check() or make_datasheets(jobs=1) in a long-running program was never
# collected again, the garbage cycles among it too.
FREEZE_COUNT_TELLS = sys.version_info[:2] != (3, 12)


@contextmanager
def frozen() -> Iterator[None]:
    """The objects alive now frozen out of the collector's view (``gc.freeze``) for the
    block, so that its full collections stop walking them again and again; thawed after
    it, unless some were frozen before it: ``gc.unfreeze`` thaws everything, and would
    undo what the caller froze. Where that cannot be told (:data:`FREEZE_COUNT_TELLS`,
    Python 3.12), nothing is frozen: the block's collections take longer, and leave no
    object out of view after it."""
    if not FREEZE_COUNT_TELLS:
        yield
        return
    before = gc.get_freeze_count()
    gc.freeze()
    try:
        yield
    finally:
        if before == 0:
            gc.unfreeze()
