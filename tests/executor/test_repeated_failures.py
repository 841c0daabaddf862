"""A grasp transition that failed twice in one run is left out of the replans (a trial's
4 kg box dropped at the same top grasp on all three replans)."""

from __future__ import annotations

import pytest

from baton.executor.engine import EXCLUDE_AFTER, Executor, ExecutorConfig
from baton.executor.scene import load_simulation
from baton.schemas.execution import ExecuteRequest, ExecutionEvent, FailureInjection
from baton.schemas.wire import PlanReply, PlanRequest


@pytest.fixture(scope="module")
def planner():
    from baton.service.factory import build_planner
    from tests.benchmarks.bench_cartesian import default_database

    return build_planner(default_database(), "vito")


def _knock() -> FailureInjection:
    """Knocks the cylinder out of the hand as the hand lifts it."""
    return FailureInjection(
        step_kind="lift", at_fraction=0.5, force=(0.0, 0.0, -150.0), duration_s=0.05
    )


def test_a_pick_that_failed_twice_is_not_tried_again(planner):
    from tests.vito_poses import experiment_request

    reply = planner.plan(experiment_request(0, level="cartesian"))
    assert reply.ok and reply.plan is not None
    sim = load_simulation("vito")
    sim.reset({"cylinder": reply.plan.cartesian.object_poses[0]})
    sim.settle_objects_on_surfaces()
    requests: list[PlanRequest] = []

    def replanner(request: PlanRequest) -> PlanReply:
        requests.append(request)
        return planner.plan(request)

    events: list[ExecutionEvent] = []
    holder: list[Executor] = []

    def watch(event: ExecutionEvent) -> None:
        events.append(event)
        if event.kind == "replanned":
            holder[0].inject(_knock())  # every attempt is knocked as it lifts

    ex = Executor(
        sim, ExecutorConfig(scene="vito", max_replans=3), events=watch, replanner=replanner
    )
    holder.append(ex)
    ex.inject(_knock())
    try:
        assert ex.submit(ExecuteRequest(object="cylinder", plan=reply.plan)).ok
        assert ex.wait_idle(180)
    finally:
        ex.close()
    failed = [e for e in events if e.kind == "step_failed"]
    assert [e.step_kind for e in failed] == ["lift"] * 4  # the first attempt and 3 replans
    assert events[-1].kind == "plan_failed" and events[-1].reason == "gave_up"
    first_pick = next(a for a in reply.plan.actions if a.kind == "pick")
    assert requests[0].exclude_arcs == []  # one failure may be a knock: the same pick again
    later = requests[EXCLUDE_AFTER - 1 :]
    assert len(later) == 2 and all(
        (r.exclude_arcs[0].source, r.exclude_arcs[0].target) == (first_pick.start, first_pick.end)
        for r in later
    )
    picks = [next(a for a in r.plan.actions if a.kind == "pick") for r in map(planner.plan, later)]
    assert all(p.end.grasp != first_pick.end.grasp for p in picks)  # another grasp
    said = [e.message for e in events if e.kind == "replan_requested"][EXCLUDE_AFTER - 1]
    assert f"not using {first_pick.start} -> {first_pick.end}, which failed 2 times" in said
