"""A rule set compiled against a function registry: join plans of closures, ready to run.

- :func:`compile_rule_set` -- a :class:`~rules.model.RuleSet` to a :class:`Program`.
- :class:`Program` -- the compiled rules (reusable by any number of engines), the
  working-memory indexes they need, and which rules a retraction may unblock.
- :class:`CompiledRule` -- one rule: a join plan per anchor position (the pattern whose
  fact is newest is matched first, then the others in pattern order), the ``not:``
  patterns, the tests no pattern makes decidable, and the actions.
- :class:`Step` -- one pattern in a plan. Its candidates come from one index lookup on
  the fields already fixed (literals, and variables bound by earlier steps), so only
  the new bindings and the expression checks are left to do per candidate.
- :class:`AnchorTable` -- per fact type, the rule positions a new fact may anchor,
  grouped by the index probe that tells whether an older partner exists;
  :class:`TriggerTable` -- the same anchors flattened for the engine's assert loop, in
  the order the agenda needs them.
"""

from __future__ import annotations

import dataclasses
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from marked_yaml.reader import Mark
from rules import expressions as ex
from rules.functions import FunctionRegistry
from rules.memory import NEVER, PUSH, UNLESS_FIRST, key_function
from rules.model import Assert, Pattern, Retract, Rule, RuleSet, Term, Test

__all__ = [
    "Program",
    "CompiledRule",
    "Step",
    "CompiledAction",
    "AnchorTable",
    "TriggerTable",
    "Layout",
    "compile_rule_set",
    "runs",
]

Check = Callable[[dict[str, Any]], Any]


@dataclass(slots=True)
class Step:
    """Match one pattern.

    ``key_fields`` are looked up in the index of that name, with the key built from
    ``key_parts`` (``(True, var)`` a bound variable, ``(False, value)`` a literal);
    ``consts`` are what an anchor (a fact given, not looked up) must pass; ``binds``
    are (field, variable) pairs first bound here and ``same`` the fields that repeat a
    variable bound in this same pattern; ``checks`` are the expression terms and tests
    that become decidable here, ``places`` their mark and text by ``id``.
    """

    type: str
    position: int
    binding: str | None
    key_fields: tuple[str, ...]
    key_parts: tuple[tuple[bool, Any], ...]
    consts: tuple[tuple[str, Any], ...]
    same: tuple[tuple[str, str], ...]
    binds: tuple[tuple[str, str], ...]
    checks: list[Check] = field(default_factory=list)
    places: dict[int, tuple[Mark | None, Text]] = field(default_factory=dict)
    fact_key: str = ""
    table: int = -1  # the working-memory index to look in (-1: all facts of the type)
    key: Callable[[dict[str, Any]], tuple[Any, ...]] | None = None  # bindings -> the index key
    complete: bool = False  # the type is declared: its facts have every field
    bind: Callable[[dict[str, Any], Any], dict[str, Any]] = field(init=False)  # (fields, fact) -> bindings
    spec: tuple[Any, ...] = ()  # what a join step reads, in one tuple (see _join_spec)

    def __post_init__(self) -> None:
        self.fact_key = fact_key(self.position)
        self.key = key_function(self.key_parts, complete=True)  # the variables read are bound
        self.bind = _binder(self.binds, self.fact_key, self.binding, self.complete)


def _binder(
    binds: tuple[tuple[str, str], ...], key: str, binding: str | None, complete: bool
) -> Callable[[dict[str, Any], Any], dict[str, Any]]:
    """The bindings an anchor starts: its bound fields, and the fact under its key (and its ``as:``).

    The common shapes are written out: a dict display costs a third of a loop of stores.
    """
    if len(binds) == 1 and binding is None and complete:
        ((name, var),) = binds
        return lambda fields, fact: {var: fields[name], key: fact}
    if len(binds) == 1 and binding is not None and complete:
        ((name, var),) = binds
        return lambda fields, fact: {var: fields[name], key: fact, binding: fact}
    if len(binds) == 2 and binding is not None and complete:
        (name_a, var_a), (name_b, var_b) = binds
        return lambda fields, fact: {var_a: fields[name_a], var_b: fields[name_b], key: fact, binding: fact}
    if len(binds) == 2 and binding is None and complete:
        (name_a, var_a), (name_b, var_b) = binds
        return lambda fields, fact: {var_a: fields[name_a], var_b: fields[name_b], key: fact}

    def bind(fields: dict[str, Any], fact: Any) -> dict[str, Any]:
        b = {var: fields.get(name) for name, var in binds}
        b[key] = fact
        if binding is not None:
            b[binding] = fact
        return b

    return bind


