"""Where a slide ends a relation, in closed form (kr.motion.range_limits): a face's outline leaves its partner's exactly
where the relation check's separation crosses zero, for rectangles and discs at any angle; a fit's depth ends where
depth_range says."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from kr.errors import LoadError
from kr.geometry.features import place
from kr.geometry.relation_check import face_separation, insertion_depth
from kr.kb.knowledge_base import KnowledgeBase
from kr.motion.range_limits import BOTTOM, FAR_MOUTH, MOUTH, outside_relations, slide_limits
from tests.conftest import EXAMPLES

PAIR = """\
assembly: pair
objects:
  BASE: {{{base}, pose: {{rpy: [0, 0, {base_yaw}]}}, stationary: true}}
  M: {{{mover}, pose: {{xyz: [{x}, {y}, {z}], rpy: [0, 0, {yaw}]}}}}
relations:
  - against: [M.bottom, BASE.top]
"""

SHAPES = {
    "block": lambda a, b, h: f"shape: block, size: [{a}, {b}, {h}]",
    "cylinder": lambda a, b, h: f"shape: cylinder, radius: {a / 2}, length: {h}",
}


def pair(base: str, mover: str, sizes: tuple[float, float, float, float], x: float, y: float, yaw: float,
         base_yaw: float) -> KnowledgeBase | None:
    a, b, c, d = sizes
    text = PAIR.format(base=SHAPES[base](a, b, 10), mover=SHAPES[mover](c, d, 4), x=x, y=y, z=7, yaw=yaw,
                       base_yaw=base_yaw)
    try:
        return KnowledgeBase.from_text(text, "<pair>")
    except LoadError:
        return None  # the outlines do not overlap where they start: no relation to follow


def separation_after(kb: KnowledgeBase, d: np.ndarray, s: float) -> float:
    """The against's separation with M slid by ``s d``."""
    pose = kb.pose("M").copy()
    pose[:3, 3] += s * d
    return face_separation(place(kb.model.feature("M.bottom"), pose), kb.placed("BASE.top"))


@settings(max_examples=120, deadline=None)
@given(base=st.sampled_from(list(SHAPES)), mover=st.sampled_from(list(SHAPES)),
       sizes=st.tuples(*[st.sampled_from([4.0, 10.0, 25.0])] * 4), x=st.floats(-12, 12), y=st.floats(-12, 12),
       yaw=st.floats(0, 90), base_yaw=st.floats(0, 90), heading=st.floats(0, 360))
def test_an_outline_leaves_its_partner_where_the_separation_crosses_zero(base, mover, sizes, x, y, yaw, base_yaw,
                                                                          heading):
    """Just short of each limit the outlines still overlap; just past it they are apart."""
    kb = pair(base, mover, sizes, x, y, yaw, base_yaw)
    assume(kb is not None)
    (rel,) = outside_relations(kb, frozenset({"M"}))
    d = np.array([math.cos(math.radians(heading)), math.sin(math.radians(heading)), 0.0])
    limit = slide_limits(kb, rel, d)
    for sign, s in ((1.0, limit.plus), (-1.0, limit.minus)):
        assert math.isfinite(s) and s >= 0.0
        eps = 1.0e-6 * max(1.0, s)
        assert separation_after(kb, sign * d, s - eps) < 0.0
        assert separation_after(kb, sign * d, s + eps) > 0.0


def test_two_rectangles_by_hand():
    """A 10 x 10 block centred on a 25 x 4 one, slid along x: 17.5 either way; along y, 7 either way."""
    kb = pair("block", "block", (25, 4, 10, 10), 0.0, 0.0, 0.0, 0.0)
    (rel,) = outside_relations(kb, frozenset({"M"}))
    along_x = slide_limits(kb, rel, np.array([1.0, 0.0, 0.0]))
    along_y = slide_limits(kb, rel, np.array([0.0, 1.0, 0.0]))
    assert (along_x.plus, along_x.minus) == pytest.approx((17.5, 17.5))
    assert (along_y.plus, along_y.minus) == pytest.approx((7.0, 7.0))
    assert along_x.plus_end is None


def test_a_disc_on_a_rectangle_by_hand():
    """A disc of radius 5 centred at x = 3 on a 25 x 4 face: it leaves the face at x = 12.5 + 5, and along y at
    2 + 5, the rectangle grown by the disc."""
    kb = pair("block", "cylinder", (25, 4, 10, 10), 3.0, 0.0, 0.0, 0.0)
    (rel,) = outside_relations(kb, frozenset({"M"}))
    along_x = slide_limits(kb, rel, np.array([1.0, 0.0, 0.0]))
    assert (along_x.plus, along_x.minus) == pytest.approx((14.5, 20.5))
    along_y = slide_limits(kb, rel, np.array([0.0, 1.0, 0.0]))
    assert (along_y.plus, along_y.minus) == pytest.approx((7.0, 7.0))


def test_a_fit_ends_at_its_mouth_its_bottom_or_its_far_mouth():
    """The keyed bar (a blind slot 15 deep, the tenon 10 in): 10 out, 5 to the bottom; the drawer's rods (through
    holes 40 deep on rods 100 long, 60 in): 60 out, 80 to the far mouth."""
    bar = KnowledgeBase.load(EXAMPLES / "keyed.yaml")
    (fit,) = outside_relations(bar, frozenset({"BAR"}))
    depth = insertion_depth(bar.placed(fit.first), bar.placed(fit.second))
    up = slide_limits(bar, fit, np.array([0.0, 0.0, 1.0]))
    assert (up.plus, up.plus_end, up.minus, up.minus_end) == pytest.approx((depth, MOUTH, 15.0 - depth, BOTTOM))
    drawer = KnowledgeBase.load(EXAMPLES / "drawer.yaml")
    first, _ = outside_relations(drawer, frozenset({"DRAWER"}))
    out = slide_limits(drawer, first, np.array([-1.0, 0.0, 0.0]))
    assert (out.plus, out.plus_end, out.minus, out.minus_end) == pytest.approx((60.0, MOUTH, 80.0, FAR_MOUTH))


def test_only_relations_with_bodies_outside_the_set_count():
    """The hinge's leaf and pin together: the fit between them is inside the set; the others are outside."""
    kb = KnowledgeBase.load(EXAMPLES / "hinge.yaml")
    names = [r.name for r in outside_relations(kb, frozenset({"LEAF2", "PIN"}))]
    assert names == ["fit:PIN.shaft:LEAF1.H", "against:LEAF2.bottom:LEAF1.top"]
    assert [r.first_moves for r in outside_relations(kb, frozenset({"LEAF2", "PIN"}))] == [True, True]
