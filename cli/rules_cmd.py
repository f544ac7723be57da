"""The rule sets: ``kr rules list``, ``kr rules show NAME|PATH``, ``kr rules check NAME|PATH``.

Parses, calls :mod:`rules` and :mod:`kr.dof.simplify`, prints; a bad name or a broken rule
file reaches the group's one error handler (exit status 2, ``error: FILE:LINE:COL: ...``).
"""

from __future__ import annotations

from typing import Any

import click
import yaml

from cli.app import answered_no
from cli.common import DEFAULT_RULES, JSON_OPTION, echo_json, note_file
from kr.dof.rule_check import Disagreement, RuleCheck, check_rules, describe_relation
from kr.dof.rule_functions import rule_functions
from rules import load_rule_set, shipped

__all__ = ["rules_group", "list_sets", "show", "check", "check_json"]

SET_ARGUMENT = click.argument("source", metavar="NAME|PATH", callback=note_file)


@click.group("rules")
def rules_group() -> None:
    """The rule sets that simplify constraints: list, show and check them."""


@rules_group.command("list")
@JSON_OPTION
def list_sets(as_json: bool) -> None:
    """The rule sets that ship, a line on each."""
    sets = shipped()
    if as_json:
        echo_json({"rule_sets": [{"name": name, "description": text} for name, text in sets.items()],
                   "default": DEFAULT_RULES})
        return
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
        return f"{said.result.canonical()}  (by {fired})"
    return "UNRESOLVED, no rule for " + " & ".join(str(c.canonical()) for c in said.remaining)


def _report(result: RuleCheck) -> None:
    # Every constraint printed canonical, so that one axis reads the same in the case and the answers.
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
            click.echo(f"     {c.canonical()}")
        click.echo(f"   rules say: {_said(d)}")
        click.echo(f"   exact:     {d.exact.canonical()}")


def check_json(result: RuleCheck) -> dict[str, Any]:
    """The ``kr rules check --json`` document: :meth:`RuleCheck.to_json` with, for each
    disagreement of two constraints, how they sit (``relation``, null otherwise)."""
    data = result.to_json()
    for entry, d in zip(data["disagreements"], result.disagreements, strict=True):
        how = describe_relation(*d.constraints).split(", ") if len(d.constraints) == 2 else [""]
        entry["relation"] = {"direction": how[0], "axes": how[1] if len(how) > 1 else None} if how[0] else None
    return data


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
        echo_json(check_json(result))
    else:
        _report(result)
    if not result.agrees:
        answered_no()