@dataclass(slots=True)
class CompiledAction:
    """``kind`` assert/retract/modify; ``target`` the fact type or the fact variable(s).

    ``consts`` is the template of an asserted fact's fields: for a declared type every
    declared field in order (null unless a literal), so the result needs no filling in;
    ``copies`` (field, variable) and ``computed`` (field, closure) complete it.
    """

    kind: str
    target: Any
    consts: dict[str, Any]
    copies: tuple[tuple[str, str], ...]
    computed: tuple[tuple[str, Check], ...]
    mark: Mark | None
    text: Text


@dataclass(slots=True)
class CompiledRule:
    """One rule ready to run (see the module)."""

    rule: Rule
    rank: int
    plans: list[list[Step]]
    negatives: list[Step]
    final_checks: list[Check]
    final_places: dict[int, tuple[Mark | None, Text]]
    actions: list[CompiledAction]
    fact_keys: tuple[str, ...] = ()
    #: 1 or 2: that many positive patterns and nothing to check after the last (no
    #: leftover test, no ``not:``), the shapes the engine matches without a generator; else 0.
    shape: int = 0
    #: Per anchor position of a two-pattern rule: the partner's tests compiled on the
    #: two facts' fields, ``(anchor fields, partner fields)`` -> true (None: nothing to
    #: test; False: the plan is not of that kind, its candidates are tested on bindings).
    pair_tests: list[Any] = field(default_factory=list)
    #: no ``modify:`` among the actions (the engine's quiet firing needs only retract and assert)
    asserts_only: bool = False
    #: per anchor position of a two-pattern rule with a pair test (see ``pair_tests``) and
    #: only asserts and retracts: the actions on (anchor, partner) and their fields, as
    #: ``(action, sides retracted, copies (field, side, field), computed (field, closure))``
    pair_actions: list[Any] = field(default_factory=list)

    def __post_init__(self) -> None:
        simple = not (self.final_checks or self.negatives)
        self.shape = len(self.plans) if simple and len(self.plans) in (1, 2) else 0
        self.asserts_only = all(action.kind in ("assert", "retract") for action in self.actions)

    @property
    def name(self) -> str:
        return self.rule.name

    @property
    def salience(self) -> int:
        return self.rule.salience


#: One anchor: (salience, rank, position, rule, literals left to check).
Anchor = tuple[int, int, int, "CompiledRule", tuple[tuple[str, Any], ...]]

#: Anchors that share a probe: (fact type, index, key function of the new fact's
#: fields, anchors), the probe's parts None when the plans have one step. A probe looks
#: up the bucket of the plans' second step: if it holds no fact but the new one, none of
#: these entries could ever yield (later facts are newer than the anchor), so none is
#: pushed.
AnchorGroup = tuple[Any, int, Any, list[Anchor]]


@dataclass
class AnchorTable:
    """The anchors of one fact type, split on the literal field most of them test."""

    field: str | None
    by_value: dict[Any, list[AnchorGroup]]
    rest: list[AnchorGroup]
    #: the probes' key functions that read the new fact's own bucket (see AnchorGroup)
    own: list[Any] = dataclasses.field(default_factory=list)


#: An index probe shared by triggers: (fact type, index, key function of the new fact's
#: fields, own bucket?) (see AnchorGroup).
Probe = tuple[str, int, Callable[[Any], tuple[Any, ...]], bool]

#: One trigger: (rank, position, rule, literals left to check, probe or None, end), where
#: ``end`` is the index after the run of consecutive triggers sharing the probe (all of
#: them are skipped when the probe finds no partner).
Trigger = tuple[int, int, "CompiledRule", tuple[tuple[str, Any], ...], Probe | None, int]


