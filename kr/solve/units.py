"""What the solver moves: units, the rigid groups of objects that keep their relative poses.

- :class:`Unit` -- one group: its objects (a primitive body, or a rigid assembly with
  everything inside it, joined with whatever is attached to them), how much of its pose
  is known (:data:`FIXED`, :data:`GIVEN`, :data:`ROUGH`, :data:`UNKNOWN`), each object's
  pose relative to the unit, and a length that turns its rotations into distances.
- :class:`Units` -- every unit of a model, the unit of each object, the relations
  between units (the contact graph the solver walks) and those inside one unit.
- :func:`units_of` -- the units of an :class:`~kr.model.assembly.AssemblyModel`.

Why units and not objects: a part of a rigid assembly, or an object attached to another,
may not move alone, so a pose found for it must be one for its whole group. A
non-rigid assembly is no unit: its parts are, and its own pose stays as written.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import networkx as nx
import numpy as np

from kr.geometry.gears import COUPLINGS
from kr.geometry.transforms import invert_transform
from kr.model.assembly import AssemblyModel, ObjectModel, Relation
from kr.search.groups import attached_groups

__all__ = ["Unit", "Units", "units_of", "FIXED", "GIVEN", "ROUGH", "UNKNOWN", "pose_state"]

#: A unit that never moves: something in it is stationary.
FIXED = "fixed"
#: A unit whose pose the file gives: an anchor while placing, moved only to close what fails.
GIVEN = "given"
#: A unit whose pose is a rough guess (``rough: true``): a start, moved as little as possible.
ROUGH = "rough"
#: A unit with no pose (``pose: solve``): placed from its relations.
UNKNOWN = "unknown"


def pose_state(obj: ObjectModel) -> str:
    """``"given"``, ``"rough"`` or ``"unknown"``: how much of an object's own pose its file gives."""
    return obj.pose_state


@dataclass
class Unit:
    """One rigid group: ``name`` (its first object), ``objects`` (file order), ``state``, ``length``.

    ``object2unit`` is each object's pose in the unit's frame (the first object's body
    frame), fixed for good; ``start`` the unit's world pose before solving.
    """

    name: str
    objects: tuple[str, ...]
    state: str
    start: np.ndarray
    object2unit: Mapping[str, np.ndarray]
    length: float
    mark: object = None

    @property
    def movable(self) -> bool:
        """May the solver move it at all?"""
        return self.state != FIXED


@dataclass
class Units:
    """The units of a model and the relations between them (by index in ``model.relations``)."""

    units: dict[str, Unit]
    unit_of: dict[str, str]
    between: list[int] = field(default_factory=list)
    inside: list[int] = field(default_factory=list)
    touching: dict[str, list[int]] = field(default_factory=dict)

    def ends(self, relation: Relation) -> tuple[str, str]:
        """The units of a relation's two objects."""
        a, b = relation.objects
        return self.unit_of[a], self.unit_of[b]


def _root(model: AssemblyModel, name: str) -> str:
    """The object that carries ``name``: its outermost rigid assembly, or itself."""
    root = name
    parent = model.objects[name].parent
    while parent is not None:
        if model.objects[parent].rigid:
            root = parent
        parent = model.objects[parent].parent
    return root


def _is_stationary(model: AssemblyModel, name: str) -> bool:
    """Is ``name`` or any assembly it is part of stationary?"""
    obj: ObjectModel | None = model.objects[name]
    while obj is not None:
        if obj.stationary:
            return True
        obj = model.objects[obj.parent] if obj.parent is not None else None
    return False


def _half_extent(obj: ObjectModel) -> float:
    if obj.size is not None:
        return 0.5 * max(obj.size)
    if obj.radius is not None and obj.length is not None:
        return max(float(obj.radius), 0.5 * float(obj.length))
    return 0.0


def units_of(model: AssemblyModel, together: tuple[str, ...] = ("attached", "joint")) -> Units:
    """The units of ``model``: rigid groups joined by ``attached`` (where both poses are
    known), and the relations between them.

    ``together`` are the relation kinds whose two ends are one unit: attached bodies, and
    a joint's (its bodies' poses are given: a solve keeps a mechanism as it is, and no plan
    can make a joint, so a mechanism leaves and comes back whole)."""
    roots: dict[str, str] = {}
    for name, obj in model.objects.items():
        if obj.is_assembly and not obj.rigid:
            continue
        roots[name] = _root(model, name)
    # Attached objects move together: the attached groups of the roots, each headed by its
    # first root in file order.
    graph = nx.Graph()
    graph.add_nodes_from(dict.fromkeys(roots.values()))
    for rel in model.relations:
        if rel.kind not in together:
            continue
        a, b = (roots.get(o) for o in rel.objects)
        # An object with no pose has no pose relative to its partner to keep: it is placed
        # by its other relations, and the attachment holds wherever it ends.
        if a is None or b is None or UNKNOWN in (pose_state(model.objects[a]), pose_state(model.objects[b])):
            continue
        graph.add_edge(a, b, kind="attached")
    order = {r: i for i, r in enumerate(graph)}
    head_of = {r: min(group, key=order.__getitem__) for group in attached_groups(graph) for r in group}
    members: dict[str, list[str]] = {}
    for name, root in roots.items():
        members.setdefault(head_of[root], []).append(name)
    units: dict[str, Unit] = {}
    unit_of: dict[str, str] = {}
    for head, names in members.items():
        start = np.array(model.body2world[head], dtype=np.float64)
        inverse = invert_transform(start)
        heads = [r for r in dict.fromkeys(roots[n] for n in names)]
        states = [pose_state(model.objects[r]) for r in heads]
        if any(_is_stationary(model, n) for n in names):
            state = FIXED
        elif UNKNOWN in states:
            state = UNKNOWN
        elif ROUGH in states:
            state = ROUGH
        else:
            state = GIVEN
        length = max((_half_extent(model.objects[n]) for n in names), default=0.0)
        units[head] = Unit(head, tuple(names), state, start,
                           {n: inverse @ np.asarray(model.body2world[n], dtype=np.float64) for n in names},
                           max(length, 1.0e3 * model.tolerance.linear), model.objects[head].mark)
        for n in names:
            unit_of[n] = head
    # Objects of non-rigid assemblies belong to no unit; their parts do.
    result = Units(units, unit_of, touching={u: [] for u in units})
    for i, rel in enumerate(model.relations):
        if rel.kind in together or rel.kind in COUPLINGS:  # a gear places nothing: it couples turns
            continue
        ua, ub = result.ends(rel)
        if ua == ub:
            result.inside.append(i)
            continue
        result.between.append(i)
        result.touching[ua].append(i)
        result.touching[ub].append(i)
    return result
