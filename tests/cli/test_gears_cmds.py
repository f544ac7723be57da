"""Gears and belts through the CLI: kr check's errors, kr dof's coupled motions (text and JSON), kr run's geared moves."""

from __future__ import annotations

import json
from pathlib import Path

from tests.cli.conftest import run
from tests.conftest import EXAMPLES

TRAIN = str(EXAMPLES / "gears" / "train.yaml")


def test_a_skew_gear_is_exit_2_at_its_place(tmp_path: Path):
    text = (EXAMPLES / "gears" / "bevel.yaml").read_text(encoding="utf-8").replace(
        "pose: {xyz: [0, -40, 0], rpy: [-90, 0, 0]}", "pose: {xyz: [0, -40, 5], rpy: [-90, 0, 0]}").replace(
        "origin: [60, 20, 0]", "origin: [60, 20, 5]")
    path = tmp_path / "skew.yaml"
    path.write_text(text, encoding="utf-8")
    result = run("check", str(path))
    assert result.exit_code == 2
    assert f"{path}:25:11: gear PINION.side WHEEL.side (ratio 0.5): the two axes neither meet nor are parallel " \
           "(they pass 5 apart)" in result.output
    assert "Traceback" not in result.output


def test_kr_dof_of_the_train_shows_the_turns_in_proportion():
    result = run("dof", TRAIN, "G1", "G2", "P3")
    assert result.exit_code == 0
    assert result.output.splitlines()[1:] == [
        "  and with each other (1 motion through gears and belts, each body by its own twist):",
        "    G1: turn 1 about (0, 0, 1) through (0, 0, 0)",
        "    G2: turn -2 about (0, 0, 1) through (30, 0, 0)",
        "    P3: turn 0.5 about (0, 0, 1) through (-100, 0, 0)",
    ]


def test_kr_dof_of_one_wheel_says_what_it_turns_with():
    result = run("dof", TRAIN, "G2")
    assert result.output.startswith("G2: FIX")
    assert f"  it turns with G1 and P3 through gears and belts: kr dof {TRAIN} G2 G1 P3 says how" in result.output


def test_kr_dof_json_has_the_coupled_twists_only_where_a_gear_joins_the_set():
    document = json.loads(run("dof", TRAIN, "G1", "G2", "P3", "--json").output)
    assert document["code"] == "FIX" and document["freedoms"] == 0
    assert document["coupled"] == [{"G1": [0.0, 0.0, 1.0, 0.0, 0.0, 0.0], "G2": [0.0, 0.0, -2.0, 0.0, 60.0, 0.0],
                                    "P3": [0.0, 0.0, 0.5, 0.0, 50.0, 0.0]}]
    assert "coupled" not in json.loads(run("dof", TRAIN, "G1", "--json").output)
    assert "coupled" not in json.loads(run("dof", str(EXAMPLES / "fig05.yaml"), "B2", "--json").output)


def test_kr_run_turns_the_train_and_saves_round_values(tmp_path: Path):
    out = tmp_path / "saved.yaml"
    result = run("run", TRAIN, "--save", str(out))
    assert result.exit_code == 1, result.output  # the last task is refused: exit 1, the rest saved
    assert "G2: turn 180 deg about (0, 0, -1) through (30, 0, 0)" in result.output
    saved = out.read_text(encoding="utf-8")
    assert "value: -90}" in saved and "value: 180}" in saved and "value: -45}" in saved
    assert "- gear: {a: G1, b: G2, ratio: 2}" in saved and "- belt: {a: G1, b: P3, ratio: 0.5}" in saved
    assert run("check", str(out)).exit_code == 0


def test_kr_solve_refuses_a_placement_that_leaves_a_gear_unmeshed(tmp_path: Path):
    """A gear places nothing: put on its plate by the rest, G2 lands on G1's axis, and kr solve says so."""
    text = """\
assembly: unmeshed
objects:
  PLATE: {shape: block, size: [100, 40, 10], stationary: true}
  G1: {shape: cylinder, radius: 20, length: 10, pose: {xyz: [0, 0, 10]}}
  G2: {shape: cylinder, radius: 10, length: 10, pose: solve}
relations:
  - joint: {kind: revolute, bodies: [PLATE, G1], origin: [0, 0, 5], axis: [0, 0, 1]}
  - against: [G2.bottom, PLATE.top]
  - gear: {a: G1, b: G2, ratio: 2}
"""
    path, out = tmp_path / "u.yaml", tmp_path / "out.yaml"
    path.write_text(text, encoding="utf-8")
    result = run("solve", str(path), "-o", str(out))
    assert result.exit_code == 1 and not out.exists()
    assert "a gear or belt whose axes do not mesh where the other relations place its bodies" in result.output
    assert f"{path}:9:5: gear G1.side G2.side (ratio 2): the two axes are the same line" in result.output


def test_the_hint_leaves_out_what_is_held_still(tmp_path: Path):
    path = tmp_path / "s.yaml"
    path.write_text((EXAMPLES / "gears" / "train.yaml").read_text(encoding="utf-8").replace(
        "P3: {shape: cylinder, radius: 40, length: 10, pose: {xyz: [-100, 0, 10]}}",
        "P3: {shape: cylinder, radius: 40, length: 10, pose: {xyz: [-100, 0, 10]}, stationary: true}"),
        encoding="utf-8")
    assert "it turns with G1 through gears and belts" in run("dof", str(path), "G2").output
    assert "turns with" not in run("dof", str(path), "P3").output
