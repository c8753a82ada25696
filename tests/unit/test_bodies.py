"""Mass properties of cylinders, composites and the T-handle, against closed forms."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from thandle import CompositeBody, Cylinder, THandle
from thandle.bodies import moments_from_ratios


def source_closed_forms(R1, H1, R2, H2):
    """C3 and I11, I22, I33 exactly as printed in the source, (4.1.7) and (4.1.9)-(4.1.11)."""
    pi = math.pi
    c3 = (0.5 * pi * H1**2 * R1**2 + pi * H2 * R2**2 * (H1 + R2)) / (pi * R1**2 * H1 + pi * R2**2 * H2)
    d = 12 * (H1 * R1**2 + H2 * R2**2)
    i11 = (
        pi
        * (
            H1**4 * R1**4
            + 4 * H1**3 * H2 * R2**2 * R1**2
            + H1 * H2 * R2**2 * R1**2 * (H2**2 + 3 * (R1**2 + 5 * R2**2))
        )
        / d
        + pi * (H2**2 * R2**4 * (H2**2 + 3 * R2**2) + 3 * H1**2 * (4 * H2 * R2**3 * R1**2 + R1**6)) / d
    )
    i22 = (
        pi
        * (
            6 * H2**2 * R2**6
            + 4 * H1**3 * H2 * R1**2 * R2**2
            + 3 * H1 * H2 * R1**2 * (R1**2 + 6 * R2**2) * R2**2
        )
        / d
        + pi * (H1**4 * R1**4 + 3 * H1**2 * (4 * H2 * R2**3 * R1**2 + R1**6)) / d
    )
    i33 = pi * (6 * H1 * R1**4 + 3 * H2 * R2**4 + H2**3 * R2**2) / 12
    return c3, np.array([i11, i22, i33])


def test_default_handle_matches_closed_forms():
    handle = THandle(1, 3, 1, 4)
    c3, moments = source_closed_forms(1, 3, 1, 4)
    np.testing.assert_allclose(handle.principal_moments(), moments, rtol=1e-12, atol=0)
    np.testing.assert_allclose(handle.center_of_mass, [0, 0, c3], rtol=1e-12, atol=1e-15)
    assert handle.volume == pytest.approx(math.pi * (1 * 3 + 1 * 4), rel=1e-15)


def test_inertia_tensor_is_diagonal_in_body_axes():
    tensor = THandle(0.7, 2.5, 0.4, 3.1, density=2.0).inertia_tensor()
    off_diagonal = tensor - np.diag(np.diag(tensor))
    assert np.abs(off_diagonal).max() <= 1e-14 * np.abs(tensor).max()


@settings(max_examples=200, deadline=None)
@given(st.floats(0.05, 20), st.floats(0.05, 20), st.floats(0.05, 20), st.floats(0.05, 20), st.floats(0.1, 10))
def test_closed_forms_agree_with_composite_numerics(R1, H1, R2, H2, density):
    handle = THandle(R1, H1, R2, H2, density=density)
    c3, moments = source_closed_forms(R1, H1, R2, H2)
    np.testing.assert_allclose(handle.principal_moments(), density * moments, rtol=1e-10)
    assert handle.center_of_mass[2] == pytest.approx(c3, rel=1e-12)
    assert handle.mass == pytest.approx(density * math.pi * (R1**2 * H1 + R2**2 * H2), rel=1e-12)


@settings(max_examples=100, deadline=None)
@given(st.floats(0.05, 10), st.floats(0.05, 10), st.floats(0.1, 5))
def test_reduced_forms_match_from_ratios(a, b, R):
    """(4.2.8)-(4.2.10) times pi R^5 / 12 are the moments of THandle.from_ratios."""
    handle = THandle.from_ratios(a, b, R=R)
    expected = moments_from_ratios(a, b) * math.pi * R**5 / 12
    np.testing.assert_allclose(handle.principal_moments(), expected, rtol=1e-10)


def test_from_ratios_sets_heights():
    assert THandle.from_ratios(3, 4, R=0.5) == THandle(0.5, 1.5, 0.5, 2.0)


def test_equal_moments_have_no_intermediate_axis():
    # I1 - I2 is proportional to b (b^2 - 3): equal at H2 = sqrt(3) R.
    assert THandle.from_ratios(3, math.sqrt(3)).intermediate_axis() is None
    assert THandle.from_ratios(3, 1.8).intermediate_axis() is not None


@pytest.mark.parametrize("handle, axis", [(THandle(1, 3, 1, 4), 2), (THandle(1, 3, 1, 1), 1)])
def test_intermediate_axis(handle, axis):
    moments = handle.principal_moments()
    assert handle.intermediate_axis() == axis
    assert np.argsort(moments)[1] + 1 == axis


def test_handle_is_frozen():
    handle = THandle(1, 3, 1, 4)
    with pytest.raises(dataclasses.FrozenInstanceError):
        handle.R1 = 2.0


def test_cylinder_primitive():
    rod = Cylinder(radius=0.5, height=4.0, axis=1, center=(1, 2, 3), density=3.0)
    mass = 3.0 * math.pi * 0.25 * 4.0
    assert rod.mass == pytest.approx(mass)
    np.testing.assert_allclose(
        np.diag(rod.inertia_about_center()),
        [mass * 0.25 / 2, mass * (0.75 + 16) / 12, mass * (0.75 + 16) / 12],
    )


def test_composite_of_two_halves_is_the_whole():
    halves = CompositeBody((Cylinder(1, 1.5, 2, (0, 0.75, 0)), Cylinder(1, 1.5, 2, (0, 2.25, 0))))
    whole = Cylinder(1, 3, 2, (0, 1.5, 0))
    np.testing.assert_allclose(halves.center_of_mass, whole.center, atol=1e-15)
    np.testing.assert_allclose(halves.inertia_tensor(), whole.inertia_about_center(), rtol=1e-13, atol=1e-13)


def test_wing_nut_in_a_few_lines():
    """A wing nut: a hub along x3 with two wings along x1. Symmetry keeps the tensor diagonal
    about the centre of mass, and the wings make I3 larger than for the hub alone."""
    hub = Cylinder(1.0, 1.0, 3, (0, 0, 0))
    wings = [Cylinder(0.3, 2.0, 1, (sign * 2.0, 0, 0)) for sign in (-1, 1)]
    nut = CompositeBody((hub, *wings))
    tensor = nut.inertia_tensor()
    np.testing.assert_allclose(nut.center_of_mass, 0, atol=1e-15)
    assert np.abs(tensor - np.diag(np.diag(tensor))).max() < 1e-14
    assert tensor[2, 2] > hub.inertia_about_center()[2, 2]
