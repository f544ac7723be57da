"""Orthographic drawings of an assembly and its relations, written as PNG or SVG.

- :func:`render` -- the :class:`Drawing` of a knowledge base in one view: every block
  as its 12 edges, every cylinder as its end circles and silhouette lines, every sphere
  as its outline (a circle in the view plane), stationary
  bodies darker and hatched, each relation a coloured segment between its two features'
  origins, body labels with their DOF codes, and a legend.
- :class:`Drawing` -- the primitives in image coordinates and the world-to-image map
  they were drawn with (:meth:`Drawing.project`).
- :class:`Line`, :class:`Polyline`, :class:`Text` -- the primitives; each names its
  ``group``: ``"body NAME"``, ``"relations"`` or ``"legend"``.
- :func:`to_png`, :func:`to_svg` -- the drawing as PNG bytes or SVG text
  (:func:`png_from_pixels` -- any RGB array as PNG, from zlib and struct alone).
- :func:`parse_size`, :func:`check_size`, :func:`view_rotation` -- checked arguments.
- :func:`xml_text`, :func:`xml_attribute` -- text escaped for SVG.
- :func:`block_corners` -- a block's corners in the world.
- :data:`VIEWS`, :data:`RELATION_COLOURS` -- the views and the colour of each relation kind.

Glossary: *u*, *v* -- view coordinates in world units (u right, v up); image
coordinates are pixels, x right and y down, so the world's up is the image's -y.
``scale`` -- pixels per world unit; a ``Point`` is ``(x, y)`` in the image.
The PNG font is 5x7 dots a glyph, drawn ``Text.scale`` pixels a dot.
"""

from __future__ import annotations

import re
import struct
import zlib
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from kr.errors import BoundError, ExportError
from kr.geometry.formatting import number_text
from kr.geometry.tolerance import DRAWING_DECIMALS, DRAWING_ROUNDING, ROUNDING, SVG_PIXEL_ROUNDING

if TYPE_CHECKING:
    from kr.kb.knowledge_base import KnowledgeBase

__all__ = [
    "VIEWS", "RELATION_COLOURS", "Point", "Line", "Polyline", "Text", "Drawing",
    "render", "to_png", "to_svg", "png_from_pixels", "parse_size", "check_size", "view_rotation",
    "block_corners", "xml_text", "xml_attribute", "MIN_SIZE", "MAX_SIZE",
]

Point = tuple[float, float]

#: Each view's rotation, rows right, up and towards the viewer, in world coordinates.
VIEWS: dict[str, np.ndarray] = {
    "iso": np.array([[1 / np.sqrt(2), 1 / np.sqrt(2), 0.0],
                     [-1 / np.sqrt(6), 1 / np.sqrt(6), 2 / np.sqrt(6)],
                     [1 / np.sqrt(3), -1 / np.sqrt(3), 1 / np.sqrt(3)]]),
    "top": np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, 1]]),
    "front": np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]]),
    "side": np.array([[0.0, 1, 0], [0, 0, 1], [1, 0, 0]]),
}

#: The relation kinds in legend order, each with its colour.
RELATION_COLOURS: dict[str, str] = {
    "against": "#d62728", "fit": "#2ca02c", "thread": "#9467bd", "attached": "#ff7f0e",
}

MIN_SIZE, MAX_SIZE = 16, 8192

_BACKGROUND = "#ffffff"
_BODY = "#1f5fa8"
_STATIONARY = "#303030"
_HATCH = "#a0a0a0"
_INK = "#000000"
_CIRCLE_POINTS = 48
_HATCH_SPACING = 8.0
_MARKER = 4.0  # half-size of a relation end's diamond, pixels
_LABEL_TRIES = 12


@dataclass(frozen=True)
class Line:
    """A straight segment from ``start`` to ``end``, ``width`` pixels wide."""

    start: Point
    end: Point
    colour: str
    width: float = 1.0
    group: str = ""


