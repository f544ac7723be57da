"""A URDF robot as an assembly file: each link an object, each joint a ``joint`` relation.

How a robot becomes an assembly (docs/cli.md, ``kr import``):

- **Units.** URDF is in metres and radians; the file's lengths are URDF's times ``scale``
  (1000 by default: millimetres, the unit the examples use), its angles degrees. The
  header comment says which.
- **Links.** Each link is an object named after it (a name kr cannot take is mended:
  each character outside ``[A-Za-z0-9_-]`` becomes ``_``, a name taken gets ``_2``, and
  the header says so). Its solid is its first visual's box, cylinder or sphere, or else
  its first collision's; each further box, cylinder or sphere of that source is an object
  of its own (``LINK_visual_2``, ...) attached to it, so that the link moves as one body;
  a link with a mesh only, or no geometry, is a placeholder block
  :data:`PLACEHOLDER_SIZE` metres a side at the mesh's origin (or the link's), said in a
  comment above it and in :attr:`Imported.notes`. The root link is stationary.
- **Poses** are the links' at every joint's zero, composed down the tree from the root
  at the world's origin; a joint whose limits leave out zero is posed at the nearer
  limit and its ``value`` says so (a file's value must lie within its limits).
- **Joints.** ``bodies: [PARENT, CHILD]``; the origin and axis are the URDF joint's, in
  the parent object's frame (the parent link's frame moved to its solid's centre).
  revolute keeps its limits (degrees), continuous is a revolute without limits,
  prismatic keeps its limits (times ``scale``), planar takes the axis as its plane's
  normal, fixed is fixed; floating gives no relation (the child is free, as every body
  without relations is), said in the notes.

- :class:`Imported` -- the assembly as data (:attr:`~Imported.document`), as text
  (:attr:`~Imported.text`, with its comments), and what was mended or left out.
- :func:`import_robot` -- a :class:`~kr.io.urdf.robot.Robot` as an :class:`Imported`.
- :func:`import_urdf` -- a URDF file read and converted in one step.
- :data:`DEFAULT_SCALE`, :data:`PLACEHOLDER_SIZE`.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import yaml

from kr.errors import ExportError, LoadError, Problem
from kr.geometry.formatting import number_text, plain_number, rounded
from kr.geometry.transforms import invert_transform, matrix_from_axis_angle, transform_from
from kr.io.urdf.robot import Geometry, Joint, Link, Robot, read_robot
from kr.model.joints import CONTROL, JOINT_NAME_LENGTH, mended_joint_name
from kr.model.numbers import COORDINATE, NAME_LENGTH
from kr.model.writer import pose_to_yaml, yaml_text

__all__ = ["Imported", "ImportedLink", "ImportedJoint", "import_robot", "import_urdf", "DEFAULT_SCALE",
           "PLACEHOLDER_SIZE", "object_name", "unit_of", "counted"]

#: URDF's metres to the file's unit unless told: millimetres.
DEFAULT_SCALE = 1000.0
#: The side of the block standing in for a mesh or a link without geometry, in metres.
PLACEHOLDER_SIZE = 0.01

_NAME_CHARACTER = re.compile(r"[^A-Za-z0-9_-]")


@dataclass(frozen=True)
class ImportedLink:
    """A link as imported: its ``object``'s name, the ``shape`` it became and where the shape came from
    (``source``: ``visual``, ``collision``, or ``placeholder`` with ``why``), and the objects its further
    boxes, cylinders and spheres of that source became (``extras``)."""

    link: str
    object: str
    shape: str
    source: str
    why: str | None = None
    #: the objects of its further primitives of the same source, each attached to ``object``
    extras: tuple[str, ...] = ()


@dataclass(frozen=True)
class ImportedJoint:
    """A joint as imported: its URDF ``type``, the relation's ``kind`` (None: no relation) and its bodies."""

    joint: str
    type: str
    kind: str | None
    bodies: tuple[str, str]


