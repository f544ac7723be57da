"""Where the relations of a moving set with the bodies that stay end (paper 8.4, range of motion).

Glossary: the *set* moves rigidly, every other body stays; an *outside relation* joins a
body of the set and one that stays (relations inside the set are not affected); a
*slide* is a translation by ``s`` along a unit direction ``d``; a fit's *depth* is its
insertion depth (:func:`kr.geometry.relation_check.insertion_depth`), which must stay in
:func:`~kr.geometry.relation_check.depth_range`; an against's faces must keep
overlapping (:func:`~kr.geometry.relation_check.check_against`).

- :class:`OutsideRelation` -- one such relation: its frame, kind, features and which
  side moves; :func:`outside_relations` lists them.
- :func:`slide_limits` -- how far a slide may go each way before the relation ends, in
  closed form: a fit's depth is linear in ``s`` (it ends at the mouth, at a blind hole's
  bottom, or where the shaft's far end leaves a through hole); an against's outlines
  (rectangles and discs in their common plane) overlap on an interval of ``s`` found
  exactly, by separating axes for two rectangles, by a line through a rounded rectangle
  or a disc otherwise. None where no closed form applies (an against of features other
  than plane faces): the caller checks the relation along the way.
- :func:`joint_bound` -- how far a motion of the set may go before a joint's value
  reaches a limit (its value is linear in the motion), and which limit.
- :func:`misses_at` -- whether the relation holds with the set moved (the one relation
  check of :mod:`kr.geometry.relation_check`); :func:`separation_at` -- how far apart an
  against's outlines are then (:func:`has_plane_faces`: when it has outlines to
  measure); :func:`fit_end` -- which end of its range a fit that no longer holds has
  passed.

Each limit is where the stop is met: the depth at the end of its range, the outlines
meeting edge to edge. The relation checks allow ``tol.linear`` either side of it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from kr.geometry.features import Feature, PlacedFeature, place
from kr.geometry.relation_check import check_relation, depth_range, face_separation, insertion_depth
from kr.kb.domain import relation_kind
from kr.kb.joints import joint_of, joint_rates
from kr.kb.knowledge_base import KnowledgeBase

__all__ = ["OutsideRelation", "outside_relations", "Limit", "slide_limits", "joint_bound", "misses_at",
           "has_plane_faces", "separation_at", "fit_end", "MOUTH", "BOTTOM", "FAR_MOUTH", "LOWER", "UPPER"]

#: The ends of a fit's range: the shaft out of the hole; its tip at a blind hole's bottom; its far end at a
#: through hole's far mouth.
MOUTH, BOTTOM, FAR_MOUTH = "mouth", "bottom", "far-mouth"
#: The ends of a joint's range: its lower and its upper limit.
LOWER, UPPER = "lower", "upper"

#: A slide component below this moves nothing along an axis (the interval is all or nothing).
_FLAT = 1.0e-12


@dataclass(frozen=True)
class OutsideRelation:
    """A relation between a body of the moving set and one that stays.

    ``name`` is its frame; ``kind`` against, fit, thread or joint; ``first`` and ``second``
    its features as the relation names them (a fit's shaft, then its hole; a joint's two
    bodies); ``first_moves``
    whether ``first``'s body is in the set; ``pitch`` and ``clearance`` as the relation
    check wants them.
    """

    name: str
    kind: str
    first: str
    second: str
    first_moves: bool
    pitch: float | None = None
    clearance: float | None = None

    @property
    def bodies(self) -> tuple[str, str]:
        """The bodies of ``first`` and ``second``."""
        return (self.first.split(".")[0], self.second.split(".")[0])

    @property
    def staying(self) -> str:
        """The body outside the set."""
        return self.bodies[1] if self.first_moves else self.bodies[0]


def outside_relations(kb: KnowledgeBase, members: frozenset[str]) -> list[OutsideRelation]:
    """The relations joining a member to a body outside ``members``, in the order they were added."""
    net = kb.net
    out = []
    found = {rel for body in members for rel in kb.relations_of(body)}  # an assembly's: attached, joint
    for rel in sorted(found, key=lambda r: net.get1(r, "order")):
        kind = relation_kind(net, rel)
        a, b = net.get(rel, "bodies")
        if kind == "attached" or (a in members) == (b in members):
            continue
        first, second = net.get1(rel, "first"), net.get1(rel, "second")
        clearance = net.get1(rel, "clearance", kb.model.clearance) if kind in ("fit", "thread") else None
        out.append(OutsideRelation(rel, kind, first, second, first.split(".")[0] in members,
                                   net.get1(rel, "pitch") if kind == "thread" else None, clearance))
    return out


def _placed(kb: KnowledgeBase, ref: str, poses: Mapping[str, np.ndarray]) -> PlacedFeature:
    feature = kb.model.feature(ref)
    pose = poses.get(feature.object)
    return place(feature, kb.pose(feature.object) if pose is None else pose)


def joint_bound(kb: KnowledgeBase, rel: OutsideRelation, xi: np.ndarray) -> tuple[float, str | None]:
    """How far the set may move along the unit world twist ``xi`` (its amount: a length, or radians) before the
    joint ``rel`` reaches a limit, and which (:data:`LOWER`, :data:`UPPER`); ``(inf, None)`` when none is in the way.

    The joint's turn and slide are linear in the amount (:func:`kr.kb.joints.joint_rates`).
    """
    moving = rel.bodies[0] if rel.first_moves else rel.bodies[1]
    turn_rate, slide_rate = joint_rates(kb.net, rel.name, (moving,), xi)
    joint = joint_of(kb.net, rel.name)
    best: tuple[float, str | None] = (math.inf, None)
    for rate, bounds, now in ((turn_rate, joint.turn_limits, joint.turn),
                              (slide_rate, joint.slide_limits, joint.slide)):
        if bounds is None or abs(rate) <= _FLAT:
            continue
        amount, end = ((bounds[1] - now) / rate, UPPER) if rate > 0.0 else ((now - bounds[0]) / -rate, LOWER)
        if max(0.0, amount) < best[0]:
            best = (max(0.0, amount), end)
    return best


def misses_at(kb: KnowledgeBase, rel: OutsideRelation, poses: Mapping[str, np.ndarray]) -> list[str]:
    """By how much ``rel`` misses with the bodies at ``poses`` (the others where the knowledge base has them).

    A joint never does here: its limits are met in closed form (:func:`joint_bound`), and the set's
    motions are the joint's own.
    """
    if rel.kind == "joint":
        return []
    return check_relation(rel.kind, _placed(kb, rel.first, poses), _placed(kb, rel.second, poses),
                          kb.model.tolerance, rel.pitch, rel.clearance)


def has_plane_faces(kb: KnowledgeBase, rel: OutsideRelation) -> bool:
    """Is ``rel`` an against of two plane faces (whose outlines :func:`separation_at` measures)?

    A curved face (a cylinder's side, a sphere's surface) is not one.
    """
    return rel.kind == "against" and all(_is_plane(kb.model.feature(ref)) for ref in (rel.first, rel.second))


def _is_plane(f: Feature) -> bool:
    return f.kind == "face" and getattr(f, "surface", "plane") == "plane"


def separation_at(kb: KnowledgeBase, rel: OutsideRelation, poses: Mapping[str, np.ndarray]) -> float:
    """How far apart an against's outlines are at ``poses`` (negative: how deep they overlap)."""
    return face_separation(_placed(kb, rel.first, poses), _placed(kb, rel.second, poses))


