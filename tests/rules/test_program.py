"""Tests of rules.program: join plans, indexes and anchor tables of a compiled rule set."""

from __future__ import annotations

from rules import compile_rule_set, generic_functions, load_rule_set_text

TEXT = """\
name: p
description: compile test
facts:
  c: [body, code, cv]
  seen: [v]
rules:
  - name: pair
    description: two of one code on one body
    when:
      - c: {body: "?b", code: TPR, cv: "?n"}
      - c: {body: "?b", code: TPR, cv: "?m"}
      - test: ?n != ?m
      - not: {c: {body: "?b", code: FIX}}
    then: [{assert: {c: {body: "?b", code: TL, cv: "= ?n"}}}]
  - name: any
    description: any constraint
    when: [{c: {cv: "?v"}}]
    then: [{assert: {seen: {v: "?v"}}}]
"""


def program():
    registry = generic_functions()
    return compile_rule_set(load_rule_set_text(TEXT, "p.yaml", registry), registry)


def test_plans_anchor_each_pattern_first():
    """One plan per positive pattern, that pattern first, then the others in order."""
    pair = program().rules[0]
    assert [[step.position for step in plan] for plan in pair.plans] == [[0, 1], [1, 0]]
    first, second = pair.plans[0]
    assert first.binds == (("body", "b"), ("cv", "n")) and first.consts == (("code", "TPR"),)
    assert second.key_fields == ("body", "code") and second.key_parts == ((True, "b"), (False, "TPR"))
    assert second.binds == (("cv", "m"),) and len(second.checks) == 1  # the test, once ?m is bound
    assert first.checks == []


def test_indexes_and_negatives():
    """The fields each lookup needs are indexed once; a not: makes its type sensitive to retraction."""
    compiled = program()
    assert compiled.indexes == (("c", ("body", "code")),)
    pair = compiled.rules[0]
    (negative,) = pair.negatives
    assert negative.table == 0 and negative.key_parts == ((True, "b"), (False, "FIX"))
    assert compiled.negative_types == {"c": [pair]}


def test_anchor_table_split_on_the_common_literal():
    """Anchors of a type are split on the literal field most of them test."""
    table = program().anchors["c"]
    assert table.field == "code"
    ((kind, index, probe, anchors),) = table.by_value["TPR"]
    assert (kind, index) == ("c", 0) and probe({"body": "B1", "code": "TPR"}) == ("B1", "TPR")
    assert [(rule.name, position) for _, _, position, rule, _ in anchors] == [("pair", 0), ("pair", 1)]
    ((_, _, no_probe, rest),) = table.rest
    assert no_probe is None and [rule.name for _, _, _, rule, _ in rest] == ["any"]


def test_assert_template_in_declared_order():
    """An assert into a declared type starts from every declared field, literals filled in."""
    (action,) = program().rules[0].actions
    assert action.consts == {"body": None, "code": "TL", "cv": None}
    assert action.copies == (("body", "b"),) and [name for name, _ in action.computed] == ["cv"]
    assert str(action.text) == "assert c(body=?b, code=TL, cv=?n)"


def test_triggers_in_rule_and_position_order_with_their_runs():
    """A fact's triggers come in rule then position order; a run of one probe ends where the probe changes."""
    triggers = program().triggers["c"]
    tpr = triggers.by_value["TPR"]
    assert [(t[2].name, t[1]) for t in tpr] == [("pair", 0), ("pair", 1), ("any", 0)]
    assert tpr[0][4] is tpr[1][4] and [t[5] for t in tpr] == [2, 2, 3]
    assert [(t[2].name, t[1]) for t in triggers.of({"code": "FIX"})] == [("any", 0)]
    probe = tpr[0][4]
    assert probe[2]({"body": "B1", "code": "TPR", "cv": None}) == ("B1", "TPR")  # the split literal read as a field


def test_layout_puts_each_salience_on_a_stack():
    """Under SalienceRecency a level per salience, in firing order; the triggers of each level."""
    from rules import SalienceOrder, SalienceRecency

    text = TEXT.replace("  - name: any\n", "  - name: any\n    salience: 5\n")
    registry = generic_functions()
    compiled = compile_rule_set(load_rule_set_text(text, "p.yaml", registry), registry)
    layout = compiled.layout(SalienceRecency())
    assert layout is compiled.layout(SalienceRecency())  # made once per kind of strategy
    assert layout.level_of == [1, 0] and layout.type_levels == {"c": (0, 1)}
    assert [t[2].name for t in layout.tables[0]["c"].rest] == ["any"]
    assert [t[2].name for t in layout.tables[1]["c"].by_value["TPR"]] == ["pair", "pair"]
    assert compiled.layout(SalienceOrder()).level_of == [1, 0]
    assert compiled.layout(object()) is None  # a strategy without levels: the heap
