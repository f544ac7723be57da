"""Geometry with no knowledge of frames or rules: numbers, transforms, shapes, contacts.

- :mod:`~kr.geometry.tolerance` -- the one tolerance policy (linear and angular) and
  every threshold the package compares against; the predicates that use it.
- :mod:`~kr.geometry.transforms` -- 4x4 rigid transforms, rotations, screws.
- :mod:`~kr.geometry.vec3` -- plain arithmetic on one 3-vector (numpy is for batches).
- :mod:`~kr.geometry.formatting` -- the one formatter for printed and written numbers.
- :mod:`~kr.geometry.features` -- faces, holes and shafts and their frames on a body.
- :mod:`~kr.geometry.relation_check` -- whether an against, fit or thread holds.
- :mod:`~kr.geometry.overlap` -- the least in-plane shift that makes two faces overlap.
- :mod:`~kr.geometry.collision` -- whether two solids interpenetrate.
- :mod:`~kr.geometry.sweep` -- which solids a translating set meets, and where first.
"""
