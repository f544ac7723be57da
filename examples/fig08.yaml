# Paper Fig. 8 (rule 3): B2 FITS B1 (S2, H1), B1 FITS B3 (S1, H3).
# The figure shows a peg B2 standing in a hole on top of B1, while a shaft on B1's right
# side goes into a hole in B3: two fits whose axes (z and x) are not parallel.
# Answer: B1 cannot move by itself, but it can move together with either neighbour:
#   kr dof fig08.yaml B1     ->  FIX
#   kr dof fig08.yaml B1 B2  ->  TLR, cv (1, 0, 0), point (0, 0, 15)   (only the fit in B3 remains)
#   kr dof fig08.yaml B1 B3  ->  TLR, cv (0, 0, 1), point (0, 0, 0)    (only the peg B2 remains)
# Counts: objects=3 relations=2 tasks=0
assembly: fig08
objects:
  B1:
    shape: block
    size: [30, 30, 30]
    pose: {xyz: [0, 0, 15]}
    features:
      H1: {kind: hole, at: [0, 0, 15], axis: [0, 0, 1], radius: 5, depth: 15}
      S1: {kind: shaft, at: [35, 0, 0], axis: [1, 0, 0], radius: 4, length: 20}
  B2: {shape: cylinder, radius: 5, length: 30, pose: {xyz: [0, 0, 35]}}
  B3:
    shape: block
    size: [30, 30, 30]
    pose: {xyz: [40, 0, 15]}
    features:
      H3: {kind: hole, at: [-15, 0, 0], axis: [-1, 0, 0], radius: 4, depth: 15}
relations:
  - fit: [B2.shaft, B1.H1]
  - fit: [B1.S1, B3.H3]
