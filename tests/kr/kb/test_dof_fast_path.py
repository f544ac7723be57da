"""The DOF hot path answers as the full rule run: every example, random assemblies, both shipped sets.

The ``dof`` slot's demon simplifies without a trace, so it takes the shortcuts of
:mod:`kr.dof.shortcuts` (no run for a body declared STATIONARY); ``kb.dof(..., trace=True)``
always runs the rules. Both must give the same answer for every body and set of bodies.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.kb.domain import dof_value
from kr.kb.knowledge_base import KnowledgeBase
from tests.conftest import EXAMPLES

EXAMPLE_FILES = sorted(EXAMPLES.glob("*.yaml"))


def _assert_fast_equals_full(kb: KnowledgeBase, rules: str) -> None:
    bodies = list(kb.objects())
    for body in bodies:
        full = kb.dof(body, trace=True)
        assert kb.dof_slot(body) == dof_value(full.result, rules), body
        bare = kb.dof(body, trace=False)
        assert (bare.result, bare.simplification.remaining) == (full.result, full.simplification.remaining), body
    for pair in itertools.combinations(bodies, 2):
        bare, full = kb.dof(pair, trace=False), kb.dof(pair, trace=True)
        assert (bare.result, bare.simplification.remaining) == (full.result, full.simplification.remaining), pair


def test_every_example_is_tried() -> None:
    """The examples folder is found and holds the paper's figures and the real parts."""
    assert len(EXAMPLE_FILES) >= 20 and EXAMPLES / "fig05.yaml" in EXAMPLE_FILES


@pytest.mark.parametrize("rules", ["default", "paper"])
@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=[p.stem for p in EXAMPLE_FILES])
def test_every_example_answers_as_the_full_run(path: Path, rules: str) -> None:
    """Each body's slot, each body and each pair of bodies: the fast path gives the full run's answer."""
    _assert_fast_equals_full(KnowledgeBase.load(path, rules), rules)


# -- random assemblies: a row of blocks on a floor, some pinned into it, some touching, some
# attached or declared stationary, and a block on top of one of them --------------------


@st.composite
def _assembly(draw: st.DrawFn) -> str:
    n = draw(st.integers(1, 5))
    width = 10 * n + 10
    holes = ", ".join(f"H{i}: {{kind: hole, at: [{10 * i - width / 2 + 5}, 0, 5], axis: [0, 0, 1], radius: 1, depth: 4}}"
                      for i in range(n))
    pin = ("features: {H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 1, depth: 4}, "
           "S: {kind: shaft, at: [0, 0, -8], axis: [0, 0, -1], radius: 1, length: 3}}")
    floor_still = ", stationary: true" if draw(st.booleans()) else ""
    lines = ["assembly: random", "objects:",
             f"  FLOOR: {{shape: block, size: [{width}, 30, 10], pose: {{xyz: [{width / 2 - 5}, 0, -10]}}{floor_still}, "
             f"features: {{{holes}}}}}"]
    for i in range(n):
        still = ", stationary: true" if draw(st.integers(0, 5)) == 0 else ""
        lines.append(f"  B{i}: {{shape: block, size: [10, 10, 10], pose: {{xyz: [{10 * i}, 0, 0]}}{still}, {pin}}}")
    top = draw(st.integers(0, n - 1))
    lines.append(f"  T: {{shape: block, size: [10, 10, 10], pose: {{xyz: [{10 * top}, 0, 10]}}, {pin}}}")
    relations = []
    for i in range(n):
        if draw(st.booleans()):
            relations.append(f"  - against: [B{i}.bottom, FLOOR.top]")
        if draw(st.booleans()):
            relations.append(f"  - fit: [B{i}.S, FLOOR.H{i}]")
        if i + 1 < n and draw(st.booleans()):
            relations.append(f"  - against: [B{i}.right, B{i + 1}.left]")
        if i + 1 < n and draw(st.integers(0, 4)) == 0:
            relations.append(f"  - attached: [B{i}, B{i + 1}]")
    if draw(st.booleans()):
        relations.append(f"  - against: [T.bottom, B{top}.top]")
    if draw(st.booleans()):
        relations.append(f"  - fit: [T.S, B{top}.H]")
    return "\n".join(lines + (["relations:", *relations] if relations else [])) + "\n"


@settings(max_examples=40)
@given(_assembly(), st.sampled_from(["default", "paper"]))
def test_random_assemblies_answer_as_the_full_run(text: str, rules: str) -> None:
    """Random rows of blocks, pinned, touching, attached, stationary: fast path == full run."""
    _assert_fast_equals_full(KnowledgeBase.from_text(text, "<random>", rules), rules)


def test_a_stationary_floor_is_answered_without_a_run_and_as_the_run() -> None:
    """The floor under many blocks: STATIONARY from the slot, the same from the full run, which
    fires once per other constraint on it."""
    blocks = "\n".join(f"  B{i}: {{shape: block, size: [10, 10, 10], pose: {{xyz: [{10 * i}, 0, 0]}}}}" for i in range(30))
    against = "\n".join(f"  - against: [B{i}.bottom, FLOOR.top]" for i in range(30))
    text = (f"assembly: floor\nobjects:\n  FLOOR: {{shape: block, size: [300, 30, 10], pose: {{xyz: [145, 0, -10]}}, "
            f"stationary: true}}\n{blocks}\nrelations:\n{against}\n")
    kb = KnowledgeBase.from_text(text)
    full = kb.dof("FLOOR", trace=True)
    assert kb.dof_slot("FLOOR")["code"] == full.result.code == "STATIONARY"
    assert len(full.simplification.trace) == 30 and {f.rule for f in full.simplification.trace} == {"stationary-wins"}
