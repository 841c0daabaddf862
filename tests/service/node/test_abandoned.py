"""Abandoned work on the real node (vito scene, real planning) over loopback: queued cartesian
requests are answered ``timeout`` at their deadline while the lane's worker is still busy,
and 15 abandoned requests do not delay a legitimate one beyond the work ahead of it."""

from __future__ import annotations

import threading
import time

import zenoh

from baton.demo.experiments import default_database, paper_experiments
from baton.schemas.wire import Endpoint, PlanReply, PlanRequest
from baton.zenoh_config import loopback_config
from tests.zenoh_util import node_on_port

ABANDONED_TIMEOUT_S = 0.05


def _request(k: int, rid: str, timeout_s: float | None = None) -> bytes:
    exp = paper_experiments()[k % 2]
    return (
        PlanRequest(
            request_id=rid,
            object=exp.object,
            start=Endpoint(pose=exp.start_pose),
            target=Endpoint(pose=exp.target_pose),
            level="cartesian",
            seed=k,
            timeout_s=timeout_s,
        )
        .model_dump_json(exclude_none=True)
        .encode()
    )


def _ask(session: zenoh.Session, payload: bytes, timeout: float) -> tuple[PlanReply | None, float]:
    """(the reply or None, seconds until it came)."""
    sent = time.monotonic()
    for reply in session.get("baton/plan", payload=payload, timeout=timeout):
        if reply.ok is not None:
            return PlanReply.model_validate_json(
                reply.ok.payload.to_bytes()
            ), time.monotonic() - sent
    return None, time.monotonic() - sent


def test_abandoned_queries_expire_at_their_deadline_and_delay_nobody():
    with node_on_port(default_database(), scene="vito", cartesian_workers=1) as (node, connect):
        with zenoh.open(loopback_config(connect=[connect])) as session:
            time.sleep(0.3)  # routes settle
            warm, _ = _ask(session, _request(0, "warm"), 60)
            assert warm is not None and warm.ok, warm
            alone, alone_s = _ask(session, _request(1, "alone"), 60)
            assert alone is not None and alone.ok, alone
            results: dict[str, tuple[PlanReply | None, float]] = {}

            def ask(name: str, payload: bytes, timeout: float) -> None:
                results[name] = _ask(session, payload, timeout)

            # Two real plans occupy the one cartesian worker; 15 requests with a 50 ms
            # deadline queue behind them (their queriers listen 2 s, so the replies are
            # seen), then a legitimate one.
            threads = [
                threading.Thread(target=ask, args=(f"busy{k}", _request(2 + k, f"busy{k}"), 60))
                for k in range(2)
            ]
            threads += [
                threading.Thread(
                    target=ask,
                    args=(f"a{k}", _request(10 + k, f"a{k}", ABANDONED_TIMEOUT_S), 2.0),
                )
                for k in range(15)
            ]
            for t in threads:
                t.start()
                time.sleep(0.002)
            legit = threading.Thread(target=ask, args=("legit", _request(3, "legit"), 60))
            legit.start()
            for t in [*threads, legit]:
                t.join(60)
    # the worker frees when busy1 ends (two real plans after it was sent, just before the
    # abandoned ones): they must be answered before that, near their deadline (0.15 s of
    # slack read 0.204 s once on a loaded 2-core machine: the bound is the worker's time)
    worker_free = results["busy1"][1]
    for k in range(15):
        reply, took = results[f"a{k}"]
        assert reply is not None and reply.error is not None, f"a{k}: {reply}"
        assert reply.error.code == "timeout", reply.error
        assert took < min(worker_free, ABANDONED_TIMEOUT_S + 0.5), (
            f"a{k} was answered {took:.3f} s after it was sent (the worker freed after "
            f"{worker_free:.3f} s): queued work must expire at its deadline "
            f"({ABANDONED_TIMEOUT_S} s), not when a worker frees"
        )
    busy = [results[f"busy{k}"][0] for k in range(2)]
    assert all(r is not None and r.ok for r in busy), busy
    reply, took = results["legit"]
    assert reply is not None and reply.ok, reply
    ahead = sum(r.timing_ms["cartesian"] for r in busy if r is not None) / 1e3
    # The legitimate request waits for the two real plans ahead of it, never for the
    # abandoned ones (each answered in well under a millisecond).
    assert reply.timing_ms["queue"] / 1e3 < ahead + 0.25, (reply.timing_ms, ahead)
    assert took < ahead + 3 * alone_s + 0.5, (took, ahead, alone_s)
