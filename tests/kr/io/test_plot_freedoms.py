"""kr plot --dof: a body's freedoms drawn from kr dof's exact twists, arrows for slides, axes for turns."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from kr.geometry.tolerance import DEFAULT
from kr.io.plot import DOF_COLOURS, Dot, Line, Polyline, Text, render, to_svg
from kr.io.plot.freedoms import SCREW, SLIDE, TURN, freedoms_of
from kr.kb.knowledge_base import KnowledgeBase
from tests.cli.conftest import run
from tests.conftest import EXAMPLES

SVG = "{http://www.w3.org/2000/svg}"

#: (file, body, kinds of its freedoms in order)
CASES = [
    ("fig17.yaml", "B1", [SLIDE, SLIDE, TURN]),
    ("hinge.yaml", "LEAF2", [TURN]),
    ("drawer.yaml", "DRAWER", [SLIDE]),
    ("roller.yaml", "ROLLER", [SLIDE, SLIDE, TURN, TURN]),
    ("ball.yaml", "BALL", [SLIDE, SLIDE, TURN, TURN, TURN]),
    ("ball.yaml", "SEAT", [TURN, TURN, TURN]),
    ("bolted-joint-nut.yaml", "NUT", [SCREW]),
    ("bolt.yaml", "NUT", []),
    ("joints/door-hinge.yaml", "DOOR", [TURN]),
    ("joints/lead-screw.yaml", "NUT", [SCREW]),
    ("joints/slider.yaml", "CART", [SLIDE]),
    ("joints/ball-joint.yaml", "STICK", [TURN, TURN, TURN]),
]
IDS = [f"{f.split('.')[0].replace('/', '-')}-{b}" for f, b, _ in CASES]


def cross2(a: np.ndarray, b: np.ndarray) -> float:
    return float(a[0] * b[1] - a[1] * b[0])


def projector(rows: np.ndarray) -> np.ndarray:
    """The orthogonal projector onto the span of ``rows`` (twists at the origin)."""
    rows = np.asarray(rows, dtype=float).reshape(-1, 6)
    if not len(rows):
        return np.zeros((6, 6))
    q, _ = np.linalg.qr(rows.T)
    return q @ q.T


@pytest.mark.parametrize(("name", "body", "kinds"), CASES, ids=IDS)
def test_freedoms_span_kr_dof_json_twists(name, body, kinds):
    """The freedoms drawn are as many as kr dof --json's, and their twists span the same space."""
    result = run("dof", str(EXAMPLES / name), body, "--json")
    assert result.exit_code == 0, result.output
    doc = json.loads(result.output)
    drawing = render(KnowledgeBase.load(EXAMPLES / name), "iso", dof=[body])
    freedoms = drawing.freedoms[body]
    assert [f.kind for f in freedoms] == kinds and len(freedoms) == doc["freedoms"]
    twists = np.array([f.twist() for f in freedoms]).reshape(-1, 6)
    assert projector(twists) == pytest.approx(projector(np.array(doc["twists"])), abs=1e-6)


def test_axes_pass_near_the_body():
    """A plane contact's turn is drawn through the body's centre, not about the world origin's parallel axis."""
    kb = KnowledgeBase.load(EXAMPLES / "fig17.yaml")
    (turn,) = [f for f in render(kb, "iso", dof=["B1"]).freedoms["B1"] if f.kind == TURN]
    assert turn.direction == pytest.approx([0, 0, 1]) and turn.point == pytest.approx(kb.pose("B1")[:3, 3])


def test_hinge_axis_is_the_pin():
    """hinge's LEAF2 turns about the pin's axis (z through x = 100, y = 0), at its point nearest the leaf."""
    kb = KnowledgeBase.load(EXAMPLES / "hinge.yaml")
    (turn,) = render(kb, "iso", dof=["LEAF2"]).freedoms["LEAF2"]
    assert turn.direction == pytest.approx([0, 0, 1]) and turn.point[:2] == pytest.approx([100, 0])
    assert turn.point[2] == pytest.approx(kb.pose("LEAF2")[2, 3])


def test_screw_pitch():
    """bolted-joint-nut's NUT screws on its M8 thread: 1.25 a turn."""
    (screw,) = render(KnowledgeBase.load(EXAMPLES / "bolted-joint-nut.yaml"), "iso", dof=["NUT"]).freedoms["NUT"]
    assert screw.kind == SCREW and screw.pitch * 2 * np.pi == pytest.approx(1.25)


