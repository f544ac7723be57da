"""The assembly exported as URDF, read back by a real URDF library (yourdfpy): every joint is what
``kr dof`` says of the bodies it moves, the links reproduce the poses, the masses are the solids'."""

from __future__ import annotations

import functools
import io
import math
import re
import xml.etree.ElementTree as ET
from collections import Counter
from types import SimpleNamespace

import numpy as np
import pytest
import yaml
import yourdfpy
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.dof.constraints import AXIS_CODES, Constraint
from kr.geometry.features import place
from kr.geometry.relation_check import check_relation
from kr.geometry.transforms import matrix_from_axis_angle, transform_from, transform_from_xyz_rpy
from kr.io import export
from kr.io.export import ExportError, _inertial, kinematic_tree, urdf_text
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.assembly import AssemblyModel
from kr.model.loader import load_assembly, parse_assembly
from kr.motion.drivers import run_task
from tests.conftest import EXAMPLES

ALL_EXAMPLES = sorted(p.name for p in EXAMPLES.glob("*.yaml"))
#: The examples assembled by their tasks, as ``kr run FILE --save`` leaves them.
BUILT = ["bolted-joint.yaml", "bolted-joint-nut.yaml", "door.yaml", "door-past-frame.yaml", "gearbox.yaml"]


def load(name: str, rules: str = "default") -> KnowledgeBase:
    return KnowledgeBase.load(EXAMPLES / name, rules)


@functools.cache
def _built_model(name: str) -> AssemblyModel:
    kb = KnowledgeBase(load_assembly(EXAMPLES / name))
    left = tuple(task for task in kb.model.tasks if run_task(kb, task).status != "done")
    return kb.to_model(left)


def built(name: str) -> KnowledgeBase:
    """The example after its tasks, saved (tasks not done kept), as ``kr run --save`` leaves it."""
    return KnowledgeBase(_built_model(name))


class Robot:
    """A URDF as yourdfpy reads it (validated), with what the tests ask of it: joints by child link,
    link frames at zero joint positions, the bodies a link carries and those below it."""

    def __init__(self, text: str) -> None:
        self.text = text
        self.urdf = yourdfpy.URDF.load(io.BytesIO(text.encode("utf-8")), build_scene_graph=True, load_meshes=False)
        assert self.urdf.validate(), self.urdf.errors
        assert self.urdf.base_link == "world"
        self.joints = self.urdf.joint_map
        self.links = self.urdf.link_map
        self.by_child = {}
        for joint in self.urdf.robot.joints:
            assert joint.child not in self.by_child, f"link {joint.child} has two parents"
            self.by_child[joint.child] = joint
        self.children: dict[str, list[str]] = {name: [] for name in self.links}
        for joint in self.urdf.robot.joints:
            self.children[joint.parent].append(joint.child)
        #: The links that carry a body (an intermediate ``_slide`` link and world carry none).
        self.body_links = [name for name, link in self.links.items() if link.visuals]

    def link2world(self, link: str) -> np.ndarray:
        return self.urdf.get_transform(link, "world")

    def body2world(self, link: str) -> np.ndarray:
        return self.link2world(link) @ self.links[link].visuals[0].origin

    def joint_of(self, link: str) -> yourdfpy.Joint:
        return self.by_child[link]

    def world_axis(self, joint: yourdfpy.Joint) -> np.ndarray:
        """The joint's axis in world coordinates (through the child link frame's origin)."""
        return self.link2world(joint.child)[:3, :3] @ joint.axis

    def below(self, link: str) -> tuple[str, ...]:
        """The bodies ``link`` carries and every link below it carries: what its joint moves."""
        out, todo = [], [link]
        while todo:
            at = todo.pop()
            if at in self.body_links:
                out.append(at)
            todo.extend(reversed(self.children[at]))
        return tuple(out)

    def comments(self) -> str:
        return " ".join(re.findall(r"<!--(.*?)-->", self.text, flags=re.S))

    def limits(self, joint: yourdfpy.Joint) -> tuple[float, float]:
        return joint.limit.lower, joint.limit.upper


def robot(name: str, **kwargs) -> Robot:
    return Robot(urdf_text(load(name), **kwargs))


def parallel(a, b) -> bool:
    return bool(np.allclose(np.cross(a, b), 0.0, atol=1e-9) and np.linalg.norm(a) > 0.5)


def on_axis(point: np.ndarray, c: Constraint) -> bool:
    w = point - np.asarray(c.point)
    return bool(np.linalg.norm(w - np.dot(w, c.cv) * np.asarray(c.cv)) < 1e-9)


# ---------------------------------------------------------------------- every joint is kr dof's answer

