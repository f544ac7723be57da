"""Errors raised by the frame system.

Every class derives from :class:`FrameError`. ``str(err)`` is one problem per line; the
place is the frame and slot (``B1.colour``) or, for data being loaded, its path in the
data (``frames.B1.slots.colour.value[0]``), or ``FILE:LINE:COL`` where a file is known.
Where a built-in exception has the same meaning the class subclasses it too, so an
unknown frame is also a ``KeyError`` -- but ``str()`` is the plain message, never the
quoted form ``KeyError`` would give.

- :class:`FrameError` -- base class.
- :class:`UnknownFrameError`, :class:`UnknownSlotError`, :class:`UnknownDemonError` --
  a name that is not there (also ``KeyError``).
- :class:`DuplicateNameError` -- a frame or demon name already taken.
- :class:`InvalidValueError` -- a value, name or facet that is not acceptable.
- :class:`AkoCycleError`, :class:`InheritanceOrderError` -- ``ako`` links that would
  form a cycle, or that admit no consistent inheritance order.
- :class:`RequireError` -- a put refused by a ``require`` predicate.
- :class:`DemonError`, :class:`DemonRecursionError` -- a demon that raised, demons
  calling demons too deep.
- :class:`FrameInUseError` -- deleting a frame other frames are a kind of.
- :class:`ValueCountError` -- ``get1`` on a slot without exactly one value.
- :class:`DataError` -- serialised data that is malformed.
- :class:`NetworkBusyError` -- a change asked of a network while a bulk load is open.
"""

from __future__ import annotations

__all__ = [
    "FrameError",
    "UnknownFrameError",
    "UnknownSlotError",
    "UnknownDemonError",
    "DuplicateNameError",
    "InvalidValueError",
    "AkoCycleError",
    "InheritanceOrderError",
    "RequireError",
    "DemonError",
    "DemonRecursionError",
    "FrameInUseError",
    "ValueCountError",
    "DataError",
    "NetworkBusyError",
]


class FrameError(Exception):
    """Base class of the frame system's errors; ``str()`` is one problem per line."""

    def __str__(self) -> str:
        # KeyError would show repr(message); the CLI wants the plain text.
        return "\n".join(str(arg) for arg in self.args)


class UnknownFrameError(FrameError, KeyError):
    """Raised when a frame name is used that no frame of the network has."""


class UnknownSlotError(FrameError, KeyError):
    """Raised when a slot is read or removed that neither the frame nor its kinds know."""


class UnknownDemonError(FrameError, KeyError):
    """Raised when a facet names a demon the registry does not hold."""


class DuplicateNameError(FrameError, ValueError):
    """Raised when a frame or a demon is defined under a name already taken."""


class InvalidValueError(FrameError, ValueError):
    """Raised for a value that is not plain data, a bad name, an unknown facet, a slot
    declared to hold frames given a non-frame, or an ``ako`` to a non-generic frame."""


class AkoCycleError(FrameError, ValueError):
    """Raised when an ``ako`` link would make a frame a kind of itself."""


class InheritanceOrderError(FrameError, ValueError):
    """Raised when ``ako`` links admit no C3 linearisation (inconsistent precedence)."""


class RequireError(FrameError, ValueError):
    """Raised when a ``require`` predicate refuses a value; the put is not made."""


class DemonError(FrameError):
    """Raised when a demon raises something other than a :class:`FrameError`; chained."""


class DemonRecursionError(FrameError, RecursionError):
    """Raised when demons fire demons deeper than the network's limit."""


class FrameInUseError(FrameError, ValueError):
    """Raised when deleting a frame that other frames are still a kind of."""


class ValueCountError(FrameError, LookupError):
    """Raised by ``get1`` when a slot has no value (and no fallback) or several."""


class DataError(FrameError, ValueError):
    """Raised when serialised network data is malformed; one line per problem."""


class NetworkBusyError(FrameError, RuntimeError):
    """Raised when a change is asked of a network while a bulk load is open, or a bulk
    load is begun inside a transaction: neither could be undone with the other."""
