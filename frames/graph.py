"""The network's graph: a networkx ``MultiDiGraph`` whose edges carry no data, kept lean.

- :class:`FrameGraph` -- what :class:`~frames.network.Network` keeps its edges in: one
  node per frame, one edge ``(frame, value, key=slot)`` per value of a frame-valued
  slot. Read through networkx as any ``MultiDiGraph`` (the network hands out a frozen
  view); changed only by the network, through :meth:`~FrameGraph.add_frame`,
  :meth:`~FrameGraph.drop_frame`, :meth:`~FrameGraph.link` and
  :meth:`~FrameGraph.unlink`.

Why not networkx's own ``add_edge``: it gives every edge a new key dict and a new
attribute dict, about 250 bytes, and a knowledge base of 100,000 bodies has ten million
edges. Here no edge or node has attributes, so they all share one empty read-only
mapping, and the keys between two frames are one shared read-only mapping per set of
slot names (``{"ako": {}}`` for every ako edge). networkx reads these as it reads its
own dicts; a copy made through networkx (``graph.copy()``, ``nx.MultiDiGraph(graph)``)
is an ordinary graph with dicts of its own.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from types import MappingProxyType
from typing import Any

import networkx as nx

__all__ = ["FrameGraph", "NO_DATA"]

#: The attributes of every node and edge: none, and not to be added to.
NO_DATA: Mapping[str, Any] = MappingProxyType({})


class FrameGraph(nx.MultiDiGraph):
    """A ``MultiDiGraph`` of frames whose nodes and edges share their (empty) data."""

    def __init__(self, incoming_graph_data: Any = None, **attr: Any) -> None:
        super().__init__(incoming_graph_data, **attr)
        self._keysets: dict[tuple[str, ...], Mapping[str, Mapping[str, Any]]] = {}
        # networkx's own names for these sit behind data descriptors, slow to read.
        self._out: dict[str, dict[str, Mapping[str, Any]]] = self._succ
        self._in: dict[str, dict[str, Mapping[str, Any]]] = self._pred
        self._data: dict[str, Mapping[str, Any]] = self._node

    def _keyset(self, keys: tuple[str, ...]) -> Mapping[str, Mapping[str, Any]]:
        found = self._keysets.get(keys)
        if found is None:
            found = self._keysets[keys] = MappingProxyType(dict.fromkeys(keys, NO_DATA))
        return found

    def _changed(self) -> None:
        cache = self.__dict__.get("__networkx_cache__")
        if cache:
            cache.clear()

    def add_frame(self, name: str, edges: Iterable[tuple[str, str, str]] = ()) -> None:
        """A node for the new frame ``name``, then its ``edges`` (as :meth:`link_many`)."""
        self._out[name] = {}
        self._in[name] = {}
        self._data[name] = NO_DATA
        if edges:
            self.link_many(edges)
        else:
            self._changed()

    def add_new_frame(self, name: str, kinds: tuple[str, ...], refs: list[tuple[str, str]]) -> None:
        """A node for the new frame ``name`` with its edges: ``ako`` to each of ``kinds`` and
        ``instance`` back, then ``(name, value, slot)`` for each ``(value, slot)`` of ``refs``.

        The edges :meth:`add_frame` makes of the same list (``ako`` and ``instance`` of each
        kind in turn, then the refs), in the same order, built in one pass: nothing else
        can lie between a new frame and its neighbours yet.
        """
        keysets = self._keysets
        out: dict[str, Mapping[str, Mapping[str, Any]]] = {}
        into: dict[str, Mapping[str, Mapping[str, Any]]] = {}
        succ_of, pred_of = self._out, self._in
        ako = keysets.get(("ako",)) or self._keyset(("ako",))
        instance = keysets.get(("instance",)) or self._keyset(("instance",))
        for kind in kinds:
            out[kind] = ako
            into[kind] = instance
        for v, key in refs:
            keys = out.get(v)
            if keys is None:
                out[v] = keysets.get((key,)) or self._keyset((key,))
            elif key not in keys:
                out[v] = self._keyset((*keys, key))
        if name in out:  # a frame naming itself: its own edges in both tables
            into[name] = out[name]
        succ_of[name] = out
        pred_of[name] = into
        self._data[name] = NO_DATA
        for kind in kinds:
            succ_of[kind][name] = instance
        for v, keys in out.items():
            if v != name:
                pred_of[v][name] = keys
        self._changed()

    def drop_frame(self, name: str) -> None:
        """Remove the node ``name`` and any edge left at it."""
        out, into = self._out, self._in
        for v in list(out[name]):
            del into[v][name]
        for u in list(into[name]):
            out[u].pop(name, None)
        del out[name], into[name], self._data[name]
        self._changed()

    def link(self, u: str, v: str, key: str) -> None:
        """Add the edge ``(u, v, key)`` (after the other keys between ``u`` and ``v``)."""
        succ = self._out[u]
        keys = succ.get(v)
        if keys is None:
            new = self._keyset((key,))
        elif key in keys:
            return
        else:
            new = self._keyset((*keys, key))
        succ[v] = new
        self._in[v][u] = new
        self._changed()

    def link_many(self, edges: Iterable[tuple[str, str, str]]) -> None:
        """:meth:`link` each edge, in order."""
        succ_of, pred_of, keysets = self._out, self._in, self._keysets
        for u, v, key in edges:
            succ = succ_of[u]
            keys = succ.get(v)
            if keys is None:
                new = keysets.get((key,)) or self._keyset((key,))
            elif key in keys:
                continue
            else:
                new = self._keyset((*keys, key))
            succ[v] = new
            pred_of[v][u] = new
        self._changed()

    def unlink(self, u: str, v: str, key: str) -> None:
        """Remove the edge ``(u, v, key)``; the other keys between ``u`` and ``v`` keep their order."""
        succ = self._out[u]
        rest = tuple(k for k in succ[v] if k != key)
        if rest:
            succ[v] = self._in[v][u] = self._keyset(rest)
        else:
            del succ[v], self._in[v][u]
        self._changed()