#: What each code kr dof answers is written as: the joint to the body's link, and before it the
#: joint to its intermediate link (for the pairs).
EXPECTED = {"FIX": ("fixed", None), "STATIONARY": ("fixed", None), "FREE": ("floating", None),
            "TPR": ("planar", None), "TL": ("prismatic", None), "RL": ("continuous", None),
            "TLR": ("continuous", "prismatic"), "HEL": ("continuous", "prismatic")}


def kr_dof(kb: KnowledgeBase, bodies: tuple[str, ...]) -> Constraint:
    """What ``kr dof FILE BODIES...`` says of them, the rest held: fixed when they move with a body
    outside them (which is held); the exact reference where the rule set leaves them UNRESOLVED."""
    answer = kb.dof(bodies)
    if set(kb.primitives_of(answer.members)) - set(bodies):
        return Constraint("FIX")
    if answer.result.code == "UNRESOLVED":
        return kb.dof(bodies, "exact").result
    return answer.result


def check_joints_against_kr_dof(kb: KnowledgeBase, r: Robot) -> Counter:
    """Each body link's joint (and its intermediate one) is typed, aimed and placed as kr dof says of the
    bodies it moves; returns how many joints of each code were checked."""
    seen: Counter = Counter()
    assert sorted(r.body_links) == sorted(n for n, o in kb.model.objects.items() if not o.is_assembly)
    for link in r.body_links:
        joint = r.joint_of(link)
        slide = r.joint_of(joint.parent) if joint.parent not in r.body_links and joint.parent != "world" else None
        c = kr_dof(kb, r.below(link))
        expected = EXPECTED.get(c.code, ("floating", None))
        assert (joint.type, None if slide is None else slide.type) == expected, (link, c)
        frame = r.link2world(link)
        if joint.type in ("planar", "prismatic", "continuous"):
            assert parallel(r.world_axis(joint), c.cv), (link, c)
        if slide is not None:
            assert parallel(r.world_axis(slide), c.cv) and np.allclose(r.link2world(slide.child), frame, atol=1e-9)
            assert (slide.mimic is not None) is (c.code == "HEL")
        if c.code in AXIS_CODES and joint.type not in ("fixed", "floating"):
            assert on_axis(frame[:3, 3], c), (link, c)
        if c.code == "HEL":
            # turning by the continuous joint and sliding by the mimic gives the screw's advance per radian
            assert slide.mimic.joint == joint.name and slide.mimic.offset == 0.0
            advance = slide.mimic.multiplier * float(np.dot(r.world_axis(slide), c.cv))
            assert advance * float(np.dot(r.world_axis(joint), c.cv)) == pytest.approx(c.pitch / (2 * math.pi))
        if joint.parent == "world" and kb.is_stationary(link):
            assert joint.type == "fixed"
        seen[c.code] += 1
    return seen


