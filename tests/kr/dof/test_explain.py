"""The exact reference's why: redundant relations and who forbids each freedom, worked by hand from the geometry."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kr.dof.constraints import Constraint
from kr.dof.explain import explain_constraints, freedom_name, reference_point
from kr.dof.twists import exact_basis, exact_simplify, intersect, twist_basis
from kr.geometry.tolerance import Tolerance

X, Y, Z = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)


def C(code, cv=None, point=None, source=None, pitch=None):  # noqa: N802 - reads as the constraint it makes
    return Constraint(code, cv, point, pitch, source)


def lacked(report):
    return [(lost.name, lost.sources) for lost in report.lacks]


class TestRedundant:
    """A relation is named when the ones kept leave the same motion without it; reverse file order decides."""

    def test_the_second_of_two_coplanar_tiles(self):
        """Both tiles' tops are the plane z = 0: the second adds nothing to the first."""
        report = explain_constraints([C("TPR", Z, source="t1"), C("TPR", Z, source="t2")], ["t1", "t2"], (0, 0, 10))
        assert [(r.source, r.given) for r in report.redundant] == [("t2", ("t1",))]

    def test_coaxial_bearings_after_the_first(self):
        """One round fit already leaves slide and turn about its axis: each later coaxial one adds nothing,
        and both can go together (the greedy pass, last first, drops the third, then the second)."""
        fits = [C("TLR", X, (0, 0, 5), source=s) for s in ("b1", "b2", "b3")]
        report = explain_constraints(fits, ["b1", "b2", "b3"], (0, 0, 5))
        assert [(r.source, r.given) for r in report.redundant] == [("b2", ("b1",)), ("b3", ("b1",))]

    def test_two_parallel_offset_rods_are_both_needed(self):
        """Rods at y = 30 and y = -30: each alone lets the drawer turn about it; together only a slide."""
        rods = [C("TLR", X, (0, 30, 0), source="r1"), C("TLR", X, (0, -30, 0), source="r2")]
        report = explain_constraints(rods, ["r1", "r2"], (40, 0, 0))
        assert report.redundant == () and report.dof == 1

    def test_given_may_need_two_relations(self):
        """A key along y adds nothing to the planes x and z, whose crossing is that slide: given both."""
        cs = [C("TPR", X, source="wall"), C("TPR", Z, source="floor"), C("TL", Y, source="key")]
        report = explain_constraints(cs, ["wall", "floor", "key"], (0, 0, 0))
        assert [(r.source, r.given) for r in report.redundant] == [("key", ("wall", "floor"))]

    def test_the_file_order_decides_which_is_named(self):
        """The same two tiles listed the other way: the one listed last is named."""
        report = explain_constraints([C("TPR", Z, source="t1"), C("TPR", Z, source="t2")], ["t2", "t1"], (0, 0, 0))
        assert [(r.source, r.given) for r in report.redundant] == [("t1", ("t2",))]

    def test_a_declaration_is_held_and_makes_every_relation_redundant(self):
        """Stationary allows nothing: no relation adds to it, and it is never named itself."""
        cs = [C("STATIONARY", source="stationary"), C("TPR", Z, source="floor"), C("RL", Z, (1, 0, 0), source="pin")]
        report = explain_constraints(cs, ["floor", "pin"], (0, 0, 0))
        assert [(r.source, r.given) for r in report.redundant] == [("floor", ("stationary",)), ("pin", ("stationary",))]


