"""Tests of marked_yaml.reader: marks, safety limits, duplicate keys, merge keys, bad bytes, long values."""

from __future__ import annotations

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from marked_yaml import SourceError
from marked_yaml.reader import (
    Mark,
    MarkedDict,
    MarkedList,
    decode_source,
    load_document,
    load_yaml,
    load_yaml_file,
    mark_of,
    read_source,
)

#: The place every SourceError of load_document starts with.
PLACED = re.compile(r"f\.yaml:(\d+):(\d+): ")


class TestMarks:
    """Every container, key and value knows its 1-based place."""

    def test_mapping_keys_and_values(self):
        """Key and value marks are 1-based line and column."""
        data = load_yaml("name: x\nrules:\n  - a\n  - b\n", "f.yaml")
        assert isinstance(data, MarkedDict)
        assert str(data.mark) == "f.yaml:1:1"
        assert str(mark_of(data, "name", of_key=True)) == "f.yaml:1:1"
        assert str(mark_of(data, "name")) == "f.yaml:1:7"
        assert str(mark_of(data, "rules", of_key=True)) == "f.yaml:2:1"

    def test_list_items(self):
        """A list knows each item's place."""
        data = load_yaml("rules:\n  - a\n  - [1, 2]\n", "f.yaml")
        items = data["rules"]
        assert isinstance(items, MarkedList)
        assert [str(mark_of(items, i)) for i in range(2)] == ["f.yaml:2:5", "f.yaml:3:5"]
        assert str(mark_of(items[1], 1)) == "f.yaml:3:9"

    def test_flow_mapping(self):
        """Marks inside a flow mapping point at each scalar."""
        data = load_yaml('p: {body: "?b", code: TPR}\n', "f.yaml")
        assert str(mark_of(data["p"], "code")) == "f.yaml:1:23"
        assert str(mark_of(data["p"], "body")) == "f.yaml:1:11"

    def test_mark_of_falls_back(self):
        """An unknown key gives the container's mark; a plain value gives None."""
        data = load_yaml("a: 1\n", "f.yaml")
        assert mark_of(data, "zzz") == data.mark
        assert mark_of(42) is None
        assert mark_of(data["a"], 0) is None

    def test_mark_str(self):
        """A mark prints as FILE:LINE:COL."""
        assert str(Mark("x.yaml", 3, 7)) == "x.yaml:3:7"

    def test_file_marks_name_the_path(self, tmp_path):
        """load_yaml_file names the path in marks."""
        path = tmp_path / "r.yaml"
        path.write_text("a:\n  b: 1\n", encoding="utf-8")
        data = load_yaml_file(path)
        assert str(mark_of(data["a"], "b")) == f"{path}:2:6"


class TestValues:
    """Scalars are built by the safe constructor; strings stay strings."""

    @pytest.mark.parametrize(
        ("text", "expected"),
        [
            ("a: 1", {"a": 1}),
            ("a: 1.5", {"a": 1.5}),
            ("a: true", {"a": True}),
            ("a: null", {"a": None}),
            ("a: ~", {"a": None}),
            ("a: '1'", {"a": "1"}),
            ("a: ?x", {"a": "?x"}),
            ("a: [1, b]", {"a": [1, "b"]}),
            ("a: !!str 3", {"a": "3"}),
            ("- <<\n- x", ["<<", "x"]),
        ],
        ids=["int", "float", "bool", "null", "tilde", "quoted", "question", "list", "str-tag", "merge-word"],
    )
    def test_scalars(self, text, expected):
        """Plain values come out as Python values."""
        assert load_yaml(text) == expected

    def test_empty_document(self):
        """An empty text is None."""
        assert load_yaml("") is None
        assert load_yaml("# only a comment\n") is None


