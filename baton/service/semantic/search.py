"""Minimum-cost paths on the semantic graph (paper Sec. IV-C), with arc filters.

Two exact searches that stop at the target: a heap-based Dijkstra in Python (lowest
latency on small graphs such as the paper's, no compiled call to make), and an A*
(:mod:`.astar`) for large graphs, compiled by numba (:mod:`.kernels`) once
:func:`load_compiled` has run (a service's :func:`warm_up` runs it), interpreted until then
up to :data:`INTERPRETED_POPS` heap entries per search (a one-shot process makes its plan
without paying about 0.6 s for numba). The A* heuristic of a state is the largest of three
lower bounds of its remaining cost, each consistent (it drops by at most an arc's weight
along an arc), so the first time the target is taken from the heap its cost is minimal:

* the least cost from the state's (end-effector, workspace) class to the target's in the
  quotient graph (every path of the graph maps to a path there that costs no more);
* the least transition weight, when the grasp still has to change;
* ``move`` times the workspace hops to the target's workspace, plus the least total
  transition weight from the state's grasp to the target's in the grasp graph (a path's
  moves and its transitions are separate parts of its cost; moves never change the grasp
  and transitions never change the workspace).

Ties go to the lowest node index in both searches.
"""

from __future__ import annotations

import heapq
import math
import threading
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from baton.schemas.errors import NoPlan
from baton.schemas.wire import CostModel
from baton.service.semantic.astar import astar as interpreted_astar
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
    arcs: tuple[float, ...]
    """The cost of each arc of the path, in order: the arc's own weight, where differences
    of ``distances`` lose the low digits beside large costs (1000000000.1 - 1e9 is
    0.10000002384185791)."""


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
        return Path(0.0, (source,), (0.0,), ())
    found = _search(graph, graph.weighted(costs), source, target, excluded)
    if found is None:
        raise NoPlan(
            f"no sequence of moves and grasp transitions takes object {graph.object_id!r} "
            f"from {graph.state(source)} to {graph.state(target)}"
            + (f" with {len(excluded)} arc(s) excluded" if excluded else "")
        )
    return found


def shortest_cycle(
    graph: SemanticGraph,
    node: int,
    *,
    costs: CostModel | None = None,
    excluded: set[tuple[int, int]] | frozenset[tuple[int, int]] = frozenset(),
) -> Path:
    """The least-cost path of at least one arc from ``node`` back to ``node``.

    The plan for an object that must go elsewhere within its own state (a new pose in the
    same workspace and grasp): from a resting state that is at least a pick and a place.
    Every arc leaving ``node`` is tried, followed by the least-cost path back; ties go to the
    first such arc in CSR order. Raises :class:`NoPlan` when no arc leads back.
    """
    weighted = graph.weighted(costs)
    best: Path | None = None
    lo, hi = int(graph.arc_indptr[node]), int(graph.arc_indptr[node + 1])
    for k in range(lo, hi):
        v = int(graph.arc_target[k])
        w = float(weighted.weights[k])
        if (node, v) in excluded or (best is not None and w >= best.cost):
            continue
        back = (
            Path(0.0, (v,), (0.0,), ())
            if v == node
            else _search(graph, weighted, v, node, excluded)
        )
        if back is None or (best is not None and w + back.cost >= best.cost):
            continue
        nodes = (node, *back.nodes) if v != node else (node, node)
        best = Path(w + back.cost, nodes, (0.0, *(w + d for d in back.distances)), (w, *back.arcs))
    if best is None:
        raise NoPlan(
            f"object {graph.object_id!r} must move within state {graph.state(node)}, but no "
            "sequence of moves and grasp transitions leaves that state and comes back"
            + (f" with {len(excluded)} arc(s) excluded" if excluded else "")
        )
    return best


def _search(
    graph: SemanticGraph,
    weighted: Weighted,
    source: int,
    target: int,
    excluded: set[tuple[int, int]] | frozenset[tuple[int, int]],
) -> Path | None:
    if graph.num_arcs <= SMALL_GRAPH_ARCS:
        if excluded:
            return _heap_dijkstra(weighted.adjacency, source, target, excluded)
        return _tree_path(weighted, source, target)
    return astar_path(graph, weighted, source, target, excluded)


