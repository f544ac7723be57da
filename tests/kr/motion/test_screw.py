"""The screw task: the exact helix along an existing thread, every turn kept, either side turning (issue 9)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.geometry.transforms import transform_from_axis_angle_point
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import load_assembly, parse_assembly
from kr.model.tasks import Break, Screw
from kr.motion.drivers import run_task, screw_path
from kr.motion.feasibility import transform_from_twist
from tests.conftest import EXAMPLES

#: A nut on a bolt, nothing else: the bolt stationary, the nut free to screw along it (pitch 1.25).
#: The bolt's shaft points down (-z) from its tip at z = -20; the nut's hole points up (+z).
NUT_ON_BOLT = """\
assembly: nut-on-bolt
objects:
  BOLT: {shape: cylinder, radius: 4, length: 40, pose: {xyz: [0, 0, 0]}, stationary: true}
  NUT:
    shape: block
    size: [14, 14, 6]
    pose: {xyz: [0, 0, 0]}
    features:
      thread: {kind: hole, at: [0, 0, 3], axis: [0, 0, 1], radius: 4, depth: 6, through: true}
relations:
  - thread: {shaft: BOLT.shaft, hole: NUT.thread, pitch: 1.25}
"""


def every_relation_holds(kb: KnowledgeBase) -> list[str]:
    return [miss for rel in kb.relations() for miss in kb.relation_misses(rel)]


def nut_on_bolt_text(stationary: str = "BOLT") -> str:
    """:data:`NUT_ON_BOLT`, or with the nut stationary and the bolt free."""
    if stationary == "BOLT":
        return NUT_ON_BOLT
    return NUT_ON_BOLT.replace(", stationary: true", "").replace(
        "    size: [14, 14, 6]\n", "    size: [14, 14, 6]\n    stationary: true\n")


def nut_on_bolt(stationary: str = "BOLT") -> KnowledgeBase:
    return KnowledgeBase(parse_assembly(nut_on_bolt_text(stationary), "<nut>"))


def test_screw_path_is_the_right_hand_helix():
    """Two turns at pitch 1.25: 720 degrees about the axis and 2.5 along it, the positive way."""
    xi = screw_path((0, 0, 2), (1, 0, 0), 2, 1.25)
    assert np.allclose(xi[:3], [0, 0, 4 * np.pi])
    assert np.allclose(transform_from_twist(xi)[:3, 3], [0, 0, 2.5])
    assert np.allclose(transform_from_twist(screw_path((0, 0, 1), (1, 0, 0), 0.25, 1.25)),
                       transform_from_axis_angle_point((0, 0, 1), np.pi / 2, (1, 0, 0), (0, 0, 0.3125)))


class TestTheHelix:
    def test_two_turns_of_the_nut_are_720_degrees_and_2_5_along(self):
        """moving: hole: the nut turns +720 about its hole's axis (+z) and advances 2.5 onto the bolt."""
        kb = nut_on_bolt()
        start = kb.pose("NUT")
        outcome = run_task(kb, Screw("BOLT.shaft", "NUT.thread", 2, "hole"))
        assert outcome.status == "done", outcome.reason
        (motion,) = outcome.motions
        data = motion.to_json()
        assert data["bodies"] == ["NUT"]
        assert (data["axis"], data["angle"], data["turns"], data["translation"]) == ([0, 0, 1], 720, 2, [0, 0, 2.5])
        assert motion.describe() == "turn 720 deg about (0, 0, 1) through (0, 0, 0), then translate (0, 0, 2.5)"
        assert np.allclose(kb.pose("NUT"), transform_from_axis_angle_point((0, 0, 1), 0.0, (0, 0, 0), (0, 0, 2.5))
                           @ start, atol=1e-9)
        assert every_relation_holds(kb) == []

    def test_the_shaft_turns_by_default_advancing_into_the_hole(self):
        """moving: shaft (the default): the bolt turns about its own axis (-z) and goes 2.5 further in (down)."""
        kb = nut_on_bolt("NUT")
        outcome = run_task(kb, Screw("BOLT.shaft", "NUT.thread", 2))
        assert outcome.status == "done", outcome.reason
        data = outcome.motions[0].to_json()
        assert data["bodies"] == ["BOLT"]
        assert (data["axis"], data["angle"], data["translation"]) == ([0, 0, -1], 720, [0, 0, -2.5])
        assert np.allclose(kb.pose("BOLT")[:3, 3], [0, 0, -2.5])

    def test_negative_turns_undo_positive_ones(self):
        kb = nut_on_bolt()
        start = kb.pose("NUT")
        assert run_task(kb, Screw("BOLT.shaft", "NUT.thread", 3.5, "hole")).status == "done"
        outcome = run_task(kb, Screw("BOLT.shaft", "NUT.thread", -3.5, "hole"))
        assert outcome.status == "done" and outcome.motions[0].to_json()["turns"] == -3.5
        assert np.allclose(kb.pose("NUT"), start, atol=1e-9)

    def test_a_whole_turn_is_swept_and_refused_where_it_hits(self):
        """A washer in the nut's way below: the screw down is refused on the way, and changes nothing."""
        text = NUT_ON_BOLT.replace("relations:", "  WASHER: {shape: block, size: [30, 30, 2], pose: {xyz: [20, 0, -6]},"
                                                 " stationary: true}\nrelations:")
        kb = KnowledgeBase(parse_assembly(text, "<nut>"))
        before = kb.net.to_data()
        outcome = run_task(kb, Screw("BOLT.shaft", "NUT.thread", -4, "hole"))
        assert outcome.status == "refused"
        assert "the motion would make NUT interpenetrate WASHER by" in outcome.reason, outcome.reason
        assert "turn -1440 deg about (0, 0, 1)" in outcome.reason
        assert kb.net.to_data() == before


