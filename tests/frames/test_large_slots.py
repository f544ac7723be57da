"""Tests of slots with many values: the same values, order, demons and rollbacks as a small slot."""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from frames import ALL, FrameError, Network
from frames.valueset import LARGE, ValueSet


@pytest.fixture
def many(recorder) -> Network:
    """A network whose ``kind`` has a frame-valued ``links`` slot noted by demons, and ``LARGE + 5`` targets."""
    net = Network(recorder.registry)
    net.generic("kind", slots={"links": {"type": "frame", "if_added": "note", "if_removed": "note"}, "tags": {}})
    net.instance("hub", ako="kind")
    for i in range(LARGE + 5):
        net.instance(f"t{i}", ako="kind")
    return net


def _state(net: Network) -> tuple:
    """The values in order (to_data, as JSON text), and the graph's edges (a set: an edge a
    rollback puts back comes last among its frame's, as networkx re-adds it)."""
    return json.dumps(net.to_data()), set(net.graph.edges(keys=True))


def test_a_growing_slot_reads_as_a_tuple_in_order(many: Network, recorder) -> None:
    """Past LARGE values the slot is kept as a set, yet get returns the tuple in order and demons fire once each."""
    names = [f"t{i}" for i in range(LARGE + 5)]
    for name in names:
        assert many.put("hub", "links", name) is True
    assert many.put("hub", "links", "t3") is False
    assert isinstance(many._frames["hub"].values["links"], ValueSet)
    assert many.get("hub", "links") == tuple(names)
    assert many.neighbours("hub", "links") == tuple(names)
    assert [c[3] for c in recorder.calls] == names
    assert many.frames_where("links", "t7") == ("hub",)
    assert many.slot_info("hub", "links").found == ("own", "hub", tuple(names))


def test_removing_from_a_large_slot(many: Network, recorder) -> None:
    """A value removed from the middle goes, its edge with it, and if_removed fires for it."""
    names = [f"t{i}" for i in range(LARGE + 5)]
    for name in names:
        many.put("hub", "links", name)
    recorder.calls.clear()
    assert many.remove("hub", "links", "t4") is True
    assert many.get("hub", "links") == tuple(n for n in names if n != "t4")
    assert not many.graph.has_edge("hub", "t4", key="links")
    assert recorder.calls == [("if_removed", "hub", "links", "t4")]
    many.delete("t5")  # deleting a frame takes it out of the large slot naming it
    assert "t5" not in many.get("hub", "links")


def test_a_rollback_restores_a_large_slot_exactly(many: Network) -> None:
    """Adds and removes inside a failed transaction are undone: the values, their order, the edges."""
    names = [f"t{i}" for i in range(LARGE + 5)]
    for name in names[:-3]:
        many.put("hub", "links", name)
    before = _state(many)
    with pytest.raises(RuntimeError), many.transaction():
        many.remove("hub", "links", "t2")
        many.put("hub", "links", names[-1])
        many.remove("hub", "links", "t9")
        many.remove("hub", "links", ALL)
        many.put("hub", "links", names[-2])
        raise RuntimeError("roll back")
    assert _state(many) == before


def test_set_on_a_large_slot(many: Network) -> None:
    """set makes the slot exactly the values given, in that order, large or small."""
    names = [f"t{i}" for i in range(LARGE + 5)]
    many.set("hub", "links", names)
    assert many.get("hub", "links") == tuple(names)
    many.set("hub", "links", list(reversed(names)))
    assert many.get("hub", "links") == tuple(reversed(names))
    many.set("hub", "links", names[:2])
    assert many.get("hub", "links") == tuple(names[:2])


VALUES = st.integers(0, 3 * LARGE)
SLOT_OPS = st.lists(st.one_of(
    st.tuples(st.just("put"), VALUES),
    st.tuples(st.just("remove"), VALUES),
    st.tuples(st.just("set"), st.lists(VALUES, max_size=2 * LARGE)),
    st.tuples(st.just("refused"), st.lists(VALUES, max_size=LARGE)),
), max_size=40)


@settings(max_examples=100, deadline=None)
@given(SLOT_OPS)
def test_a_slot_behaves_as_a_list_of_distinct_values(ops: list[tuple]) -> None:
    """Through puts, removes, sets and refused transactions across the size where a slot
    changes form, the slot holds what a list of distinct values would."""
    net = Network()
    net.generic("kind", slots={"tags": {}})
    net.instance("x", ako="kind")
    model: list[int] = []
    for op, arg in ops:
        if op == "put":
            assert net.put("x", "tags", arg) is (arg not in model)
            model += [] if arg in model else [arg]
        elif op == "remove":
            assert net.remove("x", "tags", arg) is (arg in model)
            model = [v for v in model if v != arg]
        elif op == "set":
            net.set("x", "tags", arg)
            model = list(dict.fromkeys(arg))
        else:
            before = net.to_data()
            with pytest.raises(FrameError):
                with net.transaction():
                    for v in arg:
                        net.put("x", "tags", v)
                    net.remove("x", "tags", ALL)
                    net.put("x", "tags", float("nan"))  # refused: rolls the whole transaction back
            assert net.to_data() == before
        assert net.get("x", "tags") == tuple(model)
