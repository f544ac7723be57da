"""``kr solve``: placing unknown poses, moving nudged ones, the clashes, the file written, --json."""

from __future__ import annotations

import difflib
import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from kr.model.loader import load_assembly
from tests.cli.conftest import run

SOLVE = Path(__file__).resolve().parents[2] / "examples" / "solve"
EXAMPLES = SOLVE.parent


def copy(tmp_path: Path, name: str) -> Path:
    target = tmp_path / name
    shutil.copy(SOLVE / name, target)
    return target


def changed_lines(before: str, after: str) -> list[str]:
    return [line for line in difflib.ndiff(before.splitlines(), after.splitlines()) if line[:1] in "+-"]


class TestPinPlate:
    """examples/solve/pin-plate.yaml, worked by hand in its comment."""

    def test_places_both_and_says_what_the_cap_can_still_do(self, tmp_path):
        result = run("solve", str(copy(tmp_path, "pin-plate.yaml")))
        assert result.exit_code == 0, result.output
        lines = result.output.splitlines()
        assert lines[0].endswith("pin-plate.yaml: solved: 2 placed; every relation holds.")
        assert lines[1] == "  placed  PLATE at xyz (0, 0, 8)"
        assert lines[2] == "  placed  CAP at xyz (0, 0, 16); can still slide in the plane normal to z and turn about z"

    def test_writes_the_users_text_with_only_the_poses_changed(self, tmp_path):
        source = copy(tmp_path, "pin-plate.yaml")
        out = tmp_path / "solved.yaml"
        result = run("solve", str(source), "-o", str(out))
        assert result.exit_code == 0, result.output
        assert result.output.splitlines()[-1] == f"written: {out}"
        assert changed_lines(source.read_text(), out.read_text()) == [
            "-     pose: solve",
            "+     pose: {xyz: [0, 0, 8]}",
            "-     pose: solve   # somewhere on the plate",
            "+     pose: {xyz: [0, 0, 16]}   # somewhere on the plate",
        ]
        checked = run("check", str(out))
        assert checked.exit_code == 0 and "every relation holds" in checked.output
        assert run("dof", str(out), "PLATE").output.startswith("PLATE: FIX")
        assert run("dof", str(out), "CAP").output.startswith("CAP: TPR cv=(0, 0, 1)")

    def test_dash_writes_the_solved_file_to_stdout(self, tmp_path):
        result = run("solve", str(copy(tmp_path, "pin-plate.yaml")), "-o", "-")
        assert result.exit_code == 0, result.output
        assert "pose: {xyz: [0, 0, 8]}" in result.output and "placed" not in result.output

    def test_json(self, tmp_path):
        out = tmp_path / "solved.yaml"
        result = run("solve", str(copy(tmp_path, "pin-plate.yaml")), "-o", str(out), "--json")
        assert result.exit_code == 0, result.output
        data = json.loads(result.output)
        assert set(data) == {"file", "solved", "written", "objects", "clashes"}
        assert data["solved"] is True and data["written"] == str(out) and data["clashes"] == []
        plate, cap = data["objects"]
        assert set(plate) == {"name", "fate", "was", "objects", "pose", "matrix", "motion", "freedom"}
        assert (plate["name"], plate["fate"], plate["was"], plate["pose"]) == ("PLATE", "placed", "unknown",
                                                                               {"xyz": [0, 0, 8]})
        assert plate["freedom"]["code"] == "FIX" and plate["freedom"]["text"] == ""
        assert cap["freedom"]["code"] == "TPR" and cap["freedom"]["cv"] == [0.0, 0.0, 1.0]
        assert np.allclose(np.array(cap["matrix"])[:3, 3], [0, 0, 16])

    def test_the_same_file_gives_the_same_answer(self, tmp_path):
        source = str(copy(tmp_path, "pin-plate.yaml"))
        assert run("solve", source, "--json").output == run("solve", source, "--json").output


