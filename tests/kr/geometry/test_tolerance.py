"""The one tolerance policy: predicates on directions, points and lines."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from kr.geometry.tolerance import DEFAULT, Tolerance, cross3, is_coaxial, is_opposite, is_parallel, is_perpendicular

FINITE = st.floats(-1e6, 1e6, allow_nan=False)
VECTORS = st.tuples(FINITE, FINITE, FINITE)


@given(VECTORS, VECTORS)
def test_cross3_is_numpys_cross(a, b):
    assert np.allclose(cross3(a, b), np.cross(a, b), rtol=1e-12, atol=1e-6)


def test_parallel_up_to_sign_and_within_the_angular_tolerance():
    assert is_parallel((0, 0, 1), (0, 0, -2)) and is_opposite((0, 0, 1), (0, 0, -2))
    assert is_parallel((0, 0, 1), (0.5e-6, 0, 1)) and not is_parallel((0, 0, 1), (2e-6, 0, 1))
    assert is_perpendicular((1, 0, 0), (0, 3, 0)) and not is_perpendicular((1, 0, 0), (1, 1, 0))
    loose = Tolerance(linear=1e-3, angular=1e-2)
    assert is_parallel((0, 0, 1), (5e-3, 0, 1), loose) and not is_parallel((0, 0, 1), (5e-3, 0, 1), DEFAULT)


def test_coaxial_needs_the_same_line_not_just_the_direction():
    assert is_coaxial((0, 0, 0), (0, 0, 1), (0, 0, 5), (0, 0, -1))
    assert not is_coaxial((0, 0, 0), (0, 0, 1), (1, 0, 5), (0, 0, 1))
