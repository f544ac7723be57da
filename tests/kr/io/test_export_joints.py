"""Joint relations exported as URDF, read back by yourdfpy: each its URDF joint, with its origin, axis and limits
(radians, metres), the robot at its joints' value 0."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kr.io.export import urdf_text
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from kr.model.writer import dump_assembly
from kr.motion.drivers import run_task
from tests.kr.io.test_export_urdf import Robot, moved_poses, parallel
from tests.kr.kb.test_joints import ARM
from tests.kr.motion.test_drivers import written_rotation
from tests.kr.motion.test_joints import DOOR, LEAD, SLIDER


def kb_of(text: str) -> KnowledgeBase:
    return KnowledgeBase(parse_assembly(text, "f.yaml"))


def test_a_hinge_is_a_revolute_joint_with_its_limits_origin_and_axis():
    kb = kb_of(DOOR)
    r = Robot(urdf_text(kb, scale=0.001))
    joint = r.joint_of("DOOR")
    assert joint.type == "revolute" and joint.parent == "FRAME"
    assert r.limits(joint) == pytest.approx((0.0, math.radians(110)))
    assert r.link2world("DOOR")[:3, 3] == pytest.approx((0.005, 0, 0))  # the joint's origin, in metres
    assert parallel(r.world_axis(joint), (0, 0, 1))
    assert r.body2world("DOOR")[:3, 3] == pytest.approx((0.036, 0, 0))


def test_a_door_left_open_is_written_shut_its_joint_at_zero():
    kb = kb_of(DOOR)
    assert run_task(kb, written_rotation("DOOR", (0, 0, 1), 90, (5, 0, 0))).status == "done"
    saved = KnowledgeBase(parse_assembly(dump_assembly(kb.to_model()), "f.yaml"))
    shut, opened = Robot(urdf_text(kb_of(DOOR))), Robot(urdf_text(saved))
    for link in ("FRAME", "DOOR"):
        assert opened.body2world(link) == pytest.approx(shut.body2world(link))
    assert opened.limits(opened.joint_of("DOOR")) == pytest.approx((0.0, math.radians(110)))
    # and at 90 degrees the URDF's door is where the knowledge base has it
    q = {opened.joint_of("DOOR").name: math.radians(90)}
    assert moved_poses(opened, q)["DOOR"] == pytest.approx(saved.pose("DOOR"))


def test_a_slide_is_a_prismatic_joint_its_limits_from_its_value_zero():
    r = Robot(urdf_text(kb_of(SLIDER), scale=0.001))
    joint = r.joint_of("CART")
    assert joint.type == "prismatic" and parallel(r.world_axis(joint), (1, 0, 0))
    lower, upper = r.limits(joint)
    sign = float(np.dot(r.world_axis(joint), (1, 0, 0)))
    assert sorted((sign * lower, sign * upper)) == pytest.approx([0.0, 0.05])
    assert r.body2world("CART")[:3, 3] == pytest.approx((-0.04, 0, 0.01))  # at value 0, 10 before where it is


def test_an_arm_is_a_chain_of_revolute_joints():
    kb = kb_of(ARM)
    r = Robot(urdf_text(kb))
    for link, parent, x, limit in (("L1", "BASE", 0, 90), ("L2", "L1", 40, 120)):
        joint = r.joint_of(link)
        assert joint.type == "revolute" and joint.parent == parent
        assert r.link2world(link)[:3, 3] == pytest.approx((x, 0, 10))
        assert r.limits(joint) == pytest.approx((-math.radians(limit), math.radians(limit)))
    assert r.joint_of("L3").type == "continuous"
    # the URDF's motion is the knowledge base's: turning the elbow 30 degrees moves L2 and L3 as the drivers do
    name = r.joint_of("L2").name
    run_task(kb, written_rotation("L2", (0, 0, 1), 30, (40, 0, 10)))
    poses = moved_poses(r, {name: math.radians(30) * float(np.dot(r.world_axis(r.joint_of("L2")), (0, 0, 1)))})
    for link in ("L2", "L3"):
        assert poses[link] == pytest.approx(kb.pose(link))


def test_a_lead_screw_turns_and_slides_within_its_turns():
    r = Robot(urdf_text(kb_of(LEAD), scale=0.001))
    turn = r.joint_of("NUT")
    slide = r.joint_of(turn.parent)
    assert turn.type == "revolute" and slide.type == "prismatic" and slide.mimic.joint == turn.name
    sign = float(np.dot(r.world_axis(turn), (0, 0, 1)))
    assert sorted(sign * x for x in r.limits(turn)) == pytest.approx([0.0, 10 * math.pi])
    advance = sorted(float(np.dot(r.world_axis(slide), (0, 0, 1))) * x for x in r.limits(slide))
    assert advance == pytest.approx([0.0, 0.01])  # 5 turns of 2 mm


def test_a_cylindrical_joint_has_both_limits_and_a_ball_joint_is_floating_and_said():
    cylinder = KnowledgeBase(parse_assembly(DOOR.replace(
        "kind: revolute, bodies: [FRAME, DOOR], origin: [5, 0, 0], axis: [0, 0, 1], limits: [0, 110]",
        "kind: cylindrical, bodies: [FRAME, DOOR], origin: [5, 0, 0], axis: [0, 0, 1], "
        "limits: {turn: [0, 110], slide: [-5, 5]}"), "f.yaml"))
    r = Robot(urdf_text(cylinder))
    turn = r.joint_of("DOOR")
    slide = r.joint_of(turn.parent)
    assert (turn.type, slide.type) == ("revolute", "prismatic") and slide.mimic is None
    assert sorted(abs(x) for x in r.limits(slide)) == pytest.approx([5, 5])
    ball = KnowledgeBase(parse_assembly(DOOR.replace(
        "kind: revolute, bodies: [FRAME, DOOR], origin: [5, 0, 0], axis: [0, 0, 1], limits: [0, 110]",
        "kind: spherical, bodies: [FRAME, DOOR], origin: [5, 0, 0]"), "f.yaml"))
    r = Robot(urdf_text(ball))
    assert r.joint_of("DOOR").type == "floating"
    assert "RP point=(5, 0, 0) has no URDF joint; written as floating" in r.comments()
    fixed = Robot(urdf_text(KnowledgeBase(parse_assembly(DOOR.replace(
        "kind: revolute, bodies: [FRAME, DOOR], origin: [5, 0, 0], axis: [0, 0, 1], limits: [0, 110]",
        "kind: fixed, bodies: [FRAME, DOOR]"), "f.yaml"))))
    assert fixed.joint_of("DOOR").type == "fixed"


def test_a_joint_naming_an_assembly_is_refused_by_name():
    from kr.io.export import ExportError
    from tests.kr.motion.test_joints import ASSEMBLY_ARM
    with pytest.raises(ExportError, match="the joint joint:BASE:ARM names the assembly ARM"):
        urdf_text(kb_of(ASSEMBLY_ARM))


@pytest.mark.parametrize("name", ["door-hinge.yaml", "slider.yaml", "arm.yaml"])
def test_import_then_export_gives_the_same_joints(name, tmp_path):
    """A joints example exported, imported by kr import (kr.io.urdf) and exported again: the same joint types,
    parents, origins, axes and limits for every body's link (the import adds the root link as an object)."""
    from kr.io.urdf.convert import import_urdf
    from tests.conftest import EXAMPLES

    first = urdf_text(KnowledgeBase.load(EXAMPLES / "joints" / name), scale=0.001)
    path = tmp_path / "robot.urdf"
    path.write_text(first, encoding="utf-8")
    imported = KnowledgeBase(parse_assembly(import_urdf(path, scale=1000.0).text, "imported.yaml"))
    a, b = Robot(first), Robot(urdf_text(imported, scale=0.001))
    for link in a.body_links:
        ja, jb = a.joint_of(link), b.joint_of(link)
        assert jb.type == ja.type, link
        if ja.parent != "world":
            assert jb.parent == ja.parent, link
        assert np.allclose(b.link2world(link), a.link2world(link), atol=1e-12), link
        assert np.allclose(b.body2world(link), a.body2world(link), atol=1e-12), link
        if ja.axis is not None and ja.type != "fixed":
            assert np.allclose(jb.axis, ja.axis, atol=1e-12), link
        if ja.limit is not None and ja.type in ("revolute", "prismatic"):
            assert (jb.limit.lower, jb.limit.upper) == pytest.approx((ja.limit.lower, ja.limit.upper)), link
