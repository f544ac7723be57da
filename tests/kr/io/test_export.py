"""The knowledge base exported as graphs: the semantic network and the contact graph as GraphML, DOT and JSON.

The assembly as URDF is tested in ``test_export_urdf.py``.
"""

from __future__ import annotations

import io
import json
import re
from collections import Counter

import networkx as nx
import numpy as np
import pytest

from frames import from_json, to_data
from kr.geometry.transforms import transform_from_xyz_rpy
from kr.io.export import (
    ExportError,
    contact_dot_text,
    contact_graphml_text,
    contact_json_text,
    contact_network,
    dot_text,
    export_text,
    graphml_text,
    json_text,
    network_graph,
)
from kr.kb.domain import domain_registry
from kr.kb.knowledge_base import KnowledgeBase
from tests.conftest import EXAMPLES

ALL_EXAMPLES = sorted(p.name for p in EXAMPLES.glob("*.yaml"))


def load(name: str, rules: str = "default") -> KnowledgeBase:
    return KnowledgeBase.load(EXAMPLES / name, rules)


def network_edges(kb: KnowledgeBase) -> Counter:
    return Counter((u, v, k) for u, v, k in kb.net.graph.edges(keys=True))


# ---------------------------------------------------------------------- the semantic network


class TestGraphml:
    """GraphML that networkx reads back into the same nodes, edges and attributes."""

    @pytest.mark.parametrize("name", ["fig05.yaml", "hinge.yaml", "bolt.yaml"])
    def test_round_trip(self, name):
        kb = load(name)
        back = nx.read_graphml(io.BytesIO(graphml_text(kb.net, kb.model.name).encode("utf-8")))
        assert set(back.nodes) == set(kb.net)
        assert Counter((u, v, d["slot"]) for u, v, d in back.edges(data=True)) == network_edges(kb)
        for frame in kb.net:
            ako = kb.net.get(frame, "ako")
            assert back.nodes[frame]["kind"] == (ako[0] if ako else "")
            assert back.nodes[frame]["generic"] is kb.net.is_generic(frame)

    def test_kinds_and_generic(self):
        """An instance's kind is its first ako; a relation's edges name its features."""
        graph = network_graph(load("fig05.yaml").net)
        assert graph.nodes["B2"] == {"kind": "block", "generic": False}
        assert graph.nodes["block"] == {"kind": "primitive", "generic": True}
        assert graph.has_edge("against:B2.bottom:B3.top", "B2.bottom", key="first")


_DOT_TOKEN = re.compile(r'\s*(?:("(?:[^"\\]|\\.)*")|(->|--)|([\[\]{};,=])|([A-Za-z_][\w.]*))')


def parse_dot(text: str) -> tuple[str, dict[str, dict[str, str]], list[tuple[str, str, dict[str, str]]]]:
    """A reader for the DOT this project writes: ``digraph ID { stmt; ... }`` (or an undirected
    ``graph`` with ``--`` edges) with node, edge and ``node [...]`` statements; IDs quoted or
    bare (``\\n`` a newline); attributes ``k=v``."""
    tokens, pos = [], 0
    text = text.strip()
    while pos < len(text):
        m = _DOT_TOKEN.match(text, pos)
        if m is None or m.end() == pos:
            raise ValueError(f"bad DOT at {pos}: {text[pos:pos + 20]!r}")
        quoted, arrow, punct, bare = m.groups()
        if quoted is not None:
            tokens.append(("id", re.sub(r"\\(.)", lambda e: "\n" if e.group(1) == "n" else e.group(1), quoted[1:-1])))
        elif bare is not None:
            tokens.append(("id", bare))
        else:
            tokens.append(("op", arrow or punct))
        pos = m.end()
    assert tokens[0] in (("id", "digraph"), ("id", "graph")) and tokens[2] == ("op", "{") and tokens[-1] == ("op", "}")
    arrow = ("op", "->" if tokens[0][1] == "digraph" else "--")
    name, body = tokens[1][1], tokens[3:-1]
    nodes: dict[str, dict[str, str]] = {}
    edges: list[tuple[str, str, dict[str, str]]] = []
    i = 0

    def attrs() -> dict[str, str]:
        nonlocal i
        out: dict[str, str] = {}
        if i < len(body) and body[i] == ("op", "["):
            i += 1
            while body[i] != ("op", "]"):
                key, eq, value = body[i], body[i + 1], body[i + 2]
                assert key[0] == "id" and eq == ("op", "=") and value[0] == "id"
                out[key[1]] = value[1]
                i += 3
                if body[i] == ("op", ","):
                    i += 1
            i += 1
        return out

    while i < len(body):
        kind, first = body[i]
        assert kind == "id"
        i += 1
        if body[i] == arrow:
            second = body[i + 1][1]
            i += 2
            edges.append((first, second, attrs()))
        else:
            a = attrs()
            if first not in ("node", "edge", "graph"):
                nodes[first] = a
        assert body[i] == ("op", ";"), body[i]
        i += 1
    return name, nodes, edges


