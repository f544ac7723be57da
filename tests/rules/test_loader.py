"""Tests of rules.loader: what a rule file becomes, and every problem it can report, with its place."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rules import model
from rules.errors import RuleSetError, SourceError, UnknownRuleSetError
from rules.functions import FunctionRegistry, generic_functions
from rules.limits import MAX_EXTENDS
from rules.loader import load_rule_set, load_rule_set_text
from rules.model import Assert, Modify, Pattern, Retract


def functions() -> FunctionRegistry:
    registry = generic_functions()
    registry.register("parallel", lambda u, v: u == v, "toy: equal vectors")
    return registry


def load(text: str, file: str = "r.yaml"):
    return load_rule_set_text(textwrap.dedent(text), file, functions())


def problems(text: str, file: str = "r.yaml") -> list[str]:
    with pytest.raises(RuleSetError) as info:
        load(text, file)
    assert str(info.value) == "\n".join(info.value.problems)
    return list(info.value.problems)


GOOD = """\
name: demo
description: a small set
facts:
  constraint: [body, code, cv]
  note: [body, text]
functions: [parallel]
rules:
  - name: merge
    description: two equal TPR make one
    salience: 5
    when:
      - constraint: {body: "?b", code: TPR, cv: "?n"}
        as: ?f1
      - constraint: {body: "?b", code: TPR, cv: "?m"}
        as: ?f2
      - test: parallel(?n, ?m)
      - not: {note: {body: "?b", text: merged}}
    then:
      - retract: "?f2"
      - assert: {note: {body: "?b", text: merged}}
      - modify: {"?f1": {cv: "= [0, 0, 1]"}}
"""


class TestWhatLoads:
    """A good file becomes a RuleSet of Rules with their parts."""

    def test_parts(self):
        """Name, description, facts, functions, and each rule's conditions and actions."""
        rule_set = load(GOOD)
        assert rule_set.name == "demo" and rule_set.description == "a small set"
        assert rule_set.fact_fields() == {"constraint": ("body", "code", "cv"), "note": ("body", "text")}
        assert rule_set.functions == ("parallel",)
        (rule,) = rule_set.rules
        assert (rule.name, rule.salience, rule.description) == ("merge", 5, "two equal TPR make one")
        kinds = [type(c).__name__ for c in rule.conditions]
        assert kinds == ["Pattern", "Pattern", "Test", "Pattern"]
        assert rule.conditions[3].negated and not rule.conditions[0].negated
        assert [p.binding for p in rule.patterns] == ["f1", "f2"]
        assert [type(a) for a in rule.actions] == [Retract, Assert, Modify]
        first = rule.conditions[0]
        assert isinstance(first, Pattern)
        assert [(name, term.kind, term.value) for name, term in first.fields] == [
            ("body", "var", "b"),
            ("code", "literal", "TPR"),
            ("cv", "var", "n"),
        ]
        assert str(rule.mark) == "r.yaml:8:5"

    def test_if_then_text(self):
        """str(rule) is its IF/THEN text."""
        (rule,) = load(GOOD).rules
        assert str(rule) == textwrap.dedent(
            """\
            rule merge (salience 5): two equal TPR make one
              IF  ?f1 <- constraint(body=?b, code=TPR, cv=?n)
              AND ?f2 <- constraint(body=?b, code=TPR, cv=?m)
              AND parallel(?n, ?m)
              AND no note(body=?b, text=merged)
              THEN retract ?f2
              AND  assert note(body=?b, text=merged)
              AND  modify ?f1 (cv=[0, 0, 1])"""
        )

    def test_to_data_round_trip(self):
        """to_data() gives data that loads back to an equal rule set."""
        import yaml

        rule_set = load(GOOD)
        again = load_rule_set_text(yaml.safe_dump(rule_set.to_data(), sort_keys=False), "again.yaml", functions())
        assert again == rule_set

    def test_defaults_and_no_facts(self):
        """Without facts: any type and field; salience defaults to 0."""
        rule_set = load(
            """\
            name: free
            description: no declarations
            rules:
              - name: r
                description: copy
                when: [{a: {x: "?x"}}]
                then: [{assert: {b: {y: "?x", z: [1, 2]}}}]
            """
        )
        (rule,) = rule_set.rules
        assert rule.salience == 0 and rule_set.facts == ()
        (action,) = rule.actions
        assert dict(action.fields)["z"].value == (1, 2)

    def test_typed_facts(self):
        """facts: may give field types; literals are checked against them."""
        rule_set = load(
            """\
            name: typed
            description: typed fields
            facts:
              c: {body: string, cv: vector, n: integer, ok: boolean, x: number, any: any}
            rules:
              - name: r
                description: literal types fit
                when: [{c: {body: B1, cv: [0, 0, 1], n: 2, ok: true, x: 1.5, any: [3]}}]
                then: [{assert: {c: {body: B2, cv: null}}}]
            """
        )
        assert rule_set.fact_types() == {"c": {"body": "string", "cv": "vector", "n": "integer", "ok": "boolean", "x": "number"}}
        assert rule_set.to_data()["facts"] == {
            "c": {"body": "string", "cv": "vector", "n": "integer", "ok": "boolean", "x": "number", "any": "any"}
        }


