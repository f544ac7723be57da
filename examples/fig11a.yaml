# Paper Fig. 11a (rule 6): B1 AGAINST B2 (F1, F2), B1 FITS B3 (S1, H3).
# The figure shows a block B1 resting on B2 with a shaft on its side in a hole of B3:
# the fit's axis (x) lies in the contact plane (CV1 . CV2 = 0).
# Answer: B1 can only slide along the shaft's axis:
#   kr dof fig11a.yaml B1  ->  TL, cv (1, 0, 0)
# Counts: objects=3 relations=2 tasks=0
assembly: fig11a
objects:
  B2: {shape: block, size: [100, 60, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  B1:
    shape: block
    size: [20, 20, 20]
    pose: {xyz: [0, 0, 10]}
    features:
      S1: {kind: shaft, at: [20, 0, 0], axis: [1, 0, 0], radius: 4, length: 10}
  B3:
    shape: block
    size: [20, 20, 20]
    pose: {xyz: [25, 0, 15]}
    features:
      H3: {kind: hole, at: [-10, 0, -5], axis: [-1, 0, 0], radius: 4, depth: 12}
relations:
  - against: [B1.bottom, B2.top]
  - fit: [B1.S1, B3.H3]
