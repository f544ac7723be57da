# A bolted joint (a mechanism of our own), assembled from parts lying apart: a stationary
# base plate, a top plate, an M8 bolt (shank radius 4, a head of radius 7) and a nut. Both
# plates have through clearance holes of radius 4.5 (`clearance: 0.5`, a normal M8
# clearance hole of 9 mm), on the axis x = y = 0.
# Derivation (lengths in mm, z up; BASE spans z -5..5, so its top is at z = 5):
#   [0] TOP (z 25..35) put on BASE: its bottom goes from z 25 to 5, translate (0, 0, -20).
#   [1] the shank's tip (its lower end, z 40) goes into TOP.H, whose mouth is TOP's top at
#       z 15, to depth 38: the tip to 15 - 38 = -23, translate (0, 0, -63). The shank passes
#       through both plates (depth 38 > TOP's 10; the holes are cut out of the plates) and
#       the head's underside stops 2 above TOP (shank z -23..17, head 17..22).
#   [2] the head's underside against TOP's top: the slide the fit allows, (0, 0, -2).
#   [3] the shank is in BASE.H already, tip at -25, BASE's mouth at 5: depth 30, no motion;
#       the fit is added (a through hole of depth 10: any depth up to 10 + 40 holds).
#   [4] the nut (hole mouth on its top) goes onto the shank's tip (`moving: hole`) to
#       depth 4: its mouth from z -36 to -25 + 4 = -21 and x from 30 to 0, (-30, 0, 15).
#   [5] the nut's top against BASE's underside (z -5): the slide along the shank, (0, 0, 16).
#   An insert makes a fit, not a thread (no task makes a thread), so here the nut slides
#   down; bolted-joint-nut.yaml is this joint with the nut started on the thread, turned.
# Answer: kr run bolted-joint.yaml -> all six done; in the saved file every relation holds
#   and (after kr run --save saved.yaml):
#   kr dof saved.yaml NUT          ->  RL, cv (0, 0, 1), point (0, 0, 0)   (fit TLR & against TPR z: rule 5)
#   kr dof saved.yaml TOP          ->  RL, cv (0, 0, 1), point (0, 0, 0)   (it may turn about the bolt)
#   kr dof saved.yaml BOLT         ->  RL, cv (0, 0, 1), point (0, 0, 0)   (the head on TOP, the shank in the holes)
#   kr dof saved.yaml BOLT NUT TOP ->  RL, cv (0, 0, 1), point (0, 0, 0)   (on BASE and in its hole)
# Counts: objects=6 relations=0 tasks=6
assembly: bolted-joint
clearance: 0.5
objects:
  BASE:
    shape: block
    size: [60, 40, 10]
    stationary: true
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 4.5, depth: 10, through: true}
  TOP:
    shape: block
    size: [60, 40, 10]
    pose: {xyz: [0, 0, 30]}
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 4.5, depth: 10, through: true}
  BOLT:
    pose: {xyz: [0, 0, 60]}
    parts:
      SHANK: {shape: cylinder, radius: 4, length: 40}
      HEAD: {shape: cylinder, radius: 7, length: 5, pose: {xyz: [0, 0, 22.5]}}
  NUT:
    shape: block
    size: [14, 14, 8]
    pose: {xyz: [30, 0, -40]}
    features:
      H: {kind: hole, at: [0, 0, 4], axis: [0, 0, 1], radius: 4.5, depth: 8, through: true}
tasks:
  - establish-against: [TOP.bottom, BASE.top]
  - insert: {shaft: SHANK.shaft, hole: TOP.H, depth: 38}
  - establish-against: [HEAD.bottom, TOP.top]
  - insert: {shaft: SHANK.shaft, hole: BASE.H, depth: 30}
  - insert: {shaft: SHANK.shaft, hole: NUT.H, depth: 4, moving: hole}
  - establish-against: [NUT.top, BASE.bottom]
