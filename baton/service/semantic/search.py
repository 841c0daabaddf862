"""Minimum-cost paths on the semantic graph (paper Sec. IV-C): Dijkstra, with arc filters.

Two implementations of the same algorithm: a heap-based Dijkstra in Python that stops at
the target (lowest latency on small graphs such as the paper's), and scipy's compiled
Dijkstra over the CSR matrix for large graphs. Both return a minimum-cost path.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass

import numpy as np
from scipy.sparse.csgraph import dijkstra

from baton.schemas.errors import NoPlan
from baton.schemas.wire import CostModel
from baton.service.semantic.graph import SemanticGraph, Weighted

SMALL_GRAPH_ARCS = 4096
"""Graphs with at most this many arcs are searched with the early-exit Python Dijkstra."""


@dataclass(frozen=True)
class Path:
    cost: float
    nodes: tuple[int, ...]
    """Node indices from source to target inclusive."""
    distances: tuple[float, ...]
    """Cost from the source to each node of ``nodes``."""


def shortest_path(
    graph: SemanticGraph,
    source: int,
    target: int,
    *,
    costs: CostModel | None = None,
    excluded: set[tuple[int, int]] | frozenset[tuple[int, int]] = frozenset(),
) -> Path:
    """The minimum-cost path from ``source`` to ``target`` avoiding ``excluded`` arcs.

    Raises :class:`NoPlan` when the target cannot be reached. Ties between equal-cost
    paths are broken deterministically (fixed arc order, node index on equal distance).
    """
    if source == target:
        return Path(0.0, (source,), (0.0,))
    weighted = graph.weighted(costs)
    if graph.num_arcs <= SMALL_GRAPH_ARCS:
        found = _heap_dijkstra(weighted.adjacency, source, target, excluded)
    else:
        found = _scipy_dijkstra(graph, weighted, source, target, excluded)
    if found is None:
        raise NoPlan(
            f"no sequence of moves and grasp transitions takes object {graph.object_id!r} "
            f"from {graph.state(source)} to {graph.state(target)}"
            + (f" with {len(excluded)} arc(s) excluded" if excluded else "")
        )
    return found


def _heap_dijkstra(
    adjacency: tuple[list[int], list[int], list[float]],
    source: int,
    target: int,
    excluded: set[tuple[int, int]] | frozenset[tuple[int, int]],
) -> Path | None:
    indptr, targets, weights = adjacency
    inf = float("inf")
    dist = [inf] * (len(indptr) - 1)
    pred = [-1] * len(dist)
    dist[source] = 0.0
    heap = [(0.0, source)]
    pop, push = heapq.heappop, heapq.heappush
    while heap:
        d, u = pop(heap)
        if d > dist[u]:
            continue  # a stale entry
        if u == target:
            nodes = [target]
            while nodes[-1] != source:
                nodes.append(pred[nodes[-1]])
            nodes.reverse()
            return Path(d, tuple(nodes), tuple(dist[n] for n in nodes))
        for k in range(indptr[u], indptr[u + 1]):
            v = targets[k]
            nd = d + weights[k]
            if nd < dist[v] and not (excluded and (u, v) in excluded):
                dist[v] = nd
                pred[v] = u
                push(heap, (nd, v))
    return None


def _scipy_dijkstra(
    graph: SemanticGraph,
    weighted: Weighted,
    source: int,
    target: int,
    excluded: set[tuple[int, int]] | frozenset[tuple[int, int]],
) -> Path | None:
    matrix = weighted.matrix
    if excluded:
        matrix = graph.matrix(weighted.weights, graph.arc_mask(set(excluded)))
    dist, pred = dijkstra(matrix, directed=True, indices=source, return_predecessors=True)
    if not np.isfinite(dist[target]):
        return None
    nodes = [target]
    while nodes[-1] != source:
        nodes.append(int(pred[nodes[-1]]))
    nodes.reverse()
    return Path(float(dist[target]), tuple(nodes), tuple(dist[nodes].tolist()))
