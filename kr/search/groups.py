"""Attached groups of the contact graph, and the graph contracted to them (paper 8.2).

Bodies joined by an ``attached`` relation, or by being members of one rigid assembly,
always move together, so the cooperative search treats each such group as one node.

- :data:`JOINING_KINDS` -- the edge kinds that join bodies into one group.
- :func:`attached_groups` -- every group of the graph (a lone body is its own group).
- :func:`attached_group` -- the group of one body, found without visiting the rest.
- :func:`group_label` -- a group's printed name, ``B3+B4``.
- :func:`group_key` -- a group's sort key (its sorted member names), the one name order
  every traversal here uses.
- :class:`GroupIndex` -- the contracted graph, built lazily: the group of a body, the
  neighbouring groups of a group, whether a group is stationary.
- :func:`contracted_graph` -- the whole contracted graph as an ``nx.Graph``.
- :class:`UnknownBodyError`, :class:`ContactGraphError`, :class:`BoundError` -- the
  errors of this family of functions (defined in :mod:`kr.errors`, re-exported here).

The contact graph is an undirected ``nx.Graph`` or ``nx.MultiGraph`` whose nodes are body
names and whose edges carry a ``kind`` (``against``, ``fit``, ``thread``, ``attached``,
``rigid``, ...); any kind outside :data:`JOINING_KINDS` is a contact between groups.
A group is stationary when any of its members is.
"""

from __future__ import annotations

from collections.abc import Hashable, Iterable, Iterator

import networkx as nx

from kr.errors import BoundError, ContactGraphError, UnknownBodyError

__all__ = [
    "BodyName",
    "Group",
    "JOINING_KINDS",
    "UnknownBodyError",
    "ContactGraphError",
    "BoundError",
    "attached_groups",
    "attached_group",
    "group_label",
    "group_key",
    "GroupIndex",
    "contracted_graph",
]

BodyName = str
Group = frozenset[BodyName]

JOINING_KINDS: frozenset[str] = frozenset({"attached", "rigid"})


def check_graph(graph: nx.Graph) -> None:
    """Refuse what is not an undirected networkx graph, before any traversal."""
    if not isinstance(graph, nx.Graph) or graph.is_directed():
        raise ContactGraphError(
            "contact graph: expected an undirected nx.Graph or nx.MultiGraph, "
            f"got {type(graph).__name__}"
        )


def check_body(graph: nx.Graph, body: Hashable, role: str = "body") -> None:
    """Refuse a body name that is not a node of ``graph``."""
    if body not in graph:
        raise UnknownBodyError(
            f"{role}: expected a body of the contact graph, got {body!r}"
        )


def check_bound(value: int | None, name: str, least: int) -> None:
    """Refuse a bound that is neither None nor an int of at least ``least``."""
    if value is None:
        return
    if isinstance(value, bool) or not isinstance(value, int) or value < least:
        raise BoundError(f"{name}: expected None or an int >= {least}, got {value!r}")


def _edge_kind(body: BodyName, other: BodyName, data: dict) -> str:
    kind = data.get("kind")
    if kind is None:
        raise ContactGraphError(
            f"edge {body!r}-{other!r}: expected a 'kind' attribute, got {dict(data)!r}"
        )
    return kind


def _incident(graph: nx.Graph, body: BodyName) -> Iterator[tuple[BodyName, str]]:
    """Yield (neighbour, kind) once per edge at ``body``, parallel edges included."""
    for _, other, data in graph.edges(body, data=True):
        yield other, _edge_kind(body, other, data)


def _group_from(graph: nx.Graph, body: BodyName, joining: frozenset[str]) -> Group:
    seen = {body}
    todo = [body]
    while todo:
        here = todo.pop()
        for other, kind in _incident(graph, here):
            if kind in joining and other not in seen:
                seen.add(other)
                todo.append(other)
    return frozenset(seen)


def group_label(group: Iterable[BodyName]) -> str:
    """Name a group by its members in name order joined by ``+`` (``B3+B4``)."""
    return "+".join(sorted(group))


def group_key(group: Iterable[BodyName]) -> tuple[BodyName, ...]:
    """Sort key of a group: its member names, sorted; neighbours are visited in this order."""
    return tuple(sorted(group))


