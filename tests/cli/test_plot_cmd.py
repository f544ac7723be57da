"""``kr plot`` through click's runner: the file written, its format and size, bad input as exit 2."""

from __future__ import annotations

import struct
import xml.etree.ElementTree as ET

import pytest

import cli.plot_cmd  # noqa: F401  (adds the command to the group)
from tests.cli.conftest import run
from tests.conftest import EXAMPLES

SVG = "{http://www.w3.org/2000/svg}"


def example(name: str) -> str:
    return str(EXAMPLES / name)


def png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


class TestOutput:
    """Where the picture goes, in which format, and what is printed."""

    def test_default_output(self, tmp_path, monkeypatch):
        """Without -o: FILE's stem + .png in the current directory, its path printed."""
        monkeypatch.chdir(tmp_path)
        result = run("plot", example("fig17.yaml"))
        assert result.exit_code == 0, result.output
        assert result.output == "fig17.png\n"
        assert png_size((tmp_path / "fig17.png").read_bytes()) == (800, 600)

    def test_png_size_and_view(self, tmp_path):
        out = tmp_path / "hinge.png"
        result = run("plot", example("hinge.yaml"), "-o", str(out), "--view", "top", "--size", "320x240")
        assert result.exit_code == 0, result.output
        assert result.output == f"{out}\n" and png_size(out.read_bytes()) == (320, 240)

    def test_svg(self, tmp_path):
        """OUT ending in .svg writes SVG: a group per body with its label."""
        out = tmp_path / "piston.svg"
        result = run("plot", example("piston.yaml"), "-o", str(out), "--view", "side")
        assert result.exit_code == 0, result.output
        root = ET.fromstring(out.read_text(encoding="utf-8"))
        groups = root.findall(f"{SVG}g[@class='body']")
        assert [g.get("id") for g in groups] == ["ENGINE", "PISTON", "ROD", "CRANK"]
        assert [g.find(f"{SVG}text").text for g in groups] == ["ENGINE STATIONARY", "PISTON FIX", "ROD TL", "CRANK TL"]

    def test_no_labels(self, tmp_path):
        out = tmp_path / "bolt.svg"
        assert run("plot", example("bolt.yaml"), "-o", str(out), "--no-labels").exit_code == 0
        root = ET.fromstring(out.read_text(encoding="utf-8"))
        assert root.findall(f"{SVG}g[@class='body']") and not root.findall(f"{SVG}g[@class='body']/{SVG}text")

    def test_rules(self, tmp_path):
        """The DOF codes in the labels are simplified with --rules."""
        out = tmp_path / "hinge.svg"
        assert run("plot", example("hinge.yaml"), "-o", str(out), "--rules", "paper").exit_code == 0
        root = ET.fromstring(out.read_text(encoding="utf-8"))
        assert root.find(f"{SVG}g[@id='PIN']/{SVG}text").text == "PIN UNRESOLVED"

    def test_dof(self, tmp_path):
        """--dof BODY, repeatable: a group of arrows and axes for each, its code in the legend."""
        out = tmp_path / "fig17.svg"
        result = run("plot", example("fig17.yaml"), "-o", str(out), "--dof", "B1", "--dof", "B3")
        assert result.exit_code == 0, result.output
        root = ET.fromstring(out.read_text(encoding="utf-8"))
        assert [g.get("data-body") for g in root.findall(f"{SVG}g[@class='dof']")] == ["B1", "B3"]
        legend = [t.text for t in root.findall(f"{SVG}g[@class='legend']/{SVG}text[@class='dof']")]
        assert legend == ["B1 TPR: 2 slides, 1 turn", "B3 TPR: 2 slides, 1 turn"]

    def test_group_code_in_the_label(self, tmp_path):
        """fig05-b4's B2 cannot move alone: its label gives the group it moves with and that group's code."""
        out = tmp_path / "b4.svg"
        assert run("plot", example("fig05-b4.yaml"), "-o", str(out)).exit_code == 0
        root = ET.fromstring(out.read_text(encoding="utf-8"))
        assert root.find(f"{SVG}g[@id='B2']/{SVG}text[@class='label']").text == "B2 FIX (with B1: TL)"

    def test_contacts_and_feature_labels(self, tmp_path):
        """Each against's patch is drawn; --no-feature-labels leaves the features' labels out."""
        out = tmp_path / "fig17.svg"
        assert run("plot", example("fig17.yaml"), "-o", str(out)).exit_code == 0
        root = ET.fromstring(out.read_text(encoding="utf-8"))
        assert len(root.findall(f"{SVG}g[@class='contacts']/{SVG}polygon[@class='patch area']")) == 4
        assert len(root.findall(f"{SVG}g[@class='features']/{SVG}text")) == 7  # B2.bottom is in two
        assert run("plot", example("fig17.yaml"), "-o", str(out), "--no-feature-labels").exit_code == 0
        root = ET.fromstring(out.read_text(encoding="utf-8"))
        assert not root.findall(f"{SVG}g[@class='features']") and root.findall(f"{SVG}g[@class='body']/{SVG}text")

    @pytest.mark.parametrize("suffix", [".svg", ".png"])
    def test_same_bytes(self, tmp_path, suffix):
        """Plotting the same file twice writes the same bytes."""
        outs = [tmp_path / f"a{suffix}", tmp_path / f"b{suffix}"]
        for out in outs:
            assert run("plot", example("ball.yaml"), "-o", str(out), "--dof", "BALL").exit_code == 0
        assert outs[0].read_bytes() == outs[1].read_bytes()

    @pytest.mark.parametrize("view", ["iso", "top", "front", "side"])
    @pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.yaml")), ids=lambda p: p.stem)
    def test_every_example(self, tmp_path, path, view):
        out = tmp_path / f"{path.stem}.png"
        result = run("plot", str(path), "-o", str(out), "--view", view, "--size", "200x150")
        assert result.exit_code == 0, result.output
        assert png_size(out.read_bytes()) == (200, 150)


