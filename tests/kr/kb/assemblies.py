"""Small assemblies the knowledge-base tests share."""

from __future__ import annotations

#: A row of blocks on a stationary floor: A-B-C-D in contact, C and D attached, E apart.
CHAIN = """\
assembly: chain
objects:
  FLOOR: {shape: block, size: [100, 20, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  A: {shape: block, size: [10, 10, 10], pose: {xyz: [-20, 0, 5]}}
  B: {shape: block, size: [10, 10, 10], pose: {xyz: [-10, 0, 5]}}
  C: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 5]}}
  D: {shape: block, size: [10, 10, 10], pose: {xyz: [10, 0, 5]}}
  E: {shape: block, size: [10, 10, 10], pose: {xyz: [30, 0, 5]}}
relations:
  - against: [A.right, B.left]
  - against: [B.right, C.left]
  - against: [C.right, D.left]
  - against: [A.bottom, FLOOR.top]
  - against: [E.bottom, FLOOR.top]
  - attached: [C, D]
"""

#: A mechanism M of two stacked parts beside a lone block, on a floor.
MECHANISM = """\
assembly: mech
objects:
  FLOOR: {shape: block, size: [200, 200, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  M:
    pose: {xyz: [0, 0, 5]}
    parts:
      P1: {shape: block, size: [10, 10, 10]}
      P2: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, 10]}}
    relations:
      - against: [P2.bottom, P1.top]
  OTHER: {shape: block, size: [10, 10, 10], pose: {xyz: [5, 10, 5]}}
relations:
  - against: [P1.bottom, FLOOR.top]
  - against: [OTHER.front, P1.back]
"""
