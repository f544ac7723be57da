"""Tests of holes cut out of solids (kr.geometry.holes, through kr.geometry.collision).

The issue's cases at the geometry level (a bolt through two stacked plates, a shaft in a
bearing in a wall, a key in a hub's keyway), blind holes' bottoms, and a cross-check on
10,000 seeded random pairs against dense point sampling of the solids.
"""

from __future__ import annotations

import numpy as np
import pytest

from kr.geometry.collision import Solid, colliding_pairs, penetration, penetrations, solid_from_object
from kr.geometry.holes import Hole
from kr.geometry.tolerance import DEFAULT
from kr.geometry.transforms import transform_from_xyz_rpy as pose
from kr.model.loader import parse_assembly

TOL = DEFAULT.linear

BOLTED = """
assembly: bolted
objects:
  LOWER:
    shape: block
    size: [40, 40, 10]
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 4.5, through: true}
  UPPER:
    shape: block
    size: [40, 40, 10]
    pose: {xyz: [0, 0, 10]}
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 4.5, depth: 10, through: true}
  BOLT: {shape: cylinder, radius: 4, length: 40, pose: {xyz: [0, 0, 10]}}
"""

BEARING = """
assembly: bearing
objects:
  WALL:
    shape: block
    size: [60, 60, 20]
    features:
      BORE: {kind: hole, at: [0, 0, 10], axis: [0, 0, 1], radius: 10, through: true}
  BEARING:
    shape: cylinder
    radius: 10
    length: 20
    features:
      BORE: {kind: hole, at: [0, 0, 10], axis: [0, 0, 1], radius: 5, through: true}
  SHAFT: {shape: cylinder, radius: 5, length: 80}
"""

KEYED = """
assembly: keyed
objects:
  HUB:
    shape: cylinder
    radius: 20
    length: 10
    features:
      BORE: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 6, through: true}
      KEYWAY: {kind: hole, at: [0, 7, 5], axis: [0, 0, 1], profile: {rect: [4, 4]}, through: true}
  KEY: {shape: block, size: [4, 4, 12], pose: {xyz: [0, 7, 0]}}
"""


def solids(text: str, **moved: list[float]) -> dict[str, Solid]:
    model = parse_assembly(text)
    out = {}
    for name, obj in model.objects.items():
        where = model.body2world[name] if name not in moved else pose(moved[name])
        out[name] = solid_from_object(obj, where)
    return out


def test_holes_read_from_features():
    """solid_from_object carries the object's holes: through ones without a bottom, blind ones with theirs."""
    s = solids(BOLTED + """
  CUP:
    shape: block
    size: [10, 10, 10]
    features:
      P: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 2, depth: 6}
""")
    (upper,) = s["UPPER"].holes
    assert upper.radius == 4.5 and upper.depth is None and np.allclose(upper.hole2body[:3, 3], [0, 0, 5])
    (cup,) = s["CUP"].holes
    assert cup.depth == 6.0
    assert s["BOLT"].holes == ()


def test_bolt_through_two_stacked_plates():
    """A bolt lying in both plates' aligned through holes collides with neither."""
    s = solids(BOLTED)
    assert penetration(s["BOLT"], s["LOWER"]) <= TOL
    assert penetration(s["UPPER"], s["BOLT"]) <= TOL
    assert colliding_pairs(s, set()) == []


@pytest.mark.parametrize("offset, hits", [(0.4, False), (0.5, False), (0.5 + 1e-3, True), (2.0, True)])
def test_bolt_offset_sideways(offset, hits):
    """Offset sideways by more than the clearance (0.5), the bolt reaches both plates' material."""
    s = solids(BOLTED, BOLT=[offset, 0, 10])
    depths = penetrations([s["BOLT"], s["BOLT"]], [s["LOWER"], s["UPPER"]])
    assert list(depths > TOL) == [hits, hits]
    found = {(a, b) for a, b, _ in colliding_pairs(s, set())}
    assert found == ({("BOLT", "LOWER"), ("BOLT", "UPPER")} if hits else set())


