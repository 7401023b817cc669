"""Contact force and the four characteristic accelerations of an inertia motor.

Section 2.3 of [1]: with constant gravity, orientation and friction coefficients the
break-away acceleration a_0 and the sliding acceleration a_d of the slider can take two
values each, a_0^+ > 0 > a_0^- and a_d^+ > 0 > a_d^-.  Every mode formula of table 2 is
written in these four numbers.

References
----------
.. [1] M. Hunstig, T. Hemsel, W. Sextro, "Stick-slip and slip-slip operation of
   piezoelectric inertia drives - Part I: Ideal excitation", Sensors and Actuators A.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


class Accelerations(NamedTuple):
    """The characteristic accelerations of eqs. (6)-(9) [m/s^2]."""

    a0_plus: FloatArray
    a0_minus: FloatArray
    ad_plus: FloatArray
    ad_minus: FloatArray


def contact_force(
    additional_force: ArrayLike,
    slider_mass: ArrayLike,
    gravity: ArrayLike,
    orientation: ArrayLike,
) -> FloatArray:
    r"""Normal contact force between rod and slider.

    .. math:: F_c = F_M - m_S g \cos\gamma

    The slider hangs below the rod, so its weight pulls it off the rod; the additional
    force F_M (a magnet, a spring) presses it on.

    Parameters
    ----------
    additional_force : array_like
        Additional normal force F_M [N].
    slider_mass : array_like
        Slider mass m_S [kg].
    gravity : array_like
        Gravitational acceleration g [m/s^2].
    orientation : array_like
        Angle of rod orientation gamma [rad]; 0 for a horizontal rod.

    Returns
    -------
    numpy.ndarray
        Contact force F_c [N]; not positive means the slider lifts off the rod.

    Notes
    -----
    Section 2.2 of [1], below eq. (3).

    Examples
    --------
    >>> float(contact_force(1.0, 1.4e-3, 9.81, 0.0))
    0.986266
    """
    f_m = np.asarray(additional_force, dtype=float)
    m_s = np.asarray(slider_mass, dtype=float)
    cos = incline(orientation)[1]
    f_c: FloatArray = f_m - m_s * np.asarray(gravity, dtype=float) * cos  # sec. 2.2
    return f_c


def incline(orientation: ArrayLike) -> tuple[FloatArray, FloatArray]:
    r"""sin(gamma) and cos(gamma) of the rod's orientation, exact at the quarter turns.

    An angle within 4 ulp of pi (1.8e-15 rad, 1e-13 deg) of a multiple of 90 deg, up to
    two turns either way, is taken as that multiple, whose sine and cosine are 0 and
    +-1: the rounding of pi makes numpy's sin(180 deg) 1.2e-16 and cos(100 grad)
    -1.6e-16, which would tell a horizontal rod's two directions apart and give a
    vertical rod's slider a weight across the rod.

    Parameters
    ----------
    orientation : array_like
        Angle of rod orientation gamma [rad].

    Returns
    -------
    tuple of numpy.ndarray
        sin(gamma) and cos(gamma) [-].

    Examples
    --------
    >>> [float(x) for x in incline(np.pi)], [float(x) for x in incline(np.pi / 6)]
    ([0.0, -1.0], [0.49999999999999994, 0.8660254037844387])
    """
    gamma = np.asarray(orientation, dtype=float)
    if gamma.ndim == 0:  # a motor's angle: in math, 0.3 us where numpy takes 15
        angle = float(gamma)
        if not abs(angle) <= _TURNS:  # beyond, or nan: numpy's (nan for inf, as numpy)
            return np.sin(gamma), np.cos(gamma)
        if abs(angle - (n := round(angle / _QUARTER)) * _QUARTER) <= _NEAR:
            return np.asarray(_QUARTER_SIN[n % 4]), np.asarray(_QUARTER_COS[n % 4])
        return np.asarray(math.sin(angle)), np.asarray(math.cos(angle))
    with np.errstate(invalid="ignore"):  # nan and inf are no quarter turn
        quarters = np.rint(gamma / _QUARTER)
        on = (np.abs(gamma - quarters * _QUARTER) <= _NEAR) & (np.abs(gamma) <= _TURNS)
    turn = (np.where(on, quarters, 0.0) % 4).astype(int)
    sin = np.where(on, np.choose(turn, _QUARTER_SIN), np.sin(gamma))
    cos = np.where(on, np.choose(turn, _QUARTER_COS), np.cos(gamma))
    return sin, cos


# sin and cos of the quarter turns 0, 90, 180 and 270 (-90) deg, and how near an angle is
# one of them to be taken as it; within two turns either way only: beyond, the rounding of
# k pi/2 outgrows that nearness (an angle of 1e308 would be a quarter turn at random)
_QUARTER, _NEAR, _TURNS = math.pi / 2, 4 * math.ulp(math.pi), 4 * math.pi
_QUARTER_SIN, _QUARTER_COS = (0.0, 1.0, 0.0, -1.0), (1.0, 0.0, -1.0, 0.0)


def characteristic_accelerations(
    slider_mass: ArrayLike,
    contact_force: ArrayLike,
    static_friction: ArrayLike,
    dynamic_friction: ArrayLike,
    gravity: ArrayLike,
    orientation: ArrayLike,
) -> Accelerations:
    r"""Break-away and sliding accelerations of the slider.

    .. math::
        a_0^\pm = -g \sin\gamma \pm \mu_0 F_c / m_S, \qquad
        a_d^\pm = -g \sin\gamma \pm \mu_d F_c / m_S

    Parameters
    ----------
    slider_mass : array_like
        Slider mass m_S [kg].
    contact_force : array_like
        Normal contact force F_c [N], from :func:`contact_force`.
    static_friction : array_like
        Coefficient of static friction mu_0 [-].
    dynamic_friction : array_like
        Coefficient of sliding friction mu_d [-].
    gravity : array_like
        Gravitational acceleration g [m/s^2].
    orientation : array_like
        Angle of rod orientation gamma [rad]. Movement in the negative direction is the
        mirror image: pass ``-gamma`` for it.

    Returns
    -------
    Accelerations
        a0_plus, a0_minus, ad_plus, ad_minus [m/s^2].

    Notes
    -----
    Eqs. (6)-(9) in [1]. A motor that can move both ways has a0+ > 0 > a0- and
    ad+ > 0 > ad- (section 2.3); the motor file loader enforces this.

    Examples
    --------
    >>> acc = characteristic_accelerations(1.4e-3, 0.986266, 0.176, 0.16, 9.81, 0.0)
    >>> [round(float(a), 3) for a in acc]
    [123.988, -123.988, 112.716, -112.716]
    """
    m_s = np.asarray(slider_mass, dtype=float)
    f_c = np.asarray(contact_force, dtype=float)
    along = -np.asarray(gravity, dtype=float) * incline(orientation)[0]
    stiction = np.asarray(static_friction, dtype=float) * f_c / m_s
    sliding = np.asarray(dynamic_friction, dtype=float) * f_c / m_s
    return Accelerations(
        a0_plus=along + stiction,  # eq. (6)
        a0_minus=along - stiction,  # eq. (7)
        ad_plus=along + sliding,  # eq. (8)
        ad_minus=along - sliding,  # eq. (9)
    )
