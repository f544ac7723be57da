"""What bodies can still do: ``kr dof``, ``kr groups``, ``kr tree``.

- :func:`describe` -- a constraint as one line, with what its code lets a body do.
- :func:`explain_answer`, :func:`echo_dof` -- ``kr dof``'s text (the shell prints it too);
  under ``--explain``, after the firings, the exact reference's redundant relations and
  freedoms lacked (:func:`kr.kb.dof_explain.explain_freedoms`), computed only then.
- :func:`dof_json` -- the ``kr dof --json`` document.
- :func:`echo_groups` -- ``kr groups``'s text.
- :func:`tree_json` -- the ``kr tree --json`` document: the nodes depth first, each with
  its parent's index, so that a deep tree needs no deep nesting.
"""

from __future__ import annotations

from typing import Any

import click

from cli.common import FILE_ARGUMENT, JSON_OPTION, RULES_OPTION, echo_json, open_kb
from kr.dof.constraints import CODE_MEANINGS, Constraint
from kr.dof.simplify import EXACT
from kr.geometry.formatting import number_text, rounded, vector_text
from kr.geometry.tolerance import Tolerance
from kr.geometry.vec3 import cross, dot, norm
from kr.kb.dof_sources import STATIONARY_SOURCE, and_text, gloss, relation_text, sources_json, stationary_chain
from kr.kb.knowledge_base import DofAnswer, KnowledgeBase
from kr.search.contact_tree import TreeNode, render_tree, walk

__all__ = ["dof", "groups", "tree", "describe", "explain_answer", "echo_dof", "echo_groups", "dof_json",
           "tree_json", "DEFAULT_TREE_DEPTH"]

#: How deep ``kr tree`` draws unless told: the expansion repeats nodes and grows fast.
DEFAULT_TREE_DEPTH = 6


def describe(c: Constraint) -> str:
    """A constraint as one line: code, vector, point, pitch and what the code lets a body do."""
    meaning = CODE_MEANINGS.get(c.code)
    return f"{c}" + (f"  -- {meaning}" if meaning else "")


def _held_text(kb: KnowledgeBase, answer: DofAnswer) -> str:
    """Who is declared stationary among the set or the assemblies holding it: ``FRAME``."""
    found = stationary_chain(kb.net, answer.members)
    return f"{found[0]} declared stationary" if found is not None else "declared stationary"


def explain_answer(kb: KnowledgeBase, answer: DofAnswer) -> None:
    """Print what ``--explain`` shows: the set, its outside relations and constraints, each firing.

    Every constraint is printed in its canonical form (:meth:`Constraint.canonical`), as
    the firings print them, so that one axis reads the same everywhere.
    """
    net = kb.net
    click.echo(f"moving together: {', '.join(answer.members)}")
    click.echo("relations with bodies outside the set, and the constraints they map to:")
    if not answer.constraints:
        click.echo("  none")
    for c in answer.constraints:
        where = f"({_held_text(kb, answer)})" if c.source == STATIONARY_SOURCE else \
            relation_text(net, c.source or "")
        click.echo(f"  {where} -> {describe(c.canonical())}")
    lines = answer.simplification.explain()
    if answer.simplification.rules == EXACT:
        click.echo("rule firings: none (the exact twist-space reference answers, no rule set)")
    else:
        click.echo(f"rule firings ({answer.simplification.rules}):" if lines else
                   f"rule firings ({answer.simplification.rules}): none")
    for line in lines:
        click.echo(f"  {line}")


def dof_json(kb: KnowledgeBase, answer: DofAnswer, explain: bool = False) -> dict[str, Any]:
    """The ``kr dof --json`` document (docs/cli.md): the answer, where it came from, and with
    ``explain`` the constraints given and each firing as data."""
    data: dict[str, Any] = answer.to_json()
    data.update(sources_json(kb.net, answer))
    coupled = kb.coupled(answer.bodies)
    if coupled:
        data["coupled"] = [{body: [rounded(float(x)) for x in twist] for body, twist in motion.items()}
                           for motion in coupled]
    if explain:
        from kr.kb.dof_explain import explain_freedoms  # only --explain pays for it

        data["explain"] = answer.simplification.explain()
        data["constraints"] = [_constraint_json(c.canonical()) for c in answer.constraints]
        data["firings"] = [
            {"rule": f.rule, "matched": [_fact_json(x) for x in f.matched],
             "asserted": [_fact_json(x) for x in f.asserted], "retracted": [_fact_json(x) for x in f.retracted]}
            for f in answer.simplification.trace
        ]
        data["explanation"] = explain_freedoms(kb, answer.bodies, answer=answer).to_json()
    return data


def _constraint_json(c: Constraint) -> dict[str, Any]:
    return {**c.to_json(), "source": c.source}


def _fact_json(fact: Any) -> dict[str, Any]:
    fields = fact.fields
    try:
        c = Constraint(fields.get("code"), fields.get("cv"), fields.get("point"), fields.get("pitch"),
                       fields.get("source"), fields.get("dof") if fields.get("code") == "OTHER" else None,
                       fields.get("roll"))
    except ValueError:  # a rule set's own fact, not a constraint: its fields as they are
        return {k: v for k, v in fields.items() if k != "body"}
    return _constraint_json(c.canonical())


