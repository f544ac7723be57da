"""Transactions: an undo log with nested savepoints.

- :class:`UndoLog` -- every change to a network's frames, slots, facets and graph is
  recorded as the closure that undoes it. ``begin`` opens a (possibly nested) level and
  returns its savepoint; ``rollback`` undoes back to a savepoint, newest change first;
  ``end`` closes a level, and the log is dropped when the outermost level closes.
- :class:`Transaction` -- the context manager behind ``Network.transaction()``: any
  exception inside rolls back what was done inside, and is re-raised.

A log can be *held* (:meth:`UndoLog.hold`): while a bulk load writes the network
without recording, no level may begin, so that no change is made that a rollback
would have to undo across the load.

Undoing in reverse order puts the network back through exactly the states it passed,
so derived data (graph edges, inverse links) needs no special care: each was changed
by a logged step of its own.
"""

from __future__ import annotations

import inspect
import weakref
from collections.abc import Callable
from types import TracebackType

from frames.errors import NetworkBusyError

__all__ = ["UndoLog", "Transaction"]


class UndoLog:
    """Closures that undo changes, newest last; recording happens only inside a level."""

    __slots__ = ("_undo", "_depth", "_undoing", "_on_rollback", "_held")

    def __init__(self, on_rollback: Callable[[], None] | None = None) -> None:
        self._undo: list[Callable[[], None]] = []
        self._depth = 0
        self._undoing = False
        self._held: str | None = None
        self.on_rollback = on_rollback

    @property
    def on_rollback(self) -> Callable[[], None] | None:
        """Called after any rollback (the network drops its caches); None once its owner is gone."""
        ref = self._on_rollback
        return ref() if isinstance(ref, weakref.WeakMethod) else ref

    @on_rollback.setter
    def on_rollback(self, callback: Callable[[], None] | None) -> None:
        # A bound method is held weakly: the network owns its log, and a strong reference
        # back would make a cycle that keeps a dropped network until a full collection.
        self._on_rollback = weakref.WeakMethod(callback) if inspect.ismethod(callback) else callback

    @property
    def depth(self) -> int:
        """How many transactions are open."""
        return self._depth

    def record(self, undo: Callable[[], None]) -> None:
        """Remember how to undo the change just made."""
        if self._depth and not self._undoing:
            self._undo.append(undo)

    def begin(self) -> int:
        """Open a level; return its savepoint. Refused while the log is held."""
        if self._held is not None:
            raise NetworkBusyError(self._held)
        self._depth += 1
        return len(self._undo)

    def hold(self, reason: str) -> None:
        """Refuse every :meth:`begin` until :meth:`release`, the refusal saying ``reason``.

        Raises :class:`NetworkBusyError` inside a level or a hold: what was done there
        could not be undone with what the hold is for.
        """
        if self._held is not None:
            raise NetworkBusyError(self._held)
        if self._depth:
            raise NetworkBusyError(f"expected no open transaction, got {self._depth}")
        self._held = reason

    def release(self) -> None:
        """End a :meth:`hold`."""
        self._held = None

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
            callback = self.on_rollback
            if callback is not None:
                callback()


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
