"""Every example answers as worked out by hand (tests/kr/example_answers.py), through the CLI's JSON."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from cli.main import main
from tests.conftest import EXAMPLES
from tests.kr.example_answers import ANSWERS, GROUP_ORDERS, SAVED_ANSWERS, TASK_OUTCOMES


def run_json(*args: str) -> tuple[int, dict]:
    result = CliRunner().invoke(main, [*args, "--json"])
    assert result.exception is None or isinstance(result.exception, SystemExit), result.output
    return result.exit_code, json.loads(result.output)


def on_line(point, cv, expected_point) -> bool:
    """Is ``expected_point`` on the line through ``point`` along ``cv``?"""
    d = np.asarray(expected_point, float) - np.asarray(point, float)
    u = np.asarray(cv, float)
    return bool(np.linalg.norm(d - np.dot(d, u) * u) < 1e-6)


@pytest.mark.parametrize("case", ANSWERS, ids=[f"{a['file']}:{'+'.join(a['bodies'])}:{a['rules']}" for a in ANSWERS])
def test_dof(case):
    code, data = run_json("dof", str(EXAMPLES / case["file"]), *case["bodies"], "--rules", case["rules"])
    assert code == 0
    check_dof(case, data)


@pytest.mark.parametrize("case", SAVED_ANSWERS, ids=[f"{a['file']}:{'+'.join(a['bodies'])}" for a in SAVED_ANSWERS])
def test_dof_of_the_saved_state(case, tmp_path):
    """``kr run FILE --save SAVED``, then ``kr dof SAVED BODY...``: the assembled example answers as derived."""
    saved = tmp_path / "saved.yaml"
    result = CliRunner().invoke(main, ["run", str(EXAMPLES / case["file"]), "--keep-going", "--save", str(saved)])
    assert result.exit_code in (0, 1), result.output
    code, data = run_json("dof", str(saved), *case["bodies"], "--rules", case["rules"])
    assert code == 0
    check_dof(case, data)


def check_dof(case: dict, data: dict) -> None:
    """The JSON answer ``data`` is the hand-derived ``case``."""
    assert data["code"] == case["code"], case["note"]
    assert data["rules"] == case["rules"] and data["bodies"] == case["bodies"]
    if case["cv"] is None:
        assert data["cv"] is None
    else:
        assert np.allclose(np.abs(np.dot(data["cv"], case["cv"])), 1.0, atol=1e-9), (data["cv"], case["note"])
    if case["point"] is None:
        assert data["point"] is None
    elif "roll" in case:  # a line contact: the roll's direction, its line anywhere in the plane of roll and cv
        assert np.allclose(np.abs(np.dot(data["roll"], case["roll"])), 1.0, atol=1e-9), (data["roll"], case["note"])
        across = np.cross(data["cv"], data["roll"])
        assert abs(float(np.dot(np.subtract(data["point"], case["point"]), across))) < 1e-6, (data["point"], case["note"])
    elif case["code"] == "RP":  # the very point turned about
        assert np.allclose(data["point"], case["point"], atol=1e-6), (data["point"], case["note"])
    else:
        choices = [case["point"], *case.get("other_points", [])]  # a rule may keep either axis
        assert any(on_line(data["point"], data["cv"], p) for p in choices), (data["point"], case["note"])
    if "pitch" in case:
        assert np.isclose(data["pitch"], case["pitch"]), (data["pitch"], case["note"])


@pytest.mark.parametrize("case", GROUP_ORDERS, ids=[g["file"] for g in GROUP_ORDERS])
def test_cooperative_order(case):
    code, data = run_json("groups", str(EXAMPLES / case["file"]), case["body"])
    assert code == 0 and data["order"] == case["order"]


@pytest.mark.parametrize("case", TASK_OUTCOMES, ids=[t["file"] for t in TASK_OUTCOMES])
def test_tasks(case):
    code, data = run_json("run", str(EXAMPLES / case["file"]), "--keep-going")
    assert [t["status"] for t in data["tasks"]] == case["statuses"], case["note"]
    if "motions" in case:
        assert [[m["bodies"] for m in t["motions"]] for t in data["tasks"]] == case["motions"], case["note"]
    if "angles" in case:  # signed degrees about +z, turns kept (every rotation of these examples is about z)
        rotations = [[np.radians(m["angle"]) * np.asarray(m["axis"] or [0.0, 0.0, 1.0]) for m in t["motions"]]
                     for t in data["tasks"]]
        expected = [[np.radians(a) * np.array([0.0, 0.0, 1.0]) for a in t] for t in case["angles"]]
        assert [len(t) for t in rotations] == [len(t) for t in expected], case["note"]
        for got, want in zip(rotations, expected, strict=True):
            assert all(np.allclose(g, w, atol=1e-9) for g, w in zip(got, want, strict=True)), (got, case["note"])
    if "translations" in case:
        got_t = [[m["translation"] for m in t["motions"]] for t in data["tasks"]]
        assert [len(t) for t in got_t] == [len(t) for t in case["translations"]], case["note"]
        for got, want in zip(got_t, case["translations"], strict=True):
            assert all(np.allclose(g, w, atol=1e-9) for g, w in zip(got, want, strict=True)), (got, case["note"])
    assert code == (1 if "refused" in case["statuses"] else 0)
