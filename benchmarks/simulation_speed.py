"""The event-driven simulator against scipy.integrate.solve_ivp with events, and its speed
on band-limited signals.

    python benchmarks/simulation_speed.py [--periods N] [--repeat R]

1. Continuous slip-slip at kappa = 4 on the bundled motor, started from rest and run for
   N periods (default 60: the mean velocity is then within 1e-11 of v̄∞), simulated by
   `calc.simulation` and by a straightforward solve_ivp implementation of the same model
   (below, as a user would write it: one solve_ivp call per phase, the relative velocity
   as a terminal event). Both are compared with the closed forms of `calc.startup` and
   table 2: the mean velocity of every period, and v̄∞.
2. 1000 periods of the 5-harmonic Fourier series of the same ideal signal, in each mode:
   the whole run (signal, simulator, periods), with the copying of periods that repeat
   bit for bit, and the event loop alone with every period computed.

Times are the best of R runs (default 5).
"""

from __future__ import annotations

import argparse
import math
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from scipy.integrate import solve_ivp

from calc import signals
from calc.modes import Mode, indicators
from calc.motorfile import load_motor
from calc.signals import fourier_signal, ideal_signal
from calc.simulation import Simulator, simulate
from calc.startup import continuous_cycle, mean_velocities

MOTOR = Path(__file__).resolve().parent.parent / "motors" / "hunstig2013.yaml"


def solve_ivp_simulation(
    stroke: float, rod_acceleration: float, acc: Any, periods: int, rtol: float, atol: float
) -> np.ndarray:
    """Mean velocity of each period of continuous slip-slip, with solve_ivp and events.

    The rod follows x_R = a_R tau^2/2 in every period and jumps back at its end. The
    slider's state is (x_S, v_S); it slides with a_d+ or a_d- (sign of v_R - v_S) or
    sticks to the rod while a_R stays within [a0-, a0+]; a phase ends at the terminal
    event v_R - v_S = 0 (sliding) or at the end of the period.
    """
    a0p, a0m = float(acc.a0_plus), float(acc.a0_minus)
    adp, adm = float(acc.ad_plus), float(acc.ad_minus)
    period = math.sqrt(2.0 * stroke / rod_acceleration)
    means = np.empty(periods)
    x, v = 0.0, 0.0
    # from rest: the slider sticks if stiction can carry it, else the rod pulls ahead
    stuck = a0m <= rod_acceleration <= a0p
    sign = 1
    for p in range(periods):
        start_x, tau = x, 0.0
        while tau < period:
            if stuck:

                def rhs(t: float, y: np.ndarray) -> list[float]:
                    return [rod_acceleration * t, rod_acceleration]

                sol = solve_ivp(rhs, (tau, period), [x, v], rtol=rtol, atol=atol)
                x, v, tau = float(sol.y[0, -1]), float(sol.y[1, -1]), period
                continue
            a_s = adp if sign > 0 else adm

            def slide(t: float, y: np.ndarray, a_s: float = a_s) -> list[float]:
                return [y[1], a_s]

            def relative(t: float, y: np.ndarray) -> float:
                return rod_acceleration * t - y[1]

            relative.terminal = True  # type: ignore[attr-defined]
            relative.direction = -sign  # type: ignore[attr-defined]
            sol = solve_ivp(slide, (tau, period), [x, v], events=relative, rtol=rtol, atol=atol)
            x, v, tau = float(sol.y[0, -1]), float(sol.y[1, -1]), float(sol.t[-1])
            if sol.status == 1:  # the slider has reached the rod's velocity
                if a0m <= rod_acceleration <= a0p:
                    stuck = True
                else:
                    sign = 1 if rod_acceleration > a0p else -1
        means[p] = (x - start_x) / period
        # the pull-back: the rod starts again from rest, slower than the slider
        stuck, sign = False, -1
    return means


