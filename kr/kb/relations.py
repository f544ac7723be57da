"""Relation frames: adding, dissolving, listing and checking the relations of a knowledge base.

A relation is an instance frame of its kind (``against``, ``circular-fit``, ...,
``attached``) named by :func:`~kr.kb.domain.relation_name`. Putting ``holds: true`` on
it fires the ``map-relation`` demon, which makes its constraint frames; removing that
value fires ``unmap-relation``, which deletes them. Both happen inside a transaction, so
a relation refused half-way leaves the network as it was.

- :func:`add_relation` -- check a relation in the current poses, then add its frame.
- :func:`relation_frame` -- the name, kind and slots of a relation's frame (the bulk
  build makes it so too).
- :func:`remove_relation` -- dissolve a relation frame: its constraints go, then the frame.
- :func:`relation_names` -- every relation frame, in the order they were added.
- :func:`relations_of` -- the relation frames involving one object.
- :func:`relation_misses` -- by how much a relation frame misses in the current poses.
- :func:`misses` -- the same for a relation given by kind and features.
- :func:`coupling_relation` -- a gear or belt frame as the model's relation (its ratio and how it was meshed).
"""

from __future__ import annotations

from frames import Network
from kr.errors import RelationError, UnknownRelationError
from kr.geometry.gears import COUPLINGS
from kr.geometry.relation_check import check_relation
from kr.kb.bodies import check_body, placed
from kr.kb.domain import RELATION_FRAMES, SETTINGS, ancestors, define_kinds, relation_kind, relation_name, tolerance_of
from kr.kb.joints import JOINT_FRAMES, joint_misses, joint_slots
from kr.model.assembly import FIT_KINDS, AssemblyModel, Relation
from kr.model.relations import coupling_misses

__all__ = ["add_relation", "relation_frame", "remove_relation", "relation_names", "relations_of", "relation_misses",
           "misses", "coupling_relation"]


def add_relation(net: Network, model: AssemblyModel, relation: Relation, order: int | None = None, *,
                 check: bool = True) -> str:
    """Add ``relation`` as a frame and map it to constraints; return the frame's name.

    ``order`` is its place in the order relations are listed and saved (default: after
    every other). With ``check``, a relation that does not hold in the current poses is
    refused before anything changes.

    Raises
    ------
    RelationError
        If ``check`` and the relation misses (the message says by how much), or if a fit
        names no fit kind of :data:`~kr.model.assembly.FIT_KINDS`.
    """
    if check and relation.kind in COUPLINGS:
        missed = coupling_misses(relation, placed(net, model, relation.first), placed(net, model, relation.second),
                                 tolerance_of(net))
        if missed:
            raise RelationError(f"{relation} does not hold: " + "; ".join(missed))
    elif check and relation.kind != "joint":  # a joint holds where it is made: its value is measured from there
        clearance = model.clearance_of(relation) if relation.kind in ("fit", "thread") else None
        missed = misses(net, model, relation.kind, relation.first, relation.second, relation.pitch, clearance)
        if missed:
            raise RelationError(f"{relation} does not hold: " + "; ".join(missed))
    with net.transaction():
        if relation.joint is not None:
            define_kinds(net, joints=(relation.joint.kind,))
        if relation.kind in COUPLINGS:
            define_kinds(net, couplings=(relation.kind,))
        name, kind, slots = relation_frame(net, relation, _next_order(net) if order is None else order)
        net.instance(name, (kind,), slots)
        net.put(name, "holds", True)
    return name


def relation_frame(net: Network, relation: Relation, order: int) -> tuple[str, str, dict[str, dict[str, object]]]:
    """The frame ``relation`` is made as: its name, its kind's generic frame and its slots.

    ``order`` is its place among the relations. Putting ``holds: true`` on the frame
    afterwards maps it to constraints (:func:`~kr.kb.domain.map_relation`).

    Raises
    ------
    RelationError
        If a fit names no fit kind of :data:`~kr.model.assembly.FIT_KINDS`.
    """
    if relation.kind == "fit":
        if relation.fit not in FIT_KINDS:
            raise RelationError(f"{relation.first} fits {relation.second}: expected a fit kind "
                                f"({', '.join(FIT_KINDS)}), got {relation.fit!r}")
        kind = str(relation.fit)
    else:
        kind = relation.kind
    name = relation_name(relation.kind, relation.first, relation.second)
    a, b = relation.objects
    slots: dict[str, dict[str, object]] = {
        "first": {"value": [relation.first]}, "second": {"value": [relation.second]},
        "bodies": {"value": [a, b]},
        "order": {"value": [order]},
    }
    owner = relation.owner if relation.owner is not None else _owner(net, a, b)
    if owner is not None:
        slots["owner"] = {"value": [owner]}
    if relation.listed_in is not None:
        slots["listed_in"] = {"value": [relation.listed_in]}
    if relation.pitch is not None:
        slots["pitch"] = {"value": [relation.pitch]}
    if relation.clearance is not None:
        slots["clearance"] = {"value": [relation.clearance]}  # its own; else the file's holds
    if relation.joint is not None:
        slots.update(joint_slots(net, relation))
        return name, JOINT_FRAMES[relation.joint.kind], slots
    if relation.kind in COUPLINGS:
        slots["ratio"] = {"value": [relation.ratio]}
        if relation.meshed is not None:
            slots["meshed"] = {"value": [relation.meshed]}
        return name, relation.kind, slots
    return name, RELATION_FRAMES[kind], slots


