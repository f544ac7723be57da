"""Closing loop errors by the least motion: Gauss-Newton steps of minimum norm over several units.

- :class:`Link` -- one relation as the solver sees it: its kind, its two features each
  with its unit and its frame in that unit, its clearance and pitch.
- :func:`close` -- move the ``free`` units, from where they are, until every link's
  loop error (:func:`kr.solve.loop_errors.loop_vector`) is gone, or no step makes it
  smaller; returns whether it closed and the poses.
- :func:`step_about` -- a unit's pose after a small motion ``(L w, v)`` about its centre.

Why minimum-norm steps: each step is the smallest motion (rotations weighed by the
unit's length ``L``, so a turn counts as the distance its ends travel) that cancels the
linearised error. A unit the links do not hold in some direction is not moved in it, so
an under-constrained part stays as near to where it was as its relations allow, and a
loop (a plate on two pins, a four-bar linkage) closes with every unit in it sharing the
motion. Each step is the paper's loop equation, iterated (Fig. 15, 16), for several
bodies at once; a step that does not make the error smaller is "no progress".
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from kr.geometry.features import Feature, PlacedFeature
from kr.geometry.tolerance import Tolerance
from kr.geometry.transforms import matrix_from_axis_angle
from kr.solve.loop_errors import LENGTHS, inequality_slack, loop_vector

__all__ = ["Link", "close", "step_about", "MAX_STEPS"]

#: Gauss-Newton steps at most in one :func:`close`.
MAX_STEPS = 200
#: The error (in tolerances, largest component) below which a loop counts as closed.
_CLOSED = 1.0e-3
#: Singular values of the step's Jacobian below this share of the largest count as zero.
#: A direction vector's error has three components but two freedoms, and rounding in the
#: third would otherwise give a step of 1e9; and a direction the relations hardly hold
#: (two blocks turning together about an axis their contact nearly allows) would be spent
#: to cancel an error of a fraction of the tolerance, turning both by degrees.
_RCOND = 1.0e-5
#: Within this share of every tolerance a loop counts as closed when no step can do better
#: (the loader accepts up to the whole tolerance).
_GOOD_ENOUGH = 0.5
#: The least damping, as a share of the largest squared singular value of the Jacobian.
_MIN_DAMPING = 1.0e-12
#: How many times one step's damping is raised before "no progress".
_TRIES = 40
#: Steps give up when the error has shrunk by less than this share over the last
#: :data:`_SLOW_STEPS` steps (a loop that cannot close creeps towards its compromise).
_SLOW_GAIN = 0.001
_SLOW_STEPS = 20
#: At most this many rounds of taking a closed loop back along its free motions.
_POLISH_ROUNDS = 8
#: The largest turn of any unit in one step, in radians.
_MAX_TURN = 0.25
#: How far (in length units) an inequality must be inside its range for the Jacobian to
#: leave it out: a thousand times the farthest any feature moves in one difference.
_SLACK = 1.0e-3
#: The finite-difference step, in length units (rotations weighed by the unit's length).
_H = 1.0e-6


@dataclass(frozen=True)
class Link:
    """A relation between two units: ``first``/``second`` features, their units and frames in them."""

    index: int
    kind: str
    first: Feature
    first_unit: str
    first2unit: np.ndarray
    second: Feature
    second_unit: str
    second2unit: np.ndarray
    clearance: float | None = None
    pitch: float | None = None
    fit_kind: str | None = None

    def placed(self, poses: Mapping[str, np.ndarray]) -> tuple[PlacedFeature, PlacedFeature]:
        """Both features in the world, from their units' poses."""
        return (PlacedFeature(self.first, poses[self.first_unit] @ self.first2unit),
                PlacedFeature(self.second, poses[self.second_unit] @ self.second2unit))

    def error(self, poses: Mapping[str, np.ndarray], tol: Tolerance, *, equalities_only: bool = False) -> np.ndarray:
        """The loop vector in the given poses (``equalities_only``: without the overlap and depth terms)."""
        a, b = self.placed(poses)
        return loop_vector(self.kind, a, b, tol, self.clearance, equalities_only=equalities_only)


