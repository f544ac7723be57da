"""Tests of kr.motion.feasibility: finite motions against constraints, decided in twist space, and the split."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from kr.dof.constraints import Constraint
from kr.dof.twists import exact_simplify, twist_basis
from kr.errors import ConstraintError
from kr.geometry.features import Feature, block_features, feature_frame, place
from kr.geometry.relation_check import check_fit
from kr.geometry.tolerance import DEFAULT
from kr.geometry.transforms import (
    axis_angle_from_matrix,
    transform_from,
    transform_from_axis_angle_point,
    transform_from_xyz_rpy,
)
from kr.motion.establish import against_motion, insert_motion, loop_error
from kr.motion.feasibility import (
    is_feasible,
    is_path_feasible,
    split_motion,
    split_path,
    transform_from_twist,
    twist_from_transform,
    twist_residual,
)

Z = (0.0, 0.0, 1.0)
X = (1.0, 0.0, 0.0)


def rot(axis, angle, point=(0, 0, 0), slide=(0, 0, 0)):
    return transform_from_axis_angle_point(axis, angle, point, slide)


def shift(*t):
    return transform_from(np.eye(3), t)


def same(a, b, atol=1e-9):
    return np.allclose(a, b, atol=atol, rtol=0.0)


class TestLogExp:
    """twist_from_transform and transform_from_twist are inverse."""

    def test_pure_translation(self):
        """A translation's twist has no rotation."""
        assert twist_from_transform(shift(1, 2, 3)).tolist() == [0, 0, 0, 1, 2, 3]
        assert same(transform_from_twist([0, 0, 0, 1, 2, 3]), shift(1, 2, 3))

    def test_screw(self):
        """A screw's twist is (angle * axis, point x (angle * axis) + slide)."""
        M = rot(Z, 1.0, (2, 0, 0), (0, 0, 3))
        assert same(twist_from_transform(M), [0, 0, 1, 0, -2, 3])
        assert same(transform_from_twist(twist_from_transform(M)), M)

    @settings(max_examples=50)
    @given(st.lists(st.floats(-1, 1), min_size=3, max_size=3), st.floats(0.01, 3.1),
           st.lists(st.floats(-50, 50), min_size=6, max_size=6))
    def test_round_trip(self, axis, angle, rest):
        """exp(log M) = M, and log exp xi = xi for rotations under half a turn."""
        assume(np.linalg.norm(axis) > 0.1)
        a = np.asarray(axis) / np.linalg.norm(axis)
        M = rot(a, angle, rest[:3], rest[3:])
        assert same(transform_from_twist(twist_from_transform(M)), M, 1e-8)
        xi = np.r_[angle * a, rest[3:]]
        assert same(twist_from_transform(transform_from_twist(xi)), xi, 1e-7)


