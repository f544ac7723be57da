"""Tests of marked_yaml.excerpt: values quoted in messages, cut short."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from marked_yaml.excerpt import EXCERPT, excerpt, shorten


@pytest.mark.parametrize(("value", "text"), [
    ("B1", "'B1'"),
    ("x" * EXCERPT, repr("x" * EXCERPT)),
    ("x" * 100, "'" + "x" * EXCERPT + "…' (100 characters)"),
    ("a\x00" * 50, "'" + "a\\x00" * 30 + "…' (100 characters)"),
    (12, "12"),
    (-(10**70), "-" + "1" + "0" * (EXCERPT - 2) + "…(71 digits)"),
    (10**5000, "an integer of about 5000 digits"),
    (1.5, "1.5"),
    (None, "None"),
    (["y" * 100], "['" + "y" * (EXCERPT - 2) + "… (104 characters)"),
], ids=["short", "at-the-limit", "long", "escaped", "int", "long-int", "huge-int", "float", "none", "list"])
def test_excerpt(value, text):
    """Short values are their repr; long ones their start, an ellipsis and their length."""
    assert excerpt(value) == text


@given(st.text(max_size=500), st.integers(min_value=1, max_value=80))
def test_excerpt_is_short(value, limit):
    """However long the value, its excerpt is bounded by the limit, not by the value.

    ``repr`` writes one character as at most ten (``\\U0001f600``), so the bound is ten per character
    quoted, plus the quotes, the ellipsis and the length.
    """
    assert len(excerpt(value, limit)) <= 10 * limit + 30


def test_shorten():
    """shorten cuts text, not a repr: no quotes added."""
    assert shorten("abc") == "abc"
    assert shorten("a" * 70, 3) == "aaa… (70 characters)"
