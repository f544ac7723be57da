"""A whole network as YAML or JSON text and back, exactly, through its plain-data form.

- :func:`to_data`, :func:`from_data` -- the plain-data form (:mod:`frames.snapshot` has
  its shape and checks) and a new network from it.
- :func:`to_yaml`, :func:`from_yaml`, :func:`to_json`, :func:`from_json` -- text forms
  (PyYAML's safe dumper and loader only); a syntax error is a
  :class:`~frames.errors.DataError` with the place.

Exact: ``from_data(to_data(net))`` has the same frames, values (a vector stays a
tuple), facets, ``instance`` order and graph, and ``to_data`` of it is equal.
"""

from __future__ import annotations

import json
from typing import Any

import yaml

from frames.demons import DemonRegistry
from frames.errors import DataError
from frames.network import Network
from frames.snapshot import VERSION, load_into, to_data

__all__ = ["to_data", "from_data", "to_yaml", "from_yaml", "to_json", "from_json", "VERSION"]

_Dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
_SafeLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def from_data(data: Any, registry: DemonRegistry | None = None) -> Network:
    """A network from :func:`to_data`'s shape; :class:`DataError` lists every problem."""
    return load_into(Network(registry), data)


def to_yaml(net: Network) -> str:
    """The network as a YAML document (safe dumper, keys in definition order)."""
    return yaml.dump(to_data(net), Dumper=_Dumper, sort_keys=False, allow_unicode=True)


def from_yaml(text: str, registry: DemonRegistry | None = None, file: str = "<yaml>") -> Network:
    """A network from :func:`to_yaml` text; syntax errors are :class:`DataError` with the place."""
    try:
        data = yaml.load(text, Loader=_SafeLoader)
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark
        place = f"{file}:{mark.line + 1}:{mark.column + 1}" if mark is not None else file
        raise DataError(f"{place}: expected YAML, got a syntax error: {err.problem}") from err
    except yaml.YAMLError as err:
        raise DataError(f"{file}: expected YAML, got a syntax error: {err}") from err
    return from_data(data, registry)


def to_json(net: Network, indent: int | None = 2) -> str:
    """The network as JSON text."""
    return json.dumps(to_data(net), indent=indent, ensure_ascii=False, allow_nan=False)


def from_json(text: str, registry: DemonRegistry | None = None, file: str = "<json>") -> Network:
    """A network from :func:`to_json` text; syntax errors are :class:`DataError` with the place."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as err:
        raise DataError(f"{file}:{err.lineno}:{err.colno}: expected JSON, got {err.msg}") from err
    return from_data(data, registry)
