"""Benchmark: the knowledge base on generated assemblies of 1,000 to 100,000 bodies.

Run by hand: ``python -m bench.kb_bench`` (``--sizes 1000`` for a quick run,
``--sizes 1000 10000 100000`` for the issue's aims, ``--load-only`` to time loading alone).

Two shapes, each with against and fit relations:

- a *stack*: blocks piled up, each against the one below and pinned into it by a
  shaft in a hole (so each body keeps one rotation: RL);
- a *grid*: blocks side by side on a stationary floor, each against the floor and its
  right and back neighbours, every other one pinned to the floor.

Each shape and size runs in a fresh process, so that its peak resident memory
(``resource.getrusage``) is its own. Timed in CPU seconds, best of ``--repeat`` runs: the bare C safe
YAML parse of the text (the baseline); reading it with :mod:`marked_yaml` (the reader
the loader uses, with the place of every value); reading and checking it into a model
(:func:`kr.model.loader.parse_assembly`); loading it whole (the model and its frames,
:meth:`KnowledgeBase.from_text`). Then, unless ``--load-only``: the DOF of every body
(each body's ``dof`` slot, its if-needed demon running the default rule set), the
contact graph, and the first 100 sets of the cooperative order for a body in the
middle. Printed with the ratios the issue aims at: load / bare parse (aim <= 3 at every
size), and the growth per 10x bodies (aim: no worse than linear, about x10).

The baseline parse runs with the cyclic garbage collector held off, as the load does
(:func:`kr.kb.build.collector_paused`): with the collector on, a parse of the grid grows
faster than its text (x25 from 1,000 to 10,000 bodies, against x13 with it off),
because every automatic full collection scans all the objects parsed so far; that
growth is the collector's, not the parser's (the floor's one long line of holes costs
no more a byte than the rest). The parse, the read and the model are timed before the
load, with nothing else alive: the full collection that ends a paused parse would
otherwise scan the loaded knowledge base as well (about a quarter of the parse at 10,000
bodies). ``(kb alive)`` is the ratio against the parse timed after the load, as the
figures before 17 December 2026 (session 19) were.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import resource
import time
from collections.abc import Callable

import yaml

from bench import timing
from kr.kb.build import collector_paused
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from kr.search.cooperative import cooperative_order
from marked_yaml import load_yaml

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


def best_of(run: Callable[[], object], repeat: int) -> float:
    """The least CPU time of ``repeat`` runs of ``run``, in seconds (the issue's figures are CPU times)."""
    return timing.best_of(run, repeat, clock=time.process_time)


def _paused(run: Callable[[], object]) -> Callable[[], object]:
    """``run`` with the collector held off, as a load holds it off."""

    def paused() -> object:
        with collector_paused():
            return run()

    return paused


def _peak_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # KiB on Linux


def measure(kind: str, n: int, repeat: int, load_only: bool) -> dict[str, float]:
    """Time every operation on one generated assembly (in this process: its peak RSS is the load's)."""
    text, middle = (stack if kind == "stack" else grid)(n)
    result: dict[str, float] = {}
    holder: list[KnowledgeBase] = []

    def load() -> None:
        holder.clear()  # the previous run's knowledge base goes first: the peak is one load's
        holder.append(KnowledgeBase.from_text(text, f"<{kind}>"))

    # The parts first, with nothing else alive: a paused parse ends with a full collection
    # (as the load's does), which with the knowledge base alive would scan it too.
    result["parse"] = best_of(_paused(lambda: yaml.load(text, Loader=yaml.CSafeLoader)), repeat)
    result["read"] = best_of(_paused(lambda: load_yaml(text, f"<{kind}>")), repeat)
    result["model"] = best_of(_paused(lambda: parse_assembly(text, f"<{kind}>")), repeat)
    result["load"] = best_of(load, repeat)
    result["rss"] = _peak_mib()  # the load's peak: the parts before it held less
    kb = holder[0]
    result["bodies"] = len(kb.objects())
    result["frames"] = len(kb.net)
    result["edges"] = kb.net.graph.number_of_edges()
    # The baseline as it was measured until 17 December (after the load, the knowledge
    # base alive, its collection scanning that too), for comparison with older figures.
    result["parse_kb"] = best_of(_paused(lambda: yaml.load(text, Loader=yaml.CSafeLoader)), repeat)
    if not load_only:
        bodies = list(kb.objects())
        result["dof"] = best_of(lambda: [kb.dof_slot(b)["code"] for b in bodies], 1)
        result["cached"] = best_of(lambda: [kb.dof_slot(b) for b in bodies], 1)
        graph = kb.contact_graph()
        result["graph"] = best_of(kb.contact_graph, repeat)
        stationary = kb.stationary()
        result["order"] = best_of(lambda: list(itertools.islice(cooperative_order(graph, middle, stationary), 100)),
                                  repeat)
    return result


def _in_child(kind: str, n: int, repeat: int, load_only: bool) -> dict[str, float]:
    """:func:`measure` in a fresh interpreter, so that each size's peak memory is its own."""
    flags = ["--load-only"] if load_only else []
    return timing.in_child("bench.kb_bench", "--one", kind, str(n), "--repeat", str(repeat), *flags)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 10000])
    parser.add_argument("--shapes", nargs="+", choices=("stack", "grid"), default=["stack", "grid"])
    parser.add_argument("--repeat", type=int, default=3, help="runs per timing, the best kept (default 3)")
    parser.add_argument("--load-only", action="store_true", help="time loading only (no DOF, graph, sets)")
    parser.add_argument("--one", nargs=2, metavar=("SHAPE", "SIZE"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        print(json.dumps(measure(args.one[0], int(args.one[1]), args.repeat, args.load_only)))
        return
    print(f"kb benchmark: generated assemblies, best of {args.repeat}, seconds; yaml = bare C-YAML parse,"
          " read = marked_yaml, model = read + checks, load = model + frames; (kb alive) = load / the parse"
          " timed after the load, as until 17 December")
    print(f"{'shape':<6} {'bodies':>6} {'frames':>8} {'yaml':>8} {'read':>8} {'model':>8} {'load':>8} "
          f"{'load/yaml':>9} {'(kb alive)':>10} {'rss MiB':>8}" + ("" if args.load_only else
                                              f" {'dof all':>8} {'per body':>9} {'cached':>7} {'graph':>7} "
                                              f"{'100 sets':>9}"))
    results: dict[tuple[str, int], dict[str, float]] = {}
    for kind in args.shapes:
        for n in args.sizes:
            r = results[(kind, n)] = _in_child(kind, n, args.repeat, args.load_only)
            line = (f"{kind:<6} {r['bodies']:>6.0f} {r['frames']:>8.0f} {r['parse']:>8.3f} {r['read']:>8.3f} "
                    f"{r['model']:>8.3f} {r['load']:>8.3f} {r['load'] / r['parse']:>9.2f} "
                    f"{r['load'] / r['parse_kb']:>10.2f} {r['rss']:>8.0f}")
            if not args.load_only:
                line += (f" {r['dof']:>8.3f} {1e6 * r['dof'] / r['bodies']:>7.0f}us {r['cached']:>7.3f} "
                         f"{r['graph']:>7.3f} {1e3 * r['order']:>7.1f}ms")
            print(line, flush=True)
    sizes = sorted(args.sizes)
    if len(sizes) >= 2:
        print("growth from each size to the next (linear: each x the bodies' x; per body: x1.0):")
        for kind in args.shapes:
            for small, large in itertools.pairwise(sizes):
                a, b = results[(kind, small)], results[(kind, large)]
                bodies = b["bodies"] / a["bodies"]
                line = (f"  {kind} {small} -> {large}: bodies x{bodies:.1f}, "
                        f"yaml x{b['parse'] / a['parse']:.1f}, load x{b['load'] / a['load']:.1f} "
                        f"(per body x{b['load'] / a['load'] / bodies:.2f}), rss x{b['rss'] / a['rss']:.1f}")
                if not args.load_only:
                    line += f", dof x{b['dof'] / a['dof']:.1f}, 100 sets x{b['order'] / a['order']:.1f}"
                print(line)


if __name__ == "__main__":
    main()
