"""Least-motion steps (kr.solve.least_motion): ``close`` moves what it must and no more; ``step_about`` composes."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.geometry.features import Feature, block_features
from kr.geometry.tolerance import DEFAULT
from kr.geometry.transforms import (
    axis_angle_from_matrix,
    matrix_from_axis_angle,
    transform_from,
    transform_from_xyz_rpy,
)
from kr.motion.establish import motion_measure
from kr.solve.least_motion import Link, close, step_about

FLOOR = block_features("FLOOR", [100, 100, 10])
WALL = block_features("WALL", [10, 100, 100])
B = block_features("B", [10, 10, 10])
#: The floor's top face is the plane z = 0; the wall's left face the plane x = 20.
FIXED = {"FLOOR": transform_from_xyz_rpy([0, 0, -5]), "WALL": transform_from_xyz_rpy([25, 0, 45])}
LENGTHS = {"B": 5.0, "FLOOR": 50.0, "WALL": 50.0}


def against(index: int, face: str, other: str, other_face: str) -> Link:
    """B's ``face`` against ``other``'s ``other_face``, each unit being its own body."""
    features = {"FLOOR": FLOOR, "WALL": WALL}[other]
    return Link(index, "against", B[face], "B", B[face].feature2body,
                features[other_face], other, features[other_face].feature2body)


ON_FLOOR = against(0, "bottom", "FLOOR", "top")
ON_WALL = against(1, "right", "WALL", "left")


def errors(links, poses) -> float:
    return max(float(np.max(np.abs(link.error(poses, DEFAULT)))) for link in links)


class TestClose:
    """``close`` on one block: the least motion that makes its relations hold."""

    def test_a_block_above_the_floor_comes_straight_down(self):
        """Turned 20 degrees about z and 7 above the floor: it moves 7 down, neither sliding nor turning."""
        start = transform_from_xyz_rpy([3, 4, 12], np.radians([0, 0, 20]))
        poses = {**FIXED, "B": start.copy()}
        assert close([ON_FLOOR], poses, ["B"], LENGTHS, DEFAULT)
        expected = start.copy()
        expected[2, 3] = 5.0
        assert np.allclose(poses["B"], expected, rtol=0, atol=1.0e-9)

    def test_a_block_on_the_floor_is_pushed_to_the_wall_and_not_slid(self):
        """On the floor, 2 short of the wall: it moves 2 along x only; its free slide along y and turn are not used."""
        start = transform_from_xyz_rpy([13, 6, 5])
        poses = {**FIXED, "B": start.copy()}
        assert close([ON_FLOOR, ON_WALL], poses, ["B"], LENGTHS, DEFAULT)
        assert np.allclose(poses["B"], transform_from_xyz_rpy([15, 6, 5]), rtol=0, atol=1.0e-9)

    def test_a_block_in_place_does_not_move(self):
        """Nothing to close: the pose is left exactly as it was."""
        start = transform_from_xyz_rpy([15, -30, 5], np.radians([0, 0, 35]))
        poses = {**FIXED, "B": start.copy()}
        assert close([ON_FLOOR], poses, ["B"], LENGTHS, DEFAULT)
        assert np.array_equal(poses["B"], start)

    def test_what_cannot_close_is_refused_at_the_best_poses_found(self):
        """Its top against the floor's top as well as its bottom: no pose makes both hold; close says so
        and leaves the block no worse off than it started."""
        upside = Link(2, "against", B["top"], "B", B["top"].feature2body, FLOOR["top"], "FLOOR",
                      FLOOR["top"].feature2body)
        start = transform_from_xyz_rpy([0, 0, 8])
        poses = {**FIXED, "B": start.copy()}
        before = errors([ON_FLOOR, upside], poses)
        assert not close([ON_FLOOR, upside], poses, ["B"], LENGTHS, DEFAULT)
        assert errors([ON_FLOOR, upside], poses) <= before

    def test_a_fixed_unit_is_never_moved(self):
        """Only the free units move: the floor stays where it is."""
        poses = {**FIXED, "B": transform_from_xyz_rpy([0, 0, 9])}
        assert close([ON_FLOOR], poses, ["B"], LENGTHS, DEFAULT)
        assert np.array_equal(poses["FLOOR"], FIXED["FLOOR"])


class TestCloseALoop:
    """``close`` on two blocks in a loop: B1 pinned into the floor, B0 on the floor against B1's left face."""

    B0, B1 = block_features("B0", [6, 6, 4]), block_features("B1", [6, 6, 4])
    PIN = Feature("B1", "S", "shaft", transform_from_xyz_rpy([0, 0, -2], np.radians([180, 0, 0])), radius=1.0,
                  length=2.0)
    HOLE = Feature("FLOOR", "H", "hole", transform_from_xyz_rpy([6, 0, 5]), radius=1.0, depth=3.0)

    def links(self) -> list[Link]:
        def link(index, kind, a, ua, b, ub):
            return Link(index, kind, a, ua, a.feature2body, b, ub, b.feature2body)
        return [link(0, "against", self.B0["bottom"], "B0", FLOOR["top"], "FLOOR"),
                link(1, "against", self.B0["right"], "B0", self.B1["left"], "B1"),
                link(2, "against", self.B1["bottom"], "B1", FLOOR["top"], "FLOOR"),
                link(3, "fit", self.PIN, "B1", self.HOLE, "FLOOR")]

    def test_a_tilted_and_shifted_loop_closes_without_turning_about_its_free_axis(self):
        """B1 0.0055 off its pin and tilted 0.09 degrees, B0 0.008 off: both settle by tilting back and sliding
        (B0 0.008 along x), not by turning together about z, which nothing asks of them."""
        start = {"B0": transform_from_xyz_rpy([0.008, -0.0409, 2], np.radians([0, 0, 0.289])),
                 "B1": transform_from_xyz_rpy([6.0055, 0, 2], np.radians([0, 0.09, 0.29]))}
        poses = {"FLOOR": FIXED["FLOOR"], **{u: p.copy() for u, p in start.items()}}
        assert close(self.links(), poses, ["B0", "B1"], {"FLOOR": 50.0, "B0": 3.0, "B1": 3.0}, DEFAULT)
        for unit in ("B0", "B1"):
            distance, angle = motion_measure(poses[unit] @ np.linalg.inv(start[unit]), start[unit][:3, 3])
            assert distance <= 0.01 and np.degrees(angle) <= 0.1, (unit, distance, np.degrees(angle))

    def test_a_shifted_loop_closes_by_sliding(self):
        """B1 0.0055 off its pin, nothing tilted: B1 slides back onto its pin and nothing turns."""
        start = {"B0": transform_from_xyz_rpy([0, -0.04, 2]), "B1": transform_from_xyz_rpy([6.0055, 0, 2])}
        poses = {"FLOOR": FIXED["FLOOR"], **{u: p.copy() for u, p in start.items()}}
        assert close(self.links(), poses, ["B0", "B1"], {"FLOOR": 50.0, "B0": 3.0, "B1": 3.0}, DEFAULT)
        assert np.allclose(poses["B0"], start["B0"], rtol=0, atol=1.0e-9)
        assert np.allclose(poses["B1"], transform_from_xyz_rpy([6, 0, 2]), rtol=0, atol=1.0e-9)


