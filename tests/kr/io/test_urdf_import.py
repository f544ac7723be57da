"""A URDF robot converted to an assembly document: poses composed down the tree (checked against yourdfpy's
forward kinematics), units, each joint type's relation, placeholders, names mended, comments that stay comments."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml
import yourdfpy
from hypothesis import example, given, settings
from hypothesis import strategies as st

from kr.errors import ExportError, LoadError
from kr.geometry.formatting import rounded
from kr.geometry.transforms import transform_from_xyz_rpy
from kr.io.urdf.convert import import_robot, import_urdf, object_name, unit_of
from kr.io.urdf.robot import parse_robot
from kr.model.loader import parse_assembly
from tests.conftest import EXAMPLES

ROBOTS = sorted((EXAMPLES / "urdf").glob("*.urdf"))


def imported(text: str, scale: float = 1000.0):
    return import_robot(parse_robot(text.encode("utf-8"), "t.urdf", scale), scale)


def pose_of(obj: dict) -> np.ndarray:
    pose = obj.get("pose", {})
    return transform_from_xyz_rpy(pose.get("xyz", (0, 0, 0)), np.radians(pose.get("rpy", (0, 0, 0))))


def robot(links: str, joints: str = "", name: str = "t") -> str:
    return f'<robot name="{name}">\n{links}\n{joints}\n</robot>\n'


BOX = '<visual><geometry><box size="0.1 0.2 0.3"/></geometry></visual>'


def joint(name: str, kind: str, parent: str, child: str, extra: str = "") -> str:
    return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>{extra}'
            "</joint>")


def solid_origin(link: yourdfpy.Link, imported_link) -> np.ndarray:
    """Where yourdfpy says the solid the import chose lies in its link: its first visual's, its first
    collision's, a mesh's, or the link's own frame."""
    if imported_link.source == "placeholder":
        held = [g for g in link.visuals + link.collisions if g.geometry.mesh is not None]
    else:
        held = link.visuals if imported_link.source == "visual" else link.collisions
    origin = held[0].origin if held else None
    return np.eye(4) if origin is None else origin


