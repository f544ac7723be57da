"""An assembly model written back as an assembly file (docs/format.md) that loads to an equal model.

- :func:`dump_assembly` -- the model as YAML text in the format's layout, ``format: 1`` first.
- :func:`write_assembly` -- the same, written to a file whole or not at all
  (:func:`kr.model.files.write_text_atomically`).
- :func:`task_to_yaml` -- a task in its file form; :func:`yaml_text` any such data as YAML text.
- :func:`pose_to_yaml` -- a computed pose in file form: ``{xyz, rpy}`` (degrees), or
  ``{matrix}`` should rpy not give the matrix back within the tolerance.

What the file wrote is written back as it wrote it: poses, motions and feature frames
in their written form (the model keeps it) whenever that form still gives the model's
matrix, and every number the file gave as given (whole numbers without a decimal point).
What was computed (the pose of a body that moved, a motion built in code) is written
with :func:`kr.geometry.formatting.rounded`: floating-point noise (``1.5e-17``,
``21.000000000000025``) is gone, nothing measurable is lost, and the file loads to a
model equal to the one written within its tolerance. A pose the solver is to find is
written as the file said it: ``pose: solve``, or the rough guess with ``rough: true``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from numpy.typing import ArrayLike

from kr.geometry.features import Feature, feature_frame
from kr.geometry.formatting import noise_bound, plain_number, rounded
from kr.geometry.gears import COUPLINGS
from kr.geometry.tolerance import DEFAULT, Tolerance
from kr.geometry.transforms import (
    axis_angle_point_from_transform,
    rpy_from_matrix,
    transform_from_xyz_rpy,
)
from kr.model.assembly import FORMAT_VERSIONS, SOLVE, AssemblyModel, ObjectModel, Relation
from kr.model.files import write_text_atomically
from kr.model.poses import Written, matrix_from_written
from kr.model.tasks import Break, EstablishAgainst, Insert, Move, Screw, Task

__all__ = ["dump_assembly", "write_assembly", "pose_to_yaml", "task_to_yaml", "yaml_text"]


class _Flow(dict):
    """A mapping written on one line (``{a: 1, b: [2, 3]}``), as the format's examples are."""


class _Dumper(yaml.SafeDumper):
    """The safe dumper, plus one-line mappings for :class:`_Flow`."""


_Dumper.add_representer(
    _Flow, lambda dumper, data: dumper.represent_mapping("tag:yaml.org,2002:map", data.items(), flow_style=True)
)


#: A number as the file gave it; whole numbers without a decimal point.
_n = plain_number


def _v(values: ArrayLike) -> list[float | int]:
    return [_n(x) for x in np.asarray(values, dtype=np.float64).ravel()]


def _r(x: float) -> float | int:
    """A computed number, its rounding noise dropped."""
    return _n(rounded(x))


def _rv(values: ArrayLike) -> list[float | int]:
    return [_r(x) for x in np.asarray(values, dtype=np.float64).ravel()]


def _is_close(a: np.ndarray, b: np.ndarray, tol: Tolerance) -> bool:
    """Are two rigid transforms the same within ``tol`` (rotation entries by the angular, translation by the linear)?"""
    return bool(np.max(np.abs(a[:3, :3] - b[:3, :3])) <= tol.angular
                and np.max(np.abs(a[:3, 3] - b[:3, 3])) <= tol.linear)


def _degrees_exact(rad: float) -> float | int:
    """Degrees that convert back to exactly ``rad``: the rounded value if it does, else nearby floats."""
    deg = float(np.degrees(rad))
    candidates = [rounded(deg), deg]
    lo = hi = deg
    for _ in range(4):
        lo, hi = float(np.nextafter(lo, -np.inf)), float(np.nextafter(hi, np.inf))
        candidates += [lo, hi]
    for c in candidates:
        if float(np.radians(c)) == rad:
            return _n(c)
    return _n(deg)