class TestJointsAreKrDof:
    """Every exported example loads in yourdfpy, and each joint is what kr dof says of its subtree."""

    @pytest.mark.parametrize("name", ALL_EXAMPLES)
    def test_examples(self, name):
        kb = load(name)
        check_joints_against_kr_dof(kb, Robot(urdf_text(kb)))

    @pytest.mark.parametrize("name", BUILT)
    def test_built_examples(self, name):
        kb = built(name)
        check_joints_against_kr_dof(kb, Robot(urdf_text(kb)))

    @pytest.mark.parametrize("name", ["fig05-b4.yaml", "hinge.yaml", "bolt.yaml", "piston.yaml"])
    def test_paper_rules(self, name):
        """With the paper's rules, which leave some sets UNRESOLVED: the exact reference answers, and it is said."""
        kb = load(name, "paper")
        check_joints_against_kr_dof(kb, Robot(urdf_text(kb)))

    def test_hinge(self):
        """The pin and the upper leaf turn about the pin's axis (RL, continuous), z through (100, 0)."""
        kb = load("hinge.yaml")
        r = Robot(urdf_text(kb))
        assert check_joints_against_kr_dof(kb, r) == Counter({"STATIONARY": 1, "FIX": 1, "RL": 2})
        for body, parent in (("PIN", "LEAF1"), ("LEAF2", "PIN")):
            joint = r.joint_of(body)
            assert joint.type == "continuous" and joint.parent == parent
            assert parallel(r.world_axis(joint), [0, 0, 1]) and np.allclose(r.link2world(body)[:2, 3], [100, 0])
        assert r.joint_of("LEAF1").type == "fixed"  # attached to the stationary frame
        assert "against:LEAF2.bottom:LEAF1.top (LEAF1 - LEAF2)" in r.comments()  # a loop

    def test_door(self):
        """The hung door turns about its pin (RL); shut against its stop it is held (FIX)."""
        r = Robot(urdf_text(built("door-past-frame.yaml")))
        joint = r.joint_of("K1")
        assert joint.type == "continuous" and joint.parent == "PIN" and parallel(r.world_axis(joint), [0, 0, 1])
        assert np.allclose(r.link2world("K1")[:2, 3], [0, 0])
        assert r.joint_of("LEAF").type == r.joint_of("K2").type == "fixed"  # one rigid door
        shut = Robot(urdf_text(built("door.yaml")))
        assert [shut.joint_of(b).type for b in ("K1", "LEAF", "K2")] == ["fixed"] * 3
        assert "against:LEAF.back:STOP.front (STOP - LEAF)" in shut.comments()

    def test_bolted_joint(self):
        """Assembled, the bolt, the top plate and the nut each turn about the bolt (RL): three continuous
        joints about z, and nothing slides (a pair's joints alone gave each a slide and a turn)."""
        kb = built("bolted-joint.yaml")
        r = Robot(urdf_text(kb))
        assert check_joints_against_kr_dof(kb, r) == Counter({"STATIONARY": 1, "FIX": 1, "RL": 3})
        assert Counter(j.type for j in r.joints.values()) == Counter({"fixed": 2, "continuous": 3})
        for body in ("SHANK", "TOP", "NUT"):
            assert r.joint_of(body).type == "continuous" and parallel(r.world_axis(r.joint_of(body)), [0, 0, 1])
            assert np.allclose(r.link2world(body)[:2, 3], [0, 0])
        assert r.joint_of("HEAD").type == "fixed"  # one rigid bolt with the shank

    def test_nut_on_its_thread(self):
        """Before it is seated, the nut screws on the shank (HEL): a continuous joint and a prismatic one
        mimicking it by 1.25 / 2 pi per radian; seated against the plate, it is held (FIX)."""
        kb = load("bolted-joint-nut.yaml")
        r = Robot(urdf_text(kb))
        slide, turn = r.joint_of("NUT_slide"), r.joint_of("NUT")
        assert (slide.type, turn.type, slide.parent) == ("prismatic", "continuous", "SHANK")
        assert slide.mimic.joint == turn.name
        assert slide.mimic.multiplier == pytest.approx(1.25 / (2 * math.pi), rel=1e-15)
        assert np.allclose(r.world_axis(slide), r.world_axis(turn))  # same sense: the sign of the pitch holds
        seated = Robot(urdf_text(built("bolted-joint-nut.yaml")))
        assert seated.joint_of("NUT").type == "fixed" and seated.joint_of("SHANK").type == "continuous"

    def test_drawer(self):
        """The drawer slides along its rods (TL): one prismatic joint; the second rod's fit is a loop."""
        r = robot("drawer.yaml")
        joint = r.joint_of("DRAWER")
        assert joint.type == "prismatic" and joint.parent == "ROD1" and parallel(r.world_axis(joint), [1, 0, 0])
        assert "DRAWER_slide" not in r.links
        assert "closing loops" in r.comments() and "fit:ROD2.shaft:DRAWER.H2 (ROD2 - DRAWER)" in r.comments()
        # both holes' mouths at x = 60, the rods' tips at x = 0, 100 long, holes through and 40 deep:
        # depth 60 in [0, 140] for each (from the tip at the mouth to the rod's end at the far mouth)
        assert r.limits(joint) == (-60.0, 80.0)
        for body in ("BACK", "ROD1", "ROD2"):
            assert r.joint_of(body).type == "fixed" and r.joint_of(body).parent == "world"

    def test_gearbox(self):
        """The shaft turns and slides in its bearings (TLR: a prismatic joint then a continuous one); the key
        and the gear slide along the keyway (TL); the shaft in the second bearing closes a loop."""
        kb = built("gearbox.yaml")
        r = Robot(urdf_text(kb))
        # the walls are parts of one stationary housing: each moves with the other, held
        assert check_joints_against_kr_dof(kb, r) == Counter({"FIX": 2, "TLR": 3, "TL": 2})
        assert (r.joint_of("SHAFT").type, r.joint_of("SHAFT_slide").type) == ("continuous", "prismatic")
        assert r.joint_of("KEY").type == r.joint_of("GEAR").type == "prismatic"
        assert "fit:SHAFT.shaft:BRG2.H (BRG2 - SHAFT)" in r.comments()
        assert "approximated: SHAFT + KEY + GEAR: TLR" in r.comments()

    def test_piston(self):
        """A slider-crank is a loop: the crank pin's fit in the rod is listed; each joint honours it."""
        kb = load("piston.yaml")
        r = Robot(urdf_text(kb))
        assert check_joints_against_kr_dof(kb, r) == Counter({"STATIONARY": 1, "FIX": 1, "TL": 2})
        assert "contacts closing loops, not representable in a URDF tree: fit:CRANK.pin:ROD.big (ROD - CRANK)" \
            in r.comments()
        assert kinematic_tree(kb).caveats == ("loop: fit:CRANK.pin:ROD.big (ROD - CRANK) is a contact off the tree",)

    def test_figure_17(self):
        """Blocks on blocks with no stationary one: the bottom one floats, each other is planar (TPR),
        listed as approximated."""
        kb = load("fig17.yaml")
        r = Robot(urdf_text(kb))
        assert check_joints_against_kr_dof(kb, r) == Counter({"FREE": 1, "TPR": 4})
        assert r.joint_of("B4").type == "floating" and r.joint_of("B4").parent == "world"
        assert r.comments().count("approximated:") == 4
        assert "approximated: B5: TPR cv=(0, 0, 1) as a planar joint" in r.comments()
        tree = kinematic_tree(kb)
        assert tree.loops == () and len(tree.caveats) == 4

    def test_figure_5(self):
        """B2 on B3 and B1 on B2 are planar, about each face normal."""
        r = robot("fig05.yaml")
        assert r.joint_of("B3").type == "floating"
        assert r.joint_of("B2").type == "planar" and parallel(r.world_axis(r.joint_of("B2")), [0, 0, 1])
        assert r.joint_of("B1").type == "planar" and parallel(r.world_axis(r.joint_of("B1")), [1, 0, 0])
        assert "closing loops" not in r.comments()

    def test_keyed_bar_slides(self):
        """A key fit is TL: one prismatic joint along z, travel while the tenon stays in the slot; nothing to list."""
        kb = load("keyed.yaml")
        r = Robot(urdf_text(kb))
        joint = r.joint_of("BAR")
        assert joint.type == "prismatic" and joint.parent == "BASE" and parallel(r.world_axis(joint), [0, 0, 1])
        # tenon tip at z = 10, slot mouth at z = 20 and 15 deep, tenon 30 long: depth 10 in [0, 15]
        lower, upper = r.limits(joint)
        axis_z = r.world_axis(joint)[2]
        assert sorted((lower * axis_z, upper * axis_z)) == [-5.0, 10.0]
        assert joint.limit.effort == 0.0 and joint.limit.velocity == 0.0
        assert kinematic_tree(kb).caveats == ()

    def test_an_attached_group_hangs_together(self):
        """Attachments leave no freedom, so the tree takes them first: a group hangs whole from where it was
        reached (each member by its attachment), and no joint's bodies move with one outside them."""
        text = """
assembly: attached
objects:
  FLOOR: {shape: block, size: [100, 100, 10], stationary: true}
  A: {shape: block, size: [10, 10, 10], pose: {xyz: [-20, 0, 10]}}
  B: {shape: block, size: [10, 10, 10], pose: {xyz: [-20, 0, 20]}}
  D: {shape: block, size: [10, 10, 10], pose: {xyz: [20, 0, 10]}}
  E: {shape: block, size: [10, 10, 10], pose: {xyz: [20, 0, 20]}}
relations:
  - against: [A.bottom, FLOOR.top]
  - attached: [A, B]
  - attached: [B, E]
  - against: [D.bottom, FLOOR.top]
  - attached: [D, E]
"""
        kb = KnowledgeBase(parse_assembly(text))
        r = Robot(urdf_text(kb))
        assert [(b, r.joint_of(b).parent, r.joint_of(b).type) for b in ("A", "B", "E", "D")] == [
            ("A", "FLOOR", "planar"), ("B", "A", "fixed"), ("E", "B", "fixed"), ("D", "E", "fixed")]
        assert "against:D.bottom:FLOOR.top (FLOOR - D)" in r.comments()  # the second foot closes a loop
        for joint in kinematic_tree(kb).joints:
            members = set(kb.dof(joint.bodies).members)
            assert members == set(joint.bodies) or joint.type == "fixed", joint.name
        check_joints_against_kr_dof(kb, r)

    def test_paper_rules_fall_back_to_the_exact_answer(self):
        """The paper's rules have nothing for the pin and leaf together (RL & TPR & TLR): the joint is the exact
        reference's answer (RL), and the URDF says so."""
        kb = load("hinge.yaml", "paper")
        assert kb.dof(("PIN", "LEAF2")).result.code == "UNRESOLVED"
        joint = next(j for j in kinematic_tree(kb).joints if j.child == "PIN")
        assert joint.type == "continuous" and joint.constraint.code == "RL" and joint.bodies == ("PIN", "LEAF2")
        r = Robot(urdf_text(kb))
        assert "note: PIN + LEAF2: the rule set 'paper' leaves it UNRESOLVED; written as the exact reference's " \
               "answer, RL cv=(0, 0, 1) point=(100, 0, 0) (kr dof - -rules exact)" in r.comments()  # no '--' in XML comments
        check_joints_against_kr_dof(kb, r)

    def test_a_pair_the_paper_rules_cannot_answer(self):
        """The paper's rules have nothing for TL with TPR; the pair's exact answer (FIX) holds the bar."""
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
        check_joints_against_kr_dof(kb, Robot(urdf_text(kb)))


