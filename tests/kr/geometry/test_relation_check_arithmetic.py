"""The relation checks in plain arithmetic give what the numpy formulas they replaced gave.

The numpy formulas are kept here, as they were, as the reference: on random faces and
fits, near contact and not, the distances agree to rounding (relative
:data:`~kr.geometry.tolerance.ROUNDING` of the numbers' size) and every verdict agrees,
except where a distance lies within that rounding of the tolerance it is compared with.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from kr.geometry.features import Feature, PlacedFeature, block_features, feature_frame, place
from kr.geometry.relation_check import (
    UNCOMPUTABLE,
    check_against,
    check_fit,
    face_gap,
    face_separation,
    insertion_depth,
)
from kr.geometry.tolerance import DEFAULT, ROUNDING, distance_point_to_line, is_opposite
from kr.geometry.transforms import transform_from_xyz_rpy


# ---------------------------------------------------------------- the numpy formulas, as they were
def numpy_face_gap(a: PlacedFeature, b: PlacedFeature) -> float:
    w = b.origin - a.origin
    return max(abs(float(np.dot(a.axis, w))), abs(float(np.dot(b.axis, w))))


def _numpy_outline(face: PlacedFeature, onto: PlacedFeature):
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


def _numpy_segment_distances(points, poly):
    edge = np.roll(poly, -1, axis=0) - poly
    rel = points[:, None, :] - poly[None, :, :]
    length2 = np.einsum("ij,ij->i", edge, edge)
    along = np.einsum("nij,ij->ni", rel, edge)
    t = np.clip(np.divide(along, length2, out=np.zeros_like(along), where=length2 > 0.0), 0.0, 1.0)
    closest = poly[None, :, :] + t[:, :, None] * edge[None, :, :]
    return np.linalg.norm(points[:, None, :] - closest, axis=2)


def _numpy_edge_normals(poly):
    edge = np.roll(poly, -1, axis=0) - poly
    normals = np.column_stack((edge[:, 1], -edge[:, 0]))
    norms = np.linalg.norm(normals, axis=1)
    keep = norms > 0.0
    return normals[keep] / norms[keep][:, None]


def _numpy_inside(point, poly) -> bool:
    edge = np.roll(poly, -1, axis=0) - poly
    rel = point[None, :] - poly
    cross = edge[:, 0] * rel[:, 1] - edge[:, 1] * rel[:, 0]
    return bool(np.all(cross >= 0.0) or np.all(cross <= 0.0))


def _numpy_polygon_separation(p, q) -> float:
    axes = np.vstack((_numpy_edge_normals(p), _numpy_edge_normals(q)))
    if len(axes) == 0:
        return float(np.linalg.norm(p[0] - q[0]))
    pp, qq = p @ axes.T, q @ axes.T
    sep = float(np.maximum(qq.min(axis=0) - pp.max(axis=0), pp.min(axis=0) - qq.max(axis=0)).max())
    if sep <= 0.0:
        return sep
    return float(min(_numpy_segment_distances(p, q).min(), _numpy_segment_distances(q, p).min()))


def _numpy_disc_polygon_separation(centre, radius, poly) -> float:
    dist = float(_numpy_segment_distances(centre[None, :], poly).min())
    return (-dist if _numpy_inside(centre, poly) else dist) - radius


def numpy_face_separation(a: PlacedFeature, b: PlacedFeature) -> float:
    outline_a, outline_b = _numpy_outline(a, a), _numpy_outline(b, a)
    if outline_a is None or outline_b is None:
        return float("-inf")
    kind_a, shape_a, ra = outline_a
    kind_b, shape_b, rb = outline_b
    if kind_a == "disc" and kind_b == "disc":
        return float(np.linalg.norm(shape_a - shape_b)) - ra - rb
    if kind_a == "disc":
        return _numpy_disc_polygon_separation(shape_a, ra, shape_b)
    if kind_b == "disc":
        return _numpy_disc_polygon_separation(shape_b, rb, shape_a)
    return _numpy_polygon_separation(shape_a, shape_b)


def numpy_insertion_depth(shaft: PlacedFeature, hole: PlacedFeature) -> float:
    return float(np.dot(shaft.origin - hole.origin, -hole.axis))


# ---------------------------------------------------------------- random faces near contact
def _pose(xyz, rpy_deg) -> np.ndarray:
    return transform_from_xyz_rpy(xyz, np.radians(rpy_deg))


sizes = st.floats(0.5, 50.0)
offsets = st.floats(-40.0, 40.0)
angles = st.floats(0.0, 360.0)
tilts = st.sampled_from([0.0, 0.0, 1e-5, 0.5, 3.0, 180.0])
lifts = st.sampled_from([0.0, 0.0, 1e-7, 2e-6, 0.5])


@st.composite
def face_pairs(draw) -> tuple[PlacedFeature, PlacedFeature]:
    """A block's top face and another block's bottom or disc face set on it: shifted, turned, tilted, lifted."""
    size_a = (draw(sizes), draw(sizes), draw(sizes))
    size_b = (draw(sizes), draw(sizes), draw(sizes))
    base = draw(st.tuples(offsets, offsets, offsets))
    yaw_a = draw(angles)
    a = place(block_features("A", size_a)["top"], _pose(base, (0.0, 0.0, yaw_a)))
    lift = draw(lifts)
    at = (base[0] + draw(offsets), base[1] + draw(offsets), base[2] + size_a[2] / 2 + size_b[2] / 2 + lift)
    rpy = (draw(tilts), 0.0, draw(angles))
    if draw(st.booleans()):
        b = place(block_features("B", size_b)["bottom"], _pose(at, rpy))
    else:
        disc = Feature("B", "d", "face", feature_frame((0, 0, -size_b[2] / 2), (0, 0, -1)), radius=size_b[0])
        b = place(disc, _pose(at, rpy))
    if draw(st.booleans()):
        a, b = b, a
    return a, b


def _scale(*features: PlacedFeature) -> float:
    """The size of the numbers compared: rounding is relative to it."""
    return 1.0 + max(float(np.abs(f.feature2world).max()) + float(max(f.feature.extent or (f.feature.radius or 0.0,)))
                     for f in features)


@settings(max_examples=400, deadline=None)
@given(face_pairs())
def test_face_distances_agree_with_the_numpy_formulas(pair) -> None:
    """face_gap and face_separation are the numpy formulas' values, to rounding."""
    a, b = pair
    bound = 64 * ROUNDING * _scale(a, b)
    assert math.isclose(face_gap(a, b), numpy_face_gap(a, b), abs_tol=bound)
    assert math.isclose(face_separation(a, b), numpy_face_separation(a, b), abs_tol=bound)


