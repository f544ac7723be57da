# The other joint kinds (a mechanism of our own): on a stationary base 200 x 100 x 10 at the
# origin (its top at z = 5), a sleeve on a cylindrical joint (a cylinder of radius 10 at
# (-60, 0, 15), turning -90 to 90 deg about z through (-60, 0, 5) and sliding 0 to 50 up
# it, at 0 and 0), a puck on a planar joint (20 x 20 x 10 at (0, 0, 10), the plane z = 5)
# and a bracket on a fixed joint (10 x 10 x 10 at (60, 0, 10)).
# Answer:
#   kr dof kinds.yaml SLEEVE     ->  TLR, cv (0, 0, 1), point (-60, 0, 0)
#   kr dof kinds.yaml PUCK       ->  TPR, cv (0, 0, 1)
#   kr dof kinds.yaml BRACKET    ->  FIX (relative to the stationary base)
#   kr range kinds.yaml SLEEVE   ->  along +z: 50, along -z: 0 (the slide's limits);
#                                    about z: 90 deg each way (the turn's)
#   kr range kinds.yaml PUCK     ->  along +x: 45 to the bracket (its edge 10 -> 55); along
#                                    -x: 40 to the sleeve (-10 -> -50); along y: unbounded;
#                                    about z through (0, 0, 10): a whole turn
#   kr run kinds.yaml            ->  [0] done: the sleeve turned 45 and slid 30 (value turn
#                                    45, slide 30); [1] refused: 30 more slides it to 60, past
#                                    50; [2] done: the puck turned 90 about the origin and slid
#                                    (30, 20) in its plane, one screw about (5, 25, 0), ending
#                                    at (30, 20, 10); [3] refused: a lift is no planar motion;
#                                    [4] refused: the bracket is fixed to the stationary base
#   kr dof saved.yaml SLEEVE     ->  TLR, cv (0, 0, 1), point (-60, 0, 0)
#   kr dof saved.yaml PUCK       ->  TPR, cv (0, 0, 1)
#   kr range saved.yaml SLEEVE   ->  along +z: 20, along -z: 30; about +z: 45 deg, -z: 135 deg
# Counts: objects=4 relations=3 tasks=5
assembly: joint-kinds
objects:
  BASE: {shape: block, size: [200, 100, 10], stationary: true}
  SLEEVE: {shape: cylinder, radius: 10, length: 20, pose: {xyz: [-60, 0, 15]}}
  PUCK: {shape: block, size: [20, 20, 10], pose: {xyz: [0, 0, 10]}}
  BRACKET: {shape: block, size: [10, 10, 10], pose: {xyz: [60, 0, 10]}}
relations:
  - joint:
      kind: cylindrical
      bodies: [BASE, SLEEVE]
      origin: [-60, 0, 5]
      axis: [0, 0, 1]
      limits: {turn: [-90, 90], slide: [0, 50]}
  - joint: {kind: planar, bodies: [BASE, PUCK], origin: [0, 0, 5], axis: [0, 0, 1]}
  - joint: {kind: fixed, bodies: [BASE, BRACKET]}
tasks:
  - move: {object: SLEEVE, by: {rotate: {axis: [0, 0, 1], angle: 45, about: [-60, 0, 0]}, xyz: [0, 0, 30]}}
  - move: {object: SLEEVE, by: {xyz: [0, 0, 30]}}
  - move: {object: PUCK, by: {rotate: {axis: [0, 0, 1], angle: 90, about: [0, 0, 0]}, xyz: [30, 20, 0]}}
  - move: {object: PUCK, by: {xyz: [0, 0, 5]}}
  - move: {object: BRACKET, by: {xyz: [5, 0, 0]}}
