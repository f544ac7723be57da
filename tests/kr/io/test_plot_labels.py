"""kr.io.plot's labels: placed so that no two boxes overlap, each with a leader to what it names."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.io.plot import Line, Text, render, to_svg
from kr.io.plot.labels import Label, LabelRequest, candidates, place_labels
from kr.kb.knowledge_base import KnowledgeBase
from tests.conftest import EXAMPLES

SVG = "{http://www.w3.org/2000/svg}"


def tower(n: int) -> KnowledgeBase:
    """``n`` blocks stacked on one another: in the top view every centre and face lands on one point."""
    objects = "\n".join(f"  B{i}: {{shape: block, size: [20, 20, 10], pose: {{xyz: [0, 0, {5 + 10 * i}]}}}}"
                        for i in range(n))
    relations = "\n".join(f"  - against: [B{i + 1}.bottom, B{i}.top]" for i in range(n - 1))
    return KnowledgeBase.from_text(f"assembly: tower\nobjects:\n{objects}\nrelations:\n{relations}\n")


def overlaps(a: tuple[float, ...], b: tuple[float, ...]) -> bool:
    """Do two boxes (x0, y0, x1, y1) share more than an edge?"""
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def assert_apart(labels: list[Label]) -> None:
    for i, a in enumerate(labels):
        for b in labels[i + 1:]:
            assert not overlaps(a.box, b.box), (a.text, b.text)


@pytest.fixture(scope="module")
def drawing():
    """The tower of 10 seen from the top."""
    return render(tower(10), "top", (800, 600))


class TestCrowded:
    """A tower of 10 blocks seen from the top: 10 body and 18 feature labels on one anchor point."""

    def test_no_two_boxes_overlap(self, drawing):
        assert len(drawing.labels) == 10 + 18
        assert_apart(drawing.labels)
        for label in drawing.labels:
            x0, y0, x1, y1 = label.box
            assert 0 <= x0 and x1 <= drawing.width and 0 <= y0 and y1 <= drawing.height, label.text

    def test_labels_clear_the_legend(self, drawing):
        legend = [p for p in drawing.in_group("legend") if isinstance(p, Text)]
        bottom = max(t.box[3] for t in legend)
        assert all(label.box[1] >= bottom for label in drawing.labels)

    def test_each_has_its_leader(self, drawing):
        """Each label's text sits in its box, and a leader runs from the box's edge to its anchor."""
        texts = [p for p in drawing.primitives if isinstance(p, Text) and p.role == "label"]
        leaders = [p for p in drawing.primitives if isinstance(p, Line) and p.role == "leader"]
        assert len(texts) == len(leaders) == len(drawing.labels)
        for label, text, leader in zip(drawing.labels, texts, leaders, strict=True):
            assert text.text == label.text and text.box == pytest.approx(label.box) and text.group == leader.group
            assert leader.end == pytest.approx(label.anchor)
            x, y = leader.start
            x0, y0, x1, y1 = label.box
            assert x0 <= x <= x1 and y0 <= y <= y1 and (x in (x0, x1) or y in (y0, y1))  # on the box's edge

    def test_anchors(self, drawing):
        """A body's label names its centre, a feature's its origin, in the view."""
        kb = tower(10)
        by_text = {label.text.split(" ")[0]: label.anchor for label in drawing.labels}
        assert by_text["B3"] == pytest.approx(drawing.project(kb.pose("B3")[:3, 3]))
        assert by_text["B3.top"] == pytest.approx(drawing.project(kb.placed("B3.top").origin))

    def test_in_the_svg(self, drawing):
        """Each body's group holds its label and leader; the features' group the features' labels."""
        root = ET.fromstring(to_svg(drawing))
        for g in root.findall(f"{SVG}g[@class='body']"):
            assert len(g.findall(f"{SVG}text[@class='label']")) == 1
            assert len(g.findall(f"{SVG}line[@class='leader']")) == 1
        features = root.find(f"{SVG}g[@class='features']")
        assert len(features.findall(f"{SVG}text[@class='label']")) == 18
        assert len(features.findall(f"{SVG}line[@class='leader']")) == 18

    def test_same_bytes(self):
        """The same file gives the same SVG."""
        assert to_svg(render(tower(10), "top")) == to_svg(render(tower(10), "top"))

    def test_without_feature_labels(self):
        drawing = render(tower(4), "top", feature_labels=False)
        assert [label.text for label in drawing.labels] == [f"B{i} {c}" for i, c in
                                                             enumerate(["TPR", "TPR", "TPR", "TPR"])]
        assert not drawing.in_group("features")


