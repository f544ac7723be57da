"""The assembly knowledge base: a loaded assembly file as a network of frames.

- :class:`KnowledgeBase` -- built from an :class:`~kr.model.assembly_file.AssemblyModel`
  (``KnowledgeBase(model)``, :meth:`KnowledgeBase.load`); answers what a body
  or a set of bodies can still do (:meth:`~KnowledgeBase.dof`), gives the contact graph
  the group and cooperative-order searches run on, and writes itself back as a model
  (:meth:`~KnowledgeBase.to_model`) that loads to the same state.
- :class:`DofAnswer` -- the answer to a DOF question, with everything ``--explain`` shows.

Every object, feature, relation and constraint is an instance frame; the demons of
:mod:`kr.kb.domain` map relations to constraints and compute ``dof`` on demand. The model
is kept only for what frames do not change: shapes, sizes and features.
"""

from __future__ import annotations

import gc
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path

import networkx as nx
import numpy as np

from frames import Network
from kr.dof.constraints import Constraint
from kr.dof.simplify import Simplification
from kr.errors import RelationError, UnknownBodyError, UnknownRelationError
from kr.geometry.collision import solid_from_object
from kr.geometry.features import Feature, PlacedFeature, place
from kr.geometry.relation_check import check_relation
from kr.geometry.transforms import invert_transform
from kr.kb.domain import (
    RELATION_FRAMES,
    SETTINGS,
    ancestors,
    builtin_kind,
    define_domain,
    domain_registry,
    group_members,
    is_stationary,
    relation_kind,
    relation_name,
    rules_of,
    simplify_constraints,
    tolerance_of,
    world_constraints,
)
from kr.model.assembly_file import AssemblyModel, ObjectModel, Relation, Task, load_assembly, parse_assembly
from kr.search.contact_tree import TreeNode, contact_tree
from kr.search.cooperative import cooperative_order

__all__ = ["KnowledgeBase", "DofAnswer"]

#: Above this many new objects, a loaded knowledge base is moved out of the collector's sight.
_FREEZE_ABOVE = 200_000


@contextmanager
def _collector_paused() -> Iterator[None]:
    """Pause the cyclic garbage collector while a file becomes frames.

    Loading allocates hundreds of thousands of small tuples that all stay alive; each
    automatic collection would scan them all again, which doubled the load time of a
    10,000-body file, and the first collection after loading would still scan them all
    once (a second at 10,000 bodies). So a large load ends with ``gc.freeze()``: what
    it built is long-lived by nature and later collections skip it. (Frozen objects are
    still freed by reference counting; only cyclic garbage among them would stay.)
    """
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if gc.get_count()[0] > _FREEZE_ABOVE:
            gc.freeze()
        if was_enabled:
            gc.enable()


def _matrix_value(m: np.ndarray) -> tuple[tuple[float, ...], ...]:
    return tuple(tuple(float(x) for x in row) for row in np.asarray(m))


def _vector_value(v: np.ndarray) -> tuple[float, ...]:
    return tuple(float(x) for x in v)


@dataclass(frozen=True)
class DofAnswer:
    """What a set of bodies moving together can still do.

    ``bodies`` as asked; ``members`` every object that moves with them (attached
    groups, parts of assemblies); ``relations`` the relations with outside bodies that
    constrain them; ``constraints`` those relations' constraints in world coordinates;
    ``simplification`` the rule set's run over them.
    """

    bodies: tuple[str, ...]
    members: tuple[str, ...]
    relations: tuple[str, ...]
    constraints: tuple[Constraint, ...]
    simplification: Simplification

    @property
    def result(self) -> Constraint:
        """The simplified constraint."""
        return self.simplification.result

    def to_json(self) -> dict[str, object]:
        """The ``kr dof --json`` document (../shared/spec/cli.md), plus ``members``."""
        data: dict[str, object] = {"bodies": list(self.bodies)}
        data.update(self.result.to_json())
        data["rules"] = self.simplification.rules
        data["members"] = list(self.members)
        if self.result.code == "UNRESOLVED":
            data["remaining"] = [c.to_json() for c in self.simplification.remaining]
        return data


