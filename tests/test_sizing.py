"""calc.sizing and calc.design: the inverse design against dense sampling, the closed
forms, the round trip through calc.evaluation, and the actuator force against the
momentum balance of the phase equations."""

from __future__ import annotations

import math
import re
from dataclasses import replace

import numpy as np
import pytest
from conftest import MOTORS
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from strategies import motors, qs, slip_kappas, stick_kappas

from calc.design import Targets, size
from calc.errors import InputError
from calc.evaluation import evaluate
from calc.modes import Mode, indicators
from calc.motor import Motor
from calc.sizing import (
    VARIES,
    Bound,
    MotorParameters,
    Span,
    _family,
    _pieces,
    actuator_force,
    fastest_within,
    intersect_spans,
    peak_rod_velocity,
    size_mode,
)
from calc.trajectory import ideal_trajectory
from calc.units import Measured

# table 1 of the paper at the bundled file's operating points (kappa 1 and 2)
PAPER = MotorParameters(25e-6, 2.6e-3, 1.4e-3, 1.0, 0.176, 0.16, 9.81, 0.0, 1.0, 2.0)
A0 = 0.176 * 0.986266 / 1.4e-3  # eq. (6)
AD = 0.16 * 0.986266 / 1.4e-3  # eqs. (8)-(9), level rod
# A steep rod driven uphill (gamma = 66.5 deg, F_M = 0.1455 N): 2 a0+ < |ad-|, so the
# continuous slip-slip velocity of eq. (57) falls just above kappa = 1.
STEEP = MotorParameters(
    25e-6, 2.6e-3, 1.4e-3, 0.1455, 0.176, 0.16, 9.81, math.radians(66.5), 1.0, 2.0
)


def _parameters(motor: Motor, stick: float = 1.0, slip: float = 2.0) -> MotorParameters:
    return MotorParameters(
        float(motor.stroke), float(motor.rod_mass), float(motor.slider_mass),
        float(motor.contact_force), motor.friction.static, motor.friction.dynamic,
        float(motor.gravity), float(motor.orientation), stick, slip,
    )  # fmt: skip


# -- spans -----------------------------------------------------------------------------


def test_spans_intersect_and_merge() -> None:
    a = [Span(0.0, 1.0, False, True), Span(2.0, math.inf, True, False)]
    b = [Span(0.5, 2.0, True, True)]
    assert intersect_spans(a, b) == [Span(0.5, 1.0), Span(2.0, 2.0)]
    # touching spans join where one of them holds the common end
    assert intersect_spans([Span(0, 1), Span(1, 2, False, True)], [Span(0, 5)]) == [Span(0, 2)]
    assert intersect_spans([Span(0, 1, True, False)], [Span(1, 2, False, True)]) == []
    assert Span(1.0, 1.0, True, False).empty
    assert Span(1.0, 2.0, False, True).inner_point() == pytest.approx(1.0 + 1e-9, rel=1e-15)


# -- the paper's motor ----------------------------------------------------------------------


def test_velocity_limits_of_the_paper_motor() -> None:
    """Figure 10: stick-slip and discrete velocity limited, continuous slip-slip not."""
    fifty = [Bound("velocity", "min", 0.05)]
    tops = {m: size_mode(m, "kappa", PAPER, fifty).max_velocity for m in Mode}
    # the paper motor's v̄∞ of the README's `inertia modes` table, to its 6 digits
    assert tops[Mode.DISCRETE_STICK_SLIP].value == pytest.approx(39.3681e-3, rel=2e-6)
    assert tops[Mode.CONTINUOUS_STICK_SLIP].value == pytest.approx(59.9895e-3, rel=2e-6)
    assert (tops[Mode.DISCRETE_STICK_SLIP].at, tops[Mode.DISCRETE_STICK_SLIP].attained) == (1, True)
    # discrete slip-slip: a_d^+ sqrt(x / 2 a0+) (eq. 43), approached as kappa -> 1+ only
    sup = tops[Mode.DISCRETE_SLIP_SLIP]
    assert sup.value == pytest.approx(AD * math.sqrt(25e-6 / (2 * A0)), rel=1e-9)
    assert (sup.at, sup.attained, sup.trend) == (1.0, False, "falls")
    assert math.isinf(tops[Mode.CONTINUOUS_SLIP_SLIP].value)


def test_eq20_inverted_in_closed_form() -> None:
    answer = size_mode(Mode.DISCRETE_STICK_SLIP, "kappa", PAPER, [Bound("velocity", "min", 0.03)])
    # a_R = 2 v̄∞² / x_R,max, to the rounding of the two divisions
    assert answer.value == pytest.approx(2 * 0.03**2 / (25e-6 * A0), rel=1e-15)
    assert answer.attained
    assert answer.spans == (Span(answer.value, 1.0),)


