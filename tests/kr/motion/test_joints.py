"""Joints in the drivers and the range of motion: their limits are ranges of motion (kr.kb.joints, kr.motion)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.geometry.transforms import transform_from_xyz_rpy
from kr.kb.joints import joint_of
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from kr.model.poses import matrix_from_written
from kr.model.tasks import Break, Move, Screw
from kr.model.writer import dump_assembly
from kr.motion.drivers import run_task
from kr.motion.ranges import JOINT_LIMIT, joint_stop_text, ranges
from tests.kr.motion.test_drivers import assert_laws, every_relation_holds, written_rotation

#: A door hung on its frame by a hinge at x = 5 that opens 0 to 110 degrees.
DOOR = """\
assembly: door
objects:
  FRAME: {shape: block, size: [10, 10, 100], stationary: true}
  DOOR: {shape: block, size: [60, 4, 100], pose: {xyz: [36, 0, 0]}}
relations:
  - joint: {kind: revolute, bodies: [FRAME, DOOR], origin: [5, 0, 0], axis: [0, 0, 1], limits: [0, 110]}
"""

#: A carriage on a rail, sliding 0 to 50 along x from where it is at 10.
SLIDER = """\
assembly: slider
objects:
  RAIL: {shape: block, size: [100, 10, 10], stationary: true}
  CART: {shape: block, size: [20, 20, 10], pose: {xyz: [-30, 0, 10]}}
relations:
  - joint: {kind: prismatic, bodies: [RAIL, CART], axis: [1, 0, 0], limits: [0, 50], value: 10}
"""

#: A nut on a lead screw of pitch 2, from 0 to 5 turns.
LEAD = """\
assembly: lead
objects:
  SCREW: {shape: cylinder, radius: 4, length: 100, stationary: true}
  NUT: {shape: block, size: [20, 20, 10], pose: {xyz: [0, 0, -20]}}
relations:
  - joint: {kind: screw, bodies: [SCREW, NUT], axis: [0, 0, 1], pitch: 2, limits: [0, 1800]}
