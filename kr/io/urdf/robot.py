"""A URDF robot read and checked: its links, its joints, and the tree they make.

What is read (the URDF specification's elements; others are ignored, and noted):
``<robot name>``, its ``<link name>`` elements with their ``<visual>`` and
``<collision>`` (``<origin xyz rpy>``, ``<geometry>``: ``<box size>``, ``<cylinder
radius length>``, ``<sphere radius>``, ``<mesh filename>``), and its ``<joint name
type>`` elements with ``<origin>``, ``<parent link>``, ``<child link>``, ``<axis xyz>``
and ``<limit lower upper>``. URDF is in metres and radians.

What is refused, each at its element's place (``FILE:LINE:COL``), every element's
problems at once, then (when the elements are sound) the tree's: a root element that is
not ``<robot>``, unexpanded xacro (run ``xacro`` first), a missing name, attribute,
``<parent>`` or ``<child>``, a number that is not one or lies out of its range (the
assembly format's ranges, :mod:`kr.model.numbers`, after the lengths are scaled), a
geometry of no shape kr knows, a link or a joint named twice, an unknown joint type, a
revolute, continuous, prismatic or planar joint without ``<axis>`` (URDF would take
(1, 0, 0); an axis left out is more often forgotten than meant, so kr asks for it
written), a zero axis, a revolute or prismatic joint without ``<limit>`` (URDF requires
one), a lower limit above the upper; then a joint to a link the robot does not have, a
link joined to itself or with two parents, no link, no root link, two roots, a loop.

- :class:`Geometry`, :class:`Link`, :class:`Joint`, :class:`Robot` -- the robot as data, in
  metres and radians; every part keeps the place of its element.
- :func:`read_robot` -- a URDF file as a :class:`Robot`, or a :class:`kr.errors.LoadError`.
- :data:`JOINT_TYPES`, :data:`AXIS_TYPES` -- the joint types URDF has, those that need an axis.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from kr.errors import LoadError, Problem
from kr.geometry.formatting import number_text
from kr.geometry.transforms import transform_from_xyz_rpy, unit_direction
from kr.io.urdf.xml_tree import Element, Place, parse_xml, read_xml
from kr.model.numbers import COORDINATE, DIRECTION, LENGTH, ROTATION, Range

__all__ = ["Geometry", "Link", "Joint", "Robot", "read_robot", "parse_robot", "JOINT_TYPES", "AXIS_TYPES"]

#: URDF's joint types.
JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")
#: The joint types whose ``<axis>`` means something (the turn's, the slide's, the plane's normal).
AXIS_TYPES = ("revolute", "continuous", "prismatic", "planar")
#: The joint types whose ``<limit lower upper>`` is read: a turn (radians) and a slide (metres).
LIMITED_TYPES = ("revolute", "prismatic")

# An XML Schema decimal or double as URDF writes them; Python's float() takes more ("1_0", "nan", "inf").
_NUMBER = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?")


@dataclass(frozen=True)
class Geometry:
    """A link's shape: ``kind`` box, cylinder, sphere or mesh; ``size`` (box), ``radius`` and ``length``
    (metres); ``filename`` (mesh); ``origin`` its frame in the link's; ``source`` visual or collision."""

    kind: str
    origin: np.ndarray
    source: str
    place: Place
    size: tuple[float, float, float] | None = None
    radius: float | None = None
    length: float | None = None
    filename: str | None = None


@dataclass(frozen=True)
class Link:
    """A URDF link: its name, its geometries (visuals first, then collisions) and its place."""

    name: str
    place: Place
    geometries: tuple[Geometry, ...] = ()


@dataclass(frozen=True)
class Joint:
    """A URDF joint: ``origin`` the child link's frame in the parent's at the joint's zero; ``axis``
    in that frame (None where the type has none); ``limits`` (lower, upper) in radians or metres."""

    name: str
    type: str
    parent: str
    child: str
    origin: np.ndarray
    place: Place
    axis: np.ndarray | None = None
    limits: tuple[float, float] | None = None
    ignored: tuple[str, ...] = ()
    #: the ``<limit>`` attributes (``lower``, ``upper``) not given, taken at URDF's default 0
    defaulted: tuple[str, ...] = ()


