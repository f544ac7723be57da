"""The contact graph of a knowledge base, and the graphs the searches of paper 8.2 run on.

Nodes are primitive bodies (an assembly is not a node: its parts are); each relation
frame gives an edge between the primitives of its two objects, with the relation's
``kind`` and frame name (``relation``); the parts of a rigid assembly are chained by
``rigid`` edges. :mod:`kr.search` reads ``attached`` and ``rigid`` edges as joining
bodies into one attached group.

- :func:`contact_graph` -- the whole graph, built from the relation frames each time,
  so it is never out of step with them.
- :func:`neighbourhood_graph` -- the part within a number of steps of one body, found by
  walking the semantic network: its cost depends on the neighbourhood, not the assembly.
- :func:`search_graph` -- either of them, with everything that moves with the body
  joined into its group.
- :func:`moving_with` -- the primitives that move when a body moves, its own first.
- :func:`primitives_of` -- the primitives among some names, assemblies replaced by parts.
- :func:`cooperative_sets` -- the cooperative order from a body (paper 8.2, Fig. 17).
- :func:`contact_tree_of` -- the graph-to-tree expansion from a body (paper Fig. 18).
- :func:`joined_pairs` -- the pairs of primitives a joint joins, for some bodies: those
  that meet at the joint by design (the drivers and ``kr range`` do not test them for
  collision against each other).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator

import networkx as nx

from frames import Network
from kr.kb.bodies import check_body, primitives_in
from kr.kb.domain import ancestors, group_members, is_joint, is_stationary, relation_kind, relation_name
from kr.kb.relations import relation_names
from kr.model.assembly import AssemblyModel
from kr.search.contact_tree import TreeNode, contact_tree
from kr.search.cooperative import cooperative_order

__all__ = [
    "contact_graph",
    "neighbourhood_graph",
    "search_graph",
    "moving_with",
    "primitives_of",
    "cooperative_sets",
    "contact_tree_of",
    "joined_pairs",
]


def contact_graph(net: Network, model: AssemblyModel) -> nx.MultiGraph:
    """Primitive bodies joined by their relations (edge ``kind``), parts of a rigid assembly by ``rigid``."""
    graph = nx.MultiGraph()
    graph.add_nodes_from(n for n, o in model.objects.items() if not o.is_assembly)
    for rel in relation_names(net):
        _add_relation_edges(net, model, graph, rel)
    for name, obj in model.objects.items():
        if obj.is_assembly and net.get1(name, "rigid"):
            _chain(graph, primitives_in(model, name), "rigid", name)
    return graph


def search_graph(net: Network, model: AssemblyModel, body: str, radius: int | None = None) -> nx.MultiGraph:
    """The contact graph the cooperative search from ``body`` runs on.

    The whole graph (``radius`` None) or the neighbourhood within ``radius`` steps
    (:func:`neighbourhood_graph`); either way everything that moves with ``body``, the
    parts of a mechanism named as one body included, is joined into one group (``rigid``
    edges), so the search treats it as one node, as a DOF question does.
    """
    graph = contact_graph(net, model) if radius is None else neighbourhood_graph(net, model, body, radius)
    _chain(graph, moving_with(net, model, body), "rigid", body)
    return graph


def moving_with(net: Network, model: AssemblyModel, body: str) -> tuple[str, ...]:
    """The primitive bodies that move when ``body`` moves, ``body``'s own first."""
    check_body(model, body)
    first = primitives_in(model, body)
    others = sorted(n for n in group_members(net, (body,))
                    if not model.objects[n].is_assembly and n not in first)
    return (*first, *others)


def primitives_of(model: AssemblyModel, names: tuple[str, ...] | list[str]) -> tuple[str, ...]:
    """The primitive bodies among ``names``, assemblies replaced by their parts, without repeats."""
    out: dict[str, None] = {}
    for name in names:
        check_body(model, name)
        out.update(dict.fromkeys(primitives_in(model, name)))
    return tuple(out)


def cooperative_sets(net: Network, model: AssemblyModel, body: str, *, max_size: int | None = None,
                     limit: int | None = None, radius: int | None = None) -> Iterator[tuple[str, ...]]:
    """The sets of bodies to try moving with ``body``, fewest first (paper 8.2, Fig. 17).

    ``radius`` bounds the search to that neighbourhood; stationary bodies end the
    search along their path.
    """
    graph = search_graph(net, model, body, radius)
    stationary = [n for n in graph if is_stationary(net, n)]
    return cooperative_order(graph, moving_with(net, model, body)[0], stationary, max_size, limit)


