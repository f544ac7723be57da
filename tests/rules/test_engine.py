"""Tests of rules.engine: matching, actions, conflict resolution, refraction, quiescence, the cap."""

from __future__ import annotations

import itertools
import logging
import textwrap

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rules import (
    DEFAULT_MAX_MATCHES,
    Engine,
    EvaluationError,
    FactError,
    FiringCapError,
    MatchCapError,
    SalienceOrder,
    SalienceRecency,
    compile_rule_set,
    generic_functions,
    load_rule_set_text,
)


def functions():
    registry = generic_functions()
    registry.register("pair", lambda x, y: np.array([x, y]), "x and y as a numpy vector")
    return registry


def engine(rules: str, facts: str = "", **options) -> Engine:
    """An engine for a set whose rules are given as YAML list items."""
    text = "name: t\ndescription: test set\n" + facts + "rules:\n" + textwrap.indent(textwrap.dedent(rules), "  ")
    registry = functions()
    return Engine(compile_rule_set(load_rule_set_text(text, "t.yaml", registry), registry), **options)


def fired(e: Engine) -> list[str]:
    return [firing.rule for firing in e.trace]


def contents(e: Engine, type_name: str) -> list[dict]:
    return [dict(fact.fields) for fact in e.facts(type_name)]


GRANDPARENT = """\
- name: grandparent
  description: a parent of a parent is a grandparent
  when:
    - parent: {of: "?a", is: "?b"}
    - parent: {of: "?b", is: "?c"}
  then:
    - assert: {grandparent: {of: "?a", is: "?c"}}
"""


