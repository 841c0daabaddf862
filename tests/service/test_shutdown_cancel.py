"""A cartesian plan cancelled by the node's shutdown (past its grace) is ``unavailable``, as
the contract names shutdown, not ``timeout``: its own deadline did not pass, and a client may
plan it on another replica."""

from __future__ import annotations

import threading

from baton.demo.experiments import default_database
from baton.service.factory import build_planner
from tests.vito_poses import experiment_request


def test_a_plan_cancelled_by_shutdown_is_unavailable_not_timeout() -> None:
    planner = build_planner(default_database(), "vito")
    request = experiment_request(0, level="cartesian", seed=1, timeout_s=60)
    cancel = threading.Event()
    cancel.set()
    reply = planner.plan(request, cancel=cancel)
    assert not reply.ok and reply.error is not None
    assert reply.error.code == "unavailable", reply.error
    assert "shutting down" in reply.error.message
    assert planner.plan(request).ok  # without the shutdown the same request plans
