"""The round trip: plan a product, write its exploded file, and ``kr run``'s drivers build the product back from it.

For every example (``examples/*.yaml`` as its tasks leave it, ``examples/plan/*.yaml`` and ``examples/joints``) and for random
towers, pinned plate stacks and grid pieces (:mod:`tests.kr.generated`): the exploded file is written by the
writer and read back strictly (every relation it keeps holds), its parts lie apart (no two bodies interpenetrate
but those a kept fit joins), every task it holds is done, and then every object is where the product has it
(within the tolerance) and the relations are the product's (againsts and attachments as unordered pairs, fits
with their kind, threads with their pitch). The interlocked examples are refused, and a generated file whose
bodies interpenetrate where they are is refused up front with exactly those pairs named. A product turned as a
whole is planned and rebuilt as well: nothing in it depends on the world's axes.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import Phase, given, settings
from hypothesis import strategies as st

from kr.geometry.collision import colliding_pairs, solids_from_model
from kr.geometry.transforms import matrix_from_axis_angle
from kr.model.assembly import AssemblyModel
from kr.model.loader import load_assembly, parse_assembly
from kr.model.writer import dump_assembly
from kr.plan import check
from kr.plan.planner import Interlocked, plan
from kr.solve.units import units_of
from tests.conftest import EXAMPLES
from tests.kr.generated import grids, plate_stacks, towers
from tests.kr.geometry.solid_strategies import unit_vectors
from tests.kr.solve.helpers import assembled

FILES = sorted(EXAMPLES.glob("*.yaml")) + sorted((EXAMPLES / "plan").glob("*.yaml")) \
    + sorted((EXAMPLES / "joints").glob("*.yaml")) + sorted((EXAMPLES / "curved").glob("*.yaml"))
IDS = [str(p.relative_to(EXAMPLES).with_suffix("")) for p in FILES]
CASES = Path(__file__).resolve().parent / "cases"
#: The examples no sequence builds (their comments say why).
INTERLOCKED = {"plan/ring-trapped": ("RING",), "plan/hooks-roofed": ("X", "Y")}


def interpenetrating(model: AssemblyModel) -> set[frozenset[str]]:
    """The pairs of bodies of different units that interpenetrate, but those a fit or thread of the model joins."""
    solids = solids_from_model(model)
    unit_of = units_of(model).unit_of
    joined = {frozenset((a, b)) for a in solids for b in solids if unit_of[a] == unit_of[b]}
    joined |= {frozenset(r.objects) for r in model.relations if r.kind in ("fit", "thread")}
    return {frozenset((a, b)) for a, b, _ in colliding_pairs(solids, joined, model.tolerance)}


def rebuild_misses(model: AssemblyModel) -> list[str]:
    """What the plan's exploded program, carried out, does not give back of ``model`` (nothing: a true plan),
    and the pairs of bodies that start in each other in the exploded file (which the drivers let move out)."""
    exploded = plan(model).exploded()
    written = parse_assembly(dump_assembly(exploded), "exploded.yaml")
    return [f"{' and '.join(sorted(pair))} interpenetrate in the exploded file"
            for pair in interpenetrating(written)] + check.rebuild_misses(model, exploded)


@pytest.mark.parametrize("path", FILES, ids=IDS)
def test_every_example(path):
    """Every example that plans is rebuilt exactly; the interlocked ones are refused, naming their core."""
    model = assembled(path)
    name = str(path.relative_to(EXAMPLES).with_suffix(""))
    if name in INTERLOCKED:
        with pytest.raises(Interlocked) as caught:
            plan(model)
        assert caught.value.core == INTERLOCKED[name]
        return
    assert rebuild_misses(model) == []


def test_a_mechanism_stays_whole():
    """A frame and its door on a revolute joint (at 30 degrees) leave and come back as one unit: no task makes a
    joint, so the exploded file keeps it, and the frame is put on the table with the door along."""
    model = load_assembly(CASES / "hinged-on-a-table.yaml")
    found = plan(model)
    assert [s.objects for s in found.steps] == [("FRAME", "DOOR")]
    assert [r.kind for r in found.exploded().relations] == ["joint"]
    assert rebuild_misses(model) == []


def test_a_collared_pin():
    """The pin leaves downwards (its collar below the plate would meet the plate going up): built from below."""
    assert rebuild_misses(load_assembly(CASES / "collared-pin.yaml")) == []


def test_the_exploded_file_names_only_what_no_step_makes():
    """The exploded bolted joint keeps no relation (every one is made by a step) and lists each step's tasks."""
    p = plan(assembled(EXAMPLES / "bolted-joint.yaml"))
    exploded = parse_assembly(dump_assembly(p.exploded()), "exploded.yaml")
    assert exploded.relations == ()
    assert len(exploded.tasks) == p.measure.tasks == sum(len(s.tasks) for s in p.steps)


