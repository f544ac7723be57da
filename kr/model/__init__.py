"""The assembly file (docs/format.md): read and validated into a model, and written back.

The model:

- :mod:`~kr.model.assembly` -- :class:`AssemblyModel`, :class:`ObjectModel`,
  :class:`Relation`; the format's words and :data:`FORMAT_VERSIONS`.
- :mod:`~kr.model.tasks` -- :class:`Task` and one class per operation:
  :class:`EstablishAgainst`, :class:`Insert`, :class:`Move`, :class:`Break`, :class:`Screw`.
- :mod:`~kr.model.poses` -- poses and motions in their written form, and their matrices.
- :mod:`~kr.model.values` -- value equality for the frozen model classes.

Reading, one job a module, each returning what it read:

- :mod:`~kr.model.loader` -- :func:`load_assembly`, :func:`parse_assembly`,
  :func:`parse_task` (one task against an existing model's names).
- :mod:`~kr.model.readers` -- the value readers (numbers, vectors, flags, names, poses,
  matrices, rotations), collecting problems with their marks.
- :mod:`~kr.model.objects` -- objects and features; :mod:`~kr.model.references` -- the
  names relations and tasks refer to; :mod:`~kr.model.relations` -- relations, checked
  in the poses; :mod:`~kr.model.task_reader` -- tasks.

Writing:

- :mod:`~kr.model.writer` -- a model written back as YAML that loads to an equal model.

"""
