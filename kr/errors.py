"""Errors raised by the assembly knowledge base.

Every class derives from :class:`KRError`. The CLI reports any of them as bad input
(exit status 2): ``str(err)`` is one problem per line, each of the form
``FILE:LINE:COL: what is wrong`` where the place is known.

- :class:`KRError` -- the base class.
- :class:`Problem` -- one thing wrong in an input, with its place (a mark) when known.
- :class:`LoadError` -- an assembly file that cannot be loaded: every problem found in it.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

__all__ = ["KRError", "Problem", "LoadError"]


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
