"""Which solids a set of solids meets when it translates along a direction, and where first.

Glossary: the *movers* translate along the unit direction ``d`` by ``t`` from 0 to
``length``; an *obstacle* stays; a pair *meets* at ``t`` when the solids interpenetrate
there deeper than ``tol.linear`` (touching faces do not meet; a shaft within a hole does
not, the hole being cut out). A pair that interpenetrates where it starts meets at once:
the same path taken the other way (the drivers' sweep, building) would make it go in.

- :func:`first_meetings` -- for every obstacle, the least ``t`` where a mover meets it
  (``inf``: never on the way).
- :func:`first_deepening` -- for a pair that may interpenetrate where it starts (a body
  and the partner of the fit it goes in by), the least ``t`` where it gets deeper.

How, in three stages, each exact or on the safe side:

1. Bounding spheres: a mover's centre moves along a line, so the ``t`` at which its
   sphere reaches an obstacle's is a closed-form window (a quadratic); pairs with none
   are never looked at again.
2. Separating axes under translation: for a fixed axis ``n`` the overlap of the two
   shadows is ``reach(n) - |n.(c_o - c_m) - t n.d|``, so the ``t`` at which it exceeds the
   tolerance is an open interval; the pair can meet only where every axis's interval and
   the window overlap. For two blocks the 15 axes of :mod:`kr.geometry.collision` are
   complete (they do not change with a translation), so that intersection *is* the set
   of meeting ``t``: exact, no sampling.
3. With a cylinder or a hole the complete axes change with ``t`` (or the holed solid is
   not convex). Two paths along the solids' axes are settled exactly first, the ones an
   assembly's fits make: a solid whose section across a hole's axis lies within the hole
   and moves along that axis stays in the hole's region (cut out: they never meet, unless
   it reaches a blind hole's bottom); two cylinders moving along their axes keep their
   sections (discs), so they meet where the discs and the lengths overlap. Any other
   pair's interval from stage 2 is sampled, steps no longer than half the smallest
   half-extent of the mover (the drivers' rule), by
   :func:`kr.geometry.collision.penetrations`, which cuts holes out.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from kr.geometry.collision import Solid, penetrations, shadow
from kr.geometry.holes import section_within
from kr.geometry.tolerance import DEFAULT, Tolerance

__all__ = ["first_meetings", "meetings", "first_deepening", "sweep_step", "Solids", "reach_on", "MOST_SAMPLES"]

#: Direction components below this are "not moving along the axis" (the interval is all or nothing).
_FLAT = 1.0e-12
#: The most poses a pair's path is sampled at: the drivers' bound (kr.motion.drivers.MAX_SWEEP_SAMPLES), past
#: which they refuse a motion, so a longer path is taken as meeting at once.
MOST_SAMPLES = 65536
#: Poses tested at a time: memory bounded, and a meeting early in a long path stops it early.
_CHUNK = 512


class Solids:
    """Many solids as arrays, made once: centres (N, 3), rotations (N, 3, 3), half-extents, round radii
    (N, 2: a cylinder's, a sphere's), bounding radii, and whether each may be settled exactly (a block
    without holes)."""

    def __init__(self, solids: Sequence[Solid]) -> None:
        self.solids = list(solids)
        poses = np.array([s.body2world for s in self.solids], dtype=np.float64).reshape(-1, 4, 4)
        self.centre = poses[:, :3, 3].copy()
        self.R = poses[:, :3, :3].copy()
        self.half = np.array([s.half_extents for s in self.solids], dtype=np.float64).reshape(-1, 3)
        self.round = np.array([(s.disc_radius, s.ball_radius) for s in self.solids], dtype=np.float64).reshape(-1, 2)
        self.radius = np.hypot(np.linalg.norm(self.half, axis=1), self.round.sum(axis=1))
        self.exact = np.array([s.kind == "block" and not s.holes for s in self.solids], dtype=bool)

    def __len__(self) -> int:
        return len(self.solids)


def reach_on(R: np.ndarray, half: np.ndarray, rounds: np.ndarray, axes: np.ndarray) -> np.ndarray:
    """Half-width of each solid's shadow on each axis: R (P,3,3), half (P,3), rounds (P,) a cylinder's radii
    or (P,2) a cylinder's and a sphere's (as :class:`Solids` holds them), axes (P,K,3) -> (P,K).

    :func:`kr.geometry.collision.shadow`'s formula, the one the collision tests use.
    """
    disc, ball = (rounds[:, 0], rounds[:, 1]) if rounds.ndim == 2 else (rounds, np.zeros_like(rounds))
    return shadow(R, half, disc, ball, axes)


def _axes(Ra: np.ndarray, Rb: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Fixed candidate axes of each pair (P, 18, 3): both frames' axes, their 9 crosses, and d x each axis of a.

    For two blocks the first 15 are the complete set; the rest only sharpen the filter
    for cylinders (a side sliding past an edge)."""
    ea, eb = np.swapaxes(Ra, 1, 2), np.swapaxes(Rb, 1, 2)
    cross = np.cross(ea[:, :, None, :], eb[:, None, :, :]).reshape(-1, 9, 3)
    along = np.cross(np.broadcast_to(d, ea.shape), ea)
    axes = np.concatenate((ea, eb, cross, along), axis=1)
    norm = np.linalg.norm(axes, axis=2, keepdims=True)
    return np.divide(axes, norm, out=np.zeros_like(axes), where=norm > 1.0e-9)


