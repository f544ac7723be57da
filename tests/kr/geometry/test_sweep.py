"""``first_meetings`` against a dense reference: the mover moved in steps far finer than its size, each pose
tested by :func:`kr.geometry.collision.penetrations`, on random block pairs (where the sweep is exact) and
block and cylinder pairs (where it samples); then the cases a planner leans on: touching faces do not meet, a
shaft drawn out of a through hole meets nothing, a pair interpenetrating where it starts meets at once.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from kr.geometry import sweep
from kr.geometry.collision import Solid, penetrations, solid_from_object
from kr.geometry.sweep import first_meetings
from kr.geometry.tolerance import DEFAULT
from kr.model.loader import parse_assembly
from tests.kr.geometry.solid_strategies import Crossing, along_axes, blocks, crossings, cylinders

TOL = DEFAULT
#: The reference's step: far finer than the smallest solid drawn (1 on a side, radius 1).
STEP = 0.01
#: A reference depth this far past the tolerance is a meeting beyond doubt (rounding aside).
SURE = 2.0 * TOL.linear


def moved(solid: Solid, by: np.ndarray) -> Solid:
    pose = np.array(solid.body2world)
    pose[:3, 3] += by
    return replace(solid, body2world=pose)


def reference(c: Crossing) -> tuple[np.ndarray, np.ndarray]:
    """The sampled ``t`` of the path, every STEP from 0 to its length, and the depth at each.

    Only the samples where the two bounding spheres overlap are tested; elsewhere the
    pair is apart by at least the spheres' gap, which is written as the depth."""
    ts = np.arange(0.0, c.length + STEP / 2, STEP)
    start = np.asarray(c.mover.body2world)[:3, 3]
    centre = np.asarray(c.obstacle.body2world)[:3, 3]
    gap = np.linalg.norm(start[None, :] + ts[:, None] * c.d[None, :] - centre[None, :], axis=1) \
        - c.mover.bounding_radius - c.obstacle.bounding_radius
    depths = -gap
    near = np.flatnonzero(gap < 0.0)
    if len(near):
        depths[near] = penetrations([moved(c.mover, t * c.d) for t in ts[near].tolist()],
                                    [c.obstacle] * len(near), TOL)
    return ts, depths


def settled(c: Crossing) -> bool:
    """Is the crossing one the sweep settles without sampling (along a hole's axis within it, or two cylinders
    along their axes)?"""
    return sweep._along_axes(c.mover, c.obstacle, c.d, 0.0, c.length, TOL) is not None


def hit_of(c: Crossing) -> float:
    return float(first_meetings([c.mover], [c.obstacle], c.d, c.length, TOL)[0])


def runs(meets: np.ndarray) -> list[tuple[int, int]]:
    """The runs of consecutive True samples, as (first, last) indices."""
    out, start = [], None
    for i, m in enumerate(meets.tolist() + [False]):
        if m and start is None:
            start = i
        elif not m and start is not None:
            out.append((start, i - 1))
            start = None
    return out


