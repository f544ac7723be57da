"""The rule sets that ship in ``rules/sets/`` and how a name or path finds its file.

- :func:`shipped` -- name -> description line of every shipped set, in name order; a
  set's name is the ``name:`` its file gives (the file's stem if it gives none).
- :func:`shipped_names` -- just the names.
- :func:`locate` -- a shipped set's name, or a path, to the file and the text to load.

A shipped name wins over a file of the same name in the current folder; write
``./NAME`` to mean the file. The catalog is cached and read again when the folder's
``*.yaml`` files change (names, sizes, modification times), so a lookup costs a
directory scan and a set added while a process runs is seen.
"""

from __future__ import annotations

import functools
import os
from importlib import resources
from pathlib import Path

import marked_yaml
from marked_yaml.reader import load_yaml, read_source
from rules.errors import RuleError, SourceError, UnknownRuleSetError

__all__ = ["shipped", "shipped_names", "locate", "sets_folder"]


@functools.cache
def sets_folder() -> Path:
    """The folder of the shipped rule sets."""
    return Path(str(resources.files("rules.sets")))


_CACHE: dict[Path, tuple[tuple[tuple[str, int, int], ...], dict[str, tuple[Path, str]]]] = {}


def _signature(folder: Path) -> tuple[tuple[str, int, int], ...]:
    """The folder's *.yaml files with their modification times and sizes."""
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return ()
    found = []
    for entry in entries:
        if entry.name.endswith(".yaml") and entry.is_file():
            status = entry.stat()
            found.append((entry.name, status.st_mtime_ns, status.st_size))
    return tuple(sorted(found))


def _catalog(folder: Path) -> dict[str, tuple[Path, str]]:
    """Each shipped set's name -> (file, description line), read again only when a file changes."""
    signature = _signature(folder)
    cached = _CACHE.get(folder)
    if cached is not None and cached[0] == signature:
        return cached[1]
    found = _read_catalog(folder, signature)
    _CACHE[folder] = (signature, found)
    return found


def _read_catalog(folder: Path, signature: tuple[tuple[str, int, int], ...]) -> dict[str, tuple[Path, str]]:
    found: dict[str, tuple[Path, str]] = {}
    for file_name, _, _ in signature:
        path = folder / file_name
        try:
            data = load_yaml(read_source(path), str(path))
        except (marked_yaml.SourceError, OSError) as err:
            name, description = path.stem, f"(cannot be read: {err})"
        else:
            data = data if isinstance(data, dict) else {}
            given = data.get("name")
            name = given if isinstance(given, str) else path.stem
            text = data.get("description")
            description = text.strip().split("\n")[0] if isinstance(text, str) else ""
        if name in found:
            raise RuleError(f"{path}: rule set name {name!r} is already used by {found[name][0]}")
        found[name] = (path, description)
    return found


def shipped(folder: Path | None = None) -> dict[str, str]:
    """Each shipped set's name and the first line of its description, sorted by name."""
    catalog = _catalog(folder or sets_folder())
    return {name: catalog[name][1] for name in sorted(catalog)}


def shipped_names(folder: Path | None = None) -> tuple[str, ...]:
    """The names of the shipped rule sets, sorted."""
    return tuple(sorted(_catalog(folder or sets_folder())))


def locate(source: str | Path, base: Path | None = None, *, folder: Path | None = None) -> tuple[str, str]:
    """Return ``(file label, text)`` for a shipped set name or a rule file path.

    A relative path is taken from ``base`` (the folder of the file that names it) when
    given, else from the current folder.

    Raises
    ------
    UnknownRuleSetError
        When ``source`` is neither a shipped name nor an existing file.
    SourceError
        When the file is not UTF-8 text.
    OSError
        When the file exists but cannot be read.
    """
    catalog = _catalog(folder or sets_folder())
    if isinstance(source, str) and source in catalog:
        path = catalog[source][0]
        return str(path), _read_rule_file(path)
    path = Path(source)
    if base is not None and not path.is_absolute():
        path = base / path
    if path.is_file():
        return str(path), _read_rule_file(path)
    names = ", ".join(sorted(catalog)) or "none"
    raise UnknownRuleSetError(f"expected a shipped rule set ({names}) or a rule file, got {str(source)!r}")


def _read_rule_file(path: Path) -> str:
    try:
        return read_source(path)
    except marked_yaml.SourceError as err:
        raise SourceError(str(err)) from err