def pose_to_yaml(m: ArrayLike, tol: Tolerance = DEFAULT) -> dict[str, Any]:
    """A computed pose as the file writes it: ``{xyz, rpy}`` in degrees, zeros left out, noise rounded away.

    Should rpy not give ``m`` back within ``tol`` (it always does but for rounding at
    gimbal lock), ``{matrix}`` with its entries rounded.
    """
    m = np.asarray(m, dtype=np.float64)
    xyz = _rv(m[:3, 3])
    rpy = _rv(np.degrees(rpy_from_matrix(m)))
    if _is_close(transform_from_xyz_rpy(xyz, np.radians(rpy)), m, tol):
        out: dict[str, Any] = {}
        if any(xyz):
            out["xyz"] = xyz
        if any(rpy):
            out["rpy"] = rpy
        return out
    return {"matrix": [_rv(row) for row in m]}


def _as_written(m: np.ndarray, written: Written | None) -> dict[str, Any] | None:
    """The pose or motion in the form the file gave it, if that still gives exactly ``m``."""
    if written is None or not np.array_equal(matrix_from_written(written), m):
        return None
    out: dict[str, Any] = _Flow()
    for key, value in written.items():
        if key == "rotate":
            out[key] = _Flow({k: (_n(v) if k == "angle" else _v(v)) for k, v in value.items()})
        elif key == "matrix":
            out[key] = [_v(row) for row in value]
        else:
            out[key] = _v(value)
    return out


def _pose(m: np.ndarray, written: Written | None, tol: Tolerance) -> dict[str, Any]:
    """A pose as the file wrote it, else as :func:`pose_to_yaml` writes a computed one."""
    return _as_written(m, written) or _Flow(pose_to_yaml(m, tol))


def _motion(m: np.ndarray, written: Written | None, tol: Tolerance) -> dict[str, Any]:
    """A task's motion: as the file wrote it, else ``{xyz}`` or a ``rotate`` (rounded), else as a pose."""
    as_written = _as_written(m, written)
    if as_written is not None:
        return as_written
    screw = axis_angle_point_from_transform(m)
    angle = 0.0 if screw.axis is None else rounded(float(np.degrees(screw.angle)))
    if screw.axis is None or screw.point is None or angle == 0.0:
        by = _Flow(xyz=_rv(m[:3, 3]))
        back = transform_from_xyz_rpy(by["xyz"], np.zeros(3))
    else:
        by = _Flow(rotate=_Flow(axis=_rv(screw.axis), angle=_n(angle), about=_rv(screw.point)))
        if any(_rv(screw.translation)):
            by["xyz"] = _rv(screw.translation)
        back = matrix_from_written(by)
    return by if _is_close(back, m, tol) else _Flow(pose_to_yaml(m, tol))


def _feature(f: Feature, tol: Tolerance) -> dict[str, Any]:
    out: dict[str, Any] = _Flow(kind=f.kind)
    if f.source is not None:
        at, axis, xdir = _v(f.source[0]), _v(f.source[1]), None if f.source[2] is None else _v(f.source[2])
    else:  # made in code: computed numbers
        at, axis, xdir = _rv(f.origin), _rv(f.axis), _rv(f.xdir)
        if _is_close(feature_frame(at, axis), f.feature2body, tol):
            xdir = None
    out["at"] = at
    out["normal" if f.kind == "face" else "axis"] = axis
    if xdir is not None:
        out["xdir"] = xdir
    if f.kind == "face":
        if f.extent is not None:
            out["extent"] = [_n(2.0 * f.extent[0]), _n(2.0 * f.extent[1])]
        elif f.radius is not None:
            out["radius"] = _n(f.radius)
        return out
    if f.rect is not None:
        out["profile"] = _Flow(rect=_v(f.rect))
    elif f.radius is not None:
        out["radius"] = _n(f.radius)
    if f.kind == "hole":
        if f.depth is not None:
            out["depth"] = _n(f.depth)
        if f.through:
            out["through"] = True
    elif f.length is not None:
        out["length"] = _n(f.length)
    return out


def _joint_angle(rad: float) -> float | int:
    """A joint's turn in degrees: noise rounded away, unless only the exact degrees give ``rad`` back."""
    deg = rounded(float(np.degrees(rad)))
    return _n(deg) if float(np.radians(deg)) == rad else _degrees_exact(rad)


def _joint_bounds(bounds: tuple[float, float], turn: bool) -> list[float | int]:
    return [_degrees_exact(b) if turn else _n(b) for b in bounds]


