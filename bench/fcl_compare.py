"""Benchmark: our exact convex-pair tests against python-fcl (FCL) on the same pairs.

Run by hand, with python-fcl installed beside kr (it is not a dependency):
``pip install python-fcl && python -m bench.fcl_compare [--pairs N] [--repeat N]``.

The baseline, measured in the same run, is :func:`kr.geometry.collision.penetrations`
(numpy, batched over the pairs, as the drivers' sweeps call it) on random blocks and
cylinders placed and turned at random so that about half overlap. Timed against it:
our one-pair :func:`~kr.geometry.collision.penetration`, FCL's boolean ``collide`` and
its signed ``distance`` (primitives, not meshes: a cylinder is exact). The verdicts are
compared pair by pair, and FCL's depth is checked at the scale of our tolerance (a face
touching, overlapping by 1e-7 and 1e-5, apart by 1e-7), where a sweep's verdicts are made.
It is the measurement behind the choice recorded in docs/benchmarks.md.
"""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from bench.timing import best_of
from kr.geometry.collision import Solid, penetration, penetrations
from kr.geometry.transforms import transform_from_xyz_rpy


def _random_solid(rng: np.random.Generator) -> Solid:
    body2world = transform_from_xyz_rpy(rng.uniform(-8, 8, 3), rng.uniform(-np.pi, np.pi, 3))
    if rng.random() < 0.5:
        sx, sy, sz = (float(x) for x in rng.uniform(1, 8, 3))
        return Solid("block", body2world, size=(sx, sy, sz))
    return Solid("cylinder", body2world, radius=float(rng.uniform(0.5, 4)), length=float(rng.uniform(1, 8)))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=3000)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    try:
        import fcl  # type: ignore[import-not-found,import-untyped,unused-ignore]  # optional, this bench only
    except ImportError:
        raise SystemExit("fcl_compare needs python-fcl: pip install python-fcl") from None

    def to_fcl(s: Solid) -> Any:
        shape = fcl.Box(*(s.size or ())) if s.kind == "block" else fcl.Cylinder(s.radius, s.length)
        return fcl.CollisionObject(shape, fcl.Transform(s.body2world[:3, :3], s.body2world[:3, 3]))

    rng = np.random.default_rng(0)
    first = [_random_solid(rng) for _ in range(args.pairs)]
    second = [_random_solid(rng) for _ in range(args.pairs)]
    objects = [(to_fcl(a), to_fcl(b)) for a, b in zip(first, second, strict=True)]
    request, distance_request = fcl.CollisionRequest(), fcl.DistanceRequest()

    batched = best_of(lambda: penetrations(first, second), args.repeat)
    one_by_one = best_of(lambda: [penetration(a, b) for a, b in zip(first, second, strict=True)], args.repeat)
    collide = best_of(lambda: [fcl.collide(a, b, request, fcl.CollisionResult()) for a, b in objects], args.repeat)
    distance = best_of(lambda: [fcl.distance(a, b, distance_request, fcl.DistanceResult()) for a, b in objects],
                     args.repeat)
    ours = np.asarray(penetrations(first, second)) > 1e-6
    theirs = np.array([fcl.collide(a, b, request, fcl.CollisionResult()) > 0 for a, b in objects])

    n = args.pairs
    print(f"{n} random block/cylinder pairs, {int(ours.sum())} overlapping; best of {args.repeat}")
    print(f"{'test':<32}{'us/pair':>10}{'/ baseline':>12}")
    for name, seconds in [("kr penetrations, batched", batched), ("kr penetration, one pair", one_by_one),
                          ("fcl collide", collide), ("fcl distance", distance)]:
        print(f"{name:<32}{seconds / n * 1e6:>10.1f}{seconds / batched:>12.3f}")
    print(f"verdicts that differ: {int((ours != theirs).sum())} of {n}")

    contact = fcl.CollisionRequest(enable_contact=True, num_max_contacts=8)
    side_down = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
    table = fcl.CollisionObject(fcl.Box(10, 10, 10), fcl.Transform(np.eye(3), np.zeros(3)))
    print("a cylinder lying on a block's top, FCL's depth at our tolerance's scale:")
    for gap in (0.0, -1e-7, -1e-5, 1e-7):
        roller = fcl.CollisionObject(fcl.Cylinder(3, 10), fcl.Transform(side_down, np.array([0.0, 0.0, 8.0 + gap])))
        result = fcl.CollisionResult()
        hits = fcl.collide(table, roller, contact, result)
        depth = max((c.penetration_depth for c in result.contacts), default=0.0)
        print(f"  gap {gap:+.0e}: {'overlap' if hits else 'apart'}, depth {depth:.3g}")


if __name__ == "__main__":
    main()
