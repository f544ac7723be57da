"""Fits on real parts (issue 9): clearance fits, the insertion depth's range, and which side an insert moves.

Each case is read by the loader (and the task reader), written back by the writer, and
the issue's failing cases are run through the knowledge base, the drivers and ``kr``.
"""

from __future__ import annotations

import pytest

from kr.errors import LoadError
from kr.geometry.relation_check import check_relation
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.assembly import Relation
from kr.model.loader import parse_assembly, parse_task
from kr.model.tasks import Insert, Move
from kr.model.writer import dump_assembly
from kr.motion.drivers import run_task
from tests.cli.conftest import run


def problems(text: str) -> list[str]:
    with pytest.raises(LoadError) as info:
        parse_assembly(text, "f.yaml")
    return [str(p) for p in info.value.problems]


def bolted(clearance: str = "", fit: str = "[BOLT.shaft, PLATE.H]", bolt_radius: float = 4,
           tasks: str = "") -> str:
    """A radius-4 bolt in a plate's radius-4.5 through hole, and a second bolt lying apart."""
    return f"""\
assembly: bolted
{clearance}
objects:
  PLATE:
    shape: block
    size: [40, 40, 10]
    stationary: true
    features:
      H: {{kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 4.5, depth: 10, through: true}}
      H2: {{kind: hole, at: [12, 0, 5], axis: [0, 0, 1], radius: 4.5, depth: 10, through: true}}
  BOLT: {{shape: cylinder, radius: {bolt_radius}, length: 30, pose: {{xyz: [0, 0, 10]}}}}
  BOLT2: {{shape: cylinder, radius: 4, length: 30, pose: {{xyz: [60, 0, 40]}}}}
relations:
  - fit: {fit}
{tasks}"""


