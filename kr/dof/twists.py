"""The exact reference: constraints as subspaces of twist space, intersected with numpy.

Glossary: a *twist* is a 6-vector ``(w, v)``: the angular velocity ``w`` and the
velocity ``v`` of the body point at the world origin, so a turn about the axis through
``p`` along ``a`` plus a translation ``t`` is ``(a, p x a + t)``; a *basis* is a
``(k, 6)`` array of orthonormal rows spanning the twists a constraint allows; *local*
twists are taken at a reference point ``about`` instead of the origin, with ``v`` in
units of ``length``; ``tol`` a :class:`~kr.geometry.tolerance.Tolerance`.

- :func:`twist_basis` -- the motions one constraint allows (FREE 6, TPRP 5, TPRL 4, TPR
  and RP 3, TLR 2, TL, RL and HEL 1, FIX and STATIONARY 0).
- :func:`intersect` -- the motions every one of several bases allows.
- :func:`constraint_from_twists` -- name a subspace by its code (``OTHER`` with ``dof``
  when no code names it).
- :func:`exact_simplify` -- the simplified constraint of a body, as the rule sets should
  find it (STATIONARY wins over everything; no motion left is FIX);
  :func:`exact_basis` -- the same intersection as a world basis.
- :func:`local_twists`, :func:`world_twists` -- a subspace moved to a reference point and
  back, keeping its dimension (for :mod:`kr.motion.feasibility` too).
- :func:`readable_basis` -- one orthonormal basis per subspace, made from the world axes
  in order (a plane's slides come out as x and y), for documents a script reads.
- :func:`same_motion` -- do two constraints allow the same twists, compared at a point
  near them (not at their canonical points, which may lie far from where they act)?
- :func:`axis_centre`, :func:`decision_length` -- the reference point and the length unit
  every decision here is made in (for :mod:`kr.dof.coupled` too).

The curved contacts are stated by what they forbid, a *wrench* ``(m, f)`` (a moment and
a force at the reference point, paired with a twist as ``m . w + f . v``) for each contact
force: a point contact (TPRP) forbids the velocity of its point along the normal ``n``,
one wrench ``((p - about) x n, n)``; a line contact (TPRL) forbids it at every point of
the line, the force through ``p`` and the moment ``roll x n`` about the line's
perpendicular in the plane; a seated sphere (RP) forbids every velocity of its centre,
the three forces through it. Their motions are the twists no such wrench works on.

How tolerances enter: a subspace is decided by singular values, which mix angular and
linear parts. Lengths are measured in units of ``tol.linear / tol.angular`` (so one
threshold, ``tol.angular``, stands for both tolerances), and every decision is made in
twists taken at a reference point near the axes concerned: :func:`exact_simplify` uses
the centroid of the axis points and builds each constraint's basis there directly.
Moving a world basis to such a point is exact in its span but skews the rows (by up to
``(|about| / length) ** 2``), so a rank cut after the move would drop a direction far
from the origin (a plane contact's rotation at x = 3000, say); the move keeps the
dimension instead. Because the reference point moves with the constraints and a rigid
motion acts on local twists as a rotation, which keeps singular values, every decision
is the same for an assembly and for the assembly moved anywhere. The result is exact up
to the tolerances, and up to a factor of the spread of the axes about their centroid
for offsets near ``tol.linear``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from kr.dof.constraints import AXIS_CODES, CURVED_CODES, POINT_CODES, Constraint
from kr.errors import ConstraintError
from kr.geometry.tolerance import DEFAULT, ROUNDING, Tolerance

__all__ = [
    "SpaceSplit",
    "twist_basis",
    "intersect",
    "constraint_from_twists",
    "exact_simplify",
    "exact_basis",
    "local_twists",
    "world_twists",
    "same_motion",
    "readable_basis",
    "axis_centre",
    "decision_length",
    "FREE_BASIS",
]

#: The basis of every motion (FREE), read-only.
FREE_BASIS = np.eye(6)
FREE_BASIS.setflags(write=False)

_ORIGIN = np.zeros(3)
_ORIGIN.setflags(write=False)


def _orthonormal(rows: np.ndarray, threshold: float) -> np.ndarray:
    """Orthonormal rows spanning the rows given (directions whose singular value is above ``threshold``)."""
    if rows.shape[0] == 0:
        return np.zeros((0, 6))
    _, s, vt = np.linalg.svd(rows, full_matrices=False)
    return vt[s > threshold * max(1.0, s[0])]


def _spanning(rows: np.ndarray, rank: int) -> np.ndarray:
    """``rank`` orthonormal rows spanning ``rows``, whose rank is known (no cut to decide)."""
    if rank == 0:
        return np.zeros((0, 6))
    _, _, vt = np.linalg.svd(rows, full_matrices=False)
    return np.array(vt[:rank], dtype=np.float64)


def _plane(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors spanning the plane normal to the unit vector ``n``."""
    helper = np.eye(3)[int(np.argmin(np.abs(n)))]
    e1 = np.cross(n, helper)
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(n, e1)


