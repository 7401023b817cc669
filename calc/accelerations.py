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
    f_c: FloatArray = f_m - m_s * np.asarray(gravity, dtype=float) * np.cos(orientation)  # sec. 2.2
    return f_c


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
    incline = -np.asarray(gravity, dtype=float) * np.sin(orientation)
    stiction = np.asarray(static_friction, dtype=float) * f_c / m_s
    sliding = np.asarray(dynamic_friction, dtype=float) * f_c / m_s
    return Accelerations(
        a0_plus=incline + stiction,  # eq. (6)
        a0_minus=incline - stiction,  # eq. (7)
        ad_plus=incline + sliding,  # eq. (8)
        ad_minus=incline - sliding,  # eq. (9)
    )
