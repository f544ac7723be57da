"""Do relations hold in the poses? Each check returns its misses, empty when it holds.

Glossary: ``a``, ``b`` placed faces; ``shaft``, ``hole`` placed shafts and holes (see
:class:`kr.geometry.features.PlacedFeature`); a *miss* is one sentence saying by how much
(distance, angle) one condition fails; ``separation`` of two outlines in a plane is
their distance when apart, minus their overlap depth when they overlap.

- :func:`check_against` -- faces coplanar, outward normals opposite, outlines overlap.
- :func:`face_gap`, :func:`face_separation` -- the distance and in-plane separation of two faces.
- :func:`check_fit` -- axes coincident and opposite, profiles matching, insertion depth
  within the shaft's length and (unless through) the hole's depth.
- :func:`insertion_depth` -- from the hole's mouth to the shaft's tip, measured into the hole.
- :func:`check_thread` -- a circular fit with a positive pitch.
- :func:`check_relation` -- any of the above by relation kind.
- :data:`UNCOMPUTABLE` -- the one miss of a relation whose numbers overflow: refused,
  never passed by a comparison with nan.

The drivers use these to confirm that a relation holds after a motion.
"""

from __future__ import annotations

import numpy as np

from kr.geometry.features import PlacedFeature
from kr.geometry.formatting import measure_text, number_text
from kr.geometry.tolerance import (
    DEFAULT,
    Tolerance,
    angle_between,
    distance_point_to_line,
    is_opposite,
    is_parallel,
    is_perpendicular,
)

__all__ = [
    "check_against",
    "face_gap",
    "face_separation",
    "check_fit",
    "insertion_depth",
    "check_thread",
    "check_relation",
    "UNCOMPUTABLE",
]


def _length(x: float, tol: Tolerance) -> str:
    """A computed length in a miss, to the tolerance it misses."""
    return measure_text(x, tol.linear)


def _deg(rad: float, tol: Tolerance) -> str:
    """A computed angle in a miss, in degrees, to the tolerance it misses."""
    return f"{measure_text(float(np.degrees(rad)), float(np.degrees(tol.angular)))} degrees"


def face_gap(a: PlacedFeature, b: PlacedFeature) -> float:
    """The larger of the distances of each face's origin from the other's plane."""
    w = b.origin - a.origin
    return max(abs(float(np.dot(a.axis, w))), abs(float(np.dot(b.axis, w))))


def _outline(face: PlacedFeature, onto: PlacedFeature) -> tuple[str, np.ndarray, float] | None:
    """A face's outline in the 2-D coordinates of ``onto``'s plane: polygon or disc; None when unbounded."""
    f = face.feature
    origin, x, y = onto.origin, onto.xdir, onto.ydir
    if f.extent is not None:
        hx, hy = f.extent
        signs = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]])
        corners = face.origin + (signs * (hx, hy)) @ np.vstack((face.xdir, face.ydir))
        rel = corners - origin
        return "polygon", np.column_stack((rel @ x, rel @ y)), 0.0
    if f.radius is not None:
        rel = face.origin - origin
        return "disc", np.array([rel @ x, rel @ y]), float(f.radius)
    return None


