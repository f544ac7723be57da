"""Tests of frames.frame: the frame record and the Source and SlotInfo values."""

from __future__ import annotations

import dataclasses

import pytest

from frames.frame import FACETS, LIST_FACETS, SOURCE_KINDS, Frame, SlotInfo, Source


def test_frame_starts_empty() -> None:
    """A new frame holds no values, facets or instances."""
    frame = Frame("f", generic=True)
    assert (frame.values, frame.facets, frame.instances) == ({}, {}, {})
    assert repr(frame) == "<Frame generic 'f'>"
    assert repr(Frame("g", generic=False)) == "<Frame instance 'g'>"


def test_source_is_frozen() -> None:
    """A Source is a value: equal by content, not changeable."""
    assert Source("own", "f") == Source("own", "f")
    with pytest.raises(dataclasses.FrozenInstanceError):
        Source("own", "f").kind = "none"  # type: ignore[misc]


def test_vocabulary() -> None:
    """The list facets are facets; the source kinds are the documented five."""
    assert set(LIST_FACETS) <= set(FACETS)
    assert SOURCE_KINDS == ("own", "inherited", "default", "if_needed", "none")
    assert SlotInfo().known is False and SlotInfo().found is None
