# The bolted joint of bolted-joint.yaml with the nut started on the bolt's thread (M8
# coarse, pitch 1.25) and 2.5 turns loose: its top 3.125 below the base plate's underside.
# The plates are clamped between the bolt's head (on TOP) and, once seated, the nut.
# Derivation (z up, the bolt's axis x = y = 0; BASE's underside at z -5):
#   the nut's top is at -12.125 + 4 = -8.125, a gap of 3.125 = 2.5 pitches.
#   [0] screw the nut 2 turns (`moving: hole`): positive turns advance it onto the bolt,
#       along its hole's axis (+z): 720 deg about (0, 0, 1) and 2 x 1.25 = 2.5 up; gap 0.625.
#   [1] the nut's top against BASE's underside: on a thread the nut may only turn along
#       the helix, so the turn is the gap over the pitch, 0.625 / 1.25 = 0.5 turn: 180 deg
#       about (0, 0, 1) and 0.625 up (never a slide).
# Answer (the relations as given, before the tasks):
#   kr dof bolted-joint-nut.yaml NUT        ->  HEL, cv (0, 0, 1), point (0, 0, 0), pitch 1.25  (the thread)
#   kr dof bolted-joint-nut.yaml BOLT       ->  FIX   (the head on TOP forbids the helix's travel)
#   kr dof bolted-joint-nut.yaml TOP        ->  RL, cv (0, 0, 1), point (0, 0, 0)   (on BASE, round the shank)
#   kr dof bolted-joint-nut.yaml BOLT NUT   ->  RL, cv (0, 0, 1), point (0, 0, 0)   (they spin together)
#   kr run bolted-joint-nut.yaml            ->  both done; the nut turned 2.5 turns in all (900 deg), 3.125 up
# Counts: objects=6 relations=5 tasks=2
assembly: bolted-joint-nut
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
    pose: {xyz: [0, 0, 10]}
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 4.5, depth: 10, through: true}
  BOLT:
    pose: {xyz: [0, 0, -5]}
    parts:
      SHANK: {shape: cylinder, radius: 4, length: 40}
      HEAD: {shape: cylinder, radius: 7, length: 5, pose: {xyz: [0, 0, 22.5]}}
  NUT:
    shape: block
    size: [14, 14, 8]
    pose: {xyz: [0, 0, -12.125]}
    features:
      thread: {kind: hole, at: [0, 0, 4], axis: [0, 0, 1], radius: 4, depth: 8, through: true}
relations:
  - against: [TOP.bottom, BASE.top]
  - fit: [SHANK.shaft, TOP.H]
  - fit: [SHANK.shaft, BASE.H]
  - against: [HEAD.bottom, TOP.top]
  - thread: {shaft: SHANK.shaft, hole: NUT.thread, pitch: 1.25}
tasks:
  - screw: {shaft: SHANK.shaft, hole: NUT.thread, turns: 2, moving: hole}
  - establish-against: [NUT.top, BASE.bottom]
