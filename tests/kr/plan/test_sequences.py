"""Sequences worked by hand: the bolted joint and the gearbox as their tasks leave them, and the paper's Fig. 17
stack as its file gives it.

Each is worked from the file's geometry and comments: which unit can leave first along which way (a search takes
the last unit in the file first, lifting before sliding, upwards first, the previous way first; plan() also
searches from the first unit and keeps that plan only if it turns the base less or takes fewer tasks), then the
building order is the reverse, each step coming against the way its piece left and making the relations it broke,
fits first. The distances a part waits at are the layout's and not checked here; the depths are the files' own.
"""

from __future__ import annotations

import numpy as np

from kr.model.loader import load_assembly
from kr.model.tasks import Move
from kr.model.writer import task_to_yaml
from kr.plan.directions import direction_text
from kr.plan.planner import Measure, plan
from tests.conftest import EXAMPLES
from tests.kr.solve.helpers import assembled


def task_form(task) -> object:
    """A task as the file writes it; a move by its object, its with and its direction (not its length)."""
    if isinstance(task, Move):
        by = np.asarray(task.by)[:3, 3]
        return ("move", task.object, task.with_, direction_text(by / np.linalg.norm(by)))
    return task_to_yaml(task)


def steps_of(p) -> list[tuple]:
    return [(s.piece, direction_text(s.approach), [str(r) for r in s.makes], [task_form(t) for t in s.tasks])
            for s in p.steps]


def test_bolted_joint():
    """Taken apart: the nut first (last in the file; it leaves downwards, off the shank's tip and away from the
    base's underside), then the bolt (its head on the top plate leaves it only upwards, out of both plates),
    then the top plate, lifted. Built: the plate down onto the base, the bolt down through both plates to the
    depths its tasks left it at (its tip 40 below the top plate's mouth, 30 below the base's) with its head
    then on the plate, the nut up onto the tip (its hole moving) to 20 and against the base's underside."""
    p = plan(assembled(EXAMPLES / "bolted-joint.yaml"))
    assert p.base == ("BASE",)
    assert steps_of(p) == [
        (("TOP",), "-z", ["TOP.bottom against BASE.top"],
         [{"establish-against": ["TOP.bottom", "BASE.top"]}]),
        (("BOLT",), "-z", ["SHANK.shaft fits TOP.H (circular)", "SHANK.shaft fits BASE.H (circular)",
                           "HEAD.bottom against TOP.top"],
         [{"insert": {"shaft": "SHANK.shaft", "hole": "TOP.H", "depth": 40}},
          {"insert": {"shaft": "SHANK.shaft", "hole": "BASE.H", "depth": 30}},
          {"establish-against": ["HEAD.bottom", "TOP.top"]}]),
        (("NUT",), "+z", ["SHANK.shaft fits NUT.H (circular)", "NUT.top against BASE.bottom"],
         [{"insert": {"shaft": "SHANK.shaft", "hole": "NUT.H", "depth": 20, "moving": "hole"}},
          {"establish-against": ["NUT.top", "BASE.bottom"]}]),
    ]
    assert p.measure == Measure(turns=1, tasks=6, depth=0, parallel=0)


