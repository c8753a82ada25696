"""Tests of thandle.poinsot: Montgomery's phase, the herpolhode, the closed-form attitude, the twist.

The reference motion is an orientation integrated here, independently of the package:
Euler's equations and the quaternion kinematics dq/dt = q (x) (0, omega) / 2 (scalar
first), by Hairer's DOP853 at rtol 1e-12, atol 1e-14.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import ode
from scipy.spatial.transform import Rotation

from thandle import THandle
from thandle.euler import orientation, polhode_period, torque_free_exact
from thandle.poinsot import (
    herpolhode,
    invariable_plane,
    montgomery_phase,
    orientation_exact,
    solid_angle,
    twist_angle,
)

TWO_PI = 2.0 * math.pi


def integrate_attitude(I, omega0, t, rtol=1e-12, atol=1e-14):
    """Body -> space rotations at the times t (R(0) = identity) and body omega, by DOP853.

    Hairer's Fortran DOP853 through scipy's ``ode``, not the ``solve_ivp`` that the package
    uses: an independent implementation of the method, whose steps are not Python's (the
    integrations near equal moments take tens of thousands of them). The right-hand side
    works on Python floats, whose arithmetic costs several times less than numpy scalars'."""
    i1, i2, i3 = (float(m) for m in I)
    k1, k2, k3 = (i2 - i3) / i1, (i3 - i1) / i2, (i1 - i2) / i3

    def rhs(_time, y):
        w1, w2, w3, s, x, yq, z = y.tolist()
        return [
            k1 * w2 * w3,
            k2 * w3 * w1,
            k3 * w1 * w2,
            # q (x) (0, w) / 2 with q = (s, x, y, z)
            0.5 * -(x * w1 + yq * w2 + z * w3),
            0.5 * (s * w1 + yq * w3 - z * w2),
            0.5 * (s * w2 + z * w1 - x * w3),
            0.5 * (s * w3 + x * w2 - yq * w1),
        ]

    solver = ode(rhs).set_integrator("dop853", rtol=rtol, atol=atol, nsteps=10**7)
    solver.set_initial_value(np.concatenate([omega0, [1.0, 0.0, 0.0, 0.0]]), 0.0)
    y = []
    for time in t:
        y.append(solver.y.copy() if time == solver.t else solver.integrate(time).copy())
        assert solver.successful(), solver.get_return_code()
    y = np.array(y)
    q = y[:, 3:] / np.linalg.norm(y[:, 3:], axis=1, keepdims=True)
    return Rotation.from_quat(q[:, [1, 2, 3, 0]]), y[:, :3]


def rotation_angle_about(rotation, axis):
    """The right-handed angle in [0, 2 pi) of a rotation about a unit axis it fixes."""
    rotvec = rotation.as_rotvec()
    assert np.linalg.norm(np.cross(rotvec, axis)) < 1e-8  # it is a rotation about the axis
    return (float(rotvec @ axis)) % TWO_PI


def angle_gap(a, b):
    """Distance of two angles on the circle."""
    d = (a - b) % TWO_PI
    return min(d, TWO_PI - d)


def invariants(I, w0):
    I, w0 = np.asarray(I, float), np.asarray(w0, float)
    return 0.5 * float(np.sum(I * w0**2)), float(np.linalg.norm(I * w0))


def random_cases(seed=7, per_ordering=2):
    """Bodies with each of the 6 orderings of the moments, in both regimes, clear of the separatrix."""
    rng = np.random.default_rng(seed)
    cases = []
    for permutation in itertools.permutations(range(3)):
        for regime in (+1, -1):  # +1: |J|^2 > 2 T I_mid (T below the separatrix energy at this |J|)
            found = 0
            while found < per_ordering:
                moments = np.sort(rng.uniform(1.0, 4.0, 3))
                if moments[0] + moments[1] <= moments[2] or np.min(np.diff(moments)) < 0.2:
                    continue
                w = rng.normal(size=3)
                T, J = invariants(moments, w)
                d = (J**2 - 2 * T * moments[1]) / (2 * T * (moments[2] - moments[0]))
                if regime * d < 0.1 or abs(d) > 0.9:
                    continue
                cases.append((moments[list(permutation)], w[list(permutation)], regime))
                found += 1
    return cases


