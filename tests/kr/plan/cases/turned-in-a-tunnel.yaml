# A block turned in a tunnel (a case of our own, from the review of kr plan): a stationary
# tunnel (floor, roof and two walls, 20 long) turned 30 degrees about z, and a block in it,
# turned with it, touching all four sides, held by no relation. No world axis lets it out;
# its own x axis, the tunnel's, does (either way).
# Answer: kr plan -> 1 step: BLOCK comes along the tunnel's axis, (-0.866025, -0.5, 0) or
#   its opposite.
assembly: turned-in-a-tunnel
objects:
  TUNNEL:
    stationary: true
    pose: {rpy: [0, 0, 30]}
    parts:
      FLOOR: {shape: block, size: [20, 8, 2], pose: {xyz: [0, 0, -3]}}
      ROOF: {shape: block, size: [20, 8, 2], pose: {xyz: [0, 0, 3]}}
      LEFT: {shape: block, size: [20, 1, 4], pose: {xyz: [0, 3.5, 0]}}
      RIGHT: {shape: block, size: [20, 1, 4], pose: {xyz: [0, -3.5, 0]}}
  BLOCK: {shape: block, size: [4, 6, 4], pose: {rpy: [0, 0, 30]}}
