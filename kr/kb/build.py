"""Building the frames of a knowledge base from a validated model, and loading fast.

- :func:`build_frames` -- one instance frame per object and feature, the part-of
  links, one relation frame per relation (whose demons make the constraint frames),
  then the stationary flags (whose demon makes the STATIONARY constraints), and the
  settings frame :data:`~kr.kb.domain.SETTINGS`.
- :func:`collector_paused` -- the cyclic garbage collector held off while a file
  becomes frames, and one full collection after a large load (:data:`COLLECT_AFTER`).

Loading allocates hundreds of thousands of small containers that all stay alive; each
automatic full collection during the load would scan them all again (at 10,000 bodies
that doubled the load time), so the collector is held off for the load. A load that
made more than :data:`COLLECT_AFTER` objects ends with one full collection: it examines
the new objects once, where letting them age through the collector's three
generations would examine them three times (at 3,000 bodies 0.35 s against 0.7 s,
for a load of about 9 s), and it frees what a knowledge base dropped earlier left
to the cyclic collector. Nothing is frozen (``gc.freeze``): frozen objects are never
examined again, so cyclic garbage among them is never freed, and every knowledge base
dropped after a frozen load stayed in memory for good.
"""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager

import numpy as np

from frames import Network
from kr.geometry.features import Feature
from kr.kb.domain import SETTINGS, builtin_kind
from kr.kb.relations import add_relation
from kr.model.assembly import AssemblyModel, ObjectModel

__all__ = ["build_frames", "collector_paused", "COLLECT_AFTER"]


#: A load that made more new objects than this ends with a full collection.
COLLECT_AFTER = 100_000


@contextmanager
def collector_paused() -> Iterator[None]:
    """Hold off the cyclic garbage collector inside the block; leave it as it was after.

    When the block made more than :data:`COLLECT_AFTER` objects and the collector was
    on, one full collection follows. Nothing else of the collector's state changes (no
    object is frozen), and a caller that had turned the collector off keeps it off.
    """
    was_enabled = gc.isenabled()
    gc.disable()
    made = -gc.get_count()[0]
    try:
        yield
    finally:
        made += gc.get_count()[0]
        if was_enabled:
            gc.enable()
            if made > COLLECT_AFTER:
                gc.collect()


def build_frames(net: Network, model: AssemblyModel, rules: str) -> None:
    """Add to ``net`` (with the domain defined) the frames of every object, feature and relation of ``model``.

    ``rules`` is the rule set the ``dof`` slots simplify with. The relations are not
    checked again (the loader checked them).
    """
    tol = model.tolerance
    net.instance(SETTINGS, ("settings",), {
        "rules": {"value": [str(rules)]}, "linear": {"value": [tol.linear]},
        "angular": {"value": [tol.angular]}, "file": {"value": [model.file]}, "name": {"value": [model.name]},
    })
    # No transaction around the whole build: a file that fails is thrown away, and
    # an undo log of every change would only cost memory (and time, at 10,000 bodies).
    for obj in model.objects.values():
        _add_object(net, model, obj)
    for obj in model.objects.values():
        if obj.parent is not None:
            net.put(obj.name, "part_of", obj.parent)
            net.put(obj.parent, "parts", obj.name)
        if obj.is_assembly and obj.rigid:
            net.put(obj.name, "rigid", True)
    for relation in model.relations:
        add_relation(net, model, relation, check=False)
    for obj in model.objects.values():
        if obj.stationary:
            net.put(obj.name, "stationary", True)


def _matrix_value(m: np.ndarray) -> tuple[tuple[float, ...], ...]:
    return tuple(tuple(float(x) for x in row) for row in np.asarray(m))


def _vector_value(v: np.ndarray) -> tuple[float, ...]:
    return tuple(float(x) for x in v)


def _add_object(net: Network, model: AssemblyModel, obj: ObjectModel) -> None:
    slots: dict[str, dict[str, object]] = {"pose": {"value": [_matrix_value(model.body2world[obj.name])]}}
    if obj.size is not None:
        slots["size"] = {"value": [tuple(obj.size)]}
    if obj.radius is not None:
        slots["radius"] = {"value": [obj.radius]}
    if obj.length is not None:
        slots["length"] = {"value": [obj.length]}
    net.instance(obj.name, (obj.shape,), slots)
    for feature in obj.features.values():
        _add_feature(net, feature, obj.shape)
        net.put(obj.name, "features", feature.ref)


def _add_feature(net: Network, f: Feature, shape: str) -> None:
    slots: dict[str, dict[str, object]] = {
        "of": {"value": [f.object]},
        "at": {"value": [_vector_value(f.origin)]},
    }
    if f.builtin:
        kind = builtin_kind(shape, f.name)  # directions inherited from the shape's kind
    else:
        kind = f.kind
        slots["axis"] = {"value": [_vector_value(f.axis)]}
        slots["xdir"] = {"value": [_vector_value(f.xdir)]}
    for name in ("extent", "rect"):
        if getattr(f, name) is not None:
            slots[name] = {"value": [tuple(getattr(f, name))]}
    for name in ("radius", "depth", "length"):
        if getattr(f, name) is not None:
            slots[name] = {"value": [getattr(f, name)]}
    if f.through:
        slots["through"] = {"value": [True]}
    net.instance(f.ref, (kind,), slots)
