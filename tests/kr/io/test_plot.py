"""kr.io.plot: the drawing's geometry, the PNG and SVG writers, and bad arguments."""

from __future__ import annotations

import struct
import xml.etree.ElementTree as ET
import zlib

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kr.errors import BoundError, ExportError
from kr.io.plot import (
    RELATION_COLOURS,
    VIEWS,
    Drawing,
    Line,
    Polyline,
    Text,
    block_corners,
    parse_size,
    render,
    to_png,
    to_svg,
    xml_attribute,
    xml_text,
)
from kr.kb.knowledge_base import KnowledgeBase
from tests.conftest import EXAMPLES

SVG = "{http://www.w3.org/2000/svg}"

#: Text XML can hold: its Char production (tab, line feed, carriage return, no other control).
XML_CHARS = st.characters(blacklist_categories=("Cs",)).filter(
    lambda c: c in "\t\n\r" or "\x20" <= c <= "\ud7ff" or "\ue000" <= c <= "\ufffd" or c >= "\U00010000")


def load(name: str) -> KnowledgeBase:
    return KnowledgeBase.load(EXAMPLES / name)


def chunks(data: bytes) -> list[tuple[bytes, bytes, int]]:
    """The PNG's chunks as (tag, data, stored CRC), after checking the signature."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    found, at = [], 8
    while at < len(data):
        (length,) = struct.unpack(">I", data[at:at + 4])
        tag, body = data[at + 4:at + 8], data[at + 8:at + 8 + length]
        (crc,) = struct.unpack(">I", data[at + 8 + length:at + 12 + length])
        found.append((tag, body, crc))
        at += 12 + length
    return found


def pixels(data: bytes) -> np.ndarray:
    """Decode a PNG written by to_png (RGB, 8 bits, filter 0 on every line), shape (h, w, 3)."""
    parts = chunks(data)
    width, height = struct.unpack(">II", parts[0][1][:8])
    raw = zlib.decompress(b"".join(body for tag, body, _ in parts if tag == b"IDAT"))
    rows = np.frombuffer(raw, dtype=np.uint8).reshape(height, 1 + 3 * width)
    assert not rows[:, 0].any()
    return rows[:, 1:].reshape(height, width, 3)


def endpoints(drawing: Drawing, group: str, role: str | None = "") -> np.ndarray:
    """Every point of the lines and polylines of ``group`` (of ``role``: a body's outline unless told), shape (n, 2)."""
    pts = []
    for p in drawing.in_group(group, role):
        if isinstance(p, Line):
            pts += [p.start, p.end]
        elif isinstance(p, Polyline):
            pts += list(p.points)
    return np.array(pts)


class TestPng:
    """to_png writes a valid PNG whose pixels are the drawing."""

    def test_valid_png(self):
        """Signature, IHDR size, the CRC of every chunk, and the decompressed size."""
        data = to_png(render(load("hinge.yaml"), "iso", (320, 200)))
        parts = chunks(data)
        assert [tag for tag, _, _ in parts][0] == b"IHDR" and parts[-1][0] == b"IEND"
        for tag, body, crc in parts:
            assert zlib.crc32(tag + body) & 0xFFFFFFFF == crc, tag
        width, height, depth, colour_type = struct.unpack(">IIBB", parts[0][1][:10])
        assert (width, height, depth, colour_type) == (320, 200, 8, 2)
        raw = zlib.decompress(b"".join(body for tag, body, _ in parts if tag == b"IDAT"))
        assert len(raw) == height * (1 + 3 * width)

    def test_line_pixels(self):
        """A horizontal line paints the pixels between its ends and nothing else."""
        drawing = Drawing(20, 10, "top", np.zeros((2, 4)), [Line((2, 5), (12, 5), "#ff0000")])
        img = pixels(to_png(drawing))
        red = np.all(img == (255, 0, 0), axis=2)
        assert red[5, 2:13].all() and red.sum() == 11

    def test_line_on_half_pixels(self):
        """A vertical line from y = 2.5 to 12.5 paints every row between (halves once rounded to even: dotted)."""
        drawing = Drawing(20, 16, "top", np.zeros((2, 4)), [Line((5, 2.5), (5, 12.5), "#ff0000")])
        red = np.all(pixels(to_png(drawing)) == (255, 0, 0), axis=2)
        assert red[3:14, 5].all() and red.sum() == 11

    @given(st.lists(st.tuples(st.floats(-5, 45), st.floats(-5, 35)), min_size=3, max_size=9))
    def test_filled_polygon_is_its_pixels(self, corners):
        """A filled polygon (any, even crossing itself; partly outside) paints exactly the pixels whose
        centres it holds by the even-odd rule, its outline aside (pixels on its edges are either)."""
        canvas = Drawing(40, 30, "top", np.zeros((2, 4)), [Polyline(tuple(corners), "#ffffff", 1.0, True, fill="#0000ff")],
                         background="#000000")
        img = pixels(to_png(canvas))
        blue, outline = np.all(img == (0, 0, 255), axis=2), np.all(img == (255, 255, 255), axis=2)
        pts = np.array(corners)
        a, b = pts, np.roll(pts, -1, axis=0)
        ys, xs = np.mgrid[0:30, 0:40]
        inside = np.zeros((30, 40), dtype=bool)
        near = np.zeros((30, 40), dtype=bool)
        for (xa, ya), (xb, yb) in zip(a, b, strict=True):
            spans = (ya <= ys) != (yb <= ys)
            with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
                at = xa + (ys - ya) * (xb - xa) / (yb - ya)
            inside ^= spans & (at <= xs)
            near |= spans & (np.abs(at - xs) < 1e-6)
        assert (blue == inside)[~near & ~outline].all()

    def test_wide_line(self):
        """A 2-pixel line is two pixels thick."""
        drawing = Drawing(20, 10, "top", np.zeros((2, 4)), [Line((2, 5), (12, 5), "#00ff00", 2.0)])
        green = np.all(pixels(to_png(drawing)) == (0, 255, 0), axis=2)
        assert green.sum() == 22 and green[5:7, 2:13].all()

    def test_out_of_image(self):
        """Lines and text partly outside the image are clipped, not an error."""
        drawing = Drawing(16, 16, "top", np.zeros((2, 4)),
                          [Line((-50, -50), (80, 90), "#000000", 2.0), Text((10, 12), "ABC", "#000000", 2)])
        assert pixels(to_png(drawing)).shape == (16, 16, 3)

    @pytest.mark.parametrize("char", list("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-.+()"))
    def test_font(self, char):
        """Each character the labels need has a glyph inside its 5x7 box, distinct from the unknown box."""
        def dots(text: str) -> np.ndarray:
            drawing = Drawing(12, 12, "top", np.zeros((2, 4)), [Text((3, 2), text, "#000000")])
            return np.all(pixels(to_png(drawing)) == 0, axis=2)

        ink = dots(char)
        assert ink.any() and not ink[:2].any() and not ink[9:].any() and not ink[:, :3].any() and not ink[:, 8:].any()
        assert (ink != dots("\x7f")).any()


class TestSvg:
    """to_svg writes SVG that xml.etree reads: a group per body, a text per label."""

    def test_groups_and_labels(self):
        kb = load("hinge.yaml")
        root = ET.fromstring(to_svg(render(kb, "iso")))
        assert root.tag == f"{SVG}svg" and root.get("width") == "800" and root.get("height") == "600"
        bodies = root.findall(f"{SVG}g[@class='body']")
        primitive = [n for n, o in kb.model.objects.items() if not o.is_assembly]
        assert [g.get("id") for g in bodies] == primitive
        for g in bodies:
            texts = [t.text for t in g.findall(f"{SVG}text")]
            assert texts == [f"{g.get('id')} {kb.dof(g.get('id')).result.code}"]
        legend = root.find(f"{SVG}g[@class='legend']")
        assert set(RELATION_COLOURS) <= {t.text for t in legend.findall(f"{SVG}text")}
        assert len(root.findall(f"{SVG}g[@class='relations']/{SVG}line")) == len(kb.relations())

    def test_no_labels(self):
        root = ET.fromstring(to_svg(render(load("hinge.yaml"), "top", labels=False)))
        assert root.findall(f"{SVG}g[@class='body']") and not root.findall(f"{SVG}g[@class='body']/{SVG}text")

    def test_escapes_text(self):
        drawing = Drawing(50, 20, "top", np.zeros((2, 4)), [Text((0, 0), "a<b&c", "#000000", 1, "legend")])
        assert ET.fromstring(to_svg(drawing)).find(f"{SVG}g/{SVG}text").text == "a<b&c"

    @given(text=st.text(XML_CHARS, min_size=1, max_size=40))
    def test_any_text_and_name_read_back(self, text):
        """A label and a body's name, whatever their characters, are read back as they were."""
        drawing = Drawing(50, 20, "top", np.zeros((2, 4)), [Text((0, 0), text, "#000000", 1, f"body {text}")])
        group = ET.fromstring(to_svg(drawing)).find(f"{SVG}g")
        assert group.get("id") == text and (group.find(f"{SVG}text").text or "") == text

    @pytest.mark.parametrize(("text", "as_text", "as_attribute"), [
        ("a&b<c>d", "a&amp;b&lt;c&gt;d", '"a&amp;b&lt;c&gt;d"'),
        ('say "hi"', 'say "hi"', '"say &quot;hi&quot;"'),
        ("l\nm\tn\r", "l\nm\tn&#13;", '"l&#10;m&#9;n&#13;"'),
    ], ids=["markup", "quotes", "line breaks"])
    def test_escaping(self, text, as_text, as_attribute):
        """What is escaped in text and in an attribute (without xml.sax, which imports urllib and ssl)."""
        assert (xml_text(text), xml_attribute(text)) == (as_text, as_attribute)


class TestGeometry:
    """Bodies and relations land where the poses put them, fitted to the image, y up."""

    def test_top_view_corners(self):
        """fig17's plank B2 (100 x 40 at the origin) spans the width between equal margins, y up."""
        drawing = render(load("fig17.yaml"), "top", (800, 600))
        pts = endpoints(drawing, "body B2")
        (x0, y0), (x1, y1) = pts.min(axis=0), pts.max(axis=0)
        assert x0 > 0 and x0 == pytest.approx(800 - x1)
        scale = (x1 - x0) / 100
        assert (y1 - y0) / 40 == pytest.approx(scale)
        near = drawing.project([50.0, 20.0, 30.0])  # the corner at +x, +y: right and up
        assert near == pytest.approx([x1, y0])
        assert np.unique(np.round(pts, 6), axis=0).shape == (4, 2)  # z collapses in the top view

    def test_project_top_view(self):
        """The top view is x right, y up, one scale for both."""
        m = render(load("fig05.yaml"), "top").world2image
        s = m[0, 0]
        assert s > 0 and m[:, :3] == pytest.approx(np.array([[s, 0, 0], [0, -s, 0]]))

    def test_rotated_block(self):
        """fig11b's B3 (posed by a matrix): its edges join the projections of its pose's corners."""
        kb = load("fig11b.yaml")
        obj = kb.model.objects["B3"]
        corners = block_corners(obj.size, kb.pose("B3"))
        for view in VIEWS:
            drawing = render(kb, view)
            expected = {tuple(np.round(p, 6)) for p in drawing.project(corners)}
            lines = [p for p in drawing.in_group("body B3", "") if isinstance(p, Line)]
            got = {tuple(np.round(pt, 6)) for p in lines for pt in (p.start, p.end)}
            assert got == expected and len(lines) == 12

    def test_cylinder_top_and_front(self):
        """hinge's vertical PIN: circles of radius r in the top view, silhouettes r off its axis in front."""
        kb = load("hinge.yaml")
        pin, obj = kb.pose("PIN"), kb.model.objects["PIN"]
        top = render(kb, "top")
        centre, scale = top.project(pin[:3, 3]), top.world2image[0, 0]
        circles = [p for p in top.in_group("body PIN", "") if isinstance(p, Polyline)]
        assert len(circles) == 2
        for c in circles:
            assert np.linalg.norm(np.array(c.points) - centre, axis=1) == pytest.approx(obj.radius * scale)
        assert not [p for p in top.in_group("body PIN", "") if isinstance(p, Line)]  # seen along its axis
        front = render(kb, "front")
        centre, scale = front.project(pin[:3, 3]), front.world2image[0, 0]
        sides = [p for p in front.in_group("body PIN", "") if isinstance(p, Line)]
        assert sorted(round(abs(p.start[0] - centre[0]) / scale, 6) for p in sides) == [obj.radius] * 2
        assert all(abs(p.end[1] - p.start[1]) == pytest.approx(obj.length * scale) for p in sides)

    @pytest.mark.parametrize("view", ["top", "front", "iso"])
    def test_sphere_is_a_circle_in_every_view(self, view):
        """ball.yaml's BALL: one closed circle of its radius about its centre, whatever the view."""
        kb = load("ball.yaml")
        drawing = render(kb, view)
        centre, scale = drawing.project(kb.pose("BALL")[:3, 3]), np.linalg.norm(drawing.world2image[0, :3])
        (outline,) = [p for p in drawing.in_group("body BALL", "") if isinstance(p, Polyline)]
        assert outline.closed and not [p for p in drawing.in_group("body BALL", "") if isinstance(p, Line)]
        radius = kb.model.objects["BALL"].radius
        assert np.linalg.norm(np.array(outline.points) - centre, axis=1) == pytest.approx(radius * scale)

    @pytest.mark.parametrize("name", ["hinge.yaml", "bolt.yaml", "piston.yaml", "fig15.yaml"])
    def test_relation_segments(self, name):
        """Each relation's segment joins its features' origins (attached: its bodies' origins), in its colour."""
        kb = load(name)
        drawing = render(kb, "iso")
        segments = [p for p in drawing.in_group("relations") if isinstance(p, Line)]
        assert len(segments) == len(kb.relations())
        for rel, seg in zip(kb.relations(), segments, strict=True):
            first, second = kb.net.get1(rel, "first"), kb.net.get1(rel, "second")
            kind = next(k for k in RELATION_COLOURS if kb.net.isa(rel, k))
            if kind == "attached":
                ends = [kb.pose(first)[:3, 3], kb.pose(second)[:3, 3]]
            else:
                ends = [kb.placed(first).origin, kb.placed(second).origin]
            assert seg.colour == RELATION_COLOURS[kind]
            assert np.array([seg.start, seg.end]) == pytest.approx(drawing.project(np.array(ends)))

    def test_relation_colours_distinct(self):
        assert len(set(RELATION_COLOURS.values())) == 4 and list(RELATION_COLOURS) == [
            "against", "fit", "thread", "attached"]

    def test_stationary_darker_and_hatched(self):
        """hinge's stationary FRAME is darker than a moving leaf and hatched; the leaf is not."""
        drawing = render(load("hinge.yaml"), "iso")
        frame = [p for p in drawing.in_group("body FRAME", "") if isinstance(p, Line)]
        leaf = [p for p in drawing.in_group("body LEAF2", "") if isinstance(p, Line)]
        assert len(frame) > 12 and len(leaf) == 12

        def brightness(colour: str) -> int:
            return sum(int(colour[i:i + 2], 16) for i in (1, 3, 5))

        assert max(brightness(p.colour) for p in frame if p.width == 2.0) < brightness(leaf[0].colour)

    @pytest.mark.parametrize("view", list(VIEWS))
    @pytest.mark.parametrize("size", [(800, 600), (200, 500), (16, 16)], ids=["wide", "tall", "tiny"])
    def test_inside_image(self, view, size):
        """Every body's points and every relation's ends lie inside the image (markers may be cut)."""
        drawing = render(load("piston.yaml"), view, size)
        ends = [pt for p in drawing.in_group("relations") if isinstance(p, Line) for pt in (p.start, p.end)]
        for group, pts in [(g, endpoints(drawing, g, None)) for g in drawing.groups() if g.startswith("body ")] \
                + [("relations", np.array(ends))]:
            assert (pts >= -1e-6).all() and (pts <= np.array(size) + 1e-6).all(), group

    def test_labels(self):
        """Each body's label is its name and DOF code; --no-labels leaves them out."""
        kb = load("fig17.yaml")
        texts = [p.text for p in render(kb, "top").primitives if isinstance(p, Text) and p.group.startswith("body ")]
        assert texts == [f"{n} {kb.dof(n).result.code}" for n in kb.model.objects]
        assert not [p for p in render(kb, "top", labels=False).primitives
                    if isinstance(p, Text) and p.group != "legend"]

    def test_labels_inside(self):
        """drawer's BACK sits at the right edge; its label is moved left to stay in the image."""
        drawing = render(load("drawer.yaml"), "top")
        for p in drawing.primitives:
            if isinstance(p, Text):
                assert 0 <= p.at[0] and p.at[0] + p.size[0] <= drawing.width, p.text

    def test_labels_do_not_overlap(self):
        """fig17's stacked bodies share a centre in the top view; their labels are moved apart."""
        boxes = [(p.at[0], p.at[1], p.at[0] + p.size[0], p.at[1] + p.size[1])
                 for p in render(load("fig17.yaml"), "top").primitives if isinstance(p, Text) and p.group != "legend"]
        for i, a in enumerate(boxes):
            for b in boxes[i + 1:]:
                assert not (a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3])


