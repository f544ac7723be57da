"""The drivers: move, establish-against, insert, break; feasibility, cooperation, refusal."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.geometry.tolerance import Tolerance
from kr.geometry.transforms import transform_from_axis_angle_point, transform_from_xyz_rpy
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import load_assembly, parse_assembly
from kr.model.poses import matrix_from_written
from kr.model.tasks import Break, EstablishAgainst, Insert, Move, Screw, Task
from kr.motion.drivers import Motion, describe_motion, run_task
from tests.conftest import EXAMPLES, noisy_numbers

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
    return [miss for rel in kb.relations() for miss in kb.relation_misses(rel)]


def moved(xyz=(0, 0, 0), axis=None, angle=0.0, about=(0, 0, 0)) -> Move:
    return Move("B1", by=transform_from_axis_angle_point(axis, np.radians(angle), about, xyz))


class TestMove:
    """move: within the body's freedom it is done; beyond it, neighbours help or it is refused."""

    def test_slide_on_the_floor(self):
        kb = kb_of(BLOCKS)
        outcome = run_task(kb, Move("B1", by=transform_from_xyz_rpy([10, -5, 0])))
        assert outcome.status == "done", outcome.reason
        assert np.allclose(kb.pose("B1")[:3, 3], [10, -5, 10])
        assert [m.bodies for m in outcome.motions] == [("B1",)]

    def test_turn_about_the_normal_anywhere(self):
        kb = kb_of(BLOCKS)
        M = transform_from_axis_angle_point((0, 0, 1), np.radians(30), (5, 5, 0))
        start = kb.pose("B1")
        outcome = run_task(kb, moved(axis=(0, 0, 1), angle=30, about=(5, 5, 0)))
        assert outcome.status == "done", outcome.reason
        assert np.allclose(kb.pose("B1"), M @ start)

    def test_turn_about_a_tilted_axis_is_refused(self):
        kb = kb_of(BLOCKS)
        outcome = run_task(kb, moved(axis=(1, 0, 0), angle=10, about=(0, 0, 0)))
        assert outcome.status == "refused" and "against:B1.bottom:FLOOR.top" in outcome.reason

    def test_lift_is_refused_and_changes_nothing(self):
        kb = kb_of(BLOCKS)
        before = kb.net.to_data()
        outcome = run_task(kb, moved(xyz=(0, 0, 5)))
        assert outcome.status == "refused"
        assert "against:B1.bottom:FLOOR.top" in outcome.reason and "stationary" not in outcome.reason
        assert kb.net.to_data() == before

    def test_stationary_body_never_moves(self):
        kb = kb_of(BLOCKS)
        outcome = run_task(kb, Move("FLOOR", by=transform_from_xyz_rpy([1, 0, 0])))
        assert outcome.status == "refused" and "stationary" in outcome.reason

    def test_passing_through_a_body_on_the_way_is_refused(self):
        """WALL stands between B1 and where it is sent: the end pose is clear, the way is not."""
        kb = kb_of(BLOCKS)
        before = kb.net.to_data()
        outcome = run_task(kb, Move("B1", by=transform_from_xyz_rpy([-80, 0, 0])))
        assert outcome.status == "refused"
        assert "the motion would make B1 interpenetrate WALL" in outcome.reason and "on the way" in outcome.reason
        assert kb.net.to_data() == before

    def test_move_to_a_destination(self):
        kb = kb_of(BLOCKS)
        target = transform_from_xyz_rpy([20, 0, 10], np.radians([0, 0, 90]))
        outcome = run_task(kb, Move("B1", to=target))
        assert outcome.status == "done", outcome.reason
        assert np.allclose(kb.pose("B1"), target)

    def test_collision_is_refused_naming_both(self):
        kb = kb_of(BLOCKS)
        before = kb.net.to_data()
        outcome = run_task(kb, Move("B1", by=transform_from_xyz_rpy([55, 0, 0])))
        assert outcome.status == "refused"
        assert "the motion would make B1 interpenetrate BASE" in outcome.reason
        assert kb.net.to_data() == before


