"""Zenoh's threads in the planner service and the router (``baton.zenoh_config``): the
service's own runtime unless the operator gave one, read off the running process's threads."""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest
import zenoh

from baton.zenoh_config import RUNTIME_ENV, SERVICE_RUNTIME, open_with_runtime
from tests.conftest import DATABASES
from tests.zenoh_util import SERVE_READY, free_port, running, serve_argv

FIG4 = DATABASES / "paper_fig4.yaml"


def test_the_runtime_variable_is_set_only_while_the_session_opens(monkeypatch):
    seen: list[str | None] = []

    def fake_open(config):
        seen.append(os.environ.get(RUNTIME_ENV))
        return "session"

    monkeypatch.setattr(zenoh, "open", fake_open)
    monkeypatch.delenv(RUNTIME_ENV, raising=False)
    assert open_with_runtime(zenoh.Config()) == "session"
    assert RUNTIME_ENV not in os.environ  # processes started later keep Zenoh's default
    monkeypatch.setenv(RUNTIME_ENV, " ")  # Zenoh cannot parse a blank value: replaced
    open_with_runtime(zenoh.Config())
    assert os.environ[RUNTIME_ENV] == " "
    monkeypatch.setenv(RUNTIME_ENV, "(app: (worker_threads: 2))")  # the operator's wins
    open_with_runtime(zenoh.Config())
    assert seen == [SERVICE_RUNTIME, SERVICE_RUNTIME, "(app: (worker_threads: 2))"]


def _zenoh_threads(pid: int) -> set[str]:
    """Names of the process's Zenoh runtime threads (``app-0``, ``net-0``, ...)."""
    names = set()
    for task in Path(f"/proc/{pid}/task").iterdir():
        try:
            name = (task / "comm").read_text().strip()
        except OSError:
            continue  # the thread ended meanwhile
        if name.split("-")[0] in ("app", "acc", "net", "rx", "tx"):
            names.add(name)
    return names


def _serve_threads(env: dict[str, str]) -> set[str]:
    port = free_port()
    argv = [*serve_argv(FIG4, port=port), "--no-reload"]
    with running(argv, ready=SERVE_READY, env=env) as proc:
        time.sleep(0.3)  # the session's listener and tasks are up
        return _zenoh_threads(proc.popen.pid)


@pytest.mark.skipif(not Path("/proc/self/task").is_dir(), reason="reads Linux's /proc")
def test_baton_serve_runs_zenoh_on_the_service_runtime_unless_told_otherwise():
    own = _serve_threads({RUNTIME_ENV: ""})
    assert "app-0" in own
    assert not {n for n in own if n.startswith(("net-", "acc-", "rx-"))}, own
    operator = _serve_threads({RUNTIME_ENV: "(app: (worker_threads: 2))"})
    assert {"app-0", "app-1", "net-0", "acc-0"} <= operator, operator
