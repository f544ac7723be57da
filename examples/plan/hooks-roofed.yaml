# The two hooks of hooks.yaml in a box with a roof (a case of our own for kr plan): each
# hook holds the other down, the walls stop every slide, and the roof (0.5 above the
# lips) stops the pair lifting out together. No sequence exists.
# Answer: kr plan hooks-roofed.yaml -> exit 1: X and Y interlocked. Each lies under the
#   other's lip and on its body, so their relations admit only slides, and every slide is
#   blocked by the box (its walls) or the other hook; together, the roof stops them.
assembly: hooks-roofed
objects:
  BOX:
    stationary: true
    parts:
      FLOOR: {shape: block, size: [40, 30, 5], pose: {xyz: [10, 5, -2.5]}}
      WALL_L: {shape: block, size: [2.5, 16, 15], pose: {xyz: [-1.75, 5, 7.5]}}
      WALL_R: {shape: block, size: [2.5, 16, 15], pose: {xyz: [21.75, 5, 7.5]}}
      WALL_F: {shape: block, size: [21, 2.5, 15], pose: {xyz: [10, -1.75, 7.5]}}
      WALL_B: {shape: block, size: [21, 2.5, 15], pose: {xyz: [10, 11.75, 7.5]}}
      ROOF: {shape: block, size: [26, 16, 2], pose: {xyz: [10, 5, 13.5]}}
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
