"""Through the real zenohd: replicas under load with kill -9, SIGTERM of a replica under
load, hot reload under load. Every `baton serve` is a subprocess in Zenoh client mode."""

from __future__ import annotations

import os
import shutil
import signal
import threading
import time
from collections import Counter
from collections.abc import Iterator
from contextlib import ExitStack
from pathlib import Path

import pytest

from baton.client import PlannerClient
from baton.schemas.common import State
from baton.schemas.wire import Endpoint, PlanReply, PlanRequest
from baton.zenoh_config import loopback_config
from tests.conftest import DATABASES
from tests.zenoh_util import (
    SERVE_READY,
    endpoint,
    free_port,
    require_zenohd,
    running,
    serve_argv,
    zenohd,
)

pytestmark = pytest.mark.zenohd

FIG4 = DATABASES / "paper_fig4.yaml"
REQUEST = PlanRequest(
    object="cylinder",
    start=Endpoint(state=State(end_effector="e1", grasp="g3", workspace="w3")),
    target=Endpoint(state=State(end_effector="e1", grasp="g1", workspace="w1")),
)


@pytest.fixture(scope="module")
def router() -> Iterator[str]:
    require_zenohd()
    port = free_port()
    with zenohd(port):
        yield endpoint(port)


class Load:
    """``n`` client threads, each with its own session, planning until stopped."""

    def __init__(self, router: str, prefix: str, n: int = 4) -> None:
        self.router, self.prefix = router, prefix
        self.failures: list[str] = []
        self.replies: list[tuple[float, PlanReply]] = []
        self._stop = threading.Event()
        self._lock = threading.Lock()
        self._threads = [threading.Thread(target=self._run, args=(k,)) for k in range(n)]

    def __enter__(self) -> Load:
        for t in self._threads:
            t.start()
        return self

    def __exit__(self, *_exc: object) -> None:
        self._stop.set()
        for t in self._threads:
            t.join(30)

    def _run(self, k: int) -> None:
        config = loopback_config(connect=[self.router], mode="client")
        with PlannerClient.open(config, prefix=self.prefix) as client:
            client.wait_for_planner(10)
            i = 0
            while not self._stop.is_set():
                rid = f"c{k}-{i}"
                try:
                    reply = client.plan(REQUEST.model_copy(update={"request_id": rid}), timeout=10)
                except Exception as exc:  # a lost request is what this test looks for
                    with self._lock:
                        self.failures.append(f"{rid}: {type(exc).__name__}: {exc}")
                else:
                    with self._lock:
                        if not reply.ok or reply.request_id != rid or reply.plan.cost != 8.0:
                            self.failures.append(f"{rid}: {reply.error}")
                        self.replies.append((time.monotonic(), reply))
                i += 1

    def count(self) -> int:
        with self._lock:
            return len(self.replies)

    def wait_for(self, n: int, timeout: float = 20.0) -> None:
        end = time.monotonic() + timeout
        start = self.count()
        while self.count() < start + n and time.monotonic() < end:
            time.sleep(0.02)
        assert self.count() >= start + n, f"load stalled: {self.failures[:3]}"


def _replica(router_port: str, prefix: str, planner_id: str, db: Path = FIG4, **kw) -> list[str]:
    port = int(router_port.rsplit(":", 1)[1])
    return serve_argv(db, connect=port, mode="client", prefix=prefix, planner_id=planner_id, **kw)


def test_replicas_survive_kill_9_without_losing_requests(router):
    prefix = "kill9"
    with ExitStack() as stack:
        replicas = {
            name: stack.enter_context(running(_replica(router, prefix, name), ready=SERVE_READY))
            for name in ("r0", "r1", "r2")
        }
        with Load(router, prefix, n=4) as load:
            load.wait_for(300)
            killed_at = time.monotonic()
            replicas["r0"].popen.send_signal(signal.SIGKILL)
            load.wait_for(300)
            replicas["r1"].popen.send_signal(signal.SIGKILL)
            load.wait_for(300)
        assert replicas["r0"].popen.wait(5) == -signal.SIGKILL
    assert not load.failures, load.failures[:5]
    before = Counter(r.planner_id for t, r in load.replies if t < killed_at)
    assert set(before) == {"r0", "r1", "r2"}, f"load not spread: {before}"
    last = Counter(r.planner_id for _, r in load.replies[-200:])
    assert set(last) == {"r2"}, last