@dataclass(frozen=True)
class Robot:
    """The robot: links and joints in file order, the root link, and what was read but not kept."""

    name: str
    file: str
    links: tuple[Link, ...]
    joints: tuple[Joint, ...]
    root: str
    ignored: tuple[str, ...] = ()

    def children(self) -> dict[str, list[Joint]]:
        """Each link's joints to its children, in file order."""
        out: dict[str, list[Joint]] = {link.name: [] for link in self.links}
        for joint in self.joints:
            out[joint.parent].append(joint)
        return out


class _Bounded(NamedTuple):
    """A kind of number: its range in the assembly file, and the factor from URDF's value to the file's."""

    range: Range
    factor: float
    unit: str


class _Reader:
    """Reads the elements, collecting every problem instead of stopping at the first."""

    def __init__(self, file: str, scale: float) -> None:
        self.file, self.scale = file, scale
        self.problems: list[Problem] = []
        self.length = _Bounded(LENGTH, scale, "m")
        self.coordinate = _Bounded(COORDINATE, scale, "m")
        # an origin's angles are composed, not written: bounded as a turn is (2 pi past a turn is still an angle)
        self.angle = _Bounded(ROTATION, 180.0 / math.pi, "rad")
        self.turn = _Bounded(ROTATION, 180.0 / math.pi, "rad")
        self.direction = _Bounded(DIRECTION, 1.0, "")

    def problem(self, place: Place, message: str) -> None:
        self.problems.append(Problem(place, message))

    def attribute(self, element: Element, name: str, owner: str | None = None) -> str | None:
        """The attribute's text, or None and a problem when it is missing."""
        value = element.attributes.get(name)
        if value is None:
            where = f" in {owner}" if owner else ""
            self.problem(element.place, f"missing attribute '{name}' in {element.label()}{where}")
        return value

    def numbers(self, element: Element, name: str, count: int, kind: _Bounded, what: str,
                default: tuple[float, ...] | None = None) -> tuple[float, ...] | None:
        """``count`` numbers from the attribute ``name`` (``default`` when it is absent), each checked
        against ``kind``'s range once converted to the assembly file's unit; None after a problem."""
        text = element.attributes.get(name)
        if text is None:
            if default is None:
                self.problem(element.place, f"missing attribute '{name}' in {element.label()} of {what}")
            return default
        words = text.split()
        if len(words) != count or not all(_NUMBER.fullmatch(w) for w in words):
            expected = "a number" if count == 1 else f"{count} numbers"
            self.problem(element.place, f"expected {name}={_shown(text)} in {element.label()} of {what} to be "
                                        f"{expected} separated by blanks")
            return None
        values = tuple(float(w) for w in words)
        for i, (word, value) in enumerate(zip(words, values, strict=True)):
            converted = value * kind.factor
            if not (math.isfinite(converted) and kind.range.holds(converted)):
                index = f"[{i}]" if count > 1 else ""
                unit = f" {kind.unit}" if kind.unit else ""
                scaled = "" if kind.factor == 1.0 else f" ({word}{unit} is {_number(converted)} in the file)"
                self.problem(element.place, f"expected {name}{index} in {element.label()} of {what} to be "
                                            f"{kind.range.text}{scaled}, got {word}")
                return None
        return values

    def origin(self, parent: Element, what: str) -> np.ndarray | None:
        """The transform of ``parent``'s ``<origin xyz rpy>`` (identity without one), or None after a problem."""
        element = parent.first("origin")
        if element is None:
            return np.eye(4)
        xyz = self.numbers(element, "xyz", 3, self.coordinate, what, (0.0, 0.0, 0.0))
        rpy = self.numbers(element, "rpy", 3, self.angle, what, (0.0, 0.0, 0.0))
        if xyz is None or rpy is None:
            return None
        return transform_from_xyz_rpy(xyz, rpy)


