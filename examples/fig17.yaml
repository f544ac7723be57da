# Paper Fig. 17 (cooperative motion): B1 is in contact with B2 and B3, B2 is in contact
# with B4 and B5. Here B2 is a plank on two posts B4 and B5, B1 a block on the plank and
# B3 a block on B1.
# Answer: the cooperative search order from B1, fewest bodies first:
#   kr groups fig17.yaml B1  ->  (B1), (B1,B2), (B1,B3), (B1,B2,B3), (B1,B2,B4),
#       (B1,B2,B5), (B1,B2,B3,B4), (B1,B2,B3,B5), (B1,B2,B4,B5), (B1,B2,B3,B4,B5)
#   (the paper's list leaves out (B1,B2,B4,B5); it is in its place here)
#   kr dof fig17.yaml B1     ->  TPR, cv (0, 0, 1)
#   kr run fig17.yaml        ->  move B1 by (10, 0, 5): B1 alone slides (10, 0, 0) on B2 (its
#       TPR z); lifting it needs every body (each smaller set keeps a contact with normal z),
#       so (B1,...,B5) together do (0, 0, 5): partly by B1 alone, partly with its neighbours
# Counts: objects=5 relations=4 tasks=1
assembly: fig17
objects:
  B4: {shape: block, size: [20, 20, 20], pose: {xyz: [-30, 0, 10]}}
  B5: {shape: block, size: [20, 20, 20], pose: {xyz: [30, 0, 10]}}
  B2: {shape: block, size: [100, 40, 10], pose: {xyz: [0, 0, 25]}}
  B1: {shape: block, size: [30, 30, 20], pose: {xyz: [0, 0, 40]}}
  B3: {shape: block, size: [20, 20, 10], pose: {xyz: [0, 0, 55]}}
relations:
  - against: [B1.bottom, B2.top]
  - against: [B3.bottom, B1.top]
  - against: [B2.bottom, B4.top]
  - against: [B2.bottom, B5.top]
tasks:
  - move: {object: B1, by: {xyz: [10, 0, 5]}}