@dataclass(frozen=True)
class Polyline:
    """Segments through ``points`` in order, back to the first when ``closed``."""

    points: tuple[Point, ...]
    colour: str
    width: float = 1.0
    closed: bool = False
    group: str = ""

    def segments(self) -> np.ndarray:
        """The segments as rows ``x0, y0, x1, y1``, shape (n, 4)."""
        pts = np.asarray(self.points, dtype=np.float64).reshape(-1, 2)
        ends = np.roll(pts, -1, axis=0) if self.closed else pts[1:]
        starts = pts if self.closed else pts[:-1]
        return np.hstack([starts, ends])


@dataclass(frozen=True)
class Text:
    """A line of text whose box has its top-left corner at ``at``; glyphs ``scale`` pixels a dot."""

    at: Point
    text: str
    colour: str
    scale: int = 1
    group: str = ""

    @property
    def size(self) -> tuple[float, float]:
        """The text box's width and height in pixels."""
        return 6.0 * self.scale * len(self.text), 7.0 * self.scale


Primitive = Line | Polyline | Text


@dataclass
class Drawing:
    """Primitives in image coordinates, in drawing order, and the map that placed them.

    ``world2image`` is a 2x4 matrix: ``image_xy = world2image @ (x, y, z, 1)``.
    """

    width: int
    height: int
    view: str
    world2image: np.ndarray
    primitives: list[Primitive] = field(default_factory=list)
    background: str = _BACKGROUND

    def project(self, points: np.ndarray | Sequence[float]) -> np.ndarray:
        """World points, shape (n, 3) or (3,), as image points, shape (n, 2) or (2,)."""
        p = np.asarray(points, dtype=np.float64)
        flat = p.reshape(-1, 3)
        xy = flat @ self.world2image[:, :3].T + self.world2image[:, 3]
        return xy.reshape(p.shape[:-1] + (2,))

    def groups(self) -> list[str]:
        """The primitives' groups, in order of first appearance."""
        return list(dict.fromkeys(p.group for p in self.primitives))

    def in_group(self, group: str) -> list[Primitive]:
        """The primitives of ``group`` (``"body NAME"``, ``"relations"``, ``"legend"``)."""
        return [p for p in self.primitives if p.group == group]

    def bodies(self) -> list[str]:
        """The names of the bodies drawn."""
        return [g.split(" ", 1)[1] for g in self.groups() if g.startswith("body ")]


def check_size(size: Sequence[int]) -> tuple[int, int]:
    """``size`` as ``(width, height)`` if both are whole numbers from MIN_SIZE to MAX_SIZE.

    Raises
    ------
    BoundError
        Not two whole numbers in range.
    """
    ok = (len(size) == 2 and all(isinstance(n, (int, np.integer)) and not isinstance(n, bool) for n in size)
          and all(MIN_SIZE <= n <= MAX_SIZE for n in size))
    if not ok:
        raise BoundError(f"expected an image size of two whole numbers from {MIN_SIZE} to {MAX_SIZE}, "
                         f"got {tuple(size)!r}")
    return int(size[0]), int(size[1])


def parse_size(text: str) -> tuple[int, int]:
    """``"WxH"`` (such as ``"800x600"``) as ``(width, height)``.

    Raises
    ------
    BoundError
        Not of the form WxH, or a number out of range.

    Example
    -------
    >>> parse_size("800x600")
    (800, 600)
    """
    match = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if match is None:
        raise BoundError(f"expected an image size WxH such as '800x600', got {text!r}")
    try:
        return check_size((int(match[1]), int(match[2])))
    except BoundError as err:
        raise BoundError(f"expected an image size WxH with each number from {MIN_SIZE} to {MAX_SIZE}, "
                         f"got {text!r}") from err


