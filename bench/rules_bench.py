"""Benchmark of the rule engine (issue 13): firings per second on the rule-engine anchors' workload.

The workload is the one the rule-engine anchors harness (kept beside the repository, not
in it) runs kr, CLIPS, durable_rules and experta on, replicated here so that a clone can
run it: N constraint facts ``(id, body, code, cv)`` over M bodies, codes TPR or
TLR and vectors ``x``, ``y`` or ``z`` drawn from ``random.Random(12345)``; two rules
combine two TPR of one body with different axes into a TL along their cross product,
and two TLR into a FIX, to quiescence. Each engine's final facts are checked (the
count, no rule left to fire, every input accounted for), as the harness does.

The engines, each measured in a fresh process of its own, interleaved so that the
machine's load hits them alike:

- ``kr`` -- this checkout's ``rules`` (YAML rules, ``Engine.assert_fact``, ``run``);
- ``hand`` -- the harness's hand-written loop (dicts, per body and code);
- ``baseline`` -- with ``--baseline DIR``: the same script against the ``rules`` of
  another checkout, say ``git worktree add /tmp/base <commit>``, so that a speed-up is a
  ratio measured in the same run;
- ``clips`` -- with ``--clips PYTHON``: CLIPS through clipspy (with its fact-release
  fix) under an interpreter that has it, e.g. ``python3 -m venv /tmp/anchors &&
  /tmp/anchors/bin/pip install clipspy``.

Timed as the harness times them: load (a fresh engine and the asserts) plus run, rule
compilation excluded, as CPU time of the worker (the machine is shared: wall time swings
with the others' load); the best of ``--repeat`` runs in each of ``--rounds`` processes.
Printed per size: each engine's firings per second, and kr's against the others (how
many times faster kr is than the baseline and than CLIPS; how many times slower than the
hand loop).

Run by hand from the repository root::

    python -m bench.rules_bench [--sizes M1000x4,M10000x4] [--baseline DIR] [--clips PYTHON] [--instructions]

``--instructions`` counts each engine's instructions per load + run under valgrind's
callgrind instead of timing it (slow, but the shared machine's load leaves the counts as
they are): the ratio to the baseline without the noise of CPU time.
"""

from __future__ import annotations

import argparse
import gc
import itertools
import json
import os
import random
import re
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

AXES = ("x", "y", "z")
CROSS = {("x", "y"): "z", ("y", "z"): "x", ("z", "x"): "y", ("y", "x"): "nz", ("z", "y"): "nx", ("x", "z"): "ny"}
SIZES = {  # name: (bodies, facts per body), as the harness names them
    "M100x4": (100, 4),
    "M1000x2": (1000, 2),
    "M1000x4": (1000, 4),
    "M1000x8": (1000, 8),
    "M1x200": (1, 200),
    "M10000x4": (10_000, 4),
}
DEFAULT_SIZES = "M100x4,M1000x4,M10000x4,M1000x2,M1000x8,M1x200"
ROOT = Path(__file__).resolve().parent.parent

Row = tuple[int, str, str, str]
Final = list[tuple[str, str, str]]

RULES = """
name: anchor-bench
description: the anchor-bench workload (two combination rules)
facts:
  constraint: [id, body, code, cv]
functions: [next_id, cross_axis]
rules:
  - name: combine-tpr
    description: two TPR on one body with different axes -> TL along their cross product
    when:
      - constraint: {body: "?b", code: TPR, cv: "?v1"}
        as: ?f1
      - constraint: {body: "?b", code: TPR, cv: "?v2"}
        as: ?f2
      - test: ?v1 != ?v2
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {id: "= next_id()", body: "?b", code: TL, cv: "= cross_axis(?v1, ?v2)"}}
  - name: combine-tlr
    description: two TLR on one body with different axes -> FIX
    when:
      - constraint: {body: "?b", code: TLR, cv: "?v1"}
        as: ?f1
      - constraint: {body: "?b", code: TLR, cv: "?v2"}
        as: ?f2
      - test: ?v1 != ?v2
    then:
      - retract: ["?f1", "?f2"]
      - assert: {constraint: {id: "= next_id()", body: "?b", code: FIX, cv: null}}
"""

