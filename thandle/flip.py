r"""When the spinning body flips: flip times from the exact solution, and their logarithm law.

A free body spun about its intermediate axis ``q`` (the axis of the middle moment)
does not stay there. The body-frame component :math:`\omega_q(t)` of the exact
solution is ``a_q sn(u|m)``, ``u = u0 + lam t`` (see :func:`thandle.euler.torque_free_exact`),
and sn changes sign at ``u = 0, 2K, 4K, ...``. Each sign change is a **flip**: the
body's axis ``q``, which started almost parallel to the fixed angular momentum
:math:`\mathbf J`, is turned round to point almost against it (or back). So

* the **flip interval**, the time between successive sign changes of
  :math:`\omega_q`, is ``2 K(m) / lam``, half the period of omega(t)
  (:func:`thandle.euler.polhode_period`);
* for the spin :math:`\boldsymbol\omega_0 = \Omega(\mathbf e_q + \varepsilon\mathbf e_j)`
  (:func:`perturbed_spin`) with a small ``epsilon`` the first flip comes after
  exactly half an interval, and the interval grows only logarithmically,

.. math::

    T_\mathrm{flip} = \frac{2}{\lambda}\,\ln\frac{C}{\varepsilon} + O(\varepsilon^2\ln\varepsilon),
    \qquad
    \lambda^2 = \Omega^2\,\frac{(I_q - I_j)(I_k - I_q)}{I_j I_k},
    \qquad
    C = 4\sqrt{\frac{I_q (I_q - I_k)}{I_j (I_j - I_k)}},

with :math:`\lambda` the linear growth rate of :func:`thandle.stability.axis_stability`
and ``k`` the third axis (:func:`flip_interval_estimate`). The factor 2 is there
because between two flips the body passes close to the unstable axis twice as
slowly as it leaves it: it creeps in towards one of :math:`\pm\mathbf e_q` and creeps
out again, each taking :math:`(1/\lambda)\ln(C/\varepsilon)`.

Examples
--------
>>> from thandle import THandle
>>> I = THandle(1, 3, 1, 4).principal_moments()
>>> w0 = perturbed_spin(I, 1.0, 1e-6)
>>> w0
array([1.e-06, 1.e+00, 0.e+00])
>>> round(flip_interval(I, w0), 6), round(flip_interval_estimate(I, 1.0, 1e-6), 6)
(63.735449, 63.735449)
"""

from __future__ import annotations

import numpy as np

from ._kernels import flip as kernel
from ._moments import middle_axis_index
from ._validation import (
    body_axis,
    fraction,
    increasing_times,
    nonzero_number,
    nonzero_vector3,
    positive_number,
    principal_moments_array,
    real_array,
)

__all__ = [
    "middle_axis",
    "perturbed_spin",
    "flip_interval",
    "flip_times",
    "flip_interval_estimate",
    "sign_changes",
]


def check_distinct_moments(value) -> tuple[np.ndarray, int]:
    """The checked moments and the index (0, 1, 2) of the middle one, which must be distinct."""
    moments = principal_moments_array("I", value)
    q = middle_axis_index(moments)
    if q is None:
        raise ValueError(f"I must have three different moments (else no axis is intermediate), got {value!r}")
    return moments, q


def middle_axis(I) -> int:
    """The body axis (1, 2 or 3) of the middle principal moment.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), three different values.

    Returns
    -------
    int

    Examples
    --------
    >>> middle_axis([62.98, 49.37, 24.61])
    2
    """
    return check_distinct_moments(I)[1] + 1


def check_toward(moments: np.ndarray, q: int, toward) -> int:
    """The checked axis (1-based) a spin about the middle axis ``q`` is tipped towards; by
    default the other axis with the larger moment."""
    if toward is None:
        others = [k for k in (1, 2, 3) if k != q]
        return max(others, key=lambda k: moments[k - 1])
    j = body_axis("toward", toward)
    if j == q:
        raise ValueError(f"toward must differ from the intermediate axis {q}, got {toward!r}")
    return j


def perturbed_spin(I, spin, epsilon, toward=None) -> np.ndarray:
    r"""Initial angular velocity :math:`\Omega(\mathbf e_q + \varepsilon\,\mathbf e_j)`: spin about
    the intermediate axis q, tipped slightly towards axis j.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), three different values, any order.
    spin : float
        :math:`\Omega`, the spin rate about the intermediate axis (rad/s), nonzero.
    epsilon : float
        Relative size of the perturbation, ``0 < epsilon < 1``.
    toward : {1, 2, 3}, optional
        The axis j of the perturbation; by default the other axis with the larger moment.

    Returns
    -------
    ndarray, shape (3,)
        Body-frame omega0 (rad/s).

    Examples
    --------
    >>> perturbed_spin([1.0, 2.0, 3.0], 2.0, 0.01)
    array([0.  , 2.  , 0.02])
    >>> perturbed_spin([1.0, 2.0, 3.0], 2.0, 0.01, toward=1)
    array([0.02, 2.  , 0.  ])
    """
    moments, q = check_distinct_moments(I)
    q += 1
    omega = nonzero_number("spin", spin)
    eps = fraction("epsilon", epsilon)
    return kernel.perturbed_spin(q, check_toward(moments, q, toward), omega, eps)


