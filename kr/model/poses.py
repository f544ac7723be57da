"""Poses and motions in their file form (docs/format.md), and the matrices they stand for.

- :data:`Written` -- a pose or motion as the file wrote it: ``{xyz, rpy}`` (degrees,
  either left out), ``{matrix}``, or a motion ``{rotate: {axis, angle, about}, xyz}``.
  The model keeps it (``ObjectModel.pose_written``, ``Move.written``) so that the
  writer can give the user's form back.
- :func:`matrix_from_written` -- the 4x4 of a written form (the loader builds every
  pose through it, so the written form always gives back the model's matrix).
- :func:`motion_from_rotation` -- the world motion of a ``rotate`` (angle in degrees).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from kr.geometry.transforms import transform_from_axis_angle_point, transform_from_xyz_rpy, unit_direction

__all__ = ["Written", "matrix_from_written", "motion_from_rotation"]

#: A pose or motion as the file wrote it (tuples of floats; angles in degrees).
Written = Mapping[str, Any]

_ZERO = (0.0, 0.0, 0.0)


def motion_from_rotation(axis: ArrayLike, angle: float, about: ArrayLike = _ZERO,
                         xyz: ArrayLike = _ZERO) -> np.ndarray:
    """The world motion of a task's ``by: {rotate: {axis, angle, about}, xyz}``: ``angle`` in degrees.

    Raises
    ------
    ValueError
        For a zero axis.
    """
    return transform_from_axis_angle_point(unit_direction(axis), float(np.radians(angle)), about, xyz)


def matrix_from_written(written: Written) -> np.ndarray:
    """The 4x4 of a pose or motion in its file form, checks aside (the readers check first).

    ``{xyz, rpy}`` (degrees, either left out), ``{matrix}`` (its last row taken as
    0 0 0 1), or a motion ``{rotate: {axis, angle, about}, xyz}``.
    """
    if "rotate" in written:
        rot = written["rotate"]
        return motion_from_rotation(rot["axis"], rot["angle"], rot.get("about", _ZERO), written.get("xyz", _ZERO))
    if "matrix" in written:
        m = np.array(written["matrix"], dtype=np.float64)
        m[3] = (0.0, 0.0, 0.0, 1.0)
        return m
    return transform_from_xyz_rpy(np.asarray(written.get("xyz", _ZERO), dtype=np.float64),
                                  np.radians(np.asarray(written.get("rpy", _ZERO), dtype=np.float64)))