def _free_of(wrenches: np.ndarray) -> np.ndarray:
    """Orthonormal twists on which none of the independent ``wrenches`` (rows ``(m, f)``) works."""
    _, _, vt = np.linalg.svd(wrenches, full_matrices=True)
    return np.array(vt[wrenches.shape[0]:], dtype=np.float64)


def _contact_wrenches(c: Constraint, about: np.ndarray, length: float) -> np.ndarray:
    """The wrenches a curved contact (TPRP, TPRL, RP) forbids (see the module), taken at ``about``."""
    point = (np.asarray(c.point, dtype=np.float64) - about) / length
    if c.code == "RP":
        return np.hstack([np.cross(point, np.eye(3)), np.eye(3)])
    n = np.asarray(c.cv, dtype=np.float64)
    rows = [np.r_[np.cross(point, n), n]]
    if c.roll is not None:
        rows.append(np.r_[np.cross(np.asarray(c.roll, dtype=np.float64), n), np.zeros(3)])
    return np.array(rows)


def _rows(c: Constraint, about: np.ndarray, length: float) -> np.ndarray:
    """Mutually orthogonal twists spanning what ``c`` allows, taken at ``about``, ``v`` in units of ``length``.

    Built at ``about`` rather than moved there, so that no skew enters: the rows are
    orthogonal by construction (an axis's moment is normal to its direction; a curved
    contact's twists are an orthonormal null space of its wrenches, found there).
    """
    code = c.code
    if code == "FREE":
        return FREE_BASIS.copy()
    if code in ("FIX", "STATIONARY"):
        return np.zeros((0, 6))
    if code in CURVED_CODES:
        return _free_of(_contact_wrenches(c, about, length))
    if code in ("OTHER", "UNRESOLVED") or c.cv is None:
        raise ConstraintError(f"constraint {code}: names no single motion space, so it has no twist basis")
    a = np.asarray(c.cv, dtype=np.float64)
    zero = np.zeros(3)
    if code == "TPR":
        e1, e2 = _plane(a)
        return np.array([np.r_[a, zero], np.r_[zero, e1], np.r_[zero, e2]])
    if code == "TL":
        return np.array([np.r_[zero, a]])
    if code in AXIS_CODES:
        moment = np.cross(np.asarray(c.point, dtype=np.float64) - about, a) / length
        if code == "TLR":
            return np.array([np.r_[zero, a], np.r_[a, moment]])
        if code == "RL":
            return np.array([np.r_[a, moment]])
        lead = (c.pitch or 0.0) / (2.0 * math.pi) / length
        return np.array([np.r_[a, moment + lead * a]])
    raise ConstraintError(f"constraint {code}: has no twist basis")


def _unit_rows(rows: np.ndarray) -> np.ndarray:
    if rows.shape[0] == 0:
        return rows
    return np.asarray(rows / np.linalg.norm(rows, axis=1, keepdims=True), dtype=np.float64)


def twist_basis(c: Constraint, tol: Tolerance = DEFAULT) -> np.ndarray:
    """The motions ``c`` allows, as orthonormal rows in world units.

    Parameters
    ----------
    c : Constraint
        Any code but OTHER and UNRESOLVED.
    tol : Tolerance
        Taken for a uniform signature: one constraint's basis needs no rank decision.

    Returns
    -------
    numpy.ndarray
        Shape ``(k, 6)``, ``k`` the constraint's degrees of freedom.

    Raises
    ------
    ConstraintError
        For OTHER and UNRESOLVED, which carry no subspace.

    Example
    -------
    >>> twist_basis(Constraint("TL", (0, 0, 2))).tolist()
    [[0.0, 0.0, 0.0, 0.0, 0.0, 1.0]]
    """
    return _unit_rows(_rows(c, _ORIGIN, 1.0))


