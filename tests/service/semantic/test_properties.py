"""Property tests: Dijkstra on SemanticGraph agrees with an independent brute force."""

from __future__ import annotations

import math

from hypothesis import given, settings
from hypothesis import strategies as st

from baton.schemas.common import State
from baton.schemas.database import Database
from baton.schemas.errors import NoPlan
from baton.schemas.wire import CostModel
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


def test_large_graphs_use_the_compiled_search_with_the_same_answer():
    """Both Dijkstra implementations agree (the large-graph one is scipy's)."""
    from baton.service.database.synth import synthesize
    from baton.service.semantic import search

    db = synthesize(
        arms=2, surfaces=1, grid=(4, 4), grasps_per_end_effector=30, transition_density=0.1, seed=3
    )
    graph = SemanticGraph.build(db, db.objects[0].id)
    assert graph.num_arcs > SMALL_GRAPH_ARCS
    weighted = graph.weighted(None)
    import numpy as np

    rng = np.random.default_rng(0)
    for _ in range(30):
        s, t = (int(x) for x in rng.integers(graph.num_states, size=2))
        a = search._heap_dijkstra(weighted.adjacency, s, t, frozenset())
        b = search._scipy_dijkstra(graph, weighted, s, t, frozenset())
        assert (a is None) == (b is None)
        if a is not None and b is not None:
            assert math.isclose(a.cost, b.cost)
