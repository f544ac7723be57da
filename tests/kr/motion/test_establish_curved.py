"""Tests of kr.motion.establish for curved contacts: the least motion that lays a roller on a table, puts a
ball on it, on another ball or a roller's side, seats it in a hole's mouth, or brings a plane to them; and
establish-against carried out by the drivers."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.dof.constraints import Constraint
from kr.geometry.features import Feature, PlacedFeature, block_features, cylinder_features, feature_frame, place
from kr.geometry.relation_check import check_against
from kr.geometry.tolerance import DEFAULT
from kr.geometry.transforms import axis_angle_from_matrix, transform_from_xyz_rpy
from kr.kb.knowledge_base import KnowledgeBase
from kr.motion.drivers import run_task
from kr.motion.establish import RefusedError, against_motion, against_within, loop_error, relation_motion

TABLE = place(block_features("TABLE", [200, 100, 10])["top"], transform_from_xyz_rpy([0, 0, -5]))  # top at z = 0


def pose(xyz, rpy=(0, 0, 0)) -> np.ndarray:
    return transform_from_xyz_rpy(xyz, np.radians(rpy))


def side(P: np.ndarray, radius=10.0, length=60.0) -> PlacedFeature:
    return place(cylinder_features("ROLLER", radius, length)["side"], P)


def surface(P: np.ndarray, radius=5.0, name="BALL") -> PlacedFeature:
    from kr.geometry.features import sphere_features

    return place(sphere_features(name, radius)["surface"], P)


def hole(P: np.ndarray, radius=3.0) -> PlacedFeature:
    return place(Feature("PLATE", "H", "hole", feature_frame([0, 0, 0], [0, 0, 1]), radius=radius, through=True), P)


def moved(M: np.ndarray, f: PlacedFeature) -> PlacedFeature:
    return PlacedFeature(f.feature, M @ f.feature2world)


def turned(M: np.ndarray) -> float:
    return axis_angle_from_matrix(M[:3, :3])[1]


class TestLeastMotions:
    """Each motion makes the contact hold, turning and sliding no more than it must."""

    def test_a_roller_above_the_table_is_lowered_only(self):
        """Lying along x, 30 above the top: down 20, no turn."""
        M = against_motion(side(pose([0, 0, 30], (0, 90, 0))), TABLE)
        assert np.allclose(M[:3, 3], [0, 0, -20]) and turned(M) == pytest.approx(0.0, abs=1e-12)

    def test_a_standing_roller_is_laid_down_about_its_centre(self):
        """Standing on end, its axis up: turned 90 degrees about its centre, then lowered to touch."""
        P = pose([5, 5, 30])
        M = against_motion(side(P), TABLE)
        laid = moved(M, side(P))
        assert turned(M) == pytest.approx(math.pi / 2) and np.allclose(laid.origin, [5, 5, 10])
        assert check_against(laid, TABLE) == []

    def test_a_tilted_roller_turns_the_least_way(self):
        """Tilted 20 degrees out of the table's plane: turned back 20, about its centre."""
        P = pose([0, 0, 40], (0, 70, 0))
        M = against_motion(side(P), TABLE)
        assert turned(M) == pytest.approx(math.radians(20)) and check_against(moved(M, side(P)), TABLE) == []

    def test_a_roller_beside_the_table_is_slid_on_it_the_least_way(self):
        """Its line 40 beyond the table's end: slid back until it lies on the top by twice the tolerance."""
        P = pose([170, 0, 10], (0, 90, 0))
        M = against_motion(side(P), TABLE)
        assert M[0, 3] == pytest.approx(-40.0 - 2 * DEFAULT.linear, abs=1e-9)
        assert check_against(moved(M, side(P)), TABLE) == []

    def test_the_table_is_brought_to_a_roller(self):
        """The plane's body moves instead: turned the least way across the roller's axis, then up to it; a
        plane tilted about the roller's axis needs no turn (the roller lies on it as it is)."""
        roller = side(pose([0, 0, 10], (0, 90, 0)))
        low = place(TABLE.feature, pose([0, 0, -25], (0, 10, 0)))
        M = against_motion(low, roller)
        assert turned(M) == pytest.approx(math.radians(10)) and check_against(roller, moved(M, low)) == []
        about_axis = place(TABLE.feature, pose([0, 0, -25], (10, 0, 0)))
        M = against_motion(about_axis, roller)
        assert turned(M) == pytest.approx(0.0, abs=1e-12) and check_against(roller, moved(M, about_axis)) == []

    def test_balls_on_a_table_on_a_ball_and_on_a_side(self):
        """A ball never turns: lowered to the table, pushed to another ball along the centres, and to a side."""
        up = surface(pose([10, 10, 30]))
        M = against_motion(up, TABLE)
        assert np.allclose(M[:3, 3], [0, 0, -25]) and turned(M) == 0.0
        other = surface(pose([0, 0, 5]), name="B2")
        M = against_motion(surface(pose([30, 40, 5])), other)
        assert np.allclose(moved(M, surface(pose([30, 40, 5]))).origin, [6, 8, 5])
        roller = side(pose([0, 0, 10], (0, 90, 0)))
        M = against_motion(surface(pose([50, 0, 40])), roller)
        assert check_against(moved(M, surface(pose([50, 0, 40]))), roller) == []

    def test_a_ball_is_seated_in_a_holes_mouth_and_a_plate_brought_under_it(self):
        """To its seat on the hole's axis (radius 5 on a mouth of radius 3: 4 out of it), either side moving."""
        mouth = hole(pose([1, 2, 3]))
        M = against_motion(surface(pose([20, 0, 30])), mouth)
        assert np.allclose(moved(M, surface(pose([20, 0, 30]))).origin, [1, 2, 7]) and turned(M) == 0.0
        ball = surface(pose([0, 0, 0]))
        M = against_motion(mouth, ball)
        assert check_against(ball, moved(M, mouth)) == []

    def test_refusals_say_why(self):
        """A ball too small for the mouth, and a pair no against joins, are refused naming the reason."""
        with pytest.raises(RefusedError, match="not larger than the hole's 3"):
            against_motion(surface(pose([0, 0, 9]), radius=2.0), hole(np.eye(4)))
        with pytest.raises(RefusedError, match="no contact kr knows"):
            against_motion(side(np.eye(4)), hole(np.eye(4)))
        with pytest.raises(RefusedError, match="not searched"):
            against_within(side(pose([0, 0, 30], (0, 90, 0))), TABLE, Constraint("TPR", (0, 0, 1)))

    def test_once_it_holds_nothing_is_needed(self):
        """relation_motion and loop_error of a contact that holds are nothing."""
        roller = side(pose([3, 4, 10], (0, 90, 25)))
        assert np.allclose(relation_motion("against", roller, TABLE), np.eye(4), atol=1e-12)
        assert loop_error("against", surface(pose([0, 0, 5])), TABLE) == pytest.approx((0.0, 0.0), abs=1e-12)


