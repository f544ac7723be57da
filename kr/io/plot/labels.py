"""Labels that do not pile up: each placed near its anchor where no other label is, with a leader line to it.

Glossary: the *anchor* is the image point a label names (a body's centre, a feature's
origin); a *candidate* is a place for the label's box around it; an *obstacle* a box no
label may cover (the legend, the anchors' marks, the labels already placed).

- :class:`Label` -- a placed label: its text, anchor, box and the leader from the box
  to the anchor (the box's point nearest the anchor).
- :func:`place_labels` -- the labels placed greedily in the order asked: each takes the
  first free candidate of :func:`candidates` (eight places around the anchor, the
  nearest ring first: above right, right, below right, below, below left, left, above
  left, above), else the free place of a grid over the image nearest the anchor, else
  (no room left anywhere) its first candidate. Deterministic: the same requests give
  the same places. Every box lies inside the image when the image can hold it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from kr.io.plot.primitives import Box, Point

__all__ = ["Label", "LabelRequest", "place_labels", "candidates", "overlaps", "RINGS"]

#: How many rings of candidates are tried around an anchor before the whole image is searched.
RINGS = 4
#: Half the side of the box an anchor's mark keeps free of labels, in pixels.
ANCHOR_MARK = 2.0
#: The room kept free around each label's box, in pixels, so that texts never touch.
PAD = 1.0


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


def overlaps(a: Box, b: Box) -> bool:
    """Do two boxes share more than an edge?"""
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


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


def _inside(box: Box, width: float, height: float) -> bool:
    return box[0] >= 0.0 and box[1] >= 0.0 and box[2] <= width and box[3] <= height


def _nearest_free_on_grid(size: tuple[float, float], anchor: Point, width: float, height: float, step: float,
                          taken: Sequence[Box]) -> Box | None:
    """The box of ``size`` on a grid ``step`` pixels apart, inside the image and clear of ``taken``, nearest
    ``anchor`` (the first in grid order among equals); None when there is none."""
    w, h = size
    xs = np.arange(0.0, width - w + 1e-9, step)
    ys = np.arange(0.0, height - h + 1e-9, step)
    if not len(xs) or not len(ys):
        return None
    x0, y0 = (a.ravel() for a in np.meshgrid(xs, ys))
    x1, y1 = x0 + w, y0 + h
    if taken:
        t = np.asarray(taken, dtype=np.float64)
        hit = ((x0[:, None] < t[None, :, 2]) & (t[None, :, 0] < x1[:, None])
               & (y0[:, None] < t[None, :, 3]) & (t[None, :, 1] < y1[:, None])).any(axis=1)
    else:
        hit = np.zeros(len(x0), dtype=bool)
    if hit.all():
        return None
    ax, ay = anchor
    far = np.hypot(np.maximum.reduce([x0 - ax, np.zeros_like(x0), ax - x1]),
                   np.maximum.reduce([y0 - ay, np.zeros_like(y0), ay - y1]))
    far[hit] = np.inf
    i = int(np.argmin(far))
    return float(x0[i]), float(y0[i]), float(x1[i]), float(y1[i])


def _padded(box: Box) -> Box:
    return box[0] - PAD, box[1] - PAD, box[2] + PAD, box[3] + PAD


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
    taken: list[Box] = list(obstacles) + marks
    placed = []
    for request in requests:
        def free(box: Box) -> bool:
            return _inside(box, width, height) and not any(overlaps(_padded(box), other) for other in taken)

        tried = candidates(request.anchor, request.size, gap)
        box = next((b for b in tried if free(b)), None)
        if box is None:
            box = _nearest_free_on_grid(request.size, request.anchor, width, height, max(gap, 1.0), taken)
        if box is None:
            box = _clamped(tried[0], width, height)
        taken.append(_padded(box))
        placed.append(Label(request.text, request.anchor, box))
    return placed