def decision_length(tol: Tolerance) -> float:
    """The length unit in which both tolerances are the same number."""
    return tol.linear / tol.angular


def _point(about: ArrayLike | None) -> np.ndarray:
    return _ORIGIN if about is None else np.asarray(about, dtype=np.float64).reshape(3)


def local_twists(basis: ArrayLike, about: ArrayLike, length: float = 1.0) -> np.ndarray:
    """The span of world twists ``basis`` as orthonormal rows taken at ``about``, ``v`` in units of ``length``.

    The rows given are taken to be independent (as :func:`twist_basis` and
    :func:`intersect` give them; dependent rows are dropped up to
    :data:`~kr.geometry.tolerance.ROUNDING`); the move keeps their number, since it only
    skews them.

    Parameters
    ----------
    basis : array, shape (k, 6)
        World twists.
    about : 3 numbers
        The reference point.
    length : float
        The length unit of the local ``v``.

    Returns
    -------
    numpy.ndarray
        Shape ``(k, 6)``.
    """
    rows = np.asarray(basis, dtype=np.float64).reshape(-1, 6)
    if rows.shape[0] == 0:
        return np.zeros((0, 6))
    rank = _orthonormal(rows, ROUNDING).shape[0]
    w = rows[:, :3]
    moved = np.hstack([w, (rows[:, 3:] + np.cross(w, _point(about))) / length])
    return _spanning(moved, rank)


def world_twists(local: ArrayLike, about: ArrayLike, length: float = 1.0) -> np.ndarray:
    """The inverse of :func:`local_twists`: orthonormal world rows spanning local twists."""
    rows = np.asarray(local, dtype=np.float64).reshape(-1, 6)
    if rows.shape[0] == 0:
        return np.zeros((0, 6))
    rank = _orthonormal(rows, ROUNDING).shape[0]
    w = rows[:, :3]
    moved = np.hstack([w, rows[:, 3:] * length - np.cross(w, _point(about))])
    return _spanning(moved, rank)


def _intersect_local(bases: Sequence[np.ndarray], threshold: float) -> np.ndarray:
    """Twists allowed by every orthonormal basis: the null space of the stacked complement projectors."""
    current: np.ndarray = FREE_BASIS
    for q in bases:
        if current.shape[0] == 0:
            break
        complement = np.eye(6) - q.T @ q
        # only twists in `current` can survive: search its span
        m = complement @ current.T
        _, s, vt = np.linalg.svd(m, full_matrices=True)
        s = np.r_[s, np.zeros(vt.shape[0] - s.shape[0])]
        keep = vt[s <= threshold]
        current = _orthonormal(keep @ current, threshold)
    return np.array(current, dtype=np.float64)


def intersect(bases: Sequence[np.ndarray], tol: Tolerance = DEFAULT, *, about: ArrayLike | None = None) -> np.ndarray:
    """The twists that every basis allows, as orthonormal rows.

    Parameters
    ----------
    bases : sequence of numpy.ndarray
        Each of shape ``(k_i, 6)``, world units, independent rows; an empty sequence
        allows everything.
    about : 3 numbers, optional
        The point about which the subspaces are compared (default the world origin);
        a point near the axes concerned makes the decision sharper (see the module, and
        :func:`exact_basis`, which picks it).

    Returns
    -------
    numpy.ndarray
        Shape ``(m, 6)``, world units.
    """
    centre = _point(about)
    length = decision_length(tol)
    local = [local_twists(b, centre, length) for b in bases]
    return world_twists(_intersect_local(local, tol.angular), centre, length)


#: What :func:`_classify` finds: code, cv, point, pitch and roll (point and pitch in local units).
_Named = tuple[str, np.ndarray | None, np.ndarray | None, float | None, np.ndarray | None]

_UNNAMED: _Named = ("OTHER", None, None, None, None)


