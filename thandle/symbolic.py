r"""The T-handle's mass properties by direct symbolic integration.

(The boundaries of the (a, b) map, where two of these moments are equal, are in
:mod:`thandle.boundaries`.)

Each cylinder is integrated in its own cylindrical coordinates, as in the
appendix (section 5.1) of the source notes:

* stem (cylinder 1): :math:`x_1 = r\cos\theta`, :math:`x_2 = r\sin\theta`,
  :math:`x_3 = z`, :math:`dV = r\,dr\,d\theta\,dz`, with :math:`0 \le z \le H_1`;
* crossbar (cylinder 2): :math:`x_1 = \rho\cos\phi`, :math:`x_2 = y`,
  :math:`x_3 = \rho\sin\phi + H_1 + R_2`, :math:`dV = \rho\,d\rho\,d\phi\,dy`,
  with :math:`-H_2/2 \le y \le H_2/2`.

For the inertia tensor the origin moves to the centre of mass: :math:`x_3` is
shifted by :math:`-C_3`, so the stem runs over :math:`-C_3 \le z \le H_1 - C_3`.
The integrals are evaluated with :func:`sympy.integrate` in the symbols
:math:`R_1, H_1, R_2, H_2` (positive) and :math:`C_3`, after which the true value
of :math:`C_3` is substituted and the results are simplified.

All expressions are for unit density, as in the source; volume, mass and
moments scale linearly with the density (:func:`evaluate_at` applies it).

The appendix of the source has slips in its limits and integrands; the
integrals here are the corrected ones. The slips are listed in
:data:`thandle.errata.ERRATA`;
:func:`thandle.errata.slip_check() <thandle.errata.checks.slip_check>` integrates
what the source prints for each of them and the correct form, for the errata
appendix.

Examples
--------
>>> import sympy
>>> s = symbols()
>>> center_of_mass()[2] == sympy.simplify(source_closed_forms()["4.1.7"])
True
>>> inertia_tensor()[0, 1]
0
>>> ratio_moments()[2]
6*a + b**3 + 3*b
"""

from __future__ import annotations

from functools import cache
from types import MappingProxyType, SimpleNamespace
from typing import Any

import numpy as np
import sympy as sp

__all__ = [
    "symbols",
    "integrand_table",
    "component_integrals",
    "volume",
    "center_of_mass",
    "inertia_tensor",
    "principal_moments",
    "reduced_moments",
    "ratio_moments",
    "source_closed_forms",
    "evaluate_at",
]

# ---------------------------------------------------------------------------
# Symbols
# ---------------------------------------------------------------------------
_R1, _H1, _R2, _H2 = sp.symbols("R_1 H_1 R_2 H_2", positive=True)
_R, _a, _b = sp.symbols("R a b", positive=True)
_C3 = sp.Symbol("C_3", positive=True)
_r, _rho = sp.symbols("r rho", nonnegative=True)
_theta, _phi = sp.symbols("theta phi", real=True)
_z, _y = sp.symbols("z y", real=True)
_PI = sp.pi

_SYMBOLS = SimpleNamespace(
    R1=_R1,
    H1=_H1,
    R2=_R2,
    H2=_H2,
    R=_R,
    a=_a,
    b=_b,
    C3=_C3,
    r=_r,
    theta=_theta,
    z=_z,
    rho=_rho,
    phi=_phi,
    y=_y,
)


def symbols() -> SimpleNamespace:
    """The sympy symbols used by this module, as attributes.

    ``R1, H1, R2, H2`` (stem radius and height, crossbar radius and length),
    ``R, a, b`` (common radius and the ratios ``a = H1/R``, ``b = H2/R``),
    ``C3`` (height of the centre of mass), and the integration variables
    ``r, theta, z`` (stem) and ``rho, phi, y`` (crossbar).

    Examples
    --------
    >>> s = symbols()
    >>> s.R1, s.a, s.rho
    (R_1, a, rho)
    >>> s.H2.is_positive
    True
    """
    return _SYMBOLS


# ---------------------------------------------------------------------------
# The integrals as the reader writes them
# ---------------------------------------------------------------------------
def _stem_coordinates():
    """x1, x2, x3 on the stem (its z needs no shift: the limits of z carry -C3)."""
    return (_r * sp.cos(_theta), _r * sp.sin(_theta), _z)


def _crossbar_coordinates(shift):
    return (_rho * sp.cos(_phi), _y, _rho * sp.sin(_phi) + _H1 + _R2 - shift)


