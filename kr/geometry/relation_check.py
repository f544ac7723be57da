"""Do relations hold in the poses? Each check returns its misses, empty when it holds.

Glossary: ``a``, ``b`` placed faces; ``shaft``, ``hole`` placed shafts and holes (see
:class:`kr.geometry.features.PlacedFeature`); a *miss* is one sentence saying by how much
(distance, angle) one condition fails; ``separation`` of two outlines in a plane is
their distance when apart, minus their overlap depth when they overlap; the
*clearance* of a fit is how much larger the hole's size may be than the shaft's,
compared as the file writes them (radius with radius, each side of a rectangle with
the side it lies along); the shaft is taken coaxial, so a clearance changes no freedom.

- :func:`check_against` -- faces coplanar, outward normals opposite, outlines overlap.
- :func:`face_gap`, :func:`face_separation` -- the distance and in-plane separation of two faces.
- :func:`check_fit` -- axes coincident and opposite, profiles fitting within the
  clearance, the insertion depth within :func:`depth_range`.
- :func:`profile_misses` -- the pose-free half of that: do the sizes fit, within the clearance?
- :func:`key_orientations` -- which ways round a key's sizes let it into its slot.
- :func:`depth_range` -- the insertion depths at which a fit holds: from the mouth to a
  blind hole's bottom; through a through hole until the shaft's end leaves its far mouth.
- :func:`insertion_depth` -- from the hole's mouth to the shaft's tip, measured into the hole.
- :func:`check_thread` -- a circular fit with a positive pitch.
- :func:`check_relation` -- any of the above by relation kind.
- :data:`UNCOMPUTABLE` -- the one miss of a relation whose numbers overflow: refused,
  never passed by a comparison with nan.

This module is the one place deciding whether a fit holds: the loader, the task reader,
the knowledge base, :mod:`kr.motion.establish` and the drivers all ask it.
"""

from __future__ import annotations

import math

import numpy as np

from kr.geometry.features import Feature, PlacedFeature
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
    "profile_misses",
    "key_orientations",
    "depth_range",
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


_PROFILE_NAMES = {"circle": "circular", "rect": "rectangular"}


def _size_misses(side: str, shaft_size: float, hole_size: float, clearance: float | None,
                 tol: Tolerance, hole_side: str | None = None) -> list[str]:
    """One size's misses: the shaft's ``side`` against the hole's ``hole_side`` (default the same side).

    The shaft may not be larger; the hole not larger by more than the clearance.
    """
    excess = shaft_size - hole_size
    if hole_side is None or hole_side == side:
        shaft_named, hole_named = f"the shaft's {side}", f"the hole's {side}"
        shafts, holes = "the shaft's", "the hole's"
    else:
        shaft_named, hole_named = f"the shaft's {side}", f"the hole's {hole_side}"
        shafts, holes = shaft_named, hole_named
    if excess > tol.linear:
        return [f"{shaft_named} {number_text(shaft_size)} exceeds {holes} {number_text(hole_size)} "
                f"by {_length(excess, tol)}"]
    if clearance is not None and -excess > clearance + tol.linear:
        return [f"{hole_named} {number_text(hole_size)} exceeds {shafts} {number_text(shaft_size)} "
                f"by {_length(-excess, tol)}, more than the clearance {number_text(clearance)} allows"]
    return []


def _rect_misses(s: tuple[float, float], h: tuple[float, float], clearance: float | None, tol: Tolerance,
                 turned: bool) -> list[str]:
    """The size misses of a key in its slot, lined up (width with width) or ``turned`` (width with height)."""
    names = ("width", "height")
    out = []
    for i in range(2):
        j = 1 - i if turned else i
        out += _size_misses(names[i], s[i], h[j], clearance, tol, names[j])
    return out


def key_orientations(shaft: Feature, hole: Feature, tol: Tolerance = DEFAULT,
                     clearance: float | None = None) -> tuple[bool, bool]:
    """(lined up, turned): may the key enter its slot width along width, and width along height?

    Both False unless both profiles are rectangles; ``clearance`` as in :func:`check_fit`.
    """
    if shaft.rect is None or hole.rect is None:
        return False, False
    return (not _rect_misses(shaft.rect, hole.rect, clearance, tol, False),
            not _rect_misses(shaft.rect, hole.rect, clearance, tol, True))


def profile_misses(shaft: Feature, hole: Feature, tol: Tolerance = DEFAULT,
                   clearance: float | None = None) -> list[str]:
    """Why a shaft's and a hole's profiles cannot fit in any pose; [] when they can.

    The shaft may not be larger than the hole (beyond the tolerance), and the hole not
    larger than the shaft by more than ``clearance`` (None: not bounded, the sizes having
    been held to their clearance when the relation was read). A key fits lined up or
    turned a quarter (its width along the slot's height); when neither, the misses of
    the nearer way round are given.
    """
    if shaft.profile != hole.profile:
        return [f"profiles differ: the shaft is {_PROFILE_NAMES.get(str(shaft.profile), shaft.profile)}, "
                f"the hole {_PROFILE_NAMES.get(str(hole.profile), hole.profile)}"]
    if shaft.rect is not None and hole.rect is not None:
        ways = [_rect_misses(shaft.rect, hole.rect, clearance, tol, turned) for turned in (False, True)]
        if not ways[0] or not ways[1]:
            return []
        (ws, hs), (wh, hh) = shaft.rect, hole.rect
        off = [abs(ws - wh) + abs(hs - hh), abs(ws - hh) + abs(hs - wh)]
        return ways[1] if off[1] < off[0] else ways[0]
    if shaft.radius is None or hole.radius is None:
        return []
    return _size_misses("radius", float(shaft.radius), float(hole.radius), clearance, tol)


