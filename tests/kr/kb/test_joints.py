"""Tests of joints in the knowledge base (kr.kb.joints): their frames, the constraints they map to, their DOF."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kr.kb.build import build_frames, build_frames_by_put
from kr.kb.joints import JOINT_CODES, joint_of
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from tests.kr.kb.test_build_bulk import built, state
from tests.kr.model.test_joints import EACH_KIND, joint_file

#: An arm of three links on a stationary base, each turning about z at its link's near end.
ARM = """\
assembly: arm
objects:
  BASE: {shape: block, size: [20, 20, 10], stationary: true}
  L1: {shape: block, size: [40, 6, 6], pose: {xyz: [20, 0, 10]}}
  L2: {shape: block, size: [40, 6, 6], pose: {xyz: [60, 0, 10]}}
  L3: {shape: block, size: [40, 6, 6], pose: {xyz: [100, 0, 10]}}
relations:
  - joint: {kind: revolute, bodies: [BASE, L1], origin: [0, 0, 10], axis: [0, 0, 1], limits: [-90, 90]}
  - joint: {kind: revolute, bodies: [L1, L2], origin: [20, 0, 0], axis: [0, 0, 1], limits: [-120, 120]}
  - joint: {kind: revolute, bodies: [L2, L3], origin: [20, 0, 0], axis: [0, 0, 1]}
"""


@pytest.mark.parametrize("kind", list(EACH_KIND))
def test_each_kind_maps_to_its_code_on_both_bodies(kind):
    kb = KnowledgeBase.from_text(joint_file(EACH_KIND[kind]), "f.yaml")
    (rel,) = kb.relations()
    assert kb.net.isa(rel, f"{kind}-joint") and kb.relation_misses(rel) == []
    for body in ("A", "B"):
        assert kb.net.get1(f"c:{body}:{rel}", "ako") == JOINT_CODES[kind]
    assert kb.dof("B").result.code == JOINT_CODES[kind]


def test_the_second_body_gets_the_joints_axis_and_origin_in_world_coordinates():
    kb = KnowledgeBase.from_text(joint_file(EACH_KIND["revolute"]).replace("axis: [0, 0, 2]", "axis: [1, 0, 0]"),
                                 "f.yaml")
    result = kb.dof("B").result
    assert result.code == "RL" and result.cv == (1.0, 0.0, 0.0) and result.point == pytest.approx((0, 0, 5))
    ball = KnowledgeBase.from_text(joint_file(EACH_KIND["spherical"]), "f.yaml").dof("B").result
    assert ball.code == "RP" and ball.point == pytest.approx((0, 0, 10))
    screw = KnowledgeBase.from_text(joint_file(EACH_KIND["screw"]), "f.yaml").dof("B").result
    assert screw.code == "HEL" and screw.pitch == 2.0


def test_an_arms_links_each_turn_about_their_own_joint():
    kb = KnowledgeBase.from_text(ARM, "arm.yaml")
    last = kb.dof("L3").result
    assert last.code == "RL" and last.point == pytest.approx((80, 0, 0))
    # a link between two joints, its neighbours held, cannot move: it moves with the links beyond it
    assert kb.dof("L1").result.code == kb.dof("L2").result.code == "FIX"
    # the links beyond a joint turn with it as one: the chain's outer part turns about its inner joint
    together = kb.dof(("L2", "L3")).result
    assert together.code == "RL" and together.point == pytest.approx((40, 0, 0))
    assert kb.dof(("L1", "L2", "L3")).result.point == pytest.approx((0, 0, 0))


def test_a_joint_frame_holds_its_value_and_zero_pose():
    kb = KnowledgeBase.from_text(joint_file(EACH_KIND["revolute"]), "f.yaml")
    (rel,) = kb.relations()
    joint = joint_of(kb.net, rel)
    assert joint.turn == pytest.approx(math.radians(30)) and joint.turn_limits == (-math.pi / 2, math.pi / 2)
    zero = np.array(kb.net.get1(rel, "zero"))
    # B at 30 degrees about the axis through (0, 0, 5): at 0 it was turned back by 30
    c, s = math.cos(math.radians(-30)), math.sin(math.radians(-30))
    assert zero[:3, :3] == pytest.approx(np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]))
    assert zero[:3, 3] == pytest.approx((0, 0, 20))


def test_a_joint_builds_the_same_in_bulk_and_by_put():
    for text in (ARM, *(joint_file(t) for t in EACH_KIND.values())):
        model = parse_assembly(text, "f.yaml")
        assert state(built(model, build_frames)) == state(built(model, build_frames_by_put))


def test_a_knowledge_base_without_joints_defines_no_joint_kind():
    kb = KnowledgeBase.from_text(joint_file(EACH_KIND["fixed"]).split("relations:")[0], "f.yaml")
    assert "joint" not in kb.net and "revolute-joint" not in kb.net


def test_break_removes_a_joint_and_its_constraints():
    kb = KnowledgeBase.from_text(joint_file(EACH_KIND["revolute"]), "f.yaml")
    (rel,) = kb.relations()
    kb.remove_relation(rel)
    assert kb.relations() == () and kb.dof("B").result.code == "FREE"
    assert not [n for n in kb.net.graph.nodes if n.startswith("c:B:")]


def test_the_knowledge_base_writes_a_joint_back_at_its_value():
    kb = KnowledgeBase.from_text(joint_file(EACH_KIND["cylindrical"]), "f.yaml")
    (rel,) = kb.relations()
    kb.net.set(rel, "turn", [math.radians(60)])
    model = kb.to_model()
    assert model.relations[0].joint.turn == pytest.approx(math.radians(60))
    assert model.relations[0].joint.slide == 1.0
