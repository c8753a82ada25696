r"""The rigid body as a Lagrangian system: Euler angles and the symmetric top.

Euler angles are Z-X-Z: :math:`\phi` (precession), :math:`\theta` (nutation),
:math:`\psi` (spin), and ``R = Rz(phi) Rx(theta) Rz(psi)`` takes body components to
space components (scipy: ``Rotation.from_euler("ZXZ", [phi, theta, psi])``). The
body components of the angular velocity are

.. math::

    \boldsymbol\omega = (\dot\phi\sin\theta\sin\psi + \dot\theta\cos\psi,\;
    \dot\phi\sin\theta\cos\psi - \dot\theta\sin\psi,\;
    \dot\phi\cos\theta + \dot\psi).

The heavy symmetric top stands on a fixed tip: ``I1`` is its transverse moment
*about the tip*, ``I3`` the moment about its figure axis, and ``mgl`` the weight
times the distance from the tip to the centre of mass. Its Lagrangian is

.. math::

    L = \tfrac12 I_1(\dot\theta^2 + \dot\phi^2\sin^2\theta)
      + \tfrac12 I_3(\dot\psi + \dot\phi\cos\theta)^2 - mgl\cos\theta ,

``phi`` and ``psi`` are cyclic, and their momenta
``p_phi = I1 phidot sin^2 theta + p_psi cos theta`` and ``p_psi = I3 omega3`` are
conserved, together with the energy. With ``u = cos theta`` the energy gives
``udot^2 = f(u)``, a cubic whose two roots in ``[-1, 1]`` are the turning points of
the nutation (:func:`nutation_bounds`, :func:`nutation_period`).

Examples
--------
>>> import numpy as np
>>> theta_min, theta_max = nutation_bounds(1.0, 0.5, 1.0, 0.5, 0.0, 10.0)
>>> bool(theta_min == 0.5), bool(0.5 < theta_max < 0.6)
(True, True)
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import sympy as sp
from scipy.special import ellipk

from ._kernels import top as kernel
from ._validation import flag, nonnegative_number, positive_number, real_array, real_number

__all__ = [
    "body_angular_velocity",
    "euler_angle_lagrangian",
    "heavy_top_rhs",
    "heavy_top_energy",
    "nutation_bounds",
    "nutation_period",
    "solve_heavy_top",
]

#: The figure axis may not come closer than this to a pole (rad) in :func:`solve_heavy_top`.
POLE_MARGIN = kernel.POLE_MARGIN

_T = sp.Symbol("t")
_ANGLES = tuple(sp.Function(name)(_T) for name in ("phi", "theta", "psi"))


# --------------------------------------------------------------------------------------
# argument checks (check_top_arguments is shared with thandle.plotting.top)


def _angle_argument(name: str, value: Any):
    """A real number or array (finite), or a sympy expression."""
    if isinstance(value, sp.Basic):
        if value.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
            raise ValueError(f"{name} must be finite, got {value!r}")
        return value
    return real_array(name, value)


def _moment(name: str, value: Any):
    """A positive number, or a sympy expression not known to be non-positive."""
    if isinstance(value, sp.Basic):
        if not isinstance(value, sp.Expr) or value.has(sp.nan, sp.zoo, sp.oo, -sp.oo) or value.is_nonpositive:
            raise ValueError(f"{name} must be a positive moment of inertia, got {value!r}")
        return value
    return positive_number(name, value)


def _top_moments(I1: Any, I3: Any) -> tuple[float, float]:
    """I1 (about the tip) and I3 of a symmetric top; a real body has I3 <= 2 I1."""
    I1 = positive_number("I1", I1)
    I3 = positive_number("I3", I3)
    if I3 > 2.0 * I1 * (1.0 + 1e-12):
        raise ValueError(
            f"I3 must not exceed 2 I1 (triangle inequality of a rigid body), got I3={I3!r}, I1={I1!r}"
        )
    return I1, I3


def _polar_angle(name: str, value: Any) -> float:
    """An angle strictly between 0 and pi, where the Euler angles are regular."""
    angle = real_number(name, value)
    if not 0.0 < angle < math.pi:
        raise ValueError(
            f"{name} must lie strictly between 0 and pi (rad), where the Euler angles are regular,"
            f" got {value!r}"
        )
    return angle


def check_top_arguments(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0):
    """The checked initial state of a heavy top, as a tuple in the order of the arguments."""
    I1, I3 = _top_moments(I1, I3)
    mgl = nonnegative_number("mgl", mgl)
    theta0 = _polar_angle("theta0", theta0)
    return (
        I1,
        I3,
        mgl,
        theta0,
        real_number("phidot0", phidot0),
        real_number("psidot0", psidot0),
        real_number("thetadot0", thetadot0),
    )


# --------------------------------------------------------------------------------------
# Euler angles


def _body_omega(phi, theta, psi, phidot, thetadot, psidot, lib):
    return (
        phidot * lib.sin(theta) * lib.sin(psi) + thetadot * lib.cos(psi),
        phidot * lib.sin(theta) * lib.cos(psi) - thetadot * lib.sin(psi),
        phidot * lib.cos(theta) + psidot,
    )


def body_angular_velocity(phi, theta, psi, phidot, thetadot, psidot) -> np.ndarray:
    r"""Body components of the angular velocity from Z-X-Z Euler angles and their rates.

    Parameters
    ----------
    phi, theta, psi : float, array_like or sympy expression
        Precession, nutation and spin angles (rad).
    phidot, thetadot, psidot : float, array_like or sympy expression
        Their time derivatives (rad/s).

    Returns
    -------
    ndarray, shape (..., 3)
        ``(omega1, omega2, omega3)`` in rad/s, the numeric arguments broadcast
        against each other (last axis: the components). If any argument is a sympy
        expression, an object array of three sympy expressions.

    Examples
    --------
    >>> body_angular_velocity(0.0, 0.5, 0.0, 2.0, 0.0, 1.0).round(6)
    array([0.      , 0.958851, 2.755165])
    >>> import sympy as sp
    >>> th, ps, pd = sp.symbols("theta psi phidot")
    >>> body_angular_velocity(0, th, ps, pd, 0, 0)[0]
    phidot*sin(psi)*sin(theta)
    """
    names = ("phi", "theta", "psi", "phidot", "thetadot", "psidot")
    values = [_angle_argument(n, v) for n, v in zip(names, (phi, theta, psi, phidot, thetadot, psidot))]
    if any(isinstance(v, sp.Basic) for v in values):
        if any(isinstance(v, np.ndarray) and v.ndim > 0 for v in values):
            raise TypeError(
                "body_angular_velocity: sympy expressions mix only with scalars, got arrays in "
                + ", ".join(n for n, v in zip(names, values) if isinstance(v, np.ndarray) and v.ndim)
            )
        sym = [v if isinstance(v, sp.Basic) else sp.nsimplify(float(v)) for v in values]
        out = np.empty(3, dtype=object)
        out[:] = _body_omega(*sym, sp)
        return out
    try:
        arrays = np.broadcast_arrays(*values)
    except ValueError as error:
        raise ValueError(
            "phi, theta, psi, phidot, thetadot, psidot must broadcast against each other, got shapes "
            + ", ".join(str(np.shape(v)) for v in values)
        ) from error
    return np.stack(_body_omega(*arrays, np), axis=-1)


def euler_angle_lagrangian(I1, I2, I3) -> sp.Expr:
    r"""Kinetic energy of the free rigid body in Z-X-Z Euler angles, as a sympy expression.

    :math:`T = \tfrac12(I_1\omega_1^2 + I_2\omega_2^2 + I_3\omega_3^2)` with the body
    components of :func:`body_angular_velocity`; for a free body this is the
    Lagrangian (for ``I1 == I2`` written with ``omega1^2 + omega2^2 =
    phidot^2 sin^2 theta + thetadot^2``, so that ``psi`` visibly drops out). The angles are the
    functions ``phi(t)``, ``theta(t)``, ``psi(t)`` of
    the symbol ``t`` (recreate them as ``sympy.Function("theta")(sympy.Symbol("t"))``);
    ``phi`` does not appear (it is cyclic).

    Parameters
    ----------
    I1, I2, I3 : float or sympy expression
        Principal moments of inertia about body axes x1, x2, x3 (kg m^2), positive.
        Numbers must satisfy the triangle inequalities of a rigid body.

    Returns
    -------
    sympy.Expr
        T in joules (when the moments are in kg m^2 and time in s).

    Examples
    --------
    >>> import sympy as sp
    >>> L = euler_angle_lagrangian(1, 1, 2)
    >>> t = sp.Symbol("t")
    >>> phi, theta, psi = (sp.Function(n)(t) for n in ("phi", "theta", "psi"))
    >>> sp.simplify(L - (phi.diff(t)**2 * sp.sin(theta)**2 + theta.diff(t)**2) / 2
    ...             - (psi.diff(t) + phi.diff(t) * sp.cos(theta))**2)
    0
    """
    moments = [_moment(n, v) for n, v in zip(("I1", "I2", "I3"), (I1, I2, I3))]
    if not any(isinstance(m, sp.Basic) for m in moments):
        total = sum(moments)
        for name, m in zip(("I1", "I2", "I3"), moments):
            if m > total - m + 1e-12 * total:
                raise ValueError(
                    f"{name} must not exceed the sum of the other two moments (triangle inequality), "
                    f"got I1={I1!r}, I2={I2!r}, I3={I3!r}"
                )
        moments = [sp.nsimplify(m) for m in moments]
    return _lagrangian(*moments)


def _lagrangian(I1, I2, I3) -> sp.Expr:
    phi, theta, psi = _ANGLES
    w = _body_omega(phi, theta, psi, phi.diff(_T), theta.diff(_T), psi.diff(_T), sp)
    if sp.simplify(I1 - I2) == 0:  # symmetric: w1^2 + w2^2 = phidot^2 sin^2 theta + thetadot^2, psi drops out
        transverse = phi.diff(_T) ** 2 * sp.sin(theta) ** 2 + theta.diff(_T) ** 2
        return sp.Rational(1, 2) * (I1 * transverse + I3 * w[2] ** 2)
    return sp.Rational(1, 2) * (I1 * w[0] ** 2 + I2 * w[1] ** 2 + I3 * w[2] ** 2)


# --------------------------------------------------------------------------------------
# the heavy symmetric top


def heavy_top_rhs(t, state, I1, I3, mgl) -> np.ndarray:
    r"""Lagrange's equations of the heavy symmetric top as a first-order system.

    The state is ``(phi, theta, psi, phidot, thetadot, psidot)``; the accelerations
    are those of the Euler-Lagrange equations of the Lagrangian above:

    .. math::

        I_1\ddot\theta = I_1\dot\phi^2\sin\theta\cos\theta - I_3\omega_3\dot\phi\sin\theta
        + mgl\sin\theta,\quad
        \ddot\phi = \frac{(I_3\omega_3 - 2I_1\dot\phi\cos\theta)\dot\theta}{I_1\sin\theta},\quad
        \ddot\psi = \dot\phi\dot\theta\sin\theta - \ddot\phi\cos\theta .

    Parameters
    ----------
    t : float
        Time (s); the system is autonomous, ``t`` is not used.
    state : array_like, shape (6,)
        Angles (rad) and rates (rad/s); ``theta`` strictly between 0 and pi.
    I1 : float
        Transverse moment about the tip (kg m^2), positive.
    I3 : float
        Moment about the figure axis (kg m^2), positive, at most ``2 I1``.
    mgl : float
        Weight times tip-to-centre-of-mass distance (N m), zero or more.

    Returns
    -------
    ndarray, shape (6,)
        Time derivative of the state.

    Examples
    --------
    >>> import numpy as np
    >>> heavy_top_rhs(0.0, [0.0, np.pi / 2, 0.0, 0.0, 0.0, 0.0], 1.0, 0.5, 2.0)   # falls sideways
    array([0., 0., 0., 0., 2., 0.])
    """
    real_number("t", t)
    y = real_array("state", state, shape=(6,))
    _polar_angle("state[1] (theta)", y[1])
    I1, I3 = _top_moments(I1, I3)
    mgl = nonnegative_number("mgl", mgl)
    return _rhs6(y, I1, I3, mgl)


def _rhs6(y: np.ndarray, I1: float, I3: float, mgl: float) -> np.ndarray:
    _, theta, _, phidot, thetadot, psidot = y
    s, c = math.sin(theta), math.cos(theta)
    w3 = psidot + phidot * c
    thetaddot = phidot**2 * s * c - I3 * w3 * phidot * s / I1 + mgl * s / I1
    phiddot = (I3 * w3 - 2.0 * I1 * phidot * c) * thetadot / (I1 * s)
    psiddot = phidot * thetadot * s - phiddot * c
    return np.array([phidot, thetadot, psidot, phiddot, thetaddot, psiddot])


def heavy_top_energy(I1, I3, mgl, theta, phidot, thetadot, psidot):
    r"""Energy of the heavy symmetric top, ``T + mgl cos(theta)`` (J).

    Parameters
    ----------
    I1, I3 : float
        Moments about the tip, transverse and axial (kg m^2).
    mgl : float
        Weight times tip-to-centre-of-mass distance (N m), zero or more.
    theta, phidot, thetadot, psidot : float or array_like
        Nutation angle (rad) and the rates (rad/s), broadcast.

    Returns
    -------
    float or ndarray

    Examples
    --------
    >>> float(heavy_top_energy(1.0, 0.5, 2.0, 0.0, 0.0, 0.0, 2.0))   # sleeping: I3 w3^2 / 2 + mgl
    3.0
    """
    I1, I3 = _top_moments(I1, I3)
    mgl = nonnegative_number("mgl", mgl)
    theta, phidot, thetadot, psidot = (
        real_array(n, v)
        for n, v in zip(("theta", "phidot", "thetadot", "psidot"), (theta, phidot, thetadot, psidot))
    )
    try:
        np.broadcast_shapes(theta.shape, phidot.shape, thetadot.shape, psidot.shape)
    except ValueError as error:
        raise ValueError("theta, phidot, thetadot, psidot must broadcast against each other") from error
    energy = _energy(I1, I3, mgl, theta, phidot, thetadot, psidot)
    return float(energy) if np.ndim(energy) == 0 else energy


def _energy(I1, I3, mgl, theta, phidot, thetadot, psidot):
    w3 = psidot + phidot * np.cos(theta)
    return 0.5 * I1 * (thetadot**2 + (phidot * np.sin(theta)) ** 2) + 0.5 * I3 * w3**2 + mgl * np.cos(theta)


def nutation_bounds(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0=0.0) -> tuple[float, float]:
    r"""The two turning angles of the nutation of the heavy symmetric top (rad).

    From the conserved energy and momenta, :math:`u = \cos\theta` obeys
    :math:`\dot u^2 = f(u) = (1-u^2)(\alpha-\beta u) - (b-au)^2` with
    :math:`a = p_\psi/I_1`, :math:`b = p_\phi/I_1`, :math:`\beta = 2mgl/I_1` and
    :math:`\alpha = 2E'/I_1` (``E'`` the energy less the constant :math:`p_\psi^2/2I_3`).
    ``f`` is a cubic with ``f(u0) >= 0`` and ``f(+-1) <= 0``; its roots next to
    ``u0 = cos(theta0)`` are found by bracketing (no simulation).

    Parameters
    ----------
    I1 : float
        Transverse moment about the tip (kg m^2), positive.
    I3 : float
        Moment about the figure axis (kg m^2), positive, at most ``2 I1``.
    mgl : float
        Weight times tip-to-centre-of-mass distance (N m), zero or more.
    theta0 : float
        Initial nutation angle (rad), strictly between 0 and pi.
    phidot0, psidot0, thetadot0 : float, optional
        Initial rates (rad/s).

    Returns
    -------
    (theta_min, theta_max) : tuple of float
        ``theta_min <= theta0 <= theta_max`` (rad); equal for steady precession.

    Examples
    --------
    >>> tmin, tmax = nutation_bounds(1.0, 0.5, 1.0, 0.5, 0.0, 10.0)   # released from rest in phi
    >>> round(tmin, 12), round(tmax, 6)
    (0.5, 0.542863)
    """
    args = check_top_arguments(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0)
    low, high = kernel.bounds_u(*args)
    return _theta_of(high, args[3]), _theta_of(low, args[3])


def _theta_of(u: float, theta0: float) -> float:
    return theta0 if u == math.cos(theta0) else math.acos(min(1.0, max(-1.0, u)))


def nutation_period(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0=0.0) -> float:
    r"""Period of the nutation, the time for theta to go from one turning angle and back (s).

    With the roots ``u1 <= u2 <= u3`` of the cubic ``f`` (:func:`nutation_bounds`),
    ``T = 4 K(m) / sqrt(beta (u3 - u1))`` with ``m = (u2 - u1)/(u3 - u1)``; without
    gravity, ``f`` is quadratic and ``T = 2 pi / sqrt(alpha + a^2)``. For steady
    precession it is the period of small nutations about it.

    Parameters
    ----------
    I1, I3, mgl, theta0, phidot0, psidot0, thetadot0
        As in :func:`nutation_bounds`.

    Returns
    -------
    float
        Period (s); ``inf`` when the motion creeps up to an unstable steady state.

    Examples
    --------
    >>> round(nutation_period(1.0, 0.5, 0.0, 0.5, 0.0, 10.0), 10)   # free top: 2 pi I1 / |J|
    1.2566370614
    """
    args = check_top_arguments(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0)
    return _period(*args)


def _period(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0) -> float:
    c3, c2, c1, c0 = kernel.cubic(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0)
    u1, u2 = kernel.bounds_u(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0)
    if c3 == 0.0:
        return 2.0 * math.pi / math.sqrt(-c2)
    u3 = -c2 / c3 - u1 - u2
    m = (u2 - u1) / (u3 - u1)
    if m >= 1.0:
        return math.inf
    return 4.0 * float(ellipk(m)) / math.sqrt(c3 * (u3 - u1))


def solve_heavy_top(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0, t, rates=False) -> np.ndarray:
    r"""The motion of the heavy symmetric top from its Lagrangian, by DOP853.

    Uses the conserved momenta: ``p_phi`` and ``p_psi`` are fixed by the initial
    state and the rates follow from them,
    ``phidot = (p_phi - p_psi cos theta) / (I1 sin^2 theta)``,
    ``psidot = p_psi / I3 - phidot cos theta``, so both are conserved exactly;
    ``(phi, theta, psi, thetadot)`` are integrated with ``solve_ivp`` (DOP853,
    ``rtol=1e-12``), which keeps the energy to about ``1e-11`` relative over a hundred
    nutation periods. The angles start at ``phi = psi = 0``.

    The Euler angles are singular at ``theta = 0`` and ``pi`` (gimbal lock): a
    motion whose turning angles (:func:`nutation_bounds`) come within
    :data:`POLE_MARGIN` of a pole is refused with a ValueError; integrate the
    attitude with quaternions there (:func:`thandle.euler.orientation`).

    Parameters
    ----------
    I1 : float
        Transverse moment about the tip (kg m^2), positive.
    I3 : float
        Moment about the figure axis (kg m^2), positive, at most ``2 I1``.
    mgl : float
        Weight times tip-to-centre-of-mass distance (N m), zero or more.
    theta0 : float
        Initial nutation angle (rad), strictly between 0 and pi.
    phidot0, psidot0, thetadot0 : float
        Initial rates (rad/s).
    t : array_like, shape (n,)
        Output times (s), ``t[0] = 0 < t[1] < ...``.
    rates : bool, optional
        Also return the rates.

    Returns
    -------
    ndarray, shape (n, 3), or (n, 6) with ``rates``
        ``phi, theta, psi`` (rad) at the times ``t``, then ``phidot, thetadot, psidot`` (rad/s).

    Examples
    --------
    >>> import numpy as np
    >>> tmin, tmax = nutation_bounds(1.0, 0.5, 1.0, 0.5, 0.0, 10.0)
    >>> T = nutation_period(1.0, 0.5, 1.0, 0.5, 0.0, 10.0)
    >>> angles = solve_heavy_top(1.0, 0.5, 1.0, 0.5, 0.0, 10.0, 0.0, [0.0, T / 2, T])
    >>> bool(abs(angles[1, 1] - tmax) < 1e-9), bool(abs(angles[2, 1] - 0.5) < 1e-9)
    (True, True)
    """
    args = check_top_arguments(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0)
    times = real_array("t", t, shape=(None,))
    if times.size == 0 or times[0] != 0.0:
        raise ValueError(f"t must start at t[0] = 0 (the initial state), got {t!r}")
    if np.any(np.diff(times) <= 0):
        raise ValueError(f"t must be strictly increasing, got {t!r}")
    rates = flag("rates", rates)
    low, high = kernel.bounds_u(*args)
    theta_min, theta_max = _theta_of(high, args[3]), _theta_of(low, args[3])
    if theta_min < POLE_MARGIN or theta_max > math.pi - POLE_MARGIN:
        pole = 0.0 if theta_min < POLE_MARGIN else math.pi
        raise ValueError(
            f"the figure axis reaches theta = {theta_min if pole == 0.0 else theta_max:.3g} rad, within "
            f"{POLE_MARGIN:g} rad of the pole theta = {'0' if pole == 0.0 else 'pi'}"
            " where the Euler angles are "
            f"singular (gimbal lock), for theta0={theta0!r}, phidot0={phidot0!r}, psidot0={psidot0!r}, "
            f"thetadot0={thetadot0!r}; integrate the attitude with quaternions instead"
            " (thandle.euler.orientation)"
        )
    return kernel.solve(*args, times, rates)
