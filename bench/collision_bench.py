"""Benchmark: collision tests with holes cut out, against the same solids without holes.

Run by hand: ``python -m bench.collision_bench [--pairs N] [--repeat N]``.

Timed, each on the same pairs with and without their holes (the baseline, measured in
the same run: :func:`kr.geometry.collision.penetrations` on plain solids, what the drivers
paid before holes were cut out), and printed as the ratio holed / plain:

- *stack*: a bolt swept through a stack of 10 plates with aligned through holes, 100
  poses (1,000 pairs, every one interpenetrating as plain solids, none with the holes);
- *near holes*: random bodies near a hole of a random plate or disc, along the hole or
  tilted, some fitting it (the mix of the tests' cross-check);
- *far apart*: the same bodies moved clear of the plate (the broad case of a sweep: the
  holes are never looked at);
- *sampling*: the near-hole pairs judged by dense point sampling (a grid of 12 x 12 x 24
  points in each body tested against the holed solid), for scale: what a sampled or
  meshed check of the same pairs costs in numpy at a far coarser accuracy.
"""

from __future__ import annotations

import argparse
import functools

import numpy as np

from bench.timing import best_of
from kr.geometry.collision import Solid, penetrations
from kr.geometry.holes import Hole
from kr.geometry.transforms import transform_from_xyz_rpy


def _frame(R: np.ndarray, t: np.ndarray) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3], out[:3, 3] = R, t
    return out


def _plain(s: Solid) -> Solid:
    return Solid(s.kind, s.body2world, size=s.size, radius=s.radius, length=s.length)


def stack_pairs() -> tuple[list[Solid], list[Solid]]:
    hole = (Hole(transform_from_xyz_rpy([0, 0, 5]), radius=4.5),)
    plates = [Solid("block", transform_from_xyz_rpy([0, 0, 10 * k]), size=(40, 40, 10), holes=hole) for k in range(10)]
    first, second = [], []
    for z in np.linspace(0.0, 100.0, 100):
        bolt = Solid("cylinder", transform_from_xyz_rpy([0.2, 0, z]), radius=4, length=110)
        first += [bolt] * len(plates)
        second += plates
    return first, second


def near_pairs(n: int, rng: np.random.Generator, far: bool = False) -> tuple[list[Solid], list[Solid]]:
    first, second = [], []
    for _ in range(n):
        thick, r = rng.uniform(3.0, 10.0), rng.uniform(1.0, 3.0)
        rect = (2 * r, rng.uniform(1.0, 2 * r)) if rng.random() < 0.3 else None
        depth = None if rng.random() < 0.5 else rng.uniform(1.0, thick - 0.5)
        at = np.array([rng.uniform(-3, 3), rng.uniform(-3, 3), thick / 2])
        hole = Hole(_frame(np.eye(3), at), depth=depth, rect=rect, radius=None if rect else r)
        if rng.random() < 0.5:
            holed = Solid("block", np.eye(4), size=(30.0, 30.0, thick), holes=(hole,))
        else:
            holed = Solid("cylinder", np.eye(4), radius=15.0, length=thick, holes=(hole,))
        tilt = rng.normal(scale=0.05) if rng.random() < 0.8 else rng.uniform(0, np.pi)
        centre = at + np.array([rng.uniform(-r, r), rng.uniform(-r, r), rng.uniform(-thick, thick)])
        if far:
            centre = centre + [60.0, 0.0, 0.0]
        pose = transform_from_xyz_rpy(centre, [tilt, 0.0, rng.uniform(0, 2 * np.pi)])
        if rng.random() < 0.5:
            other = Solid("cylinder", pose, radius=rng.uniform(0.3, 1.1 * r), length=rng.uniform(1.0, 12.0))
        else:
            other = Solid("block", pose, size=tuple(rng.uniform([0.5, 0.5, 1.0], [2.2 * r, 2.2 * r, 12.0])))
        first.append(holed)
        second.append(other)
    return first, second


def sampled(first: list[Solid], second: list[Solid]) -> np.ndarray:
    """Does any grid point of each second body lie in the first's material? (One hole each.)"""
    axes = [np.linspace(-1.0, 1.0, k) for k in (12, 12, 24)]
    template = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    out = np.empty(len(first), dtype=bool)
    for i, (holed, other) in enumerate(zip(first, second, strict=True)):
        half = other.half_extents.copy()
        if other.kind == "cylinder":
            half[:2] = other.round_radius
        local = template * half
        points = local @ other.body2world[:3, :3].T + other.body2world[:3, 3]
        inner = (points - holed.body2world[:3, 3]) @ holed.body2world[:3, :3]
        if holed.kind == "block":
            inside = np.all(np.abs(inner) <= holed.half_extents, axis=1)
        else:
            inside = (np.hypot(inner[:, 0], inner[:, 1]) <= holed.round_radius) & \
                (np.abs(inner[:, 2]) <= holed.half_extents[2])
        (hole,) = holed.holes
        h = (inner - hole.hole2body[:3, 3]) @ hole.hole2body[:3, :3]
        out[i] = bool(np.any(inside & (hole.excess(h) > 0.0)))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=2000, help="random pairs near holes (default 2000)")
    parser.add_argument("--repeat", type=int, default=3, help="runs of each; the best is kept (default 3)")
    args = parser.parse_args()
    rng = np.random.default_rng(9)
    cases = {"stack": stack_pairs(), "near holes": near_pairs(args.pairs, rng),
             "far apart": near_pairs(args.pairs, rng, far=True)}
    print(f"{'case':<12} {'pairs':>6} {'plain us/pair':>14} {'holed us/pair':>14} {'holed/plain':>12}")
    for name, (first, second) in cases.items():
        plain_first, plain_second = [_plain(s) for s in first], [_plain(s) for s in second]
        plain = best_of(functools.partial(penetrations, plain_first, plain_second), args.repeat)
        holed = best_of(functools.partial(penetrations, first, second), args.repeat)
        n = len(first)
        print(f"{name:<12} {n:>6} {1e6 * plain / n:>14.1f} {1e6 * holed / n:>14.1f} {holed / plain:>12.2f}")
    first, second = cases["near holes"]
    plain_first = [_plain(s) for s in first]
    plain = best_of(functools.partial(penetrations, plain_first, second), args.repeat)
    sample = best_of(functools.partial(sampled, first, second), 1)
    n = len(first)
    print(f"{'sampling':<12} {n:>6} {1e6 * plain / n:>14.1f} {1e6 * sample / n:>14.1f} {sample / plain:>12.2f}"
          "   (sampled / plain)")


if __name__ == "__main__":
    main()
