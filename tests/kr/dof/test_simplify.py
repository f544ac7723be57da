"""Tests of kr.dof.simplify: the paper's worked cases, default == exact, explanations."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.dof.constraints import Constraint
from kr.dof.rule_check import RELATIONS, describe_relation, generate_cases
from kr.dof.simplify import compiled_rules, simplify
from kr.dof.twists import exact_simplify
from kr.errors import ConstraintError
from kr.geometry.tolerance import DEFAULT, Tolerance
from rules import RuleError, RuleSetError, UnknownRuleSetError

X, Y, Z = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)
C = Constraint


def _same(a: Constraint, b: Constraint) -> bool:
    return a.same_as(b)


# -- the paper's worked cases (PAPER-NOTES 5) through the nine published rules -----------

FIGURES = [
    # Fig. 5: B2 on B1 (normal z) and against B3 at its right (normal x): B2 slides in/out (y)
    ("fig5-two-faces", [C("TPR", Z, source="B2 on B1"), C("TPR", X, source="B2 against B3")], C("TL", Y)),
    # Fig. 6: two against relations with perpendicular normals -> TL along their cross product
    ("fig6", [C("TPR", (0, 0, -1)), C("TPR", (0, 1, 0))], C("TL", X)),
    # Fig. 7: two against relations with parallel (opposite) normals -> TPR
    ("fig7", [C("TPR", Z), C("TPR", (0, 0, -1))], C("TPR", Z)),
    # Fig. 8: B1 fits B2 and B3, axes not parallel -> FIX
    ("fig8", [C("TLR", Z, (0, 0, 0)), C("TLR", X, (0, 0, 20))], C("FIX")),
    # Fig. 10: against with normal N plus a fit whose axis is parallel to N -> rotation only
    ("fig10", [C("TPR", Z), C("TLR", (0, 0, -1), (5, 5, 0))], C("RL", Z, (5, 5, 0))),
    # Fig. 11: against plus a fit whose axis lies in the plane -> TL along the axis
    ("fig11-in-plane", [C("TPR", Z), C("TLR", X, (0, 0, 3))], C("TL", X)),
    # Fig. 11: ... an oblique axis -> no motion
    ("fig11-oblique", [C("TPR", Z), C("TLR", (1, 0, 1), (0, 0, 3))], C("FIX")),
    ("stationary", [C("TPR", Z), C("STATIONARY"), C("FREE")], C("STATIONARY")),
    ("free", [C("FREE"), C("TLR", Z, (1, 1, 0))], C("TLR", Z, (1, 1, 0))),
]


@pytest.mark.parametrize(("name", "constraints", "expected"), FIGURES, ids=[f[0] for f in FIGURES])
def test_paper_rules_reproduce_the_worked_cases(name: str, constraints: list, expected: Constraint) -> None:
    """The nine published rules give the figures' answers; so do the default rules."""
    for rules in ("paper", "default"):
        answer = simplify(constraints, rules)
        assert answer.rules == rules
        assert _same(answer.result, expected), (rules, str(answer.result))


def test_fig5_with_b4_is_fix_by_default_and_unresolved_by_the_paper() -> None:
    """Fig. 5 with B4 behind: three crossed faces. The paper's rules make TL and then have no
    rule for TL with TPR; the default set finds FIX, as the figure says."""
    faces = [C("TPR", Z, source="B1"), C("TPR", X, source="B3"), C("TPR", Y, source="B4")]
    paper = simplify(faces, "paper")
    assert paper.result.code == "UNRESOLVED" and not paper.resolved
    assert sorted(c.code for c in paper.remaining) == ["TL", "TPR"]
    assert simplify(faces, "default").result.code == "FIX"


def test_paper_rules_take_offset_fits_for_coaxial() -> None:
    """Two parallel shafts on offset axes: the paper's rule 4 says TLR; really only TL is left."""
    fits = [C("TLR", Z, (0, 0, 0)), C("TLR", Z, (10, 0, 0))]
    assert simplify(fits, "paper").result.code == "TLR"
    assert _same(simplify(fits, "default").result, C("TL", Z))


