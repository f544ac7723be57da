"""Tests of frames.network: defining, putting, removing, facets, demons, delete, graph."""

from __future__ import annotations

import logging

import networkx as nx
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from frames import (
    ALL,
    AkoCycleError,
    DemonError,
    DemonRecursionError,
    DemonRegistry,
    DuplicateNameError,
    FrameError,
    FrameInUseError,
    InheritanceOrderError,
    InvalidValueError,
    Network,
    RequireError,
    UnknownDemonError,
    UnknownFrameError,
    UnknownSlotError,
    ValueCountError,
)


# ---------------------------------------------------------------- defining
def test_define_generic_and_instance(net: Network) -> None:
    """Frames are generic or instance, with ako links and their inverse."""
    assert net.is_generic("thing") and not net.is_generic("p1")
    assert net.get("p1", "ako") == ("part",)
    assert net.get("part", "instance") == ("p1", "p2")
    assert "p1" in net and "p9" not in net and len(net) == 4
    assert list(net) == ["thing", "part", "p1", "p2"]


def test_define_with_values_and_facets(recorder) -> None:
    """The slots argument takes facets and a list of values; demons fire for the values."""
    net = Network(recorder.registry)
    net.generic("g", slots={"s": {"if_added": "note"}})
    net.instance("x", ako="g", slots={"s": {"value": [1, (0, 0, 1)]}, "empty": {}})
    assert net.get("x", "s") == (1, (0, 0, 1))
    assert net.get("x", "empty") == ()
    assert recorder.calls == [("if_added", "x", "s", 1), ("if_added", "x", "s", (0, 0, 1))]


DEFINE_ERRORS = [
    ("duplicate", lambda n: n.generic("thing"), DuplicateNameError, "frame 'thing' is already defined"),
    ("bad name", lambda n: n.generic(""), InvalidValueError, "expected a non-empty string as a frame name, got ''"),
    ("unknown parent", lambda n: n.instance("x", ako="nope"), InvalidValueError, r"x\.ako: expected the name of a frame"),
    ("instance parent", lambda n: n.instance("x", ako="p1"), InvalidValueError, r"x\.ako: expected a generic frame, got instance 'p1'"),
    ("spec not a mapping", lambda n: n.instance("x", slots={"s": 3}), InvalidValueError, r"x\.s: expected a mapping of facets, got 3"),
    ("ako as a slot", lambda n: n.instance("x", slots={"ako": {}}), InvalidValueError, r"x\.ako: built-in slot"),
    ("value not a list", lambda n: n.instance("x", slots={"s": {"value": "abc"}}), InvalidValueError, r"x\.s: expected a list of values, got 'abc'"),
]


@pytest.mark.parametrize(("make", "error", "message"), [c[1:] for c in DEFINE_ERRORS], ids=[c[0] for c in DEFINE_ERRORS])
def test_define_errors_leave_nothing(net: Network, make, error: type, message: str) -> None:
    """A refused definition leaves no trace of the frame."""
    before = net.to_data()
    with pytest.raises(error, match=message):
        make(net)
    assert net.to_data() == before and "x" not in net.graph


# ---------------------------------------------------------------- put / remove / set
def test_put_is_multivalued_and_idempotent(recorder, net: Network) -> None:
    """A slot holds several values; putting one already there changes and fires nothing."""
    net.put_facet("thing", "tags", "if_added", "note")
    assert net.put("p1", "tags", "a") is True
    assert net.put("p1", "tags", "b") is True
    assert net.put("p1", "tags", "a") is False
    assert net.get("p1", "tags") == ("a", "b")
    assert [c[3] for c in recorder.calls] == ["a", "b"]


def test_put_tells_1_and_true_apart(net: Network) -> None:
    """1, 1.0 and True are three values."""
    for v in (1, 1.0, True):
        assert net.put("p1", "n", v)
    assert net.get("p1", "n") == (1, 1.0, True)


