r"""Motion of rod and slider over time in the four ideal modes: the phase equations of
section 4 of [1], the curves of its figures 6-9.

Every period starts with the acceleration phase, x_R = a_R tau^2/2 over
Delta t_1 = sqrt(2 x_R,max/a_R) (eqs. 12, 23, 33, 50), and ends with the pull-back, an
instantaneous jump of the rod to x_R = 0 (its velocity and acceleration are infinite
there; :attr:`Trajectory.pullbacks` lists the instants). In the discrete modes the rod
then rests while the slider slides to a stop (eqs. 15-17, 38-40); in the continuous modes
the next period starts at once, and the slider slides back until the rod has caught up
after Delta t_2,p = V_{p-1}/(a_R - a_d^-) (eqs. 24, 51), then sticks (stick-slip) or is
accelerated with a_d^+ (slip-slip) (eqs. 26, 53). V_p is the closed form of
:mod:`calc.startup`.

References
----------
.. [1] M. Hunstig, T. Hemsel, W. Sextro, "Stick-slip and slip-slip operation of
   piezoelectric inertia drives - Part I: Ideal excitation", Sensors and Actuators A.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from calc.modes import Mode
from calc.startup import continuous_cycle, peak_velocities

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Trajectory:
    """Rod and slider sampled at ``time`` [s] (SI units, positions from the start)."""

    mode: Mode | None
    """The mode driven or observed; None for a slider that gets nowhere."""
    time: FloatArray
    rod_position: FloatArray
    rod_velocity: FloatArray
    rod_acceleration: FloatArray
    slider_position: FloatArray
    slider_velocity: FloatArray
    slider_acceleration: FloatArray
    stuck: NDArray[np.bool_]
    """True where the slider sticks to the rod."""
    period: float
    """T [s]."""
    pullbacks: FloatArray
    """Instants of the pull-backs [s], where rod velocity and acceleration are infinite."""


def ideal_trajectory(
    mode: Mode,
    stroke: float,
    rod_acceleration: float,
    ad_plus: float,
    ad_minus: float,
    periods: int,
    samples_per_period: int = 200,
) -> Trajectory:
    """Sample the motion of ``periods`` periods of ``mode`` from rest.

    Parameters
    ----------
    mode : Mode
    stroke : float
        Rod stroke x_R,max [m].
    rod_acceleration : float
        a_R = kappa a_0^+ [m/s^2], inside the mode's kappa range.
    ad_plus, ad_minus : float
        Sliding accelerations a_d^+ > 0 > a_d^- [m/s^2].
    periods : int
        Number of periods, >= 1.
    samples_per_period : int
        Samples of each period; phase boundaries are added, so kinks are exact.

    Returns
    -------
    Trajectory

    Examples
    --------
    >>> t = ideal_trajectory(Mode.DISCRETE_STICK_SLIP, 25e-6, 123.98773, 112.71611, -112.71611, 1)
    >>> round(float(t.slider_position[-1]) * 1e6, 4), round(t.period * 1e6, 2)
    (52.5, 1333.57)
    """
    x, a_r, ad_p, ad_m = float(stroke), float(rod_acceleration), float(ad_plus), float(ad_minus)
    dt1 = float(np.sqrt(2.0 * x / a_r))  # eq. (13)
    slip = mode.slip_slip
    a_s = ad_p if slip else a_r  # slider acceleration while the rod leads (or carries it)
    if mode.continuous:
        cycle = continuous_cycle(x, a_r, a_s, ad_m)
        starts = peak_velocities(np.arange(periods), cycle)  # V_{p-1}, p = 1..periods
        catch_up = starts / (a_r - ad_m)  # eq. (51)
        period = dt1
    else:
        starts = np.zeros(periods)
        catch_up = np.zeros(periods)
        period = dt1 * (1.0 - a_s / ad_m)  # eqs. (19), (42): Delta t_1 + Delta t_2
    local = _local_times(mode, dt1, period, catch_up, samples_per_period)
    p = np.repeat(np.arange(periods), [len(t) for t in local])
    tau = np.concatenate(local)
    v0 = starts[p]
    t2 = catch_up[p]
    trough = v0 + ad_m * t2  # v_S,min,p, eq. (55)
    in_acceleration = tau <= dt1 if not mode.continuous else np.ones_like(tau, dtype=bool)
    # rod: parabola over Delta t_1, then at rest (discrete dwell)
    tr = np.minimum(tau, dt1)
    rod_x = np.where(in_acceleration, 0.5 * a_r * tr**2, 0.0)
    rod_v = np.where(in_acceleration, a_r * tr, 0.0)
    rod_a = np.where(in_acceleration, a_r, 0.0)
    if mode.continuous:
        sliding_back = tau < t2
        s = tau - t2
        v = np.where(sliding_back, v0 + ad_m * tau, trough + a_s * s)
        a = np.where(sliding_back, ad_m, a_s)
        dx = np.where(
            sliding_back,
            v0 * tau + 0.5 * ad_m * tau**2,
            v0 * t2 + 0.5 * ad_m * t2**2 + trough * s + 0.5 * a_s * s**2,
        )
        stuck = ~sliding_back & (not slip)
        rest = dt1 - catch_up  # each period: sliding back, then carried or driven forward
        steps = (
            starts * catch_up
            + 0.5 * ad_m * catch_up**2
            + (starts + ad_m * catch_up) * rest
            + 0.5 * a_s * rest**2
        )
    else:
        v1 = a_s * dt1
        after = tau - dt1
        v = np.where(in_acceleration, a_s * tr, v1 + ad_m * after)
        a = np.where(in_acceleration, a_s, ad_m)
        dx = np.where(
            in_acceleration,
            0.5 * a_s * tr**2,
            0.5 * a_s * dt1**2 + v1 * after + 0.5 * ad_m * after**2,
        )
        stuck = in_acceleration & (not slip)
        steps = np.full(periods, 0.5 * a_s * dt1**2 - 0.5 * v1**2 / ad_m)  # eqs. (18), (41)
    offsets = np.concatenate([[0.0], np.cumsum(steps)[:-1]])
    return Trajectory(
        mode=mode,
        time=p * period + tau,
        rod_position=rod_x,
        rod_velocity=rod_v,
        rod_acceleration=rod_a,
        slider_position=offsets[p] + dx,
        slider_velocity=v,
        slider_acceleration=a,
        stuck=np.asarray(stuck, dtype=bool),
        period=period,
        pullbacks=np.arange(periods, dtype=float) * period + dt1,
    )


def _local_times(
    mode: Mode, dt1: float, period: float, catch_up: ArrayLike, samples: int
) -> list[FloatArray]:
    """Sample times within each period, with its phase boundaries included, and a sample
    1e-12 (relative) to the other side of each where something jumps: the slider's
    acceleration, and in the discrete modes the rod at its pull-back. Drawn, a jump is
    then a vertical line, as the next period's start is to the end of the last; joining
    the samples either side would draw it as a slope over one sample."""
    base = np.linspace(0.0, period, samples + 1)
    out = []
    for t2 in np.asarray(catch_up, dtype=float):
        if not mode.continuous:
            edges = [dt1, dt1 * (1 + 1e-12)]  # the pull-back, then the rod at rest
        else:
            edges = [t2 * (1 - 1e-12), t2] if t2 > 0 else []  # caught up
        out.append(np.unique(np.concatenate([base[:-1], edges, [period * (1 - 1e-12)]])))
    return out