@dataclass(slots=True)
class TriggerTable:
    """The anchors of one fact type as flat tuples, in increasing (rank, position) order.

    ``by_value[v]`` holds the triggers of a fact whose ``field`` is ``v`` (those split on
    it and the rest); ``rest`` those of any other fact. In that order a fact's triggers
    are tried when it reaches the top of the agenda; consecutive triggers of one probe
    share the probe object, so its lookup is made once.
    """

    field: str | None
    by_value: dict[Any, tuple[Trigger, ...]]
    rest: tuple[Trigger, ...]
    #: the same triggers as routes for the engine's loop: (triggers, and if they all share
    #: one probe, its fact type, index and key function, else None, -2, None), or None
    #: when there are no triggers
    routes: dict[Any, Any] = dataclasses.field(default_factory=dict)
    rest_route: Any = None

    def __post_init__(self) -> None:
        self.routes = {value: _route(triggers) for value, triggers in self.by_value.items()}
        self.rest_route = _route(self.rest)

    def of(self, fields: Any) -> tuple[Trigger, ...]:
        """The triggers of a fact with these fields."""
        if self.field is None:
            return self.rest
        return self.by_value.get(fields.get(self.field), self.rest)

    def only(self, keep: Callable[[Trigger], bool]) -> TriggerTable | None:
        """The triggers ``keep`` accepts, or None if there are none."""
        by_value = {value: runs(list(filter(keep, found))) for value, found in self.by_value.items()}
        rest = runs(list(filter(keep, self.rest)))
        if not rest and not any(by_value.values()):
            return None
        return TriggerTable(self.field, by_value, rest)


@dataclass(slots=True)
class Layout:
    """The agenda's stacks under a strategy that has levels (see :mod:`rules.agenda`).

    ``level_of[rank]`` is the stack of a rule's entries, stacks numbered in the order they
    fire; ``tables[level]`` the triggers of each fact type at that level; ``type_levels``
    the levels a new fact of a type goes on.
    """

    level_of: list[int]
    tables: list[dict[str, TriggerTable]]
    type_levels: dict[str, tuple[int, ...]]
    #: per level and fact type, which new facts the level's stack need not get (see :func:`gate`)
    gates: list[dict[str, Any]] = dataclasses.field(default_factory=list)


@dataclass
class Program:
    """A compiled rule set: its rules, the indexes per fact type, and the rules ``not:`` makes sensitive.

    ``indexes`` lists the (fact type, field names) pairs to index facts by, in the
    order of the ids the steps' ``table`` refer to; every type is also kept by type alone.
    ``anchors`` and ``triggers`` say what a new fact may start (the same anchors, grouped
    and flattened).
    """

    rule_set: RuleSet
    rules: list[CompiledRule]
    indexes: tuple[tuple[str, tuple[str, ...]], ...]
    negative_types: dict[str, list[CompiledRule]]
    anchors: dict[str, AnchorTable] = field(default_factory=dict)
    triggers: dict[str, TriggerTable] = field(default_factory=dict)
    _layouts: dict[Any, Layout | None] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        if self.anchors and not self.triggers:
            self.triggers = {name: _triggers(table) for name, table in self.anchors.items()}

    def layout(self, strategy: Any) -> Layout | None:
        """The stacks for ``strategy`` (made once per kind of strategy), or None if it has no ``level``."""
        kind = type(strategy)
        if kind not in self._layouts:
            level = getattr(strategy, "level", None)
            self._layouts[kind] = _layout(self, level) if level is not None else None
        return self._layouts[kind]

    @property
    def name(self) -> str:
        return self.rule_set.name


class Text:
    """A prefix and a rule part, written out only when an error message needs them (not at compile time)."""

    __slots__ = ("prefix", "part")

    def __init__(self, prefix: str, part: Any) -> None:
        self.prefix = prefix
        self.part = part

    def __str__(self) -> str:
        part = self.part
        return self.prefix + (part.text() if isinstance(part, Term) else str(part))


def fact_key(position: int) -> str:
    """Where the fact matched by pattern ``position`` is kept in the bindings (not a variable name)."""
    return sys.intern(f"#{position}")


