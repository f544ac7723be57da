"""Benchmark: the task-level drivers on generated assemblies of 1,000 and 10,000 bodies.

Run by hand: ``python -m bench.drivers_bench`` (``--sizes 1000`` for a quick run,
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
same state. The baseline, measured in the same run, is one ``dof`` of one body (the
knowledge base's basic question); the ratios say how many DOF questions each task
costs. The aim: each task under 100 ms at 10,000 bodies, growing with the
neighbourhood searched, not the assembly (compare the two sizes).
"""

from __future__ import annotations

import argparse
import functools
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import TypeVar

import numpy as np

from bench.kb_bench import grid
from kr.geometry.transforms import transform_from_axis_angle_point, transform_from_xyz_rpy
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.tasks import Break, EstablishAgainst, Insert, Move, Screw, Task
from kr.motion.drivers import Outcome, run_task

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


def measure(n: int, repeat: int = 5) -> dict[str, float]:
    """Time each task, best of ``repeat``, on one copy of the assembly, undoing it after each run."""
    text, side = _assembly(n)
    kb = KnowledgeBase.from_text(text, "<bench>")
    mid = f"B{side // 2}_{side // 2}"
    # Once per knowledge base, like loading: the bodies' radii and centres for the
    # collision broad phase (kept afterwards, only moved bodies re-read).
    warm_s, _ = _timed(kb.primitive_centres)
    dof_s, _ = _timed(lambda: kb.dof(mid), repeat)
    times: dict[str, float] = {"bodies": len(kb.objects()), "dof": dof_s, "warm": warm_s}
    start = {body: kb.pose(body).copy() for body in kb.objects()}
    for name, case in _cases(mid).items():
        best = math.inf
        for _ in range(max(1, repeat)):
            pose = None if case.back is None else kb.pose(case.back).copy()
            before = kb.net.to_data() if case.expected == "refused" else None  # untimed: a second or so
            t, outcome = _timed(functools.partial(run_task, kb, case.task))
            _check(name, case, outcome)
            if before is not None and kb.net.to_data() != before:
                raise SystemExit(f"{name}: the refused task changed the knowledge base")
            best = min(best, t)
            moved = {body for m in outcome.motions for body in m.bodies}
            _undo(kb, name, case, pose)
            if any(not np.allclose(kb.pose(body), start[body], atol=1e-9) for body in moved):
                raise SystemExit(f"{name}: undoing it left {sorted(moved)} elsewhere")
        times[name] = best
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 10000])
    parser.add_argument("--repeat", type=int, default=5, help="runs of each task; the best is kept (default 5)")
    args = parser.parse_args()
    print("drivers benchmark: one task each on a generated grid, best of "
          f"{args.repeat} (ms, and x N single-body dof questions)")
    print(f"{'bodies':>7} {'dof (base)':>10} " + " ".join(f"{k:>14}" for k in NAMES))
    rows = []
    for n in args.sizes:
        r = measure(n, args.repeat)
        rows.append(r)
        base = r["dof"]
        cells = " ".join(f"{1e3 * r[k]:.1f} x{r[k] / base:.0f}".rjust(14) for k in NAMES)
        print(f"{r['bodies']:>7.0f} {1e3 * r['dof']:>10.2f} {cells}")
        print(f"        (once per knowledge base: {1e3 * r['warm']:.0f} ms; under 100 ms: "
              + ", ".join(f"{k} {'yes' if r[k] < 0.1 else 'NO'}" for k in NAMES) + ")")
    if len(rows) >= 2:
        a, b = rows[0], rows[-1]
        growth = ", ".join(f"{k} x{b[k] / a[k]:.2f}" for k in NAMES)
        print(f"growth from {a['bodies']:.0f} to {b['bodies']:.0f} bodies: {growth}")
    print("(x N: the task costs N single-body dof questions of the same run)")


if __name__ == "__main__":
    main()