class KnowledgeBase:
    """A loaded assembly: frames in a semantic network, with the model's geometry.

    Parameters
    ----------
    model
        The validated assembly file.
    rules
        The rule set ``dof`` simplifies with: a shipped name or a path.
    """

    def __init__(self, model: AssemblyModel, rules: str = "default") -> None:
        self.model = model
        self._radii: tuple[tuple[str, ...], np.ndarray] | None = None
        self._centres: np.ndarray | None = None  # rows as primitive_radii() names them
        self._index: dict[str, int] | None = None
        self._moved: set[str] = set()  # bodies whose row may be stale
        self.net = Network(domain_registry(self._moved.add))
        self.net.on_rollback(self._forget_centres)
        define_domain(self.net)
        self._build(rules)

    @classmethod
    def load(cls, path: str | Path, rules: str = "default") -> KnowledgeBase:
        """Load the assembly file at ``path``; :class:`~kr.errors.LoadError` lists every problem."""
        with _collector_paused():
            return cls(load_assembly(path), rules)

    @classmethod
    def from_text(cls, text: str, file: str = "<string>", rules: str = "default") -> KnowledgeBase:
        """Load an assembly from ``text`` (``file`` names it in error messages)."""
        with _collector_paused():
            return cls(parse_assembly(text, file), rules)

    # ------------------------------------------------------------------ building
    def _build(self, rules: str) -> None:
        net, model = self.net, self.model
        tol = model.tolerance
        net.instance(SETTINGS, ("settings",), {
            "rules": {"value": [str(rules)]}, "linear": {"value": [tol.linear]},
            "angular": {"value": [tol.angular]}, "file": {"value": [model.file]}, "name": {"value": [model.name]},
        })
        # No transaction around the whole build: a file that fails is thrown away, and
        # an undo log of every change would only cost memory (and time, at 10,000 bodies).
        for obj in model.objects.values():
            self._add_object(obj)
        for obj in model.objects.values():
            if obj.parent is not None:
                net.put(obj.name, "part_of", obj.parent)
                net.put(obj.parent, "parts", obj.name)
            if obj.is_assembly and obj.rigid:
                net.put(obj.name, "rigid", True)
        for relation in model.relations:
            self.add_relation(relation, check=False)  # the loader checked it
        for obj in model.objects.values():
            if obj.stationary:
                net.put(obj.name, "stationary", True)

    def _add_object(self, obj: ObjectModel) -> None:
        net = self.net
        slots: dict[str, dict[str, object]] = {"pose": {"value": [_matrix_value(self.model.body2world[obj.name])]}}
        if obj.size is not None:
            slots["size"] = {"value": [tuple(obj.size)]}
        if obj.radius is not None:
            slots["radius"] = {"value": [obj.radius]}
        if obj.length is not None:
            slots["length"] = {"value": [obj.length]}
        net.instance(obj.name, (obj.shape,), slots)
        for feature in obj.features.values():
            self._add_feature(feature, obj.shape)
            net.put(obj.name, "features", feature.ref)

    def _add_feature(self, f: Feature, shape: str) -> None:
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
        self.net.instance(f.ref, (kind,), slots)

    def add_relation(self, relation: Relation, order: int | None = None, *, check: bool = True) -> str:
        """Add ``relation`` as a frame and map it to constraints; return the frame's name.

        Raises :class:`RelationError` (and changes nothing) when the relation does not
        hold in the current poses, saying by how much it misses.
        """
        net = self.net
        if check:
            misses = self._misses(relation.kind, relation.first, relation.second, relation.pitch)
            if misses:
                raise RelationError(f"{relation} does not hold: " + "; ".join(misses))
        kind = relation.fit if relation.kind == "fit" else relation.kind
        name = relation_name(relation.kind, relation.first, relation.second)
        a, b = relation.objects
        slots: dict[str, dict[str, object]] = {
            "first": {"value": [relation.first]}, "second": {"value": [relation.second]},
            "bodies": {"value": [a, b]},
            "order": {"value": [self._next_order() if order is None else order]},
        }
        owner = relation.owner if relation.owner is not None else self._owner(a, b)
        if owner is not None:
            slots["owner"] = {"value": [owner]}
        if relation.listed_in is not None:
            slots["listed_in"] = {"value": [relation.listed_in]}
        if relation.pitch is not None:
            slots["pitch"] = {"value": [relation.pitch]}
        with net.transaction():
            net.instance(name, (RELATION_FRAMES[kind],), slots)
            net.put(name, "holds", True)
        return name

    def _owner(self, a: str, b: str) -> str | None:
        """The innermost assembly holding both objects: a relation between its parts is its own."""
        around_b = set(ancestors(self.net, b))
        return next((x for x in ancestors(self.net, a) if x in around_b), None)

    def _next_order(self) -> int:
        """The next relation's place in the order relations are listed and saved."""
        order = self.net.get1(SETTINGS, "next_order")
        self.net.set(SETTINGS, "next_order", [order + 1])
        return order

    def remove_relation(self, name: str) -> None:
        """Dissolve the relation frame ``name``: its constraints go, then the frame."""
        if name not in self.net or not self.net.isa(name, "relation") or self.net.is_generic(name):
            raise UnknownRelationError(f"{self.model.file}: no relation {name!r} (relations: {', '.join(self.relations())})")
        with self.net.transaction():
            self.net.remove(name, "holds", True)
            self.net.delete(name)

    # ------------------------------------------------------------------ reading
    @property
    def rules(self) -> str:
        """The rule set ``dof`` uses."""
        return rules_of(self.net)

    def objects(self) -> tuple[str, ...]:
        """Every object, in file order (assemblies before their parts)."""
        return tuple(self.model.objects)

    def relations(self) -> tuple[str, ...]:
        """Every relation frame, in the order they were added."""
        found = [n for n in self.net.frames_of_kind("relation") if not self.net.is_generic(n)]
        return tuple(sorted(found, key=lambda n: self.net.get1(n, "order")))

    def relations_of(self, name: str) -> tuple[str, ...]:
        """The relation frames involving object ``name`` (those linking to it by ``bodies``), oldest first."""
        self.check_body(name)
        found = [rel for rel, _, key in self.net.graph.in_edges(name, keys=True) if key == "bodies"]
        return tuple(sorted(found, key=lambda n: self.net.get1(n, "order")))

    def relation_misses(self, rel: str) -> list[str]:
        """By how much the relation frame ``rel`` misses in the current poses ([] when it holds)."""
        net = self.net
        kind = relation_kind(net, rel)
        return self._misses(kind, net.get1(rel, "first"), net.get1(rel, "second"),
                            net.get1(rel, "pitch") if kind == "thread" else None)

    def _misses(self, kind: str, first: str, second: str, pitch: float | None) -> list[str]:
        if kind == "attached":
            return []  # no geometry to hold: attached bodies just move together
        return check_relation(kind, self.placed(first), self.placed(second), tolerance_of(self.net), pitch)

    def check_body(self, name: str) -> None:
        """Raise :class:`UnknownBodyError` unless ``name`` is an object of the assembly."""
        if name not in self.model.objects:
            known = ", ".join(self.model.objects)
            raise UnknownBodyError(f"{self.model.file}: unknown object {name!r} (objects: {known})")

    def pose(self, name: str) -> np.ndarray:
        """The world pose (body2world) of object ``name``."""
        self.check_body(name)
        return np.array(self.net.get1(name, "pose"), dtype=np.float64)

    def placed(self, ref: str) -> PlacedFeature:
        """The feature ``OBJECT.FEATURE`` with its world frame from the object's current pose."""
        feature = self.model.feature(ref)
        return place(feature, self.pose(feature.object))

    def dof(self, bodies: str | tuple[str, ...] | list[str], rules: str | None = None, *,
            trace: bool = True) -> DofAnswer:
        """What ``bodies`` moving together can still do, simplified with ``rules`` (default: the KB's set).

        Computed on the spot, with everything ``kr dof --explain`` shows (the firings only
        with ``trace``); a body's ``dof`` slot (:meth:`dof_slot`) holds the same answer
        cached by the frames.
        """
        asked = (bodies,) if isinstance(bodies, str) else tuple(bodies)
        for name in asked:
            self.check_body(name)
        members = group_members(self.net, asked)
        constraints = tuple(world_constraints(self.net, members))
        simplification = simplify_constraints(self.net, constraints, rules, trace=trace)
        relations = tuple(dict.fromkeys(c.source for c in constraints if c.source != "stationary"))
        return DofAnswer(asked, tuple(sorted(members)), relations, constraints, simplification)

    def dof_slot(self, body: str) -> dict[str, object]:
        """The body's ``dof`` slot (computed by its if-needed demon, then cached)."""
        self.check_body(body)
        return self.net.get1(body, "dof")

    def primitive_radii(self) -> tuple[tuple[str, ...], np.ndarray]:
        """The primitive bodies and the radius of the sphere about each centre that holds it.

        Shapes never change, so this is computed once (the drivers' broad phase).
        """
        if self._radii is None:
            names = tuple(n for n, o in self.model.objects.items() if not o.is_assembly)
            identity = np.eye(4)
            radii = np.array([solid_from_object(self.model.objects[n], identity).bounding_radius for n in names])
            self._radii = (names, radii)
        return self._radii

    def primitive_centres(self) -> np.ndarray:
        """The world positions of the primitives' reference points, rows as :meth:`primitive_radii` names them.

        Kept between calls: the ``pose-moved`` demon notes each body that moves, and only
        those rows are read again (a rollback, which restores poses without demons,
        makes every row be read again). So the drivers' broad phase costs what moved.
        """
        names, _ = self.primitive_radii()
        get1 = self.net.get1
        if self._centres is None:
            self._centres = np.array([[p[0][3], p[1][3], p[2][3]] for p in (get1(n, "pose") for n in names)],
                                     dtype=np.float64)
        elif self._moved:
            index = self.primitive_index()
            for name in self._moved:
                if name in index:
                    p = get1(name, "pose")
                    self._centres[index[name]] = (p[0][3], p[1][3], p[2][3])
        self._moved.clear()
        return self._centres

    def primitive_index(self) -> dict[str, int]:
        """Each primitive's row in :meth:`primitive_radii` and :meth:`primitive_centres`."""
        if self._index is None:
            self._index = {n: i for i, n in enumerate(self.primitive_radii()[0])}
        return self._index

    def _forget_centres(self) -> None:
        self._centres = None
        self._moved.clear()

    def is_stationary(self, name: str) -> bool:
        """Is object ``name``, or an assembly it is a part of, declared stationary?"""
        self.check_body(name)
        return is_stationary(self.net, name)

    def stationary(self) -> tuple[str, ...]:
        """The objects declared stationary."""
        return tuple(n for n in self.model.objects if self.net.get1(n, "stationary"))

    def contact_graph(self) -> nx.MultiGraph:
        """Primitive bodies joined by their relations (edge ``kind``), parts of a rigid assembly by ``rigid``.

        Assemblies are not nodes: their parts are. The graph is built from the relation
        frames each time it is asked for, so it is never out of step with them.
        """
        graph = nx.MultiGraph()
        graph.add_nodes_from(n for n, o in self.model.objects.items() if not o.is_assembly)
        for rel in self.relations():
            self._add_relation_edges(graph, rel)
        for name, obj in self.model.objects.items():
            if obj.is_assembly and self.net.get1(name, "rigid"):
                parts = self._primitives_of(name)
                graph.add_edges_from(zip(parts, parts[1:]), kind="rigid", relation=name)
        return graph

    def search_graph(self, body: str, radius: int | None = None) -> nx.MultiGraph:
        """The contact graph the cooperative search from ``body`` runs on.

        The whole graph (``radius`` None) or the neighbourhood within ``radius`` steps
        (:meth:`neighbourhood_graph`); either way everything that moves with ``body``,
        the parts of a mechanism named as one body included, is joined into one group
        (``rigid`` edges), so the search treats it as one node, as ``dof`` does.
        """
        graph = self.contact_graph() if radius is None else self.neighbourhood_graph(body, radius)
        own = self.moving_with(body)
        graph.add_edges_from(zip(own, own[1:]), kind="rigid", relation=body)
        return graph

    def cooperative_order(self, body: str, *, max_size: int | None = None, limit: int | None = None,
                          radius: int | None = None) -> Iterator[tuple[str, ...]]:
        """The sets of bodies to try moving with ``body``, fewest first (paper 8.2, Fig. 17).

        ``radius`` bounds the search to that neighbourhood (the drivers' bounded search);
        stationary bodies end the search along their path.
        """
        graph = self.search_graph(body, radius)
        stationary = [n for n in graph if self.is_stationary(n)]
        return cooperative_order(graph, self.moving_with(body)[0], stationary, max_size, limit)

    def contact_tree(self, body: str, max_depth: int | None = None) -> TreeNode:
        """The contact graph from ``body`` expanded to a tree (paper Fig. 18)."""
        graph = self.search_graph(body)
        stationary = [n for n in graph if self.is_stationary(n)]
        return contact_tree(graph, self.moving_with(body)[0], stationary, max_depth)

    def moving_with(self, body: str) -> tuple[str, ...]:
        """The primitive bodies that move when ``body`` moves, ``body``'s own first."""
        self.check_body(body)
        first = self._primitives_of(body)
        others = sorted(n for n in group_members(self.net, (body,))
                        if not self.model.objects[n].is_assembly and n not in first)
        return (*first, *others)

    def neighbourhood_graph(self, body: str, radius: int) -> nx.MultiGraph:
        """The contact graph of the primitives within ``radius`` steps of ``body``.

        Found by walking the semantic network (each body's relation frames are the
        frames linking to it by ``bodies``), so its cost depends on the neighbourhood,
        not on the assembly. A step goes from an attached group (bodies attached to each
        other, parts of a rigid assembly: one node of the cooperative search) to the
        groups in contact with it; stationary bodies are reached but not walked through
        (the search ends there, and a floor touches everything). So every connected set
        of at most ``radius + 1`` groups containing ``body``'s lies in it, with the
        contacts among its members.
        """
        start = self.moving_with(body)
        graph = nx.MultiGraph()
        graph.add_nodes_from(start)
        seen: set[str] = set(start)
        done: set[str] = set()  # relation frames and rigid assemblies whose edges are in
        level = list(start)
        for step in range(radius + 2):
            reached: list[str] = []
            for primitive in level:
                walk = step <= radius and not (self.is_stationary(primitive) and primitive not in start)
                reached += self._edges_of(graph, primitive, done, contacts=walk)
            # A group reached is reached whole: its members join the same level.
            grown: list[str] = []
            for name in dict.fromkeys(reached):
                for member in (name, *group_members(self.net, (name,))):
                    if member not in seen and not self.model.objects[member].is_assembly:
                        seen.add(member)
                        grown.append(member)
            graph.add_nodes_from(grown)
            level = grown
        return graph

    def _edges_of(self, graph: nx.MultiGraph, primitive: str, done: set[str], *, contacts: bool) -> list[str]:
        """Add the edges of ``primitive``'s relations (only attached ones unless ``contacts``)
        and of its rigid assemblies to ``graph``; return the bodies at their other ends."""
        reached: list[str] = []
        for holder in (primitive, *ancestors(self.net, primitive)):
            if contacts:
                rels = [rel for rel, _, key in self.net.graph.in_edges(holder, keys=True) if key == "bodies"]
            else:
                # Only the attachments, found from the body's side: a stationary floor may
                # have thousands of contacts, which are not walked.
                rels = [name for other in self.net.get(holder, "attached_to")
                        for name in (relation_name("attached", holder, other), relation_name("attached", other, holder))
                        if name in self.net]
            for rel in rels:
                if rel not in done:
                    done.add(rel)
                    reached += self._add_relation_edges(graph, rel)
            if holder != primitive and holder not in done and self.net.get1(holder, "rigid"):
                done.add(holder)
                parts = self._primitives_of(holder)
                graph.add_edges_from(zip(parts, parts[1:]), kind="rigid", relation=holder)
                reached += parts
        return reached

    def _add_relation_edges(self, graph: nx.MultiGraph, rel: str) -> list[str]:
        net = self.net
        a, b = net.get(rel, "bodies")
        kind = relation_kind(net, rel)
        xs, ys = self._primitives_of(a), self._primitives_of(b)
        for x in xs:
            for y in ys:
                graph.add_edge(x, y, kind=kind, relation=rel)
        return [*xs, *ys]

    def _primitives_of(self, name: str) -> list[str]:
        obj = self.model.objects[name]
        if not obj.is_assembly:
            return [name]
        return [p for p in self.model.members(name) if not self.model.objects[p].is_assembly]

    def primitives_of(self, names: tuple[str, ...] | list[str]) -> tuple[str, ...]:
        """The primitive bodies among ``names``, assemblies replaced by their parts."""
        out: dict[str, None] = {}
        for name in names:
            self.check_body(name)
            out.update(dict.fromkeys(self._primitives_of(name)))
        return tuple(out)

    # ------------------------------------------------------------------ writing back
    def to_model(self, tasks: tuple[Task, ...] | None = None) -> AssemblyModel:
        """The knowledge base as a model: the file's geometry, the frames' poses and relations.

        ``tasks`` are the tasks to keep (default: the file's, as loaded); a caller that ran
        some passes the ones not carried out, so the saved file does not run them again.
        """
        net, model = self.net, self.model
        world = {name: np.array(net.get1(name, "pose"), dtype=np.float64) for name in model.objects}
        objects = {}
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
        relations = tuple(self._relation_model(rel) for rel in self.relations())
        return replace(model, objects=objects, relations=relations, body2world=world,
                       tasks=model.tasks if tasks is None else tuple(tasks))

    def _relation_model(self, rel: str) -> Relation:
        net = self.net
        first, second = net.get1(rel, "first"), net.get1(rel, "second")
        kind = relation_kind(net, rel)
        return Relation(kind, first, second, fit=net.get1(rel, "fit_kind") if kind == "fit" else None,
                        pitch=net.get1(rel, "pitch") if kind == "thread" else None, owner=net.get1(rel, "owner", None),
                        listed_in=net.get1(rel, "listed_in", None))