def rule_with(when: str, then: str, facts: str = "") -> str:
    """A one-rule file; when/then are YAML lines at the rule's indentation + 2."""
    head = "name: t\ndescription: test set\n" + facts + "rules:\n  - name: r\n    description: the rule\n"
    return head + "    when:\n" + textwrap.indent(when, "      ") + "    then:\n" + textwrap.indent(then, "      ")


class TestRuleProblems:
    """Problems inside a rule: each names the file, line, column and the rule."""

    @pytest.mark.parametrize(
        ("when", "then", "expected"),
        [
            (
                '- a: {x: "?x"}\n',
                '- assert: {b: {y: "= nope(?x)"}}\n',
                ["r.yaml:9:28: rule 'r': unknown function 'nope' (known: abs, is_null, len, max, min, parallel, sqrt)"],
            ),
            (
                '- a: {x: "?x"}\n',
                '- assert: {b: {y: "?z"}}\n',
                ["r.yaml:9:25: rule 'r': variable ?z is not bound by any pattern of the rule"],
            ),
            (
                '- a: {x: "?x"}\n',
                '- assert: {b: {y: "= ?x + ?w"}}\n',
                ["r.yaml:9:33: rule 'r': variable ?w is not bound by any pattern of the rule"],
            ),
            (
                '- a: {x: "?x"}\n- test: ?x > ?q\n',
                '- assert: {b: {y: 1}}\n',
                ["r.yaml:8:20: rule 'r': variable ?q is not bound by any pattern of the rule"],
            ),
            (
                '- a: {x: "?x"}\n- not: {c: {x: "?x", y: "?local"}}\n- test: ?local == 1\n',
                '- assert: {b: {y: 1}}\n',
                ["r.yaml:9:15: rule 'r': variable ?local is not bound by any pattern of the rule"],
            ),
            (
                '- a: {x: "?x"}\n',
                '- assert: {b: {y: "= abs(1, 2)"}}\n',
                ["r.yaml:9:28: rule 'r': function 'abs' expected 1 arguments, got 2"],
            ),
            (
                '- a: {x: "?x"}\n',
                "- assert: {b: {y: \"= ?x + 'a'\"}}\n",
                ["r.yaml:9:33: rule 'r': operator '+' expected a number, got 'a'"],
            ),
            (
                '- a: {x: "?x"}\n',
                '- assert: {b: {y: "= (?x +"}}\n',
                ["r.yaml:9:33: rule 'r': bad expression '(?x +': expected a value, got the end"],
            ),
            (
                '- a: {x: "?x"}\n  as: ?f\n',
                '- assert: {b: {y: "?f"}}\n',
                ["r.yaml:10:25: rule 'r': ?f names a fact (as:), not a value"],
            ),
            (
                '- a: {x: "?x"}\n  as: ?f\n- test: is_null(?f)\n',
                '- assert: {b: {y: 1}}\n',
                ["r.yaml:9:23: rule 'r': ?f names a fact (as:), not a value"],
            ),
            (
                '- a: {x: "?x"}\n',
                '- retract: "?x"\n',
                ["r.yaml:9:18: rule 'r': expected retract: to name facts matched with as: ?f, got '?x'"],
            ),
            (
                '- a: {x: "?x"}\n  as: ?f\n',
                "- retract: [?f]\n",
                ["r.yaml:10:19: rule 'r': write '?f' in quotes: inside [...] YAML reads ?x as a key"],
            ),
            (
                '- a: {x: "?x"}\n  as: ?f\n',
                '- modify: {"?g": {x: 1}}\n',
                ["r.yaml:10:18: rule 'r': expected modify: to name a fact matched with as: ?f, got '?g'"],
            ),
            (
                '- a: {x: "?x"}\n  as: ?f\n',
                '- retract: "?f"\n- modify: {"?f": {x: 1}}\n',
                ["r.yaml:11:9: rule 'r': ?f is already retracted by an earlier action of the rule"],
            ),
            (
                '- a: {x: "?x"}\n',
                "- frob: {b: {}}\n",
                ["r.yaml:9:9: rule 'r': unknown action 'frob' (expected assert, retract or modify)"],
            ),
            (
                '- a: {x: "?x"}\n',
                '- assert: {b: {y: ["?x", 1]}}\n',
                ["r.yaml:9:25: rule 'r': a list holds literals only, got ['?x', 1]; write '= [?a, ?b]' for a vector of values"],
            ),
            (
                "- a: {x: 1}\n  b: {x: 2}\n",
                "- assert: {c: {y: 1}}\n",
                ["r.yaml:7:9: rule 'r': expected one fact type in a pattern, got a, b"],
            ),
            (
                "- test: ?x\n  a: {x: 1}\n",
                "- assert: {c: {y: 1}}\n",
                ["r.yaml:7:9: rule 'r': expected test: alone in its entry, got keys test, a"],
            ),
            (
                '- not: {a: {x: 1}, as: "?f"}\n',
                "- assert: {c: {y: 1}}\n",
                ["r.yaml:7:14: rule 'r': expected not: to hold one pattern without as:, got {'a': {'x': 1}, 'as': '?f'}"],
            ),
            (
                "- a: {x: 1}\n  as: f\n",
                "- assert: {c: {y: 1}}\n",
                ["r.yaml:8:13: rule 'r': expected as: to be a ?variable, got 'f'"],
            ),
            (
                '- a: {x: "?x", y: "? x"}\n',
                "- assert: {c: {y: 1}}\n",
                ["r.yaml:7:25: rule 'r': expected a variable name after '?', got '? x'"],
            ),
            (
                "- test: {a: 1}\n",
                "- assert: {c: {y: 1}}\n",
                ["r.yaml:7:15: rule 'r': expected an expression (a string), got {'a': 1}"],
            ),
            (
                "- 3\n",
                "- assert: {c: {y: {z: 1}}}\n",
                [
                    "r.yaml:7:9: rule 'r': expected a pattern ({TYPE: {field: value}}), a test: or a not:, got 3",
                    "r.yaml:9:25: rule 'r': expected a literal (string, number, true/false, null, list of them), "
                    "a ?variable or an '= expression', got {'z': 1}",
                ],
            ),
            (
                "- a: {x: 1}\n",
                "- assert: {test: {y: 1}}\n",
                ["r.yaml:9:18: rule 'r': expected a fact type name (an identifier, not test, not or as), got 'test'"],
            ),
        ],
        ids=[
            "unknown-function",
            "unbound-in-action",
            "unbound-in-action-expression",
            "unbound-in-test",
            "not-local-outside",
            "arity",
            "literal-type",
            "bad-expression",
            "fact-var-as-value",
            "fact-var-in-test",
            "retract-value-var",
            "retract-unquoted",
            "modify-unknown",
            "modify-after-retract",
            "unknown-action",
            "list-with-variable",
            "two-types",
            "test-not-alone",
            "not-with-as",
            "as-not-variable",
            "bad-variable",
            "test-not-string",
            "not-a-pattern-and-nested-value",
            "reserved-type",
        ],
    )
    def test_problem(self, when, then, expected):
        """The exact message and place."""
        assert problems(rule_with(when, then)) == expected

    def test_schema_problems(self):
        """Unknown fact types and fields, and literals of the wrong declared type."""
        facts = "facts:\n  c: {body: string, cv: vector}\n  d: [x]\n"
        text = rule_with('- c: {body: "?b", cv: 3}\n- e: {x: 1}\n', '- assert: {d: {x: "?b", y: 2}}\n', facts)
        assert problems(text) == [
            "r.yaml:10:29: rule 'r': field 'cv' of 'c' expected a vector, got 3",
            "r.yaml:11:9: rule 'r': unknown fact type 'e' (declared: c, d)",
            "r.yaml:13:31: rule 'r': fact type 'd' has no field 'y' (fields: x)",
        ]

    def test_function_not_listed(self):
        """With functions: given, a registered function the set calls must be listed (generic ones need not)."""
        text = rule_with('- a: {x: "?x"}\n- test: "parallel(?x, ?x) and sqrt(?x) > 1"\n', "- assert: {b: {y: 1}}\n", "functions: []\n")
        assert problems(text) == ["r.yaml:9:16: rule 'r': function 'parallel' is called but not listed under functions:"]
        without = rule_with('- a: {x: "?x"}\n- test: "parallel(?x, ?x)"\n', "- assert: {b: {y: 1}}\n")
        assert load(without).functions == ()

    def test_rule_shape_problems(self):
        """Unknown keys (allowed ones listed), salience type, description, empty when/then."""
        text = textwrap.dedent(
            """\
            name: t
            description: test set
            rules:
              - name: r
                salience: high
                whenn: []
                when: []
                then: {}
              - name: s
                description: "two\\nlines"
                when: [{a: {}}]
                then: [{assert: {b: {}}}]
              - [not, a, rule]
              - name: 3
                description: x
                when: [{a: {}}]
                then: [{assert: {b: {}}}]
            """
        )
        assert problems(text) == [
            "r.yaml:4:5: rule 'r': expected a description: line for the rule, got none",
            "r.yaml:5:15: rule 'r': expected an integer salience, got 'high'",
            "r.yaml:6:5: rule 'r': unknown key 'whenn' (expected one of name, description, salience, when, then)",
            "r.yaml:7:11: rule 'r': expected when: to be a non-empty list, got []",
            "r.yaml:8:11: rule 'r': expected then: to be a non-empty list, got {}",
            "r.yaml:10:18: rule 's': expected a one-line description (use >- to fold long text)",
            "r.yaml:13:5: expected a rule (a mapping with name, description, when, then), got ['not', 'a', 'rule']",
            "r.yaml:14:11: expected a rule name (letters, digits, '_', '-', '.'), got 3",
        ]

    def test_duplicate_rule_names(self):
        """A second rule of the same name is refused, naming the first."""
        rule = "  - name: r\n    description: d\n    when: [{a: {}}]\n    then: [{assert: {b: {}}}]\n"
        assert problems("name: t\ndescription: d\nrules:\n" + rule + rule) == [
            "r.yaml:8:11: rule 'r': duplicate rule name 'r' (first given at r.yaml:4:11)"
        ]


