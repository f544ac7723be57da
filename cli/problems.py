"""Errors as data: each problem's place apart from its message, and the ``--json`` error document.

The libraries report a problem as one line, ``FILE:LINE:COL: what is wrong`` where the
place is known. The ``error:`` lines on stderr print exactly that text; a script that
asked for ``--json`` gets the same problems with the place in fields of their own
(docs/cli.md, "Errors"). Places are taken from the error's data where it carries them
(:class:`kr.errors.Problem` marks, an ``OSError``'s file name) and read from the text
otherwise, preferring the file names the command was given, since a file name may
contain ``:``.

- :class:`ReportedProblem` -- one problem: message, file, line, column.
- :func:`split_place` -- ``FILE:LINE:COL: message`` text as a :class:`ReportedProblem`.
- :func:`problems_of` -- the problems of a library error, one per ``error:`` line.
- :func:`error_document` -- the JSON document of a refused command.
- :func:`solve_hint` -- the line of advice ``kr check`` ends with when every problem is a
  relation that moving the bodies can mend (``kr solve`` does).
- :data:`USAGE`, :data:`BAD_INPUT_CODE` -- the two error codes.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

from kr.errors import LoadError, Problem

__all__ = ["ReportedProblem", "split_place", "problems_of", "error_document", "solve_hint", "USAGE",
           "BAD_INPUT_CODE"]

#: The error code of a command line click could not parse (an unknown option, a missing argument).
USAGE = "usage"
#: The error code of an input a library refused (a file, a name, a rule set).
BAD_INPUT_CODE = "bad-input"

# The place at the start of a line: the shortest FILE followed by :LINE:COL: (or :LINE:).
_PLACED = re.compile(r"(?P<file>.+?):(?P<line>\d+):(?:(?P<column>\d+):)? (?P<message>.*)", re.S)
# What may follow a file name known to be at the start: :LINE:COL:, :LINE: or just :.
_AFTER_FILE = re.compile(r":(?:(?P<line>\d+):(?:(?P<column>\d+):)?)? (?P<message>.*)", re.S)
# A place that is a file alone, when the command was not given it: a path with no blank
# that names a YAML or JSON file.
_FILE_ONLY = re.compile(r"(?P<file>[^\s:]\S*?\.(?:ya?ml|json)): (?P<message>.*)", re.S)


@dataclass(frozen=True)
class ReportedProblem:
    """One problem as the JSON error document carries it; None where the place is unknown."""

    message: str
    file: str | None = None
    line: int | None = None
    column: int | None = None

    def to_json(self) -> dict[str, Any]:
        """``{"message", "file", "line", "column"}``, every key always present."""
        return {"message": self.message, "file": self.file, "line": self.line, "column": self.column}


def split_place(text: str, files: Iterable[str] = ()) -> ReportedProblem:
    """Split one ``error:`` line into its place and its message.

    A line starting with one of ``files`` (longest first) followed by ``:`` takes that
    file whatever it contains; otherwise the file is the shortest prefix followed by
    ``:LINE:COL: `` (or ``:LINE: ``), or else a blank-free ``.yaml``, ``.yml`` or
    ``.json`` path followed by ``: ``. A line with none of these has no place.

    Example
    -------
    >>> split_place("a:b.yaml:3:7: expected a number, got 'x'")
    ReportedProblem(message="expected a number, got 'x'", file='a:b.yaml', line=3, column=7)
    >>> split_place("my: file.yaml: no frame 'B9'", files=["my: file.yaml"]).file
    'my: file.yaml'
    """
    for file in sorted({f for f in files if f}, key=len, reverse=True):
        if text.startswith(file):
            rest = _AFTER_FILE.fullmatch(text[len(file):])
            if rest is not None:
                return _placed(rest["message"], file, rest["line"], rest["column"])
    found = _PLACED.fullmatch(text)
    if found is not None:
        return _placed(found["message"], found["file"], found["line"], found["column"])
    found = _FILE_ONLY.fullmatch(text)
    if found is not None:
        return ReportedProblem(found["message"], found["file"])
    return ReportedProblem(text)


def _placed(message: str, file: str, line: str | None, column: str | None) -> ReportedProblem:
    return ReportedProblem(message, file, int(line) if line else None, int(column) if column else None)


def _from_problem(problem: Problem, files: Sequence[str]) -> ReportedProblem:
    if problem.mark is None:  # a problem passed on from elsewhere carries its place in its text
        return split_place(problem.message, files)
    if problem.file is None:
        return ReportedProblem(problem.message)
    return ReportedProblem(problem.message, problem.file, problem.line, problem.column)


def problems_of(err: BaseException, lines: Sequence[str], files: Iterable[str] = ()) -> list[ReportedProblem]:
    """The problems of ``err``, one for each of its ``error:`` ``lines``, in order.

    ``files`` are the file names the command was given (FILE, a rule file), used to read
    a place whose file name contains ``:``.
    """
    known = list(files)
    if isinstance(err, LoadError) and len(err.problems) == len(lines):
        return [_from_problem(p, known) for p in err.problems]
    if isinstance(err, OSError) and err.filename is not None:
        return [ReportedProblem(str(err.strerror or err), str(err.filename))]
    return [split_place(line, known) for line in lines]


def error_document(code: str, kind: str, problems: Sequence[ReportedProblem]) -> dict[str, Any]:
    """The JSON document a command given ``--json`` prints on stdout when it is refused.

    ``error`` is the first problem with the error's ``code`` (:data:`USAGE` or
    :data:`BAD_INPUT_CODE`) and ``type`` (the exception's class name); ``errors`` holds
    every problem, the first included.
    """
    entries = [p.to_json() for p in problems] or [ReportedProblem(kind).to_json()]
    return {"error": {"code": code, "type": kind, **entries[0]}, "errors": entries}


def solve_hint(err: BaseException, file: str) -> str | None:
    """``hint: 'kr solve FILE' can move ...`` when every problem of ``err`` is a relation that
    does not hold in the poses given but may in others; None otherwise (other problems, or
    sizes that fit in no pose, are not the solver's to mend)."""
    # Imported here: this module is loaded by every command, the model only by those that read files.
    from kr.model.relations import RelationMiss

    if isinstance(err, LoadError) and err.problems and all(isinstance(p, RelationMiss) for p in err.problems):
        return f"hint: 'kr solve {file}' can move the bodies until the relations hold"
    return None
