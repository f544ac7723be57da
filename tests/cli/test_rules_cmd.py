"""``kr rules list|show|check`` through click's runner: output, JSON and exit codes."""

from __future__ import annotations

import json
from pathlib import Path

import yaml

import cli.rules_cmd  # noqa: F401  (adds the commands to the group)
from tests.cli.conftest import run


def test_list_names_each_shipped_set_on_a_line() -> None:
    """``kr rules list``: paper and default, each with its description."""
    result = run("rules", "list")
    assert result.exit_code == 0, result.output
    lines = {line.split()[0]: line for line in result.output.splitlines()}
    assert {"paper", "default"} <= set(lines)
    assert "nine" in lines["paper"] and "Exact" in lines["default"]


def test_list_json() -> None:
    """``kr rules list --json``: each set's name and description, and the default's name."""
    result = run("rules", "list", "--json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert set(data) == {"rule_sets", "default"} and data["default"] == "default"
    names = [s["name"] for s in data["rule_sets"]]
    assert {"paper", "default"} <= set(names) and names == sorted(names)
    assert all(set(s) == {"name", "description"} and s["description"] for s in data["rule_sets"])


def test_show_prints_the_rules_as_yaml_by_default() -> None:
    """``kr rules show paper``: YAML that reads back to the set's data, ten rules (rule 6 in two)."""
    result = run("rules", "show", "paper")
    assert result.exit_code == 0, result.output
    data = yaml.safe_load(result.output)
    assert data["name"] == "paper" and len(data["rules"]) == 10
    assert data["rules"][0]["description"].startswith("paper rule 7")


def test_show_json_is_one_document() -> None:
    """``--json`` prints exactly one JSON document with every rule of the set."""
    result = run("rules", "show", "default", "--json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert data["name"] == "default"
    names = [rule["name"] for rule in data["rules"]]
    assert "tlr-tlr-offset" in names and "hel-hel-same" in names
    assert data["facts"]["constraint"] == ["body", "code", "cv", "point", "pitch", "source"]


def test_show_a_file_by_path(tmp_path: Path) -> None:
    """A path is shown like a shipped name (extends resolved)."""
    path = tmp_path / "mine.yaml"
    path.write_text("name: mine\ndescription: default without threads\nextends: default\n"
                    "drop: [hel-hel-same, hel-hel-different]\n", encoding="utf-8")
    result = run("rules", "show", str(path), "--json")
    assert result.exit_code == 0, result.output
    names = [rule["name"] for rule in json.loads(result.output)["rules"]]
    assert "hel-hel-same" not in names and "tpr-tpr-crossed" in names


def test_check_default_agrees_exit_0() -> None:
    """``kr rules check default``: no disagreement, exit 0."""
    result = run("rules", "check", "default", "--cases", "600")
    assert result.exit_code == 0, result.output
    assert result.output.strip() == "rule set default: 600 cases, all agree with the exact reference"


def test_check_paper_disagrees_exit_1_with_smallest_examples() -> None:
    """``kr rules check paper``: exit 1; offset fits shown as TLR against the exact TL."""
    result = run("rules", "check", "paper", "--cases", "300")
    assert result.exit_code == 1, result.output
    assert result.output.startswith("rule set paper: 300 cases, ")
    assert "TLR & TLR (parallel, offset)" in result.output
    assert "(by rule-4-tlr-tlr-parallel)" in result.output
    assert "exact:     TL cv=(0, 0, 1)" in result.output


def test_check_json_shape() -> None:
    """JSON: rules, cases and disagreements with constraints, rules_say and exact."""
    result = run("rules", "check", "paper", "--cases", "300", "--seed", "4", "--json")
    assert result.exit_code == 1
    data = json.loads(result.output)
    assert data["rules"] == "paper" and data["cases"] == 300
    assert data["disagreements"]
    for d in data["disagreements"]:
        assert {"constraints", "rules_say", "exact"} <= set(d)
        assert all({"code", "cv", "point"} <= set(c) for c in d["constraints"])
        assert d["rules_say"]["code"] in ("UNRESOLVED", "TLR", "TL", "FIX", "RL", "TPR")
    offset = [d for d in data["disagreements"] if d["rules_say"]["code"] == "TLR" and d["exact"]["code"] == "TL"]
    assert offset and offset[0]["relation"] == {"direction": "parallel", "axes": "offset"}
    assert all(d["relation"] is None or set(d["relation"]) == {"direction", "axes"} for d in data["disagreements"])
    stuck = [d for d in data["disagreements"] if d["rules_say"]["code"] == "UNRESOLVED"]
    assert stuck and all(len(d["rules_say"]["remaining"]) >= 2 for d in stuck)
    agreed = json.loads(run("rules", "check", "default", "--cases", "50", "--json").output)
    assert agreed == {"rules": "default", "cases": 50, "disagreements": []}


def test_check_a_wrong_file_finds_its_mistake(tmp_path: Path) -> None:
    """A user's set that takes offset fits for coaxial (as the paper does) fails the check, exit 1."""
    path = tmp_path / "mine.yaml"
    path.write_text("name: mine\ndescription: default, but offset fits stay TLR\nextends: default\n"
                    "drop: [tlr-tlr-offset]\nreplace:\n  - name: tlr-tlr-coaxial\n    description: parallel is enough\n"
                    "    when:\n      - constraint: {body: '?b', code: TLR, cv: '?a1'}\n"
                    "      - constraint: {body: '?b', code: TLR, cv: '?a2'}\n        as: ?f2\n"
                    "      - test: parallel(?a1, ?a2)\n    then:\n      - retract: '?f2'\n", encoding="utf-8")
    result = run("rules", "check", str(path), "--cases", "300", "--json")
    assert result.exit_code == 1, result.output
    data = json.loads(result.output)
    assert data["rules"] == "mine"
    assert [(d["rules_say"]["code"], d["exact"]["code"]) for d in data["disagreements"]] == [("TLR", "TL")]


def test_unknown_set_is_bad_input() -> None:
    """An unknown name is exit 2 with one error line naming the shipped sets."""
    for command in ("show", "check"):
        result = run("rules", command, "no-such-set")
        assert result.exit_code == 2
        assert result.output.startswith("error: ") and "paper" in result.output


def test_broken_rule_file_is_reported_with_its_place(tmp_path: Path) -> None:
    """A broken rule file: exit 2, ``error: FILE:LINE:COL: ...`` for each problem."""
    path = tmp_path / "broken.yaml"
    path.write_text("name: broken\ndescription: x\nfacts:\n  constraint: [body, code, cv, point, pitch, source]\n"
                    "rules:\n  - name: r\n    description: x\n    when:\n      - constraint: {body: '?b', colour: red}\n"
                    "    then:\n      - retract: '?f'\n", encoding="utf-8")
    for command in ("show", "check"):
        result = run("rules", command, str(path))
        assert result.exit_code == 2, result.output
        lines = result.output.strip().splitlines()
        assert all(line.startswith(f"error: {path}:") for line in lines)
        assert any(f"{path}:9:" in line and "colour" in line for line in lines)
        assert "Traceback" not in result.output


def test_cases_must_be_positive() -> None:
    """``--cases 0`` is a usage error, exit 2."""
    result = run("rules", "check", "default", "--cases", "0")
    assert result.exit_code == 2 and result.output.startswith("error: ")


def test_check_prints_every_constraint_canonical():
    """A case's constraints print as the answers do (one axis, one form): canonical."""
    from kr.dof.rule_check import check_rules

    result = run("rules", "check", "paper", "--cases", "300")
    assert result.exit_code == 1
    written_otherwise = [c for d in check_rules("paper", cases=300).disagreements for c in d.constraints
                         if str(c) != str(c.canonical())]
    assert written_otherwise, "the cases hold constraints whose canonical form differs"
    for c in written_otherwise:
        assert f"     {c}\n" not in result.output
        assert f"     {c.canonical()}\n" in result.output