def contact_tree_of(net: Network, model: AssemblyModel, body: str, max_depth: int | None = None) -> TreeNode:
    """The contact graph from ``body`` expanded to a tree (paper Fig. 18)."""
    graph = search_graph(net, model, body)
    stationary = [n for n in graph if is_stationary(net, n)]
    return contact_tree(graph, moving_with(net, model, body)[0], stationary, max_depth)


def neighbourhood_graph(net: Network, model: AssemblyModel, body: str, radius: int) -> nx.MultiGraph:
    """The contact graph of the primitives within ``radius`` steps of ``body``.

    Each body's relation frames are the frames linking to it by ``bodies``, so the walk
    never looks at the rest of the assembly. A step goes from an attached group (bodies
    attached to each other, parts of a rigid assembly: one node of the cooperative
    search) to the groups in contact with it; stationary bodies are reached but not
    walked through (the search ends there, and a floor touches everything). So every
    connected set of at most ``radius + 1`` groups containing ``body``'s lies in it,
    with the contacts among its members.
    """
    start = moving_with(net, model, body)
    graph = nx.MultiGraph()
    graph.add_nodes_from(start)
    seen: set[str] = set(start)
    done: set[str] = set()  # relation frames and rigid assemblies whose edges are in
    level = list(start)
    for step in range(radius + 2):
        reached: list[str] = []
        for primitive in level:
            walk = step <= radius and not (is_stationary(net, primitive) and primitive not in start)
            reached += _edges_of(net, model, graph, primitive, done, contacts=walk)
        # A group reached is reached whole: its members join the same level.
        grown: list[str] = []
        for name in dict.fromkeys(reached):
            for member in (name, *group_members(net, (name,))):
                if member not in seen and not model.objects[member].is_assembly:
                    seen.add(member)
                    grown.append(member)
        graph.add_nodes_from(grown)
        level = grown
    return graph


def _edges_of(net: Network, model: AssemblyModel, graph: nx.MultiGraph, primitive: str, done: set[str], *,
              contacts: bool) -> list[str]:
    """Add the edges of ``primitive``'s relations (only attached ones unless ``contacts``)
    and of its rigid assemblies to ``graph``; return the bodies at their other ends."""
    reached: list[str] = []
    for holder in (primitive, *ancestors(net, primitive)):
        if contacts:
            rels = [rel for rel, _, key in net.graph.in_edges(holder, keys=True) if key == "bodies"]
        else:
            # Only the attachments, found from the body's side: a stationary floor may
            # have thousands of contacts, which are not walked.
            rels = [name for other in net.get(holder, "attached_to")
                    for name in (relation_name("attached", holder, other), relation_name("attached", other, holder))
                    if name in net]
        for rel in rels:
            if rel not in done:
                done.add(rel)
                reached += _add_relation_edges(net, model, graph, rel)
        if holder != primitive and holder not in done and net.get1(holder, "rigid"):
            done.add(holder)
            parts = primitives_in(model, holder)
            _chain(graph, parts, "rigid", holder)
            reached += parts
    return reached


def _add_relation_edges(net: Network, model: AssemblyModel, graph: nx.MultiGraph, rel: str) -> list[str]:
    a, b = net.get(rel, "bodies")
    kind = relation_kind(net, rel)
    xs, ys = primitives_in(model, a), primitives_in(model, b)
    for x in xs:
        for y in ys:
            graph.add_edge(x, y, kind=kind, relation=rel)
    return [*xs, *ys]


def _chain(graph: nx.MultiGraph, bodies: list[str] | tuple[str, ...], kind: str, relation: str) -> None:
    """Join ``bodies`` in a chain of ``kind`` edges: one path is enough to make them one group."""
    graph.add_edges_from(zip(bodies, bodies[1:], strict=False), kind=kind, relation=relation)


def joined_pairs(net: Network, model: AssemblyModel, bodies: Iterable[str]) -> set[frozenset[str]]:
    """The pairs of primitives joined by a joint of ``bodies`` or of an assembly they are parts of (a joint
    naming an assembly joins each of its primitives to each of the other body's)."""
    pairs: set[frozenset[str]] = set()
    for body in bodies:
        for holder in (body, *ancestors(net, body)):
            for rel, _, key in net.graph.in_edges(holder, keys=True):
                if key == "bodies" and is_joint(net, rel):
                    a, b = net.get(rel, "bodies")
                    pairs.update(frozenset((x, y)) for x in primitives_in(model, a) for y in primitives_in(model, b))
    return pairs
