"""Do solids interpenetrate at a pose? Blocks, cylinders and spheres (paper 8.4, range of motion).

Glossary: a *solid* is a block (half-extents ``h`` along its local axes), a cylinder
(radius ``r``, half-length ``h_z`` along its local z axis) or a sphere (radius ``b``);
``n`` a unit candidate axis;
the *overlap* along ``n`` is how far the two shadows on ``n`` overlap (negative: the gap
between them); *SAT* the separating axis theorem: two convex solids are apart exactly
when some axis has a negative overlap, and the smallest overlap over all axes is the
depth of interpenetration (the shortest translation pulling them apart).

- :class:`Solid`, :func:`solid_from_object`, :func:`solids_from_model` -- a block,
  cylinder or sphere and its world pose, with its holes (:mod:`kr.geometry.holes`), from the
  loader's objects; :func:`bounding_radius` the radius of its bounding sphere, without
  making it.
- :func:`penetration` -- the depth of overlap of two solids (<= ``tol.linear``: none).
- :func:`penetrations` -- the same for many pairs at once (numpy over pairs and axes).
- :func:`colliding_pairs` -- every interpenetrating pair among many solids, with a
  bounding-sphere sweep as the broad phase.

One support formula serves every shape (:func:`shadow`): the half-width of a solid's
shadow on ``n`` is ``sum_i h_i |R_i . n| + r sqrt(1 - (R_z . n)^2) + b`` (a block has
``r = b = 0``; a cylinder ``h_x = h_y = 0``, ``b = 0``; a sphere ``h = 0``, ``r = 0``: its
shadow is its radius on every axis), exact for all three.

Exactness: block-block uses the 15 axes (3 + 3 face normals and the 9 cross products of
edge directions), which hold the separating direction of every separated pair and the
direction of least overlap of every overlapping one: the verdict and the depth are
exact. With a cylinder the candidate axes are: each solid's face normals and axis, the
cross products of a cylinder's axis with the other's edge directions or axis, the
directions from a cylinder's axis to each block corner (side against corner or edge
parallel to the axis) and from each cap's rim to each block corner (rim against
corner), the direction between the nearest points of two cylinders' axes and the
offsets between their centres (side against side), and from one cylinder's axis to the
other's rims (rim against side). Rim against a block edge and rim against rim have
separating directions no closed form gives, so a pair these axes call interpenetrating
is settled by GJK (the distance between convex solids from their support points): if
GJK proves a gap, the pair is apart (the result is minus that gap's lower bound); if the
two solids shrunk by ``e = tol.linear / (2 sqrt 3)`` are apart, the true depth is at
most ``tol.linear`` (each solid lies within ``sqrt 3 e`` of its shrunk self) and that is
reported; otherwise the shrunk solids meet, so the true depth is at least ``2 e``, and
the candidate axes' least overlap is reported, an upper bound of the true depth
(exact whenever the direction of least overlap is among them, as for every contact an
assembly puts in: face on face, cap on face, side on face, side on side, a cylinder
along a block edge). So with cylinders "apart" and "touching" are always right, and a
pair reported interpenetrating does interpenetrate, by at least about ``tol.linear / 2``
(``2 e`` less GJK's accuracy, ``e / 4``).

With a sphere every verdict and depth is exact: the candidate axes are the other solid's
face normals (and a cylinder's axis and the direction from its axis to the centre) and
the direction from the other solid's point nearest the sphere's centre to it, which
holds the direction of least overlap whether the centre is outside the other solid
(then the depth is the radius less the distance) or inside it (a face, a cap or the
side is nearest); two spheres need only the line of their centres.

Holes: a solid with holes is the solid minus their regions. A pair that interpenetrates
as plain solids is tested again with the holes: if either lies, wherever it is within
the other, inside one of the other's holes (:func:`kr.geometry.holes.inside_hole`, exact
to ``tol.linear`` for holes along a block's face normal or a cylinder's axis that are
not cut open at the part's edge), the depth is 0 (none); otherwise the plain solids'
depth stands, an upper bound of the holed solids' (pulling the plain solids apart pulls
the holed ones apart). Solids without holes get exactly what they got before.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from kr.errors import SolidError
from kr.geometry.holes import Hole, holes_of, inside_hole, section_within
from kr.geometry.tolerance import DEFAULT, SOLVER_ROUNDING, Tolerance

__all__ = [
    "SOLID_KINDS",
    "Solid",
    "Hole",
    "SolidError",
    "solid_from_object",
    "bounding_radius",
    "solids_from_model",
    "penetration",
    "penetrations",
    "colliding_pairs",
    "shadow",
]

SOLID_KINDS = ("block", "cylinder", "sphere")

# GJK iterations before giving up (then the candidate axes' answer stands).
_GJK_STEPS = 100



def _given(dimension: float | None) -> float:
    """A cylinder's or a sphere's radius or length, which construction checked is there."""
    if dimension is None:
        raise SolidError("expected a cylinder's radius and length, or a sphere's radius, got none")
    return float(dimension)


def shadow(R: np.ndarray, half: np.ndarray, rounds: np.ndarray, balls: np.ndarray, axes: np.ndarray) -> np.ndarray:
    """Half-width of each solid's shadow on each axis (see the module):
    R (P,3,3), half (P,3), rounds (P,) a cylinder's radius, balls (P,) a sphere's, axes (P,K,3) -> (P,K)."""
    local = np.einsum("pki,pij->pkj", axes, R)  # components of n in the local frame
    along_z = np.clip(np.abs(local[:, :, 2]), 0.0, 1.0)
    return (np.einsum("pkj,pj->pk", np.abs(local), half) + rounds[:, None] * np.sqrt(1.0 - along_z ** 2)
            + balls[:, None])


@dataclass(frozen=True, eq=False)
class Solid:
    """A block of ``size`` (sx, sy, sz), a cylinder of ``radius`` and ``length`` (local z) or a
    sphere of ``radius``, at ``body2world``.

    ``holes`` are cut out of it (:mod:`kr.geometry.holes`).
    """

    kind: str
    body2world: np.ndarray
    size: tuple[float, float, float] | None = None
    radius: float | None = None
    length: float | None = None
    holes: tuple[Hole, ...] = ()

    def __post_init__(self) -> None:
        if self.kind not in SOLID_KINDS:
            raise SolidError(f"expected a solid kind among {SOLID_KINDS!r}, got {self.kind!r}")
        pose = np.array(self.body2world, dtype=np.float64)
        if pose.shape != (4, 4):
            raise SolidError(f"expected a 4x4 body2world, got shape {pose.shape}")
        pose.setflags(write=False)
        object.__setattr__(self, "body2world", pose)
        dims = {"block": self.size, "cylinder": (self.radius, self.length), "sphere": (self.radius,)}[self.kind]
        if dims is None or any(d is None or not float(d) > 0.0 for d in dims):
            need = {"block": "size (3 positive numbers)", "cylinder": "radius and length (positive)",
                    "sphere": "a positive radius"}[self.kind]
            raise SolidError(f"a {self.kind} needs {need}, got {dims!r}")

    @property
    def half_extents(self) -> np.ndarray:
        """Half-extents along the local axes (a cylinder: 0, 0, half its length; a sphere: none)."""
        if self.kind == "block":
            return np.asarray(self.size, dtype=np.float64) / 2.0
        if self.kind == "sphere":
            return np.zeros(3)
        return np.array([0.0, 0.0, _given(self.length) / 2.0])

    @property
    def round_radius(self) -> float:
        """The radius swept about the local z axis (a cylinder's, a sphere's; 0 for a block)."""
        return 0.0 if self.kind == "block" else _given(self.radius)

    @property
    def disc_radius(self) -> float:
        """A cylinder's radius, the round part of its shadow (0 for a block or a sphere)."""
        return _given(self.radius) if self.kind == "cylinder" else 0.0

    @property
    def ball_radius(self) -> float:
        """A sphere's radius, its shadow on every axis (0 for a block or a cylinder)."""
        return _given(self.radius) if self.kind == "sphere" else 0.0

    @property
    def bounding_radius(self) -> float:
        """The radius of the smallest sphere about the centre holding the solid."""
        return _sphere_radius(self.half_extents.tolist(), self.round_radius)


