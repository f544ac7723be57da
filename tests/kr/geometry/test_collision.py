"""Tests of kr.geometry.collision: interpenetration of blocks and cylinders, and the many-body search."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from kr.geometry.collision import (
    Solid,
    SolidError,
    bounding_radius,
    colliding_pairs,
    penetration,
    penetrations,
    solid_from_object,
    solids_from_model,
)
from kr.geometry.tolerance import DEFAULT
from kr.geometry.transforms import transform_from_xyz_rpy
from kr.model.loader import parse_assembly

S2 = np.sqrt(2.0)


def block(xyz, rpy=(0, 0, 0), size=(10, 10, 10)):
    return Solid("block", transform_from_xyz_rpy(xyz, rpy), size=size)


def cyl(xyz, rpy=(0, 0, 0), r=5.0, length=10.0):
    return Solid("cylinder", transform_from_xyz_rpy(xyz, rpy), radius=r, length=length)


LYING = (0, np.pi / 2, 0)  # a cylinder with its axis along world x

CASES = [
    # (a, b, expected depth); touching cases expect 0
    (block([0, 0, 0]), block([10, 0, 0]), 0.0),
    (block([0, 0, 0]), block([9.9, 0, 0]), 0.1),
    (block([0, 0, 0]), block([9.9, 3, -2]), 0.1),
    (block([0, 0, 0]), block([5 + 5 * S2, 0, 0], (0, 0, np.pi / 4)), 0.0),  # edge on face
    (block([0, 0, 0]), block([5 + 5 * S2 - 0.2, 0, 0], (0, 0, np.pi / 4)), 0.2),
    (block([0, 0, 0]), block([11, 11, 0]), -1.0),
    (block([0, 0, 0]), cyl([0, 0, 10]), 0.0),  # cap on face
    (block([0, 0, 0]), cyl([0, 0, 9.5]), 0.5),
    (block([0, 0, 0]), cyl([0, 0, 10], LYING), 0.0),  # side on face
    (block([0, 0, 0]), cyl([0, 0, 9.7], LYING), 0.3),
    (block([0, 0, 0]), cyl([5 + 5 / S2, 5 + 5 / S2, 0]), 0.0),  # side along an edge
    (block([0, 0, 0]), cyl([5 + 5 / S2 - 0.1, 5 + 5 / S2 - 0.1, 0]), 0.1 * S2),
    (block([0, 0, 0]), cyl([10, 0, 0]), 0.0),  # side on side face
    (block([0, 0, 0]), cyl([12, 0, 0]), -2.0),
    (cyl([0, 0, 0]), cyl([10, 0, 0]), 0.0),  # parallel sides
    (cyl([0, 0, 0]), cyl([9.9, 0, 0]), 0.1),
    (cyl([0, 0, 0]), cyl([0, 0, 10]), 0.0),  # cap on cap
    (cyl([0, 0, 0]), cyl([0, 0, 9.8]), 0.2),
    (cyl([0, 0, 0]), cyl([0, 0, 10], LYING), 0.0),  # side on cap
    (cyl([0, 0, 0]), cyl([0, 0, 9.6], LYING), 0.4),
    (cyl([0, 0, 0], LYING), cyl([0, 10, 0], (np.pi / 2, 0, 0)), 0.0),  # crossed sides
    (cyl([0, 0, 0], LYING), cyl([0, 9.5, 0], (np.pi / 2, 0, 0)), 0.5),
    (cyl([0, 0, 0], LYING), cyl([0, 0, 10], (np.pi / 2, 0, 0)), 0.0),
    (cyl([0, 0, 0], LYING), cyl([0, 0, 9], (np.pi / 2, 0, 0)), 1.0),
]


@pytest.mark.parametrize("a, b, expected", CASES, ids=[f"case{i}" for i in range(len(CASES))])
def test_known_depths(a, b, expected):
    """Touching gives 0 (not interpenetration); slight overlaps give their depth; either order."""
    assert penetration(a, b) == pytest.approx(expected, abs=1e-9)
    assert penetration(b, a) == pytest.approx(expected, abs=1e-9)
    assert bool(penetration(a, b) > DEFAULT.linear) == bool(expected > DEFAULT.linear)


def test_batch_matches_single():
    """penetrations over many pairs of mixed kinds equals one pair at a time."""
    a = [c[0] for c in CASES]
    b = [c[1] for c in CASES]
    batch = penetrations(a, b)
    assert np.allclose(batch, [penetration(x, y) for x, y in zip(a, b, strict=True)])
    with pytest.raises(ValueError, match="as many"):
        penetrations(a, b[:-1])
    assert penetrations([], []).shape == (0,)


@pytest.mark.parametrize(
    "kw, match",
    [
        (dict(kind="cone", size=(1, 1, 1)), "expected a solid kind"),
        (dict(kind="block", size=(1, 0, 1)), "a block needs size"),
        (dict(kind="cylinder", radius=1.0), "a cylinder needs radius and length"),
        (dict(kind="sphere", radius=0.0), "a sphere needs a positive radius"),
    ],
    ids=["kind", "zero-size", "no-length", "zero-radius"],
)
def test_bad_solids(kw, match):
    """A solid that cannot be is refused, saying why."""
    with pytest.raises(SolidError, match=match):
        Solid(body2world=np.eye(4), **kw)


def test_solid_from_object():
    """Solids come from the loader's objects; assemblies are refused (their parts are the solids)."""
    model = parse_assembly(
        """
assembly: t
objects:
  B1: {shape: block, size: [4, 6, 8], pose: {xyz: [1, 2, 3]}}
  S1: {shape: cylinder, radius: 2, length: 10}
  HINGE:
    parts:
      LEAF: {shape: block, size: [1, 1, 1]}
"""
    )
    b = solid_from_object(model.object("B1"), model.body2world["B1"])
    assert b.kind == "block" and b.size == (4.0, 6.0, 8.0) and np.allclose(b.body2world[:3, 3], [1, 2, 3])
    s = solid_from_object(model.object("S1"), model.body2world["S1"])
    assert s.kind == "cylinder" and s.radius == 2.0 and s.length == 10.0
    with pytest.raises(SolidError, match="HINGE is an assembly"):
        solid_from_object(model.object("HINGE"), np.eye(4))
    assert sorted(solids_from_model(model)) == ["B1", "LEAF", "S1"]
    moved = solids_from_model(model, {**model.body2world, "B1": np.eye(4)})
    assert np.array_equal(moved["B1"].body2world, np.eye(4))