def view_rotation(view: str) -> np.ndarray:
    """The rotation of ``view`` (rows right, up, towards the viewer).

    Raises
    ------
    ExportError
        An unknown view.
    """
    try:
        return VIEWS[view]
    except KeyError:
        raise ExportError(f"expected a view among {', '.join(VIEWS)}, got {view!r}") from None


# --- geometry in the world ------------------------------------------------------------

def block_corners(size: Sequence[float], body2world: np.ndarray) -> np.ndarray:
    """The 8 corners of a block centred on its frame, in world coordinates, shape (8, 3).

    Corner ``i`` has bit 2 of ``i`` set on the +x side, bit 1 on +y, bit 0 on +z.
    """
    half = np.asarray(size, dtype=np.float64) / 2
    signs = np.array([[(i >> 2) & 1, (i >> 1) & 1, i & 1] for i in range(8)]) * 2 - 1
    return (signs * half) @ np.asarray(body2world)[:3, :3].T + np.asarray(body2world)[:3, 3]


#: The 12 edges of a block: pairs of corners differing in one bit.
_EDGES = [(i, i | bit) for i in range(8) for bit in (1, 2, 4) if not i & bit]


def _block_edges(size: Sequence[float], body2world: np.ndarray) -> np.ndarray:
    """The 12 edges of a centred block as world segments, shape (12, 2, 3)."""
    corners = block_corners(size, body2world)
    return np.array([[corners[i], corners[j]] for i, j in _EDGES])


def _cylinder_outline(radius: float, length: float, body2world: np.ndarray,
                      towards_viewer: np.ndarray) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """A centred cylinder (axis local z): its two end circles (closed) and its silhouette segments."""
    rot, centre = body2world[:3, :3], body2world[:3, 3]
    axis, e1, e2 = rot[:, 2], rot[:, 0], rot[:, 1]
    t = np.linspace(0.0, 2 * np.pi, _CIRCLE_POINTS, endpoint=False)
    ring = radius * (np.outer(np.cos(t), e1) + np.outer(np.sin(t), e2))
    ends = [centre - axis * length / 2, centre + axis * length / 2]
    circles = [ring + end for end in ends]
    side = np.cross(axis, towards_viewer)
    norm = np.linalg.norm(side)
    if norm < DRAWING_ROUNDING:  # seen along its axis: the circles are the outline
        return circles, []
    side *= radius / norm
    return circles, [np.array([ends[0] + s, ends[1] + s]) for s in (side, -side)]


def _sphere_outline(radius: float, body2world: np.ndarray, rot: np.ndarray) -> list[np.ndarray]:
    """A sphere's outline seen in the view: the circle of its radius about its centre, across the line of sight."""
    t = np.linspace(0.0, 2 * np.pi, _CIRCLE_POINTS, endpoint=False)
    return [body2world[:3, 3] + radius * (np.outer(np.cos(t), rot[0]) + np.outer(np.sin(t), rot[1]))]


@dataclass
class _Body:
    name: str
    stationary: bool
    centre: np.ndarray
    segments: list[np.ndarray]  # open world polylines, each (n, 3)
    loops: list[np.ndarray]  # closed world polylines

    def points(self) -> np.ndarray:
        return np.vstack(self.segments + self.loops)


def _bodies(kb: KnowledgeBase, rot: np.ndarray) -> list[_Body]:
    found = []
    for name, obj in kb.model.objects.items():
        if obj.is_assembly:
            continue
        pose = kb.pose(name)
        segments: list[np.ndarray]
        loops: list[np.ndarray]
        if obj.shape == "block" and obj.size is not None:
            segments, loops = list(_block_edges(obj.size, pose)), []
        elif obj.shape == "cylinder" and obj.radius is not None and obj.length is not None:
            loops, segments = _cylinder_outline(obj.radius, obj.length, pose, rot[2])
        elif obj.shape == "sphere" and obj.radius is not None:
            loops, segments = _sphere_outline(obj.radius, pose, rot), []
        else:  # the loader gives every solid its dimensions
            raise ExportError(f"object {name}: expected a block with a size, a cylinder with radius and length, "
                              "or a sphere with a radius")
        found.append(_Body(name, kb.is_stationary(name), pose[:3, 3], segments, loops))
    return found


