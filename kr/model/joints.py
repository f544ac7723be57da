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
from dataclasses import dataclass

from kr.geometry.formatting import number_text
from kr.model.values import ValueEq

__all__ = ["JOINT_KINDS", "AXIS_KINDS", "TURN_KINDS", "SLIDE_KINDS", "JOINT_KEYS", "Joint", "joint_limit_text",
           "TURN", "SLIDE"]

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


def joint_limit_text(component: str, amount: float) -> str:
    """``90 deg`` for a turn (``amount`` in radians), ``25`` for a slide."""
    if component == TURN:
        return f"{number_text(math.degrees(amount))} deg"
    return number_text(amount)
