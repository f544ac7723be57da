"""``kr plan --check``: the exploded program carried out, and the answer said (exit 1 if it does not rebuild)."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest

from kr.plan import planner, program
from kr.plan.program import Step
from tests.cli.conftest import run
from tests.conftest import ROOT

HOOKS = str(ROOT / "examples" / "plan" / "hooks.yaml")


def test_a_true_plan_is_checked():
    result = run("plan", HOOKS, "--check")
    assert result.exit_code == 0, result.output
    assert "checked: kr run on the exploded file rebuilds every pose and relation" in result.output


def test_the_json_says_checked_and_no_misses():
    data = json.loads(run("plan", HOOKS, "--check", "--json").output)
    assert data["checked"] is True
    assert data["check_misses"] == []


def test_without_check_the_keys_are_absent():
    data = json.loads(run("plan", HOOKS, "--json").output)
    assert "checked" not in data and "check_misses" not in data


def test_a_plan_that_does_not_rebuild_fails_the_check(monkeypatch: pytest.MonkeyPatch):
    # A broken planner (its last step's tasks lost) must be caught, not trusted.
    real = planner.steps_of

    def lossy(scene, removals):
        steps: list[Step] = real(scene, removals)
        last = steps[-1]
        return [*steps[:-1], replace(last, tasks=last.tasks[:-1])]

    monkeypatch.setattr(planner, "steps_of", lossy)
    result = run("plan", HOOKS, "--check")
    assert result.exit_code == 1, result.output
    assert "check FAILED: the exploded program does not rebuild the product (a bug in kr plan):" in result.output
    assert "  relation YA.bottom against FLOOR.top is not made" in result.output
    data = json.loads(run("plan", HOOKS, "--check", "--json").output)
    assert data["checked"] is False
    assert data["check_misses"] == ["relation YA.bottom against FLOOR.top is not made"]


EXAMPLES = ROOT / "examples"


def test_parts_beside_the_product_are_named_plainly():
    lines = run("plan", str(EXAMPLES / "bolted-joint.yaml"), "--tree").output.splitlines()
    assert lines[-1] == "    beside it: TOP (placed at step 1), BOLT (placed at step 2), NUT (placed at step 3)"


def test_one_step_builds():
    door = str(EXAMPLES / "door.yaml")
    assert run("plan", door).output.splitlines()[0] == f"{door}: 1 step builds door onto FRAME"


def test_dash_prints_the_plan_alone_as_yaml_and_json_with_it_is_a_usage_error():
    import yaml

    result = run("plan", HOOKS, "-o", "-")
    assert result.exit_code == 0
    assert yaml.safe_load(result.output) == json.loads(run("plan", HOOKS, "--json").output)
    refused = run("plan", HOOKS, "-o", "-", "--json")
    assert refused.exit_code == 2
    assert "-o - and --json both print on stdout" in refused.output


def test_a_layout_that_leaves_a_part_inside_a_stationary_body_fails_the_check(monkeypatch: pytest.MonkeyPatch):
    """kr run would move Y out of the lamp it waits in (the drivers let a motion leave an overlap): the check does not."""
    lamp = str(ROOT / "tests" / "kr" / "plan" / "cases" / "hooks-lamp.yaml")
    assert run("plan", lamp, "--check").exit_code == 0
    # The layout as it was: the subassembly's sphere laid out clear of the earlier paths only, not of the base.
    monkeypatch.setattr(program, "_add_solids", lambda product, scene, unit: None)
    result = run("plan", lamp, "--check")
    assert result.exit_code == 1, result.output
    assert "  LAMP and YA interpenetrate by 5.988407 where they wait" in result.output
