"""Simplify a body's constraints by running a rule set over them.

The knowledge base turns each constraint into a fact ``constraint(body, code, cv, point,
pitch, source, roll)``, runs a rule set (paper section 7: rules applied pairwise until one
constraint remains) and reads the one left back. The rules are data
(``rules/sets/*.yaml``); this module only feeds them and reads the answer.

A set may declare the six fields sets had before ``roll`` came (a line contact's roll
direction, :data:`LEGACY_FACT_FIELDS`): its facts carry no roll, and a constraint with one
that no rule touched is read back as given. A set may also leave a pair to the exact
reference: a rule that asserts a fact ``exact(body)`` says that no code names what is
left (a point contact on a tilted plane leaves a motion no code of Fig. 3 names), and
the answer is then :func:`kr.dof.twists.exact_simplify`'s, the firings kept for the trace.

- :func:`simplify` -- one body's constraints (world frame) to a :class:`Simplification`;
  ``rules="exact"`` (:data:`EXACT`) answers with the twist-space reference instead.
- :class:`Simplification` -- ``result`` (``UNRESOLVED`` when the set cannot reduce the
  constraints to one), ``remaining``, ``rules``, ``trace``; :meth:`Simplification.explain`.
- :func:`compiled_rules` -- the loaded and compiled set, cached per (source, tolerance).

Without a trace (the ``dof`` slot's demon, the drivers), a body declared STATIONARY or
already FIX is answered before any fact is asserted when the set's absorbing rules
decide it alone (:mod:`kr.dof.shortcuts`); with a trace the rules run, so that
``--explain`` shows their firings.

Checking a set against the exact reference (``kr rules check``) lives in
:mod:`kr.dof.rule_check`; its names are still found here for older importers.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from kr.dof.constraints import Constraint
from kr.dof.rule_functions import rule_functions
from kr.dof.shortcuts import Shortcuts, shortcuts_of
from kr.dof.twists import exact_simplify
from kr.errors import ConstraintError
from kr.geometry.tolerance import DEFAULT, Tolerance
from rules import Engine, Fact, Firing, Program, RuleSet, RuleSetError, compile_rule_set, load_rule_set

__all__ = [
    "EXACT",
    "FACT_TYPE",
    "FACT_FIELDS",
    "LEGACY_FACT_FIELDS",
    "EXACT_FACT",
    "CompiledRules",
    "Simplification",
    "compiled_rules",
    "simplify",
]

if TYPE_CHECKING:  # the names kr.dof.rule_check took over, for the type checker
    from kr.dof.rule_check import CHECK_CODES as CHECK_CODES
    from kr.dof.rule_check import RELATIONS as RELATIONS
    from kr.dof.rule_check import Disagreement as Disagreement
    from kr.dof.rule_check import RuleCheck as RuleCheck
    from kr.dof.rule_check import check_rules as check_rules
    from kr.dof.rule_check import describe_relation as describe_relation
    from kr.dof.rule_check import generate_cases as generate_cases

#: The name that asks for the exact twist-space reference instead of a rule set.
EXACT = "exact"

#: The fact a constraint becomes, and its fields, as rule sets declare them.
FACT_TYPE = "constraint"
FACT_FIELDS = ("body", "code", "cv", "point", "pitch", "source", "roll")
#: The fields a set written before ``roll`` declares: still read, its facts without a roll.
LEGACY_FACT_FIELDS = FACT_FIELDS[:6]
#: The fact a rule asserts to leave the answer to the exact reference: ``exact(body)``.
EXACT_FACT = "exact"

_ONE_BODY = "body"


@dataclass(frozen=True)
class CompiledRules:
    """A loaded rule set compiled against the rule functions of one tolerance.

    ``pairwise`` is true when every rule needs two or more facts, so that a body with at
    most one constraint cannot make any rule fire (its answer is that constraint);
    ``shortcuts`` the runs its absorbing rules make needless; ``rolls`` whether its
    facts carry ``roll`` (a set declaring :data:`LEGACY_FACT_FIELDS` has none).
    """

    rule_set: RuleSet
    program: Program
    tol: Tolerance
    pairwise: bool
    descriptions: Mapping[str, str] = field(default_factory=dict)
    shortcuts: Shortcuts = field(default_factory=Shortcuts)
    rolls: bool = True

    @property
    def name(self) -> str:
        return self.rule_set.name


_CACHE: dict[tuple[Any, ...], CompiledRules] = {}
_FUNCTIONS: dict[Tolerance, Any] = {}


def _cache_key(source: str | Path | RuleSet, tol: Tolerance) -> tuple[Any, ...]:
    """A cheap key (this runs on every call): a set by identity, a bare word as a shipped
    name, a path by where it is and when it last changed."""
    if isinstance(source, RuleSet):
        return ("set", id(source), tol)
    text = str(source)
    if isinstance(source, str) and "/" not in text and "\\" not in text and not text.endswith((".yaml", ".yml")):
        return ("name", text, tol)
    path = Path(source)
    try:
        stamp = path.stat().st_mtime_ns
    except OSError:
        stamp = None  # load_rule_set reports the missing file
    return ("path", str(path.resolve()), stamp, tol)


def _check_schema(rule_set: RuleSet) -> bool:
    """Refuse a set whose constraint facts have other fields; say whether they carry ``roll``."""
    declared = rule_set.fact_fields().get(FACT_TYPE)
    if declared is None or tuple(declared) == FACT_FIELDS:
        return True
    if tuple(declared) == LEGACY_FACT_FIELDS:
        return False
    place = rule_set.source or rule_set.name
    raise RuleSetError(
        [
            f"{place}: rule set {rule_set.name!r}: expected facts: {FACT_TYPE}: [{', '.join(FACT_FIELDS)}] "
            f"(or without roll), got {FACT_TYPE}: [{', '.join(declared)}]"
        ]
    )


def compiled_rules(source: str | Path | RuleSet = "default", tol: Tolerance = DEFAULT) -> CompiledRules:
    """The shipped set called ``source``, the rule file at path ``source``, or a loaded
    :class:`~rules.RuleSet`, compiled for ``tol``; cached, so loading happens once.

    Raises
    ------
    rules.RuleError
        Unknown name or file, a broken rule file (every problem with FILE:LINE:COL), or a
        set whose ``constraint`` facts have other fields than :data:`FACT_FIELDS`.
    """
    key = _cache_key(source, tol)
    cached = _CACHE.get(key)
    if cached is not None and (key[0] != "set" or cached.rule_set is source):
        return cached
    functions = _FUNCTIONS.get(tol)
    if functions is None:
        functions = _FUNCTIONS[tol] = rule_functions(tol)
    rule_set = source if isinstance(source, RuleSet) else load_rule_set(source, functions)
    rolls = _check_schema(rule_set)
    program = compile_rule_set(rule_set, functions)
    pairwise = all(len(rule.patterns) >= 2 for rule in rule_set.rules)
    descriptions = {rule.name: rule.description for rule in rule_set.rules}
    compiled = CompiledRules(rule_set, program, tol, pairwise, descriptions, shortcuts_of(rule_set, FACT_TYPE),
                             rolls)
    _CACHE[key] = compiled
    return compiled


def _code(fields: Mapping[str, Any]) -> str:
    code = fields.get("code")
    if not isinstance(code, str):
        raise ConstraintError(f"expected a constraint code (a name), got {code!r}")
    return code


def _constraint_of(fact: Fact, rules: CompiledRules, given: Mapping[int, Constraint]) -> Constraint:
    """The constraint a fact left holds: the one given, for a fact asserted without its roll."""
    if fact.tag in given:
        return given[fact.tag]
    fields = fact.fields
    try:
        get = fields.get
        return Constraint(_code(fields), get("cv"), get("point"), get("pitch"), get("source"), roll=get("roll"))
    except ConstraintError as err:
        place = rules.rule_set.source or rules.name
        message = f"{place}: rule set {rules.name!r} left a fact that is no constraint, {fact}: {err}"
        raise ConstraintError(message) from err


def _label(fact: Fact) -> str:
    if fact.type == EXACT_FACT:
        return "ask the exact reference"
    fields = fact.fields
    try:
        constraint = Constraint(_code(fields), fields.get("cv"), fields.get("point"), fields.get("pitch"),
                                roll=fields.get("roll"))
        text = str(constraint.canonical())  # a cv's sign carries no meaning: print it one way
    except ConstraintError:
        text = str(fact)
    source = fields.get("source")
    return f"{text} [{source}]" if source else text


@dataclass(frozen=True)
class Simplification:
    """What a rule set concluded for one body.

    ``result`` is the one constraint left (FREE for no constraints), or ``UNRESOLVED``
    when more than one is left (the paper's set has no rule for TL or RL) or none;
    ``remaining`` holds what is left (canonical); ``rules`` the set's name; ``trace`` the
    engine's firings in order; ``given`` the constraints asked about; ``deferred`` is
    true when a rule left the answer to the exact reference (an ``exact`` fact).
    """

    result: Constraint
    remaining: tuple[Constraint, ...]
    rules: str
    trace: tuple[Firing, ...] = ()
    given: tuple[Constraint, ...] = ()
    _descriptions: Mapping[str, str] = field(default_factory=dict, repr=False, compare=False)
    deferred: bool = False

    @property
    def resolved(self) -> bool:
        """Did the rules reduce the constraints to one?"""
        return self.result.code != "UNRESOLVED"

    def explain(self) -> list[str]:
        """Each firing as ``IF <constraint> AND <constraint> THEN <result> -- rule: description``."""
        lines = []
        for number, firing in enumerate(self.trace, 1):
            condition = " AND ".join(_label(fact) for fact in firing.matched)
            if firing.asserted:
                outcome = " AND ".join(_label(fact) for fact in firing.asserted)
            else:
                gone = {fact.tag for fact in firing.retracted}
                kept = [_label(fact) for fact in firing.matched if fact.tag not in gone]
                dropped = [_label(fact) for fact in firing.retracted]
                outcome = f"keep {' AND '.join(kept) or 'nothing'}, drop {' AND '.join(dropped) or 'nothing'}"
            description = self._descriptions.get(firing.rule, "")
            why = f"{firing.rule}: {description}" if description else firing.rule
            lines.append(f"{number}. IF {condition} THEN {outcome}  -- {why}")
        if self.deferred:
            lines.append(f"no code names what is left: the exact reference answers {self.result}")
        elif not self.resolved:
            left = "; ".join(str(c) for c in self.remaining) or "nothing"
            lines.append(f"no rule of {self.rules!r} applies further: UNRESOLVED, left with {left}")
        return lines


def _conclude(
    given: tuple[Constraint, ...], left: list[Constraint], rules: CompiledRules, trace: tuple[Firing, ...]
) -> Simplification:
    tol = rules.tol
    remaining = tuple(c.canonical(tol) for c in left)
    if not given:
        result = Constraint("FREE")
    elif len(remaining) == 1:
        result = remaining[0]
    else:
        result = Constraint("UNRESOLVED")
    return Simplification(result, remaining, rules.name, trace, given, rules.descriptions)


def _checked(constraints: Sequence[Constraint]) -> tuple[Constraint, ...]:
    given = tuple(constraints)
    for c in given:
        if not isinstance(c, Constraint):
            raise TypeError(f"expected Constraint values, got {c!r}")
    return given


def _cap(count: int, max_firings: int | None) -> int:
    # a pairwise set fires at most once per constraint; this leaves room for sets that do more
    return max_firings if max_firings is not None else 1000 + 100 * count


def simplify(
    constraints: Sequence[Constraint],
    rules: str | Path | RuleSet = "default",
    *,
    tol: Tolerance = DEFAULT,
    max_firings: int | None = None,
    trace: bool = True,
) -> Simplification:
    """Run a rule set over one body's constraints (world frame) to the one constraint left.

    Parameters
    ----------
    constraints : sequence of Constraint
        The body's constraints in world coordinates; none means FREE.
    rules : str, Path or RuleSet
        A shipped set's name (``paper``, ``default``), a rule file, or a loaded set;
        ``"exact"`` asks :func:`kr.dof.twists.exact_simplify` instead (no rules, no trace).
    max_firings : int, optional
        The engine's cap (default: generous for pairwise sets).
    trace : bool
        Keep the firings for :meth:`Simplification.explain` (off: faster, for callers
        that want the answer only; a body declared STATIONARY or already FIX is then
        answered without a run where the set's absorbing rules decide it alone).

    Raises
    ------
    rules.RuleError
        A bad rule set, a rule that fails while firing, or a runaway set (firing cap).
    ConstraintError
        The set left a fact that is no constraint (an unknown code, a missing vector).

    Example
    -------
    >>> from kr.dof.constraints import Constraint as C
    >>> str(simplify([C("TPR", (0, 0, 1)), C("TPR", (1, 0, 0))]).result)
    'TL cv=(0, 1, 0)'
    """
    given = _checked(constraints)
    if isinstance(rules, str) and rules == EXACT:
        result = exact_simplify(given, tol)
        return Simplification(result, (result,) if given else (), EXACT, (), given)
    compiled = compiled_rules(rules, tol)
    if len(given) <= 1 and compiled.pairwise:
        # no rule of a pairwise set can match fewer than two facts: nothing would fire
        return _conclude(given, list(given), compiled, ())
    cap = _cap(len(given), max_firings)
    if not trace:
        kept = compiled.shortcuts.absorbed(given, cap)
        if kept is not None:
            return _conclude(given, [kept], compiled, ())
    engine = Engine(compiled.program, max_firings=cap, keep_trace=trace)
    add = engine.assert_fact
    as_given: dict[int, Constraint] = {}
    for c in given:
        # keywords in the declared order: the memory keeps the dict as it is, no copy
        if compiled.rolls:
            add(FACT_TYPE, body=_ONE_BODY, code=c.code, cv=c.cv, point=c.point, pitch=c.pitch, source=c.source,
                roll=c.roll)
            continue
        fact = add(FACT_TYPE, body=_ONE_BODY, code=c.code, cv=c.cv, point=c.point, pitch=c.pitch, source=c.source)
        if c.roll is not None:
            as_given[fact.tag] = c
    engine.run()
    if engine.facts(EXACT_FACT):
        result = exact_simplify(given, tol)
        return Simplification(result, (result,), compiled.name, tuple(engine.trace), given, compiled.descriptions,
                              deferred=True)
    left = [_constraint_of(fact, compiled, as_given) for fact in engine.facts(FACT_TYPE)]
    return _conclude(given, left, compiled, tuple(engine.trace))
