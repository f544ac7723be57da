# A hinge (a mechanism of our own): two leaves on a pin, the lower leaf fixed to a door
# frame. HINGE is a nested assembly with its own relations (so it is a mechanism, not
# rigid); the pin sits in the lower leaf in a restricted fit (it turns but cannot slide:
# head and clip), passes through the upper leaf, and the upper leaf's knuckle rests on
# the lower one's. Shows a restricted fit, a through hole, a relation between a part and
# an outside object, and a tolerance override.
# Answer: the upper leaf swings about the pin's axis, x = 100, y = 0 in the world:
#   kr dof hinge.yaml LEAF2       ->  RL, cv (0, 0, 1), point (100, 0, 0)   (TPR & coaxial TLR)
#   kr dof hinge.yaml PIN         ->  RL, cv (0, 0, 1), point (100, 0, 0)   (paper: no rule for RL & TLR)
#   kr dof hinge.yaml LEAF2 PIN   ->  RL, cv (0, 0, 1), point (100, 0, 0)
#   kr dof hinge.yaml LEAF1       ->  STATIONARY                            (attached to FRAME)
#   kr run hinge.yaml             ->  the 90-degree swing of LEAF2 about the pin is done
# Counts: objects=5 relations=4 tasks=1
assembly: hinge
tolerance: {linear: 1.0e-5, angular: 1.0e-4}
objects:
  FRAME: {shape: block, size: [10, 40, 80], pose: {xyz: [85, 0, 30]}, stationary: true}
  HINGE:
    pose: {xyz: [100, 0, 0]}
    parts:
      LEAF1:
        shape: block
        size: [40, 10, 30]
        pose: {xyz: [15, 0, 15]}
        features:
          H: {kind: hole, at: [-15, 0, 15], axis: [0, 0, 1], radius: 3, depth: 30, through: true}
      LEAF2:
        shape: block
        size: [40, 10, 30]
        pose: {xyz: [15, 0, 45]}
        features:
          H: {kind: hole, at: [-15, 0, 15], axis: [0, 0, 1], radius: 3, depth: 30, through: true}
      PIN: {shape: cylinder, radius: 3, length: 64, pose: {xyz: [0, 0, 32]}}
    relations:
      - fit: {shaft: PIN.shaft, hole: LEAF1.H, kind: restricted}
      - fit: [PIN.shaft, LEAF2.H]
      - against: [LEAF2.bottom, LEAF1.top]
relations:
  - attached: [FRAME, LEAF1]
tasks:
  - move: {object: LEAF2, by: {rotate: {axis: [0, 0, 1], angle: 90, about: [100, 0, 0]}}}
