"""A knowledge base in other tools' formats: its semantic network, its contact graph, or its assembly as a robot.

- :func:`network_graph` -- the semantic network as a plain networkx graph: each frame a
  node (``kind``: its first ako, ``generic``), each frame-valued slot value an edge
  (``slot``).
- :func:`graphml_text`, :func:`dot_text`, :func:`json_text` -- the network as GraphML
  (networkx reads it back), Graphviz DOT, and the frame system's own exact JSON.
- :func:`contact_network` -- the contact graph alone: bodies with their solid, pose and
  what ``kr dof`` says of each, relations with their kind and features;
  :func:`contact_graphml_text`, :func:`contact_dot_text`, :func:`contact_json_text` write it.
- :func:`kinematic_tree` -- the assembly as a tree of :class:`Link` joined by
  :class:`Joint`, with the contacts a tree cannot hold (:class:`Loop`) and what URDF
  can only approximate.
- :func:`joint_limits` -- how far a joint's bodies may go: the one place a range of
  motion plugs in.
- :func:`urdf_text` -- that tree as a URDF robot description, with masses and inertias.
- :func:`export_text` -- any of them by format name (:data:`FORMATS`, :data:`GRAPHS`).

How the tree is made (URDF describes a tree of rigid links rooted at one link): a
spanning tree of the contact graph (primitive bodies), grown from the stationary
bodies, each fixed to the root ``world``: the contact whose pair leaves the fewest
freedoms is added first, ties breadth-first, then in file order; a connected set of
bodies with no stationary body hangs from ``world`` at its first body in file order.

How each joint is typed: by what ``kr dof`` says of the child's subtree (the child and
every body hanging below it, moving together) with the rest of the tree held, which is
what the joint moves in URDF: FIX or STATIONARY -> fixed (so is a child attached to its
parent, or one rigid assembly with it), RL -> revolute where :func:`joint_limits` bounds
the turn, else continuous, TL -> prismatic, TLR -> prismatic then continuous through an
intermediate link ``CHILD_slide`` (URDF has no cylindrical joint), HEL -> the same pair
with the prismatic joint mimicking the continuous one (pitch / 2 pi per radian), TPR ->
planar, FREE -> floating. A code no URDF joint says (OTHER) is written floating. Where the
rule set leaves the subtree UNRESOLVED, the exact reference's answer is used (``kr dof
--rules exact``), and said. Contacts off the tree are listed as loops; TPR, TLR, HEL and
OTHER as approximations (:attr:`KinematicTree.caveats`, what ``--strict`` refuses).

Joint frames: oriented as the child body, at the point of the axis nearest the child's
centroid (or at the centroid when the axis position does not matter); a link's frame is
its joint's frame, and its geometry is offset from it to the body's centroid. A child
joined to its parent by a ``joint`` relation has that joint's origin, its limits (a
turn's in radians, a slide's scaled to metres) and is written at the joint's value 0:
each body below a joint whose value is not 0 is written where it is at value 0, so the
URDF's zero position is the file's joints at 0 (a slide's limits from other relations are
measured where the bodies are). URDF has no spherical joint: a spherical one is written
floating, and said so. A link's
mass and inertia come from its solid at a density (blocks, cylinders and spheres in closed
form, holes not subtracted).
"""

from __future__ import annotations

import heapq
import io
import json
import math
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterable
from dataclasses import dataclass, replace
from typing import Any, Literal

import networkx as nx
import numpy as np

from frames import AKO, Network, to_json
from kr.dof.constraints import AXIS_CODES, Constraint
from kr.dof.simplify import EXACT, simplify
from kr.dof.twists import exact_simplify
from kr.errors import ExportError
from kr.geometry.features import PlacedFeature, place
from kr.geometry.formatting import exact_text, number_text, plain_number, rounded
from kr.geometry.gears import COUPLINGS, MeshError
from kr.geometry.relation_check import depth_range, face_separation, insertion_depth
from kr.geometry.tolerance import ROUNDING, Tolerance
from kr.geometry.transforms import invert_transform, rpy_from_matrix, transform_from
from kr.kb.domain import (
    coupling_kind,
    is_joint,
    relation_mesh,
    rules_of,
    simplify_constraints,
    tolerance_of,
    world_constraints,
)
from kr.kb.joints import JOINT_CODES, joint_motion, joint_of
from kr.kb.knowledge_base import KnowledgeBase

__all__ = [
    "FORMATS",
    "GRAPHS",
    "DEFAULT_DENSITY",
    "ExportError",
    "Link",
    "Joint",
    "Loop",
    "KinematicTree",
    "network_graph",
    "graphml_text",
    "dot_text",
    "json_text",
    "contact_network",
    "contact_graphml_text",
    "contact_dot_text",
    "contact_json_text",
    "kinematic_tree",
    "joint_limits",
    "urdf_text",
    "export_text",
    "WORLD",
]

#: The name of the URDF root link.
WORLD = "world"

#: How each code ``kr dof`` answers becomes URDF joints (a pair: prismatic to ``_slide``, then
#: continuous); RL's continuous joint becomes revolute where :func:`joint_limits` bounds the turn.
JOINT_TYPES = {"FIX": ("fixed",), "STATIONARY": ("fixed",), "FREE": ("floating",), "TPR": ("planar",),
               "TL": ("prismatic",), "RL": ("continuous",), "TLR": ("prismatic", "continuous"),
               "HEL": ("prismatic", "continuous")}