class TestFeasible:
    """is_feasible, code by code."""

    @pytest.mark.parametrize(
        "c, M, expected",
        [
            (Constraint("FREE"), rot((1, 2, 3), 2.0, (4, 5, 6), (7, 8, 9)), True),
            (Constraint("FIX"), np.eye(4), True),
            (Constraint("FIX"), shift(0, 0, 1e-3), False),
            (Constraint("STATIONARY"), rot(Z, 0.1), False),
            (Constraint("TL", X), shift(-7, 0, 0), True),
            (Constraint("TL", X), shift(7, 0.01, 0), False),
            (Constraint("TL", X), rot(X, 0.2), False),
            (Constraint("TPR", Z), rot(Z, 2.0, (30, -4, 0), (5, 6, 0)), True),
            (Constraint("TPR", Z), shift(1, 1, 0.01), False),
            (Constraint("TPR", Z), rot(X, 0.3), False),
            (Constraint("TLR", Z, (5, 0, 0)), rot(Z, 2.5, (5, 0, 7), (0, 0, -3)), True),
            (Constraint("TLR", Z, (5, 0, 0)), shift(0, 0, 12), True),
            (Constraint("TLR", Z, (5, 0, 0)), shift(1, 0, 0), False),
            (Constraint("RL", Z, (5, 0, 0)), rot(Z, -3.0, (5, 0, 100)), True),
            (Constraint("RL", Z, (5, 0, 0)), rot(Z, 1.0, (5, 0, 0), (0, 0, 1)), False),
            (Constraint("HEL", Z, (0, 0, 0), 2.0), rot(Z, np.pi / 2, (0, 0, 0), (0, 0, 0.5)), True),
            (Constraint("HEL", Z, (0, 0, 0), 2.0), rot(Z, np.pi / 2, (0, 0, 0), (0, 0, -0.5)), False),
            (Constraint("HEL", Z, (0, 0, 0), 2.0), rot(Z, np.pi / 2), False),
            (Constraint("HEL", Z, (0, 0, 0), -2.0), rot(Z, -np.pi / 2, (0, 0, 0), (0, 0, 0.5)), True),
        ],
        ids=["free", "fix-identity", "fix-moved", "stationary", "tl-along", "tl-off", "tl-turn", "tpr-planar",
             "tpr-lift", "tpr-tilt", "tlr-screw", "tlr-slide", "tlr-sideways", "rl-turn", "rl-slide",
             "hel-quarter", "hel-wrong-way", "hel-no-advance", "hel-left-hand"],
    )
    def test_codes(self, c, M, expected):
        """Each code allows exactly its motions."""
        assert is_feasible(M, c) is expected

    @pytest.mark.parametrize("code", ["RL", "TLR"])
    def test_offset_parallel_axis_is_another_motion(self, code):
        """A rotation about a parallel but offset axis is not the constraint's rotation."""
        c = Constraint(code, Z, (5, 0, 0))
        assert is_feasible(rot(Z, 0.5, (5, 0, 0)), c)
        assert not is_feasible(rot(Z, 0.5, (5.01, 0, 0)), c)
        assert not is_feasible(rot(Z, 0.5, (0, 0, 0)), c)

    def test_tpr_allows_any_parallel_axis(self):
        """Plane against plane turns about any axis along the normal (it may also slide)."""
        assert is_feasible(rot(Z, 0.5, (500, -20, 3)), Constraint("TPR", Z))

    def test_thread_many_turns(self):
        """A thread screws in through several turns: the principal logarithm is corrected by whole turns."""
        c = Constraint("HEL", (0, 1, 0), (3, 0, 3), 1.5)
        for turns in (0.75, 1.0, 2.4, 7.0, -3.3):
            M = rot((0, 1, 0), 2 * math.pi * turns, (3, 0, 3), (0, 1.5 * turns, 0))
            assert is_feasible(M, c), turns
        assert is_feasible(shift(0, 3.0, 0), c)  # two whole turns look like a pure translation
        assert not is_feasible(shift(0, 0.75, 0), c)

    def test_tolerance_scale(self):
        """Within the tolerance a tilted axis passes; well beyond, it does not."""
        c = Constraint("RL", Z, (0, 0, 0))
        assert is_feasible(rot((0, 1e-7, 1), 1.0), c)
        assert not is_feasible(rot((0, 1e-3, 1), 1.0), c)
        angle, dist = twist_residual(rot(Z, 1.0, (0.5, 0, 0)), c)
        assert angle == pytest.approx(0.0, abs=1e-12) and dist == pytest.approx(0.5)

    def test_basis_instead_of_constraint(self):
        """A twist basis (as kr.dof.twists.intersect gives it) may stand for a constraint."""
        basis = twist_basis(Constraint("TL", X))
        assert is_feasible(shift(4, 0, 0), basis)
        assert not is_feasible(shift(0, 4, 0), basis)

    def test_other_has_no_space(self):
        """OTHER names no subspace, so it cannot be checked."""
        with pytest.raises(ConstraintError, match="no twist basis"):
            is_feasible(np.eye(4), Constraint("OTHER", dof=2))