def rotation(w: np.ndarray) -> np.ndarray:
    angle = float(np.linalg.norm(w))
    return np.eye(3) if angle == 0.0 else matrix_from_axis_angle(w / angle, angle)


vectors = st.tuples(*[st.floats(-1.0, 1.0)] * 3).map(np.array)
shifts = st.tuples(*[st.floats(-100.0, 100.0)] * 3).map(np.array)
lengths = st.floats(0.1, 100.0)


@st.composite
def poses(draw) -> np.ndarray:
    return transform_from(rotation(draw(vectors) * 3.0), draw(shifts))


@settings(max_examples=200, deadline=None)
@given(pose=poses(), w1=vectors, v1=shifts, w2=vectors, v2=shifts, length=lengths)
def test_steps_about_the_origin_compose(pose, w1, v1, w2, v2, length):
    """Two steps are one: turns R(w2) R(w1) about the pose's origin, shifts v1 + v2."""
    twice = step_about(step_about(pose, np.concatenate([length * w1, v1]), length),
                       np.concatenate([length * w2, v2]), length)
    axis, angle = axis_angle_from_matrix(rotation(w2) @ rotation(w1))
    w = np.zeros(3) if axis is None else angle * np.asarray(axis)
    once = step_about(pose, np.concatenate([length * w, v1 + v2]), length)
    assert np.allclose(twice, once, rtol=0, atol=1.0e-9)


@settings(max_examples=200, deadline=None)
@given(pose=poses(), w=vectors, v=shifts, length=lengths)
def test_a_step_turns_about_the_origin_and_shifts_it(pose, w, v, length):
    """The origin moves by v alone, and the rotation is R(w) before the pose's own; no step is no motion."""
    moved = step_about(pose, np.concatenate([length * w, v]), length)
    assert np.allclose(moved[:3, 3], pose[:3, 3] + v, rtol=0, atol=1.0e-9)
    assert np.allclose(moved[:3, :3], rotation(w) @ pose[:3, :3], rtol=0, atol=1.0e-12)
    assert np.allclose(moved[3], [0, 0, 0, 1], rtol=0, atol=0)
    assert np.allclose(step_about(pose, np.zeros(6), length), pose, rtol=0, atol=0)