def test_put_vector_round_trips_as_tuple(net: Network) -> None:
    """A vector is one value, stored and returned as a tuple."""
    net.put("p1", "axis", [0.0, 0.0, 1.0])
    assert net.get("p1", "axis") == ((0.0, 0.0, 1.0),)


def test_remove_one_and_all(recorder, net: Network) -> None:
    """remove takes one value or ALL; each real removal fires if_removed."""
    net.put_facet("thing", "tags", "if_removed", "note")
    net.set("p1", "tags", ["a", "b", "c"])
    assert net.remove("p1", "tags", "b") is True
    assert net.remove("p1", "tags", "b") is False
    assert net.remove("p1", "tags") is True
    assert net.get("p1", "tags") == ()
    assert [c[3] for c in recorder.calls] == ["b", "a", "c"]
    assert net.remove("p1", "tags", ALL) is False


def test_remove_unknown_slot(net: Network) -> None:
    """Removing from a slot nobody knows is an error, not a silent no-op."""
    with pytest.raises(UnknownSlotError, match=r"p1\.nope: expected a slot of 'p1' or of its kinds, got 'nope'"):
        net.remove("p1", "nope", 1)


def test_set_fires_for_real_changes_only(recorder, net: Network) -> None:
    """set removes what goes, puts what comes, and keeps the order asked for."""
    net.put_facet("thing", "tags", "if_added", "note")
    net.put_facet("thing", "tags", "if_removed", "note")
    net.set("p1", "tags", ["a", "b"])
    recorder.calls.clear()
    assert net.set("p1", "tags", ["c", "b"]) is True
    assert recorder.calls == [("if_removed", "p1", "tags", "a"), ("if_added", "p1", "tags", "c")]
    assert net.get("p1", "tags") == ("c", "b")
    assert net.set("p1", "tags", ["b", "c"]) is True and net.get("p1", "tags") == ("b", "c")
    assert net.set("p1", "tags", ["b", "c"]) is False


def test_set_refuses_a_string(net: Network) -> None:
    """A string is not a list of values."""
    with pytest.raises(InvalidValueError, match=r"p1\.tags: expected a list of values, got 'abc'"):
        net.set("p1", "tags", "abc")


def test_put_unknown_frame(net: Network) -> None:
    """An unknown frame is a KeyError naming it."""
    with pytest.raises(UnknownFrameError, match="expected the name of a frame, got 'nope'"):
        net.put("nope", "s", 1)
    with pytest.raises(KeyError):
        net.get("nope", "s")


def test_put_refuses_non_plain_value(net: Network) -> None:
    """Values must be plain data."""
    with pytest.raises(InvalidValueError, match=r"p1\.s: expected plain data .* got set"):
        net.put("p1", "s", {1})


# ---------------------------------------------------------------- get
def test_get_lookup_order(recorder) -> None:
    """Own value, else inherited value, else default, else if_needed, else ()."""
    net = Network(recorder.registry)
    net.generic("g", slots={"v": {"value": ["inherited"]}, "d": {"default": "dflt"}, "n": {"if_needed": "answer"}, "e": {}})
    net.instance("x", ako="g", slots={"own": {"value": ["mine"]}})
    assert net.get("x", "own") == ("mine",)
    assert net.get("x", "v") == ("inherited",)
    assert net.get("x", "d") == ("dflt",)
    assert net.get("x", "n") == (42,)
    assert net.get("x", "e") == ()
    assert net.get("x", "n") == (42,) and net.source("x", "n").kind == "if_needed"  # not cached


def test_get_unknown_slot(net: Network) -> None:
    """A slot neither the frame nor its kinds know is an error."""
    with pytest.raises(UnknownSlotError, match=r"p1\.nope: expected a slot of 'p1' or of its kinds"):
        net.get("p1", "nope")


def test_if_needed_cache(recorder) -> None:
    """With cache: true the computed values become own values until removed."""
    net = Network(recorder.registry)
    net.generic("g", slots={"n": {"if_needed": "answer", "cache": True, "if_added": "note"}})
    net.instance("x", ako="g")
    assert net.get("x", "n") == (42,)
    assert net.source("x", "n").kind == "own"
    assert recorder.calls == [("if_added", "x", "n", 42)]
    net.remove("x", "n")
    assert net.source("x", "n").kind == "if_needed"


