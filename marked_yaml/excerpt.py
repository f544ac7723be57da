"""Values quoted in error messages, cut short: a message names what is wrong, it does not copy it.

A file may hold a string of a megabyte, a key as long, or an integer of thousands of
digits; an error line that repeated it whole would bury the message. Both loaders (the
assembly files of ``kr`` and the rule sets of ``rules``) quote values through here.

- :func:`excerpt` -- ``repr(value)``, or its first characters, an ellipsis and how long
  the whole is: ``'xxxxxxxx…' (200000 characters)``, ``12345678…(4400 digits)``.
- :func:`shorten` -- a text (not a value) cut the same way, for messages from elsewhere.
- :data:`EXCERPT` -- how many characters of a value are quoted.
"""

from __future__ import annotations

from typing import Any

__all__ = ["excerpt", "shorten", "EXCERPT"]

#: How many characters of a value a message quotes before it cuts.
EXCERPT = 60

#: Integers with more digits than this are not turned into text whole (Python refuses past 4300).
_DIGITS = 1000


def excerpt(value: Any, limit: int = EXCERPT) -> str:
    """``repr(value)`` when short, else its start, ``…`` and the length of the whole.

    Example
    -------
    >>> excerpt("B1")
    "'B1'"
    >>> excerpt("x" * 100, 8)
    "'xxxxxxxx…' (100 characters)"
    >>> excerpt(2**200, 8)
    '16069380…(61 digits)'
    """
    if isinstance(value, str):
        if len(value) <= limit:
            return repr(value)
        return f"{repr(value[:limit])[:-1]}…{repr(value[:limit])[-1]} ({len(value)} characters)"
    if isinstance(value, int) and not isinstance(value, bool):
        if value.bit_length() > _DIGITS * 3.33:  # str() of such an int is slow, or refused
            return f"an integer of about {int(value.bit_length() / 3.3219)} digits"
        text = str(value)
        digits = len(text.lstrip("-"))
        return text if len(text) <= limit else f"{text[:limit]}…({digits} digits)"
    return shorten(repr(value), limit)


def shorten(text: str, limit: int = EXCERPT) -> str:
    """``text`` when at most ``limit`` characters, else its start, ``…`` and its length."""
    return text if len(text) <= limit else f"{text[:limit]}… ({len(text)} characters)"
