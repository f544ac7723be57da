# Balls (a mechanism of our own): a sphere of radius 5 resting on a stationary table whose
# top is at z = 0, its centre at (20, 10, 5), and a second one, SEAT, seated in the mouth of
# a round through hole (radius 3) in a stationary plate: its centre on the hole's axis,
# sqrt(5^2 - 3^2) = 4 above the plate's top (z = 10), touching the mouth's rim all round.
# BALL touches the top at one point, (20, 10, 0): a curved convex surface against a plane
# (paper Fig. 1), a point contact.
# Answer: BALL slides on the table (x and y) and turns about any axis through its centre (or
# through any point of the vertical line through it and the contact point); SEAT only turns,
# about any axis through its centre (-40, 0, 14):
#   kr dof ball.yaml BALL       ->  TPRP, cv (0, 0, 1), point (20, 10, 0)
#   kr dof ball.yaml SEAT       ->  RP, point (-40, 0, 14)
#   kr dof ball.yaml TABLE      ->  STATIONARY
# Their twists (kr dof --json) span, for BALL, the turns about any axis through its centre and
# the slides along x and y: 5 freedoms, no lift (z); for SEAT the three turns about its centre.
# Counts: objects=4 relations=2 tasks=0
assembly: ball
objects:
  TABLE: {shape: block, size: [200, 100, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  BALL: {shape: sphere, radius: 5, pose: {xyz: [20, 10, 5]}}
  PLATE:
    shape: block
    size: [40, 40, 10]
    pose: {xyz: [-40, 0, 5]}
    stationary: true
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 3, through: true}
  SEAT: {shape: sphere, radius: 5, pose: {xyz: [-40, 0, 14]}}
relations:
  - against: [BALL.surface, TABLE.top]
  - against: [SEAT.surface, PLATE.H]
