"""kr.io.plot's contact patches: where an against's two surfaces touch, computed and drawn visibly."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kr.geometry.features import block_features, place
from kr.geometry.transforms import matrix_from_axis_angle
from kr.io.plot import OTHER_COLOURS, RELATION_COLOURS, Dot, Line, Polyline, Text, render, to_png, to_svg
from kr.io.plot.contacts import AREA, LINE, POINT, RING, contact_patch
from kr.kb.knowledge_base import KnowledgeBase
from tests.conftest import EXAMPLES
from tests.kr.io.test_plot import pixels

SVG = "{http://www.w3.org/2000/svg}"


def kb_of(objects: str, relations: str) -> KnowledgeBase:
    return KnowledgeBase.from_text(f"assembly: t\nobjects:\n{objects}\nrelations:\n{relations}\n")


def patch_of(kb: KnowledgeBase, rel: str):
    first, second = kb.net.get1(rel, "first"), kb.net.get1(rel, "second")
    return contact_patch(rel, kb.placed(first), kb.placed(second))


def area(points: np.ndarray, normal: np.ndarray) -> float:
    """The area of a planar polygon given in 3-D, seen along ``normal``."""
    total = np.zeros(3)
    for a, b in zip(points, np.roll(points, -1, axis=0), strict=True):
        total += np.cross(a, b)
    return abs(float(total @ normal)) / 2


def as_set(points: np.ndarray) -> set[tuple[float, ...]]:
    return {tuple(np.round(p, 6) + 0.0) for p in points}


def lighter(tint: str, colour: str) -> list[bool]:
    """Is each channel of ``tint`` lighter than ``colour``'s?"""
    return [int(tint[i:i + 2], 16) > int(colour[i:i + 2], 16) for i in (1, 3, 5)]


class TestFlat:
    """Two flat faces touch where their outlines overlap: the intersection, filled."""

    def test_a_block_on_a_plank(self):
        """fig17's B1 (30 x 30) on the plank B2 (100 x 40): the patch is B1's whole bottom, at z = 30."""
        kb = KnowledgeBase.load(EXAMPLES / "fig17.yaml")
        p = patch_of(kb, "against:B1.bottom:B2.top")
        assert p.shape == AREA
        assert as_set(p.points) == {(x, y, 30.0) for x in (-15.0, 15.0) for y in (-15.0, 15.0)}

    def test_offset_blocks_overlap_in_part(self):
        """A block half off the one below: the patch is the rectangle both cover (10 x 15 = 150)."""
        kb = kb_of("  A: {shape: block, size: [20, 20, 10], pose: {xyz: [0, 0, 5]}}\n"
                   "  B: {shape: block, size: [20, 20, 10], pose: {xyz: [10, 5, 15]}}",
                   "  - against: [B.bottom, A.top]")
        p = patch_of(kb, "against:B.bottom:A.top")
        assert p.shape == AREA and area(p.points, np.array([0, 0, 1.0])) == pytest.approx(150)
        lo, hi = p.points.min(axis=0), p.points.max(axis=0)
        assert lo == pytest.approx([0, -5, 10]) and hi == pytest.approx([10, 10, 10])

    def test_a_disc_over_an_edge(self):
        """A cylinder standing across a block's edge: the part of its end inside the block's top, a half disc."""
        kb = kb_of("  A: {shape: block, size: [20, 20, 10], pose: {xyz: [0, 0, 5]}}\n"
                   "  C: {shape: cylinder, radius: 4, length: 10, pose: {xyz: [10, 0, 15]}}",
                   "  - against: [C.bottom, A.top]")
        p = patch_of(kb, "against:C.bottom:A.top")
        assert p.shape == AREA and p.points[:, 0].max() == pytest.approx(10)
        half_disc = area(p.points, np.array([0, 0, 1.0]))
        assert half_disc == pytest.approx(np.pi * 16 / 2, rel=0.01)

    def test_drawn_filled_in_its_colour(self):
        """Each patch is a filled polygon in group contacts, at the projection of its corners; SVG says so."""
        kb = KnowledgeBase.load(EXAMPLES / "fig17.yaml")
        drawing = render(kb, "iso")
        polygons = drawing.in_group("contacts", "patch area")
        assert len(polygons) == len(drawing.patches) == len(kb.relations()) == 4
        for prim, p in zip(polygons, drawing.patches, strict=True):
            assert isinstance(prim, Polyline) and prim.closed and prim.colour == RELATION_COLOURS["against"]
            assert prim.fill is not None and all(lighter(prim.fill, prim.colour))
            assert np.array(prim.points) == pytest.approx(drawing.project(p.points))
        assert drawing.groups()[0] == "contacts"  # under the edges
        root = ET.fromstring(to_svg(drawing))
        shown = root.findall(f"{SVG}g[@class='contacts']/{SVG}polygon[@class='patch area']")
        assert len(shown) == 4 and all(s.get("fill") == polygons[0].fill for s in shown)

    def test_filled_in_the_png(self):
        """The PNG tints the patch: a pixel inside B1's bottom in the top view is neither white nor bare."""
        drawing = render(KnowledgeBase.load(EXAMPLES / "fig17.yaml"), "top", (200, 150), labels=False)
        without = render(KnowledgeBase.load(EXAMPLES / "fig17.yaml"), "top", (200, 150), labels=False)
        without.primitives = [p for p in without.primitives if p.group != "contacts"]
        x, y = (int(round(c)) for c in drawing.project([5.0, 5.0, 30.0]))
        assert tuple(pixels(to_png(without))[y, x]) == (255, 255, 255)
        assert tuple(pixels(to_png(drawing))[y, x]) != (255, 255, 255)


