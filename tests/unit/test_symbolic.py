"""Tests of thandle.symbolic and thandle.boundaries: direct integration against the source's closed
forms and the numerics, and the exact boundaries of the (a, b) map."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from identities import vanishes
from scipy.optimize import brentq

from thandle import THandle, boundaries
from thandle import symbolic as sym

S = sym.symbols()
FORMS = sym.source_closed_forms()


# --- exact identities with the source's closed forms --------------------------------------------


def test_volume_is_4_1_4():
    assert vanishes(sym.volume() - FORMS["4.1.4"])


def test_center_of_mass_is_4_1_5_to_4_1_7():
    com = sym.center_of_mass()
    assert com[0] == 0 and com[1] == 0
    assert vanishes(com[2] - FORMS["4.1.7"])


@pytest.mark.parametrize("index, label", [(0, "4.1.9"), (1, "4.1.10"), (2, "4.1.11")])
def test_diagonal_is_source_closed_form(index, label):
    assert vanishes(sym.inertia_tensor()[index, index] - FORMS[label])


@pytest.mark.parametrize("j, k", [(j, k) for j in range(3) for k in range(3) if j != k])
def test_off_diagonal_components_vanish_exactly(j, k):
    assert sym.inertia_tensor()[j, k] == 0
    # each cylinder's integral vanishes on its own, before C3 is substituted
    stem, bar = sym.component_integrals()[f"I{j + 1}{k + 1}"]
    assert stem == 0 and bar == 0


def test_tensor_is_symmetric_and_has_nine_integrals():
    table = sym.integrand_table()
    assert all(f"I{j}{k}" in table for j in (1, 2, 3) for k in (1, 2, 3))
    assert sym.inertia_tensor() == sym.inertia_tensor().T


def test_integrals_are_unevaluated_and_use_the_appendix_limits():
    stem, bar = sym.integrand_table()["CM3"]
    assert isinstance(stem, sp.Integral) and isinstance(bar, sp.Integral)
    assert stem.limits[0] == (S.z, 0, S.H1)
    assert bar.limits[0] == (S.y, -S.H2 / 2, S.H2 / 2)
    stem_i, _ = sym.integrand_table()["I22"]
    assert stem_i.limits[0] == (S.z, -S.C3, S.H1 - S.C3)


@pytest.mark.parametrize("index, label", [(0, "4.2.2"), (1, "4.2.3"), (2, "4.2.4")])
def test_equal_radii_reduction(index, label):
    assert vanishes(sym.reduced_moments()[index] - FORMS[label])


@pytest.mark.parametrize("index, label", [(0, "4.2.5"), (1, "4.2.6"), (2, "4.2.7")])
def test_ratio_forms_with_pi_R5(index, label):
    reduced = sym.reduced_moments()[index].subs({S.H1: S.a * S.R, S.H2: S.b * S.R})
    assert vanishes(reduced - FORMS[label])


@pytest.mark.parametrize("index, label", [(0, "4.2.8"), (1, "4.2.9"), (2, "4.2.10")])
def test_ratio_reduction(index, label):
    assert vanishes(sym.ratio_moments()[index] - FORMS[label])


def test_i1_minus_i2_depends_on_b_only():
    I1, I2, _ = sym.ratio_moments()
    assert vanishes(I1 - I2 - S.b * (S.b**2 - 3))


def test_stem_integrals_match_the_textbook_cylinder():
    """A solid cylinder about its own centre: m R^2/2 axially, m (3R^2 + H^2)/12 across."""
    ints = sym.component_integrals()
    mass = sp.pi * S.R1**2 * S.H1
    middle = {S.C3: S.H1 / 2}
    assert vanishes(ints["I33"][0].subs(middle) - mass * S.R1**2 / 2)
    for name in ("I11", "I22"):
        assert vanishes(ints[name][0].subs(middle) - mass * (3 * S.R1**2 + S.H1**2) / 12)


# --- symbolic at numbers equals the composite-body numerics --------------------------------------


@pytest.mark.parametrize("dims", [(1, 3, 1, 4, 1.0), (0.3, 5.0, 0.7, 2.2, 1.0), (2.0, 0.4, 0.1, 9.0, 7.8)])
def test_symbolic_at_numbers_equals_thandle(dims):
    handle = THandle(*dims)
    np.testing.assert_allclose(sym.evaluate_at(sym.volume(), handle), handle.mass, rtol=1e-12)
    np.testing.assert_allclose(
        sym.evaluate_at(sym.center_of_mass(), handle), handle.center_of_mass, rtol=1e-12, atol=1e-14
    )
    np.testing.assert_allclose(
        sym.evaluate_at(sym.inertia_tensor(), handle),
        handle.inertia_tensor(),
        rtol=1e-12,
        atol=1e-12 * handle.principal_moments().max(),
    )


_FORM_FUNCTIONS = {
    label: sp.lambdify((S.R1, S.H1, S.R2, S.H2), FORMS[label], "math")
    for label in ("4.1.4", "4.1.7", "4.1.9", "4.1.10", "4.1.11")
}
_RATIO_FUNCTIONS = [sp.lambdify((S.a, S.b), FORMS[label], "math") for label in ("4.2.8", "4.2.9", "4.2.10")]
lengths = st.floats(min_value=0.05, max_value=20.0, allow_nan=False, allow_infinity=False)


@settings(max_examples=300, deadline=None)
@given(lengths, lengths, lengths, lengths)
def test_closed_forms_agree_with_thandle_numerics(R1, H1, R2, H2):
    handle = THandle(R1, H1, R2, H2)
    f = _FORM_FUNCTIONS
    assert math.isclose(f["4.1.4"](R1, H1, R2, H2), handle.volume, rel_tol=1e-12)
    assert math.isclose(f["4.1.7"](R1, H1, R2, H2), handle.center_of_mass[2], rel_tol=1e-12)
    closed = [f[label](R1, H1, R2, H2) for label in ("4.1.9", "4.1.10", "4.1.11")]
    np.testing.assert_allclose(closed, handle.principal_moments(), rtol=1e-11)


@settings(max_examples=200, deadline=None)
@given(lengths, lengths, st.floats(min_value=0.1, max_value=5.0))
def test_ratio_forms_agree_with_thandle_numerics(a, b, R):
    handle = THandle.from_ratios(a, b, R=R)
    unit = math.pi * R**5 / 12
    reduced = [function(a, b) * unit for function in _RATIO_FUNCTIONS]
    np.testing.assert_allclose(reduced, handle.principal_moments(), rtol=1e-11)


# --- boundaries of the intermediate-axis regions -------------------------------------------------


def test_boundary_polynomials_have_the_sign_of_the_differences():
    conditions = {
        name: sp.lambdify((S.a, S.b), p) for name, p in boundaries.equal_moment_conditions().items()
    }
    rng = np.random.default_rng(5)
    for a, b in rng.uniform(0.01, 12, size=(200, 2)):
        I1, I2, I3 = THandle.from_ratios(a, b).principal_moments()
        for name, difference in (("I1-I2", I1 - I2), ("I1-I3", I1 - I3), ("I2-I3", I2 - I3)):
            assert np.sign(conditions[name](a, b)) == np.sign(difference)


def test_explicit_boundaries_are_where_moments_are_equal():
    curves = boundaries.boundary_curves()
    assert curves["I1=I2"] == sp.sqrt(3)
    I = THandle.from_ratios(4.0, math.sqrt(3)).principal_moments()
    assert math.isclose(I[0], I[1], rel_tol=1e-13)
    arc = sp.lambdify(S.a, curves["I1=I3"])
    for a in (0.2, 0.7, 1.2, 1.6):
        I = THandle.from_ratios(a, arc(a)).principal_moments()
        assert math.isclose(I[0], I[2], rel_tol=1e-12)
    # the arc ends at a = sqrt(3): no I1 = I3 boundary beyond it
    assert sp.simplify(curves["I1=I3"].subs(S.a, sp.sqrt(3))) == 0
    assert all(arc(a) < 0 for a in (1.8, 3.0, 10.0))


def test_i2_i3_boundary_is_asymptotically_the_stated_line():
    asymptote = boundaries.boundary_asymptote()
    roots = np.roots([1, 1, 0, -4, -1])  # c^4 + c^3 - 4c - 1 = 0, from the quartic terms by hand
    positive = [r.real for r in roots if abs(r.imag) < 1e-12 and r.real > 0]
    assert len(positive) == 1
    c, d = float(asymptote["slope"]), float(asymptote["intercept"])
    assert math.isclose(c, positive[0], rel_tol=1e-12)
    p23 = sp.lambdify((S.a, S.b), boundaries.equal_moment_conditions()["I2-I3"])
    gaps = []
    for a in (1e2, 1e3, 1e4):
        b = brentq(lambda b, a=a: p23(a, b) / a**4, 0.5 * a, 3 * a, xtol=1e-14 * a)
        gaps.append(abs(b - (c * a + d)))
    assert gaps[2] < gaps[1] < gaps[0] < 0.05  # the gap shrinks like 1/a
