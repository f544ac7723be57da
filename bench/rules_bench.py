"""Benchmark of the rule engine (issue 3): firings per second, load included.

Facts ``constraint(body, code, cv)`` for M bodies; two rules combine two constraints of
the same body (two TPR with non-parallel vectors -> one TL along their cross product;
two TLR with non-parallel vectors -> FIX); run to quiescence. Sizes: 1000 bodies x 2, 4
and 8 facts, and 1 body x 200 facts. Each size prints the total time (load, compile,
assert, run), the firings, firings per second, and the ratio to a hand-written Python
loop doing the same combination with the same functions, measured in the same run, and
checks that both end with the same facts.

Times are the best of ``--repeat`` runs (more for a short size, so that each takes at
least ~0.3 s in all), as CPU time of this process (on a shared machine, wall time swings
with the other processes' load; the wall time of the best run is printed too).

Run by hand: ``python3 -m bench.rules_bench [--repeat N] [--scaling]``.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from kr.dof.rule_functions import rule_functions
from rules import Engine, compile_rule_set, load_rule_set_text

RULES = """
name: bench
description: two combination rules of the issue-3 benchmark
facts:
  constraint: [body, code, cv]
rules:
  - name: tpr-tpr-crossed
    description: two TPR with non-parallel normals -> TL along their cross product
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n1"}
        as: ?f1
      - constraint: {body: "?b", code: TPR, cv: "?n2"}
        as: ?f2
      - test: not parallel(?n1, ?n2)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: TL, cv: "= unit(cross(?n1, ?n2))"}}
  - name: tlr-tlr-crossed
    description: two TLR with non-parallel axes -> FIX
    when:
      - constraint: {body: "?b", code: TLR, cv: "?a1"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?a2"}
        as: ?f2
      - test: not parallel(?a1, ?a2)
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {body: "?b", code: FIX, cv: null}}
"""

SIZES = ((1000, 2), (1000, 4), (1000, 8), (1, 200))
SCALING = ((100, 4), (1000, 4), (10_000, 4))

Facts = list[tuple[str, str, tuple[float, ...]]]
Result = list[tuple[str, str, Any]]


def make_facts(bodies: int, per_body: int, seed: int = 0) -> Facts:
    """Codes in pairs TPR TPR TLR TLR ... per body, with random (so non-parallel) unit vectors."""
    rng = np.random.default_rng(seed)
    vectors = rng.normal(size=(bodies * per_body, 3))
    vectors /= np.linalg.norm(vectors, axis=1, keepdims=True)
    facts = []
    for index, vector in enumerate(vectors.tolist()):
        body, k = divmod(index, per_body)
        facts.append((f"B{body}", "TPR" if (k // 2) % 2 == 0 else "TLR", tuple(vector)))
    return facts


def run_engine(facts: Facts) -> tuple[int, Result]:
    """Load and compile the rules, assert the facts, run; return the firings and the final facts."""
    functions = rule_functions()
    program = compile_rule_set(load_rule_set_text(RULES, "bench.yaml", functions), functions)
    engine = Engine(program, keep_trace=False)
    for body, code, cv in facts:
        engine.assert_fact("constraint", body=body, code=code, cv=cv)
    firings = engine.run()
    return firings, [(f["body"], f["code"], f["cv"]) for f in engine.facts()]


def run_loop(facts: Facts) -> tuple[int, Result]:
    """The same combination by hand: per body and code, the newest constraint with the newest
    non-parallel older one, until no pair is left (the order the engine's recency gives)."""
    functions = rule_functions()
    parallel, unit, cross = (functions[name].call for name in ("parallel", "unit", "cross"))
    by_body: dict[str, dict[str, list[Any]]] = {}
    for body, code, cv in facts:
        by_body.setdefault(body, {}).setdefault(code, []).append(cv)
    firings = 0
    for codes in by_body.values():
        for code, result in (("TPR", "TL"), ("TLR", "FIX")):
            pending = codes.get(code, [])
            done: list[Any] = []
            while pending:
                first = pending.pop()
                for index in range(len(pending) - 1, -1, -1):
                    if not parallel(first, pending[index]):
                        second = pending.pop(index)
                        codes.setdefault(result, []).append(unit(cross(first, second)) if result == "TL" else None)
                        firings += 1
                        break
                else:
                    done.append(first)
            codes[code] = done
    final = [(body, code, cv) for body, codes in by_body.items() for code, cvs in codes.items() for cv in cvs]
    return firings, final


def best(function: Callable[[], Any], repeat: int) -> tuple[float, float, Any]:
    """The least CPU time over ``repeat`` calls (more for a short run: at least ~0.3 s in all),
    the wall time of that call, and its result."""
    start = time.process_time()
    function()
    repeat = max(repeat, min(200, int(0.3 / max(time.process_time() - start, 1e-6))))
    least, wall, result = float("inf"), 0.0, None
    for _ in range(repeat):
        start_cpu, start_wall = time.process_time(), time.perf_counter()
        result = function()
        spent = time.process_time() - start_cpu
        if spent < least:
            least, wall = spent, time.perf_counter() - start_wall
    return least, wall, result


def _canonical(result: Result) -> list[tuple[str, str, Any]]:
    return sorted((body, code, None if cv is None else tuple(round(x, 12) for x in cv)) for body, code, cv in result)


def measure(bodies: int, per_body: int, repeat: int) -> str:
    facts = make_facts(bodies, per_body)
    engine_cpu, engine_wall, (firings, engine_final) = best(lambda: run_engine(facts), repeat)
    loop_cpu, _, (loop_firings, loop_final) = best(lambda: run_loop(facts), repeat)
    same = firings == loop_firings and _canonical(engine_final) == _canonical(loop_final)
    return (
        f"| {bodies:5d} x {per_body:3d} | {engine_cpu * 1e3:8.1f} | {engine_wall * 1e3:8.1f} | {firings:5d} "
        f"| {firings / engine_cpu:9.0f} | {loop_cpu * 1e3:6.2f} | {engine_cpu / loop_cpu:5.1f} "
        f"| {engine_cpu / firings * 1e6:6.1f} | {'yes' if same else 'NO'} |"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeat", type=int, default=7, help="best of N runs per size (default 7)")
    parser.add_argument("--scaling", action="store_true", help="also 100, 1,000 and 10,000 bodies of 4 facts")
    args = parser.parse_args()
    print(
        "| bodies x facts | engine ms (CPU) | wall ms | firings | firings/s | loop ms | engine/loop | us/firing "
        "| same result |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for bodies, per_body in SIZES + (SCALING if args.scaling else ()):
        print(measure(bodies, per_body, args.repeat))
    print("linearity: us/firing should stay flat across the 1000-body rows (and the --scaling rows)")


if __name__ == "__main__":
    main()
