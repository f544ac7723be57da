"""Joint relation frames: their slots, the constraints they map to, where each joint is, and its limits.

A joint relation frame (generic ``joint``, one kind of it per joint kind:
``revolute-joint``, ...) holds the joint's kind, origin and axis (in the first body's
frame), pitch, limits and value (``turn`` in radians, ``slide``), and ``zero``: the
second body's pose relative to the first at value 0. So the relation holds when that
relative pose is the joint's motion by its value from ``zero``, and its value is within
its limits.

- :data:`JOINT_CODES` -- the code each kind puts on both bodies (relative to each
  other): revolute RL, prismatic TL, cylindrical TLR, planar TPR, spherical RP, screw
  HEL, fixed FIX.
- :func:`joint_slots` -- the slots of a joint's frame, from the model's joint and the
  bodies' poses now.
- :func:`joint_of` -- a joint frame's :class:`~kr.model.joints.Joint` (its value now).
- :func:`joint_constraint_slots` -- the constraint frame's slots on one of the two
  bodies, in that body's own coordinates.
- :func:`joint_misses` -- by how much a joint misses now: the relative pose off its
  motion, the value past a limit (naming the joint and the limit).
- :func:`advance_joints` -- the drivers' bookkeeping: a set moved along a path (a
  twist, every turn) turns and slides the joints between it and the bodies that stay.
- :func:`joint_rates` -- how fast a joint's turn and slide change along a world twist
  of a moving set (:mod:`kr.motion.ranges` reads the limits from it).
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np
from numpy.typing import ArrayLike

from frames import Network
from kr.geometry.tolerance import Tolerance
from kr.geometry.transforms import invert_transform, matrix_from_axis_angle
from kr.model.assembly import Relation
from kr.model.joints import SLIDE, TURN, Joint, joint_limit_text

__all__ = ["JOINT_CODES", "JOINT_FRAMES", "joint_slots", "joint_of", "joint_constraint_slots", "joint_misses",
           "advance_joints", "joint_rates", "joint_motion", "relative_pose", "joint_text"]

#: The constraint code each joint kind puts on each of its bodies.
JOINT_CODES = {"revolute": "RL", "prismatic": "TL", "cylindrical": "TLR", "planar": "TPR", "spherical": "RP",
               "screw": "HEL", "fixed": "FIX"}
#: The generic frame of each joint kind.
JOINT_FRAMES = {kind: f"{kind}-joint" for kind in JOINT_CODES}

Matrix = tuple[tuple[float, ...], ...]


def _matrix_value(m: np.ndarray) -> Matrix:
    return tuple(tuple(float(x) for x in row) for row in np.asarray(m, dtype=np.float64))


def _pose(net: Network, body: str) -> np.ndarray:
    return np.array(net.get1(body, "pose"), dtype=np.float64)


def relative_pose(net: Network, first: str, second: str) -> np.ndarray:
    """The second body's pose in the first's frame, now."""
    return invert_transform(_pose(net, first)) @ _pose(net, second)


def joint_motion(joint: Joint, turn: float, slide: float) -> np.ndarray:
    """The motion (in the first body's frame) that takes the second body from value 0 to ``(turn, slide)``:
    a turn about the axis through the origin, then a slide along it (a screw's slide follows its turn)."""
    M = np.eye(4)
    if joint.axis is None:
        return M
    a = np.asarray(joint.axis, dtype=np.float64)
    o = np.asarray(joint.origin, dtype=np.float64)
    if joint.kind == "screw" and joint.pitch is not None:
        slide = joint.pitch * turn / (2.0 * math.pi)
    if joint.turns:
        R = matrix_from_axis_angle(a, turn)
        M[:3, :3] = R
        M[:3, 3] = o - R @ o
    if joint.slides or joint.kind == "screw":
        M[:3, 3] += slide * a
    return M


def joint_slots(net: Network, relation: Relation) -> dict[str, dict[str, object]]:
    """The joint's own slots on its relation frame, its ``zero`` from the two bodies' poses now."""
    joint = relation.joint
    if joint is None:
        raise ValueError(f"expected a joint relation with its joint, got {relation}")
    rest = relative_pose(net, relation.first, relation.second)
    zero = invert_transform(joint_motion(joint, joint.turn, joint.slide)) @ rest
    slots: dict[str, dict[str, object]] = {
        "joint_kind": {"value": [joint.kind]}, "origin": {"value": [joint.origin]},
        "turn": {"value": [joint.turn]}, "slide": {"value": [joint.slide]}, "zero": {"value": [_matrix_value(zero)]},
    }
    for name, value in (("axis", joint.axis), ("pitch", joint.pitch), ("turn_limits", joint.turn_limits),
                        ("slide_limits", joint.slide_limits), ("name", joint.name)):
        if value is not None:
            slots[name] = {"value": [value]}
    return slots


def joint_of(net: Network, rel: str) -> Joint:
    """The joint frame ``rel`` as a :class:`~kr.model.joints.Joint`, at its value now."""
    get = net.get1
    axis = get(rel, "axis", None)
    turn_limits, slide_limits = get(rel, "turn_limits", None), get(rel, "slide_limits", None)
    return Joint(str(get(rel, "joint_kind")), tuple(get(rel, "origin")), None if axis is None else tuple(axis),
                 get(rel, "pitch", None), None if turn_limits is None else tuple(turn_limits),
                 None if slide_limits is None else tuple(slide_limits), float(get(rel, "turn")),
                 float(get(rel, "slide")), get(rel, "name", None))


def joint_text(net: Network, rel: str) -> str:
    """``revolute joint FRAME DOOR``."""
    return f"{net.get1(rel, 'joint_kind')} joint {net.get1(rel, 'first')} {net.get1(rel, 'second')}"


def joint_constraint_slots(net: Network, rel: str, body: str) -> dict[str, dict[str, object]]:
    """``cv``, ``point`` and ``pitch`` of the joint's constraint on ``body`` (either of its two), in ``body``'s
    own coordinates: the axis and origin as the first body holds them, carried to the second through their
    relative pose (the joint's motion keeps both on the axis)."""
    joint = joint_of(net, rel)
    code = JOINT_CODES[joint.kind]
    to_body = np.eye(4)
    if body != net.get1(rel, "first"):
        to_body = invert_transform(relative_pose(net, str(net.get1(rel, "first")), body))
    slots: dict[str, dict[str, object]] = {}
    if joint.axis is not None:
        cv = to_body[:3, :3] @ np.asarray(joint.axis, dtype=np.float64)
        slots["cv"] = {"value": [tuple(float(x) for x in cv)]}
    if code in ("RL", "TLR", "HEL", "RP"):
        point = to_body[:3, :3] @ np.asarray(joint.origin, dtype=np.float64) + to_body[:3, 3]
        slots["point"] = {"value": [tuple(float(x) for x in point)]}
    if joint.pitch is not None:
        slots["pitch"] = {"value": [joint.pitch]}
    return slots


def joint_misses(net: Network, rel: str, tol: Tolerance) -> list[str]:
    """By how much the joint frame ``rel`` misses now ([] when it holds): the relative pose off the joint's
    motion by its value, or the value past a limit."""
    joint = joint_of(net, rel)
    now = relative_pose(net, str(net.get1(rel, "first")), str(net.get1(rel, "second")))
    zero = np.array(net.get1(rel, "zero"), dtype=np.float64)
    out = _pose_misses(joint, now, zero, tol)
    return out + limit_misses(joint, tol)


def limit_misses(joint: Joint, tol: Tolerance) -> list[str]:
    """The value's components past a limit (by more than the tolerance), each with the limit it passes."""
    out = []
    for component, bounds, at, within in ((TURN, joint.turn_limits, joint.turn, tol.angular),
                                          (SLIDE, joint.slide_limits, joint.slide, tol.linear)):
        if bounds is None:
            continue
        lo, hi = bounds
        which = "upper" if at > hi + within else "lower" if at < lo - within else None
        if which is not None:
            limit = hi if which == "upper" else lo
            what = "its turn" if joint.kind == "cylindrical" and component == TURN else \
                "its slide" if joint.kind == "cylindrical" else "it"
            out.append(f"{what} would be at {joint_limit_text(component, at)}, past its {which} limit "
                       f"{joint_limit_text(component, limit)}")
    return out


def _pose_misses(joint: Joint, now: np.ndarray, zero: np.ndarray, tol: Tolerance) -> list[str]:
    """How far the relative pose ``now`` is from what the joint allows from ``zero``."""
    if joint.kind in ("planar", "spherical"):
        E = now @ invert_transform(zero)  # the motion since value 0, in the first body's frame
        if joint.kind == "planar" and joint.axis is not None:
            n = np.asarray(joint.axis, dtype=np.float64)
            tilt = float(np.linalg.norm(E[:3, :3] @ n - n))
            lift = abs(float(E[:3, 3] @ n + (E[:3, :3] @ np.asarray(joint.origin) - np.asarray(joint.origin)) @ n))
            out = []
            if tilt > tol.angular:
                out.append(f"the second body is tilted {math.degrees(tilt):.6g} deg off the plane")
            if lift > tol.linear:
                out.append(f"the second body is {lift:.6g} off the plane")
            return out
        o = np.asarray(joint.origin, dtype=np.float64)
        off = float(np.linalg.norm(E[:3, :3] @ o + E[:3, 3] - o))
        return [f"the second body's centre of turning is {off:.6g} off the joint's origin"] if off > tol.linear else []
    expected = joint_motion(joint, joint.turn, joint.slide) @ zero
    turn = float(np.max(np.abs(now[:3, :3] - expected[:3, :3])))
    shift = float(np.linalg.norm(now[:3, 3] - expected[:3, 3]))
    out = []
    if turn > tol.angular:
        out.append(f"the second body is turned {math.degrees(turn):.6g} deg from where its value puts it")
    if shift > tol.linear:
        out.append(f"the second body is {shift:.6g} from where its value puts it")
    return out


def joint_rates(net: Network, rel: str, members: Iterable[str], xi: ArrayLike) -> tuple[float, float]:
    """How much the joint's turn (radians) and slide change when ``members`` move along the world twist ``xi``
    (per unit of it): none when both bodies or neither move; a screw's slide follows its turn (0 here)."""
    inside = set(members)
    first, second = str(net.get1(rel, "first")), str(net.get1(rel, "second"))
    if (first in inside) == (second in inside):
        return 0.0, 0.0
    axis = net.get1(rel, "axis", None)
    kind = str(net.get1(rel, "joint_kind"))
    if axis is None or kind == "planar":
        return 0.0, 0.0
    a = _pose(net, first)[:3, :3] @ np.asarray(axis, dtype=np.float64)
    sign = 1.0 if second in inside else -1.0
    x = np.asarray(xi, dtype=np.float64)
    turn = sign * float(a @ x[:3]) if kind in ("revolute", "cylindrical", "screw") else 0.0
    slide = sign * float(a @ x[3:]) if kind in ("prismatic", "cylindrical") else 0.0
    return turn, slide


def advance_joints(net: Network, joints: Iterable[str], members: Iterable[str], xi: ArrayLike) -> None:
    """Turn and slide each of ``joints`` by ``members``' path ``xi`` (a world twist, every turn kept), before
    the set moves along it (the axis is read from the first body's pose)."""
    inside = frozenset(members)
    for rel in joints:
        turn, slide = joint_rates(net, rel, inside, xi)
        if turn:
            net.set(rel, "turn", [float(net.get1(rel, "turn")) + turn])
        if slide:
            net.set(rel, "slide", [float(net.get1(rel, "slide")) + slide])
