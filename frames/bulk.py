"""A bulk load: many instance frames written into a network as a state, at a fraction of a put's cost.

- :class:`BulkLoad` -- what ``with net.bulk() as load:`` gives: :meth:`~BulkLoad.instance`
  takes the arguments of :meth:`Network.instance <frames.network.Network.instance>`
  (values only, no facets) and :meth:`~BulkLoad.put` those of :meth:`Network.put
  <frames.network.Network.put>` (on instance frames).
- :class:`FrameWriter` -- what both a network and a bulk load are: something that
  defines instance frames and puts values, so that code making frames (a demon's work,
  say) can be run either way.

A bulk load writes a state, not a history, as loading a snapshot does
(:mod:`frames.snapshot`): no demon fires and no ``require`` runs, so the caller makes
whatever the demons would have made itself. Everything else is as a put: values are
checked plain data, a value already there is not added again, a frame-valued slot's
values must name frames (each an edge of the graph), kinds must be generic frames in a
consistent order, and the frames, slots, values, edges and ``instance`` lists come out
in the order the same calls on the network would make them.

What it saves is the put's bookkeeping: no undo log (the load notes only the values it
adds to frames that were there before; if anything raises inside the block it takes
those off and drops the frames it made, which it knows by their facets), no transaction
levels, the kinds' slot types looked up once per set of kinds, and each frame's edges
added in one call. While the block is open the network
refuses every other change (:class:`~frames.errors.NetworkBusyError`), and a load
cannot begin inside a transaction: neither could be undone with the other.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from types import MappingProxyType, TracebackType
from typing import TYPE_CHECKING, Any, Protocol

from frames.errors import DuplicateNameError, InvalidValueError
from frames.frame import AKO, FRAME_TYPE, INSTANCE, Frame
from frames.values import check_name, index_of, plain
from frames.valueset import LARGE, ValueSet, append, value_key

if TYPE_CHECKING:
    from frames.network import Network

__all__ = ["BulkLoad", "FrameWriter"]

_MISSING: Any = object()
_NO_SLOTS: Mapping[str, Any] = {}


class FrameWriter(Protocol):
    """Defines instance frames and puts values: a :class:`~frames.network.Network` or a :class:`BulkLoad`."""

    def instance(self, name: str, ako: Iterable[str] | str = (),
                 slots: Mapping[str, Mapping[str, Any]] | None = None) -> str: ...

    def put(self, frame: str, slot: str, value: Any) -> bool: ...


class BulkLoad:
    """Instance frames and values written into a network without demons or undo log; all or nothing."""

    def __init__(self, net: Network) -> None:
        self._net = net
        # A frame this load makes has no facets: its facets are this load's own empty
        # mapping, which tells it from the frames that were there before, at no cost.
        self._mark: Mapping[str, Any] = MappingProxyType({})
        self._puts: list[tuple[str, str, bool, str | None]] = []  # on older frames: (frame, slot, slot made, ref)
        self._types: dict[tuple[str, ...], dict[str, str | None]] = {}  # checked kinds -> slot -> type facet
        self._ones: dict[str, tuple[str]] = {}  # a name -> the one-value tuple of it the load's slots share
        self._shared: dict[int, tuple[Any]] = {}  # id of a tuple value -> the one-value tuple of it (kept alive)

    def __enter__(self) -> BulkLoad:
        self._net._log.hold("the network is in a bulk load: expected no other change until it ends")
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        err: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        self._net._log.release()
        if err is not None:
            self._undo()

    # ------------------------------------------------------------------ writing
    def instance(self, name: str, ako: Iterable[str] | str = (), slots: Mapping[str, Mapping[str, Any]] | None = None,
                 ) -> str:
        """Define an instance frame with its values (``slots`` as for ``Network.instance``, ``value`` only)."""
        net = self._net
        frames = net._frames
        if type(name) is not str or not name:
            check_name(name, "a frame name")
        if name in frames:
            raise DuplicateNameError(f"frame {name!r} is already defined")
        given_kinds = ako if type(ako) is tuple else (ako,) if type(ako) is str else tuple(ako)
        try:
            types = self._types.get(given_kinds)  # slot -> type facet, for kinds already checked
        except TypeError:  # not names at all: refused by the check below
            types = None
        if types is None:
            parents = self._kinds(name, given_kinds)
            types = self._types.setdefault(parents, {}) if parents == given_kinds else {}
        else:
            parents = given_kinds
        f = Frame(name, False)
        values = f.values
        refs: list[tuple[str, str]] = []  # (value, slot) of the frame-valued slots: the frame's edges
        if parents:
            values[AKO] = parents
        ones, shared = self._ones, self._shared
        for slot, spec in (slots or _NO_SLOTS).items():
            # The common case first: a dict {"value": [one value]}.
            given = spec.get("value") if type(spec) is dict and len(spec) == 1 and type(slot) is str else None
            if type(given) is not list or len(given) != 1 or slot == AKO or slot == INSTANCE or not slot:
                given = self._given(name, slot, spec)
                if given is None:
                    values[slot] = ()
                    continue
            kept: tuple[Any, ...]
            if len(given) == 1:
                v = given[0]
                kind_of_v = type(v)
                if kind_of_v is str:
                    # One shared tuple per name: the names repeat from frame to frame
                    # (every feature's ``of``, every constraint's ``body``).
                    found = ones.get(v)
                    if found is None:
                        found = ones[v] = (v,)
                    kept = found
                elif kind_of_v is bool or kind_of_v is int or (kind_of_v is float and math.isfinite(v)):
                    kept = (v,)
                elif kind_of_v is tuple:
                    # A vector given again (the same object: the caller shares equal ones)
                    # shares its one-value tuple too.
                    one = shared.get(id(v))
                    if one is None or one[0] is not v:
                        one = (plain(v, f"{name}.{slot}"),)
                        if one[0] is v:
                            shared[id(v)] = one
                    kept = one
                else:
                    kept = (plain(v, f"{name}.{slot}"),)
            else:
                kept = _distinct([plain(v, f"{name}.{slot}") for v in given])
                if not kept:
                    continue
            kind = types.get(slot, _MISSING)
            if kind is _MISSING:
                kind = types[slot] = net._kind_info(name, parents, slot).type
            if kind == FRAME_TYPE:
                for v in kept:
                    if type(v) is not str or v not in frames:
                        net._check_ref(name, slot, v)  # raises
                    refs.append((v, slot))
            values[slot] = kept if len(kept) <= LARGE else ValueSet(kept)
        # Now that nothing can be refused: the frame, its place among its kinds, its edges.
        f.facets = self._mark
        frames[name] = f
        net._values[name] = values
        for parent in parents:
            frames[parent].instances_to_write()[name] = None
        net._graph.add_new_frame(name, parents, refs)
        return name

    def put(self, frame: str, slot: str, value: Any) -> bool:
        """Add ``value`` to an instance frame's own slot; return whether anything changed. Nothing fires."""
        net = self._net
        frames = net._frames
        f = frames.get(frame) if type(frame) is str else None
        if f is None:
            f = net._frame(frame)  # raises
        if type(slot) is not str or not slot:
            check_name(slot, f"a slot name of {frame!r}")
        if f.generic or slot == AKO or slot == INSTANCE:
            what = f"generic frame {frame!r}" if f.generic else f"built-in slot {slot!r}"
            raise InvalidValueError(f"{frame}.{slot}: expected a value of an instance frame in a bulk load, got {what}")
        v = value if type(value) is str or type(value) is bool else plain(value, f"{frame}.{slot}")
        values = f.values
        old = values.get(slot)
        if old is not None and v in old and (type(old) is not tuple or index_of(old, v) >= 0):
            return False
        made_here = f.facets is self._mark
        if made_here:
            parents: tuple[str, ...] = values.get(AKO, ())  # type: ignore[assignment]
            types = self._types.setdefault(parents, {})
            kind = types.get(slot, _MISSING)
            if kind is _MISSING:
                kind = types[slot] = net._kind_info(frame, parents, slot).type
        else:
            kind = net._info(f, slot).type
        ref = None
        if kind == FRAME_TYPE:
            ref = v if type(v) is str and v in frames else net._check_ref(frame, slot, v)
        append(values, slot, v)
        if not made_here:
            self._puts.append((frame, slot, old is None, ref))
        if ref is not None:
            net._graph.link(frame, ref, slot)
        return True

    # ------------------------------------------------------------------ internals
    def _kinds(self, name: str, given: tuple[str, ...]) -> tuple[str, ...]:
        """The kinds of a new frame, each once, checked generic and in a consistent C3 order."""
        net = self._net
        parents: list[str] = []
        for parent in given:
            ref = net._check_ref(name, AKO, plain(parent, f"{name}.{AKO}"))
            if not net._frames[ref].generic:
                raise InvalidValueError(f"{name}.ako: expected a generic frame, got instance {ref!r}")
            if ref not in parents:
                parents.append(ref)
        kinds = tuple(parents)
        net._tail_of(name, kinds)  # InheritanceOrderError when the kinds admit no order
        return kinds

    def _given(self, name: str, slot: Any, spec: Any) -> list[Any] | tuple[Any, ...] | None:
        """The values a slot spec of :meth:`instance` gives; None for a slot given no facet at all."""
        if type(slot) is not str or not slot:
            check_name(slot, f"a slot name of {name!r}")
        if slot == AKO or slot == INSTANCE:
            raise InvalidValueError(f"{name}.{slot}: built-in slot; give ako links as ako=(...)")
        if type(spec) is not dict and not isinstance(spec, Mapping):
            raise InvalidValueError(f"{name}.{slot}: expected a mapping of facets, got {spec!r}")
        if len(spec) != 1 or "value" not in spec:
            facets = ", ".join(repr(facet) for facet in spec if facet != "value")
            if facets:
                raise InvalidValueError(f"{name}.{slot}: expected only values in a bulk load, got facets {facets}")
            if "value" not in spec:
                return None
        given = spec["value"]
        if type(given) is list or type(given) is tuple:
            return given
        if isinstance(given, (str, bytes, Mapping)) or not isinstance(given, Iterable):
            raise InvalidValueError(f"{name}.{slot}: expected a list of values, got {given!r}")
        return list(given)

    def _undo(self) -> None:
        """Put the network back as it was before the load (something inside raised)."""
        net = self._net
        graph = net._graph
        for frame, slot, made, ref in reversed(self._puts):
            # Puts only add at the end: undone newest first, each one's value is the last.
            values = net._frames[frame].values
            old = values[slot]
            if made:
                del values[slot]
            elif isinstance(old, ValueSet):
                old.pop_last()
            else:
                values[slot] = old[:-1]
            if ref is not None:
                graph.unlink(frame, ref, slot)
        for f in [f for f in net._frames.values() if f.facets is self._mark]:
            for parent in f.kinds:
                net._frames[parent].instances_to_write().pop(f.name, None)
            graph.drop_frame(f.name)
            del net._frames[f.name], net._values[f.name]
        net._rolled_back()


def _distinct(values: list[Any]) -> tuple[Any, ...]:
    """``values`` without repeats (by :func:`~frames.values.same`), first kept."""
    if len(values) < 2:
        return tuple(values)
    seen: dict[Any, Any] = {}
    for v in values:
        seen.setdefault(value_key(v), v)
    return tuple(seen.values())
