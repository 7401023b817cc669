"""calc.signals: the drive signals against quadrature, finite differences, table 2 and
their own definitions (stroke, rest at the start, pull-back time, two-sine form)."""

from __future__ import annotations

import copy
import json
import math
import pickle
import re

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad
from strategies import motors, slip_kappas, stick_kappas

from calc.modes import Mode, indicators
from calc.signals import (
    DriveSignal,
    PiecewiseSignal,
    TrigSignal,
    find_crossings,
    fourier_signal,
    ideal_rod_acceleration,
    ideal_signal,
    pullback_acceleration,
    pullback_signal,
    two_sine_signal,
)

PAPER = (123.9877257142857, -123.9877257142857, 112.7161142857143, -112.7161142857143)
STROKE = 25e-6


def _ideal(mode: Mode, kappa: float = 1.7) -> DriveSignal:
    kappa = min(kappa, 1.0) if not mode.slip_slip else max(kappa, 1.1)
    return ideal_signal(mode, STROKE, kappa * PAPER[0], *PAPER[2:])


SIGNALS = {
    **{f"ideal {m}": (lambda m=m: _ideal(m)) for m in Mode},
    "pullback": lambda: pullback_signal(Mode.DISCRETE_SLIP_SLIP, STROKE, 300.0, 40e-6, 200e-6),
    "fourier": lambda: fourier_signal(_ideal(Mode.DISCRETE_STICK_SLIP), 7, STROKE),
    # summed by numpy rather than by Horner's scheme (NUMPY_HARMONICS)
    "fourier-60": lambda: fourier_signal(_ideal(Mode.CONTINUOUS_SLIP_SLIP), 60, STROKE),
    "two-sine": lambda: two_sine_signal(STROKE, 1500.0, 0.4, 2.0),
}


@pytest.mark.parametrize("name", list(SIGNALS))
def test_derivatives_are_those_of_the_position(name: str) -> None:
    """Central differences of x_R and x_R' away from the breakpoints; the scalar calls of
    the simulator agree with the vectorized ones."""
    signal = SIGNALS[name]()
    t = np.linspace(0.013, 0.987, 37) * signal.period
    t = t[np.min(np.abs(t[:, None] - signal.breakpoints[None, :]), axis=1) > 1e-3 * signal.period]
    h = 1e-7 * signal.period
    x, v, a = signal.evaluate(t)
    v_scale, a_scale = np.max(np.abs(v)), np.max(np.abs(a))
    # central differences: truncation h^2 x'''/6 and rounding eps x/h, both < 1e-6 here
    np.testing.assert_allclose(
        (signal.evaluate(t + h)[0] - signal.evaluate(t - h)[0]) / (2 * h), v, atol=1e-6 * v_scale
    )
    np.testing.assert_allclose(
        (signal.evaluate(t + h)[1] - signal.evaluate(t - h)[1]) / (2 * h), a, atol=1e-6 * a_scale
    )
    pieces = np.searchsorted(signal.breakpoints, t, side="right") - 1
    # a sum of N terms, in another order: rounding of about N eps of each one's range
    x_rounding, v_rounding, a_rounding = (
        1e-15 * getattr(signal, "harmonics", 1) * scale
        for scale in (np.max(np.abs(x)), v_scale, a_scale)
    )
    for tau, piece, xi, vi, ai in zip(t, pieces, x, v, a, strict=True):
        sx, sv, sa = signal.state_in(float(tau), int(piece))
        mv, ma = signal.motion_in(float(tau), int(piece))
        assert sx == pytest.approx(xi, rel=1e-12, abs=x_rounding)
        assert (sv, mv) == pytest.approx((vi, sv), rel=1e-12, abs=v_rounding)
        assert (sa, ma) == pytest.approx((ai, sa), rel=1e-12, abs=a_rounding)


