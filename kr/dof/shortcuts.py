"""Rule runs that need not happen: one constraint that absorbs all the others.

A body declared STATIONARY never moves, whatever else holds it; one whose constraints
already include FIX cannot move alone (paper rules 7 and 8). A rule set says so with an
*absorbing* rule, "K and any other constraint of the body -> drop the other". When it
outranks every rule that could match, the engine fires it alone until one K is left, and
then nothing can fire: the answer is known before a fact is asserted, and the run (one
firing per constraint: 15,000 for the floor of a 10,000-body grid) is only its proof.

The rules are still data: nothing here names a shipped set. An absorbing rule is read off
the set's own rules, by its shape, and a set without one (or with one that something
could preempt) is run in full.

- :class:`Absorbing` -- one absorbing rule of a set: the code it keeps, the codes it
  spares, its salience.
- :class:`Shortcuts` -- what a compiled set allows: :func:`shortcuts_of` reads it from a
  :class:`~rules.RuleSet`; :meth:`Shortcuts.absorbed` answers for given constraints.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from kr.dof.constraints import VECTOR_CODES, Constraint
from rules import Pattern, Retract, Rule, RuleSet, Test
from rules.expressions import Binary, Literal, Var

__all__ = ["Absorbing", "Shortcuts", "shortcuts_of"]


@dataclass(frozen=True)
class Absorbing:
    """A rule "``code`` and any other constraint (unless its code is in ``spares``) -> drop the other"."""

    rank: int
    code: str
    spares: frozenset[str]
    salience: int


@dataclass(frozen=True)
class _Needs:
    """A rule's salience and the codes its positive patterns name: it matches only if facts of them all are there."""

    rank: int
    salience: int
    codes: frozenset[str]


def _literal_code(pattern: Pattern) -> str | None:
    for name, term in pattern.fields:
        if name == "code" and term.kind == "literal" and isinstance(term.value, str):
            return term.value
    return None


def _spared(test: Test, var: str | None) -> str | None:
    """The X of a test ``?var != 'X'`` (either way round), else None."""
    node = test.node
    if var is None or not isinstance(node, Binary) or node.op != "!=":
        return None
    for left, right in ((node.left, node.right), (node.right, node.left)):
        if isinstance(left, Var) and left.name == var and isinstance(right, Literal) and isinstance(right.value, str):
            return right.value
    return None


def _absorbing(rank: int, rule: Rule, fact_type: str) -> Absorbing | None:
    """``rule`` as an absorbing rule, if it has exactly that shape (nothing else may narrow it).

    The code kept carries no vector, so the fact left reads back as the very constraint
    given (a vector would be normalised again) and always as a constraint (OTHER needs
    its ``dof``, which no fact holds).
    """
    patterns = [c for c in rule.conditions if isinstance(c, Pattern)]
    tests = [c for c in rule.conditions if isinstance(c, Test)]
    if len(patterns) != 2 or len(tests) > 1 or any(p.negated or p.type != fact_type for p in patterns):
        return None
    if len(rule.actions) != 1 or not isinstance(rule.actions[0], Retract):
        return None
    (dropped,) = rule.actions[0].bindings if len(rule.actions[0].bindings) == 1 else (None,)
    others = [p for p in patterns if dropped is not None and p.binding == dropped]
    if len(others) != 1:
        return None
    other = others[0]
    keeper = patterns[0] if patterns[1] is other else patterns[1]
    code = _literal_code(keeper)
    if code is None or code in VECTOR_CODES or code == "OTHER":
        return None
    body_vars: set[str] = set()
    for name, term in keeper.fields:  # the keeper: its code, and any body
        if name == "body" and term.kind == "var":
            body_vars.add(term.value)
        elif name != "code":
            return None
    code_var: str | None = None
    for name, term in other.fields:  # the one dropped: any body, any code
        if name == "body" and term.kind == "var":
            body_vars.add(term.value)
        elif name == "code" and term.kind == "var":
            code_var = term.value
        else:
            return None
    if code_var is not None and code_var in body_vars:
        return None  # "code equals body" is a condition, not "any code"
    spares: frozenset[str] = frozenset()
    if tests:
        spared = _spared(tests[0], code_var)
        if spared is None or spared == code:
            return None
        spares = frozenset({spared})
    return Absorbing(rank, code, spares, rule.salience)


@dataclass(frozen=True)
class Shortcuts:
    """The absorbing rules of a set, and what every rule needs, to decide when a run is only a proof.

    Empty (no shortcut ever) unless every rule needs two facts and the set declares no
    field types for its constraint facts (asserting them could then fail).
    """

    absorbing: tuple[Absorbing, ...] = ()
    needs: tuple[_Needs, ...] = ()

    def absorbed(self, given: Sequence[Constraint], max_firings: int) -> Constraint | None:
        """The one constraint a run over ``given`` would leave, when an absorbing rule decides it alone.

        That is so when the rule's code K is given and none of the codes it spares (so
        it drops every other fact), every other rule of salience at least its own names
        a code no constraint given has (so none of them can fire: the rule only
        retracts), the K constraints given are all equal (so the one left is known) and
        the cap allows one firing per constraint dropped. Then, one fact left, no rule
        can fire. None means: run the rules.
        """
        if not self.absorbing or len(given) < 2 or len(given) - 1 > max_firings:
            return None
        codes = {c.code for c in given}
        for rule in self.absorbing:
            if rule.code not in codes or not rule.spares.isdisjoint(codes):
                continue
            if any(other.rank != rule.rank and other.salience >= rule.salience and other.codes <= codes
                   for other in self.needs):
                continue
            kept = [c for c in given if c.code == rule.code]
            if all(c == kept[0] for c in kept):
                return kept[0]
        return None


def shortcuts_of(rule_set: RuleSet, fact_type: str) -> Shortcuts:
    """The :class:`Shortcuts` of ``rule_set`` over facts of ``fact_type``."""
    rules = rule_set.rules
    if any(len(rule.patterns) < 2 for rule in rules) or rule_set.fact_types().get(fact_type):
        return Shortcuts()
    absorbing = tuple(a for a in (_absorbing(rank, rule, fact_type) for rank, rule in enumerate(rules))
                      if a is not None)
    needs = tuple(
        _Needs(rank, rule.salience, frozenset(code for p in rule.patterns if (code := _literal_code(p)) is not None))
        for rank, rule in enumerate(rules)
        # a rule that also needs a fact of another type cannot fire: only constraints are asserted
        if all(p.type == fact_type for p in rule.patterns)
    )
    return Shortcuts(absorbing, needs)
