"""Holes cut out of solids: does a body lie inside a hole where the holed body is?

A *hole* (:class:`Hole`) is a hole feature of a block or cylinder, in its body's frame:
its mouth at the origin of ``hole2body``, its z axis pointing out of the hole, a
circular profile of ``radius`` or a rectangular one ``rect`` = (w, h), w along its x
axis (a keyway). A blind hole is cut from its bottom (``depth`` in from the mouth) out
along its axis through the mouth; a through hole all the way through the body. Its
*region* is that (half-)infinite cylinder or prism: a holed solid is the solid minus
the regions of its holes.

- :class:`Hole`, :func:`holes_of` -- the holes of a loader object, from its features.
- :func:`section_within` -- does a solid's section across a hole's axis lie within its
  profile (and, moved along the axis, stay above a blind hole's bottom)? Then the solid lies
  in the hole's region wherever it is along the way: a cheap, exact sufficient test, first.
- :func:`inside_hole` -- does a block, cylinder or sphere, where it lies within the holed
  body's *slab* (the body's extent along the hole's axis), lie within the hole's region
  (to ``tol.linear``)? Then it does not touch the holed body's material.

Exactness: the test takes the maximum, over the part of the other solid in the slab, of
how far it leaves the profile (a convex function, so its maximum over that convex part
is at an extreme point): for a block, its corners in the slab and its edges' crossings
of the slab's two planes; for a cylinder, its rims and the curves where the slab's
planes cut its side, each ``p + q cos t + s sin t`` on an arc, maximised exactly at the
arc's ends and the stationary points (a quartic in ``tan(t/2)`` for a circle, an
``atan2`` for a rectangle's sides); for a sphere, its widest section within the slab, at
the height nearest its centre, at its points farthest out (towards and away from the
axis, and along the profile's sides). The slab holds the holed body, so "inside" is
never wrong. It is also necessary (a body not inside does reach the material, beyond
``tol.linear``) when the holed body is a prism along the hole's axis -- a hole along a
block's face normal or a cylinder's axis -- and the hole's region within the slab lies
within the body's sides (not cut open at its edge): a body in the slab that meets the
hole and leaves it crosses material. A hole across a cylinder's round side (a keyseat)
is judged conservatively near its mouth: a body leaving the hole's prism where the
round side has already curved away is reported as reaching the material.
Overlapping holes are tested one at a time: a body inside their union but inside
neither is reported as reaching the material.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np

from kr.geometry.tolerance import DEFAULT, SOLVER_ROUNDING, Tolerance

__all__ = ["Hole", "holes_of", "inside_hole", "section_within"]

# Angles sampled along each arc besides its exact candidates (cheap insurance only).
_ARC_SAMPLES = list(np.linspace(0.0, 2.0 * np.pi, 16, endpoint=False))


@dataclass(frozen=True, eq=False)
class Hole:
    """A hole of ``radius`` or ``rect`` = (w, h), mouth and axis ``hole2body``; ``depth`` None: through."""

    hole2body: np.ndarray
    radius: float | None = None
    rect: tuple[float, float] | None = None
    depth: float | None = None

    def __post_init__(self) -> None:
        pose = np.array(self.hole2body, dtype=np.float64)
        pose.setflags(write=False)
        object.__setattr__(self, "hole2body", pose)

    def excess(self, points: np.ndarray) -> np.ndarray:
        """How far each point (K, 3; hole frame) lies outside the profile, sideways (<= 0: inside)."""
        if self.rect is not None:
            w, h = self.rect
            return np.maximum(np.abs(points[:, 0]) - w / 2.0, np.abs(points[:, 1]) - h / 2.0)
        return np.hypot(points[:, 0], points[:, 1]) - float(self.radius or 0.0)


def holes_of(features: Iterable[Any]) -> tuple[Hole, ...]:
    """The holes among an object's features (:class:`kr.geometry.features.Feature`)."""
    out = []
    for f in features:
        if f.kind != "hole":
            continue
        depth = None if f.through or f.depth is None else float(f.depth)
        rect = None if f.rect is None else (float(f.rect[0]), float(f.rect[1]))
        out.append(Hole(f.feature2body, radius=None if f.radius is None else float(f.radius), rect=rect,
                        depth=depth))
    return tuple(out)


def _slack(lo: float, hi: float) -> float:
    """How far outside [lo, hi] a point may be taken as in it: rounding (a point there is harmless)."""
    return 1e-9 * (1.0 + abs(lo) + abs(hi))


