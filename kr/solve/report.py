"""What ``kr solve`` says: each unit's fate and what it can still do, each clash with its places.

- :func:`freedom_text` -- a body's remaining motion in words ("can still slide along x and
  turn about it"), empty when it is held fast.
- :func:`report_lines` -- the text report of a :class:`~kr.solve.solver.Solution`.
- :func:`report_json` -- the same as data (docs/cli.md, ``kr solve --json``).
- :func:`clash_lines` -- the clashes alone, as ``kr solve`` prints them.
- :func:`clash_problems` -- the same as located problems, one per relation, for ``kr check``.

A unit is named by its first object; the poses printed are its objects' poses in their
parents' frames, in the file's form (:func:`kr.model.writer.pose_to_yaml`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from kr.dof.constraints import Constraint
from kr.errors import Problem
from kr.geometry.formatting import number_text, rounded, vector_text
from kr.geometry.tolerance import Tolerance, is_parallel
from kr.kb.domain import relation_name
from kr.model.assembly import AssemblyModel, Relation
from kr.model.writer import pose_to_yaml
from kr.solve.solver import Clash, Solution

__all__ = ["freedom_text", "report_lines", "report_json", "clash_lines", "clash_problems", "fate_of"]

_AXES = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}


def _axis(cv: tuple[float, float, float] | None, tol: Tolerance) -> str:
    for name, axis in _AXES.items():
        if cv is not None and is_parallel(np.asarray(cv), np.asarray(axis), tol):
            return name
    return vector_text(cv) if cv is not None else "?"


def freedom_text(c: Constraint, tol: Tolerance) -> str:
    """What a body whose simplified constraint is ``c`` can still do; "" when nothing (FIX, STATIONARY)."""
    axis = _axis(c.cv, tol)
    through = f" through {vector_text(c.point)}" if c.point is not None else ""
    texts = {
        "FREE": "can still move freely: no relation holds it",
        "TPR": f"can still slide in the plane normal to {axis} and turn about {axis}",
        "TLR": f"can still slide along {axis} and turn about it{through}",
        "TL": f"can still slide along {axis}",
        "RL": f"can still turn about {axis}{through}",
        "HEL": f"can still screw along {axis}{through} (pitch {number_text(c.pitch or 0.0)})",
        "TPRP": f"can still slide in the plane normal to {axis} and turn about any axis{through}",
        "TPRL": f"can still slide in the plane normal to {axis}, turn about {axis} and roll about "
                f"{_axis(c.roll, tol)}{through}",
        "RP": f"can still turn about any axis{through}",
    }
    if c.code in ("FIX", "STATIONARY"):
        return ""
    if c.code in texts:
        return texts[c.code]
    return f"can still move in {c.dof} independent ways (no code names them)"


def fate_of(solution: Solution, unit: str) -> str:
    """``placed`` (had no pose), ``moved`` (rough or given, moved), ``kept`` (anchors no part of the assembly holds)."""
    return solution.fates.get(unit, "kept")


def _pose_form(model: AssemblyModel, name: str) -> dict[str, Any]:
    """The object's pose as the solved file writes it (the solver's written form, else the writer's)."""
    obj = model.objects[name]
    return dict(obj.pose_written) if obj.pose_written is not None else pose_to_yaml(obj.body2parent, model.tolerance)


def _pose_text(model: AssemblyModel, name: str) -> str:
    pose = _pose_form(model, name)
    if not pose:
        return "at the origin"
    if "matrix" in pose:
        return "at matrix " + "; ".join(" ".join(number_text(x) for x in row) for row in pose["matrix"])
    parts = [f"xyz {vector_text(pose['xyz'])}" if "xyz" in pose else "",
             f"rpy {vector_text(pose['rpy'])}" if "rpy" in pose else ""]
    return "at " + ", ".join(p for p in parts if p)


def _changed(solution: Solution) -> list[str]:
    return list(solution.fates)


def report_lines(solution: Solution, file: str) -> list[str]:
    """The text report: a summary line, one line per unit placed, moved or kept, then the clashes."""
    model, tol = solution.model, solution.model.tolerance
    lines = []
    changed = _changed(solution)
    if solution.ok:
        counts = ", ".join(f"{n} {what}" for what, n in (
            ("placed", len(solution.placed)), ("moved", len(solution.moved)),
            ("kept", sum(1 for f in solution.fates.values() if f == "kept"))) if n)
        lines.append(f"{file}: solved{': ' + counts if counts else ': nothing to move'}; every relation holds.")
    else:
        n = len(solution.clashes)
        sets = "a set of relations that cannot" if n == 1 else f"{n} sets of relations that cannot"
        lines.append(f"{file}: cannot solve: {sets} all hold.")
        return lines + clash_lines(solution)
    for unit in dict.fromkeys(changed):
        fate = fate_of(solution, unit)
        objects = solution.units.units[unit].objects
        where = _pose_text(model, unit)
        line = f"  {fate:<7} {unit} {where}"
        if fate == "moved":
            distance, angle = solution.motion_of(unit)
            line += f" (moved {number_text(distance, tol.linear)} and turned " \
                    f"{number_text(math.degrees(angle), math.degrees(tol.angular))} deg)"
        if fate == "kept":
            line += " (nothing places it from a stationary or given body)"
        if len(objects) > 1:
            line += f", with {', '.join(o for o in objects if o != unit)}"
        free = freedom_text(solution.freedom(unit), tol)
        if free:
            line += f"; {free}"
        lines.append(line)
    return lines


