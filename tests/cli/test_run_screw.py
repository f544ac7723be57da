"""``kr run`` on a nut screwed and seated and a door swung back against its stop (issue 9): printed,
saved with every relation holding, and recorded so that the program replays to the same poses."""

from __future__ import annotations

import json

import numpy as np
import pytest
import yaml

from kr.geometry.transforms import transform_from_axis_angle_point
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import load_assembly
from tests.cli.conftest import run
from tests.conftest import EXAMPLES

NUT_TASKS = """\
tasks:
  - screw: {shaft: BOLT.shaft, hole: NUT.thread, turns: -1, moving: hole}
  - establish-against: [NUT.top, PLATE.bottom]
"""

DOOR_TASKS = """\
tasks:
  - move: {object: LEAF2, by: {rotate: {axis: [0, 0, 1], angle: -90, about: [100, 0, 0]}}}
  - establish-against: [LEAF2.back, STOP.front]
"""


def nut_file(tmp_path):
    """examples/bolt.yaml with the nut a quarter pitch (0.375) below its seat, the seat not made, and tasks."""
    text = (EXAMPLES / "bolt.yaml").read_text(encoding="utf-8").replace(
        "  - against: [NUT.top, PLATE.bottom]\n", "").replace("pose: {xyz: [0, 0, -8]}", "pose: {xyz: [0, 0, -8.375]}")
    path = tmp_path / "nut.yaml"
    path.write_text(text + NUT_TASKS, encoding="utf-8")
    return path


def door_file(tmp_path):
    """examples/hinge.yaml with a stop at the upper leaf's back when shut, and tasks."""
    text = (EXAMPLES / "hinge.yaml").read_text(encoding="utf-8").replace(
        "  FRAME:", "  STOP: {shape: block, size: [10, 10, 30], pose: {xyz: [125, 10, 45]}, stationary: true}\n  FRAME:")
    text = text[:text.index("tasks:")] + DOOR_TASKS
    path = tmp_path / "door.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_the_nut_is_screwed_down_and_seated_by_its_turns(tmp_path):
    result = run("run", str(nut_file(tmp_path)))
    assert result.exit_code == 0, result.output
    assert result.output.splitlines() == [
        "[0] done    screw BOLT.shaft into NUT.thread -1 turn (the hole turns)",
        "          NUT: turn -360 deg about (0, 0, 1) through (0, 0, 0), then translate (0, 0, -1.5)",
        "[1] done    establish NUT.top against PLATE.bottom",
        "          NUT: turn 450 deg about (0, 0, 1) through (0, 0, 0), then translate (0, 0, 1.875)",
    ]


def test_the_door_swings_back_against_its_stop(tmp_path):
    result = run("run", str(door_file(tmp_path)))
    assert result.exit_code == 0, result.output
    assert result.output.splitlines()[-2:] == [
        "[1] done    establish LEAF2.back against STOP.front",
        "          LEAF2: turn 90 deg about (0, 0, 1) through (100, 0, 0)",
    ]


@pytest.mark.parametrize("make", [nut_file, door_file], ids=["nut", "door"])
def test_saved_and_replayed(tmp_path, make):
    """--save leaves every relation holding; --program replays (turns and all) to the poses --json gives."""
    path = make(tmp_path)
    saved, program = tmp_path / "saved.yaml", tmp_path / "program.yaml"
    result = run("run", str(path), "--json", "--save", str(saved), "--program", str(program))
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    again = KnowledgeBase(load_assembly(saved))
    assert [m for rel in again.relations() for m in again.relation_misses(rel)] == []
    assert not again.model.tasks
    kb = KnowledgeBase(load_assembly(path))
    poses = {name: kb.pose(name) for name in kb.objects()}
    for step in yaml.safe_load(program.read_text(encoding="utf-8"))["program"]:
        for m in step["motions"]:
            M = transform_from_axis_angle_point(m["axis"], np.radians(m["angle"]), m["point"], m["translation"])
            for body in m["bodies"]:
                poses[body] = M @ poses[body]
    for name, pose in poses.items():
        assert np.allclose(pose, data["poses"][name], atol=1e-7), name
        assert np.allclose(pose, again.pose(name), atol=1e-7), name


def test_a_screw_not_on_a_thread_is_refused_and_a_bad_one_is_a_load_error(tmp_path):
    path = nut_file(tmp_path)
    text = path.read_text(encoding="utf-8")
    path.write_text(text[:text.index("tasks:")] + "tasks:\n  - screw: {shaft: BOLT.shaft, hole: PLATE.H, turns: 1}\n",
                    encoding="utf-8")
    result = run("run", str(path))
    assert result.exit_code == 1
    assert "expected a thread between BOLT.shaft and PLATE.H, but they are in fit relation" in result.output
    path.write_text(text[:text.index("tasks:")] + "tasks:\n  - screw: {shaft: BOLT.shaft, hole: NUT.thread, turns: x}\n",
                    encoding="utf-8")
    result = run("run", str(path))
    assert result.exit_code == 2
    line = text[:text.index("tasks:")].count("\n") + 2  # the task's line; its turns' column is 57
    assert result.output.startswith("error: ")
    assert f"nut.yaml:{line}:57: expected the turns to be a number, got the string 'x'" in result.output, result.output
