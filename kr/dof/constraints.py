"""Motion constraints on a body: the codes of paper Fig. 3 and the value that carries them.

Glossary: ``cv`` the constraint vector (unit, world frame, sign meaningless); ``point``
a point on the constraint's axis (for RP the point turned about, for TPRL a point of
the line rolled about); ``pitch`` a thread's translation per full turn; ``roll`` the
direction of the line a TPRL rolls about (unit, at right angles to ``cv``); ``tol`` a
:class:`~kr.geometry.tolerance.Tolerance`.

- :data:`CODES` -- every code, in a fixed order; :data:`CODE_MEANINGS` -- what each lets a
  body do (not what produced it).
- :data:`NAMED_DOF` -- the degrees of freedom each named code leaves.
- :class:`Constraint` -- one constraint, validated on construction; ``canonical``,
  ``same_as`` and ``to_json`` for comparing and printing.
- :data:`VECTOR_CODES`, :data:`AXIS_CODES`, :data:`POINT_CODES`, :data:`ROLL_CODES` --
  which codes take a vector, a point on an axis along it, a point at all, a roll.
- :class:`ConstraintError` -- a constraint that cannot be (unknown code, missing or zero
  vector, missing axis point or pitch, a roll not at right angles to the vector).

Codes beyond the paper: ``HEL`` (a thread: screw motion, the paper's functional
relation of section 3); the curved contacts of the paper's Fig. 1 (section 3: "a curved
convex surface against a plane keeps its rotation about its own axis"), which no code of
Fig. 3 describes: ``TPRP`` (a point contact, a sphere on a plane: translate in the plane
and turn about any axis through the sphere's centre, 5 freedoms), ``TPRL`` (a line
contact, a cylinder's side on a plane or on a parallel cylinder: translate in the plane,
turn about its normal and roll about the contact line, 4) and ``RP`` (a sphere seated in
a round hole's mouth: turn about any axis through its centre, 3); ``OTHER`` (a motion
space no code names, say translation in a plane without rotation; ``dof`` says how many
freedoms it leaves). ``UNRESOLVED`` is no motion space at all: the answer of a rule set
that could not reduce its constraints to one (the paper's nine rules have nothing for
TL or RL).

Each code is named for what it leaves, as the paper's are: TPRP is TPR plus RP (the
turns about a point), TPRL is TPR plus a roll about a line (RL).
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
    "POINT_CODES",
    "ROLL_CODES",
    "CURVED_CODES",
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
    "TPRP": "translate in the plane normal to CV and rotate about any axis through POINT",
    "TPRL": "translate in the plane normal to CV, rotate about CV, and roll about the line ROLL through POINT",
    "RP": "rotate about any axis through POINT only",
    "OTHER": "a motion space no code names; DOF says how many freedoms it leaves",
    "UNRESOLVED": "the rule set could not reduce the constraints to one",
}

#: Every code, in the order of paper Fig. 3, then the codes this project adds.
CODES: tuple[str, ...] = tuple(CODE_MEANINGS)

#: The degrees of freedom a named code leaves (OTHER carries its own; UNRESOLVED has none).
NAMED_DOF: dict[str, int] = {"FREE": 6, "TPR": 3, "TLR": 2, "TL": 1, "RL": 1, "FIX": 0, "STATIONARY": 0, "HEL": 1,
                             "TPRP": 5, "TPRL": 4, "RP": 3}

#: Codes that need a constraint vector.
VECTOR_CODES = frozenset({"TPR", "TLR", "TL", "RL", "HEL", "TPRP", "TPRL"})
#: Codes whose axis position matters, so that need a point on the axis along CV (any
#: point of it: TPRP's is the line through the sphere's centre along the plane's normal).
AXIS_CODES = frozenset({"TLR", "RL", "HEL", "TPRP"})
#: Codes that need a point: the axis codes, TPRL (a point of the line it rolls about; it
#: may move along that line and along CV) and RP (the point it turns about).
POINT_CODES = AXIS_CODES | {"TPRL", "RP"}
#: Codes that need a roll direction.
ROLL_CODES = frozenset({"TPRL"})
#: The codes of curved contacts (a sphere's or a cylinder's side against a plane, ...).
CURVED_CODES = ("TPRP", "TPRL", "RP")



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
    in for the named codes and must be given for ``OTHER``. ``roll`` (TPRL only) is the
    direction of the line rolled about, made exactly at right angles to ``cv``.

    Raises
    ------
    ConstraintError
        Unknown code; a vector missing, zero or given where the code takes none; a code
        with a point (:data:`POINT_CODES`) without one; HEL without a non-zero pitch;
        OTHER without ``dof``; TPRL without a roll at right angles to ``cv``, or a roll
        on another code.
    """

    code: str
    cv: Vec3 | None = None
    point: Vec3 | None = None
    pitch: float | None = None
    source: str | None = None
    dof: int | None = field(default=None, compare=True)
    roll: Vec3 | None = None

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
        if code in POINT_CODES:
            if self.point is None:
                what = "the point it turns about" if code == "RP" else "a point on its axis"
                raise ConstraintError(f"constraint {code}: expected {what}, got none")
            object.__setattr__(self, "point", _vector(self.point, "a point", code))
        elif self.point is not None:
            if code in VECTOR_CODES:
                raise ConstraintError(
                    f"constraint {code}: its axis position does not matter, so it takes no point, got {self.point!r}"
                )
            object.__setattr__(self, "point", _vector(self.point, "a point", code))
        if code in ROLL_CODES:
            object.__setattr__(self, "roll", _roll(self.roll, self.cv, code))
        elif self.roll is not None:
            raise ConstraintError(f"constraint {code}: only TPRL takes a roll direction, got {self.roll!r}")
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
        """The same constraint written one way: ``cv``'s (and ``roll``'s) first component
        beyond the angular tolerance positive, and ``point`` the one nearest the world origin
        among those naming the same motion (on the axis along ``cv``; for TPRL in the plane
        of its roll line and ``cv``), so that equal constraints print alike (values are not
        rounded)."""
        cv, point, roll = self.cv, self.point, self.roll
        if cv is not None:
            cv = _positive(cv, tol)
        if roll is not None:
            roll = _positive(roll, tol)
        if point is not None and cv is not None and self.code in AXIS_CODES:
            point = _off_line(point, cv)
        elif point is not None and cv is not None and roll is not None:
            across = _cross(cv, roll)  # the normal of the plane the roll line may move in
            t = point[0] * across[0] + point[1] * across[1] + point[2] * across[2]
            point = (t * across[0] + 0.0, t * across[1] + 0.0, t * across[2] + 0.0)
        if cv == self.cv and point == self.point and roll == self.roll:
            return self
        return Constraint(self.code, cv, point, self.pitch, self.source, self.dof, roll)

    def same_as(self, other: Constraint, tol: Tolerance = DEFAULT) -> bool:
        """Do both leave the same motion? ``cv`` and ``roll`` compared up to sign, points
        anywhere on the axis (a TPRL's in the plane of its roll line and ``cv``; an RP's
        within the linear tolerance), pitches within the linear tolerance; OTHER compares
        only its ``dof``."""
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
        if self.code in ROLL_CODES:
            if self.roll is None or other.roll is None or self.cv is None or self.point is None \
                    or other.point is None or not is_parallel(self.roll, other.roll, tol):
                return False
            across = _cross(self.cv, self.roll)
            offset = tuple(q - p for q, p in zip(other.point, self.point, strict=True))
            if abs(offset[0] * across[0] + offset[1] * across[1] + offset[2] * across[2]) > tol.linear:
                return False
        if self.code == "RP":
            if self.point is None or other.point is None or math.dist(self.point, other.point) > tol.linear:
                return False
        if self.code == "HEL":
            if self.pitch is None or other.pitch is None or abs(self.pitch - other.pitch) > tol.linear:
                return False
        return True

    def to_json(self) -> dict[str, Any]:
        """``{"code", "cv", "point"}``, plus ``"pitch"`` for HEL, ``"roll"`` for TPRL and ``"dof"`` for OTHER."""
        data: dict[str, Any] = {
            "code": self.code,
            "cv": list(self.cv) if self.cv is not None else None,
            "point": list(self.point) if self.point is not None else None,
        }
        if self.code == "HEL":
            data["pitch"] = self.pitch
        if self.code in ROLL_CODES:
            data["roll"] = list(self.roll) if self.roll is not None else None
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
            data.get("roll"),
        )

    def __str__(self) -> str:
        text = vector_text
        parts = [self.code]
        if self.cv is not None:
            parts.append(f"cv={text(self.cv)}")
        if self.point is not None:
            parts.append(f"point={text(self.point)}")
        if self.roll is not None:
            parts.append(f"roll={text(self.roll)}")
        if self.pitch is not None:
            parts.append(f"pitch={number_text(self.pitch)}")
        if self.code == "OTHER":
            parts.append(f"dof={self.dof}")
        return " ".join(parts)