class TestSetProblems:
    """Problems of the file as a whole."""

    def test_set_keys(self):
        """Unknown keys, a bad name, missing description and rules, a bad functions list."""
        assert problems("nam: t\nfunctions: [parallel, warp]\n") == [
            "r.yaml:1:1: unknown key 'nam' (expected one of name, description, extends, functions, facts, rules, replace, drop)",
            "r.yaml:1:1: expected a rule set name (letters, digits, '_', '-', '.'), got None",
            "r.yaml:1:1: expected a description: line for the rule set, got none",
            "r.yaml:1:1: expected a rules: list, got none",
            "r.yaml:2:23: unknown function 'warp' (known: abs, is_null, len, max, min, parallel, sqrt)",
        ]

    def test_not_a_mapping(self):
        """The file must be a mapping."""
        assert problems("- a\n- b\n") == ["r.yaml:1:1: expected a mapping with name, description and rules, got a list"]

    @pytest.mark.parametrize(
        ("text", "kind"),
        [
            ("root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin\n", "text (a single scalar)"),
            ("", "nothing (an empty document)"),
            ("# a comment only\n", "nothing (an empty document)"),
            ("42\n", "a number"),
        ],
        ids=["a-passwd-file", "empty", "comment-only", "a-number"],
    )
    def test_a_file_that_is_no_rule_set_is_not_quoted(self, text, kind):
        """Any other file is refused at 1:1 saying what it is, never what it holds."""
        assert problems(text) == [f"r.yaml:1:1: expected a mapping with name, description and rules, got {kind}"]

    def test_bad_facts(self):
        """facts: must map type names to field lists or typed field maps."""
        text = "name: t\ndescription: d\nrules: []\nfacts:\n  a: x\n  b: [y, y]\n  c: {z: colour}\n  test: [q]\n"
        assert problems(text) == [
            "r.yaml:5:6: expected a list of field names for fact type 'a', got 'x'",
            "r.yaml:6:6: fact type 'b' names a field twice",
            "r.yaml:7:10: expected the type of field 'z' to be one of string, number, integer, boolean, vector, any, got 'colour'",
            "r.yaml:8:3: expected a fact type name (an identifier, not test, not or as), got 'test'",
        ]

    def test_bad_yaml(self):
        """Invalid YAML is a SourceError, with a hint when a bare ?x sits in a flow mapping."""
        with pytest.raises(SourceError, match=r"^r\.yaml:2:1: duplicate key 'a'"):
            load("a: 1\na: 2\n")
        with pytest.raises(SourceError, match=r"r\.yaml:5:20: invalid YAML: .*write a variable in quotes"):
            load("name: t\ndescription: d\nrules:\n  - name: r\n    when: [{a: {x: ?x}}]\n")

    def test_all_problems_at_once(self):
        """Problems of several rules and of the set come together, in file order."""
        text = rule_with('- a: {x: "?x"}\n', '- assert: {b: {y: "?z"}}\n- frob: 1\n') + "extra: 1\n"
        assert problems(text) == [
            "r.yaml:9:25: rule 'r': variable ?z is not bound by any pattern of the rule",
            "r.yaml:10:9: rule 'r': unknown action 'frob' (expected assert, retract or modify)",
            "r.yaml:11:1: unknown key 'extra' (expected one of name, description, extends, functions, facts, rules, replace, drop)",
        ]


