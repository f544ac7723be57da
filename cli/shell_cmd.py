"""``kr shell``: an interactive session over one knowledge base (the paper's on-line, task-level debugging).

- :class:`Session` -- a :class:`cmd.Cmd` whose commands ask and change one loaded
  knowledge base: ``load``, ``show``, ``query``, ``find``, ``dof``, ``groups``, ``tree``,
  ``do``, ``run``, ``tasks``, ``save``, ``help``, ``quit``. State persists between
  commands: a done task changes the knowledge base, a refused one changes nothing and
  says why. A bad command prints ``error: ...`` and the session goes on.
- :func:`typed_task` -- the task of a ``do`` line, read by :func:`kr.model.loader.parse_task`
  against the knowledge base's names, exactly as a task in a file is.
- :class:`ShellError` -- a command line the session cannot understand.

The commands call the same knowledge-base functions, and the same formatting helpers,
as ``kr show``, ``kr dof``, ``kr run`` and the rest; only the file is loaded once.
"""

from __future__ import annotations

import cmd
import re
import shlex
import sys
from typing import Any

import click

from cli.app import ANSWERED_NO, BAD_INPUT, INPUT_ERRORS, BadInput
from cli.common import RULES_OPTION, open_kb, show_value
from cli.dof_cmds import DEFAULT_TREE_DEPTH, echo_dof, echo_groups
from cli.kb_cmds import check_frame, echo_frame, echo_frames, find_frames
from cli.run_cmd import echo_outcome
from kr.errors import LoadError, Problem
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_task
from kr.model.tasks import Task
from kr.model.writer import write_assembly
from kr.motion.drivers import Outcome, run_task
from kr.search.contact_tree import render_tree

__all__ = ["shell", "Session", "ShellError", "typed_task", "TASK_PLACE"]

#: How a task typed at the prompt is named in messages about it: ``<task>:1:COL``.
TASK_PLACE = "<task>"
_ITEM = "- "


class ShellError(Exception):
    """Raised for a command line the session cannot understand (its message is one line)."""


# ---------------------------------------------------------------------- a typed task


def typed_task(kb: KnowledgeBase, text: str) -> Task:
    """The one task of a ``do`` line: ``move: {object: B2, by: {xyz: [5, 0, 0]}}`` (a leading ``- `` allowed).

    Raises
    ------
    ShellError
        For an empty line.
    LoadError
        Every problem found, placed ``<task>:1:COL``.
    """
    text = text.strip()
    if text.startswith(_ITEM):
        text = text[len(_ITEM):].lstrip()
    if not text:
        raise ShellError("expected a task, e.g. 'do move: {object: B2, by: {xyz: [5, 0, 0]}}'")
    try:
        return parse_task(text, kb.model, TASK_PLACE)
    except LoadError as err:
        raise LoadError([_on_the_line(p, len(text)) for p in err.problems]) from err


def _on_the_line(problem: Problem, width: int) -> Problem:
    """A problem the YAML parser placed past the end of the typed line, placed at its end instead."""
    m = re.match(rf"{re.escape(TASK_PLACE)}:(\d+):\d+: (.*)", problem.message, flags=re.S)
    if problem.mark is None and m and int(m[1]) > 1:
        return Problem(f"{TASK_PLACE}:1:{width + 1}", m[2])
    return problem


# ---------------------------------------------------------------------- the session


def _options(words: list[str], flags: tuple[str, ...] = (), valued: tuple[str, ...] = (),
             repeated: tuple[str, ...] = ()) -> tuple[list[str], dict[str, Any]]:
    """Positional words and options (``--flag``, ``--name VALUE``, ``--name=VALUE``) of one command."""
    positional: list[str] = []
    options: dict[str, Any] = {name: [] for name in repeated}
    known = ", ".join((*flags, *valued, *repeated)) or "none"
    i = 0
    while i < len(words):
        word = words[i]
        i += 1
        if not word.startswith("--"):
            positional.append(word)
            continue
        name, eq, value = word.partition("=")
        if name in flags:
            if eq:
                raise ShellError(f"option {name} takes no value, got {value!r}")
            options[name] = True
            continue
        if name not in valued and name not in repeated:
            raise ShellError(f"unknown option {name!r} (options here: {known})")
        if not eq:
            if i == len(words):
                raise ShellError(f"option {name} needs a value")
            value, i = words[i], i + 1
        if name in repeated:
            options[name].append(value)
        else:
            options[name] = value
    return positional, options


