"""Tests of kr.motion.establish and kr.geometry.overlap: REL-ESTABLISH motions, loop errors and the progress order."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.errors import KRError, NoOverlapError
from kr.geometry.features import Feature, PlacedFeature, block_features, cylinder_features, feature_frame, place
from kr.geometry.overlap import overlap_shift
from kr.geometry.relation_check import check_against, check_fit, face_separation, insertion_depth
from kr.geometry.tolerance import DEFAULT, Tolerance, angle_between
from kr.geometry.transforms import axis_angle_from_matrix, transform_from_axis_angle_point, transform_from_xyz_rpy
from kr.motion.establish import (
    RefusedError,
    against_motion,
    insert_motion,
    is_progress,
    is_smaller,
    loop_error,
    motion_measure,
    relation_motion,
)

TOL = DEFAULT
B1 = block_features("B1", [40, 40, 10])
B2 = block_features("B2", [10, 10, 10])
TABLE = place(B1["top"], np.eye(4))


def moved(M: np.ndarray, f: PlacedFeature) -> PlacedFeature:
    return PlacedFeature(f.feature, M @ f.feature2world)


def rotation_angle(M: np.ndarray) -> float:
    return axis_angle_from_matrix(M[:3, :3])[1]


def hole(name="H1", at=(0, 0, 5), axis=(0, 0, 1), depth=8.0, radius=3.0, rect=None, through=False, xdir=None,
         obj="B3"):
    return Feature(obj, name, "hole", feature_frame(at, axis, xdir), radius=None if rect else radius,
                   rect=rect, depth=depth, through=through)


def shaft(name="S", at=(0, 0, 0), axis=(0, 0, -1), length=12.0, radius=3.0, rect=None, xdir=None, obj="P1"):
    return Feature(obj, name, "shaft", feature_frame(at, axis, xdir), radius=None if rect else radius,
                   rect=rect, length=length)


class TestAgainst:
    """Putting a face against another (paper Fig. 5, 6)."""

    def test_block_lowered_onto_table(self):
        """B2 above B1 comes straight down: a translation along the table's normal only."""
        bottom = place(B2["bottom"], transform_from_xyz_rpy([3, -2, 30]))
        M = against_motion(bottom, TABLE)
        assert np.allclose(M, transform_from_xyz_rpy([0, 0, -20]))
        assert check_against(moved(M, bottom), TABLE) == []

    def test_free_motion_not_spent(self):
        """Rotation about the normal and in-plane position are kept when the faces overlap."""
        pose = transform_from_xyz_rpy([12, 7, 40], [0, 0, np.radians(33)])
        bottom = place(B2["bottom"], pose)
        M = against_motion(bottom, TABLE)
        assert rotation_angle(M) == pytest.approx(0.0, abs=1e-12)
        assert np.allclose(M[:3, 3], [0, 0, -30])

    def test_tilted_face_turned_by_the_least_angle(self):
        """A tilted block turns by exactly the angle between the normals, about the face centre."""
        pose = transform_from_xyz_rpy([0, 0, 30], [0.4, -0.3, 1.0])
        bottom = place(B2["bottom"], pose)
        M = against_motion(bottom, TABLE)
        assert rotation_angle(M) == pytest.approx(angle_between(bottom.axis, -TABLE.axis), abs=1e-12)
        after = moved(M, bottom)
        assert check_against(after, TABLE) == []
        # turning about the face centre: it moves straight down the table's normal
        assert np.allclose(after.origin[:2], bottom.origin[:2])

    def test_half_turn_flip(self):
        """A face pointing the same way as the fixed one is flipped half a turn about its own x axis."""
        top = place(B2["top"], transform_from_xyz_rpy([0, 0, 30]))
        M = against_motion(top, TABLE)
        assert rotation_angle(M) == pytest.approx(np.pi)
        axis, _ = axis_angle_from_matrix(M[:3, :3])
        assert abs(float(np.dot(axis, top.xdir))) == pytest.approx(1.0)
        assert check_against(moved(M, top), TABLE) == []
        assert np.array_equal(M, against_motion(top, TABLE))

    def test_nearly_half_turn(self):
        """Normals a hair from the same direction still end exactly opposite."""
        top = place(B2["top"], transform_from_xyz_rpy([0, 0, 30], [1e-9, 0, 0]))
        M = against_motion(top, TABLE)
        assert check_against(moved(M, top), TABLE) == []

    def test_side_against_side(self):
        """Fig. 6: B2's left face put against B3's right face, with perpendicular normals in play."""
        b3 = block_features("B3", [10, 40, 40])
        right = place(b3["right"], transform_from_xyz_rpy([-30, 0, 25]))
        left = place(B2["left"], transform_from_xyz_rpy([0, 0, 10]))
        M = against_motion(left, right)
        assert np.allclose(M, transform_from_xyz_rpy([-20, 0, 0]))
        assert check_against(moved(M, left), right) == []

    def test_slide_when_faces_would_not_overlap(self):
        """Off to the side, the block slides the least distance that makes the faces overlap."""
        bottom = place(B2["bottom"], transform_from_xyz_rpy([100, 0, 30]))
        M = against_motion(bottom, TABLE)
        # the moving face's edge must come 2 tol.linear inside the table's edge at x = 20
        assert M[0, 3] == pytest.approx(-(75.0 + 2 * TOL.linear), abs=1e-12)
        assert M[1, 3] == pytest.approx(0.0, abs=1e-12)
        after = moved(M, bottom)
        assert check_against(after, TABLE) == []
        assert face_separation(after, TABLE) == pytest.approx(-2 * TOL.linear, abs=1e-12)

    def test_slide_to_corner(self):
        """Beyond a corner the slide goes diagonally to the nearest overlapping position."""
        bottom = place(B2["bottom"], transform_from_xyz_rpy([100, 60, 30]))
        M = against_motion(bottom, TABLE, overlap=1.0)
        assert np.allclose(M[:3, 3], [-(75 + 1), -(35 + 1), -20])

    def test_disc_against_rectangle(self):
        """A cylinder's end (a disc) slides towards the table to overlap by the depth asked."""
        cyl = cylinder_features("C", 5, 20)
        end = place(cyl["bottom"], transform_from_xyz_rpy([50, 0, 30]))
        M = against_motion(end, TABLE, overlap=2.0)
        after = moved(M, end)
        assert face_separation(after, TABLE) == pytest.approx(-2.0)
        assert np.allclose(M[:3, 3], [-(50 - 20 - 5 + 2), 0, -15])

    def test_rectangle_against_disc(self):
        """A block face moved onto a cylinder's end (the disc is the fixed face)."""
        cyl = cylinder_features("C", 5, 20)
        end = place(cyl["top"], np.eye(4))
        bottom = place(B2["bottom"], transform_from_xyz_rpy([30, 0, 40]))
        M = against_motion(bottom, end, overlap=1.0)
        after = moved(M, bottom)
        assert check_against(after, end) == []
        assert face_separation(after, end) == pytest.approx(-1.0)

    def test_disc_against_disc(self):
        """Two discs: the slide is along the line of centres."""
        cyl = cylinder_features("C", 5, 20)
        fixed = place(cyl["top"], np.eye(4))
        moving = place(cylinder_features("D", 2, 4)["bottom"], transform_from_xyz_rpy([0, 20, 30]))
        M = against_motion(moving, fixed, overlap=0.5)
        assert np.allclose(M[:3, 3], [0, -(20 - 7 + 0.5), -18])

    def test_overlap_deeper_than_faces_refused(self):
        """Faces too small to overlap as deeply as asked are refused."""
        bottom = place(B2["bottom"], transform_from_xyz_rpy([0, 0, 30]))
        with pytest.raises(RefusedError, match="too small to overlap"):
            against_motion(bottom, TABLE, overlap=50.0)

    def test_wrong_kind_refused(self):
        """Only faces can be put against each other."""
        peg = place(cylinder_features("P", 3, 10)["shaft"], np.eye(4))
        with pytest.raises(RefusedError, match="expected the moving feature to be a face, got the shaft P.shaft"):
            against_motion(peg, TABLE)
        assert issubclass(RefusedError, KRError)


