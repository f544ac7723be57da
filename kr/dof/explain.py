"""Why bodies can do what they can: the relations that add nothing, and who takes each freedom away.

Computed with the exact reference (:mod:`kr.dof.twists`), whatever rule set answered,
on world constraints grouped by their ``source`` (a relation). Glossary as in
:mod:`kr.dof.twists`: a *twist* ``(w, v)``, ``about`` the reference point, *local*
twists taken at ``about`` with ``v`` in units of ``tol.linear / tol.angular``.

- :func:`explain_constraints` -- a :class:`FreedomReport`: the redundant relations
  (:class:`Redundancy`) and a basis of the freedoms lacked (:class:`LostFreedom`).
- :func:`reference_point` -- where freedoms are named: on the exact answer's axis if it
  has one (:func:`~kr.dof.twists.exact_simplify`), else at the point given (the bodies'
  centroid).
- :func:`freedom_name` -- a twist in words: ``translation along z``, ``rotation about x
  through (0, 0, 10)``, else ``twist (wx, wy, wz, vx, vy, vz)``.

What "unchanged" means: two sets of constraints leave the same motion when their
allowed twist spaces, each decided as :func:`~kr.dof.twists.intersect` decides (rank
cuts at ``tol.angular``, twists taken at ``about``), have the same dimension and every
unit local twist of either is within ``tol.angular`` of the other's span. A freedom is
*forbidden* by a relation when its unit local twist lies farther than ``tol.angular``
from the relation's own allowed space.

How the answer is chosen, so that it is deterministic:

- Redundant: the relations are tried in reverse file order, each dropped when the ones
  still kept leave the motion unchanged without it; what is dropped can be removed all
  together. Each names what it is redundant ``given``: an inclusion-minimal set of the
  kept relations (and of the held constraints, such as a declaration ``stationary``)
  whose motion already lies within the relation's own, found by adding the kept ones in
  file order until it does, then dropping any that is not needed, last first.
- Lacked: the six unit twists, translations along x, y, z then rotations about x, y, z
  through ``about``, projected onto the orthogonal complement of the allowed space (in
  local twists) and made orthonormal in that order (Gram-Schmidt), each kept when more
  than ``tol.angular`` of it is left; each is named with every relation (redundant ones
  too) that forbids it.

Only at the tolerance's edge (constraints that differ by about the tolerance) can a
freedom be lacked that no relation alone forbids by more than ``tol.angular``; then the
relations that forbid it most are named, so that no freedom is left without.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from kr.dof.constraints import AXIS_CODES, Constraint, Vec3
from kr.dof.twists import FREE_BASIS, intersect, local_twists, twist_basis
from kr.geometry.formatting import rounded, vector_text
from kr.geometry.tolerance import DEFAULT, Tolerance, is_parallel

__all__ = ["Redundancy", "LostFreedom", "FreedomReport", "explain_constraints", "reference_point", "freedom_name",
           "Twist"]

#: A twist ``(wx, wy, wz, vx, vy, vz)``, ``v`` the velocity of the body point at the world origin.
Twist = tuple[float, float, float, float, float, float]

_AXES = ("x", "y", "z")
#: The unit local twists in the order they are tried: translations along x, y, z, then rotations.
_TRIED = (3, 4, 5, 0, 1, 2)


@dataclass(frozen=True)
class Redundancy:
    """A relation whose removal leaves the motion unchanged, and the sources it adds nothing to."""

    source: str
    given: tuple[str, ...]


@dataclass(frozen=True)
class LostFreedom:
    """One freedom of the basis lacked: its words, its twist, the sources that forbid it (file order)."""

    name: str
    twist: Twist
    sources: tuple[str, ...]


@dataclass(frozen=True)
class FreedomReport:
    """The exact reference's explanation of one set's motion.

    ``about`` the reference point; ``dof`` how many freedoms are left; ``redundant`` in
    file order; ``lacks`` ``6 - dof`` freedoms, in the order they were found.
    """

    about: Vec3
    dof: int
    redundant: tuple[Redundancy, ...]
    lacks: tuple[LostFreedom, ...]


class _Frame:
    """Twists compared at one reference point: constraints moved so that it is the origin."""

    def __init__(self, about: np.ndarray, tol: Tolerance) -> None:
        self.about = about
        self.tol = tol
        self.length = tol.linear / tol.angular
        self._local: dict[int, tuple[np.ndarray, np.ndarray]] = {}  # by id, the array kept alive beside

    def shifted(self, c: Constraint) -> Constraint:
        if c.code not in AXIS_CODES or c.point is None:
            return c
        x, y, z = (float(p - a) for p, a in zip(c.point, self.about, strict=True))
        return Constraint(c.code, c.cv, (x, y, z), c.pitch, c.source)

    def basis(self, constraints: Sequence[Constraint]) -> np.ndarray:
        """What every one of ``constraints`` allows, as rows of twists at the reference point."""
        return self.meet([twist_basis(self.shifted(c)) for c in constraints])

    def meet(self, bases: Sequence[np.ndarray]) -> np.ndarray:
        """What every basis allows; FREE adds nothing and no motion leaves none, so neither is intersected."""
        bounding = [b for b in bases if b.shape[0] < 6]
        if not bounding:
            return FREE_BASIS
        if len(bounding) == 1 or any(b.shape[0] == 0 for b in bounding):
            return min(bounding, key=len)
        return intersect(bounding, self.tol)

    def local(self, rows: np.ndarray) -> np.ndarray:
        kept = self._local.get(id(rows))
        if kept is None or kept[0] is not rows:
            kept = self._local[id(rows)] = (rows, local_twists(rows, np.zeros(3), self.length))
        return kept[1]

    def within(self, rows: np.ndarray, space: np.ndarray) -> bool:
        """Does every twist of ``rows`` lie within ``tol.angular`` of ``space``'s span?"""
        inner = self.local(rows)
        if inner.shape[0] == 0:
            return True
        outer = self.local(space)
        left = inner - (inner @ outer.T) @ outer if outer.shape[0] else inner
        return float(np.max(np.linalg.norm(left, axis=1))) <= self.tol.angular

    def same(self, a: np.ndarray, b: np.ndarray) -> bool:
        return a.shape[0] == b.shape[0] and self.within(a, b) and self.within(b, a)



