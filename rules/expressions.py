"""The safe expression language of rule sets: tokenizer, Pratt parser, checker, compiler.

Grammar, loosest binding first: ``or``; ``and``; prefix ``not``; comparisons
``== != < <= > >=`` (they do not chain); ``+ -``; ``* / %``; prefix ``-``; calls
``f(a, b)`` and indexing ``v[0]``. Atoms: numbers (``1``, ``2.5``, ``1e-3``), strings in
single or double quotes (no escapes), ``true false null``, variables ``?name``, vectors
``[a, b, c]`` (tuples), parentheses. Binary operators of one level group to the left.

Semantics: arithmetic and ordering take numbers only (a string or vector there is an
error, not a concatenation); ``==``/``!=`` compare any values; ``and``/``or`` short-circuit
and ``not`` negates the truth of a value. Safety: there is no attribute access (``.``
does not tokenize), no names but calls of registered functions (a name starting with
``_`` is refused, so ``__import__`` never parses), indexes are integers, and nothing
reaches Python except through a :class:`~rules.functions.FunctionRegistry`. Size: an
expression is held to the bounds of :mod:`rules.limits` (its text, its string literals,
its nesting, its tree's depth and size, and its integers, written or computed), so
that reading, compiling or evaluating one never recurses or computes without bound.

- :class:`Node` and its kinds -- :class:`Literal`, :class:`Var`, :class:`Unary`,
  :class:`Binary`, :class:`Call`, :class:`Vector`, :class:`Index`; each knows its column.
- :func:`parse` -- text to a tree; raises :class:`~rules.errors.ExpressionError`.
- :func:`variables` -- the variable names a tree reads; :func:`walk` -- all its nodes.
- :func:`check` -- the problems of a tree against a registry and the bound variables
  (unknown function, wrong number of arguments, unbound variable, constant type error),
  as ``(column, message)`` pairs, all of them.
- :func:`compile_node` -- a checked tree to a closure ``bindings -> value``.
- :func:`render` -- a tree back to text.
"""

from __future__ import annotations

import operator
import re
import sys
from collections.abc import Callable, Collection
from dataclasses import dataclass, field
from typing import Any

from rules.errors import ExpressionError
from rules.functions import FunctionRegistry
from rules.limits import MAX_DEPTH, MAX_EXPRESSION_CHARS, MAX_INTEGER, MAX_NESTING, MAX_NODES, MAX_STRING_CHARS

__all__ = [
    "Node",
    "Literal",
    "Var",
    "Unary",
    "Binary",
    "Call",
    "Vector",
    "Index",
    "parse",
    "variables",
    "walk",
    "check",
    "compile_node",
    "render",
    "Bindings",
    "MAX_NESTING",
]

Bindings = dict[str, Any]
Compiled = Callable[[Any], Any]  # of the bindings (or, compiled with slots, of the facts' field dicts)
#: Where a variable is read from when an expression is compiled on facts' fields: (i, field).
Slots = dict[str, tuple[int, str]]


@dataclass(frozen=True)
class Node:
    """A node of an expression tree; ``column`` is 1-based in the expression's text (not compared)."""

    column: int = field(compare=False)


@dataclass(frozen=True)
class Literal(Node):
    value: Any


@dataclass(frozen=True)
class Var(Node):
    name: str


@dataclass(frozen=True)
class Unary(Node):
    op: str
    operand: Node


@dataclass(frozen=True)
class Binary(Node):
    op: str
    left: Node
    right: Node


@dataclass(frozen=True)
class Call(Node):
    name: str
    args: tuple[Node, ...]


@dataclass(frozen=True)
class Vector(Node):
    items: tuple[Node, ...]


@dataclass(frozen=True)
class Index(Node):
    target: Node
    index: Node


# -- tokenizer ---------------------------------------------------------------------

_TOKEN = re.compile(
    r"""
    (?P<space>\s+)
  | (?P<number>(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?)
  | (?P<string>"[^"\\]*(?:\\.[^"\\]*)*"|'[^'\\]*(?:\\.[^'\\]*)*')
  | (?P<var>\?[A-Za-z_][A-Za-z0-9_]*)
  | (?P<name>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<op>==|!=|<=|>=|[-+*/%<>()\[\],])
    """,
    re.VERBOSE | re.ASCII,
)
_KEYWORDS = {"and", "or", "not", "true", "false", "null"}
_CONSTANTS = {"true": True, "false": False, "null": None}


