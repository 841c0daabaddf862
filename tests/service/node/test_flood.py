"""A flood of small plan requests cannot stop a planner hearing everyone else.

A planner took each plan queryable's queries through a FIFO of 4,096: full, it blocked the
service's Zenoh thread, which receives every message (other clients' requests, the
executor's states, liveliness), and the router, its queue to the planner full, closed the
planner's transport ("Unable to push non droppable network message ... Closing transport!",
outside trial: three clients sending 20,000 requests each on the large database; every
request queued then was lost, and another client's plan timed out). The queries now wait in
a ring of ``queue_limit``: full, the oldest waiting one is dropped (its querier gets the end
of the replies at once, with none) and the service never stops receiving.
"""

from __future__ import annotations

import sys
import threading
import time

import zenoh

from baton.zenoh_config import loopback_config
from tests.conftest import DATABASES
from tests.service.node.test_node import TABLE_STATES, state_request
from tests.zenoh_util import SERVE_READY, endpoint, free_port, running, zenohd

PLAN_S = 0.005
"""How long each plan of the slowed planner takes (asleep): 200 plans a second."""
FLOOD = 8000
"""Queries sent at once: 40 s of the planner's work, twice what the old FIFO held."""


def test_a_flood_of_small_requests_leaves_the_planner_serving_others(make_client) -> None:
    lock = threading.Lock()
    counts = {"replies": 0, "ends": 0}

    def on_reply(_reply: zenoh.Reply) -> None:
        with lock:
            counts["replies"] += 1

    def on_end() -> None:
        with lock:
            counts["ends"] += 1

    port = free_port()
    db = DATABASES / "paper_fig4.yaml"
    argv = [sys.executable, "-m", "tests.service.node.slow_serve"]
    with zenohd(port) as router:
        with running([*argv, str(db), endpoint(port), str(PLAN_S), "64"], ready=SERVE_READY):
            probe = make_client(endpoint(port))
            probe.wait_for_planner(10)
            body = state_request(TABLE_STATES[2], TABLE_STATES[0]).model_dump_json().encode()
            key = probe.keys.shared("plan")
            with zenoh.open(loopback_config(connect=[endpoint(port)], mode="client")) as flooder:
                handler = zenoh.handlers.Callback(on_reply, on_end, indirect=False)
                for _ in range(FLOOD):
                    flooder.get(key, handler, payload=body, timeout=120)
                # Another client, meanwhile: each of its plans comes back (behind at most
                # the ring's 64 queries, or dropped from it and sent again).
                started = time.monotonic()
                for i in range(5):
                    request = state_request(TABLE_STATES[2], TABLE_STATES[0], request_id=f"p{i}")
                    reply = probe.plan(request, timeout=5)
                    assert reply.ok and reply.request_id == f"p{i}", reply.error
                probe_s = time.monotonic() - started
                end = time.monotonic() + 20
                while time.monotonic() < end:
                    with lock:
                        if counts["ends"] == FLOOD:
                            break
                    time.sleep(0.05)
            with lock:
                ends, replies = counts["ends"], counts["replies"]
            after = probe.plan(state_request(TABLE_STATES[2], TABLE_STATES[0]), timeout=5)
        log = router.output
    assert "Closing transport" not in log, log[-2000:]
    assert ends == FLOOD, f"{FLOOD - ends} of {FLOOD} flood queries never ended"
    assert 0 < replies < FLOOD, f"{replies} of {FLOOD} flood queries answered"
    assert probe_s < 10, f"5 plans took {probe_s:.1f} s behind the flood"
    assert after.ok, after.error
