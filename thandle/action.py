"""The action of a path on a time grid, families of varied paths, and stationary-action paths.

A path is sampled at grid times t_0 < t_1 < ... < t_N as an array ``path`` of
shape (N+1, n). On each segment [t_k, t_{k+1}] (length h_k) the velocity is the
difference quotient v_k = (q_{k+1} - q_k) / h_k, and the integral of L over
the segment is approximated by one of two quadrature rules:

``"midpoint"``
    h_k L((q_k + q_{k+1})/2, v_k, t_k + h_k/2)
``"trapezoid"``
    h_k/2 [L(q_k, v_k, t_k) + L(q_{k+1}, v_k, t_{k+1})]

Both make the discrete action S_N an O(h^2) approximation of the action
integral, and the path that makes S_N stationary (with the end points held
fixed) approaches the true trajectory with error O(h^2). The gradient and
Hessian of S_N with respect to the interior points are computed exactly from
the partial derivatives of L (:class:`thandle.lagrange.NumericLagrangian`), so
:func:`stationary_path` hands scipy.optimize an analytic gradient.

Examples
--------
>>> import numpy as np, sympy as sp
>>> t = sp.Symbol("t")
>>> x = sp.Function("x")(t)
>>> L = x.diff(t)**2 / 2                      # free particle, unit mass
>>> grid = np.linspace(0.0, 1.0, 5)
>>> discrete_action(L, [x], t, grid, 2 * grid[:, None])   # v = 2: S = 1/2 * 4 * 1
2.0
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import minimize

from ._validation import choice, count, positive_number, real_array, real_number
from .lagrange import NumericLagrangian, check_coordinates, check_parameters, check_time, check_time_grid

__all__ = [
    "oscillator_path",
    "discrete_action",
    "action_gradient",
    "action_hessian",
    "path_family",
    "family_actions",
    "stationary_path",
]

#: Quadrature rules; for each, the evaluation points of one segment as
#: (weight / h, fraction of q_k, fraction of q_{k+1}).
RULES = {
    "midpoint": ((1.0, 0.5, 0.5),),
    "trapezoid": ((0.5, 1.0, 0.0), (0.5, 0.0, 1.0)),
}


def _check_rule(rule) -> tuple:
    return RULES[choice("rule", rule, tuple(RULES))]


def _numeric(lagrangian, coordinates, time, parameters) -> NumericLagrangian:
    """The NumericLagrangian to use; arguments are validated even when one is passed in."""
    time = check_time("time", time)
    coords = check_coordinates("coordinates", coordinates, time)
    check_parameters("parameters", parameters)
    if isinstance(lagrangian, NumericLagrangian):
        if lagrangian.n != len(coords):
            raise ValueError(
                f"coordinates must match the NumericLagrangian's {lagrangian.n} coordinates, got "
                f"{coordinates!r}"
            )
        return lagrangian
    return NumericLagrangian(lagrangian, coords, time, parameters)


def _check_path(name, path, grid, n) -> np.ndarray:
    path = real_array(name, path, shape=(None, None))
    if path.shape != (grid.size, n):
        raise ValueError(
            f"{name} must have shape (points of grid, number of coordinates) = {(grid.size, n)}, "
            f"got shape {path.shape}"
        )
    return path


def _segments(grid, path, rule):
    """Yield (weight, a, b, q_point, v, t_point) arrays over all segments for each evaluation point."""
    h = np.diff(grid)
    v = np.diff(path, axis=0) / h[:, None]
    for w, a, b in rule:
        q_point = a * path[:-1] + b * path[1:]
        t_point = grid[:-1] + b * h
        yield w * h, a, b, q_point, v, t_point, h


def discrete_action(lagrangian, coordinates, time, grid, path, parameters=None, rule="midpoint") -> float:
    """The discrete action S_N of a sampled path.

    Parameters
    ----------
    lagrangian : sympy.Expr or NumericLagrangian
        L(q, q', t) (energy units), in the ``coordinates``.
    coordinates : sequence of sympy functions of ``time``
        Generalized coordinates.
    time : sympy.Symbol
        Time variable.
    grid : array_like, shape (N+1,)
        Strictly increasing times (time units).
    path : array_like, shape (N+1, n)
        q at the grid times.
    parameters : dict, optional
        Numeric values of the other symbols of L.
    rule : {"midpoint", "trapezoid"}
        Quadrature rule on each segment (see the module docstring).

    Returns
    -------
    float
        S_N (energy times time).

    Examples
    --------
    >>> import numpy as np, sympy as sp
    >>> t = sp.Symbol("t")
    >>> x = sp.Function("x")(t)
    >>> grid = np.linspace(0.0, 1.0, 3)
    >>> discrete_action(-x**2 / 2, [x], t, grid, np.ones((3, 1)), rule="trapezoid")
    -0.5
    """
    grid = check_time_grid("grid", grid)
    rule_points = _check_rule(rule)
    nl = _numeric(lagrangian, coordinates, time, parameters)
    return _action(nl, grid, _check_path("path", path, grid, nl.n), rule_points)


def _action(nl: NumericLagrangian, grid, path, rule_points) -> float:
    """:func:`discrete_action` on checked arguments."""
    total = 0.0
    for weight, _, _, q_point, v, t_point, _ in _segments(grid, path, rule_points):
        total += float(np.sum(weight * nl.value(q_point, v, t_point)))
    return total


def action_gradient(
    lagrangian, coordinates, time, grid, path, parameters=None, rule="midpoint"
) -> np.ndarray:
    """Exact gradient dS_N/dq_k of the discrete action, shape (N+1, n).

    Rows 0 and N are the derivatives with respect to the end points; with the
    ends held fixed only rows 1..N-1 matter, and they vanish on the discrete
    Euler-Lagrange path. Arguments as in :func:`discrete_action`.

    Examples
    --------
    >>> import numpy as np, sympy as sp
    >>> t = sp.Symbol("t")
    >>> x = sp.Function("x")(t)
    >>> grid = np.linspace(0.0, 1.0, 5)
    >>> g = action_gradient(x.diff(t)**2 / 2, [x], t, grid, grid[:, None] ** 2)
    >>> g[1:-1, 0].round(12)   # -h q'' = -2 h at every interior point
    array([-0.5, -0.5, -0.5])
    """
    grid = check_time_grid("grid", grid)
    rule_points = _check_rule(rule)
    nl = _numeric(lagrangian, coordinates, time, parameters)
    return _gradient(nl, grid, _check_path("path", path, grid, nl.n), rule_points)


def _gradient(nl: NumericLagrangian, grid, path, rule_points) -> np.ndarray:
    """:func:`action_gradient` on checked arguments."""
    grad = np.zeros_like(path)
    for weight, a, b, q_point, v, t_point, h in _segments(grid, path, rule_points):
        Lq = nl.dq(q_point, v, t_point)
        Lv = nl.dv(q_point, v, t_point)
        w = weight[:, None]
        grad[:-1] += w * (a * Lq - Lv / h[:, None])
        grad[1:] += w * (b * Lq + Lv / h[:, None])
    return grad


def action_hessian(lagrangian, coordinates, time, grid, path, parameters=None, rule="midpoint") -> np.ndarray:
    """Exact Hessian of S_N with respect to the interior points q_1..q_{N-1}.

    The end points are held fixed, so this is the second variation of the
    discrete action on the space of admissible variations. A negative
    eigenvalue means the path is not a minimum: some variation with fixed ends
    lowers the action. Arguments as in :func:`discrete_action`.

    Returns
    -------
    ndarray, shape ((N-1) n, (N-1) n)
        Ordered point by point: (q_1^1, ..., q_1^n, q_2^1, ...).

    Examples
    --------
    >>> import numpy as np, sympy as sp
    >>> t = sp.Symbol("t")
    >>> x = sp.Function("x")(t)
    >>> grid = np.linspace(0.0, 1.0, 4)
    >>> action_hessian(x.diff(t)**2 / 2, [x], t, grid, np.zeros((4, 1)))   # (1/h) tridiag(-1, 2, -1)
    array([[ 6., -3.],
           [-3.,  6.]])
    """
    grid = check_time_grid("grid", grid)
    rule_points = _check_rule(rule)
    nl = _numeric(lagrangian, coordinates, time, parameters)
    return _hessian(nl, grid, _check_path("path", path, grid, nl.n), rule_points)


def _hessian(nl: NumericLagrangian, grid, path, rule_points) -> np.ndarray:
    """:func:`action_hessian` on checked arguments."""
    n = nl.n
    size = grid.size
    full = np.zeros((size * n, size * n))
    eye = np.eye(n)
    for weight, a, b, q_point, v, t_point, h in _segments(grid, path, rule_points):
        M = nl.hessian(q_point, v, t_point)  # (N, 2n, 2n)
        for k in range(size - 1):
            J = np.block([[a * eye, b * eye], [-eye / h[k], eye / h[k]]])
            block = weight[k] * J.T @ M[k] @ J
            full[k * n : (k + 2) * n, k * n : (k + 2) * n] += block
    return full[n:-n, n:-n]


def oscillator_path(t, start, end, duration, omega=1.0) -> np.ndarray:
    """Exact path of a harmonic oscillator with fixed ends, the reference for least-action tests.

    x(t) = [x0 sin(omega (T - t)) + x1 sin(omega t)] / sin(omega T) solves x'' = -omega^2 x with
    x(0) = x0 and x(T) = x1, provided omega T is not a multiple of pi.

    Parameters
    ----------
    t : array_like
        Times (s) in [0, duration].
    start, end : float
        x(0) and x(T) (length units).
    duration : float
        T > 0 (s).
    omega : float, optional
        Angular frequency > 0 (rad/s).

    Returns
    -------
    ndarray, same shape as ``t``

    Examples
    --------
    >>> import numpy as np
    >>> oscillator_path(np.array([0.0, 2.0]), 1.0, 0.5, 2.0).round(12)
    array([1. , 0.5])
    """
    t = real_array("t", t)
    start = real_number("start", start)
    end = real_number("end", end)
    duration = positive_number("duration", duration)
    omega = positive_number("omega", omega)
    denominator = np.sin(omega * duration)
    if abs(denominator) < 1e-12:
        raise ValueError(
            f"duration must not be a multiple of a half period pi/omega (no unique path), got {duration!r}"
        )
    return (start * np.sin(omega * (duration - t)) + end * np.sin(omega * t)) / denominator


def path_family(true_path, variation, epsilons) -> np.ndarray:
    """Varied paths q(t, eps) = q*(t) + eps eta(t) with fixed ends.

    Parameters
    ----------
    true_path : array_like, shape (N+1, n)
        q*(t) sampled on a grid.
    variation : array_like, shape (N+1, n)
        eta(t) on the same grid; it must vanish at both ends.
    epsilons : array_like, shape (m,)
        The family parameters.

    Returns
    -------
    ndarray, shape (m, N+1, n)

    Examples
    --------
    >>> import numpy as np
    >>> tt = np.linspace(0.0, 1.0, 3)[:, None]
    >>> path_family(tt, np.sin(np.pi * tt).round(12), [0.0, 0.5])[:, :, 0]
    array([[0. , 0.5, 1. ],
           [0. , 1. , 1. ]])
    """
    return _path_family(*_check_family(true_path, variation, epsilons))


def _check_family(true_path, variation, epsilons) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The checked arguments of :func:`path_family`."""
    true_path = real_array("true_path", true_path, shape=(None, None))
    variation = real_array("variation", variation, shape=(None, None))
    if variation.shape != true_path.shape:
        raise ValueError(
            f"variation must have the shape of true_path {true_path.shape}, got shape {variation.shape}"
        )
    epsilons = real_array("epsilons", epsilons, shape=(None,))
    if true_path.shape[0] < 2:
        raise ValueError(f"true_path must have at least two points, got shape {true_path.shape}")
    if np.any(variation[0] != 0) or np.any(variation[-1] != 0):
        raise ValueError(
            f"variation must vanish at both end points (fixed ends), got {variation[0]!r} and "
            f"{variation[-1]!r}"
        )
    return true_path, variation, epsilons


def _path_family(true_path: np.ndarray, variation: np.ndarray, epsilons: np.ndarray) -> np.ndarray:
    """:func:`path_family` on checked arguments."""
    return true_path[None] + epsilons[:, None, None] * variation[None]


def family_actions(
    lagrangian, coordinates, time, grid, true_path, variation, epsilons, parameters=None, rule="midpoint"
) -> np.ndarray:
    """S(eps) for the family q* + eps eta, shape (m,).

    Arguments as in :func:`discrete_action` and :func:`path_family`.

    Examples
    --------
    >>> import numpy as np, sympy as sp
    >>> t = sp.Symbol("t")
    >>> x = sp.Function("x")(t)
    >>> grid = np.linspace(0.0, 1.0, 101)
    >>> eta = np.sin(np.pi * grid)[:, None]; eta[[0, -1]] = 0.0
    >>> S = family_actions(x.diff(t)**2 / 2, [x], t, grid, grid[:, None], eta, [-0.1, 0.0, 0.1])
    >>> S[1] < S[0] and S[1] < S[2]
    True
    """
    grid = check_time_grid("grid", grid)
    rule_points = _check_rule(rule)
    true_path, variation, epsilons = _check_family(true_path, variation, epsilons)
    nl = _numeric(lagrangian, coordinates, time, parameters)
    _check_path("true_path", true_path, grid, nl.n)  # once: every path of the family has its shape
    family = _path_family(true_path, variation, epsilons)
    return np.array([_action(nl, grid, path, rule_points) for path in family])


def stationary_path(
    lagrangian,
    coordinates,
    time,
    grid,
    start,
    end,
    initial_guess=None,
    parameters=None,
    rule="midpoint",
    gtol=1e-12,
    maxiter=200,
) -> np.ndarray:
    """The path with the given ends that minimizes the discrete action.

    The interior points are found with :func:`scipy.optimize.minimize`
    (the ``trust-exact`` trust-region method) using the exact gradient
    :func:`action_gradient` and Hessian :func:`action_hessian`. This finds a
    minimum; where the true path is only a saddle of the action (for example
    an oscillator over more than half a period) the action is not bounded
    below and minimization fails: find the stationary point with a root
    finder instead, or use :func:`action_hessian` to see why.

    Parameters
    ----------
    lagrangian, coordinates, time, grid, parameters, rule
        As in :func:`discrete_action`.
    start, end : array_like, shape (n,)
        Fixed end points q(t_0), q(t_N).
    initial_guess : array_like, shape (N+1, n), optional
        Starting path; default the straight line between the ends.
    gtol : float, optional
        Stop when the largest component of the gradient is below this.
    maxiter : int, optional
        Iteration limit.

    Returns
    -------
    ndarray, shape (N+1, n)

    Raises
    ------
    RuntimeError
        If the optimizer does not converge (no minimum found).

    Examples
    --------
    Free fall: the discrete path is exactly the parabola q = t - t^2/2 (g = 1).

    >>> import numpy as np, sympy as sp
    >>> t = sp.Symbol("t")
    >>> z = sp.Function("z")(t)
    >>> grid = np.linspace(0.0, 2.0, 9)
    >>> q = stationary_path(z.diff(t)**2 / 2 - z, [z], t, grid, [0.0], [0.0])
    >>> np.allclose(q[:, 0], grid - grid**2 / 2, atol=1e-9)
    True
    """
    grid = check_time_grid("grid", grid)
    rule_points = _check_rule(rule)  # validated before the expensive lambdify
    nl = _numeric(lagrangian, coordinates, time, parameters)
    n = nl.n
    start = real_array("start", start, shape=(n,))
    end = real_array("end", end, shape=(n,))
    gtol = positive_number("gtol", gtol)
    maxiter = count("maxiter", maxiter)
    if grid.size < 3:
        raise ValueError(f"grid must have at least three points (one interior point), got {grid.size}")
    if initial_guess is None:
        frac = ((grid - grid[0]) / (grid[-1] - grid[0]))[:, None]
        guess = start[None] + frac * (end - start)[None]
    else:
        guess = real_array("initial_guess", initial_guess, shape=(grid.size, n)).copy()
    guess[0], guess[-1] = start, end

    def full(interior):
        return np.concatenate([start[None], interior.reshape(-1, n), end[None]])

    def fun(interior):
        path = full(interior)
        value = _action(nl, grid, path, rule_points)
        grad = _gradient(nl, grid, path, rule_points)
        return value, grad[1:-1].ravel()

    def hess(interior):
        return _hessian(nl, grid, full(interior), rule_points)

    result = minimize(
        fun,
        guess[1:-1].ravel(),
        jac=True,
        hess=hess,
        method="trust-exact",
        options={"gtol": gtol, "maxiter": int(maxiter)},
    )
    path = full(result.x)
    residual = np.max(np.abs(_gradient(nl, grid, path, rule_points)[1:-1]))
    scale = np.max(np.diff(grid))
    if not np.isfinite(result.fun) or residual > 1e-8 * scale:
        raise RuntimeError(
            f"no minimum of the discrete action found (largest gradient {residual:.3g}): {result.message}"
        )
    return path
