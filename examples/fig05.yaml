# Paper Fig. 5 (first half): B1 AGAINST B2 (F2 F1), B2 AGAINST B3 (F3 F4).
# The figure shows a block B2 standing on a slab B3, with a wall block B1 against its
# left side: two face contacts whose normals (x and z) are at right angles.
# Answer: B2 can only translate along one line, in and out of the page:
#   kr dof fig05.yaml B2  ->  TL, cv (0, 1, 0)     (rule 1: TPR x & TPR z -> TL x cross z)
#   kr dof fig05.yaml B1  ->  TPR, cv (1, 0, 0)    (its one contact)
# Counts: objects=3 relations=2 tasks=0
assembly: fig05
objects:
  B3: {shape: block, size: [100, 60, 10], pose: {xyz: [0, 0, -5]}}
  B2: {shape: block, size: [20, 20, 20], pose: {xyz: [0, 0, 10]}}
  B1: {shape: block, size: [10, 60, 40], pose: {xyz: [-15, 0, 25]}}
relations:
  - against: [B1.right, B2.left]
  - against: [B2.bottom, B3.top]
