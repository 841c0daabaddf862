"""A router restart in the operator's log: ``baton serve`` as a Zenoh client of the real
``zenohd`` logs losing its only router (a WARNING, seen at the default level) and, once the
router is back on the same endpoint, the reconnection and how long it took; then it plans
again. Transports to peers and clients (every ``baton plan`` that connects) are not logged."""

from __future__ import annotations

import subprocess

import pytest

from tests.conftest import DATABASES
from tests.zenoh_util import (
    ROOT,
    SERVE_READY,
    baton_argv,
    endpoint,
    free_port,
    running,
    zenohd,
)

pytestmark = [pytest.mark.zenohd]

PLAN = ["plan", "--object", "cylinder", "--start", "e1:g3:w3", "--target", "e1:g1:w1"]


def _plan(port: int) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        baton_argv(*PLAN, "--mode", "client", "--connect", endpoint(port), "--timeout", "10"),
        cwd=ROOT, capture_output=True, text=True, timeout=60, check=False,
    )  # fmt: skip


def test_losing_and_regaining_the_only_router() -> None:
    port = free_port()
    serve = baton_argv(
        "serve", "--db", str(DATABASES / "paper_fig4.yaml"), "--no-reload",
        "--mode", "client", "--connect", endpoint(port),
    )  # fmt: skip
    router = zenohd(port)
    router.__enter__()
    try:
        with running(serve, ready=SERVE_READY, timeout=60) as proc:
            assert _plan(port).returncode == 0  # a client's transport: not logged
            assert "WARNING" not in proc.output, proc.output
            router.__exit__(None, None, None)
            proc.wait_for(r"WARNING .*planner: lost Zenoh router \S+, its only one", 20)
            router = zenohd(port)
            router.__enter__()
            proc.wait_for(
                r"WARNING .*planner: connected to Zenoh router \S+ again, [\d.]+ s after", 30
            )
            done = _plan(port)
            assert done.returncode == 0, done.stderr
    finally:
        router.__exit__(None, None, None)