class TestEstablish:
    """establish-against and insert: the minimal motion, checked, executed, the relation added."""

    def test_against(self):
        kb = kb_of(BLOCKS)
        outcome = run_task(kb, EstablishAgainst("B2.bottom", "B1.top"))
        assert outcome.status == "done", outcome.reason
        assert "against:B2.bottom:B1.top" in kb.relations()
        assert every_relation_holds(kb) == []
        assert kb.dof("B2").result.code == "TPR"

    def test_insert(self):
        kb = kb_of(BLOCKS)
        outcome = run_task(kb, Insert("PEG.shaft", "BASE.H1"))
        assert outcome.status == "done", outcome.reason
        assert "fit:PEG.shaft:BASE.H1" in kb.relations()
        tip = kb.placed("PEG.shaft").origin
        assert np.allclose(tip, [60, 0, 8])  # 12 deep: the hole's depth (the shaft is longer)
        assert kb.dof("PEG").result.code == "TLR"

    def test_insert_again_slides_to_the_new_depth(self):
        kb = kb_of(BLOCKS)
        assert run_task(kb, Insert("PEG.shaft", "BASE.H1")).status == "done"
        outcome = run_task(kb, Insert("PEG.shaft", "BASE.H1", depth=5))
        assert outcome.status == "done", outcome.reason
        assert np.allclose(kb.placed("PEG.shaft").origin, [60, 0, 15])
        assert kb.relations().count("fit:PEG.shaft:BASE.H1") == 1

    def test_against_that_holds_is_done_without_motion(self):
        kb = kb_of(BLOCKS)
        outcome = run_task(kb, EstablishAgainst("B1.bottom", "FLOOR.top"))
        assert outcome.status == "done" and outcome.motions == ()

    def test_insert_too_deep_is_refused(self):
        kb = kb_of(BLOCKS)
        before = kb.net.to_data()
        outcome = run_task(kb, Insert("PEG.shaft", "BASE.H1", depth=15))
        assert outcome.status == "refused" and "depth 15 exceeds the hole's depth 12" in outcome.reason
        assert kb.net.to_data() == before

    def test_profiles_must_match(self):
        kb = kb_of(BLOCKS)
        before = kb.net.to_data()
        outcome = run_task(kb, Insert("PEG.shaft", "BASE.K1"))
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
        outcome = run_task(kb, Break("B1.bottom", "FLOOR.top"))
        assert outcome.status == "done"
        assert kb.dof("B1").result.code == "FREE"
        assert run_task(kb, moved(xyz=(0, 0, 5))).status == "done"


class TestCooperation:
    """Paper Fig. 17: a motion done partly by B1 alone and partly with neighbours."""

    def test_fig17_partly_alone_partly_together(self):
        kb = KnowledgeBase(load_assembly(EXAMPLES / "fig17.yaml"))
        outcome = run_task(kb, Move("B1", by=transform_from_xyz_rpy([10, 0, 5])))
        assert outcome.status == "done", outcome.reason
        assert [m.bodies for m in outcome.motions] == [("B1",), ("B1", "B2", "B3", "B4", "B5")]
        assert np.allclose(outcome.motions[0].matrix[:3, 3], [10, 0, 0])
        assert np.allclose(outcome.motions[1].matrix[:3, 3], [0, 0, 5])
        assert every_relation_holds(kb) == []


MOVES = st.one_of(
    st.tuples(st.just("slide"), st.sampled_from(["B1", "B2"]),
              st.tuples(*[st.integers(-20, 20)] * 3)),
    st.tuples(st.just("turn"), st.sampled_from(["B1", "B2"]), st.tuples(st.integers(-90, 90), st.integers(-10, 10))),
    # written rotations, beyond half a turn either way: carried out as written, every turn
    st.tuples(st.just("rotate"), st.sampled_from(["B1", "B2"]),
              st.tuples(st.integers(-720, 720), st.integers(-10, 10))),
    st.tuples(st.just("against"), st.just("B2"), st.just(None)),
    st.tuples(st.just("break"), st.just("B2"), st.just(None)),
)


def _task(kind, body, arg) -> Task:
    if kind == "slide":
        return Move(body, by=transform_from_xyz_rpy(arg))
    if kind == "turn":
        angle, x = arg
        return Move(body, by=transform_from_axis_angle_point((0, 0, 1), np.radians(angle), (x, 0, 0)))
    if kind == "rotate":
        angle, x = arg
        return written_rotation(body, (0, 0, 1), angle, (x, 0, 0))
    if kind == "against":
        return EstablishAgainst("B2.bottom", "B1.top")
    return Break("B2.bottom", "B1.top")