# -- default == exact ---------------------------------------------------------------------

PAIRS = 8 * 9 // 2 * len(RELATIONS)
TABLE = generate_cases(PAIRS)  # every pair of codes in every relation, along the world axes
TURNED = generate_cases(2 * PAIRS)[PAIRS:]  # the same pairs, each in a random frame
FAR_AWAY = generate_cases(3 * PAIRS)[2 * PAIRS :]  # ... and in a random frame 1e3 to 1e6 away


def _table_id(case: tuple[Constraint, ...]) -> str:
    return f"{case[0].code}-{case[1].code}-{describe_relation(case[0], case[1]).replace(', ', '-') or 'any'}"


def _agrees_in_one_firing(case: tuple[Constraint, ...]) -> None:
    answer = simplify(case)
    exact = exact_simplify(case)
    assert answer.resolved and _same(answer.result, exact), ([str(c) for c in case], str(answer.result), str(exact))
    assert len(answer.trace) == 1


@pytest.mark.parametrize("case", TABLE, ids=[_table_id(c) for c in TABLE])
def test_default_agrees_with_exact_on_every_pair(case: tuple[Constraint, ...]) -> None:
    """Every pair of codes, with parallel, antiparallel, perpendicular and oblique vectors on
    coaxial, offset, intersecting and skew axes: the default set concludes the exact answer,
    in one firing (the rules for a pair exclude each other)."""
    _agrees_in_one_firing(case)


def test_default_agrees_with_exact_on_every_pair_in_random_frames() -> None:
    """The same table turned and moved to random frames (no help from axis-aligned numbers)."""
    for case in TURNED:
        _agrees_in_one_firing(case)


def test_default_agrees_with_exact_on_every_pair_far_from_the_origin() -> None:
    """The same table in random frames 1e3 to 1e6 from the origin (where a reference that
    mixes the scales of turns and shifts used to lose a plane's rotation)."""
    for case in FAR_AWAY:
        _agrees_in_one_firing(case)


def test_the_table_covers_every_relation() -> None:
    """The pair table holds coaxial, offset, intersecting and skew axes and all three vector relations."""
    seen = {describe_relation(a, b) for a, b in TABLE}
    assert seen == {describe_relation(a, b) for a, b in TURNED} == {describe_relation(a, b) for a, b in FAR_AWAY}
    for relation in ("parallel, coaxial", "parallel, offset", "perpendicular, intersecting",
                     "perpendicular, skew", "oblique, intersecting", "oblique, skew", "parallel",
                     "perpendicular", "oblique"):
        assert relation in seen


_DIRECTIONS = [X, Y, Z, (1.0, 1.0, 0.0), (0.0, 0.6, 0.8), (-1.0, 0.0, 0.0), (0.0, 0.0, -1.0)]
_POINTS = [(0.0, 0.0, 0.0), (0.0, 0.0, 7.0), (3.0, 0.0, 0.0), (0.0, 4.0, 0.0), (2.0, -1.5, 3.0)]
# small whole numbers: every relation occurs, none within rounding of a tolerance threshold
_small_int = st.integers(-2, 2).map(float)
_int_direction = st.tuples(_small_int, _small_int, _small_int).filter(lambda v: any(v))
_int_point = st.tuples(_small_int, _small_int, _small_int)


@st.composite
def _constraint(draw: st.DrawFn) -> Constraint:
    code = draw(st.sampled_from(["FREE", "TPR", "TPR", "TLR", "TLR", "TL", "RL", "RL", "HEL", "FIX", "STATIONARY"]))
    if code in ("FREE", "FIX", "STATIONARY"):
        return C(code)
    cv = draw(st.sampled_from(_DIRECTIONS) | _int_direction)
    if code in ("TPR", "TL"):
        return C(code, cv)
    point = draw(st.sampled_from(_POINTS) | _int_point)
    slide = draw(st.sampled_from([0.0, 5.0]))
    point = tuple(p + slide * c for p, c in zip(point, cv, strict=True))
    return C(code, cv, point, draw(st.sampled_from([1.5, -2.0])) if code == "HEL" else None)