def solid_from_object(obj: Any, body2world: ArrayLike) -> Solid:
    """The solid of a block, cylinder or sphere :class:`kr.model.assembly.ObjectModel` at ``body2world``,
    its holes cut out.

    Raises
    ------
    SolidError
        For an assembly (its parts are the solids).
    """
    if obj.shape == "block":
        return Solid("block", np.asarray(body2world), size=tuple(obj.size), holes=_holes(obj))
    if obj.shape == "cylinder":
        return Solid("cylinder", np.asarray(body2world), radius=obj.radius, length=obj.length, holes=_holes(obj))
    if obj.shape == "sphere":
        return Solid("sphere", np.asarray(body2world), radius=obj.radius, holes=_holes(obj))
    raise _not_a_solid(obj)


def bounding_radius(obj: Any) -> float:
    """The :attr:`Solid.bounding_radius` of a block, cylinder or sphere model object, without making its solid.

    Holes only take material away, so they are not needed (nor made) for it: what a
    broad phase over a whole assembly wants once per body.

    Raises
    ------
    SolidError
        For an assembly (its parts are the solids).
    """
    if obj.shape == "block":
        return _sphere_radius([float(x) / 2.0 for x in obj.size], 0.0)
    if obj.shape == "cylinder":
        return _sphere_radius([0.0, 0.0, _given(obj.length) / 2.0], _given(obj.radius))
    if obj.shape == "sphere":
        return _given(obj.radius)
    raise _not_a_solid(obj)


