"""Read-only questions to a network, mixed into :class:`~frames.network.Network`.

- :meth:`Queries.is_generic`, :meth:`Queries.own_slots`, :meth:`Queries.slots`,
  :meth:`Queries.own_facets` -- what a frame holds.
- :meth:`Queries.linearisation`, :meth:`Queries.isa`, :meth:`Queries.frames_of_kind`,
  :meth:`Queries.instances_of` -- kinds, through ``ako`` transitively.
- :meth:`Queries.frames_where`, :meth:`Queries.neighbours` -- frames by slot value,
  frames linked by frame-valued slots.
- :meth:`Queries.source` -- where ``get`` would find a slot's values (without firing
  any ``if_needed`` demon).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from frames.errors import UnknownSlotError
from frames.frame import AKO, INSTANCE, Frame, SlotInfo, SlotValues, Source
from frames.values import ANY, plain
from frames.valueset import holds

if TYPE_CHECKING:
    import networkx as nx

__all__ = ["Queries"]


class Queries:
    """The read-only half of a :class:`~frames.network.Network`."""

    # What the network holds and how it looks a frame up; Network defines them.
    _frames: dict[str, Frame]
    _values: dict[str, dict[str, SlotValues]]
    _graph: nx.MultiDiGraph

    if TYPE_CHECKING:  # defined by Network; declared here for the type checker only
        def _frame(self, name: str) -> Frame: ...

        def _info(self, f: Frame, slot: str) -> SlotInfo: ...

        def _tail_of(self, name: str, parents: tuple[str, ...]) -> tuple[Frame, ...]: ...

    def is_generic(self, frame: str) -> bool:
        """Is ``frame`` a generic frame (a kind) rather than an instance?"""
        return self._frame(frame).generic

    def own_slots(self, frame: str) -> tuple[str, ...]:
        """Names of the slots the frame itself holds (values or facets), ``instance`` too."""
        f = self._frame(frame)
        names = dict.fromkeys(f.values)
        names.update(dict.fromkeys(f.facets))
        if f.instances:
            names[INSTANCE] = None
        return tuple(names)

    def slots(self, frame: str) -> tuple[str, ...]:
        """Own slot names, then those of its kinds in linearisation order (no ``ako``/``instance`` of kinds)."""
        names = dict.fromkeys(self.own_slots(frame))
        for kind in self.linearisation(frame)[1:]:
            k = self._frames[kind]
            for slot in (*k.values, *k.facets):
                if slot not in (AKO, INSTANCE):
                    names[slot] = None
        return tuple(names)

    def own_facets(self, frame: str, slot: str) -> dict[str, Any]:
        """A copy of the facets the frame itself gives the slot (``value`` not included)."""
        return dict(self._frame(frame).facets.get(slot, {}))

    def linearisation(self, frame: str) -> tuple[str, ...]:
        """The frame and its kinds in inheritance (C3) order, the frame first."""
        f = self._frame(frame)
        parents = f.kinds
        if not parents:
            return (frame,)
        return (frame, *(k.name for k in self._tail_of(frame, parents)))

    def isa(self, frame: str, kind: str) -> bool:
        """Is ``frame`` the frame ``kind`` or, through ``ako`` links, a kind of it?"""
        self._frame(kind)
        f = self._frame(frame)
        if frame == kind:
            return True
        parents = f.kinds
        return bool(parents) and any(k.name == kind for k in self._tail_of(frame, parents))

    def frames_of_kind(self, kind: str) -> tuple[str, ...]:
        """Every frame below ``kind`` through ``ako`` (generic and instance), breadth first."""
        seen: dict[str, None] = {}
        todo = [self._frame(kind)]
        frames = self._frames
        while todo:
            nxt = []
            for f in todo:
                for child in f.instances:
                    if child not in seen:
                        seen[child] = None
                        nxt.append(frames[child])
            todo = nxt
        return tuple(seen)

    def instances_of(self, kind: str) -> tuple[str, ...]:
        """The instance frames (not generic ones) below ``kind``, breadth first."""
        frames = self._frames
        return tuple(name for name in self.frames_of_kind(kind) if not frames[name].generic)

    def frames_where(self, slot: str, value: Any = ANY) -> tuple[str, ...]:
        """Frames whose own slot holds ``value`` (or any value: :data:`~frames.values.ANY`)."""
        if value is ANY:
            return tuple(name for name, values in self._values.items() if values.get(slot))
        v = plain(value, f"frames_where({slot!r})")
        return tuple(name for name, values in self._values.items() if holds(values.get(slot, ()), v))

    def neighbours(self, frame: str, slot: str | None = None) -> tuple[str, ...]:
        """Frames the frame's frame-valued slots name (all slots, or only ``slot``), once each."""
        self._frame(frame)
        found = dict.fromkeys(
            target for _, target, key in self._graph.out_edges(frame, keys=True) if slot is None or key == slot
        )
        return tuple(found)

    def source(self, frame: str, slot: str) -> Source:
        """Where :meth:`~frames.network.Network.get` finds the slot's values; no demon fires."""
        f = self._frame(frame)
        if slot in (AKO, INSTANCE):
            has = bool(f.instances) if slot == INSTANCE else bool(f.values.get(AKO))
            return Source("own", frame) if has else Source("none", None)
        info = self._info(f, slot)
        if not info.known:
            raise UnknownSlotError(f"{frame}.{slot}: expected a slot of {frame!r} or of its kinds, got {slot!r}")
        found = info.found
        if found is None:
            return Source("none", None)
        return Source(found[0], found[1])
