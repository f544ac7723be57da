"""What ``kr plan`` says: the steps in building order, the tree, the measure; or what is interlocked.

- :func:`plan_lines` -- the text report of a :class:`~kr.plan.planner.Plan`.
- :func:`plan_json` -- the same as data (docs/cli.md, ``kr plan --json``; ``-o PLAN.yaml`` writes it as YAML).
- :func:`interlock_lines`, :func:`interlock_json` -- the refusal, with each stuck unit and what holds it.
- :func:`stuck_text` -- one stuck unit and what holds it, the one wording of it (the lines and
  :class:`~kr.plan.disassembly.Interlocked`'s message): this module imports nothing of the search
  at run time, so that :mod:`kr.plan.disassembly` may call it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from kr.geometry.formatting import measure_text, rounded
from kr.model.writer import task_to_yaml
from kr.plan.directions import direction_text
from kr.plan.tree import render, tree_json

if TYPE_CHECKING:  # names for the hints only: kr.plan.disassembly calls stuck_text, so no cycle at run time
    from kr.plan.disassembly import Interlocked, Stuck
    from kr.plan.planner import Plan

__all__ = ["plan_lines", "plan_json", "interlock_lines", "interlock_json", "stuck_text"]

def _vector(d: tuple[float, float, float]) -> list[float]:
    return [rounded(x, 1.0e-9) + 0.0 for x in d]


def plan_lines(plan: Plan, file: str, tree: bool = False) -> list[str]:
    """The plan as text: a head line, each step with its tasks, the measure; the tree if asked."""
    tol = plan.model.tolerance
    m = plan.measure
    base = ", ".join(plan.base) or "nothing"
    builds = "builds" if len(plan.steps) == 1 else "build"
    lines = [f"{file}: {_count(len(plan.steps), 'step')} {builds} {plan.model.name} onto {base}"]
    for step in plan.steps:
        within = f"  [builds the subassembly of step {step.within}]" if step.within is not None else ""
        lines.append(f"  {step.number}. {' + '.join(step.piece)} comes {direction_text(step.approach)}, "
                     f"{measure_text(step.distance, tol.linear)} from where it waits{within}")
        for rel in step.makes:
            lines.append(f"       makes {rel}")
        for task in step.tasks:
            lines.append(f"       task  {_task_text(task_to_yaml(task, tol))}")
    built_apart = "1 subassembly" if m.parallel == 1 else f"{m.parallel} subassemblies"
    lines.append(f"measure: {_count(m.turns, 'turn')} of the base, {_count(m.tasks, 'task')}, "
                 f"{built_apart} built apart, nested {m.depth} deep")
    if tree:
        lines.append("tree:")
        lines.extend("  " + line for line in render(plan.tree).splitlines())
    return lines


def _count(n: int, what: str) -> str:
    return f"{n} {what}" + ("" if n == 1 else "s")


def _task_text(task: dict[str, Any]) -> str:
    (op, spec), = task.items()
    if isinstance(spec, list):
        return f"{op}: [{', '.join(map(str, spec))}]"
    return f"{op}: {{" + ", ".join(f"{k}: {_value_text(v)}" for k, v in spec.items()) + "}"


def _value_text(v: Any) -> str:
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {_value_text(x)}" for k, x in v.items()) + "}"
    if isinstance(v, list):
        return "[" + ", ".join(_value_text(x) for x in v) + "]"
    return str(v)


def plan_json(plan: Plan, file: str, exploded: str | None = None) -> dict[str, Any]:
    """The plan as data (docs/cli.md)."""
    tol = plan.model.tolerance
    m = plan.measure
    return {
        "file": file,
        "assembly": plan.model.name,
        "ok": True,
        "base": list(plan.base),
        "steps": [{
            "step": s.number,
            "piece": list(s.piece),
            "objects": list(s.objects),
            "approach": _vector(s.approach),
            "distance": rounded(s.distance, tol.linear),
            "within": s.within,
            "makes": [str(r) for r in s.makes],
            "tasks": [task_to_yaml(t, tol) for t in s.tasks],
        } for s in plan.steps],
        "measure": {"turns": m.turns, "tasks": m.tasks, "depth": m.depth, "parallel": m.parallel},
        "tree": tree_json(plan.tree),
        "cost": {"sweeps": plan.stats.sweeps, "looks": plan.stats.looks, "sets": plan.stats.sets},
        "exploded": exploded,
    }


def stuck_text(s: Stuck) -> str:
    """One stuck unit and what holds it: ``U: blocked WAY by UNIT (BODY), ...; WAY by ...``, or ``U: no way out:
    ...``. The one wording of a stuck unit: the refusal's lines and :class:`Interlocked`'s message use it."""
    if not s.blocked:
        return f"{s.unit}: no way out: its relations with {', '.join(s.held)} admit no common direction"
    ways = "; ".join(f"{direction_text(d)} by " + (", ".join(v if v == body else f"{v} ({body})" for v, body in by)
                                                   or "nothing")
                     for d, by in s.blocked)
    return f"{s.unit}: blocked {ways}"


def interlock_lines(err: Interlocked, file: str) -> list[str]:
    """The refusal as text: the interlocked units, then each stuck unit and what holds it."""
    if err.clashes:
        lines = [f"{file}: no assembly sequence: bodies interpenetrate where they are, and no fit joins them"]
        lines += [f" * {a} and {b} interpenetrate by {measure_text(depth)}" for a, b, depth in err.clashes]
        return lines
    if err.gave_up:
        lines = [f"{file}: no assembly sequence found: no part can leave, and none of the subassemblies tried "
                 f"can leave whole (the search gave up: {', '.join(err.core)} may not be interlocked)"]
    else:
        lines = [f"{file}: no assembly sequence: {', '.join(err.core)} interlocked"]
    lines += [f" {'*' if s.unit in err.core else ' '} {stuck_text(s)}" for s in err.stuck]
    return lines


def interlock_json(err: Interlocked, file: str) -> dict[str, Any]:
    """The refusal as data (docs/cli.md)."""
    return {
        "file": file,
        "ok": False,
        "interlocked": list(err.core),
        "gave_up": err.gave_up,
        "stuck": [{
            "unit": s.unit,
            "held": list(s.held),
            "blocked": [{"way": _vector(d), "by": [{"unit": v, "body": body} for v, body in by]}
                        for d, by in s.blocked],
        } for s in err.stuck],
        "clashes": [{"bodies": [a, b], "depth": rounded(depth)} for a, b, depth in err.clashes],
    }
