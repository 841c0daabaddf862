"""A cartesian plan cancelled by the node's shutdown (past its grace) is ``unavailable``, as
the contract names shutdown, not ``timeout``: its own deadline did not pass, and a client may
plan it on another replica."""

from __future__ import annotations

import threading

from baton.demo.experiments import default_database, paper_experiments
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.factory import build_planner


def test_a_plan_cancelled_by_shutdown_is_unavailable_not_timeout() -> None:
    planner = build_planner(default_database(), "vito")
    exp = paper_experiments()[0]
    request = PlanRequest(
        object=exp.object,
        start=Endpoint(pose=exp.start_pose),
        target=Endpoint(pose=exp.target_pose),
        level="cartesian",
        seed=1,
        timeout_s=60,
    )
    cancel = threading.Event()
    cancel.set()
    reply = planner.plan(request, cancel=cancel)
    assert not reply.ok and reply.error is not None
    assert reply.error.code == "unavailable", reply.error
    assert "shutting down" in reply.error.message
    assert planner.plan(request).ok  # without the shutdown the same request plans
