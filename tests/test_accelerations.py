"""The rod's incline, sin and cos of its orientation: exact at the quarter turns, and as
numpy's elsewhere; and what that exactness gives a horizontal and a vertical rod."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from conftest import PAPER_MOTOR
from hypothesis import given
from hypothesis import strategies as st

from calc.accelerations import incline
from calc.design import Targets, size
from calc.motorfile import parse_motor


@pytest.mark.parametrize(
    ("angle", "sin", "cos"),
    [("0 deg", 0.0, 1.0), ("90 deg", 1.0, 0.0), ("-90 deg", -1.0, 0.0), ("180 deg", 0.0, -1.0),
     ("-180 deg", 0.0, -1.0), ("100 grad", 1.0, 0.0), ("0.5 turn", 0.0, -1.0),
     ("-0.25 turn", -1.0, 0.0), ("5400 arcmin", 1.0, 0.0)],
)  # fmt: skip
def test_a_quarter_turn_as_a_file_writes_it_has_an_exact_incline(
    angle: str, sin: float, cos: float
) -> None:
    """numpy gives sin(180 deg) = 1.2e-16 and cos(100 grad) = -1.6e-16 (100 grad is read
    as pi/2 + 1 ulp): the rounding of pi, not an incline."""
    text = PAPER_MOTOR.read_text(encoding="utf-8").replace(
        "orientation: 0 deg", f"orientation: {angle}"
    )
    motor = parse_motor(text)
    assert [float(x) for x in incline(motor.orientation)] == [sin, cos]


@given(st.floats(-math.pi, math.pi))
def test_the_incline_is_numpys_sin_and_cos_but_for_their_rounding(gamma: float) -> None:
    sin, cos = incline(gamma)
    # within 4 ulp of pi of a quarter turn, sin and cos differ from 0 or +-1 by at most
    # that much (their slope is at most 1); elsewhere they are numpy's own
    assert abs(float(sin) - math.sin(gamma)) <= 4 * np.spacing(np.pi)
    assert abs(float(cos) - math.cos(gamma)) <= 4 * np.spacing(np.pi)
    if min(abs(gamma - k * math.pi / 2) for k in range(-2, 3)) > 4 * np.spacing(np.pi):
        assert (float(sin), float(cos)) == (math.sin(gamma), math.cos(gamma))


quarter_turns = st.sampled_from([k * math.pi / 2 for k in range(-2, 3)])


@given(st.lists(st.floats(-4.0, 4.0) | quarter_turns | st.just(math.pi + 2 * math.ulp(math.pi))))
def test_an_array_of_angles_has_the_inclines_of_each(angles: list[float]) -> None:
    """numpy's path for arrays and math's for one angle take the same quarter turns."""
    sin, cos = incline(np.array(angles))
    each = [tuple(float(x) for x in incline(angle)) for angle in angles]
    assert [(float(a), float(b)) for a, b in zip(sin, cos, strict=True)] == each


@pytest.mark.parametrize("angle", [1e308, -1e20, 3 * math.pi, math.inf, -math.inf, math.nan])
def test_an_angle_far_beyond_a_turn_or_no_number_is_numpys(angle: float) -> None:
    """Far beyond a turn the rounding of k pi/2 outgrows the nearness taken as a quarter
    turn (1e308 was one, at random); inf gave math's ValueError where numpy gives nan."""
    with np.errstate(invalid="ignore"):  # numpy warns of sin(inf)
        expected = (float(np.sin(angle)), float(np.cos(angle)))
        got = tuple(float(x) for x in incline(angle))
        array = tuple(float(x[0]) for x in incline(np.array([angle])))
    if abs(angle) == 3 * math.pi:  # within two turns: exact
        expected = (0.0, -1.0)
    assert np.array_equal(got, expected, equal_nan=True)
    assert np.array_equal(array, expected, equal_nan=True)