@pytest.mark.parametrize("name", list(SIGNALS))
def test_a_piece_at_its_end_gives_the_left_limits(name: str) -> None:
    """The simulator takes the left limits at the breakpoints from the scalar call."""
    signal = SIGNALS[name]()
    ends = [*signal.breakpoints[1:].tolist(), signal.period]
    scalar = np.array([signal.state_in(t, i) for i, t in enumerate(ends)])
    # the piece before breakpoint i is piece i - 1; before 0, the last one
    sampled = signal.evaluate(np.linspace(0.0, signal.period, 257))
    for limit, vectorized, values in zip(
        np.roll(scalar, 1, axis=0).T, signal.left_state(), sampled, strict=True
    ):
        # the same closed form for the pieces; Horner's scheme or numpy's sum of N terms
        # against the summed series for the trigonometric signals, both to rounding
        # (1e-16, times N) of the signal's range
        np.testing.assert_allclose(limit, vectorized, rtol=0, atol=1e-14 * np.max(np.abs(values)))


@pytest.mark.parametrize("name", list(SIGNALS))
def test_every_signal_starts_at_rest_within_the_stroke(name: str) -> None:
    signal = SIGNALS[name]()
    x, v, _ = signal.evaluate(np.linspace(0.0, signal.period, 20001))
    x = np.concatenate([x, signal.left_state()[0]])  # the ends of the pieces, before a jump
    assert float(signal.evaluate(0.0)[0]) == pytest.approx(0.0, abs=1e-15 * STROKE)
    assert float(signal.evaluate(0.0)[1]) == pytest.approx(0.0, abs=1e-9 * np.max(np.abs(v)))
    assert np.min(x) >= -1e-15 * STROKE
    assert np.max(x) <= STROKE * (1 + 1e-12)
    assert np.max(x) == pytest.approx(STROKE, rel=1e-6)  # the whole stroke is used
    description = signal.describe()
    assert description["type"] == signal.kind
    assert description["period"] == signal.period


@pytest.mark.parametrize("name", ["pullback", *(f"ideal {m}" for m in Mode)])
def test_fourier_coefficients_are_the_integrals(name: str) -> None:
    signal = SIGNALS[name]()
    c0, c = signal.fourier_coefficients(6)  # type: ignore[attr-defined]
    period = signal.period
    points = list(signal.breakpoints[1:])

    def integral(g) -> float:  # type: ignore[no-untyped-def]
        return float(quad(g, 0.0, period, points=points, limit=400, epsabs=1e-22)[0]) / period

    assert c0 == pytest.approx(integral(lambda t: signal.evaluate(t)[0]), rel=1e-12)
    for k in range(1, 7):
        w = 2 * math.pi * k / period
        re = integral(lambda t, w=w: float(signal.evaluate(t)[0]) * math.cos(w * t))
        im = integral(lambda t, w=w: -float(signal.evaluate(t)[0]) * math.sin(w * t))
        # quad to 1e-22 m on coefficients of order 1e-6 m: 1e-13 of the stroke
        assert abs(c[k - 1] - complex(re, im)) < 1e-13 * STROKE


def test_the_fourier_series_converges_to_the_ideal_signal() -> None:
    """Away from the pull-back the truncated series approaches the parabola (the scaling
    into the stroke shrinks as the overshoot settles to Gibbs' 9 %)."""
    ideal = _ideal(Mode.CONTINUOUS_SLIP_SLIP)
    t = np.linspace(0.2, 0.8, 61) * ideal.period
    errors = []
    for n in (4, 16, 64):
        c0, c = ideal.fourier_coefficients(n)
        k = np.arange(1, n + 1)
        series = c0 + (np.exp(2j * math.pi * np.outer(t, k) / ideal.period) @ (2 * c)).real
        errors.append(np.max(np.abs(series - ideal.evaluate(t)[0])))
        assert fourier_signal(ideal, n, STROKE).highest_frequency == pytest.approx(n / ideal.period)
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 1e-2 * STROKE


