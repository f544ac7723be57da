# A pair of bevel gears at right angles (a mechanism of our own). The pinion (radius 10,
# 10 long) turns on a revolute joint about x through (-30, 0, 0); the wheel (radius 20) on
# one about y through (0, -40, 0); the axes meet at the origin. The wheel turns half as far
# as the pinion, the other way: senses compared with both axes pointing to where they
# meet (+x for the pinion, from x = -30; +y for the wheel, from y = -40).
# The mesh: its pitch point lies on the line O + l (ua + 0.5 ub) = l (1, 0.5, 0), level with
# the pinion at x = -30: (-30, -15, 0), 15 from the pinion's axis and 30 from the wheel's
# (15 : 30 = 0.5); no relative motion there across the plane of the axes, z: TPRP z.
# Answer:
#   kr dof bevel.yaml PINION           ->  FIX (its turn about x moves the pitch point along z)
#   kr dof bevel.yaml PINION WHEEL     ->  FIX as one body; with each other 1 motion: PINION turns
#                                          1 about x through (0, 0, 0), WHEEL -0.5 about y
#   kr run bevel.yaml                  ->  [0] done: PINION 90 deg about x; WHEEL 45 deg about -y
# At the pitch point both move alike: the pinion's (1, 0, 0) x (0, -15, 0) = (0, 0, -15) and the
# wheel's (0, -0.5, 0) x (-30, 0, 0) = (0, 0, -15).
# Counts: objects=3 relations=3 tasks=1
assembly: bevel-pair
objects:
  BASE: {shape: block, size: [20, 20, 20], pose: {xyz: [-60, -60, 0]}, stationary: true}
  PINION: {shape: cylinder, radius: 10, length: 10, pose: {xyz: [-30, 0, 0], rpy: [0, 90, 0]}}
  WHEEL: {shape: cylinder, radius: 20, length: 10, pose: {xyz: [0, -40, 0], rpy: [-90, 0, 0]}}
relations:
  - joint: {kind: revolute, bodies: [BASE, PINION], origin: [30, 60, 0], axis: [1, 0, 0]}
  - joint: {kind: revolute, bodies: [BASE, WHEEL], origin: [60, 20, 0], axis: [0, 1, 0]}
  - gear: {a: PINION, b: WHEEL, ratio: 0.5}
tasks:
  - move: {object: PINION, by: {rotate: {axis: [1, 0, 0], angle: 90, about: [0, 0, 0]}}}
