"""Do relations hold in the poses? Each check returns its misses, empty when it holds.

Glossary: ``a``, ``b`` placed faces; ``shaft``, ``hole`` placed shafts and holes (see
:class:`kr.geometry.features.PlacedFeature`); a *miss* is one sentence saying by how much
(distance, angle) one condition fails; ``separation`` of two outlines in a plane is
their distance when apart, minus their overlap depth when they overlap; the
*clearance* of a fit is how much larger the hole's size may be than the shaft's,
compared as the file writes them (radius with radius, each side of a rectangle with
the side it lies along); the shaft is taken coaxial, so a clearance changes no freedom.

- :func:`check_against` -- faces coplanar, outward normals opposite, outlines overlap; a
  curved contact (:mod:`kr.geometry.curved`: a side or a sphere on a plane, ...) touching
  as its pair must, its line or point within the plane face's outline.
- :func:`face_gap`, :func:`face_separation` -- the distance and in-plane separation of two faces;
  :func:`faces_overlap` -- whether they overlap by a depth, without measuring a gap.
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

The checks compute in plain floats, not numpy: a check compares a few 3-vectors and a
few corners, on which a numpy call costs several times the arithmetic (the loader checks
every relation of a file, 350,000 in a grid of 100,000 bodies). The formulas are the
numpy ones they replaced (``tests/kr/geometry/test_relation_check_arithmetic.py`` holds
them to those), and, as numpy's did, a number that overflows makes the relation
:data:`UNCOMPUTABLE` rather than pass a comparison with nan.
"""

from __future__ import annotations

import math

import numpy as np

from kr.geometry.curved import UNCOMPUTABLE, is_curved_against, patch, plane_of, shape_misses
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
from kr.geometry.vec3 import Vec3
from kr.geometry.vec3 import dot as _dot
from kr.geometry.vec3 import neg as _neg
from kr.geometry.vec3 import sub as _minus

