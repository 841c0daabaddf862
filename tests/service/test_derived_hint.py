"""A no_plan on a derived database points to the derivation's report, which says what it
dropped and why (outside trial: a cube that could never be turned over was explained at
derive time only); a hand-written database's no_plan does not."""

from __future__ import annotations

from baton.databases import shipped_database
from baton.schemas.wire import ArcRef, Endpoint, PlanRequest
from baton.service.planner import Planner


def _cut_off(planner: Planner, obj: str) -> PlanRequest:
    """A request whose start has every arc leaving it excluded: no plan."""
    graph = planner.graph_of(obj)
    start, target = graph.state(0), graph.state(1)
    leaving = [
        ArcRef(source=graph.state(s), target=graph.state(t))
        for s, t, _, _ in graph.arcs()
        if s == 0
    ]
    assert leaving
    return PlanRequest(
        object=obj, start=Endpoint(state=start), target=Endpoint(state=target), exclude_arcs=leaving
    )


def test_a_derived_databases_no_plan_names_the_derivation_report() -> None:
    planner = Planner.from_path(shipped_database("vito_objects"))
    reply = planner.plan(_cut_off(planner, "box"))
    assert reply.error is not None and reply.error.code == "no_plan", reply.error
    assert "database 'vito_objects' was derived by baton db derive, whose report" in (
        reply.error.message
    )


def test_a_hand_written_databases_no_plan_does_not() -> None:
    planner = Planner.from_path(shipped_database("vito_cylinder"))
    reply = planner.plan(_cut_off(planner, "cylinder"))
    assert reply.error is not None and reply.error.code == "no_plan", reply.error
    assert "derived" not in reply.error.message
