"""Poses from relations: place what has no pose, move what is off, name what cannot hold.

- :func:`solve` -- an :class:`~kr.model.assembly.AssemblyModel` (loaded with
  ``relations_must_hold=False``) to a :class:`Solution`: the model with every relation
  holding, or the clashes that stop it.
- :class:`Solution`, :class:`Clash` -- what was placed, what was moved and by how much,
  what still cannot hold and why.

How (docs/solve.md tells it at length):

1. *Units* (:mod:`kr.solve.units`): the rigid groups that move as one. Stationary ones
   never move; those whose pose the file gives are anchors; rough and unknown ones are
   to be placed.
2. *Outward from the anchors*, along the contact graph, in file order: each unit is
   placed when a neighbour is known, from its relations with the units already known.
   An unknown unit starts at the identity and each relation is established in turn by
   REL-ESTABLISH's least motion (:func:`kr.motion.establish.relation_motion`), then all
   of them together by least-motion steps (:func:`kr.solve.least_motion.close`), which
   keep the relations already made. A rough unit starts at its guess and takes the
   least-motion steps directly. A part of the graph with no anchor keeps its first unit
   where it is.
3. *Loops*: a relation that still fails (the last pin of a plate, a four-bar linkage,
   a pose nudged between two given ones) is closed by least-motion steps over every
   movable unit near it, the neighbourhood growing until it closes.
4. *Clashes*: what cannot close is cut down to a smallest set of relations that cannot
   hold together (each one needed: drop any and the rest close), reported with the
   misses of each at the best poses found.

Deterministic: every order is the file's, and numpy's least squares has no randomness.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property

import networkx as nx
import numpy as np

from kr.dof.constraints import AXIS_CODES, Constraint
from kr.dof.contacts import against_constraint
from kr.dof.simplify import simplify
from kr.errors import KRError
from kr.geometry.curved import is_curved_against
from kr.geometry.features import PlacedFeature
from kr.geometry.formatting import plain_number, rounded
from kr.geometry.gears import COUPLINGS
from kr.geometry.relation_check import check_relation
from kr.geometry.tolerance import Tolerance
from kr.geometry.transforms import invert_transform
from kr.kb.domain import constraint_code
from kr.model.assembly import AssemblyModel, ObjectModel
from kr.model.poses import matrix_from_written
from kr.model.relations import relation_misses
from kr.model.writer import pose_to_yaml
from kr.motion.establish import motion_measure, relation_motion
from kr.search.groups import attached_groups
from kr.solve.least_motion import Link, close
from kr.solve.loop_errors import size_misses
from kr.solve.units import FIXED, GIVEN, ROUGH, UNKNOWN, Unit, Units, units_of

__all__ = ["solve", "Solution", "Clash", "MAX_NEIGHBOURHOOD", "MAX_CLASH_SEARCH"]

#: The most movable units one loop closure moves together.
MAX_NEIGHBOURHOOD = 256
#: The most relations the search for a smallest clashing set cuts down (beyond, all are named).
MAX_CLASH_SEARCH = 64


@dataclass(frozen=True)
class Clash:
    """Relations (indices into ``model.relations``) that cannot all hold, with their misses.

    ``why`` is ``"sizes"`` (one relation whose profiles or pitch no pose mends),
    ``"rigid"`` (a relation inside a unit that does not hold in its fixed relative
    poses), ``"together"`` (a smallest set that no poses satisfy together, as far as the
    search goes: dropping any one lets the rest hold), ``"unsettled"`` (more than
    :data:`MAX_CLASH_SEARCH` relations, not cut down) or ``"unmeshed"`` (a gear or belt
    whose axes the poses placed by the other relations leave unmeshed). ``misses`` are each relation's
    misses at the best poses found (empty for one that holds there); ``units`` the units
    it moves; ``loop`` whether the relations close a loop among those units.
    """

    relations: tuple[int, ...]
    why: str
    misses: tuple[tuple[str, ...], ...]
    units: tuple[str, ...]
    loop: bool = False


@dataclass
class Solution:
    """What :func:`solve` did: ``model`` (solved if ``ok``), and per unit what happened.

    ``written`` are the poses the solved file writes, each object's in its file form: of
    the units placed, moved or kept, and of any that held a rough or unknown mark (not
    the parts their rigid assemblies carry).
    """

    model: AssemblyModel
    units: Units
    poses: dict[str, np.ndarray]
    placed: tuple[str, ...]
    moved: tuple[str, ...]
    anchored: tuple[str, ...]
    clashes: tuple[Clash, ...]
    links: dict[int, Link] = field(repr=False)
    written: dict[str, dict[str, object]] = field(default_factory=dict)

    @cached_property
    def fates(self) -> dict[str, str]:
        """Each unit placed, moved or kept, in file order: ``"placed"``, ``"moved"`` or ``"kept"``."""
        placed, moved, kept = set(self.placed), set(self.moved), set(self.anchored)
        return {u: "placed" if u in placed else "moved" if u in moved else "kept"
                for u in self.units.units if u in placed or u in moved or u in kept}

    @property
    def ok(self) -> bool:
        """Does every relation hold in the solved poses?"""
        return not self.clashes

    def motion_of(self, unit: str) -> tuple[float, float]:
        """How far the unit moved from its start: (distance its origin moved, angle turned)."""
        start = self.units.units[unit].start
        return motion_measure(self.poses[unit] @ invert_transform(start), start[:3, 3])

    def freedom(self, unit: str) -> Constraint:
        """What ``unit`` can still do alone in the solved poses, as ``kr dof`` answers on the solved file:
        with everything attached to it (at any remove), the relations with the rest
        simplified by the default rule set; STATIONARY if any of that is stationary.

        The answer moves with the constraints, so it is found for them taken relative to
        the unit's origin and moved back; units whose relations sit alike about their
        origins (a row of pinned blocks, a stack) share one simplification.
        """
        tol = self.model.tolerance
        group = self.moving_with(unit)
        if any(not self.units.units[u].movable for u in group):
            return Constraint("STATIONARY")
        origin = self.poses[unit][:3, 3]
        ox, oy, oz = (float(x) for x in origin)
        constraints = []
        for u in group:
            for i in self.units.touching[u]:
                link = self.links.get(i)
                if link is None or (link.first_unit in group and link.second_unit in group):
                    continue
                a, b = link.placed(self.poses)
                own, other = (a, b) if link.first_unit == u else (b, a)
                constraints.append(_constraint(link, own, other, (ox, oy, oz)))
        if not constraints:
            return Constraint("FREE")
        key = tuple((c.code, c.cv, c.point, c.pitch) for c in constraints)
        local = self._freedoms.get(key)
        if local is None:
            local = self._freedoms[key] = simplify(constraints, tol=tol, trace=False).result
        if local.point is None:
            return local.canonical(tol)
        px, py, pz = local.point
        return replace(local, point=(px + ox, py + oy, pz + oz)).canonical(tol)

    def moving_with(self, unit: str) -> frozenset[str]:
        """The units that move with ``unit``: itself and those attached to it, at any remove."""
        return self._attached_groups.get(unit, frozenset((unit,)))

    @cached_property
    def _attached_groups(self) -> dict[str, frozenset[str]]:
        graph = nx.Graph()
        for rel in self.model.relations:
            if rel.kind in ("attached", "joint"):
                a, b = (self.units.unit_of.get(o) for o in rel.objects)
                if a is not None and b is not None and a != b:
                    graph.add_edge(a, b, kind="attached")
        return {u: group for group in attached_groups(graph) for u in group}

    @cached_property
    def _freedoms(self) -> dict[tuple[object, ...], Constraint]:
        return {}


def _constraint(link: Link, feature: PlacedFeature, other: PlacedFeature,
                origin: tuple[float, float, float]) -> Constraint:
    """The constraint a relation puts on the body of ``feature`` (as the knowledge base maps it),
    its axis point taken relative to ``origin``."""
    if link.kind == "against" and is_curved_against(feature.feature, other.feature):
        c = against_constraint(feature, other)  # a curved contact always has its point
        at = c.point or (0.0, 0.0, 0.0)
        return replace(c, point=(at[0] - origin[0], at[1] - origin[1], at[2] - origin[2]))
    code = constraint_code(link.kind, link.fit_kind)
    pitch = link.pitch if link.kind == "thread" else None
    cv = tuple(float(x) for x in feature.axis)
    point = tuple(float(x) - o for x, o in zip(feature.origin, origin, strict=True)) if code in AXIS_CODES else None
    return Constraint(code, cv, point, pitch)  # type: ignore[arg-type]


def _link(model: AssemblyModel, units: Units, index: int) -> Link:
    rel = model.relations[index]
    a, b = model.feature(rel.first), model.feature(rel.second)
    ua, ub = units.ends(rel)
    clearance = model.clearance_of(rel) if rel.kind in ("fit", "thread") else None
    return Link(index, rel.kind, a, ua, units.units[ua].object2unit[a.object] @ a.feature2body,
                b, ub, units.units[ub].object2unit[b.object] @ b.feature2body, clearance, rel.pitch, rel.fit)


class _Solver:
    """One solve: the units' poses as they change, and what happened to each."""

    def __init__(self, model: AssemblyModel) -> None:
        self.model = model
        self.tol: Tolerance = model.tolerance
        self.units = units_of(model)
        self.links = {i: _link(model, self.units, i) for i in self.units.between}
        self.poses = {name: unit.start.copy() for name, unit in self.units.units.items()}
        self.lengths = {name: unit.length for name, unit in self.units.units.items()}
        self.clashes: list[Clash] = []
        self.anchored: list[str] = []
        self.placed: list[str] = []
        self.unsound: set[int] = set()
        self.verified: set[int] = set()

    # ------------------------------------------------------------------ checks
    def misses(self, link: Link) -> list[str]:
        a, b = link.placed(self.poses)
        return check_relation(link.kind, a, b, self.tol, link.pitch, link.clearance)

    def holds(self, link: Link) -> bool:
        return not self.misses(link)

    # ------------------------------------------------------------------ the steps
    def run(self) -> Solution:
        self.check_sizes()
        self.check_inside()
        self.propagate()
        self.close_loops()
        return self.solution()

    def check_sizes(self) -> None:
        """Relations no pose can make hold: each a clash of its own, left out of the solving."""
        for i, link in self.links.items():
            a, b = link.placed(self.poses)
            misses = size_misses(link.kind, a, b, self.tol, link.clearance, link.pitch)
            if misses:
                self.unsound.add(i)
                self.clashes.append(Clash((i,), "sizes", (tuple(misses),), (link.first_unit, link.second_unit)))

    def check_inside(self) -> None:
        """Relations inside one unit must hold as the file places its objects: nothing moves them apart."""
        model = self.model
        for i in self.units.inside:
            rel = model.relations[i]
            misses = relation_misses(model, rel)
            if misses:
                self.clashes.append(Clash((i,), "rigid", (tuple(misses),), (self.units.ends(rel)[0],)))

    def sound_links(self, indices: Iterable[int]) -> list[Link]:
        return [self.links[i] for i in indices if i in self.links and i not in self.unsound]

    def propagate(self) -> None:
        """Place every rough and unknown unit outward from the anchors, in file order."""
        units = self.units.units
        known = {name for name, u in units.items() if u.state in (FIXED, GIVEN)}
        queue = deque(name for name in units if name in known)
        waiting = [name for name in units if name not in known]
        while True:
            while queue:
                k = queue.popleft()
                for link in self.sound_links(self.units.touching[k]):
                    other = link.second_unit if link.first_unit == k else link.first_unit
                    if other in known:
                        continue
                    self.place(units[other], [lk for lk in self.sound_links(self.units.touching[other])
                                              if (lk.second_unit if lk.first_unit == other else lk.first_unit)
                                              in known])
                    known.add(other)
                    queue.append(other)
            rest = [name for name in waiting if name not in known]
            if not rest:
                return
            # A part of the graph with no anchor: its first unit stays where it starts.
            self.anchored.append(rest[0])
            known.add(rest[0])
            queue.append(rest[0])

    def place(self, unit: Unit, links: Sequence[Link]) -> None:
        """Place ``unit`` from its ``links`` to known units: establish each, then all by least motion.

        A rough unit first tries least motion from its guess. An unknown one establishes
        each relation in turn (skipping those whose faces or axes already meet: the
        loop error's equalities, cheaper than the whole check); then every relation is
        checked, and least motion closes what the later ones undid.
        """
        self.placed.append(unit.name)
        if unit.state == ROUGH and close(links, self.poses, [unit.name], self.lengths, self.tol) \
                and self.verify(links):
            return
        for link in links:
            if not self.meets(link):
                self.establish(unit.name, link)
        if not self.verify(links):
            close(links, self.poses, [unit.name], self.lengths, self.tol)
            self.verify(links)

    def meets(self, link: Link) -> bool:
        """Do the link's faces or axes meet already (the loop error's equalities, not its overlap or depth)?"""
        error = link.error(self.poses, self.tol, equalities_only=True)
        return bool(np.max(np.abs(error)) < 0.5)

    def verify(self, links: Iterable[Link]) -> bool:
        """Check each link the loader's way; remember those that hold (until one of their units moves)."""
        ok = True
        for link in links:
            if self.holds(link):
                self.verified.add(link.index)
            else:
                self.verified.discard(link.index)
                ok = False
        return ok

    def establish(self, unit: str, link: Link) -> None:
        """REL-ESTABLISH: the least motion of ``unit`` that makes ``link`` hold by itself."""
        a, b = link.placed(self.poses)
        try:
            if link.kind == "against":
                moving, fixed = (a, b) if link.first_unit == unit else (b, a)
                M = relation_motion("against", moving, fixed, self.tol)
            else:
                M = relation_motion(link.kind, a, b, self.tol)
                if link.first_unit != unit:  # the hole's body moves: the inverse, relative to the shaft
                    M = invert_transform(M)
        except (KRError, ValueError):
            return  # no motion of this one relation alone makes it hold: the least-motion steps try
        self.poses[unit] = M @ self.poses[unit]

    def close_loops(self) -> None:
        """Close what still fails, by least motion over a growing neighbourhood of movable units."""
        failing = [lk for lk in self.sound_links(self.links) if lk.index not in self.verified and not self.holds(lk)]
        done: set[int] = set()
        for link in failing:
            if link.index in done or self.holds(link):
                continue
            group, closed = self.close_near(link)
            if not closed:
                self.clashes.append(self.clash(group))
                done.update(i for i in self.neighbourhood_links(group))

    def movable_ends(self, link: Link, given: bool = True) -> list[str]:
        """The ends of ``link`` the solver may move (``given``: those whose pose the file gives too)."""
        return [u for u in dict.fromkeys((link.first_unit, link.second_unit))
                if self.units.units[u].movable and (given or self.units.units[u].state != GIVEN)]

    def neighbourhood_links(self, group: Sequence[str]) -> list[int]:
        return sorted({i for u in group for i in self.units.touching[u] if i in self.links and i not in self.unsound})

    def close_near(self, link: Link) -> tuple[list[str], bool]:
        """Close ``link`` by moving a growing neighbourhood of units; (the last group tried, closed).

        The rough and unknown units around it are tried first, so that a pose the file
        gives moves only when no other way closes the loop (a crank given at 60 degrees
        stays there while its coupler and rocker are placed); then the given ones too.
        """
        group: list[str] = []
        for given in (False, True):
            group, closed = self._grow_and_close(link, given)
            if closed:
                return group, True
        return group, False

    def _grow_and_close(self, link: Link, given: bool) -> tuple[list[str], bool]:
        group = self.movable_ends(link, given)
        if not group:
            return group, False
        while True:
            links = self.sound_links(self.neighbourhood_links(group))
            saved = {u: self.poses[u] for u in group}
            if close(links, self.poses, group, self.lengths, self.tol) and all(self.holds(lk) for lk in links):
                return group, True
            self.poses.update(saved)
            # Grow ring by ring until the group has doubled (a loop through many units,
            # a nudged grid whose every block must turn, is tried whole soon, not ring by ring).
            grown = ring = group
            while True:
                ring = list(dict.fromkeys([*grown, *(u for lk in self.sound_links(self.neighbourhood_links(grown))
                                                     for u in self.movable_ends(lk, given))]))
                if len(ring) == len(grown) or len(ring) >= 2 * len(group) or len(ring) > MAX_NEIGHBOURHOOD:
                    break
                grown = ring
            grown = ring if len(ring) <= MAX_NEIGHBOURHOOD else grown
            if len(grown) == len(group) or len(grown) > MAX_NEIGHBOURHOOD:
                return group, False
            group = grown

    # ------------------------------------------------------------------ clashes
    def closes(self, links: Sequence[Link], group: Sequence[str]) -> bool:
        """Can ``links`` all hold, moving ``group``? Tried from where the units are, and again
        after REL-ESTABLISH of each link that fails (least-motion steps cannot turn a shaft
        the half turn a hole the other way round asks; establishing can)."""
        saved = {u: self.poses[u] for u in group}
        ok = close(links, self.poses, group, self.lengths, self.tol) and all(self.holds(lk) for lk in links)
        if not ok:
            self.poses.update(saved)
            members = set(group)
            for link in links:
                if not self.holds(link):
                    mover = next((u for u in (link.first_unit, link.second_unit) if u in members), None)
                    if mover is not None:
                        self.establish(mover, link)
            ok = close(links, self.poses, group, self.lengths, self.tol) and all(self.holds(lk) for lk in links)
        self.poses.update(saved)
        return ok

    def clash(self, group: Sequence[str]) -> Clash:
        """A smallest set of the group's relations that cannot hold together (a deletion filter)."""
        indices = self.neighbourhood_links(group)
        keep = [self.links[i] for i in indices]
        why = "unsettled"
        if len(keep) <= MAX_CLASH_SEARCH:
            why = "together"
            for link in reversed(list(keep)):
                trial = [lk for lk in keep if lk is not link]
                if not self.closes(trial, group):
                    keep = trial
        saved = {u: self.poses[u] for u in group}
        close(keep, self.poses, group, self.lengths, self.tol)
        misses = tuple(tuple(self.misses(lk)) for lk in keep)
        self.poses.update(saved)
        units = tuple(dict.fromkeys(u for lk in keep for u in (lk.first_unit, lk.second_unit)))
        return Clash(tuple(lk.index for lk in keep), why, misses, units, _is_loop(keep, self.units))

    # ------------------------------------------------------------------ the result
    def solution(self) -> Solution:
        units = self.units.units
        placed = [n for n in self.placed if units[n].state == UNKNOWN]
        # Any other unit whose pose changed (a rough unit already where its relations hold
        # is not "moved": it only loses its mark).
        moved = [n for n, u in units.items() if u.state != UNKNOWN and not np.array_equal(self.poses[n], u.start)]
        # Also the units whose marks must go though nothing moved them (a rough part
        # attached to a stationary one): a solved file has every pose given.
        marked = {self.units.unit_of[n] for n in self.model.unsolved if n in self.units.unit_of}
        changed = set(self.placed) | set(moved) | set(self.anchored) | marked
        rewritten = tuple(n for n in units if n in changed)
        model, written, missing = _solved_model(self.model, self.units, self.poses, rewritten,
                                                check=not self.clashes)
        if missing and not self.clashes:  # the steps stopped short of the tolerance: say so, never write it
            self.clashes.append(Clash(tuple(missing), "unsettled",
                                      tuple(tuple(relation_misses(model, model.relations[i])) for i in missing),
                                      tuple(dict.fromkeys(u for i in missing
                                                          for u in self.units.ends(model.relations[i])))))
        if not self.clashes:
            # A gear places nothing (it couples turns): its axes must mesh wherever the rest put them.
            for i, rel in enumerate(model.relations):
                misses = relation_misses(model, rel) if rel.kind in COUPLINGS else []
                if misses:
                    self.clashes.append(Clash((i,), "unmeshed", (tuple(misses),),
                                              tuple(dict.fromkeys(self.units.ends(rel)))))
        return Solution(model, self.units, self.poses, tuple(placed), tuple(moved),
                        tuple(self.anchored), tuple(self.clashes), self.links, written)


