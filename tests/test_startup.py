"""calc.startup: the derived closed forms of the start-up against the paper's sequences."""

from __future__ import annotations

import numpy as np
import pytest

from calc.startup import (
    continuous_cycle,
    mean_velocities,
    peak_velocities,
    periods_to_reach,
    startup_periods,
    trough_velocities,
    velocity_sequences,
)

RNG = np.random.default_rng(20130101)
COUNT = 5000  # random motors and kappas
PERIODS = 400


def _random_continuous_motors(slip: bool) -> tuple[np.ndarray, ...]:
    """Strokes, rod and slider accelerations and ad- of random continuous-mode motors."""
    stroke = 10 ** RNG.uniform(-7, -3, COUNT)
    sliding = 10 ** RNG.uniform(0, 4, COUNT)  # mu_d F_c / m_S
    incline = RNG.uniform(-0.95, 0.95, COUNT) * sliding  # -g sin(gamma), keeping ad+ > 0 > ad-
    ad_plus, ad_minus = incline + sliding, incline - sliding
    a0_plus = incline + sliding * RNG.uniform(1.0, 2.0, COUNT)
    kappa = RNG.uniform(1.0 + 1e-9, 12.0, COUNT) if slip else RNG.uniform(1e-3, 1.0, COUNT)
    rod = kappa * a0_plus
    slider = ad_plus if slip else rod
    return stroke, rod, slider, ad_minus, ad_plus


@pytest.mark.parametrize("slip", [True, False], ids=["slip-slip", "stick-slip"])
def test_closed_form_equals_sequences_55_56(slip: bool) -> None:
    stroke, rod, slider, ad_minus, _ = _random_continuous_motors(slip)
    v_min, v_max = velocity_sequences(PERIODS, stroke, rod, slider, ad_minus)
    cycle = continuous_cycle(stroke, rod, slider, ad_minus)
    p = np.arange(1, PERIODS + 1)[:, None]
    # PERIODS steps of the recurrence each round once: a few hundred ulp at most
    np.testing.assert_allclose(peak_velocities(p, cycle), v_max, rtol=1e-12, atol=0)
    np.testing.assert_allclose(trough_velocities(p, cycle), v_min, rtol=1e-12, atol=1e-300)
    # and the limit is the steady state of table 2 (eq. 29 or eq. 57)
    v_inf = 0.5 * (v_max[-1] + v_min[-1])
    converged = cycle.ratio**PERIODS < 1e-14
    np.testing.assert_allclose(cycle.steady_mean[converged], v_inf[converged], rtol=1e-12)


def test_the_shortfall_of_the_mean_is_that_of_the_readme() -> None:
    """The README: in continuous slip-slip the mean of criterion (60) falls short of v̄∞
    by r^(p-1)·(2a_R - a_d+)/(2a_R - a_d-), r = (a_R - a_d+)/(a_R - a_d-)."""
    stroke, rod, slider, ad_minus, ad_plus = _random_continuous_motors(True)
    v_min, v_max = velocity_sequences(PERIODS, stroke, rod, slider, ad_minus)
    steady = continuous_cycle(stroke, rod, slider, ad_minus).steady_mean
    p = np.arange(1, PERIODS + 1)[:, None]
    r = (rod - ad_plus) / (rod - ad_minus)
    fraction = r ** (p - 1) * (2 * rod - ad_plus) / (2 * rod - ad_minus)
    shortfall = steady - 0.5 * (v_min + v_max)
    # the sequences round at each of PERIODS steps: a few hundred ulp of v̄∞ at most
    np.testing.assert_allclose(shortfall / steady, fraction, rtol=0, atol=1e-12)


