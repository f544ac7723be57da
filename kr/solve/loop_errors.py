"""Loop errors as vectors: how far a relation is from holding, in tolerances, zero when it holds.

The paper closes a loop by iterating its loop equation until the error is gone
(:func:`kr.motion.establish.loop_error` measures that error as one motion). To move
several bodies at once the solver needs the error as a vector it can differentiate:

- :func:`loop_vector` -- the error of an against, fit or thread between two placed
  features, each component in units of the tolerance that judges it (the linear one for
  distances, the angular one for directions), so that a relation the loader accepts has
  every component below 1, and a least-squares step weighs a millimetre and a radian as
  the file's tolerances do.
- :func:`inequality_slack` -- how far inside its range a relation's inequality is.
- :func:`size_misses` -- what no pose can mend: profiles that do not fit, a thread's
  profile or pitch.

Components, by kind (``n`` normals, ``o`` face centres; ``a`` axes, ``t`` the shaft's
tip, ``m`` the hole's mouth):

- against: ``n1 + n2`` (3), the distance of ``o1`` from the second plane (1), and how
  far the outlines are from overlapping by twice the linear tolerance (1; 0 once they do);
- fit and thread: ``a_shaft + a_hole`` (3), the tip's offset from the hole's axis (3),
  how far the insertion depth is outside its range (1), and for a key the distance of
  its x axis from the nearest orientation its slot admits (3; 0 for round profiles).

The inequalities (overlap, depth) count only while violated, so that a relation holding
is a zero vector and the solver's steps leave inner positions alone.
"""

from __future__ import annotations

import math

import numpy as np

from kr.geometry.contact_error import contact_error, contact_slack
from kr.geometry.curved import is_curved_against
from kr.geometry.features import PlacedFeature
from kr.geometry.relation_check import (
    check_thread,
    depth_range,
    face_separation,
    insertion_depth,
    key_orientations,
    profile_misses,
)
from kr.geometry.tolerance import Tolerance

__all__ = ["loop_vector", "inequality_slack", "size_misses", "LENGTHS"]

#: The length of each kind's loop vector.
LENGTHS = {"against": 5, "fit": 10, "thread": 10}


def loop_vector(kind: str, first: PlacedFeature, second: PlacedFeature, tol: Tolerance,
                clearance: float | None = None, *, equalities_only: bool = False) -> np.ndarray:
    """The loop error of ``first`` ``kind`` ``second`` (see the module), in tolerances.

    ``equalities_only`` leaves the inequality terms (overlap, depth) at zero: what
    decides whether the faces or axes meet at all, at a fraction of the cost.
    """
    if kind == "against" and is_curved_against(first.feature, second.feature):
        return contact_error(first, second, tol, equalities_only=equalities_only)
    if kind == "against":
        return _against(first, second, tol, equalities_only)
    return _fit(first, second, tol, clearance, equalities_only)


def _against(a: PlacedFeature, b: PlacedFeature, tol: Tolerance, equalities_only: bool) -> np.ndarray:
    out = np.zeros(5)
    na, nb = a.axis, b.axis
    out[:3] = (na + nb) / tol.angular
    out[3] = float(np.dot(a.origin - b.origin, nb)) / tol.linear
    if not equalities_only:
        sep = face_separation(a, b)
        out[4] = max(0.0, sep + 2.0 * tol.linear) / tol.linear if math.isfinite(sep) else 0.0
    return out


def _fit(shaft: PlacedFeature, hole: PlacedFeature, tol: Tolerance, clearance: float | None,
         equalities_only: bool) -> np.ndarray:
    out = np.zeros(10)
    a_s, a_h = shaft.axis, hole.axis
    out[:3] = (a_s + a_h) / tol.angular
    offset = shaft.origin - hole.origin
    out[3:6] = (offset - float(np.dot(offset, a_h)) * a_h) / tol.linear
    if not equalities_only:
        least, most = depth_range(shaft.feature, hole.feature)
        depth = insertion_depth(shaft, hole)
        out[6] = (depth - min(max(depth, least), most)) / tol.linear
    if shaft.feature.profile == "rect":
        same, turned = key_orientations(shaft.feature, hole.feature, tol, clearance)
        targets = ([hole.xdir, -hole.xdir] if same else []) + ([hole.ydir, -hole.ydir] if turned else [])
        if targets:
            x = shaft.xdir
            nearest = min(targets, key=lambda t: float(np.dot(x - t, x - t)))
            out[7:10] = (x - nearest) / tol.angular
    return out


def inequality_slack(kind: str, first: PlacedFeature, second: PlacedFeature, tol: Tolerance) -> float:
    """How far (length units) the relation's inequality is inside its range: the outlines'
    overlap beyond twice the linear tolerance, or the depth from the nearer end of its range;
    negative when violated."""
    if kind == "against" and is_curved_against(first.feature, second.feature):
        return contact_slack(first, second, tol)
    if kind == "against":
        sep = face_separation(first, second)
        return -(sep + 2.0 * tol.linear) if math.isfinite(sep) else math.inf
    least, most = depth_range(first.feature, second.feature)
    depth = insertion_depth(first, second)
    return min(depth - least, most - depth)


def size_misses(kind: str, first: PlacedFeature, second: PlacedFeature, tol: Tolerance,
                clearance: float | None = None, pitch: float | None = None) -> list[str]:
    """Why the relation can hold in no pose at all (its profiles, a thread's pitch); empty if it can."""
    if kind == "against":
        return []
    misses = list(profile_misses(first.feature, second.feature, tol, clearance))
    if kind == "thread":
        # check_thread's own messages for what is not a matter of pose.
        misses += [m for m in check_thread(first, second, pitch or 0.0, tol, clearance)
                   if m.startswith(("a thread needs", "expected a positive pitch"))]
    return misses
