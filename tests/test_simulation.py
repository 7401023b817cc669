"""calc.simulation: the exact simulation against table 2 (calc.modes), the start-up
sequences (calc.startup), the phase equations (calc.trajectory), the independent
reference simulation, and analytic motions with very short phases."""

from __future__ import annotations

import math
from fractions import Fraction
from unittest import mock

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from reference_sim import simulate as reference
from strategies import motors, qs, slip_kappas, stick_kappas

from calc.modes import Mode, indicators
from calc.signals import (
    PiecewiseSignal,
    TrigSignal,
    fourier_signal,
    ideal_signal,
    pullback_signal,
    two_sine_signal,
)
from calc.simulation import (
    Friction,
    Simulator,
    Steady,
    discrete_dwell,
    periodic_motion,
    simulate,
    simulate_startup,
)
from calc.startup import Criterion, continuous_cycle, mean_velocities, velocity_sequences
from calc.trajectory import ideal_trajectory

# The simulation is exact to rounding (1e-15); the contract is 1e-9 relative, far above
# what the accumulated rounding of a few hundred periods of parabolas can reach.
REL = 1e-9
PAPER = (123.9877257142857, -123.9877257142857, 112.7161142857143, -112.7161142857143)


def _setup(motor, mode: Mode, stick: float, slip: float, direction: str):  # type: ignore[no-untyped-def]
    acc = motor.accelerations(direction)
    a_r = (slip if mode.slip_slip else stick) * float(acc.a0_plus)
    signal = ideal_signal(mode, float(motor.stroke), a_r, float(acc.ad_plus), float(acc.ad_minus))
    return acc, a_r, signal


def _clear_of_the_threshold(mode: Mode, motor, a_r, acc, q: float, last: int) -> bool:  # type: ignore[no-untyped-def]
    """False where a period's mean meets q·v̄∞ to within rounding, so that either p_q is
    right: there, the closed form and the simulation may honestly differ by one."""
    if not mode.continuous:
        return True
    slider = acc.ad_plus if mode.slip_slip else a_r
    cycle = continuous_cycle(motor.stroke, a_r, slider, acc.ad_minus)
    p = np.arange(1, last + 2)
    limit = float(cycle.steady_mean)
    return all(
        bool(np.all(np.abs(mean_velocities(p, cycle, c) - q * limit) > 1e-9 * limit))
        for c in ("paper", "exact")
    )


@pytest.mark.parametrize("mode", list(Mode))
@pytest.mark.parametrize("direction", ["positive", "negative"])
@settings(max_examples=30, deadline=None)
@given(motor=motors(), stick=stick_kappas, slip=slip_kappas, q=qs)
def test_ideal_signals_give_table_2(mode: Mode, direction: str, motor, stick, slip, q) -> None:  # type: ignore[no-untyped-def]
    acc, a_r, signal = _setup(motor, mode, stick, slip, direction)
    result = simulate(signal, acc, q=q)
    for criterion in ("paper", "exact"):
        table = indicators(mode, motor.stroke, a_r, acc.ad_plus, acc.ad_minus, q, criterion)
        assert result.period == pytest.approx(float(table.period), rel=1e-12)
        assert result.velocity == pytest.approx(float(table.velocity), rel=REL)
        assert result.steady.step == pytest.approx(float(table.step), rel=REL)
        assert result.smoothness == pytest.approx(float(table.smoothness), rel=REL)
        simulated = result.startup_periods(criterion)
        assert simulated is not None
        if _clear_of_the_threshold(
            mode, motor, a_r, acc, q, max(simulated, int(table.startup_periods))
        ):
            assert simulated == int(table.startup_periods), criterion
            assert result.startup_time(criterion) == pytest.approx(float(table.startup_time))
    assert result.observed_mode is mode


@pytest.mark.parametrize("mode", [Mode.CONTINUOUS_STICK_SLIP, Mode.CONTINUOUS_SLIP_SLIP])
@settings(max_examples=25, deadline=None)
@given(motor=motors(), stick=stick_kappas, slip=slip_kappas)
def test_periods_follow_the_paper_sequences(mode: Mode, motor, stick, slip) -> None:  # type: ignore[no-untyped-def]
    """v_min,p and v_max,p of eqs. (55)-(56), iterated period by period."""
    acc, a_r, signal = _setup(motor, mode, stick, slip, "positive")
    result = simulate(signal, acc, periods=12)
    slider = acc.ad_plus if mode.slip_slip else a_r
    v_min, v_max = velocity_sequences(12, motor.stroke, a_r, slider, acc.ad_minus)
    scale = float(np.max(v_max))
    np.testing.assert_allclose(result.stats.v_min[:12], v_min, rtol=0, atol=REL * scale)
    np.testing.assert_allclose(result.stats.v_max[:12], v_max, rtol=0, atol=REL * scale)


@pytest.mark.parametrize("mode", list(Mode))
@settings(max_examples=20, deadline=None)
@given(motor=motors(), stick=stick_kappas, slip=slip_kappas)
def test_periods_follow_the_reference_simulation(mode: Mode, motor, stick, slip) -> None:  # type: ignore[no-untyped-def]
    acc, a_r, signal = _setup(motor, mode, stick, slip, "positive")
    result = simulate(signal, acc, periods=6)
    periods = reference(str(mode), float(motor.stroke), a_r, acc, 6)
    for i, period in enumerate(periods):
        scale = max(abs(period.v_max), abs(period.v_min))
        assert result.stats.displacement[i] == pytest.approx(period.displacement, rel=REL)
        assert result.stats.v_max[i] == pytest.approx(period.v_max, rel=REL)
        assert result.stats.v_min[i] == pytest.approx(period.v_min, abs=REL * scale)
        assert result.period == pytest.approx(period.duration, rel=1e-12)
        # a fraction of the period: the event times agree to REL of it
        assert result.stick_fraction[i] == pytest.approx(period.stuck / period.duration, abs=REL)
    if not mode.continuous:  # each period starts from rest: the first is the steady one
        first = periods[0]
        assert result.steady.stick_fraction == pytest.approx(first.stuck / first.duration, abs=REL)