def test_bounding_radius_without_the_solid():
    """An object's bounding radius, its solid's (a corner, a cap's rim), without making the solid and its holes."""
    model = parse_assembly(
        """
assembly: t
objects:
  B1: {shape: block, size: [4, 6, 8], pose: {xyz: [1, 2, 3]}}
  S1: {shape: cylinder, radius: 2, length: 10, features: {H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 1, depth: 3}}}
  HINGE:
    parts:
      LEAF: {shape: block, size: [1, 1, 1]}
"""
    )
    assert bounding_radius(model.object("B1")) == pytest.approx(np.sqrt(2**2 + 3**2 + 4**2))
    assert bounding_radius(model.object("S1")) == pytest.approx(np.hypot(2, 5))
    for name in ("B1", "S1", "LEAF"):
        assert bounding_radius(model.object(name)) == solid_from_object(model.object(name), np.eye(4)).bounding_radius
    with pytest.raises(SolidError, match="HINGE is an assembly"):
        bounding_radius(model.object("HINGE"))


def vertices(s: Solid) -> np.ndarray:
    h = s.half_extents
    corners = np.array(list(itertools.product(*[(-x, x) for x in h])))
    return corners @ s.body2world[:3, :3].T + s.body2world[:3, 3]


def contains(s: Solid, points: np.ndarray) -> np.ndarray:
    local = (points - s.body2world[:3, 3]) @ s.body2world[:3, :3]
    if s.kind == "block":
        return np.all(np.abs(local) <= s.half_extents, axis=1)
    return (np.abs(local[:, 2]) <= s.length / 2) & (np.hypot(local[:, 0], local[:, 1]) <= s.radius)


def random_directions(rng, n=2000):
    d = rng.normal(size=(n, 3))
    return d / np.linalg.norm(d, axis=1)[:, None]


def box_overlap_along(a: Solid, b: Solid, dirs: np.ndarray) -> np.ndarray:
    pa, pb = vertices(a) @ dirs.T, vertices(b) @ dirs.T
    return np.minimum(pa.max(0) - pb.min(0), pb.max(0) - pa.min(0))


