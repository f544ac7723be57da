"""Numbers for people: the one formatter for printed and written numbers.

A computed pose or motion carries floating-point noise (``1.5e-17`` for zero,
``21.000000000000025`` for 21, ``89.99999999999999`` degrees). Shown to a person, or
written back into a user's file, such a number reads as a bug. Here a number is
replaced by the shortest decimal within a small distance of it; what that distance is
is the caller's choice (the file's tolerance for printing, :data:`~kr.geometry.tolerance.ROUNDING`
times the value's size for writing, where nothing measurable may be lost).

- :func:`rounded` -- the value with the fewest decimal places within ``within`` of ``x``.
- :func:`plain_number` -- a whole number as an ``int`` (YAML and JSON write ``21``, not ``21.0``).
- :func:`number_text` -- a number as short text (``21``, ``0.5``, ``1e+06``).
- :func:`vector_text` -- a vector as ``(0, 1, 0)``.
- :func:`measure_text` -- a measured quantity in a message: rounded within a tolerance,
  but to :data:`~kr.geometry.tolerance.MEASURE_DIGITS` significant digits at least.
- :func:`exact_text` -- a number that must read back exactly (URDF): the shortest
  round-trip text, only a value within rounding of zero written ``0``.
- :func:`noise_bound` -- the distance below which a number of this size is noise.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from kr.geometry.tolerance import MEASURE_DIGITS, ROUNDING

__all__ = ["rounded", "plain_number", "number_text", "vector_text", "measure_text", "exact_text", "noise_bound"]

# Decimal places tried before a value is kept as it is (a double has at most 17 digits).
_MAX_PLACES = 17
# Whole numbers below this are written without a point or an exponent; it is below
# 2 ** 53, so that every one of them is exact.
_WHOLE_LIMIT = 1.0e15


def noise_bound(x: float) -> float:
    """How far from ``x`` a value may be and still be the same number up to rounding noise."""
    return ROUNDING * max(1.0, abs(x))


def rounded(x: float, within: float | None = None) -> float:
    """The value with the fewest decimal places at most ``within`` from ``x``.

    ``within`` defaults to :func:`noise_bound` of ``x``. A value within it of zero is
    0.0 (never -0.0); infinities and NaN come back as they are; so does ``x`` when no
    shorter decimal is near enough.

    Example
    -------
    >>> rounded(21.000000000000025), rounded(1.5e-17), rounded(0.1 + 0.2)
    (21.0, 0.0, 0.3)
    """
    x = float(x)
    if not math.isfinite(x):
        return x
    bound = noise_bound(x) if within is None else float(within)
    if abs(x) <= bound:
        return 0.0
    for places in range(_MAX_PLACES):
        candidate = round(x, places)
        if abs(candidate - x) <= bound:
            return candidate + 0.0
    return x


def number_text(x: float, within: float | None = None) -> str:
    """A number as short text: rounded (see :func:`rounded`), whole numbers without a point.

    Example
    -------
    >>> number_text(89.99999999999999), number_text(-0.25), number_text(2.807e-14)
    ('90', '-0.25', '0')
    """
    return _text(rounded(x, within))


def plain_number(x: float) -> int | float:
    """``x`` as an ``int`` when it is a whole number (exactly, and below 1e15), else the float.

    What a number is written as in YAML and JSON: ``21``, not ``21.0``.
    """
    x = float(x)
    return int(x) if x.is_integer() and abs(x) < _WHOLE_LIMIT else x


def _text(value: float) -> str:
    return str(plain_number(value))


def vector_text(v: Iterable[float], within: float | None = None) -> str:
    """A vector for reading: ``(0, 1, 0)``, each component by :func:`number_text`."""
    return "(" + ", ".join(number_text(float(x), within) for x in v) + ")"


def measure_text(x: float, within: float = math.inf) -> str:
    """A measured quantity as text: rounded within ``within`` (a tolerance, say), and to
    :data:`~kr.geometry.tolerance.MEASURE_DIGITS` significant digits at least, so that a
    value just past the tolerance does not print as the tolerance.

    Example
    -------
    >>> measure_text(0.9289321881345, 1e-6), measure_text(1.4e-6, 1e-6), measure_text(0.0123456)
    ('0.928932', '1.4e-06', '0.0123')
    """
    x = float(x)
    if not math.isfinite(x) or x == 0.0:
        return _text(x)
    share = 10.0 ** -MEASURE_DIGITS
    return number_text(x, min(float(within), abs(x) * share))


def exact_text(x: float, zero: float = ROUNDING) -> str:
    """A number as text that reads back as the same double: the shortest round-trip
    decimal, a whole number without a point, and a value within ``zero`` of zero ``0``.

    Example
    -------
    >>> exact_text(0.1 + 0.2), exact_text(2.0), exact_text(-3e-17)
    ('0.30000000000000004', '2', '0')
    """
    x = float(x)
    if abs(x) <= zero:
        return "0"
    return _text(x)
