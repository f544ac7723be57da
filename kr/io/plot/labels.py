"""Labels that do not pile up: each placed near its anchor where no other label is, with a leader line to it.

Glossary: the *anchor* is the image point a label names (a body's centre, a feature's
origin); a *candidate* is a place for the label's box around it; an *obstacle* a box no
label may cover (the legend, the anchors' marks, the labels already placed).

- :class:`Label` -- a placed label: its text, anchor, box and the leader from the box
  to the anchor (the box's point nearest the anchor).
- :func:`place_labels` -- the labels placed greedily in the order asked: each takes the
  first free candidate of :func:`candidates` (eight places around the anchor, the
  nearest ring first: above right, right, below right, below, below left, left, above
  left, above), else the free place nearest the anchor on a grid of CELL pixels over the
  whole image (found at once from the occupied cells' summed table), else
  (no room left anywhere) its first candidate. Deterministic: the same requests give
  the same places. Every box lies inside the image when the image can hold it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from kr.io.plot.primitives import Box, Point

__all__ = ["Label", "LabelRequest", "place_labels", "candidates", "RINGS", "PAD", "CELL"]

#: How many rings of candidates are tried around an anchor before the whole image is searched.
RINGS = 4
#: Half the side of the box an anchor's mark keeps free of labels, in pixels.
ANCHOR_MARK = 2.0
#: The room kept free around each label's box, in pixels, so that texts never touch.
PAD = 1.0
#: The side of the cells the search of the whole image works in, in pixels.
CELL = 4.0


@dataclass(frozen=True)
class LabelRequest:
    """A label to place: ``text`` of ``size`` (width, height) pixels naming ``anchor``."""

    text: str
    anchor: Point
    size: tuple[float, float]


@dataclass(frozen=True)
class Label:
    """A placed label: ``box`` (x0, y0, x1, y1) holds its text, ``leader`` runs from the box to ``anchor``."""

    text: str
    anchor: Point
    box: Box

    @property
    def leader(self) -> tuple[Point, Point]:
        """From the box's point nearest the anchor to the anchor."""
        x0, y0, x1, y1 = self.box
        ax, ay = self.anchor
        return (min(max(ax, x0), x1), min(max(ay, y0), y1)), (ax, ay)


def candidates(anchor: Point, size: tuple[float, float], gap: float, rings: int = RINGS) -> list[Box]:
    """The boxes tried around ``anchor``, ring by ring ``gap`` pixels apart: above right first, then clockwise."""
    ax, ay = anchor
    w, h = size
    out = []
    for ring in range(1, rings + 1):
        d = gap * ring
        for cx, cy in ((1, -1), (1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1)):
            x = ax + d if cx > 0 else ax - d - w if cx < 0 else ax - w / 2
            y = ay + d if cy > 0 else ay - d - h if cy < 0 else ay - h / 2
            out.append((x, y, x + w, y + h))
    return out


def _padded(box: Box) -> Box:
    return box[0] - PAD, box[1] - PAD, box[2] + PAD, box[3] + PAD


class _Room:
    """The boxes taken so far (padded): tested exactly against a candidate, and kept as occupied cells of
    CELL pixels for the search of the whole image (a cell is occupied when a box covers any of it)."""

    def __init__(self, width: float, height: float, boxes: Sequence[Box]) -> None:
        self.width, self.height = width, height
        self.cells = np.zeros((math.ceil(height / CELL), math.ceil(width / CELL)), dtype=np.int32)
        self.boxes = np.zeros((0, 4))
        for box in boxes:
            self.take(box)

    def take(self, box: Box) -> None:
        """Mark ``box`` (already padded) as taken."""
        self.boxes = np.vstack([self.boxes, box])
        rows, cols = self.cells.shape
        c0, c1 = max(0, math.floor(box[0] / CELL)), min(cols, math.ceil(box[2] / CELL))
        r0, r1 = max(0, math.floor(box[1] / CELL)), min(rows, math.ceil(box[3] / CELL))
        if c0 < c1 and r0 < r1:
            self.cells[r0:r1, c0:c1] = 1

    def free(self, box: Box) -> bool:
        """Is ``box`` inside the image and, padded, clear of every box taken?"""
        if box[0] < 0.0 or box[1] < 0.0 or box[2] > self.width or box[3] > self.height:
            return False
        x0, y0, x1, y1 = _padded(box)
        b = self.boxes
        return not bool(((x0 < b[:, 2]) & (b[:, 0] < x1) & (y0 < b[:, 3]) & (b[:, 1] < y1)).any())

    def nearest_free(self, size: tuple[float, float], anchor: Point) -> Box | None:
        """The free box of ``size`` nearest ``anchor`` among those whose padded box starts on a cell
        (the first in row order among equals); None when no cell is free for it."""
        w, h = size
        rows, cols = self.cells.shape
        cw, ch = math.ceil((w + 2 * PAD) / CELL), math.ceil((h + 2 * PAD) / CELL)
        if cw > cols or ch > rows:
            return None
        summed = np.zeros((rows + 1, cols + 1), dtype=np.int64)
        summed[1:, 1:] = self.cells.cumsum(axis=0).cumsum(axis=1)
        used = summed[ch:, cw:] - summed[:-ch, cw:] - summed[ch:, :-cw] + summed[:-ch, :-cw]
        r, c = np.nonzero(used == 0)
        x0, y0 = c * CELL + PAD, r * CELL + PAD
        inside = (x0 + w <= self.width) & (y0 + h <= self.height)
        if not inside.any():
            return None
        x0, y0 = x0[inside], y0[inside]
        ax, ay = anchor
        dx = np.maximum(np.maximum(x0 - ax, ax - x0 - w), 0.0)
        dy = np.maximum(np.maximum(y0 - ay, ay - y0 - h), 0.0)
        far = np.hypot(dx, dy)
        i = int(np.argmin(far))
        return float(x0[i]), float(y0[i]), float(x0[i] + w), float(y0[i] + h)


def _clamped(box: Box, width: float, height: float) -> Box:
    w, h = box[2] - box[0], box[3] - box[1]
    x = max(0.0, min(box[0], width - w))
    y = max(0.0, min(box[1], height - h))
    return x, y, x + w, y + h


def place_labels(requests: Sequence[LabelRequest], width: float, height: float, gap: float,
                 obstacles: Sequence[Box] = ()) -> list[Label]:
    """The labels of ``requests`` placed in order so that no two boxes overlap, nor cover an obstacle or an anchor.

    ``gap`` is the distance between rings of candidates, in pixels (a few times the
    text's dot). A label is left overlapping only when no free place is left in the
    whole image (its first candidate, kept inside the image).
    """
    marks = [(r.anchor[0] - ANCHOR_MARK, r.anchor[1] - ANCHOR_MARK, r.anchor[0] + ANCHOR_MARK,
              r.anchor[1] + ANCHOR_MARK) for r in requests]
    room = _Room(width, height, list(obstacles) + marks)
    placed = []
    for request in requests:
        tried = candidates(request.anchor, request.size, gap)
        box = next((b for b in tried if room.free(b)), None)
        if box is None:
            box = room.nearest_free(request.size, request.anchor)
        if box is None:
            box = _clamped(tried[0], width, height)
        room.take(_padded(box))
        placed.append(Label(request.text, request.anchor, box))
    return placed
