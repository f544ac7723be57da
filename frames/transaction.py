"""Transactions: an undo log with nested savepoints.

- :class:`UndoLog` -- every change to a network's frames, slots, facets and graph is
  recorded as the closure that undoes it. ``begin`` opens a (possibly nested) level and
  returns its savepoint; ``rollback`` undoes back to a savepoint, newest change first;
  ``end`` closes a level, and the log is dropped when the outermost level closes.
- :class:`Transaction` -- the context manager behind ``Network.transaction()``: any
  exception inside rolls back what was done inside, and is re-raised.

Undoing in reverse order puts the network back through exactly the states it passed,
so derived data (graph edges, inverse links) needs no special care: each was changed
by a logged step of its own.
"""

from __future__ import annotations

from collections.abc import Callable
from types import TracebackType

__all__ = ["UndoLog", "Transaction"]


class UndoLog:
    """Closures that undo changes, newest last; recording happens only inside a level."""

    __slots__ = ("_undo", "_depth", "_undoing", "on_rollback")

    def __init__(self, on_rollback: Callable[[], None] | None = None) -> None:
        self._undo: list[Callable[[], None]] = []
        self._depth = 0
        self._undoing = False
        #: Called after any rollback (the network drops its caches).
        self.on_rollback = on_rollback

    @property
    def depth(self) -> int:
        """How many transactions are open."""
        return self._depth

    def record(self, undo: Callable[[], None]) -> None:
        """Remember how to undo the change just made."""
        if self._depth and not self._undoing:
            self._undo.append(undo)

    def begin(self) -> int:
        """Open a level; return its savepoint."""
        self._depth += 1
        return len(self._undo)

    def end(self) -> None:
        """Close a level; the outermost one forgets the log (the changes stand)."""
        self._depth -= 1
        if self._depth == 0:
            self._undo.clear()

    def rollback(self, savepoint: int) -> None:
        """Undo every change recorded since ``savepoint``, newest first."""
        undo = self._undo
        self._undoing = True
        try:
            while len(undo) > savepoint:
                undo.pop()()
        finally:
            self._undoing = False
            if self.on_rollback is not None:
                self.on_rollback()


class Transaction:
    """``with network.transaction():`` -- all or nothing; nestable; re-raises."""

    __slots__ = ("_log", "_savepoint")

    def __init__(self, log: UndoLog) -> None:
        self._log = log
        self._savepoint = -1

    def __enter__(self) -> Transaction:
        self._savepoint = self._log.begin()
        return self

    def __exit__(
        self,
        kind: type[BaseException] | None,
        err: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        try:
            if err is not None:
                self._log.rollback(self._savepoint)
        finally:
            self._log.end()
