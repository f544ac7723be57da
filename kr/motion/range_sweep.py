"""How far a moving set goes before it meets a body: slides swept exactly, turns searched (paper 8.4).

Glossary: the *set* moves rigidly (every member by the same world motion), every other
body stays; its *movers* are the set's solids, the *obstacles* every other solid; a pair
in a fit or thread is not tested (its solids overlap by design, as in the drivers), nor
are two movers; a pair *meets* where it interpenetrates deeper than ``tol.linear`` more
than it did at the start (touching faces do not meet); the *step* is the drivers' step,
half the smallest half-extent of a mover; the *reach* is how far a mover's point is from
the axis at most (a block's corner, a cylinder's rim; plus a screw's advance per radian).

- :class:`MovingSet`, :func:`moving_set` -- the movers at their poses, the obstacles as
  one batch (:class:`kr.geometry.sweep.Solids`), the pairs exempt.
- :func:`clear_length` -- how far a slide goes before every obstacle is behind the movers.
- :func:`slide_contacts` -- for a slide, where each obstacle met is first touched;
  :func:`slide_search` -- where a relation no closed form covers stops holding.
- :func:`turn_search` -- for a turn or a screw, the amount at which the set first meets
  a body or breaks a relation, and what does.

Slides: :func:`kr.geometry.sweep.meetings` finds where each pair first interpenetrates
by more than the tolerance, exactly for two blocks, at sampled poses otherwise (the
sampled crossing is then bisected). The contact itself, where the solids first touch, is
that crossing less the tolerance's worth of the depth's growth: the depth is measured a
little past the crossing, where it is well above the tolerance, and followed back along
the line to zero (exact for a depth that grows linearly, as two blocks' does; never past
the crossing).

Turns and screws: the poses at the drivers' step (a whole turn at most, or up to the
bound given), then bisection between the last pose that holds and the first that does
not, down to ``tol.angular`` and ``tol.linear`` at the reach; each pose is tested as the
drivers test a motion's end (no pair meets, every relation with a body that stays holds).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from kr.geometry.collision import SOLID_KINDS, Solid, penetrations, solid_from_object
from kr.geometry.sweep import Solids, meetings
from kr.geometry.tolerance import Tolerance
from kr.kb.contact_graph import joined_pairs
from kr.kb.domain import relation_kind
from kr.kb.knowledge_base import KnowledgeBase
from kr.motion.drivers import MAX_SWEEP_SAMPLES
from kr.motion.freedoms import FreeMotion
from kr.motion.range_limits import OutsideRelation, has_plane_faces, misses_at, separation_at

__all__ = ["MovingSet", "moving_set", "clear_length", "slide_contacts", "slide_search", "TurnResult", "turn_search"]

#: How many times the probe past a slide's crossing doubles to find a depth well above the tolerance.
_PROBES = 64
#: The depth, in tolerances, past which a slide's depth is followed back to the contact.
_PROBE_DEPTH = 4.0


@dataclass(frozen=True)
class MovingSet:
    """The solids of a moving set and of every body that stays, as the range of motion tests them.

    ``movers`` and ``solids`` the set's primitives and their solids where they are;
    ``obstacles`` the primitives that stay, ``batch`` their solids made once; ``rows[i]``
    the obstacle rows mover ``i`` is tested against (not its fit or joint partners);
    ``relations`` the set's relations with bodies that stay; ``steps`` each mover's step.
    """

    kb: KnowledgeBase
    tol: Tolerance
    movers: tuple[str, ...]
    solids: tuple[Solid, ...]
    obstacles: tuple[str, ...]
    batch: Solids
    rows: tuple[np.ndarray, ...]
    relations: tuple[OutsideRelation, ...]
    steps: tuple[float, ...]

    def poses(self, M: np.ndarray) -> dict[str, np.ndarray]:
        """Every mover's pose after the world motion ``M``."""
        return {name: M @ np.asarray(s.body2world) for name, s in zip(self.movers, self.solids, strict=True)}


def _half_step(solid: Solid) -> float:
    """Half the smallest half-extent of a solid (a cylinder's radius counts): the drivers' step."""
    sizes = [h for h in solid.half_extents.tolist() if h > 0.0] + ([solid.round_radius] if solid.round_radius else [])
    return min(sizes) / 2.0


