"""Curved contacts: a cylinder's side or a sphere against a plane face, another side, a hole's rim.

Glossary: a *side* is a cylinder's curved face (``q`` its centre, ``u`` its axis, ``r``
its radius, ``l`` its length); a *sphere* a sphere's surface (``s`` its centre, ``r``);
a *plane* a flat face (``o`` its centre, ``n`` its outward normal, its outline); a
*hole* a round hole's mouth (``m`` its centre, ``h`` its axis pointing out, ``rho`` its
radius); the *contact* the place two surfaces touch: a line (a side on a plane, two
parallel sides) or a point (a sphere on a plane, on a sphere, on a side), or a circle
(a sphere seated on a hole's rim); ``tol`` a :class:`~kr.geometry.tolerance.Tolerance`.

- :data:`PAIRS` -- the pairs of surfaces an against may join, and what each leaves.
- :func:`pair_of`, :func:`pair_code` -- which pair two features (or surfaces) make (None:
  none kr knows).
- :func:`is_curved_against` -- is an against between these features a curved contact?
- :class:`Contact`, :func:`contact_of` -- a contact's geometry in the world: the
  constraint code it leaves both bodies (TPRL, TPRP, RP), its normal, a point, the line's
  direction; computed from the features as they are placed.
- :func:`shape_misses` -- the load check's distances and angles: by how much the
  surfaces miss touching as the pair needs (the outline is :mod:`kr.geometry.relation_check`'s).
- :func:`seat_height` -- how far out of a round hole's mouth a sphere sits on its rim.
- :func:`ordered`, :func:`surface_of` -- a pair's features in :data:`PAIRS`'s order, a
  feature's surface by its name there (for :mod:`kr.geometry.contact_error`).
- :func:`plane_of` -- the curved feature and the plane face of a pair that has one.
- :func:`patch` -- the contact as a degenerate face in the plane face's plane (a segment
  of no width, a point), so that outlines are tested and overlaps found with the flat
  faces' tools.

What each contact leaves is the same motion for both bodies, relative to each other: a
line contact keeps the velocity of every point of its line in the tangent plane
(TPRL: slide in it, turn about the normal, roll about the line), a point contact the
velocity of its point (TPRP: slide, turn about any axis through the sphere's centre), a
sphere on a rim the whole velocity of its centre (RP). The first-order motion, as the
paper's codes are: rolling a cylinder a finite angle is a turn about its own axis and a
slide.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from kr.geometry.features import Feature, PlacedFeature
from kr.geometry.formatting import measure_text
from kr.geometry.tolerance import DEFAULT, Tolerance

__all__ = ["PAIRS", "UNCOMPUTABLE", "Contact", "pair_of", "pair_code", "is_curved_against", "contact_of", "ordered",
           "surface_of", "shape_misses", "patch", "surface_text", "seat_height", "plane_of"]

#: The pairs of surfaces an against may join (the curved one first), and the code each
#: leaves: flat faces TPR; a side on a plane or on a parallel side TPRL; a sphere on a
#: plane, on another sphere or on a side TPRP; a sphere seated in a round hole's mouth RP.
PAIRS: dict[tuple[str, str], str] = {
    ("plane", "plane"): "TPR",
    ("cylinder", "plane"): "TPRL",
    ("cylinder", "cylinder"): "TPRL",
    ("sphere", "plane"): "TPRP",
    ("sphere", "sphere"): "TPRP",
    ("sphere", "cylinder"): "TPRP",
    ("sphere", "hole"): "RP",
}

#: The one miss of a relation whose numbers overflow: refused, never passed by a comparison with nan.
UNCOMPUTABLE = "cannot be checked: its numbers are too large or too small to compute with"

_WORDS = {"plane": "a plane face", "cylinder": "a cylinder's side", "sphere": "a sphere's surface", "hole": "a hole"}


def _surface(f: Feature) -> str:
    return "hole" if f.kind == "hole" else f.surface


def surface_text(f: Feature) -> str:
    """What a feature is, in words: ``a cylinder's side``."""
    return _WORDS.get(_surface(f), f"a {f.kind}")


def pair_of(a: Feature, b: Feature) -> tuple[str, bool] | None:
    """The code of the :data:`PAIRS` entry two features make and whether they come in its
    order (True) or the other way round; None when an against cannot join them."""
    return pair_code(_surface(a), _surface(b))


