"""hypothesis strategies: random valid motors and their characteristic accelerations."""

from __future__ import annotations

import math

from hypothesis import assume
from hypothesis import strategies as st

from calc.motor import Motor


@st.composite
def motors(draw: st.DrawFn, incline: bool = True) -> Motor:
    """A motor that passes the loader's physics checks, from mm to cm scale."""
    slider = draw(st.floats(1e-4, 0.1))  # kg
    force = draw(st.floats(1e-3, 50.0))  # N
    mu_d = draw(st.floats(0.02, 1.0))
    mu_0 = mu_d * draw(st.floats(1.0, 2.0))
    # subnormal angles (1e-310 deg) are a level rod in every digit but ill-condition the
    # inversions of sizing near a_d^- -> 0; they say nothing a level rod does not
    gamma = draw(st.floats(-80.0, 80.0, allow_subnormal=False)) if incline else 0.0  # deg
    stroke = draw(st.floats(1e-7, 1e-3))  # m
    g = 9.81
    normal = force - slider * g * math.cos(math.radians(gamma))
    # keep clear of the edge of the bidirectional condition, where a_d+ -> 0
    assume(normal > 0 and mu_d * normal / slider > 1.05 * g * abs(math.sin(math.radians(gamma))))
    return Motor.model_validate(
        {
            "name": "random motor",
            "rod_mass": "1 g",
            "slider_mass": f"{slider!r} kg",
            "stroke": f"{stroke!r} m",
            "contact_force": f"{force!r} N",
            "friction": {"dynamic": mu_d, "static": mu_0},
            "orientation": f"{gamma!r} deg",
        }
    )


stick_kappas = st.floats(1e-3, 1.0)
slip_kappas = st.floats(1.0 + 1e-6, 50.0)
qs = st.floats(0.05, 0.999)
