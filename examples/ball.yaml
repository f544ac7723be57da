# A ball (a mechanism of our own): a sphere of radius 5 resting on a stationary table whose
# top is at z = 0, its centre at (20, 10, 5). It touches the top at one point, (20, 10, 0): a
# curved convex surface against a plane (paper Fig. 1), a point contact.
# Answer: it slides on the table (x and y) and turns about any axis through its centre (or
# through any point of the vertical line through it and the contact point):
#   kr dof ball.yaml BALL       ->  TPRP, cv (0, 0, 1), point (20, 10, 0)
#   kr dof ball.yaml TABLE      ->  STATIONARY
# Its twists (kr dof --json): the turns about x, y and z through the centre, the slides along
# x and y: 5 freedoms; it may not lift (z).
# Counts: objects=2 relations=1 tasks=0
assembly: ball
objects:
  TABLE: {shape: block, size: [200, 100, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  BALL: {shape: sphere, radius: 5, pose: {xyz: [20, 10, 5]}}
relations:
  - against: [BALL.surface, TABLE.top]
