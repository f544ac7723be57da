"""The one timer the benchmarks share: the best time of a few runs (wall or CPU).

The best, not the mean: on a shared machine the other work only ever adds time, so the
least of a few runs is the closest to what the code itself costs.
"""

from __future__ import annotations

import time
from collections.abc import Callable


def best_of(run: Callable[[], object], repeat: int = 3, clock: Callable[[], float] = time.perf_counter) -> float:
    """The least time, in seconds, of ``repeat`` runs of ``run`` (at least one), by ``clock``.

    Wall time by default; ``clock=time.process_time`` for CPU time, which other work on a
    shared machine disturbs less (the loads of ``kb_bench`` take minutes at 100,000 bodies).
    """
    best = float("inf")
    for _ in range(max(1, repeat)):
        start = clock()
        run()
        best = min(best, clock() - start)
    return best
