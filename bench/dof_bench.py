"""Benchmark: the DOF of every body of the 10,000-body grid and stack (issue 13).

Run by hand: ``python -m bench.dof_bench`` (``--bodies 1000`` for a quick run).

The assemblies are :mod:`bench.kb_bench`'s generators: a grid of blocks on a stationary
floor (each against the floor and its neighbours, every other one pinned to the floor:
5 or 6 constraints, FIX; the floor holds 1.5 constraints per block) and a stack of
pinned blocks (4 constraints each, RL). Timed in CPU seconds, each figure the least of
``--repeat`` rounds in which every run takes its turn (other work on a shared machine
only adds time, and adds it to every run alike):

- *first*: every body's ``dof`` slot once, right after loading (its if-needed demon runs
  the default rule set over the world constraints of the body's group);
- *again*: the same after every slot was emptied (what a KB pays when all are dropped;
  whatever the KB caches besides the slots, it keeps), split into the demon's parts
  measured alone: the world constraints of each body's group, the rule set's run over
  them, and the rest (the demon's call through the frames, the group, the cached value);
- *one body*: the middle body's slot alone (emptied, then read), against a plain numpy
  twist intersection of the same world constraints, measured in the same rounds: each
  constraint's wrenches stacked, the null space of the stack by one SVD. The baseline
  does not name the answer's code, and decides ranks by one plain threshold; it must
  find the same number of freedoms as kr, which the bench checks.

Aims (issue 13): all 10,000 grid bodies under 1 s; one body within 2x of numpy.
"""

from __future__ import annotations

import argparse
import math
import os
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from bench.kb_bench import grid, stack
from frames import ALL
from kr.dof.constraints import NAMED_DOF, Constraint, Vec3
from kr.dof.simplify import simplify
from kr.kb.domain import group_members, rules_of, tolerance_of, world_constraints
from kr.kb.knowledge_base import KnowledgeBase


def _cross(u: Vec3, v: Vec3) -> Vec3:
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def _plane(n: Vec3) -> tuple[Vec3, Vec3]:
    """Two unit vectors spanning the plane normal to the unit vector ``n``."""
    least = min(range(3), key=lambda i: abs(n[i]))
    e1 = _cross(n, (1.0 if least == 0 else 0.0, 1.0 if least == 1 else 0.0, 1.0 if least == 2 else 0.0))
    length = math.sqrt(e1[0] ** 2 + e1[1] ** 2 + e1[2] ** 2)
    e1 = (e1[0] / length, e1[1] / length, e1[2] / length)
    return e1, _cross(n, e1)


_ZERO: Vec3 = (0.0, 0.0, 0.0)
_UNITS: list[tuple[float, ...]] = [tuple(float(i == j) for j in range(6)) for i in range(6)]


def wrenches(c: Constraint) -> list[tuple[float, ...]]:
    """The wrenches ``c`` resists, as rows ``(m, f)`` (moment about the origin, force) with
    ``row . (w, v) == 0`` for every twist ``(w, v)`` it allows.

    Plain floats: on 3-vectors numpy's per-call cost is many times the arithmetic, and a
    fair baseline spends numpy where it pays, on the stack's SVD.
    """
    code = c.code
    if code == "FREE":
        return []
    if code in ("FIX", "STATIONARY"):
        return _UNITS
    a: Vec3 = c.cv  # type: ignore[assignment]
    e1, e2 = _plane(a)
    couples = [(*e1, *_ZERO), (*e2, *_ZERO)]  # no turn about an axis normal to a
    if code == "TPR":
        return [*couples, (*_ZERO, *a)]  # nor a push along the normal
    if code == "TL":
        return [*couples, (*a, *_ZERO), (*_ZERO, *e1), (*_ZERO, *e2)]  # no turn at all, no push across a
    p: Vec3 = c.point  # type: ignore[assignment]
    across = [(*_cross(p, e1), *e1), (*_cross(p, e2), *e2)]  # an axis through p: no force across it
    if code == "TLR":
        return [*couples, *across]
    lead = (c.pitch or 0.0) / (2.0 * math.pi)  # RL, HEL: no push along it, but in step with the turn for HEL
    m = _cross(p, a)
    return [*couples, *across, (m[0] - lead * a[0], m[1] - lead * a[1], m[2] - lead * a[2], *a)]


def numpy_twists(constraints: Sequence[Constraint]) -> np.ndarray:
    """The twists every constraint allows: the null space of their stacked wrenches (rows of V^T)."""
    rows = [row for c in constraints for row in wrenches(c)]
    if not rows:
        return np.eye(6)
    _, s, vt = np.linalg.svd(np.array(rows))
    rank = int(np.sum(s > 1e-9 * max(1.0, float(s[0]))))
    return vt[rank:]


def _empty_slots(kb: KnowledgeBase, bodies: Sequence[str]) -> None:
    for body in bodies:
        kb.net.remove(body, "dof", ALL)


def _all_slots(kb: KnowledgeBase, bodies: Sequence[str]) -> list[object]:
    return [kb.dof_slot(body)["code"] for body in bodies]


