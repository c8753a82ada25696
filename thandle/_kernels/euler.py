"""The exact torque-free solution (Jacobi elliptic functions) and the integrators of
:mod:`thandle.euler`, on checked arguments.

:func:`jacobi_parameters` returns the elliptic parameters as a :data:`Motion`, whose fields are those
of :class:`thandle.euler.JacobiParameters` in the same order.
"""

from __future__ import annotations

import math
from collections import namedtuple

import numpy as np
from scipy.integrate import solve_ivp
from scipy.spatial.transform import Rotation
from scipy.special import ellipj, ellipkinc, ellipkm1

from .._moments import is_steady_spin
from .._rhs import euler_kernel, ivp_rhs

__all__: list[str] = []  # internal; not part of the public API

#: The elliptic parameters of a torque-free motion (see :class:`thandle.euler.JacobiParameters`).
Motion = namedtuple("Motion", "constant p q r amplitude lam u0 m m1 K")


# A value of |J|^2 - 2 T I_mid within this many rounding units of the size of its two
# terms is treated as exactly zero: the motion lies on the separatrix.
_SEPARATRIX_ULPS = 8.0


# Below this value of 1 - m the Jacobi functions are evaluated through one
# ascending Landen transformation (Abramowitz & Stegun 16.14), which keeps full
# accuracy as m -> 1, where scipy's direct evaluation loses up to 1e-11.
_LANDEN_BELOW = 1e-3


def parity(p: int, q: int, r: int) -> int:
    """+1 when the axes (p, q, r) are in cyclic order (1, 2, 3), else -1."""
    return 1 if (p, q, r) in ((0, 1, 2), (1, 2, 0), (2, 0, 1)) else -1


def jacobi_parameters(moments: np.ndarray, w: np.ndarray) -> Motion:
    """Elliptic parameters of the torque-free motion from omega0 (checked arguments).

    Euler's equations are homogeneous: omega0 = s v gives omega(t) = s v(s t). The
    parameters are computed for v = omega0 / max|omega0| (no overflow or underflow
    of the squares) and scaled back.
    """
    scale = float(np.max(np.abs(w)))
    if scale == 0.0:
        return Motion(True, 0, 1, 2, w.copy(), 0.0, 0.0, 0.0, 1.0, math.inf)
    original, w = w, w / scale
    a, b, c = (int(k) for k in np.argsort(moments, kind="stable"))
    Ia, Ib, Ic = moments[a], moments[b], moments[c]
    # |J|^2 - 2 T I_mid, written so that only the separatrix itself cancels
    term_a, term_c = Ia * (Ia - Ib) * w[a] ** 2, Ic * (Ic - Ib) * w[c] ** 2
    d_mid = term_a + term_c
    on_separatrix = abs(d_mid) <= _SEPARATRIX_ULPS * np.finfo(float).eps * (abs(term_a) + abs(term_c))
    if on_separatrix:
        d_mid = 0.0
    # |J|^2 > 2 T I_mid: polhode around the axis of largest moment; else the smallest
    p, q, r = (a, b, c) if d_mid >= 0 else (c, b, a)
    Ip, Iq, Ir = moments[p], moments[q], moments[r]
    # n_r = 2 T I_r - |J|^2 and d_p = |J|^2 - 2 T I_p, again free of cancellation
    n_r = Ip * (Ir - Ip) * w[p] ** 2 + Iq * (Ir - Iq) * w[q] ** 2
    d_p = Iq * (Iq - Ip) * w[q] ** 2 + Ir * (Ir - Ip) * w[r] ** 2
    lam2 = (Ir - Iq) * d_p / (Ip * Iq * Ir)
    lam = math.sqrt(lam2) if lam2 > 0 else 0.0
    if lam > 0:
        m = min(max((Iq - Ip) * n_r / ((Ir - Iq) * d_p), 0.0), 1.0)
        m1 = 0.0 if on_separatrix else min(max((Ir - Ip) * d_mid / ((Ir - Iq) * d_p), 0.0), 1.0)
    else:
        m, m1 = 0.0, 1.0
    K = float(ellipkm1(m1))
    if lam == 0 or n_r == 0 or is_steady_spin(moments, w):
        # no motion (or a wobble below 1e-154 |omega0|, whose squares underflow);
        # lam is then the frequency of small wobbles about a stable axis
        return Motion(True, p, q, r, original.copy(), lam * scale, 0.0, m, m1, K)
    amp_p = math.sqrt(n_r / (Ip * (Ir - Ip)))
    amp_q = math.sqrt(n_r / (Iq * (Ir - Iq)))
    amp_r = math.sqrt(d_p / (Ir * (Ir - Ip)))
    # signs: the dn component keeps the sign of omega_r; choose the branch where the
    # cn component starts with the sign of omega_p (|phase| <= K); then Euler's
    # equations fix the sign of the sn component for lam > 0
    s_p = -1.0 if w[p] < 0 else 1.0
    s_r = -1.0 if w[r] < 0 else 1.0
    s_q = parity(p, q, r) * np.sign(Ir - Iq) * s_p * s_r
    u0 = phase(w[q] / (s_q * amp_q), w[p] / (s_p * amp_p), m, m1, K)
    amplitude = np.array([0.0, 0.0, 0.0])
    amplitude[p], amplitude[q], amplitude[r] = s_p * amp_p, s_q * amp_q, s_r * amp_r
    return Motion(False, p, q, r, scale * amplitude, scale * lam, u0, m, m1, K)