def _meeting_intervals(mc: np.ndarray, mR: np.ndarray, mh: np.ndarray, mr: np.ndarray,
                       oc: np.ndarray, oR: np.ndarray, oh: np.ndarray, orr: np.ndarray,
                       d: np.ndarray, tol: Tolerance) -> tuple[np.ndarray, np.ndarray]:
    """The open ``t`` interval (lo, hi) in which every fixed axis sees the pair overlap by more than the tolerance."""
    axes = _axes(mR, oR, d)
    good = np.linalg.norm(axes, axis=2) > 0.5
    spread = reach_on(mR, mh, mr, axes) + reach_on(oR, oh, orr, axes) - tol.linear
    gap = np.einsum("pki,pi->pk", axes, oc - mc)
    k = axes @ d
    moving = np.abs(k) > _FLAT
    safe_k = np.where(moving, k, 1.0)
    a = (gap - spread) / safe_k
    b = (gap + spread) / safe_k
    lo_axis = np.where(moving, np.minimum(a, b), np.where(np.abs(gap) < spread, -np.inf, np.inf))
    hi_axis = np.where(moving, np.maximum(a, b), np.where(np.abs(gap) < spread, np.inf, -np.inf))
    lo_axis = np.where(good & (spread > 0.0), lo_axis, np.where(good, np.inf, -np.inf))
    hi_axis = np.where(good & (spread > 0.0), hi_axis, np.where(good, -np.inf, np.inf))
    return lo_axis.max(axis=1), hi_axis.min(axis=1)


def first_meetings(movers: Sequence[Solid], obstacles: Sequence[Solid], d: Sequence[float], length: float,
                   tol: Tolerance = DEFAULT) -> np.ndarray:
    """For each obstacle, the least ``t`` in ``(0, length]`` at which some mover, moved by ``t d``, meets it.

    ``inf`` where none does. ``d`` is a unit vector.
    """
    if not obstacles:
        return np.full(0, math.inf)
    return meetings(Solids(movers), Solids(obstacles), np.arange(len(obstacles)), d, length, tol)


