"""Taking products apart: interlocks named (the core and what blocks each of its units, each way), a subassembly
taken out whole when no part can leave alone, and the blocking relation kept as parts leave (the sweeps of a
tower grow as the tower, not as its square).

The interlock texts are worked from the files' geometry (examples/plan/*.yaml, their comments):

- ring-trapped: the ring (z 22..38, outer radius 10) may only go along the spindle; up it meets COLLAR2
  (z 40..45, radius 12) after 2, down COLLAR1 (z 15..20) after 2.
- hooks-roofed: each hook's lip lies on the other's body and the other's lip on its own, so each may only
  slide; X (XA x 0..10, its lip XB x 10..15 at z 10..12) sliding +x meets WALL_R (x 20.5) and Y's body YA (at
  once), -x WALL_L and Y's lip YB (at once), +y and -y only the walls (0.5 away); Y the mirror image. The
  pair, lifted together, meets the roof 0.5 above the lips.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from kr.model.loader import load_assembly, parse_assembly
from kr.plan import disassembly
from kr.plan.directions import Way
from kr.plan.disassembly import Interlocked, Stats, Stuck, disassemble
from kr.plan.planner import plan
from kr.plan.report import interlock_lines
from kr.plan.scene import scene_of
from tests.conftest import EXAMPLES

UP, DOWN = (0.0, 0.0, 1.0), (0.0, 0.0, -1.0)
PLUS_X, MINUS_X, PLUS_Y, MINUS_Y = (1.0, 0.0, 0.0), (-1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, -1.0, 0.0)


def refusal(path) -> Interlocked:
    with pytest.raises(Interlocked) as caught:
        plan(load_assembly(path))
    return caught.value


class TestInterlocks:
    """No sequence: the refusal names the interlocked units and, for each, every way it has and what is met on it."""

    def test_ring_trapped_between_shoulders(self):
        err = refusal(EXAMPLES / "plan" / "ring-trapped.yaml")
        assert err.core == ("RING",)
        assert str(err) == ("no part or subassembly can leave; interlocked: "
                            "RING: blocked +z by SHAFT (COLLAR2); -z by SHAFT (COLLAR1)")
        assert err.stuck == (Stuck("RING", ((UP, (("SHAFT", "COLLAR2"),)), (DOWN, (("SHAFT", "COLLAR1"),))), ()),)
        assert err.clashes == ()
        assert interlock_lines(err, "ring-trapped.yaml") == [
            "ring-trapped.yaml: no assembly sequence: RING interlocked",
            " * RING: blocked +z by SHAFT (COLLAR2); -z by SHAFT (COLLAR1)"]

    def test_hooks_under_a_roof(self):
        err = refusal(EXAMPLES / "plan" / "hooks-roofed.yaml")
        assert err.core == ("X", "Y")
        assert str(err) == (
            "no part or subassembly can leave; interlocked: "
            "X: blocked +x by BOX (WALL_R), Y (YA); +y by BOX (WALL_B); -x by BOX (WALL_L), Y (YB); "
            "-y by BOX (WALL_F) | "
            "Y: blocked +x by BOX (WALL_R), X (XB); +y by BOX (WALL_B); -x by BOX (WALL_L), X (XA); "
            "-y by BOX (WALL_F)")
        assert err.stuck == (
            Stuck("X", ((PLUS_X, (("BOX", "WALL_R"), ("Y", "YA"))), (PLUS_Y, (("BOX", "WALL_B"),)),
                        (MINUS_X, (("BOX", "WALL_L"), ("Y", "YB"))), (MINUS_Y, (("BOX", "WALL_F"),))), ()),
            Stuck("Y", ((PLUS_X, (("BOX", "WALL_R"), ("X", "XB"))), (PLUS_Y, (("BOX", "WALL_B"),)),
                        (MINUS_X, (("BOX", "WALL_L"), ("X", "XA"))), (MINUS_Y, (("BOX", "WALL_F"),))), ()))
        assert interlock_lines(err, "hooks-roofed.yaml") == [
            "hooks-roofed.yaml: no assembly sequence: X, Y interlocked",
            " * X: blocked +x by BOX (WALL_R), Y (YA); +y by BOX (WALL_B); -x by BOX (WALL_L), Y (YB); -y by BOX (WALL_F)",
            " * Y: blocked +x by BOX (WALL_R), X (XB); +y by BOX (WALL_B); -x by BOX (WALL_L), X (XA); -y by BOX (WALL_F)"]

    def test_held_by_crossed_fits(self):
        """A block on two crossed pins of a stationary frame has no way at all: held by the frame."""
        text = """
