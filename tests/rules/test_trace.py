"""Tests of rules.trace: the record of firings and its IF/THEN text."""

from __future__ import annotations

import textwrap

from rules import Engine, compile_rule_set, generic_functions, load_rule_set_text, render_trace
from rules.memory import Fact
from rules.trace import Firing

RULES = """\
name: t
description: trace test
rules:
  - name: combine
    description: two a make one b
    when:
      - a: {v: "?x"}
        as: ?f1
      - a: {v: "?y"}
        as: ?f2
    then:
      - retract: ["?f1", "?f2"]
      - assert: {b: {v: "= ?x + ?y"}}
  - name: bump
    description: b grows once
    when:
      - b: {v: "?v", done: null}
        as: ?b
    then:
      - modify: {"?b": {v: "= ?v * 10", done: true}}
"""


def run() -> Engine:
    registry = generic_functions()
    engine = Engine(compile_rule_set(load_rule_set_text(RULES, "t.yaml", registry), registry))
    engine.assert_fact("a", v=1)
    engine.assert_fact("a", v=2)
    engine.run()
    return engine


def test_firings_record_facts():
    """Each firing names its rule and the facts matched, asserted and retracted."""
    engine = run()
    first, second = engine.trace
    assert (first.rule, second.rule) == ("combine", "bump")
    assert [f["v"] for f in first.matched] == [2, 1]
    assert [f["v"] for f in first.retracted] == [2, 1]
    assert [f["v"] for f in first.asserted] == [3]
    assert second.retracted == second.matched == first.asserted
    assert second.asserted[0]["v"] == 30 and second.asserted[0]["done"] is True
    assert first.description == "two a make one b"


def test_render_trace_text():
    """render_trace gives numbered IF/THEN lines; labels and descriptions are the caller's choice."""
    engine = run()
    assert render_trace(engine.trace) == textwrap.dedent(
        """\
        1. combine: IF a(v=2) #2 AND a(v=1) #1 THEN assert b(v=3) #3; retract a(v=2) #2; retract a(v=1) #1
        2. bump: IF b(v=3) #3 THEN assert b(v=30, done=True) #4; retract b(v=3) #3"""
    )
    labelled = render_trace(engine.trace, lambda fact: f"<{fact.type} {fact['v']}>", describe=True)
    assert labelled.splitlines()[1] == "2. bump (b grows once): IF <b 3> THEN assert <b 30>; retract <b 3>"


def test_firing_without_effects():
    """A firing with nothing matched or changed says so."""
    assert str(Firing("r", (), (), ())) == "r: IF (nothing) THEN nothing"


def test_fact_text():
    """Facts print their non-null fields; floats short, vectors in brackets."""
    fact = Fact("c", {"body": "B1", "cv": (0.0, 1 / 3, 1.0), "point": None}, 7)
    assert str(fact) == "c(body=B1, cv=[0, 0.333333, 1])"
    assert repr(fact) == "Fact('c', {'body': 'B1', 'cv': (0.0, 0.3333333333333333, 1.0), 'point': None}, tag=7)"
    assert fact["cv"][2] == 1.0 and fact["missing"] is None
