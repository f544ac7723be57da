"""The forward-chaining engine: working memory, agenda, firing to quiescence.

- :class:`Engine` -- runs a :class:`~rules.program.Program` (or a rule set and a
  registry) over its working memory: :meth:`Engine.assert_fact`, :meth:`Engine.retract`,
  :meth:`Engine.run`, :meth:`Engine.facts`, :attr:`Engine.trace`.
- :data:`DEFAULT_MAX_FIRINGS`, :data:`DEFAULT_MAX_MATCHES` -- the default budget of one
  :meth:`Engine.run` (from :mod:`rules.limits`): firings, and partial matches tried.

Matching is incremental and lazy (see :mod:`rules.agenda`): a new fact goes on the
agenda as it is, and only when it reaches the top are the rules it may anchor looked up
(their literals checked, a probe telling whether an older partner exists at all); each
then joins the other patterns, each through one index lookup on the fields already
fixed (``body: ?b`` meets only that body's facts), and only with facts older than the
new one, so each activation is built exactly once and nothing is re-tested after a
firing. An activation a ``not:`` pattern blocks is kept aside and tried again when a
fact of that type is retracted. Every firing is logged to ``logging.getLogger("rules")``
at DEBUG level.

Under the two shipped strategies the agenda is a stack per level (salience, or salience
and rule) fed by the working memory as facts are added: every entry is newer than those
pushed before it, so the newest is on top and no heap is needed. A strategy without
levels gets a heap of one entry per (rule, new fact), ordered by its keys. An entry is a
cursor ``[activations, fact, triggers, next trigger]``.
"""

from __future__ import annotations

import logging
from bisect import bisect_left
from collections.abc import Iterator, Mapping
from heapq import heappop
from itertools import islice
from typing import Any

from marked_yaml.reader import Mark
from rules.agenda import Agenda, Strategy
from rules.errors import EvaluationError, FiringCapError, MatchCapError, RuleError
from rules.functions import FunctionRegistry
from rules.limits import DEFAULT_MAX_FIRINGS, DEFAULT_MAX_MATCHES
from rules.memory import EXACT_TYPES, TRUSTED, Fact, WorkingMemory, plain
from rules.model import RuleSet
from rules.program import Check, CompiledRule, Program, Step, Text, compile_rule_set, runs
from rules.trace import Firing

__all__ = ["Engine", "DEFAULT_MAX_FIRINGS", "DEFAULT_MAX_MATCHES"]

logger = logging.getLogger("rules")

Bindings = dict[str, Any]
Activation = tuple[CompiledRule, Bindings]  # the bindings hold each matched fact under its pattern's key
_EMPTY: dict[int, Fact] = {}
_OVER: Any = object()  # what a join yields when the run's match budget is spent (it stays resumable)