class TestBadInput:
    """Bad options, files and output paths: exit 2 with one ``error:`` line, no traceback."""

    @pytest.mark.parametrize("args, message", [
        (["--view", "back"], "'--view'"),
        (["--size", "800"], "expected an image size WxH"),
        (["--size", "10x10"], "expected an image size WxH"),
        (["--size", "0x600"], "expected an image size WxH"),
        (["-o", "picture.jpg"], "expected OUT ending in .png or .svg"),
    ], ids=["view", "size-form", "size-small", "size-zero", "suffix"])
    def test_options(self, args, message):
        result = run("plot", example("fig05.yaml"), *args)
        assert result.exit_code == 2
        assert result.output.startswith("error: ") and message in result.output
        assert "Traceback" not in result.output and len(result.output.splitlines()) == 1

    def test_unknown_dof_body(self, tmp_path):
        """--dof with a name that is no object: exit 2, the file and the name, nothing written."""
        out = tmp_path / "x.svg"
        result = run("plot", example("fig05.yaml"), "-o", str(out), "--dof", "NOPE")
        assert result.exit_code == 2 and not out.exists()
        assert result.output.startswith("error: ") and "NOPE" in result.output and "fig05.yaml" in result.output

    def test_unwritable_output(self, tmp_path):
        result = run("plot", example("fig05.yaml"), "-o", str(tmp_path / "no" / "x.png"))
        assert result.exit_code == 2 and result.output.startswith("error: ")
        assert "x.png" in result.output and not (tmp_path / "no").exists()

    def test_output_is_a_directory(self, tmp_path):
        (tmp_path / "d.png").mkdir()
        result = run("plot", example("fig05.yaml"), "-o", str(tmp_path / "d.png"))
        assert result.exit_code == 2 and result.output.startswith("error: ")

    def test_missing_file(self):
        result = run("plot", example("no-such.yaml"))
        assert result.exit_code == 2
        assert result.output.startswith("error: ") and "no-such.yaml" in result.output

    def test_invalid_assembly(self, tmp_path):
        bad = tmp_path / "bad.yaml"
        bad.write_text("assembly: x\nobjects:\n  B1: {shape: sphere}\n")
        result = run("plot", str(bad), "-o", str(tmp_path / "bad.png"))
        assert result.exit_code == 2 and result.output.startswith(f"error: {bad}:3:")
