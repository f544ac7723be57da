"""Tests of kr.dof.twists: twist bases per code, intersection, classification, the exact reference."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.dof.constraints import Constraint
from kr.dof.twists import (
    FREE_BASIS,
    constraint_from_twists,
    exact_basis,
    exact_simplify,
    intersect,
    local_twists,
    twist_basis,
    world_twists,
)
from kr.errors import ConstraintError
from kr.geometry.tolerance import Tolerance
from kr.geometry.transforms import matrix_from_rpy

Z = (0.0, 0.0, 1.0)
X = (1.0, 0.0, 0.0)
EXAMPLES = {
    "FREE": Constraint("FREE"),
    "TPR": Constraint("TPR", (0, 1, 1)),
    "TLR": Constraint("TLR", (1, 2, 2), (5, -3, 7)),
    "TL": Constraint("TL", (3, 0, 4)),
    "RL": Constraint("RL", (0, 0, 1), (10, 20, 30)),
    "HEL": Constraint("HEL", (1, 1, 0), (1, -1, 4), 1.25),
    "FIX": Constraint("FIX"),
    "STATIONARY": Constraint("STATIONARY"),
    "TPRP": Constraint("TPRP", (0, 0, 2), (4, -1, 3)),
    "TPRL": Constraint("TPRL", (0, 1, 1), (2, 0, 5), roll=(1, 0, 0)),
    "RP": Constraint("RP", point=(-2, 7, 1)),
}
DIMENSIONS = {"FREE": 6, "TPR": 3, "TLR": 2, "TL": 1, "RL": 1, "HEL": 1, "FIX": 0, "STATIONARY": 0,
              "TPRP": 5, "TPRL": 4, "RP": 3}


def _velocity(twist: np.ndarray, point: np.ndarray) -> np.ndarray:
    """The velocity of the body point at ``point`` under ``twist``."""
    return twist[3:] + np.cross(twist[:3], point)


def _same_span(a: np.ndarray, b: np.ndarray) -> bool:
    if a.shape != b.shape:
        return False
    if a.shape[0] == 0:
        return True
    return bool(np.allclose(a.T @ a, b.T @ b, atol=1e-9))


@pytest.mark.parametrize("code", list(EXAMPLES))
def test_basis_dimension_and_orthonormal_rows(code: str) -> None:
    """Each code's basis has its DOF as rows, orthonormal."""
    basis = twist_basis(EXAMPLES[code])
    assert basis.shape == (DIMENSIONS[code], 6)
    assert np.allclose(basis @ basis.T, np.eye(DIMENSIONS[code]))


def test_rl_fixes_its_axis_and_tl_has_no_rotation() -> None:
    """RL leaves the points of its axis still; TL turns nothing; TPR's translations lie in its plane."""
    rl = EXAMPLES["RL"]
    (twist,) = twist_basis(rl)
    for s in (-3.0, 0.0, 8.0):
        assert np.allclose(_velocity(twist, np.asarray(rl.point) + s * np.asarray(rl.cv)), 0.0)
    assert not np.allclose(_velocity(twist, np.asarray(rl.point) + np.asarray(X)), 0.0)
    (translation,) = twist_basis(EXAMPLES["TL"])
    assert np.allclose(translation[:3], 0.0)
    tpr = twist_basis(EXAMPLES["TPR"])
    n = np.asarray(EXAMPLES["TPR"].cv)
    for row in tpr:
        assert abs(float(np.dot(row[3:], n))) < 1e-12
        assert np.linalg.norm(np.cross(row[:3], n)) < 1e-12


def test_helix_advances_pitch_per_turn_along_its_axis() -> None:
    """A HEL twist moves an axis point along the axis by pitch / (2 pi) per radian."""
    hel = EXAMPLES["HEL"]
    (twist,) = twist_basis(hel)
    rate = float(np.linalg.norm(twist[:3]))
    along = _velocity(twist, np.asarray(hel.point)) / rate
    assert np.allclose(along, hel.pitch / (2 * math.pi) * np.asarray(hel.cv))


@pytest.mark.parametrize("code", ["TPR", "TLR", "TL", "RL", "HEL"])
def test_basis_ignores_cv_sign_and_point_along_axis(code: str) -> None:
    """Flipping cv or sliding the point along the axis leaves the same subspace."""
    c = EXAMPLES[code]
    cv = tuple(-x for x in c.cv)
    point = None if c.point is None else tuple(p + 4.0 * a for p, a in zip(c.point, c.cv, strict=True))
    moved = Constraint(code, cv, point, c.pitch)
    assert _same_span(twist_basis(c), twist_basis(moved))


