# A foil 0.003 thick over a corner of a wide flat block, lying on a post (a case of our
# own for kr plan). The foil stops the block lifting, so the block is built first, coming
# down from some 33 above its place; the foil waits clear of that path, above where the
# block waited: some 60 above its post. kr run sweeps a motion of the foil in steps of half
# its smallest half-extent, 0.00075, at most 65,536 of them: 49.152 at most in one motion.
# So the plan brings the foil down in two equal shares: a move, then establish-against for
# the last. (Most of the way is far from every body, which kr run's sweep skips.)
assembly: foil
objects:
  STAND: {shape: block, size: [10, 10, 10], pose: {xyz: [0, 0, -5]}, stationary: true}
  FLAT: {shape: block, size: [40, 40, 4], pose: {xyz: [0, 0, 2]}}
  POST: {shape: block, size: [2, 2, 0.5], pose: {xyz: [22, 22, 4.25]}, stationary: true}
  FOIL: {shape: block, size: [4, 4, 0.003], pose: {xyz: [21, 21, 4.5015]}}
relations:
  - against: [FLAT.bottom, STAND.top]
  - against: [FOIL.bottom, POST.top]