class TestMatching:
    """Patterns, variables, tests, not: and distinct facts."""

    def test_variables_join_across_patterns(self):
        """?b bound by one pattern must equal the other's field."""
        e = engine(GRANDPARENT)
        for child, parent in [("ann", "bob"), ("bob", "cid"), ("cid", "dan"), ("eve", "fay")]:
            e.assert_fact("parent", of=child, is_=None, **{"is": parent})
        assert e.run() == 2
        assert sorted((f["of"], f["is"]) for f in contents(e, "grandparent")) == [("ann", "cid"), ("bob", "dan")]

    def test_repeated_variable_in_one_pattern(self):
        """A variable given twice in one pattern means the two fields are equal."""
        e = engine(
            """\
            - name: same
              description: x equals y
              when: [{p: {x: "?v", y: "?v"}}]
              then: [{assert: {q: {v: "?v"}}}]
            """
        )
        e.assert_fact("p", x=1, y=2)
        e.assert_fact("p", x=3, y=3)
        e.run()
        assert contents(e, "q") == [{"v": 3}]

    def test_literals_and_expression_fields(self):
        """A literal must be equal; an '= expression' field must equal the expression's value."""
        e = engine(
            """\
            - name: next
              description: b is one more than a
              when:
                - n: {kind: a, v: "?x"}
                - n: {kind: b, v: "= ?x + 1"}
              then: [{assert: {hit: {v: "?x"}}}]
            """
        )
        for kind, v in [("a", 1), ("b", 2), ("b", 5), ("a", 4), ("c", 5)]:
            e.assert_fact("n", kind=kind, v=v)
        e.run()
        assert sorted(f["v"] for f in contents(e, "hit")) == [1, 4]

    def test_test_condition(self):
        """test: filters on bound variables."""
        e = engine(
            """\
            - name: big
              description: large values only
              when: [{n: {v: "?v"}}, {test: "?v > 10 and ?v % 2 == 0"}]
              then: [{assert: {big: {v: "?v"}}}]
            """
        )
        for v in (3, 12, 13, 40):
            e.assert_fact("n", v=v)
        e.run()
        assert sorted(f["v"] for f in contents(e, "big")) == [12, 40]

    def test_distinct_facts(self):
        """Two patterns never match the same fact."""
        e = engine(
            """\
            - name: two
              description: any two facts
              when: [{n: {}}, {n: {}}]
              then: [{assert: {seen: {}}}]
            """
        )
        e.assert_fact("n", v=1)
        assert e.run() == 0
        e.assert_fact("n", v=2)
        assert e.run() == 2  # (first, second) and (second, first)

    def test_not(self):
        """not: holds when no fact matches, with its variables joined to the rule's."""
        e = engine(
            """\
            - name: lonely
              description: a body with no partner
              when:
                - body: {name: "?b"}
                - not: {partner: {of: "?b"}}
              then: [{assert: {lonely: {name: "?b"}}}]
            """
        )
        e.assert_fact("body", name="B1")
        e.assert_fact("body", name="B2")
        e.assert_fact("partner", of="B1")
        e.run()
        assert contents(e, "lonely") == [{"name": "B2"}]

    def test_not_with_local_variable_and_expression(self):
        """A not: pattern's own variables are local; its expressions may use them."""
        e = engine(
            """\
            - name: no-bigger
              description: the largest value
              when:
                - n: {v: "?v"}
                - not: {n: {v: "?w", tag: "= ?w"}}
              then: [{assert: {top: {v: "?v"}}}]
            - name: no-larger
              description: the largest value, with a test inside not
              when:
                - n: {v: "?v"}
                - not: {n: {v: "= ?v + 1"}}
              then: [{assert: {edge: {v: "?v"}}}]
            """
        )
        for v in (1, 2, 5):
            e.assert_fact("n", v=v, tag=None)
        e.run()
        assert sorted(f["v"] for f in contents(e, "edge")) == [2, 5]
        assert sorted(f["v"] for f in contents(e, "top")) == [1, 2, 5]  # tag never equals v

    def test_retraction_frees_a_blocked_activation(self):
        """When the fact that blocked a not: goes, the activation fires, as new as the retraction."""
        e = engine(
            """\
            - name: unblocked
              description: fires once no lock is left
              when:
                - job: {id: "?j"}
                - not: {lock: {job: "?j"}}
              then: [{assert: {done: {id: "?j"}}}]
            - name: unlock
              description: remove a key's lock
              when:
                - key: {job: "?j"}
                  as: ?k
                - lock: {job: "?j"}
                  as: ?l
              then: [{retract: ["?k", "?l"]}]
            """
        )
        e.assert_fact("job", id=1)
        e.assert_fact("lock", job=1)
        e.assert_fact("job", id=2)
        assert e.run() == 1 and contents(e, "done") == [{"id": 2}]
        e.assert_fact("key", job=1)
        assert e.run() == 2
        assert fired(e) == ["unblocked", "unlock", "unblocked"]
        assert contents(e, "done") == [{"id": 2}, {"id": 1}]
        e.assert_fact("lock", job=1)
        e.assert_fact("key", job=1)
        assert e.run() == 1  # unlocking again frees nothing new: job 1 is done for those facts

    def test_numpy_values_become_tuples(self):
        """A function returning a numpy array makes a plain vector field."""
        e = engine(
            """\
            - name: vec
              description: make a vector
              when: [{n: {v: "?v"}}]
              then: [{assert: {vec: {v: "= pair(?v, 2)"}}}]
            """
        )
        e.assert_fact("n", v=1)
        e.run()
        (fact,) = e.facts("vec")
        assert fact["v"] == (1, 2) and type(fact["v"][0]) is int


class TestActions:
    """assert, retract, modify."""

    RULES = """\
    - name: grow
      description: add one until ten
      when:
        - counter: {value: "?v"}
          as: ?c
        - test: ?v < 10
      then:
        - modify: {"?c": {value: "= ?v + 1"}}
    - name: stop
      description: at ten, retract the counter and say so
      when:
        - counter: {value: 10}
          as: ?c
      then:
        - retract: "?c"
        - assert: {finished: {at: 10}}
    """

    def test_modify_loop_then_retract(self):
        """modify makes a new fact (so the rule may match it again); retract removes the matched fact."""
        e = engine(self.RULES, facts="facts:\n  counter: [value, note]\n  finished: [at]\n")
        e.assert_fact("counter", value=0, note="kept")
        assert e.run() == 11
        assert e.facts("counter") == [] and contents(e, "finished") == [{"at": 10}]
        firing = e.trace[0]
        assert firing.rule == "grow" and firing.matched[0]["value"] == 0
        assert firing.asserted[0]["value"] == 1 and firing.asserted[0]["note"] == "kept"
        assert firing.retracted == firing.matched
        assert firing.asserted[0].tag > firing.matched[0].tag

    def test_missing_declared_fields_are_null(self):
        """With facts: declared, an assert gives null to the fields it does not set."""
        e = engine(self.RULES, facts="facts:\n  counter: [value, note]\n  finished: [at, why]\n")
        e.assert_fact("counter", value=9)
        e.run()
        assert contents(e, "finished") == [{"at": 10, "why": None}]

    def test_retract_from_outside(self):
        """Engine.retract removes a live fact once."""
        e = engine(GRANDPARENT)
        fact = e.assert_fact("parent", {"of": "a", "is": "b"})
        assert e.retract(fact) is True and e.retract(fact) is False
        assert e.facts() == []


