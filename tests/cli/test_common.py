"""What the commands share: numbers without rounding noise, in text and in JSON; opening a file."""

from __future__ import annotations

import json

import click
import pytest
from click.testing import CliRunner

from cli.common import echo_json, number, open_kb, show_value
from rules.errors import RuleError
from tests.cli.conftest import run
from tests.conftest import EXAMPLES

FIG05 = str(EXAMPLES / "fig05.yaml")


def test_number_and_show_value_round_away_noise():
    """The one formatter: ``89.99999999999999`` reads 90, a tiny residue reads 0."""
    assert number(89.99999999999999) == "90" and number(2.220446049250313e-16) == "0"
    assert show_value((21.000000000000025, 0.5, -1.5e-17)) == "(21, 0.5, 0)"


def test_echo_json_rounds_floats_and_keeps_the_rest():
    """Floats lose only their noise (below 1e-12 of their size); ints, bools, None and strings are left alone."""

    @click.command()
    def emit() -> None:
        echo_json({"angle": 89.99999999999999, "pose": [[2.220446049250313e-16, -1.0]], "n": 3,
                   "flag": True, "none": None, "text": "0.1", "third": 1 / 3})

    data = json.loads(CliRunner().invoke(emit).stdout)
    third = data.pop("third")
    assert data == {"angle": 90.0, "pose": [[0.0, -1.0]], "n": 3, "flag": True, "none": None, "text": "0.1"}
    assert abs(third - 1 / 3) <= 1e-12


class TestOpenKb:
    """The rule set a command names is loaded before the file; the default of a command without
    ``--rules`` only when a question needs it."""

    @staticmethod
    def compiled(monkeypatch) -> list[str]:
        import kr.dof.simplify as simplify

        asked: list[str] = []
        real = simplify.compiled_rules

        def spy(source="default", *args, **kwargs):
            asked.append(str(source))
            return real(source, *args, **kwargs)

        monkeypatch.setattr(simplify, "compiled_rules", spy)
        return asked

    def test_a_named_set_is_loaded_first(self, monkeypatch):
        """``open_kb(FILE, "paper")`` compiles the set before the file is read."""
        asked = self.compiled(monkeypatch)
        open_kb(FIG05, "paper")
        assert asked == ["paper"]

    def test_a_bad_set_is_refused_before_the_file_is_read(self):
        """A broken name is reported even though the file does not exist either."""
        with pytest.raises(RuleError, match="nosuch"):
            open_kb("no/such/file.yaml", "nosuch")

    def test_without_rules_nothing_is_compiled_until_asked(self, monkeypatch):
        """``kr check``, ``kr show`` without a frame: the default set is not read at all."""
        asked = self.compiled(monkeypatch)
        assert run("check", FIG05).exit_code == 0 and run("show", FIG05).exit_code == 0
        assert asked == []
