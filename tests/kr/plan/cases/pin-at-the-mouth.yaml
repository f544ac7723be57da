# A block pinned at the mouth of a hole (a case of our own, from testing kr plan; the
# grids of tests/kr/generated.py pin blocks so): the block's shaft S has its tip exactly at
# the mouth of the floor's blind hole H, so the fit's depth is 0. Turned as a whole (3
# degrees about x, then shifted by (3, -2, 1)), the depth computed from the turned poses
# is -2e-16: the exploded file must still write it as 0 (an insert's depth is at least 0).
assembly: pin-at-the-mouth
objects:
  FLOOR:
    shape: block
    size: [40, 40, 10]
    pose: {xyz: [0, 0, -5]}
    stationary: true
    features:
      H: {kind: hole, at: [6, 3, 5], axis: [0, 0, 1], radius: 1, depth: 3}
  B:
    shape: block
    size: [6, 6, 4]
    pose: {xyz: [6, 3, 2]}
    features:
      S: {kind: shaft, at: [0, 0, -2], axis: [0, 0, -1], radius: 1, length: 2}
relations:
  - against: [B.bottom, FLOOR.top]
  - fit: [B.S, FLOOR.H]