class TestConflictResolution:
    """Salience, then recency, then rule order, then pattern position; refraction."""

    def test_salience_first(self):
        """A higher salience fires first whatever the recency."""
        e = engine(
            """\
            - name: low
              description: low
              when: [{n: {v: "?v"}}]
              then: [{assert: {log: {rule: low, v: "?v"}}}]
            - name: high
              description: high
              salience: 10
              when: [{n: {v: "?v"}}]
              then: [{assert: {log: {rule: high, v: "?v"}}}]
            """
        )
        for v in (1, 2):
            e.assert_fact("n", v=v)
        e.run()
        assert [(f["rule"], f["v"]) for f in contents(e, "log")] == [("high", 2), ("high", 1), ("low", 2), ("low", 1)]

    def test_recency_then_rule_order(self):
        """Equal salience: the newest fact first; for the same fact, the earlier rule."""
        e = engine(
            """\
            - name: first
              description: first rule
              when: [{n: {v: "?v"}}]
              then: [{assert: {log: {rule: first, v: "?v"}}}]
            - name: second
              description: second rule
              when: [{n: {v: "?v"}}]
              then: [{assert: {log: {rule: second, v: "?v"}}}]
            """
        )
        for v in (1, 2, 3):
            e.assert_fact("n", v=v)
        e.run()
        assert [(f["rule"], f["v"]) for f in contents(e, "log")] == [
            ("first", 3), ("second", 3), ("first", 2), ("second", 2), ("first", 1), ("second", 1)
        ]

    def test_new_facts_preempt(self):
        """A fact asserted by a firing is newer than everything, so what it enables fires next (depth first)."""
        e = engine(
            """\
            - name: step
              description: a to b
              when: [{a: {v: "?v"}}]
              then: [{assert: {b: {v: "?v"}}}]
            - name: finish
              description: b to c
              when: [{b: {v: "?v"}}]
              then: [{assert: {c: {v: "?v"}}}]
            """
        )
        for v in (1, 2):
            e.assert_fact("a", v=v)
        e.run()
        assert [(firing.rule, firing.matched[0]["v"]) for firing in e.trace] == [
            ("step", 2), ("finish", 2), ("step", 1), ("finish", 1)
        ]

    def test_pattern_position_and_other_facts_newer_first(self):
        """For one newest fact: its earlier pattern position first, then the other facts newest first."""
        e = engine(
            """\
            - name: pair
              description: any ordered pair
              when: [{n: {v: "?x"}}, {n: {v: "?y"}}]
              then: [{assert: {log: {x: "?x", y: "?y"}}}]
            """
        )
        for v in (1, 2, 3):
            e.assert_fact("n", v=v)
        e.run()
        assert [(f["x"], f["y"]) for f in contents(e, "log")] == [(3, 2), (3, 1), (2, 3), (1, 3), (2, 1), (1, 2)]

    def test_salience_order_strategy(self):
        """SalienceOrder puts the set's order before recency."""
        rules = """\
            - name: first
              description: first rule
              when: [{n: {v: "?v"}}]
              then: [{assert: {log: {rule: first, v: "?v"}}}]
            - name: second
              description: second rule
              when: [{n: {v: "?v"}}]
              then: [{assert: {log: {rule: second, v: "?v"}}}]
            """
        e = engine(rules, strategy=SalienceOrder())
        for v in (1, 2):
            e.assert_fact("n", v=v)
        e.run()
        assert [(f["rule"], f["v"]) for f in contents(e, "log")] == [("first", 2), ("first", 1), ("second", 2), ("second", 1)]

    def test_refraction(self):
        """A rule fires once for the same facts, across runs; a new fact is a new chance."""
        e = engine(GRANDPARENT)
        e.assert_fact("parent", {"of": "a", "is": "b"})
        e.assert_fact("parent", {"of": "b", "is": "c"})
        assert e.run() == 1
        assert e.run() == 0
        e.assert_fact("parent", {"of": "c", "is": "d"})
        assert e.run() == 1
        assert len(e.facts("grandparent")) == 2


