"""Inheritance: the order in which a frame's kinds are searched, and what a search finds.

- :func:`c3` -- the C3 linearisation of a frame from its ``ako`` parents (the order
  Python uses for classes): a frame before its kinds, each kind before its own kinds,
  parents in the order they were given, and one shared ancestor (a diamond's top) only
  after every frame that reaches it. Deterministic; inconsistent orders are refused.
- :func:`resolve` -- one slot searched along a chain of frames in FRL's "Z" order: at
  each frame its values, then its default, then its ``if_needed`` demon, before going
  up to the next frame. Demons and requirements are collected from every frame of the
  chain (most specific first, each name once). A ``block`` facet ends the search at
  the frame that holds it: nothing above it is seen for that slot.
- :func:`combine` -- a frame's own slot in front of the (cached) result for its kinds.

Why Z and not N: a default on a specific kind should win over a value stated on a more
general one -- the specific frame knows better (FRL's default for ``fget``).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence

from frames.errors import InheritanceOrderError
from frames.frame import Frame, SlotInfo

__all__ = ["c3", "resolve", "combine", "EMPTY"]

EMPTY = SlotInfo()


def c3(name: str, parents: Sequence[str], mro_of: Callable[[str], Sequence[str]]) -> tuple[str, ...]:
    """The C3 linearisation of ``name`` with ``ako`` ``parents``; ``mro_of`` gives theirs.

    Raises :class:`InheritanceOrderError` when the parents' orders cannot be merged.
    """
    if not parents:
        return (name,)
    if len(parents) == 1:
        return (name, *mro_of(parents[0]))
    seqs = [list(mro_of(parent)) for parent in parents] + [list(parents)]
    result = [name]
    while True:
        seqs = [seq for seq in seqs if seq]
        if not seqs:
            return tuple(result)
        for seq in seqs:
            head = seq[0]
            if not any(head in other[1:] for other in seqs):
                break
        else:
            heads = ", ".join(repr(seq[0]) for seq in seqs)
            raise InheritanceOrderError(
                f"{name}: expected ako links with a consistent inheritance order, "
                f"got {tuple(parents)!r} (no C3 order among {heads})"
            )
        result.append(head)
        for seq in seqs:
            if seq[0] == head:
                del seq[0]


def resolve(chain: Iterable[Frame], slot: str, own: str | None = None) -> SlotInfo:
    """Search ``slot`` along ``chain`` in Z order; values at frame ``own`` count as own."""
    known = False
    found = None
    type_ = None
    added: list[str] = []
    removed: list[str] = []
    require: list[str] = []
    blocked = False
    for frame in chain:
        values = frame.values.get(slot)
        facets = frame.facets.get(slot)
        if values is None and not facets:
            continue
        known = True
        if found is None and values:
            found = ("own" if frame.name == own else "inherited", frame.name, values)
        if not facets:
            continue
        if found is None:
            if "default" in facets:
                found = ("default", frame.name, facets["default"])
            elif "if_needed" in facets:
                found = ("if_needed", frame.name, (facets["if_needed"], bool(facets.get("cache"))))
        if type_ is None:
            type_ = facets.get("type")
        _extend(added, facets.get("if_added", ()))
        _extend(removed, facets.get("if_removed", ()))
        _extend(require, facets.get("require", ()))
        if facets.get("block"):
            blocked = True
            break
    if not known:
        return EMPTY
    return SlotInfo(known, found, type_, tuple(added), tuple(removed), tuple(require), blocked)


def combine(frame: Frame, slot: str, tail: SlotInfo) -> SlotInfo:
    """``frame``'s own slot in front of ``tail``, the slot as its kinds see it."""
    facets = frame.facets.get(slot)
    if not facets:
        values = frame.values.get(slot)
        if values is None:
            return tail
        found = ("own", frame.name, values) if values else tail.found
        return SlotInfo(True, found, tail.type, tail.if_added, tail.if_removed, tail.require, tail.blocked)
    head = resolve((frame,), slot, own=frame.name)
    if head.blocked or not tail.known:
        return head
    return SlotInfo(
        True,
        head.found or tail.found,
        head.type or tail.type,
        _merged(head.if_added, tail.if_added),
        _merged(head.if_removed, tail.if_removed),
        _merged(head.require, tail.require),
        tail.blocked,
    )


def _extend(names: list[str], more: Iterable[str]) -> None:
    for name in more:
        if name not in names:
            names.append(name)


def _merged(first: tuple[str, ...], second: tuple[str, ...]) -> tuple[str, ...]:
    names = list(first)
    _extend(names, second)
    return tuple(names)
