"""An independent reference: the motion of eqs. (2)-(3) under the four ideal drive signals.

It knows nothing of table 2 or of calc.startup. Between events every acceleration is
constant, so the slider's motion is a chain of parabolas and each event time is found in
closed form: the relative velocity reaching zero (the slider sticks, or slides on the
other way when the rod's acceleration is beyond a0+/a0-), break-away, the pull-back (the
rod jumps back to x_R = 0, where it is at rest) and, in the discrete modes, the end of the
dwell when the slider is at rest. Each period is summarised by its duration, displacement
and velocity extremes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from calc.accelerations import Accelerations


@dataclass
class Period:
    duration: float
    displacement: float
    v_min: float
    v_max: float
    stuck: float
    """Time the slider sticks to the rod [s]."""

    @property
    def mean(self) -> float:
        """Displacement / T."""
        return self.displacement / self.duration

    @property
    def paper_mean(self) -> float:
        """(v_max + v_min)/2, criterion (60) of the paper."""
        return 0.5 * (self.v_min + self.v_max)


class _Slider:
    def __init__(self, acc: Accelerations) -> None:
        self.a0p, self.a0m = float(acc.a0_plus), float(acc.a0_minus)
        self.adp, self.adm = float(acc.ad_plus), float(acc.ad_minus)
        self.v = 0.0
        self.sliding = 0  # 0: stuck to the rod; +1/-1: the sign of v_rod - v_slider
        self.travel = 0.0
        self.stuck = 0.0
        self.low = self.high = 0.0

    def run(self, duration: float, rod_a: float) -> float:
        """Advance over a segment where the rod starts at rest and accelerates with rod_a.

        With duration = inf the segment (the dwell of a discrete mode) ends as soon as
        the slider sticks. Returns the time spent.
        """
        t = 0.0
        while t < duration:
            if self.sliding == 0:
                if self.a0m <= rod_a <= self.a0p:
                    if math.isinf(duration):
                        return t
                    a, end, grips = rod_a, duration, False
                else:  # break-away: the rod pulls ahead or falls behind
                    self.sliding = 1 if rod_a > self.a0p else -1
                    continue
            else:
                a = self.adp if self.sliding > 0 else self.adm
                relative = rod_a * t - self.v
                closing = rod_a - a
                grip = t - relative / closing if relative * closing < 0 else math.inf
                end, grips = min(duration, grip), grip < duration
            if math.isinf(end):
                raise RuntimeError("the slider never stops")
            dt = end - t
            if self.sliding == 0:
                self.stuck += dt
            self.travel += self.v * dt + 0.5 * a * dt * dt
            self.v = rod_a * end if grips else self.v + a * dt
            t = end
            self.low, self.high = min(self.low, self.v), max(self.high, self.v)
            if grips:
                self.sliding = 0
        return t

    def pull_back(self) -> None:
        """The rod jumps back to rest in no time; the slider keeps its velocity."""
        self.sliding = -1 if self.v > 0 else (1 if self.v < 0 else 0)


def simulate(
    mode: str, stroke: float, rod_acceleration: float, acc: Accelerations, periods: int
) -> list[Period]:
    """Simulate ``periods`` periods of ``mode`` (a calc.modes.Mode value) from rest."""
    slider = _Slider(acc)
    dt1 = math.sqrt(2.0 * stroke / rod_acceleration)
    result = []
    for _ in range(periods):
        slider.travel = slider.stuck = 0.0
        slider.low = slider.high = slider.v
        time = slider.run(dt1, rod_acceleration)
        slider.pull_back()
        if mode.startswith("discrete"):
            time += slider.run(math.inf, 0.0)
        result.append(Period(time, slider.travel, slider.low, slider.high, slider.stuck))
    return result