def test_no_basis_for_other_or_unresolved() -> None:
    """OTHER and UNRESOLVED carry no subspace."""
    with pytest.raises(ConstraintError, match="no twist basis"):
        twist_basis(Constraint("UNRESOLVED"))
    with pytest.raises(ConstraintError):
        twist_basis(Constraint("OTHER", dof=2))


@pytest.mark.parametrize("code", [c for c in EXAMPLES if c != "STATIONARY"])
def test_classification_round_trips(code: str) -> None:
    """constraint_from_twists(twist_basis(c)) is c again (FIX for no motion)."""
    c = EXAMPLES[code]
    assert constraint_from_twists(twist_basis(c)).same_as(c)


def test_unnamed_subspaces_are_other_with_their_dof() -> None:
    """Planar translation without rotation, or a turn about a line plus a crossed translation, are OTHER."""
    planar = FREE_BASIS[3:5]
    assert constraint_from_twists(planar) == Constraint("OTHER", dof=2)
    odd = np.array([[0, 0, 1, 0, 0, 0], [0, 0, 0, 1, 0, 0]], dtype=float)
    assert constraint_from_twists(odd).dof == 2
    assert constraint_from_twists(FREE_BASIS[:4]).code == "OTHER"


def test_intersect_free_and_empty() -> None:
    """Nothing to intersect allows everything; FREE is the identity; FIX absorbs."""
    assert intersect([]).shape == (0 + 6, 6)
    tpr = twist_basis(EXAMPLES["TPR"])
    assert _same_span(intersect([tpr, FREE_BASIS]), tpr)
    assert intersect([tpr, twist_basis(EXAMPLES["FIX"])]).shape == (0, 6)


def test_intersect_two_planes_about_a_far_point() -> None:
    """Two crossed planar contacts leave a translation, wherever the comparison is made."""
    bases = [twist_basis(Constraint("TPR", Z)), twist_basis(Constraint("TPR", X))]
    for about in (None, (500.0, -200.0, 40.0)):
        result = intersect(bases, about=about)
        assert constraint_from_twists(result).same_as(Constraint("TL", (0, 1, 0)))


_unit = st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 3).filter(lambda v: sum(x * x for x in v) > 0.05)
_point = st.tuples(*[st.integers(-20, 20).map(float)] * 3)


@st.composite
def _constraint(draw: st.DrawFn) -> Constraint:
    code = draw(st.sampled_from(["TPR", "TLR", "TL", "RL", "HEL", "FREE", "TPRP", "TPRL", "RP"]))
    if code == "FREE":
        return Constraint("FREE")
    # vectors from a small set so that parallel, perpendicular and coaxial cases occur
    cv = draw(st.sampled_from([X, (0.0, 1.0, 0.0), Z, (1.0, 1.0, 0.0), (1.0, 2.0, 2.0)]) | _unit)
    point = draw(st.sampled_from([(0.0, 0.0, 0.0), (0.0, 0.0, 5.0), (3.0, 0.0, 0.0)]) | _point)
    if code in ("TPR", "TL"):
        return Constraint(code, cv)
    if code == "RP":
        return Constraint(code, point=point)
    if code == "TPRL":
        other = draw(st.sampled_from([X, (0.0, 1.0, 0.0), Z]).filter(lambda v: np.linalg.norm(np.cross(v, cv)) > 0.1))
        return Constraint(code, cv, point, roll=tuple(np.cross(cv, other).tolist()))
    pitch = draw(st.sampled_from([1.5, -2.0])) if code == "HEL" else None
    return Constraint(code, cv, point, pitch)


def _moved(c: Constraint, R: np.ndarray, t: np.ndarray) -> Constraint:
    cv = None if c.cv is None else tuple((R @ np.asarray(c.cv)).tolist())
    point = None if c.point is None else tuple((R @ np.asarray(c.point) + t).tolist())
    roll = None if c.roll is None else tuple((R @ np.asarray(c.roll)).tolist())
    return Constraint(c.code, cv, point, c.pitch, c.source, c.dof, roll)


