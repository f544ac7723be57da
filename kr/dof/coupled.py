"""Motions of several rigid units that are not one rigid motion of them all: a gear train's turns.

A set of bodies moving *as one* keeps what the intersection of its outside constraints
allows (:mod:`kr.dof.twists`). A gear or a belt between two of its units allows more: the
units turn by different amounts, each about its own axis. Those motions live in the
product of the units' twist spaces:

- unit ``u`` may move by a twist ``T_u`` its own constraints from outside the set allow
  (an orthonormal basis ``B_u``: ``T_u = x_u B_u``);
- each relation between units ``u`` and ``v`` (a mesh, a fit, a joint, ...) allows their
  relative twist ``T_u - T_v`` in its own space (basis ``A``): ``(I - A^T A)(T_u - T_v) = 0``.

The solutions ``x`` are a null space; those with every ``T_u`` equal are the set's rigid
motions, and the rest, orthogonal to them, its *coupled* motions. Decisions are made as
the exact reference makes them: in twists taken at the centroid of the constraints'
points, lengths in units of ``tol.linear / tol.angular``, singular values against
``tol.angular``.

- :func:`coupled_motions` -- the coupled motions of some units, one world twist per unit each.
- :func:`driven_motion` -- the twist of every unit when one of them is driven by a given twist, or None.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from kr.dof.constraints import POINT_CODES, Constraint
from kr.dof.twists import axis_centre, decision_length, exact_basis, local_twists
from kr.geometry.tolerance import ROUNDING, Tolerance

__all__ = ["Link", "coupled_motions", "driven_motion"]

#: A relation between two units of the set: their indexes and the constraint it puts on
#: the first relative to the second (world coordinates).
Link = tuple[int, int, Sequence[Constraint]]


class _Frame:
    """The local twist coordinates every decision is made in, as the exact reference's: at the centroid of the
    constraints' axis points, lengths in units of ``tol.linear / tol.angular``."""

    def __init__(self, constraints: Sequence[Constraint], tol: Tolerance) -> None:
        self.centre = axis_centre(constraints)
        self.length = decision_length(tol)
        self.threshold = tol.angular

    def local(self, world: np.ndarray) -> np.ndarray:
        """World twists (rows, each moved on its own, not made orthonormal) at the centre."""
        rows = np.asarray(world, dtype=np.float64).reshape(-1, 6)
        w = rows[:, :3]
        return np.hstack([w, (rows[:, 3:] + np.cross(w, self.centre)) / self.length])

    def world(self, local: np.ndarray) -> np.ndarray:
        rows = np.asarray(local, dtype=np.float64).reshape(-1, 6)
        w = rows[:, :3]
        return np.hstack([w, rows[:, 3:] * self.length - np.cross(w, self.centre)])

    def basis(self, constraints: Sequence[Constraint], tol: Tolerance) -> np.ndarray:
        """What ``constraints`` allow, as orthonormal local rows (all of it for none)."""
        return local_twists(exact_basis(constraints, tol) if constraints else np.eye(6), self.centre, self.length)


class _System:
    """The units' own spaces and the links' conditions, and the null space of both."""

    def __init__(self, own: Sequence[Sequence[Constraint]], links: Sequence[Link], tol: Tolerance) -> None:
        # Centred on the units' own axes where they have some: a belt's pitch point may lie far out, and a
        # centre drawn after it leaves the turns near the units below the threshold.
        held = [c for cs in own for c in cs]
        if not any(c.point is not None and c.code in POINT_CODES for c in held):
            held += [c for _, _, cs in links for c in cs]
        self.frame = _Frame(held, tol)
        self.bases = [self.frame.basis(cs, tol) for cs in own]
        sizes = [b.shape[0] for b in self.bases]
        self.offsets = np.r_[0, np.cumsum(sizes)].astype(int)
        columns = int(self.offsets[-1])
        rows = []
        for u, v, constraints in links:
            allowed = self.frame.basis(constraints, tol)
            across = np.eye(6) - allowed.T @ allowed
            block = np.zeros((6, columns))
            block[:, self.offsets[u]:self.offsets[u + 1]] = across @ self.bases[u].T
            block[:, self.offsets[v]:self.offsets[v + 1]] -= across @ self.bases[v].T
            rows.append(block)
        if columns == 0:
            self.solutions = np.zeros((0, 0))
        elif not rows:
            self.solutions = np.eye(columns)
        else:
            m = np.vstack(rows)
            _, s, vt = np.linalg.svd(m, full_matrices=True)
            s = np.r_[s, np.zeros(vt.shape[0] - s.shape[0])]
            self.solutions = np.asarray(vt[s <= self.frame.threshold], dtype=np.float64)

    def twists(self, x: np.ndarray) -> np.ndarray:
        """The local twist of each unit (rows) for coefficients ``x``."""
        return np.array([x[self.offsets[u]:self.offsets[u + 1]] @ b for u, b in enumerate(self.bases)]).reshape(-1, 6)