def moving_set(kb: KnowledgeBase, members: frozenset[str], relations: Sequence[OutsideRelation]) -> MovingSet:
    """The moving set of ``members`` (primitives and assemblies) and the solids of every other body."""
    model = kb.model
    net = kb.net
    primitives = [n for n in model.objects if model.objects[n].shape in SOLID_KINDS]
    movers = tuple(n for n in primitives if n in members)
    obstacles = tuple(n for n in primitives if n not in members)
    solids = tuple(solid_from_object(model.objects[n], kb.pose(n)) for n in movers)
    batch = Solids([solid_from_object(model.objects[n], kb.pose(n)) for n in obstacles])
    fitted = {frozenset(net.get(rel, "bodies")) for m in movers for rel in kb.relations_of(m)
              if relation_kind(net, rel) in ("fit", "thread")} | joined_pairs(net, model, movers)
    rows = tuple(np.array([j for j, o in enumerate(obstacles) if frozenset((m, o)) not in fitted], dtype=np.intp)
                 for m in movers)
    steps = tuple(_half_step(s) for s in solids)
    return MovingSet(kb, kb.model.tolerance, movers, solids, obstacles, batch, rows, tuple(relations), steps)


def _vec3(d: np.ndarray) -> tuple[float, float, float]:
    return (float(d[0]), float(d[1]), float(d[2]))


def _moved(solid: Solid, M: np.ndarray) -> Solid:
    return replace(solid, body2world=M @ np.asarray(solid.body2world))


def _slid(solid: Solid, d: np.ndarray, t: float) -> Solid:
    M = np.eye(4)
    M[:3, 3] = t * d
    return _moved(solid, M)


def clear_length(ms: MovingSet, d: np.ndarray, names: Sequence[str] | None = None) -> float:
    """How far the movers slide along ``d`` before every obstacle's bounding sphere (or those of ``names``) is
    behind theirs."""
    rows = np.arange(len(ms.obstacles)) if names is None else \
        np.array([i for i, n in enumerate(ms.obstacles) if n in set(names)], dtype=np.intp)
    if not len(rows) or not ms.solids:
        return 0.0
    ahead = float(np.max(ms.batch.centre[rows] @ d + ms.batch.radius[rows]))
    behind = min(float(np.asarray(s.body2world)[:3, 3] @ d) - s.bounding_radius for s in ms.solids)
    return max(0.0, ahead - behind) + ms.tol.linear


def slide_contacts(ms: MovingSet, d: np.ndarray, length: float) -> list[tuple[float, str]]:
    """Where each obstacle met within ``length`` along the unit direction ``d`` is first touched: (distance, name).

    An obstacle a mover interpenetrates where it starts is met where the depth grows by
    more than the tolerance.
    """
    out: dict[str, float] = {}
    for mover, rows in zip(ms.solids, ms.rows, strict=True):
        if not len(rows):
            continue
        exact_mover = mover.kind == "block" and not mover.holes
        met = meetings(Solids([mover]), ms.batch, rows, _vec3(d), length, ms.tol)
        for j in np.flatnonzero(np.isfinite(met)).tolist():
            row = int(rows[j])
            obstacle = ms.batch.solids[row]
            exact = exact_mover and bool(ms.batch.exact[row])
            t = _contact(mover, obstacle, d, float(met[j]), length, exact, ms.tol)
            if t is not None:
                name = ms.obstacles[row]
                out[name] = min(out.get(name, math.inf), t)
    return sorted((t, name) for name, t in out.items())


def _contact(mover: Solid, obstacle: Solid, d: np.ndarray, met: float, length: float, exact: bool,
             tol: Tolerance) -> float | None:
    """Where the pair that ``meetings`` says meets at ``met`` first touches (None: it never meets after all)."""

    def depth(t: float) -> float:
        return float(penetrations([_slid(mover, d, t)], [obstacle], tol)[0])

    start = depth(0.0)
    step = _half_step(mover)
    if start > tol.linear:
        # In each other where they start: met where the depth grows past what it was.
        found = _first_failure(lambda t: depth(t) > start + tol.linear, length, step, tol.linear / 16.0)
        return None if found is None else found[0]
    crossing = met
    if not exact:
        left = max(0.0, met - step)
        while left > 0.0 and depth(left) > tol.linear:
            left = max(0.0, left - step)
        crossing = _bisect(lambda t: depth(t) > tol.linear, left, met, tol.linear / 16.0)[1]
    return _back_to_zero(depth, crossing, tol.linear, tol.linear)


def _back_to_zero(depth: Callable[[float], float], crossing: float, probe: float, level: float) -> float:
    """Where ``depth``, past ``level`` just after ``crossing``, was zero: measured a little further on, where it
    is well above ``level``, and followed back along the line (never after ``crossing``, never before 0)."""
    for _ in range(_PROBES):
        first = depth(crossing + probe)
        if first >= _PROBE_DEPTH * level:
            break
        probe *= 2.0
    else:
        return crossing
    rate = (depth(crossing + 2.0 * probe) - first) / probe
    if not rate > 0.0:
        return crossing
    return min(crossing, max(0.0, crossing + probe - first / rate))


