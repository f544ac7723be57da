"""Where two bodies touch, as drawn: the contact patch of an against, in world coordinates.

Glossary: an *outline* is a flat face's boundary in a plane's 2-D coordinates (its x
and y axes): a rectangle's four corners, a disc's :data:`~kr.io.plot.bodies.CIRCLE_POINTS`
points, or none for an unbounded face; a *patch* is what is drawn where the contact is.

- :class:`Patch` -- a relation's patch: ``shape`` ``"area"`` (a filled polygon), ``"line"``
  (a segment), ``"point"`` or ``"ring"`` (a closed circle), and its world points.
- :func:`contact_patch` -- the patch of an against between two placed features:
  two flat faces touch where their outlines overlap (their intersection in the first
  face's plane); a cylinder's side on a plane face along its line, cut to the face's
  outline; two parallel sides along the line between them, where both reach; a sphere
  at a point (on a plane, a sphere or a side); a sphere seated in a round hole's mouth
  on the mouth's rim. The curved contacts are read with :mod:`kr.geometry.curved`
  (:func:`~kr.geometry.curved.ordered`, :func:`~kr.geometry.curved.contact_of`,
  :func:`~kr.geometry.curved.patch`), as the load check reads them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kr.geometry.curved import contact_of, ordered, patch, surface_of
from kr.geometry.features import PlacedFeature
from kr.geometry.tolerance import DRAWING_ROUNDING
from kr.io.plot.bodies import CIRCLE_POINTS

__all__ = ["Patch", "contact_patch", "AREA", "LINE", "POINT", "RING"]

AREA, LINE, POINT, RING = "area", "line", "point", "ring"


@dataclass(frozen=True)
class Patch:
    """A relation's contact patch: ``shape`` (AREA, LINE, POINT, RING) and its world ``points``, shape (n, 3)
    (a polygon's corners in order, a segment's two ends, one point, a ring's points)."""

    relation: str
    shape: str
    points: np.ndarray


def _circle(n: int) -> np.ndarray:
    t = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    return np.stack([np.cos(t), np.sin(t)], axis=1)


def _outline(face: PlacedFeature, onto: PlacedFeature) -> np.ndarray | None:
    """``face``'s outline in ``onto``'s plane, counter-clockwise, shape (n, 2); None when unbounded."""
    f = face.feature
    basis = np.vstack((onto.xdir, onto.ydir))
    centre = basis @ (face.origin - onto.origin)
    if f.extent is not None:
        hx, hy = float(f.extent[0]), float(f.extent[1])
        fx, fy = basis @ face.xdir, basis @ face.ydir
        corners = np.array([centre + sx * hx * fx + sy * hy * fy for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1))])
    elif f.radius is not None:
        corners = centre + float(f.radius) * _circle(CIRCLE_POINTS)
    else:
        return None
    return corners if _area(corners) >= 0.0 else corners[::-1]


def _area(poly: np.ndarray) -> float:
    """Twice the signed area of a polygon (positive counter-clockwise)."""
    x, y = poly[:, 0], poly[:, 1]
    return float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def _clip(subject: np.ndarray, window: np.ndarray) -> np.ndarray:
    """The part of the polygon ``subject`` inside the convex counter-clockwise ``window`` (Sutherland-Hodgman)."""
    out = [tuple(p) for p in subject]
    for a, b in zip(window, np.roll(window, -1, axis=0), strict=True):
        edge = b - a
        if not out:
            break
        points, out = out, []

        def side(p: tuple[float, float], a: np.ndarray = a, edge: np.ndarray = edge) -> float:
            return float(edge[0] * (p[1] - a[1]) - edge[1] * (p[0] - a[0]))

        for i, p in enumerate(points):
            q = points[(i + 1) % len(points)]
            sp, sq = side(p), side(q)
            if sp >= 0.0:
                out.append(p)
            if (sp >= 0.0) != (sq >= 0.0):
                t = sp / (sp - sq)
                out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return np.array(out, dtype=np.float64).reshape(-1, 2)


