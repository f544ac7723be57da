"""A bulk load's frame gets its edges in one pass (``FrameGraph.add_new_frame``): the same edges,
in the same order, as linking them one by one; and its one-value tuples are shared, not changed."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from frames import Network
from frames.graph import FrameGraph

names = st.sampled_from(["k1", "k2", "a", "b", "new"])
slots = st.sampled_from(["s", "t", "ako"])


def _tables(g: FrameGraph) -> tuple:
    return ({u: {v: tuple(k) for v, k in nbrs.items()} for u, nbrs in g._succ.items()},
            {u: {v: tuple(k) for v, k in nbrs.items()} for u, nbrs in g._pred.items()},
            list(g.edges(keys=True)))


@given(st.lists(st.sampled_from(["k1", "k2"]), unique=True), st.lists(st.tuples(names, slots), max_size=8))
def test_edges_in_one_pass_are_those_linked_one_by_one(kinds, refs) -> None:
    one_by_one, at_once = FrameGraph(), FrameGraph()
    for g in (one_by_one, at_once):
        for n in ("k1", "k2", "a", "b"):
            g.add_frame(n)
        g.link("a", "k1", "instance")  # something there before
    edges = [e for k in kinds for e in (("new", k, "ako"), (k, "new", "instance"))]
    one_by_one.add_frame("new", edges + [("new", v, key) for v, key in refs])
    at_once.add_new_frame("new", tuple(kinds), list(refs))
    assert _tables(at_once) == _tables(one_by_one)


def test_a_bulk_load_shares_one_value_tuples_of_the_same_value() -> None:
    net = Network()
    net.generic("thing", slots={"of": {"type": "frame"}})
    net.instance("owner")
    vector = (1.0, 2.0, 3.0)
    with net.bulk() as load:
        load.instance("t1", ("thing",), {"of": {"value": ["owner"]}, "at": {"value": [vector]}})
        load.instance("t2", ("thing",), {"of": {"value": ["owner"]}, "at": {"value": [vector]},
                                         "n": {"value": [(1, 2)]}})
        load.instance("t3", ("thing",), {"at": {"value": [tuple([1.0, 2.0, 3.0])]}, "n": {"value": [[1, 2]]}})
    v1, v2, v3 = (net._frames[n].values for n in ("t1", "t2", "t3"))
    assert v1["of"] is v2["of"] and v1["at"] is v2["at"]
    assert v3["at"] == v1["at"] and v3["at"] is not v1["at"]  # equal but another object: not looked for
    assert net.get("t2", "n") == ((1, 2),) == net.get("t3", "n")
    assert net.get("t1", "at") == ((1.0, 2.0, 3.0),)
    net.put("t1", "at", (4.0, 5.0, 6.0))  # a put replaces t1's tuple, t2's is as it was
    assert net.get("t1", "at") == ((1.0, 2.0, 3.0), (4.0, 5.0, 6.0)) and net.get("t2", "at") == ((1.0, 2.0, 3.0),)
    assert set(net.graph.successors("t1")) == {"thing", "owner"}
