"""Tests of frames.transaction: the undo log, savepoints and the context manager."""

from __future__ import annotations

import pytest

from frames.transaction import Transaction, UndoLog


def test_rollback_undoes_newest_first() -> None:
    """Undo closures run in reverse order back to the savepoint."""
    state: list[int] = []
    log = UndoLog()
    mark = log.begin()
    for i in range(3):
        state.append(i)
        log.record(state.pop)
    log.rollback(mark)
    log.end()
    assert state == []


def test_nothing_recorded_outside_a_level() -> None:
    """Outside any transaction nothing is remembered, and the outer end forgets all."""
    calls: list[str] = []
    log = UndoLog()
    log.record(lambda: calls.append("x"))
    mark = log.begin()
    log.record(lambda: calls.append("y"))
    log.end()
    log.rollback(mark)
    assert calls == [] and log.depth == 0


def test_nested_savepoints() -> None:
    """An inner rollback undoes only the inner changes."""
    state = {"a": 0, "b": 0}
    log = UndoLog()

    def change(key: str) -> None:
        old = state[key]
        state[key] = old + 1
        log.record(lambda: state.__setitem__(key, old))

    outer = log.begin()
    change("a")
    inner = log.begin()
    change("b")
    log.rollback(inner)
    log.end()
    assert state == {"a": 1, "b": 0}
    log.rollback(outer)
    log.end()
    assert state == {"a": 0, "b": 0}


def test_on_rollback_called() -> None:
    """The owner hears of every rollback (to drop caches)."""
    heard: list[bool] = []
    log = UndoLog(lambda: heard.append(True))
    log.rollback(log.begin())
    log.end()
    assert heard == [True]


def test_transaction_context_rolls_back_and_reraises() -> None:
    """An exception inside the block undoes the block and propagates."""
    state = [1]
    log = UndoLog()
    with pytest.raises(RuntimeError, match="inside"):
        with Transaction(log):
            state.append(2)
            log.record(state.pop)
            raise RuntimeError("inside")
    assert state == [1] and log.depth == 0


def test_transaction_context_commits() -> None:
    """Without an exception the changes stand."""
    state = [1]
    log = UndoLog()
    with Transaction(log):
        state.append(2)
        log.record(state.pop)
    assert state == [1, 2]


def test_rollback_listeners_are_told() -> None:
    """A rollback restores values without demons, so listeners are called after it."""
    from frames import Network

    net = Network()
    net.generic("thing", slots={"s": {}})
    net.instance("x", ("thing",))
    told = []
    net.on_rollback(lambda: told.append(net.get("x", "s")))
    try:
        with net.transaction():
            net.put("x", "s", 1)
            raise RuntimeError("undo")
    except RuntimeError:
        pass
    assert told == [()]
    net.put("x", "s", 2)
    assert told == [()]  # no rollback, no call


def test_a_dropped_network_is_freed_without_a_full_collection() -> None:
    """The network and its undo log make no reference cycle: dropped, it is freed at once."""
    import gc
    import weakref

    from frames import Network

    was_enabled = gc.isenabled()
    gc.disable()
    try:
        net = Network()
        net.generic("thing")
        with net.transaction():
            net.instance("x", ako=["thing"])
            net.put("x", "size", 3)
        gone = weakref.ref(net)
        del net
        assert gone() is None
    finally:
        if was_enabled:
            gc.enable()
