"""Poses written into the user's own text, every other byte kept as the user wrote it.

``kr solve -o`` writes back the file it was given with only the poses it set replaced:
:func:`~kr.model.writer.dump_assembly` writes a file anew, which loses the comments,
blank lines, key order and number spellings. Where a text cannot be patched safely,
:class:`PosePatchError` says why and the caller writes the file anew instead.

- :func:`replace_poses` -- the text with some objects' poses set.
- :func:`format_pose` -- a pose in file form as one YAML flow mapping.

Where a pose goes (spans from the nodes PyYAML composes, their marks' indices):

- An object with a ``pose:`` key has that value's text replaced. A flow mapping or a
  scalar (``solve``) is replaced where it stands, the comment after it kept. A block
  mapping becomes one flow mapping on the key's line and its lines go, **with the
  comments on them** (comment lines after its last value stay).
- An object without one gets it where the writer puts it: in a block mapping, a new
  line at the indentation of its keys after its leading ``shape``, ``size``, ``radius``
  and ``length`` keys, or before its first key when it starts with none of them (an
  assembly written ``parts:`` first); in a flow mapping, ``, pose: {...}`` after its
  last value. A new line takes the file's line breaks (``\r\n`` if it has any).

The patched text is composed again, and each pose written must be what its object's
``pose`` reads, or :class:`PosePatchError` is raised: a patch never returns a text
that would load other poses than those given.
"""

from __future__ import annotations

import json
import numbers
from collections.abc import Mapping
from itertools import takewhile
from typing import Any, NamedTuple

import yaml

__all__ = ["replace_poses", "format_pose", "PosePatchError"]

_Loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
#: The keys the writer (kr/model/writer.py) puts before ``pose``: a new pose line goes after them.
_BEFORE_POSE = ("shape", "size", "radius", "length")
#: Words YAML 1.1 reads as something other than a string, and floats that are not decimals.
_NOT_STRINGS = frozenset(("true", "false", "yes", "no", "on", "off", "null"))
_SPECIAL = {"inf": ".inf", "-inf": "-.inf", "nan": ".nan"}


class PosePatchError(ValueError):
    """The text cannot be patched safely (the message names the object): write the file anew."""


class _Entry(NamedTuple):
    """An object's node; ``shared`` when it or a mapping holding it is anchored, tagged or an alias."""

    node: yaml.Node
    shared: bool


def format_pose(pose: Mapping[str, Any]) -> str:
    """``pose`` as one YAML flow mapping, keys in its order, numbers as given: ``{xyz: [10, 0, 5]}``.

    Floats are spelled as PyYAML's dumper spells them (``1.0e-05``) and read back as the
    same double; numpy numbers and arrays are taken as plain ones.
    """
    return _flow(pose)


def _flow(value: Any) -> str:
    """A value of a pose as YAML flow text."""
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{_word(str(k))}: {_flow(v)}" for k, v in value.items()) + "}"
    if isinstance(value, str):
        return _word(value)
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        text = repr(float(value)).lower()
        return _SPECIAL.get(text, text.replace("e", ".0e", 1) if "." not in text else text)
    return "[" + ", ".join(_flow(v) for v in value) + "]"


def _word(text: str) -> str:
    """A key or string: plain when YAML reads it back as that string, else double-quoted."""
    return text if text.isidentifier() and text.lower() not in _NOT_STRINGS else json.dumps(text)


def replace_poses(text: str, poses: Mapping[str, Mapping[str, Any]]) -> str:
    """``text`` with the pose of each object named in ``poses`` set to its value (file form), the rest kept.

    Objects are found at any depth (``objects:``, an assembly's ``parts:``).

    Raises
    ------
    PosePatchError
        For a name not in the file or in it twice, an object that is not a mapping, or
        one whose pose cannot be replaced safely: an anchor, alias, tag or merge key on
        the object (or a mapping holding it) or in its pose.
    """
    objects, flows = _objects(text, _compose(text)), {name: format_pose(pose) for name, pose in poses.items()}
    newline = "\r\n" if "\r\n" in text else "\n"
    edits = sorted(_edit(text, name, objects.get(name, []), flow, newline) for name, flow in flows.items())
    pieces, done = [], 0
    for start, end, new in edits:
        pieces += [text[done:start], new]
        done = end
    out = "".join(pieces) + text[done:]
    _check(out, flows)
    return out


def _compose(text: str) -> yaml.Node | None:
    try:
        node: yaml.Node | None = yaml.compose(text, Loader=_Loader)
    except yaml.YAMLError as err:
        raise PosePatchError(f"the text is not YAML that can be patched: {err}") from err
    return node


