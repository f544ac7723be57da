"""``kr check``, ``kr show``, ``kr query``, ``kr find`` through click's runner."""

from __future__ import annotations

import json

import pytest

from tests.cli.conftest import run
from tests.conftest import EXAMPLES

FIG5 = str(EXAMPLES / "fig05.yaml")




class TestCheck:
    """``kr check``: a summary or every error with its place."""

    def test_summary(self):
        result = run("check", FIG5)
        assert result.exit_code == 0, result.output
        assert "every relation holds" in result.output
        assert "objects:    3 (3 block)" in result.output
        assert "relations:  2 (2 against)" in result.output

    def test_json(self):
        data = json.loads(run("check", FIG5, "--json").output)
        assert data["objects"] == {"total": 3, "block": 3}
        assert data["stationary"] == []
        assert json.loads(run("check", str(EXAMPLES / "piston.yaml"), "--json").output)["stationary"] == ["ENGINE"]

    def test_json_keys_are_identifiers(self):
        """Relation kinds are keys as written in files; fit kinds have a table of their own."""
        data = json.loads(run("check", str(EXAMPLES / "hinge.yaml"), "--json").output)
        assert data["relations"] == {"total": 4, "against": 1, "attached": 1, "fit": 2}
        assert data["fits"] == {"circular": 1, "restricted": 1}
        text = run("check", str(EXAMPLES / "hinge.yaml")).output
        assert "relations:  4 (1 against, 1 attached, 1 fit (circular), 1 fit (restricted))" in text

    def test_errors_have_places_and_exit_2(self, tmp_path):
        bad = tmp_path / "bad.yaml"
        bad.write_text("assembly: x\nobjects:\n  B1: {shape: block, size: [1, 1, 1], colour: red}\n"
                       "  B2: {shape: blob}\n")
        result = run("check", str(bad))
        assert result.exit_code == 2
        lines = result.output.strip().splitlines()
        assert len(lines) == 2, result.output
        assert all(line.startswith(f"error: {bad}:") for line in lines)
        assert "colour" in lines[0] and ":3:" in lines[0]
        assert "Traceback" not in result.output

    def test_missing_file(self, tmp_path):
        result = run("check", str(tmp_path / "nope.yaml"))
        assert result.exit_code == 2 and result.output.startswith("error: ")


class TestShow:
    """``kr show``: frames with their kinds; one frame's slots with sources and demons."""

    def test_every_frame_with_its_kind(self):
        result = run("show", FIG5)
        assert result.exit_code == 0
        lines = {line.split()[0]: line for line in result.output.splitlines()}
        assert "block < primitive < physical-object < thing" in lines["B2"]
        assert "TPR < constraint < thing" in lines["c:B2:against:B1.right:B2.left"]

    def test_slot_sources_and_demons(self):
        result = run("show", FIG5, "B2")
        assert result.exit_code == 0, result.output
        out = result.output
        assert "stationary: false\n      default from physical-object" in out
        assert "dof: {code: TL" in out
        assert "computed by if-needed demon 'compute-dof' of physical-object" in out
        assert "if_added: group-changed" in out

    def test_unknown_frame(self):
        result = run("show", FIG5, "B9")
        assert result.exit_code == 2 and "no frame 'B9'" in result.output


class TestQueryFind:
    """``kr query`` runs if-needed demons; ``kr find`` filters by kind and slot values."""

    def test_query_dof(self):
        data = json.loads(run("query", FIG5, "B2", "dof", "--json").output)
        assert data["values"][0]["code"] == "TL"

    def test_query_world_axis(self):
        result = run("query", FIG5, "B1.right", "world_axis")
        assert result.output.strip() == "(1, 0, 0)"

    def test_query_unknown_slot(self):
        result = run("query", FIG5, "B2", "colour")
        assert result.exit_code == 2 and "colour" in result.output

    def test_find(self):
        assert run("find", FIG5, "--ako", "block").output.split() == ["B3", "B2", "B1"]
        assert run("find", FIG5, "--where", "stationary=false").output.split() == ["B3", "B2", "B1"]
        assert run("find", str(EXAMPLES / "piston.yaml"), "--where", "stationary=true").output.split() == ["ENGINE"]
        out = run("find", FIG5, "--ako", "constraint", "--where", "body=B2").output.split()
        assert sorted(out) == ["c:B2:against:B1.right:B2.left", "c:B2:against:B2.bottom:B3.top"]

    @pytest.mark.parametrize("args", [("--where", "oops"), ("--ako", "nothing")])
    def test_find_bad_input(self, args):
        result = run("find", FIG5, *args)
        assert result.exit_code == 2 and result.output.startswith("error: ")


class TestKinds:
    """Generic frames can be shown and queried; their computed slots are empty, not errors."""

    def test_show_a_kind(self):
        result = run("show", FIG5, "block-top")
        assert result.exit_code == 0, result.output
        assert "axis: (0, 0, 1)" in result.output and "(generic; face < feature < thing)" in result.output

    def test_query_a_kind_computes_nothing_that_instances_would_inherit(self):
        assert run("query", FIG5, "block", "dof").output == ""
        assert json.loads(run("query", FIG5, "B2", "dof", "--json").output)["values"][0]["code"] == "TL"

    def test_find_with_a_nested_value(self):
        out = run("find", FIG5, "--where", "pose=[[1,0,0,0],[0,1,0,0],[0,0,1,10],[0,0,0,1]]").output.split()
        assert out == ["B2"]

    @pytest.mark.parametrize("value", ["[" * 5000, "{a: " * 3000, "!!python/object:os.system x", "a: b: c"])
    def test_find_with_a_value_that_is_not_plain_yaml_matches_it_as_text(self, value):
        """A value nested deeper than the reader allows, or not YAML at all, is text (was a RecursionError)."""
        result = run("find", FIG5, "--where", f"size={value}")
        assert result.exit_code == 0 and result.output == ""


def test_an_empty_assembly_is_refused(tmp_path):
    path = tmp_path / "e.yaml"
    path.write_text("assembly: e\nobjects:\n  A: {parts: {}}\n")
    result = run("check", str(path))
    assert result.exit_code == 2 and "expected assembly A to have at least one part" in result.output
