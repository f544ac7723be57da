"""``kr import`` through click's runner: the file on stdout or -o, notes on stderr, --json, and every kind of
bad URDF refused with exit 2 at its element's FILE:LINE:COL, nothing written."""

from __future__ import annotations

import json
import re

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kr.io.urdf.xml_tree import MAX_BYTES, MAX_ELEMENTS
from tests.cli.conftest import run
from tests.cli.test_main import imported_by, within
from tests.conftest import EXAMPLES

ARM = str(EXAMPLES / "urdf" / "arm.urdf")
BASE = str(EXAMPLES / "urdf" / "mobile_base.urdf")

#: A robot of two links and one joint; each bad case below breaks one thing in a copy of it.
GOOD = """\
<robot name="r">
  <link name="a"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
  <link name="b"/>
  <joint name="j" type="revolute">
    <parent link="a"/><child link="b"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1"/>
  </joint>
</robot>
"""

#: (id, URDF text or bytes, the place "LINE:COL", a pattern the message matches).
BAD = [
    ("not-xml", "<robot name='r'><link name='a'></robot>", "1:34", r"expected well-formed XML, got mismatched tag"),
    ("empty", "", "1:1", r"expected well-formed XML, got no element found"),
    ("not-utf8", b"<robot name='\xff'/>", "1:14", r"expected well-formed XML, got not well-formed"),
    ("no-robot", "<model name='r'><link name='a'/></model>", "1:1", r"expected the root element to be <robot>, "
                                                                     r"got <model>"),
    ("doctype", "<?xml version='1.0'?>\n  <!DOCTYPE robot SYSTEM 'robot.dtd'>\n<robot name='r'><link name='a'/></robot>",
     "2:3", r"expected a URDF without a document type declaration \(<!DOCTYPE robot ...>\): kr reads no DTD and "
            r"expands no entity"),
    ("billion-laughs", "<!DOCTYPE robot [<!ENTITY a 'aaaaaaaaaa'><!ENTITY b '&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;'>\n"
                       "<!ENTITY c '&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;'>]>\n<robot name='&c;'><link name='a'/></robot>",
     "1:1", r"expected a URDF without a document type declaration"),
    ("entity", "<robot name='r'><link name='&big;'/></robot>", "1:", r"got undefined entity"),
    ("no-link", "<robot name='r'/>", "1:1", r"expected at least one <link>"),
    ("no-name", "<robot><link name='a'/></robot>", "1:1", r"missing attribute 'name' in <robot>"),
    ("link-twice", GOOD.replace('<link name="b"/>', '<link name="a"/>'), "3:3",
     r"link 'a' is named twice \(first at .*:2:3\)"),
    ("unknown-type", GOOD.replace('type="revolute"', 'type="ball"'), "4:3",
     r"expected the type of <joint name=\"j\"> to be one of revolute, continuous, prismatic, fixed, floating, "
     r"planar, got 'ball'"),
    ("missing-axis", GOOD.replace('<axis xyz="0 0 1"/>', ""), "4:3",
     r"missing <axis> in <joint name=\"j\"> \(revolute\): kr takes no default axis"),
    ("missing-axis-prismatic", GOOD.replace('<axis xyz="0 0 1"/>', "").replace("revolute", "prismatic"), "4:3",
     r"missing <axis> in <joint name=\"j\"> \(prismatic\)"),
    ("zero-axis", GOOD.replace('xyz="0 0 1"', 'xyz="0 0 0"'), "6:5", r"expected a direction in <axis> .* \(zero\)"),
    ("unknown-link", GOOD.replace('<child link="b"/>', '<child link="c"/>'), "4:3",
     r"joint 'j' names the link 'c', which the robot does not have"),
    ("no-root", GOOD.replace('<parent link="a"/><child link="b"/>', '<parent link="b"/><child link="a"/>')
     .replace("</robot>", '<joint name="k" type="fixed"><parent link="a"/><child link="b"/></joint>\n</robot>'),
     "1:1", r"no root link in <robot name=\"r\">: every link is a joint's child \(a loop: 'k' \(a to b\) -> "
            r"'j' \(b to a\)\)"),
    ("two-roots", GOOD.replace('<link name="b"/>', '<link name="b"/><link name="c"/>'), "3:19",
     r"expected one root link .* got 2: 'a' \(at .*:2:3\), 'c' \(at .*:3:19\)"),
    ("loop", GOOD.replace('<link name="b"/>', '<link name="b"/><link name="c"/><link name="d"/>')
     .replace("</robot>", '<joint name="k" type="fixed"><parent link="c"/><child link="d"/></joint>\n'
                          '<joint name="l" type="fixed"><parent link="d"/><child link="c"/></joint>\n</robot>'),
     "9:1", r"the joints 'k' \(c to d\) -> 'l' \(d to c\) make a loop, which no root reaches"),
    ("self-loop", GOOD.replace('<child link="b"/>', '<child link="a"/>'), "4:3", r"joint 'j' joins the link 'a' to itself"),
    ("two-parents", GOOD.replace("</robot>", '<joint name="k" type="fixed"><parent link="a"/><child link="b"/>'
                                             '</joint>\n</robot>'), "9:1",
     r"link 'b' has two parents: joint 'j' \(at .*:4:3\) and joint 'k'"),
    ("not-a-number", GOOD.replace('lower="-1"', 'lower="-1rad"'), "7:5",
     r"expected lower='-1rad' in <limit> of joint 'j' to be a number separated by blanks"),
    ("nan", GOOD.replace('lower="-1"', 'lower="nan"'), "7:5", r"expected lower='nan'"),
    ("three-numbers", GOOD.replace('size="0.1 0.1 0.1"', 'size="0.1 0.1"'), "2:36",
     r"expected size='0.1 0.1' in <box> of the visual of link 'a' to be 3 numbers"),
    ("zero-size", GOOD.replace('size="0.1 0.1 0.1"', 'size="0.1 0 0.1"'), "2:36",
     r"expected size\[1\] in <box> of the visual of link 'a' to be a length from 1e-9 to 1e9 "
     r"\(0 m is 0 in the file\), got 0"),
    ("huge-origin", GOOD.replace('<parent link="a"/>', '<origin xyz="2e6 0 0"/><parent link="a"/>'), "5:5",
     r"expected xyz\[0\] in <origin> of joint 'j' to be a coordinate from -1e9 to 1e9 \(2e6 m is 2000000000 in "
     r"the file\), got 2e6"),
    ("rpy-past-100-turns", GOOD.replace('<parent link="a"/>', '<origin rpy="0 0 700"/><parent link="a"/>'), "5:5",
     r"expected rpy\[2\] in <origin> of joint 'j' to be an angle from -36000 to 36000 degrees \(100 turns\) "
     r"\(700 rad is 40107.04565916 in the file\), got 700"),
    ("limit-reversed", GOOD.replace('lower="-1" upper="1"', 'lower="1" upper="-1"'), "7:5",
     r"expected lower <= upper in <limit> of <joint name=\"j\">, got lower=1 and upper=-1"),
    ("no-limit", GOOD.replace('<limit lower="-1" upper="1"/>', ""), "4:3",
     r"missing <limit> in <joint name=\"j\"> \(revolute\): URDF requires one"),
    ("capsule", GOOD.replace('<box size="0.1 0.1 0.1"/>', '<capsule radius="1" length="2"/>'), "2:26",
     r"expected one of <box>, <cylinder>, <sphere>, <mesh> in <geometry> of the visual of link 'a', got <capsule>"),
    ("no-child", GOOD.replace('<child link="b"/>', ""), "4:3", r"missing <child> in <joint name=\"j\">"),
    ("xacro", GOOD.replace('<link name="b"/>', '<link name="b"/><xacro:macro name="m"/>'), "3:19",
     r"expected URDF, got the xacro element <xacro:macro>: expand the file first"),
]


