"""Import then export: ``kr import ROBOT.urdf`` then ``kr export --format urdf --scale 0.001`` gives back, read by
yourdfpy, the robot's tree, each joint's type, its axis and origin in the world, its limits, and every link's solid
where it was (an axis may come back reversed, its limits then negated and swapped)."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest
import yourdfpy
from hypothesis import HealthCheck, given, settings

from tests.cli.conftest import run
from tests.conftest import EXAMPLES
from tests.kr.io.test_urdf_import import trees

ROBOTS = sorted((EXAMPLES / "urdf").glob("*.urdf"))

#: A puck sliding on a floor (planar) and a pin it lifts, whose limits leave out zero (imported at the lower one).
PUCK = """<robot name="puck">
  <link name="floor"><visual><geometry><box size="1 1 0.1"/></geometry></visual></link>
  <link name="puck"><visual><geometry><cylinder radius="0.05" length="0.02"/></geometry></visual></link>
  <link name="pin"><visual><origin xyz="0 0 0.02"/><geometry><box size="0.01 0.01 0.05"/></geometry></visual></link>
  <joint name="slide" type="planar"><origin xyz="0 0 0.06"/><parent link="floor"/><child link="puck"/>
    <axis xyz="0 0 1"/></joint>
  <joint name="lift" type="prismatic"><origin xyz="0.01 0 0.01" rpy="0 0 0.5"/><parent link="puck"/>
    <child link="pin"/><axis xyz="1 0 1"/><limit lower="0.02" upper="0.04" effort="1" velocity="1"/></joint>
</robot>
"""


@pytest.fixture(params=[*ROBOTS, "puck"], ids=lambda p: getattr(p, "stem", p))
def robot(request, tmp_path) -> Path:
    """Each robot of examples/urdf, and the puck."""
    if request.param != "puck":
        return request.param
    path = tmp_path / "puck.urdf"
    path.write_text(PUCK)
    return path


def round_trip(tmp_path: Path, robot: Path) -> yourdfpy.URDF:
    out = tmp_path / f"{robot.stem}.yaml"
    assert run("import", str(robot), "-o", str(out)).exit_code == 0
    result = run("export", str(out), "--format", "urdf", "--scale", "0.001")
    assert result.exit_code == 0, result.output
    urdf = yourdfpy.URDF.load(io.BytesIO(result.stdout.encode("utf-8")), build_scene_graph=True, load_meshes=False)
    assert urdf.validate(), urdf.errors
    return urdf


def world_axis(urdf: yourdfpy.URDF, joint: yourdfpy.Joint) -> tuple[np.ndarray, np.ndarray]:
    """The joint's axis in the world and its origin there, at the zero pose."""
    joint2world = urdf.get_transform(joint.parent, urdf.base_link) @ joint.origin
    axis = joint.axis if joint.axis is not None else np.array([1.0, 0.0, 0.0])
    return joint2world[:3, :3] @ axis / np.linalg.norm(axis), joint2world[:3, 3]


def solid2world(urdf: yourdfpy.URDF, link: str) -> np.ndarray | None:
    shapes = urdf.link_map[link].visuals or urdf.link_map[link].collisions
    if not shapes or shapes[0].geometry.mesh is not None:
        return None
    origin = shapes[0].origin if shapes[0].origin is not None else np.eye(4)
    return urdf.get_transform(link, urdf.base_link) @ origin


def assert_same_joints(original: yourdfpy.URDF, back: yourdfpy.URDF) -> None:
    """Each joint of ``original`` is in ``back`` by its name, between the same links, of the same type, about or
    along the same world axis (through the same origin for a turn), with the same limits."""
    by_child = {joint.child: joint for joint in back.robot.joints}
    for joint in original.robot.joints:
        again = by_child[joint.child]
        assert (again.name, again.parent, again.type) == (joint.name, joint.parent, joint.type), joint.name
        if joint.type == "fixed":
            continue
        axis, origin = world_axis(original, joint)
        axis_back, origin_back = world_axis(back, again)
        sign = float(np.sign(np.dot(axis, axis_back)))
        np.testing.assert_allclose(sign * axis_back, axis, atol=1e-9, err_msg=joint.name)
        if joint.type in ("revolute", "continuous"):
            off = origin_back - origin
            np.testing.assert_allclose(off - np.dot(off, axis) * axis, 0.0, atol=1e-9, err_msg=joint.name)
        if joint.type in ("revolute", "prismatic"):
            limits = (joint.limit.lower, joint.limit.upper)
            got = (again.limit.lower, again.limit.upper) if sign > 0 else (-again.limit.upper, -again.limit.lower)
            np.testing.assert_allclose(got, limits, atol=1e-9, err_msg=joint.name)


def assert_same_solids(original: yourdfpy.URDF, back: yourdfpy.URDF) -> None:
    """Every link's solid (a placeholder aside) is where it was in ``original``, of the same shape and size."""
    for link in original.link_map:
        before = solid2world(original, link)
        if before is None:
            continue
        np.testing.assert_allclose(solid2world(back, link), before, atol=1e-9, err_msg=link)
        shape = (original.link_map[link].visuals or original.link_map[link].collisions)[0].geometry
        shape_back = back.link_map[link].visuals[0].geometry
        for kind in ("box", "cylinder", "sphere"):
            if getattr(shape, kind) is not None:
                assert getattr(shape_back, kind) is not None, link
                for size in ("size", "radius", "length"):
                    if hasattr(getattr(shape, kind), size):
                        np.testing.assert_allclose(getattr(getattr(shape_back, kind), size),
                                                   getattr(getattr(shape, kind), size), atol=1e-12)


def test_joints_come_back(tmp_path, robot):
    """Each joint comes back between the same links, of the same type, about the same axis, with the same limits."""
    original = yourdfpy.URDF.load(str(robot), build_scene_graph=True, load_meshes=False)
    assert_same_joints(original, round_trip(tmp_path, robot))


def test_solids_come_back_where_they_were(tmp_path, robot):
    """Every link's solid (a placeholder aside) is where it was, and of the same shape and size."""
    original = yourdfpy.URDF.load(str(robot), build_scene_graph=True, load_meshes=False)
    assert_same_solids(original, round_trip(tmp_path, robot))


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=trees())
def test_any_tree_comes_back(tmp_path, text):
    """Import then export is the identity on a random tree's joints and solids, as yourdfpy reads them."""
    robot = tmp_path / "tree.urdf"
    robot.write_text(text)
    original = yourdfpy.URDF.load(str(robot), build_scene_graph=True, load_meshes=False)
    back = round_trip(tmp_path, robot)
    assert_same_joints(original, back)
    assert_same_solids(original, back)
