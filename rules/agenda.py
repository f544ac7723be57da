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

The agenda holds *entries*, not activations: one per (rule, pattern position, new
fact), keyed by points 1-4, whose activations are joined only when the entry reaches
the top, and are then produced in the order of point 5. So nothing is joined until it
could fire, and a retracted fact costs a skip.

- :class:`Strategy` -- the interface: ``key(salience, tag, rank, position)``.
- :class:`SalienceRecency`, :class:`SalienceOrder` -- the strategies; :data:`STRATEGIES`
  names them.
- :class:`Agenda` -- a heap of entries ``[*key, activations, rule, anchor, positions]``.
"""

from __future__ import annotations

import heapq
from typing import Any, Protocol

__all__ = ["Strategy", "SalienceRecency", "SalienceOrder", "STRATEGIES", "Agenda"]

Key = tuple[int, int, int, int]


class Strategy(Protocol):
    """Orders agenda entries: the smaller key fires first."""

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


class SalienceOrder:
    """Salience, then rule order, then recency, then pattern position."""

    name = "salience-order"

    @staticmethod
    def key(salience: int, tag: int, rank: int, position: int) -> Key:
        return (-salience, rank, -tag, position)


#: The strategies by name.
STRATEGIES: dict[str, Strategy] = {s.name: s for s in (SalienceRecency(), SalienceOrder())}


class Agenda:
    """Entries ordered by a strategy's key: ``[k0, k1, k2, k3, activations, rule, anchor, positions]``.

    ``activations`` is an iterator, made when the entry first reaches the top if it
    is None; ``anchor`` is the new fact the entry is about, at the pattern ``positions``
    in increasing order (the key has the first; the others would come right after it,
    so they share the entry), or None for an entry of freed activations. Keys never tie
    (a fact anchors a rule's pattern once; each retraction has its own tick), so the
    heap never compares the rest. The engine reads :attr:`heap` directly in its loop.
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
