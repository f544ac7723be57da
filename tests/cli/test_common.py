"""What the commands share: numbers without rounding noise, in text and in JSON."""

from __future__ import annotations

import json

import click
from click.testing import CliRunner

from cli.common import echo_json, number, show_value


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
