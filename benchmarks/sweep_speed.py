"""Throughput of the vectorized sweep against a plain-Python loop of the same formulas.

    python benchmarks/sweep_speed.py [--kappas N] [--loop-kappas M]

`calc.evaluation.sweep` evaluates all four modes at N kappas spread over 0.01..10 (each
kappa is valid for two modes); the loop does the same with `math` for M kappas, and its
rate is what N would cost. Figures are (kappa, mode) points per second, best of 3.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import numpy as np

from calc.evaluation import sweep
from calc.motorfile import load_motor

MOTOR = Path(__file__).resolve().parent.parent / "motors" / "hunstig2013.yaml"


def python_loop(kappas: list[float], stroke: float, a0p: float, adp: float, adm: float) -> int:
    """Table 2 and p_0.99 per point, scalar arithmetic only; returns the number of points."""
    points = 0
    q = 0.99
    for kappa in kappas:
        a_r = kappa * a0p
        dt1 = math.sqrt(2 * stroke / a_r)
        if kappa <= 1:
            modes = [
                (
                    math.sqrt(2 * stroke) * (1 / math.sqrt(a_r) - math.sqrt(a_r) / adm),
                    math.sqrt(stroke * a_r / 2),
                    0.5,
                    0.0,
                    0.0,
                ),
                (
                    dt1,
                    math.sqrt(stroke * a_r / 2) * (1 + a_r / (a_r - adm)),
                    0.5 - a_r / adm,
                    0.0,
                    a_r / (a_r - adm),
                ),
            ]
        else:
            modes = [
                ((1 - adp / adm) * dt1, adp * math.sqrt(stroke / (2 * a_r)), 0.5, 0.0, 0.0),
                (
                    dt1,
                    adp * (adm - 2 * a_r) / (adm - adp) * math.sqrt(stroke / (2 * a_r)),
                    0.5 - a_r / adm,
                    (a_r - adp) / (a_r - adm),
                    a_r / (a_r - adm),
                ),
            ]
        for period, velocity, smoothness, r, rho in modes:
            deficit = (r + rho) / (1 + rho)
            p = 1
            while deficit > 1 - q:
                deficit *= r
                p += 1
            _ = (period, velocity * period, velocity, smoothness, p, p * period)
            points += 1
    return points


def best_of(runs: int, work) -> float:  # type: ignore[no-untyped-def]
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        work()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--kappas", type=int, default=1_000_000)
    parser.add_argument("--loop-kappas", type=int, default=100_000)
    args = parser.parse_args()
    for option in ("kappas", "loop_kappas"):
        if getattr(args, option) < 1:
            parser.error(f"--{option.replace('_', '-')} must be 1 or more")
    motor = load_motor(MOTOR)
    acc = motor.accelerations()
    kappas = np.linspace(0.01, 10.0, args.kappas)
    seconds = best_of(3, lambda: sweep(motor, kappas))
    points = sum(len(c.kappa) for c in sweep(motor, kappas).curves)
    loop_kappas = np.linspace(0.01, 10.0, args.loop_kappas).tolist()
    loop_seconds = best_of(
        3,
        lambda: python_loop(
            loop_kappas,
            float(motor.stroke),
            float(acc.a0_plus),
            float(acc.ad_plus),
            float(acc.ad_minus),
        ),
    )
    loop_points = 2 * args.loop_kappas
    print(
        f"sweep(): {args.kappas:,} kappas = {points:,} (kappa, mode) points in "
        f"{seconds * 1e3:.0f} ms: {points / seconds:,.0f} points/s"
    )
    print(
        f"plain-Python loop: {loop_points:,} points in {loop_seconds * 1e3:.0f} ms: "
        f"{loop_points / loop_seconds:,.0f} points/s "
        f"({args.kappas:,} kappas would take {loop_seconds * args.kappas / args.loop_kappas:.1f} s)"
    )
    print(f"speed-up: {(points / seconds) / (loop_points / loop_seconds):.0f}x")


if __name__ == "__main__":
    main()