def _not_a_solid(obj: Any) -> SolidError:
    return SolidError(f"object {obj.name} is an {obj.shape}: expected a block, a cylinder or a sphere (use its parts)")


def _sphere_radius(half_extents: list[float], round_radius: float) -> float:
    """How far the furthest point of a solid is from its centre: its corner, or its cap's rim."""
    return math.hypot(*half_extents, round_radius)


def _holes(obj: Any) -> tuple[Hole, ...]:
    """The object's holes: its own, made once, where it keeps them (a model object does)."""
    holes = getattr(obj, "holes", None)
    if holes is not None:
        return tuple(holes)
    return holes_of((getattr(obj, "features", None) or {}).values())


def solids_from_model(model: Any, body2world: Mapping[str, ArrayLike] | None = None) -> dict[str, Solid]:
    """Every block, cylinder and sphere of a :class:`kr.model.assembly.AssemblyModel`, at ``body2world``.

    ``body2world`` defaults to the model's own poses; pass the poses after a simulated
    motion to check the destination. Assemblies are skipped (their parts are listed).
    """
    poses = model.body2world if body2world is None else body2world
    return {name: solid_from_object(obj, poses[name]) for name, obj in model.objects.items()
            if obj.shape in SOLID_KINDS}


class _Batch:
    """Centres (P, 3), rotations (P, 3, 3), half-extents (P, 3), a cylinder's radii and a sphere's (P,) of solids."""

    def __init__(self, solids: list[Solid]) -> None:
        poses = np.array([s.body2world for s in solids]).reshape(-1, 4, 4)
        self.centre = poses[:, :3, 3]
        self.R = poses[:, :3, :3]
        self.half = np.array([s.half_extents for s in solids]).reshape(-1, 3)
        self.round = np.array([s.disc_radius for s in solids], dtype=np.float64)
        self.ball = np.array([s.ball_radius for s in solids], dtype=np.float64)

    def take(self, idx: np.ndarray) -> _Batch:
        out = object.__new__(_Batch)
        out.centre, out.R, out.half, out.round = self.centre[idx], self.R[idx], self.half[idx], self.round[idx]
        out.ball = self.ball[idx]
        return out

    def reach(self, axes: np.ndarray) -> np.ndarray:
        """Half-width of each solid's shadow on each axis: axes (P, K, 3) -> (P, K)."""
        return shadow(self.R, self.half, self.round, self.ball, axes)

    def nearest(self, points: np.ndarray, cylinder: bool) -> np.ndarray:
        """The point of each block (or each cylinder) nearest each point, (P, 3) -> (P, 3)."""
        local = np.einsum("pji,pj->pi", self.R, points - self.centre)
        if cylinder:
            flat = np.hypot(local[:, 0], local[:, 1])
            scale = np.where(flat > self.round, self.round / np.where(flat > 0.0, flat, 1.0), 1.0)
            local = np.c_[local[:, 0] * scale, local[:, 1] * scale, np.clip(local[:, 2], -self.half[:, 2],
                                                                             self.half[:, 2])]
        else:
            local = np.clip(local, -self.half, self.half)
        return self.centre + np.einsum("pij,pj->pi", self.R, local)

    @property
    def axis(self) -> np.ndarray:
        return self.R[:, :, 2]

    def corners(self) -> np.ndarray:
        """The 8 corners of each block, (P, 8, 3)."""
        signs = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)], dtype=np.float64)
        local = signs[None, :, :] * self.half[:, None, :]
        return self.centre[:, None, :] + np.einsum("pij,pkj->pki", self.R, local)

    def caps(self) -> np.ndarray:
        """The centres of both end caps of each cylinder, (P, 2, 3)."""
        off = self.axis * self.half[:, 2:3]
        return np.stack((self.centre + off, self.centre - off), axis=1)


