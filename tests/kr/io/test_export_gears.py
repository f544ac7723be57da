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


TRAIN3 = """\
assembly: three
objects:
  PLATE: {{shape: block, size: [200, 40, 10], stationary: true}}
  G3: {{shape: cylinder, radius: 10, length: 10, pose: {{xyz: [60, 0, 10]}}}}
  G2: {{shape: cylinder, radius: 10, length: 10, pose: {{xyz: [30, 0, 10]}}}}
  G1: {{shape: cylinder, radius: 20, length: 10, pose: {{xyz: [0, 0, 10]}}}}
relations:
  - joint: {{kind: revolute, bodies: [PLATE, G1], origin: [0, 0, 5], axis: [0, 0, 1]}}
  - joint: {{kind: {second}, bodies: [PLATE, G2], origin: [30, 0, 5], axis: [0, 0, 1]{pitch}}}
  - joint: {{kind: revolute, bodies: [PLATE, G3], origin: [60, 0, 5], axis: [0, 0, 1]}}
  - gear: {{a: G2, b: G3, ratio: 1}}
  - gear: {{a: G1, b: G2, ratio: 2}}
"""


@pytest.mark.parametrize("second, pitch", [("revolute", ""), ("screw", ", pitch: 2")])
def test_every_mimic_follows_a_joint_that_moves_of_its_own(second, pitch):
    """Whatever the order of the gears, a mimic's leader is itself no mimic (a screw's slide after a geared turn
    too): yourdfpy's forward kinematics follow the whole train as kr run does."""
    kb = KnowledgeBase.from_text(TRAIN3.format(second=second, pitch=pitch), "t.yaml")
    tree = kinematic_tree(kb)
    leaders = {j.mimic[0] for j in tree.joints if j.mimic is not None}
    assert leaders == {"PLATE_to_G1"}
    r = Robot(urdf_text(kb))
    joint = r.joint_of("G1")
    poses = moved_poses(r, {joint.name: float(np.dot(r.world_axis(joint), [0, 0, 1])) * math.radians(35.0)})
    task = parse_task({"move": {"object": "G1", "by": {"rotate": {"axis": [0, 0, 1], "angle": 35.0,
                                                                  "about": [0, 0, 0]}}}}, kb.model)
    assert run_task(kb, task).status == "done"
    for body in r.body_links:
        assert np.allclose(poses[body], kb.pose(body), atol=1e-9), body


def test_a_planet_on_a_carrier_is_a_loop_not_a_mimic():
    """The planet's joint value is relative to the turning carrier: no mimic of the sun's says that."""
    text = """\
assembly: planet
objects:
  PLATE: {shape: block, size: [200, 200, 10], stationary: true}
  SUN: {shape: cylinder, radius: 20, length: 10, pose: {xyz: [0, 0, 10]}}
  ARM: {shape: block, size: [40, 10, 4], pose: {xyz: [15, 0, 20]}}
  PLANET: {shape: cylinder, radius: 10, length: 10, pose: {xyz: [30, 0, 10]}}
relations:
  - joint: {kind: revolute, bodies: [PLATE, SUN], origin: [0, 0, 5], axis: [0, 0, 1]}
  - joint: {kind: revolute, bodies: [PLATE, ARM], origin: [0, 0, 5], axis: [0, 0, 1]}
  - joint: {kind: revolute, bodies: [ARM, PLANET], origin: [15, 0, -10], axis: [0, 0, 1]}
  - gear: {a: SUN, b: PLANET, ratio: 2}
"""
    tree = kinematic_tree(KnowledgeBase.from_text(text, "p.yaml"))
    assert all(j.mimic is None for j in tree.joints)
    assert [loop.relation for loop in tree.loops] == ["gear:SUN.side:PLANET.side"]


def test_a_joints_own_name_is_kept_though_another_would_take_it():
    text = (EXAMPLES / "gears" / "train.yaml").read_text(encoding="utf-8").replace(
        "bodies: [PLATE, G2]", "name: world_to_PLATE, bodies: [PLATE, G2]")
    names = {j.child: j.name for j in kinematic_tree(KnowledgeBase.from_text(text, "t.yaml")).joints}
    assert names["G2"] == "world_to_PLATE" and names["PLATE"] == "world_to_PLATE_2"
