"""The polhodes, separatrices and fixed points of :mod:`thandle.polhode`, on checked arguments.

``moments`` are principal moments (kg m^2, any order) and ``energy`` the kinetic energy T
(J), both checked; ``J`` lies within :func:`thandle.polhode.momentum_bounds`.
"""

from __future__ import annotations

import numpy as np

__all__: list[str] = []  # internal; not part of the public API

#: Relative tolerance below which |J|^2 counts as equal to 2 T I_k.
RTOL = 1e-12


def regime(J2, moments, energy, order):
    """+1 above the separatrix (circles I_max), -1 below (circles I_min), 0 on it."""
    separatrix = 2 * energy * moments[order[1]]
    if abs(J2 - separatrix) <= RTOL * 2 * energy * moments[order[2]]:
        return 0
    return 1 if J2 > separatrix else -1


def fixed_points(moments: np.ndarray, energy: float) -> np.ndarray:
    """:func:`thandle.polhode.fixed_points` on checked arguments."""
    radius = np.sqrt(2 * energy * moments)
    axes = np.eye(3) * radius[:, None]
    return np.stack([axes, 0.0 - axes], axis=1)  # 0.0 - x: no negative zeros


def encircled_axis(moments: np.ndarray, energy: float, J: float) -> int:
    """:func:`thandle.polhode.encircled_axis` on checked arguments."""
    order = np.argsort(moments, kind="stable")
    return {1: int(order[2]) + 1, -1: int(order[0]) + 1, 0: 0}[regime(J**2, moments, energy, order)]


def polhode(moments: np.ndarray, energy: float, J: float, n: int) -> np.ndarray:
    """:func:`thandle.polhode.polhode` on checked arguments (J off the separatrix)."""
    order = np.argsort(moments, kind="stable")
    p = order[2] if regime(J**2, moments, energy, order) > 0 else order[0]
    q, r = (k for k in range(3) if k != p)
    inverse = 1.0 / moments
    rhs = 2 * energy - J**2 * inverse[p]
    # rhs and both coefficients have the sign of (1/I_q - 1/I_p); clip round-off at the range ends.
    A = np.sqrt(max(rhs / (inverse[q] - inverse[p]), 0.0))
    B = np.sqrt(max(rhs / (inverse[r] - inverse[p]), 0.0))
    phi = np.linspace(0.0, 2 * np.pi, n)
    Jq, Jr = A * np.cos(phi), B * np.sin(phi)
    Jp = np.sqrt(np.clip(J**2 - Jq**2 - Jr**2, 0.0, None))
    curves = np.empty((2, n, 3))
    for branch, sign in enumerate((1.0, -1.0)):
        curves[branch, :, p] = sign * Jp
        curves[branch, :, q] = Jq
        curves[branch, :, r] = Jr
    return curves


def separatrices(moments: np.ndarray, energy: float, n: int) -> np.ndarray:
    """:func:`thandle.polhode.separatrices` on checked arguments (not three equal moments)."""
    a, m, c = np.argsort(moments, kind="stable")
    inverse = 1.0 / moments
    alpha = np.sqrt(max(inverse[m] - inverse[c], 0.0))
    beta = np.sqrt(max(inverse[a] - inverse[m], 0.0))
    radius = np.sqrt(2 * energy * moments[m])
    theta = np.linspace(0.0, 2 * np.pi, n)
    curves = np.zeros((2, n, 3))
    for index, sign in enumerate((1.0, -1.0)):
        u = np.zeros(3)
        u[a], u[c] = alpha, sign * beta
        u /= np.linalg.norm(u)
        curves[index] = radius * (np.cos(theta)[:, None] * np.eye(3)[m] + np.sin(theta)[:, None] * u)
    return curves


def polhode_family(moments: np.ndarray, energy: float, per_regime: int, n: int):
    """:func:`thandle.polhode.polhode_family` on checked arguments."""
    low, mid, high = 2 * energy * moments[np.argsort(moments, kind="stable")]
    fractions = np.arange(1, per_regime + 1) / (per_regime + 1)
    squares = [lo + (hi - lo) * fractions for lo, hi in ((low, mid), (mid, high)) if hi - lo > RTOL * high]
    J = np.sqrt(np.concatenate(squares)) if squares else np.empty(0)
    curves = np.array([polhode(moments, energy, value, n) for value in J]).reshape(len(J), 2, n, 3)
    return J, curves


def ellipsoid_mesh(semi, n_polar: int, n_azimuth: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mesh points X, Y, Z of the ellipsoid with semi-axes ``semi`` along x1, x2, x3 (a sphere
    when they are equal), shape (n_polar, n_azimuth): the polar angle from +x3 varies down
    the rows, the azimuth from +x1 along them."""
    polar, azimuth = np.meshgrid(
        np.linspace(0, np.pi, n_polar), np.linspace(0, 2 * np.pi, n_azimuth), indexing="ij"
    )
    X = semi[0] * np.sin(polar) * np.cos(azimuth)
    Y = semi[1] * np.sin(polar) * np.sin(azimuth)
    Z = semi[2] * np.cos(polar)
    return X, Y, Z