def test_the_jump_at_kappa_one() -> None:
    """Stick-slip ends at kappa = 1 with a0+; slip-slip starts above with ad+ < a0+."""
    target = [Bound("velocity", "min", 0.058)]
    stick = size_mode(Mode.CONTINUOUS_STICK_SLIP, "kappa", PAPER, target)
    slip = size_mode(Mode.CONTINUOUS_SLIP_SLIP, "kappa", PAPER, target)
    # 60.0 mm/s at kappa = 1 in stick-slip, but only 57.3 mm/s just above it in slip-slip
    assert stick.value is not None
    assert stick.value < 1.0
    assert slip.value is not None
    assert slip.value > 1.05
    assert slip.attained
    v = indicators(Mode.CONTINUOUS_SLIP_SLIP, 25e-6, slip.value * A0, AD, -AD).velocity
    assert float(v) == pytest.approx(0.058, rel=1e-12)
    # met over the whole slip-slip range: the least demanding is an open end
    whole = size_mode(Mode.CONTINUOUS_SLIP_SLIP, "kappa", PAPER, [Bound("velocity", "min", 0.05)])
    assert (whole.value, whole.attained, whole.spans) == (1.0, False, (whole.domain,))
    assert whole.evaluation_point == pytest.approx(1.0 + 1e-9, rel=1e-15)


def test_velocity_falling_with_kappa_on_a_steep_rod() -> None:
    """Eq. (57) goes as (2 a_R - a_d^-)/sqrt(a_R): it falls while 2 a_R < |a_d^-|."""
    acc = STEEP.accelerations()
    turning = float(-acc.ad_minus / (2 * acc.a0_plus))
    assert turning > 1.2
    at = [1.0 + 1e-9, turning, 3.0]
    v = indicators(Mode.CONTINUOUS_SLIP_SLIP, 25e-6, np.multiply(at, acc.a0_plus),
                   acc.ad_plus, acc.ad_minus).velocity  # fmt: skip
    assert v[0] > v[1] < v[2]
    level = 0.5 * (v[0] + v[1])
    answer = size_mode(Mode.CONTINUOUS_SLIP_SLIP, "kappa", STEEP, [Bound("velocity", "min", level)])
    low, high = answer.spans
    assert (answer.value, answer.attained) == (1.0, False)
    assert 1.0 < low.high < turning < high.low
    assert math.isinf(high.high)


def test_startup_is_a_stair() -> None:
    """T p_q: a step function (p_q) times a falling one (T), met on several pieces."""
    bound = Bound("startup_time", "max", 3.2e-3)
    answer = size_mode(Mode.CONTINUOUS_SLIP_SLIP, "kappa", PAPER, [bound])
    assert len(answer.spans) >= 2
    kappas = np.geomspace(1.0 + 1e-9, 10.0, 20001)
    times = indicators(Mode.CONTINUOUS_SLIP_SLIP, 25e-6, kappas * A0, AD, -AD).startup_time
    claimed = np.array([any(s.contains(k) for s in answer.spans) for k in kappas])
    np.testing.assert_array_equal(claimed, times <= bound.level)


def test_stroke_scales_as_its_square_root() -> None:
    """All four velocities go as sqrt(x_R,max) at a fixed a_R (eq. 62, corrected)."""
    for mode in Mode:
        kappa = PAPER.kappa(mode)
        v = float(indicators(mode, 25e-6, kappa * A0, AD, -AD).velocity)
        answer = size_mode(mode, "stroke", PAPER, [Bound("velocity", "min", 2 * v)])
        assert answer.value == pytest.approx(4 * 25e-6, rel=1e-14)


def test_fastest_within_a_frequency_limit() -> None:
    # continuous slip-slip: T = sqrt(2 x / a_R) = 1/f_max, eq. (46)
    best = fastest_within(Mode.CONTINUOUS_SLIP_SLIP, PAPER, [Bound("period", "min", 1 / 5e3)])
    assert best is not None
    assert best.at == pytest.approx(2 * 25e-6 * 5e3**2 / A0, rel=1e-12)
    # an acceleration limit below that point wins
    both = [Bound("period", "min", 1 / 5e3), Bound("rod_acceleration", "max", 600.0)]
    best = fastest_within(Mode.CONTINUOUS_SLIP_SLIP, PAPER, both)
    assert best is not None
    assert best.at == pytest.approx(600.0 / A0, rel=1e-14)


def test_fastest_within_where_the_frequency_peaks() -> None:
    """Discrete stick-slip: f = 1/T of eq. (19) peaks at a_R = |a_d^-| (kappa = 1/1.1), so
    a limit below the peak cuts kappa into two pieces."""
    peak = math.sqrt(AD) / (2 * math.sqrt(2 * 25e-6))  # 1/T at a_R = |a_d^-|
    at_one = 1 / float(indicators(Mode.DISCRETE_STICK_SLIP, 25e-6, A0, AD, -AD).period)
    assert at_one < peak
    limit = 0.5 * (at_one + peak)  # the piece above the peak reaches kappa = 1
    best = fastest_within(Mode.DISCRETE_STICK_SLIP, PAPER, [Bound("period", "min", 1 / limit)])
    assert best is not None
    assert (best.at, best.attained) == (1.0, True)
    lower = at_one * (1 - 1e-4)  # now kappa = 1 is over the limit: the lower piece
    best = fastest_within(Mode.DISCRETE_STICK_SLIP, PAPER, [Bound("period", "min", 1 / lower)])
    assert best is not None
    assert best.at < 1 / 1.1
    period = float(indicators(Mode.DISCRETE_STICK_SLIP, 25e-6, best.at * A0, AD, -AD).period)
    assert 1 / period == pytest.approx(lower, rel=1e-12)
    assert (
        fastest_within(Mode.DISCRETE_SLIP_SLIP, PAPER, [Bound("rod_acceleration", "max", 100)])
        is None
    )


