"""Tests of kr.geometry.transforms: URDF rpy, axis-angle, transform checks, inverse, composition, screws."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.geometry.tolerance import Tolerance
from kr.geometry.transforms import (
    IDENTITY,
    Screw,
    axis_angle_from_matrix,
    axis_angle_point_from_transform,
    check_transform,
    concat,
    invert_transform,
    matrix_from_axis_angle,
    matrix_from_rpy,
    rpy_from_matrix,
    transform_directions,
    transform_from,
    transform_from_axis_angle_point,
    transform_from_xyz_rpy,
    transform_points,
    unit_direction,
)

EPS = np.finfo(np.float64).eps


def Rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def Ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def Rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


finite = st.floats(-100.0, 100.0, allow_nan=False)
angles = st.floats(-np.pi, np.pi, allow_nan=False)
vectors = st.tuples(finite, finite, finite)
units = (st.tuples(st.floats(-1, 1), st.floats(-1, 1), st.floats(-1, 1))
         .map(np.array).filter(lambda v: np.linalg.norm(v) > 0.1).map(lambda v: v / np.linalg.norm(v)))
#: Angles near the two ends where naive formulas lose their digits, and in between.
screw_angles = st.one_of(
    st.floats(1e-12, 1e-6), st.floats(np.pi - 1e-6, np.pi), st.floats(1e-6, np.pi - 1e-6),
    st.sampled_from([1e-9, np.pi - 1e-9, np.pi, np.pi / 2]),
)


def rotation(axis, angle):
    return matrix_from_axis_angle(axis, angle)


def random_transform(rng):
    axis = rng.normal(size=3)
    return transform_from(matrix_from_axis_angle(axis / np.linalg.norm(axis), rng.uniform(0, np.pi)),
                          rng.uniform(-50, 50, 3))


class TestRpy:
    """URDF roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)."""

    @given(angles, angles, angles)
    def test_is_the_urdf_product(self, roll, pitch, yaw):
        """The matrix is Rz(yaw) @ Ry(pitch) @ Rx(roll)."""
        assert np.allclose(matrix_from_rpy([roll, pitch, yaw]), Rz(yaw) @ Ry(pitch) @ Rx(roll), atol=1e-15)

    def test_yaw_quarter_turn_takes_x_to_y(self):
        """A yaw of 90 degrees maps x to y (right-handed, about z)."""
        assert np.allclose(matrix_from_rpy([0, 0, np.pi / 2]) @ [1, 0, 0], [0, 1, 0], atol=1e-15)

    def test_roll_then_pitch_order(self):
        """Roll is applied first: roll 90 takes y to z, then pitch 90 takes z to x."""
        R = matrix_from_rpy([np.pi / 2, np.pi / 2, 0])
        assert np.allclose(R @ [0, 1, 0], Ry(np.pi / 2) @ Rx(np.pi / 2) @ [0, 1, 0], atol=1e-15)
        assert np.allclose(R @ [0, 1, 0], [1, 0, 0], atol=1e-15)

    @given(angles, st.floats(-1.5, 1.5), angles)
    def test_round_trip_away_from_gimbal_lock(self, roll, pitch, yaw):
        """rpy_from_matrix gives back the angles (up to the +-pi seam)."""
        rpy = rpy_from_matrix(matrix_from_rpy([roll, pitch, yaw]))
        assert np.allclose(matrix_from_rpy(rpy), matrix_from_rpy([roll, pitch, yaw]), atol=1e-12)
        assert abs(rpy[1] - pitch) < 1e-9
        assert -np.pi / 2 <= rpy[1] <= np.pi / 2

    @pytest.mark.parametrize("pitch", [np.pi / 2, -np.pi / 2], ids=["+90", "-90"])
    @given(roll=angles, yaw=angles)
    def test_gimbal_lock_reproduces_the_rotation(self, pitch, roll, yaw):
        """At pitch +-90 degrees roll is 0 and the rotation is still the same."""
        R = matrix_from_rpy([roll, pitch, yaw])
        rpy = rpy_from_matrix(R)
        assert rpy[0] == 0.0
        assert np.allclose(matrix_from_rpy(rpy), R, atol=1e-12)

    def test_wrong_length_is_refused(self):
        """rpy needs exactly three numbers."""
        with pytest.raises(ValueError, match=r"expected rpy of 3 numbers, got shape \(2,\)"):
            matrix_from_rpy([0, 1])


class TestUnitDirection:
    """Directions normalised without overflow."""

    def test_normalises(self):
        """Any finite non-zero vector, huge components too."""
        assert np.allclose(unit_direction([0, 3, 4]), [0, 0.6, 0.8])
        with np.errstate(over="raise", invalid="raise"):
            assert np.allclose(unit_direction([1e308, 1e308, 0]), [np.sqrt(0.5), np.sqrt(0.5), 0])

    @pytest.mark.parametrize("v, message", [
        ([0, 0, 0], r"expected a non-zero vector, got \[0.0, 0.0, 0.0\]"),
        ([1e-7, 0, 0], r"expected a non-zero vector"),
        ([np.inf, 0, 0], r"expected a direction of finite numbers, got \[inf, 0.0, 0.0\]"),
        ([1, 2], r"expected a direction of 3 numbers, got shape \(2,\)"),
    ], ids=["zero", "tiny", "inf", "short"])
    def test_refuses(self, v, message):
        """Zero (within the linear tolerance), non-finite and wrong-length vectors are errors."""
        with pytest.raises(ValueError, match=message):
            unit_direction(v)


class TestAxisAngle:
    """Rotation matrices and their axis and angle, exact near 0 and 180 degrees."""

    @given(units, st.floats(0.0, np.pi))
    def test_is_a_rotation(self, axis, angle):
        """Rodrigues gives an orthonormal matrix with determinant 1 that fixes the axis."""
        R = rotation(axis, angle)
        assert np.allclose(R.T @ R, np.eye(3), atol=1e-15)
        assert np.isclose(np.linalg.det(R), 1.0)
        assert np.allclose(R @ axis, axis, atol=1e-15)

    @given(units, screw_angles)
    def test_round_trip(self, axis, angle):
        """axis_angle_from_matrix(matrix_from_axis_angle(a, t)) == (a, t), to rounding, at both ends."""
        got_axis, got_angle = axis_angle_from_matrix(rotation(axis, angle))
        assert abs(got_angle - angle) <= 8 * EPS * angle
        if angle < np.pi - 1e-12:
            assert np.allclose(got_axis, axis, atol=1e-14)
        else:
            assert np.allclose(abs(np.dot(got_axis, axis)), 1.0, atol=1e-14)

    @pytest.mark.parametrize("angle", [1e-9, np.pi - 1e-9], ids=["1e-9", "pi-1e-9"])
    def test_the_two_ends(self, angle):
        """At 1e-9 the angle keeps its relative digits; at pi - 1e-9 the axis keeps its sign."""
        axis = np.array([2.0, -3.0, 6.0]) / 7.0
        got_axis, got_angle = axis_angle_from_matrix(rotation(axis, angle))
        assert abs(got_angle - angle) <= 4 * EPS * angle
        assert np.allclose(got_axis, axis, atol=1e-14)
        # A naive arccos of the trace is off by far more here.
        naive = float(np.arccos(np.clip((np.trace(rotation(axis, angle)) - 1) / 2, -1, 1)))
        assert abs(got_angle - angle) < abs(naive - angle) or abs(naive - angle) < 1e-15

    def test_identity_has_no_axis(self):
        """No rotation: axis None, angle 0."""
        assert axis_angle_from_matrix(np.eye(3)) == (None, 0.0)

    @pytest.mark.parametrize("axis", [[1, 0, 0], [0, -1, 0], [0, 0, -1], [1, -1, 0]], ids=str)
    def test_half_turn_axis_has_a_positive_largest_component(self, axis):
        """At exactly pi the axis sign is a convention: its largest component positive."""
        a = np.array(axis, float) / np.linalg.norm(axis)
        R = rotation(a, np.pi)
        R = (R + R.T) / 2  # exactly symmetric: no skew part to choose the sign from
        got, angle = axis_angle_from_matrix(R)
        assert angle == pytest.approx(np.pi)
        assert np.allclose(abs(got), abs(a), atol=1e-15)
        assert got[np.argmax(np.abs(got))] > 0


class TestTransforms:
    """Building, checking, inverting and composing 4x4 transforms."""

    def test_from_xyz_rpy(self):
        """Translation in the last column, URDF rotation in the block, last row 0 0 0 1."""
        m = transform_from_xyz_rpy([1, 2, 3], [0, 0, np.pi / 2])
        assert m.dtype == np.float64 and m.shape == (4, 4)
        assert np.allclose(m[:3, 3], [1, 2, 3]) and np.allclose(m[3], [0, 0, 0, 1])
        assert np.allclose(transform_points(m, [1, 0, 0]), [1, 3, 3])
        assert np.array_equal(transform_from_xyz_rpy(), np.eye(4))

    def test_identity_is_read_only(self):
        """IDENTITY cannot be changed by accident."""
        with pytest.raises(ValueError):
            IDENTITY[0, 0] = 2.0

    def test_inverse_and_composition(self):
        """A2B then B2A is the identity; concat applies its first argument first."""
        rng = np.random.default_rng(0)
        for _ in range(50):
            A2B, B2C = random_transform(rng), random_transform(rng)
            assert np.allclose(concat(A2B, invert_transform(A2B)), np.eye(4), atol=1e-12)
            assert np.allclose(invert_transform(A2B) @ A2B, np.eye(4), atol=1e-12)
            assert np.allclose(concat(A2B, B2C), B2C @ A2B)
            p = rng.uniform(-10, 10, 3)
            assert np.allclose(transform_points(concat(A2B, B2C), p),
                               transform_points(B2C, transform_points(A2B, p)))
        assert np.array_equal(concat(), np.eye(4))

    def test_points_and_directions(self):
        """Points are moved by the translation, directions only rotated; (n, 3) works row by row."""
        m = transform_from_xyz_rpy([10, 0, 0], [0, 0, np.pi / 2])
        pts = np.array([[1.0, 0, 0], [0, 1.0, 0]])
        assert np.allclose(transform_points(m, pts), [[10, 1, 0], [9, 0, 0]])
        assert np.allclose(transform_directions(m, pts), [[0, 1, 0], [-1, 0, 0]])

    def test_check_transform_accepts_and_copies(self):
        """A rigid transform comes back as a float64 copy with an exact last row."""
        m = transform_from_xyz_rpy([1, 2, 3], [0.1, 0.2, 0.3]).tolist()
        m[3] = [0, 0, 0, 1 + 1e-9]
        got = check_transform(m)
        assert got.dtype == np.float64 and np.array_equal(got[3], [0, 0, 0, 1])

    @pytest.mark.parametrize("m, message", [
        (np.eye(3), r"expected a 4x4 matrix, got shape \(3, 3\)"),
        (np.full((4, 4), np.nan), r"expected finite numbers in the matrix, got inf or nan"),
        ([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1]],
         r"expected last row \[0, 0, 0, 1\], got \[0.0, 0.0, 1.0, 1.0\]"),
        ([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1.1, 0], [0, 0, 0, 1]],
         r"expected an orthonormal rotation part, got one off by 0.21 \(R\^T R - I\)"),
        ([[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
         r"expected a rotation \(determinant \+1\), got a reflection \(determinant -1\)"),
    ], ids=["shape", "nan", "last-row", "not-orthonormal", "reflection"])
    def test_check_transform_refuses(self, m, message):
        """Each way of not being a rigid transform has its own message."""
        with pytest.raises(ValueError, match=message):
            check_transform(m)

    def test_check_transform_uses_the_tolerance(self):
        """A rotation a little off is accepted under a looser angular tolerance only."""
        m = np.eye(4)
        m[0, 0] = 1 + 1e-5
        with pytest.raises(ValueError, match="off by 2e-05"):
            check_transform(m)
        assert check_transform(m, Tolerance(angular=1e-4))[0, 0] == 1 + 1e-5


class TestScrew:
    """A rigid motion as a rotation about an axis through a point, then a translation."""

    def test_docstring_case(self):
        """A quarter turn about z plus x = 10 is a quarter turn about the line through (5, 5)."""
        s = axis_angle_point_from_transform(transform_from(rotation([0, 0, 1], np.pi / 2), [10, 0, 0]))
        assert isinstance(s, Screw)
        assert np.allclose(s.axis, [0, 0, 1]) and s.angle == pytest.approx(np.pi / 2)
        assert np.allclose(s.point, [5, 5, 0]) and np.allclose(s.translation, 0, atol=1e-12)

    def test_pure_translation(self):
        """No rotation: axis and point None, the translation as given."""
        s = axis_angle_point_from_transform(transform_from(np.eye(3), [1, 2, 3]))
        assert s.axis is None and s.point is None and s.angle == 0.0
        assert np.array_equal(s.translation, [1, 2, 3])

    def test_tolerance_drops_noise_rotations(self):
        """With a tolerance a rotation below it counts as none (no axis far away)."""
        m = transform_from(rotation([0, 0, 1], 1e-9), [1, 0, 0])
        assert axis_angle_point_from_transform(m).axis is not None
        s = axis_angle_point_from_transform(m, Tolerance())
        assert s.axis is None and np.array_equal(s.translation, [1, 0, 0])

    @settings(max_examples=60)
    @given(units, screw_angles, vectors, finite)
    def test_motion_round_trip_is_exact(self, axis, angle, point, slide):
        """matrix -> screw -> matrix reproduces the motion to rounding, at every angle."""
        m = transform_from_axis_angle_point(axis, angle, point, slide * axis)
        s = axis_angle_point_from_transform(m)
        back = transform_from_axis_angle_point(s.axis, s.angle, s.point, s.translation)
        assert np.allclose(back, m, rtol=0, atol=64 * EPS * (1 + np.abs(m).max()))

    @settings(max_examples=60)
    @given(units, screw_angles, vectors, finite)
    def test_screw_round_trip(self, axis, angle, point, slide):
        """screw -> matrix -> screw gives the axis, angle and slide back; the point as well as
        the matrix determines it (to rounding / angle near 0, exactly near pi)."""
        p = np.array(point) - np.dot(point, axis) * axis  # the foot of the axis from the origin
        m = transform_from_axis_angle_point(axis, angle, p, slide * axis)
        s = axis_angle_point_from_transform(m)
        scale = 1.0 + np.linalg.norm(p) + abs(slide)
        sign = 1.0 if np.dot(s.axis, axis) > 0 else -1.0
        assert np.allclose(sign * s.axis, axis, atol=1e-13)
        assert sign == 1.0 or angle == np.pi  # only a half turn has no preferred axis sign
        assert abs(s.angle - angle) <= 8 * EPS * angle
        assert np.allclose(s.translation, slide * axis, rtol=0, atol=16 * EPS * scale)
        assert abs(np.dot(s.point, s.axis)) <= 1e-9 * (1 + np.linalg.norm(s.point))
        # The matrix holds the axis position only in (I - R) p, of size ~angle |p|: the
        # point is as exact as that allows (to rounding near pi, to eps / angle near 0).
        assert np.linalg.norm(s.point - p) <= 64 * EPS * scale / min(angle, 1.0)

    @pytest.mark.parametrize("angle", [1e-9, np.pi - 1e-9, np.pi], ids=["1e-9", "pi-1e-9", "pi"])
    def test_the_two_ends(self, angle):
        """At 1e-9 and at pi - 1e-9 and pi: the angle and axis exact, the motion reproduced."""
        axis = np.array([2.0, 3.0, 6.0]) / 7.0
        p = np.array([10.0, -4.0, 0.0])
        p -= np.dot(p, axis) * axis
        m = transform_from_axis_angle_point(axis, angle, p, 5.0 * axis)
        s = axis_angle_point_from_transform(m)
        assert abs(s.angle - angle) <= 4 * EPS * angle
        assert np.allclose(abs(np.dot(s.axis, axis)), 1.0, atol=1e-15)
        assert np.allclose(transform_from_axis_angle_point(s.axis, s.angle, s.point, s.translation), m,
                           rtol=0, atol=1e-13)
        if angle > 1.0:
            assert np.allclose(s.point, p, atol=1e-12)

    def test_rotation_about_a_point_keeps_the_point(self):
        """The point on the axis does not move; points off it turn about it."""
        m = transform_from_axis_angle_point([0, 0, 1], np.pi / 2, [5, 0, 0])
        assert np.allclose(transform_points(m, [5, 0, 7]), [5, 0, 7])
        assert np.allclose(transform_points(m, [6, 0, 0]), [5, 1, 0])

    def test_no_axis_and_no_point(self):
        """axis None is a pure translation; point None is the origin."""
        assert np.array_equal(transform_from_axis_angle_point(None, 1.0, None, [1, 2, 3])[:3, 3], [1, 2, 3])
        assert np.allclose(transform_from_axis_angle_point([0, 0, 1], np.pi)[:3, 3], 0)