@dataclass(frozen=True)
class Imported:
    """The robot as an assembly file: ``document`` (the file as plain data), ``text`` (YAML with the
    header and comments), ``links`` and ``joints`` as imported, ``notes`` (what was mended, stood in
    for, or not kept: one line each), ``scale`` and ``unit`` (the file's length unit, in words)."""

    robot: Robot
    document: dict[str, Any]
    text: str
    links: tuple[ImportedLink, ...]
    joints: tuple[ImportedJoint, ...]
    scale: float
    unit: str
    notes: tuple[str, ...] = field(default=())

    @property
    def placeholders(self) -> tuple[str, ...]:
        """The links given a placeholder block."""
        return tuple(link.link for link in self.links if link.source == "placeholder")


def object_name(link: str, taken: set[str]) -> str:
    """A name kr takes for ``link`` (docs/format.md, "Names"), not in ``taken``; added to it."""
    base = _NAME_CHARACTER.sub("_", link)[:NAME_LENGTH] or "link"
    name, n = base, 2
    while name in taken:
        suffix = f"_{n}"
        name, n = base[:NAME_LENGTH - len(suffix)] + suffix, n + 1
    taken.add(name)
    return name


def unit_of(scale: float) -> str:
    """The file's length unit in words, for the header: ``mm`` for 1000, ``m`` for 1, else the factor."""
    named = {1.0: "m", 100.0: "cm", 1000.0: "mm", 1e6: "um"}
    return named.get(float(scale), f"1/{number_text(scale)} m")


def _r(x: float) -> int | float:
    return plain_number(rounded(float(x)))


def _rv(values: Any) -> list[int | float]:
    return [_r(x) for x in np.asarray(values, dtype=np.float64).ravel()]


def _scaled(m: np.ndarray, scale: float) -> np.ndarray:
    out = m.copy()
    out[:3, 3] *= scale
    return out


def _solid(link: Link) -> tuple[Geometry | None, str | None]:
    """The geometry a link's solid comes from (a visual's primitive, else a collision's), or None and why not."""
    primitives = [g for g in link.geometries if g.kind != "mesh"]
    if primitives:
        return primitives[0], None
    meshes = [g for g in link.geometries if g.kind == "mesh"]
    if meshes:
        return None, f"a mesh ({meshes[0].filename})"
    return None, "no geometry"


def _zero(joint: Joint) -> float:
    """The joint's value at the file's poses: zero, or the nearer limit when the limits leave zero out."""
    if joint.limits is None:
        return 0.0
    lower, upper = joint.limits
    return min(max(0.0, lower), upper)


def _motion(joint: Joint, q: float) -> np.ndarray:
    """The child's motion in the joint's frame at value ``q`` (radians or metres)."""
    if q == 0.0 or joint.axis is None:
        return np.eye(4)
    if joint.type == "prismatic":
        return transform_from(np.eye(3), joint.axis * q)
    return transform_from(matrix_from_axis_angle(joint.axis, q), np.zeros(3))


