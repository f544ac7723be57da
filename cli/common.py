"""What the ``kr`` commands share: loading a file into a knowledge base, printing values.

- :func:`open_kb` -- the knowledge base of an assembly file (errors go to the CLI's
  one error handler as exit status 2).
- :func:`show_value` -- a slot value as compact human text.
- :func:`echo_json` -- one JSON document on stdout, numbers without rounding noise.
- :data:`FILE_ARGUMENT`, :data:`RULES_OPTION`, :data:`JSON_OPTION` -- shared parameters;
  :data:`DEFAULT_RULES` the set ``--rules`` names unless told.
- :func:`note_file`, :func:`files_given` -- the file names a command was given, which the
  error handler uses to read an error's place when a name contains ``:``.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path
from typing import IO, TYPE_CHECKING, Any

import click

from kr.geometry.formatting import number_text, rounded

if TYPE_CHECKING:
    from kr.kb.knowledge_base import KnowledgeBase

__all__ = ["same_file", "open_kb", "show_value", "number", "echo_json", "note_file", "files_given", "FILE_ARGUMENT",
           "RULES_OPTION", "JSON_OPTION", "DEFAULT_RULES"]

#: The rule set ``--rules`` names unless told otherwise.
DEFAULT_RULES = "default"

# A key of click's ``Context.meta``, the dictionary every context of one invocation shares.
_FILES_GIVEN = "kr.files-given"


def note_file(ctx: click.Context, param: click.Parameter, value: Any) -> Any:
    """Record ``value`` as a file name the command was given (a parameter callback); return it."""
    if isinstance(value, str):
        ctx.meta.setdefault(_FILES_GIVEN, []).append(value)
    return value


def files_given(ctx: click.Context) -> tuple[str, ...]:
    """The file names (and rule-set names) the parameters of this invocation were given."""
    return tuple(ctx.meta.get(_FILES_GIVEN, ()))


FILE_ARGUMENT = click.argument("file", type=click.Path(dir_okay=False), callback=note_file)
RULES_OPTION = click.option("--rules", "rules", default=DEFAULT_RULES, show_default=True, metavar="NAME|PATH",
                            callback=note_file,
                            help="Rule set to simplify with: a shipped name (kr rules list) or a rule file.")
JSON_OPTION = click.option("--json", "as_json", is_flag=True,
                           help="Print one JSON document instead of text (also for an error).")


def open_kb(file: str, rules: str | None = None) -> KnowledgeBase:
    """Load ``file`` into a knowledge base that simplifies with ``rules`` (the default set if None).

    A set named (a command's ``--rules``) is loaded first, so a bad name or a broken rule
    file is reported even when nothing would have asked it a question. A command without
    ``--rules`` passes None: its default set is loaded when a question needs it, so that
    ``kr check`` does not read and compile rules it never runs.
    """
    # Imported here: every module of the CLI imports this one, and not every command
    # (``kr rules list``, ``kr demo``, ``kr --help``) needs a knowledge base.
    from kr.dof.simplify import EXACT, compiled_rules
    from kr.kb.knowledge_base import KnowledgeBase

    if rules is not None and rules != EXACT:
        compiled_rules(rules)
    return KnowledgeBase.load(file, rules if rules is not None else DEFAULT_RULES)


def number(x: float) -> str:
    """A float as short text without rounding noise (:func:`kr.geometry.formatting.number_text`)."""
    return number_text(x)


def show_value(value: Any) -> str:
    """A slot value as compact text: vectors ``(0, 0, 1)``, matrices row by row."""
    if isinstance(value, bool) or value is None:
        return {True: "true", False: "false", None: "null"}[value]
    if isinstance(value, float):
        return number(value)
    if isinstance(value, (tuple, list)):
        return "(" + ", ".join(show_value(v) for v in value) + ")"
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{k}: {show_value(v)}" for k, v in value.items()) + "}"
    return str(value)


def _plain(value: Any) -> Any:
    if isinstance(value, float):
        return rounded(value)
    if isinstance(value, (tuple, list)):
        return [_plain(v) for v in value]
    if isinstance(value, Mapping):
        return {k: _plain(v) for k, v in value.items()}
    return value


def _dumps(value: Any, level: int) -> str:
    """JSON text with mappings and lists of lists laid out, lists of plain values on one line."""
    pad, inner = "  " * level, "  " * (level + 1)
    if isinstance(value, dict) and value:
        items = [f"{inner}{json.dumps(k)}: {_dumps(v, level + 1)}" for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(value, list) and any(isinstance(v, (dict, list)) for v in value):
        if all(isinstance(v, list) and not any(isinstance(x, (dict, list)) for x in v) for v in value) \
                and len(json.dumps(value)) <= 100:
            return json.dumps(value)
        return "[\n" + ",\n".join(inner + _dumps(v, level + 1) for v in value) + "\n" + pad + "]"
    return json.dumps(value)


def echo_json(data: Any, file: IO[Any] | None = None) -> None:
    """Print ``data`` as one JSON document on stdout (or ``file``): tuples as lists, vectors
    on one line, every float without its rounding noise (``89.99999999999999`` is 90)."""
    click.echo(_dumps(_plain(data), 0), file=file)


def same_file(a: str, b: str) -> bool:
    """Do the two paths name one file (resolved: ``./x``, ``x`` and a link to it are one)?"""
    return Path(a).resolve() == Path(b).resolve()