class TestPoses:
    """Each object's pose is its link's frame at the joints' zeros times its solid's origin, as yourdfpy finds it."""

    @pytest.mark.parametrize("path", ROBOTS, ids=lambda p: p.stem)
    def test_against_yourdfpy(self, path):
        urdf = yourdfpy.URDF.load(str(path), build_scene_graph=True, load_meshes=False)
        result = import_urdf(path)
        objects = result.document["objects"]
        for link in result.links:
            expected = urdf.get_transform(link.link, urdf.base_link) @ solid_origin(urdf.link_map[link.link], link)
            expected[:3, 3] *= 1000.0
            np.testing.assert_allclose(pose_of(objects[link.object]), expected, atol=1e-6, err_msg=link.link)

    def test_origin_and_axis_in_the_parent_objects_frame(self):
        """A parent whose solid is offset and turned: the joint's origin and axis are read in the solid's frame."""
        text = robot('<link name="a"><visual><origin xyz="0 0 0.5" rpy="0 0 1.5707963267948966"/>'
                     '<geometry><box size="1 1 1"/></geometry></visual></link><link name="b"/>',
                     joint("j", "continuous", "a", "b", '<origin xyz="0.2 0 0.1"/><axis xyz="1 0 0"/>'))
        result = imported(text)
        spec = result.document["relations"][0]["joint"]
        parent = pose_of(result.document["objects"]["a"])
        world_origin = parent[:3, :3] @ spec["origin"] + parent[:3, 3]
        np.testing.assert_allclose(world_origin, [200, 0, 100], atol=1e-9)
        np.testing.assert_allclose(parent[:3, :3] @ spec["axis"], [1, 0, 0], atol=1e-12)
        assert spec["origin"] == [0, -200, -400] and spec["axis"] == [0, -1, 0]

    def test_a_child_under_a_turned_joint(self):
        """A joint's origin turns everything below it: the grandchild is placed through both origins."""
        text = robot(f'<link name="a"/><link name="b"/><link name="c">{BOX}</link>',
                     joint("j", "fixed", "a", "b", '<origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/>')
                     + joint("k", "fixed", "b", "c", '<origin xyz="1 0 0"/>'))
        objects = imported(text, 1.0).document["objects"]
        np.testing.assert_allclose(pose_of(objects["c"])[:3, 3], [1, 1, 0], atol=1e-12)
        assert objects["c"]["pose"]["rpy"] == [0, 0, 90]

    def test_an_angle_past_a_turn(self):
        """An origin's angle a hair past a whole turn (-2 pi written long) is an angle like any other."""
        text = robot(f'<link name="a"/><link name="b">{BOX}</link>',
                     joint("j", "fixed", "a", "b", '<origin rpy="0 0 -6.2831853072"/>'))
        yaw = imported(text).document["objects"]["b"]["pose"]["rpy"][2]
        assert abs(yaw - math.degrees(2 * math.pi - 6.2831853072)) < 1e-12

    def test_root_stationary_at_the_origin(self):
        objects = imported(robot(f'<link name="a">{BOX}</link>')).document["objects"]
        assert objects == {"a": {"shape": "block", "size": [100, 200, 300], "stationary": True}}

    def test_zero_outside_the_limits(self):
        """Limits that leave out zero: the joint is posed at the nearer one, and its value says so."""
        text = robot(f'<link name="a"/><link name="b">{BOX}</link>',
                     joint("j", "prismatic", "a", "b", '<axis xyz="0 0 1"/><limit lower="0.01" upper="0.02"/>'))
        result = imported(text)
        assert result.document["relations"][0]["joint"]["value"] == 10
        assert result.document["objects"]["b"]["pose"] == {"xyz": [0, 0, 10]}
        assert any("its limits leave out zero; posed at 10, the nearer limit" in note for note in result.notes)
        turned = imported(robot(f'<link name="a"/><link name="b">{BOX}</link>',
                                joint("j", "revolute", "a", "b",
                                      '<axis xyz="0 0 1"/><limit lower="-2" upper="-1.5707963267948966"/>')))
        assert turned.document["relations"][0]["joint"]["value"] == -90
        assert turned.document["objects"]["b"]["pose"] == {"rpy": [0, 0, -90]}


    def test_a_pose_composed_beyond_the_coordinates_is_refused(self):
        """Each origin within range, their sum down the chain beyond it: refused at the link, not written."""
        links = "".join(f'<link name="l{i}">{BOX}</link>' for i in range(3))
        joints = "".join(joint(f"j{i}", "fixed", f"l{i - 1}", f"l{i}", '<origin xyz="6e5 0 0"/>') for i in (1, 2))
        with pytest.raises(LoadError, match=r"t.urdf:2:\d+: expected the pose of link 'l2', composed down the tree, "
                                            r"to be within a coordinate from -1e9 to 1e9 in the file's unit, got "
                                            r"\(1200000000, 0, 0\)"):
            imported(robot(links, joints))


class TestJoints:
    """Each URDF joint type becomes the relation the joint spec names, limits converted."""

    def relation(self, kind: str, extra: str, scale: float = 1000.0):
        result = imported(robot('<link name="a"/><link name="b"/>', joint("j", kind, "a", "b", extra)), scale)
        return result, result.document.get("relations", [])

    def test_revolute_limits_in_degrees(self):
        _, relations = self.relation("revolute", '<axis xyz="0 0 2"/><limit lower="-3.141592653589793" upper="0.5"/>')
        assert relations == [{"joint": {"kind": "revolute", "name": "j", "bodies": ["a", "b"], "origin": [0, 0, 0],
                                        "axis": [0, 0, 1], "limits": [-180, rounded(math.degrees(0.5))]}}]

    def test_continuous_is_a_revolute_without_limits(self):
        _, relations = self.relation("continuous", '<axis xyz="0 1 0"/>')
        assert relations == [{"joint": {"kind": "revolute", "name": "j", "bodies": ["a", "b"], "origin": [0, 0, 0],
                                        "axis": [0, 1, 0]}}]

    @pytest.mark.parametrize("scale, limits", [(1000.0, [-10, 250]), (1.0, [-0.01, 0.25])], ids=["mm", "m"])
    def test_prismatic_limits_scaled(self, scale, limits):
        _, relations = self.relation("prismatic", '<origin xyz="0.1 0 0"/><axis xyz="1 0 0"/>'
                                                  '<limit lower="-0.01" upper="0.25"/>', scale)
        assert relations[0]["joint"]["limits"] == limits
        assert relations[0]["joint"]["origin"] == [100 if scale == 1000.0 else 0.1, 0, 0]

    def test_planar_takes_the_axis_as_its_normal(self):
        _, relations = self.relation("planar", '<axis xyz="0 0 1"/>')
        assert relations == [{"joint": {"kind": "planar", "name": "j", "bodies": ["a", "b"], "origin": [0, 0, 0],
                                        "axis": [0, 0, 1]}}]

    def test_fixed(self):
        _, relations = self.relation("fixed", '<origin xyz="0 0 1"/>')
        assert relations == [{"joint": {"kind": "fixed", "name": "j", "bodies": ["a", "b"]}}]

    def test_floating_gives_no_relation(self):
        result, relations = self.relation("floating", '<origin xyz="0 0 1"/>')
        assert relations == [] and "relations" not in result.document
        assert result.joints[0].kind is None
        assert "joint 'j' (floating): no relation; b moves freely" in result.notes[-1]
        assert "# URDF joint 'j' (floating): no relation" in result.text

    def test_ignored_elements_are_noted(self):
        result, _ = self.relation("revolute", '<axis xyz="0 0 1"/><limit/><mimic joint="x"/>')
        assert result.notes[-1] == ('not imported: <joint name="j">: <mimic> (kr has no coupling of one joint '
                                    "to another)")


