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
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import zenoh

from baton.cli.progress import progress
from baton.cli.render import render_reply
from baton.demo.experiments import Experiment, random_pair
from baton.demo.resting import RestingPlaces
from baton.demo.runner import ExperimentClient, ExperimentResult
from baton.demo.scene_demo import SceneDemo, load_scene_demo
from baton.demo.summary import cut, summarize, summary_lines
from baton.executor.node import ExecutorNode
from baton.executor.scene import load_simulation
from baton.executor.settings import ExecutorSettings
from baton.ports import free_loopback_port
from baton.scenes.loader import load_scene
from baton.scenes.symmetry import Symmetry
from baton.schemas.common import Pose
from baton.schemas.database import Database
from baton.schemas.errors import DemoError
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.database import load_database
from baton.service.node import NodeSettings, PlannerNode
from baton.service.node.reload import PlannerFactory
from baton.service.planner import Planner
from baton.settings import DEFAULT_SCENE
from baton.zenoh_config import loopback_config

PREFIX = "baton"
MAX_DRAWS_PER_TRIAL = 5
"""``--trials N`` gives up after drawing 5 N pairs without N that have a semantic path."""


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
    args: argparse.Namespace,
    db_path: Path,
    db: Database,
    *,
    planner_factory: PlannerFactory | None = None,
) -> Iterator[tuple[ExperimentClient, str | None]]:
    """Planner, executor and client sessions, peers on loopback; all closed on exit."""
    p_port, e_port = free_loopback_port(), free_loopback_port()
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
        servo=getattr(args, "servo", True),
        test_hooks=getattr(args, "test_hooks", False),  # tests inject failures
    )
    with contextlib.ExitStack() as stack:
        ps = stack.enter_context(zenoh.open(loopback_config(listen=[_endpoint(p_port)])))
        planner = PlannerNode(ps, node_settings, planner_factory=planner_factory)
        planner.start()
        stack.callback(planner.stop)
        es = stack.enter_context(
            zenoh.open(loopback_config(listen=[_endpoint(e_port)], connect=[_endpoint(p_port)]))
        )
        executor = ExecutorNode(es, executor_settings, load_simulation(args.scene), prefix=PREFIX)
        executor.start()
        stack.callback(executor.stop)
        # the planner stops first (its first callback is then a no-op): stopped after the
        # executor, it warned at the end of every demo that the executor had left
        stack.callback(planner.stop)
        cs = stack.enter_context(
            zenoh.open(loopback_config(connect=[_endpoint(p_port), _endpoint(e_port)]))
        )
        recording = stack.enter_context(_viewer(cs, args, db))
        symmetries = {
            o.id: Symmetry.of_shape(None if o.shape is None else o.shape.type) for o in db.objects
        }
        client = stack.enter_context(
            ExperimentClient(
                cs, prefix=PREFIX, plan_timeout_s=args.plan_timeout, symmetries=symmetries
            )
        )
        client.wait_ready(30.0)
        yield client, recording


def _scene_demo(args: argparse.Namespace) -> SceneDemo | None:
    """The scene's demo file; None when the scene has none and the run does not need it
    (``--db`` with ``--trials`` or with ``--start-pose``/``--target-pose``)."""
    custom = args.trials or args.start_pose is not None or args.target_pose is not None
    try:
        return load_scene_demo(args.scene, database=Path(args.db) if args.db else None)
    except DemoError:
        if args.db and custom:
            return None
        raise


def _object(args: argparse.Namespace, demo: SceneDemo | None, db: Database) -> str:
    """The object of custom poses and random pairs: ``--object``, else the scene demo's
    first experiment's, else the database's only object."""
    if getattr(args, "object", None):
        return str(args.object)
    objects = [o.id for o in db.objects]
    if demo is not None and demo.experiments and demo.experiments[0].object in objects:
        return demo.experiments[0].object
    if len(db.objects) == 1:
        return db.objects[0].id
    raise DemoError(
        f"database {db.name!r} has several objects ({', '.join(objects)}); choose one with --object"
    )


