"""``baton info``: what the running planner(s) of a prefix serve (also the compose healthcheck)."""

from __future__ import annotations

import argparse
import sys
import time
from typing import TYPE_CHECKING

from baton.cli.numbers import seconds

if TYPE_CHECKING:
    from baton.schemas.wire import ReloadStatus, ServiceInfo


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser(
        "info",
        help="show what the planner(s) of a prefix serve",
        description=(
            "Ask a running planner what it serves: database, version, objects and counts. "
            "Exit 0 when a planner answered, 1 when none did within --timeout."
        ),
    )
    p.add_argument("--all", action="store_true", help="ask every replica, not just one")
    p.add_argument("--json", action="store_true", help="print the ServiceInfo JSON")
    p.add_argument("--timeout", type=seconds, default=5.0, help="seconds to wait (default 5)")
    from baton.cli.zenoh_args import add_zenoh_arguments

    add_zenoh_arguments(p)
    p.set_defaults(func=run)


def render_info(info: ServiceInfo) -> str:
    lines = [
        f"planner {info.planner_id or '?'}: database {info.database} "
        f"(version {info.database_version[:12]}), baton {info.version}, "
        f"scene {info.scene or '-'}",
        "  " + ", ".join(f"{k} {v}" for k, v in info.counts.items()),
    ]
    for o in info.objects:
        lines.append(f"  object {o.id}: {o.grasps} grasps, {o.states} states, {o.arcs} arcs")
    if info.costs is not None:
        c = info.costs
        lines.append(
            f"  costs: move {c.move:g}, transition {c.transition:g}, "
            f"quality_weight {c.quality_weight:g} (requests may override)"
        )
    if info.timeouts is not None:
        t = info.timeouts
        default = f"{t.default_s:g} s" if t.default_s is not None else "none"
        cap = f"{t.max_s:g} s" if t.max_s is not None else "none"
        lines.append(f"  deadline without timeout_s: {default}; longest timeout_s honoured: {cap}")
    if info.reload is not None:
        lines.append("  " + render_reload(info.reload))
    return "\n".join(lines)


def _when(unix_s: float) -> str:
    return time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime(unix_s))


def render_reload(status: ReloadStatus) -> str:
    """One line: whether the database hot reload is on, its last attempt and what is pending."""
    if not status.enabled:
        return f"reload off; database loaded {_when(status.loaded_at)}"
    parts = [
        f"reload on (settle {status.settle_s:g} s): database loaded {_when(status.loaded_at)}, "
        f"{status.reloads} reload(s), {status.failures} failed"
    ]
    if status.last_attempt_at is not None:
        parts.append(f"last attempt {_when(status.last_attempt_at)} {status.last_result}")
        if status.last_error:
            parts[-1] += ": " + " ".join(status.last_error.split())  # one line
    if status.pending_since is not None:
        parts.append(f"a change seen {_when(status.pending_since)} is settling")
    if status.missing_since is not None:
        parts.append(f"the database file is missing since {_when(status.missing_since)}")
    return "; ".join(parts)


def run(args: argparse.Namespace) -> int:
    from baton.cli.zenoh_args import zenoh_settings_from_args
    from baton.client import PlannerClient
    from baton.schemas.errors import BatonError
    from baton.zenoh_config import build_config

    try:
        settings = zenoh_settings_from_args(args)
        with PlannerClient.open(build_config(settings), prefix=settings.prefix) as client:
            if args.all:
                client.wait_for_planner(args.timeout)
                infos = client.infos(timeout=min(args.timeout, 2.0))
                if not infos:
                    infos = [client.info(timeout=args.timeout)]
            else:
                infos = [client.info(timeout=args.timeout)]
    except BatonError as exc:
        print(f"baton info: {exc.message}", file=sys.stderr)
        return 1
    if args.json:
        if args.all:
            print("[" + ",".join(i.model_dump_json() for i in infos) + "]")
        else:
            print(infos[0].model_dump_json())
    else:
        print("\n".join(render_info(i) for i in infos))
    return 0