class TestInsert:
    """Inserting a shaft into a hole (paper Fig. 10, 11)."""

    def hole_at(self, **kw) -> PlacedFeature:
        return place(hole(**kw), transform_from_xyz_rpy([5, 5, 0]))

    def test_peg_inserted_to_default_depth(self):
        """The default depth is the smaller of the hole's depth and the shaft's length."""
        h = self.hole_at(depth=8.0)
        peg = place(cylinder_features("P", 3, 12)["shaft"], transform_from_xyz_rpy([30, -4, 40], [0.3, 0.2, 0.1]))
        M = insert_motion(peg, h)
        after = moved(M, peg)
        assert check_fit(after, h) == []
        assert insertion_depth(after, h) == pytest.approx(8.0)
        assert rotation_angle(M) == pytest.approx(angle_between(peg.axis, -h.axis), abs=1e-12)

    def test_shorter_shaft_limits_default_depth(self):
        """A shaft shorter than the hole goes in its full length."""
        h = self.hole_at(depth=20.0)
        peg = place(cylinder_features("P", 3, 12)["shaft"], transform_from_xyz_rpy([0, 0, 40]))
        assert insertion_depth(moved(insert_motion(peg, h), peg), h) == pytest.approx(12.0)

    def test_depth_asked(self):
        """An explicit depth is honoured, and the rotation about a round axis is not spent."""
        h = self.hole_at()
        peg = place(cylinder_features("P", 3, 12)["shaft"], transform_from_xyz_rpy([0, 0, 40], [0, 0, 1.1]))
        M = insert_motion(peg, h, depth=2.5)
        assert insertion_depth(moved(M, peg), h) == pytest.approx(2.5)
        assert rotation_angle(M) == pytest.approx(0.0, abs=1e-12)

    @pytest.mark.parametrize(
        "depth, through, match",
        [
            (9.0, False, "exceeds the hole's depth 8"),
            (21.0, True, "passed out through the hole: its end is 1 beyond the far mouth"),
            (-1.0, False, "outside the hole's mouth"),
        ],
        ids=["deeper-than-hole", "out-through", "negative"],
    )
    def test_depth_limits_refused(self, depth, through, match):
        """Depths beyond the blind hole, past the far mouth of a through hole, or outside the mouth are refused."""
        h = self.hole_at(through=through)
        peg = place(cylinder_features("P", 3, 12)["shaft"], transform_from_xyz_rpy([0, 0, 40]))
        with pytest.raises(RefusedError, match=match) as info:
            insert_motion(peg, h, depth=depth)
        assert len(info.value.reasons) == 1

    def test_through_hole_lets_shaft_pass(self):
        """A through hole takes the shaft past its depth, until its end reaches the far mouth."""
        h = self.hole_at(through=True)
        peg = place(cylinder_features("P", 3, 12)["shaft"], transform_from_xyz_rpy([0, 0, 40]))
        assert check_fit(moved(insert_motion(peg, h, depth=11.0), peg), h) == []
        assert check_fit(moved(insert_motion(peg, h, depth=20.0), peg), h) == []
        assert insertion_depth(moved(insert_motion(peg, h), peg), h) == pytest.approx(12.0)

    def test_short_key_wholly_inside_a_long_keyway(self):
        """A 12-long key goes 15 into a 15-deep keyway: it sits wholly inside (issue 9, 4)."""
        slot = place(hole(rect=(4.0, 2.0), depth=15.0), np.eye(4))
        key = place(shaft(rect=(4.0, 2.0), length=12.0), transform_from_xyz_rpy([3, 0, 40], [0, 0, 0.4]))
        after = moved(insert_motion(key, slot, depth=15.0), key)
        assert check_fit(after, slot) == []
        assert insertion_depth(after, slot) == pytest.approx(15.0)

    def test_clearance_fit_inserted(self):
        """A radius-4 bolt into a radius-4.5 hole: on the hole's axis with clearance 0.5, refused with 0."""
        h = place(hole(radius=4.5), np.eye(4))
        bolt = place(shaft(radius=4.0), transform_from_xyz_rpy([7, 2, 40]))
        after = moved(insert_motion(bolt, h, clearance=0.5), bolt)
        assert check_fit(after, h, clearance=0.5) == []
        assert np.allclose(after.origin, [0, 0, 5 - 8])
        with pytest.raises(RefusedError, match="more than the clearance 0 allows"):
            insert_motion(bolt, h, clearance=0.0)

    def test_clearance_lets_a_key_in_turned(self):
        """A narrow key may go into a wide slot either way round when the clearance allows it."""
        slot = place(hole(rect=(3.2, 3.0)), np.eye(4))
        key = place(shaft(rect=(3.0, 2.8)), transform_from_xyz_rpy([0, 0, 40], [0, 0, np.radians(80)]))
        M = insert_motion(key, slot, clearance=0.5)
        assert check_fit(moved(M, key), slot, clearance=0.5) == []
        assert np.degrees(rotation_angle(M)) == pytest.approx(10.0)
        assert np.degrees(rotation_angle(insert_motion(key, slot, clearance=0.3))) == pytest.approx(80.0)

    def test_the_hole_goes_onto_the_shaft(self):
        """moving="hole": a tilted nut goes onto a standing bolt, turning about its mouth; the bolt stays."""
        bolt = place(shaft(axis=(0, 0, 1), length=30.0), np.eye(4))  # tip at the origin, pointing up
        nut2world = transform_from_xyz_rpy([20, 5, 40], [0.4, -0.2, 0.3])
        nut = place(hole(at=(0, 0, 0), axis=(0, 0, 1), depth=8.0, through=True), nut2world)
        M = insert_motion(bolt, nut, depth=6.0, moving="hole")
        after = moved(M, nut)
        assert check_fit(bolt, after) == []
        assert insertion_depth(bolt, after) == pytest.approx(6.0)
        assert np.allclose(after.origin, [0, 0, -6])  # the mouth 6 below the tip: the bolt reaches back from it
        assert rotation_angle(M) == pytest.approx(angle_between(nut.axis, -bolt.axis), abs=1e-12)
        assert np.allclose(M[:3, :3] @ nut.origin + M[:3, 3], after.origin)  # turned about the mouth, then slid

    def test_a_slot_goes_onto_its_key_the_least_way(self):
        """A hub's keyway turned 80 degrees from the key goes on with a 10-degree turn (the key's sides swapped)."""
        key = place(shaft(axis=(0, 0, 1), rect=(2.0, 4.0), length=20.0), np.eye(4))
        hub = place(hole(at=(0, 0, 0), axis=(0, 0, -1), rect=(4.0, 2.0), depth=10.0),
                    transform_from_xyz_rpy([0, 0, 30], [0, 0, np.radians(80)]))
        M = insert_motion(key, hub, moving="hole")
        assert check_fit(key, moved(M, hub)) == []
        assert np.degrees(rotation_angle(M)) == pytest.approx(10.0)

    def test_moving_hole_is_refused_as_the_shaft_is(self):
        """The same checks: too deep, or a shaft larger than its hole."""
        bolt = place(shaft(axis=(0, 0, 1), radius=3.5), np.eye(4))
        nut = place(hole(axis=(0, 0, 1), depth=8.0), transform_from_xyz_rpy([20, 5, 40]))
        with pytest.raises(RefusedError, match="the shaft's radius 3.5 exceeds the hole's 3 by 0.5"):
            insert_motion(bolt, nut, moving="hole")
        with pytest.raises(ValueError, match="expected moving to be 'shaft' or 'hole', got 'both'"):
            insert_motion(bolt, nut, moving="both")

    @pytest.mark.parametrize(
        "s, h, match",
        [
            (dict(radius=3.0), dict(rect=(4.0, 2.0)), "profiles differ: the shaft is circular, the hole rectangular"),
            (dict(radius=2.0), dict(radius=3.0), "the hole's radius 3 exceeds the shaft's 2 by 1, "
                                                 "more than the clearance 0 allows"),
            (dict(radius=3.5), dict(radius=3.0), "the shaft's radius 3.5 exceeds the hole's 3 by 0.5"),
            (dict(rect=(4.0, 3.0)), dict(rect=(4.0, 2.0)), "the shaft's height 3 exceeds the hole's 2 by 1"),
        ],
        ids=["circle-rect", "radius", "shaft-larger", "key-size"],
    )
    def test_profile_mismatch_refused(self, s, h, match):
        """Profiles that cannot fit are refused with the mismatch named."""
        hl = place(hole(**h), np.eye(4))
        sh = place(shaft(**s), transform_from_xyz_rpy([0, 0, 30]))
        with pytest.raises(RefusedError, match=match):
            insert_motion(sh, hl, clearance=0.0)

    @pytest.mark.parametrize(
        "shaft_rect, hole_rect, twist_deg, expected_deg",
        [((4.0, 2.0), (4.0, 2.0), 100.0, 80.0), ((2.0, 4.0), (4.0, 2.0), 100.0, -10.0),
         ((3.0, 3.0), (3.0, 3.0), 50.0, 40.0), ((4.0, 2.0), (4.0, 2.0), 180.0, 0.0)],
        ids=["same-sides", "swapped-sides", "square", "half-turn"],
    )
    def test_key_turns_the_least_way(self, shaft_rect, hole_rect, twist_deg, expected_deg):
        """A key turns by the least angle that lines its rectangle up with the slot's."""
        hl = place(hole(rect=hole_rect), np.eye(4))
        pose = transform_from_xyz_rpy([0, 0, 30], [0, 0, np.radians(twist_deg)])
        sh = place(shaft(rect=shaft_rect), pose)
        M = insert_motion(sh, hl)
        after = moved(M, sh)
        assert check_fit(after, hl) == []
        assert np.degrees(rotation_angle(M)) == pytest.approx(abs(expected_deg), abs=1e-9)

    def test_half_turn_flip(self):
        """A shaft pointing out of the hole's way is flipped about its own x axis."""
        hl = place(hole(), np.eye(4))
        sh = place(shaft(axis=(0, 0, 1)), transform_from_xyz_rpy([0, 0, 30]))
        M = insert_motion(sh, hl)
        assert rotation_angle(M) == pytest.approx(np.pi)
        axis, _ = axis_angle_from_matrix(M[:3, :3])
        assert abs(float(np.dot(axis, sh.xdir))) == pytest.approx(1.0)
        assert check_fit(moved(M, sh), hl) == []

    def test_wrong_kinds_refused(self):
        """A face is not a shaft."""
        with pytest.raises(RefusedError, match="expected the first feature to be a shaft, got the face B1.top"):
            insert_motion(TABLE, place(hole(), np.eye(4)))


