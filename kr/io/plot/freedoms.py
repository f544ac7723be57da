"""A body's freedoms as ``kr plot --dof`` draws them: slides from its centre, turns about axes near it.

Glossary: the *allowed space* is what ``kr dof --json`` gives as ``twists`` (the exact
reference's orthonormal world twists ``(w, v)``, ``v`` the velocity of the body point
at the world origin: :attr:`kr.kb.dof_query.DofAnswer.twists`); a *slide* is a twist
without a turn, a *turn* one about an axis through a point, a *screw* a turn that
advances along its axis.

- :class:`Freedom` -- one freedom: ``kind`` (:data:`SLIDE`, :data:`TURN`, :data:`SCREW`),
  its unit ``direction``, the axis's ``point`` and a screw's ``pitch`` (advance a radian);
  :meth:`Freedom.twist` the world twist it stands for.
- :func:`freedoms_of` -- the allowed space split into its slides, then one turn or screw
  per direction of turning, each about the axis nearest ``centre`` once the slides are
  taken out (a plane contact's turn through the body's centre, not the world origin's
  axis). The twists of the freedoms span the allowed space again, exactly: the drawing
  says what ``kr dof --json`` says.

Directions are readable: world axes where the space holds them, in the order x, y, z
(:func:`kr.dof.twists.readable_basis`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kr.dof.twists import SpaceSplit, readable_basis
from kr.geometry.tolerance import ROUNDING, Tolerance

__all__ = ["Freedom", "freedoms_of", "SLIDE", "TURN", "SCREW"]

SLIDE, TURN, SCREW = "slide", "turn", "screw"


@dataclass(frozen=True)
class Freedom:
    """One freedom: a slide along ``direction``, or a turn (a screw with ``pitch``) about it through ``point``."""

    kind: str
    direction: np.ndarray
    point: np.ndarray | None = None
    pitch: float = 0.0

    def twist(self) -> np.ndarray:
        """The world twist ``(w, v)`` at the origin of the motion at unit rate."""
        a = self.direction
        if self.kind == SLIDE or self.point is None:
            return np.r_[np.zeros(3), a]
        return np.r_[a, np.cross(self.point, a) + self.pitch * a]


def _clean(v: np.ndarray) -> np.ndarray:
    """``v`` without rounding noise about zero (no ``-0.0``, no ``1e-17``)."""
    return np.where(np.abs(v) <= ROUNDING * max(1.0, float(np.max(np.abs(v)))), 0.0, v) + 0.0


def _readable(directions: np.ndarray) -> np.ndarray:
    """Orthonormal 3-vectors spanning ``directions``' rows, along world axes where they hold them."""
    if not len(directions):
        return np.zeros((0, 3))
    return np.asarray(readable_basis(np.hstack([directions, np.zeros_like(directions)]))[:, :3])


def freedoms_of(twists: np.ndarray, centre: np.ndarray, tol: Tolerance) -> list[Freedom]:
    """The freedoms spanning the allowed space ``twists`` (k, 6): slides first, then turns and screws."""
    basis = np.asarray(twists, dtype=np.float64).reshape(-1, 6)
    if not len(basis):
        return []
    split = SpaceSplit(basis, centre, tol)
    out = [Freedom(SLIDE, _clean(d)) for d in _readable(split.slides)]
    for a in _readable(split.turns):
        point, pitch = split.axis(a)
        kind = SCREW if abs(pitch) * 2.0 * np.pi > tol.linear else TURN
        out.append(Freedom(kind, _clean(a), _clean(point), pitch if kind == SCREW else 0.0))
    return out
