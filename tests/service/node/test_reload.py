"""Hot reload of the database file: atomic swap under load, broken files ignored."""

from __future__ import annotations

import logging
import os
import threading
import time
from pathlib import Path

import pytest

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


# ---------------------------------------------------------------- settle time and status
PREFIX_LINES = 44
"""The first 44 lines of paper_fig4.yaml are themselves a valid database, with no grasps."""


class _Clock:
    def __init__(self) -> None:
        self.now = 100.0

    def __call__(self) -> float:
        return self.now


def _prefix_of(text: str) -> str:
    return "".join(text.splitlines(keepends=True)[:PREFIX_LINES])


def test_a_prefix_of_fig4_is_itself_a_valid_database(fig4_copy: Path):
    # The premise of the tests below: without a settle time, this prefix would be served.
    prefix = fig4_copy.with_name("prefix.yaml")
    prefix.write_text(_prefix_of(fig4_copy.read_text(encoding="utf-8")), encoding="utf-8")
    assert len(read_yaml(prefix).grasps) == 0


def _watcher(
    path: Path, clock: _Clock, settle_s: float = 1.0
) -> tuple[PlannerSlot, DatabaseWatcher]:
    slot = PlannerSlot(load_planner(path, None, _factory, "p1"))
    watcher = DatabaseWatcher(
        slot,
        path,
        interval=10.0,
        settle_s=settle_s,
        clock=clock,
        load=lambda: load_planner(path, None, _factory, "p1"),
    )
    return slot, watcher


def test_an_in_place_rewrite_loads_only_once_it_has_settled(fig4_copy: Path):
    clock = _Clock()
    slot, watcher = _watcher(fig4_copy, clock)
    first = slot.current
    full = _renamed(fig4_copy.read_text(encoding="utf-8"), "fig4-v2")
    with open(fig4_copy, "w", encoding="utf-8") as f:  # the same inode, a writer that pauses
        f.write(_prefix_of(full))
        f.flush()
        assert not watcher.poll()
        assert watcher.status().pending_since is not None
        clock.now += 0.9
        assert not watcher.poll() and slot.current is first, "served before it settled"
        f.write(full[len(_prefix_of(full)) :])
    clock.now += 0.5  # 1.4 s after the prefix, but the file changed 0.5 s ago
    assert not watcher.poll() and slot.current is first
    clock.now += 0.9
    assert not watcher.poll() and slot.current is first, "0.9 s stable is not 1 s"
    clock.now += 0.2
    assert watcher.poll()
    assert slot.current.info.database == "fig4-v2"
    assert len(slot.current.planner.database.grasps) == len(first.planner.database.grasps)
    status = watcher.status()
    assert (status.reloads, status.failures, status.last_result) == (1, 0, "loaded")
    assert status.pending_since is None and status.last_attempt_at is not None


def test_a_rename_into_place_loads_at_once(fig4_copy: Path):
    slot, watcher = _watcher(fig4_copy, _Clock(), settle_s=60.0)
    _replace_atomically(fig4_copy, _renamed(fig4_copy.read_text(encoding="utf-8"), "fig4-mv"))
    assert watcher.poll() and slot.current.info.database == "fig4-mv"


def test_a_failed_reload_is_reported_without_host_paths(fig4_copy: Path):
    slot, watcher = _watcher(fig4_copy, _Clock(), settle_s=0.0)
    first = slot.current
    fig4_copy.write_text("format: baton-db/1\nname: [broken\n", encoding="utf-8")
    assert not watcher.poll() and slot.current is first
    status = watcher.status()
    assert (status.last_result, status.failures, status.reloads) == ("failed", 1, 0)
    assert status.last_error and "fig4.yaml" in status.last_error
    assert str(fig4_copy.parent) not in status.last_error
    assert not watcher.poll() and watcher.status().failures == 1, "not retried until it changes"


def test_the_node_never_serves_a_half_written_file(fig4_copy: Path, make_client):
    from baton.cli.commands.info import render_info

    full = _renamed(fig4_copy.read_text(encoding="utf-8"), "fig4-slow")
    with node_on_port(fig4_copy, reload=True, reload_interval_s=0.05, reload_settle_s=0.6) as (
        node,
        connect,
    ):
        client = make_client(connect)
        client.wait_for_planner(5)
        before = client.info()
        assert before.reload is not None and before.reload.enabled
        assert before.reload.settle_s == 0.6 and before.reload.reloads == 0
        seen: list[tuple[str, int]] = []
        stop = threading.Event()

        def watch() -> None:
            while not stop.is_set():
                info = client.info(timeout=5)
                seen.append((info.database, info.counts.get("grasps", -1)))
                time.sleep(0.02)

        watcher = threading.Thread(target=watch)
        watcher.start()
        try:
            with open(fig4_copy, "w", encoding="utf-8") as f:
                f.write(_prefix_of(full))
                f.flush()
                time.sleep(0.4)  # paused mid-write, longer than several polls
                pending = client.info().reload
                f.write(full[len(_prefix_of(full)) :])
            assert _wait(lambda: client.info().database == "fig4-slow")
        finally:
            stop.set()
            watcher.join(10)
        after = client.info()
    assert pending is not None and pending.pending_since is not None
    grasps = before.counts["grasps"]
    assert grasps > 0 and set(seen) <= {("paper-fig4", grasps), ("fig4-slow", grasps)}, seen
    assert after.reload is not None and after.reload.reloads == 1
    assert after.reload.last_result == "loaded"
    shown = render_info(after)
    assert "reload on (settle 0.6 s)" in shown and "1 reload(s)" in shown


def test_a_rewrite_with_the_same_content_reloads_nothing(
    fig4_copy: Path, caplog: pytest.LogCaptureFixture
):
    """Another formatting of the same database (a comment added) has the version served:
    nothing is swapped (the graphs stay built) and no reload is counted."""
    slot, watcher = _watcher(fig4_copy, _Clock(), settle_s=0.0)
    first = slot.current
    _replace_atomically(fig4_copy, "# reformatted\n" + fig4_copy.read_text(encoding="utf-8"))
    with caplog.at_level(logging.INFO, logger="baton.service.node.reload"):
        assert not watcher.poll()
    assert slot.current is first and watcher.status().reloads == 0
    assert "with the content served already" in caplog.text


def test_a_deleted_database_file_shows_in_the_status_until_it_is_back(fig4_copy: Path):
    """The planner keeps serving what it loaded; ``baton info`` says the file is gone (the
    operations trial found it only in the log)."""
    from baton.cli.commands.info import render_reload

    slot, watcher = _watcher(fig4_copy, _Clock(), settle_s=0.0)
    first = slot.current
    text = fig4_copy.read_text(encoding="utf-8")
    fig4_copy.unlink()
    assert not watcher.poll() and slot.current is first
    status = watcher.status()
    assert status.missing_since is not None
    assert "the database file is missing since" in render_reload(status)
    fig4_copy.write_text(text, encoding="utf-8")
    watcher.poll()
    assert watcher.status().missing_since is None and slot.current is first
