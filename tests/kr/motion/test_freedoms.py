"""The freedoms of a constraint, named as a user thinks of them (kr.motion.freedoms): world axes where a plane holds
them, turns through the centre or the constraint's point, a screw's hand kept, and always the whole allowed space."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kr.dof.constraints import Constraint
from kr.dof.twists import constraint_from_twists, intersect, twist_basis
from kr.geometry.collision import Solid
from kr.geometry.tolerance import DEFAULT
from kr.geometry.transforms import transform_from_xyz_rpy
from kr.motion.freedoms import ROTATE, SCREW, TRANSLATE, FreeMotion, centre_of, free_motions, in_plane_directions

CENTRE = (1.0, 2.0, 3.0)


def spans(motions: list[FreeMotion], basis: np.ndarray) -> bool:
    """Do the motions' twists span exactly the rows of ``basis``?"""
    rows = np.array([m.twist() for m in motions]).reshape(-1, 6)
    if len(rows) != len(basis):
        return False
    if not len(rows):
        return True
    ortho = np.linalg.qr((rows / np.linalg.norm(rows, axis=1, keepdims=True)).T)[0].T
    return len(intersect([ortho, basis], DEFAULT)) == len(basis)


@pytest.mark.parametrize("constraint, kinds", [
    (Constraint("FREE"), [TRANSLATE] * 3 + [ROTATE] * 3),
    (Constraint("TPR", (0, 0, 1)), [TRANSLATE, TRANSLATE, ROTATE]),
    (Constraint("TPR", (0, 0.6, 0.8)), [TRANSLATE, TRANSLATE, ROTATE]),
    (Constraint("TLR", (1, 0, 0), (0, 5, 0)), [TRANSLATE, ROTATE]),
    (Constraint("TL", (0, -1, 0)), [TRANSLATE]),
    (Constraint("RL", (0, 0, 1), (100, 0, 7)), [ROTATE]),
    (Constraint("HEL", (0, 0, -1), (0, 3, 0), 1.5), [SCREW]),
    (Constraint("FIX"), []),
    (Constraint("STATIONARY"), []),
], ids=["FREE", "TPR-z", "TPR-tilted", "TLR", "TL", "RL", "HEL", "FIX", "STATIONARY"])
def test_each_code_names_its_freedoms_and_spans_its_space(constraint, kinds):
    """The kinds by code, slides first; their twists span the constraint's own twist basis."""
    basis = twist_basis(constraint) if constraint.code != "STATIONARY" else np.zeros((0, 6))
    motions = free_motions(constraint, basis, CENTRE, DEFAULT)
    assert [m.kind for m in motions] == kinds
    assert spans(motions, basis)


def test_a_plane_slides_along_world_axes_where_it_holds_them():
    """TPR z: x and y; a plane tilted about x holds x, and the other way is at right angles to it in the plane."""
    assert in_plane_directions((0, 0, 1), DEFAULT) == ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0))
    first, second = in_plane_directions((0, 0.6, 0.8), DEFAULT)
    assert first == (1.0, 0.0, 0.0) and np.allclose(second, (0, 0.8, -0.6))


def test_turns_are_through_the_centre_or_the_constraints_point():
    """A plane's turn and a free body's turns go through the centre; an axis code's through its point nearest
    the origin, as kr dof prints it."""
    (_, _, turn) = free_motions(Constraint("TPR", (0, 0, 1)), twist_basis(Constraint("TPR", (0, 0, 1))), CENTRE,
                                DEFAULT)
    assert turn.direction == (0.0, 0.0, 1.0) and turn.point == CENTRE
    (rl,) = free_motions(Constraint("RL", (0, 0, -1), (100, 0, 7)), np.zeros((1, 6)), CENTRE, DEFAULT)
    assert rl.direction == (0.0, 0.0, 1.0) and rl.point == (100.0, 0.0, 0.0)


def test_a_screw_keeps_its_hand_whichever_way_its_axis_is_written():
    """HEL along -z with pitch 1.5 is the same right-hand screw along +z with pitch 1.5."""
    c = Constraint("HEL", (0, 0, -1), (0, 0, 0), 1.5)
    (screw,) = free_motions(c, twist_basis(c), CENTRE, DEFAULT)
    assert screw.direction == (0.0, 0.0, 1.0) and screw.pitch == 1.5
    M = screw.transform(2.0 * math.pi)
    assert np.allclose(M[:3, 3], (0, 0, 1.5)) and np.allclose(M[:3, :3], np.eye(3))
    assert screw.advance(math.pi) == pytest.approx(0.75)


def test_a_space_no_code_names_is_split_into_slides_and_turns():
    """Slides along x and y only (OTHER, 2): two slides; a turn about z through (4, 9, 0) with a slide along x:
    the slide, and the turn about z through the centre's y (the slide moves the axis along x's normal)."""
    slides = np.array([[0, 0, 0, 1, 0, 0], [0, 0, 0, 0, 1, 0]], dtype=np.float64)
    c = constraint_from_twists(slides)
    assert c.code == "OTHER"
    motions = free_motions(c, slides, CENTRE, DEFAULT)
    assert [(m.kind, m.direction) for m in motions] == [(TRANSLATE, (1.0, 0.0, 0.0)), (TRANSLATE, (0.0, 1.0, 0.0))]
    turn = np.r_[0.0, 0.0, 1.0, np.cross((4.0, 9.0, 0.0), (0.0, 0.0, 1.0))]
    mixed = np.array([turn / np.linalg.norm(turn), [0, 0, 0, 1, 0, 0]])
    c = constraint_from_twists(mixed)
    assert c.code == "OTHER"
    slide, rotation = free_motions(c, mixed, CENTRE, DEFAULT)
    assert slide.kind == TRANSLATE and slide.direction == (1.0, 0.0, 0.0)
    assert rotation.kind == ROTATE and rotation.direction == (0.0, 0.0, 1.0)
    assert np.allclose(rotation.point, (4.0, CENTRE[1], 0.0))
    assert spans([slide, rotation], mixed)


@given(st.tuples(*[st.floats(-1, 1)] * 3).filter(lambda v: np.linalg.norm(v) > 0.1),
       st.tuples(*[st.floats(-50, 50)] * 3))
def test_any_axis_code_spans_its_space(cv, point):
    """Whatever the axis and point, each axis code's freedoms span its twist basis."""
    for code in ("TPR", "TLR", "TL", "RL"):
        c = Constraint(code, cv, point if code in ("TLR", "RL") else None)
        assert spans(free_motions(c, twist_basis(c), CENTRE, DEFAULT), twist_basis(c)), code


def test_the_centre_weighs_solids_by_volume():
    """A block of volume 8 at the origin and one of volume 1 at x = 9: the centre at x = 1."""
    big = Solid("block", np.eye(4), size=(2, 2, 2))
    small = Solid("block", transform_from_xyz_rpy([9, 0, 0]), size=(1, 1, 1))
    assert np.allclose(centre_of([big, small]), (1, 0, 0))
    rod = Solid("cylinder", transform_from_xyz_rpy([0, 0, 4]), radius=1, length=2)
    assert np.allclose(centre_of([rod]), (0, 0, 4)) and np.allclose(centre_of([]), 0)
