"""The errata package: the slips as TOML data, their fields, and the integral checks behind them.

Package only (no notebook): the consistency of the data with the errata appendix is tested in
tests/test_errata.py.
"""

from __future__ import annotations

import math
import tomllib
from importlib import resources

import numpy as np
import pytest
import sympy as sp
from identities import vanishes

from thandle import THandle
from thandle import symbolic as sym
from thandle.errata import (
    CHECK_BUILDERS,
    CONFIRMED,
    ERRATA,
    KINDS,
    ORIGINS,
    SLIP_CHECK_KEYS,
    find,
    slip_check,
)
from thandle.errata.data import DATA_FILE, _parse

S = sym.symbols()
FORMS = sym.source_closed_forms()


def _document():
    with resources.files("thandle.errata").joinpath(DATA_FILE).open("rb") as stream:
        return tomllib.load(stream)


# --- the data file -------------------------------------------------------------------------------


def test_the_data_file_is_installed_package_data_and_is_the_list():
    document = _document()
    rows = document["erratum"]
    assert [row["key"] for row in rows] == [e.key for e in ERRATA]
    assert tuple(document["confirmed"]["claims"]) == CONFIRMED
    for row, erratum in zip(rows, ERRATA):
        for name, value in row.items():  # read by name: every field lands where it is named
            assert getattr(erratum, name) == value, (erratum.key, name)


def test_every_erratum_is_marked_author_or_conversion():
    assert all(e.origin in ORIGINS and e.kind in KINDS for e in ERRATA)
    conversion = {e.key for e in ERRATA if e.origin == "conversion"}
    # the artifacts named in the physics review: a lost overdot, a^alpha, a double integral sign, lost limits
    assert {"3.5-jdot", "2.1.9-a-for-q", "4.1.1-triple-integral", "5.1-I13-limits"} <= conversion
    assert all(find(key).origin_note for key in conversion)
    assert all(e.origin_note is None for e in ERRATA if e.origin == "author")
    assert "author" in {e.origin for e in ERRATA}


def test_the_source_slips_of_the_review_are_listed():
    for key in (
        "3.6-extreme-two-points",
        "3.6-fixed-points-signed",
        "3.2.4-circular",
        "4.2-small-regions-end",
    ):
        assert find(key).origin == "author"
    assert "antipodal" in find("3.6-extreme-two-points").correct
    assert r"\pm\sqrt{2TI_k}" in find("3.6-fixed-points-signed").correct
    assert r"a = \sqrt 3" in find("4.2-small-regions-end").correct


def test_a_row_with_a_missing_or_unknown_field_is_refused():
    row = {name: getattr(ERRATA[0], name) for name in ("key", "where", "source", "correct", "check", "kind")}
    assert _parse({"erratum": [row]})[0][0].key == ERRATA[0].key
    without = {k: v for k, v in row.items() if k != "correct"}
    with pytest.raises(ValueError, match="missing fields \\['correct'\\]"):
        _parse({"erratum": [without]})
    with pytest.raises(ValueError, match="unknown fields \\['corect'\\]"):
        _parse({"erratum": [dict(row, corect="x")]})
    with pytest.raises(ValueError, match="duplicate"):
        _parse({"erratum": [row, row]})
    with pytest.raises(TypeError, match="table"):
        _parse({"erratum": ["not a table"]})


def test_check_builders_are_a_table_of_functions():
    assert tuple(CHECK_BUILDERS) == SLIP_CHECK_KEYS
    for builder in CHECK_BUILDERS.values():
        parts = builder()
        assert isinstance(parts, tuple)
        for name, source, correct in parts:
            assert name in ("stem", "crossbar")
            assert all(isinstance(i, sp.Integral) for i in source + correct)


# --- 5.1-I11-offset: the printed integrand is wrong except on two families of handles -------------


