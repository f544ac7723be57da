"""Features of objects: faces, holes and shafts, each with a frame on its object.

A feature's frame (``feature2body``, 4x4) has its origin at the face centre, the hole's
mouth or the shaft's tip; its z axis is the outward normal (face) or the axis pointing
out of the hole or out of the tip; its x axis is ``xdir``, along which a face's first
extent and a key's width are measured (paper section 2; the format spec).

A face is flat unless it is a shape's curved side (:data:`SURFACES`): a cylinder's
``side`` (its frame at the cylinder's centre, z along its axis; ``radius`` and, along the
axis, ``length``) or a sphere's ``surface`` (its frame at the centre; ``radius``), the
curved convex surfaces of the paper's Fig. 1 that lie against a plane along a line or at
a point.

- :class:`Feature` -- one feature and its data (face extents, surface, profile, depth, length).
- :data:`SURFACES` -- the kinds of surface a face may be.
- :func:`feature_frame` -- a feature frame from ``at``, the axis and an optional ``xdir``
  (default: the object's x axis, or its y axis when the feature's axis is along x).
- :func:`block_features`, :func:`cylinder_features`, :func:`sphere_features` -- the
  built-in features of the shapes.
- :class:`PlacedFeature`, :func:`place` -- a feature with its world frame, derived from
  the body's world pose each time (never stored twice).
- :func:`frozen_frame` -- a read-only feature frame shared by every feature of the same
  frame (a model of 100,000 blocks has 600,000 faces of a few frames).
"""

from __future__ import annotations

import builtins
from dataclasses import dataclass, field, fields
from functools import cache
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from kr.geometry.formatting import vector_text
from kr.geometry.tolerance import DEFAULT, Tolerance, cross3, is_parallel, is_perpendicular
from kr.geometry.transforms import concat, transform_from, unit_direction

__all__ = [
    "FEATURE_KINDS",
    "SURFACES",
    "Feature",
    "feature_frame",
    "block_features",
    "cylinder_features",
    "sphere_features",
    "PlacedFeature",
    "place",
    "frozen_frame",
]

#: The kinds of feature the format knows.
FEATURE_KINDS = ("face", "hole", "shaft")
#: What a face's surface may be: a plane (every face a file declares, a block's, a
#: cylinder's ends), a cylinder's side, a sphere's surface.
SURFACES = ("plane", "cylinder", "sphere")


def _frozen(a: ArrayLike) -> np.ndarray:
    """``a`` as a read-only float64 array of its own; one that is so already is kept (shared)."""
    if type(a) is np.ndarray and a.dtype == np.float64 and a.base is None and not a.flags.writeable:
        return a
    arr = np.array(a, dtype=np.float64)
    arr.setflags(write=False)
    return arr


def frozen_frame(frame: np.ndarray) -> np.ndarray:
    """A read-only copy of a feature frame, one for every frame of the same bits: features
    repeat (every block of a size has the same faces, a grid's blocks the same pin), and a
    :class:`Feature` keeps a frame given so rather than copying it (read-only, it is shared).
    """
    arr = np.array(frame, dtype=np.float64)
    key = arr.tobytes()
    found = _FROZEN.get(key)
    if found is None:
        if len(_FROZEN) >= _FROZEN_KEPT:
            _FROZEN.clear()
        arr.setflags(write=False)
        found = _FROZEN[key] = arr
    return found


#: The frames :func:`frozen_frame` has given, by their bits; at most this many.
_FROZEN: dict[bytes, np.ndarray] = {}
_FROZEN_KEPT = 4096


