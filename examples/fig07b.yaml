# Paper Fig. 7b (rule 2): B2 AGAINST B1 (F2, F1), B3 AGAINST B1 (F4, F3).
# The figure shows B1 lying across two supports B2 and B3, like a bridge: both contacts
# are on B1's bottom face, so the two constraint vectors point the same way.
# Answer: as in Fig. 7a, translation in the plane and rotation about its normal:
#   kr dof fig07b.yaml B1  ->  TPR, cv (0, 0, 1)
# Counts: objects=3 relations=2 tasks=0
assembly: fig07b
objects:
  B2: {shape: block, size: [20, 40, 30], pose: {xyz: [-30, 0, 15]}}
  B3: {shape: block, size: [20, 40, 30], pose: {xyz: [30, 0, 15]}}
  B1: {shape: block, size: [100, 30, 10], pose: {xyz: [0, 0, 35]}}
relations:
  - against: [B2.top, B1.bottom]
  - against: [B3.top, B1.bottom]
