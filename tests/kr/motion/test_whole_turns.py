"""Rotations carried out as written: every turn, the written way, swept along the whole path (issue 9)."""

from __future__ import annotations

import numpy as np
import pytest

from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import load_assembly, parse_assembly
from kr.model.poses import matrix_from_written
from kr.model.tasks import Break, Move
from kr.motion.drivers import Motion, describe_motion, describe_path, move_paths, run_task
from kr.motion.feasibility import transform_from_twist
from tests.conftest import EXAMPLES

#: examples/hinge.yaml without its frame: the lower leaf stationary, the upper one free to swing
#: all the way round the pin (x = 100, y = 0); BLOCKER, when kept, stands where the leaf is at +90.
OPEN_HINGE = """\
assembly: open-hinge
tolerance: {linear: 1.0e-5, angular: 1.0e-4}
objects:
  BLOCKER: {shape: block, size: [6, 6, 6], pose: {xyz: [100, 30, 45]}, stationary: true}
  HINGE:
    pose: {xyz: [100, 0, 0]}
    parts:
      LEAF1:
        shape: block
        size: [40, 10, 30]
        pose: {xyz: [15, 0, 15]}
        stationary: true
        features:
          H: {kind: hole, at: [-15, 0, 15], axis: [0, 0, 1], radius: 3, depth: 30, through: true}
      LEAF2:
        shape: block
        size: [40, 10, 30]
        pose: {xyz: [15, 0, 45]}
        features:
          H: {kind: hole, at: [-15, 0, 15], axis: [0, 0, 1], radius: 3, depth: 30, through: true}
      PIN: {shape: cylinder, radius: 3, length: 64, pose: {xyz: [0, 0, 32]}}
    relations:
      - fit: {shaft: PIN.shaft, hole: LEAF1.H, kind: restricted}
      - fit: [PIN.shaft, LEAF2.H]
      - against: [LEAF2.bottom, LEAF1.top]
"""

PIN_AXIS = (0.0, 0.0, 1.0)
PIN_POINT = (100.0, 0.0, 0.0)


def hinge(blocker: bool = True) -> KnowledgeBase:
    text = OPEN_HINGE if blocker else "\n".join(
        line for line in OPEN_HINGE.splitlines() if "BLOCKER" not in line) + "\n"
    return KnowledgeBase(parse_assembly(text, "<hinge>"))


def rotate(body: str, angle: float, axis=PIN_AXIS, about=PIN_POINT, xyz=None) -> Move:
    """A move as the file writes it: ``by: {rotate: {axis, angle, about}, xyz}`` (what the task reader builds)."""
    written: dict = {"rotate": {"axis": tuple(axis), "angle": float(angle), "about": tuple(about)}}
    if xyz is not None:
        written["xyz"] = tuple(xyz)
    return Move(body, by=matrix_from_written(written), written=written)


def turned(angle: float, pose: np.ndarray) -> np.ndarray:
    """``pose`` turned ``angle`` degrees about the pin."""
    return matrix_from_written({"rotate": {"axis": PIN_AXIS, "angle": angle, "about": PIN_POINT}}) @ pose


class TestTheWrittenWay:
    """350 is 350 the written way, not -10: its sweep passes every angle in between."""

    def test_350_passes_plus_90_where_the_blocker_stands(self):
        kb = hinge()
        before = kb.net.to_data()
        outcome = run_task(kb, rotate("LEAF2", 350))
        assert outcome.status == "refused"
        assert "the motion would make LEAF2 interpenetrate BLOCKER" in outcome.reason, outcome.reason
        assert "turn 350 deg about (0, 0, 1) through (100, 0, 0)" in outcome.reason
        assert kb.net.to_data() == before

    def test_minus_10_ends_in_the_same_pose_and_is_fine(self):
        kb = hinge()
        start = kb.pose("LEAF2")
        outcome = run_task(kb, rotate("LEAF2", -10))
        assert outcome.status == "done", outcome.reason
        assert np.allclose(kb.pose("LEAF2"), turned(350, start), atol=1e-9)

    def test_350_without_the_blocker_turns_350(self):
        kb = hinge(blocker=False)
        start = kb.pose("LEAF2")
        outcome = run_task(kb, rotate("LEAF2", 350))
        assert outcome.status == "done", outcome.reason
        [motion] = outcome.motions
        assert motion.to_json() == {"bodies": ["LEAF2"], "translation": [0.0, 0.0, 0.0], "axis": [0.0, 0.0, 1.0],
                                    "angle": 350.0, "point": [100.0, 0.0, 0.0], "turns": 0.972222222222}
        assert np.allclose(kb.pose("LEAF2"), turned(-10, start), atol=1e-9)

    def test_minus_180_goes_the_minus_way(self):
        """Half a turn has two ways; the written sign says which (the blocker is on the + side)."""
        kb = hinge()
        assert run_task(kb, rotate("LEAF2", 180)).status == "refused"
        outcome = run_task(kb, rotate("LEAF2", -180))
        assert outcome.status == "done", outcome.reason
        assert outcome.motions[0].to_json()["angle"] == -180.0