def fit_end(kb: KnowledgeBase, rel: OutsideRelation, poses: Mapping[str, np.ndarray]) -> str:
    """The end of its depth range a fit or thread is nearest at ``poses``: :data:`MOUTH`, :data:`BOTTOM` or
    :data:`FAR_MOUTH`."""
    shaft, hole = _placed(kb, rel.first, poses), _placed(kb, rel.second, poses)
    least, most = depth_range(shaft.feature, hole.feature)
    depth = insertion_depth(shaft, hole)
    if abs(depth - least) <= abs(depth - most):
        return MOUTH
    return FAR_MOUTH if hole.feature.through else BOTTOM


@dataclass(frozen=True)
class Limit:
    """How far a slide may go along ``+d`` (``plus``) and ``-d`` (``minus``) before a relation ends.

    ``inf`` where it never does; ``plus_end`` and ``minus_end`` name a fit's end
    (:data:`MOUTH`, :data:`BOTTOM`, :data:`FAR_MOUTH`; None for an against or no end).
    """

    plus: float
    minus: float
    plus_end: str | None = None
    minus_end: str | None = None


def slide_limits(kb: KnowledgeBase, rel: OutsideRelation, d: np.ndarray) -> Limit | None:
    """How far the set may slide along ``d`` (a unit vector the relation allows) either way, in closed form.

    None for a relation no closed form here covers (an against of features other than
    two plane faces): the caller follows it with the relation check instead. A joint's
    ends are its limits.
    """
    if rel.kind == "joint":
        return _joint_limits(kb, rel, d)
    first, second = _placed(kb, rel.first, {}), _placed(kb, rel.second, {})
    if rel.kind == "against":
        if not has_plane_faces(kb, rel):
            return None
        moving, staying = (first, second) if rel.first_moves else (second, first)
        lo, hi = _overlap_interval(moving, staying, d)
        return Limit(hi, -lo)
    if rel.kind in ("fit", "thread"):
        return _fit_limits(first, second, rel.first_moves, d)
    return None


