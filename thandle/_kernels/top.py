"""The heavy symmetric top of :mod:`thandle.top`, on checked arguments.

Every kernel takes the checked initial state ``I1, I3, mgl, theta0, phidot0, psidot0,
thetadot0`` of :func:`thandle.top.check_top_arguments`, in that order.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

__all__: list[str] = []  # internal; not part of the public API

#: The figure axis may not come closer than this to a pole (rad); see thandle.top.POLE_MARGIN.
POLE_MARGIN = 1e-4


def cubic(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0):
    """Coefficients (c3, c2, c1, c0) of f(u) = udot^2 = (1 - u^2)(alpha - beta u) - (b - a u)^2."""
    u0, s0 = math.cos(theta0), math.sin(theta0)
    a = I3 * (psidot0 + phidot0 * u0) / I1  # p_psi / I1
    b = phidot0 * s0**2 + a * u0  # p_phi / I1
    beta = 2.0 * mgl / I1
    alpha = thetadot0**2 + (phidot0 * s0) ** 2 + beta * u0
    return beta, -alpha - a * a, -beta + 2.0 * a * b, alpha - b * b


def bounds_u(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0) -> tuple[float, float]:
    """Turning points (u_low, u_high) of u = cos(theta), u_low <= cos(theta0) <= u_high."""
    c3, c2, c1, c0 = cubic(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0)
    u0 = math.cos(theta0)
    scale = abs(c3) + abs(c2) + abs(c1) + abs(c0)
    if scale == 0.0:  # at rest, no gravity
        return u0, u0
    if thetadot0 != 0.0:

        def g(u):
            return ((c3 * u + c2) * u + c1) * u + c0
    else:  # u0 is a root: deflate f(u) = (u - u0) g(u)
        q2, q1 = c3, c2 + c3 * u0
        q0 = c1 + u0 * q1

        def g(u):
            return (q2 * u + q1) * u + q0

    g0 = g(u0)
    if thetadot0 == 0.0 and abs(g0) <= 1e-13 * scale:  # steady precession
        return u0, u0
    low = high = u0
    if thetadot0 != 0.0 or g0 > 0:  # the motion goes up to a root above u0 (or to the pole)
        high = 1.0 if g(1.0) >= 0 else brentq(g, u0, 1.0, xtol=1e-16, rtol=1e-15, maxiter=200)
    if thetadot0 != 0.0 or g0 < 0:
        low = (
            -1.0
            if (g(-1.0) >= 0 if thetadot0 != 0.0 else g(-1.0) <= 0)
            else brentq(g, -1.0, u0, xtol=1e-16, rtol=1e-15, maxiter=200)
        )
    return low, high


def solve(I1, I3, mgl, theta0, phidot0, psidot0, thetadot0, times, rates) -> np.ndarray:
    """:func:`thandle.top.solve_heavy_top` on checked arguments."""
    s0, c0 = math.sin(theta0), math.cos(theta0)
    p_psi = I3 * (psidot0 + phidot0 * c0)
    k = I1 * phidot0 * s0**2  # p_phi - p_psi cos(theta0)

    def phidot_of(theta):
        # p_phi - p_psi cos(theta) = k + p_psi (cos theta0 - cos theta), the difference of
        # cosines written as a product so that it keeps its digits near theta0
        numerator = k + 2.0 * p_psi * np.sin(0.5 * (theta + theta0)) * np.sin(0.5 * (theta - theta0))
        return numerator / (I1 * np.sin(theta) ** 2)

    def rhs(_, y):
        theta, thetadot = y[1], y[3]
        s, c = math.sin(theta), math.cos(theta)
        phidot = phidot_of(theta)
        psidot = p_psi / I3 - phidot * c
        thetaddot = phidot**2 * s * c - p_psi * phidot * s / I1 + mgl * s / I1
        return [phidot, thetadot, psidot, thetaddot]

    def near_pole(_, y):
        return math.sin(y[1]) - 0.5 * math.sin(POLE_MARGIN)

    near_pole.terminal = True
    y0 = [0.0, theta0, 0.0, thetadot0]
    if times.size == 1:
        sol_y = np.array(y0)[:, None]
    else:
        solution = solve_ivp(
            rhs,
            (0.0, float(times[-1])),
            y0,
            method="DOP853",
            t_eval=times,
            rtol=1e-12,
            atol=1e-13,
            events=near_pole,
        )
        if solution.status == 1:  # pragma: no cover - the bounds check refuses such motions first
            raise ValueError(
                f"the figure axis came within {POLE_MARGIN:g} rad of a pole at "
                f"t = {solution.t_events[0][0]:.6g} s, where the Euler angles are singular"
            )
        if not solution.success:  # pragma: no cover - DOP853 fails only on bad input
            raise RuntimeError(f"solve_ivp failed: {solution.message}")
        sol_y = solution.y
    phi, theta, psi, thetadot = sol_y
    angles = np.column_stack([phi, theta, psi])
    if not rates:
        return angles
    phidot = phidot_of(theta)
    psidot = p_psi / I3 - phidot * np.cos(theta)
    return np.column_stack([angles, phidot, thetadot, psidot])
