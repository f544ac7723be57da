"""Can a body make a finite motion alone, and which part of it can it make? (paper 8.2)

Glossary: ``M`` a world rigid motion, 4x4 (``new body2world = M @ old``); a *twist*
``xi = (w, v)`` as in :mod:`kr.dof.twists` (``w`` the angular velocity, ``v`` the velocity
of the body point at the world origin), here the logarithm of ``M``, so that
``M = exp(xi)``; ``S`` the twists a constraint allows (:func:`kr.dof.twists.twist_basis`);
``H`` the motions it allows, the rigid motions ``exp(S)``; ``part`` and ``rest`` the
share of a motion the body does alone and what is left for a cooperative group.

- :func:`twist_from_transform`, :func:`transform_from_twist` -- log and exp of rigid
  motions (the screw of :func:`kr.geometry.transforms.axis_angle_point_from_transform`).
- :func:`is_feasible` -- does ``M`` lie in ``H``?
- :func:`twist_residual` -- how far (angle, distance) ``M``'s twist lies outside ``S``.
- :func:`split_motion` -- ``(part, rest)`` with ``M = rest @ part``: the body first
  does ``part`` alone, then ``rest`` is left to others.
- :func:`is_path_feasible`, :func:`split_path` -- the same for a *path*: the motions
  ``exp(t xi)``, ``t`` from 0 to 1, of a twist whose angle may be any number of turns
  either way (a written ``rotate`` of -360 or 720 degrees), not just its end pose.

Why a finite motion is decided in twist space: each code's motions form a subgroup
``H`` of the rigid motions whose Lie algebra is ``S`` (TPR: the planar motions; TLR:
turning about a line and sliding along it; TL, RL, HEL: one-parameter groups; FREE and
FIX trivially), and every element of these groups is ``exp`` of a twist in ``S`` that is
the principal logarithm (rotation angle in [0, pi]) -- except for HEL, whose motions
with more than half a turn have the principal logarithm off ``S`` by whole turns about
the axis; for HEL the whole turns ``2 pi k`` about the constraint's axis are added back
before testing. So ``M`` is in ``H`` exactly when its logarithm is in ``S``.

Tolerance: the twist is compared at a reference point ``about`` (the constraint's axis
point, else the world origin, unless given), lengths measured in units of
``tol.linear / tol.angular`` as in :mod:`kr.dof.twists`; ``M`` is feasible when the twist's
part outside ``S`` is at most ``tol.angular`` there. That part approximates how far
the pose reached lies from the nearest pose ``H`` allows: a rotation of ``theta`` about
an axis tilted by ``e`` misses by ``theta * e`` (the true pose error is
``2 sin(theta/2) e``), one about an axis offset by ``d`` by ``theta * d``; so the test
is exact for exact motions and within a factor ``pi / 2`` of the pose error near the
tolerance.

The split (paper 8.2, translation and rotation handled separately): the screw of ``M``
turns about one axis in space; that rotation is done alone when it is feasible by
itself, i.e. its axis at its place is one ``H`` turns about (snapped exactly onto ``S``
when within tolerance). The translation is then the screw's slide along its own axis
(when the rotation is done) or the displacement of ``about`` (when it is not); its
component in the directions ``H`` may translate is done alone. ``part`` is that
translation after that rotation, an element of ``H``; ``rest = M @ inv(part)``, so
``rest @ part`` equals ``M`` to rounding. A feasible ``M`` is done whole
(``rest`` the identity); nothing ``H`` forbids is ever in ``part``.

Paths: a rotation is carried out as written, however many turns and whichever way, so
the drivers hand over the twist itself. ``S`` is a linear space, so a twist in it is
allowed whatever its size: a whole turn about an RL or TLR axis, or two turns along a
thread, is feasible as a path though its end pose is a pure translation (or none). A
path of at most half a turn that is not feasible whole is split as its end pose is; a
longer one is split only into its turn (snapped onto ``S``, every turn kept) and the
share of its slide along the axis that ``H`` allows; when the turn itself is not
allowed, nothing of it is done alone (a larger set must turn it).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from kr.dof.constraints import Constraint
from kr.dof.twists import local_twists, twist_basis
from kr.geometry.tolerance import DEFAULT, Tolerance
from kr.geometry.transforms import (
    axis_angle_point_from_transform,
    invert_transform,
    transform_from,
    transform_from_axis_angle_point,
)

__all__ = [
    "twist_from_transform",
    "transform_from_twist",
    "twist_residual",
    "is_feasible",
    "split_motion",
    "is_path_feasible",
    "split_path",
]

Allowed = Constraint | np.ndarray

def twist_from_transform(M: ArrayLike) -> np.ndarray:
    """The principal logarithm of a rigid motion as a twist (6,): rotation angle in [0, pi].

    Examples
    --------
    >>> from kr.geometry.transforms import transform_from_axis_angle_point
    >>> twist_from_transform(transform_from_axis_angle_point([0, 0, 1], np.pi / 2, [1, 0, 0])).round(12).tolist()
    [0.0, 0.0, 1.570796326795, 0.0, -1.570796326795, 0.0]
    """
    screw = axis_angle_point_from_transform(M)
    if screw.axis is None or screw.point is None:  # a screw has both or neither
        return np.r_[np.zeros(3), screw.translation]
    w = screw.angle * screw.axis
    return np.r_[w, np.cross(screw.point, w) + screw.translation]


def transform_from_twist(xi: ArrayLike) -> np.ndarray:
    """The rigid motion ``exp(xi)`` of a twist (6,): a screw about the twist's axis."""
    x = np.asarray(xi, dtype=np.float64).reshape(6)
    w, v = x[:3], x[3:]
    angle = float(np.linalg.norm(w))
    if angle == 0.0:
        return transform_from(np.eye(3), v)
    a = w / angle
    point = np.cross(a, v) / angle
    return transform_from_axis_angle_point(a, angle, point, float(np.dot(v, a)) * a)


