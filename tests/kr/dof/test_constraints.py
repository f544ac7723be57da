"""Tests of kr.dof.constraints: validation, canonical form, comparison and JSON."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.dof.constraints import CODE_MEANINGS, CODES, NAMED_DOF, Constraint
from kr.errors import ConstraintError, KRError
from kr.geometry.tolerance import DEFAULT, Tolerance

X = (1.0, 0.0, 0.0)


def test_codes_start_with_the_papers_and_each_has_a_meaning() -> None:
    """CODES lists the paper's codes first, then HEL, the curved contacts, OTHER, UNRESOLVED, each with a meaning."""
    assert CODES[:7] == ("FREE", "TPR", "TLR", "TL", "RL", "FIX", "STATIONARY")
    assert CODES[7:] == ("HEL", "TPRP", "TPRL", "RP", "OTHER", "UNRESOLVED")
    assert all(CODE_MEANINGS[code] for code in CODES)
    assert set(NAMED_DOF) == set(CODES) - {"OTHER", "UNRESOLVED"}


@pytest.mark.parametrize("code", CODES)
def test_meanings_say_what_a_code_allows_not_what_made_it(code: str) -> None:
    """A meaning names no relation or declaration: an RL also comes from a plane and a
    round fit, a TL from two crossed planes, a STATIONARY from an attachment."""
    words = ("fit", "key", "contact", "thread", "against", "declared", "user", "(")
    meaning = CODE_MEANINGS[code].lower()
    assert not [w for w in words if w in meaning], meaning


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"code": "TPX"}, "expected a constraint code among"),
        ({"code": "TPR"}, "expected a constraint vector"),
        ({"code": "TL", "cv": (0, 0, 0)}, "non-zero constraint vector"),
        ({"code": "TL", "cv": (0, 1)}, "3 numbers"),
        ({"code": "TL", "cv": (0, float("nan"), 1)}, "finite"),
        ({"code": "TL", "cv": (0.0, float("nan"), 1.0)}, "finite"),
        ({"code": "TL", "cv": (float("inf"), 0.0, 1.0)}, "finite"),
        ({"code": "TLR", "cv": (0.0, 0.0, 1.0), "point": (0.0, -float("inf"), 1.0)}, "finite"),
        ({"code": "TL", "cv": (0.0, 0.0, 0.0)}, "non-zero constraint vector"),
        ({"code": "FIX", "cv": (0, 0, 1)}, "takes no constraint vector"),
        ({"code": "TLR", "cv": (0, 0, 1)}, "point on its axis"),
        ({"code": "TPR", "cv": (0, 0, 1), "point": (1, 2, 3)}, "takes no point"),
        ({"code": "HEL", "cv": (0, 0, 1), "point": (0, 0, 0)}, "expected a pitch"),
        ({"code": "HEL", "cv": (0, 0, 1), "point": (0, 0, 0), "pitch": 0.0}, "non-zero pitch"),
        ({"code": "RL", "cv": (0, 0, 1), "point": (0, 0, 0), "pitch": 1.0}, "only HEL takes a pitch"),
        ({"code": "OTHER"}, "expected dof"),
        ({"code": "OTHER", "dof": 7}, "expected dof"),
        ({"code": "TL", "cv": (1, 0, 0), "dof": 2}, "leaves 1 freedoms"),
        ({"code": "UNRESOLVED", "dof": 2}, "has no dof"),
        ({"code": "TPRP", "cv": (0, 0, 1)}, "point on its axis"),
        ({"code": "RP"}, "the point it turns about"),
        ({"code": "RP", "cv": (0, 0, 1), "point": (0, 0, 0)}, "takes no constraint vector"),
        ({"code": "TPRL", "cv": (0, 0, 1), "point": (0, 0, 0)}, "direction of the line it rolls about"),
        ({"code": "TPRL", "cv": (0, 0, 1), "point": (0, 0, 0), "roll": (1, 0, 1)}, "at right angles"),
        ({"code": "TPRL", "cv": (0, 0, 1), "point": (0, 0, 0), "roll": (0, 0, 0)}, "non-zero roll"),
        ({"code": "TPRP", "cv": (0, 0, 1), "point": (0, 0, 0), "roll": (1, 0, 0)}, "only TPRL takes a roll"),
    ],
    ids=lambda value: value if isinstance(value, str) else None,
)
def test_bad_constraints_are_refused_with_a_reason(kwargs: dict, match: str) -> None:
    """Each malformed constraint raises ConstraintError (a KRError and a ValueError) saying why."""
    with pytest.raises(ConstraintError, match=match) as info:
        Constraint(**kwargs)
    assert isinstance(info.value, KRError) and isinstance(info.value, ValueError)


def test_cv_is_normalised_and_dof_filled_in() -> None:
    """A constraint vector of any length is made unit; named codes get their dof."""
    c = Constraint("TLR", (0, 0, 5), (1, 2, 3))
    assert c.cv == (0.0, 0.0, 1.0)
    assert c.dof == 2
    assert Constraint("FREE").dof == 6 and Constraint("STATIONARY").dof == 0