_MAX_TREES = 256
"""Shortest-path trees kept per cost model of a small graph (one per source asked for)."""


def _tree_path(weighted: Weighted, source: int, target: int) -> Path | None:
    """The path from the source's shortest-path tree (computed once per source and kept).

    The tree is the heap Dijkstra run to the end: nodes are taken from the heap in the same
    order as by the early-exit search, and a taken node's predecessor never changes, so the
    path is the one :func:`_heap_dijkstra` returns.
    """
    tree = weighted.trees.get(source)
    if tree is None:
        tree = _heap_tree(weighted.adjacency, source)
        if len(weighted.trees) >= _MAX_TREES:
            weighted.trees.clear()
        weighted.trees[source] = tree
    dist, pred, via = tree
    cost = dist[target]
    if cost == float("inf"):
        return None
    return _walk_back(dist, pred, via, source, target, cost)


def _walk_back(
    dist: list[float], pred: list[int], via: list[float], source: int, target: int, cost: float
) -> Path:
    """The path to ``target`` read back along the predecessors (``via``: the weight of the
    arc each node was reached by)."""
    nodes = [target]
    while nodes[-1] != source:
        nodes.append(pred[nodes[-1]])
    nodes.reverse()
    return Path(
        cost, tuple(nodes), tuple([dist[n] for n in nodes]), tuple([via[n] for n in nodes[1:]])
    )


def _heap_tree(
    adjacency: tuple[list[int], list[int], list[float]], source: int
) -> tuple[list[float], list[int], list[float]]:
    """Distances, predecessors and the weights of the arcs they were reached by, from
    ``source`` to every node (heap Dijkstra to the end)."""
    indptr, targets, weights = adjacency
    inf = float("inf")
    dist = [inf] * (len(indptr) - 1)
    pred = [-1] * len(dist)
    via = [0.0] * len(dist)
    dist[source] = 0.0
    heap = [(0.0, source)]
    pop, push = heapq.heappop, heapq.heappush
    while heap:
        d, u = pop(heap)
        if d > dist[u]:
            continue  # a stale entry
        for k in range(indptr[u], indptr[u + 1]):
            v = targets[k]
            w = weights[k]
            nd = d + w
            if nd < dist[v]:
                dist[v] = nd
                pred[v] = u
                via[v] = w
                push(heap, (nd, v))
    return dist, pred, via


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
    via = [0.0] * len(dist)
    dist[source] = 0.0
    heap = [(0.0, source)]
    pop, push = heapq.heappop, heapq.heappush
    while heap:
        d, u = pop(heap)
        if d > dist[u]:
            continue  # a stale entry
        if u == target:
            return _walk_back(dist, pred, via, source, target, d)
        for k in range(indptr[u], indptr[u + 1]):
            v = targets[k]
            w = weights[k]
            nd = d + w
            if nd < dist[v] and not (excluded and (u, v) in excluded):
                dist[v] = nd
                pred[v] = u
                via[v] = w
                push(heap, (nd, v))
    return None


_LAST_GENERATION = int(np.iinfo(np.int32).max) - 1
"""The stamp after which a scratch set is reset (its stamps are int32)."""

_NO_ARCS: npt.NDArray[np.int64] = np.zeros(0, dtype=np.int64)
_NO_ARCS.flags.writeable = False


class _Scratch:
    """One search's arrays for one graph size (valid where ``stamp == generation``)."""

    def __init__(self, n: int) -> None:
        self.dist = np.empty(n, dtype=np.float64)
        self.pred = np.empty(n, dtype=np.int32)
        self.via = np.empty(n, dtype=np.int64)
        self.stamp = np.zeros(n, dtype=np.int32)
        self.generation = 0

    def next_generation(self) -> int:
        if self.generation >= _LAST_GENERATION:
            self.stamp.fill(0)
            self.generation = 0
        self.generation += 1
        return self.generation


_MAX_POOLED = 8
"""Idle scratch sets kept per graph size (one per concurrent search is ever needed)."""

_pools: dict[int, list[_Scratch]] = {}


def _take_scratch(n: int) -> _Scratch:
    """The most recently returned scratch set for ``n`` nodes (its arrays still in cache:
    a service's workers take turns, so a per-thread set would be cold), or a new one."""
    pool = _pools.setdefault(n, [])
    try:
        return pool.pop()
    except IndexError:
        return _Scratch(n)