class TestLinks:
    """A link's solid: its visual's primitive, else its collision's, else a placeholder, noted."""

    def test_collision_when_the_visual_is_a_mesh(self):
        text = robot('<link name="a"><visual><geometry><mesh filename="a.stl"/></geometry></visual>'
                     '<collision><geometry><cylinder radius="0.01" length="0.02"/></geometry></collision></link>')
        result = imported(text)
        assert result.document["objects"]["a"]["shape"] == "cylinder" and result.links[0].source == "collision"
        assert result.placeholders == ()
        assert "link 'a': its visual is a mesh (a.stl); its solid is its collision's cylinder" in result.notes

    def test_placeholder_at_the_meshs_origin(self):
        text = robot('<link name="a"><visual><origin xyz="0.1 0 0"/><geometry><mesh filename="a.stl"/></geometry>'
                     "</visual></link>")
        result = imported(text)
        assert result.document["objects"]["a"] == {"shape": "block", "size": [10, 10, 10],
                                                   "pose": {"xyz": [100, 0, 0]}, "stationary": True}
        assert result.placeholders == ("a",)
        assert "  # placeholder: a mesh (a.stl); a block 10 a side stands in\n  a:\n" in result.text

    def test_more_visuals_are_attached_objects(self):
        result = imported(robot(f'<link name="a">{BOX}{BOX}</link>'))
        assert result.notes == ("link 'a': 1 more visual as 1 object attached to a: a_visual_2 (a body is one solid)",)
        assert result.document["relations"] == [{"attached": ["a", "a_visual_2"]}]
        assert result.links[0].extras == ("a_visual_2",)

    def test_inertials_noted(self):
        result = imported(robot(f'<link name="a">{BOX}<inertial><mass value="1"/></inertial></link>'))
        assert result.notes == ("not imported: <inertial> of 1 link (kr export estimates masses from the solids)",)

    def test_sphere(self):
        result = imported(robot('<link name="a"><visual><geometry><sphere radius="0.05"/></geometry></visual>'
                                "</link>"))
        assert result.document["objects"]["a"] == {"shape": "sphere", "radius": 50, "stationary": True}


class TestNames:
    """Names kr cannot take are mended, uniquely, and said so."""

    def test_object_name(self):
        taken: set[str] = set()
        assert [object_name(n, taken) for n in ("arm/link 1", "arm_link_1", "", "ok-name")] == \
            ["arm_link_1", "arm_link_1_2", "link", "ok-name"]

    def test_long_names_stay_within_the_bound(self):
        taken: set[str] = set()
        names = [object_name("x" * 300, taken) for _ in range(3)]
        assert all(len(n) <= 128 for n in names) and len(set(names)) == 3

    def test_renamed_link_is_commented_and_joined(self):
        text = robot('<link name="base link"/><link name="b.1"/>', joint("j", "fixed", "base link", "b.1"))
        result = imported(text)
        assert list(result.document["objects"]) == ["base_link", "b_1"]
        assert result.document["relations"][0]["joint"]["bodies"] == ["base_link", "b_1"]
        assert "  # URDF link 'base link'\n" in result.text

    def test_a_valid_name_keeps_itself(self):
        """A link whose name kr takes keeps it, even when an earlier link's mended name would have been the same."""
        text = robot('<link name="a b"/><link name="a_b"/>', joint("j", "fixed", "a b", "a_b"))
        assert list(imported(text).document["objects"]) == ["a_b_2", "a_b"]

    def test_names_yaml_would_read_as_other_values(self):
        """Links called true, 7, null, 1e3 and on stay those names: the file loads them as names, not values."""
        names = ["true", "7", "null", "1e3", "on"]
        links = "".join(f'<link name="{n}"/>' for n in names)
        joints = "".join(joint(f"j{i}", "fixed", a, b) for i, (a, b) in enumerate(zip(names, names[1:], strict=False)))
        result = imported(robot(links, joints, name="007"))
        model = parse_assembly(result.text, "t.yaml")
        assert list(model.roots) == names and model.name == "007"
        assert [(r.first, r.second) for r in model.relations] == list(zip(names, names[1:], strict=False))

    def test_a_line_break_in_a_name_cannot_end_a_comment(self):
        """A name with a line break (an XML character reference) stays inside its comment."""
        text = robot('<link name="a&#10;objects: {}"/>', name="r&#10;x")
        result = imported(text)
        assert yaml.safe_load(result.text) == result.document
        assert all(line.startswith("#") for line in result.text.splitlines()[:3])


