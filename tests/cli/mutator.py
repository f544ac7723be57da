"""A seeded mutator of assembly files, for the fuzz test (tests/cli/test_fuzz.py).

Each mutant is an example file with one to three damages, chosen by a seeded
:class:`random.Random` so that a failure reproduces from its seed alone:

- in the data (the file read as plain YAML, damaged, written back): a number swapped
  for one that is huge, tiny, a big integer, NaN, an infinity, negative, zero, a
  string, or an extreme of the ranges the format allows; a key deleted or renamed; a
  value's type swapped (list, mapping, scalar); an item repeated; a value nested deep;
  a long string;
- in the text: cut short, bytes of garbage put in (not UTF-8, control characters), a
  line repeated (a duplicated key), the whole file replaced by nothing, a comment or
  a scalar.

- :class:`Mutant` -- the bytes of one damaged file and what was done to it.
- :func:`mutant` -- the mutant of one example for one seed.
- :func:`task_line` -- a task of an example, damaged, as one line typed at ``kr shell``.
- :func:`names_in` -- object names a mutant's data still holds (for ``kr dof BODY``).
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass
from typing import Any

import yaml

__all__ = ["Mutant", "mutant", "names_in", "task_line"]

#: Numbers a number is swapped for: out of every range, at the ranges' edges, and not numbers at all.
_NUMBERS: tuple[Any, ...] = (
    1e308, -1e308, 1.7e308, 1e30, -1e30, 1e10, 1e9, -1e9, 999999999.0, 1e-9, 1e-10, 1e-12, 1e-320, 5e-324,
    -5e-324, 0, 0.0, -0.0, -1, -1e-9, 2**64, -(2**64), 2**63 - 1, 10**30, 10**400, math.nan, math.inf, -math.inf,
    360, -360, 361, 36000, 36001, 100, 101, 1e6, 0.5, 3, "12", "1e5", "x", "", True, False, None,
)
#: Keys put in place of a key: other keys of the format, and nonsense.
_KEYS = ("shape", "size", "pose", "xyz", "rpy", "matrix", "parts", "features", "kind", "at", "axis", "radius",
         "depth", "through", "length", "by", "to", "rotate", "angle", "turns", "pitch", "clearance", "object",
         "shaft", "hole", "moving", "relations", "tasks", "objects", "assembly", "tolerance", "linear",
         "angular", "extent", "profile", "rect", "xdir", "normal", "stationary", "rigid", "format", "<<", "x" * 300,
         7, "B1.top", "")
#: Feature names every block or cylinder has (and a few it has not).
_FEATURES = ("top", "bottom", "left", "right", "front", "back", "shaft", "H", "H1", "thread", "nope")
#: Byte sequences put into the text.
_GARBAGE = (b"\xff", b"\xfe\xff", b"\x80", b"\xc3", b"\xe2\x82", b"\x00", b"\x07", b"\x1b[31m", b"\t", b"\r",
            b"\xef\xbb\xbf", b"{", b"[", b"}", b"]", b":", b"- ", b"&a ", b"*a", b"!!python/object:os.system ",
            b"<<: ", b"%YAML 1.1\n", b"---\n", b"...\n", b"'", b'"', b"|", b">", b"#", b"\\u0000")


@dataclass(frozen=True)
class Mutant:
    """One damaged file: its ``data`` (bytes to write) and ``what`` was done, for a failure's message."""

    data: bytes
    what: tuple[str, ...]


def mutant(text: str, seed: int) -> Mutant:
    """The mutant of the file ``text`` for ``seed``: one to three damages, mostly to the data."""
    rng = random.Random(seed)
    data = yaml.safe_load(text)
    what: list[str] = []
    for _ in range(rng.choice((1, 1, 1, 2, 3))):
        data = _damage(rng, data, what)
    out = _dump(data).encode()
    if rng.random() < 0.25:
        out = _damage_text(rng, out, what)
    return Mutant(out, tuple(what))


