"""The ranges of the format's numbers (docs/format.md, "Numbers"): what each number field may hold.

Every number a file gives is finite and within the range of its kind, so that nothing
computed from a valid file overflows (a motion of 1e308 made the sweep's sample count
infinite), underflows (a size of 1e-320 made a step of nothing) or turns without end.
The ranges are wide, nine orders of magnitude either side of a file's unit, and checked
exactly: an integer too large for a float is refused, not converted.

- :class:`Range` -- the least and the most value of one kind, and how a message names it.
- :data:`LENGTH` -- sizes, radii, lengths, depths, extents, pitches: 1e-9 to 1e9.
- :data:`GAP` -- clearances and an insertion depth: 0 to 1e9.
- :data:`COORDINATE` -- positions and translations: -1e9 to 1e9.
- :data:`DIRECTION`, :data:`MATRIX_ENTRY` -- a direction's components, a matrix's entries:
  the same bounds.
- :data:`ANGLE` -- ``rpy``: a pose's angles, -360 to 360 degrees.
- :data:`ROTATION` -- a ``rotate`` angle, whose every turn is swept: up to 100 turns.
- :data:`TURNS` -- a screw's ``turns``: up to 100.
- :data:`LINEAR_TOLERANCE`, :data:`ANGULAR_TOLERANCE` -- the file's ``tolerance``.
- :data:`NAME_LENGTH` -- the longest object or feature name.
"""

from __future__ import annotations

from typing import NamedTuple

__all__ = ["Range", "LENGTH", "GAP", "COORDINATE", "DIRECTION", "MATRIX_ENTRY", "ANGLE", "ROTATION", "TURNS",
           "LINEAR_TOLERANCE", "ANGULAR_TOLERANCE", "NAME_LENGTH"]


class Range(NamedTuple):
    """The values one kind of number may take, ``least`` to ``most`` inclusive; ``text`` says so in a message."""

    least: float
    most: float
    text: str

    def holds(self, value: float) -> bool:
        """Is ``value`` (an int compared exactly, however large) within the range?"""
        return self.least <= value <= self.most


#: A size, radius, length, depth, extent or pitch, in the file's unit.
LENGTH = Range(1e-9, 1e9, "a length from 1e-9 to 1e9")
#: A clearance or an insertion depth: a length, or none.
GAP = Range(0.0, 1e9, "a length from 0 to 1e9")
#: A position or a translation (``xyz``, ``at``, ``about``).
COORDINATE = Range(-1e9, 1e9, "a coordinate from -1e9 to 1e9")
#: A component of a direction (``normal``, ``axis``, ``xdir``), normalised on load.
DIRECTION = Range(-1e9, 1e9, "a component from -1e9 to 1e9")
#: An entry of a pose's ``matrix`` (its rotation part must be orthonormal besides).
MATRIX_ENTRY = Range(-1e9, 1e9, "an entry from -1e9 to 1e9")
#: An angle of ``rpy``, degrees: one turn either way says every orientation.
ANGLE = Range(-360.0, 360.0, "an angle from -360 to 360 degrees")
#: A ``rotate`` angle, degrees: every turn is carried out and swept, so turns are bounded.
ROTATION = Range(-36000.0, 36000.0, "an angle from -36000 to 36000 degrees (100 turns)")
#: A screw's ``turns``.
TURNS = Range(-100.0, 100.0, "a number of turns from -100 to 100")
#: ``tolerance: linear``, in the file's unit.
LINEAR_TOLERANCE = Range(1e-12, 1e3, "a tolerance from 1e-12 to 1e3")
#: ``tolerance: angular``, degrees.
ANGULAR_TOLERANCE = Range(1e-9, 10.0, "a tolerance from 1e-9 to 10 degrees")

#: The longest object or feature name, in characters.
NAME_LENGTH = 128