def _same_span(rows: np.ndarray, candidate: np.ndarray, threshold: float) -> bool:
    """Do two sets of orthonormal rows of one size span the same space (no row of ``rows``
    farther than ``threshold`` from ``candidate``'s span)?"""
    if rows.shape != candidate.shape:
        return False
    off = rows - (rows @ candidate.T) @ candidate
    return bool(np.linalg.norm(off, 2) <= threshold) if off.size else True


def _curved(local: np.ndarray, threshold: float, rank: int) -> _Named:
    """A curved contact's code for orthonormal local rows of 5, 4 or 3 twists (3: turning
    about every axis, ``rank`` 3), found from the wrenches they are free of, then checked
    by building that code's own twists; OTHER when they are not its."""
    k = local.shape[0]
    wrenches = _free_of(local)
    forces = wrenches[:, 3:]
    _, sf, fvt = np.linalg.svd(forces, full_matrices=True)
    found: _Named = _UNNAMED
    if k == 5 and sf[0] > threshold:
        n = fvt[0]
        scale = float(np.dot(wrenches[0, 3:], n))
        moment = wrenches[0, :3] / scale
        found = ("TPRP", n, np.cross(n, moment), None, None)
    elif k == 4 and sf[0] > threshold and sf[1] <= threshold:
        u, _, _ = np.linalg.svd(forces, full_matrices=True)
        n = fvt[0]
        pure = u[:, 1] @ wrenches  # the combination with no force: a moment about the line's normal
        if np.linalg.norm(pure[:3]) > threshold:
            b = pure[:3] / np.linalg.norm(pure[:3])
            a = np.cross(n, b)
            push = u[:, 0] @ wrenches
            moment = push[:3] / float(np.dot(push[3:], n))
            moment = moment - float(np.dot(moment, b)) * b
            found = ("TPRL", n, np.cross(n, moment), None, a / np.linalg.norm(a))
    elif k == 3 and rank == 3 and sf[2] > threshold:
        # rotations about a point d: each row's v is d x w
        w, v = local[:, :3], local[:, 3:]
        lhs = np.vstack([np.cross(row, np.eye(3)) for row in w])  # row i of each block: w x e_i, so lhs @ d = d x w
        d = np.linalg.lstsq(lhs, v.reshape(-1), rcond=None)[0]
        found = ("RP", None, d, None, None)
    code, cv, point, _, roll = found
    if code == "OTHER" or point is None:
        return _UNNAMED
    probe = Constraint(code, None if cv is None else _vec3(cv), _vec3(point),
                       roll=None if roll is None else _vec3(roll))
    if not _same_span(local, _rows(probe, np.zeros(3), 1.0), threshold):
        return _UNNAMED
    return code, None if probe.cv is None else np.asarray(probe.cv), point, None, \
        None if probe.roll is None else np.asarray(probe.roll)


def _classify(local: np.ndarray, threshold: float) -> _Named:
    """Code, cv, point, pitch and roll (point and pitch in local units) of orthonormal local rows."""
    k = local.shape[0]
    if k == 0:
        return "FIX", None, None, None, None
    if k == 6:
        return "FREE", None, None, None, None
    w = local[:, :3]
    _, sw, wvt = np.linalg.svd(w, full_matrices=True)
    rank = int(np.sum(sw > threshold))
    if k == 1:
        wv, vv = local[0, :3], local[0, 3:]
        if rank == 0:
            return "TL", vv / np.linalg.norm(vv), None, None, None
        a = wv / np.linalg.norm(wv)
        rate = float(np.dot(wv, wv))
        point = np.cross(wv, vv) / rate
        lead = float(np.dot(wv, vv)) / rate
        if abs(lead) * 2.0 * math.pi <= threshold:
            return "RL", a, point, None, None
        return "HEL", a, point, lead * 2.0 * math.pi, None
    if k in (4, 5) or (k == 3 and rank == 3):
        return _curved(local, threshold, rank)
    if rank != 1:
        return _UNNAMED
    a = wvt[0]
    # the combinations of rows with no rotation: the translations the subspace holds
    u, _, _ = np.linalg.svd(w, full_matrices=True)
    translations = u[:, 1:].T @ local  # (k-1, 6), w part ~ 0
    moves = translations[:, 3:]
    if k == 2:
        t = moves[0] / np.linalg.norm(moves[0])
        if np.linalg.norm(np.cross(t, a)) > threshold:
            return _UNNAMED
        rotation = u[:, 0] @ local
        wv, vv = rotation[:3], rotation[3:]
        return "TLR", a, np.cross(wv, vv) / float(np.dot(wv, wv)), None, None
    if k == 3:
        if np.all(np.abs(local[:, 3:] @ a) <= threshold):
            return "TPR", a, None, None, None
    return _UNNAMED