blocks = st.builds(
    lambda xyz, rpy, size: block(xyz, rpy, size),
    st.lists(st.floats(-8, 8), min_size=3, max_size=3),
    st.lists(st.floats(-np.pi, np.pi), min_size=3, max_size=3),
    st.lists(st.floats(1, 10), min_size=3, max_size=3),
)
cylinders = st.builds(
    lambda xyz, rpy, r, length: cyl(xyz, rpy, r, length),
    st.lists(st.floats(-8, 8), min_size=3, max_size=3),
    st.lists(st.floats(-np.pi, np.pi), min_size=3, max_size=3),
    st.floats(0.5, 5),
    st.floats(1, 10),
)


@settings(max_examples=40)
@given(blocks, blocks)
def test_box_box_depth_is_least_overlap(a, b):
    """Block-block: no direction overlaps less than the depth found (the 15 axes miss none)."""
    depth = penetration(a, b)
    assume(depth > 0.0)
    dirs = random_directions(np.random.default_rng(0))
    assert box_overlap_along(a, b, dirs).min() >= depth - 1e-9


@settings(max_examples=40)
@given(st.one_of(blocks, cylinders), st.one_of(blocks, cylinders))
def test_apart_is_always_right(a, b):
    """Whatever the shapes, a point inside both means the test reports interpenetration."""
    depth = penetration(a, b)
    rng = np.random.default_rng(1)
    lo = np.minimum(a.body2world[:3, 3], b.body2world[:3, 3]) - 10
    hi = np.maximum(a.body2world[:3, 3], b.body2world[:3, 3]) + 10
    pts = rng.uniform(lo, hi, size=(10000, 3))
    if np.any(contains(a, pts) & contains(b, pts)):
        assert depth > 0.0


def scene(n: int, seed: int) -> dict[str, Solid]:
    rng = np.random.default_rng(seed)
    out = {}
    for i in range(n):
        xyz = rng.uniform(-30, 30, size=3)
        rpy = rng.uniform(-np.pi, np.pi, size=3)
        if rng.random() < 0.5:
            out[f"B{i}"] = block(xyz, rpy, rng.uniform(1, 8, size=3))
        else:
            out[f"C{i}"] = cyl(xyz, rpy, rng.uniform(0.5, 4), rng.uniform(1, 10))
    return out


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_colliding_pairs_matches_all_pairs(seed):
    """The broad phase loses no pair: the result equals testing every pair."""
    solids = scene(80, seed)
    names = sorted(solids)
    every = list(itertools.combinations(names, 2))
    depths = penetrations([solids[p] for p, _ in every], [solids[q] for _, q in every])
    expected = [(p, q, d) for (p, q), d in zip(every, depths, strict=True) if d > DEFAULT.linear]
    found = colliding_pairs(solids, set())
    assert [(p, q) for p, q, _ in found] == [(p, q) for p, q, _ in expected]
    assert np.allclose([d for *_, d in found], [d for *_, d in expected])
    assert expected, "the scene should have some collisions"


def test_in_contact_pairs_skipped():
    """Pairs related by a fit (the hole is not in the solid) are not reported."""
    solids = {"B3": block([0, 0, 0]), "PEG": cyl([0, 0, 3], r=1, length=6), "LID": block([0, 0, 11])}
    assert [(p, q) for p, q, _ in colliding_pairs(solids, set())] == [("B3", "PEG")]
    assert colliding_pairs(solids, {frozenset(("B3", "PEG"))}) == []


def test_touching_stack_is_clear():
    """A stack of touching blocks (a grid of against relations) has no collision."""
    solids = {f"B{i}_{j}": block([10 * i, 10 * j, 0]) for i in range(20) for j in range(20)}
    assert colliding_pairs(solids, set()) == []
    solids["X"] = block([55, 55, 0], (0, 0, 0.3))
    hits = colliding_pairs(solids, set())
    assert {q for _, q, _ in hits} == {"X"} and len(hits) == 4


def test_tiny_scenes():
    """Zero or one solid has no pairs."""
    assert colliding_pairs({}, set()) == []
    assert colliding_pairs({"A": block([0, 0, 0])}, set()) == []


