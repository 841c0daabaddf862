"""Large plan requests cannot hold the threads that serve small ones (security trial: 300
requests at the payload limit, 25 ms each to decode and plan, held both receiving threads
of the shared key, and another client's request with a 1 s timeout came back 8 s later)."""

from __future__ import annotations

import json
import time

import zenoh

from baton.schemas.wire import PlanReply
from baton.service.node.node import LARGE_LANE_CAPACITY, LARGE_REQUEST_BYTES
from baton.zenoh_config import loopback_config
from tests.conftest import DATABASES
from tests.zenoh_util import node_on_port

STATES = [
    {"end_effector": "table", "grasp": "table_upright", "workspace": w}
    for w in ("left", "middle", "right")
]
SMALL = {"object": "cylinder", "start": {"state": STATES[2]}, "target": {"state": STATES[0]}}


def test_a_flood_of_large_requests_leaves_small_ones_served_in_time() -> None:
    arcs = [{"source": STATES[i % 3], "target": STATES[(i + 1) % 3]} for i in range(1600)]
    large = json.dumps({**SMALL, "exclude_arcs": arcs}, separators=(",", ":"))
    assert 200_000 < len(large) < 256 * 1024 and len(large) > LARGE_REQUEST_BYTES
    with node_on_port(DATABASES / "vito_cylinder.yaml") as (node, ep):
        conf = loopback_config(connect=[ep])
        with zenoh.open(conf) as flooder, zenoh.open(conf) as other:
            time.sleep(0.5)
            key = node.keys.shared("plan")
            flood = [flooder.get(key, payload=large, timeout=60) for _ in range(200)]
            time.sleep(0.3)
            started = time.monotonic()
            body = json.dumps({**SMALL, "request_id": "small", "timeout_s": 1.0})
            (reply,) = [r for r in other.get(key, payload=body, timeout=10) if r.ok]
            waited = time.monotonic() - started
            small = PlanReply.model_validate_json(reply.ok.payload.to_bytes())
            codes = []
            for handler in flood:
                for r in handler:
                    if r.ok is not None:
                        answer = PlanReply.model_validate_json(r.ok.payload.to_bytes())
                        codes.append("ok" if answer.ok else answer.error.code)
    assert small.ok and small.request_id == "small", small.error
    assert waited < 1.0, waited
    assert len(codes) == 200 and set(codes) <= {"ok", "unavailable"}, set(codes)
    # the lane took what it could hold, the rest were told to come back, none waited long
    assert codes.count("unavailable") >= 200 - 4 * LARGE_LANE_CAPACITY