def _is_loop(links: Sequence[Link], units: Units) -> bool:
    """Do the links close a loop, fixed units counting as one ground? (More edges than a forest has.)"""
    graph = nx.MultiGraph()
    graph.add_edges_from(tuple(u if units.units[u].movable else "<fixed>" for u in (link.first_unit, link.second_unit))
                         for link in links)
    return bool(graph.number_of_edges() > graph.number_of_nodes() - nx.number_connected_components(graph))


def _solved_model(model: AssemblyModel, units: Units, poses: dict[str, np.ndarray],
                  changed: Sequence[str], check: bool = True
                  ) -> tuple[AssemblyModel, dict[str, dict[str, object]], list[int]]:
    """``model`` with the changed units' objects at their new poses, as the file will write them.

    Each new pose is written in the file's form, noise rounded away
    (:func:`kr.model.writer.pose_to_yaml`), and the model holds exactly what that form
    reads back as; every relation touching a rewritten object is then checked the loader's
    way (:func:`kr.model.relations.relation_misses`), and an object of one that the
    rounding broke is written as its full-precision matrix instead. Returns the model, the
    forms written (by object) and the relations that still miss (none but for a solve that did not converge). Without
    ``check`` (relations clash: the poses are the best found, reported and never written)
    each takes its tidy form unchecked.
    """
    tol = model.tolerance
    world = dict(model.body2world)
    objects: dict[str, ObjectModel] = dict(model.objects)
    members = {m for u in changed for m in units.units[u].objects}
    names = [o for o in model.objects if o in members]
    for name in names:
        world[name] = poses[units.unit_of[name]] @ units.units[units.unit_of[name]].object2unit[name]
    # Not those carried by their rigid assembly: their poses relative to it stay.
    own = [n for n in names if units.unit_of.get(model.objects[n].parent or "") != units.unit_of[n]]
    exact = {}
    for name in own:
        parent = model.objects[name].parent
        exact[name] = invert_transform(world[parent] if parent is not None else np.eye(4)) @ world[name]

    def written(forms: dict[str, dict[str, object]]) -> AssemblyModel:
        for name in own:
            form = forms[name]
            objects[name] = replace(model.objects[name], body2parent=matrix_from_written(form), pose_written=form,
                                    pose_state=GIVEN)
        for name in names:  # parents first, as the model lists them
            parent = objects[name].parent
            world[name] = (world[parent] if parent is not None else np.eye(4)) @ objects[name].body2parent
        return replace(model, objects=objects, body2world=world)

    # Tidiest first: each number to the fewest decimals within a tenth of its tolerance
    # (a shaft stopped 1e-7 short of its end written 35, not 34.999999907); then as the
    # writer rounds computed poses; then every bit. Each object takes the first form in
    # which every relation it is in holds by the loader's check.
    def form(name: str, rung: int) -> dict[str, object]:
        m = exact[name]
        if rung == 0:
            obj = model.objects[name]
            if obj.pose_written is not None and np.array_equal(m, obj.body2parent):
                # A rough pose nothing moved keeps the form the file gave it (its mark goes).
                return {k: _plain(v) for k, v in obj.pose_written.items() if k != "rough"}
            return _tidy(m, tol, units.units[units.unit_of[name]].length)
        if rung == 1:
            return pose_to_yaml(m, tol)
        return {"matrix": [[float(x) for x in row] for row in m.tolist()]}

    rung = dict.fromkeys(own, 0)
    by_unit: dict[str, list[str]] = {}
    for m in names:
        by_unit.setdefault(units.unit_of[m], []).append(m)
    carried = {n: by_unit[units.unit_of[n]] for n in own}
    relations_of: dict[str, list[int]] = {n: [] for n in names}
    for i, rel in enumerate(model.relations):
        for o in dict.fromkeys(rel.objects):
            if o in relations_of:
                relations_of[o].append(i)
    # Only where a written form is not the solved pose to the last bit can a relation that
    # held now miss: the relations of the objects so written and of all their units carry.
    forms = {n: form(n, 0) for n in own}
    solved = written(forms)
    if not check:  # relations clash: these are the best poses found, reported, never written
        return solved, forms, []
    suspects = {n for n in own if not np.array_equal(solved.objects[n].body2parent, exact[n])}
    while True:
        checked = sorted({i for n in suspects for m in carried[n] for i in relations_of[m]})
        missing = [i for i in checked if relation_misses(solved, model.relations[i])]
        climbing = {o for i in missing for o in model.relations[i].objects if o in rung and rung[o] < 2}
        if not missing or not climbing:
            break
        for o in climbing:
            rung[o] += 1
            forms[o] = form(o, rung[o])
        solved = written(forms)
        suspects = climbing | {o for i in missing for o in model.relations[i].objects if o in rung}
    return solved, forms, missing


def _plain(value: object) -> object:
    """A written form's numbers as the file wrote them (whole numbers without a point)."""
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return plain_number(value) if isinstance(value, float) else value


def _tidy(m: np.ndarray, tol: Tolerance, length: float) -> dict[str, object]:
    """A pose's file form with each number to the fewest decimals within a tenth of its tolerance:
    a coordinate within a tenth of the linear one, an angle within what moves a point
    ``length`` from the origin by as much (or a tenth of the angular one, if less)."""
    form = pose_to_yaml(m, tol)
    if "matrix" in form:
        return form
    out: dict[str, object] = {}
    turn = 0.1 * min(tol.angular, tol.linear / max(length, 1.0))
    for key, within in (("xyz", 0.1 * tol.linear), ("rpy", math.degrees(turn))):
        if key in form:
            values = [plain_number(rounded(float(x), within)) for x in form[key]]
            if any(values):
                out[key] = values
    return out or {"xyz": [0, 0, 0]}  # at the identity: said so, not an empty mapping


def solve(model: AssemblyModel) -> Solution:
    """Place the rough and unknown objects of ``model`` and close every relation that fails."""
    return _Solver(model).run()

