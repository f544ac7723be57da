"""The assembly file (../shared/spec/assembly-format.md): parsed and validated into a model.

- :class:`AssemblyModel` -- the whole file: name, tolerance, every object (nested
  assemblies flattened, parents first), relations, tasks, and each object's world pose.
- :class:`ObjectModel` -- a block, cylinder or assembly: dimensions, pose relative to
  its parent assembly, stationary, features; for assemblies their parts and ``rigid``.
- :class:`Relation` -- against, fit (circular, restricted, key), attached, thread; its
  ``owner`` is the innermost assembly holding both objects (None: the file itself).
- :class:`Task` -- establish-against, insert, move (by a world motion or to a world
  pose), break.
- :func:`load_assembly`, :func:`parse_assembly` -- read a file or text; raise
  :class:`kr.errors.LoadError` with every problem in the file, each with its place,
  in file order (a reference to something already reported wrong is not reported again).
- :func:`matrix_from_written`, :func:`motion_from_rotation` -- a pose or motion from its
  file form; the model keeps that form (``pose_written``, ``Task.written``) so that the
  writer gives it back.

Angles are degrees in the file (poses, rotations, the angular tolerance) and radians in
the model. Relations are checked against the poses with :mod:`kr.geometry.relation_check`; where
a relation is written (``listed_in``) is part of the model, since the file says it.
YAML is read by :func:`marked_yaml.reader.load_yaml`: safe, one document, no duplicate
keys, alias bombs refused before anything is built.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np

from kr.errors import LoadError, Problem, UnknownNameError
from kr.geometry.features import Feature, PlacedFeature, block_features, cylinder_features, feature_frame, place
from kr.geometry.relation_check import check_relation
from kr.geometry.tolerance import DEFAULT, Tolerance
from kr.geometry.transforms import (
    check_transform,
    transform_from_axis_angle_point,
    transform_from_xyz_rpy,
    unit_direction,
)
from marked_yaml import SourceError
from marked_yaml.reader import Mark, MarkedDict, load_yaml, mark_of

__all__ = [
    "SHAPES",
    "RELATION_KINDS",
    "FIT_KINDS",
    "TASK_OPS",
    "NAME_PATTERN",
    "ObjectModel",
    "Relation",
    "Task",
    "AssemblyModel",
    "UnknownNameError",
    "motion_from_rotation",
    "matrix_from_written",
    "load_assembly",
    "parse_assembly",
]

SHAPES = ("block", "cylinder", "assembly")
RELATION_KINDS = ("against", "fit", "attached", "thread")
FIT_KINDS = ("circular", "restricted", "key")
TASK_OPS = ("establish-against", "insert", "move", "break")
#: Object and feature names: letters, digits, ``_`` and ``-``.
NAME_PATTERN = re.compile(r"[A-Za-z0-9_-]+\Z")


class _ValueEq:
    """Field-wise equality where numpy arrays compare by value; fields with compare=False skipped."""

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        for f in fields(self):  # type: ignore[arg-type]
            if not f.compare:
                continue
            a, b = getattr(self, f.name), getattr(other, f.name)
            if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
                if a is None or b is None or not np.array_equal(a, b):
                    return False
            elif a != b:
                return False
        return True

    __hash__ = None  # type: ignore[assignment]


def _frozen(a: Any) -> np.ndarray:
    arr = np.array(a, dtype=np.float64)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class ObjectModel(_ValueEq):
    """One object: ``shape`` block, cylinder or assembly, posed by ``body2parent``.

    ``parent`` is the assembly it is a part of (None at the top). Assemblies list
    their direct ``parts``; an assembly is ``rigid`` when its ``rigid:`` key says so, or,
    without the key, when no relation is owned by it.
    ``pose_written`` is the pose as the file wrote it (see :func:`matrix_from_written`),
    so that writing the file back keeps the user's form.
    """

    name: str
    shape: str
    body2parent: np.ndarray
    parent: str | None = None
    size: tuple[float, float, float] | None = None
    radius: float | None = None
    length: float | None = None
    stationary: bool = False
    features: Mapping[str, Feature] = field(default_factory=dict)
    parts: tuple[str, ...] = ()
    rigid: bool = False
    pose_written: Mapping[str, Any] | None = field(default=None, compare=False)
    mark: Any = field(default=None, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "body2parent", _frozen(self.body2parent))

    @property
    def is_assembly(self) -> bool:
        """Is this an object made of objects?"""
        return self.shape == "assembly"


@dataclass(frozen=True, eq=False)
class Relation(_ValueEq):
    """A relation that holds in the poses; ``first``/``second`` are features (objects for attached).

    For fit and thread ``first`` is the shaft and ``second`` the hole; ``fit`` is the
    fit kind (circular, restricted, key); ``pitch`` the thread's lead per turn.
    ``listed_in`` is the assembly whose ``relations:`` list held it (None: the file's).
    """

    kind: str
    first: str
    second: str
    fit: str | None = None
    pitch: float | None = None
    owner: str | None = None
    listed_in: str | None = None
    mark: Any = field(default=None, compare=False)

    @property
    def objects(self) -> tuple[str, str]:
        """The two objects related."""
        return (self.first.split(".")[0], self.second.split(".")[0])

    def __str__(self) -> str:
        if self.kind == "attached":
            return f"{self.first} attached to {self.second}"
        if self.kind == "fit":
            return f"{self.first} fits {self.second} ({self.fit})"
        if self.kind == "thread":
            return f"{self.first} threads into {self.second} (pitch {self.pitch:g})"
        return f"{self.first} against {self.second}"


@dataclass(frozen=True, eq=False)
class Task(_ValueEq):
    """One step of the task-level program.

    establish-against and break name ``first`` and ``second``; insert names the shaft
    (``first``) and the hole (``second``) with an optional ``depth``; move names the
    ``object`` and either ``by``, a world-frame motion (new body2world = by @ old), or
    ``to``, its destination body2world. ``written`` keeps ``by`` or ``to`` as the file
    wrote it (see :func:`matrix_from_written`), so that writing the file back keeps it.
    """

    op: str
    first: str | None = None
    second: str | None = None
    object: str | None = None
    depth: float | None = None
    by: np.ndarray | None = None
    to: np.ndarray | None = None
    written: Mapping[str, Any] | None = field(default=None, compare=False)
    mark: Any = field(default=None, compare=False)

    def __post_init__(self) -> None:
        for name in ("by", "to"):
            if getattr(self, name) is not None:
                object.__setattr__(self, name, _frozen(getattr(self, name)))


@dataclass(frozen=True, eq=False)
class AssemblyModel(_ValueEq):
    """A whole assembly file, validated: every relation in it holds in its poses.

    ``objects`` holds every object of the file (parts of assemblies too), an assembly
    before its parts; ``body2world`` each one's world pose, derived from the poses.
    """

    name: str
    tolerance: Tolerance
    objects: Mapping[str, ObjectModel]
    relations: tuple[Relation, ...] = ()
    tasks: tuple[Task, ...] = ()
    body2world: Mapping[str, np.ndarray] = field(default_factory=dict, compare=False)
    file: str = field(default="<string>", compare=False)

    @property
    def roots(self) -> tuple[str, ...]:
        """The objects at the top of the file (not part of any assembly)."""
        return tuple(n for n, o in self.objects.items() if o.parent is None)

    def object(self, name: str) -> ObjectModel:
        """The object called ``name``; :class:`UnknownNameError` if there is none."""
        try:
            return self.objects[name]
        except KeyError:
            raise UnknownNameError(f"{self.file}: unknown object {name!r}") from None

    def feature(self, ref: str) -> Feature:
        """The feature ``OBJECT.FEATURE``; :class:`UnknownNameError` if there is none."""
        obj_name, _, feat_name = ref.partition(".")
        obj = self.object(obj_name)
        try:
            return obj.features[feat_name]
        except KeyError:
            raise UnknownNameError(
                f"{self.file}: unknown feature {ref!r} (expected one of {sorted(obj.features)!r})"
            ) from None

    def placed(self, ref: str) -> PlacedFeature:
        """The feature ``OBJECT.FEATURE`` with its world frame."""
        feature = self.feature(ref)
        return place(feature, self.body2world[feature.object])

    def members(self, assembly: str) -> tuple[str, ...]:
        """Every object inside ``assembly``, at any depth, parents first."""
        out: list[str] = []
        stack = list(reversed(self.object(assembly).parts))
        while stack:
            name = stack.pop()
            out.append(name)
            stack.extend(reversed(self.objects[name].parts))
        return tuple(out)


def load_assembly(path: str | Path) -> AssemblyModel:
    """Load and validate the assembly file at ``path``.

    Raises
    ------
    LoadError
        With every problem in the file, each ``FILE:LINE:COL: what is wrong``; also
        for a file that is not UTF-8 text.
    OSError
        When the file cannot be read.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as err:
        raise LoadError([Problem(None, f"{path}: expected UTF-8 text, got byte "
                                       f"0x{err.object[err.start]:02x} at offset {err.start}")]) from err
    return parse_assembly(text, str(path))


def parse_assembly(text: str, file: str = "<string>") -> AssemblyModel:
    """Parse and validate an assembly file's text; marks name ``file``.

    Raises
    ------
    LoadError
        With every problem found, not only the first.
    """
    try:
        data = load_yaml(text, file)
    except SourceError as err:
        raise LoadError([Problem(None, str(err))]) from err
    return _Parser(file).parse(data)


def _got(value: Any) -> str:
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return f"a list of {len(value)} items"
    if value is None:
        return "nothing"
    if isinstance(value, str):
        return f"the string {value!r}"
    return repr(value)


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


#: YAML 1.1 reads ``1e-5`` (no dot) as text; it is taken as the number the user meant.
_EXPONENT_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)[eE][-+]?\d+\Z")


