"""The planner's observations (``PREFIX/execution/state``) are untrusted input: taken only
from executors that are alive (and listed, when a list is given), bounded in size and count,
expiring, validated off Zenoh's callback thread; a bad observation is the observation's
error (``invalid_observation``), never blamed on the request. Findings of issue 13."""

from __future__ import annotations

import logging
import threading
import time

import pytest
import zenoh

from baton.demo.experiments import paper_experiments
from baton.schemas.common import Pose
from baton.schemas.execution import ExecutionState
from baton.schemas.limits import MAX_OBJECTS
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.node.observations import ObservationLimits, Observations
from baton.zenoh_config import loopback_config
from tests.conftest import DATABASES
from tests.zenoh_util import node_on_port

POSE = Pose(position=(0.55, -0.30, 0.10), quaternion_wxyz=(0.0, 1.0, 0.0, 0.0))
ELSEWHERE = Pose(position=(0.55, 0.30, 0.10))
BLOCK = {"congestion_control": zenoh.CongestionControl.BLOCK}


def state(executor_id: str | None = "ex1", **fields: object) -> bytes:
    values: dict[str, object] = {
        "sim_time": 1.0,
        "wall_time": time.time(),
        "joint_names": ["left_j1"],
        "joint_positions": [0.1],
        "hands": {},
        "objects": {"cylinder": POSE},
        "executor_id": executor_id,
    }
    values.update(fields)
    return ExecutionState.model_validate(values).model_dump_json().encode()


# ---------------------------------------------------------------- the class alone
def test_only_live_executors_are_believed() -> None:
    obs = Observations()
    assert not obs.update_from_json(state("ex1"))
    assert obs.pose_of("cylinder") is None and obs.stats.unknown_executor == 1
    assert not obs.update_from_json(state(None))  # no executor named at all
    obs.executor_alive("ex1", True)
    assert obs.update_from_json(state("ex1"))
    assert obs.pose_of("cylinder") == POSE and obs.joints == {"left_j1": 0.1}
    obs.executor_alive("ex1", False)  # it left: what it saw goes with it
    assert obs.pose_of("cylinder") is None and obs.joints is None


def test_a_list_of_executors_restricts_further() -> None:
    obs = Observations(ObservationLimits(executors=frozenset({"ex1"})))
    obs.executor_alive("ex2", True)
    assert not obs.update_from_json(state("ex2"))
    obs.executor_alive("ex1", True)
    assert obs.update_from_json(state("ex1"))


def test_observations_expire() -> None:
    obs = Observations(ObservationLimits(max_age_s=0.1))
    obs.executor_alive("ex1", True)
    assert obs.update_from_json(state())
    assert obs.pose_of("cylinder") == POSE
    time.sleep(0.15)
    assert obs.pose_of("cylinder") is None and obs.joints is None


def test_poses_are_the_newest_executors_own() -> None:
    """The obstacles a cartesian plan gets: every fresh pose the executor observed last
    published, none of another executor's."""
    obs = Observations()
    assert obs.poses() == {}
    obs.executor_alive("ex1", True)
    obs.executor_alive("ex2", True)
    assert obs.update_from_json(state("ex1", objects={"cylinder": POSE, "box": ELSEWHERE}))
    assert obs.poses() == {"cylinder": POSE, "box": ELSEWHERE}
    assert obs.update_from_json(state("ex2", objects={"sphere": POSE}))
    assert obs.poses() == {"sphere": POSE}


def test_the_pose_table_is_bounded_and_keeps_the_newest() -> None:
    obs = Observations(ObservationLimits(max_objects=3))
    obs.executor_alive("ex1", True)
    for k in range(10):
        assert obs.update_from_json(state(objects={f"o{k}": POSE}))
    assert len(obs) == 3
    assert [obs.pose_of(f"o{k}") for k in (7, 8, 9)] == [POSE] * 3
    assert obs.pose_of("o0") is None


