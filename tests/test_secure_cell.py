"""A secure cell, as deployed: the real zenohd with deploy/zenohd.json5 (mutual TLS, access
control by certificate common name), and `baton serve`, `baton execute` and `baton viewer`
as processes with their role certificates, made by scripts/make-certs.sh into the test's
folder. The planner takes its TLS settings from flags, the executor from BATON_*
variables, the viewer from a settings file.

Then, from outside: a peer without a certificate (or with one from another CA) cannot
connect; a peer with a client certificate can plan, but what it declares or publishes on the
planner's and executor's keys reaches no one, and its wildcard queries stop nothing; plans
still round-trip and execute.
"""

from __future__ import annotations

import json
import queue
import subprocess
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
import yaml
import zenoh

from baton.client import PlannerClient
from baton.demo.experiments import paper_experiments
from baton.demo.runner import ExperimentClient
from baton.schemas.errors import Unavailable
from baton.schemas.execution import ExecutionEvent, ExecutionState, ResetRequest
from baton.schemas.keys import Keys
from baton.schemas.wire import Endpoint, PlanRequest
from baton.settings import ZenohSettings
from baton.zenoh_config import build_config
from tests.conftest import DATABASES
from tests.secure_util import make_certs, role_flags, role_settings, router_config
from tests.zenoh_util import (
    ROOT,
    SERVE_READY,
    baton_argv,
    free_port,
    require_zenohd,
    running,
    zenohd,
)

pytestmark = [pytest.mark.zenohd, pytest.mark.slow]

EXECUTOR_ID = "cell1"
KEYS = Keys("baton")


def semantic_request(request_id: str) -> PlanRequest:
    exp = paper_experiments()[0]
    return PlanRequest(
        request_id=request_id,
        object=exp.object,
        start=Endpoint(pose=exp.start_pose),
        target=Endpoint(pose=exp.target_pose),
    )


def pose_flags() -> list[str]:
    exp = paper_experiments()[0]
    return [
        "--start-pose",
        ",".join(map(str, [*exp.start_pose.position, *exp.start_pose.quaternion_wxyz])),
        "--target-pose",
        ",".join(map(str, [*exp.target_pose.position, *exp.target_pose.quaternion_wxyz])),
    ]


class Cell:
    def __init__(self, certs: Path, port: int) -> None:
        self.certs = certs
        self.endpoint = f"tls/127.0.0.1:{port}"

    def settings(self, role: str | None, *, certs: Path | None = None) -> ZenohSettings:
        return role_settings(certs or self.certs, self.endpoint, role)

    def open(self, role: str | None, *, certs: Path | None = None) -> zenoh.Session:
        return zenoh.open(build_config(self.settings(role, certs=certs)))


@pytest.fixture(scope="module")
def cell(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Cell]:
    require_zenohd()
    tmp = tmp_path_factory.mktemp("secure-cell")
    certs = make_certs(tmp / "certs")
    port = free_port()
    c = Cell(certs, port)
    tls_flags = role_flags(certs, "planner")
    serve = baton_argv(
        "serve", "--db", str(DATABASES / "vito_cylinder.yaml"), "--scene", "vito",
        "--no-reload", "--executor", EXECUTOR_ID,
        "--mode", "client", "--connect", c.endpoint, *tls_flags,
    )  # fmt: skip
    execute = baton_argv("execute", "--scene", "vito", "--executor-id", EXECUTOR_ID)
    execute_env = {
        "BATON_MODE": "client",
        "BATON_CONNECT": c.endpoint,
        "BATON_TLS_ROOT_CA": str(certs / "ca.pem"),
        "BATON_TLS_CERTIFICATE": str(certs / "executor.pem"),
        "BATON_TLS_PRIVATE_KEY": str(certs / "executor.key"),
    }
    viewer_settings = tmp / "viewer.yaml"
    viewer_settings.write_text(
        yaml.safe_dump(
            {
                "mode": "client",
                "connect": [c.endpoint],
                "tls_root_ca": str(certs / "ca.pem"),
                "tls_certificate": str(certs / "viewer.pem"),
                "tls_private_key": str(certs / "viewer.key"),
            }
        ),
        encoding="utf-8",
    )
    viewer = baton_argv(
        "viewer", "--save", str(tmp / "cell.rrd"), "--settings", str(viewer_settings)
    )
    with (
        zenohd(port, config=router_config(certs, port, tmp / "zenohd.json5")),
        running(serve, ready=SERVE_READY, timeout=120),
        running(execute, ready="simulating scene", timeout=60, env=execute_env),
        running(viewer, ready="recording to", timeout=60),
    ):
        yield c


