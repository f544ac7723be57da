"""A knowledge base in other tools' formats: its semantic network, or its assembly as a robot.

- :func:`network_graph` -- the semantic network as a plain networkx graph: each frame a
  node (``kind``: its first ako, ``generic``), each frame-valued slot value an edge
  (``slot``).
- :func:`graphml_text`, :func:`dot_text`, :func:`json_text` -- the network as GraphML
  (networkx reads it back), Graphviz DOT, and the frame system's own exact JSON.
- :func:`kinematic_tree` -- the assembly as a tree of :class:`Link` joined by
  :class:`Joint`, with the contacts a tree cannot hold (:class:`Loop`).
- :func:`urdf_text` -- that tree as a URDF robot description.
- :func:`export_text` -- any of them by format name (:data:`FORMATS`).

How the tree is made (URDF describes a tree of rigid links rooted at one link): a
spanning tree of the contact graph (primitive bodies), grown from the stationary
bodies, each fixed to the root ``world``: the contact whose joint leaves the fewest
freedoms is added first, ties breadth-first, then in file order; a connected set of
bodies with no stationary body hangs from ``world`` by a ``floating`` joint at its first
body in file order. Each joint is typed from what the relations between that child and
its parent alone leave the child (their constraints simplified with the knowledge
base's rule set; the exact intersection where the set has no answer):
TPR -> planar, TL -> prismatic, RL -> continuous, TLR -> prismatic then continuous
through an intermediate link ``CHILD_slide`` (URDF has no cylindrical joint), HEL -> the
same pair with the prismatic joint mimicking the continuous one (pitch / 2 pi per
radian), attached, rigid or FIX -> fixed. Contacts off the tree are listed as loops.

Joint frames: oriented as the child body, at the point of the axis nearest the child's
centroid (or at the centroid when the axis position does not matter); a link's frame is
its joint's frame, and its geometry is offset from it to the body's centroid.
"""

from __future__ import annotations

import heapq
import io
import math
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import networkx as nx
import numpy as np

from frames import AKO, Network, to_json
from kr.dof.constraints import AXIS_CODES, Constraint
from kr.dof.simplify import simplify
from kr.dof.twists import exact_simplify
from kr.errors import ExportError
from kr.geometry.features import PlacedFeature, place
from kr.geometry.formatting import exact_text
from kr.geometry.relation_check import depth_range, face_separation, insertion_depth
from kr.geometry.transforms import invert_transform, rpy_from_matrix, transform_from
from kr.kb.domain import rules_of, tolerance_of, world_constraints
from kr.kb.knowledge_base import KnowledgeBase

__all__ = [
    "FORMATS",
    "ExportError",
    "Link",
    "Joint",
    "Loop",
    "KinematicTree",
    "network_graph",
    "graphml_text",
    "dot_text",
    "json_text",
    "kinematic_tree",
    "urdf_text",
    "export_text",
    "WORLD",
]

#: The name of the URDF root link.
WORLD = "world"

#: How each simplified code becomes URDF joints (a pair: prismatic to ``_slide``, then continuous).
JOINT_TYPES = {"FIX": ("fixed",), "TPR": ("planar",), "TL": ("prismatic",), "RL": ("continuous",),
               "TLR": ("prismatic", "continuous"), "HEL": ("prismatic", "continuous")}

#: Bisection steps when finding how far a face can slide before it leaves the other.
_BISECTIONS = 60



# ---------------------------------------------------------------------- the semantic network


def network_graph(net: Network, name: str = "kr") -> nx.MultiDiGraph:
    """The semantic network as a graph with plain attributes, ready for any writer.

    Nodes: every frame, with ``kind`` (its first ako, ``""`` for a root) and ``generic``.
    Edges: ``(frame, value, key=slot)`` for every frame-valued slot value (``ako`` and
    ``instance`` included), with ``slot``.
    """
    graph = nx.MultiDiGraph(name=name)
    for frame in net:
        ako = net.get(frame, AKO)
        graph.add_node(frame, kind=str(ako[0]) if ako else "", generic=bool(net.is_generic(frame)))
    for frame, value, slot in net.graph.edges(keys=True):
        graph.add_edge(frame, value, key=slot, slot=slot)
    return graph


def graphml_text(net: Network, name: str = "kr") -> str:
    """The network as GraphML (``networkx.read_graphml`` gives back its nodes and edges)."""
    buffer = io.BytesIO()
    nx.write_graphml(network_graph(net, name), buffer, encoding="utf-8")
    return buffer.getvalue().decode("utf-8")


