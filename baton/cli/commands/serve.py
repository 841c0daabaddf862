"""``baton serve``: run a planner node on Zenoh until SIGINT/SIGTERM."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

NODE_FLAGS = (
    "db",
    "scene",
    "planner_id",
    "workers",
    "cartesian_workers",
    "queue_limit",
    "max_payload_bytes",
    "default_timeout_s",
    "executors",
    "reload",
    "shutdown_grace_s",
    "costs",
    "cpu_latency_us",
)


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser(
        "serve",
        help="serve plan requests over Zenoh (PREFIX/plan, PREFIX/info, PREFIX/graph)",
        description=(
            "Load a grasp database and answer plan requests over Zenoh until SIGINT/SIGTERM. "
            "Every setting also comes from BATON_<NAME> environment variables or a --settings "
            "file; flags win."
        ),
    )
    p.add_argument("--db", type=Path, default=None, help="database (.db SQLite or .yaml)")
    p.add_argument("--scene", default=None, help="scene for cartesian plans (e.g. vito)")
    p.add_argument("--planner-id", default=None, help="replica id (default: the Zenoh session id)")
    p.add_argument(
        "--workers", type=int, default=None, help="threads per plan queryable (default 1)"
    )
    p.add_argument(
        "--cartesian-workers", type=int, default=None, help="cartesian workers (default 1)"
    )
    p.add_argument("--queue-limit", type=int, default=None, help="queued requests per lane")
    p.add_argument(
        "--max-payload-bytes", type=int, default=None, help="request size limit (default 256 KiB)"
    )
    p.add_argument(
        "--default-timeout",
        dest="default_timeout_s",
        type=float,
        default=None,
        help="deadline of requests without timeout_s (default 30 s)",
    )
    p.add_argument(
        "--no-reload",
        dest="reload",
        action="store_const",
        const=False,
        default=None,
        help="do not watch the database file for changes",
    )
    p.add_argument(
        "--shutdown-grace",
        dest="shutdown_grace_s",
        type=float,
        default=None,
        help="seconds requests in flight may still run on shutdown (default 5)",
    )
    p.add_argument(
        "--executor",
        dest="executors",
        action="append",
        default=None,
        metavar="ID",
        help="use execution/state only from this live executor (repeatable; default: any)",
    )
    p.add_argument(
        "--cpu-latency-us",
        dest="cpu_latency_us",
        type=int,
        default=None,
        metavar="US",
        help=(
            "while serving, hold a Linux PM QoS request that idle CPUs wake within US "
            "microseconds (/dev/cpu_dma_latency, root's): faster round trips on an idle cell, "
            "system-wide, at a cost in power (default: none)"
        ),
    )
    from baton.cli.costs_arg import add_costs_argument

    add_costs_argument(p)
    from baton.cli.zenoh_args import add_zenoh_arguments

    add_zenoh_arguments(p, long_running=True)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from baton.cli.zenoh_args import zenoh_flags
    from baton.schemas.errors import BatonError
    from baton.service.node import NodeSettings, PlannerNode, serve
    from baton.settings import ZenohSettings, load_settings
    from baton.zenoh_config import build_config

    flags = zenoh_flags(args) | {
        name: getattr(args, name) for name in NODE_FLAGS if getattr(args, name) is not None
    }
    try:
        zenoh_settings, node_settings = load_settings(
            [ZenohSettings, NodeSettings], flags=flags, settings_file=args.settings
        )
        assert isinstance(zenoh_settings, ZenohSettings)
        assert isinstance(node_settings, NodeSettings)
        config = build_config(zenoh_settings)
    except BatonError as exc:
        print(f"baton serve: {exc.message}", file=sys.stderr)
        return 2

    from baton.cli.signals import stop_on_signals

    stop = stop_on_signals()

    def ready(node: PlannerNode) -> None:
        info = node.loaded.info
        print(
            f"planner {node.planner_id} serving database {info.database} "
            f"(version {info.database_version[:12]}) on {node.keys.plan}",
            flush=True,
        )

    from baton.schemas.errors import Unavailable

    try:
        serve(
            config, node_settings, stop, on_ready=ready, router_wait_s=zenoh_settings.router_wait_s
        )
    except Unavailable as exc:  # the session did not open
        print(f"baton serve: {exc.message}", file=sys.stderr)
        return 1
    except BatonError as exc:
        print(f"baton serve: {exc.message}", file=sys.stderr)
        return 2
    print("planner stopped", flush=True)
    return 0
