r"""Internal dissipation that keeps :math:`|\mathbf J|`: a spinning body relaxes to its major axis.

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
a principal axis. On the sphere of fixed :math:`|\mathbf J|` the energy is least at the axis of the
largest moment, and almost every motion ends spinning about it: the exceptions, a set
of zero area on the sphere, are the steady spins about the two other axes and the
motions on the four stable curves of the middle axis. That axis stays a saddle under
dissipation, and a motion on one of its stable curves
(:func:`~thandle.dissipation.middle_axis_stable_manifolds`) ends at
:math:`\pm|\mathbf J|\mathbf e_\mathrm{mid}`.

Near the major axis, with :math:`a_i = 1/I_i - 1/I_\mathrm{max} > 0` for the two other
axes and :math:`J_0 = |\mathbf J|`, the linearized motion has the matrix
:math:`J_0\begin{pmatrix}-\gamma a_1 & \mp a_2\\ \pm a_1 & -\gamma a_2\end{pmatrix}`
(trace :math:`-\gamma J_0(a_1 + a_2)`, determinant :math:`J_0^2 a_1 a_2(1 + \gamma^2)`).
When :math:`\gamma^2(a_1 - a_2)^2 < 4a_1a_2` its eigenvalues are complex: J spirals in,
and both components decay at the same rate :math:`\gamma J_0(a_1 + a_2)/2`. For larger
:math:`\gamma` the axis is a node with two real rates, which tend to
:math:`\gamma J_0 a_1` and :math:`\gamma J_0 a_2`, one per axis, only in the limit of
strong damping, :math:`\gamma^2(a_1 - a_2)^2 \gg 4a_1a_2`.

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

from ._moments import middle_axis_index
from ._validation import (
    nonnegative_number,
    nonzero_vector3,
    positive_number,
    principal_moments_array,
    real_array,
)

__all__ = ["middle_axis_stable_manifolds", "relax"]

#: Integrator tolerances: relative, and absolute in units of |J|.
_RTOL = 1e-12
_ATOL = 1e-13
#: Distance from the saddle, in units of |J|, at which a stable curve is started.
_MANIFOLD_OFFSET = 1e-9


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

    i1, i2, i3 = inverse.tolist()
    array = np.array

    # The cross products written out: np.cross on one 3-vector costs ten times this. On
    # Python floats (tolist): numpy scalars' arithmetic, the same IEEE operations, costs more.
    def rhs(_t, J):
        j1, j2, j3 = J.tolist()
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
    r"""Body-frame angular velocity under internal dissipation that keeps :math:`|\mathbf J|`.

    Integrates :math:`\dot{\mathbf J} = \mathbf J\times\boldsymbol\omega + \gamma\,
    \mathbf J\times(\mathbf J\times\boldsymbol\omega)/|\mathbf J|` (module docstring)
    with :func:`scipy.integrate.solve_ivp`, DOP853, ``rtol = 1e-12``,
    ``atol = 1e-13 |J|``. ``rate = 0`` is torque-free motion (Euler's equations).
    The same :math:`|\mathbf J|` appears in the denominator throughout, as it is exact.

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


def _linearization(moments: np.ndarray, axis: int, size: float, rate: float) -> np.ndarray:
    """Jacobian (3 x 3, 1/s) of the right-hand side of :func:`_relax` at J = size e_axis.

    With J0 = size e_axis, omega0 = J0 / I_axis and W = diag(1/I):
    d(J x omega) = delta x omega0 + J0 x (W delta), and, |J| held at size,
    d[J (J.omega) - omega |J|^2] / size
    = [(J0.omega0) delta + J0 (omega0.delta + J0.W delta) - size^2 W delta - 2 omega0 (J0.delta)] / size.
    """
    J0 = np.zeros(3)
    J0[axis] = size
    omega0 = J0 / moments
    W = np.diag(1.0 / moments)

    def skew(v):
        return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])

    torque_free = -skew(omega0) + skew(J0) @ W
    double_bracket = (
        np.dot(J0, omega0) * np.eye(3)
        + np.outer(J0, omega0 + W @ J0)
        - size**2 * W
        - 2.0 * np.outer(omega0, J0)
    ) / size
    return torque_free + rate * double_bracket


