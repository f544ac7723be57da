"""rebuild_misses: the exploded program carried out and compared with the product; it sees what is wrong, a part
waiting inside another body too (which the drivers let move out)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from kr.model.loader import load_assembly, parse_assembly
from kr.plan.check import rebuild_misses, relation_key
from kr.plan.planner import plan
from tests.conftest import ROOT

HOOKS = ROOT / "examples" / "plan" / "hooks.yaml"


def _exploded():
    model = load_assembly(HOOKS)
    return model, plan(model).exploded()


def test_the_plan_of_the_hooks_rebuilds_them():
    model, exploded = _exploded()
    assert rebuild_misses(model, exploded) == []


def test_a_program_without_its_last_task_misses_that_relation():
    model, exploded = _exploded()
    short = replace(exploded, tasks=exploded.tasks[:-1])
    misses = rebuild_misses(model, short)
    assert misses == ["relation YA.bottom against FLOOR.top is not made"]


def test_a_part_left_where_it_waits_is_named_with_how_far_it_is():
    model, exploded = _exploded()
    # Without the join (and what follows it), X and Y stay where they wait, apart from the box.
    join = next(i for i, t in enumerate(exploded.tasks) if getattr(t, "with_", ()))
    misses = rebuild_misses(model, replace(exploded, tasks=exploded.tasks[:join]))
    assert any(m.startswith("X ends ") for m in misses)
    assert any(m.startswith("YA ends ") for m in misses)


def test_a_refused_task_is_named():
    model, exploded = _exploded()
    down = np.eye(4)
    down[2, 3] = -1000.0  # Y's approach sent through the floor
    moved = replace(exploded.tasks[0], by=down)
    misses = rebuild_misses(model, replace(exploded, tasks=(moved, *exploded.tasks[1:])))
    assert misses[0].startswith("task [0] move Y: move Y needs translate (0, 0, -1000), but the motion would make "
                                "YA interpenetrate FLOOR")


def test_againsts_compare_unordered_and_fits_with_their_kind():
    model = load_assembly(ROOT / "examples" / "hinge.yaml")
    against = next(r for r in model.relations if r.kind == "against")
    swapped = replace(against, first=against.second, second=against.first)
    assert relation_key(swapped) == relation_key(against)
    fit = next(r for r in model.relations if r.kind == "fit" and r.fit == "restricted")
    assert relation_key(replace(fit, fit="circular")) != relation_key(fit)


#: B on the floor; a lamp hangs above it.
PRODUCT = """\
assembly: lamp
objects:
  FLOOR: {shape: block, size: [40, 40, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  LAMP: {shape: block, size: [10, 10, 4], pose: {xyz: [0, 0, 30]}, stationary: true}
  B: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 5]}}
relations:
  - against: [B.bottom, FLOOR.top]
"""

#: The same, with B waiting 1 deep in the lamp (its top at 29, the lamp's underside at 28): moving down, B leaves
#: the overlap it starts in, which the drivers allow, and rebuilds the product.
INSIDE = PRODUCT.replace("pose: {xyz: [0, 0, 5]}", "pose: {xyz: [0, 0, 24]}").replace("""relations:
  - against: [B.bottom, FLOOR.top]
""", "") + """\
tasks:
  - establish-against: [B.bottom, FLOOR.top]
"""


def test_a_part_waiting_inside_another_body_is_named():
    misses = rebuild_misses(parse_assembly(PRODUCT, "lamp.yaml"), parse_assembly(INSIDE, "apart.yaml"))
    assert misses == ["B and LAMP interpenetrate by 1 where they wait"]


def test_a_part_waiting_clear_is_not():
    clear = INSIDE.replace("[0, 0, 24]", "[0, 0, 20]")
    assert rebuild_misses(parse_assembly(PRODUCT, "lamp.yaml"), parse_assembly(clear, "apart.yaml")) == []
