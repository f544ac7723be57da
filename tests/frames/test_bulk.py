"""Tests of frames.bulk: many frames written as a state, the same as putting them, all or nothing."""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from frames import (
    DuplicateNameError,
    FrameError,
    InheritanceOrderError,
    InvalidValueError,
    Network,
    NetworkBusyError,
)
from frames.valueset import LARGE


def _kinds(net: Network) -> Network:
    net.generic("thing", slots={"link": {"type": "frame", "if_added": "note"}, "tags": {"if_added": "note"},
                                "size": {"require": "positive"}})
    net.generic("part", ako=("thing",))
    net.generic("other", slots={"link": {}})
    net.generic("both", ako=("part", "other"))
    return net


def _state(net: Network) -> tuple:
    """Everything in order: frames, values, facets, instance lists, and the graph's nodes, edges and in-edges."""
    g = net.graph
    return json.dumps(net.to_data()), list(g.nodes), list(g.edges(keys=True)), [list(g.in_edges(n, keys=True))
                                                                               for n in g]


CALLS = [
    ("instance", "p1", ("part",), {"tags": {"value": ["a", "b", "a"]}, "empty": {}, "none": {"value": []}}),
    ("instance", "p2", ("part", "part"), {"link": {"value": ["p1"]}, "size": {"value": [-1]},
                                          "at": {"value": [[0, 0, 1.5]]}}),
    ("instance", "p3", "other", {"link": {"value": ["not a frame"]}}),
    ("instance", "p4", ("both",), {"link": {"value": ["p3", "p1"]}}),
    ("put", "p1", "link", "p2"),
    ("put", "p1", "link", "p2"),
    ("put", "p1", "tags", "c"),
    ("put", "p2", "new", (1, 2)),
] + [("put", "p1", "tags", i) for i in range(LARGE + 3)] + [("put", "p3", "tags", 5)]


def _run(target, calls) -> None:
    for call in calls:
        if call[0] == "instance":
            target.instance(*call[1:])
        else:
            target.put(*call[1:])


def test_a_bulk_load_makes_what_the_same_calls_make(recorder) -> None:
    """Frames, values (repeats dropped), empty slots, edges, instance lists, all in the same order;
    no demon fires and no require runs (size -1 is taken: a state, not a history)."""
    by_put, bulk = _kinds(Network(recorder.registry)), _kinds(Network(recorder.registry))
    with by_put.transaction():
        by_put.remove_facet("thing", "size", "require")  # puts would refuse -1
        _run(by_put, CALLS)
        by_put.put_facet("thing", "size", "require", "positive")
    recorder.calls.clear()
    with bulk.bulk() as load:
        _run(load, CALLS)
    assert recorder.calls == []
    assert _state(bulk) == _state(by_put)
    assert bulk.get("p1", "tags")[:3] == ("a", "b", "c") and bulk.get("p3", "link") == ("not a frame",)
    bulk.put("p1", "tags", "later")  # the network takes changes again once the load ends
    assert bulk.get("p1", "tags")[-1] == "later"


REFUSALS = [
    ("duplicate", ("instance", "p1", ("part",), None), DuplicateNameError, "frame 'p1' is already defined"),
    ("bad name", ("instance", "", ("part",), None), InvalidValueError, "expected a non-empty string as a frame name"),
    ("unknown kind", ("instance", "x", ("nope",), None), InvalidValueError, r"x\.ako: expected the name of a frame"),
    ("instance kind", ("instance", "x", ("p1",), None), InvalidValueError, r"x\.ako: expected a generic frame"),
    ("no order", ("instance", "x", ("thing", "part"), None), InheritanceOrderError, "consistent inheritance order"),
    ("facet", ("instance", "x", ("part",), {"s": {"default": 1}}), InvalidValueError, "expected only values"),
    ("not a list", ("instance", "x", ("part",), {"s": {"value": "abc"}}), InvalidValueError, "expected a list"),
    ("spec", ("instance", "x", ("part",), {"s": 3}), InvalidValueError, "expected a mapping of facets"),
    ("built-in slot", ("instance", "x", ("part",), {"ako": {}}), InvalidValueError, "built-in slot"),
    ("bad value", ("instance", "x", ("part",), {"s": {"value": [float("nan")]}}), InvalidValueError, "finite"),
    ("no such frame", ("instance", "x", ("part",), {"link": {"value": ["zz"]}}), InvalidValueError,
     r"x\.link: expected the name of a frame \(slot type 'frame'\), got 'zz'"),
    ("put to no frame", ("put", "p1", "link", "zz"), InvalidValueError, r"p1\.link: expected the name of a frame"),
    ("put to a kind", ("put", "part", "tags", 1), InvalidValueError, "expected a value of an instance frame"),
    ("put ako", ("put", "p1", "ako", "other"), InvalidValueError, "built-in slot 'ako'"),
    ("unknown frame", ("put", "zz", "tags", 1), FrameError, "expected the name of a frame, got 'zz'"),
]