@pytest.mark.parametrize(
    ("given_", "expected"),
    [
        (Constraint("TL", (0, -1, 0)), Constraint("TL", (0, 1, 0))),
        (Constraint("TPR", (0, -1, -1)), Constraint("TPR", (0, 1, 1))),
        (Constraint("RL", (0, 0, -1), (3, 4, 9)), Constraint("RL", (0, 0, 1), (3, 4, 0))),
        (Constraint("HEL", (-1, 0, 0), (7, 1, 2), 1.5), Constraint("HEL", (1, 0, 0), (0, 1, 2), 1.5)),
        (Constraint("TL", (1e-9, -1, 0)), Constraint("TL", (-1e-9, 1, 0))),
        (Constraint("FIX"), Constraint("FIX")),
        (Constraint("TPRP", (0, 0, -1), (3, 4, 9)), Constraint("TPRP", (0, 0, 1), (3, 4, 0))),
        (Constraint("TPRL", (0, 0, -1), (3, 4, 9), roll=(-1, 0, 0)), Constraint("TPRL", (0, 0, 1), (0, 4, 0), roll=X)),
        (Constraint("RP", point=(3, 4, 9)), Constraint("RP", point=(3, 4, 9))),
    ],
    ids=["tl-sign", "tpr-sign", "rl-foot", "hel-foot-pitch-kept", "sign-beyond-noise", "fix", "tprp-foot",
         "tprl-plane-foot", "rp-kept"],
)
def test_canonical_fixes_sign_and_foot_point(given_: Constraint, expected: Constraint) -> None:
    """canonical(): first non-zero cv component positive, point nearest the origin."""
    result = given_.canonical()
    assert result.code == expected.code
    assert result.roll == pytest.approx(expected.roll) if expected.roll else result.roll is None
    assert result.cv == pytest.approx(expected.cv) if expected.cv else result.cv is None
    assert result.point == pytest.approx(expected.point) if expected.point else result.point is None
    assert result.pitch == expected.pitch


def test_same_as_ignores_sign_and_position_along_the_axis() -> None:
    """same_as: cv up to sign, points anywhere on the axis; offsets, pitch and code count."""
    a = Constraint("TLR", (0, 0, 1), (1, 2, 0))
    assert a.same_as(Constraint("TLR", (0, 0, -1), (1, 2, 40)))
    assert not a.same_as(Constraint("TLR", (0, 0, 1), (1, 2.5, 0)))
    assert not a.same_as(Constraint("RL", (0, 0, 1), (1, 2, 0)))
    assert not a.same_as(Constraint("TLR", (0, 1, 0), (1, 2, 0)))
    assert Constraint("TPR", (0, 0, 1)).same_as(Constraint("TPR", (0, 0, -1)))
    h = Constraint("HEL", (0, 0, 1), (0, 0, 0), 1.5)
    assert h.same_as(Constraint("HEL", (0, 0, -1), (0, 0, 3), 1.5))
    assert not h.same_as(Constraint("HEL", (0, 0, 1), (0, 0, 0), -1.5))
    assert Constraint("OTHER", dof=2).same_as(Constraint("OTHER", dof=2))
    assert not Constraint("OTHER", dof=2).same_as(Constraint("OTHER", dof=3))


def test_same_as_for_the_curved_contacts() -> None:
    """TPRP: point anywhere on its normal line; TPRL: in the plane of its roll line and
    normal, roll up to sign; RP: the very point."""
    ball = Constraint("TPRP", (0, 0, 1), (1, 2, 5))
    assert ball.same_as(Constraint("TPRP", (0, 0, -1), (1, 2, 0)))
    assert not ball.same_as(Constraint("TPRP", (0, 0, 1), (1, 3, 5)))
    roller = Constraint("TPRL", (0, 0, 1), (0, 2, 5), roll=X)
    assert roller.same_as(Constraint("TPRL", (0, 0, 1), (9, 2, 0), roll=(-1, 0, 0)))
    assert not roller.same_as(Constraint("TPRL", (0, 0, 1), (0, 3, 5), roll=X))
    assert not roller.same_as(Constraint("TPRL", (0, 0, 1), (0, 2, 5), roll=(0, 1, 0)))
    seated = Constraint("RP", point=(1, 2, 3))
    assert seated.same_as(Constraint("RP", point=(1, 2, 3 + 1e-7)))
    assert not seated.same_as(Constraint("RP", point=(1, 2, 3.1)))


def test_a_roll_nearly_at_right_angles_is_made_exactly_so() -> None:
    """A roll off the right angle by less than the angular tolerance is straightened, unit."""
    c = Constraint("TPRL", (0, 0, 1), (0, 0, 0), roll=(2.0, 0.0, 1e-7))
    assert c.roll == pytest.approx(X) and c.roll[2] == 0.0 and c.dof == 4