def _field_check(key: str, name: str, fn: Check) -> Check:
    return lambda b: b[key].fields.get(name) == fn(b)


def _compiled(node: ex.Node, registry: FunctionRegistry, cache: dict[int, Check]) -> Check:
    """The closure of ``node``, made once per rule (every plan of the rule shares it)."""
    found = cache.get(id(node))
    if found is None:
        found = cache[id(node)] = ex.compile_node(node, registry)
    return found


def _step(
    pattern: Pattern,
    position: int,
    bound: set[str],
    registry: FunctionRegistry,
    cache: dict[int, Check],
    schema: dict[str, tuple[str, ...]],
) -> tuple[Step, list[tuple[set[str], Check, Mark | None, Text]]]:
    """A step for ``pattern`` given the variables bound before it; also its expression terms."""
    keyed: dict[str, tuple[bool, Any]] = {}
    consts: list[tuple[str, Any]] = []
    same: list[tuple[str, str]] = []
    binds: list[tuple[str, str]] = []
    local: set[str] = set()
    exprs = []
    for name, term in pattern.fields:
        if term.kind == "literal":
            consts.append((name, term.value))
            keyed.setdefault(name, (False, term.value))
        elif term.kind == "var":
            if term.value in bound:  # equality guaranteed by the index lookup
                keyed.setdefault(name, (True, term.value))
            elif term.value in local:
                same.append((name, term.value))
            else:
                binds.append((name, term.value))
                local.add(term.value)
        elif term.node is not None:
            key = id(term)
            check = cache.get(key)
            if check is None:
                check = cache[key] = _field_check(fact_key(position), name, _compiled(term.node, registry, cache))
            exprs.append((ex.variables(term.node), check, term.mark, Text(f"{name}: ", term)))
    fields = tuple(sorted(keyed))
    step = Step(
        pattern.type,
        position,
        pattern.binding,
        fields,
        tuple(keyed[name] for name in fields),
        tuple(consts),
        tuple(same),
        tuple(binds),
        complete=pattern.type in schema,
    )
    return step, exprs


def _plan(
    rule: Rule,
    patterns: tuple[Pattern, ...],
    order: list[int],
    registry: FunctionRegistry,
    cache: dict[int, Check],
    schema: dict[str, tuple[str, ...]],
) -> tuple[list[Step], list[Any]]:
    pending: list[tuple[set[str], Check, Mark | None, Text]] = [
        (ex.variables(t.node), _compiled(t.node, registry, cache), t.mark, Text("test: ", t))
        for t in rule.conditions
        if isinstance(t, Test)
    ]
    bound: set[str] = set()
    steps = []
    for position in order:
        step, exprs = _step(patterns[position], position, bound, registry, cache, schema)
        bound |= {var for _, var in step.binds}
        pending.extend(exprs)
        ready = [item for item in pending if item[0] <= bound]
        pending = [item for item in pending if not item[0] <= bound]
        step.checks = [item[1] for item in ready]
        step.places = {id(item[1]): (item[2], item[3]) for item in ready}
        steps.append(step)
    return steps, pending


def _actions(rule: Rule, registry: FunctionRegistry, schema: dict[str, tuple[str, ...]]) -> list[CompiledAction]:
    actions = []
    for action in rule.actions:
        if isinstance(action, Retract):
            actions.append(CompiledAction("retract", action.bindings, {}, (), (), action.mark, Text("", action)))
            continue
        declared = schema.get(action.type) if isinstance(action, Assert) else None
        consts: dict[str, Any] = dict.fromkeys(declared) if declared is not None else {}
        copies: list[tuple[str, str]] = []
        computed: list[tuple[str, Check]] = []
        for name, term in action.fields:
            if term.kind == "literal":
                consts[name] = term.value
            elif term.kind == "var":
                copies.append((name, term.value))
            elif term.node is not None:
                computed.append((name, ex.compile_node(term.node, registry)))
        target = action.type if isinstance(action, Assert) else action.binding
        kind = "assert" if isinstance(action, Assert) else "modify"
        compiled = CompiledAction(kind, target, consts, tuple(copies), tuple(computed), action.mark, Text("", action))
        actions.append(compiled)
    return actions


