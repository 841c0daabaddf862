"""Semantic search candidates side by side (issue 12): the same pairs, the same costs.

    python -m tests.benchmarks.bench_semantic_search [--size large|huge] [--pairs 100]
                                                     [--slow-pairs 30]

On one synthetic database (``bench_semantic``'s sizes) it times, per random state pair:
``astar`` (Baton's search: compiled A* with the (end-effector, workspace) quotient bound),
``scipy-full`` (scipy's Dijkstra from the source over the whole graph: the search before),
``scipy-bidir`` (scipy's Dijkstra with ``limit`` from both ends, limits doubled until the
two balls certify the optimum), and, when installed, ``igraph`` and ``rustworkx`` (both
stop at the target). Every candidate's costs are checked against ``astar``'s. The slow
candidates run on the first ``--slow-pairs`` pairs only.
"""

from __future__ import annotations

import argparse
import importlib.util
import resource
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np


def _percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q * (len(ordered) - 1)))]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--size", default="large", choices=["large", "huge"])
    parser.add_argument("--pairs", type=int, default=100)
    parser.add_argument("--slow-pairs", type=int, default=30)
    args = parser.parse_args()

    from scipy.sparse.csgraph import dijkstra

    from baton.service.database import load_database, write_sqlite
    from baton.service.database.synth import synthesize
    from baton.service.semantic.graph import SemanticGraph
    from baton.service.semantic.search import astar_path
    from tests.benchmarks.bench_semantic import SIZES

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / f"{args.size}.db"
        write_sqlite(synthesize(seed=1, **SIZES[args.size]), path)  # type: ignore[arg-type]
        db = load_database(path).db
    graph = SemanticGraph.build(db, db.objects[0].id)
    weighted = graph.weighted(None)
    matrix = weighted.matrix
    transposed = matrix.T.tocsr()
    w_max = float(weighted.weights.max())
    rng = np.random.default_rng(7)
    pairs = [
        tuple(int(x) for x in rng.integers(graph.num_states, size=2)) for _ in range(args.pairs)
    ]
    astar_path(graph, weighted, 0, 0)  # compile (or load the cached kernel)

    def astar(s: int, t: int) -> float:
        found = astar_path(graph, weighted, s, t)
        return np.inf if found is None else found.cost

    def scipy_full(s: int, t: int) -> float:
        return float(dijkstra(matrix, directed=True, indices=s)[t])

    def scipy_bidir(s: int, t: int) -> float:
        # Nodes within a limit are exact; a path of cost C with no node inside both balls
        # costs more than a + b - w_max, so a meeting cost below that bound is optimal.
        a = b = 2.0 * w_max
        cap = w_max * graph.num_states  # no simple path costs more
        while True:
            forward = dijkstra(matrix, directed=True, indices=s, limit=a)
            if np.isfinite(forward[t]) or a >= cap:
                return float(forward[t])
            backward = dijkstra(transposed, directed=True, indices=t, limit=b)
            best = float(np.min(forward + backward))
            if best <= a + b - w_max:
                return best
            grow_forward = np.isfinite(forward).sum() <= np.isfinite(backward).sum()
            if grow_forward or b >= cap:
                a *= 2.0
            else:
                b *= 2.0

    candidates: list[tuple[str, Callable[[int, int], float], int]] = [
        ("astar", astar, args.pairs),
        ("scipy-full", scipy_full, args.slow_pairs),
        ("scipy-bidir", scipy_bidir, args.slow_pairs),
    ]
    src = np.repeat(np.arange(graph.num_states), np.diff(matrix.indptr))
    if importlib.util.find_spec("igraph"):
        import igraph

        t0 = time.perf_counter()
        ig = igraph.Graph(
            n=graph.num_states, edges=np.column_stack([src, matrix.indices]), directed=True
        )
        weights = matrix.data.tolist()
        print(f"igraph: graph built in {time.perf_counter() - t0:.2f} s")

        def igraph_search(s: int, t: int) -> float:
            if s == t:
                return 0.0
            edges = ig.get_shortest_path(s, t, weights=weights, output="epath")
            return sum(weights[e] for e in edges) if edges else np.inf

        candidates.append(("igraph", igraph_search, args.slow_pairs))
    if importlib.util.find_spec("rustworkx"):
        import rustworkx as rx

        t0 = time.perf_counter()
        rg = rx.PyDiGraph()
        rg.add_nodes_from(range(graph.num_states))
        rg.add_edges_from(
            list(zip(src.tolist(), matrix.indices.tolist(), matrix.data.tolist(), strict=True))
        )
        print(f"rustworkx: graph built in {time.perf_counter() - t0:.2f} s")

        def rustworkx_search(s: int, t: int) -> float:
            found = rx.digraph_dijkstra_shortest_path_lengths(rg, s, edge_cost_fn=float, goal=t)
            return 0.0 if s == t else float(found[t]) if t in found else np.inf

        candidates.append(("rustworkx", rustworkx_search, args.slow_pairs))

    print(f"{args.size}: {graph.num_states} states, {graph.num_arcs} arcs")
    print(
        f"{'search':<12} {'pairs':>5} {'p50 ms':>9} {'p99 ms':>9} {'found':>6} {'same':>5} {'RSS MB':>7}"
    )
    reference: list[float] = []
    for name, search, n in candidates:
        times, costs = [], []
        for s, t in pairs[:n]:
            t0 = time.perf_counter()
            costs.append(search(s, t))
            times.append(time.perf_counter() - t0)
        if name == "astar":
            reference = costs
        same = all(
            (np.isinf(a) and np.isinf(b)) or bool(np.isclose(a, b))
            for a, b in zip(costs, reference, strict=False)
        )
        rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
        print(
            f"{name:<12} {n:>5} {statistics.median(times) * 1e3:>9.3f} "
            f"{_percentile(times, 0.99) * 1e3:>9.3f} {int(np.isfinite(costs).sum()):>6} "
            f"{'yes' if same else 'NO':>5} {rss:>7.0f}"
        )
    print("(RSS is the process peak so far: candidates run in order, each adding its own graph)")


if __name__ == "__main__":
    main()