def phase(sn0: float, cn0: float, m: float, m1: float, K: float) -> float:
    """The u0 with sn(u0|m) = sn0 and cn(u0|m) = cn0 >= 0, so |u0| <= K.

    u0 = F(phi0|m), the incomplete elliptic integral at the amplitude
    phi0 = atan2(sn0, cn0). Near m = 1 with |u0| > K/2 that integral is very
    sensitive to the rounding of m, so there u0 = +-(K - F(psi|m)) with
    sn(K - u0) = cd(u0), which is well conditioned.
    """
    norm = math.hypot(sn0, cn0)
    sn0, cn0 = sn0 / norm, cn0 / norm
    if m1 == 0.0:  # F(phi|1) = artanh(sin phi) = asinh(tan phi)
        if cn0 < 1e-150:  # asinh(x) = log(2x) for large x, without overflow
            return math.copysign(math.log(2.0 * abs(sn0)) - math.log(cn0) if cn0 > 0 else math.inf, sn0)
        return math.asinh(sn0 / cn0)
    if m1 + m * cn0 * cn0 > math.sqrt(m1):  # dn(u0)^2 > dn(K/2)^2: |u0| < K/2
        return float(ellipkinc(math.atan2(sn0, cn0), m))
    psi = math.atan2(cn0, math.sqrt(m1) * abs(sn0))  # amplitude of K - |u0|
    return math.copysign(K - float(ellipkinc(psi, m)), sn0)


def jacobi_quarter(v: np.ndarray, m: float, m1: float) -> tuple[np.ndarray, ...]:
    """sn, cn, dn for 0 <= v <= K/2 and m close to 1 (m1 = 1 - m < _LANDEN_BELOW)."""
    # ascending Landen transformation (A&S 16.14): parameter 1 - mu ~ (m1/4)^2
    k = math.sqrt(m)
    root = m1 / (1.0 + k) ** 2  # sqrt(mu1) = (1 - k) / (1 + k)
    mu = 4.0 * k / (1.0 + k) ** 2
    s, c, d, _ = ellipj(v / (1.0 + root), 1.0 - root * root)
    return (
        (1.0 + root) * s * c / d,
        (1.0 + root) / mu * (d * d - root) / d,
        (1.0 - root) / mu * (d * d + root) / d,
    )


def jacobi(u: np.ndarray, m: float, m1: float, K: float) -> tuple[np.ndarray, ...]:
    """sn(u|m), cn(u|m), dn(u|m) for any real u.

    u is reduced modulo the period 4K; for m close to 1 further to [0, K/2] by the
    symmetries of the functions, where a Landen transformation is accurate.
    """
    if m1 == 0.0:  # separatrix: the hyperbolic limit
        decay = np.exp(-np.abs(u))
        sech = 2.0 * decay / (1.0 + decay * decay)  # 1/cosh(u) without overflow
        return np.tanh(u), sech, sech
    u = u - 4.0 * K * np.round(u / (4.0 * K))  # period 4K: now in [-2K, 2K]
    if m1 >= _LANDEN_BELOW:  # scipy is accurate to ~1e-15 here
        s, c, d, _ = ellipj(u, m)
        return s, c, d
    sign = np.where(u < 0, -1.0, 1.0)
    w = np.abs(u)
    mirror = w > K  # sn(2K - w) = sn w, cn(2K - w) = -cn w, dn(2K - w) = dn w
    w = np.where(mirror, 2.0 * K - w, w)
    upper = w > 0.5 * K  # sn(K - v) = cd v, cn(K - v) = sqrt(m1) sd v, dn(K - v) = sqrt(m1) / dn v
    v = np.where(upper, K - w, w)
    s, c, d = jacobi_quarter(v, m, m1)
    root = math.sqrt(m1)
    sn = np.where(upper, c / d, s) * sign
    cn = np.where(upper, root * s / d, c) * np.where(mirror, -1.0, 1.0)
    dn = np.where(upper, root / d, d)
    return sn, cn, dn