def compile_rule_set(rule_set: RuleSet, registry: FunctionRegistry) -> Program:
    """Compile every rule of a loaded (hence checked) rule set against ``registry``.

    Example
    -------
    >>> from rules import generic_functions, load_rule_set_text
    >>> text = '''
    ... name: demo
    ... description: one rule
    ... rules:
    ...   - name: r
    ...     description: a to b
    ...     when: [{a: {x: "?x"}}]
    ...     then: [{assert: {b: {y: "= ?x + 1"}}}]
    ... '''
    >>> program = compile_rule_set(load_rule_set_text(text, "demo.yaml", generic_functions()), generic_functions())
    >>> [rule.name for rule in program.rules], program.indexes
    (['r'], ())
    """
    rules = []
    schema = rule_set.fact_fields()
    indexes: dict[tuple[str, tuple[str, ...]], int] = {}
    negative_types: dict[str, list[CompiledRule]] = {}
    for rank, rule in enumerate(rule_set.rules):
        patterns = rule.patterns
        count = len(patterns)
        plans = []
        leftover: list[Any] = []
        cache: dict[int, Check] = {}
        for k in range(count):
            order = [k] + [i for i in range(count) if i != k]
            steps, leftover = _plan(rule, patterns, order, registry, cache, schema)
            plans.append(steps)
        if count == 0:
            _, leftover = _plan(rule, patterns, [], registry, cache, schema)
        bound = {term.value for p in patterns for _, term in p.fields if term.kind == "var"}
        negatives = []
        for condition in rule.conditions:
            if isinstance(condition, Pattern) and condition.negated:
                step, exprs = _step(condition, -1, bound, registry, cache, schema)
                step.checks = [item[1] for item in exprs]
                step.places = {id(item[1]): (item[2], item[3]) for item in exprs}
                negatives.append(step)
        compiled = CompiledRule(
            rule,
            rank,
            plans,
            negatives,
            [item[1] for item in leftover],
            {id(item[1]): (item[2], item[3]) for item in leftover},
            _actions(rule, registry, schema),
            tuple(fact_key(i) for i in range(count)),
        )
        if compiled.shape == 2:
            compiled.pair_tests = [_pair_test(plan, registry) for plan in plans]
            if compiled.asserts_only and all(test is not False for test in compiled.pair_tests):
                compiled.pair_actions = [_pair_actions(compiled, plan, registry) for plan in plans]
        rules.append(compiled)
        leftovers = bool(compiled.final_checks or compiled.negatives)
        for plan in plans:
            for i, step in enumerate(plan):
                step.spec = _join_spec(step, i, len(plan), leftovers)
        for step in [*negatives, *(s for plan in plans for s in plan[1:])]:
            if step.key_fields:
                step.table = indexes.setdefault((step.type, step.key_fields), len(indexes))
        for step in negatives:
            sensitive = negative_types.setdefault(step.type, [])
            if compiled not in sensitive:
                sensitive.append(compiled)
    return Program(rule_set, rules, tuple(indexes), negative_types, _anchor_tables(rules, set(schema), indexes))


def _pair_test(plan: list[Step], registry: FunctionRegistry) -> Any:
    """The tests of a two-pattern plan's second step on ``(anchor fields, partner fields)`` (see CompiledRule).

    Only for declared facts (every field is there to read), an anchor with nothing of
    its own to check, and a partner whose checks are all ``test:`` conditions; else False.
    """
    anchor, partner = plan
    if not (anchor.complete and partner.complete) or anchor.same or anchor.checks:
        return False
    slots = {var: (0, name) for name, var in anchor.binds}
    slots.update({var: (1, name) for name, var in partner.binds})
    tests: list[Check] = []
    for name, var in partner.same:
        tests.append(_same_field(name, slots[var][1]))
    for check in partner.checks:
        part = partner.places[id(check)][1].part
        if not isinstance(part, Test):
            return False  # an expression term (``cv: "= ..."``): read through the bindings
        tests.append(ex.compile_node(part.node, registry, slots))
    if not tests:
        return None
    if len(tests) == 1:
        return tests[0]

    def every(e: Any) -> bool:
        for test in tests:
            if not test(e):
                return False
        return True

    return every


