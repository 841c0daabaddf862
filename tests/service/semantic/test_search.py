from __future__ import annotations

import pytest

from baton.schemas.common import State
from baton.schemas.errors import NoPlan
from baton.schemas.wire import CostModel
from baton.service.semantic.actions import simplify
from baton.service.semantic.graph import SemanticGraph
from baton.service.semantic.search import shortest_path


def _st(text: str) -> State:
    return State.parse(text)


def _plan(db, start: str, target: str, **kw):
    g = SemanticGraph.build(db, "cylinder")
    path = shortest_path(g, g.index_of(_st(start)), g.index_of(_st(target)), **kw)
    return g, path, simplify(g, path)


def test_fig7_handoff_avoids_the_table(fig4):
    # Fig. 7: bottom-table in the right workspace to top-table on the left: the cheapest
    # plan passes the object hand to hand, with no intermediate placement on the table.
    g, path, actions = _plan(fig4, "e1:g3:w3", "e1:g1:w1")
    assert path.cost == 8.0
    assert [a.kind for a in actions] == ["pick", "move", "handoff", "move", "place"]
    assert all(g.state(n).end_effector != "e1" for n in path.nodes[1:-1])


def test_fig8_uses_the_table_as_intermediate_support(fig4):
    # Side-table on the right to side-table on the left: the right arm can only pick it
    # with g8, which cannot be handed to the left side grasp g5 that places it as g2;
    # the shortest plan puts it down in the middle and regrasps.
    g, path, actions = _plan(fig4, "e1:g2:w3", "e1:g2:w1")
    assert path.cost == 10.0
    assert [a.kind for a in actions] == ["pick", "move", "place", "pick", "move", "place"]
    placed = actions[2].end  # g1 or g2 on the table: both cost the same
    assert (placed.end_effector, placed.workspace) == ("e1", "w2")
    assert actions[3].end.end_effector == "e2"


def test_moves_are_merged_and_costs_add_up(fig4):
    g, path, actions = _plan(fig4, "e2:g4:w1", "e3:g9:w3")
    assert sum(a.cost for a in actions) == pytest.approx(path.cost)
    for a in actions:
        if a.kind == "move":
            assert a.start.grasp == a.end.grasp and a.via[0] == a.start.workspace
            assert a.via[-1] == a.end.workspace
        else:
            assert a.start.workspace == a.end.workspace
    kinds = [a.kind for a in actions]
    assert all(not (x == y == "move") for x, y in zip(kinds, kinds[1:], strict=False))


def test_start_equal_target_is_an_empty_plan(fig4):
    _, path, actions = _plan(fig4, "e1:g1:w1", "e1:g1:w1")
    assert path.cost == 0.0 and path.nodes and actions == []


def test_excluding_arcs_reroutes_or_fails(fig4):
    g = SemanticGraph.build(fig4, "cylinder")
    s, t = g.index_of(_st("e1:g3:w3")), g.index_of(_st("e1:g1:w1"))
    best = shortest_path(g, s, t)
    excluded = {(best.nodes[2], best.nodes[3])}  # the handoff
    other = shortest_path(g, s, t, excluded=excluded)
    assert other.cost >= best.cost
    assert (best.nodes[2], best.nodes[3]) not in set(
        zip(other.nodes, other.nodes[1:], strict=False)
    )
    every_arc_out = {(s, int(x)) for x in g.arc_target[g.arc_source == s]}
    with pytest.raises(NoPlan, match="excluded"):
        shortest_path(g, s, t, excluded=every_arc_out)


def test_cost_override_changes_the_choice(fig4):
    # With free transitions and expensive moves, no plan moves more than it must.
    g, path, actions = _plan(
        fig4, "e1:g3:w3", "e1:g1:w1", costs=CostModel(move=10.0, transition=0.0)
    )
    assert path.cost == 20.0
    assert sum(1 for a in actions if a.kind == "move") == 2


def test_an_actions_cost_is_its_arcs_exactly_beside_very_large_costs(fig4):
    """An action's cost was the difference of the running costs at its ends: beside a move
    of 1e9 a handoff of 0.1 read 0.10000002384185791 (oracle trial); it is its arcs' sum."""
    costs = CostModel(move=1e9, transition=0.1)
    g, path, _ = _plan(fig4, "e1:g3:w3", "e1:g1:w1", costs=costs)
    actions = simplify(g, path)
    moves = [a.cost for a in actions if a.kind == "move"]
    others = [a.cost for a in actions if a.kind != "move"]
    assert others and all(c == 0.1 for c in others), others  # fig4's transitions cost nothing more
    assert moves and all(c % 1e9 == 0.0 for c in moves), moves