def test_plates_without_holes_still_collide_with_the_bolt():
    """The same pose with the holes left out is an interpenetration (what the drivers saw before)."""
    s = solids(BOLTED)
    plain = Solid("block", s["LOWER"].body2world, size=(40, 40, 10))
    assert penetration(s["BOLT"], plain) == pytest.approx(15.0)  # drawn up out of it


def test_shaft_in_bearing_in_wall():
    """A shaft inside a bearing's bore inside a wall's bore collides with neither; pulled sideways it does."""
    s = solids(BEARING)
    assert colliding_pairs(s, set()) == []
    off = solids(BEARING, SHAFT=[0.5, 0, 0])
    assert {(a, b) for a, b, _ in colliding_pairs(off, set())} == {("BEARING", "SHAFT")}
    out = solids(BEARING, BEARING=[0, 0.5, 0])
    assert {(a, b) for a, b, _ in colliding_pairs(out, set())} == {("BEARING", "SHAFT"), ("BEARING", "WALL")}


def test_key_in_keyway():
    """A key inside the hub's keyway does not collide with the hub; turned in it, it does."""
    s = solids(KEYED)
    assert penetration(s["KEY"], s["HUB"]) <= TOL
    turned = Solid("block", pose([0, 7, 0], [0, 0, 0.1]), size=(4, 4, 12))
    assert penetration(turned, s["HUB"]) > TOL
    drawn = Solid("block", pose([0, 7, 30]), size=(4, 4, 12))  # drawn off along the axis
    assert penetration(drawn, s["HUB"]) <= TOL


def test_key_in_shaft_keyseat_and_hub_keyway():
    """A key sunk in a shaft's keyseat (a blind slot across its round side) and in the hub's keyway touches neither."""
    s = solids(KEYED + """
  SHAFT:
    shape: cylinder
    radius: 6
    length: 40
    features:
      SEAT: {kind: hole, at: [0, 6, 0], axis: [0, 1, 0], xdir: [1, 0, 0], profile: {rect: [4, 12]}, depth: 2}
""", KEY=[0, 7, 0])
    assert colliding_pairs(s, set()) == []
    seat = Hole(pose([0, 6, 0], [-np.pi / 2, 0, 0]), rect=(4, 12), depth=2)  # its bottom at y = 4
    shaft = Solid("cylinder", np.eye(4), radius=6, length=40, holes=(seat,))
    assert penetration(Solid("block", pose([0, 6, 0]), size=(4, 4, 12)), shaft) <= TOL  # on the bottom
    assert penetration(Solid("block", pose([0, 5.9, 0]), size=(4, 4, 12)), shaft) > TOL  # 0.1 past it
    assert penetration(Solid("block", pose([0.1, 6, 0]), size=(4, 4, 12)), shaft) > TOL  # into its side


def test_blind_hole_bottom():
    """A peg may reach a blind hole's bottom, not past it."""
    cup = Solid("block", np.eye(4), size=(10, 10, 10), holes=(Hole(pose([0, 0, 5]), radius=2, depth=6),))
    at_bottom = Solid("cylinder", pose([0, 0, 4]), radius=2, length=10)  # tip at z = -1, the bottom
    assert penetration(at_bottom, cup) <= TOL
    past = Solid("cylinder", pose([0, 0, 3.9]), radius=2, length=10)
    assert penetration(past, cup) > TOL
    tilted = Solid("cylinder", pose([0, 0, 4], [0.01, 0, 0]), radius=1.9, length=10)
    assert penetration(tilted, cup) > TOL  # its low rim dips below the bottom


# ---- the cross-check against sampling ---------------------------------------------------

PAIRS = 10_000
NODES = np.array([12, 12, 24])  # the sampler's grid nodes along each local axis of the body