# -- against dense sampling ---------------------------------------------------------------


@st.composite
def _problems(draw: st.DrawFn):  # type: ignore[no-untyped-def]
    """A motor, a mode, a parameter, and targets drawn from the values it takes."""
    motor = draw(motors())
    mode = draw(st.sampled_from(list(Mode)))
    vary = draw(st.sampled_from(VARIES))
    q = draw(qs)
    criterion = draw(st.sampled_from(["paper", "exact"]))
    parameters = _parameters(motor, draw(stick_kappas), draw(slip_kappas))
    family = _family(vary, mode, parameters, q, criterion)
    low, high = family.domain.low, family.domain.high
    if math.isinf(high):
        z = (low if low > 0 else family.reference * 1e-6) * np.geomspace(1 + 1e-7, 1e7, 20001)
    else:
        z = np.geomspace(max(low, high * 1e-6) * (1 + 1e-9), high, 20001)
    ind = family.indicators(z)
    level = float(np.quantile(ind.velocity, draw(st.floats(0.05, 0.95))))
    assume(level > 0)  # targets are positive (calc.design.check_targets)
    bounds = [Bound("velocity", "min", level)]
    if draw(st.booleans()):
        level = float(np.quantile(ind.startup_time, draw(st.floats(0.05, 0.95))))
        bounds.append(Bound("startup_time", "max", level))
    if draw(st.booleans()):
        level = float(np.quantile(ind.smoothness, draw(st.floats(0.05, 0.95))))
        bounds.append(Bound("smoothness", "min", level))
    return parameters, mode, vary, q, criterion, family, z, ind, bounds


@settings(max_examples=60, deadline=None)
@given(problem=_problems())
def test_spans_agree_with_dense_sampling(problem) -> None:  # type: ignore[no-untyped-def]
    """Every sampled value meets all bounds if and only if it lies in a reported span,
    except within 1e-6 (relative) of a span's end, where the two sides of a crossing or
    step are decided by the last digits of the arithmetic, and where an indicator equals
    its bound to rounding (1e-12): ς∞ is constant in some modes, and a bound drawn from
    its values is then met or missed by the last digit all along."""
    parameters, mode, vary, q, criterion, family, z, ind, bounds = problem
    answer = size_mode(mode, vary, parameters, bounds, q=q, criterion=criterion)
    met = np.ones(z.shape, dtype=bool)
    tie = np.zeros(z.shape, dtype=bool)
    for bound in bounds:
        value = getattr(ind, bound.indicator)
        met &= value >= bound.level if bound.sense == "min" else value <= bound.level
        tie |= np.isclose(value, bound.level, rtol=1e-12, atol=0.0)
    ends = [e for s in answer.spans for e in (s.low, s.high) if math.isfinite(e)]
    for bound_spans in answer.solutions:
        ends += [e for s in bound_spans.spans for e in (s.low, s.high) if math.isfinite(e)]
    for z_i, met_i in zip(z[~tie], met[~tie], strict=True):
        value = family.to_parameter(float(z_i))
        claimed = any(s.contains(value) for s in answer.spans)
        if claimed != met_i:
            assert any(abs(value - e) <= 1e-6 * abs(e) for e in ends), (value, met_i, answer)
    if answer.value is not None:
        assert any(s.contains(answer.evaluation_point) for s in answer.spans)  # type: ignore[arg-type]


@settings(max_examples=40, deadline=None)
@given(motor=motors(), mode=st.sampled_from(list(Mode)), data=st.data())
def test_closed_forms_invert_the_indicators(motor, mode, data) -> None:  # type: ignore[no-untyped-def]
    """Each closed-form inversion gives back the value an indicator was taken at."""
    for vary in ("kappa", "contact_force"):
        family = _family(vary, mode, _parameters(motor), 0.99, "paper")
        for name in ("velocity", "period", "smoothness", "rod_acceleration"):
            for piece in _pieces(family, name, family.domain):
                low, high = piece.low, piece.high
                low = low * (1 + 1e-6) if low > 0 else min(high, family.reference) * 1e-3
                high = high if math.isfinite(high) else max(low, family.reference) * 1e3
                if not math.log(low) < math.log(high):
                    continue  # a piece narrower than the 1e-6 kept off its end
                z = math.exp(data.draw(st.floats(math.log(low), math.log(high))))
                level = family.value(name, z)
                if family.value(name, z * 1.001) == pytest.approx(level, rel=1e-6):
                    continue  # flat here (ς∞ over F_M on a nearly level rod): ill-posed
                inverse = family.inverse(name, level, piece)
                if inverse is None:
                    continue
                # the root of the right branch: on the piece, with the indicator at the
                # level to the rounding of its formula (1e-6 away from a singular end,
                # where a_d^- -> 0, the formula itself keeps ~10 digits)
                assert piece.low * (1 - 1e-6) <= inverse <= piece.high * (1 + 1e-6)
                assert family.value(name, inverse) == pytest.approx(level, rel=1e-9)


# -- the round trip through the core --------------------------------------------------------


