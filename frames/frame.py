"""A frame: a named set of slots, each slot holding values and facets.

- :class:`Frame` -- the record the network keeps per frame: ``values`` (slot to tuple of
  values), ``facets`` (slot to {facet: datum}) and ``instances`` (the ``instance``
  slot, the inverse of ``ako``); mutated only by the network, which logs every change
  for rollback.
- :data:`FACETS` -- the facets a slot may hold besides ``value``:

  ============== ======================= ============================================
  facet          datum                   meaning
  ============== ======================= ============================================
  ``default``    one value               ``get`` returns ``(default,)`` when no value
  ``if_needed``  a demon name            computes values on a ``get`` (FRL ``fneed``)
  ``cache``      bool                    store what ``if_needed`` computed as own values
  ``if_added``   tuple of demon names    fired after a value is really added
  ``if_removed`` tuple of demon names    fired after a value is really removed
  ``require``    tuple of demon names    predicates every put must pass
  ``type``       ``"frame"``             values are frame names: graph edges
  ``block``      bool                    inheritance of the slot stops at this frame
  ============== ======================= ============================================

- :data:`LIST_FACETS` -- the facets that hold several demon names (``put_facet`` adds).
- :data:`AKO`, :data:`INSTANCE` -- the inheritance slot and its automatic inverse.
- :class:`Source` -- where ``get`` finds a slot's values: ``own``, ``inherited``,
  ``default``, ``if_needed`` or ``none``, and from which frame.
- :class:`SlotInfo` -- a slot as seen from a frame through inheritance.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

__all__ = [
    "Frame",
    "FACETS",
    "LIST_FACETS",
    "AKO",
    "INSTANCE",
    "FRAME_TYPE",
    "Source",
    "SOURCE_KINDS",
    "SlotInfo",
]

AKO = "ako"
INSTANCE = "instance"
FRAME_TYPE = "frame"
FACETS = ("default", "if_needed", "cache", "if_added", "if_removed", "require", "type", "block")
LIST_FACETS = ("if_added", "if_removed", "require")
SOURCE_KINDS = ("own", "inherited", "default", "if_needed", "none")


class Frame:
    """A frame's own contents; ``generic`` frames may be the target of ``ako``."""

    __slots__ = ("name", "generic", "values", "facets", "instances")

    def __init__(self, name: str, generic: bool) -> None:
        self.name = name
        self.generic = generic
        self.values: dict[str, tuple] = {}
        self.facets: dict[str, dict[str, Any]] = {}
        # The INSTANCE slot: an ordered set, because a kind may have 10^5 instances.
        self.instances: dict[str, None] = {}

    def __repr__(self) -> str:
        kind = "generic" if self.generic else "instance"
        return f"<Frame {kind} {self.name!r}>"


@dataclass(frozen=True, slots=True)
class Source:
    """Where a slot's values come from: ``kind`` (see :data:`SOURCE_KINDS`) and ``frame``.

    ``frame`` is the frame that holds the value, default or demon; ``None`` for ``none``.
    """

    kind: str
    frame: str | None


@dataclass(frozen=True, slots=True)
class SlotInfo:
    """A slot through inheritance: the first source in Z order and every demon that applies.

    ``found`` is ``None`` or ``(kind, frame, datum)``: the values (``inherited``), the
    default value (``default``) or ``(demon name, cache)`` (``if_needed``).
    """

    known: bool = False
    found: tuple[str, str, Any] | None = None
    type: str | None = None
    if_added: tuple[str, ...] = ()
    if_removed: tuple[str, ...] = ()
    require: tuple[str, ...] = ()
    blocked: bool = False