class Session(cmd.Cmd):
    """One knowledge base, asked and changed command by command.

    ``interactive`` sessions prompt and greet; otherwise commands are read from standard
    input one a line, with nothing echoed but their answers. ``status`` is what the
    session ends with: 2 if a command was bad input, else 1 if a task was refused, else 0.
    """

    def __init__(self, kb: KnowledgeBase | None = None, interactive: bool = True) -> None:
        super().__init__()
        self.kb = kb
        self.next_task = 0  # the first of the file's tasks not yet done
        self.typed = 0  # tasks typed with 'do' so far: they are numbered apart from the file's
        self.status = 0
        self.interactive = interactive
        self.use_rawinput = interactive
        self.prompt = "kr> " if interactive else ""
        if interactive:
            loaded = f"{kb.model.file} loaded ({kb.model.name!r}). " if kb is not None else ""
            self.intro = f"kr shell: {loaded}'help' lists the commands, 'quit' ends."

    # -------------------------------------------------------------- plumbing
    def onecmd(self, line: str) -> bool:
        """Run one command; any error is printed as ``error:`` lines and the session goes on."""
        try:
            return bool(super().onecmd(line))
        except ShellError as err:
            self._errors([str(err)])
        except click.ClickException as err:
            self._errors([err.format_message()])
        except INPUT_ERRORS as err:
            self._errors(BadInput(err).lines)
        except Exception as err:  # a bug must not end the user's session either
            self._errors([f"internal error: {type(err).__name__}: {err}"])
        return False

    def _errors(self, lines: list[str]) -> None:
        self.status = BAD_INPUT
        for line in lines:
            click.echo(f"error: {line}", err=True)

    def completedefault(self, text: str, line: str, begidx: int, endidx: int) -> list[str]:
        """Tab completes frame names (bodies, features, relations) after any command."""
        return [] if self.kb is None else [n for n in self.kb.net if n.startswith(text)]

    def emptyline(self) -> bool:
        return False  # not cmd's default of repeating the last command: that could redo a move

    def default(self, line: str) -> None:
        if line.lstrip().startswith("#"):
            return  # a comment, for scripts
        raise ShellError(f"unknown command {line.split()[0]!r} ('help' lists the commands)")

    def _kb(self) -> KnowledgeBase:
        if self.kb is None:
            raise ShellError("no knowledge base loaded (load FILE)")
        return self.kb

    @staticmethod
    def _words(arg: str) -> list[str]:
        try:
            return shlex.split(arg)
        except ValueError as err:
            raise ShellError(f"cannot split the command line: {err}") from err

    @staticmethod
    def _count(words: list[str], command: str, low: int, high: int | None, usage: str) -> None:
        if len(words) < low or (high is not None and len(words) > high):
            raise ShellError(f"usage: {command} {usage}")

    # -------------------------------------------------------------- loading and saving
    def do_load(self, arg: str) -> None:
        """load FILE [--rules NAME|PATH] -- read an assembly file; it replaces the session's knowledge base."""
        words, options = _options(self._words(arg), valued=("--rules",))
        self._count(words, "load", 1, 1, "FILE [--rules NAME|PATH]")
        self.kb = open_kb(words[0], options.get("--rules", "default"))
        self.next_task = self.typed = 0
        counts = (_count_of(len(self.kb.objects()), "object"), _count_of(len(self.kb.relations()), "relation"),
                  _count_of(len(self.kb.model.tasks), "task"))
        click.echo(f"{words[0]}: assembly {self.kb.model.name!r}, {', '.join(counts)}")

    def do_save(self, arg: str) -> None:
        """save OUT.yaml -- write the knowledge base as an assembly file (with the file's tasks not yet run)."""
        words = self._words(arg)
        self._count(words, "save", 1, 1, "OUT.yaml")
        kb = self._kb()
        write_assembly(kb.to_model(kb.model.tasks[self.next_task:]), words[0])
        click.echo(f"saved {words[0]}")

    # -------------------------------------------------------------- frames
    def do_show(self, arg: str) -> None:
        """show [FRAME] -- every frame with its kind; or one frame's slots: value, where it comes from, demons."""
        words = self._words(arg)
        self._count(words, "show", 0, 1, "[FRAME]")
        kb = self._kb()
        if not words:
            echo_frames(kb)
            return
        check_frame(kb, words[0])
        echo_frame(kb, words[0])

    def do_query(self, arg: str) -> None:
        """query FRAME SLOT -- one slot's values, running if-needed demons (query B2 dof, say)."""
        words = self._words(arg)
        self._count(words, "query", 2, 2, "FRAME SLOT")
        kb = self._kb()
        check_frame(kb, words[0])
        for value in kb.net.get(words[0], words[1]):
            click.echo(show_value(value))

    def do_find(self, arg: str) -> None:
        """find [--ako KIND] [--where SLOT=VALUE ...] [--generic] -- the frames that match every condition."""
        words, options = _options(self._words(arg), flags=("--generic",), valued=("--ako",), repeated=("--where",))
        self._count(words, "find", 0, 0, "[--ako KIND] [--where SLOT=VALUE ...] [--generic]")
        for name in find_frames(self._kb(), options.get("--ako"), options["--where"], bool(options.get("--generic"))):
            click.echo(name)

    # -------------------------------------------------------------- what bodies can do
    def do_dof(self, arg: str) -> None:
        """dof BODY [BODY ...] [--rules NAME|PATH] [--explain] -- the simplified constraint of
        bodies moving together."""
        words, options = _options(self._words(arg), flags=("--explain",), valued=("--rules",))
        self._count(words, "dof", 1, None, "BODY [BODY ...] [--rules NAME|PATH] [--explain]")
        kb = self._kb()
        echo_dof(kb, kb.dof(tuple(words), options.get("--rules")), bool(options.get("--explain")))

    def do_groups(self, arg: str) -> None:
        """groups BODY -- the attached group of BODY and the cooperative search order."""
        words = self._words(arg)
        self._count(words, "groups", 1, 1, "BODY")
        kb = self._kb()
        body = words[0]
        echo_groups(body, sorted(kb.moving_with(body)), [list(b) for b in kb.cooperative_order(body)])

    def do_tree(self, arg: str) -> None:
        """tree BODY [--depth N] -- the contact graph from BODY expanded to a tree."""
        words, options = _options(self._words(arg), valued=("--depth",))
        self._count(words, "tree", 1, 1, "BODY [--depth N]")
        depth_text = options.get("--depth", str(DEFAULT_TREE_DEPTH))
        if not depth_text.isdigit():
            raise ShellError(f"--depth: expected a whole number of at least 0, got {depth_text!r}")
        click.echo(render_tree(self._kb().contact_tree(words[0], int(depth_text))), nl=False)

    # -------------------------------------------------------------- tasks
    def _carry_out(self, task: Task, index: int, label: str) -> Outcome:
        kb = self._kb()
        outcome = run_task(kb, task, index)
        echo_outcome(outcome, task, label, kb.model.tolerance)
        if outcome.status == "refused" and self.status == 0:
            self.status = ANSWERED_NO
        return outcome

    def do_do(self, arg: str) -> None:
        """do TASK -- carry out one task written as in a file: do move: {object: B2, by: {xyz: [5, 0, 0]}}

        Also: do establish-against: [B2.bottom, B1.top]; do insert: [S1.shaft, B3.H1];
        do break: [B2.bottom, B1.top]. A refused task changes nothing and says why.
        Typed tasks are numbered [do 0], [do 1], ... apart from the file's tasks.
        """
        task = typed_task(self._kb(), arg)
        self._carry_out(task, self.typed, f"do {self.typed}")
        self.typed += 1

    def do_run(self, arg: str) -> None:
        """run -- the file's tasks not yet done, in order, stopping at the first refused (run again to retry it)."""
        self._count(self._words(arg), "run", 0, 0, "")
        kb = self._kb()
        tasks = kb.model.tasks
        if self.next_task >= len(tasks):
            click.echo(f"{kb.model.file}: no tasks left" if tasks else f"{kb.model.file}: no tasks")
            return
        while self.next_task < len(tasks):
            if self._carry_out(tasks[self.next_task], self.next_task, str(self.next_task)).status != "done":
                return
            self.next_task += 1

    def do_tasks(self, arg: str) -> None:
        """tasks -- the file's tasks, those done marked so, the next one marked '>'."""
        self._count(self._words(arg), "tasks", 0, 0, "")
        kb = self._kb()
        if not kb.model.tasks:
            click.echo(f"{kb.model.file}: no tasks")
        for i, task in enumerate(kb.model.tasks):
            mark = "done" if i < self.next_task else (">" if i == self.next_task else "")
            click.echo(f"{mark:>4} [{i}] {task}")

    # -------------------------------------------------------------- ending
    def do_quit(self, arg: str) -> bool:
        """quit -- end the session (so does end of input)."""
        return True

    do_exit = do_quit

    def do_EOF(self, arg: str) -> bool:
        if self.interactive:
            click.echo("")
        return True

    def help_EOF(self) -> None:
        click.echo("end of input (Ctrl-D) ends the session")


@click.command()
@click.argument("file", type=click.Path(dir_okay=False), required=False)
@RULES_OPTION
def shell(file: str | None, rules: str) -> None:
    """An interactive session over FILE's knowledge base ('help' inside lists the commands).

    Commands: load, show, query, find, dof, groups, tree, do TASK, run, tasks, save, quit.
    Done tasks change the knowledge base for the commands that follow. When standard
    input is not a terminal, commands are read from it one a line, without prompts.
    Exit status: 2 if a command was bad input, else 1 if a task was refused, else 0.
    """
    kb = open_kb(file, rules) if file is not None else None
    stdin = sys.stdin
    session = Session(kb, interactive=stdin.isatty())
    session.stdin = stdin
    session.stdout = sys.stdout
    while True:
        try:
            session.cmdloop()
            break
        except KeyboardInterrupt:
            click.echo("^C")
            session.intro = None
    if session.status:
        raise click.exceptions.Exit(session.status)


def _count_of(n: int, noun: str) -> str:
    """``1 task``, ``2 tasks``."""
    return f"{n} {noun}{'' if n == 1 else 's'}"
