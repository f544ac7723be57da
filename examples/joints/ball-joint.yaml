# A stick on a ball joint (a mechanism of our own): a spherical joint, which takes no axis and
# no limits. The socket is a stationary block 40 x 40 x 20 at the origin; the stick, a
# cylinder of radius 3 and length 60, stands on it from z = 10 to 70. The joint's centre is
# the socket's top, (0, 0, 10).
# Answer: the stick turns about any axis through the centre, and does not slide:
#   kr dof ball-joint.yaml STICK   ->  RP, point (0, 0, 10)
#   kr dof ball-joint.yaml SOCKET  ->  STATIONARY
#   kr range ball-joint.yaml STICK ->  turns about x, y and z through (0, 0, 10), each a whole
#                                      turn either way (a joint's bodies do not collide)
#   kr run ball-joint.yaml         ->  [0] done: tilted 30 deg about x through (0, 0, 10);
#                                      [1] done: turned 90 about z through it; [2] refused: a
#                                      lift of 5 is no motion the joint allows
# Tilted 30 about x, the stick's centre (0, 0, 40) goes to (0, -30 sin 30, 10 + 30 cos 30)
# = (0, -15, 35.980762); turned 90 about z: (15, 0, 35.980762). The centre of turning stays:
#   kr dof saved.yaml STICK        ->  RP, point (0, 0, 10)
# Counts: objects=2 relations=1 tasks=3
assembly: ball-joint
objects:
  SOCKET: {shape: block, size: [40, 40, 20], stationary: true}
  STICK: {shape: cylinder, radius: 3, length: 60, pose: {xyz: [0, 0, 40]}}
relations:
  - joint: {kind: spherical, bodies: [SOCKET, STICK], origin: [0, 0, 10]}
tasks:
  - move: {object: STICK, by: {rotate: {axis: [1, 0, 0], angle: 30, about: [0, 0, 10]}}}
  - move: {object: STICK, by: {rotate: {axis: [0, 0, 1], angle: 90, about: [0, 0, 10]}}}
  - move: {object: STICK, by: {xyz: [0, 0, 5]}}
