# A shaft in two bearings with a key and an overhung gear (a mechanism of our own),
# assembled from parts lying apart. A stationary housing of two walls (x -45..-35 and
# 35..45) has a bore of radius 11 through each, on the axis y = z = 0 along x, the mouths
# on the inner faces. Each bearing (outer radius 11, bore 5, 10 wide) is pushed into its
# bore from inside; the shaft (radius 5, 120 long) comes from the right through the
# right bearing into the left one; a 4 x 4 key (20 long) slides into the keyway at the
# shaft's right end (a blind slot 25 deep, centred 4 above the axis); the gear (bore 5,
# a 4 x 4 slot over the key, 15 wide) is put onto the shaft and the key (`moving: hole`).
# Derivation (mm; the shaft's tip, its built-in shaft's, is its left end, pointing -x):
#   [0] BRG1 (x -25..-15) into WALL1's bore (mouth x -35) to depth 10: (-20, 0, 0).
#   [1] BRG2 (x 15..25) into WALL2's bore (mouth x 35) to depth 10: (20, 0, 0).
#   [2] the shaft's tip (x 80) into BRG2's bore, whose mouth is its outer face (x 45), to
#       depth 90: the tip to 45 - 90 = -45, (-125, 0, 0); it passes through BRG2 into BRG1.
#   [3] in BRG1's bore already (mouth x -35, tip -45): depth 10, no motion; the fit added.
#   [4] the key's tip (x 90) into the keyway (mouth at the shaft's right end, x 75) to
#       depth 22: (-37, 0, 0); the key (x 53..73) lies wholly inside the longer keyway.
#   [5] the gear (its left face, the mouth of its bore and slot, at x 122.5) onto the
#       shaft's right end (its shaft S2, tip x 75, pointing +x) to depth 20: the mouth to
#       55, (-67.5, 0, 0); its slot passes over the key (the slot is cut out of the gear).
#   [6] the gear's slot on the key's right end (tip x 73, mouth 55): depth 18, no motion.
# Answer: kr run gearbox.yaml -> all seven done; after kr run gearbox.yaml --save saved.yaml:
#   kr dof saved.yaml SHAFT            ->  TL, cv (1, 0, 0)   (two coaxial bearings TLR x & the key TL x)
#   kr dof saved.yaml GEAR             ->  TL, cv (1, 0, 0)   (as the shaft: its bore TLR x & the key TL x)
#   kr dof saved.yaml KEY              ->  TL, cv (1, 0, 0)   (a key in the keyway and in the gear's slot)
#   kr dof saved.yaml SHAFT KEY GEAR   ->  TLR, cv (1, 0, 0), point (0, 0, 0)   (turns, and slides: no shoulders)
#   kr dof saved.yaml BRG1             ->  TLR, cv (1, 0, 0), point (0, 0, 0)   (its bore's fit and the shaft's)
# The cylinders lie along x by exact matrices (local z to +x, or to -x for BRG2): written as
# rpy [0, 90, 0], cos 90 deg = 6e-17 leaves rotation noise in the inserts' motions, and
# kr run --program / --json then record them as a 0-degree turn about a point 3e17 away,
# losing the translation (reported; the printed motions and poses are right).
# Counts: objects=8 relations=0 tasks=7
assembly: gearbox
objects:
  HOUSING:
    stationary: true
    parts:
      WALL1:
        shape: block
        size: [10, 60, 60]
        pose: {xyz: [-40, 0, 0]}
        features:
          B: {kind: hole, at: [5, 0, 0], axis: [1, 0, 0], radius: 11, depth: 10, through: true}
      WALL2:
        shape: block
        size: [10, 60, 60]
        pose: {xyz: [40, 0, 0]}
        features:
          B: {kind: hole, at: [-5, 0, 0], axis: [-1, 0, 0], radius: 11, depth: 10, through: true}
  BRG1:
    shape: cylinder
    radius: 11
    length: 10
    pose: {matrix: [[0, 0, 1, -20], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]]}
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 5, depth: 10, through: true}
  BRG2:
    shape: cylinder
    radius: 11
    length: 10
    pose: {matrix: [[0, 0, -1, 20], [0, 1, 0, 0], [1, 0, 0, 0], [0, 0, 0, 1]]}
    features:
      H: {kind: hole, at: [0, 0, -5], axis: [0, 0, -1], radius: 5, depth: 10, through: true}
  SHAFT:
    shape: cylinder
    radius: 5
    length: 120
    pose: {matrix: [[0, 0, 1, 140], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]]}
    features:
      S2: {kind: shaft, at: [0, 0, 60], axis: [0, 0, 1], radius: 5, length: 120}
      K: {kind: hole, at: [-4, 0, 60], axis: [0, 0, 1], profile: {rect: [4, 4]}, depth: 25}
  KEY:
    shape: block
    size: [20, 4, 4]
    pose: {xyz: [100, 0, 4]}
    features:
      S: {kind: shaft, at: [-10, 0, 0], axis: [-1, 0, 0], profile: {rect: [4, 4]}, length: 20}
      S2: {kind: shaft, at: [10, 0, 0], axis: [1, 0, 0], profile: {rect: [4, 4]}, length: 20}
  GEAR:
    shape: cylinder
    radius: 20
    length: 15
    pose: {matrix: [[0, 0, 1, 130], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]]}
    features:
      H: {kind: hole, at: [0, 0, -7.5], axis: [0, 0, -1], radius: 5, depth: 15, through: true}
      K: {kind: hole, at: [-4, 0, -7.5], axis: [0, 0, -1], profile: {rect: [4, 4]}, depth: 15, through: true}
tasks:
  - insert: {shaft: BRG1.shaft, hole: WALL1.B, depth: 10}
  - insert: {shaft: BRG2.shaft, hole: WALL2.B, depth: 10}
  - insert: {shaft: SHAFT.shaft, hole: BRG2.H, depth: 90}
  - insert: {shaft: SHAFT.shaft, hole: BRG1.H, depth: 10}
  - insert: {shaft: KEY.S, hole: SHAFT.K, depth: 22}
  - insert: {shaft: SHAFT.S2, hole: GEAR.H, depth: 20, moving: hole}
  - insert: {shaft: KEY.S2, hole: GEAR.K, depth: 18, moving: hole}