CASES = random_cases()


def test_cases_cover_both_regimes_and_all_orderings():
    orders = {(tuple(np.argsort(I)), regime) for I, _, regime in CASES}
    assert len(orders) == 12


@pytest.mark.parametrize("I, w0, regime", CASES)
def test_montgomery_phase_equals_integrated_rotation(I, w0, regime):
    """R(P) from the independent integration is a rotation about J-hat by montgomery_phase, to 1e-8 rad."""
    P = polhode_period(I, w0)
    R, _ = integrate_attitude(I, w0, np.array([0.0, P]))
    T, J = invariants(I, w0)
    measured = rotation_angle_about(R[-1], I * w0 / J)
    assert angle_gap(montgomery_phase(I, w0), measured) < 1e-8
    # Montgomery's formula, both sides: the measured angle and 2 T P / |J| - Omega
    formula = (2 * T * P / J - solid_angle(I, w0)) % TWO_PI
    assert angle_gap(formula, measured) < 1e-8


@pytest.mark.parametrize("I, w0, regime", CASES[::3])
def test_closed_form_orientation_matches_integration(I, w0, regime):
    P = polhode_period(I, w0)
    t = np.linspace(0.0, 2.5 * P, 9)
    R_num, _ = integrate_attitude(I, w0, t)
    R_exact = orientation_exact(I, w0, t)
    assert np.max((R_exact.inv() * R_num).magnitude()) < 1e-8


@pytest.mark.parametrize("tip", [1e-2, 1e-5, 1e-9])
def test_closed_form_attitude_near_the_separatrix(tip):
    """Close to the separatrix (m -> 1) Carlson's incomplete Pi in orientation_exact and mpmath's
    complete Pi in montgomery_phase still agree, and the attitude matches the integration.

    Near the saddle one long integration loses accuracy (its omega drifts by ~1e-7 rad/s over
    a period at a 1e-5 tip: errors grow like exp(lam t) there), so the attitude is compared
    piece by piece: each piece integrated afresh from the exact omega at its start."""
    I = THandle(1.0, 3.0, 1.0, 4.0).principal_moments()
    w0 = np.array([tip, 1.0, 0.0])
    P = polhode_period(I, w0)
    R = orientation_exact(I, w0, [0.0, P])
    assert (
        angle_gap(rotation_angle_about(R[-1], I * w0 / np.linalg.norm(I * w0)), montgomery_phase(I, w0))
        < 1e-10
    )
    if tip >= 1e-5:
        t = np.linspace(0.0, P, 7)
        R_exact, w_exact = orientation_exact(I, w0, t), torque_free_exact(I, w0, t)
        for k in range(t.size - 1):
            local, _ = integrate_attitude(I, w_exact[k], np.array([0.0, t[k + 1] - t[k]]))
            assert ((R_exact[k] * local[-1]).inv() * R_exact[k + 1]).magnitude() < 1e-9


def test_many_times_at_once():
    t = np.linspace(-50.0, 400.0, 9001)  # many times at once, negative times too
    h = herpolhode([1.0, 2.0, 3.0], [0.2, 1.0, 0.6], t)
    assert h.shape == (9001, 2) and np.all(np.isfinite(h))
    single = herpolhode([1.0, 2.0, 3.0], [0.2, 1.0, 0.6], t[[0, 4500, 9000]])
    assert np.max(np.abs(single - h[[0, 4500, 9000]])) < 1e-12


def test_solid_angle_of_a_symmetric_body_is_a_cap():
    """J-hat on a circle of half-angle beta about the symmetry axis: |Omega| = 2 pi (1 - cos beta)."""
    I, w0 = [1.0, 1.0, 1.5], [0.6, 0.8, 2.0]
    beta = math.atan2(1.0, 1.5 * 2.0)
    assert abs(abs(solid_angle(I, w0)) - TWO_PI * (1 - math.cos(beta))) < 1e-12


