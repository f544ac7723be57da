"""The one timer the benchmarks share: the best wall time of a few runs.

The best, not the mean: on a shared machine the other work only ever adds time, so the
least of a few runs is the closest to what the code itself costs.
"""

from __future__ import annotations

import time
from collections.abc import Callable


def best_of(run: Callable[[], object], repeat: int = 3) -> float:
    """The least wall time, in seconds, of ``repeat`` runs of ``run`` (at least one)."""
    best = float("inf")
    for _ in range(max(1, repeat)):
        start = time.perf_counter()
        run()
        best = min(best, time.perf_counter() - start)
    return best