def _dot_id(text: str) -> str:
    """A DOT identifier: always quoted, so names with '.', ':' and '-' stay one ID."""
    escaped = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    return f'"{escaped}"'


def dot_text(net: Network, name: str = "kr") -> str:
    """The network as a Graphviz digraph: nodes with ``kind`` and ``generic``, edges labelled by slot."""
    graph = network_graph(net, name)
    lines = [f"digraph {_dot_id(name)} {{", "  node [shape=box];"]
    for node, data in graph.nodes(data=True):
        style = ", style=dashed" if data["generic"] else ""
        lines.append(f"  {_dot_id(node)} [kind={_dot_id(data['kind'])}, "
                     f"generic={'true' if data['generic'] else 'false'}{style}];")
    for u, v, slot in graph.edges(keys=True):
        lines.append(f"  {_dot_id(u)} -> {_dot_id(v)} [label={_dot_id(slot)}];")
    lines.append("}")
    return "\n".join(lines) + "\n"


def json_text(net: Network) -> str:
    """The whole network as the frame system's exact JSON (``frames.from_json`` reads it back)."""
    return to_json(net) + "\n"


# ---------------------------------------------------------------------- the kinematic tree


@dataclass(frozen=True)
class Link:
    """A URDF link: ``link2world`` its frame at zero joint positions; ``body`` the body it
    carries (None for an intermediate ``_slide`` link or ``world``) at ``body2link``."""

    name: str
    body: str | None
    link2world: np.ndarray
    body2link: np.ndarray | None = None


@dataclass(frozen=True)
class Joint:
    """A URDF joint: ``origin`` is child link frame to parent link frame; ``axis`` in the joint frame.

    ``constraint`` is what the relations between the two bodies leave the child (None
    for joints to ``world``); ``limits`` the travel of a prismatic joint, infinite where nothing
    bounds it (None for other joints);
    ``mimic`` the joint it follows and the multiplier (a thread).
    """

    name: str
    type: str
    parent: str
    child: str
    origin: np.ndarray
    axis: np.ndarray | None = None
    constraint: Constraint | None = None
    relations: tuple[str, ...] = ()
    limits: tuple[float, float] | None = None
    mimic: tuple[str, float] | None = None


@dataclass(frozen=True)
class Loop:
    """A contact off the spanning tree: a URDF tree cannot hold it."""

    relation: str
    bodies: tuple[str, str]


@dataclass(frozen=True)
class KinematicTree:
    """Links (``world`` first), joints (each link but ``world`` the child of exactly one) and loops."""

    name: str
    links: tuple[Link, ...]
    joints: tuple[Joint, ...]
    loops: tuple[Loop, ...]
    notes: tuple[str, ...] = ()


class _Names:
    """Unique names: URDF needs unique link names and unique joint names; one set serves both,
    so that no joint shares a link's name either (some tools key both in one table)."""

    def __init__(self) -> None:
        self.used: set[str] = set()

    def take(self, wanted: str) -> str:
        name, n = wanted, 2
        while name in self.used:
            name, n = f"{wanted}_{n}", n + 1
        self.used.add(name)
        return name


def _joint_dof(c: Constraint) -> int:
    """How many freedoms the joint for ``c`` leaves (what the tree growth minimises)."""
    return 6 if c.dof is None or c.code not in JOINT_TYPES else c.dof


def _pair(kb: KnowledgeBase, graph: nx.MultiGraph, child: str, parent: str) -> tuple[Constraint, tuple[str, ...]]:
    """What the relations between ``child`` and ``parent`` alone leave the child, and those relations."""
    edges = graph.get_edge_data(child, parent).values()
    relations = tuple(dict.fromkeys(e["relation"] for e in edges))
    if any(e["kind"] in ("attached", "rigid") for e in edges):
        return Constraint("FIX"), relations
    return _pair_constraint(kb, child, relations), relations


