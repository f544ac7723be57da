"""The solver's round trip (issue 10): drop or nudge the poses of every example, solve, get the example back.

Each example is taken as its file gives it and as its tasks leave it (``kr run --save``).
Dropped: every pose a file may mark (:func:`~tests.kr.solve.helpers.markable`) is unknown;
the solved assembly must load strictly, every relation hold, and every ``kr dof`` answer
be the original one (moved with its part of the assembly where no stationary or given
body holds that part). Nudged: every such pose moved a little and marked rough; solved,
every relation holds, every DOF code is the original, and nothing moved far. Both again on
random towers, plate stacks and grid pieces (:mod:`tests.kr.solve.conftest`), whose DOF
answers are known from the poses they were generated in.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import zlib

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.errors import LoadError
from kr.model.loader import load_assembly, parse_assembly
from kr.model.writer import dump_assembly
from kr.solve.report import clash_lines
from kr.solve.solver import Solution, solve
from tests.conftest import EXAMPLES, ROOT
from tests.kr.solve.conftest import assemblies
from tests.kr.solve.helpers import (
    NUDGE_DEGREES,
    NUDGE_DISTANCE,
    anchor_motions,
    assembled,
    dof_answers,
    failing,
    markable,
    marked_text,
    nudges,
    same_constraint,
)

FILES = sorted(EXAMPLES.glob("*.yaml"))
CASES = [(path, state) for path in FILES for state in ("file", "assembled")]
IDS = [f"{path.stem}-{state}" for path, state in CASES]

#: How far a nudged unit may end from where it started: the nudge, and the corrections its
#: neighbours pass on to it (the most seen in the examples: 0.29 and 0.55 degrees, in a chain of four).
MOVED_AT_MOST = 10 * NUDGE_DISTANCE
TURNED_AT_MOST = math.radians(1.0)


def example(path, state):
    """The example's text and model: the file's own, or as its tasks leave it, written by the writer."""
    if state == "file":
        return path.read_text(encoding="utf-8"), load_assembly(path)
    model = assembled(path)
    return dump_assembly(model), model


def lenient(text: str):
    return parse_assembly(text, "marked.yaml", relations_must_hold=False)


def solved_and_reloaded(solution: Solution):
    """The solved model written and read back by the strict loader (every relation must hold)."""
    assert solution.ok, "\n".join(clash_lines(solution))
    again = parse_assembly(dump_assembly(solution.model), "solved.yaml")
    assert again.unsolved == (), f"the solved file still marks these poses to be solved: {again.unsolved}"
    return again


@pytest.mark.parametrize(("path", "state"), CASES, ids=IDS)
def test_dropped_poses_come_back(path, state):
    """Every markable pose dropped: solved, it loads strictly, every relation holds, every DOF answer is the original."""
    text, original = example(path, state)
    marked = lenient(marked_text(text, unknown=markable(original)))
    assert set(marked.unsolved) == set(markable(original))
    solution = solve(marked)
    again = solved_and_reloaded(solution)
    assert failing(solution.model) == {} and failing(again) == {}
    before, after, motions = dof_answers(original), dof_answers(again), anchor_motions(original, solution)
    for name in original.objects:
        if name in motions:
            assert same_constraint(before[name], after[name], motions[name]), (name, before[name], after[name])
        else:  # an assembly whose parts went different ways: only its code is the original's
            assert before[name].code == after[name].code, (name, before[name], after[name])


@pytest.mark.parametrize(("path", "state"), CASES, ids=IDS)
def test_an_assembly_that_holds_is_left_as_it_is(path, state):
    """Nothing marked and every relation holding: the solve places, moves and keeps nothing, and writes the same file."""
    _, original = example(path, state)
    solution = solve(original)
    assert solution.ok and (solution.placed, solution.moved, solution.anchored) == ((), (), ())
    assert all(np.array_equal(solution.model.body2world[n], original.body2world[n]) for n in original.objects)
    assert dump_assembly(solution.model) == dump_assembly(original)


_SOLVE_AND_DUMP = """
import sys
from kr.model.loader import load_assembly
from kr.model.writer import dump_assembly
from kr.solve.solver import solve
print(dump_assembly(solve(load_assembly(sys.argv[1], relations_must_hold=False)).model), end="")
"""


@pytest.mark.parametrize("name", ["piston", "fig17", "hinge"])
def test_the_same_file_gives_the_same_poses(name, tmp_path):
    """Deterministic: the file with its poses dropped, solved in two processes that order sets differently
    (each its own string hashing), is written the same."""
    path = EXAMPLES / f"{name}.yaml"
    marked = tmp_path / path.name
    marked.write_text(marked_text(path.read_text(encoding="utf-8"), unknown=markable(load_assembly(path))),
                      encoding="utf-8")
    runs = [subprocess.run([sys.executable, "-c", _SOLVE_AND_DUMP, str(marked)], capture_output=True, text=True,
                           check=True, cwd=ROOT, env={**os.environ, "PYTHONHASHSEED": seed}).stdout
            for seed in ("1", "2")]
    assert runs[0] == runs[1] and "pose" in runs[0]


@pytest.mark.parametrize(("path", "state"), CASES, ids=IDS)
def test_nudged_poses_settle_back(path, state):
    """Every markable pose nudged and marked rough: solved, every relation holds, every DOF code is
    the original, each answer moved with its body, and no unit moved far."""
    text, original = example(path, state)
    rng = np.random.default_rng(zlib.crc32(f"{path.name}-{state}".encode()))
    solution = solve(lenient(marked_text(text, rough=nudges(original, markable(original), rng),
                                         tol=original.tolerance)))
    again = solved_and_reloaded(solution)
    assert failing(again) == {}
    before, after = dof_answers(original), dof_answers(again)
    assert {n: c.code for n, c in after.items()} == {n: c.code for n, c in before.items()}
    for unit in solution.units.units:
        distance, angle = solution.motion_of(unit)
        assert distance <= MOVED_AT_MOST and angle <= TURNED_AT_MOST, (unit, distance, math.degrees(angle))
    # Each body's answer is the original one carried by the body's own motion from the file's pose.
    for name, unit in solution.units.unit_of.items():
        motion = again.body2world[unit] @ np.linalg.inv(original.body2world[unit])
        assert same_constraint(before[name], after[name], motion), (name, before[name], after[name])


@pytest.mark.parametrize("path", FILES, ids=[f.stem for f in FILES])
def test_markable_is_what_the_loader_lets_a_file_mark(path):
    """The objects the tests mark are those the loader accepts marked; marking any other is refused."""
    text, original = path.read_text(encoding="utf-8"), load_assembly(path)
    names = markable(original)
    assert lenient(marked_text(text, unknown=names)).unsolved == tuple(n for n in original.objects if n in names)
    for name in original.objects:
        if name not in names:
            with pytest.raises(LoadError, match=f"'pose: solve' on {name}: "):
                lenient(marked_text(text, unknown=[name]))


@settings(max_examples=40, deadline=None)
@given(generated=assemblies())
def test_generated_assemblies_solve_to_their_answers(generated):
    """A random tower, plate stack or grid piece with every pose that may be marked 'solve': solved, every
    relation holds and every DOF answer is the generated one, moved with its body, and unmoved where the
    relations fix it."""
    original = parse_assembly(generated.text, "generated.yaml")
    solution = solve(lenient(marked_text(generated.text, unknown=markable(original))))
    again = solved_and_reloaded(solution)
    assert failing(again) == {}
    before, after = dof_answers(original), dof_answers(again)
    for name in original.objects:
        motion = again.body2world[name] @ np.linalg.inv(original.body2world[name])
        assert same_constraint(before[name], after[name], motion), (name, before[name], after[name])
        if name in generated.exact:
            assert same_constraint(before[name], after[name]), (name, before[name], after[name])


@settings(max_examples=20, deadline=None)
@given(generated=assemblies(), seed=st.integers(0, 2**32 - 1))
def test_generated_assemblies_settle_back_from_nudges(generated, seed):
    """The same assemblies with every markable pose nudged and rough: solved, every relation holds, every
    DOF code is the generated one, and nothing moved far."""
    original = parse_assembly(generated.text, "generated.yaml")
    rough = nudges(original, markable(original), np.random.default_rng(seed))
    solution = solve(lenient(marked_text(generated.text, rough=rough)))
    again = solved_and_reloaded(solution)
    assert failing(again) == {}
    assert {n: c.code for n, c in dof_answers(again).items()} == {n: c.code for n, c in dof_answers(original).items()}
    for unit in solution.units.units:
        distance, angle = solution.motion_of(unit)
        assert distance <= MOVED_AT_MOST and angle <= TURNED_AT_MOST, (unit, distance, math.degrees(angle))


#: A grid piece the random grids nudged (seed 0): B0_1 pinned into the floor, B0_0 against its front.
NUDGED_PAIR = """\
assembly: grid
objects:
  FLOOR:
    shape: block
    size: [100, 100, 10]
    pose: {xyz: [0, 0, -5]}
    stationary: true
    features:
      H0_1: {kind: hole, at: [0.0, 6.0, 5.0], axis: [0, 0, 1], radius: 1.0, depth: 3.0}
  B0_0:
    shape: block
    size: [6, 6, 4]
    pose: {xyz: [0.008010708149, -0.040906446333, 2.02761324326], rpy: [0.056495059477, -0.05965946302, 0.288499740167], rough: true}
  B0_1:
    shape: block
    size: [6, 6, 4]
    pose: {xyz: [-0.044835113806, 5.97791677943, 2.001464219653], rpy: [0.222282727077, 0.161796661404, -0.119737757066], rough: true}
    features:
      S: {kind: shaft, at: [0, 0, -2.0], axis: [0, 0, -1], radius: 1.0, length: 2}