def test_the_period_at_kappa_one_gives_back_a0_near_the_double_root() -> None:
    """mu_0 = mu_d puts a_0^+ within 0.1 % of the a_R of the shortest period of eq. (19),
    where the two roots meet: the period of kappa = 1 came back 1.2e-12 above a_0^+, past the
    rounding allowed, and gave nan (found by the property test below)."""
    from calc.motorfile import parse_motor

    motor = parse_motor(
        "name: r\nrod_mass: 1 g\nslider_mass: 0.03125 kg\nstroke: 1e-07 m\n"
        "contact_force: 1.0 N\nfriction:\n  dynamic: 1.0\n  static: 1.0\n"
        "orientation: 0.0625 deg\n"
    )
    acc = motor.accelerations()
    a0p, adp, adm = float(acc.a0_plus), float(acc.ad_plus), float(acc.ad_minus)
    mode = Mode.DISCRETE_STICK_SLIP
    period = ideal_signal(mode, float(motor.stroke), a0p, adp, adm).period
    assert ideal_rod_acceleration(mode, period, float(motor.stroke), a0p, adp, adm) == a0p
    # a period shorter than eq. (19) allows has no a_R still
    shortest = 2 * math.sqrt(-2 * float(motor.stroke) / adm)
    assert math.isnan(
        ideal_rod_acceleration(mode, shortest * (1 - 1e-6), float(motor.stroke), a0p, adp, adm)
    )
    # nor has the shortest period itself where a_0^+ is well below its a_R = |a_d^-|: the
    # roots meet there, out of range (the slack near the double root is bounded)
    for factor in (1.0, 1 - 1e-13, 1 + 1e-15):
        period = shortest * factor
        assert math.isnan(
            ideal_rod_acceleration(mode, period, float(motor.stroke), -0.5 * adm, adp, adm)
        )


@pytest.mark.parametrize("mode", list(Mode))
@settings(max_examples=30, deadline=None)
@given(motor=motors(), stick=stick_kappas, slip=slip_kappas)
def test_ideal_signals_have_the_periods_of_table_2(mode: Mode, motor, stick, slip) -> None:  # type: ignore[no-untyped-def]
    acc = motor.accelerations()
    a0p, adp, adm = float(acc.a0_plus), float(acc.ad_plus), float(acc.ad_minus)
    a_r = (slip if mode.slip_slip else stick) * a0p
    signal = ideal_signal(mode, float(motor.stroke), a_r, adp, adm)
    period = float(indicators(mode, motor.stroke, a_r, adp, adm).period)
    assert signal.period == pytest.approx(period, rel=1e-12)
    dt1 = math.sqrt(2 * motor.stroke / a_r)  # eq. (13)
    assert signal.left_state()[0][-1 if not mode.continuous else 0] == pytest.approx(motor.stroke)
    np.testing.assert_allclose(signal.jumps(), [0.0] if mode.continuous else [dt1], rtol=1e-12)
    # and the period gives back the rod acceleration, within the mode's kappa range
    back = ideal_rod_acceleration(mode, signal.period, float(motor.stroke), a0p, adp, adm)
    if mode is Mode.DISCRETE_STICK_SLIP:  # two kappas may share a period: the faster one
        # where they meet (the shortest period of eq. 19, a double root) T fixes a_R only
        # to the square root of its rounding, 1e-8
        assert back >= a_r * (1 - 1e-7)
        assert back <= a0p * (1 + 1e-12)
        again = ideal_signal(mode, float(motor.stroke), back, adp, adm)
        assert again.period == pytest.approx(signal.period, rel=1e-9)
    else:
        assert back == pytest.approx(a_r, rel=1e-9)


def test_a_period_no_ideal_signal_of_the_mode_has() -> None:
    a0p, _, adp, adm = PAPER
    t1 = math.sqrt(2 * STROKE / a0p)  # continuous, kappa = 1
    assert math.isnan(
        ideal_rod_acceleration(Mode.CONTINUOUS_SLIP_SLIP, 1.01 * t1, STROKE, a0p, adp, adm)
    )
    assert math.isnan(
        ideal_rod_acceleration(Mode.CONTINUOUS_STICK_SLIP, 0.99 * t1, STROKE, a0p, adp, adm)
    )
    shortest = 2 * math.sqrt(-2 * STROKE / adm)  # eq. (19) at a_R = -a_d^-
    assert math.isnan(
        ideal_rod_acceleration(Mode.DISCRETE_STICK_SLIP, 0.99 * shortest, STROKE, a0p, adp, adm)
    )