def _edge(separation: Callable[[float], float], good: float, end: float, probe: float, precision: float) -> float:
    """Where ``separation`` (of two faces' outlines, negative while they overlap at ``good``) turns positive
    after ``good``: probed forward, doubling, then bisected; ``good`` if it does not within ``end``."""
    before = good
    while before < end:
        after = min(end, good + probe)
        if separation(after) > 0.0:
            return _bisect(lambda a: separation(a) > 0.0, before, after, precision)[1]
        before, probe = after, probe * 2.0
    return good


def slide_search(ms: MovingSet, relations: Sequence[OutsideRelation], d: np.ndarray,
                 length: float) -> tuple[float, tuple[OutsideRelation, ...]] | None:
    """Where the first of ``relations`` stops holding on a slide along ``d`` within ``length``, and which do:
    the poses at the drivers' step, then bisection to the tolerance; None if they all hold."""

    def broken(t: float) -> list[OutsideRelation]:
        M = np.eye(4)
        M[:3, 3] = t * d
        poses = ms.poses(M)
        return [rel for rel in relations if misses_at(ms.kb, rel, poses)]

    if not relations or not length > 0.0:
        return None
    found = _first_failure(lambda t: bool(broken(t)), length, min(ms.steps), ms.tol.linear / 16.0)
    if found is None:
        return None
    return found[0], tuple(broken(found[1]))


def _bisect(fails: Callable[[float], bool], good: float, bad: float, precision: float) -> tuple[float, float]:
    """Narrow ``(good, bad)``, where ``fails`` is false at ``good`` and true at ``bad``, to ``precision``."""
    while bad - good > precision:
        middle = (good + bad) / 2.0
        if middle <= good or middle >= bad:
            break
        if fails(middle):
            bad = middle
        else:
            good = middle
    return good, bad


def _first_failure(fails: Callable[[float], bool], end: float, step: float,
                   precision: float) -> tuple[float, float] | None:
    """The first ``(good, bad)`` bracket, ``precision`` wide, where ``fails`` turns true on ``(0, end]`` tried
    at ``step``; None if it never does at the poses tried."""
    count = max(1, math.ceil(end / step))
    previous = 0.0
    for k in range(1, count + 1):
        t = end if k == count else k * end / count
        if fails(t):
            return _bisect(fails, previous, t, precision)
        previous = t
    return None


@dataclass(frozen=True)
class TurnResult:
    """Where a turn or screw first fails: ``amount`` (radians) it may go, and what stops it there.

    ``solids`` the obstacles met, ``relations`` the relations broken (both empty when
    nothing does within the bound); ``capped`` when the bound was the most poses a way is
    tested at (:data:`kr.motion.drivers.MAX_SWEEP_SAMPLES`), not the one asked.
    """

    amount: float
    solids: tuple[str, ...]
    relations: tuple[OutsideRelation, ...]
    capped: bool = False


