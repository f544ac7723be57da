"""Tests of the joint relation's reading (kr.model.joint_reader) and writing back (kr.model.writer)."""

from __future__ import annotations

import math

import pytest
import yaml

from kr.errors import LoadError
from kr.model.joints import JOINT_KINDS
from kr.model.loader import parse_assembly
from kr.model.writer import dump_assembly

HEAD = ("assembly: t\nobjects:\n"
        "  A: {shape: block, size: [10, 10, 10], stationary: true}\n"
        "  B: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 20]}}\n"
        "relations:\n")

#: A joint of each kind, as a file writes it.
EACH_KIND = {
    "revolute": "{kind: revolute, bodies: [A, B], origin: [0, 0, 5], axis: [0, 0, 2], limits: [-90, 90], value: 30}",
    "prismatic": "{kind: prismatic, bodies: [A, B], axis: [1, 0, 0], limits: [-5, 15], value: 2.5}",
    "cylindrical": "{kind: cylindrical, bodies: [A, B], axis: [0, 0, 1], limits: {turn: [0, 180], slide: [-1, 4]}, "
                   "value: {turn: 45, slide: 1}}",
    "planar": "{kind: planar, bodies: [A, B], origin: [0, 0, 5], axis: [0, 0, 1]}",
    "spherical": "{kind: spherical, bodies: [A, B], origin: [0, 0, 10]}",
    "screw": "{kind: screw, bodies: [A, B], axis: [0, 0, 1], pitch: 2, limits: [0, 720], value: 90}",
    "fixed": "{kind: fixed, bodies: [A, B]}",
}


def joint_file(*joints: str) -> str:
    return HEAD + "".join(f"  - joint: {j}\n" for j in joints)


def problems(text: str) -> list[str]:
    with pytest.raises(LoadError) as info:
        parse_assembly(text, "f.yaml")
    return [str(p) for p in info.value.problems]


def test_every_kind_is_read():
    assert set(EACH_KIND) == set(JOINT_KINDS)
    for kind, text in EACH_KIND.items():
        (rel,) = parse_assembly(joint_file(text), "f.yaml").relations
        assert rel.kind == "joint" and rel.objects == ("A", "B") and rel.joint is not None
        assert rel.joint.kind == kind
        assert str(rel) == f"{kind} joint A B"


def test_the_values_read_are_in_model_units():
    rev = parse_assembly(joint_file(EACH_KIND["revolute"]), "f.yaml").relations[0].joint
    assert rev.axis == (0.0, 0.0, 1.0)  # normalised
    assert rev.origin == (0.0, 0.0, 5.0)
    assert rev.turn_limits == (-math.pi / 2, math.pi / 2) and rev.slide_limits is None
    assert rev.turn == pytest.approx(math.radians(30)) and rev.slide == 0.0
    cyl = parse_assembly(joint_file(EACH_KIND["cylindrical"]), "f.yaml").relations[0].joint
    assert cyl.turn_limits == (0.0, math.pi) and cyl.slide_limits == (-1.0, 4.0)
    assert cyl.turn == pytest.approx(math.pi / 4) and cyl.slide == 1.0
    screw = parse_assembly(joint_file(EACH_KIND["screw"]), "f.yaml").relations[0].joint
    assert screw.pitch == 2.0 and screw.turn_limits == (0.0, 4 * math.pi)
    ball = parse_assembly(joint_file(EACH_KIND["spherical"]), "f.yaml").relations[0].joint
    assert ball.axis is None and ball.turn_limits is None


@pytest.mark.parametrize("kind", list(EACH_KIND))
def test_a_joint_is_written_back_and_loads_equal(kind):
    model = parse_assembly(joint_file(EACH_KIND[kind]), "f.yaml")
    text = dump_assembly(model)
    assert "joint:" in text and f"kind: {kind}" in text
    assert parse_assembly(text, "f.yaml") == model


