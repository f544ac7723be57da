"""Tests of kr.geometry.relation_check: each relation holds or says by how much it misses."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from kr.geometry.features import Feature, block_features, cylinder_features, feature_frame, place
from kr.geometry.relation_check import (
    UNCOMPUTABLE,
    check_against,
    check_fit,
    check_relation,
    check_thread,
    depth_range,
    face_gap,
    face_separation,
    insertion_depth,
    key_orientations,
    profile_misses,
)
from kr.geometry.tolerance import Tolerance
from kr.geometry.transforms import transform_from_xyz_rpy


def pose(xyz=(0, 0, 0), rpy_deg=(0, 0, 0)):
    return transform_from_xyz_rpy(xyz, np.radians(rpy_deg))


def top(size=(10, 10, 10), at=(0, 0, 0), rpy=(0, 0, 0)):
    return place(block_features("A", size)["top"], pose(at, rpy))


def bottom(size=(10, 10, 10), at=(0, 0, 10), rpy=(0, 0, 0)):
    return place(block_features("B", size)["bottom"], pose(at, rpy))


def hole(at=(0, 0, 0), axis=(0, 0, 1), radius=2.0, depth=10.0, through=False, rect=None, xdir=None, body=None):
    f = Feature("H", "H", "hole", feature_frame(at, axis, xdir), radius=None if rect else radius,
                rect=rect, depth=depth, through=through)
    return place(f, np.eye(4) if body is None else body)


def shaft(tip=(0, 0, -3), axis=(0, 0, -1), radius=2.0, length=8.0, rect=None, xdir=None, body=None):
    f = Feature("S", "S", "shaft", feature_frame(tip, axis, xdir), radius=None if rect else radius,
                rect=rect, length=length)
    return place(f, np.eye(4) if body is None else body)


class TestAgainst:
    """Coplanar faces, opposite outward normals, outlines that overlap."""

    def test_holds(self):
        """A block standing on another: no misses."""
        assert check_against(bottom(at=(2, 3, 10), rpy=(0, 0, 30)), top()) == []

    @pytest.mark.parametrize("b, misses", [
        (bottom(at=(0, 0, 10.5)), ["faces are 0.5 apart (must touch)"]),
        (place(block_features("B", (10, 10, 10))["top"], pose((0, 0, 0))),
         ["normals 180 degrees from opposite"]),
        (bottom(at=(0, 0, 10), rpy=(3, 0, 0)),
         ["faces are 0.006852 apart (must touch)", "normals 3 degrees from opposite"]),  # 5 (1 - cos 3)
        (bottom(at=(13, 0, 10)), ["faces do not overlap (outlines 3 apart in the contact plane)"]),
        (bottom(at=(13, 14, 10)), ["faces do not overlap (outlines 5 apart in the contact plane)"]),
        (bottom(at=(10, 0, 10)), ["faces meet only along an edge (they must overlap)"]),
    ], ids=["gap", "same-normal", "tilted", "apart", "apart-diagonally", "edge"])
    def test_misses_say_by_how_much(self, b, misses):
        """Each failed condition is one sentence with its distance or angle."""
        assert check_against(b, top()) == misses

    def test_misses_are_printed_to_the_tolerance_but_never_as_it(self):
        """A miss is rounded to the file's tolerance, yet one just past it does not print as the tolerance."""
        loose = Tolerance(linear=0.01)
        assert check_against(bottom(at=(0, 0, 10.0143)), top(), loose) == ["faces are 0.0143 apart (must touch)"]
        assert check_against(bottom(at=(0, 0, 10.123456789)), top(), loose) == ["faces are 0.123 apart (must touch)"]

    def test_face_gap_is_symmetric_in_the_worst_case(self):
        """The gap is the larger distance of either centre from the other's plane."""
        assert face_gap(bottom(at=(0, 0, 12)), top()) == pytest.approx(2.0)

    @given(st.floats(-20, 20), st.floats(-20, 20), st.floats(0, 90))
    def test_separation_of_rectangles(self, dx, dy, yaw):
        """Overlapping rectangles give a negative separation, apart ones a positive distance."""
        a, b = top(), bottom(at=(dx, dy, 10), rpy=(0, 0, yaw))
        sep = face_separation(a, b)
        centre_inside = abs(dx) < 5 and abs(dy) < 5
        if centre_inside:
            assert sep < 0
        far = np.hypot(dx, dy) > 5 * np.sqrt(2) * 2 + 1e-9
        if far:
            assert sep > 0
        assert sep == pytest.approx(face_separation(b, a), abs=1e-9) or sep < 0

    def test_separation_of_discs_and_rectangles(self):
        """Discs are exact circles: centre distance less the radii, or the distance to a rectangle."""
        disc = place(cylinder_features("C", 2, 10)["bottom"], pose((0, 0, 15)))
        disc_far = place(cylinder_features("C", 2, 10)["bottom"], pose((9, 0, 15)))
        disc_corner = place(cylinder_features("C", 2, 10)["bottom"], pose((8, 8, 15)))
        assert face_separation(top(size=(10, 10, 20)), disc) == pytest.approx(-7.0)
        assert face_separation(top(size=(10, 10, 20)), disc_far) == pytest.approx(2.0)
        assert face_separation(disc_corner, top(size=(10, 10, 20))) == pytest.approx(np.hypot(3, 3) - 2)
        other = place(cylinder_features("D", 3, 10)["top"], pose((6, 0, 5)))
        assert face_separation(disc, other) == pytest.approx(1.0)

    def test_an_unbounded_face_overlaps_everything(self):
        """A face with neither extent nor radius is a plane."""
        plane = place(Feature("P", "F", "face", feature_frame((0, 0, 0), (0, 0, 1))), np.eye(4))
        assert face_separation(plane, bottom(at=(1000, 0, 5))) == float("-inf")
        assert check_against(bottom(at=(1000, 0, 5)), plane) == []

    def test_tolerance_decides(self):
        """A gap below the linear tolerance is contact."""
        near = bottom(at=(0, 0, 10 + 1e-7))
        assert check_against(near, top()) == []
        assert check_against(near, top(), Tolerance(linear=1e-8)) == ["faces are 1e-07 apart (must touch)"]


