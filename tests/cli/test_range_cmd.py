"""``kr range`` through click's runner: its text, its JSON document, a set moving together, bad input."""

from __future__ import annotations

import json

import pytest

from tests.cli.conftest import run
from tests.conftest import EXAMPLES


def example(name: str) -> str:
    return str(EXAMPLES / name)


def lines_of(*args: str) -> list[str]:
    result = run("range", *args)
    assert result.exit_code == 0, result.output
    return result.output.splitlines()


class TestText:
    """One line for the set and its code, then one per freedom and way."""

    def test_the_drawer(self):
        file = example("drawer.yaml")
        assert lines_of(file, "DRAWER") == [
            "DRAWER: TL cv=(1, 0, 0), 1 freedom",
            "  along +x: 40 to collision with CABINET (its solid BACK)",
            "  along -x: 60 to the end of the fits ROD1.shaft/DRAWER.H1 and ROD2.shaft/DRAWER.H2 "
            "(the shaft out of the hole)",
        ]

    def test_a_plane_contact_between_two_bodies(self):
        assert lines_of(example("fig07a.yaml"), "B1") == [
            "B1: TPR cv=(0, 0, 1), 3 freedoms",
            "  along +x: 50 to the edge of the face in contact (against B3.bottom B1.top)",
            "  along -x: 40 to the edge of the face in contact (against B3.bottom B1.top)",
            "  along +y: 30 to the edges of the faces in contact (against B2.top B1.bottom and against B3.bottom B1.top)",
            "  along -y: 30 to the edges of the faces in contact (against B2.top B1.bottom and against B3.bottom B1.top)",
            "  about +z through (0, 0, 10): unbounded (a whole turn is clear)",
            "  about -z through (0, 0, 10): unbounded (a whole turn is clear)",
        ]

    def test_a_door_shut_on_its_pin(self):
        assert lines_of(example("door-past-frame.yaml"), "DOOR") == [
            "DOOR: RL cv=(0, 0, 1) point=(0, 0, 0), 1 freedom",
            "  about +z through (0, 0, 0): 0 deg to collision with FRAME (its solid STOP)",
            "  about -z through (0, 0, 0): 111.0888 deg to collision with FRAME (its solid JAMB)",
        ]

    def test_a_hinge_at_its_limits(self):
        """A joint's limits stop a way, named in words (they printed as 'to joint-limit')."""
        assert lines_of(example("joints/door-hinge.yaml"), "DOOR") == [
            "DOOR: RL cv=(0, 0, 1) point=(5, 0, 0), 1 freedom",
            "  about +z through (5, 0, 0): 110 deg to the upper limit of the revolute joint FRAME DOOR (110 deg)",
            "  about -z through (5, 0, 0): 0 deg to the lower limit of the revolute joint FRAME DOOR (0 deg)",
        ]

    def test_a_screw(self):
        assert lines_of(example("bolted-joint-nut.yaml"), "NUT") == [
            "NUT: HEL cv=(0, 0, 1) point=(0, 0, 0) pitch=1.25, 1 freedom",
            "  screw about +z through (0, 0, 0), pitch 1.25: 900 deg (advancing 3.125) to collision with BASE",
            "  screw about -z through (0, 0, 0), pitch 1.25: 4860 deg (advancing 16.875) to the end of the thread "
            "SHANK.shaft/NUT.thread (the shaft out of the hole)",
        ]

    @pytest.mark.parametrize("file, body, line", [
        ("bolt.yaml", "NUT", "NUT: FIX, no freedom"),
        ("drawer.yaml", "ROD1", "ROD1: STATIONARY, no freedom"),
    ])
    def test_no_freedom(self, file, body, line):
        assert lines_of(example(file), body) == [line]

    def test_a_set_moving_together_in_a_saved_file(self, tmp_path):
        saved = tmp_path / "gearbox.yaml"
        assert run("run", example("gearbox.yaml"), "--save", str(saved)).exit_code == 0
        assert lines_of(str(saved), "SHAFT", "KEY", "GEAR") == [
            "SHAFT + KEY + GEAR: TLR cv=(1, 0, 0) point=(0, 0, 0), 2 freedoms",
            "  along +x: 10 to the end of the fit SHAFT.shaft/BRG1.H (the shaft out of the hole)",
            "  along -x: 8 to collision with BRG2",
            "  about +x through (0, 0, 0): unbounded (a whole turn is clear)",
            "  about -x through (0, 0, 0): unbounded (a whole turn is clear)",
        ]


