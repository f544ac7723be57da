"""YAML loaded safely, with the place of every value kept for error messages.

- :class:`Mark` -- a place in a file: ``FILE:LINE:COL`` (1-based).
- :class:`MarkedDict`, :class:`MarkedList` -- a ``dict`` / ``list`` that also knows where
  it, each key and each value came from.
- :func:`load_document` -- the same, with the mark of the document's value (a scalar's
  too, and ``1:1`` for a file that holds no document), so that a file which is not a
  mapping is still refused at a place.
- :func:`load_yaml`, :func:`load_yaml_file` -- parse one document with PyYAML's safe
  (C, where available) parser and build plain values from its event stream; refuse
  duplicate keys (a user's value would be silently lost), alias bombs ("billion
  laughs": an alias shares the value it names, and the size the document would have
  expanded is counted as it is read, so refusal is quick) and nesting deeper than
  :data:`MAX_DEPTH` (libyaml's own composer recurses in C and crashes the process on a
  few thousand ``[``; the event parser does not).
- :func:`mark_of` -- the mark of a value inside a marked container, or of the container.
- :func:`read_source` -- a file's UTF-8 text, or a :class:`~marked_yaml.errors.SourceError`
  placed at the first bad byte's ``FILE:LINE:COL``; :func:`decode_source` the same for
  bytes in hand. Both loaders read files through it.

Values quoted in messages (a duplicate key, a bad scalar, a tag) are cut short by
:func:`marked_yaml.excerpt.excerpt`.

Merge keys (``<<: *base``) work as in YAML 1.1: keys written in the mapping win over
merged ones, and of several merged mappings the earlier wins.

Domain-free: the rule loader and the assembly loader both use it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, NamedTuple

import yaml

from marked_yaml.errors import SourceError
from marked_yaml.excerpt import excerpt, shorten

__all__ = [
    "Mark",
    "MarkedDict",
    "MarkedList",
    "Document",
    "load_document",
    "load_yaml",
    "load_yaml_file",
    "read_source",
    "decode_source",
    "mark_of",
    "MAX_EXPANSION",
    "MAX_DEPTH",
]

_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

_STR = "tag:yaml.org,2002:str"
_SEQ = "tag:yaml.org,2002:seq"
_MAP = "tag:yaml.org,2002:map"
_MERGE = "tag:yaml.org,2002:merge"

#: A document may expand (aliases followed) to at most this many nodes beyond its own.
MAX_EXPANSION = 100_000

#: Collections may nest at most this deep.
MAX_DEPTH = 200

# How much of a problem PyYAML words itself (it may quote a token of the file) is kept.
_PROBLEM = 200


class Mark(NamedTuple):
    """A place in a source file; printed as ``FILE:LINE:COL`` with 1-based line and column.

    A named tuple: one is made for every value of a file, and a tuple is made fastest.
    """

    file: str
    line: int
    column: int

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}"

    @classmethod
    def of(cls, node: Any, file: str) -> Mark:
        """The mark of a PyYAML node, event or (0-based) mark, in ``file``."""
        mark = getattr(node, "start_mark", node)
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


class Document(NamedTuple):
    """One YAML document read: its ``value`` and the ``mark`` of where that value starts."""

    value: Any
    mark: Mark


def load_yaml_file(
    path: str | Path, *, max_expansion: int = MAX_EXPANSION, max_depth: int = MAX_DEPTH
) -> Any:
    """Load the YAML file at ``path``; marks name the path as given."""
    path = Path(path)
    return load_yaml(read_source(path), str(path), max_expansion=max_expansion, max_depth=max_depth)


def read_source(path: str | Path) -> str:
    """The UTF-8 text of the file at ``path``; a byte that is not UTF-8 is refused at its place.

    Raises
    ------
    SourceError
        ``FILE:LINE:COL: expected UTF-8 text, got byte 0xff (byte offset N)`` for the
        first bad byte: its line, and its column counted in characters.
    OSError
        When the file cannot be read.
    """
    return decode_source(Path(path).read_bytes(), str(path))


def decode_source(data: bytes, file: str) -> str:
    r"""``data`` as UTF-8 text; a bad byte is a :class:`SourceError` at its ``FILE:LINE:COL``.

    Example
    -------
    >>> decode_source(b"a: 1\nb: \xff\n", "f.yaml")
    Traceback (most recent call last):
    ...
    marked_yaml.errors.SourceError: f.yaml:2:4: expected UTF-8 text, got byte 0xff (byte offset 8)
    """
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as err:
        before = data[: err.start]
        line = before.count(b"\n") + 1
        column = len(before[before.rfind(b"\n") + 1:].decode("utf-8", "replace")) + 1
        raise SourceError(f"{file}:{line}:{column}: expected UTF-8 text, "
                          f"got byte 0x{data[err.start]:02x} (byte offset {err.start})") from err


def load_yaml(
    text: str, file: str = "<string>", *, max_expansion: int = MAX_EXPANSION, max_depth: int = MAX_DEPTH
) -> Any:
    """Parse one YAML document from ``text`` into plain values in marked containers.

    The value of :func:`load_document`; None for a text that holds no document.

    Raises
    ------
    SourceError
        On a syntax error, more than one document, a duplicate key, a non-scalar key,
        an unknown tag or alias, a recursive alias, aliases that expand past
        ``max_expansion`` nodes, or collections nested deeper than ``max_depth``.

    Example
    -------
    >>> data = load_yaml("a: 1\\nb: [x, y]\\n", "f.yaml")
    >>> data["b"], str(mark_of(data, "b")), str(mark_of(data["b"], 1))
    (['x', 'y'], 'f.yaml:2:4', 'f.yaml:2:8')
    """
    return load_document(text, file, max_expansion=max_expansion, max_depth=max_depth).value


def load_document(
    text: str, file: str = "<string>", *, max_expansion: int = MAX_EXPANSION, max_depth: int = MAX_DEPTH
) -> Document:
    """One YAML document of ``text`` and the mark of its value: where it starts, ``FILE:1:1``
    for a text with no document (empty, blank, or comments only).

    Raises
    ------
    SourceError
        As :func:`load_yaml`.

    Example
    -------
    >>> load_document("# a comment\\n  just text\\n", "f.yaml")
    Document(value='just text', mark=Mark(file='f.yaml', line=2, column=3))
    """
    loader = _Loader(text)
    try:
        return _Builder(loader, file, max_expansion, max_depth).document()
    except yaml.MarkedYAMLError as err:
        place = Mark.of(err.problem_mark, file) if err.problem_mark is not None else Mark(file, 1, 1)
        raise SourceError(f"{place}: invalid YAML: {shorten(str(err.problem or err), _PROBLEM)}") from err
    except yaml.reader.ReaderError as err:
        position = err.position
        if _Loader is not yaml.SafeLoader:  # libyaml counts bytes of the UTF-8 text
            position = len(text.encode("utf-8")[:position].decode("utf-8", "ignore"))
        line = text.count("\n", 0, position) + 1
        column = position - text.rfind("\n", 0, position)
        character = chr(err.character) if isinstance(err.character, int) else err.character
        raise SourceError(f"{file}:{line}:{column}: invalid YAML: the character {character!r} is not allowed") from err
    except yaml.YAMLError as err:
        raise SourceError(f"{Mark(file, 1, 1)}: invalid YAML: {shorten(str(err), _PROBLEM)}") from err
    finally:
        loader.dispose()


class _Open:
    """A collection being read: its value, expanded size, and for a mapping the pending key."""

    __slots__ = ("value", "size", "anchor", "key", "key_mark", "has_key", "merges", "merge_mark")

    def __init__(self, value: Any, anchor: str | None) -> None:
        self.value = value
        self.size = 1
        self.anchor = anchor
        self.key: Any = None
        self.key_mark: Mark | None = None
        self.has_key = False
        self.merges: list[MarkedDict] = []
        self.merge_mark: Mark | None = None


class _Builder:
    """Builds plain values from the parser's events, without recursion."""

    def __init__(self, loader: Any, file: str, max_expansion: int, max_depth: int) -> None:
        self.loader = loader
        self.file = file
        self.max_expansion = max_expansion
        self.max_depth = max_depth
        self.constructor = yaml.constructor.SafeConstructor()
        self.anchors: dict[str, tuple[Any, int] | None] = {}  # None: still open (recursive if used)
        self.tags: dict[tuple[str, Any], str] = {}  # (text, implicit) -> resolved tag
        self.extra = 0  # nodes added by following aliases
        # Plain (unquoted, untagged) scalars already read: their text -> their value.
        self.plain: dict[str, Any] = {}

    def fail(self, event: Any, message: str) -> SourceError:
        return SourceError(f"{Mark.of(event, self.file)}: {message}")

    def document(self) -> Document:
        loader = self.loader
        loader.get_event()  # stream start
        if loader.check_event(yaml.StreamEndEvent):
            return Document(None, Mark(self.file, 1, 1))
        loader.get_event()  # document start
        mark = Mark.of(loader.peek_event(), self.file)
        value = self.value()
        loader.get_event()  # document end
        if not loader.check_event(yaml.StreamEndEvent):
            raise self.fail(loader.peek_event(), "expected a single YAML document, got another")
        return Document(value, mark)

    def value(self) -> Any:
        stack: list[_Open] = []
        get = self.loader.get_event
        file = self.file
        new = tuple.__new__  # a Mark per scalar: skip the named tuple's Python-level __new__
        plain = self.plain
        scalar_event, alias_event = yaml.ScalarEvent, yaml.AliasEvent
        top: _Open | None = None  # stack[-1]
        while True:
            event = get()
            kind = type(event)
            if kind is scalar_event:
                start = event.start_mark
                mark = new(Mark, (file, start.line + 1, start.column + 1))
                # A plain scalar seen before is the value it was then (ints, floats and
                # names repeat all through a file): no resolving, no constructing.
                value = plain.get(event.value, _UNSEEN) if event.implicit[0] and event.tag is None else _UNSEEN
                if value is _UNSEEN or event.anchor is not None:
                    value = self.scalar(event)
                if top is None:
                    return "<<" if value is _MergeKey else value
                container = top.value
                top.size += 1
                # The common cases inline (an item of a list, a plain key, a plain
                # value under a new key); the rest as :meth:`add`.
                if type(container) is MarkedList and value is not _MergeKey:
                    container.append(value)
                    container.item_marks.append(mark)
                    continue
                if type(container) is MarkedDict and value is not _MergeKey:
                    if not top.has_key:
                        top.key, top.key_mark, top.has_key = value, mark, True
                        continue
                    key = top.key
                    if key is not _MergeKey and key not in container:
                        top.has_key = False
                        container[key] = value
                        container.key_marks[key] = top.key_mark  # type: ignore[assignment]
                        container.value_marks[key] = mark
                        continue
                top.size -= 1
                self.add(top, value, 1, mark)
                continue
            if kind is alias_event:
                value, size = self.alias(event)
                mark = Mark.of(event, self.file)
            elif kind is yaml.SequenceStartEvent or kind is yaml.MappingStartEvent:
                if top is not None and isinstance(top.value, MarkedDict) and not top.has_key:
                    raise self.fail(event, "a mapping key must be a plain value")
                if len(stack) >= self.max_depth:
                    raise self.fail(event, f"collections nest deeper than {self.max_depth} levels")
                is_seq = kind is yaml.SequenceStartEvent
                if event.tag not in (None, "!", _SEQ if is_seq else _MAP):
                    raise self.fail(event, f"unsupported tag {excerpt(event.tag)}")
                start = event.start_mark
                mark = new(Mark, (file, start.line + 1, start.column + 1))
                top = _Open(MarkedList(mark) if is_seq else MarkedDict(mark), event.anchor)
                if event.anchor is not None:
                    self.anchors[event.anchor] = None
                stack.append(top)
                continue
            else:  # the end of a collection
                closed = stack.pop()
                top = stack[-1] if stack else None
                if closed.merges:
                    self.merge(closed)
                value, size, mark = closed.value, closed.size, closed.value.mark
                if closed.anchor is not None:
                    self.anchors[closed.anchor] = (value, size)
            if top is None:
                return "<<" if value is _MergeKey else value
            self.add(top, value, size, mark)

    def add(self, parent: _Open, value: Any, size: int, mark: Mark) -> None:
        parent.size += size
        container = parent.value
        is_key = isinstance(container, MarkedDict) and not parent.has_key
        if value is _MergeKey and not is_key:
            value = "<<"
        if isinstance(container, MarkedList):
            container.append(value)
            container.item_marks.append(mark)
            return
        if not parent.has_key:
            if isinstance(value, (MarkedDict, MarkedList)):
                raise SourceError(f"{mark}: a mapping key must be a plain value")
            parent.key, parent.key_mark, parent.has_key = value, mark, True
            return
        key, parent.has_key = parent.key, False
        if key is _MergeKey:
            self.take_merge(parent, value, mark)
            return
        if key in container:
            raise SourceError(f"{parent.key_mark}: duplicate key {excerpt(key)} "
                              f"(first given at {container.key_marks[key]})")
        container[key] = value
        container.key_marks[key] = parent.key_mark
        container.value_marks[key] = mark

    def take_merge(self, parent: _Open, value: Any, mark: Mark) -> None:
        sources = value if isinstance(value, MarkedList) else [value]
        if parent.merges:
            raise SourceError(f"{parent.key_mark}: duplicate key '<<' (one merge per mapping)")
        if not sources or not all(isinstance(source, MarkedDict) for source in sources):
            raise SourceError(f"{mark}: expected << to merge a mapping or a list of mappings")
        parent.merges = list(sources)

    def merge(self, opened: _Open) -> None:
        mapping = opened.value
        for source in opened.merges:
            for key, item in source.items():
                if key not in mapping:
                    mapping[key] = item
                    mapping.key_marks[key] = source.key_marks[key]
                    mapping.value_marks[key] = source.value_marks[key]

    def alias(self, event: Any) -> tuple[Any, int]:
        if event.anchor not in self.anchors:
            name = shorten(event.anchor)
            raise self.fail(event, f"unknown alias *{name} (no anchor &{name} before it)")
        found = self.anchors[event.anchor]
        if found is None:
            raise self.fail(event, "a recursive alias refers to its own anchor")
        value, size = found
        self.extra += size
        if self.extra > self.max_expansion:
            raise self.fail(
                event,
                f"aliases expand this document by more than {self.max_expansion} nodes (an alias bomb?)",
            )
        return value, size

    def scalar(self, event: Any) -> Any:
        tag = event.tag
        if tag is None or tag == "!":
            known = (event.value, event.implicit)
            tag = self.tags.get(known)
            if tag is None:
                tag = self.tags[known] = self.loader.resolve(yaml.ScalarNode, event.value, event.implicit)
        if tag == _STR:
            value: Any = event.value
        elif tag == _MERGE:
            value = _MergeKey
        else:
            construct = self.constructor.yaml_constructors.get(tag)
            if construct is None:
                raise self.fail(event, f"unsupported tag {excerpt(tag)}")
            node = yaml.ScalarNode(tag, event.value, event.start_mark, event.end_mark, event.style)
            try:
                value = construct(self.constructor, node)
            except (yaml.constructor.ConstructorError, ValueError) as err:
                problem = getattr(err, "problem", None) or str(err)
                kind = tag.rsplit(":", 1)[-1]
                raise self.fail(event, f"expected a valid {kind}, got {excerpt(event.value)}: "
                                      f"{shorten(problem, _PROBLEM)}") from err
        if event.anchor is not None:
            self.anchors[event.anchor] = (value, 1)
        elif event.implicit[0] and event.tag is None and len(event.value) <= _PLAIN_KEPT:
            self.plain[event.value] = value
        return value


class _MergeKeyType:
    """The ``<<`` key of a YAML merge (a sentinel, never a key of a built mapping)."""

    __slots__ = ()

    def __repr__(self) -> str:
        return "'<<'"


_MergeKey = _MergeKeyType()
#: Not read before (a sentinel of the plain scalars' table).
_UNSEEN: Any = object()
#: The longest plain scalar whose value is kept for its next appearance.
_PLAIN_KEPT = 64
