"""The forward-chaining engine: working memory, agenda, firing to quiescence.

- :class:`Engine` -- runs a :class:`~rules.program.Program` (or a rule set and a
  registry) over its working memory: :meth:`Engine.assert_fact`, :meth:`Engine.retract`,
  :meth:`Engine.run`, :meth:`Engine.facts`, :attr:`Engine.trace`.
- :data:`DEFAULT_MAX_FIRINGS` -- the default firing cap of one :meth:`Engine.run`.

Matching is incremental and lazy (see :mod:`rules.agenda`): a new fact puts one agenda
entry per pattern it can fill (its literals checked at once); an entry joins the other
patterns only when it reaches the top, each through one index lookup on the fields
already fixed (``body: ?b`` meets only that body's facts), and only with facts older
than the new one, so each activation is built exactly once and nothing is re-tested
after a firing. An activation a ``not:`` pattern blocks is kept aside and tried again
when a fact of that type is retracted. Every firing is logged to
``logging.getLogger("rules")`` at DEBUG level.
"""

from __future__ import annotations

import logging
from collections.abc import Iterator, Mapping
from heapq import heappop, heappush
from itertools import chain
from typing import Any

from marked_yaml.reader import Mark
from rules.agenda import Agenda, SalienceRecency, Strategy
from rules.errors import EvaluationError, FiringCapError, RuleError
from rules.functions import FunctionRegistry
from rules.memory import EXACT_TYPES, Fact, WorkingMemory, plain
from rules.model import RuleSet
from rules.program import Check, CompiledRule, Program, Step, Text, compile_rule_set
from rules.trace import Firing

__all__ = ["Engine", "DEFAULT_MAX_FIRINGS"]

#: The firing cap of one run unless the engine or the call says otherwise.
DEFAULT_MAX_FIRINGS = 100_000

logger = logging.getLogger("rules")

Bindings = dict[str, Any]
Activation = tuple[CompiledRule, tuple[Fact, ...], Bindings]
_EMPTY: dict[int, Fact] = {}


