"""Tests of rules.agenda: the conflict-resolution keys and the heap."""

from __future__ import annotations

from rules.agenda import STRATEGIES, Agenda, SalienceOrder, SalienceRecency


def test_salience_recency_key():
    """Higher salience, then the newer tag, then the earlier rule, then the earlier position."""
    key = SalienceRecency.key
    entries = [(0, 5, 0, 0), (10, 1, 3, 0), (0, 9, 2, 1), (0, 9, 2, 0), (0, 9, 1, 1)]
    assert sorted(entries, key=lambda e: key(*e)) == [(10, 1, 3, 0), (0, 9, 1, 1), (0, 9, 2, 0), (0, 9, 2, 1), (0, 5, 0, 0)]


def test_salience_order_key():
    """SalienceOrder: salience, then the rule, then recency."""
    key = SalienceOrder.key
    entries = [(0, 9, 2, 0), (0, 1, 1, 0), (5, 0, 9, 0)]
    assert sorted(entries, key=lambda e: key(*e)) == [(5, 0, 9, 0), (0, 1, 1, 0), (0, 9, 2, 0)]


def test_registry():
    """Strategies are found by name."""
    assert set(STRATEGIES) == {"salience-recency", "salience-order"}
    assert isinstance(STRATEGIES["salience-order"], SalienceOrder)


def test_agenda_heap_order():
    """The heap's top is the entry that fires first under the agenda's strategy."""
    agenda = Agenda()
    agenda.push(0, 3, 0, 0, None, "r", "old")
    agenda.push(0, 7, 1, 0, None, "r", "new")
    agenda.push(-1, 99, 0, 0, None, "r", "low")
    assert agenda.heap[0][6] == "new" and len(agenda) == 3
    assert Agenda(SalienceOrder()).strategy.name == "salience-order"