@settings(max_examples=50, deadline=None)
@given(a_r=st.floats(1.0, 1e5), share=st.floats(1e-4, 0.9))
def test_a_pullback_takes_its_time_within_the_stroke(a_r: float, share: float) -> None:
    """The pull-back brakes, turns at x_R,max, returns and stops at 0 in pullback_time,
    with one acceleration magnitude, position and velocity continuous."""
    pullback = share * math.sqrt(2 * STROKE / a_r)
    signal = pullback_signal(Mode.CONTINUOUS_STICK_SLIP, STROKE, a_r, pullback)
    big = pullback_acceleration(STROKE, a_r, pullback)
    assert signal.period - signal.breakpoints[1] == pytest.approx(pullback, rel=1e-12)
    np.testing.assert_allclose(np.abs(signal.acceleration[1:]), big, rtol=1e-12)
    x_before, v_before, _ = signal.left_state()
    x_after, v_after, _ = signal.evaluate(signal.breakpoints)
    np.testing.assert_allclose(x_before, x_after, atol=1e-12 * STROKE)
    np.testing.assert_allclose(
        v_before, v_after, atol=1e-9 * float(np.max(np.abs(signal.velocity)))
    )
    turn = signal.breakpoints[1] + signal.velocity[1] / big  # where x_R' = 0
    assert float(signal.evaluate(turn)[0]) == pytest.approx(STROKE, rel=1e-12)
    assert len(signal.jumps()) == 0


def test_a_discrete_pullback_rests_afterwards() -> None:
    signal = pullback_signal(Mode.DISCRETE_STICK_SLIP, STROKE, 100.0, 20e-6, dwell=300e-6)
    active = pullback_signal(Mode.DISCRETE_STICK_SLIP, STROKE, 100.0, 20e-6).period
    assert signal.period == pytest.approx(active + 300e-6, rel=1e-12)
    x, v, a = signal.evaluate(np.linspace(active, signal.period, 11))
    assert np.all(x == 0.0)
    assert np.all(v == 0.0)
    assert np.all(a == 0.0)
    with pytest.raises(ValueError, match="positive"):
        pullback_acceleration(STROKE, 100.0, 0.0)


@settings(max_examples=40, deadline=None)
@given(ratio=st.floats(0.01, 5.0), phase=st.floats(-math.pi, math.pi), f=st.floats(10.0, 1e5))
def test_two_sines_are_what_they_say(ratio: float, phase: float, f: float) -> None:
    """x_R = A1 sin(wt') + A2 sin(2wt' + phi) + c with t' = t + t0: C_1 = -i A1 e^{iwt0},
    C_2 = -i A2 e^{i phi} e^{2iwt0}, so C_2/C_1^2 = i (A2/A1^2) e^{i phi}."""
    signal = two_sine_signal(STROKE, f, ratio, phase)
    c1, c2 = signal.coefficients
    a1 = signal.parameters["amplitude"]
    assert abs(c1) == pytest.approx(a1, rel=1e-12)
    assert abs(c2) == pytest.approx(ratio * a1, rel=1e-12)
    turn = c2 / c1**2 / (1j * abs(c2) / abs(c1) ** 2)
    # angles compared around the circle: -pi and pi are the same phase
    assert abs(math.remainder(cmath_phase(turn) - phase, 2 * math.pi)) <= 1e-9
    x = signal.evaluate(np.linspace(0.0, signal.period, 40001))[0]
    assert np.max(x) - np.min(x) == pytest.approx(STROKE, rel=1e-8)
    assert signal.highest_frequency == pytest.approx(2 * f)


def cmath_phase(z: complex) -> float:
    return math.atan2(z.imag, z.real)


def test_a_two_sine_signal_must_fit_the_stroke() -> None:
    fits = two_sine_signal(STROKE, 1000.0, 0.5, math.pi, amplitude=5e-6)
    x = fits.evaluate(np.linspace(0.0, fits.period, 20001))[0]
    assert np.max(x) == pytest.approx(5e-6 * 3 * math.sqrt(3) / 4 * 2, rel=1e-6)  # 2.598 A1
    with pytest.raises(
        ValueError, match=r"spans 25\.98.* µm peak to peak.*largest A_1 that fits is 9\.62"
    ):
        two_sine_signal(STROKE, 1000.0, 0.5, math.pi, amplitude=10e-6)