class TestWholeTurns:
    """A whole turn is a motion: swept, refused where it hits, or done and recorded as a turn."""

    def test_minus_360_on_the_door_is_refused_where_it_hits_the_frame(self):
        kb = KnowledgeBase(load_assembly(EXAMPLES / "hinge.yaml"))
        before = kb.net.to_data()
        outcome = run_task(kb, rotate("LEAF2", -360))
        assert outcome.status == "refused"
        reason = outcome.reason
        assert "the motion would make LEAF2 interpenetrate FRAME" in reason and "on the way" in reason, reason
        # The leaf's far end (35 from the pin) enters the frame (10 to 20 behind the pin, 40 wide) at about
        # 180 - 75 = 105 degrees: the first sample past it, the minus way.
        angle = float(reason.split("turned ")[1].split(" deg")[0])
        assert -115 < angle < -100, reason
        assert kb.net.to_data() == before

    def test_a_full_turn_that_hits_nothing_is_done_and_leaves_the_pose(self):
        kb = hinge(blocker=False)
        start = {name: kb.pose(name) for name in kb.objects()}
        outcome = run_task(kb, rotate("LEAF2", -360))
        assert outcome.status == "done", outcome.reason
        for name, pose in start.items():
            assert np.allclose(kb.pose(name), pose, atol=1e-9), name
        [motion] = outcome.motions
        data = motion.to_json()
        assert data["bodies"] == ["LEAF2"] and data["angle"] == -360.0 and data["turns"] == -1.0
        assert data["axis"] == [0.0, 0.0, 1.0] and data["point"] == [100.0, 0.0, 0.0]
        assert motion.describe(kb.model.tolerance) == "turn -360 deg about (0, 0, 1) through (100, 0, 0)"

    def test_a_whole_turn_the_body_cannot_make_is_refused(self):
        """LEAF1 is stationary: -360 would end where it began, but it is a motion it cannot make."""
        kb = hinge(blocker=False)
        outcome = run_task(kb, rotate("LEAF1", -360))
        assert outcome.status == "refused" and "stationary" in outcome.reason, outcome.reason

    def test_the_nut_turns_twice_down_the_thread_after_the_break(self):
        """bolt.yaml: with its seat broken the nut may screw: -720 with 2 pitches (3) down the axis."""
        kb = KnowledgeBase(load_assembly(EXAMPLES / "bolt.yaml"))
        assert run_task(kb, Break("NUT.top", "PLATE.bottom")).status == "done"
        start = kb.pose("NUT")
        outcome = run_task(kb, rotate("NUT", -720, about=(0, 0, 0), xyz=(0, 0, -3)))
        assert outcome.status == "done", outcome.reason
        [motion] = outcome.motions
        data = motion.to_json()
        assert data["bodies"] == ["NUT"] and data["angle"] == -720.0 and data["turns"] == -2.0
        assert data["translation"] == [0.0, 0.0, -3.0]
        expected = start.copy()
        expected[2, 3] -= 3.0  # two whole turns: the same orientation, two pitches lower
        assert np.allclose(kb.pose("NUT"), expected, atol=1e-9)

    def test_the_nut_cannot_turn_up_the_thread_into_the_plate(self):
        kb = KnowledgeBase(load_assembly(EXAMPLES / "bolt.yaml"))
        assert run_task(kb, Break("NUT.top", "PLATE.bottom")).status == "done"
        before = kb.net.to_data()
        outcome = run_task(kb, rotate("NUT", 720, about=(0, 0, 0), xyz=(0, 0, 3)))
        assert outcome.status == "refused" and "interpenetrate PLATE" in outcome.reason, outcome.reason
        assert kb.net.to_data() == before


