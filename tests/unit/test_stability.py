"""Tests of thandle.stability: the linearization about each principal axis, checked by sympy and numerics."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import sympy as sp

from thandle import THandle
from thandle.bodies import moments_from_ratios
from thandle.euler import solve_numeric
from thandle.stability import (
    axis_stability,
    classify_axes,
    fit_growth_rate,
    intermediate_axis_map,
    linearized_matrix,
)

HANDLE = THandle(1.0, 3.0, 1.0, 4.0).principal_moments()
ORDERINGS = [np.array(p, dtype=float) for p in itertools.permutations([2.0, 3.0, 4.5])]
ORDERINGS += [HANDLE[list(p)] for p in itertools.permutations(range(3))]
IDS = ["-".join(f"{x:.3g}" for x in I) for I in ORDERINGS]


def _symbolic_linearization(k):
    """Jacobian of the torque-free Euler equations at omega = w0 e_k, by sympy."""
    I = sp.symbols("I1:4", positive=True)
    w = sp.symbols("w1:4")
    w0 = sp.Symbol("w0", nonzero=True)
    Iw = [I[m] * w[m] for m in range(3)]
    # I w' = (I w) x w, straight from N = J' = w x (I w) + I w' with N = 0
    cross = sp.Matrix(Iw).cross(sp.Matrix(w))
    rhs = [cross[m] / I[m] for m in range(3)]
    at_axis = {w[m]: (w0 if m == k else 0) for m in range(3)}
    jac = sp.Matrix(rhs).jacobian(w).subs(at_axis)
    return I, w0, jac


@pytest.mark.parametrize("k", [0, 1, 2])
def test_lambda_squared_formula_by_sympy(k):
    I, w0, jac = _symbolic_linearization(k)
    i, j = (m for m in range(3) if m != k)
    # the spin component is constant to first order
    assert all(sp.simplify(e) == 0 for e in jac.row(k))
    block = jac.extract([i, j], [i, j])
    assert block[0, 0] == 0 and block[1, 1] == 0
    lam2 = sp.simplify(block[0, 1] * block[1, 0])
    claimed = w0**2 * (I[k] - I[i]) * (I[j] - I[k]) / (I[i] * I[j])
    assert sp.simplify(lam2 - claimed) == 0
    # omega_i'' = lambda^2 omega_i: square of the 2 x 2 block is lambda^2 times the identity
    assert sp.simplify(block**2 - lam2 * sp.eye(2)) == sp.zeros(2, 2)


@pytest.mark.parametrize("I", ORDERINGS, ids=IDS)
@pytest.mark.parametrize("k", [1, 2, 3])
def test_linearized_matrix_matches_sympy(I, k):
    symbols, w0, jac = _symbolic_linearization(k - 1)
    others = [m for m in range(3) if m != k - 1]
    expected = np.array(jac.extract(others, others).subs({**dict(zip(symbols, I)), w0: 1.7}), dtype=float)
    np.testing.assert_allclose(linearized_matrix(I, k, 1.7), expected, rtol=1e-14, atol=1e-15)
    status = axis_stability(I, k, 1.7)
    eig = np.linalg.eigvals(expected)
    assert abs(np.max(np.abs(eig)) - status.rate) < 1e-12 * status.rate


@pytest.mark.parametrize("I", ORDERINGS, ids=IDS)
def test_classification_for_every_ordering(I):
    kinds = [s.kind for s in classify_axes(I, omega0=2.0)]
    middle = int(np.argsort(I)[1])
    assert kinds[middle] == "unstable"
    assert [kind for m, kind in enumerate(kinds) if m != middle] == ["stable", "stable"]
    for s in classify_axes(I, omega0=2.0):
        assert (s.lambda_squared > 0) == (s.kind == "unstable")
        assert s.rate == pytest.approx(np.sqrt(abs(s.lambda_squared)), rel=1e-14)


def test_symmetric_bodies_are_degenerate_in_their_plane():
    # a symmetric top spun about its symmetry axis precesses stably at |I3 - I1| / I1 * omega0
    top = classify_axes([2.0, 2.0, 3.0], omega0=5.0)
    assert [s.kind for s in top] == ["degenerate", "degenerate", "stable"]
    assert top[2].rate == pytest.approx(5.0 * (3.0 - 2.0) / 2.0, rel=1e-14)
    assert {s.kind for s in classify_axes([1.0, 1.0, 1.0])} == {"degenerate"}


def test_rate_scales_with_spin_and_ignores_its_sign():
    base = axis_stability(HANDLE, 2, 1.0)
    assert axis_stability(HANDLE, 2, -3.0).rate == pytest.approx(3.0 * base.rate, rel=1e-14)


@pytest.mark.parametrize("I", ORDERINGS[:6], ids=IDS[:6])
def test_growth_rate_matches_a_fit_to_the_full_equations(I):
    k = int(np.argsort(I)[1]) + 1
    omega0, eps = 1.3, 1e-9
    status = axis_stability(I, k, omega0)
    i = [m for m in range(3) if m != k - 1][0]
    w0 = np.zeros(3)
    w0[k - 1], w0[i] = omega0, eps
    t = np.linspace(0.0, 16.0 / status.rate, 1601)
    omega = solve_numeric(I, w0, t)
    fitted = fit_growth_rate(t, omega[:, i], lower=30 * eps, upper=1e-4 * omega0)
    assert abs(fitted / status.rate - 1) < 1e-3


def test_oscillation_frequency_matches_the_full_equations():
    I, omega0 = HANDLE, 2.0
    status = axis_stability(I, 1, omega0)  # largest moment: stable
    w0 = np.array([omega0, 1e-6, 0.0])
    t = np.linspace(0.0, 20 * 2 * np.pi / status.rate, 20001)
    w2 = solve_numeric(I, w0, t)[:, 1]
    crossings = t[:-1][np.sign(w2[:-1]) != np.sign(w2[1:])]
    period = 2 * np.mean(np.diff(crossings))
    assert abs(2 * np.pi / period / status.rate - 1) < 1e-5
    assert np.abs(w2).max() < 2e-6 * np.sqrt(I[1] * I[2]) / I[2]  # stays small


def test_intermediate_axis_map_agrees_with_the_unstable_axis():
    a, b = np.meshgrid(np.linspace(0.5, 9.5, 7), np.linspace(0.5, 9.5, 7))
    mapped = intermediate_axis_map(a, b)
    moments = moments_from_ratios(a, b)
    for index in np.ndindex(a.shape):
        kinds = [s.kind for s in classify_axes(moments[(slice(None),) + index])]
        expected = kinds.index("unstable") + 1 if "unstable" in kinds else 0
        assert mapped[index] == expected


def test_intermediate_axis_map_contract_example():
    np.testing.assert_array_equal(intermediate_axis_map([3, 3], [4, 3**0.5]), [2, 0])


def test_fit_growth_rate_window():
    t = np.linspace(0.0, 10.0, 201)
    x = 1e-8 * np.cosh(2.0 * t)  # a decaying part early, saturation ignored above the window
    assert fit_growth_rate(t, x, 1e-6, 1e-1) == pytest.approx(2.0, rel=1e-3)
    with pytest.raises(ValueError, match="never lies"):
        fit_growth_rate(t, x, 1e3, 1e4)
