"""The broad-phase table: radii once, centres re-read where bodies moved, all of them after a rollback."""

from __future__ import annotations

import gc
import weakref

import numpy as np
import pytest

from kr.geometry.transforms import transform_from_xyz_rpy
from kr.kb.broad_phase import BroadPhase
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from tests.kr.kb.assemblies import CHAIN


def pose_value(xyz) -> list[tuple[tuple[float, ...], ...]]:
    return [tuple(tuple(float(x) for x in row) for row in transform_from_xyz_rpy(xyz))]


class TestTable:
    """Rows name the primitive bodies in file order; each sphere holds its body."""

    def test_radii_name_the_primitives_and_hold_them(self):
        kb = KnowledgeBase.from_text(CHAIN)
        names, radii = kb.primitive_radii()
        assert names == ("FLOOR", "A", "B", "C", "D", "E")
        assert radii[1] == pytest.approx(np.sqrt(3 * 5.0**2))  # half the diagonal of a 10-cube
        assert kb.primitive_index() == {name: row for row, name in enumerate(names)}

    def test_assemblies_have_no_row(self):
        model = parse_assembly("""\
assembly: cart
objects:
  CART:
    parts:
      WHEEL: {shape: cylinder, radius: 2, length: 1}
""")
        assert BroadPhase(model).radii()[0] == ("WHEEL",)


class TestCentres:
    """The centres follow the poses: a move through the demons, and a rollback."""

    def test_a_moved_body_has_its_row_read_again(self):
        kb = KnowledgeBase.from_text(CHAIN)
        centres = kb.primitive_centres()
        before = centres.copy()
        kb.net.set("E", "pose", pose_value([40, 0, 5]))
        after = kb.primitive_centres()
        assert after is centres  # the table's own array, updated in place
        row = kb.primitive_index()["E"]
        assert after[row].tolist() == [40.0, 0.0, 5.0]
        assert np.array_equal(np.delete(after, row, axis=0), np.delete(before, row, axis=0))

    def test_a_rollback_makes_every_row_be_read_again(self):
        kb = KnowledgeBase.from_text(CHAIN)
        before = kb.primitive_centres().copy()
        with pytest.raises(RuntimeError, match="refused"), kb.net.transaction():
            kb.net.set("E", "pose", pose_value([40, 0, 5]))
            kb.primitive_centres()
            raise RuntimeError("refused")
        assert np.array_equal(kb.primitive_centres(), before)


def test_a_dropped_knowledge_base_is_freed_at_once():
    """The network holds the table's listeners but nothing refers back to the knowledge base,
    so dropping it frees it by reference counting, without waiting for the cyclic collector."""
    kb = KnowledgeBase.from_text(CHAIN)
    kb.primitive_centres()
    ref = weakref.ref(kb)
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        del kb
        assert ref() is None
    finally:
        if was_enabled:
            gc.enable()