def torque_free_exact(moments: np.ndarray, w0: np.ndarray, times: np.ndarray) -> np.ndarray:
    """:func:`thandle.euler.torque_free_exact` on checked arguments."""
    # Euler's equations are homogeneous: omega(t; s w) = s omega(s t; w). Solving for the
    # unit-size w0 / s keeps tiny or huge spins clear of underflow and overflow.
    scale = float(np.max(np.abs(w0)))
    if scale == 0.0:
        return np.zeros((times.size, 3))
    motion = jacobi_parameters(moments, w0 / scale)
    if motion.constant:
        return np.tile(w0, (times.size, 1))
    return scale * omega_at(motion, motion.u0 + motion.lam * (scale * times))


def omega_at(motion: Motion, u: np.ndarray) -> np.ndarray:
    """omega (shape (u.size, 3)) of a non-constant ``motion`` at the elliptic arguments ``u`` (1-D)."""
    if motion.m == 0.0:  # symmetric body: uniform precession, exact trigonometry
        sn, cn, dn = np.sin(u), np.cos(u), np.ones_like(u)
    else:
        sn, cn, dn = jacobi(u, motion.m, motion.m1, motion.K)
    out = np.empty((u.size, 3))
    out[:, motion.p] = motion.amplitude[motion.p] * cn
    out[:, motion.q] = motion.amplitude[motion.q] * sn
    out[:, motion.r] = motion.amplitude[motion.r] * dn
    return out


def polhode_period(moments: np.ndarray, w0: np.ndarray) -> float:
    """:func:`thandle.euler.polhode_period` on checked arguments (omega0 not zero)."""
    motion = jacobi_parameters(moments, w0)
    if motion.lam == 0.0 or motion.m1 == 0.0:
        return math.inf
    return 4.0 * motion.K / motion.lam


def solve_numeric(moments, w0, times, method, rtol, atol) -> np.ndarray:
    """:func:`thandle.euler.solve_numeric` on checked arguments."""
    if times[-1] == 0.0:
        return w0[None, :].copy()
    sol = solve_ivp(ivp_rhs(moments), (0.0, times[-1]), w0, method=method, t_eval=times, rtol=rtol, atol=atol)
    if not sol.success:  # pragma: no cover - solve_ivp reports its own reason
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    return sol.y.T.copy()


def orientation(moments, w0, times, rtol, atol) -> tuple[Rotation, np.ndarray]:
    """:func:`thandle.euler.orientation` on checked arguments."""
    acceleration = euler_kernel(moments)

    def rhs(_time: float, y: np.ndarray) -> list[float]:
        # Python floats: DOP853 calls this 12 times a step, and numpy scalars' arithmetic
        # would cost several times more
        w1, w2, w3 = y[:3].tolist()
        q = y[3:]
        x, yq, z, s = (q / np.linalg.norm(q)).tolist()
        # q (x) (omega, 0) / 2 for q = (x, y, z, s), scalar last
        return [
            *acceleration(w1, w2, w3),
            0.5 * (s * w1 + yq * w3 - z * w2),
            0.5 * (s * w2 + z * w1 - x * w3),
            0.5 * (s * w3 + x * w2 - yq * w1),
            0.5 * -(x * w1 + yq * w2 + z * w3),
        ]

    y0 = np.concatenate([w0, [0.0, 0.0, 0.0, 1.0]])
    if times[-1] == 0.0:
        return Rotation.from_quat([y0[3:]]), w0[None, :].copy()
    sol = solve_ivp(rhs, (0.0, times[-1]), y0, method="DOP853", t_eval=times, rtol=rtol, atol=atol)
    if not sol.success:  # pragma: no cover
        raise RuntimeError(f"solve_ivp failed: {sol.message}")
    quats = sol.y[3:].T
    quats = quats / np.linalg.norm(quats, axis=1, keepdims=True)
    return Rotation.from_quat(quats), sol.y[:3].T.copy()
