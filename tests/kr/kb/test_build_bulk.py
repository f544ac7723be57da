"""The bulk build makes, frame for frame and edge for edge, the network the build put by put makes.

Put by put (:func:`kr.kb.build.build_frames_by_put`) every demon fires: that is what a
knowledge base's frames mean. The bulk build (:func:`kr.kb.build.build_frames`) fires
none and makes the demons' frames itself; held to the other on every example and on
generated grids and stacks, and shown to leave the demons working afterwards.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from bench.kb_bench import grid, stack
from frames import Network
from kr.kb.build import build_frames, build_frames_by_put
from kr.kb.domain import define_domain, domain_registry
from kr.kb.knowledge_base import KnowledgeBase
from kr.kb.write_back import relation_model
from kr.model.assembly import AssemblyModel
from kr.model.loader import load_assembly, parse_assembly
from tests.kr.kb.assemblies import CHAIN, MECHANISM

EXAMPLES = sorted(Path(__file__).parents[3].joinpath("examples").glob("*.yaml"))
GENERATED = {"grid-9": grid(9)[0], "grid-50": grid(50)[0], "stack-2": stack(2)[0], "stack-30": stack(30)[0],
             "chain": CHAIN, "mechanism": MECHANISM}


def built(model: AssemblyModel, build) -> Network:
    net = Network(domain_registry())
    define_domain(net)
    build(net, model, "default")
    return net


def state(net: Network) -> tuple:
    """All of a network, in order: frames, slots, values, facets and instance lists (as JSON
    text), the graph's nodes, its edges and each node's in-edges."""
    g = net.graph
    return (json.dumps(net.to_data()), list(g.nodes), list(g.edges(keys=True)),
            [list(g.in_edges(n, keys=True)) for n in g])


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_every_example_builds_the_same_in_bulk(path: Path) -> None:
    """Each example's bulk-built network is the one its puts and demons make."""
    model = load_assembly(path)
    assert state(built(model, build_frames)) == state(built(model, build_frames_by_put))


@pytest.mark.parametrize("name", sorted(GENERATED))
def test_generated_assemblies_build_the_same_in_bulk(name: str) -> None:
    """Grids on a floor (a slot of a hundred constraints), stacks, attachments, an assembly's parts."""
    model = parse_assembly(GENERATED[name], f"<{name}>")
    assert state(built(model, build_frames)) == state(built(model, build_frames_by_put))


def test_a_large_slot_is_built_the_same() -> None:
    """The floor's constraints pass the size at which a slot becomes a set, and stay in order."""
    net = built(parse_assembly(grid(50)[0], "<grid>"), build_frames)
    constraints = net.get("FLOOR", "constraints")
    assert len(constraints) > 50 and constraints[-1] == "c:FLOOR:stationary"


def _answers(kb: KnowledgeBase) -> dict[str, object]:
    return {body: kb.dof_slot(body) for body in kb.objects()}


@pytest.mark.parametrize("text", [CHAIN, MECHANISM, grid(9)[0]], ids=["chain", "mechanism", "grid"])
def test_demons_work_on_a_bulk_built_knowledge_base(text: str, monkeypatch) -> None:
    """After a bulk build the demons answer and keep the frames in step as after a build put by put:
    the DOF of every body, and the network after a relation is removed and one added."""
    bulk = KnowledgeBase.from_text(text)
    monkeypatch.setattr("kr.kb.knowledge_base.build_frames", build_frames_by_put)
    by_put = KnowledgeBase.from_text(text)
    assert _answers(bulk) == _answers(by_put)
    for kb in (bulk, by_put):
        first = kb.relations()[0]
        relation = relation_model(kb.net, first)
        kb.remove_relation(first)
        kb.add_relation(relation)
    assert state(bulk.net) == state(by_put.net)
    assert _answers(bulk) == _answers(by_put)
