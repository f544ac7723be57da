"""Tests of kr.dof.shortcuts: absorbing rules read off a set, and answers with no rule run equal to the run's."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.dof.constraints import Constraint
from kr.dof.rule_functions import rule_functions
from kr.dof.shortcuts import Shortcuts, shortcuts_of
from kr.dof.simplify import FACT_TYPE, compiled_rules, simplify
from rules import RuleError, load_rule_set_text

C = Constraint
X, Y, Z = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)

_HEAD = "name: t\ndescription: x\nfacts:\n  constraint: [body, code, cv, point, pitch, source]\nfunctions: [parallel]\nrules:\n"
_STATIONARY = """\
  - name: stationary-wins
    description: x
    salience: {salience}
    when:
      - constraint: {{body: "?b", code: STATIONARY}}
      - constraint: {{body: "?b"}}
        as: ?other
    then:
      - retract: "?other"
"""
_FIX = """\
  - name: fix-absorbs
    description: x
    salience: 20
    when:
      - constraint: {{body: "?b", code: FIX}}
      - constraint: {{body: "?b", code: "?c"}}
        as: ?other
      - test: "{test}"
    then:
      - retract: "?other"
"""
# a pairwise rule that lets a TL undo a STATIONARY: wrong, but it shows who fired first
_GREEDY = """\
  - name: greedy
    description: x
    salience: {salience}
    when:
      - constraint: {{body: "?b", code: TL}}
      - constraint: {{body: "?b", code: STATIONARY}}
        as: ?held
    then:
      - retract: "?held"
"""


def _shortcuts(*rules: str, head: str = _HEAD) -> Shortcuts:
    return shortcuts_of(load_rule_set_text(head + "".join(rules), "<test>", rule_functions()), FACT_TYPE)


def _codes(*rules: str, head: str = _HEAD) -> list[str]:
    return [a.code for a in _shortcuts(*rules, head=head).absorbing]


def test_the_shipped_sets_have_both_absorbing_rules() -> None:
    """paper and default: STATIONARY wins over everything, FIX over everything but STATIONARY."""
    for name in ("paper", "default"):
        found = {a.code: a.spares for a in compiled_rules(name).shortcuts.absorbing}
        assert found == {"STATIONARY": frozenset(), "FIX": frozenset({"STATIONARY"})}, name


SHAPES = [
    ("as-shipped", _STATIONARY.format(salience=30) + _FIX.format(test="?c != 'STATIONARY'"), ["STATIONARY", "FIX"]),
    ("test-either-way-round", _FIX.format(test="'STATIONARY' != ?c"), ["FIX"]),
    ("another-test", _FIX.format(test="?c != 'STATIONARY' and ?c != 'TPR'"), []),
    ("test-on-the-keeper", _FIX.format(test="?b != 'STATIONARY'"), []),
    ("keeps-a-vector-code", _STATIONARY.format(salience=30).replace("code: STATIONARY", "code: TL"), []),
    ("drops-the-keeper", _STATIONARY.format(salience=30).replace(
        '{body: "?b"}\n        as: ?other\n', '{body: "?b"}\n').replace(
        'code: STATIONARY}\n', 'code: STATIONARY}\n        as: ?other\n'), []),
    ("narrows-the-other", _STATIONARY.format(salience=30).replace('{body: "?b"}', '{body: "?b", code: TPR}'), []),
    ("asserts-too", _STATIONARY.format(salience=30) + "      - assert: {constraint: {body: \"?b\", code: FIX}}\n", []),
    ("three-patterns", _STATIONARY.format(salience=30).replace(
        "        as: ?other\n", "        as: ?other\n      - constraint: {body: \"?b\"}\n"), []),
]


@pytest.mark.parametrize(("name", "rules", "codes"), SHAPES, ids=[s[0] for s in SHAPES])
def test_an_absorbing_rule_is_read_off_its_shape(name: str, rules: str, codes: list[str]) -> None:
    """Only "K and any other -> drop the other" (with at most "?c != 'X'") absorbs; anything narrower does not."""
    assert _codes(rules) == codes


def test_no_shortcut_when_some_rule_needs_one_fact_or_the_facts_are_typed() -> None:
    """A rule of one pattern could fire on the fact left; typed fields could refuse a fact: no shortcut."""
    single = ("  - name: lone\n    description: x\n    when:\n      - constraint: {body: \"?b\", code: TL}\n"
              "        as: ?f\n    then:\n      - retract: \"?f\"\n")
    assert _codes(_STATIONARY.format(salience=30), single) == []
    typed = _HEAD.replace("[body, code, cv, point, pitch, source]",
                          "{body: string, code: string, cv: any, point: any, pitch: any, source: any}")
    assert _codes(_STATIONARY.format(salience=30), head=typed) == []


def test_absorbed_answers_only_what_the_run_would() -> None:
    """The kept constraint when it decides alone; None when the run is needed or could end otherwise."""
    shortcuts = compiled_rules("default").shortcuts
    held = C("STATIONARY", source="stationary")
    fix = C("FIX", source="f")
    assert shortcuts.absorbed([C("TPR", Z), held, C("TL", X)], 100) is held
    assert shortcuts.absorbed([C("TPR", Z), fix, fix], 100) is fix
    assert shortcuts.absorbed([fix, held], 100) is held  # STATIONARY wins over FIX too
    assert shortcuts.absorbed([C("TPR", Z), C("TPR", X)], 100) is None  # nothing absorbs
    assert shortcuts.absorbed([held, C("STATIONARY", source="other")], 100) is None  # which is left?
    assert shortcuts.absorbed([C("TPR", Z), held, C("TL", X)], 1) is None  # the cap stops the run
    assert shortcuts.absorbed([held], 100) is None  # one constraint: no run to skip


def test_a_spared_code_keeps_the_run(tmp_path: Path) -> None:
    """FIX spares STATIONARY: with both given and no STATIONARY rule, the run leaves both (UNRESOLVED)."""
    only_fix = _FIX.format(test="?c != 'STATIONARY'")
    given = [C("FIX"), C("STATIONARY"), C("TPR", Z)]
    assert _shortcuts(only_fix).absorbed(given, 100) is None
    assert _shortcuts(only_fix).absorbed([C("FIX"), C("TPR", Z)], 100) == C("FIX")
    path = _write(tmp_path, _HEAD + only_fix)
    bare, full = simplify(given, path, trace=False), simplify(given, path)
    assert bare.result == full.result == C("UNRESOLVED")


def test_a_rule_that_could_fire_first_keeps_the_run() -> None:
    """A rule of the same or higher salience that could match blocks the shortcut; the answer is the run's."""
    for salience in (30, 40):
        rules = _STATIONARY.format(salience=30) + _GREEDY.format(salience=salience)
        shortcuts = _shortcuts(rules)
        given = [C("TPR", Z), C("STATIONARY"), C("TL", X)]
        assert shortcuts.absorbed(given, 100) is None
        assert shortcuts.absorbed([C("TPR", Z), C("STATIONARY"), C("RL", X, (0, 0, 0))], 100) == C("STATIONARY")
    lower = _shortcuts(_STATIONARY.format(salience=30) + _GREEDY.format(salience=29))
    assert lower.absorbed([C("TPR", Z), C("STATIONARY"), C("TL", X)], 100) == C("STATIONARY")


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "set.yaml"
    path.write_text(text)
    return path


