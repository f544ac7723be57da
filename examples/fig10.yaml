# Paper Fig. 10 (rule 5): B2 AGAINST B1 (F2, F1), B1 FITS B3 (S1, H3).
# The figure shows a cylinder B1 standing in a hole of B3 with a block B2 pressed on its
# top end: the contact normal is parallel to the fit's axis.
# Answer: B1 cannot translate at all (the contact forbids motion along the axis, the fit
# every other translation); it can only turn about the hole's axis:
#   kr dof fig10.yaml B1  ->  RL, cv (0, 0, 1), point (0, 0, 0)
# Counts: objects=3 relations=2 tasks=0
assembly: fig10
objects:
  B3:
    shape: block
    size: [40, 40, 20]
    pose: {xyz: [0, 0, 10]}
    stationary: true
    features:
      H3: {kind: hole, at: [0, 0, 10], axis: [0, 0, 1], radius: 5, depth: 15}
  B1: {shape: cylinder, radius: 5, length: 40, pose: {xyz: [0, 0, 30]}}
  B2: {shape: block, size: [30, 30, 10], pose: {xyz: [0, 0, 55]}}
relations:
  - against: [B2.bottom, B1.top]
  - fit: [B1.shaft, B3.H3]
