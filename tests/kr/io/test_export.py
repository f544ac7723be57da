"""The knowledge base exported: the semantic network as GraphML, DOT and JSON; the assembly as URDF."""

from __future__ import annotations

import io
import math
import re
import xml.etree.ElementTree as ET
from collections import Counter

import networkx as nx
import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from frames import from_json, to_data
from kr.geometry.features import place
from kr.geometry.relation_check import check_relation, insertion_depth
from kr.geometry.transforms import matrix_from_axis_angle, transform_from_xyz_rpy
from kr.io.export import (
    ExportError,
    dot_text,
    export_text,
    graphml_text,
    json_text,
    kinematic_tree,
    network_graph,
    urdf_text,
)
from kr.kb.domain import domain_registry
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from tests.conftest import EXAMPLES

ALL_EXAMPLES = sorted(p.name for p in EXAMPLES.glob("*.yaml"))


def load(name: str, rules: str = "default") -> KnowledgeBase:
    return KnowledgeBase.load(EXAMPLES / name, rules)


def network_edges(kb: KnowledgeBase) -> Counter:
    return Counter((u, v, k) for u, v, k in kb.net.graph.edges(keys=True))


# ---------------------------------------------------------------------- the semantic network


class TestGraphml:
    """GraphML that networkx reads back into the same nodes, edges and attributes."""

    @pytest.mark.parametrize("name", ["fig05.yaml", "hinge.yaml", "bolt.yaml"])
    def test_round_trip(self, name):
        kb = load(name)
        back = nx.read_graphml(io.BytesIO(graphml_text(kb.net, kb.model.name).encode("utf-8")))
        assert set(back.nodes) == set(kb.net)
        assert Counter((u, v, d["slot"]) for u, v, d in back.edges(data=True)) == network_edges(kb)
        for frame in kb.net:
            ako = kb.net.get(frame, "ako")
            assert back.nodes[frame]["kind"] == (ako[0] if ako else "")
            assert back.nodes[frame]["generic"] is kb.net.is_generic(frame)

    def test_kinds_and_generic(self):
        """An instance's kind is its first ako; a relation's edges name its features."""
        graph = network_graph(load("fig05.yaml").net)
        assert graph.nodes["B2"] == {"kind": "block", "generic": False}
        assert graph.nodes["block"] == {"kind": "primitive", "generic": True}
        assert graph.has_edge("against:B2.bottom:B3.top", "B2.bottom", key="first")


_DOT_TOKEN = re.compile(r'\s*(?:("(?:[^"\\]|\\.)*")|(->)|([\[\]{};,=])|([A-Za-z_][\w.]*))')


def parse_dot(text: str) -> tuple[str, dict[str, dict[str, str]], list[tuple[str, str, dict[str, str]]]]:
    """A reader for the DOT this project writes: ``digraph ID { stmt; ... }`` with node,
    edge and ``node [...]`` statements; IDs quoted or bare; attributes ``k=v``."""
    tokens, pos = [], 0
    text = text.strip()
    while pos < len(text):
        m = _DOT_TOKEN.match(text, pos)
        if m is None or m.end() == pos:
            raise ValueError(f"bad DOT at {pos}: {text[pos:pos + 20]!r}")
        quoted, arrow, punct, bare = m.groups()
        if quoted is not None:
            tokens.append(("id", re.sub(r"\\(.)", r"\1", quoted[1:-1])))
        elif bare is not None:
            tokens.append(("id", bare))
        else:
            tokens.append(("op", arrow or punct))
        pos = m.end()
    assert tokens[0] == ("id", "digraph") and tokens[2] == ("op", "{") and tokens[-1] == ("op", "}")
    name, body = tokens[1][1], tokens[3:-1]
    nodes: dict[str, dict[str, str]] = {}
    edges: list[tuple[str, str, dict[str, str]]] = []
    i = 0

    def attrs() -> dict[str, str]:
        nonlocal i
        out: dict[str, str] = {}
        if i < len(body) and body[i] == ("op", "["):
            i += 1
            while body[i] != ("op", "]"):
                key, eq, value = body[i], body[i + 1], body[i + 2]
                assert key[0] == "id" and eq == ("op", "=") and value[0] == "id"
                out[key[1]] = value[1]
                i += 3
                if body[i] == ("op", ","):
                    i += 1
            i += 1
        return out

    while i < len(body):
        kind, first = body[i]
        assert kind == "id"
        i += 1
        if body[i] == ("op", "->"):
            second = body[i + 1][1]
            i += 2
            edges.append((first, second, attrs()))
        else:
            a = attrs()
            if first not in ("node", "edge", "graph"):
                nodes[first] = a
        assert body[i] == ("op", ";"), body[i]
        i += 1
    return name, nodes, edges