def _random_rotation(rng):
    q = rng.normal(size=4)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                     [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                     [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def _frame(R, t):
    out = np.eye(4)
    out[:3, :3], out[:3, 3] = R, t
    return out


def _random_pair(rng):
    """A holed block or cylinder (one hole along its axis, not at its edge) and a body near the hole."""
    thick = rng.uniform(3.0, 10.0)
    r = rng.uniform(1.0, 3.0)
    rect = (2 * r, rng.uniform(1.0, 2 * r)) if rng.random() < 0.3 else None
    depth = None if rng.random() < 0.5 else rng.uniform(1.0, thick - 0.5)
    side = 1.0 if rng.random() < 0.5 else -1.0
    at = np.array([rng.uniform(-3, 3), rng.uniform(-3, 3), side * thick / 2])
    axis_r = np.eye(3) if side > 0 else np.diag([1.0, -1.0, -1.0])
    hole = Hole(_frame(axis_r, at), depth=depth, rect=rect, radius=None if rect else r)
    world = _frame(_random_rotation(rng), rng.uniform(-5, 5, 3))
    if rng.random() < 0.5:
        holed = Solid("block", world, size=(30.0, 30.0, thick), holes=(hole,))
    else:
        holed = Solid("cylinder", world, radius=15.0, length=thick, holes=(hole,))
    # the other body: near the hole's axis, along it or tilted; often made to fit it
    fits = rng.random() < 0.4
    width = min(rect) / 2 if rect else r
    if rng.random() < 0.5:
        radius = rng.uniform(0.3, width) if fits else rng.uniform(0.3, 1.1 * r)
        lateral = radius
        make = dict(kind="cylinder", radius=radius, length=rng.uniform(1.0, 12.0))
    else:
        size = rng.uniform([0.5, 0.5, 1.0], [1.4 * width, 1.4 * width, 12.0]) if fits else \
            rng.uniform([0.5, 0.5, 1.0], [2.2 * r, 2.2 * r, 12.0])
        lateral = float(np.hypot(size[0], size[1])) / 2
        make = dict(kind="block", size=tuple(size))
    tilt = rng.normal(scale=0.02 if fits else 0.15) if rng.random() < 0.8 else rng.uniform(0, np.pi)
    lean = rng.normal(scale=0.02)
    if rng.random() < 0.2:
        tilt = lean = 0.0  # along the hole's axis exactly
    R = axis_r @ pose([0, 0, 0], [tilt, lean, rng.uniform(0, 2 * np.pi)])[:3, :3]
    spread = max(0.0, width - lateral) * 1.1 if fits else 1.2 * r
    a = rng.uniform(0, 2 * np.pi)
    offset = rng.uniform(0, spread) * np.array([np.cos(a), np.sin(a), 0.0])
    centre = at + axis_r @ (offset + [0, 0, rng.uniform(-thick, thick)])
    return holed, Solid(body2world=world @ _frame(R, centre), **make)


def _template() -> np.ndarray:
    axes = [np.linspace(-1.0, 1.0, n) for n in NODES]
    return np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)


def _grid(s: Solid, template: np.ndarray) -> tuple[np.ndarray, float]:
    """Points of the solid (a grid projected onto it) and how far any point of it may be from one."""
    half = s.half_extents.copy()
    if s.kind == "cylinder":
        half[:2] = s.radius
    local = template * half
    if s.kind == "cylinder":
        rad = np.hypot(local[:, 0], local[:, 1])
        local[:, :2] *= np.minimum(1.0, s.radius / np.maximum(rad, 1e-300))[:, None]
    step = 2.0 * half / (NODES - 1)
    return local @ s.body2world[:3, :3].T + s.body2world[:3, 3], float(np.linalg.norm(step)) / 2.0


def _material_margin(s: Solid, points: np.ndarray, holes: bool = True) -> np.ndarray:
    """How deep each point lies in the holed solid's material (1-Lipschitz; <= 0: not in it)."""
    local = (points - s.body2world[:3, 3]) @ s.body2world[:3, :3]
    if s.kind == "block":
        inside = np.min(s.half_extents - np.abs(local), axis=1)
    else:
        inside = np.minimum(s.radius - np.hypot(local[:, 0], local[:, 1]), s.length / 2 - np.abs(local[:, 2]))
    if not holes:
        return inside
    (hole,) = s.holes
    h = (local - hole.hole2body[:3, 3]) @ hole.hole2body[:3, :3]
    if hole.rect is not None:
        out = np.maximum(np.abs(h[:, 0]) - hole.rect[0] / 2, np.abs(h[:, 1]) - hole.rect[1] / 2)
    else:
        out = np.hypot(h[:, 0], h[:, 1]) - hole.radius
    if hole.depth is not None:
        out = np.maximum(out, -hole.depth - h[:, 2])
    return np.minimum(inside, out)


def test_cross_check_against_sampling():
    """On 10,000 random pairs the exact verdict agrees with dense sampling, up to the sampling's reach.

    Found apart, no sample point of the body lies in the holed solid's material; found
    colliding, some sample point comes within the sampling's reach of it (every point of
    the body is within that reach of a sample, and the margin is 1-Lipschitz).
    """
    rng = np.random.default_rng(20261216)
    pairs = [_random_pair(rng) for _ in range(PAIRS)]
    depth = penetrations([a for a, _ in pairs], [b for _, b in pairs])
    template = _template()
    kinds = {"apart": 0, "inside": 0, "colliding": 0}
    for (holed, other), d in zip(pairs, depth, strict=True):
        points, reach = _grid(other, template)
        margin = float(_material_margin(holed, points).max())
        if d <= TOL:
            assert margin <= 1e-6, (holed, other, d, margin)
            centre = other.body2world[:3, 3]  # in the solid with no holes: the hole is what parts them
            kinds["inside" if _material_margin(holed, centre[None, :], holes=False)[0] > 0 else "apart"] += 1
        else:
            assert margin > -reach, (holed, other, d, margin)
            kinds["colliding"] += 1
    assert min(kinds.values()) >= PAIRS // 10, kinds  # each verdict well represented


def test_section_within_is_enough_for_inside_hole():
    """The cheap test never says "within" where the full one does not: over random solids near a hole's axis
    (round and square holes, through and blind, solids along the axis or turned), section_within implies
    inside_hole; and it does say "within" for a coaxial shaft no wider than the hole."""
    from kr.geometry.holes import inside_hole, section_within

    rng = np.random.default_rng(7)
    said = 0
    for _ in range(400):
        R = _random_rotation(rng) if rng.random() < 0.3 else np.eye(3)
        radius = float(rng.uniform(1.0, 4.0))
        rect = (2 * radius, 2 * radius) if rng.random() < 0.3 else None
        hole = Hole(np.eye(4), radius=None if rect else radius, rect=rect,
                    depth=None if rng.random() < 0.5 else float(rng.uniform(1.0, 6.0)))
        centre = np.array([*rng.uniform(-radius, radius, 2), rng.uniform(-8.0, 4.0)])
        half = np.array([*rng.uniform(0.1, radius, 2), rng.uniform(0.5, 4.0)])
        kind = rng.integers(3)
        args = (centre, R, half if kind == 0 else np.array([0.0, 0.0, half[2]]),
                float(half[0]) if kind == 1 else 0.0)
        ball = float(half[0]) if kind == 2 else 0.0
        if kind == 2:
            args = (centre, R, np.zeros(3), 0.0)
        if section_within(np.eye(4), hole, *args, DEFAULT, ball=ball):
            said += 1
            assert inside_hole(np.eye(4), hole, (-10.0, 0.0), *args, DEFAULT, ball=ball)
    assert said > 20
    shaft = (np.array([0.0, 0.0, -2.0]), np.eye(3), np.array([0.0, 0.0, 5.0]), 2.0)
    assert section_within(np.eye(4), Hole(np.eye(4), radius=2.0), *shaft, DEFAULT)
    assert not section_within(np.eye(4), Hole(np.eye(4), radius=1.9), *shaft, DEFAULT)
    assert not section_within(np.eye(4), Hole(np.eye(4), radius=2.0, depth=6.0), *shaft, DEFAULT)  # past the bottom
