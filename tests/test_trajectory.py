"""calc.trajectory: the paper's phase equations against the independent simulation."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from reference_sim import simulate
from strategies import motors, slip_kappas, stick_kappas

from calc.modes import Mode, indicators
from calc.trajectory import ideal_trajectory


@pytest.mark.parametrize("mode", list(Mode))
@settings(max_examples=25, deadline=None)
@given(motor=motors(), stick=stick_kappas, slip=slip_kappas)
def test_phase_equations_follow_the_simulation(mode: Mode, motor, stick, slip) -> None:  # type: ignore[no-untyped-def]
    acc = motor.accelerations()
    a_r = (slip if mode.slip_slip else stick) * float(acc.a0_plus)
    count = 8
    path = ideal_trajectory(mode, motor.stroke, a_r, acc.ad_plus, acc.ad_minus, count)
    periods = simulate(mode, float(motor.stroke), a_r, acc, count)
    # the slider's position at the end of each period, and its velocity extremes
    ends = np.cumsum([p.displacement for p in periods])
    for index, period in enumerate(periods):
        inside = (path.time >= index * path.period) & (path.time < (index + 1) * path.period)
        assert path.slider_velocity[inside].max() == pytest.approx(period.v_max, rel=1e-9)
        assert path.slider_velocity[inside].min() == pytest.approx(
            period.v_min, rel=1e-9, abs=1e-12 * period.v_max
        )
        assert period.duration == pytest.approx(path.period, rel=1e-12)
    # the last sample is a hair before the end of the last period
    assert path.slider_position[-1] == pytest.approx(ends[-1], rel=1e-9)
    ind = indicators(mode, motor.stroke, a_r, acc.ad_plus, acc.ad_minus)
    assert path.period == pytest.approx(float(ind.period), rel=1e-12)


def test_sticking_and_the_rod(paper_motor) -> None:  # type: ignore[no-untyped-def]
    acc = paper_motor.accelerations()
    a0 = float(acc.a0_plus)
    path = ideal_trajectory(Mode.CONTINUOUS_STICK_SLIP, 25e-6, a0, acc.ad_plus, acc.ad_minus, 3)
    stuck = path.stuck
    assert stuck.any()
    assert not stuck.all()
    np.testing.assert_allclose(path.slider_velocity[stuck], path.rod_velocity[stuck], rtol=1e-12)
    assert path.rod_position.max() == pytest.approx(25e-6, rel=1e-6)
    assert np.all(path.rod_position >= 0)
    np.testing.assert_allclose(path.pullbacks, [1, 2, 3] * np.asarray(path.period))
    slipping = ideal_trajectory(
        Mode.CONTINUOUS_SLIP_SLIP, 25e-6, 2 * a0, acc.ad_plus, acc.ad_minus, 3
    )
    assert not slipping.stuck.any()


@pytest.mark.parametrize("mode", list(Mode))
def test_jumps_are_sampled_on_both_sides(mode: Mode, paper_motor) -> None:  # type: ignore[no-untyped-def]
    """The slider's acceleration jumps (at the pull-back, at the catch-up, at the start of
    a period) and the rod's pull-back fall between two samples 1e-12 of a period apart,
    so that a plot draws them vertical, not as a slope over one sample (T/200)."""
    acc = paper_motor.accelerations()
    a_r = (2.0 if mode.slip_slip else 1.0) * float(acc.a0_plus)
    path = ideal_trajectory(mode, 25e-6, a_r, acc.ad_plus, acc.ad_minus, 4)
    gaps = np.diff(path.time) / path.period
    jumps = [
        np.diff(path.slider_acceleration) != 0.0,
        np.diff(path.rod_position) < -0.5 * 25e-6,
    ]
    for jumped in jumps:
        assert jumped.sum() >= 3  # every period has them (the last pull-back may end it)
        assert gaps[jumped].max() <= 2e-12, gaps[jumped].max()


@pytest.mark.parametrize("mode", list(Mode))
def test_each_period_holds_the_samples_asked_for(mode: Mode, paper_motor) -> None:  # type: ignore[no-untyped-def]
    """samples_per_period: each period is sampled at k T/N, k = 0..N-1, besides its phase
    boundaries; and the trajectory names the mode it is of."""
    acc = paper_motor.accelerations()
    a_r = (2.0 if mode.slip_slip else 1.0) * float(acc.a0_plus)
    path = ideal_trajectory(mode, 25e-6, a_r, acc.ad_plus, acc.ad_minus, 3, samples_per_period=50)
    assert path.mode is mode
    for index in range(3):
        grid = index * path.period + np.linspace(0.0, path.period, 51)[:-1]
        # the same float arithmetic as the samples (p T + tau): equal to the bit
        assert np.isin(grid, path.time).all()
    # the rest are the boundaries: at most the pull-back or catch-up and the jumps' sides
    assert len(path.time) <= 3 * (50 + 3)