def _perp(v: np.ndarray, axis: np.ndarray) -> np.ndarray:
    """The part of ``v`` (P, K, 3) at right angles to ``axis`` (P, 3)."""
    return v - np.einsum("pki,pi->pk", v, axis)[:, :, None] * axis[:, None, :]


def _rim_points(cyl: _Batch, points: np.ndarray) -> np.ndarray:
    """For each point (P, K, 3) and each cap, the rim point nearest it: (P, 2K, 3)."""
    caps = cyl.caps()
    out = []
    for c in range(2):
        rel = _perp(points - caps[:, c, None, :], cyl.axis)
        norm = np.linalg.norm(rel, axis=2, keepdims=True)
        direction = np.divide(rel, norm, out=np.zeros_like(rel), where=norm > 0.0)
        out.append(caps[:, c, None, :] + cyl.round[:, None, None] * direction)
    return np.concatenate(out, axis=1)


def _axis_closest(c1: np.ndarray, u1: np.ndarray, l1: np.ndarray, c2: np.ndarray, u2: np.ndarray,
                  l2: np.ndarray) -> np.ndarray:
    """The vector between the nearest points of two segments (centre, unit dir, half-length), (P, 3)."""
    w = c1 - c2
    b = np.einsum("pi,pi->p", u1, u2)
    d = np.einsum("pi,pi->p", u1, w)
    e = np.einsum("pi,pi->p", u2, w)
    denom = 1.0 - b * b
    parallel = denom <= 0.0  # nearly parallel is ill-conditioned but still gives a valid candidate
    s = np.where(parallel, 0.0, (b * e - d) / np.where(parallel, 1.0, denom))
    s = np.clip(s, -l1, l1)
    t = np.clip(b * s + e, -l2, l2)
    s = np.clip(b * t - d, -l1, l1)
    return (c1 + s[:, None] * u1) - (c2 + t[:, None] * u2)


def _block_block_axes(a: _Batch, b: _Batch) -> np.ndarray:
    ea, eb = np.swapaxes(a.R, 1, 2), np.swapaxes(b.R, 1, 2)  # rows: the local axes in world
    cross = np.cross(ea[:, :, None, :], eb[:, None, :, :]).reshape(-1, 9, 3)
    return np.concatenate((ea, eb, cross), axis=1)


def _block_cylinder_axes(box: _Batch, cyl: _Batch) -> np.ndarray:
    e = np.swapaxes(box.R, 1, 2)
    u = cyl.axis
    corners = box.corners()
    side = _perp(corners - cyl.centre[:, None, :], u)
    to_rim = np.concatenate((corners, corners), axis=1) - _rim_points(cyl, corners)
    return np.concatenate((e, u[:, None, :], np.cross(u[:, None, :], e), side, to_rim), axis=1)


def _cylinder_cylinder_axes(a: _Batch, b: _Batch) -> np.ndarray:
    ua, ub = a.axis, b.axis
    between = _axis_closest(a.centre, ua, a.half[:, 2], b.centre, ub, b.half[:, 2])
    offset = b.centre - a.centre
    sideways_a = offset - np.einsum("pi,pi->p", offset, ua)[:, None] * ua
    sideways_b = offset - np.einsum("pi,pi->p", offset, ub)[:, None] * ub
    rims_a = _rim_points(a, b.centre[:, None, :])  # a's rim points nearest b's centre
    rims_b = _rim_points(b, a.centre[:, None, :])
    from_b = _perp(rims_a - b.centre[:, None, :], ub)
    from_a = _perp(rims_b - a.centre[:, None, :], ua)
    return np.concatenate((ua[:, None, :], ub[:, None, :], np.cross(ua, ub)[:, None, :], between[:, None, :],
                           sideways_a[:, None, :], sideways_b[:, None, :], from_b, from_a), axis=1)


