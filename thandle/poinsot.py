r"""The free body's motion in space: Poinsot's construction, Montgomery's phase, the twist.

In space the angular momentum :math:`\mathbf J` of a torque-free body is fixed and
the angular velocity keeps :math:`\boldsymbol\omega\cdot\hat{\mathbf J} = 2T/|\mathbf J|`:
the tip of :math:`\boldsymbol\omega` moves on the *invariable plane*, perpendicular to
:math:`\mathbf J` at that distance from the fixed point. The energy ellipsoid
:math:`\boldsymbol\omega\cdot\mathbf I\boldsymbol\omega = 2T`, carried by the body,
touches that plane at :math:`\boldsymbol\omega` and rolls on it without slipping
(Poinsot): on the ellipsoid the point of contact traces the polhode, on the plane
the herpolhode.

The attitude follows from the exact body-frame solution
(:func:`thandle.euler.torque_free_exact`, Landau & Lifshitz section 37) through
Z-X-Z Euler angles of the body relative to a frame with Z along :math:`\mathbf J`
(the body's third Euler axis is the axis the polhode encircles):

.. math::

    \cos\theta = J_r/|\mathbf J|, \qquad \tan\psi = J_a / J_b, \qquad
    \dot\phi = |\mathbf J|\,\frac{I_a\omega_a^2 + I_b\omega_b^2}{I_a^2\omega_a^2 + I_b^2\omega_b^2},

and :math:`\phi(t)` integrates to an elliptic integral of the third kind. Over one
polhode period P the body turns about :math:`\mathbf J` by Montgomery's angle
:math:`\Delta\chi = 2TP/|\mathbf J| - \Omega \pmod{2\pi}`, with :math:`\Omega` the
solid angle enclosed by :math:`\hat{\mathbf J}` on its path in the body (:math:`\chi` is
not one of the Euler angles).

Units: moments kg m^2, angular velocities rad/s, times s, angles rad (any
consistent set). A steady spin or a motion on a separatrix has no finite period;
the functions here raise a ValueError for those.

Examples
--------
>>> I = [1.0, 2.0, 3.0]; w0 = [0.2, 1.0, 0.6]
>>> dchi = montgomery_phase(I, w0)
>>> 0.0 <= dchi < 2 * np.pi
True
>>> from thandle.euler import polhode_period
>>> T = 0.5 * (1 * 0.2**2 + 2 * 1.0**2 + 3 * 0.6**2); J = np.linalg.norm(np.multiply(I, w0))
>>> formula = (2 * T * polhode_period(I, w0) / J - solid_angle(I, w0)) % (2 * np.pi)
>>> bool(abs(formula - dchi) < 1e-10)
True
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from scipy.spatial.transform import Rotation

from ._kernels import poinsot as kernel
from ._kernels.euler import jacobi_parameters, parity
from ._kernels.poinsot import FreeMotion
from ._validation import nonzero_vector3, principal_moments_array, real_array

__all__ = [
    "herpolhode",
    "montgomery_phase",
    "solid_angle",
    "twist_angle",
    "orientation_exact",
    "invariable_plane",
]


# --------------------------------------------------------------------------------------
# the argument check shared with thandle.plotting.poinsot


def check_free_motion(I: Any, omega0: Any) -> FreeMotion:
    """``I`` and ``omega0`` checked, as the motion the kernels of this module take: it must
    have a finite period (not a steady spin, not on a separatrix)."""
    moments = principal_moments_array("I", I)
    w0 = nonzero_vector3("omega0", omega0)
    motion = jacobi_parameters(moments, w0)
    if motion.m1 == 0.0:
        raise ValueError(
            f"omega0 = {omega0!r} lies on a separatrix of I = {I!r} (|J|^2 = 2 T I_mid, steady spin about"
            " the middle axis included): the motion tends to steady spin about the middle axis and has no"
            " finite period"
        )
    if motion.constant:
        raise ValueError(
            f"omega0 = {omega0!r} is a steady spin about a principal axis of I = {I!r}: omega does not move, "
            "the polhode is a point and the motion has no period"
        )
    p, q, r = motion.p, motion.q, motion.r
    a, b = (p, q) if parity(p, q, r) == 1 else (q, p)
    J = float(np.linalg.norm(moments * w0))
    T = 0.5 * float(np.sum(moments * w0 * w0))
    return FreeMotion(moments, w0, motion, (a, b, r), J, T, 4.0 * motion.K / motion.lam)


# --------------------------------------------------------------------------------------
# public functions


def invariable_plane(I, omega0) -> tuple[np.ndarray, float]:
    r"""The invariable plane: its unit normal :math:`\hat{\mathbf J}` and its distance :math:`2T/|\mathbf J|`.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s), not zero; space components
        are body components at t = 0.

    Returns
    -------
    normal : ndarray, shape (3,)
        :math:`\hat{\mathbf J}` in space components.
    distance : float
        :math:`\boldsymbol\omega\cdot\hat{\mathbf J} = 2T/|\mathbf J|` (rad/s), the same at all times.

    Examples
    --------
    >>> normal, distance = invariable_plane([1.0, 2.0, 3.0], [0.0, 0.0, 2.0])
    >>> normal, distance
    (array([0., 0., 1.]), 2.0)
    """
    moments = principal_moments_array("I", I)
    w0 = nonzero_vector3("omega0", omega0)
    J = moments * w0
    norm = float(np.linalg.norm(J))
    return J / norm, float(np.sum(moments * w0 * w0)) / norm


def orientation_exact(I, omega0, t) -> Rotation:
    r"""Closed-form attitude R(t) of the free body (body -> space, R(0) = identity).

    Built from Z-X-Z Euler angles relative to a space frame with Z along
    :math:`\mathbf J`: :math:`\theta(t)` and :math:`\psi(t)` from the exact body
    angular momentum (Jacobi elliptic functions), :math:`\phi(t)` from
    :math:`\dot\phi = |\mathbf J|(2T - J_r^2/I_r)/(|\mathbf J|^2 - J_r^2)`, an
    elliptic integral of the third kind, evaluated with Carlson's symmetric integrals
    (``scipy.special.elliprf``, ``elliprj``), accurate to rounding for every body,
    bodies with two nearly equal moments included (:func:`montgomery_phase` uses
    mpmath's complete one).

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s); not a steady spin, not on a separatrix.
    t : array_like, shape (n,)
        Times (s), any order and sign.

    Returns
    -------
    scipy.spatial.transform.Rotation
        ``n`` rotations taking body components to space components.

    Raises
    ------
    ValueError
        On a steady spin or a separatrix (no finite period), or bad input.

    Examples
    --------
    >>> from thandle.euler import orientation
    >>> I, w0, t = [1.0, 2.0, 3.0], [0.2, 1.0, 0.6], [0.0, 3.0, 7.0]
    >>> R_exact, (R_num, _) = orientation_exact(I, w0, t), orientation(I, w0, t)
    >>> bool(np.max((R_exact.inv() * R_num).magnitude()) < 1e-9)
    True
    """
    free = check_free_motion(I, omega0)
    times = real_array("t", t, shape=(None,))
    return kernel.rotations(free, times)[0]


def herpolhode(I, omega0, t) -> np.ndarray:
    r"""The herpolhode: the space-frame omega(t) projected on the invariable plane.

    The tip of :math:`\boldsymbol\omega` in space lies on the invariable plane; this
    returns its coordinates in orthonormal in-plane axes fixed in space, measured
    from the foot of :math:`\mathbf J` (the point :math:`(2T/|\mathbf J|)\hat{\mathbf J}`):
    X along :math:`\hat{\mathbf J}\times\mathbf e_r` at t = 0 and
    :math:`Y = \hat{\mathbf J}\times X`, with :math:`\mathbf e_r` the body axis the
    polhode encircles, and space components equal to body components at t = 0.
    The distance from the foot stays between the two values
    :math:`\sqrt{|\boldsymbol\omega|^2 - (2T/|\mathbf J|)^2}` takes where the
    polhode crosses the principal planes.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s); not a steady spin, not on a separatrix.
    t : array_like, shape (n,)
        Times (s), any order and sign.

    Returns
    -------
    ndarray, shape (n, 2)
        (X, Y) of omega(t) on the plane (rad/s).

    Raises
    ------
    ValueError
        On a steady spin or a separatrix (no finite period), or bad input.

    Examples
    --------
    >>> h = herpolhode([1.0, 2.0, 3.0], [0.2, 1.0, 0.6], np.linspace(0.0, 50.0, 400))
    >>> h.shape
    (400, 2)
    >>> r = np.hypot(h[:, 0], h[:, 1]); bool(0.0 < r.min() < r.max())
    True
    """
    free = check_free_motion(I, omega0)
    times = real_array("t", t, shape=(None,))
    return kernel.herpolhode(free, times)


def montgomery_phase(I, omega0) -> float:
    r"""The angle the body turns about :math:`\mathbf J` over one polhode period.

    With R(t) mapping body to space components and R(0) the identity, R(P) is a
    rotation about :math:`\hat{\mathbf J}` (right-handed) by this angle, P the
    period of :func:`thandle.euler.polhode_period`. It is the change of the
    precession angle, in closed form (Landau & Lifshitz section 37)

    .. math::

        \Delta\phi = \frac{|\mathbf J| P}{I_r}
        + \frac{4 |\mathbf J| (I_r - I_p)}{I_r I_p \lambda}\,\Pi(n\,|\,m),
        \qquad n = -m\,\frac{(I_r a_r)^2}{(I_p a_p)^2},

    with the parameters ``a, lam, m`` of the exact solution and mpmath's complete
    elliptic integral of the third kind; Montgomery's formula says it equals
    :math:`2TP/|\mathbf J| - \Omega \pmod{2\pi}` (see :func:`solid_angle`). Landau &
    Lifshitz write :math:`\phi(t)` with Jacobi's theta functions instead; the two forms
    are equivalent, since both integrate the same :math:`\dot\phi` from :math:`\phi(0) = 0`
    and Jacobi's formula expresses the integral of the third kind through theta functions.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s); not a steady spin, not on a separatrix.

    Returns
    -------
    float
        Angle in [0, 2 pi) (rad).

    Raises
    ------
    ValueError
        On a steady spin or a separatrix (no finite period), or bad input.

    Examples
    --------
    A symmetric body precesses about J at the rate :math:`|\mathbf J| / I_1` (I_1 = I_2), and its
    period is 2 pi / lam with lam = (I_3 - I_1) w_3 / I_1 = 1 rad/s here:

    >>> dchi = montgomery_phase([1.0, 1.0, 1.5], [1.0, 0.0, 2.0])
    >>> bool(np.isclose(dchi, (np.hypot(1.0, 3.0) * 2 * np.pi / 1.0) % (2 * np.pi)))
    True
    """
    return kernel.montgomery_phase(check_free_motion(I, omega0))


def solid_angle(I, omega0) -> float:
    r"""Solid angle :math:`\Omega` enclosed by :math:`\hat{\mathbf J}` on its path in the body.

    Over one polhode period :math:`\hat{\mathbf J}` runs once around a closed curve
    on the unit sphere about the axis :math:`\pm\mathbf e_r` the polhode encircles
    (the sign that of :math:`J_r`). :math:`\Omega` is the area of the cap it bounds
    around that axis, counted positive when the curve runs right-handed about that
    axis and negative otherwise, so :math:`|\Omega| < 2\pi`:
    :math:`\Omega = \oint (1 - \cos\beta)\,d\alpha` with :math:`\beta` the angle from
    the axis and :math:`\alpha` the azimuth right-handed about it. Computed by the
    periodic trapezoidal rule on the exact solution (error below 1e-12).

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s); not a steady spin, not on a separatrix.

    Returns
    -------
    float
        :math:`\Omega` in (-2 pi, 2 pi) (steradian).

    Raises
    ------
    ValueError
        On a steady spin or a separatrix (no finite period), or bad input.

    Examples
    --------
    For a symmetric body J-hat runs on a circle of half-angle beta: ``|Omega| = 2 pi (1 - cos beta)``.

    >>> w0 = [1.0, 0.0, 2.0]; beta = np.arctan2(1.0, 1.5 * 2.0)
    >>> bool(np.isclose(abs(solid_angle([1.0, 1.0, 1.5], w0)), 2 * np.pi * (1 - np.cos(beta))))
    True
    """
    return kernel.solid_angle(check_free_motion(I, omega0))


def twist_angle(I, omega0) -> float:
    r"""The tennis-racket twist: the body's turn about its handle axis per flip.

    Definition. Let q be the middle axis, r the axis the polhode encircles and p the
    third one, the *handle* (the axis of smallest moment when the polhode circles the
    largest, as for a tennis racket or the T-handle's stem; the largest otherwise).
    Take Z-X-Z Euler angles of the body relative to a space frame with Z along
    :math:`\mathbf J` and the handle p as the body's third Euler axis: :math:`\psi` is
    the angle of the body about its handle, measured from the line of nodes
    :math:`\hat{\mathbf J}\times\mathbf e_p`. One *flip* is the half polhode period
    between two successive closest approaches of :math:`\hat{\mathbf J}` to the
    middle axis, where it passes from near :math:`-\mathbf e_q` to near
    :math:`+\mathbf e_q` (or back). The twist is :math:`|\Delta\psi|` over one flip:

    .. math::

        |\Delta\psi| = \pi - 2\arctan\frac{|J_r|}{|J_q|}\Big|_{J_p = 0}
        = \pi - 2\arctan\frac{I_r |a_r| \sqrt{1 - m}}{I_q |a_q|},

    the angle between the two extreme positions of :math:`\mathbf J` in the body,
    seen along the handle. It tends to pi as the motion approaches the separatrix
    (a small tip, m -> 1), for every body: a statement about the body frame. It is
    not the twist during one full turn of the body in space that the tennis-racket
    literature studies, which depends on the moments and becomes a half-turn only
    in the limit of an ideal asymmetric body.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), three distinct values, any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s); not a steady spin, not on a separatrix.

    Returns
    -------
    float
        Twist per flip in (0, pi) (rad).

    Raises
    ------
    ValueError
        If two moments are equal (no middle axis, no flip), on a steady spin or a
        separatrix, or on bad input.

    Examples
    --------
    The moments (kg m^2) of ``THandle(R1=1.0, H1=3.0, R2=1.0, H2=4.0, density=1.0)``
    (lengths in m, density in kg/m^3), spun at 1 rad/s about its crossbar with a small tip:

    >>> twist = twist_angle([62.98, 49.37, 24.61], [1e-3, 1.0, 0.0])
    >>> bool(0.0 < np.pi - twist < 1e-2)
    True
    """
    free = check_free_motion(I, omega0)
    if len(set(free.moments.tolist())) < 3:
        raise ValueError(
            f"I must hold three distinct moments for a twist (no middle axis, no flip), got {I!r}"
        )
    motion, moments = free.motion, free.moments
    q, r = motion.q, motion.r
    ratio = (
        moments[r] * abs(motion.amplitude[r]) * math.sqrt(motion.m1) / (moments[q] * abs(motion.amplitude[q]))
    )
    return math.pi - 2.0 * math.atan(ratio)
