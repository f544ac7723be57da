"""The exact reference: constraints as subspaces of twist space, intersected with numpy.

Glossary: a *twist* is a 6-vector ``(w, v)``: the angular velocity ``w`` and the
velocity ``v`` of the body point at the world origin, so a turn about the axis through
``p`` along ``a`` plus a translation ``t`` is ``(a, p x a + t)``; a *basis* is a
``(k, 6)`` array of orthonormal rows spanning the twists a constraint allows; ``tol`` a
:class:`~kr.geometry.tolerance.Tolerance`.

- :func:`twist_basis` -- the motions one constraint allows (FREE 6, TPR 3, TLR 2, TL,
  RL and HEL 1, FIX and STATIONARY 0).
- :func:`intersect` -- the motions every one of several bases allows.
- :func:`constraint_from_twists` -- name a subspace by its code (``OTHER`` with ``dof``
  when no code names it).
- :func:`exact_simplify` -- the simplified constraint of a body, as the rule sets should
  find it (STATIONARY wins over everything; no motion left is FIX).

How tolerances enter: a subspace is decided by singular values, which mix angular and
linear parts. Lengths are measured in units of ``tol.linear / tol.angular`` (so one
threshold, ``tol.angular``, stands for both tolerances) and :func:`exact_simplify` moves
the origin to the centroid of the axis points first (far from the origin a twist's
``v`` dwarfs its ``w`` and an offset of an axis would look smaller than it is). The
result is then exact up to the tolerances, and up to a factor of the spread of the axes
for offsets near ``tol.linear``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from kr.dof.constraints import AXIS_CODES, Constraint
from kr.errors import ConstraintError
from kr.geometry.tolerance import DEFAULT, Tolerance

__all__ = ["twist_basis", "intersect", "constraint_from_twists", "exact_simplify", "FREE_BASIS"]

#: The basis of every motion (FREE), read-only.
FREE_BASIS = np.eye(6)
FREE_BASIS.setflags(write=False)

_EMPTY = np.zeros((0, 6))
_EMPTY.setflags(write=False)


def _orthonormal(rows: np.ndarray, threshold: float) -> np.ndarray:
    """Orthonormal rows spanning the rows given (directions whose singular value is above ``threshold``)."""
    if rows.shape[0] == 0:
        return np.zeros((0, 6))
    _, s, vt = np.linalg.svd(rows, full_matrices=False)
    return vt[s > threshold * max(1.0, s[0])]


def _plane(n: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors spanning the plane normal to the unit vector ``n``."""
    helper = np.eye(3)[int(np.argmin(np.abs(n)))]
    e1 = np.cross(n, helper)
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(n, e1)


def _rows(c: Constraint) -> np.ndarray:
    """Twists spanning what ``c`` allows (not yet orthonormal), world units."""
    code = c.code
    if code == "FREE":
        return FREE_BASIS.copy()
    if code in ("FIX", "STATIONARY"):
        return np.zeros((0, 6))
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
        moment = np.cross(np.asarray(c.point, dtype=np.float64), a)
        if code == "TLR":
            return np.array([np.r_[zero, a], np.r_[a, moment]])
        if code == "RL":
            return np.array([np.r_[a, moment]])
        return np.array([np.r_[a, moment + (c.pitch or 0.0) / (2.0 * math.pi) * a]])
    raise ConstraintError(f"constraint {code}: has no twist basis")


def twist_basis(c: Constraint, tol: Tolerance = DEFAULT) -> np.ndarray:
    """The motions ``c`` allows, as orthonormal rows in world units.

    Parameters
    ----------
    c : Constraint
        Any code but OTHER and UNRESOLVED.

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
    rows = _rows(c)
    if c.code in ("TL", "RL", "HEL", "FREE") or rows.shape[0] == 0:
        return rows / np.linalg.norm(rows, axis=1, keepdims=True) if rows.shape[0] else rows
    return _orthonormal(rows, tol.angular)


def _scale(tol: Tolerance) -> float:
    """The length unit in which both tolerances are the same number."""
    return tol.linear / tol.angular


def _shift(basis: np.ndarray, about: np.ndarray, length: float) -> np.ndarray:
    """The twists expressed at the point ``about`` with lengths in units of ``length``."""
    w = basis[:, :3]
    v = basis[:, 3:] + np.cross(w, about)
    return np.hstack([w, v / length])


def _unshift(basis: np.ndarray, about: np.ndarray, length: float) -> np.ndarray:
    w = basis[:, :3]
    v = basis[:, 3:] * length - np.cross(w, about)
    return np.hstack([w, v])


def _intersect_local(bases: Sequence[np.ndarray], threshold: float) -> np.ndarray:
    """Twists allowed by every basis: the null space of the stacked complement projectors."""
    current = FREE_BASIS
    for basis in bases:
        if current.shape[0] == 0:
            break
        q = _orthonormal(basis, threshold)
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
        Each of shape ``(k_i, 6)``, world units; an empty sequence allows everything.
    about : 3 numbers, optional
        The point about which the subspaces are compared (default the world origin);
        a point near the axes concerned makes the decision sharper.

    Returns
    -------
    numpy.ndarray
        Shape ``(m, 6)``, world units.
    """
    centre = np.zeros(3) if about is None else np.asarray(about, dtype=np.float64).reshape(3)
    length = _scale(tol)
    local = [_shift(np.asarray(b, dtype=np.float64).reshape(-1, 6), centre, length) for b in bases]
    result = _intersect_local(local, tol.angular)
    if result.shape[0] == 0:
        return np.zeros((0, 6))
    return _orthonormal(_unshift(result, centre, length), tol.angular)


