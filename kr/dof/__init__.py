"""Degrees of freedom: constraints, their simplification by a rule set, the exact reference.

- :mod:`~kr.dof.constraints` -- the constraint codes of paper Fig. 3 and :class:`Constraint`.
- :mod:`~kr.dof.twists` -- the exact answer: each code's allowed twists, intersected.
- :mod:`~kr.dof.rule_functions` -- the geometric functions rule files may call.
- :mod:`~kr.dof.simplify` -- a body's constraints simplified by a rule set.
- :mod:`~kr.dof.explain` -- why: the relations that add nothing and who forbids each freedom,
  by the exact reference.
- :mod:`~kr.dof.shortcuts` -- the runs a set's absorbing rules make needless (a body
  declared STATIONARY, or already FIX, is answered before a fact is asserted).
- :mod:`~kr.dof.rule_check` -- a rule set compared with the exact reference on generated
  cases, near the origin and far from it (``kr rules check``).
"""