def _relation_kind(kb: KnowledgeBase, rel: str) -> str:
    return next((kind for kind in RELATION_COLOURS if kb.net.isa(rel, kind)), "against")


def _relation_ends(kb: KnowledgeBase, rel: str, kind: str) -> np.ndarray:
    """The world points a relation joins: its features' origins, or the attached bodies' origins."""
    refs = (kb.net.get1(rel, "first"), kb.net.get1(rel, "second"))
    if kind == "attached":
        return np.array([kb.pose(ref)[:3, 3] for ref in refs])
    return np.array([kb.placed(ref).origin for ref in refs])


# --- layout ---------------------------------------------------------------------------

def _fit(uv: np.ndarray, size: tuple[int, int], top: float, margin: float) -> tuple[float, np.ndarray]:
    """The scale and offset that fit the view points ``uv`` in the image below ``top``, y up."""
    width, height = size
    lo, hi = (uv.min(axis=0), uv.max(axis=0)) if len(uv) else (np.zeros(2), np.zeros(2))
    extent = hi - lo
    room = np.array([width - 2 * margin, height - top - 2 * margin], dtype=np.float64).clip(1.0)
    ratios = [room[i] / extent[i] for i in (0, 1) if extent[i] > ROUNDING]
    scale = min(ratios) if ratios else 1.0
    middle = (lo + hi) / 2
    centre = np.array([width / 2, top + margin + room[1] / 2])
    offset = np.array([centre[0] - scale * middle[0], centre[1] + scale * middle[1]])
    return scale, offset


def _text_scale(size: tuple[int, int]) -> int:
    return 1 if min(size) < 400 else 2


def _legend(title: str, size: tuple[int, int], margin: float, scale: int) -> tuple[list[Primitive], float]:
    """The legend's primitives, flowed left to right from the top-left corner, and the height used."""
    row = 7 * scale + 6
    swatch, gap = 6 * scale * 3, 3 * scale
    x, y = margin, margin / 2
    items: list[Primitive] = []

    def place(width: float) -> tuple[float, float]:
        nonlocal x, y
        if x > margin and x + width > size[0] - margin / 2:
            x, y = margin, y + row
        at = (x, y)
        x += width + 4 * gap
        return at

    at = place(Text((0, 0), title, _INK, scale).size[0])
    items.append(Text(at, title, _INK, scale, "legend"))
    for kind, colour in RELATION_COLOURS.items():
        label = Text((0, 0), kind, _INK, scale)
        ax, ay = place(swatch + gap + label.size[0])
        mid = ay + 3.5 * scale
        items.append(Line((ax, mid), (ax + swatch, mid), colour, 2.0, "legend"))
        items.append(Text((ax + swatch + gap, ay), kind, _INK, scale, "legend"))
    return items, y + row


def _hatch(hull: np.ndarray, colour: str, group: str) -> list[Line]:
    """Lines at 45 degrees, _HATCH_SPACING apart, clipped to the convex polygon ``hull`` (CCW)."""
    if len(hull) < 3:
        return []
    a, e = hull, np.roll(hull, -1, axis=0) - hull
    d = np.array([1.0, 1.0])
    diff = hull[:, 0] - hull[:, 1]
    offsets = np.arange(np.floor(diff.min() / _HATCH_SPACING) + 1, np.ceil(diff.max() / _HATCH_SPACING)) \
        * _HATCH_SPACING
    if not len(offsets):
        return []
    p0 = np.stack([offsets, np.zeros_like(offsets)], axis=1)  # points with x - y = offset
    rel = p0[:, None, :] - a[None, :, :]
    num = e[None, :, 0] * rel[..., 1] - e[None, :, 1] * rel[..., 0]  # cross(e, p0 - a)
    den = np.broadcast_to(e[:, 0] * d[1] - e[:, 1] * d[0], num.shape)  # cross(e, d)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = -num / den
    lo = np.where(den > 0, t, -np.inf).max(axis=1)
    hi = np.where(den < 0, t, np.inf).min(axis=1)
    outside = ((den == 0) & (num < 0)).any(axis=1)
    keep = (hi > lo) & ~outside
    return [Line(tuple(p + lo_ * d), tuple(p + hi_ * d), colour, 1.0, group)
            for p, lo_, hi_ in zip(p0[keep], lo[keep], hi[keep], strict=True)]


