"""Noether's theorem: the conserved charge of a continuous symmetry, and checks that it is conserved.

A one-parameter family of transformations q -> q(eps) is described by its
generator, the list of derivatives dq^alpha/d eps at eps = 0 (written delta q^alpha).
If the Lagrangian changes at most by a total time derivative,

    delta L = dF/dt,

then along every solution of Lagrange's equations the charge

    Q = sum_alpha (dL/dq'^alpha) delta q^alpha - F

is constant (F = 0 for an exact symmetry). Time translation gives the energy
function h = sum_alpha q'^alpha dL/dq'^alpha - L, conserved when L has no
explicit time dependence.

Examples
--------
>>> import sympy as sp
>>> t, m = sp.symbols("t m", positive=True)
>>> x = sp.Function("x")(t)
>>> L = m * x.diff(t)**2 / 2
>>> noether_charge(L, [x], t, [1])          # translation: momentum
m*Derivative(x(t), t)
>>> conservation_defect(noether_charge(L, [x], t, [1]), L, [x], t)
0
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import sympy as sp

from ._kernels.lagrange import prepare
from ._validation import real_array
from .lagrange import check_expression, check_lagrangian_arguments

__all__ = [
    "noether_charge",
    "energy_function",
    "symmetry_defect",
    "is_symmetry",
    "conservation_defect",
    "is_conserved",
    "relative_drift",
]


def _check_generator(generator, n) -> list[sp.Expr]:
    if (
        isinstance(generator, (str, bytes))
        or not isinstance(generator, Sequence)
        or isinstance(generator, sp.Basic)
    ):
        raise TypeError(
            f"generator must be a list of sympy expressions dq/d eps, one per coordinate, got {generator!r}"
        )
    if len(generator) != n:
        raise ValueError(
            f"generator must have one entry per coordinate ({n}), got {len(generator)}: {generator!r}"
        )
    return [check_expression(f"generator[{i}]", g) for i, g in enumerate(generator)]


def _check_symmetry(lagrangian, coordinates, time, generator, boundary_term) -> tuple:
    """The checked arguments of a symmetry: L, the coordinates, the time, delta q and F."""
    lagrangian, coords, time = check_lagrangian_arguments(lagrangian, coordinates, time)
    gen = _check_generator(generator, len(coords))
    return lagrangian, coords, time, gen, check_expression("boundary_term", boundary_term)


def noether_charge(lagrangian, coordinates, time, generator, boundary_term=0) -> sp.Expr:
    """Q = sum_alpha (dL/dq'^alpha) delta q^alpha - F.

    Parameters
    ----------
    lagrangian : sympy.Expr
        L(q, q', t) (energy units).
    coordinates : sequence of sympy functions of ``time``
        Generalized coordinates q^alpha(t).
    time : sympy.Symbol
        Time variable.
    generator : sequence of sympy.Expr
        delta q^alpha = dq^alpha/d eps at eps = 0, one per coordinate; may depend on q and t.
    boundary_term : sympy.Expr, optional
        F with delta L = dF/dt (0 when L itself is invariant).

    Returns
    -------
    sympy.Expr

    Examples
    --------
    Rotation about the z axis, delta(x, y) = (-y, x), gives the angular momentum:

    >>> import sympy as sp
    >>> t = sp.Symbol("t")
    >>> x, y = sp.Function("x")(t), sp.Function("y")(t)
    >>> L = (x.diff(t)**2 + y.diff(t)**2) / 2 - sp.sqrt(x**2 + y**2)
    >>> noether_charge(L, [x, y], t, [-y, x])
    x(t)*Derivative(y(t), t) - y(t)*Derivative(x(t), t)
    """
    lagrangian, coords, time, gen, boundary_term = _check_symmetry(
        lagrangian, coordinates, time, generator, boundary_term
    )
    momenta = [lagrangian.diff(q.diff(time)) for q in coords]
    return sp.expand(sum(p * g for p, g in zip(momenta, gen)) - boundary_term)


def energy_function(lagrangian, coordinates, time) -> sp.Expr:
    """h = sum_alpha q'^alpha dL/dq'^alpha - L, the charge of time translation.

    Examples
    --------
    >>> import sympy as sp
    >>> t, m, k = sp.symbols("t m k", positive=True)
    >>> x = sp.Function("x")(t)
    >>> energy_function(m * x.diff(t)**2 / 2 - k * x**2 / 2, [x], t)
    k*x(t)**2/2 + m*Derivative(x(t), t)**2/2
    """
    lagrangian, coords, time = check_lagrangian_arguments(lagrangian, coordinates, time)
    return sp.expand(sum(q.diff(time) * lagrangian.diff(q.diff(time)) for q in coords) - lagrangian)


def symmetry_defect(lagrangian, coordinates, time, generator, boundary_term=0) -> sp.Expr:
    """delta L - dF/dt, simplified; zero exactly when the family is a symmetry.

    delta L = sum_alpha (dL/dq^alpha delta q^alpha + dL/dq'^alpha d(delta q^alpha)/dt),
    for arbitrary (off-shell) paths q(t).

    Examples
    --------
    A uniform gravitational field: shifting z changes L by -m g eps = d/dt(-m g eps t).

    >>> import sympy as sp
    >>> t, m, g = sp.symbols("t m g", positive=True)
    >>> z = sp.Function("z")(t)
    >>> L = m * z.diff(t)**2 / 2 - m * g * z
    >>> symmetry_defect(L, [z], t, [1])
    -g*m
    >>> symmetry_defect(L, [z], t, [1], boundary_term=-m * g * t)
    0
    """
    lagrangian, coords, time, gen, boundary_term = _check_symmetry(
        lagrangian, coordinates, time, generator, boundary_term
    )
    delta_L = sum(
        lagrangian.diff(q) * g + lagrangian.diff(q.diff(time)) * g.diff(time) for q, g in zip(coords, gen)
    )
    return sp.simplify(delta_L - boundary_term.diff(time))


def is_symmetry(lagrangian, coordinates, time, generator, boundary_term=0) -> bool:
    """True when :func:`symmetry_defect` simplifies to zero.

    Examples
    --------
    >>> import sympy as sp
    >>> t = sp.Symbol("t")
    >>> x, y = sp.Function("x")(t), sp.Function("y")(t)
    >>> L = (x.diff(t)**2 + y.diff(t)**2) / 2 - x**2 / 2 - 2 * y**2
    >>> is_symmetry(L, [x, y], t, [-y, x])      # anisotropic: not rotation invariant
    False
    """
    return symmetry_defect(lagrangian, coordinates, time, generator, boundary_term) == 0


def conservation_defect(charge, lagrangian, coordinates, time) -> sp.Expr:
    """dQ/dt on the equations of motion (accelerations replaced by Lagrange's equations), simplified.

    Zero means Q is a constant of the motion.

    Examples
    --------
    >>> import sympy as sp
    >>> t = sp.Symbol("t")
    >>> x = sp.Function("x")(t)
    >>> L = x.diff(t)**2 / 2 - x**2 / 2
    >>> conservation_defect(x.diff(t), L, [x], t)      # momentum is not conserved in a spring
    -x(t)
    """
    lagrangian, coords, time = check_lagrangian_arguments(lagrangian, coordinates, time)
    charge = check_expression("charge", charge)
    accelerations = prepare(lagrangian, coords, time).accelerations
    rate = charge.diff(time).subs({q.diff(time, 2): a for q, a in zip(coords, accelerations)})
    return sp.simplify(rate)


def is_conserved(charge, lagrangian, coordinates, time) -> bool:
    """True when :func:`conservation_defect` simplifies to zero.

    Examples
    --------
    >>> import sympy as sp
    >>> t = sp.Symbol("t")
    >>> x = sp.Function("x")(t)
    >>> L = x.diff(t)**2 / 2 - x**2 / 2
    >>> is_conserved(energy_function(L, [x], t), L, [x], t)
    True
    """
    return conservation_defect(charge, lagrangian, coordinates, time) == 0


def relative_drift(values) -> float:
    """``max_t |Q(t) - Q(t_0)| / |Q(t_0)|`` for a charge sampled along a trajectory.

    Parameters
    ----------
    values : array_like, shape (N,)
        Q at the output times, N >= 2, Q(t_0) != 0.

    Examples
    --------
    >>> relative_drift([2.0, 2.0, 2.5])
    0.25
    """
    values = real_array("values", values, shape=(None,))
    if values.size < 2:
        raise ValueError(f"values must hold at least two samples, got {values.size}")
    if values[0] == 0:
        raise ValueError("values must start from a non-zero charge (the drift is relative to it), got 0.0")
    return float(np.max(np.abs(values - values[0])) / abs(values[0]))