class TestQuiescenceAndCap:
    """run() goes to quiescence; the cap stops a runaway set with a clear error."""

    RUNAWAY = """\
    - name: forever
      description: always one more
      when:
        - n: {v: "?v"}
          as: ?n
      then: [{modify: {"?n": {v: "= ?v + 1"}}}]
    - name: echo
      description: logs each value
      when: [{n: {v: "?v"}}]
      then: [{assert: {log: {v: "?v"}}}]
    """

    def test_cap(self):
        """FiringCapError names the set, the cap and the rules that fired most."""
        e = engine(self.RUNAWAY, max_firings=50)
        e.assert_fact("n", v=0)
        with pytest.raises(FiringCapError) as info:
            e.run()
        message = str(info.value)
        assert message.startswith("rule set 't': expected the rules to quiesce within 50 firings, got more (fired most: ")
        assert "(fired most: forever (50); next: forever)" in message  # each modify is newest: echo waits
        assert message.endswith("fix the rules or raise the cap")
        assert isinstance(info.value, RuntimeError)

    def test_run_goes_on_after_the_cap(self):
        """The activation stopped by the cap is not lost: the next run fires it first."""
        e = engine(self.RUNAWAY)
        e.assert_fact("n", v=0)
        with pytest.raises(FiringCapError):
            e.run(max_firings=5)
        with pytest.raises(FiringCapError):
            e.run(max_firings=3)
        assert [(f.rule, f.matched[0]["v"]) for f in e.trace] == [("forever", v) for v in range(8)]
        assert e.fired == 8

    def test_cap_per_call(self):
        """run(max_firings=) overrides the engine's cap for one call."""
        e = engine(self.RUNAWAY)
        e.assert_fact("n", v=0)
        with pytest.raises(FiringCapError, match="within 7 firings"):
            e.run(max_firings=7)

    def test_quiescence(self):
        """run() returns the firings of this call; fired counts them all."""
        e = engine(GRANDPARENT)
        e.assert_fact("parent", {"of": "a", "is": "b"})
        e.assert_fact("parent", {"of": "b", "is": "c"})
        assert (e.run(), e.run(), e.fired) == (1, 0, 1)


class TestErrors:
    """Bad values while running name the rule, the place and the expression."""

    def test_evaluation_error_in_test(self):
        """A test that cannot be evaluated raises EvaluationError naming the rule and place."""
        e = engine(
            """\
            - name: divide
              description: one over v
              when: [{n: {v: "?v"}}, {test: 1 / ?v > 0}]
              then: [{assert: {ok: {}}}]
            """
        )
        e.assert_fact("n", v=0)
        with pytest.raises(EvaluationError) as info:
            e.run()
        assert str(info.value) == (
            "t.yaml:6:35: rule 'divide': cannot evaluate test: (1 / ?v) > 0: ZeroDivisionError: division by zero"
        )

    def test_evaluation_error_in_action(self):
        """A type error in an action names the action."""
        e = engine(
            """\
            - name: add
              description: v plus one
              when: [{n: {v: "?v"}}]
              then: [{assert: {m: {v: "= ?v + 1"}}}]
            """
        )
        e.assert_fact("n", v="x")
        with pytest.raises(EvaluationError) as info:
            e.run()
        assert str(info.value) == (
            "t.yaml:7:21: rule 'add': cannot evaluate assert m(v=(?v + 1)): "
            "TypeError: operator '+' expected numbers, got 'x' (a string) and 1 (int)"
        )

    def test_evaluation_error_in_expression_field(self):
        """A failing '= expression' field of a pattern names the field."""
        e = engine(
            """\
            - name: f
              description: expression field
              when: [{n: {v: "?v"}}, {m: {w: "= ?v * 2"}}]
              then: [{assert: {ok: {}}}]
            """
        )
        e.assert_fact("m", w=1)
        e.assert_fact("n", v=None)
        with pytest.raises(EvaluationError, match=r"t\.yaml:6:36: rule 'f': cannot evaluate w: = \?v \* 2: TypeError"):
            e.run()

    def test_fact_errors(self):
        """Undeclared fields, non-plain values and wrong declared types are refused."""
        e = engine(GRANDPARENT, facts="facts:\n  parent: {of: string, is: string}\n  grandparent: [of, is]\n")
        with pytest.raises(FactError, match="fact parent: expected fields among of, is, got 'age'"):
            e.assert_fact("parent", of="a", age=3)
        with pytest.raises(FactError, match="fact parent: field 'of' expected a string, got 3"):
            e.assert_fact("parent", of=3)
        with pytest.raises(FactError, match="expected a plain value"):
            e.assert_fact("other", x=object())
        with pytest.raises(FactError, match="expected a plain value"):
            e.assert_fact("other", x=({"a": 1},))

    def test_engine_needs_functions_for_a_rule_set(self):
        """A RuleSet without a registry is refused; with one it compiles."""
        registry = functions()
        rule_set = load_rule_set_text("name: t\ndescription: d\nrules:\n" + textwrap.indent(GRANDPARENT, "  "), "t.yaml", registry)
        with pytest.raises(TypeError, match="expected a FunctionRegistry"):
            Engine(rule_set)
        assert Engine(rule_set, registry).program.name == "t"


