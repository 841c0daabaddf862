"""The executor node over real Zenoh (loopback): a real planner node (Vito database, gantry
cartesian stage), the executor node on the gantry world, and a client."""

from __future__ import annotations

import json
import logging
import math
import queue
import time
from collections.abc import Iterator
from contextlib import contextmanager

import numpy as np
import pytest
import zenoh

from baton.client import PlannerClient
from baton.executor.node import ExecutorNode
from baton.executor.settings import ExecutorSettings
from baton.executor.sim import Simulation
from baton.scenes.symmetry import Symmetry, pose_error
from baton.schemas.common import Pose
from baton.schemas.execution import (
    ExecuteRequest,
    ExecutionEvent,
    ExecutionState,
    ExecutorAck,
    FailureInjection,
)
from baton.schemas.keys import Keys
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.node import NodeSettings, PlannerNode
from baton.zenoh_config import loopback_config
from tests.conftest import DATABASES
from tests.executor import gantry
from tests.executor.gantry_stage import GantryStage
from tests.service.node.stages import factory_with_stage
from tests.zenoh_util import endpoint, free_port


@contextmanager
def cell(*, test_hooks: bool = False, prefix: str = "baton") -> Iterator[dict]:
    """Planner node, executor node and a client session, each its own peer on loopback."""
    p_port, e_port, c_port = free_port(), free_port(), free_port()
    stage = GantryStage()
    settings = NodeSettings.model_validate(
        {"db": DATABASES / "vito_cylinder.yaml", "reload": False, "prefix": prefix}
    )
    with zenoh.open(loopback_config(listen=[endpoint(p_port)])) as ps:
        planner = PlannerNode(ps, settings, planner_factory=factory_with_stage(stage))
        planner.start()
        try:
            conf = loopback_config(listen=[endpoint(e_port)], connect=[endpoint(p_port)])
            with zenoh.open(conf) as es:
                m = gantry.model()
                sim = Simulation(m, gantry.index(m))
                ex_settings = ExecutorSettings(
                    scene="gantry", executor_id="sim1", test_hooks=test_hooks
                )
                with ExecutorNode(es, ex_settings, sim, prefix=prefix) as node:
                    conf = loopback_config(
                        listen=[endpoint(c_port)], connect=[endpoint(p_port), endpoint(e_port)]
                    )
                    with zenoh.open(conf) as cs:
                        events: queue.SimpleQueue[ExecutionEvent] = queue.SimpleQueue()
                        states: queue.SimpleQueue[ExecutionState] = queue.SimpleQueue()
                        keys = Keys(prefix)
                        subs = [
                            cs.declare_subscriber(
                                keys.execution_events,
                                lambda s: events.put(
                                    ExecutionEvent.model_validate_json(s.payload.to_bytes())
                                ),
                            ),
                            cs.declare_subscriber(
                                keys.execution_state,
                                lambda s: states.put(
                                    ExecutionState.model_validate_json(s.payload.to_bytes())
                                ),
                            ),
                        ]
                        client = PlannerClient(cs, prefix=prefix)
                        client.wait_for_planner(5.0)
                        _wait_token(cs, keys.alive_executor("sim1"))
                        try:
                            yield {
                                "session": cs,
                                "client": client,
                                "events": events,
                                "states": states,
                                "node": node,
                                "sim": sim,
                                "planner": planner,
                                "stage": stage,
                                "keys": keys,
                            }
                        finally:
                            client.close()
                            for s in subs:
                                s.undeclare()
        finally:
            planner.stop()


def _wait_token(session: zenoh.Session, key: str, timeout: float = 5.0) -> None:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if any(r.ok is not None for r in session.liveliness().get(key, timeout=1.0)):
            return
        time.sleep(0.05)
    raise AssertionError(f"no liveliness token {key}")


def _query(session: zenoh.Session, key: str, payload: str | bytes | None) -> list[ExecutorAck]:
    replies = session.get(key, payload=payload, timeout=5.0)
    return [
        ExecutorAck.model_validate_json(r.ok.payload.to_bytes())
        for r in replies
        if r.ok is not None
    ]


