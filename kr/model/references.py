"""References to objects and features (``OBJECT``, ``OBJECT.FEATURE``) in relations and tasks.

- :class:`References` -- the names a file (or an existing model) defines, and the readers
  :meth:`~References.object` and :meth:`~References.feature` that check a reference
  against them. A name already reported wrong (an object that did not load, a feature
  of an object whose feature table is incomplete) is not reported a second time.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping
from typing import Any

from kr.geometry.features import Feature
from kr.model.assembly import AssemblyModel
from kr.model.readers import Reader, got
from marked_yaml.excerpt import excerpt

__all__ = ["References", "some_names"]


class References:
    """The objects (each with its features) that references may name, read with ``reader``.

    ``failed_objects`` and ``failed_features`` were reported wrong already;
    ``incomplete`` objects have features that did not load (an unknown one is not news).
    """

    def __init__(self, reader: Reader, features: Mapping[str, Mapping[str, Feature]], *,
                 failed_objects: Collection[str] = (), failed_features: Collection[str] = (),
                 incomplete: Collection[str] = ()) -> None:
        self.reader = reader
        self.features = features
        self.failed_objects = failed_objects
        self.failed_features = failed_features
        self.incomplete = incomplete

    @classmethod
    def of_model(cls, reader: Reader, model: AssemblyModel) -> References:
        """The names of a loaded model (all of them good)."""
        return cls(reader, {name: obj.features for name, obj in model.objects.items()})

    def feature(self, value: Any, mark: Any, kinds: tuple[str, ...], role: str) -> Feature | None:
        """The feature ``OBJECT.FEATURE`` of one of ``kinds``; ``role`` names it in messages."""
        if not isinstance(value, str) or value.count(".") != 1:
            self.reader.problem(mark, f"expected {role} as OBJECT.FEATURE, got {got(value)}")
            return None
        obj, name = value.split(".")
        if obj in self.failed_objects or value in self.failed_features:
            return None
        if obj not in self.features:
            self.reader.problem(mark, f"unknown object {excerpt(obj)} in {excerpt(value)}")
            return None
        features = self.features[obj]
        if name not in features:
            if obj not in self.incomplete:
                self.reader.problem(mark, f"unknown feature {excerpt(name)} of {obj} in {excerpt(value)} "
                                          f"(it has: {some_names(features)})")
            return None
        feature = features[name]
        if feature.kind not in kinds:
            self.reader.problem(mark, f"expected {role} to be a {' or a '.join(kinds)}, got {value} (a {feature.kind})")
            return None
        return feature

    def object(self, value: Any, mark: Any) -> str | None:
        """The name of an object."""
        if isinstance(value, str) and value in self.failed_objects:
            return None
        if not isinstance(value, str):
            self.reader.problem(mark, f"expected the name of an object, got {got(value)}")
            return None
        if value not in self.features:
            self.reader.problem(mark, f"unknown object {excerpt(value)}")
            return None
        return value


def some_names(names: Collection[str], most: int = 12) -> str:
    """Names for a message: all of a few, or the first ``most`` and how many in all."""
    if not names:
        return "none"
    listed = ", ".join(list(names)[:most])
    return listed if len(names) <= most else f"{listed}, ... ({len(names)} in all)"
