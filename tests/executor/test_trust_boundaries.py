"""The executor's trust boundaries, over real Zenoh on loopback (no TLS: whatever the
transport): only a query on exactly a command key is a command, and every request is bounded
before anything is allocated from it. Each test is one finding of issue 13."""

from __future__ import annotations

import json
import time

import numpy as np

from baton.schemas import codec
from baton.schemas.execution import ExecuteRequest, ExecutorAck
from baton.schemas.limits import MAX_ID_LENGTH, MAX_MESSAGE_LENGTH, MAX_STEP_DURATION_S
from tests.executor import gantry
from tests.executor.test_node import _query, _request, _until, _wait_token, cell


def _replies(session, key: str) -> list[str]:
    return [str(r.ok.key_expr) for r in session.get(key, timeout=2.0) if r.ok is not None]


def _after_ok(c) -> None:
    """The executor still runs a plan to the end."""
    _wait_token(c["session"], c["keys"].alive_executor("sim1"))
    reply = c["client"].plan(_request(f"after-{time.monotonic_ns()}"), timeout=10.0)
    assert reply.ok, reply.error
    assert _until(c["events"], {"plan_done", "plan_failed"})[-1].kind == "plan_done"


def test_a_wildcard_query_never_stops_a_running_plan():
    with cell() as c:
        c["node"].executor._pacer.speed = 1.0  # real time: the plan runs for seconds
        assert c["client"].plan(_request("watched"), timeout=10.0).ok
        _until(c["events"], {"step_started"}, 10.0)
        answered = _replies(c["session"], "baton/**") + _replies(c["session"], "**")
        assert not any("/execution/" in key for key in answered), answered
        seen = _until(c["events"], {"stopped", "plan_done", "plan_failed"}, 60.0)
        assert seen[-1].kind == "plan_done", [(e.kind, e.message) for e in seen]


def test_a_wildcard_query_never_resets_an_idle_executor():
    with cell() as c:
        assert c["client"].plan(_request("moved"), timeout=10.0).ok
        assert _until(c["events"], {"plan_done", "plan_failed"})[-1].kind == "plan_done"
        before = c["sim"].snapshot().objects["cylinder"].position
        assert np.allclose(before, gantry.TARGET, atol=0.01)
        for pattern in ("**", "baton/**", "baton/execution/*"):
            _replies(c["session"], pattern)
        time.sleep(0.3)
        after = c["sim"].snapshot().objects["cylinder"].position
        assert np.allclose(after, before, atol=1e-3), "a wildcard query reset the world"


def test_a_stop_with_a_malformed_payload_is_refused():
    with cell() as c:
        (ack,) = _query(c["session"], c["keys"].execution_stop, b'{"everything": true}')
        assert not ack.ok and ack.reason == "invalid"
        (ack,) = _query(c["session"], c["keys"].execution_stop, b"{}")
        assert ack.ok


def test_huge_trajectory_times_are_refused_before_any_allocation():
    with cell() as c:
        body = json.loads(
            ExecuteRequest(
                plan_id="huge", object="cylinder", plan=gantry.pick_place_plan()
            ).model_dump_json()
        )
        step = next(s for s in body["plan"]["cartesian"]["steps"] if s.get("trajectory"))
        step["trajectory"]["times"] = [t * 1e6 for t in step["trajectory"]["times"]]
        started = time.monotonic()
        (ack,) = _query(c["session"], c["keys"].execution_run, json.dumps(body))
        assert time.monotonic() - started < 2.0
        assert not ack.ok and ack.reason == "invalid"
        assert f"{MAX_STEP_DURATION_S:g}" in ack.message
        assert c["sim"].time < 1.0  # nothing ran
        _after_ok(c)


def test_a_long_plan_total_duration_is_refused():
    plan = json.loads(gantry.pick_place_plan().model_dump_json())
    steps = plan["cartesian"]["steps"]
    template = next(s for s in steps if s.get("trajectory"))
    template["trajectory"]["times"] = [0.0, MAX_STEP_DURATION_S]
    template["trajectory"]["positions"] = [template["trajectory"]["positions"][0]] * 2
    plan["cartesian"]["steps"] = [template] * 8  # 8 x 300 s > the plan limit
    with cell() as c:
        body = json.dumps({"plan_id": "long", "object": "cylinder", "plan": plan})
        (ack,) = _query(c["session"], c["keys"].execution_run, body)
        assert not ack.ok and ack.reason == "invalid" and "over the limit" in ack.message


def test_a_megabyte_plan_id_is_refused_and_never_echoed():
    with cell() as c:
        body = json.loads(
            ExecuteRequest(
                plan_id="x", object="cylinder", plan=gantry.pick_place_plan()
            ).model_dump_json()
        )
        body["plan_id"] = "p" * 1_100_000
        (ack,) = _query(c["session"], c["keys"].execution_run, json.dumps(body))
        assert not ack.ok and ack.reason == "invalid"
        assert str(MAX_ID_LENGTH) in ack.message
        assert ack.plan_id is None and len(ack.message) <= MAX_MESSAGE_LENGTH
        event = _until(c["events"], {"plan_rejected"}, 5.0)[-1]
        assert len(event.model_dump_json()) < 4 * MAX_MESSAGE_LENGTH
        _after_ok(c)


def test_an_internal_error_sends_no_exception_text():
    with cell() as c:
        executor = c["node"].executor

        def explode(_request: ExecuteRequest) -> ExecutorAck:
            raise MemoryError("Unable to allocate 29.0 GiB for /home/secret/array")

        real = executor.submit
        executor.submit = explode  # type: ignore[method-assign]
        try:
            body = ExecuteRequest(
                plan_id="boom", object="cylinder", plan=gantry.pick_place_plan()
            ).model_dump_json()
            (ack,) = _query(c["session"], c["keys"].execution_run, body)
        finally:
            executor.submit = real  # type: ignore[method-assign]
        assert not ack.ok and ack.message == codec.INTERNAL_MESSAGE
        assert "secret" not in ack.message and "GiB" not in ack.message
        _after_ok(c)


def test_an_oversize_payload_is_refused_before_it_is_read():
    with cell() as c:
        limit = c["node"].settings.max_payload_bytes
        acks = _query(c["session"], c["keys"].execution_run, b" " * (limit + 1))
        assert len(acks) == 1 and not acks[0].ok and acks[0].reason == "invalid"
        assert "exceeds the limit" in acks[0].message
        _after_ok(c)
