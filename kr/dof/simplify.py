"""Simplify a body's constraints by running a rule set, and check a set against the exact answer.

The knowledge base turns each constraint into a fact ``constraint(body, code, cv, point,
pitch, source)``, runs a rule set (paper section 7: rules applied pairwise until one
constraint remains) and reads the one left back. The rules are data
(``rules/sets/*.yaml``); this module only feeds them and reads the answer.

- :func:`simplify` -- one body's constraints (world frame) to a :class:`Simplification`;
  ``rules="exact"`` (:data:`EXACT`) answers with the twist-space reference instead.
- :class:`Simplification` -- ``result`` (``UNRESOLVED`` when the set cannot reduce the
  constraints to one), ``remaining``, ``rules``, ``trace``; :meth:`Simplification.explain`.
- :func:`compiled_rules` -- the loaded and compiled set, cached per (source, tolerance).
- :func:`generate_cases` -- combinations of 2-4 constraints with parallel, perpendicular
  and oblique vectors on coaxial, offset, intersecting and skew axes.
- :func:`check_rules` -- a set's conclusions against :func:`kr.dof.twists.exact_simplify`;
  :class:`RuleCheck` and :class:`Disagreement` hold the answer.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from kr.dof.constraints import CODES, Constraint
from kr.dof.rule_functions import rule_functions
from kr.dof.twists import exact_simplify
from kr.errors import ConstraintError
from kr.geometry.tolerance import DEFAULT, Tolerance, is_coaxial, is_parallel, is_perpendicular
from rules import Engine, Fact, Firing, Program, RuleSet, RuleSetError, compile_rule_set, load_rule_set

__all__ = [
    "EXACT",
    "FACT_TYPE",
    "FACT_FIELDS",
    "CompiledRules",
    "Simplification",
    "compiled_rules",
    "simplify",
    "generate_cases",
    "Disagreement",
    "RuleCheck",
    "check_rules",
    "describe_relation",
    "CHECK_CODES",
    "RELATIONS",
]

#: The name that asks for the exact twist-space reference instead of a rule set.
EXACT = "exact"

#: The fact a constraint becomes, and its fields, as rule sets declare them.
FACT_TYPE = "constraint"
FACT_FIELDS = ("body", "code", "cv", "point", "pitch", "source")

_ONE_BODY = "body"


@dataclass(frozen=True)
class CompiledRules:
    """A loaded rule set compiled against the rule functions of one tolerance.

    ``pairwise`` is true when every rule needs two or more facts, so that a body with at
    most one constraint cannot make any rule fire (its answer is that constraint).
    """

    rule_set: RuleSet
    program: Program
    tol: Tolerance
    pairwise: bool
    descriptions: Mapping[str, str] = field(default_factory=dict)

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


def _check_schema(rule_set: RuleSet) -> None:
    declared = rule_set.fact_fields().get(FACT_TYPE)
    if declared is not None and tuple(declared) != FACT_FIELDS:
        place = rule_set.source or rule_set.name
        raise RuleSetError(
            [
                f"{place}: rule set {rule_set.name!r}: expected facts: {FACT_TYPE}: [{', '.join(FACT_FIELDS)}], "
                f"got {FACT_TYPE}: [{', '.join(declared)}]"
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
    _check_schema(rule_set)
    program = compile_rule_set(rule_set, functions)
    pairwise = all(len(rule.patterns) >= 2 for rule in rule_set.rules)
    descriptions = {rule.name: rule.description for rule in rule_set.rules}
    compiled = CompiledRules(rule_set, program, tol, pairwise, descriptions)
    _CACHE[key] = compiled
    return compiled


def _fact_fields(body: str, c: Constraint) -> dict[str, Any]:
    return {"body": body, "code": c.code, "cv": c.cv, "point": c.point, "pitch": c.pitch, "source": c.source}


def _constraint_of(fact: Fact, rules: CompiledRules) -> Constraint:
    fields = fact.fields
    try:
        get = fields.get
        return Constraint(get("code"), get("cv"), get("point"), get("pitch"), get("source"))
    except ConstraintError as err:
        place = rules.rule_set.source or rules.name
        message = f"{place}: rule set {rules.name!r} left a fact that is no constraint, {fact}: {err}"
        raise ConstraintError(message) from err


def _label(fact: Fact) -> str:
    fields = fact.fields
    try:
        constraint = Constraint(fields.get("code"), fields.get("cv"), fields.get("point"), fields.get("pitch"))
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
    engine's firings in order; ``given`` the constraints asked about.
    """

    result: Constraint
    remaining: tuple[Constraint, ...]
    rules: str
    trace: tuple[Firing, ...] = ()
    given: tuple[Constraint, ...] = ()
    _descriptions: Mapping[str, str] = field(default_factory=dict, repr=False, compare=False)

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
        if not self.resolved:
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
        Keep the firings for :meth:`Simplification.explain` (off: about 40% faster, for
        callers that want the answer only).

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
    engine = Engine(compiled.program, max_firings=_cap(len(given), max_firings), keep_trace=trace)
    for c in given:
        engine.assert_fact(FACT_TYPE, _fact_fields(_ONE_BODY, c))
    engine.run()
    left = [_constraint_of(fact, compiled) for fact in engine.facts(FACT_TYPE)]
    return _conclude(given, left, compiled, tuple(engine.trace))