@pytest.mark.parametrize(("call", "error", "message"), [r[1:] for r in REFUSALS], ids=[r[0] for r in REFUSALS])
def test_a_refused_call_undoes_the_whole_load(recorder, call, error, message) -> None:
    """A call refused inside the load raises as the network would, and the network is as before the load."""
    net = _kinds(Network(recorder.registry))
    net.instance("p1", ako="part", slots={"tags": {"value": list(range(LARGE))}})
    before = _state(net)
    with pytest.raises(error, match=message), net.bulk() as load:
        load.instance("new", ("part",), {"link": {"value": ["p1"]}, "tags": {"value": [1]}})
        load.put("p1", "link", "new")
        load.put("p1", "tags", "grown past LARGE")
        load.put("new", "tags", 2)
        _run(load, [call])
    assert _state(net) == before


def test_the_network_refuses_other_changes_during_a_load(net: Network) -> None:
    """No put, transaction or other bulk load while one is open; and none may open inside a transaction."""
    with net.bulk() as load:
        load.put("p1", "tags", 1)
        with pytest.raises(NetworkBusyError, match="in a bulk load"):
            net.put("p1", "tags", 2)
        with pytest.raises(NetworkBusyError, match="in a bulk load"), net.bulk():
            pass
        assert net.get("p1", "tags") == (1,)  # reading is fine
    with pytest.raises(NetworkBusyError, match="expected no open transaction, got 1"), net.transaction():
        with net.bulk():
            pass
    assert net.put("p1", "tags", 2) is True


OLD = ["p1", "q1", "q2"]  # frames there before the load
NEW = [f"n{i}" for i in range(6)]
TARGETS = st.sampled_from(OLD * 8 + NEW + ["zz"])  # zz names no frame, nor does a new one not yet made: refused
LOAD_OPS = st.lists(st.one_of(
    st.tuples(st.just("instance"), st.sampled_from(NEW), st.sampled_from(["part"] * 12 + ["both", "other", "nope"]),
              st.lists(TARGETS, max_size=3)),
    st.tuples(st.just("put"), st.sampled_from(OLD * 6 + NEW[:1]), st.just("link"), TARGETS),
    st.tuples(st.just("put"), st.sampled_from(OLD * 6 + NEW[:1]), st.just("tags"), st.integers(0, LARGE + 3)),
), max_size=10, unique_by=lambda op: ("new", op[1]) if op[0] == "instance" else op)


@settings(max_examples=150, deadline=None)
@given(LOAD_OPS)
def test_random_loads_are_the_same_calls_or_nothing(make_recorder, ops: list[tuple]) -> None:
    """A random bulk load ends as the same calls on the network would (whose demons here only
    take notes), or, when one call is refused, leaves the network exactly as it was."""
    recorder = make_recorder()
    bulk, by_put = _kinds(Network(recorder.registry)), _kinds(Network(recorder.registry))
    for net in (bulk, by_put):
        for name in OLD:
            net.instance(name, ako="part", slots={"tags": {"value": list(range(LARGE))}})
    before = _state(bulk)
    refused = None
    try:
        with bulk.bulk() as load:
            for op in ops:
                if op[0] == "instance":
                    load.instance(op[1], (op[2],), {"link": {"value": op[3]}})
                else:
                    load.put(*op[1:])
    except FrameError as err:
        refused = err
    if refused is not None:
        assert _state(bulk) == before
        return
    for op in ops:
        if op[0] == "instance":
            by_put.instance(op[1], (op[2],), {"link": {"value": op[3]}})
        else:
            by_put.put(*op[1:])
    assert _state(bulk) == _state(by_put)
