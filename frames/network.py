"""The semantic network: every frame, its slots and facets, and the graph they make.

- :class:`Network` -- the one entry point. Defines frames (:meth:`~Network.generic`,
  :meth:`~Network.instance`), changes them (:meth:`~Network.put`,
  :meth:`~Network.remove`, :meth:`~Network.set`, :meth:`~Network.put_facet`,
  :meth:`~Network.remove_facet`, :meth:`~Network.delete`), reads them
  (:meth:`~Network.get`, :meth:`~Network.get1`; more in :mod:`frames.queries`), and
  groups changes (:meth:`~Network.transaction`), and writes many instance frames fast
  (:meth:`~Network.bulk`, :mod:`frames.bulk`). Its plain-data form is in
  :mod:`frames.snapshot`, text forms in :mod:`frames.serialise`; a slot's values are
  kept as :mod:`frames.valueset` says, the edges as :mod:`frames.graph` says.

Rules the network keeps (see the package docstring for the full contract):

- Every public change is all or nothing: it runs in a transaction, so a refused put, a
  raising demon or a failing ``require`` leaves every frame, slot, facet and edge as it
  was -- including whatever the demons had done meanwhile.
- A slot whose ``type`` facet (own or inherited) is ``"frame"`` holds frame names; each
  value is an edge ``frame -> value`` keyed by the slot in :attr:`Network.graph`. Plain
  strings in other slots stay strings. ``ako`` and its inverse ``instance`` are such
  slots, built in.
- ``if_added``/``if_removed`` demons fire once per value really added or removed, after
  the change; ``require`` predicates run before it.

Tracing: logger ``"frames"`` at DEBUG level, one line per put, remove and demon firing.
"""

from __future__ import annotations

import dataclasses
import logging
from collections.abc import Callable, Iterable, Mapping
from typing import Any

import networkx as nx

from frames import snapshot
from frames.bulk import BulkLoad
from frames.demons import DemonCall, DemonRegistry
from frames.errors import (
    AkoCycleError,
    DemonError,
    DemonRecursionError,
    DuplicateNameError,
    FrameError,
    FrameInUseError,
    InvalidValueError,
    RequireError,
    UnknownFrameError,
    UnknownSlotError,
    ValueCountError,
)
from frames.frame import AKO, FACETS, FRAME_TYPE, INSTANCE, LIST_FACETS, Frame, SlotInfo, SlotValues
from frames.graph import FrameGraph
from frames.inheritance import EMPTY, c3, combine, resolve
from frames.queries import Queries
from frames.transaction import Transaction, UndoLog
from frames.values import ALL, Value, check_name, index_of, plain, same, to_plain
from frames.valueset import ValueSet, append, as_tuple, holds, stored

__all__ = ["Network", "MISSING", "DEFAULT_DEMON_DEPTH"]

_trace = logging.getLogger("frames")
_DEBUG = logging.DEBUG

#: How deep demons may fire demons before :class:`DemonRecursionError`.
DEFAULT_DEMON_DEPTH = 64


class _Missing:
    def __repr__(self) -> str:
        return "MISSING"


#: "No argument given" for :meth:`Network.get1`'s fallback.
MISSING: Any = _Missing()