def _sphere_axes(ball: _Batch, other: _Batch, kind: str) -> np.ndarray:
    """Candidate axes of a sphere against a block, a cylinder or a sphere (see the module), (P, K, 3).

    The world x axis comes last, so that two spheres on one centre have an axis still.
    """
    c = ball.centre
    x = np.broadcast_to(np.array([1.0, 0.0, 0.0]), c.shape)
    if kind == "sphere":
        return np.stack((other.centre - c, x), axis=1)
    toward = c - other.nearest(c, kind == "cylinder")
    if kind == "block":
        return np.concatenate((np.swapaxes(other.R, 1, 2), toward[:, None, :], x[:, None, :]), axis=1)
    u = other.axis
    radial = _perp((c - other.centre)[:, None, :], u)[:, 0, :]
    return np.stack((u, radial, toward, x), axis=1)


def _depths(a: _Batch, b: _Batch, axes: np.ndarray) -> np.ndarray:
    """The least overlap over each pair's candidate axes (P,); degenerate axes ignored."""
    norm = np.linalg.norm(axes, axis=2)
    good = norm > 0.0  # any direction is a valid SAT axis; only a zero vector has none
    n = np.divide(axes, norm[:, :, None], out=np.zeros_like(axes), where=good[:, :, None])
    gap = np.abs(np.einsum("pki,pi->pk", n, b.centre - a.centre))
    overlap = a.reach(n) + b.reach(n) - gap
    overlap = np.where(good, overlap, np.inf)
    return overlap.min(axis=1)


class _Convex:
    """One solid for GJK: centre, rotation, half-extents, round radius; its support point in a direction."""

    def __init__(self, centre: np.ndarray, R: np.ndarray, half: np.ndarray, round_radius: float) -> None:
        self.centre, self.R, self.half, self.round = centre, R, half, round_radius

    def eroded(self, depth: float) -> _Convex:
        """The solid shrunk by ``depth`` from every face (kept non-negative)."""
        half = np.where(self.half > 0.0, np.maximum(self.half - depth, 0.0), 0.0)
        return _Convex(self.centre, self.R, half, max(self.round - depth, 0.0) if self.round > 0.0 else 0.0)

    def project(self, point: np.ndarray) -> np.ndarray:
        """The point of the solid nearest ``point``."""
        local = self.R.T @ (point - self.centre)
        local = np.clip(local, -self.half, self.half) if self.round <= 0.0 else local
        if self.round > 0.0:
            local[2] = float(np.clip(local[2], -self.half[2], self.half[2]))
            flat = float(np.hypot(local[0], local[1]))
            if flat > self.round:
                local[:2] *= self.round / flat
        return self.centre + self.R @ local

    def holds(self, point: np.ndarray) -> bool:
        """Is ``point`` in the solid?"""
        local = self.R.T @ (point - self.centre)
        if self.round > 0.0:
            return bool(abs(local[2]) <= self.half[2] and np.hypot(local[0], local[1]) <= self.round)
        return bool(np.all(np.abs(local) <= self.half))

    def support(self, d: np.ndarray) -> np.ndarray:
        local = self.R.T @ d
        point = np.where(local >= 0.0, self.half, -self.half)
        flat = float(np.hypot(local[0], local[1]))
        if self.round > 0.0 and flat > 0.0:
            point = point + self.round * np.array([local[0] / flat, local[1] / flat, 0.0])
        return self.centre + self.R @ point


def _nearest_on_simplex(W: list[np.ndarray]) -> tuple[np.ndarray, list[np.ndarray]]:
    """The point of the hull of up to 4 points nearest the origin, and the fewest points spanning it."""
    best: tuple[float, np.ndarray, list[np.ndarray]] = (float(W[0] @ W[0]), W[0], [W[0]])
    for size in range(1, len(W) + 1):
        for subset in itertools.combinations(W, size):
            P = np.array(subset)
            E = P[1:] - P[0]
            if size == 1:
                lam = np.ones(1)
            else:
                G = E @ E.T
                if abs(float(np.linalg.det(G))) <= SOLVER_ROUNDING * float(np.trace(G)) ** (size - 1):
                    continue
                mu = np.linalg.solve(G, -E @ P[0])
                lam = np.r_[1.0 - mu.sum(), mu]
            if np.any(lam < -SOLVER_ROUNDING):
                continue
            point = lam @ P
            norm = float(point @ point)
            if norm < best[0] * (1.0 - SOLVER_ROUNDING):
                best = (norm, point, list(subset))
        if best[0] == 0.0:
            break
    return best[1], best[2]