_FAR = 1.0e6
# translations up to 1e6, many of them far: a log-uniform size in each direction
_far_offset = st.tuples(*[st.sampled_from([-1.0, 1.0])] * 3, st.floats(0.0, 6.0)).map(
    lambda s: (s[0] * 10.0 ** s[3], s[1] * 10.0 ** s[3], s[2] * 10.0 ** s[3])
)
_offset = st.tuples(*[st.floats(-_FAR, _FAR)] * 3) | _far_offset


def _assert_moved_answer(constraints: list[Constraint], R: np.ndarray, shift: np.ndarray) -> None:
    before = exact_simplify(constraints)
    after = exact_simplify([_moved(c, R, shift) for c in constraints])
    assert after.code == before.code and after.dof == before.dof, (
        [str(c) for c in constraints], str(before), str(after)
    )
    if before.code != "OTHER":
        assert after.same_as(_moved(before, R, shift), _loose()), (str(_moved(before, R, shift)), str(after))


@settings(max_examples=150)
@given(st.lists(_constraint(), min_size=1, max_size=4), st.tuples(*[st.floats(-math.pi, math.pi)] * 3), _offset)
def test_exact_simplify_commutes_with_rigid_motions(constraints: list[Constraint], rpy: tuple, t: tuple) -> None:
    """Moving every constraint by one rigid motion, up to 1e6 away, moves the simplified
    constraint by it: the same code, the axis and point moved."""
    _assert_moved_answer(constraints, matrix_from_rpy(np.asarray(rpy)), np.asarray(t))


PIN_IN_HOLE_WITH_LID = [Constraint("TLR", Z, (0.0, 0.0, 0.0), source="pin-hole"), Constraint("TPR", Z, source="lid")]


@pytest.mark.parametrize("x", [0.0, 30.0, 3000.0, 1.0e6], ids=["origin", "30", "3000", "1e6"])
def test_pin_in_a_hole_with_a_lid_turns_wherever_it_is(x: float) -> None:
    """A pin in a hole with a lid on it only turns about the hole's axis, also at x = 3000
    or 1e6 (the plane's rotation used to be cut as rounding there, leaving FIX)."""
    moved = [_moved(c, np.eye(3), np.array([x, 0.0, 0.0])) for c in PIN_IN_HOLE_WITH_LID]
    assert exact_simplify(moved).same_as(Constraint("RL", Z, (x, 0.0, 0.0)))
    basis = exact_basis(moved)
    assert constraint_from_twists(basis, about=(x, 0.0, 0.0)).same_as(Constraint("RL", Z, (x, 0.0, 0.0)))


def test_offsets_are_seen_far_from_the_origin() -> None:
    """Two parallel fits 1e-3 apart leave only the translation, near the origin and 1e6 away."""
    offset = [Constraint("TLR", Z, (0.0, 0.0, 0.0)), Constraint("TLR", Z, (1e-3, 0.0, 0.0))]
    for x in (0.0, 1.0e6):
        moved = [_moved(c, np.eye(3), np.array([x, x, 0.0])) for c in offset]
        assert exact_simplify(moved).same_as(Constraint("TL", Z))


def test_far_subspaces_keep_their_dimension() -> None:
    """A world basis compared about a far point keeps every direction (a plane contact's turn included)."""
    tpr = twist_basis(Constraint("TPR", Z))
    for about in ((3000.0, 0.0, 0.0), (1.0e6, -1.0e6, 5.0)):
        local = local_twists(tpr, about, 1.0)
        assert local.shape == (3, 6) and np.allclose(local @ local.T, np.eye(3))
        assert _same_span(world_twists(local, about, 1.0), tpr)
        assert constraint_from_twists(tpr, about=about).same_as(Constraint("TPR", Z))


def _loose() -> Tolerance:
    """Comparison tolerance for results that went through rotations (rounding, not geometry)."""
    return Tolerance(linear=1e-5, angular=1e-5)


@settings(max_examples=60)
@given(st.lists(_constraint(), min_size=1, max_size=4), st.randoms(use_true_random=False))
def test_exact_simplify_ignores_order(constraints: list[Constraint], rnd) -> None:
    """The intersection does not depend on the order of the constraints."""
    shuffled = list(constraints)
    rnd.shuffle(shuffled)
    a, b = exact_simplify(constraints), exact_simplify(shuffled)
    assert a.same_as(b, _loose()) or (a.code == b.code == "OTHER" and a.dof == b.dof)