@dataclass(frozen=True, eq=False)
class Feature:
    """A face, hole or shaft of the object ``object``, placed by ``feature2body``.

    ``extent`` is a face's half-extents along its x and y axes (a rectangle), or
    ``radius`` its disc; a face with neither is unbounded. ``surface`` is ``"plane"``
    but for a cylinder's side (``"cylinder"``: ``radius``, and ``length`` along its
    axis, the frame's z) and a sphere's surface (``"sphere"``: ``radius``). Holes and
    shafts have a profile: ``radius`` (circular) or ``rect`` = (w, h), w along x (a key).
    Holes have ``depth`` and ``through``; shafts have ``length``. ``builtin`` marks the
    features a shape brings with it. ``source`` keeps ``at``, the axis and ``xdir`` as
    the file gave them, so that writing the file back reproduces ``feature2body`` exactly.
    """

    object: str
    name: str
    kind: str
    feature2body: np.ndarray
    extent: tuple[float, float] | None = None
    radius: float | None = None
    rect: tuple[float, float] | None = None
    depth: float | None = None
    through: bool = False
    length: float | None = None
    builtin: bool = False
    surface: str = "plane"
    source: tuple[tuple[float, ...], tuple[float, ...], tuple[float, ...] | None] | None = field(
        default=None, compare=False)
    mark: Any = field(default=None, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "feature2body", _frozen(self.feature2body))
        # The name in files, made once: it names the feature's frame, a key of many tables.
        object.__setattr__(self, "_ref", f"{self.object}.{self.name}")
        if self.surface not in SURFACES or (self.surface != "plane" and self.kind != "face"):
            raise ValueError(f"expected a face's surface among {', '.join(SURFACES)}, got {self.surface!r} "
                             f"on a {self.kind}")

    @property
    def is_curved(self) -> bool:
        """Is this a curved face (a cylinder's side, a sphere's surface)?"""
        return self.surface != "plane"

    def __eq__(self, other: builtins.object) -> bool:  # a field is called object
        if not isinstance(other, Feature):
            return NotImplemented
        for f in fields(self):
            if not f.compare:
                continue
            a, b = getattr(self, f.name), getattr(other, f.name)
            if isinstance(a, np.ndarray):
                if not np.array_equal(a, b):
                    return False
            elif a != b:
                return False
        return True

    __hash__ = None  # type: ignore[assignment]

    @property
    def ref(self) -> str:
        """The feature's name in files: ``OBJECT.FEATURE``."""
        ref: str = self._ref  # type: ignore[attr-defined]
        return ref

    @property
    def profile(self) -> str | None:
        """``"circle"`` or ``"rect"`` for holes and shafts; None for faces."""
        if self.kind == "face":
            return None
        return "rect" if self.rect is not None else "circle"

    @property
    def origin(self) -> np.ndarray:
        """The frame origin in body coordinates."""
        return self.feature2body[:3, 3]

    @property
    def axis(self) -> np.ndarray:
        """The frame's z axis in body coordinates: outward normal or feature axis."""
        return self.feature2body[:3, 2]

    @property
    def xdir(self) -> np.ndarray:
        """The frame's x axis in body coordinates."""
        return self.feature2body[:3, 0]


def feature_frame(
    at: ArrayLike, axis: ArrayLike, xdir: ArrayLike | None = None, tol: Tolerance = DEFAULT
) -> np.ndarray:
    """The ``feature2body`` frame with origin ``at``, z along ``axis`` and x along ``xdir``.

    ``axis`` and ``xdir`` are normalised; ``xdir`` must be at right angles to ``axis``
    (it is then made exactly so). Without ``xdir``, x is the body's x axis, or its y
    axis when ``axis`` is along x, made perpendicular to ``axis``.

    A file's features repeat a few directions (every block of a grid has the same pin),
    so each rotation is made once, kept by the exact bits of its directions and tolerance.

    Raises
    ------
    ValueError
        For a zero vector, or an ``xdir`` not at right angles to ``axis``.
    """
    key = _rotation_key(axis, xdir, tol)
    rotation = _ROTATIONS.get(key) if key is not None else None
    if rotation is None:
        rotation = _rotation(axis, xdir, tol)
        if key is not None:
            if len(_ROTATIONS) >= _ROTATIONS_KEPT:
                _ROTATIONS.clear()
            _ROTATIONS[key] = rotation
    return transform_from(rotation, at)


_RotationKey = tuple[bytes, bytes | None, Tolerance]
#: The rotations :func:`feature_frame` has made, by :func:`_rotation_key`; at most this many.
_ROTATIONS: dict[_RotationKey, np.ndarray] = {}
_ROTATIONS_KEPT = 4096


def _rotation_key(axis: ArrayLike, xdir: ArrayLike | None, tol: Tolerance) -> _RotationKey | None:
    """The exact bits of the directions (as float64), or None for anything but two 3-vectors."""
    a = np.asarray(axis, dtype=np.float64)
    if a.shape != (3,):
        return None
    if xdir is None:
        return a.tobytes(), None, tol
    x = np.asarray(xdir, dtype=np.float64)
    return (a.tobytes(), x.tobytes(), tol) if x.shape == (3,) else None


def _rotation(axis: ArrayLike, xdir: ArrayLike | None, tol: Tolerance) -> np.ndarray:
    """The rotation (3x3, read-only) of :func:`feature_frame`."""
    z = unit_direction(axis, tol)
    if xdir is None:
        x0 = np.array([0.0, 1.0, 0.0]) if is_parallel(z, (1.0, 0.0, 0.0), tol) else np.array([1.0, 0.0, 0.0])
    else:
        x0 = unit_direction(xdir, tol)
        if not is_perpendicular(x0, z, tol):
            axis_text = vector_text(np.asarray(axis, dtype=np.float64).ravel())
            xdir_text = vector_text(np.asarray(xdir, dtype=np.float64).ravel())
            raise ValueError(f"expected xdir at right angles to the axis {axis_text}, got {xdir_text}")
    # Through cross products rather than subtracting the projection: exact to rounding
    # even when x0 is nearly along the axis (x = x0 less its part along z, normalised).
    # Its length is the sine of the angle from the axis, known to be above tol.angular.
    y = cross3(z, x0)
    y /= np.linalg.norm(y)
    x = cross3(y, z)
    rotation = np.column_stack((x, y, z))
    rotation.setflags(write=False)
    return rotation


