"""Tests of rules.model: field types and the rule set's accessors and text."""

from __future__ import annotations

import pytest

from rules import generic_functions, load_rule_set_text
from rules.model import FIELD_TYPES, is_of_type


@pytest.mark.parametrize(
    ("value", "kind", "expected"),
    [
        ("a", "string", True),
        (1, "string", False),
        (1, "integer", True),
        (True, "integer", False),
        (1.5, "number", True),
        (True, "number", False),
        (False, "boolean", True),
        ((1, 2), "vector", True),
        ("ab", "vector", False),
        (None, "vector", True),
        (object(), "any", True),
    ],
)
def test_is_of_type(value, kind, expected):
    """Null fits every type; booleans are not numbers."""
    assert is_of_type(value, kind) is expected


def test_unknown_type():
    """Only the declared type names are known."""
    assert "vector" in FIELD_TYPES
    with pytest.raises(ValueError, match="expected a field type among string, number"):
        is_of_type(1, "colour")


def test_rule_set_accessors_and_text():
    """rule() finds a rule by name; str() is the set's header and each rule's IF/THEN text."""
    rule_set = load_rule_set_text(
        "name: m\ndescription: model test\nrules:\n"
        "  - name: r\n    description: d\n    salience: 2\n"
        "    when: [{a: {x: 1}}, {not: {b: {}}}]\n    then: [{assert: {b: {y: [1, 2], z: null, w: true}}}]\n",
        "m.yaml",
        generic_functions(),
    )
    assert rule_set.rule("r").salience == 2
    with pytest.raises(KeyError, match="rule set 'm' has no rule 'q'"):
        rule_set.rule("q")
    assert str(rule_set) == (
        "rule set m: model test\n\n"
        "rule r (salience 2): d\n"
        "  IF  a(x=1)\n"
        "  AND no b()\n"
        "  THEN assert b(y=[1, 2], z=null, w=true)"
    )
    assert rule_set.to_data()["rules"][0]["then"] == [{"assert": {"b": {"y": [1, 2], "z": None, "w": True}}}]
