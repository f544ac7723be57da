"""The smallest in-plane shift that makes two coplanar faces overlap (paper 8.4, face overlap).

Glossary: *outline* a face's boundary in the contact plane: a rectangle (convex polygon),
a disc or the whole plane; ``t`` a translation in the plane, in the fixed face's 2-D
coordinates (its x and y axes); ``depth`` how deeply the outlines must overlap, the same
measure as :func:`kr.geometry.relation_check.face_separation` (negated): the shortest in-plane
translation that would pull them apart.

- :func:`overlap_shift` -- the shortest world translation, in the fixed face's plane,
  after which the moving face's outline overlaps the fixed one's by at least ``depth``.

The set of translations ``t`` after which two convex outlines overlap by ``depth`` or
more is convex: for two rectangles it is their Minkowski difference shrunk by ``depth``,
an intersection of half-planes whose normals are the rectangles' edge normals; for a
disc it is the other outline grown by the radius less ``depth``. The shortest ``t`` is
the point of that set nearest the origin, found exactly (no iteration): for half-planes,
among the projections of the origin on each line and the corners where two lines meet.
"""

from __future__ import annotations

import math

import numpy as np

from kr.errors import NoOverlapError
from kr.geometry.features import PlacedFeature
from kr.geometry.formatting import measure_text
from kr.geometry.tolerance import SOLVER_ROUNDING

__all__ = ["overlap_shift", "NoOverlapError"]




def _outline(face: PlacedFeature, onto: PlacedFeature) -> tuple[str, np.ndarray, np.ndarray, np.ndarray, float]:
    """(kind, centre (2,), axes (2, 2) rows, half extents (2,), radius) in ``onto``'s plane.

    A rectangle has half extents (radius 0), a disc a radius (half extents 0), a plane neither.
    """
    f = face.feature
    basis = np.vstack((onto.xdir, onto.ydir))
    centre = basis @ (face.origin - onto.origin)
    if f.extent is not None:
        axes = np.vstack((basis @ face.xdir, basis @ face.ydir))
        axes /= np.linalg.norm(axes, axis=1)[:, None]
        return "rect", centre, axes, np.asarray(f.extent, dtype=np.float64), 0.0
    if f.radius is not None:
        return "disc", centre, np.eye(2), np.zeros(2), float(f.radius)
    return "plane", centre, np.eye(2), np.zeros(2), 0.0


def _rect_support(centre: np.ndarray, axes: np.ndarray, half: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """max over the rectangle of n . x, for each row n of ``normals``."""
    return normals @ centre + np.abs(normals @ axes.T) @ half


def _nearest_in_halfplanes(normals: np.ndarray, bounds: np.ndarray) -> np.ndarray | None:
    """The point nearest the origin of {t : normals @ t <= bounds}; None when empty.

    The candidates are the origin, its projection on each line and each pair of lines'
    crossing; the nearest feasible one is the answer (the region is convex). In plain
    floats: a handful of lines, where numpy's per-call cost is most of the time.
    """
    rows = [(float(a), float(b)) for a, b in normals.tolist()]
    limits = [float(h) for h in bounds.tolist()]
    slack = SOLVER_ROUNDING * (1.0 + max(abs(h) for h in limits))
    if min(limits) >= -slack:
        return np.zeros(2)  # the origin is inside: the faces overlap as deeply as asked already
    lines = list(zip(rows, limits, strict=True))

    def feasible(x: float, y: float) -> bool:
        return all(a * x + b * y <= h + slack for (a, b), h in lines)

    best: tuple[float, float] | None = None
    best_d = math.inf

    def consider(x: float, y: float) -> None:
        nonlocal best, best_d
        d = x * x + y * y
        if d < best_d and feasible(x, y):
            best, best_d = (x, y), d

    for (a, b), h in lines:  # the origin's projection on each line (normals are unit vectors)
        consider(a * h, b * h)
    for k, ((a1, b1), h1) in enumerate(lines):
        for (a2, b2), h2 in lines[k + 1:]:
            det = a1 * b2 - b1 * a2
            if abs(det) > SOLVER_ROUNDING:
                consider((h1 * b2 - h2 * b1) / det, (a1 * h2 - a2 * h1) / det)
    return None if best is None else np.array(best)


def _polygon_nearest(point: np.ndarray, centre: np.ndarray, axes: np.ndarray, half: np.ndarray) -> np.ndarray:
    """The point of the (filled) rectangle nearest ``point``."""
    local = axes @ (point - centre)
    return centre + np.clip(local, -half, half) @ axes


def _disc_shift(point: np.ndarray, reach: float, centre: np.ndarray, axes: np.ndarray,
                half: np.ndarray) -> np.ndarray | None:
    """Shortest u with the rectangle's distance from ``point + u`` at most ``reach`` (may be < 0)."""
    if reach >= 0.0:
        q = _polygon_nearest(point, centre, axes, half)
        gap = float(np.linalg.norm(point - q))
        if gap <= reach:
            return np.zeros(2)
        return (q - point) * (1.0 - reach / gap)
    normals = np.vstack((axes, -axes))
    bounds = _rect_support(centre, axes, half, normals) + reach - normals @ point
    return _nearest_in_halfplanes(normals, bounds)


def overlap_shift(moving: PlacedFeature, fixed: PlacedFeature, depth: float) -> np.ndarray:
    """The shortest world translation in ``fixed``'s plane after which the faces overlap by ``depth``.

    Both faces are taken as lying in ``fixed``'s plane (the caller has already turned and
    lifted ``moving`` there); zero when they already overlap that deeply.

    Parameters
    ----------
    moving, fixed : PlacedFeature
        Faces (rectangles, discs or unbounded planes).
    depth : float
        The overlap wanted, >= 0, in the measure of :func:`kr.geometry.relation_check.face_separation`.

    Returns
    -------
    numpy.ndarray, shape (3,)
        A world vector at right angles to ``fixed``'s normal.

    Raises
    ------
    NoOverlapError
        When the outlines are too small to overlap by ``depth`` at all.
    """
    kind_a, ca, axes_a, size_a, radius_a = _outline(fixed, fixed)
    kind_b, cb, axes_b, size_b, radius_b = _outline(moving, fixed)
    t: np.ndarray | None
    if kind_a == "plane" or kind_b == "plane":
        t = np.zeros(2)
    elif kind_a == "disc" and kind_b == "disc":
        reach = radius_a + radius_b - depth
        gap = float(np.linalg.norm(ca - cb))
        if reach < 0.0:
            t = None
        elif gap <= reach:
            t = np.zeros(2)
        else:
            t = (ca - cb) * (1.0 - reach / gap)
    elif kind_b == "disc":
        t = _disc_shift(cb, radius_b - depth, ca, axes_a, size_a)
    elif kind_a == "disc":
        u = _disc_shift(ca, radius_a - depth, cb, axes_b, size_b)
        t = None if u is None else -u
    else:
        normals = np.vstack((axes_a, -axes_a, axes_b, -axes_b))
        # Overlap along n of A and B + t: support_A(n) - (min over B of n.x) - n.t >= depth.
        bounds = _rect_support(ca, axes_a, size_a, normals) + _rect_support(cb, axes_b, size_b, -normals) - depth
        t = _nearest_in_halfplanes(normals, bounds)
    if t is None:
        raise NoOverlapError(
            f"faces {moving.feature.ref} and {fixed.feature.ref} are too small to overlap by {measure_text(depth)}")
    return t[0] * fixed.xdir + t[1] * fixed.ydir
