"""``kr run``: the file's task-level program, run in a constraint-enforcing knowledge base.

- :func:`run` -- the command: each task done or refused in order, ``--save`` the state
  (with the tasks not carried out), ``--program`` the manipulator-level motions, ``--json``.
- :func:`echo_outcome` -- what became of one task, as ``kr run`` and ``kr shell`` print it.

Motions are printed and recorded as they were made: a written rotation with its signed
angle about the written axis, a screw (or a nut seated along its thread) with its turns
about the moving feature's axis and its advance, every turn (``turns`` in ``--program``
and ``--json``), not reduced to half a turn.

Numbers are printed and written without rounding noise (:mod:`kr.geometry.formatting`).
"""

from __future__ import annotations

import click
import yaml

from cli.app import answered_no
from cli.common import FILE_ARGUMENT, JSON_OPTION, RULES_OPTION, echo_json, open_kb
from kr.geometry.formatting import rounded
from kr.geometry.tolerance import Tolerance
from kr.model.files import write_text_atomically
from kr.model.tasks import Task
from kr.model.writer import write_assembly
from kr.motion.drivers import Outcome, run_task

__all__ = ["run", "echo_outcome"]


def echo_outcome(outcome: Outcome, task: Task, label: str, tol: Tolerance) -> None:
    """Print what became of a task: done (with each motion as made, to ``tol``) or refused (with the reason)."""
    mark = "done   " if outcome.status == "done" else "REFUSED"
    click.echo(f"[{label}] {mark} {task}")
    for motion in outcome.motions:
        click.echo(f"          {', '.join(motion.bodies)}: {motion.describe(tol)}")
    if outcome.reason:
        click.echo(f"          {outcome.reason}")


def _program(outcomes: list[Outcome]) -> str:
    program = {"program": [
        {"task": o.index, "op": o.op, "motions": [m.to_json() for m in o.motions]}
        for o in outcomes if o.status == "done"
    ]}
    return yaml.safe_dump(program, sort_keys=False, default_flow_style=None)


@click.command(name="run")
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
    tol = kb.model.tolerance
    outcomes: list[Outcome] = []
    for index, task in enumerate(kb.model.tasks):
        outcome = run_task(kb, task, index)
        outcomes.append(outcome)
        if not as_json:
            echo_outcome(outcome, task, str(index), tol)
        if outcome.status == "refused" and not keep_going:
            break
    if save is not None:
        # The saved state has the tasks that were carried out done: keep only the others.
        done = {o.index for o in outcomes if o.status == "done"}
        write_assembly(kb.to_model(tuple(t for i, t in enumerate(kb.model.tasks) if i not in done)), save)
    if program is not None:
        write_text_atomically(program, _program(outcomes))
    if as_json:
        echo_json({"tasks": [o.to_json() for o in outcomes],
                   "poses": {name: [[rounded(x) for x in row] for row in kb.pose(name).tolist()]
                             for name in kb.objects()}})
    elif not kb.model.tasks:
        click.echo(f"{file}: no tasks")
    if any(o.status == "refused" for o in outcomes):
        answered_no()