def test_solid_angle_sign_follows_the_direction_of_travel():
    """-omega0 gives the point reflection of the curve (about the opposite axis) run in time-reversed
    order; (w1, w2, -w3) its mirror image in the x1-x2 plane, run backwards too. A reflection and a
    reversal of the direction of travel each flip the sign of Omega, so both keep it."""
    I, w0 = [1.0, 2.0, 3.0], np.array([0.4, 1.0, 0.5])
    omega = solid_angle(I, w0)
    assert abs(solid_angle(I, -w0) - omega) < 1e-12
    assert abs(solid_angle(I, w0 * [1, 1, -1]) - omega) < 1e-12
    assert 0.0 < abs(omega) < TWO_PI


def crossing_radii(I, T, J):
    """sqrt(|omega|^2 - (2T/J)^2) where the polhode crosses its two principal planes, from
    I_a w_a^2 + I_b w_b^2 = 2T and I_a^2 w_a^2 + I_b^2 w_b^2 = J^2 (the third component zero)."""
    order = np.argsort(I)
    small, mid, large = (I[k] for k in order)
    r = large if J**2 > 2 * T * mid else small  # the encircled axis
    radii = []
    for other in (small if r == large else large, mid):  # zero the component along 'other'
        a, b = [x for x in (small, mid, large) if x != other]
        wa2 = (J**2 - 2 * T * b) / (a * (a - b))
        wb2 = (J**2 - 2 * T * a) / (b * (b - a))
        if wa2 >= 0 and wb2 >= 0:
            radii.append(math.sqrt(wa2 + wb2 - (2 * T / J) ** 2))
    return min(radii), max(radii)


@pytest.mark.parametrize("I, w0, regime", CASES[::2])
def test_herpolhode_stays_in_its_annulus(I, w0, regime):
    T, J = invariants(I, w0)
    t = np.linspace(0.0, 4 * polhode_period(I, w0), 1500)
    radius = np.hypot(*herpolhode(I, w0, t).T)
    low, high = crossing_radii(I, T, J)
    assert np.all(radius >= low - 1e-10) and np.all(radius <= high + 1e-10)
    assert radius.min() < low + 1e-3 * (high - low) and radius.max() > high - 1e-3 * (high - low)


@pytest.mark.parametrize("I, w0, regime", CASES[1::4])
def test_herpolhode_is_the_integrated_omega_on_the_plane(I, w0, regime):
    """Compared with the independent integration, in the axes the docstring states."""
    t = np.linspace(0.0, 1.5 * polhode_period(I, w0), 25)
    R, omega = integrate_attitude(I, w0, t)
    space = R.apply(omega)
    normal, distance = invariable_plane(I, w0)
    # the encircled axis: the one whose component of J never changes sign over the motion
    J_body = I * torque_free_exact(I, w0, np.linspace(0.0, polhode_period(I, w0), 200))
    r = [k for k in range(3) if np.all(J_body[:, k] > 0) or np.all(J_body[:, k] < 0)][0]
    X = np.cross(normal, np.eye(3)[r])
    X /= np.linalg.norm(X)
    Y = np.cross(normal, X)
    expected = np.column_stack([space @ X, space @ Y])
    assert np.max(np.abs(herpolhode(I, w0, t) - expected)) < 1e-8
    # omega . J-hat constant to 1e-12 relative, in the closed-form attitude too
    along = orientation_exact(I, w0, t).apply(torque_free_exact(I, w0, t)) @ normal
    assert np.max(np.abs(along - distance)) < 1e-12 * distance
    assert (
        np.max(np.abs(space @ normal - distance)) < 1e-10 * distance
    )  # the integration, to its own accuracy


def test_sympy_omega_dot_J_is_constant_and_the_normal_is_along_J():
    w = sp.symbols("omega1:4", real=True)
    I1, I2, I3 = sp.symbols("I1:4", positive=True)
    I = sp.diag(I1, I2, I3)
    omega = sp.Matrix(w)
    J = I * omega
    euler = sp.Matrix(
        [(I2 - I3) / I1 * w[1] * w[2], (I3 - I1) / I2 * w[2] * w[0], (I1 - I2) / I3 * w[0] * w[1]]
    )
    # in the body, d/dt (omega . J) = omega' . J + omega . J' with J' = J x omega (J fixed in space)
    rate = euler.dot(J) + omega.dot(J.cross(omega))
    assert sp.simplify(rate) == 0
    # the ellipsoid omega . I omega = 2T has its normal (the gradient) along J
    gradient = sp.Matrix([sp.diff(omega.dot(J), wk) for wk in w])
    assert sp.simplify(gradient.cross(J)) == sp.zeros(3, 1)
    assert sp.simplify(gradient - 2 * J) == sp.zeros(3, 1)