def task_line(text: str, seed: int) -> str:
    """A task of the file ``text`` (or a move of its first object), damaged, as one line for ``kr shell``'s ``do``."""
    rng = random.Random(seed)
    data = yaml.safe_load(text)
    tasks = [t for t in data.get("tasks", []) if isinstance(t, dict)]
    first = next(iter(data["objects"]))
    task = rng.choice(tasks) if tasks and rng.random() < 0.7 else {"move": {"object": first, "by": {"xyz": [1, 0, 0]}}}
    task = _damage(rng, task, [])
    return _dump(task, flow=True).strip().replace("\n", " ")


def names_in(data: bytes) -> list[str]:
    """The top-level object names of a mutant, where its text still reads as YAML; else none."""
    try:
        loaded = yaml.safe_load(data)
    except (yaml.YAMLError, ValueError, RecursionError):
        return []
    objects = loaded.get("objects") if isinstance(loaded, dict) else None
    if not isinstance(objects, dict):
        return []
    return [str(k) for k in objects if isinstance(k, (str, int)) and not isinstance(k, bool)]


# ---------------------------------------------------------------------- damage to the data


def _places(value: Any, path: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    """Every path into ``value`` (keys and indices), the root included."""
    out = [path]
    if isinstance(value, dict):
        for key, item in value.items():
            out.extend(_places(item, (*path, key)))
    elif isinstance(value, list):
        for i, item in enumerate(value):
            out.extend(_places(item, (*path, i)))
    return out


def _at(value: Any, path: tuple[Any, ...]) -> Any:
    for step in path:
        value = value[step]
    return value


def _replace(root: Any, path: tuple[Any, ...], new: Any) -> Any:
    if not path:
        return new
    _at(root, path[:-1])[path[-1]] = new
    return root


def _damage(rng: random.Random, data: Any, what: list[str]) -> Any:
    places = _places(data)
    numbers = [p for p in places if _is_number(_at(data, p))]
    how = rng.choice(("number", "number", "number", "number", "key-delete", "key-rename", "type", "repeat",
                      "nest", "long-string", "number-shift", "number-scale", "reference", "reference"))
    if how in ("number", "number-shift", "number-scale") and numbers:
        path = rng.choice(numbers)
        old = _at(data, path)
        if how == "number-shift":
            new = old + rng.choice((-1, 1)) * rng.choice((1e-7, 1e-3, 0.5, 5, 100))
        elif how == "number-scale":
            new = old * 10.0 ** rng.randint(-12, 12) if old else rng.choice((-1, 1)) * 10.0 ** rng.randint(-12, 12)
        else:
            new = rng.choice(_NUMBERS)
        what.append(f"{_path_text(path)}: {old!r} -> {_short(new)}")
        return _replace(data, path, new)
    references = [p for p in places if isinstance(_at(data, p), str) and p and p[0] in ("relations", "tasks")]
    if how == "reference" and references:
        path = rng.choice(references)
        old = _at(data, path)
        new = _at(data, rng.choice(references))
        if "." in old and rng.random() < 0.5:  # the same object's other feature, or another object's same one
            obj, feature = old.split(".", 1)
            other = rng.choice([_at(data, p).split(".")[0] for p in references if "." in _at(data, p)])
            new = rng.choice((f"{obj}.{rng.choice(_FEATURES)}", f"{other}.{feature}"))
        what.append(f"{_path_text(path)}: {old!r} -> {new!r}")
        return _replace(data, path, new)
    containers = [p for p in places if isinstance(_at(data, p), (dict, list)) and _at(data, p)]
    if how in ("key-delete", "key-rename"):
        maps = [p for p in containers if isinstance(_at(data, p), dict)]
        if maps:
            path = rng.choice(maps)
            mapping = _at(data, path)
            key = rng.choice(list(mapping))
            if how == "key-delete":
                del mapping[key]
                what.append(f"{_path_text(path)}: deleted key {key!r}")
            else:
                new_key = rng.choice(_KEYS)
                if new_key not in mapping:
                    mapping[new_key] = mapping.pop(key)
                what.append(f"{_path_text(path)}: key {key!r} -> {_short(new_key)}")
            return data
    path = rng.choice(places)
    old = _at(data, path)
    if how == "type":
        new = _swapped_type(rng, old)
        what.append(f"{_path_text(path)}: {type(old).__name__} -> {type(new).__name__}")
        return _replace(data, path, new)
    if how == "repeat" and containers:
        path = rng.choice(containers)
        container = _at(data, path)
        if isinstance(container, list):
            container.append(container[rng.randrange(len(container))])
            what.append(f"{_path_text(path)}: an item repeated")
            return data
    if how == "nest":
        depth = rng.choice((20, 150, 199, 201, 400, 3000))
        what.append(f"{_path_text(path)}: nested {depth} deep")
        return _replace(data, path, _Nested(old, depth, rng.random() < 0.5))
    size = rng.choice((300, 5000, 200_000))
    what.append(f"{_path_text(path)}: a string of {size} characters")
    return _replace(data, path, rng.choice("xB.") * size)


class _Nested:
    """A value to be written ``depth`` lists (or one-key mappings) deep: built as text, since
    PyYAML's writer, like its reader, recurses and would fail at a few hundred levels."""

    def __init__(self, value: Any, depth: int, as_lists: bool) -> None:
        self.value, self.depth, self.as_lists = value, depth, as_lists

    def text(self) -> str:
        inner = yaml.safe_dump([self.value], default_flow_style=True, width=10**6).strip()[1:-1] or "null"
        opening, closing = ("[", "]") if self.as_lists else ("{k: ", "}")
        return opening * self.depth + inner + closing * self.depth


def _dump(data: Any, flow: bool | None = None) -> str:
    """``data`` as YAML (block, or ``flow``), each :class:`_Nested` value written in its place;
    a value found twice is written once with an anchor and then as an alias, as PyYAML does."""
    nested: dict[str, _Nested] = {}

    def stand_in(value: Any) -> Any:
        if isinstance(value, _Nested):
            key = f"NESTED{len(nested)}PLACE"
            nested[key] = value
            return key
        if isinstance(value, dict):
            for k, v in value.items():
                value[k] = stand_in(v)
        elif isinstance(value, list):
            value[:] = [stand_in(v) for v in value]
        return value

    text = yaml.safe_dump(stand_in(data), sort_keys=False, default_flow_style=flow, width=10**6, allow_unicode=True)
    for key, value in nested.items():
        text = text.replace(key, value.text())
    return text


def _swapped_type(rng: random.Random, old: Any) -> Any:
    if isinstance(old, dict):
        return rng.choice((list(old.values()), list(old), "text", 3, None))
    if isinstance(old, list):
        return rng.choice(({i: v for i, v in enumerate(old)}, {"xyz": old}, old[0] if old else None, "text", 1.5))
    return rng.choice(([old], {"value": old}, {old: old} if isinstance(old, (str, int, float)) else {}, []))


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _path_text(path: tuple[Any, ...]) -> str:
    return "/" + "/".join(_short(step) for step in path)


def _short(value: Any) -> str:
    text = repr(value) if not isinstance(value, int) or abs(value) < 10**30 else f"<int of {len(str(value))} digits>"
    return text if len(text) <= 40 else text[:40] + "..."


# ---------------------------------------------------------------------- damage to the text


def _damage_text(rng: random.Random, out: bytes, what: list[str]) -> bytes:
    how = rng.choice(("truncate", "garbage", "garbage", "duplicate-line", "empty", "whole"))
    if how == "truncate" and out:
        cut = rng.randrange(len(out))
        what.append(f"cut at byte {cut}")
        return out[:cut]
    if how == "garbage":
        at = rng.randrange(len(out) + 1)
        junk = rng.choice(_GARBAGE)
        what.append(f"{junk!r} put at byte {at}")
        return out[:at] + junk + out[at:]
    lines = out.splitlines(keepends=True)
    if how == "duplicate-line" and lines:
        i = rng.randrange(len(lines))
        what.append(f"line {i + 1} repeated")
        return b"".join(lines[: i + 1] + [lines[i]] + lines[i + 1:])
    whole = rng.choice((b"", b"\n", b"# nothing but a comment\n", b"just a scalar\n", b"42\n", b"[1, 2]\n",
                        b"---\n---\n", b"\xff\xfe", b"~\n"))
    what.append(f"the whole file replaced by {whole!r}")
    return whole
