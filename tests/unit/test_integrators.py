"""Tests of thandle.integrators: orders against the exact solution, and what each method keeps.

References: ``torque_free_exact`` (Jacobi elliptic functions) for omega, and
``orientation`` (DOP853 at rtol 1e-12, about 1e-11 from the truth, far below the errors
measured here) for the attitude. Sizes are chosen so that each test takes well under a
second: the kernels run on Python floats at a few microseconds a step.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from thandle.euler import orientation, polhode_period, torque_free_exact
from thandle.integrators import METHODS, solve_free_body

I = np.array([1.0, 2.0, 2.8])  # kg m^2, distinct moments
OMEGA0 = np.array([0.3, -0.5, 0.9])  # rad/s, a polhode around the largest-moment axis
PERIOD = polhode_period(I, OMEGA0)  # 8.09 s
# (method, order keyword, expected order of omega)
CASES = [
    ("rk4", 2, 4),
    ("implicit-midpoint", 2, 2),
    ("splitting", 2, 2),
    ("splitting", 4, 4),
    ("lie-group", 2, 4),  # omega from rk4 (the default omega_method)
]


def error_at(method, order, steps, t_end=2 * PERIOD, **options):
    """|omega - exact| and the attitude's angle error at t_end after ``steps`` equal steps."""
    sol = solve_free_body(I, OMEGA0, t_end, t_end / steps, method, order=order, **options)
    assert sol.t.size == steps + 1 and sol.t[-1] == pytest.approx(t_end, rel=1e-14)
    exact_omega = torque_free_exact(I, OMEGA0, [t_end])[0]
    exact_attitude = orientation(I, OMEGA0, [0.0, t_end])[0][-1]
    return (
        np.linalg.norm(sol.omega[-1] - exact_omega),
        (sol.attitude[-1].inv() * exact_attitude).magnitude(),
    )


@pytest.mark.parametrize("method, order, expected", CASES)
def test_measured_order_of_omega(method, order, expected):
    """Halving the step divides the global error at t = 2 periods by 2^p; p within 0.1."""
    coarse, fine = (error_at(method, order, n)[0] for n in (200, 400))
    measured = np.log2(coarse / fine)
    assert abs(measured - expected) < 0.1, f"{method} (order={order}): measured order {measured:.3f}"


@pytest.mark.parametrize(
    "method, order, expected",
    [
        ("rk4", 2, 4),
        ("implicit-midpoint", 2, 2),
        ("splitting", 2, 2),
        ("splitting", 4, 4),
        ("lie-group", 2, 2),
    ],
)
def test_measured_order_of_the_attitude(method, order, expected):
    """The attitude converges at the method's order too (the Lie-group update is of order 2)."""
    coarse, fine = (error_at(method, order, n)[1] for n in (200, 400))
    measured = np.log2(coarse / fine)
    assert abs(measured - expected) < 0.1, f"{method} (order={order}): attitude order {measured:.3f}"


@pytest.mark.parametrize("omega_method", ["implicit-midpoint", "splitting"])
def test_lie_group_takes_omega_from_the_method_named(omega_method):
    lie = solve_free_body(I, OMEGA0, PERIOD, PERIOD / 100, "lie-group", omega_method=omega_method)
    base = solve_free_body(I, OMEGA0, PERIOD, PERIOD / 100, omega_method)
    assert np.array_equal(lie.omega, base.omega)
    assert not np.array_equal(lie.quaternion, base.quaternion)  # the attitude is its own


@pytest.mark.parametrize("method, order", [("splitting", 2), ("splitting", 4), ("implicit-midpoint", 2)])
def test_momentum_kept_over_ten_thousand_steps(method, order):
    """|J| to 1e-12 relative over 10^4 steps (a step of P/50, where the energy error of the
    splitting is about 1e-4: the invariant is kept, not merely approximated)."""
    sol = solve_free_body(I, OMEGA0, 200 * PERIOD, PERIOD / 50, method, order=order)
    assert sol.t.size == 10_001
    drift = np.max(np.abs(sol.momentum / sol.momentum[0] - 1))
    assert drift < 1e-12, f"{method}: |J| drifted by {drift:.2e}"


def test_rk4_does_not_keep_momentum():
    """The check above can fail: rk4 at the same step loses |J| far above round-off."""
    sol = solve_free_body(I, OMEGA0, 200 * PERIOD, PERIOD / 50, "rk4")
    assert np.max(np.abs(sol.momentum / sol.momentum[0] - 1)) > 1e-8


