"""What the benchmarks share: the best time of a few runs (wall or CPU), and a run in a child.

The best, not the mean: on a shared machine the other work only ever adds time, so the
least of a few runs is the closest to what the code itself costs.

- :func:`best_of` -- the least time of ``repeat`` runs.
- :func:`in_child` -- one measurement in a fresh interpreter (its own peak memory, no
  state left by the sizes before), its result the child's last line, as JSON.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from collections.abc import Callable
from typing import Any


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


def in_child(module: str, *args: str) -> Any:
    """``python -m MODULE ARGS...`` in a fresh interpreter; the JSON of the last line it prints."""
    done = subprocess.run([sys.executable, "-m", module, *args], check=True, capture_output=True, text=True)
    return json.loads(done.stdout.splitlines()[-1])