def _block_points(centre: np.ndarray, R: np.ndarray, half: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """The extreme points of a block (hole frame) cut to the slab lo <= z <= hi (K, 3)."""
    signs = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)], dtype=np.float64)
    corners = centre + (signs * half) @ R.T
    slack = _slack(lo, hi)
    keep = [corners[(corners[:, 2] >= lo - slack) & (corners[:, 2] <= hi + slack)]]
    edges = [(a, b) for a in range(8) for b in range(a + 1, 8) if np.count_nonzero(signs[a] != signs[b]) == 1]
    for a, b in edges:
        za, zb = corners[a, 2], corners[b, 2]
        if za == zb:
            continue
        for z in (lo, hi):
            t = (z - za) / (zb - za)
            if 0.0 <= t <= 1.0:
                keep.append((corners[a] + t * (corners[b] - corners[a]))[None, :])
    return np.concatenate(keep, axis=0)


def _round_across(q: np.ndarray, s: np.ndarray) -> bool:
    """Is ``q cos t + s sin t`` a circle in a plane across the hole's axis (q, s at right angles, equal)?"""
    size = float(q @ q)
    slack = SOLVER_ROUNDING * size
    return abs(q[2]) ** 2 <= slack and abs(s[2]) ** 2 <= slack and abs(float(q @ s)) <= slack \
        and abs(float(s @ s) - size) <= slack


def _arc_candidates(p: np.ndarray, q: np.ndarray, s: np.ndarray, circle: bool) -> list[float]:
    """Angles t at which a profile's excess along ``p + q cos t + s sin t`` may be largest."""
    out = []
    if circle and _round_across(q, s):  # a circle across the axis: farthest in the direction of its centre
        return [float(np.arctan2(p[:2] @ s[:2], p[:2] @ q[:2]))]
    if circle:
        a, b = float(p[:2] @ s[:2]), -float(p[:2] @ q[:2])
        c, d = (float(s[:2] @ s[:2]) - float(q[:2] @ q[:2])) / 2.0, float(q[:2] @ s[:2])
        coeffs = [d - a, 2.0 * b - 4.0 * c, -6.0 * d, 2.0 * b + 4.0 * c, a + d]
        if any(abs(x) > 0.0 for x in coeffs):
            for root in np.roots(coeffs):
                if abs(root.imag) <= 1e-3 * (1.0 + abs(root.real)):
                    out.append(2.0 * float(np.arctan(root.real)))
        out.append(np.pi)
    else:
        for k in range(2):
            base = float(np.arctan2(s[k], q[k]))
            out += [base, base + np.pi]
    return out


def _arc_points(p: np.ndarray, q: np.ndarray, s: np.ndarray, guard: tuple[float, float, float],
                bounds: tuple[float, float], circle: bool) -> np.ndarray:
    """Points of the arc ``p + q cos t + s sin t`` where ``guard`` (a + b cos t + c sin t) is within ``bounds``."""
    a, b, c = guard
    slack = _slack(*bounds)
    lo, hi = bounds[0] - slack, bounds[1] + slack
    amp = float(np.hypot(b, c))
    if amp <= SOLVER_ROUNDING * (1.0 + abs(a)):
        if not lo <= a <= hi:
            return np.zeros((0, 3))
        ts = _arc_candidates(p, q, s, circle)
    else:
        phase = float(np.arctan2(c, b))
        ts = _arc_candidates(p, q, s, circle)
        for level in (lo, hi):
            x = (level - a) / amp
            if -1.0 <= x <= 1.0:
                ts += [phase + float(np.arccos(x)), phase - float(np.arccos(x))]
    ts += _ARC_SAMPLES
    t = np.array(ts)
    g = a + b * np.cos(t) + c * np.sin(t)
    slack = SOLVER_ROUNDING * (1.0 + abs(a) + amp) * 16.0
    t = t[(g >= lo - slack) & (g <= hi + slack)]  # also the rounding of the boundary angles
    return p + np.cos(t)[:, None] * q + np.sin(t)[:, None] * s


def _cylinder_points(centre: np.ndarray, R: np.ndarray, half_length: float, radius: float, lo: float, hi: float,
                     circle: bool) -> np.ndarray:
    """The points of a cylinder (hole frame) cut to the slab where a profile's excess may be largest."""
    e1, e2, w = R[:, 0], R[:, 1], R[:, 2]
    parts = []
    for sign in (-1.0, 1.0):  # the rims, where they are in the slab
        cap = centre + sign * half_length * w
        q, s = radius * e1, radius * e2
        parts.append(_arc_points(cap, q, s, (cap[2], q[2], s[2]), (lo, hi), circle))
    if abs(w[2]) > 1e-9:  # the slab's planes cut the side (else in lines ending on the rims)
        for z in (lo, hi):
            t0 = (z - centre[2]) / w[2]
            p = centre + t0 * w
            q = radius * (e1 - e1[2] / w[2] * w)
            s = radius * (e2 - e2[2] / w[2] * w)
            guard = (t0, -radius * e1[2] / w[2], -radius * e2[2] / w[2])
            parts.append(_arc_points(p, q, s, guard, (-half_length, half_length), circle))
    return np.concatenate(parts, axis=0)


