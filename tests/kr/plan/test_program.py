"""The program a plan writes: a long approach cut into shares the drivers can sweep, and every piece waiting clear.

- A thin part (tests/kr/plan/cases/foil.yaml, washer.yaml) waits further away than ``kr run`` sweeps one
  motion of it (:data:`kr.motion.drivers.MAX_SWEEP_SAMPLES` poses, in steps of half its smallest
  half-extent): ``move`` tasks bring it in equal shares, each within that, before the task making the
  relation takes the last; a thick part still comes in one task.
- A subassembly waits with its parts laid apart round it (hooks-lamp.yaml: Y beside X): its sphere, holding
  them, is laid out clear of the stationary bodies, so no part waits inside one.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import load_assembly, parse_assembly
from kr.model.tasks import EstablishAgainst, Insert, Move
from kr.model.writer import dump_assembly
from kr.motion.drivers import MAX_SWEEP_SAMPLES, run_task
from kr.plan.check import rebuild_misses
from kr.plan.planner import plan
from kr.plan.program import longest_sweep
from kr.plan.scene import clashes, scene_of
from tests.conftest import EXAMPLES

CASES = Path(__file__).resolve().parent / "cases"

#: The foil of cases/foil.yaml alone, a long way from the only other body.
FAR_FOIL = """\
assembly: far-foil
objects:
  FLOOR: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, -1000]}, stationary: true}
  FOIL: {shape: block, size: [4, 4, 0.003]}
"""


def translation(task: Move) -> np.ndarray:
    assert task.by is not None
    return np.asarray(task.by)[:3, 3]


class TestLongApproaches:
    def test_the_longest_sweep_is_the_drivers(self):
        """The foil is 0.003 thick: steps of 0.00075, so 65,536 of them go 49.152; the post's, 0.5 thick, 8,192."""
        found = plan(load_assembly(CASES / "foil.yaml"))
        assert longest_sweep(found.scene, ("FOIL",)) == pytest.approx(MAX_SWEEP_SAMPLES * 0.00075, rel=1e-12)
        assert longest_sweep(found.scene, ("POST",)) == pytest.approx(MAX_SWEEP_SAMPLES * 0.125, rel=1e-12)

    @pytest.mark.parametrize(("share", "done"), [(0.99, True), (1.01, False)])
    def test_the_drivers_sweep_that_far_and_no_further(self, share, done):
        """A move of the foil alone, far from every body: within the longest sweep it is done, beyond it refused."""
        model = parse_assembly(FAR_FOIL, "far-foil.yaml")
        longest = longest_sweep(scene_of(model), ("FOIL",))
        by = np.eye(4)
        by[2, 3] = share * longest
        outcome = run_task(KnowledgeBase(model), Move("FOIL", by=by), 0)
        assert (outcome.status == "done") is done, outcome.reason
        if not done:
            assert f"more than {MAX_SWEEP_SAMPLES} poses" in outcome.reason

    @pytest.mark.parametrize(("name", "making"), [("foil", EstablishAgainst), ("washer", Insert)])
    def test_moves_bring_a_thin_part_in_shares_each_within_it(self, name, making):
        found = plan(load_assembly(CASES / f"{name}.yaml"))
        step = found.steps[-1]
        assert step.piece == (name.upper(),)
        longest = longest_sweep(found.scene, step.piece)
        assert step.distance > longest  # too far for one sweep: the case
        moves = [t for t in step.tasks if isinstance(t, Move)]
        assert moves and step.tasks[:len(moves)] == tuple(moves)  # they lead
        assert isinstance(step.tasks[len(moves)], making)
        shares = [translation(m) for m in moves]
        approach = np.asarray(step.approach)
        for share in shares:
            assert np.allclose(share, approach * np.linalg.norm(share), atol=1e-9)  # along the approach
            assert np.linalg.norm(share) <= longest
        # What is left for the task making the relation is within it too, and they add up to the approach.
        last = step.distance - sum(float(np.linalg.norm(s)) for s in shares)
        assert 0.0 < last <= longest
        assert rebuild_misses(found.model, found.exploded()) == []

    @pytest.mark.parametrize("name", ["fig17.yaml", "plan/hooks.yaml", "bolted-joint-nut.yaml"])
    def test_a_thick_part_comes_in_one_task(self, name):
        """No leading moves: a move, when there is one, is the step's first task and its whole approach."""
        for step in plan(load_assembly(EXAMPLES / name)).steps:
            assert not any(isinstance(t, Move) for t in step.tasks[1:])
            if isinstance(step.tasks[0], Move):
                assert np.linalg.norm(translation(step.tasks[0])) == pytest.approx(step.distance, rel=1e-12)


class TestWaitingClear:
    def test_a_subassembly_and_its_waiting_parts_wait_clear_of_the_stationary_bodies(self):
        """Y waits beside X, 15.5 along +y: the lamp hangs there, were X + Y lifted only as far as they need."""
        model = load_assembly(CASES / "hooks-lamp.yaml")
        found = plan(model)
        exploded = parse_assembly(dump_assembly(found.exploded()), "exploded.yaml")
        assert clashes(scene_of(exploded)) == []
        assert rebuild_misses(model, found.exploded()) == []

    @pytest.mark.parametrize("name", ["plan/hooks.yaml", "fig17.yaml", "bolted-joint.yaml", "piston.yaml"])
    def test_no_part_waits_inside_another(self, name):
        found = plan(load_assembly(EXAMPLES / name))
        assert clashes(scene_of(parse_assembly(dump_assembly(found.exploded()), "exploded.yaml"))) == []
