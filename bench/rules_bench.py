"""Benchmark of the rule engine (issue 3): firings per second, load included.

Facts ``constraint(body, code, cv)`` for M bodies; two rules combine two constraints of
the same body (two TPR with non-parallel vectors -> one TL along their cross product;
two TLR with non-parallel vectors -> FIX); run to quiescence. Sizes: 1000 bodies x 2, 4
and 8 facts, and 1 body x 200 facts. Each size prints the total time (load + run), the
firings, firings per second, and the ratio to a hand-written Python loop doing the same
combination with the same functions, measured in the same run.

Run by hand: ``python bench/rules_bench.py [--repeat N]``.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from kr.rule_functions import rule_functions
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


def make_facts(bodies: int, per_body: int, seed: int = 0) -> list[tuple[str, str, tuple[float, ...]]]:
    """Codes in pairs TPR TPR TLR TLR ... per body, with random (so non-parallel) vectors."""
    rng = np.random.default_rng(seed)
    vectors = rng.normal(size=(bodies * per_body, 3))
    vectors /= np.linalg.norm(vectors, axis=1, keepdims=True)
    facts = []
    for index, vector in enumerate(vectors.tolist()):
        body, k = divmod(index, per_body)
        facts.append((f"B{body}", "TPR" if (k // 2) % 2 == 0 else "TLR", tuple(vector)))
    return facts


def run_engine(facts: list[tuple[str, str, tuple[float, ...]]]) -> tuple[int, list]:
    """Load and compile the rules, assert the facts, run; return firings and the final facts."""
    functions = rule_functions()
    program = compile_rule_set(load_rule_set_text(RULES, "bench.yaml", functions), functions)
    engine = Engine(program, keep_trace=False)
    for body, code, cv in facts:
        engine.assert_fact("constraint", body=body, code=code, cv=cv)
    return engine.run(), engine.facts()


def run_loop(facts: list[tuple[str, str, tuple[float, ...]]]) -> int:
    """The same combination by hand: per body and code, combine until no pair is left."""
    functions = rule_functions()
    parallel, unit, cross = (functions[name].call for name in ("parallel", "unit", "cross"))
    by_body: dict[str, dict[str, list[tuple[float, ...]]]] = {}
    for body, code, cv in facts:
        by_body.setdefault(body, {}).setdefault(code, []).append(cv)
    firings = 0
    for codes in by_body.values():
        for code, result in (("TPR", "TL"), ("TLR", "FIX")):
            pending = codes.get(code, [])
            while len(pending) >= 2:
                first = pending.pop()
                for index in range(len(pending) - 1, -1, -1):
                    if not parallel(first, pending[index]):
                        second = pending.pop(index)
                        codes.setdefault(result, []).append(unit(cross(first, second)) if result == "TL" else ())
                        firings += 1
                        break
    return firings


def measure(bodies: int, per_body: int, repeat: int) -> None:
    facts = make_facts(bodies, per_body)
    best_engine = best_loop = float("inf")
    firings = loop_firings = 0
    for _ in range(repeat):
        start = time.perf_counter()
        firings, _ = run_engine(facts)
        best_engine = min(best_engine, time.perf_counter() - start)
        start = time.perf_counter()
        loop_firings = run_loop(facts)
        best_loop = min(best_loop, time.perf_counter() - start)
    rate = firings / best_engine
    print(
        f"{bodies:5d} bodies x {per_body:3d} facts: {best_engine * 1e3:8.1f} ms, {firings:5d} firings, "
        f"{rate:9.0f} firings/s; hand loop {best_loop * 1e3:6.1f} ms ({loop_firings} firings), "
        f"engine/loop time ratio {best_engine / best_loop:5.1f}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeat", type=int, default=5, help="best of N runs per size")
    args = parser.parse_args()
    for bodies, per_body in ((1000, 2), (1000, 4), (1000, 8), (1, 200)):
        measure(bodies, per_body, args.repeat)
    print("linearity: compare ms per firing across the 1000-body rows")


if __name__ == "__main__":
    main()
