"""DOF questions: the answer on the spot and the cached slot agree; the JSON document."""

from __future__ import annotations

from frames import ALL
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
    # the exact reference's motions whatever the set says: against the floor and C, a slide along y
    assert data["freedoms"] == 1 and data["twists"] == [[0.0, 0.0, 0.0, 0.0, 1.0, 0.0]]


def test_freedoms_and_twists_are_the_exact_motions_in_one_readable_basis():
    """The JSON's twists: orthonormal, as many as the exact reference's freedoms, each allowed by every
    constraint given, the same rows whatever rule set answered; none for a body held still."""
    import numpy as np

    from kr.dof.twists import exact_basis

    for rules in ("default", "paper", "exact"):
        kb = KnowledgeBase.from_text(CHAIN, rules=rules)
        for body in kb.objects():
            answer = kb.dof(body)
            data = answer.to_json()
            rows = np.array(data["twists"]).reshape(-1, 6)
            basis = exact_basis(answer.constraints)
            assert data["freedoms"] == len(rows) == basis.shape[0], (rules, body)
            assert np.allclose(rows @ rows.T, np.eye(len(rows)), atol=1e-9)
            assert np.allclose(rows.T @ rows, basis.T @ basis, atol=1e-9)  # the same space
            assert all(x > 0 for row in rows for x in row[np.abs(row) > 1e-12][:1])
    held = KnowledgeBase.from_text(CHAIN).dof("FLOOR").to_json()
    assert held["code"] == "STATIONARY" and held["freedoms"] == 0 and held["twists"] == []


def test_the_slot_is_a_plain_dict_and_changing_it_changes_no_cache():
    """The frames hold the cached answer read-only; callers get their own dict."""
    kb = KnowledgeBase.from_text(CHAIN)
    slot = kb.dof_slot("A")
    assert type(slot) is dict
    slot["code"] = "FREE"
    assert kb.dof_slot("A")["code"] == kb.dof("A").result.code != "FREE"


# -- the answer follows the poses and the relations: whatever is cached, nothing goes stale ----

PINNED = """\
assembly: pinned
objects:
  FLOOR: {shape: block, size: [40, 40, 10], pose: {xyz: [0, 0, -10]}, stationary: true,
          features: {H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 1, depth: 4}}}
  A: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 0]},
      features: {S: {kind: shaft, at: [0, 0, -8], axis: [0, 0, -1], radius: 1, length: 3}}}
relations:
  - against: [A.bottom, FLOOR.top]
  - fit: [A.S, FLOOR.H]
"""


def _shifted(kb: KnowledgeBase, body: str, dx: float) -> None:
    pose = [list(row) for row in kb.net.get1(body, "pose")]
    pose[0][3] += dx
    kb.net.set(body, "pose", [tuple(tuple(float(x) for x in row) for row in pose)])


def _axis_x(kb: KnowledgeBase, body: str) -> tuple[float, float]:
    """The x of the answer's axis point, from the slot and from the answer on the spot."""
    slot = kb.dof_slot(body)
    answer = kb.dof(body, trace=False).result
    assert slot["code"] == answer.code == "RL"
    return slot["point"][0], answer.point[0]  # type: ignore[index]


def test_the_answer_moves_with_the_body():
    """A pinned block moved by 5: its axis moves by 5, in the slot and on the spot, and back."""
    kb = KnowledgeBase.from_text(PINNED)
    assert _axis_x(kb, "A") == (0.0, 0.0)
    _shifted(kb, "A", 5.0)
    assert _axis_x(kb, "A") == (5.0, 5.0)
    _shifted(kb, "A", -5.0)
    assert _axis_x(kb, "A") == (0.0, 0.0)


def test_a_rolled_back_move_leaves_the_answer_as_it_was():
    """Moved and asked inside a transaction that is rolled back: afterwards the old axis, even
    when the slot is recomputed from scratch."""
    kb = KnowledgeBase.from_text(PINNED)
    _axis_x(kb, "A")
    try:
        with kb.net.transaction():
            _shifted(kb, "A", 5.0)
            assert _axis_x(kb, "A") == (5.0, 5.0)
            raise RuntimeError("undo")
    except RuntimeError:
        pass
    assert _axis_x(kb, "A") == (0.0, 0.0)
    kb.net.remove("A", "dof", ALL)
    assert _axis_x(kb, "A") == (0.0, 0.0)


def test_a_relation_dissolved_and_made_again_changes_the_answer_and_back():
    """The fit removed: TPR; added again: RL, in the slot and on the spot."""
    kb = KnowledgeBase.from_text(PINNED)
    fit = next(name for name in kb.relations() if name.startswith("fit:"))
    kb.remove_relation(fit)
    assert kb.dof_slot("A")["code"] == kb.dof("A").result.code == "TPR"
    kb.add_relation(Relation("fit", "A.S", "FLOOR.H", fit="circular"))
    assert _axis_x(kb, "A") == (0.0, 0.0)


def test_a_thread_made_again_with_another_pitch_answers_with_the_new_pitch():
    """The same two features threaded again at another pitch, nothing asked in between: the
    same relation frame name and the same list of constraint frames, yet a new constraint,
    and the answer says the new pitch."""
    kb = KnowledgeBase.from_text(PINNED)
    fit = next(name for name in kb.relations() if name.startswith("fit:"))
    kb.remove_relation(fit)
    first = kb.add_relation(Relation("thread", "A.S", "FLOOR.H", pitch=1.5))
    assert kb.dof_slot("A")["code"] == "FIX"  # a screw and the face against the floor
    assert [c.pitch for c in kb.dof("A", trace=False).constraints if c.code == "HEL"] == [1.5]
    kb.remove_relation(first)
    assert kb.add_relation(Relation("thread", "A.S", "FLOOR.H", pitch=2.0)) == first
    assert [c.pitch for c in kb.dof("A", trace=False).constraints if c.code == "HEL"] == [2.0]
    kb.remove_relation("against:A.bottom:FLOOR.top")
    assert kb.dof_slot("A")["code"] == "HEL" and kb.dof_slot("A")["pitch"] == 2.0
