"""From the disassembly to the assembly program: the steps in building order, where each part waits, its tasks.

Glossary: a *step* brings one piece (a unit, or a subassembly built beforehand) from its
*start*, the place it waits at in the exploded file, along its *approach* (the reverse
of the way it left) to its place, and makes the relations its leaving broke.

- :class:`Step` -- one step: piece, approach, distance, relations made, tasks.
- :func:`steps_of` -- the steps of a disassembly, laid out: each start clear of the
  product built so far (the distance it left by) and of every path taken before it.
- :func:`exploded_model` -- the model with every piece at its start, only the relations
  no step makes, and the steps' tasks as ``tasks:``: ``kr run`` on it rebuilds the product.

Where each part waits (the layout): a step's start is its place moved ``D`` along its way
out, ``D`` at least what took it clear of the product left when it left. While it waits,
every step before it moves a piece along a path; so, in building order, each start is
pushed further out until the bounding sphere of the piece there misses every earlier
path's capsule (the segment its piece's sphere swept), past the far end of the
capsules it met. Later pieces wait further out: none is ever in the way of an earlier
step (a sphere and a capsule are on the safe side of the solids in them). A
subassembly is laid out inside first, in its own place, then moved out whole with one
sphere round it and its waiting parts, which is pushed past the bounding spheres of the
solids built before it too (its own solids are clear of them by the distance it left
by; its waiting parts, standing out, need not be).

The tasks of a step, the relations it makes taken fits first (a shaft enters before
faces meet):
- a fit along the approach: ``insert`` to the depth it had (``moving: hole`` when the
  piece holds the hole); a thread: ``insert`` with its ``pitch`` to less than a pitch,
  then ``screw`` the whole turns that leave it at its depth and in its turn;
- else an against whose face the approach meets square on: ``establish-against``;
- else (a slide in, a subassembly): ``move`` by the approach (``with`` the rest of a
  subassembly, so that it comes as one piece);
- then every other relation made, by the same tasks, which find no motion left to do.

An approach longer than the drivers sweep in one motion (:func:`longest_sweep`: at most
:data:`kr.motion.drivers.MAX_SWEEP_SAMPLES` poses, steps of half the thinnest body's
smallest half-extent) is cut into equal shares: ``move`` tasks bring the piece all but
the last share of the way, and the first task above does the last.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from kr.geometry.formatting import rounded
from kr.geometry.sweep import sweep_step
from kr.geometry.transforms import invert_transform
from kr.model.assembly import AssemblyModel, ObjectModel, Relation
from kr.model.numbers import TURNS
from kr.model.tasks import EstablishAgainst, Insert, Move, Screw, Task
from kr.motion.drivers import MAX_SWEEP_SAMPLES
from kr.plan.disassembly import Removal
from kr.plan.scene import AGAINST, FIT, THREAD, Contact, Scene, primary_fit

__all__ = ["Step", "steps_of", "exploded_model", "fit_depth", "longest_sweep"]

#: The most times a start is pushed further out (each push clears every capsule it met).
_MAX_PUSHES = 1000
#: The share of the drivers' longest sweep an approach's share may take: rounding in the
#: written moves never takes one over.
_SWEEP_SHARE = 0.99


@dataclass(frozen=True)
class Step:
    """Step ``number`` (from 1): ``piece`` comes ``distance`` along ``approach`` making ``makes`` by ``tasks``.

    ``objects`` are every object it moves; ``within`` the number of the step that joins
    the subassembly this step builds (None: built onto the product); ``offset`` how far
    its place is from the product's (the subassembly waiting apart).
    """

    number: int
    piece: tuple[str, ...]
    objects: tuple[str, ...]
    approach: tuple[float, float, float]
    distance: float
    makes: tuple[Relation, ...]
    tasks: tuple[Task, ...]
    within: int | None
    offset: tuple[float, float, float]


@dataclass
class _Draft:
    """A step before its start is chosen: its removal, nesting, and its place's offset (set by the layout)."""

    removal: Removal
    parent: _Draft | None
    children: list[_Draft]
    distance: float = 0.0
    radius: float = 0.0  # of the sphere holding the piece and, for a subassembly, its waiting parts
    centre: np.ndarray = field(default_factory=lambda: np.zeros(3))  # its sphere's centre at its place


