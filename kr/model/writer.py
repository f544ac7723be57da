"""An assembly model written back as an assembly file (YAML) that loads to an equal model.

- :func:`dump_assembly` -- the model as YAML text in the format spec's layout.
- :func:`write_assembly` -- the same, written to a file.
- :func:`pose_to_yaml` -- a pose as ``{xyz, rpy}`` (degrees) when that reproduces the
  matrix bit for bit, else as ``{matrix}``: readable where exact, exact always.

Poses, motions and feature frames loaded from a file are written back in the form the
file gave them (the model keeps it) whenever that form still gives the model's matrix.

Whole numbers are written without a decimal point; every other float is written with
``repr`` precision, so nothing is lost on the way back.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import yaml

from kr.geometry.features import Feature, feature_frame
from kr.geometry.tolerance import DEFAULT
from kr.geometry.transforms import (
    axis_angle_point_from_transform,
    rpy_from_matrix,
    transform_from_axis_angle_point,
    transform_from_xyz_rpy,
)
from kr.model.assembly_file import AssemblyModel, ObjectModel, Relation, Task, matrix_from_written

__all__ = ["dump_assembly", "write_assembly", "pose_to_yaml"]


class _Flow(dict):
    """A mapping written on one line (``{a: 1, b: [2, 3]}``), as the spec's examples are."""


class _Dumper(yaml.SafeDumper):
    """The safe dumper, plus one-line mappings for :class:`_Flow`."""


_Dumper.add_representer(
    _Flow, lambda dumper, data: dumper.represent_mapping("tag:yaml.org,2002:map", data.items(), flow_style=True)
)


def _n(x: float) -> float | int:
    x = float(x)
    return int(x) if x.is_integer() and abs(x) < 1e15 else x


def _v(values: Any) -> list[float | int]:
    return [_n(x) for x in np.asarray(values, dtype=np.float64).ravel()]


def _degrees_exact(rad: float) -> float | int:
    """Degrees that convert back to exactly ``rad``: the rounded value if it does, else nearby floats."""
    deg = float(np.degrees(rad))
    candidates = [round(deg, 9), round(deg, 12), deg]
    lo = hi = deg
    for _ in range(4):
        lo, hi = float(np.nextafter(lo, -np.inf)), float(np.nextafter(hi, np.inf))
        candidates += [lo, hi]
    for c in candidates:
        if float(np.radians(c)) == rad:
            return _n(c)
    return _n(deg)


def pose_to_yaml(m: np.ndarray) -> dict[str, Any]:
    """A pose mapping that loads back to exactly ``m``: ``{xyz, rpy}`` if exact, else ``{matrix}``."""
    m = np.asarray(m, dtype=np.float64)
    xyz = m[:3, 3]
    rpy = np.degrees(rpy_from_matrix(m))
    for candidate in (np.round(rpy, 9), np.round(rpy, 12), rpy):
        if np.array_equal(transform_from_xyz_rpy(xyz, np.radians(candidate)), m):
            out: dict[str, Any] = {}
            if np.any(xyz != 0.0):
                out["xyz"] = _v(xyz)
            if np.any(candidate != 0.0):
                out["rpy"] = _v(candidate + 0.0)
            return out
    return {"matrix": [_v(row) for row in m]}


def _as_written(m: np.ndarray, written: Any) -> dict[str, Any] | None:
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


def _pose(m: np.ndarray, written: Any = None) -> dict[str, Any]:
    """A pose as the file wrote it, else the readable-if-exact form of :func:`pose_to_yaml`."""
    return _as_written(m, written) or _Flow(pose_to_yaml(m))


def _motion(m: np.ndarray, written: Any = None) -> dict[str, Any]:
    """A task's motion: as the file wrote it, else as a pose or a ``rotate`` if exact, else a matrix."""
    as_written = _as_written(m, written)
    if as_written is not None:
        return as_written
    out = pose_to_yaml(m)
    if "matrix" not in out:
        return _Flow(out)
    screw = axis_angle_point_from_transform(m)
    if screw.axis is not None:
        rotate = {"axis": _v(screw.axis), "angle": _degrees_exact(screw.angle), "about": _v(screw.point)}
        back = transform_from_axis_angle_point(
            screw.axis, float(np.radians(rotate["angle"])), screw.point, screw.translation)
        if np.array_equal(back, m):
            by = _Flow(rotate=_Flow(rotate))
            if np.any(screw.translation != 0.0):
                by["xyz"] = _v(screw.translation)
            return by
    return out