class TestUnits:
    def test_unit_words(self):
        assert (unit_of(1000), unit_of(1), unit_of(100), unit_of(25.4)) == ("mm", "m", "cm", "1/25.4 m")

    @pytest.mark.parametrize("scale", [0.0, -1.0, math.inf, math.nan])
    def test_scale_must_be_positive(self, scale):
        with pytest.raises(ExportError, match="expected a positive scale"):
            import_urdf(ROBOTS[0], scale)


#: The joint types a random tree draws from unless told.
TREE_JOINTS = ("revolute", "continuous", "prismatic", "fixed", "planar")


@st.composite
def trees(draw, kinds: tuple[str, ...] = TREE_JOINTS):
    """A random URDF tree: links with random primitives or none, joints of the types ``kinds``."""
    n = draw(st.integers(1, 8))
    shapes = ['<visual><geometry><box size="0.1 0.2 0.05"/></geometry></visual>',
              '<visual><origin xyz="0 0 0.05" rpy="0.3 0 0"/><geometry><cylinder radius="0.02" length="0.1"/>'
              "</geometry></visual>",
              '<collision><geometry><sphere radius="0.03"/></geometry></collision>', ""]
    links = "".join(f'<link name="l{i}">{draw(st.sampled_from(shapes))}</link>' for i in range(n))
    coordinate = st.floats(-1, 1, allow_nan=False).map(lambda x: round(x, 3))
    angle = st.floats(-3.14, 3.14, allow_nan=False).map(lambda x: round(x, 3))
    joints = []
    for i in range(1, n):
        parent = draw(st.integers(0, i - 1))
        kind = draw(st.sampled_from(kinds))
        xyz = " ".join(str(draw(coordinate)) for _ in range(3))
        rpy = " ".join(str(draw(angle)) for _ in range(3))
        extra = f'<origin xyz="{xyz}" rpy="{rpy}"/>'
        if kind not in ("fixed", "floating"):
            extra += f'<axis xyz="{draw(coordinate)} {draw(coordinate)} 1"/>'
        if kind in ("revolute", "prismatic"):
            lower, upper = sorted((draw(coordinate), draw(coordinate)))
            extra += f'<limit lower="{lower}" upper="{upper}"/>'
        joints.append(joint(f"j{i}", kind, f"l{parent}", f"l{i}", extra))
    return robot(links, "".join(joints))


@settings(max_examples=40, deadline=None)
@given(trees((*TREE_JOINTS, "floating")))
@example(robot('<link name="l0"/><link name="l1"/>', joint("j1", "floating", "l0", "l1")))  # no relation at all
def test_every_link_an_object_every_joint_a_relation(text):
    """Whatever the tree: the text is the document with comments and loads, every link is an object, every joint a relation
    between the objects of its links, and the limits hold the value the file's poses are at."""
    result = imported(text)
    assert yaml.safe_load(result.text) == result.document
    model = parse_assembly(result.text, "t.yaml")
    assert list(model.roots) == [link.name for link in result.robot.links]
    assert list(result.document["objects"]) == [link.name for link in result.robot.links]
    relations = result.document.get("relations", [])
    assert [tuple(r["joint"]["bodies"]) for r in relations] == \
        [(j.parent, j.child) for j in result.robot.joints if j.type != "floating"]
    for relation in relations:
        spec = relation["joint"]
        if "limits" in spec:
            assert spec["limits"][0] <= spec.get("value", 0) <= spec["limits"][1]
