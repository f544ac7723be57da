"""Tests of frames.queries: slots, kinds, frames by value, neighbours, sources."""

from __future__ import annotations

import pytest

from frames import ANY, Network, Source, UnknownFrameError, UnknownSlotError


@pytest.fixture
def kinds(recorder) -> Network:
    """``top`` <- ``mid`` <- ``low``; ``side``; instances ``x`` (low), ``y`` (mid, side)."""
    net = Network(recorder.registry)
    net.generic("top", slots={"v": {"value": ["top"]}, "d": {"default": 0}, "n": {"if_needed": "answer"}, "ref": {"type": "frame"}})
    net.generic("mid", ako="top")
    net.generic("low", ako="mid", slots={"w": {}})
    net.generic("side")
    net.instance("x", ako="low", slots={"own": {"value": [1]}})
    net.instance("y", ako=("mid", "side"), slots={"ref": {"value": ["x"]}, "own": {"value": [2]}})
    return net


def test_own_slots_and_slots(kinds: Network) -> None:
    """own_slots lists the frame's own; slots adds its kinds' in inheritance order."""
    assert kinds.own_slots("x") == ("ako", "own")
    assert kinds.own_slots("mid") == ("ako", "instance")
    assert kinds.slots("x") == ("ako", "own", "w", "v", "d", "n", "ref")


def test_isa_and_linearisation(kinds: Network) -> None:
    """isa follows ako transitively; a frame is its own kind."""
    assert kinds.isa("x", "top") and kinds.isa("x", "x") and kinds.isa("y", "side")
    assert not kinds.isa("x", "side") and not kinds.isa("top", "x")
    assert kinds.linearisation("y") == ("y", "mid", "top", "side")
    with pytest.raises(UnknownFrameError):
        kinds.isa("x", "ghost")


def test_frames_of_kind(kinds: Network) -> None:
    """Every frame below a kind, generic and instance, breadth first; instances_of filters."""
    assert kinds.frames_of_kind("top") == ("mid", "low", "y", "x")
    assert kinds.instances_of("top") == ("y", "x")
    assert kinds.frames_of_kind("side") == ("y",)
    assert kinds.frames_of_kind("x") == ()


def test_frames_where(kinds: Network) -> None:
    """frames_where matches own values (or any own value)."""
    assert kinds.frames_where("own", 2) == ("y",)
    assert kinds.frames_where("own") == ("x", "y")
    assert kinds.frames_where("own", ANY) == ("x", "y")
    assert kinds.frames_where("v", "top") == ("top",)
    assert kinds.frames_where("own", 2.0) == ()


def test_neighbours(kinds: Network) -> None:
    """Neighbours are the frames named by frame-valued slots, filtered by slot."""
    assert kinds.neighbours("y") == ("mid", "side", "x")
    assert kinds.neighbours("y", "ref") == ("x",)
    assert kinds.neighbours("top", "instance") == ("mid",)


SOURCES = [
    ("x", "own", Source("own", "x")),
    ("x", "v", Source("inherited", "top")),
    ("x", "d", Source("default", "top")),
    ("x", "n", Source("if_needed", "top")),
    ("x", "w", Source("none", None)),
    ("x", "ako", Source("own", "x")),
    ("x", "instance", Source("none", None)),
    ("top", "instance", Source("own", "top")),
]


@pytest.mark.parametrize(("frame", "slot", "expected"), SOURCES, ids=[f"{f}.{s}" for f, s, _ in SOURCES])
def test_source(recorder, kinds: Network, frame: str, slot: str, expected: Source) -> None:
    """source says where get would look, without firing if_needed."""
    assert kinds.source(frame, slot) == expected
    assert recorder.calls == []


def test_source_unknown_slot(kinds: Network) -> None:
    """source of a slot nobody knows is an error, as for get."""
    with pytest.raises(UnknownSlotError, match=r"x\.ghost: expected a slot of 'x' or of its kinds"):
        kinds.source("x", "ghost")


def test_own_facets_is_a_copy(kinds: Network) -> None:
    """own_facets cannot change the network."""
    facets = kinds.own_facets("top", "d")
    facets["default"] = 9
    assert kinds.get("x", "d") == (0,)