def test_the_largest_amplitude_a_two_sine_message_gives_fits() -> None:
    """The largest A_1 is rounded down, and a span rounded onto the stroke up: to the
    nearest, A_2/A_1 = 0.1 at -165 deg (largest 12.27869 um) said 12.2787 um, which left
    the stroke again, and a span of 25.0000025 um was 'spans 25 um ..., more than the
    stroke of 25 um'."""
    phase = math.radians(-165.0)
    fit = float(two_sine_signal(STROKE, 1000.0, 0.1, phase).parameters["amplitude"])
    with pytest.raises(ValueError, match="peak to peak") as raised:
        two_sine_signal(STROKE, 1000.0, 0.1, phase, amplitude=fit * (1 + 1e-7))
    message = str(raised.value)
    spans = re.search(r"spans ([0-9.]+) µm", message)
    largest = re.search(r"the largest A_1 that fits is ([0-9.]+) µm$", message)
    assert spans is not None, message
    assert largest is not None, message
    assert float(spans.group(1)) > 25.0
    assert float(largest.group(1)) <= fit * 1e6
    two_sine_signal(STROKE, 1000.0, 0.1, phase, amplitude=float(largest.group(1)) * 1e-6)


def test_crossings_close_to_a_touch_are_found() -> None:
    """cos has crossings of 1 - eps at +-acos(1 - eps), 2.8e-5 apart for eps = 1e-10,
    against a grid spacing of 0.1: the interval bound must split down to them."""
    grid = np.linspace(-1.0, 1.0, 21)
    for eps in (1e-2, 1e-6, 1e-10):
        level = 1 - eps
        found = find_crossings(lambda t, c=level: np.cos(t) - c, lambda t: -np.sin(t), grid, 1.0)
        np.testing.assert_allclose(found, [-math.acos(1 - eps), math.acos(1 - eps)], rtol=1e-6)
    assert len(find_crossings(lambda t: np.cos(t) - 1.01, lambda t: -np.sin(t), grid, 1.0)) == 0


def test_the_exponentials_are_those_of_numpy() -> None:
    """exp(i k omega t), made as cos + i sin: numpy's complex exp to rounding (1 ulp of
    a number of modulus 1 is 2.2e-16; 2 allowed, as cos and sin may be another libm's)."""
    from calc.signals import _phases

    period, harmonics = 1.7e-3, 100
    t = np.random.default_rng(5).uniform(0.0, period, 500)
    theta = (2.0 * math.pi / period) * np.multiply.outer(t, np.arange(1, harmonics + 1))
    np.testing.assert_allclose(
        _phases(period, harmonics, t), np.exp(1j * theta), rtol=0, atol=4.5e-16
    )
    assert _phases(period, harmonics, t[0]).shape == (harmonics,)


def test_the_crossing_search_asks_for_no_time_twice() -> None:
    """f at the ends of each bracket is known (on the grid, or where an interval was
    halved): the refinement starts from those, and asks f only at new times."""
    asked: list[float] = []

    def f(t: np.ndarray) -> np.ndarray:  # type: ignore[type-arg]
        asked.extend(t.tolist())
        return np.asarray(np.cos(t) - 0.3)

    found = find_crossings(f, lambda t: -np.sin(t), np.linspace(0.0, 20.0, 41), 1.0)
    root = math.acos(0.3)
    expected = sorted(r for n in range(4) for r in (root + 2 * n * math.pi, 2 * n * math.pi - root))
    # refined by Newton to rounding: the roots to a few ulps
    np.testing.assert_allclose(found, [r for r in expected if 0 < r < 20], rtol=1e-15)
    assert len(asked) == len(set(asked))


