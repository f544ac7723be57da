# Coaxial fits whose axes are parallel but offset on one rigid body: the base's pins are
# 22 apart (x = -11 and 11), the plate's holes 20 (x = -10 and 10).
# Answer: kr solve offset-pins.yaml -> exit 1, the two fits cannot hold together; at the
# best pose (the plate centred over the base) each hole's axis is 1 from its pin's.
assembly: offset-pins
objects:
  BASE:
    shape: block
    size: [100, 40, 10]
    pose: {xyz: [0, 0, -5]}
    stationary: true
    features:
      P1: {kind: shaft, at: [-11, 0, 13], axis: [0, 0, 1], radius: 2, length: 8}
      P2: {kind: shaft, at: [11, 0, 13], axis: [0, 0, 1], radius: 2, length: 8}
  PLATE:
    shape: block
    size: [40, 20, 5]
    pose: solve
    features:
      H1: {kind: hole, at: [-10, 0, -2.5], axis: [0, 0, -1], radius: 2, depth: 5, through: true}
      H2: {kind: hole, at: [10, 0, -2.5], axis: [0, 0, -1], radius: 2, depth: 5, through: true}
relations:
  - fit: [BASE.P1, PLATE.H1]
  - fit: [BASE.P2, PLATE.H2]