"""


def kb_of(text: str) -> KnowledgeBase:
    return KnowledgeBase(parse_assembly(text, "f.yaml"))


def turn(body: str, angle: float, about=(5, 0, 0)) -> Move:
    return written_rotation(body, (0, 0, 1), angle, about)


def value(kb: KnowledgeBase) -> float:
    (rel,) = kb.relations()
    j = joint_of(kb.net, rel)
    return math.degrees(j.turn) if j.turns else j.slide


def test_a_turn_within_the_limits_is_done_and_counted():
    kb = kb_of(DOOR)
    assert run_task(kb, turn("DOOR", 90)).status == "done"
    assert value(kb) == pytest.approx(90)
    assert run_task(kb, turn("DOOR", -45)).status == "done"
    assert value(kb) == pytest.approx(45)
    assert every_relation_holds(kb) == []


def test_a_turn_past_a_limit_is_refused_naming_the_joint_and_the_limit_and_changes_nothing():
    kb = kb_of(DOOR)
    run_task(kb, turn("DOOR", 90))
    before = kb.net.to_data()
    outcome = run_task(kb, turn("DOOR", 30))
    assert outcome.status == "refused"
    assert outcome.reason.endswith("the motion would take the revolute joint FRAME DOOR out of its range: "
                                   "it would be at 120 deg, past its upper limit 110 deg")
    assert kb.net.to_data() == before
    assert "past its lower limit 0 deg" in run_task(kb_of(DOOR), turn("DOOR", -10)).reason


def test_a_path_through_a_limit_is_refused_whatever_pose_it_ends_in():
    """-270 degrees ends where +90 does, but passes the lower limit on the way."""
    kb = kb_of(DOOR)
    outcome = run_task(kb, turn("DOOR", -270))
    assert outcome.status == "refused" and "it would be at -270 deg, past its lower limit 0 deg" in outcome.reason


def test_a_motion_the_joint_does_not_allow_is_refused():
    outcome = run_task(kb_of(DOOR), Move("DOOR", by=transform_from_xyz_rpy((0, 0, 5))))
    assert outcome.status == "refused" and outcome.reason.endswith("blocked by joint:FRAME:DOOR")


def test_a_slide_keeps_its_limits_and_the_value_is_saved():
    kb = kb_of(SLIDER)
    assert run_task(kb, Move("CART", by=transform_from_xyz_rpy((25, 0, 0)))).status == "done"
    assert value(kb) == pytest.approx(35)
    outcome = run_task(kb, Move("CART", by=transform_from_xyz_rpy((20, 0, 0))))
    assert "prismatic joint RAIL CART out of its range: it would be at 55, past its upper limit 50" in outcome.reason
    saved = parse_assembly(dump_assembly(kb.to_model()), "f.yaml")
    assert saved.relations[0].joint.slide == pytest.approx(35)
    again = KnowledgeBase(saved)
    assert every_relation_holds(again) == [] and value(again) == pytest.approx(35)
    assert run_task(again, Move("CART", by=transform_from_xyz_rpy((20, 0, 0)))).status == "refused"


def test_a_screw_joint_turns_and_advances_within_its_turns():
    kb = kb_of(LEAD)
    assert run_task(kb, written_rotation("NUT", (0, 0, 1), 720, (0, 0, 0))).status == "refused"  # a turn alone
    assert run_task(kb, Move("NUT", by=transform_from_xyz_rpy((0, 0, 3)))).status == "refused"  # not whole pitches
    written = {"rotate": {"axis": (0.0, 0.0, 1.0), "angle": 720.0, "about": (0.0, 0.0, 0.0)}, "xyz": (0.0, 0.0, 4.0)}
    assert run_task(kb, Move("NUT", by=matrix_from_written(written), written=written)).status == "done"
    assert value(kb) == pytest.approx(720) and kb.pose("NUT")[2, 3] == pytest.approx(-16)
    # two pitches along the axis are two turns of the screw (its end pose), counted so
    assert run_task(kb, Move("NUT", by=transform_from_xyz_rpy((0, 0, 4)))).status == "done"
    assert value(kb) == pytest.approx(1440)
    outcome = run_task(kb, Move("NUT", by=transform_from_xyz_rpy((0, 0, 4))))
    assert "it would be at 2160 deg, past its upper limit 1800 deg" in outcome.reason


def test_a_thread_task_does_not_turn_a_screw_joint():
    outcome = run_task(kb_of(LEAD), Screw("SCREW.shaft", "NUT.bottom", 1))
    assert outcome.status == "refused" and "expected a thread" in outcome.reason


def test_break_removes_the_joint_and_its_limits():
    kb = kb_of(DOOR)
    assert run_task(kb, Break("FRAME", "DOOR")).status == "done"
    assert kb.relations() == ()
    assert run_task(kb, Move("DOOR", by=transform_from_xyz_rpy((0, 0, 5)))).status == "done"


#: An arm of two links on a free turntable: moving the outer link about the first joint's axis moves both.
ARM = """\
assembly: arm
objects:
  BASE: {shape: block, size: [20, 20, 10], stationary: true}
  L1: {shape: block, size: [30, 6, 6], pose: {xyz: [25, 0, 0]}}
  L2: {shape: block, size: [30, 6, 6], pose: {xyz: [55, 0, 0]}}
relations:
  - joint: {kind: revolute, bodies: [BASE, L1], origin: [10, 0, 0], axis: [0, 0, 1], limits: [-45, 45]}
  - joint: {kind: revolute, bodies: [L1, L2], origin: [15, 0, 0], axis: [0, 0, 1], limits: [-90, 90]}
