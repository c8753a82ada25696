"""Euler's equations of a rigid body, their exact torque-free solution, and scipy's integrators.

Everything here works in the body frame of principal axes: ``I = (I1, I2, I3)``
are the principal moments (in any order, kg m^2) and ``omega = (w1, w2, w3)`` the
body components of the angular velocity (rad/s). Euler's equations are

.. math::

    I_1 \\dot\\omega_1 = (I_2 - I_3)\\,\\omega_2\\omega_3 + N_1, \\quad
    I_2 \\dot\\omega_2 = (I_3 - I_1)\\,\\omega_3\\omega_1 + N_2, \\quad
    I_3 \\dot\\omega_3 = (I_1 - I_2)\\,\\omega_1\\omega_2 + N_3,

the body-frame form of :math:`\\mathbf N = \\dot{\\mathbf J}` with
:math:`\\mathbf J = \\mathbf I \\boldsymbol\\omega`.

Components of omega0 smaller than about ``1e-150 |omega0|`` (whose squares underflow)
are treated as zero by the exact solution and the period.

Time origin: in every function of this module ``omega0`` is the angular velocity
at ``t = 0``. The exact solution accepts any times (negative, unsorted); the
numerical solvers integrate forward from ``t = 0`` and need ``0 <= t[0] < t[1] < ...``.

Examples
--------
>>> import numpy as np
>>> I = np.array([1.0, 2.0, 3.0]); w0 = np.array([0.1, 1.0, 0.1])
>>> t = np.linspace(0.0, 20.0, 5)
>>> exact = torque_free_exact(I, w0, t)
>>> np.allclose(exact, solve_numeric(I, w0, t), atol=1e-9)
True
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np
from scipy.spatial.transform import Rotation

from ._kernels import euler as kernel
from ._rhs import ivp_rhs
from ._validation import (
    choice,
    increasing_times,
    positive_number,
    principal_moments_array,
    real_array,
    real_number,
)

__all__ = [
    "free_rhs",
    "euler_rhs",
    "kinetic_energy",
    "angular_momentum_norm",
    "torque_free_exact",
    "jacobi_parameters",
    "polhode_period",
    "solve_numeric",
    "orientation",
]

_IVP_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")


# --------------------------------------------------------------------------------------
# validation helpers (module-private)


def _omega(name: str, value: Any) -> np.ndarray:
    return real_array(name, value, shape=(3,))


def _forward_times(value: Any) -> np.ndarray:
    """Output times of the integrators: 0 <= t[0] < t[1] < ... (omega0 is the value at t = 0)."""
    return increasing_times("t", value, min_size=1, start_at_zero=True)


def free_rhs(I, torque=None) -> Callable[[float, np.ndarray], np.ndarray]:
    """Right-hand side ``f(t, omega)`` of Euler's equations for ``solve_ivp``, checked once.

    ``I`` and ``torque`` are checked here; the returned function trusts its
    arguments, so a call costs about a microsecond (``make bench`` measures it)
    instead of the tens of microseconds :func:`euler_rhs` spends checking every call.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    torque : None, array_like of shape (3,), or callable, optional
        Body-frame torque (N m): ``None`` for free motion, a constant vector, or
        ``torque(t, omega)`` returning a vector of shape (3,).

    Returns
    -------
    callable
        ``f(t, omega)`` -> ndarray (3,), ``d omega / dt`` (rad/s^2).

    Examples
    --------
    >>> from scipy.integrate import solve_ivp
    >>> f = free_rhs([1.0, 2.0, 2.0])
    >>> f(0.0, [1.0, 1.0, 1.0])
    array([ 0. ,  0.5, -0.5])
    >>> sol = solve_ivp(free_rhs([1.0, 2.0, 3.0], torque=[0.0, 0.0, 1.5]), (0, 2), [0.0, 0.0, 0.0])
    >>> sol.y[:, -1].round(12)   # constant torque about x3 spins it up at 1.5 / 3 rad/s^2
    array([0., 0., 1.])
    """
    moments = principal_moments_array("I", I)
    if torque is not None and not callable(torque):
        torque = real_array("torque", torque, shape=(3,))
    return ivp_rhs(moments, torque)


def euler_rhs(t, omega, I, torque=None) -> np.ndarray:
    """Right-hand side of Euler's equations, d omega / dt, checking every argument.

    For ``solve_ivp`` use :func:`free_rhs`, which checks ``I`` and ``torque`` once
    and returns a fast function; this one checks on every call.

    Parameters
    ----------
    t : float
        Time (s); passed to ``torque`` only.
    omega : array_like, shape (3,)
        Body-frame angular velocity (rad/s) along the principal axes.
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    torque : None, array_like of shape (3,), or callable, optional
        Body-frame torque (N m): ``None`` for free motion, a constant vector, or
        ``torque(t, omega)`` returning a vector of shape (3,).

    Returns
    -------
    ndarray, shape (3,)
        ``d omega / dt`` (rad/s^2) from ``I1 w1' = (I2 - I3) w2 w3 + N1`` and cyclic.

    Examples
    --------
    >>> euler_rhs(0.0, [1.0, 1.0, 1.0], [1.0, 2.0, 2.0])
    array([ 0. ,  0.5, -0.5])
    >>> euler_rhs(0.0, [0.0, 0.0, 0.0], [1.0, 2.0, 3.0], torque=[1.0, 2.0, 3.0])
    array([1., 1., 1.])
    """
    time = real_number("t", t)
    w = _omega("omega", omega)
    moments = principal_moments_array("I", I)
    if torque is None:
        n = np.zeros(3)
    elif callable(torque):
        n = real_array("torque(t, omega)", torque(time, w.copy()), shape=(3,))
    else:
        n = real_array("torque", torque, shape=(3,))
    return ivp_rhs(moments, n)(time, w)


def kinetic_energy(I, omega) -> np.ndarray | float:
    """Rotational kinetic energy T = (I1 w1^2 + I2 w2^2 + I3 w3^2) / 2 (J).

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2).
    omega : array_like, shape (..., 3)
        Body-frame angular velocities (rad/s); the last axis holds the components.

    Returns
    -------
    float or ndarray of shape (...)

    Examples
    --------
    >>> kinetic_energy([1.0, 2.0, 3.0], [1.0, 1.0, 1.0])
    3.0
    >>> kinetic_energy([1.0, 2.0, 3.0], [[1.0, 0.0, 0.0], [0.0, 0.0, 2.0]])
    array([0.5, 6. ])
    """
    moments = principal_moments_array("I", I)
    w = _omega_stack(omega)
    result = 0.5 * np.sum(moments * w * w, axis=-1)
    return float(result) if result.ndim == 0 else result


def angular_momentum_norm(I, omega) -> np.ndarray | float:
    """Magnitude ``|J| = |(I1 w1, I2 w2, I3 w3)|`` of the angular momentum (kg m^2/s).

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2).
    omega : array_like, shape (..., 3)
        Body-frame angular velocities (rad/s).

    Returns
    -------
    float or ndarray of shape (...)

    Examples
    --------
    >>> angular_momentum_norm([1.0, 2.0, 3.0], [0.0, 2.0, 1.0])
    5.0
    """
    moments = principal_moments_array("I", I)
    w = _omega_stack(omega)
    result = np.linalg.norm(moments * w, axis=-1)
    return float(result) if result.ndim == 0 else result


def _omega_stack(value: Any) -> np.ndarray:
    w = real_array("omega", value)
    if w.ndim == 0 or w.shape[-1] != 3:
        raise ValueError(f"omega must have shape (..., 3), got shape {w.shape}: {value!r}")
    return w


# --------------------------------------------------------------------------------------
# exact torque-free solution (Landau & Lifshitz, Mechanics, section 37)


class JacobiParameters(NamedTuple):
    """Parameters of omega(t) = (s_p a_p cn u, s_q a_q sn u, s_r a_r dn u), u = u0 + lam t.

    ``p, q, r`` are body-axis indices (0, 1, 2 for x1, x2, x3): ``q`` has the middle
    moment and ``r`` is the axis the polhode encircles (the dn component, which never
    changes sign). ``constant`` is true for a steady spin (then only ``amplitude``,
    omega0 itself, matters). Returned by :func:`jacobi_parameters`.
    """

    constant: bool
    p: int
    q: int
    r: int
    amplitude: np.ndarray  # a_k (rad/s) with its sign, indexed by the body axis k
    lam: float  # rad/s, > 0
    u0: float
    m: float
    m1: float  # 1 - m, computed without cancellation
    K: float  # complete elliptic integral K(m); inf on a separatrix


def torque_free_exact(I, omega0, t) -> np.ndarray:
    """Exact body-frame angular velocity of a free rigid body, by Jacobi elliptic functions.

    With the moments sorted so that ``q`` is the middle axis and ``r`` the axis the
    polhode encircles (the largest moment when ``|J|^2 > 2 T I_mid``, the smallest
    when ``|J|^2 < 2 T I_mid``), the solution is (Landau & Lifshitz, section 37)
    ``w_p = a_p cn(u|m)``, ``w_q = a_q sn(u|m)``, ``w_r = a_r dn(u|m)`` with
    ``u = u0 + lam t``. The phase ``u0 = F(phi0|m)`` (incomplete elliptic integral)
    makes ``omega(0) = omega0`` exactly, and the signs of the amplitudes follow
    from ``omega0`` and Euler's equations. Special cases are exact too:

    * steady spin about a principal axis: ``omega(t) = omega0``;
    * a symmetric body (two equal moments): ``m = 0``, uniform precession of omega
      about the symmetry axis at ``Omega = (I_r - I_p) w_r / I_p``;
    * a separatrix, ``|J|^2 = 2 T I_mid`` to a few rounding units: ``m = 1``,
      ``sn = tanh``, ``cn = dn = sech`` (the motion approaches steady spin about the
      middle axis as t -> +-inf).

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s), any signs.
    t : array_like, shape (n,)
        Times (s), any order and sign.

    Returns
    -------
    ndarray, shape (n, 3)
        omega(t) (rad/s), components in the order of ``I``.

    Examples
    --------
    >>> import numpy as np
    >>> w = torque_free_exact([1.0, 2.0, 3.0], [0.3, -1.0, 0.2], [0.0, 5.0])
    >>> np.allclose(w[0], [0.3, -1.0, 0.2])
    True

    A symmetric body precesses uniformly:

    >>> w = torque_free_exact([1.0, 1.0, 1.5], [1.0, 0.0, 2.0], [np.pi])
    >>> np.round(w, 12) + 0.0   # Omega = (1.5 - 1) * 2 / 1 = 1 rad/s: half a turn
    array([[-1.,  0.,  2.]])
    """
    moments = principal_moments_array("I", I)
    w0 = _omega("omega0", omega0)
    times = real_array("t", t, shape=(None,))
    return kernel.torque_free_exact(moments, w0, times)


def jacobi_parameters(I, omega0) -> JacobiParameters:
    """The elliptic parameters of the exact torque-free motion that starts at ``omega0``.

    The numbers behind :func:`torque_free_exact`, for a reader who wants to build on
    the closed form (for example the attitude in :mod:`thandle.poinsot`): which axis is which,
    the signed amplitudes ``a_k``, the rate ``lam`` and phase ``u0`` of
    ``u = u0 + lam t``, the parameter ``m`` (and ``m1 = 1 - m``) and the quarter
    period ``K(m)`` in ``u``.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s).

    Returns
    -------
    JacobiParameters
        ``omega_p = a_p cn u``, ``omega_q = a_q sn u``, ``omega_r = a_r dn u``, the
        amplitudes indexed by body axis.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy.special import ellipj
    >>> params = jacobi_parameters([1.0, 2.0, 3.0], [0.3, -1.0, 0.2])
    >>> params.p, params.q, params.r      # middle axis x2; the polhode goes round x3
    (0, 1, 2)
    >>> sn, cn, dn, _ = ellipj(params.u0, params.m)
    >>> axes = [params.p, params.q, params.r]
    >>> omega = np.empty(3)
    >>> omega[axes] = params.amplitude[axes] * [cn, sn, dn]
    >>> bool(np.allclose(omega, [0.3, -1.0, 0.2]))          # u = u0 gives omega0 back
    True
    """
    moments = principal_moments_array("I", I)
    w0 = _omega("omega0", omega0)
    return JacobiParameters(*kernel.jacobi_parameters(moments, w0))


def polhode_period(I, omega0) -> float:
    """Period (s) of the body-frame angular velocity vector omega(t) of free motion.

    This is ``4 K(m) / lam``, the period of the cn and sn components of
    :func:`torque_free_exact`. (The dn component, along the axis the polhode
    encircles, repeats twice as often, with period ``2 K / lam``; the vector as a
    whole, and the polhode curve traced by J, closes after ``4 K / lam``.)

    * On a separatrix (``|J|^2 = 2 T I_mid``, including steady spin about the
      middle axis) the period is ``numpy.inf``.
    * For a symmetric body it is the precession period ``2 pi / |Omega|``.
    * For steady spin about a stable principal axis omega does not move; the value
      returned is the limit of the period of nearby motions, the period
      ``2 pi / lam`` of small wobbles, ``lam^2 = w^2 (I_r - I_p)(I_r - I_q) / (I_p I_q)``.
      For a sphere, or spin about any axis in the equal-moment plane of a
      symmetric body, that limit is ``numpy.inf``.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity (rad/s), not zero.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        If ``omega0`` is the zero vector (no motion, no period).

    Examples
    --------
    >>> import numpy as np
    >>> round(polhode_period([1.0, 1.0, 1.5], [1.0, 0.0, 2.0]), 12) == round(2 * np.pi, 12)
    True
    >>> polhode_period([1.0, 2.0, 3.0], [0.0, 1.0, 0.0])
    inf
    """
    moments = principal_moments_array("I", I)
    w0 = _omega("omega0", omega0)
    if not np.any(w0):
        raise ValueError(f"omega0 must not be the zero vector (no motion has no period), got {omega0!r}")
    return kernel.polhode_period(moments, w0)


# --------------------------------------------------------------------------------------
# numerical integration


def solve_numeric(I, omega0, t, method="DOP853", rtol=1e-12, atol=1e-14) -> np.ndarray:
    """Integrate the torque-free Euler equations with ``scipy.integrate.solve_ivp``.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s).
    t : array_like, shape (n,)
        Output times (s), ``0 <= t[0] < t[1] < ...``; integration starts at t = 0.
    method : str, optional
        A ``solve_ivp`` method: 'RK45', 'RK23', 'DOP853', 'Radau', 'BDF' or 'LSODA'.
    rtol, atol : float, optional
        Positive tolerances passed to ``solve_ivp`` (atol in rad/s).

    Returns
    -------
    ndarray, shape (n, 3)
        omega(t) (rad/s).

    Examples
    --------
    >>> w = solve_numeric([1.0, 2.0, 3.0], [1.0, 0.0, 0.0], [0.0, 1.0])
    >>> w[-1]
    array([1., 0., 0.])
    """
    moments = principal_moments_array("I", I)
    w0 = _omega("omega0", omega0)
    times = _forward_times(t)
    method = choice("method", method, _IVP_METHODS)
    rtol = positive_number("rtol", rtol)
    atol = positive_number("atol", atol)
    return kernel.solve_numeric(moments, w0, times, method, rtol, atol)


def orientation(I, omega0, t, rtol=1e-12, atol=1e-14) -> tuple[Rotation, np.ndarray]:
    """Attitude of the free body, integrated together with its angular velocity.

    The state is ``(omega, q)`` with ``q`` the unit quaternion of the rotation R
    taking body components to space components (``v_space = R v_body``), scalar
    last as in scipy. It obeys Euler's equations and ``dq/dt = q (x) (0, omega) / 2``
    (quaternion product, omega in body components); ``q`` is renormalized in the
    right-hand side and at output. ``R(0)`` is the identity, so the space frame
    coincides with the body frame at t = 0 and the space-frame angular momentum
    ``R(t) I omega(t)`` stays equal to ``I omega0``.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s).
    t : array_like, shape (n,)
        Output times (s), ``0 <= t[0] < t[1] < ...``.
    rtol, atol : float, optional
        Positive tolerances for ``solve_ivp`` (DOP853).

    Returns
    -------
    rotation : scipy.spatial.transform.Rotation
        ``n`` rotations, body -> space.
    omega : ndarray, shape (n, 3)
        Body-frame angular velocity (rad/s).

    Examples
    --------
    >>> import numpy as np
    >>> R, w = orientation([1.0, 2.0, 3.0], [0.0, 0.0, 1.0], [0.0, np.pi / 2])
    >>> np.round(R[-1].as_rotvec(), 10) + 0.0   # a quarter turn about x3
    array([0.        , 0.        , 1.57079633])
    """
    moments = principal_moments_array("I", I)
    w0 = _omega("omega0", omega0)
    times = _forward_times(t)
    rtol = positive_number("rtol", rtol)
    atol = positive_number("atol", atol)
    return kernel.orientation(moments, w0, times, rtol, atol)
