"""Benchmark of kr.dof.simplify (issue 3): simplify() per body for 10,000 bodies of 2-4 constraints.

Bodies come from kr.dof.rule_check.generate_cases (random combinations, random frames). Prints the
total for 10,000 bodies and microseconds per body for each shipped set, per size, and the
ratio to the exact twist-space reference (kr.dof.twists.exact_simplify, numpy SVDs) measured
in the same run, with the trace kept (what ``kr dof --explain`` and ``kr rules check`` ask)
and without it (what a body's ``dof`` slot asks). Goal: 10,000 bodies in under 2 s with the
default set.

Run by hand: ``python3 -m bench.simplify_bench [--repeat N]``.
"""

from __future__ import annotations

import argparse
import functools

from bench.timing import best_of
from kr.dof.constraints import Constraint
from kr.dof.rule_check import TABLE_CASES, generate_cases
from kr.dof.simplify import Simplification, simplify
from kr.dof.twists import exact_simplify


def _simplify_all(cases: list[tuple[Constraint, ...]], rules: str, trace: bool = True) -> list[Simplification]:
    return [simplify(c, rules, trace=trace) for c in cases]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeat", type=int, default=3, help="best of N runs")
    args = parser.parse_args()
    cases = generate_cases(TABLE_CASES + 10_000, seed=1)[TABLE_CASES:]  # past the pair tables: random 2-4
    sizes = {k: [c for c in cases if len(c) == k] for k in (2, 3, 4)}
    sample = cases[:1000]
    exact = best_of(lambda: [exact_simplify(c) for c in sample], args.repeat) / len(sample)
    print(f"exact_simplify: {exact * 1e6:.0f} us/body (the baseline)")
    for rules in ("default", "paper"):
        simplify(cases[0], rules)  # load and compile once
        total = best_of(functools.partial(_simplify_all, cases, rules), args.repeat)
        per = {k: best_of(functools.partial(_simplify_all, v, rules), args.repeat) / len(v) for k, v in sizes.items()}
        print(
            f"{rules}: {total:.2f} s for {len(cases)} bodies, {total / len(cases) * 1e6:.0f} us/body "
            f"(ratio to exact {total / len(cases) / exact:.2f}); "
            + ", ".join(f"{k} constraints {u * 1e6:.0f} us" for k, u in per.items())
        )
        bare = best_of(functools.partial(_simplify_all, cases, rules, False), args.repeat)
        print(f"{rules} without the trace (the dof slot's way): {bare:.2f} s, {bare / len(cases) * 1e6:.0f} us/body "
              f"(ratio to exact {bare / len(cases) / exact:.2f})")


if __name__ == "__main__":
    main()
