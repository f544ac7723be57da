"""The value readers of the assembly format: each checks one value and collects what is wrong.

- :class:`Reader` -- one input's readers: :meth:`~Reader.mapping` (allowed and
  required keys), :meth:`~Reader.number`, :meth:`~Reader.vector`, :meth:`~Reader.flag`,
  :meth:`~Reader.name`, :meth:`~Reader.title`, :meth:`~Reader.pair`,
  :meth:`~Reader.matrix`, :meth:`~Reader.pose`, :meth:`~Reader.object_pose` (a pose
  that may be ``rough: true``, or ``solve``), :meth:`~Reader.motion` (a pose or a
  ``rotate``), :meth:`~Reader.tolerance`. A reader that fails records a
  :class:`~kr.errors.Problem` at the value's mark and returns None; its caller goes on,
  so that one pass finds every problem (the loader raises them all at the end).
- :class:`WrittenPose` -- a pose or motion read: its matrix and its written form.
- :class:`ObjectPose` -- an object's pose read: the pose (None when unknown), its state
  (:data:`~kr.model.assembly.POSE_STATES`) and where the state was said.
- :func:`got` -- how a wrong value is named in "expected X, got Y" (a long one cut short).

Numbers: YAML 1.1 reads ``1e-5`` (no dot) as text; it is taken as the number meant.
Each is read against the :class:`~kr.model.numbers.Range` of its kind, exactly (an
integer too large for a float is refused, not converted). Angles are degrees in the
file and radians in what is returned.
"""

from __future__ import annotations

import math
import re
from typing import Any, NamedTuple

import numpy as np

from kr.errors import Problem
from kr.geometry.formatting import plain_number
from kr.geometry.tolerance import DEFAULT, Tolerance
from kr.geometry.transforms import check_transform, unit_direction
from kr.model.assembly import NAME_PATTERN, SOLVE
from kr.model.numbers import (
    ANGLE,
    ANGULAR_TOLERANCE,
    COORDINATE,
    DIRECTION,
    LINEAR_TOLERANCE,
    MATRIX_ENTRY,
    NAME_LENGTH,
    ROTATION,
    Range,
)
from kr.model.poses import Written, matrix_from_written
from marked_yaml.excerpt import excerpt
from marked_yaml.reader import mark_of

__all__ = ["Reader", "WrittenPose", "ObjectPose", "got", "got_keys", "POSE_KEYS", "OBJECT_POSE_KEYS",
           "MOTION_KEYS"]

#: The keys of a pose, of an object's pose (which may be a rough guess), and of a motion
#: (a pose or a rotation about an axis).
POSE_KEYS = ("xyz", "rpy", "matrix")
OBJECT_POSE_KEYS = (*POSE_KEYS, "rough")
MOTION_KEYS = (*POSE_KEYS, "rotate")

#: YAML 1.1 reads ``1e-5`` (no dot) as text; it is taken as the number the user meant.
_EXPONENT_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)[eE][-+]?\d+\Z")


class WrittenPose(NamedTuple):
    """A pose or motion read from a file: the 4x4 ``matrix`` and the ``written`` form it came from."""

    matrix: np.ndarray
    written: Written


class ObjectPose(NamedTuple):
    """An object's ``pose:`` read: the ``pose`` (None for ``solve``), its ``state`` (given,
    rough or unknown) and ``state_mark``, where the state was said (the ``solve``, the
    ``rough: true``; None when given)."""

    pose: WrittenPose | None
    state: str
    state_mark: Any = None


def got(value: Any) -> str:
    """A wrong value as the "got" of a message: ``a mapping``, ``the string 'x'``, ``3``; cut when long."""
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return f"a list of {len(value)} items"
    if value is None:
        return "nothing"
    if isinstance(value, str):
        return f"the string {excerpt(value)}"
    if isinstance(value, float) and math.isfinite(value):
        return repr(plain_number(value))  # 1e9 is read as 1000000000.0: say 1000000000
    return excerpt(value)


def got_keys(mapping: dict[Any, Any], most: int = 5) -> str:
    """The keys of a wrong mapping, for a message: ``keys ['a', 'b']``, at most ``most`` of them, each cut short."""
    keys = [excerpt(k) for k in list(mapping)[:most]]
    more = f" and {len(mapping) - most} more" if len(mapping) > most else ""
    return f"keys [{', '.join(keys)}]{more}"


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _numeric(value: Any) -> Any:
    if isinstance(value, str) and len(value) < 400 and _EXPONENT_NUMBER.match(value):
        return float(value)
    return value


