"""Tests of kr.search.groups: attached groups, the lazy and the whole contracted graph."""

from __future__ import annotations

import networkx as nx
import pytest
from hypothesis import given

from kr.errors import KRError
from kr.search.groups import (
    JOINING_KINDS,
    BoundError,
    ContactGraphError,
    GroupIndex,
    UnknownBodyError,
    attached_group,
    attached_groups,
    check_bound,
    contracted_graph,
    group_key,
    group_label,
)
from tests.kr.search.conftest import contact_problems


def fig17_attached() -> nx.MultiGraph:
    """Fig. 17 with B3 attached to B6 and B4 part of a rigid assembly with B7."""
    graph = nx.MultiGraph()
    graph.add_edges_from(
        [("B1", "B2"), ("B1", "B3"), ("B2", "B4"), ("B2", "B5")], kind="against"
    )
    graph.add_edge("B3", "B6", kind="attached")
    graph.add_edge("B4", "B7", kind="rigid")
    graph.add_edge("B6", "B3", kind="against")
    graph.add_node("B8")
    return graph


def test_groups_of_fig17_with_attachments():
    """Attached and rigid edges join bodies; contacts and a lone body stay apart."""
    groups = attached_groups(fig17_attached())
    assert groups == [
        frozenset({"B1"}),
        frozenset({"B2"}),
        frozenset({"B3", "B6"}),
        frozenset({"B4", "B7"}),
        frozenset({"B5"}),
        frozenset({"B8"}),
    ]


@pytest.mark.parametrize(
    ("body", "expected"),
    [("B1", {"B1"}), ("B6", {"B3", "B6"}), ("B4", {"B4", "B7"}), ("B8", {"B8"})],
    ids=["alone", "attached", "rigid", "isolated"],
)
def test_attached_group_of_one_body(body, expected):
    """The group of a body holds exactly the bodies joined to it."""
    assert attached_group(fig17_attached(), body) == frozenset(expected)


def test_plain_graph_is_accepted():
    """A simple nx.Graph works as well as a MultiGraph."""
    graph = nx.Graph()
    graph.add_edge("A", "B", kind="attached")
    graph.add_edge("B", "C", kind="fit")
    assert attached_groups(graph) == [frozenset({"A", "B"}), frozenset({"C"})]


def test_self_loops_are_ignored():
    """A body in contact with itself neither joins nor neighbours anything."""
    graph = nx.MultiGraph()
    graph.add_edge("A", "A", kind="against")
    graph.add_edge("A", "A", kind="attached")
    graph.add_edge("A", "B", kind="fit")
    index = GroupIndex(graph)
    assert attached_groups(graph) == [frozenset({"A"}), frozenset({"B"})]
    assert index.neighbours(index.group_of("A")) == (frozenset({"B"}),)
    assert contracted_graph(graph).number_of_edges() == 1


@given(contact_problems(max_bodies=8).map(lambda problem: problem[0]))
def test_groups_partition_the_bodies(graph):
    """Every body is in exactly one group, and each group is a joining component."""
    groups = attached_groups(graph)
    assert sorted(b for g in groups for b in g) == sorted(graph)
    joining = nx.Graph()
    joining.add_nodes_from(graph)
    joining.add_edges_from(
        (u, v) for u, v, k in graph.edges(data="kind") if k in JOINING_KINDS
    )
    assert set(groups) == {frozenset(c) for c in nx.connected_components(joining)}
    for group in groups:
        for body in group:
            assert attached_group(graph, body) == group


@pytest.mark.parametrize(
    ("group", "label", "key"),
    [({"B4", "B3"}, "B3+B4", ("B3", "B4")), ({"B1"}, "B1", ("B1",))],
    ids=["pair", "single"],
)
def test_label_and_key(group, label, key):
    """A group is named by its sorted members joined with '+'."""
    assert (group_label(group), group_key(group)) == (label, key)


def test_index_neighbours_sorted_and_contracted():
    """The lazy index lists neighbouring groups by name, never the group itself."""
    index = GroupIndex(fig17_attached(), stationary={"B5"})
    b2 = index.group_of("B2")
    assert index.neighbours(b2) == (
        frozenset({"B1"}),
        frozenset({"B4", "B7"}),
        frozenset({"B5"}),
    )
    assert index.neighbours(index.group_of("B6")) == (frozenset({"B1"}),)
    assert index.is_stationary(frozenset({"B5"}))
    assert not index.is_stationary(b2)


def test_contracted_graph_nodes_and_edges():
    """The contracted graph has one node per group, marks and the contacts between groups."""
    graph = fig17_attached()
    graph.add_edge("B1", "B2", kind="fit")
    result = contracted_graph(graph, stationary={"B7"})
    b37 = frozenset({"B4", "B7"})
    assert set(result) == set(attached_groups(graph))
    assert result.nodes[b37] == {"label": "B4+B7", "members": ("B4", "B7"), "stationary": True}
    assert result.nodes[frozenset({"B1"})]["stationary"] is False
    assert result.edges[frozenset({"B1"}), frozenset({"B2"})]["contacts"] == [
        ("B1", "B2", "against"),
        ("B1", "B2", "fit"),
    ]
    assert not result.has_edge(frozenset({"B3", "B6"}), frozenset({"B3", "B6"}))
    assert result.number_of_edges() == 4


def _directed():
    graph = nx.DiGraph()
    graph.add_edge("A", "B", kind="against")
    return graph


def _kindless():
    graph = nx.MultiGraph()
    graph.add_edge("A", "B", relation="r1")
    return graph


@pytest.mark.parametrize(
    ("call", "error", "match"),
    [
        (lambda: attached_group(fig17_attached(), "B9"), UnknownBodyError,
         r"body: expected a body of the contact graph, got 'B9'"),
        (lambda: GroupIndex(fig17_attached(), stationary=["B1", "X"]), UnknownBodyError,
         r"stationary: expected a body of the contact graph, got 'X'"),
        (lambda: attached_groups(_directed()), ContactGraphError,
         r"expected an undirected nx.Graph or nx.MultiGraph, got DiGraph"),
        (lambda: attached_groups({"A": ["B"]}), ContactGraphError,
         r"expected an undirected nx.Graph or nx.MultiGraph, got dict"),
        (lambda: attached_groups(_kindless()), ContactGraphError,
         r"edge 'A'-'B': expected a 'kind' attribute, got \{'relation': 'r1'\}"),
        (lambda: contracted_graph(_kindless()), ContactGraphError, r"expected a 'kind'"),
        (lambda: check_bound(-1, "limit", 0), BoundError,
         r"limit: expected None or an int >= 0, got -1"),
        (lambda: check_bound(True, "max_size", 1), BoundError,
         r"max_size: expected None or an int >= 1, got True"),
        (lambda: check_bound(2.0, "max_size", 1), BoundError, r"got 2.0"),
    ],
    ids=["unknown-body", "unknown-stationary", "directed", "not-a-graph", "kindless",
         "kindless-contracted", "negative-bound", "bool-bound", "float-bound"],
)
def test_errors(call, error, match):
    """Bad input raises the family's error with an 'expected X, got Y' message."""
    with pytest.raises(error, match=match) as info:
        call()
    assert isinstance(info.value, KRError)


def test_unknown_body_is_a_key_error_with_a_plain_message():
    """An unknown body is also a KeyError, and its str() carries no extra quotes."""
    with pytest.raises(KeyError) as info:
        attached_group(fig17_attached(), "B9")
    assert str(info.value) == "body: expected a body of the contact graph, got 'B9'"
