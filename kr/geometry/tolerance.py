"""The one tolerance policy of the project: linear and angular, and the tests built on it.

Glossary: ``u``, ``v`` direction vectors (any length, not zero); ``p`` a point;
``a`` an axis direction; ``tol`` a :class:`Tolerance`.

- :class:`Tolerance` -- the linear (length units of the file) and angular (radians)
  tolerances; an assembly file may override either (``tolerance:`` key).
- :data:`DEFAULT` -- the project's defaults.
- :func:`unit` -- normalise, refusing a (near) zero vector.
- :func:`is_parallel`, :func:`is_perpendicular` -- directions compared up to sign,
  because a constraint vector's sign carries no meaning.
- :func:`is_opposite` -- where the sign does matter
  (outward normals of faces in contact, a shaft pointing into a hole).
- :func:`is_point_on_line`, :func:`is_coaxial` -- axis positions, which the paper
  ignores and we do not.
- :data:`ROUNDING` -- the relative size below which a computed number is floating-point
  rounding noise (a rank cut, a zero test on a computed length, gimbal lock).
- :data:`SOLVER_ROUNDING` -- the tighter allowance of the exact little solvers (the
  collision simplex, the overlap's half-planes).
- :data:`DRAWING_ROUNDING`, :data:`DRAWING_DECIMALS` -- what a drawing takes for nothing;
  :data:`SVG_PIXEL_ROUNDING` -- how far an SVG coordinate may be off, in pixels.
- :data:`MEASURE_DIGITS` -- how many significant digits a printed measurement keeps at
  least.

The numeric thresholds that are not the user's tolerance live here too, so that there is
one place to look; a module that needs one imports it by name.

Every geometric comparison in ``kr`` goes through these functions, so that changing
the policy (say, relative instead of absolute lengths) happens here and nowhere else.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

__all__ = [
    "Tolerance",
    "DEFAULT",
    "unit",
    "is_parallel",
    "is_perpendicular",
    "is_opposite",
    "is_point_on_line",
    "is_coaxial",
    "distance_point_to_line",
    "angle_between",
    "cross3",
    "ROUNDING",
    "SOLVER_ROUNDING",
    "DRAWING_ROUNDING",
    "DRAWING_DECIMALS",
    "SVG_PIXEL_ROUNDING",
    "MEASURE_DIGITS",
]


@dataclass(frozen=True)
class Tolerance:
    """Absolute tolerances: ``linear`` in the file's length unit, ``angular`` in radians.

    Two directions are parallel when the sine of the angle between them is at most
    ``angular``; two points coincide when they are at most ``linear`` apart.
    """

    linear: float = 1.0e-6
    angular: float = 1.0e-6

    def __post_init__(self) -> None:
        for name in ("linear", "angular"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and np.isfinite(value) and value > 0):
                raise ValueError(f"tolerance {name} must be a positive number, got {value!r}")


DEFAULT = Tolerance()

#: Relative size below which a computed number is rounding noise, not a quantity:
#: about 4500 ulps of 1.0, far below any tolerance a file may set (those are checked
#: positive, and are in practice 1e-9 or more) and far above double rounding.
ROUNDING = 1.0e-12

#: The rounding allowance of the exact little solvers, relative to the size of their
#: problem (the simplex of :mod:`~kr.geometry.collision`, the half-plane corners of
#: :mod:`~kr.geometry.overlap`): 64 ulps of 1.0, so that a corner a solver computed
#: itself still counts as on its boundary; no geometric tolerance.
SOLVER_ROUNDING = 64.0 * float(np.finfo(np.float64).eps)

#: Drawings only: the decimal places to which outline points are snapped before their
#: hull is taken, and the size below which a drawn quantity is nothing (the sine between
#: a cylinder's axis and the line of sight when it is seen end on). Far below a pixel at
#: any scale a drawing uses, far above the rounding of a projection.
DRAWING_DECIMALS = 9
DRAWING_ROUNDING = 10.0**-DRAWING_DECIMALS

#: How far an SVG coordinate may be off, in pixels: half a hundredth of a pixel, so that
#: coordinates print with two decimals at most and no drawing moves visibly.
SVG_PIXEL_ROUNDING = 0.005

#: The significant digits a printed measurement keeps at least (a miss just past the
#: tolerance must not print as the tolerance itself); see
#: :func:`kr.geometry.formatting.measure_text`.
MEASURE_DIGITS = 2


def _vec(v: ArrayLike) -> np.ndarray:
    return np.asarray(v, dtype=np.float64).reshape(3)


def unit(v: ArrayLike, tol: Tolerance = DEFAULT) -> np.ndarray:
    """Return ``v`` scaled to length 1; raise ``ValueError`` for a vector shorter than ``tol.linear``."""
    arr = _vec(v)
    norm = float(np.linalg.norm(arr))
    if norm <= tol.linear:
        raise ValueError(f"expected a non-zero vector, got {arr.tolist()!r}")
    return arr / norm


def cross3(a: Sequence[float] | np.ndarray, b: Sequence[float] | np.ndarray) -> np.ndarray:
    """The cross product of two 3-vectors (numpy's general ``cross`` costs ten times more for one pair)."""
    a0, a1, a2 = float(a[0]), float(a[1]), float(a[2])
    b0, b1, b2 = float(b[0]), float(b[1]), float(b[2])
    return np.array((a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0))


def _floats3(v: ArrayLike) -> tuple[float, float, float]:
    """A 3-vector as three Python floats (a tuple of floats as it is; anything else through numpy)."""
    if type(v) is tuple and len(v) == 3:
        x, y, z = v
        if type(x) is float and type(y) is float and type(z) is float:
            return x, y, z
    x, y, z = _vec(v).tolist()
    return x, y, z


def _sin_cos(u: ArrayLike, v: ArrayLike) -> tuple[float, float]:
    # Plain floats: numpy's calls cost several times the arithmetic on three numbers
    # (the loader compares 100,000s of directions); the same sums, to the bit.
    a0, a1, a2 = _floats3(u)
    b0, b1, b2 = _floats3(v)
    na = math.sqrt(a0 * a0 + a1 * a1 + a2 * a2)
    nb = math.sqrt(b0 * b0 + b1 * b1 + b2 * b2)
    if na == 0.0 or nb == 0.0:
        raise ValueError("direction vectors must not be zero")
    a0, a1, a2 = a0 / na, a1 / na, a2 / na
    b0, b1, b2 = b0 / nb, b1 / nb, b2 / nb
    c0, c1, c2 = a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0
    return math.sqrt(c0 * c0 + c1 * c1 + c2 * c2), a0 * b0 + a1 * b1 + a2 * b2


def is_parallel(u: ArrayLike, v: ArrayLike, tol: Tolerance = DEFAULT) -> bool:
    """Are ``u`` and ``v`` parallel or anti-parallel (sign ignored)?"""
    sin, _ = _sin_cos(u, v)
    return sin <= tol.angular


def is_perpendicular(u: ArrayLike, v: ArrayLike, tol: Tolerance = DEFAULT) -> bool:
    """Are ``u`` and ``v`` at right angles?"""
    _, cos = _sin_cos(u, v)
    return abs(cos) <= tol.angular


def is_opposite(u: ArrayLike, v: ArrayLike, tol: Tolerance = DEFAULT) -> bool:
    """Do ``u`` and ``v`` point opposite ways (outward normals of faces in contact)?"""
    sin, cos = _sin_cos(u, v)
    return sin <= tol.angular and cos < 0.0


def angle_between(u: ArrayLike, v: ArrayLike) -> float:
    """The angle between two directions in radians, in [0, pi], stable near 0 and pi."""
    sin, cos = _sin_cos(u, v)
    return float(np.arctan2(sin, cos))


def distance_point_to_line(p: ArrayLike, point: ArrayLike, a: ArrayLike) -> float:
    """Distance from ``p`` to the line through ``point`` along direction ``a``."""
    d = unit(a)
    w = _vec(p) - _vec(point)
    return float(np.linalg.norm(w - np.dot(w, d) * d))


def is_point_on_line(p: ArrayLike, point: ArrayLike, a: ArrayLike, tol: Tolerance = DEFAULT) -> bool:
    """Is ``p`` within ``tol.linear`` of the line through ``point`` along ``a``?"""
    return distance_point_to_line(p, point, a) <= tol.linear


def is_coaxial(
    p1: ArrayLike, a1: ArrayLike, p2: ArrayLike, a2: ArrayLike, tol: Tolerance = DEFAULT
) -> bool:
    """Are the lines (p1, a1) and (p2, a2) the same line (directions up to sign)?"""
    return is_parallel(a1, a2, tol) and is_point_on_line(p2, p1, a1, tol)
