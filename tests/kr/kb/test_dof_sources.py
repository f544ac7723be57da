"""Where a DOF answer came from: the relations read from the firings, the chain to a stationary body."""

from __future__ import annotations

from kr.kb.dof_sources import Link, contributing_sources, gloss, stationary_chain
from kr.kb.knowledge_base import KnowledgeBase

THREE = """\
assembly: three
objects:
  BASE: {shape: block, size: [100, 100, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  WALL: {shape: block, size: [10, 100, 40], pose: {xyz: [-25, 0, 20]}}
  B: {shape: block, size: [40, 40, 20], pose: {xyz: [0, 0, 10]}}
  TOP: {shape: block, size: [40, 40, 10], pose: {xyz: [0, 0, 25]}}
relations:
  - against: [B.bottom, BASE.top]
  - against: [TOP.bottom, B.top]
  - against: [WALL.right, B.left]
"""

CHAIN = """\
assembly: chain
objects:
  A: {shape: block, size: [10, 10, 10]}
  B: {shape: block, size: [10, 10, 10], pose: {xyz: [10, 0, 0]}}
  C: {shape: block, size: [10, 10, 10], pose: {xyz: [20, 0, 0]}, stationary: true}
relations:
  - attached: [A, B]
  - attached: [B, C]
"""


def test_a_derived_answer_names_only_the_relations_it_follows_from():
    """Two parallel planes: one adds nothing; the TL follows from the other and the crossed one."""
    kb = KnowledgeBase.from_text(THREE)
    answer = kb.dof("B")
    assert answer.result.code == "TL"
    used, unused = contributing_sources(answer)
    assert set(used) | set(unused) == set(answer.relations) and len(unused) == 1
    assert "against:WALL.right:B.left" in used
    assert unused[0] in ("against:B.bottom:BASE.top", "against:TOP.bottom:B.top")
    assert gloss(kb.net, answer).endswith(" adds nothing)")


def test_without_firings_every_relation_counts():
    """The exact reference has no firings to read: every relation is named, none as redundant."""
    kb = KnowledgeBase.from_text(THREE)
    answer = kb.dof("B", "exact")
    assert contributing_sources(answer) == (answer.relations, ())


def test_a_chain_of_attachments():
    """Two attachments lead to the stationary body, each step named."""
    kb = KnowledgeBase.from_text(CHAIN)
    assert stationary_chain(kb.net, ("A",)) == ("C", (Link("A", "attached-to", "B"), Link("B", "attached-to", "C")))
    assert gloss(kb.net, kb.dof("A")) == ("never moves; attached to B, which is attached to C, "
                                          "which is declared stationary")


def test_nothing_stationary():
    """No chain when nothing reached is declared stationary."""
    kb = KnowledgeBase.from_text(CHAIN.replace(", stationary: true", ""))
    assert stationary_chain(kb.net, ("A",)) is None