class TestFit:
    """Coaxial and opposite axes, matching profiles, insertion depth in range."""

    def test_holds(self):
        """A shaft 3 into a hole 10 deep."""
        assert check_fit(shaft(), hole()) == []
        assert insertion_depth(shaft(), hole()) == pytest.approx(3.0)

    @pytest.mark.parametrize("s, h, misses", [
        (shaft(axis=(0, 0, 1)), hole(),
         ["axes 180 degrees from opposite (the shaft must point into the hole)"]),
        (shaft(tip=(0.5, 0, -3)), hole(), ["axes are 0.5 apart"]),
        (shaft(axis=(np.sin(np.radians(2)), 0, -np.cos(np.radians(2)))), hole(),
         ["axes 2 degrees from opposite (the shaft must point into the hole)", "axes are 0.104698 apart"]),
        (shaft(radius=2.5), hole(), ["the shaft's radius 2.5 exceeds the hole's 2 by 0.5"]),
        (shaft(rect=(2, 1)), hole(), ["profiles differ: the shaft is rectangular, the hole circular"]),
        (shaft(tip=(0, 0, 1)), hole(), ["the shaft's tip is 1 outside the hole's mouth"]),
        (shaft(tip=(0, 0, -11), length=20), hole(), ["insertion depth 11 exceeds the hole's depth 10"]),
    ], ids=["pointing-out", "offset", "tilted", "radii", "profiles", "outside", "too-deep-hole"])
    def test_misses_say_by_how_much(self, s, h, misses):
        """Each failed condition is one sentence with its distance or angle."""
        assert check_fit(s, h) == misses

    def test_a_short_shaft_sits_wholly_inside_a_long_hole(self):
        """The tip may be anywhere from the mouth to a blind hole's bottom, past the shaft's own length."""
        assert check_fit(shaft(tip=(0, 0, -9), length=8), hole()) == []
        assert check_fit(shaft(tip=(0, 0, -10), length=8), hole()) == []

    def test_through_hole_lets_the_shaft_pass_until_it_leaves(self):
        """Through a through hole 10 deep a shaft 20 long holds until its end passes the far mouth."""
        assert check_fit(shaft(tip=(0, 0, -25), length=20), hole(through=True)) == []
        assert check_fit(shaft(tip=(0, 0, -30), length=20), hole(through=True)) == []
        assert check_fit(shaft(tip=(0, 0, -31), length=20), hole(through=True)) == [
            "the shaft has passed out through the hole: its end is 1 beyond the far mouth "
            "(insertion depth 31, hole depth 10, shaft length 20)"]

    def test_through_hole_without_a_depth_has_no_end(self):
        """A through hole whose depth is not stated does not limit the depth."""
        assert check_fit(shaft(tip=(0, 0, -500), length=20), hole(through=True, depth=None)) == []

    def test_depth_range(self):
        """From the mouth to the bottom (blind), or until the shaft is out (through)."""
        s, h = shaft(length=8).feature, hole(depth=10).feature
        assert depth_range(s, h) == (0.0, 10.0)
        assert depth_range(s, hole(depth=10, through=True).feature) == (0.0, 18.0)
        assert depth_range(s, hole(depth=None, through=True).feature) == (0.0, np.inf)

    @pytest.mark.parametrize("s, ok", [
        (shaft(rect=(4, 2)), True),
        (shaft(rect=(4, 2), xdir=(-1, 0, 0)), True),           # a half turn
        (shaft(rect=(2, 4), xdir=(0, 1, 0)), True),            # the same rectangle, named the other way
        (shaft(rect=(4, 2), xdir=(0, 1, 0)), False),           # a quarter turn
    ], ids=["aligned", "half-turn", "turned-names", "quarter-turn"])
    def test_key_profiles_are_aligned_up_to_a_half_turn(self, s, ok):
        """Rectangles must be aligned; a half turn is the same key."""
        misses = check_fit(s, hole(rect=(4, 2)))
        assert (misses == []) == ok
        if not ok:
            assert misses == ["key profiles 90 degrees out of line"]

    def test_key_out_of_line_by_a_small_angle(self):
        """The miss names the angle to the nearest aligned position."""
        a = np.radians(5)
        s = shaft(rect=(4, 2), xdir=(np.cos(a), np.sin(a), 0))
        assert check_fit(s, hole(rect=(4, 2))) == ["key profiles 5 degrees out of line"]

    def test_key_sizes_differ(self):
        """Different rectangles cannot fit in any orientation: the nearer way round says by how much, per side."""
        assert check_fit(shaft(rect=(4.0, 3.0)), hole(rect=(4.0, 2.0))) == [
            "the shaft's height 3 exceeds the hole's 2 by 1"]
        assert check_fit(shaft(rect=(2.0, 4.5)), hole(rect=(4.0, 2.0))) == [
            "the shaft's height 4.5 exceeds the hole's width 4 by 0.5"]