def test_gearbox():
    """Taken apart along the shaft's axis, every part to the right (+x), the previous way first: the gear off
    the shaft's and the key's right ends, the key drawn out of its keyway, the shaft drawn out through the right
    bearing, the right bearing pushed on out through its wall's bore, the left bearing across the housing and out
    through the right wall's bore (its radius, 11, is the bore's). Built: everything comes from the right (-x),
    no turn, each insert to the depth the file's tasks gave."""
    p = plan(assembled(EXAMPLES / "gearbox.yaml"))
    assert p.base == ("HOUSING",)
    assert steps_of(p) == [
        (("BRG1",), "-x", ["BRG1.shaft fits WALL1.B (circular)"],
         [{"insert": {"shaft": "BRG1.shaft", "hole": "WALL1.B", "depth": 10}}]),
        (("BRG2",), "-x", ["BRG2.shaft fits WALL2.B (circular)"],
         [{"insert": {"shaft": "BRG2.shaft", "hole": "WALL2.B", "depth": 10}}]),
        (("SHAFT",), "-x", ["SHAFT.shaft fits BRG2.H (circular)", "SHAFT.shaft fits BRG1.H (circular)"],
         [{"insert": {"shaft": "SHAFT.shaft", "hole": "BRG2.H", "depth": 90}},
          {"insert": {"shaft": "SHAFT.shaft", "hole": "BRG1.H", "depth": 10}}]),
        (("KEY",), "-x", ["KEY.S fits SHAFT.K (key)"],
         [{"insert": {"shaft": "KEY.S", "hole": "SHAFT.K", "depth": 22}}]),
        (("GEAR",), "-x", ["SHAFT.S2 fits GEAR.H (circular)", "KEY.S2 fits GEAR.K (key)"],
         [{"insert": {"shaft": "SHAFT.S2", "hole": "GEAR.H", "depth": 20, "moving": "hole"}},
          {"insert": {"shaft": "KEY.S2", "hole": "GEAR.K", "depth": 18, "moving": "hole"}}]),
    ]
    assert p.measure == Measure(turns=0, tasks=7, depth=0, parallel=0)


def test_fig17_stack():
    """Nothing is stationary, so the file's first body, the post B4, is the base. Taken apart from the top: B3
    off B1, B1 off the plank, the plank off both posts, then B5, which touches nothing left (up, as a free body
    goes first). Built: B5 put in its place (a move, no relation), the plank down onto both posts, B1, B3."""
    p = plan(load_assembly(EXAMPLES / "fig17.yaml"))
    assert p.base == ("B4",)
    assert steps_of(p) == [
        (("B5",), "-z", [], [("move", "B5", (), "-z")]),
        (("B2",), "-z", ["B2.bottom against B4.top", "B2.bottom against B5.top"],
         [{"establish-against": ["B2.bottom", "B4.top"]}, {"establish-against": ["B2.bottom", "B5.top"]}]),
        (("B1",), "-z", ["B1.bottom against B2.top"], [{"establish-against": ["B1.bottom", "B2.top"]}]),
        (("B3",), "-z", ["B3.bottom against B1.top"], [{"establish-against": ["B3.bottom", "B1.top"]}]),
    ]
    assert p.measure == Measure(turns=0, tasks=5, depth=0, parallel=0)


def test_hooks_with_a_subassembly():
    """examples/plan/hooks.yaml, as its comment works it: Y comes -y onto X, which waits apart (the subassembly
    X + Y is built first, in the air), then X + Y comes -z into the box: a move of X with Y, then the two
    againsts on the floor."""
    p = plan(load_assembly(EXAMPLES / "plan" / "hooks.yaml"))
    assert steps_of(p) == [
        (("Y",), "-y", ["XB.bottom against YA.top", "YB.bottom against XA.top"],
         [("move", "Y", (), "-y"), {"establish-against": ["YA.top", "XB.bottom"]},
          {"establish-against": ["YB.bottom", "XA.top"]}]),
        (("X", "Y"), "-z", ["XA.bottom against FLOOR.top", "YA.bottom against FLOOR.top"],
         [("move", "X", ("Y",), "-z"), {"establish-against": ["XA.bottom", "FLOOR.top"]},
          {"establish-against": ["YA.bottom", "FLOOR.top"]}]),
    ]
    assert [s.within for s in p.steps] == [2, None]
    assert p.measure == Measure(turns=0, tasks=6, depth=1, parallel=1)


def test_bolted_joint_lying_apart():
    """The bolted joint's file as given lies apart (no relation yet): each part is only put in its place, so every
    step is a move that makes nothing."""
    p = plan(load_assembly(EXAMPLES / "bolted-joint.yaml"))
    assert [s.piece for s in p.steps] == [("TOP",), ("BOLT",), ("NUT",)]
    assert all(s.makes == () for s in p.steps)
    assert all(isinstance(t, Move) for s in p.steps for t in s.tasks)