def _joint(r: Relation) -> dict[str, Any]:
    """A joint's mapping: kind, bodies, the origin unless at the frame's, axis, pitch, limits, and its value now
    (left out at 0)."""
    j = r.joint
    if j is None:
        raise ValueError(f"expected a joint relation with its joint, got {r}")
    out: dict[str, Any] = _Flow(kind=j.kind, **({} if j.name is None else {"name": j.name}),
                                bodies=[r.first, r.second])
    if any(j.origin):
        out["origin"] = _v(j.origin)
    if j.axis is not None:
        out["axis"] = _v(j.axis)
    if j.pitch is not None:
        out["pitch"] = _n(j.pitch)
    # A turn without limits is written within one turn either way: the pose is the same, the zero is read again
    # from it on load, and whole turns piled up by a program would pass the format's bound on an angle.
    # The wrapped turn carries the rounding of the whole turns taken off: the degrees it rounds to, when they
    # are within that noise. (A turn within one turn is kept as it is: rounding it to 12 places in radians,
    # as this did, wrote 90 deg as 90.00000000000593.)
    turn = j.turn
    if j.turn_limits is None and abs(turn) > math.pi:
        turn = math.remainder(turn, 2.0 * math.pi)
        snapped = math.radians(rounded(math.degrees(turn), math.degrees(noise_bound(j.turn))))
        turn = snapped if abs(snapped - turn) <= noise_bound(j.turn) else turn
    if j.kind == "cylindrical":
        limits = {k: _joint_bounds(b, k == "turn") for k, b in (("turn", j.turn_limits), ("slide", j.slide_limits))
                  if b is not None}
        if limits:
            out["limits"] = _Flow(limits)
        values = {k: v for k, v in (("turn", _joint_angle(turn)), ("slide", _r(j.slide))) if v != 0}
        if values:
            out["value"] = _Flow(values)
        return {"joint": out}
    bounds = j.turn_limits if j.turns else j.slide_limits
    if bounds is not None:
        out["limits"] = _joint_bounds(bounds, j.turns)
    value = _joint_angle(turn) if j.turns else _r(j.slide)
    if value != 0:
        out["value"] = value
    return {"joint": out}


def _relation(r: Relation, model: AssemblyModel) -> dict[str, Any]:
    """A relation in its form; a fit as a mapping when it has more to say than its features."""
    if r.kind == "joint":
        return _joint(r)
    if r.kind in ("against", "attached"):
        return {r.kind: [r.first, r.second]}
    if r.kind in COUPLINGS:
        # A cylinder's side is written as the cylinder, the short form the format gives it.
        a, b = (ref.partition(".")[0] if model.feature(ref).surface == "cylinder" else ref
                for ref in (r.first, r.second))
        return {r.kind: _Flow(a=a, b=b, ratio=None if r.ratio is None else _n(r.ratio))}
    clearance = {} if r.clearance is None else {"clearance": _n(r.clearance)}
    if r.kind == "thread":
        return {"thread": _Flow(shaft=r.first, hole=r.second, pitch=None if r.pitch is None else _n(r.pitch),
                                **clearance)}
    kind = {"kind": "restricted"} if r.fit == "restricted" else {}
    if kind or clearance:
        return {"fit": _Flow(shaft=r.first, hole=r.second, **kind, **clearance)}
    return {"fit": [r.first, r.second]}


def task_to_yaml(t: Task, tol: Tolerance = DEFAULT) -> dict[str, Any]:
    """A task in its file form (``{"insert": {...}}``), as ``tasks:`` holds it."""
    return _task(t, tol)


