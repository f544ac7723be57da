"""The assembled product as the planner sees it: rigid units, their solids, and how each touches the others.

- :class:`Contact` -- one relation between two units, seen from one of them: what it
  lets that unit do as it leaves (an against's half-space, a fit's or thread's axis).
- :class:`Scene` -- the units (:mod:`kr.solve.units`: a body, a rigid assembly, or
  objects attached to each other; nothing the file glued is taken apart), each unit's
  solids at its assembled pose, its contacts, and the base (the stationary units, or the
  file's first unit when nothing is stationary), which never leaves.
- :func:`scene_of` -- the scene of a model whose relations all hold.
- :func:`primary_fit` -- the fit a piece goes in by; :func:`clashes` -- bodies that
  interpenetrate where they are, which no sequence can build.

Why units: a part of a rigid assembly or an attached object cannot leave alone, and a
unit's solids move as one; the planner never moves anything, it only takes units away,
so the assembled poses are the geometry throughout.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from kr.geometry.collision import SOLID_KINDS, Solid, colliding_pairs, penetrations, solid_from_object
from kr.geometry.curved import contact_of, is_curved_against
from kr.geometry.features import PlacedFeature
from kr.geometry.sweep import Solids, reach_on
from kr.geometry.tolerance import Tolerance
from kr.model.assembly import AssemblyModel, Relation
from kr.solve.units import FIXED, units_of

__all__ = ["Contact", "Scene", "scene_of", "primary_fit", "clashes", "AGAINST", "FIT", "THREAD"]

AGAINST, FIT, THREAD = "against", "fit", "thread"


@dataclass(frozen=True)
class Contact:
    """A relation between ``unit`` and ``other``, as it binds ``unit`` leaving.

    ``kind`` against, fit or thread. For an against, ``normal`` is the other's face
    normal: ``unit`` may go only where ``d . normal >= 0``, and lifts off where it is
    positive. For a fit or thread, ``normal`` is the way out: the direction that draws
    ``unit``'s shaft out of the hole, or its hole off the shaft's tip; a fit may also
    be left the other way along the axis (a shaft pushed on through a through hole), a
    thread only unscrewed. ``index`` is the relation's place in ``model.relations``;
    ``own`` and ``theirs`` the features of ``unit`` and of ``other``.
    """

    index: int
    relation: Relation
    unit: str
    other: str
    kind: str
    normal: tuple[float, float, float]
    own: str
    theirs: str
    through: bool = True
    slides: tuple[tuple[float, float, float], ...] = ()


@dataclass
class Scene:
    """The units of an assembled model, their solids and contacts; ``order`` is each unit's place in the file."""

    model: AssemblyModel
    tol: Tolerance
    units: dict[str, tuple[str, ...]]
    unit_of: dict[str, str]
    solids: dict[str, list[Solid]]
    primitives: dict[str, list[str]]
    contacts: dict[str, list[Contact]]
    base: frozenset[str]
    order: dict[str, int] = field(default_factory=dict)
    overlaps: dict[tuple[str, str], bool] = field(default_factory=dict)
    touches: list[tuple[str, str]] | None = None

    @property
    def movable(self) -> list[str]:
        """The units that leave, in file order."""
        return [u for u in self.units if u not in self.base]

    def radius(self, unit: str, centre: np.ndarray | None = None) -> float:
        """The radius of a sphere about ``centre`` (default the unit's own) holding the unit's solids."""
        c = self.centre(unit) if centre is None else centre
        return max((float(np.linalg.norm(np.asarray(s.body2world)[:3, 3] - c)) + s.bounding_radius
                    for s in self.solids[unit]), default=0.0)

    def overlap(self, unit: str, other: str) -> bool:
        """Do the two units' solids interpenetrate where they are? Tested once a pair: nothing moves.

        The first question tests every pair a fit or thread joins, in one batch."""
        key = (unit, other) if unit <= other else (other, unit)
        if not self.overlaps:
            self._test_overlaps({(c.unit, c.other) for cs in self.contacts.values() for c in cs
                                 if c.kind != AGAINST} | {key})
        found = self.overlaps.get(key)
        if found is None:
            self._test_overlaps({key})
            found = self.overlaps[key]
        return found

    def _test_overlaps(self, pairs: set[tuple[str, str]]) -> None:
        keys = sorted({(a, b) if a <= b else (b, a) for a, b in pairs} - set(self.overlaps))
        first: list[Solid] = []
        second: list[Solid] = []
        owner: list[int] = []
        for k, (a, b) in enumerate(keys):
            for s in self.solids[a]:
                for t in self.solids[b]:
                    first.append(s)
                    second.append(t)
                    owner.append(k)
        hit = np.zeros(len(keys), dtype=bool)
        if first:
            deep = penetrations(first, second, self.tol) > self.tol.linear
            np.logical_or.at(hit, np.asarray(owner), deep)
        self.overlaps.update(zip(keys, hit.tolist(), strict=True))

    def touching(self, units: Sequence[str]) -> list[tuple[str, str]]:
        """The pairs of ``units`` whose solids touch (or overlap) where they are: within the linear tolerance.

        Found once for every unit (nothing moves), then kept."""
        if self.touches is None:
            self.touches = self._touching(list(self.units))
        among = set(units)
        return [p for p in self.touches if p[0] in among and p[1] in among]

    def _touching(self, units: Sequence[str]) -> list[tuple[str, str]]:
        names = [u for u in units for _ in self.solids[u]]
        solids = [s for u in units for s in self.solids[u]]
        if len(solids) < 2:
            return []
        centre = np.array([np.asarray(s.body2world)[:3, 3] for s in solids])
        radius = np.array([s.bounding_radius for s in solids])
        first: list[Solid] = []
        second: list[Solid] = []
        pairs: list[tuple[str, str]] = []
        for i in range(len(solids) - 1):  # one row at a time: memory linear in the solids
            gap = np.linalg.norm(centre[i + 1:] - centre[i], axis=1) - radius[i + 1:] - radius[i]
            for j in (np.flatnonzero(gap <= self.tol.linear) + i + 1).tolist():
                if names[i] != names[j]:
                    first.append(solids[i])
                    second.append(solids[j])
                    pairs.append((names[i], names[j]))
        if not pairs:
            return []
        near = penetrations(first, second, self.tol) >= -self.tol.linear
        return list(dict.fromkeys(p for p, t in zip(pairs, near.tolist(), strict=True) if t))

    def centre(self, unit: str) -> np.ndarray:
        """The mean of the unit's solids' centres (its own pose's origin when it has none)."""
        if not self.solids[unit]:
            return np.asarray(self.model.body2world[unit], dtype=np.float64)[:3, 3]
        return np.mean([np.asarray(s.body2world)[:3, 3] for s in self.solids[unit]], axis=0)


