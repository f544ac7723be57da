"""The model of an assembly file (docs/format.md): what the loader builds and the writer writes.

- :class:`AssemblyModel` -- the whole file: name, tolerance, the fits' clearance,
  every object (nested assemblies flattened, parents first), relations, tasks, and each
  object's world pose; :attr:`AssemblyModel.unsolved`, the objects whose pose is rough
  or unknown.
- :class:`ObjectModel` -- a block, cylinder, sphere or assembly: dimensions, pose relative to
  its parent assembly and the pose's state (:data:`POSE_STATES`: given, a rough guess,
  or unknown, for the solver to find), stationary, features; for assemblies their parts
  and ``rigid``.
- :class:`Relation` -- against, fit (circular, restricted, key), attached, thread, gear, belt, joint
  (:class:`~kr.model.joints.Joint`: between two objects, with its kind, frame, limits and value); its
  ``owner`` is the innermost assembly holding both objects (None: the file itself); a
  fit's or thread's own ``clearance`` when the file states one.
- :data:`SHAPES`, :data:`RELATION_KINDS`, :data:`FIT_KINDS`, :data:`POSE_STATES`,
  :data:`SOLVE`, :data:`NAME_PATTERN`, :data:`FORMAT_VERSIONS` -- the words and versions of the format.

Angles are radians in the model (degrees in the file). The tasks are in
:mod:`kr.model.tasks`. Every model compares by value (:class:`~kr.model.values.ValueEq`);
marks and written forms are not compared.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np

from kr.errors import UnknownNameError
from kr.geometry.features import Feature, PlacedFeature, place
from kr.geometry.formatting import number_text
from kr.geometry.gears import COUPLINGS
from kr.geometry.holes import Hole, holes_of
from kr.geometry.tolerance import Tolerance
from kr.model.joints import Joint
from kr.model.poses import Written
from kr.model.tasks import Task
from kr.model.values import ValueEq, frozen_array

__all__ = [
    "SHAPES",
    "RELATION_KINDS",
    "FIT_KINDS",
    "POSE_STATES",
    "SOLVE",
    "NAME_PATTERN",
    "FORMAT_VERSIONS",
    "ObjectModel",
    "Relation",
    "AssemblyModel",
]

SHAPES = ("block", "cylinder", "sphere", "assembly")
RELATION_KINDS = ("against", "fit", "attached", "thread", "joint", "gear", "belt")
FIT_KINDS = ("circular", "restricted", "key")
#: What an object's pose is (docs/format.md, "Poses"): ``given`` (as written, or the
#: identity when left out), ``rough`` (a guess the solver starts from: ``rough: true``) or
#: ``unknown`` (``pose: solve``: the solver places it from its relations).
POSE_STATES = ("given", "rough", "unknown")
#: The pose of an object the solver is to place: ``pose: solve``.
SOLVE = "solve"
#: Object and feature names: letters, digits, ``_`` and ``-``.
NAME_PATTERN = re.compile(r"[A-Za-z0-9_-]+\Z")
#: The versions of the format this kr reads (``format:`` at the top of a file, optional);
#: the writer writes the last.
FORMAT_VERSIONS = (1,)


@dataclass(frozen=True, eq=False)
class ObjectModel(ValueEq):
    """One object: ``shape`` block, cylinder, sphere or assembly, posed by ``body2parent``.

    A block has its ``size``; a cylinder its ``radius`` and ``length`` (along its local
    z); a sphere its ``radius``.

    ``parent`` is the assembly it is a part of (None at the top). Assemblies list
    their direct ``parts``; an assembly is ``rigid`` when its ``rigid:`` key says so, or,
    without the key, when no relation is owned by it.
    ``pose_written`` is the pose as the file wrote it, so that writing the file back
    keeps the user's form. ``pose_state`` is one of :data:`POSE_STATES`; an unknown
    pose's ``body2parent`` is the identity, a placeholder, and its ``pose_written`` None.
    ``pose_mark`` is where the file wrote the pose (None without one).
    """

    name: str
    shape: str
    body2parent: np.ndarray
    parent: str | None = None
    size: tuple[float, float, float] | None = None
    radius: float | None = None
    length: float | None = None
    stationary: bool = False
    features: Mapping[str, Feature] = field(default_factory=dict)
    parts: tuple[str, ...] = ()
    rigid: bool = False
    pose_written: Written | None = field(default=None, compare=False)
    mark: Any = field(default=None, compare=False)
    pose_state: str = "given"
    pose_mark: Any = field(default=None, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "body2parent", frozen_array(self.body2parent))
        if self.pose_state not in POSE_STATES:
            raise ValueError(f"expected a pose state among {', '.join(POSE_STATES)}, got {self.pose_state!r}")

    @property
    def is_assembly(self) -> bool:
        """Is this an object made of objects?"""
        return self.shape == "assembly"

    @cached_property
    def holes(self) -> tuple[Hole, ...]:
        """The holes collision tests cut out of it, made once (an object never changes:
        a sweep builds the solids near every sampled pose, some with thousands of holes)."""
        return holes_of(self.features.values())


@dataclass(frozen=True, eq=False)
class Relation(ValueEq):
    """A relation that holds in the poses; ``first``/``second`` are features (objects for attached).

    For fit and thread ``first`` is the shaft and ``second`` the hole; ``fit`` is the
    fit kind (circular, restricted, key); ``pitch`` the thread's lead per turn;
    ``clearance`` how much larger the hole's size may be than the shaft's (None: the
    file's, :attr:`AssemblyModel.clearance`; see :meth:`AssemblyModel.clearance_of`).
    ``listed_in`` is the assembly whose ``relations:`` list held it (None: the file's).
    A ``joint`` relates two objects, ``first`` (its frame's) and ``second``, and carries
    its :class:`~kr.model.joints.Joint`. A ``gear`` or ``belt`` couples the turns of
    ``first``'s body (``a``) and ``second``'s (``b``) about the features' axes: ``b``
    turns ``ratio`` times as far (:mod:`kr.geometry.gears`); ``meshed`` is how its axes
    were when it was made: parallel or meeting, and their distance (or angle).
    """

    kind: str
    first: str
    second: str
    fit: str | None = None
    pitch: float | None = None
    owner: str | None = None
    listed_in: str | None = None
    mark: Any = field(default=None, compare=False)
    clearance: float | None = None
    joint: Joint | None = None
    ratio: float | None = None
    meshed: tuple[bool, float] | None = field(default=None, compare=False)

    @property
    def objects(self) -> tuple[str, str]:
        """The two objects related."""
        return (self.first.split(".")[0], self.second.split(".")[0])

    def __str__(self) -> str:
        if self.kind == "attached":
            return f"{self.first} attached to {self.second}"
        if self.kind == "joint":
            return f"{self.joint.kind if self.joint is not None else '?'} joint {self.first} {self.second}"
        if self.kind in COUPLINGS:
            ratio = "?" if self.ratio is None else number_text(self.ratio)
            return f"{self.kind} {self.first} {self.second} (ratio {ratio})"
        clearance = "" if self.clearance is None else f", clearance {number_text(self.clearance)}"
        if self.kind == "fit":
            return f"{self.first} fits {self.second} ({self.fit}{clearance})"
        if self.kind == "thread":
            pitch = "?" if self.pitch is None else number_text(self.pitch)
            return f"{self.first} threads into {self.second} (pitch {pitch}{clearance})"
        return f"{self.first} against {self.second}"


@dataclass(frozen=True, eq=False)
class AssemblyModel(ValueEq):
    """A whole assembly file, validated: every relation in it holds in its poses, but those
    naming an object whose pose is rough or unknown (:attr:`unsolved`), or every relation of a
    file loaded with ``relations_must_hold=False``.

    ``objects`` holds every object of the file (parts of assemblies too), an assembly
    before its parts; ``body2world`` each one's world pose, derived from the poses.
    ``clearance`` is the file's ``clearance:``, the one of every fit and thread that
    states none of its own, and of the fits that inserts make (0: sizes equal within
    the tolerance).
    """

    name: str
    tolerance: Tolerance
    objects: Mapping[str, ObjectModel]
    relations: tuple[Relation, ...] = ()
    tasks: tuple[Task, ...] = ()
    body2world: Mapping[str, np.ndarray] = field(default_factory=dict, compare=False)
    file: str = field(default="<string>", compare=False)
    clearance: float = 0.0

    def clearance_of(self, relation: Relation) -> float:
        """The clearance a fit or thread is held to: its own, else the file's."""
        return self.clearance if relation.clearance is None else relation.clearance

    @property
    def roots(self) -> tuple[str, ...]:
        """The objects at the top of the file (not part of any assembly)."""
        return tuple(n for n, o in self.objects.items() if o.parent is None)

    def object(self, name: str) -> ObjectModel:
        """The object called ``name``; :class:`UnknownNameError` if there is none."""
        try:
            return self.objects[name]
        except KeyError:
            raise UnknownNameError(f"{self.file}: unknown object {name!r}") from None

    def feature(self, ref: str) -> Feature:
        """The feature ``OBJECT.FEATURE``; :class:`UnknownNameError` if there is none."""
        obj_name, _, feat_name = ref.partition(".")
        obj = self.object(obj_name)
        try:
            return obj.features[feat_name]
        except KeyError:
            raise UnknownNameError(
                f"{self.file}: unknown feature {ref!r} (expected one of {sorted(obj.features)!r})"
            ) from None

    def placed(self, ref: str) -> PlacedFeature:
        """The feature ``OBJECT.FEATURE`` with its world frame."""
        feature = self.feature(ref)
        return place(feature, self.body2world[feature.object])

    @cached_property
    def unsolved(self) -> tuple[str, ...]:
        """The objects whose pose is rough or unknown, in file order: what ``kr solve`` places.

        A knowledge base is built only from a model without them."""
        return tuple(n for n, o in self.objects.items() if o.pose_state != "given")

    def members(self, assembly: str) -> tuple[str, ...]:
        """Every object inside ``assembly``, at any depth, parents first."""
        out: list[str] = []
        stack = list(reversed(self.object(assembly).parts))
        while stack:
            name = stack.pop()
            out.append(name)
            stack.extend(reversed(self.objects[name].parts))
        return tuple(out)
