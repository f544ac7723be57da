"""A knowledge base in other forms: graph formats, URDF, drawings.

- :mod:`~kr.io.export` -- the semantic network or the contact graph as GraphML, DOT or
  JSON; the assembly as a URDF kinematic tree.
- :mod:`~kr.io.plot` -- orthographic drawings as PNG or SVG.
- :mod:`~kr.io.urdf` -- URDF robots imported as assembly files (``kr import``).
"""
