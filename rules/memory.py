"""Working memory: facts with time tags, indexed by type and by tuples of field values.

- :class:`Fact` -- a type, named fields and a time tag (larger is newer; a modified
  fact is a new fact with a new tag). Fields are plain values: strings, numbers,
  booleans, null, and vectors (tuples; lists and numpy arrays become tuples).
- :class:`WorkingMemory` -- the live facts; :meth:`WorkingMemory.lookup` (and the
  engine, through :attr:`WorkingMemory.tables`) answers "facts of this type whose
  fields (body, code) are (B1, TPR)" with one dict lookup, so a join on a bound
  variable only meets the facts that can match it.
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterable, Mapping
from operator import itemgetter
from typing import Any

from rules.errors import FactError
from rules.model import is_of_type

__all__ = ["Fact", "WorkingMemory", "key_function", "plain"]

#: A gate's kinds (see :meth:`WorkingMemory.feed`): push a new fact; never; unless it is the
#: first of its bucket.
PUSH, NEVER, UNLESS_FIRST = 0, 1, 2

#: What the engine passes :meth:`WorkingMemory.add` for a fact it built itself (see there).
TRUSTED: Any = object()

_PLAIN = (str, int, float, bool, type(None))
_EXACT = frozenset(_PLAIN)
# The plain types a subclass value is converted to (bool and None have no subclasses).
_CONVERTIBLE: tuple[type[str] | type[int] | type[float], ...] = (str, int, float)
EXACT_TYPES = _EXACT  # the types a fact value may have as it is (tuples: of these)
_EMPTY: dict[int, Any] = {}
_new_fact = object.__new__

#: A function of a fact's fields giving an index key.
KeyFunction = Callable[[Mapping[str, Any]], tuple[Any, ...]]


def key_function(parts: tuple[tuple[bool, Any], ...], *, complete: bool = False) -> KeyFunction:
    """A function of a mapping giving a key tuple: ``(True, name)`` reads ``d.get(name)``, ``(False, v)`` is ``v``.

    ``complete`` says every name read is in the mapping (a declared fact's fields, the
    bindings of a join), so ``d[name]`` may be read, which is cheaper. The common
    shapes are written out (a list comprehension per key costs twice as much).
    """
    if complete and len(parts) > 1 and all(read for read, _ in parts):
        return itemgetter(*(name for _, name in parts))  # in C: no Python frame per key
    if len(parts) == 1:
        ((read, a),) = parts
        if not read:
            return lambda d: (a,)
        return (lambda d: (d[a],)) if complete else (lambda d: (d.get(a),))
    if len(parts) == 2:
        (read_a, a), (read_b, b) = parts
        if read_a and read_b:
            return (lambda d: (d[a], d[b])) if complete else (lambda d: (d.get(a), d.get(b)))
        if read_a:
            return (lambda d: (d[a], b)) if complete else (lambda d: (d.get(a), b))
        if read_b:
            return (lambda d: (a, d[b])) if complete else (lambda d: (a, d.get(b)))
        return lambda d: (a, b)
    if complete:
        return lambda d: tuple([d[part] if read else part for read, part in parts])
    return lambda d: tuple([d.get(part) if read else part for read, part in parts])


def _make_plain(values: dict[str, Any], type_name: str) -> None:
    """Make every value of a fact plain in place (a vector of plain items is plain as it is)."""
    exact = _EXACT
    for name, value in values.items():
        kind = type(value)
        if kind in exact:
            continue
        if kind is tuple:  # inline: a call per vector field costs as much as the loop
            for item in value:
                if type(item) not in exact:
                    break
            else:
                continue
        values[name] = plain(value, type_name, name)


def _check_types(values: dict[str, Any], type_name: str, types: Mapping[str, str]) -> None:
    for name, wanted in types.items():
        if not is_of_type(values.get(name), wanted):
            article = "an" if wanted[0] in "aeiou" else "a"
            got = values.get(name)
            raise FactError(f"fact {type_name}: field {name!r} expected {article} {wanted}, got {got!r}")


def plain(value: Any, type_name: str = "?", field: str = "?") -> Any:
    """``value`` as a plain fact value (lists and arrays to tuples), or FactError naming the fact and field."""
    kind = type(value)
    if kind in _EXACT:
        return value
    if kind is tuple:  # a loop, not all() or issuperset(): both cost several times more on 3 items
        for item in value:
            if type(item) not in _EXACT:
                break
        else:
            return value
    if isinstance(value, _CONVERTIBLE):  # a subclass (an IntEnum, a str subclass): its plain value
        for base in _CONVERTIBLE:
            if isinstance(value, base):
                return base(value)
    if isinstance(value, (list, tuple)):
        return tuple(plain(item, type_name, field) for item in value)
    if hasattr(value, "tolist"):  # a numpy array or scalar, from a registered function
        return plain(value.tolist(), type_name, field)
    kinds = "string, number, boolean, null, vector"
    raise FactError(f"fact {type_name}: field {field!r} expected a plain value ({kinds}), got {value!r}")


class Fact:
    """A fact: ``type``, ``fields`` (a dict; never change it in place) and its time ``tag``.

    ``live`` is true while the fact is in the memory that made it (the engine reads it to
    skip what a firing retracted).
    """

    __slots__ = ("type", "fields", "tag", "live")

    def __init__(self, type_name: str, fields: dict[str, Any], tag: int) -> None:
        self.type = type_name
        self.fields = fields
        self.tag = tag
        self.live = True

    def __getitem__(self, field: str) -> Any:
        return self.fields.get(field)

    def __repr__(self) -> str:
        return f"Fact({self.type!r}, {self.fields!r}, tag={self.tag})"

    def __str__(self) -> str:
        fields = ", ".join(f"{name}={_text(value)}" for name, value in self.fields.items() if value is not None)
        return f"{self.type}({fields})"


def _text(value: Any) -> str:
    if isinstance(value, tuple):
        return "[" + ", ".join(_text(v) for v in value) + "]"
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


#: What the memory keeps per fact type: (declared fields or None, facts by tag, indexes
#: as (key function, table) pairs, declared field types or None, the sinks fed, and for
#: the commonest shapes, read without a loop: the one index's key function and table
#: (else None, None), the one sink's ``append`` (else None) and its gate (see ``feed``)).
Shelf = tuple[
    "tuple[str, ...] | None",
    "dict[int, Fact]",
    "tuple[tuple[KeyFunction, dict[tuple[Any, ...], dict[int, Fact]]], ...]",
    "dict[str, str] | None",
    "list[Any]",
    "KeyFunction | None",
    "dict[tuple[Any, ...], dict[int, Fact]] | None",
    "Callable[[Fact], Any] | None",
    "tuple[str | None, dict[Any, Any], Any] | None",
]


class WorkingMemory:
    """The live facts: by type (tag -> fact, oldest first), and by the (type, field names) pairs of ``indexes``.

    ``indexes`` are numbered in order: :attr:`tables` ``[i]`` maps a key (the tuple of
    those fields' values) to its bucket (tag -> fact, oldest first). ``schema`` (type ->
    field names) makes undeclared fields an error and missing ones null; ``types``
    (type -> field -> type name) checks the declared field types.
    """

    def __init__(
        self,
        indexes: Iterable[tuple[str, tuple[str, ...]]] = (),
        schema: Mapping[str, tuple[str, ...]] | None = None,
        types: Mapping[str, Mapping[str, str]] | None = None,
    ) -> None:
        self.schema = {type_name: tuple(map(sys.intern, fields)) for type_name, fields in (schema or {}).items()}
        self._declared = {type_name: frozenset(fields) for type_name, fields in self.schema.items()}
        self.types = {type_name: dict(fields) for type_name, fields in (types or {}).items() if fields}
        self.tables: list[dict[tuple[Any, ...], dict[int, Fact]]] = []
        self._ids: dict[tuple[str, tuple[str, ...]], int] = {}
        by_type: dict[str, list[tuple[KeyFunction, dict[tuple[Any, ...], dict[int, Fact]]]]] = {}
        for type_name, fields in indexes:
            table: dict[tuple[Any, ...], dict[int, Fact]] = {}
            self._ids[(type_name, tuple(fields))] = len(self.tables)
            self.tables.append(table)
            complete = type_name in self.schema  # a declared fact has every declared field
            key_of = key_function(tuple((True, name) for name in fields), complete=complete)
            by_type.setdefault(type_name, []).append((key_of, table))
        self.indexes = {type_name: tuple(entries) for type_name, entries in by_type.items()}
        self.by_type: dict[str, dict[int, Fact]] = {}
        self._shelves: dict[str, Shelf] = {}
        self.clock = 0
        self.removed = 0  # how many facts were removed (with the clock: has the memory changed?)

    def _shelf(self, type_name: str) -> Shelf:
        """The shelf of a type not seen before (its by-type dict made now)."""
        return self._shelved(type_name, self.by_type.setdefault(type_name, {}), [], None)

    def _shelved(self, type_name: str, facts: dict[int, Fact], sinks: list[Any], gate: Any) -> Shelf:
        indexes = self.indexes.get(type_name, ())
        key_of, table = indexes[0] if len(indexes) == 1 else (None, None)
        push = sinks[0].append if len(sinks) == 1 else None
        if push is None or key_of is None and gate is not None and UNLESS_FIRST in (gate[2], *gate[1].values()):
            gate = None  # a gate needs the one sink, and 'first of its bucket' the one index
        if gate is not None:  # each kind as (push if not first, push if first)
            field, kinds, other = gate
            flags = {kind: (kind != NEVER, kind == PUSH) for kind in (PUSH, NEVER, UNLESS_FIRST)}
            gate = (field, {value: flags[kind] for value, kind in kinds.items()}, flags[other])
        shelf = (self.schema.get(type_name), facts, indexes, self.types.get(type_name), sinks, key_of, table, push,
                 gate)
        self._shelves[type_name] = shelf
        return shelf

    def feed(self, type_name: str, sink: Any, gate: tuple[str | None, dict[Any, int], int] | None = None) -> None:
        """From now on append every new fact of ``type_name`` to ``sink`` too (a list, or anything with ``append``).

        The engine's agenda is fed so: a new fact goes on its stacks as it is added.
        ``gate`` -- ``(field, kind by that field's value, kind of other values)`` --
        may spare the sink facts it has no use for: kind 1 never, kind 2 when the fact
        is the first of its bucket in the type's one index (kind 0: always). It holds
        only while the type feeds this one sink.
        """
        shelf = self._shelves.get(type_name) or self._shelf(type_name)
        self._shelved(type_name, shelf[1], [*shelf[4], sink], gate if not shelf[4] else None)

    def tick(self) -> int:
        """Advance the clock: the next time tag (also used to date events that are not facts)."""
        self.clock += 1
        return self.clock

    def add(
        self, type_name: str, fields: Mapping[str, Any] | None = None, trusted: object = None, /, **more: Any
    ) -> Fact:
        """Add a fact with fields from a mapping and/or keywords, and return it.

        The engine's :meth:`~rules.engine.Engine.assert_fact` is this method (one call
        less per fact). ``type_name`` and ``fields`` are positional only, so a keyword
        of either name is a field like any other. ``trusted`` is the engine's own:
        :data:`TRUSTED` says ``fields`` is a new dict of plain values holding (for a
        declared type) every declared field in order, as its asserts are built, kept as
        it is with only the declared types checked.

        Raises
        ------
        FactError
            A field the schema does not declare, a value that is not plain, or one of
            the wrong declared type.
        """
        shelf = self._shelves.get(type_name) or self._shelf(type_name)
        declared, by_type, indexes, types, sinks, key_of, table, push, gate = shelf
        values: dict[str, Any]
        if trusted is not None:
            if trusted is not TRUSTED:
                raise TypeError(f"add() takes 2 positional arguments (type and fields), got {trusted!r} as a third")
            values = fields  # type: ignore[assignment]  # the docstring's contract: a new dict
        else:
            if fields is None:  # the keywords: a new dict, kept if it has the declared order
                if declared is not None and tuple(more) != declared:
                    more = self._filled(type_name, more, declared)
                values = more
            elif more:
                values = {**fields, **more}
                if declared is not None and tuple(values) != declared:
                    values = self._filled(type_name, values, declared)
            elif declared is None:
                values = dict(fields)
            else:
                values = self._filled(type_name, fields, declared)
            if not _EXACT.issuperset(map(type, values.values())):
                _make_plain(values, type_name)
        if types is not None:
            _check_types(values, type_name, types)
        self.clock = tag = self.clock + 1
        fact = _new_fact(Fact)  # Fact(type_name, values, tag) without the frame of __init__
        fact.type = type_name
        fact.fields = values
        fact.tag = tag
        fact.live = True
        by_type[tag] = fact
        first = False
        if key_of is not None:  # one index (the common case): no loop
            key = key_of(values)
            bucket = table.get(key)  # type: ignore[union-attr]
            if bucket is None:
                table[key] = {tag: fact}  # type: ignore[index]
                first = True
            else:
                bucket[tag] = fact
        else:
            for index_key, index_table in indexes:
                key = index_key(values)
                bucket = index_table.get(key)
                if bucket is None:
                    index_table[key] = {tag: fact}
                else:
                    bucket[tag] = fact
        if push is not None:
            if gate is None:
                push(fact)
            else:  # (push if not first, push if first), by the field's value
                field, flags, other = gate
                if (flags.get(values.get(field), other) if field is not None else other)[first]:  # type: ignore[index]
                    push(fact)
        else:
            for sink in sinks:
                sink.append(fact)
        return fact

    def _filled(self, type_name: str, fields: Mapping[str, Any], declared: tuple[str, ...]) -> dict[str, Any]:
        """The declared fields in order, null where not given; FactError for one not declared."""
        if not fields.keys() <= self._declared[type_name]:
            unknown = next(name for name in fields if name not in self._declared[type_name])
            raise FactError(f"fact {type_name}: expected fields among {', '.join(declared)}, got {unknown!r}")
        values = dict.fromkeys(declared)
        values.update(fields)
        return values

    def remove(self, fact: Fact) -> bool:
        """Remove a live fact; False if it was already gone (or is another memory's)."""
        shelf = self._shelves.get(fact.type)
        if shelf is None:
            return False
        by_type = shelf[1]
        tag = fact.tag
        if by_type.get(tag) is not fact:
            return False
        del by_type[tag]
        fact.live = False
        self.removed += 1
        key_of = shelf[5]
        if key_of is not None:  # one index: no loop
            table = shelf[6]
            key = key_of(fact.fields)
            bucket = table[key]  # type: ignore[index]
            del bucket[tag]
            if not bucket:
                del table[key]  # type: ignore[union-attr]
            return True
        for index_key, index_table in shelf[2]:
            key = index_key(fact.fields)
            bucket = index_table[key]
            del bucket[tag]
            if not bucket:
                del index_table[key]
        return True

    def lookup(self, type_name: str, fields: tuple[str, ...] = (), key: tuple[Any, ...] = ()) -> dict[int, Fact]:
        """The live facts of ``type_name`` whose ``fields`` equal ``key``, oldest first (tag -> fact).

        ``fields`` must be one of the indexed tuples (or empty: all facts of the type).
        """
        if not fields:
            return self.by_type.get(type_name, _EMPTY)
        try:
            table = self.tables[self._ids[(type_name, tuple(fields))]]
        except KeyError:
            raise KeyError(f"facts of type {type_name!r} are not indexed by {fields!r}") from None
        return table.get(tuple(key), _EMPTY)

    def facts(self, type_name: str | None = None) -> list[Fact]:
        """The live facts (of one type), oldest first."""
        if type_name is not None:
            return list(self.by_type.get(type_name, _EMPTY).values())
        if len(self.by_type) == 1:
            return list(next(iter(self.by_type.values())).values())
        return sorted((fact for facts in self.by_type.values() for fact in facts.values()), key=_tag_of)

    def __len__(self) -> int:
        return sum(map(len, self.by_type.values()))

    def __contains__(self, fact: object) -> bool:
        return isinstance(fact, Fact) and self.by_type.get(fact.type, _EMPTY).get(fact.tag) is fact


def _tag_of(fact: Fact) -> int:
    return fact.tag
