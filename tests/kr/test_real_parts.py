"""Real parts end to end (issue 9): a bolted joint, a nut on its thread, a door on a hinge, a gearbox.

Each example is run as a user would (``kr run FILE --save OUT --program PROG --json``):
every relation of the saved file holds (``kr check`` accepts it), the program replays from
the file's poses to the poses ``--json`` gives and the saved file holds, and the
hand-derived facts of each example's header (where the bolt, nut, door and key end up,
what is refused and why) hold. The answers themselves are in ``example_answers.py``.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from kr.geometry.transforms import transform_from_axis_angle_point
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import load_assembly
from tests.cli.conftest import run
from tests.conftest import EXAMPLES

REAL = ["bolted-joint.yaml", "bolted-joint-nut.yaml", "door.yaml", "door-past-frame.yaml", "gearbox.yaml"]


def run_saved(tmp_path: Path, name: str) -> tuple[dict, Path, Path]:
    """``kr run`` the example with ``--keep-going --save --program --json``: (the JSON, saved, program)."""
    saved, program = tmp_path / "saved.yaml", tmp_path / "program.yaml"
    result = run("run", str(EXAMPLES / name), "--keep-going", "--json", "--save", str(saved), "--program", str(program))
    assert result.exit_code in (0, 1), result.output
    return json.loads(result.output), saved, program


def origin(data: dict, body: str) -> np.ndarray:
    return np.asarray(data["poses"][body], dtype=float)[:3, 3]


@pytest.mark.parametrize("name", REAL)
def test_saved_file_holds_every_relation_and_the_program_replays(tmp_path, name):
    data, saved, program = run_saved(tmp_path, name)
    assert run("check", str(saved)).exit_code == 0
    again = KnowledgeBase(load_assembly(saved))
    assert [m for rel in again.relations() for m in again.relation_misses(rel)] == []
    kb = KnowledgeBase(load_assembly(EXAMPLES / name))
    poses = {body: kb.pose(body) for body in kb.objects()}
    for step in yaml.safe_load(program.read_text(encoding="utf-8"))["program"]:
        for m in step["motions"]:
            if m["axis"] is None:
                M = np.eye(4)
                M[:3, 3] = m["translation"]
            else:
                M = transform_from_axis_angle_point(m["axis"], np.radians(m["angle"]), m["point"], m["translation"])
            for body in m["bodies"]:
                poses[body] = M @ poses[body]
    for body, pose in poses.items():
        assert np.allclose(pose, data["poses"][body], atol=1e-7), body
        assert np.allclose(pose, again.pose(body), atol=1e-7), body


def test_the_bolt_goes_through_both_plates_and_the_nut_meets_the_base(tmp_path):
    """One insert takes the shank through both clearance holes; the head ends on TOP, the nut under BASE."""
    data, saved, _ = run_saved(tmp_path, "bolted-joint.yaml")
    assert [t["status"] for t in data["tasks"]] == ["done"] * 6
    assert np.allclose(origin(data, "SHANK"), [0, 0, -5])        # z -25..15: through TOP (5..15) and BASE (-5..5)
    assert np.allclose(origin(data, "HEAD"), [0, 0, 17.5])       # its underside on TOP's top, z 15
    assert np.allclose(origin(data, "NUT"), [0, 0, -9])          # its top on BASE's underside, z -5
    kinds = sorted(r.kind for r in load_assembly(saved).relations)
    assert kinds == ["against", "against", "against", "fit", "fit", "fit"]


def test_the_nut_is_turned_the_whole_gap_never_slid(tmp_path):
    """2.5 pitches of gap: 2 turns screwed, then half a turn found by establish-against; 900 deg, 3.125 up."""
    data, _, _ = run_saved(tmp_path, "bolted-joint-nut.yaml")
    motions = [m for t in data["tasks"] for m in t["motions"]]
    assert sum(m["turns"] for m in motions) == pytest.approx(2.5)
    assert sum(m["translation"][2] for m in motions) == pytest.approx(3.125)
    assert all(m["axis"] == [0.0, 0.0, 1.0] for m in motions)
    nut = np.asarray(data["poses"]["NUT"])
    assert np.allclose(nut[:3, 3], [0, 0, -9]) and np.allclose(nut[:3, :3], np.diag([-1, -1, 1]), atol=1e-9)


def test_the_door_is_shut_against_its_stop_by_a_swing_about_its_pin(tmp_path):
    data, saved, _ = run_saved(tmp_path, "door.yaml")
    assert [t["status"] for t in data["tasks"]] == ["done"] * 5
    assert np.allclose(data["poses"]["DOOR"], np.eye(4), atol=1e-9)   # back where it was designed, on the pin
    assert any(r.kind == "against" and r.first == "LEAF.back" for r in load_assembly(saved).relations)


def test_a_swing_through_the_frame_is_refused_where_the_leaf_meets_the_jamb(tmp_path):
    """-360 is a whole turn, swept: refused at about -111 deg and nothing moved; -110 done; 2 more refused."""
    data, saved, _ = run_saved(tmp_path, "door-past-frame.yaml")
    assert [t["status"] for t in data["tasks"]] == ["refused", "done", "refused"]
    first, last = data["tasks"][0]["reason"], data["tasks"][2]["reason"]
    assert "LEAF interpenetrate JAMB" in first and "LEAF interpenetrate JAMB" in last
    angle = float(first.split("(turned ")[1].split(" deg")[0])
    assert -112 < angle < -111.09                    # the corner (-6, -10) is met at -111.09 (the header's derivation)
    c, s = np.cos(np.radians(-110)), np.sin(np.radians(-110))
    assert np.allclose(np.asarray(data["poses"]["DOOR"])[:3, :3], [[c, -s, 0], [s, c, 0], [0, 0, 1]], atol=1e-9)
    left = load_assembly(saved).tasks
    assert len(left) == 2                            # the two refused swings are kept, not done


def test_the_gear_and_key_end_on_the_shaft_in_its_bearings(tmp_path):
    data, _, _ = run_saved(tmp_path, "gearbox.yaml")
    assert [t["status"] for t in data["tasks"]] == ["done"] * 7
    assert np.allclose(origin(data, "BRG1"), [-40, 0, 0]) and np.allclose(origin(data, "BRG2"), [40, 0, 0])
    assert np.allclose(origin(data, "SHAFT"), [15, 0, 0])    # x -45..75
    assert np.allclose(origin(data, "KEY"), [63, 0, 4])      # x 53..73: wholly inside the keyway (50..75)
    assert np.allclose(origin(data, "GEAR"), [62.5, 0, 0])   # x 55..70, over the key