class TestDot:
    """A Graphviz digraph with the network's nodes and slot-labelled edges."""

    def test_structure(self):
        kb = load("hinge.yaml")
        name, nodes, edges = parse_dot(dot_text(kb.net, kb.model.name))
        assert name == "hinge"
        assert set(nodes) == set(kb.net) and len(nodes) == len(kb.net)
        assert Counter((u, v, a["label"]) for u, v, a in edges) == network_edges(kb)
        assert nodes["LEAF2"]["kind"] == "block" and nodes["LEAF2"]["generic"] == "false"
        assert nodes["relation"]["generic"] == "true"

    def test_odd_names_are_quoted_whole(self):
        """Names with '.', ':' and '-' are single quoted IDs, in nodes and edges alike."""
        kb = load("fig05.yaml")
        text = dot_text(kb.net, kb.model.name)
        assert '"c:B2:against:B2.bottom:B3.top" -> "against:B2.bottom:B3.top" [label="relation"];' in text
        _, nodes, edges = parse_dot(text)
        assert "against:B1.right:B2.left" in nodes and "physical-object" in nodes and "B2.left" in nodes
        assert ("against:B1.right:B2.left", "B2.left", {"label": "second"}) in edges

    def test_quotes_escaped(self):
        """A name holding quotes or backslashes still reads back as itself."""
        from frames import Network

        net = Network()
        net.generic('odd "kind" \\ here')
        net.instance("x", ('odd "kind" \\ here',))
        _, nodes, edges = parse_dot(dot_text(net, 'a "name"'))
        assert set(nodes) == {'odd "kind" \\ here', "x"}
        assert ("x", 'odd "kind" \\ here', {"label": "ako"}) in edges


class TestJson:
    """The frame system's JSON, loading back into an equal network."""

    @pytest.mark.parametrize("name", ["fig05.yaml", "piston.yaml"])
    def test_round_trip(self, name):
        kb = load(name)
        kb.dof_slot(kb.objects()[0])  # a cached if-needed value is part of the state too
        back = from_json(json_text(kb.net), domain_registry())
        assert to_data(back) == to_data(kb.net)
        assert Counter(list(back.graph.edges(keys=True))) == network_edges(kb)

    def test_by_name(self):
        kb = load("fig05.yaml")
        assert export_text(kb, "json") == json_text(kb.net)
        with pytest.raises(ExportError, match="expected a format among graphml, dot, json, urdf, got 'svg'"):
            export_text(kb, "svg")


# ---------------------------------------------------------------------- URDF


def matrix(origin: ET.Element | None) -> np.ndarray:
    if origin is None:
        return np.eye(4)
    xyz = [float(x) for x in origin.get("xyz", "0 0 0").split()]
    rpy = [float(x) for x in origin.get("rpy", "0 0 0").split()]
    return transform_from_xyz_rpy(xyz, rpy)


