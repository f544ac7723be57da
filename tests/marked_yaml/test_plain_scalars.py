"""A plain scalar read again is taken from the reader's table: same value, own mark, same refusals."""

from __future__ import annotations

import datetime

import pytest

from marked_yaml import SourceError
from marked_yaml.reader import load_yaml, mark_of


def test_repeated_plain_scalars_keep_their_types_and_each_its_place() -> None:
    data = load_yaml("a: [1, 1, '1', 1.0, 1.0, true, true, 'true', ~, ~, 2001-12-14, 2001-12-14, x, x]\n", "f")
    items = data["a"]
    assert [type(v) for v in items] == [int, int, str, float, float, bool, bool, str, type(None), type(None),
                                        datetime.date, datetime.date, str, str]
    assert items == [1, 1, "1", 1.0, 1.0, True, True, "true", None, None, datetime.date(2001, 12, 14),
                     datetime.date(2001, 12, 14), "x", "x"]
    assert [mark_of(items, i).column for i in range(len(items))] == [5, 8, 11, 16, 21, 26, 32, 38, 46, 49, 52, 64,
                                                                     76, 79]


def test_a_plain_key_seen_as_a_value_is_still_a_key_and_duplicates_are_refused() -> None:
    data = load_yaml("k: v\nv: k\n", "f")
    assert data == {"k": "v", "v": "k"}
    with pytest.raises(SourceError, match=r"f:3:1: duplicate key 'k' \(first given at f:1:1\)"):
        load_yaml("k: v\nv: k\nk: w\n", "f")


def test_merge_keys_anchors_and_tags_are_read_each_time() -> None:
    data = load_yaml("b: &x 1\nc: *x\nd: &y 1\nm: {<<: {p: 1}, q: 1}\nn: {<<: {p: 2}}\ns: !!str 1\nt: 1\n", "f")
    assert data == {"b": 1, "c": 1, "d": 1, "m": {"p": 1, "q": 1}, "n": {"p": 2}, "s": "1", "t": 1}
    with pytest.raises(SourceError, match="f:2:4: expected a valid int"):
        load_yaml("a: 1\nb: !!int x\n", "f")
    assert load_yaml("a: <<\nb: <<\n", "f") == {"a": "<<", "b": "<<"}
    assert load_yaml("- <<\n- <<\n", "f") == ["<<", "<<"]
