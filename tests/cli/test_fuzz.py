"""Damaged assembly files through every command that reads one: an answer, or errors at their places.

Each case is one example damaged by the seeded mutator (:mod:`tests.cli.mutator`), run
in-process through ``kr check`` (text and ``--json``) and three more of the commands
that read an assembly, chosen by the seed so that every command gets its share:
``show``, ``query``, ``find``, ``dof``, ``groups``, ``tree``, ``run`` (with ``--save``
and ``--program``; a saved file must load again), ``export`` (each format), ``plot``,
``shell`` (a damaged task typed at its prompt), ``solve`` and ``plan`` (with ``-o`` and
``--exploded``: an exploded file must load again and ``kr run`` must build it; with
``--check``: only interlocked parts may answer "no"). Whatever the damage, a command

- exits 0 or 1 (answered; 1 only where a command may answer "no": a task refused,
  relations that cannot all hold, parts interlocked),
  or 2 with every ``error:`` line placed ``FILE:LINE:COL`` (the file given, or
  ``<task>`` for a line typed at the shell);
- never ends in a Python traceback, nor in the shell's "internal error".

:data:`CASES` cases run by default (a few hundred, well under a minute); set
``KR_FUZZ_CASES`` for more and ``KR_FUZZ_FIRST`` to start elsewhere, and a failure
names its seed, so that ``KR_FUZZ_FIRST=SEED KR_FUZZ_CASES=1`` runs it alone. A
hypothesis test splices arbitrary bytes into the examples as well.
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Callable
from pathlib import Path

import pytest
from click.testing import CliRunner, Result
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cli.main import main
from tests.cli.mutator import mutant, names_in, task_line
from tests.conftest import EXAMPLES

#: How many damaged files a run tries, and the seed of the first.
CASES = int(os.environ.get("KR_FUZZ_CASES", "240"))
FIRST = int(os.environ.get("KR_FUZZ_FIRST", "0"))

_EXAMPLES = sorted(EXAMPLES.glob("*.yaml"))
_TEXTS = {path.name: path.read_text(encoding="utf-8") for path in _EXAMPLES}

#: A command's arguments for the damaged FILE, a BODY it names, and a folder for what it writes.
Command = Callable[[str, str, Path], list[str]]
COMMANDS: dict[str, Command] = {
    "show": lambda f, body, out: ["show", f],
    "show-frame": lambda f, body, out: ["show", f, body, "--json"],
    "query": lambda f, body, out: ["query", f, body, "dof"],
    "find": lambda f, body, out: ["find", f, "--ako", "block", "--where", "stationary=false"],
    "dof": lambda f, body, out: ["dof", f, body, "--explain"],
    "dof-exact": lambda f, body, out: ["dof", f, body, "--rules", "exact", "--json"],
    "groups": lambda f, body, out: ["groups", f, body],
    "tree": lambda f, body, out: ["tree", f, body, "--json"],
    "run": lambda f, body, out: ["run", f, "--keep-going", "--save", str(out / "saved.yaml"),
                                 "--program", str(out / "program.yaml")],
    "run-json": lambda f, body, out: ["run", f, "--json"],
    "export-urdf": lambda f, body, out: ["export", f, "--format", "urdf", "-o", str(out / "out.urdf")],
    "export-json": lambda f, body, out: ["export", f, "--format", "json"],
    "export-dot": lambda f, body, out: ["export", f, "--format", "dot"],
    "export-graphml": lambda f, body, out: ["export", f, "--format", "graphml"],
    "plot": lambda f, body, out: ["plot", f, "-o", str(out / "out.svg"), "--view", "top"],
    "shell": lambda f, body, out: ["shell", f],
    "solve": lambda f, body, out: ["solve", f, "-o", str(out / "solved.yaml")],
    "solve-json": lambda f, body, out: ["solve", f, "--json", "--explain"],
    "plan": lambda f, body, out: ["plan", f, "--tree", "-o", str(out / "plan.yaml"),
                                  "--exploded", str(out / "exploded.yaml")],
    "plan-json": lambda f, body, out: ["plan", f, "--json", "--check"],
    "range": lambda f, body, out: ["range", f, body, "--json"],
}
#: The commands that may answer "no" (exit 1): a task refused, relations that cannot all hold, parts interlocked.
_MAY_ANSWER_NO = {"run", "run-json", "shell", "solve", "solve-json", "plan", "plan-json"}
#: The commands that take a file whose relations do not hold (which kr check refuses).
_LENIENT = {"solve", "solve-json"}


def _run(args: list[str], stdin: str | None = None) -> Result:
    return CliRunner().invoke(main, args, input=stdin, prog_name="kr")


def assert_answered_or_placed(result: Result, args: list[str], files: tuple[str, ...], what: str) -> None:
    """``result`` is an answer (0, or 1 where allowed) or bad input whose every error line has its place."""
    context = f"kr {' '.join(a[:80] for a in args)}\n  damage: {what}\n  output: {result.output[:2000]}"
    if result.exception is not None and not isinstance(result.exception, SystemExit):
        raise AssertionError(f"traceback ({type(result.exception).__name__}: {result.exception})\n{context}") \
            from result.exception
    assert "Traceback" not in result.output and "internal error" not in result.output, context
    assert result.exit_code in (0, 1, 2), context
    if result.exit_code == 2:
        lines = [line for line in result.stderr.splitlines() if line.startswith("error: ")]
        assert lines, context
        placed = re.compile("error: (?:" + "|".join(re.escape(f) for f in files) + r"):\d+:\d+: ")
        for line in lines:
            assert placed.match(line), f"unplaced: {line[:300]}\n{context}"
            assert len(line) < 2000, f"too long ({len(line)} characters): {line[:300]}\n{context}"


def _commands_for(seed: int) -> list[str]:
    """Three commands for this seed, turning through the list so that each gets its share."""
    names = list(COMMANDS)
    return [names[(3 * seed + i) % len(names)] for i in range(3)]


@pytest.mark.parametrize("seed", range(FIRST, FIRST + CASES))
def test_a_damaged_file(seed, tmp_path):
    """One example damaged by the seed's mutations: every command answers or refuses with places."""
    example = _EXAMPLES[seed % len(_EXAMPLES)]
    damaged = mutant(_TEXTS[example.name], seed)
    path = tmp_path / f"damaged-{seed}.yaml"
    path.write_bytes(damaged.data)
    file = str(path)
    names = names_in(damaged.data) or ["B1"]
    body = names[seed % len(names)]
    what = f"seed {seed}, {example.name}: {'; '.join(damaged.what)}"
    for args in (["check", file], ["check", file, "--json"]):
        result = _run(args)
        assert_answered_or_placed(result, args, (file,), what)
    if args[-1] == "--json":
        document = json.loads(result.stdout)
        if result.exit_code == 2:
            assert all(e["file"] == file and e["line"] and e["column"] for e in document["errors"]), document
    loads = result.exit_code == 0
    for name in _commands_for(seed):
        args = COMMANDS[name](file, body, tmp_path)
        stdin = f"do {task_line(_TEXTS[example.name], seed)}\ndof {body}\ntasks\nrun\n" if name == "shell" else None
        result = _run(args, stdin)
        assert_answered_or_placed(result, args, (file, "<task>"), what)
        if result.exit_code == 1:
            assert name in _MAY_ANSWER_NO, f"kr {' '.join(args)} answered 1\n  damage: {what}"
        if not loads and name not in _LENIENT:
            assert result.exit_code == 2, f"kr check refused the file, kr {name} did not\n  damage: {what}"
        solved = tmp_path / "solved.yaml"
        if name == "solve" and solved.exists():
            assert result.exit_code == 0, f"kr solve wrote a file but answered {result.exit_code}\n  damage: {what}"
            again = _run(["check", str(solved)])
            assert again.exit_code == 0, f"the solved file does not load: {again.output[:1000]}\n  damage: {what}"
            solved.unlink()
        saved = tmp_path / "saved.yaml"
        if name == "run" and saved.exists():
            again = _run(["check", str(saved)])
            assert again.exit_code == 0, f"the saved file does not load: {again.output[:1000]}\n  damage: {what}"
            saved.unlink()
        if name == "plan":
            _check_the_plan_written(tmp_path, result, what)
        if name == "plan-json" and result.exit_code == 1:
            document = json.loads(result.stdout)
            assert document["ok"] is False, f"kr plan --check: the plan does not rebuild: {document}\n  damage: {what}"


