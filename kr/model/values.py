"""Frozen model values that compare by value, numpy arrays included.

- :class:`ValueEq` -- field-wise ``==`` for frozen dataclasses: arrays compare by value
  (``np.array_equal``), fields declared with ``compare=False`` (marks, written forms)
  are left out; instances are unhashable, as arrays are.
- :func:`frozen_array` -- a read-only float64 copy, so that a model's matrices cannot be
  changed behind its back.
"""

from __future__ import annotations

from dataclasses import fields
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["ValueEq", "frozen_array"]


class ValueEq:
    """Field-wise equality where numpy arrays compare by value; fields with compare=False skipped."""

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        for f in fields(self):  # type: ignore[arg-type]
            if not f.compare:
                continue
            a, b = getattr(self, f.name), getattr(other, f.name)
            if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
                if a is None or b is None or not np.array_equal(a, b):
                    return False
            elif a != b:
                return False
        return True

    __hash__ = None  # type: ignore[assignment]


def frozen_array(a: ArrayLike | Any) -> np.ndarray:
    """``a`` as a float64 array that cannot be written to."""
    arr = np.array(a, dtype=np.float64)
    arr.setflags(write=False)
    return arr
