"""The assembly knowledge base, built on :mod:`frames` and :mod:`rules`: the public map.

A script imports what it needs from here; each name is loaded on first use, so
``import kr`` costs nothing until then (run from the repository root):

>>> import kr
>>> kb = kr.KnowledgeBase.load("examples/fig05.yaml")
>>> kb.dof("B2").result.code
'TL'
>>> task = kr.parse_task("{move: {object: B2, by: {xyz: [1, 0, 0]}}}", kb.model)
>>> kr.run_task(kb, task).status
'done'

The subpackages, lowest layer first (each imports only those above it in this list;
``tests/test_layout.py`` holds the code to it):

- :mod:`kr.geometry` -- tolerance, transforms, features, relation checks, collisions.
- :mod:`kr.dof` -- constraints, simplification with a rule set, the exact reference.
- :mod:`kr.model` -- the assembly file: reader, model classes, writer.
- :mod:`kr.search` -- attached groups, cooperative order, graph-to-tree.
- :mod:`kr.kb` -- the knowledge base: generic frames, demons, queries.
- :mod:`kr.motion` -- the task drivers, REL-ESTABLISH, feasibility.
- :mod:`kr.io` -- export (GraphML, DOT, JSON, URDF) and drawings.
- :mod:`kr.errors` -- every error the package raises, under :class:`KRError`.
"""

from __future__ import annotations

import importlib
from typing import Any

#: Public name -> the module that defines it.
_PUBLIC: dict[str, str] = {
    # errors
    "KRError": "kr.errors",
    "LoadError": "kr.errors",
    "RefusedError": "kr.errors",
    "RelationError": "kr.errors",
    # geometry
    "Tolerance": "kr.geometry.tolerance",
    "DEFAULT_TOLERANCE": "kr.geometry.tolerance",
    "transform_from_xyz_rpy": "kr.geometry.transforms",
    "check_transform": "kr.geometry.transforms",
    "transform_points": "kr.geometry.transforms",
    "solids_from_model": "kr.geometry.collision",
    "penetration": "kr.geometry.collision",
    "colliding_pairs": "kr.geometry.collision",
    "Hole": "kr.geometry.holes",
    # dof
    "Constraint": "kr.dof.constraints",
    "CODES": "kr.dof.constraints",
    "simplify": "kr.dof.simplify",
    "exact_simplify": "kr.dof.twists",
    "exact_basis": "kr.dof.twists",
    "constraint_from_twists": "kr.dof.twists",
    # model
    "AssemblyModel": "kr.model.assembly",
    "ObjectModel": "kr.model.assembly",
    "Relation": "kr.model.assembly",
    "Task": "kr.model.tasks",
    "EstablishAgainst": "kr.model.tasks",
    "Insert": "kr.model.tasks",
    "Move": "kr.model.tasks",
    "Break": "kr.model.tasks",
    "Screw": "kr.model.tasks",
    "load_assembly": "kr.model.loader",
    "parse_assembly": "kr.model.loader",
    "parse_task": "kr.model.loader",
    "dump_assembly": "kr.model.writer",
    "write_assembly": "kr.model.writer",
    "write_text_atomically": "kr.model.files",
    "write_bytes_atomically": "kr.model.files",
    # knowledge base and searches
    "KnowledgeBase": "kr.kb.knowledge_base",
    "DofAnswer": "kr.kb.dof_query",
    "attached_groups": "kr.search.groups",
    "cooperative_order": "kr.search.cooperative",
    "contact_tree": "kr.search.contact_tree",
    "attached_group": "kr.search.groups",
    "contracted_graph": "kr.search.groups",
    "breadth_first_groups": "kr.search.cooperative",
    # motion
    "run_task": "kr.motion.drivers",
    "Outcome": "kr.motion.drivers",
    "Motion": "kr.motion.drivers",
    "is_feasible": "kr.motion.feasibility",
    "split_motion": "kr.motion.feasibility",
    "is_path_feasible": "kr.motion.feasibility",
    "split_path": "kr.motion.feasibility",
    "twist_residual": "kr.motion.feasibility",
    "loop_error": "kr.motion.establish",
    "insert_motion": "kr.motion.establish",
    "against_motion": "kr.motion.establish",
    "depth_range": "kr.geometry.relation_check",
    "check_relation": "kr.geometry.relation_check",
    # io
    "export_text": "kr.io.export",
}

__all__ = sorted(_PUBLIC)


def __getattr__(name: str) -> Any:
    module = _PUBLIC.get(name)
    if module is None:
        raise AttributeError(f"module 'kr' has no attribute {name!r}")
    source_name = "DEFAULT" if name == "DEFAULT_TOLERANCE" else name
    value = getattr(importlib.import_module(module), source_name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_PUBLIC))
