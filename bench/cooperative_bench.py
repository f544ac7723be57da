"""Benchmark of the cooperative order: time to the first 100 sets on large contact graphs.

Run by hand from the repository root:
``python -m bench.cooperative_bench [--repeat N] [--sets N]``.

- :func:`stack` -- a column of blocks, each against the next, the bottom one stationary.
- :func:`grid` -- a square grid of blocks, against along rows and fit along columns,
  every tenth row attached pairwise, a corner stationary.
- :func:`measure` -- best time of ``repeat`` runs of a callable.
- :func:`main` -- prints, per graph, the time to the first sets of the cooperative
  order for a body in the middle, the baseline (one networkx breadth-first search of
  the whole graph, measured in the same run) and their ratio, then how the time grows
  from 1,000 to 10,000 bodies.
"""

from __future__ import annotations

import argparse
import functools
import itertools
import math

import networkx as nx

from bench.timing import best_of
from kr.search.cooperative import cooperative_order

__all__ = ["stack", "grid", "main"]


def stack(n: int) -> tuple[nx.MultiGraph, str, set[str]]:
    """A stack of ``n`` blocks; returns the graph, the middle body and the stationary set."""
    graph = nx.MultiGraph()
    names = [f"B{i}" for i in range(n)]
    graph.add_nodes_from(names)
    graph.add_edges_from(itertools.pairwise(names), kind="against")
    return graph, names[n // 2], {names[0]}


def grid(n: int) -> tuple[nx.MultiGraph, str, set[str]]:
    """A grid of about ``n`` blocks; returns the graph, the middle body, the stationary set."""
    side = math.isqrt(n)
    name = [[f"B{r}_{c}" for c in range(side)] for r in range(side)]
    graph = nx.MultiGraph()
    graph.add_nodes_from(itertools.chain.from_iterable(name))
    for r, c in itertools.product(range(side), range(side)):
        if c + 1 < side:
            kind = "attached" if r % 10 == 0 and c % 2 == 0 else "against"
            graph.add_edge(name[r][c], name[r][c + 1], kind=kind)
        if r + 1 < side:
            graph.add_edge(name[r][c], name[r + 1][c], kind="fit")
    # Same residue mod 10 at every size, so the middle sees the same neighbourhood.
    middle = side // 2 // 10 * 10 + 5
    return graph, name[middle][middle], {name[0][0]}


def _first_sets(graph: nx.MultiGraph, body: str, stationary: set[str], limit: int) -> list[tuple[str, ...]]:
    return list(cooperative_order(graph, body, stationary, limit=limit))


def _bfs(graph: nx.MultiGraph, body: str) -> list[tuple[str, str]]:
    return list(nx.bfs_edges(graph, body))


def main() -> None:
    """Time the first sets of the cooperative order against a whole-graph BFS."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--sets", type=int, default=100)
    args = parser.parse_args()

    print(f"{'graph':<14}{'bodies':>8}{'first sets ms':>15}{'BFS ms':>10}{'ratio':>9}")
    times: dict[tuple[str, int], float] = {}
    for shape, build in (("stack", stack), ("grid", grid)):
        for n in (1_000, 10_000):
            graph, body, stationary = build(n)
            first_sets = functools.partial(_first_sets, graph, body, stationary, args.sets)
            got = len(first_sets())
            order = best_of(first_sets, args.repeat)
            bfs = best_of(functools.partial(_bfs, graph, body), args.repeat)
            times[shape, n] = order
            print(
                f"{shape:<14}{graph.number_of_nodes():>8}{order * 1e3:>15.2f}"
                f"{bfs * 1e3:>10.2f}{order / bfs:>9.3f}"
                + ("" if got == args.sets else f"  (only {got} sets)")
            )
    for shape in ("stack", "grid"):
        growth = times[shape, 10_000] / times[shape, 1_000]
        print(f"{shape}: 10x the bodies, first-sets time x{growth:.2f}")


if __name__ == "__main__":
    main()