def _experiments(
    args: argparse.Namespace, demo: SceneDemo | None, db: Database
) -> list[Experiment]:
    if args.start_pose is not None or args.target_pose is not None:
        if args.start_pose is None or args.target_pose is None:
            raise SystemExit("baton demo: give both --start-pose and --target-pose")
        return [
            Experiment(
                "custom",
                "the chosen start and target",
                _object(args, demo, db),
                Pose.model_validate(args.start_pose),
                Pose.model_validate(args.target_pose),
            )
        ]
    assert demo is not None  # _scene_demo returns None only for custom poses or trials
    demo.check_objects(db)
    return list(demo.experiments)


def _fmt_pose(p: Pose) -> str:
    x, y, z = p.position
    w, qx, qy, qz = p.quaternion_wxyz
    return f"({x:.3f}, {y:.3f}, {z:.3f}) q=({w:.3f}, {qx:.3f}, {qy:.3f}, {qz:.3f})"


def _print_result(r: ExperimentResult) -> None:
    print(f"== {r.name}: {r.description}")
    print(f"start  {_fmt_pose(r.start_pose)}")
    print(f"target {_fmt_pose(r.target_pose)}")
    planned = r.planned_target_pose
    off = math.dist(planned.position, r.target_pose.position) if planned is not None else 0.0
    if planned is not None and off > 1e-3:
        print(
            f"       {_fmt_pose(planned)} as planned, where the object rests "
            f"({1e3 * off:.1f} mm off)"
        )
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
            if s["kind"] == "replanned":
                print(
                    f"  attempt {s['attempt']} replanned at t={s['sim_time']:.2f} s: {s['message']}"
                )
                continue
            ees = "+".join(s["end_effectors"])
            why = f" ({s['reason']})" if s["reason"] else ""
            print(
                f"  attempt {s['attempt']} step {s['index']:>2} {s['kind']:<8} {ees:<22} "
                f"{s['status']}{why} at t={s['sim_time']:.2f} s"
            )
            if s["message"]:
                print(f"    {cut(s['message'], 400)}")
    rtf = r.real_time_factor
    if r.planned:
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
    verdict = "SUCCESS" if r.success else f"FAILED ({r.outcome}: {cut(r.message, 400)})"
    print(verdict)
    print()


class SemanticCheck:
    """Whether a semantic path exists between a pair's states: the semantic planner alone,
    in process, on the demo's database (no geometric planner, no executor, no Zenoh), so the
    planner under measurement cannot decide which pairs are counted."""

    def __init__(self, db: Database) -> None:
        self._planner = Planner(db, version="semantic-check", warm=False)

    def no_path(self, exp: Experiment) -> str | None:
        """The reason there is no semantic path, or None when there is one (or when the pair
        fails for another reason, which the run then reports as a failure)."""
        reply = self._planner.plan(
            PlanRequest(
                request_id=exp.name,
                object=exp.object,
                start=Endpoint(pose=exp.start_pose),
                target=Endpoint(pose=exp.target_pose),
                level="semantic",
            )
        )
        if reply.ok or reply.error is None or reply.error.code != "no_plan":
            return None
        return reply.error.message


def _skipped(exp: Experiment, reason: str) -> ExperimentResult:
    r = ExperimentResult(exp.name, exp.description, exp.object, exp.start_pose, exp.target_pose)
    r.skipped, r.outcome, r.message = True, "no_semantic_path", reason
    return r


def _run_trials(
    args: argparse.Namespace, places: RestingPlaces, db: Database, client: ExperimentClient
) -> tuple[list[ExperimentResult], str | None]:
    """``--trials N``: draw random pairs until N have a semantic path, run those N; after
    ``MAX_DRAWS_PER_TRIAL * N`` draws, the ones run so far and why there are no more."""
    rng = np.random.default_rng(args.seed)
    check = SemanticCheck(db)
    results: list[ExperimentResult] = []
    counted = drawn = 0
    with progress("baton demo trials", args.trials) as bar:
        while counted < args.trials:
            if drawn >= MAX_DRAWS_PER_TRIAL * args.trials:
                return results, (
                    f"only {counted} of {drawn} random pairs have a semantic path on database "
                    f"{db.name!r}; asked for {args.trials} (the draws stop at "
                    f"{MAX_DRAWS_PER_TRIAL} per trial asked for)"
                )
            exp = random_pair(
                rng, places, index=drawn, same_face=getattr(args, "faces", "any") == "same"
            )
            drawn += 1
            reason = check.no_path(exp)
            if reason is not None:
                result = _skipped(exp, reason)
            else:
                result = client.run(exp, seed=drawn)
                counted += 1
            results.append(result)
            if not args.json:
                bar.echo(_trial_line(result))
            if not result.skipped:
                ok = sum(r.success for r in results)
                bar.advance(1, f"{ok}/{counted} succeeded")
    return results, None


