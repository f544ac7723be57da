"""explain_freedoms: the exact reference's why for bodies of a knowledge base, in kr dof's words, by hand."""

from __future__ import annotations

import pytest

from kr.dof.twists import exact_simplify
from kr.kb.dof_explain import explain_freedoms
from kr.kb.domain import tolerance_of
from kr.kb.knowledge_base import KnowledgeBase
from tests.conftest import EXAMPLES

#: A block on two stationary floor tiles whose tops are the one plane z = 0.
TILES = """\
assembly: tiles
objects:
  T1: {shape: block, size: [50, 50, 10], pose: {xyz: [-25, 0, -5]}, stationary: true}
  T2: {shape: block, size: [50, 50, 10], pose: {xyz: [25, 0, -5]}, stationary: true}
  B: {shape: block, size: [20, 20, 20], pose: {xyz: [0, 0, 10]}}
relations:
  - against: [B.bottom, T1.top]
  - against: [B.bottom, T2.top]
"""

_BEARING = """\
  BR{n}:
    shape: block
    size: [10, 40, 40]
    pose: {{xyz: [{x}, 0, 0]}}
    stationary: true
    features:
      H: {{kind: hole, at: [5, 0, 0], axis: [1, 0, 0], radius: 3, depth: 10, through: true}}
"""

#: The tiles again, the first one and the block the parts of an assembly whose own list holds their relation.
NESTED = """\
assembly: nested
objects:
  T2: {shape: block, size: [50, 50, 10], pose: {xyz: [25, 0, -5]}, stationary: true}
  M:
    parts:
      B: {shape: block, size: [20, 20, 20], pose: {xyz: [0, 0, 10]}}
      T1: {shape: block, size: [50, 50, 10], pose: {xyz: [-25, 0, -5]}}
    relations:
      - against: [B.bottom, T1.top]
relations:
  - against: [B.bottom, T2.top]
"""

#: A shaft along x through three coaxial bearings at x = -30, 0, 30, each a round fit.
BEARINGS = ("assembly: bearings\nobjects:\n  SHAFT: {shape: cylinder, radius: 3, length: 100, pose: {rpy: [0, 90, 0]}}\n"
            + "".join(_BEARING.format(n=n, x=x) for n, x in ((1, -30), (2, 0), (3, 30)))
            + "relations:\n" + "".join(f"  - fit: [SHAFT.shaft, BR{n}.H]\n" for n in (1, 2, 3)))

#: A block on a stationary floor, its centre at (20, 10, 5).
FLOOR = """\
assembly: floor
objects:
  FLOOR: {shape: block, size: [100, 100, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  B: {shape: block, size: [10, 10, 10], pose: {xyz: [20, 10, 5]}}
relations:
  - against: [B.bottom, FLOOR.top]
"""


def lacked(explanation):
    return [(lost.name, lost.sources) for lost in explanation.lacks]


def redundant(explanation):
    return [(r.source, r.given) for r in explanation.redundant]


