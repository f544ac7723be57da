"""The cooperative search order: the sets of bodies to try moving together (paper 8.2, Fig. 17).

When a body cannot make a motion alone, it is tried together with its neighbours, the
fewest bodies first, in breadth-first order. Attached groups count as one node,
stationary bodies are never moved and end the search along their path.

- :func:`cooperative_order` -- the candidate sets, lazily, in the order defined below.
- :func:`breadth_first_groups` -- the groups in breadth-first discovery order from the
  target: the ranks the tie rule compares.
- :func:`set_order_key` -- the sort key of one candidate set, given those ranks.

Glossary: a *node* is an attached group (a node of the contracted graph, see
:mod:`kr.search.groups`); the *rank* of a node is its breadth-first discovery index; a
*candidate* is a connected set of non-stationary nodes containing the target's node.

The order is a pure function of the graph, the target and the stationary set:

1. Rank the nodes by a breadth-first search of the contracted graph from the target's
   node (rank 0), visiting the neighbours of each node sorted by
   :func:`kr.search.groups.group_key` and never passing through a stationary node. This is the
   order in which the nodes first appear in a breadth-first walk of the graph-to-tree
   expansion (:mod:`kr.search.contact_tree`, Fig. 18); the groups met on a rooted subtree of
   that expansion avoiding its stationary leaves form a candidate, and every candidate
   is met so.
2. Sort the candidates by ``(number of nodes, sorted tuple of their ranks)``; tuples are
   compared lexicographically. Each candidate appears once.

A candidate of ``k`` nodes lies within distance ``k - 1`` of the target, and every
candidate of ``k`` nodes is a candidate of ``k - 1`` nodes plus one neighbour (drop a
leaf of a spanning tree), so the search builds the candidates size by size from the
previous size and discovers nodes only as far as the current size needs: the work to
the first ``n`` sets depends on ``n`` and the local shape of the graph, not on its size.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping

import networkx as nx

from kr.search.groups import (
    BodyName,
    Group,
    GroupIndex,
    check_body,
    check_bound,
    group_key,
)

__all__ = ["cooperative_order", "breadth_first_groups", "set_order_key"]


class _Ranking:
    """Breadth-first ranks of the non-stationary nodes, computed only as far as asked."""

    def __init__(self, index: GroupIndex, root: Group) -> None:
        self.index = index
        self.nodes: list[Group] = [root]
        self.rank: dict[Group, int] = {root: 0}
        self.adjacent: list[tuple[int, ...]] = []

    def neighbours(self, rank: int) -> tuple[int, ...]:
        """Ranks of the non-stationary neighbours of the node of ``rank``."""
        while len(self.adjacent) <= rank:
            self._expand(len(self.adjacent))
        return self.adjacent[rank]

    def _expand(self, rank: int) -> None:
        found = []
        for group in self.index.neighbours(self.nodes[rank]):
            if self.index.is_stationary(group):
                continue
            other = self.rank.get(group)
            if other is None:
                other = len(self.nodes)
                self.rank[group] = other
                self.nodes.append(group)
            found.append(other)
        self.adjacent.append(tuple(found))


def _root(
    graph: nx.Graph, body: BodyName, stationary: Iterable[BodyName]
) -> tuple[GroupIndex, Group]:
    index = GroupIndex(graph, stationary)
    check_body(graph, body)
    return index, index.group_of(body)


def breadth_first_groups(
    graph: nx.Graph, body: BodyName, stationary: Iterable[BodyName] = ()
) -> Iterator[Group]:
    """The non-stationary groups reachable from ``body`` in breadth-first discovery order.

    The n-th group yielded has rank n in :func:`set_order_key`. Neighbours are visited
    sorted by :func:`kr.search.groups.group_key`; stationary groups are neither yielded nor
    passed through. Nothing is yielded when the target's own group is stationary.

    Raises
    ------
    UnknownBodyError
        If ``body`` or a stationary body is not in the graph.
    """
    index, root = _root(graph, body, stationary)
    return _breadth_first(index, root)


def _breadth_first(index: GroupIndex, root: Group) -> Iterator[Group]:
    if index.is_stationary(root):
        return
    ranking = _Ranking(index, root)
    rank = 0
    while rank < len(ranking.nodes):
        yield ranking.nodes[rank]
        ranking.neighbours(rank)
        rank += 1


def set_order_key(
    groups: Iterable[Group], rank: Mapping[Group, int]
) -> tuple[int, tuple[int, ...]]:
    """Sort key of a candidate set: its number of nodes, then its members' sorted ranks.

    Example
    -------
    >>> a, b, c = frozenset({"B1"}), frozenset({"B2"}), frozenset({"B3"})
    >>> set_order_key([c, a], {a: 0, b: 1, c: 2})
    (2, (0, 2))
    """
    ranks = sorted(rank[group] for group in groups)
    return len(ranks), tuple(ranks)


def _bodies(body: BodyName, groups: Iterable[Group]) -> tuple[BodyName, ...]:
    """Name the bodies: the target, the rest of its group, then group by group in rank order."""
    names = [body]
    for group in groups:
        names.extend(name for name in group_key(group) if name != body)
    return tuple(names)


def cooperative_order(
    graph: nx.Graph,
    body: BodyName,
    stationary: Iterable[BodyName] = (),
    max_size: int | None = None,
    limit: int | None = None,
) -> Iterator[tuple[BodyName, ...]]:
    """The sets of bodies to try moving together with ``body``, lazily, in search order.

    Each set is a tuple of body names: ``body`` first, then the rest of its attached
    group, then the other groups in rank order, each group's members in name order.
    The order is the one stated in the module docstring: fewest nodes (attached groups)
    first, ties broken by the members' breadth-first ranks compared as sorted tuples.
    Nothing is yielded when ``body``'s group is stationary: no set containing it moves.

    Parameters
    ----------
    graph : nx.Graph or nx.MultiGraph
        The contact graph, edges carrying ``kind``.
    body : str
        The target body.
    stationary : iterable of str
        The bodies that never move.
    max_size : int >= 1, optional
        Largest number of nodes (attached groups) in a set.
    limit : int >= 0, optional
        Largest number of sets yielded.

    Raises
    ------
    UnknownBodyError
        If ``body`` or a stationary body is not in the graph (raised on the call, before
        the first set).
    BoundError
        If ``max_size`` or ``limit`` is out of range.

    Example
    -------
    >>> g = nx.Graph()
    >>> g.add_edges_from([("B1", "B2"), ("B1", "B3"), ("B2", "B4")], kind="against")
    >>> list(cooperative_order(g, "B1", max_size=3))
    [('B1',), ('B1', 'B2'), ('B1', 'B3'), ('B1', 'B2', 'B3'), ('B1', 'B2', 'B4')]
    """
    check_bound(max_size, "max_size", 1)
    check_bound(limit, "limit", 0)
    index, root = _root(graph, body, stationary)
    if index.is_stationary(root):
        return iter(())
    return _order(body, _Ranking(index, root), max_size, limit)


def _order(
    body: BodyName, ranking: _Ranking, max_size: int | None, limit: int | None
) -> Iterator[tuple[BodyName, ...]]:
    remaining = limit
    if remaining == 0:
        return
    level: list[tuple[int, ...]] = [(0,)]
    size = 1
    while level:
        for ranks in level:
            yield _bodies(body, (ranking.nodes[rank] for rank in ranks))
            if remaining is not None:
                remaining -= 1
                if remaining == 0:
                    return
        if max_size is not None and size >= max_size:
            return
        size += 1
        grown: set[tuple[int, ...]] = set()
        for ranks in level:
            members = set(ranks)
            for rank in ranks:
                for other in ranking.neighbours(rank):
                    if other not in members:
                        grown.add(tuple(sorted(members | {other})))
        level = sorted(grown)
