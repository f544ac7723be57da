# The door of door.yaml hung on its pin and shut (the stop not yet touching as a relation),
# asked to swing through the frame. A rotation is carried out as written, every turn, and
# swept along its whole path, so a whole turn is not "no motion": it is refused where the
# leaf first meets the jamb.
# Derivation (the pin's axis x = y = 0, z up; angles about +z): the leaf lies along
# +x (radius 6..66 from the axis, 2 either side of its mid-plane); opening is negative
# (towards -y), and its leading face is its front. The jamb (x -26..-6, y -10..10) is met
# first at its corner (-6, -10): the front face's line, at a distance 2 from the axis,
# passes through it when 6 sin(a) - 10 cos(a) = -2, that is a = 59.04 - 170.13 =
# -111.09 deg (the corner then 11.49 from the axis, within the leaf's 6..66).
#   [0] -360 deg: refused (the leaf meets the jamb at about -111 deg); nothing moves.
#   [1] -110 deg: done (it stops short of -111.09).
#   [2] -2 deg more, to -112: refused (past -111.09, after about -1.1 of it).
# Answer:
#   kr dof door-past-frame.yaml DOOR    ->  RL, cv (0, 0, 1), point (0, 0, 0)   (two fits & the knuckle on the frame's: rule 5)
#   kr dof door-past-frame.yaml LEAF    ->  RL, cv (0, 0, 1), point (0, 0, 0)   (a part of the rigid door)
#   kr run door-past-frame.yaml --keep-going  ->  refused, done, refused (exit status 1)
# Counts: objects=9 relations=3 tasks=3
assembly: door-past-frame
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
relations:
  - fit: [PIN.S, K1.H]
  - fit: [PIN.S, K2.H]
  - against: [K1.bottom, FK.top]
tasks:
  - move: {object: DOOR, by: {rotate: {axis: [0, 0, 1], angle: -360, about: [0, 0, 0]}}}
  - move: {object: DOOR, by: {rotate: {axis: [0, 0, 1], angle: -110, about: [0, 0, 0]}}}
  - move: {object: DOOR, by: {rotate: {axis: [0, 0, 1], angle: -2, about: [0, 0, 0]}}}
