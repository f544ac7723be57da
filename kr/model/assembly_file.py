"""The names importers outside :mod:`kr.model` still take from here; new code imports their homes.

- :class:`~kr.model.assembly.AssemblyModel`, :class:`~kr.model.assembly.ObjectModel`,
  :class:`~kr.model.assembly.Relation` -- :mod:`kr.model.assembly`.
- :class:`~kr.model.tasks.Task` -- :mod:`kr.model.tasks` (one class per operation there).
- :func:`~kr.model.loader.load_assembly`, :func:`~kr.model.loader.parse_assembly` --
  :mod:`kr.model.loader`.
"""

from __future__ import annotations

from kr.model.assembly import AssemblyModel, ObjectModel, Relation
from kr.model.loader import load_assembly, parse_assembly
from kr.model.tasks import Task

__all__ = ["AssemblyModel", "ObjectModel", "Relation", "Task", "load_assembly", "parse_assembly"]
