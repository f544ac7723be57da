# A carriage on a rail (a mechanism of our own): a prismatic joint with limits. The rail is a
# stationary bar 200 x 20 x 10 at the origin; the carriage, 30 x 30 x 10, rides on it at
# (-50, 0, 10). The joint slides along x, 0 to 120; the carriage is at 20 (its value), so it
# may go 100 further along +x and 20 back.
# Answer: the carriage slides along x only:
#   kr dof slider.yaml CART        ->  TL, cv (1, 0, 0)
#   kr dof slider.yaml RAIL        ->  STATIONARY
#   kr range slider.yaml CART      ->  along +x: 100 to the joint's upper limit (120 - 20);
#                                      along -x: 20 to its lower limit (0)
#   kr run slider.yaml             ->  [0] done: 60 along x (value 80, at (10, 0, 10));
#                                      [1] refused: 50 more would take the joint to 130, past its
#                                      upper limit 120; [2] refused: a lift of 5 (z) is no motion
#                                      the joint allows (blocked by joint:RAIL:CART)
#   kr dof saved.yaml CART         ->  TL, cv (1, 0, 0)
#   kr range saved.yaml CART       ->  along +x: 40; along -x: 80 (saved at value 80)
# Counts: objects=2 relations=1 tasks=3
assembly: slider
objects:
  RAIL: {shape: block, size: [200, 20, 10], stationary: true}
  CART: {shape: block, size: [30, 30, 10], pose: {xyz: [-50, 0, 10]}}
relations:
  - joint: {kind: prismatic, bodies: [RAIL, CART], axis: [1, 0, 0], limits: [0, 120], value: 20}
tasks:
  - move: {object: CART, by: {xyz: [60, 0, 0]}}
  - move: {object: CART, by: {xyz: [50, 0, 0]}}
  - move: {object: CART, by: {xyz: [0, 0, 5]}}
