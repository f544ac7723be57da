# The hooks of examples/plan/hooks.yaml with only their feet related (a case of our own, from
# the review of kr plan): each lip lies on the other hook's body, touching, but no relation
# says so. Neither hook can lift while the other stays; the box's walls stop every slide.
# They touch, so they are tried together: X + Y lifts out whole, then Y slides out along +y.
# Answer: kr plan -> 2 steps, X + Y a subassembly built apart.
assembly: hooks-unrelated
objects:
  BOX:
    stationary: true
    parts:
      FLOOR: {shape: block, size: [40, 30, 5], pose: {xyz: [10, 5, -2.5]}}
      WALL_L: {shape: block, size: [2.5, 16, 15], pose: {xyz: [-1.75, 5, 7.5]}}
      WALL_R: {shape: block, size: [2.5, 16, 15], pose: {xyz: [21.75, 5, 7.5]}}
      WALL_F: {shape: block, size: [21, 2.5, 15], pose: {xyz: [10, -1.75, 7.5]}}
      WALL_B: {shape: block, size: [21, 2.5, 15], pose: {xyz: [10, 11.75, 7.5]}}
  X:
    parts:
      XA: {shape: block, size: [10, 10, 10], pose: {xyz: [5, 5, 5]}}
      XB: {shape: block, size: [5, 10, 2], pose: {xyz: [12.5, 5, 11]}}
  Y:
    parts:
      YA: {shape: block, size: [10, 10, 10], pose: {xyz: [15, 5, 5]}}
      YB: {shape: block, size: [5, 10, 2], pose: {xyz: [7.5, 5, 11]}}
relations:
  - against: [XA.bottom, FLOOR.top]
  - against: [YA.bottom, FLOOR.top]
