"""Errors raised by the rule engine and its loaders.

Every class derives from :class:`RuleError`. ``str(err)`` is one problem per line, each
``FILE:LINE:COL: what is wrong`` where the place is known.

- :class:`SourceError` -- malformed YAML (syntax, duplicate key, alias bomb).
- :class:`ExpressionError` -- an expression that does not tokenize or parse.
- :class:`RuleSetError` -- a rule file with problems; carries every problem found.
- :class:`UnknownRuleSetError` -- a rule-set name that is neither shipped nor a file.
- :class:`UnknownFunctionError` -- a function name missing from a registry.
- :class:`FactError` -- a fact with an undeclared field, a value that is not plain, or a
  value of the wrong declared type.
- :class:`EvaluationError` -- an expression failed while a rule was matched or fired.
- :class:`FiringCapError` -- a run exceeded its firing cap (a runaway rule set).
- :class:`MatchCapError` -- a run's joins tried more partial matches than its cap (a
  join that never fires, which the firing cap cannot see).
"""

from __future__ import annotations

from collections.abc import Iterable

import marked_yaml

__all__ = [
    "RuleError",
    "SourceError",
    "ExpressionError",
    "RuleSetError",
    "UnknownRuleSetError",
    "UnknownFunctionError",
    "FactError",
    "EvaluationError",
    "FiringCapError",
    "MatchCapError",
]


class RuleError(Exception):
    """Base class of the rule engine's errors."""


class SourceError(RuleError, marked_yaml.SourceError):
    """A rule file is malformed YAML: bad syntax, a duplicate key, an alias bomb.

    It is a :class:`marked_yaml.SourceError` too.
    """


class ExpressionError(RuleError, ValueError):
    """An expression does not tokenize or parse; ``column`` is 1-based inside its text."""

    def __init__(self, message: str, column: int) -> None:
        super().__init__(message)
        self.message = message
        self.column = column


class RuleSetError(RuleError, ValueError):
    """A rule file has problems; ``problems`` holds each as one ``PLACE: what`` line."""

    def __init__(self, problems: Iterable[str]) -> None:
        self.problems = tuple(problems)
        super().__init__("\n".join(self.problems))


class UnknownRuleSetError(RuleError, KeyError):
    """A rule-set name is neither a shipped set nor an existing file."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


class UnknownFunctionError(RuleError, KeyError):
    """A function is not in the registry an expression is compiled against."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


class FactError(RuleError, ValueError):
    """A fact is malformed: an undeclared field, a value that is not plain, a wrong declared type."""


class EvaluationError(RuleError):
    """An expression raised while a rule was being matched or fired (rule and place in the text)."""


class FiringCapError(RuleError, RuntimeError):
    """The engine fired more rules than its cap allows: the rule set probably never quiesces."""


class MatchCapError(RuleError, RuntimeError):
    """The engine's joins tried more partial matches than its cap allows: some join is too loose."""