class TestTraceAndLogging:
    """The trace records each firing; the 'rules' logger reports it at DEBUG."""

    def test_trace_off(self):
        """keep_trace=False records nothing."""
        e = engine(GRANDPARENT, keep_trace=False)
        e.assert_fact("parent", {"of": "a", "is": "b"})
        e.assert_fact("parent", {"of": "b", "is": "c"})
        assert e.run() == 1 and e.trace == []

    def test_logged(self, caplog):
        """Each firing is logged."""
        e = engine(GRANDPARENT, keep_trace=False)
        e.assert_fact("parent", {"of": "a", "is": "b"})
        e.assert_fact("parent", {"of": "b", "is": "c"})
        with caplog.at_level(logging.DEBUG, logger="rules"):
            e.run()
        assert [record.getMessage() for record in caplog.records] == [
            "grandparent: IF parent(of=a, is=b) #1 AND parent(of=b, is=c) #2 THEN assert grandparent(of=a, is=c) #3"
        ]


class TestRulesWithoutPatterns:
    """A rule made of tests and not: only fires once, when they hold."""

    def test_fires_once(self):
        """No patterns: the test decides, once."""
        e = engine(
            """\
            - name: start
              description: always, once
              when: [{test: 1 < 2}]
              then: [{assert: {started: {}}}]
            - name: never
              description: never
              when: [{test: 2 < 1}]
              then: [{assert: {never: {}}}]
            - name: empty
              description: when there is no job
              when: [{not: {job: {}}}]
              then: [{assert: {idle: {}}}]
            """
        )
        assert e.run() == 2
        assert e.run() == 0
        assert len(e.facts("started")) == 1 and e.facts("never") == [] and len(e.facts("idle")) == 1

    def test_freed_later(self):
        """A not:-only rule blocked at first fires when the blocker goes."""
        e = engine(
            """\
            - name: empty
              description: when there is no job
              when: [{not: {job: {}}}]
              then: [{assert: {idle: {}}}]
            """
        )
        job = e.assert_fact("job", id=1)
        assert e.run() == 0
        e.retract(job)
        assert e.run() == 1


JOIN = """\
- name: join
  description: an a and a b that agree on k, a not larger than b
  when:
    - a: {k: "?k", v: "?x"}
    - b: {k: "?k", v: "?y"}
    - test: ?x <= ?y
    - not: {c: {k: "?k", v: "?x"}}
  then:
    - assert: {seen: {x: "?x", y: "?y", k: "?k"}}
"""


@settings(max_examples=60, deadline=None)
@given(
    st.lists(
        st.tuples(st.sampled_from(["a", "b", "c"]), st.integers(0, 2), st.integers(0, 3)),
        max_size=14,
    ),
    st.integers(0, 14),
)
def test_fires_each_match_exactly_once(facts, split):
    """Against brute force: every combination that satisfies the rule fires once, whatever the order of asserts and runs."""
    e = engine(JOIN)
    for index, (kind, k, v) in enumerate(facts):
        e.assert_fact(kind, k=k, v=v)
        if index == split:
            e.run()
    e.run()
    live = {kind: [(f["k"], f["v"]) for f in e.facts(kind)] for kind in "abc"}
    # c facts are never retracted, so "no blocking c" is judged on the final memory,
    # except that a match fired before a blocking c arrived stays fired
    expected_final = sorted(
        (x, y, k)
        for (k, x), (k2, y) in itertools.product(live["a"], live["b"])
        if k == k2 and x <= y and (k, x) not in live["c"]
    )
    got = sorted((f["x"], f["y"], f["k"]) for f in e.facts("seen"))
    assert len(got) == len(e.trace)
    assert set(expected_final) <= set(got)
    assert len(set((firing.matched[0].tag, firing.matched[1].tag) for firing in e.trace)) == len(e.trace)
    if split >= len(facts) - 1:  # one run at the end: exactly the brute-force set
        assert got == expected_final


