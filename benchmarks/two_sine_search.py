"""How close `inertia study`'s two-sine search comes to the fastest two-sine, and its cost.

For each bundled motor, each direction and limits F from 300 Hz to 50 kHz, the search
(:func:`calc.study.best_two_sine`, at F/2) is set against a reference that shares none of
its steps: a dense grid of ratios (log-spaced, 0.05 to 100) and phases, and Nelder-Mead
with tight tolerances from each of the grid's three best points. Printed per case: v̄∞
found, how far short of the reference it is (relative; negative: the search found more),
the signals simulated and the seconds taken; then the largest shortfall.

    python benchmarks/two_sine_search.py [--ratios N] [--phases N] [--limits N]
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import numpy as np
from scipy.optimize import minimize

from calc import study
from calc.motorfile import load_motor
from calc.signals import two_sine_signal
from calc.simulation import periodic_motion

ROOT = Path(__file__).resolve().parent.parent


def reference(stroke: float, frequency: float, acc: object, ratios: int, phases: int) -> float:
    """The highest v̄∞ of a dense grid, polished by Nelder-Mead from its three best points."""
    low, high = study.TWO_SINE_RATIO_RANGE

    def loss(point: np.ndarray) -> float:
        ratio = float(np.clip(point[0], low, high))
        signal = two_sine_signal(stroke, frequency, ratio, float(point[1]))
        return -periodic_motion(signal, acc).velocity

    grid = [
        (ratio, phase)
        for ratio in np.geomspace(0.05, high, ratios)
        for phase in np.linspace(-math.pi, math.pi, phases, endpoint=False)
    ]
    values = [loss(np.array(point)) for point in grid]
    best = min(values)
    for index in np.argsort(values)[:3]:
        ratio, phase = grid[index]
        simplex = [(ratio, phase), (ratio * 1.05, phase), (ratio, phase + 0.05)]
        found = minimize(
            loss,
            (ratio, phase),
            method="Nelder-Mead",
            options={
                "initial_simplex": simplex,
                "xatol": 1e-9,
                "fatol": 1e-14 * abs(best),
                "maxfev": 3000,
            },
        )
        best = min(best, float(found.fun))
    return -best


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ratios", type=int, default=40, help="reference grid: ratios")
    parser.add_argument("--phases", type=int, default=48, help="reference grid: phases")
    parser.add_argument("--limits", type=int, default=9, help="limits F from 300 Hz to 50 kHz")
    args = parser.parse_args()
    for option in ("ratios", "phases", "limits"):
        if getattr(args, option) < 1:
            parser.error(f"--{option} must be 1 or more")

    shortfalls = []
    for path in sorted((ROOT / "motors").glob("*.yaml")):
        motor = load_motor(path)
        for direction in ("positive", "negative"):
            acc = motor.accelerations(direction)
            stroke = float(motor.stroke)
            for limit in np.geomspace(300.0, 50e3, args.limits):
                counted = [0]
                simulate = study.periodic_motion

                def counting(*a: object, _sim=simulate, _n=counted) -> object:  # type: ignore[no-untyped-def]
                    _n[0] += 1
                    return _sim(*a)

                study.periodic_motion = counting  # type: ignore[assignment]
                start = time.perf_counter()
                ratio, phase, speed = study.best_two_sine(stroke, 0.5 * limit, acc)
                seconds = time.perf_counter() - start
                study.periodic_motion = simulate
                ref = reference(stroke, 0.5 * limit, acc, args.ratios, args.phases)
                short = 0.0 if ref == 0.0 else 1.0 - speed / ref
                shortfalls.append(short)
                print(
                    f"{path.stem:18} {direction:8} F = {limit:7.0f} Hz: "
                    f"v̄∞ {speed * 1e3:10.5f} mm/s at A_2/A_1 = {ratio:8.4f}, "
                    f"φ = {math.degrees(phase):7.2f}°; short by {short:+.1e}; "
                    f"{counted[0]} signals, {seconds:.2f} s",
                    flush=True,
                )
    print(f"largest shortfall of {len(shortfalls)} cases: {max(shortfalls):+.1e} of v̄∞")


if __name__ == "__main__":
    main()
