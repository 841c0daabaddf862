"""``baton viewer --save`` as a real process, fed over Zenoh on loopback."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import zenoh

from baton.scenes.loader import load_scene
from baton.schemas.execution import ExecutionEvent
from baton.schemas.viewer import ViewerStatus
from tests.viewer.conftest import STRICT_ENV
from tests.viewer.geometry import (
    assert_bodies_where_the_model_puts_them,
    assert_paths_end_at_end_effector_poses,
)
from tests.viewer.loopback import (
    config,
    endpoint,
    free_port,
    planner_node,
    wait_for_token,
    wait_until,
)
from tests.viewer.plans import publication, with_cartesian
from tests.viewer.rrd import read_recording
from tests.viewer.test_node import _states
from tests.vito_poses import experiment_request
from tests.zenoh_util import ROOT  # the repository: its baton package, not an installed one

PREFIX = "viewercli"


def viewer_status(session: zenoh.Session, prefix: str = PREFIX) -> ViewerStatus | None:
    for reply in session.get(f"{prefix}/viewer/*/status", timeout=2.0):
        if reply.ok is not None:
            status = ViewerStatus.model_validate_json(reply.ok.payload.to_bytes())
            # the reply is on the viewer's own key (it was on the query's wildcard)
            assert str(reply.ok.key_expr) == f"{prefix}/viewer/{status.viewer_id}/status"
            return status
    return None


def test_viewer_process_records_what_it_is_sent(
    tmp_path, two_arms_path, vito_planner, vito_path
) -> None:
    port = free_port()
    rrd = tmp_path / "viewer.rrd"
    cmd = [
        sys.executable, "-m", "baton.cli", "viewer",
        "--save", str(rrd),
        "--scene", str(two_arms_path),
        "--prefix", PREFIX,
        "--connect", endpoint(port),
    ]  # fmt: skip
    with (
        zenoh.open(config(listen=[endpoint(port)])) as session,
        planner_node(session, vito_path, PREFIX) as planner,
    ):
        proc = subprocess.Popen(
            cmd,
            cwd=ROOT,
            env={**os.environ, **STRICT_ENV},
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        try:
            wait_for_token(session, f"{PREFIX}/alive/viewer/*", timeout_s=30.0)
            plan = with_cartesian(vito_planner.plan(experiment_request(1)).plan)
            block = zenoh.CongestionControl.BLOCK
            session.put(
                f"{PREFIX}/plans/cartesian",
                publication(plan, version=planner.loaded.database_version).model_dump_json(),
                congestion_control=block,
            )
            for state in _states(40, time.time()):
                session.put(
                    f"{PREFIX}/execution/state", state.model_dump_json(), congestion_control=block
                )
            session.put(f"{PREFIX}/execution/events", b"\xff garbage", congestion_control=block)
            session.put(
                f"{PREFIX}/execution/events",
                ExecutionEvent(kind="plan_done").model_dump_json(),
                congestion_control=block,
            )

            def done() -> bool:
                status = viewer_status(session)
                return (
                    status is not None
                    and status.plans == 1
                    and status.events == 1
                    and status.malformed == 1
                    and status.state_frames + status.states_dropped == 40
                    and status.pending == 0
                    and status.errors == 0
                )

            wait_until(done, timeout_s=30.0, what="viewer logged everything")
        finally:
            proc.send_signal(signal.SIGTERM)
            out, err = proc.communicate(timeout=30)
    assert proc.returncode == 0, err
    assert "recording to" in out and "stopped after" in out
    r = read_recording(rrd)
    graph = vito_planner.graph_of("cylinder")
    assert len(r.last("/graph/cylinder/moves", "GraphNodes:node_ids")) == graph.num_states
    assert r.last("/graph/cylinder/plan", "GraphNodes:node_ids") == [str(s) for s in plan.states]
    assert len(r.under("/world/plans/cylinder/object_poses")) >= len(plan.states)
    strips = r.last("/world/plans/cylinder/end_effector_paths/left_hand", "LineStrips3D:strips")
    assert sum(len(s) for s in strips) == sum(
        len(s.trajectory.times) for s in plan.cartesian.steps if "left_hand" in s.end_effectors
    )
    assert_paths_end_at_end_effector_poses(r, plan.cartesian, ["left_hand", "right_hand"])
    assert len(r.rows("/joints/right_j1", "Scalars:scalars")) == 40
    assert r.under("/world/workspaces")  # from the planner's graph
    assert r.blueprints == 1


def test_serve_and_viewer_processes_show_the_planners_plans(
    tmp_path, vito_path, vito_planner
) -> None:
    """The real planner (``baton serve``) and viewer (``baton viewer --save``) as processes."""
    from baton.client import PlannerClient
    from baton.zenoh_config import loopback_config
    from tests.zenoh_util import SERVE_READY, baton_argv, running, serve_argv

    port = free_port()
    rrd = tmp_path / "served.rrd"
    prefix = "viewerserve"
    serve = serve_argv(vito_path, port=port, prefix=prefix)
    viewer = baton_argv(
        "viewer",
        "--save",
        str(rrd),
        "--scene",
        "vito",
        "--prefix",
        prefix,
        "--connect",
        endpoint(port),
    )
    replies = []
    with (
        running(serve, ready=SERVE_READY, timeout=60),
        running(viewer, ready="recording to", timeout=60, env=STRICT_ENV) as view,
    ):
        with (
            zenoh.open(loopback_config(connect=[endpoint(port)])) as session,
            PlannerClient(session, prefix=prefix) as client,
        ):
            wait_for_token(session, f"{prefix}/alive/viewer/*", timeout_s=30.0)
            client.wait_for_planner(30.0)
            for k in (0, 1):
                replies.append(
                    client.plan(experiment_request(k, request_id=f"exp{k + 1}"), timeout=30.0)
                )
            assert all(r.ok for r in replies), replies

            def done() -> bool:
                for reply in session.get(f"{prefix}/viewer/*/status", timeout=2.0):
                    if reply.ok is not None:
                        status = ViewerStatus.model_validate_json(reply.ok.payload.to_bytes())
                        assert status.errors == 0
                        return status.plans == 2 and status.pending == 0
                return False

            wait_until(done, timeout_s=30.0, what="viewer logged both plans")
    assert view.popen.returncode == 0, view.output
    r = read_recording(rrd)
    assert (
        len(r.last("/graph/cylinder/moves", "GraphNodes:node_ids"))
        == vito_planner.graph_of("cylinder").num_states
    )
    assert r.last("/graph/cylinder/plan", "GraphNodes:node_ids") == [
        str(s) for s in replies[1].plan.states
    ]
    header = [t[0] for t in r.rows("/log/plans", "TextLog:text") if "plan exp" in t[0]]
    assert [h.split(":")[0] for h in header] == [
        "semantic plan exp1 for 'cylinder'",
        "semantic plan exp2 for 'cylinder'",
    ]
    assert r.under("/world/workspaces") == {
        f"/world/workspaces/{w}" for w in ("left", "middle", "right")
    }
    assert "/world/scene/left_link7" in r.entity_paths()  # the Vito scene
    presence = [t[0] for t in r.rows("/log/presence", "TextLog:text")]
    assert any(p.startswith(f"{prefix}/alive/planner/") and p.endswith("joined") for p in presence)
    assert "vito_cylinder" in r.last("/info/service", "TextDocument:text")[0]


def test_viewer_with_a_database_needs_no_planner(tmp_path, vito_path, vito_planner) -> None:
    """``--db``: workspaces at start, graphs from the database when no planner answers."""
    from tests.zenoh_util import baton_argv, running

    port = free_port()
    rrd = tmp_path / "db.rrd"
    prefix = "viewerdb"
    viewer = baton_argv(
        "viewer", "--save", str(rrd), "--db", str(vito_path), "--prefix", prefix,
        "--connect", endpoint(port),
    )  # fmt: skip
    plan = vito_planner.plan(experiment_request(0)).plan
    with zenoh.open(config(listen=[endpoint(port)])) as session:
        with running(viewer, ready="recording to", timeout=60, env=STRICT_ENV) as view:
            wait_for_token(session, f"{prefix}/alive/viewer/*", timeout_s=30.0)
            session.put(f"{prefix}/plans/semantic", publication(plan).model_dump_json())
            wait_until(
                lambda: (s := viewer_status(session, prefix)) is not None and s.plans == 1,
                timeout_s=30.0,
                what="viewer logged the plan",
            )
    assert view.popen.returncode == 0, view.output
    r = read_recording(rrd)
    assert len(r.under("/world/workspaces")) == 3
    assert len(r.last("/graph/cylinder/moves", "GraphNodes:node_ids")) == 18
    assert r.last("/graph/cylinder/plan", "GraphNodes:node_ids") == [str(s) for s in plan.states]


def test_planner_executor_and_viewer_processes_record_the_execution(tmp_path, vito_path) -> None:
    """``baton serve --scene vito``, ``baton execute`` and ``baton viewer --save`` as
    processes; experiment 1 planned cartesian and executed; the recording holds the plan
    drawn by kinematics and the execution frame by frame."""
    from baton.demo.experiments import paper_experiments
    from baton.demo.runner import ExperimentClient
    from baton.zenoh_config import loopback_config
    from tests.zenoh_util import SERVE_READY, baton_argv, running, serve_argv

    port = free_port()
    rrd = tmp_path / "executed.rrd"
    prefix = "viewerexec"
    serve = serve_argv(vito_path, port=port, prefix=prefix, scene="vito")
    execute = baton_argv("execute", "--prefix", prefix, "--connect", endpoint(port))
    viewer = baton_argv(
        "viewer", "--save", str(rrd), "--scene", "vito", "--prefix", prefix,
        "--connect", endpoint(port),
    )  # fmt: skip
    with (
        running(serve, ready=SERVE_READY, timeout=60),
        running(execute, ready="simulating scene", timeout=60),
        running(viewer, ready="recording to", timeout=60, env=STRICT_ENV) as view,
        zenoh.open(loopback_config(connect=[endpoint(port)])) as session,
    ):
        wait_for_token(session, f"{prefix}/alive/viewer/*", timeout_s=30.0)
        with ExperimentClient(session, prefix=prefix, plan_timeout_s=120.0) as client:
            client.wait_ready(30.0)
            result = client.run(paper_experiments()[0], seed=1)
        assert result.reply is not None and result.reply.ok, result.message
        plan = result.reply.plan

        # The run followed the events to the end; the viewer has them all once it is idle.
        time.sleep(1.0)
        wait_until(
            lambda: (s := viewer_status(session, prefix)) is not None and s.pending == 0,
            timeout_s=30.0,
            what="viewer idle",
        )
        status = viewer_status(session, prefix)
    assert view.popen.returncode == 0, view.output
    assert status is not None and status.errors == 0 and status.malformed == 0
    r = read_recording(rrd)
    # The plan: drawn once, end-effector paths sampled like the trajectories.
    cartesian = plan.cartesian
    for hand in ("left_hand", "right_hand"):
        strips = r.last(f"/world/plans/cylinder/end_effector_paths/{hand}", "LineStrips3D:strips")
        assert [len(s) for s in strips] == [
            len(s.trajectory.times)
            for s in cartesian.steps
            if s.trajectory and hand in s.end_effectors
        ]
    # ... and they end where the planner put the hands (its own kinematics, 1 mm)
    assert_paths_end_at_end_effector_poses(
        r, cartesian, ["left_hand", "right_hand"], continuous=True
    )
    # the scene's bodies start where the model's home keyframe puts them
    scene = load_scene("vito")
    home = scene.model.key(scene.binding.home_keyframe).qpos
    bodies = ["torso", "left_link7", "right_link7", "cylinder"]
    assert_bodies_where_the_model_puts_them(r, scene.model, home, bodies)
    # The execution: every state frame the viewer logged moved the links and the object.
    # (the status is read while the viewer runs: a batch may land after it was counted)
    frames = status.state_frames
    assert frames > 10 and status.states_dropped == 0
    logged = len(r.rows("/joints/left_j1", "Scalars:scalars"))
    assert frames <= logged <= frames + 50
    assert len(r.rows("/world/scene/right_link7", "Transform3D:translation")) == 1 + logged
    assert len(r.rows("/world/scene/cylinder", "Transform3D:translation")) == 1 + logged
    events = [t[0] for t in r.rows("/log/events", "TextLog:text")]
    assert events[0].startswith("plan accepted") and len(events) == status.events
    assert any(e.startswith("step done") for e in events)


def test_a_served_viewer_takes_a_memory_limit_and_refuses_a_bad_one() -> None:
    """``--serve`` keeps the recording for viewers that connect up to ``--memory-limit``
    (Rerun's server limit; a cell's viewer runs for months); a size Rerun would not take is
    a usage error before anything opens."""

    from tests.zenoh_util import baton_argv

    bad = subprocess.run(
        baton_argv("viewer", "--serve", "--memory-limit", "lots"),
        capture_output=True, text=True, timeout=60, check=False,
    )  # fmt: skip
    assert bad.returncode == 2 and "'lots' is not a size" in bad.stderr
    web, grpc = _serve(["--memory-limit", "64MiB"], r"serving: web viewer http://", "127.0.0.1")
    assert not _listening(web) and not _listening(grpc), "Rerun's server outlived the viewer"


def _serve(flags: list[str], ready: str, address: str) -> tuple[int, int]:
    """Run ``baton viewer --serve`` with ``flags`` on free ports until ``ready``: both ports
    listen on ``address`` only; stopped by SIGTERM, it exits 0. The (web, gRPC) ports."""
    import signal

    from tests.zenoh_util import baton_argv, endpoint, free_port, running

    web, grpc = free_port(), free_port()
    argv = baton_argv(
        "viewer", "--serve", *flags, "--web-port", str(web), "--grpc-port", str(grpc),
        "--listen", endpoint(free_port()),
    )  # fmt: skip
    with running(argv, ready=ready, timeout=60) as viewer:
        assert _listening(web) == _listening(grpc) == {address}
        assert viewer.stop(signal.SIGTERM) == 0
    return web, grpc


def _listening(port: int) -> set[str]:
    """The IPv4 addresses something listens on at ``port`` (from /proc/net/tcp)."""
    import ipaddress

    found = set()
    for line in Path("/proc/net/tcp").read_text().splitlines()[1:]:
        local, state = line.split()[1], line.split()[3]
        address, hex_port = local.split(":")
        if state == "0A" and int(hex_port, 16) == port:  # 0A: LISTEN
            found.add(str(ipaddress.IPv4Address(bytes.fromhex(address)[::-1])))
    return found


def test_a_served_viewer_listens_on_every_interface_only_when_told() -> None:
    """Rerun's Python server listened on every interface, unauthenticated, around the
    router's TLS (operator trial): the viewer binds 127.0.0.1 unless given --bind."""
    import socket

    from tests.zenoh_util import baton_argv, endpoint, free_port

    _serve(["--bind", "0.0.0.0"], r"listening on 0.0.0.0", "0.0.0.0")

    with socket.socket() as holder:  # a port something else listens on
        holder.bind(("127.0.0.1", 0))
        holder.listen()
        taken = baton_argv(
            "viewer", "--serve", "--web-port", str(free_port()),
            "--grpc-port", str(holder.getsockname()[1]), "--listen", endpoint(free_port()),
        )  # fmt: skip
        done = subprocess.run(taken, capture_output=True, text=True, timeout=60, check=False)
    assert done.returncode != 0, done.stderr
    assert "Rerun's server did not start on 127.0.0.1" in done.stderr, done.stderr