@cache
def _builtin_frame(axis: tuple[float, float, float], xdir: tuple[float, float, float]) -> np.ndarray:
    # The built-in features' directions are the same on every object of a shape: build
    # each frame's rotation once (a file of 10,000 blocks has 60,000 built-in faces).
    frame = feature_frame((0.0, 0.0, 0.0), axis, xdir)
    frame.setflags(write=False)
    return frame


def _builtin(at: tuple[float, float, float], axis: tuple[float, float, float],
             xdir: tuple[float, float, float]) -> np.ndarray:
    frame = _builtin_frame(axis, xdir).copy()
    frame[:3, 3] = at
    return frozen_frame(frame)


def _face(obj: str, name: str, at: tuple[float, float, float], normal: tuple[float, float, float],
          xdir: tuple[float, float, float], extent: tuple[float, float] | None = None,
          radius: float | None = None) -> Feature:
    return Feature(obj, name, "face", _builtin(at, normal, xdir), extent=extent, radius=radius, builtin=True)


def block_features(obj: str, size: ArrayLike) -> dict[str, Feature]:
    """The six faces of a block of ``size`` (sx, sy, sz) centred on its reference point."""
    sx, sy, sz = (float(v) / 2.0 for v in np.asarray(size, dtype=np.float64))
    x, y = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)
    faces = [
        _face(obj, "right", (sx, 0.0, 0.0), (1.0, 0.0, 0.0), y, (sy, sz)),
        _face(obj, "left", (-sx, 0.0, 0.0), (-1.0, 0.0, 0.0), y, (sy, sz)),
        _face(obj, "back", (0.0, sy, 0.0), (0.0, 1.0, 0.0), x, (sx, sz)),
        _face(obj, "front", (0.0, -sy, 0.0), (0.0, -1.0, 0.0), x, (sx, sz)),
        _face(obj, "top", (0.0, 0.0, sz), (0.0, 0.0, 1.0), x, (sx, sy)),
        _face(obj, "bottom", (0.0, 0.0, -sz), (0.0, 0.0, -1.0), x, (sx, sy)),
    ]
    return {f.name: f for f in faces}


def cylinder_features(obj: str, radius: float, length: float) -> dict[str, Feature]:
    """The end faces (discs), the shaft and the side of a cylinder along its local z axis.

    The shaft's tip is the centre of the bottom end and its axis points out of it (-z).
    The side is the curved face between the ends: its frame at the centre, z along the axis.
    """
    r, half = float(radius), float(length) / 2.0
    x, z = (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)
    top = _face(obj, "top", (0.0, 0.0, half), z, x, radius=r)
    bottom = _face(obj, "bottom", (0.0, 0.0, -half), (0.0, 0.0, -1.0), x, radius=r)
    shaft = Feature(obj, "shaft", "shaft", _builtin((0.0, 0.0, -half), (0.0, 0.0, -1.0), x),
                    radius=r, length=float(length), builtin=True)
    side = Feature(obj, "side", "face", _builtin((0.0, 0.0, 0.0), z, x), radius=r, length=float(length),
                   builtin=True, surface="cylinder")
    return {"top": top, "bottom": bottom, "shaft": shaft, "side": side}


def sphere_features(obj: str, radius: float) -> dict[str, Feature]:
    """The one feature of a sphere: its ``surface``, a curved face, its frame at the centre."""
    surface = Feature(obj, "surface", "face", _builtin((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0)),
                      radius=float(radius), builtin=True, surface="sphere")
    return {"surface": surface}


class PlacedFeature(NamedTuple):
    """A feature together with its world frame ``feature2world``."""

    feature: Feature
    feature2world: np.ndarray

    @property
    def origin(self) -> np.ndarray:
        """The frame origin in world coordinates."""
        return self.feature2world[:3, 3]

    @property
    def axis(self) -> np.ndarray:
        """The frame's z axis in world coordinates."""
        return self.feature2world[:3, 2]

    @property
    def xdir(self) -> np.ndarray:
        """The frame's x axis in world coordinates."""
        return self.feature2world[:3, 0]

    @property
    def ydir(self) -> np.ndarray:
        """The frame's y axis in world coordinates."""
        return self.feature2world[:3, 1]


def place(feature: Feature, body2world: ArrayLike) -> PlacedFeature:
    """The feature with its world frame, from its body's world pose."""
    return PlacedFeature(feature, concat(feature.feature2body, body2world))