def _check_the_plan_written(folder: Path, result: Result, what: str) -> None:
    """``kr plan -o --exploded`` wrote both files or neither; the exploded file loads, and ``kr run`` builds it."""
    plan, exploded = folder / "plan.yaml", folder / "exploded.yaml"
    assert plan.exists() == exploded.exists() == (result.exit_code == 0), \
        f"kr plan answered {result.exit_code}, plan written: {plan.exists()}, exploded: {exploded.exists()}\n  damage: {what}"
    if result.exit_code != 0:
        return
    built = _run(["run", str(exploded)])
    assert built.exit_code == 0, f"kr run does not build the exploded file: {built.output[:1000]}\n  damage: {what}"
    plan.unlink()
    exploded.unlink()


@settings(max_examples=60, suppress_health_check=[HealthCheck.function_scoped_fixture], deadline=None)
@given(example=st.sampled_from(sorted(_TEXTS)), where=st.floats(0, 1), junk=st.binary(min_size=1, max_size=12))
def test_bytes_spliced_into_an_example(example, where, junk, tmp_path):
    """Arbitrary bytes put anywhere in an example: ``kr check --json`` answers, or every error has its place."""
    data = _TEXTS[example].encode()
    at = int(where * len(data))
    path = tmp_path / "spliced.yaml"
    path.write_bytes(data[:at] + junk + data[at:])
    args = ["check", str(path), "--json"]
    result = _run(args)
    assert_answered_or_placed(result, args, (str(path),), f"{junk!r} at byte {at} of {example}")
    if result.exit_code == 2:
        errors = json.loads(result.stdout)["errors"]
        assert all(e["line"] and e["column"] for e in errors), errors