class TestSplit:
    """split_motion: what the body does alone, what is left (paper 8.2)."""

    def test_translation_component_along_line(self):
        """TL: the component along CV is done alone, the rest is left."""
        part, rest = split_motion(shift(3, 4, 5), Constraint("TL", X))
        assert same(part, shift(3, 0, 0)) and same(rest, shift(0, 4, 5))

    def test_translation_in_plane(self):
        """TPR: the part in the plane is done alone."""
        part, rest = split_motion(shift(3, 4, 5), Constraint("TPR", Z))
        assert same(part, shift(3, 4, 0)) and same(rest, shift(0, 0, 5))

    def test_rotation_about_allowed_axis_done_whole(self):
        """A pure rotation about an allowed axis is fully done alone."""
        M = rot(Z, 2.0, (5, 0, 0))
        part, rest = split_motion(M, Constraint("RL", Z, (5, 0, 0)))
        assert same(part, M) and same(rest, np.eye(4))

    def test_rotation_done_slide_left(self):
        """RL: the rotation is done alone, the slide along the axis is left."""
        M = rot(Z, 1.0, (5, 0, 0), (0, 0, 2))
        part, rest = split_motion(M, Constraint("RL", Z, (5, 0, 0)))
        assert same(part, rot(Z, 1.0, (5, 0, 0))) and same(rest, shift(0, 0, 2))

    def test_offset_rotation_not_done(self):
        """RL: a rotation about an offset axis is not the body's to do: nothing is spent."""
        M = rot(Z, 1.0, (6, 0, 0))
        part, rest = split_motion(M, Constraint("RL", Z, (5, 0, 0)))
        assert same(part, np.eye(4)) and same(rest, M)

    def test_tpr_rotation_then_lift(self):
        """TPR: turning about a vertical axis is done; lifting off the plane is left."""
        M = rot(Z, 1.0, (3, 3, 0), (0, 0, 2))
        part, rest = split_motion(M, Constraint("TPR", Z))
        assert same(part, rot(Z, 1.0, (3, 3, 0))) and same(rest, shift(0, 0, 2))

    def test_forbidden_rotation_translation_at_reference_point(self):
        """TL: when the turn is not allowed, the reference point's displacement along CV is done."""
        centre = np.array([10.0, 0.0, 0.0])
        M = rot(Z, 0.5, centre, (4, 1, 0))
        part, rest = split_motion(M, Constraint("TL", X), about=centre)
        assert same(part, shift(4, 0, 0))
        assert same(rest @ part, M)

    def test_fix_does_nothing(self):
        """FIX and STATIONARY do nothing alone."""
        M = rot((1, 1, 0), 0.3, (1, 2, 3), (4, 5, 6))
        for c in (Constraint("FIX"), Constraint("STATIONARY")):
            part, rest = split_motion(M, c)
            assert same(part, np.eye(4)) and same(rest, M)

    def test_thread_all_or_nothing(self):
        """HEL: a screw on the thread is done; anything else is left whole."""
        c = Constraint("HEL", Z, (0, 0, 0), 2.0)
        on = rot(Z, np.pi, (0, 0, 0), (0, 0, 1.0))
        assert same(split_motion(on, c)[1], np.eye(4))
        off = rot(Z, np.pi, (0, 0, 0), (0, 0, 1.5))
        part, rest = split_motion(off, c)
        assert is_feasible(part, c) and same(rest @ part, off)


def unit_vectors():
    return st.lists(st.floats(-1, 1), min_size=3, max_size=3).filter(
        lambda v: np.linalg.norm(v) > 0.2).map(lambda v: tuple(np.asarray(v) / np.linalg.norm(v)))


points = st.lists(st.floats(-40, 40), min_size=3, max_size=3).map(tuple)


@st.composite
def constraints(draw):
    """A constraint of any code with a twist basis, in a random world placement."""
    code = draw(st.sampled_from(["FREE", "TPR", "TLR", "TL", "RL", "HEL", "FIX", "STATIONARY"]))
    cv = draw(unit_vectors()) if code in ("TPR", "TLR", "TL", "RL", "HEL") else None
    point = draw(points) if code in ("TLR", "RL", "HEL") else None
    pitch = draw(st.floats(0.5, 5.0) | st.floats(-5.0, -0.5)) if code == "HEL" else None
    return Constraint(code, cv, point, pitch)


def local_to_world(xi_local, about):
    w = xi_local[:3]
    return np.r_[w, xi_local[3:] - np.cross(w, about)]


def world_to_local(xi, about):
    w = xi[:3]
    return np.r_[w, xi[3:] + np.cross(w, about)]


def allowed_local(c):
    about = np.asarray(c.point if c.point is not None else (0, 0, 0), dtype=float)
    basis = twist_basis(c)
    local = np.array([world_to_local(b, about) for b in basis]).reshape(-1, 6)
    if local.shape[0]:
        local = np.linalg.svd(local, full_matrices=False)[2][: local.shape[0]]
    return about, local


coefficients = st.lists(st.floats(-12, 12), min_size=6, max_size=6)


