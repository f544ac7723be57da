"""An FRL-style frame system on a networkx semantic network. Domain-free.

Public map
----------
- :class:`Network` (:mod:`frames.network`, :mod:`frames.queries`) -- frames, slots,
  facets, demons, inheritance, the graph, transactions.
- :class:`DemonRegistry`, :class:`DemonCall`, :data:`Demon` (:mod:`frames.demons`).
- :class:`BulkLoad`, :class:`FrameWriter` (:mod:`frames.bulk`) -- many instance frames
  written as a state (``with net.bulk() as load:``), and what writes frames either way.
- :class:`Source`, :class:`SlotInfo`, :data:`FACETS`, :data:`AKO`, :data:`INSTANCE`,
  :data:`FRAME_TYPE` (:mod:`frames.frame`).
- :data:`ALL`, :data:`ANY`, :data:`MISSING` -- sentinels for remove, frames_where, get1.
- :func:`to_data`, :func:`from_data`, :func:`to_yaml`, :func:`from_yaml`,
  :func:`to_json`, :func:`from_json` (:mod:`frames.serialise`; the plain-data shape in
  :mod:`frames.snapshot`).
- The errors (:mod:`frames.errors`), all under :class:`FrameError`.

The contract, and where it departs from FRL
-------------------------------------------
- **Slots are multi-valued.** ``get`` returns a tuple. A value is plain data (str, int,
  float, bool, None, lists/tuples and str-keyed dicts of those); lists are stored as
  tuples, so a vector ``(0, 0, 1)`` is *one* value and round-trips as a tuple. Putting
  a value already there (same value, same types: ``1``, ``1.0`` and ``True`` differ)
  changes nothing and fires nothing.
- **Frame references are declared, not guessed.** A slot whose ``type`` facet (own or
  inherited) is ``"frame"`` holds frame names; each value must name an existing frame
  and is an edge ``(frame, value, key=slot)`` of :attr:`Network.graph`. Strings in
  other slots are just strings. ``ako`` and ``instance`` are frame-valued, built in.
  Deleting a frame removes the values that name it elsewhere (``if_removed`` fires).
- **Inheritance.** ``ako`` targets must be generic frames; several parents are merged
  by C3 linearisation (a diamond's top comes last); a link that would make a cycle or
  an inconsistent order is refused when made. ``instance`` (the inverse) is kept by the
  network; ``put(g, "instance", x)`` means ``put(x, "ako", g)``. Neither is inherited.
- **Lookup order Z** (FRL ``fget``'s default): along the linearisation, at each frame
  its values, then its ``default``, then its ``if_needed`` demon, before the next
  frame. ``if_added``, ``if_removed`` and ``require`` demons are collected from the
  whole linearisation (most specific first, each name once), so a requirement stated
  on a kind holds for every frame of that kind. The ``type`` facet comes from the
  first frame that states it.
- **Blocking.** A ``block: true`` facet on a slot ends the search at that frame: no
  values, defaults, demons, requirements or type from frames above it for that slot.
- **Demons** have one signature ``demon(call: DemonCall) -> object``, are named in
  facets and found in the network's :class:`DemonRegistry`; an unregistered name is
  refused when the facet is written. ``if_added``/``if_removed`` fire after a real
  change; ``require`` runs before a put and a false result refuses it
  (:class:`RequireError` naming frame, slot, value and predicate -- stricter than
  FRL, on purpose). Nesting is bounded (``max_demon_depth``,
  :class:`DemonRecursionError` shows the chain). A demon that raises makes the whole
  operation undo itself, its own changes included; a non-frame exception is wrapped in
  :class:`DemonError`.
- **if_needed** returns a list (or tuple) of values. Like FRL, the result is not
  stored -- unless the slot's ``cache`` facet is true: then the values are put as own
  values of the asking frame (``require`` and ``if_added`` apply), later gets return
  them, and the owner invalidates them with ``remove(frame, slot)``.
- **Transactions.** ``with net.transaction():`` nests; any exception inside undoes
  every frame, slot, facet, edge and inverse link changed inside and is re-raised.
  Every public change is itself one transaction.
- **Bulk loads.** ``with net.bulk() as load:`` writes instance frames and values as a
  state, as loading a snapshot does: nothing fires, no ``require`` runs, no undo log is
  kept (the load undoes itself if anything inside raises), and the network refuses any
  other change meanwhile (:class:`NetworkBusyError`). The frames, values, edges and
  orders are those the same calls on the network would make.
- **Large slots.** A slot's own values are a tuple while few and an insertion-ordered
  set past :data:`frames.valueset.LARGE`, so adding, finding and removing a value (and
  undoing it) costs the same whatever the slot holds; ``get`` returns a tuple either way.
- **Serialisation** to plain data, YAML and JSON is exact; loading fires nothing.
- **Tracing**: logger ``"frames"`` at DEBUG: puts, removes, demon firings.
"""

from __future__ import annotations

from frames.bulk import BulkLoad, FrameWriter
from frames.demons import EVENTS, Demon, DemonCall, DemonRegistry
from frames.errors import (
    AkoCycleError,
    DataError,
    DemonError,
    DemonRecursionError,
    DuplicateNameError,
    FrameError,
    FrameInUseError,
    InheritanceOrderError,
    InvalidValueError,
    NetworkBusyError,
    RequireError,
    UnknownDemonError,
    UnknownFrameError,
    UnknownSlotError,
    ValueCountError,
)
from frames.frame import AKO, FACETS, FRAME_TYPE, INSTANCE, LIST_FACETS, SOURCE_KINDS, SlotInfo, Source
from frames.network import MISSING, Network
from frames.serialise import from_data, from_json, from_yaml, to_data, to_json, to_yaml
from frames.values import ALL, ANY, Value

__all__ = [
    "Network",
    "BulkLoad",
    "FrameWriter",
    "DemonRegistry",
    "DemonCall",
    "Demon",
    "EVENTS",
    "Source",
    "SlotInfo",
    "SOURCE_KINDS",
    "FACETS",
    "LIST_FACETS",
    "AKO",
    "INSTANCE",
    "FRAME_TYPE",
    "ALL",
    "ANY",
    "MISSING",
    "Value",
    "to_data",
    "from_data",
    "to_yaml",
    "from_yaml",
    "to_json",
    "from_json",
    "FrameError",
    "UnknownFrameError",
    "UnknownSlotError",
    "UnknownDemonError",
    "DuplicateNameError",
    "InvalidValueError",
    "AkoCycleError",
    "InheritanceOrderError",
    "RequireError",
    "DemonError",
    "DemonRecursionError",
    "FrameInUseError",
    "ValueCountError",
    "DataError",
    "NetworkBusyError",
]
