"""A whole network as plain data and back, exactly: the data form :mod:`frames.serialise` writes.

- :func:`to_data` -- ``{"version": 1, "frames": {name: {"generic": bool, "slots":
  {slot: {"value": [...], facet: datum, ...}}}}}`` in definition order; ``ako`` and
  ``instance`` appear as slots (``instance`` to keep its order exact); tuples become
  lists, read-only mappings dicts.
- :func:`load_into` -- an empty network filled from that data. Nothing fires and no
  ``require`` runs: the data is a state, not a history. Every problem found is reported,
  one per line (:class:`~frames.errors.DataError`): bad shapes, unregistered demons,
  ``ako`` to a missing or non-generic frame, cycles, ``instance`` lists that disagree
  with ``ako``, frame-valued slots naming no frame.
- :data:`VERSION` -- the version of the shape.

Exact: loading ``to_data(net)`` gives the same frames, values (a vector stays a tuple),
facets, ``instance`` order and graph, and ``to_data`` of it is equal. The module reads
and fills a network it is given, so that :class:`~frames.network.Network` can offer
:meth:`~frames.network.Network.to_data` without the two modules importing each other.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from frames.demons import DemonRegistry
from frames.errors import AkoCycleError, DataError, FrameError
from frames.frame import AKO, FACETS, FRAME_TYPE, INSTANCE, LIST_FACETS, Frame
from frames.values import plain, to_plain
from frames.valueset import stored, value_key

if TYPE_CHECKING:
    from frames.network import Network

__all__ = ["to_data", "load_into", "VERSION"]

VERSION = 1


def to_data(net: Network) -> dict[str, Any]:
    """The network as plain data (see the module docstring for the shape)."""
    frames: dict[str, Any] = {}
    for name, f in net._frames.items():
        slots: dict[str, Any] = {}
        for slot in (*f.values, *f.facets):
            if slot in slots:
                continue
            spec: dict[str, Any] = {}
            if slot in f.values:
                spec["value"] = [to_plain(v) for v in f.values[slot]]
            facets = f.facets.get(slot, {})
            for facet in FACETS:
                if facet in facets:
                    datum = facets[facet]
                    spec[facet] = list(datum) if facet in LIST_FACETS else to_plain(datum)
            slots[slot] = spec
        if f.instances:
            slots[INSTANCE] = {"value": list(f.instances)}
        frames[name] = {"generic": f.generic, "slots": slots}
    return {"version": VERSION, "frames": frames}


def load_into(net: Network, data: Any) -> Network:
    """Fill the empty network ``net`` from :func:`to_data`'s shape and return it; nothing fires.

    Raises
    ------
    DataError
        Every problem found, one per line (see the module docstring).
    ValueError
        When ``net`` already holds frames.
    """
    if len(net):
        raise ValueError(f"expected an empty network to load into, got {net!r}")
    problems: list[str] = []
    if not isinstance(data, Mapping) or set(data) != {"version", "frames"}:
        raise DataError(f"expected a mapping with keys 'version' and 'frames', got {_short(data)}")
    if data["version"] != VERSION:
        raise DataError(f"version: expected {VERSION}, got {data['version']!r}")
    frames = data["frames"]
    if not isinstance(frames, Mapping):
        raise DataError(f"frames: expected a mapping of frame names, got {_short(frames)}")
    instances: dict[str, tuple] = {}
    for name, entry in frames.items():
        where = f"frames.{name}"
        if type(name) is not str or not name:
            problems.append(f"frames: expected non-empty string frame names, got {name!r}")
            continue
        if not isinstance(entry, Mapping) or set(entry) != {"generic", "slots"} or type(entry["generic"]) is not bool:
            problems.append(f"{where}: expected a mapping {{generic: true|false, slots: {{...}}}}, got {_short(entry)}")
            continue
        f = Frame(name, entry["generic"])
        slots = entry["slots"]
        if not isinstance(slots, Mapping):
            problems.append(f"{where}.slots: expected a mapping of slots, got {_short(slots)}")
            slots = {}
        for slot, spec in slots.items():
            _load_slot(f, slot, spec, f"{where}.slots.{slot}", net.registry, problems, instances)
        net._frames[name] = f
        net._values[name] = f.values
    _check_and_link(net, instances, problems)
    if problems:
        raise DataError(*problems)
    return net


def _load_slot(
    f: Frame,
    slot: Any,
    spec: Any,
    where: str,
    registry: DemonRegistry,
    problems: list[str],
    instances: dict[str, tuple],
) -> None:
    if type(slot) is not str or not slot:
        problems.append(f"{where}: expected a non-empty string slot name, got {slot!r}")
        return
    if not isinstance(spec, Mapping):
        problems.append(f"{where}: expected a mapping of facets, got {_short(spec)}")
        return
    for facet, datum in spec.items():
        at = f"{where}.{facet}"
        try:
            if facet == "value":
                if not isinstance(datum, list):
                    raise DataError(f"{at}: expected a list of values, got {_short(datum)}")
                values = tuple(plain(v, at) for v in datum)
                if len({value_key(v) for v in values}) < len(values):
                    raise DataError(f"{at}: expected each value once, got {_short(datum)}")
                if slot == INSTANCE:
                    instances[f.name] = values
                else:
                    f.values[slot] = values if slot == AKO else stored(values)
            elif slot in (AKO, INSTANCE):
                raise DataError(f"{at}: expected only 'value' in built-in slot {slot!r}, got facet {facet!r}")
            elif facet in LIST_FACETS:
                if not isinstance(datum, list):
                    raise DataError(f"{at}: expected a list of demon names, got {_short(datum)}")
                for name in datum:
                    registry[name]
                f.facets_to_write().setdefault(slot, {})[facet] = tuple(datum)
            elif facet == "if_needed":
                registry[datum]
                f.facets_to_write().setdefault(slot, {})[facet] = datum
            elif facet in ("cache", "block"):
                if type(datum) is not bool:
                    raise DataError(f"{at}: expected true or false, got {datum!r}")
                f.facets_to_write().setdefault(slot, {})[facet] = datum
            elif facet == "type":
                if datum != FRAME_TYPE:
                    raise DataError(f"{at}: expected {FRAME_TYPE!r}, got {datum!r}")
                f.facets_to_write().setdefault(slot, {})[facet] = datum
            elif facet == "default":
                f.facets_to_write().setdefault(slot, {})[facet] = plain(datum, at)
            else:
                raise DataError(f"{at}: expected a facet among value, {', '.join(FACETS)}; got {facet!r}")
        except FrameError as err:
            problems.extend(str(err).splitlines())
    if slot not in f.values and slot != INSTANCE:
        f.facets_to_write().setdefault(slot, {})


def _check_and_link(net: Network, instances: dict[str, tuple], problems: list[str]) -> None:
    frames = net._frames
    graph = net._graph
    for name in frames:
        graph.add_frame(name)
    derived: dict[str, list[str]] = {name: [] for name in frames}
    ok = True
    for name, f in frames.items():
        for parent in f.values.get(AKO, ()):
            if type(parent) is not str or parent not in frames:
                problems.append(f"frames.{name}.slots.ako: expected the name of a frame, got {parent!r}")
                ok = False
            elif not frames[parent].generic:
                problems.append(f"frames.{name}.slots.ako: expected a generic frame, got instance {parent!r}")
                ok = False
            else:
                derived[parent].append(name)
    if not ok:
        return
    for name, listed in instances.items():
        if sorted(listed) != sorted(derived[name]):
            problems.append(
                f"frames.{name}.slots.instance: expected the frames ako {name!r}, {derived[name]!r}, "
                f"got {list(listed)!r}"
            )
    for name, children in derived.items():
        if children and name not in instances:
            problems.append(f"frames.{name}.slots.instance: expected {children!r}, got no instance slot")
    if problems:
        return
    for name, listed in instances.items():
        frames[name].instances_to_write().update(dict.fromkeys(listed))
    for name in frames:
        try:
            _acyclic(net, name)
            net.linearisation(name)
        except FrameError as err:
            problems.extend(str(err).splitlines())
    if problems:
        return
    for name, f in frames.items():
        for parent in f.values.get(AKO, ()):
            graph.link(name, parent, AKO)
        for child in f.instances:
            graph.link(name, child, INSTANCE)
        for slot, values in f.values.items():
            if slot == AKO or net._info(f, slot).type != FRAME_TYPE:
                continue
            for v in values:
                if type(v) is str and v in frames:
                    graph.link(name, v, slot)
                else:
                    got = to_plain(v)
                    problems.append(f"frames.{name}.slots.{slot}.value: expected the name of a frame, got {got!r}")


def _acyclic(net: Network, name: str) -> None:
    """Refuse an ako cycle through ``name`` before C3 would recurse into it."""
    frames = net._frames
    path = [name]
    todo = [(name, iter(frames[name].values.get(AKO, ())))]
    on_path = {name}
    while todo:
        _, parents = todo[-1]
        parent = next(parents, None)
        if parent is None:
            on_path.discard(todo.pop()[0])
            path.pop()
            continue
        if parent in on_path:
            cycle = " -> ".join(path[path.index(parent) :] + [parent])
            raise AkoCycleError(f"frames.{name}.slots.ako: expected no ako cycle, got {cycle}")
        on_path.add(parent)
        path.append(parent)
        todo.append((parent, iter(frames[parent].kinds)))


def _short(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."