def test_too_many_objects_in_one_message_is_invalid() -> None:
    obs = Observations()
    obs.executor_alive("ex1", True)
    payload = state().replace(
        b'"objects":{"cylinder"',
        b'"objects":{'
        + b"".join(b'"x%d":{"position":[0,0,0]},' % k for k in range(MAX_OBJECTS))
        + b'"cylinder"',
    )
    assert not obs.update_from_json(payload)
    assert obs.stats.invalid == 1 and len(obs) == 0


def test_oversize_messages_are_refused_before_being_copied() -> None:
    class Huge:
        copied = False

        def __len__(self) -> int:
            return 10 * 1024 * 1024

        def to_bytes(self) -> bytes:
            Huge.copied = True
            return b""

    obs = Observations(ObservationLimits(max_bytes=64 * 1024))
    obs.offer(Huge())
    assert obs.stats.oversize == 1 and not Huge.copied


def test_validation_runs_on_its_own_thread() -> None:
    obs = Observations()
    obs.executor_alive("ex1", True)
    threads: list[str] = []
    real = obs.update_from_json

    def spy(payload: bytes) -> bool:
        threads.append(threading.current_thread().name)
        return real(payload)

    obs.update_from_json = spy  # type: ignore[method-assign]
    obs.start()
    try:

        class Payload:
            def __len__(self) -> int:
                return len(state())

            def to_bytes(self) -> bytes:
                return state()

        obs.offer(Payload())
        end = time.monotonic() + 5
        while obs.pose_of("cylinder") is None and time.monotonic() < end:
            time.sleep(0.01)
    finally:
        obs.stop()
    assert threads == ["baton-observations"]
    assert threading.current_thread().name not in threads


# ---------------------------------------------------------------- over Zenoh
def _wait(predicate, timeout: float = 5.0) -> bool:  # type: ignore[no-untyped-def]
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.02)
    return False


def test_a_spoofed_pose_from_a_peer_that_is_no_executor_changes_no_start(make_client) -> None:
    with node_on_port(DATABASES / "paper_fig4.yaml") as (node, connect):
        client = make_client(connect)
        client.wait_for_planner(5.0)
        with zenoh.open(loopback_config(connect=[connect])) as spoofer:
            spoof = state("ex1", objects={"cylinder": POSE})

            def spoofed() -> bool:
                spoofer.put("baton/execution/state", spoof, **BLOCK)
                return node.observations.stats.unknown_executor >= 20

            assert _wait(spoofed)
            request = PlanRequest(object="cylinder", target=Endpoint(pose=ELSEWHERE))
            reply = client.plan(request, timeout=5.0)
        assert not reply.ok and reply.error.code == "invalid_request"
        assert "no pose of object 'cylinder' has been observed" in reply.error.message
        served = client.plan(request.model_copy(update={"start": Endpoint(pose=POSE)}))
        assert served.ok, served.error  # and the planner still serves


def test_many_big_state_messages_do_not_grow_the_planner(make_client) -> None:
    with node_on_port(DATABASES / "paper_fig4.yaml", max_state_bytes=64 * 1024) as (node, c):
        with zenoh.open(loopback_config(connect=[c])) as executor:
            token = executor.liveliness().declare_token("baton/alive/executor/ex1")
            assert _wait(lambda: node.observations.known("ex1"))

            def routed() -> bool:  # the node's subscription has reached this session
                executor.put("baton/execution/state", state("ex1"), **BLOCK)
                return node.observations.stats.accepted > 0

            assert _wait(routed)
            for k in range(40):
                objects = {f"o{k}_{j}": POSE for j in range(MAX_OBJECTS)}
                executor.put("baton/execution/state", state("ex1", objects=objects), **BLOCK)
            executor.put("baton/execution/state", b" " * (65 * 1024), **BLOCK)  # over the limit
            assert _wait(lambda: node.observations.stats.accepted >= 30)
            assert _wait(lambda: node.observations.stats.oversize == 1)
            assert len(node.observations) <= 256
            token.undeclare()
        client = make_client(c)
        client.wait_for_planner(5.0)
        request = PlanRequest(
            object="cylinder", start=Endpoint(pose=POSE), target=Endpoint(pose=ELSEWHERE)
        )
        assert client.plan(request).ok


