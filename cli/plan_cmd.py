"""``kr plan``: the assembly sequence of a finished product, and the exploded file that ``kr run`` builds it from.

- :func:`plan` -- the command: load FILE (every relation holding), take it apart
  (:func:`kr.plan.planner.plan`), and print the steps in building order (text or
  ``--json``; ``--tree`` adds the assembly tree), write the plan as YAML (``-o``) and the
  parts laid apart with the steps as ``tasks:`` (``--exploded``), and with ``--check``
  carry that program out and say whether it rebuilds the product; or, when no part can
  leave what is left, say which are interlocked and by what (exit 1, nothing written; on
  stderr with ``-o -``, whose stdout holds the plan and nothing else).
"""

from __future__ import annotations

import click

from cli.app import answered_no
from cli.common import FILE_ARGUMENT, JSON_OPTION, echo_json, same_file
from kr.kb.build import collector_paused
from kr.kb.knowledge_base import unsolved_error
from kr.model.files import write_text_atomically
from kr.model.loader import load_assembly
from kr.model.writer import write_assembly, yaml_text
from kr.plan.check import rebuild_misses
from kr.plan.disassembly import Interlocked
from kr.plan.planner import Plan
from kr.plan.planner import plan as plan_model
from kr.plan.report import interlock_json, interlock_lines, plan_json, plan_lines

__all__ = ["plan"]


@click.command(name="plan")
@FILE_ARGUMENT
@click.option("-o", "--output", "output", type=click.Path(dir_okay=False, allow_dash=True), metavar="PLAN.yaml",
              help="Write the plan (its --json document) here as YAML ('-' for stdout, instead of the report).")
@click.option("--exploded", "exploded", type=click.Path(dir_okay=False), metavar="OUT.yaml",
              help="Write the parts laid apart, with the steps as tasks: 'kr run OUT.yaml' builds the product.")
@click.option("--tree", is_flag=True, help="Also print the assembly tree: what can be built apart and joined.")
@click.option("--check", is_flag=True,
              help="Carry out the exploded program with the drivers and say whether it rebuilds FILE exactly.")
@JSON_OPTION
def plan(file: str, output: str | None, exploded: str | None, tree: bool, check: bool, as_json: bool) -> None:
    """Plan how to build FILE's product, which it gives assembled; exit 1 if parts are interlocked.

    The parts are taken away one at a time (a part, or a subassembly, along a way its
    relations leave open and nothing stands in), and the steps are that in reverse.
    """
    if output == "-" and as_json:
        raise click.UsageError("-o - and --json both print on stdout: give -o a file name, or drop --json")
    if output not in (None, "-") and exploded is not None and same_file(output, exploded):
        raise click.UsageError(f"-o {output} and --exploded {exploded} name the same file: give each its own")
    with collector_paused():
        model = load_assembly(file)
        if model.unsolved:
            raise unsolved_error(model)
        try:
            found = plan_model(model)
        except Interlocked as err:
            if as_json:
                echo_json(interlock_json(err, file))
            else:
                # With -o -, stdout is the plan's alone: without one, it stays empty.
                to_stderr = output == "-"
                for line in interlock_lines(err, file):
                    click.echo(line, err=to_stderr)
                click.echo("nothing written", err=to_stderr)
            answered_no()
        misses = rebuild_misses(model, found.exploded()) if check else None
        if exploded is not None:
            write_assembly(found.exploded(), exploded)
    data = plan_json(found, file, exploded)
    if misses is not None:
        data["checked"] = not misses
        data["check_misses"] = misses
    if output == "-":
        click.echo(yaml_text(data), nl=False)  # the plan alone on stdout, as kr solve -o - prints its file
    else:
        if output is not None:
            write_text_atomically(output, yaml_text(data))
        if as_json:
            echo_json(data)
        else:
            _report(found, file, tree, misses, output, exploded)
    if misses:
        answered_no()


def _report(found: Plan, file: str, tree: bool, misses: list[str] | None, output: str | None,
            exploded: str | None) -> None:
    """The text report: the plan, the check's answer, the files written."""
    for line in plan_lines(found, file, tree=tree):
        click.echo(line)
    if misses is not None:
        click.echo("checked: kr run on the exploded file rebuilds every pose and relation" if not misses else
                   "check FAILED: the exploded program does not rebuild the product (a bug in kr plan):")
        for miss in misses:
            click.echo(f"  {miss}")
    for what, path in (("plan", output), ("exploded", exploded)):
        if path is not None:
            click.echo(f"written: {path} ({what})")
