"""Is a plan true? Carry out its exploded program with the drivers and compare with the product.

- :func:`rebuild_misses` -- what is wrong with the exploded model: bodies that
  interpenetrate where they wait, and what differs between ``original`` and what ``kr
  run`` makes of it (a refused task, a pose off by more than the tolerance, a relation
  missing or extra). Empty: the program rebuilds the product, from parts laid apart.
- :func:`relation_key` -- a relation as it is compared: against and attached unordered,
  a fit with its kind, a thread with its pitch.

The exploded model is written and read back first, as ``kr plan --exploded`` writes it
and ``kr run`` reads it, so what is checked is the file a user gets. Bodies that start
inside one another are tested as the drivers test a motion's poses and the planner the
product (:func:`kr.plan.scene.clashes`): the drivers let a motion start from such an
overlap, so ``kr run`` alone would not see it.
"""

from __future__ import annotations

import numpy as np

from kr.geometry.formatting import measure_text
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.assembly import AssemblyModel, Relation
from kr.model.loader import parse_assembly
from kr.model.writer import dump_assembly
from kr.motion.drivers import run_task
from kr.plan.scene import clashes, scene_of

__all__ = ["rebuild_misses", "relation_key"]


def relation_key(r: Relation) -> tuple[object, ...]:
    """What makes two relations the same relation."""
    if r.kind in ("against", "attached"):
        return (r.kind, frozenset((r.first, r.second)))
    return (r.kind, r.first, r.second, r.fit, r.pitch)


def rebuild_misses(original: AssemblyModel, exploded: AssemblyModel) -> list[str]:
    """What ``kr run`` on ``exploded`` does not give back of ``original`` (nothing: it rebuilds it)."""
    model = parse_assembly(dump_assembly(exploded), f"{original.file} (exploded)")
    tol = original.tolerance
    misses = [f"{a} and {b} interpenetrate by {measure_text(depth, tol.linear)} where they wait"
              for a, b, depth in clashes(scene_of(model))]
    kb = KnowledgeBase(model)
    for index, task in enumerate(model.tasks):
        outcome = run_task(kb, task, index)
        if outcome.status != "done":
            misses.append(f"task [{index}] {task}: {outcome.reason}")
    built = kb.to_model(tasks=())
    for name in original.objects:
        a, b = np.asarray(original.body2world[name]), np.asarray(built.body2world[name])
        off = float(np.linalg.norm(a[:3, 3] - b[:3, 3]))
        turned = float(np.linalg.norm(a[:3, :3] - b[:3, :3]))
        if off > tol.linear or turned > tol.angular:
            misses.append(f"{name} ends {off:.3g} from its place and turned by {turned:.3g}")
    want = {relation_key(r): r for r in original.relations}
    got = {relation_key(r): r for r in built.relations}
    misses += [f"relation {want[k]} is not made" for k in want if k not in got]
    misses += [f"relation {got[k]} is made but not in the product" for k in got if k not in want]
    return misses