def fit_depth(scene: Scene, relation: Relation) -> float:
    """How deep the shaft's tip is in the hole, from the mouth, in the assembled poses."""
    shaft, hole = scene.model.placed(relation.first), scene.model.placed(relation.second)
    # A tip at the mouth may sit a rounding error outside it: a depth is at least 0.
    return max(0.0, float((hole.origin - shaft.origin) @ hole.axis))


def _drafts(removals: list[Removal], parent: _Draft | None) -> list[_Draft]:
    """Building order: the reverse of the removals, a subassembly's inside before it."""
    out = []
    for removal in reversed(removals):
        draft = _Draft(removal, parent, [])
        draft.children = _drafts(list(removal.inside), draft)
        out.append(draft)
    return out


def _sphere(scene: Scene, piece: tuple[str, ...]) -> tuple[np.ndarray, float]:
    centres = [np.asarray(s.body2world)[:3, 3] for u in piece for s in scene.solids[u]]
    if not centres:
        return np.asarray(scene.model.body2world[piece[0]], dtype=np.float64)[:3, 3], 0.0
    c = np.mean(centres, axis=0)
    return c, max(scene.radius(u, c) for u in piece)


class _Capsules:
    """The paths taken so far, as capsules in arrays that grow: segment ends and radii."""

    def __init__(self, most: int) -> None:
        self.a = np.empty((most, 3))
        self.b = np.empty((most, 3))
        self.r = np.empty(most)
        self.n = 0

    def add(self, a: np.ndarray, b: np.ndarray, r: float) -> None:
        self.a[self.n], self.b[self.n], self.r[self.n] = a, b, r
        self.n += 1

    def pushed(self, start: np.ndarray, radius: float, gap: float, d: np.ndarray, centre: np.ndarray) -> float:
        """The distance that takes a sphere at ``start`` beyond every capsule it meets along ``d``; 0 if none."""
        a, b, r = self.a[:self.n], self.b[:self.n], self.r[:self.n]
        ab = b - a
        span = np.einsum("ij,ij->i", ab, ab)
        t = np.clip(np.einsum("ij,ij->i", start - a, ab) / np.where(span > 0.0, span, 1.0), 0.0, 1.0)
        near = np.linalg.norm(start - (a + t[:, None] * ab), axis=1) < radius + r + gap
        if not near.any():
            return 0.0
        far = np.maximum(a[near] @ d, b[near] @ d) + r[near]
        return float(np.max(far)) + radius + gap - float(centre @ d)


def _lay_out(scene: Scene, drafts: list[_Draft], built: list[str]) -> None:
    """Choose each draft's distance (building order), subassemblies inside first; see the module.

    ``built`` are the units in place before the first draft (the base). A subassembly's
    sphere, widened by its waiting parts, is also pushed clear of every solid built
    before it (its own solids are clear by the distance it left by, its waiting parts
    need not be)."""
    paths = _Capsules(len(drafts))
    product = _Capsules(sum(len(scene.solids[u]) for u in built)
                        + sum(len(scene.solids[u]) for draft in drafts for u in draft.removal.piece))
    for u in built:
        _add_solids(product, scene, u)
    for draft in drafts:
        if draft.children:
            _lay_out(scene, draft.children, [draft.removal.base or draft.removal.piece[0]])
        centre, radius = _sphere(scene, draft.removal.piece)
        for child in draft.children:
            # The waiting parts of a subassembly travel with it: its sphere holds their paths.
            far = child.centre + child.distance * np.asarray(child.removal.way.d)
            radius = max(radius, float(np.linalg.norm(far - centre)) + child.radius)
        d = np.asarray(draft.removal.way.d)
        gap = 0.1 * radius + 10.0 * scene.tol.linear
        distance = draft.removal.distance + gap
        obstacles = (paths, product) if draft.children else (paths,)
        for _ in range(_MAX_PUSHES):
            pushed = max(o.pushed(centre + distance * d, radius, gap, d, centre) for o in obstacles)
            if pushed <= distance:
                break
            distance = pushed
        draft.distance, draft.radius, draft.centre = distance, radius, centre
        paths.add(centre + distance * d, centre, radius)
        for u in draft.removal.piece:
            _add_solids(product, scene, u)