class TestCurved:
    """A line contact is a thick segment, a point contact a dot, a seated sphere its rim."""

    def test_roller_line(self):
        """roller.yaml: the roller (length 60 along x) touches the table along x from -30 to 30 at z = 0."""
        kb = KnowledgeBase.load(EXAMPLES / "roller.yaml")
        p = patch_of(kb, kb.relations()[0])
        assert p.shape == LINE and as_set(p.points) == {(-30.0, 0.0, 0.0), (30.0, 0.0, 0.0)}
        drawing = render(kb, "iso")
        (line,) = drawing.in_group("contacts")
        assert isinstance(line, Line) and line.role == "patch line" and line.width >= 3
        assert np.array([line.start, line.end]) == pytest.approx(drawing.project(p.points))

    def test_roller_over_the_edge_is_cut_to_the_face(self):
        """A roller overhanging the table's end: its line stops at the table's edge."""
        kb = kb_of("  T: {shape: block, size: [100, 40, 10], pose: {xyz: [0, 0, -5]}}\n"
                   "  R: {shape: cylinder, radius: 5, length: 60, pose: {xyz: [40, 0, 5], rpy: [0, 90, 0]}}",
                   "  - against: [R.side, T.top]")
        p = patch_of(kb, kb.relations()[0])
        assert p.shape == LINE and as_set(p.points) == {(10.0, 0.0, 0.0), (50.0, 0.0, 0.0)}

    def test_two_sides(self):
        """Two parallel rollers side by side: the line between them, where both reach."""
        kb = kb_of("  A: {shape: cylinder, radius: 5, length: 60, pose: {xyz: [0, 0, 5], rpy: [0, 90, 0]}}\n"
                   "  B: {shape: cylinder, radius: 5, length: 40, pose: {xyz: [5, 10, 5], rpy: [0, 90, 0]}}",
                   "  - against: [A.side, B.side]")
        p = patch_of(kb, kb.relations()[0])
        assert p.shape == LINE and as_set(p.points) == {(-15.0, 5.0, 5.0), (25.0, 5.0, 5.0)}

    @pytest.mark.parametrize(("objects", "relation", "point"), [
        ("  T: {shape: block, size: [200, 100, 10], pose: {xyz: [0, 0, -5]}}\n"
         "  S: {shape: sphere, radius: 5, pose: {xyz: [20, 10, 5]}}", "[S.surface, T.top]", (20, 10, 0)),
        ("  S: {shape: sphere, radius: 5, pose: {xyz: [0, 0, 0]}}\n"
         "  P: {shape: sphere, radius: 3, pose: {xyz: [8, 0, 0]}}", "[S.surface, P.surface]", (5, 0, 0)),
        ("  C: {shape: cylinder, radius: 5, length: 40, pose: {xyz: [0, 0, 0], rpy: [0, 90, 0]}}\n"
         "  S: {shape: sphere, radius: 2, pose: {xyz: [3, 0, 7]}}", "[S.surface, C.side]", (3, 0, 5)),
    ], ids=["on a plane", "on a sphere", "on a side"])
    def test_point(self, objects, relation, point):
        """A sphere touches at one point, drawn as a dot there."""
        kb = kb_of(objects, f"  - against: {relation}")
        p = patch_of(kb, kb.relations()[0])
        assert p.shape == POINT and p.points[0] == pytest.approx(point)
        drawing = render(kb, "front")
        (dot,) = drawing.in_group("contacts")
        assert isinstance(dot, Dot) and dot.role == "patch point"
        assert dot.centre == pytest.approx(drawing.project(np.array(point, dtype=float)))

    def test_seated_sphere_ring(self):
        """ball.yaml's SEAT in PLATE.H (radius 3, mouth at z = 10): the rim, a ring drawn closed."""
        kb = KnowledgeBase.load(EXAMPLES / "ball.yaml")
        p = patch_of(kb, "against:SEAT.surface:PLATE.H")
        assert p.shape == RING
        assert np.linalg.norm(p.points - [-40, 0, 10], axis=1) == pytest.approx(3.0)
        drawing = render(kb, "iso")
        rings = drawing.in_group("contacts", "patch ring")
        assert len(rings) == 1 and isinstance(rings[0], Polyline) and rings[0].closed

    @pytest.mark.parametrize("name", ["hinge.yaml", "bolted-joint-nut.yaml", "fig15.yaml"])
    def test_only_againsts_have_patches(self, name):
        """Fits, threads and attachments draw no patch (their segment only); each against has one."""
        kb = KnowledgeBase.load(EXAMPLES / name)
        drawing = render(kb, "iso")
        againsts = [rel for rel in kb.relations() if kb.net.isa(rel, "against")]
        assert len(againsts) < len(kb.relations())
        assert [p.relation for p in drawing.patches] == againsts
        assert len(drawing.in_group("contacts")) == len(againsts)