def _place(model: AssemblyModel, index: int) -> str:
    mark = model.relations[index].mark
    return str(mark) if mark is not None else model.file


def clash_lines(solution: Solution) -> list[str]:
    """Each clash: what kind, then each relation at its place with its misses at the best poses found."""
    model = solution.model
    lines = []
    for clash in solution.clashes:
        lines.append(f"  {_clash_title(clash)}:")
        for index, misses in zip(clash.relations, clash.misses, strict=True):
            rel = model.relations[index]
            lines.append(f"    {_place(model, index)}: {rel}: " + ("; ".join(misses) if misses else "holds there"))
        if clash.why == "together":
            lines.append("    (drop any one of them and the rest can hold; the misses are at the best poses found)")
    return lines


def _clash_title(clash: Clash) -> str:
    if clash.why == "sizes":
        return "a relation no pose can make hold"
    if clash.why == "unmeshed":
        return "a gear or belt whose axes do not mesh where the other relations place its bodies"
    if clash.why == "rigid":
        return f"a relation inside {clash.units[0]}, whose objects keep their poses relative to each other"
    loop = f" (they close a loop through {_names(clash.units)})" if clash.loop else ""
    if clash.why == "unsettled":
        return f"these relations cannot all hold, and no smaller set was sought{loop}"
    return f"these relations cannot all hold together{loop}"


def _frame(relation: Relation) -> str:
    """The relation's frame name in the knowledge base, as ``kr dof`` and ``kr show`` name it."""
    return relation_name(relation.kind, relation.first, relation.second)


def _names(names: tuple[str, ...]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]


def _constraint_json(c: Constraint, tol: Tolerance) -> dict[str, Any]:
    return {"code": c.code, "cv": None if c.cv is None else [rounded(x) for x in c.cv],
            "point": None if c.point is None else [rounded(x) for x in c.point],
            "pitch": c.pitch, "text": freedom_text(c, tol)}


def report_json(solution: Solution, file: str, written: str | None) -> dict[str, Any]:
    """``kr solve --json``: ``file``, ``solved``, ``written``, ``objects`` (one per unit changed), ``clashes``."""
    model, tol = solution.model, solution.model.tolerance
    clashing = {u for c in solution.clashes for u in c.units}
    objects = []
    for unit in dict.fromkeys(_changed(solution)):
        distance, angle = solution.motion_of(unit)
        entry: dict[str, Any] = {
            "name": unit, "fate": "clashing" if unit in clashing else fate_of(solution, unit),
            "was": solution.units.units[unit].state,
            "objects": list(solution.units.units[unit].objects),
            "pose": _pose_form(model, unit),
            "matrix": [[rounded(x) for x in row] for row in model.body2world[unit].tolist()],
            "motion": {"distance": rounded(distance), "angle": rounded(math.degrees(angle))},
            "freedom": _constraint_json(solution.freedom(unit), tol) if solution.ok else None,
        }
        objects.append(entry)
    clashes = [{"why": c.why, "loop": c.loop, "units": list(c.units),
                "relations": [{"relation": str(model.relations[i]), "frame": _frame(model.relations[i]),
                               "place": _place(model, i), "misses": list(m)}
                              for i, m in zip(c.relations, c.misses, strict=True)]}
               for c in solution.clashes]
    return {"file": file, "solved": solution.ok, "written": written, "objects": objects, "clashes": clashes}


def _line_of(relation: Relation) -> str:
    line = getattr(relation.mark, "line", None)
    return f" (line {line})" if line else ""


def clash_problems(solution: Solution) -> list[Problem]:
    """One problem per relation of each clash, at the relation's place, naming the others of its set."""
    model = solution.model
    problems = []
    for clash in solution.clashes:
        for index, misses in zip(clash.relations, clash.misses, strict=True):
            rel = model.relations[index]
            others = [model.relations[i] for i in clash.relations if i != index]
            if others:
                what = f"{rel} cannot hold together with " + "; ".join(f"{o}{_line_of(o)}" for o in others)
            else:
                what = f"{rel}: {_clash_title(clash)}"
            at = "at the best poses found, " if clash.why in ("together", "unsettled") else ""
            miss = f": {at}{'; '.join(misses)}" if misses else ""
            problems.append(Problem(rel.mark if rel.mark is not None else model.file, what + miss))
    return problems