def _basis(allowed: Allowed, tol: Tolerance) -> np.ndarray:
    if isinstance(allowed, Constraint):
        return twist_basis(allowed, tol)
    return np.asarray(allowed, dtype=np.float64).reshape(-1, 6)


def _reference(allowed: Allowed, about: ArrayLike | None) -> np.ndarray:
    if about is not None:
        return np.asarray(about, dtype=np.float64).reshape(3)
    if isinstance(allowed, Constraint) and allowed.point is not None:
        return np.asarray(allowed.point, dtype=np.float64)
    return np.zeros(3)


class _Space:
    """A twist subspace seen from a reference point, in lengths of tol.linear / tol.angular."""

    def __init__(self, basis: np.ndarray, about: np.ndarray, tol: Tolerance) -> None:
        self.about = about
        self.length = tol.linear / tol.angular
        self.tol = tol
        # The change to local coordinates only skews the rows (by up to the square of
        # |about| / length): local_twists keeps their number, where any cut after the
        # change would drop a direction far from the origin.
        self.rows = local_twists(basis, about, self.length)

    def local(self, xi: np.ndarray) -> np.ndarray:
        xi = np.atleast_2d(xi)
        w = xi[:, :3]
        return np.hstack([w, (xi[:, 3:] + np.cross(w, self.about)) / self.length])

    def world(self, local: np.ndarray) -> np.ndarray:
        w = local[:3]
        return np.r_[w, local[3:] * self.length - np.cross(w, self.about)]

    def project(self, local: np.ndarray) -> np.ndarray:
        return self.rows.T @ (self.rows @ local)

    def residual(self, xi: np.ndarray) -> np.ndarray:
        local = self.local(xi)[0]
        return local - self.project(local)

    def translations(self) -> np.ndarray:
        """Orthonormal world directions (rows, (m, 3)) the subspace translates along without turning."""
        if self.rows.shape[0] == 0:
            return np.zeros((0, 3))
        u, s, _ = np.linalg.svd(self.rows[:, :3], full_matrices=True)
        rank = int(np.sum(s > self.tol.angular))
        moves = (u[:, rank:].T @ self.rows)[:, 3:]
        if moves.shape[0] == 0:
            return np.zeros((0, 3))
        _, sm, vt = np.linalg.svd(moves, full_matrices=False)
        return vt[sm > self.tol.angular * max(1.0, sm[0])]