def _sphere_points(centre: np.ndarray, radius: float, lo: float, hi: float) -> np.ndarray:
    """The points of a sphere (hole frame) cut to the slab where a profile's excess is largest.

    Its widest section in the slab is at the height nearest its centre; there the points
    farthest out of any profile are along the line from the axis and the profile's sides.
    """
    z = min(max(float(centre[2]), lo), hi)
    section = float(np.sqrt(max(radius * radius - (z - float(centre[2])) ** 2, 0.0)))
    middle = np.array([centre[0], centre[1], z])
    sideways = np.hypot(centre[0], centre[1])
    outward = np.array([centre[0], centre[1], 0.0]) / sideways if sideways > 0.0 else np.array([1.0, 0.0, 0.0])
    ways = np.array([outward, [1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0]])
    return np.asarray(middle + section * ways, dtype=np.float64)


def inside_hole(hole2world: np.ndarray, hole: Hole, slab: tuple[float, float], centre: np.ndarray,
                R: np.ndarray, half: np.ndarray, round_radius: float, tol: Tolerance = DEFAULT, *,
                ball: float = 0.0) -> bool:
    """Does a solid lie within ``hole``'s region wherever it is within ``slab`` (z range, hole frame)?

    The solid is a block (``round_radius`` 0, half-extents ``half``), a cylinder
    (radius ``round_radius``, half-length ``half[2]``) or a sphere (radius ``ball``),
    centred at ``centre`` with rotation ``R``, in world coordinates.
    """
    Rh, oh = hole2world[:3, :3], hole2world[:3, 3]
    c = Rh.T @ (np.asarray(centre) - oh)
    Rl = Rh.T @ np.asarray(R)
    d = np.abs(Rl[2, :])  # the solid's axes' components along the hole's axis
    reach = float(d @ half) + round_radius * float(np.sqrt(max(0.0, 1.0 - min(1.0, d[2]) ** 2))) + ball
    lo, hi = slab
    lo, hi = max(lo, c[2] - reach), min(hi, c[2] + reach)
    if lo > hi:
        return True  # not in the slab at all
    if hole.depth is not None and lo < -hole.depth - tol.linear:
        return False  # past a blind hole's bottom
    circle = hole.rect is None
    if ball > 0.0:
        points = _sphere_points(c, ball, lo, hi)
    elif round_radius > 0.0:
        points = _cylinder_points(c, Rl, float(half[2]), round_radius, lo, hi, circle)
    else:
        points = _block_points(c, Rl, np.asarray(half), lo, hi)
    if not len(points):
        return True
    return bool(hole.excess(points).max() <= tol.linear)


_CORNERS = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)], dtype=np.float64)


def section_within(hole2world: np.ndarray, hole: Hole, centre: np.ndarray, R: np.ndarray, half: np.ndarray,
                   round_radius: float, tol: Tolerance = DEFAULT, *, ball: float = 0.0,
                   travel: tuple[float, float] = (0.0, 0.0)) -> bool:
    """Does the solid, moved along the hole's axis by any ``s`` in ``travel`` (hole frame, out positive), lie in
    ``hole``'s region? True when its section across the axis is within the profile (to ``tol.linear``) and it
    stays above a blind hole's bottom; False also where the section is not one shape along the axis (a
    cylinder not along it), which :func:`inside_hole` then settles.

    The solid is given as to :func:`inside_hole` (world coordinates).
    """
    Rh, oh = hole2world[:3, :3], hole2world[:3, 3]
    c = Rh.T @ (np.asarray(centre, dtype=np.float64) - oh)
    Rl = Rh.T @ np.asarray(R, dtype=np.float64)
    if round_radius > 0.0 or ball > 0.0:
        if round_radius > 0.0 and abs(abs(float(Rl[2, 2])) - 1.0) > 1.0e-12:
            return False
        r = round_radius + ball
        if hole.rect is not None:
            excess = max(abs(float(c[0])) + r - hole.rect[0] / 2.0, abs(float(c[1])) + r - hole.rect[1] / 2.0)
        else:
            excess = float(np.hypot(c[0], c[1])) + r - float(hole.radius or 0.0)
    else:
        excess = float(hole.excess(c + (_CORNERS * np.asarray(half)) @ Rl.T).max())
    if excess > tol.linear:
        return False
    if hole.depth is None:
        return True
    reach = float(np.abs(Rl[2, :]) @ np.asarray(half)) + ball
    return float(c[2]) - reach + min(travel) >= -hole.depth - tol.linear
