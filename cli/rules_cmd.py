"""The rule sets: ``kr rules list``, ``kr rules show NAME|PATH``, ``kr rules check NAME|PATH``.

Parses, calls :mod:`rules` and :mod:`kr.dof.simplify`, prints; a bad name or a broken rule
file reaches the group's one error handler (exit status 2, ``error: FILE:LINE:COL: ...``).
"""

from __future__ import annotations

import click
import yaml

from cli.app import answered_no, main
from cli.common import JSON_OPTION, echo_json
from kr.dof.rule_functions import rule_functions
from kr.dof.simplify import Disagreement, RuleCheck, check_rules, describe_relation
from rules import load_rule_set, shipped

__all__ = ["rules_group", "list_sets", "show", "check"]

SET_ARGUMENT = click.argument("source", metavar="NAME|PATH")


@main.group("rules")
def rules_group() -> None:
    """The rule sets that simplify constraints: list, show and check them."""


@rules_group.command("list")
def list_sets() -> None:
    """The rule sets that ship, a line on each."""
    sets = shipped()
    width = max((len(name) for name in sets), default=0)
    for name, description in sets.items():
        click.echo(f"{name:<{width}}  {description}")


@rules_group.command("show")
@SET_ARGUMENT
@JSON_OPTION
def show(source: str, as_json: bool) -> None:
    """The rules of a set as data (YAML, or JSON with --json), after extends/replace/drop."""
    data = load_rule_set(source, rule_functions()).to_data()
    if as_json:
        echo_json(data)
    else:
        click.echo(yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=100), nl=False)


def _said(d: Disagreement) -> str:
    said = d.rules_say
    if said.resolved:
        fired = ", ".join(f.rule for f in said.trace) or "no rule fired"
        return f"{said.result}  (by {fired})"
    return "UNRESOLVED, no rule for " + " & ".join(str(c) for c in said.remaining)


def _report(result: RuleCheck) -> None:
    if result.agrees:
        click.echo(f"rule set {result.rules}: {result.cases} cases, all agree with the exact reference")
        return
    total = sum(d.count for d in result.disagreements)
    click.echo(
        f"rule set {result.rules}: {result.cases} cases, {total} disagree with the exact reference, "
        f"{len(result.disagreements)} kinds; a smallest example of each:"
    )
    for number, d in enumerate(result.disagreements, 1):
        codes = " & ".join(c.code for c in d.constraints)
        how = describe_relation(*d.constraints) if len(d.constraints) == 2 else ""
        like = f"{d.count} case{'s' if d.count != 1 else ''}"
        click.echo(f"{number}. {codes}{f' ({how})' if how else ''}, {like}:")
        for c in d.constraints:
            click.echo(f"     {c}")
        click.echo(f"   rules say: {_said(d)}")
        click.echo(f"   exact:     {d.exact}")


@rules_group.command("check")
@SET_ARGUMENT
@click.option("--cases", type=click.IntRange(min=1), default=1000, show_default=True,
              help="How many combinations to try (first every pair of codes in every relation).")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the generated combinations.")
@JSON_OPTION
def check(source: str, cases: int, seed: int, as_json: bool) -> None:
    """Compare a set's conclusions with the exact twist-space reference; exit 1 on any disagreement.

    The combinations hold 2-4 constraints with parallel, perpendicular and oblique vectors
    on coaxial, offset, intersecting and skew axes.
    """
    result = check_rules(source, cases=cases, seed=seed)
    if as_json:
        echo_json(result.to_json())
    else:
        _report(result)
    if not result.agrees:
        answered_no()
