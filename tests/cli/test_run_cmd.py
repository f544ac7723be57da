"""``kr run``: tasks in order, refusal, --keep-going, --save, --program, --json."""

from __future__ import annotations

import json

import numpy as np
import yaml

from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import load_assembly
from kr.motion.drivers import run_task
from tests.cli.conftest import TASKS, run
from tests.conftest import assert_same_within_tolerance, noisy_numbers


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


REPLAY = """\
assembly: replay
objects:
  FLOOR: {shape: block, size: [300, 300, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  B1: {shape: block, size: [20, 20, 20], pose: {xyz: [0.1, 0.2, 10], rpy: [0, 0, 30]}}
  B2: {shape: block, size: [10, 10, 10], pose: {xyz: [50, 30, 5], rpy: [0, 0, 10]}}
  B3: {shape: block, size: [10, 10, 10], pose: {xyz: [-60, 4, 40], rpy: [10, 20, 33.3]}}
  B4: {shape: block, size: [20, 20, 20], pose: {xyz: [-60, 0, 10], rpy: [0, 0, 45]}}
relations:
  - against: [B1.bottom, FLOOR.top]
  - against: [B2.bottom, FLOOR.top]
  - against: [B4.bottom, FLOOR.top]
tasks:
  - establish-against: [B3.bottom, B4.top]
  - move: {object: B2, by: {rotate: {axis: [0, 0, 1], angle: 90, about: [50, 30, 0]}}}
  - move: {object: B1, by: {xyz: [0, 0, 5]}}
  - move: {object: B1, to: {xyz: [20.3, 0.1, 10], rpy: [0, 0, 30]}}
  - move: {object: B2, by: {rotate: {axis: [0, 0, 1], angle: 33.3, about: [50, 30, 0]}}}
"""


class TestNoNoise:
    """Turned and tilted bodies: what kr run prints, saves and writes as a program has no rounding noise."""

    def test_printed_motions_are_round_to_the_tolerance(self, tmp_path):
        result = run("run", write(tmp_path, REPLAY), "--keep-going")
        lines = result.output.splitlines()
        assert lines[1].strip() == ("B3: turn 22.2687 deg about (0.104994, -0.994473, 0) "
                                    "through (-21.966884, -2.319213, 27.686459)")
        assert lines[3].strip() == "B2: turn 90 deg about (0, 0, 1) through (50, 30, 0)"
        assert lines[7].strip() == "B1: translate (20.2, -0.1, 0)"  # the noise of the rotation 'to' kept is no turn
        assert noisy_numbers(result.output, 1e-6) == []

    def test_the_saved_file_and_the_program_have_no_noise(self, tmp_path):
        out, program = tmp_path / "out.yaml", tmp_path / "program.yaml"
        assert run("run", write(tmp_path, REPLAY), "--keep-going", "--save", str(out),
                   "--program", str(program)).exit_code == 1
        assert noisy_numbers(out.read_text()) == [] and noisy_numbers(program.read_text()) == []
        objects = yaml.safe_load(out.read_text())["objects"]
        assert objects["B2"]["pose"] == {"xyz": [50, 30, 5], "rpy": [0, 0, 133.3]}
        assert objects["B4"]["pose"] == {"xyz": [-60, 0, 10], "rpy": [0, 0, 45]}  # unmoved: as written
        steps = yaml.safe_load(program.read_text())["program"]
        assert steps[1]["motions"] == [{"bodies": ["B2"], "translation": [0, 0, 0], "axis": [0, 0, 1],
                                        "angle": 90, "point": [50, 30, 0], "turns": 0.25}]

    def test_json_has_no_noise(self, tmp_path):
        data = json.loads(run("run", write(tmp_path, REPLAY), "--keep-going", "--json").output)
        assert data["tasks"][1]["motions"][0]["angle"] == 90.0
        assert noisy_numbers(json.dumps(data)) == []

    def test_the_saved_state_loads_back_within_tolerance_and_its_tasks_replay(self, tmp_path):
        """Saved at the refusal, the rest of the program replays from the file to the same state."""
        path, out, end = write(tmp_path, REPLAY), tmp_path / "out.yaml", tmp_path / "end.yaml"
        assert run("run", path, "--save", str(out)).exit_code == 1
        kb = KnowledgeBase(load_assembly(path))
        for task in kb.model.tasks[:2]:
            assert run_task(kb, task).status == "done"
        saved = load_assembly(out)
        assert_same_within_tolerance(kb.to_model(kb.model.tasks[2:]), saved)
        assert [str(t) for t in saved.tasks] == ["move B1", "move B1", "move B2"]
        replayed = run("run", str(out), "--keep-going", "--save", str(end))
        assert replayed.exit_code == 1 and [line[:12] for line in replayed.output.splitlines() if line[0] == "["] == [
            "[0] REFUSED ", "[1] done    ", "[2] done    "]
        for task in kb.model.tasks[3:]:
            assert run_task(kb, task).status == "done"
        assert_same_within_tolerance(kb.to_model(kb.model.tasks[2:3]), load_assembly(end))


