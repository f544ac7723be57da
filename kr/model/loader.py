"""Loading an assembly file (docs/format.md) into a model, and one task against a model.

- :func:`load_assembly`, :func:`parse_assembly` -- read a file or text into an
  :class:`~kr.model.assembly.AssemblyModel`; raise :class:`kr.errors.LoadError` with
  every problem in the file, each with its place, in file order (a reference to
  something already reported wrong is not reported again).
- :func:`parse_task` -- one task (text, or data already loaded) read against the names
  of an existing model, exactly as a task in a file is; the typed
  :class:`~kr.model.tasks.Task` or a LoadError with places.

A file is read in one pass, top to bottom: ``format`` (optional; the versions are
:data:`~kr.model.assembly.FORMAT_VERSIONS`), ``assembly`` (its name), ``tolerance``,
``clearance`` (the fits', a length at least 0; default 0), ``objects``
(:mod:`kr.model.objects`), ``relations`` (:mod:`kr.model.relations`, once every object
is known), the objects marked ``pose: solve`` or ``rough: true``
(:func:`~kr.model.pose_states.marking_refusal`, once the relations say which assemblies
are rigid), ``tasks`` (:mod:`kr.model.task_reader`). Each step returns what it read;
the problems gather in one :class:`~kr.model.readers.Reader`.
YAML is read by :func:`marked_yaml.reader.load_document`: safe, one document, no duplicate
keys, alias bombs refused before anything is built; a file that is not UTF-8 is refused
at its first bad byte, and one whose document is not a mapping (nothing, a scalar, a
list) at the document's start.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from kr.errors import LoadError, Problem
from kr.model.assembly import FORMAT_VERSIONS, AssemblyModel
from kr.model.numbers import GAP
from kr.model.objects import ObjectTable, read_objects, relation_entries
from kr.model.pose_states import marking_refusal
from kr.model.readers import Reader, got
from kr.model.references import References
from kr.model.relations import read_relations
from kr.model.task_reader import TaskReader
from kr.model.tasks import Task
from kr.model.values import frozen_array
from marked_yaml import SourceError
from marked_yaml.reader import Document, load_document, mark_of, read_source

__all__ = ["load_assembly", "parse_assembly", "parse_task", "TOP_KEYS", "TASK_FILE"]

#: The keys of an assembly file, in the order the writer writes them.
TOP_KEYS = ("format", "assembly", "tolerance", "clearance", "objects", "relations", "tasks")
#: How a task given as text is named in its marks unless the caller says otherwise.
TASK_FILE = "<task>"


def load_assembly(path: str | Path, *, relations_must_hold: bool = True) -> AssemblyModel:
    """Load and validate the assembly file at ``path`` (``relations_must_hold`` as :func:`parse_assembly`).

    Raises
    ------
    LoadError
        With every problem in the file, each ``FILE:LINE:COL: what is wrong``; also
        for a file that is not UTF-8 text (at its first bad byte).
    OSError
        When the file cannot be read.
    """
    path = Path(path)
    try:
        text = read_source(path)
    except SourceError as err:
        raise LoadError([Problem(None, str(err))]) from err
    return parse_assembly(text, str(path), relations_must_hold=relations_must_hold)


def parse_assembly(text: str, file: str = "<string>", *, relations_must_hold: bool = True) -> AssemblyModel:
    """Parse and validate an assembly file's text; marks name ``file``.

    Every relation must hold in the poses given, but those naming an object whose pose is
    rough or unknown. With ``relations_must_hold`` False (the solver's load) a relation
    that misses is kept in the model like one that holds; every other check is made.

    Raises
    ------
    LoadError
        With every problem found, not only the first; a relation that misses but could
        hold in other poses is a :class:`~kr.model.relations.RelationMiss`.
    """
    return _read_file(_yaml(text, file), file, relations_must_hold)


def parse_task(source: Any, model: AssemblyModel, file: str = TASK_FILE) -> Task:
    """One task, checked against ``model``'s objects, features and tolerance as a task in its file is.

    Parameters
    ----------
    source : str or data
        The task as YAML text (``move: {object: B2, by: {xyz: [5, 0, 0]}}``), placed
        ``FILE:LINE:COL`` in ``file``; or data already loaded (a mapping with one key,
        marked if it came from :mod:`marked_yaml`).
    model : AssemblyModel
        The model (say a knowledge base's ``model``) whose names the task may use; a
        ``break`` of a pair its relations do not join must name existing features or objects.

    Raises
    ------
    LoadError
        Every problem found, each with its place.

    Example
    -------
    >>> model = parse_assembly("assembly: t\\nobjects: {A: {shape: block, size: [1, 1, 1]}}\\n")
    >>> str(parse_task("move: {object: A, by: {xyz: [5, 0, 0]}}", model))
    'move A'
    """
    data, mark = _yaml(source, file) if isinstance(source, str) else (source, mark_of(source))
    reader = Reader(file, model.tolerance)
    known = {frozenset((r.first, r.second)) for r in model.relations}
    task = TaskReader(reader, References.of_model(reader, model), known, model.clearance).task(data, mark)
    if task is None or reader.problems:
        raise LoadError(_in_file_order(reader.problems))
    return task


def _yaml(text: str, file: str) -> Document:
    try:
        return load_document(text, file)
    except SourceError as err:
        raise LoadError([Problem(None, str(err))]) from err


def _read_file(document: Document, file: str, relations_must_hold: bool = True) -> AssemblyModel:
    """The model of a file's loaded document, or a LoadError with every problem in it."""
    reader = Reader(file)
    data = document.value
    top = reader.mapping(data, document.mark, "the assembly file", TOP_KEYS, ("assembly", "objects"))
    if top is None:
        raise LoadError(reader.problems)
    if "format" in top and not _is_format(reader, top["format"], mark_of(top, "format")):
        # Another version's file may mean other things by the same keys: read no further.
        raise LoadError(reader.problems)
    name = reader.title(top["assembly"], mark_of(top, "assembly")) if "assembly" in top else None
    if "tolerance" in top:
        reader.tol = reader.tolerance(top["tolerance"], mark_of(top, "tolerance")) or reader.tol
    clearance = 0.0
    if "clearance" in top:
        clearance = reader.number(top["clearance"], mark_of(top, "clearance"), "the clearance", GAP) or 0.0
    table = read_objects(reader, top["objects"], mark_of(top, "objects")) if "objects" in top else ObjectTable()
    if "relations" in top:
        table.relation_lists.extend(relation_entries(reader, top["relations"], mark_of(top, "relations"), None))
    refs = References(reader, table.features(), failed_objects=table.failed_objects,
                      failed_features=table.failed_features, incomplete=table.incomplete)
    relations, named_pairs = read_relations(reader, table, refs, clearance, must_hold=relations_must_hold)
    # The markings are judged on the models (rigid is known once the relations are read);
    # with problems already found, only when there are markings to judge.
    objects = table.models({r.owner for r in relations}) if table.marked or not reader.problems else {}
    for marked, mark in table.marked.items():
        refusal = marking_refusal(objects, marked,
                                  "pose: solve" if objects[marked].pose_state == "unknown" else "rough: true")
        if refusal is not None:
            reader.problem(mark, refusal)
    tasks: tuple[Task, ...] = ()
    if "tasks" in top:
        known = {frozenset((r.first, r.second)) for r in relations} | named_pairs
        tasks = TaskReader(reader, refs, known, clearance).tasks(top["tasks"], mark_of(top, "tasks"))
    if reader.problems:
        raise LoadError(_in_file_order(reader.problems))
    world = {n: frozen_array(m) for n, m in table.world.items()}
    return AssemblyModel(name or "", reader.tol, objects, relations, tasks, world, file, clearance)


def _is_format(reader: Reader, value: Any, mark: Any) -> bool:
    """Is ``value`` a format version this kr reads? (A problem if not.)"""
    if type(value) is int and value in FORMAT_VERSIONS:
        return True
    versions = " or ".join(str(v) for v in FORMAT_VERSIONS)
    which = "the only version" if len(FORMAT_VERSIONS) == 1 else "the versions"
    reader.problem(mark, f"expected format {versions} ({which} this kr reads), got {got(value)}")
    return False


def _in_file_order(problems: list[Problem]) -> list[Problem]:
    """The problems in file order; those without a line first."""
    return sorted(problems, key=lambda p: (getattr(p.mark, "line", 0), getattr(p.mark, "column", 0)))