def _classify(local: np.ndarray, threshold: float) -> tuple[str, np.ndarray | None, np.ndarray | None, float | None]:
    """Code, cv, point and pitch (point and pitch in local units) of orthonormal local rows."""
    k = local.shape[0]
    if k == 0:
        return "FIX", None, None, None
    if k == 6:
        return "FREE", None, None, None
    w = local[:, :3]
    _, sw, wvt = np.linalg.svd(w, full_matrices=True)
    rank = int(np.sum(sw > threshold))
    if k == 1:
        wv, vv = local[0, :3], local[0, 3:]
        if rank == 0:
            return "TL", vv / np.linalg.norm(vv), None, None
        a = wv / np.linalg.norm(wv)
        rate = float(np.dot(wv, wv))
        point = np.cross(wv, vv) / rate
        lead = float(np.dot(wv, vv)) / rate
        if abs(lead) * 2.0 * math.pi <= threshold:
            return "RL", a, point, None
        return "HEL", a, point, lead * 2.0 * math.pi
    if rank != 1:
        return "OTHER", None, None, None
    a = wvt[0]
    # the combinations of rows with no rotation: the translations the subspace holds
    u, _, _ = np.linalg.svd(w, full_matrices=True)
    translations = u[:, 1:].T @ local  # (k-1, 6), w part ~ 0
    moves = translations[:, 3:]
    if k == 2:
        t = moves[0] / np.linalg.norm(moves[0])
        if np.linalg.norm(np.cross(t, a)) > threshold:
            return "OTHER", None, None, None
        rotation = u[:, 0] @ local
        wv, vv = rotation[:3], rotation[3:]
        return "TLR", a, np.cross(wv, vv) / float(np.dot(wv, wv)), None
    if k == 3:
        if np.all(np.abs(local[:, 3:] @ a) <= threshold):
            return "TPR", a, None, None
    return "OTHER", None, None, None


def constraint_from_twists(
    basis: ArrayLike, tol: Tolerance = DEFAULT, *, about: ArrayLike | None = None, source: str | None = None
) -> Constraint:
    """The constraint whose motions are the rows' span; ``OTHER`` (with ``dof``) if no code names it.

    ``about`` as for :func:`intersect`. An empty basis is FIX (STATIONARY is a
    declaration, never a subspace).
    """
    centre = np.zeros(3) if about is None else np.asarray(about, dtype=np.float64).reshape(3)
    length = _scale(tol)
    rows = np.asarray(basis, dtype=np.float64).reshape(-1, 6)
    local = _orthonormal(_shift(rows, centre, length), tol.angular)
    code, cv, point, pitch = _classify(local, tol.angular)
    world_point = None if point is None else tuple((point * length + centre).tolist())
    world_pitch = None if pitch is None else pitch * length
    dof = local.shape[0] if code == "OTHER" else None
    return Constraint(
        code,
        None if cv is None else tuple(cv.tolist()),
        world_point,  # type: ignore[arg-type]
        world_pitch,
        source,
        dof,
    ).canonical(tol)


def _centre(constraints: Sequence[Constraint]) -> np.ndarray:
    points = [c.point for c in constraints if c.point is not None and c.code in AXIS_CODES]
    if not points:
        return np.zeros(3)
    return np.mean(np.asarray(points, dtype=np.float64), axis=0)


def exact_simplify(constraints: Sequence[Constraint], tol: Tolerance = DEFAULT) -> Constraint:
    """The simplified constraint of a body: the intersection of what each constraint allows.

    STATIONARY wins over everything; no constraint is FREE; no motion left is FIX.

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
    centre = _centre(constraints)
    length = _scale(tol)
    local = [_shift(twist_basis(c, tol), centre, length) for c in constraints]
    result = _intersect_local(local, tol.angular)
    code, cv, point, pitch = _classify(result, tol.angular)
    return Constraint(
        code,
        None if cv is None else tuple(cv.tolist()),  # type: ignore[arg-type]
        None if point is None else tuple((point * length + centre).tolist()),  # type: ignore[arg-type]
        None if pitch is None else pitch * length,
        None,
        result.shape[0] if code == "OTHER" else None,
    ).canonical(tol)
