"""Tests of kr.dof.rule_check: the generated cases, and checking a rule set against the exact reference."""

from __future__ import annotations

import numpy as np
import pytest

from kr.dof.constraints import Constraint
from kr.dof.rule_check import (
    CHECK_CODES,
    CURVED_CHECK_CODES,
    FAR,
    FLAT_CODES,
    RELATIONS,
    TABLE_CASES,
    check_rules,
    describe_relation,
    generate_cases,
)

C = Constraint
X, Y, Z = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)
PAIRS = len(FLAT_CODES) * (len(FLAT_CODES) + 1) // 2 * len(RELATIONS)
CURVED_PAIRS = (len(CHECK_CODES) * (len(CHECK_CODES) + 1) // 2 - len(FLAT_CODES) * (len(FLAT_CODES) + 1) // 2) \
    * len(RELATIONS)


def _reach(case: tuple[Constraint, ...]) -> float:
    """How far from the origin a case lies: its farthest axis point (0 for a case without one)."""
    return max((float(np.linalg.norm(c.point)) for c in case if c.point is not None), default=0.0)


def test_check_default_agrees_and_paper_does_not() -> None:
    """check_rules: default agrees with the exact reference; the paper's set is wrong on offset fits
    and stuck on TL and RL, each kind reported once with a smallest example."""
    assert check_rules("default", cases=300, seed=3).agrees
    paper = check_rules("paper", cases=300, seed=3)
    assert not paper.agrees and paper.rules == "paper" and paper.cases == 300
    offset = [d for d in paper.disagreements if d.rules_say.result.code == "TLR" and d.exact.code == "TL"]
    assert offset and len(offset[0].constraints) == 2
    assert describe_relation(*offset[0].constraints) == "parallel, offset"
    stuck = {tuple(sorted(c.code for c in d.rules_say.remaining)) for d in paper.disagreements if not d.rules_say.resolved}
    assert ("TL", "TPR") in stuck and ("RL", "RL") in stuck
    data = paper.to_json()
    assert set(data) == {"rules", "cases", "disagreements"}
    first = data["disagreements"][0]
    assert {"constraints", "rules_say", "exact"} <= set(first)


def test_the_tables_hold_every_pair_three_times() -> None:
    """TABLE_CASES counts the three tables of every pair of flat codes, then of every pair with a curved code."""
    assert TABLE_CASES == 3 * (PAIRS + CURVED_PAIRS) == 756 + 630


def test_the_flat_tables_come_first_and_the_curved_ones_within_a_default_check() -> None:
    """The first 756 cases combine only the flat codes (a check of a few hundred cases checks what
    it did before the curved codes came); every case of the next tables holds a curved code, and
    each curved code comes up within the 1000 cases `kr rules check` makes by default."""
    cases = generate_cases(1000, seed=0)
    assert all(c.code in FLAT_CODES for case in cases[: 3 * PAIRS] for c in case)
    assert all(any(c.code in CURVED_CHECK_CODES for c in case) for case in cases[3 * PAIRS :])
    assert {c.code for case in cases for c in case} == set(CHECK_CODES)


def test_default_agrees_on_the_far_table_and_random_far_cases() -> None:
    """The default set agrees with the exact reference past the tables, far cases and curved codes included."""
    result = check_rules("default", cases=TABLE_CASES + 400, seed=1)
    assert result.agrees, [d.to_json() for d in result.disagreements]


def test_a_canonical_point_far_away_is_no_disagreement() -> None:
    """A kept constraint and the exact reference's, a few rounding errors apart in direction
    1e5 from the origin, are the same motion near where they act (their canonical points,
    nearest the origin, lie farther apart than the tolerance)."""
    cases = generate_cases(6000, seed=2)
    result = check_rules("default", cases=6000, seed=2)
    assert len(cases) == 6000 and result.agrees, [d.to_json() for d in result.disagreements]


def test_the_exact_reference_agrees_with_itself() -> None:
    """Checking "exact" against itself finds nothing (the checker compares, it does not invent)."""
    assert check_rules("exact", cases=50).agrees


def test_generated_cases_are_reproducible_and_sized() -> None:
    """generate_cases(n, seed) gives n cases of 2-4 constraints, the same for the same seed."""
    a, b = generate_cases(800, 5), generate_cases(800, 5)
    assert len(a) == 800 and [[c.to_json() for c in case] for case in a] == [[c.to_json() for c in case] for case in b]
    assert all(2 <= len(case) <= 4 for case in a)
    assert generate_cases(0) == []
    with pytest.raises(ValueError, match="number of cases"):
        generate_cases(-1)
    assert len(generate_cases(3)) == 3
    assert [[c.to_json() for c in case] for case in generate_cases(600, 5)] == [
        [c.to_json() for c in case] for case in generate_cases(700, 5)[:600]
    ]


def test_generated_cases_go_far_from_the_origin() -> None:
    """A third of each table and every other random case lie 1e3 to 1e6 from the origin; the rest near it."""
    cases = generate_cases(TABLE_CASES + 400, seed=2)
    curved = 3 * PAIRS
    near = [_reach(case) for case in cases[: 2 * PAIRS] + cases[curved : curved + 2 * CURVED_PAIRS]]
    table = [_reach(case) for case in cases[2 * PAIRS : 3 * PAIRS] + cases[curved + 2 * CURVED_PAIRS : TABLE_CASES]
             if _reach(case) > 0.0]
    random = [_reach(case) for case in cases[TABLE_CASES:]]
    assert max(near) < 100.0
    assert table and min(table) > 900.0 and max(table) <= FAR + 100.0
    assert max(table) > 1e5
    assert any(len(case) == 4 for case in cases[TABLE_CASES:])
    far_random = [r for r in random[1::2] if r > 0.0]
    assert far_random and min(far_random) > 900.0 and all(r < 100.0 for r in random[0::2])


@pytest.mark.parametrize(
    ("a", "b", "expected"),
    [
        (C("TLR", Z, (0, 0, 0)), C("TLR", Z, (0, 0, 5)), "parallel, coaxial"),
        (C("TLR", Z, (0, 0, 0)), C("RL", Z, (3, 0, 0)), "parallel, offset"),
        (C("TLR", Z, (0, 0, 0)), C("RL", X, (0, 0, 4)), "perpendicular, intersecting"),
        (C("TLR", Z, (0, 0, 0)), C("RL", X, (0, 2, 4)), "perpendicular, skew"),
        (C("TLR", Z, (0, 0, 0)), C("RL", (1, 0, 1), (0, 0, 0)), "oblique, intersecting"),
        (C("TPR", Z), C("TL", Y), "perpendicular"),
        (C("FIX"), C("TL", Y), ""),
    ],
    ids=["coaxial", "offset", "intersecting", "skew", "oblique", "no-axes", "no-vector"],
)
def test_describe_relation(a: Constraint, b: Constraint, expected: str) -> None:
    """How two constraints sit, in the words of RELATIONS."""
    assert describe_relation(a, b) == expected
