"""The task-level drivers: move, establish-against, insert, screw, break (paper sections 5, 8).

- :func:`run_task` -- carry out one task (:mod:`kr.model.tasks`: :class:`~kr.model.tasks.Move`,
  :class:`~kr.model.tasks.EstablishAgainst`, :class:`~kr.model.tasks.Insert`,
  :class:`~kr.model.tasks.Screw`, :class:`~kr.model.tasks.Break`; dispatched on the class) on a knowledge base,
  completely or not at all: an :class:`Outcome` saying done (with the motions sent) or
  refused (with the reason); a refused task changes nothing (one frame-system
  transaction, rolled back).
- :class:`Motion` -- one world-frame rigid motion of listed bodies, as the
  manipulator-level program records it: the end pose's matrix and, for a written
  rotation, the path (every turn, the way written).
- :func:`describe_motion` -- a motion as text for people: no rounding noise, no turn
  that is zero within the tolerance; :func:`describe_path` the same for a path.
- :func:`move_paths` -- the paths of a ``move``: a written ``rotate`` as written.
- :func:`screw_path` -- the path of a ``screw``: the right-hand helix, every turn.
- :class:`~kr.errors.RefusedError` -- raised inside a task to refuse it; the reason names what blocks.

How a motion ``M`` (world frame, ``new body2world = M @ old``) is carried out
(paper 8.2): the body's attached group tries first, then the cooperative order's sets,
fewest bodies first. Each set's relations with bodies outside it are simplified (the
knowledge base's rule set) into what the set may do; :func:`kr.motion.feasibility.split_motion`
takes the share of what is left that the set can do (rotation only about an allowed
axis at its place, translation in the allowed directions), and the set moves by it.
The search ends when nothing is left, or refuses when the order is exhausted (bounded by
:data:`MAX_SETS`). A ``move`` with ``with`` searches nothing: the set it names (with
what is attached to it) moves as one rigid body, by the whole motion or not at all.
A move written as a ``rotate`` is carried out as written: the path ``exp(t xi)`` of its
twist, however many turns and whichever way (:func:`kr.motion.feasibility.split_path`),
swept along the whole path; other motions take the screw of their end pose (at most half
a turn). Stationary bodies never move. Afterwards every relation of every moved body
must still hold (the loop equation, with range of motion: faces overlapping,
insertion depths within hole and shaft, joints within their limits) and no moved body
may interpenetrate a body it is not related to; otherwise the task is refused. A joint's
value follows the path (:func:`kr.kb.joints.advance_joints`, every turn counted), so a
turn past a limit is refused, naming the joint and the limit, however it ends.

establish-against and insert compute the minimal motion (:mod:`kr.motion.establish`), carry it
out, and iterate (paper Fig. 15, 16): when the motion also carried the other body, the
relation may still not hold; the motion still needed is computed again and compared with
the previous one, both measured at the moving feature (:func:`kr.motion.establish.is_progress`:
angle first, then distance); no progress means refusal. Then the new relation is added,
checked against the poses (the loop equation) first, and its demons map it to
constraints. establish-against first asks whether the body's own group may make the
least motion; if not (or always, on a thread, whose motion is the helix however far),
it solves the group's own family for one that does
(:func:`kr.motion.establish.against_within`: the angle about an RL axis, the turn along
a thread, ...) and carries that path out, turns kept; only when there is none, or it is
blocked, is the least motion tried with neighbours, and a refusal says both.
``screw`` turns the moving side of an existing thread along its helix (positive turns
advance it onto the other side). ``break`` removes a relation; nothing else ever does. An insert whose
``moving`` is ``"hole"`` moves the hole's body (and all that moves with it) onto the
shaft by the inverse of the shaft's motion: the same relative pose, the shaft staying.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from kr.dof.constraints import NAMED_DOF, Constraint
from kr.dof.twists import constraint_from_twists, exact_basis
from kr.errors import RefusedError
from kr.geometry.collision import Solid, penetrations, solid_from_object
from kr.geometry.formatting import measure_text, number_text, rounded, vector_text
from kr.geometry.gears import COUPLINGS
from kr.geometry.tolerance import DEFAULT, ROUNDING, Tolerance
from kr.geometry.transforms import axis_angle_point_from_transform, invert_transform
from kr.kb.contact_graph import joined_pairs
from kr.kb.domain import group_members, is_joint, relation_kind, world_constraints
from kr.kb.joints import advance_joints, joint_text
from kr.kb.knowledge_base import KnowledgeBase
from kr.kb.trains import driven_twists, train_of
from kr.model.assembly import ObjectModel, Relation
from kr.model.tasks import Break, EstablishAgainst, Insert, Move, Screw, Task
from kr.motion.establish import against_motion, against_within, insert_motion, is_progress, motion_measure
from kr.motion.feasibility import is_feasible, is_path_feasible, split_path, transform_from_twist, twist_from_transform

__all__ = ["Motion", "Outcome", "run_task", "describe_motion", "describe_path", "move_paths", "screw_path", "MAX_SETS",
           "MAX_ITERATIONS", "SEARCH_RADIUS", "SWEEP_SAMPLES", "MAX_SWEEP_SAMPLES"]

#: How many cooperative sets a motion may try before it is refused.
MAX_SETS = 64
#: How far (in contacts) from the body the cooperative search looks; sets have at most
#: one node more than this.
SEARCH_RADIUS = 6
#: How many poses along each motion are tested for passing through another body, at the
#: least and at the most (in between: steps of half the smallest half-extent moving). A
#: motion that would need more is refused, naming the body: a 10-unit block may go
#: 160,000 units in one sweep, a pin of radius 1 32,000. Poses where no other body is
#: within reach are skipped, so the bound is on the work near other bodies: at most
#: about a second or two of pair tests.
SWEEP_SAMPLES = 16
MAX_SWEEP_SAMPLES = 65536
#: The margin by which a skip between sweep poses falls short of the gap it spans
#: (relative): far above the rounding of the distances, so no pose in reach is skipped.
_SKIP_SLACK = 1.0e-9
#: How many times establish-against and insert recompute the motion (Fig. 15, 16).
MAX_ITERATIONS = 8


@dataclass(frozen=True)
class Motion:
    """One world-frame rigid motion applied to every body in ``bodies`` (new pose = matrix @ old).

    ``path``, when given, is the twist the bodies followed (``exp(t path)``, ``t`` from 0
    to 1; ``matrix`` is ``exp(path)``): a written rotation keeps its turns and its way
    there, shown about ``axis`` (the written direction; the angle's sign follows it).
    Without it the motion is the screw of ``matrix``, at most half a turn.
    """

    bodies: tuple[str, ...]
    matrix: np.ndarray
    path: np.ndarray | None = field(default=None, compare=False)
    axis: tuple[float, float, float] | None = field(default=None, compare=False)

    def screw(self) -> tuple[np.ndarray | None, float, np.ndarray | None, np.ndarray]:
        """(axis, signed angle in radians, point, translation along the axis), as the motion was made."""
        if self.path is None:
            # A turn of rounding noise (a pose written with rpy 90) would put the screw's
            # axis 1e17 away and its translation to nothing: it counts as none.
            s = axis_angle_point_from_transform(self.matrix, _NOISE)
            return s.axis, s.angle, s.point, s.translation
        if float(np.linalg.norm(self.path[:3])) < _NOISE.angular:
            return None, 0.0, None, self.matrix[:3, 3].copy()
        return _path_screw(self.path, self.axis)

    def to_json(self) -> dict[str, object]:
        """The ``kr run --json`` form: rotate ``angle`` degrees about ``axis`` through ``point``, then translate.

        ``angle`` is signed, about ``axis`` as the task wrote it, and may exceed a turn;
        ``turns`` is ``angle / 360``. Numbers are :func:`~kr.geometry.formatting.rounded`:
        rounding noise dropped, nothing measurable lost.
        """
        axis, angle, point, translation = self.screw()
        degrees = float(np.degrees(angle))
        return {"bodies": list(self.bodies), "translation": [rounded(x) for x in translation],
                "axis": None if axis is None else [rounded(x) for x in axis], "angle": rounded(degrees),
                "point": None if point is None else [rounded(x) for x in point], "turns": rounded(degrees / 360.0)}

    def describe(self, tol: Tolerance = DEFAULT) -> str:
        """The motion as short text (:func:`describe_path` or :func:`describe_motion`)."""
        if self.path is None:
            return describe_motion(self.matrix, tol)
        return describe_path(self.path, tol, self.axis)


#: The tolerance of rounding noise: a turn within it is no turn (a path is then its end
#: pose, a motion a translation).
_NOISE = Tolerance(linear=ROUNDING, angular=ROUNDING)


def _path_screw(xi: np.ndarray, axis_hint: ArrayLike | None = None
                ) -> tuple[np.ndarray | None, float, np.ndarray | None, np.ndarray]:
    """(axis, signed angle, point nearest the origin, translation along the axis) of a twist."""
    w, v = xi[:3], xi[3:]
    angle = float(np.linalg.norm(w))
    if angle == 0.0:
        return None, 0.0, None, v.copy()
    a = w / angle
    point = np.cross(a, v) / angle
    translation = float(np.dot(v, a)) * a
    if axis_hint is not None and float(np.dot(a, np.asarray(axis_hint, dtype=np.float64))) < 0.0:
        a, angle = -a, -angle
    return a, angle, point, translation


@dataclass(frozen=True)
class Outcome:
    """What became of one task: ``status`` ``done`` or ``refused``; ``reason`` for a refusal."""

    index: int
    op: str
    status: str
    reason: str | None
    motions: tuple[Motion, ...] = ()

    def to_json(self) -> dict[str, object]:
        """The ``kr run --json`` form of one task."""
        return {"index": self.index, "op": self.op, "status": self.status, "reason": self.reason,
                "motions": [m.to_json() for m in self.motions]}


def describe_motion(M: np.ndarray, tol: Tolerance = DEFAULT) -> str:
    """A motion as short text: the turn (degrees about an axis through a point) and the translation.

    Numbers are shown to the tolerance (lengths to ``tol.linear``, directions and angles
    to ``tol.angular``); a turn of at most ``tol.angular`` or a translation of at most
    ``tol.linear`` is not shown, being none within the tolerance.

    Example
    -------
    >>> from kr.geometry.transforms import transform_from_xyz_rpy
    >>> describe_motion(transform_from_xyz_rpy([21.000000000000025, 0, 0], [2.8e-16, 0, 0]))
    'translate (21, 0, 0)'
    """
    screw = axis_angle_point_from_transform(M, tol)
    angular = float(np.degrees(tol.angular))
    parts = []
    if screw.axis is not None and screw.point is not None:
        parts.append(f"turn {number_text(float(np.degrees(screw.angle)), angular)} deg about "
                     f"{vector_text(screw.axis, tol.angular)} through {vector_text(screw.point, tol.linear)}")
    if float(np.linalg.norm(screw.translation)) > tol.linear:
        parts.append(f"translate {vector_text(screw.translation, tol.linear)}")
    return ", then ".join(parts) or "no motion"


def describe_path(xi: ArrayLike, tol: Tolerance = DEFAULT, axis: ArrayLike | None = None) -> str:
    """A path (a twist, any number of turns) as short text: the signed turn about ``axis``'s way, then the slide.

    Example
    -------
    >>> describe_path(-2 * np.pi * np.r_[0, 0, 1, 0, -100, 0], axis=(0, 0, 1))
    'turn -360 deg about (0, 0, 1) through (100, 0, 0)'
    """
    x = np.asarray(xi, dtype=np.float64).reshape(6)
    turn = float(np.linalg.norm(x[:3]))
    if turn <= tol.angular or (axis is None and turn <= math.pi):
        return describe_motion(transform_from_twist(x), tol)  # no turn to keep, or no way to say
    a, angle, point, translation = _path_screw(x, axis)
    parts = []
    if a is not None and point is not None and abs(angle) > tol.angular:
        parts.append(f"turn {number_text(float(np.degrees(angle)), float(np.degrees(tol.angular)))} deg about "
                     f"{vector_text(a, tol.angular)} through {vector_text(point, tol.linear)}")
    if float(np.linalg.norm(translation)) > tol.linear:
        parts.append(f"translate {vector_text(translation, tol.linear)}")
    return ", then ".join(parts) or "no motion"


def move_paths(axis: ArrayLike, angle: float, about: ArrayLike = (0.0, 0.0, 0.0),
               xyz: ArrayLike = (0.0, 0.0, 0.0), tol: Tolerance = DEFAULT) -> list[np.ndarray]:
    """The paths (twists, in order) of ``rotate: {axis, angle, about}, xyz`` as written; ``angle`` in degrees.

    One screw when it can be: the turn about the written axis through ``about``, every
    turn and the written way, with the slide when ``xyz`` lies along the axis, else about
    the screw axis of the end pose (same direction, same angle). Only whole turns with a
    slide across the axis are two paths: the turn, then the slide.
    """
    a = np.asarray(axis, dtype=np.float64)
    a = a / float(np.linalg.norm(a))
    theta = float(np.radians(angle))
    p = np.asarray(about, dtype=np.float64)
    t = np.asarray(xyz, dtype=np.float64)
    w = theta * a
    across = t - float(np.dot(t, a)) * a
    if float(np.linalg.norm(across)) <= tol.linear:
        return [np.r_[w, np.cross(p, w) + t]]
    end = transform_from_twist(np.r_[w, np.cross(p, w)])
    end[:3, 3] += t
    screw = axis_angle_point_from_transform(end, tol)
    if screw.axis is None or screw.point is None:  # whole turns, then a slide across the axis
        return [np.r_[w, np.cross(p, w)], np.r_[np.zeros(3), t]]
    return [np.r_[w, np.cross(screw.point, w) + screw.translation]]


# ---------------------------------------------------------------------- the task loop


def run_task(kb: KnowledgeBase, task: Task, index: int = 0) -> Outcome:
    """Carry out ``task`` completely, or refuse it and leave the knowledge base as it was."""
    try:
        with kb.net.transaction():
            motions = _carry_out(_Driver(kb), task)
    except RefusedError as err:
        return Outcome(index, task.op, "refused", str(err))
    return Outcome(index, task.op, "done", None, tuple(motions))


class _Driver:
    """One task's work on a knowledge base: poses, feasibility, checks."""

    def __init__(self, kb: KnowledgeBase) -> None:
        self.kb = kb
        self.net = kb.net
        self.tol = kb.model.tolerance
        self.moved: set[str] = set()
        #: Pairs of bodies a fit being made will relate (their solids overlap by design).
        self.pending_fits: set[frozenset[str]] = set()
        #: The written direction of the turn being carried out (shown with its sign).
        self.axis: tuple[float, float, float] | None = None

    # -- moving --------------------------------------------------------------------
    def candidates(self, body: str) -> Iterator[frozenset[str]]:
        """The sets to try moving ``body`` with: its own group, then the cooperative order."""
        own = group_members(self.net, (body,))
        yield own
        seen = {own}
        for bodies in self.kb.cooperative_order(body, max_size=SEARCH_RADIUS + 1, limit=MAX_SETS,
                                                radius=SEARCH_RADIUS):
            members = group_members(self.net, (*bodies, body))
            if members not in seen:
                seen.add(members)
                yield members

    def allowed(self, members: frozenset[str]) -> tuple[Constraint, np.ndarray | Constraint]:
        """What ``members`` may do together: the rule set's answer, and the space to split with."""
        result = self.kb.dof(tuple(sorted(members)), trace=False).result
        if result.code in NAMED_DOF and result.code != "STATIONARY":
            return result, result
        # A rule set that cannot name the answer: use the exact intersection itself.
        constraints = world_constraints(self.net, members)
        return result, exact_basis(constraints, self.tol)

    def own_motion(self, body: str) -> Constraint | None:
        """What ``body``'s own group may do, named (the exact intersection when the rule set cannot name it)."""
        result, space = self.allowed(group_members(self.net, (body,)))
        if isinstance(space, Constraint):
            return result
        if self.net.get1(body, "stationary"):
            return None
        named = constraint_from_twists(space, self.tol)
        return named if named.code in NAMED_DOF else None

    def carry_out(self, body: str, M: np.ndarray, what: str, path: np.ndarray | None = None,
                  axis: tuple[float, float, float] | None = None,
                  members: frozenset[str] | None = None) -> list[Motion]:
        """Move ``body`` by ``M``, with neighbours when it cannot alone; :class:`RefusedError` if no set can.

        ``path`` (a twist with ``exp(path) = M``) is the way to go, every turn kept, and
        ``axis`` the written direction of its turn; without it, the screw of ``M``.
        ``members`` (holding ``body``) is the one set to move, as one rigid body, instead
        of the cooperative search's: the whole motion, or a refusal.
        """
        xi = twist_from_transform(M) if path is None else np.asarray(path, dtype=np.float64)
        if self.is_still(xi):
            return []
        self.axis = axis
        motions: list[Motion] = []
        rest = xi
        first_result: Constraint | None = None
        tried = 0
        out_of_range: str | None = None
        fixed = members
        for members in self.candidates(body) if fixed is None else iter((fixed,)):
            tried += 1
            result, space = self.allowed(members)
            if first_result is None:
                first_result = result
            if result.code == "STATIONARY":
                continue
            about = self.kb.pose(body)[:3, 3]
            parts, left = split_path(rest, space, self.tol, about=about)
            shares = [p for p in parts if not self.is_still(p)]
            if shares:
                try:
                    # Free by the constraints, but maybe not by the range of motion (a face
                    # slid off its partner): then undo this share and let a larger set try.
                    with self.net.transaction():
                        swept = []
                        for share in shares:
                            swept.append((share, {name: self.kb.pose(name) for name in members}))
                            advance_joints(self.net, self.joints_of(members), members, share)
                            self.apply(members, transform_from_twist(share))
                        self.check_relations(members)  # first: cheaper, and it bounds a long screw
                        for share, starts in swept:
                            self.check_sweep(members, share, starts)
                except RefusedError as err:
                    out_of_range = out_of_range or str(err)
                    continue
                self.moved.update(members)
                motions.extend(Motion(tuple(sorted(members)), transform_from_twist(share),
                                      None if path is None else share, axis) for share in shares)
            rest = left
            if self.is_still(rest):
                return motions
            if tried == 1 and fixed is None:
                # nothing done yet: the whole motion as asked (``rest`` is it, up to rounding)
                geared = self.geared(body, rest if motions else xi, path is not None, axis)
                if isinstance(geared, str):
                    out_of_range = out_of_range or geared
                elif geared is not None:
                    return motions + geared
        raise RefusedError(self.blocked_reason(body, xi, rest, what, first_result, tried, out_of_range, fixed))

    def geared(self, body: str, xi: np.ndarray, as_path: bool, axis: tuple[float, float, float] | None
               ) -> list[Motion] | str | None:
        """``body``'s group moving by ``xi`` and the units its gears and belts couple turning with it, or None.

        Each unit of the train moves by its own twist (:func:`kr.kb.trains.driven_twists`:
        the least motion of the others that lets ``body`` do ``xi``), the whole way or not
        at all; the joints they turn follow, then the relations and the sweep are checked
        as for one set. None when the train cannot, or when ``body`` has no gear or belt;
        the reason when the relations would let the train move but a limit, a relation's
        range or a collision stops it.
        """
        units = train_of(self.net, body)
        if len(units) < 2:
            return None
        twists = driven_twists(self.net, units, xi)
        if twists is None:
            return None
        moving = [(unit, twist) for unit, twist in zip(units, twists, strict=True) if not self.is_still(twist)]
        try:
            with self.net.transaction():
                starts = []
                for unit, twist in moving:
                    starts.append({name: self.kb.pose(name) for name in unit})
                    advance_joints(self.net, self.joints_of(unit), unit, twist)
                    self.apply(unit, transform_from_twist(twist))
                self.check_relations(frozenset().union(*(unit for unit, _ in moving)))
                for (unit, twist), start in zip(moving, starts, strict=True):
                    self.check_sweep(unit, twist, start)
        except RefusedError as err:
            return str(err)
        for unit, _ in moving:
            self.moved.update(unit)
        return [Motion(tuple(sorted(unit)), transform_from_twist(twist), twist if as_path else None,
                       axis if unit == units[0] else None) for unit, twist in moving]

    def blocked_reason(self, body: str, xi: np.ndarray, rest: np.ndarray, what: str,
                       result: Constraint | None, tried: int, out_of_range: str | None,
                       fixed: frozenset[str] | None = None) -> str:
        """Why ``M`` cannot be done: a stationary body, or the relations that forbid what is left.

        ``fixed`` is the one set that was to move (a move ``with``), in place of ``body``'s group.
        """
        members = group_members(self.net, (body,)) if fixed is None else fixed
        stationary = [m for m in sorted(members) if self.net.get1(m, "stationary")]
        if stationary:
            whose = "is" if stationary == [body] else f"moves with {', '.join(stationary)}, which is"
            return f"{what} needs {self.describe(xi)}, but {body} {whose} stationary"
        blockers = [c.source for c in world_constraints(self.net, members)
                    if c.code != "FREE" and c.source is not None and not self.allows(rest, c)]
        if out_of_range:  # a set could do it, but a joint's limit stops it: that, not the relations, is why
            return f"{what} needs {self.describe(xi)}, but {out_of_range}"
        code = result.code if result is not None else "?"
        names = ", ".join(dict.fromkeys(blockers)) or "the relations of its neighbours"
        if fixed is not None:
            return (f"{what} needs {self.describe(xi)}; {', '.join(sorted(fixed))} can do only {code} together, "
                    f"not {self.describe(rest)}; blocked by {names}")
        if tried > 1:
            help_ = f"none of the {tried - 1} sets of neighbours tried with it can do {self.describe(rest)}"
        else:
            help_ = f"no neighbour can move with it to do {self.describe(rest)}"
        return f"{what} needs {self.describe(xi)}; {body} can do only {code} alone, and {help_}; blocked by {names}"

    def apply(self, members: frozenset[str], M: np.ndarray) -> None:
        """Move every member by ``M`` (new pose = ``M`` @ old)."""
        for name in sorted(members):
            pose = M @ np.array(self.net.get1(name, "pose"), dtype=np.float64)
            self.net.set(name, "pose", [tuple(tuple(float(x) for x in row) for row in pose)])

    def joints_of(self, members: frozenset[str]) -> list[str]:
        """The joints between ``members`` and the bodies that stay: those a motion of the set turns or slides."""
        found = dict.fromkeys(rel for body in sorted(members) for rel in self.kb.relations_of(body)
                              if is_joint(self.net, rel))
        return [rel for rel in found if sum(b in members for b in self.net.get(rel, "bodies")) == 1]

    def allows(self, xi: np.ndarray, c: Constraint) -> bool:
        """Does ``c`` allow the path ``xi`` (at most half a turn: its end pose)?"""
        if float(np.linalg.norm(xi[:3])) > math.pi:
            return is_path_feasible(xi, c, self.tol)
        return is_feasible(transform_from_twist(xi), c, self.tol)

    def describe(self, xi: np.ndarray) -> str:
        """The path ``xi`` as text, to the file's tolerance, its turn the way written (``self.axis``)."""
        return describe_path(xi, self.tol, self.axis)

    def is_identity(self, M: np.ndarray) -> bool:
        screw = axis_angle_point_from_transform(M, self.tol)
        return screw.axis is None and float(np.linalg.norm(screw.translation)) <= self.tol.linear

    def is_still(self, xi: np.ndarray) -> bool:
        """No motion: no turn (not even a whole one) and no slide, within the tolerance."""
        return float(np.linalg.norm(xi[:3])) <= self.tol.angular and self.is_identity(transform_from_twist(xi))

    # -- checking ------------------------------------------------------------------
    def check_relations(self, bodies: frozenset[str] | set[str] | None = None) -> None:
        """Every relation of the moved bodies (or ``bodies``) still holds: loop equation, range of motion."""
        for rel in dict.fromkeys(r for body in sorted(self.moved if bodies is None else bodies)
                                 for r in self.kb.relations_of(body)):
            misses = self.kb.relation_misses(rel)
            if misses and is_joint(self.net, rel):
                raise RefusedError(f"the motion would take the {joint_text(self.net, rel)} out of its range: "
                                   + "; ".join(misses))
            if misses:
                raise RefusedError(f"the motion would break {rel}: " + "; ".join(misses))

    def check_sweep(self, members: frozenset[str], xi: np.ndarray, starts: dict[str, np.ndarray]) -> None:
        """No member passes into a body on its way (sampled along the path ``exp(t xi)``, every turn).

        The poses ``exp(t xi)``, ``t = k / count``, are tested at enough values of ``t``
        that no point of a moving body goes further between two than half its smallest
        half-extent (at least :data:`SWEEP_SAMPLES`; a sweep that would need more than
        :data:`MAX_SWEEP_SAMPLES` is refused, see :meth:`samples`); the bodies that do not
        move in this share stay where they are. A turn of more than one turn that does not
        slide passes the same poses again: one turn is tested. A pair is refused when it
        interpenetrates deeper than it did at the start of the share (so a shaft whose fit
        was broken may be drawn out); pairs in a fit (made or being made) are not tested
        against each other (other bodies are, with their holes cut out); faces in contact
        touch, which is allowed.

        Which bodies a member may meet is asked once for the whole path, of the
        knowledge base's grid of bounding spheres (bodies far away are never looked at);
        between poses where none of them is within reach, the poses where none can be
        yet are skipped (each member's centre moves at most its share of the path's
        length a step), so a long way through free space costs a few poses, not all.
        """
        moving = sorted(n for n in members if not self.kb.model.objects[n].is_assembly)
        if not moving:
            return
        exempt = self.fitted(moving) | {frozenset((a, b)) for a in moving for b in moving}
        names, _ = self.kb.primitive_radii()
        solids0 = {m: solid_from_object(self.kb.model.objects[m], starts[m]) for m in moving}
        start_depth: dict[tuple[str, str], float] = {}
        swept = xi
        turn = float(np.linalg.norm(xi[:3]))
        if turn > 2.0 * math.pi and float(np.linalg.norm(_path_screw(xi)[3])) <= self.tol.linear:
            swept = xi * (2.0 * math.pi / turn)
        count = self.samples(swept, starts, moving)
        neighbours = {m: self.neighbours(m, swept, count, starts[m], exempt) for m in moving}
        # The bodies that do not move keep their solids for the whole sweep.
        staying: dict[str, Solid] = {}

        def solid_of(name: str) -> Solid:
            if name not in staying:
                staying[name] = self.solid(name)
            return staying[name]

        increment = transform_from_twist(swept / count)
        step = np.eye(4)
        k = 0  # the pose ``step`` is at
        k_next = 1
        while k_next <= count:
            # One product a pose, or a fresh one after a skip; the last is exact, so the
            # end pose is the motion's own.
            if k_next == count:
                step = transform_from_twist(swept)
            elif k_next == k + 1:
                step = step @ increment
            else:
                step = transform_from_twist(swept * (k_next / count))
            k = k_next
            t = k / count
            skip = math.inf
            for m in moving:
                pose = step @ starts[m]
                candidates, their_centres, their_reach, speed = neighbours[m]
                if not len(candidates):
                    continue
                gaps = np.linalg.norm(their_centres - pose[:3, 3], axis=1) - their_reach
                close = candidates[gaps <= 0.0]
                if not len(close):
                    skip = min(skip, _poses_to_skip(float(gaps.min()), speed))
                    continue
                skip = 0.0
                others = [names[j] for j in close.tolist()]
                solid = solid_from_object(self.kb.model.objects[m], pose)
                depths = penetrations([solid] * len(others), [solid_of(o) for o in others])
                for other, depth in zip(others, depths, strict=True):
                    if depth <= self.tol.linear:
                        continue
                    key = (m, other)
                    if key not in start_depth:
                        start_depth[key] = float(penetrations([solids0[m]], [solid_of(other)])[0])
                    if depth > start_depth[key] + self.tol.linear:
                        where = "on the way" if t < 1.0 or swept is not xi else "at the end"
                        _, angle, _, _ = _path_screw(swept, self.axis)
                        turned = "" if abs(angle) <= self.tol.angular else \
                            f"turned {number_text(float(np.degrees(t * angle)), 0.1)} deg, "
                        raise RefusedError(f"the motion would make {m} interpenetrate {other} by "
                                           f"{number_text(depth, self.tol.linear)} {where}"
                                           f" ({turned}{t * _turn_share(swept, xi):.0%} of {self.describe(xi)})")
            k_next = k + 1 if skip < 1.0 else (count + 1 if skip > count else k + math.ceil(skip))

    def neighbours(self, m: str, swept: np.ndarray, count: int, start: np.ndarray, exempt: set[frozenset[str]]
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        """The bodies ``m`` can come near anywhere on the path ``exp(t swept)`` from ``start``, found once.

        Returns their rows, centres and reach (their radius, ``m``'s and the tolerance:
        a pose tests a pair whose centres are no further apart), and how far ``m``'s
        centre moves at most between two of the ``count`` steps. A helix of many turns
        passes the same neighbours again, and the rest of the assembly is far: the grid is
        asked for the spheres within the arc, or the circle's chord, plus the slide, of
        ``m``'s sphere.
        """
        names, reach = self.kb.primitive_radii()
        i = self.kb.primitive_index()[m]
        axis, angle, point, slide = _path_screw(swept)
        centre = start[:3, 3]
        off = _off_axis(centre, axis, point)
        wander = float(np.linalg.norm(slide)) + min(abs(angle), 2.0) * off
        rows = _broad_phase_near(self.kb, centre, wander + float(reach[i]) + self.tol.linear)
        rows = np.array([j for j in rows.tolist() if frozenset((m, names[j])) not in exempt], dtype=np.intp)
        centres = self.kb.primitive_centres()[rows]
        speed = (float(np.linalg.norm(slide)) + abs(angle) * off) / count * (1.0 + _SKIP_SLACK)
        return rows, centres, reach[rows] + reach[i] + self.tol.linear, speed

    def samples(self, xi: np.ndarray, starts: dict[str, np.ndarray], moving: list[str]) -> int:
        """How many poses to test along ``exp(t xi)``: steps no longer than half the smallest half-extent.

        At least :data:`SWEEP_SAMPLES`. A path that would need more than
        :data:`MAX_SWEEP_SAMPLES` poses is refused, naming the thinnest moving body:
        testing fewer could step over a body without seeing it. So is one whose length
        or step is not a positive finite number (inputs the loader refuses: a way of
        1e308, a body 1e-320 thick); the count is always a finite, bounded number.
        """
        axis, angle, point, translation = _path_screw(xi)
        _, reach = self.kb.primitive_radii()
        index = self.kb.primitive_index()
        slide = float(np.linalg.norm(translation))
        ways = [slide + (0.0 if axis is None else
                         abs(angle) * (_off_axis(starts[m][:3, 3], axis, point) + float(reach[index[m]])))
                for m in moving]
        travel = max(ways)
        finest, thinnest = min((_half_extent(self.kb.model.objects[m]) / 2.0, m) for m in moving)
        finite = finest > 0.0 and all(math.isfinite(w) for w in ways)
        needed = travel / finest if finite else math.inf
        if not needed <= MAX_SWEEP_SAMPLES:
            raise RefusedError(f"{thinnest} would have to be tested at more than {MAX_SWEEP_SAMPLES} poses on its way "
                               f"({measure_text(travel, self.tol.linear)} long, in steps of at most "
                               f"{measure_text(finest)}: half its smallest half-extent)")
        return max(SWEEP_SAMPLES, math.ceil(needed))

    def fitted(self, bodies: list[str]) -> set[frozenset[str]]:
        """Pairs of bodies in a fit, thread (made, or being made), joint, gear or belt: their solids overlap
        (or touch at the joint, or mesh) by design."""
        pairs = set(self.pending_fits) | joined_pairs(self.net, self.kb.model, bodies)
        for body in bodies:
            for rel in self.kb.relations_of(body):
                if relation_kind(self.net, rel) in ("fit", "thread", *COUPLINGS):
                    a, b = self.net.get(rel, "bodies")
                    pairs.add(frozenset((a, b)))
        return pairs

    def solid(self, name: str) -> Solid:
        return solid_from_object(self.kb.model.objects[name], self.kb.pose(name))

    def finish(self) -> None:
        """The last word: every relation of every moved body holds (each share was also swept)."""
        self.check_relations()

    # -- establishing ----------------------------------------------------------------
    def establish(self, first: str, second: str, motion: Callable[[], np.ndarray], what: str) -> list[Motion]:
        """Move ``first``'s body by ``motion()`` until none is needed, iterating while it makes progress."""
        body = first.split(".")[0]
        if self.kb.model.feature(first).kind in ("shaft", "hole"):
            self.pending_fits.add(frozenset((body, second.split(".")[0])))
        motions: list[Motion] = []
        previous = None
        for attempt in range(MAX_ITERATIONS + 1):
            M = motion()
            if self.is_identity(M):
                break
            if attempt == MAX_ITERATIONS:
                raise RefusedError(f"{what}: the relation still does not hold after {MAX_ITERATIONS} tries")
            # The size of the motion still needed, measured at the moving feature (the
            # tip of a shaft, the centre of a face): angle first, then distance.
            size = motion_measure(M, about=self.kb.placed(first).origin)
            if previous is not None and not is_progress(previous, size, self.tol):
                other = second.split(".")[0]
                how = "is attached to it" if other in group_members(self.net, (body,)) else "moved with it"
                away = number_text(size[0], self.tol.linear)
                off = number_text(float(np.degrees(size[1])), float(np.degrees(self.tol.angular)))
                raise RefusedError(f"{what}: no progress: moving {body} also moves {other}, which {how} "
                                   f"(still {away} away and {off} deg off), so the "
                                   "relation cannot be established under the existing relations")
            previous = size
            motions.extend(self.carry_out(body, M, what))
        self.finish()
        return motions


def _broad_phase_near(kb: KnowledgeBase, point: np.ndarray, distance: float) -> np.ndarray:
    """The rows of the primitives whose bounding spheres come within ``distance`` of ``point``, from the grid."""
    return kb.primitives_near(point, distance)


def _poses_to_skip(gap: float, speed: float) -> float:
    """How many poses after this one cannot bring a sphere ``gap`` away within reach (a centre moves ``speed`` a pose).

    Short of the gap by :data:`_SKIP_SLACK`; the reach holds the tolerance, so a pose
    rounding might wrongly skip is one where no pair could interpenetrate beyond it.
    """
    return gap * (1.0 - _SKIP_SLACK) / speed if speed > 0.0 else math.inf


def _off_axis(p: np.ndarray, axis: np.ndarray | None, point: np.ndarray | None) -> float:
    """How far ``p`` is from the line through ``point`` along ``axis`` (0 with no axis)."""
    if axis is None or point is None:
        return 0.0
    offset = p - point
    return float(np.linalg.norm(offset - np.dot(offset, axis) * axis))


def _turn_share(swept: np.ndarray, xi: np.ndarray) -> float:
    """How much of the path ``xi`` the swept path ``swept`` (a part of it) is."""
    whole = float(np.linalg.norm(xi))
    return 1.0 if whole == 0.0 else float(np.linalg.norm(swept)) / whole


def _half_extent(obj: ObjectModel) -> float:
    """The smallest half-extent of a block, cylinder or sphere (how far it may step between two sweep samples)."""
    if obj.size is not None:
        return min(obj.size) / 2.0
    if obj.radius is not None and obj.length is not None:
        return min(obj.radius, obj.length / 2.0)
    if obj.radius is not None:
        return float(obj.radius)
    raise ValueError(f"expected a block, a cylinder or a sphere, got {obj.name} ({obj.shape})")


def _carry_out(d: _Driver, task: Task) -> list[Motion]:
    """The motions of ``task``, by its class; :class:`RefusedError` when it cannot be done."""
    match task:
        case Move():
            return _move(d, task)
        case EstablishAgainst():
            return _establish_against(d, task)
        case Insert():
            return _insert(d, task)
        case Screw():
            return _screw(d, task)
        case Break():
            return _break(d, task)
    raise TypeError(f"expected a Move, EstablishAgainst, Insert, Screw or Break task, got {type(task).__name__}")


def _move(d: _Driver, task: Move) -> list[Motion]:
    """Move the object, with neighbours as the cooperative search finds them; with ``with``, exactly
    that set (and what is attached to it) as one rigid body, or a refusal."""
    body = task.object
    what = str(task)
    # The set a move ``with`` names, attached groups and rigid assemblies included.
    members = group_members(d.net, (body, *task.with_)) if task.with_ else None
    written = _written_rotation(task, d.tol)
    if written is not None:
        # As written: every turn, the written way, swept along the whole path.
        paths, axis = written
        motions = []
        for xi in paths:
            motions.extend(d.carry_out(body, transform_from_twist(xi), what, path=xi, axis=axis, members=members))
        d.finish()
        return motions
    if task.by is not None:
        M = task.by
    elif task.to is not None:
        M = task.to @ invert_transform(d.kb.pose(body))
    else:  # not reached: a Move has one of the two
        raise TypeError(f"expected 'by' or 'to' in move {body}, got neither")
    motions = d.carry_out(body, np.asarray(M), what, members=members)
    d.finish()
    return motions


def _written_rotation(task: Move, tol: Tolerance) -> tuple[list[np.ndarray], tuple[float, float, float]] | None:
    """The paths and the written axis of a move ``by: {rotate: ...}``; None for any other move.

    A written form that does not give the move's matrix (a Move built by hand with
    both) is not trusted: the matrix is what is moved by, then.
    """
    rotate = task.written.get("rotate") if task.by is not None and task.written is not None else None
    if rotate is None or task.written is None or task.by is None:
        return None
    x, y, z = (float(v) for v in rotate["axis"])
    paths = move_paths((x, y, z), float(rotate["angle"]), rotate.get("about", (0.0, 0.0, 0.0)),
                       task.written.get("xyz", (0.0, 0.0, 0.0)), tol)
    end = np.eye(4)
    for xi in paths:
        end = transform_from_twist(xi) @ end
    if not np.allclose(end, task.by, atol=tol.linear, rtol=0.0):
        return None
    return paths, (x, y, z)


def _establish_against(d: _Driver, task: EstablishAgainst) -> list[Motion]:
    """The least motion when the body's group can make it; else one it can make (an angle about its RL axis,
    a turn along its thread, ...); else the least motion with neighbours (the cooperative search)."""
    what = f"establish {task.first} against {task.second}"
    if _relation_between(d.kb, task.first, task.second) is not None:
        return []  # it holds already: nothing to do
    body = task.first.split(".")[0]
    allowed = d.own_motion(body)
    tried = None
    if allowed is not None and allowed.code in ("RL", "HEL", "TL", "TLR", "TPR"):
        least = against_motion(d.kb.placed(task.first), d.kb.placed(task.second), d.tol)
        # A thread's whole turns are never skipped: its motion is the helix, however far.
        if allowed.code == "HEL" or not is_feasible(least, allowed, d.tol, about=d.kb.pose(body)[:3, 3]):
            try:
                xi = against_within(d.kb.placed(task.first), d.kb.placed(task.second), allowed, d.tol)
            except RefusedError as err:
                tried = f"{body} may do only {allowed.code} alone: {err}"
            else:
                axis = None if allowed.cv is None else tuple(float(x) for x in allowed.cv)
                try:
                    with d.net.transaction():
                        motions = d.carry_out(body, transform_from_twist(xi), what, path=xi,
                                              axis=None if axis is None else (axis[0], axis[1], axis[2]))
                        d.finish()
                        d.kb.add_relation(Relation("against", task.first, task.second))
                        return motions
                except RefusedError as err:
                    tried = f"{body}'s own motion ({allowed.code}) to do it, {d.describe(xi)}, is refused: {err}"
                    d.moved.clear()
    try:
        motions = d.establish(task.first, task.second,
                              lambda: against_motion(d.kb.placed(task.first), d.kb.placed(task.second), d.tol), what)
    except RefusedError as err:
        raise RefusedError(str(err) if tried is None else f"{err}; and within its own motion: {tried}") from err
    d.kb.add_relation(Relation("against", task.first, task.second))
    return motions


def _insert(d: _Driver, task: Insert) -> list[Motion]:
    hole_moves = task.moving == "hole"
    moving, staying = (task.hole, task.shaft) if hole_moves else (task.shaft, task.hole)
    what = f"insert {task.shaft} into {task.hole}" + (f" ({moving.split('.')[0]} moving onto it)" if hole_moves else "")

    def needed() -> np.ndarray:
        # The least motion of the moving side's body (the hole's turns about its mouth).
        return insert_motion(d.kb.placed(task.shaft), d.kb.placed(task.hole), task.depth, d.tol,
                             clearance=d.kb.model.clearance, moving=task.moving)

    if _relation_between(d.kb, task.shaft, task.hole) is not None:
        # In the hole already: slide it to the depth asked, keeping the fit.
        motions = d.carry_out(moving.split(".")[0], needed(), what)
        d.finish()
        return motions
    motions = d.establish(moving, staying, needed, what)
    if task.pitch is not None:
        d.kb.add_relation(Relation("thread", task.shaft, task.hole, pitch=task.pitch))
    else:
        fit = task.fit or ("key" if d.kb.model.feature(task.hole).profile == "rect" else "circular")
        d.kb.add_relation(Relation("fit", task.shaft, task.hole, fit=fit))
    return motions


def screw_path(axis: ArrayLike, point: ArrayLike, turns: float, pitch: float) -> np.ndarray:
    """The twist of ``turns`` turns along a right-hand helix advancing along ``axis`` through ``point``.

    ``exp(t xi)`` turns ``360 * turns * t`` degrees about ``axis`` (right-hand rule) and
    advances ``turns * pitch * t`` along it; every turn is kept.

    Example
    -------
    >>> xi = screw_path((0, 0, 1), (0, 0, 0), 2, 1.25)
    >>> float(np.degrees(np.linalg.norm(xi[:3]))), float(xi[5])
    (720.0, 2.5)
    """
    a = np.asarray(axis, dtype=np.float64)
    a = a / float(np.linalg.norm(a))
    w = 2.0 * math.pi * float(turns) * a
    return np.r_[w, np.cross(np.asarray(point, dtype=np.float64), w) + float(turns) * float(pitch) * a]


def _screw(d: _Driver, task: Screw) -> list[Motion]:
    """Turn the moving side along the thread: advancing along its own feature's axis (the shaft's into the
    hole, the hole's towards the shaft), right-hand, ``turns`` turns, ``turns * pitch`` along."""
    moving = task.hole if task.moving == "hole" else task.shaft
    what = f"screw {task.shaft} into {task.hole}"
    rel = _relation_between(d.kb, task.shaft, task.hole)
    kind = None if rel is None else relation_kind(d.net, rel)
    if rel is None or kind != "thread":
        how = "no relation joins them" if rel is None else f"they are in {kind} relation {rel}"
        raise RefusedError(f"{what}: expected a thread between {task.shaft} and {task.hole}, but {how}")
    feature = d.kb.placed(moving)
    xi = screw_path(feature.axis, feature.origin, task.turns, float(d.net.get1(rel, "pitch")))
    axis = tuple(float(x) for x in feature.axis)
    motions = d.carry_out(moving.split(".")[0], transform_from_twist(xi), what, path=xi,
                          axis=(axis[0], axis[1], axis[2]))
    d.finish()
    return motions


def _break(d: _Driver, task: Break) -> list[Motion]:
    rel = _relation_between(d.kb, task.first, task.second)
    if rel is None:
        raise RefusedError(f"break {task.first}, {task.second}: no such relation")
    d.kb.remove_relation(rel)
    return []


def _relation_between(kb: KnowledgeBase, a: str, b: str) -> str | None:
    for rel in kb.relations_of(a.split(".")[0]):
        if {kb.net.get1(rel, "first"), kb.net.get1(rel, "second")} == {a, b}:
            return rel
    return None
