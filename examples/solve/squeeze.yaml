# Two against relations no pose can meet together: B (10 high) between a floor whose top
# is at z = 0 and a ceiling whose bottom is at z = 20.
# Answer: kr solve squeeze.yaml -> exit 1, these two relations cannot hold together; at
# the best pose (B halfway, its centre at z = 10) each pair of faces is 5 apart.
# kr check squeeze.yaml names the same two relations, each at its place (exit 2).
assembly: squeeze
objects:
  FLOOR: {shape: block, size: [100, 100, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  CEIL: {shape: block, size: [100, 100, 10], pose: {xyz: [0, 0, 25]}, stationary: true}
  B: {shape: block, size: [10, 10, 10], pose: solve}
relations:
  - against: [B.bottom, FLOOR.top]
  - against: [B.top, CEIL.bottom]
