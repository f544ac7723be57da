"""The bounds a rule file and a run are held to, so that no input costs more than it says.

Every bound is documented in ``docs/rule-language.md`` (Limits); a file beyond one is
refused at load time with its place and the bound named, a run beyond one stops with an
error naming the rule.

- :data:`MAX_EXPRESSION_CHARS`, :data:`MAX_STRING_CHARS` -- the text of one expression,
  and of a string literal in it.
- :data:`MAX_NESTING`, :data:`MAX_DEPTH`, :data:`MAX_NODES` -- how deep an expression
  nests (parentheses, calls, prefix operators), how deep its tree is (flat chains such
  as ``a + b + c`` count: each operator is a level), and how many parts it has.
- :data:`MAX_INTEGER` -- the largest integer, in size, an expression may write or compute.
- :data:`MAX_EXTENDS` -- how many ``extends`` a chain of rule files may make.
- :data:`DEFAULT_MAX_FIRINGS`, :data:`DEFAULT_MAX_MATCHES` -- what one run may do unless
  the engine or the call says otherwise: rules fired, and partial matches tried.
"""

from __future__ import annotations

__all__ = [
    "MAX_EXPRESSION_CHARS",
    "MAX_STRING_CHARS",
    "MAX_NESTING",
    "MAX_DEPTH",
    "MAX_NODES",
    "MAX_INTEGER",
    "MAX_EXTENDS",
    "DEFAULT_MAX_FIRINGS",
    "DEFAULT_MAX_MATCHES",
]

#: Characters in one expression's text (checked before it is read).
MAX_EXPRESSION_CHARS = 100_000

#: Characters in one string literal of an expression.
MAX_STRING_CHARS = 1_000

#: Levels of nesting: parentheses, calls and prefix operators inside one another.
MAX_NESTING = 64

#: Levels of an expression's tree, in nodes from the top to the deepest literal or
#: variable: a flat chain of n operands (``a + b + ... + n``) is n levels. Half the
#: nesting bound, so that an expression's text as ``render`` writes it (each operator
#: in parentheses: ``((a + b) + c)``) always reads back.
MAX_DEPTH = 32

#: Parts (literals, variables, operators, calls, vectors, indexes) of one expression.
MAX_NODES = 1_000

#: The largest integer in size an expression may write or compute: 2**63 - 1.
MAX_INTEGER = 2**63 - 1

#: ``extends`` in a chain of rule files (so 17 files at most).
MAX_EXTENDS = 16

#: The firing cap of one run.
DEFAULT_MAX_FIRINGS = 100_000

#: The partial matches (a candidate fact tried at a join step or against a ``not:``)
#: one run may try: about a second of work, where kr's own runs try about one per firing.
DEFAULT_MAX_MATCHES = 1_000_000
