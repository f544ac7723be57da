# A piston engine (a mechanism of our own): slider-crank at top dead centre.
# ENGINE (stationary) has the bore (axis z) and the main bearing (axis y). The PISTON
# fits the bore, its crown flush with the deck; its wrist pin (a shaft feature along -y)
# carries the connecting rod's small end; the rod's big end sits on the crank pin of the
# CRANK web, whose journal turns in the main bearing. Axes in the world:
#   bore x = 0, y = 0 (z);  wrist pin x = 0, z = 100 (y);  crank pin x = 0, z = 40 (y);
#   journal x = 0, z = 15 (y).
# Answer (no one body can move: the mechanism moves only as a whole, which no single
# constraint on a rigid set can say):
#   kr dof piston.yaml PISTON             ->  FIX   (TLR z & TLR y)
#   kr dof piston.yaml ROD                ->  TL, cv (0, 1, 0)   (two parallel, offset pins)
#   kr dof piston.yaml CRANK              ->  TL, cv (0, 1, 0)   (crank pin and journal)
#   kr dof piston.yaml ROD CRANK          ->  TL, cv (0, 1, 0)   (wrist pin and journal)
#   kr dof piston.yaml PISTON ROD CRANK   ->  FIX   (bore z & journal y)
#   kr dof piston.yaml ENGINE             ->  STATIONARY
# The paper's rule 4 says TLR for ROD, CRANK and ROD+CRANK (it ignores the offset).
# Counts: objects=4 relations=4 tasks=0
assembly: piston
objects:
  ENGINE:
    shape: block
    size: [100, 80, 160]
    pose: {xyz: [0, 0, 40]}
    stationary: true
    features:
      bore: {kind: hole, at: [0, 0, 80], axis: [0, 0, 1], radius: 20, depth: 100}
      main: {kind: hole, at: [0, 20, -25], axis: [0, -1, 0], radius: 10, depth: 20}
  PISTON:
    shape: cylinder
    radius: 20
    length: 30
    pose: {xyz: [0, 0, 105]}
    features:
      pin: {kind: shaft, at: [0, -10, -5], axis: [0, -1, 0], radius: 5, length: 20}
  ROD:
    shape: block
    size: [16, 10, 80]
    pose: {xyz: [0, 0, 70]}
    features:
      small: {kind: hole, at: [0, 5, 30], axis: [0, 1, 0], radius: 5, depth: 10, through: true}
      big: {kind: hole, at: [0, 5, -30], axis: [0, 1, 0], radius: 6, depth: 10, through: true}
  CRANK:
    shape: block
    size: [20, 10, 45]
    pose: {xyz: [0, 10, 27.5]}
    features:
      pin: {kind: shaft, at: [0, -15, 12.5], axis: [0, -1, 0], radius: 6, length: 12}
      journal: {kind: shaft, at: [0, 20, -12.5], axis: [0, 1, 0], radius: 10, length: 25}
relations:
  - fit: [PISTON.shaft, ENGINE.bore]
  - fit: [PISTON.pin, ROD.small]
  - fit: [CRANK.pin, ROD.big]
  - fit: [CRANK.journal, ENGINE.main]