def test_implicit_midpoint_keeps_the_energy():
    """T to 1e-12 relative over 10^4 steps: a quadratic invariant, kept by the midpoint rule."""
    sol = solve_free_body(I, OMEGA0, 200 * PERIOD, PERIOD / 50, "implicit-midpoint")
    drift = np.max(np.abs(sol.energy / sol.energy[0] - 1))
    assert drift < 1e-12, f"energy drifted by {drift:.2e}"
    # the splitting's energy is not an invariant of its map: it errs by O(h^2)
    splitting = solve_free_body(I, OMEGA0, 200 * PERIOD, PERIOD / 50, "splitting")
    assert np.max(np.abs(splitting.energy / splitting.energy[0] - 1)) > 1e-6


def test_splitting_energy_error_is_bounded_over_a_hundred_thousand_steps():
    """No trend: the largest energy error of the last tenth is at most twice that of the first.

    10^5 steps of P/20 (5000 periods). rk4 at the same step drifts steadily, which the same
    measure detects (its last tenth is many times its first)."""
    sol = solve_free_body(I, OMEGA0, 5000 * PERIOD, PERIOD / 20, "splitting")
    assert sol.t.size == 100_001
    error = np.abs(sol.energy / sol.energy[0] - 1)
    tenth = error.size // 10
    first, last = error[:tenth].max(), error[-tenth:].max()
    assert 0 < first < 1e-2 and last <= 2 * first, f"first tenth {first:.3e}, last tenth {last:.3e}"

    rk4 = solve_free_body(I, OMEGA0, 500 * PERIOD, PERIOD / 20, "rk4")
    error = np.abs(rk4.energy / rk4.energy[0] - 1)
    tenth = error.size // 10
    assert error[-tenth:].max() > 5 * error[:tenth].max()


def test_lie_group_attitude_is_a_rotation_to_round_off():
    """|R^T R - 1| at round-off after 10^4 steps, while rk4's quaternion leaves the unit sphere."""
    lie = solve_free_body(I, OMEGA0, 200 * PERIOD, PERIOD / 50, "lie-group")
    assert lie.rotation_defect.max() < 1e-13
    rk4 = solve_free_body(I, OMEGA0, 200 * PERIOD, PERIOD / 50, "rk4")
    assert rk4.rotation_defect.max() > 1e-9
    # the defect is |R^T R - 1| of the matrix the raw quaternion stands for
    x, y, z, s = rk4.quaternion[-1]
    v = np.array([x, y, z])
    hat = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    R = (s * s - v @ v) * np.eye(3) + 2 * np.outer(v, v) + 2 * s * hat
    assert np.max(np.abs(R.T @ R - np.eye(3))) == pytest.approx(rk4.rotation_defect[-1], rel=1e-6)


@pytest.mark.parametrize("order", [2, 4])
def test_splitting_keeps_the_space_frame_angular_momentum(order):
    """Each factor of the splitting turns J and the body together: R J stays J(0) to round-off."""
    sol = solve_free_body(I, OMEGA0, 100 * PERIOD, PERIOD / 20, "splitting", order=order)
    space = sol.attitude.apply(I * sol.omega)
    assert np.max(np.abs(space - I * OMEGA0)) < 1e-12 * np.linalg.norm(I * OMEGA0)


@pytest.mark.parametrize("order", [2, 4])
def test_splitting_steps_are_compositions_of_the_exact_flows(order):
    """Each step turns the body and J about x1, x2, x3, x2, x1 for h/2, h/2, h, h/2, h/2 (times
    gamma1, gamma2, gamma1 for order 4) by theta = J_k tau / I_k, as scipy's rotations do."""
    h, steps = 0.3, 4
    weights = (
        [1.0] if order == 2 else [1 / (2 - 2 ** (1 / 3)), 1 - 2 / (2 - 2 ** (1 / 3)), 1 / (2 - 2 ** (1 / 3))]
    )
    flows = [(axis, fraction * weight * h) for weight in weights for axis, fraction in
             ((0, 0.5), (1, 0.5), (2, 1.0), (1, 0.5), (0, 0.5))]  # fmt: skip
    J, attitude = I * OMEGA0, Rotation.identity()
    omegas, quaternions = [OMEGA0], [attitude.as_quat()]
    for _ in range(steps):
        for axis, tau in flows:
            turn = Rotation.from_rotvec(np.eye(3)[axis] * J[axis] * tau / I[axis])
            J, attitude = turn.inv().apply(J), attitude * turn
        omegas.append(J / I)
        quaternions.append(attitude.as_quat(canonical=False))
    sol = solve_free_body(I, OMEGA0, steps * h, h, "splitting", order=order)
    assert np.allclose(sol.omega, omegas, rtol=0.0, atol=1e-14)
    assert np.allclose(sol.quaternion, quaternions, rtol=0.0, atol=1e-14)