def solve_ivp_signal(signal: Any, acc: Any, periods: int, rtol: float, atol: float) -> np.ndarray:
    """Mean velocity of each period for any smooth drive signal, with solve_ivp and events.

    Stuck: x_S' = x_R'(t) until x_R'' leaves [a0-, a0+] (two terminal events); sliding:
    x_S'' = a_d+ or a_d- until x_R' - x_S' = 0 (terminal). The relative velocity of a
    Fourier signal changes sign several times a period, and solve_ivp only sees a sign
    change at the end of a step, so the step is limited to 1/16 of the highest harmonic's
    period (larger steps miss phases and give wrong velocities).
    """
    a0p, a0m = float(acc.a0_plus), float(acc.a0_minus)
    adp, adm = float(acc.ad_plus), float(acc.ad_minus)
    period = signal.period
    max_step = period / (16 * round(signal.highest_frequency * period))

    def rod(t: float) -> tuple[float, float]:
        _, v, a = signal.evaluate(t % period)
        return float(v), float(a)

    means = np.empty(periods)
    x, v, t = 0.0, 0.0, 0.0
    _, a = rod(0.0)
    stuck, sign = a0m <= a <= a0p, 1 if a > a0p else -1
    for p in range(periods):
        start_x, end = x, (p + 1) * period
        while t < end * (1 - 1e-15):
            if stuck:

                def carried(t: float, y: np.ndarray) -> list[float]:
                    return list(rod(t))

                def above(t: float, y: np.ndarray) -> float:
                    return rod(t)[1] - a0p

                def below(t: float, y: np.ndarray) -> float:
                    return rod(t)[1] - a0m

                above.terminal, above.direction = True, 1  # type: ignore[attr-defined]
                below.terminal, below.direction = True, -1  # type: ignore[attr-defined]
                sol = solve_ivp(
                    carried,
                    (t, end),
                    [x, v],
                    events=[above, below],
                    rtol=rtol,
                    atol=atol,
                    max_step=max_step,
                )
                x, v, t = float(sol.y[0, -1]), float(sol.y[1, -1]), float(sol.t[-1])
                if sol.status == 1:
                    stuck, sign = False, 1 if len(sol.t_events[0]) else -1
                continue
            a_s = adp if sign > 0 else adm

            def slide(t: float, y: np.ndarray, a_s: float = a_s) -> list[float]:
                return [y[1], a_s]

            def relative(t: float, y: np.ndarray) -> float:
                return rod(t)[0] - y[1]

            relative.terminal, relative.direction = True, -sign  # type: ignore[attr-defined]
            sol = solve_ivp(
                slide, (t, end), [x, v], events=relative, rtol=rtol, atol=atol, max_step=max_step
            )
            x, v, t = float(sol.y[0, -1]), float(sol.y[1, -1]), float(sol.t[-1])
            if sol.status == 1:
                _, a = rod(t)
                if a0m <= a <= a0p:
                    stuck = True
                else:
                    sign = 1 if a > a0p else -1
        means[p] = (x - start_x) / period
    return means