def _bad_cases():
    for case_id, text, place, pattern in BAD:
        data = text if isinstance(text, bytes) else text.encode("utf-8")
        yield pytest.param(data, place, pattern, id=case_id)


class TestBadURDF:
    """Each kind of bad URDF: exit 2, one located error line at least, no traceback, nothing written."""

    @pytest.mark.parametrize("data, place, pattern", list(_bad_cases()))
    def test_refused_at_its_place(self, tmp_path, data, place, pattern):
        robot = tmp_path / "bad.urdf"
        robot.write_bytes(data)
        out = tmp_path / "out.yaml"
        result = run("import", str(robot), "-o", str(out))
        assert result.exit_code == 2, result.output
        assert result.exception is None or isinstance(result.exception, SystemExit)
        errors = [line for line in result.stderr.splitlines() if line.startswith("error: ")]
        assert errors, result.stderr
        expected = re.compile(rf"error: {re.escape(str(robot))}:{re.escape(place)}\d*:? ?.*{pattern}"
                              if place.endswith(":") else rf"error: {re.escape(str(robot))}:{place}: {pattern}")
        assert any(expected.match(line) for line in errors), errors
        assert not out.exists()

    def test_every_problem_is_listed(self, tmp_path):
        """Problems in several elements are all reported, in file order."""
        robot = tmp_path / "bad.urdf"
        robot.write_text(GOOD.replace('size="0.1 0.1 0.1"', 'size="0 0.1 0.1"').replace('<axis xyz="0 0 1"/>', ""))
        result = run("import", str(robot))
        assert result.exit_code == 2
        errors = [line for line in result.stderr.splitlines() if line.startswith("error: ")]
        assert [e.split(":")[2] for e in errors] == ["2", "4"], errors

    def test_too_large(self, tmp_path):
        """A file past the size bound is refused unread."""
        robot = tmp_path / "big.urdf"
        robot.write_bytes(b"<robot name='r'>" + b" " * MAX_BYTES + b"</robot>")
        result = run("import", str(robot))
        assert result.exit_code == 2
        assert result.stderr.startswith(f"error: {robot}: expected a URDF file of at most {MAX_BYTES} bytes")

    def test_too_many_elements(self, tmp_path):
        """A file of more elements than the bound is refused at the first one past it."""
        robot = tmp_path / "many.urdf"
        robot.write_bytes(b"<robot name='r'>\n" + b"<a/>" * MAX_ELEMENTS + b"</robot>")
        result = run("import", str(robot))
        assert result.exit_code == 2
        place = f"2:{4 * (MAX_ELEMENTS - 1) + 1}"
        assert result.stderr == f"error: {robot}:{place}: expected at most {MAX_ELEMENTS} XML elements in a URDF, " \
                                "got more\n"

    def test_the_output_may_not_be_the_robot(self, tmp_path):
        """-o naming the URDF read (by another path too) is a usage error, before any work: the robot is kept."""
        robot = tmp_path / "robot.urdf"
        robot.write_text(GOOD)
        for same in (str(robot), str(tmp_path / "." / "robot.urdf")):
            result = run("import", str(robot), "-o", same)
            assert result.exit_code == 2
            assert "names the URDF file read" in result.stderr
            assert robot.read_text() == GOOD

    def test_missing_file(self, tmp_path):
        result = run("import", str(tmp_path / "none.urdf"))
        assert result.exit_code == 2
        assert result.stderr.startswith(f"error: {tmp_path / 'none.urdf'}: No such file")

    def test_json_error_document(self, tmp_path):
        """With --json a refused import prints the error document, its place in fields."""
        robot = tmp_path / "bad.urdf"
        robot.write_text(GOOD.replace('type="revolute"', 'type="ball"'))
        result = run("import", str(robot), "--json")
        assert result.exit_code == 2
        document = json.loads(result.stdout)
        problem = document["errors"][0]
        assert (problem["file"], problem["line"], problem["column"]) == (str(robot), 4, 3)

    @pytest.mark.parametrize("scale", ["0", "-1", "x"])
    def test_bad_scale_is_a_usage_error(self, scale):
        result = run("import", ARM, "--scale", scale)
        assert result.exit_code == 2
        assert "--scale" in result.stderr

    @pytest.mark.parametrize("scale", ["inf", "nan"])
    def test_scale_not_finite(self, scale):
        result = run("import", ARM, "--scale", scale)
        assert result.exit_code == 2 and "Traceback" not in result.output
        assert result.stderr.startswith("error: ")

    def test_unwritable_output(self, tmp_path):
        result = run("import", ARM, "-o", str(tmp_path / "none" / "arm.yaml"))
        assert result.exit_code == 2
        assert "not written" in result.stderr


