# examples/plan/hooks.yaml with a stationary lamp hanging beside the box (a case of our
# own for kr plan): clear of every way X + Y and Y leave by, but where Y would wait, 15.5
# along +y of its place, were the subassembly lifted only as far as X + Y's own solids
# need (some 29). The subassembly's sphere, holding Y waiting, is laid out clear of the
# box and the lamp instead. Two stationary units: the tree's base is BOX + LAMP.
assembly: hooks-lamp
objects:
  BOX:
    stationary: true
    parts:
      FLOOR: {shape: block, size: [40, 30, 5], pose: {xyz: [10, 5, -2.5]}}
      WALL_L: {shape: block, size: [2.5, 16, 15], pose: {xyz: [-1.75, 5, 7.5]}}
      WALL_R: {shape: block, size: [2.5, 16, 15], pose: {xyz: [21.75, 5, 7.5]}}
      WALL_F: {shape: block, size: [21, 2.5, 15], pose: {xyz: [10, -1.75, 7.5]}}
      WALL_B: {shape: block, size: [21, 2.5, 15], pose: {xyz: [10, 11.75, 7.5]}}
  LAMP: {shape: block, size: [10, 4, 10], pose: {xyz: [15, 21.5, 33]}, stationary: true}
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