def test_same_as_follows_the_tolerance() -> None:
    """An offset just inside the linear tolerance is the same axis; a looser tolerance widens it."""
    a = Constraint("RL", (0, 0, 1), (0, 0, 0))
    near = Constraint("RL", (0, 0, 1), (0.5e-6, 0, 0))
    far = Constraint("RL", (0, 0, 1), (1e-3, 0, 0))
    assert a.same_as(near)
    assert not a.same_as(far)
    assert a.same_as(far, Tolerance(linear=1e-2))


def test_to_json_and_back() -> None:
    """to_json gives code, cv, point (pitch for HEL, dof for OTHER); from_json reads it back."""
    assert Constraint("FIX").to_json() == {"code": "FIX", "cv": None, "point": None}
    hel = Constraint("HEL", (0, 0, 1), (1, 0, 0), -2.0, source="BOLT.shaft thread NUT.H1")
    data = hel.to_json()
    assert data == {"code": "HEL", "cv": [0.0, 0.0, 1.0], "point": [1.0, 0.0, 0.0], "pitch": -2.0}
    assert Constraint.from_json(data) == Constraint("HEL", (0, 0, 1), (1, 0, 0), -2.0)
    assert Constraint("OTHER", dof=4).to_json()["dof"] == 4
    assert Constraint.from_json(Constraint("OTHER", dof=4).to_json()).dof == 4
    with pytest.raises(ConstraintError, match="mapping with a code"):
        Constraint.from_json({"cv": [0, 0, 1]})
    roller = Constraint("TPRL", (0, 0, 1), (0, 2, 0), roll=X)
    assert roller.to_json() == {"code": "TPRL", "cv": [0.0, 0.0, 1.0], "point": [0.0, 2.0, 0.0], "roll": [1.0, 0.0, 0.0]}
    assert Constraint.from_json(roller.to_json()) == roller
    assert Constraint("RP", point=(1, 2, 3)).to_json() == {"code": "RP", "cv": None, "point": [1.0, 2.0, 3.0]}


def test_str_is_readable() -> None:
    """str() names the code and the vectors a newcomer needs."""
    assert str(Constraint("RL", (0, 0, 2), (1, 0, 0))) == "RL cv=(0, 0, 1) point=(1, 0, 0)"
    assert str(Constraint("TPRL", (0, 0, 1), (0, 2, 0), roll=X)) == "TPRL cv=(0, 0, 1) point=(0, 2, 0) roll=(1, 0, 0)"
    assert str(Constraint("RP", point=(1, 2, 3))) == "RP point=(1, 2, 3)"


_coord = st.floats(-100, 100, allow_nan=False)
_vec = st.tuples(_coord, _coord, _coord).filter(lambda v: math.sqrt(sum(x * x for x in v)) > 1e-3)
_axis_constraints = st.builds(
    Constraint,
    st.sampled_from(["TLR", "RL"]),
    _vec,
    st.tuples(_coord, _coord, _coord),
)


@settings(max_examples=60)
@given(_axis_constraints, st.floats(-50, 50))
def test_canonical_is_idempotent_and_the_same_constraint(c: Constraint, slide: float) -> None:
    """canonical() of any axis constraint is the same constraint, and canonical again is a no-op;
    sliding the point along the axis or flipping cv gives the same canonical form."""
    canon = c.canonical()
    assert canon.same_as(c) and c.same_as(canon)
    again = canon.canonical()
    assert again.cv == pytest.approx(canon.cv) and again.point == pytest.approx(canon.point, abs=1e-9)
    assert c.point is not None and c.cv is not None
    moved = Constraint(c.code, tuple(-x for x in c.cv), tuple(p + slide * a for p, a in zip(c.point, c.cv, strict=True)))
    other = moved.canonical()
    assert other.cv == pytest.approx(canon.cv, abs=1e-9)
    assert other.point == pytest.approx(canon.point, abs=1e-6)
    assert DEFAULT.linear > 0


_float = st.floats(-1e6, 1e6, allow_nan=False)
_floats = st.tuples(_float, _float, _float)


@settings(max_examples=100)
@given(_floats.filter(lambda v: math.sqrt(sum(x * x for x in v)) > 1e-3), _floats)
def test_tuples_of_floats_make_the_constraint_any_sequence_makes(cv: tuple, point: tuple) -> None:
    """The quick path for float tuples (every world constraint takes it) gives what a list or an
    array of the same numbers gives, stored as plain floats."""
    import numpy as np

    for code in ("TL", "TLR"):
        at = point if code == "TLR" else None
        quick = Constraint(code, cv, at)
        for other in (Constraint(code, list(cv), None if at is None else list(at)),
                      Constraint(code, np.asarray(cv), None if at is None else np.asarray(at))):
            assert quick == other
        assert all(type(x) is float for x in (*quick.cv, *(quick.point or ())))
