r"""Polhodes: where the energy ellipsoid meets the momentum sphere.

In the body frame the angular momentum :math:`\mathbf J` of a torque-free body
keeps two scalars fixed,

.. math::

    \frac{J_1^2}{I_1} + \frac{J_2^2}{I_2} + \frac{J_3^2}{I_3} = 2T
    \quad\text{(energy ellipsoid)}, \qquad
    J_1^2 + J_2^2 + J_3^2 = J^2 \quad\text{(momentum sphere)},

so it moves on a curve where the two surfaces meet: a polhode. This module
draws those curves in closed form (no integration), together with the
separatrices :math:`J^2 = 2 T I_\mathrm{mid}` and the six fixed points
:math:`\pm\sqrt{2 T I_k}\,\mathbf e_k`. The moments may be given in any order.

Units: moments in kg m^2, energy in J, angular momentum in kg m^2 / s (or any
consistent set).

Examples
--------
>>> I = [62.98, 49.37, 24.61]          # the T-handle THandle(1, 3, 1, 4)
>>> curves = polhode(I, T=1.0, J=10.5, n=50)
>>> curves.shape                       # two branches, 50 points each, 3 components
(2, 50, 3)
>>> encircled_axis(I, T=1.0, J=10.5)   # J^2 > 2 T I_2: the curves circle axis 1
1
"""

from __future__ import annotations

import numpy as np

from ._kernels import polhode as kernel
from ._validation import count, positive_number, principal_moments_array

__all__ = [
    "fixed_points",
    "momentum_bounds",
    "encircled_axis",
    "polhode",
    "separatrices",
    "polhode_family",
    "energy_ellipsoid_surface",
]


def _setup(I, T):
    moments = principal_moments_array("I", I)
    energy = positive_number("T", T)
    order = np.argsort(moments, kind="stable")
    return moments, energy, order


def fixed_points(I, T) -> np.ndarray:
    r"""The six fixed points :math:`\pm\sqrt{2 T I_k}\,\mathbf e_k` of J on the energy ellipsoid.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments :math:`I_1, I_2, I_3` (any order), kg m^2.
    T : float
        Kinetic energy, J; positive.

    Returns
    -------
    ndarray, shape (3, 2, 3)
        ``points[k - 1, 0]`` is :math:`+\sqrt{2TI_k}\,\mathbf e_k` and
        ``points[k - 1, 1]`` its negative, in kg m^2 / s.

    Examples
    --------
    >>> fixed_points([1, 2, 2], T=1.0)[0]
    array([[ 1.41421356,  0.        ,  0.        ],
           [-1.41421356,  0.        ,  0.        ]])
    """
    moments, energy, _ = _setup(I, T)
    return kernel.fixed_points(moments, energy)


def momentum_bounds(I, T) -> np.ndarray:
    r"""The smallest, separatrix and largest :math:`|\mathbf J|` at energy T.

    The sphere meets the ellipsoid only for
    :math:`\sqrt{2TI_\mathrm{min}} \le |\mathbf J| \le \sqrt{2TI_\mathrm{max}}`;
    the separatrix is at :math:`|\mathbf J| = \sqrt{2TI_\mathrm{mid}}`.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (any order), kg m^2.
    T : float
        Kinetic energy, J; positive.

    Returns
    -------
    ndarray, shape (3,)
        :math:`\sqrt{2TI}` for the sorted moments, kg m^2 / s.

    Examples
    --------
    >>> momentum_bounds([3, 1, 2], T=0.5)**2
    array([1., 2., 3.])
    """
    moments, energy, order = _setup(I, T)
    return np.sqrt(2 * energy * moments[order])


def _check_J(J, moments, energy, order):
    J = positive_number("J", J)
    low, high = 2 * energy * moments[order[0]], 2 * energy * moments[order[2]]
    if not (low * (1 - kernel.RTOL) <= J**2 <= high * (1 + kernel.RTOL)):
        raise ValueError(
            f"J must lie between sqrt(2 T I_min) = {np.sqrt(low):.6g} and sqrt(2 T I_max) = "
            f"{np.sqrt(high):.6g} for the sphere to meet the ellipsoid, got {J!r}"
        )
    return J