#: How each code URDF can only approximate is written (``--strict`` refuses them).
APPROXIMATED = {
    "TPR": "as a planar joint (readers differ on whether URDF's planar joint also turns about its axis, as TPR does)",
    "TLR": "as a prismatic joint then a continuous one through the massless link {slide} (URDF has no "
           "cylindrical joint)",
    "HEL": "as a continuous joint with a prismatic one mimicking it, through the massless link {slide} (URDF has "
           "no screw joint; a reader that ignores mimic lets it slide freely)",
}

#: Bisection steps when finding how far a face can slide before it leaves the other.
_BISECTIONS = 60

#: The density a URDF's masses are estimated with by default: water's, in kg per cubic metre.
DEFAULT_DENSITY = 1000.0

#: A subtree named in full in messages up to this many bodies; past it by its root and a count.
_NAMED_BODIES = 4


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


# ---------------------------------------------------------------------- the contact graph


def contact_network(kb: KnowledgeBase) -> nx.MultiGraph:
    """The contact graph alone, with plain attributes: the bodies, where they are, what each can do.

    Nodes: the primitive bodies in file order, with ``solid`` (block, cylinder),
    ``stationary``, ``part_of`` (the innermost assembly, None for none), ``xyz`` and ``rpy``
    (the pose, rpy in degrees as in the file) and ``dof``: the :class:`Constraint` that
    ``kr dof FILE BODY`` answers. Edges: one for each relation and pair of primitives it
    joins, with ``relation`` (its frame), ``kind`` (against, fit, thread, attached; rigid for
    the parts of a rigid assembly, chained, the assembly as ``relation``), ``first`` and
    ``second`` (the features or objects the relation names; None for rigid).
    """
    net, graph = kb.net, kb.contact_graph()
    out = nx.MultiGraph(name=kb.model.name)
    for body in graph.nodes:
        pose = kb.pose(body)
        part_of = net.get(body, "part_of")
        out.add_node(body, solid=kb.model.objects[body].shape, stationary=kb.is_stationary(body),
                     part_of=str(part_of[0]) if part_of else None, xyz=tuple(float(v) for v in pose[:3, 3]),
                     rpy=tuple(float(v) for v in np.degrees(rpy_from_matrix(pose[:3, :3]))),
                     dof=kb.dof(body, trace=False).result)
    for a, b, data in graph.edges(data=True):
        rel, kind = data["relation"], data["kind"]
        first, second = (None, None) if kind == "rigid" else (net.get1(rel, "first"), net.get1(rel, "second"))
        out.add_edge(a, b, relation=rel, kind=kind, first=first, second=second)
    return out


def _vector(values: Iterable[float]) -> str:
    return " ".join(number_text(v) for v in values)


def _flat(attributes: dict[str, Any]) -> dict[str, Any]:
    """Attributes as GraphML and DOT hold them: vectors as ``"x y z"`` text, the DOF as ``dof``
    (its code), ``dof_cv``, ``dof_point``, ``dof_pitch``; a missing value left out."""
    out: dict[str, Any] = {}
    for key, value in attributes.items():
        if isinstance(value, Constraint):
            out[key] = value.code
            for part in ("cv", "point"):
                if getattr(value, part) is not None:
                    out[f"{key}_{part}"] = _vector(getattr(value, part))
            if value.pitch is not None:
                out[f"{key}_pitch"] = plain_number(rounded(value.pitch))
        elif isinstance(value, tuple):
            out[key] = _vector(value)
        elif value is not None:
            out[key] = value
    return out


def contact_graphml_text(kb: KnowledgeBase) -> str:
    """The contact graph as GraphML (``networkx.read_graphml`` reads it back), attributes flat."""
    graph = contact_network(kb)
    flat = nx.MultiGraph(name=graph.graph["name"])
    flat.add_nodes_from((n, _flat(d)) for n, d in graph.nodes(data=True))
    flat.add_edges_from((u, v, _flat(d)) for u, v, d in graph.edges(data=True))
    buffer = io.BytesIO()
    nx.write_graphml(flat, buffer, encoding="utf-8")
    return buffer.getvalue().decode("utf-8")


def _dot_attributes(attributes: dict[str, Any]) -> str:
    return ", ".join(f"{k}={_dot_id(str(v).lower() if isinstance(v, bool) else str(v))}" for k, v in attributes.items())


def contact_dot_text(kb: KnowledgeBase) -> str:
    """The contact graph as an undirected Graphviz graph: each body labelled with its name and DOF code,
    stationary ones filled; each relation an edge labelled with its kind; every attribute as in GraphML."""
    graph = contact_network(kb)
    lines = [f"graph {_dot_id(graph.graph['name'])} {{", "  node [shape=box];"]
    for node, data in graph.nodes(data=True):
        style = {"style": "filled", "fillcolor": "lightgray"} if data["stationary"] else {}
        attributes = {"label": f"{node}\n{data['dof'].code}", **style, **_flat(data)}
        lines.append(f"  {_dot_id(node)} [{_dot_attributes(attributes)}];")
    for u, v, data in graph.edges(data=True):
        lines.append(f"  {_dot_id(u)} -- {_dot_id(v)} [{_dot_attributes({'label': data['kind'], **_flat(data)})}];")
    lines.append("}")
    return "\n".join(lines) + "\n"


def _plain(value: Any) -> Any:
    """Floats without rounding noise (whole ones as ints), tuples as lists: what JSON writes."""
    if isinstance(value, float):
        return plain_number(rounded(value))
    if isinstance(value, (tuple, list)):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