def _pair_actions(rule: CompiledRule, plan: list[Step], registry: FunctionRegistry) -> list[Any]:
    """A two-pattern rule's actions reading the anchor (side 0) and its partner (side 1), for one plan."""
    anchor, partner = plan
    slots = {var: (0, name) for name, var in anchor.binds}
    slots.update({var: (1, name) for name, var in partner.binds})
    sides = {anchor.binding: 0, partner.binding: 1}
    found: list[Any] = []
    for action, source in zip(rule.actions, rule.rule.actions, strict=True):
        if action.kind == "retract":
            found.append((action, tuple(sides[name] for name in action.target), (), ()))
            continue
        copies = tuple((name, *slots[var]) for name, var in action.copies)
        terms = dict(getattr(source, "fields", ()))
        computed = tuple((name, ex.compile_node(terms[name].node, registry, slots)) for name, _ in action.computed)
        found.append((action, (), copies, computed))
    return found


def _same_field(name: str, first: str) -> Callable[[Any], bool]:
    """A partner's field repeating a variable it binds in another field."""
    return lambda e: e[1][name] == e[1][first]


def _join_spec(step: Step, i: int, count: int, leftovers: bool) -> tuple[Any, ...]:
    """(binds, the one bind's field and variable or None, same, checks, fact key, as: name,
    last step?, may meet a fact used before?, tests or not: left after the last step?)."""
    one_field, one_var = step.binds[0] if len(step.binds) == 1 else (None, None)
    last = i + 1 == count
    return (step.binds, one_field, one_var, step.same, step.checks, step.fact_key, step.binding, last, i > 1, leftovers)


def _probe(plan: list[Step]) -> tuple[Any, int, Any]:
    if len(plan) < 2:
        return (None, -1, None)
    first, second = plan[0], plan[1]
    fields_of = {var: name for name, var in first.binds}
    recipe = tuple((True, fields_of[part]) if is_var else (False, part) for is_var, part in second.key_parts)
    return (second.type, second.table, recipe)


def _anchor_tables(
    rules: list[CompiledRule], declared: set[str], indexes: dict[tuple[str, tuple[str, ...]], int]
) -> dict[str, AnchorTable]:
    by_type: dict[str, list[tuple[CompiledRule, int, Step, Any]]] = {}
    for rule in rules:
        for position, plan in enumerate(rule.plans):
            by_type.setdefault(plan[0].type, []).append((rule, position, plan[0], _probe(plan)))
    tables = {}
    for type_name, entries in by_type.items():
        counts: dict[str, int] = {}
        for _, _, step, _ in entries:
            for name, _ in step.consts:
                counts[name] = counts.get(name, 0) + 1
        split = max(counts, key=lambda name: counts[name]) if counts else None
        grouped: dict[Any, dict[Any, list[Anchor]]] = {}
        rest: dict[Any, list[Anchor]] = {}
        for rule, position, step, probe in entries:
            consts = dict(step.consts)
            if split is not None and split in consts:
                value = consts.pop(split)
                groups = grouped.setdefault(value, {})
                probe = _reading(probe, split, value)
            else:
                groups = rest
            groups.setdefault(probe, []).append((rule.salience, rule.rank, position, rule, tuple(consts.items())))

        complete = type_name in declared  # a declared fact has every declared field
        own = [(table, tuple((True, name) for name in fields))
               for (kind, fields), table in indexes.items() if kind == type_name]
        own_key = (type_name, *own[0]) if len(own) == 1 else None  # the memory reads one index without a loop
        own_probes: list[Any] = []
        by_value = {value: _finished(groups, complete, own_key, own_probes) for value, groups in grouped.items()}
        tables[type_name] = AnchorTable(split, by_value, _finished(rest, complete, own_key, own_probes), own_probes)
    return tables


def _reading(probe: tuple[Any, int, Any], split: str, value: Any) -> tuple[Any, int, Any]:
    """The probe with a literal equal to the split value read from the split field instead.

    Every fact these anchors see has that value there, so the key is the same; a key of
    field reads only is made by ``operator.itemgetter``, in C.
    """
    kind, table, recipe = probe
    if recipe is None:
        return probe
    parts = tuple((True, split) if not read and type(part) is type(value) and part == value else (read, part)
                  for read, part in recipe)
    return (kind, table, parts)