class TestJson:
    """The ``--json`` document of docs/cli.md."""

    def test_the_document(self):
        result = run("range", example("drawer.yaml"), "DRAWER", "--json")
        assert result.exit_code == 0, result.output
        data = json.loads(result.output)
        assert list(data) == ["file", "bodies", "members", "code", "cv", "point", "twists", "centre", "freedoms"]
        assert data["file"] == example("drawer.yaml") and data["bodies"] == ["DRAWER"] and data["code"] == "TL"
        (slide,) = data["freedoms"]
        assert list(slide) == ["kind", "direction", "point", "twist", "plus", "minus"]
        assert slide["kind"] == "translate" and slide["direction"] == [1, 0, 0] and slide["point"] is None
        assert slide["plus"] == {"distance": 40, "stop": {"kind": "collision", "bodies": ["CABINET"],
                                                          "solids": ["BACK"], "relation": None, "end": None,
                                                          "bound": None}, "also": []}
        minus = slide["minus"]
        assert minus["distance"] == 60 and minus["stop"]["kind"] == "fit-end"
        assert minus["stop"]["relation"] == "fit:ROD1.shaft:DRAWER.H1" and minus["stop"]["end"] == "mouth"
        assert [s["relation"] for s in minus["also"]] == ["fit:ROD2.shaft:DRAWER.H2"]

    def test_turns_screws_and_unbounded_ways(self):
        turn = json.loads(run("range", example("fig07a.yaml"), "B1", "--json").output)["freedoms"][2]
        assert turn["kind"] == "rotate" and turn["point"] == [0, 0, 10]
        assert turn["plus"]["distance"] is None and turn["plus"]["stop"]["kind"] == "unbounded"
        assert turn["plus"]["stop"]["bound"] == "whole-turn"
        (screw,) = json.loads(run("range", example("bolt.yaml"), "BOLT", "--json").output)["freedoms"]
        assert screw["kind"] == "screw" and screw["pitch"] == 1.5 and screw["twist"][2] == 1
        assert screw["plus"]["distance"] == pytest.approx(2400) and screw["plus"]["advance"] == pytest.approx(10)
        assert screw["plus"]["stop"]["relation"] == "thread:BOLT.shaft:NUT.thread"

    def test_no_freedom_is_an_empty_list(self):
        data = json.loads(run("range", example("bolt.yaml"), "NUT", "--json").output)
        assert data["code"] == "FIX" and data["freedoms"] == [] and data["twists"] == []
        assert data["centre"] == [0, 0, -8]  # the nut's own, though it has nothing to turn about


class TestBadInput:
    """Refused with its place, exit 2, no traceback."""

    def test_an_unknown_body(self):
        result = run("range", example("drawer.yaml"), "NOPE")
        assert result.exit_code == 2
        assert result.stderr == (f"error: {example('drawer.yaml')}: unknown object 'NOPE' "
                                 "(objects: CABINET, BACK, ROD1, ROD2, DRAWER)\n")

    def test_an_unknown_body_with_json(self):
        result = run("range", example("drawer.yaml"), "NOPE", "--json")
        assert result.exit_code == 2
        assert json.loads(result.stdout)["error"]["type"] == "UnknownBodyError"

    def test_poses_to_solve_first(self):
        result = run("range", example("solve/pin-plate.yaml"), "CAP")
        assert result.exit_code == 2 and "Traceback" not in result.output
        assert "pin-plate.yaml:32:11: CAP's pose is unknown (pose: solve): run 'kr solve" in result.stderr

    def test_a_relation_that_does_not_hold(self, tmp_path):
        bad = tmp_path / "bad.yaml"
        bad.write_text((EXAMPLES / "fig07a.yaml").read_text(encoding="utf-8").replace("[5, 0, 25]", "[5, 0, 26]"),
                       encoding="utf-8")
        result = run("range", str(bad), "B1")
        assert result.exit_code == 2 and "Traceback" not in result.output
        assert result.stderr.startswith(f"error: {bad}:")

    def test_no_body(self):
        result = run("range", example("drawer.yaml"))
        assert result.exit_code == 2 and "Missing argument 'BODIES...'" in result.output
