"""The agenda: which activation fires next (conflict resolution), kept lazily.

An activation is a rule with one distinct fact per positive pattern. Under the default
strategy, :class:`SalienceRecency`, the order is exactly:

1. higher **salience** first;
2. then **recency**: the activation whose newest fact is newer fires first (each
   asserted or modified fact gets a time tag larger than all before it);
3. then the rule that comes **earlier in the set** (after ``extends``, the base set's
   rules in their order, then the set's own);
4. then the **pattern position** of that newest fact, earlier first;
5. then the other facts, compared in pattern order, **newer first**.

**Refraction**: a rule fires at most once for the same facts (a modified fact is a new
fact). An activation that a ``not:`` pattern blocked and a retraction then freed counts
as new as that retraction: it is dated by a tick of the clock at the retraction. A rule
with no positive pattern (only ``test:`` and ``not:``) is dated 0, older than any fact.

:class:`SalienceOrder` swaps points 2 and 3 (the set's order before recency, as in
rule systems that try rules top to bottom).

The agenda holds *entries*, not activations: a new fact, whose rules and pattern
positions are looked up only when it reaches the top, and whose activations are then
joined and produced in the order of points 3-5. So nothing is joined until it could
fire, and a fact retracted before its turn costs a skip.

Both strategies here have **levels**: ``level(salience, rank)`` groups the entries that
differ only in recency and then rank and position (the salience; salience and rule).
Every entry is newer than all pushed before it, so each level is a stack with the
newest on top, and the engine needs no heap. A strategy without ``level`` gets a heap
ordered by its ``key``, one entry per (rule, new fact).

- :class:`Strategy` -- the interface: ``key(salience, tag, rank, position)``, and
  optionally ``level(salience, rank)``.
- :class:`SalienceRecency`, :class:`SalienceOrder` -- the strategies; :data:`STRATEGIES`
  names them.
- :class:`Agenda` -- the strategy and the heap of entries ``[*key, activations, rule,
  anchor, positions]`` a strategy without levels uses.
"""

from __future__ import annotations

import heapq
from typing import Any, Protocol

__all__ = ["Strategy", "SalienceRecency", "SalienceOrder", "STRATEGIES", "Agenda"]

Key = tuple[int, int, int, int]


class Strategy(Protocol):
    """Orders agenda entries: the smaller key fires first.

    A strategy may also have ``level(salience, rank)``: a sortable key such that the
    entries of one level fire newest first, then by rank, then by position (see the
    module); the engine then keeps a stack per level instead of a heap.
    """

    name: str

    def key(self, salience: int, tag: int, rank: int, position: int) -> Key:
        """The sort key of an entry: ``tag`` the time tag of its newest fact, ``rank`` the rule's index."""
        ...


class SalienceRecency:
    """Salience, then recency, then rule order, then pattern position (see the module)."""

    name = "salience-recency"

    @staticmethod
    def key(salience: int, tag: int, rank: int, position: int) -> Key:
        return (-salience, -tag, rank, position)

    @staticmethod
    def level(salience: int, rank: int) -> tuple[int, ...]:
        """Entries of one salience differ only in recency, rank and position: one stack."""
        return (-salience,)


class SalienceOrder:
    """Salience, then rule order, then recency, then pattern position."""

    name = "salience-order"

    @staticmethod
    def key(salience: int, tag: int, rank: int, position: int) -> Key:
        return (-salience, rank, -tag, position)

    @staticmethod
    def level(salience: int, rank: int) -> tuple[int, ...]:
        """Entries of one rule differ only in recency and position: one stack per rule."""
        return (-salience, rank)


#: The strategies by name.
STRATEGIES: dict[str, Strategy] = {s.name: s for s in (SalienceRecency(), SalienceOrder())}


class Agenda:
    """Entries ordered by a strategy's key: ``[k0, k1, k2, k3, activations, rule, anchor, positions]``.

    ``activations`` is what the entry yields (the engine keeps its cursor there: the
    activations being produced and the triggers left to try); ``anchor`` is the new fact
    the entry is about, from the pattern ``positions`` (the key has the first), or None
    for an entry of freed activations. Keys never tie (a fact anchors a rule once; each
    retraction has its own tick), so the heap never compares the rest. The engine reads
    :attr:`heap` directly in its loop; a strategy with levels needs no heap.
    """

    def __init__(self, strategy: Strategy | None = None) -> None:
        self.strategy: Strategy = strategy or SalienceRecency()
        self.heap: list[list[Any]] = []

    def push(self, salience: int, tag: int, rank: int, position: int, activations: Any, rule: Any, anchor: Any) -> None:
        """Add an entry."""
        key = self.strategy.key(salience, tag, rank, position)
        heapq.heappush(self.heap, [*key, activations, rule, anchor, (position,)])

    def __len__(self) -> int:
        return len(self.heap)