class Network(Queries):
    """A semantic network of frames on a networkx ``MultiDiGraph``.

    Parameters
    ----------
    registry
        Where the demons named by facets are found; a new empty one if ``None``.
    max_demon_depth
        How many demon firings may be nested (demons putting values that fire demons).

    Example
    -------
    >>> net = Network()
    >>> net.generic("thing", slots={"colour": {"default": "grey"}})
    'thing'
    >>> net.instance("t1", ako=("thing",))
    't1'
    >>> net.get("t1", "colour")
    ('grey',)
    """

    def __init__(self, registry: DemonRegistry | None = None, *, max_demon_depth: int = DEFAULT_DEMON_DEPTH) -> None:
        self.registry = registry if registry is not None else DemonRegistry()
        self.max_demon_depth = max_demon_depth
        self._frames: dict[str, Frame] = {}
        self._values: dict[str, dict[str, SlotValues]] = {}  # name -> that frame's values dict
        self._graph = FrameGraph()
        self._view = self._graph.copy(as_view=True)
        self._log = UndoLog(self._rolled_back)
        self._rollback_listeners: list[Callable[[], None]] = []
        self._mro: dict[str, tuple[str, ...]] = {}  # generic frames only
        self._tail_frames: dict[tuple[str, ...], tuple[Frame, ...]] = {}
        self._tails: dict[tuple[tuple[str, ...], str], SlotInfo] = {}
        self._chain: list[str] = []

    # ------------------------------------------------------------------ basics
    @property
    def graph(self) -> nx.MultiDiGraph:
        """The network as a read-only live networkx view: one node per frame, one edge
        ``(frame, value, slot)`` per value of a frame-valued slot."""
        return self._view

    def bulk(self) -> BulkLoad:
        """``with net.bulk() as load:`` -- write many instance frames as a state, fast:
        no demon fires, no ``require`` runs, no undo log; all or nothing. See
        :mod:`frames.bulk`."""
        return BulkLoad(self)

    def transaction(self) -> Transaction:
        """``with net.transaction():`` -- if anything inside raises, every change made
        inside is undone and the exception re-raised. Nestable."""
        return Transaction(self._log)

    def __contains__(self, name: object) -> bool:
        return name in self._frames

    def __iter__(self):
        return iter(self._frames)

    def __len__(self) -> int:
        return len(self._frames)

    def __repr__(self) -> str:
        return f"<Network of {len(self._frames)} frames>"

    def to_data(self) -> dict[str, Any]:
        """The whole network as plain data; see :func:`frames.snapshot.to_data`."""
        return snapshot.to_data(self)

    @classmethod
    def from_data(cls, data: Any, registry: DemonRegistry | None = None) -> Network:
        """A network from :meth:`to_data`'s output; see :func:`frames.snapshot.load_into`."""
        return snapshot.load_into(cls(registry), data)

    # ------------------------------------------------------------------ defining
    def generic(self, name: str, ako: Iterable[str] = (), slots: Mapping[str, Mapping[str, Any]] | None = None) -> str:
        """Define a generic frame (a kind: other frames may be ``ako`` it); return its name.

        ``slots`` maps a slot to its facets, ``{"colour": {"default": "grey"}}``; the
        ``value`` facet is a *list* of values (``{"value": [[0, 0, 1]]}`` is one vector).
        """
        return self._define(name, True, ako, slots)

    def instance(self, name: str, ako: Iterable[str] = (), slots: Mapping[str, Mapping[str, Any]] | None = None) -> str:
        """Define an instance frame (an individual); return its name. See :meth:`generic`."""
        return self._define(name, False, ako, slots)

    def _define(
        self, name: str, generic: bool, ako: Iterable[str], slots: Mapping[str, Mapping[str, Any]] | None
    ) -> str:
        check_name(name, "a frame name")
        if name in self._frames:
            raise DuplicateNameError(f"frame {name!r} is already defined")
        if isinstance(ako, str):
            ako = (ako,)
        specs = dict(slots or {})
        mark = self._log.begin()
        try:
            frame = Frame(name, generic)
            self._add_frame(frame)
            for parent in ako:
                self.put(name, AKO, parent)
            for slot, spec in specs.items():
                check_name(slot, f"a slot name of {name!r}")
                if not isinstance(spec, Mapping):
                    raise InvalidValueError(f"{name}.{slot}: expected a mapping of facets, got {spec!r}")
                if slot in (AKO, INSTANCE):
                    raise InvalidValueError(f"{name}.{slot}: built-in slot; give ako links as ako=(...)")
                for facet, datum in spec.items():
                    if facet != "value":
                        self.put_facet(name, slot, facet, datum)
                if "value" in spec:
                    # The frame is new, so setting is putting each value (no removals).
                    values = spec["value"]
                    if isinstance(values, (str, bytes, Mapping)) or not isinstance(values, Iterable):
                        raise InvalidValueError(f"{name}.{slot}: expected a list of values, got {values!r}")
                    for value in values:
                        self.put(name, slot, value)
                elif slot not in frame.facets:
                    self._write(frame, slot, ())
        except BaseException:
            self._log.rollback(mark)
            raise
        finally:
            self._log.end()
        return name

    # ------------------------------------------------------------------ changing values
    def put(self, frame: str, slot: str, value: Any) -> bool:
        """Add ``value`` to the slot (FRL ``fput``); return whether anything changed.

        A value already there changes nothing and fires nothing. ``require`` predicates
        are checked first (:class:`RequireError`), then the value is added, its edge
        made if the slot holds frames, and the ``if_added`` demons fired.
        """
        f = self._frame(frame)
        check_name(slot, f"a slot name of {frame!r}")
        if slot == INSTANCE:
            return self.put(check_name(value, "a frame name"), AKO, frame)
        v = plain(value, f"{frame}.{slot}")
        old = f.values.get(slot, ())
        if holds(old, v):
            return False
        ref: str | None = None  # the frame v names, for ako and frame-valued slots
        if slot == AKO:
            info = EMPTY
            ref = self._check_ako(f, v)
        else:
            info = self._info(f, slot)
            if info.type == FRAME_TYPE:
                ref = self._check_ref(frame, slot, v)
            for predicate in info.require:
                if not self._fire(predicate, "require", f, slot, v):
                    raise RequireError(
                        f"{frame}.{slot}: expected a value that passes require {predicate!r}, got {to_plain(v)!r}"
                    )
        mark = self._log.begin()
        try:
            self._append(f, slot, v)
            if ref is not None and slot == AKO:
                self._link(f, ref)
            elif ref is not None:
                self._add_edge(frame, ref, slot)
            if _trace.isEnabledFor(_DEBUG):
                _trace.debug("put %s.%s %r", frame, slot, to_plain(v))
            for demon in info.if_added:
                self._fire(demon, "if_added", f, slot, v)
        except BaseException:
            self._log.rollback(mark)
            raise
        finally:
            self._log.end()
        return True

    def remove(self, frame: str, slot: str, value: Any = ALL) -> bool:
        """Remove ``value`` (or every value: :data:`ALL`) from the frame's own slot.

        Return whether anything changed; each value really removed fires ``if_removed``.
        Removing from a slot neither the frame nor its kinds know is
        :class:`UnknownSlotError`; a value that is not there changes nothing.
        """
        f = self._frame(frame)
        if slot == INSTANCE:
            children = tuple(f.instances) if value is ALL else (check_name(value, "a frame name"),)
            changed = False
            with self.transaction():
                for child in children:
                    if child in self._frames:
                        changed = self.remove(child, AKO, frame) or changed
            return changed
        if slot != AKO and not self._info(f, slot).known:
            raise UnknownSlotError(f"{frame}.{slot}: expected a slot of {frame!r} or of its kinds, got {slot!r}")
        old = f.values.get(slot, ())
        targets: tuple[Any, ...]
        if value is ALL:
            targets = as_tuple(old)
        else:
            v = plain(value, f"{frame}.{slot}")
            targets = (v,) if holds(old, v) else ()
        if not targets:
            return False
        mark = self._log.begin()
        try:
            for v in targets:
                if not holds(f.values.get(slot, ()), v):  # a demon removed it already
                    continue
                self._discard(f, slot, v)
                if slot == AKO:
                    self._unlink(f, v)
                elif type(v) is str and self._graph.has_edge(frame, v, key=slot):
                    self._remove_edge(frame, v, slot)
                if _trace.isEnabledFor(_DEBUG):
                    _trace.debug("remove %s.%s %r", frame, slot, to_plain(v))
                if slot != AKO:
                    for demon in self._info(f, slot).if_removed:
                        self._fire(demon, "if_removed", f, slot, v)
        except BaseException:
            self._log.rollback(mark)
            raise
        finally:
            self._log.end()
        return True

    def set(self, frame: str, slot: str, values: Iterable[Any]) -> bool:
        """Make the own values of the slot exactly ``values``, in that order.

        Values no longer wanted are removed and new ones put, so demons fire for the
        real changes only. Return whether anything changed.
        """
        f = self._frame(frame)
        if slot == INSTANCE:
            raise InvalidValueError(
                f"{frame}.{slot}: expected a settable slot, got the inverse of ako (set ako instead)"
            )
        if isinstance(values, (str, bytes, Mapping)) or not isinstance(values, Iterable):
            raise InvalidValueError(f"{frame}.{slot}: expected a list of values, got {values!r}")
        wanted: list[Value] = []
        for value in values:
            v = plain(value, f"{frame}.{slot}")
            if index_of(tuple(wanted), v) < 0:
                wanted.append(v)
        new = tuple(wanted)
        changed = False
        with self.transaction():
            for v in as_tuple(f.values.get(slot, ())):
                if index_of(new, v) < 0:
                    changed = self.remove(frame, slot, v) or changed
            for v in new:
                changed = self.put(frame, slot, v) or changed
            current = as_tuple(f.values.get(slot, ()))
            if len(current) != len(new) or not all(same(a, b) for a, b in zip(current, new, strict=True)):
                self._write(f, slot, stored(new) if slot != AKO else new)
                if slot == AKO:
                    self._kinds_reordered(f)
                changed = True
        return changed

    # ------------------------------------------------------------------ facets
    def put_facet(self, frame: str, slot: str, facet: str, datum: Any) -> bool:
        """Write one facet of the slot; return whether anything changed.

        ``if_added``, ``if_removed`` and ``require`` gain the demon name ``datum``;
        ``default``, ``if_needed``, ``cache``, ``type`` and ``block`` are replaced;
        ``value`` is :meth:`put`. Demon names must be registered
        (:class:`UnknownDemonError`).
        """
        if facet == "value":
            return self.put(frame, slot, datum)
        f = self._frame(frame)
        check_name(slot, f"a slot name of {frame!r}")
        if slot in (AKO, INSTANCE):
            raise InvalidValueError(f"{frame}.{slot}: expected a slot that may hold facets, got built-in slot {slot!r}")
        where = f"{frame}.{slot}"
        if facet not in FACETS:
            raise InvalidValueError(f"{where}: expected a facet among value, {', '.join(FACETS)}; got {facet!r}")
        own = f.facets.get(slot, {})
        if facet in LIST_FACETS:
            self._check_demon(datum, where, facet)
            names = own.get(facet, ())
            if datum in names:
                return False
            new: Any = names + (datum,)
        elif facet == "if_needed":
            new = self._check_demon(datum, where, facet)
        elif facet in ("cache", "block"):
            if type(datum) is not bool:
                raise InvalidValueError(f"{where}: expected true or false for facet {facet!r}, got {datum!r}")
            new = datum
        elif facet == "type":
            if datum != FRAME_TYPE:
                raise InvalidValueError(f"{where}: expected {FRAME_TYPE!r} for facet 'type', got {datum!r}")
            new = datum
        else:
            new = plain(datum, where)
        if facet in own and same(own[facet], new):
            return False
        with self.transaction():
            self._set_facet(f, slot, facet, new)
            if facet in ("type", "block"):
                self._resync(self._descendants(f), slot)
        return True

    def remove_facet(self, frame: str, slot: str, facet: str, datum: Any = ALL) -> bool:
        """Remove a facet of the slot, or one demon name from a list facet; return
        whether anything changed."""
        if facet == "value":
            return self.remove(frame, slot, datum)
        f = self._frame(frame)
        if facet not in FACETS:
            raise InvalidValueError(f"{frame}.{slot}: expected a facet among value, {', '.join(FACETS)}; got {facet!r}")
        own = f.facets.get(slot, {})
        if facet not in own:
            return False
        if facet in LIST_FACETS and datum is not ALL:
            names = own[facet]
            if datum not in names:
                return False
            rest = tuple(name for name in names if name != datum)
            new: Any = rest if rest else MISSING
        else:
            new = MISSING
        with self.transaction():
            self._set_facet(f, slot, facet, new)
            if facet in ("type", "block"):
                self._resync(self._descendants(f), slot)
        return True

    # ------------------------------------------------------------------ deleting
    def delete(self, name: str) -> None:
        """Remove a frame, every value of it (``if_removed`` fires), every value naming
        it in other frames' frame-valued slots, its edges and its inverse links.

        A frame that other frames are ``ako`` is refused (:class:`FrameInUseError`).
        """
        f = self._frame(name)
        if f.instances:
            kinds = ", ".join(repr(child) for child in f.instances)
            raise FrameInUseError(f"cannot delete {name!r}: expected no frames ako it, got {kinds}")
        with self.transaction():
            for source, _, key in list(self._graph.in_edges(name, keys=True)):
                if key != INSTANCE:
                    self.remove(source, key, name)
            for slot in [slot for slot in f.values if slot != AKO]:
                self.remove(name, slot, ALL)
            self.remove(name, AKO, ALL)
            left = self._graph.degree(name)
            if left:
                raise FrameInUseError(f"cannot delete {name!r}: demons linked it again ({left} edges)")
            self._remove_frame(f)

    # ------------------------------------------------------------------ reading
    def get(self, frame: str, slot: str) -> tuple:
        """The slot's values: own, else found through inheritance (Z order), else ().

        See :func:`frames.inheritance.resolve`: at each frame of the linearisation its
        values, its ``default`` (returned as ``(default,)``) and its ``if_needed`` demon
        are tried before going on. A slot unknown to the frame and all its kinds is
        :class:`UnknownSlotError`.
        """
        # No exception for an inherited slot (most of a feature's): raising one costs more
        # than the lookup. A name that cannot be a key is refused by _lookup.
        try:
            own = self._values.get(frame)
            values = own.get(slot) if own is not None else None
        except TypeError:
            return self._lookup(frame, slot)
        if values:
            return values if values.__class__ is tuple else values.as_tuple()  # type: ignore[union-attr]
        return self._lookup(frame, slot)

    def get1(self, frame: str, slot: str, default: Any = MISSING) -> Any:
        """The slot's single value; ``default`` if it has none (when given).

        Raises :class:`ValueCountError` for several values, or none and no ``default``.
        """
        values = self.get(frame, slot)
        if len(values) == 1:
            return values[0]
        if not values and default is not MISSING:
            return default
        raise ValueCountError(f"{frame}.{slot}: expected exactly one value, got {to_plain(values)!r}")

    def slot_info(self, frame: str, slot: str) -> SlotInfo:
        """How the slot looks from ``frame`` through inheritance: source, type, demons."""
        info = self._info(self._frame(frame), slot)
        if info.found is not None and isinstance(info.found[2], ValueSet):  # the values as a tuple, as get gives them
            kind, holder, values = info.found
            return dataclasses.replace(info, found=(kind, holder, values.as_tuple()))
        return info

    def _lookup(self, frame: str, slot: str) -> tuple:
        f = self._frame(frame)
        if slot == INSTANCE:
            return tuple(f.instances)
        if slot == AKO:
            return as_tuple(f.values.get(AKO, ()))
        info = self._info(f, slot)
        found = info.found
        if found is None:
            if not info.known:
                raise UnknownSlotError(f"{frame}.{slot}: expected a slot of {frame!r} or of its kinds, got {slot!r}")
            return ()
        kind, _, datum = found
        if kind == "default":
            return (datum,)
        if kind != "if_needed":
            return as_tuple(datum)
        demon, cache = datum
        with self.transaction():
            result = self._fire(demon, "if_needed", f, slot, None)
            if not isinstance(result, (list, tuple)):
                raise DemonError(
                    f"{frame}.{slot}: expected if_needed demon {demon!r} to return a list of values, got {result!r}"
                )
            values = tuple(plain(v, f"{frame}.{slot}") for v in result)
            if cache:
                for v in values:
                    self.put(frame, slot, v)
            elif info.type == FRAME_TYPE:
                for v in values:
                    self._check_ref(frame, slot, v)
        return values

    # ------------------------------------------------------------------ internals: lookup
    def _frame(self, name: str) -> Frame:
        try:
            return self._frames[name]
        except (KeyError, TypeError):
            raise UnknownFrameError(f"expected the name of a frame, got {name!r}") from None

    def _info(self, f: Frame, slot: str) -> SlotInfo:
        parents: tuple[str, ...] | None = f.values.get(AKO)  # type: ignore[assignment]
        if not parents:
            return combine(f, slot, EMPTY)
        return combine(f, slot, self._kind_info(f.name, parents, slot))

    def _kind_info(self, name: str, parents: tuple[str, ...], slot: str) -> SlotInfo:
        """The slot as the kinds ``parents`` (of frame ``name``) see it; cached until a kind changes."""
        if not parents:
            return EMPTY
        key = (parents, slot)
        tail = self._tails.get(key)
        if tail is None:
            tail = self._tails[key] = resolve(self._tail_of(name, parents), slot)
        return tail

    def _tail_of(self, name: str, parents: tuple[str, ...]) -> tuple[Frame, ...]:
        tail = self._tail_frames.get(parents)
        if tail is None:
            names = c3(name, parents, self._mro_of)[1:]
            tail = self._tail_frames[parents] = tuple(self._frames[n] for n in names)
        return tail

    def _mro_of(self, name: str) -> tuple[str, ...]:
        mro = self._mro.get(name)
        if mro is None:
            mro = self._mro[name] = c3(name, self._frames[name].kinds, self._mro_of)
        return mro

    def on_rollback(self, listener: Callable[[], None]) -> None:
        """Call ``listener()`` after every rollback: a rollback restores values without
        firing demons, so whoever keeps something derived from them outside the network
        learns here that it may be stale."""
        self._rollback_listeners.append(listener)

    def _rolled_back(self) -> None:
        self._kinds_changed()
        for listener in self._rollback_listeners:
            listener()

    def _kinds_changed(self) -> None:
        self._mro.clear()
        self._tail_frames.clear()
        self._tails.clear()

    def _descendants(self, f: Frame) -> list[Frame]:
        seen = {f.name: f}
        todo = [f]
        while todo:
            for child in todo.pop().instances:
                if child not in seen:
                    seen[child] = self._frames[child]
                    todo.append(seen[child])
        return list(seen.values())

    # ------------------------------------------------------------------ internals: checks
    def _check_ref(self, frame: str, slot: str, v: Value) -> str:
        """The frame name ``v`` is; InvalidValueError when it names no frame."""
        if type(v) is not str or v not in self._frames:
            got = to_plain(v)
            raise InvalidValueError(f"{frame}.{slot}: expected the name of a frame (slot type 'frame'), got {got!r}")
        return v

    def _check_ako(self, f: Frame, v: Value) -> str:
        """The generic frame ``v`` names, which must not be ``f`` or below it."""
        name = self._check_ref(f.name, AKO, v)
        if not self._frames[name].generic:
            raise InvalidValueError(f"{f.name}.ako: expected a generic frame, got instance {name!r}")
        if name == f.name or f.name in self._mro_of(name):
            raise AkoCycleError(
                f"{f.name}.ako: expected a frame that is not a kind of {f.name!r}, got {name!r} (a cycle)"
            )
        return name

    def _check_demon(self, name: Any, where: str, facet: str) -> str:
        check_name(name, f"the demon of facet {facet!r} of {where}")
        self.registry[name]  # UnknownDemonError when missing
        return name

    # ------------------------------------------------------------------ internals: demons
    def _fire(self, name: str, event: str, f: Frame, slot: str, value: Any) -> Any:
        demon = self.registry[name]
        step = f"{event} {name!r} on {f.name}.{slot}"
        if len(self._chain) >= self.max_demon_depth:
            chain = " -> ".join(self._chain + [step])
            raise DemonRecursionError(f"expected demons nested at most {self.max_demon_depth} deep, got {chain}")
        self._chain.append(step)
        if _trace.isEnabledFor(_DEBUG):
            _trace.debug("demon %s value %r", step, to_plain(value))
        try:
            return demon(DemonCall(self, f.name, slot, value, event))
        except FrameError:
            raise
        except Exception as err:
            lines = str(err).splitlines() or [type(err).__name__]
            raise DemonError(
                *(f"{f.name}.{slot}: {event} demon {name!r} raised {type(err).__name__}: {line}" for line in lines)
            ) from err
        finally:
            self._chain.pop()

    # ------------------------------------------------------------------ internals: logged primitives
    def _add_frame(self, f: Frame) -> None:
        self._frames[f.name] = f
        self._values[f.name] = f.values
        self._graph.add_frame(f.name)
        self._log.record(lambda: self._drop_frame(f))

    def _remove_frame(self, f: Frame) -> None:
        self._drop_frame(f)
        if f.generic:
            self._kinds_changed()

        def undo() -> None:
            self._frames[f.name] = f
            self._values[f.name] = f.values
            self._graph.add_frame(f.name)

        self._log.record(undo)

    def _drop_frame(self, f: Frame) -> None:
        del self._frames[f.name]
        del self._values[f.name]
        self._graph.drop_frame(f.name)

    def _append(self, f: Frame, slot: str, v: Value) -> None:
        """Add ``v`` at the end of the slot. A large slot is a :class:`ValueSet`, whose add,
        and its undo (taking the last value off), cost the same at any size."""
        values = f.values
        old = values.get(slot)
        append(values, slot, v, grow=slot != AKO)
        if isinstance(old, ValueSet):
            undo = old.pop_last
        elif old is None:

            def undo() -> None:
                del values[slot]

        else:

            def undo() -> None:
                values[slot] = old

        if f.generic:
            self._tails.clear()
        self._log.record(undo)

    def _discard(self, f: Frame, slot: str, v: Value) -> None:
        """Take ``v`` (which the slot holds) out of the slot; its undo puts it back in its place."""
        values = f.values
        old = values[slot]
        if isinstance(old, ValueSet):
            place = old.discard(v)

            def undo() -> None:
                old.restore(place, v)

        else:
            i = index_of(old, v)
            values[slot] = old[:i] + old[i + 1 :]

            def undo() -> None:
                values[slot] = old

        if f.generic:
            self._tails.clear()
        self._log.record(undo)

    def _write(self, f: Frame, slot: str, new: SlotValues) -> None:
        values = f.values
        old = values.get(slot, MISSING)
        values[slot] = new
        if f.generic:
            self._tails.clear()

        def undo() -> None:
            if old is MISSING:
                del values[slot]
            else:
                values[slot] = old

        self._log.record(undo)

    def _set_facet(self, f: Frame, slot: str, facet: str, new: Any) -> None:
        facets = f.facets_to_write().setdefault(slot, {})
        old = facets.get(facet, MISSING)
        if new is MISSING:
            del facets[facet]
        else:
            facets[facet] = new
        if f.generic:
            self._tails.clear()

        def undo() -> None:
            if old is MISSING:
                facets.pop(facet, None)
            else:
                facets[facet] = old

        self._log.record(undo)

    def _add_edge(self, u: str, v: str, key: str) -> None:
        self._graph.link(u, v, key)
        self._log.record(lambda: self._graph.unlink(u, v, key))

    def _remove_edge(self, u: str, v: str, key: str) -> None:
        self._graph.unlink(u, v, key)
        self._log.record(lambda: self._graph.link(u, v, key))

    def _link(self, f: Frame, parent: str) -> None:
        """``f`` became ako ``parent``: inverse link, edges, caches, order check."""
        instances = self._frames[parent].instances_to_write()
        instances[f.name] = None
        self._log.record(lambda: instances.pop(f.name, None))
        self._add_edge(f.name, parent, AKO)
        self._add_edge(parent, f.name, INSTANCE)
        self._kinds_reordered(f)

    def _unlink(self, f: Frame, parent: str) -> None:
        instances = self._frames[parent].instances_to_write()
        order = list(instances)
        del instances[f.name]

        def undo() -> None:
            instances.clear()
            instances.update(dict.fromkeys(order))

        self._log.record(undo)
        self._remove_edge(f.name, parent, AKO)
        self._remove_edge(parent, f.name, INSTANCE)
        self._kinds_reordered(f)

    def _kinds_reordered(self, f: Frame) -> None:
        """The ako links of ``f`` changed: check the C3 order and re-derive edges below."""
        if f.generic:
            self._kinds_changed()
            affected = self._descendants(f)
        else:
            affected = [f]
        for frame in affected:
            parents = frame.kinds
            if parents:
                self._tail_of(frame.name, parents)
        if any(len(frame.values) > 1 or (frame.values and AKO not in frame.values) for frame in affected):
            self._resync(affected, None)

    def _resync(self, frames: Iterable[Frame], slot: str | None) -> None:
        """Make the edges of ``frames`` (for ``slot``, or every slot) match their types."""
        graph = self._graph
        for f in frames:
            slots = [slot] if slot is not None else [s for s in f.values if s != AKO]
            for s in slots:
                values = f.values.get(s, ())
                is_frame = self._info(f, s).type == FRAME_TYPE
                if is_frame:
                    for v in values:
                        self._check_ref(f.name, s, v)
                want = set(values) if is_frame else set()
                have = {v for _, v, key in graph.out_edges(f.name, keys=True) if key == s}
                for v in have - want:
                    self._remove_edge(f.name, v, s)
                for v in values:
                    if v in want and v not in have:
                        self._add_edge(f.name, v, s)
