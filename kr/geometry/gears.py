"""Where a gear or a belt couples two turns: the mesh line it puts on both bodies.

A ``gear`` (or a ``belt``) between bodies ``a`` and ``b`` says: when ``a`` turns by ``t``
about its axis, ``b`` turns by ``k t`` about its own (``k``, the *factor*: ``-ratio`` for
a gear, whose teeth turn ``b`` the other way, ``+ratio`` for a belt). The senses are
compared with both axes pointing the same way when they are parallel, and both pointing
to the point where they meet when they meet (bevel gears). Axes that neither meet nor
are parallel (a worm drive) are not a mesh kr knows.

Kinematically a mesh is one condition on the two bodies' motion relative to each other:
the point where the pitch surfaces roll on each other, the *pitch point* ``P``, has the
same velocity on both bodies across the line of centres (along ``n``, normal to the
plane of the two axes). That is a point contact's constraint, TPRP ``n`` at ``P``, on
each body relative to the other; ``P`` sits where the turns' velocities agree:

- parallel axes ``d`` apart (``d`` from ``a``'s axis to ``b``'s, square to them):
  ``P = A + s d``, ``s = k / (k - 1)``: between the axes for a gear (``0 < s < 1``),
  outside them for a belt; ``k = 1`` (a 1:1 belt) puts ``P`` at infinity, a pure
  moment, which no code names (refused, with ratios so near 1 that ``|s|`` passes
  :data:`FARTHEST`);
- axes meeting at ``O`` with unit directions ``ua``, ``ub`` (towards ``O``):
  ``P = O + l (ua - k ub)``, ``l`` putting ``P`` level with ``a``'s point along ``a``'s axis.

The distance between parallel axes (the angle between meeting ones) is the mesh's
*spacing*: the mesh holds while it stays as it was made (:func:`spacing_misses`).
"""

from __future__ import annotations

import math
from typing import NamedTuple

from kr.geometry.features import PlacedFeature
from kr.geometry.formatting import number_text
from kr.geometry.tolerance import Tolerance
from kr.geometry.vec3 import Vec3, cross, dot, neg, norm, sub

__all__ = ["Mesh", "MeshError", "mesh_of", "mesh_between", "spacing_misses", "factor_of", "COUPLINGS",
           "AXIS_FEATURES", "FARTHEST"]

#: The relation kinds that couple two turns, and the sense each gives ``b`` (-1: the other way).
COUPLINGS = {"gear": -1.0, "belt": 1.0}
#: How far out a parallel mesh's pitch point may be, in spacings (``s``): a ratio within about
#: 1 / FARTHEST of 1 the same way puts it so far that the twists it is decided in lose their
#: turn (a belt of 0.999999 moved one pulley alone); nearer 1, no code names the coupling.
FARTHEST = 1000.0
#: The features whose axis a gear or belt turns about: a cylinder's side, a shaft, a hole.
AXIS_FEATURES = ("side", "shaft", "hole")


class MeshError(ValueError):
    """Two axes no gear or belt can couple: skew, the same line, a 1:1 parallel belt, meeting at a body's centre."""


class Mesh(NamedTuple):
    """The constraint a mesh puts on both bodies (TPRP ``normal`` at ``point``), its axes and its spacing.

    ``axes`` are ``(point, unit direction)`` of ``a`` and ``b``, oriented as the senses
    are compared; ``parallel`` says which spacing ``spacing`` is (a distance, or an
    angle in radians); ``factor`` how far ``b`` turns about its axis for one turn of ``a``.
    """

    point: Vec3
    normal: Vec3
    axes: tuple[tuple[Vec3, Vec3], tuple[Vec3, Vec3]]
    parallel: bool
    spacing: float
    factor: float


def factor_of(kind: str, ratio: float) -> float:
    """How far ``b`` turns for one turn of ``a``: ``-ratio`` for a gear, ``ratio`` for a belt."""
    return COUPLINGS[kind] * ratio


def _add(p: Vec3, q: Vec3, s: float = 1.0) -> Vec3:
    return (p[0] + s * q[0], p[1] + s * q[1], p[2] + s * q[2])


def _unit(p: Vec3) -> Vec3:
    return _scaled(p, 1.0 / norm(p))


def _scaled(p: Vec3, s: float) -> Vec3:
    return (p[0] * s, p[1] * s, p[2] * s)


