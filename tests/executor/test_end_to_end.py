"""End to end, as a user runs it: ``baton serve`` (real planner, Vito scene) and
``baton execute --test-hooks`` as separate processes on loopback Zenoh, driven by a client
session (and by ``baton plan --execute``). Every figure is measured from MuJoCo's state."""

from __future__ import annotations

import dataclasses
import json
import math
import queue
import subprocess
import time
from collections.abc import Iterator

import pytest
import zenoh

from baton.demo.experiments import paper_experiments
from baton.demo.runner import ExperimentClient
from baton.scenes.loader import load_scene
from baton.schemas.execution import (
    ExecuteRequest,
    ExecutionEvent,
    ExecutionState,
    ExecutorAck,
    FailureInjection,
)
from baton.schemas.wire import Endpoint, Plan, PlanRequest
from baton.zenoh_config import loopback_config
from tests.conftest import DATABASES
from tests.zenoh_util import SERVE_READY, baton_argv, endpoint, free_port, running

pytestmark = pytest.mark.slow

EXECUTE_READY = r"executor (\S+) simulating scene"


@pytest.fixture(scope="module")
def cell() -> Iterator[dict]:
    p_port, e_port = free_port(), free_port()
    serve = baton_argv(
        "serve",
        "--db",
        str(DATABASES / "vito_cylinder.yaml"),
        "--scene",
        "vito",
        "--listen",
        endpoint(p_port),
        "--no-reload",
    )
    execute = baton_argv(
        "execute",
        "--scene",
        "vito",
        "--executor-id",
        "e2e",
        "--test-hooks",
        "--listen",
        endpoint(e_port),
        "--connect",
        endpoint(p_port),
    )
    with (
        running(serve, ready=SERVE_READY, timeout=120) as planner,
        running(execute, ready=EXECUTE_READY, timeout=60) as executor,
    ):
        conf = loopback_config(connect=[endpoint(p_port), endpoint(e_port)])
        with zenoh.open(conf) as session, ExperimentClient(session) as client:
            client.wait_ready(30.0)
            yield {
                "client": client,
                "session": session,
                "connect": endpoint(p_port),
                "planner": planner,
                "executor": executor,
            }


@pytest.fixture(scope="module")
def experiment_1_plan(cell) -> Plan:
    """Experiment 1 planned (cartesian, not executed) by the running ``baton serve``."""
    exp = paper_experiments()[0]
    request = PlanRequest(
        request_id="experiment-1-plan",
        object=exp.object,
        start=Endpoint(pose=exp.start_pose),
        target=Endpoint(pose=exp.target_pose),
        level="cartesian",
        seed=1,
    )
    reply = cell["client"].client.plan(request, timeout=120.0)
    assert reply.ok and reply.plan is not None and reply.plan.cartesian is not None, reply.error
    return reply.plan


def _query(session: zenoh.Session, key: str, payload) -> ExecutorAck:
    for reply in session.get(key, payload=payload, timeout=10.0):
        if reply.ok is not None:
            return ExecutorAck.model_validate_json(reply.ok.payload.to_bytes())
    raise AssertionError(f"no reply on {key}")


def _check_success(result) -> None:
    assert result.outcome == "plan_done", (result.outcome, result.message)
    assert result.position_error_m < 0.01, result.position_error_m
    assert result.orientation_error_rad < math.radians(5), math.degrees(
        result.orientation_error_rad
    )
    assert result.success


def test_experiment_1_hands_the_cylinder_over_in_the_air(cell):
    exp = paper_experiments()[0]
    result = cell["client"].run(exp)
    _check_success(result)
    plan = result.reply.plan
    kinds = [a.kind for a in plan.actions]
    assert "handoff" in kinds and "place" in kinds
    handoff = kinds.index("handoff")
    action = plan.actions[handoff]
    receiver, giver = action.end.end_effector, action.start.end_effector
    steps = plan.cartesian.steps
    last = max(k for k, s in enumerate(steps) if s.action_index == handoff)
    done = next(
        e
        for e in result.events
        if e.kind == "step_done" and e.step_index == last and e.attempt == 0
    )
    fingers = set(load_scene("vito").binding.hands[receiver].finger_geoms)
    contacts = set(done.object_contacts)
    assert contacts, "nothing holds the object after the handoff"
    assert contacts <= fingers, (
        f"after the handoff {contacts} touch it; {receiver}'s fingers: {fingers}"
    )
    assert giver not in " ".join(contacts)
    assert done.object_pose.position[2] > 0.75  # in the air


