# A hinged box on a table (a case of our own for kr plan and joints): a frame standing on a
# stationary table, its door on a revolute joint, opened 30 degrees. No task makes a joint,
# so the frame and its door are one unit: they leave, and come back, together.
# Answer: kr plan -> 1 step: FRAME + DOOR comes -z (move FRAME with DOOR), makes
#   FRAME.bottom against TABLE.top; the joint is kept in the exploded file, at 30.
assembly: hinged-on-a-table
objects:
  TABLE: {shape: block, size: [300, 300, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  FRAME: {shape: block, size: [10, 10, 100], pose: {xyz: [0, 0, 50]}}
  DOOR:
    shape: block
    size: [40, 4, 100]
    pose: {xyz: [27.320508, 10, 50], rpy: [0, 0, 30]}
relations:
  - against: [FRAME.bottom, TABLE.top]
  - joint: {kind: revolute, bodies: [FRAME, DOOR], origin: [5, 0, 0], axis: [0, 0, 1], limits: [0, 110], value: 30}