class Robot:
    """A parsed URDF: links, joints by child, and link frames composed down from the root."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.root = ET.fromstring(text)
        self.links = {link.get("name"): link for link in self.root.findall("link")}
        self.joints = {joint.get("name"): joint for joint in self.root.findall("joint")}
        self.by_child = {}
        for joint in self.joints.values():
            child = joint.find("child").get("link")
            assert child not in self.by_child, f"link {child} has two parents"
            self.by_child[child] = joint

    def link2world(self, link: str) -> np.ndarray:
        if link not in self.by_child:
            return np.eye(4)
        joint = self.by_child[link]
        return self.link2world(joint.find("parent").get("link")) @ matrix(joint.find("origin"))

    def body2world(self, link: str) -> np.ndarray:
        return self.link2world(link) @ matrix(self.links[link].find("visual/origin"))

    def joint_of(self, link: str) -> ET.Element:
        return self.by_child[link]

    def world_axis(self, joint: ET.Element) -> np.ndarray:
        """The joint's axis in world coordinates (through the joint frame's origin)."""
        frame = self.link2world(joint.find("child").get("link"))
        return frame[:3, :3] @ np.array([float(x) for x in joint.find("axis").get("xyz").split()])

    def comments(self) -> str:
        return " ".join(re.findall(r"<!--(.*?)-->", self.text, flags=re.S))


def robot(name: str, **kwargs) -> Robot:
    return Robot(urdf_text(load(name), **kwargs))


def parallel(a, b) -> bool:
    return bool(np.allclose(np.cross(a, b), 0.0, atol=1e-9) and np.linalg.norm(a) > 0.5)


class TestUrdfTree:
    """Every example is a URDF tree rooted at world whose link frames reproduce the poses."""

    @pytest.mark.parametrize("name", ALL_EXAMPLES)
    def test_is_a_tree_rooted_at_world(self, name):
        r = robot(name)
        assert r.root.tag == "robot" and r.root.get("name") == load(name).model.name
        assert len(r.links) == len(r.root.findall("link")) and len(r.joints) == len(r.root.findall("joint"))
        assert set(r.by_child) == set(r.links) - {"world"}, "every link but world has exactly one parent"
        for link in r.links:  # every parent chain ends at world, without cycles
            seen, at = set(), link
            while at != "world":
                assert at not in seen
                seen.add(at)
                at = r.by_child[at].find("parent").get("link")
        assert all(j.find("parent").get("link") in r.links for j in r.joints.values())

    @pytest.mark.parametrize("name", ALL_EXAMPLES)
    def test_link_poses_reproduce_the_knowledge_base(self, name):
        kb = load(name)
        r = Robot(urdf_text(kb))
        primitives = [n for n, o in kb.model.objects.items() if not o.is_assembly]
        assert set(primitives) <= set(r.links)
        for body in primitives:
            assert np.allclose(r.body2world(body), kb.pose(body), atol=1e-9), body

    @pytest.mark.parametrize("name", ALL_EXAMPLES)
    def test_geometry(self, name):
        kb = load(name)
        r = Robot(urdf_text(kb))
        for body, obj in kb.model.objects.items():
            if obj.is_assembly:
                assert body not in r.links
                continue
            for tag in ("visual", "collision"):
                geometry = r.links[body].find(f"{tag}/geometry")
                if obj.shape == "block":
                    assert [float(x) for x in geometry.find("box").get("size").split()] == list(obj.size)
                else:
                    cylinder = geometry.find("cylinder")
                    assert float(cylinder.get("radius")) == obj.radius and float(cylinder.get("length")) == obj.length

    def test_stationary_bodies_fixed_to_world(self):
        r = robot("drawer.yaml")
        for body in ("BACK", "ROD1", "ROD2"):
            joint = r.joint_of(body)
            assert joint.get("type") == "fixed" and joint.find("parent").get("link") == "world"


class TestUrdfJoints:
    """Joint types from what the relations between a child and its parent alone allow."""

    def test_hinge_pin_turns_about_its_axis(self):
        """The restricted fit leaves the pin RL: a continuous joint about z through (100, 0, 0)."""
        r = robot("hinge.yaml")
        joint = r.joint_of("PIN")
        assert joint.get("type") == "continuous" and joint.find("parent").get("link") == "LEAF1"
        assert parallel(r.world_axis(joint), [0, 0, 1])
        assert np.allclose(r.link2world("PIN")[:2, 3], [100, 0])
        assert r.joint_of("LEAF1").get("type") == "fixed"  # attached to the stationary frame

    def test_drawer_second_rod_closes_a_loop(self):
        """The drawer hangs from ROD1 (a round fit: slide then turn); ROD2's fit is a loop."""
        r = robot("drawer.yaml")
        slide, turn = r.joint_of("DRAWER_slide"), r.joint_of("DRAWER")
        assert (slide.get("type"), turn.get("type")) == ("prismatic", "continuous")
        assert slide.find("parent").get("link") == "ROD1" and turn.find("parent").get("link") == "DRAWER_slide"
        assert parallel(r.world_axis(slide), [1, 0, 0]) and parallel(r.world_axis(turn), [1, 0, 0])
        assert np.allclose(r.link2world("DRAWER")[1:3, 3], [30, 0])  # on ROD1's axis
        assert "closing loops" in r.comments() and "fit:ROD2.shaft:DRAWER.H2 (ROD2 - DRAWER)" in r.comments()
        # drawer hole mouth at x = 60, rod tip at x = 0, rod length 100, hole through and 40 deep:
        # depth 60 in [0, 140] (from the tip at the mouth to the rod's end at the far mouth)
        limit = slide.find("limit")
        assert (float(limit.get("lower")), float(limit.get("upper"))) == (-60.0, 80.0)

    def test_keyed_bar_slides(self):
        """A key fit is TL: one prismatic joint along z, travel while the tenon stays in the slot."""
        r = robot("keyed.yaml")
        joint = r.joint_of("BAR")
        assert joint.get("type") == "prismatic" and joint.find("parent").get("link") == "BASE"
        assert parallel(r.world_axis(joint), [0, 0, 1])
        # tenon tip at z = 10, slot mouth at z = 20 and 15 deep, tenon 30 long: depth 10 in [0, 15]
        limit = joint.find("limit")
        lower, upper = float(limit.get("lower")), float(limit.get("upper"))
        axis_z = r.world_axis(joint)[2]
        assert sorted((lower * axis_z, upper * axis_z)) == [-5.0, 10.0]
        assert limit.get("effort") is not None and limit.get("velocity") is not None

    def test_bolt_nut_screws_by_mimic(self):
        """The nut hangs from the bolt by its thread (HEL, 1 freedom), not from the plate by its face (3)."""
        r = robot("bolt.yaml")
        slide, turn = r.joint_of("NUT_slide"), r.joint_of("NUT")
        assert slide.find("parent").get("link") == "BOLT"
        assert (slide.get("type"), turn.get("type")) == ("prismatic", "continuous")
        mimic = slide.find("mimic")
        assert mimic.get("joint") == turn.get("name")
        assert float(mimic.get("multiplier")) == pytest.approx(1.5 / (2 * math.pi), rel=1e-15)
        assert float(mimic.get("offset")) == 0.0
        assert np.allclose(r.world_axis(slide), r.world_axis(turn))  # same sense: the sign of the pitch holds
        assert "against:NUT.top:PLATE.bottom (PLATE - NUT)" in r.comments()
        assert r.joint_of("BOLT_slide").find("mimic") is None  # the bolt's round fit is no thread

    def test_bolt_mimic_sense_matches_the_screw(self):
        """Turning the nut by the continuous joint and sliding by the mimic reproduces the HEL twist."""
        kb = load("bolt.yaml")
        tree = kinematic_tree(kb)
        slide = next(j for j in tree.joints if j.child == "NUT_slide")
        turn = next(j for j in tree.joints if j.name == slide.mimic[0])
        frame = next(link for link in tree.links if link.name == "NUT").link2world
        world_axis = frame[:3, :3] @ turn.axis
        c = slide.constraint
        # the HEL constraint's twist: rotation w about cv gives translation pitch / 2 pi * w along cv
        advance_per_radian = slide.mimic[1] * float(np.dot(frame[:3, :3] @ slide.axis, c.cv))
        assert advance_per_radian * float(np.dot(world_axis, c.cv)) == pytest.approx(c.pitch / (2 * math.pi))

    def test_figure_5_planar(self):
        """No stationary body: B3 floats; B2 on B3 and B1 on B2 are planar, about each face normal."""
        r = robot("fig05.yaml")
        assert r.joint_of("B3").get("type") == "floating" and r.joint_of("B3").find("parent").get("link") == "world"
        assert r.joint_of("B2").get("type") == "planar" and parallel(r.world_axis(r.joint_of("B2")), [0, 0, 1])
        assert r.joint_of("B1").get("type") == "planar" and parallel(r.world_axis(r.joint_of("B1")), [1, 0, 0])
        assert "closing loops" not in r.comments()

    def test_prismatic_limits_are_the_ends_of_the_fit(self):
        """At each end of a fit's prismatic travel the insertion depth is 0 or as deep as it can go.

        As deep as it can go: a blind hole's bottom (a shaft shorter than the hole may sit
        wholly inside), or a through hole's depth plus the shaft's length.
        """
        kb = load("piston.yaml")
        tree = kinematic_tree(kb)
        for joint in tree.joints:
            if joint.type != "prismatic":
                continue
            rel = joint.relations[0]
            shaft, hole = kb.placed(kb.net.get1(rel, "first")), kb.placed(kb.net.get1(rel, "second"))
            child = next(link.body for link in tree.links if link.name == joint.child.replace("_slide", ""))
            frame = next(link for link in tree.links if link.name == joint.child).link2world
            axis = frame[:3, :3] @ joint.axis
            deepest = hole.feature.depth + (shaft.feature.length if hole.feature.through else 0.0)
            sign = -1.0 if shaft.feature.object == child else 1.0
            ends = sorted(insertion_depth(shaft, hole) + sign * s * float(np.dot(axis, hole.axis))
                          for s in joint.limits)
            assert ends == pytest.approx([0.0, deepest]), joint.name

    def test_face_limits_for_a_crossed_slide(self):
        """Two face contacts with one parent leave TL; the slide ends where a face would leave the other."""
        text = """
assembly: slide
objects:
  BASE:
    shape: block
    size: [100, 20, 10]
    stationary: true
    features: {rail: {kind: face, at: [0, 10, 10], normal: [0, -1, 0], extent: [100, 10]}}
  CAR: {shape: block, size: [20, 10, 10], pose: {xyz: [30, 5, 10]}}
relations:
  - against: [CAR.bottom, BASE.top]
  - against: [CAR.back, BASE.rail]
"""
        kb = KnowledgeBase(parse_assembly(text))
        r = Robot(urdf_text(kb))
        joint = r.joint_of("CAR")
        assert joint.get("type") == "prismatic" and parallel(r.world_axis(joint), [1, 0, 0])
        limit = joint.find("limit")
        ends = sorted(float(limit.get(k)) * r.world_axis(joint)[0] for k in ("lower", "upper"))
        # CAR's faces span x in [20, 40] on faces spanning [-50, 50]: they part at -90 and +30
        # (less the linear tolerance, by which faces must overlap)
        tol = kb.model.tolerance.linear
        assert ends == pytest.approx([-90.0 + tol, 30.0 - tol], abs=1e-9)

    def test_unbounded_travel_is_said(self):
        """Faces with no outline bound nothing: the slide's limits are written as +-1e9, with a note."""
        text = """
assembly: rail
objects:
  BASE:
    shape: block
    size: [100, 20, 10]
    stationary: true
    features:
      floor: {kind: face, at: [0, 0, 5], normal: [0, 0, 1]}
      rail: {kind: face, at: [0, 10, 10], normal: [0, -1, 0]}
  CAR:
    shape: block
    size: [20, 10, 10]
    pose: {xyz: [30, 5, 10]}
    features:
      skid: {kind: face, at: [0, 0, -5], normal: [0, 0, -1]}
      side: {kind: face, at: [0, 5, 0], normal: [0, 1, 0]}
relations:
  - against: [CAR.skid, BASE.floor]
  - against: [CAR.side, BASE.rail]
"""
        kb = KnowledgeBase(parse_assembly(text))
        joint = next(j for j in kinematic_tree(kb).joints if j.child == "CAR")
        assert joint.type == "prismatic" and joint.limits == (-math.inf, math.inf)
        r = Robot(urdf_text(kb))
        limit = r.joint_of("CAR").find("limit")
        assert (limit.get("lower"), limit.get("upper")) == ("-1000000000", "1000000000")
        assert "approximated: CAR on BASE: its travel is unbounded" in r.comments()

    def test_paper_rules_fall_back_to_the_exact_answer(self):
        """The paper's rules have nothing for TL with TPR; the pair's joint comes from the exact answer (FIX)."""
        text = """
assembly: keyed-collar
objects:
  BASE:
    shape: block
    size: [40, 40, 20]
    pose: {xyz: [0, 0, 10]}
    stationary: true
    features: {slot: {kind: hole, at: [0, 0, 10], axis: [0, 0, 1], profile: {rect: [4, 8]}, depth: 15}}
  BAR:
    shape: block
    size: [4, 8, 30]
    pose: {xyz: [0, 0, 25]}
    features:
      tenon: {kind: shaft, at: [0, 0, -15], axis: [0, 0, -1], xdir: [0, 1, 0], profile: {rect: [8, 4]}, length: 30}
      collar: {kind: face, at: [0, 0, -5], normal: [0, 0, -1], extent: [4, 8]}
relations:
  - fit: [BAR.tenon, BASE.slot]
  - against: [BAR.collar, BASE.top]
"""
        kb = KnowledgeBase(parse_assembly(text), "paper")
        assert kb.dof("BAR").result.code == "UNRESOLVED"
        joint = next(j for j in kinematic_tree(kb).joints if j.child == "BAR")
        assert joint.type == "fixed" and joint.constraint.code == "FIX"