def _convex_hull(points: np.ndarray) -> np.ndarray:
    """The convex hull of 2-D points, counter-clockwise (positive cross products), shape (k, 2)."""
    pts = sorted(set(map(tuple, np.round(points, DRAWING_DECIMALS))))
    if len(pts) < 3:
        return np.array(pts, dtype=np.float64).reshape(-1, 2)

    def half(seq: Iterable[tuple[float, float]]) -> list[tuple[float, float]]:
        out: list[tuple[float, float]] = []
        for p in seq:
            while len(out) >= 2 and ((out[-1][0] - out[-2][0]) * (p[1] - out[-2][1])
                                     - (out[-1][1] - out[-2][1]) * (p[0] - out[-2][0])) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = half(pts), half(reversed(pts))
    return np.array(lower[:-1] + upper[:-1], dtype=np.float64)


def _overlaps(box: tuple[float, float, float, float], boxes: list[tuple[float, float, float, float]]) -> bool:
    x0, y0, x1, y1 = box
    return any(x0 < b[2] and b[0] < x1 and y0 < b[3] and b[1] < y1 for b in boxes)


def render(kb: KnowledgeBase, view: str = "iso", size: Sequence[int] = (800, 600), labels: bool = True) -> Drawing:
    """An orthographic drawing of ``kb``'s bodies and relations, fitted to ``size`` with a margin.

    Parameters
    ----------
    kb : KnowledgeBase
        The assembly to draw, in its current poses.
    view : str
        One of :data:`VIEWS`: ``top`` looks down z (x right, y up), ``front`` looks
        along +y (x right, z up), ``side`` along -x (y right, z up), ``iso`` from (1, -1, 1).
    size : (int, int)
        The image's width and height in pixels.
    labels : bool
        Whether to label each body with its name and DOF code.

    Raises
    ------
    ExportError
        An unknown view.
    BoundError
        A size that is not two whole numbers from MIN_SIZE to MAX_SIZE.
    """
    rot = view_rotation(view)
    width, height = check_size(tuple(size))
    scale_text = _text_scale((width, height))
    margin = max(0.05 * min(width, height), min(8.0, min(width, height) / 8))
    legend, legend_bottom = _legend(f"{kb.model.name} ({view})", (width, height), margin, scale_text)
    if legend_bottom > height / 4:  # too small an image for a legend
        legend, legend_bottom = [], 0.0

    bodies = _bodies(kb, rot)
    relations = []
    for rel in kb.relations():
        kind = _relation_kind(kb, rel)
        relations.append((kind, _relation_ends(kb, rel, kind)))
    world = [b.points() for b in bodies] + [ends for _, ends in relations]
    uv = np.vstack(world) @ rot[:2].T if world else np.zeros((0, 2))
    scale, offset = _fit(uv, (width, height), legend_bottom, margin)
    world2image = np.hstack([np.array([scale * rot[0], -scale * rot[1]]), offset[:, None]])
    drawing = Drawing(width, height, view, world2image)
    out = drawing.primitives

    def flat(points: np.ndarray) -> tuple[Point, ...]:
        return tuple((float(x), float(y)) for x, y in drawing.project(points))

    for body in bodies:
        group, colour = f"body {body.name}", _STATIONARY if body.stationary else _BODY
        line_width = 2.0 if body.stationary else 1.0
        if body.stationary:
            out.extend(_hatch(_convex_hull(drawing.project(body.points())), _HATCH, group))
        for seg in body.segments:
            if len(seg) == 2:
                start, end = flat(seg)
                out.append(Line(start, end, colour, line_width, group))
            else:
                out.append(Polyline(flat(seg), colour, line_width, False, group))
        for loop in body.loops:
            out.append(Polyline(flat(loop), colour, line_width, True, group))

    for kind, ends in relations:
        colour = RELATION_COLOURS[kind]
        (x0, y0), (x1, y1) = flat(ends)
        out.append(Line((x0, y0), (x1, y1), colour, 2.0, "relations"))
        for x, y in ((x0, y0), (x1, y1)):
            diamond = ((x + _MARKER, y), (x, y + _MARKER), (x - _MARKER, y), (x, y - _MARKER))
            out.append(Polyline(diamond, colour, 1.0, True, "relations"))

    if labels:
        placed = [(0.0, 0.0, float(width), legend_bottom)]
        for body in bodies:
            text = f"{body.name} {kb.dof(body.name).result.code}"
            x, y = drawing.project(body.centre)
            w, h = Text((0, 0), text, _INK, scale_text).size
            x = max(0.0, min(x + 2 * scale_text, width - w - 1))  # kept inside the image
            y = max(0.0, min(y - h - 2 * scale_text, height - h - 1))
            for _ in range(_LABEL_TRIES):  # a label over another moves down a line
                if not _overlaps((x, y, x + w, y + h), placed):
                    break
                y += h + 2
            placed.append((x, y, x + w, y + h))
            colour = _STATIONARY if body.stationary else _INK
            out.append(Text((float(x), float(y)), text, colour, scale_text, f"body {body.name}"))
    out.extend(legend)
    return drawing


