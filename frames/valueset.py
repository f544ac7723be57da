"""A slot with many values: an insertion-ordered set, so that adding a value costs the same at any size.

- :class:`ValueSet` -- the own values of a slot that holds more than :data:`LARGE`
  values: a dict from each value's :func:`value_key` to the value (insertion-ordered),
  with the tuple ``get`` returns made once and kept until the next change.
- :func:`value_key` -- a hashable key equal for two values exactly when
  :func:`~frames.values.same` says they are the same (``1``, ``1.0`` and ``True`` differ).
- :func:`as_tuple`, :func:`holds`, :func:`stored`, :func:`append` -- the helpers the
  network reads and writes a slot through, whichever of the two forms it has.
- :data:`LARGE` -- the size above which a slot is kept as a :class:`ValueSet`.

Why two forms: almost every slot holds one value, and a tuple is the smallest and
fastest thing to keep and return; but a tuple is copied and searched on every add, so
a slot that grows to 100,000 values (a stationary floor's ``constraints``) cost time
quadratic in its size. A :class:`ValueSet` adds, finds and removes a value in constant
time, and undoing an add is taking the last value off (undo runs newest first, so the
value added is the last one by then).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from typing import Any

from frames.values import Value, index_of

__all__ = ["ValueSet", "value_key", "as_tuple", "holds", "stored", "append", "LARGE"]

#: A slot holding more own values than this is kept as a :class:`ValueSet`.
LARGE = 16


class _Floats:
    """The tag of a tuple of floats only (vectors, matrix rows): their key is the tuple itself."""

    __slots__ = ()


_FLOATS = _Floats()


def value_key(value: Value) -> Any:
    """A hashable key of a stored value: equal keys exactly for :func:`~frames.values.same` values.

    A string is its own key (frame names, the common case); other scalars are keyed with
    their type, so that ``1``, ``1.0`` and ``True`` differ; tuples and mappings by the
    keys of their items (a mapping's order does not count, as for ``same``).
    """
    if type(value) is str:
        return value
    if type(value) is tuple:
        if all(type(item) is float for item in value):
            return (_FLOATS, value)
        return (tuple, tuple(value_key(item) for item in value))
    if isinstance(value, Mapping):
        return (Mapping, frozenset((key, value_key(item)) for key, item in value.items()))
    return (type(value), value)


class ValueSet:
    """The own values of a large slot, in the order they were added, each once.

    Each value keeps the number it was added with, so that one removed and put back
    by a rollback (:meth:`restore`) returns to its place; the order is mended lazily,
    at the next read, so that undoing many removals costs one sort, not one each.
    """

    __slots__ = ("_items", "_seq", "_next", "_tuple", "_in_order")

    def __init__(self, values: Iterable[Value] = ()) -> None:
        self._items: dict[Any, Value] = {}
        self._seq: dict[Any, int] = {}
        self._next = 0
        self._tuple: tuple[Any, ...] | None = None
        self._in_order = True
        for value in values:
            key = value_key(value)
            if key not in self._items:
                self._put(key, value)

    def _put(self, key: Any, value: Value) -> None:
        self._items[key] = value
        self._seq[key] = self._next
        self._next += 1

    def _order(self) -> dict[Any, Value]:
        if not self._in_order:
            seq = self._seq
            self._items = {key: self._items[key] for key in sorted(self._items, key=seq.__getitem__)}
            self._in_order = True
        return self._items

    def __len__(self) -> int:
        return len(self._items)

    def __bool__(self) -> bool:
        return bool(self._items)

    def __iter__(self) -> Iterator[Any]:
        return iter(self.as_tuple())

    def __contains__(self, value: object) -> bool:
        return value_key(value) in self._items  # type: ignore[arg-type]

    def __repr__(self) -> str:
        return f"ValueSet({list(self.as_tuple())!r})"

    def as_tuple(self) -> tuple[Any, ...]:
        """The values as the tuple ``get`` returns (made once per change)."""
        if self._tuple is None:
            self._tuple = tuple(self._order().values())
        return self._tuple

    def add(self, value: Value) -> None:
        """Add ``value`` at the end; the caller has checked it is not there."""
        self._order()
        self._put(value_key(value), value)
        self._tuple = None

    def pop_last(self) -> None:
        """Take the newest value off: the undo of :meth:`add`."""
        key, _ = self._order().popitem()
        del self._seq[key]
        self._tuple = None

    def discard(self, value: Value) -> int:
        """Remove ``value``; return its place in the order for :meth:`restore` (-1 when absent)."""
        key = value_key(value)
        if key not in self._items:
            return -1
        del self._items[key]
        self._tuple = None
        return self._seq.pop(key)

    def restore(self, place: int, value: Value) -> None:
        """Put ``value`` back at ``place``, as :meth:`discard` gave it: the undo of a removal."""
        key = value_key(value)
        self._items[key] = value
        self._seq[key] = place
        self._in_order = False
        self._tuple = None


def as_tuple(values: tuple[Any, ...] | ValueSet) -> tuple[Any, ...]:
    """A slot's own values as a tuple, whichever form they are kept in."""
    return values if type(values) is tuple else values.as_tuple()  # type: ignore[union-attr]


def holds(values: tuple[Any, ...] | ValueSet, value: Value) -> bool:
    """Does the slot hold ``value`` (by :func:`~frames.values.same`)?"""
    if type(values) is tuple:
        return index_of(values, value) >= 0
    return value in values


def stored(values: tuple[Any, ...]) -> tuple[Any, ...] | ValueSet:
    """The form a slot's values of this many (distinct) values are kept in."""
    return ValueSet(values) if len(values) > LARGE else values


def append(values: dict[str, tuple[Any, ...] | ValueSet], slot: str, value: Value, *, grow: bool = True) -> None:
    """Add ``value`` (not there yet) at the end of ``values[slot]``, making the slot if need be.

    A tuple past :data:`LARGE` values becomes a :class:`ValueSet`, unless ``grow`` is
    false (the ``ako`` slot stays a tuple: it is a cache key).
    """
    old = values.get(slot)
    if old is None:
        values[slot] = (value,)
    elif type(old) is tuple:
        new = old + (value,)
        values[slot] = ValueSet(new) if grow and len(new) > LARGE else new
    else:
        old.add(value)  # type: ignore[union-attr]