def _vec3(x: np.ndarray) -> tuple[float, float, float]:
    return (float(x[0]), float(x[1]), float(x[2]))


def _named(local: np.ndarray, centre: np.ndarray, tol: Tolerance, source: str | None = None) -> Constraint:
    """The constraint of orthonormal local rows taken at ``centre``, in world units, canonical."""
    length = decision_length(tol)
    code, cv, point, pitch, roll = _classify(local, tol.angular)
    return Constraint(
        code,
        None if cv is None else _vec3(cv),
        None if point is None else _vec3(point * length + centre),
        None if pitch is None else pitch * length,
        source,
        local.shape[0] if code == "OTHER" else None,
        None if roll is None else _vec3(roll),
    ).canonical(tol)


def constraint_from_twists(
    basis: ArrayLike, tol: Tolerance = DEFAULT, *, about: ArrayLike | None = None, source: str | None = None
) -> Constraint:
    """The constraint whose motions are the rows' span; ``OTHER`` (with ``dof``) if no code names it.

    ``about`` as for :func:`intersect`. An empty basis is FIX (STATIONARY is a
    declaration, never a subspace).
    """
    centre = _point(about)
    rows = _orthonormal(np.asarray(basis, dtype=np.float64).reshape(-1, 6), tol.angular)
    return _named(local_twists(rows, centre, decision_length(tol)), centre, tol, source)


def axis_centre(constraints: Sequence[Constraint]) -> np.ndarray:
    """The centroid of the axis points: it moves with the constraints, so the decisions do not."""
    points = [c.point for c in constraints if c.point is not None and c.code in POINT_CODES]
    if not points:
        return np.zeros(3)
    return np.asarray(np.mean(np.asarray(points, dtype=np.float64), axis=0), dtype=np.float64)


def _local_intersection(constraints: Sequence[Constraint], tol: Tolerance) -> tuple[np.ndarray, np.ndarray]:
    """The intersection as orthonormal local rows, and the point they are taken at."""
    centre = axis_centre(constraints)
    length = decision_length(tol)
    local = [_unit_rows(_rows(c, centre, length)) for c in constraints]
    return _intersect_local(local, tol.angular), centre


def exact_basis(constraints: Sequence[Constraint], tol: Tolerance = DEFAULT) -> np.ndarray:
    """The twists every constraint allows, as orthonormal world rows, decided as :func:`exact_simplify` decides.

    Unlike :func:`intersect` on their :func:`twist_basis` rows (compared at the origin),
    the comparison is made at the centroid of the axis points, wherever the assembly is.
    STATIONARY allows nothing.

    Raises
    ------
    ConstraintError
        When a constraint is OTHER or UNRESOLVED (no subspace to intersect).
    """
    if any(c.code == "STATIONARY" for c in constraints):
        return np.zeros((0, 6))
    local, centre = _local_intersection(constraints, tol)
    return world_twists(local, centre, decision_length(tol))


def exact_simplify(constraints: Sequence[Constraint], tol: Tolerance = DEFAULT) -> Constraint:
    """The simplified constraint of a body: the intersection of what each constraint allows.

    STATIONARY wins over everything; no constraint is FREE; no motion left is FIX. The
    answer moves with the constraints: moved by a rigid motion (to anywhere up to 1e6
    from the origin), they give the moved answer.

    Raises
    ------
    ConstraintError
        When a constraint is OTHER or UNRESOLVED (no subspace to intersect).

    Example
    -------
    >>> str(exact_simplify([Constraint("TPR", (0, 0, 1)), Constraint("TPR", (1, 0, 0))]))
    'TL cv=(0, 1, 0)'
    """
    if any(c.code == "STATIONARY" for c in constraints):
        return Constraint("STATIONARY")
    local, centre = _local_intersection(constraints, tol)
    return _named(local, centre, tol)


