"""Reading a ``joint:`` relation's own keys (kind, name, origin, axis, pitch, limits, value), each problem at its place.

- :func:`read_joint` -- the :class:`~kr.model.joints.Joint` of a ``joint:`` mapping (its
  ``bodies`` are the relation reader's, :mod:`kr.model.relations`): a known kind, an
  axis (not zero, normalised) where the kind needs one and none where it takes none, a
  screw's positive pitch, limits ``[lower, upper]`` with lower <= upper only on a kind
  that turns or slides (degrees for a turn), and a value within them.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from kr.geometry.transforms import unit_direction
from kr.model.joints import (
    AXIS_KINDS,
    JOINT_KINDS,
    SLIDE,
    SLIDE_KINDS,
    TURN,
    TURN_KINDS,
    Joint,
    joint_limit_text,
    joint_name_problem,
)
from kr.model.numbers import COORDINATE, DIRECTION, LENGTH, ROTATION
from kr.model.readers import Reader, got
from marked_yaml.reader import mark_of

__all__ = ["read_joint"]



def read_joint(reader: Reader, spec: dict[str, Any], mark: Any) -> Joint | None:
    """The joint of a ``joint:`` mapping (its ``bodies`` aside), or None with each problem recorded at its place."""
    kind = spec.get("kind")
    if kind not in JOINT_KINDS:
        reader.problem(mark_of(spec, "kind") or mark,
                       f"expected a joint kind among {', '.join(JOINT_KINDS)}, got {got(kind)}")
        return None
    ok = True
    origin = (0.0, 0.0, 0.0)
    if "origin" in spec:
        at = reader.vector(spec["origin"], mark_of(spec, "origin"), "the joint's origin", COORDINATE)
        if at is None:
            ok = False
        else:
            origin = _vec(at)
    axis = None
    if kind in AXIS_KINDS:
        if "axis" not in spec:
            what = "normal of the plane" if kind == "planar" else "axis"
            reader.problem(mark, f"missing key 'axis' in a {kind} joint (its {what})")
            ok = False
        else:
            axis = _axis(reader, spec)
            ok = ok and axis is not None
    elif "axis" in spec:
        reader.problem(mark_of(spec, "axis", of_key=True), f"a {kind} joint takes no axis")
        ok = False
    pitch = None
    if kind == "screw":
        if "pitch" not in spec:
            reader.problem(mark, "missing key 'pitch' in a screw joint (its travel per turn)")
            ok = False
        else:
            pitch = reader.number(spec["pitch"], mark_of(spec, "pitch"), "the screw joint's pitch", LENGTH)
            ok = ok and pitch is not None
    elif "pitch" in spec:
        reader.problem(mark_of(spec, "pitch", of_key=True), f"only a screw joint takes a pitch, got a {kind} joint")
        ok = False
    limits = _limits(reader, spec, kind)
    value = _value(reader, spec, kind)
    name = _name(reader, spec) if "name" in spec else None
    if not ok or limits is None or value is None or (name is None and "name" in spec):
        return None
    turn_limits, slide_limits = limits
    turn, slide = value
    joint = Joint(kind, origin, axis, pitch, turn_limits, slide_limits, turn, slide, name)
    # Within the tolerance of a limit is at it, as the drivers take it (kr.kb.joints.limit_misses): a value
    # saved a rounding past its limit loads again.
    for component, bounds, now, within in ((TURN, turn_limits, turn, reader.tol.angular),
                                           (SLIDE, slide_limits, slide, reader.tol.linear)):
        if bounds is not None and not bounds[0] - within <= now <= bounds[1] + within:
            reader.problem(mark_of(spec, "value") or mark,
                           f"the {kind} joint's value {joint_limit_text(component, now)} is outside its limits "
                           f"[{joint_limit_text(component, bounds[0])}, {joint_limit_text(component, bounds[1])}]")
            return None
    return joint


def _name(reader: Reader, spec: dict[str, Any]) -> str | None:
    """A joint's own name: text (a whole number taken as text) that :func:`~kr.model.joints.joint_name_problem`
    passes (a URDF joint's name is kept as URDF wrote it, so any other character may be in it)."""
    value, mark = spec["name"], mark_of(spec, "name")
    if isinstance(value, int) and not isinstance(value, bool) and value.bit_length() < 512:
        value = str(value)
    if not isinstance(value, str):
        reader.problem(mark, f"expected the joint's name to be text, got {got(value)}")
        return None
    problem = joint_name_problem(value)
    if problem is not None:
        reader.problem(mark, problem)
        return None
    return value


def _vec(a: np.ndarray) -> tuple[float, float, float]:
    return (float(a[0]), float(a[1]), float(a[2]))


def _axis(reader: Reader, spec: dict[str, Any]) -> tuple[float, float, float] | None:
    at = mark_of(spec, "axis")
    a = reader.vector(spec["axis"], at, "the joint's axis", DIRECTION)
    if a is None:
        return None
    try:
        return _vec(unit_direction(a, reader.tol))
    except ValueError as err:
        reader.problem(at, f"the joint's axis: {err}")
        return None


_Bounds = tuple[float, float] | None


def _limits(reader: Reader, spec: dict[str, Any], kind: str) -> tuple[_Bounds, _Bounds] | None:
    """(turn limits in radians, slide limits), each None when not given; None after a problem."""
    if "limits" not in spec:
        return None, None
    value, at = spec["limits"], mark_of(spec, "limits")
    if kind not in TURN_KINDS | SLIDE_KINDS:
        reader.problem(mark_of(spec, "limits", of_key=True), f"a {kind} joint takes no limits")
        return None
    if kind == "cylindrical":
        return _cylindrical(reader, value, at, "the cylindrical joint's limits", None,
                            lambda c, v, m: _bounds(reader, v, m, f"the {c} limits", c))
    component = TURN if kind in TURN_KINDS else SLIDE
    bounds = _bounds(reader, value, at, f"the {kind} joint's limits", component)
    if bounds is None:
        return None
    return (bounds, None) if component == TURN else (None, bounds)


def _cylindrical(reader: Reader, value: Any, at: Any, what: str, absent: Any,
                 read: Callable[[str, Any, Any], Any]) -> tuple[Any, Any] | None:
    """A cylindrical joint's ``{turn, slide}`` mapping (its limits or its value): each part given read by
    ``read(component, value, mark)``, ``absent`` for one not given; None after a problem (each part read)."""
    parts = reader.mapping(value, at, what, (TURN, SLIDE))
    if parts is None:
        return None
    out = {c: read(c, parts[c], mark_of(parts, c)) if c in parts else absent for c in (TURN, SLIDE)}
    if any(c in parts and out[c] is None for c in (TURN, SLIDE)) or any(k not in (TURN, SLIDE) for k in parts):
        return None
    return out[TURN], out[SLIDE]


def _bounds(reader: Reader, value: Any, mark: Any, what: str, component: str) -> tuple[float, float] | None:
    """``[lower, upper]`` with lower <= upper: degrees made radians for a turn, lengths for a slide."""
    unit = " (degrees)" if component == TURN else ""
    if not isinstance(value, list) or len(value) != 2:
        reader.problem(mark, f"expected {what}{unit} as [lower, upper], got {got(value)}")
        return None
    allowed = ROTATION if component == TURN else COORDINATE
    lo, hi = (reader.number(v, mark_of(value, i), f"{what}[{i}]", allowed) for i, v in enumerate(value))
    if lo is None or hi is None:
        return None
    if lo > hi:
        reader.problem(mark, f"expected {what} as [lower, upper] with lower <= upper, got [{got(value[0])}, "
                             f"{got(value[1])}]")
        return None
    return (math.radians(lo), math.radians(hi)) if component == TURN else (lo, hi)


def _value(reader: Reader, spec: dict[str, Any], kind: str) -> tuple[float, float] | None:
    """(turn in radians, slide) where the joint is; (0, 0) when not given; None after a problem."""
    if "value" not in spec:
        return 0.0, 0.0
    value, at = spec["value"], mark_of(spec, "value")
    if kind not in TURN_KINDS | SLIDE_KINDS:
        reader.problem(mark_of(spec, "value", of_key=True), f"a {kind} joint takes no value")
        return None
    if kind == "cylindrical":
        def component(c: str, v: Any, m: Any) -> float | None:
            if c == SLIDE:
                return reader.number(v, m, "the slide", COORDINATE)
            degrees = reader.number(v, m, "the turn (degrees)", ROTATION)
            return None if degrees is None else math.radians(degrees)
        return _cylindrical(reader, value, at, "the cylindrical joint's value", 0.0, component)
    if kind in TURN_KINDS:
        turn = reader.number(value, at, f"the {kind} joint's value (degrees)", ROTATION)
        return None if turn is None else (math.radians(turn), 0.0)
    slide = reader.number(value, at, f"the {kind} joint's value", COORDINATE)
    return None if slide is None else (0.0, slide)
