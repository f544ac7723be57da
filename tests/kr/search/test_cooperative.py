"""Tests of kr.search.cooperative: the cooperative search order against the paper and a brute force."""

from __future__ import annotations

import itertools

import networkx as nx
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kr.search.cooperative import breadth_first_groups, cooperative_order, set_order_key
from kr.search.groups import BoundError, ContactGraphError, UnknownBodyError
from tests.kr.search.conftest import KINDS, contact_problems

JOINING = {"attached", "rigid"}


def fig17() -> nx.MultiGraph:
    """Paper Fig. 17: B1 touches B2 and B3; B2 touches B4 and B5."""
    graph = nx.MultiGraph()
    graph.add_edges_from(
        [("B1", "B2"), ("B1", "B3"), ("B2", "B4"), ("B2", "B5")], kind="against"
    )
    return graph


FIG17_ORDER = [
    ("B1",),
    ("B1", "B2"),
    ("B1", "B3"),
    ("B1", "B2", "B3"),
    ("B1", "B2", "B4"),
    ("B1", "B2", "B5"),
    ("B1", "B2", "B3", "B4"),
    ("B1", "B2", "B3", "B5"),
    ("B1", "B2", "B4", "B5"),  # the set the paper's "..." leaves out
    ("B1", "B2", "B3", "B4", "B5"),
]


def test_fig17_order_is_the_papers():
    """Fig. 17 gives the paper's order, with (B1,B2,B4,B5) in its place."""
    assert list(cooperative_order(fig17(), "B1")) == FIG17_ORDER


def test_fig17_with_attached_and_stationary():
    """An attached body joins its group's sets; a stationary body is never in a set."""
    graph = fig17()
    graph.add_edge("B3", "B6", kind="attached")
    graph.add_edge("B5", "B7", kind="against")
    assert list(cooperative_order(graph, "B1", stationary={"B4"})) == [
        ("B1",),
        ("B1", "B2"),
        ("B1", "B3", "B6"),
        ("B1", "B2", "B3", "B6"),
        ("B1", "B2", "B5"),
        ("B1", "B2", "B3", "B6", "B5"),
        ("B1", "B2", "B5", "B7"),
        ("B1", "B2", "B3", "B6", "B5", "B7"),
    ]


def test_target_group_comes_first():
    """The target leads its tuple, then the rest of its group in name order."""
    graph = nx.MultiGraph()
    graph.add_edge("B2", "A1", kind="rigid")
    graph.add_edge("B2", "C9", kind="attached")
    graph.add_edge("A1", "Z", kind="fit")
    assert list(cooperative_order(graph, "B2")) == [("B2", "A1", "C9"), ("B2", "A1", "C9", "Z")]


def test_stationary_target_has_no_sets():
    """A target attached to a stationary body cannot move with any set."""
    graph = fig17()
    graph.add_edge("B1", "B0", kind="attached")
    assert list(cooperative_order(graph, "B1", stationary={"B0"})) == []
    assert list(breadth_first_groups(graph, "B1", stationary={"B0"})) == []


def test_neighbours_are_visited_in_name_order():
    """Ranks follow names, not insertion order, so ties are broken the same way always."""
    graph = nx.Graph()
    graph.add_edges_from([("T", "Z"), ("T", "A"), ("Z", "M"), ("A", "Y")], kind="against")
    assert [sorted(g) for g in breadth_first_groups(graph, "T")] == [
        ["T"], ["A"], ["Z"], ["Y"], ["M"]
    ]
    assert list(cooperative_order(graph, "T", max_size=3))[3:] == [
        ("T", "A", "Z"), ("T", "A", "Y"), ("T", "Z", "M")
    ]


@pytest.mark.parametrize(
    ("kwargs", "expected"),
    [
        ({"max_size": 1}, FIG17_ORDER[:1]),
        ({"max_size": 3}, FIG17_ORDER[:6]),
        ({"limit": 0}, []),
        ({"limit": 4}, FIG17_ORDER[:4]),
        ({"limit": 6, "max_size": 2}, FIG17_ORDER[:3]),
        ({"limit": 99}, FIG17_ORDER),
    ],
    ids=["size-1", "size-3", "limit-0", "limit-4", "both", "limit-past-end"],
)
def test_bounds(kwargs, expected):
    """max_size bounds the nodes per set and limit the number of sets."""
    assert list(cooperative_order(fig17(), "B1", **kwargs)) == expected


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"body": "B9"}, UnknownBodyError,
         r"body: expected a body of the contact graph, got 'B9'"),
        ({"stationary": {"Q"}}, UnknownBodyError, r"stationary: .* got 'Q'"),
        ({"max_size": 0}, BoundError, r"max_size: expected None or an int >= 1, got 0"),
        ({"limit": -2}, BoundError, r"limit: expected None or an int >= 0, got -2"),
        ({"limit": "3"}, BoundError, r"limit: expected None or an int >= 0, got '3'"),
    ],
    ids=["unknown-body", "unknown-stationary", "size-0", "negative-limit", "string-limit"],
)
def test_errors_are_raised_on_the_call(kwargs, error, match):
    """Bad arguments raise at the call itself, before any set is asked for."""
    arguments = {"body": "B1", **kwargs}
    with pytest.raises(error, match=match):
        cooperative_order(fig17(), **arguments)