def test_sigterm_of_a_replica_under_load_loses_nothing(router):
    prefix = "term"
    with (
        running(_replica(router, prefix, "a"), ready=SERVE_READY) as a,
        running(_replica(router, prefix, "b"), ready=SERVE_READY),
    ):
        with Load(router, prefix, n=4) as load:
            load.wait_for(200)
            started = time.monotonic()
            assert a.stop(signal.SIGTERM, timeout=10) == 0
            stopped_in = time.monotonic() - started
            load.wait_for(200)
            with PlannerClient.open(
                loopback_config(connect=[router], mode="client"), prefix=prefix
            ) as watcher:
                assert watcher.wait_for_planner(5) == ["b"], "a's token is withdrawn"
    assert stopped_in < 5
    assert not load.failures, load.failures[:5]
    assert {r.planner_id for _, r in load.replies[-100:]} == {"b"}


def test_hot_reload_through_zenohd_under_load(router, tmp_path: Path):
    prefix = "reload"
    db = tmp_path / "fig4.yaml"
    shutil.copyfile(FIG4, db)
    original = db.read_text(encoding="utf-8")
    with running(_replica(router, prefix, "hot", db=db), ready=SERVE_READY) as proc:
        with Load(router, prefix, n=3) as load:
            load.wait_for(100)
            config = loopback_config(connect=[router], mode="client")
            with PlannerClient.open(config, prefix=prefix) as client:
                client.wait_for_planner(5)
                first = client.info().database_version
                tmp = db.with_suffix(".tmp")
                tmp.write_text(original.replace("name: paper-fig4\n", "name: fig4-hot\n"))
                os.replace(tmp, db)
                end = time.monotonic() + 10
                while client.info().database == "paper-fig4" and time.monotonic() < end:
                    time.sleep(0.05)
                info = client.info()
            load.wait_for(100)
    assert info.database == "fig4-hot" and info.database_version != first, proc.output
    assert not load.failures, load.failures[:5]


def test_two_cells_on_one_router_are_independent(router):
    from baton.schemas.errors import Unavailable
    from tests.zenoh_util import node_on_port

    config = loopback_config(connect=[router], mode="client")
    with (
        node_on_port(FIG4, connect=[router], prefix="cellA/baton", planner_id="a1"),
        node_on_port(FIG4, connect=[router], prefix="cellB/baton", planner_id="b1"),
        PlannerClient.open(config, prefix="cellA/baton") as a,
        PlannerClient.open(
            loopback_config(connect=[router], mode="client"), prefix="cellB/baton"
        ) as b,
    ):
        assert a.wait_for_planner(5) == ["a1"] and b.wait_for_planner(5) == ["b1"]
        assert {a.plan(REQUEST).planner_id for _ in range(10)} == {"a1"}
        assert {b.plan(REQUEST).planner_id for _ in range(10)} == {"b1"}
        seen_by_b: list = []
        sub = b.subscribe_plans(seen_by_b.append)
        time.sleep(0.3)
        a.plan(REQUEST)
        time.sleep(0.3)
        sub.undeclare()
        assert seen_by_b == [], "cell B sees no plan of cell A"
        with (
            PlannerClient.open(
                loopback_config(connect=[router], mode="client"), prefix="cellC/baton"
            ) as c,
            pytest.raises(Unavailable),
        ):
            c.plan(REQUEST, timeout=0.5)


def test_a_subprocess_of_this_module_is_never_left_running(router):
    # the fixtures above terminate what they start; make sure no replica outlived its test
    import psutil

    me = psutil.Process()
    leftovers = [p for p in me.children(recursive=True) if "serve" in " ".join(p.cmdline())]
    assert not leftovers, [p.cmdline() for p in leftovers]
