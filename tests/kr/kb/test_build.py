"""Building a knowledge base: the frames from the model, and loads that leave memory as they found it."""

from __future__ import annotations

import gc
import sys
import tracemalloc
import weakref
from dataclasses import dataclass

import pytest

from frames import Network
from kr.kb.build import COLLECT_AFTER, build_frames, collector_paused
from kr.kb.domain import SETTINGS, define_domain, domain_registry
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly


def grid_on_floor(side: int) -> str:
    """``side`` x ``side`` blocks on a stationary floor, each against it and its right and back neighbours."""
    lines = ["assembly: grid", "objects:",
             f"  FLOOR: {{shape: block, size: [{10 * side}, {10 * side}, 10], "
             f"pose: {{xyz: [{5 * side - 5}, {5 * side - 5}, -10]}}, stationary: true}}"]
    cells = [(i, j) for i in range(side) for j in range(side)]
    lines += [f"  B{i}_{j}: {{shape: block, size: [10, 10, 10], pose: {{xyz: [{10 * i}, {10 * j}, 0]}}}}"
              for i, j in cells]
    lines.append("relations:")
    for i, j in cells:
        lines.append(f"  - against: [B{i}_{j}.bottom, FLOOR.top]")
        if i + 1 < side:
            lines.append(f"  - against: [B{i}_{j}.right, B{i + 1}_{j}.left]")
        if j + 1 < side:
            lines.append(f"  - against: [B{i}_{j}.back, B{i}_{j + 1}.front]")
    return "\n".join(lines) + "\n"


class TestBuildFrames:
    """The frames built from a model: settings, objects, features, relations, stationary flags."""

    def test_every_object_feature_and_relation_becomes_a_frame(self):
        model = parse_assembly(grid_on_floor(2), "<grid>")
        net = Network(domain_registry())
        define_domain(net)
        build_frames(net, model, "paper")
        assert net.get1(SETTINGS, "rules") == "paper" and net.get1(SETTINGS, "file") == "<grid>"
        assert all(net.isa(name, "block") for name in model.objects)
        assert net.isa("B0_0.top", "block-top") and net.get1("B0_0.top", "of") == "B0_0"
        assert net.isa("against:B0_0.bottom:FLOOR.top", "against")
        assert net.isa("c:FLOOR:stationary", "STATIONARY")
        assert [net.get1(r, "order") for r in ("against:B0_0.bottom:FLOOR.top", "against:B0_0.right:B1_0.left")] == [0, 1]


class TestCollectorPaused:
    """The collector is held off during a load and left as it was found."""

    def test_the_collector_is_off_inside_and_on_again_after(self):
        assert gc.isenabled()
        with collector_paused():
            assert not gc.isenabled()
        assert gc.isenabled()

    def test_a_caller_that_turned_the_collector_off_keeps_it_off(self):
        gc.disable()
        try:
            with collector_paused():
                pass
            assert not gc.isenabled()
        finally:
            gc.enable()

    def test_an_error_inside_turns_the_collector_back_on(self):
        with pytest.raises(ValueError, match="inside"), collector_paused():
            raise ValueError("inside")
        assert gc.isenabled()


@dataclass(frozen=True)
class DroppedLoad:
    """What one load of a large file did to the collector, and what was left of it once dropped."""

    bodies: int
    frozen_by_load: int
    kb_alive: bool
    net_alive: bool
    blocks_made: int  # memory blocks the load allocated that were still held after it
    blocks_left: int  # of those, the ones still held once the knowledge base was dropped


@pytest.fixture(scope="module")
def dropped_large_load() -> DroppedLoad:
    """A file that makes more objects than a large load did before it froze them (200,000), loaded then dropped."""
    text = grid_on_floor(24)
    gc.collect()
    frozen, blocks = gc.get_freeze_count(), sys.getallocatedblocks()
    kb = KnowledgeBase.from_text(text, "<grid>")
    frozen_by_load, blocks_made = gc.get_freeze_count() - frozen, sys.getallocatedblocks() - blocks
    bodies = len(kb.objects())
    kb_ref, net_ref = weakref.ref(kb), weakref.ref(kb.net)
    del kb
    gc.collect()
    return DroppedLoad(bodies, frozen_by_load, kb_ref() is not None, net_ref() is not None,
                       blocks_made, sys.getallocatedblocks() - blocks)


class TestLargeLoads:
    """A large load freezes nothing, so a dropped knowledge base is freed (it stayed for good before)."""

    def test_a_load_freezes_nothing(self, dropped_large_load):
        assert dropped_large_load.bodies == 24 * 24 + 1
        assert dropped_large_load.frozen_by_load == 0

    def test_a_dropped_knowledge_base_is_collected(self, dropped_large_load):
        assert not dropped_large_load.kb_alive
        assert not dropped_large_load.net_alive

    def test_a_dropped_knowledge_base_gives_its_memory_back(self, dropped_large_load):
        assert dropped_large_load.blocks_made > 100_000
        assert dropped_large_load.blocks_left < dropped_large_load.blocks_made / 100, dropped_large_load

    def test_only_a_large_load_ends_with_a_full_collection(self, monkeypatch):
        """The load's own objects are examined once, not as they age, and earlier garbage goes."""
        calls: list[tuple[object, ...]] = []
        collect = gc.collect
        monkeypatch.setattr(gc, "collect", lambda *args: calls.append(args) or collect(*args))
        with collector_paused():
            made = [[] for _ in range(10)]
        assert calls == []
        with collector_paused():
            made += [[] for _ in range(2 * COLLECT_AFTER)]
        assert calls == [()]


def test_repeated_loads_keep_traced_memory_flat():
    """Loading the same file again and again, each dropped before the next, keeps traced memory level.

    One knowledge base is held to know its traced size; the growth over the later loads
    must stay far below it (numpy's small internal caches fill on the first loads).
    """
    text = grid_on_floor(4)
    for _ in range(2):
        KnowledgeBase.from_text(text)
    gc.collect()
    tracemalloc.start()
    try:
        base = tracemalloc.get_traced_memory()[0]
        kept = KnowledgeBase.from_text(text)
        one_kb = tracemalloc.get_traced_memory()[0] - base
        del kept
        gc.collect()
        sizes = []
        for _ in range(4):
            kb = KnowledgeBase.from_text(text)
            del kb
            gc.collect()
            sizes.append(tracemalloc.get_traced_memory()[0])
    finally:
        tracemalloc.stop()
    assert one_kb > 200_000
    assert max(sizes) - sizes[0] < one_kb / 20, (one_kb, sizes)
