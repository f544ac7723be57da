"""Tests of kr.geometry.curved and the curved contacts' relation check: which pairs an against
joins, the contact each makes, and by how much one misses (kr.geometry.relation_check)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.geometry.contact_error import contact_error, contact_slack
from kr.geometry.curved import contact_of, pair_of, patch, seat_height
from kr.geometry.features import (
    Feature,
    block_features,
    cylinder_features,
    feature_frame,
    place,
    sphere_features,
)
from kr.geometry.relation_check import check_against, check_relation
from kr.geometry.transforms import transform_from_xyz_rpy

TABLE = place(block_features("TABLE", [200, 100, 10])["top"], transform_from_xyz_rpy([0, 0, -5]))  # top at z = 0


def roller(xyz, rpy=(0, 90, 0), radius=10.0, length=60.0):
    """A cylinder's side, the cylinder posed (its axis along x when lying as rpy (0, 90, 0))."""
    return place(cylinder_features("ROLLER", radius, length)["side"], transform_from_xyz_rpy(xyz, np.radians(rpy)))


def ball(xyz, radius=5.0, name="BALL"):
    return place(sphere_features(name, radius)["surface"], transform_from_xyz_rpy(xyz))


def plate_hole(radius=3.0, rect=False):
    """A round (or square) through hole's mouth on a plate's top face at z = 0, pointing up."""
    data = {"rect": (6.0, 6.0)} if rect else {"radius": radius}
    hole = Feature("PLATE", "H", "hole", feature_frame([0, 0, 0], [0, 0, 1]), through=True, **data)
    return place(hole, np.eye(4))


class TestPairs:
    """Which features an against joins, and the code each pair leaves."""

    @pytest.mark.parametrize(("a", "b", "code"), [
        (roller((0, 0, 10)), TABLE, "TPRL"),
        (TABLE, roller((0, 0, 10)), "TPRL"),
        (ball((0, 0, 5)), TABLE, "TPRP"),
        (roller((0, 0, 10)), roller((0, 20, 10)), "TPRL"),
        (ball((0, 0, 5)), ball((0, 0, 15), name="B2"), "TPRP"),
        (ball((0, 0, 25)), roller((0, 0, 10)), "TPRP"),
        (ball((0, 0, 4)), plate_hole(), "RP"),
        (plate_hole(), ball((0, 0, 4)), "RP"),
    ], ids=["side-plane", "plane-side", "sphere-plane", "side-side", "sphere-sphere", "sphere-side",
            "sphere-hole", "hole-sphere"])
    def test_known_pairs(self, a, b, code):
        """Each pair kr knows, in either order, has its code."""
        found = pair_of(a.feature, b.feature)
        assert found is not None and found[0] == code

    def test_unknown_pairs_are_named(self):
        """A side in a hole, or a plane face on a hole, is no contact kr knows: the miss says so."""
        assert pair_of(roller((0, 0, 10)).feature, plate_hole().feature) is None
        (miss,) = check_against(roller((0, 0, 10)), plate_hole())
        assert miss.startswith("a cylinder's side against a hole is no contact kr knows")


class TestSideOnPlane:
    """A roller on a table: its axis parallel to the top, its radius above it, its line on the top."""

    def test_lying_on_the_table_holds_in_either_order(self):
        """Lying along x, 10 above the top: it holds, both ways round."""
        assert check_against(roller((0, 0, 10)), TABLE) == [] == check_against(TABLE, roller((0, 0, 10)))
        assert check_relation("against", roller((20, 30, 10), (0, 90, 40)), TABLE) == []

    @pytest.mark.parametrize(("pose", "miss"), [
        (((0, 0, 10.5), (0, 90, 0)), "side and plane are 0.5 apart (must touch along a line)"),
        (((0, 0, 9.75), (0, 90, 0)), "side and plane are 0.25 into each other (must touch along a line)"),
        (((0, 0, 10), (0, 80, 0)), "the side's axis is 10 degrees from parallel to the plane"),
        (((0, 150, 10), (0, 90, 0)), "the contact line lies 100 outside the outline of TABLE.top"),
        (((0, 50, 10), (0, 90, 0)), "the contact line meets TABLE.top only at its edge (it must lie within the "
                                    "outline)"),
    ], ids=["above", "into", "tilted", "off-the-table", "on-the-edge"])
    def test_misses_say_by_how_much(self, pose, miss):
        """Lifted, sunk, tilted, beside the table or on its edge: the one miss, measured."""
        assert check_against(roller(*pose), TABLE) == [miss]

    def test_a_roller_over_the_edge_still_lies_on_the_part_it_touches(self):
        """Half its length over the table's end: the line still lies on the top along 30."""
        assert check_against(roller((100, 0, 10)), TABLE) == []

    def test_the_contact(self):
        """TPRL: the table's normal, a point on the roller's axis, the axis's direction."""
        c = contact_of(roller((3, 4, 10)), TABLE)
        assert c.code == "TPRL" and np.allclose(c.normal, [0, 0, 1]) and np.allclose(c.point, [3, 4, 10])
        assert np.allclose(np.abs(c.roll), [1, 0, 0])

    def test_the_patch_is_the_line_on_the_plane(self):
        """The contact as a face: centred below the axis on the plane, as long as the side, of no width."""
        line = patch(roller((3, 4, 10)), TABLE)
        assert np.allclose(line.origin, [3, 4, 0]) and line.feature.extent == (30.0, 0.0)
        assert np.allclose(np.abs(line.xdir), [1, 0, 0]) and np.allclose(line.axis, [0, 0, 1])


