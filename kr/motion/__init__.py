"""Task-level motion: the drivers, REL-ESTABLISH and feasibility (paper sections 5, 6, 8).

- :mod:`~kr.motion.drivers` -- :func:`run_task`: move, establish-against, insert, break,
  done completely or refused with nothing changed.
- :mod:`~kr.motion.establish` -- the minimal motion that makes a relation hold.
- :mod:`~kr.motion.feasibility` -- whether a body can make a motion, and which share.
"""