# ---------------------------------------------------------------------- the tree and its links


class TestUrdfTree:
    """Every example is a URDF tree rooted at world whose link frames reproduce the poses."""

    @pytest.mark.parametrize("name", ALL_EXAMPLES)
    def test_link_poses_reproduce_the_knowledge_base(self, name):
        kb = load(name)
        r = Robot(urdf_text(kb))
        assert r.urdf.robot.name == kb.model.name
        for body, obj in kb.model.objects.items():
            if obj.is_assembly:
                assert body not in r.links
                continue
            assert np.allclose(r.body2world(body), kb.pose(body), atol=1e-9), body
            for geometries in (r.links[body].visuals, r.links[body].collisions):
                [geometry] = [g.geometry for g in geometries]
                if obj.shape == "block":
                    assert list(geometry.box.size) == list(obj.size)
                elif obj.shape == "sphere":
                    assert geometry.sphere.radius == obj.radius
                else:
                    assert (geometry.cylinder.radius, geometry.cylinder.length) == (obj.radius, obj.length)

    def test_caveats_at_the_top(self):
        """Loops, approximations and notes come before the first link, where a reader looks first."""
        text = urdf_text(built("gearbox.yaml"))
        first_link = text.index("<link ")
        for what in ("contacts closing loops", "approximated:"):
            assert 0 < text.index(what) < first_link

    def test_library_kinematics_agree(self):
        """yourdfpy's own forward kinematics moves the links as ours does (the mimic too)."""
        for kb in (load("hinge.yaml"), load("bolted-joint-nut.yaml")):
            r = Robot(urdf_text(kb))
            values = {name: 0.3 for name, j in r.joints.items() if j.type in ("continuous", "prismatic")
                      and j.mimic is None}
            r.urdf.update_cfg(values)
            ours = moved_poses(r, values)
            for link, pose in ours.items():
                assert np.allclose(r.urdf.get_transform(link, "world") @ r.links[link].visuals[0].origin, pose,
                                   atol=1e-9), link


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
        names = [link.name for link in r.urdf.robot.links]
        assert len(names) == len(set(names)) and names[0] == "world"
        joints = [j.name for j in r.urdf.robot.joints]
        assert len(joints) == len(set(joints)) and not set(joints) & set(names)
        assert "world" not in r.by_child  # the root has no parent
        tree = kinematic_tree(kb)
        body_links = {link.body: link.name for link in tree.links if link.body is not None}
        assert body_links["world"] != "world" and body_links["P_slide"] == "P_slide"
        for body, link in body_links.items():
            assert np.allclose(r.body2world(link), kb.pose(body), atol=1e-9)
        assert r.joint_of("A--B").type == "planar"
        assert r.joint_of("P_slide_2").type == "prismatic"  # the pin's TLR: a slide link named apart

    def test_scale(self):
        """--scale multiplies every length (mm to m): origins, sizes, limits, the mimic's advance."""
        kb = load("bolted-joint-nut.yaml")
        plain, scaled = Robot(urdf_text(kb)), Robot(urdf_text(kb, 0.001))
        for body in ("BASE", "NUT", "SHANK", "TOP"):
            m = kb.pose(body).copy()
            m[:3, 3] *= 0.001
            assert np.allclose(scaled.body2world(body), m, atol=1e-12)
        assert list(scaled.links["BASE"].visuals[0].geometry.box.size) == pytest.approx([0.06, 0.04, 0.01])
        for name, joint in plain.joints.items():
            if joint.limit is not None:
                assert scaled.limits(scaled.joints[name]) == pytest.approx(tuple(v * 0.001 for v in plain.limits(joint)))
        assert scaled.joint_of("NUT_slide").mimic.multiplier == pytest.approx(0.00125 / (2 * math.pi))

    @pytest.mark.parametrize("scale", [0, -1, math.inf, math.nan])
    def test_bad_scale(self, scale):
        with pytest.raises(ExportError, match="expected a positive scale"):
            urdf_text(load("fig05.yaml"), scale)