# --- writers --------------------------------------------------------------------------

#: The PNG font: each glyph seven rows of five dots, top row first, as two hex digits a row
#: (bit 4 the leftmost dot).
_GLYPHS_HEX = {
    'A': "0e11111f111111", 'B': "1e11111e11111e", 'C': "0e11101010110e", 'D': "1c12111111121c",
    'E': "1f10101e10101f", 'F': "1f10101e101010", 'G': "0e11101711110f", 'H': "1111111f111111",
    'I': "0e04040404040e", 'J': "0702020202120c", 'K': "11121418141211", 'L': "1010101010101f",
    'M': "111b1515111111", 'N': "11111915131111", 'O': "0e11111111110e", 'P': "1e11111e101010",
    'Q': "0e11111115120d", 'R': "1e11111e141211", 'S': "0f10100e01011e", 'T': "1f040404040404",
    'U': "1111111111110e", 'V': "11111111110a04", 'W': "1111111515150a", 'X': "11110a040a1111",
    'Y': "11110a04040404", 'Z': "1f01020408101f", 'a': "00000e010f110f", 'b': "1010161911111e",
    'c': "00000e1010110e", 'd': "01010d1311110f", 'e': "00000e111f100e", 'f': "0609081c080808",
    'g': "00000f110f010e", 'h': "10101619111111", 'i': "04000c0404040e", 'j': "0200060202120c",
    'k': "10101214181412", 'l': "0c04040404040e", 'm': "00001a15151111", 'n': "00001619111111",
    'o': "00000e1111110e", 'p': "00001e111e1010", 'q': "00000d130f0101", 'r': "00001619101010",
    's': "00000e100e011e", 't': "08081c08080906", 'u': "0000111111130d", 'v': "00001111110a04",
    'w': "0000111115150a", 'x': "0000110a040a11", 'y': "000011110f010e", 'z': "00001f0204081f",
    '0': "0e11131519110e", '1': "040c040404040e", '2': "0e11010204081f", '3': "1f02040201110e",
    '4': "02060a121f0202", '5': "1f101e0101110e", '6': "0608101e11110e", '7': "1f010204080808",
    '8': "0e11110e11110e", '9': "0e11110f01020c", '_': "0000000000001f", '-': "0000001f000000",
    '.': "00000000000c0c", '+': "0004041f040400", '(': "02040808080402", ')': "08040202020408",
    ':': "000c0c000c0c00", ',': "000000000c0408", '/': "00010204081000", '=': "00001f001f0000",
}


