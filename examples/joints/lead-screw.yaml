# A lead screw (a mechanism of our own): a screw joint of pitch 2 with limits in turns. The
# screw is a stationary rod of radius 5 and length 200 along z at the origin; the nut, a block
# 30 x 30 x 10, is on it at z = -50. The joint turns about z through the origin and advances 2
# per turn (right-hand), 0 to 7200 deg: 20 turns, 40 along z.
# Answer: the nut moves only by the screw's helix:
#   kr dof lead-screw.yaml NUT     ->  HEL, cv (0, 0, 1), point (0, 0, 0), pitch 2
#   kr dof lead-screw.yaml SCREW   ->  STATIONARY
#   kr range lead-screw.yaml NUT   ->  the screw one way: 7200 deg (advancing 40) to the joint's
#                                      upper limit; the other way: 0, at its lower limit
#   kr run lead-screw.yaml         ->  [0] done: 10 turns, 3600 deg about z, advancing 20 (value
#                                      3600, the nut at z = -30); [1] done: back 2 turns, -720
#                                      deg and -4 (value 2880, at z = -34); [2] refused: 13 more
#                                      turns would take it to 7560 deg, past its upper limit
#                                      7200 deg
#   kr dof saved.yaml NUT          ->  HEL, cv (0, 0, 1), point (0, 0, 0), pitch 2
#   kr range saved.yaml NUT        ->  4320 deg (advancing 24) one way, 2880 (16) the other
# Counts: objects=2 relations=1 tasks=3
assembly: lead-screw
objects:
  SCREW: {shape: cylinder, radius: 5, length: 200, stationary: true}
  NUT: {shape: block, size: [30, 30, 10], pose: {xyz: [0, 0, -50]}}
relations:
  - joint: {kind: screw, bodies: [SCREW, NUT], axis: [0, 0, 1], pitch: 2, limits: [0, 7200]}
tasks:
  - move: {object: NUT, by: {rotate: {axis: [0, 0, 1], angle: 3600, about: [0, 0, 0]}, xyz: [0, 0, 20]}}
  - move: {object: NUT, by: {rotate: {axis: [0, 0, 1], angle: -720, about: [0, 0, 0]}, xyz: [0, 0, -4]}}
  - move: {object: NUT, by: {rotate: {axis: [0, 0, 1], angle: 4680, about: [0, 0, 0]}, xyz: [0, 0, 26]}}
