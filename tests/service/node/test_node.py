"""The planner node over real Zenoh sessions on loopback: every message, bad requests, lanes,
observed starts, execution forwarding, shutdown."""

from __future__ import annotations

import contextlib
import itertools
import json
import queue
import re
import threading
import time

import pytest
import zenoh

from baton.schemas.common import Pose, State
from baton.schemas.errors import UnknownObject
from baton.schemas.execution import ExecuteRequest, ExecutionState
from baton.schemas.graph import GraphInfo
from baton.schemas.wire import Endpoint, PlanPublication, PlanReply, PlanRequest
from baton.service.planner import Planner
from baton.zenoh_config import loopback_config
from tests.conftest import DATABASES
from tests.service.node.stages import DelayedPoseStage, factory_with_stage
from tests.zenoh_util import node_on_port

FIG4 = DATABASES / "paper_fig4.yaml"
TABLE_STATES = [
    State(end_effector="e1", grasp=g, workspace=w)
    for g in ("g1", "g2", "g3")
    for w in ("w1", "w2", "w3")
]
POSE_G3_W3 = Pose(position=(0.55, -0.30, 0.10), quaternion_wxyz=(0.0, 1.0, 0.0, 0.0))
POSE_G1_W1 = Pose(position=(0.55, 0.30, 0.10), quaternion_wxyz=(1.0, 0.0, 0.0, 0.0))


@pytest.fixture(scope="module")
def local_planner() -> Planner:
    return Planner.from_path(FIG4)


def state_request(start: State, target: State, **kw) -> PlanRequest:
    return PlanRequest(
        object="cylinder", start=Endpoint(state=start), target=Endpoint(state=target), **kw
    )


def raw_get(session: zenoh.Session, key: str, payload: bytes | None, timeout: float = 5.0):
    """Every reply of one query, as (ok payload | None, err payload | None)."""
    replies = session.get(key, payload=payload, timeout=timeout)
    return [
        (r.ok.payload.to_bytes() if r.ok else None, r.err.payload.to_bytes() if r.err else None)
        for r in replies
    ]


# ---------------------------------------------------------------- round trips
def test_plans_match_in_process_planning(fig4_client, local_planner):
    for start, target in itertools.permutations(TABLE_STATES[:6], 2):
        request = state_request(start, target, request_id=f"{start}->{target}")
        remote = fig4_client.plan(request, timeout=5)
        local = local_planner.plan(request)
        assert remote.ok == local.ok
        assert remote.request_id == request.request_id
        assert remote.plan == local.plan
        assert remote.planner_id == fig4_client.planners()[0]
        assert {"semantic", "queue", "service"} <= set(remote.timing_ms)


def test_pose_endpoints_round_trip(fig4_client, local_planner):
    request = PlanRequest(
        object="cylinder", start=Endpoint(pose=POSE_G3_W3), target=Endpoint(pose=POSE_G1_W1)
    )
    reply = fig4_client.plan(request, timeout=5)
    assert reply.ok, reply.error
    assert reply.plan == local_planner.plan(request).plan
    assert str(reply.plan.states[0]) == "e1:g3:w3" and str(reply.plan.states[-1]) == "e1:g1:w1"
    assert reply.plan.cost == 8.0


def test_info_round_trip(fig4_node, fig4_client, local_planner):
    node, _ = fig4_node
    info = fig4_client.info(timeout=5)
    served = info.model_copy(update={"reload": None, "timeouts": None})  # the node's own
    assert served == local_planner.info().model_copy(update={"planner_id": node.planner_id})
    assert info.reload is not None and info.reload.enabled is node._settings.reload
    assert info.timeouts is not None
    assert info.timeouts.default_s == node._settings.default_timeout_s == 30.0
    assert info.timeouts.max_s == node._settings.max_timeout_s == 600.0
    assert info.database == "paper-fig4" and info.objects[0].states == 21
    assert fig4_client.infos(timeout=1) == [info]


