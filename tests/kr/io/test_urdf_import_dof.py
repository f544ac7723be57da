"""The imported robots end to end: ``kr check`` loads them, and ``kr dof`` of every link with the links below it,
the rest held, is exactly its URDF joint's motion (revolute and continuous: a turn about the axis through the
joint's origin; prismatic: a slide along the axis; planar: a slide in the plane and a turn about its normal;
fixed: none), compared as subspaces of world twists (``kr dof --json``'s ``twists``), whatever the code."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yourdfpy

from kr.io.urdf.convert import import_urdf
from kr.model.files import write_text_atomically
from tests.cli.conftest import run
from tests.conftest import EXAMPLES

ROBOTS = sorted((EXAMPLES / "urdf").glob("*.urdf"))
SCALE = 1000.0


def imported_file(tmp_path: Path, robot: Path) -> Path:
    out = tmp_path / f"{robot.stem}.yaml"
    result = run("import", str(robot), "-o", str(out))
    assert result.exit_code == 0, result.output
    return out


def expected_twists(kind: str, axis: np.ndarray, point: np.ndarray) -> np.ndarray:
    """The joint's motions as world twists ``[w, v]`` at the origin (v = p x w for a turn about the axis
    through p), one a row."""
    turn = np.concatenate([axis, np.cross(point, axis)])
    if kind in ("revolute", "continuous"):
        return turn[None, :]
    if kind == "prismatic":
        return np.concatenate([np.zeros(3), axis])[None, :]
    if kind == "planar":
        u = np.cross(axis, [1.0, 0.0, 0.0] if abs(axis[0]) < 0.9 else [0.0, 1.0, 0.0])
        u /= np.linalg.norm(u)
        v = np.cross(axis, u)
        return np.array([turn, np.concatenate([np.zeros(3), u]), np.concatenate([np.zeros(3), v])])
    if kind == "fixed":
        return np.zeros((0, 6))
    raise AssertionError(kind)


def same_span(actual: np.ndarray, expected: np.ndarray) -> bool:
    """Do the rows span the same subspace (each set of rows normalised, so millimetres and radians weigh alike)?"""
    if actual.shape[0] != expected.shape[0]:
        return False
    if actual.shape[0] == 0:
        return True
    a = actual / np.linalg.norm(actual, axis=1, keepdims=True)
    e = expected / np.linalg.norm(expected, axis=1, keepdims=True)
    rank = np.linalg.matrix_rank
    return rank(a, tol=1e-6) == rank(e, tol=1e-6) == rank(np.vstack([a, e]), tol=1e-6)


def subtree(urdf: yourdfpy.URDF, link: str) -> list[str]:
    """The link and every link below it."""
    out, stack = [], [link]
    while stack:
        at = stack.pop()
        out.append(at)
        stack.extend(j.child for j in urdf.robot.joints if j.parent == at)
    return out


@pytest.mark.parametrize("robot", ROBOTS, ids=lambda p: p.stem)
def test_the_file_loads_and_names_every_link(tmp_path, robot):
    """``kr check`` takes the imported file; every link is an object; the root alone is stationary."""
    out = imported_file(tmp_path, robot)
    result = run("check", str(out), "--json")
    assert result.exit_code == 0, result.output
    document = json.loads(result.stdout)
    urdf = yourdfpy.URDF.load(str(robot), load_meshes=False)
    assert document["objects"]["total"] == len(urdf.link_map)
    assert document["stationary"] == [urdf.base_link]
    assert document["relations"] == {"total": len(urdf.robot.joints), "joint": len(urdf.robot.joints)}


@pytest.mark.parametrize("robot", ROBOTS, ids=lambda p: p.stem)
def test_every_links_dof_is_its_joint(tmp_path, robot):
    """kr dof of each link's subtree, the rest held, is its joint's motion about or along the URDF's axis."""
    out = imported_file(tmp_path, robot)
    urdf = yourdfpy.URDF.load(str(robot), build_scene_graph=True, load_meshes=False)
    for joint in urdf.robot.joints:
        joint2world = urdf.get_transform(joint.parent, urdf.base_link) @ joint.origin
        axis = joint2world[:3, :3] @ (joint.axis if joint.axis is not None else np.array([1.0, 0.0, 0.0]))
        point = joint2world[:3, 3] * SCALE
        result = run("dof", str(out), *subtree(urdf, joint.child), "--json")
        assert result.exit_code == 0, result.output
        answer = json.loads(result.stdout)
        twists = np.asarray(answer["twists"], dtype=float).reshape(-1, 6)
        assert same_span(twists, expected_twists(joint.type, axis / np.linalg.norm(axis), point)), \
            (joint.name, joint.type, answer["code"], answer["cv"], answer["point"])
        expected_code = {"revolute": "RL", "continuous": "RL", "prismatic": "TL", "fixed": "FIX", "planar": "TPR"}
        assert answer["code"] == expected_code[joint.type], joint.name


