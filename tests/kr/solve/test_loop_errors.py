"""Loop vectors (kr.solve.loop_errors) agree with the loader's check (kr.geometry.relation_check).

The law, for a relation between two placed features with loop vector ``v`` and ``m =
max |v_i|`` (each component in tolerances), ``L`` the features' reach (the distance between
the faces' centres, or from the shaft's tip to the hole's mouth):

- it holds => ``m <= 1`` (``sqrt 2`` for a key, whose x axis may be both tilted and
  turned by the tolerance);
- ``m <= 1 / (sqrt 3 * (1 + L * angular / linear))`` => it holds: each norm the check
  compares is at most ``sqrt 3`` components, and a tilt ``t`` moves what is ``L`` away by
  ``L t``, which the loop vector measures at one end only.

Between the two lies the boundary band, where either may be.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.geometry.curved import is_curved_against, surface_of
from kr.geometry.features import PlacedFeature
from kr.geometry.relation_check import check_relation
from kr.geometry.transforms import matrix_from_axis_angle, transform_from
from kr.model.loader import load_assembly
from kr.solve.loop_errors import LENGTHS, loop_vector, size_misses
from tests.conftest import EXAMPLES
from tests.kr.solve.helpers import assembled

#: Rounding allowed on either side of the law's bounds, relative.
_ROUNDING = 1.0e-6


def _held_relations():
    """Every against, fit and thread of the examples, as files give them and as their tasks leave them."""
    out = []
    for path in sorted(EXAMPLES.glob("*.yaml")) + sorted(EXAMPLES.glob("curved/*.yaml")):
        for state, model in (("file", load_assembly(path)), ("assembled", assembled(path))):
            for i, rel in enumerate(model.relations):
                if rel.kind != "attached":
                    clearance = model.clearance_of(rel) if rel.kind != "against" else None
                    out.append((f"{path.stem}-{state}-{i}", rel.kind, model.placed(rel.first),
                                model.placed(rel.second), model.tolerance, rel.pitch, clearance))
    return out


HELD = _held_relations()
HELD_IDS = [case[0] for case in HELD]


def misses(case, second: PlacedFeature | None = None) -> list[str]:
    _, kind, a, b, tol, pitch, clearance = case
    return check_relation(kind, a, b if second is None else second, tol, pitch, clearance)


def vector(case, second: PlacedFeature | None = None) -> np.ndarray:
    _, kind, a, b, tol, _, clearance = case
    return loop_vector(kind, a, b if second is None else second, tol, clearance)


def moved(f: PlacedFeature, axis, angle: float, shift) -> PlacedFeature:
    """``f`` turned by ``angle`` about ``axis`` through its origin, then shifted by ``shift``."""
    R = matrix_from_axis_angle(np.asarray(axis, dtype=float) / np.linalg.norm(axis), angle)
    c = f.origin
    return PlacedFeature(f.feature, transform_from(R, c - R @ c + np.asarray(shift, dtype=float)) @ f.feature2world)


def reach(case) -> float:
    _, _, a, b, _, _, _ = case
    return float(np.linalg.norm(a.origin - b.origin))


def accept_bound(case) -> float:
    key = case[2].feature.profile == "rect"
    return (math.sqrt(2.0) if key else 1.0) * (1.0 + _ROUNDING)


def hold_bound(case) -> float:
    tol = case[4]
    return (1.0 - _ROUNDING) / (math.sqrt(3.0) * (1.0 + reach(case) * tol.angular / tol.linear))


def test_the_examples_have_relations_of_every_kind():
    """The cases below cover against, circular and key fits, and threads."""
    kinds = {case[1] for case in HELD}
    assert kinds == {"against", "fit", "thread"}
    assert any(case[2].feature.profile == "rect" for case in HELD)


@pytest.mark.parametrize("case", HELD, ids=HELD_IDS)
def test_a_relation_that_holds_has_every_component_below_one(case):
    """The examples' relations hold, and their loop vectors are below 1 tolerance everywhere."""
    v = vector(case)
    assert misses(case) == [] and v.shape == (LENGTHS[case[1]],)
    assert float(np.max(np.abs(v))) < 1.0
    assert size_misses(case[1], case[2], case[3], case[4], case[6], case[5]) == []


@pytest.mark.parametrize("how", ["shifted", "tilted"])
@pytest.mark.parametrize("case", HELD, ids=HELD_IDS)
def test_a_relation_that_misses_has_a_component_above_one(case, how):
    """The second feature shifted 3 tolerances off (along its normal, or off its axis) or tilted 3: it
    misses, and the loop vector shows it."""
    _, kind, a, b, tol, _, _ = case
    surface = surface_of(b) if kind == "against" else None
    if surface == "sphere" and how == "tilted":
        # A sphere has no orientation: turned about its centre it touches as it did.
        assert not misses(case, moved(b, b.xdir, 3.0 * tol.angular, np.zeros(3)))
        return
    if how == "shifted":
        # Off the contact: along a plane's normal, across a side from its axis, along a sphere's line of centres.
        off = b.axis if surface == "plane" else across_to(a.origin, b) if surface in ("cylinder", "sphere") \
            else b.axis if kind == "against" else b.xdir
        second = moved(b, b.xdir, 0.0, 3.0 * tol.linear * off)
    elif surface == "cylinder":
        # A side tilted across the contact (about the line at right angles to its axis and the normal).
        second = moved(b, np.cross(b.axis, across_to(a.origin, b)), 3.0 * tol.angular, np.zeros(3))
    else:
        # a plane tilted about a roller's line (the table's x here) still holds it: tilt across the line
        curved = kind == "against" and is_curved_against(a.feature, b.feature)
        second = moved(b, b.ydir if curved else b.xdir, 3.0 * tol.angular, np.zeros(3))
    assert misses(case, second)
    assert float(np.max(np.abs(vector(case, second)))) > 1.0


def across_to(point: np.ndarray, f: PlacedFeature) -> np.ndarray:
    """The unit direction from a side's axis (or a sphere's centre) ``f`` towards ``point``."""
    d = np.asarray(point, dtype=float) - f.origin
    if surface_of(f) == "cylinder":
        d = d - float(d @ f.axis) * f.axis
    return d / np.linalg.norm(d)


unit_vectors = st.tuples(*[st.floats(-1.0, 1.0)] * 3).filter(lambda v: sum(x * x for x in v) > 1.0e-2)


@settings(max_examples=300, deadline=None)
@given(case=st.sampled_from(HELD), axis=unit_vectors, turn=st.floats(-4.0, 0.7), direction=unit_vectors,
       shift=st.floats(-4.0, 0.7))
def test_the_vector_is_small_exactly_when_the_check_accepts(case, axis, turn, direction, shift):
    """A held relation's second feature nudged by up to 5 tolerances (turned 10**turn, shifted 10**shift
    tolerances): the law of the module holds on both sides of the boundary band."""
    tol = case[4]
    d = np.asarray(direction) / np.linalg.norm(direction)
    second = moved(case[3], axis, tol.angular * 10.0**turn, tol.linear * 10.0**shift * d)
    m = float(np.max(np.abs(vector(case, second))))
    holds = not misses(case, second)
    if holds:
        assert m <= accept_bound(case), m
    if m <= hold_bound((*case[:3], second, *case[4:])):
        assert holds, (m, misses(case, second))
