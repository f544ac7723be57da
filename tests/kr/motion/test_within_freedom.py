"""establish-against within the allowed motion: an angle about an RL axis, a turn along a thread (issue 9).

When the least motion putting a face against another is not one the body may make, the
drivers solve the body's own family of motions for one that does, exactly, and refuse
only when none does, saying what was tried.
"""

from __future__ import annotations

import numpy as np
import pytest

from kr.geometry.transforms import transform_from_axis_angle_point
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from kr.model.tasks import EstablishAgainst, Screw
from kr.motion.drivers import Motion, run_task
from tests.conftest import EXAMPLES
from tests.kr.motion.test_whole_turns import rotate

#: examples/bolt.yaml without the nut's seat: the nut hangs on the thread (pitch 1.5), GAP below the plate.
LOOSE_NUT = (EXAMPLES / "bolt.yaml").read_text(encoding="utf-8").replace(
    "  - against: [NUT.top, PLATE.bottom]\n", "").replace("pose: {xyz: [0, 0, -8]}", "pose: {xyz: [0, 0, Z]}")

#: examples/hinge.yaml with a stop: the upper leaf's back face (+y) lies against STOP's front when shut.
HINGE_WITH_STOP = (EXAMPLES / "hinge.yaml").read_text(encoding="utf-8").replace(
    "  FRAME:", "  STOP: {shape: block, size: [10, 10, 30], pose: {xyz: [125, 10, 45]}, stationary: true}\n  FRAME:")


def loose_nut(gap: float) -> KnowledgeBase:
    """The nut ``gap`` below its seat (its top at z = -5 - gap; the plate's underside at z = -5)."""
    return KnowledgeBase(parse_assembly(LOOSE_NUT.replace("Z", repr(-8.0 - gap)), "<bolt>"))


def every_relation_holds(kb: KnowledgeBase) -> list[str]:
    return [miss for rel in kb.relations() for miss in kb.relation_misses(rel)]


def replay(motion: Motion) -> np.ndarray:
    data = motion.to_json()
    return transform_from_axis_angle_point(data["axis"], np.radians(data["angle"]), data["point"], data["translation"])


def seat(kb: KnowledgeBase) -> tuple:
    outcome = run_task(kb, EstablishAgainst("NUT.top", "PLATE.bottom"))
    assert outcome.status == "done", outcome.reason
    return outcome.motions


class TestSeatingANut:
    def test_a_quarter_turn_loose_is_seated_by_a_quarter_turn(self):
        """0.375 (a quarter of the pitch 1.5) below its seat: +90 about the axis, 0.375 up the thread."""
        kb = loose_nut(0.375)
        start = kb.pose("NUT")
        (motion,) = seat(kb)
        data = motion.to_json()
        assert data["bodies"] == ["NUT"]
        assert (data["axis"], data["angle"], data["turns"], data["translation"]) == ([0, 0, 1], 90, 0.25, [0, 0, 0.375])
        assert motion.describe() == "turn 90 deg about (0, 0, 1) through (0, 0, 0), then translate (0, 0, 0.375)"
        assert np.allclose(kb.pose("NUT"), replay(motion) @ start, atol=1e-9)
        assert every_relation_holds(kb) == []
        assert any(kb.net.get1(r, "first") == "NUT.top" for r in kb.relations_of("NUT"))

    def test_a_gap_of_two_pitches_is_two_turns_recorded_as_a_screw(self):
        """3 below (two pitches): not a pure translation no robot can make on a thread, but 720 degrees and 3 up."""
        kb = loose_nut(3.0)
        start = kb.pose("NUT")
        (motion,) = seat(kb)
        data = motion.to_json()
        assert (data["axis"], data["angle"], data["turns"], data["translation"]) == ([0, 0, 1], 720, 2, [0, 0, 3])
        assert motion.describe() == "turn 720 deg about (0, 0, 1) through (0, 0, 0), then translate (0, 0, 3)"
        assert np.allclose(kb.pose("NUT"), replay(motion) @ start, atol=1e-9)
        assert every_relation_holds(kb) == []

    def test_the_seated_nut_then_holds_the_bolt(self):
        """Seated, the nut is fixed: screwing it further is refused, as in examples/bolt.yaml."""
        kb = loose_nut(1.0)
        seat(kb)
        outcome = run_task(kb, Screw("BOLT.shaft", "NUT.thread", 1, "hole"))
        assert outcome.status == "refused" and "NUT can do only FIX" in outcome.reason, outcome.reason

    def test_a_side_face_off_the_wall_is_refused_saying_no_turn_closes_it(self):
        """A side face (normal across the axis): the angle about the axis faces it to the wall, but turns
        advance only along the axis, which leaves the distance to the wall as it is."""
        text = LOOSE_NUT.replace("Z", "-12").replace(
            "  BOLT:", "  WALL: {shape: block, size: [10, 40, 40], pose: {xyz: [25, 0, -10]}, stationary: true}\n"
                       "  BOLT:")
        kb = KnowledgeBase(parse_assembly(text, "<bolt>"))
        before = kb.net.to_data()
        outcome = run_task(kb, EstablishAgainst("NUT.back", "WALL.left"))  # back (+y) onto the wall's -x face
        assert outcome.status == "refused"
        assert ("NUT may do only HEL alone: turning along its thread about (0, 0, 1) through (0, 0, 0) (HEL, pitch "
                "1.5) lines the faces up at -90 deg, but no whole number of turns closes the 13 left to the plane of "
                "WALL.left") in outcome.reason, outcome.reason
        assert kb.net.to_data() == before


    @pytest.mark.parametrize("bolt_held", [False, True])
    def test_a_helix_blocked_on_the_way_leaves_the_neighbours_to_try(self, bolt_held):
        """A lug beside the bolt: a pure lift would pass it, the nut's corners turning up the thread would not.
        Then the least motion is tried with neighbours: the bolt, loose in its plate, slides up with the nut;
        held, the task is refused, saying what the nut's own turn met."""
        text = LOOSE_NUT.replace("Z", "-11").replace(
            "  BOLT:", "  LUG: {shape: block, size: [4, 4, 1], pose: {xyz: [10, 0, -6.5]}, stationary: true}\n  BOLT:")
        if bolt_held:
            text = text.replace("pose: {xyz: [0, 0, 5]}}", "pose: {xyz: [0, 0, 5]}, stationary: true}")
        kb = KnowledgeBase(parse_assembly(text, "<bolt>"))
        before = kb.net.to_data()
        outcome = run_task(kb, EstablishAgainst("NUT.top", "PLATE.bottom"))
        if not bolt_held:
            assert outcome.status == "done", outcome.reason
            assert [(m.bodies, m.describe()) for m in outcome.motions] == [(("BOLT", "NUT"), "translate (0, 0, 3)")]
            return
        assert outcome.status == "refused"
        assert ("and within its own motion: NUT's own motion (HEL) to do it, turn 720 deg about (0, 0, 1) through "
                "(0, 0, 0), then translate (0, 0, 3), is refused:") in outcome.reason, outcome.reason
        assert "the motion would make NUT interpenetrate LUG" in outcome.reason
        assert kb.net.to_data() == before


