"""DOF questions: the answer on the spot and the cached slot agree; the JSON document."""

from __future__ import annotations

from kr.kb.knowledge_base import KnowledgeBase
from kr.model.assembly import Relation
from tests.kr.kb.assemblies import CHAIN


def test_the_answer_and_the_slot_agree():
    kb = KnowledgeBase.from_text(CHAIN)
    for body in kb.objects():
        assert kb.dof(body, trace=False).result.code == kb.dof_slot(body)["code"], body


def test_an_attached_group_answers_for_all_its_members():
    answer = KnowledgeBase.from_text(CHAIN).dof("C")
    assert answer.members == ("C", "D")
    assert answer.relations == ("against:B.right:C.left",)  # C against D is inside the group


def test_json_document():
    data = KnowledgeBase.from_text(CHAIN).dof(["A", "B"]).to_json()
    assert data["bodies"] == ["A", "B"] and data["members"] == ["A", "B"]
    assert data["code"] == "TL" and data["rules"] == "default"  # on the floor and against C: along y only
    assert [abs(x) for x in data["cv"]] == [0.0, 1.0, 0.0]
    assert "remaining" not in data


def test_an_unresolved_answer_lists_what_remains():
    kb = KnowledgeBase.from_text(CHAIN, rules="paper")
    kb.add_relation(Relation("against", "B.bottom", "FLOOR.top"))
    data = kb.dof("B").to_json()
    assert data["code"] == "UNRESOLVED" and len(data["remaining"]) == 2


def test_the_slot_is_a_plain_dict_and_changing_it_changes_no_cache():
    """The frames hold the cached answer read-only; callers get their own dict."""
    kb = KnowledgeBase.from_text(CHAIN)
    slot = kb.dof_slot("A")
    assert type(slot) is dict
    slot["code"] = "FREE"
    assert kb.dof_slot("A")["code"] == kb.dof("A").result.code != "FREE"
