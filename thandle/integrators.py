r"""Fixed-step integrators for the free rigid body, and what each of them keeps.

The state is the body-frame angular velocity :math:`\boldsymbol\omega` (rad/s) and the
attitude, the rotation :math:`R` that takes body components to space components
(:math:`\mathbf v_\mathrm{space} = R\,\mathbf v_\mathrm{body}`), held as a unit quaternion
``q = (x, y, z, s)``, scalar last as in scipy. The motion obeys Euler's equations and
:math:`\dot R = R\,\hat{\boldsymbol\omega}`, that is :math:`\dot q = q \otimes (\boldsymbol\omega, 0)/2`.
:func:`solve_free_body` takes equal steps from ``t = 0`` to ``t_end`` with one of four methods:

``"rk4"``
    classical Runge-Kutta of order 4 on :math:`(\boldsymbol\omega, q)`: keeps nothing
    exactly; energy, :math:`|\mathbf J|` and :math:`|q|` drift by :math:`O(h^4)` per unit time.
``"implicit-midpoint"``
    :math:`y_{n+1} = y_n + h f((y_n + y_{n+1})/2)`, order 2 and symmetric. It keeps every
    quadratic invariant exactly, here :math:`T`, :math:`|\mathbf J|^2` and :math:`|q|^2`; the
    implicit equation for :math:`\boldsymbol\omega` is solved by fixed-point iteration to
    round-off, and the one for :math:`q` (linear) in closed form, a Cayley transform.
``"splitting"``
    :math:`H = \sum_k J_k^2/(2I_k)`, and the flow of each term alone is a rotation about
    body axis :math:`k` at the constant rate :math:`J_k/I_k`, for :math:`\mathbf J` and for
    the body, computed exactly. The symmetric (Strang) composition
    :math:`\Phi_1^{h/2}\Phi_2^{h/2}\Phi_3^{h}\Phi_2^{h/2}\Phi_1^{h/2}` has order 2; with
    ``order=4`` three of them are composed with Yoshida's weights
    :math:`\gamma_1 = 1/(2 - 2^{1/3})`, :math:`\gamma_2 = 1 - 2\gamma_1`. Each factor is
    a rotation: :math:`|\mathbf J|` and :math:`|q|` are kept to round-off, the space-frame
    angular momentum :math:`R\,\mathbf J` too, and the map is a Poisson map, so the energy
    error stays bounded (McLachlan 1993, Reich 1994).
``"lie-group"``
    :math:`\boldsymbol\omega` from the method named by ``omega_method``; the attitude by
    exact rotations, :math:`R_{n+1} = R_n \exp(h\,\hat{\bar{\boldsymbol\omega}})` with
    :math:`\bar{\boldsymbol\omega} = (\boldsymbol\omega_n + \boldsymbol\omega_{n+1})/2`
    (order 2), so that :math:`R` is a rotation to round-off whatever :math:`\boldsymbol\omega`
    does.

The right-hand side of Euler's equations is the package's one kernel (``thandle._rhs``), the
one that :func:`thandle.euler.free_rhs` wraps for ``solve_ivp``. Hairer, Lubich and Wanner,
*Geometric Numerical Integration*, chapters IV and VII, treat all four.

Examples
--------
>>> import numpy as np
>>> from thandle.euler import torque_free_exact
>>> I, w0 = [1.0, 2.0, 3.0], [0.3, 1.0, 0.2]
>>> sol = solve_free_body(I, w0, t_end=10.0, step=0.01, method="splitting")
>>> bool(np.max(np.abs(sol.momentum / sol.momentum[0] - 1)) < 1e-13)   # |J| to round-off
True
>>> bool(np.allclose(sol.omega[-1], torque_free_exact(I, w0, [10.0])[0], atol=1e-4))
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from ._rhs import euler_kernel
from ._validation import (
    choice,
    count,
    nonnegative_number,
    positive_number,
    principal_moments_array,
    real_array,
)

__all__ = ["METHODS", "solve_free_body"]

#: The methods of :func:`solve_free_body`.
METHODS = ("rk4", "implicit-midpoint", "splitting", "lie-group")
#: The methods that can supply omega to the ``"lie-group"`` attitude update.
OMEGA_METHODS = ("rk4", "implicit-midpoint", "splitting")
#: More steps than this would fill gigabytes of output, so the call is refused.
MAX_STEPS = 10_000_000
# Yoshida's triple jump: three Strang steps of gamma1 h, gamma2 h, gamma1 h make order 4.
_GAMMA1 = 1.0 / (2.0 - 2.0 ** (1.0 / 3.0))
_GAMMA2 = 1.0 - 2.0 * _GAMMA1
# The fixed-point iteration of the implicit midpoint rule stops when an update changes
# omega by at most this many rounding units of |omega|, or when updates stop shrinking.
_MIDPOINT_ULPS = 2.0
_MIDPOINT_MAX_ITERATIONS = 60


@dataclass(frozen=True)
class FreeBodySolution:
    """The result of :func:`solve_free_body` (arrays read-only).

    ``t`` (n,) s; ``omega`` (n, 3) body frame, rad/s; ``quaternion`` (n, 4), scalar last,
    as the method computed it (not renormalized: its norm is how far the attitude is from
    a rotation); ``attitude``, the n rotations body -> space (scipy normalizes the
    quaternions), the identity at t = 0; ``energy`` T (n,) in J and ``momentum`` ``|J|`` (n,)
    in kg m^2/s, computed from ``omega``; the ``method``, its ``order`` and the ``step``
    taken (s), at most the step asked for.
    """

    method: str
    order: int
    step: float
    t: np.ndarray
    omega: np.ndarray
    quaternion: np.ndarray
    attitude: Rotation
    energy: np.ndarray
    momentum: np.ndarray

    @property
    def rotation_defect(self) -> np.ndarray:
        """``max |R^T R - 1|`` (n,) of the matrix R that ``quaternion`` stands for, entry by entry.

        R is the quaternion's rotation formula applied as it is, ``(s^2 - v.v) 1 + 2 v v^T
        + 2 s hat(v)``, so that ``R^T R = |q|^4 1``: zero for a rotation."""
        norm2 = np.sum(self.quaternion**2, axis=1)
        return np.abs(norm2 * norm2 - 1.0)


def solve_free_body(
    I, omega0, t_end, step, method="splitting", order=2, omega_method="rk4", every=1
) -> FreeBodySolution:
    """Integrate the torque-free rigid body with equal steps of a structure-preserving method.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s).
    t_end : float
        Final time (s), finite and not negative. The integration takes
        ``n = ceil(t_end / step)`` equal steps of ``t_end / n <= step``.
    step : float
        Largest step (s), positive.
    method : str, optional
        ``"rk4"``, ``"implicit-midpoint"``, ``"splitting"`` or ``"lie-group"`` (see the
        module's introduction for what each one keeps).
    order : int, optional
        Order of the ``"splitting"`` composition, 2 (Strang) or 4 (Yoshida), also when
        ``"lie-group"`` takes its omega from the splitting; other methods ignore it.
    omega_method : str, optional
        Where ``"lie-group"`` takes omega from: ``"rk4"``, ``"implicit-midpoint"`` or
        ``"splitting"``; other methods ignore it.
    every : int, optional
        Keep every ``every``-th step (and the last), for long runs whose every step would
        not fit in memory; the integration itself is the same.

    Returns
    -------
    FreeBodySolution
        Frozen: ``t`` (k,), ``omega`` (k, 3), ``attitude`` (a scipy ``Rotation`` of k
        rotations, body -> space, the identity at t = 0), ``quaternion`` (k, 4),
        ``energy`` and ``momentum`` (``|J|``) along the way, ``method``, ``order``, ``step``,
        and ``rotation_defect``; k = n + 1 for n steps and ``every = 1``.

    Raises
    ------
    ValueError
        A step that is not positive, a ``t_end`` that is negative or not finite, an unknown
        method (the message lists the known ones), more than ``MAX_STEPS`` steps, or a step
        too large for the implicit midpoint rule's fixed-point iteration to converge.

    Examples
    --------
    >>> sol = solve_free_body([1.0, 2.0, 3.0], [0.0, 0.0, 1.0], t_end=1.0, step=0.25)
    >>> sol.t
    array([0.  , 0.25, 0.5 , 0.75, 1.  ])
    >>> sol.attitude[-1].as_rotvec().round(12) + 0.0     # steady spin: one radian about x3, exactly
    array([0., 0., 1.])
    >>> mid = solve_free_body([1.0, 2.0, 3.0], [0.3, 1.0, 0.2], 100.0, 0.1, "implicit-midpoint")
    >>> float(abs(mid.energy[-1] / mid.energy[0] - 1)) < 1e-13        # T is kept
    True
    >>> solve_free_body([1.0, 2.0, 3.0], [0.3, 1.0, 0.2], 1.0, 0.1, "euler")
    Traceback (most recent call last):
    ...
    ValueError: method must be one of 'rk4', 'implicit-midpoint', 'splitting', 'lie-group', got 'euler'
    """
    moments = principal_moments_array("I", I)
    w0 = real_array("omega0", omega0, shape=(3,))
    t_end = nonnegative_number("t_end", t_end)
    step = positive_number("step", step)
    method = choice("method", method, METHODS)
    order = count("order", order)
    if order not in (2, 4):
        raise ValueError(f"order must be 2 or 4 (the splitting's compositions), got {order!r}")
    omega_method = choice("omega_method", omega_method, OMEGA_METHODS)
    every = count("every", every)
    steps = math.ceil(t_end / step - 1e-9) if t_end > 0 else 0
    if steps > MAX_STEPS:
        raise ValueError(
            f"step must give at most {MAX_STEPS} steps up to t_end = {t_end!r}, "
            f"got step={step!r} ({steps} steps)"
        )
    h = t_end / steps if steps else 0.0
    return _solve_free_body(moments, w0, h, steps, method, order, omega_method, every)


def _solve_free_body(moments, w0, h, steps, method, order, omega_method, every) -> FreeBodySolution:
    """:func:`solve_free_body` on checked arguments: ``steps`` steps of ``h``, every ``every``-th kept."""
    chunks = [every] * (steps // every) + ([steps % every] if steps % every else [])
    lie = method == "lie-group"
    base = omega_method if lie else method
    if base == "rk4":
        states = _rk4(moments, w0, h, chunks, lie)
    elif base == "implicit-midpoint":
        states = _implicit_midpoint(moments, w0, h, chunks, lie)
    else:
        states = _splitting(moments, w0, h, chunks, order, lie)
    omega, quaternion = states[:, :3].copy(), states[:, 3:].copy()
    method_order = {"rk4": 4, "implicit-midpoint": 2, "splitting": order, "lie-group": 2}[method]
    energy = 0.5 * np.sum(moments * omega * omega, axis=1)
    momentum = np.linalg.norm(moments * omega, axis=1)
    t = np.cumsum([0] + chunks) * h
    for array in (t, omega, quaternion, energy, momentum):
        array.flags.writeable = False
    return FreeBodySolution(
        method, method_order, h, t, omega, quaternion, Rotation.from_quat(quaternion), energy, momentum
    )


# --------------------------------------------------------------------------------------
# the kernels: loops of equal steps on Python floats (checked arguments). Each returns
# the states (omega, q) after every chunk of steps, as an array (len(chunks) + 1, 7);
# with ``lie`` the attitude is advanced by _exp_step instead of the method's own rule.


def _exp_step(x, y, z, s, a1, a2, a3, b1, b2, b3, h):
    """q (x) exp(h w / 2) with w = (a + b) / 2, the mean of omega before and after the step."""
    w1, w2, w3 = 0.5 * (a1 + b1), 0.5 * (a2 + b2), 0.5 * (a3 + b3)
    rate = math.sqrt(w1 * w1 + w2 * w2 + w3 * w3)
    half = 0.5 * h * rate
    factor = math.sin(half) / rate if rate > 0.0 else 0.5 * h  # sin(half) / |w|
    u1, u2, u3, c = factor * w1, factor * w2, factor * w3, math.cos(half)
    return (
        s * u1 + c * x + y * u3 - z * u2,
        s * u2 + c * y + z * u1 - x * u3,
        s * u3 + c * z + x * u2 - y * u1,
        s * c - x * u1 - y * u2 - z * u3,
    )


def _rk4(moments, w0, h, chunks, lie):
    """Classical Runge-Kutta on (omega, q), q' = q (x) (omega, 0) / 2."""
    acceleration = euler_kernel(moments)

    def f(w1, w2, w3, x, y, z, s):
        a1, a2, a3 = acceleration(w1, w2, w3)
        return (
            a1,
            a2,
            a3,
            0.5 * (s * w1 + y * w3 - z * w2),
            0.5 * (s * w2 + z * w1 - x * w3),
            0.5 * (s * w3 + x * w2 - y * w1),
            -0.5 * (x * w1 + y * w2 + z * w3),
        )

    state = (*(float(v) for v in w0), 0.0, 0.0, 0.0, 1.0)
    attitude = state[3:]
    out = [state]
    half, sixth = 0.5 * h, h / 6.0
    for chunk in chunks:
        for _ in range(chunk):
            k1 = f(*state)
            k2 = f(*[y + half * k for y, k in zip(state, k1)])
            k3 = f(*[y + half * k for y, k in zip(state, k2)])
            k4 = f(*[y + h * k for y, k in zip(state, k3)])
            new = tuple(
                y + sixth * (a + 2.0 * b + 2.0 * c + d) for y, a, b, c, d in zip(state, k1, k2, k3, k4)
            )
            if lie:
                attitude = _exp_step(*attitude, *state[:3], *new[:3], h)
            state = new
        out.append(state[:3] + attitude if lie else state)
    return np.array(out)


def _implicit_midpoint(moments, w0, h, chunks, lie):
    """Implicit midpoint rule on (omega, q): omega by fixed-point iteration, q by Cayley."""
    acceleration = euler_kernel(moments)
    w1, w2, w3 = (float(v) for v in w0)
    x, y, z, s = 0.0, 0.0, 0.0, 1.0
    out = [(w1, w2, w3, x, y, z, s)]
    half, quarter = 0.5 * h, 0.25 * h
    for chunk in chunks:
        for _ in range(chunk):
            # the midpoint m solves m = w + (h/2) f(m); start from an explicit Euler half step
            a1, a2, a3 = acceleration(w1, w2, w3)
            m1, m2, m3 = w1 + half * a1, w2 + half * a2, w3 + half * a3
            size = max(abs(w1), abs(w2), abs(w3))
            tolerance = _MIDPOINT_ULPS * 2.2e-16 * size
            previous = math.inf
            for _iteration in range(_MIDPOINT_MAX_ITERATIONS):
                a1, a2, a3 = acceleration(m1, m2, m3)
                n1, n2, n3 = w1 + half * a1, w2 + half * a2, w3 + half * a3
                change = max(abs(n1 - m1), abs(n2 - m2), abs(n3 - m3))
                m1, m2, m3 = n1, n2, n3
                if change <= tolerance or change >= previous:  # converged, or at the round-off floor
                    break
                previous = change
            if change > 1e3 * tolerance:
                raise ValueError(
                    f"step is too large for the implicit midpoint rule's fixed-point iteration at "
                    f"|omega| = {size!r} rad/s, got step={h!r} (take h |omega| well below 1)"
                )
            v1, v2, v3 = 2.0 * m1 - w1, 2.0 * m2 - w2, 2.0 * m3 - w3
            if lie:
                x, y, z, s = _exp_step(x, y, z, s, w1, w2, w3, v1, v2, v3, h)
            else:
                # the midpoint rule for q: q (x) (2a, 1 - |a|^2) / (1 + |a|^2), a = h m / 4
                b1, b2, b3 = quarter * m1, quarter * m2, quarter * m3
                norm = 1.0 + b1 * b1 + b2 * b2 + b3 * b3
                u1, u2, u3, c = 2.0 * b1 / norm, 2.0 * b2 / norm, 2.0 * b3 / norm, (2.0 - norm) / norm
                x, y, z, s = (
                    s * u1 + c * x + y * u3 - z * u2,
                    s * u2 + c * y + z * u1 - x * u3,
                    s * u3 + c * z + x * u2 - y * u1,
                    s * c - x * u1 - y * u2 - z * u3,
                )
            w1, w2, w3 = v1, v2, v3
        out.append((w1, w2, w3, x, y, z, s))
    return np.array(out)


def _splitting(moments, w0, h, chunks, order, lie):
    """Exact rotations about the body axes, composed symmetrically (order 2 or 4).

    The flow of J_k^2 / (2 I_k) for a time tau turns the body about its axis k by
    theta = J_k tau / I_k, so q <- q (x) (sin(theta/2) e_k, cos(theta/2)), and turns the
    body-frame J about e_k by -theta.
    """
    i1, i2, i3 = (float(v) for v in moments)
    j1, j2, j3 = (float(v) for v in moments * w0)
    x, y, z, s = 0.0, 0.0, 0.0, 1.0
    lx, ly, lz, ls = x, y, z, s  # the Lie-group attitude, when asked for
    cos, sin = math.cos, math.sin
    # (axis, fraction of the step) of each exact flow in one step
    strang = ((0, 0.5), (1, 0.5), (2, 1.0), (1, 0.5), (0, 0.5))
    weights = (1.0,) if order == 2 else (_GAMMA1, _GAMMA2, _GAMMA1)
    flows = [(axis, fraction * weight * h) for weight in weights for axis, fraction in strang]
    out = [(j1 / i1, j2 / i2, j3 / i3, x, y, z, s)]
    for chunk in chunks:
        for _ in range(chunk):
            if lie:
                before = (j1 / i1, j2 / i2, j3 / i3)
            for axis, tau in flows:
                if axis == 0:
                    half = 0.5 * tau * j1 / i1
                    c, r = cos(half), sin(half)
                    cj, sj = c * c - r * r, 2.0 * r * c  # cos and sin of the whole angle
                    j2, j3 = cj * j2 + sj * j3, cj * j3 - sj * j2
                    x, y, z, s = s * r + c * x, c * y + r * z, c * z - r * y, c * s - r * x
                elif axis == 1:
                    half = 0.5 * tau * j2 / i2
                    c, r = cos(half), sin(half)
                    cj, sj = c * c - r * r, 2.0 * r * c
                    j3, j1 = cj * j3 + sj * j1, cj * j1 - sj * j3
                    x, y, z, s = c * x - r * z, s * r + c * y, c * z + r * x, c * s - r * y
                else:
                    half = 0.5 * tau * j3 / i3
                    c, r = cos(half), sin(half)
                    cj, sj = c * c - r * r, 2.0 * r * c
                    j1, j2 = cj * j1 + sj * j2, cj * j2 - sj * j1
                    x, y, z, s = c * x + r * y, c * y - r * x, s * r + c * z, c * s - r * z
            if lie:
                lx, ly, lz, ls = _exp_step(lx, ly, lz, ls, *before, j1 / i1, j2 / i2, j3 / i3, h)
        attitude = (lx, ly, lz, ls) if lie else (x, y, z, s)
        out.append((j1 / i1, j2 / i2, j3 / i3, *attitude))
    return np.array(out)