@pytest.mark.parametrize("method", METHODS)
def test_every_method_agrees_with_the_exact_solution(method):
    sol = solve_free_body(I, OMEGA0, PERIOD, PERIOD / 2000, method)
    exact = torque_free_exact(I, OMEGA0, sol.t)
    assert np.max(np.abs(sol.omega - exact)) < 1e-5
    assert np.array_equal(sol.attitude[0].as_quat(), [0.0, 0.0, 0.0, 1.0])  # identity at t = 0
    space = sol.attitude.apply(I * sol.omega)  # J fixed in space
    assert np.max(np.abs(space - I * OMEGA0)) < 1e-5


def test_sampling_and_the_step_taken():
    """n = ceil(t_end / step) equal steps, so t_end is hit exactly; t_end = 0 is one sample."""
    sol = solve_free_body(I, OMEGA0, 1.0, 0.3, "rk4")
    assert sol.t.size == 5 and sol.step == pytest.approx(0.25) and sol.t[-1] == 1.0
    exact_multiple = solve_free_body(I, OMEGA0, 1.0, 0.25, "rk4")
    assert exact_multiple.t.size == 5  # no extra step from rounding of t_end / step
    still = solve_free_body(I, OMEGA0, 0.0, 0.1, "splitting")
    assert still.t.tolist() == [0.0] and np.array_equal(still.omega, [OMEGA0])
    assert (sol.method, sol.order) == ("rk4", 4)


def test_result_is_frozen():
    sol = solve_free_body(I, OMEGA0, 1.0, 0.1, "splitting")
    with pytest.raises(dataclasses.FrozenInstanceError):
        sol.t = np.zeros(3)
    for array in (sol.t, sol.omega, sol.quaternion, sol.energy, sol.momentum):
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 1.0


def test_bad_input_messages():
    """Semantic refusals (the generic ones are in test_bad_input.py)."""
    with pytest.raises(ValueError, match="'rk4', 'implicit-midpoint', 'splitting', 'lie-group', got 'euler'"):
        solve_free_body(I, OMEGA0, 1.0, 0.1, "euler")
    with pytest.raises(ValueError, match="order must be 2 or 4"):
        solve_free_body(I, OMEGA0, 1.0, 0.1, "splitting", order=3)
    with pytest.raises(ValueError, match="step must give at most"):
        solve_free_body(I, OMEGA0, 1e3, 1e-6, "splitting")
    with pytest.raises(ValueError, match="t_end must be"):
        solve_free_body(I, OMEGA0, float("inf"), 0.1, "splitting")
    with pytest.raises(ValueError, match="step must be a positive"):
        solve_free_body(I, OMEGA0, 1.0, 0.0, "splitting")
    # a step far beyond the fixed-point iteration's reach (h |omega| ~ 30)
    with pytest.raises(ValueError, match="too large for the implicit midpoint"):
        solve_free_body(I, 30 * OMEGA0, 10.0, 1.0, "implicit-midpoint")


@pytest.mark.parametrize("method", METHODS)
def test_any_order_of_the_moments(method):
    """The moments in any order, polhodes round either outer axis: the same motion, permuted."""
    for permutation in [(2, 0, 1), (1, 2, 0)]:
        for omega0 in (OMEGA0, np.array([-0.9, 0.5, 0.3])):  # round the largest, then the smallest axis
            moments, start = I[list(permutation)], omega0[list(permutation)]
            sol = solve_free_body(moments, start, 7.77, 1e-3, method)
            exact = torque_free_exact(moments, start, sol.t[::1000])
            assert np.max(np.abs(sol.omega[::1000] - exact)) < 1e-5


@pytest.mark.parametrize("method", METHODS)
def test_every_keeps_a_subsample_of_the_same_run(method):
    """``every`` changes what is kept, never the integration; the last step is always kept."""
    full = solve_free_body(I, OMEGA0, 3.0, 0.01, method)
    sparse = solve_free_body(I, OMEGA0, 3.0, 0.01, method, every=7)  # 300 steps: 42 chunks of 7, then 6
    kept = list(range(0, 301, 7)) + [300]
    assert np.array_equal(sparse.t, full.t[kept])
    assert np.array_equal(sparse.omega, full.omega[kept])
    assert np.array_equal(sparse.quaternion, full.quaternion[kept])