class TestLoopError:
    """The loop equation's miss: nonzero before, zero after (paper section 6)."""

    def test_against_before_and_after(self):
        """Fig. 5: B2 above B1 misses by its height; after the motion, by nothing."""
        bottom = place(B2["bottom"], transform_from_xyz_rpy([0, 0, 30], [0.2, 0, 0]))
        dist, angle = loop_error("against", bottom, TABLE)
        assert dist > 1.0 and angle == pytest.approx(0.2)
        after = moved(against_motion(bottom, TABLE), bottom)
        dist, angle = loop_error("against", after, TABLE)
        assert dist <= TOL.linear and angle <= TOL.angular

    def test_fit_keeps_a_depth_in_range(self):
        """A shaft already in the hole but off its axis misses by the offset only."""
        hl = place(hole(), np.eye(4))
        sh = place(shaft(), transform_from_xyz_rpy([0.5, 0, 5 - 3]))
        assert loop_error("fit", sh, hl) == pytest.approx((0.5, 0.0), abs=1e-12)
        after = moved(relation_motion("fit", sh, hl), sh)
        assert insertion_depth(after, hl) == pytest.approx(3.0)
        assert check_fit(after, hl) == []

    def test_fit_clamps_depth(self):
        """A shaft above the mouth must come down to the mouth; one too deep comes back up."""
        hl = place(hole(), np.eye(4))
        above = place(shaft(), transform_from_xyz_rpy([0, 0, 9]))
        assert loop_error("fit", above, hl) == pytest.approx((4.0, 0.0))
        deep = place(shaft(), transform_from_xyz_rpy([0, 0, 5 - 10]))
        assert loop_error("thread", deep, hl) == pytest.approx((2.0, 0.0))

    def test_holds_means_zero(self):
        """Relations that hold in the loader's sense have loop error within tolerance."""
        bottom = place(B2["bottom"], transform_from_xyz_rpy([3, 4, 10]))
        assert check_against(bottom, TABLE) == []
        d, a = loop_error("against", bottom, TABLE)
        assert d <= TOL.linear and a <= TOL.angular

    def test_unknown_kind(self):
        """attached has no geometry."""
        with pytest.raises(ValueError, match="'attached'"):
            loop_error("attached", TABLE, TABLE)

    def test_fig15_no_progress(self):
        """Fig. 15: B1 attached to B2; moving B2 against B1 moves B1 too, so nothing improves."""
        pose1, pose2 = transform_from_xyz_rpy([0, 0, 0]), transform_from_xyz_rpy([0, 0, 30])
        top = B1["top"]
        bottom = B2["bottom"]
        before = loop_error("against", place(bottom, pose2), place(top, pose1))
        M = against_motion(place(bottom, pose2), place(top, pose1))
        pose1, pose2 = M @ pose1, M @ pose2  # attached: both move
        after = loop_error("against", place(bottom, pose2), place(top, pose1))
        assert after == pytest.approx(before)
        assert not is_progress(before, after)