def test_i11_offset_error_is_m2_s_2d_plus_s_with_two_zeros():
    gap = slip_check("5.1-I11-offset")["difference"]
    c3 = sym.center_of_mass()[2]
    s, d = S.H2 - S.R2, S.H1 + S.R2 - c3
    assert vanishes(gap - sp.pi * S.R2**2 * S.H2 * s * (2 * d + s))
    thin = sp.lambdify(S.H2, gap.subs({S.R1: 1, S.R2: 1, S.H1: sp.Rational(1, 10)}))
    zeros = sorted(
        float(z)
        for z in sp.solve(sp.numer(sp.together(gap.subs({S.R1: 1, S.R2: 1, S.H1: sp.Rational(1, 10)}))), S.H2)
    )
    np.testing.assert_allclose(zeros, [0.145862, 0.754138, 1.0], atol=1e-6)
    # independently: I11 with the printed crossbar height H1 + H2, at those handles, equals THandle's I11
    for H2 in zeros[:2]:
        handle = THandle(1.0, 0.1, 1.0, H2)
        printed = sym.evaluate_at(
            slip_check("5.1-I11-offset")["source_value"] + sym.component_integrals()["I11"][0], handle
        )
        assert math.isclose(printed, handle.principal_moments()[0], rel_tol=1e-9)
    assert abs(thin(0.5)) > 1e-3 and abs(thin(2.0)) > 1e-3  # and wrong in between
    assert "s = -2d" in find("5.1-I11-offset").check and "unless H2 = R2" not in find("5.1-I11-offset").check


# --- the slips of the appendix -------------------------------------------------------------------
# The slips are listed once, in thandle.errata; slip_check computes the ones with integrals.


def test_slip_checks_are_keyed_by_errata_keys():
    keys = [e.key for e in ERRATA]
    assert len(set(SLIP_CHECK_KEYS)) == len(SLIP_CHECK_KEYS)
    assert set(SLIP_CHECK_KEYS) <= set(keys)
    # every erratum of the appendix integrals (section 5.1) has a computed check
    assert {k for k in keys if k.startswith("5.1-")} <= set(SLIP_CHECK_KEYS)
    for key in SLIP_CHECK_KEYS:
        assert slip_check(key)["erratum"] is find(key)


def test_slipped_limits_give_other_values():
    # independent values: the stem's first moment with z from 1 to H1, by hand
    stem = slip_check("5.1-cm-x3-limits")["parts"]["stem"]
    assert vanishes(stem["source_value"] - sp.pi * S.R1**2 * (S.H1**2 - 1) / 2)
    assert vanishes(stem["correct_value"] - sp.pi * S.R1**2 * S.H1**2 / 2)
    stem = slip_check("5.1-I13-limits")["parts"]["stem"]
    assert vanishes(stem["source_value"] + sp.sin(2) / 6)  # -(sin 2)(1/3)(1/2)
    assert stem["correct_value"] == 0
    # without the Jacobians: 2 pi R H per cylinder instead of pi R^2 H
    volume = slip_check("5.1-volume-jacobian")
    assert vanishes(volume["source_value"] - 2 * sp.pi * (S.R1 * S.H1 + S.R2 * S.H2))
    assert vanishes(volume["correct_value"] - FORMS["4.1.4"])
    # a double integral over the stem gives its cross-section, the triple one its volume
    triple = slip_check("4.1.1-triple-integral")
    assert vanishes(triple["source_value"] - sp.pi * S.R1**2) and vanishes(
        triple["correct_value"] - sp.pi * S.R1**2 * S.H1
    )
    for key in (
        "5.1-I11-offset",
        "5.1-I22-limit",
        "5.1-cm-x3-limits",
        "5.1-volume-jacobian",
        "5.1-I13-limits",
    ):
        assert not vanishes(slip_check(key)["difference"]), key


def test_corrected_values_are_the_source_closed_forms():
    c3 = sym.center_of_mass()[2]
    cm3 = slip_check("5.1-cm-x3-limits")["correct_value"]
    assert vanishes(cm3 / FORMS["4.1.4"] - FORMS["4.1.7"])
    # I22's stem term plus the crossbar term from the derivation is (4.1.10)
    i22_stem = slip_check("5.1-I22-limit")["correct_value"]
    assert vanishes(i22_stem + sym.component_integrals()["I22"][1].subs(S.C3, c3) - FORMS["4.1.10"])