def _turns(allowed: Allowed, space: _Space, xi: np.ndarray) -> np.ndarray:
    """For HEL, the logarithm of ``M`` with whole turns about the axis added that fits ``S`` best."""
    if not isinstance(allowed, Constraint) or allowed.code != "HEL":
        return xi
    a = np.asarray(allowed.cv, dtype=np.float64)
    turn = 2.0 * math.pi * np.r_[a, np.cross(np.asarray(allowed.point, dtype=np.float64), a)]
    r0, r1 = space.residual(xi), space.residual(turn)
    denom = float(np.dot(r1, r1))
    if denom == 0.0:
        return xi
    k = -float(np.dot(r0, r1)) / denom
    best = min((math.floor(k), math.ceil(k)), key=lambda j: float(np.linalg.norm(r0 + j * r1)))
    return xi + best * turn


def twist_residual(M: ArrayLike, allowed: Allowed, tol: Tolerance = DEFAULT,
                   about: ArrayLike | None = None) -> tuple[float, float]:
    """(angle, distance): how far the twist of ``M`` lies outside the allowed twists, at ``about``.

    ``allowed`` is a :class:`~kr.dof.constraints.Constraint` (any code with a twist basis)
    or a basis itself, shape (k, 6), world units (as :func:`kr.dof.twists.intersect` gives
    it; whole turns of a thread are then not allowed for).

    Raises
    ------
    kr.dof.constraints.ConstraintError
        For OTHER and UNRESOLVED constraints, which carry no subspace.
    """
    space = _Space(_basis(allowed, tol), _reference(allowed, about), tol)
    xi = _turns(allowed, space, twist_from_transform(M))
    r = space.residual(xi)
    return float(np.linalg.norm(r[:3])), float(np.linalg.norm(r[3:]) * space.length)


def is_feasible(M: ArrayLike, allowed: Allowed, tol: Tolerance = DEFAULT, about: ArrayLike | None = None) -> bool:
    """Can the body make the motion ``M`` alone under ``allowed``? (its twist in ``S``, see the module)

    Examples
    --------
    >>> from kr.geometry.transforms import transform_from_axis_angle_point
    >>> rl = Constraint("RL", (0, 0, 1), (5, 0, 0))
    >>> is_feasible(transform_from_axis_angle_point([0, 0, 1], 1.0, [5, 0, 0]), rl)
    True
    >>> is_feasible(transform_from_axis_angle_point([0, 0, 1], 1.0, [6, 0, 0]), rl)
    False
    """
    space = _Space(_basis(allowed, tol), _reference(allowed, about), tol)
    xi = _turns(allowed, space, twist_from_transform(M))
    return float(np.linalg.norm(space.residual(xi))) <= tol.angular