class TestOutput:
    """The assembly file on stdout or in OUT, the notes on stderr, the summary, --json."""

    def test_stdout_is_the_file(self):
        result = run("import", ARM)
        assert result.exit_code == 0, result.output
        document = yaml.safe_load(result.stdout)
        assert document["assembly"] == "arm" and len(document["objects"]) == 12
        assert result.stdout.startswith("# arm: imported by kr from")
        assert "# units: mm (URDF's metres x 1000); angles in degrees" in result.stdout

    def test_notes_on_stderr(self):
        result = run("import", ARM)
        notes = result.stderr.splitlines()
        assert f"note: {ARM}: link 'tool0': no geometry; a placeholder block 10 a side stands in for it" in notes
        assert any("camera_link': a mesh (package://arm_description/meshes/camera.stl)" in n for n in notes)

    def test_written_with_a_summary(self, tmp_path):
        out = tmp_path / "base.yaml"
        result = run("import", BASE, "-o", str(out))
        assert result.exit_code == 0, result.output
        assert result.stdout.splitlines() == [
            f"{BASE}: imported robot 'mobile_base' in mm: 8 links as objects (2 placeholders), 7 joints as 7 "
            "relations (4 continuous, 3 fixed); root base_footprint stationary",
            f"written: {out}",
        ]
        assert out.read_text() == run("import", BASE).stdout

    def test_scale_one_keeps_metres(self):
        result = run("import", BASE, "--scale", "1")
        document = yaml.safe_load(result.stdout)
        assert document["objects"]["chassis"]["size"] == [0.5, 0.36, 0.12]
        assert "# units: m (URDF's metres x 1)" in result.stdout

    def test_json(self, tmp_path):
        result = run("import", ARM, "--json")
        assert result.exit_code == 0
        document = json.loads(result.stdout)
        assert document["robot"] == "arm" and document["root"] == "base_link" and document["output"] is None
        assert yaml.safe_load(document["text"])["assembly"] == "arm"
        links = {link["link"]: link for link in document["links"]}
        assert links["tool0"]["source"] == "placeholder" and links["tool0"]["placeholder"] == "no geometry"
        joints = {joint["joint"]: joint for joint in document["joints"]}
        assert joints["elbow"] == {"joint": "elbow", "type": "revolute", "kind": "revolute",
                                   "bodies": ["upper_arm_link", "forearm_link"]}
        out = tmp_path / "arm.yaml"
        written = json.loads(run("import", ARM, "--json", "-o", str(out)).stdout)
        assert written["output"] == str(out) and written["text"] is None and out.exists()