@dataclass(frozen=True)
class _Token:
    kind: str  # number string var name op end
    text: str
    column: int


def _tokenize(text: str) -> list[_Token]:
    tokens: list[_Token] = []
    pos = 0
    while pos < len(text):
        match = _TOKEN.match(text, pos)
        if match is None:
            if text[pos] == ".":
                raise ExpressionError("expected an operator, got '.' (there is no attribute access)", pos + 1)
            raise ExpressionError(f"expected an operator, name, number or string, got {text[pos]!r}", pos + 1)
        kind = match.lastgroup or ""
        if kind == "string" and "\\" in match.group():
            raise ExpressionError("expected a string without backslash escapes", pos + 1)
        if kind == "string" and match.end() - pos - 2 > MAX_STRING_CHARS:
            message = f"expected a string of at most {MAX_STRING_CHARS:,} characters, got {match.end() - pos - 2:,}"
            raise ExpressionError(message, pos + 1)
        if kind != "space":
            tokens.append(_Token(kind, match.group(), pos + 1))
        pos = match.end()
    tokens.append(_Token("end", "", len(text) + 1))
    return tokens


# -- parser (precedence climbing, Pratt style) ---------------------------------------

_BINARY = {
    "or": 1,
    "and": 2,
    **dict.fromkeys(("==", "!=", "<", "<=", ">", ">="), 4),
    **dict.fromkeys(("+", "-"), 5),
    **dict.fromkeys(("*", "/", "%"), 6),
}
_COMPARISON_POWER = 4
_NOT_POWER = 3
_NEG_POWER = 7



def _got(token: _Token) -> str:
    return "the end" if token.kind == "end" else repr(token.text)


class _Parser:
    def __init__(self, text: str) -> None:
        self.tokens = _tokenize(text)
        self.pos = 0
        self.depth = 0

    def peek(self) -> _Token:
        return self.tokens[self.pos]

    def take(self) -> _Token:
        token = self.tokens[self.pos]
        self.pos += 1
        return token

    def expect(self, text: str) -> _Token:
        token = self.take()
        if token.text != text or token.kind != "op":
            raise ExpressionError(f"expected {text!r}, got {_got(token)}", token.column)
        return token

    def parse(self) -> Node:
        node = self.expression(0)
        token = self.peek()
        if token.kind != "end":
            raise ExpressionError(f"expected an operator or the end, got {_got(token)}", token.column)
        return node

    def expression(self, min_power: int) -> Node:
        self.depth += 1
        if self.depth > MAX_NESTING:
            message = f"expected at most {MAX_NESTING} levels of nesting, got more"
            raise ExpressionError(message, self.peek().column)
        left = self.prefix()
        while True:
            token = self.peek()
            is_operator = token.kind == "op" or (token.kind == "name" and token.text in ("and", "or"))
            power = _BINARY.get(token.text) if is_operator else None
            if power is None or power <= min_power:
                self.depth -= 1
                return left
            self.take()
            right = self.expression(power)
            if power == _COMPARISON_POWER and isinstance(left, Binary) and _BINARY[left.op] == _COMPARISON_POWER:
                raise ExpressionError(
                    f"expected one comparison, got a chain ({left.op} then {token.text}); join them with 'and'",
                    token.column,
                )
            left = Binary(token.column, token.text, left, right)

    def prefix(self) -> Node:
        token = self.take()
        if token.kind == "number":
            return self.postfix(Literal(token.column, _number(token)))
        if token.kind == "string":
            return self.postfix(Literal(token.column, token.text[1:-1]))
        if token.kind == "var":
            return self.postfix(Var(token.column, sys.intern(token.text[1:])))
        if token.kind == "name":
            return self.name(token)
        if token.kind == "op" and token.text == "-":
            return Unary(token.column, "-", self.expression(_NEG_POWER - 1))
        if token.kind == "op" and token.text == "(":
            inner = self.expression(0)
            self.expect(")")
            return self.postfix(inner)
        if token.kind == "op" and token.text == "[":
            return self.postfix(Vector(token.column, self.items("]")))
        raise ExpressionError(f"expected a value, got {_got(token)}", token.column)

    def name(self, token: _Token) -> Node:
        text = token.text
        if text == "not":
            return Unary(token.column, "not", self.expression(_NOT_POWER))
        if text in _CONSTANTS:
            return self.postfix(Literal(token.column, _CONSTANTS[text]))
        if text in _KEYWORDS:
            raise ExpressionError(f"expected a value, got the keyword {text!r}", token.column)
        if text.startswith("_"):
            message = f"expected a function name, got {text!r} (names may not start with '_')"
            raise ExpressionError(message, token.column)
        if self.peek().text != "(":
            raise ExpressionError(
                f"expected a call such as {text}(...), a ?variable or a quoted string, got the bare name {text!r}",
                token.column,
            )
        self.take()
        self.depth += 1
        args = self.items(")")
        self.depth -= 1
        return self.postfix(Call(token.column, text, args))

    def items(self, closer: str) -> tuple[Node, ...]:
        items: list[Node] = []
        if self.peek().text == closer:
            self.take()
            return ()
        while True:
            items.append(self.expression(0))
            token = self.take()
            if token.text == closer:
                return tuple(items)
            if token.text != ",":
                raise ExpressionError(f"expected ',' or {closer!r}, got {_got(token)}", token.column)

    def postfix(self, node: Node) -> Node:
        while self.peek().text == "[":
            token = self.take()
            index = self.expression(0)
            self.expect("]")
            if isinstance(index, Literal) and (not isinstance(index.value, int) or isinstance(index.value, bool)):
                raise ExpressionError(f"expected an integer index, got {index.value!r}", index.column)
            node = Index(token.column, node, index)
        return node