def meetings(movers: Solids, obstacles: Solids, rows: np.ndarray, d: Sequence[float], length: float,
             tol: Tolerance = DEFAULT, work: list[int] | None = None) -> np.ndarray:
    """:func:`first_meetings` of the obstacles ``rows`` of a batch made once: the least ``t`` for each row.

    ``work``, when given, gains the number of pairs tested and poses sampled: what it cost."""
    out = np.full(len(rows), math.inf)
    if not len(movers) or not len(rows) or not length > 0.0:
        return out
    direction = np.asarray(d, dtype=np.float64)
    oc = obstacles.centre[rows]
    # 1. Sphere windows, every mover against every obstacle.
    delta = oc[None, :, :] - movers.centre[:, None, :]
    along = delta @ direction
    perp2 = np.einsum("mok,mok->mo", delta, delta) - along ** 2
    reach2 = (movers.radius[:, None] + obstacles.radius[rows][None, :] + tol.linear) ** 2
    near = (perp2 < reach2)
    half_chord = np.sqrt(np.where(near, reach2 - perp2, 0.0))
    t0, t1 = along - half_chord, along + half_chord
    near &= (t1 > 0.0) & (t0 < length)
    mi, oj = np.nonzero(near)
    if not len(mi):
        return out
    oi = rows[oj]
    # 2. Separating axes under translation, every near pair at once.
    lo_axes, hi_axes = _meeting_intervals(movers.centre[mi], movers.R[mi], movers.half[mi], movers.round[mi],
                                          obstacles.centre[oi], obstacles.R[oi], obstacles.half[oi],
                                          obstacles.round[oi], direction, tol)
    lo = np.maximum(np.maximum(lo_axes, t0[mi, oj]), 0.0)
    hi = np.minimum(np.minimum(hi_axes, t1[mi, oj]), length)
    meet = lo < hi
    # Two blocks: exact, they meet just after lo (the interval is open).
    exact = meet & movers.exact[mi] & obstacles.exact[oi]
    np.minimum.at(out, oj[exact], lo[exact])
    # 3. A cylinder or a hole: sampled.
    if work is not None:
        work.append(len(mi))
    for p in np.flatnonzero(meet & ~exact).tolist():
        mover, obstacle = movers.solids[int(mi[p])], obstacles.solids[int(oi[p])]
        hit = _along_axes(mover, obstacle, direction, float(lo[p]), float(hi[p]), tol)
        if hit is None:
            if work is not None:
                work.append(max(2, math.ceil((float(hi[p]) - float(lo[p])) / sweep_step(mover)) + 1))
            hit = _sampled(mover, obstacle, direction, float(lo[p]), float(hi[p]), tol)
        elif work is not None:
            work.append(1)
        out[oj[p]] = min(out[oj[p]], hit)
    return out


def _along_axes(mover: Solid, obstacle: Solid, d: np.ndarray, lo: float, hi: float, tol: Tolerance) -> float | None:
    """The first meeting in [lo, hi] settled without sampling, where the path runs along the solids' axes; None
    where it does not (then sample).

    Two such cases, the ones an assembly's fits make (a pin drawn along its hole, a stack of pins):

    - one solid's section across ``d`` lies within a hole of the other whose axis is ``d``, all the way
      along the path (a through hole, or a blind one it does not reach the bottom of): the moving solid
      stays in that hole's region, cut out of the holed one, so they never meet;
    - two plain cylinders with their axes along ``d``: their sections are discs that do not change on the
      way, so they meet where the discs overlap by more than the tolerance and the lengths do too.
    """
    for holed, other, sign in ((obstacle, mover, 1.0), (mover, obstacle, -1.0)):
        if holed.holes and _stays_in_a_hole(holed, other, sign * d, lo, hi, tol):
            return math.inf
    if mover.kind == obstacle.kind == "cylinder" and not mover.holes and not obstacle.holes:
        return _cylinders_along(mover, obstacle, d, lo, hi, tol)
    return None


def _stays_in_a_hole(holed: Solid, other: Solid, d: np.ndarray, lo: float, hi: float, tol: Tolerance) -> bool:
    """Does ``other``, moved by ``t d`` (t in [lo, hi]) relative to ``holed``, stay in the region of one of
    its holes whose axis is along ``d`` (:func:`kr.geometry.holes.section_within`)?"""
    pose = holed.body2world
    for hole in holed.holes:
        hole2world = pose @ hole.hole2body
        along = float(hole2world[:3, 2] @ d)
        if abs(abs(along) - 1.0) > 1.0e-12:
            continue
        if section_within(hole2world, hole, other.body2world[:3, 3], other.body2world[:3, :3], other.half_extents,
                          other.disc_radius, tol, ball=other.ball_radius, travel=(along * lo, along * hi)):
            return True
    return False