class TestRefusals:
    """Bad or hostile YAML is refused with a place."""

    @pytest.mark.parametrize(
        ("text", "message"),
        [
            ("a: [1, 2", r"^f\.yaml:2:1: invalid YAML: "),
            ("a: 1\na: 2\n", r"^f\.yaml:2:1: duplicate key 'a' \(first given at f\.yaml:1:1\)$"),
            ("a: 1\n---\nb: 2\n", r"^f\.yaml:2:1: expected a single YAML document, got another$"),
            ("? [1]\n: 2\n", r"^f\.yaml:1:3: a mapping key must be a plain value$"),
            ("a: !!python/object:os.system x\n", r"^f\.yaml:1:4: unsupported tag 'tag:yaml.org,2002:python/object:os.system'$"),
            ("a: !!python/tuple [1]\n", r"^f\.yaml:1:4: unsupported tag"),
            ("a: !!int x\n", r"^f\.yaml:1:4: expected a valid int, got 'x'"),
            ("a: *q\n", r"^f\.yaml:1:4: unknown alias \*q"),
            ("a: &a [*a]\n", r"^f\.yaml:1:8: a recursive alias refers to its own anchor$"),
            ("a: {b: 1, b: 2}\n", r"^f\.yaml:1:11: duplicate key 'b' \(first given at f\.yaml:1:5\)$"),
        ],
        ids=["syntax", "duplicate", "two-docs", "complex-key", "python-tag", "tuple-tag", "bad-int",
             "unknown-alias", "recursive-alias", "flow-duplicate"],
    )
    def test_refused(self, text, message):
        """Each problem is a SourceError naming its place."""
        with pytest.raises(SourceError, match=message):
            load_yaml(text, "f.yaml")

    def test_source_error_is_a_value_error(self):
        """Callers may catch it as ValueError."""
        with pytest.raises(ValueError):
            load_yaml("a: 1\na: 2")

    def test_alias_bomb_refused_without_expanding(self):
        """A billion-laughs document (10^10 leaves) is refused: expanding it could not finish in memory."""
        lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
        for level in range(1, 10):
            refs = ", ".join([f"*a{level - 1}"] * 10)
            lines.append(f"a{level}: &a{level} [{refs}]")
        with pytest.raises(SourceError, match="alias bomb"):
            load_yaml("\n".join(lines))

    def test_modest_aliases_allowed(self):
        """Aliases below the limit share their value."""
        data = load_yaml("a: &v [1, 2]\nb: *v\nc: *v\n")
        assert data["b"] == data["c"] == [1, 2]

    def test_deep_nesting_refused(self):
        """Deep nesting is refused (libyaml's composer would crash the process)."""
        # Our own limit, or libyaml's where it has one (PyYAML 6.0.4 and later) and is lower.
        with pytest.raises(SourceError, match="nest deeper than 200 levels|exceeded maximum nesting depth"):
            load_yaml("[" * 100_000 + "]" * 100_000)
        assert load_yaml("[" * 50 + "]" * 50) is not None

    def test_limits_are_parameters(self):
        """A caller may lower the limits."""
        with pytest.raises(SourceError, match="nest deeper than 2 levels"):
            load_yaml("[[[1]]]", max_depth=2)
        with pytest.raises(SourceError, match="more than 3 nodes"):
            load_yaml("a: &a [1, 2, 3]\nb: *a\n", max_expansion=3)


class TestMergeKeys:
    """YAML merge keys: written keys win, the earlier merged mapping wins."""

    def test_written_keys_override(self):
        """A key written beside << overrides the merged one, without a duplicate-key error."""
        data = load_yaml("base: &b {x: 1, y: 2}\nd:\n  <<: *b\n  x: 3\n", "f.yaml")
        assert data["d"] == {"x": 3, "y": 2}
        assert str(mark_of(data["d"], "x")) == "f.yaml:4:6"
        assert str(mark_of(data["d"], "y")) == "f.yaml:1:20"

    def test_list_of_merges(self):
        """Of several merged mappings, the earlier wins."""
        data = load_yaml("a: &a {k: 1}\nb: &b {k: 2, m: 3}\nc:\n  <<: [*a, *b]\n")
        assert data["c"] == {"k": 1, "m": 3}

    def test_merge_of_a_scalar_refused(self):
        """<< must merge mappings."""
        with pytest.raises(SourceError, match=r"f\.yaml:1:9: expected << to merge a mapping"):
            load_yaml("a: {<<: 3}\n", "f.yaml")

    def test_duplicate_written_key_still_refused(self):
        """Merging does not hide real duplicates."""
        with pytest.raises(SourceError, match="duplicate key 'x'"):
            load_yaml("b: &b {y: 1}\nd:\n  <<: *b\n  x: 1\n  x: 2\n")


@settings(max_examples=200)
@given(st.text(alphabet=st.sampled_from(list("[]{}:-,&*!?<'\" \nab1#|>%@`\x07\x00\t\r")), max_size=60))
def test_arbitrary_text_only_source_errors(text):
    """Any text either loads or raises SourceError placed at FILE:LINE:COL: never another exception."""
    try:
        load_document(text, "f.yaml")
    except SourceError as err:
        assert PLACED.match(str(err)), str(err)


@settings(max_examples=200)
@given(st.binary(max_size=40))
def test_arbitrary_bytes_decode_or_are_placed(data):
    """Any bytes decode, or are refused at the first bad byte's line (newlines before it, plus 1)."""
    try:
        decode_source(data, "f.yaml")
    except SourceError as err:
        found = PLACED.match(str(err))
        assert found, str(err)
        offset = int(re.search(r"byte offset (\d+)", str(err))[1])
        assert int(found[1]) == data[:offset].count(b"\n") + 1
        assert int(found[2]) >= 1


