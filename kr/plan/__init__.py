"""Assembly sequence planning (``kr plan``): take the finished product apart, then build it in reverse.

The sweep it tests motions with is :mod:`kr.geometry.sweep`.

- :mod:`~kr.plan.scene` -- the product's units, solids and contacts.
- :mod:`~kr.plan.directions` -- the ways a unit may leave, from its relations.
- :mod:`~kr.plan.disassembly` -- the removals, with the blocking relation kept as parts leave.
- :mod:`~kr.plan.program` -- the building steps, where each part waits, their tasks, the exploded file.
- :mod:`~kr.plan.tree` -- the assembly tree.
- :mod:`~kr.plan.check` -- the exploded program carried out and compared with the product.
- :mod:`~kr.plan.planner` -- :func:`~kr.plan.planner.plan` and the plan's measure.
"""
