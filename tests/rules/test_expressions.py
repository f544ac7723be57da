"""Tests of rules.expressions: parsing, precedence, safety, checking, evaluation, rendering."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rules.errors import ExpressionError
from rules.expressions import (
    MAX_NESTING,
    Literal,
    Var,
    Vector,
    check,
    compile_node,
    parse,
    render,
    variables,
)
from rules.functions import FunctionRegistry, generic_functions
from rules.limits import MAX_DEPTH, MAX_INTEGER, MAX_NODES, MAX_STRING_CHARS


def registry() -> FunctionRegistry:
    functions = generic_functions()
    functions.register("twice", lambda x: 2 * x, "two times x")
    functions.register("pair", lambda x, y: (x, y), "x and y as a vector")
    return functions


def evaluate(text: str, **bindings):
    functions = registry()
    node = parse(text)
    assert check(node, functions, set(bindings)) == []
    return compile_node(node, functions)(bindings)


class TestLiterals:
    """Atoms parse to their values."""

    @pytest.mark.parametrize(
        ("text", "value"),
        [
            ("1", 1),
            ("2.5", 2.5),
            (".5", 0.5),
            ("1e-3", 0.001),
            ("3E2", 300.0),
            ("'a b'", "a b"),
            ('"it\'s"', "it's"),
            ("true", True),
            ("false", False),
            ("null", None),
        ],
        ids=["int", "float", "leading-dot", "exponent", "upper-exponent", "single", "double", "true", "false", "null"],
    )
    def test_literal(self, text, value):
        """A literal parses to a Literal holding its value."""
        node = parse(text)
        assert isinstance(node, Literal)
        assert node.value == value and type(node.value) is type(value)

    def test_variable_and_vector(self):
        """?name is a variable; [..] is a vector of items."""
        assert parse("?body_1") == Var(1, "body_1")
        node = parse("[1, ?x, 'a']")
        assert isinstance(node, Vector) and node.items == (Literal(0, 1), Var(0, "x"), Literal(0, "a"))
        assert parse("[]") == Vector(1, ())


class TestPrecedence:
    """Operators bind as documented, loosest first: or, and, not, comparisons, + -, * / %, unary -."""

    @pytest.mark.parametrize(
        ("text", "rendered"),
        [
            ("1 + 2 * 3", "1 + (2 * 3)"),
            ("1 * 2 + 3", "(1 * 2) + 3"),
            ("1 - 2 - 3", "(1 - 2) - 3"),
            ("8 / 4 / 2", "(8 / 4) / 2"),
            ("?a or ?b and ?c", "?a or (?b and ?c)"),
            ("?a and ?b or ?c", "(?a and ?b) or ?c"),
            ("not ?a and ?b", "(not ?a) and ?b"),
            ("not ?a == ?b", "not (?a == ?b)"),
            ("?a + 1 < ?b * 2", "(?a + 1) < (?b * 2)"),
            ("-?a * ?b", "(-?a) * ?b"),
            ("-?v[0]", "-?v[0]"),
            ("(1 + 2) * 3", "(1 + 2) * 3"),
            ("?a == 1 or ?a == 2", "(?a == 1) or (?a == 2)"),
            ("twice(1 + 2)[0]", "twice(1 + 2)[0]"),
        ],
    )
    def test_grouping(self, text, rendered):
        """render() shows the grouping the parser chose."""
        assert render(parse(text)) == rendered

    @pytest.mark.parametrize(
        ("text", "value"),
        [
            ("1 + 2 * 3", 7),
            ("10 - 4 - 3", 3),
            ("7 % 4 * 2", 6),
            ("-2 * 3", -6),
            ("- -2", 2),
            ("not 1 == 2", True),
            ("1 < 2 and 2 < 3", True),
            ("false or 0 == 0", True),
            ("[1, 2, 3][1]", 2),
            ("[1, 2, 3][-1]", 3),
        ],
    )
    def test_values(self, text, value):
        """Evaluation follows the precedence."""
        assert evaluate(text) == value

    def test_round_trip(self):
        """render() gives text that parses back to an equal tree."""
        for text in ("not (?a and ?b) or twice(?c) >= 2", "(not ?a) == ?b", "-(?a * ?b) % 3", "pair(1, 2)[0]"):
            assert parse(render(parse(text))) == parse(text)


class TestErrors:
    """Bad text raises ExpressionError with the 1-based column of the fault."""

    @pytest.mark.parametrize(
        ("text", "column", "message"),
        [
            ("1 +", 4, "expected a value, got the end"),
            ("(1 + 2", 7, "expected ')', got the end"),
            ("1 2", 3, "expected an operator or the end, got '2'"),
            ("f(1 2)", 5, "expected ',' or ')', got '2'"),
            ("body", 1, "got the bare name 'body'"),
            ("1 < 2 < 3", 7, "expected one comparison, got a chain (< then <)"),
            ("?a $ 1", 4, "expected an operator, name, number or string, got '$'"),
            ("'a\\'b'", 1, "expected a string without backslash escapes"),
            ("?", 1, "got '?'"),
            ("and 1", 1, "expected a value, got the keyword 'and'"),
            ("", 1, "expected a value, got the end"),
            ("[1, 2", 6, "expected ',' or ']', got the end"),
            ("?v['x']", 4, "expected an integer index, got 'x'"),
            ("?v[true]", 4, "expected an integer index, got True"),
            ("1" * 5000, 1, "expected a number of at most 4300 digits"),
        ],
    )
    def test_error(self, text, column, message):
        """Each error names what was expected and what came, at its column."""
        with pytest.raises(ExpressionError) as info:
            parse(text)
        assert message in info.value.message
        assert info.value.column == column

    def test_not_a_string(self):
        """Only text is parsed."""
        with pytest.raises(ExpressionError, match="expected an expression as a string, got 3"):
            parse(3)  # type: ignore[arg-type]

    def test_nesting_limit(self):
        """Deep nesting is refused, not a RecursionError."""
        parse("(" * (MAX_NESTING - 1) + "1" + ")" * (MAX_NESTING - 1))
        for text in ("(" * 10_000 + "1" + ")" * 10_000, "not " * 10_000 + "1", "- " * 10_000 + "1", "f(" * 5000 + ")" * 5000):
            with pytest.raises(ExpressionError, match="levels of nesting"):
                parse(text)


class TestSafety:
    """Nothing in an expression reaches Python but registered functions: refused at parse time."""

    @pytest.mark.parametrize(
        ("text", "message"),
        [
            ("__import__('os')", "names may not start with '_'"),
            ("_private(1)", "names may not start with '_'"),
            ("?x.__class__", "there is no attribute access"),
            ("abs.__call__(1)", "there is no attribute access"),
            ("'a'.join('b')", "there is no attribute access"),
            ("?x['__class__']", "expected an integer index, got '__class__'"),
            ("?x[\"__dict__\"]", "expected an integer index"),
            ("lambda x", "got the bare name 'lambda'"),
            ("open", "got the bare name 'open'"),
            ("exec('1')[0]", None),
            ("[x for x in ?y]", "got the bare name 'x'"),
            ("?a if ?b else ?c", "expected an operator or the end, got 'if'"),
            ("2 ** 1000", "expected a value, got '*'"),
            ("{'a': 1}", "got '{'"),
            ("?a; ?b", "got ';'"),
        ],
    )
    def test_refused(self, text, message):
        """Python syntax beyond the language does not parse; unregistered calls fail the check."""
        if message is None:
            node = parse(text)  # a call parses; the check refuses it against any registry
            assert check(node, registry(), set())[0][1].startswith("unknown function 'exec'")
            return
        with pytest.raises(ExpressionError, match=message.replace("(", r"\(").replace("[", r"\[")):
            parse(text)

    @settings(max_examples=300)
    @given(st.text(max_size=40))
    def test_arbitrary_text(self, text):
        """parse() of any text either succeeds or raises ExpressionError, never anything else."""
        try:
            parse(text)
        except ExpressionError as err:
            assert 1 <= err.column <= len(text) + 1

    @settings(max_examples=300)
    @given(st.lists(st.sampled_from(["?a", "1", "2.5", "'s'", "(", ")", "[", "]", ",", "+", "-", "*", "/", "%",
                                     "==", "<", "and", "or", "not", "abs(", "true", "null", "_x(", "."]), max_size=25))
    def test_arbitrary_tokens(self, tokens):
        """Token soup parses or raises ExpressionError; what parses renders and parses back equal."""
        text = " ".join(tokens)
        try:
            node = parse(text)
        except ExpressionError:
            return
        assert parse(render(node)) == node


class TestCheck:
    """check() finds every problem of a tree, with columns."""

    def test_all_problems(self):
        """Unknown function, arity, unbound variable and literal type errors, sorted by column."""
        problems = check(parse("nope(?x) + abs(1, 2) + 'a' * 2 + -'b'"), registry(), {"y"})
        assert problems == [
            (1, "unknown function 'nope' (known: abs, is_null, len, max, min, pair, sqrt, twice)"),
            (6, "variable ?x is not bound by any pattern of the rule"),
            (12, "function 'abs' expected 1 arguments, got 2"),
            (24, "operator '*' expected a number, got 'a'"),
            (35, "operator '-' expected a number, got 'b'"),
        ]

    def test_vector_in_arithmetic(self):
        """A vector literal in arithmetic is a type error."""
        assert check(parse("[1, 2] + 1"), registry(), set()) == [(1, "operator '+' expected a number, got [1, 2]")]

    def test_sound_tree(self):
        """A sound tree has no problems."""
        assert check(parse("max(?a, 2, ?b) > 1 and not is_null(?c)"), registry(), {"a", "b", "c"}) == []

    def test_variables(self):
        """variables() lists the names read."""
        assert variables(parse("f(?a, [?b, ?a])[?c] + 1")) == {"a", "b", "c"}


class TestEvaluation:
    """Compiled closures compute values; wrong types raise TypeError with a clear message."""

    def test_calls_and_bindings(self):
        """Calls on variables, literals and nested expressions."""
        assert evaluate("twice(?a)", a=4) == 8
        assert evaluate("pair(?a, ?b)", a=1, b=2) == (1, 2)
        assert evaluate("pair(?a + 1, 2)[0]", a=1) == 2
        assert evaluate("max(?a, ?b, 3)", a=1, b=7) == 7
        assert evaluate("[?a, ?a * 2]", a=3) == (3, 6)
        assert evaluate("is_null(?a)", a=None) is True
        assert evaluate("len(?v) == 3", v=(1, 2, 3)) is True

    def test_short_circuit(self):
        """'and' and 'or' do not evaluate their right side needlessly."""
        assert evaluate("false and 1 / ?z > 0", z=0) is False
        assert evaluate("true or 1 / ?z > 0", z=0) is True

    def test_equality_any_type(self):
        """== and != compare any values."""
        assert evaluate("?a == 'TPR'", a="TPR") is True
        assert evaluate("?a != [1, 2]", a=(1, 2)) is False

    @pytest.mark.parametrize(
        ("text", "bindings", "message"),
        [
            ("?a + 1", {"a": "x"}, "operator '+' expected numbers, got 'x' (a string) and 1 (int)"),
            ("?a * 3", {"a": "ab"}, "operator '*' expected numbers, got 'ab' (a string)"),
            ("?a + ?b", {"a": (1,), "b": (2,)}, "got (1,) (a vector) and (2,) (a vector)"),
            ("?a < 1", {"a": None}, "operator '<' expected numbers, got None (null)"),
            ("-?a", {"a": True}, "operator '-' expected a number, got True (a boolean)"),
            ("?a[0]", {"a": 5}, "indexing expected a vector, got 5"),
            ("[1][?i]", {"i": "0"}, "an index expected an integer, got '0'"),
        ],
    )
    def test_type_errors(self, text, bindings, message):
        """Operators take numbers only; indexing takes a vector and an integer."""
        with pytest.raises(TypeError) as info:
            evaluate(text, **bindings)
        assert message in str(info.value)

    def test_division_by_zero(self):
        """Arithmetic faults surface as Python errors (the engine names the rule)."""
        with pytest.raises(ZeroDivisionError):
            evaluate("1 / ?z", z=0)


class TestLimits:
    """Expressions are bounded (rules.limits): refused with the bound named, or handled up to it."""

    @pytest.mark.parametrize(("op", "value"), [("+", MAX_DEPTH), ("*", 1), ("and", True), ("or", False), ("-", 2 - MAX_DEPTH)])
    def test_a_flat_chain_up_to_the_depth_bound_parses_compiles_renders(self, op, value):
        """A chain of MAX_DEPTH operands is read, checked, compiled, evaluated and rendered without recursion errors."""
        operand = "true" if op in ("and", "or") and value else "false" if op == "or" else "1"
        text = f" {op} ".join([operand] * MAX_DEPTH)
        node = parse(text)
        assert evaluate(text) == value
        assert parse(render(node)) == node

    @pytest.mark.parametrize("op", ["+", "*", "and", "%"])
    def test_a_flat_chain_beyond_the_depth_bound_is_refused(self, op):
        """One operand more, or a thousand: refused at parse time, naming the bound."""
        for count in (MAX_DEPTH + 1, 1_200):
            with pytest.raises(ExpressionError, match=f"at most {MAX_DEPTH} levels deep"):
                parse(f" {op} ".join(["1"] * count))

    def test_index_chains(self):
        """``?v[0][0]...``: MAX_DEPTH - 1 indexes are fine, a thousand are refused."""
        vector: object = 7
        for _ in range(MAX_DEPTH - 1):
            vector = (vector,)
        assert evaluate("?v" + "[0]" * (MAX_DEPTH - 1), v=vector) == 7
        with pytest.raises(ExpressionError, match="levels deep"):
            parse("?v" + "[0]" * 1_000)

    def test_parts(self):
        """At most MAX_NODES parts: a call of a thousand arguments is refused."""
        parse("max(" + ", ".join(["1"] * (MAX_NODES - 1)) + ")")
        with pytest.raises(ExpressionError, match=f"at most {MAX_NODES:,} parts"):
            parse("max(" + ", ".join(["1"] * MAX_NODES) + ")")

    def test_text_and_strings(self):
        """The text is bounded before it is read (a 10 MB literal costs nothing), and so is a string literal."""
        with pytest.raises(ExpressionError, match="at most 100,000 characters, got 10,000,009") as info:
            parse("'" + "a" * 10_000_000 + "' == 'a'")
        assert info.value.column == 1
        assert evaluate("len('" + "a" * MAX_STRING_CHARS + "')") == MAX_STRING_CHARS
        with pytest.raises(ExpressionError, match="a string of at most 1,000 characters, got 1,001") as info:
            parse("?x == '" + "b" * (MAX_STRING_CHARS + 1) + "'")
        assert info.value.column == 7

    def test_integer_literals(self):
        """Integers are written within 2**63 - 1; leading zeros do not count."""
        assert evaluate(str(MAX_INTEGER)) == MAX_INTEGER and evaluate("0" * 40 + "12") == 12
        for text in (str(MAX_INTEGER + 1), "9" * 20, "9" * 4300):
            with pytest.raises(ExpressionError, match="expected an integer of at most 9223372036854775807") as info:
                parse(f"1 + {text}")
            assert info.value.column == 5
        assert evaluate("1e999 > 0")  # floats are bounded by themselves

    @pytest.mark.parametrize(
        ("text", "x", "message"),
        [
            ("?x * ?x", 2**40, "'\\*' expected an integer result within"),
            ("?x + 1", MAX_INTEGER, "'\\+' expected an integer result within"),
            ("?x - 2", -MAX_INTEGER, "'-' expected an integer result within"),
            ("?x * 1", 10**5000, "'\\*' expected integers within .* got one of 16610 bits and one of 1 bits"),
            ("-?x", 2**64, "'-' expected an integer within"),
        ],
        ids=["square", "sum", "difference", "from-a-huge-one", "negation"],
    )
    def test_arithmetic_results_are_bounded(self, text, x, message):
        """An integer computed beyond the bound, or from one beyond it, is an error, never a long computation."""
        with pytest.raises(OverflowError, match=message):
            evaluate(text, x=x)
        assert evaluate("?x * ?x", x=1e300) == float("inf")

    @pytest.mark.parametrize(
        "shape",
        ["1 + {}", "{} + 1", "twice({})", "-({})", "not ({})", "[{}][0]", "({} * 2)[0]", "pair({}, 1)"],
        ids=["left-chain", "right-nested", "calls", "negations", "nots", "vectors", "indexes", "pairs"],
    )
    def test_what_parses_within_the_bounds_renders_back(self, shape):
        """Any shape nested as deep as it may be: its rendering (each operator in parentheses) reads back."""
        text = "1"
        for _ in range(MAX_DEPTH):
            try:
                node = parse(shape.format(text))
            except ExpressionError as err:
                assert "levels" in err.message
                break
            text = shape.format(text)
            assert parse(render(node)) == node
