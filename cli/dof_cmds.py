"""What bodies can still do: ``kr dof``, ``kr groups``, ``kr tree``."""

from __future__ import annotations

import click

from cli.app import main
from cli.common import FILE_ARGUMENT, JSON_OPTION, RULES_OPTION, echo_json, open_kb
from kr.dof.constraints import CODE_MEANINGS, Constraint
from kr.kb.knowledge_base import DofAnswer, KnowledgeBase
from kr.search.contact_tree import render_tree

__all__ = ["dof", "groups", "tree", "describe", "explain_answer", "echo_dof", "echo_groups", "DEFAULT_TREE_DEPTH"]

#: How deep ``kr tree`` draws unless told: the expansion repeats nodes and grows fast.
DEFAULT_TREE_DEPTH = 6


def describe(c: Constraint) -> str:
    """A constraint as one line: code, vector, point, pitch and the code's meaning."""
    meaning = CODE_MEANINGS.get(c.code)
    return f"{c}" + (f"  -- {meaning}" if meaning else "")


def explain_answer(kb: KnowledgeBase, answer: DofAnswer) -> None:
    """Print what ``--explain`` shows: the set, its outside relations and constraints, each firing."""
    net = kb.net
    click.echo(f"moving together: {', '.join(answer.members)}")
    click.echo("relations with bodies outside the set, and the constraints they map to:")
    if not answer.constraints:
        click.echo("  none")
    for c in answer.constraints:
        if c.source == "stationary":
            click.echo(f"  (declared stationary) -> {describe(c)}")
        else:
            first, second = net.get1(c.source, "first"), net.get1(c.source, "second")
            kind = net.linearisation(c.source)[1]
            click.echo(f"  {kind} {first} {second} -> {describe(c)}")
    lines = answer.simplification.explain()
    click.echo(f"rule firings ({answer.simplification.rules}):" if lines else
               f"rule firings ({answer.simplification.rules}): none")
    for line in lines:
        click.echo(f"  {line}")


@main.command()
@FILE_ARGUMENT
@click.argument("bodies", nargs=-1, required=True)
@RULES_OPTION
@click.option("--explain", is_flag=True, help="Show the relations, their constraints and each rule firing.")
@JSON_OPTION
def dof(file: str, bodies: tuple[str, ...], rules: str, explain: bool, as_json: bool) -> None:
    """The simplified constraint of BODY, or of several BODIES moving together.

    Relations among the bodies are ignored (they do not move relative to each other);
    their relations with bodies outside are simplified together. Attached bodies and the
    parts of assemblies come along.
    """
    kb = open_kb(file, rules)
    answer = kb.dof(bodies, rules)
    if as_json:
        data = answer.to_json()
        if explain:
            data["explain"] = answer.simplification.explain()
        echo_json(data)
        return
    echo_dof(kb, answer, explain)


def echo_dof(kb: KnowledgeBase, answer: DofAnswer, explain: bool = False) -> None:
    """Print a DOF answer (with its explanation first when asked)."""
    if explain:
        explain_answer(kb, answer)
    click.echo(f"{' + '.join(answer.bodies)}: {describe(answer.result)}")
    if answer.result.code == "UNRESOLVED":
        click.echo(f"  rule set {answer.simplification.rules!r} leaves these constraints unreduced:")
        for c in answer.simplification.remaining:
            click.echo(f"    {describe(c)}")


@main.command()
@FILE_ARGUMENT
@click.argument("body")
@click.option("--max-size", type=click.IntRange(min=1), default=None,
              help="Largest number of nodes (attached groups) in a set.")
@click.option("--limit", type=click.IntRange(min=0), default=None, help="Largest number of sets listed.")
@JSON_OPTION
def groups(file: str, body: str, max_size: int | None, limit: int | None, as_json: bool) -> None:
    """The attached group of BODY and the cooperative search order (paper 8.2, Fig. 17).

    Candidate sets: fewest bodies (attached groups) first, ties broken by breadth-first
    distance from BODY; stationary bodies end the search along their path.
    """
    kb = open_kb(file)
    group = sorted(kb.moving_with(body))
    order = [list(s) for s in kb.cooperative_order(body, max_size=max_size, limit=limit)]
    if as_json:
        echo_json({"body": body, "attached": group, "order": order})
        return
    echo_groups(body, group, order)


def echo_groups(body: str, group: list[str], order: list[list[str]]) -> None:
    """Print an attached group and a cooperative order."""
    click.echo(f"attached group of {body}: {', '.join(group)}")
    if not order:
        click.echo("cooperative order: none (the group is stationary)")
        return
    click.echo("cooperative order (tried in this order):")
    for i, bodies in enumerate(order, 1):
        click.echo(f"  {i:>3}. ({', '.join(bodies)})")


@main.command()
@FILE_ARGUMENT
@click.argument("body")
@click.option("--depth", type=click.IntRange(min=0), default=DEFAULT_TREE_DEPTH, show_default=True,
              help="Deepest level drawn (the root is 0); deeper branches end in '...'.")
def tree(file: str, body: str, depth: int) -> None:
    """The contact graph from BODY expanded to a tree (paper figure 18).

    Attached groups are one node; a node reachable along several paths is repeated;
    stationary bodies are leaves.
    """
    kb = open_kb(file)
    click.echo(render_tree(kb.contact_tree(body, depth)), nl=False)