def _give_back(scratch: _Scratch) -> None:
    pool = _pools.setdefault(scratch.dist.size, [])
    if len(pool) < _MAX_POOLED:
        pool.append(scratch)


INTERPRETED_POPS = 20_000
"""Heap entries an interpreted A* search may take (a few tens of milliseconds) before the
search is made again, compiled, and every later one is compiled too."""

_compiled: Callable[..., tuple[float, npt.NDArray[np.int32]]] | None = None
_compile_lock = threading.Lock()


def load_compiled(graph: SemanticGraph, weighted: Weighted) -> None:
    """Make every later large-graph search the compiled A* (imports numba, then loads the
    kernel from numba's on-disk cache, or compiles it: seconds the first time on a machine).
    ``graph``/``weighted``: a graph whose arrays' types the first call compiles for (every
    graph's are the same)."""
    global _compiled
    with _compile_lock:
        if _compiled is None:
            from baton.service.semantic.kernels import astar

            _run(astar, graph, weighted, 0, 0, _NO_ARCS, -1)  # the first call loads it
            _compiled = astar


def warm_up(graph: SemanticGraph, costs: CostModel | None = None) -> None:
    """Make the first search of a large graph as fast as the next ones.

    Loads the compiled A* (:func:`load_compiled`) and builds the default cost model's
    weights, so that a service pays this when it loads a database rather than on its first
    request (``costs``: the service's default cost model). Nothing to do for small graphs.
    """
    if graph.num_arcs > SMALL_GRAPH_ARCS and graph.num_states:
        load_compiled(graph, graph.weighted(costs))


def astar_path(
    graph: SemanticGraph,
    weighted: Weighted,
    source: int,
    target: int,
    excluded: set[tuple[int, int]] | frozenset[tuple[int, int]] = frozenset(),
) -> Path | None:
    """The A* search (any graph size); None when the target is unreachable.

    Compiled once :func:`load_compiled` has run; before that interpreted, and compiled from
    the first search that takes more than :data:`INTERPRETED_POPS` heap entries.
    """
    if source != target and not graph.in_degree[target]:
        return None  # nothing leads to the target
    skipped = graph.arc_positions(excluded) if excluded else _NO_ARCS
    if _compiled is None:
        found = _run(interpreted_astar, graph, weighted, source, target, skipped, INTERPRETED_POPS)
        if found is not _OUT_OF_POPS:
            return found
        load_compiled(graph, weighted)
    assert _compiled is not None
    return _run(_compiled, graph, weighted, source, target, skipped, -1)


_OUT_OF_POPS = Path(math.nan, (), (), ())
"""What :func:`_run` returns when the search took its budget of heap entries."""


def _run(
    kernel: Callable[..., tuple[float, npt.NDArray[np.int32]]],
    graph: SemanticGraph,
    weighted: Weighted,
    source: int,
    target: int,
    skipped: npt.NDArray[np.int64],
    pop_budget: int,
) -> Path | None:
    node_class = graph.node_class
    bound = weighted.class_bound(int(node_class[target]))
    workspace_bound = weighted.workspace_bound(graph, int(graph.state_workspace[target]))
    grasp_distance = weighted.grasp_distance(int(graph.state_grasp[target]))
    scratch = _take_scratch(graph.num_states)
    try:
        cost, nodes = kernel(
            weighted.indptr,
            weighted.indices,
            weighted.weights,
            source,
            target,
            node_class,
            bound,
            graph.state_grasp,
            weighted.min_transition,
            skipped,
            graph.state_workspace,
            workspace_bound,
            grasp_distance,
            scratch.dist,
            scratch.pred,
            scratch.via,
            scratch.stamp,
            scratch.next_generation(),
            pop_budget,
        )
        if cost == np.inf:
            return None
        if math.isnan(cost):
            return _OUT_OF_POPS
        distances = tuple(scratch.dist[nodes].tolist())
        arcs = tuple(weighted.weights[scratch.via[nodes[1:]]].tolist())
    finally:
        _give_back(scratch)
    return Path(float(cost), tuple(nodes.tolist()), distances, arcs)
