"""The contact graph of a knowledge base, its neighbourhoods, and the searches run on them."""

from __future__ import annotations

import pytest

from kr.errors import UnknownBodyError
from kr.kb.knowledge_base import KnowledgeBase
from kr.search.contact_tree import render_tree
from tests.kr.kb.assemblies import CHAIN, MECHANISM


def edges(graph) -> list[tuple[str, str, str]]:
    return sorted((*sorted((a, b)), d["kind"]) for a, b, d in graph.edges(data=True))


class TestContactGraph:
    """Primitives are the nodes; relations and rigid assemblies the edges."""

    def test_every_relation_is_an_edge(self):
        graph = KnowledgeBase.from_text(CHAIN).contact_graph()
        assert sorted(graph) == ["A", "B", "C", "D", "E", "FLOOR"]
        assert edges(graph) == [("A", "B", "against"), ("A", "FLOOR", "against"), ("B", "C", "against"),
                                ("C", "D", "against"), ("C", "D", "attached"), ("E", "FLOOR", "against")]

    def test_a_mechanism_is_not_a_node_and_its_parts_are_not_joined(self):
        graph = KnowledgeBase.from_text(MECHANISM).contact_graph()
        assert "M" not in graph
        assert ("P1", "P2", "rigid") not in edges(graph)

    def test_the_parts_of_a_rigid_assembly_are_joined(self):
        kb = KnowledgeBase.from_text(MECHANISM)
        kb.net.put("M", "rigid", True)
        assert ("P1", "P2", "rigid") in edges(kb.contact_graph())

    def test_the_graph_follows_the_relation_frames(self):
        kb = KnowledgeBase.from_text(CHAIN)
        kb.remove_relation("against:B.right:C.left")
        assert ("B", "C", "against") not in edges(kb.contact_graph())


class TestNeighbourhood:
    """The walk reaches whole groups, step by step, and never walks through a stationary body."""

    @pytest.mark.parametrize("radius, nodes", [
        (0, ["A", "B", "FLOOR"]),
        (1, ["A", "B", "C", "D", "FLOOR"]),
        (5, ["A", "B", "C", "D", "FLOOR"]),
    ], ids=["own-contacts", "a-group-reached-whole", "not-through-the-floor"])
    def test_bodies_reached(self, radius, nodes):
        assert sorted(KnowledgeBase.from_text(CHAIN).neighbourhood_graph("A", radius)) == nodes

    def test_it_holds_the_contacts_among_its_members(self):
        graph = KnowledgeBase.from_text(CHAIN).neighbourhood_graph("A", 1)
        assert edges(graph) == [("A", "B", "against"), ("A", "FLOOR", "against"), ("B", "C", "against"),
                                ("C", "D", "attached")]

    def test_the_search_graph_joins_what_moves_with_the_body(self):
        graph = KnowledgeBase.from_text(MECHANISM).search_graph("M", radius=1)
        assert ("P1", "P2", "rigid") in edges(graph)


class TestMovingWith:
    """What moves with a body: its own primitives first, then its attached group."""

    @pytest.mark.parametrize("text, body, moving", [
        (CHAIN, "C", ("C", "D")),
        (CHAIN, "D", ("D", "C")),
        (CHAIN, "A", ("A",)),
        (MECHANISM, "M", ("P1", "P2")),
        (MECHANISM, "P2", ("P2",)),
    ], ids=["attached", "attached-other-side", "alone", "mechanism", "part-of-a-mechanism"])
    def test_moving_with(self, text, body, moving):
        assert KnowledgeBase.from_text(text).moving_with(body) == moving

    def test_primitives_of_replaces_assemblies_by_their_parts(self):
        assert KnowledgeBase.from_text(MECHANISM).primitives_of(["M", "OTHER", "P1"]) == ("P1", "P2", "OTHER")

    def test_an_unknown_body_is_refused(self):
        with pytest.raises(UnknownBodyError, match="unknown object 'Z'"):
            KnowledgeBase.from_text(CHAIN).moving_with("Z")


class TestSearches:
    """The cooperative order (paper Fig. 17) and the tree (Fig. 18) from a knowledge base."""

    def test_cooperative_order(self):
        kb = KnowledgeBase.from_text(CHAIN)
        assert list(kb.cooperative_order("A")) == [("A",), ("A", "B"), ("A", "B", "C", "D")]
        assert list(kb.cooperative_order("A", max_size=2)) == [("A",), ("A", "B")]

    def test_bounded_by_a_neighbourhood(self):
        kb = KnowledgeBase.from_text(CHAIN)
        assert list(kb.cooperative_order("A", radius=0)) == [("A",), ("A", "B")]

    def test_a_mechanism_is_one_node(self):
        kb = KnowledgeBase.from_text(MECHANISM)
        assert list(kb.cooperative_order("OTHER")) == [("OTHER",), ("OTHER", "P1"), ("OTHER", "P1", "P2")]
        assert list(kb.cooperative_order("M")) == [("P1", "P2"), ("P1", "P2", "OTHER")]

    def test_contact_tree(self):
        assert render_tree(KnowledgeBase.from_text(CHAIN).contact_tree("A")) == (
            "A\n├── B\n│   └── C+D\n└── FLOOR (stationary)\n")
