# A four-bar linkage (from the review of issue 10): the crank is given at 60 degrees, the
# coupler and the rocker are to solve; the loop closes without moving the crank.
assembly: fourbar
objects:
  GROUND:
    shape: block
    size: [100, 40, 10]
    pose: {xyz: [20, 0, -5]}
    stationary: true
    features:
      PA: {kind: shaft, at: [-20, 0, 9], axis: [0, 0, 1], radius: 2, length: 4}
      PD: {kind: shaft, at: [20, 0, 9], axis: [0, 0, 1], radius: 2, length: 4}
  CRANK:
    shape: block
    size: [28, 8, 4]
    pose: {xyz: [5, 8.660254037844386, 2], rpy: [0, 0, 60]}   # the crank, given
    features:
      H: {kind: hole, at: [-10, 0, -2], axis: [0, 0, -1], radius: 2, depth: 4, through: true}
      S: {kind: shaft, at: [10, 0, 6], axis: [0, 0, 1], radius: 2, length: 4}
  COUPLER:
    shape: block
    size: [48, 8, 4]
    pose: solve
    features:
      H1: {kind: hole, at: [-20, 0, -2], axis: [0, 0, -1], radius: 2, depth: 4, through: true}
      H2: {kind: hole, at: [20, 0, -2], axis: [0, 0, -1], radius: 2, depth: 4, through: true}
  ROCKER:
    shape: block
    size: [38, 8, 4]
    pose: solve  # the rocker
    features:
      H: {kind: hole, at: [-15, 0, -2], axis: [0, 0, -1], radius: 2, depth: 4, through: true}
      S: {kind: shaft, at: [15, 0, 6], axis: [0, 0, 1], radius: 2, length: 4}
relations:
  - fit: [GROUND.PA, CRANK.H]
  - fit: [GROUND.PD, ROCKER.H]
  - fit: [CRANK.S, COUPLER.H1]
  - fit: [ROCKER.S, COUPLER.H2]
  - against: [CRANK.bottom, GROUND.top]
  - against: [ROCKER.bottom, GROUND.top]
  - against: [COUPLER.bottom, CRANK.top]