def _spanning_tree(kb: KnowledgeBase, graph: nx.MultiGraph) -> tuple[dict[str, tuple], set[str]]:
    """Each primitive's (parent or None, constraint, relations) in the tree, and the stationary primitives.

    Grown from the stationary bodies: of the contacts leading out of the tree, the one
    whose joint leaves the fewest freedoms is taken first, ties going breadth-first
    (nearest the roots), then in file order; so a body hangs from the neighbour that
    constrains it most (a bolt's nut by its thread, not by its face on the plate).
    """
    order = {n: i for i, n in enumerate(graph.nodes)}
    stationary = set(kb.primitives_of(kb.stationary()))
    tree: dict[str, tuple] = {}
    heap: list[tuple] = []

    def reach_from(body: str, depth: int) -> None:
        for other in set(graph.neighbors(body)):
            if other not in tree:
                c, relations = _pair(kb, graph, other, body)
                heapq.heappush(heap, (_joint_dof(c), depth + 1, order[other], order[body], other, body, c, relations))

    def grow(roots: list[str]) -> None:
        for root in roots:
            tree[root] = (None, None, ())
        for root in roots:
            reach_from(root, 0)
        while heap:
            _, depth, _, _, child, parent, c, relations = heapq.heappop(heap)
            if child not in tree:
                tree[child] = (parent, c, relations)
                reach_from(child, depth)

    grow([n for n in graph.nodes if n in stationary])
    for body in graph.nodes:
        if body not in tree:
            grow([body])
    return tree, stationary


def _pair_constraint(kb: KnowledgeBase, child: str, relations: tuple[str, ...]) -> Constraint:
    """What the relations between ``child`` and its parent alone leave the child, in world coordinates."""
    net = kb.net
    tol = tolerance_of(net)
    wanted = set(relations)
    constraints = [c for c in world_constraints(net, frozenset({child})) if c.source in wanted]
    result = simplify(constraints, rules_of(net), tol=tol).result
    if result.code in ("UNRESOLVED", "OTHER"):
        # a rule set with no rule for this pair: the exact intersection still answers
        result = exact_simplify(constraints, tol)
    return result


def _interval(inside: Callable[[float], bool], reach: float) -> tuple[float, float]:
    """The interval of ``s`` around 0 where ``inside(s)`` holds (it is convex), by bisection; +-inf if unbounded."""

    def edge(sign: float) -> float:
        if inside(sign * reach):
            return sign * math.inf
        lo, hi = 0.0, reach
        for _ in range(_BISECTIONS):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if inside(sign * mid) else (lo, mid)
        return sign * lo

    return edge(-1.0), edge(1.0)


def _slid(kb: KnowledgeBase, ref: str, child: str, shift: np.ndarray) -> PlacedFeature:
    feature = kb.model.feature(ref)
    pose = kb.pose(feature.object)
    if feature.object == child:
        pose = transform_from(np.eye(3), shift) @ pose
    return place(feature, pose)


def _travel(kb: KnowledgeBase, child: str, relations: tuple[str, ...], axis: np.ndarray) -> tuple[float, float]:
    """How far ``child`` may slide along ``axis`` (world) before a relation with its parent stops holding.

    A fit or thread holds while the insertion depth stays within
    :func:`kr.geometry.relation_check.depth_range`; an against while the faces overlap by
    more than the linear tolerance (as the relation check asks).
    """
    net, tol = kb.net, kb.model.tolerance
    lower, upper = -math.inf, math.inf
    for rel in relations:
        first, second = net.get1(rel, "first"), net.get1(rel, "second")
        if net.isa(rel, "against"):
            a, b = kb.placed(first), kb.placed(second)
            reach = 4.0 * (float(np.linalg.norm(a.origin - b.origin)) + _size(a) + _size(b)) + 1.0

            def inside(s: float, first: str = first, second: str = second) -> bool:
                shift = s * axis
                return face_separation(_slid(kb, first, child, shift), _slid(kb, second, child, shift)) <= -tol.linear

            lo, hi = _interval(inside, reach)
        else:
            shaft, hole = kb.placed(first), kb.placed(second)
            least, deepest = depth_range(shaft.feature, hole.feature)
            depth = insertion_depth(shaft, hole)
            rate = float(np.dot(axis, hole.axis)) * (-1.0 if shaft.feature.object == child else 1.0)
            if abs(rate) <= tol.angular:
                continue
            ends = sorted(((least - depth) / rate, (deepest - depth) / rate))
            lo, hi = ends[0], ends[1]
        lower, upper = max(lower, lo), min(upper, hi)
    return lower, upper


def _size(face: PlacedFeature) -> float:
    f = face.feature
    if f.extent is not None:
        return float(np.hypot(*f.extent))
    return float(f.radius) if f.radius is not None else 0.0