@settings(max_examples=80)
@given(constraints(), coefficients)
def test_allowed_motions_are_feasible(c, coef):
    """exp of any allowed twist (several turns included) is feasible, and its split is all part."""
    about, local = allowed_local(c)
    xi = local_to_world(np.asarray(coef[: local.shape[0]]) @ local, about) if local.shape[0] else np.zeros(6)
    M = transform_from_twist(xi)
    assert is_feasible(M, c)
    part, rest = split_motion(M, c)
    assert same(rest, np.eye(4), 1e-9)
    assert same(part, M, 1e-9)


@settings(max_examples=80)
@given(constraints(), coefficients, st.lists(st.floats(-1, 1), min_size=6, max_size=6), st.floats(0.05, 2.0))
def test_forbidden_motions_are_not(c, coef, noise, size):
    """A twist with a part outside the allowed ones (and off whole thread turns) is not feasible."""
    assume(c.code != "FREE")
    about, local = allowed_local(c)
    extra = [local]
    if c.code == "HEL":
        extra.append(np.r_[np.asarray(c.cv), np.zeros(3)][None, :])  # whole turns about the axis
    span = np.vstack(extra)
    off = np.asarray(noise)
    if span.shape[0]:
        q = np.linalg.svd(span, full_matrices=False)[2][: span.shape[0]]
        off = off - q.T @ (q @ off)
    assume(np.linalg.norm(off) > 0.1)
    off = size * off / np.linalg.norm(off)
    inside = np.asarray(coef[: local.shape[0]]) @ local if local.shape[0] else np.zeros(6)
    xi_local = inside * 0.3 + off
    assume(np.linalg.norm(xi_local[:3]) < 3.0)  # principal logarithm: no whole turns
    M = transform_from_twist(local_to_world(xi_local, about))
    assert not is_feasible(M, c)


@settings(max_examples=60)
@given(constraints(), unit_vectors(), st.floats(-3.0, 3.0), points, points, points)
def test_split_properties(c, axis, angle, point, slide, about):
    """part is always feasible; rest @ part is M; nothing forbidden is spent."""
    M = rot(axis, angle, point, slide)
    part, rest = split_motion(M, c, about=about)
    assert is_feasible(part, c, about=about)
    assert same(rest @ part, M, 1e-9)
    if is_feasible(M, c, about=about):
        assert same(rest, np.eye(4))
    # the body never does more turning than asked
    assert axis_angle_from_matrix(part[:3, :3])[1] <= abs(angle) + 1e-9


def test_default_tolerance_used():
    """The default tolerance is the project's."""
    assert is_feasible(shift(0, 0, DEFAULT.linear / 2), Constraint("FIX"))
    assert not is_feasible(shift(0, 0, DEFAULT.linear * 2), Constraint("FIX"))


class TestPaperFigures:
    """The establishing motions of kr.motion.establish checked against the constraints they meet (Fig. 10, 11)."""

    def test_fig11_fit_in_the_plane_leaves_translation_along_the_axis(self):
        """Fig. 11: a peg on the table in a side hole slides deeper along the axis, but cannot rise."""
        table = block_features("B1", [60, 60, 10])["top"]
        hole = Feature("B3", "H", "hole", feature_frame([-5, 0, -8], [-1, 0, 0]), radius=2.0, depth=6.0)
        peg = Feature("P", "S", "shaft", feature_frame([5, 0, -1], [1, 0, 0]), radius=2.0, length=10.0)
        b3_pose = transform_from_xyz_rpy([30, 0, 15])
        peg_pose = transform_from_xyz_rpy([23, 0, 8])  # tip 3 into the hole; it rests on the table (TPR)
        h, s = place(hole, b3_pose), place(peg, peg_pose)
        assert check_fit(s, h) == []
        dof = exact_simplify([Constraint("TPR", tuple(place(table, np.eye(4)).axis)),
                              Constraint("TLR", tuple(h.axis), tuple(h.origin))])
        assert dof.code == "TL" and abs(dof.cv[0]) == pytest.approx(1.0)
        deeper = insert_motion(s, h)  # to the hole's depth, 6
        assert same(deeper, shift(3, 0, 0))
        assert is_feasible(deeper, dof)
        part, rest = split_motion(shift(1, 0, 3), dof)
        assert same(part, shift(1, 0, 0)) and same(rest, shift(0, 0, 3))

    def test_fig10_fit_along_the_normal_leaves_rotation_only(self):
        """Fig. 10: a flanged peg seated in a hole turns about the hole's axis and nothing else."""
        top = place(block_features("B3", [40, 40, 20])["top"], np.eye(4))
        hole = place(Feature("B3", "H", "hole", feature_frame([3, 4, 10], [0, 0, 1]), radius=2.0, depth=12.0),
                          np.eye(4))
        flange = block_features("P", [10, 10, 2])["bottom"]
        peg = Feature("P", "S", "shaft", feature_frame([0, 0, -9], [0, 0, -1]), radius=2.0, length=8.0)
        pose = transform_from_xyz_rpy([20, -7, 40], [0.3, -0.2, 0.5])
        # insert the peg as deep as its length: the flange then lands on the block
        M = insert_motion(place(peg, pose), hole)
        pose = M @ pose
        assert loop_error("against", place(flange, pose), top) == pytest.approx((0.0, 0.0), abs=1e-9)
        assert same(against_motion(place(flange, pose), top), np.eye(4))
        dof = exact_simplify([Constraint("TPR", (0, 0, 1)), Constraint("TLR", (0, 0, 1), tuple(hole.origin))])
        assert dof.code == "RL"
        assert is_feasible(rot(Z, 2.0, hole.origin), dof)
        assert not is_feasible(rot(Z, 2.0, hole.origin + [1, 0, 0]), dof)
        assert not is_feasible(shift(0, 0, -1), dof)


