r"""Start-up of the continuous modes: the period-by-period velocity sequences and p_q.

In both continuous modes a period after the first begins with the pull-back: the rod is
at rest at x_R = 0 and starts again with a_R, the slider arrives with the peak velocity
V_{p-1} of the previous period and slides back on the rod with a_d^- until the rod has
caught up, after

.. math:: \Delta t_{2,p} = V_{p-1} / (a_R - a_d^-)                  \qquad (51)

at the trough velocity

.. math:: v_{S,\min,p} = \rho\, V_{p-1}, \qquad \rho = a_R / (a_R - a_d^-).  \qquad (52)

For the rest of the period the slider is accelerated with a constant a_S: the rod
acceleration a_R itself when it sticks (continuous stick-slip, kappa <= 1), the sliding
acceleration a_d^+ when it slips (continuous slip-slip, kappa > 1).  It reaches

.. math::
    V_p = \rho V_{p-1} + a_S (\Delta t_1 - \Delta t_{2,p}) = r V_{p-1} + u,
    \qquad r = \frac{a_R - a_S}{a_R - a_d^-}, \quad u = a_S \Delta t_1,       \qquad (55, 56)

which also holds for the first period with V_0 = 0.  Since a_R >= a_S > 0 > a_d^-,
0 <= r < 1 and the recurrence is geometric with the closed solution

.. math:: V_p = V_\infty (1 - r^p), \qquad V_\infty = u / (1 - r).

Continuous stick-slip is the special case r = 0: the slider sticks again and every
period after the first is the steady one.  Criterion (60) takes the mean of period p as
(V_p + v_min,p)/2, which falls short of its limit v̄∞ = V∞ (1 + rho)/2 by the fraction

.. math:: \delta_p = r^{p-1} (r + \rho) / (1 + \rho),

so p_q = 1 + ceil(ln((1 - q)/\delta_1) / ln r) periods, or 1 when delta_1 <= 1 - q.

The exact mean, the displacement of the period over T = Delta t_1, integrates the two
linear pieces of the velocity.  With s = V_{p-1} and k = 1 / ((a_R - a_d^-) Delta t_1)
it is

.. math:: \bar v_p = \tfrac12 \left[(1 - r) k s^2 + 2 r s + u\right],

increasing in s and never above criterion (60)'s value (they differ by
(1 - r) k s (V∞ - s) / 2).  With s = V∞ (1 - \varepsilon), \varepsilon = r^{p-1}, it
falls short of v̄∞ by

.. math:: \bar v_\infty - \bar v_p = V_\infty \varepsilon (\rho - (\rho - r) \varepsilon / 2),

increasing in \varepsilon on [0, 1]; p_q follows from the root \varepsilon^* where this
shortfall is (1 - q) v̄∞, and r^{p-1} <= \varepsilon^*.  Taken as a shortfall rather than
as the mean against q v̄∞, it holds its digits for q within rounding of 1, where the
mean itself never reaches q v̄∞ in double precision.

Both closed forms are checked against the iterated sequences in the tests.

For large kappa r comes close to 1 and r^p, 1 - r^p and ln r lose their digits when
taken from r itself (at kappa = 10^8 p_q was one period off, at 10^16 it was 3 instead of
2.5·10^16). They are taken from 1 - r = (a_S - a_d^-)/(a_R - a_d^-) instead, which is
free of cancellation: ln r = log1p(-(1 - r)), r^p = exp(p ln r), 1 - r^p = -expm1(p ln r).
"""

from __future__ import annotations

from typing import Literal, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]
Criterion = Literal["paper", "exact"]
CRITERIA: tuple[Criterion, ...] = ("paper", "exact")


