"""``kr run --save`` of joints writes a file that loads again: a value a rounding past its limit, and whole turns
piled up on a joint without limits (both were refused by ``kr check`` after ``kr run`` accepted them)."""

from __future__ import annotations

from pathlib import Path

from tests.cli.conftest import run

SLIDER = """assembly: slider
objects:
  RAIL: {shape: block, size: [200, 20, 10], stationary: true}
  CART: {shape: block, size: [30, 30, 10], pose: {xyz: [-50, 0, 10]}}
relations:
  - joint: {kind: prismatic, bodies: [RAIL, CART], axis: [1, 0, 0], limits: [0, 120], value: 20}
tasks:
  - move: {object: CART, by: {xyz: [100.0000005, 0, 0]}}
"""

HINGE = """assembly: hinge
objects:
  BASE: {shape: block, size: [20, 20, 20], stationary: true}
  ARM: {shape: block, size: [100, 4, 4], pose: {xyz: [60, 0, 0]}}
relations:
  - joint: {kind: revolute, bodies: [BASE, ARM], origin: [10, 0, 0], axis: [0, 0, 1], limits: [0, 57.2957795131]}
tasks:
  - move: {object: ARM, by: {rotate: {axis: [0, 0, 1], angle: 57.2958, about: [10, 0, 0]}}}
"""

WHEEL = """assembly: wheel
objects:
  AXLE: {shape: block, size: [10, 10, 10], stationary: true}
  WHEEL: {shape: cylinder, radius: 50, length: 10, pose: {xyz: [0, 0, 20]}}
relations:
  - joint: {kind: revolute, bodies: [AXLE, WHEEL], axis: [0, 0, 1]}
tasks:
  - move: {object: WHEEL, by: {rotate: {axis: [0, 0, 1], angle: 36000, about: [0, 0, 0]}}}
  - move: {object: WHEEL, by: {rotate: {axis: [0, 0, 1], angle: 36000, about: [0, 0, 0]}}}
  - move: {object: WHEEL, by: {rotate: {axis: [0, 0, 1], angle: 90, about: [0, 0, 0]}}}
"""


def saved(tmp_path: Path, text: str) -> Path:
    path, out = tmp_path / "in.yaml", tmp_path / "saved.yaml"
    path.write_text(text, encoding="utf-8")
    result = run("run", str(path), "--save", str(out))
    assert result.exit_code == 0, result.output
    return out


def test_a_slide_a_rounding_past_its_limit_loads_again(tmp_path):
    out = saved(tmp_path, SLIDER)
    assert "value: 120.0000005" in out.read_text(encoding="utf-8")
    assert run("check", str(out)).exit_code == 0


def test_a_turn_to_its_limit_as_printed_loads_again(tmp_path):
    """kr range prints the limit 57.2957795131 deg rounded, 57.2958: turned that much, the hinge saves and loads."""
    out = saved(tmp_path, HINGE)
    assert run("check", str(out)).exit_code == 0
    assert "about +z through (10, 0, 0): 0 deg to the upper limit" in run("range", str(out), "ARM").output


def test_whole_turns_without_limits_are_written_within_one_turn(tmp_path):
    """Two turns of 36,000 deg and a quarter: written as 90, the pose the same, and it loads (72,090 did not)."""
    out = saved(tmp_path, WHEEL)
    text = out.read_text(encoding="utf-8")
    assert "value: 90" in text
    assert run("check", str(out)).exit_code == 0
    assert "RL cv=(0, 0, 1)" in run("dof", str(out), "WHEEL").output