def written_rotation(body: str, axis, angle: float, about) -> Move:
    """``move: {object: body, by: {rotate: {axis, angle, about}}}`` as the task reader builds it."""
    written = {"rotate": {"axis": tuple(map(float, axis)), "angle": float(angle), "about": tuple(map(float, about))}}
    return Move(body, by=matrix_from_written(written), written=written)


def replay(motion: Motion) -> np.ndarray:
    """A motion's matrix from its recorded form (``kr run --program``): about its axis, then translate."""
    data = motion.to_json()
    M = transform_from_axis_angle_point(data["axis"], np.radians(data["angle"]), data["point"], data["translation"])
    assert np.allclose(M, motion.matrix, atol=1e-7)
    return M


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
                poses[body] = replay(motion) @ poses[body]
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
        st.builds(lambda b, v: Move(b, by=transform_from_xyz_rpy(v)),
                  st.sampled_from(bodies), st.tuples(*[st.integers(-15, 15)] * 3)),
        st.builds(lambda b, a, p, axis: Move(b, by=transform_from_axis_angle_point(
            axis, np.radians(a), (p, 0, 0))), st.sampled_from(bodies), st.integers(-120, 120),
            st.integers(-20, 20), st.sampled_from([(0, 0, 1), (1, 0, 0)])),
        st.builds(lambda b, a, p: written_rotation(b, (0, 0, 1), a, (p, 0, 0)),
                  st.sampled_from(bodies), st.integers(-720, 720), st.integers(-20, 20)),
        st.builds(lambda a, b: EstablishAgainst(f"{a}.bottom", f"{b}.top"),
                  st.sampled_from(bodies), st.sampled_from(bodies + ["FLOOR"])),
        st.builds(lambda a, b: Break(f"{a}.bottom", f"{b}.top"),
                  st.sampled_from(bodies), st.sampled_from(bodies + ["FLOOR"])),
    )
    return text, draw(st.lists(task, min_size=1, max_size=5))


@settings(max_examples=25, deadline=None)
@given(small_assemblies())
def test_laws_on_random_assemblies(case):
    """The same laws on random small assemblies: relations hold, refusals change nothing, motions replay."""
    text, tasks = case
    tasks = [task for task in tasks
             if not (isinstance(task, EstablishAgainst) and task.first.split(".")[0] == task.second.split(".")[0])]
    assert_laws(kb_of(text), tasks)


def assert_laws(kb, tasks, check_motion=lambda task, outcome, motion: None):
    """Carry out ``tasks``: a refusal changes nothing, a done task keeps every relation, and the
    recorded motions replay the poses; ``check_motion`` asserts more of each motion."""
    poses = {name: kb.pose(name) for name in kb.objects()}
    for task in tasks:
        before = kb.net.to_data()
        outcome = run_task(kb, task)
        if outcome.status == "refused":
            assert kb.net.to_data() == before, outcome.reason
            continue
        assert every_relation_holds(kb) == [], task
        for motion in outcome.motions:
            check_motion(task, outcome, motion)
            for body in motion.bodies:
                poses[body] = replay(motion) @ poses[body]
    for name in kb.objects():
        assert np.allclose(poses[name], kb.pose(name), atol=1e-7), name


#: examples/bolt.yaml with the nut hanging 2 below its seat on the thread (pitch 1.5), the seat not made.
LOOSE_BOLT = (EXAMPLES / "bolt.yaml").read_text(encoding="utf-8").replace(
    "  - against: [NUT.top, PLATE.bottom]\n", "").replace("pose: {xyz: [0, 0, -8]}", "pose: {xyz: [0, 0, -10]}")

THREAD_TASKS = st.one_of(
    st.builds(lambda turns, moving: Screw("BOLT.shaft", "NUT.thread", turns, moving),
              st.one_of(st.integers(-4, 4), st.floats(-4, 4, allow_nan=False)), st.sampled_from(["shaft", "hole"])),
    st.just(EstablishAgainst("NUT.top", "PLATE.bottom")),
    st.just(Break("NUT.top", "PLATE.bottom")),
    st.builds(lambda angle: written_rotation("NUT", (0, 0, 1), angle, (0, 0, 0)), st.integers(-720, 720)),
)