def _at(motor: Motor, vary: str, mode: Mode, value: float, stick: float, slip: float):  # type: ignore[no-untyped-def]
    """The core's indicators of ``mode`` with the parameter at ``value``."""
    if vary == "kappa":
        stick, slip = (stick, value) if mode.slip_slip else (value, slip)
    else:
        written = getattr(motor, vary)
        motor = motor.replace(**{vary: Measured(value, written.unit, written.scale)})
    return evaluate(motor, stick_slip_kappa=stick, slip_slip_kappa=slip, modes=[mode]).modes[0]


def _meets(result, targets: Targets, slack: float) -> bool:  # type: ignore[no-untyped-def]
    ok = result.velocity >= targets.velocity * (1 - slack)
    if targets.startup_time is not None:
        ok &= result.startup_time <= targets.startup_time * (1 + slack)
    if targets.smoothness is not None:
        ok &= result.smoothness >= targets.smoothness * (1 - slack)
    return bool(ok)


@settings(max_examples=60, deadline=None)
@given(
    motor=motors(),
    vary=st.sampled_from(VARIES),
    data=st.data(),
)
def test_round_trip(motor: Motor, vary: str, data: st.DataObject) -> None:
    """Sizing, then evaluating the motor at the answer with calc.evaluation.evaluate,
    meets every target exactly, as does every closed end of every range reported (the
    root finding leaves them a few units in the last place either side; design.confirm
    moves them inside); a value 1e-6 less demanding than the answer does not."""
    reference = evaluate(motor, slip_slip_kappa=data.draw(slip_kappas, "kappa"))
    picked = data.draw(st.sampled_from(reference.modes), "reference mode")
    targets = Targets(
        velocity=picked.velocity * data.draw(st.floats(0.3, 3.0), "velocity factor"),
        startup_time=data.draw(st.sampled_from([None, picked.startup_time * 1.5]), "t_max"),
        smoothness=data.draw(st.sampled_from([None, 0.5, picked.smoothness]), "ς"),
    )
    stick, slip = motor.drive.stick_slip_kappa, motor.drive.slip_slip_kappa
    sizing = size(motor, targets, vary=vary)
    for answer in sizing.answers:
        if not answer.feasible:
            continue
        point = answer.sizing.evaluation_point
        assert point is not None
        if math.isinf(point):
            continue
        result = _at(motor, vary, answer.mode, point, stick, slip)
        assert answer.result == result
        assert _meets(result, targets, 0), (answer.mode, answer.statement)
        for span in answer.sizing.spans:
            for end, closed in ((span.low, span.low_closed), (span.high, span.high_closed)):
                inner = end not in (answer.sizing.domain.low, answer.sizing.domain.high)
                if closed and inner and 0 < end < math.inf and not (vary == "kappa" and end > 1e12):
                    at_end = _at(motor, vary, answer.mode, end, stick, slip)
                    assert _meets(at_end, targets, 0), (answer.mode, span)
        value = answer.sizing.value
        assert value is not None
        if answer.sizing.attained:
            easier = value * (1 + 1e-6) if vary == "slider_mass" else value * (1 - 1e-6)
            if answer.sizing.domain.contains(easier):
                assert not _meets(_at(motor, vary, answer.mode, easier, stick, slip), targets, 0)


# -- start-up targets over the whole range -------------------------------------------------

# Start-up limits at which the search over kappa stalled ("start-up search did not
# settle"): in continuous slip-slip p_q grows as ~2.5 kappa, and past kappa ~ 1e15, where
# the limit crosses T p_q, it steps by more than one from one float to the next.
STALLED = [
    ("hunstig2013.yaml", 2.132e5), ("hunstig2013.yaml", 1.149e5),
    ("hunstig2013.yaml", 1.383e5), ("hunstig2013.yaml", 4.209e5),
    ("vertical-lift.yaml", 1e5), ("positioning-stage.yaml", 1.1e5),
    ("focus-drive.yaml", 3.49e5),
]  # fmt: skip


def _startup_answer_is_right(motor: Motor, mode: Mode, t_max: float) -> None:
    """Size kappa for 50 mm/s and T p_q <= t_max, and check the answer forwards: the core
    (calc.evaluation.evaluate) meets both targets at it, and no kappa of the mode below it
    (sampled, with the mode functions of calc.modes) meets them; where there is no answer,
    a reason, and no sampled kappa up to the largest taken (1e12) meets them."""
    targets = Targets(velocity=0.05, startup_time=t_max)
    answer = size(motor, targets, modes=[mode]).answers[0]
    acc = motor.accelerations()
    stick, slip = motor.drive.stick_slip_kappa, motor.drive.slip_slip_kappa
    low, high = (1.0, 1e12) if mode.slip_slip else (1e-12, 1.0)
    if answer.feasible:
        value, point = answer.sizing.value, answer.sizing.evaluation_point
        assert value is not None
        assert point is not None
        assert _meets(_at(motor, "kappa", mode, point, stick, slip), targets, 0)
        easier = value * (1 - 1e-6)
        if answer.sizing.attained and answer.sizing.domain.contains(easier):
            assert not _meets(_at(motor, "kappa", mode, easier, stick, slip), targets, 0)
        high = value * (1 - 1e-9)  # the last digits of a crossing are design.confirm's
    else:
        assert answer.reason
    if not low * (1 + 1e-9) < high:
        return
    kappas = np.geomspace(low * (1 + 1e-9), high, 4001)
    ind = indicators(mode, float(motor.stroke), kappas * acc.a0_plus, acc.ad_plus, acc.ad_minus)
    met = (ind.velocity >= targets.velocity) & (ind.startup_time <= t_max)
    assert not met.any(), (answer.statement, kappas[met][:3])