def _add_solids(product: _Capsules, scene: Scene, unit: str) -> None:
    """The unit's solids, in place, as capsules of no length: their bounding spheres."""
    for s in scene.solids[unit]:
        c = np.asarray(s.body2world)[:3, 3]
        product.add(c, c, s.bounding_radius)


def _made(broken: tuple[Contact, ...]) -> list[Contact]:
    """The relations a step makes, once each, fits and threads first, in file order."""
    seen: dict[int, Contact] = {}
    for c in broken:
        seen.setdefault(c.index, c)
    return sorted(seen.values(), key=lambda c: (c.kind == AGAINST, c.kind != THREAD, c.index))


def _head(scene: Scene, unit: str) -> str:
    return scene.units[unit][0]


def _insert(scene: Scene, c: Contact, depth: float | None = None, pitch: float | None = None) -> Insert:
    rel = c.relation
    moving = "shaft" if c.own == rel.first else "hole"
    decided = "key" if scene.model.feature(rel.second).profile == "rect" else "circular"
    kind = rel.fit if rel.kind == FIT and rel.fit != decided else None
    # A depth without its rounding noise (0.003, not 0.0030000000000001137): the file reads as written.
    return Insert(rel.first, rel.second, rounded(fit_depth(scene, rel)) if depth is None else depth, moving, pitch,
                  kind)


def _relation_tasks(scene: Scene, c: Contact) -> list[Task]:
    """Tasks that make ``c``'s relation where the piece already is."""
    rel = c.relation
    if c.kind == AGAINST:
        return [EstablishAgainst(c.own, c.theirs)]
    if c.kind == THREAD:
        return [_insert(scene, c, pitch=rel.pitch)]
    return [_insert(scene, c)]


def _thread_tasks(scene: Scene, c: Contact) -> list[Task]:
    """In by less than a pitch, then the whole turns to its depth: it ends where and as it was."""
    rel = c.relation
    pitch = float(rel.pitch or 0.0)
    depth = fit_depth(scene, rel)
    turns = max(0, math.ceil(depth / pitch - 1.0e-9) - 1) if pitch > 0.0 else 0
    start = rounded(depth - turns * pitch, scene.tol.linear)
    tasks: list[Task] = [_insert(scene, c, start, pitch)]
    moving = "shaft" if c.own == rel.first else "hole"
    while turns > 0:
        # A screw task turns at most TURNS.most turns (the format's bound): a fine thread takes several.
        now = min(turns, int(TURNS.most))
        tasks.append(Screw(rel.first, rel.second, float(now), moving))
        turns -= now
    return tasks


def longest_sweep(scene: Scene, piece: tuple[str, ...]) -> float:
    """How far ``piece`` may go in one motion of ``kr run``: the drivers test at most
    :data:`~kr.motion.drivers.MAX_SWEEP_SAMPLES` poses, in steps of half the smallest half-extent
    of its thinnest body (inf for a piece without solids: nothing is swept)."""
    steps = [sweep_step(s) for u in piece for s in scene.solids[u]]
    return MAX_SWEEP_SAMPLES * min(steps) if steps else math.inf


def _shares(scene: Scene, draft: _Draft) -> int:
    """Into how many equal shares the approach is cut, each within the drivers' longest sweep."""
    longest = _SWEEP_SHARE * longest_sweep(scene, draft.removal.piece)
    return max(1, math.ceil(draft.distance / longest)) if math.isfinite(longest) else 1


def _move(scene: Scene, removal: Removal, by: np.ndarray) -> Move:
    """A move of the piece by the translation ``by``, as one piece (``with`` the rest of a subassembly)."""
    motion = np.eye(4)
    motion[:3, 3] = by
    base = removal.base if removal.base is not None else removal.piece[0]
    others = tuple(_head(scene, u) for u in removal.piece if u != base)
    return Move(_head(scene, base), by=motion, with_=others)


def _tasks(scene: Scene, draft: _Draft) -> list[Task]:
    """The step's tasks (see the module): leading moves for a long approach, the first relation's, the rest."""
    removal = draft.removal
    approach = -np.asarray(removal.way.d)
    shares = _shares(scene, draft)
    share = approach * (draft.distance / shares)
    return [_move(scene, removal, share) for _ in range(shares - 1)] + _making_tasks(scene, draft, share)