def test_the_writer_keeps_the_numbers_written():
    text = dump_assembly(parse_assembly(joint_file(EACH_KIND["revolute"], ), "f.yaml"))
    assert "{kind: revolute, bodies: [A, B], origin: [0, 0, 5], axis: [0, 0, 1], limits: [-90, 90], value: 30}" in text
    cyl = yaml.safe_load(dump_assembly(parse_assembly(joint_file(EACH_KIND["cylindrical"]), "f.yaml")))
    assert cyl["relations"][0]["joint"] == {"kind": "cylindrical", "bodies": ["A", "B"], "axis": [0, 0, 1],
                                            "limits": {"turn": [0, 180], "slide": [-1, 4]},
                                            "value": {"turn": 45, "slide": 1}}
    fixed = dump_assembly(parse_assembly(joint_file(EACH_KIND["fixed"]), "f.yaml"))
    assert "- joint: {kind: fixed, bodies: [A, B]}" in fixed


#: One wrong joint a line (relations start at line 6), and the problem each gives.
WRONG = {
    "{kind: hinge, bodies: [A, B]}":
        "f.yaml:6:19: expected a joint kind among revolute, prismatic, cylindrical, planar, spherical, screw, fixed, "
        "got the string 'hinge'",
    "{kind: revolute, bodies: [A, B]}": "f.yaml:6:12: missing key 'axis' in a revolute joint (its axis)",
    "{kind: planar, bodies: [A, B]}": "f.yaml:6:12: missing key 'axis' in a planar joint (its normal of the plane)",
    "{kind: spherical, bodies: [A, B], axis: [0, 0, 1]}": "f.yaml:6:46: a spherical joint takes no axis",
    "{kind: fixed, bodies: [A, B], axis: [0, 0, 1]}": "f.yaml:6:42: a fixed joint takes no axis",
    "{kind: revolute, bodies: [A, B], axis: [0, 0, 0]}":
        "f.yaml:6:51: the joint's axis: expected a non-zero vector, got [0.0, 0.0, 0.0]",
    "{kind: screw, bodies: [A, B], axis: [0, 0, 1]}":
        "f.yaml:6:12: missing key 'pitch' in a screw joint (its travel per turn)",
    "{kind: revolute, bodies: [A, B], axis: [0, 0, 1], pitch: 2}":
        "f.yaml:6:62: only a screw joint takes a pitch, got a revolute joint",
    "{kind: screw, bodies: [A, B], axis: [0, 0, 1], pitch: -2}":
        "f.yaml:6:66: expected the screw joint's pitch to be positive, got -2",
    "{kind: revolute, bodies: [A, B], axis: [0, 0, 1], limits: 90}":
        "f.yaml:6:70: expected the revolute joint's limits (degrees) as [lower, upper], got 90",
    "{kind: revolute, bodies: [A, B], axis: [0, 0, 1], limits: [90, -90]}":
        "f.yaml:6:70: expected the revolute joint's limits as [lower, upper] with lower <= upper, got [90, -90]",
    "{kind: prismatic, bodies: [A, B], axis: [0, 0, 1], limits: [0, 10], value: 12}":
        "f.yaml:6:87: the prismatic joint's value 12 is outside its limits [0, 10]",
    "{kind: revolute, bodies: [A, B], axis: [0, 0, 1], limits: [0, 90], value: -10}":
        "f.yaml:6:86: the revolute joint's value -10 deg is outside its limits [0 deg, 90 deg]",
    "{kind: planar, bodies: [A, B], axis: [0, 0, 1], limits: [0, 1]}": "f.yaml:6:60: a planar joint takes no limits",
    "{kind: spherical, bodies: [A, B], value: 3}": "f.yaml:6:46: a spherical joint takes no value",
    "{kind: cylindrical, bodies: [A, B], axis: [0, 0, 1], limits: {turn: [0, 90], roll: [0, 1]}}":
        "f.yaml:6:89: unknown key 'roll' in the cylindrical joint's limits (allowed: turn, slide)",
    "{kind: revolute, bodies: [A, A], axis: [0, 0, 1]}":
        "f.yaml:6:37: expected a joint between two different bodies, got A twice",
    "{kind: revolute, bodies: [A, C], axis: [0, 0, 1]}": "f.yaml:6:41: unknown object 'C'",
    "{kind: revolute, bodies: [A], axis: [0, 0, 1]}":
        "f.yaml:6:37: expected the joint's bodies to be a list of 2 names, got a list of 1 items",
    "{kind: revolute, axis: [0, 0, 1]}": "f.yaml:6:12: missing key 'bodies' in joint",
    "{kind: revolute, bodies: [A, B], axis: [0, 0, 1], lower: 0}":
        "f.yaml:6:62: unknown key 'lower' in joint (allowed: kind, name, bodies, origin, axis, pitch, limits, value)",
}


