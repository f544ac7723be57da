"""Writing a knowledge base back as a model: the file's geometry with the frames' state.

- :func:`to_model` -- the :class:`~kr.model.assembly.AssemblyModel` that
  :func:`kr.model.writer.dump_assembly` writes and that loads to the same state: the
  poses, stationary and rigid flags and relations from the frames, everything else
  (shapes, sizes, features) from the model the knowledge base was built from.
- :func:`relation_model` -- one relation frame as a
  :class:`~kr.model.assembly.Relation`.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace

import numpy as np

from frames import Network
from kr.geometry.gears import COUPLINGS
from kr.geometry.transforms import invert_transform
from kr.kb.domain import relation_kind
from kr.kb.joints import joint_of
from kr.kb.relations import coupling_relation, relation_names
from kr.model.assembly import AssemblyModel, ObjectModel, Relation
from kr.model.tasks import Task

__all__ = ["to_model", "relation_model"]


def to_model(net: Network, model: AssemblyModel, tasks: Iterable[Task] | None = None) -> AssemblyModel:
    """``model`` with the poses, flags and relations the frames of ``net`` hold now.

    ``tasks`` are the tasks to keep (default: the model's); a caller that ran some
    passes the ones not carried out, so the saved file does not run them again.
    """
    world = {name: np.array(net.get1(name, "pose"), dtype=np.float64) for name in model.objects}
    objects: dict[str, ObjectModel] = {}
    for name, obj in model.objects.items():
        body2parent = obj.body2parent
        if not (np.array_equal(world[name], model.body2world[name])
                and (obj.parent is None or np.array_equal(world[obj.parent], model.body2world[obj.parent]))):
            # Recomputed only for what moved: the product carries rounding noise, and a
            # pose the file wrote must come back as written.
            parent2world = world[obj.parent] if obj.parent is not None else np.eye(4)
            body2parent = invert_transform(parent2world) @ world[name]
        objects[name] = replace(obj, body2parent=body2parent,
                                stationary=bool(net.get1(name, "stationary")),
                                rigid=bool(net.get1(name, "rigid")) if obj.is_assembly else obj.rigid)
    relations = tuple(relation_model(net, rel) for rel in relation_names(net))
    return replace(model, objects=objects, relations=relations, body2world=world,
                   tasks=model.tasks if tasks is None else tuple(tasks))


def relation_model(net: Network, rel: str) -> Relation:
    """The relation frame ``rel`` as the model's :class:`~kr.model.assembly.Relation`."""
    first, second = net.get1(rel, "first"), net.get1(rel, "second")
    kind = relation_kind(net, rel)
    if kind in COUPLINGS:
        return coupling_relation(net, rel)
    if kind == "joint":  # at its value now
        return Relation(kind, first, second, owner=net.get1(rel, "owner", None),
                        listed_in=net.get1(rel, "listed_in", None), joint=joint_of(net, rel))
    return Relation(kind, first, second, fit=net.get1(rel, "fit_kind") if kind == "fit" else None,
                    pitch=net.get1(rel, "pitch") if kind == "thread" else None, owner=net.get1(rel, "owner", None),
                    listed_in=net.get1(rel, "listed_in", None),
                    clearance=net.get1(rel, "clearance", None) if kind in ("fit", "thread") else None)