class TestHandWorked:
    """The cases of issue 10, each answer worked from the geometry."""

    def test_the_second_of_two_coplanar_tiles_is_redundant(self):
        """Either tile alone holds the block to the plane z = 0; the second listed adds nothing to the first."""
        e = explain_freedoms(KnowledgeBase.from_text(TILES, "tiles.yaml"), "B")
        assert redundant(e) == [("against:B.bottom:T2.top", ("against:B.bottom:T1.top",))]
        both = ("against:B.bottom:T1.top", "against:B.bottom:T2.top")
        assert lacked(e) == [("translation along z", both), ("rotation about x through (0, 0, 10)", both),
                             ("rotation about y through (0, 0, 10)", both)]
        assert e.lines()[0] == "redundant: against B.bottom T2.top (adds nothing to against B.bottom T1.top)"

    def test_coaxial_bearings_after_the_first_are_redundant(self):
        """One round fit leaves the slide along x and the turn about it; the second and third coaxial fits
        add nothing to the first and go together (the third of three is named, and so is the second)."""
        e = explain_freedoms(KnowledgeBase.from_text(BEARINGS, "bearings.yaml"), "SHAFT")
        assert redundant(e) == [("fit:SHAFT.shaft:BR2.H", ("fit:SHAFT.shaft:BR1.H",)),
                                ("fit:SHAFT.shaft:BR3.H", ("fit:SHAFT.shaft:BR1.H",))]
        every = tuple(f"fit:SHAFT.shaft:BR{n}.H" for n in (1, 2, 3))
        assert lacked(e) == [("translation along y", every), ("translation along z", every),
                             ("rotation about y through (0, 0, 0)", every), ("rotation about z through (0, 0, 0)", every)]

    def test_neither_drawer_rod_is_redundant(self):
        """Each rod alone lets the drawer turn about it; the two together leave the slide along x only, and each
        forbids every other freedom about the drawer's centre (40, 0, 0)."""
        e = explain_freedoms(KnowledgeBase.load(EXAMPLES / "drawer.yaml"), "DRAWER")
        assert e.redundant == () and str(e.exact) == "TL cv=(1, 0, 0)"
        rods = ("fit:ROD1.shaft:DRAWER.H1", "fit:ROD2.shaft:DRAWER.H2")
        assert lacked(e) == [("translation along y", rods), ("translation along z", rods),
                             ("rotation about x through (40, 0, 0)", rods), ("rotation about y through (40, 0, 0)", rods),
                             ("rotation about z through (40, 0, 0)", rods)]

    def test_fig05_b4_b2_lacks_all_six_each_from_the_right_faces(self):
        """B2 (centre (0, 0, 10)) touches B1 (normal x), B3 (z) and B4 (y): each slide is taken by the face normal
        to it, each turn by the two faces whose normals are not its axis."""
        e = explain_freedoms(KnowledgeBase.load(EXAMPLES / "fig05-b4.yaml"), "B2")
        b1, b3, b4 = "against:B1.right:B2.left", "against:B2.bottom:B3.top", "against:B2.back:B4.front"
        assert e.redundant == ()
        assert lacked(e) == [("translation along x", (b1,)), ("translation along y", (b4,)),
                             ("translation along z", (b3,)), ("rotation about x through (0, 0, 10)", (b3, b4)),
                             ("rotation about y through (0, 0, 10)", (b1, b3)),
                             ("rotation about z through (0, 0, 10)", (b1, b4))]
        assert "lacks translation along x: against B1.right B2.left" in e.lines()

    def test_a_block_on_a_floor_lacks_three_from_the_one_against(self):
        """A plane contact with normal z: no slide along z, no tilt about x or y through the block's centre."""
        e = explain_freedoms(KnowledgeBase.from_text(FLOOR, "floor.yaml"), "B")
        one = ("against:B.bottom:FLOOR.top",)
        assert e.redundant == ()
        assert lacked(e) == [("translation along z", one), ("rotation about x through (20, 10, 5)", one),
                             ("rotation about y through (20, 10, 5)", one)]

    def test_a_set_of_bodies(self):
        """B2 and B4 of fig05-b4 together keep the slide along y; B1 (x) and B3 (z) act on them, about their
        centroid (7.5, 7.5, 17.5): a turn about x only B3's plane forbids, about z only B1's, about y both."""
        e = explain_freedoms(KnowledgeBase.load(EXAMPLES / "fig05-b4.yaml"), ("B2", "B4"))
        b1, b3 = "against:B1.right:B2.left", "against:B2.bottom:B3.top"
        assert e.bodies == ("B2", "B4") and e.redundant == ()
        assert lacked(e) == [("translation along x", (b1,)), ("translation along z", (b3,)),
                             ("rotation about x through (7.5, 7.5, 17.5)", (b3,)),
                             ("rotation about y through (7.5, 7.5, 17.5)", (b1, b3)),
                             ("rotation about z through (7.5, 7.5, 17.5)", (b1,))]


