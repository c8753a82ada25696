"""Tests of thandle.top: Euler angles, the free body's Lagrangian and the heavy symmetric top.

Every physical statement is checked against something independent: sympy's
Euler-Lagrange equations against Euler's equations, the numerical motion against its
conservation laws and against the roots of the cubic, the free symmetric top against
:mod:`thandle.euler` (exact solution and quaternion integrator).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from identities import vanishes
from scipy.spatial.transform import Rotation
from sympy.calculus.euler import euler_equations

from thandle.euler import orientation, torque_free_exact
from thandle.top import (
    POLE_MARGIN,
    body_angular_velocity,
    euler_angle_lagrangian,
    heavy_top_energy,
    heavy_top_rhs,
    nutation_bounds,
    nutation_period,
    solve_heavy_top,
)

t = sp.Symbol("t")
ANGLES = [sp.Function(n)(t) for n in ("phi", "theta", "psi")]
Q = sp.symbols("phi theta psi", real=True)
QD = sp.symbols("phidot thetadot psidot", real=True)
QDD = sp.symbols("phiddot thetaddot psiddot", real=True)


def as_symbols(expr):
    """Replace phi(t), its derivatives, ... by plain symbols (second derivatives first)."""
    replace = {}
    for f, b, c in zip(ANGLES, QD, QDD):
        replace[f.diff(t, 2)] = c
        replace[f.diff(t)] = b
    expr = sp.sympify(expr).subs(replace)
    return expr.subs(dict(zip(ANGLES, Q)))


def reduce_trig(expr):
    """Canonical form of a polynomial in sines and cosines of the angles.

    sin^n -> sin^(n%2) (1 - cos^2)^(n//2); the form is 0 exactly when the polynomial vanishes identically.
    """
    expr = sp.expand(expr)
    for a in Q:
        expr = expr.replace(
            lambda e, a=a: e.is_Pow and e.base == sp.sin(a) and e.exp.is_Integer and e.exp >= 2,
            lambda e, a=a: sp.sin(a) ** (e.exp % 2) * (1 - sp.cos(a) ** 2) ** (e.exp // 2),
        )
    return sp.expand(expr)


def test_reduce_trig_can_fail():
    assert reduce_trig(sp.sin(Q[1]) ** 3 + sp.sin(Q[1]) * sp.cos(Q[1]) ** 2 - sp.sin(Q[1])) == 0
    assert reduce_trig(sp.sin(Q[1]) ** 2 - sp.cos(Q[1]) ** 2) != 0


def rotation_matrix(phi, theta, psi):
    c, s = sp.cos, sp.sin
    Rz = lambda a: sp.Matrix([[c(a), -s(a), 0], [s(a), c(a), 0], [0, 0, 1]])  # noqa: E731
    Rx = lambda a: sp.Matrix([[1, 0, 0], [0, c(a), -s(a)], [0, s(a), c(a)]])  # noqa: E731
    return Rz(phi) * Rx(theta) * Rz(psi)


# ----------------------------------------------------------------------- Euler angles


def test_body_angular_velocity_is_the_axial_vector_of_R_transpose_R_dot():
    R = rotation_matrix(*Q)
    Rdot = sum((R.diff(q) * qd for q, qd in zip(Q, QD)), sp.zeros(3, 3))  # chain rule
    W = (R.T * Rdot).applyfunc(reduce_trig)  # skew: body components of omega
    assert W + W.T == sp.zeros(3, 3)
    from_R = [W[2, 1], W[0, 2], W[1, 0]]
    package = body_angular_velocity(*Q, *QD)
    phi, theta, psi = Q
    pd, td, sd = QD
    textbook = [
        pd * sp.sin(theta) * sp.sin(psi) + td * sp.cos(psi),
        pd * sp.sin(theta) * sp.cos(psi) - td * sp.sin(psi),
        pd * sp.cos(theta) + sd,
    ]
    for a, b, c in zip(from_R, package, textbook):
        assert reduce_trig(a - c) == 0
        assert sp.simplify(b - c) == 0


def test_body_angular_velocity_numbers_match_scipy_rotation():
    rng = np.random.default_rng(1)
    angles = rng.uniform(0.2, 2.5, size=(5, 3))
    rates = rng.normal(size=(5, 3))
    w = body_angular_velocity(*angles.T, *rates.T)
    assert w.shape == (5, 3)
    h = 1e-6
    for a, r, wi in zip(angles, rates, w):
        R0 = Rotation.from_euler("ZXZ", a - h * r).as_matrix()
        R1 = Rotation.from_euler("ZXZ", a + h * r).as_matrix()
        W = Rotation.from_euler("ZXZ", a).as_matrix().T @ (R1 - R0) / (2 * h)
        assert np.allclose([W[2, 1], W[0, 2], W[1, 0]], wi, atol=1e-8)


def test_euler_lagrange_equations_are_eulers_equations():
    """EL = -(d omega / d qdot)^T (I omega' - (I omega) x omega), and det(d omega/d qdot) = -sin theta."""
    I1, I2, I3 = sp.symbols("I1 I2 I3", positive=True)
    L = euler_angle_lagrangian(I1, I2, I3)
    EL = sp.Matrix([as_symbols(eq.lhs) for eq in euler_equations(L, ANGLES, t)])
    w = sp.Matrix(body_angular_velocity(*Q, *QD))
    J = w.jacobian(QD)
    wdot = J * sp.Matrix(QDD) + w.jacobian(Q) * sp.Matrix(QD)
    I = sp.diag(I1, I2, I3)
    euler_residual = I * wdot - (I * w).cross(w)  # zero <=> I1 w1' = (I2 - I3) w2 w3, ...
    assert vanishes(euler_residual[0] - (I1 * wdot[0] - (I2 - I3) * w[1] * w[2]))
    assert [vanishes(e) for e in EL + J.T * euler_residual] == [True, True, True]
    assert vanishes(J.det() + sp.sin(Q[1]))  # invertible away from theta = 0, pi: equivalent


def test_euler_lagrange_solved_for_accelerations_gives_eulers_equations_symmetric_top():
    """Solve EL for the angle accelerations, put them into omega' and compare with Euler's equations."""
    I1, I3 = sp.symbols("I1 I3", positive=True)
    L = euler_angle_lagrangian(I1, I1, I3)
    EL = [as_symbols(eq.lhs) for eq in euler_equations(L, ANGLES, t)]
    solution = sp.solve(EL, QDD, dict=True)
    assert len(solution) == 1
    w = sp.Matrix(body_angular_velocity(*Q, *QD))
    wdot = (w.jacobian(QD) * sp.Matrix(QDD) + w.jacobian(Q) * sp.Matrix(QD)).subs(solution[0])
    euler = [(I1 - I3) * w[1] * w[2] / I1, (I3 - I1) * w[2] * w[0] / I1, 0]
    assert [vanishes(a - b) for a, b in zip(wdot, euler)] == [True, True, True]


def mechanics_body(I1, I2, I3):
    """A sympy.physics.mechanics RigidBody with moments I1, I2, I3 about a fixed point, its
    frame B oriented in N by the Z-X-Z angles (q1, q2, q3): (body, N, B, angles)."""
    from sympy.physics import mechanics as me

    angles = me.dynamicsymbols("q1 q2 q3")
    N, B = me.ReferenceFrame("N"), me.ReferenceFrame("B")
    B.orient_body_fixed(N, angles, "ZXZ")
    fixed = me.Point("fixed")
    fixed.set_vel(N, 0)
    return me.RigidBody("body", fixed, B, 1, (me.inertia(B, I1, I2, I3), fixed)), N, B, angles


def test_lagrangian_matches_sympy_physics_mechanics():
    """The kinetic energy of a RigidBody oriented with orient_body_fixed(..., 'ZXZ')."""
    from sympy.physics import mechanics as me

    I1, I2, I3 = sp.symbols("I1 I2 I3", positive=True)
    body, N, _, (q1, q2, q3) = mechanics_body(I1, I2, I3)
    T_mech = body.kinetic_energy(N)
    T_ours = (
        euler_angle_lagrangian(I1, I2, I3)
        .subs({a.diff(t): b.diff(me.dynamicsymbols._t) for a, b in zip(ANGLES, (q1, q2, q3))})
        .subs(dict(zip(ANGLES, (q1, q2, q3))))
    )
    assert sp.simplify(T_mech - T_ours) == 0


def test_heavy_top_rhs_is_the_euler_lagrange_system():
    I1, I3, mgl = 1.3, 0.7, 2.1
    L = euler_angle_lagrangian(I1, I1, I3) - sp.nsimplify(mgl) * sp.cos(ANGLES[1])
    EL = [as_symbols(eq.lhs) for eq in euler_equations(L, ANGLES, t)]
    state = [0.3, 0.9, -0.4, 1.1, -0.6, 7.0]
    accelerations = heavy_top_rhs(0.0, state, I1, I3, mgl)[3:]
    values = dict(zip(Q + QD + QDD, list(state) + list(accelerations)))
    assert max(abs(float(e.subs(values))) for e in EL) < 1e-12


# ------------------------------------------------------------------- the heavy top

TOP = dict(I1=1.0, I3=0.6, mgl=1.0, theta0=0.8, phidot0=0.5, psidot0=8.0, thetadot0=0.3)


def momenta(I1, I3, theta, phidot, psidot):
    p_psi = I3 * (psidot + phidot * np.cos(theta))
    return I1 * phidot * np.sin(theta) ** 2 + p_psi * np.cos(theta), p_psi


@pytest.fixture(scope="module")
def long_run():
    period = nutation_period(**TOP)
    times = np.linspace(0.0, 100 * period, 100 * 400 + 1)
    return period, times, solve_heavy_top(**TOP, t=times, rates=True)


def test_conservation_over_a_hundred_nutation_periods(long_run):
    _, times, y = long_run
    phi, theta, psi, phidot, thetadot, psidot = y.T
    I1, I3, mgl = TOP["I1"], TOP["I3"], TOP["mgl"]
    E = heavy_top_energy(I1, I3, mgl, theta, phidot, thetadot, psidot)
    p_phi, p_psi = momenta(I1, I3, theta, phidot, psidot)
    for q in (E, p_phi, p_psi):
        assert np.max(np.abs(q / q[0] - 1.0)) < 1e-9
    E0 = heavy_top_energy(I1, I3, mgl, TOP["theta0"], TOP["phidot0"], TOP["thetadot0"], TOP["psidot0"])
    assert abs(E[0] - E0) < 1e-14 * abs(E0)


def test_rates_are_the_derivatives_of_the_angles(long_run):
    """The returned rates are not just formulas: they are the time derivatives of the angles."""
    _, times, y = long_run
    dt = times[1] - times[0]
    central = (y[2:, :3] - y[:-2, :3]) / (2 * dt)
    scale = np.max(np.abs(y[:, 3:]), axis=0)
    assert np.all(np.max(np.abs(central - y[1:-1, 3:]), axis=0) < 1e-4 * scale)


def test_theta_stays_within_the_bounds_and_reaches_both(long_run):
    period, times, y = long_run
    low, high = nutation_bounds(**TOP)
    theta = y[:, 1]
    assert low < TOP["theta0"] < high
    assert theta.min() >= low - 1e-9 and theta.max() <= high + 1e-9
    assert abs(theta.min() - low) < 1e-6 and abs(theta.max() - high) < 1e-6
    # the last period too, so the motion keeps reaching them
    last = times > 99 * period
    assert abs(theta[last].min() - low) < 1e-6 and abs(theta[last].max() - high) < 1e-6


def test_nutation_period_is_the_period_of_theta(long_run):
    period, times, _ = long_run
    y = solve_heavy_top(**TOP, t=[0.0, period, 2 * period], rates=True)
    assert np.allclose(y[1:, 1], y[0, 1], atol=1e-10) and np.allclose(y[1:, 4], y[0, 4], atol=1e-9)


def test_bounds_are_roots_of_the_cubic():
    low, high = nutation_bounds(**TOP)
    I1, I3, mgl, theta0, pd, sd, td = (
        TOP[k] for k in ("I1", "I3", "mgl", "theta0", "phidot0", "psidot0", "thetadot0")
    )
    p_phi, p_psi = momenta(I1, I3, theta0, pd, sd)
    E = heavy_top_energy(I1, I3, mgl, theta0, pd, td, sd) - p_psi**2 / (2 * I3)
    u = sp.Symbol("u")
    f = (1 - u**2) * (2 * sp.Float(E) / I1 - 2 * mgl * u / I1) - (
        sp.Float(p_phi) / I1 - sp.Float(p_psi) * u / I1
    ) ** 2
    roots = sorted(float(sp.re(r)) for r in sp.Poly(f, u).nroots(n=30) if abs(sp.im(r)) < 1e-20)
    assert np.allclose([math.cos(high), math.cos(low)], roots[:2], rtol=0, atol=1e-13)
    assert roots[2] > 1


def test_steady_precession_has_equal_bounds_and_slow_and_fast_rates():
    """Steady precession at theta0: I1 phidot^2 cos - I3 w3 phidot + mgl = 0 (two roots)."""
    I1, I3, mgl, theta0, w3 = 1.0, 0.6, 1.0, 0.8, 8.0
    disc = (I3 * w3) ** 2 - 4 * I1 * mgl * math.cos(theta0)
    for phidot in (
        (I3 * w3 - math.sqrt(disc)) / (2 * I1 * math.cos(theta0)),
        (I3 * w3 + math.sqrt(disc)) / (2 * I1 * math.cos(theta0)),
    ):
        psidot = w3 - phidot * math.cos(theta0)
        low, high = nutation_bounds(I1, I3, mgl, theta0, phidot, psidot)
        assert low == high == theta0
        y = solve_heavy_top(I1, I3, mgl, theta0, phidot, psidot, 0.0, np.linspace(0, 5, 11))
        assert np.max(np.abs(y[:, 1] - theta0)) < 1e-7
        assert np.allclose(y[:, 0], phidot * np.linspace(0, 5, 11), rtol=1e-7)


def test_sleeping_top_threshold_found_by_simulation():
    """Bisection on w3 for a top started 1e-3 rad from vertical: within 1 % of w3^2 = 4 I1 mgl / I3^2."""
    I1, I3, mgl, theta0 = 1.0, 0.5, 1.0, 1e-3
    formula = math.sqrt(4 * I1 * mgl / I3**2)
    times = np.linspace(0.0, 150.0, 3001)

    def falls(w3):
        theta = solve_heavy_top(I1, I3, mgl, theta0, 0.0, w3, 0.0, times)[:, 1]
        return theta.max() > 0.1

    low, high = 0.8 * formula, 1.2 * formula
    assert falls(low) and not falls(high)
    while high - low > 1e-3 * formula:
        middle = 0.5 * (low + high)
        low, high = (middle, high) if falls(middle) else (low, middle)
    assert abs(0.5 * (low + high) / formula - 1.0) < 0.01


# --------------------------------------------------------------- the free symmetric top


def free_top(I1=1.0, I3=1.7, theta0=0.6, w3=2.0):
    J = I3 * w3 / math.cos(theta0)  # |J|, with J along the space z axis
    phidot, psidot = J / I1, w3 - J * math.cos(theta0) / I1
    return I1, I3, theta0, w3, J, phidot, psidot


def test_free_symmetric_top_rates_from_the_lagrangian():
    I1, I3, theta0, w3, J, phidot, psidot = free_top()
    # from p_phi = |J| and p_psi = I3 w3 = |J| cos(theta) of the Lagrangian
    assert abs(phidot - J / I1) < 1e-15
    assert abs(-psidot - (I3 - I1) * w3 / I1) < 1e-14
    times = np.linspace(0.0, 10.0, 201)
    y = solve_heavy_top(I1, I3, 0.0, theta0, phidot, psidot, 0.0, times, rates=True)
    assert np.max(np.abs(y[:, 1] - theta0)) < 1e-12
    assert np.allclose(y[:, 3], phidot, rtol=1e-12) and np.allclose(y[:, 5], psidot, rtol=1e-12)


def test_free_symmetric_top_agrees_with_thandle_euler():
    """Body omega and attitude from the Lagrangian equal torque_free_exact and orientation to 1e-10."""
    I1, I3, theta0, w3, J, phidot, psidot = free_top()
    times = np.linspace(0.0, 10.0, 201)
    y = solve_heavy_top(I1, I3, 0.0, theta0, phidot, psidot, 0.0, times, rates=True)
    w_lagrange = body_angular_velocity(*y.T)
    moments = [I1, I1, I3]
    w0 = w_lagrange[0]
    w_exact = torque_free_exact(moments, w0, times)
    assert np.max(np.abs(w_lagrange - w_exact)) < 1e-10 * np.linalg.norm(w0)
    # body-frame precession rate of (w1, w2): slope of its angle
    angle = np.unwrap(np.arctan2(w_exact[:, 1], w_exact[:, 0]))
    body_rate = np.polyfit(times, angle, 1)[0]
    assert abs(body_rate - (I3 - I1) * w3 / I1) < 1e-10 * abs(body_rate)
    # space frame: orientation() starts at R = 1, our space frame at R = Rx(theta0)
    R, _ = orientation(moments, w0, times)
    R_lagrange = Rotation.from_euler("ZXZ", y[:, :3])
    R_euler = Rotation.from_euler("X", theta0) * R
    assert np.max(np.abs(R_lagrange.as_matrix() - R_euler.as_matrix())) < 1e-10
    axis = R_euler.apply([0.0, 0.0, 1.0])  # figure axis in space: precesses about J = |J| e_z
    space_rate = np.polyfit(times, np.unwrap(np.arctan2(axis[:, 1], axis[:, 0])), 1)[0]
    assert abs(space_rate - J / I1) < 1e-10 * (J / I1)


def test_noether_space_components_of_J_conserved_along_exact_motion():
    """J_space = R I omega: each component is p_phi of the Euler angles about that space axis."""
    moments = np.array([1.0, 2.0, 3.0])
    w0 = np.array([0.4, 1.0, -0.3])
    times = np.linspace(0.0, 12.0, 121)
    R, w = orientation(moments, w0, times)
    assert np.allclose(w, torque_free_exact(moments, w0, times), atol=1e-10)
    L = euler_angle_lagrangian(*moments)
    p_phi = sp.lambdify(Q + QD, as_symbols(L.diff(ANGLES[0].diff(t))))
    R0 = Rotation.from_euler("ZXZ", [0.3, 1.0, 0.5])  # the space frame: any fixed frame
    R = R0 * R
    J0 = R0.apply(moments * w0)  # space components of J
    for n, Qn in (
        (2, Rotation.identity()),
        (0, Rotation.from_euler("Y", -np.pi / 2)),
        (1, Rotation.from_euler("X", np.pi / 2)),
    ):
        assert np.allclose(Qn.apply(np.eye(3)[n]), [0, 0, 1], atol=1e-15)  # Qn takes axis n to z
        phi, theta, psi = (Qn * R).as_euler("ZXZ").T
        assert np.min(np.sin(theta)) > 0.02  # away from gimbal lock
        thetadot = w[:, 0] * np.cos(psi) - w[:, 1] * np.sin(psi)
        phidot = (w[:, 0] * np.sin(psi) + w[:, 1] * np.cos(psi)) / np.sin(theta)
        psidot = w[:, 2] - phidot * np.cos(theta)
        charge = p_phi(phi, theta, psi, phidot, thetadot, psidot)
        assert np.max(np.abs(charge - J0[n])) < 1e-9 * np.linalg.norm(J0)


# ------------------------------------------------------------------------- semantic errors
# Bad values of each argument are the battery's (tests/unit/test_bad_input.py); here the
# physics: a start at a pole, a motion through it (gimbal lock), an impossible body.


@pytest.mark.parametrize("theta0", [0.0, math.pi, -0.1, 4.0])
def test_start_at_a_pole_is_refused(theta0):
    with pytest.raises(ValueError, match="theta0"):
        solve_heavy_top(1.0, 0.5, 1.0, theta0, 0.0, 5.0, 0.0, [0.0, 1.0])


def test_motion_through_the_pole_is_refused_with_gimbal_lock_message():
    # a top with no spin released at theta0: p_phi = p_psi = 0, it swings through theta = pi
    with pytest.raises(ValueError, match="gimbal lock"):
        solve_heavy_top(1.0, 0.5, 1.0, 0.3, 0.0, 0.0, 0.0, [0.0, 1.0])


def test_a_symmetric_top_must_satisfy_the_triangle_inequality():
    # I3 <= I1 + I2 = 2 I1 for a real body
    with pytest.raises(ValueError, match="I3"):
        nutation_bounds(1.0, 2.5, 1.0, 0.5, 0.0, 5.0)
    assert POLE_MARGIN < 1e-3


def test_heavy_top_rhs_matches_sympy_physics_mechanics_lagranges_method():
    """The heavy top from RigidBody, gravity and LagrangesMethod gives the same accelerations."""
    from sympy.physics import mechanics as me

    I1v, I3v, mglv = 1.3, 0.7, 2.1
    top, N, B, (q1, q2, q3) = mechanics_body(I1v, I1v, I3v)  # fixed at the tip
    top.potential_energy = mglv * B.z.dot(N.z)  # m g l cos(theta): the centre of mass at height l cos(theta)
    lagrangian = me.Lagrangian(N, top)
    method = me.LagrangesMethod(lagrangian, [q1, q2, q3])
    method.form_lagranges_equations()
    state = [0.3, 0.9, -0.4, 1.1, -0.6, 7.0]
    q_and_u = [q1, q2, q3, q1.diff(), q2.diff(), q3.diff()]
    values = dict(zip(q_and_u, state))
    accelerations = method.mass_matrix.subs(values).evalf().LUsolve(method.forcing.subs(values).evalf())
    assert np.allclose(
        [float(a) for a in accelerations], heavy_top_rhs(0.0, state, I1v, I3v, mglv)[3:], atol=1e-12
    )
