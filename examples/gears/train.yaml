# A gear train and a belt on a stationary plate (a mechanism of our own). Three wheels turn
# on revolute joints about z: G1 (radius 20) at the origin, G2 (radius 10) at (30, 0, 0)
# meshing with it, and the pulley P3 (radius 40) at (-100, 0, 0), belted to G1. The gear
# turns G2 twice as far as G1, the other way; the belt turns P3 half as far, the same way
# (pitch radii 20 : 10 and 20 : 40).
# The mesh: G1's and G2's axes are 30 apart; for G2 to turn -2 times G1, the pitch point is
# where both rims move alike, 2/3 of the way, (20, 0, 0); across the line of centres, y, no
# relative motion: TPRP y at (20, 0, 0) on both. The belt's virtual pitch point, where a
# turn of G1 and half that turn of P3 move alike, is (100, 0, 0) (P3's rim speed 40 x 1/2 =
# G1's 20 x 1): TPRP y at (100, 0, 0).
# Answer: each wheel alone is FIX (its joint's turn moves a pitch point across the line of
# centres), and together they turn in proportion:
#   kr dof train.yaml G1          ->  FIX (revolute joint RL z & the mesh, or the belt)
#   kr dof train.yaml G2          ->  FIX
#   kr dof train.yaml G1 G2       ->  FIX, and no motion with each other either: P3 holds G1 by the belt
#   kr dof train.yaml G1 G2 P3    ->  FIX as one body; with each other 1 motion:
#                                     G1 turns 1 about z through (0, 0, 0), G2 -2 about z through
#                                     (30, 0, 0), P3 0.5 about z through (-100, 0, 0)
#   kr run train.yaml             ->  [0] done: G1 90 deg about z; G2 180 deg about -z; P3 45 deg about z
#                                     [1] done: P3 -90 deg about z; G1 -180, G2 +360 (every turn swept)
#                                     [2] refused: G2 cannot slide up (its joint, and no set of
#                                     neighbours can); nothing moves
# Saved: G1's joint at -90 deg, G2's at 180 (-180 + 360 = 180, written within one turn), P3's at -45.
# Counts: objects=4 relations=5 tasks=3
assembly: gear-train
objects:
  PLATE: {shape: block, size: [200, 100, 10], pose: {xyz: [-50, 0, 0]}, stationary: true}
  G1: {shape: cylinder, radius: 20, length: 10, pose: {xyz: [0, 0, 10]}}
  G2: {shape: cylinder, radius: 10, length: 10, pose: {xyz: [30, 0, 10]}}
  P3: {shape: cylinder, radius: 40, length: 10, pose: {xyz: [-100, 0, 10]}}
relations:
  - joint: {kind: revolute, bodies: [PLATE, G1], origin: [50, 0, 5], axis: [0, 0, 1]}
  - joint: {kind: revolute, bodies: [PLATE, G2], origin: [80, 0, 5], axis: [0, 0, 1]}
  - joint: {kind: revolute, bodies: [PLATE, P3], origin: [-50, 0, 5], axis: [0, 0, 1]}
  - gear: {a: G1, b: G2, ratio: 2}
  - belt: {a: G1, b: P3, ratio: 0.5}
tasks:
  - move: {object: G1, by: {rotate: {axis: [0, 0, 1], angle: 90, about: [0, 0, 0]}}}
  - move: {object: P3, by: {rotate: {axis: [0, 0, 1], angle: -90, about: [-100, 0, 0]}}}
  - move: {object: G2, by: {xyz: [0, 0, 5]}}
