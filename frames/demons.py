"""Demons: procedures named in data, found in a registry, all with one signature.

- :class:`DemonCall` -- what a demon is told: the network, the frame, the slot, the
  value (``None`` for ``if_needed``) and the event.
- :data:`Demon` -- ``Callable[[DemonCall], object]``.
- :data:`EVENTS` -- the facets that name demons: ``if_added``, ``if_removed`` (return
  value ignored), ``if_needed`` (returns a tuple or list of values, possibly empty),
  ``require`` (returns a truth value: false refuses the put).
- :class:`DemonRegistry` -- name to demon; ``register(name)`` decorator and ``add``.

A facet holding the name of a demon that is not registered is refused when the facet
is written (:class:`~frames.errors.UnknownDemonError`), not when the demon would fire.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from frames.errors import DuplicateNameError, InvalidValueError, UnknownDemonError
from frames.values import check_name

if TYPE_CHECKING:
    from frames.network import Network

__all__ = ["DemonCall", "Demon", "DemonRegistry", "EVENTS"]

EVENTS = ("if_added", "if_removed", "if_needed", "require")


@dataclass(frozen=True, slots=True)
class DemonCall:
    """One firing of a demon: which network, frame, slot, value and event."""

    network: Network
    frame: str
    slot: str
    value: Any
    event: str


Demon = Callable[[DemonCall], object]


class DemonRegistry:
    """Demons by name; a network looks up every demon a facet names here."""

    def __init__(self) -> None:
        self._demons: dict[str, Demon] = {}

    def add(self, name: str, demon: Demon) -> Demon:
        """Register ``demon`` under ``name``; a name is registered once."""
        check_name(name, "a demon name")
        if not callable(demon):
            raise InvalidValueError(f"demon {name!r}: expected a callable, got {demon!r}")
        if name in self._demons:
            raise DuplicateNameError(f"demon {name!r} is already registered")
        self._demons[name] = demon
        return demon

    def register(self, name: str) -> Callable[[Demon], Demon]:
        """Decorator form of :meth:`add`: ``@registry.register("name")``."""

        def decorate(demon: Demon) -> Demon:
            return self.add(name, demon)

        return decorate

    def __getitem__(self, name: str) -> Demon:
        try:
            return self._demons[name]
        except KeyError:
            known = ", ".join(sorted(self._demons)) or "none"
            raise UnknownDemonError(
                f"expected the name of a registered demon, got {name!r} (registered: {known})"
            ) from None

    def __contains__(self, name: object) -> bool:
        return name in self._demons

    def __iter__(self) -> Iterator[str]:
        return iter(self._demons)

    def __len__(self) -> int:
        return len(self._demons)
