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

from collections.abc import Callable, Iterable, Mapping
from typing import Any, cast

from rules.errors import FactError
from rules.model import is_of_type

__all__ = ["Fact", "WorkingMemory", "key_function", "plain"]

_PLAIN = (str, int, float, bool, type(None))
_EXACT = frozenset(_PLAIN)
# The plain types a subclass value is converted to (bool and None have no subclasses).
_CONVERTIBLE: tuple[type[str] | type[int] | type[float], ...] = (str, int, float)
EXACT_TYPES = _EXACT  # the types a fact value may have as it is (tuples: of these)
_EMPTY: dict[int, Any] = {}

#: A function of a fact's fields giving an index key.
KeyFunction = Callable[[Mapping[str, Any]], tuple[Any, ...]]


def key_function(parts: tuple[tuple[bool, Any], ...]) -> KeyFunction:
    """A function of a mapping giving a key tuple: ``(True, name)`` reads ``d.get(name)``, ``(False, v)`` is ``v``.

    The common shapes are written out (a list comprehension per key costs twice as much).
    """
    if len(parts) == 1:
        ((read, a),) = parts
        return (lambda d: (d.get(a),)) if read else (lambda d: (a,))
    if len(parts) == 2:
        (read_a, a), (read_b, b) = parts
        if read_a and read_b:
            return lambda d: (d.get(a), d.get(b))
        if read_a:
            return lambda d: (d.get(a), b)
        if read_b:
            return lambda d: (a, d.get(b))
        return lambda d: (a, b)
    return lambda d: tuple([d.get(part) if read else part for read, part in parts])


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
    """A fact: ``type``, ``fields`` (a dict; never change it in place) and its time ``tag``."""

    __slots__ = ("type", "fields", "tag")

    def __init__(self, type_name: str, fields: dict[str, Any], tag: int) -> None:
        self.type = type_name
        self.fields = fields
        self.tag = tag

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


class WorkingMemory:
    """The live facts: by tag, by type, and by the (type, field names) pairs of ``indexes``.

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
        self.tables: list[dict[tuple[Any, ...], dict[int, Fact]]] = []
        self._ids: dict[tuple[str, tuple[str, ...]], int] = {}
        by_type: dict[str, list[tuple[KeyFunction, dict[tuple[Any, ...], dict[int, Fact]]]]] = {}
        for type_name, fields in indexes:
            table: dict[tuple[Any, ...], dict[int, Fact]] = {}
            self._ids[(type_name, tuple(fields))] = len(self.tables)
            self.tables.append(table)
            by_type.setdefault(type_name, []).append((key_function(tuple((True, name) for name in fields)), table))
        self.indexes = {type_name: tuple(entries) for type_name, entries in by_type.items()}
        self.schema = {type_name: tuple(fields) for type_name, fields in (schema or {}).items()}
        self._declared = {type_name: frozenset(fields) for type_name, fields in self.schema.items()}
        self.types = {type_name: dict(fields) for type_name, fields in (types or {}).items() if fields}
        self.alive: dict[int, Fact] = {}
        self.by_type: dict[str, dict[int, Fact]] = {}
        self.clock = 0

    def tick(self) -> int:
        """Advance the clock: the next time tag (also used to date events that are not facts)."""
        self.clock += 1
        return self.clock

    def add(self, type_name: str, fields: Mapping[str, Any], *, complete: bool = False, owned: bool = False) -> Fact:
        """Add a fact and return it.

        ``complete`` says that ``fields`` is a new dict the memory may keep, of plain
        values, holding (for a declared type) every declared field in order: the
        engine's own asserts are built so, and skip the copy and the checks but that
        of declared types. ``owned`` says only that ``fields`` is a new dict the memory
        may keep (a caller's keyword arguments) when it already has the declared order.

        Raises
        ------
        FactError
            A field the schema does not declare, a value that is not plain, or one of
            the wrong declared type.
        """
        values: dict[str, Any]
        if complete:
            values = cast(dict[str, Any], fields)  # the docstring's contract: a new dict
        else:
            declared = self.schema.get(type_name)
            if owned and declared is not None and tuple(fields) == declared:
                values = cast(dict[str, Any], fields)
            elif declared is not None:
                if not fields.keys() <= self._declared[type_name]:
                    unknown = next(name for name in fields if name not in self._declared[type_name])
                    raise FactError(f"fact {type_name}: expected fields among {', '.join(declared)}, got {unknown!r}")
                values = dict.fromkeys(declared)
                values.update(fields)
            else:
                values = dict(fields)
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
        types = self.types.get(type_name)
        if types is not None:
            for name, wanted in types.items():
                if not is_of_type(values.get(name), wanted):
                    article = "an" if wanted[0] in "aeiou" else "a"
                    got = values.get(name)
                    raise FactError(f"fact {type_name}: field {name!r} expected {article} {wanted}, got {got!r}")
        self.clock += 1
        tag = self.clock
        fact = Fact(type_name, values, tag)
        self.alive[tag] = fact
        by_type = self.by_type.get(type_name)
        if by_type is None:
            self.by_type[type_name] = {tag: fact}
        else:
            by_type[tag] = fact
        for key_of, table in self.indexes.get(type_name, ()):
            key = key_of(values)
            bucket = table.get(key)
            if bucket is None:
                table[key] = {tag: fact}
            else:
                bucket[tag] = fact
        return fact

    def remove(self, fact: Fact) -> bool:
        """Remove a live fact; False if it was already gone (or is another memory's)."""
        alive = self.alive
        if alive.get(fact.tag) is not fact:
            return False
        del alive[fact.tag]
        del self.by_type[fact.type][fact.tag]
        values = fact.fields
        for key_of, table in self.indexes.get(fact.type, ()):
            key = key_of(values)
            bucket = table[key]
            del bucket[fact.tag]
            if not bucket:
                del table[key]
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
        if type_name is None:
            return list(self.alive.values())
        return list(self.by_type.get(type_name, _EMPTY).values())

    def __len__(self) -> int:
        return len(self.alive)

    def __contains__(self, fact: object) -> bool:
        return isinstance(fact, Fact) and self.alive.get(fact.tag) is fact
