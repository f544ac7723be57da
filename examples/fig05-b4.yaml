# Paper Fig. 5 (second half): Fig. 5 plus B2 AGAINST B4 (F5 F6), B4 behind B2.
# The figure shows B2 touching B1 (normal x), B3 (normal z) and B4 (normal y): three
# independent contact normals.
# Answer: B2 is FIX, it cannot move by itself:
#   kr dof fig05-b4.yaml B2     ->  FIX   (the paper's nine rules cannot derive this:
#                                          TPR & TPR -> TL, then TL & TPR has no rule)
# yet it can move together with any one neighbour, each pair along a different line
# (the relations inside the pair are ignored, the other two contacts remain):
#   kr dof fig05-b4.yaml B2 B4  ->  TL, cv (0, 1, 0)   (B1: x, B3: z remain)
#   kr dof fig05-b4.yaml B2 B3  ->  TL, cv (0, 0, 1)   (B1: x, B4: y remain)
#   kr dof fig05-b4.yaml B2 B1  ->  TL, cv (1, 0, 0)   (B3: z, B4: y remain)
# Counts: objects=4 relations=3 tasks=0
assembly: fig05-b4
objects:
  B3: {shape: block, size: [100, 60, 10], pose: {xyz: [0, 0, -5]}}
  B2: {shape: block, size: [20, 20, 20], pose: {xyz: [0, 0, 10]}}
  B1: {shape: block, size: [10, 60, 40], pose: {xyz: [-15, 0, 25]}}
  B4: {shape: block, size: [40, 10, 40], pose: {xyz: [15, 15, 25]}}
relations:
  - against: [B1.right, B2.left]
  - against: [B2.bottom, B3.top]
  - against: [B2.back, B4.front]