def _numpy_against_verdict(a: PlacedFeature, b: PlacedFeature) -> tuple[bool, bool, str]:
    """(touching, opposite, overlap: 'apart', 'edge' or 'overlap') by the numpy formulas and the tolerance."""
    gap, sep = numpy_face_gap(a, b), numpy_face_separation(a, b)
    tol = DEFAULT.linear
    overlap = "apart" if sep > tol else "edge" if sep > -tol else "overlap"
    return gap <= tol, is_opposite(a.axis, b.axis, DEFAULT), overlap


@settings(max_examples=400, deadline=None)
@given(face_pairs())
def test_against_verdicts_agree_with_the_numpy_formulas(pair) -> None:
    """check_against finds the same misses as before, away from the tolerance's edges."""
    a, b = pair
    bound = 64 * ROUNDING * _scale(a, b)
    gap, sep = numpy_face_gap(a, b), numpy_face_separation(a, b)
    assume(abs(gap - DEFAULT.linear) > bound and abs(sep - DEFAULT.linear) > bound and abs(sep + DEFAULT.linear) > bound)
    touching, opposite, overlap = _numpy_against_verdict(a, b)
    misses = check_against(a, b)
    assert any("apart (must touch)" in m for m in misses) is not touching
    assert any("from opposite" in m for m in misses) is not opposite
    assert any("do not overlap" in m for m in misses) is (overlap == "apart")
    assert any("only along an edge" in m for m in misses) is (overlap == "edge")


@st.composite
def fits(draw) -> tuple[PlacedFeature, PlacedFeature]:
    """A shaft near a hole: off its axis, tilted, in or out of it, with the hole's body posed anywhere."""
    radius = draw(st.floats(0.5, 5.0))
    hole = Feature("H", "H", "hole", feature_frame((0, 0, 0), (0, 0, 1)), radius=radius, depth=draw(sizes),
                   through=draw(st.booleans()))
    tip = (draw(st.sampled_from([0.0, 0.0, 1e-7, 0.3])), 0.0, -draw(st.floats(-5.0, 60.0)))
    shaft = Feature("S", "S", "shaft", feature_frame(tip, (0, 0, -1)), radius=radius, length=draw(sizes))
    body = _pose(draw(st.tuples(offsets, offsets, offsets)), (draw(angles), draw(angles), draw(angles)))
    tilt = _pose((0.0, 0.0, 0.0), (draw(tilts), 0.0, 0.0))
    return place(shaft, body @ tilt), place(hole, body)


