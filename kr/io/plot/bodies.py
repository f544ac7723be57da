"""Bodies as drawn, in world coordinates: a block's 12 edges, a cylinder's end circles and
silhouette, a sphere's outline across the line of sight.

- :func:`body_outlines` -- every primitive body of a knowledge base as a
  :class:`BodyOutline` (its centre, open polylines and closed loops), for a view.
- :func:`block_corners` -- a block's corners in the world.
- :data:`CIRCLE_POINTS` -- how many points a drawn circle has.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from kr.errors import ExportError
from kr.geometry.tolerance import DRAWING_ROUNDING

if TYPE_CHECKING:
    from kr.kb.knowledge_base import KnowledgeBase

__all__ = ["BodyOutline", "body_outlines", "block_corners", "CIRCLE_POINTS"]

CIRCLE_POINTS = 48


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
    t = np.linspace(0.0, 2 * np.pi, CIRCLE_POINTS, endpoint=False)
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
    t = np.linspace(0.0, 2 * np.pi, CIRCLE_POINTS, endpoint=False)
    return [body2world[:3, 3] + radius * (np.outer(np.cos(t), rot[0]) + np.outer(np.sin(t), rot[1]))]


@dataclass
class BodyOutline:
    """A body as drawn, in world coordinates: its centre, open polylines and closed loops."""

    name: str
    stationary: bool
    centre: np.ndarray
    segments: list[np.ndarray]  # open world polylines, each (n, 3)
    loops: list[np.ndarray]  # closed world polylines

    def points(self) -> np.ndarray:
        """Every point of the outline, shape (n, 3)."""
        return np.vstack(self.segments + self.loops)


def body_outlines(kb: KnowledgeBase, rot: np.ndarray) -> list[BodyOutline]:
    """Every primitive body's outline as seen through the view ``rot``, in file order."""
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
        found.append(BodyOutline(name, kb.is_stationary(name), pose[:3, 3], segments, loops))
    return found
