"""insert with ``moving="hole"``: the hole's body (and all that moves with it) goes onto the shaft, which stays."""

from __future__ import annotations

import numpy as np

from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from kr.model.tasks import Insert
from kr.motion.drivers import run_task

#: A stationary bolt standing on nothing (z from -20 to 20, its tip at the bottom, pointing down) and a
#: nut (a cylinder with a through hole, its mouth on top) lying on its side away from it.
NUT_AND_BOLT = """\
assembly: nut-and-bolt
objects:
  BOLT: {shape: cylinder, radius: 4, length: 40, stationary: true}
  NUT:
    shape: cylinder
    radius: 8
    length: 6
    pose: {xyz: [30, 10, -40], rpy: [0, 90, 0]}
    features:
      H: {kind: hole, at: [0, 0, 3], axis: [0, 0, 1], radius: 4, depth: 6, through: true}
"""

#: A shaft turning in a stationary bearing (a restricted fit: RL) with a free end TOP at z = 55; a gear,
#: its bore's mouth underneath, lies away from it with a hub attached.
GEAR_AND_SHAFT = """\
assembly: gear-and-shaft
objects:
  BEARING:
    shape: block
    size: [30, 30, 10]
    stationary: true
    features:
      B: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 5, depth: 10, through: true}
  SHAFT:
    shape: cylinder
    radius: 5
    length: 60
    pose: {xyz: [0, 0, 25]}
    features:
      TOP: {kind: shaft, at: [0, 0, 30], axis: [0, 0, 1], radius: 5, length: 20}
  GEAR:
    shape: cylinder
    radius: 20
    length: 8
    pose: {xyz: [80, 0, 100], rpy: [0, 0, 30]}
    features:
      H: {kind: hole, at: [0, 0, -4], axis: [0, 0, -1], radius: 5, depth: 8, through: true}
  HUB: {shape: cylinder, radius: 25, length: 4, pose: {xyz: [80, 0, 106]}}
relations:
  - fit: {shaft: SHAFT.shaft, hole: BEARING.B, kind: restricted}
  - attached: [GEAR, HUB]
"""


def kb_of(text: str) -> KnowledgeBase:
    return KnowledgeBase(parse_assembly(text, "<test>"))


def every_relation_holds(kb: KnowledgeBase) -> list[str]:
    return [miss for rel in kb.relations() for miss in kb.relation_misses(rel)]


class TestNutOntoBolt:
    def test_the_nut_goes_onto_the_stationary_bolt(self):
        kb = kb_of(NUT_AND_BOLT)
        bolt = kb.pose("BOLT")
        outcome = run_task(kb, Insert("BOLT.shaft", "NUT.H", depth=6, moving="hole"))
        assert outcome.status == "done", outcome.reason
        assert [m.bodies for m in outcome.motions] == [("NUT",)]
        assert "fit:BOLT.shaft:NUT.H" in kb.relations() and every_relation_holds(kb) == []
        assert np.allclose(kb.pose("BOLT"), bolt)
        # Coaxial with the bolt, mouth up, the bolt's tip (z = -20) 6 below the mouth: the nut spans -20 to -14.
        assert np.allclose(kb.pose("NUT")[:3, 3], [0, 0, -17], atol=1e-9)
        assert np.allclose(kb.pose("NUT")[:3, 2], [0, 0, 1], atol=1e-9)
        assert kb.dof("NUT").result.code == "TLR"

    def test_the_shaft_side_cannot_move_a_stationary_bolt(self):
        """The default side is the shaft's: the same insert without moving="hole" is refused."""
        kb = kb_of(NUT_AND_BOLT)
        outcome = run_task(kb, Insert("BOLT.shaft", "NUT.H", depth=6))
        assert outcome.status == "refused" and "BOLT is stationary" in outcome.reason, outcome.reason

    def test_a_stationary_nut_is_refused_by_name_and_nothing_changes(self):
        kb = kb_of(NUT_AND_BOLT.replace("    radius: 8\n", "    radius: 8\n    stationary: true\n"))
        before = kb.net.to_data()
        outcome = run_task(kb, Insert("BOLT.shaft", "NUT.H", depth=6, moving="hole"))
        assert outcome.status == "refused"
        assert "NUT moving onto it" in outcome.reason and "but NUT is stationary" in outcome.reason, outcome.reason
        assert kb.net.to_data() == before

    def test_inserted_again_the_nut_slides_to_the_new_depth(self):
        kb = kb_of(NUT_AND_BOLT)
        assert run_task(kb, Insert("BOLT.shaft", "NUT.H", depth=6, moving="hole")).status == "done"
        outcome = run_task(kb, Insert("BOLT.shaft", "NUT.H", depth=20, moving="hole"))
        assert outcome.status == "done", outcome.reason
        assert [m.bodies for m in outcome.motions] == [("NUT",)]
        assert np.allclose(kb.pose("NUT")[:3, 3], [0, 0, -3], atol=1e-9)
        assert np.allclose(kb.pose("BOLT")[:3, 3], [0, 0, 0]) and every_relation_holds(kb) == []


class TestGearOntoShaft:
    def test_the_gear_and_its_hub_go_onto_the_shaft_which_stays(self):
        kb = kb_of(GEAR_AND_SHAFT)
        shaft = kb.pose("SHAFT")
        hub_on_gear = np.linalg.inv(kb.pose("GEAR")) @ kb.pose("HUB")
        outcome = run_task(kb, Insert("SHAFT.TOP", "GEAR.H", depth=8, moving="hole"))
        assert outcome.status == "done", outcome.reason
        assert {b for m in outcome.motions for b in m.bodies} == {"GEAR", "HUB"}
        assert np.allclose(kb.pose("SHAFT"), shaft)
        assert "fit:SHAFT.TOP:GEAR.H" in kb.relations() and every_relation_holds(kb) == []
        # The tip (z = 55) 8 into the bore from its mouth underneath: the gear spans 47 to 55, the hub on it.
        assert np.allclose(kb.pose("GEAR")[:3, 3], [0, 0, 51], atol=1e-9)
        assert np.allclose(kb.pose("HUB")[:3, 3], [0, 0, 57], atol=1e-9)
        assert np.allclose(np.linalg.inv(kb.pose("GEAR")) @ kb.pose("HUB"), hub_on_gear, atol=1e-9)
        assert kb.dof("GEAR").result.code == "TLR"  # on the shaft, not keyed to it: slides and turns on it
