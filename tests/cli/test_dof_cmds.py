"""``kr dof``, ``kr groups``, ``kr tree`` and ``kr demo`` through click's runner."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tests.cli.conftest import run
from tests.conftest import EXAMPLES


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

    def test_json_has_the_freedoms_and_their_twists(self):
        """Every answer says how many freedoms and gives them as world twists; a line contact its roll."""
        data = json.loads(run("dof", example("fig05.yaml"), "B2", "--json").output)
        assert data["freedoms"] == 1 and data["twists"] == [[0.0, 0.0, 0.0, 0.0, 1.0, 0.0]]
        roller = json.loads(run("dof", example("roller.yaml"), "ROLLER", "--json").output)
        assert roller["code"] == "TPRL" and roller["roll"] == [1.0, 0.0, 0.0] and roller["freedoms"] == 4
        rows = np.array(roller["twists"])
        rolling = np.array([1.0, 0.0, 0.0, 0.0, 10.0, 0.0]) / np.sqrt(101.0)  # about its own axis, 10 above
        assert np.allclose(rows.T @ (rows @ rolling), rolling)
        lifting = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 1.0])
        assert np.allclose(rows @ lifting, 0.0)
        paper = json.loads(run("dof", example("drawer.yaml"), "DRAWER", "--rules", "paper", "--json").output)
        assert paper["code"] == "TLR" and paper["freedoms"] == 1  # the exact motions, whatever the set says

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


class TestGloss:
    """The line after ``--`` says what is true of this answer: the code's meaning, then where it came from."""

    @pytest.mark.parametrize("file, body, line", [
        ("hinge.yaml", "LEAF1", "LEAF1: STATIONARY  -- never moves; attached to FRAME, which is declared stationary"),
        ("hinge.yaml", "FRAME", "FRAME: STATIONARY  -- never moves; declared stationary"),
        ("hinge.yaml", "HINGE", "HINGE: STATIONARY  -- never moves; has the part LEAF1, which is attached to FRAME, "
                                "which is declared stationary"),
        ("hinge.yaml", "LEAF2", "LEAF2: RL cv=(0, 0, 1) point=(100, 0, 0)  -- rotate about the axis CV through "
                                "POINT only; from circular-fit PIN.shaft LEAF2.H and against LEAF2.bottom LEAF1.top"),
        ("hinge.yaml", "PIN", "PIN: RL cv=(0, 0, 1) point=(100, 0, 0)  -- rotate about the axis CV through POINT "
                              "only; from restricted-fit PIN.shaft LEAF1.H (circular-fit PIN.shaft LEAF2.H adds nothing)"),
        ("fig05.yaml", "B2", "B2: TL cv=(0, 1, 0)  -- translate along CV only; from against B1.right B2.left and "
                             "against B2.bottom B3.top"),
        ("keyed.yaml", "BAR", "BAR: TL cv=(0, 0, 1)  -- translate along CV only; from key-fit BAR.tenon BASE.slot"),
    ], ids=["attached", "declared", "assembly-part-attached", "rl-from-plane-and-round-fit", "rl-from-restricted-fit",
            "tl-from-crossed-planes", "tl-from-key"])
    def test_one_body(self, file, body, line):
        """Each answer names what made it, not what its code usually comes from."""
        result = run("dof", example(file), body)
        assert result.exit_code == 0, result.output
        assert result.output == line + "\n"

    def test_several_bodies_name_where_the_chain_starts(self):
        """With several bodies the chain names the body it starts from."""
        out = run("dof", example("hinge.yaml"), "LEAF1", "LEAF2").output
        assert out.endswith("-- never moves; LEAF1 is attached to FRAME, which is declared stationary\n")

    def test_a_free_body(self, tmp_path):
        """A body with no relation is FREE, and the gloss says nothing constrains it."""
        path = tmp_path / "free.yaml"
        path.write_text("assembly: f\nobjects:\n  B: {shape: block, size: [1, 1, 1]}\n")
        assert run("dof", str(path), "B").output == "B: FREE  -- unconstrained: any motion; no relation constrains it\n"

    def test_explain_prints_each_axis_one_way(self):
        """The constraints listed read as the firings and the answer read them (canonical cv and point)."""
        out = run("dof", example("hinge.yaml"), "PIN", "--explain").output
        assert "cv=(0, 0, -1)" not in out and out.count("point=(100, 0, 0)") >= 3
        assert "restricted-fit PIN.shaft LEAF1.H -> RL cv=(0, 0, 1) point=(100, 0, 0)" in out

    def test_explain_names_who_is_declared_stationary(self):
        """The STATIONARY constraint is listed with the body declared stationary."""
        out = run("dof", example("hinge.yaml"), "LEAF1", "--explain").output
        assert "(FRAME declared stationary) -> STATIONARY" in out

    def test_json_says_where_from(self):
        """The JSON names the relations used, those that add nothing, and what holds a body still."""
        pin = json.loads(run("dof", example("hinge.yaml"), "PIN", "--json").output)
        assert pin["sources"] == ["fit:PIN.shaft:LEAF1.H"] and pin["redundant"] == ["fit:PIN.shaft:LEAF2.H"]
        assert pin["held_by"] is None
        hinge = json.loads(run("dof", example("hinge.yaml"), "HINGE", "--json").output)
        assert hinge["sources"] == [] and hinge["held_by"] == {"body": "FRAME", "links": [
            {"body": "HINGE", "link": "has-part", "to": "LEAF1"},
            {"body": "LEAF1", "link": "attached-to", "to": "FRAME"}]}

    def test_json_explain_has_the_firings_as_data(self):
        """With --explain the JSON has the constraints given and each firing as data."""
        data = json.loads(run("dof", example("fig05.yaml"), "B2", "--json", "--explain").output)
        assert isinstance(data["explain"], list)
        assert [c["source"] for c in data["constraints"]] == ["against:B1.right:B2.left", "against:B2.bottom:B3.top"]
        (firing,) = data["firings"]
        assert firing["rule"] == "tpr-tpr-crossed" and len(firing["matched"]) == 2
        assert firing["asserted"][0]["code"] == "TL" and firing["asserted"][0]["source"] is None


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

    def test_tree_json(self):
        """Nodes depth first with their parent's index, as the text draws them."""
        data = json.loads(run("tree", example("fig17.yaml"), "B1", "--depth", "2", "--json").output)
        assert data["body"] == "B1" and data["depth"] == 2
        assert [(n["index"], n["parent"], n["depth"], n["group"]) for n in data["nodes"]] == [
            (0, None, 0, ["B1"]), (1, 0, 1, ["B2"]), (2, 1, 2, ["B4"]), (3, 1, 2, ["B5"]), (4, 0, 1, ["B3"])]
        assert all(set(n) == {"index", "parent", "depth", "group", "stationary", "cut"} for n in data["nodes"])

    def test_tree_json_marks_stationary_and_cut_nodes(self):
        """Stationary leaves and nodes cut by --depth are marked."""
        nodes = json.loads(run("tree", example("piston.yaml"), "PISTON", "--json").output)["nodes"]
        assert any(n["group"] == ["ENGINE"] and n["stationary"] for n in nodes)
        cut = json.loads(run("tree", example("fig17.yaml"), "B1", "--depth", "0", "--json").output)["nodes"]
        assert cut == [{"index": 0, "parent": None, "depth": 0, "group": ["B1"], "stationary": False, "cut": True}]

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


def test_explain_with_the_exact_reference_says_no_rule_set_fired():
    """--rules exact --explain does not list 'rule firings (exact)' as if exact were a rule set."""
    result = run("dof", str(EXAMPLES / "fig05.yaml"), "B2", "--rules", "exact", "--explain")
    assert result.exit_code == 0, result.output
    assert "rule firings (exact)" not in result.output
    assert "rule firings: none (the exact twist-space reference answers, no rule set)" in result.output


def test_an_unknown_body_is_quoted_short_and_the_objects_listed_a_dozen_at_most(tmp_path):
    """A 100,000-character name gave a 100,068-character line listing every object."""
    path = tmp_path / "many.yaml"
    path.write_text("assembly: many\nobjects:\n"
                    + "".join(f"  B{i}: {{shape: block, size: [1, 1, 1], pose: {{xyz: [{2 * i}, 0, 0]}}}}\n"
                              for i in range(20)))
    result = run("dof", str(path), "Q" * 100_000)
    assert result.exit_code == 2
    assert len(result.output) < 300, result.output
    assert "(100000 characters)" in result.output and "B11, ... (20 in all)" in result.output