"""


def test_the_cooperative_search_moves_a_chain_and_counts_each_joint():
    kb = kb_of(ARM)
    assert run_task(kb, turn("L2", 30, about=(10, 0, 0))).status == "done"  # L1 and L2 together
    j1, j2 = (joint_of(kb.net, rel) for rel in kb.relations())
    assert math.degrees(j1.turn) == pytest.approx(30) and j2.turn == pytest.approx(0, abs=1e-12)
    elbow = kb.pose("L1")[:3, :3] @ (15, 0, 0) + kb.pose("L1")[:3, 3]  # joint 2's origin, where L1 is now
    assert run_task(kb, turn("L2", 60, about=tuple(elbow))).status == "done"  # L2 alone, about joint 2
    j1, j2 = (joint_of(kb.net, rel) for rel in kb.relations())
    assert math.degrees(j1.turn) == pytest.approx(30) and math.degrees(j2.turn) == pytest.approx(60)
    outcome = run_task(kb, turn("L2", 30, about=(10, 0, 0)))
    assert outcome.status == "refused" and "revolute joint BASE L1 out of its range" in outcome.reason


def test_range_stops_at_a_joints_limits():
    door = ranges(kb_of(DOOR), "DOOR")
    (freedom,) = door.freedoms
    assert freedom.plus.distance == pytest.approx(110) and freedom.plus.stop.kind == JOINT_LIMIT
    assert freedom.plus.stop.end == "upper" and freedom.plus.stop.relation == "joint:FRAME:DOOR"
    assert freedom.minus.distance == pytest.approx(0) and freedom.minus.stop.end == "lower"
    kb = kb_of(SLIDER)
    (slide,) = ranges(kb, "CART").freedoms
    assert slide.plus.distance == pytest.approx(40) and slide.minus.distance == pytest.approx(10)
    assert joint_stop_text(kb, slide.plus.stop) == "the upper limit of the prismatic joint RAIL CART (50)"
    (screw,) = ranges(kb_of(LEAD), "NUT").freedoms
    ways = sorted((screw.plus, screw.minus), key=lambda way: way.distance)
    assert [w.distance for w in ways] == pytest.approx([0, 1800]) and ways[1].advance == pytest.approx(10)
    assert [w.stop.kind for w in ways] == [JOINT_LIMIT, JOINT_LIMIT]


def test_range_follows_the_value_after_a_motion():
    kb = kb_of(DOOR)
    run_task(kb, turn("DOOR", 100))
    (freedom,) = ranges(kb, "DOOR").freedoms
    assert freedom.plus.distance == pytest.approx(10) and freedom.minus.distance == pytest.approx(100)


@st.composite
def joint_chains(draw):
    """A stationary base and a chain of 1-3 links, each on a joint of a random kind with random limits."""
    n = draw(st.integers(1, 3))
    lines = ["assembly: chain", "objects:", "  L0: {shape: block, size: [10, 10, 10], stationary: true}"]
    relations = []
    for i in range(1, n + 1):
        lines.append(f"  L{i}: {{shape: block, size: [10, 10, 10], pose: {{xyz: [{20 * i}, 0, 0]}}}}")
        kind = draw(st.sampled_from(["revolute", "prismatic", "cylindrical", "screw", "fixed", "spherical"]))
        axis = draw(st.sampled_from(["[0, 0, 1]", "[1, 0, 0]"]))
        lo = draw(st.integers(-90, 0))
        hi = draw(st.integers(0, 90))
        spec = f"kind: {kind}, bodies: [L{i - 1}, L{i}], origin: [10, 0, 0]"
        if kind in ("revolute", "screw"):
            spec += f", axis: {axis}, limits: [{lo}, {hi}]"
        elif kind == "prismatic":
            spec += f", axis: {axis}, limits: [{lo // 10}, {hi // 10}]"
        elif kind == "cylindrical":
            spec += f", axis: {axis}, limits: {{turn: [{lo}, {hi}], slide: [{lo // 10}, {hi // 10}]}}"
        if kind == "screw":
            spec += ", pitch: 4"
        relations.append(f"  - joint: {{{spec}}}")
    text = "\n".join(lines + ["relations:"] + relations) + "\n"
    bodies = [f"L{i}" for i in range(1, n + 1)]
    task = st.one_of(
        st.builds(lambda b, d, axis: Move(b, by=transform_from_xyz_rpy(np.multiply(d, axis))),
                  st.sampled_from(bodies), st.integers(-12, 12), st.sampled_from([(0, 0, 1), (1, 0, 0), (1, 1, 0)])),
        st.builds(lambda b, a, p, axis: written_rotation(b, axis, a, (p, 0, 0)),
                  st.sampled_from(bodies), st.integers(-150, 150), st.sampled_from([10, 30, 50]),
                  st.sampled_from([(0, 0, 1), (1, 0, 0)])),
    )
    return text, draw(st.lists(task, min_size=1, max_size=5))


def joints_within_limits(kb: KnowledgeBase) -> list[str]:
    out = []
    tol = kb.model.tolerance
    for rel in kb.relations():
        j = joint_of(kb.net, rel)
        for bounds, at, within in ((j.turn_limits, j.turn, tol.angular), (j.slide_limits, j.slide, tol.linear)):
            if bounds is not None and not bounds[0] - within <= at <= bounds[1] + within:
                out.append(f"{rel} at {at}, limits {bounds}")
    return out


@settings(max_examples=30, deadline=None)
@given(joint_chains())
def test_laws_on_random_joint_chains(case):
    """After any accepted command every joint is within its limits and every relation holds; a refused
    command changes nothing; the motions replay the poses."""
    text, tasks = case
    kb = kb_of(text)

    def within(task, outcome, motion):
        assert joints_within_limits(kb) == [], task

    assert_laws(kb, tasks, within)
    assert joints_within_limits(kb) == []
    # and a saved file loads to the same joints' values, every relation holding
    again = KnowledgeBase(parse_assembly(dump_assembly(kb.to_model()), "f.yaml"))
    assert every_relation_holds(again) == []
    for a, b in zip(kb.relations(), again.relations(), strict=True):
        ja, jb = joint_of(kb.net, a), joint_of(again.net, b)
        assert (ja.turn, ja.slide) == pytest.approx((jb.turn, jb.slide), abs=1e-9)


#: A joint to a rigid assembly of two parts: the assembly turns on the base, its parts with it.
ASSEMBLY_ARM = """\
assembly: asm
objects:
  BASE: {shape: block, size: [20, 20, 10], stationary: true}
  ARM:
    pose: {xyz: [30, 0, 0]}
    parts:
      A1: {shape: block, size: [20, 6, 6]}
      A2: {shape: block, size: [6, 6, 20], pose: {xyz: [10, 0, 10]}}
