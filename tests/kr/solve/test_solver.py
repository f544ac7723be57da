"""kr.solve.solver: units, loops, the anchors, the clashes of each kind, least motion (hand-worked)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from kr.model.loader import parse_assembly
from kr.solve.solver import solve
from kr.solve.units import FIXED, GIVEN, ROUGH, UNKNOWN, units_of

EXAMPLES = Path(__file__).resolve().parents[3] / "examples"


def lenient(text: str):
    return parse_assembly(text, "t.yaml", relations_must_hold=False)


FLOOR = "  FLOOR: {shape: block, size: [100, 100, 10], pose: {xyz: [0, 0, -5]}, stationary: true}\n"


def test_units_join_attached_objects_and_rigid_assemblies():
    model = lenient("assembly: u\nobjects:\n" + FLOOR + """\
  A: {shape: block, size: [2, 2, 2], pose: {xyz: [0, 0, 1]}}
  B: {shape: block, size: [2, 2, 2], pose: {xyz: [0, 0, 3], rough: true}}
  C: {shape: block, size: [2, 2, 2], pose: solve}
  R:
    rigid: true
    parts:
      P: {shape: block, size: [1, 1, 1]}
      Q: {shape: block, size: [1, 1, 1], pose: {xyz: [2, 0, 0]}}
relations:
  - attached: [A, B]
  - attached: [A, C]
""")
    units = units_of(model)
    assert {n: (u.objects, u.state) for n, u in units.units.items()} == {
        "FLOOR": (("FLOOR",), FIXED), "A": (("A", "B"), ROUGH), "C": (("C",), UNKNOWN),
        "R": (("R", "P", "Q"), GIVEN)}


def test_a_rough_block_comes_straight_down_and_keeps_its_slide_and_turn():
    # Least motion: only the lift the relation needs, not the slide or turn it leaves free.
    model = lenient("assembly: r\nobjects:\n" + FLOOR
                    + "  B: {shape: block, size: [10, 10, 10], pose: {xyz: [7, -3, 5.2], rpy: [0, 0, 30], rough: true}}\n"
                    + "relations:\n  - against: [B.bottom, FLOOR.top]\n")
    solution = solve(model)
    assert solution.ok and solution.moved == ("B",)
    pose = solution.model.body2world["B"]
    assert np.allclose(pose[:3, 3], [7, -3, 5]) and np.allclose(pose[:3, :3], model.body2world["B"][:3, :3])
    assert solution.freedom("B").code == "TPR"


def test_the_piston_closes_its_loop_from_no_poses():
    text = (EXAMPLES / "piston.yaml").read_text()
    for name in ("PISTON", "ROD", "CRANK"):
        start = text.index(f"  {name}:")
        pose = text.index("pose:", start)
        end = text.index("\n", pose)
        text = text[:pose] + "pose: solve" + text[end:]
    solution = solve(lenient(text))
    assert solution.ok and set(solution.placed) == {"PISTON", "ROD", "CRANK"}
    assert not solution.clashes


def test_a_part_of_the_graph_with_no_anchor_keeps_its_first_unit():
    model = lenient("assembly: a\nobjects:\n"
                    "  A: {shape: block, size: [10, 10, 10], pose: solve}\n"
                    "  B: {shape: block, size: [10, 10, 10], pose: solve}\n"
                    "relations:\n  - against: [B.bottom, A.top]\n")
    solution = solve(model)
    assert solution.ok and solution.anchored == ("A",) and solution.placed == ("B",)
    assert np.allclose(solution.model.body2world["A"], np.eye(4))
    assert np.allclose(solution.model.body2world["B"][:3, 3], [0, 0, 10])


def test_a_four_bar_that_cannot_reach_names_its_loop():
    # Ground pins 100 apart, two cranks of 20 and a coupler of 20: the loop cannot close.
    def link(name: str, holes: str) -> str:
        return f"  {name}:\n    shape: block\n    size: [30, 4, 4]\n    pose: solve\n    features:\n{holes}"

    text = ("assembly: four-bar\nobjects:\n"
            "  G:\n    shape: block\n    size: [140, 10, 10]\n    stationary: true\n    features:\n"
            "      P1: {kind: shaft, at: [-50, 0, 9], axis: [0, 0, 1], radius: 1, length: 4}\n"
            "      P2: {kind: shaft, at: [50, 0, 9], axis: [0, 0, 1], radius: 1, length: 4}\n"
            + link("L1", "      H1: {kind: hole, at: [-10, 0, -2], axis: [0, 0, -1], radius: 1, depth: 4, through: true}\n"
                         "      S1: {kind: shaft, at: [10, 0, 6], axis: [0, 0, 1], radius: 1, length: 4}\n")
            + link("L2", "      H1: {kind: hole, at: [-10, 0, -2], axis: [0, 0, -1], radius: 1, depth: 4, through: true}\n"
                         "      H2: {kind: hole, at: [10, 0, -2], axis: [0, 0, -1], radius: 1, depth: 4, through: true}\n")
            + link("L3", "      H1: {kind: hole, at: [-10, 0, -2], axis: [0, 0, -1], radius: 1, depth: 4, through: true}\n"
                         "      S1: {kind: shaft, at: [10, 0, 6], axis: [0, 0, 1], radius: 1, length: 4}\n")
            + "relations:\n  - fit: [G.P1, L1.H1]\n  - fit: [L1.S1, L2.H1]\n  - fit: [G.P2, L3.H1]\n"
              "  - fit: [L3.S1, L2.H2]\n")
    solution = solve(lenient(text))
    assert not solution.ok
    (clash,) = solution.clashes
    assert clash.why == "together" and clash.loop
    assert set(clash.units) == {"G", "L1", "L2", "L3"} and len(clash.relations) == 4


def test_a_relation_inside_a_rigid_assembly_that_does_not_hold_is_a_clash_of_its_own():
    model = lenient("assembly: r\nobjects:\n" + """\
  R:
    rigid: true
    parts:
      P: {shape: block, size: [2, 2, 2]}
      Q: {shape: block, size: [2, 2, 2], pose: {xyz: [0, 0, 3]}}
