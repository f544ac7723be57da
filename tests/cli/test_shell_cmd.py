"""``kr shell`` fed through click's runner: state kept across commands, errors that do not end it."""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

import cli.shell_cmd  # noqa: F401  (adds the command to the group)
from cli.app import main
from cli.shell_cmd import TASK_PLACE, Session, ShellError, typed_task
from kr.errors import LoadError
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.tasks import EstablishAgainst, Move
from kr.motion.drivers import run_task
from tests.cli.conftest import TASKS
from tests.conftest import EXAMPLES

FIG05 = str(EXAMPLES / "fig05.yaml")


def session(*lines: str, file: str | None = FIG05):
    args = ["shell"] + ([file] if file is not None else [])
    return CliRunner().invoke(main, args, input="\n".join(lines) + "\n")


def pose_line(translation: tuple[float, float, float]) -> str:
    x, y, z = (f"{t:g}" for t in translation)
    return f"((1, 0, 0, {x}), (0, 1, 0, {y}), (0, 0, 1, {z}), (0, 0, 0, 1))"


class TestFullSession:
    """Paper Fig. 5 on line: ask, move, be refused, save and reload."""

    def test_dof_move_refusal_save_reload(self, tmp_path):
        out = tmp_path / "after.yaml"
        result = session(
            "dof B2",
            "do move: {object: B2, by: {xyz: [0, 5, 0]}}",
            "query B2 pose",
            "do establish-against: [B2.top, B1.bottom]",
            "query B1 pose",
            f"save {out}",
            f"load {out}",
            "query B2 pose",
            "dof B2",
            "quit",
        )
        assert result.exit_code == 1, result.output  # a task was refused: the answer was "no"
        assert result.stderr == ""
        lines = result.stdout.splitlines()
        assert lines[0].startswith("B2: TL cv=(0, 1, 0)")
        assert lines[1] == "[do 0] done    move B2" and lines[2].strip() == "B2: translate (0, 5, 0)"
        assert lines[3] == pose_line((0, 5, 10))
        assert lines[4] == "[do 1] REFUSED establish B2.top against B1.bottom"
        assert "no progress" in lines[5]
        assert lines[6] == pose_line((-15, 0, 25))  # the refused move changed nothing
        assert lines[7] == f"saved {out}"
        assert lines[8] == f"{out}: assembly 'fig05', 3 objects, 2 relations, 0 tasks"
        assert lines[9] == pose_line((0, 5, 10))  # the saved state loads back
        assert lines[10].startswith("B2: TL cv=(0, 1, 0)")
        assert len(lines) == 11
        saved = KnowledgeBase.load(out)
        assert np.allclose(saved.pose("B2")[:3, 3], [0, 5, 10])

    def test_a_done_task_changes_what_follows(self):
        """After B1 is moved away from B2 by breaking their contact, B2's freedom grows."""
        result = session("dof B2", "do break: [B1.right, B2.left]", "dof B2")
        assert result.exit_code == 0, result.output
        lines = result.stdout.splitlines()
        assert lines[0].startswith("B2: TL") and lines[1] == "[do 0] done    break B1.right and B2.left"
        assert lines[2].startswith("B2: TPR cv=(0, 0, 1)")

    def test_no_prompt_noise(self):
        """From a pipe: no prompt, no greeting, nothing but the answers."""
        result = session("query B3 pose")
        assert result.exit_code == 0
        assert result.output == pose_line((0, 0, -5)) + "\n"


class TestSameAnswersAsTheCommands:
    """The session's answers are those of the one-shot commands on the same file."""

    @pytest.mark.parametrize("command", [
        ["show"], ["show", "B2"], ["show", "against"], ["query", "B2", "dof"],
        ["find", "--ako", "against"], ["find", "--where", "of=B2"], ["find", "--ako", "face", "--generic"],
        ["dof", "B2", "--explain"], ["dof", "B1", "B2"], ["groups", "B2"], ["tree", "B2"], ["tree", "B2", "--depth", "1"],
    ], ids=lambda c: " ".join(c))
    def test_same_output(self, command):
        one_shot = CliRunner().invoke(main, [command[0], FIG05, *command[1:]])
        assert one_shot.exit_code == 0, one_shot.output
        result = session(" ".join(command))
        assert result.exit_code == 0, result.output
        assert result.stdout == one_shot.stdout

    def test_paper_rules(self):
        file = str(EXAMPLES / "fig05-b4.yaml")
        one_shot = CliRunner().invoke(main, ["dof", file, "B2", "--rules", "paper"])
        assert session("dof B2 --rules paper", file=file).stdout == one_shot.stdout
        assert "UNRESOLVED" in one_shot.stdout