class TestDocument:
    """load_document gives the mark of the document's value, whatever the value is."""

    @pytest.mark.parametrize(("text", "value", "place"), [
        ("", None, "f.yaml:1:1"),
        ("\n\n", None, "f.yaml:1:1"),
        ("# only a comment\n# and another\n", None, "f.yaml:1:1"),
        ("# a comment\n  just text\n", "just text", "f.yaml:2:3"),
        ("\n42\n", 42, "f.yaml:2:1"),
        ("--- [1, 2]\n", [1, 2], "f.yaml:1:5"),
        ("~\n", None, "f.yaml:1:1"),
    ], ids=["empty", "blank", "comments", "scalar", "number", "list", "null"])
    def test_mark_of_the_value(self, text, value, place):
        """Empty, blank and comment-only texts are placed at 1:1; any other value where it starts."""
        document = load_document(text, "f.yaml")
        assert document.value == value
        assert str(document.mark) == place

    def test_a_mapping_is_placed_as_its_mark(self):
        """A mapping's document mark is the mapping's own mark."""
        document = load_document("\na: 1\n", "f.yaml")
        assert document.mark == document.value.mark == Mark("f.yaml", 2, 1)

    def test_load_yaml_is_its_value(self):
        """load_yaml returns load_document's value."""
        assert load_yaml("a: [1]\n") == load_document("a: [1]\n").value == {"a": [1]}


class TestLongValues:
    """A value quoted in a message is cut short, however long it is in the file."""

    @pytest.mark.parametrize(("text", "start"), [
        ("? " + "k" * 100_000 + "\n: 1\n? " + "k" * 100_000 + "\n: 2\n", "f.yaml:3:3: duplicate key 'kkkk"),
        ("a: !!int " + "x" * 100_000 + "\n", "f.yaml:1:4: expected a valid int, got 'xxxx"),
        ("a: !!int " + "9" * 5000 + "\n", "f.yaml:1:4: expected a valid int, got '9999"),
        ("a: !<" + "t" * 100_000 + "> x\n", "f.yaml:1:4: unsupported tag 'tttt"),
        ("a: *" + "q" * 100_000 + "\n", "f.yaml:1:4: unknown alias *qqqq"),
    ], ids=["duplicate-key", "bad-int", "huge-int", "tag", "alias"])
    def test_cut(self, text, start):
        """The message starts as it would for a short value, quotes at most a few dozen characters, says it cut."""
        with pytest.raises(SourceError) as info:
            load_yaml(text, "f.yaml")
        message = str(info.value)
        assert message.startswith(start)
        assert len(message) < 400 and "…" in message


class TestText:
    """Files that are not UTF-8 text, and characters YAML does not allow."""

    def test_not_utf8(self, tmp_path):
        """load_yaml_file names the first bad byte at its line and column."""
        path = tmp_path / "bin.yaml"
        path.write_bytes(b"a: 1\n\x80")
        with pytest.raises(SourceError, match=r"bin\.yaml:2:1: expected UTF-8 text, got byte 0x80 \(byte offset 5\)$"):
            load_yaml_file(path)

    def test_control_character(self):
        """A control character is a SourceError with its place."""
        with pytest.raises(SourceError, match=r"^f\.yaml:2:4: invalid YAML: the character '\\x07' is not allowed$"):
            load_yaml("a: 1\nb: \x07", "f.yaml")
        with pytest.raises(SourceError, match=r"^f\.yaml:2:5: invalid YAML"):
            load_yaml("é: 1\néé: \x00", "f.yaml")

    def test_bad_byte_placed_by_line_and_character(self):
        """The column counts characters, not bytes: two-byte letters before the bad byte count once each."""
        with pytest.raises(SourceError, match=r"^f\.yaml:3:3: expected UTF-8 text, got byte 0xff \(byte offset 14\)$"):
            decode_source(b"a: 1\nb: 2\n" + "éé".encode() + b"\xff", "f.yaml")

    def test_first_bad_byte_of_a_file(self, tmp_path):
        """read_source places the first bad byte of a file, at 1:1 for a file that starts with one."""
        path = tmp_path / "bin.yaml"
        path.write_bytes(b"\xffassembly: binary\n")
        with pytest.raises(SourceError, match=r"bin\.yaml:1:1: expected UTF-8 text, got byte 0xff \(byte offset 0\)$"):
            read_source(path)
