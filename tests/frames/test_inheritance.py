"""Tests of frames.inheritance: C3 order, Z-order search, blocking, demon collection."""

from __future__ import annotations

import pytest

from frames import FrameError, InheritanceOrderError, Network
from frames.frame import Frame
from frames.inheritance import EMPTY, c3, combine, resolve

HIERARCHY = {
    "o": (),
    "a": ("o",),
    "b": ("o",),
    "c": ("o",),
    "d": ("a", "b"),
    "e": ("b", "c"),
    "k": ("d", "e"),
}


def _mro(name: str) -> tuple[str, ...]:
    return c3(name, HIERARCHY[name], _mro)


C3_CASES = [
    ("o", ("o",)),
    ("a", ("a", "o")),
    ("d", ("d", "a", "b", "o")),
    ("k", ("k", "d", "a", "e", "b", "c", "o")),
]


@pytest.mark.parametrize(("name", "order"), C3_CASES, ids=[name for name, _ in C3_CASES])
def test_c3_order(name: str, order: tuple[str, ...]) -> None:
    """C3 puts a frame first, parents in the given order, a shared top last (diamond)."""
    assert _mro(name) == order


def test_c3_inconsistent_order_refused() -> None:
    """Parents whose orders contradict each other have no linearisation."""
    local = {"x": (), "y": ("x",)}

    def mro(name: str) -> tuple[str, ...]:
        return c3(name, local[name], mro)

    with pytest.raises(InheritanceOrderError, match=r"z: expected ako links with a consistent inheritance order, got \('x', 'y'\)"):
        c3("z", ("x", "y"), mro)


def _frame(name: str, values: dict | None = None, facets: dict | None = None) -> Frame:
    frame = Frame(name, generic=True)
    frame.values.update(values or {})
    frame.facets_to_write().update(facets or {})
    return frame


Z_CASES = [
    ("value before default on the same frame", [_frame("a", {"s": (1,)}, {"s": {"default": 2}})], ("inherited", "a", (1,))),
    ("default before if_needed", [_frame("a", None, {"s": {"default": 2, "if_needed": "d"}})], ("default", "a", 2)),
    ("if_needed with cache flag", [_frame("a", None, {"s": {"if_needed": "d", "cache": True}})], ("if_needed", "a", ("d", True))),
    (
        "a near default beats a far value (Z, not N)",
        [_frame("near", None, {"s": {"default": "near"}}), _frame("far", {"s": ("far",)})],
        ("default", "near", "near"),
    ),
    ("empty values are skipped", [_frame("a", {"s": ()}), _frame("b", {"s": (3,)})], ("inherited", "b", (3,))),
]


@pytest.mark.parametrize(("chain", "found"), [(c, f) for _, c, f in Z_CASES], ids=[case[0] for case in Z_CASES])
def test_resolve_z_order(chain: list[Frame], found: tuple) -> None:
    """At each frame: values, then default, then if_needed, before going up."""
    assert resolve(chain, "s").found == found


def test_resolve_unknown_slot_is_empty() -> None:
    """A slot no frame mentions is not known."""
    assert resolve([_frame("a", {"t": (1,)})], "s") is EMPTY


def test_resolve_collects_demons_most_specific_first() -> None:
    """Demons and requirements come from the whole chain, each name once."""
    chain = [
        _frame("a", None, {"s": {"if_added": ("x", "y"), "require": ("r1",)}}),
        _frame("b", None, {"s": {"if_added": ("y", "z"), "if_removed": ("w",), "require": ("r2",), "type": "frame"}}),
    ]
    info = resolve(chain, "s")
    assert info.if_added == ("x", "y", "z")
    assert info.if_removed == ("w",)
    assert info.require == ("r1", "r2")
    assert info.type == "frame"


def test_resolve_block_stops_the_search() -> None:
    """Nothing above a frame with block: true is seen for that slot."""
    chain = [_frame("a", None, {"s": {"block": True}}), _frame("b", {"s": (1,)}, {"s": {"require": ("r",)}})]
    info = resolve(chain, "s")
    assert info.found is None and info.require == () and info.blocked and info.known


def test_combine_own_values_in_front() -> None:
    """A frame's own values come before its kinds'; own facets merge with theirs."""
    tail = resolve([_frame("g", {"s": (1,)}, {"s": {"if_added": ("t",)}})], "s")
    own = _frame("x", {"s": (5,)}, {"s": {"if_added": ("o",)}})
    info = combine(own, "s", tail)
    assert info.found == ("own", "x", (5,))
    assert info.if_added == ("o", "t")
    plain_own = _frame("y", {"s": ()})
    assert combine(plain_own, "s", tail).found == ("inherited", "g", (1,))


def test_combine_own_block_hides_kinds() -> None:
    """An own block facet hides the kinds' values and demons."""
    tail = resolve([_frame("g", {"s": (1,)}, {"s": {"if_added": ("t",)}})], "s")
    info = combine(_frame("x", None, {"s": {"block": True}}), "s", tail)
    assert info.found is None and info.if_added == ()


def test_network_diamond_inheritance() -> None:
    """In a diamond the left branch wins and the shared top is searched last."""
    net = Network()
    net.generic("top", slots={"s": {"value": ["top"]}, "t": {"value": ["top"]}})
    net.generic("left", ako="top", slots={"s": {"default": "left"}})
    net.generic("right", ako="top", slots={"s": {"value": ["right"]}, "t": {"value": ["right"]}})
    net.instance("x", ako=("left", "right"))
    assert net.linearisation("x") == ("x", "left", "right", "top")
    assert net.get("x", "s") == ("left",)
    assert net.get("x", "t") == ("right",)


def test_network_block() -> None:
    """A block on an intermediate kind hides the top's value from everything below."""
    net = Network()
    net.generic("top", slots={"s": {"value": [1]}})
    net.generic("mid", ako="top", slots={"s": {"block": True}})
    net.instance("x", ako="mid")
    assert net.get("x", "s") == ()
    assert net.source("x", "s").kind == "none"
    net.remove_facet("mid", "s", "block")
    assert net.get("x", "s") == (1,)


def test_errors_are_frame_errors() -> None:
    """The inheritance errors belong to the frame system's tree."""
    assert issubclass(InheritanceOrderError, FrameError)
