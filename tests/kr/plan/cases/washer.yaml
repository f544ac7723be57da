# A washer 0.003 thick on a pin, over a corner of a wide flat block (a case of our own for
# kr plan), as foil.yaml: the block is built first, and the washer waits above where the
# block waited, further than kr run sweeps it in one motion (65,536 steps of 0.00075). A
# move brings it down all but the last share, the insert (the hole moving) the last, then
# establish-against. Three stationary units: the tree's base is STAND + POST + PIN.
assembly: washer
clearance: 0.1
objects:
  STAND: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  FLAT: {shape: block, size: [40, 40, 4], pose: {xyz: [0, 0, 2]}}
  POST: {shape: block, size: [2, 2, 0.5], pose: {xyz: [21.5, 21.5, 4.25]}, stationary: true}
  PIN: {shape: cylinder, radius: 0.5, length: 1, pose: {xyz: [21, 21, 5]}, stationary: true}
  WASHER:
    shape: block
    size: [4, 4, 0.003]
    pose: {xyz: [21, 21, 4.5015]}
    features:
      H: {kind: hole, at: [0, 0, 0.0015], axis: [0, 0, 1], radius: 0.6, depth: 0.003, through: true}
relations:
  - against: [FLAT.bottom, STAND.top]
  - against: [PIN.bottom, POST.top]
  - fit: [PIN.shaft, WASHER.H]
  - against: [WASHER.bottom, POST.top]