def test_graph_round_trip_and_errors(fig4_node, fig4_client, local_planner):
    graph = fig4_client.graph("cylinder", timeout=5)
    assert isinstance(graph, GraphInfo)
    assert graph == local_planner.graph("cylinder")
    with pytest.raises(UnknownObject, match="cilinder"):
        fig4_client.graph("cilinder", timeout=5)
    _, connect = fig4_node
    with zenoh.open(loopback_config(connect=[connect])) as session:
        for bad in (None, b"{", b'{"object": 3}', b'{"object": "cylinder", "x": 1}'):
            (reply,) = raw_get(session, "baton/graph", bad)
            ok, err = reply
            assert ok is None and err is not None
            assert json.loads(err)["code"] == "invalid_request"


def test_every_plan_is_published(fig4_client):
    received: queue.SimpleQueue[PlanPublication] = queue.SimpleQueue()
    subscriber = fig4_client.subscribe_plans(received.put)
    try:
        time.sleep(0.2)  # let the subscription reach the node
        request = state_request(TABLE_STATES[2], TABLE_STATES[0], request_id="pub-1")
        reply = fig4_client.plan(request, timeout=5)
        publication = received.get(timeout=5)
    finally:
        subscriber.undeclare()
    assert publication.request_id == "pub-1"
    assert publication.plan == reply.plan
    assert publication.level == "semantic" and publication.planner_id == reply.planner_id
    assert len(publication.database_version) == 64


# ---------------------------------------------------------------- bad requests
GOOD = {
    "object": "cylinder",
    "start": {"state": {"end_effector": "e1", "grasp": "g3", "workspace": "w3"}},
    "target": {"state": {"end_effector": "e1", "grasp": "g1", "workspace": "w1"}},
}


def _with(**changes) -> bytes:
    return json.dumps({**GOOD, **changes}).encode()


def _without(key: str) -> bytes:
    return json.dumps({k: v for k, v in GOOD.items() if k != key}).encode()


BAD_REQUESTS: list[tuple[str, bytes | None, str, str | None]] = [
    ("no payload", None, "invalid_request", None),
    ("empty", b"", "invalid_request", None),
    ("truncated", b'{"object": "cyl', "invalid_request", None),
    ("not utf-8", b"\xff\xfe\x00{", "invalid_request", None),
    ("array", b"[1, 2]", "invalid_request", None),
    ("null", b"null", "invalid_request", None),
    ("number", b"42", "invalid_request", None),
    ("string", b'"plan please"', "invalid_request", None),
    ("empty object", b"{}", "invalid_request", None),
    ("no target", _without("target"), "invalid_request", None),
    ("object not a string", _with(object=5, request_id="r-obj"), "invalid_request", "r-obj"),
    ("execute as string", _with(execute="true", request_id="r-ex"), "invalid_request", "r-ex"),
    ("timeout as string", _with(timeout_s="2"), "invalid_request", None),
    ("negative timeout", _with(timeout_s=-1), "invalid_request", None),
    ("unknown level", _with(level="quantum"), "invalid_request", None),
    ("unknown field", _with(colour="red", request_id="r-uf"), "invalid_request", "r-uf"),
    (
        "unknown nested field",
        _with(start={"state": {**GOOD["start"]["state"], "hand": "x"}}),
        "invalid_request",
        None,
    ),
    (
        "state and pose",
        _with(start={**GOOD["start"], "pose": {"position": [0, 0, 0]}}),
        "invalid_request",
        None,
    ),
    ("bad id pattern", _with(object="cyl inder"), "invalid_request", None),
    (
        "zero quaternion",
        _with(target={"pose": {"position": [0.5, 0.3, 0.1], "quaternion_wxyz": [0, 0, 0, 0]}}),
        "invalid_request",
        None,
    ),
    (
        "NaN position",
        b'{"object":"cylinder","target":{"pose":{"position":[NaN,0,0]}}}',
        "invalid_request",
        None,
    ),
    ("request id too long", _with(request_id="x" * 500), "invalid_request", None),
    ("deep nesting", b"[" * 100_000 + b"]" * 100_000, "invalid_request", None),
    ("oversize", _with(request_id="big", padding="x" * 300_000), "invalid_request", None),
    ("execute semantic", _with(execute=True, request_id="r-es"), "invalid_request", "r-es"),
    ("no start, nothing observed", _without("start"), "invalid_request", None),
    ("unknown object", _with(object="cilinder", request_id="r-uo"), "unknown_object", "r-uo"),
    (
        "unknown state",
        _with(start={"state": {"end_effector": "e9", "grasp": "g3", "workspace": "w3"}}),
        "unknown_state",
        None,
    ),
    (
        "pose outside",
        _with(target={"pose": {"position": [5, 5, 5]}}),
        "pose_outside_workspaces",
        None,
    ),
    (
        "no matching grasp",
        _with(target={"pose": {"position": [0.55, 0.3, 0.4]}}),
        "no_matching_grasp",
        None,
    ),
    ("cartesian without scene", _with(level="cartesian"), "scene_mismatch", None),
]