class TestAgainstTheDenseReference:
    """The law: never clear where the reference meets, never a meeting where it is clear by more than its step."""

    @settings(max_examples=40, deadline=None)
    @given(crossings(blocks(), blocks()))
    def test_blocks_exactly(self, c):
        """Two blocks: the first meeting is the reference's to within one of its steps, either way."""
        hit = hit_of(c)
        ts, depths = reference(c)
        sure = np.flatnonzero(depths > SURE)
        if len(sure):
            first = float(ts[sure[0]])
            assert hit <= first + 1.0e-9, f"clear until {hit}, but the reference meets at {first} by {depths[sure[0]]}"
        meets = np.flatnonzero(depths > TOL.linear)
        if math.isfinite(hit):
            assert 0.0 <= hit <= c.length
            # The depth changes by at most the distance moved: some sample within a step is (almost) meeting.
            window = np.abs(ts - hit) <= STEP
            assert depths[window].max() >= TOL.linear - STEP, f"meets at {hit}, the reference is clear near it"
            if len(meets):
                assert hit >= float(ts[meets[0]]) - STEP - 1.0e-9

    @settings(max_examples=30, deadline=None)
    @given(st.one_of(crossings(blocks(), cylinders()), crossings(cylinders(), blocks()),
                     crossings(cylinders(), cylinders())))
    def test_with_a_cylinder_by_samples(self, c):
        """With a cylinder the sweep samples (steps of half the mover's least half-extent): a meeting it names is
        one, and it misses none the reference holds for longer than that step."""
        hit = hit_of(c)
        ts, depths = reference(c)
        if math.isfinite(hit):
            assert 0.0 <= hit <= c.length
            if settled(c):  # exact: the open interval's start, meeting just after it
                assert depths[np.abs(ts - hit) <= 2.0 * STEP].max() >= TOL.linear - 2.0 * STEP
            else:  # a sample: meeting there
                assert penetrations([moved(c.mover, hit * c.d)], [c.obstacle], TOL)[0] > TOL.linear
        step = sweep.sweep_step(c.mover)
        long_runs = [(i, j) for i, j in runs(depths > TOL.linear) if ts[j] - ts[i] >= step + STEP]
        if long_runs:
            i, _ = long_runs[0]
            assert hit <= float(ts[i]) + step + 1.0e-9, f"clear until {hit}, the reference meets from {ts[i]}"
        meets = np.flatnonzero(depths > TOL.linear)
        if math.isfinite(hit) and len(meets):
            assert hit >= float(ts[meets[0]]) - STEP - 1.0e-9

    @settings(max_examples=60, deadline=None)
    @given(along_axes())
    def test_along_the_axes_without_samples(self, c):
        """Along a hole's axis, or two cylinders' (settled without sampling, :func:`kr.geometry.sweep.meetings`):
        clear where the reference is, meeting where it first meets beyond doubt, to within one of its steps."""
        hit = hit_of(c)
        ts, depths = reference(c)
        # Where the section leaves the hole (by more than the tolerance) the sweep samples: late by a step at most.
        late = 0.0 if settled(c) else sweep.sweep_step(c.mover)
        sure = np.flatnonzero(depths > SURE)
        if len(sure):
            first = float(ts[sure[0]])
            assert hit <= first + late + STEP + 1.0e-9, f"clear until {hit}, but the reference meets at {first}"
        if math.isfinite(hit):
            assert 0.0 <= hit <= c.length
            window = np.abs(ts - hit) <= 2.0 * STEP
            assert depths[window].max() >= TOL.linear - 2.0 * STEP, f"meets at {hit}, the reference is clear near it"

    @settings(max_examples=25, deadline=None)
    @given(st.lists(crossings(blocks(), st.one_of(blocks(), cylinders())), min_size=2, max_size=4))
    def test_each_obstacle_alone(self, cs):
        """With several obstacles, each one's first meeting is what it would be alone (the mover the first's)."""
        c0 = cs[0]
        obstacles = [c.obstacle for c in cs]
        together = first_meetings([c0.mover], obstacles, c0.d, c0.length, TOL)
        alone = [first_meetings([c0.mover], [o], c0.d, c0.length, TOL)[0] for o in obstacles]
        assert together.tolist() == alone


def block(size, xyz=(0.0, 0.0, 0.0)) -> Solid:
    pose = np.eye(4)
    pose[:3, 3] = xyz
    return Solid("block", pose, size=tuple(float(s) for s in size))


class TestTouching:
    """Faces in contact do not meet: a block on a floor slides along it and lifts off it freely."""

    FLOOR = block((40, 40, 10), (0, 0, -5))
    ON = block((4, 4, 4), (0, 0, 2))

    @pytest.mark.parametrize("d", [(1, 0, 0), (0, -1, 0), (0.6, 0.8, 0), (0, 0, 1), (0.6, 0, 0.8)],
                             ids=["+x", "-y", "slanted slide", "+z", "lifting slant"])
    def test_sliding_or_lifting_meets_nothing(self, d):
        """Along the floor's face or off it: never."""
        assert first_meetings([self.ON], [self.FLOOR], d, 10.0, TOL).tolist() == [math.inf]

    def test_pressing_in_meets_at_once(self):
        """Into the floor: as soon as the depth passes the tolerance."""
        hit = first_meetings([self.ON], [self.FLOOR], (0, 0, -1), 10.0, TOL)[0]
        assert 0.0 < hit <= 2.0 * TOL.linear

    def test_side_by_side_slide_past(self):
        """Two blocks face to face slide past each other along the face, and meet when pushed together."""
        left, right = block((4, 4, 4), (-2, 0, 0)), block((4, 4, 4), (2, 0, 0))
        assert first_meetings([left], [right], (0, 1, 0), 20.0, TOL).tolist() == [math.inf]
        assert first_meetings([left], [right], (0, 0, -1), 20.0, TOL).tolist() == [math.inf]
        assert 0.0 < first_meetings([left], [right], (1, 0, 0), 20.0, TOL)[0] <= 2.0 * TOL.linear

    def test_a_gap_closes_where_it_ends(self):
        """A block 3 away meets after 3: where the gap closes (by the tolerance)."""
        hit = first_meetings([block((4, 4, 4), (0, 0, 0))], [block((4, 4, 4), (7, 0, 0))], (1, 0, 0), 20.0, TOL)[0]
        assert hit == pytest.approx(3.0 + TOL.linear, abs=1.0e-9)