def _until(
    events: queue.SimpleQueue, kinds: set[str], timeout: float = 60.0
) -> list[ExecutionEvent]:
    seen: list[ExecutionEvent] = []
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        try:
            e = events.get(timeout=max(0.01, end - time.monotonic()))
        except queue.Empty:
            break
        seen.append(e)
        if e.kind in kinds:
            return seen
    raise AssertionError(f"no event of {kinds} within {timeout} s; saw {[e.kind for e in seen]}")


def _upright(p) -> Pose:
    return Pose(position=tuple(float(v) for v in p))


def _request(request_id: str, *, execute: bool = True, start=gantry.START) -> PlanRequest:
    return PlanRequest(
        request_id=request_id,
        object="cylinder",
        start=Endpoint(pose=_upright(start)),
        target=Endpoint(pose=_upright(gantry.TARGET)),
        level="cartesian",
        execute=execute,
    )


def test_a_plan_with_execute_true_runs_to_the_target():
    with cell() as c:
        reply = c["client"].plan(_request("exp-1"), timeout=10.0)
        assert reply.ok, reply.error
        seen = _until(c["events"], {"plan_done", "plan_failed", "plan_rejected"})
        assert seen[0].kind == "plan_accepted" and seen[0].plan_id == "exp-1"
        last = seen[-1]
        assert last.kind == "plan_done", [(e.kind, e.message) for e in seen]
        assert last.executor_id == "sim1"
        steps = reply.plan.cartesian.steps
        assert sum(e.kind == "step_done" for e in seen) == len(steps)
        err = pose_error(last.object_pose, _upright(gantry.TARGET), Symmetry("cylinder"))
        assert err.position_m < 0.01 and err.orientation_rad < math.radians(5)


def test_state_is_published_and_the_planner_sees_the_object():
    with cell() as c:
        states = [c["states"].get(timeout=5.0) for _ in range(5)]
        assert all("cylinder" in s.objects for s in states)
        assert states[0].joint_names == list(c["sim"].index.arm_joint_names)
        assert set(states[0].hands) == {"left_hand", "right_hand"}
        end = time.monotonic() + 5
        while c["planner"].observations.pose_of("cylinder") is None and time.monotonic() < end:
            time.sleep(0.05)
        seen = c["planner"].observations.pose_of("cylinder")
        assert seen is not None and np.allclose(seen.position, gantry.START, atol=2e-3)
        # a request without a start plans from the observed pose
        req = _request("no-start", execute=False).model_copy(update={"start": None})
        reply = c["client"].plan(req, timeout=10.0)
        assert reply.ok, reply.error
        assert np.allclose(reply.plan.cartesian.object_poses[0].position, gantry.START, atol=2e-3)


def test_the_executor_answers_its_state_now_after_a_reset(caplog):
    with cell() as c:
        session, keys, sim = c["session"], c["keys"], c["sim"]
        assert c["client"].plan(_request("moved"), timeout=10.0).ok
        assert _until(c["events"], {"plan_done", "plan_failed"})[-1].kind == "plan_done"
        with caplog.at_level(logging.INFO, logger="baton.executor.node"):
            (ack,) = _query(session, keys.execution_reset, json.dumps({"objects": {}}))
        assert ack.ok, ack.message
        # every command an executor takes is in its log, for the operator
        assert f"done on {keys.execution_reset}: {ack.message}" in caplog.text
        answers = [
            ExecutionState.model_validate_json(r.ok.payload.to_bytes())
            for r in session.get(keys.execution_state, timeout=5.0)
            if r.ok is not None
        ]
        assert len(answers) == 1 and answers[0].executor_id == "sim1"
        now = sim.snapshot()
        assert answers[0].joint_positions == list(now.joint_positions)
        assert np.allclose(answers[0].objects["cylinder"].position, gantry.START, atol=2e-3)


@pytest.mark.parametrize(
    "payload, expected",
    [
        (b"", "empty payload"),
        (b"{not json", "invalid ExecuteRequest"),
        (json.dumps({"object": "cylinder"}), "plan"),
    ],
)
def test_malformed_requests_are_refused_and_the_executor_survives(payload, expected):
    with cell() as c:
        events, session, keys = c["events"], c["session"], c["keys"]
        acks = _query(session, keys.execution_run, payload)
        assert len(acks) == 1 and not acks[0].ok and acks[0].reason == "invalid"
        assert expected in acks[0].message
        rejected = _until(events, {"plan_rejected"}, 5.0)[-1]
        assert rejected.reason == "invalid"
        assert c["sim"].time < 1.0  # nothing ran
        _wait_token(session, keys.alive_executor("sim1"))
        reply = c["client"].plan(_request("after"), timeout=10.0)
        assert reply.ok
        assert _until(events, {"plan_done", "plan_failed"})[-1].kind == "plan_done"