BASE = """\
name: base
description: the base set
facts:
  a: [x]
  b: [y]
rules:
  - name: one
    description: first
    when: [{a: {x: 1}}]
    then: [{assert: {b: {y: 1}}}]
  - name: two
    description: second
    when: [{a: {x: 2}}]
    then: [{assert: {b: {y: 2}}}]
  - name: three
    description: third
    when: [{a: {x: 3}}]
    then: [{assert: {b: {y: 3}}}]
"""


class TestExtends:
    """extends: by shipped name or path; replace: and drop: by rule name."""

    @pytest.fixture
    def folder(self, tmp_path: Path) -> Path:
        (tmp_path / "base.yaml").write_text(BASE, encoding="utf-8")
        return tmp_path

    def test_replace_drop_add(self, folder):
        """Replaced rules keep their place, dropped ones go, own rules come after."""
        (folder / "sub").mkdir()
        child = folder / "sub" / "child.yaml"
        child.write_text(
            textwrap.dedent(
                """\
                name: child
                description: a variant
                extends: ../base.yaml
                facts:
                  c: [z]
                replace:
                  - name: two
                    description: second, changed
                    when: [{a: {x: 22}}]
                    then: [{assert: {c: {z: 2}}}]
                drop: [one]
                rules:
                  - name: four
                    description: fourth
                    when: [{a: {x: 4}}]
                    then: [{assert: {b: {y: 4}}}]
                """
            ),
            encoding="utf-8",
        )
        rule_set = load_rule_set(str(child), functions())
        assert [rule.name for rule in rule_set.rules] == ["two", "three", "four"]
        assert rule_set.rules[0].description == "second, changed"
        assert rule_set.fact_fields() == {"a": ("x",), "b": ("y",), "c": ("z",)}
        assert str(rule_set.rules[1].mark).endswith("base.yaml:15:5")

    def test_extends_shipped_name(self):
        """A shipped set's name works as a base (its functions stood in for by toy ones)."""
        registry = functions()
        registry.register("perpendicular", lambda u, v: sum(a * b for a, b in zip(u, v, strict=True)) == 0, "toy: zero dot product")
        registry.register("cross", lambda u, v: (0, 0, 0), "toy: zero vector")
        registry.register("unit", lambda u: u, "toy: the vector itself")
        rule_set = load_rule_set_text(
            "name: mine\ndescription: paper minus rule 9\nextends: paper\ndrop: [rule-9-free]\n", "mine.yaml", registry
        )
        names = [rule.name for rule in rule_set.rules]
        assert "rule-9-free" not in names and "rule-1-tpr-tpr-crossed" in names

    def test_bad_targets(self, folder):
        """replace/drop of missing rules, an own rule clashing with a base rule, drop and replace of one rule."""
        text = textwrap.dedent(
            """\
            name: child
            description: bad targets
            extends: base.yaml
            replace:
              - name: nine
                description: x
                when: [{a: {x: 9}}]
                then: [{assert: {b: {y: 9}}}]
              - name: two
                description: x
                when: [{a: {x: 9}}]
                then: [{assert: {b: {y: 9}}}]
            drop: [eight, two]
            rules:
              - name: three
                description: x
                when: [{a: {x: 9}}]
                then: [{assert: {b: {y: 9}}}]
            """
        )
        assert problems(text, str(folder / "child.yaml")) == [
            f"{folder}/child.yaml:5:11: rule 'nine': replace: the base set 'base' has no rule 'nine' (it has: one, two, three)",
            f"{folder}/child.yaml:13:8: drop: the base set 'base' has no rule 'eight' (it has: one, two, three)",
            f"{folder}/child.yaml:13:15: drop: rule 'two' is also under replace: (do one or the other)",
            f"{folder}/child.yaml:15:11: rule 'three': duplicate rule name 'three': the base set has it "
            "(put the rule under replace: to change it)",
        ]

    def test_replace_without_extends(self):
        """replace: and drop: need a base."""
        assert problems("name: t\ndescription: d\nrules: []\ndrop: [x]\nreplace: []\n") == [
            "r.yaml:4:1: drop: needs extends: (there is no base set to drop rules of)",
            "r.yaml:5:1: replace: needs extends: (there is no base set to replace rules of)",
        ]

    def test_unknown_base(self, folder):
        """An extends: that names nothing lists the shipped sets."""
        (line,) = problems("name: t\ndescription: d\nextends: nowhere.yaml\ndrop: [x]\n", str(folder / "c.yaml"))
        assert line.startswith(f"{folder}/c.yaml:3:10: extends: expected a shipped rule set (")
        assert line.endswith("or a rule file, got 'nowhere.yaml'")
        assert "paper" in line

    def test_cycle(self, folder):
        """A set that extends itself, directly or through another, is refused."""
        (folder / "x.yaml").write_text("name: x\ndescription: d\nextends: ./y.yaml\n", encoding="utf-8")
        back = f"../{folder.name}/x.yaml"
        (folder / "y.yaml").write_text(f"name: y\ndescription: d\nextends: {back}\n", encoding="utf-8")
        with pytest.raises(RuleSetError) as info:
            load_rule_set(str(folder / "x.yaml"), functions())
        x, y = (str((folder / name).resolve()) for name in ("x.yaml", "y.yaml"))
        assert info.value.problems == (
            f"{folder}/x.yaml:3:10: extends: the base set './y.yaml' has problems (listed below)",
            f"{folder}/y.yaml:3:10: extends: {back!r} makes a cycle ({x} -> {y} -> {x})",
        )

    @staticmethod
    def _chain(folder: Path, links: int) -> Path:
        """Files c0 .. c<links>, each extending the next; the last has the rules."""
        for i in range(links):
            (folder / f"c{i}.yaml").write_text(f"name: c{i}\ndescription: d\nextends: c{i + 1}.yaml\n", encoding="utf-8")
        (folder / f"c{links}.yaml").write_text(BASE.replace("name: base", f"name: c{links}"), encoding="utf-8")
        return folder / "c0.yaml"

    def test_extends_depth_up_to_the_bound(self, folder):
        """A chain of MAX_EXTENDS extends loads (the rules of its last file)."""
        top = self._chain(folder, MAX_EXTENDS)
        assert [rule.name for rule in load_rule_set(str(top), functions()).rules] == ["one", "two", "three"]

    @pytest.mark.parametrize("links", [MAX_EXTENDS + 1, 350])
    def test_extends_depth_beyond_the_bound(self, folder, links):
        """One extends more, or hundreds (a RecursionError before): refused at the extends that is one too many."""
        top = self._chain(folder, links)
        with pytest.raises(RuleSetError) as info:
            load_rule_set(str(top), functions())
        *chain, last = info.value.problems
        assert len(chain) == MAX_EXTENDS and all("has problems (listed below)" in line for line in chain)
        assert last == (
            f"{folder}/c{MAX_EXTENDS}.yaml:3:10: extends: expected a chain of at most {MAX_EXTENDS} extends, "
            f"got more (c0.yaml -> ... -> c{MAX_EXTENDS}.yaml -> c{MAX_EXTENDS + 1}.yaml)"
        )

    def test_base_not_utf8(self, folder):
        """A base file that is not UTF-8 text is reported at the extends line."""
        (folder / "bin.yaml").write_bytes(b"\xff")
        assert problems("name: t\ndescription: d\nextends: bin.yaml\n", str(folder / "c.yaml")) == [
            f"{folder}/c.yaml:3:10: extends: {folder}/bin.yaml:1:1: expected UTF-8 text, got byte 0xff (byte offset 0)"
        ]

    def test_broken_base(self, folder):
        """A base with problems reports them, in its own file, after the extends line."""
        (folder / "broken.yaml").write_text("name: b\ndescription: d\nrules: 3\n", encoding="utf-8")
        assert problems("name: t\ndescription: d\nextends: broken.yaml\ndrop: [x]\n", str(folder / "c.yaml")) == [
            f"{folder}/c.yaml:3:10: extends: the base set 'broken.yaml' has problems (listed below)",
            f"{folder}/broken.yaml:3:8: expected rules: to be a list of rules, got 3",
        ]