def _shown(text: str) -> str:
    return repr(text) if len(text) <= 60 else f"{text[:60]!r}… ({len(text)} characters)"


def _number(x: float) -> str:
    return number_text(x)


def _geometry(reader: _Reader, holder: Element, source: str, link: str) -> Geometry | None:
    """The geometry of a ``<visual>`` or ``<collision>``, or None (a problem, or none given)."""
    what = f"the {source} of link {link!r}"
    origin = reader.origin(holder, what)
    element = holder.first("geometry")
    if element is None:
        return None
    shapes = [child for child in element.children if child.tag in ("box", "cylinder", "sphere", "mesh")]
    if len(shapes) != 1:
        given = ", ".join(f"<{child.tag}>" for child in element.children) or "nothing"
        reader.problem(element.place, f"expected one of <box>, <cylinder>, <sphere>, <mesh> in <geometry> of {what}, "
                                      f"got {given}")
        return None
    shape = shapes[0]
    if origin is None:
        return None
    if shape.tag == "box":
        size = reader.numbers(shape, "size", 3, reader.length, what)
        return None if size is None else Geometry("box", origin, source, shape.place, size=(size[0], size[1], size[2]))
    if shape.tag == "sphere":
        radius = reader.numbers(shape, "radius", 1, reader.length, what)
        return None if radius is None else Geometry("sphere", origin, source, shape.place, radius=radius[0])
    if shape.tag == "cylinder":
        radius = reader.numbers(shape, "radius", 1, reader.length, what)
        length = reader.numbers(shape, "length", 1, reader.length, what)
        if radius is None or length is None:
            return None
        return Geometry("cylinder", origin, source, shape.place, radius=radius[0], length=length[0])
    filename = reader.attribute(shape, "filename", what)
    return Geometry("mesh", origin, source, shape.place, filename=filename or "")


def _link(reader: _Reader, element: Element) -> Link | None:
    name = reader.attribute(element, "name")
    if name is None:
        return None
    geometries: list[Geometry] = []
    for source in ("visual", "collision"):
        for holder in element.all(source):
            geometry = _geometry(reader, holder, source, name)
            if geometry is not None:
                geometries.append(geometry)
    return Link(name, element.place, tuple(geometries))


def _axis(reader: _Reader, element: Element, what: str) -> np.ndarray | None:
    axis_element = element.first("axis")
    if axis_element is None:
        reader.problem(element.place, f"missing <axis> in {element.label()} ({what}): kr takes no default axis "
                                      "(URDF's is (1, 0, 0); write <axis xyz=\"1 0 0\"/> if that is meant)")
        return None
    xyz = reader.numbers(axis_element, "xyz", 3, reader.direction, f"joint {element.attributes.get('name')!r}")
    if xyz is None:
        return None
    try:
        return unit_direction(xyz)
    except ValueError:
        reader.problem(axis_element.place, f"expected a direction in <axis> of {element.label()}, got "
                                           f"{_shown(axis_element.attributes['xyz'])} (zero)")
        return None


def _limits(reader: _Reader, element: Element, kind: str) -> tuple[float, float] | None:
    limit = element.first("limit")
    if limit is None:
        reader.problem(element.place, f"missing <limit> in {element.label()} ({kind}): URDF requires one "
                                      "(a turn without limits is a continuous joint)")
        return None
    bounded = reader.turn if kind == "revolute" else reader.coordinate
    what = f"joint {element.attributes.get('name')!r}"
    lower = reader.numbers(limit, "lower", 1, bounded, what, (0.0,))
    upper = reader.numbers(limit, "upper", 1, bounded, what, (0.0,))
    if lower is None or upper is None:
        return None
    if lower[0] > upper[0]:
        reader.problem(limit.place, f"expected lower <= upper in <limit> of {element.label()}, "
                                    f"got lower={_number(lower[0])} and upper={_number(upper[0])}")
        return None
    return lower[0], upper[0]


