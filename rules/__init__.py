"""rules: a small forward-chaining rule engine whose rule sets are YAML data.

Domain-free: it knows facts (a type and named fields) and rules, nothing of frames or
robots; callers register the functions their rules call.

- Rule language: :func:`load_rule_set`, :func:`load_rule_set_text` (loader, every problem
  reported), :class:`RuleSet`, :class:`Rule` and the parts in :mod:`rules.model`;
  expressions in :mod:`rules.expressions` (:func:`parse`).
- Functions: :class:`FunctionRegistry`, :func:`generic_functions`.
- Running: :func:`compile_rule_set` -> :class:`Program`; :class:`Engine` (working memory
  :class:`WorkingMemory` of :class:`Fact`, agenda with :class:`SalienceRecency` or
  another :class:`Strategy`, trace of :class:`Firing`, :func:`render_trace`).
- Shipped sets: :func:`shipped`, :func:`shipped_names`, :func:`locate`, :func:`sets_folder`.
- Errors: :mod:`rules.errors` (:class:`RuleError` and below).
"""

from __future__ import annotations

from rules.agenda import STRATEGIES, Agenda, SalienceOrder, SalienceRecency, Strategy
from rules.catalog import locate, sets_folder, shipped, shipped_names
from rules.engine import DEFAULT_MAX_FIRINGS, DEFAULT_MAX_MATCHES, Engine
from rules.errors import (
    EvaluationError,
    ExpressionError,
    FactError,
    FiringCapError,
    MatchCapError,
    RuleError,
    RuleSetError,
    SourceError,
    UnknownFunctionError,
    UnknownRuleSetError,
)
from rules.expressions import parse
from rules.functions import Function, FunctionRegistry, generic_functions
from rules.loader import load_rule_set, load_rule_set_text
from rules.memory import Fact, WorkingMemory
from rules.model import FIELD_TYPES, Assert, Modify, Pattern, Retract, Rule, RuleSet, Term, Test
from rules.program import Program, compile_rule_set
from rules.trace import Firing, render_trace

__all__ = [
    "Agenda",
    "SalienceRecency",
    "SalienceOrder",
    "Strategy",
    "STRATEGIES",
    "locate",
    "sets_folder",
    "shipped",
    "shipped_names",
    "DEFAULT_MAX_FIRINGS",
    "DEFAULT_MAX_MATCHES",
    "Engine",
    "EvaluationError",
    "ExpressionError",
    "FiringCapError",
    "MatchCapError",
    "RuleError",
    "RuleSetError",
    "SourceError",
    "UnknownFunctionError",
    "UnknownRuleSetError",
    "parse",
    "Function",
    "FunctionRegistry",
    "generic_functions",
    "load_rule_set",
    "load_rule_set_text",
    "Fact",
    "FactError",
    "WorkingMemory",
    "FIELD_TYPES",
    "Assert",
    "Modify",
    "Pattern",
    "Retract",
    "Rule",
    "RuleSet",
    "Term",
    "Test",
    "Program",
    "compile_rule_set",
    "Firing",
    "render_trace",
]