@pytest.mark.parametrize(("file", "t_max"), STALLED)
def test_startup_targets_where_the_search_stalled(file: str, t_max: float) -> None:
    from calc.motorfile import load_motor

    motor = load_motor(MOTORS / file)
    _startup_answer_is_right(motor, Mode.CONTINUOUS_SLIP_SLIP, t_max)
    targets = Targets(0.05, t_max)
    sizing = size_mode(Mode.CONTINUOUS_SLIP_SLIP, "kappa", _parameters(motor), targets.bounds())
    # the search's ranges reach past kappa = 1e15, where the stair is resolved to single
    # floats; the answer's end at the largest kappa a motor file takes
    assert sizing.spans[-1].high > 1e15
    answer = size(motor, targets, modes=[Mode.CONTINUOUS_SLIP_SLIP]).answers[0]
    assert (answer.sizing.spans[-1].high, answer.sizing.spans[-1].high_closed) == (1e12, True)
    assert all(s.high <= 1e12 for s in answer.sizing.spans)


def test_startup_steps_narrower_than_the_probe_of_an_open_end() -> None:
    """At kappa ~ 6e10 a step of p_q is ~0.3 wide, 5e-12 relative: a step that begins
    just above a cut of the search is probed at its own end, not 1e-12 inside, which
    here would have claimed kappa = 59488581721.7725 (T p_q 9e-14 over the limit)."""
    limit = 392.3022839523364
    answer = size_mode(
        Mode.CONTINUOUS_SLIP_SLIP, "kappa", PAPER, [Bound("startup_time", "max", limit)]
    )
    kappas = 59488581721.7725 * (1 + np.linspace(-2e-11, 2e-11, 2001))
    times = indicators(Mode.CONTINUOUS_SLIP_SLIP, 25e-6, kappas * A0, AD, -AD).startup_time
    claimed = np.array([any(s.contains(k) for s in answer.spans) for k in kappas])
    # a claim T p_q does not meet is the last digit of a crossing (design.confirm's)
    assert not (claimed & (times > limit * (1 + 4e-16))).any()
    assert not (~claimed & (times <= limit * (1 - 4e-16))).any()


@settings(max_examples=60, deadline=None)
@given(
    file=st.sampled_from(sorted(p.name for p in MOTORS.glob("*.yaml"))),
    mode=st.sampled_from(list(Mode)),
    exponent=st.floats(-12.0, 6.0),
)
def test_startup_targets_over_the_documented_range(file: str, mode: Mode, exponent: float) -> None:
    """Any T p_q limit from 1e-12 s to 1e6 s (--max-startup-time), any mode: an answer
    the forward evaluation confirms as meeting the targets and least, or a reason."""
    from calc.motorfile import load_motor

    _startup_answer_is_right(load_motor(MOTORS / file), mode, 10.0**exponent)


# -- the drive at an answer -----------------------------------------------------------------


@pytest.mark.parametrize("mode", list(Mode))
@settings(max_examples=25, deadline=None)
@given(motor=motors(), stick=stick_kappas, slip=slip_kappas)
def test_actuator_force_is_the_momentum_balance(mode: Mode, motor, stick, slip) -> None:  # type: ignore[no-untyped-def]
    """F_A = d/dt (m_R ẋ_R + m_S ẋ_S) + (m_R + m_S) g sin(gamma), from the sampled phase
    equations: an independent route to the Newton's-law derivation (the slider's friction
    never appears). The velocities are piecewise linear, so the differences are exact but
    for rounding, and a difference across a kink lies between its two slopes."""
    acc = motor.accelerations()
    a_r = (slip if mode.slip_slip else stick) * float(acc.a0_plus)
    path = ideal_trajectory(mode, motor.stroke, a_r, acc.ad_plus, acc.ad_minus, 4, 400)
    m_r, m_s = float(motor.rod_mass), float(motor.slider_mass)
    momentum = m_r * path.rod_velocity + m_s * path.slider_velocity
    # pairs of samples after the first period with no pull-back between: the rod speeds
    # up, or rests (discrete modes); and not the phase boundaries the sampling inserts
    # right next to a sample (a difference over 1e-6 T rounds to ~1e-10 of the slope)
    dt = np.diff(path.time)
    pushing = (
        (np.diff(path.rod_velocity) >= 0)
        & (path.time[:-1] >= path.period)
        & (dt > 1e-6 * path.period)
    )
    gravity = (m_r + m_s) * motor.gravity * math.sin(motor.orientation)
    force = np.diff(momentum)[pushing] / dt[pushing] + gravity
    expected = actuator_force(mode, m_r, m_s, a_r, acc.ad_plus, acc.ad_minus)
    scale = float(np.max(np.abs(force)))
    assert float(np.max(force)) == pytest.approx(float(expected.peak), abs=1e-8 * scale)
    assert float(np.min(force)) == pytest.approx(float(expected.least), abs=1e-8 * scale)
    # the peak rod velocity is the rod's at the end of the stroke
    top = float(peak_rod_velocity(motor.stroke, a_r))
    assert float(path.rod_velocity.max()) == pytest.approx(top, rel=1e-9)