@settings(max_examples=30, deadline=None)
@given(st.one_of(towers(), plate_stacks(), grids()))
def test_generated_assemblies_rebuild(generated):
    """A random stacking or pin-and-plate assembly: planned and rebuilt exactly, or, when the generator put two
    bodies into each other (pins of successive plates may cross), refused up front naming exactly those pairs."""
    model = parse_assembly(generated.text, "generated.yaml")
    clashing = interpenetrating(model)
    if clashing:
        with pytest.raises(Interlocked) as caught:
            plan(model)
        assert {frozenset((a, b)) for a, b, _ in caught.value.clashes} == clashing
        return
    assert rebuild_misses(model) == []


def turned(model: AssemblyModel, R: np.ndarray, shift) -> AssemblyModel:
    """``model`` moved as a whole: every top-level object's pose turned by ``R`` about the origin, then shifted."""
    data = yaml.safe_load(dump_assembly(model))
    motion = np.eye(4)
    motion[:3, :3], motion[:3, 3] = R, shift
    for name, entry in data["objects"].items():
        entry["pose"] = {"matrix": (motion @ np.asarray(model.objects[name].body2parent)).tolist()}
    return parse_assembly(yaml.safe_dump(data, sort_keys=False), f"{model.name} (turned)")


PLANNED = [p for p in FILES if str(p.relative_to(EXAMPLES).with_suffix("")) not in INTERLOCKED]
ASSEMBLED = {}


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(PLANNED), unit_vectors(), st.floats(0.1, 3.1))
def test_turned_examples_rebuild(path, axis, angle):
    """Every example that plans, turned as a whole about any axis, plans and is rebuilt exactly."""
    if path not in ASSEMBLED:
        ASSEMBLED[path] = assembled(path)
    model = turned(ASSEMBLED[path], matrix_from_axis_angle(axis, angle), (3.0, -2.0, 1.0))
    assert rebuild_misses(model) == []


def test_turned_curved_contacts():
    """The curved contacts turned 2 rad about y (found by the law above): a roll on a log leaves along the contact's
    normal or slides along the log, and comes back by a move then an establish-against; it was taken as leaving
    along the log's axis 'square on' (the side's axis read as its normal), so establish-against left it 40 short
    and the ball's path met it."""
    model = turned(assembled(EXAMPLES / "curved" / "contacts.yaml"), matrix_from_axis_angle((0, 1, 0), 2.0),
                   (3.0, -2.0, 1.0))
    assert rebuild_misses(model) == []


def test_turned_hooks():
    """The hooks turned 30 degrees about z: Y leaves X along X's own y axis, which is no world axis."""
    model = turned(load_assembly(EXAMPLES / "plan" / "hooks.yaml"), matrix_from_axis_angle((0, 0, 1), np.radians(30)),
                   (0.0, 0.0, 0.0))
    assert rebuild_misses(model) == []


def test_a_fit_at_its_mouth_turned():
    """A fit of depth 0 in poses turned off the axes (its depth computes as -2e-16): the exploded file writes an
    insert the loader takes (a depth at least 0), and it is rebuilt."""
    model = turned(load_assembly(CASES / "pin-at-the-mouth.yaml"), matrix_from_axis_angle((1, 0, 0), np.radians(3)),
                   (3.0, -2.0, 1.0))
    assert rebuild_misses(model) == []


# Not shrunk: a generated file shrinks slowly (minutes), and the failing one is shown whole as drawn.
@settings(max_examples=25, deadline=None, phases=(Phase.explicit, Phase.reuse, Phase.generate))
@given(st.one_of(towers(), plate_stacks(), grids()), unit_vectors(), st.floats(0.1, 3.1))
def test_turned_generated_assemblies_rebuild(generated, axis, angle):
    """A random stacking or pin-and-plate assembly turned as a whole: planned and rebuilt exactly (those whose
    bodies interpenetrate are the law above's)."""
    model = parse_assembly(generated.text, "generated.yaml")
    if not interpenetrating(model):
        assert rebuild_misses(turned(model, matrix_from_axis_angle(axis, angle), (3.0, -2.0, 1.0))) == []
