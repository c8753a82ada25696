"""thandle._moments: the middle of three moments, for one body and for whole maps."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from thandle._moments import EQUAL_MOMENTS_RTOL, middle_axes, middle_axis_index


def _middle_by_sorting(moments, rtol):
    """The definition, spelt out with a stable sort along the first axis."""
    moments = np.asarray(moments, dtype=float)
    order = np.argsort(moments, axis=0, kind="stable")
    low, mid, high = np.take_along_axis(moments, order, axis=0)
    degenerate = (mid - low <= rtol * high) | (high - mid <= rtol * high)
    return np.where(degenerate, -1, order[1])


@pytest.mark.parametrize("rtol", [0.0, EQUAL_MOMENTS_RTOL, 0.25])
def test_middle_axes_agrees_with_sorting_on_every_order_and_tie(rtol):
    # small integers: every ordering of three values, and every kind of tie, many times
    moments = np.random.default_rng(7).integers(1, 5, size=(3, 20000)).astype(float)
    np.testing.assert_array_equal(middle_axes(moments, rtol), _middle_by_sorting(moments, rtol))


THREE_MOMENTS = st.lists(st.floats(1e-6, 1e6), min_size=3, max_size=3)


@given(THREE_MOMENTS, st.sampled_from([0.0, EQUAL_MOMENTS_RTOL, 1e-3]))
def test_middle_axes_agrees_with_sorting_on_any_three_moments(values, rtol):
    assert int(middle_axes(values, rtol)) == int(_middle_by_sorting(values, rtol))


def test_middle_axes_keeps_the_shape_of_a_map():
    moments = np.stack([np.full((2, 3), 3.0), np.full((2, 3), 2.0), np.array([[1.0, 2.0, 4.0]] * 2)])
    np.testing.assert_array_equal(middle_axes(moments), [[1, -1, 0]] * 2)
    assert middle_axis_index([62.98, 49.37, 24.61]) == 1
    assert middle_axis_index([1.0, 2.0, 2.0]) is None
