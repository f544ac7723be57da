# A keyed slide (a mechanism of our own): a bar with a rectangular tenon in a matching
# slot of a stationary base, so it slides in and out but cannot turn (a key fit).
# The tenon's profile is written as 8 x 4 with its width along the bar's y axis (xdir),
# the slot's as 4 x 8 with the default xdir (the base's x axis): the same rectangle.
# Answer:
#   kr dof keyed.yaml BAR  ->  TL, cv (0, 0, 1)   (key -> TL along the slot's axis)
# Counts: objects=2 relations=1 tasks=0
assembly: keyed
objects:
  BASE:
    shape: block
    size: [40, 40, 20]
    pose: {xyz: [0, 0, 10]}
    stationary: true
    features:
      slot: {kind: hole, at: [0, 0, 10], axis: [0, 0, 1], profile: {rect: [4, 8]}, depth: 15}
  BAR:
    shape: block
    size: [4, 8, 30]
    pose: {xyz: [0, 0, 25]}
    features:
      tenon: {kind: shaft, at: [0, 0, -15], axis: [0, 0, -1], xdir: [0, 1, 0], profile: {rect: [8, 4]}, length: 30}
relations:
  - fit: [BAR.tenon, BASE.slot]
