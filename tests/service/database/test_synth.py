"""Synthetic databases: valid, seeded, and of the sizes the benchmarks rely on."""

from __future__ import annotations

import pytest

from baton.schemas.database import Database, reference_problems
from baton.service.database.stats import database_counts, graph_counts
from baton.service.database.synth import synthesize
from baton.service.semantic.graph import SemanticGraph


def test_large_case_counts() -> None:
    db = synthesize(4, 2, (8, 8), 100, 0.05, seed=0)
    counts = graph_counts(db, "object0")
    assert counts.grasps == 600
    assert counts.states == 25_600
    assert counts.move_arcs == 41_600  # 4 arms x 100 grasps x 104 directed moves in a 4x8 band
    assert 360_000 <= counts.arcs <= 390_000
    transitions = sum(len(g.transitions) for g in db.grasps)
    assert 13_000 <= transitions <= 15_000  # expected 14,000 at 5 %
    graph = SemanticGraph.build(db, "object0")
    assert (graph.num_states, graph.num_arcs) == (counts.states, counts.arcs)


def test_fig4_counts(fig4: Database) -> None:
    counts = graph_counts(fig4, "cylinder")
    assert (counts.states, counts.move_arcs, counts.transition_arcs) == (21, 12, 52)
    graph = SemanticGraph.build(fig4, "cylinder")
    assert (graph.num_states, graph.num_arcs) == (21, 64)
    summary = database_counts(fig4)
    assert (summary.grasps, summary.transitions, summary.adjacent_pairs) == (9, 32, 2)


@pytest.mark.parametrize(
    ("arms", "surfaces", "grid", "objects"),
    [(0, 1, (1, 1), 1), (1, 0, (2, 3), 1), (2, 1, (3, 1), 2), (3, 2, (5, 2), 1)],
)
def test_valid_and_graph_agrees(
    arms: int, surfaces: int, grid: tuple[int, int], objects: int
) -> None:
    db = synthesize(arms, surfaces, grid, 4, 0.4, seed=7, objects=objects)
    assert list(reference_problems(db)) == []
    Database.model_validate(db.model_dump())  # every record rule holds
    for obj in db.objects:
        counts = graph_counts(db, obj.id)
        graph = SemanticGraph.build(db, obj.id)
        assert (graph.num_states, graph.num_arcs) == (counts.states, counts.arcs)


def test_structure() -> None:
    db = synthesize(4, 2, (8, 8), 3, 0.5, seed=1)
    reach = {e.id: set(e.workspaces) for e in db.end_effectors}
    assert all(len(reach[f"arm{k}"]) == 32 for k in range(4))
    assert reach["surface0"] == reach["surface1"] == {w.id for w in db.workspaces}
    assert reach["arm0"] & reach["arm1"] and reach["arm2"] & reach["arm3"]  # neighbours share
    movable = {e.id: e.movable for e in db.end_effectors}
    ee_of = {g.id: g.end_effector for g in db.grasps}
    for g in db.grasps:
        assert all(movable[g.end_effector] or movable[ee_of[t.to]] for t in g.transitions)
        if movable[g.end_effector]:
            assert g.approach is not None and len(g.approach) == 2 and g.hand is not None
        assert g.object_in_end_effector is not None
    corners = db.workspaces[0].polygon
    assert corners is not None and len(corners) == 4
    assert sorted(db.workspaces[9].adjacent) == ["w0_1", "w1_0", "w1_2", "w2_1"]


def test_seeded() -> None:
    a = synthesize(2, 1, (3, 2), 5, 0.3, seed=42)
    assert a == synthesize(2, 1, (3, 2), 5, 0.3, seed=42)
    assert a != synthesize(2, 1, (3, 2), 5, 0.3, seed=43)


@pytest.mark.parametrize(
    "kwargs",
    [
        {"arms": 0, "surfaces": 0},
        {"grid": (0, 3)},
        {"transition_density": 1.5},
        {"objects": 0},
    ],
)
def test_bad_parameters(kwargs: dict[str, object]) -> None:
    params: dict[str, object] = {
        "arms": 2,
        "surfaces": 1,
        "grid": (2, 2),
        "grasps_per_end_effector": 2,
        "transition_density": 0.5,
        "seed": 0,
    }
    params.update(kwargs)
    with pytest.raises(ValueError):
        synthesize(**params)  # type: ignore[arg-type]
