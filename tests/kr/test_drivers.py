"""The drivers: move, establish-against, insert, break; feasibility, cooperation, refusal."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.assembly_file import Task, load_assembly, parse_assembly
from kr.drivers import run_task
from kr.geometry import transform_from_axis_angle_point, transform_from_xyz_rpy
from kr.kb import KnowledgeBase
from kr.relation_check import check_relation

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

BLOCKS = """\
assembly: blocks
objects:
  FLOOR: {shape: block, size: [200, 200, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  WALL: {shape: block, size: [10, 200, 60], pose: {xyz: [-55, 0, 30]}, stationary: true}
  B1: {shape: block, size: [20, 20, 20], pose: {xyz: [0, 0, 10]}}
  B2: {shape: block, size: [10, 10, 10], pose: {xyz: [30, 30, 40]}}
  PEG: {shape: cylinder, radius: 2, length: 20, pose: {xyz: [60, 0, 50]}}
  BASE:
    shape: block
    size: [20, 20, 20]
    pose: {xyz: [60, 0, 10]}
    features:
      H1: {kind: hole, at: [0, 0, 10], axis: [0, 0, 1], radius: 2, depth: 12}
      K1: {kind: hole, at: [5, 5, 10], axis: [0, 0, 1], profile: {rect: [4, 2]}, depth: 5}
relations:
  - against: [B1.bottom, FLOOR.top]
  - against: [BASE.bottom, FLOOR.top]
"""


def kb_of(text: str) -> KnowledgeBase:
    return KnowledgeBase(parse_assembly(text, "<test>"))


def every_relation_holds(kb: KnowledgeBase) -> list[str]:
    misses = []
    for rel in kb.relations():
        if kb.net.isa(rel, "attached"):
            continue
        kind = "against" if kb.net.isa(rel, "against") else "thread" if kb.net.isa(rel, "thread") else "fit"
        pitch = kb.net.get1(rel, "pitch") if kind == "thread" else None
        first, second = kb.net.get1(rel, "first"), kb.net.get1(rel, "second")
        misses += check_relation(kind, kb.placed(first), kb.placed(second), kb.model.tolerance, pitch)
    return misses


def moved(xyz=(0, 0, 0), axis=None, angle=0.0, about=(0, 0, 0)) -> Task:
    return Task("move", object="B1", by=transform_from_axis_angle_point(axis, np.radians(angle), about, xyz))


class TestMove:
    """move: within the body's freedom it is done; beyond it, neighbours help or it is refused."""

    def test_slide_on_the_floor(self):
        kb = kb_of(BLOCKS)
        outcome = run_task(kb, Task("move", object="B1", by=transform_from_xyz_rpy([10, -5, 0])))
        assert outcome.status == "done", outcome.reason
        assert np.allclose(kb.pose("B1")[:3, 3], [10, -5, 10])
        assert [m.bodies for m in outcome.motions] == [("B1",)]

    def test_turn_about_the_normal_anywhere(self):
        kb = kb_of(BLOCKS)
        outcome = run_task(kb, moved(axis=(0, 0, 1), angle=30, about=(5, 5, 0)))
        assert outcome.status == "done", outcome.reason

    def test_lift_is_refused_and_changes_nothing(self):
        kb = kb_of(BLOCKS)
        before = kb.net.to_data()
        outcome = run_task(kb, moved(xyz=(0, 0, 5)))
        assert outcome.status == "refused"
        assert "against:B1.bottom:FLOOR.top" in outcome.reason and "stationary" not in outcome.reason
        assert kb.net.to_data() == before

    def test_stationary_body_never_moves(self):
        kb = kb_of(BLOCKS)
        outcome = run_task(kb, Task("move", object="FLOOR", by=transform_from_xyz_rpy([1, 0, 0])))
        assert outcome.status == "refused" and "stationary" in outcome.reason

    def test_move_to_a_destination(self):
        kb = kb_of(BLOCKS)
        target = transform_from_xyz_rpy([20, 0, 10], np.radians([0, 0, 90]))
        outcome = run_task(kb, Task("move", object="B1", to=target))
        assert outcome.status == "done", outcome.reason
        assert np.allclose(kb.pose("B1"), target)

    def test_collision_is_refused_naming_both(self):
        kb = kb_of(BLOCKS)
        outcome = run_task(kb, Task("move", object="B1", by=transform_from_xyz_rpy([55, 0, 0])))
        assert outcome.status == "refused" and "B1" in outcome.reason and "BASE" in outcome.reason


class TestEstablish:
    """establish-against and insert: the minimal motion, checked, executed, the relation added."""

    def test_against(self):
        kb = kb_of(BLOCKS)
        outcome = run_task(kb, Task("establish-against", first="B2.bottom", second="B1.top"))
        assert outcome.status == "done", outcome.reason
        assert "against:B2.bottom:B1.top" in kb.relations()
        assert every_relation_holds(kb) == []
        assert kb.dof("B2").result.code == "TPR"

    def test_insert(self):
        kb = kb_of(BLOCKS)
        outcome = run_task(kb, Task("insert", first="PEG.shaft", second="BASE.H1"))
        assert outcome.status == "done", outcome.reason
        assert "fit:PEG.shaft:BASE.H1" in kb.relations()
        tip = kb.placed("PEG.shaft").origin
        assert np.allclose(tip, [60, 0, 8])  # 12 deep: the hole's depth (the shaft is longer)
        assert kb.dof("PEG").result.code == "TLR"

    def test_insert_again_slides_to_the_new_depth(self):
        kb = kb_of(BLOCKS)
        assert run_task(kb, Task("insert", first="PEG.shaft", second="BASE.H1")).status == "done"
        outcome = run_task(kb, Task("insert", first="PEG.shaft", second="BASE.H1", depth=5))
        assert outcome.status == "done", outcome.reason
        assert np.allclose(kb.placed("PEG.shaft").origin, [60, 0, 15])
        assert kb.relations().count("fit:PEG.shaft:BASE.H1") == 1

    def test_against_that_holds_is_done_without_motion(self):
        kb = kb_of(BLOCKS)
        outcome = run_task(kb, Task("establish-against", first="B1.bottom", second="FLOOR.top"))
        assert outcome.status == "done" and outcome.motions == ()

    def test_insert_too_deep_is_refused(self):
        kb = kb_of(BLOCKS)
        before = kb.net.to_data()
        outcome = run_task(kb, Task("insert", first="PEG.shaft", second="BASE.H1", depth=15))
        assert outcome.status == "refused" and "depth 15 exceeds the hole's depth 12" in outcome.reason
        assert kb.net.to_data() == before

    def test_profiles_must_match(self):
        kb = kb_of(BLOCKS)
        before = kb.net.to_data()
        outcome = run_task(kb, Task("insert", first="PEG.shaft", second="BASE.K1"))
        assert outcome.status == "refused" and "profile" in outcome.reason, outcome.reason
        assert kb.net.to_data() == before

    def test_fig15_no_progress(self):
        """Paper Fig. 15: B1 attached to B2, then B2 against B1: never possible."""
        kb = KnowledgeBase(load_assembly(EXAMPLES / "fig15.yaml"))
        before = kb.net.to_data()
        outcome = run_task(kb, kb.model.tasks[0])
        assert outcome.status == "refused" and "no progress" in outcome.reason
        assert kb.net.to_data() == before

    def test_break_then_the_body_is_free(self):
        kb = kb_of(BLOCKS)
        outcome = run_task(kb, Task("break", first="B1.bottom", second="FLOOR.top"))
        assert outcome.status == "done"
        assert kb.dof("B1").result.code == "FREE"
        assert run_task(kb, moved(xyz=(0, 0, 5))).status == "done"


class TestCooperation:
    """Paper Fig. 17: a motion done partly by B1 alone and partly with neighbours."""

    def test_fig17_partly_alone_partly_together(self):
        kb = KnowledgeBase(load_assembly(EXAMPLES / "fig17.yaml"))
        outcome = run_task(kb, Task("move", object="B1", by=transform_from_xyz_rpy([10, 0, 5])))
        assert outcome.status == "done", outcome.reason
        assert [m.bodies for m in outcome.motions] == [("B1",), ("B1", "B2", "B3", "B4", "B5")]
        assert np.allclose(outcome.motions[0].matrix[:3, 3], [10, 0, 0])
        assert np.allclose(outcome.motions[1].matrix[:3, 3], [0, 0, 5])
        assert every_relation_holds(kb) == []


MOVES = st.one_of(
    st.tuples(st.just("slide"), st.sampled_from(["B1", "B2"]),
              st.tuples(*[st.integers(-20, 20)] * 3)),
    st.tuples(st.just("turn"), st.sampled_from(["B1", "B2"]), st.tuples(st.integers(-90, 90), st.integers(-10, 10))),
    st.tuples(st.just("against"), st.just("B2"), st.just(None)),
    st.tuples(st.just("break"), st.just("B2"), st.just(None)),
)


def _task(kind, body, arg) -> Task:
    if kind == "slide":
        return Task("move", object=body, by=transform_from_xyz_rpy(arg))
    if kind == "turn":
        angle, x = arg
        return Task("move", object=body, by=transform_from_axis_angle_point((0, 0, 1), np.radians(angle), (x, 0, 0)))
    if kind == "against":
        return Task("establish-against", first="B2.bottom", second="B1.top")
    return Task("break", first="B2.bottom", second="B1.top")


@settings(max_examples=30, deadline=None)
@given(st.lists(MOVES, min_size=1, max_size=6))
def test_laws_of_task_sequences(steps):
    """Laws: accepted tasks keep every relation; refused ones change nothing; the motions replay the poses."""
    kb = kb_of(BLOCKS)
    start = {name: kb.pose(name) for name in kb.objects()}
    poses = dict(start)
    for step in steps:
        before = kb.net.to_data()
        outcome = run_task(kb, _task(*step))
        if outcome.status == "refused":
            assert kb.net.to_data() == before
            continue
        assert every_relation_holds(kb) == []
        for motion in outcome.motions:
            for body in motion.bodies:
                poses[body] = motion.matrix @ poses[body]
    for name in kb.objects():
        assert np.allclose(poses[name], kb.pose(name), atol=1e-7), name


@st.composite
def small_assemblies(draw):
    """A stationary floor with 2-4 blocks of random sizes on it, some stacked, and a random task list."""
    n = draw(st.integers(2, 4))
    lines = ["assembly: random", "objects:",
             "  FLOOR: {shape: block, size: [400, 400, 10], pose: {xyz: [0, 0, -5]}, stationary: true}"]
    relations: list[str] = []
    heights: list[float] = []  # the top of each block
    centres: list[tuple[float, float]] = []
    for i in range(n):
        sx, sy, sz = (draw(st.integers(4, 20)) for _ in range(3))
        stacked = i > 0 and draw(st.booleans())
        if stacked:
            z = heights[i - 1] + sz / 2
            x, y = centres[i - 1]
            relations.append(f"  - against: [B{i}.bottom, B{i - 1}.top]")
        else:
            z, (x, y) = sz / 2, (60 * i - 90, draw(st.integers(-50, 50)))
            relations.append(f"  - against: [B{i}.bottom, FLOOR.top]")
        lines.append(f"  B{i}: {{shape: block, size: [{sx}, {sy}, {sz}], pose: {{xyz: [{x}, {y}, {z}]}}}}")
        heights.append(z + sz / 2)
        centres.append((x, y))
    text = "\n".join(lines + ["relations:"] + relations) + "\n"
    bodies = [f"B{i}" for i in range(n)]
    task = st.one_of(
        st.builds(lambda b, v: Task("move", object=b, by=transform_from_xyz_rpy(v)),
                  st.sampled_from(bodies), st.tuples(*[st.integers(-15, 15)] * 3)),
        st.builds(lambda b, a, p, axis: Task("move", object=b, by=transform_from_axis_angle_point(
            axis, np.radians(a), (p, 0, 0))), st.sampled_from(bodies), st.integers(-120, 120),
            st.integers(-20, 20), st.sampled_from([(0, 0, 1), (1, 0, 0)])),
        st.builds(lambda a, b: Task("establish-against", first=f"{a}.bottom", second=f"{b}.top"),
                  st.sampled_from(bodies), st.sampled_from(bodies + ["FLOOR"])),
        st.builds(lambda a, b: Task("break", first=f"{a}.bottom", second=f"{b}.top"),
                  st.sampled_from(bodies), st.sampled_from(bodies + ["FLOOR"])),
    )
    return text, draw(st.lists(task, min_size=1, max_size=5))


@settings(max_examples=25, deadline=None)
@given(small_assemblies())
def test_laws_on_random_assemblies(case):
    """The same laws on random small assemblies: relations hold, refusals change nothing, motions replay."""
    text, tasks = case
    kb = kb_of(text)
    poses = {name: kb.pose(name) for name in kb.objects()}
    for task in tasks:
        if task.op == "establish-against" and task.first.split(".")[0] == task.second.split(".")[0]:
            continue
        before = kb.net.to_data()
        outcome = run_task(kb, task)
        if outcome.status == "refused":
            assert kb.net.to_data() == before, outcome.reason
            continue
        assert every_relation_holds(kb) == [], task
        for motion in outcome.motions:
            for body in motion.bodies:
                poses[body] = motion.matrix @ poses[body]
    for name in kb.objects():
        assert np.allclose(poses[name], kb.pose(name), atol=1e-7), name
