"""Property tests: Dijkstra on SemanticGraph agrees with an independent brute force."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.sparse.csgraph import dijkstra

from baton.schemas.common import State
from baton.schemas.database import Database
from baton.schemas.errors import NoPlan
from baton.schemas.wire import CostModel
from baton.service.semantic import search
from baton.service.semantic.actions import simplify
from baton.service.semantic.graph import SemanticGraph
from baton.service.semantic.search import SMALL_GRAPH_ARCS, shortest_path
from tests.service.semantic.brute import bellman_ford, contract_arcs


@st.composite
def databases(draw):
    n_ws = draw(st.integers(1, 5))
    ws_ids = [f"w{i}" for i in range(n_ws)]
    adjacency = {w: [] for w in ws_ids}
    for i in range(n_ws):
        for j in range(i + 1, n_ws):
            if draw(st.booleans()):
                adjacency[ws_ids[i]].append(ws_ids[j])
    n_ee = draw(st.integers(2, 4))
    ees = []
    for i in range(n_ee):
        movable = True if i == 0 else draw(st.booleans())
        reach = draw(st.lists(st.sampled_from(ws_ids), min_size=1, max_size=n_ws, unique=True))
        ees.append({"id": f"e{i}", "movable": movable, "workspaces": reach})
    grasps = []
    for e in ees:
        for k in range(draw(st.integers(1, 3))):
            grasps.append({"id": f"g_{e['id']}_{k}", "object": "obj", "end_effector": e["id"]})
    movable = {e["id"]: e["movable"] for e in ees}
    for g in grasps:
        options = [
            h["id"]
            for h in grasps
            if h["end_effector"] != g["end_effector"]
            and (movable[g["end_effector"]] or movable[h["end_effector"]])
        ]
        chosen = draw(st.lists(st.sampled_from(options), unique=True)) if options else []
        g["transitions"] = [
            {"to": t, "cost": draw(st.sampled_from([0.0, 0.5, 3.0]))} for t in chosen
        ]
    return Database.model_validate(
        {
            "format": "baton-db/1",
            "name": "random",
            "objects": [{"id": "obj"}],
            "end_effectors": ees,
            "workspaces": [{"id": w, "adjacent": adjacency[w]} for w in ws_ids],
            "grasps": grasps,
        }
    )


def _key(s: State) -> tuple[str, str, str]:
    return (s.end_effector, s.grasp, s.workspace)


@settings(max_examples=150, deadline=None)
@given(db=databases(), data=st.data(), move=st.sampled_from([0.0, 1.0, 2.5]))
def test_dijkstra_matches_brute_force(db, data, move):
    graph = SemanticGraph.build(db, "obj")
    nodes, arcs = contract_arcs(db, "obj", move=move)
    assert graph.num_states == len(nodes) and graph.num_arcs == len(arcs)
    if not nodes:
        return
    ordered = sorted(nodes)
    source = data.draw(st.sampled_from(ordered))
    target = data.draw(st.sampled_from(ordered))
    excluded_keys = data.draw(st.sets(st.sampled_from(sorted(arcs)), max_size=4)) if arcs else set()
    s = graph.index_of(State(end_effector=source[0], grasp=source[1], workspace=source[2]))
    t = graph.index_of(State(end_effector=target[0], grasp=target[1], workspace=target[2]))
    excluded = {
        (graph.index_of(State.parse(":".join(a))), graph.index_of(State.parse(":".join(b))))
        for a, b in excluded_keys
    }
    expected = bellman_ford(nodes, arcs, source, frozenset(excluded_keys))[target]
    try:
        path = shortest_path(graph, s, t, costs=CostModel(move=move), excluded=excluded)
    except NoPlan:
        assert math.isinf(expected)
        return
    assert not math.isinf(expected)
    assert math.isclose(path.cost, expected, abs_tol=1e-9)
    total = 0.0
    for u, v in zip(path.nodes, path.nodes[1:], strict=False):
        key = (_key(graph.state(u)), _key(graph.state(v)))
        assert key in arcs, "path uses an arc the contract does not define"
        assert key not in excluded_keys, "path uses an excluded arc"
        total += arcs[key]
    assert math.isclose(total, path.cost, abs_tol=1e-9)
    actions = simplify(graph, path)
    assert math.isclose(sum(a.cost for a in actions), path.cost, abs_tol=1e-9)


@settings(max_examples=150, deadline=None)
@given(db=databases(), data=st.data(), move=st.sampled_from([0.0, 1.0, 2.5]), q=st.booleans())
def test_astar_matches_brute_force_and_the_heap_search(db, data, move, q):
    """The large-graph A*, interpreted and compiled, on small random graphs: the oracle's
    cost, the heap search's path."""
    graph = SemanticGraph.build(db, "obj")
    if not graph.num_states:
        return
    costs = CostModel(move=move, quality_weight=0.5 if q else 0.0)
    nodes, arcs = contract_arcs(db, "obj", move=move)
    ordered = sorted(nodes)
    source = data.draw(st.sampled_from(ordered))
    target = data.draw(st.sampled_from(ordered))
    excluded_keys = data.draw(st.sets(st.sampled_from(sorted(arcs)), max_size=4)) if arcs else set()
    s = graph.index_of(State(end_effector=source[0], grasp=source[1], workspace=source[2]))
    t = graph.index_of(State(end_effector=target[0], grasp=target[1], workspace=target[2]))
    excluded = {
        (graph.index_of(State.parse(":".join(a))), graph.index_of(State.parse(":".join(b))))
        for a, b in excluded_keys
    }
    weighted = graph.weighted(costs)
    heap = search._heap_dijkstra(weighted.adjacency, s, t, excluded)
    expected = bellman_ford(nodes, arcs, source, frozenset(excluded_keys))[target]
    skipped = graph.arc_positions(excluded) if excluded else search._NO_ARCS
    compiled = _compiled_kernel()
    for kernel in (search.interpreted_astar, compiled):  # the second with every bound cached
        fast = search._run(kernel, graph, weighted, s, t, skipped, -1)
        assert (fast is None) == (heap is None)
        if not q:
            assert math.isinf(expected) == (fast is None)
        if fast is None or heap is None:
            continue
        assert math.isclose(fast.cost, heap.cost, abs_tol=1e-9)
        if not q:
            assert math.isclose(fast.cost, expected, abs_tol=1e-9)
        assert fast.nodes[0] == s and fast.nodes[-1] == t
        steps = zip(fast.nodes, fast.nodes[1:], strict=False)
        assert len(fast.arcs) == len(fast.nodes) - 1
        for (u, v), du, dv, w in zip(
            steps, fast.distances, fast.distances[1:], fast.arcs, strict=False
        ):
            assert (u, v) not in excluded
            lo, hi = int(graph.arc_indptr[u]), int(graph.arc_indptr[u + 1])
            k = lo + [int(x) for x in graph.arc_target[lo:hi]].index(v)
            assert math.isclose(dv - du, float(weighted.weights[k]), abs_tol=1e-9)
            assert w == float(weighted.weights[k])  # the arc's own weight, exactly
        assert heap.arcs == tuple(
            min(
                float(weighted.weights[k])
                for k in range(int(graph.arc_indptr[u]), int(graph.arc_indptr[u + 1]))
                if int(graph.arc_target[k]) == v
            )
            for u, v in zip(heap.nodes, heap.nodes[1:], strict=False)
        )