class _Converter:
    def __init__(self, robot: Robot, scale: float) -> None:
        self.robot, self.scale = robot, scale
        self.notes: list[str] = []
        self.problems: list[Problem] = []
        valid = [link.name for link in robot.links if object_name(link.name, set()) == link.name]
        taken = set(valid)  # a name kr takes as it is keeps it; the others are mended around them
        self.names = {link.name: link.name if link.name in valid else object_name(link.name, taken)
                      for link in robot.links}
        self.links = {link.name: link for link in robot.links}
        self.solids = {link.name: _solid(link) for link in robot.links}
        #: each link's further primitives of its solid's source, and the names of their objects
        self.extras: dict[str, list[tuple[str, Geometry]]] = {}
        for link in robot.links:
            first, _ = self.solids[link.name]
            more = [] if first is None else [g for g in link.geometries if g.kind != "mesh"
                                             and g.source == first.source and g is not first]
            self.extras[link.name] = [(object_name(f"{self.names[link.name]}_{g.source}_{i}", taken), g)
                                      for i, g in enumerate(more, 2)]
        self.link2world = self._poses()

    def _poses(self) -> dict[str, np.ndarray]:
        """Each link's frame in the world at the joints' zeros, the root at the origin."""
        poses = {self.robot.root: np.eye(4)}
        children = self.robot.children()
        stack = [self.robot.root]
        while stack:
            parent = stack.pop()
            for joint in children[parent]:
                poses[joint.child] = poses[parent] @ joint.origin @ _motion(joint, _zero(joint))
                stack.append(joint.child)
        return poses

    def solid2link(self, link: str) -> np.ndarray:
        geometry, _ = self.solids[link]
        if geometry is not None:
            return geometry.origin
        meshes = [g for g in self.links[link].geometries if g.kind == "mesh"]
        return meshes[0].origin if meshes else np.eye(4)

    def solid2world(self, link: str) -> np.ndarray:
        return self.link2world[link] @ self.solid2link(link)

    def obj(self, link: Link) -> tuple[dict[str, Any], ImportedLink, list[str]]:
        """The object of ``link``, what it became, and the comments above it."""
        geometry, why = self.solids[link.name]
        name = self.names[link.name]
        comments: list[str] = []
        if name != link.name:
            comments.append(f"URDF link {link.name!r}")
        out: dict[str, Any]
        if geometry is None:
            side = _r(PLACEHOLDER_SIZE * self.scale)
            out = {"shape": "block", "size": [side, side, side]}
            imported = ImportedLink(link.name, name, "block", "placeholder", why)
            comments.append(f"placeholder: {why}; a block {number_text(side)} a side stands in")
            self.notes.append(f"link {link.name!r}: {why}; a placeholder block {number_text(side)} a side "
                              "stands in for it")
        else:
            out = self.shape(link, geometry)
            extras = tuple(extra for extra, _ in self.extras[link.name])
            imported = ImportedLink(link.name, name, out["shape"], geometry.source, extras=extras)
            meshes = [g for g in link.geometries if g.kind == "mesh" and g.source == "visual"]
            if geometry.source == "collision" and meshes:
                self.notes.append(f"link {link.name!r}: its visual is a mesh ({meshes[0].filename}); its solid is "
                                  f"its collision's {geometry.kind}")
            if extras:
                self.notes.append(f"link {link.name!r}: {counted(len(extras), f'more {geometry.source}')} "
                                  f"as {counted(len(extras), 'object')} attached to {name}: "
                                  f"{', '.join(extras)} (a body is one solid)")
            left = sum(1 for g in link.geometries if g.source == geometry.source and g.kind == "mesh")
            if left:
                self.notes.append(f"link {link.name!r}: {counted(left, f'{geometry.source} mesh')} beside its "
                                  f"{geometry.kind} not imported")
        pose = pose_to_yaml(_scaled(self.solid2world(link.name), self.scale))
        self.within(pose.get("xyz", ()), link.place, f"the pose of link {link.name!r}, composed down the tree,")
        if pose:
            out["pose"] = pose
        if link.name == self.robot.root:
            out["stationary"] = True
        return out, imported, comments

    def shape(self, link: Link, geometry: Geometry) -> dict[str, Any]:
        """An object's shape keys for a box, cylinder or sphere, lengths scaled."""
        if geometry.kind == "box" and geometry.size is not None:
            return {"shape": "block", "size": _rv(np.asarray(geometry.size) * self.scale)}
        if geometry.kind == "cylinder" and geometry.radius is not None and geometry.length is not None:
            return {"shape": "cylinder", "radius": _r(geometry.radius * self.scale),
                    "length": _r(geometry.length * self.scale)}
        if geometry.kind == "sphere" and geometry.radius is not None:
            return {"shape": "sphere", "radius": _r(geometry.radius * self.scale)}
        # the reader gives every primitive its dimensions
        raise ExportError(f"link {link.name!r}: a {geometry.kind} without its dimensions")

    def extra_objects(self, link: Link) -> list[tuple[str, dict[str, Any]]]:
        """The objects of ``link``'s further primitives, each where its geometry is in the world."""
        out = []
        for name, geometry in self.extras[link.name]:
            obj = self.shape(link, geometry)
            pose = pose_to_yaml(_scaled(self.link2world[link.name] @ geometry.origin, self.scale))
            self.within(pose.get("xyz", ()), link.place, f"the pose of a {geometry.source} of link {link.name!r}")
            if pose:
                obj["pose"] = pose
            out.append((name, obj))
        return out

    def within(self, xyz: Any, place: Any, what: str) -> None:
        """Record a problem at ``place`` when a computed position lies beyond the format's coordinates."""
        if any(not COORDINATE.holds(x) for x in xyz):
            self.problems.append(Problem(place, f"expected {what} to be within {COORDINATE.text} in the file's "
                                                f"unit, got ({', '.join(number_text(x) for x in xyz)})"))

    def relation(self, joint: Joint) -> tuple[dict[str, Any] | None, ImportedJoint, str]:
        """The ``joint`` relation of a URDF joint (None for floating), what it became, and its comment."""
        parent, child = self.names[joint.parent], self.names[joint.child]
        kind = {"continuous": "revolute", "floating": None}.get(joint.type, joint.type)
        imported = ImportedJoint(joint.name, joint.type, kind, (parent, child))
        comment = f"URDF joint {joint.name!r} ({joint.type})"
        if kind is None:
            self.notes.append(f"joint {joint.name!r} (floating): no relation; {child} moves freely, as a body "
                              "without relations does")
            return None, imported, comment
        parent2world = self.solid2world(joint.parent)
        joint2parent = invert_transform(parent2world) @ self.link2world[joint.parent] @ joint.origin
        spec: dict[str, Any] = {"kind": kind, "bodies": [parent, child]}
        name = mended_joint_name(joint.name)
        if name is not None:
            spec = {"kind": kind, "name": name, "bodies": [parent, child]}
        if name != joint.name:
            kept = f"named {name!r}" if name is not None else "without a name"
            self.notes.append(f"joint {joint.name!r}: a name kr cannot keep as it is (a control character, "
                              f"more than {JOINT_NAME_LENGTH} characters, or none); its relation is {kept}")
        if kind != "fixed":
            spec["origin"] = _rv(joint2parent[:3, 3] * self.scale)
            self.within(spec["origin"], joint.place, f"the origin of joint {joint.name!r} in {parent}'s frame")
        if joint.axis is not None:
            axis = joint2parent[:3, :3] @ joint.axis
            spec["axis"] = _rv(axis / np.linalg.norm(axis))
        q = _zero(joint)
        if joint.defaulted:
            self.notes.append(f"joint {joint.name!r}: its <limit> gives no {' and no '.join(joint.defaulted)}; "
                              f"URDF's default 0 taken")
        if joint.limits is not None:
            lower, upper = joint.limits
            if kind == "revolute":
                spec["limits"] = [_r(math.degrees(lower)), _r(math.degrees(upper))]
            else:
                spec["limits"] = [_r(lower * self.scale), _r(upper * self.scale)]
            if q != 0.0:
                value = _r(math.degrees(q)) if kind == "revolute" else _r(q * self.scale)
                spec["value"] = value
                self.notes.append(f"joint {joint.name!r}: its limits leave out zero; posed at {number_text(value)}"
                                  f"{' degrees' if kind == 'revolute' else ''}, the nearer limit")
        return {"joint": spec}, imported, comment