def test_imports_only_what_it_uses(tmp_path):
    """``kr import`` parses with expat: no xml.sax or xml.dom (nor the urllib, http and ssl they pull in), no
    knowledge base, drivers, export or plotting. (ElementTree comes with networkx, for every command.)"""
    modules = imported_by("import", ARM, "-o", str(tmp_path / "arm.yaml"))
    assert "xml.parsers.expat" in modules
    assert within(modules, ("xml.sax", "xml.dom", "urllib.request", "http", "ssl", "kr.kb", "kr.motion",
                            "kr.io.export", "kr.io.plot", "cli.export_cmd")) == []


@st.composite
def damaged(draw):
    """The arm's URDF with a few of its characters replaced, deleted or repeated, or cut short."""
    text = bytearray((EXAMPLES / "urdf" / "arm.urdf").read_bytes())
    for _ in range(draw(st.integers(1, 4))):
        at = draw(st.integers(0, len(text) - 1))
        how = draw(st.sampled_from(["replace", "delete", "repeat", "cut"]))
        if how == "replace":
            text[at] = draw(st.sampled_from(b'<>/"= -.e0123x&;\xff'))
        elif how == "delete":
            del text[at]
        elif how == "repeat":
            text[at:at] = text[at:at + draw(st.integers(1, 40))]
        else:
            del text[at:]
            break
    return bytes(text)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=damaged())
def test_a_damaged_urdf_is_imported_or_refused_never_a_traceback(tmp_path, data):
    """Whatever the damage: exit 0 with a file that loads, or exit 2 with located error lines and no file."""
    robot = tmp_path / "arm.urdf"
    robot.write_bytes(data)
    out = tmp_path / "arm.yaml"
    out.unlink(missing_ok=True)
    result = run("import", str(robot), "-o", str(out))
    assert result.exit_code in (0, 2), result.output
    assert result.exception is None or isinstance(result.exception, SystemExit), result.exception
    if result.exit_code == 0:
        assert run("check", str(out)).exit_code == 0
    else:
        errors = [line for line in result.stderr.splitlines() if line.startswith("error: ")]
        assert errors and all(line.startswith(f"error: {robot}:") for line in errors), errors
        assert not out.exists()


