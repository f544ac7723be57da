"""Gears and belts exported as URDF: the second joint mimics the first by the ratio, read back by yourdfpy,
and its forward kinematics put every wheel where kr run's geared move does."""

from __future__ import annotations

import math

import numpy as np
import pytest

from kr.io.export import kinematic_tree, urdf_text
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import load_assembly, parse_task
from kr.motion.drivers import run_task
from tests.conftest import EXAMPLES
from tests.kr.io.test_export_urdf import Robot, moved_poses


def test_a_gear_and_a_belt_are_mimic_joints_not_loops():
    kb = KnowledgeBase(load_assembly(EXAMPLES / "gears" / "train.yaml"))
    tree = kinematic_tree(kb)
    assert tree.loops == ()
    mimics = {j.child: j.mimic for j in tree.joints if j.mimic is not None}
    assert mimics == {"G2": ("PLATE_to_G1", -2.0), "P3": ("PLATE_to_G1", 0.5)}
    r = Robot(urdf_text(kb, scale=0.001))
    assert r.joint_of("G2").mimic.multiplier == -2.0  # a ratio: not scaled with the lengths
    assert {r.joint_of(b).type for b in ("G1", "G2", "P3")} == {"continuous"}


@pytest.mark.parametrize("file, driver, axis, about", [
    ("train.yaml", "G1", [0, 0, 1], [0, 0, 0]),
    ("bevel.yaml", "PINION", [1, 0, 0], [0, 0, 0]),
])
def test_yourdfpy_moves_the_wheels_as_kr_run_does(file, driver, axis, about):
    kb = KnowledgeBase(load_assembly(EXAMPLES / "gears" / file))
    r = Robot(urdf_text(kb))
    joint = r.joint_of(driver)
    degrees = 35.0
    sense = float(np.dot(r.world_axis(joint), axis))
    poses = moved_poses(r, {joint.name: sense * math.radians(degrees)})
    task = parse_task({"move": {"object": driver, "by": {"rotate": {"axis": axis, "angle": degrees,
                                                                   "about": about}}}}, kb.model)
    assert run_task(kb, task).status == "done"
    for body in r.body_links:
        assert np.allclose(poses[body], kb.pose(body), atol=1e-9), body