def _comment_lines(lines: list[str], indent: str = "") -> str:
    """YAML comment lines; a line break in a name read from the URDF cannot end the comment early."""
    return "".join(f"{indent}# {CONTROL.sub(' ', line)}\n" for line in lines)


def counted(n: int, what: str) -> str:
    """``1 link``, ``2 links``: a count and its noun for a message."""
    return f"{n} {what}{'' if n == 1 else 's'}"


def _indented(text: str, indent: str) -> str:
    return "".join(f"{indent}{line}\n" for line in text.splitlines())


def import_robot(robot: Robot, scale: float = DEFAULT_SCALE) -> Imported:
    """The robot as an assembly file (see the module's docstring), lengths times ``scale``.

    The robot's numbers must have been read with the same ``scale``
    (:func:`~kr.io.urdf.robot.read_robot`), which checks them against the format's ranges.
    """
    if not (math.isfinite(scale) and scale > 0.0):
        raise ExportError(f"expected a positive scale, got {scale!r}")
    converter = _Converter(robot, scale)
    objects: dict[str, Any] = {}
    links: list[ImportedLink] = []
    object_text: list[str] = []
    relations: list[dict[str, Any]] = []
    relation_text: list[str] = []
    for link in robot.links:
        obj, imported, comments = converter.obj(link)
        objects[imported.object] = obj
        links.append(imported)
        object_text.append(_comment_lines(comments, "  ") + _indented(yaml_text({imported.object: obj}), "  "))
        for extra, extra_obj in converter.extra_objects(link):
            objects[extra] = extra_obj
            where = f"URDF link {link.name!r}: a further {imported.source}, attached to {imported.object}"
            object_text.append(_comment_lines([where], "  ") + _indented(yaml_text({extra: extra_obj}), "  "))
            relations.append({"attached": [imported.object, extra]})
            relation_text.append(_comment_lines([f"URDF link {link.name!r}: one body"])
                                 + yaml_text([relations[-1]]))
    joints: list[ImportedJoint] = []
    for joint in robot.joints:
        relation, imported_joint, comment = converter.relation(joint)
        joints.append(imported_joint)
        if relation is None:
            relation_text.append(_comment_lines([f"{comment}: no relation (a floating joint leaves the child free)"]))
        else:
            relations.append(relation)
            relation_text.append(_comment_lines([comment]) + yaml_text([relation]))
    if converter.problems:
        raise LoadError(converter.problems)
    if robot.ignored:
        converter.notes.append(f"not imported: {'; '.join(robot.ignored)}")
    unit = unit_of(scale)
    document: dict[str, Any] = {"format": 1, "assembly": robot.name, "objects": objects}
    if relations:
        document["relations"] = relations
    header = [f"{robot.name}: imported by kr from {robot.file} ({counted(len(robot.links), 'link')}, "
              f"{counted(len(robot.joints), 'joint')})",
              f"units: {unit} (URDF's metres x {number_text(scale)}); angles in degrees",
              "poses: the links' at every joint's zero, the root link stationary at the origin",
              *(f"note: {note}" for note in converter.notes)]
    name = yaml.safe_dump({"assembly": robot.name}, default_flow_style=False, allow_unicode=True, width=120)
    text = _comment_lines(header) + "format: 1\n" + name + "objects:\n" + "".join(object_text)
    if relations:
        text += "relations:\n"
    text += "".join(relation_text)  # a floating joint's comment alone when no joint made a relation
    return Imported(robot, document, text, tuple(links), tuple(joints), scale, unit, tuple(converter.notes))


def import_urdf(path: str | os.PathLike[str], scale: float = DEFAULT_SCALE) -> Imported:
    """The URDF file ``path`` as an assembly file, lengths times ``scale``.

    Raises :class:`kr.errors.LoadError` for a URDF kr cannot read (every problem, each at
    its element's place), :class:`OSError` for a file that cannot be read, and
    :class:`kr.errors.ExportError` for a scale that is not a positive number.
    """
    if not (isinstance(scale, (int, float)) and math.isfinite(scale) and scale > 0.0):
        raise ExportError(f"expected a positive scale, got {scale!r}")
    return import_robot(read_robot(path, scale), scale)
