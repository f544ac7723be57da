# A plate on two pins and a cap on the plate, written without their poses: `kr solve`
# places them from the relations (docs/solve.md).
# BASE (stationary, 100 x 60 x 10 at the origin: its top at z = 5) carries two pins 60
# apart (radius 4, tips at z = 13). The plate's two through holes are 60 apart on its
# bottom face; the cap only rests on the plate.
# Answer: kr solve pin-plate.yaml ->
#   PLATE at xyz (0, 0, 8)   (its bottom on BASE's top, each hole on its pin)
#   CAP at xyz (0, 0, 16)    (on the plate's top, right above where it started; it can
#                             still slide in the plane normal to z and turn about z)
# and after kr solve pin-plate.yaml -o solved.yaml:
#   kr dof solved.yaml PLATE  ->  FIX   (two parallel pins and a face)
#   kr dof solved.yaml CAP    ->  TPR, cv (0, 0, 1)
assembly: pin-plate
objects:
  BASE:
    shape: block
    size: [100, 60, 10]
    stationary: true
    features:
      P1: {kind: shaft, at: [-30, 0, 13], axis: [0, 0, 1], radius: 4, length: 8}
      P2: {kind: shaft, at: [30, 0, 13], axis: [0, 0, 1], radius: 4, length: 8}
  PLATE:
    shape: block
    size: [80, 40, 6]
    pose: solve
    features:
      H1: {kind: hole, at: [-30, 0, -3], axis: [0, 0, -1], radius: 4, depth: 6, through: true}
      H2: {kind: hole, at: [30, 0, -3], axis: [0, 0, -1], radius: 4, depth: 6, through: true}
  CAP:
    shape: block
    size: [20, 20, 10]
    pose: solve   # somewhere on the plate
relations:
  - against: [PLATE.bottom, BASE.top]
  - fit: [BASE.P1, PLATE.H1]
  - fit: [BASE.P2, PLATE.H2]
  - against: [CAP.bottom, PLATE.top]