def _separation(a: _Convex, b: _Convex, accuracy: float) -> float:
    """A lower bound of the distance between two convex solids (GJK); <= 0 when they meet within ``accuracy``."""
    v = a.centre - b.centre
    W: list[np.ndarray] = []
    lower = -np.inf
    for _ in range(_GJK_STEPS):
        length = float(np.linalg.norm(v))
        if length <= accuracy:
            return min(lower, 0.0)
        w = a.support(-v) - b.support(v)
        lower = max(lower, float(np.dot(v, w)) / length)
        if length - lower <= accuracy:
            return lower
        W.append(w)
        v, W = _nearest_on_simplex(W)
    return lower


def _common_point(a: _Convex, b: _Convex, steps: int = 32) -> bool:
    """Is a point of both solids found by a few alternating projections (a cheap proof that they meet)?"""
    x = (a.centre + b.centre) / 2.0
    for _ in range(steps):
        x = b.project(a.project(x))
        if a.holds(x):
            return True
    return False


def _refine(a: _Batch, b: _Batch, i: int, depth: float, tol: Tolerance) -> float:
    """Settle a pair with a cylinder that the candidate axes call interpenetrating (see the module)."""
    ca = _Convex(a.centre[i], a.R[i], a.half[i], float(a.round[i]))
    cb = _Convex(b.centre[i], b.R[i], b.half[i], float(b.round[i]))
    erosion = tol.linear / (2.0 * np.sqrt(3.0))
    shrunk_a, shrunk_b = ca.eroded(erosion), cb.eroded(erosion)
    if _common_point(shrunk_a, shrunk_b):
        return depth  # the shrunk solids meet, as GJK would find (and more cheaply)
    gap = _separation(ca, cb, erosion / 4.0)
    if gap > 0.0:
        return -gap
    if _separation(shrunk_a, shrunk_b, erosion / 4.0) > 0.0:
        return min(depth, tol.linear)
    return depth


def penetrations(first: list[Solid], second: list[Solid], tol: Tolerance = DEFAULT) -> np.ndarray:
    """The depth of overlap of each pair (first[i], second[i]) (P,); <= ``tol.linear`` means none.

    Positive: how far the solids interpenetrate (exact for blocks; an upper bound with
    cylinders, see the module). Zero or negative: touching, or apart by at least that
    much.
    """
    if len(first) != len(second):
        raise ValueError(f"expected as many first solids as second, got {len(first)} and {len(second)}")
    out = np.empty(len(first))
    if not first:
        return out
    code = {"block": 0, "cylinder": 1, "sphere": 4}
    kinds = np.array([code[s.kind] + 2 * code[t.kind] for s, t in zip(first, second, strict=True)])
    a, b = _Batch(first), _Batch(second)
    for kind in np.unique(kinds):
        idx = np.nonzero(kinds == kind)[0]
        pa, pb = a.take(idx), b.take(idx)
        if kind >= 4:  # a sphere: exact axes, nothing to refine
            sphere_a = first[int(idx[0])].kind == "sphere"
            ball, other = (pa, pb) if sphere_a else (pb, pa)
            other_kind = (second if sphere_a else first)[int(idx[0])].kind
            depths = _depths(ball, other, _sphere_axes(ball, other, other_kind))
            for k in np.flatnonzero(depths > tol.linear).tolist():
                s, t = first[idx[k]], second[idx[k]]
                if (s.holes or t.holes) and (_in_a_hole(s, t, tol) or _in_a_hole(t, s, tol)):
                    depths[k] = 0.0
            out[idx] = depths
            continue
        if kind == 0:
            axes = _block_block_axes(pa, pb)
        elif kind == 2:
            axes = _block_cylinder_axes(pa, pb)
        elif kind == 1:
            axes = _block_cylinder_axes(pb, pa)
        else:
            axes = _cylinder_cylinder_axes(pa, pb)
        depths = _depths(pa, pb, axes)
        for k in np.flatnonzero(depths > tol.linear).tolist():
            s, t = first[idx[k]], second[idx[k]]
            if (s.holes or t.holes) and (_in_a_hole(s, t, tol) or _in_a_hole(t, s, tol)):
                depths[k] = 0.0  # within a hole: the plain solids' depth is none with the hole cut out
            elif kind != 0:
                depths[k] = _refine(pa, pb, k, float(depths[k]), tol)
        out[idx] = depths
    return out