@pytest.mark.parametrize(
    ("payload", "code", "request_id"),
    [case[1:] for case in BAD_REQUESTS],
    ids=[case[0] for case in BAD_REQUESTS],
)
def test_bad_requests_get_one_error_reply(fig4_node, payload, code, request_id):
    _, connect = fig4_node
    with zenoh.open(loopback_config(connect=[connect])) as session:
        started = time.monotonic()
        replies = raw_get(session, "baton/plan", payload)
        assert time.monotonic() - started < 2.0, "the reply must come at once, not by timeout"
    assert len(replies) == 1, replies
    ok, err = replies[0]
    assert err is None, err
    reply = PlanReply.model_validate_json(ok)
    assert not reply.ok and reply.error is not None
    assert reply.error.code == code, reply.error.message
    assert reply.request_id == request_id
    assert reply.error.message


def test_no_plan_when_every_arc_into_the_target_is_excluded(fig4_client, local_planner):
    graph = local_planner.graph_of("cylinder")
    target = TABLE_STATES[0]
    t = graph.index_of(target)
    excluded = [
        {"source": graph.states[s].model_dump(), "target": target.model_dump()}
        for s, d, _, _ in graph.arcs()
        if d == t
    ]
    request = PlanRequest.model_validate(
        {**GOOD, "target": {"state": target.model_dump()}, "exclude_arcs": excluded}
    )
    reply = fig4_client.plan(request, timeout=5)
    assert not reply.ok and reply.error.code == "no_plan"


# ---------------------------------------------------------------- observed start
def test_request_without_start_uses_the_observed_pose(fig4_node, fig4_client, local_planner):
    node, connect = fig4_node
    state = ExecutionState(
        sim_time=1.0,
        wall_time=time.time(),
        joint_names=[],
        joint_positions=[],
        hands={},
        objects={"cylinder": POSE_G3_W3},
        executor_id="ex1",
    )
    with zenoh.open(loopback_config(connect=[connect])) as session:
        token = session.liveliness().declare_token("baton/alive/executor/ex1")
        session.put("baton/execution/state", b"{not json")  # ignored, counted
        end = time.monotonic() + 5
        while node.observations.pose_of("cylinder") is None and time.monotonic() < end:
            session.put("baton/execution/state", state.model_dump_json())
            time.sleep(0.05)
        assert node.observations.pose_of("cylinder") == POSE_G3_W3
        assert node.observations.rejected >= 1
        request = PlanRequest(object="cylinder", target=Endpoint(state=TABLE_STATES[0]))
        reply = fig4_client.plan(request, timeout=5)
        token.undeclare()
    assert reply.ok, reply.error
    expected = local_planner.plan(request, observed_object_pose=POSE_G3_W3)
    assert reply.plan == expected.plan
    assert str(reply.plan.states[0]) == "e1:g3:w3"


