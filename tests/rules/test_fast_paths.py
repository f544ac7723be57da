"""The engine's shortcuts fire exactly what its generic join fires.

Under a strategy with levels the engine finds a one- or two-pattern activation by a
plain loop, tests a pair's candidates on the facts' fields, fires a pair quietly from
the two facts, and spares its stacks the facts that can never anchor a rule (gates).
A strategy without levels takes none of these: a heap of generators over bindings. The
law: same facts in, same firings and same facts out, whatever the cap splits.
"""

from __future__ import annotations

import textwrap

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rules import (
    Engine,
    EvaluationError,
    FiringCapError,
    SalienceRecency,
    compile_rule_set,
    generic_functions,
    load_rule_set_text,
)
from rules.memory import WorkingMemory

RULES = """\
name: pairs
description: two-pattern rules that retract both, one, or modify
facts:
  c: [id, body, code, cv]
rules:
  - name: cross
    description: two A of one body with different cv -> a B
    when:
      - c: {body: "?b", code: A, cv: "?v1"}
        as: ?f1
      - c: {body: "?b", code: A, cv: "?v2"}
        as: ?f2
      - test: ?v1 != ?v2
    then:
      - retract: ["?f1", "?f2"]
      - assert: {c: {id: "= ?v1 * 10 + ?v2", body: "?b", code: B, cv: "= ?v1 + ?v2"}}
  - name: absorb
    description: a B takes any other fact of its body with its cv (the B stays, and may take more)
    salience: SALIENCE
    when:
      - c: {body: "?b", code: B, cv: "?v"}
      - c: {body: "?b", cv: "?v"}
        as: ?g
    then:
      - retract: "?g"
  - name: lower
    description: a C above 2 becomes an A two lower
    when:
      - c: {code: C, cv: "?v"}
        as: ?f
      - test: ?v > 2
    then:
      - modify: {"?f": {code: A, cv: "= ?v - 2"}}
"""


class HeapRecency:
    """SalienceRecency's order without levels: the engine's generic path."""

    name = "heap-recency"
    key = staticmethod(SalienceRecency.key)


def program(salience: int | None):
    """The set; without ``absorb`` (salience None) its facts have one index, so the stack's gate is the fullest."""
    text = RULES.replace("SALIENCE", str(salience or 0))
    if salience is None:
        start = text.index("  - name: absorb")
        text = text[:start] + text[text.index("  - name: lower"):]
    registry = generic_functions()
    return compile_rule_set(load_rule_set_text(text, "pairs.yaml", registry), registry)


def run(engine: Engine, facts: list[tuple[int, int, str, int]], cap: int) -> int:
    for number, (body, _, code, cv) in enumerate(facts):
        if number % 2:
            engine.assert_fact("c", id=number, body=body, code=code, cv=cv)
        else:
            engine.assert_fact("c", {"id": number, "body": body, "code": code, "cv": cv})
    fired = 0
    while True:
        try:
            return fired + engine.run(max_firings=cap)
        except FiringCapError:
            fired += cap


def outcome(engine: Engine) -> list[tuple[object, ...]]:
    return [(fact.tag, *fact.fields.values()) for fact in engine.facts()]


facts_strategy = st.lists(
    st.tuples(st.integers(0, 2), st.just(0), st.sampled_from("ABC"), st.integers(0, 4)), max_size=24
)


@settings(max_examples=150, deadline=None)
@given(facts=facts_strategy, cap=st.integers(1, 5), salience=st.sampled_from([None, 0, 5]))
def test_fast_paths_fire_what_the_generic_join_fires(facts, cap, salience):
    """Same firings (rule, matched facts) and same facts left, with and without the trace."""
    compiled = program(salience)
    generic = Engine(compiled, strategy=HeapRecency())
    fast = Engine(compiled)
    quiet = Engine(compiled, keep_trace=False)
    counts = {run(engine, facts, cap) for engine in (generic, fast, quiet)}
    assert len(counts) == 1
    firings = [[(f.rule, tuple(fact.tag for fact in f.matched)) for f in e.trace] for e in (generic, fast)]
    assert firings[0] == firings[1]
    assert outcome(generic) == outcome(fast) == outcome(quiet)
    assert generic.tried == fast.tried  # the budget counts the same candidates


def test_a_failing_pair_test_names_its_place_as_the_join_does():
    """An expression raising in a pair's test (tested on the fields) gives the join's message."""
    text = textwrap.dedent("""\
        name: div
        description: a test that divides
        facts:
          n: [k, v]
        rules:
          - name: ratio
            description: two n of one k whose ratio is above 1
            when:
              - n: {k: "?k", v: "?a"}
              - n: {k: "?k", v: "?b"}
              - test: ?a / ?b > 1
            then:
              - assert: {n: {k: done, v: 0}}
        """)
    registry = generic_functions()
    compiled = compile_rule_set(load_rule_set_text(text, "div.yaml", registry), registry)
    messages = []
    for strategy in (None, HeapRecency()):
        engine = Engine(compiled, strategy=strategy)
        engine.assert_fact("n", k=1, v=0)
        engine.assert_fact("n", k=1, v=3)
        with pytest.raises(EvaluationError) as caught:
            engine.run()
        messages.append(str(caught.value))
    assert messages[0] == messages[1]
    assert messages[0].startswith("div.yaml:11:15: rule 'ratio': cannot evaluate test: (?a / ?b) > 1: ZeroDivision")


def test_gated_facts_still_join_as_partners():
    """A fact the stack is spared (first of its bucket) is still found by a newer one."""
    engine = Engine(program(None))
    first = engine.assert_fact("c", id=1, body=0, code="A", cv=1)
    assert engine._stacks is not None and first not in engine._stacks[0]
    engine.assert_fact("c", id=2, body=0, code="A", cv=2)
    assert engine.run() == 1
    assert [(f["code"], f["cv"]) for f in engine.facts()] == [("B", 3)]


def test_fields_named_like_the_parameters():
    """type_name and fields are positional only: keywords of those names are fields."""
    engine = Engine(program(0))
    fact = engine.assert_fact("t", type_name="a", fields=2)
    assert fact.type == "t" and fact.fields == {"type_name": "a", "fields": 2}
    assert engine.facts("t") == [fact]


def test_add_refuses_a_third_positional_argument():
    """The third positional slot is the engine's own marker: anything else is a TypeError."""
    with pytest.raises(TypeError, match="add\\(\\) takes 2 positional arguments"):
        WorkingMemory().add("t", {"a": 1}, True)