def _stem_integral(integrand, shift):
    """Integral over the stem of ``integrand`` (without the Jacobian r)."""
    return sp.Integral(_r * integrand, (_z, -shift, _H1 - shift), (_r, 0, _R1), (_theta, 0, 2 * _PI))


def _crossbar_integral(integrand):
    """Integral over the crossbar of ``integrand`` (without the Jacobian rho)."""
    return sp.Integral(_rho * integrand, (_y, -_H2 / 2, _H2 / 2), (_rho, 0, _R2), (_phi, 0, 2 * _PI))


def _inertia_integrand(x, j, k):
    """delta_jk |x|^2 - x_j x_k, written as the reader would: the other two squares, or -x_j x_k."""
    if j == k:
        return sp.Add(*(x[i] ** 2 for i in range(3) if i != j), evaluate=False)
    return -x[j] * x[k]


@cache
def _table():
    table = {}
    table["V"] = (_stem_integral(sp.Integer(1), 0), _crossbar_integral(sp.Integer(1)))
    stem, bar = _stem_coordinates(), _crossbar_coordinates(0)
    for i in range(3):
        table[f"CM{i + 1}"] = (_stem_integral(stem[i], 0), _crossbar_integral(bar[i]))
    stem, bar = _stem_coordinates(), _crossbar_coordinates(_C3)
    for j in range(3):
        for k in range(3):
            table[f"I{j + 1}{k + 1}"] = (
                _stem_integral(_inertia_integrand(stem, j, k), _C3),
                _crossbar_integral(_inertia_integrand(bar, j, k)),
            )
    return MappingProxyType(table)


def integrand_table() -> MappingProxyType:
    r"""The unevaluated integrals, one pair (stem, crossbar) per quantity.

    Keys are ``"V"`` (volume), ``"CM1"``, ``"CM2"``, ``"CM3"`` (the first
    moments :math:`\iiint x_i\,dV`, which divided by V give the centre of mass)
    and ``"I11"`` ... ``"I33"`` (all nine inertia components about the centre
    of mass, with the height of the centre of mass left as the symbol ``C3``).
    Values are tuples of two :class:`sympy.Integral`, in the order of the
    source: innermost ``dz`` (``dy``), then ``dr`` (``d rho``), then the angle.

    Examples
    --------
    >>> stem, bar = integrand_table()["I11"]
    >>> stem
    Integral(r*(r**2*sin(theta)**2 + z**2), (z, -C_3, -C_3 + H_1), (r, 0, R_1), (theta, 0, 2*pi))
    >>> bar.limits[0]
    (y, -H_2/2, H_2/2)
    """
    return _table()


def _evaluate(integral):
    """Evaluate a triple integral over a box of constant limits.

    The integrand is expanded, and the angle (the last, outermost limit) is
    integrated first: with constant limits the order does not matter (Fubini),
    and a full turn kills most terms at once, which makes sympy faster.
    """
    limits = integral.limits
    variables = {limit[0] for limit in limits}
    if any((lo.free_symbols | hi.free_symbols) & variables for _, lo, hi in limits):  # pragma: no cover
        return sp.integrate(sp.expand(integral.function), *limits)  # not a box: keep the written order
    return sp.integrate(sp.expand(integral.function), limits[-1], *limits[:-1])


@cache
def _evaluated():
    return MappingProxyType(
        {name: tuple(_evaluate(part) for part in pair) for name, pair in _table().items()}
    )


def component_integrals() -> MappingProxyType:
    """The integrals of :func:`integrand_table` evaluated, per cylinder.

    Values are tuples ``(stem, crossbar)`` of sympy expressions; the inertia
    components still contain the symbol ``C3``.

    Examples
    --------
    >>> component_integrals()["V"]
    (pi*H_1*R_1**2, pi*H_2*R_2**2)
    >>> component_integrals()["I12"]
    (0, 0)
    """
    return _evaluated()


# ---------------------------------------------------------------------------
# Results
# ---------------------------------------------------------------------------
@cache
def volume() -> sp.Expr:
    """Volume of the handle (4.1.4), equal to its mass at unit density.

    Examples
    --------
    >>> volume()
    pi*H_1*R_1**2 + pi*H_2*R_2**2
    """
    return sp.Add(*_evaluated()["V"])


@cache
def center_of_mass() -> sp.ImmutableMatrix:
    """Centre of mass (3 x 1 Matrix) in the source's frame, (4.1.5) to (4.1.8).

    Examples
    --------
    >>> center_of_mass()[:2]
    [0, 0]
    >>> center_of_mass()[2]
    (H_1**2*R_1**2/2 + H_2*R_2**2*(H_1 + R_2))/(H_1*R_1**2 + H_2*R_2**2)
    """
    first_moments = [sp.Add(*_evaluated()[f"CM{i}"]) for i in (1, 2, 3)]
    # immutable: the result is cached, so a caller must not be able to change it
    return sp.ImmutableMatrix([sp.simplify(m / volume()) for m in first_moments])  # the form of (4.1.7)


