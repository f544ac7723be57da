"""Check a rule set against the exact reference: ``kr rules check``.

A rule set is data, so it can be wrong; :func:`kr.dof.twists.exact_simplify` is the
answer it should give. The checker runs both on many generated combinations and reports
each kind of disagreement once, shrunk to a smallest example.

- :data:`CHECK_CODES`, :data:`RELATIONS` -- the codes combined and how a pair sits;
  :data:`FLAT_CODES`, :data:`CURVED_CHECK_CODES` -- the codes of flat contacts, fits and
  threads, and of curved contacts; :data:`TABLE_CASES` -- how many cases the tables of
  pairs fill.
- :func:`generate_cases` -- combinations of 2-4 constraints with parallel, perpendicular
  and oblique vectors on coaxial, offset, intersecting and skew axes, near the origin and
  far from it (up to :data:`FAR` away, where a reference that mixes scales badly fails).
- :func:`describe_relation` -- how two constraints sit, in the words of :data:`RELATIONS`.
- :func:`check_rules` -- a set's conclusions against the exact reference;
  :class:`RuleCheck` and :class:`Disagreement` hold the answer.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from kr.dof.constraints import CODES, Constraint
from kr.dof.simplify import EXACT, Simplification, compiled_rules, simplify
from kr.dof.twists import exact_simplify, same_motion
from kr.geometry.tolerance import DEFAULT, Tolerance, is_coaxial, is_parallel, is_perpendicular
from rules import RuleSet

__all__ = [
    "CHECK_CODES",
    "FLAT_CODES",
    "CURVED_CHECK_CODES",
    "RELATIONS",
    "FAR",
    "TABLE_CASES",
    "generate_cases",
    "describe_relation",
    "Disagreement",
    "RuleCheck",
    "check_rules",
]

#: The codes of flat contacts, fits and threads: their tables come first, as they did
#: before the curved codes came, so that a check of a few hundred cases checks what it did.
FLAT_CODES = ("FREE", "TPR", "TLR", "TL", "RL", "FIX", "STATIONARY", "HEL")
#: The codes of curved contacts, paired with every code in tables after the flat ones.
CURVED_CHECK_CODES = ("TPRP", "TPRL", "RP")
#: The codes combined by :func:`generate_cases`.
CHECK_CODES = FLAT_CODES + CURVED_CHECK_CODES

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

#: The farthest from the origin a generated case is placed (a far case is 1e3 to FAR away).
FAR = 1.0e6
_NEAR_FAR = 1.0e3

def _pairs_of(codes: tuple[str, ...], wanted: tuple[str, ...] | None = None) -> list[tuple[str, str]]:
    """Every unordered pair of ``codes`` (with ``wanted``: those holding one of them), in table order."""
    return [(first, second) for i, first in enumerate(codes) for second in codes[i:]
            if wanted is None or first in wanted or second in wanted]


_FLAT_PAIRS = _pairs_of(FLAT_CODES)
_CURVED_PAIRS = _pairs_of(CHECK_CODES, CURVED_CHECK_CODES)
#: How many cases the pair tables fill (the flat codes' along the axes, turned, far away;
#: then the curved codes' the same three ways) before the random combinations begin.
TABLE_CASES = 3 * (len(_FLAT_PAIRS) + len(_CURVED_PAIRS)) * len(RELATIONS)


def _random_rotation(rng: np.random.Generator) -> np.ndarray:
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q *= np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q


def _make(code: str, cv: np.ndarray, point: np.ndarray, pitch: float, source: str,
          roll: np.ndarray | None = None) -> Constraint:
    if code in ("FREE", "FIX", "STATIONARY"):
        return Constraint(code, source=source)
    if code in ("TPR", "TL"):
        return Constraint(code, tuple(cv.tolist()), source=source)
    if code == "RP":
        return Constraint(code, point=tuple(point.tolist()), source=source)
    if code == "TPRL":
        if roll is None:
            raise ValueError("expected a roll direction for a TPRL")
        return Constraint(code, tuple(cv.tolist()), tuple(point.tolist()), source=source, roll=tuple(roll.tolist()))
    return Constraint(code, tuple(cv.tolist()), tuple(point.tolist()), pitch if code == "HEL" else None, source)


def _across(v: np.ndarray, other: np.ndarray) -> np.ndarray:
    """A unit direction at right angles to ``v``: along ``v x other``."""
    c = np.cross(v, other)
    return np.asarray(c / np.linalg.norm(c), dtype=np.float64)


def _frame(rng: np.random.Generator, far: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """A random rotation (columns: the local axes) and origin, with round-ish numbers;
    a far origin lies 1e3 to :data:`FAR` from the world origin in a random direction."""
    rotation = _random_rotation(rng)
    origin = rng.uniform(-20, 20, size=3)
    if far:
        direction = rng.normal(size=3)
        distance = 10.0 ** rng.uniform(math.log10(_NEAR_FAR), math.log10(FAR))
        origin = origin + distance * direction / np.linalg.norm(direction)
    return rotation, np.round(origin, 1)


def _pair(
    codes: tuple[str, str], relation: tuple[str, str], rng: np.random.Generator, aligned: bool, far: bool
) -> tuple[Constraint, ...]:
    R, origin = (np.eye(3), np.zeros(3)) if aligned else _frame(rng, far)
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
    rolls: list[np.ndarray | None] = [None, None]
    if "TPRL" in codes:  # drawn only then: the flat tables' numbers are what they were
        # the first along x or y; the second along y (shared with the first's plane) or across it
        rolls = [x if rng.random() < 0.5 else y, y if rng.random() < 0.5 else _across(d2, y)]
    return (_make(codes[0], z, origin, pitch, "c1", rolls[0]), _make(codes[1], d2, p2, other_pitch, "c2", rolls[1]))


def _pair_table(rng: np.random.Generator, pairs: list[tuple[str, str]], aligned: bool,
                far: bool = False) -> list[tuple[Constraint, ...]]:
    return [_pair(pair, relation, rng, aligned, far) for pair in pairs for relation in RELATIONS]


def _random_case(rng: np.random.Generator, far: bool) -> tuple[Constraint, ...]:
    """2-4 constraints whose vectors and axes are drawn from a few related ones, so that
    parallel, perpendicular, coaxial and offset combinations come up often."""
    R, origin = _frame(rng, far)
    directions = [R[:, 2], R[:, 0], R[:, 1], (R[:, 2] + R[:, 0]) / math.sqrt(2.0), R @ np.array([0.6, 0.0, 0.8])]
    points = [origin, origin + 4.0 * R[:, 1], origin + 3.0 * R[:, 2], origin + 2.5 * R[:, 0] - 1.5 * R[:, 1]]
    weights = np.array([1, 6, 6, 4, 4, 1, 1, 3, 3, 3, 2], dtype=float)
    count = int(rng.integers(2, 5))
    case = []
    for index in range(count):
        code = str(rng.choice(CHECK_CODES, p=weights / weights.sum()))
        d = directions[int(rng.integers(len(directions)))] * (1 if rng.random() < 0.5 else -1)
        p = points[int(rng.integers(len(points)))] + float(rng.choice([0.0, 6.0])) * d
        pitch = float(rng.choice([1.5, -2.0]))
        roll = None
        if code == "TPRL":  # across d, towards another of the few directions: shared lines come up often
            others = [e for e in directions if np.linalg.norm(np.cross(d, e)) > 0.1]
            roll = _across(d, others[int(rng.integers(len(others)))])
        case.append(_make(code, d, p, pitch, f"c{index + 1}", roll))
    return tuple(case)


def generate_cases(count: int, seed: int = 0) -> list[tuple[Constraint, ...]]:
    """``count`` combinations to check, the same for the same seed.

    First a table of every pair of :data:`FLAT_CODES` in every one of :data:`RELATIONS`
    along the world axes (so that the examples a check prints are easy to read), then
    the table again in a random frame each, then again in a random frame far from the
    origin (1e3 to :data:`FAR` away); then the same three tables of every pair holding a
    code of :data:`CURVED_CHECK_CODES` (a TPRL's roll along an axis of the frame, or across
    the other constraint's vector); then random combinations of 2-4 of
    :data:`CHECK_CODES`, every other one far from the origin. The flat tables are the
    cases a check made before the curved codes came, number for number.

    Raises
    ------
    ValueError
        For a negative ``count``.
    """
    if count < 0:
        raise ValueError(f"expected a number of cases >= 0, got {count}")
    rng = np.random.default_rng(seed)
    cases: list[tuple[Constraint, ...]] = []
    for pairs in (_FLAT_PAIRS, _CURVED_PAIRS):
        for aligned, far in ((True, False), (False, False), (False, True)):
            if len(cases) >= count:
                break
            cases += _pair_table(rng, pairs, aligned, far)
    del cases[count:]
    while len(cases) < count:
        cases.append(_random_case(rng, far=len(cases) % 2 == 1))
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
    # Compared as subspaces near the case where the canonical forms, nearest the origin, are
    # too far away to tell (a direction rounded at 1e5 from the origin, seen 1e5 away again).
    if said.resolved and (said.result.same_as(exact, tol) or same_motion(said.result, exact, tol, about=_where(case))):
        return None
    return said, exact


def _where(case: Sequence[Constraint]) -> tuple[float, float, float]:
    """A point near the case's constraints: the centroid of their points (the origin if none)."""
    points = [c.point for c in case if c.point is not None]
    if not points:
        return (0.0, 0.0, 0.0)
    x, y, z = np.mean(np.asarray(points, dtype=np.float64), axis=0)
    return (float(x), float(y), float(z))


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
    smallest example, with the number of cases of that kind.

    Raises
    ------
    rules.RuleError
        An unknown or broken rule set (as :func:`kr.dof.simplify.compiled_rules`).
    """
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