def run_demo(args: argparse.Namespace, *, planner_factory: PlannerFactory | None = None) -> int:
    """Run the demo; ``planner_factory`` replaces the planner node's (tests inject doubles).

    ``--scene`` (default ``DEFAULT_SCENE``) names the scene; without ``--db`` the database
    is the one its ``demo.yaml`` names, and without custom poses or ``--trials`` its
    experiments are run."""
    if getattr(args, "scene", None) is None:
        args.scene = DEFAULT_SCENE
    demo = _scene_demo(args)
    db_path = Path(args.db) if args.db else demo.database if demo is not None else None
    if db_path is None:  # _scene_demo raised already; kept for the type checker
        raise DemoError(f"scene {args.scene!r} has no demo file; give --db")
    db = load_database(db_path).db
    places: RestingPlaces | None = None
    experiments: list[Experiment] = []
    if args.trials:
        places = RestingPlaces(db, load_scene(args.scene), _object(args, demo, db))
    else:
        experiments = _experiments(args, demo, db)
    results: list[ExperimentResult] = []
    shortfall: str | None = None
    started = time.perf_counter()
    with demo_cell(args, db_path, db, planner_factory=planner_factory) as (client, recording):
        if places is not None:
            results, shortfall = _run_trials(args, places, db, client)
        else:
            for exp in experiments:
                result = client.run(exp)
                results.append(result)
                if not args.json:
                    _print_result(result)
        if getattr(args, "serve", False):
            _serve_until_interrupted(recording)
    summary = summarize(results)
    summary["wall_s"] = time.perf_counter() - started
    if shortfall is not None:
        summary["shortfall"] = shortfall  # the trials run are reported all the same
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
    if shortfall is not None:
        print(f"baton demo: error: {shortfall}", file=sys.stderr)
        return 1
    counted = [r for r in results if not r.skipped]
    return 0 if counted and all(r.success for r in counted) else 1


def _serve_until_interrupted(where: str | None) -> None:
    """With ``--serve`` the web viewer lives as long as the process: keep it up."""
    try:  # entered before the prompt: a Ctrl-C right after it is a clean stop too
        print(f"serving the {where}; press Ctrl-C to stop", file=sys.stderr, flush=True)
        while True:
            time.sleep(1.0)
    except KeyboardInterrupt:
        return


def _trial_line(r: ExperimentResult) -> str:
    if r.skipped:
        return f"{r.name}: skipped, no semantic path ({r.description}): {cut(r.message, 200)}"
    if not r.planned:
        return f"{r.name}: FAIL (not planned) {r.description}; {r.outcome}: {cut(r.message, 200)}"
    err = (
        f"{r.position_error_m * 1000:.1f} mm, {math.degrees(r.orientation_error_rad or 0):.2f} deg"
        if r.position_error_m is not None
        else "no pose"
    )
    return (
        f"{r.name}: {'ok  ' if r.success else 'FAIL'} {r.description}; {err}; planning "
        f"{r.planning_s:.2f} s; execution {r.execution_sim_s:.1f} s sim / {r.execution_wall_s:.2f} s "
        f"wall; {r.replans} replan(s)"
        + ("" if r.success else f"; {r.outcome}: {cut(r.message, 200)}")
    )


def _print_summary(s: dict[str, Any], recording: str | None) -> None:
    for line in summary_lines(s):
        print(line)
    if recording and recording.startswith("web viewer"):
        print(f"viewer: {recording}")
    elif recording:
        print(f"recording: {recording} (open it with: rerun {recording})")