class TestPlacement:
    """place_labels: the first free candidate around the anchor, else the nearest free place, in order."""

    def test_first_candidate_above_right(self):
        (label,) = place_labels([LabelRequest("a", (100.0, 100.0), (30.0, 7.0))], 400, 300, 5.0)
        assert label.box == (105.0, 88.0, 135.0, 95.0)

    def test_second_takes_another_place_of_the_first_ring(self):
        requests = [LabelRequest("a", (100.0, 100.0), (30.0, 7.0)), LabelRequest("b", (100.0, 100.0), (30.0, 7.0))]
        a, b = place_labels(requests, 400, 300, 5.0)
        assert a.box == candidates((100.0, 100.0), (30.0, 7.0), 5.0)[0]
        assert b.box in candidates((100.0, 100.0), (30.0, 7.0), 5.0)[1:8] and not overlaps(a.box, b.box)

    def test_kept_inside_the_image(self):
        """An anchor at the right edge: the label goes left of it."""
        (label,) = place_labels([LabelRequest("a", (398.0, 150.0), (30.0, 7.0))], 400, 300, 5.0)
        assert label.box[2] <= 400 and label.box[0] < 398

    def test_obstacles_are_avoided(self):
        (label,) = place_labels([LabelRequest("a", (100.0, 30.0), (30.0, 7.0))], 400, 300, 5.0,
                                obstacles=[(0.0, 0.0, 400.0, 40.0)])
        assert label.box[1] >= 40

    def test_beyond_the_rings_the_nearest_free_place(self):
        """Forty labels on one anchor: past the rings, each takes the nearest free place; none overlap."""
        requests = [LabelRequest(f"L{i}", (200.0, 150.0), (40.0, 7.0)) for i in range(40)]
        placed = place_labels(requests, 400, 300, 5.0)
        assert_apart(placed)
        assert max(np.hypot(*(np.array(label.leader[0]) - label.leader[1])) for label in placed) > 4 * 5.0

    def test_no_room_at_all(self):
        """An image too small for two labels: the second is kept inside the image, overlapping (nothing else left)."""
        requests = [LabelRequest("a", (10.0, 8.0), (18.0, 7.0)), LabelRequest("b", (10.0, 8.0), (18.0, 7.0))]
        a, b = place_labels(requests, 20, 16, 2.0)
        assert all(0 <= c for c in b.box) and b.box[2] <= 20 and b.box[3] <= 16

    @settings(max_examples=60, deadline=None)
    @given(st.lists(st.tuples(st.floats(0, 400), st.floats(0, 300), st.integers(1, 8)), min_size=1, max_size=14))
    def test_never_overlap_when_there_is_room(self, wanted):
        """Whatever the anchors, labels of a few characters in a 400 x 300 image never overlap."""
        requests = [LabelRequest("x" * n, (x, y), (6.0 * n, 7.0)) for x, y, n in wanted]
        placed = place_labels(requests, 400, 300, 5.0)
        assert_apart(placed)
        assert [label.text for label in placed] == [r.text for r in requests]


class TestGroupCode:
    """A body that cannot move alone is labelled with the first group of its cooperative order that can."""

    def test_fig05_b4(self):
        """fig05-b4's B2 is FIX alone; with B1 (the first set kr groups lists that moves) it is TL, as kr dof says."""
        kb = KnowledgeBase.load(EXAMPLES / "fig05-b4.yaml")
        drawing = render(kb, "iso")
        (text,) = [p.text for p in drawing.in_group("body B2", "label")]
        assert kb.dof("B2").result.code == "FIX" and kb.dof(["B2", "B1"]).result.code == "TL"
        assert text == "B2 FIX (with B1: TL)"
        order = list(kb.cooperative_order("B2"))
        assert order[0] == ("B2",) and order[1] == ("B2", "B1")

    def test_movable_bodies_keep_their_own(self):
        kb = KnowledgeBase.load(EXAMPLES / "fig05-b4.yaml")
        texts = [p.text for p in render(kb, "iso").primitives if p.role == "label" and p.group.startswith("body ")]
        assert [t for t in texts if not t.startswith("B2 ")] == ["B3 TPR", "B1 TPR", "B4 TPR"]

    def test_no_group_moves(self):
        """piston's PISTON: every set of its order is FIX too (a slider-crank, to first order); the label says FIX."""
        kb = KnowledgeBase.load(EXAMPLES / "piston.yaml")
        assert all(kb.dof(s).result.code in ("FIX", "STATIONARY") for s in kb.cooperative_order("PISTON"))
        (text,) = [p.text for p in render(kb, "top").in_group("body PISTON", "label")]
        assert text == "PISTON FIX"