@pytest.mark.parametrize("mode", list(Mode))
@settings(max_examples=15, deadline=None)
@given(motor=motors(), stick=stick_kappas, slip=slip_kappas)
def test_motion_is_that_of_the_phase_equations(mode: Mode, motor, stick, slip) -> None:  # type: ignore[no-untyped-def]
    """Sampled at the times of calc.trajectory.ideal_trajectory, away from the events
    (where a sample may fall on either side of the event within rounding)."""
    acc, a_r, signal = _setup(motor, mode, stick, slip, "positive")
    count = 4
    path = ideal_trajectory(mode, motor.stroke, a_r, acc.ad_plus, acc.ad_minus, count)
    result = simulate(signal, acc, periods=count)
    mine = result.sample(path.time)
    seg = result.segments
    events = np.concatenate([seg.period * result.period + seg.start, [count * result.period]])
    gap = np.min(np.abs(path.time[:, None] - events[None, :]), axis=1)
    clear = gap > 1e-9 * result.period
    assert clear.mean() > 0.9
    x_scale = float(np.max(np.abs(path.slider_position)))
    v_scale = float(np.max(np.abs(path.slider_velocity)))
    a_scale = float(np.max(np.abs(path.slider_acceleration)))
    scales = {
        "rod_position": motor.stroke,
        "slider_position": x_scale,
        "rod_velocity": v_scale,
        "slider_velocity": v_scale,
        "rod_acceleration": a_scale,
        "slider_acceleration": a_scale,
    }
    for name, scale in scales.items():
        np.testing.assert_allclose(
            getattr(mine, name)[clear],
            getattr(path, name)[clear],
            rtol=0,
            atol=REL * scale,
            err_msg=name,
        )
    np.testing.assert_array_equal(mine.stuck[clear], path.stuck[clear])
    np.testing.assert_allclose(mine.pullbacks, path.pullbacks, rtol=1e-12)
    assert mine.mode is mode
    assert mine.period == pytest.approx(path.period, rel=1e-12)


def _check_segments(result, dense: int = 200) -> None:  # type: ignore[no-untyped-def]
    """Every phase of the simulated motion obeys eq. (3) on a grid far finer than the
    simulator's: a sliding phase keeps the sign of its relative velocity, a stuck one its
    rod acceleration within [a0-, a0+]; and the slider's motion is continuous."""
    f = result.friction
    seg = result.segments
    v_scale = float(np.max(np.abs(result.signal.evaluate(np.linspace(0, result.period, 999))[1])))
    long = seg.end - seg.start > 2e-9 * result.period
    fraction = np.linspace(0.0, 1.0, dense)[1:-1]
    inner = seg.start[long, None] + (seg.end - seg.start)[long, None] * fraction[None, :]
    _, v_rod, a_rod = result.signal.evaluate(inner.ravel())
    v_rod, a_rod = v_rod.reshape(inner.shape), a_rod.reshape(inner.shape)
    stuck = seg.stuck[long]
    held = a_rod[stuck]
    assert np.all(held <= f.a0_plus * (1 + 1e-9))
    assert np.all(held >= f.a0_minus * (1 + 1e-9))
    slide = seg.acceleration[long][~stuck, None]
    v_slider = seg.velocity[long][~stuck, None] + slide * (
        inner[~stuck] - seg.start[long][~stuck, None]
    )
    w = np.sign(slide) * (v_rod[~stuck] - v_slider)
    assert np.all(w > -1e-12 * v_scale), "a sliding phase crosses zero relative velocity"
    # continuity from one phase to the next (in the same period, or across a boundary)
    starts = seg.period * result.period + seg.start
    before = result.sample(starts[1:] - 1e-12 * result.period)
    after = result.sample(starts[1:])
    np.testing.assert_allclose(before.slider_velocity, after.slider_velocity, atol=1e-9 * v_scale)


SIGNALS = {
    "fourier-5": lambda m: fourier_signal(
        ideal_signal(m, 25e-6, 2.2 * PAPER[0], *PAPER[2:]), 5, 25e-6
    ),
    "fourier-20": lambda m: fourier_signal(
        ideal_signal(m, 25e-6, 0.7 * PAPER[0], *PAPER[2:]), 20, 25e-6
    ),
    "pullback": lambda m: pullback_signal(m, 25e-6, 0.9 * PAPER[0], 30e-6),
}


@pytest.mark.parametrize("mode", list(Mode))
@pytest.mark.parametrize("name", list(SIGNALS))
def test_no_phase_is_missed(mode: Mode, name: str) -> None:
    result = simulate(SIGNALS[name](mode), PAPER, periods=6)
    _check_segments(result)


@settings(max_examples=25, deadline=None)
@given(
    motor=motors(),
    ratio=st.floats(0.05, 3.0),
    phase=st.floats(-math.pi, math.pi),
    drive=st.floats(0.1, 100.0),
)
def test_no_phase_is_missed_for_two_sines(motor, ratio, phase, drive) -> None:  # type: ignore[no-untyped-def]
    """Two-sine signals whose peak rod acceleration is 0.1 to 100 times a0+."""
    stroke, a0 = float(motor.stroke), float(motor.accelerations().a0_plus)
    frequency = math.sqrt(drive * a0 / stroke) / (2.0 * math.pi)
    signal = two_sine_signal(stroke, frequency, ratio, phase)
    _check_segments(simulate(signal, motor.accelerations(), periods=4))


