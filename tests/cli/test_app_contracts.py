"""The app's contracts: a JSON error document for every ``--json`` command, and ``--version``."""

from __future__ import annotations

import importlib.metadata
import json

import pytest

from tests.cli.conftest import run
from tests.conftest import EXAMPLES

FIG5 = str(EXAMPLES / "fig05.yaml")
KEYS = {"message", "file", "line", "column"}




@pytest.fixture()
def broken(tmp_path):
    """An assembly file with two problems, in a folder whose name holds a ':'."""
    folder = tmp_path / "odd:name"
    folder.mkdir()
    path = folder / "bad.yaml"
    path.write_text("assembly: x\nobjects:\n  B1: {shape: block}\n  B2: {shape: block, size: [0, 1, 1]}\n")
    return str(path)


# Every command that takes --json, made to fail on its input.
FAILING = [
    ("check", lambda bad: ["check", bad]),
    ("show", lambda bad: ["show", FIG5, "B9"]),
    ("query", lambda bad: ["query", FIG5, "B9", "dof"]),
    ("find", lambda bad: ["find", FIG5, "--ako", "no-such-kind"]),
    ("dof", lambda bad: ["dof", FIG5, "B9"]),
    ("groups", lambda bad: ["groups", FIG5, "B9"]),
    ("tree", lambda bad: ["tree", FIG5, "B9"]),
    ("rules-show", lambda bad: ["rules", "show", "no-such-set"]),
    ("rules-check", lambda bad: ["rules", "check", "no-such-set"]),
    ("run", lambda bad: ["run", bad]),
    ("solve", lambda bad: ["solve", bad]),
    ("plan", lambda bad: ["plan", bad]),
    ("range", lambda bad: ["range", FIG5, "B9"]),
]


@pytest.mark.parametrize("name, args", FAILING, ids=[n for n, _ in FAILING])
def test_every_json_command_prints_an_error_document(name, args, broken):
    """Bad input with --json: exit 2, ``error:`` lines on stderr, one error document on stdout."""
    result = run(*args(broken), "--json")
    assert result.exit_code == 2, result.output
    doc = json.loads(result.stdout)
    assert set(doc) == {"error", "errors"}
    assert doc["error"]["code"] == "bad-input" and set(doc["error"]) == KEYS | {"code", "type"}
    assert doc["errors"] and all(set(e) == KEYS for e in doc["errors"])
    lines = result.stderr.strip().splitlines()
    assert len(lines) == len(doc["errors"]) and all(line.startswith("error: ") for line in lines)
    assert "Traceback" not in result.output


def test_places_survive_a_colon_in_the_path(broken):
    """Each problem's file, line and column are fields, read right though the path holds ':'."""
    result = run("check", broken, "--json")
    doc = json.loads(result.stdout)
    assert [(e["file"], e["line"], e["column"]) for e in doc["errors"]] == [(broken, 3, 7), (broken, 4, 29)]
    assert doc["errors"][0]["message"] == "missing key 'size' in object B1 (block)"
    assert doc["error"]["type"] == "LoadError"
    assert result.stderr.splitlines()[0] == f"error: {broken}:3:7: missing key 'size' in object B1 (block)"


def test_a_file_only_place():
    """A problem placed in a file but at no line has the file and null line and column."""
    doc = json.loads(run("dof", FIG5, "B9", "--json").stdout)
    assert doc["error"]["file"] == FIG5 and doc["error"]["line"] is None and doc["error"]["column"] is None
    assert doc["error"]["message"].startswith("unknown object 'B9'")


def test_missing_file():
    """A file that is not there: its name in ``file``, the OS error's class as ``type``."""
    doc = json.loads(run("check", "no/such.yaml", "--json").stdout)
    assert doc["error"]["file"] == "no/such.yaml" and doc["error"]["type"] == "FileNotFoundError"


@pytest.mark.parametrize("args", [
    ["groups", FIG5, "B2", "--limit", "-3", "--json"],
    ["dof", FIG5, "--json"],
    ["frobnicate", "--json"],
], ids=["bad-value-before-json", "missing-argument", "unknown-command"])
def test_usage_errors_answer_in_json_too(args):
    """A command line click cannot parse still gives a document, with code ``usage``."""
    result = run(*args)
    assert result.exit_code == 2
    doc = json.loads(result.stdout)
    assert doc["error"]["code"] == "usage" and doc["error"]["file"] is None
    assert result.stderr.startswith("error: ")


def test_without_json_stdout_stays_empty(broken):
    """Without --json a refused command prints nothing on stdout."""
    result = run("check", broken)
    assert result.exit_code == 2 and result.stdout == ""


def test_json_after_double_dash_is_not_an_option():
    """``--`` ends the options: a body called ``--json`` does not ask for JSON."""
    result = run("dof", FIG5, "--", "--json")
    assert result.exit_code == 2 and result.stdout == "" and "unknown object '--json'" in result.stderr


def test_answered_no_is_not_an_error():
    """Exit 1 (disagreements found) prints the answer's document, not an error document."""
    result = run("rules", "check", "paper", "--cases", "150", "--json")
    assert result.exit_code == 1
    assert "disagreements" in json.loads(result.stdout)


class TestVersion:
    """``kr --version`` reads the installed package's metadata."""

    def test_installed(self):
        result = run("--version")
        assert result.exit_code == 0
        assert result.output == f"kr, version {importlib.metadata.version('kr')}\n"

    def test_not_installed(self, monkeypatch):
        def missing(name: str) -> str:
            raise importlib.metadata.PackageNotFoundError(name)

        monkeypatch.setattr(importlib.metadata, "version", missing)
        result = run("--version")
        assert result.exit_code == 0 and "Traceback" not in result.output
        assert result.output.startswith("kr, version unknown (no package metadata for 'kr'")
