"""Tests of thandle.action: discrete action, exact gradient and Hessian, stationarity,
convergence order, saddle."""

import numpy as np
import pytest
import sympy as sp

from thandle.action import (
    action_gradient,
    action_hessian,
    discrete_action,
    family_actions,
    oscillator_path,
    path_family,
    stationary_path,
)
from thandle.lagrange import NumericLagrangian

t = sp.Symbol("t")
x = sp.Function("x")(t)
OSC = x.diff(t) ** 2 / 2 - x**2 / 2  # unit mass, unit angular frequency
NL = NumericLagrangian(OSC, [x], t)
Q0, Q1 = 1.0, 0.5


def exact(s, T):
    """Oscillator path with x(0) = Q0, x(T) = Q1 (sin T != 0)."""
    return oscillator_path(s, Q0, Q1, T)


def test_discrete_action_converges_to_exact_integral():
    # exact action of x = cos t on [0, 1]: int (sin^2 - cos^2)/2 = -sin(2)/4
    errors = []
    for N in (20, 40):
        grid = np.linspace(0.0, 1.0, N + 1)
        errors.append(abs(discrete_action(NL, [x], t, grid, np.cos(grid)[:, None]) + np.sin(2.0) / 4))
    assert errors[1] < errors[0] / 3.5  # second order


@pytest.mark.parametrize("rule", ["midpoint", "trapezoid"])
def test_gradient_and_hessian_match_finite_differences(rule):
    xs, ys = sp.Function("x")(t), sp.Function("y")(t)
    L = (xs.diff(t) ** 2 + 2 * ys.diff(t) ** 2) / 2 - sp.cos(xs) * ys**2 + t * xs * ys.diff(t)
    nl = NumericLagrangian(L, [xs, ys], t)
    grid = np.sort(np.random.default_rng(1).uniform(0, 2, 9))
    path = np.random.default_rng(2).normal(size=(9, 2))
    grad = action_gradient(nl, [xs, ys], t, grid, path, rule=rule)
    step = 1e-6
    fd = np.zeros_like(path)
    for idx in np.ndindex(path.shape):
        plus, minus = path.copy(), path.copy()
        plus[idx] += step
        minus[idx] -= step
        fd[idx] = (
            discrete_action(nl, [xs, ys], t, grid, plus, rule=rule)
            - discrete_action(nl, [xs, ys], t, grid, minus, rule=rule)
        ) / (2 * step)
    np.testing.assert_allclose(grad, fd, atol=1e-7)
    hess = action_hessian(nl, [xs, ys], t, grid, path, rule=rule)
    fd_h = np.zeros_like(hess)
    flat = path[1:-1].ravel()
    for j in range(flat.size):
        plus, minus = flat.copy(), flat.copy()
        plus[j] += step
        minus[j] -= step
        gp = action_gradient(
            nl, [xs, ys], t, grid, np.vstack([path[:1], plus.reshape(-1, 2), path[-1:]]), rule=rule
        )[1:-1].ravel()
        gm = action_gradient(
            nl, [xs, ys], t, grid, np.vstack([path[:1], minus.reshape(-1, 2), path[-1:]]), rule=rule
        )[1:-1].ravel()
        fd_h[:, j] = (gp - gm) / (2 * step)
    np.testing.assert_allclose(hess, fd_h, atol=1e-6)
    np.testing.assert_allclose(hess, hess.T, atol=1e-12)


def measured_orders(rule, T=2.0, sizes=(10, 20, 40, 80)):
    errors = []
    for N in sizes:
        grid = np.linspace(0.0, T, N + 1)
        path = stationary_path(NL, [x], t, grid, [Q0], [Q1], rule=rule)
        errors.append(np.max(np.abs(path[:, 0] - exact(grid, T))))
    errors = np.array(errors)
    return np.log2(errors[:-1] / errors[1:]), errors


@pytest.mark.parametrize("rule", ["midpoint", "trapezoid"])
def test_least_action_path_converges_with_order_two(rule):
    orders, errors = measured_orders(rule)
    assert errors[-1] < 2e-4
    assert np.all(np.abs(orders - 2.0) < 0.05), orders