def _unit_vector(v: np.ndarray) -> tuple[float, float, float]:
    n = float(np.linalg.norm(v))
    return (float(v[0] / n), float(v[1] / n), float(v[2] / n))


def _contacts(model: AssemblyModel, index: int, rel: Relation, unit_of: dict[str, str]) -> list[Contact]:
    """The relation as each of its two units sees it (none when both ends are one unit)."""
    a, b = (unit_of[o] for o in rel.objects)
    if a == b or rel.kind not in (AGAINST, FIT, THREAD):
        return []
    first, second = model.placed(rel.first), model.placed(rel.second)
    if rel.kind == AGAINST and is_curved_against(first.feature, second.feature):
        return _curved_contacts(index, rel, a, b, first, second)
    if rel.kind == AGAINST:
        # Each may leave along the other's face normal.
        return [Contact(index, rel, a, b, AGAINST, _unit_vector(second.axis), rel.first, rel.second,
                        slides=(_unit_vector(second.xdir), _unit_vector(second.ydir))),
                Contact(index, rel, b, a, AGAINST, _unit_vector(first.axis), rel.second, rel.first,
                        slides=(_unit_vector(first.xdir), _unit_vector(first.ydir)))]
    # The shaft's axis points into the hole: its unit draws it out backwards, the hole's unit slides off its tip.
    through = rel.kind == FIT and _opens_at_both_ends(model, second)
    return [Contact(index, rel, a, b, rel.kind, _unit_vector(-first.axis), rel.first, rel.second, through),
            Contact(index, rel, b, a, rel.kind, _unit_vector(first.axis), rel.second, rel.first, through)]