@pytest.mark.parametrize("mode", list(Mode))
@settings(max_examples=20, deadline=None)
@given(motor=motors(), stick=stick_kappas, slip=slip_kappas, pullback=st.floats(1e-3, 0.3))
def test_the_zero_in_one_division_is_that_of_the_refinement(  # type: ignore[no-untyped-def]
    mode: Mode, motor, stick, slip, pullback
) -> None:
    """On pieces of constant rod acceleration the relative velocity is linear and its zero
    is one division; the general refinement (polynomial start, Newton steps on the closed form)
    must find the same events, for the ideal signal and one with a finite pull-back."""
    acc, a_r, ideal = _setup(motor, mode, stick, slip, "positive")
    finite = pullback_signal(mode, float(motor.stroke), a_r, pullback * ideal.period)
    refined = {"fast": 0, "general": 0}
    for signal in (ideal, finite):
        fast, general = Simulator(signal, acc), Simulator(signal, acc)
        assert fast.parabolic
        general.parabolic = False
        with (
            mock.patch.object(fast, "_root", wraps=fast._root) as fast_root,
            mock.patch.object(general, "_root", wraps=general._root) as general_root,
        ):
            a, b = fast.run(8, repeat=False), general.run(8, repeat=False)
        refined["fast"] += fast_root.call_count
        refined["general"] += general_root.call_count
        # the refinement stops within 1e-15 x_R,max' of the zero (1e-7 of its interval),
        # the division is exact to rounding: both far inside 1e-12
        v_scale, x_scale = fast.v_scale, float(motor.stroke)
        np.testing.assert_allclose(a[2][0], b[2][0], rtol=0, atol=1e-12 * v_scale)
        for name, scale in (
            ("start_velocity", v_scale),
            ("displacement", x_scale),
            ("v_min", v_scale),
            ("v_max", v_scale),
            ("stuck_time", signal.period),
        ):
            np.testing.assert_allclose(
                getattr(a[0], name), getattr(b[0], name), rtol=0, atol=1e-12 * scale, err_msg=name
            )
    # the division does not apply only where x_R'' equals the slider's (w is constant)
    assert refined["fast"] <= refined["general"]


SMOOTH = {
    **{f"{name} {mode}": (name, mode) for name in ("fourier-5", "fourier-20") for mode in Mode},
    "two-sine 1 kHz": (1e3, 0.4, -2.5),
    "two-sine 5 kHz": (5e3, 0.25, -3.0),
    "two-sine 20 kHz": (2e4, 2.0, 1.0),
}