class ContinuousCycle(NamedTuple):
    """Constants of the start-up recurrence of a continuous mode (module docstring)."""

    acceleration_time: FloatArray
    """Delta t_1 = T [s], eq. (13)."""
    first_peak: FloatArray
    """u = a_S Delta t_1, the peak slider velocity of the first period [m/s]."""
    ratio: FloatArray
    """r = (a_R - a_S)/(a_R - a_d^-), with V_p = r V_{p-1} + u [-]."""
    trough_ratio: FloatArray
    """rho = a_R/(a_R - a_d^-), with v_min,p = rho V_{p-1} [-]."""
    peak_limit: FloatArray
    """V_inf = u/(1 - r), the steady-state peak velocity [m/s]."""
    ratio_complement: FloatArray
    """1 - r = (a_S - a_d^-)/(a_R - a_d^-), free of cancellation [-]."""
    rise_ratio: FloatArray
    """rho - r = a_S/(a_R - a_d^-), free of cancellation [-]."""

    @property
    def steady_mean(self) -> FloatArray:
        """v̄∞ = V_inf (1 + rho)/2 [m/s]; equals eq. (29) or eq. (57)."""
        return 0.5 * self.peak_limit * (1.0 + self.trough_ratio)


def continuous_cycle(
    stroke: ArrayLike,
    rod_acceleration: ArrayLike,
    slider_acceleration: ArrayLike,
    ad_minus: ArrayLike,
) -> ContinuousCycle:
    """Constants of the start-up recurrence of a continuous mode.

    Parameters
    ----------
    stroke : array_like
        Rod stroke x_R,max [m].
    rod_acceleration : array_like
        Rod acceleration a_R = kappa a_0^+ [m/s^2].
    slider_acceleration : array_like
        Slider acceleration a_S once the rod has caught up [m/s^2]: a_R in continuous
        stick-slip, a_d^+ in continuous slip-slip.
    ad_minus : array_like
        Sliding acceleration a_d^- [m/s^2], negative.

    Returns
    -------
    ContinuousCycle

    Examples
    --------
    The paper's motor at kappa = 2 (a0+ = 1.1 ad+, ad- = -ad+): r = 1.2/3.2, rho = 2.2/3.2.

    >>> cycle = continuous_cycle(25e-6, 2.2 * 112.716, 112.716, -112.716)
    >>> round(float(cycle.ratio), 12), round(float(cycle.trough_ratio), 12)
    (0.375, 0.6875)
    """
    x = np.asarray(stroke, dtype=float)
    a_r = np.asarray(rod_acceleration, dtype=float)
    a_s = np.asarray(slider_acceleration, dtype=float)
    ad_m = np.asarray(ad_minus, dtype=float)
    catch_up = a_r - ad_m
    dt1 = np.sqrt(2.0 * x / a_r)  # eq. (13)
    u = a_s * dt1  # eq. (47)
    return ContinuousCycle(
        acceleration_time=dt1,
        first_peak=u,
        ratio=(a_r - a_s) / catch_up,
        trough_ratio=a_r / catch_up,  # eq. (52)
        peak_limit=u * catch_up / (a_s - ad_m),  # u/(1 - r)
        ratio_complement=(a_s - ad_m) / catch_up,
        rise_ratio=a_s / catch_up,
    )


