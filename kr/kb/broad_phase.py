"""The broad-phase table: each primitive body's bounding sphere, kept between tasks.

The drivers' sweeps first compare spheres about the bodies' reference points, and only
the pairs whose spheres meet are tested exactly. Rebuilding the table for every task
would cost the whole assembly each time, so it is kept:

- :class:`BroadPhase` -- the table. :meth:`~BroadPhase.radii` is computed once (shapes
  never change); :meth:`~BroadPhase.centres` re-reads only the rows of the bodies whose
  pose changed since the last call; :meth:`~BroadPhase.index` gives each body's row.
  :meth:`~BroadPhase.moved` is what the network's ``pose-moved`` demon calls, and
  :meth:`~BroadPhase.forget` what it calls after a rollback (which restores poses
  without firing demons, so every row may be stale).

The table refers to the model only, never to the network or the knowledge base: the
network holds the table's two listeners, and a table that held the network in turn
would make a reference cycle, so a dropped knowledge base would wait for the cyclic
collector instead of being freed at once.
"""

from __future__ import annotations

import numpy as np

from frames import Network
from kr.geometry.collision import solid_from_object
from kr.model.assembly import AssemblyModel

__all__ = ["BroadPhase"]


class BroadPhase:
    """The primitives' bounding spheres, rows in file order; centres read again only where bodies moved."""

    def __init__(self, model: AssemblyModel) -> None:
        self._model = model
        self._radii: tuple[tuple[str, ...], np.ndarray] | None = None
        self._centres: np.ndarray | None = None
        self._index: dict[str, int] | None = None
        self._moved: set[str] = set()  # bodies whose row may be stale

    def moved(self, name: str) -> None:
        """Note that the pose of ``name`` changed (the ``pose-moved`` demon's listener)."""
        self._moved.add(name)

    def forget(self) -> None:
        """Drop the centres: a rollback restored poses without telling :meth:`moved`."""
        self._centres = None
        self._moved.clear()

    def radii(self) -> tuple[tuple[str, ...], np.ndarray]:
        """The primitive bodies and the radius of the sphere about each reference point that holds it."""
        if self._radii is None:
            objects = self._model.objects
            names = tuple(n for n, o in objects.items() if not o.is_assembly)
            identity = np.eye(4)
            radii = np.array([solid_from_object(objects[n], identity).bounding_radius for n in names])
            self._radii = (names, radii)
        return self._radii

    def index(self) -> dict[str, int]:
        """Each primitive's row in :meth:`radii` and :meth:`centres`."""
        if self._index is None:
            self._index = {n: i for i, n in enumerate(self.radii()[0])}
        return self._index

    def centres(self, net: Network) -> np.ndarray:
        """The world positions of the primitives' reference points, shape (n, 3), read from ``net``'s poses.

        The array is the table's own, updated in place by later calls: copy it to keep it.
        """
        names, _ = self.radii()
        get1 = net.get1
        if self._centres is None:
            self._centres = np.array([[p[0][3], p[1][3], p[2][3]] for p in (get1(n, "pose") for n in names)],
                                     dtype=np.float64)
        elif self._moved:
            index = self.index()
            for name in self._moved:
                if name in index:
                    p = get1(name, "pose")
                    self._centres[index[name]] = (p[0][3], p[1][3], p[2][3])
        self._moved.clear()
        return self._centres