class Engine:
    """Working memory plus a compiled rule set; :meth:`run` fires rules until none can fire.

    Parameters
    ----------
    program
        A compiled :class:`~rules.program.Program`, or a :class:`~rules.model.RuleSet`
        together with ``functions`` to compile it against.
    max_firings
        The cap of one :meth:`run` (a :class:`~rules.errors.FiringCapError` beyond it).
    keep_trace
        Record a :class:`~rules.trace.Firing` per firing in :attr:`trace`.
    strategy
        The conflict-resolution strategy (default :class:`~rules.agenda.SalienceRecency`).
    """

    def __init__(
        self,
        program: Program | RuleSet,
        functions: FunctionRegistry | None = None,
        *,
        max_firings: int = DEFAULT_MAX_FIRINGS,
        keep_trace: bool = True,
        strategy: Strategy | None = None,
    ) -> None:
        if isinstance(program, RuleSet):
            if functions is None:
                raise TypeError("expected a FunctionRegistry with a RuleSet (or pass a compiled Program)")
            program = compile_rule_set(program, functions)
        self.program = program
        rule_set = program.rule_set
        self.memory = WorkingMemory(program.indexes, rule_set.fact_fields(), rule_set.fact_types())
        self.agenda = Agenda(strategy)
        self._recency = type(self.agenda.strategy) is SalienceRecency
        self.max_firings = max_firings
        self.keep_trace = keep_trace
        self.trace: list[Firing] = []
        self.fired = 0
        self._blocked: dict[int, dict[tuple[int, ...], tuple[Any, tuple[Fact, ...], Bindings]]] = {}
        self._debug = False
        for rule in program.rules:
            if not rule.plans:
                self.agenda.push(rule.salience, 0, rule.rank, 0, self._unanchored(rule), rule, None)

    # -- facts ----------------------------------------------------------------------

    def assert_fact(self, type_name: str, fields: Mapping[str, Any] | None = None, **more: Any) -> Fact:
        """Add a fact (fields from a mapping and/or keywords) and put what it can start on the agenda.

        Raises
        ------
        FactError
            An undeclared field, a value that is not plain, or a wrong declared type.
        """
        if fields is None:
            return self._add(type_name, more, owned=True)
        return self._add(type_name, {**fields, **more} if more else fields)

    def retract(self, fact: Fact) -> bool:
        """Remove a fact; False if it was already gone."""
        removed = self.memory.remove(fact)
        if removed:
            self._after_retract(fact)
        return removed

    def facts(self, type_name: str | None = None) -> list[Fact]:
        """The live facts (of one type), oldest first."""
        return self.memory.facts(type_name)

    def _add(self, type_name: str, values: Mapping[str, Any], complete: bool = False, owned: bool = False) -> Fact:
        memory = self.memory
        fact = memory.add(type_name, values, complete=complete, owned=owned)
        table = self.program.anchors.get(type_name)
        if table is None:
            return fact
        fields = fact.fields
        heap = self.agenda.heap
        tag = fact.tag
        key = None if self._recency else self.agenda.strategy.key
        group = table.by_value.get(fields.get(table.field)) if table.field is not None else None
        tables = memory.tables
        last: list[Any] | None = None  # the entry just pushed: a rule's next position joins it
        for groups in (group, table.rest):
            if not groups:
                continue
            for kind, index, probe, anchors in groups:
                if probe is not None:
                    if index < 0:
                        partners = memory.by_type.get(kind, _EMPTY)
                    else:
                        partners = tables[index].get(probe(fields), _EMPTY)
                    if not partners or (len(partners) == 1 and tag in partners):
                        continue  # no older partner: these entries could never yield
                for salience, rank, position, rule, consts in anchors:
                    for name, value in consts:
                        if fields.get(name) != value:
                            break
                    else:
                        # A rule's entries for one fact would be adjacent on the agenda (their
                        # keys differ in the position only), so they share one entry.
                        if last is not None and last[5] is rule and last[7][-1] < position:
                            last[7] = (*last[7], position)
                        elif key is None:
                            last = [-salience, -tag, rank, position, None, rule, fact, (position,)]
                            heappush(heap, last)
                        else:
                            last = [*key(salience, tag, rank, position), None, rule, fact, (position,)]
                            heappush(heap, last)
        return fact

    def _after_retract(self, fact: Fact) -> None:
        rules = self.program.negative_types.get(fact.type)
        if not rules:
            return
        tag = 0
        for rule in rules:
            if self._blocked.get(rule.rank):
                tag = tag or self.memory.tick()
                self.agenda.push(rule.salience, tag, rule.rank, len(rule.plans), self._freed(rule), rule, None)

    # -- matching -----------------------------------------------------------------

    def _anchored(self, rule: CompiledRule, position: int, anchor: Fact) -> Iterator[Activation] | None:
        """The activations of an entry: the anchor bound first, then the join; None if the anchor fails."""
        plan = rule.plans[position]
        step = plan[0]
        b: Bindings = {}
        fields = anchor.fields
        for name, var in step.binds:
            b[var] = fields.get(name)
        for name, var in step.same:
            if fields.get(name) != b[var]:
                return None
        b[step.fact_key] = anchor
        if step.binding is not None:
            b[step.binding] = anchor
        if step.checks and not self._passes(rule, step.checks, step.places, b):
            return None
        if len(plan) == 1:
            return iter([(rule, (anchor,), b)]) if self._admits(rule, (anchor,), b) else None
        return self._join(rule, plan, 1, b, (anchor,), anchor.tag)

    def _positions(self, rule: CompiledRule, positions: tuple[int, ...], anchor: Fact) -> Iterator[Activation]:
        alive = self.memory.alive
        for position in positions:
            if anchor.tag not in alive:
                return
            activations = self._anchored(rule, position, anchor)
            if activations is not None:
                yield from activations

    def _unanchored(self, rule: CompiledRule) -> Iterator[Activation]:
        b: Bindings = {}
        if self._admits(rule, (), b):
            yield rule, (), b

    def _join(
        self, rule: CompiledRule, plan: list[Step], i: int, b: Bindings, used: tuple[Fact, ...], limit: int
    ) -> Iterator[Activation]:
        step = plan[i]
        memory = self.memory
        alive = memory.alive
        if step.table >= 0:
            bucket = memory.tables[step.table].get(step.key(b), _EMPTY)  # type: ignore[misc]
        else:
            bucket = memory.by_type.get(step.type, _EMPTY)
        if not bucket:
            return
        last = i + 1 == len(plan)
        binds, same, checks = step.binds, step.same, step.checks
        fact_key, binding = step.fact_key, step.binding
        # A bucket is oldest first (tags grow), so newest first is its reverse; a copy,
        # since firings between two activations may change the bucket.
        for fact in reversed(list(bucket.values())):
            if fact.tag >= limit or fact.tag not in alive or fact in used:
                continue
            fields = fact.fields
            nb = b.copy()
            for name, var in binds:
                nb[var] = fields.get(name)
            if same and any(fields.get(name) != nb[var] for name, var in same):
                continue
            nb[fact_key] = fact
            if binding is not None:
                nb[binding] = fact
            if checks:
                try:
                    for check in checks:
                        if not check(nb):
                            break
                    else:
                        check = None
                except RuleError:
                    raise
                except Exception as err:
                    mark, text = step.places.get(id(check), (rule.rule.mark, "a condition"))
                    raise _evaluation_error(rule, mark, text, err) from err
                if check is not None:
                    continue
            now = (*used, fact)
            if last:
                if (rule.final_checks or rule.negatives) and not self._admits(rule, now, nb):
                    continue
                yield rule, now, nb
            else:
                yield from self._join(rule, plan, i + 1, nb, now, limit)
            for other in used:  # a firing may have retracted one of ours
                if other.tag not in alive:
                    return

    def _admits(self, rule: CompiledRule, used: tuple[Fact, ...], b: Bindings) -> bool:
        """Do the leftover tests pass and no ``not:`` pattern block? A blocked one is kept aside."""
        if rule.final_checks and not self._passes(rule, rule.final_checks, rule.final_places, b):
            return False
        if rule.negatives and self._is_blocked(rule, b):
            tags = tuple([b[key].tag for key in rule.fact_keys])
            newest = max(tags, default=0)
            position = tags.index(newest) if tags else 0
            order = (-newest, position, tuple(-tag for index, tag in enumerate(tags) if index != position))
            self._blocked.setdefault(rule.rank, {})[tags] = (order, used, b)
            return False
        return True

    def _is_blocked(self, rule: CompiledRule, b: Bindings) -> bool:
        memory = self.memory
        for step in rule.negatives:
            if step.table >= 0:
                bucket = memory.tables[step.table].get(step.key(b), _EMPTY)  # type: ignore[misc]
            else:
                bucket = memory.by_type.get(step.type, _EMPTY)
            if not bucket:
                continue
            if not (step.binds or step.checks):
                return True
            for fact in bucket.values():
                nb = b.copy()
                fields = fact.fields
                for name, var in step.binds:
                    nb[var] = fields.get(name)
                if any(fields.get(name) != nb[var] for name, var in step.same):
                    continue
                nb[step.fact_key] = fact
                if self._passes(rule, step.checks, step.places, nb):
                    return True
        return False

    def _freed(self, rule: CompiledRule) -> Iterator[Activation]:
        blocked = self._blocked.get(rule.rank, {})
        alive = self.memory.alive
        for tags, (_, used, b) in sorted(blocked.items(), key=lambda item: item[1][0]):
            if tags not in blocked:
                continue
            if any(fact.tag not in alive for fact in used):
                del blocked[tags]
                continue
            if self._is_blocked(rule, b):
                continue
            del blocked[tags]
            yield rule, used, b

    def _passes(self, rule: CompiledRule, checks: list[Check], places: dict[int, Any], b: Bindings) -> bool:
        check = None
        try:
            for check in checks:
                if not check(b):
                    return False
        except RuleError:
            raise
        except Exception as err:
            mark, text = places.get(id(check), (rule.rule.mark, "a condition"))
            raise _evaluation_error(rule, mark, text, err) from err
        return True

    # -- firing --------------------------------------------------------------------

    def run(self, max_firings: int | None = None) -> int:
        """Fire rules until none can fire; return how many fired in this call.

        Raises
        ------
        FiringCapError
            When more than ``max_firings`` (default: the engine's cap) would fire; the
            activation that would have exceeded it stays first on the agenda, so a later
            ``run`` goes on where this one stopped.
        EvaluationError
            When an expression raises while matching or firing (the rule, place and
            expression named); actions of that firing before the failing one stay done.
        """
        cap = self.max_firings if max_firings is None else max_firings
        self._debug = logger.isEnabledFor(logging.DEBUG)
        fired = 0
        counts = [0] * len(self.program.rules)
        alive = self.memory.alive
        heap = self.agenda.heap
        while heap:
            entry = heap[0]
            activations = entry[4]
            if activations is None:
                anchor = entry[6]
                if anchor.tag not in alive:  # the new fact is gone: the entry can yield nothing
                    heappop(heap)
                    continue
                positions = entry[7]
                if len(positions) == 1:
                    activations = self._anchored(entry[5], positions[0], anchor)
                else:
                    activations = self._positions(entry[5], positions, anchor)
                entry[4] = activations
                if activations is None:
                    heappop(heap)
                    continue
            activation = next(activations, None)
            if activation is None:
                heappop(heap)
                continue
            rule = activation[0]
            if fired >= cap:
                entry[4] = chain((activation,), activations)  # not lost: the next run fires it first
                self.fired += fired
                raise self._cap_error(cap, counts, rule)
            fired += 1
            counts[rule.rank] += 1
            self._fire(rule, activation[2])
        self.fired += fired
        return fired

    def _cap_error(self, cap: int, counts: list[int], upcoming: CompiledRule) -> FiringCapError:
        fired = [(count, rule.name) for count, rule in zip(counts, self.program.rules, strict=True) if count]
        ranked = sorted(fired, key=lambda item: -item[0])
        most = ", ".join(f"{name} ({count})" for count, name in ranked[:3])
        return FiringCapError(
            f"rule set {self.program.name!r}: expected the rules to quiesce within {cap} firings, got more "
            f"(fired most: {most}; next: {upcoming.name}); fix the rules or raise the cap"
        )

    def _fire(self, rule: CompiledRule, b: Bindings) -> None:
        asserted: list[Fact] = []
        retracted: list[Fact] = []
        memory = self.memory
        sensitive = self.program.negative_types
        for action in rule.actions:
            try:
                if action.kind == "retract":
                    for name in action.target:
                        fact = b[name]
                        if memory.remove(fact):
                            retracted.append(fact)
                            if sensitive:
                                self._after_retract(fact)
                    continue
                if action.kind == "assert":
                    values = action.consts.copy()
                    type_name = action.target
                else:
                    old = b[action.target]
                    values = old.fields.copy()
                    values.update(action.consts)
                    type_name = old.type
                for name, var in action.copies:
                    values[name] = b[var]
                for name, fn in action.computed:
                    value = fn(b)
                    values[name] = value if type(value) in EXACT_TYPES else plain(value, type_name, name)
                if action.kind == "modify":
                    if memory.remove(old):
                        retracted.append(old)
                        if sensitive:
                            self._after_retract(old)
                new = self._add(type_name, values, True)
                if action.kind == "modify":
                    b[action.target] = new
                asserted.append(new)
            except Exception as err:
                raise _evaluation_error(rule, action.mark, action.text, err) from err
        if self.keep_trace or self._debug:
            matched = tuple([b[key] for key in rule.fact_keys])
            firing = Firing(rule.name, matched, tuple(asserted), tuple(retracted), rule.rule.description)
            if self.keep_trace:
                self.trace.append(firing)
            logger.debug("%s", firing)


def _evaluation_error(rule: CompiledRule, mark: Mark | None, text: str | Text, err: BaseException) -> EvaluationError:
    place = f"{mark}: " if mark is not None else ""
    detail = str(err) if isinstance(err, RuleError) else f"{type(err).__name__}: {err}"
    return EvaluationError(f"{place}rule {rule.name!r}: cannot evaluate {text}: {detail}")