def mesh_of(a: tuple[Vec3, Vec3], b: tuple[Vec3, Vec3], factor: float, tol: Tolerance) -> Mesh:
    """The mesh of two axes ``(point, direction)`` in the world, ``b`` turning ``factor`` times ``a``.

    Raises
    ------
    MeshError
        For axes that are skew or the same line, a parallel pair with ``factor`` 1 (a 1:1
        belt: a pure moment), or meeting axes that meet at ``a``'s or ``b``'s point.
    """
    (pa, ua), (pb, ub) = (a[0], _unit(a[1])), (b[0], _unit(b[1]))
    across = cross(ua, ub)
    if norm(across) <= tol.angular:
        ub = ub if dot(ua, ub) > 0.0 else neg(ub)
        offset = sub(pb, pa)
        d = sub(offset, _scaled(ua, dot(offset, ua)))
        distance = norm(d)
        if distance <= tol.linear:
            raise MeshError("the two axes are the same line: a gear or belt couples turns about axes apart")
        s = factor / (factor - 1.0) if factor != 1.0 else math.inf
        if not abs(s) <= FARTHEST:
            raise MeshError(f"a coupling of turns the same way about parallel axes at a ratio of 1 (or within "
                            f"{number_text(1.0 / FARTHEST)} of it) puts its pitch point at infinity (a pure moment), "
                            "which no constraint code names (not yet supported)")
        point = _add(pa, d, s)
        return Mesh(point, _unit(cross(ua, d)), ((pa, ua), (pb, ub)), True, distance, factor)
    # Not parallel: they must meet. The nearest points of the two lines.
    n = _unit(across)
    w = sub(pa, pb)
    gap = abs(dot(w, n))
    if gap > tol.linear:
        raise MeshError(f"the two axes neither meet nor are parallel (they pass {number_text(gap, tol.linear)} apart): "
                        "a worm drive is not a mesh kr knows")
    c = dot(ua, ub)
    denominator = dot(across, across)  # 1 - c^2, without its cancellation for axes nearly parallel
    ta = (c * dot(w, ub) - dot(w, ua)) / denominator
    meet = _add(pa, ua, ta)
    towards = []
    for name, p, u in (("a", pa, ua), ("b", pb, ub)):
        to_meet = sub(meet, p)
        if norm(to_meet) <= tol.linear:
            raise MeshError(f"the axes meet at {name}'s own point, so which way {name}'s axis points to "
                            "where they meet is not defined")
        towards.append(u if dot(to_meet, u) > 0.0 else neg(u))
    ua, ub = towards
    # Any point of the line O + l (ua - k ub) gives the same turns about O; the one level
    # with a's point (l (1 - k c) = -|O - A| along ua) is where a's teeth are.
    along = dot(ua, sub(pa, meet))
    level = 1.0 - factor * dot(ua, ub)
    lam = along / level if abs(level) > tol.angular else along
    point = _add(meet, _add(ua, ub, -factor), lam)
    angle = math.acos(max(-1.0, min(1.0, dot(ua, ub))))
    return Mesh(point, n, ((pa, ua), (pb, ub)), False, angle, factor)


def _line(f: PlacedFeature) -> tuple[Vec3, Vec3]:
    o, u = f.origin, f.axis
    return (float(o[0]), float(o[1]), float(o[2])), (float(u[0]), float(u[1]), float(u[2]))


def mesh_between(a: PlacedFeature, b: PlacedFeature, kind: str, ratio: float, tol: Tolerance) -> Mesh:
    """The mesh a ``kind`` (gear, belt) of ``ratio`` makes between two placed axis features.

    Raises :class:`MeshError` as :func:`mesh_of` does.
    """
    return mesh_of(_line(a), _line(b), factor_of(kind, ratio), tol)


def spacing_misses(now: Mesh | str, made: float, parallel: bool, tol: Tolerance) -> list[str]:
    """How a mesh made at spacing ``made`` (``parallel`` or meeting axes) misses now ([] when it holds).

    ``now`` is the mesh of the axes as placed now, or why they make none (a
    :class:`MeshError`'s text).
    """
    if isinstance(now, str):
        return [now]
    if now.parallel != parallel:
        return ["the axes are no longer parallel" if parallel else "the axes are now parallel"]
    if parallel and abs(now.spacing - made) > tol.linear:
        return [f"the axes are {number_text(now.spacing, tol.linear)} apart, "
                f"not {number_text(made, tol.linear)} as meshed"]
    if not parallel and abs(now.spacing - made) > tol.angular:
        return [f"the axes meet at {number_text(math.degrees(now.spacing), 1e-6)} deg, "
                f"not {number_text(math.degrees(made), 1e-6)} as meshed"]
    return []
