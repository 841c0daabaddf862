"""Lanes: queued jobs expire at their deadline while a worker is still busy."""

from __future__ import annotations

import threading
import time

from baton.service.node.lanes import Job, Lane


def _blocker(release: threading.Event, started: threading.Event) -> Job:
    def run() -> None:
        started.set()
        release.wait(10)

    return Job(run=run, reject=lambda reason: None)


def test_a_queued_job_expires_at_its_deadline_while_the_worker_is_busy():
    lane = Lane("t", workers=1, capacity=100)
    lane.start()
    release, started = threading.Event(), threading.Event()
    assert lane.submit(_blocker(release, started))
    assert started.wait(5)
    expired_at: dict[int, float] = {}
    ran: list[int] = []
    submitted = time.monotonic()
    for k in range(15):
        assert lane.submit(
            Job(
                run=lambda k=k: ran.append(k),
                reject=lambda reason: None,
                deadline=submitted + 0.1 + 0.01 * k,
                expire=lambda k=k: expired_at.setdefault(k, time.monotonic()),
            )
        )
    legit: list[float] = []
    assert lane.submit(Job(run=lambda: legit.append(time.monotonic()), reject=lambda r: None))
    end = time.monotonic() + 5
    while len(expired_at) < 15 and time.monotonic() < end:
        time.sleep(0.01)
    try:
        assert sorted(expired_at) == list(range(15)), "every queued job expired"
        for k, at in expired_at.items():
            late = at - (submitted + 0.1 + 0.01 * k)
            assert 0 <= late < 0.1, f"job {k} expired {late:.3f} s after its deadline"
        assert lane.pending == 2, "only the running blocker and the legitimate job are left"
        assert lane.expired == 15
    finally:
        release.set()
    assert lane.drain(5)
    assert ran == [] and len(legit) == 1, "expired jobs never run; the legitimate one does"
    lane.close()
    assert lane.join(5)


def test_without_expire_a_job_is_rejected_with_the_reason():
    lane = Lane("t", workers=1, capacity=10)
    lane.start()
    release, started = threading.Event(), threading.Event()
    lane.submit(_blocker(release, started))
    assert started.wait(5)
    reasons: list[str] = []
    lane.submit(Job(run=lambda: None, reject=reasons.append, deadline=time.monotonic() + 0.05))
    end = time.monotonic() + 5
    while not reasons and time.monotonic() < end:
        time.sleep(0.01)
    release.set()
    assert reasons == ["its deadline passed while queued in lane t"]
    lane.close()
    assert lane.join(5)


def test_a_closed_lane_drains_jobs_without_deadlines_and_exits():
    lane = Lane("t", workers=2, capacity=10)
    lane.start()
    ran: list[int] = []
    for k in range(5):
        lane.submit(Job(run=lambda k=k: ran.append(k), reject=lambda r: None))
    lane.close()
    assert lane.drain(5) and lane.join(5)
    assert sorted(ran) == list(range(5))
