"""The assembly tree: the base is one line however many stationary units it has, named by them all."""

from __future__ import annotations

from pathlib import Path

from kr.model.loader import load_assembly
from kr.plan.planner import plan
from kr.plan.tree import render, tree_json

CASES = Path(__file__).resolve().parent / "cases"


def test_three_stationary_units_are_one_base_line():
    """STAND, POST and PIN are in place together: FLAT and WASHER are added to them, nothing stands beside."""
    found = plan(load_assembly(CASES / "washer.yaml"))
    assert render(found.tree).splitlines() == ["STAND + POST + PIN", "  1. + FLAT", "  2. + WASHER"]
    assert tree_json(found.tree) == {"start": "STAND + POST + PIN", "step": 0, "adds": [
        {"step": 1, "units": ["FLAT"], "joins": []}, {"step": 2, "units": ["WASHER"], "joins": []}]}


def test_a_stationary_unit_nothing_touches_is_in_the_base_line_too():
    """The lamp touches nothing: it is part of the base, not a part built beside the product."""
    found = plan(load_assembly(CASES / "hooks-lamp.yaml"))
    assert render(found.tree).splitlines() == [
        "BOX + LAMP", "  2. + the subassembly below", "      X", "        1. + Y"]
    assert (found.measure.depth, found.measure.parallel) == (1, 1)


def test_one_stationary_unit_is_named_alone():
    found = plan(load_assembly(CASES.parents[3] / "examples" / "plan" / "hooks.yaml"))
    assert render(found.tree).splitlines()[0] == "BOX"