def test_actuator_force_of_the_paper_motor() -> None:
    """Stuck, the actuator drives the whole assembly: (m_R + m_S) a_R at kappa = 1; at
    rest under the sliding slider (discrete modes) it holds the rod against mu_d F_c."""
    friction = 0.16 * 0.986266
    force = actuator_force(Mode.DISCRETE_STICK_SLIP, 2.6e-3, 1.4e-3, A0, AD, -AD)
    assert float(force.peak) == pytest.approx(4.0e-3 * A0, rel=1e-15)
    assert float(force.least) == pytest.approx(-friction, rel=1e-14)
    force = actuator_force(Mode.DISCRETE_SLIP_SLIP, 2.6e-3, 1.4e-3, 2 * A0, AD, -AD)
    assert float(force.least) == pytest.approx(-friction, rel=1e-14)
    # sliding, the rod and the friction mu_d F_c; pushed forward by it in the catch-up
    force = actuator_force(Mode.CONTINUOUS_SLIP_SLIP, 2.6e-3, 1.4e-3, 2 * A0, AD, -AD)
    assert float(force.peak) == pytest.approx(2.6e-3 * 2 * A0 + friction, rel=1e-14)
    assert float(force.least) == pytest.approx(2.6e-3 * 2 * A0 - friction, rel=1e-14)


# -- the motor parameters -------------------------------------------------------------------


def test_load_parameters(paper_motor: Motor) -> None:
    """The contact force and the slider mass act through F_c / m_S alone."""
    target = Targets(velocity=Measured(0.05, "mm/s", 1e-3))
    force = size(paper_motor, target, vary="contact_force").answer("continuous-slip-slip")
    mass = size(paper_motor, target, vary="slider_mass").answer("continuous-slip-slip")
    assert force.result is not None
    assert mass.result is not None
    assert force.result.velocity == pytest.approx(0.05, rel=1e-9)
    assert mass.result.velocity == pytest.approx(0.05, rel=1e-9)
    # the same F_c / m_S: F_M / m_S - g = (F_M* / m_S*) - g at both answers
    assert force.sizing.value is not None
    assert mass.sizing.value is not None
    assert force.sizing.value / 1.4e-3 == pytest.approx(1.0 / mass.sizing.value, rel=1e-9)
    # 2.58372 g, said rounded down: a slider of 2.584 g would miss the target
    assert "heaviest slider: 2.583 g" in mass.statement


def test_slider_on_top_carries_any_mass() -> None:
    """Slider resting on the rod (gamma = 180 deg): its weight presses it on, so as m_S
    grows F_c / m_S tends to g, not to 0 -- a low enough target is met by any mass."""
    from calc.motorfile import parse_motor

    motor = parse_motor(
        "name: on top\nrod_mass: 2.6 g\nslider_mass: 1.4 g\nstroke: 25 um\n"
        "contact_force: 0.01 N\nfriction: {dynamic: 0.16, static: 0.176}\n"
        "orientation: 180 deg\n"
    )
    answer = size(motor, Targets(velocity=1e-4), vary="slider_mass").answer("discrete-stick-slip")
    assert answer.feasible
    assert answer.sizing.value == math.inf
    assert "any slider mass meets them" in answer.statement
    floor = size(motor, Targets(velocity=1e-4), vary="contact_force").answer("discrete-stick-slip")
    assert (floor.sizing.value, floor.sizing.attained) == (0.0, True)  # F_M = 0 is enough


def test_smoothness_constant_over_the_load() -> None:
    """On a level rod every acceleration scales with F_c / m_S: ς∞ does not change."""
    answer = size_mode(
        Mode.CONTINUOUS_SLIP_SLIP, "contact_force", PAPER, [Bound("smoothness", "min", 3.0)]
    )
    (solution,) = answer.solutions
    assert solution.best is not None
    assert solution.best.trend == "constant"
    assert solution.best.value == pytest.approx(0.5 + 2 * 0.176 / 0.16, rel=1e-12)  # eq. (59)
    with pytest.raises(ValueError, match="slider mass cancels out"):
        size_mode(Mode.DISCRETE_STICK_SLIP, "slider_mass", replace(PAPER, contact_force=0.0), [])


def test_options_are_checked(paper_motor: Motor) -> None:
    with pytest.raises(InputError, match="vary: 'mass' is not one of kappa, stroke"):
        size(paper_motor, Targets(0.05), vary="mass")
    with pytest.raises(InputError, match=r"^vary: None is not one of kappa"):  # not 'None'
        size(paper_motor, Targets(0.05), vary=None)  # type: ignore[arg-type]
    with pytest.raises(InputError, match=r"slider_mass; did you mean 'contact_force'\?$"):
        size(paper_motor, Targets(0.05), vary="contact-force")
    with pytest.raises(InputError, match="velocity: -1 is out of range"):
        size(paper_motor, Targets(-1.0))
    free = paper_motor.replace(contact_force="0 N", orientation="180 deg")
    with pytest.raises(InputError, match="slider mass cancels out"):
        size(free, Targets(0.05), vary="slider_mass")
    with pytest.raises(InputError, match=r"slip_slip_kappa: 0\.5 is out of range"):
        size(paper_motor, Targets(0.05), vary="stroke", slip_slip_kappa=0.5)