def test_stationary_path_has_zero_interior_gradient_and_positive_hessian():
    grid = np.linspace(0.0, 2.0, 41)
    path = stationary_path(NL, [x], t, grid, [Q0], [Q1])
    assert np.max(np.abs(action_gradient(NL, [x], t, grid, path)[1:-1])) < 1e-10
    assert np.linalg.eigvalsh(action_hessian(NL, [x], t, grid, path)).min() > 0


def test_action_of_family_is_stationary_at_zero():
    grid = np.linspace(0.0, 2.0, 81)
    true = stationary_path(NL, [x], t, grid, [Q0], [Q1])
    eta = (np.sin(np.pi * grid / 2.0) * (1 + grid))[:, None]
    eta[[0, -1]] = 0.0
    eps = np.array([-1e-3, 0.0, 1e-3])
    S = family_actions(NL, [x], t, grid, true, eta, eps)
    slope = (S[2] - S[0]) / 2e-3
    curvature = (S[2] - 2 * S[1] + S[0]) / 1e-6
    assert abs(slope) < 1e-8 * abs(curvature)
    assert curvature > 0


def test_saddle_beyond_half_period_symbolic():
    # continuous check: for the exact oscillator path, S(eps) = S(0) + eps^2/2 int (eta'^2 - eta^2) dt
    s, T, eps = sp.symbols("s T epsilon", positive=True)
    q_star = (sp.Rational(1) * sp.sin(T - s) + sp.Rational(1, 2) * sp.sin(s)) / sp.sin(T)
    eta = sp.sin(sp.pi * s / T)
    integrand = sp.expand(((q_star + eps * eta).diff(s) ** 2 - (q_star + eps * eta) ** 2) / 2)
    first = integrand.coeff(eps, 1)
    # first order: a total derivative plus (equation of motion) * eta; both vanish
    assert sp.simplify(first - (sp.diff(q_star.diff(s) * eta, s) - (q_star.diff(s, 2) + q_star) * eta)) == 0
    assert sp.simplify(q_star.diff(s, 2) + q_star) == 0
    assert eta.subs(s, 0) == 0 and sp.simplify(eta.subs(s, T)) == 0
    second = sp.integrate(integrand.coeff(eps, 2), (s, 0, T))
    assert sp.simplify(second - T / 4 * (sp.pi**2 / T**2 - 1)) == 0
    assert second.subs(T, 2) > 0 and second.subs(T, 4) < 0  # minimum for T < pi, not for T > pi


def test_saddle_beyond_half_period_discrete():
    for T, sign in ((2.0, 1), (4.0, -1)):
        grid = np.linspace(0.0, T, 81)
        eig = np.linalg.eigvalsh(action_hessian(NL, [x], t, grid, exact(grid, T)[:, None]))
        assert np.sign(eig.min()) == sign
        assert np.all(eig[1:] > 0)  # at most one descending direction for T < 2 pi
    grid = np.linspace(0.0, 4.0, 81)
    with pytest.raises(RuntimeError, match="no minimum"):
        stationary_path(NL, [x], t, grid, [Q0], [Q1], maxiter=20)


def test_oscillator_path_solves_the_boundary_value_problem():
    s, T, w = sp.symbols("s T omega", positive=True)
    expr = (Q0 * sp.sin(w * (T - s)) + Q1 * sp.sin(w * s)) / sp.sin(w * T)
    assert sp.simplify(expr.diff(s, 2) + w**2 * expr) == 0
    grid = np.linspace(0.0, 1.3, 7)
    np.testing.assert_allclose(
        oscillator_path(grid, Q0, Q1, 1.3, omega=2.0), sp.lambdify(s, expr.subs({T: 1.3, w: 2.0}))(grid)
    )
    np.testing.assert_allclose(oscillator_path(np.array([0.0, 1.3]), Q0, Q1, 1.3, omega=2.0), [Q0, Q1])
    with pytest.raises(ValueError, match="duration"):
        oscillator_path(grid, Q0, Q1, np.pi)


def test_path_family_fixed_ends_and_values():
    true = np.linspace(0.0, 1.0, 5)[:, None]
    eta = np.array([0.0, 1.0, 2.0, 1.0, 0.0])[:, None]
    fam = path_family(true, eta, [0.0, 2.0])
    np.testing.assert_allclose(fam[1, :, 0], true[:, 0] + 2 * eta[:, 0])
    np.testing.assert_allclose(fam[:, [0, -1], 0], [[0.0, 1.0], [0.0, 1.0]])