def _glyph(ch: str) -> np.ndarray:
    """The 7x5 dots of ``ch``: a hollow box for characters the font lacks, nothing for a space."""
    if ch == " ":
        return np.zeros((7, 5), dtype=bool)
    code = _GLYPHS_HEX.get(ch, "1f11111111111f")
    rows = [int(code[i:i + 2], 16) for i in range(0, 14, 2)]
    return np.array([[(r >> (4 - c)) & 1 for c in range(5)] for r in rows], dtype=bool)


def _rgb(colour: str) -> np.ndarray:
    return np.array([int(colour[i:i + 2], 16) for i in (1, 3, 5)], dtype=np.uint8)


def _stamp(canvas: np.ndarray, xs: np.ndarray, ys: np.ndarray, colour: str) -> None:
    h, w, _ = canvas.shape
    inside = (xs >= 0) & (xs < w) & (ys >= 0) & (ys < h)
    canvas[ys[inside], xs[inside]] = _rgb(colour)


def _draw_segments(canvas: np.ndarray, segments: np.ndarray, colour: str, width: float) -> None:
    """DDA lines for every row ``x0, y0, x1, y1`` of ``segments`` at once, ``width`` pixels wide."""
    if not len(segments):
        return
    x0, y0, x1, y1 = segments.T
    dx, dy = x1 - x0, y1 - y0
    steps = np.ceil(np.maximum(np.abs(dx), np.abs(dy))).astype(np.int64).clip(0, 4 * max(canvas.shape)) + 1
    which = np.repeat(np.arange(len(segments)), steps)
    first = np.cumsum(steps) - steps
    t = (np.arange(steps.sum()) - first[which]) / np.maximum(steps - 1, 1)[which]
    xs = np.rint(x0[which] + t * dx[which]).astype(np.int64)
    ys = np.rint(y0[which] + t * dy[which]).astype(np.int64)
    across = (np.abs(dx) >= np.abs(dy))[which]  # widen across the line: in y when it runs along x
    n = max(1, int(round(width)))
    for k in range(n):
        shift = k - (n - 1) // 2
        _stamp(canvas, xs + np.where(across, 0, shift), ys + np.where(across, shift, 0), colour)


def _draw_text(canvas: np.ndarray, text: Text) -> None:
    if not text.text:
        return
    dots = np.hstack([np.pad(_glyph(ch), ((0, 0), (0, 1))) for ch in text.text])
    dots = np.kron(dots, np.ones((text.scale, text.scale), dtype=bool))
    ys, xs = np.nonzero(dots)
    _stamp(canvas, xs + int(round(text.at[0])), ys + int(round(text.at[1])), text.colour)


def _raster(drawing: Drawing) -> np.ndarray:
    """The drawing as pixels, shape (height, width, 3), primitives painted in order."""
    canvas = np.empty((drawing.height, drawing.width, 3), dtype=np.uint8)
    canvas[:] = _rgb(drawing.background)
    batch: list[np.ndarray] = []
    pen: tuple[str, float] = ("", 0.0)

    def flush() -> None:
        if batch:
            _draw_segments(canvas, np.vstack(batch), *pen)
            batch.clear()

    for prim in drawing.primitives:  # runs of lines with one pen are drawn at once
        if isinstance(prim, Text):
            flush()
            _draw_text(canvas, prim)
            continue
        if (prim.colour, prim.width) != pen:
            flush()
            pen = (prim.colour, prim.width)
        if isinstance(prim, Line):
            batch.append(np.array([[*prim.start, *prim.end]], dtype=np.float64))
        else:
            batch.append(prim.segments())
    flush()
    return canvas