def same_motion(a: Constraint, b: Constraint, tol: Tolerance = DEFAULT, *, about: ArrayLike | None = None) -> bool:
    """Do ``a`` and ``b`` allow the same twists, compared at ``about`` (default: their points' centroid)?

    Two descriptions of one line far from the origin may differ in direction by a few
    rounding errors of the coordinates; their canonical points, nearest the origin, then
    lie farther apart than the tolerance, though near where the constraints act they
    agree. Compared as subspaces at a point near them, as :func:`exact_simplify` decides,
    they are the same. Codes other than the named ones compare by code and ``dof``.
    """
    if a.code != b.code or a.dof != b.dof:
        return False
    if a.code in ("OTHER", "UNRESOLVED"):
        return True
    centre = axis_centre((a, b)) if about is None else _point(about)
    length = decision_length(tol)
    return _same_span(_unit_rows(_rows(a, centre, length)), _unit_rows(_rows(b, centre, length)), tol.angular)


def readable_basis(basis: ArrayLike) -> np.ndarray:
    """Orthonormal rows spanning ``basis``'s rows, the same whichever rows span it.

    Gram-Schmidt on the projections of the six world axes of twist space (turns about x,
    y, z, then slides along them), taking at each step the first axis, in that order,
    whose part outside the rows already made is at least half the largest such part: a
    plane's slides come out along x and y, a turn about a far axis keeps its turn first;
    each row's first component beyond rounding is positive.
    The rows given are taken to be independent (orthonormal ones, as :func:`exact_basis`
    gives them).
    """
    rows = np.asarray(basis, dtype=np.float64).reshape(-1, 6)
    k = rows.shape[0]
    if k == 0:
        return np.zeros((0, 6))
    q = _spanning(rows, k)
    projector = q.T @ q
    made: list[np.ndarray] = []
    left = list(range(6))
    for _ in range(k):
        parts = []
        for i in left:
            v = projector[:, i].copy()
            for m in made:
                v -= float(m @ v) * m
            parts.append(v)
        sizes = [float(np.linalg.norm(v)) for v in parts]
        pick = next(j for j, size in enumerate(sizes) if size >= 0.5 * max(sizes))
        row = parts[pick] / sizes[pick]
        first = next(x for x in row if abs(x) > ROUNDING)
        made.append(row if first > 0.0 else -row)
        del left[pick]
    return np.array(made)


class SpaceSplit:
    """A space of allowed twists split as a user names its freedoms, about a ``centre``.

    ``slides``: orthonormal rows (m, 3) spanning its pure translations. ``turns``:
    orthonormal rows (r, 3) spanning its directions of turning. :meth:`axis` gives, for a
    direction of turning, the axis point nearest the centre and the advance a radian, the
    slides taken out (what a slide adds moves the axis, not the motion).
    """

    def __init__(self, basis: ArrayLike, centre: ArrayLike, tol: Tolerance) -> None:
        self.centre = np.asarray(centre, dtype=np.float64).reshape(3)
        rows = np.asarray(basis, dtype=np.float64).reshape(-1, 6)
        if not len(rows):
            self.slides, self.turns, self._turning = np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 6))
            return
        local = local_twists(rows, self.centre)  # v: the velocity of the body point at the centre
        u, s, vt = np.linalg.svd(local[:, :3], full_matrices=True)
        rank = int(np.sum(s > tol.angular))
        moves = (u[:, rank:].T @ local)[:, 3:]
        self.slides = np.zeros((0, 3))
        if len(moves):
            _, ms, mvt = np.linalg.svd(moves, full_matrices=False)
            self.slides = np.asarray(mvt[ms > ROUNDING * max(1.0, float(ms[0]))])
        self.turns = np.asarray(vt[:rank])
        self._turning = u[:, :rank].T @ local

    def axis(self, direction: ArrayLike) -> tuple[np.ndarray, float]:
        """The point of the turn about unit ``direction`` nearest the centre, and its advance a radian."""
        a = np.asarray(direction, dtype=np.float64)
        coeffs = np.linalg.lstsq(self._turning[:, :3].T, a, rcond=None)[0]
        v = (coeffs @ self._turning)[3:]
        v = v - self.slides.T @ (self.slides @ v)
        return self.centre + np.cross(a, v), float(a @ v)