@settings(max_examples=80)
@given(st.lists(_constraint(), min_size=0, max_size=5))
def test_default_equals_exact_on_random_lists(constraints: list[Constraint]) -> None:
    """Any number of constraints (triples and quadruples included), any order: default == exact."""
    answer = simplify(constraints)
    exact = exact_simplify(constraints)
    assert answer.resolved and _same(answer.result, exact), ([str(c) for c in constraints], str(answer.result), str(exact))


# -- the result, the trace, the explanation -----------------------------------------------


def test_empty_input_is_free_and_one_constraint_is_itself() -> None:
    """No constraints: FREE. One: that constraint, canonical, with no firing."""
    assert simplify([]).result == C("FREE")
    one = simplify([C("RL", (0, 0, -1), (1, 2, 3))])
    assert one.result.cv == pytest.approx(Z) and one.result.point == pytest.approx((1, 2, 0))
    assert one.trace == () and one.remaining == (one.result,)


def test_unresolved_keeps_what_is_left() -> None:
    """When the set cannot reduce to one, the result is UNRESOLVED and remaining holds the rest."""
    answer = simplify([C("TL", X), C("RL", Y, (0, 0, 0))], "paper")
    assert answer.result == C("UNRESOLVED")
    assert [c.code for c in answer.remaining] == ["TL", "RL"]
    assert answer.explain()[-1].startswith("no rule of 'paper' applies further: UNRESOLVED")


def test_explain_reads_as_if_then_with_codes_and_vectors() -> None:
    """explain() gives one IF/THEN line a firing, naming codes, vectors, sources and the rule."""
    answer = simplify([C("TPR", Z, source="B2.bottom against B1.top"), C("TPR", X, source="B2.right against B3.left")])
    (line,) = answer.explain()
    assert line.startswith("1. IF TPR cv=(")
    assert "TPR cv=(0, 0, 1) [B2.bottom against B1.top]" in line and "TPR cv=(1, 0, 0) [B2.right" in line
    assert "THEN TL cv=(0, 1, 0)" in line
    assert "tpr-tpr-crossed: TPR N1 & TPR N2, not parallel -> TL along N1 x N2" in line
    kept = simplify([C("TPR", Z, source="top"), C("TPR", (0, 0, -1), source="bottom")]).explain()
    assert "THEN keep TPR cv=(0, 0, 1) [" in kept[0] and ", drop TPR cv=(0, 0, 1) [" in kept[0]


def test_exact_answers_through_the_same_signature() -> None:
    """rules="exact" gives kr.dof.twists.exact_simplify's answer as a Simplification, no firings."""
    fits = [C("TLR", Z, (0, 0, 0)), C("TLR", Z, (10, 0, 0))]
    answer = simplify(fits, "exact")
    assert answer.rules == "exact" and answer.trace == () and answer.explain() == []
    assert answer.result == exact_simplify(fits) and answer.remaining == (answer.result,)
    assert simplify([], "exact").result == C("FREE")


def test_compiled_sets_are_cached_per_source_and_tolerance() -> None:
    """Loading happens once per (source, tolerance)."""
    assert compiled_rules("default") is compiled_rules("default", DEFAULT)
    loose = Tolerance(linear=1e-3, angular=1e-3)
    assert compiled_rules("default", loose) is not compiled_rules("default")
    assert compiled_rules("default", loose) is compiled_rules("default", Tolerance(linear=1e-3, angular=1e-3))


def test_tolerance_reaches_the_rules() -> None:
    """An offset below a loose linear tolerance counts as coaxial, above a strict one as offset."""
    fits = [C("TLR", Z, (0, 0, 0)), C("TLR", Z, (1e-4, 0, 0))]
    assert simplify(fits).result.code == "TL"
    assert simplify(fits, tol=Tolerance(linear=1e-3)).result.code == "TLR"


# -- rule files ---------------------------------------------------------------------------


