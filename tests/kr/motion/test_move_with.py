"""A move ``with`` named objects: that set moves as one rigid body, or the task is refused, changing nothing."""

from __future__ import annotations

import numpy as np
import pytest

from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from kr.motion.drivers import Outcome, run_task

#: Plate B with a through hole, pin P in it by a fit, floating free: B alone may slide
#: along the pin and turn about it.
FREE = """\
assembly: pin-in-plate
objects:
  B:
    shape: block
    size: [40, 40, 10]
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 3, depth: 10, through: true}
  P: {shape: cylinder, radius: 3, length: 40, pose: {xyz: [0, 0, 5]}}
relations:
  - fit: [P.shaft, B.H]
"""

#: The plate lying on a stationary table, its pin (with a cap attached) not reaching the
#: table; a block W on the table 15 beyond the plate's right side.
TABLE = """\
assembly: plate-on-table
objects:
  T: {shape: block, size: [200, 200, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  B:
    shape: block
    size: [40, 40, 10]
    pose: {xyz: [0, 0, 5]}
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 3, depth: 10, through: true}
  P: {shape: cylinder, radius: 3, length: 20, pose: {xyz: [0, 0, 12]}}
  C: {shape: cylinder, radius: 5, length: 4, pose: {xyz: [0, 0, 24]}}
  W: {shape: block, size: [10, 10, 10], pose: {xyz: [40, 0, 5]}}
relations:
  - against: [B.bottom, T.top]
  - against: [W.bottom, T.top]
  - fit: [P.shaft, B.H]
  - attached: [P, C]
"""


def run(text: str, task: str) -> tuple[KnowledgeBase, Outcome]:
    """The knowledge base of ``text`` after its one task ``task`` (a line of the file's tasks)."""
    kb = KnowledgeBase(parse_assembly(text + f"tasks:\n  - {task}\n", "<test>"))
    return kb, run_task(kb, kb.model.tasks[0])


def relative(kb: KnowledgeBase, a: str, b: str) -> np.ndarray:
    """``b``'s pose in ``a``'s frame."""
    return np.linalg.inv(kb.pose(a)) @ kb.pose(b)


def refused_changing_nothing(text: str, task: str) -> str:
    """Run ``task``, check it is refused and the knowledge base is as loaded; the reason."""
    kb, outcome = run(text, task)
    before = KnowledgeBase(kb.model).net.to_data()
    assert outcome.status == "refused", outcome
    assert outcome.reason is not None
    assert kb.net.to_data() == before
    return outcome.reason