class TestClearance:
    """A hole larger than its shaft, up to the clearance; a shaft larger than its hole, never."""

    def test_a_clearance_fit_holds(self):
        """A radius-4 bolt in a radius-4.5 hole: refused without clearance, holds with 0.5 or more."""
        s, h = shaft(radius=4.0), hole(radius=4.5)
        assert check_fit(s, h, clearance=0.0) == [
            "the hole's radius 4.5 exceeds the shaft's 4 by 0.5, more than the clearance 0 allows"]
        assert check_fit(s, h, clearance=0.5) == []
        assert check_fit(s, h, clearance=0.6) == []
        assert check_relation("fit", s, h, clearance=0.5) == []
        assert check_relation("thread", s, h, pitch=1.0, clearance=0.0) != []

    def test_a_shaft_larger_than_its_hole_is_refused_whatever_the_clearance(self):
        """Says by how much."""
        assert check_fit(shaft(radius=4.6), hole(radius=4.5), clearance=2.0) == [
            "the shaft's radius 4.6 exceeds the hole's 4.5 by 0.1"]

    def test_without_a_clearance_the_hole_is_not_bounded(self):
        """None: the sizes were held to their clearance when the relation was read."""
        assert check_fit(shaft(radius=1.0), hole(radius=4.5)) == []
        assert check_fit(shaft(radius=4.6), hole(radius=4.5)) != []

    def test_a_key_per_side(self):
        """Each side of a key against the side of the slot it lies along."""
        s, h = shaft(rect=(3.8, 2.0)), hole(rect=(4.0, 2.0))
        assert check_fit(s, h, clearance=0.0) == [
            "the hole's width 4 exceeds the shaft's 3.8 by 0.2, more than the clearance 0 allows"]
        assert check_fit(s, h, clearance=0.2) == []
        turned = shaft(rect=(2.0, 3.8), xdir=(0, 1, 0))
        assert check_fit(turned, h, clearance=0.2) == []
        assert check_fit(shaft(rect=(3.8, 2.0), xdir=(0, 1, 0)), h, clearance=0.2) == [
            "key profiles 90 degrees out of line"]

    def test_key_orientations(self):
        """A square key goes in both ways round; a clearance may let a narrow key in turned too."""
        square = shaft(rect=(2.0, 2.0)).feature
        assert key_orientations(square, hole(rect=(2.0, 2.0)).feature) == (True, True)
        assert key_orientations(shaft(rect=(4.0, 2.0)).feature, hole(rect=(4.0, 2.0)).feature, clearance=0.0) \
            == (True, False)
        assert key_orientations(shaft().feature, hole().feature) == (False, False)

    @given(shaft_r=st.floats(0.5, 50.0), gap=st.floats(-2.0, 5.0), clearance=st.floats(0.0, 3.0))
    def test_holds_exactly_when_the_gap_is_within_the_clearance(self, shaft_r, gap, clearance):
        """Away from the edges (by more than the tolerance) the fit holds iff 0 <= hole - shaft <= clearance."""
        tol = 1e-5
        assume(min(abs(gap), abs(gap - clearance)) > 2 * tol)
        misses = check_fit(shaft(radius=shaft_r), hole(radius=shaft_r + gap), clearance=clearance)
        assert (misses == []) == (0.0 <= gap <= clearance)

    def test_profile_misses_needs_no_pose(self):
        """The sizes alone: what the task reader asks before any motion."""
        assert profile_misses(shaft(radius=4.0).feature, hole(radius=4.5).feature, clearance=0.5) == []
        assert profile_misses(shaft(rect=(2, 1)).feature, hole().feature) == [
            "profiles differ: the shaft is rectangular, the hole circular"]

    def test_in_a_moved_body(self):
        """The check uses world frames: a hole in a turned, moved body."""
        body = pose((10, 0, 0), (90, 0, 0))  # local z -> world -y
        h = hole(body=body)
        s = shaft(tip=(10, 3, 0), axis=(0, 1, 0))
        assert check_fit(s, h) == []
        assert insertion_depth(s, h) == pytest.approx(3.0)


