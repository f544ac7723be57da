"""Benchmark: the task-level drivers on generated assemblies of 1,000 to 100,000 bodies.

Run by hand: ``python -m bench.drivers_bench`` (``--sizes 1000 10000 100000``; ``--sizes 1000`` for a quick run,
``--repeat N`` for the number of repeats, default 5).

The assembly is the grid of ``bench.kb_bench`` (blocks side by side on a stationary
floor, against their neighbours) with a few small mechanisms beside it, clear of the
grid. Timed, each as a whole task through :func:`kr.motion.drivers.run_task` (compute,
check, execute or refuse):

- an insert (a free peg into a hole of a grid block);
- an establish-against (a free block onto a grid block's top);
- a move that needs a cooperative group of 3 (three blocks in a row on a stationary
  rail, each against the next, the first pushed along the row: it takes both others);
- a refused move that exhausts the bounded cooperative order (a grid block lifted: the
  floor is stationary, so no set can do it);
- a bolt inserted through a stack of 10 plates (through holes of radius 2.5, the bolt's
  2, the file's ``clearance: 0.5``): the sweep meets every plate, each hole cut out;
- a screw of 5 turns (a nut on a stationary threaded stud, pitch 1.5, ``moving: hole``):
  the whole helix, 1,800 degrees, is swept;
- an establish-against that must swing an RL body (a door leaf on a pin, open 90
  degrees, brought back against its stop: the least motion is not one the leaf may
  make, so the drivers solve the angle about its pin).

Each task is timed on its own, best of ``--repeat`` runs: after each run it is undone,
untimed (its relation broken, the body moved back), so that every run starts from the
same state. Every size is loaded first and the runs go size after size in turn, so a
change in the machine's load meets every size alike. The baseline, measured in the
same run, is one ``dof`` of one body (the knowledge base's basic question); the ratios
say how many DOF questions each task costs. The aims: each task under 100 ms at 10,000 bodies, growing with the
neighbourhood searched, not the assembly: insert and establish-against at 100,000
bodies within 2x their time at 10,000 (the growth from each size to the next, and from
the first to the last, is printed per task).

The broad phase's share is measured directly too: the sweep's question "which bodies
can this one come near on its way" (the free block's sphere, 40 further), asked of the
knowledge base's grid (:mod:`kr.kb.broad_phase`) and answered by comparing every
body's centre (what the sweep did before the grid), best of ``--repeat``; and, once
per knowledge base, reading the bodies' centres and radii and filing them in the grid.
"""

from __future__ import annotations

import argparse
import contextlib
import functools
import itertools
import math
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import TypeVar

import numpy as np

from bench.kb_bench import grid
from kr.geometry.transforms import transform_from_axis_angle_point, transform_from_xyz_rpy
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.tasks import Break, EstablishAgainst, Insert, Move, Screw, Task
from kr.motion import drivers
from kr.motion.drivers import Outcome, _broad_phase_near, run_task

T = TypeVar("T")

#: Where the holed mechanisms stand: clear of the grid (x, y >= -5) and of the rail.
STACK_XY = (0, -400)
STUD_XY = (100, -400)
HINGE_XY = (300, -400)
PLATES = 10
BOLT_DEPTH = 25  # through all 10 plates (20 thick), its tip 5 below the stack
TURNS = 5


def _plates() -> tuple[str, str]:
    """A stack of 10 plates with aligned through holes, the bolt above it on their axis."""
    x, y = STACK_XY
    objects = "".join(
        f"  PLATE{k}: {{shape: block, size: [20, 20, 2], pose: {{xyz: [{x}, {y}, {2 * k + 1}]}}"
        + (", stationary: true" if k == 0 else "")
        + ", features: {H: {kind: hole, at: [0, 0, 1], axis: [0, 0, 1], radius: 2.5, depth: 2, through: true}}}\n"
        for k in range(PLATES))
    objects += f"  BOLT: {{shape: cylinder, radius: 2, length: 30, pose: {{xyz: [{x}, {y}, {2 * PLATES + 20}]}}}}\n"
    relations = "".join(f"  - against: [PLATE{k}.bottom, PLATE{k - 1}.top]\n" for k in range(1, PLATES))
    return objects, relations


