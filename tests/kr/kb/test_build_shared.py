"""The bulk build stores equal vectors and matrix rows once (by their exact bits), not once a frame."""

from __future__ import annotations

from kr.kb.knowledge_base import KnowledgeBase

TEXT = """assembly: shared
objects:
  A: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 0]}, features: {H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 1, depth: 4}}}
  B: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 10]}, features: {H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 1, depth: 4}}}
  C: {shape: block, size: [10, 10, 10], pose: {xyz: [-0.0, 0, 20]}}
"""


def test_equal_vectors_are_one_tuple_and_values_are_unchanged() -> None:
    net = KnowledgeBase.from_text(TEXT, "f.yaml").net
    assert net.get1("A.top", "at") is net.get1("B.top", "at") == (0.0, 0.0, 5.0)
    assert net.get1("A.H", "axis") is net.get1("B.H", "axis") == (0.0, 0.0, 1.0)
    assert net.get1("A", "size") is net.get1("B", "size") == (10.0, 10.0, 10.0)
    a, b, c = (net.get1(n, "pose") for n in "ABC")
    assert a[0] is b[0] and a[3] is b[3] is c[3] and a[2] is not b[2]
    assert a[0] == (1.0, 0.0, 0.0, 0.0) and c[2] == (0.0, 0.0, 1.0, 20.0)


def test_vectors_equal_but_for_the_sign_of_a_zero_are_kept_apart() -> None:
    from kr.kb.build import _Shared

    shared = _Shared()
    plus, minus = shared.vector((0.0, 1.0)), shared.vector((-0.0, 1.0))
    assert plus is shared.vector([0.0, 1.0]) and minus is not plus and str(minus[0]) == "-0.0"