class TestFreePair:
    """A free pin-in-plate pair: with ``with`` both go, keeping their relative pose; without, the plate slides alone."""

    def test_without_with_the_plate_slides_along_its_pin_alone(self):
        kb, outcome = run(FREE, "move: {object: B, by: {xyz: [0, 0, -5]}}")
        assert outcome.status == "done", outcome.reason
        assert [m.bodies for m in outcome.motions] == [("B",)]
        assert np.allclose(kb.pose("P")[:3, 3], [0, 0, 5])

    def test_with_the_pin_both_move_as_one(self):
        kb, outcome = run(FREE, "move: {object: B, with: [P], by: {xyz: [0, 0, -5]}}")
        assert outcome.status == "done", outcome.reason
        assert [m.bodies for m in outcome.motions] == [("B", "P")]
        assert np.allclose(kb.pose("B")[:3, 3], [0, 0, -5])
        assert np.allclose(kb.pose("P")[:3, 3], [0, 0, 0])
        assert np.allclose(relative(kb, "B", "P"), _offset(0, 0, 5))

    def test_to_is_the_objects_destination_and_the_others_keep_their_place_on_it(self):
        start = KnowledgeBase(parse_assembly(FREE, "<test>"))
        kb, outcome = run(FREE, "move: {object: B, with: [P], to: {xyz: [10, 20, 30], rpy: [90, 0, 45]}}")
        assert outcome.status == "done", outcome.reason
        assert [m.bodies for m in outcome.motions] == [("B", "P")]
        assert np.allclose(kb.pose("B")[:3, 3], [10, 20, 30])
        assert np.allclose(relative(kb, "B", "P"), relative(start, "B", "P"))

    def test_to_along_the_pin_without_with_leaves_the_pin(self):
        kb, outcome = run(FREE, "move: {object: B, to: {xyz: [0, 0, 5]}}")
        assert outcome.status == "done", outcome.reason
        assert [m.bodies for m in outcome.motions] == [("B",)]
        assert np.allclose(kb.pose("P")[:3, 3], [0, 0, 5])

    @pytest.mark.parametrize("with_, bodies", [("", ("B",)), (", with: [P]", ("B", "P"))], ids=["alone", "with"])
    def test_a_written_rotate_keeps_every_turn(self, with_, bodies):
        """450 degrees about the pin: the plate alone may do it; with the pin, both turn, and every turn is kept."""
        start = KnowledgeBase(parse_assembly(FREE, "<test>"))
        kb, outcome = run(FREE, f"move: {{object: B{with_}, by: {{rotate: {{axis: [0, 0, 1], angle: 450}}}}}}")
        assert outcome.status == "done", outcome.reason
        [motion] = outcome.motions
        assert motion.bodies == bodies
        assert motion.to_json()["angle"] == 450 and motion.to_json()["turns"] == 1.25
        assert np.allclose(kb.pose("B")[:3, :3], [[0, -1, 0], [1, 0, 0], [0, 0, 1]])
        turned_with_it = bodies == ("B", "P")
        assert np.allclose(relative(kb, "B", "P"), relative(start, "B", "P")) == turned_with_it

    def test_a_rotate_across_the_pin_turns_both(self):
        """A turn the fit forbids between them is the set's to make: the pair turns rigidly, 3/4 turn kept."""
        start = KnowledgeBase(parse_assembly(FREE, "<test>"))
        kb, outcome = run(FREE, "move: {object: B, with: [P], by: {rotate: {axis: [1, 0, 0], angle: -270, "
                                "about: [0, 0, 50]}}}")
        assert outcome.status == "done", outcome.reason
        assert [(m.bodies, m.to_json()["angle"]) for m in outcome.motions] == [(("B", "P"), -270)]
        assert np.allclose(relative(kb, "B", "P"), relative(start, "B", "P"))
        assert not kb.relation_misses(kb.relations()[0])


class TestOnTheTable:
    """The set's relations with the bodies outside it decide; what is attached to a member moves too."""

    def test_the_set_slides_on_the_table_with_what_is_attached(self):
        kb, outcome = run(TABLE, "move: {object: B, with: [P], by: {xyz: [10, -5, 0]}}")
        assert outcome.status == "done", outcome.reason
        assert [m.bodies for m in outcome.motions] == [("B", "C", "P")]
        assert np.allclose(kb.pose("C")[:3, 3], [10, -5, 24])
        assert np.allclose(kb.pose("W")[:3, 3], [40, 0, 5])

    def test_a_motion_the_table_forbids_is_refused_naming_it(self):
        reason = refused_changing_nothing(TABLE, "move: {object: B, with: [P], by: {xyz: [0, 0, 5]}}")
        assert "B, C, P can do only TPR together" in reason and "blocked by against:B.bottom:T.top" in reason

    def test_a_motion_only_partly_allowed_is_refused_whole(self):
        """The slide across the table would be allowed, the lift not: nothing of it is done."""
        reason = refused_changing_nothing(TABLE, "move: {object: B, with: [P], by: {xyz: [10, 0, 5]}}")
        assert "blocked by against:B.bottom:T.top" in reason

    def test_a_stationary_body_in_the_set_is_refused(self):
        reason = refused_changing_nothing(TABLE, "move: {object: B, with: [T], by: {xyz: [10, 0, 0]}}")
        assert "but B moves with T, which is stationary" in reason

    def test_a_collision_on_the_way_is_refused(self):
        reason = refused_changing_nothing(TABLE, "move: {object: B, with: [P], by: {xyz: [40, 0, 0]}}")
        assert "the motion would make B interpenetrate W" in reason

    def test_a_relation_out_of_range_refuses_the_set(self):
        """The set's relations are judged with their range: the pin (and its cap) drawn out of the plate."""
        reason = refused_changing_nothing(TABLE, "move: {object: P, with: [C], by: {xyz: [0, 0, 40]}}")
        assert "the motion would break fit:P.shaft:B.H" in reason


def _offset(x: float, y: float, z: float) -> np.ndarray:
    M = np.eye(4)
    M[:3, 3] = (x, y, z)
    return M