def measured_twist(I, w0):
    """|Delta psi| over one flip from the independent integration: Z-X-Z angles relative to a
    frame with Z along J and the handle p (the outer axis the polhode does not encircle) as the
    body's third Euler axis, between the two closest approaches of J to the middle axis."""
    I, w0 = np.asarray(I, float), np.asarray(w0, float)
    T, J = invariants(I, w0)
    order = np.argsort(I)
    small, mid, large = order
    p = small if J**2 > 2 * T * I[mid] else large
    P = polhode_period(I, w0)
    # closest approaches of J to the middle axis: J_p = 0, found on the exact solution
    t = np.linspace(0.0, P, 4001)
    Jp = I[p] * torque_free_exact(I, w0, t)[:, p]
    roots = np.flatnonzero(np.sign(Jp[:-1]) != np.sign(Jp[1:]))
    from scipy.optimize import brentq

    f = lambda s: I[p] * torque_free_exact(I, w0, [s])[0, p]  # noqa: E731
    t_a = brentq(f, t[roots[0]], t[roots[0] + 1], xtol=1e-14)
    t_b = t_a + P / 2
    if t_a < 1e-12:  # omega0 itself is a closest approach
        t_a = 0.0
    times = np.array([0.0, t_a, t_b]) if t_a > 0 else np.array([0.0, t_b])
    R = integrate_attitude(I, w0, times)[0][[-2, -1]]
    Jhat = I * w0 / J
    frame = Rotation.align_vectors([[0.0, 0.0, 1.0]], [Jhat])[0]  # space -> a frame with Z along J
    a, b = [k for k in (0, 1, 2) if k != p]
    if np.linalg.det(np.eye(3)[[a, b, p]]) < 0:
        a, b = b, a
    to_abp = Rotation.from_matrix(np.eye(3)[[a, b, p]])
    psi = [(frame * R[k] * to_abp.inv()).as_euler("ZXZ")[2] for k in (0, 1)]
    return abs(angle_gap(psi[1], psi[0]))


@pytest.mark.parametrize(
    "I", [[1.0, 2.0, 3.0], [3.0, 1.2, 2.0], [0.3, 2.5, 2.6], [62.98145272, 49.36788456, 24.60914245]]
)
@pytest.mark.parametrize("tip", [0.3, 0.03])
def test_twist_angle_equals_the_integrated_turn_about_the_handle(I, tip):
    mid = int(np.argsort(I)[1])
    w0 = np.full(3, tip)
    w0[mid] = 1.0
    assert abs(twist_angle(I, w0) - measured_twist(I, w0)) < 1e-8


def test_twist_tends_to_pi_as_the_tip_shrinks():
    """The asymptotic result (Van Damme et al. 2017; Mardesic et al. 2020): a half-turn about the
    handle per flip near the separatrix. Compared: pi - twist for the T-handle with omega0 = (tip, 1, 0)
    falls below 3 tip, and (pi - twist) / tip settles (linear approach, to 1e-3 relative)."""
    I = THandle(1.0, 3.0, 1.0, 4.0).principal_moments()
    tips = [1e-2, 1e-3, 1e-4, 1e-5]
    defects = [math.pi - twist_angle(I, [tip, 1.0, 0.0]) for tip in tips]
    assert all(0.0 < d < 3 * tip for d, tip in zip(defects, tips))
    ratios = [d / tip for d, tip in zip(defects, tips)]
    assert abs(ratios[-1] - ratios[-2]) < 1e-3 * ratios[-1]
    assert abs(measured_twist(I, [1e-3, 1.0, 0.0]) - twist_angle(I, [1e-3, 1.0, 0.0])) < 1e-7


