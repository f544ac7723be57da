"""``kr export`` through click's runner: formats and graphs, stdout or -o, --strict as exit 1, bad input as exit 2."""

from __future__ import annotations

import io
import json
import xml.etree.ElementTree as ET

import networkx as nx
import pytest
import yourdfpy

import cli.export_cmd  # noqa: F401  (adds the command to the group)
from frames import from_json, to_data
from kr.io.export import contact_dot_text, contact_graphml_text, contact_json_text, urdf_text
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
        result = run("export", example("bolted-joint-nut.yaml"), "--format", "urdf")
        assert result.exit_code == 0, result.output
        root = ET.fromstring(result.output)
        assert root.tag == "robot" and root.find("link").get("name") == "world"
        assert root.find("joint/mimic") is not None  # the nut on its thread

    @pytest.mark.parametrize("fmt, writer", [("graphml", contact_graphml_text), ("dot", contact_dot_text),
                                             ("json", contact_json_text)], ids=["graphml", "dot", "json"])
    def test_contact_graph(self, fmt, writer):
        """--graph contact: the contact graph alone, as the library writes it."""
        result = run("export", example("hinge.yaml"), "--format", fmt, "--graph", "contact")
        assert result.exit_code == 0, result.output
        assert result.output == writer(KnowledgeBase.load(example("hinge.yaml")))

    def test_contact_json(self):
        document = json.loads(run("export", example("drawer.yaml"), "--format", "json", "--graph", "contact").output)
        drawer = next(n for n in document["nodes"] if n["id"] == "DRAWER")
        assert drawer["dof"] == {"code": "TL", "cv": [1, 0, 0], "point": None}  # as kr dof --json says

    def test_network_is_the_default(self):
        default = run("export", example("fig05.yaml"), "--format", "dot")
        assert default.output == run("export", example("fig05.yaml"), "--format", "dot", "--graph", "network").output
        assert default.output.startswith('digraph "fig05" {')


class TestUrdfFiles:
    """Every example written with -o loads in yourdfpy, validated, one link per body plus world."""

    @pytest.mark.parametrize("name", sorted(p.name for p in EXAMPLES.glob("*.yaml")))
    def test_loads(self, name, tmp_path):
        out = tmp_path / "robot.urdf"
        result = run("export", example(name), "--format", "urdf", "--scale", "0.001", "-o", str(out))
        assert result.exit_code == 0, result.output
        urdf = yourdfpy.URDF.load(str(out), build_scene_graph=True, load_meshes=False)
        assert urdf.validate(), urdf.errors
        kb = KnowledgeBase.load(example(name))
        bodies = {n for n, o in kb.model.objects.items() if not o.is_assembly}
        assert {link.name for link in urdf.robot.links if link.visuals} == bodies
        assert urdf.base_link == "world"


class TestStrict:
    """--strict refuses a URDF that cannot say exactly what kr dof says: exit 1, the reasons, nothing written."""

    def test_a_loop_is_refused(self, tmp_path):
        out = tmp_path / "drawer.urdf"
        result = run("export", example("drawer.yaml"), "--format", "urdf", "--strict", "-o", str(out))
        assert result.exit_code == 1
        assert result.stdout == ""
        assert result.stderr.splitlines() == [
            f"{example('drawer.yaml')}: not exported (--strict): the URDF would not say exactly what kr dof says:",
            "  loop: fit:ROD2.shaft:DRAWER.H2 (ROD2 - DRAWER) is a contact off the tree",
        ]
        assert not out.exists()

    def test_an_approximation_is_refused(self):
        result = run("export", example("fig17.yaml"), "--format", "urdf", "--strict")
        assert result.exit_code == 1 and result.stdout == ""
        lines = result.stderr.splitlines()
        assert len(lines) == 5 and all(line.startswith("  approximated: ") for line in lines[1:])
        assert "  approximated: B5: TPR cv=(0, 0, 1) as a planar joint" in result.stderr

    def test_an_exact_urdf_is_written(self):
        """Nothing to refuse: the same text as without --strict."""
        strict = run("export", example("keyed.yaml"), "--format", "urdf", "--strict")
        assert strict.exit_code == 0 and strict.stderr == ""
        assert strict.output == run("export", example("keyed.yaml"), "--format", "urdf").output


class TestOutput:
    """-o writes the file and nothing to stdout; the text is the same as on stdout."""

    def test_output_file(self, tmp_path):
        out = tmp_path / "hinge.urdf"
        result = run("export", example("hinge.yaml"), "--format", "urdf", "-o", str(out))
        assert result.exit_code == 0, result.output
        assert result.output == ""
        assert out.read_text(encoding="utf-8") == run("export", example("hinge.yaml"), "--format", "urdf").output

    def test_rules(self):
        """--rules picks the rule set the joints are simplified with; where it cannot answer, the exact one does."""
        text = run("export", example("bolted-joint-nut.yaml"), "--format", "urdf", "--rules", "paper").output
        assert ET.fromstring(text).find("joint/mimic") is not None  # one thread alone is HEL whatever the rules
        hinge = run("export", example("hinge.yaml"), "--format", "urdf", "--rules", "paper").output
        assert "the rule set 'paper' leaves it UNRESOLVED" in hinge
        assert "UNRESOLVED" not in run("export", example("hinge.yaml"), "--format", "urdf").output
        result = run("export", example("bolt.yaml"), "--format", "urdf", "--rules", "no-such-set")
        assert result.exit_code == 2 and result.output.startswith("error: ")

    def test_scale(self):
        result = run("export", example("keyed.yaml"), "--format", "urdf", "--scale", "0.001")
        assert result.exit_code == 0, result.output
        box = ET.fromstring(result.output).find("link[@name='BASE']/visual/geometry/box")
        assert [float(x) for x in box.get("size").split()] == pytest.approx([0.04, 0.04, 0.02])

    def test_density(self):
        """--density sets the masses (per cubic unit after --scale); the default is water's, 1000."""
        kb = KnowledgeBase.load(example("keyed.yaml"))
        steel = run("export", example("keyed.yaml"), "--format", "urdf", "--scale", "0.001", "--density", "7850")
        assert steel.output == urdf_text(kb, 0.001, 7850.0)
        mass = ET.fromstring(steel.output).find("link[@name='BASE']/inertial/mass")
        assert float(mass.get("value")) == pytest.approx(7850 * 0.04 * 0.04 * 0.02)
        assert run("export", example("keyed.yaml"), "--format", "urdf").output == urdf_text(kb, 1.0, 1000.0)


class TestBadInput:
    """One error line on stderr, exit status 2, no traceback."""

    @pytest.mark.parametrize("args, message", [
        (["--format", "svg"], "'svg' is not one of"),
        ([], "missing option '--format' (one of graphml, dot, json, urdf)"),
        (["--format", "urdf", "--scale", "0"], "0.0 is not in the range x>0.0"),
        (["--format", "urdf", "--density", "-1"], "-1.0 is not in the range x>0.0"),
        (["--format", "json", "--graph", "tree"], "'tree' is not one of 'network', 'contact'"),
        (["--format", "urdf", "--graph", "contact"], "--graph contact takes --format graphml, dot or json"),
        (["--format", "json", "--strict"], "--strict takes --format urdf"),
    ], ids=["unknown-format", "no-format", "zero-scale", "negative-density", "unknown-graph", "contact-urdf",
            "strict-json"])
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