@pytest.mark.parametrize("joint", list(WRONG))
def test_each_wrong_joint_is_refused_at_its_place(joint):
    assert problems(joint_file(joint)) == [WRONG[joint]]


def test_a_second_relation_between_the_bodies_is_refused():
    text = joint_file(EACH_KIND["fixed"]) + "  - attached: [B, A]\n"
    assert problems(text) == ["f.yaml:7:5: B attached to A: a second relation between B and A "
                              "(first stated at line 6, column 5)"]


def test_a_joint_body_whose_pose_is_to_solve_is_refused():
    text = HEAD.replace("pose: {xyz: [0, 0, 20]}", "pose: solve") + "  - joint: " + EACH_KIND["fixed"] + "\n"
    assert problems(text) == ["f.yaml:6:34: a joint's bodies need given poses (its value is measured from them), "
                              "got B's to solve"]


def test_a_joints_name_is_kept_and_written_back():
    model = parse_assembly(joint_file('{kind: revolute, name: "shoulder pan.1", bodies: [A, B], axis: [0, 0, 1]}'),
                           "f.yaml")
    assert model.relations[0].joint.name == "shoulder pan.1"
    assert "- joint: {kind: revolute, name: shoulder pan.1, bodies: [A, B], axis: [0, 0, 1]}" in dump_assembly(model)


@pytest.mark.parametrize("name, message", [
    ('""', "expected the joint's name to be text of at least one character, got an empty one"),
    ("[j]", "expected the joint's name to be text, got a list"),
    ('"a\\tb"', "expected the joint's name to be text without control characters"),
    ("x" * 129, "expected the joint's name of at most 128 characters"),
])
def test_a_bad_joint_name_is_refused_at_its_place(name, message):
    found = problems(joint_file(f"{{kind: fixed, name: {name}, bodies: [A, B]}}"))
    assert len(found) == 1 and found[0].startswith("f.yaml:6:32: " + message), found


def test_a_whole_number_is_a_joints_name_as_text():
    model = parse_assembly(joint_file("{kind: fixed, name: 3, bodies: [A, B]}"), "f.yaml")
    assert model.relations[0].joint.name == "3"


def test_two_joints_of_one_name_are_refused():
    text = HEAD.replace("relations:\n", "  C: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 40]}}\n"
                                        "relations:\n") \
        + "  - joint: {kind: fixed, name: j, bodies: [A, B]}\n  - joint: {kind: fixed, name: j, bodies: [B, C]}\n"
    assert problems(text) == ["f.yaml:8:32: a second joint named 'j' (first at line 7, column 32)"]


@pytest.mark.parametrize("degrees, written", [(360000.1, "value: 0.1}"), (72090.0, "value: 90}"),
                                              (36000.0 * 3 + 45.5, "value: 45.5}"), (-36000.0 - 90.0, "value: -90}")])
def test_whole_turns_wrapped_keep_the_degrees_meant(degrees, written):
    """The wrapped turn carries the rounding of the whole turns taken off, not its own: 0.1, not 0.09999999995."""
    from dataclasses import replace

    model = parse_assembly(joint_file("{kind: revolute, bodies: [A, B], axis: [0, 0, 1]}"), "f.yaml")
    rel = model.relations[0]
    turned = replace(rel, joint=rel.joint.with_value(math.radians(degrees), 0.0))
    assert written in dump_assembly(replace(model, relations=(turned,)))


def test_a_second_name_is_said_where_it_is_further_down_the_file():
    """An assembly's relations are read after the file's: the message still stands at the later line."""
    text = ("assembly: t\nobjects:\n  A: {shape: block, size: [10, 10, 10], stationary: true}\n"
            "  SUB:\n    shape: assembly\n    parts:\n"
            "      B: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 20]}}\n"
            "      C: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 40]}}\n"
            "    relations:\n      - joint: {kind: fixed, name: j, bodies: [B, C]}\n"
            "relations:\n  - joint: {kind: fixed, name: j, bodies: [A, B]}\n")
    assert problems(text) == ["f.yaml:12:32: a second joint named 'j' (first at line 10, column 36)"]