# -- checking a rule set against the exact reference ------------------------------------

#: The codes combined by :func:`generate_cases`.
CHECK_CODES = ("FREE", "TPR", "TLR", "TL", "RL", "FIX", "STATIONARY", "HEL")

#: How the second constraint of a pair sits relative to the first: direction, then axis.
RELATIONS = (
    ("parallel", "coaxial"),
    ("antiparallel", "coaxial"),
    ("parallel", "offset"),
    ("perpendicular", "intersecting"),
    ("perpendicular", "skew"),
    ("oblique", "intersecting"),
    ("oblique", "skew"),
)


def _random_rotation(rng: np.random.Generator) -> np.ndarray:
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q *= np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q


def _make(code: str, cv: np.ndarray, point: np.ndarray, pitch: float, source: str) -> Constraint:
    if code in ("FREE", "FIX", "STATIONARY"):
        return Constraint(code, source=source)
    if code in ("TPR", "TL"):
        return Constraint(code, tuple(cv.tolist()), source=source)
    return Constraint(code, tuple(cv.tolist()), tuple(point.tolist()), pitch if code == "HEL" else None, source)


def _frame(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """A random rotation (columns: the local axes) and origin, with round-ish numbers."""
    return _random_rotation(rng), np.round(rng.uniform(-20, 20, size=3), 1)


def _pair(
    codes: tuple[str, str], relation: tuple[str, str], rng: np.random.Generator, aligned: bool
) -> tuple[Constraint, ...]:
    R, origin = (np.eye(3), np.zeros(3)) if aligned else _frame(rng)
    x, y, z = R[:, 0], R[:, 1], R[:, 2]
    oblique = math.radians(float(rng.choice([30.0, 50.0, 70.0])))
    direction, axis = relation
    d2 = {
        "parallel": z,
        "antiparallel": -z,
        "perpendicular": x,
        "oblique": math.cos(oblique) * z + math.sin(oblique) * x,
    }[direction]
    spacing = float(rng.choice([2.0, 5.0, 12.5]))
    p2 = {
        "coaxial": origin + spacing * z,
        "offset": origin + spacing * y,
        "intersecting": origin,
        "skew": origin + spacing * y,  # y is normal to both directions: the axes miss
    }[axis]
    pitch = float(rng.choice([1.5, -2.0]))
    other_pitch = pitch if rng.random() < 0.5 else -pitch
    return (_make(codes[0], z, origin, pitch, "c1"), _make(codes[1], d2, p2, other_pitch, "c2"))


def _pair_table(rng: np.random.Generator, aligned: bool) -> list[tuple[Constraint, ...]]:
    table = []
    for i, first in enumerate(CHECK_CODES):
        for second in CHECK_CODES[i:]:
            for relation in RELATIONS:
                table.append(_pair((first, second), relation, rng, aligned))
    return table


def _random_case(rng: np.random.Generator) -> tuple[Constraint, ...]:
    """2-4 constraints whose vectors and axes are drawn from a few related ones, so that
    parallel, perpendicular, coaxial and offset combinations come up often."""
    R, origin = _frame(rng)
    directions = [R[:, 2], R[:, 0], R[:, 1], (R[:, 2] + R[:, 0]) / math.sqrt(2.0), R @ np.array([0.6, 0.0, 0.8])]
    points = [origin, origin + 4.0 * R[:, 1], origin + 3.0 * R[:, 2], origin + 2.5 * R[:, 0] - 1.5 * R[:, 1]]
    weights = np.array([1, 6, 6, 4, 4, 1, 1, 3], dtype=float)
    count = int(rng.integers(2, 5))
    case = []
    for index in range(count):
        code = str(rng.choice(CHECK_CODES, p=weights / weights.sum()))
        d = directions[int(rng.integers(len(directions)))] * (1 if rng.random() < 0.5 else -1)
        p = points[int(rng.integers(len(points)))] + float(rng.choice([0.0, 6.0])) * d
        pitch = float(rng.choice([1.5, -2.0]))
        case.append(_make(code, d, p, pitch, f"c{index + 1}"))
    return tuple(case)


def generate_cases(count: int, seed: int = 0) -> list[tuple[Constraint, ...]]:
    """``count`` combinations to check: a table of every pair of :data:`CHECK_CODES` in
    every one of :data:`RELATIONS`, first along the world axes (so that the examples a
    check prints are easy to read), then again in a random frame each; then random
    combinations of 2-4."""
    if count < 0:
        raise ValueError(f"expected a number of cases >= 0, got {count}")
    rng = np.random.default_rng(seed)
    cases = (_pair_table(rng, aligned=True) + _pair_table(rng, aligned=False))[:count]
    while len(cases) < count:
        cases.append(_random_case(rng))
    return cases


@dataclass(frozen=True)
class Disagreement:
    """A smallest example of one kind of disagreement, and how many cases showed that kind."""

    constraints: tuple[Constraint, ...]
    rules_say: Simplification
    exact: Constraint
    count: int = 1

    def to_json(self) -> dict[str, Any]:
        said = self.rules_say.result.to_json()
        if not self.rules_say.resolved:
            said["remaining"] = [c.to_json() for c in self.rules_say.remaining]
        return {
            "constraints": [{**c.to_json(), "source": c.source} for c in self.constraints],
            "rules_say": said,
            "exact": self.exact.to_json(),
            "count": self.count,
            "firings": [firing.rule for firing in self.rules_say.trace],
        }


@dataclass(frozen=True)
class RuleCheck:
    """The outcome of :func:`check_rules`: the set's name, how many cases, what disagreed."""

    rules: str
    cases: int
    disagreements: tuple[Disagreement, ...]

    @property
    def agrees(self) -> bool:
        return not self.disagreements

    def to_json(self) -> dict[str, Any]:
        return {"rules": self.rules, "cases": self.cases, "disagreements": [d.to_json() for d in self.disagreements]}


def _disagrees(
    case: Sequence[Constraint], source: str | RuleSet, tol: Tolerance
) -> tuple[Simplification, Constraint] | None:
    said = simplify(case, source, tol=tol)
    exact = exact_simplify(case, tol)
    if said.resolved and said.result.same_as(exact, tol):
        return None
    return said, exact


def _shrink(case: tuple[Constraint, ...], source: str | RuleSet, tol: Tolerance) -> tuple[Constraint, ...]:
    """Drop constraints one at a time while the rules still disagree with the exact answer."""
    changed = True
    while changed and len(case) > 1:
        changed = False
        for index in range(len(case)):
            smaller = case[:index] + case[index + 1 :]
            if _disagrees(smaller, source, tol) is not None:
                case, changed = smaller, True
                break
    return case


def describe_relation(a: Constraint, b: Constraint, tol: Tolerance = DEFAULT) -> str:
    """How two constraints sit: their vectors (parallel, perpendicular, oblique) and, when
    both have axes, the axes (coaxial, offset, intersecting, skew); '' if neither applies."""
    if a.cv is None or b.cv is None:
        return ""
    if is_parallel(a.cv, b.cv, tol):
        direction = "parallel"
    elif is_perpendicular(a.cv, b.cv, tol):
        direction = "perpendicular"
    else:
        direction = "oblique"
    if a.point is None or b.point is None:
        return direction
    if direction == "parallel":
        axis = "coaxial" if is_coaxial(a.point, a.cv, b.point, b.cv, tol) else "offset"
    else:
        normal = np.cross(a.cv, b.cv)
        gap = abs(float(np.dot(np.subtract(b.point, a.point), normal / np.linalg.norm(normal))))
        axis = "intersecting" if gap <= tol.linear else "skew"
    return f"{direction}, {axis}"


def _kind(case: Sequence[Constraint], said: Simplification, exact: Constraint, tol: Tolerance) -> tuple[Any, ...]:
    """What makes two disagreements alike: the codes left stuck together, or the codes and
    how they sit for a wrong conclusion."""
    order = CODES.index
    if not said.resolved:
        return ("stuck", tuple(sorted((c.code for c in said.remaining), key=order)))
    relation = describe_relation(case[0], case[1], tol) if len(case) == 2 else ""
    codes = tuple(sorted((c.code for c in case), key=order))
    return ("wrong", codes, relation, said.result.code, exact.code)


def check_rules(
    rules: str | Path | RuleSet = "default", cases: int = 1000, seed: int = 0, *, tol: Tolerance = DEFAULT
) -> RuleCheck:
    """Compare a rule set's conclusions with :func:`kr.dof.twists.exact_simplify` on
    :func:`generate_cases`; each kind of disagreement is reported once, shrunk to a
    smallest example, with the number of cases of that kind."""
    if isinstance(rules, str) and rules == EXACT:
        source: str | RuleSet = EXACT
        name = EXACT
    else:
        source = compiled_rules(rules, tol).rule_set
        name = source.name
    found: dict[tuple[Any, ...], Disagreement] = {}
    for case in generate_cases(cases, seed):
        outcome = _disagrees(case, source, tol)
        if outcome is None:
            continue
        small = _shrink(case, source, tol)
        said, exact = _disagrees(small, source, tol) or outcome
        key = _kind(small, said, exact, tol)
        earlier = found.get(key)
        if earlier is None:
            found[key] = Disagreement(small, said, exact, 1)
        else:
            found[key] = Disagreement(earlier.constraints, earlier.rules_say, earlier.exact, earlier.count + 1)
    ordered = sorted(found.values(), key=lambda d: (len(d.constraints), [CODES.index(c.code) for c in d.constraints]))
    return RuleCheck(name, cases, tuple(ordered))