@cache
def inertia_tensor() -> sp.ImmutableMatrix:
    """All nine components of the inertia tensor about the centre of mass (unit density).

    The off-diagonal components come out exactly zero, so x1, x2, x3 are
    principal axes; the diagonal is (4.1.9) to (4.1.11).

    Examples
    --------
    >>> I = inertia_tensor()
    >>> I.is_diagonal()
    True
    >>> I[2, 2]
    pi*(6*H_1*R_1**4 + H_2**3*R_2**2 + 3*H_2*R_2**4)/12
    """
    c3 = center_of_mass()[2]
    values = _evaluated()
    return sp.ImmutableMatrix(
        3, 3, lambda j, k: sp.factor(sp.cancel(sp.Add(*values[f"I{j + 1}{k + 1}"]).subs(_C3, c3)))
    )


def principal_moments() -> tuple:
    """The diagonal (I1, I2, I3) of :func:`inertia_tensor`.

    Examples
    --------
    >>> I1, I2, I3 = principal_moments()
    >>> I3.has(symbols().H1)
    True
    """
    tensor = inertia_tensor()
    return tuple(tensor[i, i] for i in range(3))


@cache
def reduced_moments() -> tuple:
    """(I1, I2, I3) with equal radii R1 = R2 = R, the forms (4.2.2) to (4.2.4).

    Examples
    --------
    >>> reduced_moments()[2]
    pi*R**2*(6*H_1*R**2 + H_2**3 + 3*H_2*R**2)/12
    """
    return tuple(sp.factor(sp.cancel(m.subs({_R1: _R, _R2: _R}))) for m in principal_moments())


@cache
def ratio_moments() -> tuple:
    """(I1, I2, I3) in units of pi R^5 / 12 with H1 = a R, H2 = b R, the forms (4.2.8) to (4.2.10).

    Examples
    --------
    >>> ratio_moments()[2]
    6*a + b**3 + 3*b
    """
    unit = _PI * _R**5 / 12
    return tuple(sp.factor(sp.cancel(m.subs({_H1: _a * _R, _H2: _b * _R}) / unit)) for m in reduced_moments())


@cache
def _source_closed_forms():
    R1, H1, R2, H2, R, a, b, pi = _R1, _H1, _R2, _H2, _R, _a, _b, _PI
    den = 12 * (H1 * R1**2 + H2 * R2**2)
    forms = {
        "4.1.4": pi * R1**2 * H1 + pi * R2**2 * H2,
        "4.1.7": (sp.Rational(1, 2) * pi * H1**2 * R1**2 + pi * H2 * R2**2 * (H1 + R2))
        / (pi * R1**2 * H1 + pi * R2**2 * H2),
        "4.1.9": pi
        * (
            H1**4 * R1**4
            + 4 * H1**3 * H2 * R2**2 * R1**2
            + H1 * H2 * R2**2 * R1**2 * (H2**2 + 3 * (R1**2 + 5 * R2**2))
        )
        / den
        + pi * (H2**2 * R2**4 * (H2**2 + 3 * R2**2) + 3 * H1**2 * (4 * H2 * R2**3 * R1**2 + R1**6)) / den,
        "4.1.10": pi
        * (
            6 * H2**2 * R2**6
            + 4 * H1**3 * H2 * R1**2 * R2**2
            + 3 * H1 * H2 * R1**2 * (R1**2 + 6 * R2**2) * R2**2
        )
        / den
        + pi * (H1**4 * R1**4 + 3 * H1**2 * (4 * H2 * R2**3 * R1**2 + R1**6)) / den,
        "4.1.11": sp.Rational(1, 12) * pi * (6 * H1 * R1**4 + 3 * H2 * R2**4 + H2**3 * R2**2),
        "4.2.2": pi
        * R**2
        * (
            H1 * (18 * H2 * R**2 + H2**3)
            + 3 * H2**2 * R**2
            + 3 * H1**2 * R * (4 * H2 + R)
            + H1**4
            + 4 * H2 * H1**3
            + H2**4
        )
        / (12 * (H1 + H2)),
        "4.2.3": pi
        * R**2
        * (21 * H2 * H1 * R**2 + 6 * H2**2 * R**2 + 3 * H1**2 * R * (4 * H2 + R) + H1**4 + 4 * H2 * H1**3)
        / (12 * (H1 + H2)),
        "4.2.4": sp.Rational(1, 12) * pi * R**2 * (3 * H2 * R**2 + 6 * H1 * R**2 + H2**3),
        "4.2.5": pi
        * R**5
        * (a**4 + 4 * a**3 * b + 3 * a**2 * (4 * b + 1) + a * b * (b**2 + 18) + b**2 * (b**2 + 3))
        / (12 * (a + b)),
        "4.2.6": pi
        * R**5
        * (a**4 + 4 * a**3 * b + 3 * a**2 * (4 * b + 1) + 21 * a * b + 6 * b**2)
        / (12 * (a + b)),
        "4.2.7": sp.Rational(1, 12) * pi * R**5 * (6 * a + b**3 + 3 * b),
        "4.2.8": (a**4 + 4 * a**3 * b + 3 * a**2 * (4 * b + 1) + a * b * (b**2 + 18) + b**2 * (b**2 + 3))
        / (a + b),
        "4.2.9": (a**4 + 4 * a**3 * b + 3 * a**2 * (4 * b + 1) + 21 * a * b + 6 * b**2) / (a + b),
        "4.2.10": 6 * a + b**3 + 3 * b,
    }
    return MappingProxyType(forms)