def _off_axis(points: np.ndarray, axis: np.ndarray, point: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distance from the axis and position along it of each point (N, 3)."""
    rel = points - point
    along = rel @ axis
    return np.linalg.norm(rel - along[:, None] * axis, axis=1), along


def turn_search(ms: MovingSet, motion: FreeMotion, sign: float, end: float) -> TurnResult:
    """How far ``motion`` (a turn or a screw) goes the way ``sign`` within ``end`` radians, and what stops it."""
    axis = np.asarray(motion.direction, dtype=np.float64)
    point = np.asarray(motion.point, dtype=np.float64)
    centres = np.array([np.asarray(s.body2world)[:3, 3] for s in ms.solids]).reshape(-1, 3)
    radii = np.array([s.bounding_radius for s in ms.solids])
    _, along = _off_axis(centres, axis, point)
    outer = np.array([_reach(s, axis, point) for s in ms.solids])
    lead = abs(motion.advance(1.0))
    # The drivers' rule, mover by mover: between two poses no point of a mover goes further than its step.
    speeds = outer + lead
    reach = float(np.max(speeds, initial=0.0))
    step = min((st / v for st, v in zip(ms.steps, speeds.tolist(), strict=True) if v > 0.0), default=end)
    capped = end / step > MAX_SWEEP_SAMPLES
    if capped:
        end = MAX_SWEEP_SAMPLES * step
    pairs = _turn_pairs(ms, axis, point, outer, along, radii, sign * lead * end)
    bases = _start_depths(ms, pairs)

    def depths_at(amount: float) -> np.ndarray:
        if not len(pairs[0]):
            return np.zeros(0)
        M = motion.transform(sign * amount)
        moved = [_moved(ms.solids[i], M) for i in range(len(ms.solids))]
        return penetrations([moved[i] for i in pairs[0].tolist()], [ms.batch.solids[j] for j in pairs[1].tolist()],
                            ms.tol) - bases

    def failing(amount: float) -> tuple[np.ndarray, list[OutsideRelation]]:
        hit = np.flatnonzero(depths_at(amount) > ms.tol.linear)
        poses = ms.poses(motion.transform(sign * amount))
        return hit, [rel for rel in ms.relations if misses_at(ms.kb, rel, poses)]

    def fails(amount: float) -> bool:
        hit, broken = failing(amount)
        return bool(len(hit) or broken)

    precision = ms.tol.angular if reach <= 0.0 else min(ms.tol.angular, ms.tol.linear / reach)
    found = _first_failure(fails, end, step, precision)
    if found is None:
        return TurnResult(end, (), (), capped)
    good, bad = found
    hit, broken = failing(bad)
    # Each stop where it is met: a body where the depth was zero, a face's edge where the outlines part.
    def pair_depth(p: int) -> Callable[[float], float]:
        return lambda amount: float(depths_at(amount)[p])

    def separation(rel: OutsideRelation) -> Callable[[float], float]:
        return lambda amount: separation_at(ms.kb, rel, ms.poses(motion.transform(sign * amount)))

    candidates: list[tuple[float, str | OutsideRelation]] = []
    for p in hit.tolist():
        touch = _back_to_zero(pair_depth(p), bad, precision, ms.tol.linear)
        candidates.append((touch, ms.obstacles[int(pairs[1][p])]))
    for rel in broken:
        at = _edge(separation(rel), good, end, precision, precision) if has_plane_faces(ms.kb, rel) else good
        candidates.append((at, rel))
    least = min(c[0] for c in candidates)
    tied = [what for at, what in candidates if at <= least + 2.0 * precision]
    return TurnResult(least, tuple(dict.fromkeys(w for w in tied if isinstance(w, str))),
                      tuple(w for w in tied if isinstance(w, OutsideRelation)))


def _reach(solid: Solid, axis: np.ndarray, point: np.ndarray) -> float:
    """How far the solid's furthest point is from the axis: a block's corner, a cylinder's rim (at most), any other
    solid's bounding ball."""
    pose = np.asarray(solid.body2world)
    R, centre = pose[:3, :3], pose[:3, 3]
    if solid.kind == "block":
        signs = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)], dtype=np.float64)
        points = centre + (signs * solid.half_extents) @ R.T
        return float(np.max(_off_axis(points, axis, point)[0]))
    if solid.kind == "cylinder":
        half = float(solid.half_extents[2])
        caps = np.array([centre + half * R[:, 2], centre - half * R[:, 2]])
        return float(np.max(_off_axis(caps, axis, point)[0])) + solid.round_radius
    return float(_off_axis(centre[None, :], axis, point)[0][0]) + solid.bounding_radius


def _turn_pairs(ms: MovingSet, axis: np.ndarray, point: np.ndarray, outer: np.ndarray, along: np.ndarray,
                radii: np.ndarray, advance: float) -> tuple[np.ndarray, np.ndarray]:
    """The (mover, obstacle row) pairs that can meet on a turn about the axis: the obstacle's sphere reaches
    the ring each mover sweeps (its span along the axis stretched by a screw's ``advance``)."""
    if not len(ms.batch):
        return np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp)
    o_off, o_along = _off_axis(ms.batch.centre, axis, point)
    slack = ms.tol.linear
    first, second = [], []
    for i, rows in enumerate(ms.rows):
        if not len(rows):
            continue
        lo = along[i] - radii[i] + min(0.0, advance)
        hi = along[i] + radii[i] + max(0.0, advance)
        r = ms.batch.radius[rows]
        near = (o_off[rows] - r < outer[i] + slack) & (o_along[rows] + r > lo - slack) & \
            (o_along[rows] - r < hi + slack)
        for j in rows[near].tolist():
            first.append(i)
            second.append(j)
    return np.array(first, dtype=np.intp), np.array(second, dtype=np.intp)


def _start_depths(ms: MovingSet, pairs: tuple[np.ndarray, np.ndarray]) -> np.ndarray:
    """Each pair's depth where it starts, when beyond the tolerance (else 0): the drivers let it not deepen."""
    if not len(pairs[0]):
        return np.zeros(0)
    depths = penetrations([ms.solids[i] for i in pairs[0].tolist()],
                          [ms.batch.solids[j] for j in pairs[1].tolist()], ms.tol)
    return np.where(depths > ms.tol.linear, depths, 0.0)