class TestClashes:
    """The hand-worked clashes of examples/solve/: each relation named at its place, with its miss."""

    def test_two_faces_that_cannot_both_be_met(self, tmp_path):
        source = copy(tmp_path, "squeeze.yaml")
        out = tmp_path / "out.yaml"
        result = run("solve", str(source), "-o", str(out))
        assert result.exit_code == 1, result.output
        lines = result.output.splitlines()
        assert lines[0].endswith("squeeze.yaml: cannot solve: a set of relations that cannot all hold.")
        assert lines[1] == "  these relations cannot all hold together (they close a loop through B, FLOOR and CEIL):"
        assert lines[2].endswith("squeeze.yaml:12:5: B.bottom against FLOOR.top: faces are 5 apart (must touch)")
        assert lines[3].endswith("squeeze.yaml:13:5: B.top against CEIL.bottom: faces are 5 apart (must touch)")
        assert lines[-1] == "nothing written" and not out.exists()

    def test_coaxial_fits_offset_on_one_rigid_body(self, tmp_path):
        result = run("solve", str(copy(tmp_path, "offset-pins.yaml")), "--json")
        assert result.exit_code == 1, result.output
        data = json.loads(result.output)
        assert data["solved"] is False and data["written"] is None
        assert [(o["name"], o["fate"], o["freedom"]) for o in data["objects"]] == [("PLATE", "clashing", None)]
        (clash,) = data["clashes"]
        assert set(clash) == {"why", "loop", "units", "relations"}
        assert set(clash["relations"][0]) == {"relation", "frame", "place", "misses"}
        assert clash["why"] == "together"
        assert [r["relation"] for r in clash["relations"]] == ["BASE.P1 fits PLATE.H1 (circular)",
                                                              "BASE.P2 fits PLATE.H2 (circular)"]
        assert [r["frame"] for r in clash["relations"]] == ["fit:BASE.P1:PLATE.H1", "fit:BASE.P2:PLATE.H2"]
        assert [r["place"].rsplit(":", 2)[1:] for r in clash["relations"]] == [["23", "5"], ["24", "5"]]
        assert [r["misses"] for r in clash["relations"]] == [["axes are 1 apart"], ["axes are 1 apart"]]

    def test_only_the_clashing_relations_are_named(self, tmp_path):
        # A third relation that can hold (a cap on the floor) is not part of the clash.
        text = (SOLVE / "squeeze.yaml").read_text() + "  - against: [CAP.bottom, FLOOR.top]\n"
        text = text.replace("relations:", "  CAP: {shape: block, size: [4, 4, 4], pose: solve}\nrelations:")
        path = tmp_path / "three.yaml"
        path.write_text(text)
        result = run("solve", str(path), "--json")
        assert result.exit_code == 1
        (clash,) = json.loads(result.output)["clashes"]
        assert [r["relation"] for r in clash["relations"]] == ["B.bottom against FLOOR.top", "B.top against CEIL.bottom"]

    def test_a_shaft_larger_than_its_hole_is_bad_input(self, tmp_path):
        # No pose mends it: the loader refuses it at its place before anything is solved.
        text = (SOLVE / "offset-pins.yaml").read_text().replace(
            "P1: {kind: shaft, at: [-11, 0, 13], axis: [0, 0, 1], radius: 2,",
            "P1: {kind: shaft, at: [-11, 0, 13], axis: [0, 0, 1], radius: 2.5,")
        path = tmp_path / "big.yaml"
        path.write_text(text)
        result = run("solve", str(path))
        assert result.exit_code == 2, result.output
        assert "big.yaml:23:5: BASE.P1 fits PLATE.H1: the shaft's radius 2.5 exceeds the hole's 2" in result.output


