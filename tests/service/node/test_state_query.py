"""A cartesian plan that starts from what the executor sees asks the executor its state now
(its queryable ``PREFIX/execution/state``) rather than trusting the last state published:
those are sent with congestion control DROP, on another path than the client's request, so
right after a reset the last one received may still show the robot where it was. A semantic
request (on Zenoh's thread, which must not wait for an answer) and an executor without the
queryable keep the published states. Real Zenoh on loopback; a test session plays the
executor so that what it publishes and what it answers can differ."""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager

import zenoh

from baton.schemas.cartesian import CartesianPlan
from baton.schemas.common import Pose
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.cartesian import Conversion
from baton.zenoh_config import loopback_config
from tests.conftest import DATABASES
from tests.service.node.stages import DelayedPoseStage, factory_with_stage
from tests.service.node.test_observations import BLOCK, _wait, state
from tests.zenoh_util import node_on_port

STALE = {"left_j1": 0.1}
POSE = Pose(position=(0.52, -0.27, 0.8))  # published (stale)
NOW = Pose(position=(0.50, -0.20, 0.8))  # answered
ELSEWHERE = Pose(position=(0.52, 0.27, 0.8))
BOX = Pose(position=(0.40, 0.0, 0.75))
STATE_KEY = "baton/execution/state"


class RecordingStage(DelayedPoseStage):
    """Records what each conversion was given to start from."""

    def __init__(self) -> None:
        super().__init__()
        self.jobs: list[Conversion] = []

    def convert(self, job: Conversion) -> CartesianPlan:
        self.jobs.append(job)
        return super().convert(job)


@contextmanager
def cell(*, answer: bytes | None) -> Iterator[tuple[RecordingStage, zenoh.Session, dict[str, int]]]:
    """A planner node (Vito database, the recording stage) and a test executor ``ex1`` that
    publishes a stale state and answers ``answer`` (None: declares no state queryable)."""
    stage = RecordingStage()
    factory = factory_with_stage(stage)
    with node_on_port(DATABASES / "vito_cylinder.yaml", planner_factory=factory) as (node, c):
        with zenoh.open(loopback_config(connect=[c])) as executor:
            asked = {"n": 0}
            lock = threading.Lock()

            def on_query(query: zenoh.Query) -> None:
                with lock:
                    asked["n"] += 1
                if answer is not None:
                    query.reply(STATE_KEY, answer)
                query.drop()

            entities: list[object] = [
                executor.liveliness().declare_token("baton/alive/executor/ex1")
            ]
            if answer is not None:
                entities.append(executor.declare_queryable(STATE_KEY, on_query, complete=True))
            assert _wait(lambda: node.observations.known("ex1"))
            stale = state(
                "ex1",
                joint_names=list(STALE),
                joint_positions=list(STALE.values()),
                objects={"cylinder": POSE},
            )

            def observed() -> bool:
                executor.put(STATE_KEY, stale, **BLOCK)
                return node.observations.joints == STALE

            assert _wait(observed)
            yield stage, executor, asked


def _plan(session: zenoh.Session, request: PlanRequest) -> dict:
    import json

    for reply in session.get("baton/plan", payload=request.model_dump_json(), timeout=10.0):
        if reply.ok is not None:
            return json.loads(reply.ok.payload.to_bytes())
    raise AssertionError("no plan reply")


CARTESIAN = PlanRequest(object="cylinder", target=Endpoint(pose=ELSEWHERE), level="cartesian")


def test_a_cartesian_plan_starts_from_the_state_the_executor_answers_now() -> None:
    now = state(
        "ex1",
        joint_names=["left_j1", "right_j1"],
        joint_positions=[-0.4, 0.7],
        objects={"cylinder": NOW, "box": BOX},
    )
    with cell(answer=now) as (stage, session, asked):
        reply = _plan(session, CARTESIAN)
        assert reply["ok"], reply
        (job,) = stage.jobs
        assert asked["n"] == 1
        assert job.initial_joints == {"left_j1": -0.4, "right_j1": 0.7}  # not the stale 0.1
        assert job.start_pose == NOW  # not the published POSE
        # the answer's other objects are the obstacles; the request's start joints still win
        given = CARTESIAN.model_copy(update={"start_joints": {"left_j1": 0.3}})
        assert _plan(session, given)["ok"]
        assert stage.jobs[1].initial_joints == {"left_j1": 0.3}
        assert stage.jobs[1].start_pose == NOW
        # a request that leaves nothing to observation asks nothing
        full = given.model_copy(update={"start": Endpoint(pose=POSE), "obstacles": {}})
        assert _plan(session, full)["ok"]
        assert asked["n"] == 2 and stage.jobs[2].start_pose == POSE


def test_an_answer_from_an_unknown_executor_or_no_state_at_all_is_not_believed() -> None:
    for answer in (
        state("intruder", joint_names=["left_j1"], joint_positions=[-0.4]),
        b'{"not": "a state"}',
    ):
        with cell(answer=answer) as (stage, session, asked):
            reply = _plan(session, CARTESIAN)
            assert reply["ok"], reply
            assert asked["n"] == 1
            (job,) = stage.jobs
            assert job.initial_joints == STALE and job.start_pose == POSE  # the published ones


def test_without_a_state_queryable_the_published_state_is_used_at_once() -> None:
    with cell(answer=None) as (stage, session, asked):
        t0 = time.monotonic()
        reply = _plan(session, CARTESIAN)
        waited = time.monotonic() - t0
        assert reply["ok"], reply
        (job,) = stage.jobs
        assert job.initial_joints == STALE and job.start_pose == POSE
        assert waited < 0.9, f"waited {waited:.2f} s for an answer no executor can give"


def test_a_semantic_request_never_asks() -> None:
    now = state("ex1", objects={"cylinder": NOW})
    with cell(answer=now) as (_stage, session, asked):
        semantic = CARTESIAN.model_copy(update={"level": "semantic"})
        reply = _plan(session, semantic)
        assert reply["ok"], reply
        assert asked["n"] == 0