def _number(token: _Token) -> int | float:
    text = token.text
    if any(c in text for c in ".eE"):
        return float(text)
    digits = len(text.lstrip("0"))
    if digits > 4300:  # more digits than int() reads
        raise ExpressionError(f"expected a number of at most 4300 digits, got {len(text)} digits", token.column)
    value = int(text) if digits <= 19 else MAX_INTEGER + 1
    if value > MAX_INTEGER:
        message = f"expected an integer of at most {MAX_INTEGER} (2**63 - 1), got one of {digits:,} digits"
        raise ExpressionError(message, token.column)
    return value


def parse(text: str) -> Node:
    """Parse ``text`` into a tree.

    Raises
    ------
    ExpressionError
        With the 1-based column of the first token that does not fit.

    Example
    -------
    >>> render(parse("1 + 2 * ?x > 3 and not f(?y)"))
    '((1 + (2 * ?x)) > 3) and (not f(?y))'
    """
    if not isinstance(text, str):
        raise ExpressionError(f"expected an expression as a string, got {text!r}", 1)
    if len(text) > MAX_EXPRESSION_CHARS:
        message = f"expected an expression of at most {MAX_EXPRESSION_CHARS:,} characters, got {len(text):,}"
        raise ExpressionError(message, 1)
    node = _Parser(text).parse()
    _check_size(node)
    return node


def _check_size(node: Node) -> None:
    """Refuse a tree of more than MAX_NODES nodes or MAX_DEPTH levels (flat chains count)."""
    count = 0
    stack = [(node, 1)]
    while stack:
        current, depth = stack.pop()
        count += 1
        if depth > MAX_DEPTH:
            message = f"expected an expression at most {MAX_DEPTH} levels deep (a chain of n operands is n levels), "
            raise ExpressionError(message + "got more", current.column)
        if count > MAX_NODES:
            raise ExpressionError(f"expected an expression of at most {MAX_NODES:,} parts, got more", current.column)
        stack.extend((child, depth + 1) for child in _children(current))