class TestCheckFindsClashes:
    """kr check runs the solver where poses are to solve or relations miss: a clash is an error at its places."""

    def test_on_a_file_with_poses_to_solve(self, tmp_path):
        result = run("check", str(copy(tmp_path, "squeeze.yaml")))
        assert result.exit_code == 2, result.output
        errors = [line for line in result.stderr.splitlines() if line.startswith("error: ")]
        assert [e.split("squeeze.yaml:")[1].split(": ")[0] for e in errors] == ["12:5", "13:5"]
        assert errors[0].endswith("B.bottom against FLOOR.top cannot hold together with B.top against CEIL.bottom "
                                  "(line 13): at the best poses found, faces are 5 apart (must touch)")
        assert result.stderr.splitlines()[-1].startswith("hint: no poses make these relations all hold together")

    def test_on_a_file_whose_given_poses_miss(self, tmp_path):
        path = tmp_path / "given.yaml"
        path.write_text((SOLVE / "squeeze.yaml").read_text().replace("pose: solve", "pose: {xyz: [0, 0, 5]}"))
        result = run("check", str(path), "--json")
        assert result.exit_code == 2
        messages = [e["message"] for e in json.loads(result.stdout)["errors"]]
        assert messages[0] == "B.top against CEIL.bottom: faces are 10 apart (must touch)"
        assert [m.split(" cannot hold together")[0] for m in messages[1:]] == ["B.bottom against FLOOR.top",
                                                                              "B.top against CEIL.bottom"]

    def test_a_file_that_solves_gets_no_clash(self, tmp_path):
        result = run("check", str(copy(tmp_path, "pin-plate.yaml")))
        assert result.exit_code == 0 and "2 objects need solving (PLATE, CAP)" in result.output


class TestNudged:
    """A file with no marks whose relations do not hold: the non-stationary bodies move, as little as possible."""

    def nudged(self, tmp_path: Path) -> Path:
        text = (EXAMPLES / "fig07a.yaml").read_text()
        model = load_assembly(EXAMPLES / "fig07a.yaml")
        body = next(n for n, o in model.objects.items() if not o.stationary and n == "B1")
        z = model.body2world[body][2, 3]
        assert f"xyz: [0, 0, {z:g}]" in text
        path = tmp_path / "nudged.yaml"
        path.write_text(text.replace(f"xyz: [0, 0, {z:g}]", f"xyz: [0.5, 0, {z + 0.01:g}]", 1))
        return path

    def test_check_refuses_it_and_solve_moves_it_back(self, tmp_path):
        path = self.nudged(tmp_path)
        assert run("check", str(path)).exit_code == 2
        out = tmp_path / "fixed.yaml"
        result = run("solve", str(path), "-o", str(out), "--json")
        assert result.exit_code == 0, result.output
        data = json.loads(result.output)
        moved = [o for o in data["objects"] if o["fate"] == "moved"]
        assert moved and all(o["motion"]["distance"] < 0.1 for o in moved)
        assert run("check", str(out)).exit_code == 0