def _numeric(value: Any) -> Any:
    if isinstance(value, str) and _EXPONENT_NUMBER.match(value):
        return float(value)
    return value


_VERBS = {"against": "against", "fit": "fits", "thread": "threads into", "attached": "attached to"}
_OBJECT_KEYS = {
    "block": ("shape", "size", "pose", "stationary", "features"),
    "cylinder": ("shape", "radius", "length", "pose", "stationary", "features"),
    "assembly": ("shape", "pose", "stationary", "rigid", "parts", "relations"),
}
_FEATURE_KEYS = {
    "face": ("kind", "at", "normal", "xdir", "extent", "radius"),
    "hole": ("kind", "at", "axis", "xdir", "radius", "profile", "depth", "through"),
    "shaft": ("kind", "at", "axis", "xdir", "radius", "profile", "length"),
}


class _Parser:
    """One pass over a file's data, collecting every problem before raising."""

    def __init__(self, file: str) -> None:
        self.file = file
        self.problems: list[Problem] = []
        self.tol = DEFAULT
        self.objects: dict[str, dict[str, Any]] = {}
        self.object_marks: dict[str, Any] = {}
        self.world: dict[str, np.ndarray] = {}
        self.raw_relations: list[tuple[Any, Any, str | None]] = []
        # Pairs named by relations that did not hold: a task may still break them.
        self.named_pairs: set[frozenset[str]] = set()
        # Objects whose pose (or an enclosing assembly's) is wrong: their relations go unchecked.
        self.broken: set[str] = set()
        # Names already reported as wrong: a reference to them is not a second problem.
        self.failed_objects: set[str] = set()
        self.failed_features: set[str] = set()
        # Objects whose dimensions or feature table are wrong: their feature list is incomplete.
        self.incomplete: set[str] = set()
        # The last pose or motion parsed, as written, kept for writing back.
        self.written: dict[str, Any] | None = None

    # -- small checks; each records a problem and returns None on failure --------------

    def problem(self, mark: Any, message: str) -> None:
        self.problems.append(Problem(mark, message))

    def mapping(self, value: Any, mark: Any, where: str, allowed: tuple[str, ...],
                required: tuple[str, ...] = ()) -> MarkedDict | None:
        if not isinstance(value, dict):
            self.problem(mark, f"expected {where} to be a mapping, got {_got(value)}")
            return None
        for key in value:
            if key not in allowed:
                self.problem(mark_of(value, key, of_key=True),
                             f"unknown key {key!r} in {where} (allowed: {', '.join(allowed)})")
        for key in required:
            if key not in value:
                self.problem(mark_of(value), f"missing key {key!r} in {where}")
        return value  # type: ignore[return-value]

    def number(self, value: Any, mark: Any, what: str, *, positive: bool = False,
               nonnegative: bool = False) -> float | None:
        value = _numeric(value)
        if not _is_number(value) or not np.isfinite(value):
            self.problem(mark, f"expected {what} to be a number, got {_got(value)}")
            return None
        if positive and not value > 0:
            self.problem(mark, f"expected {what} to be positive, got {value!r}")
            return None
        if nonnegative and value < 0:
            self.problem(mark, f"expected {what} to be at least 0, got {value!r}")
            return None
        return float(value)

    def vector(self, value: Any, mark: Any, what: str, n: int = 3, *, positive: bool = False) -> np.ndarray | None:
        if not isinstance(value, list) or len(value) != n:
            self.problem(mark, f"expected {what} to be a list of {n} numbers, got {_got(value)}")
            return None
        items = [self.number(v, mark_of(value, i), f"{what}[{i}]", positive=positive) for i, v in enumerate(value)]
        if any(v is None for v in items):
            return None
        return np.array(items, dtype=np.float64)

    def flag(self, value: Any, mark: Any, what: str) -> bool | None:
        if not isinstance(value, bool):
            self.problem(mark, f"expected {what} to be true or false, got {_got(value)}")
            return None
        return value

    def name(self, value: Any, mark: Any, what: str) -> str | None:
        if _is_number(value) and isinstance(value, int):
            value = str(value)
        if not isinstance(value, str) or not NAME_PATTERN.match(value):
            self.problem(mark, f"expected {what} of letters, digits, '_' and '-', got {_got(value)}")
            return None
        return value

    def title(self, value: Any, mark: Any) -> str | None:
        if _is_number(value):
            value = str(value)
        if not isinstance(value, str) or not value.strip():
            self.problem(mark, f"expected the assembly name to be a non-empty string, got {_got(value)}")
            return None
        return value

    # -- the file --------------------------------------------------------------------

    def parse(self, data: Any) -> AssemblyModel:
        top = self.mapping(data, mark_of(data) or self.file, "the assembly file",
                           ("assembly", "tolerance", "objects", "relations", "tasks"), ("assembly", "objects"))
        if top is None:
            raise LoadError(self.problems)
        name = self.title(top["assembly"], mark_of(top, "assembly")) if "assembly" in top else None
        if "tolerance" in top:
            self.tolerance(top["tolerance"], mark_of(top, "tolerance"))
        if "objects" in top:
            self.object_table(top["objects"], mark_of(top, "objects"), None, np.eye(4))
        if "relations" in top:
            self.relation_list(top["relations"], mark_of(top, "relations"), None)
        relations = self.relations()
        tasks = self.tasks(top["tasks"], mark_of(top, "tasks"), relations) if "tasks" in top else ()
        if self.problems:
            raise LoadError(sorted(self.problems, key=_place))
        owners = {r.owner for r in relations}
        objects = {}
        for obj_name, kwargs in self.objects.items():
            if kwargs["shape"] == "assembly":
                kwargs.setdefault("rigid", obj_name not in owners)  # stated, or: no relations of its own
            objects[obj_name] = ObjectModel(**kwargs)
        world = {n: _frozen(m) for n, m in self.world.items()}
        return AssemblyModel(name or "", self.tol, objects, relations, tasks, world, self.file)

    def tolerance(self, value: Any, mark: Any) -> None:
        tol = self.mapping(value, mark, "tolerance", ("linear", "angular"))
        if tol is None:
            return
        linear = self.number(tol["linear"], mark_of(tol, "linear"), "tolerance linear", positive=True) \
            if "linear" in tol else DEFAULT.linear
        angular = self.number(tol["angular"], mark_of(tol, "angular"), "tolerance angular (degrees)", positive=True) \
            if "angular" in tol else None
        if linear is not None and (angular is not None or "angular" not in tol):
            self.tol = Tolerance(linear, DEFAULT.angular if angular is None else float(np.radians(angular)))

    # -- objects ---------------------------------------------------------------------

    def pose(self, value: Any, mark: Any, where: str) -> np.ndarray | None:
        self.written = None
        pose = self.mapping(value, mark, where, ("xyz", "rpy", "matrix"))
        if pose is None:
            return None
        if "matrix" in pose:
            if "xyz" in pose or "rpy" in pose:
                self.problem(mark, f"expected either 'matrix' or 'xyz'/'rpy' in {where}, got both")
                return None
            m = self.matrix(pose["matrix"], mark_of(pose, "matrix"), f"the matrix of {where}")
            if m is not None:
                self.written = {"matrix": tuple(tuple(float(v) for v in row) for row in pose["matrix"])}
            return m
        xyz = self.vector(pose["xyz"], mark_of(pose, "xyz"), f"{where} xyz") if "xyz" in pose else np.zeros(3)
        rpy = self.vector(pose["rpy"], mark_of(pose, "rpy"), f"{where} rpy") if "rpy" in pose else np.zeros(3)
        if xyz is None or rpy is None:
            return None
        self.written = {k: tuple(v.tolist()) for k, v in (("xyz", xyz), ("rpy", rpy)) if k in pose}
        return matrix_from_written(self.written)

    def matrix(self, value: Any, mark: Any, what: str) -> np.ndarray | None:
        if not isinstance(value, list) or len(value) != 4:
            self.problem(mark, f"expected {what} to be 4 rows of 4 numbers, got {_got(value)}")
            return None
        rows = [self.vector(row, mark_of(value, i), f"{what} row {i + 1}", 4) for i, row in enumerate(value)]
        if any(r is None for r in rows):
            return None
        try:
            return check_transform(np.vstack(rows), self.tol)
        except ValueError as err:
            self.problem(mark, f"{what}: {err}")
            return None

    def object_table(self, value: Any, mark: Any, parent: str | None, parent2world: np.ndarray) -> list[str]:
        where = "objects" if parent is None else f"the parts of {parent}"
        if not isinstance(value, dict):
            self.problem(mark, f"expected {where} to be a mapping of names to objects, got {_got(value)}")
            return []
        names = []
        for key, spec in value.items():
            name = self.name(key, mark_of(value, key, of_key=True), "an object name")
            if name is None:
                continue
            if name in self.object_marks:
                self.problem(mark_of(value, key, of_key=True),
                             f"duplicate object name {name!r} (first given at {self.object_marks[name]})")
                continue
            self.object_marks[name] = mark_of(value, key, of_key=True)
            if self.object(name, spec, mark_of(value, key), parent, parent2world):
                names.append(name)
            else:
                self.failed_objects.add(name)
        return names

    def object(self, name: str, value: Any, mark: Any, parent: str | None, parent2world: np.ndarray) -> bool:
        if not isinstance(value, dict):
            self.problem(mark, f"expected object {name} to be a mapping, got {_got(value)}")
            return False
        shape = value.get("shape", "assembly" if "parts" in value else None)
        if shape not in SHAPES:
            if shape is None:
                self.problem(mark, f"missing key 'shape' in object {name} (or 'parts' for an assembly)")
            else:
                self.problem(mark_of(value, "shape"), f"expected shape 'block', 'cylinder' or 'assembly', got {_got(shape)}")
            return False
        required = {"block": ("size",), "cylinder": ("radius", "length"), "assembly": ("parts",)}[shape]
        spec = self.mapping(value, mark, f"object {name} ({shape})", _OBJECT_KEYS[shape], required)
        if spec is None:
            return False
        body2parent = self.pose(spec["pose"], mark_of(spec, "pose"), f"the pose of {name}") if "pose" in spec else np.eye(4)
        written = self.written if "pose" in spec else None
        stationary = self.flag(spec["stationary"], mark_of(spec, "stationary"), f"stationary of {name}") \
            if "stationary" in spec else False
        if body2parent is None or (parent is not None and parent in self.broken):
            self.broken.add(name)
        body2world = parent2world @ (body2parent if body2parent is not None else np.eye(4))
        kwargs: dict[str, Any] = {"name": name, "shape": shape, "body2parent": body2parent, "parent": parent,
                                  "stationary": bool(stationary), "pose_written": written, "mark": mark_of(spec)}
        if "rigid" in spec:
            rigid = self.flag(spec["rigid"], mark_of(spec, "rigid"), f"rigid of {name}")
            if rigid is not None:
                kwargs["rigid"] = bool(rigid)
        # Registered before its parts, so that objects run parents first.
        self.objects[name] = kwargs
        self.world[name] = body2world
        features: dict[str, Feature] = {}
        if shape != "assembly":
            self.incomplete.add(name)
        if shape == "block" and "size" in spec:
            size = self.vector(spec["size"], mark_of(spec, "size"), f"the size of {name}", positive=True)
            if size is not None:
                kwargs["size"] = tuple(float(v) for v in size)
                features = block_features(name, size)
                self.incomplete.discard(name)
        elif shape == "cylinder" and "radius" in spec and "length" in spec:
            radius = self.number(spec["radius"], mark_of(spec, "radius"), f"the radius of {name}", positive=True)
            length = self.number(spec["length"], mark_of(spec, "length"), f"the length of {name}", positive=True)
            if radius is not None and length is not None:
                kwargs.update(radius=radius, length=length)
                features = cylinder_features(name, radius, length)
                self.incomplete.discard(name)
        if "features" in spec:
            self.feature_table(name, shape, spec["features"], mark_of(spec, "features"), features)
        kwargs["features"] = features
        if shape == "assembly":
            parts = self.object_table(spec["parts"], mark_of(spec, "parts"), name, body2world) if "parts" in spec else []
            if "parts" in spec and isinstance(spec["parts"], dict) and not spec["parts"]:
                self.problem(mark_of(spec, "parts"), f"expected assembly {name} to have at least one part, got none")
            kwargs["parts"] = tuple(parts)
            if "relations" in spec:
                self.relation_list(spec["relations"], mark_of(spec, "relations"), name)
        return True

    # -- features --------------------------------------------------------------------

    def feature_table(self, obj: str, shape: str, value: Any, mark: Any, features: dict[str, Feature]) -> None:
        if not isinstance(value, dict):
            self.problem(mark, f"expected the features of {obj} to be a mapping of names to features, got {_got(value)}")
            self.incomplete.add(obj)
            return
        for key, spec in value.items():
            key_mark = mark_of(value, key, of_key=True)
            name = self.name(key, key_mark, "a feature name")
            if name is None:
                continue
            if name in features:
                self.problem(key_mark, f"duplicate feature name {name!r} in {obj} (a built-in feature of a {shape})")
                continue
            feature = self.feature(obj, name, spec, mark_of(value, key))
            if feature is not None:
                features[name] = feature
            else:
                self.failed_features.add(f"{obj}.{name}")

    def feature(self, obj: str, name: str, value: Any, mark: Any) -> Feature | None:
        ref = f"{obj}.{name}"
        if not isinstance(value, dict):
            self.problem(mark, f"expected feature {ref} to be a mapping, got {_got(value)}")
            return None
        kind = value.get("kind")
        if not isinstance(kind, str) or kind not in _FEATURE_KEYS:
            self.problem(mark_of(value, "kind") if "kind" in value else mark,
                         f"expected kind 'face', 'hole' or 'shaft' for feature {ref}, got {_got(kind)}")
            return None
        axis_key = "normal" if kind == "face" else "axis"
        required = ("at", axis_key) + {"face": (), "hole": (), "shaft": ("length",)}[kind]
        spec = self.mapping(value, mark, f"feature {ref} ({kind})", _FEATURE_KEYS[kind], required)
        if spec is None or any(k not in spec for k in required):
            return None
        at = self.vector(spec["at"], mark_of(spec, "at"), f"'at' of {ref}")
        axis = self.vector(spec[axis_key], mark_of(spec, axis_key), f"{axis_key} of {ref}")
        xdir = self.vector(spec["xdir"], mark_of(spec, "xdir"), f"xdir of {ref}") if "xdir" in spec else None
        if at is None or axis is None or ("xdir" in spec and xdir is None):
            return None
        try:
            unit_direction(axis, self.tol)
        except ValueError as err:
            self.problem(mark_of(spec, axis_key), f"{axis_key} of {ref}: {err}")
            return None
        try:
            frame = feature_frame(at, axis, xdir, self.tol)
        except ValueError as err:
            self.problem(mark_of(spec, "xdir"), f"xdir of {ref}: {err}")
            return None
        data: dict[str, Any] = {}
        ok = True
        if kind == "face":
            if "extent" in spec and "radius" in spec:
                self.problem(mark, f"expected either 'extent' or 'radius' for face {ref}, got both")
                ok = False
            elif "extent" in spec:
                extent = self.vector(spec["extent"], mark_of(spec, "extent"), f"extent of {ref}", 2, positive=True)
                ok = extent is not None
                if ok:
                    data["extent"] = (float(extent[0]) / 2.0, float(extent[1]) / 2.0)
            elif "radius" in spec:
                data["radius"] = self.number(spec["radius"], mark_of(spec, "radius"), f"radius of {ref}", positive=True)
                ok = data["radius"] is not None
        else:
            ok = self.profile(ref, spec, mark, data)
            if kind == "hole":
                through = self.flag(spec["through"], mark_of(spec, "through"), f"through of {ref}") \
                    if "through" in spec else False
                data["through"] = bool(through)
                if "depth" in spec:
                    data["depth"] = self.number(spec["depth"], mark_of(spec, "depth"), f"depth of {ref}", positive=True)
                    ok = ok and data["depth"] is not None
                elif not through:
                    self.problem(mark, f"missing key 'depth' in feature {ref} (hole; or through: true)")
                    ok = False
                ok = ok and through is not None
            else:
                data["length"] = self.number(spec["length"], mark_of(spec, "length"), f"length of {ref}", positive=True)
                ok = ok and data["length"] is not None
        if not ok:
            return None
        source = (tuple(at.tolist()), tuple(axis.tolist()), None if xdir is None else tuple(xdir.tolist()))
        return Feature(obj, name, kind, frame, source=source, mark=mark, **data)

    def profile(self, ref: str, spec: MarkedDict, mark: Any, data: dict[str, Any]) -> bool:
        if ("radius" in spec) == ("profile" in spec):
            self.problem(mark, f"expected exactly one of 'radius' and 'profile' in feature {ref}, got "
                               f"{'both' if 'radius' in spec else 'neither'}")
            return False
        if "radius" in spec:
            data["radius"] = self.number(spec["radius"], mark_of(spec, "radius"), f"radius of {ref}", positive=True)
            return data["radius"] is not None
        prof = self.mapping(spec["profile"], mark_of(spec, "profile"), f"the profile of {ref}", ("rect",), ("rect",))
        if prof is None or "rect" not in prof:
            return False
        rect = self.vector(prof["rect"], mark_of(prof, "rect"), f"rect of {ref}", 2, positive=True)
        if rect is None:
            return False
        data["rect"] = (float(rect[0]), float(rect[1]))
        return True

    # -- relations -------------------------------------------------------------------

    def relation_list(self, value: Any, mark: Any, listed_in: str | None) -> None:
        if not isinstance(value, list):
            where = "relations" if listed_in is None else f"the relations of {listed_in}"
            self.problem(mark, f"expected {where} to be a list, got {_got(value)}")
            return
        for i, item in enumerate(value):
            self.raw_relations.append((item, mark_of(value, i), listed_in))

    def feature_ref(self, value: Any, mark: Any, kinds: tuple[str, ...], role: str) -> Feature | None:
        if not isinstance(value, str) or value.count(".") != 1:
            self.problem(mark, f"expected {role} as OBJECT.FEATURE, got {_got(value)}")
            return None
        obj, name = value.split(".")
        if obj in self.failed_objects or value in self.failed_features:
            return None
        if obj not in self.objects:
            self.problem(mark, f"unknown object {obj!r} in {value!r}")
            return None
        features = self.objects[obj]["features"]
        if name not in features and obj in self.incomplete:
            return None
        if name not in features:
            have = ", ".join(features) or "none"
            self.problem(mark, f"unknown feature {name!r} of {obj} in {value!r} (it has: {have})")
            return None
        feature = features[name]
        if feature.kind not in kinds:
            self.problem(mark, f"expected {role} to be a {' or a '.join(kinds)}, got {value} (a {feature.kind})")
            return None
        return feature

    def object_ref(self, value: Any, mark: Any) -> str | None:
        if isinstance(value, str) and value in self.failed_objects:
            return None
        if not isinstance(value, str) or value not in self.objects:
            self.problem(mark, f"expected the name of an object, got {_got(value)}" if not isinstance(value, str)
                         else f"unknown object {value!r}")
            return None
        return value

    def pair(self, value: Any, mark: Any, what: str) -> list[Any] | None:
        if not isinstance(value, list) or len(value) != 2:
            self.problem(mark, f"expected {what} to be a list of 2 names, got {_got(value)}")
            return None
        return value

    def chain(self, obj: str) -> list[str]:
        out, parent = [], self.objects[obj]["parent"]
        while parent is not None:
            out.append(parent)
            parent = self.objects[parent]["parent"]
        return out

    def owner(self, a: str, b: str, mark: Any, listed_in: str | None) -> tuple[bool, str | None]:
        if a == b:
            self.problem(mark, f"expected two different objects in a relation, got {a} twice")
            return False, None
        ca, cb = self.chain(a), self.chain(b)
        if a in cb or b in ca:
            inner, outer = (b, a) if a in cb else (a, b)
            self.problem(mark, f"a relation between {inner} and the assembly {outer} it belongs to is not allowed")
            return False, None
        if listed_in is not None:
            for o in (a, b):
                if listed_in not in self.chain(o):
                    self.problem(mark, f"{o} is not a part of {listed_in}, whose relations list names it")
                    return False, None
        owner = next((p for p in ca if p in cb), None)
        return True, owner

    def relations(self) -> tuple[Relation, ...]:
        out = []
        # Top-level relations first, then each assembly's in object order.
        order = {None: -1, **{n: i for i, n in enumerate(self.objects)}}
        raw = sorted(self.raw_relations, key=lambda r: order.get(r[2], len(order)))
        seen: dict[frozenset[str], Relation] = {}
        for item, mark, listed_in in raw:
            rel = self.relation(item, mark, listed_in)
            if rel is None:
                continue
            pair = frozenset((rel.first, rel.second))
            if pair in seen:
                # A second relation between the same two features (or objects) says nothing
                # new, and breaking one would leave the other holding with no effect.
                first = seen[pair]
                where = f" (first stated at line {first.mark.line}, column {first.mark.column})" \
                    if isinstance(first.mark, Mark) else ""
                self.problem(mark, f"{rel}: a second relation between {rel.first} and {rel.second}{where}")
                continue
            seen[pair] = rel
            out.append(rel)
        return tuple(out)

    def relation(self, item: Any, mark: Any, listed_in: str | None) -> Relation | None:
        if not isinstance(item, dict) or len(item) != 1 or next(iter(item)) not in RELATION_KINDS:
            self.problem(mark, f"expected a relation: a mapping with one key among {', '.join(RELATION_KINDS)}, "
                               f"got {_got(item) if not isinstance(item, dict) else 'keys ' + repr(list(item))}")
            return None
        kind = next(iter(item))
        value, vmark = item[kind], mark_of(item, kind)
        fit_kind = pitch = None
        if kind == "attached":
            pair = self.pair(value, vmark, "attached")
            if pair is None:
                return None
            firsts = [self.object_ref(v, mark_of(value, i)) for i, v in enumerate(pair)]
            if None in firsts:
                return None
            first, second = firsts
            objects = (first, second)
        else:
            if kind == "against":
                pair = self.pair(value, vmark, "against")
                if pair is None:
                    return None
                a = self.feature_ref(pair[0], mark_of(value, 0), ("face",), "the first feature")
                b = self.feature_ref(pair[1], mark_of(value, 1), ("face",), "the second feature")
            else:
                spec, a_val, b_val, marks = self.shaft_hole(kind, value, vmark)
                if spec is None:
                    return None
                a = self.feature_ref(a_val, marks[0], ("shaft",), "the shaft")
                b = self.feature_ref(b_val, marks[1], ("hole",), "the hole")
                if kind == "thread" and isinstance(spec, dict):
                    pitch = self.number(spec["pitch"], mark_of(spec, "pitch"), "pitch", positive=True) \
                        if "pitch" in spec else None
                    if pitch is None:
                        return None
                if a is not None and b is not None:
                    fit_kind = self.fit_kind(kind, spec, a, b, vmark)
                    if kind == "fit" and fit_kind is None:
                        return None
            if a is None or b is None:
                return None
            first, second = a.ref, b.ref
            objects = (a.object, b.object)
        ok, owner = self.owner(objects[0], objects[1], mark, listed_in)
        if not ok:
            return None
        rel = Relation(kind, first, second, fit_kind if kind == "fit" else None, pitch, owner, listed_in, mark)
        if kind != "attached" and not ({a.object, b.object} & self.broken):
            pa = place(a, self.world[a.object])
            pb = place(b, self.world[b.object])
            misses = check_relation(kind, pa, pb, self.tol, pitch)
            if misses:
                self.problem(mark, f"{first} {_VERBS[kind]} {second}: " + ", ".join(misses))
                self.named_pairs.add(frozenset((first, second)))
                return None
        return rel

    def shaft_hole(self, kind: str, value: Any, mark: Any) -> tuple[Any, Any, Any, tuple[Any, Any]]:
        if isinstance(value, list) and kind == "fit":
            if self.pair(value, mark, kind) is None:
                return None, None, None, (None, None)
            return value, value[0], value[1], (mark_of(value, 0), mark_of(value, 1))
        allowed = ("shaft", "hole", "kind") if kind == "fit" else ("shaft", "hole", "pitch")
        required = ("shaft", "hole") if kind == "fit" else ("shaft", "hole", "pitch")
        if kind == "thread" and isinstance(value, list):
            self.problem(mark, "expected thread as a mapping {shaft, hole, pitch}, got a list")
            return None, None, None, (None, None)
        spec = self.mapping(value, mark, kind, allowed, required)
        if spec is None or "shaft" not in spec or "hole" not in spec:
            return None, None, None, (None, None)
        return spec, spec["shaft"], spec["hole"], (mark_of(spec, "shaft"), mark_of(spec, "hole"))

    def fit_kind(self, kind: str, spec: Any, shaft: Feature, hole: Feature, mark: Any) -> str | None:
        decided = "key" if shaft.profile == "rect" and hole.profile == "rect" else "circular"
        if kind == "thread" or not isinstance(spec, dict) or "kind" not in spec:
            return decided
        given = spec["kind"]
        kmark = mark_of(spec, "kind")
        if given not in FIT_KINDS:
            self.problem(kmark, f"expected fit kind 'circular', 'restricted' or 'key', got {_got(given)}")
            return None
        if (given == "key") != (decided == "key"):
            profiles = "rectangular" if decided == "key" else "circular"
            self.problem(kmark, f"fit kind {given!r} does not suit {profiles} profiles")
            return None
        return given

    # -- tasks -----------------------------------------------------------------------

    def tasks(self, value: Any, mark: Any, relations: tuple[Relation, ...]) -> tuple[Task, ...]:
        if not isinstance(value, list):
            self.problem(mark, f"expected tasks to be a list, got {_got(value)}")
            return ()
        known = {frozenset((r.first, r.second)) for r in relations} | self.named_pairs
        out = []
        for i, item in enumerate(value):
            task = self.task(item, mark_of(value, i), known)
            if task is not None:
                out.append(task)
                if task.op in ("establish-against", "insert"):
                    known.add(frozenset((task.first, task.second)))
        return tuple(out)

    def task(self, item: Any, mark: Any, known: set[frozenset[str]]) -> Task | None:
        if not isinstance(item, dict) or len(item) != 1 or next(iter(item)) not in TASK_OPS:
            self.problem(mark, f"expected a task: a mapping with one key among {', '.join(TASK_OPS)}, "
                               f"got {_got(item) if not isinstance(item, dict) else 'keys ' + repr(list(item))}")
            return None
        op = next(iter(item))
        value, vmark = item[op], mark_of(item, op)
        if op == "establish-against":
            pair = self.pair(value, vmark, op)
            if pair is None:
                return None
            a = self.feature_ref(pair[0], mark_of(value, 0), ("face",), "the first feature")
            b = self.feature_ref(pair[1], mark_of(value, 1), ("face",), "the second feature")
            if a is None or b is None or not self.distinct(a.object, b.object, vmark):
                return None
            return Task(op, a.ref, b.ref, mark=mark)
        if op == "insert":
            return self.insert(value, vmark, mark)
        if op == "move":
            return self.move(value, vmark, mark)
        pair = self.pair(value, vmark, op)
        if pair is None:
            return None
        if not all(isinstance(v, str) for v in pair):
            self.problem(vmark, f"expected break to name two features or two objects, got {pair!r}")
            return None
        if frozenset(pair) not in known:
            # Not a relation of the file nor made by an earlier task: it may still be one
            # the knowledge base held when this file was saved (a later task broke it), so
            # the names must exist, and the task is refused when run if no relation joins them.
            owners = [v.split(".")[0] for v in pair]
            if owners[0] == owners[1]:
                self.problem(vmark, f"break {pair[0]}, {pair[1]}: expected the features (or objects) of a relation, "
                                    f"which joins two different objects")
                return None
            features = all("." in v for v in pair)
            refs = [self.feature_ref(v, mark_of(value, i), ("face", "hole", "shaft"), "a feature") if features
                    else self.object_ref(v, mark_of(value, i)) for i, v in enumerate(pair)]
            if None in refs:
                return None
        return Task(op, pair[0], pair[1], mark=mark)

    def distinct(self, a: str, b: str, mark: Any) -> bool:
        if a == b:
            self.problem(mark, f"expected features of two different objects, got {a} twice")
            return False
        return True

    def insert(self, value: Any, vmark: Any, mark: Any) -> Task | None:
        depth = None
        if isinstance(value, list):
            if self.pair(value, vmark, "insert") is None:
                return None
            s_val, h_val, marks = value[0], value[1], (mark_of(value, 0), mark_of(value, 1))
        else:
            spec = self.mapping(value, vmark, "insert", ("shaft", "hole", "depth"), ("shaft", "hole"))
            if spec is None or "shaft" not in spec or "hole" not in spec:
                return None
            s_val, h_val, marks = spec["shaft"], spec["hole"], (mark_of(spec, "shaft"), mark_of(spec, "hole"))
            if "depth" in spec:
                depth = self.number(spec["depth"], mark_of(spec, "depth"), "the insertion depth", nonnegative=True)
                if depth is None:
                    return None
        shaft = self.feature_ref(s_val, marks[0], ("shaft",), "the shaft")
        hole = self.feature_ref(h_val, marks[1], ("hole",), "the hole")
        if shaft is None or hole is None or not self.distinct(shaft.object, hole.object, vmark):
            return None
        mismatch = _profile_mismatch(shaft, hole, self.tol)
        if mismatch:
            self.problem(vmark, f"insert {shaft.ref} into {hole.ref}: {mismatch}")
            return None
        if depth is not None:
            limit = shaft.length if hole.through else min(shaft.length, hole.depth)
            if depth > limit + self.tol.linear:
                why = "the hole goes through" if hole.through else f"hole depth {hole.depth:g}"
                self.problem(mark_of(spec, "depth"), f"expected an insertion depth of at most {limit:g} "
                                                     f"(shaft length {shaft.length:g}, {why}), got {depth:g}")
                return None
        return Task("insert", shaft.ref, hole.ref, depth=depth, mark=mark)

    def move(self, value: Any, vmark: Any, mark: Any) -> Task | None:
        spec = self.mapping(value, vmark, "move", ("object", "by", "to"), ("object",))
        if spec is None or "object" not in spec:
            return None
        obj = self.object_ref(spec["object"], mark_of(spec, "object"))
        if ("by" in spec) == ("to" in spec):
            self.problem(vmark, f"expected exactly one of 'by' and 'to' in move, got {'both' if 'by' in spec else 'neither'}")
            return None
        if "to" in spec:
            to = self.pose(spec["to"], mark_of(spec, "to"), "the destination ('to')")
            if obj is None or to is None:
                return None
            return Task("move", object=obj, to=to, written=self.written, mark=mark)
        by = self.motion(spec["by"], mark_of(spec, "by"))
        if obj is None or by is None:
            return None
        return Task("move", object=obj, by=by, written=self.written, mark=mark)

    def motion(self, value: Any, mark: Any) -> np.ndarray | None:
        self.written = None
        spec = self.mapping(value, mark, "the motion ('by')", ("xyz", "rpy", "matrix", "rotate"))
        if spec is None:
            return None
        if "rotate" not in spec:
            return self.pose(value, mark, "the motion ('by')")
        if "rpy" in spec or "matrix" in spec:
            self.problem(mark, "expected 'rotate' or 'rpy'/'matrix' in the motion ('by'), got both")
            return None
        rot = self.mapping(spec["rotate"], mark_of(spec, "rotate"), "rotate", ("axis", "angle", "about"), ("axis", "angle"))
        if rot is None or "axis" not in rot or "angle" not in rot:
            return None
        axis = self.vector(rot["axis"], mark_of(rot, "axis"), "the rotation axis")
        angle = self.number(rot["angle"], mark_of(rot, "angle"), "the rotation angle (degrees)")
        about = self.vector(rot["about"], mark_of(rot, "about"), "the point 'about'") if "about" in rot else np.zeros(3)
        xyz = self.vector(spec["xyz"], mark_of(spec, "xyz"), "the motion xyz") if "xyz" in spec else np.zeros(3)
        if axis is None or angle is None or about is None or xyz is None:
            return None
        try:
            unit_direction(axis, self.tol)
        except ValueError as err:
            self.problem(mark_of(rot, "axis"), f"the rotation axis: {err}")
            return None
        rotate = {"axis": tuple(axis.tolist()), "angle": float(angle)}
        if "about" in rot:
            rotate["about"] = tuple(about.tolist())
        self.written = {"rotate": rotate}
        if "xyz" in spec:
            self.written["xyz"] = tuple(xyz.tolist())
        return matrix_from_written(self.written)


