"""The sweep: its neighbours from the grid and its skipped poses answer as testing every body at every pose;
its number of poses is finite and bounded, and a way too long to test is refused, naming the body."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.geometry.transforms import transform_from_axis_angle_point, transform_from_xyz_rpy
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from kr.model.tasks import Move
from kr.motion import drivers
from kr.motion.drivers import MAX_SWEEP_SAMPLES, run_task

TWO = """\
assembly: two
objects:
  A: {shape: block, size: [10, 10, 10]}
  B: {shape: block, size: [10, 10, 10], pose: {xyz: [30, 0, 0]}}
"""

#: A small block on a long way: a wall 1 thick stands across it half way, between two
#: of the poses 2000 / 512 apart that the old cap tested (1000 and 1003.9).
LONG_WAY = """\
assembly: long-way
objects:
  PIN: {shape: block, size: [2, 2, 2]}
  WALL: {shape: block, size: [1, 50, 50], pose: {xyz: [1001.95, 0, 0]}}
"""


def kb_of(text: str) -> KnowledgeBase:
    return KnowledgeBase(parse_assembly(text, "<test>"))


class TestSampleCount:
    """Whatever the numbers, the count is finite and bounded; beyond the bound the motion is refused, naming the body."""

    @pytest.mark.filterwarnings("ignore:overflow encountered:RuntimeWarning")  # lengths of 1e308 overflow to inf
    def test_a_move_of_1e308_is_refused_naming_the_body(self):
        """It crashed with OverflowError (the count was ceil(inf)); the loader bounds it, the sweep does not trust it."""
        kb = kb_of(TWO)
        before = kb.net.to_data()
        outcome = run_task(kb, Move("A", by=transform_from_xyz_rpy([1e308, 0, 0])))
        assert outcome.status == "refused"
        assert f"A would have to be tested at more than {MAX_SWEEP_SAMPLES} poses on its way" in outcome.reason
        assert kb.net.to_data() == before

    def test_a_body_1e_320_thick_is_refused_naming_it(self):
        """Its step, half its smallest half-extent, is nothing: the way would need endless poses (it crashed)."""
        model = parse_assembly(TWO, "<test>")
        thin = dataclasses.replace(model.objects["A"], size=(1e-320, 10.0, 10.0))
        kb = KnowledgeBase(dataclasses.replace(model, objects={**model.objects, "A": thin}))
        outcome = run_task(kb, Move("A", by=transform_from_xyz_rpy([5, 0, 0])))
        assert outcome.status == "refused"
        assert "A would have to be tested at more than" in outcome.reason
        assert "in steps of at most 2.5e-321: half its smallest half-extent" in outcome.reason

    def test_a_way_just_within_the_bound_is_swept(self):
        """The bound: a 2-unit block may go MAX_SWEEP_SAMPLES / 2 in one sweep (steps of 0.5), not further."""
        kb = kb_of("assembly: one\nobjects:\n  PIN: {shape: block, size: [2, 2, 2]}\n")
        far = MAX_SWEEP_SAMPLES * 0.5
        assert run_task(kb, Move("PIN", by=transform_from_xyz_rpy([far, 0, 0]))).status == "done"
        outcome = run_task(kb, Move("PIN", by=transform_from_xyz_rpy([far + 1, 0, 0])))
        assert outcome.status == "refused" and "PIN would have to be tested at more than" in outcome.reason

    def test_a_long_way_past_a_thin_wall_is_tested_all_along(self):
        """2,000 along for a 2-unit block is 4,000 steps of 0.5: the old cap (512 per half turn, steps of 3.9)
        stepped over the wall 1 thick and let the block through it."""
        kb = kb_of(LONG_WAY)
        outcome = run_task(kb, Move("PIN", by=transform_from_xyz_rpy([2000, 0, 0])))
        assert outcome.status == "refused"
        assert "the motion would make PIN interpenetrate WALL" in outcome.reason and "on the way" in outcome.reason

    def test_the_same_way_beside_the_wall_is_done(self):
        kb = kb_of(LONG_WAY)
        assert run_task(kb, Move("PIN", by=transform_from_xyz_rpy([0, 40, 0]))).status == "done"
        outcome = run_task(kb, Move("PIN", by=transform_from_xyz_rpy([2000, 0, 0])))
        assert outcome.status == "done", outcome.reason
        assert kb.pose("PIN")[:3, 3].tolist() == [2000.0, 40.0, 0.0]


def every_body_at_every_pose(monkeypatch: pytest.MonkeyPatch) -> None:
    """The sweep without its grid and its skips: each body's neighbours by comparing every centre, every pose tested."""

    def compare_every_centre(kb, point, distance):
        _, radii = kb.primitive_radii()
        return np.flatnonzero(np.linalg.norm(kb.primitive_centres() - point, axis=1) <= distance + radii)

    monkeypatch.setattr(drivers, "_broad_phase_near", compare_every_centre)
    monkeypatch.setattr(drivers, "_poses_to_skip", lambda gap, speed: 0.0)