class TestErrors:
    """Errors print 'error: ...' on stderr and the session goes on; the status says so at the end."""

    @pytest.mark.parametrize("line, message", [
        ("do move: {object: B9, by: {xyz: [5, 0, 0]}}", f"error: {TASK_PLACE}:1:16: unknown object 'B9'"),
        ("do move: {object: B2, by: {xyz: [5, 0, 0]}", f"error: {TASK_PLACE}:1:40: invalid YAML"),
        ("do jump: [B2]", f"error: {TASK_PLACE}:1:1: expected a task: a mapping with one key among"),
        ("do insert: [B2.top, B1.bottom]", "expected the shaft to be a shaft, got B2.top (a face)"),
        ("do", "error: expected a task"),
        ("do break: [B2.top, B2.bottom]", "which joins two different objects"),
        ("bogus B2", "error: unknown command 'bogus'"),
        ("dof", "error: usage: dof BODY"),
        ("dof B9", "unknown object 'B9' (objects: B3, B2, B1)"),
        ("dof B2 --fast", "error: unknown option '--fast' (options here: --explain, --rules)"),
        ("dof B2 --rules", "error: option --rules needs a value"),
        ("dof B2 --explain=yes", "error: option --explain takes no value, got 'yes'"),
        ("dof B2 --rules nosuch", "error: "),
        ("show NOFRAME", "no frame 'NOFRAME'"),
        ("query B2", "error: usage: query FRAME SLOT"),
        ("find --where ako", "expected SLOT=VALUE, got 'ako'"),
        ("tree B2 --depth x", "error: --depth: expected a whole number"),
        ('show "B2', "error: cannot split the command line"),
        ("load /no/such/file.yaml", "error: /no/such/file.yaml: No such file or directory"),
        ("save /no/such/dir/out.yaml", "error: /no/such/dir/out.yaml"),
    ], ids=lambda v: v if isinstance(v, str) and len(v) < 40 else None)
    def test_error_then_go_on(self, line, message):
        result = session(line, "query B3 pose")
        assert result.exit_code == 2
        assert message in result.stderr and result.stderr.startswith("error: ")
        assert "Traceback" not in result.output
        assert result.stdout.endswith(pose_line((0, 0, -5)) + "\n")  # the next command still ran

    def test_errors_change_nothing(self):
        result = session("do move: {object: B2, by: {xyz: [0, 5]}}", "query B2 pose")
        assert result.exit_code == 2 and "expected" in result.stderr
        assert result.stdout == pose_line((0, 0, 10)) + "\n"

    def test_no_file_yet(self):
        result = session("dof B2", f"load {FIG05}", "dof B2", file=None)
        assert result.stderr == "error: no knowledge base loaded (load FILE)\n"
        assert result.stdout.splitlines()[-1].startswith("B2: TL cv=(0, 1, 0)")

    def test_bad_file_argument(self):
        """The FILE given on the command line is bad input for the command itself (exit 2, no session)."""
        result = CliRunner().invoke(main, ["shell", "/no/such.yaml"], input="dof B2\n")
        assert result.exit_code == 2 and result.output == "error: /no/such.yaml: No such file or directory\n"

    def test_comments_and_blank_lines(self):
        """A blank line does not repeat the last command (that could redo a move); '#' lines are comments."""
        result = session("do move: {object: B2, by: {xyz: [0, 5, 0]}}", "", "# a comment", "query B2 pose")
        assert result.exit_code == 0, result.output
        assert result.stdout.splitlines()[-1] == pose_line((0, 5, 10))




class TestRun:
    """run: the file's tasks not yet done, stopping at a refusal, which can be retried."""

    def test_run_stops_and_resumes(self, tmp_path):
        file = tmp_path / "tasks.yaml"
        file.write_text(TASKS)
        out = tmp_path / "rest.yaml"
        result = session("run", "tasks", "run", f"save {out}", "do move: {object: B1, by: {xyz: [1, 0, 0]}}",
                         file=str(file))
        assert result.exit_code == 1, result.output
        lines = result.stdout.splitlines()
        assert lines[0] == "[0] done    establish B2.bottom against B1.top"
        refused = lines.index("[1] REFUSED move B1")
        assert "blocked by against:B1.bottom:FLOOR.top" in lines[refused + 1]
        assert lines[refused + 2:refused + 5] == ["done [0] establish B2.bottom against B1.top",
                                                  "   > [1] move B1", "     [2] move B1"]
        assert lines[refused + 5] == "[1] REFUSED move B1"  # run again: the same task, retried
        saved = yaml.safe_load(out.read_text())
        assert [list(t) for t in saved["tasks"]] == [["move"], ["move"]]  # the tasks not yet done
        assert KnowledgeBase.load(out).relations()[-1] == "against:B2.bottom:B1.top"
        assert lines[-2] == "[do 0] done    move B1"  # typed tasks are numbered apart from the file's

    def test_run_all(self):
        result = session("run", "run", "tasks", file=str(EXAMPLES / "hinge.yaml"))
        assert result.exit_code == 0, result.output
        lines = result.stdout.splitlines()
        assert lines[0] == "[0] done    move LEAF2"
        assert lines[-2] == f"{EXAMPLES / 'hinge.yaml'}: no tasks left"
        assert lines[-1] == "done [0] move LEAF2"

    def test_no_tasks(self):
        result = session("run", "tasks")
        assert result.stdout == f"{FIG05}: no tasks\n{FIG05}: no tasks\n"


