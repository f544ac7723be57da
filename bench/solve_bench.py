"""Benchmark: ``kr solve`` on generated assemblies of 1,000 and 10,000 bodies (issue 10).

Run by hand: ``python -m bench.solve_bench`` (``--sizes 1000`` for a quick run,
``--sizes 1000 10000 --repeat 1`` for the issue's aims, ``--profile SHAPE SIZE`` for where
the solve's time goes).

The assemblies are :mod:`bench.kb_bench`'s stack (blocks piled up, each against and
pinned into the one below: every body but the bottom one RL) and grid (blocks side by
side on a stationary floor, each against the floor and its neighbours, every other one
pinned to the floor), with every non-stationary pose written ``pose: solve``. Each shape
and size runs in a fresh process. Timed in CPU seconds, best of ``--repeat`` runs, each
with the cyclic collector held off as ``kr solve`` holds it (the loads hold it off themselves):

- *strict*, the baseline: the strict load of the original file, every pose given
  (:func:`kr.model.loader.parse_assembly`: read, build, check every relation);
- *lenient*: the load of the file to solve (``relations_must_hold=False``);
- *solve*: :func:`kr.solve.solver.solve`, which must place every body and find no clash;
- *write*: the solved file's text, the original with the new poses patched in
  (:func:`cli.solve_cmd.solved_text`, what ``kr solve -o`` writes);
- *recheck*: the strict load of that text (what ``kr check`` of the solved file costs).

With ``--rough`` every such pose is instead nudged (moved 0.01, -0.02, 0.03 and turned 0.1,
-0.1, 0.2 degrees roll, pitch, yaw) and marked ``rough: true``: the solver moves each body
back by the least motion, closing the loops the nudges open. The issue sets no aim for it;
keep the sizes small (a nudged grid's loops close all together, see docs/benchmarks.md).

Printed with the ratios solve / strict and the whole of ``kr solve -o`` (lenient + solve +
write) / strict, and the growth per 10x bodies of each. Aims (issue 10): the
solve under 2 s at 1,000 bodies and 20 s at 10,000, growing linearly (x10 per 10x).
"""

from __future__ import annotations

import argparse
import cProfile
import itertools
import json
import pstats
import re
import sys
import time
from collections.abc import Callable

from bench import timing
from bench.kb_bench import grid, stack
from cli.solve_cmd import solved_text
from kr.kb.build import collector_paused
from kr.model.assembly import AssemblyModel
from kr.model.loader import parse_assembly
from kr.solve.solver import Solution, solve

#: A generated object's pose, as kb_bench writes it (one flow mapping with xyz only).
_POSE = re.compile(r"pose: \{xyz: \[([^\]]*)\]\}")
_STEPS = ("strict", "lenient", "solve", "write", "recheck")


def _nudged(match: re.Match[str]) -> str:
    x, y, z = (float(v) for v in match.group(1).split(","))
    return f"pose: {{xyz: [{x + 0.01}, {y - 0.02}, {z + 0.03}], rpy: [0.1, -0.1, 0.2], rough: true}}"


def to_solve(text: str, rough: bool = False) -> str:
    """``text`` (a kb_bench file) with every pose but the stationary objects' written ``pose: solve``,
    or with ``rough`` nudged and marked ``rough: true``."""
    return "\n".join(line if "stationary: true" in line else _POSE.sub(_nudged if rough else "pose: solve", line)
                      for line in text.split("\n"))


def best_of(run: Callable[[], object], repeat: int) -> float:
    """The least CPU time of ``repeat`` runs of ``run``, in seconds, the collector held off as ``kr solve`` holds it."""

    def paused() -> None:
        with collector_paused():
            run()

    return timing.best_of(paused, repeat, clock=time.process_time)


def _solved(model: AssemblyModel) -> Solution:
    solution = solve(model)
    done = len(solution.placed) + len(solution.moved)
    if not solution.ok or done != len(model.unsolved):
        raise SystemExit(f"{model.name}: the solve failed: {len(solution.clashes)} clash(es), "
                         f"{done} of {len(model.unsolved)} placed or moved")
    return solution


