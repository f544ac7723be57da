"""The straight ways a unit (or a set of units) may leave, from the relations it keeps with what stays.

Glossary: a *way* is a unit direction ``d`` of translation. An against with face
normal ``n`` (the staying body's face) admits ``d . n >= 0``: lifting off (``> 0``) or
sliding along the face (``= 0``). A fit admits only its axis: drawn out, or, when its
hole opens at both ends, pushed on through; a thread only its way out (unscrewed).
Several relations admit the ways every one admits.

- :class:`Way` -- a direction, whether it lifts off every against (a *lift*; else it
  slides along some face), and whether it unscrews a thread.
- :func:`ways_out` -- the admitted ways, in the planner's order of preference.
- :func:`direction_text` -- a direction as ``-z`` for a world axis, else its components.

Which directions are tried: those admitted among each against's normal, the normals'
sum, the crossings of two normals (sliding between two faces), the world axes, and each
face's own x and y axes both ways (a slide between faces turned off the world's axes);
for a fit or thread, its axis alone; for a piece with no relation, the world axes and
its own. The set is finite, so a way
out that only a direction outside it admits is missed: a unit held by againsts alone
has one of these whenever it has any, except in wedge-shaped pockets of three or more
tilted faces (a known limit, docs/plan.md).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterable, Sequence
from typing import NamedTuple

from kr.geometry import vec3
from kr.geometry.formatting import number_text
from kr.geometry.tolerance import Tolerance
from kr.plan.scene import AGAINST, THREAD, Contact

__all__ = ["Way", "ways_out", "way_key", "direction_text"]

_AXES = ((0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (-1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, -1.0))


class Way(NamedTuple):
    """A direction of leaving; ``lifts``: it breaks every against at once; ``unscrews``: it follows a thread."""

    d: tuple[float, float, float]
    lifts: bool
    unscrews: bool = False

    @property
    def upwards(self) -> bool:
        """Straight up (+z, to 6 digits): a lift, or a slide along upright faces; a product is built top down."""
        return way_key(self.d) == (0.0, 0.0, 1.0)


def direction_text(d: Sequence[float]) -> str:
    """``+x`` ... ``-z`` for a world axis (to 6 digits), else ``(x, y, z)``."""
    key = way_key(d)
    for axis, name in zip(_AXES, ("+z", "+x", "+y", "-x", "-y", "-z"), strict=True):
        if key == axis:
            return name
    return "(" + ", ".join(number_text(x, 1.0e-6) for x in d) + ")"


def way_key(d: Sequence[float]) -> tuple[float, float, float]:
    """A direction rounded for use as a key (equal directions, equal keys)."""
    return (round(d[0], 6) + 0.0, round(d[1], 6) + 0.0, round(d[2], 6) + 0.0)


def _unit(v: Sequence[float]) -> tuple[float, float, float] | None:
    n = vec3.norm(v)
    if n < 1.0e-9:
        return None
    return (v[0] / n, v[1] / n, v[2] / n)


def _admitted(d: Sequence[float], contacts: Iterable[Contact], tol: Tolerance) -> bool:
    for c in contacts:
        along = vec3.dot(d, c.normal)
        if c.kind == AGAINST:
            if along < -tol.angular:
                return False
        elif c.kind == THREAD:
            if along < 1.0 - tol.angular:
                return False
        elif abs(along) < 1.0 - tol.angular:
            return False
    return True


def ways_out(contacts: Sequence[Contact], tol: Tolerance, previous: Sequence[float] | None = None,
             own_axes: Sequence[Sequence[float]] = ()) -> list[Way]:
    """The ways ``contacts`` admit, best first: the previous way, straight up (+z, a lift or a slide along
    upright faces: products are built top down), lifts before slides, upwards first.

    No contacts: any way; the world axes are offered, then ``own_axes`` both ways (the piece's
    own edges: a part turned in a slot, held by no relation, leaves along them).
    """
    axial = [c for c in contacts if c.kind != AGAINST]
    faces = [c for c in contacts if c.kind == AGAINST]
    candidates: list[tuple[float, float, float]] = []
    if axial:
        first = axial[0].normal
        candidates.append(first)
        if all(c.kind != THREAD and c.through for c in axial):
            candidates.append((-first[0], -first[1], -first[2]))  # pushed on through
    else:
        normals = [c.normal for c in faces]
        candidates += normals
        total = _unit([sum(n[i] for n in normals) for i in range(3)]) if normals else None
        if total is not None:
            candidates.append(total)
        for a, b in itertools.combinations(dict.fromkeys(normals), 2):
            crossing = _unit(vec3.cross(a, b))
            if crossing is not None:
                candidates += [crossing, (-crossing[0], -crossing[1], -crossing[2])]
        candidates += list(_AXES)
        if not faces:
            for e in own_axes:
                candidates += [(e[0], e[1], e[2]), (-e[0], -e[1], -e[2])]
        # Along each face's own edges: the slides between faces turned off the world's axes.
        for c in faces:
            for e in c.slides:
                candidates += [e, (-e[0], -e[1], -e[2])]
    seen: set[tuple[float, float, float]] = set()
    ways: list[Way] = []
    for d in candidates:
        key = way_key(d)
        if key in seen or not _admitted(d, contacts, tol):
            continue
        seen.add(key)
        lifts = all(vec3.dot(d, c.normal) > math.sin(tol.angular) for c in faces)
        unscrews = any(c.kind == THREAD for c in axial)
        ways.append(Way(d, lifts, unscrews))

    def rank(item: tuple[int, Way]) -> tuple[bool, bool, bool, float, int]:
        i, way = item
        same = previous is not None and vec3.dot(way.d, previous) > 1.0 - tol.angular
        return (not same, not way.upwards, not way.lifts, -way.d[2], i)

    return [way for _, way in sorted(enumerate(ways), key=rank)]
