"""Stability of steady spin about each principal axis, and maps of the intermediate axis.

Spin about the axis of the largest or the smallest moment is stable; spin about
the axis of the middle moment is not (the intermediate axis theorem).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._kernels import stability as kernel
from ._moments import EQUAL_MOMENTS_RTOL, middle_axes
from ._validation import (
    body_axis,
    choice,
    increasing_times,
    nonnegative_number,
    nonzero_number,
    positive_number,
    principal_moments_array,
    real_array,
    real_number,
)
from .bodies import moments_from_ratios

# AxisStability (the record axis_stability returns) is importable but, as a result
# record rather than an entry point, not listed here.
__all__ = [
    "intermediate_axis_map",
    "linearized_matrix",
    "axis_stability",
    "classify_axes",
    "fit_growth_rate",
    "energy_casimir_hessian",
]


def intermediate_axis_map(a, b, rtol: float = EQUAL_MOMENTS_RTOL) -> np.ndarray:
    """Which body axis is intermediate for a handle with R1 = R2 and ratios a, b.

    Parameters
    ----------
    a, b : array_like
        H1 / R and H2 / R, positive; they broadcast against each other.
    rtol : float, optional
        Two moments closer than ``rtol`` times the largest count as equal.

    Returns
    -------
    ndarray of int
        1, 2 or 3 for the intermediate axis x1, x2 or x3; 0 where two moments are equal.

    Examples
    --------
    >>> intermediate_axis_map([3, 3], [4, 3**0.5])
    array([2, 0])
    """
    rtol = nonnegative_number("rtol", rtol)
    return middle_axes(moments_from_ratios(a, b), rtol) + 1


@dataclass(frozen=True)
class AxisStability:
    """Linear stability of steady spin about one principal axis.

    Attributes
    ----------
    axis : int
        1, 2 or 3.
    kind : str
        ``"stable"`` (the perturbation oscillates), ``"unstable"`` (it grows
        exponentially) or ``"degenerate"`` (the axis moment equals another one:
        the linearization is marginal, lambda^2 = 0).
    rate : float
        Angular frequency of the oscillation (stable) or growth rate (unstable)
        of the perturbation, ``sqrt(|lambda^2|)``, in rad/s (1/s); 0 if degenerate.
    lambda_squared : float
        The factor in d^2(omega_i)/dt^2 = lambda^2 omega_i, 1/s^2.
    """

    axis: int
    kind: str
    rate: float
    lambda_squared: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "axis", body_axis("axis", self.axis))
        choice("kind", self.kind, ("stable", "unstable", "degenerate"))
        rate = nonnegative_number("rate", self.rate)
        object.__setattr__(self, "rate", rate)
        object.__setattr__(self, "lambda_squared", real_number("lambda_squared", self.lambda_squared))


def linearized_matrix(I, axis: int, omega0: float = 1.0) -> np.ndarray:
    r"""Matrix of Euler's equations linearized about steady spin :math:`\omega_0\mathbf e_k`.

    Write :math:`\boldsymbol\omega = \omega_0\mathbf e_k + \boldsymbol\delta` in the
    torque-free equations
    :math:`\mathbf I\dot{\boldsymbol\omega} = (\mathbf I\boldsymbol\omega)\times\boldsymbol\omega`
    and keep first order in :math:`\boldsymbol\delta`: :math:`\dot\delta_k = 0`, and the two
    other components :math:`(\delta_i, \delta_j)`, :math:`i < j`, obey
    :math:`\frac{d}{dt}(\delta_i, \delta_j) = A\,(\delta_i, \delta_j)`.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments :math:`I_1, I_2, I_3` (any order), kg m^2.
    axis : int
        The spin axis k: 1, 2 or 3.
    omega0 : float, optional
        Spin rate about that axis, rad/s; nonzero.

    Returns
    -------
    ndarray, shape (2, 2)
        A, in 1/s, with zero diagonal; its eigenvalues are :math:`\pm\lambda` with
        :math:`\lambda^2 = A_{01} A_{10}`.

    Examples
    --------
    >>> linearized_matrix([1.0, 2.0, 3.0], axis=2, omega0=1.0)
    array([[ 0.        , -1.        ],
           [-0.33333333,  0.        ]])
    """
    moments = principal_moments_array("I", I)
    k = body_axis("axis", axis) - 1
    omega0 = nonzero_number("omega0", omega0)
    others = [m for m in range(3) if m != k]
    spin = omega0 * np.eye(3)[k]
    columns = []
    for m in others:
        delta = np.eye(3)[m]
        # d/d(delta) of I^-1 ((I omega) x omega) at omega = spin
        columns.append((np.cross(moments * delta, spin) + np.cross(moments * spin, delta)) / moments)
    jacobian = np.array(columns).T
    return jacobian[others, :] + 0.0


def axis_stability(I, axis: int, omega0: float = 1.0, rtol: float = EQUAL_MOMENTS_RTOL) -> AxisStability:
    r"""Linear stability of spin :math:`\omega_0` about principal axis k.

    Each of the other two components obeys :math:`\ddot\omega_i = \lambda^2\omega_i` with

    .. math::

        \lambda^2 = \omega_0^2\,\frac{(I_k - I_i)(I_j - I_k)}{I_i I_j},

    negative (oscillation at :math:`\sqrt{-\lambda^2}`) when :math:`I_k` is the
    largest or the smallest moment, positive (growth at :math:`e^{\lambda t}`)
    when it is the middle one.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (any order), kg m^2.
    axis : int
        The spin axis k: 1, 2 or 3.
    omega0 : float, optional
        Spin rate, rad/s; nonzero (its sign does not matter).
    rtol : float, optional
        :math:`I_k` closer than ``rtol`` times the largest moment to another moment
        counts as equal ("degenerate").

    Returns
    -------
    AxisStability

    Examples
    --------
    >>> s = axis_stability([1.0, 2.0, 3.0], axis=2, omega0=3.0)
    >>> s.kind, round(s.rate, 12)      # 3 sqrt((2-1)(3-2)/(1*3))
    ('unstable', 1.732050807569)
    >>> axis_stability([1.0, 2.0, 3.0], axis=3).kind
    'stable'
    >>> axis_stability([1.0, 2.0, 2.0], axis=2).kind
    'degenerate'
    """
    moments = principal_moments_array("I", I)
    k = body_axis("axis", axis)
    omega0 = nonzero_number("omega0", omega0)
    rtol = nonnegative_number("rtol", rtol)
    return AxisStability(k, *kernel.axis_stability(moments, k, omega0, rtol))


def classify_axes(
    I, omega0: float = 1.0, rtol: float = EQUAL_MOMENTS_RTOL
) -> tuple[AxisStability, AxisStability, AxisStability]:
    """:func:`axis_stability` of all three principal axes.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (any order), kg m^2.
    omega0 : float, optional
        Spin rate, rad/s; nonzero.
    rtol : float, optional
        Tolerance for equal moments.

    Returns
    -------
    tuple of three AxisStability
        For axes 1, 2, 3.

    Examples
    --------
    >>> [s.kind for s in classify_axes([62.98, 49.37, 24.61])]   # the T-handle (1, 3, 1, 4)
    ['stable', 'unstable', 'stable']
    """
    moments = principal_moments_array("I", I)
    omega0 = nonzero_number("omega0", omega0)
    rtol = nonnegative_number("rtol", rtol)
    return tuple(AxisStability(k, *kernel.axis_stability(moments, k, omega0, rtol)) for k in (1, 2, 3))


def fit_growth_rate(t, x, lower: float, upper: float) -> float:
    r"""Exponential rate of :math:`|x(t)|`, fitted by least squares to :math:`\log|x|` against t.

    Only the samples of the first stretch where ``lower <= |x| <= upper`` are used:
    above ``lower`` any decaying part has died out, below ``upper`` the motion is
    still linear.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times, s, increasing.
    x : array_like, shape (n,)
        A perturbation component, for example :math:`\omega_1(t)`.
    lower, upper : float
        Window on :math:`|x|`, same units as x; ``0 < lower < upper``.

    Returns
    -------
    float
        The fitted rate, 1/s.

    Examples
    --------
    >>> t = np.linspace(0, 10, 101)
    >>> round(fit_growth_rate(t, 1e-6 * np.exp(0.7 * t), 1e-5, 1e-3), 12)
    0.7
    """
    t = increasing_times("t", t)
    x = real_array("x", x, shape=(len(t),))
    lower = positive_number("lower", lower)
    upper = positive_number("upper", upper)
    if not lower < upper:
        raise ValueError(f"upper must exceed lower = {lower!r}, got {upper!r}")
    inside = (np.abs(x) >= lower) & (np.abs(x) <= upper)
    if not inside.any():
        raise ValueError(f"x never lies between lower = {lower!r} and upper = {upper!r}")
    start = int(np.argmax(inside))
    stop = start + int(np.argmin(inside[start:])) if not inside[start:].all() else len(t)
    if stop - start < 3:
        raise ValueError(f"x lies between lower and upper at only {stop - start} samples; need at least 3")
    slope, _ = np.polyfit(t[start:stop], np.log(np.abs(x[start:stop])), 1)
    return float(slope)


def energy_casimir_hessian(I, axis: int, J: float = 1.0) -> np.ndarray:
    r"""Hessian of the energy-Casimir function on the momentum sphere at steady spin about axis k.

    Arnold's energy-Casimir method: at :math:`\mathbf J_e = J\,\mathbf e_k` the conserved
    function :math:`H_C = H - C/I_k`, with :math:`H = \sum_i J_i^2/(2I_i)` and the Casimir
    :math:`C = |\mathbf J|^2/2`, has zero gradient. Its Hessian is
    :math:`\mathrm{diag}(1/I_i - 1/I_k)`; on the tangent plane of the sphere
    :math:`|\mathbf J| = J` (the two axes :math:`i \ne k`), and in the chart
    :math:`\mathbf J = J(u_i, u_j, \sqrt{1 - u_i^2 - u_j^2})` of the sphere itself,
    the Hessian in the dimensionless coordinates u is

    .. math::

        J^2\,\mathrm{diag}\Big(\frac1{I_i} - \frac1{I_k},\ \frac1{I_j} - \frac1{I_k}\Big).

    It is positive definite at the axis of the largest moment (a strict minimum of
    H on the sphere), negative definite at the smallest (a strict maximum), both
    nonlinearly stable; indefinite at the middle axis (a saddle).

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (any order), kg m^2.
    axis : int
        The spin axis k: 1, 2 or 3.
    J : float, optional
        :math:`|\mathbf J|` (kg m^2/s), positive.

    Returns
    -------
    ndarray, shape (2, 2)
        The Hessian (J, the energy units of H), rows and columns the axes i < j other than k.

    Examples
    --------
    >>> energy_casimir_hessian([2.0, 3.0, 4.0], axis=3, J=2.0).round(12)   # 4 (1/2 - 1/4), 4 (1/3 - 1/4)
    array([[1.        , 0.        ],
           [0.        , 0.33333333]])
    >>> bool(np.prod(np.diag(energy_casimir_hessian([2.0, 3.0, 4.0], axis=2))) < 0)   # a saddle
    True
    """
    moments = principal_moments_array("I", I)
    k = body_axis("axis", axis) - 1
    J = positive_number("J", J)
    others = [m for m in range(3) if m != k]
    return J**2 * np.diag([1.0 / moments[m] - 1.0 / moments[k] for m in others])