class TestClearance:
    """A 4 mm bolt in a 4.5 mm hole (radii) is refused without clearance, loads with 0.5 or more."""

    def test_refused_without_a_clearance(self):
        """The issue's failing case: it says by how much, and what the clearance allows."""
        assert problems(bolted()) == [
            "f.yaml:14:5: BOLT.shaft fits PLATE.H: the hole's radius 4.5 exceeds the shaft's 4 by 0.5, "
            "more than the clearance 0 allows"]

    @pytest.mark.parametrize("clearance, fit", [
        ("clearance: 0.5", "[BOLT.shaft, PLATE.H]"),
        ("clearance: 2", "[BOLT.shaft, PLATE.H]"),
        ("", "{shaft: BOLT.shaft, hole: PLATE.H, clearance: 0.6}"),
        ("clearance: 0.1", "{shaft: BOLT.shaft, hole: PLATE.H, clearance: 0.5}"),
    ], ids=["file-wide", "file-wide-more", "per-fit", "per-fit-over-file-wide"])
    def test_loads_with_a_clearance(self, clearance, fit):
        model = parse_assembly(bolted(clearance, fit))
        (rel,) = model.relations
        assert model.clearance_of(rel) >= 0.5

    def test_the_model_keeps_what_the_file_said(self):
        """The file's clearance on the model; a fit's own on the relation, None when it has none."""
        model = parse_assembly(bolted("clearance: 0.5"))
        assert model.clearance == 0.5 and model.relations[0].clearance is None
        model = parse_assembly(bolted("", "{shaft: BOLT.shaft, hole: PLATE.H, clearance: 0.6}"))
        assert model.clearance == 0.0 and model.relations[0].clearance == 0.6
        assert str(model.relations[0]) == "BOLT.shaft fits PLATE.H (circular, clearance 0.6)"

    def test_a_fits_own_clearance_may_be_tighter_than_the_files(self):
        """A per-fit 0.1 is held to, though the file allows 1."""
        assert problems(bolted("clearance: 1", "{shaft: BOLT.shaft, hole: PLATE.H, clearance: 0.1}")) == [
            "f.yaml:14:5: BOLT.shaft fits PLATE.H: the hole's radius 4.5 exceeds the shaft's 4 by 0.5, "
            "more than the clearance 0.1 allows"]

    def test_a_shaft_larger_than_its_hole_is_refused_by_how_much(self):
        assert problems(bolted("clearance: 1", bolt_radius=4.6)) == [
            "f.yaml:14:5: BOLT.shaft fits PLATE.H: the shaft's radius 4.6 exceeds the hole's 4.5 by 0.1"]

    @pytest.mark.parametrize("clearance, fit, message", [
        ("clearance: -0.5", "[BOLT.shaft, PLATE.H]", "f.yaml:2:12: expected the clearance to be at least 0, got -0.5"),
        ("clearance: wide", "[BOLT.shaft, PLATE.H]",
         "f.yaml:2:12: expected the clearance to be a number, got the string 'wide'"),
        ("", "{shaft: BOLT.shaft, hole: PLATE.H, clearance: -1}",
         "f.yaml:14:56: expected the clearance to be at least 0, got -1"),
    ], ids=["negative", "not-a-number", "per-fit-negative"])
    def test_a_bad_clearance_is_refused_with_its_place(self, clearance, fit, message):
        assert message in problems(bolted(clearance, fit))

    def test_a_thread_takes_a_clearance(self):
        model = parse_assembly(bolted("", "{shaft: BOLT.shaft, hole: PLATE.H, pitch: 1.25, clearance: 0.5}")
                               .replace("- fit:", "- thread:"))
        assert model.relations[0].clearance == 0.5 and model.relations[0].pitch == 1.25

    def test_an_insert_is_held_to_the_files_clearance(self):
        """Refused at load without the clearance, read with it; parse_task takes the model's."""
        task = "tasks:\n  - insert: [BOLT2.shaft, PLATE.H2]\n"
        fit = "{shaft: BOLT.shaft, hole: PLATE.H, clearance: 0.5}"
        assert problems(bolted("", fit, tasks=task)) == [
            "f.yaml:16:13: insert BOLT2.shaft into PLATE.H2: the hole's radius 4.5 exceeds the shaft's 4 by 0.5, "
            "more than the clearance 0 allows"]
        model = parse_assembly(bolted("clearance: 0.5", tasks=task))
        assert model.tasks == (Insert("BOLT2.shaft", "PLATE.H2"),)
        assert parse_task("insert: [BOLT2.shaft, PLATE.H2]", model) == Insert("BOLT2.shaft", "PLATE.H2")
        tight = parse_assembly(bolted("", fit))
        with pytest.raises(LoadError, match="more than the clearance 0 allows"):
            parse_task("insert: [BOLT2.shaft, PLATE.H2]", tight)

    @pytest.mark.parametrize("clearance, fit", [
        ("clearance: 0.5", "[BOLT.shaft, PLATE.H]"),
        ("clearance: 0.25", "{shaft: BOLT.shaft, hole: PLATE.H, clearance: 0.5}"),
        ("", "{shaft: BOLT.shaft, hole: PLATE.H, kind: restricted, clearance: 0.5}"),
    ], ids=["file-wide", "both", "restricted"])
    def test_the_writer_writes_the_clearance_back(self, clearance, fit):
        model = parse_assembly(bolted(clearance, fit))
        dumped = dump_assembly(model)
        again = parse_assembly(dumped)
        assert again == model
        assert again.clearance == model.clearance and again.relations[0].clearance == model.relations[0].clearance
        assert ("clearance: 0.5" in dumped) and ("\nclearance:" in dumped) == bool(clearance)

    def test_dof_is_that_of_a_bolt_of_the_holes_size(self):
        """The shaft is taken coaxial: ``kr dof`` answers as for a radius-4.5 bolt."""
        loose = KnowledgeBase(parse_assembly(bolted("clearance: 0.5")))
        exact = KnowledgeBase(parse_assembly(bolted(bolt_radius=4.5)))
        assert loose.dof("BOLT") == exact.dof("BOLT")

    def test_kr_dof_and_kr_run(self, tmp_path):
        """``kr dof`` the same as for a bolt of the hole's size; ``kr run`` an insert of it is done."""
        loose, exact = tmp_path / "loose.yaml", tmp_path / "exact.yaml"
        loose.write_text(bolted("clearance: 0.5", tasks="tasks:\n  - insert: [BOLT2.shaft, PLATE.H2]\n"))
        exact.write_text(bolted(bolt_radius=4.5))
        answers = [run("dof", str(path), "BOLT") for path in (loose, exact)]
        assert [a.exit_code for a in answers] == [0, 0] and answers[0].output == answers[1].output
        result = run("run", str(loose))
        assert result.exit_code == 0, result.output
        assert result.output.startswith("[0] done    insert BOLT2.shaft into PLATE.H2")

    def test_the_knowledge_base_keeps_a_clearance_fit_holding(self):
        """After the insert the new fit and the file's hold; moving the bolt along its axis keeps them."""
        kb = KnowledgeBase(parse_assembly(bolted("clearance: 0.5")))
        assert run_task(kb, Insert("BOLT2.shaft", "PLATE.H2")).status == "done"
        assert all(kb.relation_misses(rel) == [] for rel in kb.relations())
        assert run_task(kb, parse_task("move: {object: BOLT, by: {xyz: [0, 0, 3]}}", kb.model)).status == "done"


