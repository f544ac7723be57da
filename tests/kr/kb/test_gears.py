"""Gears and belts: read and checked at load, mapped to a mesh on both bodies, coupled motions, geared moves."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.dof.twists import exact_simplify
from kr.errors import LoadError
from kr.geometry.gears import MeshError, mesh_of
from kr.geometry.tolerance import DEFAULT
from kr.kb.domain import world_constraints
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly, parse_task
from kr.model.writer import dump_assembly
from kr.motion.drivers import Outcome, run_task

PAIR = """\
assembly: pair
objects:
  PLATE: {{shape: block, size: [100, 40, 10], stationary: true}}
  G1: {{shape: cylinder, radius: 20, length: 10, pose: {{xyz: [0, 0, 10]}}}}
  G2: {{shape: cylinder, radius: 10, length: 10, pose: {{xyz: [30, 0, 10]{flip}}}}}
relations:
  - joint: {{kind: revolute, bodies: [PLATE, G1], origin: [0, 0, 5], axis: [0, 0, 1]{limits1}}}
  - joint: {{kind: revolute, bodies: [PLATE, G2], origin: [30, 0, 5], axis: [0, 0, 1]{limits2}}}
  - {kind}: {{a: {a}, b: G2, ratio: {ratio}}}
"""


def pair(kind: str = "gear", ratio: float = 2, a: str = "G1", flip: str = "", limits1: str = "",
         limits2: str = "") -> str:
    return PAIR.format(kind=kind, ratio=ratio, a=a, flip=flip, limits1=limits1, limits2=limits2)


def move(kb: KnowledgeBase, body: str, by: dict) -> Outcome:
    return run_task(kb, parse_task({"move": {"object": body, "by": by}}, kb.model))


def turn(kb: KnowledgeBase, body: str, degrees: float, about: tuple[float, float, float]) -> str:
    return move(kb, body, {"rotate": {"axis": [0, 0, 1], "angle": degrees, "about": list(about)}}).status


def angle_about_z(pose: np.ndarray) -> float:
    return math.degrees(math.atan2(pose[1, 0], pose[0, 0]))


# -- the mesh's geometry -----------------------------------------------------------------


def test_a_gears_pitch_point_is_where_the_rims_move_alike():
    mesh = mesh_of(((0.0, 0.0, 0.0), (0.0, 0.0, 1.0)), ((30.0, 0.0, 5.0), (0.0, 0.0, -1.0)), -2.0, DEFAULT)
    assert mesh.point == pytest.approx((20.0, 0.0, 0.0)) and mesh.parallel and mesh.spacing == 30.0
    assert abs(mesh.normal[1]) == pytest.approx(1.0)
    belt = mesh_of(((0.0, 0.0, 0.0), (0.0, 0.0, 1.0)), ((-100.0, 0.0, 0.0), (0.0, 0.0, 1.0)), 0.5, DEFAULT)
    assert belt.point == pytest.approx((100.0, 0.0, 0.0))  # outside: both turn the same way


def test_bevel_gears_pitch_point_is_level_with_the_first():
    mesh = mesh_of(((-30.0, 0.0, 0.0), (1.0, 0.0, 0.0)), ((0.0, -40.0, 0.0), (0.0, 1.0, 0.0)), -0.5, DEFAULT)
    assert mesh.point == pytest.approx((-30.0, -15.0, 0.0)) and not mesh.parallel
    assert mesh.spacing == pytest.approx(math.pi / 2)


@pytest.mark.parametrize("b, factor, words", [
    (((0.0, 0.0, 3.0), (0.0, 0.0, 1.0)), -1.0, "the same line"),
    (((30.0, 0.0, 0.0), (0.0, 0.0, 1.0)), 1.0, "at a ratio of 1"),
    (((0.0, 30.0, 10.0), (1.0, 0.0, 0.0)), -1.0, "neither meet nor are parallel"),
    (((0.0, 0.0, 0.0), (1.0, 0.0, 0.0)), -1.0, "meet at a's own point"),
])
def test_axes_no_mesh_joins_are_refused_saying_why(b, factor, words):
    with pytest.raises(MeshError, match=words):
        mesh_of(((0.0, 0.0, 0.0), (0.0, 0.0, 1.0)), b, factor, DEFAULT)


# -- load and save -----------------------------------------------------------------------


def test_a_gear_loads_and_is_written_back_as_written():
    model = parse_assembly(pair(), "p.yaml")
    gear = model.relations[-1]
    assert (gear.kind, gear.first, gear.second, gear.ratio) == ("gear", "G1.side", "G2.side", 2.0)
    assert "- gear: {a: G1, b: G2, ratio: 2}" in dump_assembly(model)
    shafted = parse_assembly(pair(a="G1.shaft"), "p.yaml")
    assert "- gear: {a: G1.shaft, b: G2, ratio: 2}" in dump_assembly(shafted)


@pytest.mark.parametrize("text, place, words", [
    (pair().replace("xyz: [30, 0, 10]", "xyz: [0, 0, 30]"), "9:11", "the same line"),
    (pair(kind="belt", ratio=1), "9:11", "at a ratio of 1"),
    (pair(ratio=0), "9:33", "expected the ratio to be a ratio from -1e6 to 1e6"),
    (pair(a="PLATE"), "9:15", "no cylinder"),
    (pair(a="G1.top"), "9:15", "expected a to have an axis"),
    (pair().replace("ratio: 2}", "ratio: 2, teeth: 3}"), "9:36", "unknown key 'teeth'"),
    (pair().replace(", ratio: 2}", "}"), "9:11", "missing key 'ratio'"),
])
def test_a_bad_gear_is_refused_at_its_place(text, place, words):
    with pytest.raises(LoadError) as err:
        parse_assembly(text, "p.yaml")
    message = str(err.value)
    assert f"p.yaml:{place}:" in message and words in message, message


# -- what the bodies can do --------------------------------------------------------------


def test_each_geared_body_alone_is_fix_as_the_exact_reference_says():
    kb = KnowledgeBase.from_text(pair(), "p.yaml")
    for body in ("G1", "G2"):
        assert kb.dof(body).result.code == "FIX"
        assert exact_simplify(world_constraints(kb.net, frozenset({body}))).code == "FIX"


@pytest.mark.parametrize("kind, sense", [("gear", -1.0), ("belt", 1.0)])
def test_the_pair_turns_together_by_the_ratio(kind, sense):
    kb = KnowledgeBase.from_text(pair(kind=kind, ratio=2), "p.yaml")
    (motion,) = kb.coupled(["G1", "G2"])
    assert motion["G1"] == pytest.approx([0, 0, 1, 0, 0, 0], abs=1e-9)
    # turning about z through (30, 0, 0): (w, p x w)
    w = 2.0 * sense
    assert motion["G2"] == pytest.approx([0, 0, w, 0, -30.0 * w, 0], abs=1e-9)
    assert kb.coupled(["G1"]) == [] and kb.train("G1") == [frozenset({"G1"}), frozenset({"G2"})]


def test_a_flipped_cylinder_changes_no_sense():
    """The senses are compared with the axes pointing the same way, however the cylinders were posed."""
    kb = KnowledgeBase.from_text(pair(flip=", rpy: [180, 0, 0]"), "p.yaml")
    (motion,) = kb.coupled(["G1", "G2"])
    assert motion["G2"][2] == pytest.approx(-2.0)


# -- geared moves --------------------------------------------------------------------------


def test_turning_one_gear_turns_the_other_and_its_joint():
    kb = KnowledgeBase.from_text(pair(), "p.yaml")
    assert turn(kb, "G1", 30, (0, 0, 0)) == "done"
    assert angle_about_z(kb.pose("G2")) == pytest.approx(-60.0)
    assert kb.pose("G2")[:3, 3] == pytest.approx([30, 0, 10])
    assert kb.net.get1("joint:PLATE:G2", "turn") == math.radians(-60.0)  # exactly: the ratio's product
    assert all(kb.relation_misses(rel) == [] for rel in kb.relations())
    saved = dump_assembly(kb.to_model(()))
    assert "value: -60}" in saved and "value: 30}" in saved
    parse_assembly(saved, "saved.yaml")


def test_a_follower_past_its_limit_refuses_and_nothing_moves():
    kb = KnowledgeBase.from_text(pair(limits2=", limits: [-45, 45]"), "p.yaml")
    before = {body: kb.pose(body) for body in ("G1", "G2")}
    outcome = move(kb, "G1", {"rotate": {"axis": [0, 0, 1], "angle": 30, "about": [0, 0, 0]}})
    assert outcome.status == "refused"
    assert "revolute joint PLATE G2" in str(outcome.reason) and "-45 deg" in str(outcome.reason)
    for body, pose in before.items():
        assert np.array_equal(kb.pose(body), pose)
    assert kb.net.get1("joint:PLATE:G1", "turn") == 0.0


@settings(max_examples=20, deadline=None)
@given(kind=st.sampled_from(["gear", "belt"]),
       ratio=st.sampled_from([0.25, 0.5, 1.5, 2.0, 3.0, -0.5, -2.0]),
       degrees=st.floats(-170.0, 170.0).filter(lambda d: abs(d) > 1.0))
def test_after_a_geared_move_the_ratio_and_every_relation_hold(kind, ratio, degrees):
    kb = KnowledgeBase.from_text(pair(kind=kind, ratio=ratio), "p.yaml")
    assert turn(kb, "G1", degrees, (0, 0, 0)) == "done"
    factor = ratio * (-1.0 if kind == "gear" else 1.0)
    expected = math.remainder(math.radians(degrees * factor), 2.0 * math.pi)
    got = math.radians(angle_about_z(kb.pose("G2")))
    assert math.remainder(got - expected, 2.0 * math.pi) == pytest.approx(0.0, abs=1e-9)
    assert kb.net.get1("joint:PLATE:G2", "turn") == pytest.approx(math.radians(degrees) * factor, rel=1e-12)
    assert all(kb.relation_misses(rel) == [] for rel in kb.relations())


def test_a_gear_broken_by_moving_its_partner_away_is_refused():
    """A free gear may slide along the line of centres as far as the mesh constraint goes; the spacing stops it."""
    text = pair().replace("  - joint: {kind: revolute, bodies: [PLATE, G2], origin: [30, 0, 5], axis: [0, 0, 1]}\n",
                          "")
    kb = KnowledgeBase.from_text(text, "p.yaml")
    outcome = move(kb, "G2", {"xyz": [5, 0, 0]})
    assert outcome.status == "refused" and "gear" in str(outcome.reason) and "apart" in str(outcome.reason)


def test_gears_that_also_slide_show_the_turn_and_the_slide_apart():
    """On circular fits each wheel may slide along its axis too: the coupled turn, then the relative slide."""
    text = pair().replace("kind: revolute", "kind: cylindrical")
    kb = KnowledgeBase.from_text(text, "p.yaml")
    assert kb.dof(["G1", "G2"]).result.code == "TL"  # both slide together along z
    turn_motion, slide_motion = kb.coupled(["G1", "G2"])
    assert turn_motion["G1"] == pytest.approx([0, 0, 1, 0, 0, 0], abs=1e-12)
    assert turn_motion["G2"] == pytest.approx([0, 0, -2, 0, 60, 0], abs=1e-12)
    assert slide_motion["G1"] == pytest.approx([0, 0, 0, 0, 0, 1], abs=1e-12)
    assert slide_motion["G2"] == pytest.approx([0, 0, 0, 0, 0, -1], abs=1e-12)


@pytest.mark.parametrize("kind, ratio", [("belt", 0.999), ("gear", 1e6), ("gear", 1e-6), ("belt", -0.999),
                                         ("belt", 1.0011)])
def test_the_coupled_turn_is_the_ratio_at_its_extremes(kind, ratio):
    """Far pitch points (a belt near 1:1) and huge or tiny ratios: the first turns once, the second by the ratio."""
    kb = KnowledgeBase.from_text(pair(kind=kind, ratio=ratio), "p.yaml")
    (motion,) = kb.coupled(["G1", "G2"])
    w = ratio * (-1.0 if kind == "gear" else 1.0)
    assert motion["G1"] == pytest.approx([0, 0, 1, 0, 0, 0], abs=1e-9)
    assert motion["G2"][2] == pytest.approx(w, rel=1e-9)
    assert motion["G2"][4] == pytest.approx(-30.0 * w, rel=1e-9)


def test_a_belt_within_a_thousandth_of_one_to_one_is_refused():
    """Its pitch point would lie over a thousand spacings out: a belt of 0.999999 used to move one pulley alone."""
    with pytest.raises(LoadError, match="within 0.001 of it"):
        parse_assembly(pair(kind="belt", ratio=0.9995), "p.yaml")


def test_axes_nearly_parallel_mesh_at_the_ratio():
    """Just past the angular tolerance from parallel, the meeting point is far but the ratio is still 2."""
    tilt = 1.745329252e-6
    text = pair(flip=f", rpy: [0, {math.degrees(tilt)}, 0]").replace(
        "origin: [30, 0, 5], axis: [0, 0, 1]", f"origin: [30, 0, 10], axis: [{tilt}, 0, 1]")
    kb = KnowledgeBase.from_text(text, "p.yaml")
    (motion,) = kb.coupled(["G1", "G2"])
    assert float(np.linalg.norm(motion["G2"][:3])) == pytest.approx(2.0, rel=1e-6)


def test_a_gear_between_attached_bodies_is_refused():
    text = pair().replace("  - joint: {kind: revolute, bodies: [PLATE, G2], origin: [30, 0, 5], axis: [0, 0, 1]}\n",
                          "  - attached: [G1, G2]\n")
    with pytest.raises(LoadError, match="p.yaml:9:5: gear G1.side G2.side .ratio 2.: G1 and G2 are attached"):
        parse_assembly(text, "p.yaml")
