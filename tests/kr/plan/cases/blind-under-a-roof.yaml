# A peg in a blind hole under a roof (a case of our own, from testing kr plan): the peg
# (radius 3, z -1..7) stands in a blind hole 6 deep in the stationary WALL (z -5..5); the
# ROOF, part of the same stationary body, is 3 above the peg (z 10..14). Drawn out, the peg
# meets the roof; it cannot be pushed on through the hole's bottom. No sequence exists.
# Answer: kr plan blind-under-a-roof.yaml -> exit 1: PEG interlocked, blocked +z by BASE (ROOF).
assembly: blind-under-a-roof
objects:
  BASE:
    stationary: true
    parts:
      WALL:
        shape: block
        size: [30, 30, 10]
        features:
          H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 3, depth: 6}
      ROOF: {shape: block, size: [30, 30, 4], pose: {xyz: [0, 0, 12]}}
  PEG: {shape: cylinder, radius: 3, length: 8, pose: {xyz: [0, 0, 3]}}
relations:
  - fit: [PEG.shaft, WALL.H]
