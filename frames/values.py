"""Slot values: plain data only, stored immutable so the undo log cannot be bypassed.

- :data:`Value` -- the type of a stored value.
- :func:`plain` -- check and normalise one value: lists become tuples (so a vector put
  as a tuple comes back as a tuple), dicts become read-only mappings, numeric
  subclasses (``numpy.float64``) become ``float``/``int``. Anything else is refused.
- :func:`to_plain` -- the inverse for serialisers: tuples to lists, mappings to dicts.
- :func:`same`, :func:`index_of` -- equality that tells ``1``, ``1.0`` and ``True`` apart,
  because a slot holds each value once and YAML keeps them distinct.
- :func:`check_name` -- frame, slot and demon names are non-empty strings.
- :data:`ALL`, :data:`ANY` -- sentinels for "every value" (remove) and "any value"
  (``frames_where``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from types import MappingProxyType
from typing import Any, TypeAlias

from frames.errors import InvalidValueError

__all__ = ["Value", "plain", "to_plain", "same", "index_of", "check_name", "ALL", "ANY"]

Value: TypeAlias = str | int | float | bool | None | tuple[Any, ...] | Mapping[str, Any]


class _Sentinel:
    __slots__ = ("_name",)

    def __init__(self, name: str) -> None:
        self._name = name

    def __repr__(self) -> str:
        return self._name


#: ``remove(frame, slot, ALL)`` removes every own value of the slot.
ALL = _Sentinel("ALL")
#: ``frames_where(slot, ANY)`` matches a frame with any own value in the slot.
ANY = _Sentinel("ANY")

_KINDS = "str, int, float, bool, None, list, tuple or dict of those"


def plain(value: Any, where: str) -> Value:
    """Return ``value`` as stored: checked plain data, lists as tuples, dicts read-only.

    Raises :class:`InvalidValueError` naming ``where`` (``frame.slot``) otherwise.
    """
    kind = type(value)
    if kind is str or kind is bool or kind is int or value is None:
        return value
    if kind is float:
        if not math.isfinite(value):
            raise InvalidValueError(f"{where}: expected a finite number, got {value!r}")
        return value
    if kind is tuple or kind is list:
        # Vectors and matrix rows are the common case: finite floats only, kept as they are.
        for item in value:
            if type(item) is not float or not math.isfinite(item):
                return tuple(plain(item, where) for item in value)
        return value if kind is tuple else tuple(value)
    if isinstance(value, bool):
        return bool(value)
    if isinstance(value, str):
        return str(value)
    if isinstance(value, int):
        return int(value)
    if isinstance(value, float):
        return plain(float(value), where)
    if isinstance(value, (list, tuple)):
        return tuple(plain(item, where) for item in value)
    if isinstance(value, Mapping):
        items = {}
        for key, item in value.items():
            if type(key) is not str:
                raise InvalidValueError(f"{where}: expected str keys in a dict value, got {key!r}")
            items[key] = plain(item, where)
        return MappingProxyType(items)
    raise InvalidValueError(f"{where}: expected plain data ({_KINDS}), got {kind.__name__} {value!r}")


def to_plain(value: Value) -> Any:
    """Return a stored value as YAML/JSON-ready data: tuples as lists, mappings as dicts."""
    if isinstance(value, tuple):
        return [to_plain(item) for item in value]
    if isinstance(value, Mapping):
        return {key: to_plain(item) for key, item in value.items()}
    return value


def same(a: Value, b: Value) -> bool:
    """Are two stored values equal and of the same types all the way down?"""
    if type(a) is not type(b):
        return False
    if isinstance(a, tuple) and isinstance(b, tuple):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b, strict=True))
    if isinstance(a, Mapping) and isinstance(b, Mapping):
        return a.keys() == b.keys() and all(same(a[key], b[key]) for key in a)
    return a == b


def index_of(values: tuple, value: Value) -> int:
    """The position of ``value`` in ``values`` by :func:`same`, or -1."""
    if value not in values:  # fast: == is implied by same()
        return -1
    for i, item in enumerate(values):
        if same(item, value):
            return i
    return -1


def check_name(name: Any, what: str) -> str:
    """Return ``name`` if it is a non-empty string; else raise :class:`InvalidValueError`."""
    if type(name) is not str or not name:
        raise InvalidValueError(f"expected a non-empty string as {what}, got {name!r}")
    return name