def _nut() -> tuple[str, str]:
    """A nut threaded (pitch 1.5) on a stationary stud, half way up it."""
    x, y = STUD_XY
    objects = (f"  STUD: {{shape: cylinder, radius: 4, length: 40, pose: {{xyz: [{x}, {y}, 20]}}, stationary: true}}\n"
               f"  NUT: {{shape: block, size: [14, 14, 6], pose: {{xyz: [{x}, {y}, 14]}}, features: "
               "{thread: {kind: hole, at: [0, 0, 3], axis: [0, 0, 1], radius: 4, depth: 6, through: true}}}\n")
    return objects, "  - thread: {shaft: STUD.shaft, hole: NUT.thread, pitch: 1.5}\n"


def _door() -> tuple[str, str]:
    """examples/hinge.yaml flattened, its upper leaf open 90 degrees, a stop at the leaf's back when shut."""
    x, y = HINGE_XY
    hole = "features: {H: {kind: hole, at: [-15, 0, 15], axis: [0, 0, 1], radius: 3, depth: 30, through: true}}"
    objects = (f"  FRAME: {{shape: block, size: [10, 40, 80], pose: {{xyz: [{x - 15}, {y}, 30]}}, stationary: true}}\n"
               f"  STOP: {{shape: block, size: [10, 10, 30], pose: {{xyz: [{x + 25}, {y + 10}, 45]}}, "
               "stationary: true}\n"
               f"  LEAF1: {{shape: block, size: [40, 10, 30], pose: {{xyz: [{x + 15}, {y}, 15]}}, {hole}}}\n"
               f"  LEAF2: {{shape: block, size: [40, 10, 30], pose: {{xyz: [{x}, {y - 15}, 45], rpy: [0, 0, -90]}}, "
               f"{hole}}}\n"
               f"  PIN: {{shape: cylinder, radius: 3, length: 64, pose: {{xyz: [{x}, {y}, 32]}}}}\n")
    relations = ("  - fit: {shaft: PIN.shaft, hole: LEAF1.H, kind: restricted}\n"
                 "  - fit: [PIN.shaft, LEAF2.H]\n"
                 "  - against: [LEAF2.bottom, LEAF1.top]\n"
                 "  - attached: [FRAME, LEAF1]\n")
    return objects, relations