KEYWAY = """\
assembly: keyway
objects:
  HUB:
    shape: block
    size: [40, 40, 20]
    stationary: true
    features:
      K: {kind: hole, at: [0, 0, 10], axis: [0, 0, 1], profile: {rect: [4, 3]}, depth: 15}
  KEY:
    shape: block
    size: [4, 3, 12]
    pose: {xyz: [0, 0, 4]}
    features:
      S: {kind: shaft, at: [0, 0, -6], axis: [0, 0, -1], profile: {rect: [4, 3]}, length: 12}
relations:
  - fit: [KEY.S, HUB.K]
"""


class TestDepth:
    """The tip anywhere from the mouth to a blind hole's bottom; through a through hole until the shaft leaves it."""

    def test_a_12_long_key_in_a_15_deep_keyway_moves_3_along_it(self):
        """The issue's failing case ("insertion depth 15 exceeds the shaft's length 12"), then one more is refused."""
        kb = KnowledgeBase(parse_assembly(KEYWAY))
        down = parse_task("move: {object: KEY, by: {xyz: [0, 0, -3]}}", kb.model)
        outcome = run_task(kb, down)
        assert outcome.status == "done", outcome.reason
        assert kb.relation_misses(kb.relations()[0]) == []
        assert run_task(kb, Move("KEY", by=down.by)).status == "refused"

    def test_kr_run_moves_the_key_to_the_bottom(self, tmp_path):
        path = tmp_path / "keyway.yaml"
        path.write_text(KEYWAY + "tasks:\n  - move: {object: KEY, by: {xyz: [0, 0, -3]}}\n")
        result = run("run", str(path))
        assert result.exit_code == 0 and result.output.startswith("[0] done    move KEY"), result.output

    def test_an_insert_to_the_bottom_of_the_keyway_loads(self):
        """depth 15 with a 12-long key: read; 16 is past the bottom."""
        model = parse_assembly(KEYWAY)
        assert parse_task("insert: {shaft: KEY.S, hole: HUB.K, depth: 15}", model).depth == 15
        with pytest.raises(LoadError) as info:
            parse_task("insert: {shaft: KEY.S, hole: HUB.K, depth: 16}", model)
        assert [str(p) for p in info.value.problems] == [
            "<task>:1:44: expected an insertion depth of at most 15 (the depth of the blind hole HUB.K), got 16"]

    def test_a_short_shaft_wholly_inside_a_long_hole_loads(self):
        """A pin 5 long whose tip is 15 into a blind hole 20 deep: the pin is all inside."""
        model = parse_assembly("""\
assembly: pin
objects:
  BASE:
    shape: block
    size: [30, 30, 30]
    stationary: true
    features:
      H: {kind: hole, at: [0, 0, 15], axis: [0, 0, 1], radius: 2, depth: 20}
  PIN: {shape: cylinder, radius: 2, length: 5, pose: {xyz: [0, 0, 2.5]}}
relations:
  - fit: [PIN.shaft, BASE.H]
""")
        assert len(model.relations) == 1

    STACK = """\
assembly: stack
clearance: 0.5
objects:
  P1:
    shape: block
    size: [40, 40, 10]
    stationary: true
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 4.5, depth: 10, through: true}
  P2:
    shape: block
    size: [40, 40, 10]
    pose: {xyz: [0, 0, 10]}
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 4.5, depth: 10, through: true}
  DOWEL: {shape: cylinder, radius: 4, length: 12, pose: {xyz: [0, 0, TIP_PLUS_6]}}
relations:
  - against: [P2.bottom, P1.top]
  - fit: [DOWEL.shaft, P1.H]
  - fit: [DOWEL.shaft, P2.H]
"""

    @pytest.mark.parametrize("tip", [-3.0, -5.0, 3.0])
    def test_a_shaft_through_two_stacked_plates_holds_for_both(self, tip):
        """A dowel 12 long across the joint of two plates 10 thick: deeper in the top plate's hole than it is long."""
        model = parse_assembly(self.STACK.replace("TIP_PLUS_6", str(tip + 6)))
        assert [r.kind for r in model.relations] == ["against", "fit", "fit"]
        for rel in model.relations[1:]:
            misses = check_relation("fit", model.placed(rel.first), model.placed(rel.second), model.tolerance,
                                    clearance=model.clearance_of(rel))
            assert misses == []

    def test_a_shaft_that_has_left_a_through_hole_is_refused(self):
        """Its end past the far mouth: the dowel no longer overlaps the top plate's hole."""
        found = problems(self.STACK.replace("TIP_PLUS_6", str(-7.5 + 6)))
        assert found == ["f.yaml:20:5: DOWEL.shaft fits P2.H: the shaft has passed out through the hole: "
                         "its end is 0.5 beyond the far mouth (insertion depth 22.5, hole depth 10, shaft length 12)"]