def measure(kind: str, n: int, repeat: int, rough: bool = False) -> dict[str, float]:
    """Time every step on one generated assembly, in this process."""
    posed = (stack if kind == "stack" else grid)(n)[0]
    text = to_solve(posed, rough)
    name = f"<{kind}>"
    result: dict[str, float] = {"strict": best_of(lambda: parse_assembly(posed, name), repeat)}
    model = parse_assembly(text, name, relations_must_hold=False)
    result["bodies"] = len(model.objects)
    result["unsolved"] = len(model.unsolved)
    result["lenient"] = best_of(lambda: parse_assembly(text, name, relations_must_hold=False), repeat)
    holder: list[Solution] = []

    def run_solve() -> None:
        holder.clear()
        holder.append(_solved(model))

    result["solve"] = best_of(run_solve, repeat)
    solution = holder[0]
    out: list[str] = []
    result["write"] = best_of(lambda: out.append(solved_text(text, solution)), repeat)
    result["recheck"] = best_of(lambda: parse_assembly(out[-1], name), repeat)
    return result


def profile(kind: str, n: int, top: int, rough: bool = False) -> None:
    """The solve of one generated assembly under cProfile: the top entries by own time and by cumulative time."""
    model = parse_assembly(to_solve((stack if kind == "stack" else grid)(n)[0], rough), f"<{kind}>",
                           relations_must_hold=False)
    profiler = cProfile.Profile()
    with collector_paused():
        profiler.enable()
        _solved(model)
        profiler.disable()
    stats = pstats.Stats(profiler, stream=sys.stdout).strip_dirs()
    for order in ("tottime", "cumulative"):
        print(f"--- {kind} {n}: the solve's top {top} by {order}")
        stats.sort_stats(order).print_stats(top)


def _in_child(kind: str, n: int, repeat: int, rough: bool) -> dict[str, float]:
    """:func:`measure` in a fresh interpreter."""
    flags = ["--rough"] if rough else []
    return timing.in_child("bench.solve_bench", "--one", kind, str(n), "--repeat", str(repeat), *flags)


def _whole(r: dict[str, float]) -> float:
    """``kr solve -o``'s work: the lenient load, the solve and the writing."""
    return r["lenient"] + r["solve"] + r["write"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 10000])
    parser.add_argument("--shapes", nargs="+", choices=("stack", "grid"), default=["stack", "grid"])
    parser.add_argument("--repeat", type=int, default=3, help="runs per timing, the best kept (default 3)")
    parser.add_argument("--rough", action="store_true",
                        help="nudge every non-stationary pose and mark it rough, instead of 'pose: solve'")
    parser.add_argument("--profile", nargs=2, metavar=("SHAPE", "SIZE"),
                        help="profile the solve of one shape and size instead (cProfile's top entries)")
    parser.add_argument("--top", type=int, default=20, help="entries --profile prints per order (default 20)")
    parser.add_argument("--one", nargs=2, metavar=("SHAPE", "SIZE"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        print(json.dumps(measure(args.one[0], int(args.one[1]), args.repeat, args.rough)))
        return
    if args.profile:
        profile(args.profile[0], int(args.profile[1]), args.top, args.rough)
        return
    marked = "nudged and 'rough: true'" if args.rough else "'solve'"
    print(f"solve benchmark: generated assemblies, every non-stationary pose {marked}; CPU seconds, best of "
          f"{args.repeat}; strict = the strict load of the posed file (the baseline), whole = lenient + solve + "
          "write (kr solve -o), recheck = kr check of the solved file")
    print(f"{'shape':<6} {'bodies':>6} {'marked':>6} " + " ".join(f"{s:>8}" for s in _STEPS)
          + f" {'solve/strict':>12} {'whole/strict':>12} {'solve/body':>10}")
    results: dict[tuple[str, int], dict[str, float]] = {}
    for kind in args.shapes:
        for n in args.sizes:
            r = results[(kind, n)] = _in_child(kind, n, args.repeat, args.rough)
            print(f"{kind:<6} {r['bodies']:>6.0f} {r['unsolved']:>6.0f} " + " ".join(f"{r[s]:>8.3f}" for s in _STEPS)
                  + f" {r['solve'] / r['strict']:>12.2f} {_whole(r) / r['strict']:>12.2f}"
                  f" {1e3 * r['solve'] / r['bodies']:>8.2f}ms", flush=True)
    sizes = sorted(args.sizes)
    if len(sizes) >= 2:
        print("growth from each size to the next (linear: each x the bodies' x):")
        for kind in args.shapes:
            for small, large in itertools.pairwise(sizes):
                a, b = results[(kind, small)], results[(kind, large)]
                print(f"  {kind} {small} -> {large}: bodies x{b['bodies'] / a['bodies']:.1f}, "
                      + ", ".join(f"{s} x{b[s] / a[s]:.1f}" for s in _STEPS)
                      + f", whole x{_whole(b) / _whole(a):.1f}")


if __name__ == "__main__":
    main()