def _in_a_hole(holed: Solid, other: Solid, tol: Tolerance) -> bool:
    """Does ``other`` lie, wherever it is within ``holed``, inside one of ``holed``'s holes?

    Each hole is first given the cheap test (the section across its axis within it), then the full one."""
    if not holed.holes:
        return False
    pose = holed.body2world
    other_pose = other.body2world
    frames = [pose @ hole.hole2body for hole in holed.holes]
    for hole, hole2world in zip(holed.holes, frames, strict=True):
        if section_within(hole2world, hole, other_pose[:3, 3], other_pose[:3, :3], other.half_extents,
                          other.disc_radius, tol, ball=other.ball_radius):
            return True
    R, centre = pose[:3, :3], pose[:3, 3]
    for hole, hole2world in zip(holed.holes, frames, strict=True):
        u = hole2world[:3, 2]
        reach = float(shadow(R[None], holed.half_extents[None], np.array([holed.disc_radius]),
                             np.array([holed.ball_radius]), u[None, None, :])[0, 0])
        middle = float(u @ (centre - hole2world[:3, 3]))
        if inside_hole(hole2world, hole, (middle - reach, middle + reach), other_pose[:3, 3], other_pose[:3, :3],
                       other.half_extents, other.disc_radius, tol, ball=other.ball_radius):
            return True
    return False


def penetration(a: Solid, b: Solid, tol: Tolerance = DEFAULT) -> float:
    """The depth by which two solids interpenetrate; at most ``tol.linear`` means they do not.

    Touching faces give 0. With a cylinder, ``tol`` also sets how finely a doubtful
    pair is settled (see the module).

    Examples
    --------
    >>> from kr.geometry.transforms import transform_from_xyz_rpy
    >>> a = Solid("block", np.eye(4), size=(10, 10, 10))
    >>> b = Solid("block", transform_from_xyz_rpy([0, 0, 9]), size=(10, 10, 10))
    >>> round(penetration(a, b), 12)
    1.0
    """
    return float(penetrations([a], [b], tol)[0])


def _sweep_pairs(centre: np.ndarray, radius: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Index pairs (i < j in sweep order) whose bounding spheres meet, by sort and sweep on the widest axis."""
    n = len(radius)
    if n < 2:
        return np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp)
    axis = int(np.argmax(np.ptp(centre, axis=0)))
    lo, hi = centre[:, axis] - radius, centre[:, axis] + radius
    order = np.argsort(lo, kind="stable")
    lo_sorted = lo[order]
    # bodies j > i in sweep order whose interval starts before i's ends
    ends = np.searchsorted(lo_sorted, hi[order], side="right")
    counts = ends - np.arange(n) - 1
    counts = np.maximum(counts, 0)
    i_sorted = np.repeat(np.arange(n), counts)
    start = np.repeat(np.cumsum(counts) - counts, counts)
    j_sorted = i_sorted + 1 + (np.arange(len(i_sorted)) - start)
    i, j = order[i_sorted], order[j_sorted]
    gap = np.linalg.norm(centre[i] - centre[j], axis=1) - radius[i] - radius[j]
    keep = gap < 0.0
    return i[keep], j[keep]


def colliding_pairs(solids: Mapping[str, Solid], in_contact: set[frozenset[str]],
                    tol: Tolerance = DEFAULT) -> list[tuple[str, str, float]]:
    """Every pair of solids that interpenetrates by more than ``tol.linear``, with the depth.

    Pairs in ``in_contact`` (related by a fit, say, which the caller exempts) are not
    tested. Bounding spheres that do not meet are skipped without a
    narrow test. Returns ``(name, name, depth)`` with the names in sorted order, the
    list sorted by names.
    """
    names = list(solids)
    batch = _Batch([solids[k] for k in names])
    radius = np.array([solids[k].bounding_radius for k in names])
    i, j = _sweep_pairs(batch.centre, radius + tol.linear)
    pairs = sorted(tuple(sorted((names[x], names[y]))) for x, y in zip(i.tolist(), j.tolist(), strict=True)
                   if frozenset((names[x], names[y])) not in in_contact)
    if not pairs:
        return []
    depth = penetrations([solids[p] for p, _ in pairs], [solids[q] for _, q in pairs], tol)
    return [(p, q, float(d)) for (p, q), d in zip(pairs, depth, strict=True) if d > tol.linear]
