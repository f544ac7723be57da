"""``kr export`` through click's runner: formats, stdout or -o, bad input as exit 2."""

from __future__ import annotations

import io
import xml.etree.ElementTree as ET

import networkx as nx
import pytest

import cli.export_cmd  # noqa: F401  (adds the command to the group)
from frames import from_json, to_data
from kr.kb.domain import domain_registry
from kr.kb.knowledge_base import KnowledgeBase
from tests.cli.conftest import run
from tests.conftest import EXAMPLES


def example(name: str) -> str:
    return str(EXAMPLES / name)


class TestFormats:
    """Each format on stdout, readable by its own reader."""

    def test_graphml(self):
        result = run("export", example("fig05.yaml"), "--format", "graphml")
        assert result.exit_code == 0, result.output
        graph = nx.read_graphml(io.BytesIO(result.output.encode("utf-8")))
        kb = KnowledgeBase.load(example("fig05.yaml"))
        assert set(graph.nodes) == set(kb.net) and graph.number_of_edges() == kb.net.graph.number_of_edges()

    def test_dot(self):
        result = run("export", example("fig05.yaml"), "--format", "dot")
        assert result.exit_code == 0, result.output
        assert result.output.startswith('digraph "fig05" {') and result.output.rstrip().endswith("}")
        assert '"B2" -> "block" [label="ako"];' in result.output

    def test_json(self):
        result = run("export", example("hinge.yaml"), "--format", "json")
        assert result.exit_code == 0, result.output
        kb = KnowledgeBase.load(example("hinge.yaml"))
        assert to_data(from_json(result.output, domain_registry())) == to_data(kb.net)

    def test_urdf(self):
        result = run("export", example("bolt.yaml"), "--format", "urdf")
        assert result.exit_code == 0, result.output
        root = ET.fromstring(result.output)
        assert root.tag == "robot" and root.find("link").get("name") == "world"
        assert root.find("joint/mimic") is not None


class TestOutput:
    """-o writes the file and nothing to stdout; the text is the same as on stdout."""

    def test_output_file(self, tmp_path):
        out = tmp_path / "hinge.urdf"
        result = run("export", example("hinge.yaml"), "--format", "urdf", "-o", str(out))
        assert result.exit_code == 0, result.output
        assert result.output == ""
        assert out.read_text(encoding="utf-8") == run("export", example("hinge.yaml"), "--format", "urdf").output

    def test_rules(self):
        """--rules picks the rule set the pairs' joints are simplified with (the paper's: none for HEL)."""
        text = run("export", example("bolt.yaml"), "--format", "urdf", "--rules", "paper").output
        assert ET.fromstring(text).find("joint/mimic") is not None  # one thread alone is HEL whatever the rules
        result = run("export", example("bolt.yaml"), "--format", "urdf", "--rules", "no-such-set")
        assert result.exit_code == 2 and result.output.startswith("error: ")

    def test_scale(self):
        result = run("export", example("keyed.yaml"), "--format", "urdf", "--scale", "0.001")
        assert result.exit_code == 0, result.output
        box = ET.fromstring(result.output).find("link[@name='BASE']/visual/geometry/box")
        assert [float(x) for x in box.get("size").split()] == pytest.approx([0.04, 0.04, 0.02])


class TestBadInput:
    """One error line on stderr, exit status 2, no traceback."""

    @pytest.mark.parametrize("args, message", [
        (["--format", "svg"], "'svg' is not one of"),
        ([], "missing option '--format' (one of graphml, dot, json, urdf)"),
        (["--format", "urdf", "--scale", "0"], "0.0 is not in the range x>0.0"),
    ], ids=["unknown-format", "no-format", "zero-scale"])
    def test_options(self, args, message):
        result = run("export", example("fig05.yaml"), *args)
        assert result.exit_code == 2
        assert message in result.output and "Traceback" not in result.output

    def test_missing_file(self):
        result = run("export", example("no-such.yaml"), "--format", "json")
        assert result.exit_code == 2
        assert result.output.startswith("error: ") and "no-such.yaml" in result.output

    def test_unwritable_output(self, tmp_path):
        result = run("export", example("fig05.yaml"), "--format", "json", "-o", str(tmp_path / "no" / "x.json"))
        assert result.exit_code == 2 and result.output.startswith("error: ")

    def test_invalid_assembly(self, tmp_path):
        bad = tmp_path / "bad.yaml"
        bad.write_text("assembly: x\nobjects:\n  B1: {shape: sphere}\n")
        result = run("export", str(bad), "--format", "urdf")
        assert result.exit_code == 2 and result.output.startswith(f"error: {bad}:3:")