def _stable_manifolds(moments: np.ndarray, size: float, rate: float, t: np.ndarray) -> np.ndarray:
    """Kernel of :func:`middle_axis_stable_manifolds` (arguments checked)."""
    middle = middle_axis_index(moments)
    eigenvalues, eigenvectors = np.linalg.eig(_linearization(moments, middle, size, rate))
    stable = np.real(eigenvectors[:, int(np.argmin(np.real(eigenvalues)))])
    stable /= np.linalg.norm(stable)
    inverse = 1.0 / moments
    # Backwards in time: K(s) = -J(-s) obeys relax's equation with the opposite rate
    # (J x omega is even in J, the double bracket odd), so the curve is followed forward
    # from near the saddle with rate -gamma, and J(-s) = -K(s).
    branches = []
    for saddle_sign in (1.0, -1.0):
        for side in (1.0, -1.0):
            start = np.zeros(3)
            start[middle] = saddle_sign
            start = start + side * _MANIFOLD_OFFSET * stable
            start = size * start / np.linalg.norm(start)
            K = _relax(moments, -start * inverse, t, -rate) * moments
            branches.append(-K)
    return np.array(branches)


def middle_axis_stable_manifolds(I, rate, t, J=1.0) -> np.ndarray:
    r"""The four curves on the sphere ``|J| = J`` along which a dissipating body ends at the middle axis.

    Under the dissipation of :func:`~thandle.dissipation.relax` the middle axis is a saddle
    on the sphere: each of the two points :math:`\pm J\mathbf e_\mathrm{mid}` has one
    stable direction, and the motions that end there come in along two curves, its stable
    manifold. Each curve is computed backwards in time from a point :math:`10^{-9}J` from
    its saddle along the stable eigenvector of the linearized motion (DOP853, as
    :func:`~thandle.dissipation.relax`). With ``rate = 0`` the curves are the four arcs of
    the separatrix. With ``rate > 0`` they come from the minor axis (T rises backwards in
    time, and the only fixed point above the saddle is the maximum of H) and divide the
    sphere into the motions that end at :math:`+J\mathbf e_\mathrm{max}` and those that
    end at :math:`-J\mathbf e_\mathrm{max}`.

    Parameters
    ----------
    I : array_like, shape (3,)
        Principal moments (kg m^2), any order; three different values.
    rate : float
        The dimensionless dissipation rate gamma of :func:`~thandle.dissipation.relax`, >= 0.
    t : array_like, shape (n,)
        Times before the start point (s), ``0 <= t[0] < t[1] < ...``.
    J : float, optional
        :math:`|\mathbf J|` (kg m^2/s), positive.

    Returns
    -------
    ndarray, shape (4, n, 3)
        Body-frame J (kg m^2/s) at the times ``-t``, components in the order of ``I``:
        two curves ending at :math:`+J\mathbf e_\mathrm{mid}`, then two ending at
        :math:`-J\mathbf e_\mathrm{mid}`.

    Examples
    --------
    >>> import numpy as np
    >>> I = np.array([3.0, 2.0, 1.0])                               # kg m^2
    >>> curves = middle_axis_stable_manifolds(I, rate=1.0, t=[0.0, 10.0, 40.0], J=3.0)
    >>> bool(np.allclose(np.abs(curves[:, 0, 1]), 3.0))          # they end at the saddles +-J e2
    True
    >>> bool(np.allclose(np.abs(curves[:, -1, 2]), 3.0))         # and come from the minor axis
    True
    >>> w = relax(I, curves[0, 1] / I, [0.0, 10.0], rate=1.0)    # from 10 s before the end ...
    >>> bool(np.linalg.norm(I * w[-1] - curves[0, 0]) < 1e-6)     # ... to the saddle, not to e1
    True
    >>> middle_axis_stable_manifolds([1.0, 2.0, 2.0], rate=0.5, t=[0.0, 1.0])
    Traceback (most recent call last):
    ...
    ValueError: I must have three different moments (a middle axis), got [1.0, 2.0, 2.0]
    """
    moments = principal_moments_array("I", I)
    rate = nonnegative_number("rate", rate)
    t = _times(t)
    size = positive_number("J", J)
    if middle_axis_index(moments) is None:
        raise ValueError(f"I must have three different moments (a middle axis), got {I!r}")
    return _stable_manifolds(moments, size, rate, t)
