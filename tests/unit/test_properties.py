"""Property tests over valid dimensions and densities (hypothesis).

What must hold for every T-handle, not only for the handles the chapters show: a
physical inertia tensor, the right scaling, agreement of the two routes to the
moments (symbolic integration and the composite of cylinders), the region map, and
the conservation laws of the exact free motion.
"""

from __future__ import annotations

import functools

import numpy as np
import sympy as sp
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from thandle import THandle, symbolic
from thandle.euler import angular_momentum_norm, kinetic_energy, polhode_period, torque_free_exact
from thandle.stability import intermediate_axis_map

length = st.floats(0.05, 20.0, allow_nan=False, allow_infinity=False)
density = st.floats(0.01, 100.0)
handles = st.builds(THandle, R1=length, H1=length, R2=length, H2=length, density=density)


@settings(max_examples=300, deadline=None)
@given(handles)
def test_inertia_tensor_symmetric_positive_definite(handle):
    tensor = handle.inertia_tensor()
    np.testing.assert_array_equal(tensor, tensor.T)
    assert np.linalg.eigvalsh(tensor).min() > 0


@settings(max_examples=300, deadline=None)
@given(handles)
def test_principal_moments_satisfy_triangle_inequalities(handle):
    i1, i2, i3 = handle.principal_moments()
    slack = 1e-12 * (i1 + i2 + i3)
    assert i1 + i2 >= i3 - slack and i2 + i3 >= i1 - slack and i3 + i1 >= i2 - slack


@settings(max_examples=200, deadline=None)
@given(handles, st.floats(0.1, 10.0), st.floats(0.1, 10.0))
def test_moments_scale_as_density_times_length_to_the_fifth(handle, k, rho_factor):
    scaled = THandle(
        k * handle.R1, k * handle.H1, k * handle.R2, k * handle.H2, density=rho_factor * handle.density
    )
    np.testing.assert_allclose(
        scaled.principal_moments(), rho_factor * k**5 * handle.principal_moments(), rtol=1e-11
    )
    assert np.isclose(scaled.mass, rho_factor * k**3 * handle.mass, rtol=1e-12)


@functools.cache
def _moments():
    """The symbolic principal moments as a function of R1, H1, R2, H2 (made when first used,
    not when pytest collects this module in every worker)."""
    symbols = symbolic.symbols()
    arguments = (symbols.R1, symbols.H1, symbols.R2, symbols.H2)
    return sp.lambdify(arguments, list(symbolic.inertia_tensor().diagonal()), "math")


@settings(max_examples=200, deadline=None)
@given(handles)
def test_symbolic_integration_agrees_with_composite_numerics(handle):
    by_integration = handle.density * np.array(_moments()(handle.R1, handle.H1, handle.R2, handle.H2))
    np.testing.assert_allclose(handle.principal_moments(), by_integration, rtol=1e-10)


@settings(max_examples=300, deadline=None)
@given(st.floats(0.01, 10.0), st.floats(0.01, 10.0))
def test_region_map_agrees_with_the_handle(a, b):
    handle = THandle.from_ratios(a, b)
    expected = handle.intermediate_axis(rtol=1e-9)
    assert int(intermediate_axis_map(a, b)) == (0 if expected is None else expected)


moments = st.tuples(st.floats(0.5, 3.0), st.floats(0.5, 3.0), st.floats(0.5, 3.0))
spins = st.tuples(*[st.floats(-3.0, 3.0)] * 3)


@settings(max_examples=100, deadline=None)
@given(moments, spins)
def test_exact_free_motion_conserves_energy_and_momentum(I, omega0):
    I = np.array(I)
    omega0 = np.array(omega0)
    assume(np.all(I.sum() - I >= I))  # a rigid body: triangle inequalities
    assume(np.linalg.norm(omega0) > 1e-3)
    period = polhode_period(I, omega0)
    span = 20.0 if not np.isfinite(period) else 10 * period
    omega = torque_free_exact(I, omega0, np.linspace(0.0, span, 500))
    energy, momentum = kinetic_energy(I, omega), angular_momentum_norm(I, omega)
    np.testing.assert_allclose(energy, kinetic_energy(I, omega0), rtol=1e-12)
    np.testing.assert_allclose(momentum, angular_momentum_norm(I, omega0), rtol=1e-12)