def test_a_mismatched_plan_sent_directly_is_rejected_with_the_robot_unmoved():
    with cell() as c:
        plan = gantry.pick_place_plan(start=gantry.START + np.array([0.05, 0.0, 0.0]))
        qpos = c["sim"].data.qpos.copy()
        body = ExecuteRequest(plan_id="off", object="cylinder", plan=plan).model_dump_json()
        (ack,) = _query(c["session"], c["keys"].execution_run, body)
        assert not ack.ok and ack.reason == "mismatch" and ack.plan_id == "off"
        assert np.array_equal(c["sim"].data.qpos, qpos)


def test_stop_halts_a_running_plan():
    with cell() as c:
        c["node"].executor._pacer.speed = 1.0  # real time, so there is time to stop it
        c["client"].plan(_request("slow"), timeout=10.0)
        _until(c["events"], {"step_started"}, 10.0)
        (ack,) = _query(c["session"], c["keys"].execution_stop, None)
        assert ack.ok and ack.plan_id == "slow"
        last = _until(c["events"], {"stopped", "plan_done"}, 10.0)[-1]
        assert last.kind == "stopped"


def test_injection_needs_test_hooks():
    with cell() as c:
        body = FailureInjection(step_kind="close", force=(1.0, 0.0, 0.0)).model_dump_json()
        assert _query(c["session"], c["keys"].execution_inject, body) == []


def test_a_knocked_object_is_replanned_by_the_planner_node_with_the_gantry_stage():
    """The replan goes through the real planner node, whose cartesian stage is the hand-made
    gantry one (tests/executor/gantry_stage.py); with the real Vito stage see
    tests/executor/test_end_to_end.py::test_a_knocked_object_is_detected_replanned_..."""
    with cell(test_hooks=True) as c:
        push = FailureInjection(
            step_kind="close",
            at_fraction=0.0,
            force=(4.0, 0.0, 0.0),
            point=(0, 0, -0.1),
            duration_s=0.1,
        )
        (ack,) = _query(c["session"], c["keys"].execution_inject, push.model_dump_json())
        assert ack.ok
        c["client"].plan(_request("pushed"), timeout=10.0)
        seen = _until(c["events"], {"plan_done", "plan_failed"}, 90.0)
        kinds = [e.kind for e in seen]
        assert "step_failed" in kinds and "replanned" in kinds, kinds
        assert seen[-1].kind == "plan_done", [(e.kind, e.message) for e in seen]
        replan = c["stage"].requests[-1]
        assert replan.request_id == "pushed-replan-1"
        observed = next(e for e in seen if e.kind == "replan_requested").object_pose
        assert replan.start.pose == observed
        err = pose_error(seen[-1].object_pose, _upright(gantry.TARGET), Symmetry("cylinder"))
        assert err.position_m < 0.01 and err.orientation_rad < math.radians(5)


def test_an_injection_beyond_a_physical_push_is_refused() -> None:
    """The test hook took forces of 1e300 N lasting 1e300 s at step 10^30 (security trial):
    a push is now within 10 kN, a step's longest duration and the steps a plan may have."""
    import pytest
    from pydantic import ValidationError

    FailureInjection(step_index=3, force=(-1e4, 0.0, 1e4), duration_s=300.0)
    for bad in (
        {"force": (1e300, 0.0, 0.0)},
        {"force": (1.0, 0.0, 0.0), "duration_s": 1e300},
        {"force": (1.0, 0.0, 0.0), "step_index": 10**30},
        {"force": (1.0, 0.0, 0.0), "point": (0.0, 11.0, 0.0)},
        {"force": (float("nan"), 0.0, 0.0)},
    ):
        with pytest.raises(ValidationError):
            FailureInjection.model_validate(bad)