class TestSphere:
    """A ball on a table, on another ball, on a roller's side, seated in a hole's mouth."""

    def test_on_the_table(self):
        """Its centre its radius above the top, the point within the outline."""
        assert check_against(ball((10, 10, 5)), TABLE) == []
        assert check_against(ball((10, 10, 6)), TABLE) == ["sphere and plane are 1 apart (must touch at a point)"]
        assert check_against(TABLE, ball((10, 10, 4))) == ["sphere and plane are 1 into each other (must touch at "
                                                           "a point)"]
        assert check_against(ball((0, 60, 5)), TABLE) == ["the contact point lies 10 outside the outline of "
                                                          "TABLE.top"]
        assert check_against(ball((100, 0, 5)), TABLE) == ["the contact point meets TABLE.top on its edge (it must "
                                                           "lie within the outline)"]
        c = contact_of(ball((10, 10, 5)), TABLE)
        assert (c.code, c.roll) == ("TPRP", None) and np.allclose(c.point, [10, 10, 5])

    def test_on_a_sphere_and_on_a_side(self):
        """Centres (or centre and axis) as far apart as the radii together; on a side between its ends."""
        assert check_against(ball((0, 0, 5)), ball((0, 6, 13), radius=5.0, name="B2")) == []
        assert check_against(ball((0, 0, 5)), ball((0, 0, 16), name="B2")) == ["the spheres are 1 apart (must "
                                                                             "touch at a point)"]
        assert check_against(ball((0, 0, 25)), roller((0, 0, 10))) == []
        assert check_against(ball((40, 0, 25)), roller((0, 0, 10))) == [
            "the sphere's centre is 10 beyond the side's end (it must be between the ends)"]
        assert check_against(ball((0, 0, 26)), roller((0, 0, 10))) == ["sphere and side are 1 apart (must touch at "
                                                                      "a point)"]
        c = contact_of(ball((0, 0, 25)), roller((0, 0, 10)))
        assert c.code == "TPRP" and np.allclose(np.abs(c.normal), [0, 0, 1])

    def test_seated_in_a_round_hole(self):
        """A ball of radius 5 in a mouth of radius 3 sits with its centre 4 out of it, on the axis."""
        assert seat_height(ball((0, 0, 4)).feature, plate_hole().feature) == 4.0
        assert check_against(ball((0, 0, 4)), plate_hole()) == []
        assert check_against(ball((0.5, 0, 4)), plate_hole()) == ["the sphere's centre is 0.5 off the hole's axis"]
        assert check_against(ball((0, 0, 5)), plate_hole()) == ["the sphere is 1 out from its seat on the mouth's "
                                                               "rim (must touch it)"]
        assert check_against(ball((0, 0, 3)), plate_hole()) == ["the sphere is 1 past its seat on the mouth's rim "
                                                               "(into the rim)"]
        assert check_against(ball((0, 0, 0), radius=2.0), plate_hole()) == [
            "the sphere's radius 2 is not larger than the hole's 3: it cannot sit on the mouth's rim"]
        assert check_against(ball((0, 0, 4)), plate_hole(rect=True)) == [
            "a sphere sits only in a round hole's mouth (this one is rectangular)"]
        c = contact_of(plate_hole(), ball((0, 0, 4)))
        assert c.code == "RP" and c.normal is None and np.allclose(c.point, [0, 0, 4])


class TestSideOnSide:
    """Two parallel rollers side by side: axes parallel, radii apart, overlapping along the axes."""

    def test_holds_and_misses(self):
        """Touching along their length; apart, crossed, or end to end they do not."""
        assert check_against(roller((0, 0, 10)), roller((10, 20, 10))) == []
        assert check_against(roller((0, 0, 10)), roller((0, 21, 10))) == ["the sides are 1 apart (must touch "
                                                                          "along a line)"]
        assert check_against(roller((0, 0, 10)), roller((0, 20, 10), (0, 90, 5))) == [
            "the sides' axes are 5 degrees from parallel"]
        assert check_against(roller((0, 0, 10)), roller((70, 20, 10))) == [
            "the sides do not overlap along their axes (10 apart)"]
        assert check_against(roller((0, 0, 10)), roller((60, 20, 10))) == [
            "the sides meet only at their ends (they must overlap along their axes)"]

    def test_the_contact_line(self):
        """TPRL: the normal across from one axis to the other, the line along the axes."""
        c = contact_of(roller((0, 0, 10)), roller((10, 20, 10)))
        assert c.code == "TPRL" and np.allclose(np.abs(c.normal), [0, 1, 0]) and np.allclose(np.abs(c.roll), [1, 0, 0])