def _making_tasks(scene: Scene, draft: _Draft, last: np.ndarray) -> list[Task]:
    """The tasks making the step's relations, the piece ``last`` away from its place along its approach."""
    removal = draft.removal
    made = _made(removal.broken)
    approach = -np.asarray(removal.way.d)
    tol = scene.tol
    first: list[Task] = []
    rest = list(made)
    primary = primary_fit(scene, made) if len(removal.piece) == 1 else None
    if primary is not None:
        made = [primary] + [m for m in made if m is not primary]
    if len(removal.piece) == 1 and made:
        c = made[0]
        square = abs(float(np.asarray(c.normal) @ approach)) >= math.cos(tol.angular)
        if c.kind == THREAD and square:
            first, rest = _thread_tasks(scene, c), made[1:]
        elif c.kind == FIT and square:
            first, rest = [_insert(scene, c)], made[1:]
        else:
            for a in made:
                if a.kind == AGAINST and float(np.asarray(a.normal) @ approach) <= -math.cos(tol.angular):
                    first, rest = [EstablishAgainst(a.own, a.theirs)], [m for m in made if m is not a]
                    break
    if not first:
        first = [_move(scene, removal, last)]
    return first + [t for c in rest for t in _relation_tasks(scene, c)]


def steps_of(scene: Scene, removals: list[Removal]) -> list[Step]:
    """The assembly steps of ``removals`` (first removed first), laid out; see the module."""
    drafts = _drafts(removals, None)
    _lay_out(scene, drafts, [u for u in scene.units if u in scene.base])
    steps: list[Step] = []

    def emit(items: list[_Draft], offset: np.ndarray, within: int | None) -> None:
        for draft in items:
            removal = draft.removal
            own = offset + draft.distance * np.asarray(removal.way.d)
            # A subassembly is built where it waits, then joined.
            join_number = len(steps) + 1 + _count(draft.children)
            emit(draft.children, own, join_number)
            objects = tuple(o for u in removal.piece for o in scene.units[u])
            steps.append(Step(len(steps) + 1, removal.piece, objects,
                              tuple(float(x) for x in -np.asarray(removal.way.d)),  # type: ignore[arg-type]
                              draft.distance, tuple(c.relation for c in _made(removal.broken)),
                              tuple(_tasks(scene, draft)), within,
                              tuple(float(x) for x in offset)))  # type: ignore[arg-type]

    emit(drafts, np.zeros(3), None)
    return steps


def _count(drafts: list[_Draft]) -> int:
    return sum(1 + _count(d.children) for d in drafts)


def start_offsets(steps: list[Step]) -> dict[int, np.ndarray]:
    """Each step's piece's translation from its assembled place to where it waits in the exploded file."""
    out: dict[int, np.ndarray] = {}
    for step in steps:
        out[step.number] = np.asarray(step.offset) - step.distance * np.asarray(step.approach)
    return out


def exploded_model(scene: Scene, steps: list[Step]) -> AssemblyModel:
    """The model with each piece where it waits, the relations no step makes, and the steps' tasks."""
    model = scene.model
    shift: dict[str, np.ndarray] = {}
    offsets = start_offsets(steps)
    for step in steps:
        offset = offsets[step.number]
        for o in step.objects:
            shift.setdefault(o, offset)  # an object moves in the first step that moves it: its own
    world = {name: np.array(model.body2world[name], dtype=np.float64) for name in model.objects}
    for name, t in shift.items():
        world[name][:3, 3] += t
    objects: dict[str, ObjectModel] = {}
    for name, obj in model.objects.items():
        if name in shift and (obj.parent is None or obj.parent not in shift):
            parent = np.eye(4) if obj.parent is None else world[obj.parent]
            obj = replace(obj, body2parent=invert_transform(parent) @ world[name], pose_written=None)
        objects[name] = obj
    made = {id(r) for s in steps for r in s.makes}
    relations = tuple(r for r in model.relations if id(r) not in made)
    tasks = tuple(t for s in steps for t in s.tasks)
    return replace(model, objects=objects, relations=relations, tasks=tasks, body2world={})
