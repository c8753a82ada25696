r"""Internal dissipation that keeps |J|: a spinning body relaxes to its major axis.

A real body flexes, sloshes or rubs inside, so it loses kinetic energy while no
external torque acts and its angular momentum is kept. The double-bracket
dissipation of Bloch, Krishnaprasad, Marsden and Ratiu (1996) models this in the
body frame of principal axes:

.. math::

    \dot{\mathbf J} = \mathbf J\times\boldsymbol\omega
        + \gamma\,\frac{\mathbf J\times(\mathbf J\times\boldsymbol\omega)}{|\mathbf J|},
    \qquad \boldsymbol\omega = \mathbf I^{-1}\mathbf J,

with a dimensionless rate :math:`\gamma \ge 0`. The first term is Euler's torque-free
equation. Both terms are perpendicular to J, so :math:`|\mathbf J|` is constant; the
kinetic energy :math:`T = \tfrac12\mathbf J\cdot\boldsymbol\omega` changes at the rate

.. math::

    \dot T = \boldsymbol\omega\cdot\dot{\mathbf J}
    = \frac{\gamma}{|\mathbf J|}\big[(\mathbf J\cdot\boldsymbol\omega)^2
      - |\mathbf J|^2|\boldsymbol\omega|^2\big] \le 0,

(Cauchy-Schwarz), with equality only where omega is parallel to J: steady spin about
a principal axis. On the sphere of fixed |J| the energy is least at the axis of the
largest moment, so every motion that does not start exactly at another fixed point
ends spinning about the major axis. Near it a perturbation decays at about
:math:`\gamma|\mathbf J|(1/I_i - 1/I_\mathrm{max})` for each other axis i.

Units: moments in kg m^2, omega in rad/s, times in s; the rate is a pure number.

Examples
--------
>>> import numpy as np
>>> w = relax([1.0, 2.0, 3.0], [1.0, 0.1, 0.1], [0.0, 60.0], rate=1.0)
>>> J = np.array([1.0, 2.0, 3.0]) * w[-1]
>>> bool(abs(abs(J[2]) / np.linalg.norm(J) - 1.0) < 1e-12)     # spinning about axis 3
True
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from ._validation import nonnegative_number, nonzero_vector3, principal_moments_array, real_array

__all__ = ["relax"]

#: Integrator tolerances: relative, and absolute in units of |J|.
_RTOL = 1e-12
_ATOL = 1e-13


def _times(value) -> np.ndarray:
    """Output times as thandle.euler's integrators take them: 0 <= t[0] < t[1] < ..."""
    t = real_array("t", value, shape=(None,))
    if t.size == 0:
        raise ValueError(f"t must contain at least one time, got {value!r}")
    if t[0] < 0:
        raise ValueError(f"t must start at or after t = 0 (omega0 is the value at t = 0), got {value!r}")
    if np.any(np.diff(t) <= 0):
        raise ValueError(f"t must be strictly increasing, got {value!r}")
    return t


def _relax(moments: np.ndarray, omega0: np.ndarray, t: np.ndarray, rate: float) -> np.ndarray:
    """Kernel of :func:`relax` (arguments checked): integrate J, return omega."""
    inverse = 1.0 / moments
    J0 = moments * omega0
    size = float(np.linalg.norm(J0))

    i1, i2, i3 = inverse
    array = np.array

    # The cross products written out: np.cross on one 3-vector costs ten times this.
    def rhs(_t, J):
        j1, j2, j3 = J
        w1, w2, w3 = i1 * j1, i2 * j2, i3 * j3
        f1, f2, f3 = j2 * w3 - j3 * w2, j3 * w1 - j1 * w3, j1 * w2 - j2 * w1  # J x omega
        if rate == 0.0:
            return array((f1, f2, f3))
        g1, g2, g3 = j2 * f3 - j3 * f2, j3 * f1 - j1 * f3, j1 * f2 - j2 * f1  # J x (J x omega)
        return array((f1 + rate * g1 / size, f2 + rate * g2 / size, f3 + rate * g3 / size))

    if t[-1] == 0.0:
        return np.tile(omega0, (t.size, 1))
    result = solve_ivp(rhs, (0.0, float(t[-1])), J0, method="DOP853", t_eval=t, rtol=_RTOL, atol=_ATOL * size)
    if not result.success:  # pragma: no cover - DOP853 does not fail on this smooth system
        raise RuntimeError(f"solve_ivp failed: {result.message}")
    return result.y.T * inverse


def relax(I, omega0, t, rate) -> np.ndarray:
    r"""Body-frame angular velocity under internal dissipation that keeps |J|.

    Integrates :math:`\dot{\mathbf J} = \mathbf J\times\boldsymbol\omega + \gamma\,
    \mathbf J\times(\mathbf J\times\boldsymbol\omega)/|\mathbf J|` (module docstring)
    with :func:`scipy.integrate.solve_ivp`, DOP853, ``rtol = 1e-12``,
    ``atol = 1e-13 |J|``. ``rate = 0`` is torque-free motion (Euler's equations).
    The same |J| appears in the denominator throughout, as it is exact.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order.
    omega0 : array_like, shape (3,)
        Body-frame angular velocity at t = 0 (rad/s); not zero.
    t : array_like, shape (n,)
        Output times (s), ``0 <= t[0] < t[1] < ...``.
    rate : float
        The dimensionless dissipation rate gamma, >= 0.

    Returns
    -------
    ndarray, shape (n, 3)
        omega(t) (rad/s), components in the order of ``I``.

    Examples
    --------
    >>> import numpy as np
    >>> I = np.array([1.0, 2.0, 3.0]); t = np.linspace(0.0, 5.0, 6)
    >>> w = relax(I, [0.2, 1.0, 0.3], t, rate=0.1)
    >>> J = np.linalg.norm(I * w, axis=1); T = 0.5 * np.sum(I * w * w, axis=1)
    >>> bool(np.allclose(J, J[0], rtol=1e-10)), bool(np.all(np.diff(T) < 0))
    (True, True)
    >>> relax(I, [0.2, 1.0, 0.3], t, rate=-0.1)
    Traceback (most recent call last):
    ...
    ValueError: rate must be non-negative, got -0.1
    """
    moments = principal_moments_array("I", I)
    omega0 = nonzero_vector3("omega0", omega0)
    t = _times(t)
    rate = nonnegative_number("rate", rate)
    return _relax(moments, omega0, t, rate)