@settings(max_examples=25, deadline=None)
@given(st.lists(THREAD_TASKS, min_size=1, max_size=5))
def test_laws_of_screws_and_seats(tasks):
    """The laws on a bolt and nut: screws, seating the nut along the thread, breaks and turns keep every
    relation, a refusal changes nothing, and the recorded motions (turns and all) replay the poses."""
    def screw_turns_as_asked(task, outcome, motion):
        if isinstance(task, Screw):
            assert np.isclose(motion.to_json()["turns"], task.turns, atol=1e-9) or len(outcome.motions) > 1

    assert_laws(kb_of(LOOSE_BOLT), tasks, screw_turns_as_asked)


class TestSearchAndRange:
    """The cooperative search reaches whole attached groups, and a share out of range lets a larger set try."""

    def test_a_slide_off_the_supporting_face_takes_the_body_on_top_along(self):
        kb = kb_of(BLOCKS)
        assert run_task(kb, EstablishAgainst("B2.bottom", "B1.top")).status == "done"
        outcome = run_task(kb, moved(xyz=(-5, 0, 0)))
        assert outcome.status == "done", outcome.reason
        assert [m.bodies for m in outcome.motions] == [("B1", "B2")]  # B1 alone would slide out from under B2
        assert every_relation_holds(kb) == []

    def test_a_long_attached_chain_is_one_node_of_the_search(self):
        n = 9
        text = ["assembly: chain", "objects:"]
        text += [f"  A{i}: {{shape: block, size: [10, 10, 10], pose: {{xyz: [{10 * i}, 0, 0]}}}}" for i in range(n)]
        text += [f"  C: {{shape: block, size: [10, 10, 10], pose: {{xyz: [{10 * n}, 0, 0]}}}}", "relations:"]
        text += [f"  - attached: [A{i}, A{i + 1}]" for i in range(n - 1)]
        text += [f"  - against: [A{n - 1}.right, C.left]"]
        kb = kb_of("\n".join(text) + "\n")
        outcome = run_task(kb, Move("A0", by=transform_from_xyz_rpy([5, 0, 0])))
        assert outcome.status == "done", outcome.reason
        assert set(outcome.motions[-1].bodies) == {*(f"A{i}" for i in range(n)), "C"}

    def test_neighbourhood_holds_every_set_the_whole_graph_gives(self):
        """Law (the neighbourhood's docstring): its cooperative order is the whole graph's, up to the radius."""
        kb = KnowledgeBase(load_assembly(EXAMPLES / "fig17.yaml"))
        for radius in range(0, 4):
            near = list(kb.cooperative_order("B1", max_size=radius + 1, radius=radius))
            whole = list(kb.cooperative_order("B1", max_size=radius + 1))
            assert near == whole, radius


RIGID = """\
assembly: rigid
objects:
  FLOOR: {shape: block, size: [200, 200, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  CART:
    pose: {xyz: [0, 0, 5]}
    parts:
      BODY: {shape: block, size: [20, 10, 10]}
      LID: {shape: block, size: [20, 10, 2], pose: {xyz: [0, 0, 6]}}
  MECH:
    pose: {xyz: [60, 0, 5]}
    parts:
      BASE: {shape: block, size: [10, 10, 10]}
      TOP: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 10]}}
    relations:
      - against: [TOP.bottom, BASE.top]
relations:
  - against: [BODY.bottom, FLOOR.top]
  - against: [BASE.bottom, FLOOR.top]
"""


class TestAssemblies:
    """Rigid assemblies move whole; an assembly named in a move moves with all its parts."""

    def test_a_rigid_part_takes_its_assembly_along(self):
        kb = kb_of(RIGID)
        outcome = run_task(kb, Move("LID", by=transform_from_xyz_rpy([5, 0, 0])))
        assert outcome.status == "done", outcome.reason
        assert set(outcome.motions[0].bodies) == {"CART", "BODY", "LID"}
        assert np.allclose(kb.pose("CART")[:3, 3], [5, 0, 5]) and np.allclose(kb.pose("BODY")[:3, 3], [5, 0, 5])

    def test_moving_a_mechanism_moves_every_part(self):
        kb = kb_of(RIGID)
        outcome = run_task(kb, Move("MECH", by=transform_from_xyz_rpy([0, 7, 0])))
        assert outcome.status == "done", outcome.reason
        assert set(outcome.motions[0].bodies) == {"MECH", "BASE", "TOP"}
        assert np.allclose(kb.pose("TOP")[:3, 3], [60, 7, 15])

    def test_a_mechanism_part_moves_alone(self):
        kb = kb_of(RIGID)
        outcome = run_task(kb, Move("TOP", by=transform_from_xyz_rpy([2, 0, 0])))
        assert outcome.status == "done", outcome.reason
        assert outcome.motions[0].bodies == ("TOP",) and np.allclose(kb.pose("BASE")[:3, 3], [60, 0, 5])


