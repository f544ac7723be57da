# A door on a hinge (a mechanism of our own), hung from parts lying apart: a stationary
# frame (a jamb, a knuckle at its foot, a pin standing up from the knuckle, a stop) and a
# door (a leaf with two knuckles) held 100 above its place, its knuckles over the pin.
# The pin's axis is x = y = 0 (z up); its shaft S has its tip at the top (z 100), so the
# door goes onto it from above (`moving: hole`); the knuckles' holes (radius 3.5 on the
# pin's 3, `clearance: 0.5`) have their mouths on their undersides. Shut, the leaf lies
# along +x (x 6..66, y -2..2) with its back (+y) on the stop's front (y = 2).
# Derivation:
#   [0] the pin's tip into K1.H (mouth z 120) to depth 79: the mouth to 100 - 79 = 21,
#       translate (0, 0, -99); the pin passes through K2 on the way (the holes are cut out).
#   [1] the pin is in K2.H already (mouth z 71, tip 100): depth 29, no motion; the fit added.
#   [2] K1's underside against the frame's knuckle (z 20): the slide along the pin, (0, 0, -1).
#   [3] the door swung open: -90 deg about the pin (it clears the jamb, which it would
#       meet only at about -111 deg; see door-past-frame.yaml).
#   [4] shut against the stop: the door's own motion is RL about the pin (fits & the knuckle
#       on the frame's: rule 5); the leaf's back faces +x after [3], so the angle that turns
#       it opposite the stop's front (-y) is +90, and then the planes coincide (y = 2).
# Answer: kr run door.yaml -> all five done; after kr run door.yaml --save saved.yaml:
#   kr dof saved.yaml DOOR  ->  FIX   (RL about the pin, and the stop's TPR y forbids the turn)
# Counts: objects=9 relations=0 tasks=5
assembly: door
clearance: 0.5
objects:
  FRAME:
    stationary: true
    parts:
      JAMB: {shape: block, size: [20, 20, 100], pose: {xyz: [-16, 0, 50]}}
      FK: {shape: cylinder, radius: 6, length: 20, pose: {xyz: [0, 0, 10]}}
      PIN:
        shape: cylinder
        radius: 3
        length: 80
        pose: {xyz: [0, 0, 60]}
        features:
          S: {kind: shaft, at: [0, 0, 40], axis: [0, 0, 1], radius: 3, length: 80}
      STOP: {shape: block, size: [10, 10, 70], pose: {xyz: [61, 7, 55]}}
  DOOR:
    pose: {xyz: [0, 0, 100]}
    parts:
      LEAF: {shape: block, size: [60, 4, 70], pose: {xyz: [36, 0, 55]}}
      K1:
        shape: cylinder
        radius: 6
        length: 15
        pose: {xyz: [0, 0, 27.5]}
        features:
          H: {kind: hole, at: [0, 0, -7.5], axis: [0, 0, -1], radius: 3.5, depth: 15, through: true}
      K2:
        shape: cylinder
        radius: 6
        length: 15
        pose: {xyz: [0, 0, 77.5]}
        features:
          H: {kind: hole, at: [0, 0, -7.5], axis: [0, 0, -1], radius: 3.5, depth: 15, through: true}
tasks:
  - insert: {shaft: PIN.S, hole: K1.H, depth: 79, moving: hole}
  - insert: {shaft: PIN.S, hole: K2.H, depth: 29, moving: hole}
  - establish-against: [K1.bottom, FK.top]
  - move: {object: DOOR, by: {rotate: {axis: [0, 0, 1], angle: -90, about: [0, 0, 0]}}}
  - establish-against: [LEAF.back, STOP.front]