SHAFT_IN_PLATES = """
assembly: shaft
objects:
  PLATE:
    shape: block
    size: [30, 30, 10]
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 3, through: true}
      B: {kind: hole, at: [10, 0, 5], axis: [0, 0, 1], radius: 3, depth: 6}
  PIN: {shape: cylinder, radius: 3, length: 20, pose: {xyz: [0, 0, 0]}}
  PEG: {shape: cylinder, radius: 3, length: 8, pose: {xyz: [10, 0, 3]}}
"""
HOLED = parse_assembly(SHAFT_IN_PLATES, "shaft.yaml")


class TestHoles:
    """A hole is cut out of its solid: what stays within it meets nothing; the hole's bottom and walls stop it."""

    plate, pin, peg = (solid_from_object(HOLED.objects[n], HOLED.body2world[n]) for n in ("PLATE", "PIN", "PEG"))

    @pytest.mark.parametrize("d", [(0, 0, 1), (0, 0, -1)], ids=["drawn out", "pushed through"])
    def test_shaft_along_a_through_hole_meets_nothing(self, d):
        """A pin through a through hole leaves it along its axis either way."""
        assert first_meetings([self.pin], [self.plate], d, 40.0, TOL).tolist() == [math.inf]

    def test_shaft_sideways_meets_the_wall(self):
        """Sideways it meets the hole's wall within the first sampled step (half the pin's radius, 1.5)."""
        assert 0.0 < first_meetings([self.pin], [self.plate], (1, 0, 0), 40.0, TOL)[0] <= 1.5

    def test_peg_in_a_blind_hole(self):
        """A peg in a blind hole is drawn out freely; pushed deeper it meets the hole's bottom within the first
        sampled step (half the peg's radius, 1.5)."""
        assert first_meetings([self.peg], [self.plate], (0, 0, 1), 40.0, TOL).tolist() == [math.inf]
        assert 0.0 < first_meetings([self.peg], [self.plate], (0, 0, -1), 40.0, TOL)[0] <= 1.5


class TestAlongTheAxes:
    """Paths along a hole's axis within the hole, and two cylinders along their axes, are settled without samples."""

    plate, pin, peg = TestHoles.plate, TestHoles.pin, TestHoles.peg

    @pytest.mark.parametrize("d", [(0, 0, 1), (0, 0, -1)], ids=["out", "through"])
    def test_a_pin_in_a_through_hole(self, d):
        """Either way along the axis, the pin never meets the plate; nor does the plate moved along the pin."""
        assert sweep._along_axes(self.pin, self.plate, np.array(d, dtype=float), 0.0, 40.0, TOL) == math.inf
        assert sweep._along_axes(self.plate, self.pin, np.array(d, dtype=float), 0.0, 40.0, TOL) == math.inf

    def test_a_peg_in_a_blind_hole(self):
        """Drawn out: settled, clear; pushed deeper towards the bottom: left to the samples."""
        assert sweep._along_axes(self.peg, self.plate, np.array([0.0, 0.0, 1.0]), 0.0, 40.0, TOL) == math.inf
        assert sweep._along_axes(self.peg, self.plate, np.array([0.0, 0.0, -1.0]), 0.0, 40.0, TOL) is None

    def test_two_pins_one_above_the_other(self):
        """Coaxial pins, the lower's top at 10, the upper's bottom at 26: rising, the lower meets the upper once
        the 16 between them are closed and the lengths overlap by the tolerance; set off sideways just past the
        two radii, never."""
        low = Solid("cylinder", np.eye(4), radius=3.0, length=20.0)
        high_pose = np.eye(4)
        high_pose[2, 3] = 30.0
        high = Solid("cylinder", high_pose, radius=2.0, length=8.0)
        up = np.array([0.0, 0.0, 1.0])
        assert sweep._along_axes(low, high, up, 0.0, 40.0, TOL) == pytest.approx(30.0 - 14.0 + TOL.linear)
        beside = high_pose.copy()
        beside[0, 3] = 5.0 + TOL.linear
        assert sweep._along_axes(low, replace(high, body2world=beside), up, 0.0, 40.0, TOL) == math.inf

    def test_a_slanted_path_is_sampled(self):
        assert sweep._along_axes(self.pin, self.plate, np.array([0.6, 0.0, 0.8]), 0.0, 40.0, TOL) is None


