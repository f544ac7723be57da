"""Tests of rules.functions: the registry and the generic functions."""

from __future__ import annotations

import math

import pytest

from rules.errors import RuleError, UnknownFunctionError
from rules.functions import FunctionRegistry, generic_functions


class TestRegistry:
    """Functions are registered by name with an arity and a one-line description."""

    def test_arity_from_signature(self):
        """Arity comes from the signature: defaults lower the minimum, *args lifts the maximum."""
        registry = FunctionRegistry()

        def two(a, b):
            """adds two numbers

            more text"""
            return a + b

        def some(a, b=1):
            return a

        def many(a, *rest):
            return a

        registry.register("two", two)
        registry.register("some", some)
        registry.register("many", many)
        assert (registry["two"].min_args, registry["two"].max_args) == (2, 2)
        assert registry["two"].description == "adds two numbers"
        assert (registry["some"].min_args, registry["some"].max_args) == (1, 2)
        assert (registry["many"].min_args, registry["many"].max_args) == (1, None)
        assert registry["some"].arity_text() == "1 to 2"
        assert registry["many"].arity_text() == "at least 1"
        assert registry["two"].accepts(2) and not registry["two"].accepts(3)

    def test_arity_of_builtin_and_bound_method(self):
        """Callables without a code object get their arity from inspect, or an explicit one."""
        registry = FunctionRegistry()
        registry.register("upper", "x".ljust)  # a bound builtin method: (width, fillchar=' ')
        registry.register("hyp", math.hypot, arity=(2, 2))
        assert registry["upper"].min_args == 1
        assert (registry["hyp"].min_args, registry["hyp"].max_args) == (2, 2)

    @pytest.mark.parametrize("name", ["__import__", "_x", "a.b", "1f", "not", "true", "", "é"])
    def test_bad_names(self, name):
        """A name must be an ASCII identifier starting with a letter, not a keyword."""
        with pytest.raises(ValueError, match="expected a function name"):
            FunctionRegistry().register(name, abs)

    def test_not_callable(self):
        """Only callables register."""
        with pytest.raises(TypeError, match="expected a callable for function 'f', got 3"):
            FunctionRegistry().register("f", 3)  # type: ignore[arg-type]

    def test_unknown_name(self):
        """A missing name raises UnknownFunctionError, which is also a KeyError."""
        registry = FunctionRegistry()
        with pytest.raises(UnknownFunctionError, match="unknown function 'nope'") as info:
            registry["nope"]
        assert isinstance(info.value, KeyError) and isinstance(info.value, RuleError)
        assert "nope" not in registry

    def test_merged(self):
        """merged() leaves both registries alone; the other one wins on a clash."""
        first = FunctionRegistry()
        first.register("f", lambda: 1)
        second = FunctionRegistry()
        second.register("f", lambda: 2)
        second.register("g", lambda: 3)
        both = first.merged(second)
        assert both["f"].call() == 2 and list(both) == ["f", "g"] and len(first) == 1

    def test_iterates_sorted(self):
        """Names iterate in sorted order (error messages list them)."""
        registry = FunctionRegistry()
        for name in ("b", "a", "c"):
            registry.register(name, abs)
        assert list(registry) == ["a", "b", "c"] and len(registry) == 3


class TestGeneric:
    """The generic functions that rules ships."""

    def test_names(self):
        """Exactly the domain-free set, each described."""
        functions = generic_functions()
        assert list(functions) == ["abs", "is_null", "len", "max", "min", "sqrt"]
        assert all(function.description for function in functions.values())

    @pytest.mark.parametrize(
        ("name", "args", "value"),
        [
            ("abs", (-2,), 2),
            ("min", (3, 1, 2), 1),
            ("max", ((1, 5, 2),), 5),
            ("sqrt", (9.0,), 3.0),
            ("len", ((1, 2),), 2),
            ("is_null", (None,), True),
            ("is_null", (0,), False),
        ],
    )
    def test_values(self, name, args, value):
        """Each computes what its name says."""
        assert generic_functions()[name].call(*args) == value

    def test_fresh_registry(self):
        """Each call gives a new registry, so a caller's additions stay its own."""
        mine = generic_functions()
        mine.register("extra", abs)
        assert "extra" not in generic_functions()