relations:
  - joint: {kind: revolute, bodies: [BASE, ARM], origin: [10, 0, 0], axis: [0, 0, 1], limits: [-30, 30]}
"""


def test_a_joint_to_an_assembly_moves_its_parts_keeps_its_limits_and_stops_its_range():
    kb = kb_of(ASSEMBLY_ARM)
    assert kb.dof("A2").result.code == "RL"
    done = run_task(kb, turn("A2", 20, about=(10, 0, 0)))
    assert done.status == "done" and done.motions[0].bodies == ("A1", "A2", "ARM")
    assert value(kb) == pytest.approx(20)
    assert "it would be at 40 deg, past its upper limit 30 deg" in run_task(kb, turn("ARM", 20, (10, 0, 0))).reason
    (freedom,) = ranges(kb, "A1").freedoms
    assert freedom.plus.stop.kind == freedom.minus.stop.kind == JOINT_LIMIT
    assert sorted((freedom.plus.distance, freedom.minus.distance)) == pytest.approx([10, 50])


def test_a_fixed_joint_moves_its_bodies_together_as_attached_ones_do():
    text = DOOR.replace(", stationary: true", "").replace(
        "kind: revolute, bodies: [FRAME, DOOR], origin: [5, 0, 0], axis: [0, 0, 1], limits: [0, 110]",
        "kind: fixed, bodies: [FRAME, DOOR]")
    kb = kb_of(text)
    assert kb.dof("DOOR").result.code == "FIX" and kb.dof(("FRAME", "DOOR")).result.code == "FREE"
    done = run_task(kb, Move("DOOR", by=transform_from_xyz_rpy((0, 0, 5))))
    assert done.status == "done" and done.motions[0].bodies == ("DOOR", "FRAME")
    assert kb.pose("FRAME")[2, 3] == pytest.approx(5) and every_relation_holds(kb) == []


def test_a_cylindrical_joints_stops_name_the_limit_met():
    kb = kb_of(DOOR.replace(
        "kind: revolute, bodies: [FRAME, DOOR], origin: [5, 0, 0], axis: [0, 0, 1], limits: [0, 110]",
        "kind: cylindrical, bodies: [FRAME, DOOR], origin: [5, 0, 0], axis: [0, 0, 1], "
        "limits: {turn: [0, 110], slide: [-5, 5]}"))
    slide, turn = ranges(kb, "DOOR").freedoms
    assert slide.plus.distance == pytest.approx(5) and turn.plus.distance == pytest.approx(110)
    assert joint_stop_text(kb, slide.plus.stop) == "the upper limit of the cylindrical joint FRAME DOOR (5)"
    assert joint_stop_text(kb, turn.plus.stop) == "the upper limit of the cylindrical joint FRAME DOOR (110 deg)"
    assert "component" not in turn.plus.stop.to_json()