class TestAtTheStart:
    """A pair interpenetrating where it starts meets at t = 0, whichever way it goes."""

    @pytest.mark.parametrize("d", [(1, 0, 0), (0, 0, 1), (-0.6, 0.8, 0.0)], ids=["+x", "+z", "slant"])
    def test_blocks(self, d):
        assert first_meetings([block((4, 4, 4))], [block((4, 4, 4), (1, 1, 1))], d, 20.0, TOL).tolist() == [0.0]

    def test_cylinder(self):
        pose = np.eye(4)
        pose[:3, 3] = (0.5, 0, 0)
        cylinder = Solid("cylinder", pose, radius=2.0, length=4.0)
        assert first_meetings([cylinder], [block((4, 4, 4))], (1, 0, 0), 20.0, TOL).tolist() == [0.0]

    def test_nothing_to_go(self):
        """A path of length 0, no movers or no obstacles: never met."""
        assert first_meetings([block((4, 4, 4))], [block((4, 4, 4))], (1, 0, 0), 0.0, TOL).tolist() == [math.inf]
        assert first_meetings([], [block((4, 4, 4))], (1, 0, 0), 5.0, TOL).tolist() == [math.inf]
        assert first_meetings([block((4, 4, 4))], [], (1, 0, 0), 5.0, TOL).tolist() == []


def test_a_ball_rolled_into_a_block_meets_it_where_its_radius_reaches() -> None:
    """A sphere's shadow on every axis is its radius, in the sweep's filter as in the collision test:
    a ball of radius 2 moving along x towards a block's face 10 away meets it just past 8 (its
    step, half the radius); one passing above it meets nothing."""
    ball = Solid("sphere", np.eye(4), radius=2.0)
    pose = np.eye(4)
    pose[:3, 3] = (15.0, 0.0, 0.0)
    wall = Solid("block", pose, size=(10.0, 10.0, 10.0))
    (t,) = first_meetings([ball], [wall], (1.0, 0.0, 0.0), 30.0)
    assert 8.0 < t <= 8.0 + 1.0
    over = Solid("sphere", np.eye(4) @ np.diag([1.0, 1.0, 1.0, 1.0]), radius=2.0)
    lifted = np.array(over.body2world)
    lifted[2, 3] = 7.0 + 1e-3
    assert first_meetings([replace(over, body2world=lifted)], [wall], (1.0, 0.0, 0.0), 30.0)[0] == math.inf


class TestSampleBound:
    """Sampling is bounded as the drivers' sweep is: the same most poses; a path needing more meets at once."""

    def test_the_drivers_bound(self):
        from kr.motion.drivers import MAX_SWEEP_SAMPLES

        assert sweep.MOST_SAMPLES == MAX_SWEEP_SAMPLES

    def test_a_thin_rod_along_a_long_tunnel(self):
        """A rod of radius 0.01 slanting through a 600-long tunnel (a through hole of radius 3 along x) would
        need some 120,000 poses: it is taken as meeting the tunnel at once, where sampling it would have taken
        minutes to find it clear; drawn along the tunnel's axis it is settled clear."""
        from kr.geometry.holes import Hole

        along_x = np.array([[0.0, 0.0, 1.0, 300.0], [0.0, 1.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0, 0, 0, 1.0]])
        tunnel = Solid("block", np.eye(4), size=(600.0, 20.0, 20.0), holes=(Hole(along_x, radius=3.0),))
        rod_pose = np.array([[0.0, 0.0, 1.0, -310.0], [0.0, 1.0, 0.0, 0.0], [-1.0, 0.0, 0.0, 0.0], [0, 0, 0, 1.0]])
        rod = Solid("cylinder", rod_pose, radius=0.01, length=2.0)
        slant = np.array([1.0, 0.0, 0.001]) / math.hypot(1.0, 0.001)
        assert math.isfinite(sweep.first_meetings([rod], [tunnel], slant, 650.0, TOL)[0])
        assert sweep.first_meetings([rod], [tunnel], np.array([1.0, 0.0, 0.0]), 650.0, TOL)[0] == math.inf


class TestDeepening:
    """A pair overlapping where it starts (a body and its fit's partner) meets where the overlap grows."""

    BOX = block((20, 20, 10), (0, 0, 8))  # reaches 2 into the plate below: a tenon's box, say
    PLATE = block((40, 40, 6), (0, 0, 0))

    def test_drawn_out_never(self):
        assert sweep.first_deepening(self.BOX, self.PLATE, (0, 0, 1), 30.0, TOL) == math.inf

    def test_sideways_never(self):
        """Along the plate the overlap stays as it is until the box leaves the plate's edge."""
        assert sweep.first_deepening(self.BOX, self.PLATE, (1, 0, 0), 30.0, TOL) == math.inf

    def test_pushed_in_at_once(self):
        """Deeper into the plate: within one sampled step (half the box's least half-extent, 2.5)."""
        assert 0.0 < sweep.first_deepening(self.BOX, self.PLATE, (0, 0, -1), 30.0, TOL) <= 2.5

    def test_apart_at_the_start_is_a_meeting(self):
        """A pair apart where it starts: first_meetings' answer."""
        above = block((4, 4, 4), (0, 0, 10))
        assert sweep.first_deepening(above, self.PLATE, (0, 0, -1), 30.0, TOL) == pytest.approx(5.0 + TOL.linear)