class TestDot:
    """A Graphviz digraph with the network's nodes and slot-labelled edges."""

    def test_structure(self):
        kb = load("hinge.yaml")
        name, nodes, edges = parse_dot(dot_text(kb.net, kb.model.name))
        assert name == "hinge"
        assert set(nodes) == set(kb.net) and len(nodes) == len(kb.net)
        assert Counter((u, v, a["label"]) for u, v, a in edges) == network_edges(kb)
        assert nodes["LEAF2"]["kind"] == "block" and nodes["LEAF2"]["generic"] == "false"
        assert nodes["relation"]["generic"] == "true"

    def test_odd_names_are_quoted_whole(self):
        """Names with '.', ':' and '-' are single quoted IDs, in nodes and edges alike."""
        kb = load("fig05.yaml")
        text = dot_text(kb.net, kb.model.name)
        assert '"c:B2:against:B2.bottom:B3.top" -> "against:B2.bottom:B3.top" [label="relation"];' in text
        _, nodes, edges = parse_dot(text)
        assert "against:B1.right:B2.left" in nodes and "physical-object" in nodes and "B2.left" in nodes
        assert ("against:B1.right:B2.left", "B2.left", {"label": "second"}) in edges

    def test_quotes_escaped(self):
        """A name holding quotes or backslashes still reads back as itself."""
        from frames import Network

        net = Network()
        net.generic('odd "kind" \\ here')
        net.instance("x", ('odd "kind" \\ here',))
        _, nodes, edges = parse_dot(dot_text(net, 'a "name"'))
        assert set(nodes) == {'odd "kind" \\ here', "x"}
        assert ("x", 'odd "kind" \\ here', {"label": "ako"}) in edges


class TestJson:
    """The frame system's JSON, loading back into an equal network."""

    @pytest.mark.parametrize("name", ["fig05.yaml", "piston.yaml"])
    def test_round_trip(self, name):
        kb = load(name)
        kb.dof_slot(kb.objects()[0])  # a cached if-needed value is part of the state too
        back = from_json(json_text(kb.net), domain_registry())
        assert to_data(back) == to_data(kb.net)
        assert Counter(list(back.graph.edges(keys=True))) == network_edges(kb)

    def test_by_name(self):
        kb = load("fig05.yaml")
        assert export_text(kb, "json") == json_text(kb.net)
        with pytest.raises(ExportError, match="expected a format among graphml, dot, json, urdf, got 'svg'"):
            export_text(kb, "svg")




# ---------------------------------------------------------------------- the contact graph


def primitives(kb: KnowledgeBase) -> list[str]:
    return [n for n, o in kb.model.objects.items() if not o.is_assembly]


def vector(text: str) -> list[float]:
    return [float(x) for x in text.split()]