ORDERED = """\
- name: one
  description: single pattern, salience from the file
  salience: {s1}
  when: [{{n: {{v: "?x"}}}}]
  then: [{{assert: {{log: {{}}}}}}]
- name: two
  description: single pattern
  salience: {s2}
  when: [{{n: {{v: "?x"}}}}, {{test: "?x % 2 == 0"}}]
  then: [{{assert: {{log: {{}}}}}}]
- name: pair
  description: ordered pairs of different values
  salience: {s3}
  when: [{{n: {{v: "?x"}}}}, {{n: {{v: "?y"}}}}, {{test: "?x < ?y"}}]
  then: [{{assert: {{log: {{}}}}}}]
"""


@settings(max_examples=40, deadline=None)
@given(st.lists(st.integers(0, 5), min_size=1, max_size=7), st.tuples(*[st.integers(-1, 1)] * 3))
def test_order_is_the_documented_one(values, saliences):
    """Firings that change nothing the rules match come out exactly in the documented order:
    salience, newest fact, rule order, that fact's pattern position, the other facts newest first."""
    e = engine(ORDERED.format(s1=saliences[0], s2=saliences[1], s3=saliences[2]))
    for v in values:
        e.assert_fact("n", v=v)
    e.run()
    rules = {name: (rank, salience) for rank, (name, salience) in enumerate(zip(["one", "two", "pair"], saliences, strict=True))}

    def key(firing):
        rank, salience = rules[firing.rule]
        tags = [fact.tag for fact in firing.matched]
        newest = max(tags)
        position = tags.index(newest)
        return (-salience, -newest, rank, position, [-t for i, t in enumerate(tags) if i != position])

    keys = [key(firing) for firing in e.trace]
    assert keys == sorted(keys)
    expected = len(values) + sum(v % 2 == 0 for v in values) + sum(x < y for x in values for y in values)
    assert len(keys) == expected


class TestMatchBudget:
    """The joins' partial matches are budgeted like firings: a join that never fires stops with a clear error."""

    NEVER = """\
    - name: never
      description: three n whose values sum below zero (none do)
      when:
        - n: {v: "?a"}
        - n: {v: "?b"}
        - n: {v: "?c"}
        - test: ?a + ?b + ?c < 0
      then: [{assert: {log: {}}}]
    """

    def test_cap_names_the_rule_its_place_and_the_cap(self):
        """MatchCapError, at the rule that tried most, with the budget; the firing cap never saw it."""
        e = engine(self.NEVER, max_matches=500)
        for v in range(30):
            e.assert_fact("n", v=v)
        with pytest.raises(MatchCapError) as info:
            e.run()
        message = str(info.value)
        assert message.startswith("t.yaml:4:5: rule 'never': rule set 't': expected the joins to try at most 500 ")
        assert "(tried most: never (" in message and "fired most: none" in message
        assert isinstance(info.value, RuntimeError) and e.fired == 0 and e.tried >= 500

    def test_run_goes_on_after_the_cap(self):
        """The budget is per run: the stopped join goes on where it stopped, trying each combination once."""
        e = engine(self.NEVER.replace("< 0", "== 3 * 29 - 3"), max_matches=2_000)  # 28 + 29 + 27 in some order
        for v in range(30):
            e.assert_fact("n", v=v)
        stops = 0
        while True:
            try:
                e.run()
                break
            except MatchCapError:
                stops += 1
        assert stops > 1
        matched = sorted(tuple(fact["v"] for fact in firing.matched) for firing in e.trace)
        assert matched == sorted(p for p in itertools.permutations((27, 28, 29)))

    def test_budget_per_call_and_counted(self):
        """run(max_matches=) overrides the engine's budget; tried says how many partial matches the run tried."""
        e = engine(self.NEVER)
        for v in range(10):
            e.assert_fact("n", v=v)
        with pytest.raises(MatchCapError, match="at most 50 partial matches"):
            e.run(max_matches=50)
        e2 = engine(self.NEVER)
        for v in range(10):
            e2.assert_fact("n", v=v)
        assert e2.run() == 0 and 0 < e2.tried < DEFAULT_MAX_MATCHES

    def test_a_join_that_fires_at_once_tries_one_match(self):
        """The common case costs one partial match per firing, whatever the bucket's size (no copy of it)."""
        e = engine(GRANDPARENT)
        e.assert_fact("parent", {"of": "a", "is": "b"})
        for n in range(200):
            e.assert_fact("parent", {"of": "b", "is": f"c{n}"})
        assert e.run() == 200 and e.tried == 200