def encircled_axis(I, T, J) -> int:
    r"""The body axis (1, 2 or 3) that the polhode of :math:`|\mathbf J|` winds around.

    Above the separatrix (:math:`J^2 > 2TI_\mathrm{mid}`) it is the axis of the
    largest moment, below it the axis of the smallest; 0 on the separatrix.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (any order), kg m^2.
    T : float
        Kinetic energy, J; positive.
    J : float
        Magnitude of the angular momentum, kg m^2 / s, within :func:`momentum_bounds`.

    Returns
    -------
    int

    Examples
    --------
    >>> encircled_axis([3, 1, 2], T=0.5, J=1.1), encircled_axis([3, 1, 2], T=0.5, J=1.6)
    (2, 1)
    >>> encircled_axis([3, 1, 2], T=0.5, J=2**0.5)
    0
    """
    moments, energy, order = _setup(I, T)
    return kernel.encircled_axis(moments, energy, _check_J(J, moments, energy, order))


def polhode(I, T, J, n: int = 200) -> np.ndarray:
    r"""The two closed polhodes of :math:`|\mathbf J| = J` on the energy ellipsoid of T.

    Let :math:`p` be the encircled axis (:func:`encircled_axis`) and
    :math:`q, r` the other two. Eliminating :math:`J_p` between the two
    surfaces leaves an ellipse for :math:`(J_q, J_r)`,

    .. math::

        J_q^2\Big(\frac1{I_q}-\frac1{I_p}\Big) + J_r^2\Big(\frac1{I_r}-\frac1{I_p}\Big)
        = 2T - \frac{J^2}{I_p},

    so :math:`J_q = A\cos\varphi`, :math:`J_r = B\sin\varphi` and
    :math:`J_p = \pm\sqrt{J^2 - J_q^2 - J_r^2}`, one branch for each sign.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (any order), kg m^2.
    T : float
        Kinetic energy, J; positive.
    J : float
        Magnitude of the angular momentum, kg m^2 / s, between
        :math:`\sqrt{2TI_\mathrm{min}}` and :math:`\sqrt{2TI_\mathrm{max}}` and not
        on the separatrix (use :func:`separatrices` there).
    n : int, optional
        Points per branch; the first and last coincide, so a plot closes.

    Returns
    -------
    ndarray, shape (2, n, 3)
        Branch 0 has :math:`J_p > 0`, branch 1 :math:`J_p < 0`; points in kg m^2 / s.
        At the two ends of the range each branch shrinks to a fixed point.

    Examples
    --------
    >>> I = np.array([1.0, 2.0, 3.0])
    >>> c = polhode(I, T=0.5, J=1.7, n=8)
    >>> np.allclose((c**2).sum(-1), 1.7**2) and np.allclose((c**2 / I).sum(-1), 1.0)
    True
    >>> polhode(I, T=0.5, J=2**0.5)
    Traceback (most recent call last):
    ...
    ValueError: J = 1.4142135623730951 is on the separatrix J^2 = 2 T I_mid; use separatrices()
    """
    moments, energy, order = _setup(I, T)
    J = _check_J(J, moments, energy, order)
    n = count("n", n, minimum=2)
    if kernel.regime(J**2, moments, energy, order) == 0:
        raise ValueError(f"J = {J!r} is on the separatrix J^2 = 2 T I_mid; use separatrices()")
    return kernel.polhode(moments, energy, J, n)