class TestReviewed:
    """What the review of issue 10 found, each as it must read now."""

    def test_a_clash_inside_a_rigid_assembly_reads_as_one_sentence(self, tmp_path):
        path = tmp_path / "rigid.yaml"
        path.write_text("assembly: r\nobjects:\n  TABLE: {shape: block, size: [100, 100, 10], stationary: true}\n"
                        "  PAIR:\n    rigid: true\n    pose: solve\n    parts:\n"
                        "      A: {shape: block, size: [10, 10, 10]}\n"
                        "      B: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 11]}}\n"
                        "    relations:\n      - against: [B.bottom, A.top]\n"
                        "relations:\n  - against: [A.bottom, TABLE.top]\n")
        result = run("check", str(path))
        assert result.exit_code == 2
        assert result.stderr.splitlines()[0].endswith(
            "rigid.yaml:11:9: B.bottom against A.top: a relation inside PAIR, whose objects keep their poses "
            "relative to each other: faces are 1 apart (must touch)")

    def test_a_body_attached_to_a_stationary_one_is_not_said_to_move(self, tmp_path):
        path = tmp_path / "attached.yaml"
        path.write_text("assembly: a\nobjects:\n  TABLE: {shape: block, size: [100, 100, 10], stationary: true}\n"
                        "  A: {shape: block, size: [20, 20, 20], pose: solve}\nrelations:\n  - attached: [A, TABLE]\n")
        result = run("solve", str(path))
        assert result.exit_code == 0 and "can still" not in result.output

    def test_a_rough_pose_that_was_right_keeps_its_form_and_loses_only_its_mark(self, tmp_path):
        line = ("  B: {shape: block, size: [2, 2, 2], pose: {matrix: [[1, 0, 0, 3], [0, 1, 0, 0], [0, 0, 1, 1], "
                "[0, 0, 0, 1]], rough: true}}  # my guess")
        path = tmp_path / "right.yaml"
        path.write_text("assembly: a\nobjects:\n  FLOOR: {shape: block, size: [100, 100, 10], pose: {xyz: [0, 0, -5]}, "
                        "stationary: true}\n" + line + "\nrelations:\n  - against: [B.bottom, FLOOR.top]\n")
        out = tmp_path / "out.yaml"
        result = run("solve", str(path), "-o", str(out))
        assert result.exit_code == 0 and "nothing to move" in result.output
        assert changed_lines(path.read_text(), out.read_text()) == ["- " + line, "+ " + line.replace(", rough: true", "")]

    def test_stdout_cannot_take_both_the_file_and_the_json(self, tmp_path):
        result = run("solve", str(copy(tmp_path, "pin-plate.yaml")), "-o", "-", "--json")
        assert result.exit_code == 2 and "-o - and --json both print on stdout" in result.stderr


class TestBadInput:
    def test_a_missing_file(self, tmp_path):
        result = run("solve", str(tmp_path / "none.yaml"))
        assert result.exit_code == 2 and "none.yaml" in result.output

    def test_a_bad_value_is_placed(self, tmp_path):
        path = tmp_path / "bad.yaml"
        path.write_text("assembly: a\nobjects:\n  B: {shape: block, size: [1, 1, -1], pose: solve}\n")
        result = run("solve", str(path))
        assert result.exit_code == 2 and "bad.yaml:3:" in result.output and "Traceback" not in result.output

    @pytest.mark.parametrize("flag", [[], ["--json"]])
    def test_an_output_that_cannot_be_written(self, tmp_path, flag):
        blocker = tmp_path / "file"
        blocker.write_text("x")
        result = run("solve", str(copy(tmp_path, "pin-plate.yaml")), "-o", str(blocker / "out.yaml"), *flag)
        assert result.exit_code == 2 and "not written" in result.output


def test_a_mechanism_is_kept_as_it_is(tmp_path: Path):
    """A joint's bodies have their poses given: kr solve places a cap on the hinge's frame and keeps the door
    (it exited 2: "unknown feature 'FRAME'")."""
    path = tmp_path / "hinged.yaml"
    path.write_text("""assembly: hinged
objects:
  FRAME: {shape: block, size: [10, 10, 200], stationary: true}
  DOOR: {shape: block, size: [80, 4, 200], pose: {xyz: [46, 0, 0]}}
  CAP: {shape: block, size: [10, 10, 10], pose: solve}
relations:
  - joint: {kind: revolute, bodies: [FRAME, DOOR], origin: [5, 0, 0], axis: [0, 0, 1], limits: [0, 110]}
  - against: [CAP.bottom, FRAME.top]
""", encoding="utf-8")
    result = run("solve", str(path), "-o", str(tmp_path / "out.yaml"))
    assert result.exit_code == 0, result.output
    solved = load_assembly(tmp_path / "out.yaml")
    assert np.allclose(np.asarray(solved.body2world["CAP"])[:3, 3], [0, 0, 105])
    assert np.allclose(np.asarray(solved.body2world["DOOR"])[:3, 3], [46, 0, 0])
    assert [r.kind for r in solved.relations] == ["joint", "against"]
