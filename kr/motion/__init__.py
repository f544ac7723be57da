"""Task-level motion: the drivers, REL-ESTABLISH, feasibility and the range of motion (paper sections 5, 6, 8).

- :mod:`~kr.motion.drivers` -- :func:`run_task`: move, establish-against, insert, break,
  done completely or refused with nothing changed.
- :mod:`~kr.motion.establish` -- the minimal motion that makes a relation hold.
- :mod:`~kr.motion.feasibility` -- whether a body can make a motion, and which share.
- :mod:`~kr.motion.ranges` -- :func:`~kr.motion.ranges.ranges`: the range of motion (paper
  8.4), each freedom's stops; with :mod:`~kr.motion.freedoms` (the freedoms named),
  :mod:`~kr.motion.range_limits` (relation ends in closed form) and
  :mod:`~kr.motion.range_sweep` (the bodies met on the way).
"""
