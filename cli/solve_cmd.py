"""``kr solve``: poses from relations; the solved file written with the user's own text kept.

- :func:`solve` -- the command: load FILE leniently (its relations need not hold yet),
  place what has no pose, move what is off, and either report (text or ``--json``), write
  the solved file (``-o OUT.yaml``, ``-o -`` for stdout), or name the relations that
  cannot all hold (exit 1, nothing written).
- :func:`solved_text` -- the solved file's text: the original with only the changed poses
  replaced (:func:`kr.model.pose_patch.replace_poses`), or the whole model written afresh
  when the text cannot be patched safely.

The poses written are those the solver checked every relation in, in the very form the
file gives them (:func:`kr.solve.solver.solve` rounds them so and checks again), and the
patched text is read back to give exactly those poses, so a file ``kr solve`` writes
passes ``kr check``.
"""

from __future__ import annotations

from typing import Any

import click

from cli.app import answered_no
from cli.common import FILE_ARGUMENT, JSON_OPTION, echo_json
from kr.kb.build import collector_paused
from kr.model.files import write_text_atomically
from kr.model.loader import load_assembly
from kr.model.pose_patch import PosePatchError, replace_poses
from kr.model.writer import dump_assembly
from kr.solve.report import report_json, report_lines
from kr.solve.solver import Solution
from kr.solve.solver import solve as solve_model
from marked_yaml.reader import read_source

__all__ = ["solve", "solved_text"]


def solved_text(original: str, solution: Solution) -> str:
    """The solved file: ``original`` with the poses that changed replaced, else written afresh."""
    try:
        return replace_poses(original, solution.written)
    except PosePatchError:
        return dump_assembly(solution.model)


@click.command(name="solve")
@FILE_ARGUMENT
@click.option("-o", "--output", "output", type=click.Path(dir_okay=False, allow_dash=True), metavar="OUT.yaml",
              help="Write the solved file here ('-' for stdout): the file's own text, only the poses changed.")
@click.option("--explain", is_flag=True,
              help="For each body placed or moved: which relations are redundant, which take each freedom away.")
@JSON_OPTION
def solve(file: str, output: str | None, explain: bool, as_json: bool) -> None:
    """Place FILE's objects from their relations; exit 1 if some relations cannot all hold.

    Objects marked 'pose: solve' are placed, those marked 'rough: true' and any whose
    relations do not hold are moved as little as possible; stationary ones never move.
    """
    if output == "-" and as_json:
        raise click.UsageError("-o - and --json both print on stdout: give -o a file name, or drop --json")
    # The collector held off, as a load holds it: every pass over a big file makes millions
    # of objects, and each automatic full collection would scan all the earlier ones.
    with collector_paused():
        model = load_assembly(file, relations_must_hold=False)
        solution = solve_model(model)
        text = solved_text(read_source(file), solution) if solution.ok and output is not None else None
    written = None
    if text is not None and output is not None:
        if output == "-":
            click.echo(text, nl=False)
            return
        write_text_atomically(output, text)
        written = output
    if as_json:
        data = report_json(solution, file, written)
        if explain and solution.ok:
            data["explain"] = _explanations(solution, as_json=True)
        echo_json(data)
    else:
        for line in report_lines(solution, file):
            click.echo(line)
        if explain and solution.ok:
            for line in _explanations(solution, as_json=False):
                click.echo(line)
        if written is not None:
            click.echo(f"written: {written}")
        elif not solution.ok:
            click.echo("nothing written")
    if not solution.ok:
        answered_no()


def _explanations(solution: Solution, *, as_json: bool) -> list[Any]:
    """``--explain``: each placed or moved body's redundant relations and the relations holding each freedom."""
    from kr.kb.dof_explain import explain_freedoms
    from kr.kb.knowledge_base import KnowledgeBase

    kb = KnowledgeBase(solution.model)
    out: list[Any] = []
    for unit in dict.fromkeys((*solution.placed, *solution.moved)):
        explanation = explain_freedoms(kb, [unit])
        if as_json:
            out.append({"body": unit, **explanation.to_json()})
        else:
            out.append(f"{unit}:")
            out.extend(f"  {line}" for line in explanation.lines())
    return out
