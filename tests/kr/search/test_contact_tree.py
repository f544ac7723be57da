"""Tests of kr.search.contact_tree: the graph-to-tree expansion (Fig. 18) and its rendering."""

from __future__ import annotations

import networkx as nx
import pytest
from hypothesis import given

from kr.search.contact_tree import breadth_first, contact_tree, render_tree, walk
from kr.search.cooperative import breadth_first_groups
from kr.search.groups import BoundError, ContactGraphError, UnknownBodyError, contracted_graph
from tests.kr.search.conftest import contact_problems


def fig18() -> nx.MultiGraph:
    """A graph with a cycle B1-B2-B4-B3-B1, an attached pair B5+B7 and a body B6 past B4."""
    graph = nx.MultiGraph()
    graph.add_edges_from(
        [("B1", "B2"), ("B1", "B3"), ("B2", "B4"), ("B2", "B5"), ("B3", "B4"), ("B4", "B6")],
        kind="against",
    )
    graph.add_edge("B5", "B7", kind="attached")
    return graph


FIG18_TREE = """\
B1
├── B2
│   ├── B4
│   │   ├── B3
│   │   └── B6 (stationary)
│   └── B5+B7
└── B3
    └── B4
        ├── B2
        │   └── B5+B7
        └── B6 (stationary)
"""

FIG18_DEPTH_2 = """\
B1
├── B2
│   ├── B4
│   │   └── ...
│   └── B5+B7
└── B3
    └── B4
        └── ...
"""


@pytest.mark.parametrize(
    ("body", "max_depth", "expected"),
    [
        ("B1", None, FIG18_TREE),
        ("B1", 2, FIG18_DEPTH_2),
        ("B1", 0, "B1\n└── ...\n"),
        ("B6", 5, "B6 (stationary)\n"),
        ("B7", 1, "B5+B7\n└── B2\n    └── ...\n"),
    ],
    ids=["whole", "depth-2", "depth-0", "stationary-root", "group-root"],
)
def test_render(body, max_depth, expected):
    """The tree repeats nodes reached along several paths, marks stationary and cut nodes."""
    root = contact_tree(fig18(), body, stationary={"B6"}, max_depth=max_depth)
    assert render_tree(root) == expected


def test_node_attributes():
    """A node knows its group, label, depth, path and whether it is stationary or cut."""
    root = contact_tree(fig18(), "B1", stationary={"B6"}, max_depth=2)
    b2, b3 = root.children()
    b4, b57 = b2.children()
    assert (root.depth, root.label, root.stationary) == (0, "B1", False)
    assert (b57.group, b57.label, b57.depth) == (frozenset({"B5", "B7"}), "B5+B7", 2)
    assert [sorted(g) for g in b4.path] == [["B1"], ["B2"], ["B4"]]
    assert b4.is_cut and not b57.is_cut and not b2.is_cut
    assert list(b4.children()) == []


def test_walk_is_the_render_order():
    """The depth-first walk visits nodes in the order their lines are printed."""
    root = contact_tree(fig18(), "B1", stationary={"B6"})
    labels = [line.split("── ")[-1].removesuffix(" (stationary)")
              for line in FIG18_TREE.splitlines()]
    assert [node.label for node in walk(root)] == labels


def test_deep_stack_renders_without_recursion():
    """A path of 3,000 bodies renders; neither walk nor render recurses."""
    graph = nx.Graph()
    nx.add_path(graph, [f"B{i:04d}" for i in range(3000)], kind="against")
    text = render_tree(contact_tree(graph, "B0000"))
    assert len(text.splitlines()) == 3000
    assert text.splitlines()[-1].endswith("└── B2999")


def test_children_are_lazy():
    """Nodes are made only when asked for: a kindless edge far down is not read until reached."""
    graph = nx.Graph()
    nx.add_path(graph, [f"B{i:02d}" for i in range(100)], kind="against")
    del graph.edges["B60", "B61"]["kind"]
    node = contact_tree(graph, "B00")
    for _ in range(58):
        node = next(node.children())
    assert node.label == "B58"
    with pytest.raises(ContactGraphError, match="edge 'B60'-'B61'"):
        list(walk(node))


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"body": "X"}, UnknownBodyError, r"body: expected a body of the contact graph, got 'X'"),
        ({"stationary": ["Y"]}, UnknownBodyError, r"stationary: .* got 'Y'"),
        ({"max_depth": -1}, BoundError, r"max_depth: expected None or an int >= 0, got -1"),
    ],
    ids=["unknown-body", "unknown-stationary", "negative-depth"],
)
def test_errors(kwargs, error, match):
    """Bad arguments raise when the tree is asked for."""
    with pytest.raises(error, match=match):
        contact_tree(fig18(), **{"body": "B1", **kwargs})


def simple_paths(contracted, path):
    """Every simple path extending ``path``, stopping at stationary nodes (reference)."""
    yield path
    if contracted.nodes[path[-1]]["stationary"]:
        return
    for other in contracted[path[-1]]:
        if other not in path:
            yield from simple_paths(contracted, path + (other,))


@given(contact_problems(max_bodies=6, max_edges=12))
def test_nodes_are_the_simple_paths(problem):
    """The tree's nodes are exactly the simple paths from the root ending at stationary nodes."""
    graph, body, stationary = problem
    root = contact_tree(graph, body, stationary)
    contracted = contracted_graph(graph, stationary)
    def by_names(path):
        return [sorted(group) for group in path]

    expected = sorted(simple_paths(contracted, (root.group,)), key=by_names)
    found = sorted((node.path for node in walk(root)), key=by_names)
    assert found == expected


@given(contact_problems(max_bodies=6, max_edges=12))
def test_first_appearances_are_the_breadth_first_ranks(problem):
    """Groups first appear in a breadth-first walk of the tree in cooperative rank order."""
    graph, body, stationary = problem
    first = []
    for node in breadth_first(contact_tree(graph, body, stationary)):
        if not node.stationary and node.group not in first:
            first.append(node.group)
    assert first == list(breadth_first_groups(graph, body, stationary))