@pytest.mark.parametrize(
    "signal",
    [
        two_sine_signal(STROKE, 2500.0, 0.25, math.pi),  # a minimum as flat as t^4
        two_sine_signal(STROKE, 2500.0, 0.3, 2.0),
        fourier_signal(_ideal(Mode.CONTINUOUS_SLIP_SLIP), 7, STROKE),
        fourier_signal(_ideal(Mode.DISCRETE_STICK_SLIP), 40, STROKE),
    ],
    ids=["two-sine flat", "two-sine", "fourier 7", "fourier 40"],
)
def test_the_crossing_search_on_floats_is_that_on_arrays(
    monkeypatch: pytest.MonkeyPatch, signal: TrigSignal
) -> None:
    """A search works on few intervals and brackets as Python floats, on many as numpy
    arrays (FEW_CROSSINGS): the same steps, so the crossings are the same to the bit
    whichever way each step is taken, and f is asked at the same times."""
    import calc.signals

    levels = [0.0, 0.3 * signal.peak_acceleration(), -0.9 * signal.peak_acceleration()]

    def search(few: int) -> list[tuple[bytes, list[float]]]:
        monkeypatch.setattr(calc.signals, "FEW_CROSSINGS", few)
        fresh = TrigSignal(signal.period, signal.offset, signal.coefficients)
        asked: list[float] = []
        phases = calc.signals._phases

        def counted(period: float, harmonics: int, tau: np.ndarray) -> np.ndarray:  # type: ignore[type-arg]
            asked.extend(np.ravel(tau).tolist())
            return phases(period, harmonics, tau)

        monkeypatch.setattr(calc.signals, "_phases", counted)
        found = [fresh.acceleration_crossings(level).tobytes() for level in levels]
        found += [fresh._peaks().tobytes(), fresh._roots(1, 0.0).tobytes()]
        monkeypatch.setattr(calc.signals, "_phases", phases)
        return [(roots, asked) for roots in found]

    on_floats, on_arrays = search(10**9), search(0)
    assert on_floats == on_arrays
    assert any(len(roots) for roots, _ in on_floats)


def test_a_newton_step_of_floats_divides_as_numpy() -> None:
    """Where f' is 0 the step is numpy's inf or nan (the bracket then halves), where
    Python's division raises."""
    from calc.signals import _newton

    with np.errstate(divide="ignore", invalid="ignore"):
        for value, slope in [(2.0, 0.0), (2.0, -0.0), (-2.0, 0.0), (0.0, 0.0), (1.0, 4.0)]:
            expected = np.float64(1.0) - np.float64(value) / np.float64(slope)
            assert _newton(1.0, value, slope) == pytest.approx(expected, nan_ok=True, rel=0)
            assert math.copysign(1.0, _newton(1.0, value, slope)) == np.copysign(1.0, expected)


