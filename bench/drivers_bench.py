"""Benchmark: the task-level drivers on generated assemblies of 1,000 and 10,000 bodies.

Run by hand: ``python -m bench.drivers_bench`` (``--sizes 1000`` for a quick run).

The assembly is the grid of ``bench.kb_bench`` (blocks side by side on a stationary
floor, against their neighbours) with a free peg and a free block beside it. Timed, each
as a whole task through :func:`kr.motion.drivers.run_task` (compute, check, execute or refuse):

- an insert (the peg into a hole of a grid block);
- an establish-against (the free block onto a grid block's top);
- a move that needs a cooperative group of 3 (three blocks in a row on a stationary
  rail, each against the next, the first pushed along the row: it takes both others);
- a refused move that exhausts the bounded cooperative order (a grid block lifted: the
  floor is stationary, so no set can do it).

The baseline, measured in the same run, is one ``dof`` of one body (the knowledge base's
basic question); the ratios say how many DOF questions each task costs. The aim: each
task under 100 ms at 10,000 bodies, growing with the neighbourhood searched, not the
assembly (compare the two sizes).
"""

from __future__ import annotations

import argparse
import functools
import math
import time
from collections.abc import Callable
from typing import TypeVar

from bench.kb_bench import grid
from kr.geometry.transforms import transform_from_xyz_rpy
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.tasks import EstablishAgainst, Insert, Move
from kr.motion.drivers import run_task

T = TypeVar("T")


def _assembly(n: int) -> tuple[str, int]:
    """The grid of about ``n`` blocks, plus a free block, a peg and its socket, and a row of three on a rail."""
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
    head, relations = text.split("relations:\n")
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


def measure(n: int) -> dict[str, float]:
    """Time each task once on a fresh copy of the assembly (a refused one must change nothing)."""
    text, side = _assembly(n)
    kb = KnowledgeBase.from_text(text, "<bench>")
    mid = f"B{side // 2}_{side // 2}"
    # Once per knowledge base, like loading: the bodies' radii and centres for the
    # collision broad phase (kept afterwards, only moved bodies re-read).
    warm_s, _ = _timed(kb.primitive_centres)
    dof_s, _ = _timed(lambda: kb.dof(mid), 5)
    tasks = {
        "insert": (Insert("PEG.shaft", "SOCKET.H"), "done"),
        "against": (EstablishAgainst("LOOSE.bottom", f"{mid}.top"), "done"),
        "group of 3": (Move("R0", by=transform_from_xyz_rpy([5, 0, 0])), "done"),
        "refused": (Move(mid, by=transform_from_xyz_rpy([0, 0, 5])), "refused"),
    }
    times: dict[str, float] = {"bodies": len(kb.objects()), "dof": dof_s, "warm": warm_s}
    for name, (task, expected) in tasks.items():
        before = kb.net.to_data() if expected == "refused" else None
        t, outcome = _timed(functools.partial(run_task, kb, task))
        if outcome.status != expected:
            raise SystemExit(f"{name}: expected {expected}, got {outcome.status}: {outcome.reason}")
        if before is not None and kb.net.to_data() != before:
            raise SystemExit("the refused task changed the knowledge base")
        if name == "group of 3" and len(outcome.motions[-1].bodies) != 3:
            raise SystemExit(f"group of 3: moved {outcome.motions[-1].bodies}")
        times[name] = t
    return times


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 10000])
    args = parser.parse_args()
    print("drivers benchmark: one task each on a generated grid (ms, and x N single-body dof questions)")
    names = ("insert", "against", "group of 3", "refused")
    print(f"{'bodies':>7} {'dof (base)':>10} " + " ".join(f"{k:>16}" for k in names))
    rows = []
    for n in args.sizes:
        r = measure(n)
        rows.append(r)
        base = r["dof"]
        cells = " ".join(f"{1e3 * r[k]:.1f} x{r[k] / base:.0f}".rjust(16) for k in names)
        warm = f"(once per knowledge base: {1e3 * r['warm']:.0f} ms)"
        print(f"{r['bodies']:>7.0f} {1e3 * r['dof']:>10.2f} {cells}   {warm}")
    if len(rows) >= 2:
        a, b = rows[0], rows[-1]
        growth = ", ".join(f"{k} x{b[k] / a[k]:.2f}" for k in ("insert", "against", "group of 3", "refused"))
        print(f"growth from {a['bodies']:.0f} to {b['bodies']:.0f} bodies: {growth}")
    print("(x N: the task costs N single-body dof questions of the same run)")


if __name__ == "__main__":
    main()
