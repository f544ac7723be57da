"""A rule set as data: what the loader builds, the engine compiles and ``kr rules show`` prints.

- :class:`Term` -- a field's value in a pattern or action: a literal, a ``?variable``
  or an ``= expression``.
- :class:`Pattern` -- a fact type and field terms, optionally named ``as: ?f``;
  ``negated`` for ``not:`` (no such fact).
- :class:`Test` -- a ``test:`` condition over bound variables.
- :class:`Assert`, :class:`Retract`, :class:`Modify` -- the actions.
- :class:`Rule` -- name, description, salience, conditions (``when``), actions (``then``);
  ``str(rule)`` is its IF/THEN text.
- :class:`RuleSet` -- a named, described tuple of rules with the fact types and
  functions it declares; :meth:`RuleSet.to_data` gives plain data for YAML or JSON.
- :data:`FIELD_TYPES`, :func:`is_of_type` -- the types a ``facts:`` declaration may give
  a field (null is always allowed: a missing field is null).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, TypeAlias

from marked_yaml.reader import Mark
from rules.expressions import Binary, Node, Unary, render

__all__ = [
    "Term",
    "Pattern",
    "Test",
    "Assert",
    "Retract",
    "Modify",
    "Condition",
    "Action",
    "Rule",
    "RuleSet",
    "FIELD_TYPES",
    "is_of_type",
]

#: Field types a ``facts:`` declaration may name.
FIELD_TYPES = ("string", "number", "integer", "boolean", "vector", "any")


def is_of_type(value: Any, kind: str) -> bool:
    """Is ``value`` of the declared field type ``kind`` (null always is)?"""
    if value is None or kind == "any":
        return True
    if kind == "string":
        return isinstance(value, str)
    if kind == "boolean":
        return isinstance(value, bool)
    if kind == "integer":
        return isinstance(value, int) and not isinstance(value, bool)
    if kind == "number":
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    if kind == "vector":
        return isinstance(value, (tuple, list))
    raise ValueError(f"expected a field type among {', '.join(FIELD_TYPES)}, got {kind!r}")


def _literal_data(value: Any) -> Any:
    return list(value) if isinstance(value, tuple) else value


def _literal_text(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, tuple):
        return "[" + ", ".join(_literal_text(v) for v in value) + "]"
    return str(value)


@dataclass(frozen=True)
class Term:
    """A field's value: ``kind`` is ``literal`` (``value``), ``var`` (``value`` = name) or ``expr`` (``node``)."""

    kind: str
    value: Any
    node: Node | None = None
    mark: Mark | None = field(default=None, compare=False)

    def text(self) -> str:
        if self.kind == "var":
            return f"?{self.value}"
        if self.kind == "expr" and self.node is not None:
            return f"= {render(self.node)}"
        return _literal_text(self.value)

    def to_data(self) -> Any:
        return _literal_data(self.value) if self.kind == "literal" else self.text()


def _fields_text(fields: tuple[tuple[str, Term], ...]) -> str:
    def text(term: Term) -> str:
        if term.kind != "expr" or term.node is None:
            return term.text()
        inner = render(term.node)
        return f"({inner})" if isinstance(term.node, (Binary, Unary)) else inner

    return ", ".join(f"{name}={text(term)}" for name, term in fields)


def _fields_data(fields: tuple[tuple[str, Term], ...]) -> dict[str, Any]:
    return {name: term.to_data() for name, term in fields}


@dataclass(frozen=True)
class Pattern:
    """Matches a fact of ``type`` whose fields pass every term; ``binding`` names the fact (``as: ?f``)."""

    type: str
    fields: tuple[tuple[str, Term], ...]
    binding: str | None = None
    negated: bool = False
    mark: Mark | None = field(default=None, compare=False)

    def __str__(self) -> str:
        text = f"{self.type}({_fields_text(self.fields)})"
        if self.binding:
            text = f"?{self.binding} <- {text}"
        return f"no {text}" if self.negated else text

    def to_data(self) -> dict[str, Any]:
        data: dict[str, Any] = {self.type: _fields_data(self.fields)}
        if self.binding:
            data["as"] = f"?{self.binding}"
        return {"not": data} if self.negated else data


@dataclass(frozen=True)
class Test:
    """A condition: the expression must be true for the bound variables."""

    __test__ = False  # not a pytest test class, whatever its name

    node: Node
    mark: Mark | None = field(default=None, compare=False)

    def __str__(self) -> str:
        return render(self.node)

    def to_data(self) -> dict[str, Any]:
        return {"test": render(self.node)}


