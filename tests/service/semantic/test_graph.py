from __future__ import annotations

import pytest

from baton.databases import shipped_database
from baton.schemas.common import State
from baton.schemas.errors import UnknownObject, UnknownState
from baton.service.semantic.graph import SemanticGraph
from tests.service.semantic.brute import contract_arcs


def test_fig4_has_the_contracts_21_nodes(fig4):
    g = SemanticGraph.build(fig4, "cylinder")
    assert g.num_states == 21
    # table 3 grasps x 3 workspaces, each arm 3 grasps x 2 workspaces
    assert sum(1 for s in g.states if s.end_effector == "e1") == 9
    assert sum(1 for s in g.states if s.end_effector == "e2") == 6


def test_fig4_arcs_are_exactly_the_contracts(fig4):
    g = SemanticGraph.build(fig4, "cylinder")
    nodes, arcs = contract_arcs(fig4, "cylinder")
    assert {(s.end_effector, s.grasp, s.workspace) for s in g.states} == nodes
    ours = {}
    for s, t, kind, cost in g.arcs():
        a, b = g.state(s), g.state(t)
        key = ((a.end_effector, a.grasp, a.workspace), (b.end_effector, b.grasp, b.workspace))
        assert key not in ours, "duplicate arc"
        ours[key] = (kind, cost)
    assert {k: c for k, (_, c) in ours.items()} == arcs
    moves = [k for k, (kind, _) in ours.items() if kind == "move"]
    # 6 movable grasps, one adjacent pair each arm reaches, both directions
    assert len(moves) == 12
    assert len(ours) == 64
    # the table never moves
    assert not any(k[0][0] == "e1" for k in moves)
    # g1 -> g5 (table top -> left side) exists only where both reach: w1, w2
    assert (("e1", "g1", "w1"), ("e2", "g5", "w1")) in ours
    assert (("e1", "g1", "w3"), ("e2", "g5", "w3")) not in ours


def test_unknown_object_lists_known(fig4):
    with pytest.raises(UnknownObject, match="known: cylinder"):
        SemanticGraph.build(fig4, "cilinder")


@pytest.mark.parametrize(
    ("state", "match"),
    [
        (("e9", "g1", "w1"), "end-effector 'e9' is not in the database"),
        (("e1", "g99", "w1"), "grasp 'g99' is not a grasp of object"),
        (("e1", "g1", "w9"), "workspace 'w9' is not in the database"),
        (("e2", "g1", "w1"), "grasp 'g1' belongs to end-effector 'e1'"),
        (("e2", "g4", "w3"), "does not reach workspace 'w3'; it reaches: w1, w2"),
    ],
)
def test_unknown_states_say_why(fig4, state, match):
    g = SemanticGraph.build(fig4, "cylinder")
    with pytest.raises(UnknownState, match=match):
        g.index_of(State(end_effector=state[0], grasp=state[1], workspace=state[2]))


def test_graph_info_round_trips(fig4):
    g = SemanticGraph.build(fig4, "cylinder")
    info = g.to_info(fig4.name)
    assert len(info.nodes) == 21 and len(info.arcs) == 64
    assert info.model_validate_json(info.model_dump_json()) == info


def test_a_misspelt_grasp_gets_the_close_ones_and_its_end_effectors_grasps():
    """A derived database has dozens of grasps per object, the end-effector's own past the
    first dozen listed (outside trial): the error names the close ones and the end-effector's."""
    from baton.service.database import load_database

    db = load_database(shipped_database("vito_objects")).db
    g = SemanticGraph.build(db, "box")
    assert len(g.grasp_ids) > 12 and g.grasp_ids.index("box.table_face_mz") >= 12
    with pytest.raises(UnknownState) as caught:
        g.index_of(State(end_effector="table", grasp="box.table_fase_mz", workspace="left"))
    message = caught.value.message
    assert "did you mean 'box.table_face_mz'" in message
    assert message.endswith(
        "grasps of 'table': box.table_face_mz, box.table_face_pz, box.table_face_mx, "
        "box.table_face_px, box.table_face_my, box.table_face_py"
    )
    with pytest.raises(UnknownState, match=r"did you mean 'table'\? known: left_hand, right_hand"):
        g.index_of(State(end_effector="tabel", grasp="box.table_face_mz", workspace="left"))
    with pytest.raises(UnknownObject, match=r"did you mean 'box'\? known: box, cylinder"):
        SemanticGraph.build(db, "bx")


def test_a_state_of_an_object_without_grasps_says_the_database_has_none() -> None:
    """Not "'T' has none; known: " with an empty list (an outside trial)."""
    from baton.service.database import load_database

    db = load_database(shipped_database("paper_fig4")).db
    empty = db.model_copy(update={"grasps": []})
    graph = SemanticGraph.build(empty, db.objects[0].id)
    ee = db.end_effectors[0].id
    with pytest.raises(UnknownState) as info:
        graph.index_of(State(end_effector=ee, grasp="g1", workspace=db.workspaces[0].id))
    assert info.value.message.endswith(f"the database has no grasps of object {db.objects[0].id!r}")