def motion_from_rotation(axis: Any, angle: float, about: Any = (0.0, 0.0, 0.0),
                         xyz: Any = (0.0, 0.0, 0.0)) -> np.ndarray:
    """The world motion of a task's ``by: {rotate: {axis, angle, about}, xyz}``: ``angle`` in degrees.

    Raises
    ------
    ValueError
        For a zero axis.
    """
    return transform_from_axis_angle_point(unit_direction(axis), float(np.radians(angle)), about, xyz)


def matrix_from_written(written: Mapping[str, Any]) -> np.ndarray:
    """The 4x4 of a pose or motion in its file form, checks aside (the loader checks first).

    ``{xyz, rpy}`` (degrees, either left out), ``{matrix}`` (its last row taken as
    0 0 0 1), or a motion ``{rotate: {axis, angle, about}, xyz}``. The loader builds
    every pose through this, so the written form always gives back the model's matrix.
    """
    if "rotate" in written:
        rot = written["rotate"]
        return motion_from_rotation(rot["axis"], rot["angle"], rot.get("about", (0.0, 0.0, 0.0)),
                                    written.get("xyz", (0.0, 0.0, 0.0)))
    if "matrix" in written:
        m = np.array(written["matrix"], dtype=np.float64)
        m[3] = (0.0, 0.0, 0.0, 1.0)
        return m
    return transform_from_xyz_rpy(np.asarray(written.get("xyz", (0.0, 0.0, 0.0)), dtype=np.float64),
                                  np.radians(np.asarray(written.get("rpy", (0.0, 0.0, 0.0)), dtype=np.float64)))


def _place(problem: Problem) -> tuple[int, int]:
    """Sort key putting problems in file order; those without a line first."""
    mark = problem.mark
    return (getattr(mark, "line", 0), getattr(mark, "column", 0))


def _profile_mismatch(shaft: Feature, hole: Feature, tol: Tolerance) -> str | None:
    """Why two profiles cannot fit, regardless of pose; None when they match."""
    if shaft.profile != hole.profile:
        return f"profiles differ (shaft {shaft.profile}, hole {hole.profile})"
    if shaft.profile == "circle" and abs(shaft.radius - hole.radius) > tol.linear:
        return f"radii differ (shaft {shaft.radius:g}, hole {hole.radius:g})"
    if shaft.profile == "rect":
        (ws, hs), (wh, hh) = shaft.rect, hole.rect
        close = lambda p, q: abs(p - q) <= tol.linear  # noqa: E731
        if not ((close(ws, wh) and close(hs, hh)) or (close(ws, hh) and close(hs, wh))):
            return f"key profiles differ (shaft {[ws, hs]!r}, hole {[wh, hh]!r})"
    return None