def _feature(f: Feature) -> dict[str, Any]:
    out: dict[str, Any] = _Flow(kind=f.kind)
    if f.source is not None:
        at, axis, xdir = f.source
    else:
        at, axis, xdir = f.origin, f.axis, f.xdir
        if np.array_equal(feature_frame(at, axis), f.feature2body):
            xdir = None
    out["at"] = _v(at)
    out["normal" if f.kind == "face" else "axis"] = _v(axis)
    if xdir is not None:
        out["xdir"] = _v(xdir)
    if f.kind == "face":
        if f.extent is not None:
            out["extent"] = [_n(2.0 * f.extent[0]), _n(2.0 * f.extent[1])]
        elif f.radius is not None:
            out["radius"] = _n(f.radius)
        return out
    if f.rect is not None:
        out["profile"] = _Flow(rect=_v(f.rect))
    else:
        out["radius"] = _n(f.radius)
    if f.kind == "hole":
        if f.depth is not None:
            out["depth"] = _n(f.depth)
        if f.through:
            out["through"] = True
    else:
        out["length"] = _n(f.length)
    return out


def _relation(r: Relation) -> dict[str, Any]:
    if r.kind in ("against", "attached"):
        return {r.kind: [r.first, r.second]}
    if r.kind == "thread":
        return {"thread": _Flow(shaft=r.first, hole=r.second, pitch=_n(r.pitch))}
    if r.fit == "restricted":
        return {"fit": _Flow(shaft=r.first, hole=r.second, kind="restricted")}
    return {"fit": [r.first, r.second]}


def _task(t: Task) -> dict[str, Any]:
    if t.op == "move":
        spec: dict[str, Any] = _Flow(object=t.object)
        if t.by is not None:
            spec["by"] = _motion(t.by, t.written)
        else:
            spec["to"] = _pose(t.to, t.written)
        return {"move": spec}
    if t.op == "insert" and t.depth is not None:
        return {"insert": _Flow(shaft=t.first, hole=t.second, depth=_n(t.depth))}
    return {t.op: [t.first, t.second]}


def _object(model: AssemblyModel, obj: ObjectModel, listed: dict[str | None, list[Relation]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    if obj.shape != "assembly":
        out["shape"] = obj.shape
    if obj.shape == "block":
        out["size"] = _v(obj.size)
    elif obj.shape == "cylinder":
        out["radius"] = _n(obj.radius)
        out["length"] = _n(obj.length)
    if obj.pose_written is not None or not np.array_equal(obj.body2parent, np.eye(4)):
        out["pose"] = _pose(obj.body2parent, obj.pose_written)
    if obj.stationary:
        out["stationary"] = True
    extra = {name: _feature(f) for name, f in obj.features.items() if not f.builtin}
    if extra:
        out["features"] = extra
    if obj.shape != "assembly":
        return out if extra else _Flow(out)
    if obj.rigid != (obj.name not in {r.owner for r in model.relations}):
        out["rigid"] = obj.rigid  # not what its relations alone would say: state it
    out["parts"] = {p: _object(model, model.objects[p], listed) for p in obj.parts}
    if listed.get(obj.name):
        out["relations"] = [_relation(r) for r in listed[obj.name]]
    return out


def dump_assembly(model: AssemblyModel) -> str:
    """The model as assembly-file YAML; :func:`kr.model.assembly_file.parse_assembly` gives it back equal.

    Each relation is written in the ``relations:`` list it was read from (``listed_in``;
    the file's own list when None); the default tolerance is left out.
    """
    listed: dict[str | None, list[Relation]] = {}
    for r in model.relations:
        listed.setdefault(r.listed_in if r.listed_in in model.objects else None, []).append(r)
    doc: dict[str, Any] = {"assembly": model.name}
    if model.tolerance != DEFAULT:
        doc["tolerance"] = _Flow({"linear": _n(model.tolerance.linear), "angular": _degrees_exact(model.tolerance.angular)})
    doc["objects"] = {name: _object(model, model.objects[name], listed) for name in model.roots}
    if listed.get(None):
        doc["relations"] = [_relation(r) for r in listed[None]]
    if model.tasks:
        doc["tasks"] = [_task(t) for t in model.tasks]
    return yaml.dump(doc, Dumper=_Dumper, sort_keys=False, default_flow_style=None, width=120, allow_unicode=True)


def write_assembly(model: AssemblyModel, path: str | Path) -> None:
    """Write the model to ``path`` as an assembly file."""
    Path(path).write_text(dump_assembly(model), encoding="utf-8")
