"""Fuzzing the plan queryable: random bytes, random JSON, mutations of good requests.

Every payload must get exactly one reply, a valid PlanReply with a contract error code (or a
plan equal to in-process planning); afterwards the service still plans correctly.
"""

from __future__ import annotations

import copy
import json
from collections.abc import Iterator

import pytest
import zenoh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from baton.schemas.errors import ErrorCode
from baton.schemas.wire import PlanReply, PlanRequest
from baton.service.planner import Planner
from baton.zenoh_config import loopback_config
from tests.conftest import DATABASES

CODES = set(ErrorCode.__args__)  # type: ignore[attr-defined]
EXAMPLES = 1500  # per strategy: about 4,500 payloads in all

IDS = ["e1", "e2", "e3", "g1", "g3", "g5", "g9", "w1", "w2", "w3", "cylinder", "x"]
GOOD = {
    "request_id": "good",
    "object": "cylinder",
    "start": {"state": {"end_effector": "e1", "grasp": "g3", "workspace": "w3"}},
    "target": {"pose": {"position": [0.55, 0.30, 0.10], "quaternion_wxyz": [1, 0, 0, 0]}},
    "level": "semantic",
    "execute": False,
    "timeout_s": 5,
}

json_values = st.recursive(
    st.none()
    | st.booleans()
    | st.integers(-(2**70), 2**70)
    | st.floats(allow_nan=False)
    | st.text(max_size=20)
    | st.sampled_from(IDS),
    lambda children: (
        st.lists(children, max_size=5)
        | st.dictionaries(
            st.sampled_from([*GOOD, *IDS, "pose", "state", "position"]), children, max_size=5
        )
    ),
    max_leaves=25,
)


def _paths(value, prefix=()) -> Iterator[tuple]:
    yield prefix
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _paths(v, (*prefix, k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _paths(v, (*prefix, i))


@st.composite
def mutated_requests(draw) -> bytes:
    doc = copy.deepcopy(GOOD)
    for _ in range(draw(st.integers(1, 3))):
        paths = [p for p in _paths(doc) if p]
        path = draw(st.sampled_from(paths))
        parent = doc
        for step in path[:-1]:
            parent = parent[step]
        action = draw(st.sampled_from(["replace", "delete", "add", "id"]))
        if action == "replace":
            parent[path[-1]] = draw(json_values)
        elif action == "delete" and isinstance(parent, dict):
            del parent[path[-1]]
        elif action == "add" and isinstance(parent, dict):
            parent[draw(st.text(min_size=1, max_size=8))] = draw(json_values)
        elif action == "id":
            parent[path[-1]] = draw(st.sampled_from(IDS))
        if not isinstance(doc, dict):
            break
    text = json.dumps(doc)
    if draw(st.booleans()) and len(text) > 2:  # sometimes also corrupt the bytes
        cut = draw(st.integers(1, len(text) - 1))
        text = (
            text[:cut] + draw(st.sampled_from(["", "}", "]", ",", '"', "\\", "\x00"])) + text[cut:]
        )
    return text.encode("utf-8", "surrogatepass")


@pytest.fixture(scope="module")
def raw_session(fig4_node) -> Iterator[zenoh.Session]:
    _, connect = fig4_node
    with zenoh.open(loopback_config(connect=[connect])) as session:
        yield session


@pytest.fixture(scope="module")
def local() -> Planner:
    return Planner.from_path(DATABASES / "paper_fig4.yaml")


def _check(session: zenoh.Session, local: Planner, payload: bytes) -> None:
    replies = list(session.get("baton/plan", payload=payload, timeout=5))
    assert len(replies) == 1, f"{len(replies)} replies to {payload[:200]!r}"
    assert replies[0].ok is not None, replies[0].err
    reply = PlanReply.model_validate_json(replies[0].ok.payload.to_bytes())
    if reply.ok:
        request = PlanRequest.model_validate_json(payload, strict=True)
        assert reply.plan == local.plan(request).plan
    else:
        assert reply.error.code in CODES and reply.error.message


FUZZ = settings(
    max_examples=EXAMPLES,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
    database=None,
)


@FUZZ
@given(payload=st.binary(max_size=600))
def test_random_bytes(raw_session, local, payload):
    _check(raw_session, local, payload)


@FUZZ
@given(value=json_values)
def test_random_json(raw_session, local, value):
    _check(raw_session, local, json.dumps(value).encode())


@FUZZ
@given(payload=mutated_requests())
def test_mutated_requests(raw_session, local, payload):
    _check(raw_session, local, payload)


def test_service_still_plans_after_the_fuzz(fig4_client, local):
    request = PlanRequest.model_validate(GOOD)
    reply = fig4_client.plan(request, timeout=5)
    assert reply.ok and reply.request_id == "good"
    assert reply.plan == local.plan(request).plan