def test_if_needed_may_return_nothing(recorder) -> None:
    """An empty list means no value."""
    net = Network(recorder.registry)
    net.instance("x", slots={"n": {"if_needed": "nothing"}})
    assert net.get("x", "n") == ()


def test_if_needed_must_return_a_list(recorder) -> None:
    """A demon returning a bare value is a clear error."""
    net = Network(recorder.registry)
    net.instance("x", slots={"n": {"if_needed": "not_a_list"}})
    with pytest.raises(DemonError, match=r"x\.n: expected if_needed demon 'not_a_list' to return a list of values, got 42"):
        net.get("x", "n")


def test_get1(net: Network) -> None:
    """get1 gives the single value, a fallback for none, an error otherwise."""
    assert net.get1("p1", "colour") == "grey"
    assert net.get1("p1", "scratch", default=None) is None
    with pytest.raises(ValueCountError, match=r"p1\.scratch: expected exactly one value, got \[\]"):
        net.get1("p1", "scratch")
    net.set("p1", "scratch", [1, 2])
    with pytest.raises(ValueCountError, match=r"p1\.scratch: expected exactly one value, got \[1, 2\]"):
        net.get1("p1", "scratch", default=0)


# ---------------------------------------------------------------- facets
def test_put_facet_unknown_demon(net: Network) -> None:
    """A facet naming an unregistered demon is refused when written."""
    with pytest.raises(UnknownDemonError, match="expected the name of a registered demon, got 'ghost'"):
        net.put_facet("thing", "s", "if_added", "ghost")
    with pytest.raises(UnknownDemonError):
        net.instance("x", slots={"s": {"if_needed": "ghost"}})


FACET_ERRORS = [
    ("unknown facet", ("thing", "s", "colourful", 1), r"thing\.s: expected a facet among value, default"),
    ("cache not bool", ("thing", "s", "cache", 1), r"thing\.s: expected true or false for facet 'cache', got 1"),
    ("bad type", ("thing", "s", "type", "int"), r"thing\.s: expected 'frame' for facet 'type', got 'int'"),
    ("ako facet", ("thing", "ako", "default", 1), r"thing\.ako: expected a slot that may hold facets"),
    ("bad default", ("thing", "s", "default", {1}), r"thing\.s: expected plain data"),
]


@pytest.mark.parametrize("args,message", [c[1:] for c in FACET_ERRORS], ids=[c[0] for c in FACET_ERRORS])
def test_put_facet_errors(net: Network, args: tuple, message: str) -> None:
    """Each facet checks its datum."""
    with pytest.raises(InvalidValueError, match=message):
        net.put_facet(*args)


def test_put_and_remove_facets(net: Network) -> None:
    """List facets gain and lose names; others are replaced; changes are reported."""
    assert net.put_facet("thing", "s", "if_added", "note") is True
    assert net.put_facet("thing", "s", "if_added", "note") is False
    assert net.put_facet("thing", "s", "if_added", "note2") is True
    assert net.own_facets("thing", "s") == {"if_added": ("note", "note2")}
    assert net.remove_facet("thing", "s", "if_added", "note") is True
    assert net.remove_facet("thing", "s", "if_added", "note") is False
    assert net.put_facet("thing", "s", "default", 1) is True
    assert net.put_facet("thing", "s", "default", 1) is False
    assert net.put_facet("thing", "s", "default", 1.0) is True
    assert net.remove_facet("thing", "s", "if_added") is True
    assert net.own_facets("thing", "s") == {"default": 1.0}
    assert net.put_facet("p1", "s", "value", 3) is True and net.get("p1", "s") == (3,)
    assert net.remove_facet("p1", "s", "value", 3) is True


