"""Tests of kr.motion.establish.against_within: an against made by a motion the body is allowed, solved exactly.

Sound: whatever it returns is a path the constraint allows, and after it the against
holds. Complete: a face moved off its partner by an allowed motion is put back.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from kr.dof.constraints import Constraint
from kr.geometry.features import block_features, place
from kr.geometry.relation_check import check_against
from kr.geometry.tolerance import DEFAULT
from kr.geometry.transforms import transform_from_axis_angle_point, transform_from_xyz_rpy
from kr.motion.establish import RefusedError, against_within
from kr.motion.feasibility import is_path_feasible, transform_from_twist

TABLE = place(block_features("T", [40, 40, 10])["top"], np.eye(4))  # z = 5, normal +z
CUBE = block_features("C", [10, 10, 10])

units = st.tuples(*[st.floats(-1, 1, allow_nan=False)] * 3).map(np.array).filter(
    lambda v: float(np.linalg.norm(v)) > 0.3).map(lambda v: v / float(np.linalg.norm(v)))


def seated(x: float, y: float, yaw: float) -> np.ndarray:
    """The cube's pose with its bottom on the table's top."""
    return transform_from_xyz_rpy([x, y, 10], [0, 0, yaw])


@st.composite
def displaced(draw):
    """A seated cube, a constraint, and an allowed motion that takes the cube off the table."""
    code = draw(st.sampled_from(["RL", "HEL", "TL", "TLR"]))
    a = draw(units)
    along = abs(float(a[2]))
    point = np.array([draw(st.floats(-20, 20)), draw(st.floats(-20, 20)), draw(st.floats(-5, 15))])
    pitch = draw(st.sampled_from([0.5, 1.25, 3.0]))
    s = float(draw(st.floats(-15, 15) if code == "HEL" else st.floats(-3, 3)))  # a thread: several turns
    if code == "TL":
        assume(along > 0.3)
        c = Constraint("TL", tuple(a))
        xi = np.r_[np.zeros(3), 10 * s * a]
    else:
        assume(along < 0.9 and (code in ("RL", "TLR") or along > 0.3))
        c = Constraint(code, tuple(a), tuple(point), pitch if code == "HEL" else None)
        w = s * a
        xi = np.r_[w, np.cross(point, w)]
        if code == "HEL":
            xi = xi + np.r_[np.zeros(3), s / (2 * math.pi) * pitch * a]
        else:
            assume(abs(s) < math.pi - 0.1)
            if code == "TLR":
                xi = xi + np.r_[np.zeros(3), draw(st.floats(-5, 5)) * a]
    start = seated(draw(st.floats(-10, 10)), draw(st.floats(-10, 10)), draw(st.floats(-3, 3)))
    return c, transform_from_twist(xi) @ start


@settings(max_examples=60, deadline=None)
@given(displaced())
def test_a_face_moved_off_by_an_allowed_motion_is_put_back(case):
    """Complete and sound: it finds a motion, the constraint allows its whole path, the against holds."""
    c, pose = case
    face = place(CUBE["bottom"], pose)
    xi = against_within(face, TABLE, c, DEFAULT)
    assert is_path_feasible(xi, c, DEFAULT)
    assert check_against(place(CUBE["bottom"], transform_from_twist(xi) @ pose), TABLE, DEFAULT) == []


def test_a_nut_face_along_the_axis_turns_the_distance_over_the_pitch():
    """A face across the thread's axis: 0.3 below at pitch 1.2 is a quarter turn, the way the thread advances."""
    c = Constraint("HEL", (0, 0, 1), (0, 0, 0), 1.2)
    face = place(CUBE["bottom"], seated(0, 0, 0.4) @ transform_from_xyz_rpy([0, 0, 0.3]))
    xi = against_within(face, TABLE, c)
    assert np.allclose(xi[:3], [0, 0, -math.pi / 2]) and np.isclose(xi[5], -0.3)


def test_a_tilted_face_on_a_thread_takes_whole_turns():
    """A face whose normal is tilted from the axis: its angle is fixed up to whole turns, each a pitch along."""
    a = np.array([0.0, 0.6, 0.8])
    c = Constraint("HEL", tuple(a), (0, 0, 0), 1.5)
    three = 2 * math.pi * 3
    xi = np.r_[three * a, 3 * 1.5 * a]
    pose = transform_from_twist(xi) @ seated(0, 0, 0)
    back = against_within(place(CUBE["bottom"], pose), TABLE, c)
    assert np.isclose(np.linalg.norm(back[:3]), three) and float(np.dot(back[:3], a)) < 0


@pytest.mark.parametrize("c, said", [
    (Constraint("RL", (1, 0, 0), (0, 0, 30)), "turning -90 deg about (1, 0, 0) through (0, 0, 30) (RL) turns its normal to oppose (0, 0, 1), but leaves it 30 "
     "from the plane of T.top"),
    (Constraint("FIX"), "it may do only FIX, which has no motion to search"),
    (Constraint("TPR", (0, 0, 1)), "moving in its plane (TPR, normal (0, 0, 1)) stays parallel to the plane of T.top, "
                                   "20 away"),
])
def test_refusals_say_what_was_tried(c, said):
    """An RL about x far off, a planar motion parallel to the table, or no motion cannot seat the cube."""
    pose = transform_from_xyz_rpy([0, 0, 30]) if c.code == "TPR" else \
        transform_from_axis_angle_point((1, 0, 0), math.pi / 2, (0, 0, 30)) @ transform_from_xyz_rpy([0, 0, 40])
    with pytest.raises(RefusedError) as err:
        against_within(place(CUBE["bottom"], pose), TABLE, c)
    assert said in str(err.value), str(err.value)