def attached_group(
    graph: nx.Graph, body: BodyName, joining: frozenset[str] = JOINING_KINDS
) -> Group:
    """The attached group of ``body``: the bodies it must move with, itself included.

    Only the group's own edges are visited, so the cost does not depend on the graph.

    Raises
    ------
    UnknownBodyError
        If ``body`` is not in the graph.
    ContactGraphError
        If the graph is directed or an edge met has no ``kind``.

    Example
    -------
    >>> g = nx.MultiGraph()
    >>> g.add_edges_from([("B1", "B2", {"kind": "against"}), ("B2", "B3", {"kind": "attached"})])
    [0, 0]
    >>> sorted(attached_group(g, "B3"))
    ['B2', 'B3']
    """
    check_graph(graph)
    check_body(graph, body)
    return _group_from(graph, body, joining)


def attached_groups(
    graph: nx.Graph, joining: frozenset[str] = JOINING_KINDS
) -> list[Group]:
    """Every attached group of the graph, each body in exactly one, sorted by :func:`group_key`.

    Raises
    ------
    ContactGraphError
        If the graph is directed or an edge has no ``kind``.
    """
    check_graph(graph)
    seen: set[BodyName] = set()
    groups = []
    for body in graph:
        if body not in seen:
            group = _group_from(graph, body, joining)
            seen |= group
            groups.append(group)
    return sorted(groups, key=group_key)


class GroupIndex:
    """The contracted graph, built on demand: each group is found when first met.

    The cooperative search and the tree expansion only look near the target, so the
    index never visits bodies beyond what they ask about.
    """

    def __init__(
        self,
        graph: nx.Graph,
        stationary: Iterable[BodyName] = (),
        joining: frozenset[str] = JOINING_KINDS,
    ) -> None:
        check_graph(graph)
        self.graph = graph
        self.joining = joining
        self.stationary = frozenset(stationary)
        for body in sorted((b for b in self.stationary if b not in graph), key=repr):
            check_body(graph, body, "stationary")
        self._group: dict[BodyName, Group] = {}
        self._neighbours: dict[Group, tuple[Group, ...]] = {}

    def group_of(self, body: BodyName) -> Group:
        """The attached group holding ``body``."""
        group = self._group.get(body)
        if group is None:
            check_body(self.graph, body)
            group = _group_from(self.graph, body, self.joining)
            for member in group:
                self._group[member] = group
        return group

    def is_stationary(self, group: Group) -> bool:
        """Whether the group cannot move: one of its members is stationary."""
        return not self.stationary.isdisjoint(group)

    def neighbours(self, group: Group) -> tuple[Group, ...]:
        """The groups in contact with ``group``, sorted by :func:`group_key`."""
        found = self._neighbours.get(group)
        if found is None:
            others = set()
            for member in group:
                for other, kind in _incident(self.graph, member):
                    if kind not in self.joining and other not in group:
                        others.add(self.group_of(other))
            found = tuple(sorted(others, key=group_key))
            self._neighbours[group] = found
        return found


def contracted_graph(
    graph: nx.Graph,
    stationary: Iterable[BodyName] = (),
    joining: frozenset[str] = JOINING_KINDS,
) -> nx.Graph:
    """The contact graph with each attached group as one node.

    Nodes are the groups (frozensets of body names) with attributes ``label``
    (``B3+B4``), ``members`` (sorted tuple) and ``stationary`` (bool). An edge joins two
    groups in contact; its ``contacts`` attribute lists ``(body, other, kind)`` for every
    contact edge between them, sorted. Contacts inside a group are dropped, because its
    members cannot move relative to each other.

    Raises
    ------
    UnknownBodyError
        If a stationary body is not in the graph.
    ContactGraphError
        If the graph is directed or an edge has no ``kind``.
    """
    index = GroupIndex(graph, stationary, joining)
    result = nx.Graph()
    for group in attached_groups(graph, joining):
        result.add_node(
            group,
            label=group_label(group),
            members=group_key(group),
            stationary=index.is_stationary(group),
        )
    for body, other, data in graph.edges(data=True):
        kind = _edge_kind(body, other, data)
        if kind in joining:
            continue
        here, there = index.group_of(body), index.group_of(other)
        if here == there:
            continue
        if not result.has_edge(here, there):
            result.add_edge(here, there, contacts=[])
        result.edges[here, there]["contacts"].append(tuple(sorted((body, other))) + (kind,))
    for _, _, data in result.edges(data=True):
        data["contacts"].sort()
    return result
