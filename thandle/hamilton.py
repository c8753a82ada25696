r"""From Lagrange to Hamilton: the Legendre transform, Hamilton's equations, Poisson brackets.

A Lagrangian :math:`L(q, \dot q, t)` is given as in :mod:`thandle.lagrange`: a sympy
expression in coordinates ``q(t)`` (sympy functions applied to the time symbol),
their first derivatives and ``t``. Its conjugate momenta are
:math:`p_\alpha = \partial L/\partial\dot q^\alpha`; when the kinetic matrix
:math:`W_{\alpha\beta} = \partial^2 L/\partial\dot q^\alpha\partial\dot q^\beta` is
invertible they can be solved for the velocities, and the Hamiltonian is the
Legendre transform

.. math::

    H(q, p, t) = \sum_\alpha p_\alpha\dot q^\alpha - L, \qquad
    \dot q^\alpha = \frac{\partial H}{\partial p_\alpha}, \quad
    \dot p_\alpha = -\frac{\partial H}{\partial q^\alpha}.

Phase-space expressions use the coordinates ``q(t)`` themselves (no derivatives) and
one plain symbol per momentum, named ``p_<coordinate>`` by default
(:func:`momentum_symbols`). The canonical Poisson bracket is
:math:`\{f, g\} = \sum_\alpha (\partial_{q^\alpha} f\,\partial_{p_\alpha} g
- \partial_{p_\alpha} f\,\partial_{q^\alpha} g)`,
so that :math:`\dot f = \{f, H\} + \partial_t f`. For the free rigid body in the body
frame, :func:`rigid_body_bracket` is the Lie-Poisson bracket
:math:`\{F, G\}(\mathbf J) = -\mathbf J\cdot(\nabla F\times\nabla G)`.

Units are the caller's (SI in the book): H has the units of L (J), p those of
L times time over q.

Examples
--------
>>> import sympy as sp
>>> t, m, k = sp.symbols("t m k", positive=True)
>>> x = sp.Function("x")(t)
>>> L = m * x.diff(t)**2 / 2 - k * x**2 / 2
>>> hamiltonian(L, [x], t)
k*x(t)**2/2 + p_x**2/(2*m)
>>> hamilton_equations(L, [x], t)
([p_x/m], [-k*x(t)])
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache

import sympy as sp
from sympy.core.function import AppliedUndef

from .lagrange import check_coordinates, check_expression, check_lagrangian_arguments, check_time

__all__ = [
    "momentum_symbols",
    "conjugate_momenta",
    "velocities",
    "hamiltonian",
    "hamilton_equations",
    "to_phase_space",
    "poisson_bracket",
    "time_derivative",
    "rigid_body_bracket",
]


# --------------------------------------------------------------------------- validation


def _check_momenta(name: str, value, coords, allow_none: bool = True) -> tuple[sp.Symbol, ...]:
    """One distinct sympy Symbol per coordinate (None: the default names p_<q>, where allowed),
    as a tuple: the cached kernels take it as a key."""
    if value is None and allow_none:
        return tuple(_momentum_symbols(coords))
    if isinstance(value, (str, bytes)) or not isinstance(value, Sequence) or isinstance(value, sp.Basic):
        raise TypeError(f"{name} must be a list of sympy Symbols, one per coordinate, got {value!r}")
    momenta = list(value)
    if len(momenta) != len(coords):
        raise ValueError(
            f"{name} must hold one symbol per coordinate ({len(coords)}), got {len(momenta)}: {value!r}"
        )
    for p in momenta:
        if not isinstance(p, sp.Symbol):
            raise TypeError(f"{name} must contain sympy Symbols, got {p!r} in {value!r}")
    if len(set(momenta)) != len(momenta):
        raise ValueError(f"{name} must not repeat a symbol, got {value!r}")
    return tuple(momenta)


def _check_phase_function(name: str, value, coords, time) -> sp.Expr:
    """A phase-space expression: no time derivative of a coordinate in it."""
    expr = check_expression(name, value)
    rates = [d for d in expr.atoms(sp.Derivative) if d.expr in coords or isinstance(d.expr, AppliedUndef)]
    if rates:
        raise ValueError(
            f"{name} must be a phase-space function of q and p, without velocities; write {rates[0]} "
            f"in momenta first (to_phase_space), got {value!r}"
        )
    return expr


# --------------------------------------------------------------------------- kernels


def _momentum_symbols(coords) -> list[sp.Symbol]:
    return [sp.Symbol(f"p_{q.func.__name__}", real=True) for q in coords]


def _velocity_dummies(coords) -> list[sp.Dummy]:
    return [sp.Dummy(f"v_{q.func.__name__}") for q in coords]


def _plain(expr, coords, time, v):
    return sp.sympify(expr).subs({q.diff(time): s for q, s in zip(coords, v)})


# The Legendre transform is cached (the arguments are checked, hashable sympy objects and
# tuples): a chapter, its exercises and the tests transform the same Lagrangian again, and
# the simplifications take up to a second each time.
@lru_cache(maxsize=128)
def _velocities(lagrangian, coords, time, momenta) -> tuple[sp.Expr, ...]:
    """Solve p = dL/dq' for q' (checked arguments); ValueError on a singular kinetic matrix."""
    v = _velocity_dummies(coords)
    plain = _plain(lagrangian, coords, time, v)
    gradient = [plain.diff(s) for s in v]
    kinetic = sp.Matrix([[g.diff(s) for s in v] for g in gradient])
    determinant = sp.simplify(kinetic.det())
    if determinant == 0:
        raise ValueError(
            "lagrangian has a singular kinetic matrix d2L/dq'dq' (determinant 0): the momenta "
            "do not determine the velocities, so there is no Legendre transform"
        )
    if not kinetic.free_symbols & set(v):
        # L quadratic in the velocities: p = W v + b, so v = W^-1 (p - b)
        offset = sp.Matrix([g.subs({s: 0 for s in v}) for g in gradient])
        solution = list(kinetic.LUsolve(sp.Matrix(momenta) - offset))
    else:
        solutions = sp.solve([g - p for g, p in zip(gradient, momenta)], v, dict=True)
        if len(solutions) != 1:
            raise ValueError(
                f"lagrangian gives {len(solutions)} solutions of p = dL/dq' for the velocities, not one; "
                "the Legendre transform needs a unique solution"
            )
        solution = [solutions[0][s] for s in v]
    return tuple(sp.simplify(e) for e in solution)


@lru_cache(maxsize=128)
def _hamiltonian(lagrangian, coords, time, momenta) -> sp.Expr:
    v = _velocity_dummies(coords)
    rates = _velocities(lagrangian, coords, time, momenta)
    plain = _plain(lagrangian, coords, time, v)
    h = sum(p * s for p, s in zip(momenta, v)) - plain
    return sp.expand(sp.simplify(h.subs(dict(zip(v, rates)))))


def _bracket(f, g, coords, momenta) -> sp.Expr:
    return sp.simplify(sum(f.diff(q) * g.diff(p) - f.diff(p) * g.diff(q) for q, p in zip(coords, momenta)))


# --------------------------------------------------------------------------- public


def momentum_symbols(coordinates, time) -> list[sp.Symbol]:
    """The default momentum symbols ``p_<name>`` (real), one per coordinate.

    Parameters
    ----------
    coordinates : sequence of sympy functions of ``time``
        The generalized coordinates q^alpha(t).
    time : sympy.Symbol
        The time variable.

    Returns
    -------
    list of sympy.Symbol

    Examples
    --------
    >>> import sympy as sp
    >>> t = sp.Symbol("t")
    >>> momentum_symbols([sp.Function("theta")(t), sp.Function("phi")(t)], t)
    [p_theta, p_phi]
    """
    time = check_time("time", time)
    return _momentum_symbols(check_coordinates("coordinates", coordinates, time))


def conjugate_momenta(lagrangian, coordinates, time) -> list[sp.Expr]:
    """p_alpha = dL/dq'^alpha, as expressions in q, q' and t.

    Parameters
    ----------
    lagrangian : sympy.Expr
        L(q, q', t), energy units.
    coordinates, time
        As in :func:`momentum_symbols`.

    Returns
    -------
    list of sympy.Expr

    Examples
    --------
    >>> import sympy as sp
    >>> t, m = sp.symbols("t m", positive=True)
    >>> x = sp.Function("x")(t)
    >>> conjugate_momenta(m * x.diff(t)**2 / 2, [x], t)
    [m*Derivative(x(t), t)]
    """
    lagrangian, coords, time = check_lagrangian_arguments(lagrangian, coordinates, time)
    return [sp.expand(lagrangian.diff(q.diff(time))) for q in coords]


def velocities(lagrangian, coordinates, time, momenta=None) -> list[sp.Expr]:
    """The velocities q'^alpha(q, p, t) that solve p = dL/dq'.

    Parameters
    ----------
    lagrangian, coordinates, time
        As in :func:`conjugate_momenta`.
    momenta : sequence of sympy.Symbol, optional
        One symbol per coordinate; default :func:`momentum_symbols`.

    Returns
    -------
    list of sympy.Expr

    Raises
    ------
    ValueError
        If the kinetic matrix d2L/dq'dq' is singular, or p = dL/dq' has no unique solution.

    Examples
    --------
    >>> import sympy as sp
    >>> t, m, l = sp.symbols("t m l", positive=True)
    >>> th = sp.Function("theta")(t)
    >>> velocities(m * l**2 * th.diff(t)**2 / 2, [th], t)
    [p_theta/(l**2*m)]
    """
    lagrangian, coords, time = check_lagrangian_arguments(lagrangian, coordinates, time)
    momenta = _check_momenta("momenta", momenta, coords)
    return list(_velocities(lagrangian, coords, time, momenta))


def hamiltonian(lagrangian, coordinates, time, momenta=None) -> sp.Expr:
    """H(q, p, t) = sum_alpha p_alpha q'^alpha - L, with q' written in the momenta.

    Parameters
    ----------
    lagrangian : sympy.Expr
        L(q, q', t), energy units (J).
    coordinates : sequence of sympy functions of ``time``
        The generalized coordinates q^alpha(t).
    time : sympy.Symbol
        The time variable.
    momenta : sequence of sympy.Symbol, optional
        Symbols for p_alpha; default ``p_<coordinate name>``.

    Returns
    -------
    sympy.Expr
        H in the coordinates q(t) (no derivatives), the momentum symbols and t.

    Raises
    ------
    ValueError
        If the kinetic matrix d2L/dq'dq' is singular (for example L = q'), so that
        the momenta do not determine the velocities.

    Examples
    --------
    >>> import sympy as sp
    >>> t, m, g, l = sp.symbols("t m g l", positive=True)
    >>> th = sp.Function("theta")(t)
    >>> hamiltonian(m * l**2 * th.diff(t)**2 / 2 + m * g * l * sp.cos(th), [th], t)
    -g*l*m*cos(theta(t)) + p_theta**2/(2*l**2*m)
    >>> hamiltonian(th.diff(t) - th, [th], t)
    Traceback (most recent call last):
    ...
    ValueError: lagrangian has a singular kinetic matrix d2L/dq'dq' (determinant 0): ... no Legendre transform
    """
    lagrangian, coords, time = check_lagrangian_arguments(lagrangian, coordinates, time)
    momenta = _check_momenta("momenta", momenta, coords)
    return _hamiltonian(lagrangian, coords, time, momenta)


def hamilton_equations(lagrangian, coordinates, time, momenta=None) -> tuple[list[sp.Expr], list[sp.Expr]]:
    """Hamilton's equations of the Hamiltonian of ``lagrangian``: (dq/dt, dp/dt).

    dq^alpha/dt = dH/dp_alpha and dp_alpha/dt = -dH/dq^alpha, simplified.

    Parameters
    ----------
    lagrangian, coordinates, time, momenta
        As in :func:`hamiltonian`.

    Returns
    -------
    qdot, pdot : list of sympy.Expr
        The right-hand sides, in the order of ``coordinates``.

    Examples
    --------
    >>> import sympy as sp
    >>> t, g, l = sp.symbols("t g l", positive=True)
    >>> th = sp.Function("theta")(t)
    >>> hamilton_equations(l**2 * th.diff(t)**2 / 2 + g * l * sp.cos(th), [th], t)
    ([p_theta/l**2], [-g*l*sin(theta(t))])
    """
    lagrangian, coords, time = check_lagrangian_arguments(lagrangian, coordinates, time)
    momenta = _check_momenta("momenta", momenta, coords)
    h = _hamiltonian(lagrangian, coords, time, momenta)
    qdot = [sp.simplify(h.diff(p)) for p in momenta]
    pdot = [sp.simplify(-h.diff(q)) for q in coords]
    return qdot, pdot


def to_phase_space(expression, lagrangian, coordinates, time, momenta=None) -> sp.Expr:
    """An expression in q, q', t rewritten in q, p, t (velocities from :func:`velocities`).

    Use it to carry a Noether charge, written with velocities, into phase space.

    Parameters
    ----------
    expression : sympy.Expr
        A function of q, q' and t.
    lagrangian, coordinates, time, momenta
        As in :func:`hamiltonian`.

    Returns
    -------
    sympy.Expr

    Examples
    --------
    >>> import sympy as sp
    >>> t, m = sp.symbols("t m", positive=True)
    >>> x, y = sp.Function("x")(t), sp.Function("y")(t)
    >>> L = m * (x.diff(t)**2 + y.diff(t)**2) / 2
    >>> to_phase_space(m * (x * y.diff(t) - y * x.diff(t)), L, [x, y], t)
    -p_x*y(t) + p_y*x(t)
    """
    lagrangian, coords, time = check_lagrangian_arguments(lagrangian, coordinates, time)
    expression = check_expression("expression", expression)
    momenta = _check_momenta("momenta", momenta, coords)
    rates = _velocities(lagrangian, coords, time, momenta)
    return sp.expand(sp.simplify(expression.subs({q.diff(time): r for q, r in zip(coords, rates)})))


def poisson_bracket(f, g, coordinates, momenta, time=None) -> sp.Expr:
    """The canonical Poisson bracket {f, g} = sum_alpha (df/dq dg/dp - df/dp dg/dq), simplified.

    Parameters
    ----------
    f, g : sympy.Expr
        Phase-space functions of the coordinates (no velocities), momenta and t.
    coordinates : sequence of sympy functions of ``time``, or of sympy Symbols
        The q^alpha; plain Symbols are accepted when ``time`` is None.
    momenta : sequence of sympy.Symbol
        The conjugate p_alpha, one per coordinate.
    time : sympy.Symbol, optional
        The time variable when the coordinates are functions of it.

    Returns
    -------
    sympy.Expr

    Examples
    --------
    >>> import sympy as sp
    >>> t = sp.Symbol("t")
    >>> x, y = sp.Function("x")(t), sp.Function("y")(t)
    >>> px, py = sp.symbols("p_x p_y")
    >>> Lz = x * py - y * px                         # the charge of rotations
    >>> poisson_bracket(x, Lz, [x, y], [px, py], t), poisson_bracket(y, Lz, [x, y], [px, py], t)
    (-y(t), x(t))
    >>> q, p = sp.symbols("q p")
    >>> poisson_bracket(q, p, [q], [p])
    1
    """
    if time is None:
        coords = _check_plain_coordinates("coordinates", coordinates)
    else:
        time = check_time("time", time)
        coords = check_coordinates("coordinates", coordinates, time)
    momenta = _check_momenta("momenta", momenta, coords, allow_none=False)
    if set(momenta) & set(coords):
        raise ValueError(f"momenta must differ from the coordinates, got {momenta!r}")
    f = _check_phase_function("f", f, coords, time)
    g = _check_phase_function("g", g, coords, time)
    return _bracket(f, g, coords, momenta)


def _explicit_time_derivative(f, coords, time) -> sp.Expr:
    """df/dt at fixed q and p: the coordinates are frozen as plain symbols first."""
    frozen = [sp.Dummy(q.func.__name__) for q in coords]
    plain = f.subs(dict(zip(coords, frozen)))
    return plain.diff(time).subs(dict(zip(frozen, coords)))


def time_derivative(f, hamiltonian, coordinates, momenta, time) -> sp.Expr:
    """The rate of change of f along the flow of ``hamiltonian``: df/dt = {f, H} + df/dt|_(q, p).

    The last term is the explicit time dependence, taken at fixed q and p (the
    coordinates ``q(t)`` are held fixed, not differentiated). For f = H it gives
    dH/dt = dH/dt|_(q, p) = -dL/dt|_(q, q'): H is conserved when L has no explicit t.

    Parameters
    ----------
    f : sympy.Expr
        A phase-space function of q, p and t.
    hamiltonian : sympy.Expr
        H(q, p, t).
    coordinates : sequence of sympy functions of ``time``
        The q^alpha(t).
    momenta : sequence of sympy.Symbol
        The p_alpha.
    time : sympy.Symbol
        The time variable.

    Returns
    -------
    sympy.Expr

    Examples
    --------
    >>> import sympy as sp
    >>> t, w = sp.symbols("t w", positive=True)
    >>> x = sp.Function("x")(t)
    >>> (p,) = momentum_symbols([x], t)
    >>> H = hamiltonian(x.diff(t)**2 / 2 - x**2 / 2 + x * sp.cos(w * t), [x], t)    # driven
    >>> time_derivative(H, H, [x], [p], t)
    w*x(t)*sin(t*w)
    >>> time_derivative(p, H, [x], [p], t)
    -x(t) + cos(t*w)
    """
    time = check_time("time", time)
    coords = check_coordinates("coordinates", coordinates, time)
    momenta = _check_momenta("momenta", momenta, coords, allow_none=False)
    f = _check_phase_function("f", f, coords, time)
    hamiltonian = _check_phase_function("hamiltonian", hamiltonian, coords, time)
    return sp.simplify(_bracket(f, hamiltonian, coords, momenta) + _explicit_time_derivative(f, coords, time))


def _check_plain_coordinates(name, value) -> list[sp.Symbol]:
    if isinstance(value, (str, bytes)) or not isinstance(value, Sequence) or isinstance(value, sp.Basic):
        raise TypeError(
            f"{name} must be a list of sympy Symbols (or functions of time, with time given), got {value!r}"
        )
    coords = list(value)
    if not coords:
        raise ValueError(f"{name} must contain at least one coordinate, got {value!r}")
    for q in coords:
        if not isinstance(q, sp.Symbol):
            raise ValueError(f"{name} must contain sympy Symbols when time is None, got {q!r} in {value!r}")
    if len(set(coords)) != len(coords):
        raise ValueError(f"{name} must not repeat a coordinate, got {value!r}")
    return coords


def rigid_body_bracket(f, g, J) -> sp.Expr:
    r"""The rigid body's Lie-Poisson bracket.

    :math:`\{F, G\}(\mathbf J) = -\mathbf J\cdot(\nabla F\times\nabla G)`.

    With :math:`H = \sum_k J_k^2/(2I_k)` the body-frame angular momentum obeys
    :math:`\dot J_k = \{J_k, H\}`, which is Euler's equation
    :math:`\dot{\mathbf J} = \mathbf J\times\boldsymbol\omega`, and
    :math:`C = |\mathbf J|^2` has :math:`\{C, G\} = 0` for every G (a Casimir).

    Parameters
    ----------
    f, g : sympy.Expr
        Functions of the three body components of J.
    J : sequence of three sympy.Symbol
        The symbols J1, J2, J3 (kg m^2/s).

    Returns
    -------
    sympy.Expr

    Examples
    --------
    >>> import sympy as sp
    >>> J1, J2, J3 = sp.symbols("J1 J2 J3")
    >>> rigid_body_bracket(J1, J2, [J1, J2, J3])
    -J3
    >>> rigid_body_bracket(J1**2 + J2**2 + J3**2, sp.sin(J1) * J2, [J1, J2, J3])
    0
    """
    if isinstance(J, (str, bytes)) or not isinstance(J, Sequence) or isinstance(J, sp.Basic):
        raise TypeError(f"J must be a list of three sympy Symbols J1, J2, J3, got {J!r}")
    components = list(J)
    if (
        len(components) != 3
        or not all(isinstance(s, sp.Symbol) for s in components)
        or len(set(components)) != 3
    ):
        raise ValueError(f"J must hold three distinct sympy Symbols, got {J!r}")
    f = check_expression("f", f)
    g = check_expression("g", g)
    grad_f = sp.Matrix([f.diff(s) for s in components])
    grad_g = sp.Matrix([g.diff(s) for s in components])
    return sp.simplify(-sp.Matrix(components).dot(grad_f.cross(grad_g)))
