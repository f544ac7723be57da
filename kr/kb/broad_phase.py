"""The broad-phase table: each primitive body's bounding sphere, filed in a spatial grid, kept between tasks.

The drivers' sweeps first compare spheres about the bodies' reference points, and only
the pairs whose spheres meet are tested exactly. Rebuilding the table for every task
would cost the whole assembly each time, and so would comparing a moving body with
every other: the table is kept, and its spheres are filed by place.

- :class:`BroadPhase` -- the table. :meth:`~BroadPhase.radii` is computed once (shapes
  never change); :meth:`~BroadPhase.centres` re-reads only the rows of the bodies whose
  pose changed since the last call; :meth:`~BroadPhase.index` gives each body's row;
  :meth:`~BroadPhase.near` the rows whose spheres come within a distance of a point,
  from the grid. :meth:`~BroadPhase.moved` is what the network's ``pose-moved`` demon
  calls, and :meth:`~BroadPhase.forget` what it calls after a rollback (which restores
  poses without firing demons).
- :class:`SphereGrid` -- the spatial index: a hierarchical hash grid (Ericson,
  *Real-Time Collision Detection*, 7.2): each sphere is filed once, in the cell of its
  centre on the level whose cells are the first power of two over its diameter, so a
  query looks at the few cells about its point on each level, and a body far away is
  never looked at. A level whose cells a query would cover outnumber its spheres (a
  query wider than the assembly) is compared sphere by sphere instead, so a query
  costs at most what comparing every sphere does; so is a size class of a few spheres
  (at most 64: the floor, the odd large part), and a sphere whose size or place is not
  a finite number.

What a query answers is exactly what comparing every sphere answers (the grid only
spares looking at spheres that cannot be near, with a margin far above rounding): rows
``j`` with ``|c_j - p| <= distance + r_j``, ascending.

A rollback restores poses without telling :meth:`moved`, so after one every body that
has moved since it was posed is read again (a superset of what it restored: the table
cannot tell which transaction a move was made in); never the whole table.

The table refers to the model only, never to the network or the knowledge base: the
network holds the table's two listeners, and a table that held the network in turn
would make a reference cycle, so a dropped knowledge base would wait for the cyclic
collector instead of being freed at once.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterable

import numpy as np

from frames import Network
from kr.geometry.collision import bounding_radius
from kr.model.assembly import AssemblyModel

__all__ = ["BroadPhase", "SphereGrid"]

Cell = tuple[int, ...]  # three cell indices

#: The slack added to a query's box, relative to its size and place: far above the
#: rounding of the box's corners and of the distances compared, so that the grid never
#: misses a sphere that comparing every one would find.
_BOX_SLACK = 1.0e-9
#: A cell index beyond this (in cells) is not filed by cell: the sphere is looked at by
#: every query of its level instead (coordinates huge next to the level's cells).
_CELL_LIMIT = 2.0**52
_NO_CELL = 2**53  # beyond every cell index
#: A query looks up cells one by one when they are at most this many (plus an eighth
#: of the level's spheres); beyond, it compares the level's spheres with numpy. A size
#: class of at most this many spheres is not filed at all: comparing them costs less.
_ENUMERATE = 64


class _Level:
    """The spheres of one size class: cells of edge ``size`` (a power of two), each with its rows."""

    __slots__ = ("size", "largest", "rows", "cells", "loose", "enumerable", "low", "high")

    def __init__(self, size: float, rows: np.ndarray, largest: float) -> None:
        self.size = size
        self.largest = largest  # the largest radius filed here (less than half the size)
        self.rows = rows
        self.cells: dict[Cell, set[int]] = {}
        self.loose: set[int] = set()  # rows whose centre has no cell (not finite, or too far out)
        #: Up to how many cells a query looks up one by one; beyond, it compares the rows.
        self.enumerable = _ENUMERATE + len(rows) // 8
        # The corners of a box holding every cell ever filed (a query looks within it only).
        self.low = [_NO_CELL, _NO_CELL, _NO_CELL]
        self.high = [-_NO_CELL, -_NO_CELL, -_NO_CELL]

    def cell_of(self, point: Iterable[float]) -> Cell | None:
        """The cell holding ``point``; None when it has none (not finite, or beyond the cells' reach)."""
        x, y, z = (float(v) / self.size for v in point)
        if not (abs(x) < _CELL_LIMIT and abs(y) < _CELL_LIMIT and abs(z) < _CELL_LIMIT):  # false for nan
            return None
        return (math.floor(x), math.floor(y), math.floor(z))

    def spans(self, x: float, y: float, z: float, pad: float) -> list[range] | None:
        """The cells, a range per axis, where a sphere within ``pad`` of (x, y, z) may be filed (within the filed
        ones); None when the box has no cells (not finite, or beyond their reach)."""
        lo, hi = self.cell_of((x - pad, y - pad, z - pad)), self.cell_of((x + pad, y + pad, z + pad))
        if lo is None or hi is None:
            return None
        corners = zip(lo, hi, self.low, self.high, strict=True)
        return [range(max(a, low), min(b, high) + 1) for a, b, low, high in corners]

    def file(self, row: int, cell: Cell | None) -> None:
        if cell is None:
            self.loose.add(row)
            return
        self.cells.setdefault(cell, set()).add(row)
        self.low = [min(a, b) for a, b in zip(self.low, cell, strict=True)]
        self.high = [max(a, b) for a, b in zip(self.high, cell, strict=True)]

    def unfile(self, row: int, cell: Cell | None) -> None:
        if cell is None:
            self.loose.discard(row)
            return
        rows = self.cells[cell]
        rows.discard(row)
        if not rows:
            del self.cells[cell]


class SphereGrid:
    """Spheres (centres (n, 3), radii (n,)) filed by place; :meth:`near` finds those within a distance of a point.

    The grid keeps the cell it filed each row in; :meth:`move` files a row again when its
    centre changed. Radii never change.
    """

    def __init__(self, centres: np.ndarray, radii: np.ndarray) -> None:
        self._radii = np.asarray(radii, dtype=np.float64)
        n = len(self._radii)
        self._level_of = np.full(n, -1, dtype=np.intp)  # each row's level (-1: none)
        self._cell_of = np.zeros((n, 3), dtype=np.int64)  # each row's cell, where it has one
        self._has_cell = np.zeros(n, dtype=bool)
        diameters = 2.0 * self._radii
        fileable = np.isfinite(diameters) & (diameters > 0.0)
        unfiled = [np.flatnonzero(~fileable)]  # no size class: every query compares them
        # 2**(e - 1) <= diameter < 2**e: the level of cells 2**e wide
        _, exponents = np.frexp(np.where(fileable, diameters, 1.0))
        self._levels: list[_Level] = []
        for exponent in np.unique(exponents[fileable]).tolist():
            rows = np.flatnonzero(fileable & (exponents == exponent))
            if len(rows) <= _ENUMERATE:
                unfiled.append(rows)  # too few to file: comparing them costs less
                continue
            level = _Level(math.ldexp(1.0, exponent), rows, float(self._radii[rows].max()))
            self._level_of[rows] = len(self._levels)
            self._levels.append(level)
            with np.errstate(over="ignore", invalid="ignore"):  # a place beyond the cells' reach has no cell
                q = np.asarray(centres, dtype=np.float64)[rows] / level.size
            inside = np.all(np.abs(q) < _CELL_LIMIT, axis=1)  # false for nan
            level.loose.update(rows[~inside].tolist())
            filed, keys = rows[inside], np.floor(q[inside]).astype(np.int64)
            self._cell_of[filed] = keys
            self._has_cell[filed] = True
            # One set per cell, from the rows sorted by cell (not one dictionary step per row).
            order = np.lexsort((keys[:, 2], keys[:, 1], keys[:, 0]))
            keys, filed = keys[order], filed[order]
            starts = np.flatnonzero(np.r_[True, np.any(keys[1:] != keys[:-1], axis=1)])
            ends = np.r_[starts[1:], len(filed)]
            for a, b, key in zip(starts.tolist(), ends.tolist(), keys[starts].tolist(), strict=True):
                level.cells[(key[0], key[1], key[2])] = set(filed[a:b].tolist())
            if len(keys):
                level.low, level.high = keys.min(axis=0).tolist(), keys.max(axis=0).tolist()
        self._unfiled = np.sort(np.concatenate(unfiled))

    def move(self, row: int, centre: np.ndarray) -> None:
        """File ``row`` again at its new ``centre`` (nothing to do while it stays in its cell)."""
        at = int(self._level_of[row])
        if at < 0:
            return
        level = self._levels[at]
        cell = level.cell_of(centre)
        old: Cell | None = tuple(self._cell_of[row].tolist()) if self._has_cell[row] else None
        if cell != old:
            level.unfile(row, old)
            level.file(row, cell)
            self._has_cell[row] = cell is not None
            if cell is not None:
                self._cell_of[row] = cell

    def near(self, centres: np.ndarray, point: np.ndarray, distance: float) -> np.ndarray:
        """The rows ``j`` with ``|centres[j] - point| <= distance + r_j``, ascending.

        ``centres`` are the spheres' current centres (those the grid was built with or
        last told of by :meth:`move`).
        """
        p = np.asarray(point, dtype=np.float64).reshape(3)
        x, y, z = p.tolist()
        d = float(distance)
        slack = _BOX_SLACK * max(abs(x), abs(y), abs(z))
        chunks = [self._unfiled]
        found: list[int] = []
        for level in self._levels:
            pad = d + level.largest
            if pad < 0.0:
                continue  # no sphere of this level comes that near
            pad += _BOX_SLACK * pad + slack
            spans = level.spans(x, y, z, pad)
            count = None if spans is None else len(spans[0]) * len(spans[1]) * len(spans[2])
            if spans is None or count is None or count > level.enumerable:
                chunks.append(level.rows)  # wider than the level's spheres are many: each compared below
                continue
            found.extend(level.loose)
            if count == 0:
                continue  # off the filed cells (a span of them may still be long: never listed)
            filed = level.cells
            for cell in itertools.product(*spans):
                rows = filed.get(cell)
                if rows:
                    found.extend(rows)
        chunks.append(np.array(found, dtype=np.intp))
        candidates = np.sort(np.concatenate(chunks))  # each row is in one chunk once: a row has one level, one cell
        with np.errstate(over="ignore", invalid="ignore"):  # a centre beyond 1e154 is just far
            close = np.linalg.norm(centres[candidates] - p, axis=1) <= distance + self._radii[candidates]
        return candidates[close]


class BroadPhase:
    """The primitives' bounding spheres, rows in file order, filed in a :class:`SphereGrid`.

    Centres are read again only where bodies moved (and, after a rollback, where bodies
    ever moved).
    """

    def __init__(self, model: AssemblyModel) -> None:
        self._model = model
        self._radii: tuple[tuple[str, ...], np.ndarray] | None = None
        self._centres: np.ndarray | None = None
        self._grid: SphereGrid | None = None
        self._index: dict[str, int] | None = None
        self._stale: set[str] = set()  # bodies whose row may be stale
        self._posed: set[str] = set()  # bodies told of once: given their pose
        self._moved_since: set[str] = set()  # bodies told of again: moved since, so a rollback may move them back

    def moved(self, name: str) -> None:
        """Note that the pose of ``name`` changed (the ``pose-moved`` demon's listener).

        The demon fires for each pose added and each removed: once for the pose a body
        is given at load, twice for every move after (the old pose removed, the new one
        added). So a body told of more than once, or of anything once the table has been
        read, has moved since it was posed.
        """
        self._stale.add(name)
        if self._centres is not None or name in self._posed:
            self._moved_since.add(name)
        else:
            self._posed.add(name)

    def forget(self) -> None:
        """A rollback restored poses without telling :meth:`moved`: read every body that moved since its load again.

        Only those can have been put back (a body never moved has only its first pose),
        so the table does not read the whole assembly again after a refused task.
        """
        self._stale |= self._moved_since

    def radii(self) -> tuple[tuple[str, ...], np.ndarray]:
        """The primitive bodies and the radius of the sphere about each reference point that holds it."""
        if self._radii is None:
            objects = self._model.objects
            names = tuple(n for n, o in objects.items() if not o.is_assembly)
            radii = np.array([bounding_radius(objects[n]) for n in names], dtype=np.float64)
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
        names, radii = self.radii()
        get1 = net.get1
        if self._centres is None or self._grid is None:
            self._centres = np.array([[p[0][3], p[1][3], p[2][3]] for p in (get1(n, "pose") for n in names)],
                                     dtype=np.float64).reshape(len(names), 3)
            self._grid = SphereGrid(self._centres, radii)
            self._posed.clear()  # from now on every change is a move
        elif self._stale:
            index = self.index()
            for name in self._stale:
                row = index.get(name)
                if row is not None:
                    p = get1(name, "pose")
                    self._centres[row] = (p[0][3], p[1][3], p[2][3])
                    self._grid.move(row, self._centres[row])
        self._stale.clear()
        return self._centres

    def near(self, net: Network, point: np.ndarray, distance: float) -> np.ndarray:
        """The rows of the primitives whose spheres come within ``distance`` of ``point`` (in ``net``'s poses).

        Exactly the rows ``j`` with ``|centres[j] - point| <= distance + radii[j]``,
        ascending, found from the grid: what it costs grows with the bodies near, not
        with the assembly.
        """
        centres = self.centres(net)
        if self._grid is None:  # not reached: centres() builds it
            raise RuntimeError("the broad-phase grid was not built")
        return self._grid.near(centres, point, distance)
