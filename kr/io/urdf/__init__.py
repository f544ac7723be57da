"""URDF robots imported as assembly files (``kr import``).

- :mod:`~kr.io.urdf.xml_tree` -- the XML read with expat: elements with their places, no
  DTD, no entities, a bounded size.
- :mod:`~kr.io.urdf.robot` -- the robot read and checked: links, joints, one tree.
- :mod:`~kr.io.urdf.convert` -- the robot as an assembly file: objects, ``joint``
  relations, poses at the joints' zeros; :func:`~kr.io.urdf.convert.import_urdf` does it all.
"""
