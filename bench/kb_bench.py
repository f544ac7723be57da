"""Benchmark: the knowledge base on generated assemblies of 1,000 and 10,000 bodies.

Run by hand: ``python -m bench.kb_bench`` (``--sizes 1000`` for a quick run).

Two shapes, each with against and fit relations:

- a *stack*: blocks piled up, each against the one below and pinned into it by a
  shaft in a hole (so each body keeps one rotation: RL);
- a *grid*: blocks side by side on a stationary floor, each against the floor and its
  right and back neighbours, every other one pinned to the floor.

Timed: loading the file (parse, validate, build the frames) against the C safe YAML
loader alone on the same text; the DOF of every body (each body's ``dof`` slot, its
if-needed demon running the default rule set); the contact graph; the first 100 sets
of the cooperative order for a body in the middle. The figures are printed with the
ratios the issue aims at: load / bare parse (aim <= 3), DOF of all bodies (aim < 2 s
at 10,000), first 100 sets (aim < 50 ms), and the growth from 1,000 to 10,000 bodies
(aim: no faster than linear, i.e. <= 10x for 10x the bodies).
"""

from __future__ import annotations

import argparse
import itertools
import math
import time

import yaml

from kr.kb.knowledge_base import KnowledgeBase
from kr.search.cooperative import cooperative_order

_PIN = ("features: {{H: {{kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 1, depth: 4}}, "
        "S: {{kind: shaft, at: [0, 0, -8], axis: [0, 0, -1], radius: 1, length: 3}}}}")


def stack(n: int) -> tuple[str, str]:
    """A pile of ``n`` blocks, each against and pinned into the one below; returns (text, middle body)."""
    lines = ["assembly: stack", "objects:"]
    for i in range(n):
        extra = ", stationary: true" if i == 0 else ""
        lines.append(f"  B{i}: {{shape: block, size: [10, 10, 10], pose: {{xyz: [0, 0, {10 * i}]}}{extra}, "
                     + _PIN.format() + "}")
    lines.append("relations:")
    for i in range(1, n):
        lines.append(f"  - against: [B{i}.bottom, B{i - 1}.top]")
        lines.append(f"  - fit: [B{i}.S, B{i - 1}.H]")
    return "\n".join(lines) + "\n", f"B{n // 2}"


def grid(n: int) -> tuple[str, str]:
    """About ``n`` blocks in a square grid on a stationary floor; returns (text, middle body)."""
    side = max(2, round(math.sqrt(n)))
    size = 10 * side
    lines = ["assembly: grid", "objects:",
             f"  FLOOR: {{shape: block, size: [{size}, {size}, 10], "
             f"pose: {{xyz: [{size / 2 - 5}, {size / 2 - 5}, -10]}},"
             " stationary: true, features: {"
             + ", ".join(f"H{i}_{j}: {{kind: hole, at: [{10 * i - size / 2 + 5}, {10 * j - size / 2 + 5}, 5], "
                         "axis: [0, 0, 1], radius: 1, depth: 4}"
                         for i in range(side) for j in range(side) if (i + j) % 2 == 0)
             + "}}"]
    for i, j in itertools.product(range(side), repeat=2):
        lines.append(f"  B{i}_{j}: {{shape: block, size: [10, 10, 10], pose: {{xyz: [{10 * i}, {10 * j}, 0]}}, "
                     + _PIN.format() + "}")
    lines.append("relations:")
    for i, j in itertools.product(range(side), repeat=2):
        lines.append(f"  - against: [B{i}_{j}.bottom, FLOOR.top]")
        if (i + j) % 2 == 0:
            lines.append(f"  - fit: [B{i}_{j}.S, FLOOR.H{i}_{j}]")
        if i + 1 < side:
            lines.append(f"  - against: [B{i}_{j}.right, B{i + 1}_{j}.left]")
        if j + 1 < side:
            lines.append(f"  - against: [B{i}_{j}.back, B{i}_{j + 1}.front]")
    return "\n".join(lines) + "\n", f"B{side // 2}_{side // 2}"


def _timed(fn):
    start = time.perf_counter()
    value = fn()
    return time.perf_counter() - start, value


def measure(kind: str, n: int) -> dict[str, float]:
    """Time every operation on one generated assembly."""
    text, middle = (stack if kind == "stack" else grid)(n)
    parse_s, _ = _timed(lambda: yaml.load(text, Loader=yaml.CSafeLoader))
    load_s, kb = _timed(lambda: KnowledgeBase.from_text(text, f"<{kind}>"))
    bodies = [name for name in kb.objects()]
    dof_s, answers = _timed(lambda: [kb.dof_slot(b)["code"] for b in bodies])
    cached_s, _ = _timed(lambda: [kb.dof_slot(b) for b in bodies])
    graph_s, graph = _timed(kb.contact_graph)
    stationary = kb.stationary()
    order_s, sets = _timed(lambda: list(itertools.islice(cooperative_order(graph, middle, stationary), 100)))
    return {"bodies": len(bodies), "parse": parse_s, "load": load_s, "dof": dof_s, "cached": cached_s,
            "graph": graph_s, "order": order_s, "sets": len(sets), "codes": len(set(answers))}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 10000])
    args = parser.parse_args()
    print("kb benchmark: generated stacks and grids (times in seconds)")
    print(f"{'shape':<6} {'bodies':>6} {'yaml':>8} {'load':>8} {'load/yaml':>9} {'dof all':>8} "
          f"{'per body':>9} {'cached':>8} {'graph':>7} {'100 sets':>9}")
    results: dict[tuple[str, int], dict[str, float]] = {}
    for kind in ("stack", "grid"):
        for n in args.sizes:
            r = measure(kind, n)
            results[(kind, n)] = r
            print(f"{kind:<6} {r['bodies']:>6} {r['parse']:>8.3f} {r['load']:>8.3f} {r['load'] / r['parse']:>9.2f} "
                  f"{r['dof']:>8.3f} {1e6 * r['dof'] / r['bodies']:>7.0f}us {r['cached']:>8.3f} "
                  f"{r['graph']:>7.3f} {1e3 * r['order']:>7.1f}ms")
    if len(args.sizes) >= 2:
        small, large = args.sizes[0], args.sizes[-1]
        print(f"growth from {small} to {large} bodies ({large / small:g}x):")
        for kind in ("stack", "grid"):
            a, b = results[(kind, small)], results[(kind, large)]
            print(f"  {kind}: load x{b['load'] / a['load']:.1f}, dof x{b['dof'] / a['dof']:.1f}, "
                  f"100 sets x{b['order'] / a['order']:.1f}")


if __name__ == "__main__":
    main()