def coupled_motions(own: Sequence[Sequence[Constraint]], links: Sequence[Link], tol: Tolerance) -> list[np.ndarray]:
    """The motions of the units with each other that no rigid motion of them all makes.

    ``own[u]`` are the world constraints on unit ``u`` from outside the set; ``links`` the
    relations between units. Each motion is an array ``(units, 6)`` of world twists, an
    orthonormal basis of them in the local coordinates the decisions are made in (scale
    one as a whole to read it).
    """
    system = _System(own, links, tol)
    if system.solutions.shape[0] == 0:
        return []
    units = len(system.bases)
    product = np.array([system.twists(x).ravel() for x in system.solutions])
    # Product rows are orthonormal (each unit's basis is). The rigid solutions are those in
    # the span of "every unit the same twist": the principal directions at angle ~0.
    same = np.tile(np.eye(6), (1, units)) / np.sqrt(units)
    u, s, _ = np.linalg.svd(product @ same.T, full_matrices=True)
    s = np.r_[s, np.zeros(u.shape[0] - s.shape[0])]
    apart = np.sqrt(np.clip(1.0 - s * s, 0.0, None)) > system.frame.threshold
    keep = _readable(u[:, apart].T @ product, system.frame.threshold)
    return [system.frame.world(row.reshape(units, 6)) for row in keep]


def _readable(rows: np.ndarray, threshold: float) -> np.ndarray:
    """The span of orthonormal ``rows`` again, made from the product's axes in order (each unit's turns about
    x, y, z, then its slides), each row's rounding dropped: the same motions for the same span, a gear's turn
    apart from a slide along the axes rather than mixed with it."""
    out: list[np.ndarray] = []
    for axis in np.eye(rows.shape[1]):
        if len(out) == rows.shape[0]:
            break
        v = rows.T @ (rows @ axis)  # the axis projected on the span
        for q in out:
            v = v - q * float(q @ v)
        size = float(np.linalg.norm(v))
        if size > threshold:
            v = v / size
            v[np.abs(v) <= ROUNDING] = 0.0  # rounding only: a turn a millionth of another's is real
            out.append(v / float(np.linalg.norm(v)))
    return np.array(out).reshape(-1, rows.shape[1])


def driven_motion(own: Sequence[Sequence[Constraint]], links: Sequence[Link], driven: int, twist: np.ndarray,
                  tol: Tolerance) -> np.ndarray | None:
    """Every unit's world twist when unit ``driven`` moves by ``twist``: the least motion of the others, or None.

    None when no motion of the units moves ``driven`` by ``twist`` (within the tolerance,
    as :mod:`kr.motion.feasibility` measures a residual).
    """
    system = _System(own, links, tol)
    if system.solutions.shape[0] == 0:
        return None
    target = system.frame.local(np.asarray(twist, dtype=np.float64))[0]
    maps = np.array([system.twists(x)[driven] for x in system.solutions])  # (solutions, 6)
    coefficients, *_ = np.linalg.lstsq(maps.T, target, rcond=None)
    reached = coefficients @ maps
    scale = max(1.0, float(np.linalg.norm(target)))
    if float(np.linalg.norm(reached - target)) > system.frame.threshold * scale:
        return None
    x = coefficients @ system.solutions
    return system.frame.world(system.twists(x))
