"""Assembly by disassembly: take units away from the product one at a time, each along a way that is clear.

Glossary: a *piece* is what leaves in one step, a unit or a subassembly (a connected
set of units); a piece's *ways* are the directions its relations with what stays admit
(:mod:`kr.plan.directions`); its *blockers* along a way are the units its solids would
meet on the way to clear of the whole product (:mod:`kr.geometry.sweep`).

- :class:`Removal` -- one step of the disassembly: the piece, its way, how far it went
  to be clear of what was left, the relations it broke.
- :class:`Stuck` -- one unit that cannot leave, with what holds it each way.
- :func:`disassemble` -- the removals, last assembled first, or :class:`Interlocked`.

The blocking relation (which unit blocks which along which way) is computed once per
piece and way, against every unit, and kept: as units leave, a piece's count of
blockers still present goes down, and it is looked at again only when that count
reaches zero or its relations change (a partner left, so more ways are admitted). Units
are tried best first (a heap): those that lift off or go straight up before those that slide, the last in
the file first (so that the assembly follows the file's order where it can; or the
first, for a second plan to compare), each by the previous step's way first (fewer turns
of the base). When no single unit can leave,
connected sets of units are tried, fewest first; their insides are then taken apart in
turn (:func:`disassemble` on the piece alone).
"""

from __future__ import annotations

import heapq
from collections.abc import Iterable
from dataclasses import dataclass, field

import networkx as nx
import numpy as np

from kr.errors import KRError
from kr.geometry.sweep import Solids, first_deepening, meetings
from kr.plan.directions import Way, way_key, ways_out
from kr.plan.report import stuck_text
from kr.plan.scene import Contact, Scene, primary_fit

__all__ = ["Removal", "Stuck", "Interlocked", "OverBudget", "Stats", "disassemble", "MAX_PIECE"]

#: The most units a subassembly tried as one piece may have.
MAX_PIECE = 6
#: The most subassemblies tried, each time no unit can leave, before giving up.
MAX_SETS = 256


@dataclass(frozen=True)
class Removal:
    """``piece`` (units, file order) left along ``way``, ``distance`` to clear of what was left, breaking ``broken``.

    A subassembly's ``inside`` are its own removals, down to its ``base``."""

    piece: tuple[str, ...]
    way: Way
    distance: float
    broken: tuple[Contact, ...]
    inside: tuple[Removal, ...] = ()
    base: str | None = None


@dataclass(frozen=True)
class Stuck:
    """A unit that cannot leave: each admitted way with the units (and their solids) met on it.

    ``held``: the partners whose relations admit no way at all (then ``blocked`` is empty)."""

    unit: str
    blocked: tuple[tuple[tuple[float, float, float], tuple[tuple[str, str], ...]], ...]
    held: tuple[str, ...]


class Interlocked(KRError):
    """No piece can leave what is left: ``stuck`` says what holds each unit, ``core`` the interlocked units.

    ``clashes`` are bodies that interpenetrate where they are, with no fit between them
    (``(body, body, depth)``): no motion can bring them there, so nothing is searched.
    ``gave_up``: not every subassembly was tried (:data:`MAX_PIECE`, :data:`MAX_SETS`), so
    the stuck units may yet come apart some other way."""

    def __init__(self, message: str, stuck: tuple[Stuck, ...], core: tuple[str, ...],
                 clashes: tuple[tuple[str, str, float], ...] = (), gave_up: bool = False) -> None:
        super().__init__(message)
        self.stuck = stuck
        self.core = core
        self.clashes = clashes
        self.gave_up = gave_up


class OverBudget(KRError):
    """A search given at most so many sweeps (a second opinion, not the plan itself) went over them."""


@dataclass
class Stats:
    """What the search cost: blocking sweeps made (piece and way), pieces looked at, subassemblies tried."""

    sweeps: int = 0
    work: int = 0  # pairs tested and poses sampled by the sweeps
    looks: int = 0
    sets: int = 0
    per_step: list[int] = field(default_factory=list)


#: A piece, a way (rounded), and the fit it goes in by: its own body and the body holding the other side.
_Key = tuple[tuple[str, ...], tuple[float, float, float], tuple[str, str] | None]