assembly: crossed
objects:
  FRAME:
    stationary: true
    parts:
      PV: {shape: cylinder, radius: 2, length: 30, pose: {xyz: [0, -5, 0]}}
      PH: {shape: cylinder, radius: 2, length: 30, pose: {xyz: [0, 5, 0], rpy: [0, 90, 0]}}
  BLOCK:
    shape: block
    size: [20, 20, 20]
    features:
      V: {kind: hole, at: [0, -5, 10], axis: [0, 0, 1], radius: 2, through: true}
      H: {kind: hole, at: [10, 5, 0], axis: [1, 0, 0], radius: 2, through: true}
relations:
  - fit: [PV.shaft, BLOCK.V]
  - fit: [PH.shaft, BLOCK.H]
"""
        with pytest.raises(Interlocked) as caught:
            plan(parse_assembly(text, "crossed.yaml"))
        err = caught.value
        assert err.core == ("BLOCK",)
        assert err.stuck == (Stuck("BLOCK", (), ("FRAME",)),)
        assert str(err) == ("no part or subassembly can leave; interlocked: "
                            "BLOCK: no way out: its relations with FRAME admit no common direction")
        assert interlock_lines(err, "crossed.yaml")[1:] == [
            " * BLOCK: no way out: its relations with FRAME admit no common direction"]


class TestSubassemblies:
    """When no unit can leave alone, the fewest units that can leave together do, and are taken apart in turn."""

    def test_hooks_lift_out_together(self):
        """hooks.yaml: neither hook lifts while the other stays and the walls stop every slide; together they lift
        out (+z), and apart (X the inside's base) Y slides out along +y, as the file's comment works it."""
        scene = scene_of(load_assembly(EXAMPLES / "plan" / "hooks.yaml"))
        for last_first in (True, False):
            (whole,) = disassemble(scene, Stats(), last_first)
            assert (whole.piece, whole.way, whole.base) == (("X", "Y"), Way(UP, True), "X")
            assert [str(c.relation) for c in whole.broken] == ["XA.bottom against FLOOR.top",
                                                               "YA.bottom against FLOOR.top"]
            (inner,) = whole.inside
            assert (inner.piece, inner.way, inner.inside) == (("Y",), Way(PLUS_Y, False), ())
            assert sorted(str(c.relation) for c in inner.broken) == ["XB.bottom against YA.top",
                                                                      "YB.bottom against XA.top"]

    def test_the_sets_tried_are_counted(self):
        scene = scene_of(load_assembly(EXAMPLES / "plan" / "hooks.yaml"))
        stats = Stats()
        disassemble(scene, stats)
        assert stats.sets == 1


def tower(n: int, top_first: bool = False) -> str:
    """``n`` blocks stacked on a floor, each against the one below; listed bottom up (or top down)."""
    names = [f"B{i}" for i in range(1, n + 1)]
    lines = ["assembly: tower", "objects:",
             "  FLOOR: {shape: block, size: [40, 40, 10], pose: {xyz: [0, 0, -5]}, stationary: true}"]
    for name in reversed(names) if top_first else names:
        lines.append(f"  {name}: {{shape: block, size: [10, 10, 4], pose: {{xyz: [0, 0, {4 * int(name[1:]) - 2}]}}}}")
    lines.append("relations:")
    lines += [f"  - against: [{name}.bottom, {below}.top]" for name, below in zip(names, ["FLOOR"] + names[:-1], strict=True)]
    return "\n".join(lines) + "\n"


class TestBlockingKept:
    """Each piece's blockers along a way are swept once and kept: a tower of n blocks costs n sweeps a search,
    whichever end of the tower the search starts from (counts, not times)."""

    @pytest.mark.parametrize("top_first", [False, True], ids=["bottom up", "top down"])
    @pytest.mark.parametrize("last_first", [True, False], ids=["last first", "first first"])
    def test_one_sweep_a_block(self, top_first, last_first):
        counts = []
        for n in (4, 8, 16, 32):
            stats = Stats()
            removals = disassemble(scene_of(parse_assembly(tower(n, top_first), "tower.yaml")), stats, last_first)
            assert [r.piece[0] for r in removals] == [f"B{i}" for i in range(n, 0, -1)]  # top down, each lifted
            assert all(r.way == Way(UP, True) for r in removals)
            counts.append((stats.sweeps, stats.per_step))
        assert [c for c, _ in counts] == [4, 8, 16, 32]
        # The sweeps made before each removal grow by one at most.
        for _, per_step in counts:
            assert all(0 <= b - a <= 1 for a, b in zip([0] + per_step, per_step, strict=False))

    def test_an_unbeatable_plan_is_one_search(self):
        """A tower's first plan never turns the base and makes one task a relation: no second search (n sweeps)."""
        for n in (4, 16):
            assert plan(parse_assembly(tower(n), "tower.yaml")).stats.sweeps == n

    def test_relations_between_base_units_are_not_counted(self):
        """The washer's file has 4 relations, one between two stationary bodies, which no step makes: its plan
        of 4 tasks (a leading move among them) is not taken as one task a relation, so both searches run."""
        model = load_assembly(CASES / "washer.yaml")
        first = Stats()
        disassemble(scene_of(model), first)
        found = plan(model)
        assert found.measure.tasks == 4 and len(model.relations) == 4
        assert found.stats.sweeps == 2 * first.sweeps

    def test_a_plan_that_turns_is_two_searches(self):
        """Fig. 8's first plan turns the base once: the second search (first in the file first) is made too,
        sweeping as much again."""
        model = load_assembly(EXAMPLES / "fig08.yaml")
        first = Stats()
        disassemble(scene_of(model), first)
        found = plan(model)
        assert found.measure.turns == 1
        assert found.stats.sweeps == 2 * first.sweeps


CASES = Path(__file__).resolve().parent / "cases"

class TestWithoutRelations:
    """Parts held by no relation: they leave along their own axes too, and touching ones are tried together."""

    def test_a_turned_block_leaves_along_its_own_axis(self):
        """No world axis lets the block out of the turned tunnel; its own x axis does."""
        (removal,) = disassemble(scene_of(load_assembly(CASES / "turned-in-a-tunnel.yaml")))
        c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
        assert removal.piece == ("BLOCK",)
        assert any(abs(removal.way.d[0] - k * c) < 1e-9 and abs(removal.way.d[1] - k * s) < 1e-9 for k in (1, -1))

    def test_touching_hooks_leave_together(self):
        """The hooks' lips lie on each other's bodies with no relation: X + Y leaves whole, then Y slides out."""
        (removal,) = disassemble(scene_of(load_assembly(CASES / "hooks-unrelated.yaml")))
        assert removal.piece == ("X", "Y") and removal.way.d == UP
        assert [r.piece for r in removal.inside] == [("Y",)]


class TestThroughTheFitsPartner:
    """A piece goes in by its fit: the body holding its shaft (or hole) passes into the partner's, as the drivers
    let it, and nothing else does."""

    def test_a_tenons_block_does_not_pass_through_the_plate(self):
        """A block whose tenon (a feature) is in a plate's hole may overlap the plate where it is, but not more:
        under a roof it is interlocked, blocked up by the roof and down by the plate (it went through before)."""
        err = refusal(CASES / "tenon-under-a-roof.yaml")
        assert err.core == ("BLOCK",)
        (stuck,) = err.stuck
        assert {d: tuple(u for u, _ in here) for d, here in stuck.blocked} == {UP: ("ROOF",), DOWN: ("PLATE",)}

    def test_a_collar_does_not_pass_through_the_plate(self):
        """A pin (a shank through a plate, a wide collar 3 below it) is drawn up only as far as the collar lets it:
        it leaves downwards, the shank pushed on through the hole."""
        (removal,) = disassemble(scene_of(load_assembly(CASES / "collared-pin.yaml")))
        assert (removal.piece, removal.way.d) == (("PIN",), DOWN)

    def test_a_blind_hole_is_not_pushed_through(self):
        """A peg in a blind hole, a roof 3 above it: it cannot be drawn out, nor pushed on through the hole's
        bottom: interlocked, blocked up by the roof."""
        with pytest.raises(Interlocked) as caught:
            plan(load_assembly(CASES / "blind-under-a-roof.yaml"))
        assert caught.value.core == ("PEG",)
        assert caught.value.stuck == (Stuck("PEG", ((UP, (("BASE", "ROOF"),)),), ()),)


def boxed_hooks(k: int) -> str:
    """``k`` pairs of the hooks of examples/plan/hooks.yaml, each pair in its own compartment of one box."""
    lines = ["assembly: boxed-hooks", "objects:", "  BOX:", "    stationary: true", "    parts:",
             f"      FLOOR: {{shape: block, size: [{26 * k + 10}, 30, 5], pose: {{xyz: [{13 * k - 3}, 5, -2.5]}}}}"]
    relations = ["relations:"]
    for i in range(k):
        x = 26 * i
        lines += [f"      L{i}: {{shape: block, size: [2.5, 16, 15], pose: {{xyz: [{x - 1.75}, 5, 7.5]}}}}",
                  f"      R{i}: {{shape: block, size: [2.5, 16, 15], pose: {{xyz: [{x + 21.75}, 5, 7.5]}}}}",
                  f"      F{i}: {{shape: block, size: [21, 2.5, 15], pose: {{xyz: [{x + 10}, -1.75, 7.5]}}}}",
                  f"      K{i}: {{shape: block, size: [21, 2.5, 15], pose: {{xyz: [{x + 10}, 11.75, 7.5]}}}}"]
    for i in range(k):
        x = 26 * i
        lines += [f"  X{i}:", "    parts:",
                  f"      XA{i}: {{shape: block, size: [10, 10, 10], pose: {{xyz: [{x + 5}, 5, 5]}}}}",
                  f"      XB{i}: {{shape: block, size: [5, 10, 2], pose: {{xyz: [{x + 12.5}, 5, 11]}}}}",
                  f"  Y{i}:", "    parts:",
                  f"      YA{i}: {{shape: block, size: [10, 10, 10], pose: {{xyz: [{x + 15}, 5, 5]}}}}",
                  f"      YB{i}: {{shape: block, size: [5, 10, 2], pose: {{xyz: [{x + 7.5}, 5, 11]}}}}"]
        relations += [f"  - against: [XA{i}.bottom, FLOOR.top]", f"  - against: [YA{i}.bottom, FLOOR.top]",
                      f"  - against: [XB{i}.bottom, YA{i}.top]", f"  - against: [YB{i}.bottom, XA{i}.top]"]
    return "\n".join(lines + relations) + "\n"


class TestTheBudgetOfSets:
    """MAX_SETS bounds the subassemblies tried each time the search is stuck, not in all."""

    def test_each_search_alone(self):
        """Two boxed pairs of hooks: each search takes out a pair at a time, trying one set for each."""
        scene = scene_of(parse_assembly(boxed_hooks(2), "boxed-hooks.yaml"))
        for last_first in (True, False):
            stats = Stats()
            assert [r.piece for r in disassemble(scene, stats, last_first)] in (
                [("X0", "Y0"), ("X1", "Y1")], [("X1", "Y1"), ("X0", "Y0")])
            assert stats.sets == 2

    def test_each_stuck_point_has_the_whole_budget(self, monkeypatch):
        """With a budget of one set, three boxed pairs still come apart: each time a search is stuck it tries
        one set, which leaves. (At the real budget, 256, 260 boxed pairs gave up at the end when the budget
        was the search's.)"""
        monkeypatch.setattr(disassembly, "MAX_SETS", 1)
        p = plan(parse_assembly(boxed_hooks(3), "boxed-hooks.yaml"))
        assert len(p.steps) == 6 and p.stats.sets == 6  # both searches, a set each time they are stuck
