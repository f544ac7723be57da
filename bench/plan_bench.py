"""Benchmark: ``kr plan`` on generated assembled products of 100 and 1,000 parts (issue 12).

Run by hand: ``python -m bench.plan_bench`` (``--sizes 100`` for a quick run, ``--check`` to
prove the generators valid first, ``--profile SHAPE SIZE`` for where the plan's time goes).

Three shapes, every part at its assembled pose and every relation holding, each on a
stationary floor that the plan builds onto (``parts`` counts the rest):

- a *tower*: blocks piled up, each against the one below;
- a *grid*: :mod:`bench.kb_bench`'s square grid of blocks side by side on a floor, each
  against the floor and its neighbours, every other one pinned to the floor (``side**2``
  parts, ``side`` the nearest whole root of the size);
- a *pin-plate* stack: plates with through holes stacked on the floor, each plate held
  to the one below (or the floor) by :data:`PINS` pins (cylinders) through it into the
  plate below, each pin in two fits; the pins' places alternate between two sets of
  holes from layer to layer, so that a pin's tip sits in a hole the layer below leaves
  empty (``PINS + 1`` parts a layer).

Each shape and size runs in a fresh process. Timed in CPU seconds, best of ``--repeat``
runs (a plan over :data:`LONG` seconds once), each with the cyclic collector held off as
``kr plan`` holds it:

- *parse*, the baseline: the strict load of the file (:func:`kr.model.loader.parse_assembly`:
  read, build, check every relation), what ``kr plan`` does before it plans;
- *plan*: :func:`kr.plan.planner.plan`, the disassembly and the steps laid out;
- *exploded*: :meth:`kr.plan.planner.Plan.exploded`, the model ``--exploded`` writes.

And what the search cost (:class:`kr.plan.disassembly.Stats`, every search the plan makes
counted): the blocking sweeps made (one a piece and way, each against every unit present),
on average a step and the most for one removal; their tests (``work``: the pairs of solids
tested and the poses sampled), in all and a step; the pieces looked at and the
subassemblies tried. Printed with the ratio plan / parse and the
growth 100 -> 1,000 (linear: x10) of each. Aim (issue 12): every plan under 5 s at 1,000
parts.

``--check`` first plans each shape at 100 parts and carries out the exploded file's program
with the drivers (:func:`kr.plan.check.rebuild_misses`, what ``kr plan --check`` and ``kr
run`` do), and stops with every miss named unless every task is done and the product is
rebuilt: every object back at its assembled pose within the file's tolerance, every
relation of the file made and no other.
"""

from __future__ import annotations

import argparse
import cProfile
import itertools
import json
import os
import pstats
import sys
import time
from collections.abc import Callable

import numpy as np

from bench import timing
from bench.kb_bench import grid
from bench.solve_bench import best_of
from kr.kb.build import collector_paused
from kr.model.assembly import AssemblyModel
from kr.model.loader import parse_assembly
from kr.plan.check import rebuild_misses
from kr.plan.planner import Plan, plan

#: The floor of the tower and of the pin-plate stack: its top at z = 0.
_FLOOR = "  FLOOR: {{shape: block, size: [{side}, {side}, 10], pose: {{xyz: [0, 0, -5]}}, stationary: true{extra}}}"
#: The pin-plate stack's plates: side, thickness; its pins' radius (the holes' too: a fit without clearance).
PLATE, THICK, PIN_RADIUS = 40, 4, 2
#: The two sets of pin places, layer by layer in turn (x, y), and the pins a layer.
PIN_SETS = (((-10, -10), (10, -10), (-10, 10), (10, 10)), ((-10, 0), (10, 0), (0, -10), (0, 10)))
PINS = len(PIN_SETS[0])
#: A plan taking longer than this, in CPU seconds, is timed once, not ``--repeat`` times.
LONG = 60.0


def tower(parts: int) -> str:
    """A tower of ``parts`` blocks on a stationary floor, each against the one below."""
    lines = ["assembly: tower", "objects:", _FLOOR.format(side=30, extra="")]
    lines += [f"  B{i}: {{shape: block, size: [10, 10, 10], pose: {{xyz: [0, 0, {10 * i + 5}]}}}}"
              for i in range(parts)]
    lines.append("relations:")
    lines += [f"  - against: [B{i}.bottom, {'FLOOR' if i == 0 else f'B{i - 1}'}.top]" for i in range(parts)]
    return "\n".join(lines) + "\n"


