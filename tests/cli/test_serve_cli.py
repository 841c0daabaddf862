"""`baton serve`, `baton plan` (remote) and `baton info` as a user runs them, in subprocesses."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from collections.abc import Iterator

import pytest
import zenoh

from baton.schemas.wire import PlanReply, ServiceInfo
from baton.zenoh_config import loopback_config
from tests.conftest import DATABASES
from tests.zenoh_util import (
    ROOT,
    SERVE_READY,
    Proc,
    baton_argv,
    endpoint,
    free_port,
    running,
    serve_argv,
)

FIG4 = DATABASES / "paper_fig4.yaml"
PLAN = ["plan", "--object", "cylinder", "--start", "e1:g3:w3", "--target", "e1:g1:w1"]


def baton(*args: str, timeout: float = 30) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        baton_argv(*args), cwd=ROOT, capture_output=True, text=True, timeout=timeout
    )


@pytest.fixture(scope="module")
def served() -> Iterator[tuple[Proc, str]]:
    port = free_port()
    with running(serve_argv(FIG4, port=port), ready=SERVE_READY) as proc:
        yield proc, endpoint(port)


def _without_timing(text: str) -> str:
    """The rendered plan minus the timing part of its first line."""
    first, _, rest = text.partition("\n")
    return first.split(" (", 1)[0] + "\n" + rest


def test_remote_plan_prints_what_in_process_planning_prints(served):
    _, connect = served
    local = baton(*PLAN, "--db", str(FIG4))
    remote = baton(*PLAN, "--connect", connect)
    assert local.returncode == remote.returncode == 0, remote.stderr
    assert _without_timing(remote.stdout) == _without_timing(local.stdout)
    assert "handoff" in remote.stdout

    local = baton(*PLAN, "--db", str(FIG4), "--json", "--request-id", "j1")
    remote = baton(*PLAN, "--connect", connect, "--json", "--request-id", "j1")
    assert local.returncode == remote.returncode == 0
    lr, rr = (PlanReply.model_validate_json(p.stdout) for p in (local, remote))
    assert rr.request_id == "j1" and rr.planner_id is not None
    assert rr.plan == lr.plan
    assert remote.stdout.count("\n") == 1, "one JSON document"


def test_remote_errors_keep_the_exit_codes(served):
    _, connect = served
    unknown = baton("plan", "--object", "cilinder", "--start", "e1:g3:w3", "--target", "e1:g1:w1",
                    "--connect", connect, "--json")  # fmt: skip
    assert unknown.returncode == 2
    assert json.loads(unknown.stdout)["error"]["code"] == "unknown_object"
    bad_state = baton(*PLAN[:-1], "e9:g1:w1", "--connect", connect)
    assert bad_state.returncode == 2 and "unknown_state" in bad_state.stderr


def test_no_planner_is_a_clear_error_within_the_timeout():
    port = free_port()
    with zenoh.open(loopback_config(listen=[endpoint(port)])):  # a Zenoh peer, no planner
        started = time.monotonic()
        result = baton(*PLAN, "--connect", endpoint(port), "--timeout", "1")
        elapsed = time.monotonic() - started
    assert result.returncode == 1
    assert "unavailable" in result.stderr and "no planner answered" in result.stderr
    assert elapsed < 10, "bounded by the timeout plus start-up"


def test_info_prints_what_the_planner_serves(served):
    proc, connect = served
    planner_id = proc.wait_for(SERVE_READY).group(1)
    text = baton("info", "--connect", connect)
    assert text.returncode == 0, text.stderr
    assert f"planner {planner_id}: database paper-fig4" in text.stdout
    assert "object cylinder: 9 grasps, 21 states, 64 arcs" in text.stdout
    as_json = baton("info", "--connect", connect, "--json")
    assert ServiceInfo.model_validate_json(as_json.stdout).planner_id == planner_id
    every = baton("info", "--connect", connect, "--json", "--all")
    assert [i["planner_id"] for i in json.loads(every.stdout)] == [planner_id]


def test_info_without_planner_exits_1():
    port = free_port()
    with zenoh.open(loopback_config(listen=[endpoint(port)])):
        result = baton("info", "--connect", endpoint(port), "--timeout", "0.5")
    assert result.returncode == 1 and "no planner answered" in result.stderr


def test_sigterm_stops_cleanly_and_withdraws_the_token():
    port = free_port()
    with running(serve_argv(FIG4, port=port), ready=SERVE_READY) as proc:
        planner_id = proc.wait_for(SERVE_READY).group(1)
        with zenoh.open(loopback_config(connect=[endpoint(port)], mode="client")) as session:
            events: list[tuple[str, str]] = []
            sub = session.liveliness().declare_subscriber(
                "baton/alive/planner/*",
                lambda s: events.append(
                    (str(s.key_expr), "PUT" if s.kind == zenoh.SampleKind.PUT else "DELETE")
                ),
                history=True,
            )
            time.sleep(0.3)
            started = time.monotonic()
            code = proc.stop(signal.SIGTERM, timeout=10)
            elapsed = time.monotonic() - started
            time.sleep(0.2)
            sub.undeclare()
    assert code == 0 and elapsed < 5
    assert "planner stopped" in proc.output
    key = f"baton/alive/planner/{planner_id}"
    assert events[0] == (key, "PUT")
    assert (key, "DELETE") in events


def test_sigint_stops_too():
    port = free_port()
    with running(serve_argv(FIG4, port=port), ready=SERVE_READY) as proc:
        assert proc.stop(signal.SIGINT, timeout=10) == 0


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["serve"], "db="),
        (["serve", "--db", str(FIG4), "--workers", "0"], "workers=0 from flag --workers"),
        (["serve", "--db", str(FIG4), "--connect", "nowhere"], "PROTOCOL/ADDRESS"),
        # a port that is no port: it was taken, and the session failed as a refused
        # certificate might (operations trial)
        (
            ["serve", "--db", str(FIG4), "--connect", "tls/127.0.0.1:notaport"],
            "a tls address is HOST:PORT with a port from 0 to 65535",
        ),
        (["serve", "--db", str(FIG4), "--listen", "tcp/127.0.0.1:70000"], "'70000' as the port"),
        (["serve", "--db", "README.md"], ""),
    ],
)
def test_serve_refuses_bad_settings(args, message):
    result = baton(*args)
    assert result.returncode == 2, result.stderr
    assert result.stderr.startswith("baton serve: ") and message in result.stderr
    assert "Traceback" not in result.stderr


def test_serve_settings_from_environment(tmp_path):
    port = free_port()
    settings = tmp_path / "serve.yaml"
    settings.write_text(f"db: {FIG4}\nprefix: cellx\nlisten: [{endpoint(port)}]\n")
    env = {"BATON_SETTINGS": str(settings), "BATON_PLANNER_ID": "from-env"}
    with running([sys.executable, "-m", "baton.cli", "serve"], ready=SERVE_READY, env=env) as proc:
        assert "planner from-env serving" in proc.output and "cellx/plan" in proc.output
        result = baton("info", "--connect", endpoint(port), "--prefix", "cellx", "--json")
        assert json.loads(result.stdout)["planner_id"] == "from-env"


def test_an_unreachable_router_is_a_clear_error():
    dead = endpoint(free_port())  # nothing listens there
    plan = baton(*PLAN, "--mode", "client", "--connect", dead, "--timeout", "1")
    assert plan.returncode == 1 and "cannot open a Zenoh session" in plan.stderr
    serve = baton("serve", "--db", str(FIG4), "--mode", "client", "--connect", dead)
    assert serve.returncode == 1 and "cannot open a Zenoh session" in serve.stderr
    assert "Traceback" not in plan.stderr + serve.stderr


def test_every_process_that_cannot_reach_its_router_says_so_in_one_line(tmp_path):
    """The executor and the viewer too (they printed Zenoh's traceback); over TLS the line
    adds what else looks the same from here (a refused certificate), the router's log says."""
    dead = f"tls/127.0.0.1:{free_port()}"
    for args in (
        ("execute", "--scene", "vito"),
        ("viewer", "--save", str(tmp_path / "v.rrd")),
        ("serve", "--db", str(FIG4)),
        ("info",),
    ):
        done = baton(*args, "--mode", "client", "--connect", dead)
        assert done.returncode == 1, done.stderr
        (line,) = done.stderr.strip().splitlines()
        assert f"cannot open a Zenoh session: Unable to connect to any of [Single({dead})]" in line
        assert "refused certificate" in line and " at /" not in line
    assert not (tmp_path / "v.rrd").exists()  # the viewer wrote no recording


@pytest.mark.zenohd
def test_services_started_before_their_router_wait_for_it_with_router_wait(tmp_path):
    """Started before the router (no compose ``depends_on`` to order them), a planner and an
    executor with ``--router-wait`` say they wait, then serve once it is up; a plan goes
    through it. Without it they exit 1 at once, as before."""
    from tests.zenoh_util import zenohd

    port = free_port()
    router = endpoint(port)
    client = ["--mode", "client", "--connect", router, "--router-wait", "60"]
    serve = [*serve_argv(FIG4), "--no-reload", *client]
    execute = baton_argv("execute", "--scene", "vito", *client)
    with running(serve) as planner, running(execute) as executor:
        for proc in (planner, executor):
            proc.wait_for(r"waiting up to \d+ s more for the router", timeout=30)
        time.sleep(1.5)
        assert planner.popen.poll() is None and executor.popen.poll() is None
        with zenohd(port):
            planner.wait_for(SERVE_READY, timeout=30)
            executor.wait_for(r"executor (\S+) simulating scene", timeout=30)
            assert "planner: reached the router after" in planner.output
            done = baton(*PLAN, "--mode", "client", "--connect", router, "--json")
            assert done.returncode == 0, done.stderr
            assert PlanReply.model_validate_json(done.stdout).ok


def test_a_service_waiting_for_its_router_stops_on_sigterm_and_gives_up_in_time():
    dead = endpoint(free_port())
    argv = [*serve_argv(FIG4), "--mode", "client", "--connect", dead, "--router-wait", "60"]
    with running(argv) as proc:
        proc.wait_for("waiting up to", timeout=30)
        stopped = time.monotonic()
        assert proc.stop(signal.SIGTERM) == 1
        assert time.monotonic() - stopped < 5
        assert "stopped while waiting for the router" in proc.output
    started = time.monotonic()
    done = baton("serve", "--db", str(FIG4), "--mode", "client", "--connect", dead,
                 "--router-wait", "1.5")  # fmt: skip
    assert done.returncode == 1 and "cannot open a Zenoh session" in done.stderr
    assert 1.4 < time.monotonic() - started < 15
