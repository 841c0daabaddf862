"""``baton demo``: the whole system in one process, on an embedded peer-to-peer Zenoh.

Three Zenoh sessions in peer mode on loopback (explicit ``tcp/127.0.0.1`` endpoints on free
ports, multicast scouting off, no router): a planner node (``baton.service.node``) on the
database and the Vito scene, an executor node (``baton.executor``) simulating the robot
in MuJoCo, and a client session that runs the experiments exactly as an outside client
would (``baton/demo/runner.py``: reset the world, a ``PlanRequest`` with ``execute:
true``, the executor's events) and, unless ``--no-record``, an embedded Rerun viewer
recording everything to ``demo.rrd``.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import socket
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import zenoh

from baton.cli.render import render_reply
from baton.demo.experiments import Experiment, default_database, paper_experiments, random_pair
from baton.demo.runner import (
    SUCCESS_ORIENTATION_RAD,
    SUCCESS_POSITION_M,
    ExperimentClient,
    ExperimentResult,
)
from baton.executor.node import ExecutorNode
from baton.executor.scene import load_simulation
from baton.executor.settings import ExecutorSettings
from baton.schemas.common import Pose
from baton.schemas.database import Database
from baton.service.database import load_database
from baton.service.node import NodeSettings, PlannerNode
from baton.zenoh_config import loopback_config

PREFIX = "baton"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _endpoint(port: int) -> str:
    return f"tcp/127.0.0.1:{port}"


@contextlib.contextmanager
def _viewer(session: zenoh.Session, args: argparse.Namespace, db: Database) -> Iterator[str | None]:
    """The embedded Rerun viewer recording to ``--record`` (nothing with ``--no-record``)."""
    if args.no_record:
        yield None
        return
    from baton.viewer.embedded import embedded_viewer
    from baton.viewer.output import Output

    if getattr(args, "serve", False):
        output = Output(kind="serve", web_port=args.web_port, grpc_port=args.grpc_port)
        where = f"web viewer on http://127.0.0.1:{args.web_port} (gRPC port {args.grpc_port})"
    else:
        output = Output(kind="save", path=Path(args.record))
        where = str(args.record)
    with embedded_viewer(session, output, prefix=PREFIX, scene=args.scene, database=db):
        yield where


@contextlib.contextmanager
def demo_cell(
    args: argparse.Namespace, db_path: Path, db: Database
) -> Iterator[tuple[ExperimentClient, str | None]]:
    """Planner, executor and client sessions, peers on loopback; all closed on exit."""
    p_port, e_port = _free_port(), _free_port()
    node_settings = NodeSettings.model_validate(
        {
            "db": db_path,
            "scene": args.scene,
            "prefix": PREFIX,
            "planner_id": "demo-planner",
            "reload": False,
            "default_timeout_s": args.plan_timeout,
            "execute_timeout_s": 30.0,
        }
    )
    executor_settings = ExecutorSettings(
        scene=args.scene,
        executor_id="demo-executor",
        realtime=args.realtime,
        max_replans=args.max_replans,
    )
    with contextlib.ExitStack() as stack:
        ps = stack.enter_context(zenoh.open(loopback_config(listen=[_endpoint(p_port)])))
        planner = PlannerNode(ps, node_settings)
        planner.start()
        stack.callback(planner.stop)
        es = stack.enter_context(
            zenoh.open(loopback_config(listen=[_endpoint(e_port)], connect=[_endpoint(p_port)]))
        )
        executor = ExecutorNode(es, executor_settings, load_simulation(args.scene), prefix=PREFIX)
        executor.start()
        stack.callback(executor.stop)
        cs = stack.enter_context(
            zenoh.open(loopback_config(connect=[_endpoint(p_port), _endpoint(e_port)]))
        )
        recording = stack.enter_context(_viewer(cs, args, db))
        client = stack.enter_context(
            ExperimentClient(cs, prefix=PREFIX, plan_timeout_s=args.plan_timeout)
        )
        client.wait_ready(30.0)
        yield client, recording


def _experiments(args: argparse.Namespace, db: Database) -> list[Experiment]:
    if args.start_pose is not None or args.target_pose is not None:
        if args.start_pose is None or args.target_pose is None:
            raise SystemExit("baton demo: give both --start-pose and --target-pose")
        return [
            Experiment(
                "custom",
                "the chosen start and target",
                "cylinder",
                Pose.model_validate(args.start_pose),
                Pose.model_validate(args.target_pose),
            )
        ]
    return paper_experiments()


def _fmt_pose(p: Pose) -> str:
    x, y, z = p.position
    w, qx, qy, qz = p.quaternion_wxyz
    return f"({x:.3f}, {y:.3f}, {z:.3f}) q=({w:.3f}, {qx:.3f}, {qy:.3f}, {qz:.3f})"


def _print_result(r: ExperimentResult) -> None:
    print(f"== {r.name}: {r.description}")
    print(f"start  {_fmt_pose(r.start_pose)}")
    print(f"target {_fmt_pose(r.target_pose)}")
    if r.reply is not None:
        semantic = r.reply
        if semantic.plan is not None:
            semantic = semantic.model_copy(
                update={"plan": semantic.plan.model_copy(update={"cartesian": None})}
            )
        print(render_reply(semantic))
    doc = r.to_json()
    if doc["steps"]:
        print("steps executed:")
        for s in doc["steps"]:
            ees = "+".join(s["end_effectors"])
            why = f" ({s['reason']})" if s["reason"] else ""
            print(
                f"  attempt {s['attempt']} step {s['index']:>2} {s['kind']:<8} {ees:<22} "
                f"{s['status']}{why} at t={s['sim_time']:.2f} s"
            )
    rtf = r.real_time_factor
    if r.feasible:
        print(
            f"planning {r.planning_s:.2f} s; execution {r.execution_sim_s:.2f} s simulated in "
            f"{r.execution_wall_s:.2f} s wall"
            + (f" ({rtf:.1f}x real time)" if rtf else "")
            + f"; {r.replans} replan(s)"
        )
    else:
        print(f"planning {r.planning_s:.2f} s: no plan, nothing executed")
    if r.final_pose is not None and r.position_error_m is not None:
        assert r.orientation_error_rad is not None
        print(
            f"final object pose {_fmt_pose(r.final_pose)}: error "
            f"{r.position_error_m * 1000:.1f} mm, {math.degrees(r.orientation_error_rad):.2f} deg"
        )
    verdict = "SUCCESS" if r.success else f"FAILED ({r.outcome}: {r.message[:400]})"
    print(verdict)
    print()


def _summary(results: list[ExperimentResult], *, trials: bool) -> dict[str, Any]:
    """Random trials count only the pairs the planner found feasible; chosen experiments
    (the paper's, or ``--start-pose/--target-pose``) count whether planned or not."""
    counted = [r for r in results if r.feasible or not trials]
    feasible = [r for r in results if r.feasible]
    ok = [r for r in counted if r.success]
    errs = [r.position_error_m for r in ok if r.position_error_m is not None]
    angs = [r.orientation_error_rad for r in ok if r.orientation_error_rad is not None]
    sim = sum(r.execution_sim_s for r in feasible)
    wall = sum(r.execution_wall_s for r in feasible)
    return {
        "experiments": len(results),
        "feasible": len(feasible),
        "counted": len(counted),
        "succeeded": len(ok),
        "success_rate": len(ok) / len(counted) if counted else 0.0,
        "position_error_m_median": float(np.median(errs)) if errs else None,
        "position_error_m_max": float(max(errs)) if errs else None,
        "orientation_error_rad_median": float(np.median(angs)) if angs else None,
        "orientation_error_rad_max": float(max(angs)) if angs else None,
        "planning_s_median": float(np.median([r.planning_s for r in feasible]))
        if feasible
        else None,
        "execution_sim_s_total": sim,
        "execution_wall_s_total": wall,
        "real_time_factor": sim / wall if wall > 0 else None,
        "replans": sum(r.replans for r in results),
        "success_tolerance": {
            "position_m": SUCCESS_POSITION_M,
            "orientation_rad": SUCCESS_ORIENTATION_RAD,
        },
    }


def run_demo(args: argparse.Namespace) -> int:
    db_path = Path(args.db) if args.db else default_database()
    db = load_database(db_path).db
    results: list[ExperimentResult] = []
    started = time.perf_counter()
    with demo_cell(args, db_path, db) as (client, recording):
        if args.trials:
            rng = np.random.default_rng(args.seed)
            workspaces = [w for w in db.workspaces if w.polygon]
            attempts = 0
            while sum(r.feasible for r in results) < args.trials and attempts < 5 * args.trials:
                exp = random_pair(rng, workspaces, index=attempts)
                attempts += 1
                result = client.run(exp, seed=attempts)
                results.append(result)
                if not args.json:
                    _print_trial(result)
        else:
            for exp in _experiments(args, db):
                result = client.run(exp)
                results.append(result)
                if not args.json:
                    _print_result(result)
        if getattr(args, "serve", False):
            _serve_until_interrupted(recording)
    summary = _summary(results, trials=bool(args.trials))
    summary["wall_s"] = time.perf_counter() - started
    if args.json:
        doc = {
            "database": db.name,
            "scene": args.scene,
            "recording": recording,
            "experiments": [r.to_json() for r in results],
            "summary": summary,
        }
        sys.stdout.write(json.dumps(doc) + "\n")
    else:
        _print_summary(summary, recording)
    feasible = [r for r in results if r.feasible or not args.trials]
    return 0 if feasible and all(r.success for r in feasible) else 1


def _serve_until_interrupted(where: str | None) -> None:
    """With ``--serve`` the web viewer lives as long as the process: keep it up."""
    print(f"serving the {where}; press Ctrl-C to stop", file=sys.stderr, flush=True)
    try:
        while True:
            time.sleep(1.0)
    except KeyboardInterrupt:
        return


def _print_trial(r: ExperimentResult) -> None:
    if not r.feasible:
        print(f"{r.name}: infeasible ({r.outcome}); {r.description}")
        return
    err = (
        f"{r.position_error_m * 1000:.1f} mm, {math.degrees(r.orientation_error_rad or 0):.2f} deg"
        if r.position_error_m is not None
        else "no pose"
    )
    print(
        f"{r.name}: {'ok  ' if r.success else 'FAIL'} {r.description}; {err}; planning "
        f"{r.planning_s:.2f} s; execution {r.execution_sim_s:.1f} s sim / {r.execution_wall_s:.2f} s "
        f"wall; {r.replans} replan(s)" + ("" if r.success else f"; {r.outcome}: {r.message[:200]}")
    )


def _print_summary(s: dict[str, Any], recording: str | None) -> None:
    print(
        f"{s['succeeded']}/{s['counted']} succeeded ({s['success_rate'] * 100:.0f}%)"
        + (
            f", {s['experiments'] - s['counted']} infeasible pair(s) skipped"
            if s["experiments"] > s["counted"]
            else ""
        )
    )
    if s["position_error_m_median"] is not None:
        print(
            f"final error: median {s['position_error_m_median'] * 1000:.1f} mm / "
            f"{math.degrees(s['orientation_error_rad_median']):.2f} deg, max "
            f"{s['position_error_m_max'] * 1000:.1f} mm / "
            f"{math.degrees(s['orientation_error_rad_max']):.2f} deg"
        )
    if s["real_time_factor"]:
        print(
            f"execution: {s['execution_sim_s_total']:.1f} s simulated in "
            f"{s['execution_wall_s_total']:.1f} s wall ({s['real_time_factor']:.1f}x real time)"
        )
    if recording and recording.startswith("web viewer"):
        print(f"viewer: {recording}")
    elif recording:
        print(f"recording: {recording} (open it with: rerun {recording})")
