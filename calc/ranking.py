"""Ranking the modes of operation by velocity, start-up time and smoothness."""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, Literal, TypeVar

from calc.modes import Mode

RankBy = Literal["velocity", "startup", "smoothness"]
RANK_BY: tuple[RankBy, ...] = ("velocity", "startup", "smoothness")
HIGHER_IS_BETTER: dict[RankBy, bool] = {"velocity": True, "startup": False, "smoothness": True}

# Values closer than this (relative) count as equal and share a rank: far below the
# precision of any motor parameter, far above the rounding of the formulas.
TIE_TOLERANCE = 1e-9

K = TypeVar("K")
V = TypeVar("V")


class ReadOnlyMapping(Mapping[K, V]):
    """A read-only copy of a mapping, as a MappingProxyType of one is, but one that
    pickles and deep-copies (a process pool, copy.deepcopy, dataclasses.asdict and
    astuple), which a MappingProxyType cannot."""

    __slots__ = ("_items",)

    def __init__(self, items: Mapping[K, V]) -> None:
        self._items = dict(items)

    def __getitem__(self, key: K) -> V:
        return self._items[key]

    def __iter__(self) -> Iterator[K]:
        return iter(self._items)

    def __len__(self) -> int:
        return len(self._items)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self._items!r})"

    def __hash__(self) -> int:
        """Of its items, as read-only as they are: the frozen results that hold one
        (Ranking, Evaluation, Verdict) hash by value, as the others do (Mapping's own is
        None, for the mutable mappings)."""
        return hash(frozenset(self._items.items()))

    def __reduce__(self) -> tuple[Any, ...]:
        return (type(self), (self._items,))


@dataclass(frozen=True)
class Ranking:
    """The modes in order of each criterion, best first, and each mode's rank.

    Ranks are competition ranks: modes with equal values share a rank and the next
    rank is skipped (1, 1, 3, 4). Values count as equal within :data:`TIE_TOLERANCE`,
    and so do values linked by a chain of such ties. Equal modes keep the paper's order
    in the lists.
    """

    order: Mapping[RankBy, tuple[Mode, ...]]
    ranks: Mapping[RankBy, Mapping[Mode, int]]

    def __post_init__(self) -> None:
        """The mappings are made read-only, as frozen as the result that holds them."""
        ranks = ReadOnlyMapping({c: ReadOnlyMapping(r) for c, r in self.ranks.items()})
        object.__setattr__(self, "order", ReadOnlyMapping(self.order))
        object.__setattr__(self, "ranks", ranks)

    def to_dict(self) -> dict[str, list[str]]:
        """{"velocity": ["continuous-slip-slip", ...], ...}"""
        return {criterion: [str(m) for m in self.order[criterion]] for criterion in RANK_BY}


def _better(a: float, b: float, higher: bool) -> bool:
    margin = TIE_TOLERANCE * max(abs(a), abs(b))
    return a > b + margin if higher else a < b - margin


def rank(values: Mapping[RankBy, Mapping[Mode, float]], modes: Sequence[Mode]) -> Ranking:
    """Rank ``modes`` by each criterion.

    Parameters
    ----------
    values : mapping
        For each criterion, the value of each mode (velocity [m/s], start-up time [s],
        smoothness [-]).
    modes : sequence of Mode
        The modes to rank, in the order ties are listed.

    Returns
    -------
    Ranking

    Examples
    --------
    >>> m = list(Mode)
    >>> r = rank({"velocity": dict(zip(m, [1, 3, 2, 3])), "startup": dict(zip(m, [1, 2, 3, 4])),
    ...           "smoothness": dict(zip(m, [0.5, 1.6, 0.5, 2.7]))}, m)
    >>> [str(x) for x in r.order["velocity"]]
    ['continuous-stick-slip', 'continuous-slip-slip', 'discrete-slip-slip', 'discrete-stick-slip']
    >>> [r.ranks["smoothness"][x] for x in m]
    [3, 2, 3, 1]
    """
    order: dict[RankBy, tuple[Mode, ...]] = {}
    ranks: dict[RankBy, dict[Mode, int]] = {}
    for criterion in RANK_BY:
        ranks[criterion] = _competition_ranks(values[criterion], modes, HIGHER_IS_BETTER[criterion])
        order[criterion] = _in_rank_order(ranks[criterion], modes)
    return Ranking(order, ranks)


def best_first(
    values: Mapping[Mode, float], modes: Sequence[Mode], higher: bool = True
) -> tuple[Mode, ...]:
    """``modes`` best first by ``values`` (the highest, or with ``higher=False`` the
    lowest), modes that tie as :func:`rank` ties them in the order of ``modes``: the
    order of a ranking's lists, where a unit in the last place between two equal
    velocities does not decide which is named first.

    >>> m = list(Mode)
    >>> [str(x) for x in best_first({m[0]: 0.032, m[2]: 0.032 * (1 + 1e-15)}, [m[0], m[2]])]
    ['discrete-stick-slip', 'discrete-slip-slip']
    """
    return _in_rank_order(_competition_ranks(values, modes, higher), modes)


def _competition_ranks(
    of: Mapping[Mode, float], modes: Sequence[Mode], higher: bool
) -> dict[Mode, int]:
    # best first; a mode that ties with the one before it shares its rank, so that
    # ties are passed along: of 0.5 + 8e-10, 0.5 + 4e-10 and 0.5, the last ties the
    # second, which ties the first, and all share rank 1. Counting the modes better
    # than each gave 1, 1, 2: the last tied the second without sharing its rank, and
    # a 2 followed two modes of rank 1, no competition rank.
    best = sorted(modes, key=lambda mode: -of[mode] if higher else of[mode])
    rank_of: dict[Mode, int] = {}
    for place, mode in enumerate(best):
        before = best[place - 1]
        tied = place > 0 and not _better(of[before], of[mode], higher)
        rank_of[mode] = rank_of[before] if tied else place + 1
    return rank_of


def _in_rank_order(ranks: Mapping[Mode, int], modes: Sequence[Mode]) -> tuple[Mode, ...]:
    return tuple(sorted(modes, key=lambda mode: (ranks[mode], modes.index(mode))))
