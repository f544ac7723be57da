"""Load a rule set from YAML, checking the whole file and reporting every problem.

- :func:`load_rule_set` -- a shipped set's name or a file path to a :class:`~rules.model.RuleSet`.
- :func:`load_rule_set_text` -- the same from text (tests, sets built in memory).

Every problem found becomes one line ``FILE:LINE:COL: rule 'NAME': what is wrong`` (the
rule part where the problem is inside a rule), sorted by place; all of them are raised
together as one :class:`~rules.errors.RuleSetError`. The problems looked for: bad YAML
(a :class:`~rules.errors.SourceError`, raised alone), unknown keys (the allowed ones
listed), missing or ill-typed parts, duplicate rule names, unknown functions (listed
under ``functions:`` or called), wrong argument counts, variables used but bound by no
pattern, functions called but not listed (when ``functions:`` lists them; the generic
ones need no listing), fact variables (``as: ?f``) used as values, unknown fact types or fields when
``facts:`` declares them, literals of the wrong type (in expressions, and against a
typed ``facts:`` declaration), bad expressions (the column inside the expression), and
bad ``extends``/``replace``/``drop`` targets, including ``extends`` cycles.

A rule set that ``extends`` another starts from the base set's rules, fact declarations
and functions; ``replace:`` gives new versions of base rules (same name, same place in
the order), ``drop:`` removes base rules, ``rules:`` adds rules after the base ones.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path
from typing import Any

import marked_yaml
from marked_yaml.reader import Mark, MarkedDict, MarkedList, load_yaml, mark_of
from rules import expressions as ex
from rules.catalog import locate
from rules.errors import ExpressionError, RuleError, RuleSetError, SourceError
from rules.functions import FunctionRegistry, generic_functions
from rules.limits import MAX_EXTENDS
from rules.model import (
    FIELD_TYPES,
    Action,
    Assert,
    Condition,
    Modify,
    Pattern,
    Retract,
    Rule,
    RuleSet,
    Term,
    Test,
    is_of_type,
)

__all__ = ["load_rule_set", "load_rule_set_text"]

_VAR = re.compile(r"\?([A-Za-z_][A-Za-z0-9_]*)\Z")
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
_RULE_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]*\Z")
_SET_KEYS = ("name", "description", "extends", "functions", "facts", "rules", "replace", "drop")
_RULE_KEYS = ("name", "description", "salience", "when", "then")
_RESERVED_TYPES = ("test", "not", "as")
_SCALARS = (str, int, float, bool, type(None))
_GENERIC = frozenset(generic_functions())
_FLOW_HINT = "(inside {...} write a variable in quotes, \"?x\": YAML reads a bare ?x there as a key)"


def load_rule_set(source: str | Path, registry: FunctionRegistry) -> RuleSet:
    """Load the shipped set called ``source``, or the rule file at path ``source``.

    Raises
    ------
    UnknownRuleSetError
        ``source`` is neither a shipped name nor a file.
    RuleSetError
        The file has problems; ``str()`` lists every one, one a line.
    SourceError
        The file is not valid YAML.
    """
    label, text = locate(source)
    return load_rule_set_text(text, label, registry)


def load_rule_set_text(
    text: str, file: str, registry: FunctionRegistry, *, base: Path | None = None, _chain: tuple[str, ...] = ()
) -> RuleSet:
    """Load a rule set from ``text``; ``file`` names it in marks, ``base`` resolves a relative ``extends``.

    ``base`` defaults to the folder of ``file``.
    """
    try:
        data = load_yaml(text, file)
    except marked_yaml.SourceError as err:
        raise SourceError(_with_hint(str(err), file, text)) from err
    folder = base if base is not None else Path(file).parent
    loader = _Loader(registry, file, text.splitlines(), folder, (*_chain, _identity(file)))
    rule_set = loader.rule_set(data)
    if loader.problems or rule_set is None:
        raise RuleSetError(loader.report() or [f"{file}: no rule set was built"])
    return rule_set


def _identity(label: str) -> str:
    path = Path(label)
    return str(path.resolve()) if path.is_file() else label


def _with_hint(message: str, file: str, text: str) -> str:
    match = re.match(re.escape(file) + r":(\d+):\d+:", message)
    lines = text.splitlines()
    line = int(match.group(1)) if match else 0
    if 0 < line <= len(lines) and re.search(r"[{,]\s*\w+\s*:\s*\?\w", lines[line - 1]):
        return f"{message} {_FLOW_HINT}"
    return message


class _Loader:
    """Walks one file's data, building the rule set and collecting every problem."""

    def __init__(self, registry: FunctionRegistry, file: str, lines: list[str], folder: Path, chain: tuple[str, ...]):
        self.registry = registry
        self.file = file
        self.lines = lines
        self.folder = folder
        self.chain = chain
        self.problems: list[tuple[tuple[int, int, int], str]] = []
        self.schema: dict[str, tuple[str, ...]] = {}
        self.types: dict[str, dict[str, str]] = {}
        self.rule_name: str | None = None
        self.replaced: dict[str, Mark | None] = {}
        self.lenient = False
        self.callable: set[str] | None = None  # with functions: given, the ones rules may call

    # -- reporting ------------------------------------------------------------

    def problem(self, mark: Mark | None, message: str) -> None:
        place = str(mark) if mark is not None else self.file
        who = f"rule {self.rule_name!r}: " if self.rule_name else ""
        order = (0, mark.line, mark.column) if mark is not None and mark.file == self.file else (1, 0, 0)
        self.problems.append((order, f"{place}: {who}{message}"))

    def foreign(self, lines: tuple[str, ...]) -> None:
        """Problems of another file (a base set), kept in their order after this file's."""
        self.problems.extend(((1, 0, 0), line) for line in lines)

    def report(self) -> list[str]:
        return [line for _, line in sorted(self.problems, key=lambda item: item[0])]

    def _shift(self, mark: Mark | None, offset: int) -> Mark | None:
        if mark is None:
            return None
        line = self.lines[mark.line - 1] if 0 < mark.line <= len(self.lines) else ""
        quoted = 1 if mark.column - 1 < len(line) and line[mark.column - 1] in "'\"" else 0
        return Mark(mark.file, mark.line, mark.column + quoted + offset)

    # -- the set ------------------------------------------------------------------

    def rule_set(self, data: Any) -> RuleSet | None:
        if not isinstance(data, MarkedDict):  # say what it is, never what it holds: it may be any file
            self.problem(
                mark_of(data) or Mark(self.file, 1, 1),
                f"expected a mapping with name, description and rules, got {_kind(data)}",
            )
            return None
        for key in data:
            if key not in _SET_KEYS:
                self.problem(
                    mark_of(data, key, of_key=True),
                    f"unknown key {key!r} (expected one of {', '.join(_SET_KEYS)})",
                )
        name = self.set_name(data)
        description = self.description(data, "the rule set")
        base, base_failed = self.base(data)
        if base is not None:
            self.schema = dict(base.facts)
            self.types = {type_name: dict(fields) for type_name, fields in base.field_types}
        self.facts(data)
        functions = list(base.functions) if base is not None else []
        functions += [f for f in self.functions(data) if f not in functions]
        if "functions" in data or (base is not None and base.functions):
            self.callable = set(functions) | _GENERIC
        if "rules" not in data and "extends" not in data:
            self.problem(data.mark, "expected a rules: list, got none")
        own = self.rules(data, "rules")
        replacements = self.rules(data, "replace")
        inherited = list(base.rules) if base is not None else []
        self.check_names(data, inherited, base, base_failed)
        by_name = {rule.name: rule for rule in replacements}
        drops = self.drops(data, base, base_failed)
        merged = [by_name.get(rule.name, rule) for rule in inherited if rule.name not in drops]
        merged += own
        return RuleSet(
            name,
            tuple(merged),
            description,
            tuple(self.schema.items()),
            tuple(functions),
            self.file,
            tuple((type_name, tuple(fields.items())) for type_name, fields in self.types.items() if fields),
        )

    def set_name(self, data: MarkedDict) -> str:
        name = data.get("name")
        if not isinstance(name, str) or not _RULE_NAME.match(name):
            self.problem(
                mark_of(data, "name") if "name" in data else data.mark,
                f"expected a rule set name (letters, digits, '_', '-', '.'), got {_short(name)}",
            )
            return "?"
        return name

    def description(self, data: MarkedDict, what: str) -> str:
        if "description" not in data:
            self.problem(data.mark, f"expected a description: line for {what}, got none")
            return ""
        description = data["description"]
        if not isinstance(description, str) or not description.strip():
            self.problem(
                mark_of(data, "description"),
                f"expected a description string, got {_short(description)}",
            )
            return ""
        if "\n" in description.strip():
            self.problem(
                mark_of(data, "description"),
                "expected a one-line description (use >- to fold long text)",
            )
        return description.strip()

    def check_names(self, data: MarkedDict, inherited: list[Rule], base: RuleSet | None, base_failed: bool) -> None:
        inherited_names = {rule.name for rule in inherited}
        seen: dict[str, Mark | None] = {}
        for rule_name, mark in self.raw_names(data, "rules"):
            self.rule_name = rule_name
            if rule_name in inherited_names:
                self.problem(
                    mark,
                    f"duplicate rule name {rule_name!r}: the base set has it "
                    "(put the rule under replace: to change it)",
                )
            elif rule_name in seen:
                self.problem(mark, f"duplicate rule name {rule_name!r} (first given at {seen[rule_name]})")
            seen.setdefault(rule_name, mark)
        replaced: dict[str, Mark | None] = {}
        for rule_name, mark in self.raw_names(data, "replace"):
            self.rule_name = rule_name
            if rule_name in replaced:
                self.problem(
                    mark,
                    f"duplicate rule name {rule_name!r} under replace: (first given at {replaced[rule_name]})",
                )
            elif base is not None and rule_name not in inherited_names:
                self.problem(
                    mark,
                    f"replace: the base set {base.name!r} has no rule {rule_name!r} (it has: {_names(inherited)})",
                )
            replaced.setdefault(rule_name, mark)
        self.rule_name = None
        for key in ("replace", "drop"):
            if key in data and base is None and not base_failed:
                self.problem(
                    mark_of(data, key, of_key=True),
                    f"{key}: needs extends: (there is no base set to {key} rules of)",
                )
        self.replaced = replaced

    def base(self, data: MarkedDict) -> tuple[RuleSet | None, bool]:
        """The base set and whether naming it failed (so replace/drop are not blamed too)."""
        if "extends" not in data:
            return None, False
        source = data["extends"]
        mark = mark_of(data, "extends")
        if not isinstance(source, str) or not source.strip():
            self.problem(
                mark,
                f"expected extends: to name a shipped rule set or a file, got {_short(source)}",
            )
            return None, True
        if len(self.chain) > MAX_EXTENDS:
            first, this = Path(self.chain[0]).name, Path(self.chain[-1]).name
            self.problem(
                mark,
                f"extends: expected a chain of at most {MAX_EXTENDS} extends, got more "
                f"({first} -> ... -> {this} -> {source})",
            )
            return None, True
        try:
            label, text = locate(source, self.folder)
        except RuleError as err:
            self.problem(mark, f"extends: {err}")
            return None, True
        if _identity(label) in self.chain:
            cycle = " -> ".join((*self.chain, _identity(label)))
            self.problem(mark, f"extends: {source!r} makes a cycle ({cycle})")
            return None, True
        try:
            return load_rule_set_text(text, label, self.registry, _chain=self.chain), False
        except RuleSetError as err:
            self.problem(mark, f"extends: the base set {source!r} has problems (listed below)")
            self.foreign(err.problems)
        except RuleError as err:
            self.problem(mark, f"extends: {err}")
        return None, True

    def facts(self, data: MarkedDict) -> None:
        if "facts" not in data:
            return
        facts = data["facts"]
        if not isinstance(facts, MarkedDict):
            self.problem(
                mark_of(data, "facts"),
                f"expected facts: to map each fact type to its field names, got {_short(facts)}",
            )
            return
        for type_name, fields in facts.items():
            mark = mark_of(facts, type_name)
            if not isinstance(type_name, str) or not _IDENT.match(type_name) or type_name in _RESERVED_TYPES:
                self.problem(
                    mark_of(facts, type_name, of_key=True),
                    f"expected a fact type name (an identifier, not test, not or as), got {type_name!r}",
                )
                continue
            if isinstance(fields, MarkedDict):
                self.typed_fields(type_name, fields)
                continue
            if not isinstance(fields, list) or not all(isinstance(f, str) and _IDENT.match(f) for f in fields):
                self.problem(
                    mark,
                    f"expected a list of field names for fact type {type_name!r}, got {_short(fields)}",
                )
                continue
            if len(set(fields)) != len(fields):
                self.problem(mark, f"fact type {type_name!r} names a field twice")
                continue
            self.schema[type_name] = tuple(map(sys.intern, fields))
            self.types.pop(type_name, None)

    def typed_fields(self, type_name: str, fields: MarkedDict) -> None:
        ok = True
        for field_name, type_text in fields.items():
            if not isinstance(field_name, str) or not _IDENT.match(field_name):
                self.problem(
                    mark_of(fields, field_name, of_key=True),
                    f"expected a field name (an identifier), got {field_name!r}",
                )
                ok = False
            elif type_text not in FIELD_TYPES:
                self.problem(
                    mark_of(fields, field_name),
                    f"expected the type of field {field_name!r} to be one of {', '.join(FIELD_TYPES)}, "
                    f"got {_short(type_text)}",
                )
                ok = False
        if ok:
            self.schema[type_name] = tuple(map(sys.intern, fields))
            self.types[type_name] = {name: kind for name, kind in fields.items() if kind != "any"}

    def functions(self, data: MarkedDict) -> list[str]:
        if "functions" not in data:
            return []
        names = data["functions"]
        if not isinstance(names, MarkedList):
            self.problem(
                mark_of(data, "functions"),
                f"expected functions: to be a list of function names, got {_short(names)}",
            )
            return []
        found = []
        for index, name in enumerate(names):
            if not isinstance(name, str) or name not in self.registry:
                known = ", ".join(self.registry) or "none"
                self.problem(mark_of(names, index), f"unknown function {name!r} (known: {known})")
            else:
                found.append(name)
        return found

    def drops(self, data: MarkedDict, base: RuleSet | None, base_failed: bool) -> set[str]:
        if "drop" not in data:
            return set()
        names = data["drop"]
        if not isinstance(names, MarkedList):
            self.problem(
                mark_of(data, "drop"),
                f"expected drop: to be a list of rule names, got {_short(names)}",
            )
            return set()
        inherited = [rule.name for rule in base.rules] if base is not None else []
        for index, name in enumerate(names):
            mark = mark_of(names, index)
            if not isinstance(name, str):
                self.problem(mark, f"expected a rule name to drop, got {_short(name)}")
            elif base is not None and name not in inherited:
                self.problem(
                    mark,
                    f"drop: the base set {base.name!r} has no rule {name!r} (it has: {', '.join(inherited)})",
                )
            elif name in self.replaced:
                self.problem(mark, f"drop: rule {name!r} is also under replace: (do one or the other)")
        return {name for name in names if isinstance(name, str)}

    def raw_names(self, data: MarkedDict, key: str) -> list[tuple[str, Mark | None]]:
        items = data.get(key)
        if not isinstance(items, MarkedList):
            return []
        return [
            (item["name"], mark_of(item, "name"))
            for item in items
            if isinstance(item, MarkedDict) and isinstance(item.get("name"), str)
        ]

    def rules(self, data: MarkedDict, key: str) -> list[Rule]:
        if key not in data:
            return []
        items = data[key]
        if not isinstance(items, MarkedList):
            self.problem(mark_of(data, key), f"expected {key}: to be a list of rules, got {_short(items)}")
            return []
        rules = []
        for index, item in enumerate(items):
            rule = self.rule(item, mark_of(items, index))
            self.rule_name = None
            if rule is not None:
                rules.append(rule)
        return rules

    # -- one rule -----------------------------------------------------------------

    def rule(self, item: Any, mark: Mark | None) -> Rule | None:
        if not isinstance(item, MarkedDict):
            self.problem(
                mark,
                f"expected a rule (a mapping with name, description, when, then), got {_short(item)}",
            )
            return None
        name = item.get("name")
        if not isinstance(name, str) or not _RULE_NAME.match(name):
            self.problem(
                mark_of(item, "name") if "name" in item else item.mark,
                f"expected a rule name (letters, digits, '_', '-', '.'), got {_short(name)}",
            )
            name = None
        self.rule_name = name
        for key in item:
            if key not in _RULE_KEYS:
                self.problem(
                    mark_of(item, key, of_key=True),
                    f"unknown key {key!r} (expected one of {', '.join(_RULE_KEYS)})",
                )
        description = self.description(item, "the rule")
        salience = item.get("salience", 0)
        if not isinstance(salience, int) or isinstance(salience, bool):
            self.problem(mark_of(item, "salience"), f"expected an integer salience, got {_short(salience)}")
            salience = 0
        when = self.listed(item, "when")
        then = self.listed(item, "then")
        values, facts = self.bound_names(when) if when is not None else (set(), {})
        conditions = [self.condition(when, i, values, facts) for i in range(len(when))] if when is not None else []
        # with no usable when:, the actions are still checked, but not for bindings
        self.lenient = when is None
        actions = [self.action(then, i, values, facts) for i in range(len(then))] if then is not None else []
        self.lenient = False
        self.retracted_twice(actions, then)
        if name is None or when is None or then is None or None in conditions or None in actions:
            return None
        return Rule(name, tuple(conditions), tuple(actions), salience, description, item.mark)  # type: ignore[arg-type]

    def retracted_twice(self, actions: list[Action | None], then: MarkedList | None) -> None:
        gone: set[str] = set()
        for index, action in enumerate(actions):
            names: tuple[str, ...] = ()
            if isinstance(action, Retract):
                names = action.bindings
            elif isinstance(action, Modify):
                names = (action.binding,)
            for name in names:
                if name in gone:
                    self.problem(
                        mark_of(then, index),
                        f"?{name} is already retracted by an earlier action of the rule",
                    )
            if isinstance(action, Retract):
                gone.update(action.bindings)

    def listed(self, item: MarkedDict, key: str) -> MarkedList | None:
        value = item.get(key)
        if not isinstance(value, MarkedList) or not value:
            self.problem(
                mark_of(item, key) if key in item else item.mark,
                f"expected {key}: to be a non-empty list, got {_short(value)}",
            )
            return None
        return value

    def bound_names(self, when: MarkedList) -> tuple[set[str], dict[str, str]]:
        """Value variables bound by the positive patterns, and fact variables (as:) with their types."""
        values: set[str] = set()
        facts: dict[str, str] = {}
        for entry in when:
            if not isinstance(entry, MarkedDict) or "test" in entry or "not" in entry:
                continue
            types = [key for key in entry if key != "as"]
            raw = entry.get("as")
            match = _VAR.match(raw) if isinstance(raw, str) else None
            if match and len(types) == 1:
                if match.group(1) in facts:
                    self.problem(mark_of(entry, "as"), f"?{match.group(1)} names two facts (as: given twice)")
                facts[match.group(1)] = types[0]
            for key, fields in entry.items():
                if key != "as" and isinstance(fields, dict):
                    values |= _pattern_variables(fields)
        return values, facts

    def condition(self, when: MarkedList, index: int, values: set[str], facts: dict[str, str]) -> Condition | None:
        entry = when[index]
        mark = mark_of(when, index)
        if not isinstance(entry, MarkedDict) or not entry:
            self.problem(
                mark,
                f"expected a pattern ({{TYPE: {{field: value}}}}), a test: or a not:, got {_short(entry)}",
            )
            return None
        if "test" in entry:
            if len(entry) != 1:
                self.problem(
                    mark,
                    f"expected test: alone in its entry, got keys {', '.join(map(str, entry))}",
                )
                return None
            node = self.expression(entry["test"], mark_of(entry, "test"), 0, values, facts)
            return Test(node, mark_of(entry, "test")) if node is not None else None
        if "not" in entry:
            if len(entry) != 1:
                self.problem(mark, f"expected not: alone in its entry, got keys {', '.join(map(str, entry))}")
                return None
            inner = entry["not"]
            if not isinstance(inner, MarkedDict) or "as" in inner:
                self.problem(
                    mark_of(entry, "not"),
                    f"expected not: to hold one pattern without as:, got {_short(inner)}",
                )
                return None
            local = set(values)
            for value in inner.values():
                if isinstance(value, dict):
                    local |= _pattern_variables(value)
            return self.pattern(inner, mark_of(entry, "not"), local, facts, negated=True)
        return self.pattern(entry, mark, values, facts, negated=False)

    def pattern(
        self, entry: MarkedDict, mark: Mark | None, values: set[str], facts: dict[str, str], *, negated: bool
    ) -> Pattern | None:
        types = [key for key in entry if key != "as"]
        if len(types) != 1:
            self.problem(
                mark,
                f"expected one fact type in a pattern, got {', '.join(map(str, types)) or 'none'}",
            )
            return None
        type_name = types[0]
        binding = None
        if "as" in entry:
            raw = entry["as"]
            match = _VAR.match(raw) if isinstance(raw, str) else None
            if match is None:
                self.problem(mark_of(entry, "as"), f"expected as: to be a ?variable, got {_short(raw)}")
                return None
            binding = sys.intern(match.group(1))
        fields = self.fields(entry, type_name, type_name, values, facts)
        if fields is None:
            return None
        return Pattern(type_name, fields, binding, negated, mark_of(entry, type_name, of_key=True))

    def fields(
        self, entry: MarkedDict, key: Any, type_name: Any, values: set[str], facts: dict[str, str]
    ) -> tuple[tuple[str, Term], ...] | None:
        type_mark = mark_of(entry, key, of_key=True)
        if not isinstance(type_name, str) or not _IDENT.match(type_name) or type_name in _RESERVED_TYPES:
            self.problem(
                type_mark,
                f"expected a fact type name (an identifier, not test, not or as), got {type_name!r}",
            )
            return None
        known = self.schema.get(type_name)
        if self.schema and known is None:
            self.problem(type_mark, f"unknown fact type {type_name!r} (declared: {', '.join(self.schema)})")
            return None
        raw = entry[key]
        if raw is None:
            return ()
        if not isinstance(raw, MarkedDict):
            self.problem(
                mark_of(entry, key),
                f"expected the fields of {type_name!r} as a mapping, got {_short(raw)}",
            )
            return None
        types = self.types.get(type_name, {})
        result = []
        ok = True
        for field_name, value in raw.items():
            if known is not None and field_name not in known:
                self.problem(
                    mark_of(raw, field_name, of_key=True),
                    f"fact type {type_name!r} has no field {field_name!r} (fields: {', '.join(known)})",
                )
                ok = False
                continue
            if not isinstance(field_name, str) or not _IDENT.match(field_name):
                self.problem(
                    mark_of(raw, field_name, of_key=True),
                    f"expected a field name (an identifier), got {field_name!r}",
                )
                ok = False
                continue
            term = self.term(value, mark_of(raw, field_name), values, facts)
            if term is None:
                ok = False
                continue
            kind = types.get(field_name)
            if term.kind == "literal" and kind is not None and not is_of_type(term.value, kind):
                self.problem(
                    mark_of(raw, field_name),
                    f"field {field_name!r} of {type_name!r} expected {_article(kind)}, got {_short(value)}",
                )
                ok = False
                continue
            result.append((sys.intern(field_name), term))  # interned: compared by identity first
        return tuple(result) if ok else None

    def term(
        self, value: Any, mark: Mark | None, values: set[str], facts: dict[str, str]
    ) -> Term | None:
        if isinstance(value, str):
            if value.startswith("?"):
                match = _VAR.match(value)
                if match is None:
                    self.problem(mark, f"expected a variable name after '?', got {value!r}")
                    return None
                if match.group(1) in facts:
                    self.problem(mark, f"?{match.group(1)} names a fact (as:), not a value")
                    return None
                if match.group(1) not in values and not self.lenient:
                    self.problem(mark, f"variable {value} is not bound by any pattern of the rule")
                    return None
                return Term("var", sys.intern(match.group(1)), None, mark)
            if value.startswith("="):
                node = self.expression(value[1:], mark, 1, values, facts)
                return Term("expr", None, node, mark) if node is not None else None
            return Term("literal", value, None, mark)
        if isinstance(value, _SCALARS):
            return Term("literal", value, None, mark)
        if isinstance(value, list) and all(isinstance(v, _SCALARS) and not isinstance(v, MarkedDict) for v in value):
            if any(isinstance(v, str) and v.startswith(("?", "=")) for v in value):
                self.problem(
                    mark,
                    f"a list holds literals only, got {_short(value)}; write '= [?a, ?b]' for a vector of values",
                )
                return None
            return Term("literal", tuple(value), None, mark)
        if isinstance(value, list) and any(isinstance(v, dict) and len(v) == 1 and None in v.values() for v in value):
            self.problem(
                mark,
                f"write each ?variable in quotes: inside [...] YAML reads ?x as a key {_short(value)}",
            )
            return None
        self.problem(
            mark,
            "expected a literal (string, number, true/false, null, list of them), a ?variable "
            f"or an '= expression', got {_short(value)}",
        )
        return None

    def expression(
        self, text: Any, mark: Mark | None, offset: int, values: set[str], facts: dict[str, str]
    ) -> ex.Node | None:
        if not isinstance(text, str):
            self.problem(mark, f"expected an expression (a string), got {_short(text)}")
            return None
        try:
            node = ex.parse(text)
        except ExpressionError as err:
            self.problem(
                self._shift(mark, offset + err.column - 1),
                f"bad expression {_short(text.strip())}: {err.message}",
            )
            return None
        problems = ex.check(node, self.registry, ex.variables(node) if self.lenient else values | set(facts))
        for column, message in problems:
            self.problem(self._shift(mark, offset + column - 1), message)
        if self.callable is not None:
            for call in ex.walk(node):
                if isinstance(call, ex.Call) and call.name in self.registry and call.name not in self.callable:
                    problems.append((call.column, f"function {call.name!r} is called but not listed under functions:"))
                    self.problem(self._shift(mark, offset + call.column - 1), problems[-1][1])
        misused = [n for n in ex.walk(node) if isinstance(n, ex.Var) and n.name in facts]
        for var in misused:
            self.problem(
                self._shift(mark, offset + var.column - 1),
                f"?{var.name} names a fact (as:), not a value",
            )
        if problems or misused:
            return None
        return node

    def action(self, then: MarkedList, index: int, values: set[str], facts: dict[str, str]) -> Action | None:
        entry = then[index]
        mark = mark_of(then, index)
        if not isinstance(entry, MarkedDict) or len(entry) != 1:
            self.problem(mark, f"expected one action (assert:, retract: or modify:), got {_short(entry)}")
            return None
        (verb,) = entry
        body = entry[verb]
        body_mark = mark_of(entry, verb)
        if verb == "assert":
            if not isinstance(body, MarkedDict) or len(body) != 1:
                self.problem(body_mark, f"expected assert: {{TYPE: {{field: value}}}}, got {_short(body)}")
                return None
            (type_name,) = body
            fields = self.fields(body, type_name, type_name, values, facts)
            return Assert(type_name, fields, body_mark) if fields is not None else None
        if verb == "retract":
            return self.retract(body, body_mark, facts)
        if verb == "modify":
            if not isinstance(body, MarkedDict) or len(body) != 1:
                self.problem(body_mark, f"expected modify: {{?f: {{field: value}}}}, got {_short(body)}")
                return None
            (raw,) = body
            match = _VAR.match(raw) if isinstance(raw, str) else None
            if match is None or (match.group(1) not in facts and not self.lenient):
                self.problem(
                    mark_of(body, raw, of_key=True),
                    f"expected modify: to name a fact matched with as: ?f, got {_short(raw)}",
                )
                return None
            if not isinstance(body[raw], MarkedDict) or not body[raw]:
                self.problem(
                    mark_of(body, raw),
                    f"expected the fields to change as a non-empty mapping, got {_short(body[raw])}",
                )
                return None
            if match.group(1) not in facts:  # lenient: no pattern to say the fact's type
                return None
            fields = self.fields(body, raw, facts[match.group(1)], values, facts)
            return Modify(sys.intern(match.group(1)), fields, body_mark) if fields is not None else None
        self.problem(
            mark_of(entry, verb, of_key=True),
            f"unknown action {verb!r} (expected assert, retract or modify)",
        )
        return None

    def retract(self, body: Any, body_mark: Mark | None, facts: dict[str, str]) -> Retract | None:
        items = body if isinstance(body, list) else [body]
        names = []
        for position, raw in enumerate(items):
            place = mark_of(body, position) if isinstance(body, MarkedList) else body_mark
            if isinstance(raw, dict) and len(raw) == 1 and None in raw.values():
                self.problem(
                    place,
                    f"write '?{next(iter(raw))}' in quotes: inside [...] YAML reads ?x as a key",
                )
                return None
            match = _VAR.match(raw) if isinstance(raw, str) else None
            if match is None or (match.group(1) not in facts and not self.lenient):
                self.problem(place, f"expected retract: to name facts matched with as: ?f, got {_short(raw)}")
                return None
            names.append(sys.intern(match.group(1)))
        if not names:
            self.problem(body_mark, "expected retract: to name at least one fact, got none")
            return None
        return Retract(tuple(names), body_mark)


def _pattern_variables(fields: dict[Any, Any]) -> set[str]:
    found = set()
    for value in fields.values():
        match = _VAR.match(value) if isinstance(value, str) else None
        if match:
            found.add(match.group(1))
    return found


def _short(value: Any) -> str:
    text = repr(_plain(value))
    return text if len(text) <= 60 else text[:57] + "..."


def _plain(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


def _kind(value: Any) -> str:
    """What a value is, without its content."""
    if value is None:
        return "nothing (an empty document)"
    if isinstance(value, str):
        return "text (a single scalar)"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float)):
        return "a number"
    if isinstance(value, list):
        return "a list"
    return f"a {type(value).__name__}"


def _names(rules: list[Rule]) -> str:
    return ", ".join(rule.name for rule in rules) or "none"


def _article(kind: str) -> str:
    return f"an {kind}" if kind[0] in "aeiou" else f"a {kind}"
