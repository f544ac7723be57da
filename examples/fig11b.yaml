# Paper Fig. 11b (rule 6): B1 AGAINST B2 (F1, F2), B1 FITS B3 (S1, H3), oblique axis.
# The figure shows the same block on B2, but its shaft leaves at a slant, (3, 0, 4)/5,
# into a hole of a tilted block B3 (its pose given as a matrix): CV1 . CV2 = 0.8.
# Answer: B1 cannot move at all:
#   kr dof fig11b.yaml B1  ->  FIX
# Counts: objects=3 relations=2 tasks=0
assembly: fig11b
objects:
  B2: {shape: block, size: [100, 60, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  B1:
    shape: block
    size: [20, 20, 20]
    pose: {xyz: [0, 0, 10]}
    features:
      S1: {kind: shaft, at: [19, 0, 12], axis: [3, 0, 4], radius: 4, length: 15}
  B3:
    shape: block
    size: [20, 20, 10]
    pose:
      matrix:
        - [0.8, 0, 0.6, 19]
        - [0, 1, 0, 0]
        - [-0.6, 0, 0.8, 22]
        - [0, 0, 0, 1]
    features:
      H3: {kind: hole, at: [0, 0, -5], axis: [0, 0, -1], radius: 4, depth: 10}
relations:
  - against: [B1.bottom, B2.top]
  - fit: [B1.S1, B3.H3]
