"""Tests of kr.model.tasks: one class per operation, each with its own fields, compared by value."""

from __future__ import annotations

import numpy as np
import pytest

from kr.geometry.transforms import transform_from_xyz_rpy
from kr.model.tasks import TASK_CLASSES, TASK_OPS, Break, EstablishAgainst, Insert, Move, Screw, Task


@pytest.mark.parametrize("task, text", [
    (EstablishAgainst("B2.bottom", "B1.top"), "establish B2.bottom against B1.top"),
    (Insert("S.shaft", "H.h"), "insert S.shaft into H.h"),
    (Insert("S.shaft", "H.h", 2.5000000000000004), "insert S.shaft into H.h to depth 2.5"),
    (Move("B2", by=transform_from_xyz_rpy([1, 0, 0])), "move B2"),
    (Break("B1", "B2"), "break B1 and B2"),
    (Screw("BOLT.shaft", "NUT.thread", 2.5000000000000004), "screw BOLT.shaft into NUT.thread 2.5 turns"),
    (Screw("BOLT.shaft", "NUT.thread", -0.25, "hole"), "screw BOLT.shaft into NUT.thread -0.25 turns (the hole turns)"),
    (Screw("BOLT.shaft", "NUT.thread", -1), "screw BOLT.shaft into NUT.thread -1 turn"),
], ids=lambda v: v if isinstance(v, str) else None)
def test_each_task_reads_as_a_line(task, text):
    """str(task) is the line kr run and kr shell print (a depth without rounding noise)."""
    assert str(task) == text


def test_the_operations_in_the_formats_order():
    """Each class carries the file's word for its operation."""
    assert TASK_OPS == ("establish-against", "insert", "move", "break", "screw")
    assert all(issubclass(cls, Task) for cls in TASK_CLASSES)
    assert Insert("S.shaft", "H.h").op == "insert"


def test_a_move_has_exactly_one_of_by_and_to():
    """A move needs a motion or a destination, and not both."""
    with pytest.raises(ValueError, match="exactly one of 'by' and 'to' in move B2, got neither"):
        Move("B2")
    with pytest.raises(ValueError, match="got both"):
        Move("B2", by=np.eye(4), to=np.eye(4))


def test_tasks_compare_by_value_and_keep_their_matrices_frozen():
    """Equal fields make equal tasks (marks and written forms aside); another operation is never equal."""
    by = transform_from_xyz_rpy([1, 2, 3])
    move = Move("B2", by=by, written={"xyz": (1.0, 2.0, 3.0)}, mark="f.yaml:3:5")
    assert move == Move("B2", by=by.copy())
    assert move != Move("B2", to=by)
    assert EstablishAgainst("A.top", "B.bottom") != Break("A.top", "B.bottom")
    assert move.by is not None and not move.by.flags.writeable


def test_a_screw_turns_a_side_of_its_thread():
    """A screw's moving side is the shaft's or the hole's, as for insert."""
    assert Screw("S.shaft", "H.h", 1).moving == "shaft"
    with pytest.raises(ValueError, match="expected moving to be one of shaft, hole, got 'nut'"):
        Screw("S.shaft", "H.h", 1, "nut")


SCREWED = """\
assembly: screwed
objects:
  NUT:
    shape: block
    size: [14, 14, 6]
    features:
      thread: {kind: hole, at: [0, 0, 3], axis: [0, 0, 1], radius: 4, depth: 6, through: true}
  BOLT: {shape: cylinder, radius: 4, length: 40, pose: {xyz: [0, 0, 20]}}
relations:
  - thread: {shaft: BOLT.shaft, hole: NUT.thread, pitch: 1.5}
tasks:
"""


@pytest.mark.parametrize("task, expected", [
    ("  - screw: {shaft: BOLT.shaft, hole: NUT.thread, turns: 2}", Screw("BOLT.shaft", "NUT.thread", 2.0)),
    ("  - screw: {shaft: BOLT.shaft, hole: NUT.thread, turns: -0.25, moving: hole}",
     Screw("BOLT.shaft", "NUT.thread", -0.25, "hole")),
])
def test_the_reader_builds_a_screw(task, expected):
    """``screw: {shaft, hole, turns, moving}`` reads into a Screw; the writer gives it back the same."""
    from kr.model.loader import parse_assembly
    from kr.model.writer import dump_assembly

    model = parse_assembly(SCREWED + task + "\n", "s.yaml")
    assert model.tasks == (expected,)
    assert parse_assembly(dump_assembly(model), "again.yaml").tasks == (expected,)


@pytest.mark.parametrize("task, message", [
    ("  - screw: {shaft: BOLT.shaft, hole: NUT.thread}", "s.yaml:12:12: missing key 'turns' in screw"),
    ("  - screw: {shaft: BOLT.shaft, hole: NUT.thread, turns: two}",
     "s.yaml:12:57: expected the turns to be a number, got the string 'two'"),
    ("  - screw: {shaft: BOLT.shaft, hole: NUT.thread, turns: 1, moving: nut}",
     "s.yaml:12:68: expected moving to be 'shaft' or 'hole' (the side that goes onto the other), got the string 'nut'"),
    ("  - screw: {shaft: NUT.thread, hole: NUT.thread, turns: 1}", "s.yaml:12:20: expected the shaft to be a shaft, got NUT.thread (a hole)"),
    ("  - screw: [BOLT.shaft, NUT.thread]", "s.yaml:12:12: expected screw to be a mapping, got a list of 2 items"),
])
def test_the_reader_refuses_a_bad_screw_saying_where(task, message):
    """Each problem of a screw names its place and what was expected."""
    from kr.errors import LoadError
    from kr.model.loader import parse_assembly

    with pytest.raises(LoadError) as err:
        parse_assembly(SCREWED + task + "\n", "s.yaml")
    assert message in str(err.value), str(err.value)