def contact_json_text(kb: KnowledgeBase) -> str:
    """The contact graph as one JSON document: ``assembly``, ``graph`` (``"contact"``), ``nodes``
    (``id``, ``solid``, ``stationary``, ``part_of``, ``pose`` {``xyz``, ``rpy``}, ``dof`` as
    ``kr dof --json`` gives the code, ``cv``, ``point`` and ``pitch``) and ``edges`` (``relation``,
    ``kind``, ``bodies``, ``first``, ``second``)."""
    graph = contact_network(kb)
    nodes = [{"id": n, "solid": d["solid"], "stationary": d["stationary"], "part_of": d["part_of"],
              "pose": {"xyz": d["xyz"], "rpy": d["rpy"]}, "dof": d["dof"].to_json()}
             for n, d in graph.nodes(data=True)]
    edges = [{"relation": d["relation"], "kind": d["kind"], "bodies": [u, v], "first": d["first"],
              "second": d["second"]} for u, v, d in graph.edges(data=True)]
    document = {"assembly": graph.graph["name"], "graph": "contact", "nodes": nodes, "edges": edges}
    return json.dumps(_plain(document), indent=2, ensure_ascii=False) + "\n"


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

    ``bodies`` are what the joint moves (the child's subtree, the child first);
    ``constraint`` is what ``kr dof`` says of them moving together with the rest held
    (STATIONARY for a stationary body fixed to ``world``), ``relations`` the relations
    that answer comes from; ``limits`` the travel of a prismatic joint (lengths) or the
    turn of a revolute one (radians), infinite where nothing bounds it (None for other
    joints); ``mimic`` the joint it follows and the multiplier (a thread).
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
    bodies: tuple[str, ...] = ()


@dataclass(frozen=True)
class Loop:
    """A contact off the spanning tree: a URDF tree cannot hold it."""

    relation: str
    bodies: tuple[str, str]


@dataclass(frozen=True)
class KinematicTree:
    """Links (``world`` first), joints (each link but ``world`` the child of exactly one), loops,
    what the joints only approximate (``approximations``) and other remarks (``notes``)."""

    name: str
    links: tuple[Link, ...]
    joints: tuple[Joint, ...]
    loops: tuple[Loop, ...]
    approximations: tuple[str, ...] = ()
    notes: tuple[str, ...] = ()

    @property
    def caveats(self) -> tuple[str, ...]:
        """What the URDF cannot say as ``kr dof`` does, one line each: every loop, then every approximation."""
        loops = tuple(f"loop: {loop.relation} ({loop.bodies[0]} - {loop.bodies[1]}) is a contact off the tree"
                      for loop in self.loops)
        return loops + tuple(f"approximated: {text}" for text in self.approximations)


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
    """Each primitive's (parent or None, pair constraint, relations) in the tree, and the stationary primitives.

    Grown from the stationary bodies: of the contacts leading out of the tree, the one
    whose pair leaves the fewest freedoms is taken first, ties going breadth-first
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


class _Subtrees:
    """Each body's subtree (itself and every body hanging below it) and what ``kr dof`` says of it
    moving together, the rest held, without asking ``kr dof`` once per subtree: a chain of n bodies
    has subtrees of n, n - 1, ... bodies, and walking each would cost n^2.

    The subtrees are slices of one preorder of the tree. Each constraint of a body is one
    from outside for the subtrees of the body and of its ancestors up to the first that
    holds its partner too, so it is handed to those alone; each subtree's constraints are
    then put in the order ``kr dof`` lists them (by body name, then the body's own order)
    and simplified as ``kr dof`` simplifies them.

    ``kr dof`` of a set also moves what is attached to it (or one rigid assembly with it);
    no subtree here has such a body outside it unless its own root is attached to its
    parent, which is fixed without asking: the tree takes a pair that leaves no freedom
    (an attachment) before any that leaves some, so a group enters the tree whole, each
    member hanging from another by its attachment.
    """

    def __init__(self, kb: KnowledgeBase, parents: dict[str, str | None]) -> None:
        self.kb, self.parents = kb, parents
        children: dict[str, list[str]] = {body: [] for body in parents}
        roots: list[str] = []
        for body, parent in parents.items():
            (roots if parent is None else children[parent]).append(body)
        self.order: list[str] = []
        stack = roots[::-1]
        while stack:
            body = stack.pop()
            self.order.append(body)
            stack.extend(children[body][::-1])
        self.start = {body: i for i, body in enumerate(self.order)}
        self.size = dict.fromkeys(parents, 1)
        for body in reversed(self.order):
            parent = parents[body]
            if parent is not None:
                self.size[parent] += self.size[body]
        self.outside: dict[str, list[tuple[str, int, Constraint]]] = {body: [] for body in parents}
        net = kb.net
        for body in parents:
            names = net.get(body, "constraints")
            constraints = world_constraints(net, frozenset({body}))
            held = len(constraints) - len(names)  # a STATIONARY of an assembly holding the body comes first
            for i, c in enumerate(constraints):
                if c.source is not None and c.source in net and coupling_kind(net, c.source) is not None:
                    continue  # a gear's or belt's: a mimic between the joints, not a hold on the subtree
                partners = () if i < held else net.get(names[i - held], "partner")  # none for STATIONARY
                partner = str(partners[0]) if partners else None
                for v in self._up(body, partner):
                    self.outside[v].append((body, i, c))

    def _holds(self, v: str, body: str) -> bool:
        return self.start[v] <= self.start[body] < self.start[v] + self.size[v]

    def _up(self, body: str, partner: str | None) -> list[str]:
        """``body`` and its ancestors up to the first whose subtree holds ``partner`` (all of them for None)."""
        out = []
        at: str | None = body
        while at is not None and (partner is None or not self._holds(at, partner)):
            out.append(at)
            at = self.parents[at]
        return out

    def bodies(self, v: str) -> tuple[str, ...]:
        """``v`` and every body below it, in preorder."""
        return tuple(self.order[self.start[v]:self.start[v] + self.size[v]])

    def motion(self, v: str) -> tuple[Constraint, tuple[str, ...], str | None]:
        """What ``kr dof`` says of ``v``'s subtree moving together, the rest held; the relations it comes from;
        and a note where that answer is not the rule set's own.

        Where the rule set leaves the constraints UNRESOLVED, the exact reference answers
        (``kr dof --rules exact``).
        """
        constraints = [c for _, _, c in sorted(self.outside[v], key=lambda entry: (entry[0], entry[1]))]
        relations = tuple(dict.fromkeys(c.source for c in constraints
                                        if c.source is not None and c.source != "stationary"))
        net = self.kb.net
        result = simplify_constraints(net, constraints, trace=False).result
        if result.code != "UNRESOLVED":
            return result, relations, None
        exact = simplify_constraints(net, constraints, EXACT, trace=False).result
        return exact, relations, (f"{_label(self.bodies(v))}: the rule set {self.kb.rules!r} leaves it UNRESOLVED; "
                                  f"written as the exact reference's answer, {exact} (kr dof --rules exact)")


def _label(bodies: tuple[str, ...]) -> str:
    """The bodies a joint moves, for a message: ``PIN + LEAF2``, or ``B1 and the 7 bodies below it``."""
    if len(bodies) <= _NAMED_BODIES:
        return " + ".join(bodies)
    return f"{bodies[0]} and the {len(bodies) - 1} bodies below it"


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


def _slid(kb: KnowledgeBase, ref: str, moving: frozenset[str], shift: np.ndarray) -> PlacedFeature:
    feature = kb.model.feature(ref)
    pose = kb.pose(feature.object)
    if feature.object in moving:
        pose = transform_from(np.eye(3), shift) @ pose
    return place(feature, pose)


def _travel(kb: KnowledgeBase, moving: frozenset[str], relations: tuple[str, ...],
            axis: np.ndarray) -> tuple[float, float]:
    """How far the bodies ``moving`` may slide along ``axis`` (world) before a relation with the rest stops holding.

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
                return face_separation(_slid(kb, first, moving, shift), _slid(kb, second, moving, shift)) <= -tol.linear

            lo, hi = _interval(inside, reach)
        else:
            shaft, hole = kb.placed(first), kb.placed(second)
            least, deepest = depth_range(shaft.feature, hole.feature)
            depth = insertion_depth(shaft, hole)
            rate = float(np.dot(axis, hole.axis)) * (-1.0 if shaft.feature.object in moving else 1.0)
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


def joint_limits(kb: KnowledgeBase, bodies: tuple[str, ...], constraint: Constraint, relations: tuple[str, ...],
                 freedom: Literal["slide", "turn"]) -> tuple[float, float]:
    """How far ``bodies`` (moving together, the rest held) may go each way along (``"slide"``, in
    lengths) or about (``"turn"``, in radians) the axis of ``constraint``: (lower, upper), infinite
    where nothing is known to stop them.

    The one place a range of motion plugs in. A joint among ``relations`` bounds its turn
    or slide by its limits, measured from its value 0 (where the URDF puts it); a slide
    also ends where another of ``relations`` would stop holding; a turn no joint bounds
    is never known to end (so RL is written continuous). ``kr range``
    (:mod:`kr.motion.ranges`, collisions and every stop) may answer more here one day.
    """
    if constraint.cv is None:
        return -math.inf, math.inf
    cv = np.asarray(constraint.cv, dtype=np.float64)
    joints = [rel for rel in relations if is_joint(kb.net, rel)]
    others = tuple(rel for rel in relations if rel not in joints)
    lower, upper = (-math.inf, math.inf) if freedom == "turn" or not others else \
        _travel(kb, frozenset(bodies), others, cv)
    for rel in joints:
        lo, hi = _joint_travel(kb, rel, frozenset(bodies), cv, freedom)
        lower, upper = max(lower, lo), min(upper, hi)
    return lower, upper


def _joint_travel(kb: KnowledgeBase, rel: str, moving: frozenset[str], cv: np.ndarray,
                  freedom: Literal["slide", "turn"]) -> tuple[float, float]:
    """A joint's limits as the motion of ``moving`` along or about ``cv`` from its value 0 (a screw's slide
    follows its turn limits)."""
    net = kb.net
    joint = joint_of(net, rel)
    first = str(net.get1(rel, "first"))
    if joint.axis is None:
        return -math.inf, math.inf
    axis = kb.pose(first)[:3, :3] @ np.asarray(joint.axis, dtype=np.float64)
    rate = float(np.dot(axis, cv)) * (-1.0 if first in moving else 1.0)
    bounds = joint.turn_limits if freedom == "turn" else joint.slide_limits
    if freedom == "slide" and joint.kind == "screw" and joint.turn_limits is not None and joint.pitch is not None:
        bounds = (joint.turn_limits[0] * joint.pitch / (2.0 * math.pi),
                  joint.turn_limits[1] * joint.pitch / (2.0 * math.pi))
    if bounds is None or abs(rate) < 0.5:  # the joint's axis is the constraint's: rate is +-1
        return -math.inf, math.inf
    ends = sorted((bounds[0] / rate, bounds[1] / rate))
    return ends[0], ends[1]


def _joint_between(kb: KnowledgeBase, relations: tuple[str, ...]) -> str | None:
    """The joint relation among a child's relations with its parent, if one is."""
    return next((rel for rel in relations if is_joint(kb.net, rel)), None)


def _to_zero(kb: KnowledgeBase, rel: str, child: str, parent_correction: np.ndarray) -> np.ndarray:
    """The world motion taking ``child`` from where it is to where it is with the joint ``rel`` (to its parent)
    at value 0 and its parent moved by ``parent_correction``."""
    net = kb.net
    joint = joint_of(net, rel)
    first = str(net.get1(rel, "first"))
    T = kb.pose(first)
    undo = T @ invert_transform(joint_motion(joint, joint.turn, joint.slide)) @ invert_transform(T)
    return parent_correction @ (undo if child != first else invert_transform(undo))


def _bounded(limits: tuple[float, float]) -> bool:
    return all(map(math.isfinite, limits))


def kinematic_tree(kb: KnowledgeBase) -> KinematicTree:
    """The assembly as a tree of links and joints rooted at ``world`` (see the module docstring).

    Raises :class:`ExportError` for a joint relation that names an assembly (URDF links are
    the primitive bodies: such a joint is not yet written).
    """
    for rel in kb.relations():
        if is_joint(kb.net, rel):
            named = [b for b in kb.net.get(rel, "bodies") if kb.model.objects[b].is_assembly]
            if named:
                raise ExportError(f"the joint {rel} names the assembly {named[0]}: URDF export takes joints "
                                  "between blocks, cylinders and spheres only (name a part instead)")
    graph = kb.contact_graph()
    # A gear or belt couples two joints' values rather than hanging one body from another: it is a mimic.
    couplings = [(a, b, data["relation"]) for a, b, data in graph.edges(data=True) if data["kind"] in COUPLINGS]
    graph.remove_edges_from([(a, b, key) for a, b, key, data in list(graph.edges(keys=True, data=True))
                             if data["kind"] in COUPLINGS])
    tree, stationary = _spanning_tree(kb, graph)
    parents = {body: entry[0] for body, entry in tree.items()}
    subtrees = _Subtrees(kb, parents)
    names = _Names()
    names.take(WORLD)
    link_of = {body: names.take(body) for body in graph.nodes}  # an object called "world" becomes "world_2"
    # A joint relation's own name (a URDF joint's, kept by kr import) is taken before any PARENT_to_CHILD is made.
    own_names = {rel: names.take(str(joint_of(kb.net, rel).name)) for rel in kb.relations()
                 if is_joint(kb.net, rel) and joint_of(kb.net, rel).name is not None}
    links: dict[str, Link] = {WORLD: Link(WORLD, None, np.eye(4))}
    joints: list[Joint] = []
    approximations: list[str] = []
    notes: list[str] = []
    #: each body's motion from where it is to where the URDF's zero position has it (its joints at 0)
    to_zero: dict[str, np.ndarray] = {}
    for body in tree:  # parents before children
        parent, pair, pair_relations = tree[body]
        jointed = _joint_between(kb, pair_relations) if parent is not None else None
        correction = np.eye(4) if parent is None else to_zero[parent]
        if jointed is not None and parent is not None:
            correction = _to_zero(kb, jointed, body, correction)
        to_zero[body] = correction
        bodies = subtrees.bodies(body)
        parent_link = links[WORLD if parent is None else link_of[parent]]
        relations: tuple[str, ...]
        if parent is None and body in stationary:
            constraint, relations = Constraint("STATIONARY"), ()
        elif pair is not None and pair.code == "FIX":  # the pair holds it: so does the subtree, which has more
            constraint, relations = pair, pair_relations
        else:
            constraint, relations, note = subtrees.motion(body)
            if note is not None:
                notes.append(note)
        types = JOINT_TYPES.get(constraint.code)
        if types is None:
            types = ("floating",)
            approximations.append(f"{_label(bodies)}: {constraint} has no URDF joint; written as floating")
        body2world = kb.pose(body)
        R, centre = body2world[:3, :3], body2world[:3, 3]
        origin, axis = centre, None
        if types[0] not in ("fixed", "floating") and constraint.cv is not None:
            axis = np.asarray(constraint.cv, dtype=np.float64)
            if constraint.code in AXIS_CODES:
                p = np.asarray(constraint.point, dtype=np.float64)
                origin = p + float(np.dot(centre - p, axis)) * axis
        if jointed is not None and constraint.code in (JOINT_CODES[joint_of(kb.net, jointed).kind], "FIX"):
            first = str(kb.net.get1(jointed, "first"))  # the joint's own origin, on the axis kr dof gives
            origin = kb.pose(first)[:3, :3] @ np.asarray(joint_of(kb.net, jointed).origin) + kb.pose(first)[:3, 3]
        joint2world = transform_from(R, origin)
        local_axis = None if axis is None else R.T @ axis
        joint2parent = invert_transform(parent_link.link2world) @ correction @ joint2world
        body2link = invert_transform(joint2world) @ body2world
        slide = turn = None
        if types[0] == "prismatic":
            slide = joint_limits(kb, bodies, constraint, relations, "slide")
            if not _bounded(slide):
                notes.append(f"{_label(bodies)}: its travel is unbounded one way or both; written as "
                             f"+-{_num(URDF_UNBOUNDED)}")
        if types[-1] == "continuous" and (constraint.code != "HEL" or jointed is not None):
            turn = joint_limits(kb, bodies, constraint, relations, "turn")
            if not _bounded(turn):
                turn = None
        turn_type = "continuous" if turn is None else "revolute"
        prefix = WORLD if parent is None else parent
        own_name = own_names.get(jointed) if jointed is not None else None
        if len(types) == 1:
            kind = turn_type if types[0] == "continuous" else types[0]
            joints.append(Joint(own_name or names.take(f"{prefix}_to_{body}"), kind, parent_link.name, link_of[body],
                                joint2parent, local_axis, constraint, relations,
                                slide if kind == "prismatic" else turn, None, bodies))
        else:
            slide_link = names.take(f"{body}_slide")
            links[slide_link] = Link(slide_link, None, correction @ joint2world)
            turn_name = names.take(f"{body}_turn")
            mimic = None
            if constraint.pitch is not None:  # HEL: the slide follows the turn
                mimic = (turn_name, constraint.pitch / (2.0 * math.pi))
            joints.append(Joint(names.take(f"{prefix}_to_{slide_link}"), "prismatic", parent_link.name, slide_link,
                                joint2parent, local_axis, constraint, relations, slide, mimic, bodies))
            joints.append(Joint(turn_name, turn_type, slide_link, link_of[body], np.eye(4), local_axis,
                                constraint, relations, turn, None, bodies))
            approximations.append(f"{_label(bodies)}: {constraint} "
                                  f"{APPROXIMATED[constraint.code].format(slide=slide_link)}")
        if constraint.code == "TPR":
            approximations.append(f"{_label(bodies)}: {constraint} {APPROXIMATED['TPR']}")
        links[link_of[body]] = Link(link_of[body], body, correction @ joint2world, body2link)
    loops = _loops(graph, parents, stationary)
    joints, unmimicked = _mimics(kb, joints, link_of, couplings)
    loops += tuple(Loop(rel, (a, b)) for a, b, rel in unmimicked)
    return KinematicTree(kb.model.name, tuple(links.values()), tuple(joints), loops, tuple(approximations),
                         tuple(notes))


def _mimics(kb: KnowledgeBase, joints: list[Joint], link_of: dict[str, str],
            couplings: list[tuple[str, str, str]]) -> tuple[list[Joint], list[tuple[str, str, str]]]:
    """Each gear's or belt's second joint mimicking the first by the ratio, where both are turns about the mesh's
    axes and the second follows nothing yet; the couplings that cannot be said so.

    URDF's mimic is ``value = multiplier * other + offset``, both values about each joint's
    own axis: the multiplier is the mesh's factor with the senses of the joints' axes
    against the mesh's. A chain (a gear driven by a mimic) follows the first joint itself,
    the multipliers multiplied: not every reader takes a mimic of a mimic.
    """
    by_child = {joint.child: i for i, joint in enumerate(joints)}
    left: list[tuple[str, str, str]] = []
    tol = tolerance_of(kb.net)
    for a, b, rel in couplings:
        ia, ib = (by_child.get(link_of.get(body, "")) for body in kb.net.get(rel, "bodies"))  # a's joint, b's
        try:
            mesh = relation_mesh(kb.net, rel)
        except MeshError:
            mesh = None
        if ia is None or ib is None or mesh is None:
            left.append((a, b, rel))
            continue
        ja, jb = joints[ia], joints[ib]
        sense_a, sense_b = (_turn_sense(joint, axis, tol) for joint, (_, axis) in zip((ja, jb), mesh.axes,
                                                                                       strict=True))
        # A joint's value is relative to its parent link: the mesh's turns are the joints' only where both
        # parents keep their orientation together (one link, or both held in the world; not a planet's carrier).
        same_frame = ja.parent == jb.parent or (_held(joints, by_child, ja.parent) and _held(joints, by_child,
                                                                                              jb.parent))
        if sense_a is None or sense_b is None or jb.mimic is not None or not same_frame:
            left.append((a, b, rel))
            continue
        joints[ib] = replace(jb, mimic=(ja.name, mesh.factor * sense_a * sense_b), relations=(*jb.relations, rel))
    return _to_leaders(joints), left


def _held(joints: list[Joint], by_child: dict[str, int], link: str) -> bool:
    """Does ``link`` keep its orientation in the world (``world`` itself, or through fixed and prismatic joints
    only: a screw's turn hangs from its slide's massless link, which only slides)?"""
    while link != WORLD:
        i = by_child.get(link)
        if i is None or joints[i].type not in ("fixed", "prismatic"):
            return False
        link = joints[i].parent
    return True


def _to_leaders(joints: list[Joint]) -> list[Joint]:
    """Each mimic following the joint its leader follows, the multipliers multiplied, up to one that follows
    none (not every reader takes a mimic of a mimic: a gear's train, a screw's slide after a geared turn)."""
    by_name = {joint.name: joint for joint in joints}
    out = []
    for joint in joints:
        if joint.mimic is not None:
            leader, factor = joint.mimic
            seen = {joint.name}
            while by_name[leader].mimic is not None and leader not in seen:
                seen.add(leader)
                next_leader, more = by_name[leader].mimic  # type: ignore[misc]
                leader, factor = next_leader, factor * more
            joint = replace(joint, mimic=(leader, factor))
        out.append(joint)
    return out


def _turn_sense(joint: Joint, axis: tuple[float, float, float], tol: Tolerance) -> float | None:
    """+1 or -1: how a turn of ``joint`` about its own axis goes about ``axis`` (None: it turns about no such line)."""
    c = joint.constraint
    if joint.type not in ("revolute", "continuous") or c is None or c.cv is None:
        return None
    along = float(np.dot(np.asarray(c.cv, dtype=np.float64), np.asarray(axis, dtype=np.float64)))
    return None if abs(abs(along) - 1.0) > tol.angular else (1.0 if along > 0 else -1.0)


def _loops(graph: nx.MultiGraph, parents: dict[str, str | None], stationary: set[str]) -> tuple[Loop, ...]:
    """Contacts between bodies that are not parent and child (world already holds those of two stationary bodies)."""
    seen: dict[str, Loop] = {}
    for a, b, data in graph.edges(data=True):
        if parents.get(a) == b or parents.get(b) == a or (a in stationary and b in stationary):
            continue
        seen.setdefault(data["relation"], Loop(data["relation"], (a, b)))
    return tuple(seen.values())


# ---------------------------------------------------------------------- mass and inertia


def _solid_inertia(kb: KnowledgeBase, body: str, scale: float, density: float) -> tuple[float, np.ndarray]:
    """A solid's mass and inertia tensor about its centre, in its own axes, at ``density`` with lengths
    times ``scale``: a block's, a cylinder's and a sphere's closed forms (the holes cut in it not subtracted)."""
    obj = kb.model.objects[body]
    if obj.shape == "block" and obj.size is not None:
        a, b, c = (float(v) * scale for v in obj.size)
        mass = density * a * b * c
        moments = (b * b + c * c, a * a + c * c, a * a + b * b)
        return mass, np.diag([mass / 12.0 * m for m in moments])
    if obj.shape == "cylinder" and obj.radius is not None and obj.length is not None:
        r, h = float(obj.radius) * scale, float(obj.length) * scale
        mass = density * math.pi * r * r * h
        across = mass * (3.0 * r * r + h * h) / 12.0  # about a diameter through the centre; the axis is z
        return mass, np.diag([across, across, mass * r * r / 2.0])
    if obj.shape == "sphere" and obj.radius is not None:
        r = float(obj.radius) * scale
        mass = density * 4.0 / 3.0 * math.pi * r ** 3
        return mass, np.eye(3) * (0.4 * mass * r * r)
    raise ExportError(f"object {body}: expected a block with a size, a cylinder with radius and length, "
                      "or a sphere with a radius")


def _inertial(solids: list[tuple[float, np.ndarray, np.ndarray]]) -> tuple[float, np.ndarray, np.ndarray]:
    """The mass, centre of mass and inertia tensor about it (in the link's axes) of solids fixed in one
    link, each ``(mass, inertia about its centre in its axes, solid2link)``: each tensor turned into
    the link's axes and moved to the common centre by the parallel axis theorem."""
    mass = sum(m for m, _, _ in solids)
    centre = sum((m * pose[:3, 3] for m, _, pose in solids), np.zeros(3)) / mass
    inertia = np.zeros((3, 3))
    for m, tensor, pose in solids:
        R, d = pose[:3, :3], pose[:3, 3] - centre
        inertia += R @ tensor @ R.T + m * (float(np.dot(d, d)) * np.eye(3) - np.outer(d, d))
    return mass, centre, inertia


def _link_inertial(kb: KnowledgeBase, body: str, body2link: np.ndarray, scale: float,
                   density: float) -> tuple[float, np.ndarray, np.ndarray]:
    """The mass, centre of mass and inertia of a link's solid (its one body, at ``body2link``), lengths times
    ``scale``.

    Raises :class:`ExportError` when the numbers leave the floating-point range (a density or a
    scale too large or too small for the body's size)."""
    mass, tensor = _solid_inertia(kb, body, scale, density)
    solid2link = body2link.copy()
    solid2link[:3, 3] *= scale
    centre = inertia = np.full(3, math.nan)
    if math.isfinite(mass) and mass > 0.0 and np.isfinite(tensor).all():
        with np.errstate(over="ignore", invalid="ignore"):  # a product past the range is refused just below
            mass, centre, inertia = _inertial([(mass, tensor, solid2link)])
    if not (np.isfinite(inertia).all() and np.isfinite(centre).all()):
        raise ExportError(f"object {body}: its mass at a density of {_num(density)} with lengths x {_num(scale)} "
                          f"is {_num(mass)}: expected a positive number within the floating-point range")
    return mass, centre, inertia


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
    elif obj.shape == "sphere" and obj.radius is not None:
        ET.SubElement(geometry, "sphere", radius=_num(obj.radius * scale))
    else:  # the loader gives every solid its dimensions
        raise ExportError(f"object {body}: expected a block with a size, a cylinder with radius and length, "
                          "or a sphere with a radius")


def _inertial_element(parent: ET.Element, mass: float, centre: np.ndarray, inertia: np.ndarray) -> None:
    """The link's ``<inertial>``: an estimate, so written without its rounding noise, which is relative
    to the mass, and for a moment to ``sqrt(Iii Ijj)`` (a gram-sized part's moments are ~1e-9, and the
    product of inertia of a turned solid may be noise about zero)."""
    element = ET.SubElement(parent, "inertial")
    ET.SubElement(element, "origin", xyz=_nums(centre), rpy="0 0 0")
    ET.SubElement(element, "mass", value=number_text(mass, ROUNDING * mass))
    moments = {f"i{'xyz'[i]}{'xyz'[j]}": number_text(inertia[i, j], ROUNDING * math.sqrt(inertia[i, i] * inertia[j, j]))
               for i, j in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))}
    ET.SubElement(element, "inertia", moments)