def _assembly(n: int) -> tuple[str, int]:
    """The grid of about ``n`` blocks, plus a free block, a peg and its socket, a row of three on a rail,
    the stack of plates and its bolt, the nut on its stud and the door on its hinge."""
    text, _ = grid(n)
    side = max(2, round(math.sqrt(n)))
    mid = 10 * (side // 2)
    extra = (f"  LOOSE: {{shape: block, size: [4, 4, 4], pose: {{xyz: [{mid}, {mid}, 30]}}}}\n"
             f"  PEG: {{shape: cylinder, radius: 1, length: 10, pose: {{xyz: [0, {10 * side + 20}, 40]}}}}\n"
             f"  SOCKET: {{shape: block, size: [10, 10, 10], pose: {{xyz: [0, {10 * side + 20}, 0]}}, "
             "features: {H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 1, depth: 4}}}\n"
             "  RAIL: {shape: block, size: [40, 10, 10], pose: {xyz: [10, -200, -10]}, stationary: true}\n"
             + "".join(f"  R{i}: {{shape: block, size: [10, 10, 10], pose: {{xyz: [{10 * i}, -200, 0]}}}}\n"
                       for i in range(3)))
    rows = ("  - against: [R0.bottom, RAIL.top]\n  - against: [R1.bottom, RAIL.top]\n"
            "  - against: [R2.bottom, RAIL.top]\n  - against: [R0.right, R1.left]\n"
            "  - against: [R1.right, R2.left]\n")
    for objects, relations in (_plates(), _nut(), _door()):
        extra += objects
        rows += relations
    head, relations = text.split("relations:\n")
    head = head.replace("assembly: grid\n", "assembly: grid\nclearance: 0.5\n", 1)
    return head + extra + "relations:\n" + relations + rows, side


def _timed(fn: Callable[[], T], repeat: int = 1) -> tuple[float, T]:
    """The best of ``repeat`` runs (at least one) in seconds, and the last run's value."""
    start = time.perf_counter()
    value = fn()
    best = time.perf_counter() - start
    for _ in range(repeat - 1):
        start = time.perf_counter()
        value = fn()
        best = min(best, time.perf_counter() - start)
    return best, value


@dataclass(frozen=True)
class Case:
    """A timed task, the status it must end in, and how to undo it (untimed): tasks, then a body moved back."""

    task: Task
    expected: str
    undo: tuple[Task, ...] = ()
    back: str | None = None  # moved back to where it was before the task, after ``undo``


def _cases(mid: str) -> dict[str, Case]:
    """The timed tasks by the name the table prints, each with its undoing."""
    up5 = transform_from_xyz_rpy([0, 0, 5])
    hinge = (HINGE_XY[0], HINGE_XY[1], 0.0)
    return {
        "insert": Case(Insert("PEG.shaft", "SOCKET.H"), "done", (Break("PEG.shaft", "SOCKET.H"),), "PEG"),
        "against": Case(EstablishAgainst("LOOSE.bottom", f"{mid}.top"), "done",
                        (Break("LOOSE.bottom", f"{mid}.top"),), "LOOSE"),
        "group of 3": Case(Move("R0", by=transform_from_xyz_rpy([5, 0, 0])), "done",
                           (Move("R2", by=transform_from_xyz_rpy([-5, 0, 0])),)),
        "refused": Case(Move(mid, by=up5), "refused"),
        "10 plates": Case(Insert("BOLT.shaft", f"PLATE{PLATES - 1}.H", depth=BOLT_DEPTH), "done",
                          (Break("BOLT.shaft", f"PLATE{PLATES - 1}.H"),), "BOLT"),
        "screw 5": Case(Screw("STUD.shaft", "NUT.thread", TURNS, moving="hole"), "done",
                        (Screw("STUD.shaft", "NUT.thread", -TURNS, moving="hole"),)),
        # Swung open again about the pin (a ``to`` would take the straight screw motion, the same here).
        "door (RL)": Case(EstablishAgainst("LEAF2.back", "STOP.front"), "done",
                          (Break("LEAF2.back", "STOP.front"),
                           Move("LEAF2", by=transform_from_axis_angle_point((0, 0, 1), math.radians(-90), hinge)))),
    }


NAMES = ("insert", "against", "group of 3", "refused", "10 plates", "screw 5", "door (RL)")


def _check(name: str, case: Case, outcome: Outcome) -> None:
    """The task ended as expected (a group of 3 moved three bodies)."""
    if outcome.status != case.expected:
        raise SystemExit(f"{name}: expected {case.expected}, got {outcome.status}: {outcome.reason}")
    if name == "group of 3" and len(outcome.motions[-1].bodies) != 3:
        raise SystemExit(f"group of 3: moved {outcome.motions[-1].bodies}")


def _undo(kb: KnowledgeBase, name: str, case: Case, pose: np.ndarray | None) -> None:
    """Put the knowledge base back as it was before the case's task (untimed); ``pose``: ``case.back``'s before."""
    back = () if case.back is None or pose is None else (Move(case.back, to=pose),)
    for task in case.undo + back:
        outcome = run_task(kb, task)
        if outcome.status != "done":
            raise SystemExit(f"{name}: undoing with {task}: expected done, got {outcome.status}: {outcome.reason}")


def _broad_phase(kb: KnowledgeBase, body: str, repeat: int) -> tuple[float, float]:
    """The sweep's question for ``body`` (its sphere, 40 further): (grid, every centre compared), best of ``repeat``."""
    names, radii = kb.primitive_radii()
    index = kb.primitive_index()
    centre = kb.pose(body)[:3, 3]
    distance = 40.0 + float(radii[index[body]])
    grid_s, near = _timed(lambda: _broad_phase_near(kb, centre, distance), repeat)
    every_s, every = _timed(lambda: np.flatnonzero(
        np.linalg.norm(kb.primitive_centres() - centre, axis=1) <= distance + radii), repeat)
    if not np.array_equal(near, every):
        raise SystemExit(f"broad phase: the grid found {[names[j] for j in near]}, comparing every centre "
                         f"{[names[j] for j in every]}")
    return grid_s, every_s


@dataclass
class _Subject:
    """One size's knowledge base, its middle grid block, every body's pose at the start, and its times."""

    kb: KnowledgeBase
    mid: str
    start: dict[str, np.ndarray]
    times: dict[str, float]

    def best(self, key: str, seconds: float) -> None:
        self.times[key] = min(self.times.get(key, math.inf), seconds)


def _load(n: int) -> _Subject:
    """The assembly of about ``n`` grid blocks, loaded (timed), with its broad-phase table built (timed)."""
    text, side = _assembly(n)
    load_s, kb = _timed(lambda: KnowledgeBase.from_text(text, "<bench>"))
    # Once per knowledge base, like loading: the bodies' radii and centres for the
    # collision broad phase, filed in its grid (kept afterwards, only moved bodies re-read).
    warm_s, _ = _timed(kb.primitive_centres)
    start = {body: kb.pose(body).copy() for body in kb.objects()}
    return _Subject(kb, f"B{side // 2}_{side // 2}", start, {"bodies": len(kb.objects()), "load": load_s,
                                                             "warm": warm_s})


def _run(subject: _Subject, name: str, case: Case, first: bool) -> float:
    """One timed run of ``case`` on ``subject``, checked, then undone (untimed).

    A refused task is checked to leave the knowledge base as it was on its ``first``
    run only: the whole network's snapshot takes minutes at 100,000 bodies.
    """
    kb = subject.kb
    pose = None if case.back is None else kb.pose(case.back).copy()
    before = kb.net.to_data() if case.expected == "refused" and first else None  # untimed
    t, outcome = _timed(functools.partial(run_task, kb, case.task))
    _check(name, case, outcome)
    if before is not None and kb.net.to_data() != before:
        raise SystemExit(f"{name}: the refused task changed the knowledge base")
    moved = {body for m in outcome.motions for body in m.bodies}
    _undo(kb, name, case, pose)
    if any(not np.allclose(kb.pose(body), subject.start[body], atol=1e-9) for body in moved):
        raise SystemExit(f"{name}: undoing it left {sorted(moved)} elsewhere")
    return t


@contextlib.contextmanager
def _every_centre() -> Iterator[None]:
    """The sweep as it was before the grid (``--compare``): each body's neighbours found by comparing every body's
    centre, and every pose tested."""

    def compare_every_centre(kb: KnowledgeBase, point: np.ndarray, distance: float) -> np.ndarray:
        _, radii = kb.primitive_radii()
        return np.flatnonzero(np.linalg.norm(kb.primitive_centres() - point, axis=1) <= distance + radii)

    def test_every_pose(gap: float, speed: float) -> float:
        return 0.0

    saved = drivers._broad_phase_near, drivers._poses_to_skip
    drivers._broad_phase_near, drivers._poses_to_skip = compare_every_centre, test_every_pose
    try:
        yield
    finally:
        drivers._broad_phase_near, drivers._poses_to_skip = saved


def measure(sizes: list[int], repeat: int = 5, compare: bool = False) -> list[dict[str, float]]:
    """Each size's times: every size loaded first, then each measurement taken at every size in turn, ``repeat``
    rounds, the best kept: a change in the machine's load meets every size alike, so the growth is the code's.

    With ``compare``, each run is followed by one without the grid (:func:`_every_centre`), kept as ``NAME old``.
    """
    subjects = [_load(n) for n in sizes]
    for _ in range(max(1, repeat)):
        for subject in subjects:
            subject.best("dof", _timed(functools.partial(subject.kb.dof, subject.mid))[0])
            grid_s, every_s = _broad_phase(subject.kb, "LOOSE", 1)
            subject.best("grid", grid_s)
            subject.best("every", every_s)
    for name in NAMES:
        for round_ in range(max(1, repeat)):
            for subject in subjects:
                subject.best(name, _run(subject, name, _cases(subject.mid)[name], first=round_ == 0))
                if compare:
                    with _every_centre():
                        subject.best(f"{name} old", _run(subject, name, _cases(subject.mid)[name], first=False))
    return [subject.times for subject in subjects]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 10000])
    parser.add_argument("--repeat", type=int, default=5, help="runs of each task; the best is kept (default 5)")
    parser.add_argument("--compare", action="store_true",
                        help="also time each task without the grid: every centre compared, every pose tested")
    args = parser.parse_args()
    print("drivers benchmark: one task each on a generated grid, best of "
          f"{args.repeat} (ms, and x N single-body dof questions)")
    print(f"{'bodies':>7} {'dof (base)':>10} " + " ".join(f"{k:>14}" for k in NAMES))
    rows = measure(args.sizes, args.repeat, args.compare)
    for r in rows:
        base = r["dof"]
        cells = " ".join(f"{1e3 * r[k]:.1f} x{r[k] / base:.0f}".rjust(14) for k in NAMES)
        print(f"{r['bodies']:>7.0f} {1e3 * r['dof']:>10.2f} {cells}", flush=True)
        print(f"        (loaded in {r['load']:.1f} s; once per knowledge base, the broad phase's table and grid: "
              f"{1e3 * r['warm']:.0f} ms; under 100 ms: "
              + ", ".join(f"{k} {'yes' if r[k] < 0.1 else 'NO'}" for k in NAMES) + ")")
        print(f"        (broad phase, one sweep's neighbours: grid {1e6 * r['grid']:.0f} us, "
              f"every centre compared {1e6 * r['every']:.0f} us, x{r['every'] / r['grid']:.1f})", flush=True)
    for a, b in itertools.pairwise(rows):
        _growth(a, b)
    if len(rows) > 2:
        _growth(rows[0], rows[-1])
    if args.compare:
        print("without the grid (each body's neighbours by every centre compared, every pose tested), ms, and the "
              "time with the grid over it:")
        for r in rows:
            print(f"{r['bodies']:>7.0f} {'':>10} "
                  + " ".join(f"{1e3 * r[f'{k} old']:.1f} x{r[k] / r[f'{k} old']:.2f}".rjust(14) for k in NAMES))
        for a, b in itertools.pairwise(rows):
            print(f"growth from {a['bodies']:.0f} to {b['bodies']:.0f} bodies without the grid: "
                  + ", ".join(f"{k} x{b[f'{k} old'] / a[f'{k} old']:.2f}" for k in NAMES))
    print("(x N: the task costs N single-body dof questions of the same run; the aim for insert and against: "
          "within x2 from 10,000 to 100,000 bodies)")


def _growth(a: dict[str, float], b: dict[str, float]) -> None:
    """Each task's time at ``b``'s size over ``a``'s, and the broad phase's (grid, and every centre compared)."""
    growth = ", ".join(f"{k} x{b[k] / a[k]:.2f}" for k in NAMES)
    print(f"growth from {a['bodies']:.0f} to {b['bodies']:.0f} bodies: {growth}; broad phase: grid "
          f"x{b['grid'] / a['grid']:.2f}, every centre x{b['every'] / a['every']:.2f}")


if __name__ == "__main__":
    main()
