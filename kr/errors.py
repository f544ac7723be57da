"""Errors raised by the assembly knowledge base.

Every class derives from :class:`KRError`. The CLI reports any of them as bad input
(exit status 2): ``str(err)`` is one problem per line, each of the form
``FILE:LINE:COL: what is wrong`` where the place is known.

- :class:`KRError` -- the base class.
- :class:`Problem` -- one thing wrong in an input, with its place (a mark) when known.
- :class:`LoadError` -- an assembly file that cannot be loaded: every problem found in it.
- :class:`UnknownNameError` -- a model asked for an object or feature it does not have.
- :class:`UnknownBodyError` -- a body named to the contact-graph functions is not in the graph.
- :class:`ContactGraphError` -- a contact graph that is directed or has an edge without a kind.
- :class:`BoundError` -- a size, depth or count bound that is not a whole number in range.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

__all__ = ["KRError", "Problem", "LoadError", "UnknownNameError", "UnknownBodyError", "ContactGraphError", "BoundError"]


class KRError(Exception):
    """Base class of the knowledge base's errors."""


@dataclass(frozen=True)
class Problem:
    """One problem in an input: ``mark`` is where (``FILE:LINE:COL`` when printed) or None."""

    mark: Any
    message: str

    def __str__(self) -> str:
        return self.message if self.mark is None else f"{self.mark}: {self.message}"


class LoadError(KRError, ValueError):
    """Raised when an assembly file is malformed or its relations do not hold in its poses.

    ``problems`` holds every problem found in the file, in the order found; ``str(err)``
    prints one a line.
    """

    def __init__(self, problems: Iterable[Problem]) -> None:
        self.problems: list[Problem] = list(problems)
        super().__init__("\n".join(str(p) for p in self.problems))


class UnknownNameError(KRError, KeyError):
    """Raised when a model is asked for an object or feature it does not have."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


class UnknownBodyError(KRError, KeyError):
    """Raised when a body named as the target or as stationary is not in the graph."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


class ContactGraphError(KRError, ValueError):
    """Raised when the contact graph is directed or an edge has no ``kind``."""


class BoundError(KRError, ValueError):
    """Raised when a size, depth or count bound is not a whole number in range."""