def _limit_text(x: float, scale: float) -> str:
    return _num(x * scale) if math.isfinite(x) else _num(math.copysign(URDF_UNBOUNDED, x))


def _positive(value: float, what: str) -> None:
    if not (isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value) and value > 0):
        raise ExportError(f"expected a positive {what}, got {value!r}")


def urdf_text(kb: KnowledgeBase, scale: float = 1.0, density: float = DEFAULT_DENSITY,
              tree: KinematicTree | None = None) -> str:
    """The assembly as a URDF robot: lengths times ``scale`` (0.001 from mm to URDF's metres), masses
    from ``density`` (mass per cubic unit of the scaled lengths: kg/m^3 in metres).

    ``tree`` is :func:`kinematic_tree` of ``kb`` when the caller has it already (to look at
    its caveats first). Raises :class:`ExportError` for a scale or density that is not a
    positive number, or one that takes a mass out of the floating-point range.
    """
    _positive(scale, "scale")
    _positive(density, "density")
    tree = kinematic_tree(kb) if tree is None else tree
    robot = ET.Element("robot", name=tree.name)
    robot.append(_comment(
        f"{tree.name}: exported by kr from {kb.model.file}; lengths x {_num(scale)}; masses and inertias of "
        f"the solids at a density of {_num(density)} (holes not subtracted). Each joint moves its child link's "
        "body and every body below it, as kr dof says they can move together with the rest held; a slide's "
        "limits are how far it goes before a relation stops holding; a turn nothing is known to bound is "
        "continuous; effort and velocity are unknown to the knowledge base (0)."))
    if tree.loops:
        listed = "; ".join(f"{loop.relation} ({loop.bodies[0]} - {loop.bodies[1]})" for loop in tree.loops)
        robot.append(_comment(f"contacts closing loops, not representable in a URDF tree: {listed}"))
    for text in tree.approximations:
        robot.append(_comment(f"approximated: {text}"))
    for text in tree.notes:
        robot.append(_comment(f"note: {text}"))
    for link in tree.links:
        element = ET.SubElement(robot, "link", name=link.name)
        if link.body is not None and link.body2link is not None:
            _inertial_element(element, *_link_inertial(kb, link.body, link.body2link, scale, density))
            for tag in ("visual", "collision"):
                part = ET.SubElement(element, tag)
                _origin(part, link.body2link, scale)
                _geometry(part, kb, link.body, scale)
    for joint in tree.joints:
        if joint.constraint is not None:
            source = f" from {', '.join(joint.relations)}" if joint.relations else ""
            robot.append(_comment(f"{joint.name}: {_label(joint.bodies)} moving, the rest held: "
                                  f"{joint.constraint}{source}"))
        element = ET.SubElement(robot, "joint", name=joint.name, type=joint.type)
        _origin(element, joint.origin, scale)
        ET.SubElement(element, "parent", link=joint.parent)
        ET.SubElement(element, "child", link=joint.child)
        if joint.axis is not None and joint.type in ("planar", "prismatic", "continuous", "revolute"):
            ET.SubElement(element, "axis", xyz=_nums(joint.axis))
        if joint.type == "prismatic":
            lower, upper = joint.limits if joint.limits is not None else (-math.inf, math.inf)
            ET.SubElement(element, "limit", lower=_limit_text(lower, scale), upper=_limit_text(upper, scale),
                          effort="0", velocity="0")
        elif joint.type == "revolute" and joint.limits is not None:
            ET.SubElement(element, "limit", lower=_num(joint.limits[0]), upper=_num(joint.limits[1]),
                          effort="0", velocity="0")
        if joint.mimic is not None:  # a slide following a turn is a length a radian, scaled; a turn's is a ratio
            multiplier = joint.mimic[1] * (scale if joint.type == "prismatic" else 1.0)
            ET.SubElement(element, "mimic", joint=joint.mimic[0], multiplier=_num(multiplier), offset="0")
    ET.indent(robot)
    return '<?xml version="1.0" encoding="utf-8"?>\n' + ET.tostring(robot, encoding="unicode") + "\n"