def test_overflowing_numbers_are_uncomputable() -> None:
    """A curved contact whose numbers overflow is refused, not passed by a comparison with nan."""
    low = place(block_features("T", [10, 10, 10])["top"], transform_from_xyz_rpy([0, 0, -1.7e308]))
    high = ball((0, 0, 1.7e308))
    uncomputable = ["cannot be checked: its numbers are too large or too small to compute with"]
    assert check_against(high, low) == uncomputable == check_against(roller((0, 0, 1.7e308)), low)


@settings(max_examples=60, deadline=None)
@given(st.tuples(*[st.floats(-math.pi, math.pi)] * 3), st.tuples(*[st.floats(-500, 500)] * 3),
       st.floats(-80, 80), st.floats(-40, 40), st.floats(0, 2 * math.pi))
def test_a_roller_laid_on_a_plane_holds_wherever_the_plane_is(rpy, xyz, x, y, spin):
    """Law: a plane anywhere, a roller lying on it (its axis in any direction within it, its line within
    the outline) holds; lifted by twice the tolerance it misses by that."""
    T = transform_from_xyz_rpy(xyz, rpy)
    top = place(block_features("T", [200, 100, 10])["top"], T @ transform_from_xyz_rpy([0, 0, -5]))
    n, o = top.axis, top.origin
    u = math.cos(spin) * top.xdir + math.sin(spin) * top.ydir
    centre = o + x * top.xdir + y * top.ydir + 10.0 * n
    frame = np.eye(4)
    frame[:3, 2], frame[:3, 0] = u, n
    frame[:3, 1] = np.cross(u, n)
    frame[:3, 3] = centre
    side = place(cylinder_features("R", 10, 20)["side"], frame)
    assert check_against(side, top) == []
    lifted = place(side.feature, transform_from_xyz_rpy(2e-6 * n) @ frame)
    assert check_against(lifted, top)[0].startswith("side and plane are 2e-06 apart")


class TestContactError:
    """The error vector a solver differentiates: zero exactly when the contact holds, each miss in tolerances."""

    @pytest.mark.parametrize(("a", "b"), [
        (roller((0, 0, 10)), TABLE), (TABLE, roller((5, 5, 10), (0, 90, 30))), (ball((0, 0, 5)), TABLE),
        (roller((0, 0, 10)), roller((10, 20, 10))), (ball((0, 0, 5)), ball((0, 6, 13), name="B2")),
        (ball((0, 0, 25)), roller((0, 0, 10))), (ball((0, 0, 4)), plate_hole()),
    ], ids=["side-plane", "plane-side", "sphere-plane", "side-side", "sphere-sphere", "sphere-side", "seated"])
    def test_zero_where_it_holds(self, a, b):
        """Every pair that holds has no error."""
        assert check_against(a, b) == [] and np.allclose(contact_error(a, b), 0.0, atol=1e-3)

    def test_each_miss_in_tolerances(self):
        """A roller 0.5 up, tilted, or off the table; a ball off its seat: the error says by how much."""
        up = contact_error(roller((0, 0, 10.5)), TABLE)
        assert up[3] == pytest.approx(0.5 / 1e-6) and up[0] == pytest.approx(0.0, abs=1e-3)
        tilted = contact_error(roller((0, 0, 10), (0, 80, 0)), TABLE, equalities_only=True)
        assert tilted[0] == pytest.approx(math.sin(math.radians(10)) / 1e-6, rel=1e-6) and tilted[4] == 0.0
        off = contact_error(roller((0, 150, 10)), TABLE)
        assert off[4] == pytest.approx((100.0 + 2e-6) / 1e-6, rel=1e-9)
        seated = contact_error(ball((0.5, 0, 5)), plate_hole())
        assert np.allclose(seated[:4], [0.5e6, 0.0, 0.0, 1e6])

    def test_slack_is_how_far_inside_the_outline(self):
        """A ball 30 from the table's long edge lies 30 (less twice the tolerance) inside it; off the
        table, outside; a seated ball has no outline to keep to."""
        assert contact_slack(ball((0, 20, 5)), TABLE) == pytest.approx(30.0 - 2e-6)
        assert contact_slack(ball((0, 60, 5)), TABLE) < 0.0
        assert contact_slack(ball((0, 0, 4)), plate_hole()) == math.inf