def pin_plate(parts: int) -> str:
    """A stack of ``parts // (PINS + 1)`` plates on a stationary floor, each pinned to the one below.

    Plate ``P{i}`` (``THICK`` thick) lies on the one below; its pins ``N{i}_{k}`` (1.5
    ``THICK`` long) pass through it, their tops flush with its top, and reach halfway into
    the plate below, or into the floor's blind holes: each pin fits both. Every plate has
    through holes at both sets of places: one for its own pins, the other for the pins of
    the plate above.
    """
    layers = max(1, parts // (PINS + 1))
    holes = ", ".join(f"H{s}{k}: {{kind: hole, at: [{x}, {y}, {THICK / 2}], axis: [0, 0, 1], "
                      f"radius: {PIN_RADIUS}, through: true}}"
                      for s, places in enumerate(PIN_SETS) for k, (x, y) in enumerate(places))
    floor_holes = ", ".join(f"H0{k}: {{kind: hole, at: [{x}, {y}, 5], axis: [0, 0, 1], radius: {PIN_RADIUS}, "
                            f"depth: {THICK}}}" for k, (x, y) in enumerate(PIN_SETS[0]))
    lines = ["assembly: pin-plate", "objects:", _FLOOR.format(side=PLATE, extra=f", features: {{{floor_holes}}}")]
    relations = ["relations:"]
    for i in range(layers):
        below = "FLOOR" if i == 0 else f"P{i - 1}"
        lines.append(f"  P{i}: {{shape: block, size: [{PLATE}, {PLATE}, {THICK}], "
                     f"pose: {{xyz: [0, 0, {THICK * i + THICK / 2}]}}, features: {{{holes}}}}}")
        relations.append(f"  - against: [P{i}.bottom, {below}.top]")
        s = i % len(PIN_SETS)
        for k, (x, y) in enumerate(PIN_SETS[s]):
            pin = f"N{i}_{k}"
            lines.append(f"  {pin}: {{shape: cylinder, radius: {PIN_RADIUS}, length: {1.5 * THICK}, "
                         f"pose: {{xyz: [{x}, {y}, {THICK * (i + 1) - 0.75 * THICK}]}}}}")
            relations += [f"  - fit: [{pin}.shaft, P{i}.H{s}{k}]", f"  - fit: [{pin}.shaft, {below}.H{s}{k}]"]
    return "\n".join(lines + relations) + "\n"


#: Each shape's generator: parts -> the assembled file's text.
SHAPES: dict[str, Callable[[int], str]] = {"tower": tower, "grid": lambda n: grid(n)[0], "pin-plate": pin_plate}


def _model(kind: str, n: int) -> tuple[str, AssemblyModel]:
    text = SHAPES[kind](n)
    return text, parse_assembly(text, f"<{kind}>")


def measure(kind: str, n: int, repeat: int) -> dict[str, float]:
    """Time the parse, the plan and the exploded model of one generated product, in this process."""
    text, model = _model(kind, n)
    name = f"<{kind}>"
    result: dict[str, float] = {"parse": best_of(lambda: parse_assembly(text, name), repeat)}
    holder: list[Plan] = []

    def run_plan() -> None:
        holder.clear()
        holder.append(plan(model))

    first = best_of(run_plan, 1)
    result["plan"] = first if first > LONG or repeat < 2 else min(first, best_of(run_plan, repeat - 1))
    result["runs"] = 1 if first > LONG else max(1, repeat)
    found = holder[0]
    result["exploded"] = best_of(found.exploded, repeat)
    stats = found.stats
    per_step = np.diff(np.asarray([0, *stats.per_step]))
    result.update(parts=len(found.scene.movable), steps=len(found.steps), sweeps=stats.sweeps, tests=stats.work,
                  looks=stats.looks, sets=stats.sets, most=float(per_step.max(initial=0)))
    return result


def check(kind: str, n: int) -> str:
    """Plan one product and carry out its exploded program (:func:`kr.plan.check.rebuild_misses`, as
    ``kr plan --check``); a line saying it rebuilt the product, or SystemExit naming every miss."""
    _, model = _model(kind, n)
    start = time.process_time()
    exploded = plan(model).exploded()
    misses = rebuild_misses(model, exploded)
    if misses:
        raise SystemExit(f"{kind} {n}: the exploded program does not rebuild the product:\n  " + "\n  ".join(misses))
    return (f"  {kind} {n}: {len(exploded.tasks)} tasks done, {len(model.objects)} objects back in place and "
            f"{len(model.relations)} relations made (plan and run {time.process_time() - start:.1f} s)")


def profile(kind: str, n: int, top: int) -> None:
    """The plan of one generated product under cProfile, in CPU time: the top entries by own and cumulative time."""
    _, model = _model(kind, n)
    profiler = cProfile.Profile(time.process_time)
    with collector_paused():
        profiler.enable()
        plan(model)
        profiler.disable()
    stats = pstats.Stats(profiler, stream=sys.stdout).strip_dirs()
    for order in ("tottime", "cumulative"):
        print(f"--- {kind} {n}: the plan's top {top} by {order}")
        stats.sort_stats(order).print_stats(top)


def _load() -> str:
    return "load average " + ", ".join(f"{x:.2f}" for x in os.getloadavg())


_GROWN = ("parse", "plan", "exploded", "sweeps", "tests")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[100, 1000], help="parts (default 100 1000)")
    parser.add_argument("--shapes", nargs="+", choices=tuple(SHAPES), default=list(SHAPES))
    parser.add_argument("--repeat", type=int, default=3, help="runs per timing, the best kept (default 3)")
    parser.add_argument("--check", action="store_true",
                        help="first run each shape's exploded program at 100 parts and check it rebuilds the product")
    parser.add_argument("--profile", nargs=2, metavar=("SHAPE", "SIZE"),
                        help="profile the plan of one shape and size instead (cProfile's top entries)")
    parser.add_argument("--top", type=int, default=20, help="entries --profile prints per order (default 20)")
    parser.add_argument("--one", nargs=2, metavar=("SHAPE", "SIZE"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        print(json.dumps(measure(args.one[0], int(args.one[1]), args.repeat)))
        return
    if args.profile:
        profile(args.profile[0], int(args.profile[1]), args.top)
        return
    if args.check:
        print("check: each exploded program run by the drivers (kr run) rebuilds its product")
        for kind in args.shapes:
            print(check(kind, 100), flush=True)
    print(f"plan benchmark: generated assembled products; CPU seconds, best of {args.repeat} (a plan over "
          f"{LONG:.0f} s once); parse = the strict load (the baseline), plan = kr.plan.planner.plan, exploded = "
          f"Plan.exploded(); sweeps = blocking sweeps (a piece and a way each, every search of the plan counted), "
          f"/step = sweeps / steps, most = the most made for one removal, tests = the sweeps' pairs tested and poses "
          f"sampled; {_load()}")
    print(f"{'shape':<9} {'parts':>5} {'steps':>5} {'parse':>7} {'plan':>8} {'plan/parse':>10} {'exploded':>8} "
          f"{'sweeps':>6} {'/step':>5} {'most':>5} {'tests':>8} {'/step':>7} {'looks':>5} {'sets':>4} {'plan/part':>9} "
          f"{'runs':>4}")
    results: dict[tuple[str, int], dict[str, float]] = {}
    for kind in args.shapes:
        for n in args.sizes:
            r = results[(kind, n)] = timing.in_child("bench.plan_bench", "--one", kind, str(n),
                                                     "--repeat", str(args.repeat))
            print(f"{kind:<9} {r['parts']:>5.0f} {r['steps']:>5.0f} {r['parse']:>7.3f} {r['plan']:>8.3f} "
                  f"{r['plan'] / r['parse']:>10.2f} {r['exploded']:>8.3f} {r['sweeps']:>6.0f} "
                  f"{r['sweeps'] / max(1.0, r['steps']):>5.2f} {r['most']:>5.0f} {r['tests']:>8.0f} "
                  f"{r['tests'] / max(1.0, r['steps']):>7.1f} {r['looks']:>5.0f} "
                  f"{r['sets']:>4.0f} {1e3 * r['plan'] / max(1.0, r['parts']):>7.2f}ms {r['runs']:>4.0f}", flush=True)
    sizes = sorted(args.sizes)
    if len(sizes) >= 2:
        print("growth from each size to the next (linear: each x the parts' x):")
        for kind in args.shapes:
            for small, large in itertools.pairwise(sizes):
                a, b = results[(kind, small)], results[(kind, large)]
                print(f"  {kind} {small} -> {large}: parts x{b['parts'] / a['parts']:.1f}, "
                      + ", ".join(f"{s} x{b[s] / a[s]:.1f}" for s in _GROWN)
                      + f", plan/parse x{(b['plan'] / b['parse']) / (a['plan'] / a['parse']):.1f}")
    print(_load())


if __name__ == "__main__":
    main()
