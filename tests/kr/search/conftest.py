"""Random contact graphs for the search tests (groups, cooperative order, contact tree).

- :data:`KINDS` -- the edge kinds drawn: contacts and the two joining kinds.
- :func:`contact_problems` -- a small random contact MultiGraph of bodies ``B0..``,
  parallel edges allowed, with a stationary set and a root body.

Test modules import them as ``from tests.kr.search.conftest import ...``.
"""

from __future__ import annotations

import networkx as nx
from hypothesis import strategies as st

KINDS = ["against", "fit", "thread", "attached", "rigid"]


@st.composite
def contact_problems(draw: st.DrawFn, max_bodies: int = 7, max_edges: int = 14,
                     kinds: list[str] | None = None) -> tuple[nx.MultiGraph, str, set[str]]:
    """A random contact graph (each edge a ``kind`` and a ``relation`` name), a root body, a stationary set."""
    n = draw(st.integers(1, max_bodies))
    names = [f"B{i}" for i in range(n)]
    graph = nx.MultiGraph()
    graph.add_nodes_from(names)
    pairs = st.tuples(st.sampled_from(names), st.sampled_from(names), st.sampled_from(kinds or KINDS))
    for u, v, kind in draw(st.lists(pairs, max_size=max_edges)):
        if u != v:
            graph.add_edge(u, v, kind=kind, relation=f"r{graph.number_of_edges()}")
    stationary = draw(st.sets(st.sampled_from(names), max_size=2))
    return graph, draw(st.sampled_from(names)), stationary
