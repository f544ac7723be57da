"""Curved contacts in the knowledge base: what each maps to, read from both bodies' poses, the
answers dropped when either body moves, the kinds defined only when needed, the bulk build."""

from __future__ import annotations

import json

import numpy as np

from frames import Network
from kr.dof.constraints import Constraint
from kr.geometry.transforms import transform_from_xyz_rpy
from kr.kb.build import build_frames, build_frames_by_put
from kr.kb.domain import define_domain, domain_registry
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.assembly import Relation
from kr.model.loader import parse_assembly

ROLLER = """\
assembly: roller
objects:
  TABLE: {shape: block, size: [200, 100, 10], pose: {xyz: [0, 0, -5]}}
  ROLLER: {shape: cylinder, radius: 10, length: 60, pose: {xyz: [0, 20, 10], rpy: [0, 90, 0]}}
  BALL: {shape: sphere, radius: 5, pose: {xyz: [50, -20, 5]}}
  PLATE:
    shape: block
    size: [40, 40, 10]
    pose: {xyz: [-60, 0, 5]}
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 3, through: true}
  SEAT: {shape: sphere, radius: 5, pose: {xyz: [-60, 0, 14]}}
relations:
  - against: [ROLLER.side, TABLE.top]
  - against: [BALL.surface, TABLE.top]
  - against: [PLATE.bottom, TABLE.top]
"""

X, Z = (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)


def kb() -> KnowledgeBase:
    return KnowledgeBase.from_text(ROLLER, "roller.yaml")


def test_a_roller_a_ball_and_the_table_under_them() -> None:
    """The roller keeps its line contact (TPRL), the ball its point contact (TPRP); the table, moving
    with neither, is held by all three contacts: the roller's and the ball's leave it a plane's motion."""
    k = kb()
    assert k.dof("ROLLER").result.same_as(Constraint("TPRL", Z, (0, 20, 0), roll=X))
    assert k.dof("BALL").result.same_as(Constraint("TPRP", Z, (50, -20, 5)))
    assert k.dof("TABLE").result.same_as(Constraint("TPR", Z))
    assert k.dof_slot("ROLLER")["roll"] == (1.0, 0.0, 0.0) and k.dof_slot("ROLLER")["code"] == "TPRL"


def test_the_constraint_frames_hold_the_code_and_the_world_one_follows_both_poses() -> None:
    """A curved contact's frames are its code's, one on each body; turned, the table carries the
    roller's constraint with it (its normal is the table's), and the cached answer is dropped."""
    k = kb()
    name = "c:ROLLER:against:ROLLER.side:TABLE.top"
    assert k.net.get1(name, "ako") == "TPRL" and k.net.get1("c:TABLE:against:ROLLER.side:TABLE.top", "ako") == "TPRL"
    k.dof_slot("ROLLER")
    turn = transform_from_xyz_rpy([0, 0, 0], np.radians([0, 0, 30]))
    for body in ("TABLE", "ROLLER", "BALL", "PLATE"):  # all turned as one about z: the contacts still hold
        pose = turn @ k.pose(body)
        k.net.set(body, "pose", [tuple(tuple(float(x) for x in row) for row in pose)])
    assert k.net.source("ROLLER", "dof").kind != "own"
    axis = tuple(turn[:3, :3] @ np.array(X))
    assert k.dof("ROLLER").result.same_as(Constraint("TPRL", Z, tuple(turn[:3, :3] @ np.array([0, 20, 0])),
                                                     roll=axis))


def test_the_partner_moving_alone_drops_the_answer() -> None:
    """The table tilted alone (the roller where it was): the roller's cached answer goes, as its
    constraint's normal is the table's."""
    k = kb()
    k.dof_slot("ROLLER")
    pose = transform_from_xyz_rpy([0, 0, 0], np.radians([1, 0, 0])) @ k.pose("TABLE")
    k.net.set("TABLE", "pose", [tuple(tuple(float(x) for x in row) for row in pose)])
    assert k.net.source("ROLLER", "dof").kind != "own"
    assert k.dof("ROLLER").result.cv[1] != 0.0


def test_a_seated_ball_made_later_turns_about_its_centre() -> None:
    """An against of a ball with a hole's mouth added to the knowledge base maps to RP on both."""
    k = kb()
    assert "RP" not in k.net
    k.add_relation(Relation("against", "SEAT.surface", "PLATE.H"))
    assert k.dof("SEAT").result.same_as(Constraint("RP", point=(-60, 0, 14)))
    assert k.net.get1("c:PLATE:against:SEAT.surface:PLATE.H", "ako") == "RP"


def test_kinds_for_curved_contacts_exist_only_where_used() -> None:
    """A file with no sphere and no curved contact has the generic frames it had before they came;
    one with them has the kinds it needs."""
    plain = KnowledgeBase.from_text("assembly: p\nobjects:\n  A: {shape: block, size: [1, 1, 1]}\n"
                                    "  C: {shape: cylinder, radius: 1, length: 2}\n", "p.yaml")
    assert not {"sphere", "TPRP", "TPRL", "RP"} & set(plain.net)
    assert "C.side" in plain.net and plain.net.get1("C.side", "surface") == "cylinder"
    assert {"sphere", "TPRP", "TPRL"} <= set(kb().net) and "RP" not in kb().net


def _state(net: Network) -> str:
    return json.dumps(net.to_data())


def test_the_bulk_build_makes_what_the_demons_make() -> None:
    """Curved contacts and spheres built in bulk are the frames the puts and demons make."""
    model = parse_assembly(ROLLER, "roller.yaml")
    nets = []
    for build in (build_frames, build_frames_by_put):
        net = Network(domain_registry())
        define_domain(net)
        build(net, model, "default")
        nets.append(_state(net))
    assert nets[0] == nets[1]