def kinematic_tree(kb: KnowledgeBase) -> KinematicTree:
    """The assembly as a tree of links and joints rooted at ``world`` (see the module docstring)."""
    graph = kb.contact_graph()
    tree, stationary = _spanning_tree(kb, graph)
    parents = {body: entry[0] for body, entry in tree.items()}
    names = _Names()
    names.take(WORLD)
    link_of = {body: names.take(body) for body in graph.nodes}  # an object called "world" becomes "world_2"
    links: dict[str, Link] = {WORLD: Link(WORLD, None, np.eye(4))}
    joints: list[Joint] = []
    notes: list[str] = []
    for body in tree:  # parents before children
        body2world = kb.pose(body)
        parent = parents[body]
        parent_link = links[WORLD if parent is None else link_of[parent]]
        if parent is None:
            kind = "fixed" if body in stationary else "floating"
            joints.append(Joint(names.take(f"{WORLD}_to_{body}"), kind, WORLD, link_of[body],
                                invert_transform(parent_link.link2world) @ body2world))
            links[link_of[body]] = Link(link_of[body], body, body2world, np.eye(4))
            continue
        _, constraint, relations = tree[body]
        types = JOINT_TYPES.get(constraint.code)
        if types is None:
            types = ("floating",)
            notes.append(f"{body} on {parent}: {constraint} has no URDF joint; written as floating")
        R = body2world[:3, :3]
        centre = body2world[:3, 3]
        origin = centre
        axis = None
        if constraint.cv is not None:
            axis = np.asarray(constraint.cv, dtype=np.float64)
            if constraint.code in AXIS_CODES:
                p = np.asarray(constraint.point, dtype=np.float64)
                origin = p + float(np.dot(centre - p, axis)) * axis
        joint2world = transform_from(R, origin)
        local_axis = None if axis is None else R.T @ axis
        joint2parent = invert_transform(parent_link.link2world) @ joint2world
        body2link = invert_transform(joint2world) @ body2world
        limits = _travel(kb, body, relations, axis) if types[0] == "prismatic" and axis is not None else None
        if limits is not None and not all(map(math.isfinite, limits)):
            unbounded = _num(URDF_UNBOUNDED)
            notes.append(f"{body} on {parent}: its travel is unbounded one way or both; written as +-{unbounded}")
        if len(types) == 1:
            joints.append(Joint(names.take(f"{parent}_to_{body}"), types[0], parent_link.name, link_of[body],
                                joint2parent, local_axis, constraint, relations, limits))
        else:
            slide = names.take(f"{body}_slide")
            links[slide] = Link(slide, None, joint2world)
            turn_name = names.take(f"{body}_turn")
            mimic = None
            if constraint.code == "HEL":
                mimic = (turn_name, float(constraint.pitch) / (2.0 * math.pi))
            joints.append(Joint(names.take(f"{parent}_to_{slide}"), "prismatic", parent_link.name, slide,
                                joint2parent, local_axis, constraint, relations, limits, mimic))
            joints.append(Joint(turn_name, "continuous", slide, link_of[body], np.eye(4), local_axis,
                                constraint, relations))
        links[link_of[body]] = Link(link_of[body], body, joint2world, body2link)
    loops = _loops(graph, parents, stationary)
    return KinematicTree(kb.model.name, tuple(links.values()), tuple(joints), loops, tuple(notes))


def _loops(graph: nx.MultiGraph, parents: dict[str, str | None], stationary: set[str]) -> tuple[Loop, ...]:
    """Contacts between bodies that are not parent and child (world already holds those of two stationary bodies)."""
    seen: dict[str, Loop] = {}
    for a, b, data in graph.edges(data=True):
        if parents.get(a) == b or parents.get(b) == a or (a in stationary and b in stationary):
            continue
        seen.setdefault(data["relation"], Loop(data["relation"], (a, b)))
    return tuple(seen.values())


# ---------------------------------------------------------------------- URDF


#: The travel limit a URDF is given for a slide without an end (URDF has no infinity).
URDF_UNBOUNDED = 1.0e9


def _num(x: float) -> str:
    """A number as URDF text: exact (it must read back as the same pose), rounding noise about zero 0."""
    return exact_text(x)


def _nums(values: np.ndarray) -> str:
    return " ".join(_num(v) for v in values)


def _comment(text: str) -> ET.Element[Any]:
    """An XML comment; '--' may not appear in one, and names may hold it."""
    while "--" in text:
        text = text.replace("--", "- -")
    return ET.Comment(f" {text} ")