def test_arrays_and_angles_that_are_no_number() -> None:
    sin, cos = incline(np.array([np.pi, np.pi / 6, np.nan]))
    assert sin[0] == 0.0
    assert sin[1] == math.sin(math.pi / 6)
    assert np.isnan(sin[2])
    assert np.isnan(cos[2])


def test_a_rod_at_180_deg_travels_alike_both_ways_and_a_vertical_one_bears_no_weight() -> None:
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    upside_down = parse_motor(text.replace("orientation: 0 deg", "orientation: 180 deg"))
    assert upside_down.accelerations("positive") == upside_down.accelerations("negative")
    assert upside_down.symmetric
    vertical = parse_motor(text.replace("orientation: 0 deg", "orientation: 100 grad"))
    assert vertical.normal_force == float(vertical.contact_force)  # F_c = F_M exactly


def test_sizing_a_rod_at_180_deg_finds_no_bound_of_rounding() -> None:
    """On a rod at 180 deg with mu_0 = mu_d, smoothness is 1.5 at every contact force. With
    g sin(180 deg) = 1.2e-16 g, sizing for a smoothness of 1.5 found a least contact force
    (0.6877 N) that was none: 0.3 N met both targets."""
    text = PAPER_MOTOR.read_text(encoding="utf-8")
    text = text.replace("orientation: 0 deg", "orientation: 180 deg")
    text = text.replace("static: 0.176", "static: 0.16")
    motor = parse_motor(text)
    targets = Targets(velocity=1e-3, smoothness=1.5)
    sizing = size(motor, targets, vary="contact_force", modes=["continuous-stick-slip"])
    [answer] = sizing.answers
    assert answer.sizing.value == 0.0  # every contact force, down to none
    assert "the targets hold for every contact force" in answer.statement


def test_no_module_takes_the_sine_of_an_angle_but_through_incline() -> None:
    """docs/development.md: the orientation's sine and cosine come from incline; a direct
    math.sin or np.sin of it would bring back the rounding of pi at 180 deg (as it did in
    motor.py, sizing.py and design.py)."""
    root = Path(__file__).resolve().parents[1] / "calc"
    direct = re.compile(r"\b(?:math|np|numpy)\.(?:sin|cos)\([^)]*(?:orientation|gamma)")
    found = [
        f"{path.relative_to(root)}:{number}"
        for path in sorted(root.rglob("*.py"))
        if path.name != "accelerations.py"
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1)
        if direct.search(line)
    ]
    assert found == []


@pytest.mark.parametrize("turns", [-2, -1, 1, 2])
@pytest.mark.parametrize("quarter", [-1, 0, 1, 2])
def test_the_nearness_taken_as_a_quarter_turn_is_4_ulp_of_pi_within_two_turns(
    quarter: int, turns: int
) -> None:
    """incline's contract at its edges: an angle 4 ulp of pi (2**-49 rad) off a quarter
    turn is taken as it, the next float beyond is numpy's; and two turns either way
    (+-4 pi, 720 deg) are still within reach, for one angle and for an array alike."""
    exact = ((0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0))[quarter % 4]
    near = quarter * (math.pi / 2) + 4 * math.ulp(math.pi)
    beyond = math.nextafter(near, math.inf)
    # 4 ulp of pi is 8 ulp of pi/2 and 2 of pi: near - quarter * pi/2 is 2**-49 exactly
    assert near - quarter * (math.pi / 2) == 2.0**-49
    assert tuple(float(x) for x in incline(near)) == exact
    assert tuple(float(x) for x in incline(beyond)) == (math.sin(beyond), math.cos(beyond))
    assert tuple(float(x) for x in incline(beyond)) != exact
    whole = turns * 2 * math.pi  # 4 pi as the float 4 * math.pi: the reach itself
    assert tuple(float(x) for x in incline(whole)) == (0.0, 1.0)
    sin, cos = incline(np.array([near, beyond, whole]))
    assert [(float(s), float(c)) for s, c in zip(sin, cos, strict=True)] == [
        tuple(float(x) for x in incline(angle)) for angle in (near, beyond, whole)
    ]