def _chunk(tag: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)


def png_from_pixels(pixels: np.ndarray) -> bytes:
    """An RGB image, shape (height, width, 3) of uint8, as PNG bytes (filter 0 on every scanline)."""
    height, width, _ = pixels.shape
    raw = np.zeros((height, 1 + 3 * width), dtype=np.uint8)
    raw[:, 1:] = pixels.reshape(height, 3 * width)
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header)
            + _chunk(b"IDAT", zlib.compress(raw.tobytes(), 6)) + _chunk(b"IEND", b""))


def to_png(drawing: Drawing) -> bytes:
    """The drawing rasterised (1-2 px lines, the built-in 5x7 font) as PNG bytes."""
    return png_from_pixels(_raster(drawing))


def _num(x: float) -> str:
    return number_text(x, SVG_PIXEL_ROUNDING)


def _svg_element(prim: Primitive) -> str:
    if isinstance(prim, Line):
        (x0, y0), (x1, y1) = prim.start, prim.end
        return (f'<line x1="{_num(x0)}" y1="{_num(y0)}" x2="{_num(x1)}" y2="{_num(y1)}" '
                f'stroke="{prim.colour}" stroke-width="{_num(prim.width)}"/>')
    if isinstance(prim, Polyline):
        tag = "polygon" if prim.closed else "polyline"
        points = " ".join(f"{_num(x)},{_num(y)}" for x, y in prim.points)
        return (f'<{tag} points="{points}" fill="none" stroke="{prim.colour}" '
                f'stroke-width="{_num(prim.width)}"/>')
    x, y = prim.at
    return (f'<text x="{_num(x)}" y="{_num(y + 7 * prim.scale)}" font-family="monospace" '
            f'font-size="{_num(10 * prim.scale)}" fill="{prim.colour}">{xml_text(prim.text)}</text>')


# What XML text and a double-quoted attribute cannot hold as is. Kept here rather than
# imported from xml.sax.saxutils, which pulls in urllib, http and ssl for two replaces.
_XML_TEXT = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;", "\r": "&#13;"})
_XML_ATTRIBUTE = str.maketrans({"&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;",
                                "\n": "&#10;", "\r": "&#13;", "\t": "&#9;"})


def xml_text(text: str) -> str:
    """``text`` as XML character data: ``&``, ``<`` and ``>`` escaped, and a carriage return
    kept as a character reference (a parser reads a bare one as a line feed)."""
    return text.translate(_XML_TEXT)


def xml_attribute(text: str) -> str:
    """``text`` as a double-quoted XML attribute value, quotes included (line breaks and
    tabs kept as character references, which an attribute would otherwise fold to blanks)."""
    return '"' + text.translate(_XML_ATTRIBUTE) + '"'


def to_svg(drawing: Drawing) -> str:
    """The drawing as SVG text: one ``<g>`` per body (``class="body"``, ``id`` its name), then
    the relations and the legend (``class="relations"``, ``class="legend"``)."""
    lines = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{drawing.width}" height="{drawing.height}" '
             f'viewBox="0 0 {drawing.width} {drawing.height}">',
             f'<rect width="{drawing.width}" height="{drawing.height}" fill="{drawing.background}"/>']
    for group in drawing.groups():
        kind, _, name = group.partition(" ")
        attrs = f'class="{kind}" id={xml_attribute(name)}' if name else f'class="{kind}"'
        lines.append(f"<g {attrs}>")
        lines.extend("  " + _svg_element(p) for p in drawing.in_group(group))
        lines.append("</g>")
    lines.append("</svg>")
    return "\n".join(lines) + "\n"
