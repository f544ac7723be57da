# A roller (a mechanism of our own): a cylinder of radius 10 and length 60 lying on its side
# on a stationary table, its axis along x, 10 above the table's top (z = 0), over y = 0. The
# side touches the top along a line, the x axis: a curved convex surface against a plane
# (paper Fig. 1), which keeps the roller's roll about its own axis.
# Answer: it slides on the table (x and y), turns about the vertical, and rolls about its
# contact line, the line through (0, 0, 0) along x (rolling about its own axis, 10 above, is
# that roll with a slide):
#   kr dof roller.yaml ROLLER   ->  TPRL, cv (0, 0, 1), point (0, 0, 0), roll (1, 0, 0)
#   kr dof roller.yaml TABLE    ->  STATIONARY
# Its twists (kr dof --json): the turns about x and z through the origin, the slides along x
# and y: 4 freedoms; it may not lift (z), nor tilt about y.
#   kr run roller.yaml          ->  both tasks done: it rolls one turn along y (turned -360
#                                   deg about its own axis, then slid 2 pi r = 62.831853 along
#                                   y, where a roll without slipping puts it), then slides 40
#                                   along its axis; saved, it lies at (40, 62.831853, 10)
#   kr dof saved.yaml ROLLER    ->  TPRL, cv (0, 0, 1), point (0, 62.831853, 0), roll (1, 0, 0)
# Counts: objects=2 relations=1 tasks=2
assembly: roller
objects:
  TABLE: {shape: block, size: [400, 200, 20], pose: {xyz: [0, 0, -10]}, stationary: true}
  ROLLER: {shape: cylinder, radius: 10, length: 60, pose: {xyz: [0, 0, 10], rpy: [0, 90, 0]}}
relations:
  - against: [ROLLER.side, TABLE.top]
tasks:
  - move: {object: ROLLER, by: {rotate: {axis: [1, 0, 0], angle: -360, about: [0, 0, 10]}, xyz: [0, 62.831853, 0]}}
  - move: {object: ROLLER, by: {xyz: [40, 0, 0]}}
