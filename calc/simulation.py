r"""The exact, event-driven simulation of eqs. (2)-(3) of [1] for a prescribed rod motion.

The slider (mass m_S, Coulomb friction with stiction mu_0 and sliding mu_d, incline
gamma) is driven by a rod whose displacement x_R(t) is a :class:`calc.signals.DriveSignal`.
Between events the slider's acceleration is constant or the rod's own, so its motion is
known in closed form:

* **stuck** (x_S' = x_R'): it follows the rod while x_R'' stays within [a_0^-, a_0^+]
  (eqs. 4, 6, 7);
* **sliding** (x_S' != x_R'): x_S'' = a_d^+ while the rod is faster, a_d^- while it is
  slower (eqs. 5, 8, 9).

The events are the relative velocity x_R' - x_S' reaching zero (the slider sticks if
x_R'' lies within [a_0^-, a_0^+] there, else it slides on the other way), break-away
when x_R'' leaves [a_0^-, a_0^+] while stuck, and the signal's own breakpoints and jumps
(a pull-back: the rod jumps in no time and the slider, sliding for no time, keeps its
velocity). No step size is involved. Each period is searched on a grid that contains
the signal's breakpoints and every time where x_R'' crosses a_d^+, a_d^-, a_0^+, a_0^- or
0, plus a uniform grid finer than its highest harmonic: between two grid points the
relative velocity is monotone, so a sign check at the grid points cannot miss a zero
however short the phase, and the zero is refined by safeguarded Newton steps on the
closed-form expressions, to rounding; where x_R'' is constant between two grid points (the
piecewise signals) the relative velocity is linear there and its zero is one division.
At the zero the velocities of slider and rod are one, but t is rounded, and each
velocity taken at the rounded t is off by its own acceleration times that rounding. So
the slider carries on with the nearer one: its own x_S' + a_s Δt where |x_R''| > |a_s|
(on a steep pull-back the rod's would be far off), else the rod's x_R' (on a rod at rest
exactly 0, where a_s times the rounding of a long period would leave the slider creeping
backwards).

The slider's velocity at the start of a period is the whole state that matters (friction
depends on the relative velocity only, and the rod repeats every period), so the
periodic steady state is the fixed point of the period map v_S(start) -> v_S(end).
This map is monotone (two sliders driven by the same rod can meet but not cross). It
does not expand while the slider slides, or where mu_0 = mu_d, but where a stick begins
it can, and jump: a slider that just reaches the rod's velocity takes the rod's
acceleration, up to a0+ (down to a0-), one that just misses slides on at ad+ (ad-); so
there may be more than one fixed point. The fixed point is found by Brent's method on a
bracket from the periods simulated from rest (extrapolated by Aitken's method), beyond
the last of them: v̄∞ is the mean velocity of that periodic motion, to rounding.

Results are in the frame of travel: for the negative direction pass the accelerations
of the mirrored motor (``motor.accelerations("negative")``, gamma -> -gamma).

References
----------
.. [1] M. Hunstig, T. Hemsel, W. Sextro, "Stick-slip and slip-slip operation of
   piezoelectric inertia drives - Part I: Ideal excitation", Sensors and Actuators A.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from calc.accelerations import Accelerations
from calc.modes import Mode
from calc.signals import JUMP_TOLERANCE, DriveSignal, TrigSignal, pullback_signal
from calc.startup import Criterion
from calc.trajectory import Trajectory

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

STUCK = 0
JUMP = 2
# The simulated periods count as converged from the first whose mean velocity is within
# this fraction of the steady peak slider speed of v̄∞.
CONVERGENCE = 1e-9
MAX_PERIODS = 100_000
# Once both start-up criteria are met, the periods are followed until converged, but not
# beyond FOLLOW times p_q (and MIN_FOLLOW periods).
FOLLOW, MIN_FOLLOW = 10, 1000
# Periods are simulated in chunks that double from 8 up to this many, between which the
# start-up and the convergence are checked (and progress is reported).
MAX_CHUNK = 2048
# Relative velocities below this fraction of the rod's peak velocity are contact: far
# above the rounding of the closed forms (1e-16), far below any physical slip.
CONTACT = 1e-13
# A Newton step on the zero of the relative velocity below this fraction of its grid
# interval is taken without checking: the error after it is of the order of its square.
TRUSTED_STEP = 1e-7


class Friction(NamedTuple):
    """The characteristic accelerations a0+, a0-, ad+, ad- as floats [m/s^2]."""

    a0_plus: float
    a0_minus: float
    ad_plus: float
    ad_minus: float

    @classmethod
    def of(cls, accelerations: Accelerations | tuple[float, float, float, float]) -> Friction:
        """From :class:`calc.accelerations.Accelerations` or four numbers."""
        a0p, a0m, adp, adm = (float(a) for a in accelerations)
        if not (a0p >= adp > 0.0 > adm >= a0m):
            raise ValueError(
                "the accelerations must satisfy a0+ >= ad+ > 0 > ad- >= a0- (section 2.3)"
            )
        return cls(a0p, a0m, adp, adm)


class PeriodStats(NamedTuple):
    """Period-by-period summary of a simulation (arrays over the periods, SI)."""

    start_velocity: FloatArray
    """x_S' at the start of the period [m/s]."""
    displacement: FloatArray
    """Slider travel in the period [m]."""
    v_min: FloatArray
    v_max: FloatArray
    stuck_time: FloatArray
    """Time stuck to the rod [s]."""


class Segments(NamedTuple):
    """The exact motion: one row per phase between events (arrays, SI)."""

    period: IntArray
    """Index of the period, from 0."""
    start: FloatArray
    """tau_0, time of the start within the period [s]."""
    end: FloatArray
    position: FloatArray
    """x_S at the start [m]."""
    velocity: FloatArray
    """x_S' at the start [m/s]."""
    acceleration: FloatArray
    """x_S'' while sliding [m/s^2]; nan while stuck."""
    rod_position: FloatArray
    """x_R at the start (right limit), for the stuck phases [m]."""

    @property
    def stuck(self) -> NDArray[np.bool_]:
        result: NDArray[np.bool_] = np.isnan(self.acceleration)
        return result


