"""A product whose bodies interpenetrate where they are (no fit joining them) has no sequence, and says so."""

from __future__ import annotations

import json

import pytest

from kr.model.loader import parse_assembly
from kr.plan.planner import Interlocked, plan
from tests.cli.conftest import run

FILE = """\
assembly: overlap
objects:
  FLOOR: {shape: block, size: [100, 100, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  A: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 5]}}
  B: {shape: block, size: [10, 10, 10], pose: {xyz: [8, 0, 5]}}
relations:
  - against: [A.bottom, FLOOR.top]
  - against: [B.bottom, FLOOR.top]
"""


def test_interpenetrating_blocks_are_named_with_the_depth():
    with pytest.raises(Interlocked) as err:
        plan(parse_assembly(FILE))
    assert err.value.clashes == (("A", "B", pytest.approx(2.0)),)
    assert err.value.core == ("A", "B")
    assert "A and B interpenetrate by 2 where they are, and no fit joins them" in str(err.value)


def test_blocks_that_only_touch_plan():
    assert len(plan(parse_assembly(FILE.replace("[8, 0, 5]", "[10, 0, 5]"))).steps) == 2


def test_a_shaft_in_its_hole_is_no_clash():
    # The piston's crank lies inside the engine block, which it is fitted to: that is allowed.
    from tests.conftest import ROOT
    from tests.kr.solve.helpers import assembled
    assert plan(assembled(ROOT / "examples" / "piston.yaml")).steps


def test_the_cli_says_it_and_exits_1(tmp_path):
    path = tmp_path / "overlap.yaml"
    path.write_text(FILE, encoding="utf-8")
    result = run("plan", str(path))
    assert result.exit_code == 1
    assert result.output.splitlines()[:2] == [
        f"{path}: no assembly sequence: bodies interpenetrate where they are, and no fit joins them",
        " * A and B interpenetrate by 2"]
    data = json.loads(run("plan", str(path), "--json").output)
    assert data["clashes"] == [{"bodies": ["A", "B"], "depth": 2.0}]
    assert data["interlocked"] == ["A", "B"]
