"""Errors raised by the assembly knowledge base.

Every class derives from :class:`KRError`. The CLI reports any of them as bad input
(exit status 2): ``str(err)`` is one problem per line, each of the form
``FILE:LINE:COL: what is wrong`` where the place is known.
"""

from __future__ import annotations

__all__ = ["KRError"]


class KRError(Exception):
    """Base class of the knowledge base's errors."""
