"""The steps of a task-level program (paper section 5): one class per operation.

- :class:`Task` -- the common base: ``op`` (the file's word for the operation) and
  ``mark`` (where the file wrote it); ``str(task)`` is a short line for people.
- :class:`EstablishAgainst` -- bring face ``first`` against face ``second``
  (``first``'s body moves).
- :class:`Insert` -- put ``shaft`` into ``hole``, to ``depth`` or as deep as both allow.
- :class:`Move` -- move ``object`` ``by`` a world-frame motion (new body2world =
  by @ old) or ``to`` a world pose; exactly one of the two. With ``with_`` (the
  file's ``with:``), those objects move with it as one rigid body, and nothing else.
- :class:`Screw` -- turn along an existing thread: ``turns`` whole or part turns of the
  helix, ``moving`` the side that turns (as for insert).
- :class:`Break` -- remove the relation between two features or two objects.
- :data:`TASK_CLASSES`, :data:`TASK_OPS` -- the operations, in the format's order.

The drivers (:mod:`kr.motion.drivers`) dispatch on these classes; the task reader
(:mod:`kr.model.task_reader`) builds them; the writer writes each back in its form.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from kr.geometry.formatting import number_text
from kr.model.poses import Written
from kr.model.values import ValueEq, frozen_array

__all__ = ["Task", "EstablishAgainst", "Insert", "INSERT_SIDES", "Move", "Screw", "Break", "TASK_CLASSES", "TASK_OPS"]


@dataclass(frozen=True, eq=False)
class Task(ValueEq):
    """One step of the task-level program; each operation is a subclass with its own fields."""

    op: ClassVar[str] = ""
    mark: Any = field(default=None, compare=False, kw_only=True)


@dataclass(frozen=True, eq=False)
class EstablishAgainst(Task):
    """Bring face ``first`` (its body moves) against face ``second``; both ``OBJECT.FEATURE``."""

    op: ClassVar[str] = "establish-against"
    first: str
    second: str

    def __str__(self) -> str:
        return f"establish {self.first} against {self.second}"


#: Which side of an insert or a screw moves.
INSERT_SIDES = ("shaft", "hole")


def _check_side(moving: str) -> None:
    if moving not in INSERT_SIDES:
        raise ValueError(f"expected moving to be one of {', '.join(INSERT_SIDES)}, got {moving!r}")


@dataclass(frozen=True, eq=False)
class Insert(Task):
    """Put ``shaft`` into ``hole`` (both ``OBJECT.FEATURE``), to ``depth`` (None: as deep as both allow).

    ``moving`` says which side goes onto the other: ``"shaft"`` (the shaft's body moves,
    the default) or ``"hole"`` (the hole's body goes onto the shaft: a nut, a gear, a hub).
    ``pitch`` (positive) makes the relation a thread of that pitch instead of a fit: a nut
    started on its bolt, to be screwed on. ``fit`` is the kind of fit made (None: as the
    profiles say, key or circular; ``"restricted"``: a circular fit that may not turn).
    """

    op: ClassVar[str] = "insert"
    shaft: str
    hole: str
    depth: float | None = None
    moving: str = "shaft"
    pitch: float | None = None
    fit: str | None = None

    def __post_init__(self) -> None:
        _check_side(self.moving)
        if self.pitch is not None and not self.pitch > 0:
            raise ValueError(f"expected a positive pitch, got {self.pitch!r}")
        if self.fit is not None and self.pitch is not None:
            raise ValueError("expected a fit kind or a pitch, not both: a thread has no fit kind")

    def __str__(self) -> str:
        depth = "" if self.depth is None else f" to depth {number_text(self.depth)}"
        thread = "" if self.pitch is None else f" on a thread of pitch {number_text(self.pitch)}"
        onto = f" (the {self.moving} moves)" if self.moving != "shaft" else ""
        return f"insert {self.shaft} into {self.hole}{depth}{thread}{onto}"


@dataclass(frozen=True, eq=False)
class Move(Task):
    """Move ``object`` ``by`` a world motion (new body2world = by @ old) or ``to`` a world pose.

    Exactly one of ``by`` and ``to`` is given (``ValueError`` otherwise). ``written``
    keeps it as the file wrote it, so that writing the file back keeps the user's form.
    ``with_`` (the file's ``with:``) names objects that move with ``object`` as one
    rigid body, keeping their poses relative to it (``to`` is ``object``'s destination):
    a subassembly taken out whole goes back whole, no subset of it sliding alone. They
    are distinct and none is ``object`` (``ValueError`` otherwise); none (the default)
    is a plain move.
    """

    op: ClassVar[str] = "move"
    object: str
    by: np.ndarray | None = None
    to: np.ndarray | None = None
    written: Written | None = field(default=None, compare=False)
    with_: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if (self.by is None) == (self.to is None):
            raise ValueError(f"expected exactly one of 'by' and 'to' in move {self.object}, "
                             f"got {'neither' if self.by is None else 'both'}")
        for name in ("by", "to"):
            if getattr(self, name) is not None:
                object.__setattr__(self, name, frozen_array(getattr(self, name)))
        with_ = tuple(self.with_)
        if self.object in with_ or len(set(with_)) != len(with_):
            raise ValueError(f"expected the objects moving with {self.object} to be distinct others, "
                             f"got {', '.join(with_)}")
        object.__setattr__(self, "with_", with_)

    def __str__(self) -> str:
        return f"move {self.object}" + (f" with {', '.join(self.with_)}" if self.with_ else "")


@dataclass(frozen=True, eq=False)
class Screw(Task):
    """Turn ``shaft`` (its body, or with ``moving="hole"`` the hole's) ``turns`` turns along its thread in ``hole``.

    Threads are right-hand: a positive number of turns advances the moving side onto the
    other (the shaft deeper into the hole, or the hole's body further onto the shaft),
    turning positively (right-hand rule) about its direction of advance; negative turns
    undo it. ``turns * pitch`` is the travel along the axis; every turn is kept.
    """

    op: ClassVar[str] = "screw"
    shaft: str
    hole: str
    turns: float
    moving: str = "shaft"

    def __post_init__(self) -> None:
        _check_side(self.moving)

    def __str__(self) -> str:
        onto = f" (the {self.moving} turns)" if self.moving != "shaft" else ""
        unit = "turn" if abs(self.turns) == 1.0 else "turns"
        return f"screw {self.shaft} into {self.hole} {number_text(self.turns)} {unit}{onto}"


@dataclass(frozen=True, eq=False)
class Break(Task):
    """Remove the relation between ``first`` and ``second``: two features, or two objects (attached)."""

    op: ClassVar[str] = "break"
    first: str
    second: str

    def __str__(self) -> str:
        return f"break {self.first} and {self.second}"


#: The task classes in the format's order of operations.
TASK_CLASSES: tuple[type[Task], ...] = (EstablishAgainst, Insert, Move, Break, Screw)
#: The file's words for the operations.
TASK_OPS: tuple[str, ...] = tuple(cls.op for cls in TASK_CLASSES)
