# A three-link arm (a mechanism of our own): a chain of revolute joints, all turning about z,
# on a stationary base 40 x 40 x 20 at the origin. L1 (100 long) turns on the base's top at
# (0, 0, 10), -90 to 90 deg; L2 (80) at L1's end, x = 100, -120 to 120; L3 (60) at L2's end,
# x = 180, -150 to 150. The links lie along x at z = 15, each from where its joint is.
# Answer: the last link turns about its own joint; a link between two joints, its neighbours
# held, cannot move alone (it moves with the links beyond it); the links beyond a joint turn
# about it together:
#   kr dof arm.yaml L3             ->  RL, cv (0, 0, 1), point (180, 0, 0)
#   kr dof arm.yaml L2             ->  FIX
#   kr dof arm.yaml L1             ->  FIX
#   kr dof arm.yaml L2 L3          ->  RL, cv (0, 0, 1), point (100, 0, 0)
#   kr dof arm.yaml L1 L2 L3       ->  RL, cv (0, 0, 1), point (0, 0, 0)
#   kr range arm.yaml L3           ->  about +z and -z: 150 deg each, to the limits of L2-L3
#   kr range arm.yaml L1 L2 L3     ->  about +z and -z: 90 deg each, to the limits of BASE-L1
#   kr run arm.yaml                ->  [0] done: L3 turned 90 about z through (180, 0, 0);
#                                      [1] done: L2 (with L3, the cooperative search) 45 about
#                                      (100, 0, 0); [2] done: L3 60 about the origin, which needs
#                                      L1, L2 and L3 together; [3] refused: 40 more about the
#                                      origin would take joint BASE-L1 to 100 deg, past its upper
#                                      limit 90 deg
# Saved: the values are 60, 45 and 90. L2-L3's joint, (180, 0) turned 45 about (100, 0), is
# (100 + 80 cos 45, 80 sin 45) = (156.568542, 56.568542), then 60 about the origin:
# (156.568542 cos 60 - 56.568542 sin 60, 156.568542 sin 60 + 56.568542 cos 60)
# = (29.294476, 163.876606); L1-L2's, (100, 0) turned 60: (50, 86.602540):
#   kr dof saved.yaml L3           ->  RL, cv (0, 0, 1), point (29.294476, 163.876606, 0)
#   kr dof saved.yaml L2 L3        ->  RL, cv (0, 0, 1), point (50, 86.602540, 0)
#   kr range saved.yaml L1 L2 L3   ->  about +z: 30 deg; about -z: 150 deg (BASE-L1 at 60)
# Counts: objects=4 relations=3 tasks=4
assembly: arm
objects:
  BASE: {shape: block, size: [40, 40, 20], stationary: true}
  L1: {shape: block, size: [100, 10, 10], pose: {xyz: [50, 0, 15]}}
  L2: {shape: block, size: [80, 10, 10], pose: {xyz: [140, 0, 15]}}
  L3: {shape: block, size: [60, 10, 10], pose: {xyz: [210, 0, 15]}}
relations:
  - joint: {kind: revolute, bodies: [BASE, L1], origin: [0, 0, 10], axis: [0, 0, 1], limits: [-90, 90]}
  - joint: {kind: revolute, bodies: [L1, L2], origin: [50, 0, 0], axis: [0, 0, 1], limits: [-120, 120]}
  - joint: {kind: revolute, bodies: [L2, L3], origin: [40, 0, 0], axis: [0, 0, 1], limits: [-150, 150]}
tasks:
  - move: {object: L3, by: {rotate: {axis: [0, 0, 1], angle: 90, about: [180, 0, 0]}}}
  - move: {object: L2, by: {rotate: {axis: [0, 0, 1], angle: 45, about: [100, 0, 0]}}}
  - move: {object: L3, by: {rotate: {axis: [0, 0, 1], angle: 60, about: [0, 0, 0]}}}
  - move: {object: L3, by: {rotate: {axis: [0, 0, 1], angle: 40, about: [0, 0, 0]}}}