def test_a_leaf_alone(tmp_path):
    """A leaf's own DOF (nothing below it): the arm's finger slides along its axis; the wheel turns on its axle."""
    arm = imported_file(tmp_path, EXAMPLES / "urdf" / "arm.urdf")
    answer = json.loads(run("dof", str(arm), "finger_right", "--json").stdout)
    assert (answer["code"], answer["cv"]) in (("TL", [0, 1, 0]), ("TL", [0, -1, 0]))
    base = imported_file(tmp_path, EXAMPLES / "urdf" / "mobile_base.urdf")
    answer = json.loads(run("dof", str(base), "left_wheel", "--json").stdout)
    assert answer["code"] == "RL" and abs(answer["cv"][1]) == 1
    assert answer["point"][0] == 100 and answer["point"][2] == 80  # the axle: x 0.1 m, z 0.14 - 0.06 m


def test_planar_and_clamped_joints_load(tmp_path):
    """A planar joint and a joint posed at its nearer limit (zero outside its limits) load, and answer."""
    text = """<robot name="r">
      <link name="floor"><visual><geometry><box size="1 1 0.1"/></geometry></visual></link>
      <link name="puck"><visual><geometry><cylinder radius="0.05" length="0.02"/></geometry></visual></link>
      <link name="pin"><visual><geometry><box size="0.01 0.01 0.05"/></geometry></visual></link>
      <joint name="slide" type="planar"><origin xyz="0 0 0.06"/><parent link="floor"/><child link="puck"/>
        <axis xyz="0 0 1"/></joint>
      <joint name="lift" type="prismatic"><origin xyz="0 0 0.01"/><parent link="puck"/><child link="pin"/>
        <axis xyz="0 0 1"/><limit lower="0.02" upper="0.04"/></joint>
    </robot>"""
    robot = tmp_path / "r.urdf"
    robot.write_text(text)
    imported = import_urdf(robot)
    out = tmp_path / "r.yaml"
    write_text_atomically(out, imported.text)
    assert run("check", str(out)).exit_code == 0
    assert json.loads(run("dof", str(out), "puck", "pin", "--json").stdout)["code"] == "TPR"
    answer = json.loads(run("dof", str(out), "pin", "--json").stdout)
    assert answer["code"] == "TL" and answer["cv"] == [0, 0, 1]
    assert imported.document["objects"]["pin"]["pose"] == {"xyz": [0, 0, 90]}  # 60 + 10 + the lower limit, 20


def test_a_floating_joints_child_is_free(tmp_path):
    """A floating joint gives no relation: its child is free (FREE), the file still names it and loads."""
    robot = tmp_path / "f.urdf"
    robot.write_text('<robot name="f"><link name="table"/><link name="ball"><visual><geometry><sphere radius="0.02"/>'
                     '</geometry></visual></link><joint name="free" type="floating"><origin xyz="0 0 0.5"/>'
                     '<parent link="table"/><child link="ball"/></joint></robot>')
    out = tmp_path / "f.yaml"
    result = run("import", str(robot), "-o", str(out))
    assert result.exit_code == 0 and "joint 'free' (floating): no relation" in result.stderr
    assert run("check", str(out)).exit_code == 0
    answer = json.loads(run("dof", str(out), "ball", "--json").stdout)
    assert answer["code"] == "FREE" and answer["freedoms"] == 6