@pytest.mark.slow
def test_an_impossible_observed_joint_is_an_observation_error_not_the_requests(make_client):
    exp = paper_experiments()[0]
    request = PlanRequest(
        object=exp.object,
        start=Endpoint(pose=exp.start_pose),
        target=Endpoint(pose=exp.target_pose),
        level="cartesian",
    )
    db = DATABASES / "vito_cylinder.yaml"
    with node_on_port(db, scene="vito", observation_max_age_s=1.0) as (node, connect):
        client = make_client(connect)
        client.wait_for_planner(30.0)
        with zenoh.open(loopback_config(connect=[connect])) as executor:
            token = executor.liveliness().declare_token("baton/alive/executor/ex1")
            assert _wait(lambda: node.observations.known("ex1"))
            bad = state("ex1", joint_names=["left_j1"], joint_positions=[100.0])

            def observed() -> bool:
                executor.put("baton/execution/state", bad, **BLOCK)
                return node.observations.joints == {"left_j1": 100.0}

            assert _wait(observed)
            reply = client.plan(request, timeout=60.0)
            assert not reply.ok and reply.error.code == "invalid_observation", reply.error
            assert "observed joint left_j1" in reply.error.message
            time.sleep(1.1)  # the bad observation expires; the planner serves again
            reply = client.plan(request, timeout=60.0)
            assert reply.ok, reply.error
            token.undeclare()


def test_an_observed_pose_outside_every_workspace_is_an_observation_error(make_client) -> None:
    with node_on_port(DATABASES / "paper_fig4.yaml") as (node, connect):
        client = make_client(connect)
        client.wait_for_planner(5.0)
        with zenoh.open(loopback_config(connect=[connect])) as executor:
            token = executor.liveliness().declare_token("baton/alive/executor/ex1")
            assert _wait(lambda: node.observations.known("ex1"))
            far = state("ex1", objects={"cylinder": Pose(position=(5.0, 5.0, 5.0))})

            def observed() -> bool:
                executor.put("baton/execution/state", far, **BLOCK)
                return node.observations.pose_of("cylinder") is not None

            assert _wait(observed)
            request = PlanRequest(object="cylinder", target=Endpoint(pose=ELSEWHERE))
            reply = client.plan(request, timeout=5.0)
            assert not reply.ok and reply.error.code == "invalid_observation", reply.error
            assert "observed on execution/state" in reply.error.message
            # the same pose given as the request's own start is the request's fault
            given = request.model_copy(update={"start": Endpoint(pose=Pose(position=(5, 5, 5)))})
            reply = client.plan(given, timeout=5.0)
            assert not reply.ok and reply.error.code == "pose_outside_workspaces"
            token.undeclare()


def test_an_executor_arriving_and_leaving_is_in_the_planner_s_log(caplog) -> None:
    """An executor killed mid-plan was silent in the planner's log; now its token going
    away is a WARNING naming it (and its arrival is INFO)."""
    logger = "baton.service.node.observations"
    with node_on_port(DATABASES / "paper_fig4.yaml") as (node, c):
        with caplog.at_level(logging.INFO, logger=logger):
            with zenoh.open(loopback_config(connect=[c])) as executor:
                token = executor.liveliness().declare_token("baton/alive/executor/ex9")
                assert _wait(lambda: node.observations.known("ex9"))
                token.undeclare()
                assert _wait(lambda: not node.observations.known("ex9"))
    records = [(r.levelname, r.getMessage()) for r in caplog.records if r.name == logger]
    assert ("INFO", "executor ex9 is alive (its token baton/alive/executor/ex9)") in records
    assert ("WARNING", "executor ex9 left (its token baton/alive/executor/ex9 is gone)") in records