def _value(node: yaml.Node | None, key: str) -> tuple[yaml.Node, yaml.Node] | None:
    """The key and value nodes of ``key`` in a mapping node (None: not a mapping or no such key)."""
    if isinstance(node, yaml.MappingNode):
        return next(((k, v) for k, v in node.value if k.value == key), None)
    return None


def _is_marked(text: str, node: yaml.Node) -> bool:
    """Does ``node`` start with an anchor or a tag? (An alias's node is the anchored one: it does.)"""
    return text[node.start_mark.index:node.start_mark.index + 1] in ("&", "!")


def _objects(text: str, root: yaml.Node | None) -> dict[str, list[_Entry]]:
    """Every object in the file, by name (a name given twice has two entries)."""
    found: dict[str, list[_Entry]] = {}
    top = _value(root, "objects")
    stack = [] if top is None else [(top[1], _is_marked(text, top[1]))]
    while stack:
        table, shared = stack.pop()
        if not isinstance(table, yaml.MappingNode):
            continue
        for key, node in table.value:
            entry = _Entry(node, shared or _is_marked(text, node))
            found.setdefault(str(key.value), []).append(entry)
            parts = _value(node, "parts")
            if parts is not None:
                stack.append((parts[1], entry.shared or _is_marked(text, parts[1])))
    return found


def _content_end(node: yaml.Node) -> int:
    """Where a node's last value ends (a block mapping's own end mark is at the next token)."""
    while isinstance(node, yaml.CollectionNode) and not node.flow_style and node.value:
        last = node.value[-1]
        node = last[1] if isinstance(node, yaml.MappingNode) else last
    return int(node.end_mark.index)


def _line_end(text: str, index: int) -> int:
    """Where the line holding the character before ``index`` ends, before its line break."""
    end = text.find("\n", max(index - 1, 0))
    end = len(text) if end < 0 else end
    return end - 1 if end > 0 and text[end - 1] == "\r" else end


def _nodes(node: yaml.Node) -> list[yaml.Node]:
    """``node`` and every node inside it."""
    out, stack = [], [node]
    while stack:
        n = stack.pop()
        out.append(n)
        if isinstance(n, yaml.MappingNode):
            stack.extend(x for pair in n.value for x in pair)
        elif isinstance(n, yaml.SequenceNode):
            stack.extend(n.value)
    return out


def _edit(text: str, name: str, entries: list[_Entry], flow: str, newline: str) -> tuple[int, int, str]:
    """The span of ``text`` to replace, and by what, to give object ``name`` the pose ``flow``."""
    if len(entries) != 1:
        raise PosePatchError(f"object {name!r} is " + ("not in the file" if not entries else
                                                       f"named {len(entries)} times in the file"))
    obj = entries[0].node
    if not isinstance(obj, yaml.MappingNode):
        raise PosePatchError(f"object {name!r} is not a mapping")
    pairs = obj.value
    if entries[0].shared or any(k.value == "<<" for k, _ in pairs):
        raise PosePatchError(f"object {name!r} is anchored, tagged, an alias or merged, or part of one")
    posed = [(k, v) for k, v in pairs if k.value == "pose"]
    if len(posed) > 1:
        raise PosePatchError(f"object {name!r} has {len(posed)} poses")
    if posed:
        key, value = posed[0]
        span = (value.start_mark.index, value.end_mark.index)
        if any(_is_marked(text, n) for n in _nodes(value)):
            raise PosePatchError(f"the pose of {name!r} has an anchor, alias or tag")
        if isinstance(value, yaml.CollectionNode) and not value.flow_style:
            return key.end_mark.index, _line_end(text, _content_end(value)), ": " + flow
        return span[0], span[1], flow if text[span[0] - 1].isspace() else " " + flow
    if obj.flow_style:
        at = max(k.end_mark.index for pair in pairs[-1:] for k in pair) if pairs else obj.start_mark.index + 1
        return at, at, (", pose: " if pairs else "pose: ") + flow
    indent = " " * pairs[0][0].start_mark.column
    leading = [v for _, v in takewhile(lambda pair: pair[0].value in _BEFORE_POSE, pairs)]
    if leading:
        at = _line_end(text, _content_end(leading[-1]))
        return at, at, newline + indent + "pose: " + flow
    at = pairs[0][0].start_mark.index - pairs[0][0].start_mark.column
    return at, at, indent + "pose: " + flow + newline


def _check(out: str, flows: Mapping[str, str]) -> None:
    """Make sure each pose written is read as its object's pose (else the caller writes the file anew)."""
    objects = _objects(out, _compose(out))
    for name, flow in flows.items():
        entries = objects.get(name, [])
        found = _value(entries[0].node, "pose") if len(entries) == 1 else None
        if found is None or out[found[1].start_mark.index:found[1].end_mark.index] != flow:
            raise PosePatchError(f"object {name!r}: the patched text does not read back with its new pose")
