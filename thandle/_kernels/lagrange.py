"""The symbolic and numerical work behind :mod:`thandle.lagrange`, on checked arguments.

A Lagrangian's coordinates q(t) and their derivatives become plain symbols for lambdify
(:func:`plain_symbols`, :func:`to_plain`); :func:`prepare` derives, once per Lagrangian,
its equations and accelerations. :func:`check_numeric` is the one check made here: whether
the parameters give a value to every symbol can only be told after substituting them.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property, lru_cache

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp
from sympy.calculus.euler import euler_equations

__all__: list[str] = []  # internal; not part of the public API


def plain_symbols(coords: Sequence[sp.Expr]) -> tuple[list[sp.Symbol], list[sp.Symbol], list[sp.Symbol]]:
    """Dummy symbols standing for q, q' and q'' (for lambdify)."""
    n = len(coords)
    q = [sp.Dummy(f"q{i}") for i in range(n)]
    v = [sp.Dummy(f"v{i}") for i in range(n)]
    a = [sp.Dummy(f"a{i}") for i in range(n)]
    return q, v, a


def to_plain(expr: sp.Expr, coords, time, q, v, a) -> sp.Expr:
    """Replace q''(t), q'(t), q(t) by plain symbols, highest derivative first."""
    subs2 = {c.diff(time, 2): s for c, s in zip(coords, a)}
    subs1 = {c.diff(time): s for c, s in zip(coords, v)}
    subs0 = {c: s for c, s in zip(coords, q)}
    return sp.sympify(expr).subs(subs2).subs(subs1).subs(subs0)


def check_numeric(name: str, expr: sp.Expr, allowed: set, parameters: dict) -> sp.Expr:
    """``expr`` with the parameters substituted; a ValueError names the symbols still free
    that are not ``allowed``."""
    expr = sp.sympify(expr).subs(parameters)
    missing = expr.free_symbols - allowed
    if missing:
        names = ", ".join(sorted(str(s) for s in missing))
        raise ValueError(f"parameters must give a value to every symbol of {name}; missing: {names}")
    return expr


@dataclass(frozen=True)
class PreparedLagrangian:
    """A checked Lagrangian with what is derived from it, each piece computed once.

    ``q``, ``v``, ``a`` are plain symbols standing for q(t), q'(t), q''(t) (for
    lambdify). The equations and accelerations are derived on first use, so a
    Lagrangian whose accelerations are undetermined still serves
    :class:`NumericLagrangian`.
    """

    lagrangian: sp.Expr
    coordinates: tuple[sp.Expr, ...]
    time: sp.Symbol

    @cached_property
    def symbols(self) -> tuple[list[sp.Symbol], list[sp.Symbol], list[sp.Symbol]]:
        return plain_symbols(self.coordinates)

    def plain(self, expr: sp.Expr) -> sp.Expr:
        """``expr`` with q(t) and its derivatives replaced by the plain symbols."""
        return to_plain(expr, self.coordinates, self.time, *self.symbols)

    @cached_property
    def equations(self) -> tuple[sp.Expr, ...]:
        equations = euler_equations(self.lagrangian, list(self.coordinates), self.time)
        return tuple(sp.expand(-eq.lhs) for eq in equations)

    @cached_property
    def plain_accelerations(self) -> tuple[sp.Expr, ...]:
        q, v, a = self.symbols
        matrix, rhs = sp.linear_eq_to_matrix([self.plain(eq) for eq in self.equations], a)
        if matrix.det() == 0 or sp.simplify(matrix.det()) == 0:
            raise ValueError(
                "lagrangian has a singular kinetic matrix d2L/dq'dq'; the accelerations are not determined"
            )
        return tuple(sp.simplify(expr) for expr in matrix.LUsolve(rhs))

    @cached_property
    def accelerations(self) -> tuple[sp.Expr, ...]:
        q, v, _ = self.symbols
        back = {
            **{s: c.diff(self.time) for c, s in zip(self.coordinates, v)},
            **{s: c for c, s in zip(self.coordinates, q)},
        }
        return tuple(sp.simplify(expr.subs(back)) for expr in self.plain_accelerations)

    def rhs(self, parameters: dict):
        """y' = f(t, y) with y = (q, q'), the parameters substituted (checked)."""
        q, v, _ = self.symbols
        allowed = set(q) | set(v) | {self.time}
        plain = [check_numeric("lagrangian", e, allowed, parameters) for e in self.plain_accelerations]
        accel = sp.lambdify([self.time, q, v], plain, modules="numpy")
        n = len(self.coordinates)

        def rhs(t, y):
            y = np.asarray(y, dtype=float)
            return np.concatenate([y[n:], np.asarray(accel(t, y[:n], y[n:]), dtype=float)])

        return rhs


@lru_cache(maxsize=128)
def prepare(lagrangian: sp.Expr, coordinates: tuple, time: sp.Symbol) -> PreparedLagrangian:
    """The prepared record of checked arguments (cached: chapters and tests ask again)."""
    return PreparedLagrangian(lagrangian, coordinates, time)


def integrate(rhs, y0: np.ndarray, t_eval: np.ndarray, rtol: float, atol: float):
    """solve_ivp (DOP853) of ``rhs`` from ``y0`` over the checked grid ``t_eval``; a failure raises."""
    result = solve_ivp(
        rhs,
        (t_eval[0], t_eval[-1]),
        y0,
        method="DOP853",
        t_eval=t_eval,
        rtol=rtol,
        atol=atol,
    )
    if not result.success:  # pragma: no cover - depends on the system
        raise RuntimeError(f"solve_ivp failed: {result.message}")
    return result


def evaluate_on_trajectory(expression, coords, time, solution, parameters) -> np.ndarray:
    """:func:`thandle.lagrange.evaluate_on_trajectory` on checked arguments."""
    q, v, a = plain_symbols(coords)
    plain = check_numeric(
        "expression",
        to_plain(expression, coords, time, q, v, a),
        set(q) | set(v) | set(a) | {time},
        parameters,
    )
    func = sp.lambdify([time, q, v, a], plain, modules="numpy")
    out = func(solution.t, solution.q.T, solution.qdot.T, solution.qddot.T)
    return np.broadcast_to(np.asarray(out, dtype=float), solution.t.shape).copy()