def _cpu(run: Callable[[], object]) -> float:
    start = time.process_time()
    run()
    return time.process_time() - start


def least_cpu(runs: dict[str, Callable[[], object]], repeat: int) -> dict[str, float]:
    """The least CPU time of each run over ``repeat`` rounds, the runs taken in turn in every round.

    CPU time, and the runs interleaved, because other work on the machine only ever adds
    to a run: so every figure, and every ratio between two, is taken under the same load.
    """
    best = dict.fromkeys(runs, float("inf"))
    for _ in range(max(1, repeat)):
        for name, run in runs.items():
            best[name] = min(best[name], _cpu(run))
    return best


@dataclass(frozen=True)
class Figures:
    """One assembly's figures, in CPU seconds: ``first`` the DOF of every body once after
    loading, ``again`` after every slot was emptied (best of the rounds), its parts
    ``worlds`` and ``rules``; ``slot`` and ``numpy`` for the middle body alone."""

    kind: str
    bodies: int
    first: float
    again: float
    worlds: float
    rules: float
    middle: str
    given: int
    code: str
    slot: float
    numpy: float


def measure(kind: str, n: int, repeat: int, loops: int = 200) -> Figures:
    """Time the DOF of every body of one generated assembly, and of its middle body alone."""
    text, middle = (stack if kind == "stack" else grid)(n)
    kb = KnowledgeBase.from_text(text, f"<{kind}>")
    net = kb.net
    bodies = list(kb.objects())
    rules, tol = rules_of(net), tolerance_of(net)
    simplify([Constraint("TPR", (0.0, 0.0, 1.0))] * 2, rules, tol=tol)  # load and compile the set, untimed
    first = _cpu(lambda: _all_slots(kb, bodies))
    groups = [group_members(net, (b,)) for b in bodies]
    constraints = [world_constraints(net, g) for g in groups]
    one = world_constraints(net, group_members(net, (middle,)))

    def again() -> None:
        _empty_slots(kb, bodies)
        _all_slots(kb, bodies)

    def one_slot() -> None:
        for _ in range(loops):
            net.remove(middle, "dof", ALL)
            kb.dof_slot(middle)

    def one_empty() -> None:
        for _ in range(loops):
            net.remove(middle, "dof", ALL)

    t = least_cpu({
        "again": again, "emptying": lambda: _empty_slots(kb, bodies),
        "worlds": lambda: [world_constraints(net, g) for g in groups],
        "rules": lambda: [simplify(c, rules, tol=tol, trace=False) for c in constraints],
        "slot": one_slot, "one_empty": one_empty, "numpy": lambda: [numpy_twists(one) for _ in range(loops)],
    }, repeat)
    code = str(kb.dof_slot(middle)["code"])
    freedoms = numpy_twists(one).shape[0]
    if code in NAMED_DOF and NAMED_DOF[code] != freedoms:
        raise AssertionError(f"{kind} {middle}: kr says {code}, numpy finds {freedoms} freedoms")
    return Figures(kind, len(bodies), first, t["again"] - t["emptying"], t["worlds"], t["rules"], middle, len(one),
                   code, (t["slot"] - t["one_empty"]) / loops, t["numpy"] / loops)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bodies", type=int, default=10_000, help="about how many bodies (default 10,000)")
    parser.add_argument("--repeat", type=int, default=5, help="rounds; each figure is the least of them")
    parser.add_argument("--shapes", nargs="+", choices=("grid", "stack"), default=["grid", "stack"])
    args = parser.parse_args()
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"dof benchmark: bench.kb_bench's grid and stack, about {args.bodies} bodies; CPU time, least of "
          f"{args.repeat} interleaved rounds (load average {load:.1f} at the start)")
    print(f"{'shape':<6} {'bodies':>6} {'first':>8} {'again':>8} {'per body':>9} {'world':>7} {'rules':>7} "
          f"{'rest':>7}  | {'one body':>9} {'code':<5} {'given':>5} {'kr':>7} {'numpy':>7} {'kr/numpy':>8}")
    for kind in args.shapes:
        f = measure(kind, args.bodies, args.repeat)
        per = [f"{1e6 * seconds / f.bodies:.0f}us" for seconds in
               (f.again, f.worlds, f.rules, f.again - f.worlds - f.rules)]
        print(f"{kind:<6} {f.bodies:>6} {f.first:>7.3f}s {f.again:>7.3f}s {per[0]:>9} {per[1]:>7} {per[2]:>7} "
              f"{per[3]:>7}  | {f.middle:>9} {f.code:<5} {f.given:>5} {1e6 * f.slot:>5.0f}us {1e6 * f.numpy:>5.0f}us "
              f"{f.slot / f.numpy:>8.2f}")
    print("first: every body's dof once after loading; again: after every slot was emptied; per body, world "
          "(its group's world constraints), rules (the set's run over them) and rest (the demon, the frames): "
          "of again")
    print("aims (issue 13): grid, every body under 1 s at 10,000 bodies; one body, kr/numpy at most 2")


if __name__ == "__main__":
    main()