def _origin(parent: ET.Element, m: np.ndarray, scale: float) -> None:
    ET.SubElement(parent, "origin", xyz=_nums(m[:3, 3] * scale), rpy=_nums(rpy_from_matrix(m[:3, :3])))


def _geometry(parent: ET.Element, kb: KnowledgeBase, body: str, scale: float) -> None:
    obj = kb.model.objects[body]
    geometry = ET.SubElement(parent, "geometry")
    if obj.shape == "block" and obj.size is not None:
        ET.SubElement(geometry, "box", size=_nums(np.asarray(obj.size, dtype=np.float64) * scale))
    elif obj.shape == "cylinder" and obj.radius is not None and obj.length is not None:
        ET.SubElement(geometry, "cylinder", radius=_num(obj.radius * scale), length=_num(obj.length * scale))
    else:  # the loader gives every solid its dimensions
        raise ExportError(f"object {body}: expected a block with a size or a cylinder with radius and length")


def _limit_text(x: float, scale: float) -> str:
    return _num(x * scale) if math.isfinite(x) else _num(math.copysign(URDF_UNBOUNDED, x))


def urdf_text(kb: KnowledgeBase, scale: float = 1.0) -> str:
    """The assembly as a URDF robot (lengths times ``scale``, e.g. 0.001 from mm to URDF's metres).

    Raises :class:`ExportError` for a scale that is not a positive number.
    """
    if not (isinstance(scale, (int, float)) and math.isfinite(scale) and scale > 0):
        raise ExportError(f"expected a positive scale, got {scale!r}")
    tree = kinematic_tree(kb)
    robot = ET.Element("robot", name=tree.name)
    robot.append(_comment(
        f"{tree.name}: exported by kr from {kb.model.file}; lengths x {_num(scale)}. Each joint is what the "
        "relations between its two bodies alone allow; prismatic limits are the range over which those "
        "relations hold; effort and velocity are unknown to the knowledge base (0)."))
    for link in tree.links:
        element = ET.SubElement(robot, "link", name=link.name)
        if link.body is not None and link.body2link is not None:
            for tag in ("visual", "collision"):
                part = ET.SubElement(element, tag)
                _origin(part, link.body2link, scale)
                _geometry(part, kb, link.body, scale)
    for joint in tree.joints:
        if joint.relations:
            robot.append(_comment(f"{joint.name}: {joint.constraint} from {', '.join(joint.relations)}"))
        element = ET.SubElement(robot, "joint", name=joint.name, type=joint.type)
        _origin(element, joint.origin, scale)
        ET.SubElement(element, "parent", link=joint.parent)
        ET.SubElement(element, "child", link=joint.child)
        if joint.axis is not None and joint.type in ("planar", "prismatic", "continuous"):
            ET.SubElement(element, "axis", xyz=_nums(joint.axis))
        if joint.type == "prismatic":
            lower, upper = joint.limits if joint.limits is not None else (-math.inf, math.inf)
            ET.SubElement(element, "limit", lower=_limit_text(lower, scale), upper=_limit_text(upper, scale),
                          effort="0", velocity="0")
        if joint.mimic is not None:
            ET.SubElement(element, "mimic", joint=joint.mimic[0], multiplier=_num(joint.mimic[1] * scale), offset="0")
    if tree.loops:
        listed = "; ".join(f"{loop.relation} ({loop.bodies[0]} - {loop.bodies[1]})" for loop in tree.loops)
        robot.append(_comment(f"contacts closing loops, not representable in a URDF tree: {listed}"))
    for note in tree.notes:
        robot.append(_comment(f"approximated: {note}"))
    ET.indent(robot)
    return '<?xml version="1.0" encoding="utf-8"?>\n' + ET.tostring(robot, encoding="unicode") + "\n"


# ---------------------------------------------------------------------- by name

#: The formats :func:`export_text` writes.
FORMATS = ("graphml", "dot", "json", "urdf")


def export_text(kb: KnowledgeBase, fmt: str, scale: float = 1.0) -> str:
    """The knowledge base in format ``fmt`` (one of :data:`FORMATS`); ``scale`` applies to URDF only."""
    if fmt == "graphml":
        return graphml_text(kb.net, kb.model.name)
    if fmt == "dot":
        return dot_text(kb.net, kb.model.name)
    if fmt == "json":
        return json_text(kb.net)
    if fmt == "urdf":
        return urdf_text(kb, scale)
    raise ExportError(f"expected a format among {', '.join(FORMATS)}, got {fmt!r}")