def _orientation_misses(shaft: PlacedFeature, hole: PlacedFeature, tol: Tolerance,
                        clearance: float | None) -> list[str]:
    """A key must be lined up with its slot (up to a half turn) in a way round its sizes allow."""
    same, turned = key_orientations(shaft.feature, hole.feature, tol, clearance)
    if not (same or turned):
        return []
    if (same and is_parallel(shaft.xdir, hole.xdir, tol)) or (turned and is_perpendicular(shaft.xdir, hole.xdir, tol)):
        return []
    angle = angle_between(shaft.xdir, hole.xdir)
    off = []
    if same:
        off.append(min(angle, np.pi - angle))
    if turned:
        off.append(abs(np.pi / 2 - angle))
    return [f"key profiles {_deg(min(off), tol)} out of line"]


def depth_range(shaft: Feature, hole: Feature) -> tuple[float, float]:
    """The insertion depths (tip from the mouth, into the hole) at which the fit holds, as (least, most).

    The tip may be anywhere from the mouth (0) to the bottom of a blind hole (its
    depth), so a short shaft may sit wholly inside a long hole. Through a through hole
    the shaft may pass until its far end reaches the far mouth (the hole's depth plus
    the shaft's length); without a stated depth, or a shaft without a length, there is
    no end. Outside the range shaft and hole no longer overlap along the axis, or the
    tip would be past a blind hole's bottom.
    """
    length = math.inf if shaft.length is None else float(shaft.length)
    if hole.depth is None:
        return 0.0, math.inf
    depth = float(hole.depth)
    return 0.0, depth + length if hole.through else depth


def check_fit(shaft: PlacedFeature, hole: PlacedFeature, tol: Tolerance = DEFAULT,
              clearance: float | None = None) -> list[str]:
    """The misses of "shaft fits hole": coaxial, pointing in, profiles fitting, depth in :func:`depth_range`.

    ``clearance`` is the most the hole's size may exceed the shaft's (see
    :func:`profile_misses`; None: not bounded); the shaft must lie on the hole's axis
    whatever the clearance.
    """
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
    sizes = profile_misses(shaft.feature, hole.feature, tol, clearance)
    misses.extend(sizes or _orientation_misses(shaft, hole, tol, clearance))
    s, h = shaft.feature, hole.feature
    least, most = depth_range(s, h)
    if depth < least - tol.linear:
        misses.append(f"the shaft's tip is {_length(-depth, tol)} outside the hole's mouth")
    elif depth > most + tol.linear:
        if h.through:
            misses.append(f"the shaft has passed out through the hole: its end is {_length(depth - most, tol)} "
                          f"beyond the far mouth (insertion depth {_length(depth, tol)}, hole depth "
                          f"{number_text(most - float(s.length or 0.0))}, shaft length {number_text(s.length or 0.0)})")
        else:
            misses.append(f"insertion depth {_length(depth, tol)} exceeds the hole's depth {number_text(most)}")
    return misses


def check_thread(shaft: PlacedFeature, hole: PlacedFeature, pitch: float, tol: Tolerance = DEFAULT,
                 clearance: float | None = None) -> list[str]:
    """The misses of a thread: a fit (``clearance`` as there) of circular profiles with a positive pitch."""
    misses = check_fit(shaft, hole, tol, clearance)
    if shaft.feature.profile != "circle" or hole.feature.profile != "circle":
        misses.append("a thread needs circular profiles")
    if not pitch > 0.0:
        misses.append(f"expected a positive pitch, got {pitch!r}")
    return misses


def check_relation(kind: str, first: PlacedFeature, second: PlacedFeature, tol: Tolerance = DEFAULT,
                   pitch: float | None = None, clearance: float | None = None) -> list[str]:
    """The misses of a relation of ``kind`` (against, fit, thread) between two placed features.

    ``clearance`` is a fit's or thread's (see :func:`check_fit`); an against has none.

    Raises
    ------
    ValueError
        For a kind with no geometry to check (attached) or not known.
    """
    if kind == "against":
        return check_against(first, second, tol)
    if kind == "fit":
        return check_fit(first, second, tol, clearance)
    if kind == "thread":
        return check_thread(first, second, pitch if pitch is not None else 0.0, tol, clearance)
    raise ValueError(f"expected a relation kind among 'against', 'fit', 'thread', got {kind!r}")
