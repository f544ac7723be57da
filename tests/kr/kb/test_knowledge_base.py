"""The knowledge base: frames for every object, feature, relation and constraint; demons; DOF."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.errors import LoadError, RelationError, UnknownBodyError
from kr.geometry.transforms import transform_from_xyz_rpy
from kr.kb.knowledge_base import KnowledgeBase, unsolved_error
from kr.model.assembly import Relation
from kr.model.loader import parse_assembly
from kr.model.writer import dump_assembly

FIG5 = """\
assembly: fig5
objects:
  B3: {shape: block, size: [100, 60, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  B2: {shape: block, size: [20, 20, 20], pose: {xyz: [0, 0, 10]}}
  B1: {shape: block, size: [10, 60, 40], pose: {xyz: [-15, 0, 25]}}
  B4: {shape: block, size: [40, 10, 40], pose: {xyz: [10, 15, 25]}}
relations:
  - against: [B1.right, B2.left]
  - against: [B2.bottom, B3.top]
"""

PEG = """\
assembly: peg
objects:
  BASE:
    shape: block
    size: [40, 40, 20]
    stationary: true
    features:
      H1: {kind: hole, at: [0, 0, 10], axis: [0, 0, 1], radius: 3, depth: 15}
      K1: {kind: hole, at: [10, 10, 10], axis: [0, 0, 1], profile: {rect: [4, 2]}, depth: 8}
  PEG: {shape: cylinder, radius: 3, length: 30, pose: {xyz: [0, 0, 15]}}
  KEY:
    shape: block
    size: [4, 2, 20]
    pose: {xyz: [10, 10, 15]}
    features:
      S1: {kind: shaft, at: [0, 0, -10], axis: [0, 0, -1], profile: {rect: [4, 2]}, length: 20}
  CAP: {shape: block, size: [10, 10, 4], pose: {xyz: [0, 0, 32]}}
relations:
  - fit: [PEG.shaft, BASE.H1]
  - fit: [KEY.S1, BASE.K1]
  - against: [CAP.bottom, PEG.top]
  - attached: [CAP, PEG]
"""


def kb_of(text: str, rules: str = "default") -> KnowledgeBase:
    return KnowledgeBase(parse_assembly(text, "<test>"), rules)


def same_direction_up_to_sign(u, v) -> bool:
    u, v = np.asarray(u, float), np.asarray(v, float)
    return bool(np.allclose(u, v, atol=1e-9) or np.allclose(u, -v, atol=1e-9))


class TestFrames:
    """Every loaded thing is an instance frame of the right kind."""

    def test_objects_features_relations_constraints_are_frames(self):
        net = kb_of(FIG5).net
        assert net.isa("B2", "block") and net.isa("B2", "physical-object")
        assert net.isa("B2.top", "face") and net.get1("B2.top", "of") == "B2"
        rel = "against:B1.right:B2.left"
        assert net.isa(rel, "against") and net.isa(rel, "relation")
        assert set(net.get("B2", "constraints")) == {"c:B2:against:B1.right:B2.left", "c:B2:against:B2.bottom:B3.top"}
        assert net.isa("c:B2:against:B1.right:B2.left", "TPR")
        assert net.get1("c:B2:against:B1.right:B2.left", "partner") == "B1"

    def test_constraint_vectors_are_in_body_coordinates(self):
        """Like the paper, constraints do not change when the body moves; world vectors are derived."""
        net = kb_of(FIG5).net
        assert net.get1("c:B2:against:B1.right:B2.left", "cv") == (-1.0, 0.0, 0.0)
        assert net.get1("c:B1:against:B1.right:B2.left", "cv") == (1.0, 0.0, 0.0)

    @pytest.mark.parametrize("relation, code", [
        ("fit:PEG.shaft:BASE.H1", "TLR"), ("fit:KEY.S1:BASE.K1", "TL"), ("against:CAP.bottom:PEG.top", "TPR"),
    ])
    def test_relation_kinds_map_to_codes(self, relation, code):
        net = kb_of(PEG).net
        body = relation.split(":")[1].split(".")[0]
        assert net.isa(f"c:{body}:{relation}", code)

    def test_stationary_and_attached(self):
        net = kb_of(PEG).net
        assert net.isa("c:BASE:stationary", "STATIONARY")
        assert net.get("CAP", "attached_to") == ("PEG",) and net.get("PEG", "attached_to") == ("CAP",)
        assert not any(n.startswith("c:CAP:attached") for n in net)

    def test_world_feature_frames_are_derived_from_the_pose(self):
        kb = kb_of(FIG5)
        assert kb.net.get1("B2.top", "world_at") == (0.0, 0.0, 20.0)
        kb.net.set("B2", "pose", [tuple(tuple(r) for r in np.eye(4))])
        assert kb.net.get1("B2.top", "world_at") == (0.0, 0.0, 10.0)


class TestDemons:
    """Adding and removing relations and poses keeps constraints and the dof cache right."""

    def test_dof_is_computed_once_then_cached(self):
        kb = kb_of(FIG5)
        assert kb.net.source("B2", "dof").kind == "if_needed"
        first = kb.dof_slot("B2")
        assert first["code"] == "TL"
        assert kb.net.source("B2", "dof").kind == "own"

    def test_new_relation_invalidates_and_changes_the_answer(self):
        kb = kb_of(FIG5)
        assert kb.dof_slot("B2")["code"] == "TL"
        kb.add_relation(Relation("against", "B2.back", "B4.front"))
        assert kb.net.source("B2", "dof").kind != "own"
        assert kb.dof_slot("B2")["code"] == "FIX"

    def test_removing_a_relation_removes_its_constraints(self):
        kb = kb_of(FIG5)
        rel = "against:B1.right:B2.left"
        kb.dof_slot("B2")
        kb.remove_relation(rel)
        assert rel not in kb.net
        assert "c:B2:" + rel not in kb.net and "c:B1:" + rel not in kb.net
        assert kb.net.source("B2", "dof").kind != "own"
        assert kb.dof_slot("B2")["code"] == "TPR"

    def test_pose_change_invalidates_the_group(self):
        kb = kb_of(PEG)
        kb.dof_slot("CAP")
        kb.dof_slot("PEG")
        pose = kb.net.get1("PEG", "pose")
        kb.net.remove("PEG", "pose", pose)
        kb.net.put("PEG", "pose", pose)
        assert kb.net.source("CAP", "dof").kind != "own" and kb.net.source("PEG", "dof").kind != "own"

    def test_relation_that_does_not_hold_is_refused_and_changes_nothing(self):
        kb = kb_of(FIG5)
        before = kb.net.to_data()
        with pytest.raises(RelationError, match="B2.front against B4.back does not hold"):
            kb.add_relation(Relation("against", "B2.front", "B4.back"))
        assert kb.net.to_data() == before


class TestDof:
    """DOF of a body and of sets of bodies, in world coordinates."""

    def test_fig5(self):
        kb = kb_of(FIG5)
        answer = kb.dof("B2")
        assert answer.result.code == "TL" and same_direction_up_to_sign(answer.result.cv, (0, 1, 0))
        assert kb.dof("B1").result.code == "TPR"
        assert kb.dof("B3").result.code == "STATIONARY"
        assert set(answer.relations) == {"against:B1.right:B2.left", "against:B2.bottom:B3.top"}

    def test_pairs_ignore_relations_inside_the_set(self):
        kb = kb_of(FIG5)
        kb.add_relation(Relation("against", "B2.back", "B4.front"))
        assert kb.dof("B2").result.code == "FIX"
        for partner, direction in (("B4", (0, 1, 0)), ("B1", (1, 0, 0))):
            result = kb.dof(("B2", partner)).result
            assert result.code == "TL" and same_direction_up_to_sign(result.cv, direction), partner
        assert kb.dof(("B2", "B3")).result.code == "STATIONARY"

    def test_world_coordinates_follow_the_pose(self):
        """The same stack turned 90 degrees about z gives the turned answer."""
        turned = FIG5.replace("assembly: fig5\nobjects:", "assembly: fig5\nobjects:\n  ALL:\n    parts:")
        turned = "\n".join(("    " + line if line.startswith("  B") else line) for line in turned.splitlines())
        turned = turned.replace("relations:", "    pose: {rpy: [0, 0, 90]}\n    relations:")
        turned = "\n".join(("    " + line if line.startswith("  - ") else line) for line in turned.splitlines())
        kb = kb_of(turned)
        result = kb.dof("B2").result
        assert result.code == "TL" and same_direction_up_to_sign(result.cv, (1, 0, 0))

    def test_attached_group_moves_as_one(self):
        kb = kb_of(PEG)
        cap = kb.dof("CAP")
        assert set(cap.members) == {"CAP", "PEG"}
        assert cap.result.code == "TLR" and same_direction_up_to_sign(cap.result.cv, (0, 0, 1))
        assert cap.relations == ("fit:PEG.shaft:BASE.H1",)
        assert kb.dof("KEY").result.code == "TL"

    def test_paper_rules_cannot_reduce_tl_with_anything(self):
        kb = kb_of(FIG5, "paper")
        kb.add_relation(Relation("against", "B2.back", "B4.front"))
        answer = kb.dof("B2")
        assert answer.result.code == "UNRESOLVED" and len(answer.simplification.remaining) == 2

    def test_unknown_body(self):
        with pytest.raises(UnknownBodyError, match="unknown object 'B9'"):
            kb_of(FIG5).dof("B9")


class TestSave:
    """The knowledge base written back loads to the same state."""

    def test_round_trip_after_a_change(self):
        kb = kb_of(FIG5)
        kb.add_relation(Relation("against", "B2.back", "B4.front"))
        saved = parse_assembly(dump_assembly(kb.to_model()), "<saved>")
        assert saved == kb.to_model()
        again = KnowledgeBase(saved)
        assert again.relations() == kb.relations()
        assert again.dof("B2").result.code == "FIX"

    def test_a_part_that_did_not_move_keeps_its_written_pose(self):
        """Saving recomputes only the poses of what moved: a nested part's pose comes back as written."""
        text = """\
assembly: nested
objects:
  TABLE: {shape: block, size: [100, 100, 10], stationary: true}
  CART:
    shape: assembly
    pose: {xyz: [3.3, -7.1, 12.9], rpy: [10, 20, 30]}
    parts:
      WHEEL: {shape: cylinder, radius: 2.2, length: 1.7, pose: {xyz: [1.1, 0.3, 0.7], rpy: [17, 0, 41]}}
  LOOSE: {shape: block, size: [1, 1, 1], pose: {xyz: [60, 60, 60]}}
"""
        kb = kb_of(text)
        with kb.net.transaction():
            kb.net.set("LOOSE", "pose", [((1.0, 0.0, 0.0, 61.0), (0.0, 1.0, 0.0, 60.0), (0.0, 0.0, 1.0, 60.0), (0.0, 0.0, 0.0, 1.0))])
        written = dump_assembly(kb.to_model())
        assert "{xyz: [1.1, 0.3, 0.7], rpy: [17, 0, 41]}" in written
        assert "{xyz: [3.3, -7.1, 12.9], rpy: [10, 20, 30]}" in written

    def test_contact_graph(self):
        graph = kb_of(PEG).contact_graph()
        kinds = sorted(d["kind"] for _, _, d in graph.edges(data=True))
        assert kinds == ["against", "attached", "fit", "fit"]


POOL = [
    Relation("against", "B1.right", "B2.left"),
    Relation("against", "B2.bottom", "B3.top"),
    Relation("against", "B2.back", "B4.front"),
    Relation("attached", "B2", "B4"),
    Relation("attached", "B1", "B4"),
]
BARE = FIG5.split("relations:")[0]


@settings(max_examples=40)
@given(st.lists(st.tuples(st.integers(0, len(POOL) - 1), st.sampled_from(["B1", "B2", "B3", "B4"])),
                max_size=12))
def test_cached_dof_always_equals_a_fresh_answer(steps):
    """Law: whatever relations come and go, a body's cached dof equals the answer of a KB built afresh."""
    kb = kb_of(BARE)
    for index, body in steps:
        relation = POOL[index]
        name = f"{relation.kind}:{relation.first}:{relation.second}"
        if name in kb.net:
            kb.remove_relation(name)
        else:
            kb.add_relation(relation)
        cached = kb.dof_slot(body)
        fresh = KnowledgeBase(kb.to_model()).dof(body).result
        assert cached["code"] == fresh.code
        if fresh.cv is not None:
            assert same_direction_up_to_sign(cached["cv"], fresh.cv)


MECHANISM = """\
assembly: mech
objects:
  FLOOR: {shape: block, size: [200, 200, 10], pose: {xyz: [0, 0, -5]}}
  M:
    pose: {xyz: [0, 0, 20]}
    parts:
      P1: {shape: block, size: [10, 10, 10]}
      P2: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 10]}}
    relations:
      - against: [P2.bottom, P1.top]
  OTHER: {shape: block, size: [10, 10, 10], pose: {xyz: [50, 0, 5]}}
relations:
  - against: [OTHER.bottom, FLOOR.top]
"""


class TestAssemblies:
    """Mechanisms and stationary assemblies: cached answers and stillness follow the parts."""

    def test_a_part_changing_drops_the_assembly_answer_and_no_other(self):
        kb = kb_of(MECHANISM)
        assert kb.dof_slot("M")["code"] == "FREE"
        kb.dof_slot("OTHER")
        kb.net.set("P1", "pose", [tuple(tuple(r) for r in transform_from_xyz_rpy([1, 0, 20]))])
        assert kb.net.source("M", "dof").kind != "own"  # the mechanism's answer was dropped
        assert kb.net.source("OTHER", "dof").kind == "own"  # an unrelated body's was not

    def test_mechanism_answer_follows_a_new_relation(self):
        kb = kb_of(MECHANISM)
        kb.net.set("P1", "pose", [tuple(tuple(r) for r in transform_from_xyz_rpy([0, 0, 5]))])
        kb.net.set("P2", "pose", [tuple(tuple(r) for r in transform_from_xyz_rpy([0, 0, 15]))])
        assert kb.dof_slot("M")["code"] == "FREE"
        kb.add_relation(Relation("against", "P1.bottom", "FLOOR.top"))
        assert kb.dof_slot("M")["code"] == kb.dof("M").result.code == "TPR"

    def test_parts_of_a_stationary_assembly_never_move(self):
        kb = kb_of(MECHANISM.replace("    pose: {xyz: [0, 0, 20]}\n", "    pose: {xyz: [0, 0, 20]}\n    stationary: true\n"))
        assert kb.dof("P2").result.code == "STATIONARY"
        assert kb.dof_slot("P2")["code"] == "STATIONARY"
        assert kb.is_stationary("P2") and not kb.is_stationary("OTHER")

    def test_kinds_answer_no_computed_slots(self):
        """If-needed demons on generic frames give nothing, so no instance inherits a kind's answer."""
        kb = kb_of(FIG5)
        assert kb.net.get("block", "dof") == ()
        assert kb.net.get("block-top", "world_axis") == ()
        assert kb.dof_slot("B2")["code"] == "TL"


class TestUnsolvedModels:
    """A model with rough or unknown poses is refused: its relations need not hold yet."""

    TEXT = FIG5.replace("pose: {xyz: [0, 0, 10]}", "pose: solve").replace(
        "pose: {xyz: [-15, 0, 25]}", "pose: {xyz: [-15, 0, 26], rough: true}")

    def test_refused_with_one_problem_per_unsolved_object_at_its_pose(self):
        with pytest.raises(LoadError) as info:
            KnowledgeBase.from_text(self.TEXT, "fig5.yaml")
        assert str(info.value).splitlines() == [
            "fig5.yaml:4:48: B2's pose is unknown (pose: solve): run 'kr solve fig5.yaml' to place it",
            "fig5.yaml:5:48: B1's pose is a rough guess (rough: true): run 'kr solve fig5.yaml' to place it",
        ]
        assert [(p.line, p.column) for p in info.value.problems] == [(4, 48), (5, 48)]

    def test_refused_when_given_the_model(self, tmp_path):
        """KnowledgeBase(model) refuses as load does; a model built without marks is placed at its file."""
        path = tmp_path / "f.yaml"
        path.write_text(self.TEXT)
        with pytest.raises(LoadError, match="B2's pose is unknown"):
            KnowledgeBase.load(path)
        model = parse_assembly(self.TEXT, "f.yaml")
        unmarked = dataclasses.replace(model, objects={n: dataclasses.replace(o, pose_mark=None)
                                                       for n, o in model.objects.items()})
        with pytest.raises(LoadError) as info:
            KnowledgeBase(unmarked)
        assert str(info.value).splitlines()[0] == (
            "f.yaml: B2's pose is unknown (pose: solve): run 'kr solve f.yaml' to place it")

    def test_a_solved_model_is_built(self):
        """Once every pose is given (say, as the solver leaves them) the model makes a knowledge base."""
        model = parse_assembly(self.TEXT)
        solved = dataclasses.replace(model, objects={n: dataclasses.replace(o, pose_state="given")
                                                     for n, o in model.objects.items()})
        assert KnowledgeBase(solved).objects() == ("B3", "B2", "B1", "B4")
        assert unsolved_error(model).problems[0].message.startswith("B2's pose is unknown")