def pair_code(a: str, b: str) -> tuple[str, bool] | None:
    """:func:`pair_of` for surfaces named as :data:`PAIRS` names them (``plane``, ``cylinder``,
    ``sphere``, ``hole``)."""
    if (a, b) in PAIRS:
        return PAIRS[(a, b)], True
    if (b, a) in PAIRS:
        return PAIRS[(b, a)], False
    return None


def is_curved_against(a: Feature, b: Feature) -> bool:
    """Does an against between ``a`` and ``b`` involve a curved surface or a hole's rim?"""
    return a.is_curved or b.is_curved or a.kind == "hole" or b.kind == "hole"


class Contact(NamedTuple):
    """A contact in the world: ``code`` (TPRL, TPRP, RP), ``normal`` (unit, sign
    meaningless; None for RP), ``point`` (on the line rolled about, on the normal line
    through the sphere's centre, or the centre turned about) and ``roll`` (TPRL's line)."""

    code: str
    normal: np.ndarray | None
    point: np.ndarray
    roll: np.ndarray | None = None


def _unit(v: np.ndarray) -> np.ndarray | None:
    n = float(np.linalg.norm(v))
    return None if n == 0.0 or not math.isfinite(n) else v / n


def _across(v: np.ndarray, a: np.ndarray) -> np.ndarray:
    """The part of ``v`` at right angles to the unit ``a``."""
    return np.asarray(v - float(np.dot(v, a)) * a, dtype=np.float64)


def _any_across(a: np.ndarray) -> np.ndarray:
    """Some unit direction at right angles to the unit ``a`` (a fixed choice)."""
    helper = np.eye(3)[int(np.argmin(np.abs(a)))]
    c = np.cross(a, helper)
    return np.asarray(c / np.linalg.norm(c), dtype=np.float64)


def _ordered(a: PlacedFeature, b: PlacedFeature) -> tuple[str, PlacedFeature, PlacedFeature]:
    found = pair_of(a.feature, b.feature)
    if found is None:
        raise ValueError(f"expected an against kr knows, got {surface_text(a.feature)} against "
                         f"{surface_text(b.feature)}")
    code, in_order = found
    return code, (a if in_order else b), (b if in_order else a)


def ordered(a: PlacedFeature, b: PlacedFeature) -> tuple[PlacedFeature, PlacedFeature]:
    """The two features of an against in :data:`PAIRS`'s order (the curved one first).

    Raises
    ------
    ValueError
        For features no against joins.
    """
    _, c, o = _ordered(a, b)
    return c, o


def surface_of(f: PlacedFeature) -> str:
    """A placed feature's surface as :data:`PAIRS` names it (``hole`` for a hole)."""
    return _surface(f.feature)


def contact_of(a: PlacedFeature, b: PlacedFeature) -> Contact:
    """The contact of an against between ``a`` and ``b`` (in either order), as they are placed.

    Meant for a contact that holds; from poses where it does not, the nearest reading
    (the line's direction projected into the plane, the normal along the centres).

    Raises
    ------
    ValueError
        For features no against joins (:func:`pair_of`), or two flat faces (TPR, no contact to read).
    """
    code, c, o = _ordered(a, b)
    kinds = (_surface(c.feature), _surface(o.feature))
    if kinds == ("plane", "plane"):
        raise ValueError("expected a curved contact, got two plane faces")
    centre = np.asarray(c.origin, dtype=np.float64)
    if kinds[1] == "hole":
        return Contact("RP", None, centre)
    if kinds == ("cylinder", "plane"):
        n = np.asarray(o.axis, dtype=np.float64)
        roll = _unit(_across(c.axis, n))
        return Contact(code, n, centre, _any_across(n) if roll is None else roll)
    if kinds == ("cylinder", "cylinder"):
        u = np.asarray(c.axis, dtype=np.float64)
        between = _unit(_across(o.origin - centre, u))
        return Contact(code, _any_across(u) if between is None else between, centre, u)
    if kinds == ("sphere", "plane"):
        return Contact(code, np.asarray(o.axis, dtype=np.float64), centre)
    if kinds == ("sphere", "sphere"):
        apart = _unit(np.asarray(o.origin - centre, dtype=np.float64))
        return Contact(code, np.array([0.0, 0.0, 1.0]) if apart is None else apart, centre)
    # a sphere on a side: the normal from the side's axis through the sphere's centre
    out = _unit(_across(centre - o.origin, o.axis))
    return Contact(code, _any_across(o.axis) if out is None else out, centre)


