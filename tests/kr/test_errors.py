"""The knowledge base's errors: a problem's place read from its mark, its text unchanged."""

from __future__ import annotations

import pytest

from kr.errors import LoadError, Problem
from marked_yaml import Mark


@pytest.mark.parametrize("mark, place, text", [
    (None, (None, None, None), "msg"),
    (Mark("a:b.yaml", 3, 7), ("a:b.yaml", 3, 7), "a:b.yaml:3:7: msg"),
    ("f.yaml", ("f.yaml", None, None), "f.yaml: msg"),
    ("f.yaml:4", ("f.yaml", 4, None), "f.yaml:4: msg"),
    ("<task>:1:9", ("<task>", 1, 9), "<task>:1:9: msg"),
    ("my:odd.yaml:2:5", ("my:odd.yaml", 2, 5), "my:odd.yaml:2:5: msg"),
], ids=["none", "mark", "file", "file-line", "written", "colon-in-file"])
def test_problem_place(mark, place, text):
    """``file``, ``line`` and ``column`` come from the mark; ``str()`` is as printed before."""
    problem = Problem(mark, "msg")
    assert (problem.file, problem.line, problem.column) == place
    assert str(problem) == text


def test_load_error_text_is_one_problem_a_line():
    """``str()`` of a load error prints each problem on its own line, its place first."""
    err = LoadError([Problem(Mark("f.yaml", 1, 2), "one"), Problem(None, "two")])
    assert str(err) == "f.yaml:1:2: one\ntwo"