def scene(rng: np.random.Generator, n: int) -> str:
    """``n`` free blocks and cylinders of many sizes, placed and turned at random in a box 120 wide."""
    lines = ["assembly: scene", "objects:"]
    for k in range(n):
        xyz = [round(float(v), 3) for v in rng.uniform(-60, 60, 3)]
        rpy = [round(float(v), 1) for v in rng.uniform(-180, 180, 3)]
        pose = f"pose: {{xyz: {xyz}, rpy: {rpy}}}"
        if rng.random() < 0.7:
            size = [round(float(v), 3) for v in rng.uniform(0.5, 25, 3)]
            lines.append(f"  S{k}: {{shape: block, size: {size}, {pose}}}")
        else:
            radius, length = (round(float(v), 3) for v in rng.uniform(0.5, 12, 2))
            lines.append(f"  S{k}: {{shape: cylinder, radius: {radius}, length: {length}, {pose}}}")
    return "\n".join(lines) + "\n"


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(2, 14), turn=st.sampled_from([0.0, 30.0, 170.0]),
       far=st.sampled_from([5.0, 40.0, 300.0]))
def test_the_grid_and_the_skips_give_the_verdict_of_testing_everything(seed, n, turn, far):
    """Random scenes, a random body moved (slid, or turned too): the same outcome, reason and poses either way."""
    rng = np.random.default_rng(seed)
    text = scene(rng, n)
    fast = kb_of(text)
    body, target = (f"S{k}" for k in rng.choice(n, size=2, replace=False))
    # Half the time straight through another body and beyond, else anywhere.
    way = 2.0 * (fast.pose(target)[:3, 3] - fast.pose(body)[:3, 3]) if rng.random() < 0.5 else \
        rng.normal(size=3) * far / np.sqrt(3)
    motion = transform_from_axis_angle_point(rng.normal(size=3), np.radians(turn), rng.uniform(-60, 60, 3), way)
    outcome = run_task(fast, Move(body, by=motion))
    with pytest.MonkeyPatch.context() as patch:
        every_body_at_every_pose(patch)
        slow = kb_of(text)
        expected = run_task(slow, Move(body, by=motion))
    assert (outcome.status, outcome.reason) == (expected.status, expected.reason)
    assert np.allclose(fast.pose(body), slow.pose(body), rtol=0.0, atol=1e-9)


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2**32 - 1))
def test_the_grid_agrees_with_the_poses_after_done_and_refused_tasks(seed):
    """A run of moves, some done and some refused (rolled back): the grid answers from the poses the network holds."""
    rng = np.random.default_rng(seed)
    n = 12
    kb = kb_of(scene(rng, n))
    names, radii = kb.primitive_radii()
    for _ in range(6):
        body = f"S{rng.integers(n)}"
        run_task(kb, Move(body, by=transform_from_xyz_rpy(rng.normal(size=3) * 40)))
        poses = np.array([kb.pose(name)[:3, 3] for name in names])  # read from the network, not the table
        for _ in range(4):
            point, distance = rng.uniform(-80, 80, 3), float(rng.uniform(0, 40))
            expected = np.flatnonzero(np.linalg.norm(poses - point, axis=1) <= distance + radii)
            assert np.array_equal(drivers._broad_phase_near(kb, point, distance), expected)