class TestAfterTheCap:
    """What the cap stopped is the next run's first firing, unless one of its facts went meanwhile."""

    PAIRS = """\
    - name: pair
      description: two n make a log and go
      when:
        - n: {v: "?a"}
          as: ?x
        - n: {v: "?b"}
          as: ?y
      then:
        - retract: ["?x", "?y"]
        - assert: {log: {a: "?a", b: "?b"}}
    """

    def test_a_stopped_activation_with_a_retracted_fact_does_not_fire(self):
        """Retracting a fact of the stopped activation between runs: it is not fired (it was)."""
        e = engine(self.PAIRS)
        facts = [e.assert_fact("n", v=v) for v in range(4)]
        with pytest.raises(FiringCapError):
            e.run(max_firings=0)
        assert e.retract(facts[2])  # the stopped activation is (n 3, n 2): newest with the next older
        e.run()
        assert [(f["a"], f["b"]) for f in e.facts("log")] == [(3, 1)]
        assert [f["v"] for f in e.facts("n")] == [0]


class TestJoinDetails:
    """Joins bind each fact once and check repeated variables at every step."""

    def test_repeated_variable_in_a_joined_pattern(self):
        """``{k: ?k, w: ?k}`` in the second pattern: only facts whose k and w agree join."""
        e = engine(
            """\
            - name: same
              description: an a with a b whose k and w are both a's k
              when:
                - a: {k: "?k"}
                - b: {k: "?k", w: "?k"}
                  as: ?b
              then: [{assert: {seen: {w: "?k"}}}]
            """
        )
        e.assert_fact("b", k=1, w=1)
        e.assert_fact("b", k=1, w=2)
        e.assert_fact("a", k=1)
        assert e.run() == 1 and contents(e, "seen") == [{"w": 1}]


class _NoLevels:
    """The default order, given by keys only: the engine then keeps a heap."""

    name = "heap-recency"

    @staticmethod
    def key(salience, tag, rank, position):
        return SalienceRecency.key(salience, tag, rank, position)


@settings(max_examples=30, deadline=None)
@given(st.lists(st.integers(0, 5), min_size=1, max_size=7), st.tuples(*[st.integers(-1, 1)] * 3))
def test_a_strategy_without_levels_orders_as_its_keys(values, saliences):
    """A strategy with only ``key`` (a heap) fires in the same order as SalienceRecency (stacks)."""
    text = ORDERED.format(s1=saliences[0], s2=saliences[1], s3=saliences[2])
    runs = []
    for strategy in (None, _NoLevels()):
        e = engine(text, strategy=strategy)
        for v in values:
            e.assert_fact("n", v=v)
        e.run()
        runs.append([(f.rule, [m.tag for m in f.matched]) for f in e.trace])
    assert runs[0] == runs[1]


def test_heap_entries_carry_their_own_runs_of_triggers():
    """Under a strategy without levels each rule's entry has its triggers' run ends within its own slice."""
    e = engine(
        """\
        - name: one
          description: a and c of one k
          when: [{a: {k: "?k"}}, {c: {k: "?k"}}]
          then: [{assert: {log: {}}}]
        - name: two
          description: the same join, then any other a
          when: [{a: {k: "?k"}}, {c: {k: "?k"}}, {a: {v: 1}}]
          then: [{assert: {log: {}}}]
        """,
        strategy=_NoLevels(),
    )
    e.assert_fact("a", k=1, v=1)
    cursors = [entry[4] for entry in e.agenda.heap]
    assert [len(cursor[2]) for cursor in cursors] == [1, 2] or [len(cursor[2]) for cursor in cursors] == [2, 1]
    assert all(trigger[5] <= len(cursor[2]) for cursor in cursors for trigger in cursor[2])
