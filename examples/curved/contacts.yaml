# The other curved contacts (a mechanism of our own): a stationary log (a cylinder of radius
# 10, 100 long, along x, its axis at y = 0, z = 10) lying on a stationary floor (its top at
# z = 0), and on it and beside it:
# - ROLL, a cylinder of radius 5, 40 long, lying on the log's top, parallel to it (its axis at
#   z = 25): a side against a parallel side, a line contact along z = 20;
# - MARBLE, a sphere of radius 4 at (-30, 14, 10), against the log's side (14 = 10 + 4 from its
#   axis): a sphere against a side, a point contact at (-30, 10, 10), the normal along y;
# - BALL, a sphere of radius 5 on the floor at (80, 0, 5), and PEBBLE, a sphere of radius 3
#   resting on it at (80, 0, 13): a sphere against a sphere, a point contact at (80, 0, 10).
# Answer: each curved contact keeps what its surfaces may do:
#   kr dof contacts.yaml ROLL   ->  TPRL, cv (0, 0, 1), point (0, 0, 0), roll (1, 0, 0): slides
#                                    along x and y, turns about z, rolls about x (any point of
#                                    the plane y = 0 stands for the line: a roll about the contact
#                                    line z = 20 is this roll with a slide along y)
#   kr dof contacts.yaml MARBLE ->  TPRP, cv (0, 1, 0), point (-30, 0, 10): slides along x and
#                                    z, turns about any axis through its centre
#   kr dof contacts.yaml PEBBLE ->  TPRP, cv (0, 0, 1), point (80, 0, 0)
#   kr dof contacts.yaml BALL   ->  TPRP, cv (0, 0, 1), point (80, 0, 0): the floor and the
#                                    pebble forbid the same motion, a force along the vertical
#                                    line through (80, 0)
#   kr range contacts.yaml MARBLE ->  along +x: 80 and -x: 20 to the edges of the log's side (the
#                                    contact point x from -30 to 50 or -50); along z: 0.005291 each
#                                    way (the centre's distance from the axis, sqrt(14^2 + z^2),
#                                    grows past 14 by the tolerance 1e-6: z = sqrt(28e-6)); every
#                                    turn about its centre unbounded
#   kr run contacts.yaml        ->  [0] done: ROLL spins a half turn about its own axis; [1] done:
#                                    it slides 30 along x; [2] done: MARBLE slides 10 along -x;
#                                    [3] done: PEBBLE turns 90 about the vertical through it;
#                                    [4] refused: a lift of ROLL off the log
#   kr dof saved.yaml ROLL       ->  TPRL, cv (0, 0, 1), point (0, 0, 0), roll (1, 0, 0)
#   kr dof saved.yaml MARBLE     ->  TPRP, cv (0, 1, 0), point (-40, 0, 10)
# Counts: objects=6 relations=5 tasks=5
assembly: curved
objects:
  FLOOR: {shape: block, size: [300, 100, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  LOG: {shape: cylinder, radius: 10, length: 100, pose: {xyz: [0, 0, 10], rpy: [0, 90, 0]}, stationary: true}
  ROLL: {shape: cylinder, radius: 5, length: 40, pose: {xyz: [0, 0, 25], rpy: [0, 90, 0]}}
  MARBLE: {shape: sphere, radius: 4, pose: {xyz: [-30, 14, 10]}}
  BALL: {shape: sphere, radius: 5, pose: {xyz: [80, 0, 5]}}
  PEBBLE: {shape: sphere, radius: 3, pose: {xyz: [80, 0, 13]}}
relations:
  - against: [LOG.side, FLOOR.top]
  - against: [ROLL.side, LOG.side]
  - against: [MARBLE.surface, LOG.side]
  - against: [BALL.surface, FLOOR.top]
  - against: [PEBBLE.surface, BALL.surface]
tasks:
  - move: {object: ROLL, by: {rotate: {axis: [1, 0, 0], angle: 180, about: [0, 0, 25]}}}
  - move: {object: ROLL, by: {xyz: [30, 0, 0]}}
  - move: {object: MARBLE, by: {xyz: [-10, 0, 0]}}
  - move: {object: PEBBLE, by: {rotate: {axis: [0, 0, 1], angle: 90, about: [80, 0, 13]}}}
  - move: {object: ROLL, by: {xyz: [0, 0, 5]}}