# ---------------------------------------------------------------- require
def test_require_refuses_and_names_everything(net: Network) -> None:
    """A failing require refuses the put, naming frame, slot, value and predicate."""
    with pytest.raises(RequireError, match=r"p1\.size: expected a value that passes require 'positive', got -3"):
        net.put("p1", "size", -3)
    assert net.get("p1", "size") == ()
    assert net.put("p1", "size", 3)


def test_require_inherited_from_every_kind(net: Network) -> None:
    """Requirements of all kinds apply; a block removes them."""
    net.put_facet("thing", "size", "require", "small")
    with pytest.raises(RequireError, match="require 'small', got 500"):
        net.put("p1", "size", 500)
    net.put_facet("p2", "size", "block", True)
    assert net.put("p2", "size", -500)


def test_require_in_a_transaction_rolls_back_everything(net: Network) -> None:
    """A failing require inside a transaction undoes the earlier steps too."""
    before = net.to_data()
    with pytest.raises(RequireError):
        with net.transaction():
            net.put("p1", "size", 5)
            net.put("p1", "link", "p2")
            net.put("p2", "size", 0)
    assert net.to_data() == before
    assert not net.graph.has_edge("p1", "p2", key="link")


# ---------------------------------------------------------------- demons
def test_raising_demon_leaves_everything_as_before(recorder, net: Network) -> None:
    """A demon that raises undoes the put and its own changes; the error names it."""
    net.put_facet("thing", "s", "if_added", "boom")
    before = net.to_data()
    with pytest.raises(DemonError, match=r"p1\.s: if_added demon 'boom' raised ValueError: boom went the demon") as info:
        net.put("p1", "s", 1)
    assert isinstance(info.value.__cause__, ValueError)
    assert net.to_data() == before
    assert net.get("p1", "scratch") == ()


def test_demon_recursion_bounded() -> None:
    """Demons that keep firing each other stop at the depth limit with the chain shown."""
    reg = DemonRegistry()

    @reg.register("bump")
    def bump(call) -> None:
        call.network.put(call.frame, call.slot, call.value + 1)

    net = Network(reg, max_demon_depth=5)
    net.instance("x", slots={"n": {"if_added": "bump"}})
    with pytest.raises(DemonRecursionError, match=r"expected demons nested at most 5 deep, got if_added 'bump' on x\.n -> .*") as info:
        net.put("x", "n", 0)
    assert str(info.value).count("->") == 5
    assert net.get("x", "n") == ()


def test_demon_chain_that_ends() -> None:
    """A demon that puts a value already there ends its chain (fires only on change)."""
    reg = DemonRegistry()

    @reg.register("mirror")
    def mirror(call) -> None:
        other = "b" if call.frame == "a" else "a"
        call.network.put(other, call.slot, call.value)

    net = Network(reg)
    net.generic("g", slots={"s": {"if_added": "mirror"}})
    net.instance("a", ako="g")
    net.instance("b", ako="g")
    net.put("a", "s", 7)
    assert net.get("b", "s") == (7,) and net.get("a", "s") == (7,)


def test_frame_errors_from_demons_pass_unchanged(net: Network) -> None:
    """A demon's own frame-system error reaches the caller as it is."""
    reg = net.registry
    reg.add("bad_put", lambda call: call.network.put(call.frame, "size", -1))
    net.put_facet("part", "s", "if_added", "bad_put")
    with pytest.raises(RequireError, match=r"p1\.size"):
        net.put("p1", "s", 1)


# ---------------------------------------------------------------- ako, inverse links
def test_ako_cycle_refused(net: Network) -> None:
    """An ako link that would make a frame a kind of itself is refused."""
    with pytest.raises(AkoCycleError, match=r"thing\.ako: expected a frame that is not a kind of 'thing', got 'part'"):
        net.put("thing", "ako", "part")
    with pytest.raises(AkoCycleError):
        net.put("thing", "ako", "thing")
    assert net.linearisation("part") == ("part", "thing")


def test_inconsistent_order_refused_and_rolled_back() -> None:
    """A link making C3 impossible is refused and leaves the links as they were."""
    net = Network()
    net.generic("x")
    net.generic("y", ako="x")
    with pytest.raises(InheritanceOrderError):
        net.generic("z", ako=("x", "y"))
    assert "z" not in net and net.get("x", "instance") == ("y",)


