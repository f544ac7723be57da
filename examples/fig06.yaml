# Paper Fig. 6 (rule 1): B2 AGAINST B1 (F2, F1), B3 AGAINST B1 (F4, F3).
# The figure shows B1 resting on B2 and pushed against a wall B3 at its left: the
# contact normals (z and x) are orthogonal and lie in the plane of the page.
# Answer: B1 translates along a line in and out of the page:
#   kr dof fig06.yaml B1  ->  TL, cv (0, 1, 0)     (TPR z & TPR x -> TL z cross x)
# Counts: objects=3 relations=2 tasks=0
assembly: fig06
objects:
  B2: {shape: block, size: [80, 40, 10], pose: {xyz: [0, 0, -5]}}
  B3: {shape: block, size: [10, 40, 50], pose: {xyz: [-20, 0, 30]}}
  B1: {shape: block, size: [30, 20, 20], pose: {xyz: [0, 0, 10]}}
relations:
  - against: [B2.top, B1.bottom]
  - against: [B3.right, B1.left]
