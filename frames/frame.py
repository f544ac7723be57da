"""A frame: a named set of slots, each slot holding values and facets.

- :class:`Frame` -- the record the network keeps per frame: ``values`` (slot to its own
  values: a tuple, or a :class:`~frames.valueset.ValueSet` once it holds many),
  ``facets`` (slot to {facet: datum}) and ``instances`` (the ``instance`` slot, the
  inverse of ``ako``); mutated only by the network, which logs every change for
  rollback. Most frames never get a facet or an instance, so both start as one shared
  empty read-only mapping and become dicts of their own at the first write
  (:meth:`Frame.facets_to_write`, :meth:`Frame.instances_to_write`): two empty dicts a
  frame are 13 MB at 100,000 bodies.
- :data:`SlotValues` -- the type of a slot's own values as the frame keeps them.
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

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, TypeAlias

from frames.valueset import ValueSet

__all__ = [
    "Frame",
    "SlotValues",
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

SlotValues: TypeAlias = tuple[Any, ...] | ValueSet

_NOTHING: Mapping[str, Any] = MappingProxyType({})


class Frame:
    """A frame's own contents; ``generic`` frames may be the target of ``ako``."""

    __slots__ = ("name", "generic", "values", "facets", "instances")

    def __init__(self, name: str, generic: bool) -> None:
        self.name = name
        self.generic = generic
        self.values: dict[str, SlotValues] = {}
        self.facets: Mapping[str, dict[str, Any]] = _NOTHING
        # The INSTANCE slot: an ordered set, because a kind may have 10^5 instances.
        self.instances: Mapping[str, None] = _NOTHING

    def facets_to_write(self) -> dict[str, dict[str, Any]]:
        """The frame's facets as a dict of its own, to change."""
        if type(self.facets) is not dict:
            self.facets = {}
        return self.facets

    def instances_to_write(self) -> dict[str, None]:
        """The frame's instances as a dict of its own, to change."""
        if type(self.instances) is not dict:
            self.instances = {}
        return self.instances

    @property
    def kinds(self) -> tuple[str, ...]:
        """The frame's ``ako`` values: always a tuple (the network's caches are keyed by it)."""
        return self.values.get(AKO, ())  # type: ignore[return-value]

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