def step_about(pose: np.ndarray, p: np.ndarray, length: float) -> np.ndarray:
    """``pose`` after the motion ``p = (length * w, v)``: turn ``w`` about its origin, then shift ``v``."""
    w = np.asarray(p[:3], dtype=np.float64) / length
    angle = math.sqrt(float(w @ w))
    R = matrix_from_axis_angle(w / angle, angle) if angle > 0.0 else np.eye(3)
    c = pose[:3, 3]
    D = np.eye(4)
    D[:3, :3] = R
    D[:3, 3] = c - R @ c + p[3:]
    return D @ pose


def _stepped(poses: dict[str, np.ndarray], before: Mapping[str, np.ndarray], delta: np.ndarray,
             column: Mapping[str, int], lengths: Mapping[str, float]) -> None:
    """Each free unit's pose: where it was ``before``, after its share of ``delta``."""
    for u, i in column.items():
        poses[u] = step_about(before[u], delta[6 * i:6 * i + 6], lengths[u])


def _errors(links: Sequence[Link], poses: Mapping[str, np.ndarray], tol: Tolerance) -> np.ndarray:
    if not links:
        return np.zeros(0)
    return np.concatenate([link.error(poses, tol) for link in links])


def _jacobian(links: Sequence[Link], poses: dict[str, np.ndarray], column: Mapping[str, int],
              lengths: Mapping[str, float], tol: Tolerance) -> np.ndarray:
    """d(error)/d(motion) by central differences, each link only in its own units' columns."""
    rows = sum(LENGTHS[link.kind] for link in links)
    J = np.zeros((rows, 6 * len(column)))
    row = 0
    for link in links:
        n = LENGTHS[link.kind]
        # An overlap or depth comfortably inside its range stays at zero under steps of _H:
        # its costly test is left out of the differences then.
        a, b = link.placed(poses)
        equalities_only = inequality_slack(link.kind, a, b, tol) > _SLACK
        for unit in dict.fromkeys((link.first_unit, link.second_unit)):
            col = column.get(unit)
            if col is None:
                continue
            base = poses[unit]
            for k in range(6):
                p = np.zeros(6)
                p[k] = _H
                poses[unit] = step_about(base, p, lengths[unit])
                plus = link.error(poses, tol, equalities_only=equalities_only)
                p[k] = -_H
                poses[unit] = step_about(base, p, lengths[unit])
                minus = link.error(poses, tol, equalities_only=equalities_only)
                J[row:row + n, 6 * col + k] = (plus - minus) / (2.0 * _H)
            poses[unit] = base
        row += n
    return J


def _capped(delta: np.ndarray, column: Mapping[str, int], lengths: Mapping[str, float]) -> float:
    """The share of ``delta`` to take first: no unit turns more than :data:`_MAX_TURN` in one step.

    The error is linear only near the solution; a long step may swing a part through a
    half turn onto the wrong side of its axis, where the steps cannot bring it back.
    """
    turn = max((math.sqrt(float(delta[6 * i:6 * i + 3] @ delta[6 * i:6 * i + 3])) / lengths[u]
                for u, i in column.items()), default=0.0)
    return min(1.0, _MAX_TURN / turn) if turn > 0.0 else 1.0


def _damped(svd: tuple[np.ndarray, np.ndarray, np.ndarray], r: np.ndarray, damping: float) -> np.ndarray:
    """The step minimising ``|J d + r|^2 + damping |d|^2`` (Levenberg-Marquardt), from ``J``'s SVD."""
    U, sigma, Vt = svd
    keep = sigma > _RCOND * (sigma[0] if sigma.size else 0.0)
    gain = np.where(keep, sigma / (sigma * sigma + damping), 0.0)
    return np.asarray(-(Vt.T @ (gain * (U.T @ r))))