def test_instance_slot_is_the_inverse(net: Network) -> None:
    """Putting or removing on instance is the same as on the other frame's ako."""
    net.generic("other")
    net.put("other", "instance", "p1")
    assert net.get("p1", "ako") == ("part", "other")
    net.remove("other", "instance", "p1")
    assert net.get("p1", "ako") == ("part",)
    net.remove("part", "instance")
    assert net.get("part", "instance") == () and net.get("p2", "ako") == ()
    with pytest.raises(InvalidValueError, match="set ako instead"):
        net.set("part", "instance", ["p1"])


def test_ako_reorder_changes_linearisation() -> None:
    """set on ako reorders the parents, and with them the inheritance order."""
    net = Network()
    net.generic("a", slots={"s": {"value": ["a"]}})
    net.generic("b", slots={"s": {"value": ["b"]}})
    net.generic("c", ako=("a", "b"))
    net.instance("x", ako="c")
    assert net.get("x", "s") == ("a",)
    net.set("c", "ako", ["b", "a"])
    assert net.linearisation("x") == ("x", "c", "b", "a")
    assert net.get("x", "s") == ("b",)


def test_inherited_values_follow_changes_in_kinds(net: Network) -> None:
    """Changing a kind's value or default is seen at once by its instances."""
    assert net.get("p1", "colour") == ("grey",)
    net.put("thing", "colour", "red")
    assert net.get("p1", "colour") == ("red",)
    net.remove("thing", "colour")
    net.put_facet("part", "colour", "default", "blue")
    assert net.get("p1", "colour") == ("blue",)


# ---------------------------------------------------------------- frame-valued slots and delete
def test_frame_valued_slot_is_an_edge(net: Network) -> None:
    """Values of a slot typed 'frame' are edges keyed by the slot; others are strings."""
    net.put("p1", "link", "p2")
    net.put("p1", "label", "p2")
    assert net.graph.has_edge("p1", "p2", key="link")
    assert not net.graph.has_edge("p1", "p2", key="label")
    with pytest.raises(InvalidValueError, match=r"p1\.link: expected the name of a frame \(slot type 'frame'\), got 'ghost'"):
        net.put("p1", "link", "ghost")


def test_type_facet_change_resyncs_edges(net: Network) -> None:
    """Declaring or undeclaring a slot's type updates the edges of every frame below."""
    net.put("p1", "label", "p2")
    net.put_facet("thing", "label", "type", "frame")
    assert net.graph.has_edge("p1", "p2", key="label")
    net.remove_facet("thing", "label", "type")
    assert not net.graph.has_edge("p1", "p2", key="label")
    net.put("p1", "label", "not a frame")
    with pytest.raises(InvalidValueError, match=r"p1\.label: expected the name of a frame"):
        net.put_facet("thing", "label", "type", "frame")
    assert net.own_facets("thing", "label") == {}


def test_graph_is_read_only(net: Network) -> None:
    """The graph is a view: it cannot be changed behind the network's back."""
    with pytest.raises(nx.NetworkXError, match="Frozen graph"):
        net.graph.add_edge("p1", "p2", key="x")


def test_delete_removes_frame_edges_and_references(recorder, net: Network) -> None:
    """delete drops the frame, values naming it elsewhere (if_removed fires), and links."""
    net.put_facet("thing", "link", "if_removed", "note")
    net.put("p1", "link", "p2")
    net.put("p2", "link", "p2")
    net.delete("p2")
    assert "p2" not in net and "p2" not in net.graph
    assert net.get("p1", "link") == ()
    assert net.get("part", "instance") == ("p1",)
    assert ("if_removed", "p1", "link", "p2") in recorder.calls
    with pytest.raises(UnknownFrameError):
        net.get("p2", "link")


def test_delete_kind_in_use_refused(net: Network) -> None:
    """A kind that frames are still ako is not deleted."""
    with pytest.raises(FrameInUseError, match="cannot delete 'part': expected no frames ako it, got 'p1', 'p2'"):
        net.delete("part")