def _compiled_kernel():  # type: ignore[no-untyped-def]
    from baton.service.semantic.kernels import astar

    return astar


def _large_graph() -> SemanticGraph:
    from baton.service.database.synth import synthesize

    db = synthesize(
        arms=2, surfaces=1, grid=(4, 4), grasps_per_end_effector=30, transition_density=0.1, seed=3
    )
    return SemanticGraph.build(db, db.objects[0].id)


def test_large_graphs_use_the_compiled_search_with_scipys_costs():
    """On a graph above the threshold, shortest_path gives scipy's full-Dijkstra costs."""
    graph = _large_graph()
    assert graph.num_arcs > SMALL_GRAPH_ARCS
    rng = np.random.default_rng(0)
    for costs in (None, CostModel(move=0.0), CostModel(move=2.0, quality_weight=1.0)):
        weighted = graph.weighted(costs)
        for _ in range(25):
            s, t = (int(x) for x in rng.integers(graph.num_states, size=2))
            dist = dijkstra(weighted.matrix, directed=True, indices=s)
            try:
                path = shortest_path(graph, s, t, costs=costs)
            except NoPlan:
                assert math.isinf(dist[t])
                continue
            assert math.isclose(path.cost, float(dist[t]), abs_tol=1e-9)
            steps = zip(path.nodes, path.nodes[1:], strict=False)
            total = sum(float(weighted.matrix[u, v]) for u, v in steps)
            assert math.isclose(total, path.cost, abs_tol=1e-9), "not a path of that cost"
            assert shortest_path(graph, s, t, costs=costs).nodes == path.nodes, "not repeatable"