def flip_interval(I, omega0) -> float:
    r"""Time (s) between successive flips: successive sign changes of :math:`\omega_q`, the
    body component of omega along the axis of the middle moment.

    It is half the period of omega(t), ``2 K(m) / lam``, from the exact elliptic
    solution (:func:`thandle.euler.polhode_period`). It is ``inf`` when nothing flips:
    on a separatrix (the motion creeps towards steady spin about the middle axis
    for ever) and for steady spin about any principal axis.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), three different values, any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s), not zero.

    Returns
    -------
    float

    Examples
    --------
    >>> round(flip_interval([1.0, 2.0, 3.0], [0.0, 1.0, 0.1]), 6)
    10.821061
    >>> flip_interval([1.0, 2.0, 3.0], [0.0, 1.0, 0.0])
    inf
    """
    moments, _ = check_distinct_moments(I)
    return kernel.flip_interval(moments, nonzero_vector3("omega0", omega0))


def flip_times(I, omega0, t_max) -> np.ndarray:
    r"""All flip times in ``0 < t <= t_max``: the sign changes of :math:`\omega_q(t)`, exactly.

    The first is found by root bracketing (:func:`scipy.optimize.brentq`) on the exact
    solution :func:`thandle.euler.torque_free_exact`; the others follow at the
    constant :func:`flip_interval`.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), three different values, any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s), not zero.
    t_max : float
        End of the time window (s), positive.

    Returns
    -------
    ndarray, shape (n,)
        Increasing flip times (s); empty when nothing flips before ``t_max``.

    Examples
    --------
    >>> I = [62.98145272, 49.36788456, 24.60914245]
    >>> t = flip_times(I, perturbed_spin(I, 1.0, 0.01), 80.0)
    >>> t.round(4)          # the first after half an interval, then one interval apart
    array([12.1166, 36.3499, 60.5832])
    """
    moments, q = check_distinct_moments(I)
    return kernel.flip_times(moments, q, nonzero_vector3("omega0", omega0), positive_number("t_max", t_max))


def flip_interval_estimate(I, spin, epsilon, toward=None) -> float:
    r"""Leading-order flip interval :math:`(2/\lambda)\ln(C/\varepsilon)` for the spin of
    :func:`perturbed_spin`.

    From :math:`K(m) = \ln(4/k') + O(k'^2\ln k')` with the complementary modulus
    :math:`k' = \sqrt{1 - m} = \varepsilon\sqrt{I_j(I_j - I_k)/(I_q(I_q - I_k))} + O(\varepsilon^3)`
    and the elliptic frequency ``lam`` equal to the linear growth rate
    :math:`\lambda` of :func:`thandle.stability.axis_stability` up to
    :math:`O(\varepsilon^2)`. The relative error is :math:`O(\varepsilon^2)`.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), three different values, any order.
    spin : float
        :math:`\Omega` (rad/s), nonzero.
    epsilon : float
        The perturbation, ``0 < epsilon < 1``.
    toward : {1, 2, 3}, optional
        The axis j of the perturbation, as in :func:`perturbed_spin`.

    Returns
    -------
    float
        Seconds.

    Examples
    --------
    >>> I = [1.0, 2.0, 3.0]
    >>> estimate = flip_interval_estimate(I, 1.0, 1e-3)
    >>> round(estimate, 4), round(flip_interval(I, perturbed_spin(I, 1.0, 1e-3)), 4)
    (26.8286, 26.8286)
    """
    moments, q = check_distinct_moments(I)
    q += 1
    omega = nonzero_number("spin", spin)
    eps = fraction("epsilon", epsilon)
    return kernel.flip_interval_estimate(moments, q, check_toward(moments, q, toward), omega, eps)


def sign_changes(t, x) -> np.ndarray:
    """Times where a sampled signal changes sign, by linear interpolation between samples.

    Use it on a numerical solution, for example ``solve_numeric(...)[:, 1]``, to
    count flips independently of the elliptic solution. A sample exactly at zero
    counts once, at its own time, when the signs on either side differ.

    Parameters
    ----------
    t : array_like, shape (n,)
        Increasing times (s).
    x : array_like, shape (n,)
        Samples of the signal.

    Returns
    -------
    ndarray
        Crossing times (s), increasing.

    Examples
    --------
    >>> sign_changes([0.0, 1.0, 2.0, 3.0], [1.0, -1.0, -3.0, 1.0])
    array([0.5 , 2.75])
    """
    times = increasing_times("t", t)
    values = real_array("x", x, shape=(None,))
    if times.size != values.size:
        raise ValueError(
            f"t and x must have the same length, got t of length {times.size} and x of length {values.size}"
        )
    nonzero = np.flatnonzero(values != 0.0)
    crossings = []
    for a, b in zip(nonzero[:-1], nonzero[1:]):
        if np.sign(values[a]) == np.sign(values[b]):
            continue
        if b > a + 1:  # exact zeros in between: the first one is the crossing
            crossings.append(times[a + 1])
        else:
            crossings.append(times[a] - values[a] * (times[b] - times[a]) / (values[b] - values[a]))
    return np.array(crossings, dtype=float)
