"""Hypothesis strategies for solids in random poses and a straight path for one of them (the sweep's tests, the planner's).

- :func:`unit_vectors`, :func:`rotations` -- directions and turns, spread over the sphere.
- :func:`blocks`, :func:`cylinders` -- a solid of random size, turned at random, its
  centre at the origin.
- :func:`crossings` -- a mover, an obstacle placed near the mover's straight path
  (ahead of it, behind it, or where it starts), the unit direction and the path's length:
  what :func:`kr.geometry.sweep.first_meetings` is asked.

The random assemblies the planner rebuilds are :mod:`tests.kr.generated`'s.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from hypothesis import strategies as st

from kr.geometry.collision import Solid
from kr.geometry.transforms import matrix_from_axis_angle

#: How far every mover goes.
LENGTH = 30.0


@st.composite
def unit_vectors(draw) -> np.ndarray:
    """A unit vector (components drawn in [-1, 1], away from the zero vector)."""
    v = np.array(draw(st.tuples(*[st.floats(-1.0, 1.0, allow_nan=False)] * 3)), dtype=np.float64)
    n = float(np.linalg.norm(v))
    if n < 0.1:
        v, n = np.array([0.0, 0.0, 1.0]), 1.0
    return v / n


@st.composite
def rotations(draw) -> np.ndarray:
    """A turn: about a random axis by an angle in [0, pi]; the identity now and then (axis-aligned solids)."""
    if draw(st.integers(0, 4)) == 0:
        return np.eye(3)
    return matrix_from_axis_angle(draw(unit_vectors()), draw(st.floats(0.0, float(np.pi))))


def _pose(R: np.ndarray, at: np.ndarray) -> np.ndarray:
    pose = np.eye(4)
    pose[:3, :3], pose[:3, 3] = R, at
    return pose


@st.composite
def blocks(draw) -> Solid:
    """A block 1 to 8 on a side, turned at random, centred at the origin."""
    size = draw(st.tuples(*[st.floats(1.0, 8.0)] * 3))
    return Solid("block", _pose(draw(rotations()), np.zeros(3)), size=size)


@st.composite
def cylinders(draw) -> Solid:
    """A cylinder of radius 1 to 4 and length 1 to 10, turned at random, centred at the origin."""
    return Solid("cylinder", _pose(draw(rotations()), np.zeros(3)), radius=draw(st.floats(1.0, 4.0)),
                 length=draw(st.floats(1.0, 10.0)))


@dataclass(frozen=True)
class Crossing:
    """``mover`` goes ``length`` along the unit ``d``; ``obstacle`` stays."""

    mover: Solid
    obstacle: Solid
    d: np.ndarray
    length: float


@st.composite
def crossings(draw, movers: st.SearchStrategy[Solid], obstacles: st.SearchStrategy[Solid]) -> Crossing:
    """A mover at the origin, a direction, and an obstacle whose centre is near the path (off it by 0 to 9 sideways)."""
    mover, obstacle, d = draw(movers), draw(obstacles), draw(unit_vectors())
    along = draw(st.floats(-8.0, LENGTH + 8.0))
    side = np.array(draw(st.tuples(*[st.floats(-9.0, 9.0)] * 3)))
    side -= (side @ d) * d
    centre = along * d + side
    obstacle = replace(obstacle, body2world=_pose(np.asarray(obstacle.body2world)[:3, :3], centre))
    return Crossing(mover, obstacle, d, LENGTH)


@st.composite
def along_axes(draw) -> Crossing:
    """A path along the axes an assembly's fits make: a plate with a round or square hole (through or blind)
    along z, turned as a whole, and a cylinder, sphere or block near the hole's axis (its section within the
    hole, just outside it, or across its wall), the one or the other moving along that axis either way; or two
    cylinders with their axes along the path."""
    from kr.geometry.holes import Hole

    R = draw(rotations())
    axis = R[:, 2]
    d = axis * draw(st.sampled_from([1.0, -1.0]))
    if draw(st.integers(0, 3)) == 0:
        a = Solid("cylinder", _pose(R, np.zeros(3)), radius=draw(st.floats(1.0, 4.0)), length=draw(st.floats(1.0, 10.0)))
        b = Solid("cylinder", _pose(R, np.zeros(3)), radius=draw(st.floats(1.0, 4.0)), length=draw(st.floats(1.0, 10.0)))
        side = np.array([draw(st.floats(-9.0, 9.0)), draw(st.floats(-9.0, 9.0)), 0.0])
        b = replace(b, body2world=_pose(R, R @ side + axis * draw(st.floats(-8.0, LENGTH + 8.0))))
        return Crossing(a, b, d, LENGTH)
    radius = draw(st.floats(1.5, 5.0))
    depth = draw(st.one_of(st.none(), st.floats(1.0, 8.0)))
    thick = 8.0
    hole2body = np.eye(4)
    hole2body[2, 3] = thick / 2.0
    rect = (2.0 * radius, 2.0 * radius) if draw(st.booleans()) else None
    hole = Hole(hole2body, radius=None if rect else radius, rect=rect, depth=depth)
    plate = Solid("block", _pose(R, np.zeros(3)), size=(20.0, 20.0, thick), holes=(hole,))
    kind = draw(st.sampled_from(["cylinder", "sphere", "block"]))
    size = draw(st.floats(0.5, 1.0)) * radius
    offset = np.array([draw(st.floats(-1.0, 1.0)), draw(st.floats(-1.0, 1.0)), 0.0]) * radius * 0.6
    height = draw(st.floats(-6.0, 10.0))
    centre = R @ (offset + np.array([0.0, 0.0, height]))
    if kind == "cylinder":
        other = Solid("cylinder", _pose(R, centre), radius=size, length=draw(st.floats(1.0, 10.0)))
    elif kind == "sphere":
        other = Solid("sphere", _pose(R, centre), radius=size)
    else:
        other = Solid("block", _pose(R, centre), size=(size, size, draw(st.floats(1.0, 10.0))))
    if draw(st.booleans()):
        return Crossing(other, plate, d, LENGTH)
    return Crossing(plate, other, d, LENGTH)