@pytest.mark.parametrize("q", [0.5, 0.9, 0.99, 0.999])
@pytest.mark.parametrize("slip", [True, False], ids=["slip-slip", "stick-slip"])
def test_startup_periods_equal_a_scan_of_the_sequences(slip: bool, q: float) -> None:
    stroke, rod, slider, ad_minus, _ = _random_continuous_motors(slip)
    cycle = continuous_cycle(stroke, rod, slider, ad_minus)
    v_min, v_max = velocity_sequences(PERIODS * 4, stroke, rod, slider, ad_minus)
    target = q * cycle.steady_mean
    reached = 0.5 * (v_min + v_max) >= target  # criterion (60)
    scanned = np.argmax(reached, axis=0) + 1
    found = reached.any(axis=0)
    closed = startup_periods(q, cycle)
    # where the mean of some period lies within 1e-12 of q v̄∞ the rounding of either
    # side decides; such ties do not occur in random motors (the test says so)
    assert found.mean() > 0.99
    assert np.array_equal(closed[found], scanned[found])


def test_exact_criterion_equals_integrated_displacement() -> None:
    stroke, rod, slider, ad_minus, _ = _random_continuous_motors(True)
    cycle = continuous_cycle(stroke, rod, slider, ad_minus)
    dt1 = cycle.acceleration_time
    v_min, v_max = velocity_sequences(60, stroke, rod, slider, ad_minus)
    v_prev = np.vstack([np.zeros_like(v_max[:1]), v_max[:-1]])
    dt2 = v_prev / (rod - ad_minus)  # eq. (51)
    # area under the two linear pieces of the velocity, over T
    integrated = (0.5 * (v_prev + v_min) * dt2 + 0.5 * (v_min + v_max) * (dt1 - dt2)) / dt1
    np.testing.assert_allclose(
        mean_velocities(np.arange(1, 61)[:, None], cycle, "exact"), integrated, rtol=1e-11
    )
    exact_p = startup_periods(0.99, cycle, "exact")
    reached = integrated >= 0.99 * cycle.steady_mean
    has = reached.any(axis=0)
    assert np.array_equal(exact_p[has], (np.argmax(reached, axis=0) + 1)[has])
    paper_p = startup_periods(0.99, cycle, "paper")
    assert np.all(exact_p >= paper_p)
    assert np.all(exact_p <= paper_p + 1)
    assert np.any(exact_p > paper_p), "the criteria should differ for some motors"


def test_periods_to_reach_edges() -> None:
    assert periods_to_reach(0.99, 0.0, 0.0) == 1  # discrete: steady from the start
    assert periods_to_reach(0.99, 0.5, 0.0) == 2  # continuous stick-slip
    deficits = 0.5 * 0.5 ** np.arange(7)  # periods 1..7
    assert deficits[6] <= 0.01 < deficits[5]
    assert periods_to_reach(0.99, 0.5, 0.5) == 7
    # arrays broadcast, and exact boundary cases land on the right side
    assert periods_to_reach([0.5, 0.75], 0.5, 0.5).tolist() == [1, 2]


@pytest.mark.parametrize("kappa", [1e3, 1e6, 1e8, 1e10, 1e12, 1e14])
@pytest.mark.parametrize("criterion", ["paper", "exact"])
def test_large_kappa_start_up_to_the_period(kappa: float, criterion: str) -> None:
    """p_q of continuous slip-slip where r is within 1e-14 of 1, against the same
    closed forms in 60-digit decimal arithmetic; taken from r in double precision it
    was one period off at kappa = 1e8 and 3 instead of 2.5e16 at 1e16."""
    import math
    from decimal import Decimal, getcontext

    from calc.accelerations import characteristic_accelerations
    from calc.modes import continuous_slip_slip

    getcontext().prec = 60
    acc = characteristic_accelerations(1.4e-3, 0.986266, 0.176, 0.16, 9.81, 0.0)
    a_r = kappa * acc.a0_plus
    stroke = 25e-6
    p = int(continuous_slip_slip(stroke, a_r, acc.ad_plus, acc.ad_minus, 0.99, criterion)
            .startup_periods)  # fmt: skip
    ar, a_s, ad_m = (Decimal(float(v)) for v in (a_r, acc.ad_plus, acc.ad_minus))
    r, rho = (ar - a_s) / (ar - ad_m), ar / (ar - ad_m)
    u = a_s * (2 * Decimal(stroke) / ar).sqrt()  # the double the code is given
    v_peak = u / (1 - r)
    target = Decimal("0.99") * v_peak * (1 + rho) / 2

    def mean(n: int) -> Decimal:  # of period n, by the criterion
        previous = v_peak * (1 - r ** (n - 1))
        if criterion == "paper":
            return (v_peak * (1 - r**n) + rho * previous) / 2
        return ((rho - r) / v_peak * previous**2 + 2 * r * previous + u) / 2

    # the first n with mean(n) >= target, from a guess by logarithms checked both ways
    deficit = 1 - Decimal("0.99")
    guess = 1 + math.ceil((deficit * (1 + rho) / (r + rho)).ln() / r.ln())
    expected = next(n for n in range(max(guess - 3, 1), guess + 4) if mean(n) >= target)
    assert mean(expected - 1) < target or expected == 1
    assert p == expected