def _children(node: Node) -> tuple[Node, ...]:
    if isinstance(node, Unary):
        return (node.operand,)
    if isinstance(node, Binary):
        return (node.left, node.right)
    if isinstance(node, (Call, Vector)):
        return node.args if isinstance(node, Call) else node.items
    if isinstance(node, Index):
        return (node.target, node.index)
    return ()


def walk(node: Node) -> list[Node]:
    """Every node of the tree, ``node`` first."""
    found = []
    stack = [node]
    while stack:
        current = stack.pop()
        found.append(current)
        stack.extend(reversed(_children(current)))
    return found


def variables(node: Node) -> set[str]:
    """The names of the variables ``node`` reads (without the ``?``)."""
    found: set[str] = set()
    stack = [node]
    while stack:
        current = stack.pop()
        if isinstance(current, Var):
            found.add(current.name)
        stack.extend(_children(current))
    return found


# -- checking and compiling -------------------------------------------------------

_OPERATORS: dict[str, Callable[[Any, Any], Any]] = {
    "<": operator.lt,
    "<=": operator.le,
    ">": operator.gt,
    ">=": operator.ge,
    "+": operator.add,
    "-": operator.sub,
    "*": operator.mul,
    "/": operator.truediv,
    "%": operator.mod,
}
_NUMERIC = frozenset(_OPERATORS)
_NUMBER_TYPES = (int, float)


def _is_number(value: Any) -> bool:
    return isinstance(value, _NUMBER_TYPES) and not isinstance(value, bool)


def check(node: Node, registry: FunctionRegistry, bound: Collection[str]) -> list[tuple[int, str]]:
    """Every problem of ``node``: unknown functions, arity, unbound variables, constant type errors.

    Returns ``(column, message)`` pairs sorted by column; empty when the tree is sound.
    """
    problems: list[tuple[int, str]] = []
    stack = [node]
    while stack:
        current = stack.pop()
        if isinstance(current, Var) and current.name not in bound:
            problems.append((current.column, f"variable ?{current.name} is not bound by any pattern of the rule"))
        elif isinstance(current, Call):
            if current.name not in registry:
                known = ", ".join(registry) or "none"
                problems.append((current.column, f"unknown function {current.name!r} (known: {known})"))
            elif not registry[current.name].accepts(len(current.args)):
                wanted = registry[current.name].arity_text()
                problems.append(
                    (current.column, f"function {current.name!r} expected {wanted} arguments, got {len(current.args)}")
                )
        elif isinstance(current, Binary) and current.op in _NUMERIC:
            for side in (current.left, current.right):
                if isinstance(side, (Literal, Vector)) and not (isinstance(side, Literal) and _is_number(side.value)):
                    got = render(side)
                    problems.append((side.column, f"operator {current.op!r} expected a number, got {got}"))
        elif isinstance(current, Unary) and current.op == "-":
            operand = current.operand
            number = isinstance(operand, Literal) and _is_number(operand.value)
            if isinstance(operand, (Literal, Vector)) and not number:
                problems.append((operand.column, f"operator '-' expected a number, got {render(operand)}"))
        stack.extend(_children(current))
    problems.sort()
    return problems


def _type_name(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, tuple):
        return "a vector"
    return type(value).__name__


def _arithmetic(op: str, left: Compiled, right: Compiled) -> Compiled:
    # Numbers only: '+' on strings or vectors would concatenate and '*' would repeat
    # (a memory bomb from one rule); vectors have registered functions instead.
    apply = _OPERATORS[op]
    number = _NUMBER_TYPES

    def compute(b: Bindings) -> Any:
        x = left(b)
        y = right(b)
        if (type(x) in number and type(y) in number) or (_is_number(x) and _is_number(y)):
            if type(x) is int and type(y) is int and (_too_large(x) or _too_large(y)):
                raise OverflowError(f"operator {op!r} expected integers within {_BOUND}, got {_digits(x, y)}")
            result = apply(x, y)
            if type(result) is int and not -MAX_INTEGER <= result <= MAX_INTEGER:
                raise OverflowError(f"operator {op!r} expected an integer result within {_BOUND}, got more")
            return result
        raise TypeError(
            f"operator {op!r} expected numbers, got {_short(x)} ({_type_name(x)}) and {_short(y)} ({_type_name(y)})"
        )

    return compute