def _joint(reader: _Reader, element: Element) -> Joint | None:
    name = reader.attribute(element, "name")
    kind = reader.attribute(element, "type", None if name is None else f"joint {name!r}")
    if name is None or kind is None:
        return None
    if kind not in JOINT_TYPES:
        reader.problem(element.place, f"expected the type of {element.label()} to be one of {', '.join(JOINT_TYPES)}, "
                                      f"got {_shown(kind)}")
        return None
    ends: list[str | None] = []
    for tag in ("parent", "child"):
        end = element.first(tag)
        if end is None:
            reader.problem(element.place, f"missing <{tag}> in {element.label()}")
            ends.append(None)
        else:
            ends.append(reader.attribute(end, "link", f"{element.label()}"))
    origin = reader.origin(element, f"joint {name!r}")
    axis = _axis(reader, element, kind) if kind in AXIS_TYPES else None
    limits = _limits(reader, element, kind) if kind in LIMITED_TYPES else None
    parent, child = ends
    if parent is None or child is None or origin is None:
        return None
    if kind in AXIS_TYPES and axis is None or kind in LIMITED_TYPES and limits is None:
        return None
    ignored = tuple(f"{element.label()}: <{tag}> (kr has no {meaning})" for tag, meaning in _UNKEPT.items()
                    if element.first(tag) is not None)
    limit = element.first("limit")
    defaulted = tuple(end for end in ("lower", "upper") if limits is not None and limit is not None
                      and end not in limit.attributes)
    return Joint(name, kind, parent, child, origin, element.place, axis, limits, ignored, defaulted)


#: Joint elements read but not kept, and what kr lacks to keep them.
_UNKEPT = {"mimic": "coupling of one joint to another", "dynamics": "damping or friction",
           "safety_controller": "soft limits", "calibration": "calibration"}


def _unique(reader: _Reader, items: list[Link] | list[Joint], what: str) -> dict[str, Link | Joint]:
    seen: dict[str, Link | Joint] = {}
    for item in items:
        if item.name in seen:
            reader.problem(item.place, f"{what} {item.name!r} is named twice (first at {seen[item.name].place})")
        else:
            seen[item.name] = item
    return seen


def _tree(reader: _Reader, robot: Element, links: dict[str, Link], joints: list[Joint]) -> str | None:
    """The root link once every joint joins known links into one tree; None after a problem."""
    parent_of: dict[str, Joint] = {}
    for joint in joints:
        for end in (joint.parent, joint.child):
            if end not in links:
                reader.problem(joint.place, f"joint {joint.name!r} names the link {end!r}, which the robot "
                                            "does not have")
        if joint.parent == joint.child:
            reader.problem(joint.place, f"joint {joint.name!r} joins the link {joint.child!r} to itself "
                                        "(a loop)")
        elif joint.child in parent_of:
            first = parent_of[joint.child]
            reader.problem(joint.place, f"link {joint.child!r} has two parents: joint {first.name!r} (at "
                                        f"{first.place}) and joint {joint.name!r} (URDF is a tree; a closed chain "
                                        "is a loop)")
        else:
            parent_of[joint.child] = joint
    if reader.problems:
        return None
    roots = [name for name in links if name not in parent_of]
    if not links:
        reader.problem(robot.place, f"expected at least one <link> in {robot.label()}, got none")
        return None
    if not roots:
        loop = _loop(parent_of, next(iter(links)))
        reader.problem(robot.place, f"no root link in {robot.label()}: every link is a joint's child "
                                    f"(a loop: {_loop_text(loop)})")
        return None
    if len(roots) > 1:
        placed = ", ".join(f"{name!r} (at {links[name].place})" for name in roots)
        reader.problem(links[roots[1]].place, f"expected one root link (a link no joint has as its child), got "
                                              f"{len(roots)}: {placed}; join them by a joint (a fixed one, say)")
        return None
    reached = _reached(roots[0], joints)
    for name in links:
        if name not in reached:
            loop = _loop(parent_of, name)
            first = parent_of[loop[0].child] if loop else parent_of[name]
            reader.problem(first.place, f"the joints {_loop_text(loop)} make a loop, which no root reaches")
            return None
    return roots[0]