@pytest.mark.parametrize("limit, missing", [('<limit upper="1"/>', "lower"), ('<limit lower="-1"/>', "upper"),
                                            ("<limit/>", "lower and no upper")])
def test_a_limit_left_to_urdfs_default_is_said(tmp_path, limit, missing):
    """URDF takes a missing lower or upper as 0 (a joint that may not turn at all): taken, and said."""
    path = tmp_path / "r.urdf"
    path.write_text(GOOD.replace('<limit lower="-1" upper="1"/>', limit), encoding="utf-8")
    result = run("import", str(path), "-o", str(tmp_path / "r.yaml"))
    assert result.exit_code == 0, result.output
    assert f"note: {path}: joint 'j': its <limit> gives no {missing}; URDF's default 0 taken" in result.stderr
    assert "its <limit> gives" not in run("import", ARM).stderr


MANY = """\
<robot name="r">
  <link name="base"><visual><geometry><box size="0.2 0.2 0.02"/></geometry></visual></link>
  <link name="arm">
    <visual><origin xyz="0.05 0 0"/><geometry><box size="0.1 0.02 0.02"/></geometry></visual>
    <visual><origin xyz="0.1 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.015" length="0.03"/>
    </geometry></visual>
    <visual><geometry><mesh filename="arm.stl"/></geometry></visual>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="arm"/><origin xyz="0 0 0.05"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1"/>
  </joint>
</robot>
"""


def test_a_links_further_visuals_are_objects_attached_to_it(tmp_path):
    """Each further box, cylinder or sphere is an object where URDF puts it, attached: the link moves as one."""
    import numpy as np
    import yourdfpy

    path, out = tmp_path / "r.urdf", tmp_path / "r.yaml"
    path.write_text(MANY, encoding="utf-8")
    result = run("import", str(path), "-o", str(out), "--scale", "1")
    assert result.exit_code == 0, result.output
    assert "2 links as 3 objects (1 further solid, attached to its link)" in result.stdout
    assert f"note: {path}: link 'arm': 1 more visual as 1 object attached to arm: arm_visual_2" in result.stderr
    assert f"note: {path}: link 'arm': 1 visual mesh beside its box not imported" in result.stderr
    document = yaml.safe_load(out.read_text(encoding="utf-8"))
    assert {"attached": ["arm", "arm_visual_2"]} in document["relations"]
    assert document["objects"]["arm_visual_2"]["shape"] == "cylinder"
    urdf = yourdfpy.URDF.load(str(path), build_scene_graph=True, load_meshes=False)
    visual2world = urdf.get_transform("arm", "base") @ urdf.link_map["arm"].visuals[1].origin
    kb_pose = run("query", str(out), "arm_visual_2", "pose", "--json")
    np.testing.assert_allclose(np.array(json.loads(kb_pose.output)["values"][0]), visual2world, atol=1e-12)
    dof = run("dof", str(out), "arm_visual_2")
    assert dof.output.startswith("arm_visual_2: RL cv=(0, 0, 1)")  # it moves with the arm, on its joint
    listed = json.loads(run("import", str(path), "--json").stdout)["links"]
    assert [link["extras"] for link in listed] == [[], ["arm_visual_2"]]
    back = tmp_path / "back.urdf"
    assert run("export", str(out), "--format", "urdf", "-o", str(back)).exit_code == 0
    again = yourdfpy.URDF.load(str(back), build_scene_graph=True, load_meshes=False)
    fixed = next(j for j in again.robot.joints if j.child == "arm_visual_2")
    assert (fixed.type, fixed.parent) == ("fixed", "arm")
    solid = again.get_transform("arm_visual_2", again.base_link) @ again.link_map["arm_visual_2"].visuals[0].origin
    np.testing.assert_allclose(solid, visual2world, atol=1e-9)  # where the URDF had it


def test_a_joint_name_kr_cannot_keep_is_mended_and_said(tmp_path):
    """A line break in a URDF joint's name is no name a file can hold: written mended, noted, and it loads."""
    path, out = tmp_path / "r.urdf", tmp_path / "r.yaml"
    path.write_text(GOOD.replace('name="j"', 'name="a&#10;b"'), encoding="utf-8")
    result = run("import", str(path), "-o", str(out))
    assert result.exit_code == 0, result.output
    assert "its relation is named 'a_b'" in result.stderr
    assert "name: a_b" in out.read_text(encoding="utf-8")
    assert run("check", str(out)).exit_code == 0
