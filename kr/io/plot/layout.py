"""Where things go in the image: the view fitted to it, the legend, hatching and hulls.

- :func:`fit` -- the scale and offset that fit view points in the image below the legend.
- :func:`text_scale` -- the font's dot size for an image (1 below 400 pixels, else 2).
- :class:`Legend` -- legend items flowed left to right from the top-left corner.
- :func:`hatch` -- lines at 45 degrees clipped to a convex polygon (a stationary body).
- :func:`convex_hull` -- the convex hull of image points, counter-clockwise.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from kr.geometry.tolerance import DRAWING_DECIMALS, ROUNDING
from kr.io.plot.primitives import Line, Primitive, Text

__all__ = ["fit", "text_scale", "Legend", "hatch", "convex_hull", "HATCH_SPACING"]

HATCH_SPACING = 8.0


def fit(uv: np.ndarray, size: tuple[int, int], top: float, margin: float) -> tuple[float, np.ndarray]:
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


def text_scale(size: tuple[int, int]) -> int:
    """The font's dot size in pixels for an image of ``size``."""
    return 1 if min(size) < 400 else 2


class Legend:
    """Legend items flowed left to right from the top-left corner, a new row when one is full."""

    def __init__(self, width: int, margin: float, scale: int, ink: str) -> None:
        self.width, self.margin, self.scale, self.ink = width, margin, scale, ink
        self.row = 7 * scale + 6
        self.swatch, self.gap = 6 * scale * 3, 3 * scale
        self.x, self.y = margin, margin / 2
        self.items: list[Primitive] = []

    def _place(self, width: float) -> tuple[float, float]:
        if self.x > self.margin and self.x + width > self.width - self.margin / 2:
            self.x, self.y = self.margin, self.y + self.row
        at = (self.x, self.y)
        self.x += width + 4 * self.gap
        return at

    def title(self, text: str) -> None:
        """A text alone."""
        at = self._place(Text((0, 0), text, self.ink, self.scale).size[0])
        self.items.append(Text(at, text, self.ink, self.scale, "legend"))

    def entry(self, text: str, colour: str, *, dashed: bool = False, role: str = "") -> None:
        """A swatch of ``colour`` (a line, dashed if asked) and its text."""
        label = Text((0, 0), text, self.ink, self.scale)
        ax, ay = self._place(self.swatch + self.gap + label.size[0])
        mid = ay + 3.5 * self.scale
        self.items.append(Line((ax, mid), (ax + self.swatch, mid), colour, 2.0, "legend", role, dashed))
        self.items.append(Text((ax + self.swatch + self.gap, ay), text, self.ink, self.scale, "legend", role))

    @property
    def bottom(self) -> float:
        """The height the legend takes from the top of the image."""
        return self.y + self.row


def hatch(hull: np.ndarray, colour: str, group: str) -> list[Line]:
    """Lines at 45 degrees, HATCH_SPACING apart, clipped to the convex polygon ``hull`` (CCW)."""
    if len(hull) < 3:
        return []
    a, e = hull, np.roll(hull, -1, axis=0) - hull
    d = np.array([1.0, 1.0])
    diff = hull[:, 0] - hull[:, 1]
    offsets = np.arange(np.floor(diff.min() / HATCH_SPACING) + 1, np.ceil(diff.max() / HATCH_SPACING)) \
        * HATCH_SPACING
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


def convex_hull(points: np.ndarray) -> np.ndarray:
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