# ---------------------------------------------------------------------- limits


class TestLimits:
    """A slide ends where a relation stops holding; a turn is bounded only where a range says so."""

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
        assert joint.type == "prismatic" and parallel(r.world_axis(joint), [1, 0, 0])
        ends = sorted(v * r.world_axis(joint)[0] for v in r.limits(joint))
        # CAR's faces span x in [20, 40] on faces spanning [-50, 50]: they part at -90 and +30
        # (less the linear tolerance, by which faces must overlap)
        tol = kb.model.tolerance.linear
        assert ends == pytest.approx([-90.0 + tol, 30.0 - tol], abs=1e-9)

    def test_a_subtree_slides_as_far_as_its_relations_with_the_rest_hold(self):
        """The gear and the key slide together along the shaft: their travel ends where the key leaves its
        keyway or the gear its seat on the shaft, whichever comes first."""
        kb = built("gearbox.yaml")
        tree = kinematic_tree(kb)
        joint = next(j for j in tree.joints if j.child == "KEY")
        assert joint.bodies == ("KEY", "GEAR") and joint.type == "prismatic"
        assert set(joint.relations) == {"fit:KEY.S:SHAFT.K", "fit:SHAFT.S2:GEAR.H"}
        assert check_joint_motions(kb) > 0  # at each end a relation is about to fail, and inside all hold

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
        assert r.limits(r.joint_of("CAR")) == (-1e9, 1e9)
        assert 'lower="-1000000000" upper="1000000000"' in r.text
        assert "note: CAR: its travel is unbounded one way or both; written as +-1000000000" in r.comments()
        assert kinematic_tree(kb).caveats == ()  # a note, not something --strict refuses

    def test_a_bounded_turn_is_revolute(self, monkeypatch):
        """Where joint_limits bounds a turn (as kr range will), RL becomes revolute with those limits in
        radians, whatever --scale, and TLR's turn too; an unbounded one stays continuous."""
        def bounded_turns(kb, bodies, constraint, relations, freedom):
            return (-0.5, 1.25) if freedom == "turn" else (-2.0, 3.0)

        monkeypatch.setattr(export, "joint_limits", bounded_turns)
        r = Robot(urdf_text(load("hinge.yaml"), 0.001))
        for body in ("PIN", "LEAF2"):
            joint = r.joint_of(body)
            assert joint.type == "revolute" and r.limits(joint) == (-0.5, 1.25)
        gearbox = Robot(urdf_text(built("gearbox.yaml")))
        assert gearbox.joint_of("SHAFT").type == "revolute" and gearbox.limits(gearbox.joint_of("SHAFT_slide")) == (-2.0, 3.0)
        monkeypatch.setattr(export, "joint_limits", lambda *args: (0.0, math.inf))
        assert robot("hinge.yaml").joint_of("PIN").type == "continuous"

    def test_what_joint_limits_answers_today(self):
        """The plug: a slide's travel from its relations, a turn unbounded."""
        kb = load("drawer.yaml")
        c = kb.dof("DRAWER").result
        relations = kb.dof("DRAWER").relations
        assert export.joint_limits(kb, ("DRAWER",), c, relations, "slide") == (-60.0, 80.0)
        assert export.joint_limits(kb, ("DRAWER",), c, relations, "turn") == (-math.inf, math.inf)


