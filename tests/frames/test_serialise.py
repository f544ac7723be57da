"""Serialisation: a whole network to plain data, YAML and JSON and back, exactly; bad data refused."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from frames import FRAME_TYPE, DataError, Network, from_data, from_json, from_yaml, to_data, to_json, to_yaml


def rich(recorder) -> Network:
    """A network using every facet, multiple inheritance, frame-valued slots and odd values."""
    net = Network(recorder.registry)
    net.generic("thing", slots={"colour": {"default": "grey"}, "link": {"type": FRAME_TYPE},
                                "size": {"require": "positive", "if_added": "note"},
                                "answer": {"if_needed": "answer", "cache": True}})
    net.generic("left", ("thing",))
    net.generic("right", ("thing",), {"colour": {"block": True}})
    net.generic("both", ("left", "right"))
    net.instance("a", ("both",), {"size": {"value": [3, 2.5]}, "pose": {"value": [((1.0, 0.0), (0.0, 1.0))]},
                                   "meta": {"value": [{"k": (1, 2), "flag": True, "none": None}]}})
    net.instance("b", ("thing",), {"link": {"value": ["a"]}, "size": {"value": [1]}})
    net.instance("c", ("thing",))
    net.put("a", "link", "b")
    net.put("a", "link", "c")
    net.get("a", "answer")  # cached: now an own value
    return net


def same_network(a: Network, b: Network) -> None:
    assert list(a) == list(b)
    assert to_data(a) == to_data(b)
    for name in a:
        assert a.linearisation(name) == b.linearisation(name)
        for slot in a.slots(name):
            assert a.get(name, slot) == b.get(name, slot), (name, slot)
            assert [type(v) for v in a.get(name, slot)] == [type(v) for v in b.get(name, slot)]
    assert sorted(a.graph.edges(keys=True)) == sorted(b.graph.edges(keys=True))
    assert a.get("thing", "instance") == b.get("thing", "instance")


def test_same_network_can_fail(recorder):
    """The comparison above tells networks apart (so the round-trip tests could fail)."""
    a, b = rich(recorder), rich(recorder)
    b.put("c", "size", 9)
    with pytest.raises(AssertionError):
        same_network(a, b)


@pytest.mark.parametrize("dump, load", [
    (to_data, from_data), (to_yaml, from_yaml), (to_json, from_json),
], ids=["data", "yaml", "json"])
def test_round_trip_is_exact(recorder, dump, load):
    """Frames, values (a vector stays a tuple), facets, instance order and the graph come back."""
    net = rich(recorder)
    back = load(dump(net), recorder.registry)
    same_network(net, back)
    assert back.get1("a", "pose") == ((1.0, 0.0), (0.0, 1.0))
    assert back.source("a", "answer").kind == "own"
    assert back.get("both", "colour") == ()  # blocked on right, before thing's default


def test_loading_fires_nothing(recorder):
    net = rich(recorder)
    recorder.calls.clear()
    from_data(to_data(net), recorder.registry)
    assert recorder.calls == []


def test_demons_still_work_after_loading(recorder):
    back = from_data(to_data(rich(recorder)), recorder.registry)
    recorder.calls.clear()
    back.put("c", "size", 7)
    assert recorder.calls == [("if_added", "c", "size", 7)]
    with pytest.raises(Exception, match="positive"):
        back.put("c", "size", -1)


@pytest.mark.parametrize("data, message", [
    ([], "expected a mapping with keys 'version' and 'frames'"),
    ({"version": 2, "frames": {}}, "version: expected 1, got 2"),
    ({"version": 1, "frames": {"x": {"generic": "yes", "slots": {}}}}, r"frames\.x: expected a mapping \{generic"),
    ({"version": 1, "frames": {"x": {"generic": False, "slots": {"s": {"value": 3}}}}},
     r"frames\.x\.slots\.s\.value: expected a list of values, got 3"),
    ({"version": 1, "frames": {"x": {"generic": False, "slots": {"s": {"if_added": ["nope"]}}}}},
     "expected the name of a registered demon, got 'nope'"),
    ({"version": 1, "frames": {"x": {"generic": False, "slots": {"ako": {"value": ["missing"]}}}}}, "missing"),
    ({"version": 1, "frames": {"x": {"generic": False, "slots": {"s": {"colour": 1}}}}},
     r"expected a facet among value"),
    ({"version": 1, "frames": {"x": {"generic": False, "slots": {"s": {"value": [1, 2, 1]}}}}},
     r"frames\.x\.slots\.s\.value: expected each value once, got \[1, 2, 1\]"),
], ids=["not-a-mapping", "version", "generic-flag", "value-not-list", "unknown-demon", "ako-missing", "facet",
        "repeated-value"])
def test_bad_data_is_refused(recorder, data, message):
    with pytest.raises(DataError, match=message):
        from_data(data, recorder.registry)


def test_every_problem_is_reported(recorder):
    data = {"version": 1, "frames": {
        "x": {"generic": False, "slots": {"s": {"value": 3}}},
        "y": {"generic": False, "slots": {"t": {"if_needed": "nope"}}},
    }}
    with pytest.raises(DataError) as info:
        from_data(data, recorder.registry)
    lines = str(info.value).splitlines()
    assert len(lines) == 2 and "frames.x" in lines[0] and "nope" in lines[1]


def test_yaml_is_loaded_safely(recorder):
    with pytest.raises(DataError):
        from_yaml("!!python/object/apply:os.system ['echo hi']", recorder.registry)


def test_a_large_slot_round_trips(recorder):
    """A slot of many values (kept as a set) comes back with its values in order, and stays a set."""
    net = Network(recorder.registry)
    net.generic("thing", slots={"tags": {}})
    net.instance("x", ("thing",), {"tags": {"value": list(range(100)) + [1.0, True]}})
    back = from_json(to_json(net), recorder.registry)
    assert back.get("x", "tags") == tuple(range(100)) + (1.0, True)
    assert back.put("x", "tags", 1) is False and back.put("x", "tags", "new") is True


@settings(max_examples=40)
@given(st.data())
def test_random_values_round_trip(plain_values, data):
    """Law: any plain value put in a slot survives YAML and JSON exactly, types included."""
    net = Network()
    net.generic("thing")
    net.instance("x", ("thing",))
    values = data.draw(st.lists(plain_values, max_size=4))
    for v in values:
        net.put("x", "s", v)
    for dump, load in ((to_yaml, from_yaml), (to_json, from_json)):
        same_network(net, load(dump(net)))


def test_the_data_form_loads_only_into_an_empty_network() -> None:
    """load_into fills a new network (Network.from_data uses it); one that holds frames is refused."""
    from frames.snapshot import load_into

    net = Network()
    net.generic("thing")
    data = to_data(net)
    assert Network.from_data(data).to_data() == data
    with pytest.raises(ValueError, match="expected an empty network"):
        load_into(net, data)
