# Paper Fig. 7a (rule 2): B2 AGAINST B1 (F2, F1), B3 AGAINST B1 (F4, F3).
# The figure shows B1 sandwiched between B2 below and B3 above: the two contact
# normals are parallel, pointing opposite ways.
# Answer: B1 still translates in the plane and rotates about its normal:
#   kr dof fig07a.yaml B1  ->  TPR, cv (0, 0, 1)   (TPR z & TPR -z -> TPR z)
# Counts: objects=3 relations=2 tasks=0
assembly: fig07a
objects:
  B2: {shape: block, size: [80, 40, 10], pose: {xyz: [0, 0, -5]}}
  B1: {shape: block, size: [30, 20, 20], pose: {xyz: [0, 0, 10]}}
  B3: {shape: block, size: [60, 40, 10], pose: {xyz: [5, 0, 25]}}
relations:
  - against: [B2.top, B1.bottom]
  - against: [B3.bottom, B1.top]