def test_derivatives_on_the_root_grid_are_those_of_the_root_search(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """The simulator asks for x_R''' on its search grid, whose points are the root grid's
    (point i is its 4i), where acceleration_crossings computed x_R''' already: that is
    taken, and only the times between are summed. Each time is summed on its own, so the
    values are those of a signal that computed nothing before, to the bit."""
    import calc.signals

    signal = fourier_signal(_ideal(Mode.CONTINUOUS_SLIP_SLIP), 60, STROKE)
    crossings = signal.acceleration_crossings(0.3 * signal.peak_acceleration())
    step = signal.period / signal.grid_points  # as the simulator makes its grid
    grid = np.array([i * step for i in range(signal.grid_points)] + [signal.period])
    times = np.sort(np.concatenate([grid, crossings]))
    fresh = TrigSignal(signal.period, signal.offset, signal.coefficients)
    summed: list[int] = []
    phases = calc.signals._phases

    def counted(period: float, harmonics: int, tau: np.ndarray) -> np.ndarray:  # type: ignore[type-arg]
        summed.append(np.size(tau))
        return phases(period, harmonics, tau)

    monkeypatch.setattr(calc.signals, "_phases", counted)
    expected = fresh.jerk(times)
    assert summed == [len(times)]
    assert len(crossings) >= 2
    np.testing.assert_array_equal(signal.jerk(times), expected)
    assert summed[1:] == [len(crossings)]
    np.testing.assert_array_equal(signal.jerk(grid), fresh.jerk(grid))
    assert summed[2:] == [len(grid)]  # the fresh signal's sum, none for the known
    # times off the grid, before it, past it, or not a number are summed as before
    odd = np.array([np.nan, -signal.period, 2 * signal.period, np.inf, signal.period])
    with np.errstate(invalid="ignore"):
        np.testing.assert_array_equal(signal.jerk(odd), fresh.jerk(odd))


def test_peak_acceleration_and_crossings_of_a_trig_signal() -> None:
    signal = TrigSignal(1.0, 1.0, np.array([-1.0 + 0j, 0.1j]))  # 1 - cos(wt) - 0.1 sin(2wt)
    t = np.linspace(0.0, 1.0, 200001)
    a = signal.evaluate(t)[2]
    assert signal.peak_acceleration() == pytest.approx(np.max(np.abs(a)), rel=1e-9)
    level = 0.3 * float(np.max(a))
    found = signal.acceleration_crossings(level)
    sampled = t[1:][np.diff(np.sign(a - level)) != 0]
    np.testing.assert_allclose(found, sampled, atol=2e-5)
    assert signal.jumps().size == 0


@pytest.mark.parametrize("phase", [3 * math.pi / 2, math.pi / 2, 4.71238898038469])
def test_a_two_sine_with_a_flat_minimum_spans_the_stroke(phase: float) -> None:
    """At A_2/A_1 = 1/4 and phi = 3 pi/2 the minimum of A_1 (sin wt - cos(2wt)/4) is as flat
    as (t - t0)^4: the velocity there was computed a few ulps off 0 and its root missed,
    so A_1 came out 10 µm for a 15 µm stroke, the signal spanning -5..15 µm and starting
    in motion at 37.7 mm/s. (phi = pi/2 puts the flat extreme at the top.)"""
    stroke, frequency = 15e-6, 600.2
    signal = two_sine_signal(stroke, frequency, 0.25, phase)
    t = np.linspace(0.0, 1.0 / frequency, 200_001)
    x = signal.derivative(t, 0)
    # the span is fitted to rounding: a few ulps of the stroke
    assert x.min() >= -1e-15 * stroke
    assert x.max() <= stroke * (1 + 1e-12)
    assert x.max() - x.min() == pytest.approx(stroke, rel=1e-9)
    assert float(signal.parameters["amplitude"]) == pytest.approx(stroke / 2, rel=1e-12)
    position, velocity, _ = signal.evaluate(0.0)
    assert abs(float(position)) <= 1e-15 * stroke
    assert abs(float(velocity)) <= 1e-12 * 2 * math.pi * frequency * stroke  # at rest


@pytest.mark.parametrize("mode", list(Mode))
def test_a_fourier_signal_is_the_ideal_series_shifted_and_scaled(mode: Mode) -> None:
    """fourier_signal moves t = 0 and scales the series into the stroke, nothing else:
    C_k e^{-ik arg C_1}/|C_1| is blind to both, so it is that of the ideal signal's own
    series 2 c_k. A series run backwards in time (conj c_k: a quick rise and a slow
    fall, which drives the slider the other way) has its complex conjugate."""
    ideal = _ideal(mode, 2.0 if mode.slip_slip else 1.0)
    signal = fourier_signal(ideal, 12, STROKE)

    def shape(c: np.ndarray) -> np.ndarray:
        k = np.arange(1, len(c) + 1)
        return np.asarray(c * np.exp(-1j * k * np.angle(c[0])) / abs(c[0]))

    expected = shape(2.0 * ideal.fourier_coefficients(12)[1])
    # the shift's phase e^{ik w t0} is rounded in k w t0 (< 2 pi k): 1e-13 at k = 12
    np.testing.assert_allclose(shape(signal.coefficients), expected, rtol=0, atol=1e-12)
    assert np.max(np.abs(expected.imag)) > 0.1  # conjugation would show


@pytest.mark.parametrize("mode", [Mode.CONTINUOUS_STICK_SLIP, Mode.CONTINUOUS_SLIP_SLIP])
def test_a_continuous_pullback_signal_has_no_dwell(mode: Mode) -> None:
    """pullback_signal: the dwell is 'ignored in the continuous modes' (the next period
    starts at once), in the signal and in what it reports."""
    without = pullback_signal(mode, STROKE, PAPER[0], 20e-6)
    given_one = pullback_signal(mode, STROKE, PAPER[0], 20e-6, dwell=100e-6)
    assert given_one.period == without.period
    assert given_one.breakpoints.tolist() == without.breakpoints.tolist()
    assert given_one.parameters["dwell"] == 0.0


def test_the_period_at_kappa_one_gives_back_a0_in_the_continuous_modes() -> None:
    """T = sqrt(2 x_R,max/a_0^+) (kappa = 1, eqs. 28, 46) inverted, a_R = 2 x_R,max/T^2:
    continuous stick-slip gets it, and a_0^+ itself where it rounds a little above a_0^+
    (within EDGE); the slip-slip modes, which need kappa > 1, get none unless it rounds
    above a_0^+, also none where it rounds onto a_0^+."""
    rng = np.random.default_rng(28)
    above = equal = 0
    strokes, a0s = 10 ** rng.uniform(-7, -3, 300), 10 ** rng.uniform(0, 5, 300)
    for stroke, a0p in zip(strokes, a0s, strict=True):
        period = math.sqrt(2.0 * stroke / a0p)
        back = 2.0 * stroke / (period * period)
        above, equal = above + (back > a0p), equal + (back == a0p)
        stick = ideal_rod_acceleration(
            Mode.CONTINUOUS_STICK_SLIP, period, stroke, a0p, 0.9 * a0p, -a0p
        )
        assert stick == min(back, a0p)
        slip = ideal_rod_acceleration(Mode.CONTINUOUS_SLIP_SLIP, period, stroke, a0p, a0p, -a0p)
        assert math.isnan(slip) if back <= a0p else slip == back
    assert above > 0  # the rounding this is about
    assert equal > 0


DEFINITION = {PiecewiseSignal: ("starts", "position", "velocity", "acceleration"),
              TrigSignal: ("coefficients",)}  # fmt: skip


@pytest.mark.parametrize("name", list(SIGNALS))
def test_a_signal_s_definition_is_read_only_and_pickles_as_it_is(name: str) -> None:
    """A signal's arrays and parameters took writes: signal.starts[1] = ... changed ==
    and describe() while the pieces precomputed from them, which the simulator reads
    (state_in), stayed as they were, so that it said one thing and simulated another.
    They are read-only, unpickled (a process pool) or deep-copied too, and those copies
    equal the signal and describe it alike."""
    signal = SIGNALS[name]()
    described = signal.describe()
    for copied in (signal, pickle.loads(pickle.dumps(signal)), copy.deepcopy(signal)):
        assert copied == signal
        assert copied.describe() == described
        json.dumps(copied.describe())  # the mapping of parameters is written as a dict's
        for field in DEFINITION[type(signal)]:
            with pytest.raises(ValueError, match="read-only"):
                getattr(copied, field)[0] = 1.0
        with pytest.raises(TypeError):
            copied.parameters["period"] = 1.0  # type: ignore[index]
    assert signal.describe() == described
    # what the simulator reads is what the signal says, to rounding (its scalar sums
    # against the vectorized ones, as test_derivatives_are_those_of_the_position finds)
    tau = 0.3 * signal.period
    piece = int(np.searchsorted(signal.breakpoints, tau, side="right")) - 1
    x, v, a = (float(value[0]) for value in signal.evaluate(np.array([tau])))
    assert signal.state_in(tau, piece) == pytest.approx((x, v, a), rel=1e-12, abs=1e-18)


def test_a_signal_keeps_its_own_copy_of_the_arrays_it_is_given() -> None:
    """The arrays given to a signal are copied: an edit of the caller's own, after, does
    not reach the signal's, which the simulator's pieces were computed from."""
    starts, zeros, acceleration = np.array([0.0, 1e-4]), np.zeros(2), np.array([100.0, 0.0])
    signal = PiecewiseSignal(2e-4, starts, zeros, zeros, acceleration, parameters={"a": 1.0})
    again = PiecewiseSignal(2e-4, starts.copy(), zeros, zeros, acceleration.copy())
    starts[1] = 5e-5
    acceleration[0] = 1.0
    assert signal.starts.tolist() == [0.0, 1e-4]
    assert signal.acceleration.tolist() == [100.0, 0.0]
    assert signal.state_in(1e-4, 0) == again.state_in(1e-4, 0)
    assert starts.flags.writeable  # the caller's arrays are left as they were
    coefficients = np.array([1e-6j, 2e-7])
    trig = TrigSignal(1e-3, 1e-6, coefficients)
    coefficients[0] = 0.0
    assert trig.coefficients[0] == 1e-6j