def _powers(cycle: ContinuousCycle, periods: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """(r^p, 1 - r^p), to full precision also where r is close to 1 (module docstring)."""
    p = np.asarray(periods, dtype=float)
    r, complement = cycle.ratio, cycle.ratio_complement
    near_one = complement < 0.5  # there r itself holds fewer digits than 1 - r
    with np.errstate(divide="ignore", invalid="ignore", under="ignore"):
        exponent = np.where(near_one, p * np.log1p(-np.where(near_one, complement, 0.0)), 0.0)
        power = np.where(near_one, np.exp(exponent), r**p)
        rest = np.where(near_one, -np.expm1(exponent), 1.0 - r**p)
    return power, rest


def _log_ratio(cycle: ContinuousCycle) -> FloatArray:
    """ln r, from 1 - r (-inf where r = 0)."""
    with np.errstate(divide="ignore"):
        return np.asarray(np.log1p(-cycle.ratio_complement), dtype=float)


def peak_velocities(periods: ArrayLike, cycle: ContinuousCycle) -> FloatArray:
    """Closed form of the peak slider velocity V_p = v_S,max,p at the end of period p.

    .. math:: V_p = V_\\infty (1 - r^p)

    Parameters
    ----------
    periods : array_like
        Period numbers p >= 0 (V_0 = 0: the motor starts from rest).
    cycle : ContinuousCycle

    Returns
    -------
    numpy.ndarray
        V_p [m/s].
    """
    peaks: FloatArray = cycle.peak_limit * _powers(cycle, periods)[1]
    return peaks


def trough_velocities(periods: ArrayLike, cycle: ContinuousCycle) -> FloatArray:
    """Closed form of the trough slider velocity v_S,min,p of period p >= 1 [m/s]."""
    return cycle.trough_ratio * peak_velocities(np.asarray(periods) - 1, cycle)


def velocity_sequences(
    count: int,
    stroke: ArrayLike,
    rod_acceleration: ArrayLike,
    slider_acceleration: ArrayLike,
    ad_minus: ArrayLike,
) -> tuple[FloatArray, FloatArray]:
    """Trough and peak slider velocities of periods 1..count, iterated as in the paper.

    Eqs. (55)-(56) with the catch-up time of eq. (51): a period by period iteration,
    independent of the closed form of :func:`peak_velocities`.

    Parameters
    ----------
    count : int
        Number of periods.
    stroke, rod_acceleration, slider_acceleration, ad_minus : array_like
        As for :func:`continuous_cycle`.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        v_S,min,p and v_S,max,p [m/s], each of shape ``(count, *broadcast shape)``.
    """
    x, a_r, a_s, ad_m = np.broadcast_arrays(
        *(
            np.asarray(v, dtype=float)
            for v in (stroke, rod_acceleration, slider_acceleration, ad_minus)
        )
    )
    dt1 = np.sqrt(2.0 * x / a_r)  # eq. (46)
    v_min = np.empty((count, *x.shape))
    v_max = np.empty((count, *x.shape))
    v_min[0] = 0.0  # eq. (55), p = 1: start from rest
    v_max[0] = a_s * dt1  # eq. (47)
    for i in range(1, count):
        dt2 = v_max[i - 1] / (a_r - ad_m)  # eq. (51)
        v_min[i] = v_max[i - 1] + ad_m * dt2  # eq. (55)
        v_max[i] = v_min[i] + a_s * (dt1 - dt2)  # eq. (56)
    return v_min, v_max


def mean_velocities(
    periods: ArrayLike, cycle: ContinuousCycle, criterion: Criterion = "paper"
) -> FloatArray:
    """Mean slider velocity of period p >= 1 during start-up.

    Parameters
    ----------
    periods : array_like
        Period numbers p >= 1.
    cycle : ContinuousCycle
    criterion : {"paper", "exact"}
        ``"paper"``: (v_S,max,p + v_S,min,p)/2 as in criterion (60) of [1];
        ``"exact"``: displacement in the period divided by T.

    Returns
    -------
    numpy.ndarray
        Mean velocity of period p [m/s].
    """
    p = np.asarray(periods)
    previous = peak_velocities(p - 1, cycle)
    if criterion == "paper":
        return 0.5 * (peak_velocities(p, cycle) + cycle.trough_ratio * previous)  # eq. (60)
    r, u = cycle.ratio, cycle.first_peak
    return 0.5 * (_exact_mean_curvature(cycle) * previous**2 + 2.0 * r * previous + u)


def _exact_mean_curvature(cycle: ContinuousCycle) -> FloatArray:
    """(1 - r) k of the exact mean, with k = 1/((a_R - a_d^-) Delta t_1) = (rho - r)/u."""
    return cycle.rise_ratio / cycle.peak_limit


def periods_to_reach(
    q: ArrayLike,
    first_deficit: ArrayLike,
    ratio: ArrayLike,
    cycle: ContinuousCycle | None = None,
) -> IntArray:
    """First period p whose relative velocity deficit delta_1 r^(p-1) is at most 1 - q.

    Parameters
    ----------
    q : array_like
        Threshold fraction of the steady-state velocity, 0 < q < 1.
    first_deficit : array_like
        delta_1 = 1 - v̄_1/v̄∞, the relative deficit of the first period.
    ratio : array_like
        Ratio r of successive deficits, 0 <= r < 1 (0: steady from the second period).
    cycle : ContinuousCycle, optional
        The cycle r is the ratio of; its powers are then taken from 1 - r, to full
        precision where r is close to 1.

    Returns
    -------
    numpy.ndarray of int
        p_q >= 1.
    """
    slack = 1.0 - np.asarray(q, dtype=float)
    d1 = np.asarray(first_deficit, dtype=float)
    r = np.asarray(ratio, dtype=float)

    def power(n: FloatArray) -> FloatArray:
        return _powers(cycle, n)[0] if cycle is not None else np.asarray(r**n, dtype=float)

    with np.errstate(divide="ignore", invalid="ignore", under="ignore"):
        log_r = _log_ratio(cycle) if cycle is not None else np.log(r)
        more = np.ceil(np.log(slack / d1) / log_r)
        # where d1 <= slack (nan in `more` only there) the first period suffices
        guess = np.where(d1 <= slack, 1.0, 1.0 + np.maximum(1.0, more))
        # The logarithms can land one period off where the criterion is met to rounding;
        # the deficit itself, evaluated at the guess and its neighbour, decides.
        if_earlier = d1 * power(np.maximum(guess - 2, 0)) <= slack
        if_now = d1 * power(guess - 1) <= slack
    p = np.where((guess > 1) & if_earlier, guess - 1, np.where(if_now, guess, guess + 1))
    return p.astype(np.int64)


def startup_periods(
    q: ArrayLike, cycle: ContinuousCycle, criterion: Criterion = "paper"
) -> IntArray:
    """Start-up periods p_q of a continuous mode: the first period with v̄_p >= q v̄∞.

    Section 3.2 of [1], with the mean of criterion (60) (``"paper"``) or the exact mean
    displacement over the period (``"exact"``); closed forms derived in the module
    docstring.

    Parameters
    ----------
    q : array_like
        Threshold fraction of the steady-state velocity, 0 < q < 1.
    cycle : ContinuousCycle
    criterion : {"paper", "exact"}

    Returns
    -------
    numpy.ndarray of int
        p_q >= 1.

    Examples
    --------
    >>> cycle = continuous_cycle(25e-6, 2.2 * 112.716, 112.716, -112.716)
    >>> int(startup_periods(0.99, cycle)), int(startup_periods(0.99, cycle, "exact"))
    (6, 6)
    """
    r, rho = cycle.ratio, cycle.trough_ratio
    if criterion == "paper":
        return periods_to_reach(q, (r + rho) / (1.0 + rho), r, cycle)
    # The shortfall of period p over V∞ is f(eps) = eps (rho - (rho - r) eps / 2) with
    # eps = r^(p-1) (module docstring); it may be at most (1 - q)(1 + rho)/2.
    slack = 0.5 * (1.0 - np.asarray(q, dtype=float)) * (1.0 + rho)
    rise = cycle.rise_ratio  # rho - r, free of cancellation

    def within(eps: FloatArray) -> NDArray[np.bool_]:
        return np.asarray(eps * (rho - 0.5 * rise * eps) <= slack)

    with np.errstate(divide="ignore", invalid="ignore", under="ignore"):
        # the smaller root of (rho - r)/2 eps^2 - rho eps + slack = 0, cancellation-free
        root = 2.0 * slack / (rho + np.sqrt(np.maximum(rho**2 - 2.0 * rise * slack, 0.0)))
        more = np.ceil(np.log(root) / _log_ratio(cycle))
        first = within(np.ones_like(rho))  # eps = 1: the first period, from rest
        guess = np.where(first, 1.0, 1.0 + np.maximum(1.0, more))
        # as in periods_to_reach, the shortfall at the guess and its neighbour decides
        if_earlier = within(_powers(cycle, np.maximum(guess - 2, 0))[0])
        if_now = within(_powers(cycle, guess - 1)[0])
    p = np.where((guess > 1) & if_earlier, guess - 1, np.where(if_now, guess, guess + 1))
    return p.astype(np.int64)