def _write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "mine.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_a_rule_file_by_path(tmp_path: Path) -> None:
    """A rule file given by path runs; a set extending default can override a rule."""
    path = _write(tmp_path, "name: mine\ndescription: default, taking offset fits as the paper does\n"
                  "extends: default\nreplace:\n  - name: tlr-tlr-offset\n    description: as paper rule 4\n"
                  "    when:\n      - constraint: {body: '?b', code: TLR, cv: '?a1'}\n"
                  "      - constraint: {body: '?b', code: TLR, cv: '?a2', point: '?p2'}\n        as: ?f2\n"
                  "      - test: parallel(?a1, ?a2)\n    then:\n      - retract: '?f2'\n")
    fits = [C("TLR", Z, (0, 0, 0)), C("TLR", Z, (10, 0, 0))]
    answer = simplify(fits, path)
    assert answer.rules == "mine" and answer.result.code == "TLR"
    assert simplify(fits, str(path)).result.code == "TLR"


def test_a_broken_rule_file_names_file_line_and_column(tmp_path: Path) -> None:
    """A rule calling an unknown function is refused with FILE:LINE:COL."""
    path = _write(tmp_path, "name: broken\ndescription: x\nfacts:\n  constraint: [body, code, cv, point, pitch, source]\n"
                  "rules:\n  - name: r\n    description: x\n    when:\n      - constraint: {body: '?b', cv: '?a'}\n"
                  "      - test: wobbly(?a)\n    then:\n      - assert: {constraint: {body: '?b', code: FIX}}\n")
    with pytest.raises(RuleSetError, match=rf"{path.name}:10:15: .*unknown function 'wobbly'"):
        simplify([C("FIX")], path)
    with pytest.raises(UnknownRuleSetError, match="shipped rule set"):
        simplify([], "no-such-set")


def test_a_set_with_other_constraint_fields_is_refused(tmp_path: Path) -> None:
    """The constraint fact must have the fields the knowledge base fills in."""
    path = _write(tmp_path, "name: odd\ndescription: x\nfacts:\n  constraint: [body, code]\nrules:\n"
                  "  - name: r\n    description: x\n    when:\n      - constraint: {body: '?b', code: FIX}\n"
                  "    then:\n      - assert: {constraint: {body: '?b', code: FIX}}\n")
    with pytest.raises(RuleSetError,
                       match=r"expected facts: constraint: \[body, code, cv, point, pitch, source, roll\] \(or without roll\)"):
        simplify([], path)


ROLLER = C("TPRL", Z, (0.0, 2.0, 5.0), roll=X, source="roller")
BALL = C("TPRP", Z, (4.0, 0.0, 5.0), source="ball")


def test_a_set_without_roll_keeps_the_roll_of_what_it_leaves_alone() -> None:
    """The paper's set declares the six fields of old: a line contact it never touches comes
    back as given (roll and all), and one it cannot pair leaves the answer UNRESOLVED."""
    assert not compiled_rules("paper").rolls and compiled_rules("default").rolls
    alone = simplify([ROLLER, C("FREE")], "paper")
    assert alone.result.same_as(ROLLER) and alone.result.roll == X
    stuck = simplify([ROLLER, C("TPR", X)], "paper")
    assert stuck.result.code == "UNRESOLVED" and {c.code for c in stuck.remaining} == {"TPRL", "TPR"}


def test_default_rules_reduce_curved_contacts_they_can_name() -> None:
    """A ball joint and a plane leave the turn about the plane's normal through the centre; two
    points on one table leave a line contact: rules fire, nothing is deferred."""
    said = simplify([C("RP", point=(0, 0, 5)), C("TPR", X)])
    assert said.result.same_as(C("RL", X, (0, 0, 5))) and not said.deferred
    assert [f.rule for f in said.trace] == ["tpr-rp"]
    two = simplify([BALL, C("TPRP", Z, (4.0, 9.0, 5.0))])
    assert two.result.same_as(C("TPRL", Z, (4.0, 0.0, 5.0), roll=Y)) and not two.deferred