CLIPS_RULES = r"""
(deftemplate constraint
  (slot id (type INTEGER))
  (slot body (type SYMBOL))
  (slot code (type SYMBOL))
  (slot cv (type SYMBOL) (default nil)))

(defglobal ?*nid* = 0)

(deffunction cross (?a ?b)
  (if (eq ?a x) then (if (eq ?b y) then z else ny)
   else (if (eq ?a y) then (if (eq ?b z) then x else nz)
         else (if (eq ?b x) then y else nx))))

(defrule combine-tpr
  ?f1 <- (constraint (body ?b) (code TPR) (cv ?v1))
  ?f2 <- (constraint (body ?b) (code TPR) (cv ?v2&~?v1))
  =>
  (retract ?f1 ?f2)
  (bind ?*nid* (+ ?*nid* 1))
  (assert (constraint (id ?*nid*) (body ?b) (code TL) (cv (cross ?v1 ?v2)))))

(defrule combine-tlr
  ?f1 <- (constraint (body ?b) (code TLR) (cv ?v1))
  ?f2 <- (constraint (body ?b) (code TLR) (cv ?v2&~?v1))
  =>
  (retract ?f1 ?f2)
  (bind ?*nid* (+ ?*nid* 1))
  (assert (constraint (id ?*nid*) (body ?b) (code FIX))))
"""


def make_facts(size: str, seed: int = 12345) -> list[Row]:
    """The harness's input facts: (id, body, code, cv), deterministic for a seed."""
    bodies, per_body = SIZES[size]
    rng = random.Random(seed)
    return [(i, f"B{i % bodies}", rng.choice(("TPR", "TLR")), rng.choice(AXES)) for i in range(bodies * per_body)]


def check_fixpoint(facts: list[Row], final: Final, firings: int) -> str:
    """'ok', or what is wrong with an engine's final facts (the harness's check)."""
    if len(final) != len(facts) - firings:
        return f"count mismatch: final={len(final)} expected N-firings={len(facts) - firings}"
    axes: dict[tuple[str, str], set[str]] = {}
    for body, code, cv in final:
        axes.setdefault((body, code), set()).add(cv)
    for (body, code), cvs in axes.items():
        if code in ("TPR", "TLR") and len(cvs) > 1:
            return f"not a fixpoint: body {body} code {code} still has axes {sorted(cvs)}"
    given: dict[tuple[str, str], int] = {}
    for _, body, code, _ in facts:
        given[(body, code)] = given.get((body, code), 0) + 1
    left: dict[tuple[str, str], int] = {}
    for body, code, _ in final:
        left[(body, code)] = left.get((body, code), 0) + 1
    for body in {b for b, _ in given} | {b for b, _ in left}:
        for source, result in (("TPR", "TL"), ("TLR", "FIX")):
            if given.get((body, source), 0) != left.get((body, source), 0) + 2 * left.get((body, result), 0):
                return f"conservation broken on body {body} for {source}"
    return "ok"


# -- the engines: each returns (load s, run s, firings, final facts) -------------------


_COMPILED: dict[str, Any] = {}  # the rules compiled once a process (compilation is not timed)


def run_kr(facts: list[Row]) -> tuple[float, float, int, Final]:
    from rules import Engine, compile_rule_set, generic_functions, load_rule_set_text

    ids = _COMPILED.setdefault("ids", [itertools.count()])
    ids[0] = itertools.count(len(facts) + 1)  # each run numbers its new facts afresh
    if "program" not in _COMPILED:
        functions = generic_functions()
        functions.register("cross_axis", lambda a, b: CROSS[(a, b)], "cross product of two axis symbols")
        functions.register("next_id", lambda: next(ids[0]), "the next fact id", arity=(0, 0))
        _COMPILED["program"] = compile_rule_set(load_rule_set_text(RULES, "anchor-bench.yaml", functions), functions)
    program = _COMPILED["program"]
    start = time.process_time()
    engine = Engine(program, keep_trace=False)
    assert_fact = engine.assert_fact
    for i, b, c, v in facts:
        assert_fact("constraint", id=i, body=b, code=c, cv=v)
    loaded = time.process_time()
    fired = engine.run()
    done = time.process_time()
    final = [(f["body"], f["code"], "nil" if f["cv"] is None else f["cv"]) for f in engine.facts("constraint")]
    return loaded - start, done - loaded, fired, final