def _reached(root: str, joints: list[Joint]) -> set[str]:
    children: dict[str, list[str]] = {}
    for joint in joints:
        children.setdefault(joint.parent, []).append(joint.child)
    reached, stack = {root}, [root]
    while stack:
        for child in children.get(stack.pop(), []):
            if child not in reached:
                reached.add(child)
                stack.append(child)
    return reached


def _loop(parent_of: dict[str, Joint], start: str) -> list[Joint]:
    """The joints of the loop reached by walking up from ``start`` (every link met has a parent)."""
    seen: list[str] = []
    at = start
    while at not in seen and at in parent_of:
        seen.append(at)
        at = parent_of[at].parent
    if at not in seen:
        return []
    cycle = seen[seen.index(at):]
    return [parent_of[name] for name in reversed(cycle)]


def _loop_text(loop: list[Joint]) -> str:
    return " -> ".join(f"{j.name!r} ({j.parent} to {j.child})" for j in loop) or "none found"


def _ignored(robot: Element) -> tuple[str, ...]:
    """The robot's top-level elements kr reads nothing from, by tag and count."""
    counts: dict[str, int] = {}
    for child in robot.children:
        if child.tag not in ("link", "joint"):
            counts[child.tag] = counts.get(child.tag, 0) + 1
    out = tuple(f"<{tag}> x {n}" if n > 1 else f"<{tag}>" for tag, n in counts.items())
    inertials = sum(1 for link in robot.all("link") if link.first("inertial") is not None)
    if inertials:
        out += (f"<inertial> of {inertials} link{'s' if inertials > 1 else ''} (kr export estimates masses from "
                "the solids)",)
    return out


def _xacro(reader: _Reader, element: Element) -> None:
    """Refuse the first element of unexpanded xacro (a macro language over URDF, not URDF)."""
    stack = [element]
    while stack:
        at = stack.pop(0)
        if at.tag.startswith("xacro:"):
            reader.problem(at.place, f"expected URDF, got the xacro element <{at.tag}>: expand the file first "
                                     "(xacro ROBOT.urdf.xacro > ROBOT.urdf)")
            return
        stack.extend(at.children)


def _robot(root: Element, file: str, scale: float) -> Robot:
    reader = _Reader(file, scale)
    if root.tag != "robot":
        raise LoadError([Problem(root.place, f"expected the root element to be <robot>, got <{root.tag}>")])
    _xacro(reader, root)
    name = reader.attribute(root, "name")
    links = [link for link in (_link(reader, e) for e in root.all("link")) if link is not None]
    joints = [joint for joint in (_joint(reader, e) for e in root.all("joint")) if joint is not None]
    known = _unique(reader, links, "link")
    _unique(reader, joints, "joint")
    root_link = None
    if not reader.problems:
        root_link = _tree(reader, root, {n: link for n, link in known.items() if isinstance(link, Link)}, joints)
    if reader.problems or name is None or root_link is None:
        raise LoadError(sorted(reader.problems, key=_order))
    ignored = _ignored(root) + tuple(note for joint in joints for note in joint.ignored)
    return Robot(name, file, tuple(links), tuple(joints), root_link, ignored)


def _order(problem: Problem) -> tuple[int, int]:
    place = problem.mark
    return (place.line, place.column) if isinstance(place, Place) else (0, 0)


def read_robot(path: str | os.PathLike[str], scale: float = 1000.0) -> Robot:
    """The robot of the URDF file ``path``, its lengths checked as they will be once times ``scale``.

    Raises :class:`kr.errors.LoadError` with every problem found (see the module's
    docstring), :class:`OSError` when the file cannot be read.
    """
    return _robot(read_xml(path), str(path), scale)


def parse_robot(data: bytes, file: str = "<string>", scale: float = 1000.0) -> Robot:
    """The robot of the URDF document ``data`` (see :func:`read_robot`)."""
    return _robot(parse_xml(data, file), file, scale)
