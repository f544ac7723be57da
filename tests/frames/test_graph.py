"""Tests of frames.graph: a lean MultiDiGraph that networkx reads as its own."""

from __future__ import annotations

import networkx as nx
import pytest
from hypothesis import given
from hypothesis import strategies as st

from frames import Network
from frames.graph import NO_DATA, FrameGraph

NODES = ["a", "b", "c"]
KEYS = ["ako", "link", "part"]
EDGE_OPS = st.lists(st.tuples(st.sampled_from(["link", "unlink"]), st.sampled_from(NODES), st.sampled_from(NODES),
                              st.sampled_from(KEYS)), max_size=40)


def _reads(g: nx.MultiDiGraph) -> tuple:
    """What networkx tells of a graph, in order."""
    return (list(g.nodes), list(g.edges(keys=True)), [list(g.in_edges(n, keys=True)) for n in g],
            [list(g.out_edges(n, keys=True)) for n in g], dict(g.degree()), g.number_of_edges(),
            [g.has_edge(u, v, key=k) for u in NODES for v in NODES for k in KEYS])


@given(EDGE_OPS)
def test_networkx_reads_it_as_a_plain_multidigraph(ops: list[tuple]) -> None:
    """After the same links and unlinks, every networkx read gives what a plain MultiDiGraph gives, in order."""
    lean, plain = FrameGraph(), nx.MultiDiGraph()
    for n in NODES:
        lean.add_frame(n)
        plain.add_node(n)
    for op, u, v, key in ops:
        if op == "link" and not plain.has_edge(u, v, key=key):
            lean.link(u, v, key)
            plain.add_edge(u, v, key=key)
        elif op == "unlink" and plain.has_edge(u, v, key=key):
            lean.unlink(u, v, key)
            plain.remove_edge(u, v, key=key)
        assert _reads(lean) == _reads(plain)
    lean.drop_frame("a")
    plain.remove_node("a")
    assert _reads(lean) == _reads(plain)


def test_edges_share_their_keys_and_carry_no_data() -> None:
    """Every ako edge holds the same read-only key mapping, and no edge or node can be given data."""
    g = FrameGraph()
    for n in ("k", "x", "y"):
        g.add_frame(n)
    g.link_many([("x", "k", "ako"), ("y", "k", "ako")])
    assert g._succ["x"]["k"] is g._succ["y"]["k"] is g._pred["k"]["x"]
    assert g.edges["x", "k", "ako"] is NO_DATA and g.nodes["x"] is NO_DATA
    with pytest.raises(TypeError):
        g.edges["x", "k", "ako"]["weight"] = 1  # type: ignore[index]


def test_a_copy_is_an_ordinary_graph_of_its_own() -> None:
    """A copy made through networkx has dicts of its own: changing it leaves the network's graph alone."""
    net = Network()
    net.generic("k", slots={"link": {"type": "frame"}})
    net.instance("x", ako="k")
    net.instance("y", ako="k", slots={"link": {"value": ["x"]}})
    for copy in (net.graph.copy(), nx.MultiDiGraph(net.graph)):
        copy.add_edge("x", "y", key="link", weight=2)
        copy["y"]["k"]["ako"]["colour"] = "red"
        assert not net.graph.has_edge("x", "y", key="link")
        assert dict(net.graph.edges["y", "k", "ako"]) == {}
    assert sorted(net.graph.edges(keys=True)) == [("k", "x", "instance"), ("k", "y", "instance"),
                                                   ("x", "k", "ako"), ("y", "k", "ako"), ("y", "x", "link")]
