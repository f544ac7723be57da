"""Numbers for people: the one formatter for printed and written numbers.

A computed pose or motion carries floating-point noise (``1.5e-17`` for zero,
``21.000000000000025`` for 21, ``89.99999999999999`` degrees). Shown to a person, or
written back into a user's file, such a number reads as a bug. Here a number is
replaced by the shortest decimal within a small distance of it; what that distance is
is the caller's choice (the file's tolerance for printing, :data:`~kr.geometry.tolerance.ROUNDING`
times the value's size for writing, where nothing measurable may be lost).

- :func:`rounded` -- the value with the fewest decimal places within ``within`` of ``x``.
- :func:`number_text` -- a number as short text (``21``, ``0.5``, ``1e+06``).
- :func:`vector_text` -- a vector as ``(0, 1, 0)``.
- :func:`noise_bound` -- the distance below which a number of this size is noise.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from kr.geometry.tolerance import ROUNDING

__all__ = ["rounded", "number_text", "vector_text", "noise_bound"]

_MAX_PLACES = 17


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
    value = rounded(x, within)
    if value.is_integer() and abs(value) < 1e15:
        return str(int(value))
    return repr(value)


def vector_text(v: Iterable[float], within: float | None = None) -> str:
    """A vector for reading: ``(0, 1, 0)``, each component by :func:`number_text`."""
    return "(" + ", ".join(number_text(float(x), within) for x in v) + ")"
