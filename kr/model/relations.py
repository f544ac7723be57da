"""The relations of an assembly file, read once every object is known, and checked in the poses.

- :func:`read_relations` -- every ``relations:`` list (the file's first, then each
  assembly's in object order) into :class:`~kr.model.assembly.Relation` values: the
  kind's form (``against: [A.f, B.g]``, ``fit: [S.shaft, H.h]`` or ``{shaft, hole,
  kind, clearance}``, ``thread: {shaft, hole, pitch, clearance}``, ``attached: [A, B]``,
  ``joint: {kind, bodies, origin, axis, pitch, limits, value}``: :mod:`kr.model.joint_reader`),
  the features' kinds, the owner (the innermost assembly holding both objects), and
  whether it holds in the poses (:func:`relation_misses`' check).
- :func:`relation_misses` -- by how much a relation of a model misses in its poses,
  asked as the loader asks it: :func:`kr.geometry.relation_check.check_relation`, the
  file's tolerance, the fit's clearance or else the file's.
- :class:`RelationsRead` -- the relations, and the pairs named by relations that did
  not hold (a task of the file may still break them).
- :class:`RelationMiss` -- the problem of a relation that does not hold in the poses
  given but may in others (its sizes fit): one that moving the bodies can mend.

A relation naming an object whose pose is rough or unknown (its own or an enclosing
assembly's) is not checked in the poses: it need not hold until the solver has placed
the object. Nor is any relation when the caller says ``must_hold=False`` (the solver's
lenient load): one that misses is kept like one that holds. Either way a fit or thread
whose sizes fit in no pose (a shaft larger than its hole) is refused still.

A second relation between the same two features (or objects) is refused: it says
nothing new, and breaking one would leave the other holding.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any, NamedTuple

from kr.errors import Problem
from kr.geometry.curved import pair_of, surface_text
from kr.geometry.features import Feature, PlacedFeature, place
from kr.geometry.gears import COUPLINGS, Mesh, MeshError, mesh_between, spacing_misses
from kr.geometry.relation_check import check_relation, profile_misses
from kr.geometry.tolerance import Tolerance
from kr.model.assembly import FIT_KINDS, RELATION_KINDS, AssemblyModel, Relation
from kr.model.joint_reader import read_joint
from kr.model.joints import JOINT_KEYS
from kr.model.numbers import GAP, LENGTH, Range
from kr.model.objects import ObjectTable
from kr.model.readers import Reader, got, got_keys
from kr.model.references import References
from marked_yaml.reader import Mark, mark_of

__all__ = ["read_relations", "relation_misses", "coupling_misses", "RelationsRead", "RelationMiss", "VERBS",
           "COUPLING_KEYS"]

#: How a relation of each kind reads in a message: ``A.f fits B.g``.
VERBS = {"against": "against", "fit": "fits", "thread": "threads into", "attached": "attached to",
         "joint": "jointed to", "gear": "geared to", "belt": "belted to"}
#: The keys of a ``gear:`` or ``belt:`` mapping, and the range of its ratio (either sign).
COUPLING_KEYS = ("a", "b", "ratio")
RATIO = Range(-1e6, 1e6, "a ratio from -1e6 to 1e6, at least 1e-6 either way")


def _position(mark: Any) -> tuple[int, int]:
    return (mark.line, mark.column) if isinstance(mark, Mark) else (0, 0)


def fit_kind_problem(given: Any, keyed: bool) -> str | None:
    """What is wrong with a fit kind a file gives (a fit's or an insert's ``kind``), or None.

    ``keyed``: the profiles are rectangular, so the kind must be ``key``, and only then."""
    if given not in FIT_KINDS:
        return f"expected fit kind 'circular', 'restricted' or 'key', got {got(given)}"
    if (given == "key") != keyed:
        return f"fit kind {given!r} does not suit {'rectangular' if keyed else 'circular'} profiles"
    return None


class RelationMiss(Problem):
    """A relation that does not hold in the poses given, though its sizes fit: moving the
    bodies can make it hold (``kr check`` says that ``kr solve`` does)."""


def relation_misses(model: AssemblyModel, relation: Relation) -> list[str]:
    """By how much ``relation`` misses in ``model``'s poses ([] when it holds), checked as the loader checks it.

    The file's tolerance, and a fit's or thread's own clearance or else the file's; an
    ``attached`` has no geometry and always holds, and so does a joint in the poses it
    was read in (they are where its value is).
    """
    if relation.kind in ("attached", "joint"):
        return []
    if relation.kind in COUPLINGS:
        return coupling_misses(relation, model.placed(relation.first), model.placed(relation.second), model.tolerance)
    return check_relation(relation.kind, model.placed(relation.first), model.placed(relation.second),
                          model.tolerance, relation.pitch, model.clearance_of(relation))


def coupling_misses(relation: Relation, a: PlacedFeature, b: PlacedFeature, tol: Tolerance) -> list[str]:
    """How a gear or belt misses with its axes placed at ``a`` and ``b``: they must mesh at the spacing made."""
    if relation.ratio is None:
        raise ValueError(f"expected a {relation.kind} with its ratio, got {relation}")
    try:
        now: Mesh | str = mesh_between(a, b, relation.kind, relation.ratio, tol)
    except MeshError as err:
        now = str(err)
    if relation.meshed is None:
        return [now] if isinstance(now, str) else []
    return spacing_misses(now, relation.meshed[1], relation.meshed[0], tol)


def _misses_in_every_pose(kind: str, first: Feature, second: Feature, tol: Tolerance,
                          clearance: float) -> list[str]:
    """What no pose mends: a fit's or thread's profiles that do not fit, a thread without circular ones."""
    if kind == "against":
        return []
    misses = profile_misses(first, second, tol, clearance)
    if kind == "thread" and (first.profile != "circle" or second.profile != "circle"):
        misses.append("a thread needs circular profiles")
    return misses


class RelationsRead(NamedTuple):
    """The relations read, in order, and the feature (or object) pairs of those that did not hold."""

    relations: tuple[Relation, ...]
    named_pairs: set[frozenset[str]]


def read_relations(reader: Reader, table: ObjectTable, refs: References, clearance: float = 0.0, *,
                   must_hold: bool = True) -> RelationsRead:
    """Read every relation list ``table`` collected (the file's first, then each assembly's in object order).

    ``clearance`` is the file's: the one a fit or thread stating none is held to. With
    ``must_hold`` False a relation that misses in the poses is kept as one that holds.
    """
    return _RelationReader(reader, table, refs, clearance, must_hold).read()


class _Shape(NamedTuple):
    """A fit's or thread's item taken apart: the spec (list or mapping), shaft and hole values and marks."""

    spec: Any
    shaft: Any
    hole: Any
    marks: tuple[Any, Any]


class _RelationReader:
    """One pass over the relation lists of a file."""

    def __init__(self, reader: Reader, table: ObjectTable, refs: References, clearance: float = 0.0,
                 must_hold: bool = True) -> None:
        self.reader = reader
        self.clearance = clearance
        self.must_hold = must_hold
        self.table = table
        self.refs = refs
        self.named_pairs: set[frozenset[str]] = set()
        #: each joint name met, and where
        self.joint_names: dict[str, Any] = {}

    def read(self) -> RelationsRead:
        out = []
        # Top-level relations first, then each assembly's in object order.
        order: dict[str | None, int] = {None: -1, **{n: i for i, n in enumerate(self.table.fields)}}
        entries = sorted(self.table.relation_lists, key=lambda e: order.get(e.listed_in, len(order)))
        seen: dict[frozenset[str], Relation] = {}
        for entry in entries:
            rel = self.relation(entry.item, entry.mark, entry.listed_in)
            if rel is None:
                continue
            pair = frozenset((rel.first, rel.second))
            if pair in seen:
                first = seen[pair]
                where = f" (first stated at line {first.mark.line}, column {first.mark.column})" \
                    if isinstance(first.mark, Mark) else ""
                self.reader.problem(entry.mark, f"{rel}: a second relation between {rel.first} and {rel.second}{where}")
                continue
            seen[pair] = rel
            out.append(rel)
        return RelationsRead(tuple(self._couplings_apart(out)), self.named_pairs)

    def _couplings_apart(self, relations: list[Relation]) -> list[Relation]:
        """``relations`` but each gear or belt between two attached objects, refused at its place: one body cannot
        turn about two axes at different rates."""
        group: dict[str, str] = {}

        def root(name: str) -> str:
            while group.get(name, name) != name:
                name = group[name]
            return name

        for rel in relations:
            if rel.kind == "attached":
                group[root(rel.first)] = root(rel.second)
        kept = []
        for rel in relations:
            a, b = rel.objects
            if rel.kind in COUPLINGS and root(a) == root(b):
                self.reader.problem(rel.mark, f"{rel}: {a} and {b} are attached, one body, which cannot turn "
                                              "about two axes at different rates")
                continue
            kept.append(rel)
        return kept

    def relation(self, item: Any, mark: Any, listed_in: str | None) -> Relation | None:
        reader = self.reader
        if not isinstance(item, dict) or len(item) != 1 or next(iter(item)) not in RELATION_KINDS:
            reader.problem(mark, f"expected a relation: a mapping with one key among {', '.join(RELATION_KINDS)}, "
                                 f"got {got(item) if not isinstance(item, dict) else got_keys(item)}")
            return None
        kind = next(iter(item))
        value, vmark = item[kind], mark_of(item, kind)
        if kind == "attached":
            return self.attached(value, vmark, mark, listed_in)
        if kind == "joint":
            return self.joint(value, vmark, mark, listed_in)
        if kind in COUPLINGS:
            return self.coupling(kind, value, vmark, mark, listed_in)
        fit_kind = pitch = clearance = None
        if kind == "against":
            pair = reader.pair(value, vmark, "against")
            if pair is None:
                return None
            # a hole only for a sphere seated in its mouth (kr.geometry.curved; the check says so otherwise)
            a = self.refs.feature(pair[0], mark_of(value, 0), ("face", "hole"), "the first feature")
            b = self.refs.feature(pair[1], mark_of(value, 1), ("face", "hole"), "the second feature")
            if a is not None and b is not None and pair_of(a, b) is None:
                reader.problem(vmark, f"expected a contact kr knows, got {surface_text(a)} against {surface_text(b)}")
                return None
        else:
            shape = self.shaft_hole(kind, value, vmark)
            if shape is None:
                return None
            a = self.refs.feature(shape.shaft, shape.marks[0], ("shaft",), "the shaft")
            b = self.refs.feature(shape.hole, shape.marks[1], ("hole",), "the hole")
            spec = shape.spec
            if kind == "thread":
                pitch = reader.number(spec["pitch"], mark_of(spec, "pitch"), "pitch", LENGTH) \
                    if "pitch" in spec else None
                if pitch is None:
                    return None
            if isinstance(spec, dict) and "clearance" in spec:
                clearance = reader.number(spec["clearance"], mark_of(spec, "clearance"), "the clearance", GAP)
                if clearance is None:
                    return None
            if a is not None and b is not None:
                fit_kind = self.fit_kind(kind, shape.spec, a, b)
                if kind == "fit" and fit_kind is None:
                    return None
        if a is None or b is None:
            return None
        ok, owner = self.owner(a.object, b.object, mark, listed_in)
        if not ok:
            return None
        rel = Relation(kind, a.ref, b.ref, fit_kind if kind == "fit" else None, pitch, owner, listed_in, mark,
                       clearance=clearance)
        broken, unplaced = self.table.broken, self.table.unplaced
        if a.object in broken or b.object in broken:
            return rel
        held_to = self.clearance if clearance is None else clearance
        if self.must_hold and a.object not in unplaced and b.object not in unplaced:
            misses = check_relation(kind, place(a, self.table.world[a.object]), place(b, self.table.world[b.object]),
                                    reader.tol, pitch, held_to)
            if not misses:
                return rel
            mendable = not _misses_in_every_pose(kind, a, b, reader.tol, held_to)
            return self.missed(mark, rel, misses, RelationMiss if mendable else Problem)
        misses = _misses_in_every_pose(kind, a, b, reader.tol, held_to)
        return self.missed(mark, rel, misses, Problem) if misses else rel

    def missed(self, mark: Any, rel: Relation, misses: list[str], problem: type[Problem]) -> Relation | None:
        """Report that ``rel`` misses (a ``problem`` of that class) and note its pair for the tasks; None."""
        self.reader.problem(mark, f"{rel.first} {VERBS[rel.kind]} {rel.second}: " + ", ".join(misses), problem)
        self.named_pairs.add(frozenset((rel.first, rel.second)))
        return None

    def attached(self, value: Any, vmark: Any, mark: Any, listed_in: str | None) -> Relation | None:
        pair = self.reader.pair(value, vmark, "attached")
        if pair is None:
            return None
        first, second = (self.refs.object(v, mark_of(value, i)) for i, v in enumerate(pair))
        if first is None or second is None:
            return None
        ok, owner = self.owner(first, second, mark, listed_in)
        return Relation("attached", first, second, owner=owner, listed_in=listed_in, mark=mark) if ok else None

    def joint(self, value: Any, vmark: Any, mark: Any, listed_in: str | None) -> Relation | None:
        """A joint: its two bodies (objects, different, not one inside the other) and its own keys."""
        spec = self.reader.mapping(value, vmark, "joint", JOINT_KEYS, ("kind", "bodies"))
        if spec is None:
            return None
        joint = read_joint(self.reader, spec, vmark)
        if "bodies" not in spec:
            return None
        bodies, at = spec["bodies"], mark_of(spec, "bodies")
        pair = self.reader.pair(bodies, at, "the joint's bodies")
        if pair is None:
            return None
        first, second = (self.refs.object(v, mark_of(bodies, i)) for i, v in enumerate(pair))
        if first is None or second is None or joint is None:
            return None
        if first == second:
            self.reader.problem(at, f"expected a joint between two different bodies, got {first} twice")
            return None
        ok, owner = self.owner(first, second, mark, listed_in)
        if not ok:
            return None
        unplaced = [b for b in (first, second) if b in self.table.unplaced]
        if unplaced:
            self.reader.problem(at, f"a joint's bodies need given poses (its value is measured from them), "
                                    f"got {unplaced[0]}'s to solve")
            return None
        if joint.name is not None:
            if joint.name in self.joint_names:
                # said at the one further down the file (an assembly's relations are read after the file's)
                first_at, here = sorted((self.joint_names[joint.name], mark_of(spec, "name")), key=_position)
                where = f" (first at line {first_at.line}, column {first_at.column})" if isinstance(first_at, Mark) \
                    else ""
                self.reader.problem(here, f"a second joint named {joint.name!r}{where}")
                return None
            self.joint_names[joint.name] = mark_of(spec, "name")
        return Relation("joint", first, second, owner=owner, listed_in=listed_in, mark=mark, joint=joint)

    def coupling(self, kind: str, value: Any, vmark: Any, mark: Any, listed_in: str | None) -> Relation | None:
        """A gear or belt: ``a`` and ``b`` (a cylinder, or a side, shaft or hole) and the ratio of their turns."""
        spec = self.reader.mapping(value, vmark, kind, COUPLING_KEYS, COUPLING_KEYS)
        if spec is None:
            return None
        a, b = (self.axis_feature(spec[k], mark_of(spec, k), k) if k in spec else None for k in ("a", "b"))
        ratio = self.reader.number(spec["ratio"], mark_of(spec, "ratio"), "the ratio", RATIO) \
            if "ratio" in spec else None
        if ratio is not None and abs(ratio) < 1e-6:
            self.reader.problem(mark_of(spec, "ratio"), f"expected the ratio to be {RATIO.text}, got {got(ratio)}")
            return None
        if a is None or b is None or ratio is None:
            return None
        ok, owner = self.owner(a.object, b.object, mark, listed_in)
        if not ok:
            return None
        rel = Relation(kind, a.ref, b.ref, owner=owner, listed_in=listed_in, mark=mark, ratio=ratio)
        if a.object in self.table.unplaced or b.object in self.table.unplaced or a.object in self.table.broken \
                or b.object in self.table.broken:
            return rel
        try:
            mesh = mesh_between(place(a, self.table.world[a.object]), place(b, self.table.world[b.object]), kind,
                                ratio, self.reader.tol)
        except MeshError as err:
            self.reader.problem(vmark, f"{rel}: {err}")
            return None
        return replace(rel, meshed=(mesh.parallel, mesh.spacing))

    def axis_feature(self, value: Any, mark: Any, role: str) -> Feature | None:
        """A gear's or belt's ``a`` or ``b``: a cylinder (its side) or a feature with an axis."""
        if isinstance(value, str) and "." not in value:
            name = self.refs.object(value, mark)
            if name is None:
                return None
            features = self.refs.features[name]
            if "side" not in features or features["side"].surface != "cylinder":
                self.reader.problem(mark, f"expected {role} to be a cylinder (its side's axis) or "
                                          f"OBJECT.FEATURE (a side, shaft or hole), got {name}, which is no cylinder")
                return None
            value = f"{name}.side"
        found = self.refs.feature(value, mark, ("face", "shaft", "hole"), role)
        if found is not None and found.kind == "face" and found.surface != "cylinder":
            self.reader.problem(mark, f"expected {role} to have an axis (a cylinder's side, a shaft or a hole), "
                                      f"got the face {found.ref}")
            return None
        return found

    def shaft_hole(self, kind: str, value: Any, mark: Any) -> _Shape | None:
        if isinstance(value, list) and kind == "fit":
            if self.reader.pair(value, mark, kind) is None:
                return None
            return _Shape(value, value[0], value[1], (mark_of(value, 0), mark_of(value, 1)))
        if kind == "thread" and isinstance(value, list):
            self.reader.problem(mark, "expected thread as a mapping {shaft, hole, pitch}, got a list")
            return None
        allowed = ("shaft", "hole", "kind", "clearance") if kind == "fit" else ("shaft", "hole", "pitch", "clearance")
        required = ("shaft", "hole") if kind == "fit" else ("shaft", "hole", "pitch")
        spec = self.reader.mapping(value, mark, kind, allowed, required)
        if spec is None or "shaft" not in spec or "hole" not in spec:
            return None
        return _Shape(spec, spec["shaft"], spec["hole"], (mark_of(spec, "shaft"), mark_of(spec, "hole")))

    def fit_kind(self, kind: str, spec: Any, shaft: Feature, hole: Feature) -> str | None:
        decided = "key" if shaft.profile == "rect" and hole.profile == "rect" else "circular"
        if kind == "thread" or not isinstance(spec, dict) or "kind" not in spec:
            return decided
        given = spec["kind"]
        problem = fit_kind_problem(given, decided == "key")
        if problem is not None:
            self.reader.problem(mark_of(spec, "kind"), problem)
            return None
        return str(given)

    def owner(self, a: str, b: str, mark: Any, listed_in: str | None) -> tuple[bool, str | None]:
        """Whether ``a`` and ``b`` may be related (listed where they are), and the assembly owning the relation."""
        if a == b:
            self.reader.problem(mark, f"expected two different objects in a relation, got {a} twice")
            return False, None
        ca, cb = self.table.chain(a), self.table.chain(b)
        if a in cb or b in ca:
            inner, outer = (b, a) if a in cb else (a, b)
            self.reader.problem(mark,
                                f"a relation between {inner} and the assembly {outer} it belongs to is not allowed")
            return False, None
        if listed_in is not None:
            for o in (a, b):
                if listed_in not in self.table.chain(o):
                    self.reader.problem(mark, f"{o} is not a part of {listed_in}, whose relations list names it")
                    return False, None
        return True, next((p for p in ca if p in cb), None)