relations:
- against: [B0_0.bottom, FLOOR.top]
- against: [B0_0.back, B0_1.front]
- against: [B0_1.bottom, FLOOR.top]
- fit: [B0_1.S, FLOOR.H0_1]
"""


def test_a_nudged_pair_settles_without_turning_together():
    """Each block nudged 0.05 and 0.3 degrees: each settles by about as much, not by turning the pair about the pin."""
    solution = solve(lenient(NUDGED_PAIR))
    solved_and_reloaded(solution)
    for unit in ("B0_0", "B0_1"):
        distance, angle = solution.motion_of(unit)
        assert distance <= MOVED_AT_MOST and angle <= TURNED_AT_MOST, (unit, distance, math.degrees(angle))


def test_a_nudge_is_as_large_as_it_says():
    """The nudges move each origin by NUDGE_DISTANCE and turn by NUDGE_DEGREES (else the tests above prove little)."""
    path = EXAMPLES / "fig17.yaml"
    original = load_assembly(path)
    names = markable(original)
    moved = lenient(marked_text(path.read_text(encoding="utf-8"), rough=nudges(original, names,
                                                                              np.random.default_rng(1))))
    assert set(moved.unsolved) == set(names)
    for name in names:
        motion = moved.body2world[name] @ np.linalg.inv(original.body2world[name])
        c = original.body2world[name][:3, 3]
        assert np.linalg.norm(motion[:3, :3] @ c + motion[:3, 3] - c) == pytest.approx(NUDGE_DISTANCE)
        assert math.degrees(math.acos((np.trace(motion[:3, :3]) - 1) / 2)) == pytest.approx(NUDGE_DEGREES)
    assert len(failing(moved)) == len(moved.relations)  # every relation of fig17 involves a nudged block