class TestUrdfNames:
    """Unique link and joint names, whatever the objects are called; well-formed comments."""

    def test_clashing_names(self):
        text = """
assembly: clash
objects:
  world: {shape: block, size: [40, 40, 10], stationary: true, features: {
          H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 3, depth: 5}}}
  P: {shape: cylinder, radius: 3, length: 10, pose: {xyz: [0, 0, 5]}}
  P_slide: {shape: block, size: [4, 4, 4], pose: {xyz: [100, 0, 0]}}
  A--B: {shape: block, size: [4, 4, 4], pose: {xyz: [100, 0, 4]}}
relations:
  - fit: [P.shaft, world.H]
  - against: [A--B.bottom, P_slide.top]
"""
        kb = KnowledgeBase(parse_assembly(text))
        r = Robot(urdf_text(kb))  # parses: no '--' inside a comment
        names = [link.get("name") for link in r.root.findall("link")]
        assert len(names) == len(set(names)) and names[0] == "world"
        joints = [j.get("name") for j in r.root.findall("joint")]
        assert len(joints) == len(set(joints))
        assert r.by_child.get("world") is None  # the root has no parent
        tree = kinematic_tree(kb)
        body_links = {link.body: link.name for link in tree.links if link.body is not None}
        assert body_links["world"] != "world" and body_links["P_slide"] == "P_slide"
        for body, link in body_links.items():
            assert np.allclose(r.body2world(link), kb.pose(body), atol=1e-9)
        assert r.joint_of("A--B").get("type") == "planar"

    def test_scale(self):
        """--scale multiplies every length (mm to m): origins, sizes, limits, the mimic's advance."""
        kb = load("bolt.yaml")
        plain, scaled = Robot(urdf_text(kb)), Robot(urdf_text(kb, 0.001))
        for body in ("PLATE", "NUT", "BOLT"):
            m = kb.pose(body).copy()
            m[:3, 3] *= 0.001
            assert np.allclose(scaled.body2world(body), m, atol=1e-12)
        size = [float(x) for x in scaled.links["PLATE"].find("visual/geometry/box").get("size").split()]
        assert size == pytest.approx([0.04, 0.04, 0.01])
        for name, joint in plain.joints.items():
            if joint.find("limit") is not None:
                for k in ("lower", "upper"):
                    assert float(scaled.joints[name].find("limit").get(k)) == pytest.approx(
                        float(joint.find("limit").get(k)) * 0.001)
        assert float(scaled.joint_of("NUT_slide").find("mimic").get("multiplier")) == pytest.approx(
            0.0015 / (2 * math.pi))

    @pytest.mark.parametrize("scale", [0, -1, math.inf, math.nan])
    def test_bad_scale(self, scale):
        with pytest.raises(ExportError, match="expected a positive scale"):
            urdf_text(load("fig05.yaml"), scale)