def _joint_limits(kb: KnowledgeBase, rel: OutsideRelation, d: np.ndarray) -> Limit:
    """A slide's way each side to a joint's limits."""
    plus, plus_end = joint_bound(kb, rel, np.r_[np.zeros(3), d])
    minus, minus_end = joint_bound(kb, rel, np.r_[np.zeros(3), -d])
    return Limit(plus, minus, plus_end, minus_end)


def _fit_limits(shaft: PlacedFeature, hole: PlacedFeature, shaft_moves: bool, d: np.ndarray) -> Limit:
    """A fit's depth is linear in the slide: it rises by ``-d . u`` a unit when the shaft moves, ``d . u`` when the
    hole does (``u`` the hole's outward axis)."""
    least, most = depth_range(shaft.feature, hole.feature)
    depth = insertion_depth(shaft, hole)
    rate = float(np.dot(d, hole.axis)) * (-1.0 if shaft_moves else 1.0)
    far = FAR_MOUTH if hole.feature.through else BOTTOM

    def way(r: float) -> tuple[float, str | None]:
        if r > _FLAT and math.isfinite(most):
            return max(0.0, (most - depth) / r), far
        if r < -_FLAT:
            return max(0.0, (depth - least) / -r), MOUTH
        return math.inf, None

    (plus, plus_end), (minus, minus_end) = way(rate), way(-rate)
    return Limit(plus, minus, plus_end, minus_end)


# ---------------------------------------------------------------------- outlines under a slide


@dataclass(frozen=True)
class _Rect:
    """A rectangle in the 2-D coordinates of a plane: centre, unit axes (rows), half extents."""

    centre: np.ndarray
    axes: tuple[np.ndarray, np.ndarray]
    half: tuple[float, float]


@dataclass(frozen=True)
class _Disc:
    """A disc in the 2-D coordinates of a plane."""

    centre: np.ndarray
    radius: float


def _outline(face: PlacedFeature, origin: np.ndarray, x: np.ndarray, y: np.ndarray) -> _Rect | _Disc | None:
    """A face's outline in the plane through ``origin`` spanned by ``x`` and ``y``; None when unbounded."""
    f: Feature = face.feature
    centre = np.array([float((face.origin - origin) @ x), float((face.origin - origin) @ y)])
    if f.extent is not None:
        axes = (np.array([float(face.xdir @ x), float(face.xdir @ y)]),
                np.array([float(face.ydir @ x), float(face.ydir @ y)]))
        return _Rect(centre, axes, (float(f.extent[0]), float(f.extent[1])))
    if f.radius is not None:
        return _Disc(centre, float(f.radius))
    return None


