# A tenon under a roof (a case of our own, from the review of kr plan): a block (z 5..15)
# whose tenon, a shaft feature of radius 2 reaching 4 below its bottom, sits in a
# stationary plate's through hole (z 0..5); a stationary roof lies on the block's top.
# The block is modelled as its box alone, the tenon being a feature: drawn out, it meets
# the roof at once; pushed on through the hole, its box would pass through the plate.
# Answer: kr plan -> refused, interlocked: BLOCK is blocked +z by ROOF, -z by PLATE.
assembly: tenon-under-a-roof
objects:
  PLATE:
    shape: block
    size: [40, 40, 5]
    stationary: true
    pose: {xyz: [0, 0, 2.5]}
    features:
      H: {kind: hole, at: [0, 0, 2.5], axis: [0, 0, 1], radius: 2, through: true}
  BLOCK:
    shape: block
    size: [20, 20, 10]
    pose: {xyz: [0, 0, 10]}
    features:
      T: {kind: shaft, at: [0, 0, -9], axis: [0, 0, -1], radius: 2, length: 4}
  ROOF: {shape: block, size: [40, 40, 5], stationary: true, pose: {xyz: [0, 0, 17.5]}}
relations:
  - fit: [BLOCK.T, PLATE.H]
