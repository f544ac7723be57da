"""``kr plan``: the assembly sequence of a finished product, found by taking it apart.

- :class:`Measure` -- what a plan costs, compared between plans (docs/plan.md): turns of
  the base (changes of approach direction between consecutive steps), steps (tasks),
  how deeply the tree's subassemblies nest, and how many subassemblies are built apart
  (in parallel with the product) and joined.
- :class:`Plan` -- the steps in building order, the assembly tree, the measure, the cost.
- :func:`plan` -- the plan of a model whose relations all hold; :class:`Interlocked`
  when none exists.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from kr.geometry.formatting import measure_text
from kr.model.assembly import AssemblyModel
from kr.plan.disassembly import Interlocked, OverBudget, Removal, Stats, disassemble
from kr.plan.program import Step, exploded_model, steps_of
from kr.plan.scene import Scene, clashes, scene_of
from kr.plan.tree import Line, assembly_tree

__all__ = ["Measure", "Plan", "plan", "Interlocked"]


@dataclass(frozen=True)
class Measure:
    """The cost of a plan, compared in this order: ``turns``, ``tasks``, ``depth``, then more ``parallel`` joins.

    ``depth`` counts how deeply subassemblies nest (0: one line of steps); ``parallel``
    how many subassemblies are built apart and joined."""

    turns: int
    tasks: int
    depth: int
    parallel: int

    def key(self) -> tuple[int, int, int, int]:
        return (self.turns, self.tasks, self.depth, -self.parallel)


@dataclass
class Plan:
    """The steps building ``model`` (first first), its tree, its measure, and what finding it cost."""

    model: AssemblyModel
    scene: Scene
    steps: list[Step]
    tree: Line
    measure: Measure
    stats: Stats

    @property
    def base(self) -> tuple[str, ...]:
        return tuple(u for u in self.scene.units if u in self.scene.base)

    def exploded(self) -> AssemblyModel:
        """The product laid apart, with the program that rebuilds it as its tasks."""
        return exploded_model(self.scene, self.steps)


def _turns(steps: list[Step], angular: float) -> int:
    """Changes of approach between consecutive steps onto the product (a subassembly is built apart)."""
    onto = [s for s in steps if s.within is None]
    turns = 0
    for before, after in zip(onto, onto[1:], strict=False):
        if float(np.dot(before.approach, after.approach)) < math.cos(angular):
            turns += 1
    return turns


def plan(model: AssemblyModel) -> Plan:
    """The plan of ``model`` (its relations holding); :class:`Interlocked` when no part can leave what is left.

    Two searches are made, taking the free units last-in-file first and first-in-file first;
    the plan with the smaller :meth:`Measure.key` is kept (the first on a tie). The second
    is not made when the first cannot be beaten (:func:`_unbeatable`), is given at most twice
    the first's work (pairs tested, poses sampled), and is dropped when it needs more. Their cost
    is added up in ``stats``.
    """
    scene = scene_of(model)
    found = clashes(scene)
    if found:
        units = tuple(dict.fromkeys(scene.unit_of[b] for a, b, _ in found for b in (a, b)))
        text = "; ".join(f"{a} and {b} interpenetrate by {measure_text(depth, model.tolerance.linear)}"
                         for a, b, depth in found)
        raise Interlocked(f"no assembly sequence: {text} where they are, and no fit joins them: "
                          "no motion can put them there", (), units, tuple(found))
    stats = Stats()
    best = _plan_of(scene, disassemble(scene, stats, last_first=True), stats)
    if _unbeatable(best):
        return best
    # The second search is a second opinion: it may cost at most twice the first (pairs and poses tested).
    try:
        second = _plan_of(scene, disassemble(scene, stats, last_first=False, most_sweeps=3 * stats.work + 1000),
                          stats)
    except OverBudget:
        return best
    return second if second.measure.key() < best.measure.key() else best


def _unbeatable(found: Plan) -> bool:
    """Can no other plan have a smaller :meth:`Measure.key`? So when it never turns the base, builds nothing
    apart (no other plan nests less, nor then builds more apart) and makes one task a relation (every plan
    makes each relation between units once, a task at least)."""
    m = found.measure
    base = found.scene.base
    made = {c.index for cs in found.scene.contacts.values() for c in cs if not (c.unit in base and c.other in base)}
    return m.turns == 0 and m.depth == 0 and m.tasks <= len(made)


def _plan_of(scene: Scene, removals: list[Removal], stats: Stats) -> Plan:
    """The plan of one search's removals: its steps, tree and measure."""
    steps = steps_of(scene, removals)
    tree = assembly_tree(steps, [u for u in scene.units if u in scene.base], scene.unit_of)
    measure = Measure(_turns(steps, scene.tol.angular), sum(len(s.tasks) for s in steps), tree.depth, tree.parallel)
    return Plan(scene.model, scene, steps, tree, measure, stats)