def test_unknown_source():
    """load_rule_set of neither a shipped name nor a file."""
    with pytest.raises(UnknownRuleSetError, match=r"expected a shipped rule set \(.*paper.*\) or a rule file, got 'nope'"):
        load_rule_set("nope", functions())


def test_test_condition_kept():
    """A test: condition keeps its expression and mark."""
    rule_set = load(rule_with('- a: {x: "?x"}\n- test: ?x > 1\n', "- assert: {b: {y: 1}}\n"))
    test = rule_set.rules[0].conditions[1]
    assert isinstance(test, model.Test) and str(test) == "?x > 1" and str(test.mark) == "r.yaml:8:15"


PLAIN = st.recursive(
    st.none() | st.booleans() | st.integers(-3, 3) | st.floats(allow_nan=False, width=16)
    | st.sampled_from(["?x", "?f1", "= ?x + 1", "= nope(", "TPR", "a", "test", "not", "as", "", "?"]),
    lambda children: st.lists(children, max_size=3) | st.dictionaries(
        st.sampled_from(["name", "description", "when", "then", "a", "b", "x", "test", "not", "as", "assert",
                         "retract", "modify", "?f1", "salience", "facts", "rules", "extends", "drop", "replace"]),
        children,
        max_size=4,
    ),
    max_leaves=12,
)