__all__ = [
    "check_against",
    "face_gap",
    "face_separation",
    "faces_overlap",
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


Vec2 = tuple[float, float]
#: A placed feature's frame as plain floats: origin, x, y and z (its axis), in world coordinates.
Axes = tuple[Vec3, Vec3, Vec3, Vec3]


def _axes(f: PlacedFeature) -> Axes:
    """A placed feature's frame as plain floats (see :data:`Axes`).

    A relation check compares a handful of 3-vectors; numpy's call costs more than the
    arithmetic on them, so the checks read each frame once and compute in plain floats.
    """
    (x0, y0, z0, o0), (x1, y1, z1, o1), (x2, y2, z2, o2) = f.feature2world[:3].tolist()
    return (o0, o1, o2), (x0, x1, x2), (y0, y1, y2), (z0, z1, z2)


def _finite(*frames: Axes) -> bool:
    isfinite = math.isfinite
    for frame in frames:
        for v in frame:
            if not (isfinite(v[0]) and isfinite(v[1]) and isfinite(v[2])):
                return False
    return True


def face_gap(a: PlacedFeature, b: PlacedFeature) -> float:
    """The larger of the distances of each face's origin from the other's plane."""
    return _gap(_axes(a), _axes(b))


def _gap(a: Axes, b: Axes) -> float:
    w = _minus(b[0], a[0])
    return max(abs(_dot(a[3], w)), abs(_dot(b[3], w)))


_CORNERS = ((1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0))


def _outline(f: Feature, face: Axes, onto: Axes) -> tuple[str, list[Vec2], float] | None:
    """A face's outline in the 2-D coordinates of ``onto``'s plane: polygon (its four corners) or
    disc (its centre, one point, and radius); None when unbounded."""
    if f.is_curved:
        return None  # no flat outline (the contact's own is compared; see _curved_misses)
    (o0, o1, o2), (x0, x1, x2), (y0, y1, y2), _ = onto
    centre, fx, fy, _ = face
    c0, c1, c2 = centre
    # A point p in the plane: ((p - origin) . x, (p - origin) . y), written out.
    if f.extent is not None:
        hx, hy = float(f.extent[0]), float(f.extent[1])
        corners = []
        for sx, sy in _CORNERS:
            u, v = sx * hx, sy * hy
            r0 = c0 + (u * fx[0] + v * fy[0]) - o0
            r1 = c1 + (u * fx[1] + v * fy[1]) - o1
            r2 = c2 + (u * fx[2] + v * fy[2]) - o2
            corners.append((r0 * x0 + r1 * x1 + r2 * x2, r0 * y0 + r1 * y1 + r2 * y2))
        return "polygon", corners, 0.0
    if f.radius is not None:
        r0, r1, r2 = c0 - o0, c1 - o1, c2 - o2
        return "disc", [(r0 * x0 + r1 * x1 + r2 * x2, r0 * y0 + r1 * y1 + r2 * y2)], float(f.radius)
    return None


def _edges(poly: list[Vec2]) -> list[tuple[Vec2, Vec2]]:
    """Each edge of the closed polygon: its start and its vector to the next corner."""
    return [(p, (q[0] - p[0], q[1] - p[1])) for p, q in zip(poly, poly[1:] + poly[:1], strict=True)]


def _segment_distance(point: Vec2, start: Vec2, edge: Vec2) -> float:
    """Distance from ``point`` to the segment from ``start`` along ``edge`` (a zero edge is its start)."""
    rx, ry = point[0] - start[0], point[1] - start[1]
    length2 = edge[0] * edge[0] + edge[1] * edge[1]
    t = 0.0
    if length2 > 0.0:
        t = min(max((rx * edge[0] + ry * edge[1]) / length2, 0.0), 1.0)
    dx, dy = rx - t * edge[0], ry - t * edge[1]
    return math.sqrt(dx * dx + dy * dy)


def _distance_to_outline(points: list[Vec2], poly: list[Vec2]) -> float:
    """The least distance from any of ``points`` to any edge of the closed polygon ``poly``.

    nan when any distance is (numbers that overflow): Python's ``min`` would pass over it.
    """
    edges = _edges(poly)
    least = math.inf
    for p in points:
        for start, edge in edges:
            d = _segment_distance(p, start, edge)
            if d != d:
                return math.nan
            least = min(least, d)
    return least


def _side_normals(poly: list[Vec2]) -> list[Vec2]:
    """The unit normals of an outline's sides, one per direction: an outline is a rectangle
    seen in a plane, a parallelogram, whose third and fourth sides are the first two reversed."""
    out = []
    for _, (ex, ey) in _edges(poly[:3])[:2]:
        norm = math.sqrt(ey * ey + ex * ex)
        if norm > 0.0:
            out.append((ey / norm, -ex / norm))
    return out


def _inside(point: Vec2, poly: list[Vec2]) -> bool:
    cross = [ex * (point[1] - p[1]) - ey * (point[0] - p[0]) for p, (ex, ey) in _edges(poly)]
    return all(c >= 0.0 for c in cross) or all(c <= 0.0 for c in cross)


def _polygon_separation(p: list[Vec2], q: list[Vec2], exact_apart: bool = True) -> float:
    axes = _side_normals(p) + _side_normals(q)
    if not axes:  # two points
        dx, dy = p[0][0] - q[0][0], p[0][1] - q[0][1]
        return math.sqrt(dx * dx + dy * dy)
    gaps: list[float] = []
    for nx, ny in axes:
        pp = [x * nx + y * ny for x, y in p]
        qq = [x * nx + y * ny for x, y in q]
        gaps += (min(qq) - max(pp), min(pp) - max(qq))
    if any(g != g for g in gaps):  # numbers that overflowed (Python's max would pass over a nan)
        return math.nan
    sep = max(gaps)
    if sep <= 0.0 or not exact_apart:
        return sep
    # Apart: the exact distance between two convex polygons is a vertex-edge distance.
    return min(_distance_to_outline(p, q), _distance_to_outline(q, p))


def face_separation(a: PlacedFeature, b: PlacedFeature) -> float:
    """How far apart the outlines of two faces are in ``a``'s plane (negative: overlap depth).

    Rectangles are exact convex polygons, discs exact circles; an unbounded face
    overlaps everything (returns ``-inf``). Outlines whose numbers overflow give nan.
    """
    return _separation(a.feature, _axes(a), b.feature, _axes(b))


def faces_overlap(a: PlacedFeature, b: PlacedFeature, depth: float) -> bool:
    """Do the outlines of two faces overlap by at least ``depth`` in ``a``'s plane?

    :func:`face_separation` ``<= -depth``, without measuring how far apart outlines that
    do not overlap are (what the drivers ask before sliding a face into place).
    """
    return bool(_separation(a.feature, _axes(a), b.feature, _axes(b), exact_apart=False) <= -depth)


def _separation(fa: Feature, a: Axes, fb: Feature, b: Axes, exact_apart: bool = True) -> float:
    outline_a, outline_b = _outline(fa, a, a), _outline(fb, b, a)
    if outline_a is None or outline_b is None:
        return float("-inf")
    kind_a, shape_a, ra = outline_a
    kind_b, shape_b, rb = outline_b
    # Only finite outlines go on: an overflowed corner is no place to compare.
    for x, y in (*shape_a, *shape_b):
        if not (math.isfinite(x) and math.isfinite(y)):
            return math.nan
    if kind_a == "disc" and kind_b == "disc":
        (xa, ya), (xb, yb) = shape_a[0], shape_b[0]
        return math.sqrt((xa - xb) * (xa - xb) + (ya - yb) * (ya - yb)) - ra - rb
    if kind_b == "disc":
        kind_a, shape_a, ra, kind_b, shape_b = kind_b, shape_b, rb, kind_a, shape_a
    if kind_a == "disc":
        dist = _distance_to_outline(shape_a, shape_b)
        return (-dist if _inside(shape_a[0], shape_b) else dist) - ra
    return _polygon_separation(shape_a, shape_b, exact_apart)




def check_against(a: PlacedFeature, b: PlacedFeature, tol: Tolerance = DEFAULT) -> list[str]:
    """The misses of "face ``a`` against face ``b``": coplanar, normals opposite, overlapping.

    A curved contact (a cylinder's side or a sphere in it, or a hole's rim) is checked as
    its pair must touch (:func:`kr.geometry.curved.shape_misses`), and a line or point on a
    plane face within the face's outline (a line meeting it only at its edge, or a point
    on its edge, is not enough), in either order.
    """
    if is_curved_against(a.feature, b.feature):
        return _curved_misses(a, b, tol)
    misses = []
    fa, fb = _axes(a), _axes(b)
    gap = _gap(fa, fb)  # an overflow shows as inf or nan, refused just below
    sep = _separation(a.feature, fa, b.feature, fb)
    if not (_finite(fa, fb) and math.isfinite(gap)) or math.isnan(sep) or sep == math.inf:
        return [UNCOMPUTABLE]
    if gap > tol.linear:
        misses.append(f"faces are {_length(gap, tol)} apart (must touch)")
    axis_a, axis_b = fa[3], fb[3]
    if not is_opposite(axis_a, axis_b, tol):
        misses.append(f"normals {_deg(angle_between(axis_a, _neg(axis_b)), tol)} from opposite")
    if sep > tol.linear:
        misses.append(f"faces do not overlap (outlines {_length(sep, tol)} apart in the contact plane)")
    elif sep > -tol.linear:
        misses.append("faces meet only along an edge (they must overlap)")
    return misses


def _curved_misses(a: PlacedFeature, b: PlacedFeature, tol: Tolerance) -> list[str]:
    if not _finite(_axes(a), _axes(b)) or not all(math.isfinite(float(x)) for f in (a.feature, b.feature)
                                                  for x in (f.radius or 0.0, f.length or 0.0)):
        return [UNCOMPUTABLE]
    misses = shape_misses(a, b, tol)
    on_plane = plane_of(a, b)
    if on_plane is None or misses == [UNCOMPUTABLE]:
        return misses
    curved, plane = on_plane
    contact = patch(curved, plane)
    sep = _separation(contact.feature, _axes(contact), plane.feature, _axes(plane))
    if math.isnan(sep):
        return [UNCOMPUTABLE]
    what = "line" if curved.feature.surface == "cylinder" else "point"
    if sep > tol.linear:
        misses.append(f"the contact {what} lies {_length(sep, tol)} outside the outline of {plane.feature.ref}")
    elif sep > -tol.linear:
        where = "only at its edge" if what == "line" else "on its edge"
        misses.append(f"the contact {what} meets {plane.feature.ref} {where} (it must lie within the outline)")
    return misses


def insertion_depth(shaft: PlacedFeature, hole: PlacedFeature) -> float:
    """How far the shaft's tip is inside the hole: from the mouth, along the hole's inward axis."""
    return _depth(_axes(shaft), _axes(hole))


def _depth(shaft: Axes, hole: Axes) -> float:
    return -_dot(_minus(shaft[0], hole[0]), hole[3])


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
    fs, fh = _axes(shaft), _axes(hole)
    (tip, _, _, shaft_axis), (mouth, _, _, hole_axis) = fs, fh
    depth = _depth(fs, fh)
    with np.errstate(all="ignore"):  # an overflow shows as inf or nan, refused just below
        offset = max(distance_point_to_line(tip, mouth, hole_axis), distance_point_to_line(mouth, tip, shaft_axis))
    if not (_finite(fs, fh) and math.isfinite(depth) and math.isfinite(offset)):
        return [UNCOMPUTABLE]
    if not is_opposite(shaft_axis, hole_axis, tol):
        angle = angle_between(shaft_axis, _neg(hole_axis))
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
