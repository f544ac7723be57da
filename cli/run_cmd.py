"""``kr run``: the file's task-level program, run in a constraint-enforcing knowledge base."""

from __future__ import annotations

from pathlib import Path

import click
import yaml

from cli.app import answered_no, main
from cli.common import FILE_ARGUMENT, JSON_OPTION, RULES_OPTION, echo_json, open_kb
from kr.model.assembly_file import Task
from kr.model.writer import write_assembly
from kr.motion.drivers import Outcome, describe_motion, run_task

__all__ = ["run", "task_text", "echo_outcome"]


def task_text(task: Task) -> str:
    """A task as a short line: ``establish B2.bottom against B1.top``."""
    if task.op == "move":
        return f"move {task.object}"
    if task.op == "insert" and task.depth is not None:
        return f"insert {task.first} into {task.second} to depth {task.depth:g}"
    joiner = {"insert": "into", "establish-against": "against"}.get(task.op, "and")
    verb = "establish" if task.op == "establish-against" else task.op
    return f"{verb} {task.first} {joiner} {task.second}"


def echo_outcome(outcome: Outcome, task: Task, label: str) -> None:
    """Print what became of a task: done (with each motion) or refused (with the reason)."""
    mark = "done   " if outcome.status == "done" else "REFUSED"
    click.echo(f"[{label}] {mark} {task_text(task)}")
    for motion in outcome.motions:
        click.echo(f"          {', '.join(motion.bodies)}: {describe_motion(motion.matrix)}")
    if outcome.reason:
        click.echo(f"          {outcome.reason}")


def _program(outcomes: list[Outcome]) -> str:
    program = {"program": [
        {"task": o.index, "op": o.op, "motions": [m.to_json() for m in o.motions]}
        for o in outcomes if o.status == "done"
    ]}
    return yaml.safe_dump(program, sort_keys=False, default_flow_style=None)


@main.command(name="run")
@FILE_ARGUMENT
@RULES_OPTION
@click.option("--save", "save", type=click.Path(dir_okay=False), metavar="OUT.yaml",
              help="Write the resulting knowledge base as an assembly file.")
@click.option("--program", "program", type=click.Path(dir_okay=False), metavar="OUT.yaml",
              help="Write the manipulator-level program: each executed task's world motions.")
@click.option("--keep-going", is_flag=True, help="Go on after a refused task (it still changes nothing).")
@JSON_OPTION
def run(file: str, rules: str, save: str | None, program: str | None, keep_going: bool, as_json: bool) -> None:
    """Run FILE's tasks in order; exit 1 if one was refused.

    Each task is carried out completely or refused with the reason, changing nothing.
    """
    kb = open_kb(file, rules)
    outcomes: list[Outcome] = []
    for index, task in enumerate(kb.model.tasks):
        outcome = run_task(kb, task, index)
        outcomes.append(outcome)
        if not as_json:
            echo_outcome(outcome, task, str(index))
        if outcome.status == "refused" and not keep_going:
            break
    if save is not None:
        # The saved state has the tasks that were carried out done: keep only the others.
        done = {o.index for o in outcomes if o.status == "done"}
        write_assembly(kb.to_model(tuple(t for i, t in enumerate(kb.model.tasks) if i not in done)), save)
    if program is not None:
        Path(program).write_text(_program(outcomes))
    if as_json:
        echo_json({"tasks": [o.to_json() for o in outcomes],
                   "poses": {name: kb.pose(name).tolist() for name in kb.objects()}})
    elif not kb.model.tasks:
        click.echo(f"{file}: no tasks")
    if any(o.status == "refused" for o in outcomes):
        answered_no()
