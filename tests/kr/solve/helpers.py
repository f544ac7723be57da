"""What the solver's tests share: which poses may be dropped, the round trip's checks, DOF compared.

- :func:`same_constraint` -- two DOF answers leave the same motion (the first one carried
  by a rigid motion first), within :data:`WITHIN`.
- :func:`markable` -- the objects whose pose a file may mark ``solve`` or ``rough``.
- :func:`marked_text` -- a file's text with some poses written ``solve``, others replaced by
  rough guesses (``rough: true``).
- :func:`nudges` -- a small random rigid motion of each of some objects, as rough guesses.
- :func:`failing` -- the relations that do not hold, with their misses (the loader's check).
- :func:`dof_answers` -- every object's ``kr dof`` answer.
- :func:`anchor_motions` -- for each object, the rigid motion its part of the assembly
  went through (the identity where a stationary or given body holds it).
- :func:`assembled` -- an example after its tasks, as ``kr run --save`` leaves it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
import yaml

from kr.dof.constraints import Constraint
from kr.geometry.tolerance import DEFAULT, Tolerance
from kr.geometry.transforms import invert_transform, matrix_from_axis_angle, transform_from
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.assembly import AssemblyModel
from kr.model.loader import load_assembly
from kr.model.relations import relation_misses
from kr.model.writer import pose_to_yaml
from kr.motion.drivers import run_task
from kr.solve.solver import Solution
from kr.solve.units import FIXED, GIVEN

#: How closely a solved DOF answer must match the original: cv and axis point.
WITHIN = Tolerance(linear=1.0e-5, angular=1.0e-5)


def same_constraint(a: Constraint, b: Constraint, motion: np.ndarray | None = None) -> bool:
    """Do ``a`` (moved by the rigid ``motion``, if given) and ``b`` leave the same motion?

    Same code and freedoms, cv parallel up to sign, ``b``'s axis point on ``a``'s axis,
    equal pitch, all within :data:`WITHIN`.
    """
    if a.code in ("TPRP", "TPRL"):
        # a ball or a roller slides and turns on its plane: its point and line are where the solver
        # put it, its normal the plane's (not carried by the body's own motion)
        return a.code == b.code and a.cv is not None and b.cv is not None and \
            Constraint("TPR", a.cv).same_as(Constraint("TPR", b.cv), WITHIN)
    if motion is not None and a.cv is not None:
        R, t = motion[:3, :3], motion[:3, 3]
        cv = tuple(float(x) for x in R @ np.asarray(a.cv))
        point = None if a.point is None else tuple(float(x) for x in R @ np.asarray(a.point) + t)
        roll = None if a.roll is None else tuple(float(x) for x in R @ np.asarray(a.roll))
        a = Constraint(a.code, cv, point, a.pitch, a.source, a.dof, roll)
    return a.same_as(b, WITHIN)


def _inside_stationary(model: AssemblyModel, name: str) -> bool:
    obj = model.objects[name]
    while True:
        if obj.stationary:
            return True
        if obj.parent is None:
            return False
        obj = model.objects[obj.parent]


def markable(model: AssemblyModel) -> list[str]:
    """The objects whose pose may be marked: not stationary, holding nothing stationary, no part of
    a rigid assembly, no assembly whose parts move on their own (docs/format.md)."""
    names = []
    for name, obj in model.objects.items():
        if _inside_stationary(model, name):
            continue
        if obj.is_assembly and (not obj.rigid or any(model.objects[m].stationary for m in model.members(name))):
            continue
        parent = obj.parent
        while parent is not None and not model.objects[parent].rigid:
            parent = model.objects[parent].parent
        if parent is None:
            names.append(name)
    return names


def _objects(data: dict) -> dict[str, dict]:
    """Every object entry of a parsed file, parts of assemblies too, by name."""
    out: dict[str, dict] = {}
    stack = [data.get("objects") or {}]
    while stack:
        for name, entry in stack.pop().items():
            out[name] = entry
            stack.append(entry.get("parts") or {})
    return out


def marked_text(text: str, unknown: Sequence[str] = (), rough: Mapping[str, np.ndarray] | None = None,
                tol: Tolerance = DEFAULT) -> str:
    """The assembly file ``text`` with each ``unknown`` object's pose written ``solve`` and each
    ``rough`` one's written as the given pose (relative to its parent) with ``rough: true``."""
    data = yaml.safe_load(text)
    objects = _objects(data)
    for name in unknown:
        objects[name]["pose"] = "solve"
    for name, body2parent in (rough or {}).items():
        objects[name]["pose"] = {**pose_to_yaml(body2parent, tol), "rough": True}
    return yaml.safe_dump(data, sort_keys=False)


