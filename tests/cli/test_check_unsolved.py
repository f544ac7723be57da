"""Files with poses to solve (``pose: solve``, ``rough: true``) on the command line: ``kr check`` says
which objects need solving; every command that builds a knowledge base refuses the file with that
advice (exit 2); a file refused only for relations that do not hold gets the hint that ``kr solve``
mends it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from tests.cli.conftest import run
from tests.conftest import EXAMPLES

#: A floor, a block to place on it, and a rough guess of a block to go on that one.
UNSOLVED = """\
assembly: states
objects:
  FLOOR: {shape: block, size: [100, 100, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  B1: {shape: block, size: [10, 10, 10], pose: solve}
  B2: {shape: block, size: [10, 10, 10], pose: {xyz: [3, 0, 17], rough: true}}
relations:
  - against: [B1.bottom, FLOOR.top]
  - against: [B2.bottom, B1.top]
"""

#: The same with every pose given, but B1 half a unit above the floor and B2 1.5 above B1.
NUDGED = (UNSOLVED.replace("pose: solve", "pose: {xyz: [0, 0, 5.5]}").replace(", rough: true", ""))

#: The keys ``kr check --json`` had before poses could be left to solve, in their order.
KEYS_BEFORE = ["assembly", "file", "objects", "features", "relations", "fits", "assemblies", "stationary", "tasks",
               "frames"]


@pytest.fixture
def unsolved(tmp_path: Path) -> str:
    path = tmp_path / "u.yaml"
    path.write_text(UNSOLVED)
    return str(path)


@pytest.fixture
def nudged(tmp_path: Path) -> str:
    path = tmp_path / "n.yaml"
    path.write_text(NUDGED)
    return str(path)


class TestCheck:
    """``kr check`` on a file with poses to solve: valid, the objects named, no frames built."""

    def test_text(self, unsolved):
        result = run("check", unsolved)
        assert result.exit_code == 0, result.output
        assert result.output.splitlines() == [
            f"{unsolved}: assembly 'states' is valid; 2 objects need solving (B1, B2): "
            f"run 'kr solve {unsolved}' to place them.",
            "  objects:    3 (3 block)",
            "  features:   18",
            "  relations:  2 (2 against)",
            "  assemblies: none",
            "  stationary: FLOOR",
            "  tasks:      0",
            "  frames:     not built until the poses are solved",
        ]

    def test_one_object(self, tmp_path):
        path = tmp_path / "one.yaml"
        path.write_text(UNSOLVED.replace(", rough: true", ""))
        first = run("check", str(path)).output.splitlines()[0]
        assert first.endswith(f"is valid; 1 object needs solving (B1): run 'kr solve {path}' to place it.")

    def test_many_objects_are_named_a_dozen_at_most(self, tmp_path):
        blocks = "".join(f"  C{i}: {{shape: block, size: [1, 1, 1], pose: solve}}\n" for i in range(20))
        path = tmp_path / "many.yaml"
        path.write_text(f"assembly: many\nobjects:\n{blocks}")
        first = run("check", str(path)).output.splitlines()[0]
        assert "20 objects need solving (C0, C1, C2, C3, C4, C5, C6, C7, C8, C9, C10, C11, ... (20 in all))" in first

    def test_json(self, unsolved):
        result = run("check", unsolved, "--json")
        assert result.exit_code == 0
        data = json.loads(result.output)
        assert list(data) == KEYS_BEFORE[:-1] + ["unsolved", "frames"]
        assert data["unsolved"] == ["B1", "B2"] and data["frames"] is None
        assert data["stationary"] == ["FLOOR"] and data["relations"] == {"total": 2, "against": 2}

    @pytest.mark.parametrize("name", ["fig05.yaml", "hinge.yaml", "piston.yaml"])
    def test_a_solved_file_keeps_every_key_and_has_unsolved_empty(self, name):
        """The keys of before, with their values, and unsolved always there: [] for a solved file."""
        data = json.loads(run("check", str(EXAMPLES / name), "--json").output)
        assert [k for k in data if k != "unsolved"] == KEYS_BEFORE
        assert data["unsolved"] == []
        assert isinstance(data["frames"], int) and data["frames"] > 0
        text = run("check", str(EXAMPLES / name)).output
        assert "every relation holds in the poses given." in text
        assert f"  frames:     {data['frames']} in the semantic network" in text

    def test_a_wrong_marking_is_refused_at_its_place(self, tmp_path):
        path = tmp_path / "w.yaml"
        path.write_text(UNSOLVED.replace("stationary: true", "stationary: true, pose: solve").replace(
            "pose: {xyz: [0, 0, -5]}, ", ""))
        result = run("check", str(path))
        assert result.exit_code == 2
        assert result.output == (f"error: {path}:3:71: 'pose: solve' on FLOOR: a stationary object's pose "
                                 "must be given\n")


class TestHint:
    """A file refused only for relations that moving the bodies can mend ends with the hint of ``kr solve``."""

    def test_relations_that_do_not_hold(self, nudged):
        result = run("check", nudged)
        assert result.exit_code == 2
        assert result.output.splitlines() == [
            f"error: {nudged}:7:5: B1.bottom against FLOOR.top: faces are 0.5 apart (must touch)",
            f"error: {nudged}:8:5: B2.bottom against B1.top: faces are 1.5 apart (must touch)",
            f"hint: 'kr solve {nudged}' can move the bodies until the relations hold",
        ]

    def test_json_keeps_its_error_document(self, nudged):
        """With --json the document on stdout is the error document as ever; the hint is on stderr."""
        result = run("check", nudged, "--json")
        assert result.exit_code == 2
        document = json.loads(result.stdout)
        assert [e["message"] for e in document["errors"]] == [
            "B1.bottom against FLOOR.top: faces are 0.5 apart (must touch)",
            "B2.bottom against B1.top: faces are 1.5 apart (must touch)"]
        assert result.stderr.splitlines()[-1] == f"hint: 'kr solve {nudged}' can move the bodies until the relations hold"

    def test_an_unsolved_file_with_a_given_relation_missing(self, tmp_path):
        """Relations between given poses must hold even when other poses are left to solve."""
        path = tmp_path / "m.yaml"
        path.write_text(UNSOLVED.replace(
            "relations:", "  B3: {shape: block, size: [10, 10, 10], pose: {xyz: [40, 0, 6]}}\nrelations:")
            + "  - against: [B3.bottom, FLOOR.top]\n")
        result = run("check", str(path))
        assert result.exit_code == 2
        assert result.output.splitlines() == [
            f"error: {path}:10:5: B3.bottom against FLOOR.top: faces are 1 apart (must touch)",
            f"hint: 'kr solve {path}' can move the bodies until the relations hold",
        ]

    @pytest.mark.parametrize("change", [
        ("size: [10, 10, 10], pose: {xyz: [3", "size: [10, 10, 10], colour: red, pose: {xyz: [3"),
        ("against: [B2.bottom, B1.top]", "against: [B2.bottom, B1.nose]"),
    ], ids=["unknown-key", "unknown-feature"])
    def test_no_hint_beside_other_problems(self, nudged, change):
        text = Path(nudged).read_text().replace(*change)
        Path(nudged).write_text(text)
        result = run("check", nudged)
        assert result.exit_code == 2
        assert result.output.startswith("error: ") and "hint:" not in result.output

    def test_no_hint_for_sizes_that_fit_in_no_pose(self, tmp_path):
        """A shaft too large for its hole: no motion mends it, so no hint."""
        path = tmp_path / "s.yaml"
        path.write_text("assembly: s\nobjects:\n  H:\n    shape: block\n    size: [10, 10, 10]\n    features:\n"
                        "      h: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 2, depth: 5}\n"
                        "  S: {shape: cylinder, radius: 2.5, length: 10, pose: {xyz: [0, 0, 9]}}\n"
                        "relations:\n  - fit: [S.shaft, H.h]\n")
        result = run("check", str(path))
        assert result.exit_code == 2 and "exceeds the hole's 2 by 0.5" in result.output
        assert "hint:" not in result.output

    @pytest.mark.parametrize("command", [["dof", "B1"], ["show"]], ids=["dof", "show"])
    def test_the_hint_is_checks_alone(self, nudged, command):
        result = run(command[0], nudged, *command[1:])
        assert result.exit_code == 2 and "hint:" not in result.output


#: Every command that builds a knowledge base, with what it needs besides FILE.
COMMANDS = {
    "show": [], "show-frame": ["B1"], "query": ["B1", "dof"], "find": [], "dof": ["B1"], "groups": ["B1"],
    "tree": ["B1"], "run": [], "export": ["--format", "json", "-o", "{tmp}/out.png"], "plot": ["-o", "{tmp}/out.png"], "shell": [],
    "range": ["B1"], "plan": [],
}


@pytest.mark.parametrize("command", list(COMMANDS), ids=list(COMMANDS))
def test_every_command_that_builds_a_knowledge_base_refuses(command, unsolved, tmp_path):
    """Each with the advice to solve first, one line per object at its pose, exit 2, nothing written."""
    name = command.split("-")[0]
    args = [a.replace("{tmp}", str(tmp_path)) for a in COMMANDS[command]]
    result = run(name, unsolved, *args, input="quit\n" if name == "shell" else None)
    assert result.exit_code == 2, result.output
    assert result.output.splitlines() == [
        f"error: {unsolved}:4:48: B1's pose is unknown (pose: solve): run 'kr solve {unsolved}' to place it",
        f"error: {unsolved}:5:48: B2's pose is a rough guess (rough: true): run 'kr solve {unsolved}' to place it",
    ]
    assert not (tmp_path / "out.png").exists()


@pytest.mark.parametrize("command", ["show", "dof", "run"])
def test_the_refusal_in_json(command, unsolved):
    args = ["B1"] if command == "dof" else []
    result = run(command, unsolved, *args, "--json")
    assert result.exit_code == 2
    document = json.loads(result.stdout)
    assert document["error"]["type"] == "LoadError"
    assert [(e["line"], e["column"]) for e in document["errors"]] == [(4, 48), (5, 48)]
    assert document["errors"][0]["message"] == f"B1's pose is unknown (pose: solve): run 'kr solve {unsolved}' to place it"
