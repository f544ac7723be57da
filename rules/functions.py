"""The registry of functions that rule expressions may call.

- :class:`Function` -- a callable with its name, arity and one-line description.
- :class:`FunctionRegistry` -- name -> :class:`Function`; the only way an expression
  reaches Python code (there is no attribute access and no ``eval``).
- :func:`generic_functions` -- the domain-free functions ``rules`` ships; callers (``kr``)
  add their own with :meth:`FunctionRegistry.register` or :meth:`FunctionRegistry.merged`.
"""

from __future__ import annotations

import inspect
import math
import re
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from typing import Any

from rules.errors import UnknownFunctionError

__all__ = ["Function", "FunctionRegistry", "generic_functions"]

_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
_RESERVED = frozenset({"and", "or", "not", "true", "false", "null"})


@dataclass(frozen=True)
class Function:
    """A registered function: ``min_args``..``max_args`` positional arguments (``max_args`` None: any)."""

    name: str
    call: Callable[..., Any]
    min_args: int
    max_args: int | None
    description: str

    def accepts(self, count: int) -> bool:
        """Can this function be called with ``count`` arguments?"""
        return count >= self.min_args and (self.max_args is None or count <= self.max_args)

    def arity_text(self) -> str:
        if self.max_args is None:
            return f"at least {self.min_args}"
        if self.max_args == self.min_args:
            return str(self.min_args)
        return f"{self.min_args} to {self.max_args}"


def _arity(call: Callable[..., Any]) -> tuple[int, int | None]:
    code = getattr(call, "__code__", None)
    if code is not None and not getattr(call, "__self__", None) and not code.co_kwonlyargcount:
        # a plain function: read its code object (inspect.signature costs ~20x more)
        count = code.co_argcount
        low = count - len(getattr(call, "__defaults__", None) or ())
        return low, None if code.co_flags & inspect.CO_VARARGS else count
    try:
        signature = inspect.signature(call)
    except (TypeError, ValueError):
        return 0, None
    low = 0
    high: int | None = 0
    for parameter in signature.parameters.values():
        if parameter.kind is parameter.VAR_POSITIONAL:
            high = None
        elif parameter.kind in (parameter.POSITIONAL_ONLY, parameter.POSITIONAL_OR_KEYWORD):
            if high is not None:
                high += 1
            if parameter.default is parameter.empty:
                low += 1
    return low, high


class FunctionRegistry(Mapping[str, Function]):
    """Functions by name; expressions are compiled against one registry."""

    def __init__(self, functions: Mapping[str, Function] | None = None) -> None:
        self._functions: dict[str, Function] = dict(functions or {})

    def register(
        self, name: str, call: Callable[..., Any], description: str = "", *, arity: tuple[int, int | None] | None = None
    ) -> Function:
        """Add ``call`` under ``name`` (replacing any earlier one); arity from its signature unless given."""
        if not isinstance(name, str) or not _NAME.match(name) or name in _RESERVED:
            raise ValueError(
                f"expected a function name of ASCII letters, digits and '_' starting with a letter "
                f"(not a keyword), got {name!r}"
            )
        if not callable(call):
            raise TypeError(f"expected a callable for function {name!r}, got {call!r}")
        low, high = arity if arity is not None else _arity(call)
        doc = description or (getattr(call, "__doc__", None) or "").strip().split("\n")[0]
        function = Function(name, call, low, high, doc)
        self._functions[name] = function
        return function

    def merged(self, other: FunctionRegistry) -> FunctionRegistry:
        """A new registry with this one's functions, then ``other``'s (which win on a clash)."""
        return FunctionRegistry({**self._functions, **other._functions})

    def __getitem__(self, name: str) -> Function:
        try:
            return self._functions[name]
        except KeyError:
            raise UnknownFunctionError(f"unknown function {name!r}") from None

    def __contains__(self, name: object) -> bool:
        return name in self._functions

    def __iter__(self) -> Iterator[str]:
        return iter(sorted(self._functions))

    def __len__(self) -> int:
        return len(self._functions)


def _is_null(value: Any) -> bool:
    """Is the value null (YAML ``null``, a missing field)?"""
    return value is None


def _count(value: Any) -> int:
    """The number of items in a vector or string."""
    return len(value)


def generic_functions() -> FunctionRegistry:
    """The domain-free functions: abs, min, max, sqrt, len, is_null."""
    registry = FunctionRegistry()
    registry.register("abs", abs, "absolute value", arity=(1, 1))
    registry.register("min", min, "the smallest argument", arity=(1, None))
    registry.register("max", max, "the largest argument", arity=(1, None))
    registry.register("sqrt", math.sqrt, "square root", arity=(1, 1))
    registry.register("len", _count, "the number of items in a vector or string")
    registry.register("is_null", _is_null, "is the value null (YAML null, a missing field)?")
    return registry
