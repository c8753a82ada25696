"""The motion of the free body in space (Poinsot's construction, Montgomery's phase, the
solid angle) behind :mod:`thandle.poinsot`, on a checked :class:`FreeMotion`."""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from scipy.spatial.transform import Rotation
from scipy.special import elliprf, elliprj

from .euler import Motion, jacobi, omega_at

__all__: list[str] = []  # internal; not part of the public API


class FreeMotion(NamedTuple):
    """A checked motion with a finite period, and the frame of its Euler angles."""

    moments: np.ndarray
    omega0: np.ndarray
    motion: Motion
    axes: tuple[int, int, int]  # (a, b, r): right-handed, r the axis the polhode encircles
    J: float  # |J|, kg m^2/s
    T: float  # kinetic energy, J
    period: float  # s


def body_omega(free: FreeMotion, t: np.ndarray) -> np.ndarray:
    """Exact body-frame omega(t) (the kernel of torque_free_exact, arguments trusted)."""
    motion = free.motion
    return omega_at(motion, motion.u0 + motion.lam * t)


def third_kind_parameter(free: FreeMotion) -> float:
    """n = -m (I_r a_r)^2 / (I_p a_p)^2 <= 0, the characteristic of the integral in phi(t)."""
    motion, moments = free.motion, free.moments
    p, r = motion.p, motion.r
    return -motion.m * (moments[r] * motion.amplitude[r]) ** 2 / (moments[p] * motion.amplitude[p]) ** 2


def third_kind(free: FreeMotion, u: np.ndarray) -> np.ndarray:
    """G(u) = int_0^u dv / (1 - n sn^2 v), n <= 0 (see third_kind_parameter), for any real u.

    With u = F(phi|m) this is Legendre's incomplete integral of the third kind
    Pi(n; phi|m). The integrand has period 2K, so G(u + 2K) = G(u) + 2 Pi(n|m) and
    u is first reduced to w = u - 2 j K in [-K, K]. There sn w = sin phi and
    cn w = cos phi >= 0, and Carlson's symmetric integrals (DLMF 19.25.14) give, to a
    few rounding units for every n <= 0 and m < 1,

        Pi(n; phi|m) = s R_F(c^2, d^2, 1) + (n/3) s^3 R_J(c^2, d^2, 1, 1 - n s^2),
        s, c, d = sn w, cn w, dn w,

    and Pi(n|m) = R_F(0, 1 - m, 1) + (n/3) R_J(0, 1 - m, 1, 1 - n). As two moments
    approach each other n -> -infinity and the integrand becomes a narrow peak at the
    zeros of sn; these forms have no difficulty there.
    """
    motion = free.motion
    u = np.asarray(u, dtype=float)
    if motion.m == 0.0:
        return u.copy()
    n = third_kind_parameter(free)
    K = motion.K
    turns = np.round(u / (2.0 * K))
    w = u - 2.0 * K * turns
    sn, cn, dn = jacobi(w, motion.m, motion.m1, K)
    cn = np.maximum(cn, 0.0)  # cn >= 0 on [-K, K]; a rounding unit below zero at the ends
    s2 = sn * sn
    partial = sn * elliprf(cn * cn, dn * dn, 1.0) + (n / 3.0) * sn * s2 * elliprj(
        cn * cn, dn * dn, 1.0, 1.0 - n * s2
    )
    complete = float(elliprf(0.0, motion.m1, 1.0) + (n / 3.0) * elliprj(0.0, motion.m1, 1.0, 1.0 - n))
    return 2.0 * complete * turns + partial


def angles(free: FreeMotion, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Euler angles (phi, theta, psi) with phi(0) = 0, and the body omega(t)."""
    moments, motion = free.moments, free.motion
    a, b, r = free.axes
    omega = body_omega(free, t)
    Jb = moments * omega
    theta = np.arccos(np.clip(Jb[:, r] / free.J, -1.0, 1.0))
    psi = np.arctan2(Jb[:, a], Jb[:, b])
    u = motion.u0 + motion.lam * t
    coefficient = free.J * (moments[r] - moments[motion.p]) / (moments[r] * moments[motion.p] * motion.lam)
    phi = free.J * t / moments[r] + coefficient * (
        third_kind(free, u) - third_kind(free, np.array([motion.u0]))[0]
    )
    return phi, theta, psi, omega


def space_frame(free: FreeMotion) -> np.ndarray:
    """Rows: the space axes X, Y, Z (Z along J) in space components (= body at t = 0)."""
    a, b, r = free.axes
    Jhat = free.moments * free.omega0 / free.J
    e_r = np.eye(3)[r]
    X = np.cross(Jhat, e_r)
    X /= np.linalg.norm(X)
    return np.stack([X, np.cross(Jhat, X), Jhat])


def rotations(free: FreeMotion, t: np.ndarray) -> tuple[Rotation, np.ndarray, np.ndarray]:
    """Body -> space rotations R(t) (R(0) = identity), phi(t) and body omega(t)."""
    a, b, r = free.axes
    phi, theta, psi, omega = angles(free, t)
    to_abr = Rotation.from_matrix(np.eye(3)[[a, b, r]])  # body components -> (a, b, r) components
    to_J = Rotation.from_euler("ZXZ", np.column_stack([phi, theta, psi])) * to_abr
    frame = Rotation.from_matrix(space_frame(free))  # space components -> J-frame components
    return frame.inv() * to_J, phi, omega


def herpolhode(free: FreeMotion, t: np.ndarray) -> np.ndarray:
    """(X, Y) of the space-frame omega(t) on the invariable plane (see thandle.poinsot.herpolhode)."""
    rotation, _, omega = rotations(free, t)
    return rotation.apply(omega) @ space_frame(free)[:2].T


def montgomery_phase(free: FreeMotion) -> float:
    """Delta phi over one period in closed form: |J| P / I_r + C 4 Pi(n|m) (mpmath)."""
    import mpmath

    moments, motion = free.moments, free.motion
    p, r = motion.p, motion.r
    coefficient = free.J * (moments[r] - moments[p]) / (moments[r] * moments[p] * motion.lam)
    if motion.m == 0.0:
        third = math.pi / 2.0
    else:
        n = third_kind_parameter(free)
        with mpmath.workdps(30):
            third = float(mpmath.ellippi(n, mpmath.mpf(1) - mpmath.mpf(motion.m1)))
    total = free.J * free.period / moments[r] + 4.0 * coefficient * third
    return float(total % (2.0 * math.pi))


def solid_angle(free: FreeMotion) -> float:
    """Omega by the periodic trapezoidal rule (spectrally accurate) over one period."""
    moments, motion = free.moments, free.motion
    a, b, r = free.axes
    size = 1 << max(8, math.ceil(math.log2(128.0 * (motion.K + 1.0))))
    t = np.arange(size) * (free.period / size)
    omega = body_omega(free, t)
    Jb = moments * omega
    dJ = np.cross(Jb, omega)  # dJ/dt in the body
    s = 1.0 if Jb[0, r] > 0 else -1.0
    rate = (Jb[:, a] * dJ[:, b] - Jb[:, b] * dJ[:, a]) / (Jb[:, a] ** 2 + Jb[:, b] ** 2)
    integrand = (1.0 - s * Jb[:, r] / free.J) * s * rate
    return float(integrand.mean() * free.period)
