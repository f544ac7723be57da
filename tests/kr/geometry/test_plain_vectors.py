"""The plain-float fast paths of the tolerance tests, ``unit_direction`` and ``feature_frame``'s
kept rotations give the numpy formulas' numbers to the bit."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kr.geometry import features
from kr.geometry.features import feature_frame
from kr.geometry.tolerance import DEFAULT, Tolerance, _sin_cos, is_opposite, is_parallel
from kr.geometry.transforms import unit_direction

component = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False) | st.sampled_from([0.0, -0.0, 1.0, -1.0])
vector = st.tuples(component, component, component)


def _numpy_sin_cos(u: np.ndarray, v: np.ndarray) -> tuple[float, float]:
    a, b = u / math.sqrt(float(u @ u)), v / math.sqrt(float(v @ v))
    c = np.array((a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]))
    return math.sqrt(float(c @ c)), float(a @ b)


@given(vector, vector)
def test_sin_cos_is_the_numpy_formula_to_the_bit(u, v) -> None:
    a, b = np.array(u), np.array(v)
    if not (a @ a > 0.0 and b @ b > 0.0):
        with pytest.raises(ValueError, match="must not be zero"):
            _sin_cos(u, v)
        return
    expected = _numpy_sin_cos(a, b)
    for args in ((u, v), (a, b), (list(u), b)):
        assert _sin_cos(*args) == expected


@given(vector)
def test_unit_direction_is_numpys_division_by_the_norm(v) -> None:
    arr = np.array(v)
    norm = float(np.linalg.norm(arr))
    if norm <= DEFAULT.linear:
        with pytest.raises(ValueError, match="expected a non-zero vector"):
            unit_direction(v)
        return
    got = unit_direction(v)
    assert got.dtype == np.float64 and got.shape == (3,)
    assert got.tobytes() == (arr / norm).tobytes()


def test_unit_direction_still_refuses_and_scales_as_before() -> None:
    with pytest.raises(ValueError, match="finite numbers"):
        unit_direction((math.inf, 0.0, 0.0))
    with pytest.raises(ValueError, match="3 numbers"):
        unit_direction((1.0, 0.0))
    assert unit_direction((1e308, 1e308, 0.0)).tolist() == pytest.approx([math.sqrt(0.5), math.sqrt(0.5), 0.0])
    assert is_opposite((0.0, 0.0, 1.0), np.array([0.0, 0.0, -3.0]))
    assert is_parallel([1, 0, 0], (2.0, 0.0, 0.0))


@given(vector, vector)
def test_a_kept_rotation_is_the_one_made_afresh(axis, xdir) -> None:
    features._ROTATIONS.clear()
    try:
        fresh = feature_frame((1.0, 2.0, 3.0), axis, xdir)
    except ValueError as err:
        with pytest.raises(ValueError) as again:  # refused the same way the second time
            feature_frame((1.0, 2.0, 3.0), axis, xdir)
        assert str(again.value) == str(err)
        return
    kept = feature_frame((1.0, 2.0, 3.0), axis, xdir)
    assert kept.tobytes() == fresh.tobytes() and kept is not fresh
    kept[0, 3] = 99.0  # a caller's frame is its own: the kept rotation is not touched
    assert feature_frame((1.0, 2.0, 3.0), axis, xdir)[0, 3] == 1.0


def test_rotations_are_kept_by_tolerance_and_exact_bits() -> None:
    features._ROTATIONS.clear()
    axis, xdir = (0.0, 0.0, 1.0), (1.0, 0.0, 1e-7)
    feature_frame((0.0, 0.0, 0.0), axis, xdir)  # perpendicular within the default tolerance
    with pytest.raises(ValueError, match="right angles"):
        feature_frame((0.0, 0.0, 0.0), axis, xdir, Tolerance(1e-6, 1e-9))
    a = feature_frame((0.0, 0.0, 0.0), (-0.0, 0.0, 1.0))
    b = feature_frame((0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    assert np.array_equal(a, b) and len(features._ROTATIONS) == 3  # -0.0 and 0.0 kept apart


@pytest.mark.parametrize("rpy", [(0.0, 0.0, 0.0), (-0.0, 0.0, 0.0), (0.0, 0.0, -0.0), (0, 0, 0), (1e-300, 0.0, 0.0)])
def test_no_turn_is_the_formula_s_matrix_to_the_bit(rpy) -> None:
    from kr.geometry.transforms import matrix_from_rpy

    roll, pitch, yaw = (float(a) for a in rpy)
    cr, sr, cp, sp, cy, sy = (np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw))
    expected = np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                         [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr], [-sp, cp * sr, cp * cr]])
    got = matrix_from_rpy(rpy)
    assert got.tobytes() == expected.tobytes() and got.flags.writeable
