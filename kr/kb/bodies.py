"""Reading the objects of a knowledge base: names checked, poses, placed features, parts.

What changes (poses, stationary flags) is read from the network; what never changes
(shapes, features, which object is part of which) from the model.

- :func:`check_body` -- refuse a name that is not an object of the assembly.
- :func:`pose_of` -- an object's world pose (body2world) as a 4x4 array.
- :func:`placed` -- a feature with its world frame from its object's current pose.
- :func:`primitives_in` -- the primitive bodies an object stands for (itself, or an
  assembly's parts at any depth).
- :func:`stationary_objects` -- the objects declared stationary.
"""

from __future__ import annotations

import numpy as np

from frames import Network
from kr.errors import UnknownBodyError
from kr.geometry.features import PlacedFeature, place
from kr.model.assembly import AssemblyModel
from kr.model.references import some_names
from marked_yaml.excerpt import excerpt

__all__ = ["check_body", "pose_of", "placed", "primitives_in", "stationary_objects"]


def check_body(model: AssemblyModel, name: str) -> None:
    """Raise :class:`UnknownBodyError` unless ``name`` is an object of ``model``."""
    if name not in model.objects:
        raise UnknownBodyError(f"{model.file}: unknown object {excerpt(name)} (objects: {some_names(model.objects)})")


def pose_of(net: Network, model: AssemblyModel, name: str) -> np.ndarray:
    """The world pose (body2world, shape (4, 4)) of object ``name`` as the network holds it now."""
    check_body(model, name)
    return np.array(net.get1(name, "pose"), dtype=np.float64)


def placed(net: Network, model: AssemblyModel, ref: str) -> PlacedFeature:
    """The feature ``OBJECT.FEATURE`` with its world frame from the object's current pose."""
    feature = model.feature(ref)
    return place(feature, pose_of(net, model, feature.object))


def primitives_in(model: AssemblyModel, name: str) -> list[str]:
    """The primitive bodies object ``name`` stands for: itself, or an assembly's parts in file order."""
    if not model.objects[name].is_assembly:
        return [name]
    return [p for p in model.members(name) if not model.objects[p].is_assembly]


def stationary_objects(net: Network, model: AssemblyModel) -> tuple[str, ...]:
    """The objects declared stationary, in file order."""
    return tuple(n for n in model.objects if net.get1(n, "stationary"))