class Engine:
    """Working memory plus a compiled rule set; :meth:`run` fires rules until none can fire.

    Parameters
    ----------
    program
        A compiled :class:`~rules.program.Program`, or a :class:`~rules.model.RuleSet`
        together with ``functions`` to compile it against.
    max_firings
        The firing cap of one :meth:`run` (a :class:`~rules.errors.FiringCapError` beyond it).
    max_matches
        The partial matches one :meth:`run` may try (a :class:`~rules.errors.MatchCapError`
        beyond it): the cost of joins that never fire, which the firing cap cannot see.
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
        max_matches: int = DEFAULT_MAX_MATCHES,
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
        self.assert_fact = self.memory.add  # type: ignore[method-assign]  # the same call, one frame less a fact
        self.agenda = Agenda(strategy)
        self.max_firings = max_firings
        self.max_matches = max_matches
        self.keep_trace = keep_trace
        self.trace: list[Firing] = []
        self.fired = 0
        self.tried = 0  # partial matches tried in the current (or last) run
        self._tried_by = [0] * len(program.rules)
        self._room = max_matches
        self._blocked: dict[int, dict[tuple[int, ...], tuple[Any, tuple[Fact, ...], Bindings]]] = {}
        self._debug = False
        layout = program.layout(self.agenda.strategy)
        self._stacks: list[list[Any]] | None = None
        if layout is not None:  # a new fact goes on the stacks of the levels its type has rules at
            stacks: list[list[Any]] = [[] for _ in layout.tables]
            self._stacks = stacks
            self._stack_tables = layout.tables
            self._rule_stacks = [stacks[level] for level in layout.level_of]
            for type_name, found in layout.type_levels.items():
                for level in found:
                    self.memory.feed(type_name, stacks[level], layout.gates[level].get(type_name))
        else:  # a new fact pushes a heap entry per rule it may anchor
            for type_name in program.triggers:
                self.memory.feed(type_name, _HeapFeed(self))
        for rule in reversed(program.rules):  # pushed last, the first rule is on top
            if not rule.plans:
                self._push(rule, 0, 0, self._unanchored(rule))

    # -- facts ----------------------------------------------------------------------

    def assert_fact(self, type_name: str, fields: Mapping[str, Any] | None = None, /, **more: Any) -> Fact:
        """Add a fact (fields from a mapping and/or keywords) and put what it can start on the agenda.

        ``type_name`` and ``fields`` are positional only: a keyword of either name is a
        field like any other (and the keywords are not compared with them, which costs).

        Raises
        ------
        FactError
            An undeclared field, a value that is not plain, or a wrong declared type.
        """
        return self.memory.add(type_name, fields, **more)  # (an engine calls the memory's add directly)

    def retract(self, fact: Fact) -> bool:
        """Remove a fact; False if it was already gone."""
        removed = self.memory.remove(fact)
        if removed:
            self._after_retract(fact)
        return removed

    def facts(self, type_name: str | None = None) -> list[Fact]:
        """The live facts (of one type), oldest first."""
        return self.memory.facts(type_name)

    def _push(self, rule: CompiledRule, tag: int, position: int, activations: Iterator[Activation]) -> None:
        """Put activations not anchored by a new fact on the agenda (freed by a retraction, or of no pattern)."""
        cursor = [activations, None, (), 0]
        if self._stacks is not None:
            self._rule_stacks[rule.rank].append(cursor)
        else:
            self.agenda.push(rule.salience, tag, rule.rank, position, cursor, rule, None)

    def _push_rules(self, fact: Fact) -> None:
        """A heap entry per rule the fact may anchor (a strategy without levels)."""
        triggers = self.program.triggers[fact.type].of(fact.fields)
        first = 0
        for index, trigger in enumerate(triggers):
            if index + 1 == len(triggers) or triggers[index + 1][2] is not trigger[2]:
                rule = trigger[2]
                cursor = [None, fact, runs(list(triggers[first : index + 1])), 0]
                self.agenda.push(rule.salience, fact.tag, rule.rank, triggers[first][1], cursor, rule, fact)
                first = index + 1

    def _older(self, probe: Any, fields: Any, tag: int) -> Any:
        """The bucket a trigger's probe looks in for ``fields``, or None when it holds no fact older than ``tag``
        (a bucket is oldest first, so its first key tells)."""
        kind, index, key_of, _ = probe
        bucket = self.memory.by_type.get(kind) if index < 0 else self.memory.tables[index].get(key_of(fields))
        return None if bucket and next(iter(bucket)) >= tag else bucket

    def _next_trigger(
        self, fact: Fact, triggers: tuple[Any, ...], i: int, bucket: Any = None
    ) -> tuple[Iterator[Activation] | None, int]:
        """The activations of the (live) fact's first trigger from ``i`` on that can yield, and the index after it.

        A trigger is skipped when the fact fails its literals, or when the bucket its
        join looks in first (the trigger's probe) holds no fact older than this one (a
        bucket is oldest first, so its first key tells); else the fact is bound to the
        trigger's pattern and the join starts from that bucket. (None, len) when none is left.
        ``bucket`` is what trigger ``i``'s probe found, if the caller asked it already.
        """
        count = len(triggers)
        tag = fact.tag
        fields = fact.fields
        seen: Any = triggers[i][4] if bucket is not None else None
        while i < count:
            rank, position, rule, consts, probe, end = triggers[i]
            if probe is not None:
                if probe is not seen:
                    seen = probe
                    bucket = self._older(probe, fields, tag)
                if not bucket:  # no older partner: no trigger of this probe can yield
                    i = end
                    continue
            i += 1
            for name, value in consts:
                if fields.get(name) != value:
                    break
            else:
                plan = rule.plans[position]
                step = plan[0]
                b = step.bind(fields, fact)
                if step.same and any(fields.get(name) != b[var] for name, var in step.same):
                    continue
                if step.checks and not self._passes(rule, step.checks, step.places, b):
                    continue
                if len(plan) > 1:
                    return self._join(rule, plan, 1, b, (fact,), tag, bucket), i
                if self._admits(rule, (fact,), b):
                    return iter([(rule, b)]), i
        return None, count

    def _first(
        self, fact: Fact, triggers: tuple[Any, ...], bucket: Any
    ) -> tuple[Any, Iterator[Activation] | None, int]:
        """What a new fact at the top of a stack starts: ``(found, activations, next trigger)``.

        A trigger of one pattern, or of two with nothing left to test after the second
        (the pairs a pairwise rule set is made of), gives its first activation at once,
        found by a plain loop over the partner's bucket: ``found`` is then ``(rule,
        bindings, plan, partner, bucket)`` (the last three None for one pattern), from
        which :class:`_LaterPartners` gives the trigger's later activations if the fact
        outlives the firing. Any other trigger gives ``(None, its activations, next
        trigger)``, as :meth:`_next_trigger` does; ``(None, None, len)`` when none can yield.
        """
        count = len(triggers)
        tag = fact.tag
        fields = fact.fields
        seen: Any = triggers[0][4] if bucket is not None else None
        i = 0
        while i < count:
            rank, position, rule, consts, probe, end = triggers[i]
            if probe is not None:
                if probe is not seen:
                    seen = probe
                    bucket = self._older(probe, fields, tag)
                if not bucket:  # no older partner: no trigger of this probe can yield
                    i = end
                    continue
            i += 1
            if consts and any(fields.get(name) != value for name, value in consts):
                continue
            plan = rule.plans[position]
            step = plan[0]
            if rule.shape == 2 and self._room > 0:
                test = rule.pair_tests[position]
                if test is not False:  # candidates tested on the fields, bindings made for the one that passes
                    tried = 0
                    for partner in reversed(bucket.values()):  # newest first, older than the fact
                        tried += 1
                        if partner.tag >= tag:
                            continue
                        if test is not None:
                            try:
                                if not test((fields, partner.fields)):
                                    continue
                            except Exception:  # said as the join says it: through the bindings, naming the place
                                self._passes(rule, plan[1].checks, plan[1].places, _pair_bindings(plan, fact, partner))
                                raise
                        self._room -= tried
                        self._tried_by[rank] += tried
                        return (rule, None, plan, partner, bucket, position), None, i  # bindings when needed
                    self._room -= tried
                    self._tried_by[rank] += tried
                    continue
            b = step.bind(fields, fact)
            if step.same and any(fields.get(name) != b[var] for name, var in step.same):
                continue
            if step.checks and not self._passes(rule, step.checks, step.places, b):
                continue
            shape = rule.shape
            if shape == 1:
                return (rule, b, None, None, None, position), None, i
            if shape != 2 or self._room <= 0:  # anything else joins as a generator (or says the budget is spent)
                if len(plan) == 1:
                    if self._admits(rule, (fact,), b):
                        return (rule, b, None, None, None, position), None, i
                    continue
                return None, self._join(rule, plan, 1, b, (fact,), tag, bucket), i
            # two patterns, nothing after: the newest older partner that passes (the last step of _join)
            binds, one_field, one_var, same, checks, fact_key, binding, _, _, _ = plan[1].spec
            tried = 0
            for partner in reversed(bucket.values()):
                tried += 1
                if partner.tag >= tag:
                    continue
                found = partner.fields
                if one_var is not None:
                    b[one_var] = found.get(one_field)
                else:
                    for name, var in binds:
                        b[var] = found.get(name)
                if same and any(found.get(name) != b[var] for name, var in same):
                    continue
                b[fact_key] = partner
                if binding is not None:
                    b[binding] = partner
                if checks:
                    check = None
                    try:
                        for check in checks:
                            if not check(b):
                                break
                        else:
                            check = None
                    except RuleError:
                        raise
                    except Exception as err:
                        mark, text = plan[1].places.get(id(check), (rule.rule.mark, "a condition"))
                        raise _evaluation_error(rule, mark, text, err) from err
                    if check is not None:
                        continue
                self._room -= tried
                self._tried_by[rank] += tried
                return (rule, b, plan, partner, bucket, position), None, i
            self._room -= tried
            self._tried_by[rank] += tried
        return None, None, count

    def _after_retract(self, fact: Fact) -> None:
        rules = self.program.negative_types.get(fact.type)
        if not rules:
            return
        tag = 0
        for rule in reversed(rules):  # one tick for all: on a stack the first rule ends on top
            if self._blocked.get(rule.rank):
                tag = tag or self.memory.tick()
                self._push(rule, tag, len(rule.plans), self._freed(rule))

    # -- matching -----------------------------------------------------------------

    def _unanchored(self, rule: CompiledRule) -> Iterator[Activation]:
        b: Bindings = {}
        if self._admits(rule, (), b):
            yield rule, b

    def _join(
        self,
        rule: CompiledRule,
        plan: list[Step],
        i: int,
        b: Bindings,
        used: tuple[Fact, ...],
        limit: int,
        bucket: dict[int, Fact] | None = None,
        below: int = 0,
    ) -> Iterator[Activation]:
        """The activations that extend ``b`` (facts ``used``) from step ``i`` of the plan on, newest first.

        Only facts older than the anchor (tag below ``limit``) join. The bucket is read
        as it is, without a copy; after a yield, if a firing changed the memory, the
        facts still to try (older than the last one tried) are taken afresh, so a fact
        retracted meanwhile is never tried and a join whose first candidate fires costs
        nothing more. Every candidate counts against the run's match budget.

        ``below``, if given, resumes a join that yielded the candidate of that tag: only
        older candidates are left, and the budget was checked when it started.
        """
        step = plan[i]
        memory = self.memory
        if bucket is None:
            if step.table >= 0:
                bucket = memory.tables[step.table].get(step.key(b))  # type: ignore[misc]
            else:
                bucket = memory.by_type.get(step.type)
            if not bucket:
                return
        binds, one_field, one_var, same, checks, fact_key, binding, last, distinct, leftover = step.spec
        tried_by, rank = self._tried_by, rule.rank
        candidates: Iterator[Fact]
        if below:
            candidates = _older(bucket, below)
        else:
            if self._room <= 0:  # the budget is spent: say so, and go on from here in a later run
                yield _OVER
            candidates = reversed(bucket.values())
        clock, removed = memory.clock, memory.removed
        # One bindings dict for the whole join: each candidate overwrites the same keys,
        # and an activation's bindings are used up (fired) before the join goes on.
        nb = b
        while True:
            tried = flushed = 0
            for tried, fact in enumerate(candidates, 1):
                tag = fact.tag
                if tag >= limit or (distinct and fact in used):
                    continue
                fields = fact.fields
                if one_var is not None:
                    nb[one_var] = fields.get(one_field)
                else:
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
                if last and leftover and not self._admits(rule, (*used, fact), nb):
                    continue
                self._room -= tried - flushed
                tried_by[rank] += tried - flushed
                flushed = tried
                if last:
                    yield rule, nb
                else:
                    yield from self._join(rule, plan, i + 1, nb, (*used, fact), limit)
                if memory.clock != clock or memory.removed != removed:  # a firing changed the memory
                    if not used[0].live or (distinct and not all(other.live for other in used)):
                        return
                    candidates = _older(bucket, tag)
                    clock, removed = memory.clock, memory.removed
                    break
            else:
                self._room -= tried - flushed
                tried_by[rank] += tried - flushed
                return

    def _spend(self, rank: int, tried: int) -> None:
        self._room -= tried
        self._tried_by[rank] += tried

    def _admits(self, rule: CompiledRule, used: tuple[Fact, ...], b: Bindings) -> bool:
        """Do the leftover tests pass and no ``not:`` pattern block? A blocked one is kept aside."""
        if rule.final_checks and not self._passes(rule, rule.final_checks, rule.final_places, b):
            return False
        if rule.negatives and self._is_blocked(rule, b):
            tags = tuple([b[key].tag for key in rule.fact_keys])
            newest = max(tags, default=0)
            position = tags.index(newest) if tags else 0
            order = (-newest, position, tuple(-tag for index, tag in enumerate(tags) if index != position))
            self._blocked.setdefault(rule.rank, {})[tags] = (order, used, b.copy())  # a join reuses b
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
            tried = 0
            for fact in bucket.values():
                tried += 1
                nb = b.copy()
                fields = fact.fields
                for name, var in step.binds:
                    nb[var] = fields.get(name)
                if any(fields.get(name) != nb[var] for name, var in step.same):
                    continue
                nb[step.fact_key] = fact
                if self._passes(rule, step.checks, step.places, nb):
                    self._spend(rule.rank, tried)
                    return True
            self._spend(rule.rank, tried)
        return False

    def _freed(self, rule: CompiledRule) -> Iterator[Activation]:
        blocked = self._blocked.get(rule.rank, {})
        for tags, (_, used, b) in sorted(blocked.items(), key=lambda item: item[1][0]):
            if tags not in blocked:
                continue
            if not all(fact.live for fact in used):
                del blocked[tags]
                continue
            if self._is_blocked(rule, b):
                continue
            del blocked[tags]
            yield rule, b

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

    def run(self, max_firings: int | None = None, max_matches: int | None = None) -> int:
        """Fire rules until none can fire; return how many fired in this call.

        Raises
        ------
        FiringCapError
            When more than ``max_firings`` (default: the engine's cap) would fire; the
            activation that would have exceeded it stays first on the agenda, so a later
            ``run`` goes on where this one stopped.
        MatchCapError
            When the joins try more than ``max_matches`` partial matches (default: the
            engine's cap); a later ``run`` goes on where this one stopped.
        EvaluationError
            When an expression raises while matching or firing (the rule, place and
            expression named); actions of that firing before the failing one stay done.
        """
        cap = self.max_firings if max_firings is None else max_firings
        matches = self.max_matches if max_matches is None else max_matches
        self._room = matches
        self._tried_by = [0] * len(self.program.rules)
        self._debug = logger.isEnabledFor(logging.DEBUG)
        self._counts = [0] * len(self.program.rules)
        try:
            if self._stacks is not None:
                self._run_stacks(cap, matches)
            else:
                self._run_heap(cap, matches)
        finally:
            fired = sum(self._counts)
            self.fired += fired
            self.tried = matches - self._room
        return fired

    def _run_stacks(self, cap: int, matches: int) -> None:
        """The run under a strategy with levels: the top of the first non-empty stack fires first.

        A new fact on top is looked up in the triggers of its level and becomes a cursor
        ``[activations, fact, triggers, next trigger]`` only if one of them can yield.
        The level is chosen again after each firing (a firing may push onto a higher one).
        """
        levels = list(zip(self._stacks or [], self._stack_tables, strict=True))
        tables, by_type = self.memory.tables, self.memory.by_type
        stack, table_of = levels[0]
        counts = self._counts
        fired = 0
        while True:
            if len(levels) > 1:
                for level in levels:
                    if level[0]:
                        break
                else:
                    return
                stack, table_of = level
            while stack:
                cursor = stack[-1]
                if cursor.__class__ is Fact:  # a new fact at the top: its rules at this level
                    fact = cursor
                    if not fact.live:
                        stack.pop()
                        continue
                    table = table_of[fact.type]
                    fields = fact.fields
                    field = table.field
                    route = table.rest_route if field is None else table.routes.get(fields.get(field), table.rest_route)
                    if route is None:  # no rule at this level for it
                        stack.pop()
                        continue
                    triggers, kind, index, key_of = route
                    if index != -2:  # one probe for all: ask it here
                        bucket = tables[index].get(key_of(fields)) if index >= 0 else by_type.get(kind)
                        if not bucket or next(iter(bucket)) >= fact.tag:  # no older partner, now or ever
                            stack.pop()
                            continue
                    else:
                        bucket = None
                    found, activations, index = self._first(fact, triggers, bucket)
                    if found is not None:  # one activation, made without a cursor or a generator
                        rule, b, plan, partner, pair_bucket, position = found
                        top = len(stack) - 1
                        if fired >= cap:  # not lost: the next run fires it first
                            later = _LaterPartners(self, rule, plan, fact, partner, pair_bucket) if plan else None
                            if b is None:
                                b = _pair_bindings(plan, fact, partner)
                            stack[top] = [_resumed((rule, b), later), fact, triggers, index]
                            raise self._cap_error(cap, counts, rule)
                        fired += 1
                        counts[rule.rank] += 1
                        try:
                            if b is None and rule.pair_actions and not (self.keep_trace or self._debug):
                                self._fire_pair(rule, rule.pair_actions[position], fact, partner)
                            else:
                                self._fire(rule, b if b is not None else _pair_bindings(plan, fact, partner))
                        finally:
                            if fact.live:  # it may anchor more: its other activations from a cursor
                                later = _LaterPartners(self, rule, plan, fact, partner, pair_bucket) if plan else None
                                stack[top] = [later, fact, triggers, index]
                        break
                    if activations is None:
                        stack.pop()
                        continue
                    cursor = stack[-1] = [activations, fact, triggers, index]
                elif cursor[1] is not None and not cursor[1].live:  # its anchor is gone
                    stack.pop()
                    continue
                activations = cursor[0]
                activation = next(activations, None) if activations is not None else None
                if activation is None:  # this trigger's activations are done: the cursor's next ones
                    cursor[0] = None
                    activation = self._advance(cursor) if cursor[3] < len(cursor[2]) else None
                    if activation is None:
                        stack.pop()
                        continue
                if activation is _OVER:
                    raise self._match_cap_error(matches, counts)
                rule = activation[0]
                if fired >= cap:
                    cursor[0] = _resumed(activation, cursor[0])  # not lost: the next run fires it first
                    raise self._cap_error(cap, counts, rule)
                fired += 1
                counts[rule.rank] += 1
                self._fire(rule, activation[1])
                break
            else:
                if len(levels) == 1:
                    return

    def _run_heap(self, cap: int, matches: int) -> None:
        """The run under a strategy without levels: the heap's first entry fires first."""
        heap = self.agenda.heap
        counts = self._counts
        fired = 0
        while heap:
            cursor = heap[0][4]
            if cursor[1] is not None and not cursor[1].live:  # its anchor is gone
                heappop(heap)
                continue
            activation = self._advance(cursor)
            if activation is None:
                heappop(heap)
                continue
            if activation is _OVER:
                raise self._match_cap_error(matches, counts)
            rule = activation[0]
            if fired >= cap:
                cursor[0] = _resumed(activation, cursor[0])  # not lost: the next run fires it first
                raise self._cap_error(cap, counts, rule)
            fired += 1
            counts[rule.rank] += 1
            self._fire(rule, activation[1])

    def _advance(self, cursor: list[Any]) -> Activation | None:
        """The cursor's next activation, going on to its next triggers; None when it is done."""
        while True:
            activations = cursor[0]
            if activations is None:
                activations, cursor[3] = self._next_trigger(cursor[1], cursor[2], cursor[3])
                if activations is None:
                    return None
                cursor[0] = activations
            activation = next(activations, None)
            if activation is not None:
                return activation
            cursor[0] = None
            if cursor[3] >= len(cursor[2]):
                return None

    def _cap_error(self, cap: int, counts: list[int], upcoming: CompiledRule) -> FiringCapError:
        return FiringCapError(
            f"rule set {self.program.name!r}: expected the rules to quiesce within {cap} firings, got more "
            f"(fired most: {self._most(counts)}; next: {upcoming.name}); fix the rules or raise the cap"
        )

    def _match_cap_error(self, cap: int, counts: list[int]) -> MatchCapError:
        rules = self.program.rules
        joining = rules[max(range(len(rules)), key=lambda rank: (self._tried_by[rank], -rank))]
        place = f"{joining.rule.mark}: " if joining.rule.mark is not None else ""
        fired = self._most(counts) or "none"
        return MatchCapError(
            f"{place}rule {joining.name!r}: rule set {self.program.name!r}: expected the joins to try at most "
            f"{cap:,} partial matches in a run, got more (tried most: {self._most(self._tried_by)}; fired most: "
            f"{fired}); bind the patterns to each other (shared ?variables, literals) or raise the cap"
        )

    def _most(self, counts: list[int]) -> str:
        """The (up to) three rules with the largest counts, ties in rule order."""
        rules = self.program.rules
        ranked = sorted((-count, rule.rank, rule.name) for count, rule in zip(counts, rules, strict=True) if count)
        return ", ".join(f"{name} ({-count})" for count, _, name in ranked[:3])

    def _fire(self, rule: CompiledRule, b: Bindings) -> None:
        record = self.keep_trace or self._debug
        if not record and rule.asserts_only:
            self._fire_quietly(rule, b)
            return
        memory = self.memory
        sensitive = self.program.negative_types
        asserted: list[Fact] = []
        retracted: list[Fact] = []
        for action in rule.actions:
            kind = action.kind
            try:
                if kind == "retract":
                    for name in action.target:
                        fact = b[name]
                        if memory.remove(fact):
                            if record:
                                retracted.append(fact)
                            if sensitive:
                                self._after_retract(fact)
                    continue
                if kind == "assert":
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
                if kind == "modify":
                    if memory.remove(old):
                        if record:
                            retracted.append(old)
                        if sensitive:
                            self._after_retract(old)
                    b[action.target] = memory.add(type_name, values, TRUSTED)
                    if record:
                        asserted.append(b[action.target])
                elif record:
                    asserted.append(memory.add(type_name, values, TRUSTED))
                else:
                    memory.add(type_name, values, TRUSTED)
            except Exception as err:
                raise _evaluation_error(rule, action.mark, action.text, err) from err
        if record:
            matched = tuple([b[key] for key in rule.fact_keys])
            firing = Firing(rule.name, matched, tuple(asserted), tuple(retracted), rule.rule.description)
            if self.keep_trace:
                self.trace.append(firing)
            logger.debug("%s", firing)


    def _fire_quietly(self, rule: CompiledRule, b: Bindings) -> None:
        """:meth:`_fire` with nothing to record, for a rule that only retracts and asserts (no ``modify:``)."""
        memory = self.memory
        sensitive = self.program.negative_types
        for action in rule.actions:
            try:
                if action.kind == "retract":
                    for name in action.target:
                        fact = b[name]
                        if memory.remove(fact) and sensitive:
                            self._after_retract(fact)
                    continue
                values = action.consts.copy()
                for name, var in action.copies:
                    values[name] = b[var]
                for name, fn in action.computed:
                    value = fn(b)
                    values[name] = value if type(value) in EXACT_TYPES else plain(value, action.target, name)
                memory.add(action.target, values, TRUSTED)
            except Exception as err:
                raise _evaluation_error(rule, action.mark, action.text, err) from err


    def _fire_pair(self, rule: CompiledRule, actions: list[Any], anchor: Fact, partner: Fact) -> None:
        """:meth:`_fire_quietly` for a two-pattern rule, on its two facts and their fields (no bindings)."""
        memory = self.memory
        sensitive = self.program.negative_types
        facts = (anchor, partner)
        e = (anchor.fields, partner.fields)
        for action, sides, copies, computed in actions:
            try:
                if sides:
                    for side in sides:
                        fact = facts[side]
                        if memory.remove(fact) and sensitive:
                            self._after_retract(fact)
                    continue
                values = action.consts.copy()
                for name, side, source in copies:
                    values[name] = e[side][source]
                for name, fn in computed:
                    value = fn(e)
                    values[name] = value if type(value) in EXACT_TYPES else plain(value, action.target, name)
                memory.add(action.target, values, TRUSTED)
            except Exception as err:
                raise _evaluation_error(rule, action.mark, action.text, err) from err


class _HeapFeed:
    """What the memory feeds new facts to under a strategy without levels: the engine's heap."""

    __slots__ = ("engine",)

    def __init__(self, engine: Engine) -> None:
        self.engine = engine

    def append(self, fact: Fact) -> None:
        self.engine._push_rules(fact)


class _LaterPartners:
    """The activations a two-pattern anchor has after its first partner: a join resumed there, made when first asked."""

    __slots__ = ("engine", "rule", "plan", "anchor", "partner", "bucket", "join")

    def __init__(
        self, engine: Engine, rule: CompiledRule, plan: list[Step], anchor: Fact, partner: Fact, bucket: dict[int, Fact]
    ) -> None:
        self.engine = engine
        self.rule = rule
        self.plan = plan
        self.anchor = anchor
        self.partner = partner
        self.bucket = bucket
        self.join: Iterator[Activation] | None = None

    def __iter__(self) -> Iterator[Activation]:
        return self

    def __next__(self) -> Activation:
        if self.join is None:
            anchor = self.anchor
            if not anchor.live:
                raise StopIteration
            b = self.plan[0].bind(anchor.fields, anchor)
            # only partners older than the one that fired: those the join had still to try
            engine, plan = self.engine, self.plan
            self.join = engine._join(self.rule, plan, 1, b, (anchor,), anchor.tag, self.bucket, self.partner.tag)
        return next(self.join)


def _pair_bindings(plan: list[Step], anchor: Fact, partner: Fact) -> Bindings:
    """The bindings of an anchor and its partner (two declared facts), as the join would have made them."""
    b = plan[0].bind(anchor.fields, anchor)
    step = plan[1]
    fields = partner.fields
    for name, var in step.binds:
        b[var] = fields[name]
    b[step.fact_key] = partner
    if step.binding is not None:
        b[step.binding] = partner
    return b


def _resumed(activation: Activation, rest: Iterator[Activation] | None) -> Iterator[Activation]:
    """The activation the cap stopped, unless one of its facts went meanwhile, then the rest."""
    rule, b = activation
    if all(b[key].live for key in rule.fact_keys):
        yield activation
    if rest is not None:
        yield from rest


def _older(bucket: dict[int, Fact], below: int) -> Iterator[Fact]:
    """The bucket's facts with tags below ``below``, newest first (a bucket is oldest first)."""
    count = bisect_left(list(bucket), below)
    return reversed(list(islice(bucket.values(), count)))


def _evaluation_error(rule: CompiledRule, mark: Mark | None, text: str | Text, err: BaseException) -> EvaluationError:
    place = f"{mark}: " if mark is not None else ""
    detail = str(err) if isinstance(err, RuleError) else f"{type(err).__name__}: {err}"
    return EvaluationError(f"{place}rule {rule.name!r}: cannot evaluate {text}: {detail}")