def separatrices(I, T, n: int = 200) -> np.ndarray:
    r"""The two separatrices :math:`J^2 = 2TI_\mathrm{mid}`: great circles through the middle axis.

    With :math:`a, m, c` the axes of the smallest, middle and largest moment,
    subtracting :math:`J^2/I_m` from the energy equation leaves
    :math:`J_a^2(1/I_a - 1/I_m) = J_c^2(1/I_m - 1/I_c)`: two planes that contain
    the middle axis. Each cuts the sphere of radius :math:`\sqrt{2TI_m}` in a
    great circle through the unstable fixed points :math:`\pm\sqrt{2TI_m}\,\mathbf e_m`.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (any order), kg m^2; not all three equal.
    T : float
        Kinetic energy, J; positive.
    n : int, optional
        Points per circle; the first and last coincide.

    Returns
    -------
    ndarray, shape (2, n, 3)
        The two circles, starting at :math:`+\sqrt{2TI_m}\,\mathbf e_m`, kg m^2 / s.
        For a symmetric body (the middle moment equal to another) the two
        planes coincide and both entries hold the same circle of fixed points.

    Examples
    --------
    >>> s = separatrices([1.0, 2.0, 3.0], T=1.0, n=5)
    >>> s[:, 0]                                # both start on the middle axis
    array([[0., 2., 0.],
           [0., 2., 0.]])
    """
    moments, energy, order = _setup(I, T)
    n = count("n", n, minimum=2)
    a, m, c = order
    if moments[c] - moments[a] <= kernel.RTOL * moments[c]:
        raise ValueError(
            f"I has three equal moments, so every axis is principal and there is no separatrix, got {I!r}"
        )
    return kernel.separatrices(moments, energy, n)


def polhode_family(I, T, per_regime: int = 4, n: int = 200):
    r"""Polhodes for a family of :math:`|\mathbf J|` at fixed energy, on both sides of the separatrix.

    The values of :math:`J^2` are spaced evenly between :math:`2TI_\mathrm{min}`
    and :math:`2TI_\mathrm{mid}` (curves around the axis of the smallest moment)
    and between :math:`2TI_\mathrm{mid}` and :math:`2TI_\mathrm{max}` (around the
    largest), ends and separatrix excluded. A side of zero width (symmetric body)
    contributes no curves.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (any order), kg m^2.
    T : float
        Kinetic energy, J; positive.
    per_regime : int, optional
        Curves on each side of the separatrix.
    n : int, optional
        Points per branch.

    Returns
    -------
    J : ndarray, shape (m,)
        The magnitudes used, increasing, kg m^2 / s.
    curves : ndarray, shape (m, 2, n, 3)
        ``curves[i]`` is :func:`polhode` of ``J[i]``.

    Examples
    --------
    >>> J, curves = polhode_family([1.0, 2.0, 3.0], T=0.5, per_regime=1, n=10)
    >>> J**2
    array([1.5, 2.5])
    >>> curves.shape
    (2, 2, 10, 3)
    """
    moments, energy, _ = _setup(I, T)
    per_regime = count("per_regime", per_regime, minimum=1)
    n = count("n", n, minimum=2)
    return kernel.polhode_family(moments, energy, per_regime, n)


def energy_ellipsoid_surface(I, T, n: int = 40):
    r"""A mesh of the energy ellipsoid :math:`\sum_k J_k^2 / I_k = 2T`, for plotting.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (any order), kg m^2.
    T : float
        Kinetic energy, J; positive.
    n : int, optional
        Mesh lines in each angle.

    Returns
    -------
    X, Y, Z : ndarray, shape (n, n)
        Components :math:`J_1, J_2, J_3` of the mesh points, kg m^2 / s.

    Examples
    --------
    >>> X, Y, Z = energy_ellipsoid_surface([1.0, 2.0, 3.0], T=0.5, n=6)
    >>> np.allclose(X**2 / 1 + Y**2 / 2 + Z**2 / 3, 1.0)
    True
    """
    moments, energy, _ = _setup(I, T)
    n = count("n", n, minimum=2)
    return kernel.ellipsoid_mesh(np.sqrt(2 * energy * moments), n, n)