def _length(x: float, tol: Tolerance) -> str:
    return measure_text(x, tol.linear)


def _deg(rad: float, tol: Tolerance) -> str:
    return f"{measure_text(math.degrees(rad), math.degrees(tol.angular))} degrees"


def _gap_miss(gap: float, what: str, how: str, tol: Tolerance) -> list[str]:
    """``what`` is ``gap`` from touching (must touch ``how``), or ``-gap`` into it."""
    if gap > tol.linear:
        return [f"{what} {_length(gap, tol)} apart (must touch {how})"]
    if gap < -tol.linear:
        return [f"{what} {_length(-gap, tol)} into each other (must touch {how})"]
    return []


def _off_parallel(u: np.ndarray, v: np.ndarray) -> float:
    """The angle between two lines' directions (sign ignored), in [0, pi/2]."""
    s = float(np.linalg.norm(np.cross(u, v)))
    return _finite(math.atan2(s, abs(float(np.dot(u, v)))))


class _Overflow(ArithmeticError):
    """A measured number that is not finite: the relation cannot be checked."""


def _finite(x: float) -> float:
    if not math.isfinite(x):
        raise _Overflow(x)
    return x


def shape_misses(a: PlacedFeature, b: PlacedFeature, tol: Tolerance = DEFAULT) -> list[str]:
    """By how much a curved against between ``a`` and ``b`` misses touching as its pair must.

    A side on a plane: its axis parallel to the plane, at its radius from it; two sides:
    axes parallel, as far apart as their radii together, overlapping along them; a sphere
    on a plane: its centre at its radius from it; on a sphere or a side: the centres (the
    centre and the axis) as far apart as the radii together, the sphere between the side's
    ends; in a hole's mouth: the hole round and smaller than the sphere, the centre on the
    hole's axis, as far out of the mouth as puts the sphere on the rim. Outlines are not
    looked at here (:func:`kr.geometry.relation_check.check_against` does). Numbers that
    overflow give the one miss :data:`UNCOMPUTABLE`.
    """
    try:
        with np.errstate(all="ignore"):
            return _shape_misses(a, b, tol)
    except _Overflow:
        return [UNCOMPUTABLE]


def _shape_misses(a: PlacedFeature, b: PlacedFeature, tol: Tolerance) -> list[str]:
    found = pair_of(a.feature, b.feature)
    if found is None:
        return [f"{surface_text(a.feature)} against {surface_text(b.feature)} is no contact kr knows (plane "
                "faces; a cylinder's side or a sphere on a plane face; a side on a parallel side; a sphere on a "
                "sphere or a side; a sphere in a round hole's mouth)"]
    _, c, o = _ordered(a, b)
    kinds = (_surface(c.feature), _surface(o.feature))
    centre, r = np.asarray(c.origin, dtype=np.float64), float(c.feature.radius or 0.0)
    misses: list[str] = []
    if kinds[1] == "plane":
        n = np.asarray(o.axis, dtype=np.float64)
        height = _finite(float(np.dot(n, centre - o.origin)) - r) + r
        if kinds[0] == "cylinder":
            tilt = math.pi / 2.0 - _off_parallel(c.axis, n)
            if tilt > tol.angular:
                misses.append(f"the side's axis is {_deg(tilt, tol)} from parallel to the plane")
            misses += _gap_miss(height - r, "side and plane are", "along a line", tol)
        else:
            misses += _gap_miss(height - r, "sphere and plane are", "at a point", tol)
    elif kinds == ("cylinder", "cylinder"):
        u = np.asarray(c.axis, dtype=np.float64)
        off = _off_parallel(u, o.axis)
        if off > tol.angular:
            misses.append(f"the sides' axes are {_deg(off, tol)} from parallel")
        apart = _finite(float(np.linalg.norm(_across(o.origin - centre, u))) - r - float(o.feature.radius or 0.0))
        misses += _gap_miss(apart, "the sides are", "along a line", tol)
        along = _finite(float(np.dot(o.origin - centre, u)))
        half_c, half_o = float(c.feature.length or 0.0) / 2.0, float(o.feature.length or 0.0) / 2.0
        overlap = _finite(min(half_c, along + half_o) - max(-half_c, along - half_o))
        if overlap < -tol.linear:
            misses.append(f"the sides do not overlap along their axes ({_length(-overlap, tol)} apart)")
        elif overlap <= tol.linear:
            misses.append("the sides meet only at their ends (they must overlap along their axes)")
    elif kinds == ("sphere", "sphere"):
        apart = _finite(float(np.linalg.norm(o.origin - centre)) - r - float(o.feature.radius or 0.0))
        misses += _gap_miss(apart, "the spheres are", "at a point", tol)
    elif kinds == ("sphere", "cylinder"):
        along = _finite(float(np.dot(centre - o.origin, o.axis)))
        half = _finite(float(o.feature.length or 0.0) / 2.0)
        if abs(along) > half - tol.linear:
            beyond = abs(along) - half
            misses.append(f"the sphere's centre is {_length(abs(beyond), tol)} "
                          f"{'beyond' if beyond > 0 else 'within'} the side's end (it must be between the ends)")
        apart = _finite(float(np.linalg.norm(_across(centre - o.origin, o.axis))) - r - float(o.feature.radius or 0.0))
        misses += _gap_miss(apart, "sphere and side are", "at a point", tol)
    else:
        misses += _seat_misses(c, o, centre, r, tol)
    return misses


