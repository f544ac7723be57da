"""``kr dof``, ``kr groups``, ``kr tree`` and ``kr demo`` through click's runner."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner

from cli.main import main

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def run(*args: str):
    return CliRunner().invoke(main, list(args))


def example(name: str) -> str:
    return str(EXAMPLES / name)


class TestDof:
    """``kr dof`` as the CLI contract says."""

    def test_json_shape(self):
        result = run("dof", example("fig05.yaml"), "B2", "--json")
        assert result.exit_code == 0, result.output
        data = json.loads(result.output)
        assert data["bodies"] == ["B2"] and data["code"] == "TL" and data["rules"] == "default"
        assert np.allclose(np.abs(data["cv"]), [0, 1, 0]) and data["point"] is None

    def test_text_and_explain(self):
        result = run("dof", example("fig05.yaml"), "B2", "--explain")
        assert result.exit_code == 0, result.output
        out = result.output
        assert "against B1.right B2.left -> TPR" in out
        assert "rule firings (default):" in out
        assert out.strip().splitlines()[-1].startswith("B2: TL cv=(0, 1, 0)")

    def test_several_bodies(self):
        data = json.loads(run("dof", example("fig05-b4.yaml"), "B2", "B4", "--json").output)
        assert data["bodies"] == ["B2", "B4"] and data["code"] == "TL"
        assert np.allclose(np.abs(data["cv"]), [0, 1, 0])

    def test_paper_rules(self):
        data = json.loads(run("dof", example("fig05-b4.yaml"), "B2", "--rules", "paper", "--json").output)
        assert data["rules"] == "paper" and data["code"] == "UNRESOLVED"
        assert len(data["remaining"]) == 2

    @pytest.mark.parametrize("args, message", [
        (("B9",), "unknown object 'B9'"),
        (("B2", "--rules", "no-such-set"), "no-such-set"),
    ])
    def test_bad_input(self, args, message):
        result = run("dof", example("fig05.yaml"), *args)
        assert result.exit_code == 2, result.output
        assert result.output.startswith("error: ") and message in result.output


class TestGroupsTree:
    """``kr groups`` and ``kr tree``."""

    def test_groups_json(self):
        data = json.loads(run("groups", example("fig05.yaml"), "B2", "--json").output)
        assert data == {"body": "B2", "attached": ["B2"],
                        "order": [["B2"], ["B2", "B1"], ["B2", "B3"], ["B2", "B1", "B3"]]}

    def test_groups_limit(self):
        data = json.loads(run("groups", example("fig05.yaml"), "B2", "--json", "--limit", "1").output)
        assert data["order"] == [["B2"]]

    def test_tree(self):
        result = run("tree", example("fig05.yaml"), "B2")
        assert result.exit_code == 0, result.output
        assert result.output.strip().splitlines() == ["B2", "├── B1", "└── B3"]

    def test_tree_stops_at_stationary_bodies(self):
        result = run("tree", example("piston.yaml"), "PISTON")
        assert result.exit_code == 0, result.output
        assert "ENGINE (stationary)" in result.output


class TestDemo:
    """``kr demo`` tells the story with computed answers."""

    def test_story(self):
        result = run("demo")
        assert result.exit_code == 0, result.output
        out = result.output
        assert "B2.dof comes from: the if-needed demon of physical-object" in out
        assert "B2.dof = TL cv=(0, 1, 0)" in out
        assert "B2.dof now comes from: its own value" in out
        assert "B2.dof = FIX" in out
        assert "paper rule set:   DRAWER: TLR" in out
        assert "default rule set: DRAWER: TL" in out
        assert "done: B4 moved: translate (0, -20, 0)" in out  # establish-against
        assert "done: B2, B4 moved: translate (0, 5, 0)" in out  # a cooperative move
        assert "done: PEG moved: translate (0, 0, -38)" in out  # insert
        assert "refused: move PEG" in out and "blocked by fit:PEG.shaft:B3.H1" in out
        assert "(the knowledge base is exactly as before: True)" in out


class TestAssemblyNames:
    """An assembly named as a body stands for all its parts, in dof, groups and tree alike."""

    def test_groups_and_tree_of_a_mechanism(self):
        data = json.loads(run("groups", example("hinge.yaml"), "HINGE", "--json").output)
        assert data["attached"] == ["FRAME", "LEAF1", "LEAF2", "PIN"]
        assert data["order"] == []  # LEAF1 is attached to the stationary FRAME
        dof = json.loads(run("dof", example("hinge.yaml"), "HINGE", "--json").output)
        assert set(dof["members"]) >= {"LEAF1", "LEAF2", "PIN"} and dof["code"] == "STATIONARY"

    def test_groups_of_a_free_mechanism(self, tmp_path):
        path = tmp_path / "m.yaml"
        path.write_text("assembly: m\nobjects:\n  M:\n    parts:\n      P1: {shape: block, size: [10, 10, 10]}\n"
                        "      P2: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 10]}}\n"
                        "    relations:\n      - against: [P2.bottom, P1.top]\n"
                        "  N: {shape: block, size: [10, 10, 10], pose: {xyz: [10, 0, 0]}}\n"
                        "relations:\n  - against: [N.left, P1.right]\n")
        data = json.loads(run("groups", str(path), "M", "--json").output)
        assert data["attached"] == ["P1", "P2"] and data["order"] == [["P1", "P2"], ["P1", "P2", "N"]]
        assert run("tree", str(path), "M").output.strip().splitlines() == ["P1+P2", "└── N"]


def test_rules_are_checked_even_when_no_question_needs_them():
    result = run("run", example("fig05.yaml"), "--rules", "nonsense")
    assert result.exit_code == 2 and "nonsense" in result.output
