"""thandle.flip: flip times from the elliptic solution, checked against numerical
integration of Euler's equations, the logarithm law against the linear growth rate,
and bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest

from thandle import THandle
from thandle.euler import polhode_period, solve_numeric, torque_free_exact
from thandle.flip import (
    flip_interval,
    flip_interval_estimate,
    flip_times,
    middle_axis,
    perturbed_spin,
    sign_changes,
)
from thandle.stability import axis_stability

HANDLE = THandle(1.0, 3.0, 1.0, 4.0).principal_moments()
# moments in several orders, so that the middle axis is not always x2
BODIES = [HANDLE, np.array([1.0, 2.0, 3.0]), np.array([3.0, 1.0, 2.5]), np.array([2.0, 3.5, 2.6])]


def numeric_flips(I, omega0, t_max, n=16001):
    """Sign changes of the middle component in a DOP853 solution on a fine grid."""
    t = np.linspace(0.0, t_max, n)
    w = solve_numeric(I, omega0, t)
    return sign_changes(t, w[:, middle_axis(I) - 1])


@pytest.mark.parametrize("I", BODIES)
@pytest.mark.parametrize("eps, toward", [(0.02, None), (0.2, None), (0.05, "other")])
def test_interval_matches_numeric_sign_changes(I, eps, toward):
    q = middle_axis(I)
    if toward == "other":  # the other non-middle axis: the polhode goes round the other way
        larger = max((k for k in (1, 2, 3) if k != q), key=lambda k: I[k - 1])
        toward = 6 - q - larger
    w0 = perturbed_spin(I, 1.3, eps, toward=toward)
    interval = flip_interval(I, w0)
    flips = numeric_flips(I, w0, 3.2 * interval)
    assert len(flips) == 3
    # successive numerical sign changes are one elliptic interval apart
    assert np.allclose(np.diff(flips), interval, rtol=1e-6)
    # and the exact flip times are where the numerical ones are
    assert np.allclose(flip_times(I, w0, 3.2 * interval), flips, rtol=0, atol=1e-5 * interval)


def test_general_initial_condition():
    """An omega0 not of the perturbed_spin family, with all three components and odd signs."""
    I = np.array([2.0, 3.5, 2.6])
    w0 = np.array([-0.3, 0.2, 1.1])  # |J|^2 vs 2 T I_mid decides which way the polhode goes
    interval = flip_interval(I, w0)
    flips = numeric_flips(I, w0, 4.5 * interval, n=20001)
    assert np.allclose(np.diff(flips), interval, rtol=1e-6)
    exact = flip_times(I, w0, 4.5 * interval)
    assert np.allclose(exact, flips, atol=1e-5 * interval)
    # the middle component really vanishes there, in the exact solution
    assert np.allclose(torque_free_exact(I, w0, exact)[:, middle_axis(I) - 1], 0.0, atol=1e-10)


def test_interval_is_half_the_period_and_first_flip_half_an_interval():
    w0 = perturbed_spin(HANDLE, 1.0, 0.01)
    interval = flip_interval(HANDLE, w0)
    assert interval == pytest.approx(polhode_period(HANDLE, w0) / 2, rel=1e-14)
    # omega_p(0) = 0 for this family: cn(u0) = 0, u0 = K, so the first zero of sn is K/lam later
    assert flip_times(HANDLE, w0, interval)[0] == pytest.approx(interval / 2, rel=1e-10)


def test_log_slope_is_set_by_the_linear_growth_rate():
    """T_flip against ln(1/eps) has slope 2/lambda; the first flip, 1/lambda."""
    for I in BODIES:
        q = middle_axis(I)
        spin = 0.7
        rate = axis_stability(I, q, spin).rate
        eps = np.geomspace(1e-7, 1e-3, 6)
        intervals = np.array([flip_interval(I, perturbed_spin(I, spin, e)) for e in eps])
        first = np.array([flip_times(I, perturbed_spin(I, spin, e), T)[0] for e, T in zip(eps, intervals)])
        slope = np.polyfit(np.log(1 / eps), intervals, 1)[0]
        slope_first = np.polyfit(np.log(1 / eps), first, 1)[0]
        assert slope == pytest.approx(2 / rate, rel=0.01)
        assert slope_first == pytest.approx(1 / rate, rel=0.01)


def test_log_slope_from_numerical_flips():
    """The same law read off numerical solutions only (sign changes of solve_numeric)."""
    spin = 1.0
    rate = axis_stability(HANDLE, 2, spin).rate
    eps = np.array([1e-4, 1e-3, 1e-2])
    first = [numeric_flips(HANDLE, perturbed_spin(HANDLE, spin, e), 40.0, n=8001)[0] for e in eps]
    slope = np.polyfit(np.log(1 / eps), first, 1)[0]
    assert slope == pytest.approx(1 / rate, rel=0.02)


@pytest.mark.parametrize("toward", [None, 1, 3])
def test_estimate_converges_like_eps_squared(toward):
    errors = []
    for e in (1e-1, 1e-2, 1e-3):
        exact = flip_interval(HANDLE, perturbed_spin(HANDLE, 2.0, e, toward=toward))
        errors.append(abs(flip_interval_estimate(HANDLE, 2.0, e, toward=toward) / exact - 1))
    assert errors[0] < 0.05
    # relative error O(eps^2 ln eps): a tenfold smaller eps cuts it by well over 10
    assert errors[1] < errors[0] / 30 and errors[2] < errors[1] / 30


def test_interval_scales_inversely_with_spin():
    """Euler's equations are homogeneous: omega -> s omega(s t), so T -> T / s."""
    base = flip_interval(HANDLE, perturbed_spin(HANDLE, 1.0, 0.03))
    for s in (0.25, 3.0, 40.0):
        assert flip_interval(HANDLE, perturbed_spin(HANDLE, s, 0.03)) == pytest.approx(base / s, rel=1e-10)
    # the sign of the spin does not matter
    assert flip_interval(HANDLE, perturbed_spin(HANDLE, -1.0, 0.03)) == pytest.approx(base, rel=1e-12)


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_steady_spin_never_flips(axis):
    w0 = 2.0 * np.eye(3)[axis]
    assert flip_interval(HANDLE, w0) == math.inf
    assert flip_times(HANDLE, w0, 100.0).size == 0