class TestTypedTask:
    """A typed task is read by the assembly loader against the knowledge base's names, exactly as in a file."""

    def test_forms(self):
        kb = KnowledgeBase.load(FIG05)
        move = typed_task(kb, "move: {object: B2, by: {xyz: [5, 0, 0]}}")
        assert isinstance(move, Move) and move.object == "B2" and np.allclose(move.by[:3, 3], [5, 0, 0])
        assert typed_task(kb, "- establish-against: [B2.bottom, B3.top]") == EstablishAgainst("B2.bottom", "B3.top")
        turn = typed_task(kb, "move: {object: B2, by: {rotate: {axis: [0, 0, 1], angle: 90, about: [0, 0, 10]}}}")
        assert np.allclose(turn.by[:3, :3], [[0, -1, 0], [1, 0, 0], [0, 0, 1]])

    def test_problems_placed_in_the_task(self):
        kb = KnowledgeBase.load(FIG05)
        with pytest.raises(LoadError) as info:
            typed_task(kb, "move: {object: B2, by: {xyz: [5, 0, 0]}, extra: 1}")
        assert [str(p) for p in info.value.problems] == [
            f"{TASK_PLACE}:1:42: unknown key 'extra' in move (allowed: object, with, by, to)"]
        with pytest.raises(ShellError, match="expected a task"):
            typed_task(kb, "   ")

    def test_a_syntax_error_at_the_end_is_placed_on_the_line(self):
        """The YAML parser places an unclosed bracket past the line; it is reported just after its end."""
        with pytest.raises(LoadError, match=rf"^{TASK_PLACE}:1:15: invalid YAML"):
            typed_task(KnowledgeBase.load(FIG05), "- break: [B1, B2")

    def test_a_break_names_what_exists(self):
        """A break of a relation already broken parses (the names exist) and is refused when run; bad names do not."""
        kb = KnowledgeBase.load(FIG05)
        s = Session(kb, interactive=False)
        s.onecmd("do break: [B1.right, B2.left]")
        assert kb.relations() == ("against:B2.bottom:B3.top",)
        task = typed_task(kb, "break: [B1.right, B2.left]")
        assert run_task(kb, task).reason == "break B1.right, B2.left: no such relation"
        with pytest.raises(LoadError, match="unknown"):
            typed_task(kb, "break: [B1.right, B2.nope]")


class TestInteractive:
    """At a terminal the session prompts and greets."""

    def test_prompt_and_intro(self):
        s = Session(KnowledgeBase.load(FIG05), interactive=True)
        assert s.prompt == "kr> " and s.use_rawinput
        assert "fig05" in s.intro and "'help'" in s.intro

    def test_help_lists_the_commands(self):
        result = session("help", "help do")
        assert result.exit_code == 0
        for name in ("load", "show", "query", "find", "dof", "groups", "tree", "do", "run", "save", "quit"):
            assert f" {name} " in f" {result.stdout.replace(chr(10), ' ')} "
        assert "do TASK -- carry out one task written as in a file" in result.stdout

    def test_completion_of_frame_names(self):
        s = Session(KnowledgeBase.load(FIG05), interactive=True)
        assert s.completedefault("B2.b", "dof B2.b", 4, 8) == ["B2.back", "B2.bottom"]
        assert Session(None, interactive=True).completedefault("B", "dof B", 4, 5) == []


def test_load_counts_in_words():
    """load says '1 task', not '1 tasks'."""
    result = session(f"load {EXAMPLES / 'hinge.yaml'}", file=None)
    assert result.exit_code == 0, result.output
    assert "5 objects, 4 relations, 1 task\n" in result.output