_BOUND = f"+-{MAX_INTEGER} (2**63 - 1)"


def _short(value: Any) -> str:
    """A value's repr for a message, cut (a fact may hold a long string)."""
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _too_large(value: int) -> bool:
    return not -MAX_INTEGER <= value <= MAX_INTEGER


def _digits(*values: int) -> str:
    """The size of the integers, not their digits (a value can be a million digits long)."""
    return " and ".join(f"one of {value.bit_length()} bits" for value in values)


def _negation(operand: Compiled) -> Compiled:
    def compute(b: Bindings) -> Any:
        x = operand(b)
        if _is_number(x):
            if type(x) is int and _too_large(x):
                raise OverflowError(f"operator '-' expected an integer within {_BOUND}, got {_digits(x)}")
            return -x
        raise TypeError(f"operator '-' expected a number, got {_short(x)} ({_type_name(x)})")

    return compute


def _index(target: Compiled, index: Compiled) -> Compiled:
    def compute(b: Bindings) -> Any:
        vector = target(b)
        at = index(b)
        if not isinstance(vector, tuple):
            raise TypeError(f"indexing expected a vector, got {_short(vector)} ({_type_name(vector)})")
        if not isinstance(at, int) or isinstance(at, bool):
            raise TypeError(f"an index expected an integer, got {_short(at)}")
        return vector[at]

    return compute


def _call(node: Call, registry: FunctionRegistry, slots: Slots | None = None) -> Compiled:
    call = registry[node.name].call
    args = node.args
    # Calls on plain variables are the common case (``parallel(?a, ?b)``): read the
    # bindings directly rather than through one closure per argument.
    if args and all(isinstance(arg, Var) for arg in args):
        names = [arg.name for arg in args]  # type: ignore[attr-defined]
        if slots is not None and len(names) <= 2:
            return _slot_call(call, [slots[name] for name in names])
        if slots is None:
            if len(names) == 1:
                (n0,) = names
                return lambda b: call(b[n0])
            if len(names) == 2:
                n0, n1 = names
                return lambda b: call(b[n0], b[n1])
            if len(names) == 3:
                n0, n1, n2 = names
                return lambda b: call(b[n0], b[n1], b[n2])
            return lambda b: call(*[b[name] for name in names])
    compiled = [compile_node(arg, registry, slots) for arg in args]
    if not compiled:
        return lambda b: call()
    if len(compiled) == 1:
        (a0,) = compiled
        return lambda b: call(a0(b))
    if len(compiled) == 2:
        a0, a1 = compiled
        return lambda b: call(a0(b), a1(b))
    if len(compiled) == 3:
        a0, a1, a2 = compiled
        return lambda b: call(a0(b), a1(b), a2(b))
    return lambda b: call(*[arg(b) for arg in compiled])


def _slot_call(call: Callable[..., Any], places: list[tuple[int, str]]) -> Compiled:
    """A call on one or two variables read from their facts' fields (see :func:`compile_node`'s ``slots``)."""
    if len(places) == 1:
        ((i, f),) = places
        return lambda e: call(e[i][f])
    (i, f), (j, g) = places
    return lambda e: call(e[i][f], e[j][g])


def _equality(equal: bool, left: Var | Literal, right: Var | Literal, slots: Slots | None = None) -> Compiled:
    """``==``/``!=`` of variables and literals, the commonest tests: one closure reading the bindings."""
    if isinstance(left, Var) and isinstance(right, Var):
        if slots is not None:
            (i, f), (j, g) = slots[left.name], slots[right.name]
            return (lambda e: e[i][f] == e[j][g]) if equal else (lambda e: e[i][f] != e[j][g])
        a, b = left.name, right.name
        return (lambda v: v[a] == v[b]) if equal else (lambda v: v[a] != v[b])
    if isinstance(right, Var):
        left, right = right, left
    if isinstance(left, Var):
        value = getattr(right, "value", None)
        if slots is not None:
            i, f = slots[left.name]
            return (lambda e: e[i][f] == value) if equal else (lambda e: e[i][f] != value)
        name = left.name
        return (lambda v: v[name] == value) if equal else (lambda v: v[name] != value)
    result = (left.value == getattr(right, "value", None)) == equal
    return lambda v: result


