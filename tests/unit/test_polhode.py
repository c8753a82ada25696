"""Tests of thandle.polhode: the curves lie on both surfaces, in every ordering of the moments."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from thandle import THandle
from thandle.polhode import (
    encircled_axis,
    energy_ellipsoid_surface,
    fixed_points,
    momentum_bounds,
    polhode,
    polhode_family,
    separatrices,
)

HANDLE = THandle(1.0, 3.0, 1.0, 4.0).principal_moments()  # I1 > I2 > I3
ORDERINGS = [np.array(p, dtype=float) for p in itertools.permutations([2.0, 3.0, 4.5])]
ORDERINGS += [HANDLE[list(p)] for p in itertools.permutations(range(3))]


def on_both_surfaces(points, I, T, J):
    """Relative residuals of the sphere and ellipsoid equations."""
    sphere = np.abs((points**2).sum(-1) - J**2) / J**2
    ellipsoid = np.abs((points**2 / I).sum(-1) - 2 * T) / (2 * T)
    return sphere.max(), ellipsoid.max()


@pytest.mark.parametrize("I", ORDERINGS, ids=lambda I: "-".join(f"{x:.3g}" for x in I))
@pytest.mark.parametrize("T", [0.5, 7.0])
def test_polhode_family_lies_on_sphere_and_ellipsoid(I, T):
    J_values, curves = polhode_family(I, T, per_regime=5, n=301)
    assert len(J_values) == 10
    for J, pair in zip(J_values, curves):
        sphere, ellipsoid = on_both_surfaces(pair, I, T, J)
        assert sphere < 1e-12 and ellipsoid < 1e-12


@settings(max_examples=60, deadline=None)
@given(
    moments=st.lists(st.floats(1.0, 10.0), min_size=3, max_size=3).filter(
        lambda m: (
            sum(m) - 2 * max(m) > 1e-6 and min(abs(a - b) for a, b in itertools.combinations(m, 2)) > 1e-6
        )
    ),
    fraction=st.floats(0.001, 0.999),
    T=st.floats(0.1, 100.0),
)
def test_any_polhode_lies_on_both_surfaces(moments, fraction, T):
    I = np.array(moments)
    low, mid, high = momentum_bounds(I, T) ** 2
    J2 = low + fraction * (high - low)
    if abs(J2 - mid) < 1e-9 * high:
        return
    J = np.sqrt(J2)
    sphere, ellipsoid = on_both_surfaces(polhode(I, T, J, n=64), I, T, J)
    assert sphere < 1e-12 and ellipsoid < 1e-12


@pytest.mark.parametrize("I", ORDERINGS, ids=lambda I: "-".join(f"{x:.3g}" for x in I))
def test_polhode_is_a_smooth_closed_curve_around_the_right_axis(I):
    T = 1.0
    low, mid, high = momentum_bounds(I, T)
    for J, axis in ((0.5 * (low + mid), int(np.argmin(I)) + 1), (0.5 * (mid + high), int(np.argmax(I)) + 1)):
        assert encircled_axis(I, T, J) == axis
        curves = polhode(I, T, J, n=400)
        for sign, branch in zip((1, -1), curves):
            np.testing.assert_allclose(branch[0], branch[-1], atol=1e-12)
            steps = np.linalg.norm(np.diff(branch, axis=0), axis=1)
            # ordered: consecutive points are close compared with the size of the loop
            assert steps.max() < 4 * np.pi * J / 399
            # the branch stays on its side of the plane normal to the encircled axis
            assert np.all(sign * branch[:, axis - 1] > 0)


@pytest.mark.parametrize("I", ORDERINGS, ids=lambda I: "-".join(f"{x:.3g}" for x in I))
def test_separatrices_pass_through_intermediate_axis_and_lie_on_both_surfaces(I):
    T = 2.0
    mid_axis = int(np.argsort(I)[1])
    J = np.sqrt(2 * T * I[mid_axis])
    seps = separatrices(I, T, n=401)
    unstable = fixed_points(I, T)[mid_axis]
    for circle in seps:
        sphere, ellipsoid = on_both_surfaces(circle, I, T, J)
        assert sphere < 1e-12 and ellipsoid < 1e-12
        distances = np.linalg.norm(circle[:, None, :] - unstable[None, :, :], axis=-1)
        assert distances.min(axis=0).max() < 1e-12 * J  # through both +J e_mid and -J e_mid (sampled exactly)
        # a plane through the middle axis: the points and that axis span only two dimensions
        assert np.linalg.matrix_rank(circle, tol=1e-9 * J) == 2
    # the two planes are different (non-degenerate body)
    assert np.abs(seps[0] - seps[1]).max() > 1e-3 * J


def test_polhodes_approach_the_separatrix():
    I, T = HANDLE, 1.0
    low, mid, high = momentum_bounds(I, T)
    seps = separatrices(I, T, n=2001).reshape(-1, 3)
    for J in (mid * (1 + 1e-6), mid * (1 - 1e-6)):
        points = polhode(I, T, J, n=200).reshape(-1, 3)
        distance = np.linalg.norm(points[:, None] - seps[None], axis=-1).min(axis=1)
        assert distance.max() < 0.02 * mid


@pytest.mark.parametrize("I", ORDERINGS, ids=lambda I: "-".join(f"{x:.3g}" for x in I))
def test_fixed_points_are_the_ends_of_the_range(I):
    T = 3.0
    points = fixed_points(I, T)
    for k in range(3):
        for p in points[k]:
            assert abs((p**2 / I).sum() - 2 * T) < 1e-12 * T
            assert abs(abs(p[k]) - np.sqrt(2 * T * I[k])) < 1e-12 * np.sqrt(T * I[k])
    low, _, high = momentum_bounds(I, T)
    # at the ends of the range each branch of the polhode is a single fixed point
    np.testing.assert_allclose(
        polhode(I, T, low, n=9)[0], np.tile(points[np.argmin(I), 0], (9, 1)), atol=1e-7 * low
    )
    np.testing.assert_allclose(
        polhode(I, T, high, n=9)[1], np.tile(points[np.argmax(I), 1], (9, 1)), atol=1e-7 * high
    )


def test_symmetric_body():
    I, T = np.array([2.0, 2.0, 3.0]), 1.0  # I_min = I_mid: only curves around axis 3
    J, curves = polhode_family(I, T, per_regime=3, n=50)
    assert len(J) == 3 and all(encircled_axis(I, T, j) == 3 for j in J)
    for pair in curves:
        np.testing.assert_allclose(
            np.hypot(pair[..., 0], pair[..., 1]), np.hypot(pair[0, 0, 0], pair[0, 0, 1])
        )
    seps = separatrices(I, T, n=50)
    np.testing.assert_allclose(seps[0], seps[1])
    np.testing.assert_allclose(seps[0][:, 2], 0.0, atol=1e-14)  # the equator: a circle of fixed points
    with pytest.raises(ValueError, match="three equal"):
        separatrices([1.0, 1.0, 1.0], T)


def test_polhode_matches_the_torque_free_motion():
    euler = pytest.importorskip("thandle.euler")
    I = HANDLE
    for omega0 in ([0.3, 0.1, 0.05], [0.02, 0.1, 0.3]):
        omega0 = np.array(omega0)
        T = 0.5 * (I * omega0**2).sum()
        J = np.linalg.norm(I * omega0)
        t = np.linspace(0.0, euler.polhode_period(I, omega0), 200)
        path = I * euler.solve_numeric(I, omega0, t)
        branch = polhode(I, T, J, n=4000)[0 if (I * omega0)[encircled_axis(I, T, J) - 1] > 0 else 1]
        distance = np.linalg.norm(path[:, None] - branch[None], axis=-1).min(axis=1)
        assert distance.max() < 2e-3 * J  # sampling of the curve: spacing ~ 2 pi J / 4000


def test_ellipsoid_mesh():
    X, Y, Z = energy_ellipsoid_surface([3.0, 1.0, 2.0], 2.0, n=11)
    np.testing.assert_allclose(X**2 / 3 + Y**2 / 1 + Z**2 / 2, 4.0)


# Bad values of each argument are the battery's (tests/unit/test_bad_input.py); here the
# semantic ones: moments no rigid body has, a J outside the range of T, the separatrix.


@pytest.mark.parametrize(
    "call",
    [
        lambda I: fixed_points(I, 1.0),
        lambda I: polhode(I, 1.0, 1.0),
        lambda I: separatrices(I, 1.0),
        lambda I: polhode_family(I, 1.0),
        lambda I: momentum_bounds(I, 1.0),
        lambda I: encircled_axis(I, 1.0, 1.0),
        lambda I: energy_ellipsoid_surface(I, 1.0),
    ],
)
def test_moments_breaking_the_triangle_inequality_are_refused(call):
    with pytest.raises(ValueError, match="^I must satisfy the triangle inequalities"):
        call([1.0, 1.0, 5.0])


@pytest.mark.parametrize("J", [0.5, 1.0 - 1e-6, np.sqrt(3.0) + 1e-6, 5.0])
def test_J_outside_the_range_raises(J):
    with pytest.raises(ValueError, match="^J must lie between"):
        polhode([1.0, 2.0, 3.0], 0.5, J)


def test_separatrix_J_raises():
    with pytest.raises(ValueError, match="separatrix"):
        polhode([1.0, 2.0, 3.0], 0.5, np.sqrt(2.0))