@pytest.mark.parametrize("kappa", [0.03, 0.5, 0.95, 1.0, 1.5, 2.0, 4.0, 8.0])
@pytest.mark.parametrize("criterion", ["paper", "exact"])
def test_q_within_rounding_of_one(kappa: float, criterion: str) -> None:
    """p_q for the largest q below 1, against the means in 60-digit decimal arithmetic.
    Compared as means in double precision, the exact criterion was rounding there: p_q
    was -2**63 (a nan cast to an integer) for continuous stick-slip at kappa = 0.95 and
    continuous slip-slip at kappa = 8, and one period short (80, not 81) at kappa = 4."""
    from decimal import Decimal, getcontext

    from calc.accelerations import characteristic_accelerations
    from calc.modes import continuous_slip_slip, continuous_stick_slip

    getcontext().prec = 60
    acc = characteristic_accelerations(1.4e-3, 0.986266, 0.176, 0.16, 9.81, 0.0)
    a_r, stroke, q = kappa * acc.a0_plus, 25e-6, np.nextafter(1.0, 0.0)
    slip = kappa > 1.0
    function = continuous_slip_slip if slip else continuous_stick_slip
    p = int(function(stroke, a_r, acc.ad_plus, acc.ad_minus, q, criterion).startup_periods)
    ar, ad_m = Decimal(float(a_r)), Decimal(float(acc.ad_minus))
    a_s = Decimal(float(acc.ad_plus)) if slip else ar
    r, rho = (ar - a_s) / (ar - ad_m), ar / (ar - ad_m)
    u = a_s * (2 * Decimal(stroke) / ar).sqrt()
    v_peak = u * (ar - ad_m) / (a_s - ad_m)
    target = Decimal(float(q)) * v_peak * (1 + rho) / 2

    def peak(n: int) -> Decimal:
        return v_peak * (1 - r**n) if n else Decimal(0)

    def mean(n: int) -> Decimal:
        if criterion == "paper":
            return (peak(n) + rho * peak(n - 1)) / 2
        return ((rho - r) / v_peak * peak(n - 1) ** 2 + 2 * r * peak(n - 1) + u) / 2

    expected = next(n for n in range(1, 10_000) if mean(n) >= target)
    assert p == expected


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["modes", "--slip-kappa", "1e13"], "--slip-kappa: 1e13 is out of range; slip-slip "
         "modes need 1 < kappa <= 1e12"),
        (["sweep", "--kappa", "1:1e13:5"], "--kappa: '1:1e13:5': STOP '1e13' is out of "
         "range; kappa must be at most 1e12"),
        (["sweep", "--kappa", "1e-13:1:5"], "--kappa: '1e-13:1:5': START '1e-13' is out of "
         "range; kappa must be more than 1e-12"),
    ],
)  # fmt: skip
def test_kappa_beyond_exact_start_up_is_refused(args: list[str], message: str) -> None:
    from conftest import PAPER_MOTOR
    from typer.testing import CliRunner

    from calc.cli import app

    result = CliRunner().invoke(app, [args[0], str(PAPER_MOTOR), *args[1:]])
    assert result.exit_code == 2
    assert message in result.stderr