def test_a_meet_no_code_names_goes_to_the_exact_reference() -> None:
    """A ball on a table beside a wall: no code names what is left, so the set's last rule hands
    the body to the exact reference (OTHER, 2 freedoms), the firing kept and explained."""
    said = simplify([BALL, C("TPR", X, source="wall")])
    assert said.deferred and said.resolved
    assert said.result == exact_simplify([BALL, C("TPR", X)]) == C("OTHER", dof=2)
    assert [f.rule for f in said.trace] == ["exact-fallback"]
    lines = said.explain()
    assert "THEN ask the exact reference" in lines[0]
    assert lines[-1] == "no code names what is left: the exact reference answers OTHER dof=2"
    assert simplify([BALL, C("TPR", X)], trace=False).result == C("OTHER", dof=2)


@settings(max_examples=80, deadline=None)
@given(st.permutations([BALL, ROLLER, C("TPR", X), C("RP", point=(4.0, 0.0, 5.0))]), st.integers(2, 4))
def test_default_with_curved_contacts_is_exact_in_any_order(constraints: list[Constraint], count: int) -> None:
    """Whatever the order and however many, the default set (rules, then the exact reference
    for what they cannot name) answers as the exact reference does."""
    case = constraints[:count]
    said = simplify(case)
    exact = exact_simplify(case)
    assert said.resolved and (said.result.same_as(exact) or (exact.code == "OTHER" and said.result == exact))


def test_a_set_that_concludes_no_constraint_is_an_error(tmp_path: Path) -> None:
    """A rule asserting an unknown code is reported with the set's name."""
    path = _write(tmp_path, "name: wrong\ndescription: x\nfacts:\n  constraint: [body, code, cv, point, pitch, source]\n"
                  "rules:\n  - name: r\n    description: x\n    when:\n      - constraint: {body: '?b', code: TPR}\n        as: ?f\n"
                  "    then:\n      - retract: '?f'\n      - assert: {constraint: {body: '?b', code: WOBBLE}}\n")
    with pytest.raises(ConstraintError, match="rule set 'wrong' left a fact that is no constraint"):
        simplify([C("TPR", Z)], path)


@pytest.mark.parametrize("code", ["[1, 2]", "7"], ids=["list", "number"])
def test_a_set_that_concludes_a_code_that_is_no_name_is_an_error(tmp_path: Path, code: str) -> None:
    """A rule asserting a list or a number as the code is reported like an unknown code."""
    path = _write(tmp_path, "name: wrong\ndescription: x\nfacts:\n  constraint: [body, code, cv, point, pitch, source]\n"
                  "rules:\n  - name: r\n    description: x\n    when:\n      - constraint: {body: '?b', code: TPR}\n        as: ?f\n"
                  f"    then:\n      - retract: '?f'\n      - assert: {{constraint: {{body: '?b', code: {code}}}}}\n")
    with pytest.raises(ConstraintError, match="rule set 'wrong' left a fact that is no constraint.*expected a constraint code"):
        simplify([C("TPR", Z)], path)


def test_a_runaway_set_hits_the_cap(tmp_path: Path) -> None:
    """A set that never quiesces stops at the firing cap with a RuleError."""
    path = _write(tmp_path, "name: loop\ndescription: x\nfacts:\n  constraint: [body, code, cv, point, pitch, source]\n"
                  "rules:\n  - name: again\n    description: x\n    when:\n      - constraint: {body: '?b', code: FIX}\n        as: ?f\n"
                  "    then:\n      - retract: '?f'\n      - assert: {constraint: {body: '?b', code: FIX}}\n")
    with pytest.raises(RuleError, match="quiesce"):
        simplify([C("FIX")], path, max_firings=50)


def test_without_the_trace_the_answer_is_the_same():
    """trace=False keeps no firings and changes nothing else."""
    given = [Constraint("TPR", (0, 0, 1)), Constraint("TPR", (1, 0, 0)), Constraint("TLR", (0, 1, 0), (0, 0, 5))]
    full, bare = simplify(given), simplify(given, trace=False)
    assert bare.result == full.result and bare.remaining == full.remaining
    assert full.trace and not bare.trace