def test_exact_simplify_named_cases() -> None:
    """A few cases by hand: offset fits leave TL, STATIONARY wins, nothing is FREE."""
    offset = [Constraint("TLR", Z, (0, 0, 0)), Constraint("TLR", Z, (10, 0, 0))]
    assert exact_simplify(offset).same_as(Constraint("TL", Z))
    coaxial = [Constraint("TLR", Z, (0, 0, 0)), Constraint("TLR", (0, 0, -1), (0, 0, 9))]
    assert exact_simplify(coaxial).same_as(Constraint("TLR", Z, (0, 0, 0)))
    assert exact_simplify([Constraint("FREE"), Constraint("STATIONARY"), Constraint("TL", X)]).code == "STATIONARY"
    assert exact_simplify([]).code == "FREE"
    assert exact_simplify([Constraint("TL", X), Constraint("RL", X, (0, 0, 0))]).code == "FIX"
    thread = [Constraint("HEL", Z, (1, 1, 0), 1.5), Constraint("TLR", Z, (1, 1, 7))]
    assert exact_simplify(thread).same_as(Constraint("HEL", Z, (1, 1, 0), 1.5))


def _allows(basis: np.ndarray, twist: np.ndarray) -> bool:
    """Is ``twist`` in the span of the orthonormal ``basis``?"""
    t = np.asarray(twist, dtype=float)
    return bool(np.linalg.norm(t - basis.T @ (basis @ t)) <= 1e-9 * max(1.0, float(np.linalg.norm(t))))


def _turn(axis, point) -> np.ndarray:
    a = np.asarray(axis, dtype=float)
    return np.r_[a, np.cross(np.asarray(point, dtype=float), a)]


def _slide(direction) -> np.ndarray:
    return np.r_[np.zeros(3), np.asarray(direction, dtype=float)]


def test_a_point_contact_slides_in_its_plane_and_turns_about_the_sphere_centre() -> None:
    """TPRP (a ball on a table, centre 5 above it at (4, -1)): slides in the plane, turns
    about every axis through the centre (or any point of the normal line through it) and
    about the normal anywhere; never lifts, nor turns about an axis beside the centre."""
    basis = twist_basis(Constraint("TPRP", Z, (4.0, -1.0, 5.0)))
    centre = (4.0, -1.0, 5.0)
    for allowed in (_slide(X), _slide((0, 1, 0)), _turn(X, centre), _turn((0, 1, 0), centre), _turn(Z, (9, 9, 9)),
                    _turn((1, 2, 3), centre), _turn(X, (4.0, -1.0, 20.0))):
        assert _allows(basis, allowed)
    for forbidden in (_slide(Z), _turn(X, (4.0, 5.0, 5.0)), _turn((0, 1, 0), (0, 0, 5))):
        assert not _allows(basis, forbidden)


def test_a_line_contact_slides_turns_about_the_normal_and_rolls() -> None:
    """TPRL (a roller along x on a table, its axis 5 above y = 2): slides in the plane, turns
    about the normal, rolls about its own axis and about the contact line; does not tilt
    about y or lift, and does not turn about a line beside it."""
    basis = twist_basis(Constraint("TPRL", Z, (0.0, 2.0, 5.0), roll=X))
    for allowed in (_slide(X), _slide((0, 1, 0)), _turn(Z, (3, 3, 3)), _turn(X, (0, 2, 5)), _turn(X, (7, 2, 0))):
        assert _allows(basis, allowed)
    for forbidden in (_slide(Z), _turn((0, 1, 0), (0, 2, 0)), _turn(X, (0, 9, 0))):
        assert not _allows(basis, forbidden)


def test_a_seated_sphere_only_turns_about_its_centre() -> None:
    """RP: every turn about its centre, nothing else."""
    centre = (1.0, 2.0, 3.0)
    basis = twist_basis(Constraint("RP", point=centre))
    for axis in (X, (0, 1, 0), Z, (1, -1, 2)):
        assert _allows(basis, _turn(axis, centre))
    assert not _allows(basis, _slide(X)) and not _allows(basis, _turn(Z, (0, 0, 0)))


