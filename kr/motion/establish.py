"""REL-ESTABLISH: the minimal world motion that makes a relation hold (paper section 6).

Glossary: ``M`` a world-frame rigid motion, 4x4: ``new body2world = M @ old``; ``n1``,
``n2`` the outward normals of the fixed and the moving face; ``tip``, ``mouth`` the
origins of a shaft and of a hole; *measure* of a motion the pair (distance, angle): how
far a chosen point moves and by how much the body turns.

- :func:`against_motion` -- put a face against another: turn, lift, slide only if the
  faces would not overlap; a curved contact (a cylinder's side or a sphere on a plane, on
  a side or a sphere, a sphere in a round hole's mouth) the same way: the least turn that
  lets the surfaces touch as their pair must, the least lift or push that makes them
  touch, the least slide that puts the contact within the plane face's outline.
- :func:`against_within` -- put a face against another by a motion the body is allowed
  (RL, HEL, TL, TLR, TPR, FREE): the parameters of the family solved exactly (an angle
  about the axis, a turn along the helix, a distance along the line, a planar motion),
  as a path that keeps its turns; refused saying what was tried.
- :func:`insert_motion` -- put a shaft into a hole to a depth (default
  :func:`default_depth`): line the axes up, turn a key the least way into its slot (a
  way round its sizes allow, within the fit's clearance), push in; or, with
  ``moving="hole"``, the hole's body onto the shaft the same way.
- :func:`relation_motion` -- the minimal motion making an against, fit or thread hold,
  keeping whatever already satisfies it (the loop equation's missing term).
- :func:`loop_error` -- by how much the loop equation misses: the measure of
  :func:`relation_motion`, zero (within tolerance) exactly when the relation holds.
- :func:`motion_measure`, :func:`is_smaller`, :func:`is_progress` -- the order the
  iteration of paper Fig. 15/16 uses to detect "no progress".
- :class:`RefusedError` -- the relation cannot be established by moving this body.

What is minimal: every motion turns about the moving feature's origin (face centre,
shaft tip) by the smallest rotation that lines the directions up (``acos(-n1.n2)`` about
``n1 x n2``; for directions that already point the same way, a half turn about the
moving feature's own x axis, a fixed and deterministic choice), then translates that
origin by the shortest vector that makes the relation hold. For against, that is the
lift along ``n1`` into the fixed plane, plus, only when the outlines would not overlap,
the shortest slide in the plane that makes them overlap by ``overlap`` (default twice
the linear tolerance: the least the checker accepts, doubled against rounding; see
:func:`kr.geometry.overlap.overlap_shift`). The rotation about the normal and any further slide
are left unspent. For a curved contact the turn is about the curved feature's centre (a
side's axis turned the least way into the plane, or parallel to the other side's; a plane
face's normal the least way across a side's axis; a sphere never turns) and the
translation the shortest that makes the surfaces touch, then the contact slid onto the
plane face's outline (or along the other side's axis) by ``overlap``; a body moving onto
a curved one moves by the same steps the other way. For a fit, the translation brings the tip onto the hole's axis at
the depth asked; the rotation about the axis is not spent, except for a key, which takes
the smallest of the rotations onto the orientations its slot admits (two, up to a half
turn; four when the key is square).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from kr.dof.constraints import Constraint
from kr.errors import KRError, RefusedError
from kr.geometry import vec3
from kr.geometry.curved import is_curved_against, pair_of, patch, seat_height, shape_misses, surface_text
from kr.geometry.features import PlacedFeature
from kr.geometry.formatting import number_text, vector_text
from kr.geometry.overlap import overlap_shift
from kr.geometry.relation_check import (
    check_fit,
    check_relation,
    depth_range,
    faces_overlap,
    insertion_depth,
    key_orientations,
)
from kr.geometry.tolerance import DEFAULT, Tolerance, angle_between
from kr.geometry.transforms import axis_angle_from_matrix, transform_from, transform_from_axis_angle_point
from kr.motion.feasibility import transform_from_twist, twist_from_transform

__all__ = [
    "RefusedError",
    "Measure",
    "against_motion",
    "against_within",
    "insert_motion",
    "default_depth",
    "relation_motion",
    "loop_error",
    "motion_measure",
    "is_smaller",
    "is_progress",
]

#: A motion's size: (distance a point moves, angle turned in radians).
Measure = tuple[float, float]



def _require(feature: PlacedFeature, kind: str, role: str) -> None:
    f = feature.feature
    if f.kind != kind:
        raise RefusedError(f"expected {role} to be a {kind}, got the {f.kind} {f.ref}")


def _moved(M: np.ndarray, feature: PlacedFeature) -> PlacedFeature:
    return PlacedFeature(feature.feature, M @ feature.feature2world)


def _translation(t: ArrayLike) -> np.ndarray:
    return transform_from(np.eye(3), t)


def _turn_onto(u: np.ndarray, v: np.ndarray, flip_axis: np.ndarray, centre: np.ndarray,
               tol: Tolerance) -> np.ndarray:
    """The smallest rotation about an axis through ``centre`` taking direction ``u`` to ``v``.

    Near a half turn the cross product no longer fixes the axis; there the rotation is a
    half turn about ``flip_axis`` (at right angles to ``u``) followed by the small
    rotation from ``-u`` to ``v``.
    """
    uu, vv = u.tolist(), v.tolist()  # one 3-vector each: plain arithmetic beats numpy's calls
    cross = vec3.cross(uu, vv)
    sin = vec3.norm(cross)
    if sin > tol.angular or vec3.dot(uu, vv) > 0.0:
        if sin == 0.0:
            return np.eye(4)
        return transform_from_axis_angle_point(np.array(cross) / sin, angle_between(u, v), centre)
    flip = transform_from_axis_angle_point(flip_axis, np.pi, centre)
    return _turn_onto(-u, v, flip_axis, centre, tol) @ flip


def _key_targets(shaft: PlacedFeature, hole: PlacedFeature, tol: Tolerance,
                 clearance: float | None, onto: PlacedFeature | None = None) -> list[np.ndarray]:
    """The directions the moving side's x axis may take: ``onto``'s x (up to a half turn)
    and, when the sides may swap, its y (a quarter turn). ``onto`` is the side that stays,
    the hole by default (the key turns into its slot)."""
    onto = hole if onto is None else onto
    same, turned = key_orientations(shaft.feature, hole.feature, tol, clearance)
    targets = []
    if same:
        targets += [onto.xdir, -onto.xdir]
    if turned:
        targets += [onto.ydir, -onto.ydir]
    return targets


def _about(R: np.ndarray, centre: np.ndarray) -> np.ndarray:
    return transform_from(R, centre - R @ centre)


def _turn_frame(mover: PlacedFeature, z: np.ndarray, targets: list[np.ndarray], tol: Tolerance) -> np.ndarray:
    """Turn ``mover`` about its origin, its axis onto ``z`` and (if any ``targets``) its x onto the nearest one.

    A round feature may end at any turn about the axis, so the least rotation is the one
    taking its axis straight onto ``z``. A key may end in only two or four orientations;
    the least rotation is the smallest of the rotations onto each.
    """
    if not targets:
        return _turn_onto(mover.axis, z, mover.xdir, mover.origin, tol)
    frame = mover.feature2world[:3, :3]
    turns = [np.column_stack((x, np.cross(z, x), z)) @ frame.T for x in targets]
    angles = [axis_angle_from_matrix(R)[1] for R in turns]
    return _about(turns[int(np.argmin(angles))], mover.origin)


def _line_up(shaft: PlacedFeature, hole: PlacedFeature, tol: Tolerance,
             clearance: float | None = None) -> np.ndarray:
    """Turn the shaft about its tip so that it points into the hole, a key lined up with its slot."""
    return _turn_frame(shaft, -hole.axis, _key_targets(shaft, hole, tol, clearance), tol)


def _line_up_hole(shaft: PlacedFeature, hole: PlacedFeature, tol: Tolerance,
                  clearance: float | None = None) -> np.ndarray:
    """Turn the hole about its mouth so that it faces the shaft, a slot lined up with its key.

    Lined up, the slot's x lies along the key's x; turned a quarter (the key's width
    along the slot's height), along the key's y.
    """
    return _turn_frame(hole, -shaft.axis, _key_targets(shaft, hole, tol, clearance, onto=shaft), tol)


def default_depth(shaft: PlacedFeature, hole: PlacedFeature) -> float:
    """How deep an insert without a depth goes: the shaft's whole length, or to a blind hole's bottom if nearer.

    Through a through hole that leaves the shaft's end at the mouth; a shaft without a
    length goes to a blind hole's bottom, or just to the mouth of a through hole.
    """
    length = shaft.feature.length
    if hole.feature.through or hole.feature.depth is None:
        return float(length) if length is not None else 0.0
    bottom = float(hole.feature.depth)
    return bottom if length is None else min(float(length), bottom)


def _push_in(turn: np.ndarray, shaft: PlacedFeature, hole: PlacedFeature, depth: float) -> np.ndarray:
    tip = _moved(turn, shaft).origin
    return _translation(hole.origin - depth * hole.axis - tip) @ turn


def _push_onto(turn: np.ndarray, shaft: PlacedFeature, hole: PlacedFeature, depth: float) -> np.ndarray:
    """After ``turn`` of the hole's body, slide the hole along the shaft's axis until the tip is ``depth`` in."""
    mouth = _moved(turn, hole).origin
    return _translation(shaft.origin - depth * shaft.axis - mouth) @ turn


def against_motion(moving: PlacedFeature, fixed: PlacedFeature, tol: Tolerance = DEFAULT,
                   overlap: float | None = None) -> np.ndarray:
    """The minimal world motion putting face ``moving`` against face ``fixed`` (paper Fig. 5, 6).

    Parameters
    ----------
    moving, fixed : PlacedFeature
        Faces; ``moving`` belongs to the body that moves.
    tol : Tolerance
    overlap : float, optional
        How deeply the outlines must overlap when a slide is needed; default
        ``2 * tol.linear``.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        ``M`` with ``new body2world = M @ old body2world``.

    Raises
    ------
    RefusedError
        When either feature is not a face, or the faces are too small to overlap.

    Examples
    --------
    >>> from kr.geometry.features import block_features, place
    >>> from kr.geometry.transforms import transform_from_xyz_rpy
    >>> top = place(block_features("B1", [40, 40, 10])["top"], np.eye(4))
    >>> bottom = place(block_features("B2", [10, 10, 10])["bottom"], transform_from_xyz_rpy([0, 0, 30]))
    >>> against_motion(bottom, top)[:3, 3].tolist()
    [0.0, 0.0, -20.0]
    """
    if is_curved_against(moving.feature, fixed.feature):
        return _curved_motion(moving, fixed, tol, 2.0 * tol.linear if overlap is None else float(overlap))
    _require(moving, "face", "the moving feature")
    _require(fixed, "face", "the fixed feature")
    n1 = fixed.axis
    turn = _turn_onto(moving.axis, -n1, moving.xdir, moving.origin, tol)
    lift = _translation(-float(np.dot(n1, turn[:3, :3] @ moving.origin + turn[:3, 3] - fixed.origin)) * n1)
    M = lift @ turn
    depth = 2.0 * tol.linear if overlap is None else float(overlap)
    moved = _moved(M, moving)
    if faces_overlap(fixed, moved, depth):
        return M  # the outlines overlap deeply enough already: no slide (the exact test, in plain floats)
    try:
        slide = overlap_shift(moved, fixed, depth)
    except KRError as err:
        raise RefusedError(str(err)) from err
    return _translation(slide) @ M


def _surface(f: PlacedFeature) -> str:
    return "hole" if f.feature.kind == "hole" else f.feature.surface


def _unit_or(v: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    """``v`` made unit, or ``fallback`` (unit) when ``v`` is nothing."""
    size = float(np.linalg.norm(v))
    return v / size if size > 0.0 else fallback


def _across(v: np.ndarray, a: np.ndarray) -> np.ndarray:
    return np.asarray(v - float(np.dot(v, a)) * a, dtype=np.float64)


def _onto_outline(M: np.ndarray, curved: PlacedFeature, plane: PlacedFeature, depth: float,
                  curved_moves: bool) -> np.ndarray:
    """After ``M`` (of the moving side), the least slide in the plane putting the contact within its outline."""
    moved_curved, moved_plane = (_moved(M, curved), plane) if curved_moves else (curved, _moved(M, plane))
    try:
        slide = overlap_shift(patch(moved_curved, moved_plane), moved_plane, depth)
    except KRError as err:
        raise RefusedError(str(err)) from err
    return _translation(slide if curved_moves else -slide) @ M


def _curved_motion(moving: PlacedFeature, fixed: PlacedFeature, tol: Tolerance, depth: float) -> np.ndarray:
    """The least motion of ``moving``'s body making a curved contact with ``fixed`` hold (see the module)."""
    if pair_of(moving.feature, fixed.feature) is None:
        raise RefusedError(shape_misses(moving, fixed, tol)[0])
    kinds = (_surface(moving), _surface(fixed))
    if "hole" in kinds:
        sphere, hole = (moving, fixed) if kinds[1] == "hole" else (fixed, moving)
        misses = shape_misses(sphere, hole, tol)
        if hole.feature.radius is None or float(sphere.feature.radius or 0.0) <= float(hole.feature.radius) \
                + tol.linear:
            raise RefusedError(misses[0])
        seat = hole.origin + seat_height(sphere.feature, hole.feature) * hole.axis
        shift = seat - sphere.origin
        return _translation(shift if sphere is moving else -shift)
    if kinds in (("cylinder", "plane"), ("plane", "cylinder")):
        return _side_on_plane(moving, fixed, tol, depth)
    if kinds in (("sphere", "plane"), ("plane", "sphere")):
        ball, plane = (moving, fixed) if kinds[0] == "sphere" else (fixed, moving)
        n = plane.axis
        lift = (float(ball.feature.radius or 0.0) - float(np.dot(n, ball.origin - plane.origin))) * n
        M = _translation(lift if ball is moving else -lift)
        return _onto_outline(M, ball, plane, depth, ball is moving)
    if kinds == ("cylinder", "cylinder"):
        return _side_on_side(moving, fixed, tol, depth)
    # a sphere on a sphere or on a side: along the line of the centres (or from the axis)
    ball, other = (moving, fixed) if kinds[0] == "sphere" else (fixed, moving)
    reach = float(ball.feature.radius or 0.0) + float(other.feature.radius or 0.0)
    if _surface(other) == "sphere":
        base = other.origin
        out = _unit_or(ball.origin - other.origin, np.array([0.0, 0.0, 1.0]))
    else:
        half = float(other.feature.length or 0.0) / 2.0
        if half <= depth:
            raise RefusedError(f"{other.feature.ref} is too short for a sphere to touch its side between its ends")
        along = float(np.clip(np.dot(ball.origin - other.origin, other.axis), -half + depth, half - depth))
        base = other.origin + along * other.axis
        out = _unit_or(_across(ball.origin - other.origin, other.axis), _any_across(other.axis))
    shift = base + reach * out - ball.origin
    return _translation(shift if ball is moving else -shift)


def _any_across(a: np.ndarray) -> np.ndarray:
    c = np.cross(a, np.eye(3)[int(np.argmin(np.abs(a)))])
    return np.asarray(c / np.linalg.norm(c), dtype=np.float64)


def _side_on_plane(moving: PlacedFeature, fixed: PlacedFeature, tol: Tolerance, depth: float) -> np.ndarray:
    """A side laid on a plane (or a plane laid on a side): the least turn, the lift, the slide."""
    side, plane = (moving, fixed) if _surface(moving) == "cylinder" else (fixed, moving)
    r = float(side.feature.radius or 0.0)
    if side is moving:
        n, u = plane.axis, side.axis
        target = _unit_or(_across(u, n), _unit_or(_across(side.xdir, n), _any_across(n)))
        turn = _turn_onto(u, target, side.xdir, side.origin, tol)
        lift = (r - float(np.dot(n, side.origin - plane.origin))) * n
        return _onto_outline(_translation(lift) @ turn, side, plane, depth, True)
    n, u = plane.axis, side.axis
    target = _unit_or(_across(n, u), _unit_or(_across(plane.xdir, u), _any_across(u)))
    turn = _turn_onto(n, target, plane.xdir, plane.origin, tol)
    push = (float(np.dot(target, side.origin - plane.origin)) - r) * target
    return _onto_outline(_translation(push) @ turn, side, plane, depth, False)


def _side_on_side(moving: PlacedFeature, fixed: PlacedFeature, tol: Tolerance, depth: float) -> np.ndarray:
    """A side laid along a parallel side: the least turn parallel, the push to touch, the slide to overlap."""
    u = fixed.axis if float(np.dot(moving.axis, fixed.axis)) >= 0.0 else -fixed.axis
    turn = _turn_onto(moving.axis, u, moving.xdir, moving.origin, tol)
    offset = _across(moving.origin - fixed.origin, u)
    out = _unit_or(offset, _any_across(u))
    reach = float(moving.feature.radius or 0.0) + float(fixed.feature.radius or 0.0)
    push = (reach - float(np.linalg.norm(offset))) * out
    half = (float(moving.feature.length or 0.0) + float(fixed.feature.length or 0.0)) / 2.0
    if half <= depth:
        raise RefusedError(f"the sides of {moving.feature.ref} and {fixed.feature.ref} are too short to overlap "
                           f"by {number_text(depth)}")
    along = float(np.dot(moving.origin - fixed.origin, u))
    slide = (float(np.clip(along, -half + depth, half - depth)) - along) * u
    return _translation(push + slide) @ turn


def _turn_about(a: np.ndarray, u: np.ndarray, v: np.ndarray, tol: Tolerance) -> float | None:
    """The angle (in (-pi, pi]) about ``a`` that turns direction ``u`` onto ``v``; None if none does.

    A direction along ``a`` is turned onto itself by every angle: 0 is returned then.
    """
    ua, va = float(np.dot(u, a)), float(np.dot(v, a))
    if abs(ua - va) > tol.angular:
        return None
    up, vp = u - ua * a, v - va * a
    if float(np.linalg.norm(up)) <= tol.angular:
        return 0.0
    return math.atan2(float(np.dot(a, np.cross(up, vp))), float(np.dot(up, vp)))


def _gap(xi: np.ndarray, moving: PlacedFeature, fixed: PlacedFeature) -> float:
    """How far ``moving``'s centre is from ``fixed``'s plane (along its normal) after ``exp(xi)``."""
    return float(np.dot(fixed.axis, _moved(transform_from_twist(xi), moving).origin - fixed.origin))


def _deg(angle: float, tol: Tolerance) -> str:
    return number_text(math.degrees(angle), math.degrees(tol.angular))


def against_within(moving: PlacedFeature, fixed: PlacedFeature, allowed: Constraint, tol: Tolerance = DEFAULT,
                   overlap: float | None = None) -> np.ndarray:
    """A motion ``allowed`` permits that puts face ``moving`` against face ``fixed``, as a twist (a path).

    The moving face's normal must end opposite the fixed face's and its centre in the
    fixed face's plane. Each family is solved exactly, not sampled:

    - RL (axis ``a`` through ``p``): the angle about ``a`` turning the normal onto the
      opposite of the fixed one (the least, in (-180, 180] degrees), then the plane
      distance must be zero;
    - HEL (pitch ``P``): as RL, the angle fixed up to whole turns ``k``, each of which
      advances ``P`` along ``a``; ``k`` is the one that closes the distance (a whole
      number); a face normal along the axis may turn any angle: the turn is the distance
      along the axis divided by the pitch (``distance / P`` turns);
    - TL: the distance along the line that closes the gap (the normals already opposite);
    - TLR: the RL angle, then the TL distance;
    - TPR (normal ``c``): the angle about ``c`` through the face's centre, then the least
      slide across ``c`` onto the plane and, if the outlines would not overlap, along the
      line both planes share;
    - FREE: :func:`against_motion`.

    The result ``xi`` keeps its turns (``exp(t xi)``, ``t`` in [0, 1], is the way);
    afterwards :func:`kr.geometry.relation_check.check_relation` accepts the against.

    Raises
    ------
    RefusedError
        When no motion of the family does it; the reason says what was tried; and for a
        curved contact, whose families are not searched (the least motion is tried instead).
    """
    if is_curved_against(moving.feature, fixed.feature):
        raise RefusedError(f"its own motion ({allowed.code}) is not searched for {surface_text(moving.feature)} "
                           f"against {surface_text(fixed.feature)}")
    _require(moving, "face", "the moving feature")
    _require(fixed, "face", "the fixed feature")
    code = allowed.code
    n = fixed.axis
    target = -n
    zero = np.zeros(3)
    if code == "FREE":
        return twist_from_transform(against_motion(moving, fixed, tol, overlap))
    if code not in ("RL", "HEL", "TL", "TLR", "TPR") or allowed.cv is None:
        raise RefusedError(f"it may do only {code}, which has no motion to search")
    a = np.asarray(allowed.cv, dtype=np.float64)
    a = a / float(np.linalg.norm(a))
    m = moving.axis
    if code == "TL":
        if angle_between(m, target) > tol.angular:
            raise RefusedError(f"sliding along {vector_text(a, tol.angular)} (TL) cannot turn its normal "
                               f"{vector_text(m, tol.angular)} to oppose {vector_text(n, tol.angular)}")
        xi = np.r_[zero, zero]
    else:
        centre = moving.origin if code == "TPR" or allowed.point is None else np.asarray(allowed.point, dtype=float)
        angle = _turn_about(a, m, target, tol)
        if angle is None:
            raise RefusedError(f"turning about {vector_text(a, tol.angular)} through {vector_text(centre, tol.linear)}"
                               f" ({code}) cannot turn its normal {vector_text(m, tol.angular)} to oppose "
                               f"{vector_text(n, tol.angular)}: they make different angles with the axis")
        xi = np.r_[angle * a, np.cross(centre, angle * a)]
    gap = _gap(xi, moving, fixed)
    along = float(np.dot(n, a))
    if code == "HEL":
        pitch = float(allowed.pitch or 0.0)
        start = float(np.dot(xi[:3], a))  # the angle lining the normals up, with its advance
        gap = _gap(_helix(a, centre, start, pitch), moving, fixed)
        if abs(along) <= tol.angular:
            k = 0.0
        elif float(np.linalg.norm(m - float(np.dot(m, a)) * a)) <= tol.angular:
            k = -gap / (pitch * along)  # any angle: the turn is the distance over the pitch
        else:
            k = float(round(-gap / (pitch * along)))  # whole turns keep the normal where the angle put it
        xi = _helix(a, centre, start + 2.0 * math.pi * k, pitch)
        gap = _gap(xi, moving, fixed)
        if abs(gap) > tol.linear:
            raise RefusedError(f"turning along its thread about {vector_text(a, tol.angular)} through "
                               f"{vector_text(centre, tol.linear)} (HEL, pitch {number_text(pitch)}) lines the faces "
                               f"up at {_deg(start, tol)} deg, but no whole number of turns closes the "
                               f"{number_text(abs(gap), tol.linear)} left to the plane of {fixed.feature.ref}")
    elif code in ("TL", "TLR"):
        if abs(along) <= tol.angular:
            if abs(gap) > tol.linear:
                raise RefusedError(f"sliding along {vector_text(a, tol.angular)} ({code}) stays parallel to the "
                                   f"plane of {fixed.feature.ref}, {number_text(abs(gap), tol.linear)} away")
        else:
            xi = xi + np.r_[zero, -gap / along * a]
    elif code == "TPR":
        across = n - along * a
        size = float(np.linalg.norm(across))
        if size <= tol.angular:
            if abs(gap) > tol.linear:
                raise RefusedError(f"moving in its plane (TPR, normal {vector_text(a, tol.angular)}) stays parallel "
                                   f"to the plane of {fixed.feature.ref}, {number_text(abs(gap), tol.linear)} away")
        else:
            xi = _planar(xi, -gap * across / size ** 2)
        placed = _moved(transform_from_twist(xi), moving)
        depth = 2.0 * tol.linear if overlap is None else float(overlap)
        try:
            slide = overlap_shift(placed, fixed, depth)
        except KRError as err:
            raise RefusedError(str(err)) from err
        line = np.cross(n, a)
        if float(np.linalg.norm(line)) > tol.angular:
            line = line / float(np.linalg.norm(line))
            slide = float(np.dot(slide, line)) * line
        xi = _planar(xi, slide)
    elif abs(gap) > tol.linear:  # RL
        raise RefusedError(f"turning {_deg(float(np.dot(xi[:3], a)), tol)} deg about {vector_text(a, tol.angular)} "
                           f"through {vector_text(centre, tol.linear)} (RL) turns its normal to oppose "
                           f"{vector_text(n, tol.angular)}, but leaves it {number_text(abs(gap), tol.linear)} "
                           f"from the plane of {fixed.feature.ref}")
    misses = check_relation("against", _moved(transform_from_twist(xi), moving), fixed, tol)
    if misses:
        raise RefusedError(f"moving within {code} puts it in the plane of {fixed.feature.ref}, but "
                           + "; ".join(misses))
    return xi


def _planar(xi: np.ndarray, shift: np.ndarray) -> np.ndarray:
    """The twist of ``exp(xi)`` followed by the translation ``shift`` (``xi`` at most half a turn)."""
    return twist_from_transform(_translation(shift) @ transform_from_twist(xi))


def _helix(a: np.ndarray, centre: np.ndarray, angle: float, pitch: float) -> np.ndarray:
    """The twist turning ``angle`` about ``a`` through ``centre`` and advancing ``angle / 2 pi * pitch`` along it."""
    w = angle * a
    return np.r_[w, np.cross(centre, w) + angle / (2.0 * math.pi) * pitch * a]


def insert_motion(shaft: PlacedFeature, hole: PlacedFeature, depth: float | None = None,
                  tol: Tolerance = DEFAULT, clearance: float | None = None, moving: str = "shaft") -> np.ndarray:
    """The minimal world motion putting ``shaft`` into ``hole`` to ``depth`` (paper Fig. 10, 11).

    Parameters
    ----------
    shaft, hole : PlacedFeature
        With ``moving="shaft"`` the shaft moves with its body and the hole stays; with
        ``moving="hole"`` the hole's body goes onto the shaft (a nut, a gear, a hub): it
        turns about the hole's mouth (a slot the least way onto its key) and slides
        along the shaft's axis, and the shaft stays.
    depth : float, optional
        From the hole's mouth to the shaft's tip, into the hole; default
        :func:`default_depth`. Any depth in
        :func:`kr.geometry.relation_check.depth_range` may be asked.
    tol : Tolerance
    clearance : float, optional
        The fit's clearance, as :func:`kr.geometry.relation_check.check_fit` takes it;
        the shaft goes in on the hole's axis whatever the clearance.
    moving : str
        ``"shaft"`` (the default) or ``"hole"``: whose body ``M`` moves.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        ``M`` with ``new body2world = M @ old body2world`` for the moving side's body;
        afterwards :func:`kr.geometry.relation_check.check_fit` accepts the pair.

    Raises
    ------
    RefusedError
        When the features are not a shaft and a hole, the profiles do not fit (within the
        clearance), or the depth is outside the range; its ``reasons`` are the checker's
        misses, naming the mismatch.
    ValueError
        For a ``moving`` other than ``"shaft"`` and ``"hole"``.
    """
    _require(shaft, "shaft", "the first feature")
    _require(hole, "hole", "the second feature")
    if depth is None:
        depth = default_depth(shaft, hole)
    if moving == "shaft":
        M = _push_in(_line_up(shaft, hole, tol, clearance), shaft, hole, float(depth))
        misses = check_fit(_moved(M, shaft), hole, tol, clearance)
    elif moving == "hole":
        M = _push_onto(_line_up_hole(shaft, hole, tol, clearance), shaft, hole, float(depth))
        misses = check_fit(shaft, _moved(M, hole), tol, clearance)
    else:
        raise ValueError(f"expected moving to be 'shaft' or 'hole', got {moving!r}")
    if misses:
        raise RefusedError(f"cannot insert {shaft.feature.ref} into {hole.feature.ref}: " + "; ".join(misses),
                           misses)
    return M


def relation_motion(kind: str, first: PlacedFeature, second: PlacedFeature,
                    tol: Tolerance = DEFAULT, overlap: float | None = None) -> np.ndarray:
    """The minimal motion of ``first``'s body that makes the relation hold, keeping what already does.

    For against it is :func:`against_motion` (``overlap`` passed on). For a fit (or
    thread) the tip keeps its depth when that is within
    :func:`kr.geometry.relation_check.depth_range`, else it goes to the nearest end of
    the range; profile sizes are not a matter of pose and are not
    reflected here (see :func:`kr.geometry.relation_check.check_fit`).

    Raises
    ------
    ValueError
        For a kind with no geometry (attached) or not known.
    RefusedError
        For features of the wrong kinds.
    """
    if kind == "against":
        return against_motion(first, second, tol, overlap)
    if kind in ("fit", "thread"):
        _require(first, "shaft", "the first feature")
        _require(second, "hole", "the second feature")
        turn = _line_up(first, second, tol)
        least, most = depth_range(first.feature, second.feature)
        depth = float(np.clip(insertion_depth(_moved(turn, first), second), least, most))
        return _push_in(turn, first, second, depth)
    raise ValueError(f"expected a relation kind among 'against', 'fit', 'thread', got {kind!r}")


def motion_measure(M: ArrayLike, about: ArrayLike | None = None) -> Measure:
    """(how far the point ``about`` moves, the rotation angle in [0, pi]) of a world motion.

    ``about`` defaults to the world origin, so the distance is then the length of the
    translation column.
    """
    m = np.asarray(M, dtype=np.float64)
    p = np.zeros(3) if about is None else np.asarray(about, dtype=np.float64)
    _, angle = axis_angle_from_matrix(m[:3, :3])
    return float(np.linalg.norm(m[:3, :3] @ p + m[:3, 3] - p)), float(angle)


def loop_error(rel_kind: str, first: PlacedFeature, second: PlacedFeature,
               tol: Tolerance = DEFAULT) -> Measure:
    """By how much the loop equation of a relation misses: (distance, angle).

    The distance is how far ``first``'s origin (face centre, shaft tip) must move, the
    angle how far its body must turn, in the minimal motion of :func:`relation_motion`
    asking for the least overlap the checker accepts (``tol.linear``). So when
    :func:`kr.geometry.relation_check.check_relation` accepts the relation both are within the
    tolerance (the angle up to a factor sqrt(2) when a key is both tilted and turned by
    the tolerance); after :func:`relation_motion` they are zero to rounding.
    """
    return motion_measure(relation_motion(rel_kind, first, second, tol, overlap=tol.linear), first.origin)


def is_smaller(a: Measure, b: Measure, tol: Tolerance = DEFAULT) -> bool:
    """Is measure ``a`` below ``b`` by more than the tolerance, in the order of measures?

    Measures (distance, angle) are ordered lexicographically, angle first, then
    distance: a total order on the pairs, chosen because a rotation cannot be traded
    for a translation (no length scale converts one into the other) and the angle does
    not depend on the point the distance is measured at. With the tolerance: ``a`` is
    smaller when its angle is less by more than ``tol.angular``, or the angles are within
    ``tol.angular`` and its distance is less by more than ``tol.linear``.
    """
    if a[1] < b[1] - tol.angular:
        return True
    return abs(a[1] - b[1]) <= tol.angular and a[0] < b[0] - tol.linear


def is_progress(previous: Measure, current: Measure, tol: Tolerance = DEFAULT) -> bool:
    """Did an iteration step help: is the motion still needed smaller than the one before? (Fig. 15, 16)

    When it is not (equal within tolerance or larger), the relation cannot be
    established under the existing relations, as when a body attached to the fixed one
    is moved against it (Fig. 15). Callers should still cap the number of steps.
    """
    return is_smaller(current, previous, tol)
