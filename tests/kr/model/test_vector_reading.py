"""A list of numbers read in one pass (the common case) is the vector read item by item."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from kr.model.numbers import COORDINATE, LENGTH
from kr.model.readers import Reader

item = (st.integers(min_value=-2 * 10**9, max_value=2 * 10**9) | st.floats(allow_nan=True, allow_infinity=True)
        | st.booleans() | st.sampled_from(["1e-5", "x", None, 0, -0.0, 1e9, 1e-9, 10**30]))


@given(st.lists(item, min_size=3, max_size=3), st.sampled_from([LENGTH, COORDINATE]))
def test_a_vector_is_read_as_its_items_are(values, allowed) -> None:
    fast, slow = Reader("f.yaml"), Reader("f.yaml")
    got = fast.vector(values, None, "v", allowed)
    items = [slow.number(v, None, f"v[{i}]", allowed) for i, v in enumerate(values)]
    if any(v is None for v in items):
        assert got is None and [str(p) for p in fast.problems] == [str(p) for p in slow.problems]
    else:
        assert not fast.problems and got is not None and got.dtype == np.float64
        assert got.tobytes() == np.array(items, dtype=np.float64).tobytes()
        assert all(math.isfinite(v) for v in got)
