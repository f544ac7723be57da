"""Tests of kr.geometry.formatting: the one number formatter."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from kr.geometry.formatting import exact_text, measure_text, number_text, rounded, vector_text


@pytest.mark.parametrize(
    ("x", "within", "expected"),
    [
        (21.000000000000025, None, "21"),
        (1.5e-17, None, "0"),
        (0.1 + 0.2, None, "0.3"),
        (-0.0, None, "0"),
        (0.9289321881345, 1e-6, "0.928932"),
        (12.3449, 0.005, "12.34"),
        (-0.001, 0.005, "0"),
        (math.inf, None, "inf"),
    ],
    ids=["noise", "tiny", "sum", "negative-zero", "tolerance", "hundredth", "no-negative-zero", "inf"],
)
def test_number_text(x: float, within: float | None, expected: str) -> None:
    """Short text within the distance asked, whole numbers without a point, never -0."""
    assert number_text(x, within) == expected


def test_vector_text() -> None:
    """A vector reads as (0, 1, 0)."""
    assert vector_text((1e-17, 1.0000000000000002, -0.5)) == "(0, 1, -0.5)"


@pytest.mark.parametrize(
    ("x", "within", "expected"),
    [
        (1.4e-6, 1e-6, "1.4e-06"),  # rounded to the tolerance it would read as the tolerance
        (0.9289321881345, 1e-6, "0.928932"),
        (0.5, 1e-6, "0.5"),
        (180.00000000001, 5.7e-5, "180"),
        (0.0123456, math.inf, "0.0123"),
        (0.0, 1e-6, "0"),
        (math.nan, 1e-6, "nan"),
    ],
    ids=["just-past", "tolerance", "plain", "degrees", "no-tolerance", "zero", "nan"],
)
def test_measure_text_keeps_two_significant_digits(x: float, within: float, expected: str) -> None:
    """A measurement is rounded within the tolerance but keeps two significant digits at least."""
    assert measure_text(x, within) == expected


@given(st.floats(allow_nan=False, allow_infinity=False).filter(lambda v: abs(v) > 1e-12))
def test_exact_text_reads_back_as_the_same_number(x: float) -> None:
    """URDF numbers must be exact: the text reads back as the very same double."""
    assert float(exact_text(x)) == x


def test_exact_text_writes_rounding_noise_about_zero_as_0() -> None:
    """Only a value within rounding of zero changes: it is written 0 (no -0, no 1e-17)."""
    assert [exact_text(x) for x in (-0.0, 3e-17, -1e-13, 2.0, 0.1 + 0.2)] == ["0", "0", "0", "2", "0.30000000000000004"]
    assert exact_text(1e15) == "1000000000000000.0" and exact_text(1e9) == "1000000000"


def test_rounded_keeps_a_value_no_shorter_decimal_is_near() -> None:
    """Within 0, a value comes back as it is."""
    assert rounded(1 / 3, 0.0) == 1 / 3
