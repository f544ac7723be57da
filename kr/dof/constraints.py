"""Motion constraints on a body: the codes of paper Fig. 3 and the value that carries them.

Glossary: ``cv`` the constraint vector (unit, world frame, sign meaningless); ``point``
a point on the constraint's axis; ``pitch`` a thread's translation per full turn;
``tol`` a :class:`~kr.geometry.tolerance.Tolerance`.

- :data:`CODES` -- every code, in a fixed order; :data:`CODE_MEANINGS` -- what each lets a
  body do (not what produced it).
- :data:`NAMED_DOF` -- the degrees of freedom each named code leaves.
- :class:`Constraint` -- one constraint, validated on construction; ``canonical``,
  ``same_as`` and ``to_json`` for comparing and printing.
- :class:`ConstraintError` -- a constraint that cannot be (unknown code, missing or zero
  vector, missing axis point or pitch).

Two codes go beyond the paper: ``HEL`` (a thread: screw motion, the paper's functional
relation of section 3) and ``OTHER`` (a motion space no code names, say translation in a
plane without rotation; ``dof`` says how many freedoms it leaves). ``UNRESOLVED`` is no
motion space at all: the answer of a rule set that could not reduce its constraints to
one (the paper's nine rules have nothing for TL or RL).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from kr.errors import ConstraintError
from kr.geometry.formatting import number_text, vector_text
from kr.geometry.tolerance import DEFAULT, Tolerance, is_parallel, is_point_on_line

__all__ = [
    "CODES",
    "CODE_MEANINGS",
    "NAMED_DOF",
    "AXIS_CODES",
    "VECTOR_CODES",
    "Constraint",
    "ConstraintError",
    "Vec3",
]

Vec3 = tuple[float, float, float]

#: What each code lets a body do, and nothing about what produced it: one code comes from
#: different relations (an RL from a restricted fit, or from a plane against a plane and a
#: round fit along the plane's normal), so where an answer came from is said apart
#: (``kr dof`` names the relations).
CODE_MEANINGS: dict[str, str] = {
    "FREE": "unconstrained: any motion",
    "TPR": "translate in the plane normal to CV and rotate about CV",
    "TLR": "translate along and rotate about the axis CV through POINT",
    "TL": "translate along CV only",
    "RL": "rotate about the axis CV through POINT only",
    "FIX": "no motion alone, but it may move together with a neighbour",
    "STATIONARY": "never moves",
    "HEL": "screw about the axis CV through POINT, PITCH translation per full turn",
    "OTHER": "a motion space no code names; DOF says how many freedoms it leaves",
    "UNRESOLVED": "the rule set could not reduce the constraints to one",
}

#: Every code, in the order of paper Fig. 3, then the codes this project adds.
CODES: tuple[str, ...] = tuple(CODE_MEANINGS)

#: The degrees of freedom a named code leaves (OTHER carries its own; UNRESOLVED has none).
NAMED_DOF: dict[str, int] = {"FREE": 6, "TPR": 3, "TLR": 2, "TL": 1, "RL": 1, "FIX": 0, "STATIONARY": 0, "HEL": 1}

#: Codes that need a constraint vector.
VECTOR_CODES = frozenset({"TPR", "TLR", "TL", "RL", "HEL"})
#: Codes whose axis position matters, so that need a point on the axis.
AXIS_CODES = frozenset({"TLR", "RL", "HEL"})



def _vector(value: Any, what: str, code: str) -> Vec3:
    if type(value) is tuple and len(value) == 3:
        # The common case (world constraints, rule facts): three floats, checked without
        # a conversion per item; a constraint is made for every one a body has.
        x, y, z = value
        if type(x) is float and type(y) is float and type(z) is float:
            if x - x == 0.0 and y - y == 0.0 and z - z == 0.0:  # finite: inf - inf and nan are nan
                return value
            raise ConstraintError(f"constraint {code}: expected {what} of finite numbers, got {value!r}")
    try:
        x, y, z = (float(v) for v in value)
    except (TypeError, ValueError) as err:
        raise ConstraintError(f"constraint {code}: expected {what} of 3 numbers, got {value!r}") from err
    if not all(math.isfinite(v) for v in (x, y, z)):
        raise ConstraintError(f"constraint {code}: expected {what} of finite numbers, got {value!r}")
    return (x, y, z)


@dataclass(frozen=True)
class Constraint:
    """One motion constraint on a body, in the world frame (paper Fig. 3).

    ``cv`` is normalised on construction; ``point`` is any point on the axis (see
    :meth:`canonical` for the one nearest the origin); ``pitch`` is signed, positive for
    a right-handed thread; ``source`` names the relation it came from. ``dof`` is filled
    in for the named codes and must be given for ``OTHER``.

    Raises
    ------
    ConstraintError
        Unknown code; a vector missing, zero or given where the code takes none; an axis
        code without a point; HEL without a non-zero pitch; OTHER without ``dof``.
    """

    code: str
    cv: Vec3 | None = None
    point: Vec3 | None = None
    pitch: float | None = None
    source: str | None = None
    dof: int | None = field(default=None, compare=True)

    def __post_init__(self) -> None:
        code = self.code
        if code not in CODE_MEANINGS:
            raise ConstraintError(f"expected a constraint code among {', '.join(CODES)}, got {code!r}")
        if code in VECTOR_CODES:
            if self.cv is None:
                raise ConstraintError(f"constraint {code}: expected a constraint vector, got none")
            x, y, z = _vector(self.cv, "a constraint vector", code)
            length = math.sqrt(x * x + y * y + z * z)
            if length <= DEFAULT.linear:
                raise ConstraintError(f"constraint {code}: expected a non-zero constraint vector, got {self.cv!r}")
            object.__setattr__(self, "cv", (x / length, y / length, z / length))
        elif self.cv is not None and code != "OTHER":
            raise ConstraintError(f"constraint {code}: takes no constraint vector, got {self.cv!r}")
        elif self.cv is not None:
            object.__setattr__(self, "cv", _vector(self.cv, "a constraint vector", code))
        if code in AXIS_CODES:
            if self.point is None:
                raise ConstraintError(f"constraint {code}: expected a point on its axis, got none")
            object.__setattr__(self, "point", _vector(self.point, "a point", code))
        elif self.point is not None:
            if code in VECTOR_CODES:
                raise ConstraintError(
                    f"constraint {code}: its axis position does not matter, so it takes no point, got {self.point!r}"
                )
            object.__setattr__(self, "point", _vector(self.point, "a point", code))
        if code == "HEL":
            pitch = self.pitch
            if not isinstance(pitch, (int, float)) or isinstance(pitch, bool) or not math.isfinite(pitch):
                raise ConstraintError(f"constraint HEL: expected a pitch (translation per turn), got {pitch!r}")
            if abs(pitch) <= DEFAULT.linear:
                raise ConstraintError(f"constraint HEL: expected a non-zero pitch (a zero pitch is RL), got {pitch!r}")
            object.__setattr__(self, "pitch", float(pitch))
        elif self.pitch is not None:
            raise ConstraintError(f"constraint {code}: only HEL takes a pitch, got {self.pitch!r}")
        if code == "OTHER":
            if not isinstance(self.dof, int) or isinstance(self.dof, bool) or not 0 <= self.dof <= 6:
                raise ConstraintError(f"constraint OTHER: expected dof, a whole number 0..6, got {self.dof!r}")
        elif code in NAMED_DOF:
            if self.dof is not None and self.dof != NAMED_DOF[code]:
                raise ConstraintError(f"constraint {code}: leaves {NAMED_DOF[code]} freedoms, got dof={self.dof!r}")
            object.__setattr__(self, "dof", NAMED_DOF[code])
        elif self.dof is not None:
            raise ConstraintError(f"constraint {code}: has no dof, got {self.dof!r}")

    def canonical(self, tol: Tolerance = DEFAULT) -> Constraint:
        """The same constraint written one way: ``cv``'s first component beyond the
        angular tolerance positive and ``point`` the point of the axis nearest the world
        origin, so that equal constraints print alike (values are not rounded)."""
        cv, point = self.cv, self.point
        if cv is not None:
            first = next((c for c in cv if abs(c) > tol.angular), 1.0)
            if first < 0:
                cv = (-cv[0] + 0.0, -cv[1] + 0.0, -cv[2] + 0.0)
        if point is not None and cv is not None and self.code in AXIS_CODES:
            t = point[0] * cv[0] + point[1] * cv[1] + point[2] * cv[2]
            point = tuple(p - t * c + 0.0 for p, c in zip(point, cv, strict=True))  # type: ignore[assignment]
        if cv == self.cv and point == self.point:
            return self
        return Constraint(self.code, cv, point, self.pitch, self.source, self.dof)

    def same_as(self, other: Constraint, tol: Tolerance = DEFAULT) -> bool:
        """Do both leave the same motion? ``cv`` compared up to sign, points anywhere on
        the axis, pitches within the linear tolerance; OTHER compares only its ``dof``."""
        if self.code != other.code or self.dof != other.dof:
            return False
        if self.code in VECTOR_CODES:
            if self.cv is None or other.cv is None or not is_parallel(self.cv, other.cv, tol):
                return False
        if self.code in AXIS_CODES:
            if self.point is None or other.point is None or self.cv is None:
                return False
            if not is_point_on_line(other.point, self.point, self.cv, tol):
                return False
        if self.code == "HEL":
            if self.pitch is None or other.pitch is None or abs(self.pitch - other.pitch) > tol.linear:
                return False
        return True

    def to_json(self) -> dict[str, Any]:
        """``{"code", "cv", "point"}``, plus ``"pitch"`` for HEL and ``"dof"`` for OTHER."""
        data: dict[str, Any] = {
            "code": self.code,
            "cv": list(self.cv) if self.cv is not None else None,
            "point": list(self.point) if self.point is not None else None,
        }
        if self.code == "HEL":
            data["pitch"] = self.pitch
        if self.code == "OTHER":
            data["dof"] = self.dof
        return data

    @classmethod
    def from_json(cls, data: dict[str, Any], source: str | None = None) -> Constraint:
        """The constraint :meth:`to_json` printed (``source`` taken from the data if there)."""
        if not isinstance(data, dict) or "code" not in data:
            raise ConstraintError(f"expected a mapping with a code, got {data!r}")
        return cls(
            data["code"],
            data.get("cv"),
            data.get("point"),
            data.get("pitch"),
            data.get("source", source),
            data.get("dof") if data.get("code") == "OTHER" else None,
        )

    def __str__(self) -> str:
        text = vector_text
        parts = [self.code]
        if self.cv is not None:
            parts.append(f"cv={text(self.cv)}")
        if self.point is not None:
            parts.append(f"point={text(self.point)}")
        if self.pitch is not None:
            parts.append(f"pitch={number_text(self.pitch)}")
        if self.code == "OTHER":
            parts.append(f"dof={self.dof}")
        return " ".join(parts)