def test_flip_times_window():
    w0 = perturbed_spin(HANDLE, 1.0, 0.05)
    interval = flip_interval(HANDLE, w0)
    assert flip_times(HANDLE, w0, 0.4 * interval).size == 0  # first flip at 0.5 interval
    assert flip_times(HANDLE, w0, 0.5 * interval + 1e-9).size == 1
    assert flip_times(HANDLE, w0, 10.4 * interval).size == 10


def test_perturbed_spin_and_middle_axis():
    assert middle_axis([3.0, 1.0, 2.5]) == 3
    w0 = perturbed_spin([3.0, 1.0, 2.5], 2.0, 0.1)
    assert np.array_equal(w0, [0.2, 0.0, 2.0])  # default: towards the larger other moment, x1
    assert np.array_equal(perturbed_spin([3.0, 1.0, 2.5], 2.0, 0.1, toward=2), [0.0, 0.2, 2.0])


def test_sign_changes():
    t = np.linspace(0.0, 10.0, 2001)
    assert np.allclose(sign_changes(t, np.sin(t)), [np.pi, 2 * np.pi, 3 * np.pi], atol=1e-5)
    # exact zeros count once; touching zero without a sign change is not a crossing
    assert np.array_equal(sign_changes([0, 1, 2, 3, 4], [1.0, 0.0, -1.0, 0.0, -2.0]), [1.0])
    assert sign_changes([0, 1, 2], [1.0, 2.0, 3.0]).size == 0