@pytest.mark.parametrize("function", [montgomery_phase, solid_angle, twist_angle])
def test_no_period_raises_a_value_error_that_says_why(function):
    with pytest.raises(ValueError, match="steady spin"):
        function([1.0, 2.0, 3.0], [0.0, 0.0, 2.0])
    with pytest.raises(ValueError, match="separatrix"):
        function([1.0, 2.0, 3.0], [0.0, 1.0, 0.0])  # steady spin about the middle axis lies on it
    with pytest.raises(ValueError, match="separatrix"):
        # |J|^2 = 2 T I_2: I1 (I1 - I2) w1^2 + I3 (I3 - I2) w3^2 = 0 with w1 = sqrt(3), w3 = 1
        function([1.0, 2.0, 3.0], [math.sqrt(3.0), 0.5, 1.0])


def test_twist_needs_distinct_moments():
    with pytest.raises(ValueError, match="distinct"):
        twist_angle([1.0, 1.0, 1.5], [1.0, 0.0, 2.0])


# Two nearly equal moments, I = (1 + d, 1, 0.15): the integrand of the elliptic integral of
# the third kind in phi(t) becomes a narrow peak (n ~ -1/d): a Fourier series of it on a
# fixed grid misses the peak (1.4e-3 off at d = 1e-3, 0.12 at d = 3e-4); Carlson's R_F, R_J do not.
NEAR_SYMMETRIC = [(d, w0) for d in (3e-3, 1e-3, 3e-4) for w0 in ((0.05, 1.0, 0.0), (1.0, 0.05, 0.0))]


@pytest.mark.parametrize("d, w0", NEAR_SYMMETRIC)
def test_closed_form_attitude_with_two_nearly_equal_moments(d, w0):
    """Largest matrix-entry difference over two polhode periods, against two integrations:
    thandle.euler.orientation and the independent quaternion integration above, both at
    DOP853's tightest tolerance (rtol 2.3e-14). Over these long periods (hundreds of seconds)
    the package's integration drifts from the closed form by up to 4e-8 at rtol 1e-12 and
    4e-10 at the tightest, the independent one by 7e-11 and 3e-12; the closed form stays
    within 1e-9 of both."""
    I, w0 = np.array([1.0 + d, 1.0, 0.15]), np.array(w0)
    t = np.linspace(0.0, 2.0 * polhode_period(I, w0), 40)
    exact = orientation_exact(I, w0, t).as_matrix()
    package, _ = orientation(I, w0, t, rtol=2.3e-14, atol=1e-16)
    independent, _ = integrate_attitude(I, w0, t, rtol=2.3e-14, atol=1e-16)
    assert np.max(np.abs(package.as_matrix() - independent.as_matrix())) < 1e-9
    assert np.max(np.abs(exact - package.as_matrix())) < 1e-9
    assert np.max(np.abs(exact - independent.as_matrix())) < 1e-9


@pytest.mark.parametrize("axis", [1, 2, 3])
def test_closed_form_attitude_next_to_a_boundary_of_the_map(axis):
    """The explorer's steel handle with b 1e-4 above sqrt(3), where I1 and I2 meet (the map's
    boundary at a = 3): the spin and tip the explorer starts, over two periods, piece by piece
    against the integration (each piece started afresh from the exact omega)."""
    from thandle.explorer_model import explorer_views

    views = explorer_views(3.0, math.sqrt(3.0) + 1e-4, R=1.0, axis=axis, epsilon=0.01)
    I, w0 = views.body.moments, views.motion.omega0
    order = np.sort(I)
    assert min(np.diff(order)) / order[-1] < 1e-3  # two moments within 1e-3 of each other
    t = np.linspace(0.0, 2.0 * polhode_period(I, w0), 9)
    R_exact, w_exact = orientation_exact(I, w0, t), torque_free_exact(I, w0, t)
    for k in range(t.size - 1):
        local, _ = integrate_attitude(I, w_exact[k], np.array([0.0, t[k + 1] - t[k]]))
        step = (R_exact[k] * local[-1]).inv() * R_exact[k + 1]
        assert step.magnitude() < 1e-9, (k, step.magnitude())