def test_a_line_contacts_point_may_move_along_the_line_and_the_normal_only() -> None:
    """The TPRL subspace is the same with its point moved along the roll line or the
    normal (onto the roller's axis), another when moved across the line in the plane."""
    line = Constraint("TPRL", Z, (0.0, 2.0, 0.0), roll=X)
    on_axis = Constraint("TPRL", (0, 0, -1), (8.0, 2.0, 5.0), roll=(-1, 0, 0))
    beside = Constraint("TPRL", Z, (0.0, 3.0, 0.0), roll=X)
    assert _same_span(twist_basis(line), twist_basis(on_axis)) and line.same_as(on_axis)
    assert not _same_span(twist_basis(line), twist_basis(beside)) and not line.same_as(beside)


@pytest.mark.parametrize(
    ("constraints", "expected"),
    [
        ([Constraint("TPRP", Z, (0, 0, 5)), Constraint("TPRP", Z, (10, 0, 5))], Constraint("TPRL", Z, (0, 0, 0), roll=X)),
        ([Constraint("TPRP", Z, (0, 0, 5)), Constraint("TPRP", Z, (10, 0, 5)), Constraint("TPRP", Z, (0, 7, 1))],
         Constraint("TPR", Z)),
        ([Constraint("TPRL", Z, (0, 0, 5), roll=X), Constraint("TPRL", Z, (0, 7, 5), roll=X)], Constraint("TPR", Z)),
        ([Constraint("RP", point=(0, 0, 5)), Constraint("TPR", X)], Constraint("RL", X, (0, 0, 5))),
        ([Constraint("RP", point=(0, 0, 5)), Constraint("RP", point=(0, 3, 5))], Constraint("RL", (0, 1, 0), (0, 0, 5))),
        ([Constraint("TPRL", Z, (0, 0, 5), roll=X), Constraint("RP", point=(0, 7, 5))], Constraint("RL", Z, (0, 7, 0))),
        ([Constraint("TPRP", Z, (0, 0, 5)), Constraint("RP", point=(0, 0, 9))], Constraint("RP", point=(0, 0, 9))),
        ([Constraint("TPRL", Z, (0, 0, 5), roll=X), Constraint("TLR", X, (0, 0, 5))], Constraint("TLR", X, (0, 0, 5))),
        ([Constraint("TPRL", Z, (0, 0, 5), roll=X), Constraint("TLR", X, (0, 3, 5))], Constraint("TL", X)),
    ],
    ids=["two points make a line", "three points a plane", "two lines a plane", "ball and plane",
         "two ball joints", "line and ball joint", "point under a ball joint", "roller on its axle",
         "roller on an axle beside it"],
)
def test_curved_contacts_meet_as_worked_by_hand(constraints: list[Constraint], expected: Constraint) -> None:
    """Hand-worked meets of curved contacts with each other and with the paper's codes."""
    assert exact_simplify(constraints).same_as(expected), str(exact_simplify(constraints))


def test_a_ball_beside_a_plane_contact_leaves_a_motion_no_code_names() -> None:
    """A ball on a table against a wall: slide along the wall and turn about a line, OTHER with 2 freedoms."""
    assert exact_simplify([Constraint("TPRP", Z, (0, 0, 5)), Constraint("TPR", X)]) == Constraint("OTHER", dof=2)


@settings(max_examples=60)
@given(_constraint(), st.integers(0, 2**32 - 1))
def test_readable_basis_is_one_basis_per_subspace(c: Constraint, seed: int) -> None:
    """Any basis of a subspace (the rows mixed by a random rotation) gives the same readable rows:
    orthonormal, spanning it, each row's first component beyond rounding positive."""
    from kr.dof.twists import readable_basis

    basis = twist_basis(c) if c.code != "FREE" else FREE_BASIS
    k = basis.shape[0]
    q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(k, k)))
    a, b = readable_basis(basis), readable_basis(q @ basis)
    assert np.allclose(a, b, atol=1e-8)
    assert np.allclose(a @ a.T, np.eye(k), atol=1e-9) and _same_span(a, basis)
    assert all(next(x for x in row if abs(x) > 1e-12) > 0 for row in a)


def test_readable_basis_of_a_plane_slides_along_the_axes() -> None:
    """A plane contact on z: its turn about z and its slides along x and y, as they read."""
    from kr.dof.twists import readable_basis

    assert readable_basis(twist_basis(Constraint("TPR", (0, 0, -1)))).tolist() == [
        [0.0, 0.0, 1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0, 1.0, 0.0]]