def test_far_from_the_origin_nothing_allowed_is_lost():
    """Regression: with the reference point 1,000 away, FREE and TPR still allow what they allow
    (a tolerance-sized rank cut once dropped a direction of the skewed local basis)."""
    M = transform_from_xyz_rpy([0, 0, -34])
    for about in ([0, 1020, 40], [0, 1e5, 40]):
        ref = np.array(about, dtype=float)
        assert is_feasible(M, Constraint("FREE"), about=ref)
        assert is_feasible(M, Constraint("TPR", (1, 0, 0)), about=ref)
        assert not is_feasible(M, Constraint("TPR", (0, 0, 1)), about=ref)
        part, rest = split_motion(M, Constraint("FREE"), about=ref)
        assert np.allclose(part, M) and np.allclose(rest, np.eye(4))


@pytest.mark.parametrize("x", [3e3, 1e6, 1e7], ids=["3e3", "1e6", "1e7"])
def test_a_plane_contact_turns_about_a_far_reference_point(x):
    """Regression: a turn about a plane's normal through a point 1e6 away, measured there, is
    allowed by TPR (the skew of the local basis reached the relative rank cut of 1e-12 and the
    plane's rotation was dropped); a turn about a tilted axis is still refused."""
    about = np.array([x, 0.5 * x, 0.0])
    tpr = Constraint("TPR", (0, 0, 1))
    assert is_feasible(transform_from_axis_angle_point([0, 0, 1], 0.3, about), tpr, about=about)
    assert not is_feasible(transform_from_axis_angle_point([1, 0, 0], 0.3, about), tpr, about=about)
    part, rest = split_motion(transform_from_axis_angle_point([0, 0, 1], 0.3, about), tpr, about=about)
    assert np.allclose(rest, np.eye(4), atol=1e-6)


def turning(axis, angle, point=(0, 0, 0), slide=0.0):
    """The path (twist) of ``angle`` rad about ``axis`` through ``point``, sliding ``slide`` along it: any size."""
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    w = angle * a
    return np.r_[w, np.cross(np.asarray(point, dtype=float), w) + slide * a]


def end_of(parts, rest):
    M = np.eye(4)
    for p in parts:
        M = transform_from_twist(p) @ M
    return transform_from_twist(rest) @ M


