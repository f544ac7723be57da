# Two hooks (a case of our own for kr plan): X and Y, each two blocks fixed together,
# stand side by side in an open box; X's lip XB lies on Y's body and Y's lip YB on X's,
# so neither can lift while the other stays, and the box's walls (0.5 away) stop every
# slide. Together they lift out: a subassembly. Apart, Y slides out along +y.
# Answer (hand-worked, kr plan hooks.yaml):
#   1. Y comes -y onto X, which waits apart: makes XB.bottom against YA.top and
#      YB.bottom against XA.top (the subassembly X + Y is built first, in the air)
#   2. X + Y comes -z into the box (move X with Y), makes XA.bottom and YA.bottom against FLOOR.top
#   kr plan hooks.yaml --exploded apart.yaml; kr run apart.yaml --save built.yaml
#   rebuilds every pose and relation of this file.
assembly: hooks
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
  - against: [XB.bottom, YA.top]
  - against: [YB.bottom, XA.top]