class TestDrawn:
    """The arrows start at the body's centre along each slide; each axis is a dashed line through its point."""

    def test_fig17_b1_iso(self):
        kb = KnowledgeBase.load(EXAMPLES / "fig17.yaml")
        drawing = render(kb, "iso", dof=["B1"])
        centre = drawing.project(kb.pose("B1")[:3, 3])
        arrows = [p for p in drawing.in_group("dof B1", "arrow") if isinstance(p, Line)]
        axes = [p for p in drawing.in_group("dof B1", "axis") if isinstance(p, Line)]
        heads = drawing.in_group("dof B1", "arrow-head")
        assert len(arrows) == len(heads) == 2 and len(axes) == 1
        slides = [f for f in drawing.freedoms["B1"] if f.kind == SLIDE]
        for arrow, head, slide in zip(arrows, heads, slides, strict=True):
            assert arrow.start == pytest.approx(centre)
            seen = drawing.project(kb.pose("B1")[:3, 3] + slide.direction) - centre
            drawn = np.array(arrow.end) - centre
            assert cross2(seen, drawn) == pytest.approx(0, abs=1e-6) and seen @ drawn > 0
            assert isinstance(head, Polyline) and head.fill == arrow.colour == DOF_COLOURS[0]
            assert drawn @ (np.array(head.points[0]) - np.array(arrow.end)) > 0  # the tip beyond the shaft
        (axis,) = axes
        assert axis.dashed
        through = drawing.project(kb.pose("B1")[:3, 3])
        ends = np.array([axis.start, axis.end])
        assert cross2(ends[1] - ends[0], through - ends[0]) == pytest.approx(0, abs=1e-6)
        assert (ends[0] - through) @ (drawing.project(kb.pose("B1")[:3, 3] + [0, 0, 1]) - through) < 0

    def test_seen_end_on(self):
        """In the top view B1's turn about z is seen along its axis: a ring with a cross about its point."""
        kb = KnowledgeBase.load(EXAMPLES / "fig17.yaml")
        drawing = render(kb, "top", dof=["B1"])
        ring, *cross = drawing.in_group("dof B1", "axis")
        assert isinstance(ring, Polyline) and [type(p) for p in cross] == [Line, Line]
        centre = drawing.project(kb.pose("B1")[:3, 3])
        assert np.mean(ring.points, axis=0) == pytest.approx(centre)
        assert np.mean([p.start for p in cross] + [p.end for p in cross], axis=0) == pytest.approx(centre)

    def test_slide_seen_end_on(self):
        """In the front view (along +y) B1's slide along x is an arrow, its slide along y a ring with a dot."""
        kb = KnowledgeBase.load(EXAMPLES / "fig17.yaml")
        drawing = render(kb, "front", dof=["B1"])
        end_on = drawing.in_group("dof B1", "arrow")
        assert [type(p) for p in end_on] == [Line, Polyline, Dot]  # x seen as an arrow; y as ring and dot
        assert end_on[2].centre == pytest.approx(drawing.project(kb.pose("B1")[:3, 3]))

    def test_legend_names_the_code(self):
        drawing = render(KnowledgeBase.load(EXAMPLES / "fig17.yaml"), "iso", dof=["B1", "B2"])
        texts = [p.text for p in drawing.in_group("legend", "dof") if isinstance(p, Text)]
        assert texts == ["B1 TPR: 2 slides, 1 turn", "B2 TPR: 2 slides, 1 turn"]

    def test_fix_draws_nothing_but_says_so(self):
        drawing = render(KnowledgeBase.load(EXAMPLES / "bolt.yaml"), "iso", dof=["NUT"])
        assert not drawing.in_group("dof NUT")
        assert [p.text for p in drawing.in_group("legend", "dof") if isinstance(p, Text)] == ["NUT FIX: no motion"]

    def test_in_the_svg(self):
        """Each --dof body has its group, data-body its name, holding its arrows and axes."""
        root = ET.fromstring(to_svg(render(KnowledgeBase.load(EXAMPLES / "roller.yaml"), "iso", dof=["ROLLER"])))
        (group,) = root.findall(f"{SVG}g[@class='dof']")
        assert group.get("data-body") == "ROLLER"
        assert len(group.findall(f"{SVG}line[@class='arrow']")) == 2
        axes = group.findall(f"{SVG}line[@class='axis']")
        assert len(axes) == 2 and all(a.get("stroke-dasharray") for a in axes)

    def test_arrows_are_in_the_image(self):
        """The fit makes room for the arrows and axes."""
        drawing = render(KnowledgeBase.load(EXAMPLES / "roller.yaml"), "front", (400, 300), dof=["ROLLER"])
        for p in drawing.in_group("dof ROLLER"):
            if isinstance(p, Line):
                for x, y in (p.start, p.end):
                    assert -1 <= x <= 401 and -1 <= y <= 301


def test_no_freedoms_for_no_twists():
    assert freedoms_of(np.zeros((0, 6)), np.zeros(3), DEFAULT) == []


@given(seed=st.integers(0, 2**32 - 1), k=st.integers(0, 6), centre=st.lists(st.floats(-100, 100), min_size=3,
                                                                             max_size=3))
def test_any_space_is_spanned_again(seed, k, centre):
    """Whatever the allowed space (a random one of k dimensions, turns, slides and screws mixed) and the
    centre, the freedoms are k, slides first, and their twists span the space again."""
    rng = np.random.default_rng(seed)
    q, _ = np.linalg.qr(rng.normal(size=(6, 6)))
    space = q[:, :k].T
    freedoms = freedoms_of(space, np.array(centre), DEFAULT)
    kinds = [f.kind for f in freedoms]
    assert len(freedoms) == k and kinds == sorted(kinds, key=lambda kind: kind != SLIDE)
    for f in freedoms:
        assert np.linalg.norm(f.direction) == pytest.approx(1.0)
    twists = np.array([f.twist() for f in freedoms]).reshape(-1, 6)
    assert projector(twists) == pytest.approx(projector(space), abs=1e-6)
