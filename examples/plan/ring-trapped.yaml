# A ring trapped on a shaft between two shoulders (a case of our own for kr plan): the
# stationary SHAFT is one rigid part (a spindle of radius 5 with two collars of radius
# 12); the ring (bore 5) sits on the spindle between them, 2 from each.
# Answer: kr plan ring-trapped.yaml -> exit 1: RING interlocked, its fit admits only
#   +z and -z, blocked +z by SHAFT (COLLAR2) and -z by SHAFT (COLLAR1).
assembly: ring-trapped
objects:
  SHAFT:
    stationary: true
    parts:
      SPINDLE: {shape: cylinder, radius: 5, length: 60, pose: {xyz: [0, 0, 30]}}
      COLLAR1: {shape: cylinder, radius: 12, length: 5, pose: {xyz: [0, 0, 17.5]}}
      COLLAR2: {shape: cylinder, radius: 12, length: 5, pose: {xyz: [0, 0, 42.5]}}
  RING:
    shape: cylinder
    radius: 10
    length: 16
    pose: {xyz: [0, 0, 30]}
    features:
      H: {kind: hole, at: [0, 0, 8], axis: [0, 0, 1], radius: 5, depth: 16, through: true}
relations:
  - fit: [SPINDLE.shaft, RING.H]