def test_search_stays_near_the_target():
    """Sets of up to k nodes read no edge beyond distance k-1: kindless edges past it go unseen."""
    graph = nx.Graph()
    nx.add_path(graph, [f"B{i}" for i in range(40)], kind="against")
    for u, v in [("B16", "B17"), ("B3", "B4")]:
        del graph.edges[u, v]["kind"]
    assert len(list(cooperative_order(graph, "B10", max_size=6))) == 21
    with pytest.raises(ContactGraphError, match="edge 'B16'-'B17': expected a 'kind'"):
        list(cooperative_order(graph, "B10", max_size=7))


def test_set_order_key():
    """The key is the node count, then the sorted ranks."""
    a, b, c = (frozenset({n}) for n in "abc")
    rank = {a: 0, b: 1, c: 2}
    keys = [set_order_key(s, rank) for s in ([a, c], [a], [b, a], [c, b, a])]
    assert keys == [(2, (0, 2)), (1, (0,)), (2, (0, 1)), (3, (0, 1, 2))]


def reference_order(graph, body, stationary):
    """All subsets of the contracted graph, filtered connected, sorted by the stated rule."""
    joining = nx.Graph()
    joining.add_nodes_from(graph)
    joining.add_edges_from((u, v) for u, v, k in graph.edges(data="kind") if k in JOINING)
    group = {b: frozenset(c) for c in nx.connected_components(joining) for b in c}
    contracted = nx.Graph()
    contracted.add_nodes_from(g for g in group.values() if g.isdisjoint(stationary))
    contracted.add_edges_from(
        (group[u], group[v])
        for u, v, k in graph.edges(data="kind")
        if k not in JOINING and group[u] != group[v]
        and group[u] in contracted and group[v] in contracted
    )
    root = group[body]
    if root not in contracted:
        return []
    def by_names(groups):
        return sorted(groups, key=sorted)

    ranked = [root] + [v for _, v in nx.bfs_edges(contracted, root, sort_neighbors=by_names)]
    rank = {g: i for i, g in enumerate(ranked)}
    others = ranked[1:]
    sets = [
        (root, *extra)
        for k in range(len(ranked))
        for extra in itertools.combinations(others, k)
        if nx.is_connected(contracted.subgraph((root, *extra)))
    ]
    sets.sort(key=lambda s: (len(s), sorted(rank[g] for g in s)))
    result = []
    for members in sets:
        ordered = sorted(members, key=rank.__getitem__)
        bodies = [body] + [b for g in ordered for b in sorted(g) if b != body]
        result.append(tuple(bodies))
    return result


@given(contact_problems(kinds=KINDS[:3] * 3 + KINDS[3:]))
def test_order_matches_brute_force(problem):
    """On random small graphs the lazy order equals the brute-force sorted subsets."""
    graph, body, stationary = problem
    assert list(cooperative_order(graph, body, stationary)) == reference_order(
        graph, body, stationary
    )


@given(contact_problems(kinds=KINDS[:3] * 3 + KINDS[3:]), st.integers(1, 4), st.integers(0, 12))
def test_bounds_cut_the_full_order(problem, max_size, limit):
    """Bounded orders are the full order filtered by size, then cut to the limit."""
    graph, body, stationary = problem
    full = list(cooperative_order(graph, body, stationary))
    groups = list(breadth_first_groups(graph, body, stationary))
    bounded = list(cooperative_order(graph, body, stationary, max_size=max_size, limit=limit))

    def nodes(bodies):
        return len({g for g in groups if not g.isdisjoint(bodies)})

    assert bounded == [s for s in full if nodes(s) <= max_size][:limit]


@given(contact_problems(kinds=KINDS[:3] * 3 + KINDS[3:]))
def test_each_set_once_and_whole_groups(problem):
    """No set repeats, and each holds whole attached groups without stationary bodies."""
    graph, body, stationary = problem
    order = list(cooperative_order(graph, body, stationary))
    assert len({frozenset(s) for s in order}) == len(order)
    groups = list(breadth_first_groups(graph, body, stationary))
    for bodies in order:
        assert bodies[0] == body
        assert stationary.isdisjoint(bodies)
        for group in groups:
            assert group <= set(bodies) or group.isdisjoint(bodies)
