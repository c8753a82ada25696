"""Lagrange's equations of a symbolic Lagrangian: equations, accelerations, integration.

A Lagrangian is a sympy expression in generalized coordinates ``q(t)`` (sympy
functions applied to the time symbol), their first derivatives and ``t``. The
Euler-Lagrange equations come from :func:`sympy.calculus.euler.euler_equations`;
this module solves them for the accelerations, turns them into a first-order
system for :func:`scipy.integrate.solve_ivp`, and evaluates expressions along the
resulting trajectories. The arguments are checked once by the public function;
the Lagrangian is then *prepared* once (a frozen record of its symbols, equations,
accelerations and lambdified functions, cached) and shared by
:func:`first_order_system`, :func:`solve_lagrange` and :class:`NumericLagrangian`.
Constrained motion (Newton's equation with a multiplier, embeddings, constraint
forces) is in :mod:`thandle.constraints`.

Units are whatever the caller uses consistently (SI in the book).

Examples
--------
>>> import sympy as sp
>>> t, m, k = sp.symbols("t m k", positive=True)
>>> x = sp.Function("x")(t)
>>> L = m * x.diff(t)**2 / 2 - k * x**2 / 2
>>> euler_lagrange_equations(L, [x], t)
[k*x(t) + m*Derivative(x(t), (t, 2))]
>>> solve_accelerations(L, [x], t)
[-k*x(t)/m]
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp
from sympy.core.function import AppliedUndef

from ._kernels import lagrange as kernel
from ._validation import increasing_times, positive_number, real_array, real_number

__all__ = [
    "euler_lagrange_equations",
    "solve_accelerations",
    "first_order_system",
    "NumericLagrangian",
    "solve_lagrange",
    "evaluate_on_trajectory",
]


# --------------------------------------------------------------------------- validation


def check_time(name: str, value: Any) -> sp.Symbol:
    """The time variable: a sympy Symbol."""
    if not isinstance(value, sp.Symbol):
        raise TypeError(
            f"{name} must be a sympy Symbol such as sympy.Symbol('t'), got {value!r} ({type(value).__name__})"
        )
    return value


def check_expression(name: str, value: Any) -> sp.Expr:
    """A scalar sympy expression (plain Python numbers are accepted and sympified)."""
    if isinstance(value, (bool, np.bool_)) or value is None or isinstance(value, (str, bytes)):
        raise TypeError(f"{name} must be a sympy expression, got {value!r} ({type(value).__name__})")
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        value = sp.sympify(value)
    if not isinstance(value, sp.Expr):
        raise TypeError(f"{name} must be a sympy expression, got {value!r} ({type(value).__name__})")
    if value.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        raise ValueError(f"{name} must be a finite expression, got {value!r}")
    return value


def check_coordinates(name: str, value: Any, time: sp.Symbol) -> list[sp.Expr]:
    """Generalized coordinates: a non-empty sequence of distinct sympy functions of ``time``."""
    if isinstance(value, (str, bytes)) or not isinstance(value, Sequence) or isinstance(value, sp.Basic):
        raise TypeError(
            f"{name} must be a list of sympy functions of {time}, such as "
            f"[sympy.Function('q')({time})], got {value!r}"
        )
    coords = list(value)
    if not coords:
        raise ValueError(f"{name} must contain at least one coordinate, got {value!r}")
    for q in coords:
        if not (isinstance(q, AppliedUndef) and q.args == (time,)):
            raise ValueError(
                f"{name} must contain sympy functions applied to the time {time}, such as "
                f"sympy.Function('q')({time}), got {q!r} in {value!r}"
            )
    if len(set(coords)) != len(coords):
        raise ValueError(f"{name} must not repeat a coordinate, got {value!r}")
    return coords


def check_parameters(name: str, value: Any) -> dict[sp.Symbol, float]:
    """Numeric values of the symbols of a Lagrangian: a mapping Symbol -> real number."""
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise TypeError(f"{name} must be a dict mapping sympy Symbols to numbers, got {value!r}")
    checked = {}
    for key, number in value.items():
        if not isinstance(key, sp.Symbol):
            raise TypeError(f"{name} keys must be sympy Symbols, got {key!r} in {value!r}")
        checked[key] = real_number(f"{name}[{key}]", number)
    return checked


def check_time_grid(name: str, value: Any) -> np.ndarray:
    """A strictly increasing 1-D array of at least two finite times."""
    return increasing_times(name, value, min_size=2)


def check_tolerance(name: str, value: Any) -> float:
    """A positive tolerance."""
    return positive_number(name, value)


# --------------------------------------------------------------------------- symbolic core


def check_lagrangian_arguments(
    lagrangian, coordinates, time
) -> tuple[sp.Expr, tuple[sp.Expr, ...], sp.Symbol]:
    """The three arguments every function of a Lagrangian takes, checked."""
    time = check_time("time", time)
    lagrangian = check_expression("lagrangian", lagrangian)
    coords = tuple(check_coordinates("coordinates", coordinates, time))
    return lagrangian, coords, time


def euler_lagrange_equations(lagrangian, coordinates, time) -> list[sp.Expr]:
    """Left-hand sides of Lagrange's equations, d/dt dL/dq' - dL/dq (each = 0).

    Built on :func:`sympy.calculus.euler.euler_equations` (which returns
    ``dL/dq - d/dt dL/dq' = 0``); the sign is flipped to the book's form.

    Parameters
    ----------
    lagrangian : sympy.Expr
        L(q, q', t) in energy units.
    coordinates : sequence of sympy functions of ``time``
        The generalized coordinates q^alpha(t).
    time : sympy.Symbol
        The time variable.

    Returns
    -------
    list of sympy.Expr
        One expression per coordinate, in the order given.

    Examples
    --------
    >>> import sympy as sp
    >>> t, g = sp.symbols("t g")
    >>> z = sp.Function("z")(t)
    >>> euler_lagrange_equations(z.diff(t)**2 / 2 - g * z, [z], t)
    [g + Derivative(z(t), (t, 2))]
    """
    return list(kernel.prepare(*check_lagrangian_arguments(lagrangian, coordinates, time)).equations)


def solve_accelerations(lagrangian, coordinates, time) -> list[sp.Expr]:
    """The accelerations q''^alpha that Lagrange's equations give, as expressions in q, q', t.

    Lagrange's equations are linear in the accelerations; they are solved with
    :func:`sympy.linear_eq_to_matrix` and ``LUsolve``, then simplified.

    Parameters
    ----------
    lagrangian, coordinates, time
        As in :func:`euler_lagrange_equations`.

    Returns
    -------
    list of sympy.Expr
        q''^alpha(q, q', t), in the order of ``coordinates``.

    Raises
    ------
    ValueError
        If the kinetic matrix d^2 L / dq' dq' is singular.

    Examples
    --------
    >>> import sympy as sp
    >>> t, g, l = sp.symbols("t g l", positive=True)
    >>> th = sp.Function("theta")(t)
    >>> L = l**2 * th.diff(t)**2 / 2 + g * l * sp.cos(th)
    >>> solve_accelerations(L, [th], t)
    [-g*sin(theta(t))/l]
    """
    return list(kernel.prepare(*check_lagrangian_arguments(lagrangian, coordinates, time)).accelerations)


def first_order_system(lagrangian, coordinates, time, parameters=None):
    """Lagrange's equations as y' = f(t, y) with y = (q, q'), ready for solve_ivp.

    Parameters
    ----------
    lagrangian, coordinates, time
        As in :func:`euler_lagrange_equations`.
    parameters : dict, optional
        Numeric values of every other symbol in the Lagrangian (masses, lengths, ...).

    Returns
    -------
    callable
        ``rhs(t, y)`` returning an ndarray of shape (2 n,): (q', q'').

    Examples
    --------
    >>> import sympy as sp
    >>> t, k = sp.symbols("t k")
    >>> x = sp.Function("x")(t)
    >>> rhs = first_order_system(x.diff(t)**2 / 2 - k * x**2 / 2, [x], t, {k: 4.0})
    >>> rhs(0.0, [1.0, 0.0])
    array([ 0., -4.])
    """
    prepared = kernel.prepare(*check_lagrangian_arguments(lagrangian, coordinates, time))
    return prepared.rhs(check_parameters("parameters", parameters))


class NumericLagrangian:
    """A Lagrangian L(q, v, t) and its first and second partial derivatives as NumPy functions.

    Used by :mod:`thandle.action` to evaluate discrete actions and their exact
    gradients and Hessians. Arrays broadcast: ``q`` and ``v`` have shape (..., n).

    Parameters
    ----------
    lagrangian, coordinates, time
        As in :func:`euler_lagrange_equations`.
    parameters : dict, optional
        Numeric values of every other symbol.

    Examples
    --------
    >>> import sympy as sp
    >>> t, k = sp.symbols("t k")
    >>> x = sp.Function("x")(t)
    >>> nl = NumericLagrangian(x.diff(t)**2 / 2 - k * x**2 / 2, [x], t, {k: 1.0})
    >>> float(nl.value([[2.0]], [[1.0]], [0.0])[0])
    -1.5
    >>> nl.dq([[2.0]], [[1.0]], [0.0])
    array([[-2.]])
    """

    def __init__(self, lagrangian, coordinates, time, parameters=None):
        prepared = kernel.prepare(*check_lagrangian_arguments(lagrangian, coordinates, time))
        parameters = check_parameters("parameters", parameters)
        q, v, _ = prepared.symbols
        plain = kernel.check_numeric(
            "lagrangian", prepared.plain(prepared.lagrangian), set(q) | set(v) | {time}, parameters
        )
        self.n = len(prepared.coordinates)
        args = [time] + q + v
        z = q + v
        grad = [sp.diff(plain, s) for s in z]
        hess = [[sp.diff(g, s) for s in z] for g in grad]
        self._value = sp.lambdify(args, plain, modules="numpy")
        self._grad = [sp.lambdify(args, g, modules="numpy") for g in grad]
        self._hess = [[sp.lambdify(args, h, modules="numpy") for h in row] for row in hess]

    def _call(self, func, q, v, t):
        q = np.asarray(q, dtype=float)
        v = np.asarray(v, dtype=float)
        t = np.asarray(t, dtype=float)
        shape = np.broadcast_shapes(q.shape[:-1], v.shape[:-1], t.shape)
        out = func(t, *np.moveaxis(q, -1, 0), *np.moveaxis(v, -1, 0))
        return np.broadcast_to(np.asarray(out, dtype=float), shape)

    def value(self, q, v, t) -> np.ndarray:
        """L(q, v, t), shape (...)."""
        return self._call(self._value, q, v, t)

    def dq(self, q, v, t) -> np.ndarray:
        """dL/dq, shape (..., n)."""
        return np.stack([self._call(f, q, v, t) for f in self._grad[: self.n]], axis=-1)

    def dv(self, q, v, t) -> np.ndarray:
        """dL/dv, shape (..., n)."""
        return np.stack([self._call(f, q, v, t) for f in self._grad[self.n :]], axis=-1)

    def hessian(self, q, v, t) -> np.ndarray:
        """Second derivatives with respect to (q, v), shape (..., 2n, 2n)."""
        rows = [np.stack([self._call(f, q, v, t) for f in row], axis=-1) for row in self._hess]
        return np.stack(rows, axis=-2)


@dataclass(frozen=True)
class LagrangeSolution:
    """A trajectory in generalized coordinates.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Times.
    q, qdot, qddot : ndarray, shape (N, n)
        Coordinates, velocities and accelerations at those times.
    """

    t: np.ndarray
    q: np.ndarray
    qdot: np.ndarray
    qddot: np.ndarray

    def __post_init__(self) -> None:
        t = real_array("t", self.t, shape=(None,))
        q = real_array("q", self.q, shape=(t.size, None))
        for name in ("t", "q", "qdot", "qddot"):
            value = t if name == "t" else real_array(name, getattr(self, name), shape=q.shape)
            object.__setattr__(self, name, value)


def solve_lagrange(
    lagrangian, coordinates, time, q0, qdot0, t_eval, parameters=None, rtol=1e-12, atol=1e-12
) -> LagrangeSolution:
    """Integrate Lagrange's equations from q(t0) = q0, q'(t0) = qdot0.

    Uses :func:`scipy.integrate.solve_ivp` with the DOP853 method.

    Parameters
    ----------
    lagrangian, coordinates, time
        As in :func:`euler_lagrange_equations`.
    q0, qdot0 : array_like, shape (n,)
        Initial coordinates and velocities.
    t_eval : array_like, shape (N,)
        Strictly increasing output times; ``t_eval[0]`` is the initial time.
    parameters : dict, optional
        Numeric values of the other symbols.
    rtol, atol : float, optional
        Tolerances of the integrator.

    Returns
    -------
    LagrangeSolution

    Examples
    --------
    >>> import numpy as np, sympy as sp
    >>> t = sp.Symbol("t")
    >>> x = sp.Function("x")(t)
    >>> sol = solve_lagrange(x.diff(t)**2 / 2 - x**2 / 2, [x], t, [1.0], [0.0], [0.0, np.pi])
    >>> round(sol.q[-1, 0], 9)
    -1.0
    """
    prepared = kernel.prepare(*check_lagrangian_arguments(lagrangian, coordinates, time))
    n = len(prepared.coordinates)
    q0 = real_array("q0", q0, shape=(n,))
    qdot0 = real_array("qdot0", qdot0, shape=(n,))
    t_eval = check_time_grid("t_eval", t_eval)
    rtol = check_tolerance("rtol", rtol)
    atol = check_tolerance("atol", atol)
    rhs = prepared.rhs(check_parameters("parameters", parameters))
    result = kernel.integrate(rhs, np.concatenate([q0, qdot0]), t_eval, rtol, atol)
    y = result.y.T
    qddot = np.array([rhs(ti, yi)[n:] for ti, yi in zip(result.t, y)])
    return LagrangeSolution(t=result.t, q=y[:, :n], qdot=y[:, n:], qddot=qddot)


def check_solution(solution, coords) -> LagrangeSolution:
    """A LagrangeSolution of ``solve_lagrange`` with one column per coordinate."""
    if not isinstance(solution, LagrangeSolution):
        raise TypeError(f"solution must be a LagrangeSolution from solve_lagrange, got {solution!r}")
    if solution.q.shape[1] != len(coords):
        raise ValueError(
            f"solution must have one column per entry of coordinates ({len(coords)}), got shape "
            f"{solution.q.shape}"
        )
    return solution


def evaluate_on_trajectory(expression, coordinates, time, solution, parameters=None) -> np.ndarray:
    """Values of an expression in q, q', q'' and t along a solved trajectory.

    Parameters
    ----------
    expression : sympy.Expr
        For example a kinetic energy or a Noether charge.
    coordinates, time
        As in :func:`euler_lagrange_equations`.
    solution : LagrangeSolution
        From :func:`solve_lagrange`.
    parameters : dict, optional
        Numeric values of the other symbols.

    Returns
    -------
    ndarray, shape (N,)

    Examples
    --------
    >>> import sympy as sp
    >>> t = sp.Symbol("t")
    >>> x = sp.Function("x")(t)
    >>> L = x.diff(t)**2 / 2 - x**2 / 2
    >>> sol = solve_lagrange(L, [x], t, [1.0], [0.0], [0.0, 1.0, 2.0])
    >>> evaluate_on_trajectory(x.diff(t)**2 / 2 + x**2 / 2, [x], t, sol).round(10)
    array([0.5, 0.5, 0.5])
    """
    time = check_time("time", time)
    expression = check_expression("expression", expression)
    coords = check_coordinates("coordinates", coordinates, time)
    solution = check_solution(solution, coords)
    parameters = check_parameters("parameters", parameters)
    return kernel.evaluate_on_trajectory(expression, coords, time, solution, parameters)