@click.command()
@FILE_ARGUMENT
@click.argument("bodies", nargs=-1, required=True)
@RULES_OPTION
@click.option("--explain", is_flag=True,
              help="Show the relations, their constraints, each rule firing, the redundant relations and, for "
                   "each freedom lacked, the relations that take it away.")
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
        echo_json(dof_json(kb, answer, explain))
        return
    echo_dof(kb, answer, explain)


def echo_dof(kb: KnowledgeBase, answer: DofAnswer, explain: bool = False) -> None:
    """Print a DOF answer (with its explanation first when asked: the set, the firings, then
    the redundant relations and the freedoms lacked)."""
    if explain:
        from kr.kb.dof_explain import explain_freedoms  # only --explain pays for it

        explain_answer(kb, answer)
        for line in explain_freedoms(kb, answer.bodies, answer=answer).lines(answer.result):
            click.echo(line)
    said = gloss(kb.net, answer)
    click.echo(f"{' + '.join(answer.bodies)}: {answer.result}" + (f"  -- {said}" if said else ""))
    if answer.result.code == "UNRESOLVED":
        click.echo(f"  rule set {answer.simplification.rules!r} leaves these constraints unreduced:")
        for c in answer.simplification.remaining:
            click.echo(f"    {describe(c)}")
    coupled = kb.coupled(answer.bodies)
    if coupled:
        count = f"{len(coupled)} motion{'s' if len(coupled) > 1 else ''}"
        click.echo(f"  and with each other ({count} through gears and belts, each body by its own twist):")
        for number, motion in enumerate(coupled, 1):
            label = f"{number}. " if len(coupled) > 1 else ""
            for body, twist in motion.items():
                click.echo(f"    {label}{body}: {twist_text(twist, kb.model.tolerance)}")
    # the bodies its gears and belts reach that could turn with it (not one held still)
    others = sorted({b for body in answer.bodies for unit in kb.train(body) for b in unit
                     if not any(kb.is_stationary(m) for m in unit)} - set(answer.members))
    if others and answer.result.code != "STATIONARY":
        subject = "it turns" if len(answer.bodies) == 1 else "they turn"
        click.echo(f"  {subject} with {and_text(others)} through gears and belts: "
                   f"kr dof {kb.model.file} {' '.join([*answer.bodies, *others])} says how")


def twist_text(twist: Any, tol: Tolerance) -> str:
    """One body's share of a coupled motion: ``turn -2 about (0, 0, 1) through (30, 0, 0)``, ``slide 1 along ...``."""
    w, v = tuple(float(x) for x in twist[:3]), tuple(float(x) for x in twist[3:])
    rate = norm(w)
    if rate <= tol.angular:
        speed = norm(v)
        if speed <= tol.linear:
            return "stays"
        return f"slide {number_text(speed, tol.linear)} along {vector_text([x / speed for x in v], tol.angular)}"
    sign = 1.0 if next(x for x in w if abs(x) > tol.angular * rate) > 0 else -1.0  # the axis as kr dof prints one
    axis = [sign * x / rate for x in w]
    point = [x / rate ** 2 for x in cross(w, v)]  # the axis's point nearest the origin
    lead = sign * dot(w, v) / rate ** 2  # slide along the axis printed, a radian
    text = (f"turn {number_text(sign * rate, tol.angular)} about {vector_text(axis, tol.angular)} "
            f"through {vector_text(point, tol.linear)}")
    return text + (f", sliding {number_text(lead, tol.linear)} a radian" if abs(lead) > tol.linear else "")


@click.command()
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


@click.command()
@FILE_ARGUMENT
@click.argument("body")
@click.option("--depth", type=click.IntRange(min=0), default=DEFAULT_TREE_DEPTH, show_default=True,
              help="Deepest level drawn (the root is 0); deeper branches end in '...'.")
@JSON_OPTION
def tree(file: str, body: str, depth: int, as_json: bool) -> None:
    """The contact graph from BODY expanded to a tree (paper figure 18).

    Attached groups are one node; a node reachable along several paths is repeated;
    stationary bodies are leaves.
    """
    kb = open_kb(file)
    root = kb.contact_tree(body, depth)
    if as_json:
        echo_json(tree_json(body, depth, root))
        return
    click.echo(render_tree(root), nl=False)


def tree_json(body: str, depth: int, root: TreeNode) -> dict[str, Any]:
    """``{"body", "depth", "nodes": [{"index", "parent", "depth", "group", "stationary", "cut"}]}``.

    The nodes come depth first, children in the order the text draws them; ``parent`` is
    the index of the node one level up (null for the root); ``group`` the attached
    group's bodies, sorted; ``cut`` is true where ``--depth`` hides children.
    """
    nodes: list[dict[str, Any]] = []
    last_at: list[int] = []  # the index of the latest node at each depth
    for node in walk(root):
        del last_at[node.depth:]
        nodes.append({"index": len(nodes), "parent": last_at[-1] if last_at else None, "depth": node.depth,
                      "group": sorted(node.group), "stationary": node.stationary, "cut": node.is_cut})
        last_at.append(len(nodes) - 1)
    return {"body": body, "depth": depth, "nodes": nodes}