def _owner(net: Network, a: str, b: str) -> str | None:
    """The innermost assembly holding both objects: a relation between its parts is its own."""
    around_b = set(ancestors(net, b))
    return next((x for x in ancestors(net, a) if x in around_b), None)


def _next_order(net: Network) -> int:
    """The next relation's place in the order relations are listed and saved."""
    order = net.get1(SETTINGS, "next_order")
    net.set(SETTINGS, "next_order", [order + 1])
    return order


def remove_relation(net: Network, model: AssemblyModel, name: str) -> None:
    """Dissolve the relation frame ``name``: its constraints go (``unmap-relation``), then the frame.

    Raises
    ------
    UnknownRelationError
        If ``name`` is not a relation frame of the knowledge base.
    """
    if name not in net or not net.isa(name, "relation") or net.is_generic(name):
        known = ", ".join(relation_names(net))
        raise UnknownRelationError(f"{model.file}: no relation {name!r} (relations: {known})")
    with net.transaction():
        net.remove(name, "holds", True)
        net.delete(name)


def relation_names(net: Network) -> tuple[str, ...]:
    """Every relation frame, in the order they were added."""
    found = [n for n in net.frames_of_kind("relation") if not net.is_generic(n)]
    return tuple(sorted(found, key=lambda n: net.get1(n, "order")))


def relations_of(net: Network, model: AssemblyModel, name: str) -> tuple[str, ...]:
    """The relation frames involving object ``name`` (those linking to it by ``bodies``), oldest first."""
    check_body(model, name)
    found = [rel for rel, _, key in net.graph.in_edges(name, keys=True) if key == "bodies"]
    return tuple(sorted(found, key=lambda n: net.get1(n, "order")))


def relation_misses(net: Network, model: AssemblyModel, rel: str) -> list[str]:
    """By how much the relation frame ``rel`` misses in the current poses ([] when it holds)."""
    kind = relation_kind(net, rel)
    if kind == "joint":
        return joint_misses(net, rel, tolerance_of(net))
    if kind in COUPLINGS:
        return coupling_misses(coupling_relation(net, rel), placed(net, model, net.get1(rel, "first")),
                               placed(net, model, net.get1(rel, "second")), tolerance_of(net))
    clearance = net.get1(rel, "clearance", model.clearance) if kind in ("fit", "thread") else None
    return misses(net, model, kind, net.get1(rel, "first"), net.get1(rel, "second"),
                  net.get1(rel, "pitch") if kind == "thread" else None, clearance)


def coupling_relation(net: Network, rel: str) -> Relation:
    """The gear or belt frame ``rel`` as the model's :class:`~kr.model.assembly.Relation`."""
    made = net.get1(rel, "meshed", None)
    meshed = None if made is None else (bool(made[0]), float(made[1]))
    return Relation(relation_kind(net, rel), net.get1(rel, "first"), net.get1(rel, "second"),
                    owner=net.get1(rel, "owner", None), listed_in=net.get1(rel, "listed_in", None),
                    ratio=net.get1(rel, "ratio"), meshed=meshed)


def misses(net: Network, model: AssemblyModel, kind: str, first: str, second: str,
           pitch: float | None, clearance: float | None = None) -> list[str]:
    """By how much a relation of ``kind`` between features ``first`` and ``second`` misses now ([] when it holds).

    ``clearance`` bounds how much larger a fit's or thread's hole may be than its shaft.
    """
    if kind == "attached":
        return []  # no geometry to hold: attached bodies just move together
    return check_relation(kind, placed(net, model, first), placed(net, model, second), tolerance_of(net), pitch,
                          clearance)
