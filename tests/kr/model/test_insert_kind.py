"""An insert may say the kind of fit it makes (``kind: restricted``: it may turn, not slide): read, carried out, written back."""

from __future__ import annotations

import pytest

from kr.errors import LoadError
from kr.kb.knowledge_base import KnowledgeBase
from kr.model.loader import parse_assembly
from kr.model.writer import dump_assembly
from kr.motion.drivers import run_task

FILE = """\
assembly: pin-in-leaf
objects:
  LEAF:
    shape: block
    size: [40, 10, 30]
    stationary: true
    features:
      H: {kind: hole, at: [0, 0, 15], axis: [0, 0, 1], radius: 3, depth: 30, through: true}
  PIN: {shape: cylinder, radius: 3, length: 40, pose: {xyz: [0, 0, 60]}}
tasks:
  - insert: {shaft: PIN.shaft, hole: LEAF.H, depth: 20, kind: KIND}
"""


def _model(kind: str):
    return parse_assembly(FILE.replace("KIND", kind), "leaf.yaml")


def test_a_restricted_insert_makes_a_restricted_fit_that_may_only_turn():
    model = _model("restricted")
    kb = KnowledgeBase(model)
    assert run_task(kb, model.tasks[0]).status == "done"
    [fit] = [r for r in kb.to_model(tasks=()).relations if r.kind == "fit"]
    assert fit.fit == "restricted"
    assert kb.dof(("PIN",)).result.code == "RL"


def test_without_a_kind_the_fit_is_circular_and_turns():
    model = parse_assembly(FILE.replace(", kind: KIND", ""), "leaf.yaml")
    kb = KnowledgeBase(model)
    run_task(kb, model.tasks[0])
    [fit] = [r for r in kb.to_model(tasks=()).relations if r.kind == "fit"]
    assert fit.fit == "circular"
    assert kb.dof(("PIN",)).result.code == "TLR"


def test_the_kind_is_written_back():
    model = _model("restricted")
    again = parse_assembly(dump_assembly(model), "again.yaml")
    assert again.tasks[0].fit == "restricted"
    assert "kind: restricted" in dump_assembly(model)


@pytest.mark.parametrize("kind, says", [("loose", "expected fit kind 'circular', 'restricted' or 'key', got the string 'loose'"),
                                        ("key", "fit kind 'key' does not suit circular profiles")])
def test_a_wrong_kind_is_refused_at_its_place(kind, says):
    with pytest.raises(LoadError) as err:
        _model(kind)
    text = str(err.value)
    assert says in text
    assert "leaf.yaml:11:" in text


def test_a_kind_with_a_pitch_is_refused():
    with pytest.raises(LoadError, match="a thread has no fit kind"):
        parse_assembly(FILE.replace("kind: KIND", "kind: circular, pitch: 1"), "leaf.yaml")


def test_a_sphere_is_written_back_with_its_radius():
    text = "assembly: ball\nobjects:\n  BALL: {shape: sphere, radius: 5, pose: {xyz: [0, 0, 5]}}\n"
    again = parse_assembly(dump_assembly(parse_assembly(text)), "again.yaml")
    assert again.objects["BALL"].radius == 5
