"""What a drawing is made of: primitives in image coordinates, and the checked arguments of a view.

- :class:`Line`, :class:`Polyline`, :class:`Dot`, :class:`Text` -- the primitives; each
  names its ``group`` (``"body NAME"``, ``"contacts"``, ``"relations"``, ``"features"``,
  ``"dof NAME"``, ``"legend"``) and its ``role`` within it (``"label"``, ``"leader"``,
  ``"patch"``, ``"arrow"``, ``"axis"``, ...; empty for a body's outline).
- :class:`Drawing` -- the primitives in drawing order, the world-to-image map they were
  drawn with (:meth:`Drawing.project`), and what was drawn as data: the contact
  patches, the labels and the freedoms, so that a test reads the drawing's structure
  rather than its pixels.
- :func:`parse_size`, :func:`check_size`, :func:`view_rotation`, :data:`VIEWS`,
  :data:`MIN_SIZE`, :data:`MAX_SIZE` -- the view and the image size, checked.

Image coordinates are pixels, x right and y down; a ``Point`` is ``(x, y)``; a ``Box``
``(x0, y0, x1, y1)`` with ``x0 <= x1`` and ``y0 <= y1``.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from kr.errors import BoundError, ExportError

if TYPE_CHECKING:
    from kr.io.plot.contacts import Patch
    from kr.io.plot.freedoms import Freedom
    from kr.io.plot.labels import Label

__all__ = ["Point", "Box", "Line", "Polyline", "Dot", "Text", "Primitive", "Drawing", "VIEWS", "MIN_SIZE",
           "MAX_SIZE", "check_size", "parse_size", "view_rotation"]

Point = tuple[float, float]
Box = tuple[float, float, float, float]

#: Each view's rotation, rows right, up and towards the viewer, in world coordinates.
VIEWS: dict[str, np.ndarray] = {
    "iso": np.array([[1 / np.sqrt(2), 1 / np.sqrt(2), 0.0],
                     [-1 / np.sqrt(6), 1 / np.sqrt(6), 2 / np.sqrt(6)],
                     [1 / np.sqrt(3), -1 / np.sqrt(3), 1 / np.sqrt(3)]]),
    "top": np.array([[1.0, 0, 0], [0, 1, 0], [0, 0, 1]]),
    "front": np.array([[1.0, 0, 0], [0, 0, 1], [0, -1, 0]]),
    "side": np.array([[0.0, 1, 0], [0, 0, 1], [1, 0, 0]]),
}

MIN_SIZE, MAX_SIZE = 16, 8192

@dataclass(frozen=True)
class Line:
    """A straight segment from ``start`` to ``end``, ``width`` pixels wide, dashed or solid."""

    start: Point
    end: Point
    colour: str
    width: float = 1.0
    group: str = ""
    role: str = ""
    dashed: bool = False


@dataclass(frozen=True)
class Polyline:
    """Segments through ``points`` in order, back to the first when ``closed``; a closed one
    may be filled with ``fill`` (opaque: what is drawn after it shows over it)."""

    points: tuple[Point, ...]
    colour: str
    width: float = 1.0
    closed: bool = False
    group: str = ""
    role: str = ""
    fill: str | None = None

    def segments(self) -> np.ndarray:
        """The segments as rows ``x0, y0, x1, y1``, shape (n, 4)."""
        pts = np.asarray(self.points, dtype=np.float64).reshape(-1, 2)
        ends = np.roll(pts, -1, axis=0) if self.closed else pts[1:]
        starts = pts if self.closed else pts[:-1]
        return np.hstack([starts, ends])


@dataclass(frozen=True)
class Dot:
    """A filled disc of ``radius`` pixels about ``centre`` (a point contact, a label's anchor)."""

    centre: Point
    radius: float
    colour: str
    group: str = ""
    role: str = ""


@dataclass(frozen=True)
class Text:
    """A line of text whose box has its top-left corner at ``at``; glyphs ``scale`` pixels a dot."""

    at: Point
    text: str
    colour: str
    scale: int = 1
    group: str = ""
    role: str = ""

    @property
    def size(self) -> tuple[float, float]:
        """The text box's width and height in pixels."""
        return 6.0 * self.scale * len(self.text), 7.0 * self.scale

    @property
    def box(self) -> Box:
        """The text's box in the image."""
        w, h = self.size
        return self.at[0], self.at[1], self.at[0] + w, self.at[1] + h


Primitive = Line | Polyline | Dot | Text


@dataclass
class Drawing:
    """Primitives in image coordinates, in drawing order, and the map that placed them.

    ``world2image`` is a 2x4 matrix: ``image_xy = world2image @ (x, y, z, 1)``.
    ``patches`` are the contact patches drawn (world geometry), ``labels`` the labels
    placed, ``freedoms`` each ``--dof`` body's freedoms as drawn (world geometry).
    """

    width: int
    height: int
    view: str
    world2image: np.ndarray
    primitives: list[Primitive] = field(default_factory=list)
    background: str = "#ffffff"
    patches: list[Patch] = field(default_factory=list)
    labels: list[Label] = field(default_factory=list)
    freedoms: dict[str, list[Freedom]] = field(default_factory=dict)

    def project(self, points: np.ndarray | Sequence[float]) -> np.ndarray:
        """World points, shape (n, 3) or (3,), as image points, shape (n, 2) or (2,)."""
        p = np.asarray(points, dtype=np.float64)
        flat = p.reshape(-1, 3)
        xy = flat @ self.world2image[:, :3].T + self.world2image[:, 3]
        return xy.reshape(p.shape[:-1] + (2,))

    def groups(self) -> list[str]:
        """The primitives' groups, in order of first appearance."""
        return list(dict.fromkeys(p.group for p in self.primitives))

    def in_group(self, group: str, role: str | None = None) -> list[Primitive]:
        """The primitives of ``group`` (``"body NAME"``, ``"relations"``, ...), of ``role`` if given."""
        return [p for p in self.primitives if p.group == group and (role is None or p.role == role)]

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