class TestMovePaths:
    """The paths of a written rotate end where its matrix does, and keep its angle."""

    @pytest.mark.parametrize("angle", [-720.0, -360.0, -350.0, -180.0, 0.0, 90.0, 350.0, 1080.0])
    @pytest.mark.parametrize("xyz", [(0, 0, 0), (0, 0, 4), (3, -2, 1)])
    def test_they_end_at_the_written_matrix(self, angle, xyz):
        written = {"rotate": {"axis": (0, 0, 2), "angle": angle, "about": (5, 1, 0)}, "xyz": xyz}
        paths = move_paths((0, 0, 2), angle, (5, 1, 0), xyz)
        end = np.eye(4)
        for xi in paths:
            end = transform_from_twist(xi) @ end
        assert np.allclose(end, matrix_from_written(written), atol=1e-9)
        assert np.isclose(sum(xi[2] for xi in paths), np.radians(angle))

    def test_whole_turns_then_a_slide_across_are_two_paths(self):
        paths = move_paths((0, 0, 1), 360, (5, 0, 0), (1, 0, 0))
        assert len(paths) == 2 and describe_path(paths[1]) == "translate (1, 0, 0)"
        assert describe_path(paths[0], axis=(0, 0, 1)) == "turn 360 deg about (0, 0, 1) through (5, 0, 0)"

    def test_a_path_with_no_turn_to_keep_reads_as_its_end_pose(self):
        """A turn within the tolerance is none: the slide across its axis is what is shown, not dropped."""
        assert describe_path(np.r_[0, 0, 1e-7, 5, 0, 0]) == "translate (5, 0, 0)"
        assert describe_path(np.r_[0, 0, 0.5, 1, 2, 3]) == describe_motion(transform_from_twist(np.r_[0, 0, 0.5, 1, 2, 3]))

    def test_a_recorded_path_without_a_turn_is_its_translation(self):
        motion = Motion(("B",), transform_from_twist(np.r_[0, 0, 1e-17, 5, 0, 0]), np.r_[0, 0, 1e-17, 5, 0, 0])
        data = motion.to_json()
        assert data["translation"] == [5.0, 0.0, 0.0] and data["angle"] == 0.0 and data["turns"] == 0.0


class TestManyTurns:
    """Every turn is swept as finely as one: the sample budget grows with the turns (a pure turn once)."""

    THIN = OPEN_HINGE.replace("BLOCKER: {shape: block, size: [6, 6, 6], pose: {xyz: [100, 30, 45]}",
                              "BLOCKER: {shape: block, size: [0.5, 6, 6], pose: {xyz: [97, 30.2, 45]}").replace(
        "size: [40, 10, 30]\n        pose: {xyz: [15, 0, 45]}", "size: [40, 2, 30]\n        pose: {xyz: [15, 0, 45]}")

    @pytest.mark.parametrize("turns", [1, 10, -10])
    def test_a_thin_leaf_turned_many_times_hits_a_thin_blocker(self, turns):
        kb = KnowledgeBase(parse_assembly(self.THIN, "<thin>"))
        outcome = run_task(kb, rotate("LEAF2", 360 * turns))
        assert outcome.status == "refused", outcome.reason
        assert "interpenetrate BLOCKER" in outcome.reason, outcome.reason

    def test_a_screw_of_many_turns_is_swept_every_turn(self):
        """The nut screwed 8 turns down a long free bolt meets a washer below the third turn."""
        text = ("assembly: long-screw\nobjects:\n"
                "  BOLT: {shape: cylinder, radius: 4, length: 60, pose: {xyz: [0, 0, -20]}, stationary: true}\n"
                "  WASHER: {shape: block, size: [30, 30, 0.5], pose: {xyz: [0, 14, -6]}, stationary: true}\n"
                "  NUT:\n    shape: block\n    size: [14, 1, 6]\n    pose: {xyz: [0, 0, 0]}\n"
                "    features:\n"
                "      thread: {kind: hole, at: [0, 0, 3], axis: [0, 0, 1], radius: 4, depth: 6, through: true}\n"
                "relations:\n  - thread: {shaft: BOLT.shaft, hole: NUT.thread, pitch: 1.5}\n")
        kb = KnowledgeBase(parse_assembly(text, "<screw>"))
        outcome = run_task(kb, rotate("NUT", -360 * 8, about=(0, 0, 0), xyz=(0, 0, -12)))
        assert outcome.status == "refused" and "interpenetrate WASHER" in outcome.reason, outcome.reason


def test_a_written_form_that_is_not_the_matrix_is_not_trusted():
    """A Move built with a matrix and some other written rotation moves by the matrix."""
    kb = hinge(blocker=False)
    start = kb.pose("LEAF2")
    by = matrix_from_written({"rotate": {"axis": PIN_AXIS, "angle": 90.0, "about": PIN_POINT}})
    task = Move("LEAF2", by=by, written={"rotate": {"axis": PIN_AXIS, "angle": 30.0, "about": PIN_POINT}})
    outcome = run_task(kb, task)
    assert outcome.status == "done", outcome.reason
    assert np.allclose(kb.pose("LEAF2"), by @ start)


def test_the_nut_and_bolt_spin_two_turns_together():
    """bolt.yaml after the break: -720 without advancing is not the nut's alone (HEL), but nut and bolt
    turn together in the plate's hole: done, ending where they began, recorded as two turns."""
    kb = KnowledgeBase(load_assembly(EXAMPLES / "bolt.yaml"))
    assert run_task(kb, Break("NUT.top", "PLATE.bottom")).status == "done"
    start = {name: kb.pose(name) for name in kb.objects()}
    outcome = run_task(kb, rotate("NUT", -720, about=(0, 0, 0)))
    assert outcome.status == "done", outcome.reason
    [motion] = outcome.motions
    assert motion.bodies == ("BOLT", "NUT") and motion.to_json()["turns"] == -2.0
    for name, pose in start.items():
        assert np.allclose(kb.pose(name), pose, atol=1e-9), name
