"""The range of motion: how far each freedom of a body, or a set moving together, goes, and what stops it (paper 8.4).

Glossary: the *set* is the bodies asked with what moves with them (attached bodies,
parts of assemblies, :func:`kr.kb.domain.group_members`); it moves rigidly and every
other body stays; a *freedom* is one motion its outside relations allow
(:mod:`kr.motion.freedoms`), a *way* one sense of it (``+`` along or right-handed about
its direction, ``-`` the other); a *stop* what ends a way.

- :func:`ranges` -- every freedom of the set, each way's distance and stop
  (:class:`RangeAnswer`).
- :func:`owner_body` -- the body a user names for a solid met.
- :class:`Freedom`, :class:`Way`, :class:`Stop` -- one freedom with its two ways; how far
  one way goes (a length, or degrees of turn) and what stops it: :data:`COLLISION` (a
  body met), :data:`FIT_END` (a fit's or thread's depth range ends), :data:`FACE_EDGE`
  (an against's faces stop overlapping), :data:`JOINT_LIMIT` (a joint reaches a limit),
  or :data:`UNBOUNDED` (nothing does, within :data:`BOUNDS`).
- :func:`joint_stop_text` -- a joint limit's stop in words.

What is exact: a slide's relation ends in closed form (:mod:`kr.motion.range_limits`) and
its collisions from the translation sweep (:mod:`kr.motion.range_sweep`), each where the
stop is met (the relation checks allow the tolerance either side); a turn's and a
screw's to the tolerance (the drivers' step, then bisection). Pairs in a fit are not
tested for collision against each other, touching faces do not collide, relations
inside the set are not affected. Several stops met at the same place (within the
tolerance) are all named, nearest first. The drivers' limits hold: a way that would need
more poses than they test is searched as far as those poses go, and said so.

A joint's limits are closed-form ends too (its value is linear in a slide, a turn and a
screw alike: :func:`kr.motion.range_limits.joint_bound`), a stop of their own kind,
:data:`JOINT_LIMIT`, naming the joint's frame and which limit (``lower``, ``upper``); a
turn is not searched past its joint's limit. The two bodies of a joint are not tested
for collision against each other.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from kr.dof.constraints import Constraint
from kr.dof.twists import exact_basis, exact_simplify
from kr.geometry.collision import SOLID_KINDS, solid_from_object
from kr.kb.dof_query import asked_set
from kr.kb.joints import joint_of, joint_text
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.assembly import AssemblyModel
from kr.model.joints import SLIDE, TURN, joint_limit_text
from kr.motion.freedoms import ROTATE, SCREW, TRANSLATE, FreeMotion, centre_of, free_motions
from kr.motion.range_limits import UPPER, OutsideRelation, fit_end, joint_bound, outside_relations, slide_limits
from kr.motion.range_sweep import MovingSet, clear_length, moving_set, slide_contacts, slide_search, turn_search

__all__ = ["ranges", "RangeAnswer", "Freedom", "Way", "Stop", "owner_body", "COLLISION", "FIT_END", "FACE_EDGE",
           "JOINT_LIMIT", "UNBOUNDED", "joint_stop_text", "BOUNDS", "CLEAR", "WHOLE_TURN", "SAMPLED"]

#: The kinds of stop.
COLLISION, FIT_END, FACE_EDGE, JOINT_LIMIT, UNBOUNDED = "collision", "fit-end", "face-edge", "joint-limit", "unbounded"

#: The bounds an unbounded way is searched to: past every body and every relation's range (a slide, or a
#: screw's advance); a whole turn; as far as the most poses a way is tested at.
CLEAR, WHOLE_TURN, SAMPLED = "clear", "whole-turn", "samples"
BOUNDS = (CLEAR, WHOLE_TURN, SAMPLED)


@dataclass(frozen=True)
class Stop:
    """What ends a way: ``kind`` (:data:`COLLISION`, :data:`FIT_END`, :data:`FACE_EDGE`, :data:`JOINT_LIMIT`,
    :data:`UNBOUNDED`).

    A collision names the ``solids`` met and the ``bodies`` they belong to (the outermost
    rigid assembly holding each, else the solid itself); a relation's end names its frame
    ``relation`` and its two ``bodies``, and a fit's ``end`` (``mouth``, ``bottom``,
    ``far-mouth``: :mod:`kr.motion.range_limits`) or a joint's (``lower``, ``upper``); an
    unbounded way its ``bound`` (:data:`BOUNDS`).
    """

    kind: str
    bodies: tuple[str, ...] = ()
    solids: tuple[str, ...] = ()
    relation: str | None = None
    end: str | None = None
    bound: str | None = None
    #: a joint limit's component, ``turn`` or ``slide`` (for its words; not in the JSON)
    component: str | None = None

    def to_json(self) -> dict[str, object]:
        return {"kind": self.kind, "bodies": list(self.bodies), "solids": list(self.solids),
                "relation": self.relation, "end": self.end, "bound": self.bound}


@dataclass(frozen=True)
class Way:
    """How far one way of a freedom goes: ``distance`` (a length, or degrees of turn; inf when unbounded),
    ``advance`` (a screw's slide along its axis, else the distance or 0), and ``stops``, nearest first."""

    distance: float
    stops: tuple[Stop, ...]
    advance: float = 0.0

    @property
    def stop(self) -> Stop:
        """The first stop."""
        return self.stops[0]

    def to_json(self, kind: str) -> dict[str, object]:
        data: dict[str, object] = {"distance": self.distance if math.isfinite(self.distance) else None}
        if kind == SCREW:
            data["advance"] = self.advance if math.isfinite(self.advance) else None
        data["stop"] = self.stop.to_json()
        data["also"] = [s.to_json() for s in self.stops[1:]]
        return data


@dataclass(frozen=True)
class Freedom:
    """One freedom (:class:`~kr.motion.freedoms.FreeMotion`) with how far it goes each way."""

    motion: FreeMotion
    plus: Way
    minus: Way

    @property
    def kind(self) -> str:
        return self.motion.kind

    def to_json(self) -> dict[str, object]:
        m = self.motion
        data: dict[str, object] = {"kind": m.kind, "direction": list(m.direction),
                                   "point": None if m.point is None else list(m.point)}
        if m.kind == SCREW:
            data["pitch"] = m.pitch
        data["twist"] = [float(x) for x in m.twist()]
        data["plus"] = self.plus.to_json(m.kind)
        data["minus"] = self.minus.to_json(m.kind)
        return data


@dataclass(frozen=True)
class RangeAnswer:
    """The range of motion of ``bodies`` (as asked) moving together with ``members``.

    ``constraint`` the exact reference's answer for the set, ``twists`` its allowed space
    (orthonormal world twists), ``centre`` where a plane's and a free set's turns are
    taken, ``freedoms`` slides first.
    """

    bodies: tuple[str, ...]
    members: tuple[str, ...]
    constraint: Constraint
    twists: np.ndarray
    centre: np.ndarray
    freedoms: tuple[Freedom, ...] = field(default=())

    def to_json(self) -> dict[str, object]:
        data: dict[str, object] = {"bodies": list(self.bodies), "members": list(self.members)}
        data.update(self.constraint.to_json())
        data["twists"] = [[float(x) for x in row] for row in self.twists]
        data["centre"] = [float(x) for x in self.centre]
        data["freedoms"] = [f.to_json() for f in self.freedoms]
        return data


def ranges(kb: KnowledgeBase, bodies: str | Sequence[str]) -> RangeAnswer:
    """How far each freedom of ``bodies`` moving together goes each way, and what stops it.

    Raises
    ------
    UnknownBodyError
        If a body is not an object of the assembly.
    """
    asked, members, constraints = asked_set(kb.net, kb.model, bodies)
    tol = kb.model.tolerance
    constraint = exact_simplify(constraints, tol)
    basis = exact_basis(constraints, tol)
    if not len(basis):  # FIX or STATIONARY: nothing to follow, no obstacle to make
        own = [solid_from_object(kb.model.objects[n], kb.pose(n)) for n in sorted(members)
               if kb.model.objects[n].shape in SOLID_KINDS]
        return RangeAnswer(asked, tuple(sorted(members)), constraint, basis, centre_of(own))
    ms = moving_set(kb, members, outside_relations(kb, members))
    centre = centre_of(ms.solids)
    freedoms = []
    for motion in free_motions(constraint, basis, centre, tol):
        plus = _way(ms, motion, 1.0)
        # A whole turn clear one way is the same circle of poses the other way.
        minus = plus if plus.stop.bound == WHOLE_TURN else _way(ms, motion, -1.0)
        freedoms.append(Freedom(motion, plus, minus))
    return RangeAnswer(asked, tuple(sorted(members)), constraint, basis, centre, tuple(freedoms))


# ---------------------------------------------------------------------- one way


def _way(ms: MovingSet, motion: FreeMotion, sign: float) -> Way:
    if motion.kind == TRANSLATE:
        return _slide(ms, np.asarray(motion.direction, dtype=np.float64) * sign)
    return _turn(ms, motion, sign)


def owner_body(model: AssemblyModel, solid: str) -> str:
    """The body a user names for a solid: the outermost rigid assembly holding it, else the solid itself."""
    objects = model.objects
    body = solid
    parent = objects[solid].parent
    while parent is not None and objects[parent].rigid:
        body = parent
        parent = objects[parent].parent
    return body


def _collision(ms: MovingSet, solids: Sequence[str]) -> Stop:
    solids = tuple(dict.fromkeys(solids))
    return Stop(COLLISION, tuple(dict.fromkeys(owner_body(ms.kb.model, s) for s in solids)), solids)


def _relation_stop(rel: OutsideRelation, end: str | None, component: str | None = None) -> Stop:
    kind = FACE_EDGE if rel.kind == "against" else JOINT_LIMIT if rel.kind == "joint" else FIT_END
    return Stop(kind, rel.bodies, (), rel.name, end if kind != FACE_EDGE else None,
                component=component if kind == JOINT_LIMIT else None)


def joint_stop_text(kb: KnowledgeBase, stop: Stop) -> str:
    """``the upper limit of the revolute joint FRAME DOOR (110 deg)``; a cylindrical joint's the limit met, its
    turn's or its slide's."""
    if stop.kind != JOINT_LIMIT or stop.relation is None:
        raise ValueError(f"expected a joint limit's stop, got {stop.kind}")
    joint = joint_of(kb.net, stop.relation)
    index = 1 if stop.end == UPPER else 0
    limits = [(c, b) for c, b in ((TURN, joint.turn_limits), (SLIDE, joint.slide_limits))
              if stop.component in (None, c)]
    text = ", ".join(joint_limit_text(c, b[index]) for c, b in limits if b is not None)
    return f"the {stop.end} limit of the {joint_text(kb.net, stop.relation)} ({text})"


def _nearest(candidates: list[tuple[float, Stop]], within: float) -> tuple[float, tuple[Stop, ...]]:
    """The least distance and every stop within ``within`` of it, nearest first (collisions merged into one)."""
    candidates.sort(key=lambda c: c[0])
    least = candidates[0][0]
    tied = [stop for distance, stop in candidates if distance <= least + within]
    collisions = [s for s in tied if s.kind == COLLISION]
    merged: list[Stop] = []
    for stop in tied:
        if stop.kind != COLLISION:
            merged.append(stop)
        elif stop is collisions[0]:
            solids = [x for c in collisions for x in c.solids]
            bodies = [x for c in collisions for x in c.bodies]
            merged.append(Stop(COLLISION, tuple(dict.fromkeys(bodies)), tuple(dict.fromkeys(solids))))
    return least, tuple(merged)


def _slide(ms: MovingSet, d: np.ndarray) -> Way:
    """A slide along ``d``: the relations' ends in closed form, the bodies met from the sweep, the nearest kept."""
    tol = ms.tol
    candidates: list[tuple[float, Stop]] = []
    searched = []
    for rel in ms.relations:
        limit = slide_limits(ms.kb, rel, d)
        if limit is None:
            searched.append(rel)
        elif math.isfinite(limit.plus):
            candidates.append((limit.plus, _relation_stop(rel, limit.plus_end, SLIDE)))
    bound = min((c[0] for c in candidates), default=math.inf)
    # A relation without a closed form is followed until its partner is behind the set (or a nearer end).
    found = slide_search(ms, searched, d, min(bound, clear_length(ms, d, [r.staying for r in searched])))
    if found is not None:
        candidates += [(found[0], _relation_stop(rel, None)) for rel in found[1]]
        bound = min(bound, found[0])
    length = min(bound, clear_length(ms, d))
    if length > 0.0:
        length = length * (1.0 + 1.0e-9) + 4.0 * tol.linear  # a body met right at a relation's end is named too
        candidates += [(t, _collision(ms, [name])) for t, name in slide_contacts(ms, d, length)]
    if not candidates:
        return Way(math.inf, (Stop(UNBOUNDED, bound=CLEAR),), math.inf)
    distance, stops = _nearest(candidates, tol.linear)
    return Way(distance, stops, distance)


def _advancing(motion: FreeMotion, sign: float) -> np.ndarray:
    """The unit direction a screw the way ``sign`` advances along."""
    return np.asarray(motion.direction, dtype=np.float64) * math.copysign(1.0, motion.advance(sign))


def _relation_turn_bound(ms: MovingSet, motion: FreeMotion, sign: float) -> tuple[float, list[tuple[float, Stop]]]:
    """The turn (radians) at which each joint reaches a limit and, for a screw, each fit's depth (linear in the
    advance) ends."""
    out = []
    for rel in ms.relations:
        if rel.kind == "joint":
            amount, end = joint_bound(ms.kb, rel, sign * motion.twist())
            if math.isfinite(amount):
                out.append((amount, _relation_stop(rel, end, TURN)))
    if motion.kind != SCREW or not motion.pitch:
        return min((c[0] for c in out), default=math.inf), out
    per_radian = abs(motion.advance(1.0))
    d = _advancing(motion, sign)
    for rel in ms.relations:
        if rel.kind in ("against", "joint"):
            continue
        limit = slide_limits(ms.kb, rel, d)
        if limit is not None and math.isfinite(limit.plus):
            out.append((limit.plus / per_radian, _relation_stop(rel, limit.plus_end)))
    return min((c[0] for c in out), default=math.inf), out


def _turn(ms: MovingSet, motion: FreeMotion, sign: float) -> Way:
    """A turn or screw the way ``sign``: a turn searched through a whole turn; a screw up to its first fit's end
    (closed form, its depth linear in the advance) or, sooner, until every body is behind it (then a turn more)."""
    tol = ms.tol
    bound, ends = _relation_turn_bound(ms, motion, sign)
    if motion.kind == ROTATE:
        end, unbounded = min(2.0 * math.pi, bound), WHOLE_TURN  # not past a joint's limit
    else:
        clear = clear_length(ms, _advancing(motion, sign)) / abs(motion.advance(1.0)) + 2.0 * math.pi
        end, unbounded = min(bound, clear), CLEAR
    found = turn_search(ms, motion, sign, end)
    if found.solids or found.relations:
        stops: list[Stop] = []
        if found.solids:
            stops.append(_collision(ms, found.solids))
        poses = ms.poses(motion.transform(sign * found.amount))
        stops += [_relation_stop(rel, fit_end(ms.kb, rel, poses) if rel.kind in ("fit", "thread") else None)
                  for rel in found.relations]
        return _turn_way(motion, found.amount, tuple(stops))
    if found.capped:
        return _turn_way(motion, found.amount, (Stop(UNBOUNDED, bound=SAMPLED),))
    if math.isfinite(bound):  # nothing met on the way to the bodies' end or the fit's: the fit's is the stop
        distance, stops_at = _nearest(list(ends), tol.angular)
        return _turn_way(motion, distance, stops_at)
    return Way(math.inf, (Stop(UNBOUNDED, bound=unbounded),), math.inf if motion.kind == SCREW else 0.0)


def _turn_way(motion: FreeMotion, radians: float, stops: tuple[Stop, ...]) -> Way:
    return Way(math.degrees(radians), stops, abs(motion.advance(radians)))
