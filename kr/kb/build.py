"""Building the frames of a knowledge base from a validated model, and loading fast.

- :func:`build_frames` -- the settings frame :data:`~kr.kb.domain.SETTINGS`, one
  instance frame per object and feature, the part-of links, one relation frame per
  relation with its constraint frames, then the stationary flags with theirs; in one
  bulk load of the network (:mod:`frames.bulk`), which costs a fraction of putting
  each value, and whose result is frame for frame what :func:`build_frames_by_put`
  makes.
- :func:`build_frames_by_put` -- the same, put by put, with the domain's demons
  making the constraint frames: the definition of the build, and its test's reference.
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
from typing import Any

import numpy as np

from frames import FrameWriter, Network
from kr.dof.contacts import against_code
from kr.geometry.features import Feature
from kr.geometry.gears import COUPLINGS
from kr.kb.domain import SETTINGS, builtin_kind, define_kinds, map_relation, map_stationary
from kr.kb.joints import JOINT_CODES
from kr.kb.relations import add_relation, relation_frame
from kr.model.assembly import AssemblyModel, ObjectModel

__all__ = ["build_frames", "build_frames_by_put", "collector_paused", "COLLECT_AFTER"]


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
    checked again (the loader checked them). One bulk load (:mod:`frames.bulk`): no
    demon fires, so the build makes what the domain's demons would have made itself
    (:func:`~kr.kb.domain.map_relation`, :func:`~kr.kb.domain.map_stationary`); the
    network is the one :func:`build_frames_by_put` makes, frame for frame and edge for
    edge (``tests/kr/kb/test_build_bulk.py``). The other demons a load would fire have
    nothing to do yet: ``group-changed`` drops cached DOF answers (there are none), and
    ``pose-moved`` tells the broad phase of a body's first pose, which it reads at its
    first use anyway. The kinds a sphere or a curved contact needs are defined first.
    """
    _define_kinds(net, model)
    with net.bulk() as load:
        _add_settings(load, model, rules)
        _add_objects(load, model)
        for order, relation in enumerate(model.relations):
            name, kind, slots = relation_frame(net, relation, order)
            load.instance(name, (kind,), slots)
            load.put(name, "holds", True)
            map_relation(net, name, load)
        if model.relations:
            load.put(SETTINGS, "next_order", len(model.relations))
        for obj in model.objects.values():
            if obj.stationary:
                load.put(obj.name, "stationary", True)
                map_stationary(obj.name, load)


def build_frames_by_put(net: Network, model: AssemblyModel, rules: str) -> None:
    """The frames of :func:`build_frames` made put by put, every demon firing.

    Slower: the definition the bulk build is held to.
    """
    _define_kinds(net, model)
    _add_settings(net, model, rules)
    _add_objects(net, model)
    for relation in model.relations:
        add_relation(net, model, relation, check=False)
    for obj in model.objects.values():
        if obj.stationary:
            net.put(obj.name, "stationary", True)


def _define_kinds(net: Network, model: AssemblyModel) -> None:
    """The kinds the model's spheres and curved contacts need (:func:`~kr.kb.domain.define_kinds`)."""
    codes = {against_code(model.feature(r.first), model.feature(r.second)) for r in model.relations
             if r.kind == "against"}
    joints = {r.joint.kind for r in model.relations if r.joint is not None}
    define_kinds(net, {o.shape for o in model.objects.values()}, codes | {JOINT_CODES[k] for k in joints},
                 sorted(joints), sorted({r.kind for r in model.relations if r.kind in COUPLINGS}))


def _add_settings(out: FrameWriter, model: AssemblyModel, rules: str) -> None:
    tol = model.tolerance
    out.instance(SETTINGS, ("settings",), {
        "rules": {"value": [str(rules)]}, "linear": {"value": [tol.linear]},
        "angular": {"value": [tol.angular]}, "file": {"value": [model.file]}, "name": {"value": [model.name]},
    })


def _add_objects(out: FrameWriter, model: AssemblyModel) -> None:
    """Every object and its features, then which is part of which (no demon has anything to do)."""
    shared = _Shared()
    for obj in model.objects.values():
        _add_object(out, model, obj, shared)
    for obj in model.objects.values():
        if obj.parent is not None:
            out.put(obj.name, "part_of", obj.parent)
            out.put(obj.parent, "parts", obj.name)
        if obj.is_assembly and obj.rigid:
            out.put(obj.name, "rigid", True)


class _Shared:
    """Equal vectors and matrix rows given as one tuple (kept by their exact bits): a grid's
    blocks have the same pin, faces of the same size and poses on a few rows, and each
    tuple of floats costs about 130 bytes a frame (1.3 GB at 100,000 bodies)."""

    def __init__(self) -> None:
        self.vectors: dict[bytes, tuple[float, ...]] = {}

    def vector(self, v: Any) -> tuple[float, ...]:
        arr = np.asarray(v, dtype=np.float64)
        key = arr.tobytes()
        found = self.vectors.get(key)
        if found is None:
            found = self.vectors[key] = tuple(arr.tolist())
        return found

    def matrix(self, m: np.ndarray) -> tuple[tuple[float, ...], ...]:
        return tuple(self.vector(row) for row in np.asarray(m, dtype=np.float64))


def _add_object(out: FrameWriter, model: AssemblyModel, obj: ObjectModel, shared: _Shared) -> None:
    slots: dict[str, dict[str, object]] = {"pose": {"value": [shared.matrix(model.body2world[obj.name])]}}
    if obj.size is not None:
        slots["size"] = {"value": [shared.vector(obj.size)]}
    if obj.radius is not None:
        slots["radius"] = {"value": [obj.radius]}
    if obj.length is not None:
        slots["length"] = {"value": [obj.length]}
    out.instance(obj.name, (obj.shape,), slots)
    for feature in obj.features.values():
        _add_feature(out, feature, obj.shape, shared)
        out.put(obj.name, "features", feature.ref)


def _add_feature(out: FrameWriter, f: Feature, shape: str, shared: _Shared) -> None:
    slots: dict[str, dict[str, object]] = {
        "of": {"value": [f.object]},
        "at": {"value": [shared.vector(f.origin)]},
    }
    if f.builtin and not f.is_curved:
        kind = builtin_kind(shape, f.name)  # directions inherited from the shape's kind
    else:
        kind = f.kind
        slots["axis"] = {"value": [shared.vector(f.axis)]}
        slots["xdir"] = {"value": [shared.vector(f.xdir)]}
    if f.is_curved:  # a cylinder's side, a sphere's surface: a face that says what it is
        slots["surface"] = {"value": [f.surface]}
        slots["builtin"] = {"value": [True]}
    for name in ("extent", "rect"):
        if getattr(f, name) is not None:
            slots[name] = {"value": [shared.vector(getattr(f, name))]}
    for name in ("radius", "depth", "length"):
        if getattr(f, name) is not None:
            slots[name] = {"value": [getattr(f, name)]}
    if f.through:
        slots["through"] = {"value": [True]}
    out.instance(f.ref, (kind,), slots)