class TestFoundByFuzzing:
    """Each failure the damaged files found, alone: it crashed, or its message had no place or no end."""

    @staticmethod
    def _refused(tmp_path: Path, data: bytes, *commands: list[str]) -> list[str]:
        """Run each command on ``data`` as a file; each must exit 2 with the same placed lines, which are returned."""
        path = tmp_path / "f.yaml"
        path.write_bytes(data)
        seen = []
        for command in commands or (["check"],):
            args = [command[0], str(path), *command[1:]]
            result = _run(args)
            assert_answered_or_placed(result, args, (str(path),), "a regression case")
            assert result.exit_code == 2, result.output
            seen.append([line.replace(str(path), "f.yaml") for line in result.stderr.splitlines()])
        assert all(lines == seen[0] for lines in seen), seen
        return seen[0]

    def test_an_integer_beyond_64_bits(self, tmp_path):
        """A size of 2**64 crashed every command (TypeError at np.isfinite); it is refused at its place."""
        data = b"assembly: t\nobjects:\n  B: {shape: block, size: [18446744073709551616, 1, 1]}\n"
        assert self._refused(tmp_path, data, ["check"], ["dof", "B"], ["run"], ["show"], ["plot", "-o",
                             str(tmp_path / "p.svg")], ["export", "--format", "urdf"]) == [
            "error: f.yaml:3:28: expected the size of B[0] to be a length from 1e-9 to 1e9, got 18446744073709551616"]

    def test_a_move_of_1e308(self, tmp_path):
        """A move by 1e308 crashed kr run (OverflowError: the sweep's sample count was ceil(inf))."""
        data = (b"assembly: t\nobjects:\n  B: {shape: block, size: [1, 1, 1]}\n"
                b"tasks:\n  - move: {object: B, by: {xyz: [1e308, 0, 0]}}\n")
        assert self._refused(tmp_path, data, ["run"], ["check"]) == [
            "error: f.yaml:5:34: expected the motion ('by') xyz[0] to be a coordinate from -1e9 to 1e9, got 1e+308"]

    def test_a_body_1e_320_thick(self, tmp_path):
        """Any move of a body 1e-320 thick crashed kr run (a step of nothing); the size is refused."""
        data = (b"assembly: t\nobjects:\n  B: {shape: block, size: [1e-320, 1, 1]}\n"
                b"tasks:\n  - move: {object: B, by: {xyz: [1, 0, 0]}}\n")
        assert self._refused(tmp_path, data, ["run"]) == [
            "error: f.yaml:3:28: expected the size of B[0] to be a length from 1e-9 to 1e9, got 1e-320"]

    @pytest.mark.parametrize(("data", "line"), [
        (b"assembly: t\nobjects:\n  B: {shape: \xff}\n",
         "error: f.yaml:3:14: expected UTF-8 text, got byte 0xff (byte offset 34)"),
        (b"", "error: f.yaml:1:1: expected the assembly file to be a mapping, got nothing"),
        (b"# a comment\n\n# and another\n", "error: f.yaml:1:1: expected the assembly file to be a mapping, got nothing"),
        (b"\n  hello\n", "error: f.yaml:2:3: expected the assembly file to be a mapping, got the string 'hello'"),
        (b"- 1\n", "error: f.yaml:1:1: expected the assembly file to be a mapping, got a list of 1 items"),
    ], ids=["not-utf8", "empty", "comments-only", "scalar", "list"])
    def test_errors_that_had_no_place(self, tmp_path, data, line):
        """Bad bytes, no document, a document that is not a mapping: each error had only FILE; now FILE:LINE:COL."""
        assert self._refused(tmp_path, data, ["check"], ["dof", "B"]) == [line]

    def test_a_megabyte_string_is_cut(self, tmp_path):
        """A 1 MB string as a value gave a 1 MB error line; it is quoted by its start and its length."""
        data = b"assembly: t\nobjects:\n  B: " + b"x" * 1_000_000 + b"\n"
        assert self._refused(tmp_path, data) == [
            "error: f.yaml:3:6: expected object B to be a mapping, got the string '" + "x" * 60
            + "…' (1000000 characters)"]

    def test_a_typed_task_is_placed(self):
        """A task typed at the shell that is not a mapping was placed at '<task>' alone; now at <task>:1:1."""
        result = _run(["shell", str(EXAMPLES / "fig05.yaml")], "do hello\n")
        assert result.exit_code == 2
        assert result.stderr.splitlines() == [
            "error: <task>:1:1: expected a task: a mapping with one key among establish-against, insert, move, "
            "break, screw, got the string 'hello'"]
