# A bolt and nut (a mechanism of our own): the bolt passes through a clearance hole in
# a stationary plate and is threaded (pitch 1.5) into a nut held against the plate's
# underside. The thread relation ties rotation to translation along the axis (HEL).
# Answer (axis x = 0, y = 0, along z):
#   kr dof bolt.yaml BOLT        ->  HEL, cv (0, 0, 1), point (0, 0, 0)   (thread & coaxial fit)
#   kr dof bolt.yaml NUT         ->  FIX   (the screw motion needs translation the contact forbids)
#   kr dof bolt.yaml BOLT NUT    ->  RL, cv (0, 0, 1), point (0, 0, 0)    (they spin together)
# The paper's nine rules have none for HEL: BOLT and NUT stay UNRESOLVED with them.
# Counts: objects=3 relations=3 tasks=0
assembly: bolt
objects:
  PLATE:
    shape: block
    size: [40, 40, 10]
    stationary: true
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 4, depth: 10, through: true}
  NUT:
    shape: block
    size: [14, 14, 6]
    pose: {xyz: [0, 0, -8]}
    features:
      thread: {kind: hole, at: [0, 0, 3], axis: [0, 0, 1], radius: 4, depth: 6, through: true}
  BOLT: {shape: cylinder, radius: 4, length: 40, pose: {xyz: [0, 0, 5]}}
relations:
  - fit: [BOLT.shaft, PLATE.H]
  - thread: {shaft: BOLT.shaft, hole: NUT.thread, pitch: 1.5}
  - against: [NUT.top, PLATE.bottom]
