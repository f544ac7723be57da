"""Tests of kr.geometry.features: feature frames, the shapes' built-in features, world frames from the body pose."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kr.geometry.features import (
    Feature,
    block_features,
    cylinder_features,
    feature_frame,
    place,
    sphere_features,
)
from kr.geometry.transforms import transform_from_xyz_rpy

angles = st.floats(-np.pi, np.pi, allow_nan=False)
coords = st.floats(-100, 100, allow_nan=False)


class TestFeatureFrame:
    """A frame from ``at``, the axis and an optional ``xdir``."""

    def test_default_xdir_is_the_body_x_axis(self):
        """With the axis along z, x is the body's x axis."""
        f = feature_frame([1, 2, 3], [0, 0, 5])
        assert np.allclose(f[:3, :3], np.eye(3)) and np.allclose(f[:3, 3], [1, 2, 3])

    @pytest.mark.parametrize("axis", [[1, 0, 0], [-2, 0, 0]], ids=["+x", "-x"])
    def test_default_xdir_is_y_when_the_axis_is_along_x(self, axis):
        """With the axis along x, x is the body's y axis."""
        f = feature_frame([0, 0, 0], axis)
        assert np.allclose(f[:3, 0], [0, 1, 0])
        assert np.allclose(f[:3, 2], np.sign(axis[0]) * np.array([1, 0, 0]))

    def test_default_xdir_is_made_perpendicular(self):
        """An oblique axis gets the body's x projected off it."""
        f = feature_frame([0, 0, 0], [3, 0, 4])
        assert np.allclose(f[:3, 2], [0.6, 0, 0.8])
        assert np.allclose(f[:3, 0], [0.8, 0, -0.6])

    @given(st.tuples(coords, coords, coords).filter(lambda v: np.linalg.norm(v) > 1e-3))
    def test_is_a_right_handed_orthonormal_frame(self, axis):
        """Whatever the axis, the frame is a rotation with z along the (normalised) axis."""
        f = feature_frame([0, 0, 0], axis)
        R = f[:3, :3]
        assert np.allclose(R.T @ R, np.eye(3), atol=1e-12)
        assert np.isclose(np.linalg.det(R), 1.0)
        assert np.allclose(R[:, 2], np.array(axis) / np.linalg.norm(axis))

    @pytest.mark.parametrize("axis", [(65.5, 0.015625, 0.0), (1.0, 2e-6, 0.0), (1.0, 0.0, -3e-6)], ids=str)
    def test_axis_nearly_along_x_keeps_an_exact_frame(self, axis):
        """Just off x, the body's x is projected off the axis without losing orthogonality."""
        f = feature_frame([0, 0, 0], axis)
        R = f[:3, :3]
        assert np.abs(R.T @ R - np.eye(3)).max() <= 4e-16
        assert abs(np.dot(R[:, 0], [1, 0, 0])) < 1e-3  # mostly perpendicular to the body's x

    def test_given_xdir_is_kept(self):
        """An xdir at right angles is normalised and used."""
        f = feature_frame([0, 0, 0], [0, 0, 1], [0, 2, 0])
        assert np.allclose(f[:3, 0], [0, 1, 0]) and np.allclose(f[:3, 1], [-1, 0, 0])

    @pytest.mark.parametrize("axis, xdir, message", [
        ([0, 0, 0], None, r"expected a non-zero vector, got \[0.0, 0.0, 0.0\]"),
        ([0, 0, 1], [0, 0, 0], r"expected a non-zero vector, got \[0.0, 0.0, 0.0\]"),
        ([0, 0, 1], [1, 0, 1], r"expected xdir at right angles to the axis \(0, 0, 1\), got \(1, 0, 1\)$"),
    ], ids=["zero-axis", "zero-xdir", "oblique-xdir"])
    def test_refuses(self, axis, xdir, message):
        """Zero vectors and an xdir not at right angles are errors."""
        with pytest.raises(ValueError, match=message):
            feature_frame([0, 0, 0], axis, xdir)