def surface_points(s: Solid, n: int = 240) -> np.ndarray:
    """Points spread over a solid's surface (a cylinder's rims included), world frame."""
    if s.kind == "block":
        h = s.half_extents
        g = np.linspace(-1, 1, n // 8)
        u, v = (a.ravel() for a in np.meshgrid(g, g))
        faces = []
        for axis in range(3):
            for sign in (-1, 1):
                p = np.zeros((len(u), 3))
                others = [k for k in range(3) if k != axis]
                p[:, axis] = sign
                p[:, others[0]], p[:, others[1]] = u, v
                faces.append(p * h)
        local = np.vstack(faces)
    else:
        r, hz = s.radius, s.length / 2
        th = np.linspace(0, 2 * np.pi, n, endpoint=False)
        zs = np.linspace(-hz, hz, n // 4)
        T, Zs = np.meshgrid(th, zs)
        side = np.column_stack((r * np.cos(T.ravel()), r * np.sin(T.ravel()), Zs.ravel()))
        Rr, Tc = np.meshgrid(np.linspace(0, r, n // 8), th)
        disc = np.column_stack((Rr.ravel() * np.cos(Tc.ravel()), Rr.ravel() * np.sin(Tc.ravel())))
        caps = [np.column_stack((disc, np.full(len(disc), z))) for z in (-hz, hz)]
        local = np.vstack([side, *caps])
    return local @ s.body2world[:3, :3].T + s.body2world[:3, 3]


def distance_to(s: Solid, points: np.ndarray) -> float:
    """The least distance from points to a solid (0 inside), exact per point."""
    local = (points - s.body2world[:3, 3]) @ s.body2world[:3, :3]
    if s.kind == "block":
        excess = np.maximum(np.abs(local) - s.half_extents, 0.0)
        return float(np.linalg.norm(excess, axis=1).min())
    radial = np.maximum(np.hypot(local[:, 0], local[:, 1]) - s.radius, 0.0)
    axial = np.maximum(np.abs(local[:, 2]) - s.length / 2, 0.0)
    return float(np.hypot(radial, axial).min())


@settings(max_examples=30)
@given(cylinders, st.one_of(blocks, cylinders))
def test_no_false_interpenetration_with_cylinders(a, b):
    """With a cylinder, solids clearly apart are never reported interpenetrating (GJK settles rims)."""
    gap = min(distance_to(b, surface_points(a)), distance_to(a, surface_points(b)))
    if gap > 0.1:  # well beyond the sampling's error
        assert penetration(a, b) <= DEFAULT.linear
        assert penetration(b, a) <= DEFAULT.linear


@pytest.mark.parametrize("seed", range(3))
def test_rim_contacts_touch_then_overlap(seed):
    """Brought together along a random direction, a tilted block meets a cylinder's rim: touching
    is not interpenetration, a little further is."""
    rng = np.random.default_rng(seed)
    c = cyl([0, 0, 0])
    d = rng.normal(size=3)
    d /= np.linalg.norm(d)
    rpy, size = rng.uniform(-3, 3, 3), rng.uniform(2, 8, 3)
    lo, hi = 0.0, 40.0
    for _ in range(40):
        mid = (lo + hi) / 2
        if penetration(block(d * mid, rpy, size), c) > DEFAULT.linear:
            lo = mid
        else:
            hi = mid
    touching = block(d * hi, rpy, size)
    assert distance_to(c, surface_points(touching, 360)) < 0.05
    assert penetration(touching, c) <= DEFAULT.linear
    assert penetration(block(d * (hi - 0.01), rpy, size), c) > DEFAULT.linear


def test_an_objects_holes_are_made_once():
    """The holes of an object are read from its features once, not at every sampled pose."""
    from kr.geometry.collision import solid_from_object
    from kr.model.loader import parse_assembly

    model = parse_assembly(
        "assembly: a\nobjects:\n  P:\n    shape: block\n    size: [10, 10, 10]\n"
        "    features: {H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 2, depth: 10, through: true}}\n",
        "a.yaml")
    obj = model.objects["P"]
    first, second = solid_from_object(obj, np.eye(4)), solid_from_object(obj, np.eye(4))
    assert len(first.holes) == 1
    assert first.holes is second.holes


def ball(xyz, r=5.0):
    return Solid("sphere", transform_from_xyz_rpy(xyz), radius=r)


@pytest.mark.parametrize(("a", "b", "expected"), [
    (ball((0, 0, 10)), block((0, 0, 0)), 0.0),
    (ball((0, 0, 9)), block((0, 0, 0)), 1.0),
    (ball((0, 0, 0)), block((0, 0, 0)), 10.0),
    (ball((9, 9, 0)), block((0, 0, 0)), 5.0 - 4.0 * S2),
    (ball((8, 9, 1)), block((0, 0, 0), (0.3, 0.2, 0.1)), None),
    (ball((10, 0, 0)), cyl((0, 0, 0)), 0.0),
    (ball((9.5, 0, 0)), cyl((0, 0, 0)), 0.5),
    (ball((8, 0, 8)), cyl((0, 0, 0)), 5.0 - np.hypot(3, 3)),
    (ball((0, 0, 0)), cyl((0, 0, 0)), 10.0),
    (ball((0, 0, 0)), ball((0, 9, 0)), 1.0),
    (ball((0, 0, 0)), ball((0, 0, 0), 2.0), 7.0),
    (ball((0, 0, 0)), ball((20, 0, 0)), -10.0),
], ids=["on-a-face", "into-a-face", "centred", "at-an-edge", "turned-block", "on-a-side", "into-a-side",
        "at-a-rim", "inside-a-cylinder", "two-balls", "concentric", "apart"])
def test_a_sphere_is_exact_against_every_shape(a, b, expected):
    """A sphere's depth against a block, a cylinder or a sphere is exact (the least translation apart,
    or minus the gap for two spheres), either way round; a turned block against a dense reference."""
    if expected is None:
        local = np.linalg.inv(b.body2world) @ np.r_[a.body2world[:3, 3], 1.0]
        nearest = np.clip(local[:3], -5.0, 5.0)
        expected = 5.0 - float(np.linalg.norm(local[:3] - nearest))
    got = penetration(a, b)
    if expected > DEFAULT.linear or expected < -DEFAULT.linear and b.kind == "sphere":
        assert got == pytest.approx(expected, abs=1e-9)
    else:
        assert got <= DEFAULT.linear
    assert penetration(b, a) == pytest.approx(got, abs=1e-12)


@settings(max_examples=80, deadline=None)
@given(st.tuples(*[st.floats(-12, 12)] * 3), st.tuples(*[st.floats(-np.pi, np.pi)] * 3), st.floats(0.5, 8))
def test_a_sphere_against_a_block_is_its_radius_less_the_distance(centre, rpy, r):
    """Law: outside a turned block the depth is the radius less the distance to the block; inside, the
    radius plus the distance to the nearest face."""
    box = block((0, 0, 0), rpy)
    local = box.body2world[:3, :3].T @ np.asarray(centre)
    outside = np.abs(local) > 5.0
    if outside.any():
        expected = r - float(np.linalg.norm(local - np.clip(local, -5.0, 5.0)))
    else:
        expected = r + float(np.min(5.0 - np.abs(local)))
    got = penetration(ball(centre, r), box)
    if expected > 0.0:
        assert got == pytest.approx(expected, abs=1e-9)
    else:
        assert got <= DEFAULT.linear


def test_a_ball_seated_in_a_round_holes_mouth_does_not_collide() -> None:
    """A ball of radius 5 on the rim of a through hole of radius 3 in a plate dips into the plain plate,
    but not into the plate with its hole cut out; pushed off the hole's axis it does."""
    model = parse_assembly(
        "assembly: seat\nobjects:\n"
        "  PLATE: {shape: block, size: [40, 40, 10], features: {H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1],"
        " radius: 3, through: true}}}\n"
        "  BALL: {shape: sphere, radius: 5, pose: {xyz: [0, 0, 9]}}\n", "seat.yaml")
    solids = solids_from_model(model)
    assert penetration(solids["BALL"], solids["PLATE"]) <= DEFAULT.linear
    assert penetration(solids["PLATE"], solids["BALL"]) <= DEFAULT.linear
    off = Solid("sphere", transform_from_xyz_rpy([2, 0, 9]), radius=5.0)
    assert penetration(off, solids["PLATE"]) > 0.5


def test_a_sphere_object_makes_its_solid() -> None:
    """solid_from_object and bounding_radius know the sphere: its radius is its reach every way."""
    model = parse_assembly("assembly: b\nobjects:\n  B: {shape: sphere, radius: 4, pose: {xyz: [1, 2, 3]}}\n", "b.yaml")
    solid = solid_from_object(model.objects["B"], model.body2world["B"])
    assert solid.kind == "sphere" and solid.ball_radius == 4.0 and solid.disc_radius == 0.0
    assert solid.bounding_radius == bounding_radius(model.objects["B"]) == 4.0
    assert np.array_equal(solid.half_extents, np.zeros(3))