@settings(max_examples=300, deadline=None)
@given(fits())
def test_fit_depths_and_verdicts_agree_with_the_numpy_formulas(pair) -> None:
    """insertion_depth is the numpy formula's, and check_fit finds the same misses away from the edges."""
    shaft, hole = pair
    bound = 64 * ROUNDING * _scale(shaft, hole)
    depth = numpy_insertion_depth(shaft, hole)
    assert math.isclose(insertion_depth(shaft, hole), depth, abs_tol=bound)
    offset = max(distance_point_to_line(shaft.origin, hole.origin, hole.axis),
                 distance_point_to_line(hole.origin, shaft.origin, shaft.axis))
    most = float(hole.feature.depth) + (float(shaft.feature.length) if hole.feature.through else 0.0)
    edges = (DEFAULT.linear, -DEFAULT.linear, most + DEFAULT.linear)
    assume(abs(offset - DEFAULT.linear) > bound and all(abs(depth - e) > bound for e in edges))
    misses = check_fit(shaft, hole)
    assert any("apart" in m for m in misses) is (offset > DEFAULT.linear)
    assert any("from opposite" in m for m in misses) is not is_opposite(shaft.axis, hole.axis, DEFAULT)
    assert any("outside the hole's mouth" in m for m in misses) is (depth < -DEFAULT.linear)
    assert any("passed out" in m or "exceeds the hole's depth" in m for m in misses) is (depth > most + DEFAULT.linear)


def numpy_check_against(a: PlacedFeature, b: PlacedFeature) -> list[str]:
    """check_against as it was, on the numpy formulas (the misses' kinds, not their sentences)."""
    with np.errstate(all="ignore"):
        gap, sep = numpy_face_gap(a, b), numpy_face_separation(a, b)
    finite = bool(np.all(np.isfinite(a.feature2world)) and np.all(np.isfinite(b.feature2world)))
    if not (finite and np.isfinite(gap)) or np.isnan(sep) or sep == np.inf:
        return [UNCOMPUTABLE]
    misses = ["apart"] if gap > DEFAULT.linear else []
    misses += [] if is_opposite(a.axis, b.axis, DEFAULT) else ["opposite"]
    misses += ["overlap"] if sep > DEFAULT.linear else ["edge"] if sep > -DEFAULT.linear else []
    return misses


#: Large enough that squares overflow, not so large that a sum or difference does: where a
#: sum just overflows, the last bit of a rounding decides, in either formula.
huge = st.floats(1e150, 1e300) | st.floats(-1e300, -1e150)


@st.composite
def huge_face_pairs(draw) -> tuple[PlacedFeature, PlacedFeature]:
    """Faces whose sizes or places are huge: their numbers may overflow."""
    extent = (draw(huge | sizes), draw(huge | sizes))
    a = place(Feature("A", "f", "face", feature_frame((0, 0, 0), (0, 0, 1)), extent=tuple(abs(e) for e in extent)),
              _pose((draw(huge | offsets), draw(huge | offsets), 0.0), (0.0, 0.0, draw(angles))))
    b = place(Feature("B", "g", "face", feature_frame((0, 0, 0), (0, 0, -1)), extent=(1.0, 1.0)),
              _pose((draw(huge | offsets), draw(huge | offsets), draw(huge | lifts)), (0.0, 0.0, draw(angles))))
    return a, b


@settings(max_examples=300, deadline=None)
@given(huge_face_pairs())
def test_numbers_that_overflow_are_never_compared(pair) -> None:
    """However large the numbers, a relation is judged on finite distances only: one that
    overflowed (to inf, or to nan, which Python's min and max would pass over) refuses it."""
    a, b = pair
    if check_against(a, b) != [UNCOMPUTABLE]:
        assert math.isfinite(face_gap(a, b)) and math.isfinite(face_separation(a, b))


OVERFLOWS = [
    ("corner", (1e308, 1e308), (1.0, 1.0), (0.0, 0.0, 0.0), 30.0),
    ("side", (1.5e308, 1.5e308), (1.0, 1.0), (0.0, 0.0, 0.0), 0.0),
    ("side of the second", (1.0, 1.0), (1.5e308, 1.5e308), (0.0, 0.0, 0.0), 0.0),
    ("far apart", (1.0, 1.0), (1.0, 1.0), (-1.7e308, 1.7e308, 0.0), 0.0),
    ("side squared", (1e200, 1.0), (1.0, 1.0), (0.0, 3e200, 0.0), 45.0),
    ("beside a side too long to square", (2e40, 1e6), (1.2e154, 75.0), (-5e49, -8e11, 0.0), 0.0),
]


@pytest.mark.parametrize(("extent_a", "extent_b", "at", "yaw"), [o[1:] for o in OVERFLOWS], ids=[o[0] for o in OVERFLOWS])
def test_each_way_of_overflowing_is_refused_as_before(extent_a, extent_b, at, yaw) -> None:
    """A corner that overflows, a side (its corners finite) of either face, faces whose
    distance does, a side whose square does, a distance to a side that does (the others
    finite): refused by both."""
    a = place(Feature("A", "f", "face", feature_frame((0, 0, 0), (0, 0, 1)), extent=extent_a), np.eye(4))
    b = place(Feature("B", "g", "face", feature_frame((0, 0, 0), (0, 0, -1)), extent=extent_b),
              _pose(at, (0.0, 0.0, yaw)))
    assert numpy_check_against(a, b) == [UNCOMPUTABLE]
    assert check_against(a, b) == [UNCOMPUTABLE]