class _Search:
    def __init__(self, scene: Scene, units: Iterable[str], base: frozenset[str], stats: Stats,
                 last_first: bool = True, most_sweeps: int | None = None) -> None:
        self.scene = scene
        self.last_first = last_first
        self.most_sweeps = most_sweeps
        self.tol = scene.tol
        self.present: set[str] = set(units) | set(base)
        self.base = base
        self.stats = stats
        self.previous: tuple[float, float, float] | None = None
        self.sets = 0  # subassemblies tried where the search is stuck now: MAX_SETS bounds each stuck point
        # The obstacles a sweep tests, made once: every unit's solids, with their units and bodies;
        # a sweep looks at the rows of units present when it is made (one that left never comes back).
        self.others = [u for u in scene.units if u in self.present]
        self.obstacles = Solids([s for u in self.others for s in scene.solids[u]])
        self.obstacle_unit = [u for u in self.others for _ in scene.solids[u]]
        self.obstacle_name = [p for u in self.others for p in scene.primitives[u]]
        self.rows_of: dict[str, list[int]] = {}
        for i, u in enumerate(self.obstacle_unit):
            self.rows_of.setdefault(u, []).append(i)
        self.here = np.ones(len(self.obstacle_unit), dtype=bool)
        self.row_of_name = {name: i for i, name in enumerate(self.obstacle_name)}
        # (piece, way key) -> {unit: (t, its solid met first)}; the reverse: unit -> the (piece, way) it blocks.
        self.blockers: dict[_Key, dict[str, tuple[float, str]]] = {}
        self.waiting: dict[_Key, int] = {}
        self.blocks: dict[str, list[_Key]] = {}
        self.heap: list[tuple[int, int, tuple[str, ...]]] = []

    # -- what a piece may do ----------------------------------------------------------
    def contacts(self, piece: tuple[str, ...]) -> list[Contact]:
        inside = set(piece)
        return [c for u in piece for c in self.scene.contacts[u] if c.other in self.present and c.other not in inside]

    def ways(self, piece: tuple[str, ...]) -> list[Way]:
        contacts = self.contacts(piece)
        axes = [] if contacts else [tuple(s.body2world[:3, k]) for u in piece for s in self.scene.solids[u]
                                    for k in range(3)]
        return ways_out(contacts, self.tol, self.previous, axes)

    def key(self, piece: tuple[str, ...], way: Way) -> _Key:
        primary = primary_fit(self.scene, self.contacts(piece)) if len(piece) == 1 else None
        pair = None if primary is None else (primary.own.split(".")[0], primary.theirs.split(".")[0])
        return (piece, way_key(way.d), pair)

    def met(self, piece: tuple[str, ...], way: Way) -> dict[str, tuple[float, str]]:
        """The units ``piece`` meets along ``way`` to clear of what is present, computed once: as units
        leave, those it met wait on fewer, and none it could meet comes back."""
        key = self.key(piece, way)
        exempt = key[2]
        found = self.blockers.get(key)
        if found is not None:
            return found
        self.stats.sweeps += 1
        if self.most_sweeps is not None and self.stats.work > self.most_sweeps:
            raise OverBudget(f"more than {self.most_sweeps} pairs and poses tested")
        solids = [s for u in piece for s in self.scene.solids[u]]
        names = [n for u in piece for n in self.scene.primitives[u]]
        movers = Solids(solids)
        rows = np.flatnonzero(self.without(piece))
        length = self._clear_length(movers, way.d, rows)
        # It goes in by its primary fit: the drivers let that fit's own body into the partner body, and no other.
        # Where the two do not overlap where they are (a pin in its hole), nothing needs letting through.
        through = -1
        if exempt is not None:
            row = self.row_of_name.get(exempt[1], -1)
            if row in rows and self.scene.overlap(self.scene.unit_of[exempt[0]], self.obstacle_unit[row]):
                through = row
        cost: list[int] = []
        t = meetings(movers, self.obstacles, rows[rows != through], way.d, length, self.tol, cost)
        keep = rows[rows != through].tolist()
        if exempt is not None and through >= 0:
            # The fit's own body may overlap its partner where it starts (a tenon is a feature, not a solid),
            # but not more on the way; the piece's other bodies may not enter it at all.
            own = [s for s, n in zip(solids, names, strict=True) if n == exempt[0]]
            others = [s for s, n in zip(solids, names, strict=True) if n != exempt[0]]
            partner = self.obstacles.solids[through]
            hit = min((first_deepening(s, partner, way.d, length, self.tol) for s in own), default=np.inf)
            if others:
                hit = min(hit, float(meetings(Solids(others), self.obstacles, np.array([through]), way.d, length,
                                              self.tol, cost)[0]))
            cost.append(len(own))
            keep.append(through)
            t = np.append(t, hit)
        self.stats.work += sum(cost)
        found = {}
        for j in np.flatnonzero(np.isfinite(t)).tolist():
            i = keep[j]
            unit = self.obstacle_unit[i]
            if unit not in found or t[j] < found[unit][0]:
                found[unit] = (float(t[j]), self.obstacle_name[i])
        self.blockers[key] = found
        present = sum(1 for u in found if u in self.present)
        self.waiting[key] = present
        for u in found:
            self.blocks.setdefault(u, []).append(key)
        return found

    def without(self, piece: tuple[str, ...]) -> np.ndarray:
        """The rows of the solids present, but the piece's own, as a mask."""
        mask = self.here.copy()
        for u in piece:
            mask[self.rows_of.get(u, [])] = False
        return mask

    def _clear_length(self, movers: Solids, d: tuple[float, float, float], rows: np.ndarray) -> float:
        """How far the movers go along ``d`` before every obstacle is behind them (bounding spheres)."""
        if not len(rows) or not len(movers):
            return 0.0
        direction = np.asarray(d)
        ahead = float(np.max(self.obstacles.centre[rows] @ direction + self.obstacles.radius[rows]))
        behind = float(np.min(movers.centre @ direction - movers.radius))
        return max(0.0, ahead - behind) + self.tol.linear

    def distance(self, piece: tuple[str, ...], d: tuple[float, float, float]) -> float:
        """How far ``piece`` goes along ``d`` to be clear of what is present now (bounding spheres)."""
        rows = np.flatnonzero(self.without(piece))
        movers = Solids([s for u in piece for s in self.scene.solids[u]])
        if not len(rows) or not len(movers):
            return 0.0
        direction = np.asarray(d)
        delta = self.obstacles.centre[rows][None, :, :] - movers.centre[:, None, :]
        along = delta @ direction
        perp2 = np.einsum("mok,mok->mo", delta, delta) - along ** 2
        reach2 = (movers.radius[:, None] + self.obstacles.radius[rows][None, :] + self.tol.linear) ** 2
        hit = perp2 < reach2
        if not hit.any():
            return 0.0
        return max(0.0, float(np.max(np.where(hit, along + np.sqrt(np.where(hit, reach2 - perp2, 0.0)), -np.inf))))

    # -- the heap ------------------------------------------------------------------------
    def push(self, piece: tuple[str, ...], tier: int) -> None:
        order = self.scene.order[piece[0]]
        heapq.heappush(self.heap, (tier, -order if self.last_first else order, piece))

    def free_way(self, piece: tuple[str, ...], lifts_only: bool) -> Way | None:
        """The best way ``piece`` may leave by now, or None; blocked ways are remembered to wait on."""
        self.stats.looks += 1
        for way in self.ways(piece):
            if lifts_only and not (way.lifts or way.upwards):
                continue
            self.met(piece, way)
            if self.waiting[self.key(piece, way)] == 0:
                return way
        return None

    def remove(self, piece: tuple[str, ...], way: Way) -> Removal:
        broken = tuple(self.contacts(piece))
        removal = Removal(piece, way, self.distance(piece, way.d), broken)
        partners = {c.other for c in broken}
        for u in piece:
            self.present.discard(u)
            self.here[self.rows_of.get(u, [])] = False
        self.previous = way.d
        # Those it blocked wait on one fewer; those it touched may leave other ways now.
        for u in piece:
            for key in self.blocks.get(u, ()):
                self.waiting[key] -= 1
                if self.waiting[key] == 0 and key[0][0] in self.present and len(key[0]) == 1:
                    self.push(key[0], 0)
        for u in partners:
            if u in self.present and u not in self.base:
                self.push((u,), 0)
        return removal

    def run(self, movable: Iterable[str]) -> list[Removal]:
        for u in movable:
            self.push((u,), 0)
        removals: list[Removal] = []
        while len(self.present) > len(self.base):
            if not self.heap:
                removal = self.subassembly()
                removals.append(removal)
                self.stats.per_step.append(self.stats.sweeps)
                continue
            tier, _, piece = heapq.heappop(self.heap)
            if piece[0] not in self.present:
                continue
            way = self.free_way(piece, lifts_only=tier == 0)
            if way is None:
                if tier == 0:
                    self.push(piece, 1)  # may still slide out, once nothing lifts
                continue
            removals.append(self.remove(piece, way))
            self.stats.per_step.append(self.stats.sweeps)
        return removals

    # -- when no unit can leave ------------------------------------------------------------
    def subassembly(self) -> Removal:
        """The first connected set of units, fewest first, that can leave whole; its inside taken apart."""
        left = [u for u in self.scene.units if u in self.present and u not in self.base]
        graph = nx.Graph()
        graph.add_nodes_from(left)
        for u in left:
            for c in self.scene.contacts[u]:
                if c.other in graph:
                    graph.add_edge(u, c.other)
        # Units touching with no relation between them may leave together too (a loose part wedged in).
        graph.add_edges_from(self.scene.touching(left))
        inner_error: Interlocked | None = None
        self.sets = 0
        # Every connected set tried, or only some (too many units, or the budget spent)?
        searched = {"all": all(len(part) <= MAX_PIECE for part in nx.connected_components(graph))}
        for piece in _connected_sets(graph, left, min(MAX_PIECE, len(left)), searched):
            if len(piece) < 2:
                continue
            self.sets += 1
            if self.sets > MAX_SETS:
                searched["all"] = False
                break
            self.stats.sets += 1
            way = self.free_way(piece, lifts_only=False)
            if way is None:
                continue
            inside_base = max(piece, key=lambda u: (self.scene.radius(u), -self.scene.order[u]))
            inner = _Search(self.scene, piece, frozenset((inside_base,)), self.stats, self.last_first,
                            self.most_sweeps)
            try:
                inside = inner.run([u for u in piece if u != inside_base])
            except Interlocked as err:
                inner_error = inner_error or err
                continue  # it leaves whole but cannot itself be taken apart: try another set
            removal = self.remove(piece, way)
            return Removal(removal.piece, removal.way, removal.distance, removal.broken, tuple(inside), inside_base)
        if inner_error is not None:
            raise inner_error  # a set could leave whole; what is wrong is inside it
        raise self.interlocked(left, gave_up=not searched["all"])

    def interlocked(self, left: list[str], gave_up: bool = False) -> Interlocked:
        stuck: list[Stuck] = []
        holds: dict[str, set[str]] = {}
        for u in left:
            piece = (u,)
            ways = self.ways(piece)
            blocked = []
            holds[u] = set()
            for way in ways:
                met = self.met(piece, way)
                here = tuple(sorted(((v, name) for v, (_, name) in met.items() if v in self.present),
                                    key=lambda item: self.scene.order[item[0]]))
                blocked.append((way.d, here))
                holds[u].update(v for v, _ in here)
            held = tuple(dict.fromkeys(c.other for c in self.contacts(piece))) if not ways else ()
            holds[u].update(held)
            stuck.append(Stuck(u, tuple(blocked), held))
        core = _core(left, holds)
        text = " | ".join(stuck_text(s) for s in stuck if s.unit in core)
        if gave_up:
            message = (f"no part can leave, and none of the subassemblies tried (at most {MAX_SETS} of at most "
                       f"{MAX_PIECE} units) can leave whole: the search gave up, so {', '.join(core)} may not be "
                       f"interlocked: {text}")
        else:
            message = f"no part or subassembly can leave; interlocked: {text}"
        return Interlocked(message, tuple(stuck), core, gave_up=gave_up)


