"""Tests of frames.valueset: a large slot as an ordered set, keyed as same() compares."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from frames.values import plain, same
from frames.valueset import LARGE, ValueSet, append, as_tuple, holds, stored, value_key


@given(data=st.data())
def test_keys_are_equal_exactly_for_the_same_values(plain_values: st.SearchStrategy, data: st.DataObject) -> None:
    """value_key(a) == value_key(b) if and only if same(a, b): 1, 1.0 and True stay apart."""
    a = plain(data.draw(plain_values), "f.s")
    b = plain(data.draw(st.one_of(plain_values, st.just(a), st.just(plain(list(a), "f.s")) if isinstance(a, tuple)
                                  else st.just(a))), "f.s")
    assert (value_key(a) == value_key(b)) is same(a, b)
    hash(value_key(a))


def test_keys_tell_numbers_and_flags_apart() -> None:
    """The cases equality alone would merge."""
    values = [1, 1.0, True, (1, 2), (1.0, 2.0), (1, 2.0), plain({"a": 1}, "x"), plain({"a": 1.0}, "x"), "1", None]
    assert len({value_key(v) for v in values}) == len(values)
    assert value_key(-0.0) == value_key(0.0) and value_key(plain({"a": 1, "b": 2}, "x")) == value_key(
        plain({"b": 2, "a": 1}, "x"))


OPS = st.lists(st.tuples(st.sampled_from(["add", "discard"]), st.integers(0, 40)), max_size=80)


@given(OPS)
def test_value_set_keeps_insertion_order_like_a_list(ops: list[tuple[str, int]]) -> None:
    """Adds and discards, with each discard undone or not at random: the order is a list's."""
    model: list[int] = []
    vs = ValueSet()
    for op, v in ops:
        if op == "add" and v not in model:
            vs.add(v)
            model.append(v)
        elif op == "discard":
            assert (vs.discard(v) >= 0) is (v in model)
            if v in model:
                model.remove(v)
        assert vs.as_tuple() == tuple(model) and list(vs) == model and len(vs) == len(model)


@given(st.lists(st.integers(0, 30), unique=True, min_size=1, max_size=40), st.data())
def test_undoing_removals_newest_first_restores_the_order(values: list[int], data: st.DataObject) -> None:
    """discard then restore, newest first, give back exactly the order there was (a rollback)."""
    vs = ValueSet(values)
    gone = data.draw(st.lists(st.sampled_from(values), unique=True))
    places = [(vs.discard(v), v) for v in gone]
    assert vs.as_tuple() == tuple(v for v in values if v not in gone)
    for place, v in reversed(places):
        vs.restore(place, v)
    assert vs.as_tuple() == tuple(values)
    vs.add(99)
    vs.pop_last()
    assert vs.as_tuple() == tuple(values)


def test_pop_last_undoes_add() -> None:
    """Undoing an add takes the newest value off, whatever the size."""
    vs = ValueSet(range(1000))
    vs.add(5000)
    assert 5000 in vs
    vs.pop_last()
    assert vs.as_tuple() == tuple(range(1000)) and 5000 not in vs


def test_helpers_read_both_forms() -> None:
    """as_tuple and holds answer alike for a small slot (a tuple) and a large one; stored picks the form."""
    small, large = (1, "a"), stored(tuple(range(LARGE + 1)))
    assert stored(small) is small and isinstance(large, ValueSet)
    assert as_tuple(small) == small and as_tuple(large) == tuple(range(LARGE + 1))
    assert holds(small, "a") and not holds(small, 1.0) and holds(large, LARGE) and not holds(large, float(LARGE))


def test_append_grows_a_tuple_into_a_value_set() -> None:
    """A slot past LARGE values becomes a ValueSet; with grow=False it stays a tuple."""
    values: dict = {}
    for i in range(LARGE + 1):
        append(values, "s", i)
        append(values, "k", i, grow=False)
    assert type(values["k"]) is tuple and isinstance(values["s"], ValueSet)
    assert as_tuple(values["s"]) == values["k"] == tuple(range(LARGE + 1))