WHOLE_TURN = """\
assembly: whole-turn
objects:
  POST: {shape: block, size: [10, 10, 40], pose: {xyz: [0, 0, 20]}, stationary: true}
  ARM:
    shape: block
    size: [40, 10, 10]
    pose: {xyz: [25, 0, 45]}
    features:
      H: {kind: hole, at: [-15, 0, 5], axis: [0, 0, 1], radius: 2, depth: 10, through: true}
  PIN: {shape: cylinder, radius: 2, length: 30, pose: {xyz: [10, 0, 40]}, stationary: true}
relations:
  - fit: {shaft: PIN.shaft, hole: ARM.H, kind: restricted}
tasks:
  - move: {object: ARM, by: {rotate: {axis: [0, 0, 1], angle: -360, about: [10, 0, 0]}}}
  - move: {object: ARM, by: {rotate: {axis: [0, 0, -1], angle: 450, about: [10, 0, 0]}}}
"""


class TestWholeTurns:
    """A rotation is printed and recorded as written: signed, about the written axis, every turn."""

    def test_printed_as_turned(self, tmp_path):
        result = run("run", write(tmp_path, WHOLE_TURN))
        assert result.exit_code == 0, result.output
        assert result.output.splitlines() == [
            "[0] done    move ARM",
            "          ARM: turn -360 deg about (0, 0, 1) through (10, 0, 0)",
            "[1] done    move ARM",
            "          ARM: turn 450 deg about (0, 0, -1) through (10, 0, 0)",
        ]

    def test_the_program_records_the_turns_and_replays_the_poses(self, tmp_path):
        path = write(tmp_path, WHOLE_TURN)
        program = tmp_path / "program.yaml"
        data = json.loads(run("run", path, "--json", "--program", str(program)).output)
        steps = yaml.safe_load(program.read_text())["program"]
        assert [s["motions"] for s in steps] == [t["motions"] for t in data["tasks"]]
        first, second = (s["motions"][0] for s in steps)
        assert first == {"bodies": ["ARM"], "translation": [0, 0, 0], "axis": [0, 0, 1], "angle": -360,
                         "point": [10, 0, 0], "turns": -1}
        assert second["axis"] == [0, 0, -1] and second["angle"] == 450 and second["turns"] == 1.25
        from kr.geometry.transforms import transform_from_axis_angle_point

        pose = KnowledgeBase(load_assembly(path)).pose("ARM")
        for m in (first, second):
            pose = transform_from_axis_angle_point(m["axis"], np.radians(m["angle"]), m["point"],
                                                   m["translation"]) @ pose
        assert np.allclose(pose, data["poses"]["ARM"])
        # A quarter turn clockwise seen from above, after a whole turn: the arm points to -y.
        assert np.allclose(data["poses"]["ARM"][1][3], -15) and np.allclose(data["poses"]["ARM"][0][3], 10)