def reference_point(exact: Constraint, centroid: ArrayLike) -> Vec3:
    """Where the freedoms are named: the point of the ``exact`` answer's axis nearest ``centroid``, else ``centroid``.

    On the axis a body keeps, the freedoms it lacks are plain translations and rotations
    about the axes through that point; elsewhere they would mix the two.

    Example
    -------
    >>> reference_point(Constraint("RL", (0, 0, 1), (100, 0, 0)), (90, 5, 32))
    (100.0, 0.0, 32.0)
    """
    c = np.asarray(centroid, dtype=np.float64).reshape(3)
    if exact.code in AXIS_CODES and exact.cv is not None and exact.point is not None:
        a, p = np.asarray(exact.cv), np.asarray(exact.point)
        c = p + float(np.dot(c - p, a)) * a
    return _vec3(c)


def explain_constraints(constraints: Sequence[Constraint], relations: Sequence[str], about: ArrayLike,
                        tol: Tolerance = DEFAULT) -> FreedomReport:
    """The redundant relations and the freedoms lacked, for world ``constraints`` of one set.

    Parameters
    ----------
    constraints
        World constraints, each with the ``source`` it comes from; every code but OTHER
        and UNRESOLVED.
    relations
        The sources that may be removed, in file order; a constraint whose source is not
        among them (a declaration ``stationary``) is held and never named redundant.
    about
        The reference point (see :func:`reference_point`).

    Raises
    ------
    ConstraintError
        For an OTHER or UNRESOLVED constraint (no subspace to reason with).
    """
    frame = _Frame(np.asarray(about, dtype=np.float64).reshape(3), tol)
    order = list(dict.fromkeys(relations))
    held_sources = list(dict.fromkeys(str(c.source) for c in constraints if c.source not in order))
    groups = {s: frame.basis([c for c in constraints if str(c.source) == s]) for s in [*held_sources, *order]}
    held = frame.meet([groups[s] for s in held_sources])
    prefix = [held]
    for source in order:
        prefix.append(frame.meet([prefix[-1], groups[source]]))
    allowed = prefix[-1]
    kept: list[str] = []
    dropped: set[str] = set()
    later = FREE_BASIS
    for i in range(len(order) - 1, -1, -1):
        if frame.same(frame.meet([prefix[i], later]), allowed):
            dropped.add(order[i])
        else:
            later = frame.meet([later, groups[order[i]]])
            kept.insert(0, order[i])
    redundant = tuple(Redundancy(s, _given(frame, groups, [*held_sources, *kept], groups[s]))
                      for s in order if s in dropped)
    lacks = tuple(_lost(frame, groups, [*held_sources, *order], allowed))
    return FreedomReport(_vec3(frame.about), int(allowed.shape[0]), redundant, lacks)