def _task(t: Task, tol: Tolerance) -> dict[str, Any]:
    if isinstance(t, Move):
        spec: dict[str, Any] = _Flow(object=t.object)
        if t.with_:
            spec["with"] = list(t.with_)
        if t.by is not None:
            spec["by"] = _motion(t.by, t.written, tol)
        elif t.to is not None:
            spec["to"] = _pose(t.to, t.written, tol)
        return {"move": spec}
    if isinstance(t, Insert):
        if t.depth is None and t.moving == "shaft" and t.pitch is None and t.fit is None:
            return {"insert": [t.shaft, t.hole]}
        spec = _Flow(shaft=t.shaft, hole=t.hole)
        if t.depth is not None:
            spec["depth"] = _n(t.depth)
        if t.moving != "shaft":
            spec["moving"] = t.moving
        if t.pitch is not None:
            spec["pitch"] = _n(t.pitch)
        if t.fit is not None:
            spec["kind"] = t.fit
        return {"insert": spec}
    if isinstance(t, Screw):
        spec = _Flow(shaft=t.shaft, hole=t.hole, turns=_n(t.turns))
        if t.moving != "shaft":
            spec["moving"] = t.moving
        return {"screw": spec}
    if isinstance(t, (EstablishAgainst, Break)):
        return {t.op: [t.first, t.second]}
    raise TypeError(f"expected a Move, Insert, Screw, EstablishAgainst or Break task, got {type(t).__name__}")


def _object(model: AssemblyModel, obj: ObjectModel, listed: dict[str | None, list[Relation]]) -> dict[str, Any]:
    tol = model.tolerance
    out: dict[str, Any] = {}
    if obj.shape != "assembly":
        out["shape"] = obj.shape
    if obj.shape == "block" and obj.size is not None:
        out["size"] = _v(obj.size)
    elif obj.shape == "cylinder" and obj.radius is not None and obj.length is not None:
        out["radius"] = _n(obj.radius)
        out["length"] = _n(obj.length)
    elif obj.shape == "sphere" and obj.radius is not None:
        out["radius"] = _n(obj.radius)
    if obj.pose_state == "unknown":
        out["pose"] = SOLVE
    elif obj.pose_state == "rough":
        out["pose"] = _Flow(_pose(obj.body2parent, obj.pose_written, tol), rough=True)
    elif obj.pose_written is not None or not np.array_equal(obj.body2parent, np.eye(4)):
        out["pose"] = _pose(obj.body2parent, obj.pose_written, tol)
    if obj.stationary:
        out["stationary"] = True
    extra = {name: _feature(f, tol) for name, f in obj.features.items() if not f.builtin}
    if extra:
        out["features"] = extra
    if obj.shape != "assembly":
        return out if extra else _Flow(out)
    if obj.rigid != (obj.name not in {r.owner for r in model.relations}):
        out["rigid"] = obj.rigid  # not what its relations alone would say: state it
    out["parts"] = {p: _object(model, model.objects[p], listed) for p in obj.parts}
    if listed.get(obj.name):
        out["relations"] = [_relation(r, model) for r in listed[obj.name]]
    return out


def dump_assembly(model: AssemblyModel) -> str:
    """The model as assembly-file YAML; :func:`kr.model.loader.parse_assembly` gives it back equal.

    Each relation is written in the ``relations:`` list it was read from (``listed_in``;
    the file's own list when None); the default tolerance and a clearance of 0 are left
    out, as is an insert's or a screw's ``moving: shaft``.
    """
    listed: dict[str | None, list[Relation]] = {}
    for r in model.relations:
        listed.setdefault(r.listed_in if r.listed_in in model.objects else None, []).append(r)
    doc: dict[str, Any] = {"format": FORMAT_VERSIONS[-1], "assembly": model.name}
    if model.tolerance != DEFAULT:
        doc["tolerance"] = _Flow({"linear": _n(model.tolerance.linear),
                                  "angular": _degrees_exact(model.tolerance.angular)})
    if model.clearance != 0.0:
        doc["clearance"] = _n(model.clearance)
    doc["objects"] = {name: _object(model, model.objects[name], listed) for name in model.roots}
    if listed.get(None):
        doc["relations"] = [_relation(r, model) for r in listed[None]]
    if model.tasks:
        doc["tasks"] = [_task(t, model.tolerance) for t in model.tasks]
    return yaml_text(doc)


def yaml_text(data: Any) -> str:
    """Any data of plain values as YAML in the format's layout (tasks and poses on one line each)."""
    return yaml.dump(data, Dumper=_Dumper, sort_keys=False, default_flow_style=None, width=120, allow_unicode=True)


def write_assembly(model: AssemblyModel, path: str | Path) -> None:
    """Write the model to ``path`` as an assembly file, atomically: on failure (an
    :class:`OSError` naming ``path``) the old file is left as it was."""
    write_text_atomically(path, dump_assembly(model))
