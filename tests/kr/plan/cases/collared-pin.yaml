# A pin with a collar (a case of our own, from testing kr plan): the pin's shank (radius 3,
# z 5..15) passes through a stationary plate's through hole (z 8..12); its collar (radius
# 6, z 3..5) is 3 below the plate. Drawn up, the collar meets the plate after 3: the pin
# leaves downwards, the shank pushed on through the hole, and is put back from below.
# Answer: kr plan collared-pin.yaml -> 1. PIN comes +z: insert SHANK.shaft into PLATE.H to
#   depth 7; kr plan --check: kr run on the exploded file rebuilds every pose and relation.
assembly: collared-pin
objects:
  PLATE:
    shape: block
    size: [30, 30, 4]
    stationary: true
    pose: {xyz: [0, 0, 10]}
    features:
      H: {kind: hole, at: [0, 0, 2], axis: [0, 0, 1], radius: 3, through: true}
  PIN:
    parts:
      SHANK: {shape: cylinder, radius: 3, length: 10, pose: {xyz: [0, 0, 10]}}
      COLLAR: {shape: cylinder, radius: 6, length: 2, pose: {xyz: [0, 0, 4]}}
relations:
  - fit: [SHANK.shaft, PLATE.H]
