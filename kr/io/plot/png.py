"""Drawings as PNG: the primitives rasterised, written with zlib and struct alone.

- :func:`to_png` -- a :class:`~kr.io.plot.primitives.Drawing` as PNG bytes: lines 1-4
  pixels wide (dashed ones in dashes), filled polygons, dots, and the built-in 5x7 font
  (``Text.scale`` pixels a dot).
- :func:`png_from_pixels` -- any RGB array as PNG (filter 0 on every scanline).

Pixels are addressed at whole image coordinates: a line's points are rounded to the
nearest pixel, a filled shape covers the pixels whose centres it holds.
"""

from __future__ import annotations

import struct
import zlib

import numpy as np

from kr.io.plot.primitives import Dot, Drawing, Line, Polyline, Text

__all__ = ["to_png", "png_from_pixels"]

#: A dashed line's dash and gap, in pixels (the SVG writer's dasharray).
DASH, GAP = 6.0, 4.0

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


def _dashes(segments: np.ndarray) -> np.ndarray:
    """Each segment ``x0, y0, x1, y1`` cut into dashes of DASH pixels, GAP apart."""
    out = []
    for x0, y0, x1, y1 in segments:
        length = float(np.hypot(x1 - x0, y1 - y0))
        starts = np.arange(0.0, max(length, 1e-9), DASH + GAP)
        ends = np.minimum(starts + DASH, length)
        t0, t1 = starts / max(length, 1e-9), ends / max(length, 1e-9)
        out.append(np.stack([x0 + t0 * (x1 - x0), y0 + t0 * (y1 - y0), x0 + t1 * (x1 - x0), y0 + t1 * (y1 - y0)],
                            axis=1))
    return np.vstack(out) if out else np.zeros((0, 4))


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
    # Halves round up, never to even (np.rint): a line along a row of half pixels would be dotted.
    xs = np.floor(x0[which] + t * dx[which] + 0.5).astype(np.int64)
    ys = np.floor(y0[which] + t * dy[which] + 0.5).astype(np.int64)
    across = (np.abs(dx) >= np.abs(dy))[which]  # widen across the line: in y when it runs along x
    n = max(1, int(round(width)))
    for k in range(n):
        shift = k - (n - 1) // 2
        _stamp(canvas, xs + np.where(across, 0, shift), ys + np.where(across, shift, 0), colour)


def _fill_polygon(canvas: np.ndarray, points: np.ndarray, colour: str) -> None:
    """Paint the pixels whose centres lie inside the polygon (even-odd) in ``colour``, every row at once."""
    h, w, _ = canvas.shape
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
    if len(pts) < 3:
        return
    lo, hi = max(0, int(np.ceil(pts[:, 1].min()))), min(h - 1, int(np.floor(pts[:, 1].max())))
    if lo > hi:
        return
    rows = np.arange(lo, hi + 1, dtype=np.float64)[:, None]
    (xa, ya), (xb, yb) = pts.T[:, None, :], np.roll(pts, -1, axis=0).T[:, None, :]
    crosses = (ya <= rows) != (yb <= rows)  # (rows, edges): the edge spans the row's centre line
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):  # rows an edge does not span are dropped
        at = np.where(crosses, xa + (rows - ya) * (xb - xa) / (yb - ya), np.inf)
    at.sort(axis=1)
    pairs = at.shape[1] // 2
    left, right = at[:, 0:2 * pairs:2], at[:, 1:2 * pairs:2]  # inside from each left crossing to the next
    spans = np.isfinite(right)
    start = np.where(spans, np.clip(np.ceil(np.where(spans, left, 0.0)), 0, w), 0).astype(np.int64)
    stop = np.where(spans, np.clip(np.floor(np.where(spans, right, 0.0)) + 1, 0, w), 0).astype(np.int64)
    counts = np.maximum(stop - start, 0).ravel()
    if not counts.sum():
        return
    ys = np.repeat(np.broadcast_to(rows.astype(np.int64), start.shape).ravel(), counts)
    offsets = np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    _stamp(canvas, np.repeat(start.ravel(), counts) + offsets, ys, colour)


def _fill_dot(canvas: np.ndarray, dot: Dot) -> None:
    cx, cy, r = dot.centre[0], dot.centre[1], dot.radius
    ys, xs = np.mgrid[int(np.floor(cy - r)):int(np.ceil(cy + r)) + 1, int(np.floor(cx - r)):int(np.ceil(cx + r)) + 1]
    inside = (xs - cx) ** 2 + (ys - cy) ** 2 <= r * r + 0.25
    _stamp(canvas, xs[inside], ys[inside], dot.colour)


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
        if isinstance(prim, (Text, Dot)):
            flush()
            if isinstance(prim, Text):
                _draw_text(canvas, prim)
            else:
                _fill_dot(canvas, prim)
            continue
        if isinstance(prim, Polyline) and prim.fill is not None:
            flush()
            _fill_polygon(canvas, np.asarray(prim.points), prim.fill)
        if (prim.colour, prim.width) != pen:
            flush()
            pen = (prim.colour, prim.width)
        if isinstance(prim, Line):
            segment = np.array([[*prim.start, *prim.end]], dtype=np.float64)
            batch.append(_dashes(segment) if prim.dashed else segment)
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