def _connected_sets(graph: nx.Graph, order: list[str], most: int,
                    searched: dict[str, bool]) -> Iterable[tuple[str, ...]]:
    """Connected sets of ``graph``'s nodes, fewest first, each in ``order``; at most ``most`` nodes.

    A level of more than :data:`MAX_SETS` sets is cut to its first, and ``searched["all"]`` set False."""
    rank = {u: i for i, u in enumerate(order)}
    level = {frozenset((u,)) for u in order}
    for size in range(1, most + 1):
        for s in sorted(level, key=lambda s: sorted(rank[u] for u in s)):
            yield tuple(sorted(s, key=rank.__getitem__))
        if size == most:
            return
        grown: set[frozenset[str]] = set()
        for s in level:
            for u in s:
                for v in graph.neighbors(u):
                    if v not in s:
                        grown.add(s | {v})
        level = grown
        if len(level) > MAX_SETS:
            searched["all"] = False
            level = set(sorted(level, key=lambda s: sorted(rank[u] for u in s))[:MAX_SETS])


def _core(left: list[str], holds: dict[str, set[str]]) -> tuple[str, ...]:
    """The stuck units that hold one another (sink components of "held by"); the rest are only behind them."""
    graph = nx.DiGraph()
    graph.add_nodes_from(left)
    for u in left:
        for v in holds[u]:
            if v in graph:
                graph.add_edge(u, v)
    condensed = nx.condensation(graph)
    core: set[str] = set()
    for node in condensed.nodes:
        if condensed.out_degree(node) == 0:
            core.update(condensed.nodes[node]["members"])
    return tuple(u for u in left if u in core)


def disassemble(scene: Scene, stats: Stats | None = None, last_first: bool = True,
                most_sweeps: int | None = None) -> list[Removal]:
    """The removals taking ``scene``'s product apart down to its base, first removed first.

    Among the units free to leave, the last in the file goes first (``last_first``, so that
    the building follows the file), or the first. Raises :class:`Interlocked` when what is
    left cannot be taken further apart; :class:`OverBudget` when ``stats.work`` (pairs
    tested and poses sampled) passes ``most_sweeps``.
    """
    search = _Search(scene, scene.movable, scene.base, stats if stats is not None else Stats(), last_first,
                     most_sweeps)
    return search.run(reversed(scene.movable))