def test_experiment_2_uses_the_table_as_support_via_baton_plan_execute_wait(cell):
    """``baton plan --execute --wait --json``: the PlanReply, then the execution's events
    as JSON lines, the last one ``plan_done``, and exit 0 (a failed execution exits 1)."""
    exp = paper_experiments()[1]
    client = cell["client"]
    assert client.reset({exp.object: exp.start_pose}).ok
    argv = baton_argv(
        "plan",
        "--object",
        "cylinder",
        "--level",
        "cartesian",
        "--execute",
        "--wait",
        "600",
        "--json",
        "--request-id",
        "exp2-cli",
        "--connect",
        cell["connect"],
        "--timeout",
        "120",
        "--start-pose",
        ",".join(map(str, [*exp.start_pose.position, *exp.start_pose.quaternion_wxyz])),
        "--target-pose",
        ",".join(map(str, [*exp.target_pose.position, *exp.target_pose.quaternion_wxyz])),
    )
    done = subprocess.run(argv, capture_output=True, text=True, timeout=700, check=False)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    reply, *lines = done.stdout.splitlines()
    kinds = [a["kind"] for a in json.loads(reply)["plan"]["actions"]]
    assert kinds.count("place") == 2 and kinds.count("pick") == 2, kinds
    events = [ExecutionEvent.model_validate_json(line) for line in lines]
    assert {e.plan_id for e in events} == {"exp2-cli"}
    assert events[0].kind == "plan_accepted" and events[-1].kind == "plan_done", [
        (e.kind, e.message) for e in events
    ]
    from baton.scenes.symmetry import Symmetry, pose_error

    err = pose_error(events[-1].object_pose, exp.target_pose, Symmetry("cylinder"))
    assert err.position_m < 0.01 and err.orientation_rad < math.radians(5), err


def test_an_execution_the_executor_refuses_makes_baton_plan_wait_exit_1(cell):
    """The operator's case: a start pose 5 cm from where the object is planned fine, and the
    executor refused it. Without --wait that was exit 0 and a plan on stdout; with it the
    refusal is printed and the exit code says it."""
    exp = paper_experiments()[0]
    assert cell["client"].reset({exp.object: exp.start_pose}).ok
    off = [exp.start_pose.position[0] - 0.05, *exp.start_pose.position[1:]]
    done = subprocess.run(
        baton_argv(
            "plan", "--object", "cylinder", "--level", "cartesian", "--execute", "--wait", "60",
            "--connect", cell["connect"], "--timeout", "120",
            "--start-pose", ",".join(map(str, off)),
            "--target-pose", ",".join(map(str, exp.target_pose.position)),
        ),
        capture_output=True, text=True, timeout=300, check=False,
    )  # fmt: skip
    assert done.returncode == 1, done.stdout[-2000:] + done.stderr[-2000:]
    last = done.stdout.strip().splitlines()[-1]
    assert last.startswith("execution plan_rejected [mismatch]: "), done.stdout[-2000:]


def test_a_knocked_object_is_detected_replanned_from_where_it_is_and_still_placed(cell):
    exp = paper_experiments()[0]
    client = cell["client"]
    push = FailureInjection(
        step_kind="close",
        at_fraction=0.0,
        force=(0.0, 4.0, 0.0),
        point=(0.0, 0.0, -0.1),
        duration_s=0.1,
    )
    assert _query(cell["session"], client.keys.execution_inject, push.model_dump_json()).ok
    result = client.run(dataclasses.replace(exp, name="pushed"))
    kinds = [e.kind for e in result.events]
    assert "step_failed" in kinds, kinds
    failed = next(e for e in result.events if e.kind == "step_failed")
    assert failed.reason in ("dropped", "slipped", "misplaced"), failed
    requested = next(e for e in result.events if e.kind == "replan_requested")
    assert requested.object_pose is not None
    assert result.replans >= 1
    _check_success(result)


def test_the_executor_survives_malformed_and_mismatched_plans(cell, experiment_1_plan):
    session, client = cell["session"], cell["client"]
    keys = client.keys
    bad = _query(session, keys.execution_run, b'{"object": "cylinder", "plan": 7}')
    assert not bad.ok and bad.reason == "invalid"
    exp = paper_experiments()[0]
    moved = exp.start_pose.model_copy(
        update={"position": (0.52, -0.20, exp.start_pose.position[2])}
    )
    assert client.reset({"cylinder": moved}).ok
    states: queue.SimpleQueue[ExecutionState] = queue.SimpleQueue()
    sub = session.declare_subscriber(
        keys.execution_state,
        lambda s: states.put(ExecutionState.model_validate_json(s.payload.to_bytes())),
    )
    try:
        before = states.get(timeout=5.0)
        ack = _query(
            session,
            keys.execution_run,
            ExecuteRequest(
                plan_id="stale", object="cylinder", plan=experiment_1_plan
            ).model_dump_json(),
        )
        assert not ack.ok and ack.reason == "mismatch", ack
        time.sleep(0.5)
        while not states.empty():
            after = states.get()
        assert after.joint_positions == before.joint_positions
        assert after.objects["cylinder"] == before.objects["cylinder"]
    finally:
        sub.undeclare()
    assert cell["executor"].popen.poll() is None  # still running