#: The size of a nudge: how far an object's origin moves, and how far it turns (degrees).
NUDGE_DISTANCE = 0.05
NUDGE_DEGREES = 0.3


def nudges(model: AssemblyModel, names: list[str], rng: np.random.Generator) -> dict[str, np.ndarray]:
    """Each of ``names`` moved by a random rigid motion about its own origin (its origin moved
    :data:`NUDGE_DISTANCE`, turned :data:`NUDGE_DEGREES` about a random axis): new poses in the parents' frames."""
    out = {}
    for name in names:
        obj, world = model.objects[name], model.body2world[name]
        axis, shift = rng.normal(size=3), rng.normal(size=3)
        R = matrix_from_axis_angle(axis / np.linalg.norm(axis), np.radians(NUDGE_DEGREES))
        c = world[:3, 3]
        motion = transform_from(R, c - R @ c + NUDGE_DISTANCE * shift / np.linalg.norm(shift))
        parent2world = np.eye(4) if obj.parent is None else model.body2world[obj.parent]
        out[name] = invert_transform(parent2world) @ motion @ world
    return out


def failing(model: AssemblyModel) -> dict[str, list[str]]:
    """Each relation that does not hold in ``model``'s poses, with its misses (the loader's own check)."""
    out = {}
    for rel in model.relations:
        misses = relation_misses(model, rel)
        if misses:
            out[str(rel)] = misses
    return out


def dof_answers(model: AssemblyModel) -> dict[str, Constraint]:
    """Every object's ``kr dof NAME`` answer (the default rule set)."""
    kb = KnowledgeBase(model)
    return {name: kb.dof(name, trace=False).result for name in model.objects}


def _parts(solution: Solution) -> dict[str, str]:
    """Each unit's part of the assembly, named by one of its units (the relations between units join them)."""
    units = solution.units
    parent = {u: u for u in units.units}

    def find(u: str) -> str:
        while parent[u] != u:
            u = parent[u]
        return u

    for i in units.between:
        a, b = (find(u) for u in units.ends(solution.model.relations[i]))
        parent[a] = b
    return {u: find(u) for u in units.units}


def anchor_motions(original: AssemblyModel, solution: Solution) -> dict[str, np.ndarray]:
    """For each object, the rigid motion that takes its part of the assembly from ``original`` to
    the solution: the identity where a stationary or given body holds the part, else the motion of
    the part's anchor (``solution.anchored``). An assembly whose parts went different ways is left out."""
    parts = _parts(solution)
    held = {parts[u] for u, unit in solution.units.units.items() if unit.state in (FIXED, GIVEN)}
    by_part = {parts[a]: solution.model.body2world[a] @ invert_transform(original.body2world[a])
               for a in solution.anchored if parts[a] not in held}
    unit_of = solution.units.unit_of
    out = {}
    for name in original.objects:
        members = [name] if name in unit_of else [m for m in original.members(name) if m in unit_of]
        motions = [by_part.get(parts[unit_of[m]], np.eye(4)) for m in members]
        if motions and all(np.allclose(m, motions[0], rtol=0, atol=1.0e-9) for m in motions):
            out[name] = motions[0]
    return out


def assembled(path: Path) -> AssemblyModel:
    """The example at ``path`` after its tasks (those refused leave it as it was), without tasks."""
    model = load_assembly(path)
    kb = KnowledgeBase(model)
    for index, task in enumerate(model.tasks):
        run_task(kb, task, index)
    return kb.to_model(tasks=())