class TestRefusals:
    def test_no_thread_between_the_two_is_refused_saying_so(self):
        kb = KnowledgeBase(load_assembly(EXAMPLES / "bolt.yaml"))
        before = kb.net.to_data()
        outcome = run_task(kb, Screw("BOLT.shaft", "PLATE.H", 1))
        assert outcome.status == "refused"
        assert outcome.reason.startswith("screw BOLT.shaft into PLATE.H: expected a thread between BOLT.shaft and "
                                         "PLATE.H, but they are in fit relation"), outcome.reason
        assert kb.net.to_data() == before

    def test_no_relation_at_all_is_refused_saying_so(self):
        kb = nut_on_bolt()
        assert run_task(kb, Break("BOLT.shaft", "NUT.thread")).status == "done"
        outcome = run_task(kb, Screw("BOLT.shaft", "NUT.thread", 1, "hole"))
        assert outcome.status == "refused"
        assert outcome.reason.endswith("but no relation joins them")

    def test_a_seated_nut_cannot_turn_alone(self):
        """bolt.yaml: the nut against the plate is fixed; the bolt (moving shaft) still screws in."""
        kb = KnowledgeBase(load_assembly(EXAMPLES / "bolt.yaml"))
        before = kb.net.to_data()
        refused = run_task(kb, Screw("BOLT.shaft", "NUT.thread", 1, "hole"))
        assert refused.status == "refused" and "NUT can do only FIX" in refused.reason, refused.reason
        assert kb.net.to_data() == before


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.one_of(st.integers(-6, 6), st.floats(-6, 6, allow_nan=False)),
                          st.sampled_from(["shaft", "hole"])), min_size=1, max_size=5))
def test_laws_of_screws(steps):
    """Laws: a screw keeps the thread, travels turns * pitch, refusals change nothing, the motions replay."""
    kb = nut_on_bolt()
    poses = {name: kb.pose(name) for name in kb.objects()}
    for turns, moving in steps:
        before = kb.net.to_data()
        depth_before = kb.pose("NUT")[2, 3]
        outcome = run_task(kb, Screw("BOLT.shaft", "NUT.thread", turns, moving))
        if outcome.status == "refused":
            assert kb.net.to_data() == before
            continue
        assert every_relation_holds(kb) == []
        if outcome.motions:
            assert np.isclose(kb.pose("NUT")[2, 3] - depth_before, 1.25 * turns, atol=1e-9)
            assert np.isclose(sum(m.to_json()["turns"] for m in outcome.motions), turns, atol=1e-9)
        for motion in outcome.motions:
            data = motion.to_json()
            M = transform_from_axis_angle_point(data["axis"], np.radians(data["angle"]), data["point"],
                                                data["translation"])
            for body in motion.bodies:
                poses[body] = M @ poses[body]
    for name in kb.objects():
        assert np.allclose(poses[name], kb.pose(name), atol=1e-7), name


@pytest.mark.parametrize("moving", ["shaft", "hole"])
def test_a_screw_runs_from_a_file_and_saves(tmp_path, moving):
    """kr run's way: a file's screw task read, run, saved; the saved file loads with the thread holding."""
    from kr.model.writer import write_assembly

    text = nut_on_bolt_text("NUT" if moving == "shaft" else "BOLT") + \
        f"tasks:\n  - screw: {{shaft: BOLT.shaft, hole: NUT.thread, turns: 1.5, moving: {moving}}}\n"
    kb = KnowledgeBase(parse_assembly(text, "<nut>"))
    (task,) = kb.model.tasks
    assert run_task(kb, task).status == "done"
    write_assembly(kb.to_model(()), tmp_path / "saved.yaml")
    again = KnowledgeBase(load_assembly(tmp_path / "saved.yaml"))
    assert every_relation_holds(again) == []