def test_reasons_in_plain_words(paper_motor: Motor) -> None:
    target = Targets(velocity=Measured(0.05, "mm/s", 1e-3, "50"))
    sizing = size(paper_motor, target)
    assert sizing.answer("discrete-stick-slip").reason == (
        "discrete stick-slip velocity is limited to 39.4 mm/s at kappa = 1 (eq. 20); "
        "no kappa <= 1 reaches 50 mm/s"
    )
    assert sizing.answer("discrete-slip-slip").reason == (
        "discrete slip-slip velocity falls as kappa rises: it is limited to 35.8 mm/s just "
        "above kappa = 1 (eq. 43); no kappa > 1 reaches 50 mm/s"
    )
    assert sizing.answer("continuous-slip-slip").statement == (
        "the targets hold for every kappa > 1, so already just above kappa = 1 (57.3 mm/s)"
    )
    assert sizing.conclusion is not None
    assert sizing.conclusion.startswith(
        "Stick-slip velocity is limited in principle, here to 60.0 mm/s (continuous "
        "stick-slip at kappa = 1); continuous slip-slip velocity is not"
    )
    both = size(paper_motor, Targets(velocity=0.1, startup_time=Measured(2e-3, "ms", 1e-3, "2")))
    assert both.answer("continuous-slip-slip").reason == (
        "no kappa > 1 meets all targets at once: v̄∞ >= 100 mm/s needs kappa >= 5.506; "
        "start-up within 2 ms needs 1 < kappa <= 1.224"
    )
    smooth = size(paper_motor, Targets(velocity=0.01, smoothness=1.0))
    assert smooth.answer("discrete-stick-slip").reason == (
        "discrete stick-slip smoothness is 0.5 at every kappa (eq. 22); no kappa <= 1 reaches 1"
    )


def test_direction_is_the_mirror_image() -> None:
    from calc.motorfile import parse_motor

    motor = parse_motor(
        "name: tilted\nrod_mass: 2.6 g\nslider_mass: 1.4 g\nstroke: 25 um\n"
        "contact_force: 1 N\nfriction: {dynamic: 0.16, static: 0.176}\norientation: 30 deg\n"
    )
    mirrored = motor.replace(orientation="-30 deg")
    up = size(motor, Targets(0.05), direction="negative").answer("continuous-stick-slip")
    down = size(mirrored, Targets(0.05)).answer("continuous-stick-slip")
    assert up.sizing.value == down.sizing.value
    assert up.result is not None
    assert up.result.velocity == pytest.approx(0.05, rel=1e-9)


def test_a_narrow_range_is_said_with_the_digits_that_keep_its_ends_apart() -> None:
    """Ends are rounded inward (low up, high down) to 4 digits, or more where 4 would
    swap them or make them one; a range that is one value is said as that value."""
    from types import SimpleNamespace

    from calc.design import _Words

    words = _Words(SimpleNamespace(vary="kappa"), Mode.DISCRETE_STICK_SLIP, Span(0.0, 1.0))  # type: ignore[arg-type]
    assert words.span(Span(0.28454429, 2.9044556)) == "0.2846 <= kappa <= 2.904"
    assert words.span(Span(0.28454, 0.28456)) == "0.28454 <= kappa <= 0.28456"
    assert words.span(Span(0.284541, 0.284549)) == "0.284541 <= kappa <= 0.284549"
    assert words.span(Span(0.2845411, 0.2845419)) == "0.2845411 <= kappa <= 0.2845419"
    assert words.span(Span(0.3, 0.3)) == "kappa = 0.3"
    # one float (a step of the start-up stair past kappa ~ 1e15): all its digits
    one = 1.7569780769935668e16
    assert words.span(Span(one, one)) == "kappa = 17569780769935668"
    assert words.span(Span(1.0, math.inf, False, False)) == "kappa > 1"
    assert words.span(Span(1.2703, math.inf)) == "kappa >= 1.271"


def test_a_least_value_in_a_narrow_range_takes_the_digits_that_keep_it_inside() -> None:
    """Rounded up to 6 digits, 0.28454431 would be 0.284545, outside [.., 0.2845444]: the
    table (6 digits) and the sentences (4) then take as many as keep it inside."""
    from calc.design import _digits_within

    narrow = Span(0.28454431, 0.2845444)
    assert _digits_within(0.28454431, narrow, 1.0, 6, "up") == 7  # 0.2845444, its end
    assert _digits_within(0.28454431, Span(0.28454431, 1.0), 1.0, 4, "up") == 4
    # the heaviest slider, rounded down, in grams (scale 1e-3 kg)
    assert _digits_within(2.58372e-3, Span(2.5837e-3, 2.58372e-3), 1e-3, 4, "down") == 5


