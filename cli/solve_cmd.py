"""``kr solve``: poses from relations; the solved file written with the user's own text kept.

- :func:`solve` -- the command: load FILE leniently (its relations need not hold yet),
  place what has no pose, move what is off, and either report (text or ``--json``), write
  the solved file (``-o OUT.yaml``, ``-o -`` for stdout), or name the relations that
  cannot all hold (exit 1, nothing written).
- :func:`solved_text` -- the solved file's text: the original with only the changed poses
  replaced (:func:`kr.model.pose_patch.replace_poses`), or the whole model written afresh
  when the text cannot be patched safely.

Whatever is written is read back with the strict loader before it is written, so a file
``kr solve`` writes always passes ``kr check``.
"""

from __future__ import annotations

from typing import Any

import click

from cli.app import answered_no
from cli.common import FILE_ARGUMENT, JSON_OPTION, echo_json
from kr.errors import LoadError, Problem
from kr.model.assembly import AssemblyModel
from kr.model.files import write_text_atomically
from kr.model.loader import load_assembly, parse_assembly
from kr.model.pose_patch import PosePatchError, replace_poses
from kr.model.writer import dump_assembly, pose_to_yaml
from kr.solve.report import report_json, report_lines
from kr.solve.solver import Solution
from kr.solve.solver import solve as solve_model
from marked_yaml.reader import read_source

__all__ = ["solve", "solved_text"]


def solved_text(original: str, solution: Solution) -> str:
    """The solved file: ``original`` with the poses that changed replaced, else written afresh."""
    model, before = solution.model, solution.units
    changed = {o for u in solution.rewritten for o in before.units[u].objects}
    poses = {name: pose_to_yaml(model.objects[name].body2parent, model.tolerance)
             for name in model.objects if name in changed and _own_pose_changed(model, name, solution)}
    try:
        return replace_poses(original, poses)
    except PosePatchError:
        return dump_assembly(model)


def _own_pose_changed(model: AssemblyModel, name: str, solution: Solution) -> bool:
    """Does ``name`` need its ``pose:`` written (not a part carried by its rigid assembly)?"""
    parent = model.objects[name].parent
    return parent is None or solution.units.unit_of.get(parent) != solution.units.unit_of.get(name)


def _checked(text: str, out: str) -> str:
    """``text`` if it loads strictly with every relation holding; else a LoadError naming why."""
    try:
        parse_assembly(text, out)
    except LoadError as err:  # a rounding of the poses written broke a relation: never write that
        raise LoadError([Problem(None, f"{out}: not written: the solved file would not load: {err}")]) from err
    return text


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
    model = load_assembly(file, relations_must_hold=False)
    solution = solve_model(model)
    written = None
    if solution.ok and output is not None:
        text = _checked(solved_text(read_source(file), solution), output if output != "-" else "<stdout>")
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