# ---------------------------------------------------------------- lanes and execution
def test_slow_cartesian_requests_never_delay_semantic_ones(make_client):
    stage = DelayedPoseStage(delay_s=1.5)
    factory = factory_with_stage(stage)
    with node_on_port(FIG4, planner_factory=factory, workers=2) as (node, connect):
        client = make_client(connect)
        client.wait_for_planner(5)
        cartesian = [
            state_request(TABLE_STATES[2], TABLE_STATES[0], level="cartesian", request_id=f"c{i}")
            for i in range(2)
        ]
        slow: list[PlanReply] = []
        threads = [
            threading.Thread(target=lambda r=r: slow.append(client.plan(r, timeout=20)))
            for r in cartesian
        ]
        for t in threads:
            t.start()
        end = time.monotonic() + 5
        while stage.running == 0 and time.monotonic() < end:
            time.sleep(0.01)
        assert stage.running == 1, "the cartesian lane has one worker"
        started = time.monotonic()
        for i in range(50):
            reply = client.plan(state_request(TABLE_STATES[2], TABLE_STATES[0], request_id=f"s{i}"))
            assert reply.ok and reply.request_id == f"s{i}"
        assert stage.running == 1 and not slow, (
            f"50 semantic requests took {time.monotonic() - started:.2f} s: they must all be "
            "answered while the first cartesian request still runs"
        )
        for t in threads:
            t.join(20)
    assert sorted(r.request_id for r in slow) == ["c0", "c1"]
    assert all(r.ok and r.plan.cartesian is not None for r in slow)


def test_a_request_past_its_deadline_in_the_queue_times_out(make_client):
    stage = DelayedPoseStage(delay_s=1.0)
    with node_on_port(FIG4, planner_factory=factory_with_stage(stage)) as (node, connect):
        client = make_client(connect)
        client.wait_for_planner(5)
        first = threading.Thread(
            target=client.plan,
            args=(state_request(TABLE_STATES[2], TABLE_STATES[0], level="cartesian"),),
        )
        first.start()
        time.sleep(0.2)
        queued = state_request(
            TABLE_STATES[2], TABLE_STATES[0], level="cartesian", timeout_s=0.3, request_id="late"
        )
        reply = client.plan(queued, timeout=5)
        first.join(10)
    assert not reply.ok and reply.error.code == "timeout" and reply.request_id == "late"


def _to_execute(request_id: str | None) -> PlanRequest:
    """A cartesian request from g3 in w3 to g1 in w1, to be executed."""
    start, target = Endpoint(pose=POSE_G3_W3), Endpoint(pose=POSE_G1_W1)
    return PlanRequest(
        request_id=request_id, object="cylinder", start=start, target=target,
        level="cartesian", execute=True,
    )  # fmt: skip


@pytest.mark.parametrize("request_id", ["exec-1", None])
def test_execute_forwards_the_cartesian_plan_to_the_executor(make_client, request_id):
    """Without a request_id the planner gives the request one, so that a client can tell its
    execution's events (trial: a plain Zenoh client could not)."""
    stage = DelayedPoseStage()
    with node_on_port(FIG4, planner_factory=factory_with_stage(stage)) as (node, connect):
        with zenoh.open(loopback_config(connect=[connect])) as executor_session:
            runs: queue.SimpleQueue[ExecuteRequest] = queue.SimpleQueue()

            def executor(query: zenoh.Query) -> None:
                runs.put(ExecuteRequest.model_validate_json(query.payload.to_bytes()))
                query.reply(query.key_expr, b'{"accepted": true}')
                query.drop()

            queryable = executor_session.declare_queryable("baton/execution/run", executor)
            cartesian: queue.SimpleQueue[PlanPublication] = queue.SimpleQueue()
            client = make_client(connect)
            client.wait_for_planner(5)
            subscriber = client.subscribe_plans(cartesian.put, level="cartesian")
            time.sleep(0.3)
            reply = client.plan(_to_execute(request_id), timeout=5)
            run = runs.get(timeout=5)
            published = cartesian.get(timeout=5)
            subscriber.undeclare()
            queryable.undeclare()
    assert reply.ok and reply.plan.cartesian is not None
    if request_id is None:
        assert reply.request_id is not None and re.fullmatch(r"plan-[0-9a-f]{12}", reply.request_id)
    else:
        assert reply.request_id == request_id
    assert run.plan_id == reply.request_id and run.object == "cylinder"
    assert run.plan == reply.plan and run.target_pose == POSE_G1_W1
    assert published.plan == reply.plan and published.execute
    assert published.request_id == reply.request_id