# ---------------------------------------------------------------- who may connect
def test_a_peer_without_a_client_certificate_cannot_connect(cell: Cell) -> None:
    with pytest.raises(zenoh.ZError):
        cell.open(None)  # TLS with the right CA, but no certificate of its own


def test_a_peer_with_a_certificate_of_another_ca_cannot_connect(cell: Cell, tmp_path) -> None:
    rogue = make_certs(tmp_path / "rogue", "client")
    with pytest.raises(zenoh.ZError):
        cell.open("client", certs=rogue)


def test_plain_tcp_reaches_nothing(cell: Cell) -> None:
    port = cell.endpoint.rsplit(":", 1)[1]
    settings = ZenohSettings(mode="client", connect=[f"tcp/127.0.0.1:{port}"])
    with pytest.raises(zenoh.ZError):
        zenoh.open(build_config(settings))


def test_the_baton_cli_plans_only_with_a_certificate(cell: Cell) -> None:
    certs = cell.certs
    base = ["plan", "--object", "cylinder", *pose_flags(), "--timeout", "20",
            "--json", "--mode", "client", "--connect", cell.endpoint,
            "--tls-root-ca", str(certs / "ca.pem")]  # fmt: skip
    ok = subprocess.run(
        baton_argv(*base, "--tls-certificate", str(certs / "client.pem"),
                   "--tls-private-key", str(certs / "client.key")),
        cwd=ROOT, capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert ok.returncode == 0, ok.stderr
    assert json.loads(ok.stdout)["ok"] is True
    refused = subprocess.run(
        baton_argv(*base), cwd=ROOT, capture_output=True, text=True, timeout=60
    )
    assert refused.returncode != 0
    assert "Traceback" not in refused.stderr


# ---------------------------------------------------------------- what a client may do
def test_a_client_cannot_pose_as_a_planner_and_plans_go_to_the_real_one(cell: Cell) -> None:
    forged: list[str] = []

    def forge(query: zenoh.Query) -> None:
        forged.append(str(query.key_expr))
        query.reply(query.key_expr, b'{"ok": true, "planner_id": "forged"}')

    with cell.open("client") as intruder, cell.open("client") as user:
        entities = [
            intruder.declare_queryable(KEYS.shared("plan"), forge, complete=True),
            intruder.declare_queryable(KEYS.replica("forged", "plan"), forge, complete=True),
            intruder.liveliness().declare_token(KEYS.alive_planner("forged")),
        ]
        with PlannerClient(user, prefix="baton") as client:
            planners = client.wait_for_planner(30.0)
            time.sleep(0.5)  # the forged token would have arrived by now
            assert "forged" not in client.planners()
            tokens = [
                str(r.ok.key_expr) for r in user.liveliness().get(KEYS.alive_planners) if r.ok
            ]
            assert tokens and not any(t.endswith("/forged") for t in tokens)
            for k in range(20):
                reply = client.plan(semantic_request(f"r{k}"), timeout=10.0)
                assert reply.ok, reply.error
                assert reply.planner_id in planners and reply.planner_id != "forged"
        for entity in entities:
            entity.undeclare()
    assert forged == [], "the intruder's queryables received queries"


def test_a_client_can_neither_publish_state_nor_serve_execution(cell: Cell) -> None:
    marker = 4242.0
    received: queue.SimpleQueue[ExecutionState] = queue.SimpleQueue()
    runs: list[str] = []

    def forge_run(query: zenoh.Query) -> None:
        runs.append(str(query.key_expr))
        query.drop()

    with cell.open("client") as intruder, cell.open("operator") as watcher:
        sub = watcher.declare_subscriber(
            KEYS.execution_state,
            lambda s: received.put(ExecutionState.model_validate_json(s.payload.to_bytes())),
        )
        run = intruder.declare_queryable(KEYS.execution_run, forge_run, complete=True)
        token = intruder.liveliness().declare_token(KEYS.alive_executor(EXECUTOR_ID + "x"))
        time.sleep(0.5)
        spoof = ExecutionState(
            sim_time=marker,
            wall_time=time.time(),
            joint_names=["left_j1"],
            joint_positions=[100.0],
            hands={},
            objects={},
            executor_id=EXECUTOR_ID,
        )
        for _ in range(20):
            intruder.put(KEYS.execution_state, spoof.model_dump_json())
        seen: list[ExecutionState] = []
        end = time.monotonic() + 2.0
        while time.monotonic() < end:
            try:
                seen.append(received.get(timeout=0.2))
            except queue.Empty:
                continue
        assert seen, "the real executor's state should arrive"
        assert all(s.sim_time != marker for s in seen), "a client's state publication got through"
        assert {s.executor_id for s in seen} == {EXECUTOR_ID}
        # The executor's own commands (an operator's) still go to the real executor only.
        with ExperimentClient(watcher) as experiments:
            experiments.wait_ready(30.0)
            exp = paper_experiments()[0]
            result = experiments.run(exp)
        assert result.outcome == "plan_done", (result.outcome, result.message)
        for entity in (sub, run, token):
            entity.undeclare()
    assert runs == [], "the intruder's execution/run queryable received a plan"


def test_a_client_certificate_cannot_command_the_executor(cell: Cell) -> None:
    """Run, stop and reset (and inject) are the planner's and an operator's: a client's query on
    exactly those keys is dropped by the router (no executor answers, nothing moves), while
    the operator's reset is answered. A client moves the robot only through the planner
    (``execute: true``), which checks the plan against the scene first."""
    exp = paper_experiments()[0]
    far = exp.start_pose.model_copy(update={"position": (1e9, 1e9, 1e9)})
    commands = {
        KEYS.execution_reset: ResetRequest(objects={exp.object: far}).model_dump_json(),
        KEYS.execution_stop: "{}",
        KEYS.execution_run: "{}",
    }  # (inject: this cell's executor has no --test-hooks, so nothing would answer anyway)
    with cell.open("client") as client, cell.open("operator") as operator:
        for key, body in commands.items():
            answered = [r for r in client.get(key, payload=body, timeout=2.0) if r.ok is not None]
            assert answered == [], f"a client's query on {key} reached the executor"
        state = [r for r in operator.get(KEYS.execution_state, timeout=5.0) if r.ok is not None]
        assert state, "the executor should answer its state"
        seen = ExecutionState.model_validate_json(state[0].ok.payload.to_bytes())
        assert seen.objects[exp.object].position[0] < 10.0, "the client's reset moved the object"
        with ExperimentClient(operator) as experiments:
            experiments.wait_ready(30.0)
            assert experiments.reset({exp.object: exp.start_pose}).ok


def test_a_wildcard_query_stops_and_resets_nothing(cell: Cell) -> None:
    events: queue.SimpleQueue[ExecutionEvent] = queue.SimpleQueue()
    with cell.open("operator") as session:
        sub = session.declare_subscriber(
            KEYS.execution_events,
            lambda s: events.put(ExecutionEvent.model_validate_json(s.payload.to_bytes())),
        )
        with ExperimentClient(session) as experiments:
            experiments.wait_ready(30.0)
            exp = paper_experiments()[0]
            assert experiments.reset({exp.object: exp.start_pose}).ok
            request = PlanRequest(
                request_id="wildcard",
                object=exp.object,
                start=Endpoint(pose=exp.start_pose),
                target=Endpoint(pose=exp.target_pose),
                level="cartesian",
                execute=True,
            )
            reply = experiments.client.plan(request, timeout=120.0)
            assert reply.ok, reply.error
            kinds: list[str] = []
            wildcard_replies = -1
            end = time.monotonic() + 120.0
            while time.monotonic() < end:
                try:
                    e = events.get(timeout=1.0)
                except queue.Empty:
                    continue
                if e.plan_id != "wildcard" and e.kind not in ("stopped", "error"):
                    continue
                kinds.append(e.kind)
                if e.kind == "step_started" and wildcard_replies < 0:
                    # A monitoring query, while the plan runs: it must stop nothing.
                    wildcard_replies = sum(
                        1
                        for pattern in (f"{KEYS.prefix}/**", "**")
                        for r in session.get(pattern, timeout=2.0)
                        if r.ok is not None and "/execution/" in str(r.ok.key_expr)
                    )
                if e.kind in ("plan_done", "plan_failed", "stopped"):
                    break
            assert wildcard_replies == 0, "a command queryable answered a wildcard query"
            assert kinds[-1] == "plan_done", kinds
            assert "stopped" not in kinds
        sub.undeclare()


def test_the_viewer_connected_with_its_certificate(cell: Cell) -> None:
    with cell.open("client") as session:
        end = time.monotonic() + 20.0
        while time.monotonic() < end:
            tokens = [str(r.ok.key_expr) for r in session.liveliness().get(KEYS.alive) if r.ok]
            if any("/alive/viewer/" in t for t in tokens):
                break
            time.sleep(0.2)
        assert any("/alive/viewer/" in t for t in tokens), tokens
        assert any(t == KEYS.alive_executor(EXECUTOR_ID) for t in tokens), tokens


def test_unavailable_without_the_router_is_a_clear_error(cell: Cell) -> None:
    settings = cell.settings("client").model_copy(
        update={"connect": [f"tls/127.0.0.1:{free_port()}"]}
    )
    with pytest.raises(Unavailable):
        PlannerClient.open(build_config(settings), prefix="baton")
