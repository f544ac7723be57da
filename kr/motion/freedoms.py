"""The freedoms of a body or a set moving together, named as a user thinks of them (paper 8.4).

Glossary: the *allowed space* is the exact reference's orthonormal basis of world twists
(:func:`kr.dof.twists.exact_basis`; twists ``(w, v)`` as there, ``v`` the velocity of the
body point at the world origin); a *freedom* is one motion in it at unit rate: a slide
along a unit direction (per unit length), a turn about an axis through a point (per
radian, right-handed about the direction), or a screw (per radian of turn, advancing
``pitch`` along the axis per whole turn); the *centre* of a set is the volume-weighted
centroid of its solids.

- :class:`FreeMotion` -- one freedom: ``kind`` (:data:`TRANSLATE`, :data:`ROTATE`,
  :data:`SCREW`), ``direction``, ``point``, ``pitch``; :meth:`FreeMotion.twist` its unit
  twist, :meth:`FreeMotion.transform` the motion by an amount.
- :func:`free_motions` -- the freedoms of a named constraint, spanning its allowed space.
- :func:`centre_of` -- the centre of solids, where a plane's turn and a free body's turns
  are taken.

Which freedoms, by code: TL its line; TPR two slides in the plane (along world axes where
the plane holds them) and the turn about the normal through the centre; TLR the slide
along the axis and the turn about it through its point; RL that turn alone; HEL the
screw (one freedom: along and about the axis together); FREE slides along x, y and z and
turns about x, y and z through the centre; FIX and STATIONARY none. A space no code names
(OTHER), or any code not listed here, is split into its slides (the twists without a turn) and one turn or screw per
remaining direction of turning, each about the axis it has once the slides are taken out.
Directions are canonical (:meth:`kr.dof.constraints.Constraint.canonical`: the first
component beyond the angular tolerance positive); a turn through the centre is given
there, any other axis by its point nearest the world origin (as ``kr dof`` prints it).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from kr.dof.constraints import Constraint
from kr.dof.twists import SpaceSplit
from kr.geometry.collision import Solid
from kr.geometry.tolerance import ROUNDING, Tolerance
from kr.motion.feasibility import transform_from_twist

__all__ = ["TRANSLATE", "ROTATE", "SCREW", "FreeMotion", "free_motions", "centre_of", "canonical_direction",
           "in_plane_directions"]

TRANSLATE, ROTATE, SCREW = "translate", "rotate", "screw"

Vec3 = tuple[float, float, float]

_AXES = np.eye(3)

#: The codes named here one by one; any other (OTHER, a code added later) is split from its space.
_NAMED = frozenset({"TL", "TPR", "TLR", "RL", "HEL"})


def _vec3(x: ArrayLike) -> Vec3:
    a = np.asarray(x, dtype=np.float64).reshape(3)
    return (float(a[0]) + 0.0, float(a[1]) + 0.0, float(a[2]) + 0.0)


@dataclass(frozen=True)
class FreeMotion:
    """One freedom at unit rate: a slide along ``direction``, a turn about it through ``point``, or a screw.

    ``direction`` is a unit vector; ``point`` lies on the axis (None for a slide);
    ``pitch`` is a screw's advance along ``direction`` per whole turn (None otherwise).
    """

    kind: str
    direction: Vec3
    point: Vec3 | None = None
    pitch: float | None = None

    def twist(self) -> np.ndarray:
        """The world twist of the motion at unit rate: per unit length for a slide, per radian for a turn."""
        a = np.asarray(self.direction, dtype=np.float64)
        if self.kind == TRANSLATE:
            return np.r_[np.zeros(3), a]
        p = np.asarray(self.point, dtype=np.float64)
        lead = 0.0 if self.pitch is None else self.pitch / (2.0 * math.pi)
        return np.r_[a, np.cross(p, a) + lead * a]

    def transform(self, amount: float) -> np.ndarray:
        """The world motion (4x4, new pose = it @ old) of ``amount``: a length, or radians of turn."""
        return transform_from_twist(amount * self.twist())

    def advance(self, amount: float) -> float:
        """How far a point on the axis moves along it for ``amount`` (a screw's advance; a slide's amount)."""
        if self.kind == TRANSLATE:
            return amount
        return 0.0 if self.pitch is None else self.pitch * amount / (2.0 * math.pi)


def canonical_direction(v: ArrayLike, tol: Tolerance) -> Vec3:
    """``v`` as a unit vector whose first component beyond ``tol.angular`` is positive; a world axis when it is
    one but for rounding noise (a direction found by a decomposition carries some)."""
    a = np.asarray(v, dtype=np.float64).reshape(3)
    a = a / float(np.linalg.norm(a))
    for e in _AXES:
        if float(np.linalg.norm(np.cross(a, e))) <= ROUNDING:
            return _vec3(e)
    first = next((float(c) for c in a if abs(c) > tol.angular), 1.0)
    return _vec3(-a if first < 0.0 else a)


def _nearest_origin(point: ArrayLike, a: ArrayLike) -> Vec3:
    p = np.asarray(point, dtype=np.float64)
    u = np.asarray(a, dtype=np.float64)
    return _vec3(p - float(p @ u) * u)


def in_plane_directions(normal: ArrayLike, tol: Tolerance) -> tuple[Vec3, Vec3]:
    """Two orthogonal unit directions spanning the plane normal to ``normal``, along world axes where it holds them.

    The first is the world axis nearest the plane, laid into it; the second is at right
    angles to it in the plane. Both canonical.
    """
    n = np.asarray(normal, dtype=np.float64)
    n = n / float(np.linalg.norm(n))
    axis = _AXES[int(np.argmin(np.abs(n)))]
    first = axis - float(axis @ n) * n
    first_c = canonical_direction(first, tol)
    return first_c, canonical_direction(np.cross(n, first_c), tol)


def centre_of(solids: Sequence[Solid]) -> np.ndarray:
    """The volume-weighted centroid of ``solids`` (holes not taken out); the origin when there are none."""
    if not solids:
        return np.zeros(3)
    volumes = np.array([_volume(s) for s in solids])
    centres = np.array([np.asarray(s.body2world)[:3, 3] for s in solids])
    return np.asarray(volumes @ centres / float(volumes.sum()), dtype=np.float64)


def _volume(s: Solid) -> float:
    """A block's or a cylinder's volume; any other solid's bounding ball's."""
    if s.kind == "block":
        return float(np.prod(s.half_extents)) * 8.0
    if s.kind == "cylinder":
        return math.pi * s.round_radius ** 2 * 2.0 * float(s.half_extents[2])
    return 4.0 / 3.0 * math.pi * s.bounding_radius ** 3


def free_motions(constraint: Constraint, basis: ArrayLike, centre: ArrayLike, tol: Tolerance) -> list[FreeMotion]:
    """The freedoms of ``constraint`` (the exact answer for a set), spanning ``basis``, its allowed space.

    Parameters
    ----------
    constraint : Constraint
        The exact reference's answer (:func:`kr.dof.twists.exact_simplify`).
    basis : array, shape (k, 6)
        Its allowed space (:func:`kr.dof.twists.exact_basis`): what an OTHER answer is split from.
    centre : 3 numbers
        Where a plane's turn and a free body's turns are taken (:func:`centre_of`).

    Returns
    -------
    list of FreeMotion
        Slides first, then turns and screws; as many as the space has dimensions.
    """
    c = np.asarray(centre, dtype=np.float64).reshape(3)
    code = constraint.code
    if code in ("FIX", "STATIONARY"):
        return []
    if code == "FREE":
        slides = [FreeMotion(TRANSLATE, _vec3(e)) for e in _AXES]
        return slides + [FreeMotion(ROTATE, _vec3(e), _vec3(c)) for e in _AXES]
    if code not in _NAMED or constraint.cv is None:
        return _split(np.asarray(basis, dtype=np.float64).reshape(-1, 6), c, tol)
    a = canonical_direction(constraint.cv, tol)
    if code == "TL":
        return [FreeMotion(TRANSLATE, a)]
    if code == "TPR":
        first, second = in_plane_directions(a, tol)
        return [FreeMotion(TRANSLATE, first), FreeMotion(TRANSLATE, second), FreeMotion(ROTATE, a, _vec3(c))]
    point = _nearest_origin(constraint.point if constraint.point is not None else c, a)
    if code == "TLR":
        return [FreeMotion(TRANSLATE, a), FreeMotion(ROTATE, a, point)]
    if code == "RL":
        return [FreeMotion(ROTATE, a, point)]
    # HEL: a screw's hand, its pitch's sign, does not depend on which way its axis is written.
    return [FreeMotion(SCREW, a, point, float(constraint.pitch or 0.0))]


def _split(basis: np.ndarray, centre: np.ndarray, tol: Tolerance) -> list[FreeMotion]:
    """The freedoms of a space no code names: its slides, then a turn or screw per direction of turning."""
    if basis.shape[0] == 0:
        return []
    split = SpaceSplit(basis, centre, tol)
    out: list[FreeMotion] = []
    if len(split.slides):
        out += [FreeMotion(TRANSLATE, d) for d in _slide_directions(split.slides, tol)]
    for w in _turn_directions(split.turns, tol):
        a = np.asarray(w)
        point, advance = split.axis(a)
        lead = advance * 2.0 * math.pi
        if abs(lead) <= tol.linear:
            out.append(FreeMotion(ROTATE, _vec3(a), _nearest_origin(point, a)))
        else:
            out.append(FreeMotion(SCREW, _vec3(a), _nearest_origin(point, a), lead))
    return out


def _slide_directions(translations: np.ndarray, tol: Tolerance) -> list[Vec3]:
    """Orthonormal slide directions spanning ``translations``' rows: world axes where they hold them."""
    k = translations.shape[0]
    if k == 1:
        return [canonical_direction(translations[0], tol)]
    if k == 2:
        return list(in_plane_directions(np.cross(translations[0], translations[1]), tol))
    return [_vec3(e) for e in _AXES]


def _turn_directions(w_rows: np.ndarray, tol: Tolerance) -> list[Vec3]:
    """Orthonormal directions of turning spanning ``w_rows``: world axes where they hold them."""
    _, s, vt = np.linalg.svd(w_rows, full_matrices=False)
    span = vt[s > tol.angular]
    if span.shape[0] == 3:
        return [_vec3(e) for e in _AXES]
    if span.shape[0] == 2:
        return list(in_plane_directions(np.cross(span[0], span[1]), tol))
    return [canonical_direction(row, tol) for row in span]