def _given(frame: _Frame, groups: dict[str, np.ndarray], candidates: list[str], own: np.ndarray) -> tuple[str, ...]:
    """An inclusion-minimal set of ``candidates`` whose motion lies within ``own``."""
    chosen: list[str] = []
    current = FREE_BASIS
    for source in candidates:
        if frame.within(current, own):
            break
        chosen.append(source)
        current = frame.meet([current, groups[source]])
    else:
        if not frame.within(current, own):  # only at the tolerance's edge: name every one
            return tuple(chosen)
    for source in reversed(list(chosen)):
        rest = [s for s in chosen if s != source]
        if frame.within(frame.meet([groups[s] for s in rest]), own):
            chosen = rest
    return tuple(chosen)


def _lost(frame: _Frame, groups: dict[str, np.ndarray], sources: list[str], allowed: np.ndarray) -> list[LostFreedom]:
    q = frame.local(allowed)
    complement = np.eye(6) - q.T @ q
    found: list[np.ndarray] = []
    for index in _TRIED:
        if len(found) == 6 - q.shape[0]:
            break
        u = complement[:, index].copy()
        for f in found:
            u -= float(f @ u) * f
        size = float(np.linalg.norm(u))
        if size > frame.tol.angular:
            found.append(u / size)
    own = {s: frame.local(groups[s]) for s in sources}
    out = []
    for u in found:
        outside = {s: float(np.linalg.norm(u - own[s].T @ (own[s] @ u))) for s in sources}
        blamed = tuple(s for s in sources if outside[s] > frame.tol.angular)
        if not blamed and outside:  # only at the tolerance's edge: the sources that forbid it most
            most = max(outside.values())
            blamed = tuple(s for s in sources if outside[s] == most)
        w, v = u[:3], u[3:] * frame.length
        name, twist = freedom_name(w, v, frame.about, frame.tol)
        out.append(LostFreedom(name, twist, blamed))
    return out


def freedom_name(w: ArrayLike, v: ArrayLike, about: ArrayLike, tol: Tolerance = DEFAULT) -> tuple[str, Twist]:
    """A twist in words, and as a world twist scaled to a unit direction, its sign made canonical.

    ``w`` the angular velocity, ``v`` the velocity of the body point at ``about``. No
    rotation (``|w|`` at most ``tol.angular`` of the twist's local size) is a translation
    along ``v``; a rotation with no travel along its axis (less than ``tol.linear`` a
    turn) is named by the point of its axis nearest ``about``; anything else is a twist.

    Example
    -------
    >>> freedom_name((0, 0, 2), (0, 0, 0), (1, 2, 3))[0]
    'rotation about z through (1, 2, 3)'
    """
    wv = np.asarray(w, dtype=np.float64).reshape(3)
    vv = np.asarray(v, dtype=np.float64).reshape(3)
    c = np.asarray(about, dtype=np.float64).reshape(3)
    length = tol.linear / tol.angular
    size = math.hypot(float(np.linalg.norm(wv)), float(np.linalg.norm(vv)) / length)
    if float(np.linalg.norm(wv)) <= tol.angular * size:
        d = _direction(vv, tol)
        return f"translation along {_axis_words(d, tol)}", _twist(np.zeros(3), d)
    rate = float(np.linalg.norm(wv))
    a = wv / rate
    moves = vv / rate  # the velocity at ``about`` per unit angular speed
    flip = _direction(a, tol) @ a  # +1 or -1: the turn the other way is the same freedom
    a, moves = a * flip, moves * flip
    travel = float(a @ moves)
    if abs(travel) * 2.0 * math.pi <= tol.linear:
        p = c + np.cross(a, moves)
        return (f"rotation about {_axis_words(a, tol)} through {vector_text(p, tol.linear)}",
                _twist(a, np.cross(p, a)))
    twist = _twist(a, moves - np.cross(a, c))
    return f"twist {vector_text(twist, tol.angular)}", twist


def _direction(d: np.ndarray, tol: Tolerance) -> np.ndarray:
    """``d`` made a unit vector whose first component beyond ``tol.angular`` is positive."""
    return np.asarray(Constraint("TL", (float(d[0]), float(d[1]), float(d[2]))).canonical(tol).cv)


def _axis_words(d: np.ndarray, tol: Tolerance) -> str:
    for name, axis in zip(_AXES, np.eye(3), strict=True):
        if is_parallel(d, axis, tol):
            return name
    return vector_text(d, tol.angular)


def _twist(w: np.ndarray, v: np.ndarray) -> Twist:
    x = [rounded(float(t)) for t in (*w, *v)]
    return (x[0], x[1], x[2], x[3], x[4], x[5])


def _vec3(x: np.ndarray) -> Vec3:
    return (rounded(float(x[0])), rounded(float(x[1])), rounded(float(x[2])))
