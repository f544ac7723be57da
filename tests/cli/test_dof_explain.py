"""``kr dof --explain``'s redundant relations and freedoms lacked, in text and JSON, and nothing without it."""

from __future__ import annotations

import json

import pytest
from click.testing import CliRunner

import kr.kb.dof_explain
from cli.main import main
from tests.cli.conftest import run
from tests.conftest import EXAMPLES

FIG05_B4 = str(EXAMPLES / "fig05-b4.yaml")

#: What fig05-b4's B2 prints after the firings: nothing redundant, all six taken, each by the faces that
#: forbid it (worked from the geometry: B1 normal x, B3 normal z, B4 normal y, B2's centre (0, 0, 10)).
B2_LINES = [
    "redundant: none",
    "lacks translation along x: against B1.right B2.left",
    "lacks translation along y: against B2.back B4.front",
    "lacks translation along z: against B2.bottom B3.top",
    "lacks rotation about x through (0, 0, 10): against B2.bottom B3.top and against B2.back B4.front",
    "lacks rotation about y through (0, 0, 10): against B1.right B2.left and against B2.bottom B3.top",
    "lacks rotation about z through (0, 0, 10): against B1.right B2.left and against B2.back B4.front",
]


class TestText:
    """The new lines come after the firings, before the answer line, which stays last."""

    def test_fig05_b4_b2(self):
        out = run("dof", FIG05_B4, "B2", "--explain").output.splitlines()
        firings = out.index("rule firings (default):")
        assert out[firings + 3:firings + 3 + len(B2_LINES)] == B2_LINES
        assert out[-1].startswith("B2: FIX  -- ") and len(out) == firings + 3 + len(B2_LINES) + 1

    def test_every_line_printed_before_is_kept(self):
        """The explanation only adds lines: without them the output is the old one."""
        old = {"redundant", "lacks", "exact reference"}
        out = run("dof", FIG05_B4, "B2", "--explain").output.splitlines()
        kept = [line for line in out if not any(line.startswith(w) for w in old)]
        assert kept[0] == "moving together: B2" and kept[-1].startswith("B2: FIX")
        assert len(kept) == 9

    def test_redundant_tile_is_named(self, tmp_path):
        """A block on two coplanar tiles: the second tile adds nothing to the first."""
        path = tmp_path / "tiles.yaml"
        path.write_text("assembly: tiles\nobjects:\n"
                        "  T1: {shape: block, size: [50, 50, 10], pose: {xyz: [-25, 0, -5]}, stationary: true}\n"
                        "  T2: {shape: block, size: [50, 50, 10], pose: {xyz: [25, 0, -5]}, stationary: true}\n"
                        "  B: {shape: block, size: [20, 20, 20], pose: {xyz: [0, 0, 10]}}\n"
                        "relations:\n  - against: [B.bottom, T1.top]\n  - against: [B.bottom, T2.top]\n")
        out = run("dof", str(path), "B", "--explain").output
        assert "redundant: against B.bottom T2.top (adds nothing to against B.bottom T1.top)\n" in out

    def test_another_rule_set_is_told_from_the_exact_answer(self):
        """The paper's rules leave B2 unresolved; the explanation is of the exact FIX and says so."""
        out = run("dof", FIG05_B4, "B2", "--rules", "paper", "--explain").output
        assert "exact reference: FIX  -- what the lines below explain; the rule set answers UNRESOLVED\n" in out

    def test_the_shell_prints_the_same(self):
        """``dof B2 --explain`` in ``kr shell`` is the one-shot command's text."""
        one_shot = run("dof", FIG05_B4, "B2", "--explain").stdout
        shell = CliRunner().invoke(main, ["shell", FIG05_B4], input="dof B2 --explain\n")
        assert one_shot in shell.stdout


class TestJson:
    """``--json --explain`` adds ``explanation``; every key there before stays as it was."""

    def test_keys(self):
        plain = json.loads(run("dof", FIG05_B4, "B2", "--json").output)
        data = json.loads(run("dof", FIG05_B4, "B2", "--json", "--explain").output)
        assert list(data) == [*plain, "explain", "constraints", "firings", "explanation"]
        assert {k: data[k] for k in plain} == plain
        e = data["explanation"]
        assert list(e) == ["exact", "about", "redundant", "lacks"] and e["about"] == [0, 0, 10]
        assert e["exact"]["code"] == "FIX" and e["redundant"] == []
        assert [x["freedom"] for x in e["lacks"]] == [line.split(": ")[0][len("lacks "):] for line in B2_LINES[1:]]
        assert e["lacks"][0] == {"freedom": "translation along x", "twist": [0, 0, 0, 1, 0, 0],
                                 "relations": ["against:B1.right:B2.left"]}

    def test_redundant_has_its_place(self):
        """The hinge pin's round fit in LEAF2, given the restricted fit in LEAF1, at line 36, column 9."""
        data = json.loads(run("dof", str(EXAMPLES / "hinge.yaml"), "PIN", "--json", "--explain").output)
        assert data["explanation"]["redundant"] == [{"relation": "fit:PIN.shaft:LEAF2.H",
                                                     "given": ["fit:PIN.shaft:LEAF1.H"],
                                                     "place": f"{EXAMPLES / 'hinge.yaml'}:36:9"}]


class TestWithoutExplain:
    """Without ``--explain`` nothing of the explanation is computed or printed."""

    @pytest.fixture
    def refused(self, monkeypatch):
        def explode(*args, **kwargs):
            raise AssertionError("explain_freedoms called")

        monkeypatch.setattr(kr.kb.dof_explain, "explain_freedoms", explode)

    @pytest.mark.parametrize("args", [(), ("--json",)], ids=["text", "json"])
    def test_not_computed(self, refused, args):
        result = run("dof", FIG05_B4, "B2", *args)
        assert result.exit_code == 0, result.output
        assert "redundant: none" not in result.output and "explanation" not in result.output

    def test_the_refusal_is_felt_with_explain(self, refused):
        """The stand-in is the one --explain calls (so the test above could fail)."""
        result = run("dof", FIG05_B4, "B2", "--explain")
        assert isinstance(result.exception, AssertionError)
