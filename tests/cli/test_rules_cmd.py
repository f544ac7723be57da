"""``kr rules list|show|check`` through click's runner: output, JSON and exit codes."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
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
    assert data["facts"]["constraint"] == ["body", "code", "cv", "point", "pitch", "source", "roll"]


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


# -- hostile rule files (issue 13): bounded, refused through every command with a place and no traceback --

FIG05 = str(Path(__file__).resolve().parents[2] / "examples" / "fig05.yaml")


def _test_rule(test: str) -> str:
    """A set whose one rule tests ``test`` on any constraint (quoted for YAML)."""
    return ("name: hostile\ndescription: a hostile test\nrules:\n  - name: big\n    description: a long test\n"
            f"    when:\n      - constraint: {{body: '?b'}}\n      - test: \"{test}\"\n"
            "    then:\n      - assert: {constraint: {body: '?b', code: FIX}}\n")


SQUARING = """\
name: squaring
description: a counter squared until it is too large
rules:
  - name: seed
    description: one counter
    salience: 10
    when: [{constraint: {body: "?b"}}, {not: {counter: {}}}]
    then: [{assert: {counter: {n: 3}}}]
  - name: square
    description: the counter squared, forever
    when:
      - counter: {n: "?n"}
        as: ?c
    then: [{modify: {"?c": {n: "= ?n * ?n"}}}]
"""

JOIN4 = """\
name: join4
description: four hundred items, then a four-pattern join that never fires
rules:
  - name: seed
    description: one counter
    salience: 10
    when: [{constraint: {body: "?b"}}, {not: {counter: {}}}]
    then: [{assert: {counter: {n: 0}}}]
  - name: grow
    description: the counter makes an item and goes up, to 400
    salience: 10
    when:
      - counter: {n: "?n"}
        as: ?c
      - test: ?n < 400
    then: [{assert: {item: {k: "?n"}}}, {modify: {"?c": {n: "= ?n + 1"}}}]
  - name: never
    description: four items whose keys sum below zero (none)
    when:
      - item: {k: "?a"}
      - item: {k: "?b"}
      - item: {k: "?c"}
      - item: {k: "?d"}
      - test: ?a + ?b + ?c + ?d < 0
    then: [{assert: {item: {k: -1}}}]
"""

HOSTILE = {  # name: (text of the file, what the message says, refused at load?)
    "plus-chain": (_test_rule(" + ".join(["1"] * 600) + " > 0"), "at most 32 levels deep", True),
    "and-chain": (_test_rule(" and ".join(["true"] * 600)), "at most 32 levels deep", True),
    "times-chain": (_test_rule(" * ".join(["1"] * 600) + " > 0"), "at most 32 levels deep", True),
    "index-chain": (_test_rule("len(?b" + "[0]" * 600 + ") > 0"), "at most 32 levels deep", True),
    "plus-chain-1200": (_test_rule(" + ".join(["1"] * 1200) + " > 0"), "at most 32 levels deep", True),
    "4300-digit-products": (_test_rule(" * ".join(["9" * 4300] * 300) + " > 0"), "at most 100,000 characters", True),
    "a-20-digit-literal": (_test_rule("9" * 20 + " * 2 > 0"), "expected an integer of at most 9223372036854775807",
                           True),
    "a-10-MB-string": (_test_rule("'" + "a" * 10_000_000 + "' == ?b"), "at most 100,000 characters", True),
    "a-long-string": (_test_rule("'" + "a" * 2_000 + "' == ?b"), "a string of at most 1,000 characters", True),
    "squared-past-64-bits": (SQUARING, "'*' expected an integer result within", False),
    "a-join-that-never-fires": (JOIN4, "expected the joins to try at most 1,000,000 partial matches", False),
    "passwd": ("root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n",
               "expected a mapping with name, description and rules, got text (a single scalar)", True),
}


def _command(command: str, path: Path) -> tuple[str, ...]:
    if command == "dof":
        return ("dof", FIG05, "B2", "--rules", str(path))
    return ("rules", command, str(path)) + (("--cases", "3") if command == "check" else ())


def _assert_refused(result, path: Path, message: str) -> None:
    assert result.exit_code == 2, result.output[-2000:]
    assert "Traceback" not in result.output
    assert result.exception is None or isinstance(result.exception, SystemExit), repr(result.exception)
    lines = result.output.strip().splitlines()
    assert lines and all(line.startswith("error: ") and len(line) < 1_000 for line in lines), lines[:3]
    last = lines[-1]
    assert re.match(rf"error: {re.escape(str(path))}:\d+:\d+: ", last), last
    assert message in last, last


@pytest.mark.parametrize("command", ["show", "check", "dof"])
@pytest.mark.parametrize("case", list(HOSTILE), ids=list(HOSTILE))
def test_hostile_rule_files_are_refused_with_their_place(tmp_path: Path, case: str, command: str) -> None:
    """Each hostile file: exit 2, ``error: FILE:LINE:COL:`` naming the bound, short lines, no traceback."""
    text, message, at_load = HOSTILE[case]
    path = tmp_path / f"{case}.yaml"
    path.write_text(text, encoding="utf-8")
    result = run(*_command(command, path))
    if command == "show" and not at_load:  # a bound of the run: the set itself shows
        assert result.exit_code == 0, result.output
        return
    _assert_refused(result, path, message)
    assert "root:x" not in result.output and "aaaaaaaaaa" * 10 not in result.output


@pytest.mark.parametrize("command", ["show", "check", "dof"])
def test_a_long_chain_of_extends_is_refused(tmp_path: Path, command: str) -> None:
    """350 files, each extending the next (a RecursionError before): refused at the 16th extends."""
    for i in range(350):
        (tmp_path / f"c{i}.yaml").write_text(f"name: c{i}\ndescription: link {i}\nextends: c{i + 1}.yaml\n",
                                             encoding="utf-8")
    (tmp_path / "c350.yaml").write_text(_test_rule("?b == ?b"), encoding="utf-8")
    result = run(*_command(command, tmp_path / "c0.yaml"))
    assert result.exit_code == 2 and "Traceback" not in result.output, result.output[-2000:]
    lines = result.output.strip().splitlines()
    assert len(lines) == 17 and all(re.match(r"error: \S+:3:10: extends: ", line) for line in lines)
    assert lines[-1].endswith("expected a chain of at most 16 extends, got more (c0.yaml -> ... -> c16.yaml -> c17.yaml)")