def test_execute_with_no_executor_is_unavailable_with_the_plan(make_client):
    """The contract's 'unavailable: no executor answered': the plan was made and is in the
    reply, but a client asking to execute it learns that nothing runs (the client does not
    retry such a reply on another replica, which would find no executor either)."""
    stage = DelayedPoseStage()
    with node_on_port(FIG4, planner_factory=factory_with_stage(stage)) as (node, connect):
        client = make_client(connect)
        client.wait_for_planner(5)
        request = _to_execute("exec-none")
        t0 = time.monotonic()
        reply = client.plan(request, timeout=8)
        took = time.monotonic() - t0
        plain = client.plan(request.model_copy(update={"execute": False}), timeout=8)
    assert not reply.ok and reply.error is not None and reply.error.code == "unavailable"
    assert "no executor answered on baton/execution/run" in reply.error.message
    assert reply.plan is not None and reply.plan.cartesian is not None
    assert reply.request_id == "exec-none" and took < 4  # answered, not retried to the timeout
    assert plain.ok and plain.plan == reply.plan


@pytest.mark.parametrize("key", ["baton/**", "**", "baton/*", "baton/planner/*/plan"])
def test_a_wildcard_plan_query_is_never_acted_on(fig4_node, fig4_client, key):
    """A wildcard reaches every plan queryable it matches (shared and per replica), each of
    which would plan, publish (and execute): none plans, publishes or answers a plan."""
    node, connect = fig4_node
    published: queue.SimpleQueue[PlanPublication] = queue.SimpleQueue()
    subscriber = fig4_client.subscribe_plans(published.put, level="semantic")
    time.sleep(0.3)
    request = state_request(TABLE_STATES[0], TABLE_STATES[1], request_id="wild")
    with zenoh.open(loopback_config(connect=[connect])) as session:
        time.sleep(0.3)
        replies = raw_get(session, key, request.model_dump_json().encode(), timeout=2.0)
        exact = raw_get(session, "baton/plan", request.model_dump_json().encode())
    time.sleep(0.3)
    subscriber.undeclare()
    plans = []
    for ok, _err in replies:
        with contextlib.suppress(ValueError):  # info or graph answered (they only read)
            plans.append(PlanReply.model_validate_json(ok or b""))
    assert plans == [], plans
    assert len(exact) == 1 and PlanReply.model_validate_json(exact[0][0] or b"").ok
    seen = []
    while not published.empty():
        seen.append(published.get())
    assert [p.request_id for p in seen] == ["wild"]  # the exact request's, once