def test_targets_given_from_python_read_as_given(paper_motor: Motor) -> None:
    """Plain numbers (as from Python, where the CLI gives each target with its unit) were
    shown to three digits: 'no kappa <= 1 reaches 70.0 mm/s', 'within 0.300 ms'."""
    answer = size(paper_motor, Targets(velocity=0.07, startup_time=3e-4)).answer(
        Mode.DISCRETE_STICK_SLIP
    )
    assert answer.reason is not None
    assert "no kappa <= 1 reaches 70 mm/s;" in answer.reason
    assert answer.reason.endswith("no kappa <= 1 starts up within 0.3 ms")


def test_a_target_that_is_no_number_is_an_input_error(paper_motor: Motor) -> None:
    """Targets(velocity='50 mm/s') was a TypeError from math.isfinite."""
    with pytest.raises(InputError, match=r"^velocity: '50 mm/s' is not a number; a target is in"):
        size(paper_motor, Targets(velocity="50 mm/s"))  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("targets", "message"),
    [
        (
            Targets(velocity=Measured(5e-5, "um", 1e-6, "50")),
            "velocity: '50 um' is a length; expected a velocity such as '30 mm/s'",
        ),
        (
            Targets(velocity=0.05, startup_time=Measured(3e3, "kHz", 1e3, "3")),
            "startup_time: '3 kHz' is a frequency; expected a time such as '2 ms'",
        ),
        (
            Targets(velocity=0.05, smoothness=Measured(2e-3, "mm", 1e-3, "2")),
            "smoothness: '2 mm' has a unit; a smoothness target is a plain number, such as 1.6",
        ),
    ],
)
def test_a_target_of_another_kind_is_an_input_error(
    paper_motor: Motor, targets: Targets, message: str
) -> None:
    """A Measured is a float, so a length given as the velocity target was sized for at
    its SI value, 50 um as 5e-5 m/s, and a frequency as a start-up time in seconds."""
    with pytest.raises(InputError, match=f"^{re.escape(message)}$"):
        size(paper_motor, targets)


@pytest.mark.parametrize("vary", ["kappa", "stroke"])
def test_a_velocity_target_of_none_is_an_input_error(paper_motor: Motor, vary: str) -> None:
    """Targets(velocity=None) was taken as no target at all: varying the stroke, the least
    stroke that meets none was 0 m, and varying kappa the closing paragraph was a
    TypeError from float(None)."""
    with pytest.raises(InputError, match=r"^velocity: is required; a target is in SI units"):
        size(paper_motor, Targets(velocity=None), vary=vary)  # type: ignore[arg-type]


def test_a_target_beyond_double_precision_is_an_input_error(paper_motor: Motor) -> None:
    """An int such as 10**400 is a real number that no float holds: it was an
    OverflowError from math.isfinite, where a kappa or q of it is 'inf is out of range'."""
    with pytest.raises(InputError, match=r"^velocity: inf is out of range: a target must be"):
        size(paper_motor, Targets(velocity=10**400))


def test_conclusion_tells_the_limit_from_the_target(paper_motor: Motor) -> None:
    """The closing paragraph gives the stick-slip limit with the digits that tell it from
    the velocity target, as the mode's own sentence does: not 'limited to 60.0 mm/s'
    beneath 'limited to 59.99 mm/s; no kappa <= 1 reaches 60 mm/s'."""
    target = Targets(velocity=Measured(0.06, "mm/s", 1e-3, "60"))
    sizing = size(paper_motor, target)
    assert "limited to 59.99 mm/s" in sizing.answer("continuous-stick-slip").statement
    assert sizing.conclusion is not None
    assert sizing.conclusion.startswith(
        "Stick-slip velocity is limited in principle, here to 59.99 mm/s (continuous "
        "stick-slip at kappa = 1)"
    )
    # discrete slip-slip, limited to 35.8 mm/s, beside a target of 35.8 mm/s
    close = size(paper_motor, Targets(velocity=Measured(0.0358, "mm/s", 1e-3, "35.8")))
    assert close.conclusion is not None
    limit = close.answer("discrete-slip-slip").sizing.max_velocity.value
    shown = close.conclusion.split("limited too, to ")[1].split(" mm/s")[0]
    assert float(shown) != 35.8
    assert (float(shown) < 35.8) == (limit < 0.0358)


@pytest.mark.parametrize("name", ["stick_slip_kappa", "slip_slip_kappa"])
def test_an_operating_point_given_with_kappa_varied_is_refused(name: str) -> None:
    """size(..., vary="kappa") sizes kappa itself, so a kappa given with it was ignored in
    silence, where `inertia size` refuses --stick-kappa and --slip-kappa with --vary kappa;
    with another parameter varied it is the operating point, as documented."""
    from calc.motorfile import load_motor

    motor = load_motor(MOTORS / "hunstig2013.yaml")
    targets = Targets(velocity=0.05)
    kappa = {"stick_slip_kappa": 0.5, "slip_slip_kappa": 3.0}[name]
    with pytest.raises(InputError, match=rf"^{name}: has no effect with vary='kappa'"):
        size(motor, targets, **{name: kappa})  # type: ignore[arg-type]
    stroke = size(motor, targets, vary="stroke", **{name: kappa})  # type: ignore[arg-type]
    assert getattr(stroke, name) == kappa
