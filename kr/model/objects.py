"""The objects of an assembly file and their features, read into an :class:`ObjectTable`.

- :func:`read_objects` -- the ``objects:`` table (nested assemblies' ``parts:`` too):
  shapes (block, cylinder, sphere, assembly), dimensions, poses composed into world
  poses, stationary, rigid, features (built-in ones of the shape, plus the file's faces,
  holes and shafts).
- :class:`ObjectTable` -- what was read: each object's fields, parents first; world
  poses; which objects have a rough or unknown pose; which objects and features did
  not load (so that references to them are not reported again); the relation lists
  found inside assemblies, for
  :mod:`kr.model.relations` to read once every object is known.
- :func:`relation_entries` -- the items of one ``relations:`` list, kept unread.

Problems go to the :class:`~kr.model.readers.Reader`; an object that fails is left out
and reading goes on.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np

from kr.geometry.features import (
    Feature,
    block_features,
    cylinder_features,
    feature_frame,
    frozen_frame,
    sphere_features,
)
from kr.geometry.transforms import unit_direction
from kr.model.assembly import SHAPES, ObjectModel
from kr.model.numbers import COORDINATE, DIRECTION, LENGTH
from kr.model.readers import Reader, got
from marked_yaml.reader import mark_of

__all__ = ["read_objects", "relation_entries", "ObjectTable", "RelationEntry"]

_OBJECT_KEYS = {
    "block": ("shape", "size", "pose", "stationary", "features"),
    "cylinder": ("shape", "radius", "length", "pose", "stationary", "features"),
    "sphere": ("shape", "radius", "pose", "stationary", "features"),
    "assembly": ("shape", "pose", "stationary", "rigid", "parts", "relations"),
}
_REQUIRED = {"block": ("size",), "cylinder": ("radius", "length"), "sphere": ("radius",), "assembly": ("parts",)}
_FEATURE_KEYS = {
    "face": ("kind", "at", "normal", "xdir", "extent", "radius"),
    "hole": ("kind", "at", "axis", "xdir", "radius", "profile", "depth", "through"),
    "shaft": ("kind", "at", "axis", "xdir", "radius", "profile", "length"),
}


class RelationEntry(NamedTuple):
    """One item of a ``relations:`` list, unread: the item, its mark, the assembly listing it (None: the file)."""

    item: Any
    mark: Any
    listed_in: str | None


@dataclass
class ObjectTable:
    """The objects read from a file, and what the relations and tasks need to know about them.

    ``fields`` holds each object's :class:`~kr.model.assembly.ObjectModel` fields, an
    assembly before its parts; ``world`` its world pose. ``broken`` objects have a
    wrong pose (theirs or an enclosing assembly's), ``unplaced`` ones a rough or unknown
    one (theirs or an enclosing assembly's): relations are not checked against either.
    ``marked`` maps each object whose own pose is rough or unknown to where that was
    said. ``failed_objects`` did not load at all; ``failed_features`` are
    ``OBJECT.FEATURE`` that did not; ``incomplete`` objects may lack features.
    ``rigid_stated`` are the assemblies whose ``rigid:`` key was given.
    """

    fields: dict[str, dict[str, Any]] = field(default_factory=dict)
    world: dict[str, np.ndarray] = field(default_factory=dict)
    broken: set[str] = field(default_factory=set)
    unplaced: set[str] = field(default_factory=set)
    marked: dict[str, Any] = field(default_factory=dict)
    failed_objects: set[str] = field(default_factory=set)
    failed_features: set[str] = field(default_factory=set)
    incomplete: set[str] = field(default_factory=set)
    rigid_stated: set[str] = field(default_factory=set)
    relation_lists: list[RelationEntry] = field(default_factory=list)

    def parent(self, name: str) -> str | None:
        """The assembly ``name`` is a part of (None at the top)."""
        parent: str | None = self.fields[name]["parent"]
        return parent

    def chain(self, name: str) -> list[str]:
        """The assemblies holding ``name``, innermost first."""
        out: list[str] = []
        parent = self.parent(name)
        while parent is not None:
            out.append(parent)
            parent = self.parent(parent)
        return out

    def features(self) -> dict[str, Mapping[str, Feature]]:
        """Each object's features, by name."""
        return {name: spec["features"] for name, spec in self.fields.items()}

    def models(self, owners: set[str | None]) -> dict[str, ObjectModel]:
        """The objects as models (when something was wrong, of what did load); ``owners`` own relations.

        An assembly whose ``rigid:`` key was not given is rigid when it owns no relation.
        """
        out = {}
        for name, spec in self.fields.items():
            if spec["shape"] == "assembly" and name not in self.rigid_stated:
                spec = {**spec, "rigid": name not in owners}
            out[name] = ObjectModel(**spec)
        return out


def relation_entries(reader: Reader, value: Any, mark: Any, listed_in: str | None) -> list[RelationEntry]:
    """The items of a ``relations:`` list (``listed_in`` the assembly holding it, None: the file), unread."""
    if not isinstance(value, list):
        where = "relations" if listed_in is None else f"the relations of {listed_in}"
        reader.problem(mark, f"expected {where} to be a list, got {got(value)}")
        return []
    return [RelationEntry(item, mark_of(value, i), listed_in) for i, item in enumerate(value)]


def read_objects(reader: Reader, value: Any, mark: Any) -> ObjectTable:
    """Read the file's ``objects:`` table (``value`` at ``mark``), nested parts included."""
    objects = _ObjectReader(reader)
    objects.table_of(value, mark, None, np.eye(4))
    return objects.table


class _ObjectReader:
    """One pass over a file's objects, filling an :class:`ObjectTable`."""

    def __init__(self, reader: Reader) -> None:
        self.reader = reader
        self.table = ObjectTable()
        self.marks: dict[str, Any] = {}

    def table_of(self, value: Any, mark: Any, parent: str | None, parent2world: np.ndarray) -> list[str]:
        where = "objects" if parent is None else f"the parts of {parent}"
        if not isinstance(value, dict):
            self.reader.problem(mark, f"expected {where} to be a mapping of names to objects, got {got(value)}")
            return []
        names = []
        for key, spec in value.items():
            key_mark = mark_of(value, key, of_key=True)
            name = self.reader.name(key, key_mark, "an object name")
            if name is None:
                continue
            if name in self.marks:
                self.reader.problem(key_mark, f"duplicate object name {name!r} (first given at {self.marks[name]})")
                continue
            self.marks[name] = key_mark
            if self.object(name, spec, mark_of(value, key), parent, parent2world):
                names.append(name)
            else:
                self.table.failed_objects.add(name)
        return names

    def object(self, name: str, value: Any, mark: Any, parent: str | None, parent2world: np.ndarray) -> bool:
        reader, table = self.reader, self.table
        if not isinstance(value, dict):
            reader.problem(mark, f"expected object {name} to be a mapping, got {got(value)}")
            return False
        shape = value.get("shape", "assembly" if "parts" in value else None)
        if shape not in SHAPES:
            if shape is None:
                reader.problem(mark, f"missing key 'shape' in object {name} (or 'parts' for an assembly)")
            else:
                reader.problem(mark_of(value, "shape"),
                               f"expected shape 'block', 'cylinder', 'sphere' or 'assembly', got {got(shape)}")
            return False
        spec = reader.mapping(value, mark, f"object {name} ({shape})", _OBJECT_KEYS[shape], _REQUIRED[shape])
        if spec is None:
            return False
        pose_mark = mark_of(spec, "pose") if "pose" in spec else None
        read = reader.object_pose(spec["pose"], pose_mark, f"the pose of {name}") if "pose" in spec else None
        pose = read.pose if read is not None else None
        stationary = reader.flag(spec["stationary"], mark_of(spec, "stationary"), f"stationary of {name}") \
            if "stationary" in spec else False
        if ("pose" in spec and read is None) or (parent is not None and parent in table.broken):
            table.broken.add(name)
        body2parent = pose.matrix if pose is not None else np.eye(4)
        body2world = parent2world @ body2parent
        fields: dict[str, Any] = {"name": name, "shape": shape, "body2parent": body2parent, "parent": parent,
                                  "stationary": bool(stationary), "pose_written": pose.written if pose else None,
                                  "mark": mark_of(spec), "pose_mark": pose_mark}
        if read is not None and read.state != "given":
            fields["pose_state"] = read.state
            table.marked[name] = read.state_mark
        if name in table.marked or (parent is not None and parent in table.unplaced):
            table.unplaced.add(name)
        if "rigid" in spec:
            rigid = reader.flag(spec["rigid"], mark_of(spec, "rigid"), f"rigid of {name}")
            if rigid is not None:
                fields["rigid"] = rigid
                table.rigid_stated.add(name)
        # Registered before its parts, so that objects run parents first.
        table.fields[name] = fields
        table.world[name] = body2world
        features: dict[str, Feature] = {}
        if shape != "assembly":
            table.incomplete.add(name)
        if shape == "block" and "size" in spec:
            size = reader.vector(spec["size"], mark_of(spec, "size"), f"the size of {name}", LENGTH)
            if size is not None:
                fields["size"] = tuple(float(v) for v in size)
                features = block_features(name, size)
                table.incomplete.discard(name)
        elif shape == "cylinder" and "radius" in spec and "length" in spec:
            radius = reader.number(spec["radius"], mark_of(spec, "radius"), f"the radius of {name}", LENGTH)
            length = reader.number(spec["length"], mark_of(spec, "length"), f"the length of {name}", LENGTH)
            if radius is not None and length is not None:
                fields.update(radius=radius, length=length)
                features = cylinder_features(name, radius, length)
                table.incomplete.discard(name)
        elif shape == "sphere" and "radius" in spec:
            radius = reader.number(spec["radius"], mark_of(spec, "radius"), f"the radius of {name}", LENGTH)
            if radius is not None:
                fields["radius"] = radius
                features = sphere_features(name, radius)
                table.incomplete.discard(name)
        if "features" in spec:
            self.feature_table(name, shape, spec["features"], mark_of(spec, "features"), features)
        fields["features"] = features
        if shape == "assembly":
            parts = self.table_of(spec["parts"], mark_of(spec, "parts"), name, body2world) if "parts" in spec else []
            if "parts" in spec and isinstance(spec["parts"], dict) and not spec["parts"]:
                reader.problem(mark_of(spec, "parts"), f"expected assembly {name} to have at least one part, got none")
            fields["parts"] = tuple(parts)
            if "relations" in spec:
                entries = relation_entries(reader, spec["relations"], mark_of(spec, "relations"), name)
                table.relation_lists.extend(entries)
        return True

    # -- features --------------------------------------------------------------------

    def feature_table(self, obj: str, shape: str, value: Any, mark: Any, features: dict[str, Feature]) -> None:
        if not isinstance(value, dict):
            self.reader.problem(mark, f"expected the features of {obj} to be a mapping of names to features, "
                                      f"got {got(value)}")
            self.table.incomplete.add(obj)
            return
        for key, spec in value.items():
            key_mark = mark_of(value, key, of_key=True)
            name = self.reader.name(key, key_mark, "a feature name")
            if name is None:
                continue
            if name in features:
                self.reader.problem(key_mark,
                                    f"duplicate feature name {name!r} in {obj} (a built-in feature of a {shape})")
                continue
            feature = self.feature(obj, name, spec, mark_of(value, key))
            if feature is not None:
                features[name] = feature
            else:
                self.table.failed_features.add(f"{obj}.{name}")

    def feature(self, obj: str, name: str, value: Any, mark: Any) -> Feature | None:
        reader = self.reader
        ref = f"{obj}.{name}"
        if not isinstance(value, dict):
            reader.problem(mark, f"expected feature {ref} to be a mapping, got {got(value)}")
            return None
        kind = value.get("kind")
        if not isinstance(kind, str) or kind not in _FEATURE_KEYS:
            reader.problem(mark_of(value, "kind") if "kind" in value else mark,
                           f"expected kind 'face', 'hole' or 'shaft' for feature {ref}, got {got(kind)}")
            return None
        axis_key = "normal" if kind == "face" else "axis"
        required = ("at", axis_key) + (("length",) if kind == "shaft" else ())
        spec = reader.mapping(value, mark, f"feature {ref} ({kind})", _FEATURE_KEYS[kind], required)
        if spec is None or any(k not in spec for k in required):
            return None
        at = reader.vector(spec["at"], mark_of(spec, "at"), f"'at' of {ref}", COORDINATE)
        axis = reader.vector(spec[axis_key], mark_of(spec, axis_key), f"{axis_key} of {ref}", DIRECTION)
        xdir = reader.vector(spec["xdir"], mark_of(spec, "xdir"), f"xdir of {ref}", DIRECTION) \
            if "xdir" in spec else None
        if at is None or axis is None or ("xdir" in spec and xdir is None):
            return None
        try:
            unit_direction(axis, reader.tol)
        except ValueError as err:
            reader.problem(mark_of(spec, axis_key), f"{axis_key} of {ref}: {err}")
            return None
        try:
            frame = feature_frame(at, axis, xdir, reader.tol)
        except ValueError as err:
            reader.problem(mark_of(spec, "xdir"), f"xdir of {ref}: {err}")
            return None
        data: dict[str, Any] = {}
        ok = self.face(ref, spec, mark, data) if kind == "face" else self.hole_or_shaft(ref, kind, spec, mark, data)
        if not ok:
            return None
        source = (tuple(at.tolist()), tuple(axis.tolist()), None if xdir is None else tuple(xdir.tolist()))
        return Feature(obj, name, kind, frozen_frame(frame), source=source, mark=mark, **data)

    def face(self, ref: str, spec: dict[str, Any], mark: Any, data: dict[str, Any]) -> bool:
        reader = self.reader
        if "extent" in spec and "radius" in spec:
            reader.problem(mark, f"expected either 'extent' or 'radius' for face {ref}, got both")
            return False
        if "extent" in spec:
            extent = reader.vector(spec["extent"], mark_of(spec, "extent"), f"extent of {ref}", LENGTH, 2)
            if extent is None:
                return False
            data["extent"] = (float(extent[0]) / 2.0, float(extent[1]) / 2.0)
        elif "radius" in spec:
            data["radius"] = reader.number(spec["radius"], mark_of(spec, "radius"), f"radius of {ref}", LENGTH)
            return data["radius"] is not None
        return True

    def hole_or_shaft(self, ref: str, kind: str, spec: dict[str, Any], mark: Any, data: dict[str, Any]) -> bool:
        reader = self.reader
        ok = self.profile(ref, spec, mark, data)
        if kind == "shaft":
            data["length"] = reader.number(spec["length"], mark_of(spec, "length"), f"length of {ref}", LENGTH)
            return ok and data["length"] is not None
        through = reader.flag(spec["through"], mark_of(spec, "through"), f"through of {ref}") \
            if "through" in spec else False
        data["through"] = bool(through)
        if "depth" in spec:
            data["depth"] = reader.number(spec["depth"], mark_of(spec, "depth"), f"depth of {ref}", LENGTH)
            ok = ok and data["depth"] is not None
        elif not through:
            reader.problem(mark, f"missing key 'depth' in feature {ref} (hole; or through: true)")
            ok = False
        return ok and through is not None

    def profile(self, ref: str, spec: dict[str, Any], mark: Any, data: dict[str, Any]) -> bool:
        reader = self.reader
        if ("radius" in spec) == ("profile" in spec):
            reader.problem(mark, f"expected exactly one of 'radius' and 'profile' in feature {ref}, got "
                                 f"{'both' if 'radius' in spec else 'neither'}")
            return False
        if "radius" in spec:
            data["radius"] = reader.number(spec["radius"], mark_of(spec, "radius"), f"radius of {ref}", LENGTH)
            return data["radius"] is not None
        prof = reader.mapping(spec["profile"], mark_of(spec, "profile"), f"the profile of {ref}", ("rect",), ("rect",))
        if prof is None or "rect" not in prof:
            return False
        rect = reader.vector(prof["rect"], mark_of(prof, "rect"), f"rect of {ref}", LENGTH, 2)
        if rect is None:
            return False
        data["rect"] = (float(rect[0]), float(rect[1]))
        return True