relations:
  - against: [Q.bottom, P.top]
""")
    solution = solve(model)
    (clash,) = solution.clashes
    assert clash.why == "rigid" and clash.misses == (("faces are 1 apart (must touch)",),)


def test_a_relation_no_pose_can_make_hold_is_a_clash_of_its_own():
    # Built in code (the loader refuses it in a file): a shaft grown past its hole.
    model = lenient((EXAMPLES / "solve" / "offset-pins.yaml").read_text().replace("at: [11, 0, 13]",
                                                                                  "at: [10, 0, 13]")
                    .replace("at: [-11, 0, 13]", "at: [-10, 0, 13]"))
    assert solve(model).ok
    base = model.objects["BASE"]
    grown = replace(base, features={**base.features, "P1": replace(base.features["P1"], radius=3.0)})
    solution = solve(replace(model, objects={**model.objects, "BASE": grown}))
    assert [c.why for c in solution.clashes][:1] == ["sizes"]


CASES = Path(__file__).resolve().parent / "cases"


def test_a_given_pose_stays_when_the_loop_closes_without_it():
    """The crank is given at 60 degrees: the coupler and rocker are placed, the crank is not moved."""
    model = lenient((CASES / "fourbar.yaml").read_text())
    solution = solve(model)
    assert solution.ok and set(solution.placed) == {"COUPLER", "ROCKER"} and solution.moved == ()
    assert np.array_equal(solution.model.body2world["CRANK"], model.body2world["CRANK"])


def test_a_given_pose_moves_only_when_nothing_else_closes_the_loop():
    # A rocker of 3 (pins 1.5 either side of its middle) cannot reach with the crank at 60
    # degrees: the crank turns, and is reported moved.
    text = (CASES / "fourbar.yaml").read_text().replace("size: [38, 8, 4]", "size: [8, 8, 4]").replace(
        "at: [-15, 0, -2]", "at: [-1.5, 0, -2]").replace("at: [15, 0, 6]", "at: [1.5, 0, 6]")
    solution = solve(lenient(text))
    assert solution.ok and solution.moved == ("CRANK",)


def test_each_relation_of_a_clash_is_needed_even_if_a_half_turn_makes_it_hold():
    """Either fit alone holds (the second with the shaft turned a half turn): the clash names both."""
    solution = solve(lenient((CASES / "opposite-holes.yaml").read_text()))
    (clash,) = solution.clashes
    assert [str(solution.model.relations[i]) for i in clash.relations] == [
        "SHAFT.shaft fits W1.B (circular)", "SHAFT.shaft fits W2.B (circular)"]


def test_what_a_body_can_still_do_counts_what_is_attached_to_it():
    model = lenient("assembly: a\nobjects:\n" + FLOOR
                    + "  A: {shape: block, size: [20, 20, 20], pose: solve}\n"
                      "  B: {shape: block, size: [4, 4, 4], pose: solve}\n"
                      "relations:\n  - attached: [A, FLOOR]\n  - against: [B.bottom, FLOOR.top]\n")
    solution = solve(model)
    assert solution.freedom("A").code == "STATIONARY" and solution.freedom("B").code == "TPR"


def test_a_pose_placed_at_the_identity_is_written_as_one():
    model = lenient("assembly: a\nobjects:\n" + FLOOR + "  B: {shape: block, size: [4, 4, 10], pose: solve}\n"
                    "relations:\n  - against: [B.bottom, FLOOR.top]\n")
    solution = solve(model)
    assert solution.ok and solution.model.objects["B"].pose_written == {"xyz": [0, 0, 5]}
    anchored = solve(lenient("assembly: a\nobjects:\n  B: {shape: block, size: [4, 4, 10], pose: solve}\n"))
    assert anchored.model.objects["B"].pose_written == {"xyz": [0, 0, 0]}