def compile_node(node: Node, registry: FunctionRegistry, slots: Slots | None = None) -> Compiled:
    """A closure computing ``node`` from a bindings dict (variable name -> value); ``node`` must be checked.

    With ``slots`` (variable name -> (i, field)) the closure reads a variable from a
    sequence of field dicts instead, ``e[i][field]``: a join tests its candidates on
    the facts' fields without building bindings. The closure raises ``TypeError``
    (operators on the wrong types) or whatever a registered function raises; the
    engine turns that into an :class:`~rules.errors.EvaluationError` naming the rule
    and the place.
    """
    if isinstance(node, Literal):
        value = node.value
        return lambda b: value
    if isinstance(node, Var):
        if slots is not None:
            i, f = slots[node.name]
            return lambda e: e[i][f]
        name = node.name
        return lambda b: b[name]
    if isinstance(node, Unary):
        inner = node.operand
        if node.op == "not" and isinstance(inner, Call) and len(inner.args) == 2:
            first, second = inner.args
            if isinstance(first, Var) and isinstance(second, Var):
                # 'not f(?a, ?b)' is the commonest test of a pairwise rule set: one closure, not two
                call = registry[inner.name].call
                if slots is not None:
                    (i, f), (j, g) = slots[first.name], slots[second.name]
                    return lambda e: not call(e[i][f], e[j][g])
                n0, n1 = first.name, second.name
                return lambda b: not call(b[n0], b[n1])
        operand = compile_node(inner, registry, slots)
        if node.op == "not":
            return lambda b: not operand(b)
        return _negation(operand)
    if isinstance(node, Binary):
        if node.op in ("==", "!=") and isinstance(node.left, (Var, Literal)) and isinstance(node.right, (Var, Literal)):
            return _equality(node.op == "==", node.left, node.right, slots)
        left = compile_node(node.left, registry, slots)
        right = compile_node(node.right, registry, slots)
        if node.op == "and":
            return lambda b: left(b) and right(b)
        if node.op == "or":
            return lambda b: left(b) or right(b)
        if node.op == "==":
            return lambda b: left(b) == right(b)
        if node.op == "!=":
            return lambda b: left(b) != right(b)
        return _arithmetic(node.op, left, right)
    if isinstance(node, Call):
        return _call(node, registry, slots)
    if isinstance(node, Vector):
        items = [compile_node(item, registry, slots) for item in node.items]
        return lambda b: tuple([item(b) for item in items])
    if isinstance(node, Index):
        return _index(compile_node(node.target, registry, slots), compile_node(node.index, registry, slots))
    raise TypeError(f"expected an expression node, got {node!r}")


def _literal_text(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float) and value in (float("inf"), float("-inf")):
        return "1e999" if value > 0 else "-1e999"
    return repr(value)


def render(node: Node) -> str:
    """The tree as text that parses back to an equal tree (operators inside operators in parentheses)."""
    if isinstance(node, Literal):
        return _literal_text(node.value)
    if isinstance(node, Var):
        return f"?{node.name}"
    if isinstance(node, Unary):
        inner = render(node.operand)
        if isinstance(node.operand, Binary) or (node.op == "-" and isinstance(node.operand, Unary)):
            inner = f"({inner})"
        return f"not {inner}" if node.op == "not" else f"-{inner}"
    if isinstance(node, Binary):
        def side(child: Node) -> str:
            text = render(child)
            return f"({text})" if isinstance(child, (Binary, Unary)) else text

        return f"{side(node.left)} {node.op} {side(node.right)}"
    if isinstance(node, Call):
        return f"{node.name}({', '.join(render(arg) for arg in node.args)})"
    if isinstance(node, Vector):
        return f"[{', '.join(render(item) for item in node.items)}]"
    if isinstance(node, Index):
        target = render(node.target)
        if isinstance(node.target, (Binary, Unary)):
            target = f"({target})"
        return f"{target}[{render(node.index)}]"
    raise TypeError(f"expected an expression node, got {node!r}")
