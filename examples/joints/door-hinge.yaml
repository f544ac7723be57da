# A door on its frame (a mechanism of our own): a revolute joint, the hinge, with limits. The
# frame is a stationary post 10 x 10 x 200 at the origin; the door, 80 x 4 x 200, stands beside
# it from x = 6 to 86. The hinge's axis is z through (5, 0, 0), the frame's right edge; the door
# opens 0 to 110 degrees (counter-clockwise seen from above) and is shut (value 0).
# Answer: the door turns about the hinge's axis only; the frame never moves:
#   kr dof door-hinge.yaml DOOR    ->  RL, cv (0, 0, 1), point (5, 0, 0)
#   kr dof door-hinge.yaml FRAME   ->  STATIONARY
#   kr range door-hinge.yaml DOOR  ->  about +z: 110 deg to the joint's upper limit;
#                                      about -z: 0 deg, at its lower limit (it is shut)
#   kr run door-hinge.yaml         ->  [0] done: opened 90 deg about z through (5, 0, 0) (value 90);
#                                      [1] done: 20 more, to 110, the limit itself;
#                                      [2] refused: 10 more would take the joint to 120 deg,
#                                      past its upper limit 110 deg; nothing moves
# The door open at 110: its centre (46, 0, 0) turned 110 deg about (5, 0, 0) is
# (5 + 41 cos 110, 41 sin 110, 0) = (-9.022807, 38.527346, 0); the hinge's axis is where it was:
#   kr dof saved.yaml DOOR         ->  RL, cv (0, 0, 1), point (5, 0, 0)
#   kr range saved.yaml DOOR       ->  about +z: 0 deg (the upper limit); about -z: 110 deg
# Counts: objects=2 relations=1 tasks=3
assembly: door-hinge
objects:
  FRAME: {shape: block, size: [10, 10, 200], stationary: true}
  DOOR: {shape: block, size: [80, 4, 200], pose: {xyz: [46, 0, 0]}}
relations:
  - joint: {kind: revolute, bodies: [FRAME, DOOR], origin: [5, 0, 0], axis: [0, 0, 1], limits: [0, 110]}
tasks:
  - move: {object: DOOR, by: {rotate: {axis: [0, 0, 1], angle: 90, about: [5, 0, 0]}}}
  - move: {object: DOOR, by: {rotate: {axis: [0, 0, 1], angle: 20, about: [5, 0, 0]}}}
  - move: {object: DOOR, by: {rotate: {axis: [0, 0, 1], angle: 10, about: [5, 0, 0]}}}
