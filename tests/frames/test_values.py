"""Tests of frames.values: plain data checked, normalised and compared strictly."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from hypothesis import given
from hypothesis import strategies as st

from frames.errors import InvalidValueError
from frames.values import ALL, ANY, check_name, index_of, plain, same, to_plain


class _Float(float):
    pass


class _Int(int):
    pass


class _Str(str):
    pass


NORMALISED = [
    ("text", "text"),
    (3, 3),
    (2.5, 2.5),
    (True, True),
    (None, None),
    ([1, 2, 3], (1, 2, 3)),
    ((0.0, 0.0, 1.0), (0.0, 0.0, 1.0)),
    ([[1, 2], [3]], ((1, 2), (3,))),
    (_Float(1.5), 1.5),
    (_Int(7), 7),
    (_Str("s"), "s"),
]


@pytest.mark.parametrize(("given_", "stored"), NORMALISED, ids=[repr(g) for g, _ in NORMALISED])
def test_plain_normalises(given_: object, stored: object) -> None:
    """Lists become tuples and numeric or string subclasses their base type."""
    result = plain(given_, "f.s")
    assert same(result, stored)


def test_plain_dict_is_read_only() -> None:
    """A dict value is stored as a read-only mapping equal to it."""
    stored = plain({"a": [1, 2]}, "f.s")
    assert isinstance(stored, MappingProxyType)
    assert stored == {"a": (1, 2)}
    with pytest.raises(TypeError):
        stored["b"] = 1  # type: ignore[index]


REFUSED = [
    ({1, 2}, r"f\.s: expected plain data .*, got set \{1, 2\}"),
    (object, r"f\.s: expected plain data .*, got type"),
    (b"raw", r"f\.s: expected plain data .*, got bytes b'raw'"),
    (float("nan"), r"f\.s: expected a finite number, got nan"),
    (float("inf"), r"f\.s: expected a finite number, got inf"),
    ({1: "x"}, r"f\.s: expected str keys in a dict value, got 1"),
    ([1, {2}], r"f\.s: expected plain data .*, got set \{2\}"),
]


@pytest.mark.parametrize(("value", "message"), REFUSED, ids=["set", "type", "bytes", "nan", "inf", "int-key", "nested-set"])
def test_plain_refuses(value: object, message: str) -> None:
    """Anything that is not plain data is refused, naming the place."""
    with pytest.raises(InvalidValueError, match=message):
        plain(value, "f.s")


SAME = [
    (1, 1, True),
    (1, 1.0, False),
    (1, True, False),
    ((1, 2), (1, 2), True),
    ((1, 2), (1, 2.0), False),
    (plain({"a": 1}, "x"), plain({"a": 1}, "x"), True),
    (plain({"a": 1}, "x"), plain({"a": True}, "x"), False),
    ("a", "a", True),
]


@pytest.mark.parametrize(("a", "b", "expected"), SAME, ids=[f"{a!r}~{b!r}" for a, b, _ in SAME])
def test_same_tells_types_apart(a: object, b: object, expected: bool) -> None:
    """1, 1.0 and True are different values of a slot."""
    assert same(a, b) is expected


def test_index_of() -> None:
    """index_of finds by same(), not by ==."""
    values = (1.0, True, 1)
    assert index_of(values, 1) == 2
    assert index_of(values, True) == 1
    assert index_of(values, 2) == -1


@given(data=st.data())
def test_plain_round_trips_through_to_plain(plain_values: st.SearchStrategy, data: st.DataObject) -> None:
    """plain(to_plain(v)) is the same stored value as v (the serialisation law)."""
    stored = plain(data.draw(plain_values), "f.s")
    assert same(plain(to_plain(stored), "f.s"), stored)


@pytest.mark.parametrize("name", ["", None, 3, ("a",)], ids=["empty", "none", "int", "tuple"])
def test_check_name_refuses(name: object) -> None:
    """Names are non-empty strings."""
    with pytest.raises(InvalidValueError, match="expected a non-empty string as a frame name"):
        check_name(name, "a frame name")


def test_sentinels_print_their_names() -> None:
    """The sentinels read well in signatures and messages."""
    assert (repr(ALL), repr(ANY)) == ("ALL", "ANY")