class TestContactNetwork:
    """The contact graph alone: each primitive body with its solid, pose and what kr dof says of it."""

    def test_hinge(self):
        kb = load("hinge.yaml")
        graph = contact_network(kb)
        assert list(graph.nodes) == ["FRAME", "LEAF1", "LEAF2", "PIN"]
        assert graph.graph["name"] == "hinge"
        assert graph.nodes["PIN"] == {"solid": "cylinder", "stationary": False, "part_of": "HINGE",
                                      "xyz": (100.0, 0.0, 32.0), "rpy": (0.0, 0.0, 0.0), "dof": kb.dof("PIN").result}
        assert graph.nodes["FRAME"]["stationary"] is True and graph.nodes["FRAME"]["part_of"] is None
        assert graph.nodes["LEAF1"]["dof"].code == "STATIONARY"  # attached to the frame
        assert graph.nodes["LEAF2"]["dof"].code == "RL"
        edges = Counter((frozenset((u, v)), d["relation"], d["kind"], d["first"], d["second"])
                        for u, v, d in graph.edges(data=True))
        assert edges == Counter({
            (frozenset(("FRAME", "LEAF1")), "attached:FRAME:LEAF1", "attached", "FRAME", "LEAF1"): 1,
            (frozenset(("PIN", "LEAF1")), "fit:PIN.shaft:LEAF1.H", "fit", "PIN.shaft", "LEAF1.H"): 1,
            (frozenset(("PIN", "LEAF2")), "fit:PIN.shaft:LEAF2.H", "fit", "PIN.shaft", "LEAF2.H"): 1,
            (frozenset(("LEAF1", "LEAF2")), "against:LEAF2.bottom:LEAF1.top", "against", "LEAF2.bottom", "LEAF1.top"): 1,
        })

    def test_rigid_assembly_parts_are_chained(self):
        """The parts of a rigid assembly are joined by a ``rigid`` edge named after it, with no features."""
        graph = contact_network(load("bolted-joint.yaml"))
        rigid = [(u, v, d) for u, v, d in graph.edges(data=True) if d["kind"] == "rigid"]
        assert [(frozenset((u, v)), d["relation"], d["first"], d["second"]) for u, v, d in rigid] == [
            (frozenset(("SHANK", "HEAD")), "BOLT", None, None)]

    @pytest.mark.parametrize("name", ALL_EXAMPLES)
    def test_every_example(self, name):
        """Nodes are the primitives, edges the contact graph's; each pose reads back; each DOF is kr dof's."""
        kb = load(name)
        graph = contact_network(kb)
        assert list(graph.nodes) == primitives(kb)
        assert graph.number_of_edges() == kb.contact_graph().number_of_edges()
        for body, data in graph.nodes(data=True):
            pose = transform_from_xyz_rpy(data["xyz"], np.radians(data["rpy"]))
            assert np.allclose(pose, kb.pose(body), atol=1e-9), body
            assert data["dof"] == kb.dof(body).result, body


