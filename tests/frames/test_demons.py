"""Tests of frames.demons: the registry and the one demon signature."""

from __future__ import annotations

import pytest

from frames import DemonCall, DemonRegistry, Network
from frames.errors import DuplicateNameError, InvalidValueError, UnknownDemonError


def test_register_decorator_and_add() -> None:
    """Both ways register a demon under its name and return it unchanged."""
    reg = DemonRegistry()

    @reg.register("first")
    def first(call: DemonCall) -> None:
        return None

    def second(call: DemonCall) -> None:
        return None

    assert reg.add("second", second) is second
    assert reg["first"] is first and reg["second"] is second
    assert "first" in reg and "third" not in reg
    assert list(reg) == ["first", "second"] and len(reg) == 2


def test_duplicate_name_refused() -> None:
    """A name is registered once."""
    reg = DemonRegistry()
    reg.add("d", print)
    with pytest.raises(DuplicateNameError, match="demon 'd' is already registered"):
        reg.add("d", print)


def test_not_callable_refused() -> None:
    """Only callables are demons."""
    with pytest.raises(InvalidValueError, match="demon 'd': expected a callable, got 3"):
        DemonRegistry().add("d", 3)  # type: ignore[arg-type]


def test_unknown_demon_lists_registered() -> None:
    """An unknown name is a KeyError that says which names there are."""
    reg = DemonRegistry()
    reg.add("known", print)
    with pytest.raises(UnknownDemonError, match=r"got 'nope' \(registered: known\)"):
        reg["nope"]


def test_demon_call_carries_everything() -> None:
    """A demon is told the network, frame, slot, value and event."""
    net = Network()
    call = DemonCall(net, "f", "s", 1, "if_added")
    assert (call.network, call.frame, call.slot, call.value, call.event) == (net, "f", "s", 1, "if_added")
