"""A move's ``with:`` (objects moving with it as one rigid body): the task, its reading, its writing back."""

from __future__ import annotations

import numpy as np
import pytest

from kr.errors import LoadError
from kr.geometry.transforms import transform_from_xyz_rpy
from kr.model.loader import parse_assembly
from kr.model.tasks import Move
from kr.model.writer import dump_assembly

PLATE = """\
assembly: plate
objects:
  B:
    shape: block
    size: [40, 40, 10]
    features:
      H: {kind: hole, at: [0, 0, 5], axis: [0, 0, 1], radius: 3, through: true}
  P: {shape: cylinder, radius: 3, length: 40, pose: {xyz: [0, 0, 5]}}
  C: {shape: cylinder, radius: 5, length: 4, pose: {xyz: [0, 0, 27]}}
relations:
  - fit: [P.shaft, B.H]
  - attached: [P, C]
tasks:
"""

DOWN = transform_from_xyz_rpy([0, 0, -40])


class TestTheTask:
    """Move's ``with_``: distinct objects other than the one moved, shown in its line."""

    def test_it_reads_as_a_line(self):
        assert str(Move("B", by=DOWN, with_=("P", "C"))) == "move B with P, C"
        assert str(Move("B", by=DOWN)) == "move B"

    def test_a_list_is_kept_as_a_tuple_and_compares_by_value(self):
        assert Move("B", by=DOWN, with_=["P"]).with_ == ("P",)  # type: ignore[arg-type]
        assert Move("B", by=DOWN, with_=("P",)) == Move("B", by=DOWN, with_=("P",))
        assert Move("B", by=DOWN, with_=("P",)) != Move("B", by=DOWN)

    @pytest.mark.parametrize("with_", [("B",), ("P", "P"), ("P", "B")], ids=["itself", "twice", "itself-among"])
    def test_the_object_itself_or_a_repeated_name_is_refused(self, with_):
        with pytest.raises(ValueError, match="expected the objects moving with B to be distinct others"):
            Move("B", by=DOWN, with_=with_)


@pytest.mark.parametrize("task, expected", [
    ("  - move: {object: B, with: [P], by: {xyz: [0, 0, -40]}}", Move("B", by=DOWN, with_=("P",))),
    ("  - move: {object: B, with: [P, C], to: {xyz: [10, 0, 0], rpy: [90, 0, 0]}}",
     Move("B", to=transform_from_xyz_rpy([10, 0, 0], np.radians([90, 0, 0])), with_=("P", "C"))),
    ("  - move: {object: B, with: [], by: {xyz: [0, 0, -40]}}", Move("B", by=DOWN)),
], ids=["by", "to", "empty"])
def test_the_reader_builds_a_move_with(task, expected):
    """``with:`` reads into the Move's ``with_`` (``[]`` as none); written back, it reads the same again."""
    model = parse_assembly(PLATE + task + "\n", "p.yaml")
    assert model.tasks == (expected,)
    again = parse_assembly(dump_assembly(model), "again.yaml")
    assert again.tasks == (expected,)
    assert again == model


def test_writing_back_keeps_the_with_as_written():
    """The writer gives ``with`` in the task's line, in the order written, before the motion."""
    model = parse_assembly(PLATE + "  - move: {object: B, with: [C, P], by: {xyz: [0, 0, -40]}}\n", "p.yaml")
    assert "- move: {object: B, with: [C, P], by: {xyz: [0, 0, -40]}}" in dump_assembly(model)


@pytest.mark.parametrize("task, message", [
    ("  - move: {object: B, with: P, by: {xyz: [0, 0, 1]}}",
     "p.yaml:14:29: expected 'with' to be a list of object names, got the string 'P'"),
    ("  - move: {object: B, with: [P, Q], by: {xyz: [0, 0, 1]}}", "p.yaml:14:33: unknown object 'Q'"),
    ("  - move: {object: B, with: [P, B], by: {xyz: [0, 0, 1]}}",
     "p.yaml:14:33: expected 'with' to name objects other than the one moved, got B"),
    ("  - move: {object: B, with: [P, C, P], by: {xyz: [0, 0, 1]}}",
     "p.yaml:14:36: expected the objects in 'with' to be distinct, got P twice"),
    ("  - move: {object: B, with: [P, {x: 1}], by: {xyz: [0, 0, 1]}}",
     "p.yaml:14:33: expected the name of an object, got a mapping"),
], ids=["not-a-list", "unknown", "itself", "twice", "not-a-name"])
def test_the_reader_refuses_a_bad_with_saying_where(task, message):
    """Each problem of a ``with`` names its place (the item's own) and what was expected."""
    with pytest.raises(LoadError) as err:
        parse_assembly(PLATE + task + "\n", "p.yaml")
    assert message in str(err.value), str(err.value)


def test_a_bad_with_is_reported_beside_the_other_problems_of_the_move():
    """A wrong ``with`` does not hide a wrong motion in the same task: both are reported."""
    with pytest.raises(LoadError) as err:
        parse_assembly(PLATE + "  - move: {object: B, with: [Q], by: {xyz: [0, 0]}}\n", "p.yaml")
    assert str(err.value).splitlines() == [
        "p.yaml:14:30: unknown object 'Q'",
        "p.yaml:14:44: expected the motion ('by') xyz to be a list of 3 numbers, got a list of 2 items"]