# ---------------------------------------------------------------- concurrency
def test_eight_clients_two_hundred_requests_each(fig4_node, make_client, local_planner):
    _, connect = fig4_node
    pairs = list(itertools.permutations(TABLE_STATES, 2))
    expected = {(str(a), str(b)): local_planner.plan(state_request(a, b)).plan for a, b in pairs}
    failures: list[str] = []
    counts = [0] * 8

    def run(k: int) -> None:
        client = make_client(connect)
        client.wait_for_planner(5)
        for i in range(200):
            a, b = pairs[(k * 200 + i) % len(pairs)]
            rid = f"c{k}-{i}"
            reply = client.plan(state_request(a, b, request_id=rid), timeout=10)
            if reply.request_id != rid or not reply.ok or reply.plan != expected[(str(a), str(b))]:
                failures.append(f"{rid}: {reply.request_id} {reply.error}")
            else:
                counts[k] += 1

    threads = [threading.Thread(target=run, args=(k,)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(120)
    assert not failures, failures[:5]
    assert counts == [200] * 8


# ---------------------------------------------------------------- shutdown
def test_clean_shutdown_finishes_in_flight_and_withdraws_the_token(make_client):
    stage = DelayedPoseStage(delay_s=0.5)
    factory = factory_with_stage(stage)
    with node_on_port(FIG4, planner_factory=factory, shutdown_grace_s=3) as (node, connect):
        client = make_client(connect)
        client.wait_for_planner(5)
        replies: list[PlanReply] = []
        request = state_request(
            TABLE_STATES[2], TABLE_STATES[0], level="cartesian", request_id="inflight"
        )
        worker = threading.Thread(target=lambda: replies.append(client.plan(request, timeout=10)))
        worker.start()
        end = time.monotonic() + 5
        while stage.running == 0 and time.monotonic() < end:
            time.sleep(0.01)
        started = time.monotonic()
        node.stop()  # the session stays open: the token must go by itself
        stopped_in = time.monotonic() - started
        worker.join(10)
        assert stopped_in < 3.0
        assert replies and replies[0].ok and replies[0].request_id == "inflight"
        end = time.monotonic() + 5
        while client.planners() and time.monotonic() < end:
            time.sleep(0.02)
        assert client.planners() == []
        with zenoh.open(loopback_config(connect=[connect])) as session:
            assert list(session.liveliness().get("baton/alive/**", timeout=1)) == []
            assert raw_get(session, "baton/plan", _with(), timeout=1) == []


def test_shutdown_answers_queued_requests_unavailable_after_the_grace(make_client):
    stage = DelayedPoseStage(delay_s=1.5)
    factory = factory_with_stage(stage)
    with node_on_port(FIG4, planner_factory=factory, shutdown_grace_s=0.3) as (node, connect):
        with zenoh.open(loopback_config(connect=[connect])) as session:
            pending = [
                session.get(
                    "baton/plan",
                    payload=_with(level="cartesian", request_id=f"q{i}"),
                    timeout=10,
                )
                for i in range(3)
            ]
            end = time.monotonic() + 5
            while (
                stage.running == 0 or node.pending()["cartesian"] < 3
            ) and time.monotonic() < end:
                time.sleep(0.01)
            started = time.monotonic()
            node.stop()
            assert time.monotonic() - started < 2.5
            replies = [
                PlanReply.model_validate_json(next(iter(p)).ok.payload.to_bytes()) for p in pending
            ]
    codes = sorted(r.error.code if r.error else "ok" for r in replies)
    # the running one is cancelled (timeout), the two queued ones are turned away
    assert codes == ["timeout", "unavailable", "unavailable"], replies


# ---------------------------------------------------------------- a synthetic database
def test_a_synthetic_sqlite_database_over_the_wire(tmp_path, make_client):
    import numpy as np

    from baton.service.database import write_sqlite
    from baton.service.database.synth import synthesize

    db = synthesize(
        arms=3, surfaces=1, grid=(3, 3), grasps_per_end_effector=8, transition_density=0.2, seed=3,
        objects=2,
    )  # fmt: skip
    path = tmp_path / "synth.db"
    write_sqlite(db, path)
    local = Planner.from_path(path)
    rng = np.random.default_rng(5)
    with node_on_port(path) as (node, connect):
        client = make_client(connect)
        client.wait_for_planner(5)
        assert client.info().model_copy(
            update={"reload": None, "timeouts": None}
        ) == local.info().model_copy(update={"planner_id": node.planner_id})
        for obj in (o.id for o in db.objects):
            graph = local.graph_of(obj)
            assert client.graph(obj) == local.graph(obj)
            for _ in range(40):
                s, t = (int(x) for x in rng.integers(graph.num_states, size=2))
                request = PlanRequest(
                    object=obj,
                    start=Endpoint(state=graph.state(s)),
                    target=Endpoint(state=graph.state(t)),
                )
                remote, expected = client.plan(request, timeout=10), local.plan(request)
                assert remote.ok == expected.ok and remote.plan == expected.plan
                assert remote.error == expected.error