def _cross(u: Vec3, v: Vec3) -> Vec3:
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


def _positive(v: Vec3, tol: Tolerance) -> Vec3:
    """``v`` or ``-v``, whichever has its first component beyond the angular tolerance positive."""
    first = next((c for c in v if abs(c) > tol.angular), 1.0)
    return (-v[0] + 0.0, -v[1] + 0.0, -v[2] + 0.0) if first < 0 else v


def _off_line(point: Vec3, a: Vec3) -> Vec3:
    """The point of the line through ``point`` along the unit ``a`` nearest the origin."""
    t = point[0] * a[0] + point[1] * a[1] + point[2] * a[2]
    return (point[0] - t * a[0] + 0.0, point[1] - t * a[1] + 0.0, point[2] - t * a[2] + 0.0)


def _roll(roll: Any, cv: Vec3 | None, code: str) -> Vec3:
    """A TPRL's roll direction, checked at right angles to ``cv`` and made exactly so, unit."""
    if roll is None or cv is None:
        raise ConstraintError(f"constraint {code}: expected the direction of the line it rolls about, got none")
    x, y, z = _vector(roll, "a roll direction", code)
    length = math.sqrt(x * x + y * y + z * z)
    if length <= DEFAULT.linear:
        raise ConstraintError(f"constraint {code}: expected a non-zero roll direction, got {roll!r}")
    x, y, z = x / length, y / length, z / length
    along = x * cv[0] + y * cv[1] + z * cv[2]
    if abs(along) > DEFAULT.angular:
        raise ConstraintError(f"constraint {code}: expected a roll direction at right angles to the constraint "
                              f"vector {vector_text(cv)}, got {vector_text((x, y, z))}")
    # Made exactly so through cross products (the difference would lose digits near cv).
    across = _cross(cv, (x, y, z))
    n = math.sqrt(across[0] ** 2 + across[1] ** 2 + across[2] ** 2)
    across = (across[0] / n, across[1] / n, across[2] / n)
    return _cross(across, cv)
