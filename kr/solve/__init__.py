"""Poses from relations (``kr solve``): place what has no pose, move what is off, name what clashes.

- :mod:`~kr.solve.units` -- the rigid groups the solver moves, and how much of each pose is known.
- :mod:`~kr.solve.loop_errors` -- each relation's loop error as a vector, in tolerances.
- :mod:`~kr.solve.least_motion` -- least-motion (minimum-norm Gauss-Newton) steps over several units.
- :mod:`~kr.solve.solver` -- :func:`~kr.solve.solver.solve`: outward from the anchors, loops
  closed, clashes cut down to a smallest set.
"""
