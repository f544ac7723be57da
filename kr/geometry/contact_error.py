"""A curved contact's error as a solver needs it: a vector, zero exactly when it holds.

:func:`kr.solve.loop_errors.loop_vector` gives a flat against its error as 5 numbers in
tolerances; these are a curved contact's (:mod:`kr.geometry.curved`), of the same length,
so that a solver can take them up beside the flat ones.

- :func:`contact_error` -- the 5 numbers: a side's tilt or two axes' cross product, the gap
  (a seated ball's offset and height), the contact's distance from lying within the
  plane's outline (the sides' overlap, a ball on a side between its ends).
- :func:`contact_slack` -- how far inside the plane's outline the contact lies.
"""

from __future__ import annotations

import math

import numpy as np

from kr.geometry.curved import ordered, pair_of, patch, plane_of, seat_height, surface_of
from kr.geometry.features import PlacedFeature
from kr.geometry.relation_check import face_separation
from kr.geometry.tolerance import DEFAULT, Tolerance

__all__ = ["contact_error", "contact_slack"]


def _across(v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """The part of ``v`` at right angles to the unit ``a``."""
    return np.asarray(v - float(np.dot(v, a)) * a, dtype=np.float64)


def _outline_excess(c: PlacedFeature, o: PlacedFeature, tol: Tolerance) -> float:
    """How far (length) a side's or sphere's contact is from lying within a plane's outline by twice the tolerance."""
    sep = face_separation(patch(c, o), o)
    return max(0.0, sep + 2.0 * tol.linear) if math.isfinite(sep) else 0.0


def contact_error(a: PlacedFeature, b: PlacedFeature, tol: Tolerance = DEFAULT, *,
                  equalities_only: bool = False) -> np.ndarray:
    """A curved against's error as 5 numbers in tolerances (angles in the angular, lengths in the
    linear), zero exactly when it holds as :func:`shape_misses` and the outline check say: for a
    side on a plane its axis's component along the normal, the gap; for two sides their axes'
    cross product and the gap; for a sphere the gap (for a seated one its centre's offset from the
    hole's axis and its height off the seat); and, unless ``equalities_only``, how far the contact
    is from lying within the plane's outline (or the sides' overlap, a sphere on a side between its
    ends) by twice the tolerance. A pair no against joins is all zeros (the check refuses it).
    """
    out = np.zeros(5)
    found = pair_of(a.feature, b.feature)
    if found is None:
        return out
    c, o = ordered(a, b)
    kinds = (surface_of(c), surface_of(o))
    centre, r = np.asarray(c.origin, dtype=np.float64), float(c.feature.radius or 0.0)
    lin, ang = tol.linear, tol.angular
    if kinds[1] == "plane":
        n = np.asarray(o.axis, dtype=np.float64)
        if kinds[0] == "cylinder":
            out[0] = float(np.dot(c.axis, n)) / ang
        out[3] = (float(np.dot(n, centre - o.origin)) - r) / lin
        if not equalities_only:
            out[4] = _outline_excess(c, o, tol) / lin
    elif kinds == ("cylinder", "cylinder"):
        u = np.asarray(c.axis, dtype=np.float64)
        out[:3] = np.cross(u, o.axis) / ang
        out[3] = (float(np.linalg.norm(_across(o.origin - centre, u))) - r - float(o.feature.radius or 0.0)) / lin
        if not equalities_only:
            along = float(np.dot(o.origin - centre, u))
            half = (float(c.feature.length or 0.0) + float(o.feature.length or 0.0)) / 2.0
            out[4] = max(0.0, abs(along) - half + 2.0 * lin) / lin
    elif kinds[1] in ("sphere", "cylinder"):
        axis = None if kinds[1] == "sphere" else np.asarray(o.axis, dtype=np.float64)
        offset = centre - o.origin if axis is None else _across(centre - o.origin, axis)
        out[3] = (float(np.linalg.norm(offset)) - r - float(o.feature.radius or 0.0)) / lin
        if axis is not None and not equalities_only:
            beyond = abs(float(np.dot(centre - o.origin, axis))) - float(o.feature.length or 0.0) / 2.0
            out[4] = max(0.0, beyond + 2.0 * lin) / lin
    else:  # seated in a hole's mouth
        h = np.asarray(o.axis, dtype=np.float64)
        out[:3] = _across(centre - o.origin, h) / lin
        out[3] = (float(np.dot(centre - o.origin, h)) - seat_height(c.feature, o.feature)) / lin
    return out


def contact_slack(a: PlacedFeature, b: PlacedFeature, tol: Tolerance = DEFAULT) -> float:
    """How far (length) a curved contact on a plane lies inside the plane's outline beyond twice the
    tolerance (negative: not enough); infinite for contacts with no outline to keep to."""
    on_plane = plane_of(a, b)
    if on_plane is None:
        return math.inf
    curved, plane = on_plane
    sep = face_separation(patch(curved, plane), plane)
    return -(sep + 2.0 * tol.linear) if math.isfinite(sep) else math.inf