@pytest.mark.parametrize("case", list(SMOOTH))
def test_the_unchecked_newton_step_lands_on_the_zero(
    case: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The quintic start lies so close to most zeros of a smooth signal's relative velocity
    that the first Newton step is taken unchecked: here 1.0 to 1.3 evaluations of the
    signal a zero, the event loop's own included (the cubic start took two); the periods
    are those of Newton steps checked until the relative velocity is at its rounding (or
    a step is below an ulp), within 2e-15 of each figure's scale: the
    rounding of a period's sum of some 20 phases (both agree to 4e-16 here)."""
    spec = SMOOTH[case]
    if isinstance(spec[0], str):
        signal = SIGNALS[spec[0]](spec[1])
    else:
        signal = two_sine_signal(25e-6, *spec)
    simulator = Simulator(signal, PAPER)
    starts = np.linspace(-0.2, 1.0, 7) * 0.1 * simulator.v_scale
    calls = mock.patch.object(
        TrigSignal, "motion_in", autospec=True, side_effect=TrigSignal.motion_in
    )
    with calls as motion, mock.patch.object(simulator, "_root", wraps=simulator._root) as root:
        fast = [simulator.run(1, v, record=False)[0] for v in starts]
    assert root.call_count > len(starts)
    # the event loop evaluates the signal too, where a phase starts between grid points
    assert motion.call_count < 1.5 * root.call_count
    monkeypatch.setattr("calc.simulation.TRUSTED_STEP", -1.0)
    checked = [simulator.run(1, v, record=False)[0] for v in starts]
    v, t = simulator.v_scale, signal.period  # a phase's travel is up to v t
    scales = (v, v * t, v, v, t)
    for a, b in zip(fast, checked, strict=True):
        for name, x, y, scale in zip(a._fields, a, b, scales, strict=True):
            assert abs(float(x[0]) - float(y[0])) <= 2e-15 * scale, name


def test_a_newton_step_below_an_ulp_ends_the_search() -> None:
    """Where x_R'' - a_s is steep, the float nearest a zero of the relative velocity can
    leave |w| above its threshold (1e-15 of the peak rod velocity) while the Newton step
    from it is below half an ulp: t is the zero then. The search bisected the bracket
    instead, to the end of its 60 evaluations of the signal."""
    signal = two_sine_signal(25e-6, 2e4, 2.0, 1.0)
    simulator = Simulator(signal, PAPER)
    j = len(simulator.tau) // 2
    lo, hi = simulator.tau[j], simulator.tau[j + 1]
    slope, middle = 1e8, 0.5 * (lo + hi)  # the ends of a line through the middle
    ends = (-slope * (middle - lo), slope * (hi - middle), slope, slope, 0.0, 0.0)
    calls = mock.patch.object(
        TrigSignal, "motion_in", autospec=True, side_effect=TrigSignal.motion_in
    )
    with calls as motion:
        simulator._root(0.0, 0.0, lo, lo, hi, *ends, 0)
    start = motion.call_args_list[0].args[1]  # the first evaluation: the line's zero
    v_rod, a_rod = signal.motion_in(start, 0)
    # w = 2e-15 v_scale at the start, rising with slope 1e8: its zero 6e-23 before it
    w = 2e-15 * simulator.v_scale
    assert w / slope < 0.5 * math.ulp(start)
    with calls as motion:
        t, _ = simulator._root(v_rod - w, a_rod - slope, start, lo, hi, *ends, 0)
    assert t == start
    assert motion.call_count == 1


def test_parabolic_pieces_need_no_refinement() -> None:
    """Continuous slip-slip at kappa = 4: w reaches zero once a period, in the rod's
    acceleration phase (not in the first from rest, where the rod pulls ahead at once);
    the division finds it, the general refinement is not called."""
    signal = ideal_signal(Mode.CONTINUOUS_SLIP_SLIP, 25e-6, 4 * PAPER[0], *PAPER[2:])
    fast, general = Simulator(signal, PAPER), Simulator(signal, PAPER)
    general.parabolic = False
    with (
        mock.patch.object(fast, "_root", wraps=fast._root) as fast_root,
        mock.patch.object(general, "_root", wraps=general._root) as general_root,
    ):
        fast.run(10, repeat=False)
        general.run(10, repeat=False)
    assert (fast_root.call_count, general_root.call_count) == (0, 9)


def _exact_displacements(signal: PiecewiseSignal, acc: Friction, periods: int) -> list[float]:
    """The slider's travel in each period, in rational arithmetic on the signal's pieces
    (as stored): an independent check of the rounding. Between events every
    acceleration is constant, so each event is a rational function of the pieces. For
    signals without jumps inside the period."""
    a0p, a0m, adp, adm = (Fraction(a) for a in acc)
    pieces = [tuple(Fraction(float(q)) for q in piece) for piece in signal._pieces]
    ends = [piece[0] for piece in pieces[1:]] + [Fraction(signal.period)]

    def cone(a: Fraction) -> int:
        return 0 if a0m <= a <= a0p else (1 if a > a0p else -1)

    v, travels = Fraction(0), []
    for _ in range(periods):
        w = pieces[0][2] - v
        mode, tau, travel = (
            cone(pieces[0][3]) if w == 0 else (1 if w > 0 else -1),
            Fraction(0),
            Fraction(0),
        )
        for (t0, _, v0, a), end in zip(pieces, ends, strict=True):
            while tau < end:
                if mode == 0:
                    if cone(a) != 0:
                        mode = cone(a)
                        continue
                    travel += (v0 + a * ((tau + end) / 2 - t0)) * (end - tau)  # the rod's
                    v, tau = v0 + a * (end - t0), end
                    continue
                a_s = adp if mode > 0 else adm
                # w = v0 + a (t - t0) - v - a_s (t - tau) reaches zero at t_z
                t_z = tau - (v0 + a * (tau - t0) - v) / (a - a_s) if a != a_s else end + 1
                t = t_z if tau < t_z <= end else end
                travel += (v + a_s * (t - tau) / 2) * (t - tau)
                v, tau = v + a_s * (t - tau), t
                if t == t_z:
                    mode = cone(a)
        travels.append(float(travel))
    return travels


@pytest.mark.parametrize("mode", list(Mode))
@settings(max_examples=15, deadline=None)
@given(motor=motors(), stick=stick_kappas, slip=slip_kappas, pullback=st.floats(1e-3, 0.3))
def test_periods_are_exact_to_rounding(mode: Mode, motor, stick, slip, pullback) -> None:  # type: ignore[no-untyped-def]
    """Against rational arithmetic on the same pieces: finite pull-backs (with a rest in
    the discrete modes), whose steep pieces make x_R'(t) sensitive to the rounding of t."""
    acc, a_r, ideal = _setup(motor, mode, stick, slip, "positive")
    rest = 0.0 if mode.continuous else 0.5 * ideal.period
    signal = pullback_signal(mode, float(motor.stroke), a_r, pullback * ideal.period, rest)
    exact = np.array(_exact_displacements(signal, Friction.of(acc), 10))
    ours = Simulator(signal, acc).run(10, repeat=False)[0].displacement
    # a few phases a period, each exact to the rounding of the rod's positions and the
    # slider's steps (1e-16 of the larger of the stroke and the slider's travel, which
    # on a steep incline with little friction is many strokes a period): far inside
    # 1e-14 of it
    scale = max(float(motor.stroke), float(np.max(np.abs(exact))))
    np.testing.assert_allclose(ours, exact, rtol=0, atol=1e-14 * scale)


@pytest.mark.parametrize("excess", [1e-3, 1e-6, 1e-9])
def test_a_break_away_far_shorter_than_the_grid(excess: float) -> None:
    """x_R = A (1 - cos wt) with A w^2 = a0+ (1 + excess): stiction fails only for
    |t| < acos(1/(1 + excess))/w around t = 0 (mod T), 7e-6 T for 1e-9, against a search
    grid of T/16; the slider must break away at the analytic instant."""
    amplitude = 12.5e-6
    omega = math.sqrt(PAPER[0] * (1 + excess) / amplitude)
    signal = TrigSignal(2 * math.pi / omega, amplitude, np.array([-amplitude + 0j]))
    result = simulate(signal, PAPER, periods=2)
    seg = result.segments
    window = math.acos(1.0 / (1.0 + excess)) / omega
    first_stick = int(np.flatnonzero(seg.stuck)[0])
    # the slider sticks after its first slip, then breaks away where a_R passes a0+ again
    breaks = seg.end[first_stick + 2]  # stuck, slides back, stuck again up to here
    assert seg.stuck[first_stick + 2]
    assert breaks == pytest.approx(signal.period - window, abs=1e-12 * signal.period)
    assert not seg.stuck[first_stick + 3]


def test_a_pulse_a_ten_millionth_of_the_period() -> None:
    """A rod at rest kicked by +A then -A for delta each: the slider breaks away, is
    overtaken and slides back, then slides to rest; every phase in closed form."""
    a0p, _, adp, adm = PAPER
    big, delta, t1 = 50.0 * a0p, 2.0**-23, 0.25  # 1.2e-7 s in 1 s, sums exact in binary
    starts = np.array([0.0, t1, t1 + delta, t1 + 2 * delta])
    position = np.array([0.0, 0.0, 0.5 * big * delta**2, big * delta**2])
    signal = PiecewiseSignal(
        1.0,
        starts,
        position,
        np.array([0.0, 0.0, big * delta, 0.0]),
        np.array([0.0, big, -big, 0.0]),
    )
    result = simulate(signal, PAPER, periods=1)
    # the slider: a_d+ until the rod (at -A after its peak) comes back to its velocity
    meet = (big - adp) * delta / (big + adp)  # after the peak
    v_meet = adp * (delta + meet)
    travel = 0.5 * adp * (delta + meet) ** 2
    # then a_d- (the rod decelerates harder than stiction allows) until it stops
    stop = -v_meet / adm
    travel += v_meet * stop + 0.5 * adm * stop**2
    assert result.stats.displacement[0] == pytest.approx(travel, rel=1e-12)
    first = result.segments.period == 0
    sliding = result.segments.start[first & ~result.segments.stuck]
    np.testing.assert_allclose(sliding, [t1, t1 + delta + meet], rtol=1e-12)
    assert result.segments.end[first & ~result.segments.stuck][-1] == pytest.approx(
        t1 + delta + meet + stop, rel=1e-12
    )


@pytest.mark.parametrize("kappa", [1.5, 4.0, 12.0])
def test_converged_is_where_the_closed_form_sequence_is_within_1e_9(kappa: float) -> None:
    mode, (a0p, _, adp, adm) = Mode.CONTINUOUS_SLIP_SLIP, PAPER
    result = simulate(ideal_signal(mode, 25e-6, kappa * a0p, adp, adm), PAPER)
    cycle = continuous_cycle(25e-6, kappa * a0p, adp, adm)
    p = np.arange(1, 5000)
    off = np.abs(mean_velocities(p, cycle, "exact") - cycle.steady_mean)
    expected = int(np.flatnonzero(off > 1e-9 * result.steady.v_max)[-1]) + 2
    assert result.converged_period == expected


def test_a_slow_start_up_is_not_followed_for_ever() -> None:
    """r = 0.991 at kappa = 200: 1e-9 takes 2281 periods, p_0.5 about 80; the periods
    are followed to max(1000, 10 p_q), not to convergence."""
    mode, (a0p, _, adp, adm) = Mode.CONTINUOUS_SLIP_SLIP, PAPER
    result = simulate(ideal_signal(mode, 25e-6, 200 * a0p, adp, adm), PAPER, q=0.5)
    assert result.converged_period is None
    assert 1000 <= result.simulated_periods < 2100
    table = indicators(mode, 25e-6, 200 * a0p, adp, adm, q=0.5)
    assert result.startup_periods() == int(table.startup_periods)
    assert result.velocity == pytest.approx(float(table.velocity), rel=REL)


def test_a_start_up_that_does_not_converge_is_shown_whole() -> None:
    """Not converged after max(1000, 10 p_q) periods (q = 0.5 at kappa = 200): every
    simulated period is shown, p_q among them, as a converged run shows its start-up."""
    mode, (a0p, _, adp, adm) = Mode.CONTINUOUS_SLIP_SLIP, PAPER
    result = simulate(ideal_signal(mode, 25e-6, 200 * a0p, adp, adm), PAPER, q=0.5)
    assert result.converged_period is None
    assert result.shown_periods == result.simulated_periods
    assert (result.startup_periods() or 0) <= result.shown_periods


def test_progress_is_told_after_each_chunk() -> None:
    """Chunks double from 8 to MAX_CHUNK periods, then stay: a start-up of some 1200
    periods (kappa = 1000), followed to 10 p_q, is told of at 8, 24, 56, ..., 2040,
    4088, 6136, ... periods; the last call is the end."""
    from calc.simulation import MAX_CHUNK

    mode, (a0p, _, adp, adm) = Mode.CONTINUOUS_SLIP_SLIP, PAPER
    told: list[tuple[int, float]] = []
    signal = ideal_signal(mode, 25e-6, 1000 * a0p, adp, adm)
    result = simulate(signal, PAPER, progress=lambda *args: told.append(args))
    expected, chunk = [8], 8
    while expected[-1] < result.simulated_periods:
        chunk = min(2 * chunk, MAX_CHUNK)
        expected.append(expected[-1] + chunk)
    assert [count for count, _ in told] == expected
    assert len(expected) > 10  # beyond the doubling
    velocities = result.mean_velocity[np.array(expected) - 1]
    assert [velocity for _, velocity in told] == velocities.tolist()


def test_the_segments_of_every_chunk_are_kept_or_none() -> None:
    """A start-up of 1500 periods is simulated in some ten chunks: their segments are
    those of one run of as many periods; record=False keeps the same figures and no
    segments (what the study needs)."""
    mode, (a0p, _, adp, adm) = Mode.CONTINUOUS_SLIP_SLIP, PAPER
    signal = ideal_signal(mode, 25e-6, 200 * a0p, adp, adm)
    result = simulate(signal, PAPER, q=0.5)
    alone = Simulator(signal, PAPER).run(result.simulated_periods)[1]
    for joined, whole in zip(result.segments, alone, strict=True):
        np.testing.assert_array_equal(joined, whole)
    figures = simulate(signal, PAPER, q=0.5, record=False)
    assert len(figures.segments.start) == 0
    for kept, recorded in zip(figures.stats, result.stats, strict=True):
        np.testing.assert_array_equal(kept, recorded)
    assert figures.steady == result.steady


STARTUPS: dict[str, tuple[Mode | None, float, float, Criterion]] = {
    # p_0.5 about 80 at kappa = 200, where simulate follows the periods to 1000
    "slow": (Mode.CONTINUOUS_SLIP_SLIP, 200.0, 0.5, "paper"),
    "slower": (Mode.CONTINUOUS_SLIP_SLIP, 1000.0, 0.99, "exact"),
    "fourier": (Mode.DISCRETE_STICK_SLIP, 0.5, 0.99, "paper"),
    "no headway": (None, 0.0, 0.99, "paper"),
}


@pytest.mark.parametrize("case", list(STARTUPS))
def test_a_simulation_to_the_start_up_is_the_start_of_the_whole_one(case: str) -> None:
    """simulate_startup stops where the study has what it needs: its periods are the
    first of simulate's, to the bit, with the same steady state and p_q."""
    mode, kappa, q, criterion = STARTUPS[case]
    acc = PAPER
    if mode is None:  # a pure sine on a level rod
        signal: PiecewiseSignal | TrigSignal = TrigSignal(1e-3, 12.5e-6, np.array([-12.5e-6 + 0j]))
        acc = (500.0, -500.0, 400.0, -400.0)
    else:
        signal = ideal_signal(mode, 25e-6, kappa * PAPER[0], *PAPER[2:])
    if case == "fourier":
        signal = fourier_signal(signal, 6, 25e-6)
    whole = simulate(signal, acc, q=q, record=False)
    short = simulate_startup(signal, acc, q=q, criterion=criterion)
    assert short.steady == whole.steady
    p = short.startup_periods(criterion)
    assert p == whole.startup_periods(criterion)
    assert short.simulated_periods <= whole.simulated_periods
    if case.startswith("slow"):
        assert p is not None
        assert p <= short.simulated_periods < whole.simulated_periods
    for part, full in zip(short.stats, whole.stats, strict=True):
        np.testing.assert_array_equal(part, full[: short.simulated_periods])


def test_a_simulation_without_segments_says_it_has_no_trajectory() -> None:
    """record=False keeps no motion to sample: asking for it is an error that says so,
    not an IndexError of numpy's."""
    signal = SIGNALS["fourier-5"](Mode.CONTINUOUS_SLIP_SLIP)
    figures = simulate(signal, PAPER, record=False)
    for ask in (figures.trajectory, lambda: figures.sample([0.0, 0.5 * signal.period])):
        with pytest.raises(ValueError, match="record=False"):
            ask()


def test_repeated_periods_are_copied_exactly() -> None:
    signal = SIGNALS["fourier-5"](Mode.CONTINUOUS_SLIP_SLIP)
    simulator = Simulator(signal, PAPER)
    copied = simulator.run(300)
    computed = simulator.run(300, repeat=False)
    for a, b in zip(copied[0], computed[0], strict=True):
        np.testing.assert_array_equal(a, b)
    np.testing.assert_allclose(copied[1].position, computed[1].position, rtol=1e-12)
    np.testing.assert_array_equal(copied[1].start, computed[1].start)
    assert copied[2][:2] == computed[2][:2]


@pytest.mark.parametrize("mode", list(Mode))
def test_the_fixed_point_is_where_the_periods_go(mode: Mode) -> None:
    signal = SIGNALS["fourier-5"](mode)
    stats = Simulator(signal, PAPER).run(2000, record=False)[0]
    steady = periodic_motion(signal, PAPER)
    assert stats.displacement[-1] == pytest.approx(steady.step, rel=REL)
    assert stats.start_velocity[-1] == pytest.approx(steady.start_velocity, abs=REL * 0.1)


def test_the_period_map_jumps_where_a_stick_begins() -> None:
    """The period map is monotone but can expand, which the README denied: where a
    stick first appears (the fastest two-sine of the paper's motor at 5 kHz) a start
    3.7e-15 m/s faster ends 1.3e-6 m/s faster, the slider sticking to the rod at up to
    a0+ instead of sliding at ad+; the fixed point is that of the motion that sticks."""
    signal = two_sine_signal(25e-6, 2500.0, 0.24948659986712068, -3.024184817741421)
    simulator = Simulator(signal, PAPER)
    stats = simulator.run(190, record=False)[0]
    starts = stats.start_velocity
    before, after = starts[182] - starts[181], starts[183] - starts[182]  # periods 182-184
    assert 0.0 < before < 1e-14 < 1e-6 < after
    assert stats.stuck_time[181] == 0.0 < stats.stuck_time[182]
    assert simulator.period_map(starts[182]) - simulator.period_map(starts[181]) > 1e8 * before
    steady = periodic_motion(signal, PAPER)
    assert steady.stick_fraction > 0.0
    assert steady.start_velocity == pytest.approx(starts[-1], abs=1e-15)


def test_a_finite_pullback_approaches_the_ideal_signal() -> None:
    mode = Mode.DISCRETE_STICK_SLIP
    ideal = simulate(ideal_signal(mode, 25e-6, PAPER[0], *PAPER[2:]), PAPER)
    errors = []
    for pullback in (1e-5, 1e-6, 1e-7):
        dwell = discrete_dwell(mode, 25e-6, PAPER[0], pullback, PAPER)
        result = simulate(pullback_signal(mode, 25e-6, PAPER[0], pullback, dwell), PAPER)
        # the discrete signal rests until the slider stops: each period starts at rest
        assert result.stats.start_velocity[-1] == pytest.approx(0.0, abs=1e-12)
        assert result.steady.v_min == pytest.approx(0.0, abs=1e-12)
        errors.append(abs(result.velocity / ideal.velocity - 1.0))
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 1e-3


def test_a_discrete_dwell_cut_short_leaves_the_slider_moving() -> None:
    mode = Mode.DISCRETE_SLIP_SLIP
    dwell = discrete_dwell(mode, 25e-6, 2 * PAPER[0], 20e-6, PAPER)
    assert dwell > 0
    short = pullback_signal(mode, 25e-6, 2 * PAPER[0], 20e-6, 0.5 * dwell)
    assert Simulator(short, PAPER).run(1)[2][0] > 0.0


# (a0+, a0-, ad+, ad-) of motors/vertical-lift.yaml with F_M = 0.45 N, climbing (stroke
# 30 um): a_d+ = 0.15 * 0.45 N / 6 g - 9.81 m/s^2 is 1/15 of |a_d-|
STEEP_UP = (3.69, -23.31, 1.44, -21.06)


@pytest.mark.parametrize(
    ("mode", "kappa", "pullback"),
    [(Mode.DISCRETE_SLIP_SLIP, 2.5, 1e-3), (Mode.DISCRETE_STICK_SLIP, 1.0, 2e-3)],
)
def test_a_slider_pulled_back_past_rest_is_waited_for(mode: Mode, kappa, pullback) -> None:  # type: ignore[no-untyped-def]
    """A long pull-back leaves the slider moving backwards, which a_d+, not a_d-, stops;
    climbing a slope a_d+ is the smaller, and the rest that was enough for a_d- ended
    before the slider stopped ('does not come to rest')."""
    acc = STEEP_UP
    a_r = kappa * acc[0]
    dwell = discrete_dwell(mode, 30e-6, a_r, pullback, acc)
    draft = pullback_signal(mode, 30e-6, a_r, pullback)
    signal = pullback_signal(mode, 30e-6, a_r, pullback, dwell)
    run = Simulator(signal, acc).run(1)
    # each period ends at rest, and the rest is no longer than that: cut at 0.99 of it,
    # the slider still moves at the period's end (by a_d+ times 1 % of the dwell, 1e-5
    # m/s and more, far above rounding)
    assert run[2][0] == 0.0
    assert dwell > 0.1 * draft.period
    short = pullback_signal(mode, 30e-6, a_r, pullback, 0.99 * dwell)
    assert abs(Simulator(short, acc).run(1)[2][0]) > 1e-6


# (a0+, a0-, ad+, ad-) of motors/vertical-lift.yaml in the negative direction (stroke 30 um)
LIFT_DOWN = (69.81, -50.19, 59.81, -40.19)


@pytest.mark.parametrize(
    ("acc", "stroke", "kappa"),
    [(PAPER, 25e-6, 1e-6), (PAPER, 25e-6, 1e-11), (LIFT_DOWN, 30e-6, 2.7454517811945436e-08)],
)
def test_a_slider_stopped_by_a_rod_at_rest_does_not_creep_back(acc, stroke, kappa) -> None:  # type: ignore[no-untyped-def]
    """Discrete stick-slip at a tiny kappa: the slider slides to rest on the resting rod
    at the period's end, where |a_d^-| times the rounding of a long T (0.6 s at 1e-6, 200 s
    at 1e-11) is 1e-14 m/s and more; its velocity there is the rod's, 0, not a step of
    a_d^- past it (-5.2e-15 m/s, carried into every later period). On the lift, at T = 5.6
    s, the relative velocity at T tested as h_s - c, two numbers of 225 m/s, said the
    slider had not reached the rod yet, and it slid on to -1.5e-15 m/s."""
    mode = Mode.DISCRETE_STICK_SLIP
    signal = ideal_signal(mode, stroke, kappa * acc[0], *acc[2:])
    result = simulate(signal, acc)
    assert np.all(result.stats.v_min == 0.0)
    assert np.all(result.stats.start_velocity == 0.0)
    assert result.steady.v_min == 0.0


@pytest.mark.parametrize(("ad_plus", "kappa"), [(1e-3, 2.5), (1e-7, 3.0)])
def test_a_discrete_slip_slip_slider_starts_every_period_from_rest(
    ad_plus: float, kappa: float
) -> None:
    """Discrete slip-slip with a_d+ far below a_0+ (a slider that can just climb): the
    dwell ends with the slider at rest, or within rounding of it (1e-17 m/s), where the
    rod starts again. Taken for contact but kept, that rounding was carried into the next
    period and grew by as much in every one: v_min 1.1e-17 m/s and v̄∞ 1.6e-11 off eq. (43)
    at a_d+ = 1e-3; at 1e-7, 1.3e-7 off and observed as continuous slip-slip."""
    acc = (10.0, -30.0, ad_plus, -20.0)
    mode = Mode.DISCRETE_SLIP_SLIP
    a_r = kappa * acc[0]
    result = simulate(ideal_signal(mode, 25e-6, a_r, *acc[2:]), acc)
    assert np.all(result.stats.start_velocity == 0.0)
    assert result.steady.v_min == 0.0
    assert result.observed_mode == mode
    # eq. (43), v̄∞ = a_d+ sqrt(x_R,max/(2 a_R)): the few periods simulated round to 1e-15
    assert result.velocity == pytest.approx(ad_plus * math.sqrt(25e-6 / (2 * a_r)), rel=1e-12)


@pytest.mark.parametrize("kappa", [1e-6, 1e-9, 1e-11])
def test_the_slowest_speed_at_a_tiny_kappa_is_exact(kappa: float) -> None:
    """Continuous stick-slip: the slider sticks at v_min = rho V_max, rho = a_R/(a_R - a_d^-)
    (eq. (55)), 2.7e-15 m/s at kappa = 1e-9; taken as a_d^- steps from V_max it is off by
    a_d^- times the rounding of t (5e-8 of it there, 5e-6 at 1e-11), as the rod's a_R t it
    is exact to rounding."""
    a0p, _, adp, adm = PAPER
    a_r = kappa * a0p
    result = simulate(ideal_signal(Mode.CONTINUOUS_STICK_SLIP, 25e-6, a_r, adp, adm), PAPER)
    rho = a_r / (a_r - adm)
    assert result.steady.v_min == pytest.approx(rho * result.steady.v_max, rel=1e-14, abs=0.0)


def test_negative_direction_is_the_mirror_image(paper_motor) -> None:  # type: ignore[no-untyped-def]
    tilted = paper_motor.replace(orientation="20 deg")
    signal = ideal_signal(Mode.CONTINUOUS_STICK_SLIP, 25e-6, 60.0, 50.0, -100.0)
    up = simulate(signal, tilted.accelerations("positive"))
    down = simulate(signal, tilted.accelerations("negative"))
    mirrored = simulate(signal, tilted.replace(orientation="-20 deg").accelerations())
    assert down.velocity == pytest.approx(mirrored.velocity, rel=1e-12)
    assert down.velocity > up.velocity > 0  # downhill is faster, in the frame of travel


def _mirrored(signal: PiecewiseSignal) -> PiecewiseSignal:
    """The signal driving the other way: x_R -> -x_R."""
    return PiecewiseSignal(
        signal.period, signal.starts, -signal.position, -signal.velocity, -signal.acceleration
    )


@pytest.mark.parametrize("mode", list(Mode))
@pytest.mark.parametrize(
    "friction", [PAPER, (60.0, -100.0, 50.0, -90.0)], ids=["level", "inclined"]
)
def test_a_mirrored_signal_moves_the_slider_back(
    mode: Mode, friction: tuple[float, float, float, float]
) -> None:
    """x_R -> -x_R with the friction mirrored (a0+ <-> -a0-, ad+ <-> -ad-) is the same
    motion the other way. At kappa = 1 the continuous stick-slip rod meets the slider at
    exactly a_R = a0+, or mirrored a0-: the bound of sticking itself, reached on either
    side. The two runs take the same steps with the signs changed, so they agree to the
    last bit but for rounding where a sign enters asymmetrically (1e-14: a few ulps over a
    hundred periods)."""
    a0p, a0m, adp, adm = friction
    kappa = 2.0 if mode.slip_slip else 1.0
    signal = ideal_signal(mode, 25e-6, kappa * a0p, adp, adm)
    forward = simulate(signal, friction)
    back = simulate(_mirrored(signal), (-a0m, -a0p, -adm, -adp))
    assert forward.velocity > 0
    assert back.velocity == pytest.approx(-forward.velocity, rel=1e-14)
    assert back.smoothness == pytest.approx(forward.smoothness, rel=1e-14)
    assert back.startup_periods() == forward.startup_periods()
    assert back.steady.stick_fraction == pytest.approx(forward.steady.stick_fraction, abs=1e-14)


def test_a_symmetric_signal_makes_no_headway() -> None:
    signal = TrigSignal(1e-3, 12.5e-6, np.array([-12.5e-6 + 0j]))
    result = simulate(signal, (500.0, -500.0, 400.0, -400.0))
    assert not result.moves
    assert result.velocity == 0.0
    assert result.startup_periods() is None
    assert result.smoothness == 0.0


def test_a_sine_on_a_level_rod_makes_no_headway_whatever_its_rounding() -> None:
    """At 70 kHz the paper motor's slider swings by 0.4 mm/s under a sine of the 25 um
    stroke, whose rod moves at 5.5 m/s: the simulation's v̄∞ of 1.4e-12 m/s, a rounding of
    the rod's speed, was above 1e-9 of the slider's swing, and `inertia simulate` gave it
    as headway with p_0.99 = 1 and a mode observed (the study alone said it gets
    nowhere). By symmetry it makes none; nor does a series of odd harmonics only. On a
    rod inclined at all the same sine drives the slider downhill, as computed."""
    period = 1.0 / 70e3  # the study's N = 1 candidate of discrete slip-slip at 70 kHz
    ideal = ideal_signal(Mode.DISCRETE_SLIP_SLIP, 25e-6, 980000.0000000001, *PAPER[2:])
    sine = fourier_signal(ideal, 1, 25e-6)
    odd = TrigSignal(period, sine.offset, np.array([sine.coefficients[0], 0j, 1e-7]))
    for signal in (sine, odd):
        result = simulate(signal, PAPER)
        assert result.steady.velocity != 0.0  # the rounding, else this tests nothing
        assert not result.moves
        assert (result.velocity, result.step, result.smoothness) == (0.0, 0.0, 0.0)
        assert result.startup_periods() is None
        assert result.observed_mode is None
    tilt = 9.81 * math.sin(math.radians(1e-3))  # downhill, in the positive direction
    inclined = simulate(sine, tuple(a + tilt for a in PAPER))
    assert inclined.moves
    assert inclined.velocity > 1e-6


@pytest.mark.parametrize(
    "accelerations",
    [
        (1.0, -1.0, 2.0, -1.0),  # ad+ > a0+
        (1.0, -1.0, 1.0, -2.0),  # ad- < a0-
        (1.0, -1.0, 0.0, -1.0),  # ad+ = 0
        (1.0, -1.0, 1.0, 0.0),  # ad- = 0
        (1.0, -1.0, math.nan, -1.0),
    ],
)
def test_friction_must_be_ordered(accelerations: tuple[float, ...]) -> None:
    with pytest.raises(ValueError, match="a0\\+ >= ad\\+ > 0 > ad- >= a0-"):
        Friction.of(accelerations)


@pytest.mark.parametrize(
    ("velocity", "v_min", "v_max", "smoothness"),
    [
        (1.0, 0.0, 2.0, 0.5),  # eq. (11): |v̄∞| / (v_max - v_min)
        (-1.0, -2.0, 0.0, 0.5),  # backwards as smooth as forwards
        (1.0, 1.0, 1.0, 0.0),  # no spread (a slider carried along, or at rest): 0, not 1/0
        (0.0, 0.0, 0.0, 0.0),
    ],
)
def test_steady_smoothness(velocity: float, v_min: float, v_max: float, smoothness: float) -> None:
    steady = Steady(0.0, velocity * 1e-3, velocity, v_min, v_max, 0.5)
    assert steady.smoothness == smoothness


def test_friction_may_be_as_great_sliding_as_sticking() -> None:
    """mu_d = mu_0 (the bounds' equalities) is a motor: a0+- = ad+-."""
    assert Friction.of((2.0, -1.0, 2.0, -1.0)) == (2.0, -1.0, 2.0, -1.0)


def test_trajectory_draws_both_sides_of_every_event() -> None:
    result = simulate(ideal_signal(Mode.CONTINUOUS_STICK_SLIP, 25e-6, PAPER[0], *PAPER[2:]), PAPER)
    path = result.trajectory(3, samples_per_period=50)
    assert np.all(np.diff(path.time) > 0)
    assert path.time[-1] < 3 * result.period
    jump = np.searchsorted(path.time, path.pullbacks[0])
    assert path.rod_position[jump - 1] == pytest.approx(25e-6, rel=1e-6)
    assert path.rod_position[jump] == 0.0
    assert len(path.pullbacks) == 3
