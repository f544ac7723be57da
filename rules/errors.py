"""Errors raised by the rule engine and its loaders.

Every class derives from :class:`RuleError`. ``str(err)`` is one problem per line, each
``FILE:LINE:COL: what is wrong`` where the place is known.
"""

from __future__ import annotations

__all__ = ["RuleError", "SourceError"]


class RuleError(Exception):
    """Base class of the rule engine's errors."""


class SourceError(RuleError, ValueError):
    """A YAML source is malformed: bad syntax, a duplicate key, an alias bomb."""