# ---------------------------------------------------------------------- by name

#: The formats :func:`export_text` writes.
FORMATS = ("graphml", "dot", "json", "urdf")

#: The graphs the graph formats hold: the whole semantic network (the default), or the contact graph alone.
GRAPHS = ("network", "contact")


def export_text(kb: KnowledgeBase, fmt: str, scale: float = 1.0, density: float = DEFAULT_DENSITY,
                graph: str = "network") -> str:
    """The knowledge base in format ``fmt`` (one of :data:`FORMATS`); ``graph`` (one of :data:`GRAPHS`)
    applies to graphml, dot and json, ``scale`` and ``density`` to URDF only."""
    if graph not in GRAPHS:
        raise ExportError(f"expected a graph among {', '.join(GRAPHS)}, got {graph!r}")
    if fmt == "urdf":
        if graph != "network":
            raise ExportError("expected --graph contact with graphml, dot or json: a URDF is always the contact tree")
        return urdf_text(kb, scale, density)
    writers: dict[str, Callable[[], str]] = {
        "graphml": lambda: graphml_text(kb.net, kb.model.name),
        "dot": lambda: dot_text(kb.net, kb.model.name),
        "json": lambda: json_text(kb.net),
    } if graph == "network" else {
        "graphml": lambda: contact_graphml_text(kb),
        "dot": lambda: contact_dot_text(kb),
        "json": lambda: contact_json_text(kb),
    }
    if fmt not in writers:
        raise ExportError(f"expected a format among {', '.join(FORMATS)}, got {fmt!r}")
    return writers[fmt]()
