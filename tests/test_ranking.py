"""calc.ranking: order and competition ranks, ties within 1e-9 relative."""

from __future__ import annotations

import copy
import dataclasses
import pickle

import pytest
from conftest import PAPER_MOTOR

from calc import check_requirements, evaluate, load_motor
from calc.modes import Mode
from calc.ranking import RANK_BY, TIE_TOLERANCE, rank

MODES = list(Mode)


def test_ties_share_a_rank_and_keep_the_paper_order() -> None:
    values = {
        "velocity": dict(zip(MODES, [1.0, 2.0, 2.0 * (1 + TIE_TOLERANCE / 10), 0.5], strict=True)),
        "startup": dict(zip(MODES, [3.0, 1.0, 1.0, 2.0], strict=True)),
        "smoothness": dict(zip(MODES, [0.5, 1.6, 0.5, 2.7], strict=True)),
    }
    ranking = rank(values, MODES)  # type: ignore[arg-type]
    assert [ranking.ranks["velocity"][m] for m in MODES] == [3, 1, 1, 4]
    assert ranking.order["velocity"][:2] == (Mode.CONTINUOUS_STICK_SLIP, Mode.DISCRETE_SLIP_SLIP)
    assert [ranking.ranks["startup"][m] for m in MODES] == [4, 1, 1, 3]  # shortest first
    assert ranking.order["smoothness"][0] is Mode.CONTINUOUS_SLIP_SLIP
    assert ranking.to_dict()["smoothness"][-2:] == ["discrete-stick-slip", "discrete-slip-slip"]


def test_values_apart_by_more_than_the_tolerance_are_ranked() -> None:
    values = {
        c: dict(zip(MODES, [1.0, 1.0 + 1e-6, 0.9, 0.8], strict=True))
        for c in ("velocity", "startup", "smoothness")
    }
    ranking = rank(values, MODES)  # type: ignore[arg-type]
    assert [ranking.ranks["velocity"][m] for m in MODES] == [2, 1, 3, 4]
    assert [ranking.ranks["startup"][m] for m in MODES] == [3, 4, 2, 1]


def test_a_ranking_is_read_only_and_pickles_as_it_is() -> None:
    """The ranking of a frozen result cannot be edited through its mappings (they are
    typed Mapping), and it survives pickling and deepcopy (a process pool, copy) as equal
    and as read-only."""
    modes = list(Mode)
    ranking = rank({c: dict(zip(modes, [1.0, 3.0, 2.0, 4.0], strict=True)) for c in RANK_BY}, modes)
    for copied in (ranking, pickle.loads(pickle.dumps(ranking)), copy.deepcopy(ranking)):
        assert copied == ranking
        assert copied.to_dict() == ranking.to_dict()
        with pytest.raises(TypeError):
            copied.order["velocity"] = ()  # type: ignore[index]
        with pytest.raises(TypeError):
            copied.ranks["velocity"][Mode.DISCRETE_STICK_SLIP] = 1  # type: ignore[index]
        with pytest.raises(TypeError):
            copied.ranks["startup"] = {}  # type: ignore[index]
    assert ranking.ranks["velocity"][Mode.CONTINUOUS_SLIP_SLIP] == 1


def test_a_result_holding_a_ranking_converts_with_asdict() -> None:
    """dataclasses.asdict and astuple deep-copy what is no dataclass, list or dict; a
    ranking's read-only mappings were MappingProxyType, which cannot be copied, so that
    asdict(evaluate(motor)) (and of a check's verdict) failed with "cannot pickle
    'mappingproxy' object", as it did not before they were made read-only."""
    motor = load_motor(PAPER_MOTOR)
    result = evaluate(motor)
    converted = dataclasses.asdict(result)["ranking"]
    assert converted == {"order": result.ranking.order, "ranks": result.ranking.ranks}
    assert converted["ranks"]["velocity"][Mode.CONTINUOUS_SLIP_SLIP] == 1
    assert dataclasses.astuple(result.ranking) == (result.ranking.order, result.ranking.ranks)
    dataclasses.asdict(check_requirements(motor))
    copied = copy.deepcopy(result.ranking.ranks)
    assert copied == result.ranking.ranks
    with pytest.raises(TypeError):  # read-only still
        copied["velocity"][Mode.DISCRETE_STICK_SLIP] = 1  # type: ignore[index]


def test_a_result_holding_a_ranking_hashes_by_value() -> None:
    """A ranking, and the evaluation and verdict that hold one, are frozen and compare by
    value, as a sizing or a datasheet does, but hash() of them failed with "unhashable
    type: 'ReadOnlyMapping'", so that none could be kept in a set or as a dict's key."""
    motor = load_motor(PAPER_MOTOR)
    for make in (evaluate, check_requirements, lambda m: evaluate(m).ranking):
        one, other = make(motor), make(motor)
        assert one == other
        assert hash(one) == hash(other) == hash(pickle.loads(pickle.dumps(one)))
    faster = evaluate(motor, slip_slip_kappa=4.0)
    assert len({evaluate(motor), evaluate(motor), faster}) == 2


def test_a_tie_passed_along_is_shared_as_a_competition_rank() -> None:
    """Smoothness of a lift that barely climbs (a0+ ~ 1.6e-8 m/s^2, |ad-| ~ 19.6 m/s^2):
    the discrete modes have 1/2 exactly, the continuous ones 1/2 - a_R/ad- (eq. 32, 59),
    here 4e-10 and 8e-10 above it. Each neighbour is within 1e-9 of the next (4e-10 apart,
    against 1e-9 * 0.5 = 5e-10), so all four share rank 1; the outer two are not
    (8e-10 apart), which ranked the discrete modes 2 below two modes of rank 1, and the
    middle one tied with them without sharing their rank."""
    values = {
        c: dict(zip(MODES, [0.5, 0.5 + 4e-10, 0.5, 0.5 + 8e-10], strict=True))
        for c in ("velocity", "smoothness")
    }
    # start-up times, shortest first: 1.6e-9 apart, against 1e-9 * 2 s
    values["startup"] = dict(zip(MODES, [2.0, 2.0 + 3.2e-9, 2.0 + 1.6e-9, 2.0], strict=True))
    ranking = rank(values, MODES)  # type: ignore[arg-type]
    for criterion in RANK_BY:
        assert [ranking.ranks[criterion][m] for m in MODES] == [1, 1, 1, 1], criterion
        assert ranking.order[criterion] == tuple(MODES)  # tied: the paper's order
    # a chain broken by a gap wider than the tolerance starts a new rank, counted as
    # competition ranks count: the two below a pair tied for first are 3
    apart = {c: dict(zip(MODES, [0.5, 0.5 + 4e-10, 0.4, 0.4], strict=True)) for c in RANK_BY}
    ranking = rank(apart, MODES)  # type: ignore[arg-type]
    assert [ranking.ranks["smoothness"][m] for m in MODES] == [1, 1, 3, 3]
    assert [ranking.ranks["startup"][m] for m in MODES] == [3, 3, 1, 1]