@settings(max_examples=60, deadline=None)
@given(st.tuples(st.floats(-80, 80), st.floats(-40, 40), st.floats(-50, 80)),
       st.tuples(*[st.floats(-180, 180)] * 3))
def test_a_roller_anywhere_is_laid_on_the_table(xyz, rpy) -> None:
    """Law: from any pose above, beside or in the table, the least motion lays the roller on it."""
    P = pose(xyz, rpy)
    M = against_motion(side(P, length=30.0), TABLE)
    assert check_against(moved(M, side(P, length=30.0)), TABLE) == []
    assert turned(M) <= math.pi / 2 + 1e-9  # never more than a quarter turn: the axis only comes into the plane


ROLLER_FILE = """\
assembly: lay
objects:
  TABLE: {shape: block, size: [200, 100, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  ROLLER: {shape: cylinder, radius: 10, length: 60, pose: {xyz: [0, 0, 40], rpy: [0, 88, 0]}}
tasks:
  - establish-against: [ROLLER.side, TABLE.top]
"""


def test_the_drivers_lay_a_roller_on_the_table() -> None:
    """establish-against of a side on a table (the roller above it, tilted 2 degrees): done, the relation
    made, the roller left its line contact."""
    kb = KnowledgeBase.from_text(ROLLER_FILE, "lay.yaml")
    outcome = run_task(kb, kb.model.tasks[0])
    assert outcome.status == "done", outcome.reason
    assert kb.relations() == ("against:ROLLER.side:TABLE.top",)
    assert kb.dof("ROLLER").result.code == "TPRL"
    assert np.allclose(kb.pose("ROLLER")[:3, 3], [0, 0, 10])