def close(links: Sequence[Link], poses: dict[str, np.ndarray], free: Sequence[str],
          lengths: Mapping[str, float], tol: Tolerance, max_steps: int = MAX_STEPS) -> bool:
    """Move the ``free`` units (``poses`` updated in place) until every link's loop error is closed.

    Each step is damped (Levenberg-Marquardt: the damping grows while a step fails to
    make the error smaller, and shrinks after one that does), so that far from the
    solution, where the error is not linear, the steps stay short and well defined.
    Steps go on until the largest component of the error is below a thousandth of its
    tolerance, or no step makes the error smaller, or ``max_steps``. Once closed, the
    motion is taken back along whatever the relations leave free (:func:`_polish`): the
    steps may have wandered there, and the least motion does not. Returns True when the
    error then is below half its tolerance (what the loader accepts, with a margin); the
    poses are the best found either way.
    """
    column = {u: i for i, u in enumerate(free)}
    active = [link for link in links if link.first_unit in column or link.second_unit in column]
    if not active:
        return True
    r, moved = _settle(active, poses, column, lengths, tol, max_steps, np.zeros(6 * len(column)))
    if float(np.max(np.abs(r))) < _CLOSED:
        r = _polish(active, poses, column, lengths, tol, moved, r)
    return float(np.max(np.abs(r))) < _GOOD_ENOUGH


def _settle(active: Sequence[Link], poses: dict[str, np.ndarray], column: Mapping[str, int],
            lengths: Mapping[str, float], tol: Tolerance, max_steps: int,
            moved: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Damped steps until closed or stuck: the error left, and ``moved`` plus the steps taken."""
    r = _errors(active, poses, tol)
    damping = 0.0
    sizes: list[float] = []
    for _ in range(max_steps):
        if float(np.max(np.abs(r))) < _CLOSED:
            break
        size = float(r @ r)
        sizes.append(size)
        if len(sizes) > _SLOW_STEPS and size > (1.0 - _SLOW_GAIN) * sizes[-1 - _SLOW_STEPS]:
            break  # creeping: a compromise, not a solution on its way
        J = _jacobian(active, poses, column, lengths, tol)
        svd = np.linalg.svd(J, full_matrices=False)
        before = {u: poses[u] for u in column}
        biggest = float(svd[1][0]) ** 2 if svd[1].size else 0.0
        damping = max(damping, _MIN_DAMPING * biggest)
        for _ in range(_TRIES):
            delta = _damped(svd, r, damping)
            delta *= _capped(delta, column, lengths)
            _stepped(poses, before, delta, column, lengths)
            trial = _errors(active, poses, tol)
            if float(trial @ trial) < size * (1.0 - 1.0e-12):
                r, moved = trial, moved + delta
                damping /= 3.0
                break
            damping = max(4.0 * damping, _MIN_DAMPING * biggest)
        else:
            poses.update(before)
            break
    return r, moved


def _polish(active: Sequence[Link], poses: dict[str, np.ndarray], column: Mapping[str, int],
            lengths: Mapping[str, float], tol: Tolerance, moved: np.ndarray, r: np.ndarray) -> np.ndarray:
    """Take the closed loop back towards where it started (``moved`` is the motion since) along
    what its relations leave free.

    Each round moves against the motion made so far, projected onto the Jacobian's null
    space (motions that keep every relation, to first order), then settles back onto the
    relations; kept while the motion from the start shrinks and the loop stays closed.
    A few rounds undo a turn the steps made about a free axis (two blocks turned together
    about a pin one of them is on), which no relation asked for.
    """
    for _ in range(_POLISH_ROUNDS):
        J = _jacobian(active, poses, column, lengths, tol)
        if J.shape[0] < J.shape[1]:  # fewer rows than motions: padded, so that Vt spans them all
            J = np.vstack((J, np.zeros((J.shape[1] - J.shape[0], J.shape[1]))))
        _, sigma, Vt = np.linalg.svd(J, full_matrices=False)
        rank = int(np.sum(sigma > _RCOND * (sigma[0] if sigma.size else 0.0)))
        free_space = Vt[rank:]
        back = -(free_space.T @ (free_space @ moved))
        if float(np.linalg.norm(back)) <= tol.linear:
            break
        before = {u: poses[u] for u in column}
        _stepped(poses, before, back, column, lengths)
        trial, trial_moved = _settle(active, poses, column, lengths, tol, MAX_STEPS, moved + back)
        if float(np.max(np.abs(trial))) >= _CLOSED or float(trial_moved @ trial_moved) >= float(moved @ moved):
            poses.update(before)
            break
        r, moved = trial, trial_moved
    return r