class TestMeasureAndOrder:
    """motion_measure and the order behind "no progress"."""

    def test_measure(self):
        """Distance of the reference point and rotation angle."""
        M = transform_from_axis_angle_point([0, 0, 1], np.pi / 2, [1, 0, 0])
        assert motion_measure(M) == pytest.approx((np.sqrt(2), np.pi / 2))
        assert motion_measure(M, about=[1, 0, 5]) == pytest.approx((0.0, np.pi / 2))

    @pytest.mark.parametrize(
        "a, b, smaller",
        [
            ((5.0, 0.1), (1.0, 0.2), True),
            ((1.0, 0.2), (5.0, 0.1), False),
            ((1.0, 0.1), (2.0, 0.1), True),
            ((2.0, 0.1), (2.0, 0.1), False),
            ((2.0 - 1e-9, 0.1), (2.0, 0.1), False),
            ((1.0, 0.1 + 1e-9), (2.0, 0.1), True),
        ],
        ids=["less-turn", "more-turn", "less-distance", "equal", "within-tolerance", "angles-tie"],
    )
    def test_order(self, a, b, smaller):
        """Angles first, distances between equal angles, ties within tolerance are not smaller."""
        assert is_smaller(a, b) is smaller
        assert is_progress(b, a) is smaller


class TestOverlapShift:
    """kr.geometry.overlap: exact shortest slides."""

    def test_unbounded_face_never_slides(self):
        """An unbounded face overlaps everything."""
        plane = PlacedFeature(Feature("W", "floor", "face", np.eye(4)), np.eye(4))
        bottom = place(B2["bottom"], transform_from_xyz_rpy([500, 0, 0], [np.pi, 0, 0]))
        assert np.array_equal(overlap_shift(bottom, plane, 1.0), np.zeros(3))

    def test_disc_deeper_than_its_radius(self):
        """A small disc asked to overlap deeper than its radius goes that much past the edge."""
        disc = place(cylinder_features("D", 1, 2)["bottom"], transform_from_xyz_rpy([30, 0, 5]))
        t = overlap_shift(disc, TABLE, 1.5)
        assert np.allclose(t, [-(30 - 20 + 0.5), 0, 0])
        # and the other way round: a table-sized face slid onto a small fixed disc
        small = place(cylinder_features("D", 1, 2)["top"], transform_from_xyz_rpy([0, 0, 0]))
        face = place(B2["bottom"], transform_from_xyz_rpy([30, 0, 1 + 5]))
        t = overlap_shift(face, small, 1.5)
        assert np.allclose(t, [-(30 - 5 + 0.5), 0, 0])

    def test_too_small(self):
        """Two small discs cannot overlap by more than their diameters."""
        a = place(cylinder_features("A", 1, 2)["top"], np.eye(4))
        b = place(cylinder_features("B", 1, 2)["bottom"], transform_from_xyz_rpy([3, 0, 1]))
        with pytest.raises(NoOverlapError):
            overlap_shift(b, a, 4.5)


