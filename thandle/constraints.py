"""Constrained motion: Newton's equation with a Lagrange multiplier, embeddings, constraint forces.

For a particle held on a surface ``f(x, t) = 0`` the motion that
:func:`thandle.lagrange.solve_lagrange` finds in generalized coordinates can also
be found from Newton's equation with a Lagrange multiplier,

    m x'' = F + lambda grad f,

where ``lambda`` follows from the constraint's second time derivative
(``f'' = 0``, optionally with Baumgarte stabilization
``f'' + 2 a f' + a^2 f = 0``). :func:`newton_with_multiplier` integrates that;
:func:`embed_trajectory` and :func:`constraint_force_from_lagrange` map a
generalized-coordinate solution back to Cartesian space, so the two can be
compared.

Units are whatever the caller uses consistently (SI in the book).

Examples
--------
>>> import numpy as np, sympy as sp
>>> from thandle.lagrange import solve_lagrange
>>> t = sp.Symbol("t")
>>> th = sp.Function("theta")(t)
>>> sol = solve_lagrange(th.diff(t)**2 / 2, [th], t, [0.0], [1.0], [0.0, np.pi])
>>> x, v, a = embed_trajectory([sp.cos(th), sp.sin(th)], [th], t, sol)
>>> x[-1].round(9) + 0.0
array([-1.,  0.])
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp

from ._kernels.lagrange import check_numeric, evaluate_on_trajectory, integrate, plain_symbols, to_plain
from ._validation import nonnegative_number, positive_number, real_array
from .lagrange import (
    check_coordinates,
    check_expression,
    check_parameters,
    check_solution,
    check_time,
    check_time_grid,
    check_tolerance,
)

# MultiplierSolution, the record newton_with_multiplier returns, is importable but not an entry point
__all__ = ["newton_with_multiplier", "embed_trajectory", "constraint_force_from_lagrange"]


@dataclass(frozen=True)
class MultiplierSolution:
    """Motion of a particle on a surface from Newton's equation with a multiplier.

    Attributes
    ----------
    t : ndarray, shape (N,)
        Times.
    x, v : ndarray, shape (N, d)
        Cartesian position and velocity.
    multiplier : ndarray, shape (N,)
        lambda(t).
    constraint_force : ndarray, shape (N, d)
        lambda grad f, the force the surface exerts (force units).
    constraint_value : ndarray, shape (N,)
        f(x(t), t), zero on the exact motion: a measure of drift off the surface.
    """

    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    multiplier: np.ndarray
    constraint_force: np.ndarray
    constraint_value: np.ndarray

    def __post_init__(self) -> None:
        t = real_array("t", self.t, shape=(None,))
        x = real_array("x", self.x, shape=(t.size, None))
        object.__setattr__(self, "t", t)
        object.__setattr__(self, "x", x)
        for name in ("v", "constraint_force"):
            object.__setattr__(self, name, real_array(name, getattr(self, name), shape=x.shape))
        for name in ("multiplier", "constraint_value"):
            object.__setattr__(self, name, real_array(name, getattr(self, name), shape=t.shape))


def newton_with_multiplier(
    mass,
    potential,
    constraint,
    positions,
    time,
    x0,
    v0,
    t_eval,
    parameters=None,
    stabilization=0.0,
    rtol=1e-12,
    atol=1e-12,
) -> MultiplierSolution:
    """Integrate m x'' = -grad V + lambda grad f on the surface f(x, t) = 0.

    The multiplier is eliminated with the constraint's second time derivative:
    substituting x'' = (F + lambda grad f)/m into ``f'' + 2 a f' + a^2 f = 0``
    (``a`` = ``stabilization``; ``a = 0`` is the exact condition f'' = 0, a > 0
    is Baumgarte's stabilization, which pulls numerical drift back to the
    surface) gives an equation linear in lambda.

    Parameters
    ----------
    mass : float
        Mass m (> 0).
    potential : sympy.Expr
        V(x, t) in terms of ``positions``; the applied force is F = -grad V.
    constraint : sympy.Expr
        f(x, t); the particle stays on f = 0.
    positions : sequence of sympy functions of ``time``
        Cartesian coordinates, e.g. ``[x(t), y(t), z(t)]``.
    time : sympy.Symbol
        The time variable.
    x0, v0 : array_like, shape (d,)
        Initial position (on the surface) and velocity (tangent to it).
    t_eval : array_like, shape (N,)
        Strictly increasing output times.
    parameters : dict, optional
        Numeric values of other symbols in ``potential`` and ``constraint``.
    stabilization : float, optional
        Baumgarte rate a >= 0 (1/time units).
    rtol, atol : float, optional
        Integrator tolerances.

    Returns
    -------
    MultiplierSolution

    Examples
    --------
    A bead on a circle of radius 1 without gravity moves at constant speed; the
    surface pulls it inward with force m v^2 / r.

    >>> import sympy as sp
    >>> t = sp.Symbol("t")
    >>> x, y = sp.Function("x")(t), sp.Function("y")(t)
    >>> sol = newton_with_multiplier(2.0, sp.Integer(0), x**2 + y**2 - 1, [x, y], t,
    ...                              [1.0, 0.0], [0.0, 3.0], [0.0, 1.0])
    >>> import numpy as np
    >>> round(np.linalg.norm(sol.constraint_force[-1]), 6)
    18.0
    >>> np.max(np.abs(sol.constraint_value)) < 1e-9
    True
    """
    mass = positive_number("mass", mass)
    time = check_time("time", time)
    potential = check_expression("potential", potential)
    constraint = check_expression("constraint", constraint)
    coords = check_coordinates("positions", positions, time)
    d = len(coords)
    x0 = real_array("x0", x0, shape=(d,))
    v0 = real_array("v0", v0, shape=(d,))
    t_eval = check_time_grid("t_eval", t_eval)
    parameters = check_parameters("parameters", parameters)
    stabilization = nonnegative_number("stabilization", stabilization)
    rtol = check_tolerance("rtol", rtol)
    atol = check_tolerance("atol", atol)

    q, v, a = plain_symbols(coords)
    lam = sp.Dummy("lambda")
    force = [-to_plain(potential.diff(c), coords, time, q, v, a) for c in coords]
    grad_f = [to_plain(constraint.diff(c), coords, time, q, v, a) for c in coords]
    f_dot = to_plain(constraint.diff(time), coords, time, q, v, a)
    f_ddot = to_plain(constraint.diff(time, 2), coords, time, q, v, a)
    f_plain = to_plain(constraint, coords, time, q, v, a)
    accel = [(F + lam * g) / mass for F, g in zip(force, grad_f)]
    condition = f_ddot.subs(dict(zip(a, accel))) + 2 * stabilization * f_dot + stabilization**2 * f_plain
    lam_expr = sp.solve(condition, lam)
    if len(lam_expr) != 1:
        raise ValueError(
            f"constraint must have a non-vanishing gradient so that lambda is determined, got {constraint!r}"
        )
    lam_expr = lam_expr[0]
    allowed = set(q) | set(v) | {time}
    lam_expr = check_numeric("constraint", lam_expr, allowed, parameters)
    force_num = [check_numeric("potential", F, allowed, parameters) for F in force]
    grad_num = [check_numeric("constraint", g, allowed, parameters) for g in grad_f]
    f_num = check_numeric("constraint", f_plain, allowed, parameters)
    lam_fn = sp.lambdify([time, q, v], lam_expr, modules="numpy")
    force_fn = sp.lambdify([time, q, v], force_num, modules="numpy")
    grad_fn = sp.lambdify([time, q, v], grad_num, modules="numpy")
    f_fn = sp.lambdify([time, q, v], f_num, modules="numpy")

    def pieces(t, y):
        x, u = y[:d], y[d:]
        lam_value = float(lam_fn(t, x, u))
        return (
            lam_value,
            np.asarray(force_fn(t, x, u), dtype=float),
            np.asarray(grad_fn(t, x, u), dtype=float),
        )

    def rhs(t, y):
        lam_value, F, g = pieces(t, y)
        return np.concatenate([y[d:], (F + lam_value * g) / mass])

    result = integrate(rhs, np.concatenate([x0, v0]), t_eval, rtol, atol)
    y = result.y.T
    lams, forces, values = [], [], []
    for ti, yi in zip(result.t, y):
        lam_value, _, g = pieces(ti, yi)
        lams.append(lam_value)
        forces.append(lam_value * g)
        values.append(float(f_fn(ti, yi[:d], yi[d:])))
    return MultiplierSolution(
        t=result.t,
        x=y[:, :d],
        v=y[:, d:],
        multiplier=np.array(lams),
        constraint_force=np.array(forces),
        constraint_value=np.array(values),
    )


def _check_embedding(embedding) -> list[sp.Expr]:
    if (
        isinstance(embedding, (str, bytes))
        or not isinstance(embedding, Sequence)
        or isinstance(embedding, sp.Basic)
    ):
        raise TypeError(f"embedding must be a list of sympy expressions x_i(q, t), got {embedding!r}")
    if not embedding:
        raise ValueError(f"embedding must contain at least one Cartesian component, got {embedding!r}")
    return [check_expression(f"embedding[{i}]", e) for i, e in enumerate(embedding)]


def embed_trajectory(
    embedding, coordinates, time, solution, parameters=None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Cartesian position, velocity and acceleration along a generalized-coordinate trajectory.

    Parameters
    ----------
    embedding : sequence of sympy.Expr
        x_i(q, t), the Cartesian components written in the generalized coordinates.
    coordinates, time, solution, parameters
        As in :func:`thandle.lagrange.evaluate_on_trajectory`.

    Returns
    -------
    x, v, a : ndarray, shape (N, d)

    Examples
    --------
    >>> import numpy as np, sympy as sp
    >>> t = sp.Symbol("t")
    >>> th = sp.Function("theta")(t)
    >>> from thandle.lagrange import solve_lagrange
    >>> sol = solve_lagrange(th.diff(t)**2 / 2, [th], t, [0.0], [1.0], [0.0, np.pi / 2])
    >>> x, v, a = embed_trajectory([sp.cos(th), sp.sin(th)], [th], t, sol)
    >>> round(x[-1, 1], 9), round(a[-1, 1], 9)
    (1.0, -1.0)
    """
    time = check_time("time", time)
    coords = check_coordinates("coordinates", coordinates, time)
    embedding = _check_embedding(embedding)
    solution = check_solution(solution, coords)
    parameters = check_parameters("parameters", parameters)
    return _embed_trajectory(embedding, coords, time, solution, parameters)