def best_of(runs: int, work: Callable[[], Any]) -> tuple[float, Any]:
    times, result = [], None
    for _ in range(runs):
        start = time.perf_counter()
        result = work()
        times.append(time.perf_counter() - start)
    return min(times), result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--periods", type=int, default=60)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    for option in ("periods", "repeat"):
        if getattr(args, option) < 1:
            parser.error(f"--{option} must be 1 or more")
    motor = load_motor(MOTOR)
    acc = motor.accelerations()
    stroke = float(motor.stroke)
    a0p, adp, adm = float(acc.a0_plus), float(acc.ad_plus), float(acc.ad_minus)
    mode, kappa = Mode.CONTINUOUS_SLIP_SLIP, 4.0
    a_r = kappa * a0p
    cycle = continuous_cycle(stroke, a_r, adp, adm)
    exact = mean_velocities(np.arange(1, args.periods + 1), cycle, "exact")
    closed = float(indicators(mode, stroke, a_r, adp, adm).velocity)

    def event_driven() -> np.ndarray:
        signal = ideal_signal(mode, stroke, a_r, adp, adm)
        stats = Simulator(signal, acc).run(args.periods, record=False)[0]
        return stats.displacement / signal.period

    def full() -> float:
        return simulate(ideal_signal(mode, stroke, a_r, adp, adm), acc).velocity

    ours, means = best_of(args.repeat, event_driven)
    whole, velocity = best_of(args.repeat, full)
    print(
        f"continuous slip-slip, kappa = {kappa:g}, {args.periods} periods from rest "
        f"(v̄∞ = {closed * 1e3:.6f} mm/s, table 2)"
    )
    print(
        f"  calc.simulation: {ours * 1e3:8.2f} ms, largest error of a period's mean "
        f"{np.max(np.abs(means / exact - 1)):.1e}, last period against v̄∞ "
        f"{abs(means[-1] / closed - 1):.1e}"
    )
    print(
        f"  calc.simulation.simulate (start-up, convergence, fixed point): {whole * 1e3:.2f} ms, "
        f"v̄∞ error {abs(velocity / closed - 1):.1e}"
    )
    for rtol, atol in ((1e-6, 1e-12), (1e-10, 1e-15), (1e-13, 1e-18)):
        theirs, reference = best_of(
            max(1, args.repeat // 2),
            lambda r=rtol, a=atol: solve_ivp_simulation(stroke, a_r, acc, args.periods, r, a),
        )
        print(
            f"  solve_ivp rtol={rtol:g}, atol={atol:g}: {theirs * 1e3:8.1f} ms "
            f"({theirs / ours:5.0f}x), largest error of a period's mean "
            f"{np.max(np.abs(reference / exact - 1)):.1e}, last period against v̄∞ "
            f"{abs(reference[-1] / closed - 1):.1e}"
        )
    fourier = fourier_signal(ideal_signal(mode, stroke, a_r, adp, adm), 5, stroke)
    count = 20
    ours, stats = best_of(args.repeat, lambda: Simulator(fourier, acc).run(count, record=False)[0])
    means = stats.displacement / fourier.period
    print(f"the same with its 5-harmonic Fourier series, {count} periods from rest")
    print(f"  calc.simulation: {ours * 1e3:8.2f} ms")
    for rtol, atol in ((1e-6, 1e-12), (1e-10, 1e-15)):
        theirs, reference = best_of(
            1, lambda r=rtol, a=atol: solve_ivp_signal(fourier, acc, count, r, a)
        )
        print(
            f"  solve_ivp rtol={rtol:g}, atol={atol:g}, steps of T/80: {theirs * 1e3:8.1f} ms "
            f"({theirs / ours:5.0f}x), largest difference of a period's mean from "
            f"calc.simulation {np.max(np.abs(reference / means - 1)):.1e}"
        )
    print("1000 periods of the 5-harmonic Fourier series (goal: under 50 ms)")
    for each in Mode:
        ideal = ideal_signal(each, stroke, (4.0 if each.slip_slip else 1.0) * a0p, adp, adm)

        def build_and_run(ideal: Any = ideal) -> Simulator:
            simulator = Simulator(fourier_signal(ideal, 5, stroke), acc)
            simulator.run(1000, record=False)
            return simulator

        total, simulator = best_of(args.repeat, build_and_run)
        loop, (computed, _, _) = best_of(
            args.repeat, lambda s=simulator: s.run(1000, record=False, repeat=False)
        )
        starts = computed.start_velocity.tolist()
        fresh = next((i for i, v in enumerate(starts) if v in starts[:i]), len(starts))
        phases = len(simulator.run(100, repeat=False)[1].start) / 100
        print(
            f"  {each.label:22} {total * 1e3:6.1f} ms in all ({fresh:4d} periods computed, then "
            f"they repeat); every period computed {loop * 1e3:6.1f} ms ({phases:.1f} phases a "
            f"period, {loop / (1000 * phases) * 1e6:.1f} µs a phase)"
        )
    many_harmonics(stroke, a0p, adp, adm, acc, args.repeat)


def many_harmonics(
    stroke: float, a0p: float, adp: float, adm: float, acc: Any, repeat: int
) -> None:
    """A 100-harmonic series at kappa = 1000, whose start-up takes some 23 000 periods:
    its value at a time summed by numpy, against Horner's scheme in Python."""
    ideal = ideal_signal(Mode.CONTINUOUS_SLIP_SLIP, stroke, 1000.0 * a0p, adp, adm)
    count = 200
    print(f"{count} periods of a 100-harmonic Fourier series, continuous slip-slip, kappa = 1000")
    default = signals.NUMPY_HARMONICS
    for label, threshold in (("numpy sum", default), ("Horner", 10**9)):
        signals.NUMPY_HARMONICS = threshold  # read as the signal is made
        fourier = fourier_signal(ideal, 100, stroke)
        simulator = Simulator(fourier, acc)
        took, (stats, segments, _) = best_of(repeat, lambda s=simulator: s.run(count))
        phases, last = len(segments.start) / count, stats.displacement[-1] / fourier.period
        print(
            f"  {label:9}: {took * 1e3:7.1f} ms, {took / count * 1e3:.2f} ms a period "
            f"({phases:.0f} phases), last period's mean {last:.12e} m/s"
        )
    signals.NUMPY_HARMONICS = default


if __name__ == "__main__":
    main()
