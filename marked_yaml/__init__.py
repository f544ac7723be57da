"""YAML read safely with the place of every value kept: the reader both loaders share.

The assembly loader (:mod:`kr.model`) and the rule loader (:mod:`rules`) report every
problem at ``FILE:LINE:COL``; this small package gives them values that remember where
they were written. It knows nothing of rules or robots, so it is a package of its own
rather than a part of either.

- :mod:`marked_yaml.reader` -- :func:`load_yaml`, :func:`load_document`, :class:`Mark`,
  :class:`MarkedDict`, :class:`MarkedList`, :func:`mark_of`, :func:`read_source`.
- :mod:`marked_yaml.excerpt` -- :func:`excerpt`: a value quoted in a message, cut short.
- :mod:`marked_yaml.errors` -- :class:`SourceError`.
"""

from __future__ import annotations

from marked_yaml.errors import SourceError
from marked_yaml.excerpt import excerpt
from marked_yaml.reader import (
    MAX_DEPTH,
    MAX_EXPANSION,
    Document,
    Mark,
    MarkedDict,
    MarkedList,
    decode_source,
    load_document,
    load_yaml,
    load_yaml_file,
    mark_of,
    read_source,
)

__all__ = [
    "SourceError",
    "excerpt",
    "Document",
    "load_document",
    "read_source",
    "decode_source",
    "Mark",
    "MarkedDict",
    "MarkedList",
    "load_yaml",
    "load_yaml_file",
    "mark_of",
    "MAX_DEPTH",
    "MAX_EXPANSION",
]