class TestLacks:
    """The freedoms lacked, tried as tx, ty, tz, rx, ry, rz through the reference point, each with who forbids it."""

    def test_a_block_on_a_floor(self):
        """A plane contact with normal z takes the slide along z and the tilts about x and y."""
        report = explain_constraints([C("TPR", Z, source="floor")], ["floor"], (20, 10, 5))
        assert lacked(report) == [("translation along z", ("floor",)),
                                  ("rotation about x through (20, 10, 5)", ("floor",)),
                                  ("rotation about y through (20, 10, 5)", ("floor",))]

    def test_three_crossed_planes_take_all_six(self):
        """Fig. 5 with B4: each slide is taken by the face normal to it, each turn by the two faces not normal
        to its axis (a plane contact still allows the turn about its own normal)."""
        cs = [C("TPR", X, source="b1"), C("TPR", Z, source="b3"), C("TPR", Y, source="b4")]
        report = explain_constraints(cs, ["b1", "b3", "b4"], (0, 0, 10))
        assert lacked(report) == [
            ("translation along x", ("b1",)), ("translation along y", ("b4",)), ("translation along z", ("b3",)),
            ("rotation about x through (0, 0, 10)", ("b3", "b4")),
            ("rotation about y through (0, 0, 10)", ("b1", "b3")),
            ("rotation about z through (0, 0, 10)", ("b1", "b4")),
        ]
        assert report.redundant == () and report.dof == 0

    def test_the_twists_are_world_twists_at_the_origin(self):
        """A turn about x through (0, 0, 10) moves the origin's body point at (0, 10, 0) per radian."""
        report = explain_constraints([C("TPR", Z, source="floor")], ["floor"], (0, 0, 10))
        assert [lost.twist for lost in report.lacks] == [(0, 0, 0, 0, 0, 1), (1, 0, 0, 0, 10, 0), (0, 1, 0, -10, 0, 0)]

    def test_a_redundant_relation_is_named_where_it_forbids_too(self):
        """Both tiles forbid the slide along z; the second is also named redundant."""
        report = explain_constraints([C("TPR", Z, source="t1"), C("TPR", Z, source="t2")], ["t1", "t2"], (0, 0, 0))
        assert report.lacks[0].sources == ("t1", "t2")

    def test_nothing_is_lacked_without_constraints(self):
        """FREE: no freedom lacked, nothing redundant."""
        report = explain_constraints([], [], (1, 2, 3))
        assert report.lacks == () and report.redundant == () and report.dof == 6

    def test_far_from_the_origin(self):
        """The same block on a floor a million away: the same words, the point moved."""
        report = explain_constraints([C("TPR", Z, source="floor")], ["floor"], (1e6, -2e6, 5))
        assert [lost.name for lost in report.lacks] == ["translation along z", "rotation about x through (1000000, -2000000, 5)",
                                                        "rotation about y through (1000000, -2000000, 5)"]


class TestReferencePoint:
    """Freedoms are named on the kept axis when there is one, else at the bodies' centroid."""

    def test_on_the_axis_nearest_the_centroid(self):
        """A pin along z through (100, 0, 0): the centroid (90, 5, 32) is moved onto the axis at z = 32."""
        assert reference_point(C("RL", Z, (100, 0, 0)), (90, 5, 32)) == (100, 0, 32)

    def test_no_axis_keeps_the_centroid(self):
        """Two crossed planes keep a slide but no axis."""
        assert reference_point(C("TL", Z), (1, 2, 3)) == (1, 2, 3)


class TestFreedomName:
    """A twist in words: a translation or a rotation about an axis through a point, else the twist itself."""

    @pytest.mark.parametrize("w, v, about, name", [
        ((0, 0, 0), (0, -3, 0), (0, 0, 0), "translation along y"),
        ((0, 0, 0), (3, 4, 0), (0, 0, 0), "translation along (0.6, 0.8, 0)"),
        ((0, 0, -2), (0, 0, 0), (1, 2, 3), "rotation about z through (1, 2, 3)"),
        ((1, 0, 0), (0, 0, 5), (0, 0, 0), "rotation about x through (0, -5, 0)"),
        ((1, 0, 0), (1, 0, 0), (0, 0, 0), "twist (1, 0, 0, 1, 0, 0)"),
    ], ids=["translation", "oblique-translation", "rotation-at-the-point", "rotation-off-the-point", "screw"])
    def test_names(self, w, v, about, name):
        assert freedom_name(w, v, about)[0] == name

    def test_rotation_off_the_point_is_named_by_the_axis_point_nearest_it(self):
        """Velocity (0, 0, 5) at the origin under w = x: v = p x w = (0, pz, -py), so the axis is y = -5, z = 0."""
        _, twist = freedom_name((1, 0, 0), (0, 0, 5), (0, 0, 0))
        p = np.array([0.0, -5.0, 0.0])
        assert np.allclose(twist[3:], np.cross(p, X))


