"""The ``joint`` relation's own data (docs/format.md, "Joints"): its kind, frame, limits and value, read and checked.

- :data:`JOINT_KINDS` -- the kinds: revolute, prismatic, cylindrical, planar, spherical,
  screw, fixed; :data:`AXIS_KINDS`, :data:`TURN_KINDS`, :data:`SLIDE_KINDS` -- which take
  an axis, which turn and which slide (so take limits and a value of that sort).
- :class:`Joint` -- one joint: kind, origin and axis in the first body's frame, pitch
  (screw), limits (radians for a turn, file units for a slide) and the value now.
- :func:`joint_limit_text` -- a value, a limit, as a message writes them.

A screw's value and limits are its turn; its slide is ``pitch * turn / 360 deg`` and not
stated. The value is where the joint is in the file's poses: the drivers add to it the
second body's motion relative to the first, so a saved file keeps where the joint is.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from kr.geometry.formatting import number_text
from kr.model.values import ValueEq

__all__ = ["JOINT_KINDS", "AXIS_KINDS", "TURN_KINDS", "SLIDE_KINDS", "JOINT_KEYS", "Joint", "joint_limit_text",
           "TURN", "SLIDE", "joint_name_problem", "mended_joint_name", "JOINT_NAME_LENGTH"]

JOINT_KINDS = ("revolute", "prismatic", "cylindrical", "planar", "spherical", "screw", "fixed")
#: Kinds that need an axis (for planar: the plane's normal); spherical and fixed refuse one.
AXIS_KINDS = frozenset({"revolute", "prismatic", "cylindrical", "planar", "screw"})
#: Kinds whose value (and limits) is a turn, in degrees in the file.
TURN_KINDS = frozenset({"revolute", "cylindrical", "screw"})
#: Kinds whose value (and limits) is a slide, in the file's length unit.
SLIDE_KINDS = frozenset({"prismatic", "cylindrical"})
#: The keys a ``joint:`` mapping may hold.
JOINT_KEYS = ("kind", "name", "bodies", "origin", "axis", "pitch", "limits", "value")
#: The two components of a joint's value: its turn and its slide.
TURN, SLIDE = "turn", "slide"


@dataclass(frozen=True, eq=False)
class Joint(ValueEq):
    """A joint's own data; the bodies are the :class:`~kr.model.assembly.Relation`'s ``first`` and ``second``.

    ``origin`` and ``axis`` (unit; None for spherical and fixed) are in the first body's
    frame; ``pitch`` the screw's travel per turn. ``turn_limits`` (radians) and
    ``slide_limits`` (length) are ``(lower, upper)`` or None (no limit); ``turn`` and
    ``slide`` the value, where the joint is in the poses (a screw's slide follows its
    turn and is left 0); ``name`` its own name, if the file gives one (a URDF joint's,
    kept through ``kr import`` and ``kr export``).
    """

    kind: str
    origin: tuple[float, float, float] = (0.0, 0.0, 0.0)
    axis: tuple[float, float, float] | None = None
    pitch: float | None = None
    turn_limits: tuple[float, float] | None = None
    slide_limits: tuple[float, float] | None = None
    turn: float = 0.0
    slide: float = 0.0
    name: str | None = None

    @property
    def turns(self) -> bool:
        """Is a turn part of its value (revolute, cylindrical, screw)?"""
        return self.kind in TURN_KINDS

    @property
    def slides(self) -> bool:
        """Is a slide part of its value (prismatic, cylindrical)?"""
        return self.kind in SLIDE_KINDS

    def with_value(self, turn: float, slide: float) -> Joint:
        """The same joint at another value."""
        return Joint(self.kind, self.origin, self.axis, self.pitch, self.turn_limits, self.slide_limits, turn,
                     slide, self.name)


#: Characters a joint's name may not hold: control characters and line breaks (a YAML scalar would not keep them).
CONTROL = re.compile(r"[\x00-\x1f\x7f\x85\u2028\u2029]")
#: The longest joint name, in characters (as an object's).
JOINT_NAME_LENGTH = 128


def joint_name_problem(name: str) -> str | None:
    """What is wrong with ``name`` as a joint's name (empty, a control character, too long), or None."""
    if not name:
        return "expected the joint's name to be text of at least one character, got an empty one"
    if CONTROL.search(name):
        return f"expected the joint's name to be text without control characters, got {name!r}"
    if len(name) > JOINT_NAME_LENGTH:
        return f"expected the joint's name of at most {JOINT_NAME_LENGTH} characters, got {len(name)}"
    return None


def mended_joint_name(name: str) -> str | None:
    """``name`` made a joint's name (control characters as ``_``, cut to the length), or None for an empty one."""
    mended = CONTROL.sub("_", name)[:JOINT_NAME_LENGTH]
    return mended or None


def joint_limit_text(component: str, amount: float) -> str:
    """``90 deg`` for a turn (``amount`` in radians), ``25`` for a slide."""
    if component == TURN:
        return f"{number_text(math.degrees(amount))} deg"
    return number_text(amount)