def _embed_trajectory(embedding, coords, time, solution, parameters) -> tuple[np.ndarray, ...]:
    columns = []
    for order in range(3):
        columns.append(
            np.stack(
                [
                    evaluate_on_trajectory(
                        e.diff(time, order) if order else e, coords, time, solution, parameters
                    )
                    for e in embedding
                ],
                axis=-1,
            )
        )
    return tuple(columns)


def constraint_force_from_lagrange(
    mass, potential, positions, embedding, coordinates, time, solution, parameters=None
) -> np.ndarray:
    """The force the constraint exerts, recovered from a Lagrangian solution: m x'' - F.

    Lagrange's equations never mention the constraint force; it follows from
    the motion afterwards as the part of m x'' that the applied force does not
    supply.

    Parameters
    ----------
    mass : float
        Mass m (> 0).
    potential : sympy.Expr
        V in terms of the Cartesian ``positions`` (F = -grad V).
    positions : sequence of sympy functions of ``time``
        Cartesian coordinates used in ``potential``.
    embedding : sequence of sympy.Expr
        The same Cartesian coordinates written in the generalized ``coordinates``.
    coordinates, time, solution, parameters
        As in :func:`thandle.lagrange.evaluate_on_trajectory`.

    Returns
    -------
    ndarray, shape (N, d)

    Examples
    --------
    >>> import numpy as np, sympy as sp
    >>> t = sp.Symbol("t")
    >>> th = sp.Function("theta")(t)
    >>> x, y = sp.Function("x")(t), sp.Function("y")(t)
    >>> from thandle.lagrange import solve_lagrange
    >>> sol = solve_lagrange(th.diff(t)**2, [th], t, [0.0], [3.0], [0.0, 1.0])
    >>> N = constraint_force_from_lagrange(2.0, sp.Integer(0), [x, y], [sp.cos(th), sp.sin(th)], [th], t, sol)
    >>> round(np.linalg.norm(N[-1]), 8)
    18.0
    """
    mass = positive_number("mass", mass)
    time = check_time("time", time)
    potential = check_expression("potential", potential)
    cart = check_coordinates("positions", positions, time)
    coords = check_coordinates("coordinates", coordinates, time)
    embedding = _check_embedding(embedding)
    if len(embedding) != len(cart):
        raise ValueError(
            f"embedding must have one component per position ({len(cart)}), got {len(embedding)}"
        )
    solution = check_solution(solution, coords)
    parameters = check_parameters("parameters", parameters)
    _, _, acc = _embed_trajectory(embedding, coords, time, solution, parameters)
    substitution = dict(zip(cart, embedding))
    force = [-(potential.diff(c)).subs(substitution) for c in cart]
    F = np.stack(
        [evaluate_on_trajectory(sp.sympify(f), coords, time, solution, parameters) for f in force], axis=-1
    )
    return mass * acc - F