def _curved_contacts(index: int, rel: Relation, a: str, b: str, first: PlacedFeature,
                     second: PlacedFeature) -> list[Contact]:
    """A curved against (a side, a sphere, a seated sphere) as each unit sees it: each may leave along the
    contact's normal away from the other (a seated sphere out of the hole's mouth), or slide across it."""
    contact = contact_of(first, second)
    if contact.normal is None:  # a sphere seated in a hole's mouth: out along the hole's axis
        hole = second if second.feature.kind == "hole" else first
        n = np.asarray(hole.axis, dtype=np.float64)
        if hole is first:
            n = -n
    else:
        n = np.asarray(contact.normal, dtype=np.float64)
        if float(n @ (np.asarray(first.origin) - np.asarray(second.origin))) < 0.0:
            n = -n  # from the second's surface towards the first's
    along = contact.roll if contact.roll is not None else _across_any(n)
    slides = (_unit_vector(along), _unit_vector(np.cross(n, along)))
    return [Contact(index, rel, a, b, AGAINST, _unit_vector(n), rel.first, rel.second, slides=slides),
            Contact(index, rel, b, a, AGAINST, _unit_vector(-n), rel.second, rel.first, slides=slides)]


def _across_any(n: np.ndarray) -> np.ndarray:
    """A unit vector at right angles to ``n``."""
    trial = np.array([1.0, 0.0, 0.0]) if abs(float(n[0])) < 0.9 else np.array([0.0, 1.0, 0.0])
    v = np.cross(n, trial)
    return v / np.linalg.norm(v)


def _opens_at_both_ends(model: AssemblyModel, hole: PlacedFeature) -> bool:
    """Is the hole through its body: said so, or as deep as the body is from the mouth along the axis?"""
    feature = hole.feature
    if feature.through or feature.depth is None:
        return True
    body = model.objects[feature.object]
    if body.shape not in SOLID_KINDS:
        return False
    solid = Solids([solid_from_object(body, model.body2world[feature.object])])
    into = -np.asarray(hole.axis, dtype=np.float64)
    far = float(solid.centre[0] @ into + reach_on(solid.R, solid.half, solid.round, into[None, None, :])[0, 0])
    return float(feature.depth) >= far - float(hole.origin @ into) - model.tolerance.linear


def primary_fit(scene: Scene, contacts: Sequence[Contact]) -> Contact | None:
    """The fit or thread a piece goes in by: a thread, else the first fit whose partner its solids overlap where
    it is, else the first fit.

    The drivers let a body pass into the partner of the fit being made (and of fits made
    already), never into another: so the piece's approach is the insert of that fit,
    and the planner's sweep lets it through that partner alone.
    """
    # A thread first: the piece is screwed in along it, never pushed.
    axial = sorted((c for c in contacts if c.kind != AGAINST), key=lambda c: (c.kind != THREAD, c.index))
    for c in axial:
        if scene.overlap(c.unit, c.other):
            return c
    return axial[0] if axial else None


def clashes(scene: Scene) -> list[tuple[str, str, float]]:
    """Bodies of different units that interpenetrate where they are, and by how much, but those a fit or a
    thread joins (the drivers let those overlap): a product no motion could put together."""
    solids = {name: solid for u in scene.units for name, solid in zip(scene.primitives[u], scene.solids[u],
                                                                        strict=True)}
    unit_of = {name: u for u in scene.units for name in scene.primitives[u]}
    exempt = {frozenset((a, b)) for u in scene.units for a in scene.primitives[u] for b in scene.primitives[u]}
    exempt |= {frozenset((c.own.split(".")[0], c.theirs.split(".")[0]))
               for cs in scene.contacts.values() for c in cs if c.kind != AGAINST}
    return [(a, b, depth) for a, b, depth in colliding_pairs(solids, exempt, scene.tol) if unit_of[a] != unit_of[b]]


def scene_of(model: AssemblyModel) -> Scene:
    """The scene of an assembled ``model`` (every relation holding)."""
    found = units_of(model)  # a joint's bodies are one unit: no task makes a joint, so a mechanism stays whole
    units = {name: unit.objects for name, unit in found.units.items()}
    solids: dict[str, list[Solid]] = {}
    primitives: dict[str, list[str]] = {}
    for name, objects in units.items():
        prims = [o for o in objects if model.objects[o].shape in SOLID_KINDS]
        primitives[name] = prims
        solids[name] = [solid_from_object(model.objects[o], model.body2world[o]) for o in prims]
    contacts: dict[str, list[Contact]] = {u: [] for u in units}
    for index, rel in enumerate(model.relations):
        for contact in _contacts(model, index, rel, found.unit_of):
            contacts[contact.unit].append(contact)
    fixed = frozenset(n for n, u in found.units.items() if u.state == FIXED)
    order = {u: i for i, u in enumerate(units)}
    scene = Scene(model, model.tolerance, units, dict(found.unit_of), solids, primitives, contacts, fixed, order)
    if not fixed and units:
        # Nothing stationary: the first unit of the file stays, as a file lists the base first.
        scene.base = frozenset((next(iter(units)),))
    return scene
