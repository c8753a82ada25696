"""Tests of thandle.lagrange and thandle.constraints: Lagrange's equations, the derivation
(2.1.2)-(2.1.11), and a particle on a sphere solved two ways."""

import numpy as np
import pytest
import sympy as sp
from identities import vanishes

from thandle.constraints import constraint_force_from_lagrange, embed_trajectory, newton_with_multiplier
from thandle.lagrange import (
    NumericLagrangian,
    euler_lagrange_equations,
    evaluate_on_trajectory,
    first_order_system,
    solve_accelerations,
    solve_lagrange,
)

t = sp.Symbol("t")
m, g, ell, omega, R = sp.symbols("m g ell omega R", positive=True)
theta, phi = sp.Function("theta")(t), sp.Function("phi")(t)
X, Y, Z = (sp.Function(name)(t) for name in "xyz")
SPHERE = [ell * sp.sin(theta) * sp.cos(phi), ell * sp.sin(theta) * sp.sin(phi), -ell * sp.cos(theta)]
# bead on a hoop of radius R turning about the vertical axis at rate omega: explicit time dependence
HOOP = [R * sp.sin(theta) * sp.cos(omega * t), R * sp.sin(theta) * sp.sin(omega * t), -R * sp.cos(theta)]


def dot(a, b):
    return sum(ai * bi for ai, bi in zip(a, b))


def pendulum_lagrangian():
    v = [e.diff(t) for e in SPHERE]
    return m / 2 * dot(v, v) - m * g * SPHERE[2]


# ----------------------------------------------------------------- the derivation, step by step


@pytest.mark.parametrize("embedding, coords", [(SPHERE, [theta, phi]), (HOOP, [theta])])
def test_tangent_vectors_are_orthogonal_to_grad_f(embedding, coords):
    # (2.1.2)-(2.1.3): the constraint force lambda grad f has no component along dx/dq^alpha
    radius = ell if embedding is SPHERE else R
    grad_f = [2 * e for e in embedding]  # f = |x|^2 - radius^2
    assert vanishes(dot(embedding, embedding) - radius**2)
    for q in coords:
        assert vanishes(dot(grad_f, [e.diff(q) for e in embedding]))


def test_generalized_force_is_minus_dV_dq():
    # (2.1.5) with V = m g z
    force = [0, 0, -m * g]
    V_of_q = m * g * SPHERE[2]
    for q in (theta, phi):
        assert vanishes(dot(force, [e.diff(q) for e in SPHERE]) + V_of_q.diff(q))


@pytest.mark.parametrize("embedding, coords", [(SPHERE, [theta, phi]), (HOOP, [theta])])
def test_velocity_identities(embedding, coords):
    v = [e.diff(t) for e in embedding]
    # (2.1.7): v = dx/dq^a q'^a + dx/dt (partial)
    for vi, e in zip(v, embedding):
        explicit = sum(e.diff(q) * q.diff(t) for q in coords) + sp.diff(
            e.subs({q: sp.Symbol(f"s{i}") for i, q in enumerate(coords)}), t
        ).subs({sp.Symbol(f"s{i}"): q for i, q in enumerate(coords)})
        assert vanishes(vi - explicit)
    for q in coords:
        for vi, e in zip(v, embedding):
            assert vanishes(vi.diff(q.diff(t)) - e.diff(q))  # (2.1.8)
            assert vanishes(e.diff(q).diff(t) - vi.diff(q))  # d/dt dx/dq = dv/dq
        # (2.1.6): product rule
        xdd = [e.diff(t, 2) for e in embedding]
        lhs = dot(xdd, [e.diff(q) for e in embedding])
        rhs = dot(v, [e.diff(q) for e in embedding]).diff(t) - dot(v, [e.diff(q).diff(t) for e in embedding])
        assert vanishes(lhs - rhs)
        # the kinetic term: m x'' . dx/dq = d/dt dT/dq' - dT/dq with T = m v.v / 2 (the square!)
        T = m / 2 * dot(v, v)
        assert vanishes(m * lhs - (T.diff(q.diff(t)).diff(t) - T.diff(q)))
        # T = (1/2) m sum v (no square) fails the same identity
        T_wrong = m / 2 * sum(v)
        wrong = m * lhs - (T_wrong.diff(q.diff(t)).diff(t) - T_wrong.diff(q))
        point = {q.diff(t, 2): 0.5 for q in coords} | {q.diff(t): 0.7 for q in coords}
        numbers = {q: 0.3 + 0.1 * i for i, q in enumerate(coords)} | {m: 1, ell: 1, R: 1, omega: 2, t: 0.4}
        assert abs(float(wrong.subs(point).subs(numbers))) > 1e-3  # refuted at one point


def test_lagrange_equations_from_newton_projection():
    # (2.1.4) -> (2.1.9) -> (2.1.11): the projected Newton equation is Lagrange's equation of L = T - V
    L = pendulum_lagrangian()
    V = m * g * SPHERE[2]
    el = euler_lagrange_equations(L, [theta, phi], t)
    for q, e in zip((theta, phi), el):
        projected = dot([m * x.diff(t, 2) for x in SPHERE], [x.diff(q) for x in SPHERE]) - dot(
            [0, 0, -m * g], [x.diff(q) for x in SPHERE]
        )
        assert vanishes(projected - e)
        assert V.diff(q.diff(t)) == 0


def test_euler_lagrange_equations_oscillator_sign():
    x = sp.Function("x")(t)
    k = sp.Symbol("k", positive=True)
    (eq,) = euler_lagrange_equations(m * x.diff(t) ** 2 / 2 - k * x**2 / 2, [x], t)
    assert vanishes(eq - (m * x.diff(t, 2) + k * x))


