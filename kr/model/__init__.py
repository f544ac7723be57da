"""The assembly file: read and validated into a model, and written back.

- :mod:`~kr.model.assembly_file` -- :func:`load_assembly`, :func:`parse_assembly`,
  :func:`parse_task`; the model classes (assembly, object, relation, task).
- :mod:`~kr.model.writer` -- a model written back as YAML that loads to an equal model.
"""
