"""Errors as data: places read apart from messages, and the JSON error document's shape."""

from __future__ import annotations

import pytest

from cli.problems import BAD_INPUT_CODE, ReportedProblem, error_document, problems_of, split_place
from kr.errors import LoadError, Problem, UnknownBodyError
from marked_yaml import Mark

P = ReportedProblem


@pytest.mark.parametrize("text, files, expected", [
    ("f.yaml:3:7: expected a number, got 'x'", (), P("expected a number, got 'x'", "f.yaml", 3, 7)),
    ("f.yaml:3: a line but no column", (), P("a line but no column", "f.yaml", 3, None)),
    ("a:b.yaml:3:7: a colon in the file name", (), P("a colon in the file name", "a:b.yaml", 3, 7)),
    ("C:\\x.yaml:2:1: a drive letter", (), P("a drive letter", "C:\\x.yaml", 2, 1)),
    ("<string>:1:2: invalid YAML: bad: thing", (), P("invalid YAML: bad: thing", "<string>", 1, 2)),
    ("rules/r.yaml: rule set 'r': no rules", (), P("rule set 'r': no rules", "rules/r.yaml", None, None)),
    ("my: odd.yaml: no frame 'B9'", ("my: odd.yaml",), P("no frame 'B9'", "my: odd.yaml", None, None)),
    ("my: odd.yaml:4:2: bad", ("my", "my: odd.yaml"), P("bad", "my: odd.yaml", 4, 2)),
    ("a:1:2: weird.yaml:3:4: m", ("a:1:2: weird.yaml",), P("m", "a:1:2: weird.yaml", 3, 4)),
    ("expected a shipped rule set (default, paper), got 'x'", (), P("expected a shipped rule set (default, paper), got 'x'")),
    ("B1.colour: not a slot", (), P("B1.colour: not a slot")),
], ids=["full", "line-only", "colon-in-file", "drive", "angle-name", "file-only", "known-file-only",
        "known-file-longest", "known-file-with-digits", "no-place", "frame-place"])
def test_split_place(text, files, expected):
    """A line's place is read apart from its message, a known file name taken whole."""
    assert split_place(text, files) == expected


class TestProblemsOf:
    """One problem per ``error:`` line, the place from the error's data where it has one."""

    def test_load_error_places_come_from_marks(self):
        err = LoadError([Problem(Mark("x:y.yaml", 2, 5), "first: thing"), Problem(None, "x:y.yaml:9:1: passed on")])
        lines = str(err).splitlines()
        assert problems_of(err, lines) == [P("first: thing", "x:y.yaml", 2, 5), P("passed on", "x:y.yaml", 9, 1)]

    def test_a_written_mark(self):
        err = LoadError([Problem("<task>:1:7", "expected a task")])
        assert problems_of(err, str(err).splitlines()) == [P("expected a task", "<task>", 1, 7)]

    def test_os_error(self):
        err = FileNotFoundError(2, "No such file or directory", "no:such.yaml")
        assert problems_of(err, ["no:such.yaml: No such file or directory"]) == [
            P("No such file or directory", "no:such.yaml")]

    def test_text_with_the_files_given(self):
        err = UnknownBodyError("my: f.yaml: unknown object 'B9'")
        assert problems_of(err, [str(err)], ["my: f.yaml"]) == [P("unknown object 'B9'", "my: f.yaml")]


def test_document_shape():
    """``error`` is the first problem with code and type; ``errors`` has every one; keys always there."""
    doc = error_document(BAD_INPUT_CODE, "LoadError", [P("one", "f.yaml", 1, 2), P("two")])
    assert doc == {
        "error": {"code": "bad-input", "type": "LoadError", "message": "one", "file": "f.yaml", "line": 1,
                  "column": 2},
        "errors": [{"message": "one", "file": "f.yaml", "line": 1, "column": 2},
                   {"message": "two", "file": None, "line": None, "column": None}],
    }


def test_document_of_an_error_without_text():
    """An error with no message still makes a document with one entry."""
    doc = error_document(BAD_INPUT_CODE, "KRError", [])
    assert doc["errors"] == [{"message": "KRError", "file": None, "line": None, "column": None}]