class TestSweep:
    """The way to a pose is tested too: through the partner of an against no, out of a broken fit yes."""

    def test_against_does_not_pass_through_its_partner(self):
        kb = kb_of(BLOCKS)
        before = kb.net.to_data()
        # WALL's left face is its far side from B1: putting B1's right face there takes B1 through WALL.
        outcome = run_task(kb, EstablishAgainst("B1.right", "WALL.left"))
        assert outcome.status == "refused" and "interpenetrate WALL" in outcome.reason and "on the way" in outcome.reason
        assert kb.net.to_data() == before

    def test_a_broken_fit_can_be_drawn_out(self):
        kb = kb_of(BLOCKS)
        assert run_task(kb, Insert("PEG.shaft", "BASE.H1")).status == "done"
        assert run_task(kb, Break("PEG.shaft", "BASE.H1")).status == "done"
        outcome = run_task(kb, Move("PEG", by=transform_from_xyz_rpy([0, 0, 30])))
        assert outcome.status == "done", outcome.reason


class TestDescribeMotion:
    """Motions are printed to the tolerance: no rounding noise, no turn that is none within it."""

    @pytest.mark.parametrize("angle, xyz, text", [
        (4.9e-16, (21.000000000000025, 1.5e-17, 0), "translate (21, 0, 0)"),
        (5e-7, (0, 0, 5), "translate (0, -5e-06, 5)"),  # the turn's shift of the origin stays
        (np.radians(89.99999999999999), (0, 0, 0), "turn 90 deg about (0, 0, 1) through (10, 0, 0)"),
        (np.radians(22.26874449529688), (0, 0, 2.2e-16),
         "turn 22.2687 deg about (0, 0, 1) through (10, 0, 0)"),
        (0.0, (1e-9, 0, 0), "no motion"),
    ], ids=["noise-turn", "turn-within-tolerance", "quarter-turn", "noise-translation", "none"])
    def test_text(self, angle, xyz, text):
        M = transform_from_axis_angle_point((0, 0, 1), angle, (10, 0, 0), xyz)
        assert describe_motion(M) == text

    def test_the_files_tolerance_decides(self):
        """A coarser tolerance shows fewer digits and drops larger turns."""
        M = transform_from_axis_angle_point((0, 0, 1), 1e-4, (10, 0, 0), (1.23456, 0, 0))
        assert describe_motion(M).startswith("turn 0.0057 deg about (0, 0, 1)")
        assert describe_motion(M, Tolerance(1e-3, 1e-3)) == "translate (1.235, 0, 0)"

    def test_the_outcomes_of_the_tasks_print_no_noise(self):
        """Establishing a tilted block on a turned one: its motions and the refusal after it are round."""
        kb = kb_of(TILTED)
        texts = []
        for task in kb.model.tasks:
            outcome = run_task(kb, task)
            texts += [describe_motion(m.matrix, kb.model.tolerance) for m in outcome.motions]
            texts.append(outcome.reason or "")
        assert texts[0] == ("turn 22.2687 deg about (0.104994, -0.994473, 0) through (-21.966884, -2.319213, 27.686459)")
        assert noisy_numbers(" ".join(texts), kb.model.tolerance.linear) == []


TILTED = """\
assembly: tilted
objects:
  FLOOR: {shape: block, size: [300, 300, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  B3: {shape: block, size: [10, 10, 10], pose: {xyz: [-60, 4, 40], rpy: [10, 20, 33.3]}}
  B4: {shape: block, size: [20, 20, 20], pose: {xyz: [-60, 0, 10], rpy: [0, 0, 45]}}
  B5: {shape: block, size: [10, 10, 10], pose: {xyz: [-20, 4, 5], rpy: [0, 0, 33.3]}}
relations:
  - against: [B4.bottom, FLOOR.top]
  - against: [B5.bottom, FLOOR.top]
tasks:
  - establish-against: [B3.bottom, B4.top]
  - establish-against: [B3.left, B5.right]
"""