class Reader:
    """The readers of one input (``file`` names it), checking against ``tol``; ``problems`` collects.

    A value without a mark (data not read from YAML text) is placed at ``file``.
    """

    def __init__(self, file: str, tol: Tolerance = DEFAULT) -> None:
        self.file = file
        self.tol = tol
        self.problems: list[Problem] = []

    def problem(self, mark: Any, message: str, kind: type[Problem] = Problem) -> None:
        """Record that something is wrong at ``mark`` (a problem of class ``kind``)."""
        self.problems.append(kind(self.file if mark is None else mark, message))

    # -- containers ----------------------------------------------------------------

    def mapping(self, value: Any, mark: Any, where: str, allowed: tuple[str, ...],
                required: tuple[str, ...] = ()) -> dict[str, Any] | None:
        """``value`` if it is a mapping; each unknown and each missing key is a problem."""
        if not isinstance(value, dict):
            self.problem(mark, f"expected {where} to be a mapping, got {got(value)}")
            return None
        for key in value:
            if key not in allowed:
                self.problem(mark_of(value, key, of_key=True),
                             f"unknown key {excerpt(key)} in {where} (allowed: {', '.join(allowed)})")
        for key in required:
            if key not in value:
                self.problem(mark_of(value) or mark, f"missing key {key!r} in {where}")
        return value

    def pair(self, value: Any, mark: Any, what: str) -> list[Any] | None:
        """``value`` if it is a list of two items (names, checked by the caller)."""
        if not isinstance(value, list) or len(value) != 2:
            self.problem(mark, f"expected {what} to be a list of 2 names, got {got(value)}")
            return None
        return value

    # -- scalars -------------------------------------------------------------------

    def number(self, value: Any, mark: Any, what: str, allowed: Range) -> float | None:
        """A finite number within ``allowed`` as a float.

        A number at or below 0 where only positive ones are allowed is "expected X to be
        positive", below 0 where 0 is allowed "at least 0"; any other outside the range
        names the range.
        """
        value = _numeric(value)
        if not _is_number(value) or (isinstance(value, float) and not math.isfinite(value)):
            self.problem(mark, f"expected {what} to be a number, got {got(value)}")
            return None
        if allowed.least > 0 and value <= 0:
            self.problem(mark, f"expected {what} to be positive, got {got(value)}")
            return None
        if allowed.least == 0 and value < 0:
            self.problem(mark, f"expected {what} to be at least 0, got {got(value)}")
            return None
        if not allowed.holds(value):
            self.problem(mark, f"expected {what} to be {allowed.text}, got {got(value)}")
            return None
        return float(value)

    def vector(self, value: Any, mark: Any, what: str, allowed: Range, n: int = 3) -> np.ndarray | None:
        """A list of ``n`` numbers within ``allowed`` as a float64 array; each wrong item is its own problem."""
        if not isinstance(value, list) or len(value) != n:
            self.problem(mark, f"expected {what} to be a list of {n} numbers, got {got(value)}")
            return None
        # The common case in one pass: every item an int or a float within the range (a
        # nan, an infinity, a bool, a string is read item by item below, with its message).
        least, most = allowed.least, allowed.most
        for v in value:
            kind = type(v)
            if not ((kind is float or kind is int) and least <= v <= most):
                break
        else:
            return np.array([float(v) for v in value], dtype=np.float64)
        items = [self.number(v, mark_of(value, i), f"{what}[{i}]", allowed) for i, v in enumerate(value)]
        numbers = [v for v in items if v is not None]
        if len(numbers) != n:
            return None
        return np.array(numbers, dtype=np.float64)

    def flag(self, value: Any, mark: Any, what: str) -> bool | None:
        """``true`` or ``false``."""
        if not isinstance(value, bool):
            self.problem(mark, f"expected {what} to be true or false, got {got(value)}")
            return None
        return value

    def name(self, value: Any, mark: Any, what: str) -> str | None:
        """An object or feature name: letters, digits, ``_`` and ``-``, at most
        :data:`~kr.model.numbers.NAME_LENGTH` of them (a whole number is taken as text)."""
        if _is_number(value) and isinstance(value, int) and value.bit_length() < 512:
            value = str(value)
        if not isinstance(value, str) or not NAME_PATTERN.match(value):
            self.problem(mark, f"expected {what} of letters, digits, '_' and '-', got {got(value)}")
            return None
        if len(value) > NAME_LENGTH:
            self.problem(mark, f"expected {what} of at most {NAME_LENGTH} characters, got {got(value)}")
            return None
        return value

    def title(self, value: Any, mark: Any) -> str | None:
        """The assembly's name: any non-empty text (a number is taken as text)."""
        if _is_number(value):
            value = str(value)
        if not isinstance(value, str) or not value.strip():
            self.problem(mark, f"expected the assembly name to be a non-empty string, got {got(value)}")
            return None
        return value

    # -- poses and motions ------------------------------------------------------------

    def matrix(self, value: Any, mark: Any, what: str) -> np.ndarray | None:
        """4 rows of 4 numbers making a rigid transform (within the tolerance)."""
        if not isinstance(value, list) or len(value) != 4:
            self.problem(mark, f"expected {what} to be 4 rows of 4 numbers, got {got(value)}")
            return None
        rows = [self.vector(row, mark_of(value, i), f"{what} row {i + 1}", MATRIX_ENTRY, 4)
                for i, row in enumerate(value)]
        good = [r for r in rows if r is not None]
        if len(good) != 4:
            return None
        try:
            return check_transform(np.vstack(good), self.tol)
        except ValueError as err:
            self.problem(mark, f"{what}: {err}")
            return None

    def pose(self, value: Any, mark: Any, where: str) -> WrittenPose | None:
        """A pose ``{xyz, rpy}`` (degrees, either left out) or ``{matrix}``."""
        spec = self.mapping(value, mark, where, POSE_KEYS)
        return None if spec is None else self._pose_of(spec, mark, where)

    def object_pose(self, value: Any, mark: Any, where: str) -> ObjectPose | None:
        """An object's pose: :meth:`pose` with ``rough: true|false`` besides, or ``solve`` (unknown)."""
        if isinstance(value, str) and value == SOLVE:
            return ObjectPose(None, "unknown", mark)
        if not isinstance(value, dict):
            self.problem(mark, f"expected {where} to be a pose mapping or {SOLVE!r}, got {got(value)}")
            return None
        spec = self.mapping(value, mark, where, OBJECT_POSE_KEYS)
        if spec is None:
            return None
        rough = self.flag(spec["rough"], mark_of(spec, "rough"), f"rough of {where}") if "rough" in spec else False
        pose = self._pose_of(spec, mark, where)
        if pose is None or rough is None:
            return None
        return ObjectPose(pose, "rough", mark_of(spec, "rough")) if rough else ObjectPose(pose, "given")

    def _pose_of(self, spec: dict[str, Any], mark: Any, where: str) -> WrittenPose | None:
        """The pose of a mapping whose keys were checked already."""
        if "matrix" in spec:
            if "xyz" in spec or "rpy" in spec:
                self.problem(mark, f"expected either 'matrix' or 'xyz'/'rpy' in {where}, got both")
                return None
            m = self.matrix(spec["matrix"], mark_of(spec, "matrix"), f"the matrix of {where}")
            if m is None:
                return None
            return WrittenPose(m, {"matrix": tuple(tuple(float(v) for v in row) for row in spec["matrix"])})
        xyz = self.vector(spec["xyz"], mark_of(spec, "xyz"), f"{where} xyz", COORDINATE) \
            if "xyz" in spec else np.zeros(3)
        rpy = self.vector(spec["rpy"], mark_of(spec, "rpy"), f"{where} rpy", ANGLE) if "rpy" in spec else np.zeros(3)
        if xyz is None or rpy is None:
            return None
        written = {k: tuple(v.tolist()) for k, v in (("xyz", xyz), ("rpy", rpy)) if k in spec}
        return WrittenPose(matrix_from_written(written), written)

    def motion(self, value: Any, mark: Any, where: str = "the motion ('by')") -> WrittenPose | None:
        """A world motion: a pose (the motion from the origin), or ``{rotate: {axis, angle, about}, xyz}``."""
        spec = self.mapping(value, mark, where, MOTION_KEYS)
        if spec is None:
            return None
        if "rotate" not in spec:
            return self._pose_of(spec, mark, where)
        if "rpy" in spec or "matrix" in spec:
            self.problem(mark, f"expected 'rotate' or 'rpy'/'matrix' in {where}, got both")
            return None
        rot = self.mapping(spec["rotate"], mark_of(spec, "rotate"), "rotate", ("axis", "angle", "about"),
                           ("axis", "angle"))
        if rot is None or "axis" not in rot or "angle" not in rot:
            return None
        axis = self.vector(rot["axis"], mark_of(rot, "axis"), "the rotation axis", DIRECTION)
        angle = self.number(rot["angle"], mark_of(rot, "angle"), "the rotation angle (degrees)", ROTATION)
        about = self.vector(rot["about"], mark_of(rot, "about"), "the point 'about'", COORDINATE) \
            if "about" in rot else np.zeros(3)
        xyz = self.vector(spec["xyz"], mark_of(spec, "xyz"), "the motion xyz", COORDINATE) \
            if "xyz" in spec else np.zeros(3)
        if axis is None or angle is None or about is None or xyz is None:
            return None
        try:
            unit_direction(axis, self.tol)
        except ValueError as err:
            self.problem(mark_of(rot, "axis"), f"the rotation axis: {err}")
            return None
        rotate: dict[str, Any] = {"axis": tuple(axis.tolist()), "angle": float(angle)}
        if "about" in rot:
            rotate["about"] = tuple(about.tolist())
        written: dict[str, Any] = {"rotate": rotate}
        if "xyz" in spec:
            written["xyz"] = tuple(xyz.tolist())
        return WrittenPose(matrix_from_written(written), written)

    # -- the tolerance ------------------------------------------------------------------

    def tolerance(self, value: Any, mark: Any) -> Tolerance | None:
        """``{linear, angular}`` (angular in degrees), either left out for the default."""
        tol = self.mapping(value, mark, "tolerance", ("linear", "angular"))
        if tol is None:
            return None
        linear = self.number(tol["linear"], mark_of(tol, "linear"), "tolerance linear", LINEAR_TOLERANCE) \
            if "linear" in tol else DEFAULT.linear
        angular = self.number(tol["angular"], mark_of(tol, "angular"), "tolerance angular (degrees)",
                              ANGULAR_TOLERANCE) if "angular" in tol else None
        if linear is None or (angular is None and "angular" in tol):
            return None
        return Tolerance(linear, DEFAULT.angular if angular is None else float(np.radians(angular)))

