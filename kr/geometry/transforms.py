"""Rigid transforms as 4x4 float64 homogeneous matrices (pytransform3d naming).

Glossary: ``A2B`` maps coordinates in frame A to frame B (``body2world``,
``feature2body``); ``R`` a 3x3 rotation; ``rpy`` roll, pitch, yaw in radians (URDF:
R = Rz(yaw) Ry(pitch) Rx(roll)); ``axis`` a unit vector; ``angle`` radians.

- :func:`unit_direction` -- a direction normalised without overflow, refusing zero.
- :func:`matrix_from_rpy`, :func:`rpy_from_matrix` -- rotations and URDF angles.
- :func:`matrix_from_axis_angle`, :func:`axis_angle_from_matrix` -- rotations and their
  axis and angle, stable near 0 and 180 degrees.
- :func:`transform_from_xyz_rpy`, :func:`transform_from` -- build a transform.
- :func:`check_transform` -- validate a user's 4x4 (orthonormal, det +1, last row).
- :func:`invert_transform`, :func:`concat` -- inverse and composition.
- :func:`transform_points`, :func:`transform_directions` -- apply a transform.
- :class:`Screw`, :func:`axis_angle_point_from_transform`,
  :func:`transform_from_axis_angle_point` -- a rigid motion as a rotation of ``angle``
  about the axis through ``point``, then a ``translation`` (cli.md's motion JSON);
  Chasles' decomposition, so the translation is along the axis when there is one.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from kr.geometry.formatting import measure_text
from kr.geometry.tolerance import DEFAULT, ROUNDING, Tolerance, unit

__all__ = [
    "IDENTITY",
    "unit_direction",
    "matrix_from_rpy",
    "rpy_from_matrix",
    "matrix_from_axis_angle",
    "axis_angle_from_matrix",
    "transform_from",
    "transform_from_xyz_rpy",
    "check_transform",
    "invert_transform",
    "concat",
    "transform_points",
    "transform_directions",
    "Screw",
    "axis_angle_point_from_transform",
    "transform_from_axis_angle_point",
]

#: The identity transform (read-only).
IDENTITY = np.eye(4)
IDENTITY.setflags(write=False)


def _vec3(v: ArrayLike, what: str) -> np.ndarray:
    arr = np.asarray(v, dtype=np.float64)
    if arr.shape != (3,):
        raise ValueError(f"expected {what} of 3 numbers, got shape {arr.shape}")
    return arr


def unit_direction(v: ArrayLike, tol: Tolerance = DEFAULT) -> np.ndarray:
    """``v`` scaled to length 1, also when its length overflows (components near 1e308).

    Raises
    ------
    ValueError
        For a vector that is not 3 finite numbers, or no longer than ``tol.linear``.
    """
    arr = _vec3(v, "a direction")
    # Plain floats for the common case (the loader normalises every feature's axis): the
    # sums numpy makes, to the bit, without its calls on three numbers.
    x, y, z = arr.tolist()
    if not (math.isfinite(x) and math.isfinite(y) and math.isfinite(z)):
        raise ValueError(f"expected a direction of finite numbers, got {arr.tolist()!r}")
    norm = math.sqrt(x * x + y * y + z * z)
    if norm == math.inf:
        return unit(arr / float(np.max(np.abs(arr))), tol)
    if norm <= tol.linear:
        raise ValueError(f"expected a non-zero vector, got {arr.tolist()!r}")
    return np.array((x / norm, y / norm, z / norm))


#: :func:`matrix_from_rpy` of (0, 0, 0), as the formula gives it.
_NO_TURN = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-0.0, 0.0, 1.0]])
_NO_TURN.setflags(write=False)


def _cross_matrix(a: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def matrix_from_rpy(rpy: ArrayLike) -> np.ndarray:
    """The 3x3 rotation Rz(yaw) Ry(pitch) Rx(roll) of URDF, angles in radians."""
    angles = _vec3(rpy, "rpy")
    if not angles.any() and not np.signbit(angles).any():
        # No turn at all, the most common pose: the formula's numbers (its -sin(pitch)
        # is -0.0) without six trigonometric calls.
        return _NO_TURN.copy()
    roll, pitch, yaw = angles
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def rpy_from_matrix(R: ArrayLike) -> np.ndarray:
    """URDF roll, pitch, yaw (radians) of a rotation; at pitch +-90 degrees roll is 0.

    Pitch is in [-pi/2, pi/2], roll and yaw in (-pi, pi].
    """
    m = np.asarray(R, dtype=np.float64)[:3, :3]
    cp = float(np.hypot(m[0, 0], m[1, 0]))
    pitch = float(np.arctan2(-m[2, 0], cp))
    if cp > ROUNDING:
        roll = float(np.arctan2(m[2, 1], m[2, 2]))
        yaw = float(np.arctan2(m[1, 0], m[0, 0]))
    else:
        # Gimbal lock: only yaw - roll (or yaw + roll) is defined; put it all in yaw.
        roll = 0.0
        yaw = float(np.arctan2(-m[0, 1], m[1, 1]))
    return np.array([roll, pitch, yaw])


def matrix_from_axis_angle(axis: ArrayLike, angle: float) -> np.ndarray:
    """The 3x3 rotation of ``angle`` radians about the unit vector ``axis`` (Rodrigues)."""
    a = _vec3(axis, "an axis")
    a = a / np.linalg.norm(a)
    K = _cross_matrix(a)
    # 1 - cos written as 2 sin^2(angle/2): no cancellation for small angles.
    return np.eye(3) + np.sin(angle) * K + 2.0 * np.sin(angle / 2.0) ** 2 * (K @ K)


def axis_angle_from_matrix(R: ArrayLike) -> tuple[np.ndarray | None, float]:
    """The unit axis and angle in [0, pi] of a rotation; axis None for the identity.

    Near 0 the axis comes from the skew part, near pi from the symmetric part, so
    both ends are exact to rounding. At exactly pi the axis sign is chosen so that
    its largest component is positive.
    """
    m = np.asarray(R, dtype=np.float64)[:3, :3]
    v = np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]])
    s = float(np.linalg.norm(v)) / 2.0
    c = (float(np.trace(m)) - 1.0) / 2.0
    angle = float(np.arctan2(s, c))
    if s == 0.0 and c > 0.0:
        return None, 0.0
    if c >= 0.0:
        return v / (2.0 * s), angle
    B = (m + m.T) / 2.0 - c * np.eye(3)
    col = int(np.argmax(np.diag(B)))
    axis = B[:, col] / np.linalg.norm(B[:, col])
    if float(np.dot(axis, v)) < 0.0:
        axis = -axis
    elif float(np.dot(axis, v)) == 0.0 and axis[int(np.argmax(np.abs(axis)))] < 0.0:
        axis = -axis
    return axis, angle


def transform_from(R: ArrayLike, p: ArrayLike) -> np.ndarray:
    """The 4x4 transform with rotation ``R`` (3x3) and translation ``p`` (3,)."""
    m = np.eye(4)
    m[:3, :3] = np.asarray(R, dtype=np.float64)
    m[:3, 3] = _vec3(p, "a translation")
    return m


def transform_from_xyz_rpy(xyz: ArrayLike = (0.0, 0.0, 0.0), rpy: ArrayLike = (0.0, 0.0, 0.0)) -> np.ndarray:
    """The 4x4 transform of a URDF origin: translation ``xyz``, rotation ``rpy`` in radians."""
    return transform_from(matrix_from_rpy(rpy), xyz)


def check_transform(m: ArrayLike, tol: Tolerance = DEFAULT) -> np.ndarray:
    """Return ``m`` as a float64 4x4 copy after checking it is a rigid transform.

    Raises
    ------
    ValueError
        When the shape is not 4x4, an entry is not finite, the last row is not
        0 0 0 1, or the rotation part is not orthonormal with determinant +1 within
        ``tol.angular``; the message says how far off it is.
    """
    arr = np.array(m, dtype=np.float64)
    if arr.shape != (4, 4):
        raise ValueError(f"expected a 4x4 matrix, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError("expected finite numbers in the matrix, got inf or nan")
    last = float(np.max(np.abs(arr[3] - (0.0, 0.0, 0.0, 1.0))))
    if last > tol.linear:
        raise ValueError(f"expected last row [0, 0, 0, 1], got {arr[3].tolist()!r}")
    R = arr[:3, :3]
    with np.errstate(over="ignore", invalid="ignore"):
        off = float(np.max(np.abs(R.T @ R - np.eye(3))))
    if not off <= tol.angular:
        raise ValueError(f"expected an orthonormal rotation part, got one off by {measure_text(off)} (R^T R - I)")
    det = float(np.linalg.det(R))
    if det < 0.0:
        raise ValueError(f"expected a rotation (determinant +1), got a reflection (determinant {measure_text(det)})")
    arr[3] = (0.0, 0.0, 0.0, 1.0)
    return arr


def invert_transform(A2B: ArrayLike) -> np.ndarray:
    """The inverse ``B2A`` of a rigid transform (transpose, not a general inverse)."""
    m = np.asarray(A2B, dtype=np.float64)
    R = m[:3, :3]
    return transform_from(R.T, -(R.T @ m[:3, 3]))


def concat(*transforms: ArrayLike) -> np.ndarray:
    """Compose transforms along a chain: ``concat(A2B, B2C) -> A2C`` (= B2C @ A2B).

    As in pytransform3d, the first argument is applied first.
    """
    if not transforms:
        return np.eye(4)
    result = np.asarray(transforms[0], dtype=np.float64)
    if len(transforms) == 1:
        return result.copy()
    for t in transforms[1:]:
        result = np.asarray(t, dtype=np.float64) @ result
    return result


def transform_points(A2B: ArrayLike, points: ArrayLike) -> np.ndarray:
    """Points (shape (3,) or (n, 3)) in frame A expressed in frame B."""
    m = np.asarray(A2B, dtype=np.float64)
    p = np.asarray(points, dtype=np.float64)
    return p @ m[:3, :3].T + m[:3, 3]


def transform_directions(A2B: ArrayLike, directions: ArrayLike) -> np.ndarray:
    """Directions (shape (3,) or (n, 3)) in frame A expressed in frame B (rotation only)."""
    m = np.asarray(A2B, dtype=np.float64)
    return np.asarray(directions, dtype=np.float64) @ m[:3, :3].T


class Screw(NamedTuple):
    """A rigid motion: rotate ``angle`` (rad, [0, pi]) about ``axis`` through ``point``, then translate.

    ``axis`` and ``point`` are None for a pure translation (angle 0). When there is an
    axis, ``point`` is the foot of the screw axis from the origin and ``translation``
    lies along the axis.
    """

    axis: np.ndarray | None
    angle: float
    point: np.ndarray | None
    translation: np.ndarray


def axis_angle_point_from_transform(m: ArrayLike, tol: Tolerance | None = None) -> Screw:
    """The screw decomposition of a rigid motion (Chasles).

    Parameters
    ----------
    m : array, shape (4, 4)
        The motion, in world coordinates: ``new_body2world = m @ old_body2world``.
    tol : Tolerance, optional
        When given, a rotation of at most ``tol.angular`` counts as none, so that
        rounding noise does not put the screw axis far away; without it the result
        is exact (round trip to rounding) however small the angle.

    Examples
    --------
    >>> s = axis_angle_point_from_transform(transform_from(matrix_from_axis_angle([0, 0, 1], np.pi / 2), [10, 0, 0]))
    >>> s.axis.tolist(), s.point.round(12).tolist(), s.translation.round(12).tolist()
    ([0.0, 0.0, 1.0], [5.0, 5.0, 0.0], [0.0, 0.0, 0.0])
    """
    arr = np.asarray(m, dtype=np.float64)
    t = arr[:3, 3].copy()
    axis, angle = axis_angle_from_matrix(arr[:3, :3])
    if axis is None or (tol is not None and angle <= tol.angular):
        return Screw(None, 0.0, None, t)
    along = float(np.dot(t, axis)) * axis
    perp = t - along
    # (I - R) restricted to the plane normal to the axis is 2 sin(angle/2) times a
    # quarter turn less angle/2; its inverse below is exact and well conditioned.
    half = angle / 2.0
    point = perp / 2.0 + (np.cos(half) / (2.0 * np.sin(half))) * np.cross(axis, perp)
    return Screw(axis, angle, point, along)


def transform_from_axis_angle_point(
    axis: ArrayLike | None, angle: float, point: ArrayLike | None = None, translation: ArrayLike = (0.0, 0.0, 0.0)
) -> np.ndarray:
    """The rigid motion: rotate ``angle`` rad about ``axis`` through ``point``, then translate.

    ``axis`` None means no rotation; ``point`` None means the origin.
    """
    t = _vec3(translation, "a translation").copy()
    if axis is None or angle == 0.0:
        return transform_from(np.eye(3), t)
    a = _vec3(axis, "an axis")
    a = a / np.linalg.norm(a)
    R = matrix_from_axis_angle(a, angle)
    if point is not None:
        p = _vec3(point, "a point")
        # (I - R) p without forming R p - p, which cancels for small angles.
        axp = np.cross(a, p)
        t = t - np.sin(angle) * axp - 2.0 * np.sin(angle / 2.0) ** 2 * np.cross(a, axp)
    return transform_from(R, t)
