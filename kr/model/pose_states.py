"""Which objects may have a rough or unknown pose (docs/format.md, "Poses").

An object's pose is given, a rough guess (``rough: true``) or unknown (``pose: solve``):
:data:`~kr.model.assembly.POSE_STATES`. The solver moves bodies, so only the pose of
something that moves as one body may be left to it:

- :func:`marking_refusal` -- why ``name``'s pose may not be rough or unknown, or None
  when it may: a stationary object (or a part of one, or a rigid assembly holding one)
  never moves, so its pose must be given; a part of a rigid assembly is fixed in it (the
  assembly is marked instead); an assembly that is not rigid is not one body (its parts
  are marked instead). The loader refuses a marking with this message at its place, and
  the solver's callers ask it which objects they may mark.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping

from kr.model.assembly import ObjectModel

__all__ = ["marking_refusal"]

_STATIONARY = "a stationary object's pose must be given"


def marking_refusal(objects: Mapping[str, ObjectModel], name: str, marking: str = "pose: solve") -> str | None:
    """Why the object ``name`` of ``objects`` (a model's) may not be marked ``marking``; None when it may.

    ``marking`` names the marking in the message: ``"pose: solve"`` or ``"rough: true"``.

    Example
    -------
    >>> from kr.model.loader import parse_assembly
    >>> model = parse_assembly("assembly: t\\nobjects: {F: {shape: block, size: [1, 1, 1], stationary: true}}\\n")
    >>> marking_refusal(model.objects, "F")
    "'pose: solve' on F: a stationary object's pose must be given"
    """
    obj = objects[name]
    head = f"{marking!r} on {name}: "
    if obj.stationary:
        return head + _STATIONARY
    held_by = next((a for a in _assemblies_holding(objects, name) if objects[a].stationary), None)
    if held_by is not None:
        return head + f"{_STATIONARY} ({name} is a part of the stationary assembly {held_by})"
    if obj.parent is not None and objects[obj.parent].rigid:
        return (head + f"{name} is a part of the rigid assembly {obj.parent}, so its pose relative to the "
                       "assembly is fixed; mark the assembly instead")
    if obj.is_assembly and not obj.rigid:
        return head + f"{name} is an assembly that is not rigid, whose parts move on their own; mark its parts instead"
    holds = next((m for m in _members(objects, name) if objects[m].stationary), None)
    if holds is not None:
        return head + f"{_STATIONARY} ({name} holds the stationary object {holds})"
    return None


def _assemblies_holding(objects: Mapping[str, ObjectModel], name: str) -> Iterator[str]:
    parent = objects[name].parent
    while parent is not None:
        yield parent
        parent = objects[parent].parent


def _members(objects: Mapping[str, ObjectModel], name: str) -> Iterator[str]:
    """Every object inside the assembly ``name``, at any depth, in file order."""
    stack = list(reversed(objects[name].parts))
    while stack:
        member = stack.pop()
        yield member
        stack.extend(reversed(objects[member].parts))