def test_large_graph_exclusions_give_the_cost_without_those_arcs():
    graph = _large_graph()
    weighted = graph.weighted(None)
    rng = np.random.default_rng(1)
    checked = 0
    while checked < 10:
        s, t = (int(x) for x in rng.integers(graph.num_states, size=2))
        try:
            first = shortest_path(graph, s, t)
        except NoPlan:
            continue
        if len(first.nodes) < 2:
            continue
        excluded = {(first.nodes[0], first.nodes[1]), (first.nodes[-2], first.nodes[-1])}
        keep = np.ones(graph.num_arcs, dtype=bool)
        keep[graph.arc_positions(excluded)] = False
        dist = dijkstra(graph.matrix(weighted.weights, keep), directed=True, indices=s)
        try:
            second = shortest_path(graph, s, t, excluded=excluded)
        except NoPlan:
            assert math.isinf(dist[t])
        else:
            assert math.isclose(second.cost, float(dist[t]), abs_tol=1e-9)
            pairs = set(zip(second.nodes, second.nodes[1:], strict=False))
            assert not pairs & excluded
        checked += 1


def test_searches_are_deterministic_across_threads():
    """Concurrent searches (per-thread scratch arrays) give each thread the same answers."""
    from concurrent.futures import ThreadPoolExecutor

    graph = _large_graph()
    rng = np.random.default_rng(2)
    pairs = [tuple(int(x) for x in rng.integers(graph.num_states, size=2)) for _ in range(40)]

    def run(_: int) -> list[tuple[float, tuple[int, ...]] | None]:
        out: list[tuple[float, tuple[int, ...]] | None] = []
        for s, t in pairs:
            try:
                p = shortest_path(graph, s, t)
            except NoPlan:
                out.append(None)
            else:
                out.append((p.cost, p.nodes))
        return out

    with ThreadPoolExecutor(4) as pool:
        results = list(pool.map(run, range(4)))
    assert all(r == results[0] for r in results)


def test_bound_rows_on_demand_give_the_same_costs(monkeypatch):
    """Graphs too large for all-pairs bound tables compute each row when a search needs it."""
    from baton.service.semantic import graph as graph_module

    big = _large_graph()
    tables = big.weighted(None)
    assert tables._class_table is not None and tables._grasp_table is not None
    monkeypatch.setattr(graph_module, "_ALL_PAIRS_MAX", 0)
    small = _large_graph()
    rows = small.weighted(None)
    rng = np.random.default_rng(4)
    for _ in range(25):
        s, t = (int(x) for x in rng.integers(big.num_states, size=2))
        a = search.astar_path(big, tables, s, t)
        b = search.astar_path(small, rows, s, t)
        assert (a is None) == (b is None)
        if a is not None and b is not None:
            assert math.isclose(a.cost, b.cost, abs_tol=1e-9) and a.nodes == b.nodes
    assert rows._class_table is None and rows._grasp_table is None
    assert rows._bounds and rows._grasp_distances