@pytest.mark.parametrize("salience", [29, 30, 40])
def test_with_or_without_the_shortcut_a_rule_file_answers_as_its_run(tmp_path: Path, salience: int) -> None:
    """A rule file by path: trace off (shortcut where it may) and on (the run) give the same answer."""
    path = _write(tmp_path, _HEAD + _STATIONARY.format(salience=30) + _GREEDY.format(salience=salience))
    given = [C("TPR", Z), C("STATIONARY"), C("TL", X)]
    bare, full = simplify(given, path, trace=False), simplify(given, path)
    assert (bare.result, bare.remaining) == (full.result, full.remaining)
    if salience != 30:  # a tie goes by recency and rank: either may fire first
        assert full.result.code == ("STATIONARY" if salience < 30 else "UNRESOLVED")


_DIRECTIONS = [X, Y, Z, (1.0, 1.0, 0.0), (0.0, 0.6, 0.8), (-1.0, 0.0, 0.0)]
_POINTS = [(0.0, 0.0, 0.0), (0.0, 0.0, 7.0), (3.0, 0.0, 0.0), (2.0, -1.5, 3.0)]


@st.composite
def _constraint(draw: st.DrawFn) -> Constraint:
    code = draw(st.sampled_from(["FREE", "TPR", "TLR", "TL", "RL", "HEL", "FIX", "STATIONARY"]))
    source = draw(st.sampled_from([None, "a", "stationary"]))
    if code in ("FREE", "FIX", "STATIONARY"):
        return C(code, source=source)
    cv = draw(st.sampled_from(_DIRECTIONS))
    if code in ("TPR", "TL"):
        return C(code, cv, source=source)
    return C(code, cv, draw(st.sampled_from(_POINTS)), 1.5 if code == "HEL" else None, source)


@settings(max_examples=150)
@given(st.lists(_constraint(), min_size=0, max_size=7), st.sampled_from(["paper", "default"]))
def test_the_fast_path_equals_the_full_run(constraints: list[Constraint], rules: str) -> None:
    """Any constraints, either shipped set: the answer without a trace (shortcuts taken) is the full run's."""
    bare, full = simplify(constraints, rules, trace=False), simplify(constraints, rules)
    assert bare.result == full.result and bare.remaining == full.remaining and bare.given == full.given


def test_the_firing_cap_holds_with_or_without_the_shortcut() -> None:
    """Five constraints, one STATIONARY: four firings are allowed at a cap of 4, refused at 3, either way."""
    given = [C("TPR", Z), C("TPR", X), C("STATIONARY"), C("TL", Y), C("RL", Z, (0, 0, 0))]
    for trace in (False, True):
        assert simplify(given, max_firings=4, trace=trace).result == C("STATIONARY")
        with pytest.raises(RuleError, match="quiesce|fir"):
            simplify(given, max_firings=3, trace=trace)