def source_closed_forms() -> MappingProxyType:
    """The source's closed forms, keyed by equation number, typed in as printed.

    ``"4.1.4"`` volume, ``"4.1.7"`` C3, ``"4.1.9"``-``"4.1.11"`` I11, I22, I33
    (general radii); ``"4.2.2"``-``"4.2.4"`` equal radii R; ``"4.2.5"``-``"4.2.7"``
    the same with H1 = a R, H2 = b R; ``"4.2.8"``-``"4.2.10"`` in units of pi R^5/12.

    Examples
    --------
    >>> import sympy
    >>> sympy.simplify(source_closed_forms()["4.1.11"] - inertia_tensor()[2, 2])
    0
    """
    return _source_closed_forms()


# ---------------------------------------------------------------------------
# Where two moments are equal (geometry chapter)
# ---------------------------------------------------------------------------
# ---------------------------------------------------------------------------
# Numbers
# ---------------------------------------------------------------------------
def evaluate_at(expr: Any, handle: Any) -> Any:
    """Evaluate an expression of this module at the dimensions and density of a handle.

    Parameters
    ----------
    expr : sympy expression or Matrix
        In ``R1, H1, R2, H2`` (and possibly ``C3``, which is replaced by its value).
        A Matrix of shape (3, 1) is taken as a position (the centre of mass) and
        returned as is; anything else is a volume-like quantity (volume, mass,
        inertia) and is multiplied by the density of ``handle``.
    handle : thandle.THandle

    Returns
    -------
    float or ndarray
        A float for a scalar, an ndarray for a Matrix.

    Examples
    --------
    >>> from thandle import THandle
    >>> h = THandle(1, 3, 1, 4)
    >>> evaluate_at(center_of_mass(), h).round(6)
    array([0.      , 0.      , 2.928571])
    >>> round(evaluate_at(inertia_tensor()[2, 2], h), 6)
    24.609142
    """
    from .bodies import THandle

    if not isinstance(handle, THandle):
        raise TypeError(f"handle must be a thandle.THandle, got {handle!r}")
    if isinstance(expr, (bool, np.bool_)) or not isinstance(expr, (sp.Basic, sp.MatrixBase)):
        raise TypeError(f"expr must be a sympy expression or Matrix, got {expr!r}")
    if expr.has(sp.nan, sp.oo, -sp.oo, sp.zoo):
        raise ValueError(f"expr must be finite, got {expr!r}")
    free = expr.free_symbols
    allowed = {_R1, _H1, _R2, _H2, _C3}
    if not free <= allowed:
        raise ValueError(f"expr must depend only on R1, H1, R2, H2 and C3, got {expr!r}")
    values = {_R1: handle.R1, _H1: handle.H1, _R2: handle.R2, _H2: handle.H2}
    values[_C3] = center_of_mass()[2].subs(values)
    value = expr.subs(_C3, values[_C3]).subs(values)
    is_position = isinstance(expr, sp.MatrixBase) and expr.shape == (3, 1)
    factor = 1.0 if is_position else handle.density
    if isinstance(expr, sp.MatrixBase):
        return factor * np.array(value.evalf(17).tolist(), dtype=float).reshape(
            expr.shape if not is_position else (3,)
        )
    return factor * float(value.evalf(17))