class TestOtherKinds:
    """A relation kind the plot does not know (a new one, such as a joint) is drawn, not refused."""

    def test_unknown_kind_gets_a_colour_and_a_legend_entry(self):
        kb = KnowledgeBase.load(EXAMPLES / "fig05.yaml")
        kb.net.generic("coupling", ("relation",))
        order = 1 + max(kb.net.get1(rel, "order") for rel in kb.relations())
        kb.net.instance("coupling:B1:B3", ("coupling",), {
            "first": {"value": ["B1"]}, "second": {"value": ["B3"]}, "bodies": {"value": ["B1", "B3"]},
            "order": {"value": [order]}})
        drawing = render(kb, "iso")
        segments = [p for p in drawing.in_group("relations") if isinstance(p, Line)]
        assert len(segments) == len(kb.relations())
        last = segments[-1]
        assert last.colour == OTHER_COLOURS[0] and last.colour not in RELATION_COLOURS.values()
        ends = drawing.project(np.array([kb.pose("B1")[:3, 3], kb.pose("B3")[:3, 3]]))
        assert np.array([last.start, last.end]) == pytest.approx(ends)  # a relation between bodies joins their origins
        assert "coupling" in [p.text for p in drawing.in_group("legend") if isinstance(p, Text)]
        assert [p.relation for p in drawing.patches] == [r for r in kb.relations() if r.startswith("against")]


class TestLaws:
    """The flat patch is the outlines' intersection: its area is the overlap's, whatever the placing."""

    @given(dx=st.floats(-25, 25), dy=st.floats(-25, 25), turn=st.sampled_from([0, 90, 180, 270]),
           sx=st.floats(2, 30), sy=st.floats(2, 30), spin=st.floats(-180, 180))
    def test_block_on_block_area(self, dx, dy, turn, sx, sy, spin):
        """A block (sx x sy) on a 20 x 30 block, shifted and turned by quarter turns about z, the pair moved
        anywhere: the patch's area is the rectangles' overlap, (overlap in x) * (overlap in y)."""
        base = np.eye(4)
        base[:3, :3] = matrix_from_axis_angle([1, 2, 3], np.radians(spin))
        base[:3, 3] = [7, -3, 11]
        top = np.eye(4)
        top[:3, :3] = matrix_from_axis_angle([0, 0, 1], np.radians(turn))
        top[:3, 3] = [dx, dy, 10]
        lower = place(block_features("A", (20, 30, 10))["top"], base)
        upper = place(block_features("B", (sx, sy, 10))["bottom"], base @ top)
        wx, wy = (sx, sy) if turn in (0, 180) else (sy, sx)
        ox = max(0.0, min(10, dx + wx / 2) - max(-10, dx - wx / 2))
        oy = max(0.0, min(15, dy + wy / 2) - max(-15, dy - wy / 2))
        p = contact_patch("r", upper, lower)
        if ox * oy < 1e-6:
            assert p is None or area(p.points, base[:3, 2]) == pytest.approx(0, abs=1e-6)
            return
        assert p is not None and p.shape == AREA
        assert area(p.points, base[:3, 2]) == pytest.approx(ox * oy, rel=1e-9, abs=1e-9)
        on_plane = (p.points - lower.origin) @ base[:3, 2]
        assert on_plane == pytest.approx(0, abs=1e-9)


@pytest.mark.parametrize("view", ["iso", "top", "front", "side"])
@pytest.mark.parametrize("path", sorted((EXAMPLES / "joints").glob("*.yaml")), ids=lambda p: p.stem)
def test_joints_drawn_as_a_kind_of_their_own(path, view):
    """examples/joints: each joint (a relation between bodies) is a segment between its bodies' origins, in a
    colour none of the four kinds has, with a legend entry; no patch."""
    kb = KnowledgeBase.load(path)
    drawing = render(kb, view, (400, 300))
    segments = [p for p in drawing.in_group("relations") if isinstance(p, Line)]
    joints = [rel for rel in kb.relations() if kb.net.isa(rel, "joint")]
    assert joints and len(segments) == len(kb.relations())
    for rel, seg in zip(kb.relations(), segments, strict=True):
        if rel in joints:
            a, b = kb.net.get1(rel, "first"), kb.net.get1(rel, "second")
            ends = drawing.project(np.array([kb.pose(a)[:3, 3], kb.pose(b)[:3, 3]]))
            assert np.array([seg.start, seg.end]) == pytest.approx(ends)
            assert seg.colour in OTHER_COLOURS
    assert "joint" in [p.text for p in drawing.in_group("legend") if isinstance(p, Text)]
    assert not [p for p in drawing.patches if p.relation in joints]
    ET.fromstring(to_svg(drawing))
