"""Tests of kr.model.tasks: one class per operation, each with its own fields, compared by value."""

from __future__ import annotations

import numpy as np
import pytest

from kr.geometry.transforms import transform_from_xyz_rpy
from kr.model.tasks import TASK_CLASSES, TASK_OPS, Break, EstablishAgainst, Insert, Move, Task


@pytest.mark.parametrize("task, text", [
    (EstablishAgainst("B2.bottom", "B1.top"), "establish B2.bottom against B1.top"),
    (Insert("S.shaft", "H.h"), "insert S.shaft into H.h"),
    (Insert("S.shaft", "H.h", 2.5000000000000004), "insert S.shaft into H.h to depth 2.5"),
    (Move("B2", by=transform_from_xyz_rpy([1, 0, 0])), "move B2"),
    (Break("B1", "B2"), "break B1 and B2"),
], ids=lambda v: v if isinstance(v, str) else None)
def test_each_task_reads_as_a_line(task, text):
    """str(task) is the line kr run and kr shell print (a depth without rounding noise)."""
    assert str(task) == text


def test_the_operations_in_the_formats_order():
    """Each class carries the file's word for its operation."""
    assert TASK_OPS == ("establish-against", "insert", "move", "break")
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