class TestWords:
    """The explanation says relations as kr dof does, with their places; a declaration by who is declared."""

    def test_places_are_where_each_relation_is_written(self):
        """The redundant tile is the second list item, line 8 column 5 of the text."""
        e = explain_freedoms(KnowledgeBase.from_text(TILES, "tiles.yaml"), "B")
        assert e.to_json()["redundant"] == [{"relation": "against:B.bottom:T2.top",
                                             "given": ["against:B.bottom:T1.top"], "place": "tiles.yaml:8:5"}]

    def test_file_order_is_the_text_order(self):
        """The knowledge base lists a top-level relation before an assembly's own, but the text has the
        assembly's first: the top-level tile, written last, is the one named."""
        kb = KnowledgeBase.from_text(NESTED, "nested.yaml")
        assert kb.relations() == ("against:B.bottom:T2.top", "against:B.bottom:T1.top")
        e = explain_freedoms(kb, "B")
        assert redundant(e) == [("against:B.bottom:T2.top", ("against:B.bottom:T1.top",))]

    def test_places_of_an_assembly_relation(self):
        """A relation of a nested assembly's list has its own place (the hinge's round fit, line 36)."""
        e = explain_freedoms(KnowledgeBase.load(EXAMPLES / "hinge.yaml"), "PIN")
        assert redundant(e) == [("fit:PIN.shaft:LEAF2.H", ("fit:PIN.shaft:LEAF1.H",))]
        assert e.to_json()["redundant"][0]["place"].endswith("hinge.yaml:36:9")

    def test_a_stationary_set_lacks_everything_by_its_declaration(self):
        """LEAF1 moves with FRAME, which is declared stationary: every relation adds nothing to that."""
        e = explain_freedoms(KnowledgeBase.load(EXAMPLES / "hinge.yaml"), "LEAF1")
        assert redundant(e) == [("fit:PIN.shaft:LEAF1.H", ("stationary",)),
                                ("against:LEAF2.bottom:LEAF1.top", ("stationary",))]
        assert len(e.lacks) == 6 and all(lost.sources[0] == "stationary" for lost in e.lacks)
        assert e.lines()[0] == "redundant: restricted-fit PIN.shaft LEAF1.H (adds nothing to FRAME declared stationary)"

    def test_a_free_body(self):
        """No relation: nothing redundant, nothing lacked."""
        kb = KnowledgeBase.from_text("assembly: f\nobjects:\n  B: {shape: block, size: [1, 1, 1]}\n")
        assert explain_freedoms(kb, "B").lines() == ["redundant: none", "lacks: nothing"]

    def test_a_rule_set_that_answers_otherwise_is_told_apart(self):
        """The paper's rules give the drawer TLR; the explanation is of the exact TL, and says so."""
        kb = KnowledgeBase.load(EXAMPLES / "drawer.yaml")
        answer = kb.dof("DRAWER", "paper")
        e = explain_freedoms(kb, "DRAWER", answer=answer)
        assert e.lines(answer.result)[0] == ("exact reference: TL cv=(1, 0, 0)  -- what the lines below explain; "
                                             "the rule set answers TLR cv=(1, 0, 0) point=(0, -30, 0)")
        assert not e.lines(kb.dof("DRAWER").result)[0].startswith("exact reference")

    def test_the_answer_given_changes_nothing(self):
        """Passing the answer at hand only saves its computation."""
        kb = KnowledgeBase.load(EXAMPLES / "fig05-b4.yaml")
        assert explain_freedoms(kb, ["B2"], answer=kb.dof("B2", "paper")) == explain_freedoms(kb, "B2")

    def test_json_keys(self):
        """The document's keys and a lacked freedom's twist (w, then v at the world origin)."""
        data = explain_freedoms(KnowledgeBase.from_text(FLOOR, "floor.yaml"), "B").to_json()
        assert list(data) == ["exact", "about", "redundant", "lacks"]
        assert data["exact"] == {"code": "TPR", "cv": [0.0, 0.0, 1.0], "point": None} and data["about"] == [20, 10, 5]
        assert data["lacks"][1] == {"freedom": "rotation about x through (20, 10, 5)",
                                    "twist": [1, 0, 0, 0, 5, -10], "relations": ["against:B.bottom:FLOOR.top"]}


_CASES = [(path, name) for path in sorted(EXAMPLES.glob("*.yaml"))
          for name in KnowledgeBase.load(path).model.objects]


@pytest.mark.parametrize("path, body", _CASES, ids=[f"{p.stem}-{b}" for p, b in _CASES])
def test_every_example_body_obeys_the_laws(path, body):
    """Dropping every relation named redundant keeps the exact answer; each freedom lacked has a relation named."""
    kb = KnowledgeBase.load(path)
    answer = kb.dof(body, "exact")
    e = explain_freedoms(kb, body, answer=answer)
    dropped = {r.source for r in e.redundant}
    kept = [c for c in answer.constraints if c.source not in dropped]
    tol = tolerance_of(kb.net)
    assert exact_simplify(kept, tol).same_as(e.exact, tol) and e.exact.same_as(answer.result, tol)
    assert all(lost.sources for lost in e.lacks)
    assert len(e.lacks) == 6 - (e.exact.dof or 0)
