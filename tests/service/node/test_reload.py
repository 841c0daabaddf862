"""Hot reload of the database file: atomic swap under load, broken files ignored."""

from __future__ import annotations

import os
import threading
import time
from pathlib import Path

from baton.schemas.common import State
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.database import write_sqlite
from baton.service.database.yaml_io import read_yaml
from baton.service.factory import build_planner
from baton.service.node.reload import DatabaseWatcher, PlannerSlot, load_planner
from baton.service.planner import Planner
from tests.zenoh_util import node_on_port

START = State(end_effector="e1", grasp="g3", workspace="w3")
TARGET = State(end_effector="e1", grasp="g1", workspace="w1")


def _renamed(text: str, name: str) -> str:
    assert "name: paper-fig4\n" in text
    return text.replace("name: paper-fig4\n", f"name: {name}\n")


def _replace_atomically(path: Path, text: str) -> None:
    tmp = path.with_suffix(".tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


def _wait(predicate, timeout: float = 10.0) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.02)
    return predicate()


def _factory(path: Path, scene: str | None) -> Planner:
    return build_planner(path, scene)


def test_watcher_swaps_on_change_and_ignores_a_broken_file(fig4_copy: Path):
    slot = PlannerSlot(load_planner(fig4_copy, None, _factory, "p1"))
    first = slot.current
    watcher = DatabaseWatcher(
        slot, fig4_copy, interval=10.0, load=lambda: load_planner(fig4_copy, None, _factory, "p1")
    )
    assert not watcher.poll(), "nothing changed yet"
    good = _renamed(fig4_copy.read_text(encoding="utf-8"), "fig4-v2")
    _replace_atomically(fig4_copy, "format: baton-db/1\nname: [broken\n")
    assert not watcher.poll()
    assert slot.current is first, "a broken file keeps the old planner"
    _replace_atomically(fig4_copy, good)
    assert watcher.poll()
    assert slot.current.info.database == "fig4-v2"
    assert slot.current.database_version != first.database_version
    assert not watcher.poll(), "same content: no second reload"
    # an in-place rewrite of the same size is noticed too (small files are hashed every poll)
    fig4_copy.write_text(good.replace("fig4-v2", "fig4-v3"), encoding="utf-8")
    assert watcher.poll() and slot.current.info.database == "fig4-v3"


def test_reload_under_load_loses_no_request(fig4_copy: Path, make_client):
    original = fig4_copy.read_text(encoding="utf-8")
    with node_on_port(fig4_copy, reload=True, reload_interval_s=0.05) as (node, connect):
        client = make_client(connect)
        client.wait_for_planner(5)
        version_0 = client.info().database_version
        stop = threading.Event()
        failures: list[str] = []
        done = [0]
        request = PlanRequest(
            object="cylinder", start=Endpoint(state=START), target=Endpoint(state=TARGET)
        )

        def load() -> None:
            k = 0
            while not stop.is_set():
                reply = client.plan(request.model_copy(update={"request_id": f"r{k}"}), timeout=5)
                if not reply.ok or reply.request_id != f"r{k}" or reply.plan.cost != 8.0:
                    failures.append(f"r{k}: {reply.error}")
                done[0] += 1
                k += 1

        threads = [threading.Thread(target=load) for _ in range(3)]
        for t in threads:
            t.start()
        try:
            versions = {version_0}
            for i in range(4):
                _replace_atomically(fig4_copy, _renamed(original, f"fig4-r{i}"))
                assert _wait(lambda i=i: node.loaded.info.database == f"fig4-r{i}")
                versions.add(client.info().database_version)
                time.sleep(0.1)
            _replace_atomically(fig4_copy, "format: baton-db/1\nname: [broken\n")
            time.sleep(0.5)
            assert node.loaded.info.database == "fig4-r3", "broken file ignored"
            _replace_atomically(fig4_copy, original)
            assert _wait(lambda: node.loaded.info.database == "paper-fig4")
        finally:
            stop.set()
            for t in threads:
                t.join(10)
    assert not failures, failures[:5]
    assert done[0] > 50
    assert len(versions) == 5


def test_reload_of_a_sqlite_database(tmp_path: Path, fig4_path: Path, make_client):
    db_path = tmp_path / "fig4.db"
    db = read_yaml(fig4_path)
    write_sqlite(db, db_path)
    with node_on_port(db_path, reload=True, reload_interval_s=0.05) as (node, connect):
        client = make_client(connect)
        client.wait_for_planner(5)
        before = client.info()
        write_sqlite(db.model_copy(update={"name": "fig4-sqlite-2"}), db_path)
        assert _wait(lambda: client.info().database == "fig4-sqlite-2")
        assert client.info().database_version != before.database_version
