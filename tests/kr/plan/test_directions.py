"""``ways_out`` worked by hand: which straight ways a unit's relations leave it, and in what order they are tried.

Each case is a small assembly whose contacts come from :func:`kr.plan.scene.scene_of`, so the
faces' normals and the fits' ways out are the scene's own; ways are written as ``direction_text``
gives them, each with whether it lifts off every face (``lift``) or slides along one (``slide``).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from kr.geometry.tolerance import DEFAULT
from kr.geometry.transforms import matrix_from_rpy
from kr.model.assembly import Relation
from kr.model.loader import load_assembly, parse_assembly
from kr.plan.directions import direction_text, way_key, ways_out
from kr.plan.scene import AGAINST, FIT, Contact, scene_of
from tests.conftest import EXAMPLES

FLOOR = """
  FLOOR: {shape: block, size: [100, 100, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
"""


def ways(text: str, unit: str, previous=None) -> list[tuple[str, str]]:
    """The ways ``unit`` may leave the assembly ``text`` by, best first."""
    scene = scene_of(parse_assembly(text, "ways.yaml"))
    return [(direction_text(w.d), "lift" if w.lifts else "slide")
            for w in ways_out(scene.contacts[unit], scene.tol, previous)]


ON_FLOOR = f"""
assembly: on-floor
objects:{FLOOR}
  B: {{shape: block, size: [4, 4, 4], pose: {{xyz: [0, 0, 2]}}}}
relations:
  - against: [B.bottom, FLOOR.top]
"""


class TestFaces:
    """Againsts admit the half-spaces their faces leave open; lifts before slides, upwards first."""

    def test_block_on_a_floor(self):
        """Up first (it lifts off), then the four slides along the floor in the axes' order; never down."""
        assert ways(ON_FLOOR, "B") == [("+z", "lift"), ("+x", "slide"), ("+y", "slide"), ("-x", "slide"),
                                       ("-y", "slide")]

    def test_previous_way_first(self):
        """The way the previous piece left by comes first, even a slide before the lift (fewer turns of the base)."""
        assert ways(ON_FLOOR, "B", previous=(-1.0, 0.0, 0.0))[0] == ("-x", "slide")
        assert ways(ON_FLOOR, "B", previous=(0.0, 0.0, -1.0))[0] == ("+z", "lift")  # not admitted: no change

    def test_between_floor_and_roof(self):
        """Held from above and below: only the slides between the two faces, none lifting."""
        text = f"""
assembly: sandwich
objects:{FLOOR}
  ROOF: {{shape: block, size: [100, 100, 2], pose: {{xyz: [0, 0, 5]}}, stationary: true}}
  B: {{shape: block, size: [4, 4, 4], pose: {{xyz: [0, 0, 2]}}}}
relations:
  - against: [B.bottom, FLOOR.top]
  - against: [B.top, ROOF.bottom]
"""
        assert ways(text, "B") == [("+x", "slide"), ("+y", "slide"), ("-x", "slide"), ("-y", "slide")]

    def test_corner_of_two_walls(self):
        """On a floor in the corner of walls facing +x and +y: straight up (sliding along both walls) comes first,
        as products are built top down; then the way away from all three faces (their normals' sum), which
        lifts off all of them; then out along each wall; nothing into a wall."""
        text = f"""
assembly: corner
objects:{FLOOR}
  WX: {{shape: block, size: [2, 20, 10], pose: {{xyz: [-1, 5, 5]}}, stationary: true}}
  WY: {{shape: block, size: [20, 2, 10], pose: {{xyz: [5, -1, 5]}}, stationary: true}}
  B: {{shape: block, size: [4, 4, 4], pose: {{xyz: [2, 2, 2]}}}}
relations:
  - against: [B.bottom, FLOOR.top]
  - against: [B.left, WX.right]
  - against: [B.front, WY.back]
"""
        third = direction_text([1 / math.sqrt(3)] * 3)
        assert ways(text, "B") == [("+z", "slide"), (third, "lift"), ("+x", "slide"), ("+y", "slide")]

    def test_free_unit(self):
        """With no relations any way is admitted: the six world axes are offered, up first."""
        # The floor (were it free) lifts off B downwards, or slides.
        assert ways(ON_FLOOR, "FLOOR") == [("-z", "lift"), ("+x", "slide"), ("+y", "slide"), ("-x", "slide"),
                                           ("-y", "slide")]
        assert [(direction_text(w.d), w.lifts) for w in ways_out([], DEFAULT)] == [
            ("+z", True), ("+x", True), ("+y", True), ("-x", True), ("-y", True), ("-z", True)]


THROUGH = """
assembly: through
objects:
  PLATE:
    shape: block
    size: [30, 30, 10]
    stationary: true
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 3, through: true}
  PIN: {shape: cylinder, radius: 3, length: 20, pose: {xyz: [0, 0, 2]}}
relations:
  - fit: [PIN.shaft, PLATE.H]
"""

THREAD = """
assembly: thread
objects:
  BOLT: {shape: cylinder, radius: 4, length: 40, pose: {xyz: [0, 0, 20]}, stationary: true}
  NUT:
    shape: block
    size: [14, 14, 8]
    features:
      H: {kind: hole, at: [0, 0, 4], axis: [0, 0, 1], radius: 4, through: true}
relations:
  - thread: {shaft: BOLT.shaft, hole: NUT.H, pitch: 1.5}
"""


class TestAxes:
    """A fit admits its axis alone, either way along it; a thread only the way that unscrews it."""

    def test_fit_in_a_through_hole(self):
        """A pin through a plate: drawn out up first, or pushed on through down; nothing sideways."""
        assert ways(THROUGH, "PIN") == [("+z", "lift"), ("-z", "lift")]
        assert ways(THROUGH, "PLATE") == [("+z", "lift"), ("-z", "lift")]

    def test_thread_only_out(self):
        """A nut on a bolt's tip (the bolt's shaft points down) comes off downwards, unscrewing; the bolt, held
        instead, only goes back up out of the nut."""
        scene = scene_of(parse_assembly(THREAD, "thread.yaml"))
        (nut,) = ways_out(scene.contacts["NUT"], scene.tol)
        (bolt,) = ways_out(scene.contacts["BOLT"], scene.tol)
        assert (direction_text(nut.d), nut.unscrews) == ("-z", True)
        assert (direction_text(bolt.d), bolt.unscrews) == ("+z", True)

    def test_fit_and_face(self):
        """A bolt's head on the plate keeps only the way out of the hole, lifting off the plate."""
        text = THROUGH.replace("PIN: {shape: cylinder, radius: 3, length: 20, pose: {xyz: [0, 0, 2]}}", """PIN:
    pose: {xyz: [0, 0, 0]}
    parts:
      SHANK: {shape: cylinder, radius: 3, length: 20, pose: {xyz: [0, 0, -5]}}
      HEAD: {shape: cylinder, radius: 6, length: 4, pose: {xyz: [0, 0, 7]}}""").replace(
            "  - fit: [PIN.shaft, PLATE.H]", "  - fit: [SHANK.shaft, PLATE.H]\n  - against: [HEAD.bottom, PLATE.top]")
        assert ways(text, "PIN") == [("+z", "lift")]


def contact(kind: str, normal, index: int = 0) -> Contact:
    """A contact of unit U with V, the way ``normal`` out (hand-made: any axis)."""
    rel = Relation(kind, f"U.f{index}", f"V.g{index}", fit="circular" if kind == FIT else None)
    return Contact(index, rel, "U", "V", kind, tuple(float(x) for x in normal), rel.first, rel.second)


class TestHandMadeContacts:
    """Axes off the world's: the ways are the contacts' own directions, and several contacts admit what all do."""

    def test_slanted_fit(self):
        """A fit along a slanted axis: exactly that axis, out first."""
        s = 1 / math.sqrt(2)
        found = ways_out([contact(FIT, (s, 0, s))], DEFAULT)
        assert [w.d for w in found] == [(s, 0, s), (-s, 0, -s)]

    def test_crossed_fits_hold(self):
        """Two fits with crossed axes admit no way at all."""
        assert ways_out([contact(FIT, (0, 0, 1)), contact(FIT, (1, 0, 0), 1)], DEFAULT) == []

    def test_fit_and_against_across_it(self):
        """A fit whose way out runs into a face keeps only the way away from the face."""
        found = ways_out([contact(FIT, (0, 0, 1)), contact(AGAINST, (0, 0, -1), 1)], DEFAULT)
        assert [(direction_text(w.d), w.lifts, w.unscrews) for w in found] == [("-z", True, False)]

    @pytest.mark.parametrize(("tilt", "admitted"), [(1.0e-7, True), (-1.0e-7, True), (-1.0e-5, False)],
                             ids=["away", "in by less than the tolerance", "in by more"])
    def test_face_within_the_tolerance(self, tilt, admitted):
        """A slide that dips into a face by less than the angular tolerance is still a slide; by more, refused."""
        normal = (math.sin(tilt), 0.0, math.cos(tilt))
        found = {direction_text(w.d): w.lifts for w in ways_out([contact(AGAINST, normal)], DEFAULT)}
        assert ("+x" in found) is admitted
        if admitted:
            assert found["+x"] is (tilt > math.sin(DEFAULT.angular))


class TestBlindHoles:
    """A blind hole's fit is left only by drawing out (pushing on would go through the hole's bottom); a hole whose
    depth reaches its body's far side goes through, whatever it is called."""

    def test_only_drawn_out(self):
        text = THROUGH.replace("radius: 3, through: true}", "radius: 3, depth: 6}").replace(
            "length: 20, pose: {xyz: [0, 0, 2]}", "length: 8, pose: {xyz: [0, 0, 3]}")
        assert ways(text, "PIN") == [("+z", "lift")]
        assert ways(text, "PLATE") == [("-z", "lift")]

    def test_depth_to_the_far_side(self):
        """The plate is 10 thick: a hole 10 deep from its top opens at its bottom."""
        text = THROUGH.replace("radius: 3, through: true}", "radius: 3, depth: 10}").replace(
            "length: 20, pose: {xyz: [0, 0, 2]}", "length: 8, pose: {xyz: [0, 0, 2]}")
        assert ways(text, "PIN") == [("+z", "lift"), ("-z", "lift")]


class TestTurnedFaces:
    """Faces turned off the world's axes slide along their own edges: between two opposite faces the only ways are
    in their plane, and the world's axes are not in it."""

    def test_between_turned_floor_and_roof(self):
        text = """
assembly: turned-sandwich
objects:
  FLOOR: {shape: block, size: [100, 100, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  ROOF: {shape: block, size: [100, 100, 2], pose: {xyz: [0, 0, 5]}, stationary: true}
  B: {shape: block, size: [4, 4, 4], pose: {xyz: [0, 0, 2]}}
relations:
  - against: [B.bottom, FLOOR.top]
  - against: [B.top, ROOF.bottom]
"""
        model = parse_assembly(text, "sandwich.yaml")
        R = matrix_from_rpy([30.0, 20.0, 0.0])
        turned = parse_assembly(text.replace("{xyz: [0, 0, -5]}", _turned(R, (0, 0, -5))).replace(
            "{xyz: [0, 0, 5]}", _turned(R, (0, 0, 5))).replace("{xyz: [0, 0, 2]}", _turned(R, (0, 0, 2))),
            "turned.yaml")
        assert len(model.relations) == len(turned.relations) == 2
        scene = scene_of(turned)
        found = ways_out(scene.contacts["B"], scene.tol)
        expected = {way_key(s * R[:, i]) for i in (0, 1) for s in (1.0, -1.0)}
        assert {way_key(w.d) for w in found} == expected
        assert not any(w.lifts for w in found)


def _turned(R, at) -> str:
    """A pose as a matrix: turned by R (about the origin), then at R @ at."""
    p = R @ np.asarray(at, dtype=float)
    rows = [[*R[i].tolist(), float(p[i])] for i in range(3)] + [[0, 0, 0, 1]]
    return "{matrix: " + str(rows) + "}"


class TestCurvedContacts:
    """A curved against binds along its contact's normal, not along a side's axis."""

    def test_a_roll_on_a_log(self):
        """The roll may lift off the log (+z, the contact's normal) or slide along it (x); nothing lifts along x."""
        scene = scene_of(load_assembly(EXAMPLES / "curved" / "contacts.yaml"))
        (log,) = [c for c in scene.contacts["ROLL"] if c.other == "LOG"]
        assert log.normal == pytest.approx((0.0, 0.0, 1.0))
        found = ways_out([log], scene.tol)
        assert found[0].d == pytest.approx((0.0, 0.0, 1.0)) and found[0].lifts
        assert all(not w.lifts for w in found if abs(w.d[2]) < 1e-9)