# ---------------------------------------------------------------------- mass and inertia


def block_inertia(m, a, b, c):
    return np.diag([m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12])


class TestInertia:
    """Each link's mass and inertia from its solid: the closed forms, at a density, after --scale."""

    def test_block_and_cylinder(self):
        """FRAME is a 10 x 40 x 80 block, PIN a cylinder of radius 3 and length 64 along z (mm; --scale 0.001)."""
        r = Robot(urdf_text(load("hinge.yaml"), 0.001, 7850.0))
        assert '<mass value="0.2512" />' in r.text  # an estimate, written without its rounding noise (...00003)
        frame = r.links["FRAME"].inertial
        m = 7850.0 * 0.01 * 0.04 * 0.08
        assert frame.mass == pytest.approx(m, rel=1e-12)
        assert frame.inertia == pytest.approx(block_inertia(m, 0.01, 0.04, 0.08), rel=1e-12)
        pin = r.links["PIN"].inertial
        radius, length = 0.003, 0.064
        m = 7850.0 * math.pi * radius ** 2 * length
        assert pin.mass == pytest.approx(m, rel=1e-12)
        across = m * (3 * radius ** 2 + length ** 2) / 12
        assert np.diag(pin.inertia) == pytest.approx([across, across, m * radius ** 2 / 2], rel=1e-12)
        assert np.allclose(pin.origin, np.eye(4))  # at the joint: the pin's centre is on its axis

    def test_a_sphere(self):
        """A sphere (a solid the format is gaining) weighs 4/3 pi r^3 and turns as 2/5 m r^2 about any axis,
        and is drawn as a URDF sphere."""
        kb = SimpleNamespace(model=SimpleNamespace(objects={"BALL": SimpleNamespace(shape="sphere", radius=2.0)}))
        mass, tensor = export._solid_inertia(kb, "BALL", 0.01, 1000.0)
        assert mass == pytest.approx(1000.0 * 4 / 3 * math.pi * 0.02 ** 3)
        assert tensor == pytest.approx(np.eye(3) * 0.4 * mass * 0.02 ** 2)
        parent = ET.Element("visual")
        export._geometry(parent, kb, "BALL", 0.01)
        assert ET.tostring(parent, encoding="unicode") == '<visual><geometry><sphere radius="0.02" /></geometry></visual>'

    def test_a_solid_without_dimensions(self):
        kb = SimpleNamespace(model=SimpleNamespace(objects={"X": SimpleNamespace(shape="sphere", radius=None)}))
        with pytest.raises(ExportError, match="object X: expected a block with a size, a cylinder with radius"):
            export._solid_inertia(kb, "X", 1.0, 1.0)

    def test_centre_of_mass_is_the_body_centre(self):
        """The inertial frame sits where the visual one does: at the body's centroid, offset from the joint."""
        r = robot("hinge.yaml")
        assert np.allclose(r.links["LEAF2"].inertial.origin, r.links["LEAF2"].visuals[0].origin)
        assert np.allclose(r.links["LEAF2"].inertial.origin[:3, 3], [15, 0, 0])

    def test_default_density_is_water(self):
        r = robot("keyed.yaml", scale=0.001)
        assert r.links["BASE"].inertial.mass == pytest.approx(1000.0 * 0.04 * 0.04 * 0.02)

    @pytest.mark.parametrize("name", ALL_EXAMPLES)
    def test_every_link_is_physical(self, name):
        """Positive masses, symmetric positive definite tensors meeting the triangle inequality; none on world
        or a massless intermediate link."""
        r = Robot(urdf_text(load(name), 0.001))
        for link_name, link in r.links.items():
            if link_name not in r.body_links:
                assert link.inertial is None
                continue
            inertia = link.inertial.inertia
            assert link.inertial.mass > 0 and np.allclose(inertia, inertia.T)
            moments = np.linalg.eigvalsh(inertia)
            assert moments.min() > 0
            assert all(moments[i] <= moments[(i + 1) % 3] + moments[(i + 2) % 3] + 1e-15 for i in range(3))

    def test_scale_and_density_laws(self):
        """Mass goes as density x scale^3, inertia as density x scale^5 (here 3 against 1000, and 0.5)."""
        kb = load("gearbox.yaml")
        base, other = Robot(urdf_text(kb)), Robot(urdf_text(kb, 0.5, 3.0))
        for link in base.body_links:
            a, b = base.links[link].inertial, other.links[link].inertial
            assert b.mass == pytest.approx(a.mass * 3e-3 * 0.5 ** 3, rel=1e-12)
            assert b.inertia == pytest.approx(a.inertia * 3e-3 * 0.5 ** 5, rel=1e-12, abs=1e-300)

    @pytest.mark.parametrize("density", [0, -1, math.inf, math.nan])
    def test_bad_density(self, density):
        with pytest.raises(ExportError, match="expected a positive density"):
            urdf_text(load("fig05.yaml"), 1.0, density)

    @pytest.mark.parametrize("scale, density, mass", [(1.0, 1e306, "inf"), (1e-200, 1.0, "0")],
                             ids=["overflow", "underflow"])
    def test_a_mass_out_of_range(self, scale, density, mass):
        """A scale or density that takes a mass out of the floating-point range is refused, naming the body."""
        with pytest.raises(ExportError, match=rf"object B\d: its mass at a density of .* is {mass}: expected a positive"):
            urdf_text(load("fig05.yaml"), scale, density)

    @settings(max_examples=50, deadline=None)
    @given(size=st.tuples(*[st.floats(0.1, 10.0)] * 3), cut=st.floats(0.05, 0.95),
           rpy=st.tuples(*[st.floats(-3.0, 3.0)] * 3), at=st.tuples(*[st.floats(-5.0, 5.0)] * 3))
    def test_parallel_axis_theorem(self, size, cut, rpy, at):
        """A block cut in two across x, each half placed and turned with it, weighs and turns as the whole."""
        a, b, c = size
        R = transform_from_xyz_rpy((0, 0, 0), rpy)[:3, :3]
        whole2link = transform_from(R, np.asarray(at))
        halves = []
        for length, centre in ((cut * a, -a / 2 + cut * a / 2), ((1 - cut) * a, a / 2 - (1 - cut) * a / 2)):
            m = length * b * c
            halves.append((m, block_inertia(m, length, b, c), whole2link @ transform_from(np.eye(3), [centre, 0, 0])))
        m = a * b * c
        mass, centre, inertia = _inertial(halves)
        assert mass == pytest.approx(m) and np.allclose(centre, at, atol=1e-9)
        assert np.allclose(inertia, R @ block_inertia(m, a, b, c) @ R.T, atol=1e-9 * m * (a * a + b * b + c * c))