def run_hand(facts: list[Row]) -> tuple[float, float, int, Final]:
    """The harness's hand loop: per body and code, the first fact with the first other axis."""
    start = time.process_time()
    memory: dict[int, dict[str, Any]] = {}
    index: dict[str, dict[str, list[int]]] = {}
    for i, b, c, v in facts:
        memory[i] = {"id": i, "body": b, "code": c, "cv": v}
        index.setdefault(b, {}).setdefault(c, []).append(i)
    loaded = time.process_time()
    next_id = len(facts)
    fired = 0
    for b, by_code in index.items():
        for code, out_code in (("TPR", "TL"), ("TLR", "FIX")):
            ids = by_code.get(code)
            if not ids:
                continue
            while len(ids) >= 2:
                first = memory[ids[0]]
                for j in range(1, len(ids)):
                    second = memory[ids[j]]
                    if second["cv"] != first["cv"]:
                        break
                else:
                    break
                del ids[j]
                del ids[0]
                del memory[first["id"]]
                del memory[second["id"]]
                next_id += 1
                cv = CROSS[(first["cv"], second["cv"])] if out_code == "TL" else None
                memory[next_id] = {"id": next_id, "body": b, "code": out_code, "cv": cv}
                by_code.setdefault(out_code, []).append(next_id)
                fired += 1
    done = time.process_time()
    final = [(f["body"], f["code"], f["cv"] or "nil") for f in memory.values()]
    return loaded - start, done - loaded, fired, final


def run_clips(facts: list[Row]) -> tuple[float, float, int, Final]:
    import clips  # type: ignore[import-not-found]
    import clips.facts  # type: ignore[import-not-found]
    from clips._clips import lib  # type: ignore[import-not-found]

    def release(self: Any) -> None:  # clipspy 1.0.6 calls ReleaseFact with two arguments: facts never freed
        try:
            lib.ReleaseFact(self._fact)
        except (AttributeError, TypeError):
            pass

    clips.facts.Fact.__del__ = release
    env = clips.Environment()
    for construct in CLIPS_RULES.split("\n\n"):
        if construct.strip():
            env.build(construct)
    template = env.find_template("constraint")
    rows = [(i, clips.Symbol(b), clips.Symbol(c), clips.Symbol(v)) for i, b, c, v in facts]
    start = time.process_time()
    env.reset()
    env.find_global("nid").value = len(facts)
    for i, b, c, v in rows:
        template.assert_fact(id=i, body=b, code=c, cv=v)
    loaded = time.process_time()
    fired = env.run()
    done = time.process_time()
    final = [(str(f["body"]), str(f["code"]), str(f["cv"])) for f in env.facts() if f.template.name == "constraint"]
    return loaded - start, done - loaded, fired, final


RUNNERS: dict[str, Callable[[list[Row]], tuple[float, float, int, Final]]] = {
    "kr": run_kr,
    "baseline": run_kr,
    "hand": run_hand,
    "clips": run_clips,
}


def worker(engine: str, size: str, repeat: int, collect: bool = True) -> dict[str, Any]:
    """The best of ``repeat`` runs in this process, with the check of the last run's facts."""
    facts = make_facts(size)
    best: tuple[float, float, float] | None = None
    for _ in range(repeat):
        if collect:  # not when instructions are counted: a full collection would count as the engine's
            gc.collect()
        load, run, fired, final = RUNNERS[engine](facts)
        if best is None or load + run < best[0]:
            best = (load + run, load, run)
    assert best is not None  # noqa: S101  # repeat >= 1
    return {"total": best[0], "load": best[1], "run": best[2], "firings": fired,
            "check": check_fixpoint(facts, final, fired)}


# -- the driver ---------------------------------------------------------------------