class TestBuiltins:
    """The faces of a block and the faces and shaft of a cylinder."""

    @pytest.mark.parametrize("name, origin, normal, extent", [
        ("right", [5, 0, 0], [1, 0, 0], (2, 1.5)),
        ("left", [-5, 0, 0], [-1, 0, 0], (2, 1.5)),
        ("back", [0, 2, 0], [0, 1, 0], (5, 1.5)),
        ("front", [0, -2, 0], [0, -1, 0], (5, 1.5)),
        ("top", [0, 0, 1.5], [0, 0, 1], (5, 2)),
        ("bottom", [0, 0, -1.5], [0, 0, -1], (5, 2)),
    ], ids=lambda v: v if isinstance(v, str) else None)
    def test_block_faces(self, name, origin, normal, extent):
        """Each face: its centre, outward normal and half-extents along its x and y."""
        f = block_features("B", [10, 4, 3])[name]
        assert (f.object, f.name, f.kind, f.builtin, f.ref) == ("B", name, "face", True, f"B.{name}")
        assert np.allclose(f.origin, origin) and np.allclose(f.axis, normal)
        assert f.extent == extent and f.profile is None
        # The extents are measured along the frame's own x and y.
        ends = f.origin + extent[0] * f.xdir + extent[1] * np.cross(f.axis, f.xdir)
        assert np.allclose(np.abs(ends), [5, 2, 1.5])

    def test_block_has_exactly_six_faces(self):
        """No other built-in features."""
        assert list(block_features("B", [1, 1, 1])) == ["right", "left", "back", "front", "top", "bottom"]

    def test_cylinder_features(self):
        """End discs, a shaft whose tip is the bottom centre, pointing out of it (-z), and the side."""
        fs = cylinder_features("S", 3, 30)
        assert list(fs) == ["top", "bottom", "shaft", "side"]
        assert np.allclose(fs["top"].origin, [0, 0, 15]) and np.allclose(fs["top"].axis, [0, 0, 1])
        assert fs["top"].radius == 3 and fs["top"].extent is None
        assert np.allclose(fs["bottom"].origin, [0, 0, -15]) and np.allclose(fs["bottom"].axis, [0, 0, -1])
        shaft = fs["shaft"]
        assert (shaft.kind, shaft.radius, shaft.length, shaft.profile) == ("shaft", 3, 30, "circle")
        assert np.allclose(shaft.origin, [0, 0, -15]) and np.allclose(shaft.axis, [0, 0, -1])
        assert not any(fs[name].is_curved for name in ("top", "bottom", "shaft"))

    def test_cylinder_side_is_a_curved_face_about_the_axis(self):
        """The side: a face on a cylinder surface, its frame at the centre along the axis, radius and length."""
        side = cylinder_features("S", 3, 30)["side"]
        assert (side.kind, side.surface, side.is_curved, side.builtin) == ("face", "cylinder", True, True)
        assert (side.radius, side.length, side.extent, side.profile) == (3, 30, None, None)
        assert np.allclose(side.origin, [0, 0, 0]) and np.allclose(side.axis, [0, 0, 1])

    def test_sphere_has_its_surface(self):
        """A sphere brings one feature, its surface: a curved face at the centre with the radius."""
        fs = sphere_features("BALL", 12.5)
        assert list(fs) == ["surface"]
        surface = fs["surface"]
        assert (surface.kind, surface.surface, surface.radius, surface.builtin) == ("face", "sphere", 12.5, True)
        assert np.allclose(surface.origin, [0, 0, 0])

    def test_only_a_face_may_be_curved(self):
        """A surface other than a plane, a cylinder or a sphere, or a curved hole, is refused."""
        with pytest.raises(ValueError, match="surface"):
            Feature("B", "H", "hole", feature_frame([0, 0, 1], [0, 0, 1]), radius=1.0, depth=1.0, surface="sphere")
        with pytest.raises(ValueError, match="surface"):
            Feature("B", "F", "face", feature_frame([0, 0, 1], [0, 0, 1]), surface="cone")


class TestFeatureValue:
    """Features compare by value and cannot be changed after creation."""

    def test_equality_by_value(self):
        """Equal data, equal features; source and mark do not count."""
        a = Feature("B", "H", "hole", feature_frame([0, 0, 1], [0, 0, 1]), radius=2.0, depth=3.0, mark="x")
        b = Feature("B", "H", "hole", feature_frame([0, 0, 1], [0, 0, 1]), radius=2.0, depth=3.0,
                    source=((0, 0, 1), (0, 0, 1), None))
        c = Feature("B", "H", "hole", feature_frame([0, 0, 1], [0, 0, 1]), radius=2.0, depth=4.0)
        assert a == b and a != c
        assert a != "B.H"

    def test_frame_is_read_only(self):
        """The frame array is frozen and a copy of what was given."""
        frame = feature_frame([0, 0, 1], [0, 0, 1])
        f = Feature("B", "H", "hole", frame, radius=1.0, depth=1.0)
        frame[0, 3] = 99.0
        assert f.feature2body[0, 3] == 0.0
        with pytest.raises(ValueError):
            f.feature2body[0, 3] = 1.0

    def test_rect_profile(self):
        """A feature with ``rect`` is a key."""
        f = Feature("B", "K", "shaft", np.eye(4), rect=(4.0, 2.0), length=5.0)
        assert f.profile == "rect"


class TestPlace:
    """World frames are derived from the body's pose each time, not stored."""

    @given(coords, coords, coords, angles, angles, angles)
    def test_world_frame_is_pose_times_feature_frame(self, x, y, z, roll, pitch, yaw):
        """feature2world = body2world @ feature2body; origin, axis, xdir, ydir follow."""
        body2world = transform_from_xyz_rpy([x, y, z], [roll, pitch, yaw])
        f = block_features("B", [10, 4, 6])["top"]
        p = place(f, body2world)
        assert np.allclose(p.feature2world, body2world @ f.feature2body)
        assert np.allclose(p.origin, body2world[:3, :3] @ [0, 0, 3] + [x, y, z])
        assert np.allclose(p.axis, body2world[:3, 2])
        assert np.allclose(p.xdir, body2world[:3, 0]) and np.allclose(p.ydir, body2world[:3, 1])
        assert p.feature is f

    def test_moving_the_body_moves_the_feature(self):
        """A new pose gives a new world frame; the feature itself is unchanged."""
        f = cylinder_features("S", 1, 10)["shaft"]
        before = place(f, np.eye(4)).origin.copy()
        after = place(f, transform_from_xyz_rpy([0, 0, 7])).origin
        assert np.allclose(after - before, [0, 0, 7])
        assert np.allclose(f.origin, [0, 0, -5])