def _overlap_interval(moving: PlacedFeature, staying: PlacedFeature, d: np.ndarray) -> tuple[float, float]:
    """The open interval of ``s`` in which ``moving``'s outline, slid by ``s d``, overlaps ``staying``'s."""
    origin, x, y = staying.origin, staying.xdir, staying.ydir
    m, s = _outline(moving, origin, x, y), _outline(staying, origin, x, y)
    if m is None or s is None:
        return -math.inf, math.inf
    step = np.array([float(d @ x), float(d @ y)])
    if isinstance(m, _Disc) and isinstance(s, _Disc):
        return _line_in_disc(m.centre - s.centre, step, m.radius + s.radius)
    if isinstance(m, _Disc) and isinstance(s, _Rect):
        return _line_in_rounded(m.centre, step, s, m.radius)
    if isinstance(m, _Rect) and isinstance(s, _Disc):
        return _line_in_rounded(s.centre, -step, m, s.radius)
    if isinstance(m, _Rect) and isinstance(s, _Rect):
        return _rectangles(m, s, step)
    raise TypeError(f"expected outlines, got {type(m).__name__} and {type(s).__name__}")


def _slab(offset: float, rate: float, half: float) -> tuple[float, float]:
    """The open interval of ``s`` with ``|offset + s rate| < half``."""
    if abs(rate) <= _FLAT:
        return (-math.inf, math.inf) if abs(offset) < half else (math.inf, -math.inf)
    a, b = (-half - offset) / rate, (half - offset) / rate
    return min(a, b), max(a, b)


def _rectangles(m: _Rect, s: _Rect, step: np.ndarray) -> tuple[float, float]:
    """Separating axes of two rectangles in a plane: their four side normals are complete."""
    lo, hi = -math.inf, math.inf
    for n in (*m.axes, *s.axes):
        reach = sum(h * abs(float(a @ n)) for h, a in zip(m.half, m.axes, strict=True)) + \
            sum(h * abs(float(a @ n)) for h, a in zip(s.half, s.axes, strict=True))
        a, b = _slab(float((m.centre - s.centre) @ n), float(step @ n), reach)
        lo, hi = max(lo, a), min(hi, b)
    return lo, hi


def _line_in_disc(offset: np.ndarray, step: np.ndarray, radius: float) -> tuple[float, float]:
    """The open interval of ``s`` with ``|offset + s step| < radius``."""
    a = float(step @ step)
    b = float(offset @ step)
    c = float(offset @ offset) - radius * radius
    if a <= _FLAT:
        return (-math.inf, math.inf) if c < 0.0 else (math.inf, -math.inf)
    disc = b * b - a * c
    if disc <= 0.0:
        return math.inf, -math.inf
    root = math.sqrt(disc)
    return (-b - root) / a, (-b + root) / a


def _line_in_rounded(point: np.ndarray, step: np.ndarray, rect: _Rect, radius: float) -> tuple[float, float]:
    """The open interval of ``s`` in which ``point + s step`` is nearer than ``radius`` to the rectangle
    (the rectangle grown by a disc: two grown rectangles and four corner discs, whose union is convex)."""
    rel = point - rect.centre
    u, v = rect.axes
    hx, hy = rect.half
    pieces = []
    for gx, gy in ((hx + radius, hy), (hx, hy + radius)):
        ax = _slab(float(rel @ u), float(step @ u), gx)
        ay = _slab(float(rel @ v), float(step @ v), gy)
        pieces.append((max(ax[0], ay[0]), min(ax[1], ay[1])))
    for sx in (-1.0, 1.0):
        for sy in (-1.0, 1.0):
            pieces.append(_line_in_disc(rel - sx * hx * u - sy * hy * v, step, radius))
    found = [(a, b) for a, b in pieces if a < b]
    if not found:
        return math.inf, -math.inf
    return min(a for a, _ in found), max(b for _, b in found)