@dataclass(frozen=True)
class Assert:
    """Add a fact of ``type`` with fields computed from the terms."""

    type: str
    fields: tuple[tuple[str, Term], ...]
    mark: Mark | None = field(default=None, compare=False)

    def __str__(self) -> str:
        return f"assert {self.type}({_fields_text(self.fields)})"

    def to_data(self) -> dict[str, Any]:
        return {"assert": {self.type: _fields_data(self.fields)}}


@dataclass(frozen=True)
class Retract:
    """Remove the matched facts named by ``bindings``."""

    bindings: tuple[str, ...]
    mark: Mark | None = field(default=None, compare=False)

    def __str__(self) -> str:
        return "retract " + ", ".join(f"?{name}" for name in self.bindings)

    def to_data(self) -> dict[str, Any]:
        names = [f"?{name}" for name in self.bindings]
        return {"retract": names[0] if len(names) == 1 else names}


@dataclass(frozen=True)
class Modify:
    """Replace the matched fact ``binding`` by a copy with some fields changed (a new fact for recency)."""

    binding: str
    fields: tuple[tuple[str, Term], ...]
    mark: Mark | None = field(default=None, compare=False)

    def __str__(self) -> str:
        return f"modify ?{self.binding} ({_fields_text(self.fields)})"

    def to_data(self) -> dict[str, Any]:
        return {"modify": {f"?{self.binding}": _fields_data(self.fields)}}


Condition: TypeAlias = Pattern | Test
Action: TypeAlias = Assert | Retract | Modify


@dataclass(frozen=True)
class Rule:
    """IF every condition holds THEN do the actions, in order."""

    name: str
    conditions: tuple[Condition, ...]
    actions: tuple[Action, ...]
    salience: int = 0
    description: str = ""
    mark: Mark | None = field(default=None, compare=False)

    @property
    def patterns(self) -> tuple[Pattern, ...]:
        """The positive patterns, in order (the facts an activation is made of)."""
        return tuple(c for c in self.conditions if isinstance(c, Pattern) and not c.negated)

    def __str__(self) -> str:
        head = f"rule {self.name}" + (f" (salience {self.salience})" if self.salience else "")
        lines = [head + (f": {self.description}" if self.description else "")]
        for index, condition in enumerate(self.conditions):
            lines.append(f"  {'IF ' if index == 0 else 'AND'} {condition}")
        for index, action in enumerate(self.actions):
            lines.append(f"  {'THEN' if index == 0 else 'AND '} {action}")
        return "\n".join(lines)

    def to_data(self) -> dict[str, Any]:
        data: dict[str, Any] = {"name": self.name}
        if self.description:
            data["description"] = self.description
        if self.salience:
            data["salience"] = self.salience
        data["when"] = [c.to_data() for c in self.conditions]
        data["then"] = [a.to_data() for a in self.actions]
        return data


@dataclass(frozen=True)
class RuleSet:
    """A named set of rules; ``facts`` maps a declared fact type to its field names.

    ``field_types`` gives, for the types declared with typed fields, each field's type
    (fields of type ``any`` left out); ``source`` is the file it was loaded from.
    """

    name: str
    rules: tuple[Rule, ...]
    description: str = ""
    facts: tuple[tuple[str, tuple[str, ...]], ...] = ()
    functions: tuple[str, ...] = ()
    source: str = field(default="", compare=False)
    field_types: tuple[tuple[str, tuple[tuple[str, str], ...]], ...] = ()

    def rule(self, name: str) -> Rule:
        """The rule called ``name``."""
        for rule in self.rules:
            if rule.name == name:
                return rule
        raise KeyError(f"rule set {self.name!r} has no rule {name!r}")

    def fact_fields(self) -> dict[str, tuple[str, ...]]:
        """Declared fact type -> its field names."""
        return dict(self.facts)

    def fact_types(self) -> dict[str, dict[str, str]]:
        """Declared fact type -> field -> type, for the types declared with typed fields."""
        return {type_name: dict(fields) for type_name, fields in self.field_types}

    def __str__(self) -> str:
        head = [f"rule set {self.name}" + (f": {self.description}" if self.description else "")]
        return "\n\n".join(["\n".join(head)] + [str(rule) for rule in self.rules])

    def to_data(self) -> dict[str, Any]:
        data: dict[str, Any] = {"name": self.name, "description": self.description}
        if self.functions:
            data["functions"] = list(self.functions)
        if self.facts:
            types = self.fact_types()
            data["facts"] = {
                name: {f: types[name].get(f, "any") for f in fields} if name in types else list(fields)
                for name, fields in self.facts
            }
        data["rules"] = [rule.to_data() for rule in self.rules]
        return data
