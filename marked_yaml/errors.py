"""The one error of :mod:`marked_yaml`.

- :class:`SourceError` -- a source that is not UTF-8 text, or not one well-formed YAML
  document (bad syntax, a duplicate key, an alias bomb, nesting too deep); ``str(err)``
  starts with the place, ``FILE:LINE:COL``.
"""

from __future__ import annotations

__all__ = ["SourceError"]


class SourceError(ValueError):
    """A YAML source is malformed: bad syntax, a duplicate key, an alias bomb, bad bytes."""