def _children(pid: int) -> list[int]:
    """Process ids whose parent is ``pid`` (from /proc)."""
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue  # it ended meanwhile
        if int(fields[1]) == pid:
            found.append(int(stat.parent.name))
    return found


def _alive(pid: int) -> bool:
    """``pid`` runs (a zombie waiting for its new parent to reap it has stopped)."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def test_a_killed_served_viewer_takes_its_rerun_server_with_it() -> None:
    """A served viewer SIGKILLed (no handler runs) left Rerun's server running, holding the
    cell's viewer ports (operator trial): the server is told to stop when its parent dies."""
    from tests.zenoh_util import baton_argv, endpoint, free_port, running

    web, grpc = free_port(), free_port()
    argv = baton_argv(
        "viewer", "--serve", "--web-port", str(web), "--grpc-port", str(grpc),
        "--listen", endpoint(free_port()),
    )  # fmt: skip
    with running(argv, ready=r"serving: web viewer", timeout=60) as viewer:
        servers = _children(viewer.popen.pid)
        assert servers, "the served viewer has no Rerun server child"
        assert _listening(grpc) == {"127.0.0.1"}
        viewer.popen.send_signal(signal.SIGKILL)
        viewer.popen.wait(10)
    end = time.monotonic() + 10
    while time.monotonic() < end and any(_alive(p) for p in servers):
        time.sleep(0.1)
    left = [p for p in servers if _alive(p)]
    for p in left:
        os.kill(p, signal.SIGKILL)  # leave nothing behind, then fail
    assert not left, f"Rerun's server {left} outlived its SIGKILLed viewer"
    assert _listening(grpc) == set()
