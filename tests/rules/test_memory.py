"""Tests of rules.memory: facts, time tags, indexes, the schema."""

from __future__ import annotations

from enum import IntEnum

import numpy as np
import pytest

from rules.errors import FactError
from rules.memory import Fact, WorkingMemory, key_function


def memory() -> WorkingMemory:
    return WorkingMemory([("c", ("body",)), ("c", ("body", "code"))], {"c": ("body", "code", "cv")})


def test_tags_grow_and_index_lookup():
    """Each fact gets a larger tag; lookups by indexed fields give the matching facts, oldest first."""
    m = memory()
    a = m.add("c", {"body": "B1", "code": "TPR"})
    b = m.add("c", {"body": "B1", "code": "TLR"})
    c = m.add("c", {"body": "B2", "code": "TPR"})
    assert (a.tag, b.tag, c.tag) == (1, 2, 3)
    assert list(m.lookup("c", ("body",), ("B1",)).values()) == [a, b]
    assert list(m.lookup("c", ("body", "code"), ("B1", "TPR")).values()) == [a]
    assert list(m.lookup("c").values()) == [a, b, c]
    assert m.lookup("c", ("body",), ("B9",)) == {}
    assert m.lookup("other") == {}
    with pytest.raises(KeyError, match="facts of type 'c' are not indexed by \\('code',\\)"):
        m.lookup("c", ("code",), ("TPR",))


def test_remove_updates_indexes():
    """A removed fact leaves every index; removing twice is False."""
    m = memory()
    a = m.add("c", {"body": "B1", "code": "TPR"})
    assert m.remove(a) is True and m.remove(a) is False
    assert m.lookup("c", ("body",), ("B1",)) == {} and len(m) == 0 and a not in m
    assert m.tables[0] == {} and m.tables[1] == {}
    other = memory()
    twin = other.add("c", {"body": "B1"})
    mine = m.add("c", {"body": "B1"})
    assert twin.tag == 1 and mine.tag == 2 and other.remove(mine) is False
    stranger = memory().add("c", {"body": "B1"})
    assert other.remove(stranger) is False and twin in other


def test_schema_fills_and_refuses():
    """Declared fields are all present (null when not given); others are refused."""
    m = memory()
    fact = m.add("c", {"code": "FIX"})
    assert fact.fields == {"body": None, "code": "FIX", "cv": None}
    with pytest.raises(FactError, match="fact c: expected fields among body, code, cv, got 'size'"):
        m.add("c", {"size": 1})
    assert m.add("free", {"anything": 1}).fields == {"anything": 1}


def test_plain_values():
    """Lists, numpy arrays and scalars and int enums become plain values; other objects are refused."""

    class Level(IntEnum):
        LOW = 1

    m = WorkingMemory()
    fact = m.add("v", {"a": [1, [2, 3]], "b": np.array([0.5, 1.0]), "c": np.float32(2.0), "d": Level.LOW, "e": (1, 2)})
    assert fact.fields == {"a": (1, (2, 3)), "b": (0.5, 1.0), "c": 2.0, "d": 1, "e": (1, 2)}
    assert type(fact["c"]) is float and type(fact["d"]) is int
    for bad in (object(), {"x": 1}, ({"x": 1},), {1, 2}):
        with pytest.raises(FactError, match="expected a plain value"):
            m.add("v", {"a": bad})


def test_typed_fields():
    """Declared types are checked; null is always allowed."""
    m = WorkingMemory([], {"c": ("n", "cv")}, {"c": {"n": "integer", "cv": "vector"}})
    assert m.add("c", {"n": 2, "cv": [1, 2]}).fields == {"n": 2, "cv": (1, 2)}
    assert m.add("c", {}).fields == {"n": None, "cv": None}
    with pytest.raises(FactError, match="field 'n' expected an integer, got True"):
        m.add("c", {"n": True})


def test_facts_and_clock():
    """facts() lists the live ones oldest first; tick() advances the clock without a fact."""
    m = WorkingMemory()
    a = m.add("x", {})
    assert m.tick() == 2
    b = m.add("y", {})
    assert b.tag == 3 and m.facts() == [a, b] and m.facts("y") == [b] and m.facts("z") == []
    assert isinstance(a, Fact) and a in m


@pytest.mark.parametrize(
    ("parts", "expected"),
    [
        (((True, "a"),), (1,)),
        (((False, "k"),), ("k",)),
        (((True, "a"), (True, "b")), (1, 2)),
        (((True, "a"), (False, "k")), (1, "k")),
        (((False, "k"), (True, "b")), ("k", 2)),
        (((False, "k"), (False, "j")), ("k", "j")),
        (((True, "a"), (False, "k"), (True, "missing")), (1, "k", None)),
    ],
)
def test_key_function(parts, expected):
    """Each shape of key reads the fields it names and keeps the literals."""
    assert key_function(parts)({"a": 1, "b": 2}) == expected


def test_live_and_removed():
    """A fact is live while in its memory; removals are counted (the engine's way to see a change)."""
    m = memory()
    a = m.add("c", {"body": "B1"})
    b = m.add("x", {"n": 1})
    assert a.live and b.live and m.removed == 0 and len(m) == 2
    assert m.remove(a) and not a.live and m.removed == 1 and m.facts() == [b]
    assert not m.remove(a) and m.removed == 1


def test_facts_of_every_type_oldest_first():
    """facts() without a type interleaves the types in time order."""
    m = WorkingMemory()
    made = [m.add(kind, {"i": i}) for i, kind in enumerate("abab")]
    assert m.facts() == made and m.facts("b") == [made[1], made[3]]


def test_feed_appends_each_new_fact_of_its_type():
    """A fed sink gets every fact of its type added from then on, in order, and nothing else."""
    m = memory()
    early = m.add("c", {"body": "B0"})
    sink: list = []
    m.feed("c", sink)
    a = m.add("c", {"body": "B1"})
    m.add("other", {"n": 1})
    b = m.add("c", {"body": "B2"})
    assert sink == [a, b] and early not in sink


def test_declared_keys_read_fields_directly():
    """A complete key of field reads is a plain getter: the same tuple as the general one."""
    parts = ((True, "a"), (True, "b"))
    assert key_function(parts, complete=True)({"a": 1, "b": 2}) == key_function(parts)({"a": 1, "b": 2}) == (1, 2)
    with pytest.raises(KeyError):
        key_function(parts, complete=True)({"a": 1})