def _finished(groups: dict[Any, list[Anchor]], complete: bool, own_key: Any, own: list[Any]) -> list[AnchorGroup]:
    """The groups with their probes' key functions; those of the fact's own bucket (``own_key``) also in ``own``."""
    found: list[AnchorGroup] = []
    for (kind, table, recipe), anchors in groups.items():
        key_of = key_function(recipe, complete=complete) if recipe is not None else None
        if key_of is not None and (kind, table, recipe) == own_key:
            own.append(key_of)
        found.append((kind, table, key_of, anchors))
    return found


def _triggers(table: AnchorTable) -> TriggerTable:
    def flat(groups: list[AnchorGroup]) -> list[Trigger]:
        found: list[Trigger] = []
        for kind, index, key_of, anchors in groups:
            own = any(key_of is known for known in table.own)
            probe: Probe | None = (kind, index, key_of, own) if key_of is not None else None
            found.extend((rank, position, rule, consts, probe, 0) for _, rank, position, rule, consts in anchors)
        return found

    def ordered(triggers: list[Trigger]) -> tuple[Trigger, ...]:
        return runs(sorted(triggers, key=lambda t: (t[0], t[1])))

    rest = flat(table.rest)
    by_value = {value: ordered(flat(groups) + rest) for value, groups in table.by_value.items()}
    return TriggerTable(table.field, by_value, ordered(rest))


def _route(triggers: tuple[Trigger, ...]) -> Any:
    if not triggers:
        return None
    probe = triggers[0][4]
    if probe is not None and triggers[0][5] == len(triggers):  # one probe for all: the engine asks it first
        return (triggers, probe[0], probe[1], probe[2])
    return (triggers, None, -2, None)


def runs(triggers: list[Trigger]) -> tuple[Trigger, ...]:
    """The triggers with each one's ``end``: the index after the run of those sharing its probe."""
    found = []
    end = len(triggers)
    for index in range(len(triggers) - 1, -1, -1):
        rank, position, rule, consts, probe, _ = triggers[index]
        if index + 1 < len(triggers) and (probe is None or triggers[index + 1][4] is not probe):
            end = index + 1
        found.append((rank, position, rule, consts, probe, end))
    return tuple(reversed(found))


def _layout(program: Program, level: Callable[[int, int], Any]) -> Layout:
    keys = [level(rule.salience, rule.rank) for rule in program.rules]
    order = sorted(set(keys))
    level_of = [order.index(key) for key in keys]
    tables: list[dict[str, TriggerTable]] = [{} for _ in order]
    type_levels: dict[str, tuple[int, ...]] = {}
    for type_name, table in program.triggers.items():
        found = []
        for number in range(len(order)):
            part = table.only(lambda trigger, number=number: level_of[trigger[0]] == number)  # type: ignore[misc]
            if part is not None:
                tables[number][type_name] = part
                found.append(number)
        type_levels[type_name] = tuple(found)
    gates = [{type_name: gate(table) for type_name, table in level.items()} for level in tables]
    return Layout(level_of, tables, type_levels, gates)


#: What a stack's gate says of a new fact (rules.memory): push it; never (no trigger of
#: its value at that level); only if it is not the first of its bucket (every trigger's
#: probe looks in the fact's own bucket, so a first fact has no older partner, now or ever).


def gate(table: TriggerTable) -> tuple[str | None, dict[Any, int], int] | None:
    """``(field, kind by value, kind of any other value)`` for :meth:`WorkingMemory.feed`, or None: push every fact."""

    def kind(triggers: tuple[Trigger, ...]) -> int:
        if not triggers:
            return NEVER
        if all(trigger[4] is not None and trigger[4][3] for trigger in triggers):
            return UNLESS_FIRST
        return PUSH

    kinds = {value: kind(triggers) for value, triggers in table.by_value.items()}
    rest = kind(table.rest)
    if rest == PUSH and all(found == PUSH for found in kinds.values()):
        return None
    return (table.field, kinds, rest)
