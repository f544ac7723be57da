# One shaft into two holes whose mouths face each other, 0.5 apart (from the review of issue
# 10): each fit alone can hold (the shaft turned a half turn for the second), not both.
assembly: rigidoff
objects:
  FRAME:
    stationary: true
    parts:
      W1:
        shape: block
        size: [10, 40, 40]
        pose: {xyz: [-40, 0, 0]}
        features:
          B: {kind: hole, at: [5, 0, 0], axis: [1, 0, 0], radius: 3, depth: 10, through: true}
      W2:
        shape: block
        size: [10, 40, 40]
        pose: {xyz: [40, 0.5, 0]}
        features:
          B: {kind: hole, at: [-5, 0, 0], axis: [-1, 0, 0], radius: 3, depth: 10, through: true}
  SHAFT: {shape: cylinder, radius: 3, length: 120, pose: solve}
relations:
  - fit: [SHAFT.shaft, W1.B]
  - fit: [SHAFT.shaft, W2.B]