@pytest.mark.parametrize("slip", [True, False], ids=["slip-slip", "stick-slip"])
def test_the_mean_of_criterion_60_is_that_of_the_sequences(slip: bool) -> None:
    """mean_velocities(..., "paper") is (v_S,max,p + v_S,min,p)/2 of eqs. (55)-(56)."""
    stroke, rod, slider, ad_minus, _ = _random_continuous_motors(slip)
    v_min, v_max = velocity_sequences(PERIODS, stroke, rod, slider, ad_minus)
    cycle = continuous_cycle(stroke, rod, slider, ad_minus)
    p = np.arange(1, PERIODS + 1)[:, None]
    # as test_closed_form_equals_sequences_55_56: a few hundred ulp at most
    np.testing.assert_allclose(
        mean_velocities(p, cycle, "paper"), 0.5 * (v_min + v_max), rtol=1e-12, atol=0
    )


@pytest.mark.parametrize("kappa", [1e3, 1e6, 1e8, 1e10, 1e12])
def test_peak_velocities_keep_their_digits_where_r_is_close_to_1(kappa: float) -> None:
    """V_p = V∞ (1 - r^p) for the first periods of continuous slip-slip at a large kappa,
    against the iterated eqs. (51), (55), (56). There the iteration is free of
    cancellation (v_min = V a_R/(a_R - a_d^-), and Delta t_2 << Delta t_1), so 50 steps
    round to 50 ulp at most: 1e-13. 1 - r^p taken as 1 - exp(p ln r) rather than
    -expm1(p ln r) is off by 1e-11 at kappa = 1e6 and 2e-5 at 1e12."""
    from calc.accelerations import characteristic_accelerations

    acc = characteristic_accelerations(1.4e-3, 0.986266, 0.176, 0.16, 9.81, 0.0)  # table 1
    args = (25e-6, kappa * float(acc.a0_plus), float(acc.ad_plus), float(acc.ad_minus))
    v_min, v_max = velocity_sequences(50, *args)
    cycle = continuous_cycle(*args)
    p = np.arange(1, 51)
    np.testing.assert_allclose(peak_velocities(p, cycle), v_max, rtol=1e-13, atol=0)
    np.testing.assert_allclose(trough_velocities(p, cycle), v_min, rtol=1e-13, atol=0)
    assert float(peak_velocities(1, cycle)) == pytest.approx(float(cycle.first_peak), rel=1e-15)


def test_periods_to_reach_at_exact_ties_and_an_ulp_either_side() -> None:
    """p_q where the deficit delta_1 r^(p-1) of some period is exactly 1 - q, and where
    q is one ulp either side of that. With r and delta_1 dyadic (r = k/2^m, delta_1 =
    1/2 or 1/4) every power, product and 1 - q is exact in double precision, so the
    expected period, the first with delta_1 r^(p-1) <= 1 - q in exact arithmetic, is
    what the code must give. The logarithms guess a period too many at many of the ties,
    and the deficit at the guess and the period before it decides (the test says that
    this happens)."""
    import math
    from fractions import Fraction

    over = 0
    for k, m in [(1, 1), (1, 3), (3, 2), (5, 3), (7, 3), (9, 4), (15, 4)]:
        r = Fraction(k, 2**m)
        for d1 in (Fraction(1, 2), Fraction(1, 4)):
            for n in range(1, 40):
                if (d1 * r**n).denominator > 2**52 or k**n > 2**53:
                    break
                tie = float(1 - d1 * r**n)
                assert Fraction(tie) == 1 - d1 * r**n  # the tie itself, exactly
                for q in (math.nextafter(tie, 0.0), tie, math.nextafter(tie, 1.0)):
                    slack = Fraction(1.0 - q)  # exact: q >= 1/2
                    expected = next(p for p in range(1, 200) if d1 * r ** (p - 1) <= slack)
                    got = int(periods_to_reach(q, float(d1), float(r)))
                    assert got == expected, (k, m, d1, n, q)
                    more = math.ceil(math.log((1.0 - q) / float(d1)) / math.log(float(r)))
                    guess = 1 + max(1, more)
                    over += guess > expected
    assert over > 0
