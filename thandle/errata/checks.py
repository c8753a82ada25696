r"""The integrals behind the errata of §4.1, §4.2 and §5.1: what the source prints, and the correct form.

The slips are listed once, in :data:`thandle.errata.ERRATA`; here are only the
computations that prove those about the T-handle's integrals, one *check
builder* per erratum key in :data:`CHECK_BUILDERS`. A builder returns the parts
of the handle it concerns, each as ``(part name, source integrals, correct
integrals)``: the integrals as the source prints them and as corrected,
unevaluated, in the coordinates of :mod:`thandle.symbolic` (an empty tuple is a
term the source leaves out). :func:`slip_check` evaluates them and compares.

Examples
--------
>>> sorted(CHECK_BUILDERS)[:2]
['4.1.1-triple-integral', '4.2-linear-boundaries']
>>> slip_check("5.1-volume-jacobian")["difference"]
-pi*(H_1*R_1**2 - 2*H_1*R_1 + H_2*R_2**2 - 2*H_2*R_2)
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache
from types import MappingProxyType

import sympy as sp

from .. import boundaries, symbolic
from .data import find

__all__ = ["CHECK_BUILDERS", "SLIP_CHECK_KEYS", "slip_check"]

_S = symbolic.symbols()
_R1, _H1, _R2, _H2, _C3, _a = _S.R1, _S.H1, _S.R2, _S.H2, _S.C3, _S.a
_r, _z, _theta, _rho, _y, _phi = _S.r, _S.z, _S.theta, _S.rho, _S.y, _S.phi
_PI = sp.pi
_I = sp.Integral

Part = tuple[str, tuple[sp.Integral, ...], tuple[sp.Integral, ...]]


def _stem_region(z_lo, z_hi, r_hi=_R1, theta_hi=2 * _PI):
    return ((_z, z_lo, z_hi), (_r, 0, r_hi), (_theta, 0, theta_hi))


def _bar_region(y_lo, y_hi, rho_hi=_R2, phi_hi=2 * _PI):
    return ((_y, y_lo, y_hi), (_rho, 0, rho_hi), (_phi, 0, phi_hi))


_HALF = _H2 / 2
_STEM_CM, _BAR_CM = _stem_region(0, _H1), _bar_region(-_HALF, _HALF)  # source frame, for V and CM
_STEM_I, _BAR_I = _stem_region(-_C3, _H1 - _C3), _bar_region(-_HALF, _HALF)  # about the centre of mass


# --- one builder per erratum key -----------------------------------------------------------------
def _triple_integral() -> tuple[Part, ...]:
    # the stem's volume: a double integral over r, theta gives only the cross-section
    return (("stem", (_I(_r, (_r, 0, _R1), (_theta, 0, 2 * _PI)),), (_I(_r, *_STEM_CM),)),)


def _volume_jacobian() -> tuple[Part, ...]:
    return (
        ("stem", (_I(1, *_STEM_CM),), (_I(_r, *_STEM_CM),)),
        ("crossbar", (_I(1, *_BAR_CM),), (_I(_rho, *_BAR_CM),)),
    )


def _cm_x1_limits() -> tuple[Part, ...]:
    f, g = _r**2 * sp.cos(_theta), _rho**2 * sp.cos(_phi)
    return (
        ("stem", (_I(f, *_stem_region(1, _H1)),), (_I(f, *_STEM_CM),)),
        ("crossbar", (_I(g, *_bar_region(0, 2 * _PI)),), (_I(g, *_BAR_CM),)),
    )


def _cm_x3_limits() -> tuple[Part, ...]:
    f = _rho * (_rho * sp.sin(_phi) + _H1 + _R2)
    return (
        ("stem", (_I(_r * _z, *_stem_region(1, _H1)),), (_I(_r * _z, *_STEM_CM),)),
        ("crossbar", (_I(f, *_bar_region(0, _R2)),), (_I(f, *_BAR_CM),)),
    )


def _i11_offset() -> tuple[Part, ...]:
    def integrand(height):
        return _rho * (_y**2 + (_rho * sp.sin(_phi) + _H1 + height - _C3) ** 2)

    return (("crossbar", (_I(integrand(_H2), *_BAR_I),), (_I(integrand(_R2), *_BAR_I),)),)


def _i22_limit() -> tuple[Part, ...]:
    f = _r * (_r**2 * sp.cos(_theta) ** 2 + _z**2)
    return (("stem", (_I(f, *_stem_region(-_C3, _H1)),), (_I(f, *_STEM_I),)),)


def _i33_integrand() -> tuple[Part, ...]:
    printed = _r * (_r**2 * sp.cos(_theta) ** 2 + _r**2 * sp.cos(_theta) ** 2)
    correct = _r * (_r**2 * sp.cos(_theta) ** 2 + _r**2 * sp.sin(_theta) ** 2)
    return (("stem", (_I(printed, *_STEM_I),), (_I(correct, *_STEM_I),)),)


def _i12_integrand() -> tuple[Part, ...]:
    f = -(_r**3) * sp.cos(_theta) * sp.sin(_theta)
    return (
        ("stem", (_I(f, *_stem_region(0, 1, r_hi=1)),), (_I(f, *_STEM_I),)),
        (
            "crossbar",
            (_I(-_y * sp.cos(_phi), *_bar_region(0, 2, rho_hi=_HALF)),),
            (_I(-(_rho**2) * _y * sp.cos(_phi), *_BAR_I),),
        ),
    )


def _i13_limits() -> tuple[Part, ...]:
    f = -(_r**2) * _z * sp.cos(_theta)
    g = -(_rho**2) * sp.cos(_phi) * (_H1 - _C3 + _R2 + _rho * sp.sin(_phi))
    return (
        ("stem", (_I(f, *_stem_region(0, 1, r_hi=1, theta_hi=2)),), (_I(f, *_STEM_I),)),
        ("crossbar", (_I(g, *_bar_region(0, 2, rho_hi=1, phi_hi=2)),), (_I(g, *_BAR_I),)),
    )


def _i23_i34() -> tuple[Part, ...]:
    f = _r**2 * _z * sp.sin(_theta)
    bar = -_rho * _y * (_rho * sp.sin(_phi) + _H1 + _R2 - _C3)
    return (
        ("stem", (_I(f, *_stem_region(0, 1, r_hi=1)),), (_I(-f, *_STEM_I),)),  # second line: sign dropped
        ("crossbar", (), (_I(bar, *_BAR_I),)),
    )  # term missing


def _linear_boundaries() -> tuple[Part, ...]:
    return ()  # no integrals: the check is about the curves of the region map, see _boundaries_check


CHECK_BUILDERS: MappingProxyType[str, Callable[[], tuple[Part, ...]]] = MappingProxyType(
    {
        "4.1.1-triple-integral": _triple_integral,
        "5.1-volume-jacobian": _volume_jacobian,
        "5.1-cm-x1-limits": _cm_x1_limits,
        "5.1-cm-x3-limits": _cm_x3_limits,
        "5.1-I11-offset": _i11_offset,
        "5.1-I22-limit": _i22_limit,
        "5.1-I33-integrand": _i33_integrand,
        "5.1-I12-integrand": _i12_integrand,
        "5.1-I13-limits": _i13_limits,
        "5.1-I23-I34": _i23_i34,
        "4.2-linear-boundaries": _linear_boundaries,
    }
)
"""Erratum key -> builder of the (part, source integrals, correct integrals) that prove it."""

SLIP_CHECK_KEYS: tuple[str, ...] = tuple(CHECK_BUILDERS)
"""Keys of :data:`thandle.errata.ERRATA` that :func:`slip_check` computes."""


# --- evaluation ----------------------------------------------------------------------------------
def _integrate(integral):
    """A triple integral over a box of constant limits, the angle (outermost) first (Fubini)."""
    limits = integral.limits
    return sp.integrate(sp.expand(integral.function), limits[-1], *limits[:-1])


def _region_volume(integrals):
    """Volume of the solid the limits describe (integrand replaced by the Jacobian), or None."""
    if not integrals or any(len(i.limits) != 3 for i in integrals):
        return None
    return _limits_volume(tuple(i.limits for i in integrals))


@cache
def _limits_volume(regions):
    """The volume of :func:`_region_volume` for a tuple of limits; the slips share 12 regions
    among 31 integrals, so each is integrated and simplified once (a pure function of its
    hashable limits)."""
    return sp.simplify(sp.Add(*(sp.integrate(_r if lim[0][0] == _z else _rho, *lim) for lim in regions)))


def _value(integrals, c3):
    return sp.factor(sp.cancel(sp.Add(*(_integrate(i) for i in integrals)).subs(_C3, c3)))


def _boundaries_check():
    arc = boundaries.boundary_curves()["I1=I3"]
    peak = [x for x in sp.solve(sp.diff(arc, _a), _a) if x.is_positive][0]
    asymptote = boundaries.boundary_asymptote()
    return dict(
        parts=MappingProxyType({}),
        source_value=None,
        correct_value=arc,
        difference=None,
        arc_end=sp.sqrt(3),
        arc_peak_a=peak,
        arc_peak_b=sp.nsimplify(sp.simplify(arc.subs(_a, peak))),
        asymptote=(asymptote["slope"], asymptote["intercept"]),
    )


@cache
def _slip_check(key):
    result = {"key": key, "erratum": find(key)}
    if key == "4.2-linear-boundaries":
        result.update(_boundaries_check())
        return MappingProxyType(result)
    c3 = symbolic.center_of_mass()[2]
    parts = {}
    for name, source, correct in CHECK_BUILDERS[key]():
        source_value, correct_value = _value(source, c3), _value(correct, c3)
        part = {
            "source_integrals": source,
            "correct_integrals": correct,
            "source_value": source_value,
            "correct_value": correct_value,
            "difference": sp.factor(sp.cancel(source_value - correct_value)),
            "region_volume_source": _region_volume(source),
            "region_volume_correct": _region_volume(correct),
            "integrand_difference": None,
        }
        if len(source) == 1 and len(correct) == 1 and source[0].limits == correct[0].limits:
            part["integrand_difference"] = sp.simplify(source[0].function - correct[0].function)
        parts[name] = MappingProxyType(part)
    # one part: its values are the totals (factor(cancel(.)) of a factored value gives it again,
    # tests/unit checks that against the sum for every key)
    total = {
        field: (
            next(iter(parts.values()))[field]
            if len(parts) == 1
            else sp.factor(sp.cancel(sp.Add(*(p[field] for p in parts.values()))))
        )
        for field in ("source_value", "correct_value", "difference")
    }
    result.update(parts=MappingProxyType(parts), **total)
    return MappingProxyType(result)


def slip_check(key: str) -> MappingProxyType:
    """Integrate what the source prints for an erratum of §4.1/§5.1 and the correct form, and compare.

    Parameters
    ----------
    key : str
        The :attr:`~thandle.errata.data.Erratum.key` of an erratum, one of :data:`SLIP_CHECK_KEYS`.

    Returns
    -------
    mapping
        ``key``; ``erratum`` (the :class:`thandle.errata.data.Erratum`); ``parts``, a
        mapping from the part of the handle (``"stem"``, ``"crossbar"``) to that
        part's ``source_integrals`` and ``correct_integrals`` (unevaluated; an
        empty tuple is a term the source leaves out), their values
        ``source_value`` and ``correct_value`` (unit density, C3 replaced by its
        value), ``difference`` (source minus correct), ``region_volume_source``
        and ``region_volume_correct`` (the volume of the solid the limits
        describe, which shows a wrong limit even when the integral vanishes by
        symmetry; None when not a triple integral), and
        ``integrand_difference`` (when only the integrand differs, else None);
        and ``source_value``, ``correct_value``, ``difference`` summed over the
        parts. For ``"4.2-linear-boundaries"`` the parts are empty and the
        mapping holds the curved boundaries instead: ``correct_value`` (the
        arc I1 = I3 as b(a)), ``arc_end``, ``arc_peak_a``, ``arc_peak_b`` and
        ``asymptote`` (slope and intercept of the line that I2 = I3 approaches).

    Examples
    --------
    >>> check = slip_check("5.1-cm-x3-limits")["parts"]["stem"]
    >>> check["source_value"], check["correct_value"]
    (pi*R_1**2*(H_1 - 1)*(H_1 + 1)/2, pi*H_1**2*R_1**2/2)
    >>> slip_check("5.1-I13-limits")["parts"]["stem"]["source_value"]
    -sin(2)/6
    >>> slip_check("5.1-I22-limit")["erratum"].where
    '§5.1, $I_{22}$ (4.1.10)'
    """
    if not isinstance(key, str):
        raise TypeError(f"key must be a string, got {key!r} ({type(key).__name__})")
    if key not in CHECK_BUILDERS:
        raise ValueError(f"key must be one of {', '.join(SLIP_CHECK_KEYS)}; got {key!r}")
    return _slip_check(key)
