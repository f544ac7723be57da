"""The broad-phase table: radii once, centres re-read where bodies moved, the grid answering as comparing every sphere."""

from __future__ import annotations

import gc
import weakref

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.geometry.transforms import transform_from_xyz_rpy
from kr.kb.broad_phase import BroadPhase, SphereGrid
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from tests.kr.kb.assemblies import CHAIN


def pose_value(xyz) -> list[tuple[tuple[float, ...], ...]]:
    return [tuple(tuple(float(x) for x in row) for row in transform_from_xyz_rpy(xyz))]


def every_sphere_near(centres: np.ndarray, radii: np.ndarray, point, distance: float) -> np.ndarray:
    """The brute-force answer the grid must give: every sphere compared."""
    with np.errstate(over="ignore", invalid="ignore"):
        return np.flatnonzero(np.linalg.norm(centres - np.asarray(point, dtype=np.float64), axis=1) <= distance + radii)


def table_of(kb: KnowledgeBase) -> BroadPhase:
    return kb._broad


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

    def test_a_rollback_puts_the_rows_back(self):
        kb = KnowledgeBase.from_text(CHAIN)
        before = kb.primitive_centres().copy()
        with pytest.raises(RuntimeError, match="refused"), kb.net.transaction():
            kb.net.set("E", "pose", pose_value([40, 0, 5]))
            kb.primitive_centres()
            raise RuntimeError("refused")
        assert np.array_equal(kb.primitive_centres(), before)

    def test_a_move_made_before_the_table_was_read_is_put_back_too(self):
        """The table read first inside a transaction that is then rolled back (a first task refused)."""
        kb = KnowledgeBase.from_text(CHAIN)
        with pytest.raises(RuntimeError, match="refused"), kb.net.transaction():
            kb.net.set("E", "pose", pose_value([40, 0, 5]))
            assert kb.primitive_centres()[kb.primitive_index()["E"]].tolist() == [40.0, 0.0, 5.0]
            raise RuntimeError("refused")
        assert kb.primitive_centres()[kb.primitive_index()["E"]].tolist() == [30.0, 0.0, 5.0]
        assert kb.primitive_index()["E"] not in table_of(kb).near(kb.net, (40, 0, 5), 0.0).tolist()  # 10 from E

    def test_a_rollback_reads_again_only_the_bodies_that_moved(self, monkeypatch):
        """Not the whole table: a refused task at 100,000 bodies must not cost the assembly."""
        kb = KnowledgeBase.from_text(CHAIN)
        kb.net.set("A", "pose", pose_value([-20, 0, 6]))  # moved before the table is read, and kept
        kb.primitive_centres()
        with pytest.raises(RuntimeError, match="refused"), kb.net.transaction():
            kb.net.set("E", "pose", pose_value([40, 0, 5]))
            raise RuntimeError("refused")
        read: list[str] = []
        get1 = kb.net.get1

        def counting_get1(name, slot):
            read.append(name)
            return get1(name, slot)

        monkeypatch.setattr(kb.net, "get1", counting_get1)
        centres = kb.primitive_centres()
        assert sorted(read) == ["A", "E"]
        assert centres[kb.primitive_index()["E"]].tolist() == [30.0, 0.0, 5.0]


