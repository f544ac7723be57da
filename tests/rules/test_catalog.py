"""Tests of rules.catalog: the shipped sets and how a name or path finds its file."""

from __future__ import annotations

from pathlib import Path

import pytest

from rules.catalog import locate, sets_folder, shipped, shipped_names
from rules.errors import RuleError, UnknownRuleSetError


@pytest.fixture
def folder(tmp_path: Path) -> Path:
    (tmp_path / "one.yaml").write_text("name: alpha\ndescription: >-\n  the first\n  set\nrules: []\n", encoding="utf-8")
    (tmp_path / "two.yaml").write_text("description: |\n  line one\n  line two\n", encoding="utf-8")
    (tmp_path / "notes.txt").write_text("not a set", encoding="utf-8")
    return tmp_path


def test_lists_yaml_files_by_set_name(folder):
    """Every *.yaml is listed under its name: (or its stem), with its description's first line."""
    assert shipped(folder) == {"alpha": "the first set", "two": "line one"}
    assert shipped_names(folder) == ("alpha", "two")


def test_broken_file_is_listed_with_its_problem(folder):
    """A file that does not parse is still listed, saying why it cannot be read."""
    (folder / "bad.yaml").write_text("a: [1\n", encoding="utf-8")
    listing = shipped(folder)
    assert listing["bad"].startswith("(cannot be read: ") and "invalid YAML" in listing["bad"]


def test_duplicate_names_refused(folder):
    """Two files may not give the same set name."""
    (folder / "three.yaml").write_text("name: alpha\ndescription: again\n", encoding="utf-8")
    with pytest.raises(RuleError, match=r"three\.yaml: rule set name 'alpha' is already used by .*one\.yaml"):
        shipped(folder)


def test_locate_by_name_and_path(folder, tmp_path, monkeypatch):
    """A shipped name, an absolute path, a path relative to a base folder or to the current folder."""
    label, text = locate("alpha", folder=folder)
    assert label == str(folder / "one.yaml") and text.startswith("name: alpha")
    assert locate(str(folder / "two.yaml"), folder=folder)[0] == str(folder / "two.yaml")
    assert locate("two.yaml", folder, folder=folder)[0] == str(folder / "two.yaml")
    monkeypatch.chdir(folder)
    assert locate("./one.yaml", folder=folder)[0] == "one.yaml"
    assert locate(Path("one.yaml"), folder=folder)[0] == "one.yaml"


def test_unknown_source(folder):
    """Neither a name nor a file: the error lists the shipped names."""
    with pytest.raises(UnknownRuleSetError) as info:
        locate("gamma", folder=folder)
    assert str(info.value) == "expected a shipped rule set (alpha, two) or a rule file, got 'gamma'"
    assert isinstance(info.value, KeyError)


def test_real_shipped_sets():
    """The package's own folder holds at least the paper set, each with a description."""
    listing = shipped()
    assert "paper" in listing and all(listing.values())
    assert sets_folder().is_dir() and (sets_folder() / "paper.yaml").is_file()
    assert locate("paper")[0] == str(sets_folder() / "paper.yaml")


def test_every_shipped_set_loads_and_round_trips():
    """Each shipped set loads (its functions stood in for by stubs) and its data loads back equal."""
    import yaml

    from marked_yaml.reader import load_yaml
    from rules import generic_functions, load_rule_set, load_rule_set_text

    registry = generic_functions()
    for name in shipped_names():  # a set's base may be another shipped set: stub them all
        label, text = locate(name)
        for function in load_yaml(text, label).get("functions", []):
            registry.register(function, lambda *args: None, "a stub")
    for name in shipped_names():
        rule_set = load_rule_set(name, registry)
        assert rule_set.name == name and rule_set.rules
        again = load_rule_set_text(yaml.safe_dump(rule_set.to_data(), sort_keys=False), "again.yaml", registry)
        assert again == rule_set


def test_file_not_utf8(tmp_path):
    """A rule file that is not UTF-8 text is a SourceError naming the first bad byte."""
    from rules.errors import SourceError

    path = tmp_path / "bin.yaml"
    path.write_bytes(b"name: x\n\xff\xfe\x00")
    with pytest.raises(SourceError, match=r"bin\.yaml:2:1: expected UTF-8 text, got byte 0xff \(byte offset 8\)$"):
        locate(str(path))
    listing = shipped(tmp_path)
    assert listing["bin"].startswith("(cannot be read: ") and "expected UTF-8 text" in listing["bin"]
