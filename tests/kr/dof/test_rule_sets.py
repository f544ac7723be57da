"""Tests of the shipped rule sets as data: they load, say what they are, and cover every pair."""

from __future__ import annotations

import itertools
import re

import pytest

from kr.dof.constraints import CODES
from kr.dof.rule_check import CHECK_CODES, CURVED_CHECK_CODES, FLAT_CODES
from kr.dof.rule_functions import rule_functions
from kr.dof.simplify import EXACT_FACT, FACT_FIELDS, FACT_TYPE, LEGACY_FACT_FIELDS
from rules import Assert, Pattern, load_rule_set, shipped, shipped_names

# paper section 7 as restated in the project's notes
PUBLISHED = {
    1: "TPR CV1 & TPR CV2, not parallel -> TL (CV1 x CV2)",
    2: "TPR CV1 & TPR CV2, parallel -> TPR CV1 (either one)",
    3: "TLR CV1 & TLR CV2, not parallel -> FIX",
    4: "TLR CV1 & TLR CV2, parallel -> TLR CV1 (either one)",
    5: "TPR CV1 & TLR CV2, parallel -> RL CV1 (either one)",
    7: "STATIONARY & anything -> STATIONARY",
    8: "FIX & anything but STATIONARY -> FIX",
    9: "FREE & C -> C",
}


@pytest.fixture(scope="module")
def paper():
    return load_rule_set("paper", rule_functions())


@pytest.fixture(scope="module")
def default():
    return load_rule_set("default", rule_functions())


def test_shipped_sets_are_listed_with_a_description() -> None:
    """paper and default ship, each with a one-line description."""
    assert {"paper", "default"} <= set(shipped_names())
    descriptions = shipped()
    assert "nine" in descriptions["paper"] and descriptions["default"]


@pytest.mark.parametrize(("name", "fields"), [("paper", LEGACY_FACT_FIELDS), ("default", FACT_FIELDS)])
def test_every_rule_has_a_description_and_the_constraint_fact(name: str, fields: tuple[str, ...]) -> None:
    """Each rule says what it does in one line; the set declares the constraint fact (the
    paper's set as it was written, without the curved contacts' roll)."""
    rule_set = load_rule_set(name, rule_functions())
    assert rule_set.name == name
    assert dict(rule_set.facts)[FACT_TYPE] == fields
    for rule in rule_set.rules:
        assert rule.description and "\n" not in rule.description, rule.name


def test_paper_set_quotes_the_nine_published_rules(paper) -> None:
    """Each published rule appears, quoted, in the description of the rule that implements it;
    rule 6's if/else is its two halves."""
    descriptions = {rule.name: rule.description for rule in paper.rules}
    for number, text in PUBLISHED.items():
        matching = [name for name in descriptions if name.startswith(f"rule-{number}-")]
        assert len(matching) == 1, number
        assert descriptions[matching[0]] == f"paper rule {number}: {text}"
    halves = [d for name, d in descriptions.items() if name.startswith("rule-6-")]
    assert len(halves) == 2 and all("TPR CV1 & TLR CV2, not parallel" in d for d in halves)


def test_paper_set_looks_at_directions_only(paper) -> None:
    """Nothing is added to the published rules: no test of axis positions or pitch."""
    for rule in paper.rules:
        text = str(rule)
        assert "coaxial" not in text and "on_line" not in text and "pitch" not in text, rule.name


def _codes(rule) -> tuple[str, ...]:
    found = []
    for pattern in rule.patterns:
        code = dict(pattern.fields).get("code")
        found.append(code.value if code is not None and code.kind == "literal" else "*")
    return tuple(found)


def _positive_patterns(rule) -> list:
    return [p for p in rule.patterns if not p.negated]


def test_default_set_has_rules_for_every_pair_of_codes(default) -> None:
    """For each unordered pair of the flat codes there is a rule (or an absorbing rule), and so
    for each pair of a curved code with a code whose meet with it may be named; the one rule
    matching any two constraints is the exact reference's, below every other."""
    covered = set()
    for rule in default.rules:
        codes = tuple(c for c, p in zip(_codes(rule), rule.patterns, strict=True) if not p.negated)
        assert len(codes) == 2, rule.name
        if codes == ("*", "*"):
            assert rule.name == "exact-fallback" and rule.salience < min(r.salience for r in default.rules
                                                                         if r is not rule)
        elif "*" in codes:
            (known,) = [c for c in codes if c != "*"]
            covered |= {frozenset((known, other)) for other in CHECK_CODES}
        else:
            covered.add(frozenset(codes))
    for first, second in itertools.combinations_with_replacement(FLAT_CODES, 2):
        assert frozenset((first, second)) in covered, (first, second)
    for curved in CURVED_CHECK_CODES:
        for other in CHECK_CODES:
            assert frozenset((curved, other)) in covered, (curved, other)


def test_default_set_is_closed(default) -> None:
    """Every code a rule asserts is one the set takes as input (closure under the pairings);
    the one other fact asserted hands the body to the exact reference."""
    for rule in default.rules:
        for action in rule.actions:
            if isinstance(action, Assert):
                if action.type == EXACT_FACT:
                    assert rule.name == "exact-fallback"
                    continue
                code = dict(action.fields)["code"]
                assert code.kind == "literal" and code.value in CHECK_CODES, rule.name
    assert set(CHECK_CODES) <= set(CODES)


def test_rule_text_reads_as_if_then(default) -> None:
    """str(rule) is IF/THEN text a newcomer can read."""
    text = str(default.rule("tlr-tlr-offset"))
    assert re.search(r"IF\s+\?f1 <- constraint\(body=\?b, code=TLR", text)
    assert "THEN retract ?f1, ?f2" in text and "assert constraint(body=?b, code=TL" in text
    assert isinstance(default.rule("tlr-tlr-offset").patterns[0], Pattern)