def test_delete_rolled_back(net: Network) -> None:
    """A delete inside a failed transaction comes back whole, instance order too."""
    net.instance("p3", ako="part")
    net.put("p1", "link", "p2")
    before = net.to_data()
    edges = set(net.graph.edges(keys=True))
    with pytest.raises(RuntimeError):
        with net.transaction():
            net.delete("p2")
            net.delete("p1")
            raise RuntimeError("undo")
    assert net.to_data() == before
    assert list(net.to_data()["frames"]["part"]["slots"]["instance"]["value"]) == ["p1", "p2", "p3"]
    assert set(net.graph.edges(keys=True)) == edges


# ---------------------------------------------------------------- tracing
def test_tracing(caplog: pytest.LogCaptureFixture, recorder, net: Network) -> None:
    """Puts, removes and demon firings are traced on the 'frames' logger."""
    net.put_facet("thing", "s", "if_added", "note")
    with caplog.at_level(logging.DEBUG, logger="frames"):
        net.put("p1", "s", 1)
        net.remove("p1", "s", 1)
    messages = [r.getMessage() for r in caplog.records if r.name == "frames"]
    assert messages == ["put p1.s 1", "demon if_added 'note' on p1.s value 1", "remove p1.s 1"]


# ---------------------------------------------------------------- the graph stays in step
FRAMES = ["a", "b", "c", "d"]
SLOTS = ["link", "label"]
OPS = st.one_of(
    st.tuples(st.just("put"), st.sampled_from(FRAMES), st.sampled_from(SLOTS), st.sampled_from(FRAMES + ["zz"])),
    st.tuples(st.just("remove"), st.sampled_from(FRAMES), st.sampled_from(SLOTS), st.sampled_from(FRAMES)),
    st.tuples(st.just("delete"), st.sampled_from(FRAMES), st.none(), st.none()),
    st.tuples(st.just("create"), st.sampled_from(FRAMES), st.none(), st.none()),
    st.tuples(st.just("ako"), st.sampled_from(FRAMES), st.sampled_from(["k1", "k2"]), st.none()),
    st.tuples(st.just("type"), st.sampled_from(["k1", "k2"]), st.sampled_from(SLOTS), st.booleans()),
    st.tuples(st.just("rollback"), st.sampled_from(FRAMES), st.sampled_from(SLOTS), st.sampled_from(FRAMES)),
)


def _apply(net: Network, op: tuple) -> None:
    kind, frame, slot, arg = op
    if kind == "put":
        net.put(frame, slot, arg)
    elif kind == "remove":
        net.remove(frame, slot, arg)
    elif kind == "delete":
        net.delete(frame)
    elif kind == "create":
        net.instance(frame, ako="k1")
    elif kind == "ako":
        net.put(frame, "ako", slot)
    elif kind == "type":
        if arg:
            net.put_facet(frame, slot, "type", "frame")
        else:
            net.remove_facet(frame, slot, "type")
    else:
        with net.transaction():
            net.put(frame, slot, arg)
            net.delete(arg)
            raise RuntimeError("roll back")


@settings(max_examples=150)
@given(ops=st.lists(OPS, max_size=25), data=st.data())
def test_graph_edges_equal_frame_valued_slots(edges, ops: list[tuple], data) -> None:
    """Through random puts, removes, deletes, type changes and rollbacks the graph's
    edges are exactly the values of frame-valued slots (ako and instance included)."""
    frame_edges, graph_edges = edges
    net = Network()
    net.generic("k1", slots={"link": {"type": "frame"}, "label": {}})
    net.generic("k2", slots={"label": {}})
    for name in FRAMES:
        net.instance(name, ako="k1")
    for op in ops:
        before = net.to_data()
        try:
            _apply(net, op)
        except (FrameError, RuntimeError):
            assert net.to_data() == before
        assert graph_edges(net) == frame_edges(net)
        assert set(net.graph.nodes) == set(net)
