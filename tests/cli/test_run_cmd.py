"""``kr run``: tasks in order, refusal, --keep-going, --save, --program, --json."""

from __future__ import annotations

import json

import numpy as np
import yaml
from click.testing import CliRunner

from cli.main import main
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import load_assembly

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
    from kr.geometry.transforms import transform_from_axis_angle_point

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


def full_state(kb: KnowledgeBase) -> dict:
    """Everything a saved file must give back: poses, relations, each body's dof, rigidity."""
    return {
        "poses": {n: np.round(kb.pose(n), 9).tolist() for n in kb.objects()},
        "relations": sorted(kb.relations()),
        "dof": {n: (kb.dof(n).result.code, tuple(kb.dof(n).members)) for n in kb.objects()},
        "rigid": {n: kb.net.get1(n, "rigid") for n in kb.objects() if kb.model.objects[n].is_assembly},
    }


RIGIDITY = """\
assembly: rigidity
objects:
  FLOOR: {shape: block, size: [200, 200, 10], pose: {xyz: [0, 0, -5]}}
  RIG:
    parts:
      R1: {shape: block, size: [10, 10, 10], pose: {xyz: [50, 0, 5]}}
      R2: {shape: block, size: [10, 10, 10], pose: {xyz: [50, 0, 15]}}
  MECH:
    parts:
      P1: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 5]}}
      P2: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 15]}}
    relations:
      - against: [P2.bottom, P1.top]
relations:
  - against: [P1.bottom, FLOOR.top]
tasks:
  - establish-against: [R2.bottom, R1.top]
  - break: [P2.bottom, P1.top]
  - move: {object: P1, by: {xyz: [5, 0, 0]}}
"""


def test_saved_state_loads_back_the_same_and_does_not_run_again(tmp_path):
    """A break, a relation inside a rigid assembly, the last relation of a mechanism: all survive a save."""
    path, out = write(tmp_path, RIGIDITY), tmp_path / "out.yaml"
    result = run("run", path, "--save", str(out))
    assert result.exit_code == 0, result.output
    kb = KnowledgeBase(load_assembly(path))
    from kr.motion.drivers import run_task

    for task in kb.model.tasks:
        assert run_task(kb, task).status == "done"
    saved = KnowledgeBase(load_assembly(out))
    assert saved.model.tasks == ()
    assert full_state(saved) == full_state(kb)
    assert run("run", str(out)).exit_code == 0


def test_save_keeps_the_tasks_not_carried_out(tmp_path):
    out = tmp_path / "out.yaml"
    assert run("run", write(tmp_path), "--save", str(out)).exit_code == 1
    kept = load_assembly(out).tasks
    assert [t.op for t in kept] == ["move", "move"]  # the refused one and the one never run