def _clip_segment(start: np.ndarray, end: np.ndarray, window: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """The part of a segment inside the convex counter-clockwise ``window`` (Cyrus-Beck); None when outside."""
    lo, hi, d = 0.0, 1.0, end - start
    for a, b in zip(window, np.roll(window, -1, axis=0), strict=True):
        edge = b - a
        at = float(edge[0] * (start[1] - a[1]) - edge[1] * (start[0] - a[0]))  # >= 0 inside
        rate = float(edge[0] * d[1] - edge[1] * d[0])
        if abs(rate) <= DRAWING_ROUNDING:
            if at < 0.0:
                return None
            continue
        t = -at / rate
        if rate > 0.0:
            lo = max(lo, t)
        else:
            hi = min(hi, t)
    if lo > hi:
        return None
    return start + lo * d, start + hi * d


def _to_world(onto: PlacedFeature, uv: np.ndarray) -> np.ndarray:
    return np.asarray(onto.origin + np.outer(uv[:, 0], onto.xdir) + np.outer(uv[:, 1], onto.ydir))


def _flat(rel: str, a: PlacedFeature, b: PlacedFeature) -> Patch | None:
    outline_a, outline_b = _outline(a, a), _outline(b, a)
    if outline_a is None:
        common = outline_b
    elif outline_b is None:
        common = outline_a
    else:
        common = _clip(outline_a, outline_b)
    if common is None:  # two unbounded planes: no place to draw
        return None
    if len(common) < 3 or abs(_area(common)) <= DRAWING_ROUNDING:
        return None
    return Patch(rel, AREA, _to_world(a, common))


def _line_on_plane(rel: str, side: PlacedFeature, plane: PlacedFeature) -> Patch | None:
    line = patch(side, plane)  # the side's line in the plane, of no width
    half = float(line.feature.extent[0]) if line.feature.extent is not None else 0.0
    ends = np.array([line.origin - half * line.xdir, line.origin + half * line.xdir])
    outline = _outline(plane, plane)
    if outline is None:
        return Patch(rel, LINE, ends)
    basis = np.vstack((plane.xdir, plane.ydir))
    uv = (ends - plane.origin) @ basis.T
    cut = _clip_segment(uv[0], uv[1], outline)
    return None if cut is None else Patch(rel, LINE, _to_world(plane, np.array(cut)))


def _line_between_sides(rel: str, c: PlacedFeature, o: PlacedFeature) -> Patch | None:
    contact = contact_of(c, o)
    u = np.asarray(c.axis, dtype=np.float64)
    on_line = c.origin + float(c.feature.radius or 0.0) * np.asarray(contact.normal)
    mine = float(c.feature.length or 0.0) / 2.0
    theirs, at = float(o.feature.length or 0.0) / 2.0, float(np.dot(o.origin - c.origin, u))
    lo, hi = max(-mine, at - theirs), min(mine, at + theirs)
    if lo > hi:
        return None
    return Patch(rel, LINE, np.array([on_line + lo * u, on_line + hi * u]))


def contact_patch(rel: str, first: PlacedFeature, second: PlacedFeature) -> Patch | None:
    """The patch of the against ``rel`` between ``first`` and ``second`` as they are placed (None: nothing to draw).

    Raises
    ------
    ValueError
        For features no against joins (the loader refuses them first).
    """
    c, o = ordered(first, second)
    kinds = (surface_of(c), surface_of(o))
    if kinds == ("plane", "plane"):
        return _flat(rel, first, second)
    if kinds == ("cylinder", "plane"):
        return _line_on_plane(rel, c, o)
    if kinds == ("cylinder", "cylinder"):
        return _line_between_sides(rel, c, o)
    radius = float(c.feature.radius or 0.0)
    centre = np.asarray(c.origin, dtype=np.float64)
    if kinds[1] == "hole":  # a sphere seated on the mouth's rim
        ring = float(o.feature.radius or 0.0) * _circle(CIRCLE_POINTS)
        return Patch(rel, RING, _to_world(o, ring))
    if kinds[1] == "plane":
        n = np.asarray(o.axis, dtype=np.float64)
        return Patch(rel, POINT, (centre - float(np.dot(n, centre - o.origin)) * n)[None, :])
    normal = np.asarray(contact_of(c, o).normal, dtype=np.float64)
    if kinds[1] == "sphere":  # the normal runs from this sphere's centre to the other's
        return Patch(rel, POINT, (centre + radius * normal)[None, :])
    return Patch(rel, POINT, (centre - radius * normal)[None, :])  # on a side: the normal runs out of it