def measure(
    engine: str, size: str, repeat: int, python: str, path: str | None, prefix: tuple[str, ...] = ()
) -> dict[str, Any]:
    """Run one worker in a fresh process (under ``prefix``, say valgrind); its result, or {'error': ...}."""
    env = dict(os.environ)
    if path is not None:
        env["PYTHONPATH"] = path + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    command = [*prefix, python, str(Path(__file__).resolve()), "--worker", engine, "--size", size,
               "--repeat", str(repeat), *(["--instructions"] if prefix else [])]
    done = subprocess.run(command, capture_output=True, text=True, env=env, cwd="/", check=False)
    if prefix:
        found = re.search(r"Collected : (\d+)", done.stderr)
        return {"instructions": int(found.group(1))} if found else {"error": done.stderr.strip()[-200:]}
    for line in done.stdout.splitlines():
        if line.startswith("RESULT "):
            return dict(json.loads(line[7:]))
    return {"error": (done.stderr.strip().splitlines() or [f"exit status {done.returncode}"])[-1]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sizes", default=DEFAULT_SIZES, help=f"sizes to run (default {DEFAULT_SIZES})")
    parser.add_argument("--repeat", type=int, default=5, help="runs per process, best kept (default 5)")
    parser.add_argument("--rounds", type=int, default=3, help="processes per engine and size, best kept (default 3)")
    parser.add_argument("--baseline", metavar="DIR", help="a checkout whose rules/ is the baseline")
    parser.add_argument("--clips", metavar="PYTHON", help="an interpreter with clipspy, to run CLIPS")
    parser.add_argument("--instructions", action="store_true",
                        help="count instructions under valgrind (callgrind) instead of timing: a load-proof ratio")
    parser.add_argument("--worker", help=argparse.SUPPRESS)
    parser.add_argument("--size", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        print("RESULT " + json.dumps(worker(args.worker, args.size, args.repeat, not args.instructions)))
        return
    engines: dict[str, tuple[str, str | None]] = {"kr": (sys.executable, str(ROOT)), "hand": (sys.executable, None)}
    if args.baseline:
        engines["baseline"] = (sys.executable, str(Path(args.baseline).resolve()))
    if args.clips:
        engines["clips"] = (args.clips, None)
    sizes = args.sizes.split(",")
    if args.instructions:
        count_instructions(sizes, engines)
        return
    best: dict[tuple[str, str], dict[str, Any]] = {}
    for _ in range(args.rounds):
        for size in sizes:
            for engine, (python, path) in engines.items():
                result = measure(engine, size, args.repeat, python, path)
                kept = best.get((engine, size))
                if "error" in result or result["check"] != "ok":
                    best.setdefault((engine, size), result)
                elif kept is None or "error" in kept or result["total"] < kept["total"]:
                    best[(engine, size)] = result
    report(sizes, list(engines), best)


def count_instructions(sizes: list[str], engines: dict[str, tuple[str, str | None]]) -> None:
    """Instructions per run of a worker (load, run, and reading the facts back), each engine under callgrind:
    (3 runs - 1 run) / 2, so start-up and the rules' compilation cancel."""
    valgrind = ("valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null")
    print("| size | engine | instructions per run | kr vs this engine |")
    print("|---|---|---|---|")
    for size in sizes:
        counts: dict[str, int | None] = {}
        for engine, (python, path) in engines.items():
            one, three = (measure(engine, size, n, python, path, valgrind) for n in (1, 3))
            counts[engine] = (three["instructions"] - one["instructions"]) // 2 if "instructions" in one and \
                "instructions" in three else None
        mine = counts["kr"]
        for engine, count in counts.items():
            if count is None:
                print(f"| {size} | {engine} | FAILED | |")
                continue
            versus = "" if engine == "kr" or not mine else (
                f"{mine / count:.1f}x more" if engine == "hand" else f"{count / mine:.2f}x fewer")
            print(f"| {size} | {engine} | {count:,} | {versus} |")
    print("(valgrind --tool=callgrind instruction counts: the machine's load does not change them)")


def report(sizes: list[str], engines: list[str], best: dict[tuple[str, str], dict[str, Any]]) -> None:
    print("| size | engine | firings | load ms | run ms | total ms | firings/s | kr vs this engine |")
    print("|---|---|---|---|---|---|---|---|")
    for size in sizes:
        mine = best[("kr", size)]
        for engine in engines:
            result = best[(engine, size)]
            if "error" in result or result.get("check") != "ok":
                print(f"| {size} | {engine} | FAILED: {result.get('error') or result.get('check')} | | | | | |")
                continue
            rate = result["firings"] / result["total"]
            if engine == "kr" or "error" in mine:
                versus = ""
            elif engine == "hand":
                versus = f"{rate / (mine['firings'] / mine['total']):.1f}x slower"
            else:
                versus = f"{mine['firings'] / mine['total'] / rate:.2f}x faster"
            print(
                f"| {size} | {engine} | {result['firings']} | {result['load'] * 1e3:.1f} | {result['run'] * 1e3:.1f} "
                f"| {result['total'] * 1e3:.1f} | {rate:,.0f} | {versus} |"
            )
    print("(CPU time, best of rounds x repeats; 'faster'/'slower' compare firings per second, load + run)")


if __name__ == "__main__":
    main()