def _seat_misses(sphere: PlacedFeature, hole: PlacedFeature, centre: np.ndarray, r: float,
                 tol: Tolerance) -> list[str]:
    """A sphere seated on a round hole's rim: the hole round and smaller, the centre on its axis, at its seat."""
    if hole.feature.radius is None:
        return ["a sphere sits only in a round hole's mouth (this one is rectangular)"]
    rho = float(hole.feature.radius)
    if r <= rho + tol.linear:
        return [f"the sphere's radius {measure_text(r)} is not larger than the hole's {measure_text(rho)}: "
                "it cannot sit on the mouth's rim"]
    misses = []
    h = np.asarray(hole.axis, dtype=np.float64)
    off = _finite(float(np.linalg.norm(_across(centre - hole.origin, h))))
    if off > tol.linear:
        misses.append(f"the sphere's centre is {_length(off, tol)} off the hole's axis")
    height = _finite(float(np.dot(centre - hole.origin, h)) - math.sqrt(r * r - rho * rho))
    if height > tol.linear:
        misses.append(f"the sphere is {_length(height, tol)} out from its seat on the mouth's rim (must touch it)")
    elif height < -tol.linear:
        misses.append(f"the sphere is {_length(-height, tol)} past its seat on the mouth's rim (into the rim)")
    return misses


def seat_height(sphere: Feature, hole: Feature) -> float:
    """How far out of a round hole's mouth a sphere's centre is when it sits on the rim."""
    r, rho = float(sphere.radius or 0.0), float(hole.radius or 0.0)
    return math.sqrt(max(r * r - rho * rho, 0.0))


def plane_of(a: PlacedFeature, b: PlacedFeature) -> tuple[PlacedFeature, PlacedFeature] | None:
    """(the side or sphere, the plane face) of a curved against on a plane; None for other pairs."""
    if a.feature.is_curved and b.feature.kind == "face" and not b.feature.is_curved:
        return a, b
    if b.feature.is_curved and a.feature.kind == "face" and not a.feature.is_curved:
        return b, a
    return None


def patch(curved: PlacedFeature, plane: PlacedFeature) -> PlacedFeature:
    """The contact of a side or a sphere with a plane face, as a face in that plane.

    A side's contact is its axis's shadow on the plane, its length long and of no
    width (a rectangle of extent (l/2, 0), x along the line); a sphere's the foot of its
    centre (a disc of radius 0). Its outline is compared with the plane face's as two
    flat faces' are (:func:`kr.geometry.relation_check.face_separation`,
    :func:`kr.geometry.overlap.overlap_shift`).
    """
    n = np.asarray(plane.axis, dtype=np.float64)
    centre = np.asarray(curved.origin, dtype=np.float64)
    foot = centre - float(np.dot(n, centre - plane.origin)) * n
    f = curved.feature
    if f.surface == "cylinder":
        roll = _unit(_across(curved.axis, n))
        x = _any_across(n) if roll is None else roll
        extent: tuple[float, float] | None = (float(f.length or 0.0) / 2.0, 0.0)
        radius = None
    else:
        x, extent, radius = _any_across(n), None, 0.0
    frame = np.eye(4)
    frame[:3, 0], frame[:3, 1], frame[:3, 2], frame[:3, 3] = x, np.cross(n, x), n, foot
    contact = Feature(f.object, f"{f.name} contact", "face", frame, extent=extent, radius=radius)
    return PlacedFeature(contact, frame)