def _paths(data, prefix=()):
    yield prefix
    if isinstance(data, dict):
        for key, value in data.items():
            yield from _paths(value, (*prefix, key))
    elif isinstance(data, list):
        for index, value in enumerate(data):
            yield from _paths(value, (*prefix, index))


@settings(max_examples=50, deadline=None)
@given(st.data())
def test_mutated_files_only_raise_rule_errors(data):
    """A good file with any part replaced by junk loads or raises a RuleError, never anything else."""
    import yaml

    from rules.errors import RuleError

    document = yaml.safe_load(GOOD)
    paths = list(_paths(document))[1:]
    for _ in range(data.draw(st.integers(1, 3))):
        path = data.draw(st.sampled_from(paths))
        target = document
        try:
            for step in path[:-1]:
                target = target[step]
            target[path[-1]] = data.draw(PLAIN)
        except (KeyError, IndexError, TypeError):
            continue
    text = yaml.safe_dump(document, sort_keys=False)
    try:
        load_rule_set_text(text, "m.yaml", functions())
    except RuleError as err:
        assert str(err)


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_mutated_files_that_load_also_run(data):
    """A mutated file that loads compiles and runs over some facts, failing only with a RuleError."""
    import yaml

    from rules import Engine, compile_rule_set
    from rules.errors import RuleError

    document = yaml.safe_load(GOOD)
    document.pop("facts")
    paths = [p for p in _paths(document) if p[:1] == ("rules",)][1:]
    for _ in range(data.draw(st.integers(1, 3))):
        path = data.draw(st.sampled_from(paths))
        target = document
        try:
            for step in path[:-1]:
                target = target[step]
            target[path[-1]] = data.draw(PLAIN)
        except (KeyError, IndexError, TypeError):
            continue
    try:
        rule_set = load_rule_set_text(yaml.safe_dump(document, sort_keys=False), "m.yaml", functions())
    except RuleError:
        return
    engine = Engine(compile_rule_set(rule_set, functions()), max_firings=200)
    try:
        for fact in data.draw(st.lists(st.tuples(st.sampled_from(["constraint", "note", "a", "b"]), PLAIN), max_size=6)):
            fields = fact[1] if isinstance(fact[1], dict) else {"body": fact[1], "code": "TPR", "cv": fact[1]}
            engine.assert_fact(fact[0], {str(k): v for k, v in fields.items()})
        engine.run()
    except RuleError as err:
        assert str(err)


def test_malformed_rule_file_is_a_rule_error_and_a_yaml_source_error(tmp_path):
    """A rule file's YAML problem is a RuleError (the rule layer's) and a marked_yaml.SourceError."""
    import marked_yaml
    from rules.errors import RuleError

    path = tmp_path / "bad.yaml"
    path.write_text("a: 1\na: 2\n")
    with pytest.raises(RuleError) as caught:
        load_rule_set(str(path), generic_functions())
    assert isinstance(caught.value, marked_yaml.SourceError)
    assert "bad.yaml:2:1" in str(caught.value)