poses = st.tuples(
    st.lists(st.floats(-60, 60), min_size=3, max_size=3),
    st.lists(st.floats(-np.pi, np.pi), min_size=3, max_size=3),
)
faces = st.sampled_from(sorted(B2))


@settings(max_examples=60)
@given(poses, faces, st.sampled_from(["top", "right", "front"]), st.floats(2 * TOL.linear, 3.0))
def test_against_property(pose, face_name, fixed_name, depth):
    """After against_motion the checker accepts; the turn is the least; the slide is the shortest."""
    fixed = place(B1[fixed_name], transform_from_xyz_rpy([1, 2, 3], [0.1, 0.2, 0.3]))
    moving = place(B2[face_name], transform_from_xyz_rpy(*pose))
    M = against_motion(moving, fixed, overlap=depth)
    after = moved(M, moving)
    assert check_against(after, fixed) == []
    assert rotation_angle(M) == pytest.approx(angle_between(moving.axis, -fixed.axis), abs=1e-9)
    # the face centre moves along the normal, plus the slide in the plane
    shift = after.origin - moving.origin
    slide = shift - np.dot(shift, fixed.axis) * fixed.axis
    if np.linalg.norm(slide) > 1e-9:
        assert face_separation(after, fixed) == pytest.approx(-depth, abs=1e-9)
        rng = np.random.default_rng(0)
        lifted = moved(transform_from_axis_angle_point(None, 0.0, None, -slide), after)
        for _ in range(8):
            d = rng.normal(size=2)
            d = 0.999 * np.linalg.norm(slide) * (d[0] * fixed.xdir + d[1] * fixed.ydir) / np.linalg.norm(d)
            shorter = moved(transform_from_axis_angle_point(None, 0.0, None, d), lifted)
            assert face_separation(shorter, fixed) > -depth - 1e-9


