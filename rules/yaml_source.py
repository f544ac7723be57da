"""YAML loaded safely, with the place of every value kept for error messages.

- :class:`Mark` -- a place in a file: ``FILE:LINE:COL`` (1-based).
- :class:`MarkedDict`, :class:`MarkedList` -- a ``dict`` / ``list`` that also knows where
  it, each key and each value came from.
- :func:`load_yaml`, :func:`load_yaml_file` -- parse one document with PyYAML's safe
  (C, where available) parser; refuse duplicate keys (a user's value would be silently
  lost) and alias bombs ("billion laughs": the expanded size is computed on the node
  graph before anything is built, so refusal is quick).
- :func:`mark_of` -- the mark of a value inside a marked container, or of the container.

Domain-free: the rule loader and the assembly loader both use it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from rules.errors import SourceError

__all__ = ["Mark", "MarkedDict", "MarkedList", "load_yaml", "load_yaml_file", "mark_of", "MAX_EXPANSION"]

_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

#: A document may expand (aliases followed) to at most this many nodes beyond its own.
MAX_EXPANSION = 100_000


@dataclass(frozen=True)
class Mark:
    """A place in a source file; printed as ``FILE:LINE:COL`` with 1-based line and column."""

    file: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"

    @classmethod
    def of(cls, node: yaml.Node | yaml.error.Mark, file: str) -> Mark:
        mark = node.start_mark if isinstance(node, yaml.Node) else node
        return cls(file, mark.line + 1, mark.column + 1)


class MarkedDict(dict):
    """A mapping from YAML that remembers its own mark and those of its keys and values."""

    __slots__ = ("mark", "key_marks", "value_marks")

    def __init__(self, mark: Mark) -> None:
        super().__init__()
        self.mark = mark
        self.key_marks: dict[Any, Mark] = {}
        self.value_marks: dict[Any, Mark] = {}


class MarkedList(list):
    """A sequence from YAML that remembers its own mark and those of its items."""

    __slots__ = ("mark", "item_marks")

    def __init__(self, mark: Mark) -> None:
        super().__init__()
        self.mark = mark
        self.item_marks: list[Mark] = []


def mark_of(container: Any, key: Any = None, *, of_key: bool = False) -> Mark | None:
    """The mark of ``container[key]`` (or of the key itself), or of ``container`` when key is None."""
    if key is None:
        return getattr(container, "mark", None)
    if isinstance(container, MarkedDict):
        table = container.key_marks if of_key else container.value_marks
        return table.get(key, container.mark)
    if isinstance(container, MarkedList) and isinstance(key, int) and 0 <= key < len(container.item_marks):
        return container.item_marks[key]
    return getattr(container, "mark", None)


def load_yaml_file(path: str | Path, *, max_expansion: int = MAX_EXPANSION) -> Any:
    """Load the YAML file at ``path``; marks name the path as given."""
    path = Path(path)
    text = path.read_text(encoding="utf-8")
    return load_yaml(text, str(path), max_expansion=max_expansion)


def load_yaml(text: str, file: str = "<string>", *, max_expansion: int = MAX_EXPANSION) -> Any:
    """Parse one YAML document from ``text`` into plain values in marked containers.

    Raises
    ------
    SourceError
        On a syntax error, more than one document, a duplicate key, a non-scalar key,
        a recursive alias, or aliases that expand past ``max_expansion`` nodes.
    """
    loader = _Loader(text)
    try:
        node = loader.get_single_node()
    except yaml.MarkedYAMLError as err:
        place = Mark.of(err.problem_mark, file) if err.problem_mark is not None else file
        raise SourceError(f"{place}: invalid YAML: {err.problem or err}") from err
    except yaml.YAMLError as err:
        raise SourceError(f"{file}: invalid YAML: {err}") from err
    finally:
        loader.dispose()
    if node is None:
        return None
    _check_expansion(node, file, max_expansion)
    return _Builder(loader, file).build(node)


def _check_expansion(root: yaml.Node, file: str, max_expansion: int) -> None:
    # Sizes are computed once per distinct node, so an alias bomb is measured in time
    # linear in the text, not in its expansion.
    sizes: dict[int, int] = {}
    active: set[int] = set()
    distinct = 0

    def size(node: yaml.Node) -> int:
        nonlocal distinct
        key = id(node)
        if key in sizes:
            return sizes[key]
        if key in active:
            raise SourceError(f"{Mark.of(node, file)}: a recursive alias refers to its own anchor")
        distinct += 1
        if isinstance(node, yaml.ScalarNode):
            sizes[key] = 1
            return 1
        active.add(key)
        if isinstance(node, yaml.MappingNode):
            total = 1 + sum(size(k) + size(v) for k, v in node.value)
        else:
            total = 1 + sum(size(item) for item in node.value)
        active.discard(key)
        sizes[key] = total
        return total

    expanded = size(root)
    if expanded - distinct > max_expansion:
        raise SourceError(
            f"{Mark.of(root, file)}: aliases expand this document to {expanded} nodes "
            f"(at most {max_expansion} more than its {distinct} written ones allowed)"
        )


class _Builder:
    """Builds plain values from a node graph, scalars through PyYAML's safe constructor."""

    def __init__(self, loader: Any, file: str) -> None:
        self.constructor = yaml.constructor.SafeConstructor()
        self.file = file

    def build(self, node: yaml.Node) -> Any:
        if isinstance(node, yaml.ScalarNode):
            try:
                return self.constructor.construct_object(node)
            except yaml.constructor.ConstructorError as err:
                raise SourceError(f"{Mark.of(node, self.file)}: {err.problem}") from err
        if isinstance(node, yaml.SequenceNode):
            items = MarkedList(Mark.of(node, self.file))
            for child in node.value:
                items.append(self.build(child))
                items.item_marks.append(Mark.of(child, self.file))
            return items
        return self._build_mapping(node)

    def _build_mapping(self, node: yaml.MappingNode) -> MarkedDict:
        try:
            self.constructor.flatten_mapping(node)
        except yaml.constructor.ConstructorError as err:
            raise SourceError(f"{Mark.of(node, self.file)}: {err.problem}") from err
        mapping = MarkedDict(Mark.of(node, self.file))
        for key_node, value_node in node.value:
            if not isinstance(key_node, yaml.ScalarNode):
                raise SourceError(f"{Mark.of(key_node, self.file)}: a mapping key must be a plain value")
            key = self.build(key_node)
            key_mark = Mark.of(key_node, self.file)
            if key in mapping:
                first = mapping.key_marks[key]
                raise SourceError(f"{key_mark}: duplicate key {key!r} (first given at {first})")
            mapping[key] = self.build(value_node)
            mapping.key_marks[key] = key_mark
            mapping.value_marks[key] = Mark.of(value_node, self.file)
        return mapping