def _cylinders_along(mover: Solid, obstacle: Solid, d: np.ndarray, lo: float, hi: float,
                     tol: Tolerance) -> float | None:
    """The first ``t`` in [lo, hi] at which two cylinders with axes along ``d`` overlap by more than ``tol``."""
    axis = mover.body2world[:3, 2]
    if abs(abs(float(axis @ d)) - 1.0) > 1.0e-12 or abs(abs(float(obstacle.body2world[:3, 2] @ d)) - 1.0) > 1.0e-12:
        return None
    offset = obstacle.body2world[:3, 3] - mover.body2world[:3, 3]
    ahead = float(offset @ d)
    across = offset - ahead * d
    if mover.disc_radius + obstacle.disc_radius - math.sqrt(float(across @ across)) <= tol.linear:
        return math.inf  # the discs never overlap by more than the tolerance: the shadow across the offset
    # Along d the two lengths overlap by more than tol for t in (ahead - reach, ahead + reach).
    reach = (mover.length or 0.0) / 2.0 + (obstacle.length or 0.0) / 2.0 - tol.linear
    first, last = max(lo, ahead - reach), min(hi, ahead + reach)
    return first if first < last else math.inf


def first_deepening(mover: Solid, obstacle: Solid, d: Sequence[float], length: float,
                    tol: Tolerance = DEFAULT) -> float:
    """The least ``t`` in ``(0, length]`` at which ``mover``, moved by ``t d``, interpenetrates ``obstacle`` deeper
    (by more than ``tol.linear``) than where it starts; ``inf`` where it never does.

    For the body a fit is made with and the fit's partner: the drivers let the pair overlap
    (a block's tenon is a feature, not a solid, so the block's box may reach into the
    plate), but a path on which the overlap grows goes through the partner. A pair that
    starts apart is :func:`first_meetings`' case.
    """
    direction = np.asarray(d, dtype=np.float64)
    start = float(penetrations([mover], [obstacle], tol)[0])
    if start <= tol.linear:
        return float(first_meetings([mover], [obstacle], d, length, tol)[0])
    if not length > 0.0 or _along_axes(mover, obstacle, direction, 0.0, length, tol) == math.inf:
        return math.inf
    # Where the bounding spheres overlap; beyond, the pair is apart.
    delta = np.asarray(obstacle.body2world)[:3, 3] - np.asarray(mover.body2world)[:3, 3]
    along = float(delta @ direction)
    reach2 = (mover.bounding_radius + obstacle.bounding_radius) ** 2 - (float(delta @ delta) - along ** 2)
    if reach2 <= 0.0:
        return math.inf
    hi = min(length, along + math.sqrt(reach2))
    if hi <= 0.0:
        return math.inf
    count = max(2, math.ceil(hi / sweep_step(mover)) + 1)
    if count > MOST_SAMPLES:
        return 0.0
    return _first_deeper(mover, obstacle, direction, np.linspace(0.0, hi, count)[1:], start + tol.linear, tol)


def sweep_step(solid: Solid) -> float:
    """The longest step between sampled poses: half the smallest half-extent (a cylinder's radius counts)."""
    half = [h for h in solid.half_extents.tolist() if h > 0.0] + ([solid.round_radius] if solid.round_radius else [])
    return min(half) / 2.0


def _sampled(mover: Solid, obstacle: Solid, d: np.ndarray, lo: float, hi: float, tol: Tolerance) -> float:
    """The first sampled ``t`` in [lo, hi] where the pair interpenetrates; inf if none.

    Tested :data:`_CHUNK` poses at a time, stopping at the first meeting; a path needing more than
    :data:`MOST_SAMPLES` poses meets at ``lo``: the drivers would refuse to sweep it."""
    count = max(2, math.ceil((hi - lo) / sweep_step(mover)) + 1)
    if count > MOST_SAMPLES:
        return lo
    return _first_deeper(mover, obstacle, d, np.linspace(lo, hi, count), tol.linear, tol)


def _first_deeper(mover: Solid, obstacle: Solid, d: np.ndarray, ts: np.ndarray, depth: float,
                  tol: Tolerance) -> float:
    """The first of ``ts`` at which the mover, moved by ``t d``, interpenetrates the obstacle deeper than ``depth``;
    inf if none. :data:`_CHUNK` poses at a time, stopping at the first."""
    origin = np.asarray(mover.body2world, dtype=np.float64)
    for first in range(0, len(ts), _CHUNK):
        chunk = ts[first:first + _CHUNK]
        poses = []
        for t in chunk.tolist():
            pose = origin.copy()
            pose[:3, 3] += t * d
            poses.append(replace(mover, body2world=pose))
        deeper = np.flatnonzero(penetrations(poses, [obstacle] * len(poses), tol) > depth)
        if len(deeper):
            return float(chunk[deeper[0]])
    return math.inf
