"""Relation frames: added after a check, dissolved with their constraints, listed in order."""

from __future__ import annotations

import pytest

from kr.errors import RelationError, UnknownBodyError, UnknownRelationError
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.assembly import Relation
from tests.kr.kb.assemblies import CHAIN, MECHANISM


class TestAdd:
    """A relation is checked in the current poses, then becomes a frame with its constraints."""

    def test_a_relation_that_holds_is_added_last(self):
        kb = KnowledgeBase.from_text(CHAIN)
        name = kb.add_relation(Relation("against", "B.bottom", "FLOOR.top"))
        assert name == "against:B.bottom:FLOOR.top" and kb.relations()[-1] == name
        assert "c:B:" + name in kb.net and "c:FLOOR:" + name in kb.net

    def test_an_order_places_it(self):
        kb = KnowledgeBase.from_text(CHAIN)
        name = kb.add_relation(Relation("against", "B.bottom", "FLOOR.top"), order=-1)
        assert kb.relations()[0] == name

    def test_a_relation_that_misses_is_refused_and_changes_nothing(self):
        kb = KnowledgeBase.from_text(CHAIN)
        before = kb.net.to_data()
        with pytest.raises(RelationError, match=r"D.right against E.left does not hold: .*"):
            kb.add_relation(Relation("against", "D.right", "E.left"))
        assert kb.net.to_data() == before

    @pytest.mark.parametrize("fit, got", [(None, "None"), ("loose", "'loose'")], ids=["none", "unknown"])
    def test_a_fit_without_a_known_kind_is_refused(self, fit, got):
        kb = KnowledgeBase.from_text(CHAIN)
        with pytest.raises(RelationError, match=f"expected a fit kind \\(circular, restricted, key\\), got {got}"):
            kb.add_relation(Relation("fit", "A.top", "B.top", fit=fit), check=False)
        assert kb.relations() == KnowledgeBase.from_text(CHAIN).relations()

    def test_a_relation_between_parts_is_owned_by_their_assembly(self):
        kb = KnowledgeBase.from_text(MECHANISM)
        assert kb.net.get1("against:P2.bottom:P1.top", "owner") == "M"
        assert kb.net.get1("against:P1.bottom:FLOOR.top", "owner", None) is None


class TestRemove:
    """Dissolving a relation removes its constraints, then its frame."""

    def test_constraints_go_with_the_relation(self):
        kb = KnowledgeBase.from_text(CHAIN)
        kb.remove_relation("against:A.right:B.left")
        assert "against:A.right:B.left" not in kb.relations()
        assert not any(name.endswith(":against:A.right:B.left") for name in kb.net)

    def test_an_attachment_goes_from_both_sides(self):
        kb = KnowledgeBase.from_text(CHAIN)
        kb.remove_relation("attached:C:D")
        assert kb.net.get("C", "attached_to") == () and kb.net.get("D", "attached_to") == ()

    @pytest.mark.parametrize("name", ["against:A.top:B.top", "against", "A"], ids=["unknown", "a-kind", "an-object"])
    def test_what_is_not_a_relation_frame_is_refused(self, name):
        with pytest.raises(UnknownRelationError, match=f"<chain>: no relation '{name}' \\(relations: against:A.right"):
            KnowledgeBase.from_text(CHAIN, "<chain>").remove_relation(name)


class TestReading:
    """Relations of one body, and by how much each misses."""

    def test_relations_of_a_body_oldest_first(self):
        kb = KnowledgeBase.from_text(CHAIN)
        assert kb.relations_of("C") == ("against:B.right:C.left", "against:C.right:D.left", "attached:C:D")
        with pytest.raises(UnknownBodyError):
            kb.relations_of("Z")

    def test_a_moved_body_makes_its_relations_miss(self):
        kb = KnowledgeBase.from_text(CHAIN)
        assert kb.relation_misses("against:A.right:B.left") == []
        pose = [list(row) for row in kb.net.get1("B", "pose")]
        pose[0][3] += 1.0
        kb.net.set("B", "pose", [tuple(tuple(row) for row in pose)])
        assert kb.relation_misses("against:A.right:B.left")
        assert kb.relation_misses("attached:C:D") == []  # attachments have no geometry to miss


CLEARANCE = """\
assembly: bolted
objects:
  PLATE:
    shape: block
    size: [40, 40, 10]
    stationary: true
    features:
      H1: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 4.6, depth: 10, through: true}
      H2: {kind: hole, at: [10, 10, 5], axis: [0, 0, 1], radius: 4.6, depth: 10, through: true}
  BOLT: {shape: cylinder, radius: 4, length: 30, pose: {xyz: [0, 0, 0]}}
  PIN: {shape: cylinder, radius: 4.5, length: 30, pose: {xyz: [60, 0, 30]}}
relations:
  - fit: {shaft: BOLT.shaft, hole: PLATE.H1, clearance: 0.6}
"""


class TestClearance:
    """A fit's own clearance is kept by the knowledge base: checked after motions, saved back."""

    def test_a_fits_own_clearance_is_saved_back(self):
        from kr.model.loader import parse_assembly
        from kr.model.writer import dump_assembly

        kb = KnowledgeBase.from_text(CLEARANCE)
        saved = dump_assembly(kb.to_model())
        assert "clearance: 0.6" in saved
        again = parse_assembly(saved, "<saved>")
        assert again.relations[0].clearance == 0.6

    def test_a_relation_added_later_is_held_to_the_files_clearance(self):
        """The file says no clearance (0): a pin 0.1 smaller than the hole does not fit it."""
        kb = KnowledgeBase.from_text(CLEARANCE)
        moved = kb.pose("PIN").copy()
        moved[:3, 3] = (10, 10, 12)
        with kb.net.transaction():
            kb.net.set("PIN", "pose", [tuple(tuple(float(x) for x in row) for row in moved)])
        with pytest.raises(RelationError, match="more than the clearance 0 allows"):
            kb.add_relation(Relation("fit", "PIN.shaft", "PLATE.H2", fit="circular"))
        kb.add_relation(Relation("fit", "PIN.shaft", "PLATE.H2", fit="circular", clearance=0.1))
        assert kb.relation_misses(kb.relations()[-1]) == []