# ---------------------------------------------------------------------- joints that move as the relations allow


def _motion(joint: ET.Element, q) -> np.ndarray:
    """The joint's own motion at position ``q`` (planar: (u, v, angle)), in its frame."""
    kind = joint.get("type")
    if kind in ("fixed", "floating"):
        return np.eye(4)
    a = np.array([float(x) for x in joint.find("axis").get("xyz").split()])
    m = np.eye(4)
    if kind == "prismatic":
        m[:3, 3] = q * a
    elif kind == "continuous":
        m[:3, :3] = matrix_from_axis_angle(a, q)
    else:
        e1 = np.cross(a, [1.0, 0, 0] if abs(a[0]) < 0.9 else [0, 1.0, 0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(a, e1)
        m[:3, :3] = matrix_from_axis_angle(a, q[2])
        m[:3, 3] = q[0] * e1 + q[1] * e2
    return m


def moved_poses(r: Robot, q: dict) -> dict[str, np.ndarray]:
    """Every link's body pose with joints at ``q`` (others at 0), mimic joints following theirs."""
    values = dict(q)
    for name, joint in r.joints.items():
        mimic = joint.find("mimic")
        if mimic is not None and mimic.get("joint") in values:
            values[name] = float(mimic.get("multiplier")) * values[mimic.get("joint")] + float(mimic.get("offset"))
    frames: dict[str, np.ndarray] = {"world": np.eye(4)}

    def frame(link: str) -> np.ndarray:
        if link not in frames:
            joint = r.by_child[link]
            motion = _motion(joint, values[joint.get("name")]) if joint.get("name") in values else np.eye(4)
            frames[link] = frame(joint.find("parent").get("link")) @ matrix(joint.find("origin")) @ motion
        return frames[link]

    return {link: frame(link) @ matrix(r.links[link].find("visual/origin"))
            for link in r.links if r.links[link].find("visual") is not None}


def relation_misses(kb: KnowledgeBase, rel: str, poses: dict[str, np.ndarray]) -> list[str]:
    net = kb.net
    kind = next(k for k in ("against", "thread", "fit") if net.isa(rel, k))
    first, second = (kb.model.feature(net.get1(rel, s)) for s in ("first", "second"))
    return check_relation(kind, place(first, poses[first.object]), place(second, poses[second.object]),
                          kb.model.tolerance, net.get1(rel, "pitch") if kind == "thread" else None)


def small_positions(joint: ET.Element) -> list:
    kind = joint.get("type")
    if kind == "prismatic":
        limit = joint.find("limit")
        lower, upper = float(limit.get("lower")), float(limit.get("upper"))
        return [0.999 * lower, 0.5 * (lower + upper), 0.999 * upper]
    if kind == "continuous":
        return [1e-3, -0.5]
    return [(1e-3, -1e-3, 1e-3)]


def check_joint_motions(kb: KnowledgeBase) -> int:
    """Each joint moved alone keeps the relations it was made from; past a prismatic limit one fails."""
    r = Robot(urdf_text(kb))
    tree = kinematic_tree(kb)
    relations = {j.name: j.relations for j in tree.joints}
    checked = 0
    for name, joint in r.joints.items():
        if joint.get("type") in ("fixed", "floating") or joint.find("mimic") is not None:
            continue
        rels = relations[name]
        # a face turned far about an off-centre axis may leave its partner, and a screw turned
        # far may run off its thread: those are turned a little only
        followed = any(m.get("joint") == name for m in r.root.iter("mimic"))
        big_turn_ok = not followed and not any(kb.net.isa(rel, "against") for rel in rels)
        for q in small_positions(joint):
            if joint.get("type") == "continuous" and abs(q) > 0.01 and not big_turn_ok:
                continue
            poses = moved_poses(r, {name: q})
            for rel in rels:
                assert relation_misses(kb, rel, poses) == [], (name, q, rel)
            checked += 1
        if joint.get("type") == "prismatic":
            limit = joint.find("limit")
            for end, sign in ((float(limit.get("lower")), -1.0), (float(limit.get("upper")), 1.0)):
                past = end + sign * 0.01 * max(1.0, abs(end))
                poses = moved_poses(r, {name: past})
                assert any(relation_misses(kb, rel, poses) for rel in rels), (name, past)
    return checked


class TestJointMotions:
    """A joint's motion is what its relations allow: moving it keeps them, within its limits."""

    @pytest.mark.parametrize("name", ALL_EXAMPLES)
    def test_examples(self, name):
        check_joint_motions(load(name))

    def test_something_is_checked(self):
        assert check_joint_motions(load("bolt.yaml")) == 6  # bolt slide x3, bolt turn x2, nut turn x1 (its slide follows)

    @settings(max_examples=30, deadline=None)
    @given(data=st.data())
    def test_generated(self, data):
        kb = KnowledgeBase(parse_assembly(data.draw(peg_assemblies())))
        r = Robot(urdf_text(kb))
        for body in kb.model.objects:
            if not kb.model.objects[body].is_assembly:
                assert np.allclose(r.body2world(body), kb.pose(body), atol=1e-9)
        check_joint_motions(kb)


@st.composite
def peg_assemblies(draw) -> str:
    """A base (stationary or not), a block on it, a peg in that block (round, restricted or threaded),
    all turned and placed at random as one group."""
    angle = st.floats(-180, 180).map(lambda v: round(v, 3))
    w, d, h = (draw(st.integers(10, 40)) for _ in range(3))
    top_h = draw(st.integers(5, 20))
    radius = draw(st.integers(1, 4))
    depth, length = draw(st.integers(2, 15)), draw(st.integers(5, 30))
    sink = draw(st.floats(0.1, 0.9)) * min(depth, length)
    yaw = draw(angle)
    dx, dy = (draw(st.floats(-0.3, 0.3)) * min(w, d) for _ in range(2))
    kind = draw(st.sampled_from(["circular", "restricted", "thread"]))
    fit = ({"thread": {"shaft": "PEG.shaft", "hole": "TOP.h", "pitch": draw(st.sampled_from([0.5, 1.5, 4.0]))}}
           if kind == "thread" else {"fit": {"shaft": "PEG.shaft", "hole": "TOP.h", "kind": kind}})
    doc = {
        "assembly": "peg",
        "objects": {"G": {
            "pose": {"xyz": [draw(angle), draw(angle), draw(angle)], "rpy": [draw(angle), draw(angle), draw(angle)]},
            "parts": {
                "BASE": {"shape": "block", "size": [w, d, h], "stationary": draw(st.booleans())},
                "TOP": {"shape": "block", "size": [w / 2, d / 2, top_h],
                        "pose": {"xyz": [dx, dy, (h + top_h) / 2], "rpy": [0, 0, yaw]},
                        "features": {"h": {"kind": "hole", "at": [0, 0, top_h / 2], "axis": [0, 0, 1],
                                           "radius": radius, "depth": depth}}},
                "PEG": {"shape": "cylinder", "radius": radius, "length": length,
                        "pose": {"xyz": [dx, dy, h / 2 + top_h - sink + length / 2], "rpy": [0, 0, draw(angle)]}},
            },
            "relations": [{"against": ["TOP.bottom", "BASE.top"]}, fit],
        }},
    }
    return yaml.safe_dump(doc, sort_keys=False)