class TestContactFormats:
    """The contact graph as GraphML, DOT and JSON, each read back by its own reader."""

    @pytest.mark.parametrize("name", ["hinge.yaml", "fig11b.yaml", "bolted-joint-nut.yaml", "bolted-joint.yaml"])
    def test_graphml(self, name):
        kb = load(name)
        back = nx.read_graphml(io.BytesIO(contact_graphml_text(kb).encode("utf-8")), force_multigraph=True)
        graph = contact_network(kb)
        assert list(back.nodes) == list(graph.nodes) and back.number_of_edges() == graph.number_of_edges()
        for body, data in graph.nodes(data=True):
            read = back.nodes[body]
            dof = data["dof"]
            assert read["solid"] == data["solid"] and read["stationary"] is data["stationary"]
            assert vector(read["xyz"]) == pytest.approx(data["xyz"], abs=1e-9)
            assert vector(read["rpy"]) == pytest.approx(data["rpy"], abs=1e-9)
            assert read["dof"] == dof.code
            assert ("dof_cv" in read) is (dof.cv is not None) and ("dof_point" in read) is (dof.point is not None)
            if dof.cv is not None:
                assert vector(read["dof_cv"]) == pytest.approx(dof.cv, abs=1e-12)
            if dof.pitch is not None:
                assert read["dof_pitch"] == pytest.approx(dof.pitch)
            assert read.get("part_of") == data["part_of"]
        assert Counter((frozenset((u, v)), d["relation"], d["kind"], d.get("first")) for u, v, d in back.edges(data=True)) \
            == Counter((frozenset((u, v)), d["relation"], d["kind"], d["first"]) for u, v, d in graph.edges(data=True))

    def test_graphml_pitch(self):
        """A thread's HEL keeps its pitch."""
        back = nx.read_graphml(io.BytesIO(contact_graphml_text(load("bolted-joint-nut.yaml")).encode("utf-8")))
        assert back.nodes["NUT"]["dof"] == "HEL" and back.nodes["NUT"]["dof_pitch"] == 1.25

    def test_dot(self):
        """An undirected graph: bodies labelled with name and code, stationary ones filled, edges labelled by kind."""
        kb = load("hinge.yaml")
        name, nodes, edges = parse_dot(contact_dot_text(kb))
        assert name == "hinge" and list(nodes) == ["FRAME", "LEAF1", "LEAF2", "PIN"]
        assert nodes["PIN"]["label"] == "PIN\nRL" and nodes["PIN"]["dof_point"] == "100 0 0"
        assert nodes["PIN"]["solid"] == "cylinder" and nodes["PIN"]["stationary"] == "false"
        assert nodes["FRAME"]["style"] == "filled" and "style" not in nodes["PIN"]
        assert ("LEAF1", "PIN", {"label": "fit", "relation": "fit:PIN.shaft:LEAF1.H", "kind": "fit",
                                 "first": "PIN.shaft", "second": "LEAF1.H"}) in edges
        assert len(edges) == 4

    @pytest.mark.parametrize("name", ALL_EXAMPLES)
    def test_json(self, name):
        """One document: each node's DOF as kr dof --json gives it, each edge with its bodies and features."""
        kb = load(name)
        document = json.loads(contact_json_text(kb))
        assert set(document) == {"assembly", "graph", "nodes", "edges"}
        assert document["assembly"] == kb.model.name and document["graph"] == "contact"
        assert [n["id"] for n in document["nodes"]] == primitives(kb)
        for node in document["nodes"]:
            body = node["id"]
            assert set(node) == {"id", "solid", "stationary", "part_of", "pose", "dof"}
            assert node["solid"] == kb.model.objects[body].shape and node["stationary"] is kb.is_stationary(body)
            pose = transform_from_xyz_rpy(node["pose"]["xyz"], np.radians(node["pose"]["rpy"]))
            assert np.allclose(pose, kb.pose(body), atol=1e-9)
            expected = kb.dof(body).result.to_json()
            assert set(node["dof"]) == set(expected) and node["dof"]["code"] == expected["code"]
            for key in ("cv", "point"):
                assert (node["dof"][key] is None) is (expected[key] is None)
                if expected[key] is not None:
                    assert node["dof"][key] == pytest.approx(expected[key], abs=1e-12)
        graph = kb.contact_graph()
        assert Counter((frozenset(e["bodies"]), e["relation"], e["kind"]) for e in document["edges"]) == \
            Counter((frozenset((u, v)), d["relation"], d["kind"]) for u, v, d in graph.edges(data=True))
        for edge in document["edges"]:
            if edge["kind"] == "rigid":
                assert edge["first"] is None and edge["second"] is None
            else:
                assert (edge["first"], edge["second"]) == tuple(kb.net.get1(edge["relation"], s) for s in ("first", "second"))

    def test_json_numbers_without_noise(self):
        """A pose computed by turning is written as the file wrote it: 90 degrees, not 89.99999999999999."""
        text = contact_json_text(load("fig11b.yaml"))
        assert "9999999" not in text and "0000000" not in text


class TestExportByName:
    """export_text picks the graph: the whole network by default (as before), the contact graph when asked."""

    @pytest.mark.parametrize("fmt, network, contact", [
        ("graphml", lambda kb: graphml_text(kb.net, kb.model.name), contact_graphml_text),
        ("dot", lambda kb: dot_text(kb.net, kb.model.name), contact_dot_text),
        ("json", lambda kb: json_text(kb.net), contact_json_text),
    ], ids=["graphml", "dot", "json"])
    def test_graphs(self, fmt, network, contact):
        kb = load("bolt.yaml")
        assert export_text(kb, fmt) == export_text(kb, fmt, graph="network") == network(kb)
        assert export_text(kb, fmt, graph="contact") == contact(kb)

    def test_bad_names(self):
        kb = load("fig05.yaml")
        with pytest.raises(ExportError, match="expected a graph among network, contact, got 'tree'"):
            export_text(kb, "json", graph="tree")
        with pytest.raises(ExportError, match="a URDF is always the contact tree"):
            export_text(kb, "urdf", graph="contact")
