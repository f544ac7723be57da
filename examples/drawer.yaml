# A drawer (a mechanism of our own) sliding on two parallel rods fixed in a cabinet.
# CABINET is a rigid assembly (parts, no relations: they are attached) and stationary;
# the rods run along x at y = +30 and y = -30 through two holes in the drawer.
# Answer: the drawer slides along x and cannot turn, since turning about one rod's axis
# would move the other rod's hole off its rod:
#   kr dof drawer.yaml DRAWER   ->  TL, cv (1, 0, 0)
# Here the paper's rules are wrong: rule 4 looks only at directions and says
# TLR (along and about one rod's axis); the exact answer is TL.
#   kr dof drawer.yaml ROD1     ->  STATIONARY   (part of the stationary rigid cabinet)
#   kr run drawer.yaml          ->  pulling the drawer out by 20 along -x is done
# Counts: objects=5 relations=2 tasks=1
assembly: drawer
objects:
  CABINET:
    stationary: true
    parts:
      BACK: {shape: block, size: [10, 100, 60], pose: {xyz: [105, 0, 0]}}
      ROD1: {shape: cylinder, radius: 3, length: 100, pose: {xyz: [50, 30, 0], rpy: [0, 90, 0]}}
      ROD2: {shape: cylinder, radius: 3, length: 100, pose: {xyz: [50, -30, 0], rpy: [0, 90, 0]}}
  DRAWER:
    shape: block
    size: [40, 90, 30]
    pose: {xyz: [40, 0, 0]}
    features:
      H1: {kind: hole, at: [20, 30, 0], axis: [1, 0, 0], radius: 3, depth: 40, through: true}
      H2: {kind: hole, at: [20, -30, 0], axis: [1, 0, 0], radius: 3, depth: 40, through: true}
relations:
  - fit: [ROD1.shaft, DRAWER.H1]
  - fit: [ROD2.shaft, DRAWER.H2]
tasks:
  - move: {object: DRAWER, by: {xyz: [-20, 0, 0]}}