# ------------------------------------------------------------------ laws

_DIRECTIONS = [X, Y, Z, (1.0, 1.0, 0.0), (0.0, 1.0, 1.0), (1.0, 2.0, 2.0)]
_POINTS = st.tuples(*[st.integers(-3, 3).map(lambda i: 10.0 * i)] * 3)


@st.composite
def _relation(draw: st.DrawFn) -> Constraint:
    # directions and points from small sets, so that parallel, coaxial and offset cases are common and none
    # lies at the tolerance's edge
    code = draw(st.sampled_from(["TPR", "TPR", "TLR", "TLR", "TL", "RL", "HEL"]))
    cv = draw(st.sampled_from(_DIRECTIONS))
    if code in ("TPR", "TL"):
        return Constraint(code, cv)
    return Constraint(code, cv, draw(_POINTS), draw(st.sampled_from([4.0, -2.0])) if code == "HEL" else None)


@st.composite
def _set(draw: st.DrawFn) -> tuple[list[Constraint], list[str], tuple[float, float, float]]:
    made = draw(st.lists(_relation(), max_size=6))
    cs = [Constraint(c.code, c.cv, c.point, c.pitch, f"r{i}") for i, c in enumerate(made)]
    about = reference_point(exact_simplify(cs), draw(_POINTS))
    return cs, [c.source for c in cs], about


def _allows(constraints: list[Constraint], twist, about) -> bool:
    """Does the exact reference allow ``twist`` under every one of ``constraints``? (its own intersection)."""
    row = np.asarray(twist, dtype=np.float64).reshape(1, 6)
    return intersect([*[twist_basis(c) for c in constraints], row], about=about).shape[0] == 1


@given(_set())
def test_removing_every_redundant_relation_leaves_the_exact_answer(case):
    """What is named redundant goes all together, and the exact answer stays; each adds nothing to its given."""
    cs, order, about = case
    report = explain_constraints(cs, order, about)
    dropped = {r.source for r in report.redundant}
    kept = [c for c in cs if c.source not in dropped]
    assert exact_simplify(kept).same_as(exact_simplify(cs)), [str(c) for c in cs]
    assert exact_basis(kept).shape[0] == exact_basis(cs).shape[0]
    by_source = {c.source: c for c in cs}
    for r in report.redundant:
        base = [by_source[s] for s in r.given]
        assert exact_simplify([*base, by_source[r.source]]).same_as(exact_simplify(base))


@given(_set())
def test_every_freedom_lacked_is_forbidden_by_a_relation_named_for_it(case):
    """Each freedom lacked is outside the motion left, the relations named for it are those that forbid it,
    and there are as many as the freedoms taken."""
    cs, order, about = case
    report = explain_constraints(cs, order, about)
    by_source = {c.source: c for c in cs}
    assert len(report.lacks) == 6 - exact_basis(cs).shape[0] == 6 - report.dof
    for lost in report.lacks:
        assert lost.sources and not _allows(cs, lost.twist, about)
        assert all(not _allows([by_source[s]], lost.twist, about) for s in lost.sources), lost
        assert all(_allows([c], lost.twist, about) for c in cs if c.source not in lost.sources), lost


def test_the_tolerance_sets_the_units():
    """A file's own tolerance (the hinge's: linear 1e-5, angular 1e-4) names the same freedoms."""
    tol = Tolerance(linear=1e-5, angular=1e-4)
    cs = [C("RL", Z, (100, 0, 0), source="pin"), C("TPR", Z, source="leaf")]
    report = explain_constraints(cs, ["pin", "leaf"], reference_point(exact_simplify(cs, tol), (115, 0, 45)), tol)
    assert [r.source for r in report.redundant] == ["leaf"]
    assert [lost.name for lost in report.lacks] == [
        "translation along x", "translation along y", "translation along z",
        "rotation about x through (100, 0, 45)", "rotation about y through (100, 0, 45)"]


def test_the_docstring_examples_run():
    """The module's examples say what it does."""
    import doctest

    import kr.dof.explain

    result = doctest.testmod(kr.dof.explain, verbose=False)
    assert result.attempted == 2 and result.failed == 0