@settings(max_examples=60)
@given(poses, st.floats(0.0, 8.0), st.floats(-np.pi, np.pi))
def test_insert_property(pose, depth, key_turn):
    """After insert_motion the fit holds at the depth asked, the turn no more than needed."""
    hl = place(hole(axis=(0.2, -0.3, 1.0)), transform_from_xyz_rpy([3, 1, 2], [0.3, 0, 0]))
    sh = place(shaft(), transform_from_xyz_rpy(*pose))
    M = insert_motion(sh, hl, depth=depth)
    after = moved(M, sh)
    assert check_fit(after, hl) == []
    assert insertion_depth(after, hl) == pytest.approx(depth, abs=1e-9)
    assert rotation_angle(M) == pytest.approx(angle_between(sh.axis, -hl.axis), abs=1e-9)
    key_hole = place(hole(rect=(4.0, 2.0)), np.eye(4))
    key = place(shaft(rect=(4.0, 2.0)), transform_from_xyz_rpy([0, 0, 20], [0, 0, key_turn]))
    Mk = insert_motion(key, key_hole, depth=depth)
    assert check_fit(moved(Mk, key), key_hole) == []
    assert rotation_angle(Mk) <= np.pi / 2 + 1e-12


@settings(max_examples=60)
@given(poses, st.sampled_from([((4.0, 2.0), (4.0, 2.0), 2), ((2.0, 4.0), (4.0, 2.0), 2), ((3.0, 3.0), (3.0, 3.0), 4)]))
def test_key_rotation_is_the_least(pose, sizes):
    """A key takes the least rotation: every other orientation its slot admits is farther."""
    key_rect, slot_rect, n = sizes
    slot = place(hole(rect=slot_rect, axis=(0.3, 0.1, 1.0)), transform_from_xyz_rpy([2, 3, 4], [0.2, 0.1, 0.0]))
    key = place(shaft(rect=key_rect), transform_from_xyz_rpy(*pose))
    M = insert_motion(key, slot)
    final = moved(M, key)
    assert check_fit(final, slot) == []
    start = key.feature2world[:3, :3]
    chosen = rotation_angle(M)
    for k in range(1, n):
        turn = transform_from_axis_angle_point(slot.axis, 2 * np.pi * k / n)[:3, :3]
        other = turn @ final.feature2world[:3, :3]
        alternative = np.eye(4)
        alternative[:3, :3] = other @ start.T
        assert chosen <= rotation_angle(alternative) + 1e-9


