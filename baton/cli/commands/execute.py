"""``baton execute``: simulate the robot in MuJoCo and run the plans sent to it, until
SIGINT/SIGTERM (see ``baton/executor/node.py`` for the keys and the rules)."""

from __future__ import annotations

import argparse
import sys

EXECUTOR_FLAGS = (
    "scene",
    "executor_id",
    "realtime",
    "speed",
    "viewer",
    "max_replans",
    "servo",
    "rate_hz",
    "test_hooks",
    "replan_timeout_s",
)


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser(
        "execute",
        help="run cartesian plans on a MuJoCo-simulated robot (PREFIX/execution/*)",
        description=(
            "Simulate the scene's robot in MuJoCo, execute the plans sent to PREFIX/execution/run "
            "(also those of `baton plan --execute`), publish robot and object state and events, "
            "replan through the planner when a step fails. Runs until SIGINT/SIGTERM."
        ),
    )
    p.add_argument(
        "--scene",
        default=None,
        help="scene to simulate (default: baton.settings.DEFAULT_SCENE, vito)",
    )
    p.add_argument("--executor-id", default=None, help="id (default: the Zenoh session id)")
    p.add_argument(
        "--realtime",
        action="store_const",
        const=True,
        default=None,
        help="pace the simulation to the wall clock (default: as fast as it runs)",
    )
    p.add_argument("--speed", type=float, default=None, help="pace to this many times real time")
    p.add_argument(
        "--viewer",
        action="store_const",
        const=True,
        default=None,
        help="open MuJoCo's viewer (needs a display; implies --realtime)",
    )
    p.add_argument("--max-replans", type=int, default=None, help="replans per plan (default 3)")
    p.add_argument(
        "--no-servo",
        dest="servo",
        action="store_const",
        const=False,
        default=None,
        help=(
            "run plans' trajectories as they are (default: each placement and grasp is shifted "
            "to the object's measured pose, up to 3 cm and 15 deg)"
        ),
    )
    p.add_argument(
        "--rate",
        dest="rate_hz",
        type=float,
        default=None,
        help="state publications per second (default 30)",
    )
    p.add_argument(
        "--test-hooks",
        action="store_const",
        const=True,
        default=None,
        help="serve PREFIX/execution/inject (failure injection, for tests)",
    )
    p.add_argument(
        "--replan-timeout",
        dest="replan_timeout_s",
        type=float,
        default=None,
        help="seconds a replan request may take (default 60)",
    )
    from baton.cli.zenoh_args import add_zenoh_arguments

    add_zenoh_arguments(p, long_running=True)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from baton.cli.zenoh_args import zenoh_flags
    from baton.executor.node import ExecutorNode, serve_executor
    from baton.executor.scene import load_simulation
    from baton.executor.settings import ExecutorSettings
    from baton.schemas.errors import BatonError
    from baton.settings import ZenohSettings, load_settings
    from baton.zenoh_config import build_config

    flags = zenoh_flags(args) | {
        name: getattr(args, name) for name in EXECUTOR_FLAGS if getattr(args, name) is not None
    }
    try:
        zenoh_settings, settings = load_settings(
            [ZenohSettings, ExecutorSettings],
            flags=flags,
            settings_file=args.settings,
            ignore_unknown_file_keys=True,
        )
        assert isinstance(zenoh_settings, ZenohSettings)
        assert isinstance(settings, ExecutorSettings)
        config = build_config(zenoh_settings)
        sim = load_simulation(settings.scene)
        viewer = None
        if settings.viewer:
            from baton.executor.viewer import MujocoViewer

            viewer = MujocoViewer(sim)
    except BatonError as exc:
        print(f"baton execute: {exc.message}", file=sys.stderr)
        return 2

    from baton.cli.signals import stop_on_signals

    stop = stop_on_signals()

    def ready(node: ExecutorNode) -> None:
        pace = settings.pace
        speed = f"{pace:g}x real time" if pace else "as fast as possible"
        print(
            f"executor {node.executor_id} simulating scene {settings.scene} on "
            f"{node.keys.execution_run} ({speed})",
            flush=True,
        )

    try:
        serve_executor(
            config,
            settings,
            sim,
            stop,
            prefix=zenoh_settings.prefix,
            on_frame=viewer.frame if viewer else None,
            on_ready=ready,
            router_wait_s=zenoh_settings.router_wait_s,
        )
    finally:
        if viewer is not None:
            viewer.close()
    print("executor stopped", flush=True)
    return 0