class TestMoving:
    """``insert: {shaft, hole, moving: hole}`` puts the hole's body onto the shaft."""

    MODEL = parse_assembly(bolted("clearance: 0.5"))

    def test_read(self):
        task = parse_task("insert: {shaft: BOLT2.shaft, hole: PLATE.H2, moving: hole}", self.MODEL)
        assert task == Insert("BOLT2.shaft", "PLATE.H2", moving="hole")
        assert parse_task("insert: {shaft: BOLT2.shaft, hole: PLATE.H2, moving: shaft}", self.MODEL).moving == "shaft"
        assert parse_task("insert: [BOLT2.shaft, PLATE.H2]", self.MODEL).moving == "shaft"

    @pytest.mark.parametrize("value, got", [("nut", "the string 'nut'"), ("[hole]", "a list of 1 items"), ("1", "1")])
    def test_other_values_are_refused_with_the_allowed_ones(self, value, got):
        with pytest.raises(LoadError) as info:
            parse_task(f"insert: {{shaft: BOLT2.shaft, hole: PLATE.H2, moving: {value}}}", self.MODEL)
        assert [str(p) for p in info.value.problems] == [
            f"<task>:1:54: expected moving to be 'shaft' or 'hole' (the side that goes onto the other), got {got}"]

    @pytest.mark.parametrize("task, written", [
        ("{shaft: BOLT2.shaft, hole: PLATE.H2, moving: hole}", "- insert: {shaft: BOLT2.shaft, hole: PLATE.H2, moving: hole}"),
        ("{shaft: BOLT2.shaft, hole: PLATE.H2, depth: 5, moving: hole}",
         "- insert: {shaft: BOLT2.shaft, hole: PLATE.H2, depth: 5, moving: hole}"),
        ("{shaft: BOLT2.shaft, hole: PLATE.H2, moving: shaft}", "- insert: [BOLT2.shaft, PLATE.H2]"),
    ], ids=["hole", "depth-and-hole", "default-left-out"])
    def test_written_back_when_not_the_default(self, task, written):
        model = parse_assembly(bolted("clearance: 0.5", tasks=f"tasks:\n  - insert: {task}\n"))
        dumped = dump_assembly(model)
        assert written in dumped
        assert parse_assembly(dumped) == model


def test_relation_clearance_defaults_to_the_files():
    """A relation made in code (as the drivers make an insert's fit) has no clearance of its own."""
    model = parse_assembly(bolted("clearance: 0.5"))
    rel = Relation("fit", "BOLT2.shaft", "PLATE.H2", fit="circular")
    assert rel.clearance is None and model.clearance_of(rel) == 0.5
    assert model.clearance_of(Relation("fit", "A.s", "B.h", fit="circular", clearance=0.1)) == 0.1