class TestSwingingADoor:
    def test_a_door_at_minus_90_comes_back_against_its_stop_by_plus_90_about_the_pin(self):
        kb = KnowledgeBase(parse_assembly(HINGE_WITH_STOP, "<hinge>"))
        shut = kb.pose("LEAF2")
        assert run_task(kb, rotate("LEAF2", -90)).status == "done"
        outcome = run_task(kb, EstablishAgainst("LEAF2.back", "STOP.front"))
        assert outcome.status == "done", outcome.reason
        (motion,) = outcome.motions
        assert motion.describe() == "turn 90 deg about (0, 0, 1) through (100, 0, 0)"
        assert motion.to_json()["turns"] == 0.25
        assert np.allclose(kb.pose("LEAF2"), shut, atol=1e-9)
        assert every_relation_holds(kb) == []

    @pytest.mark.parametrize("face, said", [
        ("LEAF2.top", "turning about (0, 0, 1) through (100, 0, 0) (RL) cannot turn its normal (0, 0, 1) to oppose "
                      "(0, -1, 0): they make different angles with the axis"),
        ("LEAF2.front", "moving within RL puts it in the plane of STOP.front, but"),
    ])
    def test_no_angle_about_the_pin_does_it_refused_saying_what_was_tried(self, face, said):
        kb = KnowledgeBase(parse_assembly(HINGE_WITH_STOP, "<hinge>"))
        assert run_task(kb, rotate("LEAF2", -90)).status == "done"
        before = kb.net.to_data()
        outcome = run_task(kb, EstablishAgainst(face, "STOP.front"))
        assert outcome.status == "refused"
        assert "and within its own motion: LEAF2 may do only RL alone: " + said in outcome.reason, outcome.reason
        assert kb.net.to_data() == before


class TestOtherFamilies:
    def test_a_drawer_cannot_turn_its_top_to_the_back(self):
        """TL: a slide never turns a normal; the refusal says the slide was tried."""
        kb = KnowledgeBase(parse_assembly((EXAMPLES / "drawer.yaml").read_text(encoding="utf-8"), "<drawer>"))
        outcome = run_task(kb, EstablishAgainst("DRAWER.top", "BACK.left"))
        assert outcome.status == "refused"
        assert "DRAWER may do only TL alone: sliding along (1, 0, 0) (TL) cannot turn its normal (0, 0, 1) " \
               "to oppose (-1, 0, 0)" in outcome.reason, outcome.reason

    def test_the_drawer_slides_against_the_back(self):
        kb = KnowledgeBase(parse_assembly((EXAMPLES / "drawer.yaml").read_text(encoding="utf-8"), "<drawer>"))
        outcome = run_task(kb, EstablishAgainst("DRAWER.right", "BACK.left"))
        assert outcome.status == "done", outcome.reason
        assert outcome.motions[0].describe() == "translate (40, 0, 0)"

    def test_a_block_on_the_floor_cannot_tilt_onto_a_slope(self):
        """TPR: turning about the floor's normal keeps a face's slope; refused saying so."""
        text = ("assembly: slope\nobjects:\n"
                "  FLOOR: {shape: block, size: [200, 200, 10], pose: {xyz: [0, 0, -5]}, stationary: true}\n"
                "  RAMP: {shape: block, size: [20, 20, 20], pose: {xyz: [60, 0, 30], rpy: [0, 30, 0]},"
                " stationary: true}\n"
                "  B1: {shape: block, size: [20, 20, 20], pose: {xyz: [0, 0, 10]}}\n"
                "relations:\n  - against: [B1.bottom, FLOOR.top]\n")
        kb = KnowledgeBase(parse_assembly(text, "<slope>"))
        before = kb.net.to_data()
        outcome = run_task(kb, EstablishAgainst("B1.right", "RAMP.left"))
        assert outcome.status == "refused"
        assert "B1 may do only TPR alone: turning about (0, 0, 1)" in outcome.reason, outcome.reason
        assert "(TPR) cannot turn its normal (1, 0, 0) to oppose" in outcome.reason
        assert kb.net.to_data() == before
