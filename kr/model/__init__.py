"""The assembly file (docs/format.md): read and validated into a model, and written back.

The model:

- :mod:`~kr.model.assembly` -- :class:`AssemblyModel` (its ``unsolved`` objects, whose
  pose is rough or unknown), :class:`ObjectModel` (its ``pose_state``),
  :class:`Relation`; the format's words, :data:`POSE_STATES` and :data:`FORMAT_VERSIONS`.
- :mod:`~kr.model.pose_states` -- :func:`marking_refusal`: which objects may have a rough
  or unknown pose, and why not.
- :mod:`~kr.model.tasks` -- :class:`Task` and one class per operation:
  :class:`EstablishAgainst`, :class:`Insert`, :class:`Move`, :class:`Break`, :class:`Screw`.
- :mod:`~kr.model.poses` -- poses and motions in their written form, and their matrices.
- :mod:`~kr.model.values` -- value equality for the frozen model classes.

Reading, one job a module, each returning what it read:

- :mod:`~kr.model.loader` -- :func:`load_assembly`, :func:`parse_assembly` (with
  ``relations_must_hold=False``, the solver's lenient load), :func:`parse_task` (one
  task against an existing model's names).
- :mod:`~kr.model.readers` -- the value readers (numbers, vectors, flags, names, poses,
  matrices, rotations), collecting problems with their marks.
- :mod:`~kr.model.objects` -- objects and features; :mod:`~kr.model.references` -- the
  names relations and tasks refer to; :mod:`~kr.model.relations` -- relations, checked
  in the poses (:func:`relation_misses` asks a model's relation the loader's way;
  :class:`RelationMiss` is the problem of one that moving the bodies can mend);
  :mod:`~kr.model.task_reader` -- tasks.

Writing:

- :mod:`~kr.model.writer` -- a model written back as YAML that loads to an equal model.
- :mod:`~kr.model.pose_patch` -- :func:`replace_poses`: new poses written into the user's own
  text, every other line kept (``kr solve -o``).
- :mod:`~kr.model.files` -- files written whole or not at all.

"""