@pytest.mark.parametrize("view", list(VIEWS))
@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.yaml")), ids=lambda p: p.stem)
def test_every_example(path, view):
    """Every example draws in every view and writes as PNG and SVG."""
    drawing = render(KnowledgeBase.load(path), view, (400, 300))
    assert drawing.bodies() and to_png(drawing).startswith(b"\x89PNG")
    ET.fromstring(to_svg(drawing))


class TestBadArguments:
    """Unknown views and sizes out of range are refused with a message."""

    def test_unknown_view(self):
        with pytest.raises(ExportError, match="expected a view among iso, top, front, side, got 'back'"):
            render(load("fig05.yaml"), "back")

    @pytest.mark.parametrize("size", [(0, 100), (100, 9000), (10.5, 100), (100,)], ids=["zero", "huge", "float", "one"])
    def test_bad_size(self, size):
        with pytest.raises(BoundError, match="expected an image size"):
            render(load("fig05.yaml"), "top", size)

    @pytest.mark.parametrize("text, expected", [
        ("800x600", (800, 600)), (" 320X240 ", (320, 240)), ("16x8192", (16, 8192)),
        ("800", BoundError), ("axb", BoundError), ("800x-6", BoundError), ("15x100", BoundError), ("", BoundError),
    ], ids=["plain", "upper", "bounds", "one", "letters", "negative", "small", "empty"])
    def test_parse_size(self, text, expected):
        if isinstance(expected, type):
            with pytest.raises(expected, match="expected an image size WxH"):
                parse_size(text)
        else:
            assert parse_size(text) == expected