class TestPaths:
    """A path is the whole way exp(t xi), t in [0, 1]: whole turns count, either way."""

    @pytest.mark.parametrize("c, xi", [
        (Constraint("RL", Z, (100, 0, 0)), turning(Z, -2 * np.pi, (100, 0, 0))),
        (Constraint("RL", Z, (100, 0, 0)), turning(Z, 3 * np.pi, (100, 0, 0))),
        (Constraint("TLR", X, (0, 5, 0)), turning(X, 4 * np.pi, (0, 5, 0), 7.0)),
        (Constraint("HEL", Z, (0, 0, 0), 1.25), turning(Z, 4 * np.pi, (0, 0, 0), 2.5)),
        (Constraint("HEL", Z, (0, 0, 0), 1.25), turning(Z, -4 * np.pi, (0, 0, 0), -2.5)),
    ], ids=["RL-minus-one-turn", "RL-one-and-a-half", "TLR-two-turns-sliding", "HEL-two-turns", "HEL-back"])
    def test_whole_turns_about_an_allowed_axis_are_feasible(self, c, xi):
        assert is_path_feasible(xi, c)
        parts, rest = split_path(xi, c)
        assert len(parts) == 1 and same(parts[0], xi) and same(rest, np.zeros(6))

    @pytest.mark.parametrize("c, xi", [
        (Constraint("RL", Z, (100, 0, 0)), turning(Z, 2 * np.pi, (101, 0, 0))),  # an offset axis
        (Constraint("RL", Z, (100, 0, 0)), turning(X, 2 * np.pi, (100, 0, 0))),  # another direction
        (Constraint("HEL", Z, (0, 0, 0), 1.25), turning(Z, 4 * np.pi)),  # turning on a thread without advancing
        (Constraint("HEL", Z, (0, 0, 0), 1.25), turning(Z, 4 * np.pi, (0, 0, 0), -2.5)),  # the wrong way
        (Constraint("FIX"), turning(Z, 2 * np.pi)),
    ], ids=["offset", "tilted", "thread-no-advance", "thread-wrong-way", "fix"])
    def test_a_whole_turn_the_body_cannot_follow_is_not_feasible_though_it_ends_where_it_began(self, c, xi):
        assert is_feasible(transform_from_twist(xi), c) or c.code == "HEL"  # the end pose alone hides it
        assert not is_path_feasible(xi, c)

    def test_the_turn_is_done_and_a_forbidden_slide_left(self):
        c = Constraint("RL", Z, (100, 0, 0))
        xi = turning(Z, -2 * np.pi, (100, 0, 0), 5.0)
        parts, rest = split_path(xi, c)
        assert len(parts) == 1 and same(parts[0], turning(Z, -2 * np.pi, (100, 0, 0)))
        assert same(transform_from_twist(rest), shift(0, 0, 5))

    def test_a_turn_the_body_cannot_make_is_left_whole(self):
        """More than half a turn: nothing of it is done alone, so no set loses a turn."""
        xi = turning(Z, -2 * np.pi, (100, 0, 0))
        for c in (Constraint("FIX"), Constraint("TL", X), Constraint("RL", Z, (0, 0, 0))):
            parts, rest = split_path(xi, c)
            assert parts == [] and same(rest, xi)

    def test_a_short_path_splits_as_its_end_pose(self):
        c = Constraint("RL", Z, (0, 0, 0))
        xi = turning(Z, 0.5, (0, 0, 0), 3.0)
        parts, rest = split_path(xi, c)
        part, left = split_motion(transform_from_twist(xi), c)
        assert same(transform_from_twist(parts[0]), part) and same(transform_from_twist(rest), left)


@settings(max_examples=60)
@given(constraints(), coefficients, st.integers(-3, 3))
def test_allowed_paths_of_many_turns_are_done_whole(c, coef, turns):
    """Any allowed twist, of any size (whole turns added about an allowed axis), is one path, done whole."""
    about, local = allowed_local(c)
    xi = local_to_world(np.asarray(coef[: local.shape[0]]) @ local, about) if local.shape[0] else np.zeros(6)
    if c.code in ("RL", "TLR", "HEL"):
        xi = xi + turning(c.cv, 2 * np.pi * turns, c.point, turns * (c.pitch or 0.0))
    assert is_path_feasible(xi, c)
    parts, rest = split_path(xi, c)
    assert len(parts) == 1 and same(parts[0], xi) and same(rest, np.zeros(6))


@settings(max_examples=60)
@given(constraints(), unit_vectors(), st.floats(-15.0, 15.0), points, st.floats(-20, 20), points)
def test_split_path_properties(c, axis, angle, point, slide, about):
    """Every part is a path the body can follow; together with the rest they end where the path does."""
    xi = turning(axis, angle, point, slide)
    parts, rest = split_path(xi, c, about=about)
    for p in parts:
        assert is_path_feasible(p, c, about=about)
    assert same(end_of(parts, rest), transform_from_twist(xi), 1e-7)
    if abs(angle) > np.pi and parts:
        # the turn is kept whole: every turn of it is in the parts, none in the rest
        assert math.isclose(sum(np.linalg.norm(p[:3]) for p in parts), abs(angle), rel_tol=1e-6)