def _segment_distances(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Distances from each point (n, 2) to each edge of the closed polygon (m, 2): shape (n, m)."""
    start = poly
    edge = np.roll(poly, -1, axis=0) - poly
    rel = points[:, None, :] - start[None, :, :]
    length2 = np.einsum("ij,ij->i", edge, edge)
    along = np.einsum("nij,ij->ni", rel, edge)
    # A zero-length edge (a degenerate outline) is its start point.
    t = np.clip(np.divide(along, length2, out=np.zeros_like(along), where=length2 > 0.0), 0.0, 1.0)
    closest = start[None, :, :] + t[:, :, None] * edge[None, :, :]
    return np.linalg.norm(points[:, None, :] - closest, axis=2)


def _edge_normals(poly: np.ndarray) -> np.ndarray:
    edge = np.roll(poly, -1, axis=0) - poly
    normals = np.column_stack((edge[:, 1], -edge[:, 0]))
    norms = np.linalg.norm(normals, axis=1)
    keep = norms > 0.0
    return normals[keep] / norms[keep][:, None]


def _inside(point: np.ndarray, poly: np.ndarray) -> bool:
    edge = np.roll(poly, -1, axis=0) - poly
    rel = point[None, :] - poly
    cross = edge[:, 0] * rel[:, 1] - edge[:, 1] * rel[:, 0]
    return bool(np.all(cross >= 0.0) or np.all(cross <= 0.0))


def _polygon_separation(p: np.ndarray, q: np.ndarray) -> float:
    axes = np.vstack((_edge_normals(p), _edge_normals(q)))
    if len(axes) == 0:  # two points
        return float(np.linalg.norm(p[0] - q[0]))
    pp, qq = p @ axes.T, q @ axes.T
    gaps = np.maximum(qq.min(axis=0) - pp.max(axis=0), pp.min(axis=0) - qq.max(axis=0))
    sep = float(gaps.max())
    if sep <= 0.0:
        return sep
    # Apart: the exact distance between two convex polygons is a vertex-edge distance.
    return float(min(_segment_distances(p, q).min(), _segment_distances(q, p).min()))


def _disc_polygon_separation(centre: np.ndarray, radius: float, poly: np.ndarray) -> float:
    dist = float(_segment_distances(centre[None, :], poly).min())
    return (-dist if _inside(centre, poly) else dist) - radius


def face_separation(a: PlacedFeature, b: PlacedFeature) -> float:
    """How far apart the outlines of two faces are in ``a``'s plane (negative: overlap depth).

    Rectangles are exact convex polygons, discs exact circles; an unbounded face
    overlaps everything (returns ``-inf``).
    """
    outline_a, outline_b = _outline(a, a), _outline(b, a)
    if outline_a is None or outline_b is None:
        return float("-inf")
    kind_a, shape_a, ra = outline_a
    kind_b, shape_b, rb = outline_b
    if kind_a == "disc" and kind_b == "disc":
        return float(np.linalg.norm(shape_a - shape_b)) - ra - rb
    if kind_a == "disc":
        return _disc_polygon_separation(shape_a, ra, shape_b)
    if kind_b == "disc":
        return _disc_polygon_separation(shape_b, rb, shape_a)
    return _polygon_separation(shape_a, shape_b)


#: The one miss of a relation whose numbers overflow (sizes near 1e308, say).
UNCOMPUTABLE = "cannot be checked: its numbers are too large or too small to compute with"


def _computable(*values: float | np.ndarray) -> bool:
    return all(bool(np.all(np.isfinite(v))) for v in values)


def check_against(a: PlacedFeature, b: PlacedFeature, tol: Tolerance = DEFAULT) -> list[str]:
    """The misses of "face ``a`` against face ``b``": coplanar, normals opposite, overlapping."""
    misses = []
    with np.errstate(all="ignore"):  # an overflow shows as inf or nan, refused just below
        gap = face_gap(a, b)
        sep = face_separation(a, b)
    if not _computable(gap, a.feature2world, b.feature2world) or np.isnan(sep) or sep == np.inf:
        return [UNCOMPUTABLE]
    if gap > tol.linear:
        misses.append(f"faces are {_length(gap, tol)} apart (must touch)")
    if not is_opposite(a.axis, b.axis, tol):
        misses.append(f"normals {_deg(angle_between(a.axis, -b.axis), tol)} from opposite")
    if sep > tol.linear:
        misses.append(f"faces do not overlap (outlines {_length(sep, tol)} apart in the contact plane)")
    elif sep > -tol.linear:
        misses.append("faces meet only along an edge (they must overlap)")
    return misses


def insertion_depth(shaft: PlacedFeature, hole: PlacedFeature) -> float:
    """How far the shaft's tip is inside the hole: from the mouth, along the hole's inward axis."""
    return float(np.dot(shaft.origin - hole.origin, -hole.axis))


def _profile_misses(shaft: PlacedFeature, hole: PlacedFeature, tol: Tolerance) -> list[str]:
    s, h = shaft.feature, hole.feature
    if s.profile != h.profile:
        names = {"circle": "circular", "rect": "rectangular"}
        return [f"profiles differ: the shaft is {names.get(str(s.profile), s.profile)}, "
                f"the hole {names.get(str(h.profile), h.profile)}"]
    if s.rect is None or h.rect is None:  # both circular
        if s.radius is None or h.radius is None:
            return []
        diff = abs(s.radius - h.radius)
        if diff > tol.linear:
            sizes = f"shaft {number_text(s.radius)}, hole {number_text(h.radius)}"
            return [f"radii differ by {_length(diff, tol)} ({sizes})"]
        return []
    (ws, hs), (wh, hh) = s.rect, h.rect
    same = abs(ws - wh) <= tol.linear and abs(hs - hh) <= tol.linear
    turned = abs(ws - hh) <= tol.linear and abs(hs - wh) <= tol.linear
    if not (same or turned):
        sizes = f"shaft [{number_text(ws)}, {number_text(hs)}], hole [{number_text(wh)}, {number_text(hh)}]"
        return [f"key profiles differ: {sizes}"]
    if (same and is_parallel(shaft.xdir, hole.xdir, tol)) or (turned and is_perpendicular(shaft.xdir, hole.xdir, tol)):
        return []
    angle = angle_between(shaft.xdir, hole.xdir)
    off = []
    if same:
        off.append(min(angle, np.pi - angle))
    if turned:
        off.append(abs(np.pi / 2 - angle))
    return [f"key profiles {_deg(min(off), tol)} out of line"]


def check_fit(shaft: PlacedFeature, hole: PlacedFeature, tol: Tolerance = DEFAULT) -> list[str]:
    """The misses of "shaft fits hole": coaxial, pointing in, matching profiles, depth in range."""
    misses = []
    with np.errstate(all="ignore"):  # an overflow shows as inf or nan, refused just below
        depth = insertion_depth(shaft, hole)
        offset = max(
            distance_point_to_line(shaft.origin, hole.origin, hole.axis),
            distance_point_to_line(hole.origin, shaft.origin, shaft.axis),
        )
    if not _computable(depth, offset, shaft.feature2world, hole.feature2world):
        return [UNCOMPUTABLE]
    if not is_opposite(shaft.axis, hole.axis, tol):
        angle = angle_between(shaft.axis, -hole.axis)
        misses.append(f"axes {_deg(angle, tol)} from opposite (the shaft must point into the hole)")
    if offset > tol.linear:
        misses.append(f"axes are {_length(offset, tol)} apart")
    misses.extend(_profile_misses(shaft, hole, tol))
    s, h = shaft.feature, hole.feature
    if depth < -tol.linear:
        misses.append(f"the shaft's tip is {_length(-depth, tol)} outside the hole's mouth")
    if s.length is not None and depth > s.length + tol.linear:
        misses.append(f"insertion depth {_length(depth, tol)} exceeds the shaft's length {number_text(s.length)}")
    if not h.through and h.depth is not None and depth > h.depth + tol.linear:
        misses.append(f"insertion depth {_length(depth, tol)} exceeds the hole's depth {number_text(h.depth)}")
    return misses


def check_thread(shaft: PlacedFeature, hole: PlacedFeature, pitch: float, tol: Tolerance = DEFAULT) -> list[str]:
    """The misses of a thread: a fit of circular profiles with a positive pitch."""
    misses = check_fit(shaft, hole, tol)
    if shaft.feature.profile != "circle" or hole.feature.profile != "circle":
        misses.append("a thread needs circular profiles")
    if not pitch > 0.0:
        misses.append(f"expected a positive pitch, got {pitch!r}")
    return misses


def check_relation(kind: str, first: PlacedFeature, second: PlacedFeature, tol: Tolerance = DEFAULT,
                   pitch: float | None = None) -> list[str]:
    """The misses of a relation of ``kind`` (against, fit, thread) between two placed features.

    Raises
    ------
    ValueError
        For a kind with no geometry to check (attached) or not known.
    """
    if kind == "against":
        return check_against(first, second, tol)
    if kind == "fit":
        return check_fit(first, second, tol)
    if kind == "thread":
        return check_thread(first, second, pitch if pitch is not None else 0.0, tol)
    raise ValueError(f"expected a relation kind among 'against', 'fit', 'thread', got {kind!r}")