@settings(max_examples=40)
@given(poses)
def test_loop_error_zero_after(pose):
    """The loop error is within tolerance after the relation's own motion, for against and fit."""
    moving = place(B2["bottom"], transform_from_xyz_rpy(*pose))
    after = moved(relation_motion("against", moving, TABLE), moving)
    d, a = loop_error("against", after, TABLE)
    assert d <= TOL.linear and a <= TOL.angular
    hl = place(hole(), np.eye(4))
    sh = place(shaft(), transform_from_xyz_rpy(*pose))
    after = moved(relation_motion("fit", sh, hl), sh)
    assert check_fit(after, hl) == []
    d, a = loop_error("fit", after, hl)
    assert d <= TOL.linear and a <= TOL.angular


def test_custom_tolerance():
    """The default overlap follows the tolerance given."""
    tol = Tolerance(linear=1e-3, angular=1e-3)
    bottom = place(B2["bottom"], transform_from_xyz_rpy([100, 0, 30]))
    M = against_motion(bottom, TABLE, tol)
    assert M[0, 3] == pytest.approx(-(75.0 + 2e-3))


tilts = st.lists(st.floats(-0.1, 0.1), min_size=2, max_size=2)
nudges = st.lists(st.floats(-1.5, 1.5), min_size=3, max_size=3)


@settings(max_examples=80)
@given(st.floats(-14, 14), st.floats(-14, 14), st.floats(-np.pi, np.pi), tilts, nudges)
def test_loop_error_within_tolerance_when_checker_accepts(x, y, yaw, turn, nudge):
    """Near a holding pose, whenever the checker accepts, the loop error is within the tolerance."""
    rotation = np.r_[turn, 0.0] * TOL.angular
    base = transform_from_xyz_rpy([x, y, 10], [0, 0, yaw])
    wobble = transform_from_xyz_rpy(np.asarray(nudge) * TOL.linear, rotation)
    bottom = place(B2["bottom"], base @ wobble)
    if check_against(bottom, TABLE) == []:
        d, a = loop_error("against", bottom, TABLE)
        assert d <= TOL.linear * (1 + 1e-6) and a <= TOL.angular * (1 + 1e-6)
    hl = place(hole(), np.eye(4))
    sh = place(shaft(), transform_from_xyz_rpy([0, 0, 2], [0, 0, yaw]) @ wobble)
    if check_fit(sh, hl) == []:
        d, a = loop_error("fit", sh, hl)
        assert d <= TOL.linear * (1 + 1e-6) and a <= TOL.angular * (1 + 1e-6)