def test_harmless_slips_still_describe_the_wrong_solid():
    for key, part in (
        ("5.1-cm-x1-limits", "stem"),
        ("5.1-cm-x1-limits", "crossbar"),
        ("5.1-I12-integrand", "stem"),
        ("5.1-I12-integrand", "crossbar"),
        ("5.1-I23-I34", "stem"),
    ):
        check = slip_check(key)["parts"][part]
        assert check["difference"] == 0
        assert not vanishes(check["region_volume_source"] - check["region_volume_correct"]), (key, part)
    # the region the handle's limits describe is the cylinder itself
    stem = slip_check("5.1-cm-x1-limits")["parts"]["stem"]
    assert vanishes(stem["region_volume_correct"] - sp.pi * S.R1**2 * S.H1)
    assert vanishes(stem["region_volume_source"] - sp.pi * S.R1**2 * (S.H1 - 1))


def test_i23_crossbar_term_is_missing_in_the_source_but_zero():
    crossbar = slip_check("5.1-I23-I34")["parts"]["crossbar"]
    assert crossbar["source_integrals"] == () and crossbar["source_value"] == 0
    assert crossbar["correct_value"] == 0 and len(crossbar["correct_integrals"]) == 1


def test_i33_slip_has_the_right_value_but_the_wrong_integrand():
    check = slip_check("5.1-I33-integrand")
    assert check["difference"] == 0
    assert vanishes(check["parts"]["stem"]["integrand_difference"] - S.r**3 * sp.cos(2 * S.theta))


def test_corrected_integrals_are_those_of_the_derivation():
    _, bar = sym.integrand_table()["I11"]
    crossbar = slip_check("5.1-I11-offset")["parts"]["crossbar"]
    assert crossbar["correct_integrals"][0].limits == bar.limits
    assert vanishes(
        crossbar["correct_value"] - sym.component_integrals()["I11"][1].subs(S.C3, sym.center_of_mass()[2])
    )


def test_linear_boundaries_check_gives_the_curved_arc():
    check = slip_check("4.2-linear-boundaries")
    arc = check["correct_value"]
    assert arc.subs(S.a, check["arc_end"]) == 0
    assert sp.diff(arc, S.a, 2) != 0  # not a straight line
    assert math.isclose(float(check["arc_peak_b"]), (69 - 11 * math.sqrt(33)) / 64, rel_tol=1e-12)


def test_shortcuts_of_slip_check_give_what_a_fresh_computation_gives():
    # slip_check caches the region volumes by their limits and takes a lone part's values as the
    # totals: both must give exactly (srepr) what computing each from scratch gives
    from thandle.errata import checks

    c3 = sym.center_of_mass()[2]
    for key in SLIP_CHECK_KEYS[:-1]:
        check = slip_check(key)
        for name, source, correct in CHECK_BUILDERS[key]():
            part = check["parts"][name]
            for integrals, field in ((source, "region_volume_source"), (correct, "region_volume_correct")):
                fresh = None
                if integrals and all(len(i.limits) == 3 for i in integrals):
                    jacobian = {S.z: S.r, S.y: S.rho}
                    volumes = (sp.integrate(jacobian[i.limits[0][0]], *i.limits) for i in integrals)
                    fresh = sp.simplify(sp.Add(*volumes))
                assert sp.srepr(part[field]) == sp.srepr(fresh), (key, name, field)
            assert sp.srepr(part["source_value"]) == sp.srepr(checks._value(source, c3)), (key, name)
        for field in ("source_value", "correct_value", "difference"):
            fresh = sp.factor(sp.cancel(sp.Add(*(p[field] for p in check["parts"].values()))))
            assert sp.srepr(check[field]) == sp.srepr(fresh), (key, field)