def test_interpreted_and_compiled_searches_give_the_same_paths():
    """One source, two ways of running it: the same cost and nodes, exclusions included."""
    graph = _large_graph()
    weighted = graph.weighted(CostModel(move=0.5, quality_weight=0.3))
    compiled = _compiled_kernel()
    rng = np.random.default_rng(5)
    found = 0
    for _ in range(30):
        s, t = (int(x) for x in rng.integers(graph.num_states, size=2))
        first = search._run(compiled, graph, weighted, s, t, search._NO_ARCS, -1)
        excluded = set()
        if first is not None and len(first.nodes) > 1:
            excluded = {(first.nodes[0], first.nodes[1])}
            found += 1
        skipped = graph.arc_positions(excluded) if excluded else search._NO_ARCS
        for arcs in (search._NO_ARCS, skipped):
            a = search._run(search.interpreted_astar, graph, weighted, s, t, arcs, -1)
            b = search._run(compiled, graph, weighted, s, t, arcs, -1)
            assert a == b
    assert found > 10


def test_a_search_past_the_interpreted_budget_is_made_again_compiled(monkeypatch):
    """Before the compiled search is loaded, a search that takes more heap entries than the
    budget gives the compiled search's answer, and every later search is compiled."""
    graph = _large_graph()
    weighted = graph.weighted(None)
    rng = np.random.default_rng(6)
    pairs = [tuple(int(x) for x in rng.integers(graph.num_states, size=2)) for _ in range(10)]
    compiled = _compiled_kernel()
    expected = [search._run(compiled, graph, weighted, s, t, search._NO_ARCS, -1) for s, t in pairs]
    monkeypatch.setattr(search, "_compiled", None)
    monkeypatch.setattr(search, "INTERPRETED_POPS", 10**9)
    assert [search.astar_path(graph, weighted, s, t) for s, t in pairs] == expected
    assert search._compiled is None, "searches within the budget stay interpreted"
    s0, t0 = pairs[0]
    out = search._run(search.interpreted_astar, graph, weighted, s0, t0, search._NO_ARCS, 3)
    assert out is search._OUT_OF_POPS
    monkeypatch.setattr(search, "INTERPRETED_POPS", 3)
    assert [search.astar_path(graph, weighted, s, t) for s, t in pairs] == expected
    assert search._compiled is compiled


def test_a_one_shot_plan_on_a_large_database_does_not_load_numba(tmp_path):
    """`baton plan --db` in process plans a large graph without importing numba (about 0.6 s
    of a one-shot process; a service loads it when it loads the database)."""
    import subprocess
    import sys

    from baton.service.database import write_sqlite
    from baton.service.database.synth import synthesize

    db = synthesize(
        arms=2, surfaces=1, grid=(4, 4), grasps_per_end_effector=30, transition_density=0.1, seed=3
    )
    write_sqlite(db, tmp_path / "large.db")
    graph = SemanticGraph.build(db, db.objects[0].id)
    assert graph.num_arcs > SMALL_GRAPH_ARCS
    start, target = graph.state(0), graph.state(graph.num_states - 1)
    code = (
        "import sys\n"
        "from baton.cli.main import main\n"
        f"rc = main(['plan', '--db', {str(tmp_path / 'large.db')!r}, '--object', "
        f"{db.objects[0].id!r}, '--start', {str(start)!r}, '--target', {str(target)!r}, '--json'])\n"
        "print('numba loaded' if 'numba' in sys.modules else 'numba not loaded', rc)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.strip().splitlines()
    assert '"ok":true' in lines[0].replace(" ", "")
    assert lines[-1] == "numba not loaded 0"
