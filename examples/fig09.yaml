# Paper Fig. 9 (rule 4): B1 FITS B2 (S1, H2), B1 FITS B3 (S1, H3).
# The figure shows one pin B1 passing through holes in two plates B2 and B3, one above
# the other: two fits with parallel (here coincident) axes.
# Answer: the pin slides along and turns about its axis:
#   kr dof fig09.yaml B1  ->  TLR, cv (0, 0, 1), point (0, 0, 0)
# (The axes coincide, so rule 4 is right here; drawer.yaml shows offset parallel axes.)
# Counts: objects=3 relations=2 tasks=0
assembly: fig09
objects:
  B2:
    shape: block
    size: [30, 30, 10]
    pose: {xyz: [0, 0, 40]}
    features:
      H2: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 3, depth: 10, through: true}
  B3:
    shape: block
    size: [30, 30, 10]
    pose: {xyz: [0, 0, 10]}
    features:
      H3: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 3, depth: 10, through: true}
  B1: {shape: cylinder, radius: 3, length: 60, pose: {xyz: [0, 0, 30]}}
relations:
  - fit: [B1.shaft, B2.H2]
  - fit: [B1.shaft, B3.H3]
