"""What the ``kr`` commands share: loading a file into a knowledge base, printing values.

- :func:`open_kb` -- the knowledge base of an assembly file (errors go to the CLI's
  one error handler as exit status 2).
- :func:`show_value` -- a slot value as compact human text.
- :func:`echo_json` -- one JSON document on stdout.
- :data:`FILE_ARGUMENT`, :data:`RULES_OPTION`, :data:`JSON_OPTION` -- shared parameters.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from typing import Any

import click

from kr.dof.simplify import EXACT, compiled_rules
from kr.kb.knowledge_base import KnowledgeBase

__all__ = ["open_kb", "show_value", "number", "echo_json", "FILE_ARGUMENT", "RULES_OPTION", "JSON_OPTION"]

FILE_ARGUMENT = click.argument("file", type=click.Path(dir_okay=False))
RULES_OPTION = click.option("--rules", "rules", default="default", show_default=True, metavar="NAME|PATH",
                            help="Rule set to simplify with: a shipped name (kr rules list) or a rule file.")
JSON_OPTION = click.option("--json", "as_json", is_flag=True, help="Print one JSON document instead of text.")


def open_kb(file: str, rules: str = "default") -> KnowledgeBase:
    """Load ``file`` into a knowledge base that simplifies with ``rules``.

    The rule set is loaded first, so a bad name or a broken rule file is reported even
    when nothing would have asked it a question.
    """
    if rules != EXACT:
        compiled_rules(rules)
    return KnowledgeBase.load(file, rules)


def number(x: float) -> str:
    """A float as short text: integers without a point, others to 6 significant digits."""
    if x == 0:
        return "0"
    if float(x).is_integer() and abs(x) < 1e15:
        return str(int(x))
    return f"{x:.6g}"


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


def echo_json(data: Any) -> None:
    """Print ``data`` as one JSON document (tuples as lists), vectors on one line."""
    click.echo(_dumps(_plain(data), 0))