# ---------------------------------------------------------------------- joints that move as kr dof allows


def _motion(joint: yourdfpy.Joint, q) -> np.ndarray:
    """The joint's own motion at position ``q`` (planar: (u, v, angle)), in its frame."""
    kind = joint.type
    if kind in ("fixed", "floating"):
        return np.eye(4)
    a = np.asarray(joint.axis, dtype=float)
    m = np.eye(4)
    if kind == "prismatic":
        m[:3, 3] = q * a
    elif kind in ("continuous", "revolute"):
        m[:3, :3] = matrix_from_axis_angle(a, q)
    else:
        e1 = np.cross(a, [1.0, 0, 0] if abs(a[0]) < 0.9 else [0, 1.0, 0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(a, e1)
        m[:3, :3] = matrix_from_axis_angle(a, q[2])
        m[:3, 3] = q[0] * e1 + q[1] * e2
    return m


def moved_poses(r: Robot, q: dict) -> dict[str, np.ndarray]:
    """Every body link's body pose with joints at ``q`` (others at 0), mimic joints following theirs, from the
    joints as yourdfpy read them (its own kinematics have no planar joint, and index a mimic's joint wrongly
    past a floating one)."""
    values = dict(q)
    for name, joint in r.joints.items():
        if joint.mimic is not None and joint.mimic.joint in values:
            values[name] = joint.mimic.multiplier * values[joint.mimic.joint] + joint.mimic.offset
    frames: dict[str, np.ndarray] = {"world": np.eye(4)}

    def frame(link: str) -> np.ndarray:
        if link not in frames:
            joint = r.by_child[link]
            motion = _motion(joint, values[joint.name]) if joint.name in values else np.eye(4)
            frames[link] = frame(joint.parent) @ joint.origin @ motion
        return frames[link]

    return {link: frame(link) @ r.links[link].visuals[0].origin for link in r.body_links}


def relation_misses(kb: KnowledgeBase, rel: str, poses: dict[str, np.ndarray]) -> list[str]:
    net = kb.net
    kind = next(k for k in ("against", "thread", "fit") if net.isa(rel, k))
    first, second = (kb.model.feature(net.get1(rel, s)) for s in ("first", "second"))
    return check_relation(kind, place(first, poses[first.object]), place(second, poses[second.object]),
                          kb.model.tolerance, net.get1(rel, "pitch") if kind == "thread" else None)


def small_positions(r: Robot, joint: yourdfpy.Joint) -> list:
    kind = joint.type
    if kind == "prismatic":
        lower, upper = r.limits(joint)
        return [0.999 * lower, 0.5 * (lower + upper), 0.999 * upper]
    if kind == "continuous":
        return [1e-3, -0.5]
    return [(1e-3, -1e-3, 1e-3)]


def check_joint_motions(kb: KnowledgeBase) -> int:
    """Each joint moved alone keeps every relation of the assembly (the bodies it moves keep those among
    themselves, and kr dof's answer keeps those with the rest); past a prismatic limit one fails."""
    r = Robot(urdf_text(kb))
    contacts = [rel for rel in kb.relations() if not kb.net.isa(rel, "attached")]
    checked = 0
    for name, joint in r.joints.items():
        if joint.type in ("fixed", "floating") or joint.mimic is not None:
            continue
        moved = r.below(joint.child)
        rels = kb.dof(moved).relations
        # a face turned far about an off-centre axis may leave its partner, and a screw turned
        # far may run off its thread: those are turned a little only
        followed = any(j.mimic is not None and j.mimic.joint == name for j in r.joints.values())
        big_turn_ok = not followed and not any(kb.net.isa(rel, "against") for rel in rels)
        for q in small_positions(r, joint):
            if joint.type == "continuous" and abs(q) > 0.01 and not big_turn_ok:
                continue
            poses = moved_poses(r, {name: q})
            for rel in contacts:
                assert relation_misses(kb, rel, poses) == [], (name, q, rel)
            checked += 1
        if joint.type == "prismatic":
            for end, sign in zip(r.limits(joint), (-1.0, 1.0), strict=True):
                past = end + sign * 0.01 * max(1.0, abs(end))
                poses = moved_poses(r, {name: past})
                assert any(relation_misses(kb, rel, poses) for rel in rels), (name, past)
    return checked


class TestJointMotions:
    """A joint's motion is what kr dof allows: moving it keeps every relation, within its limits."""

    @pytest.mark.parametrize("name", ALL_EXAMPLES)
    def test_examples(self, name):
        check_joint_motions(load(name))

    @pytest.mark.parametrize("name", BUILT)
    def test_built_examples(self, name):
        check_joint_motions(built(name))

    def test_something_is_checked(self):
        """The nut's turn (its slide follows), the top plate's and the shank's, each a little (faces in contact)."""
        assert check_joint_motions(load("bolted-joint-nut.yaml")) == 3
        assert check_joint_motions(load("drawer.yaml")) == 3  # the slide at both ends and midway

    @settings(max_examples=30, deadline=None)
    @given(data=st.data())
    def test_generated(self, data):
        kb = KnowledgeBase(parse_assembly(data.draw(peg_assemblies())))
        r = Robot(urdf_text(kb))
        for body in kb.model.objects:
            if not kb.model.objects[body].is_assembly:
                assert np.allclose(r.body2world(body), kb.pose(body), atol=1e-9)
        check_joints_against_kr_dof(kb, r)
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