class TestThreadAndDispatch:
    """A thread is a circular fit with a pitch; check_relation picks the check by kind."""

    def test_thread(self):
        """Holds with a positive pitch; a key or a zero pitch does not."""
        assert check_thread(shaft(), hole(), 1.5) == []
        assert check_thread(shaft(), hole(), 0.0) == ["expected a positive pitch, got 0.0"]
        assert check_thread(shaft(rect=(4, 2)), hole(rect=(4, 2)), 1.0) == ["a thread needs circular profiles"]

    def test_dispatch(self):
        """against, fit, thread by name; anything else is an error."""
        assert check_relation("against", bottom(), top()) == []
        assert check_relation("fit", shaft(), hole()) == []
        assert check_relation("thread", shaft(), hole(), pitch=1.0) == []
        assert check_relation("thread", shaft(), hole()) == ["expected a positive pitch, got 0.0"]
        with pytest.raises(ValueError, match=r"expected a relation kind among 'against', 'fit', 'thread', got 'attached'"):
            check_relation("attached", shaft(), hole())


class TestOverflow:
    """Numbers too large to compute with are one clear miss, never a silent pass."""

    def test_against_far_away(self):
        """A face at 1e308 overflows: the relation cannot be checked."""
        assert check_against(bottom(at=(1e308, 0, 10)), top()) == [UNCOMPUTABLE]
        assert check_against(bottom(at=(-1e308, 0, 10)), top(at=(1e308, 0, 0))) == [UNCOMPUTABLE]

    def test_fit_far_away(self):
        """A shaft at 1e308 overflows likewise."""
        assert check_fit(shaft(tip=(1e308, 1e308, -3)), hole(at=(-1e308, 0, 0))) == [UNCOMPUTABLE]

    def test_degenerate_outline(self):
        """A face too small to have an area against a face is compared as a point, without nan."""
        dot = place(Feature("P", "F", "face", feature_frame((0, 0, 5), (0, 0, -1)), extent=(1e-300, 1e-300)),
                    np.eye(4))
        far = place(Feature("P", "F", "face", feature_frame((20, 0, 5), (0, 0, -1)), extent=(1e-300, 1e-300)),
                    np.eye(4))
        with np.errstate(over="raise", invalid="raise", divide="raise"):
            assert face_separation(far, dot) == pytest.approx(20.0)
            assert face_separation(top(), far) == pytest.approx(15.0)
