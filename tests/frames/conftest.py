"""Fixtures and hypothesis strategies shared by the frame-system tests.

Strategies are handed out by session fixtures (drawn with ``st.data()``) rather than
imported, so the tests run under any pytest import mode.
"""

from __future__ import annotations

import pytest
from hypothesis import strategies as st

from frames import AKO, FRAME_TYPE, INSTANCE, DemonCall, DemonRegistry, Network

#: Plain data a slot may hold (finite floats only; lists come back as tuples).
scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(2**40), 2**40),
    st.floats(allow_nan=False, allow_infinity=False),
    st.text(max_size=8),
)
PLAIN_VALUES = st.recursive(
    scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=3),
        st.tuples(inner, inner, inner),
        st.dictionaries(st.text(max_size=4), inner, max_size=3),
    ),
    max_leaves=8,
)


class Recorder:
    """A registry whose demons note every call, plus a few with set behaviours."""

    def __init__(self) -> None:
        self.calls: list[tuple[str, str, str, object]] = []
        self.registry = DemonRegistry()
        reg = self.registry
        reg.add("note", self._note)
        reg.add("note2", self._note)
        reg.add("positive", lambda call: isinstance(call.value, (int, float)) and call.value > 0)
        reg.add("small", lambda call: isinstance(call.value, (int, float)) and call.value < 100)
        reg.add("boom", self._boom)
        reg.add("answer", lambda call: [42])
        reg.add("nothing", lambda call: [])
        reg.add("not_a_list", lambda call: 42)

    def _note(self, call: DemonCall) -> None:
        self.calls.append((call.event, call.frame, call.slot, call.value))

    def _boom(self, call: DemonCall) -> None:
        call.network.put(call.frame, "scratch", "touched")
        raise ValueError("boom went the demon")


@pytest.fixture
def recorder() -> Recorder:
    """A fresh recording registry."""
    return Recorder()


@pytest.fixture
def net(recorder: Recorder) -> Network:
    """A small network: ``thing`` <- ``part`` <- instances ``p1``, ``p2``; ``link`` holds frames."""
    net = Network(recorder.registry)
    net.generic("thing", slots={"colour": {"default": "grey"}, "link": {"type": FRAME_TYPE}, "scratch": {}})
    net.generic("part", ako=("thing",), slots={"size": {"require": "positive"}})
    net.instance("p1", ako=("part",))
    net.instance("p2", ako=("part",))
    return net


def frame_edges(net: Network) -> set[tuple[str, str, str]]:
    """The edges the frame-valued slots call for, computed through the public API only."""
    edges = set()
    for name in net:
        for slot in net.own_slots(name):
            framed = slot in (AKO, INSTANCE) or net.slot_info(name, slot).type == FRAME_TYPE
            if framed and net.source(name, slot).kind == "own":
                edges.update((name, value, slot) for value in net.get(name, slot))
    return edges


def graph_edges(net: Network) -> set[tuple[str, str, str]]:
    """The edges of the network's graph, keyed by slot."""
    return set(net.graph.edges(keys=True))


@pytest.fixture(scope="session")
def edges() -> tuple:
    """``(frame_edges, graph_edges)``: what the slots call for, and what the graph has."""
    return frame_edges, graph_edges


@pytest.fixture(scope="session")
def make_recorder() -> type[Recorder]:
    """The :class:`Recorder` class, for tests that build many networks (hypothesis)."""
    return Recorder


@pytest.fixture(scope="session")
def plain_values() -> st.SearchStrategy:
    """Any plain value a slot may hold."""
    return PLAIN_VALUES