def split_motion(M: ArrayLike, allowed: Allowed, tol: Tolerance = DEFAULT,
                 about: ArrayLike | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(part, rest): the share of ``M`` the body does alone, then what is left; ``M = rest @ part``.

    Parameters
    ----------
    M : array, shape (4, 4)
        The world motion wanted.
    allowed : Constraint or array, shape (k, 6)
        The body's simplified constraint (or its twist basis).
    about : 3 numbers, optional
        The body's reference point: where the translation is measured when the rotation
        cannot be done alone, and where the tolerance applies; default the constraint's
        axis point, else the world origin.

    Returns
    -------
    tuple of numpy.ndarray, each (4, 4)
        ``part`` in ``H`` (feasible alone), ``rest = M @ inv(part)``.
    """
    m = np.asarray(M, dtype=np.float64)
    space = _Space(_basis(allowed, tol), _reference(allowed, about), tol)
    if float(np.linalg.norm(space.residual(_turns(allowed, space, twist_from_transform(m))))) <= tol.angular:
        return m.copy(), np.eye(4)
    screw = axis_angle_point_from_transform(m, tol)
    turn = np.eye(4)
    q = space.about
    slide = m[:3, :3] @ q + m[:3, 3] - q
    if screw.axis is not None:
        rotation = transform_from_axis_angle_point(screw.axis, screw.angle, screw.point)
        xi = twist_from_transform(rotation)
        if float(np.linalg.norm(space.residual(xi))) <= tol.angular:
            turn = transform_from_twist(space.world(space.project(space.local(xi)[0])))
            slide = screw.translation
    directions = space.translations()
    shift = directions.T @ (directions @ slide)
    part = transform_from(np.eye(3), shift) @ turn
    return part, m @ invert_transform(part)


def is_path_feasible(xi: ArrayLike, allowed: Allowed, tol: Tolerance = DEFAULT,
                     about: ArrayLike | None = None) -> bool:
    """Can the body follow the whole path ``exp(t xi)``, ``t`` in [0, 1], alone? (``xi`` in ``S``)

    Unlike :func:`is_feasible` the twist is not reduced to half a turn: a whole turn about
    the allowed axis is a path the body can follow, though its end pose is where it started.

    Examples
    --------
    >>> rl = Constraint("RL", (0, 0, 1), (5, 0, 0))
    >>> turn = -2 * np.pi * np.r_[0, 0, 1, np.cross((5, 0, 0), (0, 0, 1))]
    >>> is_path_feasible(turn, rl), is_path_feasible(turn + np.r_[0, 0, 0, 0, 0, 1], rl)
    (True, False)
    """
    space = _Space(_basis(allowed, tol), _reference(allowed, about), tol)
    return _fits(space, np.asarray(xi, dtype=np.float64).reshape(6), tol)


def _fits(space: _Space, xi: np.ndarray, tol: Tolerance) -> bool:
    return float(np.linalg.norm(space.residual(xi))) <= tol.angular


def split_path(xi: ArrayLike, allowed: Allowed, tol: Tolerance = DEFAULT,
               about: ArrayLike | None = None) -> tuple[list[np.ndarray], np.ndarray]:
    """(parts, rest): the paths (twists, in order) the body follows alone, and the twist left.

    ``exp(rest) @ exp(parts[-1]) @ ... @ exp(parts[0])`` is ``exp(xi)`` to rounding, and
    the turns of ``xi`` are kept: a turn of more than half a turn is done whole or not
    at all (see the module). ``parts`` is empty when the body can do none of it alone.
    """
    x = np.asarray(xi, dtype=np.float64).reshape(6)
    space = _Space(_basis(allowed, tol), _reference(allowed, about), tol)
    if _fits(space, x, tol):
        return [x.copy()], np.zeros(6)
    angle = float(np.linalg.norm(x[:3]))
    M = transform_from_twist(x)
    if angle <= math.pi:
        turned = _turns(allowed, space, twist_from_transform(M))  # a thread's whole turns
        if _fits(space, turned, tol):
            return [turned], np.zeros(6)
        part, rest = split_motion(M, allowed, tol, about)
        return [twist_from_transform(part)], twist_from_transform(rest)
    a = x[:3] / angle
    point = np.cross(a, x[3:]) / angle
    rotation = np.r_[x[:3], np.cross(point, x[:3])]
    if not _fits(space, rotation, tol):
        return [], x.copy()
    turn = space.world(space.project(space.local(rotation)[0]))
    ta = turn[:3] / float(np.linalg.norm(turn[:3]))
    directions = space.translations()
    slide = float(np.dot(x[3:], a)) * a
    shift = directions.T @ (directions @ slide)
    along = float(np.dot(shift, ta)) * ta
    if float(np.linalg.norm(shift - along)) <= tol.linear:
        parts = [turn + np.r_[np.zeros(3), along]]
    else:
        parts = [turn, np.r_[np.zeros(3), shift]]
    done = np.eye(4)
    for p in parts:
        done = transform_from_twist(p) @ done
    return parts, twist_from_transform(M @ invert_transform(done))
