"""``kr run``: tasks in order, refusal, --keep-going, --save, --program, --json."""

from __future__ import annotations

import json

import numpy as np
import yaml
from click.testing import CliRunner

from cli.main import main
from kr.assembly_file import load_assembly
from kr.kb import KnowledgeBase

TASKS = """\
assembly: tasks
objects:
  FLOOR: {shape: block, size: [200, 200, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  B1: {shape: block, size: [20, 20, 20], pose: {xyz: [0, 0, 10]}}
  B2: {shape: block, size: [10, 10, 10], pose: {xyz: [30, 30, 40]}}
relations:
  - against: [B1.bottom, FLOOR.top]
tasks:
  - establish-against: [B2.bottom, B1.top]
  - move: {object: B1, by: {xyz: [0, 0, 5]}}
  - move: {object: B1, by: {xyz: [5, 0, 0]}}
"""


def run(*args: str):
    return CliRunner().invoke(main, list(args))


def write(tmp_path, text=TASKS):
    path = tmp_path / "tasks.yaml"
    path.write_text(text)
    return str(path)


def test_stops_at_the_first_refusal(tmp_path):
    result = run("run", write(tmp_path))
    assert result.exit_code == 1, result.output
    lines = result.output.splitlines()
    assert lines[0].startswith("[0] done    establish B2.bottom against B1.top")
    assert any(line.startswith("[1] REFUSED move B1") for line in lines)
    assert not any(line.startswith("[2]") for line in lines)
    assert "against:B1.bottom:FLOOR.top" in result.output


def test_keep_going_and_json(tmp_path):
    result = run("run", write(tmp_path), "--keep-going", "--json")
    assert result.exit_code == 1
    data = json.loads(result.output)
    assert [t["status"] for t in data["tasks"]] == ["done", "refused", "done"]
    assert data["tasks"][1]["reason"] and data["tasks"][1]["motions"] == []
    moves = data["tasks"][2]["motions"]
    assert [m["bodies"] for m in moves] == [["B1"]]  # B1 can slide alone: B2 on it need not move
    assert moves[0]["translation"] == [5.0, 0.0, 0.0] and moves[0]["axis"] is None
    assert np.allclose(data["poses"]["B1"], [[1, 0, 0, 5], [0, 1, 0, 0], [0, 0, 1, 10], [0, 0, 0, 1]])


def test_save_loads_to_the_same_state(tmp_path):
    out = tmp_path / "out.yaml"
    result = run("run", write(tmp_path), "--keep-going", "--save", str(out))
    assert result.exit_code == 1
    saved = KnowledgeBase(load_assembly(out))
    assert "against:B2.bottom:B1.top" in saved.relations()
    # The least motion: down onto B1, slid only until the faces just overlap (by 2 linear tolerances).
    assert np.allclose(saved.pose("B2")[:3, 3], [15, 15, 25], atol=1e-5)
    assert saved.dof("B2").result.code == "TPR"


def test_program_replays_the_poses(tmp_path):
    path = write(tmp_path)
    program = tmp_path / "program.yaml"
    data = json.loads(run("run", path, "--keep-going", "--json", "--program", str(program)).output)
    steps = yaml.safe_load(program.read_text())["program"]
    assert [s["task"] for s in steps] == [0, 2]
    kb = KnowledgeBase(load_assembly(path))
    poses = {n: kb.pose(n) for n in kb.objects()}
    from kr.geometry import transform_from_axis_angle_point

    for step in steps:
        for m in step["motions"]:
            M = transform_from_axis_angle_point(m["axis"], np.radians(m["angle"]), m["point"], m["translation"])
            for body in m["bodies"]:
                poses[body] = M @ poses[body]
    for name, pose in poses.items():
        assert np.allclose(pose, data["poses"][name]), name


def test_bad_file(tmp_path):
    result = run("run", write(tmp_path, "assembly: x\nobjects: {}\ntasks:\n  - move: {object: B9, by: {xyz: [1, 0, 0]}}\n"))
    assert result.exit_code == 2 and result.output.startswith("error: ") and ":4:" in result.output
