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
- :class:`ConstraintError` -- constraint fields that do not make a constraint.
- :class:`RelationError` -- a relation added that does not hold in the current poses.
- :class:`UnknownRelationError` -- a relation asked for that the knowledge base does not hold.
- :class:`RefusedError` -- a task refused: what blocks it and what motion was needed
  (the CLI reports it as a "no", exit status 1, not as bad input).
- :class:`NoOverlapError` -- faces that no in-plane shift can make overlap as asked.
- :class:`SolidError` -- a solid that cannot be (unknown kind, bad dimensions).
- :class:`ExportError` -- an export format that does not exist, or a bad scale.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

__all__ = [
    "KRError",
    "Problem",
    "LoadError",
    "UnknownNameError",
    "UnknownBodyError",
    "ContactGraphError",
    "BoundError",
    "ConstraintError",
    "RelationError",
    "UnknownRelationError",
    "RefusedError",
    "NoOverlapError",
    "SolidError",
    "ExportError",
]


class KRError(Exception):
    """Base class of the knowledge base's errors."""


@dataclass(frozen=True)
class Problem:
    """One problem in an input: ``mark`` is where (``FILE:LINE:COL`` when printed) or None.

    A mark is a :class:`marked_yaml.Mark` (``file``, ``line``, ``column``), a bare file
    name, or None; :attr:`file`, :attr:`line` and :attr:`column` read the place from it
    without parsing the printed text (None where the mark does not say).
    """

    mark: Any
    message: str

    def __str__(self) -> str:
        return self.message if self.mark is None else f"{self.mark}: {self.message}"

    @property
    def file(self) -> str | None:
        """The file of the place, or None."""
        return self._place()[0]

    @property
    def line(self) -> int | None:
        """The 1-based line of the place, or None."""
        return self._place()[1]

    @property
    def column(self) -> int | None:
        """The 1-based column of the place, or None."""
        return self._place()[2]

    def _place(self) -> tuple[str | None, int | None, int | None]:
        mark = self.mark
        if mark is None:
            return None, None, None
        if isinstance(mark, str):  # a place written out: FILE, FILE:LINE or FILE:LINE:COL
            found = _WRITTEN_PLACE.fullmatch(mark)
            if found is None:
                return mark, None, None
            line, column = found["line"], found["column"]
            return found["file"], int(line) if line else None, int(column) if column else None
        file = getattr(mark, "file", None)
        return (str(file) if file is not None else None, _whole(getattr(mark, "line", None)),
                _whole(getattr(mark, "column", None)))


#: A place as text; the file is the shortest prefix that leaves ``:LINE`` or ``:LINE:COL``.
_WRITTEN_PLACE = re.compile(r"(?P<file>.+?)(?::(?P<line>\d+)(?::(?P<column>\d+))?)?", re.S)


def _whole(value: Any) -> int | None:
    return value if isinstance(value, int) and not isinstance(value, bool) else None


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
    """Raised when a body named (a target, a stationary body, an object asked about) does not exist."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


class ContactGraphError(KRError, ValueError):
    """Raised when the contact graph is directed or an edge has no ``kind``."""


class BoundError(KRError, ValueError):
    """Raised when a size, depth or count bound is not a whole number in range."""


class ConstraintError(KRError, ValueError):
    """Raised when a constraint's fields do not make a constraint (the message says which and why)."""


class RelationError(KRError, ValueError):
    """Raised when a relation added to the knowledge base does not hold in the current poses."""


class UnknownRelationError(KRError, KeyError):
    """Raised when a relation asked for is not in the knowledge base."""

    def __str__(self) -> str:
        return str(self.args[0]) if self.args else ""


class RefusedError(KRError, ValueError):
    """Raised when a task or a relation cannot be carried out: which relation or body blocks
    it and what motion was needed (wrong feature kinds, profiles that do not match, a depth
    outside the hole or the shaft, a motion no set of bodies can make, no progress).

    ``reasons`` lists each thing that stands in the way, in the checker's words.
    """

    def __init__(self, message: str, reasons: list[str] | None = None) -> None:
        super().__init__(message)
        self.reasons: list[str] = list(reasons) if reasons is not None else [message]


class NoOverlapError(KRError, ValueError):
    """Raised when no in-plane shift can make the faces overlap as deeply as asked."""


class SolidError(KRError, ValueError):
    """Raised for a solid that cannot be: unknown kind, missing or non-positive dimensions."""


class ExportError(KRError, ValueError):
    """Raised when asked for a format that does not exist or a scale that is not positive."""