def test_spherical_pendulum_accelerations():
    acc = solve_accelerations(pendulum_lagrangian(), [theta, phi], t)
    th_dd = sp.sin(theta) * sp.cos(theta) * phi.diff(t) ** 2 - g / ell * sp.sin(theta)
    ph_dd = -2 * sp.cos(theta) / sp.sin(theta) * theta.diff(t) * phi.diff(t)
    assert vanishes(acc[0] - th_dd)
    assert vanishes(acc[1] - ph_dd)


def test_first_order_system_matches_accelerations():
    rhs = first_order_system(pendulum_lagrangian(), [theta, phi], t, {m: 1.0, g: 9.81, ell: 2.0})
    y = np.array([0.7, 0.2, 0.3, 1.1])
    expected_th = np.sin(0.7) * np.cos(0.7) * 1.1**2 - 9.81 / 2.0 * np.sin(0.7)
    expected_ph = -2 * np.cos(0.7) / np.sin(0.7) * 0.3 * 1.1
    np.testing.assert_allclose(rhs(0.0, y), [0.3, 1.1, expected_th, expected_ph], rtol=1e-13)


def test_harmonic_oscillator_against_exact_solution():
    x = sp.Function("x")(t)
    grid = np.linspace(0.0, 10.0, 101)
    sol = solve_lagrange(x.diff(t) ** 2 / 2 - 4 * x**2 / 2, [x], t, [1.0], [0.0], grid)
    np.testing.assert_allclose(sol.q[:, 0], np.cos(2 * grid), atol=1e-10)
    np.testing.assert_allclose(sol.qddot[:, 0], -4 * np.cos(2 * grid), atol=1e-9)


def test_numeric_lagrangian_derivatives():
    x = sp.Function("x")(t)
    nl = NumericLagrangian(x.diff(t) ** 2 * x + sp.sin(t) * x, [x], t)
    q, v, s = np.array([[1.5]]), np.array([[0.5]]), np.array([0.3])
    assert np.allclose(nl.value(q, v, s), 0.25 * 1.5 + np.sin(0.3) * 1.5)
    assert np.allclose(nl.dq(q, v, s), 0.25 + np.sin(0.3))
    assert np.allclose(nl.dv(q, v, s), 2 * 0.5 * 1.5)
    assert np.allclose(nl.hessian(q, v, s)[0], [[0.0, 1.0], [1.0, 3.0]])


# ----------------------------------------------------------------- two ways to the same motion


PARAMS = {m: 1.3, g: 9.81, ell: 0.8}


@pytest.fixture(scope="module")
def two_solutions():
    grid = np.linspace(0.0, 5.0, 501)
    sol = solve_lagrange(pendulum_lagrangian(), [theta, phi], t, [1.0, 0.0], [0.0, 2.5], grid, PARAMS)
    x, v, a = embed_trajectory(SPHERE, [theta, phi], t, sol, PARAMS)
    newton = newton_with_multiplier(
        1.3, m * g * Z, X**2 + Y**2 + Z**2 - ell**2, [X, Y, Z], t, x[0], v[0], grid, PARAMS
    )
    return sol, x, v, newton


def test_newton_and_lagrange_agree(two_solutions):
    _, x, v, newton = two_solutions
    assert np.max(np.abs(newton.x - x)) < 1e-8
    assert np.max(np.abs(newton.v - v)) < 1e-7
    assert np.max(np.abs(newton.constraint_value)) < 1e-9


def test_constraint_force_recovered_and_radial(two_solutions):
    sol, x, v, newton = two_solutions
    N = constraint_force_from_lagrange(1.3, m * g * Z, [X, Y, Z], SPHERE, [theta, phi], t, sol, PARAMS)
    # independent formula: radial component -m v^2/l + m g z / l, no tangential component
    r_hat = x / 0.8
    radial = -1.3 * np.sum(v**2, axis=1) / 0.8 + 1.3 * 9.81 * x[:, 2] / 0.8
    np.testing.assert_allclose(np.sum(N * r_hat, axis=1), radial, atol=1e-7)
    np.testing.assert_allclose(N - (np.sum(N * r_hat, axis=1))[:, None] * r_hat, 0.0, atol=1e-7)
    np.testing.assert_allclose(newton.constraint_force, N, atol=1e-7)


def test_baumgarte_stabilization_keeps_particle_on_surface():
    grid = np.linspace(0.0, 20.0, 201)
    loose = dict(rtol=1e-6, atol=1e-8)
    args = (
        1.0,
        m * g * Z,
        X**2 + Y**2 + Z**2 - ell**2,
        [X, Y, Z],
        t,
        [0.8, 0.0, 0.0],
        [0.0, 1.0, 0.5],
        grid,
        PARAMS,
    )
    plain = newton_with_multiplier(*args, **loose)
    stabilized = newton_with_multiplier(*args, stabilization=5.0, **loose)
    assert np.max(np.abs(stabilized.constraint_value)) < np.max(np.abs(plain.constraint_value))


def test_evaluate_energy_is_conserved_on_pendulum(two_solutions):
    sol = two_solutions[0]
    L = pendulum_lagrangian()
    E = sum(q.diff(t) * L.diff(q.diff(t)) for q in (theta, phi)) - L
    values = evaluate_on_trajectory(E, [theta, phi], t, sol, PARAMS)
    assert np.max(np.abs(values - values[0])) < 1e-9 * abs(values[0])


# ----------------------------------------------------------------- semantic errors
# Bad values of each argument are the battery's (tests/unit/test_bad_input.py); here the
# physics: a Lagrangian without the velocity leaves the accelerations undetermined.


def test_a_lagrangian_without_the_velocity_is_singular():
    x = sp.Function("x")(t)
    with pytest.raises(ValueError, match="singular"):
        solve_accelerations(-(x**2), [x], t)