class TestGrid:
    """The grid finds exactly the spheres within a distance of a point, wherever they are and however they move."""

    def test_a_far_body_is_not_near_and_a_close_one_is(self):
        kb = KnowledgeBase.from_text(CHAIN)
        rows = table_of(kb).near(kb.net, (30, 0, 14), 1.0)
        names = kb.primitive_radii()[0]
        assert [names[r] for r in rows.tolist()] == ["FLOOR", "E"]  # 9 above E: its sphere reaches 8.66

    def test_a_move_and_its_rollback_keep_the_grid_in_step(self):
        kb = KnowledgeBase.from_text(CHAIN)
        table, names = table_of(kb), kb.primitive_radii()[0]
        assert "E" not in [names[r] for r in table.near(kb.net, (500, 0, 5), 1.0).tolist()]
        with pytest.raises(RuntimeError, match="refused"), kb.net.transaction():
            kb.net.set("E", "pose", pose_value([500, 0, 5]))
            assert [names[r] for r in table.near(kb.net, (500, 0, 5), 1.0).tolist()] == ["E"]
            raise RuntimeError("refused")
        assert [names[r] for r in table.near(kb.net, (500, 0, 5), 1.0).tolist()] == []
        assert "E" in [names[r] for r in table.near(kb.net, (30, 0, 5), 1.0).tolist()]

    @settings(max_examples=60, deadline=None)
    @given(seed=st.integers(0, 2**32 - 1), n=st.integers(0, 400), spread=st.sampled_from([1.0, 50.0, 1e4, 1e12]),
           orders=st.sampled_from([0.3, 1.0, 9.0]))
    def test_grid_answers_as_comparing_every_sphere(self, seed, n, spread, orders):
        """Random spheres of sizes over a third of an order (most in one level) to nine, queried, moved (some far
        off), queried."""
        rng = np.random.default_rng(seed)
        centres = rng.uniform(-spread, spread, (n, 3))
        smallest = rng.uniform(-4, 5 - orders)
        radii = 10.0 ** rng.uniform(smallest, smallest + orders, n)
        grid = SphereGrid(centres, radii)
        for _ in range(3):
            for _ in range(8):
                point = rng.uniform(-1.2 * spread, 1.2 * spread, 3) if n == 0 or rng.random() < 0.5 \
                    else centres[rng.integers(n)] + rng.normal(0, 1.0, 3)
                distance = float(10.0 ** rng.uniform(-6, 13)) if rng.random() < 0.9 else 0.0
                assert np.array_equal(grid.near(centres, point, distance),
                                      every_sphere_near(centres, radii, point, distance))
            for row in rng.choice(n, size=min(n, 5), replace=False).tolist() if n else []:
                centres[row] = rng.uniform(-spread, spread, 3) * (1e9 if rng.random() < 0.2 else 1.0)
                grid.move(row, centres[row])

    def test_spheres_touching_the_distance_are_near(self):
        """The boundary counts: ``|c - p| == distance + r`` is near, just beyond is not."""
        centres = np.array([[10.0, 0, 0], [0, 20.0, 0], [0, 0, 30.0 + 1e-9]])
        radii = np.array([1.0, 2.0, 3.0])
        grid = SphereGrid(centres, radii)
        assert grid.near(centres, (0, 0, 0), 9.0).tolist() == [0]
        assert grid.near(centres, (0, 0, 0), 18.0).tolist() == [0, 1]
        assert grid.near(centres, (0, 0, 0), 27.0).tolist() == [0, 1]

    @pytest.mark.parametrize("centre, radius, point, distance, near", [
        ((np.inf, 0, 0), 1.0, (0, 0, 0), 1e300, False),
        ((np.nan, 0, 0), 1.0, (0, 0, 0), 1e300, False),
        ((1e308, 0, 0), 1.0, (1e308, 0, 0), 0.0, True),
        ((0, 0, 0), 1e-320, (0, 0, 0), 0.0, True),
        ((0, 0, 0), 1e-320, (1e-10, 0, 0), 0.0, False),
        ((0, 0, 0), np.inf, (5, 0, 0), 0.0, True),
        ((0, 0, 0), 1.0, (np.nan, 0, 0), 1.0, False),
        ((0, 0, 0), 1.0, (2, 0, 0), np.inf, True),
        ((0, 0, 0), 1.0, (0.5, 0, 0), -0.25, True),
        ((0, 0, 0), 1.0, (2, 0, 0), -0.25, False),
    ], ids=["centre-inf", "centre-nan", "far-out", "tiny", "tiny-missed", "radius-inf", "point-nan", "distance-inf",
            "negative-distance-within", "negative-distance-beyond"])
    @pytest.mark.parametrize("others", [1, 100], ids=["alone", "filed"])
    def test_numbers_at_the_edges_are_answered_as_comparing_does(self, centre, radius, point, distance, near, others):
        """No number makes the grid fail or differ: what cannot be filed is compared one by one (alone in its size,
        or among 100 of its size, which are filed in cells)."""
        fillers = [(1e6 + 3.0 * k, 1e6, 1e6) for k in range(others)]
        centres = np.array([centre, *fillers], dtype=np.float64)
        radii = np.full(len(centres), radius if np.isfinite(radius) else 1.0)
        radii[0] = radius
        grid = SphereGrid(centres, radii)
        found = grid.near(centres, point, distance)
        assert (0 in found.tolist()) == near
        assert np.array_equal(found, every_sphere_near(centres, radii, point, distance))


def test_a_dropped_knowledge_base_is_freed_at_once():
    """The network holds the table's listeners but nothing refers back to the knowledge base,
    so dropping it frees it by reference counting, without waiting for the cyclic collector."""
    kb = KnowledgeBase.from_text(CHAIN)
    kb.primitive_centres()
    table_of(kb).near(kb.net, (0, 0, 0), 1.0)
    ref = weakref.ref(kb)
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        del kb
        assert ref() is None
    finally:
        if was_enabled:
            gc.enable()