class _Run:
    """What one call of :meth:`Simulator.run` collects, in flat lists (numpy converts
    those fastest)."""

    def __init__(self, record: bool) -> None:
        self.record = record
        # per phase: period, start, end, x_S, x_S', x_S'' (nan: stuck), x_R (Segments)
        self.rows: list[float] = []
        self.repeated: list[FloatArray] = []
        # per period: start velocity, displacement, v_min, v_max, stuck time (PeriodStats)
        self.figures: list[float] = []

    def stats(self) -> PeriodStats:
        table = np.fromiter(self.figures, float, len(self.figures)).reshape(-1, 5)
        return PeriodStats(*table.T.copy())

    def table(self) -> FloatArray:
        rows: FloatArray = np.fromiter(self.rows, float, len(self.rows)).reshape(-1, 7)
        return rows

    def segments(self) -> Segments:
        table = np.concatenate([self.table(), *self.repeated]) if self.repeated else self.table()
        return Segments(table[:, 0].astype(np.int64), *table[:, 1:].T)

    def repeat(self, first: int, cycle: int, count: int, shift: float) -> None:
        """Append ``count`` periods repeating the ``cycle`` periods from ``first`` on, each
        lap ``shift`` further (the slider's travel in the cycle)."""
        source = self.figures[5 * first : 5 * (first + cycle)]
        self.figures.extend((source * (count // cycle + 1))[: 5 * count])
        if not self.record or count == 0:
            return
        table = self.table()
        base = table[0, 0] if len(table) else 0.0
        rows = table[(table[:, 0] >= base + first) & (table[:, 0] < base + first + cycle)]
        laps = np.arange(1, count // cycle + 2)
        copies = np.repeat(rows[None, :, :], len(laps), axis=0)
        copies[:, :, 0] += cycle * laps[:, None]
        copies[:, :, 3] += shift * laps[:, None]
        flat = copies.reshape(-1, 7)
        self.repeated.append(flat[flat[:, 0] < base + first + cycle + count])


class Simulator:
    """The event-driven simulation of one drive signal on one motor (module docstring).

    Parameters
    ----------
    signal : DriveSignal
    accelerations : Accelerations or (a0+, a0-, ad+, ad-)
        The motor's characteristic accelerations in the frame of travel [m/s^2].

    Examples
    --------
    The paper's motor in discrete stick-slip at kappa = 1: one period makes a step of
    x_R,max (1 - a_R/a_d^-), eq. (18).

    >>> from calc.signals import ideal_signal
    >>> acc = (123.98773, -123.98773, 112.71611, -112.71611)
    >>> signal = ideal_signal(Mode.DISCRETE_STICK_SLIP, 25e-6, 123.98773, *acc[2:])
    >>> stats = Simulator(signal, acc).run(1)[0]
    >>> round(float(stats.displacement[0]) * 1e6, 4)
    52.5
    """

    def __init__(
        self, signal: DriveSignal, accelerations: Accelerations | tuple[float, float, float, float]
    ) -> None:
        # plain floats and lists throughout: the grid of an ideal signal has a handful of
        # points, where numpy's overhead per call would cost more than the periods
        self.signal = signal
        self.friction = f = Friction.of(accelerations)
        period = signal.period
        self.breaks = breaks = signal.breakpoints.tolist()
        n = signal.grid_points
        step = period / n if n else 0.0  # np.linspace's points, to the bit
        levels = (f.a0_plus, f.a0_minus, f.ad_plus, f.ad_minus, 0.0)
        crossings = [signal.acceleration_crossings(level).tolist() for level in levels]
        times = {*breaks, period, *(i * step for i in range(n))}
        for inside in crossings:
            times.update(inside)
        grid = sorted(t for t in times if 0.0 <= t <= period)
        last = len(grid) - 1
        piece = [self._piece_at(t) for t in grid]
        state = signal.state_in
        right = [state(t, p) for t, p in zip(grid, piece, strict=True)]
        # at T, the right limits are those of the next period's start
        right[last] = state(breaks[0], 0)
        # the left limits differ at the breakpoints and at T: the end of the piece before
        left = right.copy()
        for i, t in enumerate(breaks[1:], 1):
            left[bisect.bisect_left(grid, t)] = state(t, i - 1)
        left[last] = state(period, len(breaks) - 1)
        x_right, v_right, a_right = (list(q) for q in zip(*right, strict=True))
        x_left, v_left, a_left = (list(q) for q in zip(*left, strict=True))
        self.v_scale = max(max(map(abs, v_right)), max(map(abs, v_left)), 1e-300)
        x_scale = max(max(map(abs, x_right)), 1e-300)
        x_tolerance, v_tolerance = JUMP_TOLERANCE * x_scale, JUMP_TOLERANCE * self.v_scale
        jump = [
            abs(xr - xl) > x_tolerance or abs(vr - vl) > v_tolerance
            for xr, xl, vr, vl in zip(x_right, x_left, v_right, v_left, strict=True)
        ]
        jump[0] = jump[last]
        self.last = last
        self.tau = grid
        self.piece = piece
        self.jump = jump
        self.x_right, self.v_right, self.a_right = x_right, v_right, a_right
        self.x_left, self.v_left, self.a_left = x_left, v_left, a_left
        # x_R''' (the curvature of the relative velocity) for the start of a zero's search;
        # the signals with jerk are smooth, so its limits from both sides are one
        self.jerk = signal.jerk(np.asarray(grid)).tolist()
        # h_s = x_R'(tau^-) - a_s tau: the relative velocity of a slider sliding with a_s
        # since tau_0 is h_s - (x_S'(tau_0) - a_s tau_0) at the grid points
        self.h_plus = [v - f.ad_plus * t for v, t in zip(v_left, grid, strict=True)]
        self.h_minus = [v - f.ad_minus * t for v, t in zip(v_left, grid, strict=True)]
        stops = [j for j in range(1, last + 1) if jump[j] or j == last]
        self.next_stop = [stops[bisect.bisect_right(stops, j)] for j in range(last)] + [last]
        self.exits = self._cone_exits(crossings[0], crossings[1])
        self.exit_tau = [e[0] for e in self.exits]
        self.contact = CONTACT * self.v_scale
        # x_R'' constant between grid points: the relative velocity of a sliding slider is
        # linear there, and its zero is found in one division
        self.parabolic = signal.parabolic

    def _piece_at(self, tau: float) -> int:
        """The piece of the signal that holds ``tau`` (the one starting there at a breakpoint)."""
        return max(bisect.bisect_right(self.breaks, tau) - 1, 0)

    def _cone_exits(self, above: list[float], below: list[float]) -> list[tuple[float, int, int]]:
        """Where a stuck slider breaks away inside a period: (tau, kind, grid index).

        The kind is +1 or -1 where x_R'' leaves [a_0^-, a_0^+] upwards or downwards (at a
        grid point, or at one of its crossings ``above`` of a_0^+ rising or ``below`` of
        a_0^- falling), JUMP at a jump.
        """
        f = self.friction
        exits: dict[int, int] = {}
        for j in range(1, self.last):
            if self.jump[j]:
                exits[j] = JUMP
            elif self.a_right[j] > f.a0_plus or self.a_right[j] < f.a0_minus:
                exits[j] = 1 if self.a_right[j] > f.a0_plus else -1
        step = 1e-9 * self.signal.period
        state = self.signal.state_in
        for crossings, direction in ((above, 1), (below, -1)):
            for tau in crossings:
                after = state(tau + step, self._piece_at(tau + step))[2]
                before = state(tau - step, self._piece_at(tau - step))[2]
                if (after - before) * direction > 0.0:
                    exits[bisect.bisect_left(self.tau, tau)] = direction
        return sorted((self.tau[j], kind, j) for j, kind in exits.items())

    # -- the event loop --------------------------------------------------------------

    def _mode_at(self, w: float, a: float) -> int:
        """Stuck (0) or the sign of sliding, for relative velocity w and rod acceleration a."""
        if abs(w) <= self.contact:
            f = self.friction
            if f.a0_minus <= a <= f.a0_plus:
                return STUCK
            return 1 if a > f.a0_plus else -1
        return 1 if w > 0.0 else -1

    def _root(
        self,
        v: float,
        a_s: float,
        tau0: float,
        lo: float,
        hi: float,
        w_lo: float,
        w_hi: float,
        d_lo: float,
        d_hi: float,
        q_lo: float,
        q_hi: float,
        piece: int,
    ) -> tuple[float, float]:
        """The zero t of w = x_R'(t) - v - a_s (t - tau0) in (lo, hi], where w is monotone
        with values w_lo, w_hi, slopes d_lo, d_hi and curvatures q_lo, q_hi (x_R''') at
        the ends; returns t and x_R''(t).

        The quintic through the ends gives the start (exact for a parabolic piece, where w
        is linear; for the study's signals within 2e-8 of the interval for half of the
        zeros, 2e-7 for nine in ten). Newton steps on the closed form, kept inside the
        bracket by bisection, refine it; a step below 1e-7 of the interval is taken without
        checking, as Newton's error after it is of the order of its square (1e-14 of the
        interval, far below the rounding of t): from the quintic's start, that is the first
        step for four zeros in five, 1.2 evaluations of the signal a zero. A step that
        does not move t ends the search as well: t is then the float nearest the zero,
        where |w| may be above 1e-15 of the rod's peak velocity if x_R'' - a_s is steep.
        """
        h = hi - lo
        m0, m1 = h * d_lo, h * d_hi
        # w = w_lo + m0 s + c2 s^2 + ... + c5 s^5 with w'' = h^2 q at both ends
        c2 = 0.5 * h * h * q_lo
        rest = w_hi - w_lo - m0 - c2
        rise = m1 - m0 - 2.0 * c2
        bend = h * h * q_hi - 2.0 * c2
        c3 = 10.0 * rest - 4.0 * rise + 0.5 * bend
        c4 = -15.0 * rest + 7.0 * rise - bend
        c5 = 6.0 * rest - 3.0 * rise + 0.5 * bend
        s = w_lo / (w_lo - w_hi)
        for _ in range(6):
            slope = m0 + s * (2.0 * c2 + s * (3.0 * c3 + s * (4.0 * c4 + s * 5.0 * c5)))
            if slope == 0.0:
                break
            step = (w_lo + s * (m0 + s * (c2 + s * (c3 + s * (c4 + s * c5))))) / slope
            if not 0.0 < s - step < 1.0:
                break
            s -= step
            if abs(step) < 1e-12:
                break
        t = lo + s * h
        motion = self.signal.motion_in
        rising = w_lo < 0.0
        small, trusted = 1e-15 * self.v_scale, TRUSTED_STEP * h  # the rounding of x_R'
        a_rod = 0.0
        for _ in range(60):
            v_rod, a_rod = motion(t, piece)
            w = v_rod - v - a_s * (t - tau0)
            if abs(w) <= small:
                break
            if (w < 0.0) == rising:
                lo = t
            else:
                hi = t
            slope = a_rod - a_s
            if slope != 0.0:
                step = -w / slope
                if t + step == t:  # the zero is within half an ulp of t, w above `small`
                    return t, a_rod
                if lo < t + step < hi:
                    if abs(step) <= trusted:
                        return t + step, a_rod
                    t += step
                    continue
            t = 0.5 * (lo + hi)
        return t, a_rod

    def run(
        self,
        periods: int,
        velocity: float = 0.0,
        *,
        mode: int | None = None,
        record: bool = True,
        first_period: int = 0,
        position: float = 0.0,
        repeat: bool = True,
    ) -> tuple[PeriodStats, Segments, tuple[float, int, float]]:
        """Simulate ``periods`` periods from slider velocity ``velocity`` at t = 0.

        A period that starts in exactly the state (velocity and stuck or sliding) of an
        earlier one repeats it and all that followed it, since the computation is
        deterministic; such periods are copied rather than computed again.

        Parameters
        ----------
        periods : int
        velocity : float
            x_S' at the start [m/s]; 0: from rest.
        mode : int, optional
            The state carried over from a previous run (0 stuck, +1/-1 sliding); None
            decides it from the velocities, as for a start.
        record : bool
            Keep the segments (for trajectories).
        first_period, position : int, float
            Numbering and slider position of the first period, to continue a run.
        repeat : bool
            Copy repeated periods (False: compute every one, to measure the event loop).

        Returns
        -------
        (PeriodStats, Segments, (velocity, mode, position) at the end)
        """
        out = _Run(record)
        end = self._walk(out, periods, float(velocity), mode, float(position), first_period, repeat)
        return out.stats(), out.segments(), end

    def period_map(self, velocity: float) -> float:
        """x_S' at the end of one period started with ``velocity`` [m/s]."""
        return self._walk(_Run(False), 1, float(velocity), None, 0.0, 0, False)[0]

    def _walk(
        self,
        out: _Run,
        periods: int,
        v: float,
        mode: int | None,
        x: float,
        first_period: int,
        repeat: bool,
    ) -> tuple[float, int, float]:
        """The event loop of :meth:`run`: appends each period's figures to ``out`` and
        returns the slider's velocity, mode and position at the end."""
        a0_plus, a0_minus, ad_plus, ad_minus = self.friction
        tau_grid, piece_of, last, period = self.tau, self.piece, self.last, self.signal.period
        v_left, v_right, a_right, a_left = self.v_left, self.v_right, self.a_right, self.a_left
        x_right, x_left, jump, next_stop = self.x_right, self.x_left, self.jump, self.next_stop
        h_plus, h_minus, contact_limit, jerk = self.h_plus, self.h_minus, self.contact, self.jerk
        exit_tau, exits, n_exits = self.exit_tau, self.exits, len(self.exits)
        state, motion, mode_at = self.signal.state_in, self.signal.motion_in, self._mode_at
        parabolic = self.parabolic
        rows = out.rows if out.record else None
        figures = out.figures
        seen: dict[tuple[float, int], int] = {}
        starts: list[tuple[float, int, float]] = []
        v_start, jump_start, cone_start = v_right[0], jump[0], mode_at(0.0, a_right[0])
        guard = range(1_000_000)  # events in a period: more is a loop without progress
        for k in range(periods):
            # decided afresh at a start, a jump, or where the slider has reached the rod's
            # velocity just at the boundary (the event then falls on either side of it)
            w = v_start - v
            touch = abs(w) <= contact_limit
            if mode is None or jump_start or touch:
                mode = cone_start if touch else (1 if w > 0.0 else -1)
            elif mode == STUCK:  # it breaks away if x_R'' starts outside [a_0^-, a_0^+]
                mode = cone_start
            if touch and not jump_start and v != 0.0:
                # the slider has reached the rod's velocity at the boundary: it has the
                # rod's velocity, as at any zero of the relative velocity. The rounding by
                # which it missed it (a discrete mode's dwell ends a hair short of rest) was
                # kept as the slider slid on as though it had none, and grew by as much in
                # every period, up to the contact limit. (After a jump, a slider as slow as
                # that has a speed of its own, which it keeps; one at rest, as at a start
                # from rest, keeps its 0 beside a rod whose velocity is a rounded 0.)
                v = v_start
            if repeat:
                first = seen.setdefault((v, mode), k)
                if first < k:
                    cycle, shift = k - first, x - starts[first][2]
                    out.repeat(first, cycle, periods - k, shift)
                    laps, rest = divmod(periods - first, cycle)
                    v, mode, x = starts[first + rest]
                    x += laps * shift
                    break
                starts.append((v, mode, x))
            number = first_period + k
            v_first = low = high = v
            stuck_time = travel = 0.0
            tau, j = 0.0, 0
            contact = mode != STUCK and touch
            for _ in guard:
                if mode == STUCK:
                    e = bisect.bisect_right(exit_tau, tau)
                    end, kind, je = exits[e] if e < n_exits else (period, JUMP, last)
                    x_start = state(tau, piece_of[j])[0] if tau > tau_grid[j] else x_right[j]
                    v_end = v_left[je]
                    if je > j + 1:
                        inside = v_right[j + 1 : je]
                        low, high = min(low, v_end, min(inside)), max(high, v_end, max(inside))
                    else:
                        low, high = min(low, v_end), max(high, v_end)
                    if rows is not None:
                        rows.extend((number, tau, end, x, v, math.nan, x_start))
                    travel += x_left[je] - x_start
                    x += x_left[je] - x_start
                    stuck_time += end - tau
                    tau, j, v = end, je, v_end
                    if je == last:
                        break
                    if kind == JUMP:  # decide from the velocities after it
                        mode = mode_at(v_right[je] - v, a_right[je])
                        contact = mode != STUCK and abs(v_right[je] - v) <= contact_limit
                    else:
                        mode, contact = kind, True
                    continue
                # sliding: the first grid point where w = h_s - c has changed sign
                stop = next_stop[j]
                jj = j + 2 if contact else j + 1
                searched = jj <= stop
                if mode > 0:
                    rising, a_s, h = True, ad_plus, h_plus
                    c = v - a_s * tau
                    while jj <= stop and h[jj] > c:
                        jj += 1
                else:
                    rising, a_s, h = False, ad_minus, h_minus
                    c = v - a_s * tau
                    while jj <= stop and h[jj] < c:
                        jj += 1
                hit = jj <= stop
                if hit:
                    w_hi = h[jj] - c
                elif searched:
                    # h_s and c are as large as |a_s| tau, which at a tiny kappa dwarfs the
                    # velocities: the sign of their difference at the stop may be rounding's,
                    # so there the relative velocity is taken directly
                    w_hi = v_left[stop] - v - a_s * (tau_grid[stop] - tau)
                    hit = w_hi <= 0.0 if rising else w_hi >= 0.0
                    jj = stop
                if hit:
                    lo, hi = tau_grid[jj - 1], tau_grid[jj]
                    if lo <= tau:
                        lo = tau
                        if tau > tau_grid[j]:  # not reached: a slide starts between grid
                            # points only after a zero, and contact skips to the next
                            v_lo, a_lo = motion(tau, piece_of[j])
                            q_lo = float(self.signal.jerk(tau))
                        else:
                            v_lo, a_lo, q_lo = v_right[j], a_right[j], jerk[j]
                        w_lo = v_lo - v
                    else:
                        v_lo, a_lo, q_lo = v_right[jj - 1], a_right[jj - 1], jerk[jj - 1]
                        w_lo = v_lo - v - a_s * (lo - tau)
                    if (w_lo > 0.0) != rising:  # already there at lo (rounding)
                        end, a_rod = lo, motion(lo, piece_of[jj - 1])[1]
                    elif w_hi == 0.0:
                        end, a_rod = hi, a_left[jj]
                    elif parabolic and a_lo != a_s:
                        # w is linear in t: its zero in one division, kept in the bracket
                        end = lo - w_lo / (a_lo - a_s)
                        if end > hi:
                            end = hi
                        elif end < lo:
                            end = lo
                        a_rod = a_lo
                    else:
                        end, a_rod = self._root(
                            v,
                            a_s,
                            tau,
                            lo,
                            hi,
                            w_lo,
                            w_hi,
                            a_lo - a_s,
                            a_left[jj] - a_s,
                            q_lo,
                            jerk[jj],
                            piece_of[jj - 1],
                        )
                    j_end = jj if end >= hi else jj - 1
                else:
                    end, j_end = tau_grid[stop], stop
                dt = end - tau
                v_end = v + a_s * dt
                if hit and abs(a_rod) < abs(a_s):  # the rod's velocity is the nearer one
                    v_end = motion(end, piece_of[jj - 1])[0]
                if rows is not None:
                    rows.extend((number, tau, end, x, v, a_s, math.nan))
                dx = v * dt + 0.5 * a_s * dt * dt
                travel += dx
                x += dx
                if v_end < low:
                    low = v_end
                elif v_end > high:
                    high = v_end
                tau, j, v = end, j_end, v_end
                if hit:  # the relative velocity is zero: stick, or slide on the other way
                    if a0_minus <= a_rod <= a0_plus:  # mode_at(0.0, a_rod), inline
                        mode, contact = STUCK, False
                    else:
                        mode, contact = (1 if a_rod > a0_plus else -1), True
                    if j == last:
                        break
                    if not (jump[j] and end == tau_grid[j]):
                        continue
                elif stop == last:
                    break
                mode = mode_at(v_right[j] - v, a_right[j])  # at a jump
                contact = mode != STUCK and abs(v_right[j] - v) <= contact_limit
            else:  # pragma: no cover - a guard against a loop that makes no progress
                raise RuntimeError(f"no progress simulating period {number + 1}")
            figures.extend((v_first, travel, low, high, stuck_time))
        assert mode is not None
        return v, mode, x


class Steady(NamedTuple):
    """The periodic steady state: the fixed point of the period map and its period."""

    start_velocity: float
    """x_S' at the start of every steady period [m/s]."""
    step: float
    """x̄∞, the slider's travel per period [m]."""
    velocity: float
    """v̄∞ = x̄∞/T [m/s]."""
    v_min: float
    v_max: float
    stick_fraction: float
    """Fraction of the period the slider sticks to the rod [-]."""

    @property
    def smoothness(self) -> float:
        """ς∞ of eq. (11) [-]; 0 where the slider does not move."""
        spread = self.v_max - self.v_min
        return abs(self.velocity) / spread if spread > 0.0 else 0.0

    @property
    def paper_mean(self) -> float:
        """(v_max + v_min)/2, the steady value of criterion (60) [m/s]."""
        return 0.5 * (self.v_min + self.v_max)


def steady_state(simulator: Simulator, starts: ArrayLike, end: float) -> Steady:
    """The periodic steady state, from the start velocities of periods simulated from rest.

    Parameters
    ----------
    simulator : Simulator
    starts : array_like
        x_S' at the start of periods 1..n simulated from rest [m/s].
    end : float
        x_S' at the end of period n [m/s].

    Returns
    -------
    Steady
    """
    v = np.append(np.asarray(starts, dtype=float), end)
    scale = simulator.v_scale
    tolerance = 1e-16 * scale

    def gain(velocity: float) -> float:
        return simulator.period_map(velocity) - velocity

    v_n, g_n = float(v[-2]), float(v[-1] - v[-2])
    fixed = float(v[-1])
    if abs(g_n) > tolerance:
        guess = v[-1] + g_n  # one more period, if the sequence is too short to extrapolate
        if len(v) >= 3:
            d1, d2 = v[-2] - v[-3], v[-1] - v[-2]
            if d2 != d1 and abs(d2) < abs(d1):
                guess = v[-1] - d2 * d2 / (d2 - d1)  # Aitken's extrapolation
        far, g_far = float(guess), gain(float(guess))
        reach = far - v_n
        for _ in range(200):
            if abs(g_far) <= tolerance or (g_far > 0.0) != (g_n > 0.0):
                break
            v_n, g_n = far, g_far  # not far enough yet: the map moves on
            reach *= 2.0
            far = v_n + reach
            g_far = gain(far)
        else:  # pragma: no cover - beyond the rod's speeds the gain changes sign
            raise RuntimeError("no periodic steady state found")
        fixed = far if abs(g_far) <= tolerance else brent(gain, v_n, far, g_n, g_far, 1e-15 * scale)
    stats = simulator.run(1, fixed, record=False)[0]
    period = simulator.signal.period
    return Steady(
        start_velocity=fixed,
        step=float(stats.displacement[0]),
        velocity=float(stats.displacement[0]) / period,
        v_min=float(stats.v_min[0]),
        v_max=float(stats.v_max[0]),
        stick_fraction=float(stats.stuck_time[0]) / period,
    )


def periodic_motion(
    signal: DriveSignal, accelerations: Accelerations | tuple[float, float, float, float]
) -> Steady:
    """The steady state of a drive signal alone, from a few periods simulated from rest
    (no start-up figures): what an optimiser of the signal needs."""
    simulator = Simulator(signal, accelerations)
    stats, _, (end, _, _) = simulator.run(4, record=False)
    return steady_state(simulator, stats.start_velocity, end)


def brent(
    f: Callable[[float], float], a: float, b: float, fa: float, fb: float, tolerance: float
) -> float:
    """A zero of ``f`` between a and b, where f(a) and f(b) differ in sign (Brent-Dekker:
    inverse quadratic interpolation and secant steps, safeguarded by bisection).

    Written out because importing scipy.optimize costs a second, more than a simulation.

    Examples
    --------
    >>> round(brent(lambda x: x * x - 2.0, 0.0, 2.0, -2.0, 2.0, 1e-15), 15)
    1.414213562373095
    """
    c, fc = a, fa
    d = e = b - a
    for _ in range(200):
        if (fb > 0.0) == (fc > 0.0):
            c, fc = a, fa
            d = e = b - a
        if abs(fc) < abs(fb):
            a, b, c = b, c, b
            fa, fb, fc = fb, fc, fb
        tol = 2.0 * 2.2e-16 * abs(b) + 0.5 * tolerance
        half = 0.5 * (c - b)
        if abs(half) <= tol or fb == 0.0:
            return b
        if abs(e) >= tol and abs(fa) > abs(fb):
            s = fb / fa
            if a == c:  # secant
                p, q = 2.0 * half * s, 1.0 - s
            else:  # inverse quadratic interpolation
                q, r = fa / fc, fb / fc
                p = s * (2.0 * half * q * (q - r) - (b - a) * (r - 1.0))
                q = (q - 1.0) * (r - 1.0) * (s - 1.0)
            if p > 0.0:
                q = -q
            p = abs(p)
            if 2.0 * p < min(3.0 * half * q - abs(tol * q), abs(e * q)):
                e, d = d, p / q
            else:
                d = e = half
        else:
            d = e = half
        a, fa = b, fb
        b += d if abs(d) > tol else math.copysign(tol, half)
        fb = f(b)
    return b


def headway_by_symmetry(signal: DriveSignal, friction: Friction) -> bool:
    """False where symmetry rules out headway: a sine (a series of one harmonic, or of
    odd harmonics only) on a rod that pulls the slider alike both ways (level, or upside
    down). The motion mirrored and half a period on is then as much a steady state; from
    rest the slider goes to one of no headway (simulated for mu_0/mu_d from 1 to 10, 300 Hz
    to 200 kHz, every phase: within 2e-12 of the rod's speed, the rounding)."""
    level = friction.a0_minus == -friction.a0_plus and friction.ad_minus == -friction.ad_plus
    odd = isinstance(signal, TrigSignal) and not np.any(signal.coefficients[1::2])
    return not (level and odd)


@dataclass(frozen=True)
class Simulation:
    """A drive signal simulated from rest, period by period, and its steady state (SI)."""

    signal: DriveSignal
    friction: Friction
    q: float
    stats: PeriodStats
    """Every simulated period, from rest."""
    segments: Segments
    """The exact motion of those periods; empty where simulated with ``record=False``."""
    steady: Steady
    requested_periods: int | None
    """The number of periods asked for (None: until converged)."""

    def __post_init__(self) -> None:
        """The arrays are made read-only, as frozen as the simulation that holds them
        (as a sweep's are): no caller's edit changes what others read of it."""
        for array in self._arrays():
            array.setflags(write=False)

    def _arrays(self) -> tuple[NDArray[Any], ...]:
        return (*self.stats, *self.segments)

    def __eq__(self, other: object) -> bool:
        """Same signal, accelerations, q and steady state, and equal arrays, NaN equal to
        NaN (a stuck phase's acceleration): two runs of one drive are equal, and so is a
        simulation unpickled or copied, where ``==`` of the arrays themselves gives an
        array, which no ``if`` can read."""
        if not isinstance(other, Simulation):
            return NotImplemented
        return (
            (self.signal, self.friction, self.q, self.steady, self.requested_periods)
            == (other.signal, other.friction, other.q, other.steady, other.requested_periods)
        ) and all(
            np.array_equal(a, b, equal_nan=True)
            for a, b in zip(self._arrays(), other._arrays(), strict=True)
        )

    def __setstate__(self, state: dict[str, Any]) -> None:
        """A simulation unpickled (from a process pool, by copy.deepcopy) is read-only as
        the one pickled: pickle makes its arrays anew, writable, and calls no
        __post_init__."""
        self.__dict__.update(state)
        self.__post_init__()

    @property
    def period(self) -> float:
        """T [s]."""
        return self.signal.period

    @property
    def simulated_periods(self) -> int:
        return len(self.stats.displacement)

    @property
    def mean_velocity(self) -> FloatArray:
        """v̄_p = displacement / T of each period [m/s]."""
        result: FloatArray = self.stats.displacement / self.period
        return result

    @property
    def paper_mean_velocity(self) -> FloatArray:
        """(v_max,p + v_min,p)/2 of each period, as in criterion (60) [m/s]."""
        result: FloatArray = 0.5 * (self.stats.v_min + self.stats.v_max)
        return result

    @property
    def stick_fraction(self) -> FloatArray:
        """Fraction of each period stuck to the rod [-]."""
        result: FloatArray = self.stats.stuck_time / self.period
        return result

    @property
    def velocity(self) -> float:
        """v̄∞ [m/s]; exactly 0 where the slider makes no headway (:attr:`moves`)."""
        return self.steady.velocity if self.moves else 0.0

    @property
    def step(self) -> float:
        """x̄∞ [m]; exactly 0 where the slider makes no headway."""
        return self.steady.step if self.moves else 0.0

    @property
    def smoothness(self) -> float:
        """ς∞ [-]; 0 where the slider makes no headway."""
        return self.steady.smoothness if self.moves else 0.0

    @property
    def moves(self) -> bool:
        """False where the slider makes no headway in steady state, and for a pure sine
        on a level rod (:func:`headway_by_symmetry`), whose simulation came out at a
        rounding of the rod's speed (1.4e-12 m/s at 70 kHz, beside 5.5 m/s), which the
        slider's own swing (0.4 mm/s) took for headway."""
        if not headway_by_symmetry(self.signal, self.friction):
            return False
        peak = max(abs(self.steady.v_min), abs(self.steady.v_max))
        return abs(self.steady.velocity) > CONVERGENCE * max(peak, 1e-300)

    def startup_periods(self, criterion: Criterion = "paper") -> int | None:
        """p_q: the first period whose mean velocity reaches q times its steady value.

        ``"paper"`` takes the mean as (v_max,p + v_min,p)/2 and its steady value as
        (v_max,∞ + v_min,∞)/2, criterion (60); ``"exact"`` takes displacement/T and
        v̄∞. None where the slider makes no headway (v̄∞ = 0).
        """
        if not self.moves:
            return None
        if criterion == "paper":
            means, limit = self.paper_mean_velocity, self.steady.paper_mean
        else:
            means, limit = self.mean_velocity, self.steady.velocity
        sign = 1.0 if limit > 0.0 else -1.0
        reached = np.flatnonzero(sign * means >= self.q * sign * limit)
        return int(reached[0]) + 1 if len(reached) else None

    def startup_time(self, criterion: Criterion = "paper") -> float | None:
        """T p_q [s]."""
        p = self.startup_periods(criterion)
        return None if p is None else p * self.period

    @property
    def converged_period(self) -> int | None:
        """The first period whose mean is within CONVERGENCE of v̄∞ (times the steady
        peak slider speed), and every later simulated one too; None if none is."""
        peak = max(abs(self.steady.v_min), abs(self.steady.v_max), 1e-300)
        off = np.abs(self.mean_velocity - self.steady.velocity) > CONVERGENCE * peak
        if off[-1]:
            return None
        outside = np.flatnonzero(off)
        return int(outside[-1]) + 2 if len(outside) else 1

    @property
    def observed_mode(self) -> Mode | None:
        """The mode of operation of the steady motion: continuous if the slider never
        stops or turns back in a period (in the direction it goes, backwards where
        v̄∞ < 0), stick-slip if it sticks for part of it; None
        where it gets nowhere, which is no mode of operation: it sticks all period,
        moving with the rod, or slips back as far as forward (one harmonic, a pure sine).
        A slider that slips for the least part of a period and steps (discrete
        stick-slip at kappa = 1e-10) is in its mode. Gets nowhere: not :attr:`moves`."""
        if not self.moves:
            return None
        peak = max(abs(self.steady.v_min), abs(self.steady.v_max), 1e-300)
        # never stopping or turning in the direction the slider goes, which is backwards
        # where v̄∞ < 0 (a sine on an inclined rod slides down all period)
        if self.steady.velocity > 0.0:
            continuous = self.steady.v_min > CONVERGENCE * peak
        else:
            continuous = self.steady.v_max < -CONVERGENCE * peak
        sticks = self.steady.stick_fraction > CONVERGENCE
        return {
            (False, True): Mode.DISCRETE_STICK_SLIP,
            (True, True): Mode.CONTINUOUS_STICK_SLIP,
            (False, False): Mode.DISCRETE_SLIP_SLIP,
            (True, False): Mode.CONTINUOUS_SLIP_SLIP,
        }[(continuous, sticks)]

    @property
    def shown_periods(self) -> int:
        """The periods outputs show: those asked for, else up to convergence (>= 3), and
        all of them where they do not converge (a slow start-up, followed to 10 p_q: three
        of them left p_q out of every output)."""
        if self.requested_periods is not None:
            return self.requested_periods
        return min(self.simulated_periods, max(3, self.converged_period or self.simulated_periods))

    def sample(self, time: ArrayLike) -> Trajectory:
        """Rod and slider at absolute times ``time`` (sorted, within the simulated span).

        Raises
        ------
        ValueError
            For a simulation that kept no segments (``simulate(..., record=False)``).
        """
        t = np.asarray(time, dtype=float)
        seg = self.segments
        if not len(seg.start):
            raise ValueError("simulated with record=False: no motion kept to sample")
        begin = seg.period * self.period + seg.start
        i = np.clip(np.searchsorted(begin, t, side="right") - 1, 0, len(begin) - 1)
        # within the segment's own span, so that rounding cannot put a sample at a jump on
        # the other side of it
        tau = np.clip(t - seg.period[i] * self.period, seg.start[i], seg.end[i])
        rod_x, rod_v, rod_a = self.signal.evaluate(tau)
        s = tau - seg.start[i]
        stuck = seg.stuck[i]
        a = np.where(stuck, rod_a, seg.acceleration[i])
        slide_a = np.nan_to_num(seg.acceleration[i])
        slider_x = np.where(
            stuck,
            seg.position[i] + rod_x - seg.rod_position[i],
            seg.position[i] + seg.velocity[i] * s + 0.5 * slide_a * s * s,
        )
        slider_v = np.where(stuck, rod_v, seg.velocity[i] + slide_a * s)
        # the jumps in the periods sampled, up to the end of the last (ideal_trajectory's)
        count = math.ceil(float(t[-1]) / self.period - 1e-9) if len(t) else 0
        laps = np.arange(count + 1)[:, None] * self.period
        pullbacks = np.sort((laps + self.signal.jumps()[None, :]).ravel())
        pullbacks = pullbacks[(pullbacks > 0.0) & (pullbacks <= count * self.period)]
        return Trajectory(
            mode=self.signal.mode or self.observed_mode,  # None: it gets nowhere
            time=t,
            rod_position=rod_x,
            rod_velocity=rod_v,
            rod_acceleration=rod_a,
            slider_position=slider_x,
            slider_velocity=slider_v,
            slider_acceleration=a,
            stuck=np.asarray(stuck, dtype=bool),
            period=self.period,
            pullbacks=pullbacks.astype(np.float64),
        )

    def trajectory(self, periods: int | None = None, samples_per_period: int = 200) -> Trajectory:
        """The motion of the first ``periods`` periods (default: :attr:`shown_periods`),
        sampled evenly and at every event, where kinks and steps are drawn sharp: each
        event is sampled on both sides, 1e-9 T apart."""
        count = min(periods or self.shown_periods, self.simulated_periods)
        seg = self.segments
        keep = seg.period < count
        begin = (seg.period * self.period + seg.start)[keep]
        finish = (seg.period * self.period + seg.end)[keep]
        nudge = 1e-9 * self.period
        even = np.linspace(0.0, count * self.period, count * samples_per_period + 1)
        times = np.concatenate([even[:-1], begin, finish - nudge, [count * self.period - nudge]])
        times = np.unique(times[(times >= 0.0) & (times < count * self.period)])
        return self.sample(times)


def simulate(
    signal: DriveSignal,
    accelerations: Accelerations | tuple[float, float, float, float],
    *,
    q: float = 0.99,
    periods: int | None = None,
    max_periods: int = MAX_PERIODS,
    record: bool = True,
    progress: Callable[[int, float], None] | None = None,
) -> Simulation:
    """Simulate a drive signal from rest until the start-up is over.

    The periods are simulated until both start-up criteria have been met and the mean
    velocity has converged to v̄∞ (:attr:`Simulation.converged_period`), but no further
    than max(1000, 10 p_q) periods, and at least ``periods`` of them; at most
    ``max_periods``.

    Parameters
    ----------
    signal : DriveSignal
    accelerations : Accelerations or (a0+, a0-, ad+, ad-)
        In the frame of travel [m/s^2].
    q : float
        Start-up threshold, 0 < q < 1.
    periods : int, optional
        Periods to show; default: until converged.
    max_periods : int
        The most periods simulated.
    record : bool
        Keep the exact motion (:attr:`Simulation.segments`, for trajectories); False
        keeps the figures of each period only, which is all a comparison of signals
        needs, and leaves the segments empty.
    progress : callable, optional
        Called with the periods simulated so far and the last one's mean velocity
        [m/s] after each chunk of at most :data:`MAX_CHUNK` periods.

    Returns
    -------
    Simulation

    Examples
    --------
    Continuous slip-slip at kappa = 4 on the paper's motor: v̄∞ of eq. (57) and p_0.99 = 11.

    >>> from calc.signals import ideal_signal
    >>> acc = (123.9877257142857, -123.9877257142857, 112.7161142857143, -112.7161142857143)
    >>> signal = ideal_signal(Mode.CONTINUOUS_SLIP_SLIP, 25e-6, 4 * acc[0], *acc[2:])
    >>> result = simulate(signal, acc)
    >>> round(result.velocity * 1e3, 4), result.startup_periods(), round(result.smoothness, 3)
    (87.6835, 11, 4.9)
    """
    return _simulate(signal, accelerations, q, periods, max_periods, record, progress, None)


def simulate_startup(
    signal: DriveSignal,
    accelerations: Accelerations | tuple[float, float, float, float],
    *,
    q: float = 0.99,
    criterion: Criterion = "paper",
    max_periods: int = MAX_PERIODS,
) -> Simulation:
    """Simulate a drive signal from rest until its start-up by ``criterion`` is reached:
    what a comparison of signals needs.

    The steady state and p_q by ``criterion`` are those of :func:`simulate`, which goes on
    to the other criterion's p_q and to convergence, up to ten times p_q (in the 1 MHz
    study of the paper's motor, more than half of the periods it simulated came after
    p_q). This stops at the end of the chunk of periods in which p_q falls, after the
    first chunk where the slider makes no headway (it has no p_q), and at ``max_periods``
    where the start-up takes longer. The segments are not kept (``record=False``).

    Examples
    --------
    >>> from calc.signals import ideal_signal
    >>> acc = (123.9877257142857, -123.9877257142857, 112.7161142857143, -112.7161142857143)
    >>> signal = ideal_signal(Mode.CONTINUOUS_SLIP_SLIP, 25e-6, 4 * acc[0], *acc[2:])
    >>> result = simulate_startup(signal, acc)
    >>> round(result.velocity * 1e3, 4), result.startup_periods(), result.simulated_periods
    (87.6835, 11, 24)
    """
    return _simulate(signal, accelerations, q, None, max_periods, False, None, criterion)


def _simulate(
    signal: DriveSignal,
    accelerations: Accelerations | tuple[float, float, float, float],
    q: float,
    periods: int | None,
    max_periods: int,
    record: bool,
    progress: Callable[[int, float], None] | None,
    until: Criterion | None,
) -> Simulation:
    """:func:`simulate`, or with ``until`` :func:`simulate_startup` by that criterion."""
    simulator = Simulator(signal, accelerations)
    wanted = max(periods or 0, 1)
    chunk = max(wanted, 8)
    stats_parts: list[PeriodStats] = []
    segment_parts: list[Segments] = []
    velocity, mode, position = 0.0, None, 0.0
    done = 0
    steady: Steady | None = None
    result: Simulation | None = None
    while done < max_periods:
        count = min(chunk, max_periods - done)
        stats, segments, (velocity, carried, position) = simulator.run(
            count, velocity, mode=mode, record=record, first_period=done, position=position
        )
        mode = carried
        stats_parts.append(stats)
        segment_parts.append(segments)
        done += count
        all_stats = PeriodStats(
            *(np.concatenate(parts) for parts in zip(*stats_parts, strict=True))
        )
        if steady is None:
            steady = steady_state(simulator, all_stats.start_velocity, velocity)
        # the first chunk's segments stand in (nothing reads them before the end, where
        # they are joined once): joining them after every chunk took a tenth of a run of
        # 100 000 periods
        result = Simulation(
            signal, simulator.friction, q, all_stats, segment_parts[0], steady, periods
        )
        if progress is not None:
            progress(done, float(stats.displacement[-1]) / signal.period)
        if until is not None and (not result.moves or result.startup_periods(until) is not None):
            break
        started = [result.startup_periods(c) for c in ("paper", "exact")]
        if not result.moves or None not in started:
            # a slow approach is not followed to 1e-9 for ever: converged_period says
            longest = max(MIN_FOLLOW, FOLLOW * max(p or 1 for p in started))
            if (result.converged_period is not None or done >= longest) and done >= wanted:
                break
        chunk = min(2 * chunk, max(wanted, MAX_CHUNK))
    assert result is not None
    joined = Segments(*(np.concatenate(parts) for parts in zip(*segment_parts, strict=True)))
    return replace(result, segments=joined)


def discrete_dwell(
    mode: Mode,
    stroke: float,
    rod_acceleration: float,
    pullback_time: float,
    accelerations: Accelerations | tuple[float, float, float, float],
) -> float:
    """The rest after a finite pull-back that lets the slider, started from rest, stop.

    The discrete modes wait for the slider to come to rest before the next acceleration
    phase (sections 4.1 and 4.4 of [1]); with a finite pull-back the time it needs is
    not in closed form, so one period is simulated with a rest long enough for any
    slider (its speed never exceeds the rod's peak velocity v_a; a_d^- stops it within
    v_a/|a_d^-| going forwards, and a_d^+ within v_a/a_d^+ going backwards, as a long
    pull-back can leave it), and the rest is cut where it stops.

    Returns
    -------
    float
        The dwell [s], 0 if the slider is at rest when the pull-back ends.
    """
    f = Friction.of(accelerations)
    draft = pullback_signal(mode, stroke, rod_acceleration, pullback_time)
    v_a = float(np.max(np.abs(draft.velocity)))
    longest = 2.0 * (v_a / min(f.ad_plus, -f.ad_minus) + pullback_time)
    trial = pullback_signal(mode, stroke, rod_acceleration, pullback_time, dwell=longest)
    segments = Simulator(trial, f).run(1)[1]
    active = draft.period
    moving = segments.end[~segments.stuck | (segments.end <= active)]
    stop = float(np.max(moving)) if len(moving) else active
    if stop >= trial.period * (1 - 1e-12):
        raise RuntimeError("the slider does not come to rest after the pull-back")
    return max(stop - active, 0.0)
